//! The answer parser on every accepted form and on garbage, and marking within
//! 3 significant figures.

use num_complex::Complex64;
use proptest::prelude::*;
use resonance::model::Params;
use resonance::practice::{
    Answer, Category, Question, Rng, Topic, Typed, build, parse, question_on, questions,
};
use std::f64::consts::PI;

fn values(s: &str) -> Vec<Complex64> {
    match parse(s) {
        Ok(Typed::Values(v)) => v,
        other => panic!("{s:?} gave {other:?}"),
    }
}

fn real(s: &str) -> f64 {
    let v = values(s);
    assert_eq!(v.len(), 1, "{s}");
    assert_eq!(v[0].im, 0.0, "{s}");
    v[0].re
}

#[test]
fn every_form_in_the_issue_reads_as_its_value() {
    let cases: &[(&str, f64)] = &[
        ("2.6458", 2.6458),
        ("sqrt(7)", 7f64.sqrt()),
        ("√7", 7f64.sqrt()),
        ("1/sqrt(8)", 1.0 / 8f64.sqrt()),
        ("pi/2", PI / 2.0),
        ("π/2", PI / 2.0),
        ("69.3deg", 69.3f64.to_radians()),
        ("69.3°", 69.3f64.to_radians()),
        ("69.3 degrees", 69.3f64.to_radians()),
        ("1.209 rad", 1.209),
        ("2^(1/2)", 2f64.sqrt()),
        ("(3 + 4) * 2 - 1 / 4", 13.75),
        ("e", std::f64::consts::E),
        ("-e^2", -(std::f64::consts::E.powi(2))),
        ("2·3", 6.0),
        ("2×3", 6.0),
        ("6÷4", 1.5),
        ("−0.125", -0.125),
        ("1e-3", 1e-3),
        ("1.5E2", 150.0),
        ("arctan(sqrt(7))", 7f64.sqrt().atan()),
        ("atan2(1, -1)", 0.75 * PI),
        ("pi - atan(2)", PI - 2f64.atan()),
        ("  3  ", 3.0),
    ];
    for &(s, want) in cases {
        let got = real(s);
        assert!(
            (got - want).abs() <= 1e-12 * want.abs().max(1.0),
            "{s}: {got} vs {want}"
        );
    }
}

#[test]
fn complex_roots_in_every_notation() {
    let pair = |s: &str| {
        let v = values(s);
        assert_eq!(v.len(), 2, "{s}");
        (v[0], v[1])
    };
    let want = (Complex64::new(-1.0, 2.83), Complex64::new(-1.0, -2.83));
    for s in [
        "-1 + 2.83i, -1 - 2.83i",
        "-1+2.83i,-1-2.83i",
        "-1 ± 2.83i",
        "-1 +- 2.83i",
        "-1 +/- 2.83i",
        "-1 ± 2.83j",
        "-1 ± i2.83",
        "-1+2.83i; -1-2.83i",
    ] {
        let (a, b) = pair(s);
        assert!(
            (a - want.0).norm() < 1e-12 && (b - want.1).norm() < 1e-12,
            "{s}: {a} {b}"
        );
    }
    let (a, b) = pair("-1 ± sqrt(-8)");
    assert!(
        (a - Complex64::new(-1.0, 8f64.sqrt())).norm() < 1e-12 && (b - a.conj()).norm() < 1e-12
    );
    let (a, b) = pair("-1 ± i sqrt(8)");
    assert!((a.im - 8f64.sqrt()).abs() < 1e-12 && b.im < 0.0);
    let (a, b) = pair("-5 ± 4");
    assert_eq!((a.re, b.re), (-1.0, -9.0));
    let (a, b) = pair("±3i");
    assert_eq!((a.im, b.im), (3.0, -3.0));
}

#[test]
fn cases_by_name_or_unambiguous_prefix() {
    let word = |s: &str| match parse(s) {
        Ok(Typed::Word(c)) => c,
        other => panic!("{s:?} gave {other:?}"),
    };
    for (s, c) in [
        ("undamped", Category::Undamped),
        ("UNDAMPED", Category::Undamped),
        ("unda", Category::Undamped),
        ("underdamped", Category::Underdamped),
        ("under", Category::Underdamped),
        ("under-damped", Category::Underdamped),
        ("critically damped", Category::CriticallyDamped),
        ("critically_damped", Category::CriticallyDamped),
        ("critical", Category::CriticallyDamped),
        ("crit", Category::CriticallyDamped),
        ("overdamped", Category::Overdamped),
        ("over", Category::Overdamped),
        ("ov", Category::Overdamped),
        ("none", Category::None),
        ("None", Category::None),
        ("no peak", Category::None),
        ("no", Category::None),
    ] {
        assert_eq!(word(s), c, "{s}");
    }
    // `un` and `und` start both undamped and underdamped.
    for s in ["un", "und", "UND"] {
        let e = parse(s).unwrap_err();
        assert!(e.message.contains("undamped or underdamped"), "{s}: {e}");
    }
}

#[test]
fn garbage_is_refused_with_the_expected_form() {
    for s in [
        "",
        "  ",
        "banana",
        "2 +",
        "+",
        "(2",
        "2)",
        "((1)",
        "1.2.3",
        "..",
        ".",
        "sqrt(",
        "sqrt",
        "*3",
        "3 *",
        "5 % 2",
        "1/0",
        "0^-1",
        "ln(0)",
        "deg",
        "°",
        ",",
        "2,,3",
        "2,",
        "±",
        "1 ±",
        "atan2(1)",
        "atan2(1, 2",
        "x = y = 3",
        "= 3",
        "c",
        "3 meters",
        "inf",
        "NaN",
        "1e999",
        "1e400 - 1e400",
    ] {
        match parse(s) {
            Err(e) => assert!(e.message.len() > 10, "{s:?}: {e}"),
            Ok(v) => panic!("{s:?} was read as {v:?}"),
        }
    }
    // A label before the value, as the worked solutions write it, is read past.
    assert!(matches!(parse("x = 3"), Ok(Typed::Values(v)) if v.len() == 1 && v[0].re == 3.0));
    // The message says which forms would do.
    assert!(parse("banana").unwrap_err().message.contains("sqrt"));
    assert!(parse("2 +").unwrap_err().message.contains("sqrt(7)"));
    assert!(parse("(2").unwrap_err().message.contains(")"));
    assert!(parse(&"(".repeat(5000)).is_err());
    assert!(parse(&"-".repeat(350)).is_err());
    assert!(parse(&"√".repeat(300)).is_err());
    assert!(parse(&"2^".repeat(150)).is_err());
}

/// What a student would type for a question's answer, from its numbers rounded to
/// `digits` significant figures.
fn typed(q: &Question, digits: usize, scale: f64) -> String {
    let f = |x: f64| resonance::format::sig(x * scale, digits);
    match &q.answer {
        Answer::Category(c) => c.label().to_string(),
        Answer::Expression(e) => e.text.clone(),
        Answer::Numbers(v) => match (q.topic, v.as_slice()) {
            (Topic::Roots, [a, b, c, d]) => {
                format!("{} + {}i, {} + {}i", f(*a), f(*b), f(*c), f(*d))
            }
            (_, vs) => vs.iter().map(|&x| f(x)).collect::<Vec<_>>().join(", "),
        },
    }
}

fn all_questions() -> Vec<Question> {
    let mut out: Vec<Question> = (0..10).flat_map(|s| questions(s, 40)).collect();
    for t in Topic::ALL {
        out.extend((0..20).map(|i| question_on(t, &mut Rng::for_item(99, i))));
    }
    out
}

#[test]
fn the_answer_to_four_figures_is_right_and_one_percent_off_is_wrong() {
    for q in all_questions() {
        let right = q.check(&typed(&q, 4, 1.0)).unwrap();
        assert!(
            right.correct,
            "{}\n{}: {}",
            q.prompt,
            typed(&q, 4, 1.0),
            right.feedback
        );
        if let Answer::Numbers(v) = &q.answer {
            let three = q.check(&typed(&q, 3, 1.0)).unwrap();
            assert!(
                three.correct,
                "3 s.f. accepted: {} for {}",
                typed(&q, 3, 1.0),
                q.answer_text()
            );
            let off = typed(&q, 6, 1.01);
            // Scaling cannot move an answer that is all zeros.
            if v.iter().all(|&x| x == 0.0) {
                continue;
            }
            if let Ok(mark) = q.check(&off) {
                assert!(
                    !mark.correct,
                    "{}: {off} accepted for {}",
                    q.prompt,
                    q.answer_text()
                );
            }
        }
    }
}

#[test]
fn roots_in_either_order_and_a_double_root_once() {
    let airplane = build(Topic::Roots, &Params::airplane_w());
    for s in [
        "-1 + 2.828i, -1 - 2.828i",
        "-1 - 2.828i, -1 + 2.828i",
        "-1 ± sqrt(-8)",
        "-1 ± 2.83i",
    ] {
        assert!(airplane.check(s).unwrap().correct, "{s}");
    }
    assert!(!airplane.check("-1 + 2.828i, -1 + 2.828i").unwrap().correct);
    assert!(!airplane.check("-1 ± 2.9i").unwrap().correct);
    // One root alone is not enough when they differ.
    assert!(airplane.check("-1 + 2.828i").is_err());
    // The sign slip is explained.
    let mark = airplane.check("1 ± 2.828i").unwrap();
    assert!(
        !mark.correct && mark.feedback.contains("sign"),
        "{}",
        mark.feedback
    );
    let critical = build(
        Topic::Roots,
        &Params {
            damping: 5400.0,
            ..Params::airplane_w()
        },
    );
    assert!(critical.check("-3").unwrap().correct);
    assert!(critical.check("-3, -3").unwrap().correct);
    assert!(critical.answer_text().contains("double"));
}

#[test]
fn phases_in_radians_or_degrees_and_the_arctan_slip_is_named() {
    let airplane = build(Topic::Phase, &Params::airplane_w());
    for s in ["1.209", "arctan(sqrt(7))", "69.3deg", "69.3°", "69.30 deg"] {
        assert!(airplane.check(s).unwrap().correct, "{s}");
    }
    // 69.3 "radians" is out of range: a message about degrees, not a wrong answer.
    let e = airplane.check("69.3").unwrap_err();
    assert!(e.message.contains("deg"), "{e}");
    // Above ω0 the naive arctan goes negative.
    let above = build(
        Topic::Phase,
        &Params {
            omega: 4.0,
            ..Params::airplane_w()
        },
    );
    let right = above.answer_text();
    assert!(
        above.check("pi + atan(8/(9-16))").unwrap().correct,
        "{right}"
    );
    let mark = above.check("atan(8/(9-16))").unwrap();
    assert!(
        !mark.correct && mark.feedback.contains("[0, π]"),
        "{}",
        mark.feedback
    );
}

#[test]
fn wrong_forms_are_refused_and_say_what_is_wanted() {
    let airplane = Params::airplane_w();
    let case = build(Topic::DampingCase, &airplane);
    assert!(case.check("under").unwrap().correct);
    assert!(!case.check("over").unwrap().correct);
    assert!(case.check("3").unwrap_err().message.contains("underdamped"));
    assert!(case.check("none").is_err());
    let resonant = build(Topic::ResonantFrequency, &airplane);
    assert!(resonant.check("sqrt(7)").unwrap().correct);
    assert!(!resonant.check("none").unwrap().correct);
    assert!(resonant.check("over").is_err());
    assert!(
        resonant
            .check("2.6, 2.7")
            .unwrap_err()
            .message
            .contains("one value")
    );
    assert!(
        resonant
            .check("2,646")
            .unwrap_err()
            .message
            .contains("point for decimals")
    );
    assert!(resonant.check("2i").unwrap_err().message.contains("real"));
    // The three frequencies are told apart.
    let mark = resonant.check("3").unwrap();
    assert!(
        !mark.correct && mark.feedback.contains("ω0"),
        "{}",
        mark.feedback
    );
    let mark = resonant.check("sqrt(8)").unwrap();
    assert!(
        !mark.correct && mark.feedback.contains("damped frequency"),
        "{}",
        mark.feedback
    );
    let heavy = build(
        Topic::ResonantFrequency,
        &Params {
            damping: 4000.0,
            ..airplane
        },
    );
    assert!(heavy.check("none").unwrap().correct);
    assert!(heavy.check("No peak").unwrap().correct);
    let constants = build(Topic::Constants, &airplane);
    assert!(constants.check("-1/8, -1/sqrt(8)").unwrap().correct);
    assert!(
        constants
            .check("-0.125")
            .unwrap_err()
            .message
            .contains("two values")
    );
    let steady = build(Topic::SteadyState, &airplane);
    assert!(steady.check("1/sqrt(8), sqrt(7)").unwrap().correct);
    let mark = steady.check("0.3536, 2.828").unwrap();
    assert!(
        !mark.correct && mark.feedback.contains("transient"),
        "{}",
        mark.feedback
    );
}

#[test]
fn a_zero_answer_is_judged_on_the_scale_of_its_partner() {
    // From rest at ω = ω0 the particular solution starts at x_p(0) = 0, so c1 = 0.
    let q = build(
        Topic::Constants,
        &Params {
            omega: 3.0,
            ..Params::airplane_w()
        },
    );
    let Answer::Numbers(v) = &q.answer else {
        panic!()
    };
    assert!(v[0].abs() < 1e-12, "{v:?}");
    let c2 = resonance::format::sig(v[1], 4);
    assert!(q.check(&format!("0, {c2}")).unwrap().correct);
    assert!(q.check(&format!("0.0001, {c2}")).unwrap().correct);
    assert!(!q.check(&format!("0.01, {c2}")).unwrap().correct);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn no_string_makes_the_parser_panic(s in "\\PC{0,60}") {
        let _ = parse(&s);
    }

    #[test]
    fn no_string_of_answer_symbols_makes_it_panic(
        s in "[0-9 .+\\-*/^()eipqrstandgo°√π±,;ij²]{0,80}"
    ) {
        if let Ok(Typed::Values(v)) = parse(&s) {
            for z in v {
                prop_assert!(z.re.is_finite() && z.im.is_finite(), "{s}: {z}");
            }
        }
    }

    #[test]
    fn marking_never_panics(s in "\\PC{0,40}", seed in 0u64..50, i in 0u64..10) {
        let q = resonance::practice::question_at(seed, i);
        let _ = q.check(&s);
    }
}
