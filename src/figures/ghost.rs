//! A ghost to compare: the same figure described for values kept earlier, its curves
//! laid under the current figure's in [`Pen::Ghost`] and [`Ink::Ghost`] (a character of
//! their own and a dimmed colour), the ranges widened to hold both, and a key line
//! naming what differs ("ghost: b = 1800 kg/s"). Any renderer that draws a
//! [`Description`] draws the ghost with it.

use super::{Axis, Description, Drawing, Figure, Ink, Item, Pen, Picture, Plot};
use crate::format::num;
use crate::model::{Param, Params};

/// The ghost's values that differ from `now`'s, as "b = 1800 kg/s".
pub fn differences(ghost: &Params, now: &Params) -> Vec<String> {
    Param::ALL
        .iter()
        .filter(|&&p| ghost.get(p) != now.get(p))
        .map(|&p| format!("{} = {} {}", p.symbol(), num(ghost.get(p)), p.unit()))
        .collect()
}

/// The key line for the ghost: what differs, or that nothing does yet.
pub fn legend(ghost: &Params, now: &Params) -> String {
    let diff = differences(ghost, now);
    if diff.is_empty() {
        "ghost: the same values (change one to compare)".to_string()
    } else {
        format!("ghost: {}", diff.join(", "))
    }
}

/// The figures a ghost is drawn on: the plots of X(t) and against ω, and the drawings to
/// scale (the roots, the phase triangle). Not the energy account, whose three curves
/// share one scale with the damper's growing total, and not the wing and the wings:
/// schematics that move, where a second, still wing would say nothing.
pub fn drawn_on(fig: Figure) -> bool {
    matches!(
        fig,
        Figure::Displacement
            | Figure::Amplitude
            | Figure::Phase
            | Figure::PhaseTriangle
            | Figure::Roots
            | Figure::Power
            | Figure::Bode
            | Figure::BodePhase
            | Figure::PhasePlane
    )
}

/// The ghost's marks, taken from its own description: the main curves (and, on a
/// drawing, the triangle's sides), and each root's ×; a mark the current figure draws
/// exactly the same is left out (in its own character it would land a cell beside the
/// current curve and look like a difference).
fn marks(items: &[Item], now: &[Item]) -> Vec<Item> {
    let same = |points: &Vec<(f64, f64)>| {
        now.iter().any(|i| match i {
            Item::Curve { points: p, .. } | Item::Points { points: p, .. } => p == points,
            Item::Segment { from, to, .. } => *points == vec![*from, *to],
            _ => false,
        })
    };
    let ghost = |points: Vec<(f64, f64)>| Item::Curve {
        points,
        pen: Pen::Ghost,
        ink: Ink::Ghost,
    };
    items
        .iter()
        .filter_map(|item| match item {
            Item::Curve {
                points,
                ink: Ink::Curve,
                ..
            } => Some(ghost(points.clone())),
            Item::Segment {
                from,
                to,
                ink: Ink::Curve | Ink::Companion,
            } => Some(ghost(vec![*from, *to])),
            Item::Label {
                at: super::At::Mark { x, y },
                text,
                accent: true,
                ..
            } if text == "×" => Some(Item::Points {
                points: vec![(*x, *y)],
                pen: Pen::Ghost,
                ink: Ink::Ghost,
            }),
            _ => None,
        })
        .filter(|m| match m {
            Item::Curve { points, .. } => !same(points),
            _ => true,
        })
        .collect()
}

fn union(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0].min(b[0]), a[1].max(b[1])]
}

/// `axis` widened to hold `other`, with `other`'s tick and end label where it reaches
/// further.
fn widen(axis: &mut Axis, other: &Axis) {
    let [lo, hi] = axis.range;
    for (v, l) in &other.ticks {
        if *v < lo || *v > hi {
            axis.ticks.push((*v, l.clone()));
        }
    }
    if other.range[0] < lo {
        axis.ends[0] = other.ends[0].clone();
    }
    if other.range[1] > hi {
        axis.ends[1] = other.ends[1].clone();
    }
    axis.range = union(axis.range, other.range);
}

/// `now` with `ghost` (the same figure described for the kept values) drawn under it,
/// and the key naming the difference `key` (see [`legend`]).
pub fn overlay(mut now: Description, ghost: &Description, key: String) -> Description {
    // Where the figure is said in words, the ghost's values come first.
    now.numbers.insert(0, key.clone());
    if !drawn_on(now.figure) || ghost.figure != now.figure {
        now.caption.insert(
            0,
            format!("{key} (drawn on X(t), A(ω), φ(ω), P(ω), Bode, triangle, roots, phase plane)"),
        );
        return now;
    }
    let drawn = match (&mut now.picture, &ghost.picture) {
        (Picture::Plot(p), Picture::Plot(g)) => {
            let Plot { x, y, items, .. } = p;
            widen(x, &g.x);
            widen(y, &g.y);
            // Across, ticks are laid out left to right: one the ghost adds on the left
            // (a phase plane reaches below 0) goes first.
            x.ticks.sort_by(|a, b| a.0.total_cmp(&b.0));
            let ghost = marks(&g.items, items);
            items.splice(0..0, ghost);
            true
        }
        (Picture::Drawing(d), Picture::Drawing(g)) => {
            let Drawing { x, y, items, .. } = d;
            *x = union(*x, g.x);
            *y = union(*y, g.y);
            let ghost = marks(&g.items, items);
            items.splice(0..0, ghost);
            true
        }
        // A triangle shrunk to a point on either side: only the words compare.
        _ => false,
    };
    // A Bode gain is in dB re A(0) with a spring and re 1 s² without: when the two differ
    // the curves are not on one scale, and the key says what the ghost's is.
    let reference = |d: &Description| {
        d.caption
            .last()
            .and_then(|c| c.rfind("dB re").map(|i| c[i..].to_string()))
    };
    let key = match (now.figure, reference(&now), reference(ghost)) {
        (Figure::Bode, Some(mine), Some(its)) if mine != its => {
            let short = if its.contains("A(0)") {
                "re A(0)"
            } else {
                "re 1 s²"
            };
            format!("{key} (its dB {short})")
        }
        _ => key,
    };
    if drawn {
        // The entry ends in ':', so the screen writes the key's values after it on its line.
        now.legend.push((Pen::Ghost, "ghost:"));
        let values = key.strip_prefix("ghost: ").unwrap_or(&key).to_string();
        now.caption.insert(0, values);
    } else {
        now.caption.insert(0, key);
    }
    now
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figures::{Moment, describe};
    use crate::model::{Analysis, Curves};

    fn described(fig: Figure, p: &Params) -> Description {
        let a = Analysis::new(p);
        describe(fig, &a, &Curves::new(&a), Moment::START)
    }

    #[test]
    fn the_key_names_each_value_that_differs() {
        let was = Params::airplane_w();
        let now = Params {
            damping: 2400.0,
            ..was
        };
        assert_eq!(legend(&was, &now), "ghost: b = 1800 kg/s");
        let both = Params {
            force: 900.0,
            ..now
        };
        assert_eq!(legend(&was, &both), "ghost: b = 1800 kg/s, F0 = 1800 N");
        assert!(legend(&was, &was).contains("same values"));
    }

    #[test]
    fn the_ghost_curve_is_drawn_under_and_the_range_holds_both() {
        let was = Params::airplane_w();
        // Less damping: a taller peak than the current curve's.
        let now = Params {
            damping: 3600.0,
            ..was
        };
        let d = overlay(
            described(Figure::Amplitude, &now),
            &described(Figure::Amplitude, &was),
            legend(&was, &now),
        );
        let Picture::Plot(p) = &d.picture else {
            panic!("a plot")
        };
        let Some(Item::Curve { points, pen, .. }) = p.items.first() else {
            panic!("ghost first: {:?}", p.items.first())
        };
        assert_eq!(*pen, Pen::Ghost);
        let top = points.iter().map(|q| q.1).fold(0.0, f64::max);
        assert!(
            top <= p.y.range[1] && top > 0.35,
            "{top} in {:?}",
            p.y.range
        );
        assert!(d.legend.contains(&(Pen::Ghost, "ghost:")));
        assert_eq!(d.caption[0], "b = 1800 kg/s");
    }

    /// On the moving drawings the ghost is not drawn, and the key says where it is.
    #[test]
    fn the_wing_drawings_say_where_the_ghost_is_drawn() {
        let was = Params::airplane_w();
        let now = Params {
            damping: 2400.0,
            ..was
        };
        for fig in [Figure::Wing, Figure::Wings] {
            let d = overlay(
                described(fig, &now),
                &described(fig, &was),
                legend(&was, &now),
            );
            assert_eq!(
                d.caption[0],
                "ghost: b = 1800 kg/s (drawn on X(t), A(ω), φ(ω), P(ω), Bode, triangle, roots, phase plane)"
            );
            assert!(d.legend.iter().all(|(p, _)| *p != Pen::Ghost));
        }
    }

    /// The phase curve does not depend on ω: a ghost kept before ω changed matches it
    /// and draws nothing over it (the key still says what differs).
    #[test]
    fn a_ghost_the_same_as_the_curve_is_not_drawn() {
        let was = Params::airplane_w();
        let now = Params { omega: 3.5, ..was };
        let d = overlay(
            described(Figure::Phase, &now),
            &described(Figure::Phase, &was),
            legend(&was, &now),
        );
        let Picture::Plot(p) = &d.picture else {
            panic!("a plot")
        };
        let ghosts = p
            .items
            .iter()
            .filter(|i| {
                matches!(
                    i,
                    Item::Curve {
                        pen: Pen::Ghost,
                        ..
                    }
                )
            })
            .count();
        assert_eq!(ghosts, 0);
        assert!(d.caption[0].contains("ω = 2.646"), "{:?}", d.caption);
    }

    /// A ghost kept with a spring on the Bode gain of a wing without one: the two gains
    /// have different references, and the key says so.
    #[test]
    fn a_bode_ghost_on_another_reference_says_which() {
        let was = Params::airplane_w();
        let now = Params {
            stiffness: 0.0,
            omega: 1.0,
            ..was
        };
        let d = overlay(
            described(Figure::Bode, &now),
            &described(Figure::Bode, &was),
            legend(&was, &now),
        );
        assert!(
            d.caption[0] == "k = 8100 N/m, ω = 2.646 s⁻¹ (its dB re A(0))",
            "{:?}",
            d.caption
        );
        let same = overlay(
            described(
                Figure::Bode,
                &Params {
                    damping: 900.0,
                    ..was
                },
            ),
            &described(Figure::Bode, &was),
            legend(
                &was,
                &Params {
                    damping: 900.0,
                    ..was
                },
            ),
        );
        assert_eq!(same.caption[0], "b = 1800 kg/s");
    }

    #[test]
    fn every_curve_figure_gets_ghost_marks() {
        let was = Params::airplane_w();
        let now = Params {
            damping: 1200.0,
            omega: 3.5,
            ..was
        };
        for fig in [
            Figure::Displacement,
            Figure::Amplitude,
            Figure::Phase,
            Figure::PhaseTriangle,
            Figure::Roots,
            Figure::Power,
            Figure::Bode,
            Figure::BodePhase,
        ] {
            let d = overlay(
                described(fig, &now),
                &described(fig, &was),
                legend(&was, &now),
            );
            let items = match &d.picture {
                Picture::Plot(p) => &p.items,
                Picture::Drawing(dr) => &dr.items,
                Picture::Note(_) => panic!("{fig:?}: a note"),
            };
            let ghosts = items
                .iter()
                .filter(|i| {
                    matches!(
                        i,
                        Item::Curve {
                            pen: Pen::Ghost,
                            ..
                        } | Item::Points {
                            pen: Pen::Ghost,
                            ..
                        }
                    )
                })
                .count();
            assert!(ghosts > 0, "{fig:?}");
        }
    }
}
