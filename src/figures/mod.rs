//! Each figure once: what it shows, computed from the `Analysis` and the `Curves` into a
//! [`Description`] that knows nothing of terminals — the items to draw in the figure's
//! own units, the axes with their ticks and end labels, the key under the figure, the
//! labelled values, how to read the axes and the paragraph saying what it shows. The
//! full-screen tutor (`tui::view::figures`) and the plain-text printer (`plain`) both draw
//! from it, so a number, a mark or a sentence is written in one place and cannot drift
//! between the screen and the page.
//!
//! Adding a figure: a [`Figure`] variant (its name and title are in `lessons::fields`),
//! its builder here (what [`describe`] calls for it) and its words in [`words`] (key,
//! axes, values, paragraph); every match on `Figure` is exhaustive, so the compiler names
//! each place, and both renderers draw the new figure without a change. Adding a
//! labelled mark: push an [`Item::Label`] (drawn on screen) or a [`Plot::markers`] entry
//! (a caret and a sentence under the printed plot) in the figure's builder. The label's
//! [`At`] says where it wants to be and on which side; [`place`] turns that into the cell
//! it gets, so that no label covers a curve, a line or another label, with the same rules
//! for every figure (a label of a vertical guide with no room is left out: the key names
//! the guides in order).
//!
//! The printed plots keep `textplots` (braille) and a small ASCII grid
//! (`plain::chart`) rather than drawing the screen's ratatui canvas into a buffer. What
//! was written twice was never the putting down of dots — each renderer has a few dozen
//! lines of that — but what to draw: ranges, guides, marks, labels and wording, which now
//! live here once. The two layouts differ on purpose (the screen labels guides inside
//! the plot and keeps a key under it; the page gives the ranges at the ends of the axes
//! and a caret with a sentence under each marked value), and drawing the page through
//! the canvas would have kept both layouts while changing every printed plot and the
//! ASCII output for no line of code saved.
//!
//! Direction: `bode`, `ghost`, `phase_plane`, `place`, `sweep`, `wings` ← `words` ← `energy`

pub mod bode;
pub mod energy;
pub mod ghost;
pub mod phase_plane;
pub mod place;
pub mod sweep;
pub mod wings;
pub mod words;

use crate::format::num;
pub use crate::lessons::Figure;
use crate::model::{Analysis, Curves, DampingCase};
use std::f64::consts::{FRAC_PI_2, PI};

/// Unit of frequencies in the text.
pub const PER_S: &str = "s⁻¹";

/// The plots' headroom over the largest |X|, so the curve never touches the frame.
pub const HEADROOM: f64 = 1.15;

/// The moment a figure is drawn at: the animation's time, and whether it plays.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Moment {
    pub t: f64,
    pub playing: bool,
}

impl Moment {
    /// t = 0, still: what the page shows.
    pub const START: Moment = Moment {
        t: 0.0,
        playing: false,
    };
}

/// Everything one figure shows, ready for either renderer.
#[derive(Debug, Clone, PartialEq)]
pub struct Description {
    pub figure: Figure,
    pub picture: Picture,
    /// Short lines of the values the picture shows (under the figure on screen, after it
    /// on the page).
    pub caption: Vec<String>,
    /// A key to the marks, drawn with the renderer's own symbols (screen only; the page
    /// says it in [`Description::axes`]).
    pub legend: Vec<(Pen, &'static str)>,
    /// The figure follows the animation (the screen says how to start and stop it).
    pub animated: bool,
    /// How to read a plot's axes and marks, in words.
    pub axes: Option<String>,
    /// The labelled values of a drawing, as (label, value).
    pub values: Vec<(String, String)>,
    /// One paragraph on what the figure shows for these parameters.
    pub paragraph: String,
    /// The figure's key numbers in a few short lines, said in its place where the screen
    /// has no room to draw it truthfully (filled by [`describe`]: the caption, or lines
    /// of the figure's own where its caption leaves the numbers to the picture).
    pub numbers: Vec<String>,
}

impl Description {
    /// A still plot with a key line, its axes in words and its paragraph: no legend and
    /// no labelled values (the energy, power and Bode figures).
    pub fn still_plot(
        figure: Figure,
        plot: Plot,
        caption: Vec<String>,
        axes: String,
        paragraph: String,
    ) -> Description {
        Description {
            figure,
            picture: Picture::Plot(plot),
            caption,
            legend: Vec::new(),
            animated: false,
            axes: Some(axes),
            values: Vec::new(),
            paragraph,
            numbers: Vec::new(),
        }
    }
}

/// What is drawn.
#[derive(Debug, Clone, PartialEq)]
pub enum Picture {
    /// A plot against axes.
    Plot(Plot),
    /// A drawing in its own units (bounds before any fitting).
    Drawing(Drawing),
    /// Nothing can be drawn: a sentence says why (a triangle shrunk to a point).
    Note(String),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Plot {
    pub x: Axis,
    pub y: Axis,
    /// In drawing order: later items are drawn over earlier ones.
    pub items: Vec<Item>,
    /// Values marked under a printed plot, each with a caret and a sentence.
    pub markers: Vec<(f64, String)>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Range shown (low, high).
    pub range: [f64; 2],
    /// Tick positions and labels on screen.
    pub ticks: Vec<(f64, String)>,
    /// What the axis measures, with its unit (screen).
    pub name: &'static str,
    /// Labels of the range's ends, with units (page).
    pub ends: [String; 2],
}

#[derive(Debug, Clone, PartialEq)]
pub struct Drawing {
    pub x: [f64; 2],
    pub y: [f64; 2],
    /// One unit is as long across as up (the renderer widens a range to keep it so).
    pub to_scale: bool,
    pub items: Vec<Item>,
}

/// How a mark is made.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pen {
    /// The main curve: a fine line.
    Line,
    /// Guides and secondary marks: dots.
    Dots,
    /// The steady state x_p: round dots.
    Steady,
    /// The transient's envelope: small dots.
    Envelope,
    /// A second line beside the main one (the damper's work beside the kinetic energy):
    /// crosses, so the two are told apart without colour.
    Cross,
    /// A ghost kept to compare against (see [`ghost`]): its own character, so it is
    /// told apart without colour.
    Ghost,
}

/// What a mark stands for, which a renderer turns into a colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ink {
    Curve,
    Companion,
    Guide,
    /// The student's own value (ω, the time of the animation).
    Current,
    Text,
    /// A ghost kept to compare against: dimmed.
    Ghost,
}

/// Where an item appears.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Show {
    Both,
    /// On screen only (short labels sit beside it there).
    Screen,
    /// On the page only (a caret sentence names it there).
    Page,
}

/// A coordinate, or an edge of the range finally shown.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Coord {
    At(f64),
    Low,
    High,
}

/// Where a label goes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum At {
    /// A point, moved by whole or part cells (columns right, rows up).
    Nudged {
        x: Coord,
        y: Coord,
        cols: f64,
        rows: f64,
    },
    /// Beside a vertical line at x, from `rows` rows under the top of a plot (or, when
    /// negative, −`rows` rows above its bottom) down the line (then up it), on whichever
    /// side of it is free and touches no other mark: else it is left out, and the key
    /// names the lines in order.
    UnderTop { x: f64, rows: f64 },
    /// Beside the point (x, y) on the side (right, up), each −1, 0 or 1 (0: centred on
    /// it or on its row); moved further out on that side, never across, when taken.
    Beside {
        x: Coord,
        y: Coord,
        right: i8,
        up: i8,
    },
    /// Exactly on the point (x, y), over any guide there: a root's ×. A point off an
    /// axis (x ≠ 0 or y ≠ 0) never lands on the axis's column or row, so a decaying
    /// root never reads as one on the imaginary axis.
    Mark { x: f64, y: f64 },
}

impl At {
    pub fn point(x: f64, y: f64) -> At {
        At::Nudged {
            x: Coord::At(x),
            y: Coord::At(y),
            cols: 0.0,
            rows: 0.0,
        }
    }

    pub fn beside(x: f64, y: f64, right: i8, up: i8) -> At {
        At::Beside {
            x: Coord::At(x),
            y: Coord::At(y),
            right,
            up,
        }
    }

    pub fn nudged(x: f64, y: f64, cols: f64, rows: f64) -> At {
        At::Nudged {
            x: Coord::At(x),
            y: Coord::At(y),
            cols,
            rows,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum Item {
    /// A dotted straight guide; an end at [`Coord::Low`] or [`Coord::High`] reaches the
    /// edge of the range finally shown.
    Guide {
        from: (Coord, Coord),
        to: (Coord, Coord),
        /// How many steps between dots along it.
        steps: usize,
        pen: Pen,
        ink: Ink,
        show: Show,
    },
    /// Samples joined into a line, or drawn as dots.
    Curve {
        points: Vec<(f64, f64)>,
        pen: Pen,
        ink: Ink,
    },
    /// Points not joined.
    Points {
        points: Vec<(f64, f64)>,
        pen: Pen,
        ink: Ink,
    },
    Segment {
        from: (f64, f64),
        to: (f64, f64),
        ink: Ink,
    },
    Circle {
        centre: (f64, f64),
        radius: f64,
        pen: Pen,
        ink: Ink,
    },
    Label {
        at: At,
        text: String,
        /// The text in ASCII when a plain transliteration would not do.
        ascii: Option<&'static str>,
        /// Highlighted (the student's ω, φ, a root).
        accent: bool,
    },
}

impl Item {
    fn label(at: At, text: &str) -> Item {
        Item::Label {
            at,
            text: text.to_string(),
            ascii: None,
            accent: false,
        }
    }

    fn accent(at: At, text: &str) -> Item {
        Item::Label {
            at,
            text: text.to_string(),
            ascii: None,
            accent: true,
        }
    }

    fn guide(from: (f64, f64), to: (f64, f64), steps: usize, ink: Ink, show: Show) -> Item {
        Item::Guide {
            from: (Coord::At(from.0), Coord::At(from.1)),
            to: (Coord::At(to.0), Coord::At(to.1)),
            steps,
            pen: Pen::Dots,
            ink,
            show,
        }
    }
}

/// `fig` for the parameters `a` and their curves `c`, at the animation's moment `m`.
pub fn describe(fig: Figure, a: &Analysis, c: &Curves, m: Moment) -> Description {
    // The energy, Bode and wings figures are described whole in their own modules.
    let mut d = match fig {
        Figure::Energy => energy::energy_figure(a, c, m),
        Figure::Power => energy::power_figure(a, c),
        Figure::Bode => bode::gain_figure(a),
        Figure::BodePhase => bode::phase_figure(a),
        Figure::Wings => wings::describe(a, c, m),
        Figure::PhasePlane => phase_plane::figure(a, c),
        Figure::Wing
        | Figure::Displacement
        | Figure::Amplitude
        | Figure::Phase
        | Figure::PhaseTriangle
        | Figure::Roots => {
            let picture = match fig {
                Figure::Wing => wing(a, c, m),
                Figure::Displacement => Picture::Plot(displacement(a, c, m)),
                Figure::Amplitude => Picture::Plot(amplitude(a, c)),
                Figure::Phase => Picture::Plot(phase(a, c)),
                Figure::PhaseTriangle => triangle(a),
                _ => roots(a),
            };
            Description {
                figure: fig,
                picture,
                caption: words::caption(fig, a, m),
                legend: match fig {
                    Figure::Displacement => vec![
                        (Pen::Line, "X(t)"),
                        (Pen::Steady, "x_p"),
                        (Pen::Envelope, "±envelope of x_c"),
                    ],
                    _ => Vec::new(),
                },
                animated: fig == Figure::Wing,
                axes: words::axes(fig, a, c),
                values: words::values(fig, a),
                paragraph: words::description(fig, a, c),
                numbers: Vec::new(),
            }
        }
    };
    d.numbers = words::numbers(&d, a, c);
    typeset(d)
}

/// Every string of `d` with one minus sign ([`crate::text::typeset`]), so the screen and
/// the page write −0.4066 alike, in the words and on the axes (ASCII turns it back to -).
fn typeset(mut d: Description) -> Description {
    use crate::text::typeset as ts;
    let each = |v: &mut Vec<String>| v.iter_mut().for_each(|s| *s = ts(s));
    each(&mut d.caption);
    each(&mut d.numbers);
    d.axes = d.axes.as_deref().map(ts);
    d.paragraph = ts(&d.paragraph);
    for (l, v) in &mut d.values {
        *l = ts(l);
        *v = ts(v);
    }
    let label = |items: &mut Vec<Item>| {
        for item in items {
            if let Item::Label { text, .. } = item {
                *text = ts(text);
            }
        }
    };
    match &mut d.picture {
        Picture::Plot(p) => {
            for axis in [&mut p.x, &mut p.y] {
                axis.ticks.iter_mut().for_each(|(_, l)| *l = ts(l));
                axis.ends.iter_mut().for_each(|l| *l = ts(l));
            }
            p.markers.iter_mut().for_each(|(_, l)| *l = ts(l));
            label(&mut p.items);
        }
        Picture::Drawing(dr) => label(&mut dr.items),
        Picture::Note(n) => *n = ts(n),
    }
    d
}

/// The drive frequency from 0 to the end of the frequency plots (A(ω) and φ(ω)).
fn omega_axis(c: &Curves) -> Axis {
    Axis {
        range: [0.0, c.omega_end],
        ticks: thirds(c.omega_end),
        name: "ω (s⁻¹)",
        ends: ["0".to_string(), format!("{} {PER_S}", num(c.omega_end))],
    }
}

/// The phase lag's axis, 0° to 180° with 90° marked: φ(ω) and the Bode phase plot share
/// it.
fn lag_axis() -> Axis {
    Axis {
        range: [0.0, PI],
        ticks: vec![
            (PI, "180°".into()),
            (FRAC_PI_2, "90°".into()),
            (0.0, "0°".into()),
        ],
        name: "",
        ends: ["0°".to_string(), "180°".to_string()],
    }
}

/// Ticks at 0, the middle and the end of a range starting at 0.
fn thirds(end: f64) -> Vec<(f64, String)> {
    vec![
        (0.0, "0".into()),
        (end / 2.0, num(end / 2.0)),
        (end, num(end)),
    ]
}

fn displacement(a: &Analysis, c: &Curves, m: Moment) -> Plot {
    let ym = c.x_max * HEADROOM;
    let envelope_up: Vec<(f64, f64)> = c.envelope.iter().step_by(4).copied().collect();
    let envelope_down: Vec<(f64, f64)> = envelope_up.iter().map(|&(t, e)| (t, -e)).collect();
    let settle = a.settling_time.filter(|&ts| ts > 0.0 && ts < c.t_end);
    let mut items = vec![
        Item::Guide {
            from: (Coord::At(0.0), Coord::At(0.0)),
            to: (Coord::At(c.t_end), Coord::At(0.0)),
            steps: 60,
            pen: Pen::Envelope,
            ink: Ink::Guide,
            show: Show::Both,
        },
        Item::Points {
            points: envelope_up,
            pen: Pen::Envelope,
            ink: Ink::Guide,
        },
        Item::Points {
            points: envelope_down,
            pen: Pen::Envelope,
            ink: Ink::Guide,
        },
        Item::Points {
            points: c.particular.iter().step_by(2).copied().collect(),
            pen: Pen::Steady,
            ink: Ink::Companion,
        },
        Item::Curve {
            points: c.displacement.clone(),
            pen: Pen::Line,
            ink: Ink::Curve,
        },
    ];
    if m.playing || m.t > 0.0 {
        items.push(Item::Segment {
            from: (m.t, -ym),
            to: (m.t, ym),
            ink: Ink::Current,
        });
    }
    if let Some(ts) = settle {
        items.push(Item::guide((ts, -ym), (ts, ym), 30, Ink::Guide, Show::Page));
    }
    Plot {
        x: Axis {
            range: [0.0, c.t_end],
            ticks: thirds(c.t_end),
            name: "t (s)",
            ends: ["0 s".to_string(), format!("{} s", num(c.t_end))],
        },
        y: Axis {
            range: [-ym, ym],
            ticks: vec![(ym, num(ym)), (0.0, "0 m".into()), (-ym, num(-ym))],
            name: "",
            ends: [format!("{} m", num(-ym)), format!("{} m", num(ym))],
        },
        items,
        markers: settle
            .map(|ts| {
                (
                    ts,
                    format!("t = {} s: the transient is under 1% of A", num(ts)),
                )
            })
            .into_iter()
            .collect(),
    }
}

/// The student's ω: a solid line from the axis to `top`, labelled at the top.
fn current_omega(items: &mut Vec<Item>, omega: f64, top: f64) {
    items.push(Item::Segment {
        from: (omega, 0.0),
        to: (omega, top),
        ink: Ink::Current,
    });
    items.push(Item::accent(
        At::UnderTop {
            x: omega,
            rows: 1.0,
        },
        "ω",
    ));
}

fn amplitude(a: &Analysis, c: &Curves) -> Plot {
    let top = c.a_max;
    // The frequency the page marks with a sentence, and the sentence.
    let marked = match (a.resonance.omega_r(), a.case()) {
        (Some(wr), _) if a.params.force == 0.0 => Some((
            wr,
            format!("ω_r = {} {PER_S}, where any drive would peak", num(wr)),
        )),
        (None, DampingCase::Undamped) if a.params.force == 0.0 => None,
        (Some(wr), _) => Some((
            wr,
            format!(
                "ω_r = {} {PER_S}, the peak (A = {} m)",
                num(wr),
                a.resonance.peak_amplitude().map_or("none".to_string(), num)
            ),
        )),
        (None, DampingCase::Undamped) if a.omega0 > 0.0 => Some((
            a.omega0,
            format!(
                "ω0 = {} {PER_S}: no damping, A is infinite here",
                num(a.omega0)
            ),
        )),
        _ => None,
    };
    let mut guides: Vec<(f64, &str)> = vec![(a.omega0, "ω0")];
    if let Some(wd) = a.damped_frequency {
        guides.push((wd, "ωd"));
    }
    if let Some(wr) = a.resonance.omega_r() {
        guides.push((wr, "ωr"));
    }
    let mut items = Vec::new();
    let mut on_page = false;
    for (i, &(w, label)) in guides.iter().enumerate() {
        // The page draws only the guide its caret sentence names.
        let page = !on_page && marked.as_ref().is_some_and(|(at, _)| *at == w);
        on_page |= page;
        let show = if page { Show::Both } else { Show::Screen };
        items.push(Item::guide((w, 0.0), (w, top), 24, Ink::Guide, show));
        items.push(Item::label(
            At::UnderTop {
                x: w,
                rows: i as f64 + 1.0,
            },
            label,
        ));
    }
    if let (Some(hp), Some(peak)) = (a.half_power, a.resonance.peak_amplitude())
        && let Some(lo) = hp.lower
    {
        let y = peak / std::f64::consts::SQRT_2;
        items.push(Item::guide(
            (lo, y),
            (hp.upper, y),
            30,
            Ink::Companion,
            Show::Screen,
        ));
        // The 3 dB points, named as the lesson names them, each beyond its end.
        items.push(Item::label(At::beside(lo, y, -1, 0), "ω₋"));
        items.push(Item::label(At::beside(hp.upper, y, 1, 0), "ω₊"));
    }
    items.push(Item::Curve {
        points: c.amplitude.clone(),
        pen: Pen::Line,
        ink: Ink::Curve,
    });
    current_omega(&mut items, a.params.omega, top);
    Plot {
        x: omega_axis(c),
        y: Axis {
            range: [0.0, top],
            ticks: vec![(top, num(top)), (0.0, "0 m".into())],
            name: "",
            ends: ["0 m".to_string(), format!("{} m", num(top))],
        },
        items,
        markers: marked.into_iter().collect(),
    }
}

fn phase(a: &Analysis, c: &Curves) -> Plot {
    let inside = a.omega0 > 0.0 && a.omega0 < c.omega_end;
    let what = if a.case() == DampingCase::Undamped {
        "φ jumps from 0 to 180°"
    } else {
        "φ = 90°"
    };
    let mut items = vec![
        Item::guide(
            (0.0, FRAC_PI_2),
            (c.omega_end, FRAC_PI_2),
            40,
            Ink::Guide,
            Show::Both,
        ),
        Item::guide(
            (a.omega0, 0.0),
            (a.omega0, PI),
            20,
            Ink::Guide,
            if inside { Show::Both } else { Show::Screen },
        ),
        Item::label(
            At::UnderTop {
                x: a.omega0,
                rows: -1.0,
            },
            "ω0",
        ),
        Item::Curve {
            points: c.phase.clone(),
            pen: Pen::Line,
            ink: Ink::Curve,
        },
    ];
    current_omega(&mut items, a.params.omega, PI);
    Plot {
        x: omega_axis(c),
        y: lag_axis(),
        items,
        markers: inside
            .then(|| {
                (
                    a.omega0,
                    format!("ω0 = {} {PER_S}, where {what}", num(a.omega0)),
                )
            })
            .into_iter()
            .collect(),
    }
}

fn triangle(a: &Analysis) -> Picture {
    let z = a.p_of_i_omega;
    let Some(phi) = a.phase() else {
        return Picture::Note(words::triangle(a));
    };
    let size = z.norm().max(f64::MIN_POSITIVE);
    let margin = 0.25 * size;
    let arc: Vec<(f64, f64)> = (0..=24)
        .map(|i| {
            let t = phi * f64::from(i) / 24.0;
            (0.22 * size * t.cos(), 0.22 * size * t.sin())
        })
        .collect();
    // Each label outside the triangle: the vertical leg's on the far side from the
    // origin, the hypotenuse's on the side away from the vertical leg.
    let acute = z.re >= 0.0;
    let items = vec![
        Item::Guide {
            from: (Coord::Low, Coord::At(0.0)),
            to: (Coord::High, Coord::At(0.0)),
            steps: 50,
            pen: Pen::Dots,
            ink: Ink::Guide,
            show: Show::Screen,
        },
        Item::Points {
            points: arc,
            pen: Pen::Dots,
            ink: Ink::Current,
        },
        Item::Segment {
            from: (0.0, 0.0),
            to: (z.re, 0.0),
            ink: Ink::Companion,
        },
        Item::Segment {
            from: (z.re, 0.0),
            to: (z.re, z.im),
            ink: Ink::Companion,
        },
        Item::Segment {
            from: (0.0, 0.0),
            to: (z.re, z.im),
            ink: Ink::Curve,
        },
        // Under the horizontal leg; beside the vertical one, away from the origin; above
        // the hypotenuse, on the side away from the vertical leg.
        Item::label(At::beside(z.re / 2.0, 0.0, 0, -1), "ω0²−ω²"),
        Item::label(
            At::beside(z.re, z.im / 2.0, if acute { 1 } else { -1 }, 0),
            "2pω",
        ),
        Item::label(
            At::beside(z.re / 2.0, z.im / 2.0, if acute { -1 } else { 1 }, 1),
            "|p(iω)|",
        ),
        // Last, by its arc: above the real axis like the angle it names.
        Item::accent(At::beside(0.2 * size * (phi / 2.0).cos(), 0.0, 0, 1), "φ"),
    ];
    Picture::Drawing(Drawing {
        x: [z.re.min(0.0) - margin, z.re.max(0.0) + margin],
        // Room under the real axis for the horizontal leg's label.
        y: [-0.3 * size, z.im.max(0.0) + 0.2 * size],
        to_scale: true,
        items,
    })
}

/// The largest of 1, 2 and 5 times a power of ten that is at most `v` (> 0).
fn round_below(v: f64) -> f64 {
    let p = 10f64.powf(v.log10().floor());
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|m| m * p)
        .find(|&t| t <= v * (1.0 + 1e-9))
        .unwrap_or(p)
}

/// The roots in the complex plane. Across and up have their own scales, chosen so that
/// roots far apart on the real axis stay apart (−0.41 and −21.8 land in their own
/// cells, in order), each stated by a tick on its axis.
fn roots(a: &Analysis) -> Picture {
    let [r1, r2] = a.roots.shown;
    let circle =
        matches!(a.case(), DampingCase::Underdamped | DampingCase::Undamped) && a.omega0 > 0.0;
    let radius = if circle { a.omega0 } else { 0.0 };
    let re_min = r1.re.min(r2.re).min(0.0).min(-radius);
    let im = r1.im.abs().max(r2.im.abs()).max(radius);
    let span = [-re_min, im, radius]
        .into_iter()
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    let span = if span > 0.0 { span } else { 1.0 };
    let left = re_min - 0.25 * span;
    let right = radius + 0.25 * span;
    let top = if im > 0.0 { 1.3 * im } else { 0.5 * span };
    let mut items = vec![
        Item::Guide {
            from: (Coord::Low, Coord::At(0.0)),
            to: (Coord::High, Coord::At(0.0)),
            steps: 60,
            pen: Pen::Dots,
            ink: Ink::Guide,
            show: Show::Screen,
        },
        Item::Guide {
            from: (Coord::At(0.0), Coord::Low),
            to: (Coord::At(0.0), Coord::High),
            steps: 30,
            pen: Pen::Dots,
            ink: Ink::Guide,
            show: Show::Screen,
        },
    ];
    if circle {
        items.push(Item::Circle {
            centre: (0.0, 0.0),
            radius: a.omega0,
            pen: Pen::Dots,
            ink: Ink::Guide,
        });
    }
    // Each root exactly on its point: on an axis when it is on it, off it when not.
    for r in [r1, r2] {
        items.push(Item::Label {
            at: At::Mark { x: r.re, y: r.im },
            text: "×".to_string(),
            ascii: Some("x"),
            accent: true,
        });
    }
    // Names beside the roots: right of a complex pair, above real roots.
    let real = r1.im == 0.0 && r2.im == 0.0;
    let (right_of, up) = if real { (0, 1) } else { (1, 0) };
    if r1 == r2 {
        items.push(Item::label(
            At::beside(r1.re, r1.im, right_of, up),
            "r1 = r2",
        ));
    } else {
        for (r, name) in [(r1, "r1"), (r2, "r2")] {
            items.push(Item::label(At::beside(r.re, r.im, right_of, up), name));
        }
    }
    // The axes' names, each on its own side: Re above the real axis at its right end,
    // Im right of the imaginary axis at its top.
    items.push(Item::label(
        At::Beside {
            x: Coord::High,
            y: Coord::At(0.0),
            right: -1,
            up: 1,
        },
        "Re",
    ));
    items.push(Item::label(
        At::Beside {
            x: Coord::At(0.0),
            y: Coord::High,
            right: 1,
            up: 0,
        },
        "Im",
    ));
    // The scales, counted from the axes' crossing at 0: a tick under the real axis (at
    // −ω0 where the circle is drawn), one beside the imaginary axis where a root is off
    // the real one; both in s⁻¹.
    let tick = if circle {
        a.omega0
    } else {
        round_below(-re_min.min(-f64::MIN_POSITIVE))
    };
    if tick.is_finite() && tick > 0.0 {
        items.push(Item::label(
            At::beside(-tick, 0.0, 0, -1),
            &format!("−{}", num(tick)),
        ));
    }
    if im > 0.0 {
        let up_tick = if circle { a.omega0 } else { round_below(im) };
        items.push(Item::label(
            At::beside(0.0, up_tick, 1, 0),
            &format!("{}i", num(up_tick)),
        ));
    }
    Picture::Drawing(Drawing {
        x: [left, right],
        y: [-top, top],
        to_scale: false,
        items,
    })
}

fn wing(a: &Analysis, c: &Curves, m: Moment) -> Picture {
    let t = m.t;
    let x = a.x(t);
    let drive = a.params.force * (a.params.omega * t).cos();
    // A schematic, not to scale: it fills the pane. The mass moves up to ±14 units; up
    // is positive x.
    let yc = 42.0 + 14.0 * (x / c.x_max).clamp(-1.2, 1.2);
    let (top, half) = (92.0, 8.0);
    let spring_x = 38.0;
    let damper_x = 62.0;
    let arrow = 14.0 * (drive / a.params.force.abs().max(f64::MIN_POSITIVE)).clamp(-1.0, 1.0);
    let mut items = Vec::new();
    let mut line = |x1: f64, y1: f64, x2: f64, y2: f64, ink: Ink| {
        items.push(Item::Segment {
            from: (x1, y1),
            to: (x2, y2),
            ink,
        });
    };
    // The wing root: a fixed bar with hatching.
    line(20.0, top, 80.0, top, Ink::Guide);
    for i in 0..7 {
        let x0 = 22.0 + 9.0 * f64::from(i);
        line(x0, top, x0 + 4.0, top + 4.0, Ink::Guide);
    }
    // Spring: a zigzag from the bar to the top of the mass.
    let bottom = yc + half;
    let n = 8;
    let mut prev = (spring_x, top);
    for i in 1..=n {
        let y = top - (top - bottom) * f64::from(i) / f64::from(n);
        let xz = if i == n {
            spring_x
        } else if i % 2 == 1 {
            spring_x - 4.0
        } else {
            spring_x + 4.0
        };
        line(prev.0, prev.1, xz, y, Ink::Curve);
        prev = (xz, y);
    }
    // Damper: a fixed cylinder and a piston on a rod from the mass.
    let cyl_bottom = 66.0;
    line(
        damper_x - 5.0,
        top,
        damper_x - 5.0,
        cyl_bottom,
        Ink::Companion,
    );
    line(
        damper_x + 5.0,
        top,
        damper_x + 5.0,
        cyl_bottom,
        Ink::Companion,
    );
    line(damper_x, top, damper_x, top - 4.0, Ink::Companion);
    let piston = (bottom + 12.0).min(top - 6.0);
    line(
        damper_x - 4.0,
        piston,
        damper_x + 4.0,
        piston,
        Ink::Companion,
    );
    line(damper_x, piston, damper_x, bottom, Ink::Companion);
    // The mass.
    let (l, r) = (28.0, 72.0);
    line(l, yc - half, r, yc - half, Ink::Text);
    line(l, yc + half, r, yc + half, Ink::Text);
    line(l, yc - half, l, yc + half, Ink::Text);
    line(r, yc - half, r, yc + half, Ink::Text);
    // The drive arrow, hung below the mass: points up when the drive pushes up.
    if arrow.abs() > 0.5 {
        let mid = yc - half - 10.0;
        let (tail, tip) = (mid - arrow / 2.0, mid + arrow / 2.0);
        line(50.0, tail, 50.0, tip, Ink::Current);
        let head = if arrow > 0.0 { -3.0 } else { 3.0 };
        line(50.0, tip, 47.0, tip + head, Ink::Current);
        line(50.0, tip, 53.0, tip + head, Ink::Current);
    }
    items.push(Item::label(At::point(82.0, 42.0), "- rest"));
    items.push(Item::label(
        At::point(spring_x - 12.0, (top + bottom) / 2.0),
        "k",
    ));
    items.push(Item::label(At::point(damper_x + 10.0, 80.0), "b"));
    items.push(Item::label(At::point(48.0, yc), "m"));
    items.push(Item::label(At::point(60.0, yc - half - 10.0), "F0 cos ωt"));
    Picture::Drawing(Drawing {
        x: [0.0, 100.0],
        y: [0.0, 100.0],
        to_scale: false,
        items,
    })
}
