//! Questions that read the free motion for a moment or a bound: when a released wing
//! first stops, first passes through equilibrium or has its swing halved; the range of
//! b, k or m for which it oscillates, has a resonant peak or never passes through
//! equilibrium; and a wing's b, k or m read back from its motion, or its k from a measured
//! peak.
//!
//! Each question is a function of the wing and the variant alone, so a structured
//! question can ask one as a part.

use super::sheet::{Parts, Sheet, ask, exact, form, named, numbers, times_t, trap};
use super::wing::Regime;
use crate::format::num;
use crate::model::{Analysis, Params};
use crate::practice::answer::UnitKind;
use crate::practice::question::{Misconception, RangeEnds, RangeKey, Topic};
use crate::practice::rng::Rng;
use std::f64::consts::{LN_2, PI};

fn forms(_topic: Topic) -> usize {
    3
}

/// Which of the three coefficients a range or inverse question is about.
fn unknown(v: usize) -> usize {
    (v / 27) % 3
}

pub(super) fn regimes(topic: Topic) -> &'static [Regime] {
    use Regime::*;
    match topic {
        Topic::TimeOfEvent => &[Peak, Peak, Peak, Peak, Peak, Flat, Undamped],
        Topic::ParameterRange => &[Peak, Peak, Peak, Flat, Critical, Over],
        _ => &[Peak, Peak, Peak, Peak, Flat],
    }
}

pub(super) fn units(topic: Topic, v: usize) -> Option<&'static [UnitKind]> {
    let f = form(v, forms(topic));
    Some(match topic {
        Topic::ParameterRange => match unknown(v) {
            0 => &[UnitKind::Damping],
            1 => &[UnitKind::Stiffness],
            _ => &[UnitKind::Mass],
        },
        Topic::InverseProblem => match f {
            0 => &[UnitKind::Damping],
            1 if reads_mass(v) => &[UnitKind::Mass],
            _ => &[UnitKind::Stiffness],
        },
        _ => return None,
    })
}

/// Whether an inverse question that reads the roots off a free motion asks for m (with k
/// given) rather than k (with m given): half of them.
fn reads_mass(v: usize) -> bool {
    (v / 324) % 2 == 1
}

/// The range a question's answer bounds, for a range of b, k or m: typed as a range
/// (`b < 3600`, `k > 2025`) it is marked by its side of the boundary too. Oscillating
/// and a resonant peak hold below a b and above a k or m; never passing through
/// equilibrium on the other side, the boundary in it (critical damping never overshoots).
pub(super) fn range(topic: Topic, v: usize) -> Option<RangeKey> {
    if topic != Topic::ParameterRange {
        return None;
    }
    let never_passes = form(v, forms(topic)) == 2;
    let quantity = unknown(v);
    let below = (quantity == 0) != never_passes;
    Some(RangeKey {
        name: ["b", "k", "m"][quantity],
        ends: if below {
            RangeEnds::Below
        } else {
            RangeEnds::Above
        },
        boundary_included: never_passes,
        strict: false,
    })
}

/// Starts of a released wing, m.
const RELEASES: [f64; 4] = [0.05, 0.1, 0.2, 0.02];

/// Sets a wing up for the topic, or None to draw another.
pub(super) fn prepare(topic: Topic, v: usize, p: &Params, _rng: &mut Rng) -> Option<Params> {
    let a = Analysis::new(p);
    let f = form(v, forms(topic));
    let with = |damping: f64, stiffness: f64, mass: f64, x0: f64, v0: f64| {
        Params::new(mass, stiffness, damping, p.force, p.omega, x0, v0).ok()
    };
    match topic {
        // Released from rest at x0: it must ring (and decay, to halve).
        Topic::TimeOfEvent => {
            let x0 = RELEASES[(v / 27) % RELEASES.len()];
            (a.damped_frequency.is_some() && (f != 2 || a.p > 0.0))
                .then(|| with(p.damping, p.stiffness, p.mass, x0, 0.0))
                .flatten()
        }
        // The wing on the boundary asked for, built from round m and k.
        Topic::ParameterRange => {
            let (m, k) = (p.mass, p.stiffness);
            // Oscillation ends (and overshooting ends) at b = 2√(mk); the peak at √(2mk).
            let b = if f == 1 {
                (2.0 * m * k).sqrt()
            } else {
                2.0 * (m * k).sqrt()
            };
            with(b, k, m, 0.0, 0.0)
        }
        // A released wing that rings; a peak to measure in the last form.
        Topic::InverseProblem => {
            let x0 = RELEASES[(v / 27) % RELEASES.len()];
            let v0 = [0.0, 0.1, -0.1][(v / 108) % 3];
            (a.damped_frequency.is_some()
                && a.p > 0.0
                && (f != 2 || a.resonance.omega_r().is_some()))
            .then(|| with(p.damping, p.stiffness, p.mass, x0, v0))
            .flatten()
        }
        _ => Some(*p),
    }
}

pub(super) fn parts(topic: Topic, s: &Sheet, v: usize) -> Parts {
    match topic {
        Topic::TimeOfEvent => time_of_event(s, v),
        Topic::ParameterRange => parameter_range(s, v),
        _ => inverse_problem(s, v),
    }
}

fn time_of_event(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let wd = a.damped_frequency.unwrap_or(f64::NAN);
    let x0 = exact(a.params.x0);
    let release = match (v / 3) % 3 {
        0 => format!(
            "{} It is pulled to x = {x0} m, held, and released from rest with no force acting.",
            s.free_intro(v)
        ),
        1 => format!(
            "{} With no drive, it is released from rest at x(0) = {x0} m.",
            s.free_intro(v)
        ),
        _ => format!(
            "{} At t = 0 it is let go from rest at x = {x0} m, and moves freely.",
            s.free_intro(v)
        ),
    };
    let motion = if a.p > 0.0 {
        format!(
            "Released from rest, x = x0·e^(−pt)(cos ω_d t + (p/ω_d)·sin ω_d t) with p = {} s⁻¹ and ω_d = {} s⁻¹.",
            s.p,
            num(wd)
        )
    } else {
        format!("With b = 0, x = x0·cos(ω0 t) with ω0 = {} s⁻¹.", s.w0)
    };
    match form(v, 3) {
        0 => {
            let t = PI / wd;
            let ask_text = match ask(v) {
                0 => "When (s) is it next at rest for an instant?",
                1 => "Find the time of the first instantaneous rest after the release, in s.",
                _ => "After how many seconds does the velocity x' first return to zero?",
            };
            let hints = vec![
                format!("{} {motion}", s.p_step()),
                "Differentiate: released from rest, x' = −x0·(ω0²/ω_d)·e^(−pt)·sin(ω_d t), which is 0 again when ω_d t = π.".to_string(),
            ];
            let solution = format!(
                "{motion}\nx' = −x0(ω0²/ω_d)e^(−pt)sin(ω_d t) = 0 first at ω_d t = π\nt = π/ω_d = π/{} = {} s.",
                num(wd),
                num(t)
            );
            let mut traps = vec![
                trap(
                    &[2.0 * t],
                    "That is a whole period 2π/ω_d: the wing is at rest again half a period after the release, at the far side.",
                ),
                named(
                    &[t / 2.0],
                    Misconception::QuarterPeriod,
                    "A quarter period in the wing is moving fastest near x = 0; it stops again at ω_d t = π.",
                ),
            ];
            if a.p > 0.0 {
                traps.push(named(
                    &[PI / a.omega0],
                    Misconception::NaturalForDamped,
                    "That uses ω0: the damped wing rings at ω_d = √(ω0² − p²), so it stops at π/ω_d.",
                ));
            }
            (
                format!("{release}\n{ask_text}"),
                numbers(&[t]),
                hints,
                solution,
                traps,
            )
        }
        1 => {
            let t = (PI - wd.atan2(a.p)) / wd;
            let ask_text = match ask(v) {
                0 => "When (s) does it first pass through the equilibrium position x = 0?",
                1 => "Find the first time after the release at which x = 0, in s.",
                _ => "How long after the release does the wing first cross its rest position?",
            };
            let hints = if a.p > 0.0 {
                vec![
                    format!("{} {motion}", s.p_step()),
                    "x = 0 where cos ω_d t + (p/ω_d) sin ω_d t = 0, that is tan(ω_d t) = −ω_d/p."
                        .to_string(),
                    format!(
                        "The first such time has ω_d t in (π/2, π): ω_d t = π − arctan(ω_d/p) = π − arctan({}/{}).",
                        num(wd),
                        s.p
                    ),
                ]
            } else {
                vec![
                    motion.clone(),
                    "cos(ω0 t) = 0 first at ω0 t = π/2.".to_string(),
                ]
            };
            let solution = if a.p > 0.0 {
                format!(
                    "{motion}\ncos ω_d t + (p/ω_d) sin ω_d t = 0 ⇔ tan ω_d t = −ω_d/p\nω_d t = π − arctan({}/{}) = {}\nt = {}/{} = {} s.",
                    num(wd),
                    s.p,
                    num(wd * t),
                    num(wd * t),
                    num(wd),
                    num(t)
                )
            } else {
                format!(
                    "{motion}\ncos(ω0 t) = 0 first at ω0 t = π/2: t = {} s.",
                    num(t)
                )
            };
            let mut traps = vec![trap(
                &[PI / wd],
                "That is when it stops again, at the far side; it crosses x = 0 before that.",
            )];
            if a.p > 0.0 {
                traps.push(named(
                    &[PI / (2.0 * wd)],
                    Misconception::QuarterPeriod,
                    "A quarter period is right only for a pure cosine: the (p/ω_d) sin ω_d t term moves the zero later.",
                ));
                traps.push(trap(
                    &[wd.atan2(a.p) / wd],
                    "That is arctan(ω_d/p)/ω_d, where tan ω_d t = +ω_d/p; the zero needs tan ω_d t = −ω_d/p, in the second quadrant: π − arctan(ω_d/p).",
                ));
            }
            (
                format!("{release}\n{ask_text}"),
                numbers(&[t]),
                hints,
                solution,
                traps,
            )
        }
        _ => {
            let t = LN_2 / a.p;
            let ask_text = match ask(v) {
                0 => "How long (s) does the amplitude of its oscillation take to halve?",
                1 => {
                    "Find the time for the envelope of the free motion to fall to half its starting size."
                }
                _ => "The swings shrink: after what time (s) is the envelope e^(−pt) one half?",
            };
            let hints = vec![
                "The envelope of the free oscillation is x0·e^(−pt)·√(1 + p²/ω_d²): only e^(−pt) changes.".to_string(),
                s.p_step(),
                format!("e^(−pt) = 1/2 ⇔ t = ln 2/p = {}/{}.", num(LN_2), s.p),
            ];
            let solution = format!(
                "{}\ne^(−pt) = ½ ⇔ t = ln 2/p = {}/{} = {} s.",
                s.p_step(),
                num(LN_2),
                s.p,
                num(t)
            );
            let traps = vec![
                named(
                    &[t / 2.0],
                    Misconception::BOverMForP,
                    format!(
                        "That takes p = b/m; the envelope is e^(−pt) with p = b/(2m) = {}.",
                        s.p
                    ),
                ),
                trap(
                    &[2f64.log10() / a.p],
                    "That uses log base 10; e^(−pt) = ½ needs the natural log, ln 2.",
                ),
            ];
            (
                format!("{release}\n{ask_text}"),
                numbers(&[t]),
                hints,
                solution,
                traps,
            )
        }
    }
}

fn parameter_range(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let pr = &a.params;
    let (m, k, b) = (pr.mass, pr.stiffness, pr.damping);
    let f = form(v, 3);
    // The property, and the factor c in the boundary b² = c·mk.
    let (property, c) = match f {
        0 => ("oscillates when displaced and released", 4.0),
        1 => ("has a resonant peak in its steady amplitude A(ω)", 2.0),
        _ => (
            "never passes through its equilibrium position when displaced and released from rest",
            4.0,
        ),
    };
    let other = if c == 4.0 { 2.0 } else { 4.0 };
    let boundary = |c: f64| match unknown(v) {
        0 => (c * m * k).sqrt(),
        1 => b * b / (c * m),
        _ => b * b / (c * k),
    };
    // Oscillation and a peak hold below a b (above a k or m); never passing
    // equilibrium is the other side.
    let below = f != 2;
    let (what, given, side) = match (unknown(v), below) {
        (0, true) => (
            "b (kg/s)",
            format!("m = {} kg and k = {} N/m", s.m, s.k),
            "the largest",
        ),
        (0, false) => (
            "b (kg/s)",
            format!("m = {} kg and k = {} N/m", s.m, s.k),
            "the smallest",
        ),
        (1, true) => (
            "k (N/m)",
            format!("m = {} kg and b = {} kg/s", s.m, s.b),
            "the smallest",
        ),
        (1, false) => (
            "k (N/m)",
            format!("m = {} kg and b = {} kg/s", s.m, s.b),
            "the largest",
        ),
        (_, true) => (
            "m (kg)",
            format!("k = {} N/m and b = {} kg/s", s.k, s.b),
            "the smallest",
        ),
        (_, false) => (
            "m (kg)",
            format!("k = {} N/m and b = {} kg/s", s.k, s.b),
            "the largest",
        ),
    };
    // The wing stands on the boundary (see `prepare`): the answer is its own b, k or m.
    let answer = [b, k, m][unknown(v)];
    let ask_text = match ask(v) {
        0 => format!(
            "A wing section has {given}. It {property} only for a range of {what}: find the boundary value of that range."
        ),
        1 => format!(
            "For a wing section with {given}, find {side} {what} for which it {property} (the end of the range)."
        ),
        _ => format!(
            "With {given}, the wing {property} for some values of {what} and not others. Give the value of {what} at which that changes."
        ),
    };
    let rule = match c as u8 {
        4 => {
            "the roots r = −p ± √(p² − ω0²) are complex (it oscillates) while p < ω0, that is b² < 4mk; at b² ≥ 4mk they are real and a release from rest never overshoots"
        }
        _ => "A(ω) has a peak at ω_r = √(ω0² − 2p²) only while 2p² < ω0², that is b² < 2mk",
    };
    let solve = match unknown(v) {
        0 => format!("b = √({}·m·k) = √({}·{}·{})", c, c, s.m, s.k),
        1 => format!("k = b²/({}m) = {}²/({}·{})", c, s.b, c, s.m),
        _ => format!("m = b²/({}k) = {}²/({}·{})", c, s.b, c, s.k),
    };
    let hints = vec![format!("The boundary: {rule}."), format!("So {solve}.")];
    let unit = ["kg/s", "N/m", "kg"][unknown(v)];
    let solution = format!("The boundary: {rule}.\n{solve} = {} {unit}.", num(answer));
    // With p = b/m in place of b/(2m): half the b, four times the k or m.
    let slip = if unknown(v) == 0 {
        answer / 2.0
    } else {
        answer * 4.0
    };
    let traps = vec![
        named(
            &[boundary(other)],
            Misconception::PeakForCritical,
            if c == 4.0 {
                "That is the bound for a resonant peak, b² = 2mk; oscillation (and overshooting) changes at critical damping, b² = 4mk."
            } else {
                "That is critical damping, b² = 4mk, where oscillation stops; the peak goes sooner, at b² = 2mk."
            },
        ),
        named(
            &[slip],
            Misconception::BOverMForP,
            "That uses p = b/m: with p = b/(2m), the condition on p turns into one on b² with a factor 4 (or 2 for the peak).",
        ),
    ];
    (ask_text, numbers(&[answer]), hints, solution, traps)
}

/// The free motion as a student reads it off a page: e^(−pt)(A cos ω_d t + B sin ω_d t).
fn free_solution(a: &Analysis) -> String {
    let wd = a.damped_frequency.unwrap_or(f64::NAN);
    let c1 = a.params.x0;
    let c2 = (a.params.v0 + a.p * c1) / wd;
    let five = |x: f64| crate::format::sig(x, 5);
    // No sine term where it rounds to 0 (a start with v0 = −p·x0).
    let sine = if five(c2) == "0" {
        String::new()
    } else if c2 < 0.0 {
        format!(" − {} sin({})", five(-c2), times_t(&five(wd)))
    } else {
        format!(" + {} sin({})", five(c2), times_t(&five(wd)))
    };
    format!(
        "x = e^(−{})({} cos({}){sine})",
        times_t(&five(a.p)),
        five(c1),
        times_t(&five(wd))
    )
}

fn inverse_problem(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let pr = &a.params;
    let m = pr.mass;
    let wd = a.damped_frequency.unwrap_or(f64::NAN);
    let f = form(v, 3);
    if f == 2 {
        let wr = a.resonance.omega_r().unwrap_or(f64::NAN);
        let k = pr.stiffness;
        let intro = match (v / 3) % 3 {
            0 => format!(
                "A wing section of mass m = {} kg with damping b = {} kg/s is driven at many frequencies; its steady amplitude is largest at ω = {} s⁻¹.",
                s.m,
                s.b,
                exact(wr)
            ),
            1 => format!(
                "A frequency sweep of a wing section (m = {} kg, b = {} kg/s) finds the resonant peak at ω_r = {} s⁻¹.",
                s.m,
                s.b,
                exact(wr)
            ),
            _ => format!(
                "The amplitude response of a wing section of mass m = {} kg and damping b = {} kg/s peaks at {} s⁻¹.",
                s.m,
                s.b,
                exact(wr)
            ),
        };
        let ask_text = match ask(v) {
            0 => "Find the stiffness k (N/m).",
            1 => "What is the spring stiffness k, in N/m?",
            _ => "Deduce k in N/m.",
        };
        let hints = vec![
            "The peak is at ω_r = √(ω0² − 2p²), so ω0² = ω_r² + 2p².".to_string(),
            format!("{} ω0² = {}² + 2·{}².", format_p(s), exact(wr), s.p),
            "k = m·ω0².".to_string(),
        ];
        let solution = format!(
            "p = b/(2m) = {} s⁻¹; ω0² = ω_r² + 2p² = {} + {} = {} s⁻²\nk = mω0² = {}·{} = {} N/m.",
            s.p,
            num(wr * wr),
            num(2.0 * a.p * a.p),
            num(a.omega0_sq),
            s.m,
            num(a.omega0_sq),
            num(k)
        );
        let traps = vec![
            named(
                &[m * wr * wr],
                Misconception::ResonantForNatural,
                "That is m·ω_r²: the peak sits below ω0, at ω_r² = ω0² − 2p², so ω0² = ω_r² + 2p².",
            ),
            named(
                &[m * (wr * wr + a.p * a.p)],
                Misconception::DampedForResonant,
                "That treats the peak as ω_d, with ω0² = ω_r² + p²; the driven peak is at ω_r² = ω0² − 2p².",
            ),
        ];
        return (
            format!("{intro}\n{ask_text}"),
            numbers(&[k]),
            hints,
            solution,
            traps,
        );
    }
    let solution_text = free_solution(a);
    if f == 1 && reads_mass(v) {
        return mass_from_solution(s, v, &solution_text);
    }
    let intro = match (v / 3) % 3 {
        0 => format!(
            "The free motion of a wing section of mass m = {} kg is {solution_text} (x in m, t in s).",
            s.m
        ),
        1 => format!(
            "Released with no drive, a wing section of mass m = {} kg moves as {solution_text}.",
            s.m
        ),
        _ => format!(
            "A record of a wing section's free vibration (m = {} kg) fits {solution_text}.",
            s.m
        ),
    };
    let b = pr.damping;
    let k = pr.stiffness;
    if f == 0 {
        let ask_text = match ask(v) {
            0 => "Find the damping constant b (kg/s).",
            1 => "What is the damper's constant b, in kg/s?",
            _ => "Deduce b in kg/s from the solution.",
        };
        let hints = vec![
            "The envelope is e^(−pt) with p = b/(2m): read p off the exponent.".to_string(),
            format!("p = {} s⁻¹, so b = 2mp.", s.p),
        ];
        let solution = format!(
            "The exponent gives p = {} s⁻¹, and p = b/(2m): b = 2·{}·{} = {} kg/s.",
            s.p,
            s.m,
            s.p,
            num(b)
        );
        let traps = vec![named(
            &[m * a.p],
            Misconception::BOverMForP,
            "That takes p = b/m; p = b/(2m), so b = 2mp.",
        )];
        return (
            format!("{intro}\n{ask_text}"),
            numbers(&[b]),
            hints,
            solution,
            traps,
        );
    }
    let ask_text = match ask(v) {
        0 => "Find the stiffness k (N/m).",
        1 => "What stiffness k (N/m) does the wing's structure have?",
        _ => "Deduce the spring constant k, in N/m, from the solution.",
    };
    let hints = vec![
        "The roots are −p ± iω_d with ω_d² = ω0² − p²: so ω0² = ω_d² + p².".to_string(),
        format!(
            "p = {} s⁻¹ and ω_d = {} s⁻¹: ω0² = {}² + {}².",
            s.p,
            crate::format::sig(wd, 5),
            crate::format::sig(wd, 5),
            s.p
        ),
        "k = m·ω0².".to_string(),
    ];
    let solution = format!(
        "p = {} s⁻¹, ω_d = {} s⁻¹: ω0² = ω_d² + p² = {} + {} = {} s⁻²\nk = mω0² = {}·{} = {} N/m.",
        s.p,
        crate::format::sig(wd, 5),
        num(wd * wd),
        num(a.p * a.p),
        num(a.omega0_sq),
        s.m,
        num(a.omega0_sq),
        num(k)
    );
    let traps = vec![
        named(
            &[m * wd * wd],
            Misconception::DampedForNatural,
            "That is m·ω_d²: ω_d is the damped frequency, and ω0² = ω_d² + p².",
        ),
        trap(
            &[m * (wd * wd - a.p * a.p)],
            "That subtracts p²: ω_d² = ω0² − p², so ω0² = ω_d² + p².",
        ),
    ];
    (
        format!("{intro}\n{ask_text}"),
        numbers(&[k]),
        hints,
        solution,
        traps,
    )
}

/// The mass of a wing whose stiffness is given, read off its free motion: the roots
/// −p ± iω_d give ω0² = ω_d² + p², and m = k/ω0².
fn mass_from_solution(s: &Sheet, v: usize, solution_text: &str) -> Parts {
    let a = s.a;
    let k = a.params.stiffness;
    let wd = a.damped_frequency.unwrap_or(f64::NAN);
    let five = |x: f64| crate::format::sig(x, 5);
    let intro = match (v / 3) % 3 {
        0 => format!(
            "The free motion of a wing section on a structure of stiffness k = {} N/m is {solution_text} (x in m, t in s).",
            s.k
        ),
        1 => format!(
            "Released with no drive, a wing section held by a spring of stiffness k = {} N/m moves as {solution_text}.",
            s.k
        ),
        _ => format!(
            "A record of the free vibration of a wing section (k = {} N/m) fits {solution_text}.",
            s.k
        ),
    };
    let ask_text = match ask(v) {
        0 => "Find the mass m (kg) of the wing section.",
        1 => "What is the wing section's mass m, in kg?",
        _ => "Deduce m in kg from the solution.",
    };
    let hints = vec![
        "The roots are −p ± iω_d with ω_d² = ω0² − p²: so ω0² = ω_d² + p².".to_string(),
        format!(
            "p = {} s⁻¹ and ω_d = {} s⁻¹: ω0² = {}² + {}².",
            s.p,
            five(wd),
            five(wd),
            s.p
        ),
        "ω0² = k/m, so m = k/ω0².".to_string(),
    ];
    let solution = format!(
        "p = {} s⁻¹, ω_d = {} s⁻¹: ω0² = ω_d² + p² = {} + {} = {} s⁻²\nm = k/ω0² = {}/{} = {} kg.",
        s.p,
        five(wd),
        num(wd * wd),
        num(a.p * a.p),
        num(a.omega0_sq),
        s.k,
        num(a.omega0_sq),
        num(a.params.mass)
    );
    let traps = vec![
        named(
            &[k / (wd * wd)],
            Misconception::DampedForNatural,
            "That is k/ω_d²: ω_d is the damped frequency, and ω0² = ω_d² + p².",
        ),
        trap(
            &[k / (wd * wd - a.p * a.p)],
            "That subtracts p²: ω_d² = ω0² − p², so ω0² = ω_d² + p².",
        ),
    ];
    (
        format!("{intro}\n{ask_text}"),
        numbers(&[a.params.mass]),
        hints,
        solution,
        traps,
    )
}

fn format_p(s: &Sheet) -> String {
    format!("p = b/(2m) = {}/(2·{}) = {} s⁻¹;", s.b, s.m, s.p)
}
