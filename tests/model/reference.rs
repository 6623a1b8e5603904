//! X(t) against an independent double-double reference (tests/model/common.rs), over every regime.
//!
//! Error measure (see `common::scales`): |X − X_ref| / S_x and |X' − X'_ref| / S_v, where
//! S_x = max(max_{0≤t≤T}|X_ref|, |x0|, |F0/m|/Ω²) and S_v = max(max_{0≤t≤T}|X'_ref|, |v0|,
//! |F0/m|/Ω), Ω = max(ω0, ω, p) — the size of the solution on the sampled window.
//!
//! Targets from the issue: 1e-12 of that scale, no case worse than 1e-9. On the windows
//! of the property tests (10 to 50 units of 1/Ω) the worst error measured is a few 1e-14,
//! so 1e-12 is asserted everywhere there. Over long windows the error grows with Ω·T as
//! the rounding of ω·t and of ω0 = √(k/m) shifts the phase (about 1e-16 per radian, a
//! floor for any f64 evaluation): 1e-12 is asserted out to ~2000 radians and 1e-9 out to
//! ~20000 radians.

use crate::common;

use common::{Case, Dd, Reference, Regime, SplitMix, errors, rate};
use proptest::prelude::*;
use resonance::model::{Analysis, DampingCase, Params};

/// The target, relative to the scale of the solution.
const TIGHT: f64 = 1e-12;
/// The outer bound: no case may be worse.
const OUTER: f64 = 1e-9;

fn check_against_reference(case: &Case) -> Result<(), TestCaseError> {
    let e = errors(&case.params, &case.times);
    prop_assert!(
        e.x <= TIGHT && e.v <= TIGHT,
        "{:?}: error x {:.3e}, v {:.3e} (worst at t = {}) for {:?}",
        case.regime,
        e.x,
        e.v,
        e.worst_t,
        case.params
    );
    Ok(())
}

fn uniforms() -> impl Strategy<Value = [f64; 12]> {
    prop::array::uniform12(0.0..1.0f64)
}

// ---------------------------------------------------------------------------------------
// The reference itself.
// ---------------------------------------------------------------------------------------

#[test]
fn double_double_carries_about_thirty_digits() {
    let third = Dd::ONE / Dd::new(3.0);
    let back = third * Dd::new(3.0) - Dd::ONE;
    assert!(back.to_f64().abs() < 1e-31, "{back:?}");
    // 0.1 as the f64 nearest it, times 10, minus 1: exactly 2⁻⁵⁴ (the f64 product rounds
    // it away to 0).
    let tenth = Dd::new(0.1) * Dd::new(10.0) - Dd::ONE;
    assert_eq!(tenth.to_f64(), 2f64.powi(-54));
    assert_eq!(0.1 * 10.0 - 1.0, 0.0);
    // √2 to 32 digits, squared.
    let sqrt2 = Dd {
        hi: std::f64::consts::SQRT_2,
        lo: -9.667_293_313_452_913e-17,
    };
    let two = sqrt2 * sqrt2 - Dd::new(2.0);
    assert!(two.to_f64().abs() < 1e-31, "{two:?}");
    // (1 + 2⁻⁶⁰) − 1 keeps the small part.
    let tiny = Dd::ONE + Dd::new(2f64.powi(-60)) - Dd::ONE;
    assert_eq!(tiny.to_f64(), 2f64.powi(-60));
}

#[test]
fn reference_matches_closed_forms() {
    // A free mass under a constant force, dyadic numbers: X = x0 + v0·t + (F0/m)·t²/2,
    // exact in f64 at dyadic times.
    let free = Params::new(4.0, 0.0, 0.0, 2.0, 0.0, 0.25, -1.5).unwrap();
    let times = [0.0, 0.5, 1.0, 3.0, 8.0];
    for (&t, &(x, v)) in times.iter().zip(&Reference::new(&free).at_times(&times)) {
        assert_eq!(x, 0.25 - 1.5 * t + 0.25 * t * t, "t = {t}");
        assert_eq!(v, -1.5 + 0.5 * t, "t = {t}");
    }
    // Undamped, undriven: X = x0·cos ω0t, against the platform's cos (within an ulp or two).
    let spring = Params::new(1.0, 4.0, 0.0, 0.0, 0.0, 1.0, 0.0).unwrap();
    let times = [0.0, 0.3, 1.0, 2.5, 7.0, 20.0];
    for (&t, &(x, v)) in times.iter().zip(&Reference::new(&spring).at_times(&times)) {
        assert!((x - (2.0 * t).cos()).abs() < 1e-15, "t = {t}: {x}");
        assert!((v + 2.0 * (2.0 * t).sin()).abs() < 2e-15, "t = {t}: {v}");
    }
}

#[test]
fn reference_does_not_depend_on_its_step() {
    // Halving the step twice changes nothing at f64 precision: the reference's own error
    // is far below anything the tests compare at.
    let mut rng = SplitMix(7);
    for regime in Regime::ALL {
        let case = Case::generate(regime, rng.uniforms());
        let coarse = Reference::new(&case.params).run(&case.times);
        let fine = Reference::with_step_norm(&case.params, 0.125).run(&case.times);
        for (c, f) in coarse.values.iter().zip(&fine.values) {
            assert!(
                (c.0 - f.0).abs() <= 4e-16 * coarse.max_x.max(1e-300),
                "{regime:?}"
            );
            assert!(
                (c.1 - f.1).abs() <= 4e-16 * coarse.max_v.max(1e-300),
                "{regime:?}"
            );
        }
    }
}

#[test]
fn airplane_w_matches_the_reference() {
    let params = Params::airplane_w();
    let times: Vec<f64> = (0..=40).map(|i| 0.25 * i as f64).collect();
    let e = errors(&params, &times);
    assert!(e.max() <= TIGHT, "{e:?}");
}

// ---------------------------------------------------------------------------------------
// Every regime, as property tests.
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn underdamped(u in uniforms()) {
        let case = Case::generate(Regime::Underdamped, u);
        prop_assert_eq!(Analysis::new(&case.params).case(), DampingCase::Underdamped);
        check_against_reference(&case)?;
    }

    #[test]
    fn critically_damped(u in uniforms()) {
        let case = Case::generate(Regime::Critical, u);
        let p = &case.params;
        prop_assert_eq!(p.damping * p.damping, 4.0 * p.mass * p.stiffness);
        prop_assert_eq!(Analysis::new(p).case(), DampingCase::CriticallyDamped);
        check_against_reference(&case)?;
    }

    #[test]
    fn overdamped(u in uniforms()) {
        let case = Case::generate(Regime::Overdamped, u);
        prop_assert_eq!(Analysis::new(&case.params).case(), DampingCase::Overdamped);
        check_against_reference(&case)?;
    }

    #[test]
    fn undamped(u in uniforms()) {
        let case = Case::generate(Regime::Undamped, u);
        prop_assert_eq!(Analysis::new(&case.params).case(), DampingCase::Undamped);
        check_against_reference(&case)?;
    }

    #[test]
    fn no_spring(u in uniforms()) {
        let case = Case::generate(Regime::NoSpring, u);
        prop_assert_eq!(case.params.stiffness, 0.0);
        check_against_reference(&case)?;
    }

    #[test]
    fn constant_force(u in uniforms()) {
        let case = Case::generate(Regime::ZeroOmega, u);
        prop_assert_eq!(case.params.omega, 0.0);
        check_against_reference(&case)?;
    }

    #[test]
    fn near_critical(u in uniforms()) {
        check_against_reference(&Case::generate(Regime::NearCritical, u))?;
    }

    #[test]
    fn near_pure_resonance(u in uniforms()) {
        let case = Case::generate(Regime::NearPureResonance, u);
        prop_assert_eq!(case.params.damping, 0.0);
        check_against_reference(&case)?;
    }

    #[test]
    fn exact_pure_resonance(u in uniforms()) {
        let case = Case::generate(Regime::PureResonance, u);
        let p = &case.params;
        prop_assert_eq!(p.omega * p.omega * p.mass, p.stiffness);
        let a = Analysis::new(p);
        prop_assert!(a.unbounded());
        prop_assert_eq!(a.amplitude(), None);
        check_against_reference(&case)?;
    }

    #[test]
    fn light_damping_near_omega0(u in uniforms()) {
        check_against_reference(&Case::generate(Regime::LightDampingNearOmega0, u))?;
    }

    #[test]
    fn initial_conditions(u in uniforms()) {
        let case = Case::generate(Regime::InitialConditions, u);
        prop_assert!(case.params.x0 != 0.0 && case.params.v0 != 0.0);
        check_against_reference(&case)?;
    }

    /// m·X'' + b·X' + k·X − F0·cos ωt ≈ 0, with X'' a fourth-order central difference of
    /// X'(t) (no reference involved). Relative to the size of the equation's terms on the
    /// window, m·(Ω·S_v + ω0²·S_x) + b·S_v + |F0|, with S_x, S_v the largest |X|, |X'| at
    /// the sampled times; the difference quotient with h = 10⁻³/Ω is good to ~1e-11 of it
    /// (worst measured 6e-12), and 1e-10 is asserted.
    #[test]
    fn residual_of_the_equation(which in 0..Regime::ALL.len(), u in uniforms()) {
        let case = Case::generate(Regime::ALL[which], u);
        let p = case.params;
        let a = Analysis::new(&p);
        let t_max = case.times.iter().copied().fold(0.0, f64::max);
        let omega = rate(&p, t_max);
        let h = 1e-3 / omega;
        let times: Vec<f64> = case.times.iter().map(|&t| t.max(2.0 * h)).collect();
        let sx = times.iter().map(|&t| a.at(t).0.abs()).fold(0.0, f64::max);
        let sv = times.iter().map(|&t| a.at(t).1.abs()).fold(0.0, f64::max);
        let w0sq = p.stiffness / p.mass;
        let size = p.mass * (omega * sv + w0sq * sx) + p.damping * sv + p.force.abs();
        for &t in &times {
            let v = |s: f64| a.at(s).1;
            let acc = (8.0 * (v(t + h) - v(t - h)) - (v(t + 2.0 * h) - v(t - 2.0 * h))) / (12.0 * h);
            let (x, xv) = a.at(t);
            let residual = p.mass * acc + p.damping * xv + p.stiffness * x
                - p.force * (p.omega * t).cos();
            prop_assert!(
                residual.abs() <= 1e-10 * size,
                "{:?} at t = {}: residual {:e} of {:e} for {:?}",
                case.regime, t, residual, size, p
            );
        }
    }

    /// X is linear in (F0, x0, v0): the forced and free parts add up, and −F0 gives −X.
    #[test]
    fn superposition_and_negative_force(which in 0..Regime::ALL.len(), u in uniforms()) {
        let case = Case::generate(Regime::ALL[which], u);
        let p = case.params;
        let whole = Analysis::new(&p);
        let forced = Analysis::new(&Params { x0: 0.0, v0: 0.0, ..p });
        let free = Analysis::new(&Params { force: 0.0, ..p });
        let flipped = Analysis::new(&Params { force: -p.force, x0: 0.0, v0: 0.0, ..p });
        let sx = case.times.iter().map(|&t| whole.at(t).0.abs()
            .max(forced.at(t).0.abs()).max(free.at(t).0.abs())).fold(0.0, f64::max);
        let sv = case.times.iter().map(|&t| whole.at(t).1.abs()
            .max(forced.at(t).1.abs()).max(free.at(t).1.abs())).fold(0.0, f64::max);
        for &t in &case.times {
            let (x, v) = whole.at(t);
            let (xf, vf) = forced.at(t);
            let (xc, vc) = free.at(t);
            prop_assert!((x - xf - xc).abs() <= 1e-15 * sx, "{:?} t = {}", case.regime, t);
            prop_assert!((v - vf - vc).abs() <= 1e-15 * sv, "{:?} t = {}", case.regime, t);
            prop_assert_eq!(flipped.at(t), (-xf, -vf));
        }
    }
}

// ---------------------------------------------------------------------------------------
// Long windows and a survey.
// ---------------------------------------------------------------------------------------

/// One case of each regime stretched to `radians` of its fastest rate Ω.
fn long_window_errors(seed: u64, radians: f64) -> Vec<(Regime, common::Errors, Params)> {
    let mut rng = SplitMix(seed);
    Regime::ALL
        .iter()
        .map(|&regime| {
            let mut case = Case::generate(regime, rng.uniforms());
            let t_max = case.times.iter().copied().fold(0.0, f64::max);
            let stretch = radians / (rate(&case.params, t_max) * t_max);
            case.times.iter_mut().for_each(|t| *t *= stretch);
            (regime, errors(&case.params, &case.times), case.params)
        })
        .collect()
}

#[test]
fn long_windows_keep_the_tight_bound() {
    // ~2000 radians: the phase rounding (~1e-16 per radian) is still far below 1e-12.
    for (regime, e, params) in long_window_errors(2024, 2000.0) {
        assert!(e.max() <= TIGHT, "{regime:?}: {e:?} for {params:?}");
    }
}

#[test]
fn very_long_windows_stay_within_the_outer_bound() {
    // ~20000 radians: beyond ~1e4 radians no f64 evaluation can promise 1e-12 (ω·t and
    // √(k/m) are rounded), but nothing may pass 1e-9.
    for (regime, e, params) in long_window_errors(4048, 20000.0) {
        assert!(e.max() <= OUTER, "{regime:?}: {e:?} for {params:?}");
    }
}

/// Prints the worst error per regime over many generated cases:
/// `SURVEY_N=5000 cargo test --release --test reference -- --ignored --nocapture`.
#[test]
#[ignore = "a measurement, not a check; run by hand"]
fn error_survey() {
    let n: usize = std::env::var("SURVEY_N")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(500);
    let mut rng = SplitMix(12345);
    for regime in Regime::ALL {
        let mut worst = (common::Errors::default(), None);
        for _ in 0..n {
            let case = Case::generate(regime, rng.uniforms());
            let e = errors(&case.params, &case.times);
            if e.max() >= worst.0.max() {
                worst = (e, Some(case.params));
            }
        }
        let (e, params) = worst;
        println!(
            "{regime:?}: worst x {:.2e}, v {:.2e} (t = {:.4}) for {params:?}",
            e.x, e.v, e.worst_t
        );
    }
}
