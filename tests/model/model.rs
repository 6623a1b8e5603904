//! The math core through its public API: Airplane W exactly, continuity of X(t) across
//! the case boundaries, and the rules every parameter must pass.

use resonance::model::{Analysis, DampingCase, Param, ParamError, Params, Particular};

/// |got − want| ≤ tol·max(|want|, floor)
fn assert_close(what: &str, got: f64, want: f64, tol: f64) {
    let scale = want.abs().max(1e-300);
    assert!(
        (got - want).abs() <= tol * scale,
        "{what}: got {got:e}, want {want:e} (relative error {:e})",
        (got - want).abs() / scale
    );
}

// ---------------------------------------------------------------------------------------
// Airplane W: m = 900 kg, k = 8100 N/m, b = 1800 kg/s, F0 = 1800 N, ω = ω_r = √7.
// ---------------------------------------------------------------------------------------

const TOL: f64 = 1e-12;

/// X(t) = (1/√8)·cos(√7 t − arctan √7) − e^{−t}((1/8)·cos √8t + (1/√8)·sin √8t), and X'.
fn airplane_w_closed_form(t: f64) -> (f64, f64) {
    let (s7, s8) = (7f64.sqrt(), 8f64.sqrt());
    let phi = s7.atan();
    let decay = (-t).exp();
    let (c, s) = ((s8 * t).cos(), (s8 * t).sin());
    let x = (s7 * t - phi).cos() / s8 - decay * (c / 8.0 + s / s8);
    // d/dt of e^{−t}(c/8 + s/√8) = e^{−t}(−c/8 − s/√8 − √8·s/8 + c) = e^{−t}(7c/8 − 2s/√8)
    let v = -s7 * (s7 * t - phi).sin() / s8 - decay * (7.0 * c / 8.0 - 2.0 * s / s8);
    (x, v)
}

#[test]
fn airplane_w_every_derived_quantity() {
    let params = Params::airplane_w();
    assert_eq!(
        Params::new(900.0, 8100.0, 1800.0, 1800.0, 7f64.sqrt(), 0.0, 0.0),
        Ok(params)
    );
    let a = Analysis::new(&params);
    let (s7, s8) = (7f64.sqrt(), 8f64.sqrt());

    assert_close("ω0", a.omega0, 3.0, TOL);
    assert_close("ω0²", a.omega0_sq, 9.0, TOL);
    assert_close("p", a.p, 1.0, TOL);
    assert_close("F0/m", a.force_per_mass, 2.0, TOL);
    assert_close("ζ", a.zeta.unwrap(), 1.0 / 3.0, TOL);
    assert_eq!(a.case(), DampingCase::Underdamped);

    // Roots −1 ± i√8, r1 with +i.
    for roots in [a.roots.shown, a.roots.exact] {
        assert_close("Re r1", roots[0].re, -1.0, TOL);
        assert_close("Im r1", roots[0].im, s8, TOL);
        assert_close("Re r2", roots[1].re, -1.0, TOL);
        assert_close("Im r2", roots[1].im, -s8, TOL);
    }

    assert_close("ω_d", a.damped_frequency.unwrap(), s8, TOL);
    assert_close("ω_r", a.resonance.omega_r().unwrap(), s7, TOL);
    // p(iω_r) = (9 − 7) + i·2·√7
    assert_close("Re p(iω)", a.p_of_i_omega.re, 2.0, TOL);
    assert_close("Im p(iω)", a.p_of_i_omega.im, 2.0 * s7, TOL);
    assert_close("A", a.amplitude().unwrap(), 1.0 / s8, TOL);
    assert_close("gain", a.gain().unwrap(), 1.0 / 32f64.sqrt(), TOL);
    assert_close(
        "peak A",
        a.resonance.peak_amplitude().unwrap(),
        1.0 / s8,
        TOL,
    );
    assert_close("φ", a.phase().unwrap(), s7.atan(), TOL);
    assert_close(
        "φ in degrees",
        a.phase().unwrap().to_degrees(),
        69.295,
        1e-4,
    );
    assert_close("c1", a.c1, -1.0 / 8.0, TOL);
    assert_close("c2", a.c2, -1.0 / s8, TOL);
    assert_close("Q", a.quality_factor.unwrap(), 1.5, TOL);
    assert!(!a.unbounded());

    // Half-power points: |p(iω)|² = (ω² − 7)² + 32 is twice its least value 32 at
    // ω² = 7 ± √32.
    let hp = a.half_power.unwrap();
    assert_close("ω+", hp.upper, (7.0 + 32f64.sqrt()).sqrt(), TOL);
    assert_close("ω−", hp.lower.unwrap(), (7.0 - 32f64.sqrt()).sqrt(), TOL);

    // The particular solution at t = 0 is A·cos(−φ) = A·cos φ = (1/√8)·(1/√8) = 1/8,
    // which is what c1 = −1/8 cancels.
    assert_close("x_p(0)", a.particular_at(0.0).0, 1.0 / 8.0, TOL);
}

#[test]
fn airplane_w_motion_is_the_closed_form() {
    let a = Analysis::new(&Params::airplane_w());
    // The solution's size: A = 1/√8 for X, ω·A for X'.
    let (sx, sv) = (1.0 / 8f64.sqrt(), 7f64.sqrt() / 8f64.sqrt());
    for i in 0..=200 {
        let t = 0.1 * i as f64;
        let (x, v) = a.at(t);
        let (xw, vw) = airplane_w_closed_form(t);
        assert!((x - xw).abs() <= TOL * sx, "X({t}) = {x}, want {xw}");
        assert!((v - vw).abs() <= TOL * sv, "X'({t}) = {v}, want {vw}");
        assert_eq!(a.x(t), x);
    }
    assert_eq!(a.at(0.0), (0.0, 0.0));
}

// ---------------------------------------------------------------------------------------
// Continuity across the case boundaries.
// ---------------------------------------------------------------------------------------

const EPSILONS: [f64; 4] = [1e-3, 1e-6, 1e-9, 1e-12];
const TIMES: [f64; 9] = [0.0, 0.05, 0.3, 1.0, 2.0, 3.7, 6.0, 10.0, 25.0];

/// max over TIMES of |X_a − X_b| / S_x and |X'_a − X'_b| / S_v (S from `b`).
fn distance(a: &Analysis, b: &Analysis) -> f64 {
    let sx = TIMES.iter().map(|&t| b.at(t).0.abs()).fold(0.0, f64::max);
    let sv = TIMES.iter().map(|&t| b.at(t).1.abs()).fold(0.0, f64::max);
    TIMES
        .iter()
        .map(|&t| {
            let (xa, va) = a.at(t);
            let (xb, vb) = b.at(t);
            ((xa - xb).abs() / sx).max((va - vb).abs() / sv)
        })
        .fold(0.0, f64::max)
}

/// The distance from `base` of `perturbed(ε)`, for each ε: it must be proportional to ε,
/// so X converges to the boundary case linearly, without a jump or a loss of digits when
/// the case label changes. The slope d(ε)/ε is taken at ε = 1e-6; at 1e-9 and 1e-12 it
/// must agree within 0.1% (rounding of 1 ± ε and of X alone would allow ~1e-4), and at
/// ε = 1e-3, where second-order terms (∝ ε·Ω·t) still show, within 10%.
fn assert_linear_convergence(name: &str, base: &Params, perturbed: impl Fn(f64) -> Params) {
    let base = Analysis::new(base);
    for sign in [1.0, -1.0] {
        let ratios: Vec<f64> = EPSILONS
            .iter()
            .map(|&eps| distance(&Analysis::new(&perturbed(sign * eps)), &base) / eps)
            .collect();
        let slope = ratios[1];
        assert!(slope > 1e-3 && slope < 1e3, "{name}: {ratios:?}");
        for (eps, r) in EPSILONS.iter().zip(&ratios) {
            let tol = if *eps > 1e-6 { 0.1 } else { 1e-3 };
            assert!(
                (r / slope - 1.0).abs() < tol,
                "{name}, ε = {}{eps:e}: d(ε)/ε = {r:e}, but {slope:e} at ε = 1e-6 ({ratios:?})",
                if sign > 0.0 { "+" } else { "−" }
            );
        }
    }
}

#[test]
fn near_critical_converges_to_critical() {
    // b = 2√(mk) = 5400 exactly: p = ω0 = 3.
    for (omega, x0, v0) in [(7f64.sqrt(), 0.0, 0.0), (3.0, 0.2, -0.5), (0.0, -0.1, 0.3)] {
        let critical = Params::new(900.0, 8100.0, 5400.0, 1800.0, omega, x0, v0).unwrap();
        assert_eq!(
            Analysis::new(&critical).case(),
            DampingCase::CriticallyDamped
        );
        let b_crit = 2.0 * (900.0f64 * 8100.0).sqrt();
        assert_eq!(b_crit, 5400.0);
        assert_linear_convergence("near critical", &critical, |eps| Params {
            damping: b_crit * (1.0 + eps),
            ..critical
        });
    }
    // Both sides of the boundary really are different cases at ε = 1e-3.
    let side = |eps: f64| {
        Analysis::new(&Params {
            damping: 5400.0 * (1.0 + eps),
            ..Params::airplane_w()
        })
        .case()
    };
    assert_eq!(side(1e-3), DampingCase::Overdamped);
    assert_eq!(side(-1e-3), DampingCase::Underdamped);
}

#[test]
fn near_pure_resonance_converges_to_pure_resonance() {
    // b = 0, ω0 = 3: pure resonance at ω = 3, x_p = (1/3)·t·sin 3t.
    for (x0, v0) in [(0.0, 0.0), (0.3, -1.0)] {
        let resonant = Params::new(900.0, 8100.0, 0.0, 1800.0, 3.0, x0, v0).unwrap();
        let a = Analysis::new(&resonant);
        assert!(a.unbounded());
        assert!(matches!(a.particular, Particular::Linear { .. }));
        assert_linear_convergence("near pure resonance", &resonant, |eps| Params {
            omega: 3.0 * (1.0 + eps),
            ..resonant
        });
    }
    // And its motion is the generalized ERF's: X = (1/3)·t·sin 3t from rest.
    let a = Analysis::new(&Params::new(900.0, 8100.0, 0.0, 1800.0, 3.0, 0.0, 0.0).unwrap());
    for &t in &TIMES {
        let (x, v) = a.at(t);
        let want_x = t * (3.0 * t).sin() / 3.0;
        let want_v = (3.0 * t).sin() / 3.0 + t * (3.0 * t).cos();
        assert!((x - want_x).abs() <= 1e-13 * (1.0 + t), "X({t}) = {x}");
        assert!((v - want_v).abs() <= 1e-13 * (1.0 + t), "X'({t}) = {v}");
    }
}

#[test]
fn light_damping_converges_to_undamped() {
    // b → 0 at ω near ω0 (the response stays bounded but grows to the pure resonance).
    let undamped = Params::new(900.0, 8100.0, 0.0, 1800.0, 3.0 * (1.0 + 1e-2), 0.1, 0.0).unwrap();
    assert_linear_convergence("light damping", &undamped, |eps| Params {
        damping: 1800.0 * eps.abs(),
        ..undamped
    });
}

// ---------------------------------------------------------------------------------------
// Every rule, at the library.
// ---------------------------------------------------------------------------------------

/// Params::new with `value` in `param`'s place and Airplane W values elsewhere.
fn new_with(param: Param, value: f64) -> Result<Params, ParamError> {
    let w = Params::airplane_w();
    let mut v = [w.mass, w.stiffness, w.damping, w.force, w.omega, w.x0, w.v0];
    let i = Param::ALL.iter().position(|&p| p == param).unwrap();
    v[i] = value;
    Params::new(v[0], v[1], v[2], v[3], v[4], v[5], v[6])
}

fn assert_refused(err: &ParamError, param: Param, given: &str, rule_words: &str) {
    assert_eq!(err.param, param, "{err}");
    assert_eq!(err.given, given, "{err}");
    assert!(err.rule.contains(rule_words), "{err}: rule {:?}", err.rule);
    let text = err.to_string();
    assert!(text.contains(param.name()), "{text}");
    assert!(text.contains(given), "{text}");
    assert!(text.contains(&err.rule), "{text}");
}

#[test]
fn params_new_refuses_every_bad_value() {
    let finite = "must be a finite number";
    let cases: Vec<(Param, f64, &str, &str)> = vec![
        (Param::Mass, 0.0, "0", "greater than 0"),
        (Param::Mass, -1.0, "-1", "greater than 0"),
        (Param::Mass, -900.0, "-900", "greater than 0"),
        (Param::Mass, f64::NAN, "NaN", finite),
        (Param::Mass, f64::INFINITY, "inf", finite),
        (Param::Mass, 1e-60, "1e-60", "at least"),
        (Param::Stiffness, -1.0, "-1", "greater than or equal to 0"),
        (Param::Stiffness, f64::NEG_INFINITY, "-inf", finite),
        (Param::Damping, -0.5, "-0.5", "greater than or equal to 0"),
        (Param::Damping, f64::NAN, "NaN", finite),
        (Param::Omega, -2.0, "-2", "greater than or equal to 0"),
        (Param::Omega, f64::INFINITY, "inf", finite),
        (Param::Force, f64::NAN, "NaN", finite),
        (Param::Force, f64::NEG_INFINITY, "-inf", finite),
        (Param::X0, f64::INFINITY, "inf", finite),
        (Param::V0, f64::NAN, "NaN", finite),
    ];
    for (param, value, given, rule) in cases {
        let err = new_with(param, value).unwrap_err();
        assert_refused(&err, param, given, rule);
        // The same rule, the same words, through Params::with and Param::check.
        assert_eq!(Params::airplane_w().with(param, value), Err(err.clone()));
        assert_eq!(param.check(value), Err(err));
    }
    // Too large for any parameter, either sign where a sign is allowed.
    for param in Param::ALL {
        let err = new_with(param, 1e51).unwrap_err();
        assert_refused(&err, param, "1e51", "at most");
    }
    for param in [Param::Force, Param::X0, Param::V0] {
        let err = new_with(param, -1e51).unwrap_err();
        assert_refused(&err, param, "-1e51", "at most");
    }
}

#[test]
fn params_new_reports_the_first_broken_rule() {
    let err = Params::new(-1.0, -1.0, -1.0, f64::NAN, -1.0, f64::NAN, f64::NAN).unwrap_err();
    assert_eq!(err.param, Param::Mass);
    let err = Params::new(1.0, 1.0, -1.0, f64::NAN, -1.0, 0.0, 0.0).unwrap_err();
    assert_eq!(err.param, Param::Damping);
}

#[test]
fn params_new_accepts_every_boundary_value() {
    let ok = Params::new(1e-50, 0.0, 0.0, -1e50, 0.0, -1e50, 1e50).unwrap();
    assert_eq!(ok.stiffness, 0.0);
    // −0 is stored as +0 (it would print as "-0").
    let zero = Params::new(1.0, -0.0, -0.0, -0.0, -0.0, -0.0, -0.0).unwrap();
    for param in Param::ALL.into_iter().skip(1) {
        assert!(zero.get(param).is_sign_positive(), "{param}");
    }
    assert!(Params::new(1e50, 1e50, 1e50, -3.0, 1e50, 0.0, 0.0).is_ok());
}

#[test]
fn param_parse_refuses_every_bad_text() {
    let finite = "must be a finite number";
    let not_a_number = "is not a number";
    let cases: Vec<(Param, &str, &str, &str)> = vec![
        (Param::Mass, "NaN", "NaN", finite),
        (Param::Mass, "nan", "NaN", finite),
        (Param::Mass, "inf", "inf", finite),
        (Param::Mass, "-inf", "-inf", finite),
        (Param::Mass, "infinity", "inf", finite),
        // Too big or too small for a float: the text typed is named, not its rounding.
        (
            Param::Stiffness,
            "1e400",
            "1e400",
            "beyond what a number can hold",
        ),
        (
            Param::Stiffness,
            "-1e400",
            "-1e400",
            "beyond what a number can hold",
        ),
        (Param::Mass, "1e-400", "1e-400", "rounds to 0"),
        (Param::Force, "-2.5e-999", "-2.5e-999", "rounds to 0"),
        (Param::Mass, "0", "0", "greater than 0"),
        (Param::Mass, "-3", "-3", "greater than 0"),
        (
            Param::Stiffness,
            "-8100",
            "-8100",
            "greater than or equal to 0",
        ),
        (Param::Damping, "-1", "-1", "greater than or equal to 0"),
        (Param::Omega, " -2.5 ", "-2.5", "greater than or equal to 0"),
        (Param::Force, "abc", "abc", not_a_number),
        (Param::X0, "", "", not_a_number),
        (Param::V0, "1,5", "1,5", not_a_number),
        (Param::Damping, "12kg", "12kg", not_a_number),
        (Param::Omega, "  ", "", not_a_number),
        (Param::Force, "1e51", "1e51", "at most"),
    ];
    for (param, text, given, rule) in cases {
        let err = param.parse(text).unwrap_err();
        assert_refused(&err, param, given, rule);
    }
}

#[test]
fn param_parse_accepts_what_a_student_types() {
    assert_eq!(Param::Mass.parse(" 900 "), Ok(900.0));
    assert_eq!(Param::Mass.parse("1e-3"), Ok(1e-3));
    assert_eq!(Param::Force.parse("-1800"), Ok(-1800.0));
    assert_eq!(Param::X0.parse("-0.25"), Ok(-0.25));
    assert_eq!(Param::Stiffness.parse("0"), Ok(0.0));
    assert!(Param::Damping.parse("-0").unwrap().is_sign_positive());
    assert_eq!(Param::Omega.parse("2.6457513110645907"), Ok(7f64.sqrt()));
}
