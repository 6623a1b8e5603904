//! The energy figures, described whole (picture and words): the energy account along
//! X(t), and the mean power P(ω) against the drive frequency.

use super::{
    At, Axis, Description, HEADROOM, Ink, Item, Moment, PER_S, Pen, Picture, Plot, Show, thirds,
};
use crate::format::num;
use crate::lessons::Figure;
use crate::model::energy::{self, Ledger};
use crate::model::{Analysis, Curves};

/// The ledger at time t, read between the figure's samples (kinetic and potential
/// energy exactly, the two works by straight lines between steps).
fn at(ledger: &[Ledger], a: &Analysis, t: f64) -> Ledger {
    let (kinetic, potential) = energy::held(a, t);
    let i = ledger
        .partition_point(|l| l.t <= t)
        .clamp(1, ledger.len().max(2) - 1);
    let (lo, hi) = match (ledger.get(i - 1), ledger.get(i)) {
        (Some(lo), Some(hi)) => (*lo, *hi),
        _ => {
            return Ledger {
                t,
                kinetic,
                potential,
                dissipated: 0.0,
                supplied: 0.0,
            };
        }
    };
    let f = if hi.t > lo.t {
        ((t - lo.t) / (hi.t - lo.t)).clamp(0.0, 1.0)
    } else {
        0.0
    };
    Ledger {
        t,
        kinetic,
        potential,
        dissipated: lo.dissipated + f * (hi.dissipated - lo.dissipated),
        supplied: lo.supplied + f * (hi.supplied - lo.supplied),
    }
}

/// The energy figure: KE, PE and the damper's work over the window of X(t), with the
/// animation's time as a cursor.
pub fn energy_figure(a: &Analysis, c: &Curves, m: Moment) -> Description {
    let ledger = c.ledger(a);
    let largest = ledger
        .iter()
        .map(|l| l.kinetic.max(l.potential).max(l.dissipated))
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    // What is only rounding beside the largest energy in the window is 0 (an undamped
    // wing back at rest after a whole beat holds 1e-23 J, not a value worth printing).
    let scale = ledger
        .iter()
        .map(|l| {
            l.kinetic
                .max(l.potential)
                .max(l.dissipated)
                .max(l.supplied.abs())
        })
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    let tidy = |l: Ledger| {
        let snap = |x: f64| crate::model::tolerance::snap(x, scale);
        Ledger {
            t: l.t,
            kinetic: snap(l.kinetic),
            potential: snap(l.potential),
            dissipated: snap(l.dissipated),
            supplied: snap(l.supplied),
        }
    };
    let now = tidy(at(ledger, a, m.t.clamp(0.0, c.t_end)));
    let last = tidy(ledger.last().copied().unwrap_or(now));
    let caption = vec![format!(
        "t = {} s: KE {} J, PE {} J, damper took {} J, drive gave {} J",
        num(now.t),
        num(now.kinetic),
        num(now.potential),
        num(now.dissipated),
        num(now.supplied)
    )];
    let paragraph = energy_words(a, c, ledger, last);
    if largest <= 0.0 {
        return Description {
            figure: Figure::Energy,
            picture: Picture::Note(
                "Nothing moves, so there is no energy to draw: the wing rests at x = 0 with \
                 no drive."
                    .to_string(),
            ),
            caption,
            legend: Vec::new(),
            animated: true,
            axes: None,
            values: Vec::new(),
            paragraph,
            numbers: Vec::new(),
        };
    }
    let top = largest * HEADROOM;
    let series = |f: fn(&Ledger) -> f64| -> Vec<(f64, f64)> {
        ledger.iter().map(|l| (l.t, f(l).min(top))).collect()
    };
    let mut items = vec![
        Item::Curve {
            points: series(|l| l.dissipated),
            pen: Pen::Cross,
            ink: Ink::Text,
        },
        Item::Points {
            points: series(|l| l.potential),
            pen: Pen::Steady,
            ink: Ink::Companion,
        },
        Item::Curve {
            points: series(|l| l.kinetic),
            pen: Pen::Line,
            ink: Ink::Curve,
        },
    ];
    if m.playing || m.t > 0.0 {
        items.push(Item::Segment {
            from: (now.t, 0.0),
            to: (now.t, top),
            ink: Ink::Current,
        });
    }
    let plot = Plot {
        x: Axis {
            range: [0.0, c.t_end],
            ticks: thirds(c.t_end),
            name: "t (s)",
            ends: ["0 s".to_string(), format!("{} s", num(c.t_end))],
        },
        y: Axis {
            range: [0.0, top],
            ticks: vec![(top, format!("{} J", num(top))), (0.0, "0 J".into())],
            name: "",
            ends: ["0 J".to_string(), format!("{} J", num(top))],
        },
        items,
        markers: Vec::new(),
    };
    let damped = a.params.damping > 0.0;
    let axes = format!(
        "Across: time t from 0 to {} s, the window of X(t). Up: energy from 0 to {} J. {}; \
         the line that falls to 0 whenever the wing stops for an instant is the kinetic \
         energy ½m·x'²; the dots are the potential energy ½k·x²{}.",
        num(c.t_end),
        num(top),
        if damped {
            "The line that climbs from 0 is the work the damper has taken, ∫b·x'²dt"
        } else {
            "The line along 0 is the work the damper has taken, ∫b·x'²dt, which stays 0 \
             with no damper"
        },
        if a.params.stiffness > 0.0 {
            ""
        } else {
            ", 0 throughout with no spring"
        }
    );
    Description {
        figure: Figure::Energy,
        picture: Picture::Plot(plot),
        caption,
        legend: vec![
            (Pen::Line, "KE ½mx'²"),
            (Pen::Steady, "PE ½kx²"),
            (
                Pen::Cross,
                if damped {
                    "damper ∫bx'²dt (rising)"
                } else {
                    "damper ∫bx'²dt (b = 0)"
                },
            ),
        ],
        animated: true,
        axes: Some(axes),
        values: Vec::new(),
        paragraph,
        numbers: Vec::new(),
    }
}

fn energy_words(a: &Analysis, c: &Curves, ledger: &[Ledger], last: Ledger) -> String {
    let pr = &a.params;
    let start = ledger.first().map_or(0.0, Ledger::stored);
    let mut s = format!(
        "Along X(t) the wing holds kinetic energy ½m·x'² and potential energy ½k·x², the \
         damper turns ∫b·x'² dt into heat, and the drive does work ∫F0·cos(ωt)·x' dt. Over \
         the first {} s the drive does {} J of work; at the end the wing holds {} J (it \
         started with {} J) and the damper has taken {} J, so the work in equals what is \
         held now, less the start, plus what the damper took.",
        num(c.t_end),
        num(last.supplied),
        num(last.stored()),
        num(start),
        num(last.dissipated)
    );
    if pr.force == 0.0 && start == 0.0 {
        s.push_str(
            " With F0 = 0 and a start at rest in equilibrium nothing ever moves: there is no \
             energy to hold, take or give.",
        );
        return s;
    }
    if pr.force == 0.0 {
        s.push_str(if pr.damping > 0.0 {
            " With F0 = 0 nothing is put in: the energy the wing starts with drains into the \
             damper."
        } else {
            " With F0 = 0 and no damping nothing goes in or out: the wing keeps the energy \
             it started with."
        });
        return s;
    }
    if a.unbounded() {
        // p(iω) = 0 happens three ways: b = 0 at ω = ω0 > 0; k = 0 at ω = 0 with a damper
        // (a drift at F0/b); k = b = ω = 0 (a free mass pushed steadily).
        s.push_str(if pr.omega > 0.0 {
            " With p(iω) = 0 the drive keeps pace with the motion and feeds it every cycle: \
             the stored energy grows without bound, like t²."
        } else if pr.damping > 0.0 {
            " With no spring the steady push drives the wing along at the constant speed \
             F0/b: the kinetic energy settles at ½m·(F0/b)², and from then on every joule \
             the drive gives, at the rate F0²/b, goes into the damper."
        } else {
            " With neither spring nor damper the steady push speeds the wing up for ever: \
             all the drive's work goes into kinetic energy, which grows without bound, like \
             t²."
        });
        return s;
    }
    if pr.damping == 0.0 {
        s.push_str(
            " With no damping nothing is taken out: the damper's line stays at 0, and the \
             drive only moves energy in and out of the swing: its work stays bounded, so \
             over a long run its mean power is 0.",
        );
        return s;
    }
    if let Some(st) = energy::steady(a) {
        s.push_str(&format!(
            " In the steady state the damper takes π·b·ω·A² = {} J each cycle, and the drive \
             supplies it at the mean power ½·b·ω²·A² = {} W over the period 2π/ω = {} s: \
             they balance, and the swing keeps its size.",
            num(st.per_cycle),
            num(st.mean_power),
            num(std::f64::consts::TAU / pr.omega)
        ));
    } else if pr.omega == 0.0 {
        s.push_str(
            " A steady push does no work once the wing has stopped moving: in the long run \
             nothing goes in and nothing is taken.",
        );
    }
    s
}

/// Samples of P(ω) over the frequency axis of A(ω), with ω0 among them.
fn power_curve(a: &Analysis, end: f64) -> Vec<(f64, f64)> {
    let n = 240;
    let mut ws: Vec<f64> = (0..=n).map(|i| end * i as f64 / n as f64).collect();
    if a.omega0 > 0.0 && a.omega0 < end {
        ws.push(a.omega0);
        ws.sort_by(f64::total_cmp);
    }
    ws.into_iter()
        .filter_map(|w| energy::mean_power_at(a, w).map(|p| (w, p)))
        .filter(|(_, p)| p.is_finite())
        .collect()
}

/// The power figure: P(ω) = ½·b·ω²·A(ω)², peaking at ω0, with ω_r and the half-power
/// points marked.
pub fn power_figure(a: &Analysis, c: &Curves) -> Description {
    let pr = &a.params;
    let paragraph = power_words(a, c);
    let Some((w_peak, p_max)) = energy::power_peak(a).filter(|(_, p)| p.is_finite()) else {
        let why = if pr.force == 0.0 {
            "With F0 = 0 there is no drive, so no power goes in at any ω.".to_string()
        } else if a.omega0 > 0.0 {
            format!(
                "With no damping nothing takes energy out, so in the steady state the drive \
                 supplies no power on average at any ω ≠ ω0; at ω0 = {} {PER_S} the swing \
                 grows without bound and so does the power.",
                num(a.omega0)
            )
        } else {
            "With neither spring nor damper nothing takes energy out, so the drive supplies \
             no power on average at any ω > 0; at ω = 0 the steady push speeds the wing up \
             without bound, and the power with it."
                .to_string()
        };
        return Description {
            figure: Figure::Power,
            picture: Picture::Note(why),
            caption: Vec::new(),
            legend: Vec::new(),
            animated: false,
            axes: None,
            values: Vec::new(),
            paragraph,
            numbers: Vec::new(),
        };
    };
    let end = c.omega_end;
    let top = p_max * HEADROOM;
    let mut items = Vec::new();
    let mut markers = Vec::new();
    let inside = |w: f64| w > 0.0 && w < end;
    let mut row = 1.0;
    if inside(w_peak) {
        items.push(Item::guide(
            (w_peak, 0.0),
            (w_peak, top),
            24,
            Ink::Guide,
            Show::Both,
        ));
        items.push(Item::label(
            At::UnderTop {
                x: w_peak,
                rows: row,
            },
            "ω0",
        ));
        row += 1.0;
        markers.push((
            w_peak,
            format!(
                "ω0 = {} {PER_S}: the peak, P = F0²/(2b) = {} W",
                num(w_peak),
                num(p_max)
            ),
        ));
    } else {
        markers.push((
            0.0,
            format!("ω → 0: P rises to F0²/(2b) = {} W", num(p_max)),
        ));
    }
    if let Some(wr) = a.resonance.omega_r().filter(|&w| inside(w)) {
        items.push(Item::guide(
            (wr, 0.0),
            (wr, top),
            24,
            Ink::Guide,
            Show::Screen,
        ));
        items.push(Item::label(At::UnderTop { x: wr, rows: row }, "ωr"));
    }
    if let Some((lower, upper)) = energy::power_half_points(a) {
        let half = p_max / 2.0;
        let from = lower.unwrap_or(0.0);
        items.push(Item::guide(
            (from, half),
            (upper.min(end), half),
            30,
            Ink::Companion,
            Show::Screen,
        ));
        for w in lower.into_iter().chain([upper]).filter(|&w| inside(w)) {
            markers.push((
                w,
                format!(
                    "ω = {} {PER_S}: a half-power point, P = {} W",
                    num(w),
                    num(half)
                ),
            ));
        }
    }
    items.push(Item::Curve {
        points: power_curve(a, end)
            .into_iter()
            .map(|(w, p)| (w, p.min(top)))
            .collect(),
        pen: Pen::Line,
        ink: Ink::Curve,
    });
    super::current_omega(&mut items, pr.omega, top);
    let plot = Plot {
        x: super::omega_axis(c),
        y: Axis {
            range: [0.0, top],
            ticks: vec![(top, format!("{} W", num(top))), (0.0, "0 W".into())],
            name: "",
            ends: ["0 W".to_string(), format!("{} W", num(top))],
        },
        items,
        markers,
    };
    let mut key = vec![if w_peak > 0.0 {
        format!("P(ω0) = {} W", num(p_max))
    } else {
        format!("P → {} W as ω → 0", num(p_max))
    }];
    if let Some(wr) = a.resonance.omega_r()
        && let Some(p) = energy::mean_power_at(a, wr)
    {
        key.push(format!("P(ω_r) = {} W", num(p)));
    }
    key.push(format!(
        "ω = {}: {}",
        num(pr.omega),
        match energy::mean_power_at(a, pr.omega) {
            Some(p) => format!("P = {} W", num(p)),
            // With a damper p(iω) = 0 only for k = 0 at ω = 0: a drift at F0/b, not a swing.
            None if pr.damping > 0.0 => format!(
                "a steady drift, P = F0²/b = {} W",
                num(pr.force * pr.force / pr.damping)
            ),
            None => "P unbounded".to_string(),
        }
    ));
    let axes = format!(
        "Across: drive frequency ω from 0 to {} {PER_S}. Up: mean power P from 0 to {} W, \
         the power the drive supplies in the steady state{}.",
        num(end),
        num(top),
        if inside(w_peak) {
            "; the dotted line marks ω0"
        } else {
            ""
        }
    );
    Description::still_plot(Figure::Power, plot, vec![key.join(", ")], axes, paragraph)
}

fn power_words(a: &Analysis, c: &Curves) -> String {
    let pr = &a.params;
    let mut s = format!(
        "P(ω) = ½·b·ω²·A(ω)² is the mean power the drive supplies in the steady state (and \
         the damper takes), for drive frequencies from 0 to {} {PER_S}. ",
        num(c.omega_end)
    );
    let Some((w_peak, p_max)) = energy::power_peak(a) else {
        if pr.force == 0.0 {
            s.push_str("With F0 = 0 there is no drive, so P = 0 at every ω.");
        } else if a.omega0 > 0.0 {
            s.push_str(&format!(
                "With no damping nothing takes energy out: P = 0 on average at every \
                 ω ≠ ω0, and at ω0 = {} {PER_S} the swing, and the power it takes in, grow \
                 without bound.",
                num(a.omega0)
            ));
        } else {
            s.push_str(
                "With neither spring nor damper nothing takes energy out: P = 0 on average at \
                 every ω > 0, and at ω = 0 the steady push speeds the wing up without bound, \
                 and the power with it.",
            );
        }
        return s;
    };
    if w_peak > 0.0 {
        s.push_str(&format!(
            "Written as ½·F0²·b/((k/ω − mω)² + b²) it is largest where k/ω = mω, at \
             ω0 = {} {PER_S} exactly, with P = F0²/(2b) = {} W: there φ = 90°, so the force \
             is in phase with the velocity x' and pushes the wing the way it is moving all \
             cycle long.",
            num(w_peak),
            num(p_max)
        ));
    } else {
        s.push_str(&format!(
            "With no spring ω0 = 0: P is largest as ω → 0, where it tends to F0²/(2b) = {} W, \
             and falls as ω rises.",
            num(p_max)
        ));
    }
    if let Some(wr) = a.resonance.omega_r()
        && let Some(p) = energy::mean_power_at(a, wr)
    {
        let (wr_s, w0_s) = super::words::apart(wr, a.omega0);
        s.push_str(&format!(
            " At ω_r = {wr_s} {PER_S}, where the amplitude peaks, it is only {} W: A is \
             larger there than at ω0 = {w0_s}, but the force is partly in phase with the \
             displacement, and that part does no work over a cycle.",
            num(p)
        ));
    }
    if let Some((lower, upper)) = energy::power_half_points(a) {
        match lower {
            Some(lo) => s.push_str(&format!(
                " P falls to half its peak, {} W, at the half-power points ω₁ = {} and \
                 ω₂ = {} {PER_S}: the half-power bandwidth between them is {} {PER_S} = 2p = \
                 ω0/Q exactly. (The 3 dB points of A(ω), where A = A_max/√2, are another \
                 pair: P carries an extra ω², so the two agree only when the damping is \
                 light.)",
                num(p_max / 2.0),
                num(lo),
                num(upper),
                num(upper - lo)
            )),
            None => s.push_str(&format!(
                " P falls to half, {} W, at one half-power point only, ω = 2p = {} {PER_S}.",
                num(p_max / 2.0),
                num(upper)
            )),
        }
    }
    match energy::mean_power_at(a, pr.omega) {
        Some(p) => s.push_str(&format!(
            " Your drive, ω = {} {PER_S}, gets P = {} W.",
            num(pr.omega),
            num(p)
        )),
        None => s.push_str(&format!(
            " Your drive, ω = {} {PER_S}, is where p(iω) = 0: no steady swing, but a drift at \
             the constant speed F0/b, with the drive giving F0²/b = {} W and the damper taking \
             it all.",
            num(pr.omega),
            num(pr.force * pr.force / pr.damping)
        )),
    }
    s
}
