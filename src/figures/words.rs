//! The figures in words: the key under each, how to read a plot's axes, a drawing's
//! labelled values, and one paragraph saying what the figure shows. All read the
//! `Analysis` and the `Curves`; none computes physics of its own.

use super::{HEADROOM, Moment, PER_S};
use crate::describe;
use crate::format::{complex, degrees, num};
use crate::lessons::Figure;
use crate::model::{
    Analysis, Complementary, Curves, DampingCase, NoPeak, Particular, Resonance, Window,
};

/// The key under a figure: the values it shows, in short.
/// The figure's key numbers in short lines (see [`super::Description::numbers`]): its
/// caption, or for X(t) and the five wings, whose captions leave the numbers to the
/// picture, lines of their own.
pub fn numbers(d: &super::Description, a: &Analysis, c: &Curves) -> Vec<String> {
    match d.figure {
        Figure::Displacement => displacement_numbers(a, c),
        Figure::Wings => super::wings::numbers(a),
        _ => d.caption.clone(),
    }
}

fn displacement_numbers(a: &Analysis, c: &Curves) -> Vec<String> {
    let mut lines = vec![format!("x_p = {}", describe::particular(a))];
    let transient = match a.settling_time {
        _ if a.unbounded() => "x_p grows without bound".to_string(),
        Some(t) if t > 0.0 => format!("x_c under 1% of A after {} s", num(t)),
        Some(_) => "x_c never reaches 1% of A".to_string(),
        None if a.c1 == 0.0 && a.c2 == 0.0 => "no transient: x_c = 0".to_string(),
        None if a.p == 0.0 => "x_c never dies away (no damping)".to_string(),
        None if a.params.stiffness == 0.0 => "x_c comes to rest at an offset".to_string(),
        None => "no drive: x_c dies away to rest".to_string(),
    };
    lines.push(transient);
    if let Some((t, x)) = c.largest {
        lines.push(format!(
            "largest |X| = {} m at t = {} s, over 0 to {} s",
            num(x),
            num(t),
            num(c.t_end)
        ));
    }
    lines
}

pub fn caption(fig: Figure, a: &Analysis, m: Moment) -> Vec<String> {
    match fig {
        Figure::Wing => {
            let t = m.t;
            vec![format!(
                "t = {} s, X(t) = {} m, drive F0·cos(ωt) = {} N",
                num(t),
                num(a.x(t)),
                num(a.params.force * (a.params.omega * t).cos()),
            )]
        }
        Figure::Displacement => Vec::new(),
        Figure::Wings => super::wings::caption_for(a),
        Figure::Amplitude => {
            // The dotted lines named in the order they stand, so each can be told even
            // where the plot has no room for its label.
            let mut lines = vec![(a.omega0, "ω0")];
            if let Some(wd) = a.damped_frequency {
                lines.push((wd, "ω_d"));
            }
            if let Some(wr) = a.resonance.omega_r() {
                lines.push((wr, "ω_r"));
            }
            lines.sort_by(|x, y| x.0.total_cmp(&y.0));
            // In order along ω, "<" between two that stand apart, so each guide can be told
            // on the screen where it has no room for its label.
            let mut order = String::new();
            for (k, (w, name)) in lines.iter().enumerate() {
                if k > 0 {
                    order.push_str(if num(lines[k - 1].0) == num(*w) {
                        ", "
                    } else {
                        " < "
                    });
                }
                order.push_str(&format!("{name} = {}", num(*w)));
            }
            let peak = if a.resonance.omega_r().is_none() {
                " (no peak)"
            } else {
                ""
            };
            vec![format!(
                "{order} {PER_S}{peak}; ω = {} {PER_S}, A = {}",
                num(a.params.omega),
                a.amplitude()
                    .map_or("unbounded".to_string(), |v| format!("{} m", num(v)))
            )]
        }
        Figure::Phase => {
            // With no spring ω0 = 0, where p(iω) = 0 and the phase is undefined.
            let w0 = num(a.omega0);
            let lead = if a.omega0 > 0.0 && a.p == 0.0 {
                format!("φ jumps 0° → 180° at ω0 = {w0} {PER_S}; ")
            } else if a.omega0 > 0.0 {
                format!("φ(ω0) = 90° at ω0 = {w0} {PER_S}; ")
            } else {
                String::new()
            };
            vec![format!(
                "{lead}at ω = {} {PER_S}: φ = {}",
                num(a.params.omega),
                a.phase().map_or_else(
                    || if a.unbounded() {
                        "undefined (unbounded)".to_string()
                    } else {
                        "undefined (p(iω) = 0)".to_string()
                    },
                    degrees
                )
            )]
        }
        Figure::PhaseTriangle => {
            let z = a.p_of_i_omega;
            let Some(phi) = a.phase() else {
                return Vec::new();
            };
            let sides = format!(
                "ω0²−ω² = {} s⁻², 2pω = {} s⁻², |p(iω)| = {} s⁻²",
                num(z.re),
                num(z.im),
                num(z.norm()),
            );
            // Past ω0 the warning first: where the key has room for one line, it is that.
            if z.re < 0.0 {
                vec![
                    format!(
                        "past ω0, φ > 90°: φ = {}; arctan would wrongly give {}",
                        degrees(phi),
                        a.naive_arctan_phase()
                            .map_or("undefined".to_string(), degrees)
                    ),
                    sides,
                ]
            } else {
                vec![format!("φ = {}; {sides}", degrees(phi))]
            }
        }
        // Described whole in `energy` and `bode`, which `describe` calls instead.
        Figure::Energy | Figure::Power | Figure::Bode | Figure::BodePhase | Figure::PhasePlane => {
            Vec::new()
        }
        Figure::Roots => {
            let [r1, r2] = a.roots.shown;
            vec![
                format!(
                    "r1 = {} {PER_S}, r2 = {} {PER_S} ({})",
                    complex(r1, 4),
                    complex(r2, 4),
                    a.case().label()
                ),
                match a.case() {
                    // No spring: a root at 0 means a term that neither oscillates nor decays.
                    DampingCase::Undamped if a.omega0 == 0.0 => {
                        "a double root at 0: x_c = c1 + c2·t, a steady drift".to_string()
                    }
                    DampingCase::Overdamped if a.omega0 == 0.0 => {
                        "roots 0 and −2p: x_c settles to a constant, not to rest".to_string()
                    }
                    DampingCase::Undamped => {
                        "on the imaginary axis: oscillation that never decays".to_string()
                    }
                    DampingCase::Underdamped => format!(
                        "complex pair on the circle |r| = ω0 = {} {PER_S}: decaying oscillation",
                        num(a.omega0)
                    ),
                    DampingCase::CriticallyDamped => {
                        "a double real root at −p: the fastest return without oscillation"
                            .to_string()
                    }
                    DampingCase::Overdamped => {
                        "two real roots: two decaying exponentials, no oscillation".to_string()
                    }
                },
            ]
        }
    }
}

/// How to read a plot's axes and marks, in words.
pub fn axes(fig: Figure, a: &Analysis, c: &Curves) -> Option<String> {
    let text = match fig {
        Figure::Displacement => format!(
            "Across: time t from 0 to {} s. Up: displacement from {} to {} m, the dashed line \
             at 0 m being the rest position. The line is X(t); the dots are {} x_p(t) = {}.",
            num(c.t_end),
            num(-c.x_max * HEADROOM),
            num(c.x_max * HEADROOM),
            particular_name(a),
            describe::particular(a)
        ),
        Figure::Amplitude => format!(
            "Across: drive frequency ω from 0 to {} {PER_S}. Up: steady-state amplitude A from \
             0 to {} m{}.",
            num(c.omega_end),
            num(c.a_max),
            match a.resonance.omega_r() {
                Some(_) => "; the dotted line marks ω_r",
                None if a.case() == DampingCase::Undamped && a.omega0 > 0.0 =>
                    "; the dotted line marks ω0",
                None => "",
            }
        ),
        Figure::Phase => format!(
            "Across: drive frequency ω from 0 to {} {PER_S}. Up: phase lag φ from 0° to 180°, \
             the dashed line at 90°{}.",
            num(c.omega_end),
            if a.omega0 > 0.0 && a.omega0 < c.omega_end {
                "; the dotted line marks ω0"
            } else {
                ""
            }
        ),
        Figure::Wing | Figure::PhaseTriangle | Figure::Roots => return None,
        Figure::Wings => return None,
        Figure::Energy | Figure::Power | Figure::Bode | Figure::BodePhase | Figure::PhasePlane => {
            return None;
        }
    };
    Some(text)
}

/// What x_p is for this wing: the steady state only where the transient dies away and
/// x_p stays bounded.
fn particular_name(a: &Analysis) -> &'static str {
    if a.unbounded() {
        "the particular solution, which grows without bound (there is no steady state),"
    } else if a.p == 0.0 {
        "the particular solution (not a steady state: with no damping X never settles onto it)"
    } else if a.params.stiffness == 0.0 {
        "the particular solution (X settles onto it shifted by a constant)"
    } else {
        "the steady state"
    }
}

/// The labelled values a drawing shows, as (label, value) pairs.
pub fn values(fig: Figure, a: &Analysis) -> Vec<(String, String)> {
    let pr = &a.params;
    let pair = |l: &str, v: String| (l.to_string(), v);
    match fig {
        Figure::Wing => vec![
            pair("mass m", format!("{} kg", num(pr.mass))),
            pair("spring stiffness k", format!("{} N/m", num(pr.stiffness))),
            pair("damper b", format!("{} kg/s", num(pr.damping))),
            pair(
                "drive F0 cos(ωt)",
                format!("F0 = {} N at ω = {} {PER_S}", num(pr.force), num(pr.omega)),
            ),
            pair(
                "start",
                format!("x(0) = {} m, x'(0) = {} m/s", num(pr.x0), num(pr.v0)),
            ),
        ],
        Figure::PhaseTriangle => {
            let z = a.p_of_i_omega;
            let mut v = vec![
                pair("p(iω)", complex(z, 4)),
                pair("horizontal leg ω0² − ω²", format!("{} s⁻²", num(z.re))),
                pair("vertical leg 2pω", format!("{} s⁻²", num(z.im))),
                pair("hypotenuse |p(iω)|", format!("{} s⁻²", num(z.norm()))),
            ];
            match a.phase() {
                Some(phi) => v.push(pair(
                    "angle φ",
                    format!("{} = {} rad", degrees(phi), num(phi)),
                )),
                None => v.push(pair("angle φ", "undefined: p(iω) = 0".to_string())),
            }
            v
        }
        Figure::Roots => {
            let [r1, r2] = a.roots.shown;
            vec![
                pair("r1", format!("{} {PER_S}", complex(r1, 4))),
                pair("r2", format!("{} {PER_S}", complex(r2, 4))),
                pair("case", a.case().label().to_string()),
                pair(
                    "characteristic equation",
                    describe::characteristic_equation(a),
                ),
            ]
        }
        Figure::Displacement | Figure::Amplitude | Figure::Phase => Vec::new(),
        Figure::Wings => super::wings::values_for(a),
        Figure::Energy | Figure::Power | Figure::Bode | Figure::BodePhase | Figure::PhasePlane => {
            Vec::new()
        }
    }
}

/// One paragraph on what the figure shows for these parameters.
pub fn description(fig: Figure, a: &Analysis, c: &Curves) -> String {
    match fig {
        Figure::Wing => wing(a),
        Figure::Displacement => displacement(a, c),
        Figure::Amplitude => amplitude(a, c),
        Figure::Phase => phase(a, c),
        Figure::PhaseTriangle => triangle(a),
        Figure::Roots => roots(a),
        Figure::Wings => super::wings::paragraph_for(a),
        Figure::Energy | Figure::Power | Figure::Bode | Figure::BodePhase | Figure::PhasePlane => {
            String::new()
        }
    }
}

/// How the motion goes on once started: the steady swing and the transient.
fn steady_sentence(a: &Analysis) -> String {
    let Some(amp) = a.amplitude() else {
        let how = match a.particular {
            Particular::Linear { .. } if a.params.omega > 0.0 => {
                "the drive keeps pace with the free motion, so the swings grow without bound"
            }
            Particular::Linear { .. } => {
                "the steady push meets no spring, so the damper lets the wing drift away at \
                 the constant speed F0/b"
            }
            _ => {
                "the steady push meets neither spring nor damper, so the wing speeds up for \
                 ever and moves away like t²"
            }
        };
        return format!(
            "Because p(iω) = 0 {how}: x_p = {}.",
            describe::particular(a)
        );
    };
    let lag = a.phase().map_or(String::new(), |phi| {
        format!(", lagging the drive by φ = {}", degrees(phi))
    });
    if a.params.force == 0.0 {
        return "With F0 = 0 there is no drive: the wing only moves freely, with x_c.".to_string();
    }
    let transient = match a.settling_time {
        Some(0.0) => " from the start: the transient is under 1% of A already".to_string(),
        Some(ts) => format!(
            " once the transient has died away (under 1% of A after {} s)",
            num(ts)
        ),
        None if a.p == 0.0 => {
            ", while with no damping the transient never dies away but rides on top".to_string()
        }
        None => ", while the transient never falls under 1% of A".to_string(),
    };
    if a.params.omega == 0.0 {
        // A steady push: x_p = F0/k, a constant.
        return format!(
            "The steady push holds the wing at the static deflection x_p = F0/k = {} m{transient}.",
            num(a.particular_at(0.0).0)
        );
    }
    format!(
        "The steady swing has amplitude A = {} m{lag}{transient}.",
        num(amp)
    )
}

fn wing(a: &Analysis) -> String {
    let pr = &a.params;
    format!(
        "The wing is drawn as a mass m = {} kg hanging from a spring (k = {} N/m) and a \
         damper (b = {} kg/s), pushed by the force F0 cos(ωt) with F0 = {} N and \
         ω = {} {PER_S}; it starts at x(0) = {} m moving at x'(0) = {} m/s, and the mass \
         moves with X(t). {}",
        num(pr.mass),
        num(pr.stiffness),
        num(pr.damping),
        num(pr.force),
        num(pr.omega),
        num(pr.x0),
        num(pr.v0),
        steady_sentence(a)
    )
}

fn displacement(a: &Analysis, c: &Curves) -> String {
    let pr = &a.params;
    let mut s = format!(
        "X(t) over the first {} s starts at x(0) = {} m with x'(0) = {} m/s. ",
        num(c.t_end),
        num(pr.x0),
        num(pr.v0)
    );
    let xc = describe::complementary(a);
    let xp = describe::particular(a);
    let amp = a.amplitude().unwrap_or(0.0);
    let no_spring = pr.stiffness == 0.0;
    if a.unbounded() {
        s.push_str(&format!(
            "p(iω) = 0, so it grows without bound, following x_p(t) = {xp}."
        ));
    } else if pr.force == 0.0 {
        let fate = if a.p == 0.0 && no_spring {
            "moves off at its starting speed for ever"
        } else if a.p == 0.0 {
            "vibrates at ω0 for ever, since there is no damping"
        } else if no_spring {
            "comes to rest at a new position, since nothing pulls it back"
        } else {
            "dies away to rest"
        };
        let fate = if xc == "0" {
            "stays at rest, since nothing starts it moving"
        } else {
            fate
        };
        s.push_str(&format!(
            "With F0 = 0 there is no drive: X(t) is the free motion x_c(t) = {xc} alone, and \
             it {fate}."
        ));
    } else if xc == "0" {
        s.push_str(&format!(
            "The start matches x_p(0) and x_p'(0), so there is no transient: X(t) is the \
             steady state x_p(t) = {xp} from the first instant."
        ));
    } else if a.p == 0.0 && !no_spring && pr.omega == 0.0 {
        s.push_str(&format!(
            "With no damping the transient x_c(t) = {xc} never dies away: X(t) vibrates at \
             ω0 for ever about the static deflection x_p = F0/k = {xp} m, between {} m and \
             {} m.",
            num(a.particular_at(0.0).0 - a.envelope(0.0)),
            num(a.particular_at(0.0).0 + a.envelope(0.0))
        ));
    } else if a.p == 0.0 && !no_spring {
        // Two undamped vibrations, at ω and ω0, that never settle: beats.
        let c_amp = a.envelope(0.0);
        let beat = std::f64::consts::TAU / (pr.omega - a.omega0).abs();
        s.push_str(&format!(
            "With no damping the transient x_c(t) = {xc} never dies away, so X(t) never \
             settles onto x_p(t) = {xp}: the two vibrations, at ω and at ω0, drift in and out \
             of step, and the size of the swing beats between {} m and {} m, once every \
             2π/|ω − ω0| = {} s.",
            num(crate::model::tolerance::snap(amp - c_amp, amp + c_amp).abs()),
            num(amp + c_amp),
            num(beat)
        ));
        if let Window::Beat { .. } = c.window {
            s.push_str(" The plot shows one whole beat.");
        }
    } else if a.p == 0.0 {
        s.push_str(&format!(
            "With neither spring nor damper the transient x_c(t) = {xc} never fades: X(t) \
             swings like x_p(t) = {xp} about a centre that {}.",
            if a.c2 == 0.0 {
                "stays put"
            } else {
                "moves off steadily"
            }
        ));
    } else if no_spring {
        s.push_str(&format!(
            "The decaying part of the transient x_c(t) = {xc} dies away and its constant \
             stays: X(t) comes to follow x_p(t) = {xp} shifted by that constant."
        ));
    } else {
        let fate = match a.settling_time {
            Some(0.0) => "is under 1% of A from the start".to_string(),
            Some(ts) => format!("dies away, under 1% of A after {} s", num(ts)),
            None => "dies away slowly".to_string(),
        };
        let follows = if pr.omega == 0.0 {
            format!("settles at the static deflection x_p = F0/k = {xp} m")
        } else {
            format!(
                "follows the steady state x_p(t) = {xp}, swinging between ±{} m",
                num(amp)
            )
        };
        s.push_str(&format!(
            "The transient x_c(t) = {xc} {fate}; X(t) then {follows}."
        ));
    }
    if let Some(cycles) = c.banded {
        s.push_str(&format!(
            " The window holds {} cycles, too many to draw one by one, so X(t) is drawn as \
             the band it sweeps out and the dots of x_p as its bounds ±A.",
            crate::format::sig(cycles, 2)
        ));
    }
    if let Some((t, x)) = c.largest {
        s.push_str(&format!(
            " The largest |X| on the plot is {} m, at t = {} s.",
            num(x),
            num(t)
        ));
    }
    s
}

fn amplitude(a: &Analysis, c: &Curves) -> String {
    let pr = &a.params;
    let mut s = format!(
        "A(ω) is the steady-state amplitude |F0|/(m·|p(iω)|) for each drive frequency from 0 \
         to {} {PER_S}. ",
        num(c.omega_end)
    );
    let a0 = a.amplitude_at(0.0).filter(|v| v.is_finite());
    if pr.force == 0.0 {
        s.push_str(
            "With F0 = 0 there is no drive, so A = 0 at every ω: the curve lies flat on the axis.",
        );
        if let Some(omega_r) = a.resonance.omega_r() {
            s.push_str(&format!(
                " The wing's gain 1/|p(iω)| still peaks at ω_r = {} {PER_S}: any drive there \
                 would resonate.",
                num(omega_r)
            ));
        }
        return s;
    }
    match a.resonance {
        Resonance::Peak {
            omega_r,
            peak_amplitude,
        } => {
            let (wr, w0) = apart(omega_r, a.omega0);
            let below = 1.0 - omega_r / a.omega0;
            let how = if below < 0.01 {
                "just below".to_string()
            } else {
                format!("{}% below", crate::format::sig(100.0 * below, 2))
            };
            s.push_str(&format!(
                "It starts at A(0) = |F0|/k = {} m, the peak is at ω = ω_r = {wr} {PER_S} where \
                 A = {} m ({how} ω0 = {w0} {PER_S}), and it falls off beyond.",
                a0.map_or("none".to_string(), num),
                num(peak_amplitude),
            ));
        }
        Resonance::None(NoPeak::HeavilyDamped) => s.push_str(&format!(
            "It has no peak: 2p² ≥ ω0², so A falls steadily from its largest value \
             A(0) = |F0|/k = {} m.",
            a0.map_or("none".to_string(), num)
        )),
        Resonance::None(NoPeak::Undamped) if a.omega0 > 0.0 => s.push_str(&format!(
            "With no damping A is infinite at ω0 = {} {PER_S}: the curve runs off the top of \
             the chart there (cut at {} m).",
            num(a.omega0),
            num(c.a_max)
        )),
        Resonance::None(NoPeak::Undamped | NoPeak::NoSpring) => s.push_str(&format!(
            "With no spring A grows without bound as ω → 0: the curve is cut at {} m on the \
             left.",
            num(c.a_max)
        )),
    }
    if a.half_power.is_some() {
        s.push_str(&format!(
            " {}.",
            capitalize(&describe::bandwidth_sentence(a))
        ));
    }
    match a.amplitude() {
        Some(amp) => s.push_str(&format!(
            " Your drive, ω = {} {PER_S}, gives A = {} m.",
            num(pr.omega),
            num(amp)
        )),
        None => s.push_str(&format!(
            " Your drive, ω = {} {PER_S}, is where p(iω) = 0: the response grows without \
             bound.",
            num(pr.omega)
        )),
    }
    s
}

/// Two values that differ, each written with as few significant figures (from 4) as
/// tell them apart: ω_r = 2.9999999 and ω0 = 3, not both "3".
pub(super) fn apart(x: f64, y: f64) -> (String, String) {
    let mut digits = 4;
    while digits < 17 && crate::format::sig(x, digits) == crate::format::sig(y, digits) {
        digits += 1;
    }
    if digits == 4 {
        (num(x), num(y))
    } else {
        (crate::format::sig(x, digits), crate::format::sig(y, digits))
    }
}

fn phase(a: &Analysis, c: &Curves) -> String {
    let mut s = format!(
        "φ(ω) is how far the steady response lags behind the drive, for drive frequencies \
         from 0 to {} {PER_S}. ",
        num(c.omega_end)
    );
    match (a.case(), a.omega0 > 0.0) {
        (DampingCase::Undamped, true) => s.push_str(&format!(
            "With no damping it jumps at ω0 = {} {PER_S}: below it the wing moves in step with \
             the drive (φ = 0), past it exactly opposite (φ = 180°).",
            num(a.omega0)
        )),
        (_, true) => s.push_str(&format!(
            "It rises from 0 at ω = 0 through 90° at ω0 = {} {PER_S} towards 180°: below ω0 \
             the lag is under 90°, past ω0 the phase lag exceeds 90°.",
            num(a.omega0)
        )),
        (DampingCase::Undamped, false) => s.push_str(
            "With neither spring nor damper the mass moves opposite to the drive at every \
             ω > 0: φ = 180°.",
        ),
        (_, false) => s.push_str(
            "With no spring ω0 = 0, so the lag is over 90° at every ω > 0, rising towards \
             180°.",
        ),
    }
    match a.phase() {
        Some(phi) => s.push_str(&format!(
            " At your drive, ω = {} {PER_S}, φ = {} ({} rad).",
            num(a.params.omega),
            degrees(phi),
            num(phi)
        )),
        None => s.push_str(&format!(
            " At your drive, ω = {} {PER_S}, p(iω) = 0 and φ is undefined: {}.",
            num(a.params.omega),
            if a.unbounded() {
                "the response grows without bound"
            } else {
                "with F0 = 0, though, there is no drive and nothing grows"
            }
        )),
    }
    s
}

pub(crate) fn triangle(a: &Analysis) -> String {
    let z = a.p_of_i_omega;
    let Some(phi) = a.phase() else {
        if !a.unbounded() {
            return "p(iω) = 0: the triangle has shrunk to a point. With F0 = 0, though, there \
                    is no drive, so x_p = 0 and nothing grows."
                .to_string();
        }
        return format!(
            "p(iω) = 0: the triangle has shrunk to a point. The ERF would divide by zero, so \
             the generalized formula takes over and x_p = {} grows without bound.",
            describe::particular(a)
        );
    };
    let (direction, side) = if z.re > 0.0 {
        ("right", "ω is below ω0")
    } else if z.re < 0.0 {
        ("left", "ω is above ω0")
    } else {
        ("nowhere (it is 0)", "ω = ω0")
    };
    let mut s = if z.im == 0.0 {
        let why = if a.p == 0.0 {
            "there is no damping"
        } else {
            "ω = 0"
        };
        format!(
            "p(iω) = (ω0² − ω²) + i·2pω has no vertical leg here: 2pω = 0 because {why}, so \
             the triangle lies flat along its horizontal leg ω0² − ω² = {} s⁻², which points \
             {direction} because {side}. The angle at the origin is the phase lag φ = {}",
            num(z.re),
            degrees(phi)
        )
    } else {
        format!(
            "p(iω) = (ω0² − ω²) + i·2pω is drawn as a right triangle: the horizontal leg \
             ω0² − ω² = {} s⁻² points {direction} because {side}, the vertical leg 2pω = {} s⁻² \
             points up, and the hypotenuse is |p(iω)| = {} s⁻². The angle at the origin is the \
             phase lag φ = {}",
            num(z.re),
            num(z.im),
            num(z.norm()),
            degrees(phi)
        )
    };
    if z.re < 0.0 {
        s.push_str(&format!(
            ", past 90° because the triangle leans left; arctan(2pω/(ω0² − ω²)) would give {}, \
             the wrong quadrant",
            a.naive_arctan_phase()
                .map_or("undefined".to_string(), degrees)
        ));
    } else if z.re > 0.0 {
        s.push_str(", under 90°");
    } else {
        s.push_str(", exactly 90°");
    }
    match a.amplitude() {
        Some(amp) => s.push_str(&format!(
            ". The amplitude is A = (|F0|/m)/|p(iω)| = {}/{} = {} m.",
            num(a.force_per_mass.abs()),
            num(z.norm()),
            num(amp)
        )),
        None => s.push('.'),
    }
    s
}

fn roots(a: &Analysis) -> String {
    let [r1, r2] = a.roots.shown;
    let (r1s, r2s) = (complex(r1, 4), complex(r2, 4));
    match (a.case(), a.complementary) {
        (DampingCase::Underdamped, _) => format!(
            "The roots r = −p ± iω_d = {r1s} and {r2s} {PER_S} are a complex pair in the left \
             half of the plane, on the circle |r| = ω0 = {}: the real part −p = {} sets how \
             fast x_c decays, as e^(−pt), and the imaginary part ±ω_d = ±{} {PER_S} how fast \
             it rings.",
            num(a.omega0),
            num(-a.p),
            a.damped_frequency.map_or("none".to_string(), num)
        ),
        (DampingCase::Undamped, Complementary::FreeMass) => format!(
            "Both roots are 0 ({r1s} and {r2s}): with neither spring nor damper x_c = c1 + c2·t, \
             so the free mass just drifts."
        ),
        (DampingCase::Undamped, _) => format!(
            "The roots ±iω0 = {r1s} and {r2s} {PER_S} lie on the imaginary axis: x_c oscillates \
             at ω0 = {} {PER_S} and never decays.",
            num(a.omega0)
        ),
        (DampingCase::CriticallyDamped, _) => format!(
            "A double real root at r = −p = {r1s} {PER_S}: x_c = (c1 + c2·t)e^(−pt), the \
             fastest return to rest without oscillating."
        ),
        (DampingCase::Overdamped, _) if r1.re == 0.0 => format!(
            "Two real roots, r1 = 0 and r2 = {r2s} {PER_S}: with no spring, x_c keeps a \
             constant part c1 and the rest decays as e^({}t), without oscillating.",
            num(r2.re)
        ),
        (DampingCase::Overdamped, _) => format!(
            "Two real negative roots, r1 = {r1s} and r2 = {r2s} {PER_S}, on the real axis: x_c \
             is a sum of two decaying exponentials and does not oscillate; r1, nearer 0, \
             decays slowest and sets how long the return takes."
        ),
    }
}

/// `s` with its first letter in upper case.
fn capitalize(s: &str) -> String {
    let mut chars = s.chars();
    match chars.next() {
        Some(first) => first.to_uppercase().chain(chars).collect(),
        None => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Params;

    fn analysed(params: Params) -> (Analysis, Curves) {
        let a = Analysis::new(&params);
        let c = Curves::new(&a);
        (a, c)
    }

    /// Every figure, so a new one is checked as soon as it exists.
    fn all() -> Vec<Figure> {
        Figure::all().collect()
    }

    /// Every regime of the audit ([`crate::model::regimes`]).
    fn regimes() -> Vec<Params> {
        crate::model::regimes::audit()
            .into_iter()
            .map(|(_, p)| p)
            .collect()
    }

    #[test]
    fn airplane_w_in_words() {
        let (a, c) = analysed(Params::airplane_w());
        let amp = description(Figure::Amplitude, &a, &c);
        assert!(
            amp.contains("the peak is at ω = ω_r = 2.646 s⁻¹ where A = 0.3536 m"),
            "{amp}"
        );
        assert!(amp.contains("A(0) = |F0|/k = 0.2222 m"), "{amp}");
        let phase = description(Figure::Phase, &a, &c);
        assert!(
            phase.contains("past ω0 the phase lag exceeds 90°"),
            "{phase}"
        );
        assert!(phase.contains("φ = 69.3°"), "{phase}");
        let tri = description(Figure::PhaseTriangle, &a, &c);
        assert!(tri.contains("ω0² − ω² = 2 s⁻² points right"), "{tri}");
        assert!(tri.contains("2/5.657 = 0.3536 m"), "{tri}");
        let roots = description(Figure::Roots, &a, &c);
        assert!(roots.contains("-1 + 2.828i and -1 - 2.828i"), "{roots}");
        let x = description(Figure::Displacement, &a, &c);
        assert!(x.contains("under 1% of A after 4.107 s"), "{x}");
    }

    #[test]
    fn above_omega0_the_triangle_leans_left() {
        let (a, c) = analysed(Params {
            omega: 4.0,
            ..Params::airplane_w()
        });
        let tri = description(Figure::PhaseTriangle, &a, &c);
        assert!(tri.contains("points left because ω is above ω0"), "{tri}");
        assert!(tri.contains("the wrong quadrant"), "{tri}");
    }

    #[test]
    fn each_regime_reads_its_own_way() {
        let w = Params::airplane_w();
        let undamped = analysed(Params {
            damping: 0.0,
            omega: 3.0,
            ..w
        });
        let text = description(Figure::Amplitude, &undamped.0, &undamped.1);
        assert!(text.contains("A is infinite at ω0 = 3"), "{text}");
        let text = description(Figure::Displacement, &undamped.0, &undamped.1);
        assert!(text.contains("grows without bound"), "{text}");
        let heavy = analysed(Params {
            damping: 6000.0,
            omega: 3.0,
            ..w
        });
        let text = description(Figure::Amplitude, &heavy.0, &heavy.1);
        assert!(text.contains("It has no peak"), "{text}");
        let text = description(Figure::Roots, &heavy.0, &heavy.1);
        assert!(text.contains("Two real negative roots"), "{text}");
        let critical = analysed(Params {
            damping: 5400.0,
            omega: 3.0,
            ..w
        });
        let text = description(Figure::Roots, &critical.0, &critical.1);
        assert!(text.contains("A double real root at r = −p = -3"), "{text}");
        let free = analysed(Params {
            stiffness: 0.0,
            omega: 1.0,
            ..w
        });
        let text = description(Figure::Roots, &free.0, &free.1);
        assert!(text.contains("r1 = 0"), "{text}");
    }

    #[test]
    fn every_figure_in_every_regime_has_words_and_no_broken_numbers() {
        for params in regimes() {
            let (a, c) = analysed(params);
            for fig in all() {
                // What the figure says, whichever module builds it.
                let d = crate::figures::describe(fig, &a, &c, crate::figures::Moment::START);
                let text = d.paragraph.clone();
                assert!(text.len() > 80, "{fig:?} {params:?}: {text}");
                for bad in [
                    "NaN",
                    "= undefined",
                    "undefined°",
                    "undefined m",
                    "undefined s",
                ] {
                    assert!(!text.contains(bad), "{fig:?} {params:?}: {text}");
                }
                for (label, value) in &d.values {
                    assert!(!label.is_empty() && !value.is_empty());
                    assert!(!value.contains("NaN"), "{fig:?} {params:?}: {value}");
                }
                let plot = matches!(
                    fig,
                    Figure::Displacement | Figure::Amplitude | Figure::Phase
                );
                assert_eq!(axes(fig, &a, &c).is_some(), plot, "{fig:?}");
            }
        }
    }
}
