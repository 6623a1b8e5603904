//! A frequency sweep on the figures (see `model::sweep`): on X(t) the swept motion so
//! far, against the steady amplitude A(ω(t)) it would have if the drive held still at
//! each moment's ω; on A(ω) the swing at each turning point against the ω of that
//! moment, over the steady curve, with the sweep's ω marked. Other figures say where
//! the sweep is shown.

use super::{
    At, Axis, Coord, Description, Figure, HEADROOM, Ink, Item, PER_S, Pen, Picture, Plot, Show,
};
use crate::format::num;
use crate::model::response::amplitude_at;
use crate::model::sweep::Sweep;
use crate::model::{Analysis, Curves};

/// The figures a sweep is drawn on.
pub fn drawn_on(fig: Figure) -> bool {
    matches!(fig, Figure::Displacement | Figure::Amplitude)
}

/// The sweep's frequencies for a wing: from 0.4 to 1.6 times its resonant frequency
/// (ω0 when it has no peak), within the A(ω) plot.
pub fn span(a: &Analysis, c: &Curves) -> (f64, f64) {
    let centre = a
        .resonance
        .omega_r()
        .or((a.omega0 > 0.0).then_some(a.omega0))
        .unwrap_or(if a.params.omega > 0.0 {
            a.params.omega
        } else {
            1.0
        });
    (0.4 * centre, (1.6 * centre).min(c.omega_end))
}

/// One line on where the sweep is: its ω now, its rate, and its largest swing so far
/// against the steady peak.
pub fn status(s: &Sweep, a: &Analysis) -> String {
    let peak = match s.peak() {
        Some((w, amp)) => format!("largest swing {} m at ω = {} {PER_S}", num(amp), num(w)),
        None => "no turning point yet".to_string(),
    };
    let steady = match (a.resonance.omega_r(), a.resonance.peak_amplitude()) {
        (Some(wr), Some(pa)) => format!(" (steady peak {} m at ω_r = {})", num(pa), num(wr)),
        _ => String::new(),
    };
    let state = if s.done() { "swept" } else { "sweeping" };
    format!(
        "{state} ω {} → {} {PER_S} at {} s⁻²: ω = {}; {peak}{steady}",
        num(s.from),
        num(s.to),
        num(s.rate),
        num(s.omega()),
    )
}

/// `d` (the figure for the wing being swept) with the sweep drawn on it.
pub fn overlay(mut d: Description, s: &Sweep, a: &Analysis) -> Description {
    let line = status(s, a);
    match (d.figure, &mut d.picture) {
        (Figure::Displacement, _) => {
            d.picture = Picture::Plot(displacement(s, a));
            d.legend = vec![
                (Pen::Line, "x(t) swept"),
                (Pen::Steady, "±A(ω(t)), steady at each ω"),
            ];
            d.caption = vec![line.clone()];
            d.numbers = vec![line];
        }
        (Figure::Amplitude, Picture::Plot(p)) => {
            let top = s.envelope.iter().map(|e| e.1).fold(p.y.range[1], f64::max);
            p.y.range[1] = top;
            p.items.push(Item::Curve {
                points: s.envelope.clone(),
                pen: Pen::Envelope,
                ink: Ink::Current,
            });
            let w = s.omega();
            p.items.push(Item::Segment {
                from: (w, 0.0),
                to: (w, top),
                ink: Ink::Current,
            });
            p.items.push(Item::Label {
                at: At::UnderTop { x: w, rows: 0.0 },
                text: "ω(t)".to_string(),
                ascii: None,
                accent: true,
            });
            d.legend = vec![(Pen::Line, "steady A(ω)"), (Pen::Envelope, "swept swing")];
            d.caption.insert(0, line.clone());
            d.numbers.insert(0, line);
        }
        _ => {
            let line = format!("{line} (drawn on X(t) and A(ω))");
            d.caption.insert(0, line.clone());
            d.numbers.insert(0, line);
        }
    }
    d
}

fn displacement(s: &Sweep, a: &Analysis) -> Plot {
    let end = s.duration();
    let steady = |t: f64| {
        amplitude_at(a.force_per_mass, a.p, a.omega0_sq, s.omega_at(t)).unwrap_or(f64::INFINITY)
    };
    // The steady amplitude along the sweep, where it is finite.
    let guide: Vec<(f64, f64)> = (0..=160)
        .map(|i| end * f64::from(i) / 160.0)
        .map(|t| (t, steady(t)))
        .filter(|q| q.1.is_finite())
        .collect();
    let biggest = guide
        .iter()
        .map(|q| q.1)
        .chain(s.trace.iter().map(|q| q.1.abs()))
        .fold(0.0, f64::max);
    let ym = if biggest > 0.0 {
        biggest * HEADROOM
    } else {
        1.0
    };
    let below: Vec<(f64, f64)> = guide.iter().map(|&(t, v)| (t, -v)).collect();
    let items = vec![
        Item::Guide {
            from: (Coord::At(0.0), Coord::At(0.0)),
            to: (Coord::At(end), Coord::At(0.0)),
            steps: 60,
            pen: Pen::Envelope,
            ink: Ink::Guide,
            show: Show::Both,
        },
        Item::Points {
            points: guide,
            pen: Pen::Steady,
            ink: Ink::Companion,
        },
        Item::Points {
            points: below,
            pen: Pen::Steady,
            ink: Ink::Companion,
        },
        Item::Curve {
            points: s.trace.clone(),
            pen: Pen::Line,
            ink: Ink::Curve,
        },
        Item::Segment {
            from: (s.t, -ym),
            to: (s.t, ym),
            ink: Ink::Current,
        },
    ];
    Plot {
        x: Axis {
            range: [0.0, end],
            ticks: vec![
                (0.0, "0".into()),
                (end / 2.0, num(end / 2.0)),
                (end, num(end)),
            ],
            name: "t (s)",
            ends: ["0 s".to_string(), format!("{} s", num(end))],
        },
        y: Axis {
            range: [-ym, ym],
            ticks: vec![(ym, num(ym)), (0.0, "0".into()), (-ym, num(-ym))],
            name: "",
            ends: [format!("{} m", num(-ym)), format!("{} m", num(ym))],
        },
        items,
        markers: Vec::new(),
    }
}
