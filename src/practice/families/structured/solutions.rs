//! The templates that solve the equation in parts: a trial particular integral and an
//! initial-value problem, pure resonance, a constant load, and a given trial function.

use super::super::papers::{
    Steady, basis_samples, combine, expression, n5, plus, rate_t, sample_times, sine_equation,
    transient_text,
};
use super::super::sheet::{Sheet, named, numbers, trap};
use super::build::{
    Custom, Spec, accuracy, accuracy_ft, auxiliary, complementary, dependent, from_topic,
    independent, independent_ft, method,
};
use crate::format::{self, num};
use crate::model::{Analysis, Params};
use crate::practice::answer::UnitKind;
use crate::practice::question::{AnswerKind, Drive, Misconception, Topic};
use crate::practice::structured::{Formula, Rule, Source, StructuredQuestion};
use std::f64::consts::PI;

/// `C cos(3t) + D sin(3t)` at the drive frequency.
fn trial_text(omega: f64) -> String {
    format!("C cos({}) + D sin({})", rate_t(omega), rate_t(omega))
}

/// `0.125 cos(3t) + 0.33 sin(3t)`.
fn pair_text(c: f64, d: f64, omega: f64) -> String {
    combine(&[
        (c, format!("cos({})", rate_t(omega))),
        (d, format!("sin({})", rate_t(omega))),
    ])
}

/// The initial conditions in words for a part: "x = 0.1 and dx/dt = 0 when t = 0".
fn start_words(s: &Sheet) -> String {
    let p = &s.a.params;
    if p.x0 == 0.0 && p.v0 == 0.0 {
        "the wing starts from rest with x = 0 when t = 0".to_string()
    } else {
        format!("x = {} and dx/dt = {} when t = 0", s.x0, s.v0)
    }
}

/// The coefficients of x_p = C cos(ωt) + D sin(ωt) for F0·cos(ωt) (or, with `sine`,
/// F0·sin(ωt)), from the pair of equations a trial gives: with R = k − mω² and I = bω,
/// cos: R·C + I·D = F0 (0), sin: −I·C + R·D = 0 (F0).
fn trial_coefficients(p: &Params, sine: bool) -> (f64, f64, f64, f64) {
    let re = p.stiffness - p.mass * p.omega * p.omega;
    let im = p.damping * p.omega;
    let den = re * re + im * im;
    if sine {
        (-p.force * im / den, p.force * re / den, re, im)
    } else {
        (p.force * re / den, p.force * im / den, re, im)
    }
}

/// CF; trial PI; general solution; the initial-value problem; the motion for large t.
pub(super) fn trial_ivp(params: &Params, v: usize) -> StructuredQuestion {
    let a = Analysis::new(params);
    let s = Sheet::new(&a);
    let pr = a.params;
    let w = pr.omega;
    let (cc, dd, re, im) = trial_coefficients(&pr, false);
    let xp = Steady::of(&a, false);
    let stem = s.intro(v);
    let cf = complementary(&s, "Find the complementary function.", Drive::Cos);
    let cf_key = transient_text(&a.complementary, None, None);

    let mut pi = from_topic(Topic::ParticularSolution, &pr, 1);
    pi.hints = vec![
        format!(
            "With x = {}: x' = −ωC sin(ωt) + ωD cos(ωt) and x'' = −ω²x. Substitute, then collect the cos({}) and sin({}) terms.",
            trial_text(w),
            rate_t(w),
            rate_t(w)
        ),
        format!(
            "cos: (k − mω²)C + bωD = F0, i.e. {}C {} = {}; sin: −bωC + (k − mω²)D = 0, i.e. −{}C {} = 0.",
            num(re),
            then(im, "D"),
            s.f0,
            num(im),
            then(re, "D")
        ),
        format!(
            "Solve the pair: C = F0(k − mω²)/((k − mω²)² + (bω)²), D = F0·bω/((k − mω²)² + (bω)²), with (k − mω²)² + (bω)² = {}.",
            num(re * re + im * im)
        ),
    ];
    pi.solution = format!(
        "x = {}: x'' = −ω²x, x' = −ωC sin(ωt) + ωD cos(ωt)\ncos({}): {}C {} = {}\nsin({}): −{}C {} = 0\nC = {}, D = {}\nx_p = {} = {}",
        trial_text(w),
        rate_t(w),
        num(re),
        then(im, "D"),
        s.f0,
        rate_t(w),
        num(im),
        then(re, "D"),
        num(cc),
        num(dd),
        pair_text(cc, dd, w),
        xp.text()
    );
    let pi_spec = Spec {
        prompt: format!(
            "Using a trial function of the form x = {}, find a particular integral.",
            trial_text(w)
        ),
        form: "an expression in t, e.g. 0.125cos(3t) + 0.331sin(3t)".to_string(),
        question: pi,
        key: Some(format!("x_p = {}", pair_text(cc, dd, w))),
        scheme: vec![
            independent(format!(
                "trial {} at the drive frequency, with two unknowns",
                trial_text(w)
            )),
            method(format!(
                "differentiates twice, substitutes and equates coefficients: {}C {} = {}, −{}C {} = 0",
                num(re),
                then(im, "D"),
                s.f0,
                num(im),
                then(re, "D")
            )),
            accuracy(1, format!("C = {}", num(cc))),
            accuracy(1, format!("D = {}", num(dd))),
        ],
        rule: Rule::TrialIntegral {
            omega: w,
            sine: false,
        },
    };

    let gs = from_topic(Topic::GeneralSolution, &pr, 0);
    let gs_spec = Spec {
        prompt: "Hence write down the general solution of the differential equation.".to_string(),
        form: "an expression in t with two arbitrary constants A and B (your CF plus your PI)"
            .to_string(),
        key: Some(format!("x = {}", plus(&cf_key, &xp.text()))),
        question: gs,
        scheme: vec![independent_ft(
            "x = their complementary function + their particular integral, with exactly two arbitrary constants",
        )],
        rule: Rule::GeneralSolution {
            cf: 0,
            pi: Source::Function(1),
        },
    };

    let ivp = from_topic(Topic::IvpSolution, &pr, 0);
    let ivp_key = ivp.answer_text();
    let ivp_spec = Spec {
        prompt: format!("Given that {}, find x(t).", start_words(&s)),
        form: "an expression in t with every constant found".to_string(),
        key: Some(format!("x = {ivp_key}")),
        question: ivp,
        scheme: vec![
            method(format!(
                "uses x(0) = {} in their general solution, x_p(0) included",
                s.x0
            )),
            dependent(
                0,
                format!(
                    "differentiates their general solution (x_p too) and uses x'(0) = {}",
                    s.v0
                ),
            ),
            accuracy(1, format!("x = {ivp_key}")),
        ],
        rule: Rule::InitialValues {
            gs: Some(2),
            cf: 0,
            pi: Source::Function(1),
            x0: pr.x0,
            v0: pr.v0,
        },
    };

    let long = from_topic(Topic::SteadyState, &pr, v);
    let amp = a.amplitude().unwrap_or(f64::NAN);
    let long_spec = Spec {
        prompt: "Describe the motion of the wing for large t: state the amplitude A (m) and angular frequency ω (s⁻¹) of the oscillation that remains, as A, ω.".to_string(),
        form: "two numbers A, ω: the amplitude (m) and angular frequency (s⁻¹), e.g. 0.354, 2.65".to_string(),
        key: Some(format!(
            "A = {} m, ω = {} s⁻¹: x_c → 0, so x ≈ x_p",
            num(amp),
            s.w
        )),
        question: long,
        scheme: vec![
            independent(format!(
                "ω = {} s⁻¹, the drive's: every term of x_c decays, so x_c → 0 and x ≈ x_p",
                s.w
            )),
            independent_ft(format!("A = √(C² + D²) = {} m from their x_p", num(amp))),
        ],
        rule: Rule::LongTerm {
            pi: Source::Function(1),
        },
    };

    StructuredQuestion {
        topic: Topic::PaperTrialIvp,
        parts: super::build::parts(&stem, vec![cf, pi_spec, gs_spec, ivp_spec, long_spec]),
        stem,
        params: pr,
        drive: Drive::Cos,
    }
}

/// Amplitudes a pure-resonance question asks the time to reach, m.
pub(super) const REACH: [f64; 5] = [0.05, 0.1, 0.2, 0.25, 0.5];

/// b = 0 and ω = ω0: CF; a PI with the factor t and why the plain trial fails; the general
/// solution; the growth; when it reaches `reach` m.
pub(super) fn pure_resonance(params: &Params, v: usize, reach: f64) -> StructuredQuestion {
    let a = Analysis::new(params);
    let s = Sheet::new(&a);
    let pr = a.params;
    let w0 = a.omega0;
    let rate = a.force_per_mass / (2.0 * w0);
    let stem = match (v / 3) % 2 {
        0 => format!(
            "An undamped wing section of mass m = {} kg on a structure of stiffness k = {} N/m is driven at its natural frequency, so that {}.",
            s.m, s.k, s.equation
        ),
        _ => format!(
            "The equation {} models a wing section of mass m = {} kg with no damping, driven at resonance.",
            s.equation, s.m
        ),
    };
    let cf = complementary(&s, "Find the complementary function.", Drive::Cos);
    let cf_key = transient_text(&a.complementary, None, None);
    let xp_text = combine(&[(rate, format!("t sin({})", rate_t(w0)))]);
    let trig = trial_text(w0);

    // Form 1 of the single topic: x_p as an expression.
    let mut pi = from_topic(Topic::PureResonance, &pr, 9);
    pi.hints = vec![
        format!(
            "Here ω = ω0 = {} s⁻¹, so x = {trig} solves the equation with no force (it is the CF): substituted, it gives 0, not the force. Try x = t({trig}).",
            s.w0
        ),
        format!(
            "With x = t({trig}): x'' + ω0²x = 2ω0(D cos({0}) − C sin({0})); compare it with (F0/m) cos({0}) = {1} cos({0}).",
            rate_t(w0),
            s.fpm
        ),
        format!(
            "So C = 0 and D = F0/(2mω0) = {}/(2·{}·{}) = {}.",
            s.f0,
            s.m,
            s.w0,
            num(rate)
        ),
    ];
    pi.solution = format!(
        "{trig} satisfies x'' + ω0²x = 0 (it is the CF), so it gives 0 and cannot balance the force.\nTry x = t({trig}): x'' + ω0²x = 2ω0(D cos({w}) − C sin({w})) = {} cos({w})\nC = 0, D = F0/(2mω0) = {}\nx_p = {xp_text}",
        s.fpm,
        num(rate),
        w = rate_t(w0),
    );
    let pi_spec = Spec {
        prompt: format!(
            "Explain why a trial function of the form x = {trig} cannot give a particular integral here, and find one."
        ),
        form: "an expression in t, e.g. 0.05t sin(3t)".to_string(),
        key: Some(format!("x_p = {xp_text}")),
        question: pi,
        scheme: vec![
            independent(format!(
                "the plain trial is in the CF (ω = ω0 = {} s⁻¹) and gives 0, so the trial is t({trig})",
                s.w0
            )),
            method(format!(
                "substitutes t({trig}): 2ω0(D cos({0}) − C sin({0})) = {1} cos({0})",
                rate_t(w0),
                s.fpm
            )),
            accuracy(1, format!("x_p = {xp_text}")),
        ],
        rule: Rule::ResonantIntegral {
            omega: w0,
            coefficients: [0.0, rate],
        },
    };

    let times = sample_times(&a, w0);
    let gs_text = plus(&cf_key, &xp_text);
    let gs = Custom {
        topic: Topic::GeneralSolution,
        units: &[UnitKind::Length],
        answer: expression(
            gs_text.clone(),
            times.clone(),
            move |t| rate * t * (w0 * t).sin(),
            basis_samples(&a.complementary, &times),
        ),
        hints: vec![
            "The general solution is the complementary function plus a particular integral: x = x_c + x_p.".to_string(),
            format!("x_c = {cf_key} and x_p = {xp_text}."),
        ],
        solution: format!("x = x_c + x_p = {gs_text}"),
        traps: Vec::new(),
        shape: None,
    }
    .on(&pr, Drive::Cos);
    let gs_spec = Spec {
        prompt: "Hence write down the general solution.".to_string(),
        form: "an expression in t with two arbitrary constants A and B (your CF plus your PI)"
            .to_string(),
        key: Some(format!("x = {gs_text}")),
        question: gs,
        scheme: vec![independent_ft(
            "x = their complementary function + their particular integral, with exactly two arbitrary constants",
        )],
        rule: Rule::GeneralSolution {
            cf: 0,
            pi: Source::Function(1),
        },
    };

    let growth = from_topic(Topic::PureResonance, &pr, 0);
    let growth_spec = Spec {
        prompt: "Describe what happens to the oscillations as t increases, and find the rate c (m/s) at which their amplitude grows.".to_string(),
        form: "a number in m/s".to_string(),
        key: Some(format!(
            "c = {} m/s: the oscillations grow without bound, with amplitude c·t",
            num(rate)
        )),
        question: growth,
        scheme: vec![independent_ft(format!(
            "the amplitude grows without bound, as c·t with c = F0/(2mω0) = {} m/s, from their x_p",
            num(rate)
        ))],
        rule: Rule::FollowOn {
            formula: Formula::GrowthRate { pi: 1, omega: w0 },
            method: false,
            slips: Vec::new(),
        },
    };

    let j = REACH.iter().position(|&l| l == reach).unwrap_or(0);
    // Form 2 of the single topic asks the time to reach REACH[j].
    let when = from_topic(Topic::PureResonance, &pr, 27 * j + 18);
    let t_reach = reach / rate;
    let when_spec = Spec {
        prompt: format!(
            "Find the time at which the amplitude of the oscillations reaches {} m.",
            format::sig(reach, 6)
        ),
        form: "a number in s".to_string(),
        key: Some(format!("t = {} s", num(t_reach))),
        question: when,
        scheme: vec![
            method(format!("c·t = {} with their c", format::sig(reach, 6))),
            accuracy_ft(
                0,
                format!(
                    "t = {}/{} = {} s",
                    format::sig(reach, 6),
                    num(rate),
                    num(t_reach)
                ),
            ),
        ],
        rule: Rule::FollowOn {
            formula: Formula::TimeToReach { rate: 3, reach },
            method: true,
            slips: vec![Misconception::ForgotMass],
        },
    };

    StructuredQuestion {
        topic: Topic::PaperPureResonance,
        parts: super::build::parts(&stem, vec![cf, pi_spec, gs_spec, growth_spec, when_spec]),
        stem,
        params: pr,
        drive: Drive::Cos,
    }
}

/// A constant force from rest: the equilibrium; CF; x(t); the first instantaneous rest.
pub(super) fn constant_load(params: &Params, v: usize) -> StructuredQuestion {
    let a = Analysis::new(params);
    let s = Sheet::new(&a);
    let pr = a.params;
    let xe = pr.force / pr.stiffness;
    let wd = a.damped_frequency.unwrap_or(f64::NAN);
    let stem = match (v / 3) % 2 {
        0 => format!(
            "A wing section of mass m = {} kg, stiffness k = {} N/m and damping b = {} kg/s is at rest at x = 0. At t = 0 a store of weight F0 = {} N is attached to it, so that for t ≥ 0, {}·x'' + {}·x' + {}·x = {}.",
            s.m, s.k, s.b, s.f0, s.m, s.b, s.k, s.f0
        ),
        _ => format!(
            "From t = 0 a wing section at rest at x = 0 carries a new constant load F0 = {} N. Its displacement x (m) then satisfies {}·x'' + {}·x' + {}·x = {} (m = {} kg, b = {} kg/s, k = {} N/m).",
            s.f0, s.m, s.b, s.k, s.f0, s.m, s.b, s.k
        ),
    };
    let eq = from_topic(Topic::ConstantDrive, &pr, 0);
    let eq_spec = Spec {
        prompt: "Find the equilibrium position x_e (m) about which the wing then oscillates."
            .to_string(),
        form: "a number in m".to_string(),
        key: Some(format!("x_e = F0/k = {} m", num(xe))),
        question: eq,
        scheme: vec![
            method("a constant x = x_e in the equation: k·x_e = F0"),
            accuracy(0, format!("x_e = F0/k = {}/{} = {} m", s.f0, s.k, num(xe))),
        ],
        rule: Rule::Value {
            each: false,
            slips: Vec::new(),
        },
    };
    let cf = complementary(&s, "Find the complementary function.", Drive::Constant);

    let motion = from_topic(Topic::ConstantDrive, &pr, 9);
    let motion_key = motion.answer_text();
    let motion_spec = Spec {
        prompt: "Hence find x(t) for t ≥ 0.".to_string(),
        form: "an expression in t with every constant found".to_string(),
        key: Some(format!("x = {motion_key}")),
        question: motion,
        scheme: vec![
            method("uses x(0) = 0 in x_e + their complementary function"),
            dependent(0, "differentiates and uses x'(0) = 0"),
            accuracy(1, format!("x = {motion_key}")),
        ],
        rule: Rule::InitialValues {
            gs: None,
            cf: 1,
            pi: Source::Constant(0),
            x0: 0.0,
            v0: 0.0,
        },
    };

    let t_rest = PI / wd;
    let rest = Custom {
        topic: Topic::ConstantDrive,
        units: &[UnitKind::Time],
        answer: numbers(&[t_rest]),
        hints: vec![
            "The wing is instantaneously at rest where x'(t) = 0: differentiate your x(t).".to_string(),
            format!(
                "Here x' = (F0/k)(ω0²/ω_d)e^(−pt) sin(ω_d t) with ω_d = {} s⁻¹: it is 0 where sin(ω_d t) = 0.",
                num(wd)
            ),
            "The first such t after 0 is half a period of the damped oscillation: t = π/ω_d."
                .to_string(),
        ],
        solution: format!(
            "x' = (F0/k)(ω0²/ω_d)e^(−pt) sin(ω_d t) = 0 ⇔ sin(ω_d t) = 0\nThe first time after t = 0: t = π/ω_d = π/{} = {} s.",
            num(wd),
            num(t_rest)
        ),
        traps: vec![
            trap(
                &[2.0 * t_rest],
                "That is a whole period 2π/ω_d, the second time x' = 0; the first is half a period, π/ω_d.",
            ),
            named(
                &[PI / a.omega0],
                Misconception::NaturalForDamped,
                "That uses ω0; the free oscillation runs at ω_d = √(ω0² − p²), so the first rest is at π/ω_d.",
            ),
        ],
        shape: None,
    }
    .on(&pr, Drive::Constant);
    let rest_spec = Spec {
        prompt: "Find the time at which the wing is first instantaneously at rest after t = 0."
            .to_string(),
        form: "a number in s".to_string(),
        key: Some(format!("t = π/ω_d = {} s", num(t_rest))),
        question: rest,
        scheme: vec![
            method("sets their x'(t) = 0: sin(ω_d t) = 0"),
            accuracy_ft(0, format!("t = π/ω_d = {} s, the first", num(t_rest))),
        ],
        rule: Rule::FirstRest { solution: 2 },
    };

    StructuredQuestion {
        topic: Topic::PaperConstantLoad,
        parts: super::build::parts(&stem, vec![eq_spec, cf, motion_spec, rest_spec]),
        stem,
        params: pr,
        drive: Drive::Constant,
    }
}

/// A sine drive with a given trial: its constants; the general solution; large t.
pub(super) fn verify_trial(params: &Params, v: usize) -> StructuredQuestion {
    let a = Analysis::new(params);
    let s = Sheet::new(&a);
    let pr = a.params;
    let w = pr.omega;
    let (cc, dd, re, im) = trial_coefficients(&pr, true);
    let (cos_c, cos_d, _, _) = trial_coefficients(&pr, false);
    let amp = cc.hypot(dd);
    let stem = match (v / 3) % 2 {
        0 => format!(
            "{}: {}. It is given that x = {} is a particular integral of this equation for suitable constants C and D.",
            s.wing(),
            sine_equation(&s),
            trial_text(w)
        ),
        _ => format!(
            "A wing section driven by the force F0 sin(ωt) satisfies {} (m = {} kg, b = {} kg/s, k = {} N/m). A particular integral of the form x = {} is sought.",
            sine_equation(&s),
            s.m,
            s.b,
            s.k,
            trial_text(w)
        ),
    };
    let equations = format!(
        "cos({w}): {}C {} = 0; sin({w}): −{}C {} = {}",
        num(re),
        then(im, "D"),
        num(im),
        then(re, "D"),
        s.f0,
        w = rate_t(w)
    );
    let constants = Custom {
        topic: Topic::Constants,
        units: &[UnitKind::Length, UnitKind::Length],
        answer: numbers(&[cc, dd]),
        hints: vec![
            format!(
                "x' = −ωC sin(ωt) + ωD cos(ωt) and x'' = −ω²x with ω = {}. Substitute, then collect the cos and sin terms.",
                s.w
            ),
            format!(
                "{equations} (the force has no cos term)."
            ),
            format!(
                "Solve: C = −F0·bω/((k − mω²)² + (bω)²), D = F0(k − mω²)/((k − mω²)² + (bω)²), with (k − mω²)² + (bω)² = {}.",
                num(re * re + im * im)
            ),
        ],
        solution: format!(
            "{equations}\nC = {}, D = {}\nx_p = {}",
            num(cc),
            num(dd),
            pair_text(cc, dd, w)
        ),
        traps: vec![trap(
            &[cos_c, cos_d],
            "Those solve the equation with F0 cos(ωt); here the force is F0 sin(ωt), so F0 goes in the sin equation and the cos equation has 0.",
        )],
        shape: Some(AnswerKind::Pair),
    }
    .on(&pr, Drive::Sin);
    let constants_spec = Spec {
        prompt: "By substituting this trial into the equation, find C and D.".to_string(),
        form: "two numbers C, D in m, e.g. -0.12, 0.05".to_string(),
        key: Some(format!("C = {}, D = {}", num(cc), num(dd))),
        question: constants,
        scheme: vec![
            method(format!(
                "differentiates, substitutes and equates coefficients: {equations}"
            )),
            accuracy(0, format!("C = {}", num(cc))),
            accuracy(0, format!("D = {}", num(dd))),
        ],
        rule: Rule::Value {
            each: true,
            slips: vec![
                Misconception::Sign,
                Misconception::SwappedConstants,
                Misconception::ForgotMass,
            ],
        },
    };

    let c = a.complementary;
    let cf_key = transient_text(&c, None, None);
    let xp_text = pair_text(cc, dd, w);
    let gs_text = plus(&cf_key, &xp_text);
    let times = sample_times(&a, w);
    let gs = Custom {
        topic: Topic::GeneralSolution,
        units: &[UnitKind::Length],
        answer: expression(
            gs_text.clone(),
            times.clone(),
            move |t| cc * (w * t).cos() + dd * (w * t).sin(),
            basis_samples(&c, &times),
        ),
        hints: vec![
            format!(
                "The general solution is x_c + x_p: x_c solves the equation with no force, whose auxiliary equation is {}.",
                auxiliary(&s)
            ),
            format!("{}, so x_c = {cf_key}.", super::build::roots_text(&a)),
            "Add x_p with your C and D.".to_string(),
        ],
        solution: format!(
            "Auxiliary equation {}: {}\nx_c = {cf_key}\nx = {gs_text}",
            auxiliary(&s),
            super::build::roots_text(&a)
        ),
        traps: Vec::new(),
        shape: None,
    }
    .on(&pr, Drive::Sin);
    let gs_spec = Spec {
        prompt: "Hence find the general solution of the equation.".to_string(),
        form: "an expression in t with two arbitrary constants A and B".to_string(),
        key: Some(format!("x = {gs_text}")),
        question: gs,
        scheme: vec![
            method(format!(
                "auxiliary equation {} solved: a complementary function of the right form",
                auxiliary(&s)
            )),
            accuracy(0, format!("x_c = {cf_key}")),
            independent_ft(
                "x = their x_c + C cos(ωt) + D sin(ωt) with their C and D, exactly two arbitrary constants",
            ),
        ],
        rule: Rule::SolutionFromTrial {
            constants: 0,
            roots: a.roots.shown,
            omega: w,
            sine: true,
        },
    };

    let long = Custom {
        topic: Topic::SteadyState,
        units: &[UnitKind::Length, UnitKind::AngularFrequency],
        answer: numbers(&[amp, w]),
        hints: vec![
            "Every term of x_c decays, so x_c → 0 as t → ∞ and x ≈ x_p.".to_string(),
            format!(
                "x_p = C cos(ωt) + D sin(ωt) = R sin(ωt − φ) oscillates at the drive frequency ω = {} s⁻¹ with R = √(C² + D²).",
                s.w
            ),
        ],
        solution: format!(
            "x_c → 0, so x ≈ x_p = {xp_text}\nA = √(C² + D²) = √({} + {}) = {} m, ω = {} s⁻¹.",
            squared(cc),
            squared(dd),
            num(amp),
            s.w
        ),
        traps: a
            .damped_frequency
            .map(|wd| {
                trap(
                    &[amp, wd],
                    "ω_d is the frequency of the transient x_c, which dies away; the motion that remains follows the drive, at ω.",
                )
            })
            .into_iter()
            .collect(),
        shape: None,
    }
    .on(&pr, Drive::Sin);
    let long_spec = Spec {
        prompt: "Describe the motion for large t: state the amplitude A (m) and angular frequency ω (s⁻¹) of the oscillation that remains, as A, ω.".to_string(),
        form: "two numbers A, ω: the amplitude (m) and angular frequency (s⁻¹), e.g. 0.354, 2.65".to_string(),
        key: Some(format!("A = {} m, ω = {} s⁻¹", num(amp), s.w)),
        question: long,
        scheme: vec![
            independent(format!(
                "ω = {} s⁻¹, the drive's: x_c → 0, so x ≈ x_p",
                s.w
            )),
            independent_ft(format!("A = √(C² + D²) = {} m from their C and D", num(amp))),
        ],
        rule: Rule::LongTerm {
            pi: Source::Coefficients(0),
        },
    };

    StructuredQuestion {
        topic: Topic::PaperVerifyTrial,
        parts: super::build::parts(&stem, vec![constants_spec, gs_spec, long_spec]),
        stem,
        params: pr,
        drive: Drive::Sin,
    }
}

/// A term after another, its sign written as the operator: `+ 19200D`, `− 23400D` (never
/// `+ −23400D`).
fn then(coefficient: f64, name: &str) -> String {
    if coefficient < 0.0 {
        format!("− {}{name}", num(-coefficient))
    } else {
        format!("+ {}{name}", num(coefficient))
    }
}

/// `0.125²`, and `(−0.125)²` for a negative number, which squared without its brackets
/// would read as −(0.125²).
fn squared(x: f64) -> String {
    if x < 0.0 {
        format!("(−{})²", n5(-x))
    } else {
        format!("{}²", n5(x))
    }
}
