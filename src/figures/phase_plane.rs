//! The phase plane, described whole (picture and words): the wing's path (X(t), X'(t))
//! from its start, the free motion its transient x_c is (the path of the phase portrait
//! through the wing's start, once x_p is taken off), and Euler's points with the step
//! chosen, compared with the exact motion at one time.

use super::{Axis, Description, HEADROOM, Ink, Item, PER_S, Pen, Picture, Plot};
use crate::describe;
use crate::format::{complex, num};
use crate::lessons::Figure;
use crate::model::system::{self, EulerRun, Portrait};
use crate::model::{Analysis, Curves, DampingCase};

/// Most of Euler's points drawn: past it every second (third, …) one is.
const MAX_DOTS: usize = 60;

/// The largest |first| and |second| over paths of points.
fn extent<'a>(paths: impl Iterator<Item = &'a [(f64, f64)]>) -> (f64, f64) {
    paths
        .flat_map(|p| p.iter())
        .filter(|(x, v)| x.is_finite() && v.is_finite())
        .fold((0.0f64, 0.0f64), |(xm, vm), &(x, v)| {
            (xm.max(x.abs()), vm.max(v.abs()))
        })
}

/// A symmetric axis ±`top` in `unit`, 0 in the middle: across (ticks left to right, the
/// unit in the name) or up (ticks top to bottom, the unit on the 0).
fn axis(top: f64, name: &'static str, unit: &str, across: bool) -> Axis {
    let ticks = if across {
        vec![(-top, num(-top)), (0.0, "0".to_string()), (top, num(top))]
    } else {
        vec![
            (top, num(top)),
            (0.0, format!("0 {unit}")),
            (-top, num(-top)),
        ]
    };
    Axis {
        range: [-top, top],
        ticks,
        name,
        ends: [
            format!("{} {unit}", num(-top)),
            format!("{} {unit}", num(top)),
        ],
    }
}

/// Whether the transient's path is worth its own dots: there is a drive (else it is the
/// whole path) and the transient is not 0 throughout (a start on x_p).
fn shows_transient(a: &Analysis) -> bool {
    a.params.force != 0.0 && (a.c1 != 0.0 || a.c2 != 0.0)
}

/// The figure.
pub fn figure(a: &Analysis, c: &Curves) -> Description {
    let paths = c.phase_paths(a);
    let (path, free) = (paths.whole.as_slice(), paths.free.as_slice());
    let run = c.euler(a);
    let transient = shows_transient(a);
    let caption = caption(a, run);
    let paragraph = paragraph(a, c.phase_end, run);
    let (x_top, v_top) = extent([path].into_iter().chain(transient.then_some(free)));
    if x_top == 0.0 && v_top == 0.0 {
        return Description {
            figure: Figure::PhasePlane,
            picture: Picture::Note(
                "Nothing moves: with no drive and a start at rest in equilibrium the wing \
                 stays at the origin (0, 0) of the phase plane, and so do Euler's points."
                    .to_string(),
            ),
            // Nothing to compare: Euler's points sit at the origin too.
            caption: Vec::new(),
            legend: Vec::new(),
            animated: false,
            axes: None,
            values: Vec::new(),
            numbers: Vec::new(),
            paragraph,
        };
    }
    // A path that keeps one coordinate at 0 (a free mass pushed from rest keeps x ≥ 0,
    // never v = 0 off the start) still gets an axis of its own size.
    let x_top = if x_top > 0.0 { x_top } else { v_top } * HEADROOM;
    let v_top = if v_top > 0.0 { v_top } else { x_top } * HEADROOM;
    let inside = |&(x, v): &(f64, f64)| x.abs() <= x_top && v.abs() <= v_top;
    let mut items = Vec::new();
    if transient {
        items.push(Item::Points {
            points: free.iter().step_by(2).copied().collect(),
            pen: Pen::Envelope,
            ink: Ink::Guide,
        });
    }
    items.push(Item::Curve {
        points: path.to_vec(),
        pen: Pen::Line,
        ink: Ink::Curve,
    });
    // Every `every`-th point, so the dots stay dots at any h.
    let every = run.points.len().div_ceil(MAX_DOTS).max(1);
    let dots: Vec<(f64, f64)> = run
        .points
        .iter()
        .step_by(every)
        .map(|&(_, x, v)| (x, v))
        .take_while(|p| p.0.is_finite() && p.1.is_finite())
        .filter(inside)
        .collect();
    items.push(Item::Points {
        points: dots,
        pen: Pen::Steady,
        ink: Ink::Current,
    });
    let x_axis = axis(x_top, "x (m)", "m", true);
    let v_axis = axis(v_top, "", "m/s", false);
    let axes = format!(
        "Across: displacement x from {} to {}. Up: velocity x' from {} to {}. The line is \
         the wing's path (X(t), X'(t)) from its start (x0, v0) = ({} m, {} m/s) over the \
         first {} s{}; the dots are Euler's points with the step h = {} s{}.",
        x_axis.ends[0],
        x_axis.ends[1],
        v_axis.ends[0],
        v_axis.ends[1],
        num(a.params.x0),
        num(a.params.v0),
        num(c.phase_end),
        if transient {
            "; the fine dots (on screen) are the transient's own path (x_c, x_c'), the free \
             motion"
        } else {
            ""
        },
        num(run.h),
        match every {
            1 => String::new(),
            2 => ", every second one drawn".to_string(),
            3 => ", every third one drawn".to_string(),
            n => format!(", one in {n} drawn"),
        }
    );
    let mut legend = vec![(Pen::Line, "(X, X')"), (Pen::Steady, "Euler")];
    if transient {
        legend.push((Pen::Envelope, "x_c"));
    }
    Description {
        figure: Figure::PhasePlane,
        picture: Picture::Plot(Plot {
            x: x_axis,
            y: v_axis,
            items,
            markers: Vec::new(),
        }),
        caption,
        legend,
        animated: false,
        axes: Some(axes),
        values: Vec::new(),
        numbers: Vec::new(),
        paragraph,
    }
}

/// The key: Euler against the exact motion at the check time, and the eigenvalues with
/// the portrait they give.
fn caption(a: &Analysis, run: &EulerRun) -> Vec<String> {
    let error = run
        .percent_error(a)
        .map_or(String::new(), |e| format!(", {}% off", num(e)));
    let [l1, l2] = system::eigenvalues(system::matrix(&a.params));
    let digits = describe::case_digits(a);
    let eigen = if l1 == l2.conj() && l1.im != 0.0 {
        let re = crate::format::sig(l1.re, digits);
        let im = crate::format::sig(l1.im.abs(), digits);
        if re == "0" {
            format!("±{im}i")
        } else {
            format!("{re} ± {im}i")
        }
    } else if l1 == l2 {
        format!("{} (twice)", complex(l1, digits))
    } else {
        format!("{} and {}", complex(l1, digits), complex(l2, digits))
    };
    vec![
        format!(
            "Euler h = {} s: at t = {} s ({} steps) x = {} m, exact {} m{error}",
            num(run.h),
            num(run.t_check),
            run.steps_to_check,
            num(run.euler_at_check.0),
            num(run.exact_at_check.0),
        ),
        format!("eigenvalues {eigen} {PER_S}: {}", Portrait::of(a).name()),
    ]
}

fn paragraph(a: &Analysis, window: f64, run: &EulerRun) -> String {
    let portrait = Portrait::of(a);
    let mut s = format!(
        "The phase plane plots the velocity x' against the displacement x, so one point is \
         the whole state of the wing and time runs along the path. The free system's matrix \
         [[0, 1], [−k/m, −b/m]] has the characteristic roots as its eigenvalues, so its \
         phase portrait is {}: {}.",
        portrait.name(),
        portrait.paths()
    );
    let pr = &a.params;
    let still = pr.force == 0.0 && pr.x0 == 0.0 && pr.v0 == 0.0;
    if still {
        s.push_str(" Here nothing moves: the wing sits at the origin.");
        return s;
    }
    s.push_str(&if pr.force == 0.0 {
        " With no drive the wing's own path is one of those free paths.".to_string()
    } else if a.unbounded() {
        " With the drive at p(iω) = 0 the path winds outward without bound.".to_string()
    } else if !shows_transient(a) {
        " The wing starts on the particular solution, so its path is x_p's from the first \
         instant."
            .to_string()
    } else if a.p > 0.0 && a.omega0 > 0.0 && a.params.omega > 0.0 {
        " With the drive the path winds onto the closed loop of the steady swing x_p, \
         while the transient x_c = X − x_p follows the free portrait in to the origin."
            .to_string()
    } else {
        " The whole path is x_p's plus the transient's, which follows the free portrait."
            .to_string()
    });
    s.push_str(&format!(
        " Euler's method with the step h = {} s reaches t = {} s in {} steps with x = {} m, \
         where the exact value is {} m",
        num(run.h),
        num(run.t_check),
        run.steps_to_check,
        num(run.euler_at_check.0),
        num(run.exact_at_check.0)
    ));
    match run.percent_error(a) {
        Some(e) => s.push_str(&format!(": an error of {}%.", num(e))),
        None => s.push_str(" (too near 0 there for a percentage error to mean much)."),
    }
    let (euler, exact) = system::step_factor(a, run.h);
    if a.case() == DampingCase::Undamped && a.omega0 > 0.0 {
        s.push_str(&format!(
            " With no damping the exact paths close up, but each Euler step multiplies the \
             energy ½m·v² + ½k·x² by 1 + ω0²h² = {}, so Euler's points spiral outward.",
            crate::format::sig(system::energy_gain(a, run.h), 5)
        ));
    } else if euler > 1.0 + 1e-12 {
        s.push_str(&format!(
            " Each step multiplies the free motion by |1 + hλ| = {}, more than 1, while the \
             exact motion shrinks by e^(Re λ·h) = {} a step: with this h Euler's points spiral \
             out although the wing is damped (h is above 2p/ω0² = {} s).",
            crate::format::sig(euler, 5),
            crate::format::sig(exact, 5),
            system::stable_step(a).map_or("none".to_string(), num)
        ));
    } else if a.p > 0.0 {
        s.push_str(&format!(
            " Each step multiplies the free motion by |1 + hλ| = {} where the exact motion \
             shrinks by e^(Re λ·h) = {}: Euler's points decay, but {} than the wing's.",
            crate::format::sig(euler, 5),
            crate::format::sig(exact, 5),
            if euler > exact {
                "more slowly"
            } else {
                "faster"
            }
        ));
    }
    let _ = window;
    s
}
