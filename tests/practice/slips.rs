//! Every common slip is named, on fresh questions, in every topic where it can occur. Each
//! wrong answer is worked here from m, b, k, F0, ω, x(0) and x'(0) the way a student who
//! made the slip would work it — not taken from the question's traps — and typed as a
//! student would type it. A slip is named only where it is the one reading of the
//! answer: where two slips give the same numbers, neither is (and the mark says so).

use resonance::model::Params;
use resonance::practice::{Answer, Misconception, Question, Rng, Topic, fresh_seed, question_on};
use std::f64::consts::PI;

use Misconception as M;

/// The numbers a slip works from.
#[derive(Debug, Clone, Copy)]
struct Wing {
    m: f64,
    b: f64,
    k: f64,
    f0: f64,
    w: f64,
    x0: f64,
    v0: f64,
}

impl Wing {
    fn of(p: &Params) -> Wing {
        Wing {
            m: p.mass,
            b: p.damping,
            k: p.stiffness,
            f0: p.force,
            w: p.omega,
            x0: p.x0,
            v0: p.v0,
        }
    }

    /// The same wing with b doubled: what p = b/m makes of every formula in p.
    fn doubled(self) -> Wing {
        Wing {
            b: 2.0 * self.b,
            ..self
        }
    }

    fn p(&self) -> f64 {
        self.b / (2.0 * self.m)
    }

    fn w0(&self) -> f64 {
        (self.k / self.m).sqrt()
    }

    fn wd(&self) -> Option<f64> {
        let d = self.k / self.m - self.p() * self.p();
        (d > 1e-12 * self.k / self.m).then(|| d.sqrt())
    }

    /// A and φ of x_p = A cos(ωt − φ), from k − mω² and bω.
    fn steady(&self) -> (f64, f64) {
        let re = self.k - self.m * self.w * self.w;
        let im = self.b * self.w;
        (self.f0 / re.hypot(im), im.atan2(re))
    }
}

fn n(x: f64) -> String {
    format!("{x:.8e}")
}

/// x_p typed: `A*cos(w*t - phi)` (sin for a sine drive), with its amplitude and phase.
fn xp_text(amp: f64, w: f64, phi: f64, sine: bool) -> String {
    let trig = if sine { "sin" } else { "cos" };
    format!("{}*{trig}({}*t - ({}))", n(amp), n(w), n(phi))
}

/// A transient typed for the wing's own case, with constants c1 and c2 (for `basis_w`
/// the frequency its oscillation is written with: ω_d, or ω0 in that slip).
fn transient_text(wing: &Wing, c1: f64, c2: f64, basis_w: Option<f64>) -> String {
    let p = wing.p();
    let disc = p * p - wing.k / wing.m;
    if wing.b == 0.0 {
        let w0 = wing.w0();
        format!("{}*cos({}*t) + {}*sin({}*t)", n(c1), n(w0), n(c2), n(w0))
    } else if disc < -1e-12 * wing.k / wing.m {
        let wd = basis_w.unwrap_or((-disc).sqrt());
        format!(
            "e^(-{}*t)*({}*cos({}*t) + {}*sin({}*t))",
            n(p),
            n(c1),
            n(wd),
            n(c2),
            n(wd)
        )
    } else if disc.abs() <= 1e-12 * wing.k / wing.m {
        format!("({} + {}*t)*e^(-{}*t)", n(c1), n(c2), n(p))
    } else {
        let (r1, r2) = (-p + disc.sqrt(), -p - disc.sqrt());
        format!("{}*e^({}*t) + {}*e^({}*t)", n(c1), n(r1), n(c2), n(r2))
    }
}

/// The constants of the transient from its value y0 and slope y1 at 0 (written with
/// frequency `basis_w` where it oscillates).
fn fit(wing: &Wing, y0: f64, y1: f64, basis_w: Option<f64>) -> (f64, f64) {
    let p = wing.p();
    let disc = p * p - wing.k / wing.m;
    if wing.b == 0.0 {
        (y0, y1 / wing.w0())
    } else if disc < -1e-12 * wing.k / wing.m {
        let wd = basis_w.unwrap_or((-disc).sqrt());
        (y0, (y1 + p * y0) / wd)
    } else if disc.abs() <= 1e-12 * wing.k / wing.m {
        (y0, y1 + p * y0)
    } else {
        let (r1, r2) = (-p + disc.sqrt(), -p - disc.sqrt());
        ((y1 - r2 * y0) / (r1 - r2), (r1 * y0 - y1) / (r1 - r2))
    }
}

/// A whole motion typed: x_p (amplitude, phase) plus the transient fitted to x(0), x'(0)
/// — or, `on_cf`, fitted to them by the transient alone.
fn motion(
    wing: &Wing,
    amp: f64,
    phi: f64,
    sine: bool,
    basis_w: Option<f64>,
    on_cf: bool,
) -> String {
    let w = wing.w;
    let (xp0, vp0) = if sine {
        (amp * (-phi).sin(), amp * w * (-phi).cos())
    } else {
        (amp * (-phi).cos(), -amp * w * (-phi).sin())
    };
    let (y0, y1) = if on_cf {
        (wing.x0, wing.v0)
    } else {
        (wing.x0 - xp0, wing.v0 - vp0)
    };
    let (c1, c2) = fit(wing, y0, y1, basis_w);
    format!(
        "{} + {}",
        xp_text(amp, w, phi, sine),
        transient_text(wing, c1, c2, basis_w)
    )
}

/// A general solution typed: x_p plus a transient with free constants A and B.
fn family(wing: &Wing, amp: f64, phi: f64, basis_w: Option<f64>) -> String {
    let p = wing.p();
    let disc = p * p - wing.k / wing.m;
    let free = if wing.b == 0.0 {
        let w0 = wing.w0();
        format!("A*cos({}*t) + B*sin({}*t)", n(w0), n(w0))
    } else if disc < -1e-12 * wing.k / wing.m {
        let wd = basis_w.unwrap_or((-disc).sqrt());
        format!("e^(-{}*t)*(A*cos({}*t) + B*sin({}*t))", n(p), n(wd), n(wd))
    } else if disc.abs() <= 1e-12 * wing.k / wing.m {
        format!("(A + B*t)*e^(-{}*t)", n(p))
    } else {
        let (r1, r2) = (-p + disc.sqrt(), -p - disc.sqrt());
        format!("A*e^({}*t) + B*e^({}*t)", n(r1), n(r2))
    };
    format!("{} + {free}", xp_text(amp, wing.w, phi, false))
}

/// The prompt says which form of the topic is asked.
fn asks(q: &Question, words: &[&str]) -> bool {
    words.iter().any(|w| q.prompt.contains(w))
}

fn is_function(q: &Question) -> bool {
    matches!(q.answer, Answer::Expression(_))
}

type Slip = fn(&Question, &Wing) -> Option<String>;

/// Every slip, in every topic where it can occur: (topic, misconception, the wrong
/// answer worked from the wing, or None where this question does not ask it that way).
fn slips() -> Vec<(Topic, Misconception, Slip)> {
    vec![
        // Initial conditions fitted to x_c alone.
        (Topic::Constants, M::InitialConditionsOnCf, |q, w| {
            if q.topic != Topic::Constants {
                return None;
            }
            let (c1, c2) = fit(w, w.x0, w.v0, None);
            Some(format!("{}, {}", n(c1), n(c2)))
        }),
        (Topic::IvpSolution, M::InitialConditionsOnCf, |_, w| {
            let (a, phi) = w.steady();
            Some(motion(w, a, phi, false, None, true))
        }),
        (Topic::SineDrive, M::InitialConditionsOnCf, |q, w| {
            let (a, phi) = w.steady();
            (is_function(q) && asks(q, &["x(0) ="])).then(|| motion(w, a, phi, true, None, true))
        }),
        (Topic::ConstantDrive, M::InitialConditionsOnCf, |q, w| {
            is_function(q).then(|| motion(w, w.f0 / w.k, 0.0, false, None, true))
        }),
        // The transient dropped.
        (Topic::GeneralSolution, M::TransientDropped, |_, w| {
            let (a, phi) = w.steady();
            Some(xp_text(a, w.w, phi, false))
        }),
        (Topic::IvpSolution, M::TransientDropped, |_, w| {
            let (a, phi) = w.steady();
            Some(xp_text(a, w.w, phi, false))
        }),
        (Topic::SineDrive, M::TransientDropped, |q, w| {
            let (a, phi) = w.steady();
            (is_function(q) && asks(q, &["x(0) ="])).then(|| xp_text(a, w.w, phi, true))
        }),
        (Topic::ConstantDrive, M::TransientDropped, |q, w| {
            is_function(q).then(|| n(w.f0 / w.k))
        }),
        // p = b/m: everything worked with b doubled.
        (Topic::DampingCase, M::BOverMForP, |_, w| {
            if w.b == 0.0 {
                return None;
            }
            let d = w.doubled();
            let disc = d.b * d.b - 4.0 * d.m * d.k;
            Some(
                if disc < 0.0 {
                    "underdamped"
                } else if disc > 0.0 {
                    "overdamped"
                } else {
                    "critically damped"
                }
                .to_string(),
            )
        }),
        (Topic::Roots, M::BOverMForP, |_, w| {
            let d = w.doubled();
            let (p, disc) = (d.p(), d.p() * d.p() - d.k / d.m);
            Some(if disc < 0.0 {
                format!("{} ± {}i", n(-p), n((-disc).sqrt()))
            } else {
                format!("{}, {}", n(-p + disc.sqrt()), n(-p - disc.sqrt()))
            })
        }),
        (Topic::DampedFrequency, M::BOverMForP, |_, w| {
            w.doubled().wd().map(n)
        }),
        (Topic::ResonantFrequency, M::BOverMForP, |_, w| {
            let d = w.doubled();
            let r = d.k / d.m - 2.0 * d.p() * d.p();
            (r > 0.0).then(|| n(r.sqrt()))
        }),
        (Topic::Amplitude, M::BOverMForP, |_, w| {
            Some(n(w.doubled().steady().0))
        }),
        (Topic::Phase, M::BOverMForP, |_, w| {
            Some(n(w.doubled().steady().1))
        }),
        (Topic::QualityFactor, M::BOverMForP, |_, w| {
            Some(n(w.w0() / (2.0 * w.doubled().p())))
        }),
        (Topic::CriticalDamping, M::BOverMForP, |q, w| {
            // b/m = ω0 in place of b/(2m) = ω0, for whichever of b, m, k is asked.
            Some(n(if asks(q, &["value of b"]) {
                (w.m * w.k).sqrt()
            } else if asks(q, &["mass m (kg)"]) {
                w.b * w.b / w.k
            } else {
                w.b * w.b / w.m
            }))
        }),
        (Topic::Period, M::BOverMForP, |_, w| {
            w.doubled().wd().map(|wd| n(2.0 * PI / wd))
        }),
        (Topic::FrequencyHz, M::BOverMForP, |q, w| {
            damped_hz(q)
                .then(|| w.doubled().wd().map(|wd| n(wd / (2.0 * PI))))
                .flatten()
        }),
        (Topic::LogDecrement, M::BOverMForP, |q, w| {
            let d = w.doubled();
            let delta = d.wd().map(|wd| d.p() * 2.0 * PI / wd)?;
            if asks(q, &["b (kg/s)", "damping constant b", "Find b"]) {
                None
            } else if ratio_asked(q) {
                Some(n((-delta).exp()))
            } else {
                Some(n(delta))
            }
        }),
        (Topic::SettlingTime, M::BOverMForP, |q, w| {
            let f = percent(q)? / 100.0;
            if asks(q, &["steady amplitude", "steady-state amplitude", "under"]) {
                None
            } else {
                Some(n((1.0 / f).ln() / (2.0 * w.p())))
            }
        }),
        (Topic::PeakAmplitude, M::BOverMForP, |_, w| {
            let d = w.doubled();
            d.wd().map(|wd| n(w.f0 / w.m / (2.0 * d.p() * wd)))
        }),
        (Topic::SteadyState, M::BOverMForP, |_, w| {
            Some(format!("{}, {}", n(w.doubled().steady().0), n(w.w)))
        }),
        (Topic::ParticularSolution, M::BOverMForP, |_, w| {
            let (a, phi) = w.doubled().steady();
            Some(xp_text(a, w.w, phi, false))
        }),
        (Topic::SineDrive, M::BOverMForP, |q, w| {
            let (a, phi) = w.doubled().steady();
            if !is_function(q) {
                Some(n(a))
            } else if asks(q, &["x(0) ="]) {
                let d = w.doubled();
                Some(motion(&d, a, phi, true, None, false))
            } else {
                Some(xp_text(a, w.w, phi, true))
            }
        }),
        (Topic::GeneralSolution, M::BOverMForP, |_, w| {
            let d = w.doubled();
            let (a, phi) = d.steady();
            Some(family(&d, a, phi, None))
        }),
        (Topic::IvpSolution, M::BOverMForP, |_, w| {
            let d = w.doubled();
            let (a, phi) = d.steady();
            Some(motion(&d, a, phi, false, None, false))
        }),
        (Topic::EnergyPerCycle, M::BOverMForP, |q, w| {
            (!asks(q, &["with amplitude A ="])).then(|| {
                let a = w.doubled().steady().0;
                n(PI * w.b * w.w * a * a)
            })
        }),
        (Topic::AveragePower, M::BOverMForP, |q, w| {
            power_asked(q).then(|| {
                let a = w.doubled().steady().0;
                n(0.5 * w.b * w.w * w.w * a * a)
            })
        }),
        // The ½ of a mean left out.
        (Topic::EnergyPerCycle, M::MissingHalf, |q, w| {
            let a = given_or_steady(q, w);
            Some(n(2.0 * PI * w.b * w.w * a * a))
        }),
        (Topic::AveragePower, M::MissingHalf, |q, w| {
            if power_asked(q) {
                let a = w.steady().0;
                Some(n(w.b * w.w * w.w * a * a))
            } else if asks(
                q,
                &["largest mean power", "maximum, over all", "greatest power"],
            ) {
                Some(n(w.f0 * w.f0 / w.b))
            } else {
                None
            }
        }),
        // F0/k, the static deflection, as the amplitude.
        (Topic::Amplitude, M::StaticForAmplitude, |_, w| {
            Some(n(w.f0 / w.k))
        }),
        (Topic::PeakAmplitude, M::StaticForAmplitude, |_, w| {
            Some(n(w.f0 / w.k))
        }),
        (Topic::SteadyState, M::StaticForAmplitude, |_, w| {
            Some(format!("{}, {}", n(w.f0 / w.k), n(w.w)))
        }),
        (Topic::ParticularSolution, M::StaticForAmplitude, |_, w| {
            let (a, phi) = w.steady();
            Some(xp_text((w.f0 / w.k).abs().copysign(a), w.w, phi, false))
        }),
        (Topic::SineDrive, M::StaticForAmplitude, |q, w| {
            let (a, phi) = w.steady();
            let s = (w.f0 / w.k).abs().copysign(a);
            if !is_function(q) {
                Some(n(w.f0 / w.k))
            } else if asks(q, &["x(0) ="]) {
                Some(motion(w, s, phi, true, None, false))
            } else {
                Some(xp_text(s, w.w, phi, true))
            }
        }),
        (Topic::GeneralSolution, M::StaticForAmplitude, |_, w| {
            let (a, phi) = w.steady();
            Some(family(w, (w.f0 / w.k).abs().copysign(a), phi, None))
        }),
        (Topic::IvpSolution, M::StaticForAmplitude, |_, w| {
            let (a, phi) = w.steady();
            Some(motion(
                w,
                (w.f0 / w.k).abs().copysign(a),
                phi,
                false,
                None,
                false,
            ))
        }),
        (Topic::EnergyPerCycle, M::StaticForAmplitude, |q, w| {
            (!asks(q, &["with amplitude A ="])).then(|| {
                let a = w.f0 / w.k;
                n(PI * w.b * w.w * a * a)
            })
        }),
        (Topic::AveragePower, M::StaticForAmplitude, |q, w| {
            power_asked(q).then(|| {
                let a = w.f0 / w.k;
                n(0.5 * w.b * w.w * w.w * a * a)
            })
        }),
        // Energy and power confused.
        (Topic::EnergyPerCycle, M::EnergyForPower, |q, w| {
            let a = given_or_steady(q, w);
            Some(n(0.5 * w.b * w.w * w.w * a * a))
        }),
        (Topic::AveragePower, M::EnergyForPower, |q, w| {
            if power_asked(q) {
                let a = w.steady().0;
                Some(n(PI * w.b * w.w * a * a))
            } else if asks(
                q,
                &["largest mean power", "maximum, over all", "greatest power"],
            ) {
                // The energy per cycle at ω0, where A = F0/(bω0).
                let a = w.f0 / (w.b * w.w0());
                Some(n(PI * w.b * w.w0() * a * a))
            } else {
                None
            }
        }),
        // ω0 for ω_d.
        (Topic::DampedFrequency, M::NaturalForDamped, |_, w| {
            (w.b > 0.0 && w.wd().is_some()).then(|| n(w.w0()))
        }),
        (Topic::Roots, M::NaturalForDamped, |_, w| {
            (w.b > 0.0 && w.wd().is_some()).then(|| format!("{} ± {}i", n(-w.p()), n(w.w0())))
        }),
        (Topic::Period, M::NaturalForDamped, |_, w| {
            (w.b > 0.0).then(|| n(2.0 * PI / w.w0()))
        }),
        (Topic::FrequencyHz, M::NaturalForDamped, |q, w| {
            (w.b > 0.0 && damped_hz(q)).then(|| n(w.w0() / (2.0 * PI)))
        }),
        (Topic::LogDecrement, M::NaturalForDamped, |q, w| {
            let delta = w.p() * 2.0 * PI / w.w0();
            if asks(q, &["b (kg/s)", "damping constant b", "Find b"]) {
                None
            } else if ratio_asked(q) {
                Some(n((-delta).exp()))
            } else {
                Some(n(delta))
            }
        }),
        (Topic::GeneralSolution, M::NaturalForDamped, |_, w| {
            let (a, phi) = w.steady();
            (w.b > 0.0 && w.wd().is_some()).then(|| family(w, a, phi, Some(w.w0())))
        }),
        (Topic::IvpSolution, M::NaturalForDamped, |_, w| {
            let (a, phi) = w.steady();
            (w.b > 0.0 && w.wd().is_some()).then(|| motion(w, a, phi, false, Some(w.w0()), false))
        }),
        (Topic::SineDrive, M::NaturalForDamped, |q, w| {
            let (a, phi) = w.steady();
            (w.b > 0.0 && w.wd().is_some() && is_function(q) && asks(q, &["x(0) ="]))
                .then(|| motion(w, a, phi, true, Some(w.w0()), false))
        }),
        (Topic::ConstantDrive, M::NaturalForDamped, |q, w| {
            (w.b > 0.0 && w.wd().is_some() && is_function(q))
                .then(|| motion(w, w.f0 / w.k, 0.0, false, Some(w.w0()), false))
        }),
        // A lead for the lag.
        (Topic::Phase, M::PhaseLead, |_, w| Some(n(-w.steady().1))),
        (Topic::ParticularSolution, M::PhaseLead, |_, w| {
            let (a, phi) = w.steady();
            Some(xp_text(a, w.w, -phi, false))
        }),
        (Topic::SineDrive, M::PhaseLead, |q, w| {
            let (a, phi) = w.steady();
            if !is_function(q) {
                None
            } else if asks(q, &["x(0) ="]) {
                Some(motion(w, a, -phi, true, None, false))
            } else {
                Some(xp_text(a, w.w, -phi, true))
            }
        }),
        (Topic::GeneralSolution, M::PhaseLead, |_, w| {
            let (a, phi) = w.steady();
            Some(family(w, a, -phi, None))
        }),
        (Topic::IvpSolution, M::PhaseLead, |_, w| {
            let (a, phi) = w.steady();
            Some(motion(w, a, -phi, false, None, false))
        }),
        // The 4/p rule of thumb.
        (Topic::SettlingTime, M::RuleOfThumb, |_, w| {
            Some(n(4.0 / w.p()))
        }),
        // A rounded intermediate: ω0², p, ω_d or A rounded to two figures and carried on.
        (Topic::DampedFrequency, M::RoundedIntermediate, |_, w| {
            // ω0 worked out first, rounded, then squared again; else p rounded.
            let (w0, p) = rounded_pair(w);
            let d = w0 * w0 - p * p;
            (w.b > 0.0 && d > 0.0).then(|| n(d.sqrt()))
        }),
        (Topic::ResonantFrequency, M::RoundedIntermediate, |_, w| {
            let (w0, p) = rounded_pair(w);
            let d = w0 * w0 - 2.0 * p * p;
            (w.b > 0.0 && d > 0.0).then(|| n(d.sqrt()))
        }),
        (Topic::Period, M::RoundedIntermediate, |_, w| {
            w.wd().map(|wd| n(2.0 * PI / round2(wd)))
        }),
        (Topic::EnergyPerCycle, M::RoundedIntermediate, |q, w| {
            (!asks(q, &["with amplitude A ="])).then(|| {
                let a = round2(w.steady().0);
                n(PI * w.b * w.w * a * a)
            })
        }),
        (Topic::QualityFactor, M::RoundedIntermediate, |_, w| {
            Some(n(round2(w.w0()) / (2.0 * w.p())))
        }),
    ]
}

/// ω0 rounded to two figures, with p as it is; or, where ω0 has two figures already, p
/// rounded.
fn rounded_pair(w: &Wing) -> (f64, f64) {
    let w0 = w.w0();
    if (round2(w0) - w0).abs() > 1e-9 * w0 {
        (round2(w0), w.p())
    } else {
        (w0, round2(w.p()))
    }
}

/// `x` to two significant figures as a student rounds by hand: a half away from zero
/// (1.25 is 1.3), as the tutor prints numbers.
fn round2(x: f64) -> f64 {
    resonance::format::sig(x, 2)
        .replace('−', "-")
        .parse()
        .unwrap()
}

/// The percentage a settling question asks about.
fn percent(q: &Question) -> Option<f64> {
    let i = q.prompt.find('%')?;
    let digits: String = q.prompt[..i]
        .chars()
        .rev()
        .take_while(|c| c.is_ascii_digit() || *c == '.')
        .collect::<Vec<_>>()
        .into_iter()
        .rev()
        .collect();
    digits.parse().ok()
}

/// Whether a frequency question asks for the damped frequency in Hz.
fn damped_hz(q: &Question) -> bool {
    asks(q, &["f_d", "released", "transient oscillation"])
}

/// Whether a decrement question asks for the ratio of successive maxima.
fn ratio_asked(q: &Question) -> bool {
    asks(
        q,
        &[
            "Find the ratio",
            "By what factor",
            "ratio of successive peak",
        ],
    )
}

/// Whether an average-power question asks for the mean power at the given ω.
fn power_asked(q: &Question) -> bool {
    asks(q, &["at ω = "]) && !asks(q, &["At what drive frequency", "For which ω", "Find the ω"])
}

/// The amplitude an energy question gives, or the steady amplitude.
fn given_or_steady(q: &Question, w: &Wing) -> f64 {
    match q.prompt.split("with amplitude A = ").nth(1) {
        Some(rest) => rest
            .split(' ')
            .next()
            .and_then(|s| s.parse().ok())
            .unwrap_or_else(|| w.steady().0),
        None => w.steady().0,
    }
}

/// Questions on `topic` from a fresh seed.
fn fresh(topic: Topic, seed: u64, count: u64) -> Vec<Question> {
    (0..count)
        .map(|i| question_on(topic, &mut Rng::for_item(seed, i)))
        .collect()
}

#[test]
fn every_slip_is_named_on_fresh_questions_in_every_topic_where_it_occurs() {
    // A fresh seed each run (RESONANCE_SLIP_SEED repeats one).
    let seed = std::env::var("RESONANCE_SLIP_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(fresh_seed);
    let mut failures = Vec::new();
    for (topic, slip, worked) in slips() {
        let (mut named, mut asked) = (0, 0);
        for q in fresh(topic, seed, 40) {
            let w = Wing::of(&q.params);
            let Some(typed) = worked(&q, &w) else {
                continue;
            };
            // An intermediate rounded to two figures can give the answer rounded to two:
            // then it is that rounding, and nothing to name.
            if let (M::RoundedIntermediate, Answer::Numbers(v), Ok(x)) =
                (slip, &q.answer, typed.parse::<f64>())
                && (x - round2(v[0])).abs() <= 1e-9 * x.abs()
            {
                continue;
            }
            let Ok(m) = q.check(&typed) else {
                failures.push(format!(
                    "{topic:?} {slip:?}: {typed:?} was refused\n{}",
                    q.prompt
                ));
                continue;
            };
            // Where the slip gives the right answer (or one within rounding of it), there
            // is nothing to name.
            if m.correct {
                continue;
            }
            asked += 1;
            let close = m.verdict == resonance::practice::Verdict::Close;
            match m.misconception {
                Some(found) if found == slip => named += 1,
                // Near the answer, an intermediate rounded is a reading too.
                Some(M::RoundedIntermediate) if close => {}
                // Another slip with the same numbers: then neither is named, and the mark
                // says it fits more than one. Near the answer, a rounding reading too.
                None if m.feedback.contains("more than one mistake") || close => {}
                other => failures.push(format!(
                    "{topic:?} {slip:?} named {other:?} for {typed}: {}\n{}",
                    m.feedback, q.prompt
                )),
            }
        }
        if named == 0 {
            failures.push(format!(
                "{topic:?} {slip:?}: never named in {asked} wrong answers (seed {seed})"
            ));
        }
    }
    assert!(failures.is_empty(), "seed {seed}:\n{}", failures.join("\n"));
}
