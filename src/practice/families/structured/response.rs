//! The templates about the driven response and its damping: the exponential response
//! formula, choosing the damping, the resonance peak, and energy, power and Q.

use super::super::sheet::{Sheet, named, numbers, trap};
use super::build::{
    Custom, Spec, accuracy, accuracy_ft, from_topic, independent, independent_ft, method,
};
use crate::format::{self, num};
use crate::model::{Analysis, Params};
use crate::practice::answer::UnitKind;
use crate::practice::question::{
    AnswerKind, Drive, Misconception, Question, RangeEnds, RangeKey, Topic,
};
use crate::practice::structured::{Formula, Rule, StructuredQuestion};
use num_complex::Complex64;
use std::f64::consts::PI;

fn complex_text(z: Complex64) -> String {
    format::complex(z, 4)
}

/// The complex replacement; z_p by the ERF; x_p as R cos(ωt − φ); the amplitude and lag at
/// another drive frequency `omega2`.
pub(super) fn erf(params: &Params, v: usize, omega2: f64) -> StructuredQuestion {
    let a = Analysis::new(params);
    let s = Sheet::new(&a);
    let pr = a.params;
    let w = pr.omega;
    let wt = super::super::papers::rate_t(w);
    let stem = s.intro(v);
    let pz = a.p_of_i_omega;
    let two_p = num(2.0 * a.p);
    let poly = format!("r² + {two_p}r + {}", s.w0sq);

    let p_question = Custom {
        topic: Topic::ParticularSolution,
        units: &[UnitKind::Number],
        answer: numbers(&[pz.re, pz.im]),
        hints: vec![
            "Put r = iω: (iω)² = −ω², so p(iω) = (ω0² − ω²) + i·2pω.".to_string(),
            format!(
                "ω0² − ω² = {} − {}² = {}, and 2pω = {two_p}·{} = {}.",
                s.w0sq,
                s.w,
                num(pz.re),
                s.w,
                num(pz.im)
            ),
        ],
        solution: format!(
            "z'' + {two_p}z' + {}z = {}e^(i{}): p(r) = {poly}\np(iω) = (iω)² + {two_p}(iω) + {} = ({} − {}) + {}i = {}",
            s.w0sq,
            s.fpm,
            wt,
            s.w0sq,
            s.w0sq,
            num(w * w),
            num(pz.im),
            complex_text(pz)
        ),
        traps: vec![
            trap(
                &[a.omega0_sq + w * w, pz.im],
                "That takes (iω)² as +ω²: i² = −1, so the real part is ω0² − ω².",
            ),
            named(
                &[pz.re, 2.0 * pz.im],
                Misconception::BOverMForP,
                format!(
                    "That uses b/m for p: the coefficient of z' is 2p = b/m = {two_p}, so the imaginary part is 2pω."
                ),
            ),
        ],
        shape: Some(AnswerKind::Complex),
    }
    .on(&pr, Drive::Cos);
    let p_spec = Spec {
        prompt: format!(
            "Writing cos({wt}) = Re e^(i{wt}), x is the real part of a solution z of the complex equation z'' + {two_p}z' + {}z = {}e^(i{wt}). Find p(iω), where p(r) = {poly}.",
            s.w0sq, s.fpm
        ),
        form: "a complex number a + bi, e.g. 4.5 + 1.2i".to_string(),
        key: Some(format!("p(iω) = {}", complex_text(pz))),
        question: p_question,
        scheme: vec![
            method("substitutes r = iω: (iω)² + 2p(iω) + ω0², with i² = −1"),
            accuracy(0, format!("p(iω) = {}", complex_text(pz))),
        ],
        rule: Rule::Value {
            each: false,
            slips: vec![Misconception::BOverMForP],
        },
    };

    let c = Complex64::new(a.force_per_mass, 0.0) / pz;
    let c_question = Custom {
        topic: Topic::ParticularSolution,
        units: &[UnitKind::Number],
        answer: numbers(&[c.re, c.im]),
        hints: vec![
            "The exponential response formula: z_p = (F0/m)e^(iωt)/p(iω), wherever p(iω) ≠ 0."
                .to_string(),
            format!(
                "C = {}/({}) = {}·({})/|p(iω)|², with |p(iω)|² = {}.",
                s.fpm,
                complex_text(pz),
                s.fpm,
                complex_text(pz.conj()),
                num(pz.norm_sqr())
            ),
        ],
        solution: format!(
            "z_p = (F0/m)e^(iωt)/p(iω), so C = {}/({}) = {}",
            s.fpm,
            complex_text(pz),
            complex_text(c)
        ),
        traps: vec![named(
            &[c.re * pr.mass, c.im * pr.mass],
            Misconception::ForgotMass,
            "That is F0/p(iω): the complex equation is divided by m, so its right-hand side is (F0/m)e^(iωt).",
        )],
        shape: Some(AnswerKind::Complex),
    }
    .on(&pr, Drive::Cos);
    let c_spec = Spec {
        prompt: format!(
            "Hence, using the exponential response formula, find a particular solution z_p = C e^(i{wt}) of the complex equation: give the complex constant C."
        ),
        form: "a complex number a + bi, e.g. 0.05 - 0.12i".to_string(),
        key: Some(format!("C = {}", complex_text(c))),
        question: c_question,
        scheme: vec![
            method("exponential response formula: C = (F0/m)/p(iω), with their p(iω)"),
            accuracy_ft(0, format!("C = {}", complex_text(c))),
        ],
        rule: Rule::FollowOn {
            formula: Formula::ResponseConstant {
                p: 0,
                force_per_mass: a.force_per_mass,
            },
            method: true,
            slips: vec![Misconception::ForgotMass],
        },
    };

    let xp = from_topic(Topic::ParticularSolution, &pr, 2);
    let xp_key = xp.answer_text();
    let xp_spec = Spec {
        prompt: "Deduce the particular integral x_p = Re z_p of the original equation, in the form R cos(ωt − φ).".to_string(),
        form: "an expression in t, e.g. 0.354cos(2.65t - 1.21)".to_string(),
        key: Some(format!("x_p = {xp_key}")),
        question: xp,
        scheme: vec![
            method("x_p = Re(C e^(iωt)) = |C| cos(ωt + arg C), with their C"),
            accuracy_ft(0, format!("x_p = {xp_key}")),
        ],
        rule: Rule::FollowOn {
            formula: Formula::RealPart { c: 1, omega: w },
            method: true,
            slips: vec![Misconception::PhaseLead],
        },
    };

    let p2 = Params {
        omega: omega2,
        ..pr
    };
    let a2 = Analysis::new(&p2);
    let amp = from_topic(Topic::Amplitude, &p2, 0);
    let amp2 = a2.amplitude().unwrap_or(f64::NAN);
    let w2 = format::sig(omega2, 6);
    let amp_spec = Spec {
        prompt: format!(
            "The drive frequency is changed to ω = {w2} s⁻¹, with F0 unchanged. Find the amplitude of the new steady-state response."
        ),
        form: "a number in m".to_string(),
        key: Some(format!("A = {} m", num(amp2))),
        question: amp,
        scheme: vec![
            method(format!(
                "A = (F0/m)/|p(iω)| at ω = {w2}: |p(iω)| = √((ω0² − ω²)² + (2pω)²)"
            )),
            accuracy(0, format!("A = {} m", num(amp2))),
        ],
        rule: Rule::Value {
            each: false,
            slips: vec![Misconception::ForgotMass],
        },
    };
    let lag = from_topic(Topic::Phase, &p2, 0);
    let phi2 = a2.phase().unwrap_or(f64::NAN);
    let lag_spec = Spec {
        prompt: "Find the phase lag φ of this response behind the drive, in radians.".to_string(),
        form: "an angle between 0 and π in radians (or with deg)".to_string(),
        key: Some(format!("φ = {} rad ({})", num(phi2), format::degrees(phi2))),
        question: lag,
        scheme: vec![
            method("φ = arg p(iω): with ω > ω0 the real part ω0² − ω² is negative, so π/2 < φ < π"),
            accuracy(0, format!("φ = {} rad", num(phi2))),
        ],
        rule: Rule::Value {
            each: false,
            slips: vec![Misconception::ArctanQuadrant, Misconception::DegreesRadians],
        },
    };

    StructuredQuestion {
        topic: Topic::PaperErf,
        parts: super::build::parts(&stem, vec![p_spec, c_spec, xp_spec, amp_spec, lag_spec]),
        stem,
        params: pr,
        drive: Drive::Cos,
    }
}

/// The case for b, with a reason; the critical b; the range that oscillates; ω_d for
/// `damping2`.
pub(super) fn damping_design(params: &Params, v: usize, damping2: f64) -> StructuredQuestion {
    let a = Analysis::new(params);
    let s = Sheet::new(&a);
    let pr = a.params;
    let (m_, k) = (pr.mass, pr.stiffness);
    let bc = 2.0 * (m_ * k).sqrt();
    let stem = format!(
        "A wing section of mass m = {} kg is held by a structure of stiffness k = {} N/m and a damper of adjustable constant b kg/s, so that its free motion satisfies {}·x'' + b·x' + {}·x = 0.",
        s.m, s.k, s.m, s.k
    );
    let disc = pr.damping * pr.damping - 4.0 * m_ * k;
    let reduced = a.p * a.p - a.omega0_sq;
    let zeta = pr.damping / bc;
    let case = from_topic(Topic::DampingCase, &pr, v);
    let label = a.case().label();
    let relation = match a.case() {
        crate::model::DampingCase::Underdamped => "< 0",
        crate::model::DampingCase::CriticallyDamped => "= 0",
        _ => "> 0",
    };
    let case_spec = Spec {
        prompt: format!(
            "State, with a reason, whether the motion is underdamped, critically damped or overdamped when b = {}.",
            s.b
        ),
        form: "the case with its reason, e.g. underdamped, since b² = 1.2e6 < 4mk = 9.6e6 (or the value of b² − 4mk, p² − ω0² or ζ, then the case: -8.4e6, underdamped)".to_string(),
        key: Some(format!(
            "b² − 4mk = {} {relation}: {label}",
            num(disc)
        )),
        question: case,
        scheme: vec![
            method(format!(
                "compares b² with 4mk: b² − 4mk = {} (or p² − ω0² = {}, or ζ = {})",
                num(disc),
                num(reduced),
                num(zeta)
            )),
            accuracy(0, label.to_string()),
        ],
        rule: Rule::CaseWithReason {
            reasons: vec![disc, reduced, zeta],
        },
    };

    let pc = Params { damping: bc, ..pr };
    let crit = from_topic(Topic::CriticalDamping, &pc, 0);
    let crit_spec = Spec {
        prompt: "Find the value of b for which the motion is critically damped.".to_string(),
        form: "a number in kg/s".to_string(),
        key: Some(format!("b = 2√(mk) = {} kg/s", num(bc))),
        question: crit,
        scheme: vec![
            method("equal roots of the auxiliary equation: b² − 4mk = 0"),
            accuracy(0, format!("b = 2√(mk) = {} kg/s", num(bc))),
        ],
        rule: Rule::Value {
            each: false,
            slips: Vec::new(),
        },
    };

    let range = Custom {
        topic: Topic::Constants,
        units: &[UnitKind::Damping, UnitKind::Damping],
        answer: numbers(&[0.0, bc]),
        hints: vec![
            "The wing oscillates when the auxiliary equation's roots are complex: b² − 4mk < 0."
                .to_string(),
            format!(
                "So b < 2√(mk) = {}, and b ≥ 0 (b = 0 oscillates for ever).",
                num(bc)
            ),
        ],
        solution: format!(
            "Complex roots: b² < 4mk ⇔ b < 2√(mk) = {} kg/s\nSo 0 ≤ b < {} kg/s (at b = {} it is critically damped and no longer oscillates).",
            num(bc),
            num(bc),
            num(bc)
        ),
        traps: vec![named(
            &[0.0, (m_ * k).sqrt()],
            Misconception::BOverMForP,
            "That upper end is √(mk), from b/m = ω0; the roots are complex while p = b/(2m) < ω0, so b < 2√(mk).",
        )],
        shape: Some(AnswerKind::Pair),
    }
    .on(&pr, Drive::Cos);
    // Typed as a range, or as its two ends. As most schemes mark it, b ≤ 2√(mk) is
    // accepted for b < 2√(mk) (the feedback says which is exact).
    let range = Question {
        range: Some(RangeKey {
            name: "b",
            ends: RangeEnds::Between,
            boundary_included: false,
            strict: false,
        }),
        ..range
    };
    let range_spec = Spec {
        prompt: "Hence state the range of values of b for which the wing oscillates when it is displaced and released.".to_string(),
        form: "a range of b, 0 ≤ b < c with c your critical b (or 0 <= b < c, b in [0, c), or the two ends 0, c)".to_string(),
        key: Some(format!("0 ≤ b < {} kg/s", num(bc))),
        question: range,
        scheme: vec![
            independent("b ≥ 0: the lower end 0 (with b = 0 it oscillates for ever)"),
            independent_ft(format!(
                "b < their critical value: b < {} kg/s (at it, the motion no longer oscillates)",
                num(bc)
            )),
        ],
        rule: Rule::DampingRange { critical: 1 },
    };

    let p2 = Params {
        damping: damping2,
        ..pr
    };
    let a2 = Analysis::new(&p2);
    let wd = a2.damped_frequency.unwrap_or(f64::NAN);
    let freq = from_topic(Topic::DampedFrequency, &p2, 0);
    let freq_spec = Spec {
        prompt: format!(
            "The damper is set to b = {} kg/s. Find the angular frequency ω_d of the free oscillations.",
            format::sig(damping2, 6)
        ),
        form: "a number in s⁻¹".to_string(),
        key: Some(format!("ω_d = {} s⁻¹", num(wd))),
        question: freq,
        scheme: vec![
            method("ω_d = √(ω0² − p²) with p = b/(2m)"),
            accuracy(0, format!("ω_d = {} s⁻¹", num(wd))),
        ],
        rule: Rule::Value {
            each: false,
            slips: vec![Misconception::BOverMForP],
        },
    };

    StructuredQuestion {
        topic: Topic::PaperDampingDesign,
        parts: super::build::parts(&stem, vec![case_spec, crit_spec, range_spec, freq_spec]),
        stem,
        params: pr,
        drive: Drive::Cos,
    }
}

/// A at the drive ω; "show that" the peak is at √(ω0² − 2p²); A_max; the half-power
/// bandwidth.
pub(super) fn resonance_peak(params: &Params, v: usize) -> StructuredQuestion {
    let a = Analysis::new(params);
    let s = Sheet::new(&a);
    let pr = a.params;
    let stem = s.intro(v);
    let amp = from_topic(Topic::Amplitude, &pr, 0);
    let amp_value = a.amplitude().unwrap_or(f64::NAN);
    let amp_spec = Spec {
        prompt: format!(
            "Find the amplitude A of the steady-state response at ω = {} s⁻¹.",
            s.w
        ),
        form: "a number in m".to_string(),
        key: Some(format!("A = {} m", num(amp_value))),
        question: amp,
        scheme: vec![
            method("A = (F0/m)/√((ω0² − ω²)² + 4p²ω²)"),
            accuracy(0, format!("A = {} m", num(amp_value))),
        ],
        rule: Rule::Value {
            each: false,
            slips: vec![Misconception::ForgotMass],
        },
    };

    let p2 = a.p * a.p;
    let beta = 4.0 * p2 - 2.0 * a.omega0_sq;
    let wr = a.resonance.omega_r().unwrap_or(f64::NAN);
    let wd = a.damped_frequency.unwrap_or(f64::NAN);
    let show = Custom {
        topic: Topic::ResonantFrequency,
        units: &[UnitKind::Number, UnitKind::AngularFrequency],
        answer: numbers(&[beta, wr]),
        hints: vec![
            "With u = ω²: D = (ω0² − u)² + 4p²u = u² − 2ω0²u + ω0⁴ + 4p²u.".to_string(),
            format!(
                "So β = 4p² − 2ω0² = 4·{} − 2·{} = {}.",
                s.p2,
                s.w0sq,
                num(beta)
            ),
            "A is greatest where D is least: at the vertex of the parabola, u = −β/2 = ω0² − 2p²."
                .to_string(),
        ],
        solution: format!(
            "D = u² + (4p² − 2ω0²)u + ω0⁴ = u² + ({})u + {}\ndD/du = 2u + β = 0 at u = −β/2 = ω0² − 2p² = {}: D is least there, so A is greatest\nω_r = √(ω0² − 2p²) = {} s⁻¹",
            num(beta),
            num(a.omega0_sq * a.omega0_sq),
            num(a.omega0_sq - 2.0 * p2),
            num(wr)
        ),
        traps: vec![
            named(
                &[beta, a.omega0],
                Misconception::NaturalForResonant,
                "ω0 is where the undamped response would blow up; with damping the peak is lower, at u = −β/2 = ω0² − 2p².",
            ),
            named(
                &[2.0 * p2 - 2.0 * a.omega0_sq, wd],
                Misconception::DampedForResonant,
                "That β has 2p² for 4p² (the cross term of (ω0² − u)² + 4p²u), which puts the peak at ω_d; the vertex is at ω0² − 2p².",
            ),
            trap(
                &[beta, (-beta).sqrt()],
                "That is √(−β); the vertex of u² + βu + ω0⁴ is at u = −β/2.",
            ),
        ],
        shape: Some(AnswerKind::Pair),
    }
    .on(&pr, Drive::Cos);
    let show_spec = Spec {
        prompt: "As ω varies, A(ω) = (F0/m)/√D with D = (ω0² − ω²)² + 4p²ω². By writing D as a quadratic u² + βu + ω0⁴ in u = ω², show that A(ω) is greatest when ω² = ω0² − 2p². Give β, then the frequency ω_r at which this wing's amplitude is greatest.".to_string(),
        form: "two numbers β, ω_r, e.g. -150.5, 8.66".to_string(),
        key: Some(format!(
            "β = {}, ω_r = √(ω0² − 2p²) = {} s⁻¹",
            num(beta),
            num(wr)
        )),
        question: show,
        scheme: vec![
            method(format!(
                "D as a quadratic in u = ω²: β = 4p² − 2ω0² = {}, least at u = −β/2",
                num(beta)
            )),
            accuracy(0, format!("ω² = ω0² − 2p² (AG), ω_r = {} s⁻¹", num(wr))),
        ],
        rule: Rule::ShowPeak,
    };

    let peak = from_topic(Topic::PeakAmplitude, &pr, 0);
    let a_max = a.force_per_mass / (2.0 * a.p * wd);
    let peak_spec = Spec {
        prompt: "Hence find the greatest steady-state amplitude as ω varies.".to_string(),
        form: "a number in m".to_string(),
        key: Some(format!("A_max = (F0/m)/(2p·ω_d) = {} m", num(a_max))),
        question: peak,
        scheme: vec![
            method("their ω_r in A(ω)"),
            accuracy_ft(0, format!("A_max = (F0/m)/(2p·ω_d) = {} m", num(a_max))),
        ],
        rule: Rule::FollowOn {
            formula: Formula::PeakAmplitude {
                omega_r: 1,
                force_per_mass: a.force_per_mass,
                p: a.p,
                omega0_sq: a.omega0_sq,
            },
            method: true,
            slips: vec![Misconception::ForgotMass],
        },
    };

    let width = 2.0 * a.p;
    // The band where A ≥ A_max/√2 instead: D(u) = 2·D_min around u_r.
    let amplitude_band = {
        let ur = a.omega0_sq - 2.0 * p2;
        let dmin = 4.0 * p2 * (a.omega0_sq - p2);
        let lo = ur - dmin.sqrt();
        let hi = ur + dmin.sqrt();
        if lo > 0.0 {
            hi.sqrt() - lo.sqrt()
        } else {
            hi.sqrt()
        }
    };
    let band = Custom {
        topic: Topic::QualityFactor,
        units: &[UnitKind::AngularFrequency],
        answer: numbers(&[width]),
        hints: vec![
            "P(ω) = ½bω²A² = ½F0²b/((k/ω − mω)² + b²): largest, F0²/(2b), where k/ω = mω."
                .to_string(),
            "Half of it where (k/ω − mω)² = b², i.e. mω² + bω − k = 0 and mω² − bω − k = 0."
                .to_string(),
            format!(
                "Their positive roots differ by b/m = {}/{}.",
                s.b, s.m
            ),
        ],
        solution: format!(
            "P(ω) = ½F0²b/((k/ω − mω)² + b²) is half its peak where k/ω − mω = ±b\n{}ω² ∓ {}ω − {} = 0: ω = (±b + √(b² + 4mk))/(2m)\nΔω = ω₂ − ω₁ = b/m = 2p = {} s⁻¹",
            s.m,
            s.b,
            s.k,
            num(width)
        ),
        traps: vec![
            trap(
                &[a.p],
                "That is p = b/(2m); the two half-power points are b/m = 2p apart.",
            ),
            named(
                &[amplitude_band],
                Misconception::BandwidthDefinition,
                "That is the 3 dB bandwidth, the band where A ≥ A_max/√2; the half-power bandwidth is where the mean power ½bω²A² is at least half its peak, exactly b/m wide.",
            ),
        ],
        shape: None,
    }
    .on(&pr, Drive::Cos);
    let band_spec = Spec {
        prompt: "The mean power the drive supplies is P(ω) = ½bω²A(ω)². Find the half-power bandwidth: the width of the band of drive frequencies in which P(ω) is at least half its greatest value.".to_string(),
        form: "a number in s⁻¹".to_string(),
        key: Some(format!("Δω = b/m = 2p = {} s⁻¹", num(width))),
        question: band,
        scheme: vec![
            method("half the peak F0²/(2b) where |k/ω − mω| = b, i.e. mω² ± bω − k = 0"),
            accuracy(0, format!("Δω = b/m = 2p = {} s⁻¹", num(width))),
        ],
        rule: Rule::Value {
            each: false,
            slips: Vec::new(),
        },
    };

    StructuredQuestion {
        topic: Topic::PaperResonancePeak,
        parts: super::build::parts(&stem, vec![amp_spec, show_spec, peak_spec, band_spec]),
        stem,
        params: pr,
        drive: Drive::Cos,
    }
}

/// Driven at ω0: the amplitude; the energy lost per cycle; the mean power; Q from energy.
pub(super) fn energy(params: &Params, v: usize) -> StructuredQuestion {
    let a = Analysis::new(params);
    let s = Sheet::new(&a);
    let pr = a.params;
    let (b_, w, k) = (pr.damping, pr.omega, pr.stiffness);
    let stem = match (v / 3) % 2 {
        0 => format!(
            "{} is driven at its natural frequency, so that {}.",
            s.wing(),
            s.equation
        ),
        _ => format!(
            "The equation {} models a wing section of mass m = {} kg (b = {} kg/s, k = {} N/m) driven at its natural frequency.",
            s.equation, s.m, s.b, s.k
        ),
    };
    let amp = from_topic(Topic::Amplitude, &pr, 0);
    let a_value = a.amplitude().unwrap_or(f64::NAN);
    let amp_spec = Spec {
        prompt: "Find the amplitude A of the steady-state oscillation.".to_string(),
        form: "a number in m".to_string(),
        key: Some(format!("A = {} m", num(a_value))),
        question: amp,
        scheme: vec![
            method("A = (F0/m)/|p(iω)|; at ω = ω0, |p(iω0)| = 2pω0"),
            accuracy(0, format!("A = {} m", num(a_value))),
        ],
        rule: Rule::Value {
            each: false,
            slips: vec![Misconception::ForgotMass],
        },
    };
    let e_value = PI * b_ * w * a_value * a_value;
    let e = from_topic(Topic::EnergyPerCycle, &pr, 0);
    let e_spec = Spec {
        prompt: "Hence find the energy dissipated by the damper in one cycle of the steady-state motion.".to_string(),
        form: "a number in J".to_string(),
        key: Some(format!("E = π·b·ω·A² = {} J", num(e_value))),
        question: e,
        scheme: vec![
            method("E = ∫ b·x'² dt over one period 2π/ω = π·b·ω·A², with their A"),
            accuracy_ft(0, format!("E = {} J", num(e_value))),
        ],
        rule: Rule::FollowOn {
            formula: Formula::EnergyPerCycle {
                amplitude: 0,
                damping: b_,
                omega: w,
            },
            method: true,
            slips: Vec::new(),
        },
    };
    let power_value = e_value * w / (2.0 * PI);
    let power = from_topic(Topic::AveragePower, &pr, 0);
    let power_spec = Spec {
        prompt: "Deduce the mean power supplied by the driving force.".to_string(),
        form: "a number in W".to_string(),
        key: Some(format!("P = E·ω/(2π) = {} W", num(power_value))),
        question: power,
        scheme: vec![
            method(
                "in the steady state the drive supplies what the damper takes: P = E ÷ (2π/ω), with their E",
            ),
            accuracy_ft(0, format!("P = {} W", num(power_value))),
        ],
        rule: Rule::FollowOn {
            formula: Formula::MeanPower {
                energy: 1,
                omega: w,
            },
            method: true,
            slips: Vec::new(),
        },
    };
    let q_value = PI * k * a_value * a_value / e_value;
    let quality = Custom {
        topic: Topic::QualityFactor,
        units: &[UnitKind::Number],
        answer: numbers(&[q_value]),
        hints: vec![
            format!(
                "The greatest energy stored is ½kA² = ½·{}·A², when the wing is at the end of its swing.",
                s.k
            ),
            "Q = 2π·(½kA²)/E = π·k·A²/E, with A and E from (a) and (b).".to_string(),
        ],
        solution: format!(
            "½kA² = ½·{}·{}² = {} J\nQ = 2π·{}/{} = {} (= ω0/(2p), as it must be at ω0)",
            s.k,
            num(a_value),
            num(0.5 * k * a_value * a_value),
            num(0.5 * k * a_value * a_value),
            num(e_value),
            num(q_value)
        ),
        traps: vec![
            trap(
                &[q_value / (2.0 * PI)],
                "That leaves out the 2π: Q = 2π·(energy stored)/(energy lost per cycle).",
            ),
            trap(
                &[2.0 * q_value],
                "That uses kA² for the energy stored; the spring stores ½kA² at the end of a swing.",
            ),
        ],
        shape: None,
    }
    .on(&pr, Drive::Cos);
    let quality_spec = Spec {
        prompt: "The quality factor is Q = 2π × (greatest energy stored, ½kA²) ÷ (energy dissipated per cycle). Using your answers to (a) and (b), find Q.".to_string(),
        form: "a number".to_string(),
        key: Some(format!("Q = πkA²/E = ω0/(2p) = {}", num(q_value))),
        question: quality,
        scheme: vec![
            method("Q = 2π·(½kA²)/E with their A and E"),
            accuracy_ft(0, format!("Q = {}", num(q_value))),
        ],
        rule: Rule::FollowOn {
            formula: Formula::QualityFromEnergy {
                amplitude: 0,
                energy: 1,
                stiffness: k,
            },
            method: true,
            slips: Vec::new(),
        },
    };

    StructuredQuestion {
        topic: Topic::PaperEnergy,
        parts: super::build::parts(&stem, vec![amp_spec, e_spec, power_spec, quality_spec]),
        stem,
        params: pr,
        drive: Drive::Cos,
    }
}
