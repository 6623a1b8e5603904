//! The common slips, added to a question once its wing is chosen, in every topic where
//! each can occur: the initial conditions fitted to x_c alone, the transient dropped, p =
//! b/m, the ½ of a mean left out, F0/k for the amplitude, energy for power, ω0 for ω_d,
//! a lead for the lag, the 4/p rule of thumb, and an intermediate value rounded.
//!
//! Each slip is the answer worked the wrong way, from the same wing: a trap naming its
//! misconception. A slip is kept where it is more than [`SLIP_MARGIN`] from the right
//! answer, so that it names a conceptual mistake even where it lies within 2% of the
//! answer (close is for rounding only); the wing is not redrawn for it, as it is for the
//! family's own traps ([`TRAP_MARGIN`]). A new topic opts in by adding its line to
//! [`slips`] (and, for a numeric answer, to [`intermediates`]).

use super::papers::{Steady, basis_at, basis_samples, expression, forms, plus, transient_text};
use super::sheet::form;
use super::sheet::{TRAP_MARGIN, trap_distance};
use crate::practice::question::TOLERANCE;

/// How far a slip must be from the right answer to be named: twice the tolerance, so
/// that an answer within the tolerance of the slip is not within it of the answer.
const SLIP_MARGIN: f64 = 2.0 * TOLERANCE;
use crate::format;
use crate::model::{Analysis, Complementary, Params};
use crate::practice::answer::{Answer, ExpressionAnswer};
use crate::practice::question::{Misconception, Question, Topic, Trap};
use std::f64::consts::PI;

/// Adds the slips that apply to `q` (built from `variant`) and that its traps do not
/// name already. `rebuild` builds the same question on other parameters (for a rounded
/// intermediate).
pub(super) fn add(q: &mut Question, variant: usize, rebuild: &dyn Fn(&Params) -> Question) {
    let a = q.analysis();
    let mut found = slips(q, &a, variant);
    found.extend(rounded_intermediates(q, &a, variant, rebuild));
    for t in found {
        let named = t.misconception;
        let rounding = named == Some(Misconception::RoundedIntermediate);
        let known = !rounding && q.traps.iter().any(|old| old.misconception == named);
        let distance = slip_distance(q, &t.answer);
        // A slip nearer the answer than that could be a rounding of it; a rounded
        // intermediate is a rounding, and only has to differ.
        let apart = if rounding {
            distance > 1e-6
        } else {
            distance > SLIP_MARGIN
        };
        if !known && distance.is_finite() && apart {
            q.traps.push(t);
        }
    }
}

/// How far a slip's answer is from `q`'s: each number relative to its own size (the
/// constants of x_c on the scale of the larger), roots and functions as [`trap_distance`]
/// measures them.
fn slip_distance(q: &Question, trap: &Answer) -> f64 {
    match (&q.answer, trap) {
        (Answer::Numbers(e), Answer::Numbers(t))
            if e.len() == t.len() && q.topic != Topic::Roots =>
        {
            let floor = if q.topic == Topic::Constants {
                0.1 * e.iter().fold(0.0f64, |m, x| m.max(x.abs()))
            } else {
                0.0
            };
            e.iter()
                .zip(t)
                .map(|(e, t)| (t - e).abs() / e.abs().max(floor).max(1e-300))
                .fold(0.0, f64::max)
        }
        _ => family_distance(&q.answer, trap),
    }
}

/// [`trap_distance`], with a function of t whose free constants multiply other
/// functions than the answer's counted as a different answer.
fn family_distance(answer: &Answer, trap: &Answer) -> f64 {
    if let (Answer::Expression(e), Answer::Expression(t)) = (answer, trap)
        && e.basis.len() == t.basis.len()
        && !e.basis.is_empty()
    {
        let apart = e.basis.iter().zip(&t.basis).any(|(u, w)| {
            let scale = u.iter().fold(0.0f64, |m, x| m.max(x.abs())).max(1e-300);
            u.iter()
                .zip(w)
                .any(|(x, y)| (x - y).abs() > TRAP_MARGIN * scale)
        });
        if apart {
            return 1.0;
        }
    }
    trap_distance(answer, trap)
}

fn named(answer: Answer, m: Misconception, why: impl Into<String>) -> Trap {
    Trap {
        answer,
        explanation: why.into(),
        misconception: Some(m),
    }
}

fn numbers(v: &[f64]) -> Answer {
    Answer::Numbers(v.to_vec())
}

/// The wing with its damping doubled: what p = b/m gives, wherever b enters through p.
fn doubled(a: &Analysis) -> Analysis {
    Analysis::new(&Params {
        damping: 2.0 * a.params.damping,
        ..a.params
    })
}

/// x_p with the amplitude F0/k (its sign kept).
fn static_steady(a: &Analysis, xp: Steady) -> Steady {
    let amp = a.params.force / a.params.stiffness;
    Steady {
        amp: amp.abs().copysign(xp.amp),
        ..xp
    }
}

/// The motion X = x_p + x_c from (x0, v0), with x_c in `basis`; with `on_cf`, its
/// constants fitted to x(0) and x'(0) by x_c alone, as if x_p were not there.
fn motion(a: &Analysis, xp: Steady, basis: Complementary, on_cf: bool) -> Motion {
    let (y0, y1) = if on_cf {
        (a.params.x0, a.params.v0)
    } else {
        (a.params.x0 - xp.at(0.0), a.params.v0 - xp.rate_at(0.0))
    };
    let (c1, c2) = basis.constants(y0, y1);
    Motion {
        text: plus(&xp.text(), &transient_text(&basis, Some(c1), Some(c2))),
        f: Box::new(move |t| {
            let (u, w) = basis_at(&basis, t);
            xp.at(t) + c1 * u + c2 * w
        }),
    }
}

/// The motion from (x0, v0) with x_p leading the drive (its text written with the lead).
fn motion_lead(a: &Analysis, lead: Steady, basis: Complementary) -> Motion {
    let (c1, c2) = basis.constants(a.params.x0 - lead.at(0.0), a.params.v0 - lead.rate_at(0.0));
    Motion {
        text: plus(
            &lead.text_lead(),
            &transient_text(&basis, Some(c1), Some(c2)),
        ),
        f: Box::new(move |t| {
            let (u, w) = basis_at(&basis, t);
            lead.at(t) + c1 * u + c2 * w
        }),
    }
}

/// A function of t and its text.
struct Motion {
    text: String,
    f: Box<dyn Fn(f64) -> f64>,
}

impl Motion {
    /// x_p alone.
    fn steady(xp: Steady) -> Motion {
        Motion {
            text: xp.text(),
            f: Box::new(move |t| xp.at(t)),
        }
    }

    /// x_p with a lead for its lag.
    fn lead(xp: Steady) -> Motion {
        Motion {
            text: xp.text_lead(),
            f: Box::new(move |t| xp.at(t)),
        }
    }

    /// The family x_p + span of `basis`, its constants written A and B.
    fn family(self, basis: &Complementary) -> Motion {
        Motion {
            text: plus(&transient_text(basis, None, None), &self.text),
            f: self.f,
        }
    }
}

/// ω0 in place of ω_d in an underdamped wing's transient.
fn natural_basis(a: &Analysis) -> Option<Complementary> {
    match a.complementary {
        Complementary::Underdamped { p, .. } if p > 0.0 => Some(Complementary::Underdamped {
            p,
            omega_d: a.omega0,
        }),
        _ => None,
    }
}

fn sampled(times: &[f64], m: Motion, basis: Vec<Vec<f64>>) -> Answer {
    expression(m.text, times.to_vec(), m.f, basis)
}

/// The slips of `q`'s topic, worked on its wing.
fn slips(q: &Question, a: &Analysis, v: usize) -> Vec<Trap> {
    use Misconception as M;
    let f = form(v, forms(q.topic));
    let p = a.p;
    let (k, b) = (a.params.stiffness, a.params.damping);
    let omega = a.params.omega;
    let static_amp = a.params.force / k;
    let amp = a.amplitude();
    let mut out = Vec::new();
    let times: Vec<f64> = match &q.answer {
        Answer::Expression(ExpressionAnswer { times, .. }) => times.clone(),
        _ => Vec::new(),
    };
    let sine = q.topic == Topic::SineDrive;
    let xp = Steady::of(a, sine);
    let two = doubled(a);
    let lead = Steady { phi: -xp.phi, ..xp };
    match (q.topic, f) {
        (Topic::Roots, _) if natural_basis(a).is_some() => {
            out.push(named(
                numbers(&[-p, a.omega0, -p, -a.omega0]),
                M::NaturalForDamped,
                "Those have ω0 for the imaginary part; the roots are −p ± iω_d, with ω_d = √(ω0² − p²).",
            ));
        }
        // The family names ω0 for ω_d beyond 2%; here wherever it is clear.
        (Topic::LogDecrement, 0 | 1) if natural_basis(a).is_some() => {
            let delta = p * 2.0 * PI / a.omega0;
            let ratio = f == 0;
            out.push(named(
                numbers(&[if ratio { (-delta).exp() } else { delta }]),
                M::NaturalForDamped,
                "That uses the undamped period 2π/ω0; successive maxima are 2π/ω_d apart, with ω_d = √(ω0² − p²).",
            ));
        }
        (Topic::Period, _) => {
            if let Some(wd) = two.damped_frequency.filter(|_| p > 0.0) {
                out.push(named(
                    numbers(&[2.0 * PI / wd]),
                    M::BOverMForP,
                    format!(
                        "That uses p = b/m in ω_d = √(ω0² − p²); p = b/(2m) = {}.",
                        format::num(p)
                    ),
                ));
            }
        }
        (Topic::FrequencyHz, 1) => {
            if let Some(wd) = two.damped_frequency.filter(|_| p > 0.0) {
                out.push(named(
                    numbers(&[wd / (2.0 * PI)]),
                    M::BOverMForP,
                    format!(
                        "That uses p = b/m in ω_d = √(ω0² − p²); p = b/(2m) = {}.",
                        format::num(p)
                    ),
                ));
            }
        }
        (Topic::Amplitude, _) | (Topic::SineDrive, 1) => {
            out.push(named(
                numbers(&[static_amp]),
                M::StaticForAmplitude,
                M::StaticForAmplitude.explanation(),
            ));
            if let (Some(a2), true) = (two.amplitude(), p > 0.0) {
                out.push(named(
                    numbers(&[a2]),
                    M::BOverMForP,
                    format!(
                        "That uses p = b/m in p(iω); 2pω = (b/m)·ω with p = b/(2m) = {}.",
                        format::num(p)
                    ),
                ));
            }
        }
        (Topic::PeakAmplitude, _) => {
            out.push(named(
                numbers(&[static_amp]),
                M::StaticForAmplitude,
                M::StaticForAmplitude.explanation(),
            ));
            if let Some(wd) = two.damped_frequency {
                out.push(named(
                    numbers(&[a.force_per_mass / (2.0 * two.p * wd)]),
                    M::BOverMForP,
                    format!(
                        "That uses p = b/m in (F0/m)/(2p·ω_d); p = b/(2m) = {}.",
                        format::num(p)
                    ),
                ));
            }
        }
        (Topic::SteadyState, _) => {
            out.push(named(
                numbers(&[static_amp, omega]),
                M::StaticForAmplitude,
                M::StaticForAmplitude.explanation(),
            ));
            if let (Some(a2), true) = (two.amplitude(), p > 0.0) {
                out.push(named(
                    numbers(&[a2, omega]),
                    M::BOverMForP,
                    format!(
                        "That amplitude uses p = b/m; p = b/(2m) = {}.",
                        format::num(p)
                    ),
                ));
            }
        }
        (Topic::EnergyPerCycle, f) => {
            if let Some(amp) = amp {
                out.push(named(
                    numbers(&[0.5 * b * omega * omega * amp * amp]),
                    M::EnergyForPower,
                    "That is the mean power ½·b·ω²·A² in W; the energy per cycle is that times the period 2π/ω, π·b·ω·A² in J.",
                ));
                // Where A is worked out, not given.
                if f == 0 {
                    out.push(named(
                        numbers(&[PI * b * omega * static_amp * static_amp]),
                        M::StaticForAmplitude,
                        "That uses A = F0/k, the static deflection; the forced amplitude is (F0/m)/|p(iω)|.",
                    ));
                    if let Some(a2) = two.amplitude() {
                        out.push(named(
                            numbers(&[PI * b * omega * a2 * a2]),
                            M::BOverMForP,
                            format!(
                                "That A uses p = b/m in p(iω); p = b/(2m) = {}.",
                                format::num(p)
                            ),
                        ));
                    }
                }
            }
        }
        (Topic::AveragePower, 0) => {
            if let Some(amp) = amp {
                out.push(named(
                    numbers(&[PI * b * omega * amp * amp]),
                    M::EnergyForPower,
                    "That is the energy per cycle π·b·ω·A² in J; the mean power is that over the period 2π/ω, ½·b·ω²·A² in W.",
                ));
                out.push(named(
                    numbers(&[0.5 * b * omega * omega * static_amp * static_amp]),
                    M::StaticForAmplitude,
                    "That uses A = F0/k, the static deflection; the forced amplitude is (F0/m)/|p(iω)|.",
                ));
                if let Some(a2) = two.amplitude() {
                    out.push(named(
                        numbers(&[0.5 * b * omega * omega * a2 * a2]),
                        M::BOverMForP,
                        format!(
                            "That A uses p = b/m in p(iω); p = b/(2m) = {}.",
                            format::num(p)
                        ),
                    ));
                }
            }
        }
        (Topic::AveragePower, 2) => {
            let f0 = a.params.force;
            out.push(named(
                numbers(&[PI * f0 * f0 / (b * a.omega0)]),
                M::EnergyForPower,
                "That is the energy per cycle at ω0, π·F0²/(b·ω0) in J; the mean power there is F0²/(2b) in W.",
            ));
        }
        (Topic::SettlingTime, _) if p > 0.0 => {
            out.push(named(
                numbers(&[4.0 / p]),
                M::RuleOfThumb,
                M::RuleOfThumb.explanation(),
            ));
        }
        (Topic::ParticularSolution, _) | (Topic::SineDrive, 0) => {
            // The family names a lead where it is large; here wherever it is clear.
            out.push(named(
                sampled(&times, Motion::lead(lead), Vec::new()),
                M::PhaseLead,
                "That leads the drive: the response lags it by φ = arg p(iω), between 0 and π, so the phase is ωt − φ.",
            ));
            out.push(named(
                sampled(&times, Motion::steady(static_steady(a, xp)), Vec::new()),
                M::StaticForAmplitude,
                "That amplitude is F0/k, the static deflection; the forced amplitude is (F0/m)/|p(iω)|.",
            ));
            if p > 0.0 {
                out.push(named(
                    sampled(&times, Motion::steady(Steady::of(&two, sine)), Vec::new()),
                    M::BOverMForP,
                    format!(
                        "That x_p uses p = b/m in p(iω); p = b/(2m) = {}.",
                        format::num(p)
                    ),
                ));
            }
        }
        (Topic::GeneralSolution, _) => {
            let c = a.complementary;
            let basis = basis_samples(&c, &times);
            if let Some(n) = natural_basis(a) {
                out.push(named(
                    sampled(&times, Motion::steady(xp).family(&n), basis_samples(&n, &times)),
                    M::NaturalForDamped,
                    "That transient oscillates at ω0; the damped free motion runs at ω_d = √(ω0² − p²).",
                ));
            }
            out.push(named(
                sampled(&times, Motion::lead(lead).family(&c), basis.clone()),
                M::PhaseLead,
                "That x_p leads the drive: the response lags it by φ = arg p(iω), so the phase is ωt − φ.",
            ));
            out.push(named(
                sampled(&times, Motion::steady(static_steady(a, xp)).family(&c), basis.clone()),
                M::StaticForAmplitude,
                "That x_p has the amplitude F0/k, the static deflection; the forced amplitude is (F0/m)/|p(iω)|.",
            ));
            if p > 0.0 {
                out.push(named(
                    sampled(
                        &times,
                        Motion::steady(Steady::of(&two, false)).family(&two.complementary),
                        basis_samples(&two.complementary, &times),
                    ),
                    M::BOverMForP,
                    format!(
                        "That uses p = b/m in the transient and in p(iω); p = b/(2m) = {}.",
                        format::num(p)
                    ),
                ));
            }
        }
        (Topic::IvpSolution, _) | (Topic::SineDrive, 2) | (Topic::ConstantDrive, 1) => {
            let c = a.complementary;
            out.push(named(
                sampled(&times, Motion::steady(xp), Vec::new()),
                M::TransientDropped,
                "That is x_p alone: X = x_p + x_c, and the transient is there (with the constants the initial conditions give) until it dies away.",
            ));
            out.push(named(
                sampled(&times, motion(a, xp, c, true), Vec::new()),
                M::InitialConditionsOnCf,
                M::InitialConditionsOnCf.explanation(),
            ));
            if let Some(n) = natural_basis(a) {
                out.push(named(
                    sampled(&times, motion(a, xp, n, false), Vec::new()),
                    M::NaturalForDamped,
                    "That transient oscillates at ω0; the damped free motion runs at ω_d = √(ω0² − p²).",
                ));
            }
            if q.topic != Topic::ConstantDrive {
                out.push(named(
                    sampled(&times, motion_lead(a, lead, c), Vec::new()),
                    M::PhaseLead,
                    "That x_p leads the drive: the response lags it by φ = arg p(iω), so the phase is ωt − φ.",
                ));
                out.push(named(
                    sampled(&times, motion(a, static_steady(a, xp), c, false), Vec::new()),
                    M::StaticForAmplitude,
                    "That x_p has the amplitude F0/k, the static deflection; the forced amplitude is (F0/m)/|p(iω)|.",
                ));
            }
            if p > 0.0 {
                out.push(named(
                    sampled(
                        &times,
                        motion(&two, Steady::of(&two, sine), two.complementary, false),
                        Vec::new(),
                    ),
                    M::BOverMForP,
                    format!(
                        "That uses p = b/m in the transient and in x_p; p = b/(2m) = {}.",
                        format::num(p)
                    ),
                ));
            }
        }
        _ => {}
    }
    out
}

/// A value a topic's working passes through, which a student may round too soon.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Intermediate {
    /// ω0 = √(k/m).
    Omega0,
    /// ω0² = k/m.
    Omega0Sq,
    /// p = b/(2m).
    P,
    /// ω_d = √(ω0² − p²).
    OmegaD,
    /// |p(iω)|.
    Modulus,
    /// The steady amplitude A.
    Amplitude,
}

/// The intermediates of each topic's route (for its form), in the order the working meets
/// them.
fn intermediates(topic: Topic, f: usize) -> &'static [Intermediate] {
    use Intermediate::*;
    match (topic, f) {
        (Topic::NaturalFrequency, _) => &[Omega0Sq],
        (Topic::DampedFrequency | Topic::ResonantFrequency, _) => &[P, Omega0Sq, Omega0],
        (Topic::Roots | Topic::Phase, _) => &[P, Omega0Sq],
        (Topic::Amplitude | Topic::SteadyState, _) | (Topic::SineDrive, 1) => {
            &[P, Omega0Sq, Modulus]
        }
        (Topic::QualityFactor, _) => &[P, Omega0],
        (Topic::Period, _) => &[P, Omega0Sq, OmegaD],
        (Topic::FrequencyHz, _) => &[P, Omega0, OmegaD],
        (Topic::LogDecrement, 0 | 1) => &[P, OmegaD],
        (Topic::SettlingTime, _) => &[P],
        (Topic::PeakAmplitude, _) => &[P, Omega0Sq, OmegaD],
        (Topic::EnergyPerCycle, 0) | (Topic::AveragePower, 0) => &[Amplitude],
        (Topic::PureResonance, 0 | 2) => &[Omega0],
        (Topic::ConstantDrive, 2) => &[P, OmegaD],
        _ => &[],
    }
}

/// The answer worked with one intermediate rounded to 2 or 3 figures and carried on:
/// the same question rebuilt on the wing whose value it is.
fn rounded_intermediates(
    q: &Question,
    a: &Analysis,
    v: usize,
    rebuild: &dyn Fn(&Params) -> Question,
) -> Vec<Trap> {
    let Answer::Numbers(right) = &q.answer else {
        return Vec::new();
    };
    let pr = a.params;
    let (m, p) = (pr.mass, a.p);
    let mut out = Vec::new();
    for &i in intermediates(q.topic, form(v, forms(q.topic))) {
        let (name, exact) = match i {
            Intermediate::Omega0 => ("ω0", Some(a.omega0)),
            Intermediate::Omega0Sq => ("ω0² = k/m", Some(a.omega0_sq)),
            Intermediate::P => ("p", Some(p)),
            Intermediate::OmegaD => ("ω_d", a.damped_frequency),
            Intermediate::Modulus => (
                "|p(iω)|",
                Some(crate::model::response::p_of_i_omega(p, a.omega0_sq, pr.omega).norm()),
            ),
            Intermediate::Amplitude => ("A", a.amplitude()),
        };
        let Some(exact) = exact.filter(|x| x.is_finite() && *x != 0.0) else {
            continue;
        };
        for figures in [2, 3] {
            let r = format::sig(exact, figures).parse::<f64>().unwrap_or(exact);
            if (r - exact).abs() <= 1e-9 * exact.abs() {
                continue;
            }
            let wing = match i {
                Intermediate::Omega0 => Params {
                    stiffness: m * r * r,
                    ..pr
                },
                Intermediate::Omega0Sq => Params {
                    stiffness: m * r,
                    ..pr
                },
                Intermediate::P => Params {
                    damping: 2.0 * m * r,
                    ..pr
                },
                Intermediate::OmegaD => Params {
                    stiffness: m * (r * r + p * p),
                    ..pr
                },
                Intermediate::Modulus => Params {
                    force: pr.force * exact / r,
                    ..pr
                },
                Intermediate::Amplitude => Params {
                    force: pr.force * r / exact,
                    ..pr
                },
            };
            if Params::new(
                wing.mass,
                wing.stiffness,
                wing.damping,
                wing.force,
                wing.omega,
                wing.x0,
                wing.v0,
            )
            .is_err()
            {
                continue;
            }
            let Answer::Numbers(slipped) = rebuild(&wing).answer else {
                continue;
            };
            // The answer itself rounded is a rounding of the answer, not of a step.
            let just_rounded = slipped.iter().zip(right).all(|(s, e)| {
                let re = format::sig(*e, figures).parse::<f64>().unwrap_or(*e);
                (s - re).abs() <= 1e-9 * e.abs()
            });
            if slipped.len() != right.len()
                || just_rounded
                || slipped.iter().any(|x| !x.is_finite())
            {
                continue;
            }
            out.push(named(
                Answer::Numbers(slipped),
                Misconception::RoundedIntermediate,
                format!(
                    "That is what {name} rounded to {} gives (it is {}): keep 4 or more figures in intermediate steps and round only the answer.",
                    format::sig(r, figures),
                    format::sig(exact, 6)
                ),
            ));
        }
    }
    out
}
