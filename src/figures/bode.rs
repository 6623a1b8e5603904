//! The Bode plots, described whole (picture and words): the gain in decibels and the
//! phase lag, both against log10 ω over two decades around ω0.

use super::{At, Axis, Coord, Description, Ink, Item, PER_S, Pen, Plot, Show, current_omega};
use crate::format::{degrees, num, sig};
use crate::lessons::Figure;
use crate::model::Analysis;
use crate::model::energy::gain_db;
use std::f64::consts::{FRAC_PI_2, PI};

/// Samples along each curve.
const SAMPLES: usize = 240;
/// Highest gain drawn, in dB: an undamped peak is cut here.
const CEILING: f64 = 40.0;

/// The frequency the two decades are centred on: ω0, or with no spring the corner
/// 2p = b/m where the damper's term meets the mass's, or else the drive's ω.
pub fn centre(a: &Analysis) -> f64 {
    [a.omega0, 2.0 * a.p, a.params.omega, 1.0]
        .into_iter()
        .find(|&w| w > 0.0 && w.is_finite())
        .unwrap_or(1.0)
}

/// log10 of the ends of the frequency axis: a decade either side of the centre.
fn span(a: &Analysis) -> [f64; 2] {
    let c = centre(a).log10();
    [c - 1.0, c + 1.0]
}

fn log_axis(a: &Analysis) -> Axis {
    let [lo, hi] = span(a);
    let mid = (lo + hi) / 2.0;
    let w = |l: f64| 10f64.powf(l);
    Axis {
        range: [lo, hi],
        ticks: [lo, mid, hi].into_iter().map(|l| (l, num(w(l)))).collect(),
        name: "ω (s⁻¹, log)",
        ends: [
            format!("{} {PER_S}", num(w(lo))),
            format!("{} {PER_S}", num(w(hi))),
        ],
    }
}

fn samples(a: &Analysis) -> impl Iterator<Item = f64> {
    let [lo, hi] = span(a);
    let mut ls: Vec<f64> = (0..=SAMPLES)
        .map(|i| lo + (hi - lo) * i as f64 / SAMPLES as f64)
        .collect();
    for w in [a.omega0, a.resonance.omega_r().unwrap_or(0.0)] {
        if w > 0.0 && w.log10() > lo && w.log10() < hi {
            ls.push(w.log10());
        }
    }
    ls.sort_by(f64::total_cmp);
    ls.into_iter()
}

/// What the gain is measured against, for the words.
fn reference(a: &Analysis) -> &'static str {
    if a.params.stiffness > 0.0 {
        "20·log10(A/A(0)), with A(0) = F0/k the static deflection"
    } else {
        "20·log10(1/|p(iω)|) in dB relative to 1 s² (A per unit of F0/m), since with no \
         spring there is no static deflection A(0) to compare with"
    }
}

fn db(x: f64) -> String {
    format!("{} dB", sig(x, 3))
}

/// The gain figure.
pub fn gain_figure(a: &Analysis) -> Description {
    let [lo, hi] = span(a);
    let curve: Vec<(f64, f64)> = samples(a)
        .filter_map(|l| gain_db(a, 10f64.powf(l)).map(|g| (l, g.min(CEILING))))
        .filter(|(_, g)| g.is_finite())
        .collect();
    // The high-frequency asymptote: A·(k/F0) → ω0²/ω², −40 dB a decade.
    let top_ref = if a.params.stiffness > 0.0 {
        a.omega0_sq
    } else {
        1.0
    };
    let asymptote = |l: f64| 20.0 * top_ref.log10() - 40.0 * l;
    let peak = a
        .resonance
        .omega_r()
        .filter(|w| w.log10() > lo && w.log10() < hi)
        .and_then(|w| gain_db(a, w).map(|g| (w, g)));
    let highest = curve.iter().map(|p| p.1).fold(0.0, f64::max);
    let lowest = curve.iter().map(|p| p.1).fold(0.0, f64::min);
    let top = (highest / 10.0).floor() * 10.0 + 10.0;
    let bottom = ((lowest - 3.0) / 10.0).floor() * 10.0;
    let start = if a.omega0 > 0.0 {
        a.omega0.log10()
    } else {
        (lo + hi) / 2.0
    };
    let n = 40;
    let asym: Vec<(f64, f64)> = (0..=n)
        .map(|i| start + (hi - start) * f64::from(i) / f64::from(n))
        .map(|l| (l, asymptote(l)))
        .filter(|&(_, g)| g <= top && g >= bottom)
        .collect();
    let mut items = vec![
        Item::guide((lo, 0.0), (hi, 0.0), 40, Ink::Guide, Show::Both),
        Item::Points {
            points: asym,
            pen: Pen::Steady,
            ink: Ink::Companion,
        },
    ];
    let mut markers = Vec::new();
    if a.omega0 > 0.0 {
        let l0 = a.omega0.log10();
        items.push(Item::guide(
            (l0, bottom),
            (l0, top),
            20,
            Ink::Guide,
            Show::Both,
        ));
        items.push(Item::label(
            At::Nudged {
                x: Coord::At(l0),
                y: Coord::Low,
                cols: 1.0,
                rows: 1.0,
            },
            "ω0",
        ));
        markers.push((
            l0,
            match gain_db(a, a.omega0) {
                Some(g) => format!(
                    "ω0 = {} {PER_S}: the asymptotes meet; the gain here is {}",
                    num(a.omega0),
                    db(g)
                ),
                None => format!(
                    "ω0 = {} {PER_S}: no damping, the gain is infinite",
                    num(a.omega0)
                ),
            },
        ));
    }
    if let Some((wr, g)) = peak {
        items.push(Item::accent(
            At::nudged(wr.log10(), g.min(top), -6.0, 1.0),
            "peak",
        ));
        markers.push((
            wr.log10(),
            format!("ω_r = {} {PER_S}: the peak, {}", num(wr), db(g)),
        ));
    }
    items.push(Item::Curve {
        points: curve,
        pen: Pen::Line,
        ink: Ink::Curve,
    });
    let w = a.params.omega;
    if w > 0.0 && w.log10() > lo && w.log10() < hi {
        items.push(Item::Segment {
            from: (w.log10(), bottom),
            to: (w.log10(), top),
            ink: Ink::Current,
        });
        items.push(Item::accent(At::point(w.log10(), top), "ω"));
    }
    let plot = Plot {
        x: log_axis(a),
        y: Axis {
            range: [bottom, top],
            ticks: vec![(top, db(top)), (0.0, "0 dB".into()), (bottom, db(bottom))],
            name: "",
            ends: [db(bottom), db(top)],
        },
        items,
        markers,
    };
    let mut key = Vec::new();
    if let Some((wr, g)) = peak {
        key.push(format!("peak {} at ω_r = {}", db(g), num(wr)));
    }
    if a.omega0 > 0.0 {
        key.push(format!(
            "{} at ω0 = {}",
            gain_db(a, a.omega0).map_or("∞ dB".to_string(), db),
            num(a.omega0)
        ));
    }
    key.push(format!(
        "ω = {}: {}",
        num(w),
        gain_db(a, w).map_or("unbounded".to_string(), db)
    ));
    key.push(if a.params.stiffness > 0.0 {
        "dB re A(0) = F0/k".to_string()
    } else {
        "dB re 1 s² (no spring, no A(0))".to_string()
    });
    let axes = format!(
        "Across: drive frequency ω on a log scale from {} to {} {PER_S}, two decades. Up: the \
         gain {}, from {} to {}; the dashed line is 0 dB, the dots the −40 dB/decade \
         asymptote{}.",
        num(10f64.powf(lo)),
        num(10f64.powf(hi)),
        reference(a),
        db(bottom),
        db(top),
        if a.omega0 > 0.0 {
            ", and the dotted line marks ω0"
        } else {
            ""
        }
    );
    Description::still_plot(
        Figure::Bode,
        plot,
        vec![key.join(", ")],
        axes,
        gain_words(a, peak),
    )
}

fn gain_words(a: &Analysis, peak: Option<(f64, f64)>) -> String {
    let mut s = format!(
        "A Bode plot draws the gain in decibels, {}, against log10 ω, so a power law is a \
         straight line. ",
        reference(a)
    );
    if a.params.stiffness > 0.0 {
        s.push_str(&format!(
            "Well below ω0 = {} {PER_S} the spring takes the force and the gain is 0 dB; \
             well above it the mass does, A falls like 1/ω², and the curve runs down the \
             asymptote at −40 dB per decade, which meets 0 dB at ω0.",
            num(a.omega0)
        ));
    } else if a.p > 0.0 {
        s.push_str(
            "With no spring the gain falls from the start: like 1/ω (−20 dB a decade) below \
             2p, where the damper takes the force, and like 1/ω² (−40 dB a decade) above, \
             where the mass does.",
        );
    } else {
        s.push_str(
            "With neither spring nor damper only the mass takes the force: the gain is 1/ω², \
             a straight line falling 40 dB a decade at every ω.",
        );
    }
    match (peak, a.params.damping > 0.0, gain_db(a, a.omega0)) {
        (_, false, _) if a.omega0 > 0.0 => s.push_str(
            " With no damping the gain is infinite at ω0: the curve is cut at +40 dB there.",
        ),
        (Some((wr, g)), _, Some(g0)) => s.push_str(&format!(
            " The peak, {} at ω_r = {} {PER_S}, stands above the asymptotes; at ω0 the gain \
             is {} = 20·log10 Q, with Q = {}.",
            db(g),
            num(wr),
            db(g0),
            a.quality_factor.map_or("none".to_string(), num)
        )),
        (None, true, Some(g0)) if a.omega0 > 0.0 => s.push_str(&format!(
            " This wing has no peak: the damping is heavy (2p² ≥ ω0²), and the gain at ω0 \
             is {}, below 0 dB.",
            db(g0)
        )),
        _ => {}
    }
    s
}

/// The phase figure: φ against log10 ω, 90° at ω0.
pub fn phase_figure(a: &Analysis) -> Description {
    let [lo, hi] = span(a);
    let curve: Vec<(f64, f64)> = samples(a).map(|l| (l, a.phase_at(10f64.powf(l)))).collect();
    let mut items = vec![
        Item::guide((lo, FRAC_PI_2), (hi, FRAC_PI_2), 40, Ink::Guide, Show::Both),
        Item::Curve {
            points: curve,
            pen: Pen::Line,
            ink: Ink::Curve,
        },
    ];
    let mut markers = Vec::new();
    if a.omega0 > 0.0 {
        let l0 = a.omega0.log10();
        items.insert(
            1,
            Item::guide((l0, 0.0), (l0, PI), 20, Ink::Guide, Show::Both),
        );
        items.insert(2, Item::label(At::point(l0, PI * 0.08), "ω0"));
        markers.push((
            l0,
            if a.params.damping > 0.0 {
                format!("ω0 = {} {PER_S}, where φ = 90°", num(a.omega0))
            } else {
                format!(
                    "ω0 = {} {PER_S}, where φ jumps from 0 to 180°",
                    num(a.omega0)
                )
            },
        ));
    }
    let w = a.params.omega;
    if w > 0.0 && w.log10() > lo && w.log10() < hi {
        current_omega(&mut items, w.log10(), PI);
    }
    let plot = Plot {
        x: log_axis(a),
        y: super::lag_axis(),
        items,
        markers,
    };
    let at = |f: f64| degrees(a.phase_at(f * centre(a)));
    let here = match a.phase() {
        Some(phi) => format!("ω = {}: {}", num(w), degrees(phi)),
        // p(iω) = 0: b = 0 at ω0 > 0, where φ jumps; or k = 0 at ω = 0, where φ is not
        // defined (with a damper it tends to 90° as ω → 0).
        None if a.omega0 > 0.0 => format!("ω = {} = ω0, where φ jumps", num(w)),
        None if a.p > 0.0 => format!(
            "ω = {}: p(iω) = 0, so φ has no value (it tends to 90° as ω → 0)",
            num(w)
        ),
        None => format!("ω = {}: p(iω) = 0, so φ has no value", num(w)),
    };
    let key = if a.omega0 > 0.0 && a.params.damping == 0.0 {
        format!(
            "φ = 0° below ω0 = {}, 180° above: a jump; {here}",
            num(a.omega0)
        )
    } else if a.omega0 == 0.0 && a.p == 0.0 {
        format!("φ = 180° at every ω > 0; {here}")
    } else {
        format!(
            "φ = {} a decade below, {} at {}, {} a decade above; {here}",
            at(0.1),
            at(1.0),
            if a.omega0 > 0.0 { "ω0" } else { "2p" },
            at(10.0),
        )
    };
    let axes = format!(
        "Across: drive frequency ω on a log scale from {} to {} {PER_S}. Up: phase lag φ \
         from 0° to 180°, the dashed line at 90°{}.",
        num(10f64.powf(lo)),
        num(10f64.powf(hi)),
        if a.omega0 > 0.0 {
            "; the dotted line marks ω0"
        } else {
            ""
        }
    );
    let paragraph = if a.omega0 > 0.0 && a.params.damping > 0.0 {
        format!(
            "On a log scale the phase lag is symmetric about ω0 = {} {PER_S}, where it is \
             90° exactly: {} a decade below, {} a decade above. The lighter the damping, the \
             sharper the step from 0° to 180°. (A Bode plot often draws −φ, the phase of the \
             response relative to the drive; this one draws the lag φ, as the tutor does \
             everywhere.)",
            num(a.omega0),
            at(0.1),
            at(10.0)
        )
    } else if a.omega0 > 0.0 {
        format!(
            "With no damping the lag is 0° below ω0 = {} {PER_S} and 180° above it: the step \
             is a jump.",
            num(a.omega0)
        )
    } else if a.p > 0.0 {
        "With no spring ω0 = 0: the lag is over 90° at every ω > 0, 135° at 2p, rising \
         towards 180° above it."
            .to_string()
    } else {
        "With neither spring nor damper ω0 = 0 and p = 0: only the mass takes the force, and \
         the wing moves exactly against the drive, φ = 180° at every ω > 0."
            .to_string()
    };
    Description::still_plot(Figure::BodePhase, plot, vec![key], axes, paragraph)
}

#[cfg(test)]
mod tests {
    use crate::figures::{Figure, Item, Moment, Picture, describe};
    use crate::model::{Analysis, Curves, Params};

    /// Every regime, including the extreme scales: the energy, power and Bode figures
    /// have words without broken numbers, and every point they draw is finite and inside
    /// the plot's range.
    #[test]
    fn the_new_figures_in_every_regime_draw_finite_points_and_read_clean() {
        let all: Vec<Params> = crate::model::regimes::audit()
            .into_iter()
            .map(|(_, p)| p)
            .collect();
        for p in all {
            let a = Analysis::new(&p);
            let c = Curves::new(&a);
            for fig in [
                Figure::Energy,
                Figure::Power,
                Figure::Bode,
                Figure::BodePhase,
            ] {
                let d = describe(
                    fig,
                    &a,
                    &c,
                    Moment {
                        t: 1.0,
                        playing: true,
                    },
                );
                let words = format!(
                    "{} {:?} {}",
                    d.paragraph,
                    d.caption,
                    d.axes.clone().unwrap_or_default()
                );
                for bad in ["NaN", "inf ", "inf,", "undefined", "none"] {
                    assert!(!words.contains(bad), "{fig:?} {p:?}: {bad} in {words}");
                }
                assert!(d.paragraph.len() > 60, "{fig:?} {p:?}");
                if let Picture::Plot(plot) = &d.picture {
                    let [x0, x1] = plot.x.range;
                    let [y0, y1] = plot.y.range;
                    assert!(x0 < x1 && y0 < y1, "{fig:?} {p:?}: {:?}", plot.y.range);
                    for item in &plot.items {
                        if let Item::Curve { points, .. } | Item::Points { points, .. } = item {
                            for &(x, y) in points {
                                assert!(x.is_finite() && y.is_finite(), "{fig:?} {p:?}");
                                assert!(y <= y1 + 1e-9 * y1.abs(), "{fig:?} {p:?}: {y} > {y1}");
                            }
                        }
                    }
                }
            }
        }
    }
}
