//! Every right form a student writes is read and marked right, and a near miss in the
//! same form is marked wrong: one table per form. Airplane W (m = 900 kg, b = 1800 kg/s,
//! k = 8100 N/m, F0 = 1800 N, ω = ω_r = √7) has ω0 = 3, p = 1, ω_d = √8, A = 1/√8 m,
//! φ = atan √7 = 1.2094 rad (69.30°), x_p = 0.125 cos ωt + 0.3307 sin ωt, and
//! p(iω) = 2 + 2√7 i.

use resonance::model::Params;
use resonance::practice::families::generate::build_variant;
use resonance::practice::{Misconception, Question, Topic, Verdict, build};

fn airplane() -> Params {
    Params::airplane_w()
}

fn with(f: impl Fn(&mut Params)) -> Params {
    let mut p = airplane();
    f(&mut p);
    p
}

/// Marks each (typed, right?) pair; the wrong ones must be wrong, not close.
fn table(q: &Question, rows: &[(&str, bool)]) {
    for &(typed, right) in rows {
        let m = q
            .check(typed)
            .unwrap_or_else(|e| panic!("{typed:?} refused: {e}\n{}", q.prompt));
        let want = if right {
            Verdict::Right
        } else {
            Verdict::Wrong
        };
        assert_eq!(m.verdict, want, "{typed:?}: {}", m.feedback);
    }
}

#[test]
fn units_spelt_out_or_abbreviated_singular_or_plural() {
    table(
        &build(Topic::Amplitude, &airplane()),
        &[
            ("0.3536 metres", true),
            ("0.3536 meters", true),
            ("0.3536 metre", true),
            ("0.3536 m", true),
            ("35.36 centimetres", true),
            ("353.6 millimeters", true),
            ("0.3836 metres", false),
            ("36.36 centimetres", false),
        ],
    );
    // T = 2π/ω_d = 2.2214 s.
    table(
        &build(Topic::Period, &airplane()),
        &[
            ("2.221 sec", true),
            ("2.221 secs", true),
            ("2.221 seconds", true),
            ("2.221 second", true),
            ("2.221 s", true),
            ("2221 milliseconds", true),
            ("2.321 sec", false),
            ("2.321 seconds", false),
        ],
    );
    // E = π·b·ω·A² = 1870.2 J.
    table(
        &build(Topic::EnergyPerCycle, &airplane()),
        &[
            ("1870 joules", true),
            ("1870 joule", true),
            ("1870 J", true),
            ("1.870 kilojoules", true),
            ("1.870 kJ", true),
            ("1970 joules", false),
        ],
    );
    // P = ½·b·ω²·A² = 787.5 W.
    table(
        &build(Topic::AveragePower, &airplane()),
        &[
            ("787.5 watts", true),
            ("787.5 watt", true),
            ("787.5 W", true),
            ("0.7875 kilowatts", true),
            ("887.5 watts", false),
        ],
    );
    table(
        &build(Topic::NaturalFrequency, &airplane()),
        &[
            ("3 rad/sec", true),
            ("3 radians per second", true),
            ("3 rad per s", true),
            ("3 per second", true),
            ("3 s-1", true),
            ("3.3 rad/sec", false),
            ("3.3 radians per second", false),
        ],
    );
    table(
        &build(Topic::Phase, &airplane()),
        &[
            ("69.30º", true),
            ("69.30°", true),
            ("69.30 degrees", true),
            ("69.30 degree", true),
            ("1.209 radians", true),
            ("1.209 radian", true),
            ("79.30º", false),
            ("1.309 radians", false),
        ],
    );
    // The b, the m and the k of critical damping: kg/s, kg, N/m.
    let critical = with(|p| p.damping = 5400.0);
    table(
        &build_variant(Topic::CriticalDamping, &critical, 0),
        &[
            ("5400 kilograms per second", true),
            ("5400 kg per second", true),
            ("5400 newton seconds per metre", true),
            ("5600 kilograms per second", false),
        ],
    );
    table(
        &build_variant(Topic::CriticalDamping, &critical, 9),
        &[
            ("900 kilograms", true),
            ("900 kilogram", true),
            ("900 kg", true),
            ("950 kilograms", false),
        ],
    );
    table(
        &build_variant(Topic::CriticalDamping, &critical, 18),
        &[
            ("8100 newtons per metre", true),
            ("8100 N per m", true),
            ("8500 newtons per metre", false),
        ],
    );
}

/// Newtons are a unit of force: read, and refused (with the reason) where the answer is
/// no force.
#[test]
fn newtons_are_read_as_a_force() {
    let q = build(Topic::Amplitude, &airplane());
    for typed in ["1800 newtons", "1800 newton", "1800 N"] {
        let e = q.check(typed).unwrap_err().message;
        assert!(e.contains("force"), "{typed}: {e}");
    }
}

#[test]
fn a_thousands_separator_in_one_number() {
    let critical = with(|p| p.damping = 5400.0);
    let q = build_variant(Topic::CriticalDamping, &critical, 0);
    table(
        &q,
        &[
            ("5,400 kg/s", true),
            ("5 400 kg/s", true),
            ("5 400", true),
            ("5,400", true),
            ("5,600 kg/s", false),
            ("5 600 kg/s", false),
        ],
    );
    // How it was read is said.
    let m = q.check("5,400 kg/s").unwrap();
    assert!(
        m.feedback.contains("5,400 read as one number, 5400"),
        "{}",
        m.feedback
    );
    // Two values wanted: the comma separates them, and the note says so.
    let constants = build(Topic::Constants, &airplane());
    let m = constants.check("1,250").unwrap();
    assert_eq!(m.verdict, Verdict::Wrong);
    assert!(m.feedback.contains("read as two values"), "{}", m.feedback);
    // Where thousands or a decimal comma would decide the mark, it is asked.
    let e = build(Topic::ResonantFrequency, &airplane())
        .check("2,646")
        .unwrap_err()
        .message;
    assert!(e.contains("decimal comma"), "{e}");
}

#[test]
fn a_case_with_its_reason() {
    let case = build(Topic::DampingCase, &airplane());
    table(
        &case,
        &[
            ("underdamped, since b^2 < 4mk", true),
            ("underdamped since b² < 4mk", true),
            ("underdamped because the roots are complex", true),
            ("underdamped (ζ = 0.333 < 1)", true),
            ("lightly damped: p < ω0", true),
            ("b^2 = 3240000 < 4mk = 29160000, so underdamped", true),
            ("underdamped, since b < 2 sqrt(mk)", true),
            ("underdamped, since b^2 > 4mk", false),
            ("b^2 = 3240000 > 4mk = 29160000, so underdamped", false),
            ("overdamped, since b^2 < 4mk", false),
            ("underdamped, since the roots are real", false),
        ],
    );
    // A false reason is named as such, with the numbers.
    let m = case.check("underdamped, since b^2 > 4mk").unwrap();
    assert!(
        m.feedback.contains("is false here") && m.feedback.contains("4mk = 29160000"),
        "{}",
        m.feedback
    );
    // A true reason with the wrong verdict: the contradiction is named.
    let m = case.check("overdamped, since b^2 < 4mk").unwrap();
    assert!(
        m.feedback.contains("makes it underdamped"),
        "{}",
        m.feedback
    );
    // `none` for ω_d of an overdamped wing, with its reason.
    let over = build(Topic::DampedFrequency, &with(|p| p.damping = 12000.0));
    table(
        &over,
        &[
            ("none (it does not oscillate)", true),
            ("none, since it does not oscillate", true),
            ("none: the roots are real", true),
            ("none (it oscillates)", false),
            ("none, since b^2 < 4mk", false),
        ],
    );
    // No peak: ζ = 0.74 > 1/√2.
    let flat = build(Topic::ResonantFrequency, &with(|p| p.damping = 4000.0));
    table(
        &flat,
        &[
            ("none, since ζ > 1/sqrt(2)", true),
            ("none (no peak: b^2 > 2mk)", true),
            ("none, since zeta < 1/sqrt(2)", false),
        ],
    );
}

#[test]
fn no_damping_undamped_and_simple_harmonic_where_b_is_0() {
    let free = build(Topic::DampingCase, &with(|p| p.damping = 0.0));
    table(
        &free,
        &[
            ("no damping", true),
            ("undamped", true),
            ("simple harmonic", true),
            ("simple harmonic motion", true),
            ("SHM", true),
            ("undamped, since b = 0", true),
            ("underdamped", false),
            ("no damping, since b > 0", false),
        ],
    );
    table(
        &build(Topic::DampingCase, &airplane()),
        &[("no damping", false), ("simple harmonic motion", false)],
    );
    // `no` is still `none`.
    let flat = build(Topic::ResonantFrequency, &with(|p| p.damping = 4000.0));
    table(&flat, &[("no", true), ("no peak", true)]);
}

#[test]
fn free_constants_in_any_form() {
    let q = build(Topic::GeneralSolution, &airplane());
    let xp = "0.3536 cos(2.646t - 1.209)";
    let right = [
        format!("e^(-t)(A cos(2.828t) + B sin(2.828t)) + {xp}"),
        format!("e^(-t)(C cos(2.828t) + D sin(2.828t)) + {xp}"),
        format!("e^(-t)(c1 cos(2.828t) + c2 sin(2.828t)) + {xp}"),
        format!("e^(-t)(C1 cos(2.828t) + C2 sin(2.828t)) + {xp}"),
        format!("R e^(-t) cos(2.828t - δ) + {xp}"),
        format!("R e^(−t) cos(2.828t − d) + {xp}"),
        format!("R e^(-t) sin(2.828t + φ) + {xp}"),
        format!("K e^(-t) cos(2.828t + phi) + {xp}"),
        format!("Re^(-t)cos(2.828t - d) + {xp}"),
        format!("A e^((-1 + 2.828i)t) + B e^((-1 - 2.828i)t) + {xp}"),
        format!("c1 e^((−1 + 2.828i)t) + c2 e^((−1 − 2.828i)t) + {xp}"),
        format!("Re(A e^((-1 + 2.828i)t)) + {xp}"),
    ];
    for typed in &right {
        let m = q.check(typed).unwrap_or_else(|e| panic!("{typed}: {e}"));
        assert_eq!(m.verdict, Verdict::Right, "{typed}: {}", m.feedback);
    }
    let wrong = [
        format!("e^(-t)(A cos(3t) + B sin(3t)) + {xp}"),
        format!("R e^(-t) cos(3t - δ) + {xp}"),
        format!("R e^(-2t) cos(2.828t - d) + {xp}"),
        format!("R cos(2.828t - d) + {xp}"),
        format!("A e^((-2 + 2.828i)t) + B e^((-2 - 2.828i)t) + {xp}"),
        format!("A e^((-1 + 3i)t) + B e^((-1 - 3i)t) + {xp}"),
        format!("Re(A e^((-1 + 3i)t)) + {xp}"),
        "R e^(-t) cos(2.828t - d) + 0.4536 cos(2.646t - 1.209)".to_string(),
        // One constant where two are needed.
        format!("R e^(-t) cos(2.828t) + {xp}"),
        format!("A e^((-1 + 2.828i)t) + {xp}"),
    ];
    for typed in &wrong {
        let m = q.check(typed).unwrap_or_else(|e| panic!("{typed}: {e}"));
        assert_eq!(m.verdict, Verdict::Wrong, "{typed}: {}", m.feedback);
    }
}

#[test]
fn re_around_a_complex_expression() {
    let q = build(Topic::ParticularSolution, &airplane());
    table(
        &q,
        &[
            ("Re((0.125 - 0.3307i) e^(2.646it))", true),
            ("Re((0.125 - 0.3307i)e^(i2.646t))", true),
            ("Re(2 e^(2.646it)/(2 + 5.292i))", true),
            ("x_p = Re((0.125 - 0.3307i) e^(2.646it))", true),
            ("Re((0.125 - 0.4307i) e^(2.646it))", false),
        ],
    );
    // A lead for the lag, written with Re, is named.
    let m = q.check("Re((0.125 + 0.3307i) e^(2.646it))").unwrap();
    assert_eq!(
        m.misconception,
        Some(Misconception::PhaseLead),
        "{}",
        m.feedback
    );
    // Without Re, a complex x_p is refused, saying what to add.
    let e = q
        .check("(0.125 - 0.3307i) e^(2.646it)")
        .unwrap_err()
        .message;
    assert!(e.contains("Re("), "{e}");
}
