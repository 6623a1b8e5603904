//! Several wings on one drive: five wings with the student's mass and damper but springs
//! of different stiffness, all under the same force F0·cos(ωt). Each swings in its own
//! steady state A·cos(ωt − φ); the one whose natural frequency lies nearest the drive
//! answers most and stands out (drawn in the full line, in colour, its amplitude marked
//! ▶). The animation moves them together.

use super::{At, Coord, Description, Drawing, Figure, Ink, Item, Moment, PER_S, Pen, Picture};
use crate::format::{degrees, num};
use crate::model::response::{amplitude_at, phase_at};
use crate::model::{Analysis, Curves};

/// The natural frequencies of the wings, as multiples of the centre of the spread.
pub const SPREAD: [f64; 5] = [0.5, 0.75, 1.0, 1.25, 1.5];

/// One wing under the common drive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OnDrive {
    /// Its natural frequency ω0 = √(k/m), s⁻¹.
    pub omega0: f64,
    /// Its spring, N/m.
    pub stiffness: f64,
    /// Its steady amplitude, m; None where it grows without bound (b = 0 at ω = ω0).
    pub amplitude: Option<f64>,
    /// Its phase lag behind the drive, rad.
    pub phase: f64,
    /// It is the student's own wing (the middle of a spread around its ω0).
    pub yours: bool,
}

/// The centre of the spread: the student's ω0 when the drive falls among the wings
/// spread around it, else the drive's ω (so it always falls among them).
fn centre(a: &Analysis) -> (f64, bool) {
    let (w0, w) = (a.omega0, a.params.omega);
    let inside = w >= SPREAD[0] * w0 && w <= SPREAD[SPREAD.len() - 1] * w0;
    if w0 > 0.0 && inside {
        (w0, true)
    } else if w > 0.0 {
        (w, false)
    } else if w0 > 0.0 {
        (w0, true)
    } else {
        (1.0, false)
    }
}

/// The wings and their steady swings under the drive of `a`.
pub fn wings(a: &Analysis) -> Vec<OnDrive> {
    let (c, around_yours) = centre(a);
    let m = a.params.mass;
    SPREAD
        .iter()
        .map(|&f| {
            let omega0 = c * f;
            let omega0_sq = omega0 * omega0;
            OnDrive {
                omega0,
                stiffness: m * omega0_sq,
                // No drive, no swing: even the wing at resonance with no damping stays still.
                amplitude: if a.params.force == 0.0 {
                    Some(0.0)
                } else {
                    amplitude_at(a.force_per_mass, a.p, omega0_sq, a.params.omega)
                },
                phase: phase_at(a.p, omega0_sq, a.params.omega),
                yours: around_yours && f == 1.0,
            }
        })
        .collect()
}

/// Which wing answers most: the largest amplitude (an unbounded one first); None when
/// no wing moves (F0 = 0).
pub fn loudest(ws: &[OnDrive]) -> Option<usize> {
    let size = |w: &OnDrive| w.amplitude.unwrap_or(f64::INFINITY);
    let (i, w) = ws
        .iter()
        .enumerate()
        .max_by(|x, y| size(x.1).total_cmp(&size(y.1)))?;
    (size(w) > 0.0).then_some(i)
}

/// The figure's description (what [`super::describe`] returns for [`Figure::Wings`]).
pub fn describe(a: &Analysis, _c: &Curves, m: Moment) -> Description {
    let ws = wings(a);
    let top = loudest(&ws);
    Description {
        figure: Figure::Wings,
        picture: picture(a, &ws, top, m),
        caption: caption(a, &ws, top),
        legend: Vec::new(),
        animated: true,
        axes: None,
        values: values(a, &ws, top),
        paragraph: paragraph(a, &ws, top),
        numbers: Vec::new(),
    }
}

/// The key under the figure (for [`super::words::caption`]).
pub fn caption_for(a: &Analysis) -> Vec<String> {
    let ws = wings(a);
    caption(a, &ws, loudest(&ws))
}

/// The labelled values (for [`super::words::values`]).
pub fn values_for(a: &Analysis) -> Vec<(String, String)> {
    let ws = wings(a);
    values(a, &ws, loudest(&ws))
}

/// What the figure shows (for [`super::words::description`]).
pub fn paragraph_for(a: &Analysis) -> String {
    let ws = wings(a);
    paragraph(a, &ws, loudest(&ws))
}

fn picture(a: &Analysis, ws: &[OnDrive], top: Option<usize>, m: Moment) -> Picture {
    let t = m.t;
    let w = a.params.omega;
    // One scale for all, so the swings compare: the largest finite amplitude fills the
    // travel; an unbounded wing swings the full travel.
    let scale = ws.iter().filter_map(|w| w.amplitude).fold(0.0, f64::max);
    // The support at the top, the masses swinging in the upper half (51.5 to 94.5 of
    // 100), the labels on the two rows just under it: even in a figure four rows high
    // no mass reaches the labels' rows, so no label has to give way.
    let (support, rest, travel) = (97.0, 73.0, 16.5);
    let (half_w, half_h) = (6.0, 5.0);
    let mut items = vec![Item::Segment {
        from: (1.0, support),
        to: (99.0, support),
        ink: Ink::Guide,
    }];
    let n = ws.len() as f64;
    for (i, wing) in ws.iter().enumerate() {
        let x = 100.0 * (i as f64 + 0.5) / n;
        let loud = top == Some(i);
        let swing = match wing.amplitude {
            Some(amp) if scale > 0.0 => amp / scale,
            Some(_) => 0.0,
            None => 1.0,
        };
        let y = rest + travel * swing * (w * t - wing.phase).cos();
        // The spring: a zigzag from the support to the top of the mass.
        let (from, to) = (support, y + half_h);
        let zig: Vec<(f64, f64)> = (0..=8)
            .map(|k| {
                let dx = match k {
                    0 | 8 => 0.0,
                    k if k % 2 == 1 => -1.5,
                    _ => 1.5,
                };
                (x + dx, from + (to - from) * f64::from(k) / 8.0)
            })
            .collect();
        items.push(Item::Curve {
            points: zig,
            pen: Pen::Line,
            ink: Ink::Companion,
        });
        // The mass: the loudest in the student's colour (and its label marked ▶, bold).
        let (l, r, b, tt) = (x - half_w, x + half_w, y - half_h, y + half_h);
        items.push(Item::Curve {
            points: vec![(l, b), (r, b), (r, tt), (l, tt), (l, b)],
            pen: Pen::Line,
            ink: if loud { Ink::Current } else { Ink::Text },
        });
    }
    for (i, wing) in ws.iter().enumerate() {
        let x = 100.0 * (i as f64 + 0.5) / n;
        let loud = top == Some(i);
        let omega = format!("ω0={}", num(wing.omega0));
        // Three figures on the drawing, so five labels fit side by side in 52 columns
        // (the values and the page give four).
        let short = wing
            .amplitude
            .map_or("∞".to_string(), |amp| crate::format::sig(amp, 3));
        let amp = format!("{}A={}", if loud { "▶" } else { "" }, short);
        for (text, rows) in [(omega, -0.5), (amp, -1.5)] {
            let cols = -(crate::text::width(&text) as f64 / 2.0).floor();
            items.push(Item::Label {
                at: At::Nudged {
                    x: Coord::At(x),
                    y: Coord::At(48.0),
                    cols,
                    rows,
                },
                text,
                ascii: None,
                accent: loud,
            });
        }
    }
    Picture::Drawing(Drawing {
        x: [0.0, 100.0],
        y: [0.0, 100.0],
        to_scale: false,
        items,
    })
}

fn caption(a: &Analysis, ws: &[OnDrive], top: Option<usize>) -> Vec<String> {
    let loud = match top.and_then(|i| ws.get(i)) {
        Some(_) => format!(
            "▶ swings most: k nearest mω² = {} N/m",
            num(a.params.mass * a.params.omega * a.params.omega)
        ),
        None => "F0 = 0: no wing moves".to_string(),
    };
    vec![format!("{loud}; ω0 in {PER_S}, A in m")]
}

fn values(a: &Analysis, ws: &[OnDrive], top: Option<usize>) -> Vec<(String, String)> {
    let pr = &a.params;
    let mut v = vec![(
        "drive".to_string(),
        format!(
            "F0·cos(ωt) with F0 = {} N and ω = {} {PER_S}, on every wing (m = {} kg, b = {} kg/s)",
            num(pr.force),
            num(pr.omega),
            num(pr.mass),
            num(pr.damping)
        ),
    )];
    for (i, w) in ws.iter().enumerate() {
        let mut label = format!(
            "wing {}: ω0 = {} {PER_S} (k = {} N/m)",
            i + 1,
            num(w.omega0),
            num(w.stiffness)
        );
        if w.yours {
            label.push_str(", your wing");
        }
        let amp = match w.amplitude {
            Some(amp) => format!("A = {} m", num(amp)),
            None => "A unbounded: undamped and driven at its ω0".to_string(),
        };
        let mut value = match w.amplitude {
            Some(_) => format!("{amp}, φ = {} ({} rad)", degrees(w.phase), num(w.phase)),
            None => format!("{amp}, φ has no value"),
        };
        if top == Some(i) {
            value.push_str(", answers most");
        }
        v.push((label, value));
    }
    v
}

fn paragraph(a: &Analysis, ws: &[OnDrive], top: Option<usize>) -> String {
    let w = a.params.omega;
    let (c, yours) = centre(a);
    let spread = if yours {
        format!("spread around your wing's ω0 = {} {PER_S}", num(c))
    } else if c == w {
        format!("spread around the drive's ω = {} {PER_S}", num(c))
    } else {
        // No spring and a steady push: neither ω0 nor ω gives a scale.
        format!("spread around {} {PER_S}", num(c))
    };
    let settle = if a.params.force == 0.0 {
        "With F0 = 0 there is no drive, and every wing stays at rest."
    } else if w > 0.0 {
        "Each settles into its own steady swing A·cos(ωt − φ), all at the drive's frequency \
         but each with its own amplitude and lag (the figure shows these steady swings; how \
         each wing starts is left out)."
    } else {
        "With ω = 0 the drive is a steady push, so the steady state of each is a rest at its \
         own deflection, A = |F0|/k, with no swing (the figure shows these steady states; how \
         each wing starts is left out)."
    };
    let first = format!(
        "Five wings with the same mass and damper but springs of different stiffness, their \
         natural frequencies {spread} (from {} to {} {PER_S}), hang under one drive \
         F0·cos(ωt) at ω = {} {PER_S}. {settle}",
        num(ws.first().map_or(0.0, |w| w.omega0)),
        num(ws.last().map_or(0.0, |w| w.omega0)),
        num(w)
    );
    let Some(loud) = top.and_then(|i| ws.get(i)) else {
        return first;
    };
    let answer = match loud.amplitude {
        Some(amp) if w == 0.0 => format!(
            " The softest, ω0 = {} {PER_S} (k = {} N/m), sags most, A = {} m.",
            num(loud.omega0),
            num(loud.stiffness),
            num(amp)
        ),
        None => format!(
            " The wing with ω0 = {} {PER_S} is driven exactly at its own frequency with no \
             damping: its swing grows without bound.",
            num(loud.omega0)
        ),
        Some(amp) => format!(
            " The wing with ω0 = {} {PER_S} answers most, A = {} m: its spring k = {} N/m \
             comes nearest to mω² = {} N/m, the stiffness that would put its ω0 exactly on \
             the drive (A depends on how far ω0² is from ω², not ω0 from ω). The further a \
             wing's k is from mω², the less it swings.",
            num(loud.omega0),
            num(amp),
            num(loud.stiffness),
            num(a.params.mass * w * w)
        ),
    };
    let lag = if w > 0.0 && a.p == 0.0 {
        " With no damping each swings exactly in step with the push (φ = 0) when its ω0 is \
         above the drive, and exactly against it (φ = 180°) when below."
            .to_string()
    } else if w > 0.0 {
        lags(ws)
    } else {
        " The stiffer the spring, the less it gives under the push.".to_string()
    };
    // How sharply the drive picks its wing: compare the two largest swings.
    let mut sizes: Vec<f64> = ws.iter().filter_map(|w| w.amplitude).collect();
    sizes.sort_by(|x, y| y.total_cmp(x));
    let broad = match sizes.as_slice() {
        [first, second, ..] if loud.amplitude.is_some() && *second > 0.9 * first => {
            format!(
                " With this much damping (p = b/2m = {} {PER_S}) the resonance is broad, so a \
                 neighbour swings nearly as much; less damping makes the drive pick its wing \
                 sharply.",
                num(a.p)
            )
        }
        _ => String::new(),
    };
    format!("{first}{answer}{lag}{broad}")
}

/// How the damped wings lag the push, from their own phases: under a quarter cycle for
/// a spring stiffer than the drive's match, over it for a softer one, and "nearly in
/// step" or "nearly against" only where the lag is (within 30° of 0° or 180°): with heavy
/// damping the softest may lag only a little over 90°.
fn lags(ws: &[OnDrive]) -> String {
    let (Some(soft), Some(stiff)) = (ws.first(), ws.last()) else {
        return String::new();
    };
    let near = |deg: f64, to: f64, words: &str| {
        if (deg - to).abs() < 30.0 {
            format!(", {words}")
        } else {
            String::new()
        }
    };
    let (soft_deg, stiff_deg) = (soft.phase.to_degrees(), stiff.phase.to_degrees());
    format!(
        " A wing stiffer than the drive's match (ω0 above ω) lags the push by less than a \
         quarter cycle (φ under 90°), a softer one by more: the stiffest, ω0 = {} {PER_S}, by \
         {}{}; the softest, ω0 = {} {PER_S}, by {}{}.",
        num(stiff.omega0),
        degrees(stiff.phase),
        near(stiff_deg, 0.0, "nearly in step with it"),
        num(soft.omega0),
        degrees(soft.phase),
        near(soft_deg, 180.0, "nearly against it"),
    )
}

/// The wings' numbers in a few short lines (to three figures, as the drawing labels
/// them), for a screen with no room to draw them.
pub fn numbers(a: &Analysis) -> Vec<String> {
    let ws = wings(a);
    let top = loudest(&ws);
    let list = |f: &dyn Fn(usize, &OnDrive) -> String| {
        ws.iter()
            .enumerate()
            .map(|(i, w)| f(i, w))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let yours = ws
        .iter()
        .position(|w| w.yours)
        .map_or(String::new(), |i| format!(" (yours: the {})", ORDINALS[i]));
    let mut lines = vec![
        format!("ω0 = {} {PER_S}{yours}", list(&|_, w| num(w.omega0))),
        format!(
            "A = {} m",
            list(&|i, w| {
                let mark = if top == Some(i) { "▶" } else { "" };
                let size = w
                    .amplitude
                    .map_or("unbounded".to_string(), |v| crate::format::sig(v, 3));
                format!("{mark}{size}")
            })
        ),
    ];
    if a.params.omega > 0.0 && a.params.force != 0.0 {
        lines.push(format!(
            "φ = {}",
            list(&|_, w| format!("{}°", crate::format::sig(w.phase.to_degrees(), 3)))
        ));
    }
    lines.push(match top.and_then(|i| ws.get(i)) {
        Some(_) => format!(
            "▶ swings most: k nearest mω² = {} N/m",
            num(a.params.mass * a.params.omega * a.params.omega)
        ),
        None => "F0 = 0: no wing moves".to_string(),
    });
    lines
}

const ORDINALS: [&str; 5] = ["first", "second", "third", "fourth", "fifth"];
