//! Questions in parts: a template for each structured topic, each on a fresh wing drawn
//! by the rules single questions use ([`super::wing::wing`]), its parts built from the
//! single topics' builders where one asks the same thing (so a part's key, hints, worked
//! solution and known wrong answers are those of the single question), and a mark
//! scheme for every part.
//!
//! - `build`: the marks of a scheme, a part from a question, the complementary-function
//!   part.
//! - `solutions`: trial PI and IVP, pure resonance, a constant load, a given trial.
//! - `response`: the exponential response formula, choosing the damping, the resonance
//!   peak, energy and Q.
//!
//! Direction: `build` ← `solutions`, `response`

mod build;
mod response;
mod solutions;

use super::generate::traps_clear;
use super::wing::{Regime, force_per_mass, wing};
use crate::model::{Analysis, DampingCase, Params};
use crate::practice::answer::Answer;
use crate::practice::question::Topic;
use crate::practice::rng::Rng;
use crate::practice::structured::StructuredQuestion;

/// The regimes a template's wings are drawn from, each listed once per share.
fn regimes(topic: Topic) -> &'static [Regime] {
    use Regime::*;
    match topic {
        Topic::PaperTrialIvp => &[Peak, Peak, Peak, Peak, Flat, Over, Critical],
        Topic::PaperVerifyTrial => &[Peak, Peak, Peak, Flat, Over, Critical],
        Topic::PaperPureResonance => &[Undamped],
        Topic::PaperConstantLoad => &[Peak, Peak, Peak, Flat],
        Topic::PaperDampingDesign => &[Peak, Peak, Flat, Over, Over, Critical],
        Topic::PaperErf | Topic::PaperResonancePeak | Topic::PaperEnergy => &[Peak],
        _ => &[Peak],
    }
}

/// Round drive frequencies for a second ω (s⁻¹).
const OMEGAS: [f64; 18] = [
    1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0, 12.0, 15.0, 20.0, 25.0, 30.0, 40.0,
    50.0,
];
/// p (s⁻¹) for a second damper setting.
const PS: [f64; 16] = [
    0.1, 0.2, 0.25, 0.4, 0.5, 0.6, 0.75, 0.8, 1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0,
];

/// A wing set up for `topic` and the template's one further choice (a second ω, a second
/// b, an amplitude to reach), or None to draw another.
fn prepare(topic: Topic, base: &Params, rng: &mut Rng) -> Option<(Params, f64)> {
    let a = Analysis::new(base);
    let (m, k) = (base.mass, base.stiffness);
    let with = |damping: f64, force: f64, omega: f64, x0: f64, v0: f64| {
        Params::new(m, k, damping, force, omega, x0, v0).ok()
    };
    match topic {
        Topic::PaperTrialIvp | Topic::PaperVerifyTrial => {
            // A drive away from ω0, so the trial's two terms both matter.
            (base.damping > 0.0 && base.omega != a.omega0).then_some((*base, 0.0))
        }
        Topic::PaperPureResonance => {
            let w0 = a.omega0;
            let rates: Vec<f64> = (1..=8).map(|i| f64::from(i) * 0.005).collect();
            let rate = rng.pick(&rates)?;
            let reaches: Vec<f64> = solutions::REACH
                .iter()
                .copied()
                .filter(|l| (2.0..=200.0).contains(&(l / rate)))
                .collect();
            let reach = rng.pick(&reaches)?;
            with(0.0, m * rate * 2.0 * w0, w0, base.x0, base.v0).map(|p| (p, reach))
        }
        Topic::PaperConstantLoad => {
            let fpm = force_per_mass(rng, 1.0 / a.omega0_sq)?;
            let q = with(base.damping, m * fpm, 0.0, 0.0, 0.0)?;
            (Analysis::new(&q).case() == DampingCase::Underdamped).then_some((q, 0.0))
        }
        Topic::PaperDampingDesign => {
            let fits: Vec<f64> = PS
                .iter()
                .copied()
                .filter(|p| (0.01..=0.6).contains(&(p * p / a.omega0_sq)))
                .map(|p| 2.0 * m * p)
                .filter(|b2| (b2 - base.damping).abs() > 0.05 * base.damping.max(1.0))
                .collect();
            let b2 = rng.pick(&fits)?;
            Some((with(base.damping, base.force, base.omega, 0.0, 0.0)?, b2))
        }
        Topic::PaperErf => {
            let above: Vec<f64> = OMEGAS
                .iter()
                .copied()
                .filter(|&w| w >= 1.2 * a.omega0 && w <= 2.5 * a.omega0 && w != base.omega)
                .collect();
            let w2 = rng.pick(&above)?;
            // Off ω0, so that p(iω) has a real part to find.
            (base.omega != a.omega0).then_some((*base, w2))
        }
        Topic::PaperResonancePeak => a.resonance.omega_r().map(|_| (*base, 0.0)),
        Topic::PaperEnergy => {
            let gain = 1.0 / (2.0 * a.p * a.omega0);
            let fpm = force_per_mass(rng, gain)?;
            Some((with(base.damping, m * fpm, a.omega0, 0.0, 0.0)?, 0.0))
        }
        _ => None,
    }
}

/// The template for `topic` on `params`, phrased by `v`.
fn template(topic: Topic, params: &Params, v: usize, extra: f64) -> Option<StructuredQuestion> {
    Some(match topic {
        Topic::PaperTrialIvp => solutions::trial_ivp(params, v),
        Topic::PaperPureResonance => solutions::pure_resonance(params, v, extra),
        Topic::PaperConstantLoad => solutions::constant_load(params, v),
        Topic::PaperVerifyTrial => solutions::verify_trial(params, v),
        Topic::PaperErf => response::erf(params, v, extra),
        Topic::PaperDampingDesign => response::damping_design(params, v, extra),
        Topic::PaperResonancePeak => response::resonance_peak(params, v),
        Topic::PaperEnergy => response::energy(params, v),
        _ => return None,
    })
}

/// The question in parts on `topic` for one wing, as set by hand (a lesson's own wing, a
/// teacher's, a test's): `params` as the template uses them (for pure resonance b = 0 and
/// ω = ω0, for a constant load ω = 0, for energy ω = ω0), `v` the phrasing, and `extra`
/// the template's one further choice: the second ω of the exponential response formula,
/// the second b of choosing the damping, the amplitude (0.05, 0.1, 0.2, 0.25 or 0.5 m)
/// pure resonance reaches. None for a topic of single questions.
pub fn structured_for(
    topic: Topic,
    params: &Params,
    v: usize,
    extra: f64,
) -> Option<StructuredQuestion> {
    template(topic, params, v, extra)
}

/// Whether every part's answer is finite and no known wrong answer of any part comes
/// within the trap margin of its key.
fn usable(q: &StructuredQuestion) -> bool {
    q.parts.iter().all(|p| {
        let finite = match &p.question.answer {
            Answer::Numbers(v) => v.iter().all(|x| x.is_finite()),
            Answer::Expression(e) => {
                !e.values.is_empty()
                    && e.values.iter().all(|x| x.is_finite())
                    && e.basis.iter().flatten().all(|x| x.is_finite())
            }
            Answer::Category(_) => true,
        };
        finite && traps_clear(&p.question)
    })
}

/// A fresh question in parts on `topic` (one of [`Topic::STRUCTURED`]), or None for a
/// topic of single questions. Wings are drawn until every part's key is clear of its
/// known wrong answers.
pub fn structured_on(topic: Topic, rng: &mut Rng) -> Option<StructuredQuestion> {
    if !topic.is_structured() {
        return None;
    }
    let regime = rng.pick(regimes(topic)).unwrap_or(Regime::Peak);
    let mut last = None;
    for _ in 0..80 {
        let v = rng.below(1 << 20);
        let base = wing(rng, regime, true);
        let Some((params, extra)) = prepare(topic, &base, rng) else {
            continue;
        };
        let Some(q) = template(topic, &params, v, extra) else {
            continue;
        };
        if usable(&q) {
            return Some(q);
        }
        last = Some(q);
    }
    last.or_else(|| fallback(topic))
}

/// A question on a fixed wing (Airplane W, set up for the topic), for the draw that never
/// fits (not reached with the tables above).
fn fallback(topic: Topic) -> Option<StructuredQuestion> {
    let w = Params::airplane_w();
    let (params, extra) = match topic {
        Topic::PaperPureResonance => (
            Params {
                damping: 0.0,
                force: 900.0 * 0.03 * 6.0,
                omega: 3.0,
                ..w
            },
            0.5,
        ),
        Topic::PaperConstantLoad => (Params { omega: 0.0, ..w }, 0.0),
        Topic::PaperDampingDesign => (w, 900.0),
        Topic::PaperErf => (w, 5.0),
        Topic::PaperEnergy => (Params { omega: 3.0, ..w }, 0.0),
        _ => (
            Params {
                omega: 2.0,
                x0: 0.1,
                ..w
            },
            0.0,
        ),
    };
    template(topic, &params, 0, extra)
}
