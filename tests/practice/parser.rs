//! The answer parser on every accepted form and on garbage, and marking within
//! 3 significant figures.

use num_complex::Complex64;
use proptest::prelude::*;
use resonance::model::Params;
use resonance::practice::question::Trap;
use resonance::practice::{
    Answer, Category, ExpressionAnswer, Form, Mark, Misconception, Question, Reading, Rng, Topic,
    Typed, Verdict, build, parse, question_on, questions, read,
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
        "3 meterz",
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
            // Two roots (or a system's two eigenvalues), as complex numbers.
            (_, [a, b, c, d]) => {
                format!("{} + {}i, {} + {}i", f(*a), f(*b), f(*c), f(*d))
            }
            (_, vs) => vs.iter().map(|&x| f(x)).collect::<Vec<_>>().join(", "),
        },
    }
}

fn all_questions() -> Vec<Question> {
    let mut out: Vec<Question> = (0..10).flat_map(|s| questions(s, 40)).collect();
    for t in Topic::SINGLE {
        out.extend((0..20).map(|i| question_on(t, &mut Rng::for_item(99, i))));
    }
    // Answers that are functions of t are marked on samples, not by this parser's values.
    out.retain(|q| !matches!(q.answer, Answer::Expression(_)));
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
    assert!(critical.answer_shown().contains("double"));
    assert!(critical.check(&critical.answer_text()).unwrap().correct);
}

#[test]
fn phases_in_radians_or_degrees_and_the_arctan_slip_is_named() {
    let airplane = build(Topic::Phase, &Params::airplane_w());
    for s in ["1.209", "arctan(sqrt(7))", "69.3deg", "69.3°", "69.30 deg"] {
        assert!(airplane.check(s).unwrap().correct, "{s}");
    }
    // 69.3 "radians" is the answer in degrees without its unit: named as that slip.
    let mark = airplane.check("69.3").unwrap();
    assert_eq!(mark.misconception, Some(Misconception::DegreesRadians));
    assert!(mark.feedback.contains("deg"), "{}", mark.feedback);
    // Any other value over π is surely degrees: refused, not counted.
    let e = airplane.check("50").unwrap_err();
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
    // A comma that decides the mark, thousands or decimals, is asked about.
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
        s in "[0-9 .+\\-*/^()eipqrstandgo°√π±,;ij²mkNJWHzcAB=_{}⁻¹]{0,80}"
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

// ---- Marking as a teacher marks: units, words, verdicts, misconceptions, functions of t.

fn airplane(topic: Topic) -> Question {
    build(topic, &Params::airplane_w())
}

fn mark(q: &Question, s: &str) -> Mark {
    q.check(s)
        .unwrap_or_else(|e| panic!("{s:?} refused: {e}\n{}", q.prompt))
}

fn assert_right(q: &Question, s: &str) -> Mark {
    let m = mark(q, s);
    assert_eq!(m.verdict, Verdict::Right, "{s:?}: {}", m.feedback);
    assert!(m.correct);
    m
}

/// Airplane W: ω0 = 3, p = 1, ω_d = √8, ω_r = √7, A = 1/√8 m, φ = 1.2094 rad (69.30°).
#[test]
fn correct_answers_in_exam_form_are_right() {
    let resonant = airplane(Topic::ResonantFrequency);
    for s in [
        "2.65 rad/s",
        "2.65 s^-1",
        "2.65 s⁻¹",
        "2.65/s",
        "2.65 rad s^-1",
        "sqrt(7) rad/s",
        "ω_r = 2.646 rad/s",
    ] {
        assert_right(&resonant, s);
    }
    let amplitude = airplane(Topic::Amplitude);
    for s in [
        "0.354 m",
        "35.4 cm",
        "354 mm",
        "A = 0.3536 m",
        "1/sqrt(8) m",
    ] {
        assert_right(&amplitude, s);
    }
    let m = assert_right(&amplitude, "35.4 cm");
    assert_eq!(m.read_as, "35.4 cm = 0.354 m");
    assert!(
        m.feedback.starts_with("Read as 35.4 cm = 0.354 m."),
        "{}",
        m.feedback
    );
    let phase = airplane(Topic::Phase);
    for s in [
        "69.3°",
        "69.3 deg",
        "69.3 degrees",
        "1.21 rad",
        "1.209",
        "69°",
    ] {
        assert_right(&phase, s);
    }
    // A degree answer is quoted back in degrees, not in radians.
    let m = assert_right(&phase, "69°");
    assert_eq!(m.read_as, "69°");
    assert!(
        m.feedback.contains("69°") && !m.feedback.contains("1.204"),
        "{}",
        m.feedback
    );
    // The repeated roots of 2r² + 4r + 18 by the quadratic formula, ± inside brackets.
    let roots = airplane(Topic::Roots);
    for s in [
        "(-4 ± sqrt(16-144))/4",
        "(-4 +- sqrt(16 - 144)) / 4",
        "-1 ± 2.83i s^-1",
    ] {
        assert_right(&roots, s);
    }
    // Labels optional, separated by commas, semicolons or spaces.
    let constants = airplane(Topic::Constants);
    for s in [
        "c1=-0.125 c2=-0.3536",
        "c1 = -0.125; c2 = -0.354",
        "-0.125, -0.354",
        "-0.125 -0.354",
        "-1/8 -1/sqrt(8)",
        "c1 = -12.5 cm, c2 = -35.4 cm",
    ] {
        assert_right(&constants, s);
    }
    let steady = airplane(Topic::SteadyState);
    for s in [
        "A = 0.354 m, ω = 2.65 rad/s",
        "0.354 m 2.65 rad/s",
        "0.354 2.65",
        "35.4 cm, sqrt(7) s^-1",
    ] {
        assert_right(&steady, s);
    }
}

#[test]
fn a_level_words_name_the_damping() {
    let case = |b: f64| {
        build(
            Topic::DampingCase,
            &Params {
                damping: b,
                ..Params::airplane_w()
            },
        )
    };
    // Critical damping at b = 2√(km) = 5400 kg/s.
    let (light, critical, heavy) = (case(1800.0), case(5400.0), case(9000.0));
    for s in ["light damping", "light", "lightly damped", "Light Damping"] {
        assert_right(&light, s);
        assert_eq!(mark(&heavy, s).verdict, Verdict::Wrong, "{s}");
    }
    for s in ["critical damping", "critical", "critically damped"] {
        assert_right(&critical, s);
    }
    for s in ["heavy damping", "heavy", "heavily damped"] {
        assert_right(&heavy, s);
        assert_eq!(mark(&light, s).verdict, Verdict::Wrong, "{s}");
    }
}

#[test]
fn a_unit_of_the_wrong_kind_is_refused_with_the_reason() {
    let resonant = airplane(Topic::ResonantFrequency);
    let e = resonant.check("0.421 Hz").unwrap_err().message;
    assert!(
        e.contains("Hz") && e.contains("angular frequency") && e.contains("rad/s"),
        "{e}"
    );
    let e = resonant.check("2.65 m").unwrap_err().message;
    assert!(e.contains("length"), "{e}");
    let e = airplane(Topic::Amplitude)
        .check("0.354 s")
        .unwrap_err()
        .message;
    assert!(e.contains("time") && e.contains("m, cm or mm"), "{e}");
    let e = airplane(Topic::QualityFactor)
        .check("1.5 m")
        .unwrap_err()
        .message;
    assert!(e.contains("pure number"), "{e}");
    let e = airplane(Topic::Phase).check("1.21 m").unwrap_err().message;
    assert!(e.contains("angle"), "{e}");
}

#[test]
fn near_misses_are_close_and_further_off_is_wrong() {
    let resonant = airplane(Topic::ResonantFrequency);
    let w_r = 7f64.sqrt();
    for (factor, verdict) in [
        (1.004, Verdict::Right),
        (0.994, Verdict::Close),
        (1.01, Verdict::Close),
        (0.981, Verdict::Close),
        (1.025, Verdict::Wrong),
        (0.97, Verdict::Wrong),
    ] {
        let typed = format!("{:.5}", w_r * factor);
        let m = mark(&resonant, &typed);
        assert_eq!(m.verdict, verdict, "{typed}: {}", m.feedback);
        if verdict == Verdict::Close {
            // Typed to six figures: never told to give three.
            assert!(
                m.feedback.contains("Close, but not right")
                    && !m.feedback.contains("give 3 significant figures"),
                "{}",
                m.feedback
            );
            assert!(!m.correct);
            // A close answer does not give the answer away.
            assert!(!m.feedback.contains("2.646"), "{}", m.feedback);
        }
    }
    // Rounded to two figures, the right answer is a rounding slip: close, give three.
    let m = mark(&resonant, "2.6");
    assert_eq!(m.verdict, Verdict::Close, "{}", m.feedback);
    assert!(
        m.feedback
            .contains("Close — check your rounding, give 3 significant figures"),
        "{}",
        m.feedback
    );
}

/// A first close answer is a rounding slip: not counted, and the next right answer is
/// still right first time. A second close answer counts as a wrong try.
#[test]
fn a_first_close_answer_is_not_counted_wrong() {
    use resonance::practice::{Outcome, PracticeSession};
    // Seed 1's single questions open on a period question: one number.
    let mut s = PracticeSession::new(1);
    s.set_question(resonance::practice::question_at(1, 0));
    let off = |q: &Question, f: f64| match &q.answer {
        Answer::Numbers(v) => v
            .iter()
            .enumerate()
            .map(|(i, x)| format!("{}", if i == 0 { x * f } else { *x }))
            .collect::<Vec<_>>()
            .join(", "),
        _ => panic!("seed 1 starts with a numeric question"),
    };
    let q = s.current().clone();
    match s.submit(&off(&q, 1.01)) {
        Outcome::Close { counted, feedback } => {
            assert!(!counted, "{feedback}");
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(s.score().attempted, 0);
    assert_eq!(s.tries(), 0);
    assert!(matches!(
        s.submit(&off(&q, 1.0)),
        Outcome::Correct {
            first_try: true,
            ..
        }
    ));
    assert_eq!(s.score().right_first_time, 1);

    s.next_question();
    s.set_question(resonance::practice::question_at(1, 1));
    let q = s.current().clone();
    if matches!(q.answer, Answer::Numbers(_)) {
        assert!(matches!(
            s.submit(&off(&q, 1.01)),
            Outcome::Close { counted: false, .. }
        ));
        assert!(matches!(
            s.submit(&off(&q, 1.012)),
            Outcome::Close { counted: true, .. }
        ));
        assert_eq!(s.tries(), 1);
        assert!(matches!(
            s.submit(&off(&q, 1.0)),
            Outcome::Correct {
                first_try: false,
                ..
            }
        ));
        assert_eq!(s.score().right_first_time, 1);
    }
}

/// The title of the lesson a misconception points to, read from the lesson files: its
/// own topic's, or for a slip any topic can show (a sign, a square) the question's.
fn lesson_title(q: &Question, m: Misconception) -> String {
    let id = match m {
        Misconception::Sign | Misconception::Squared => q.topic.lesson_id(),
        _ => m.topic().lesson_id(),
    };
    resonance::lessons::builtin()
        .unwrap()
        .into_iter()
        .find(|l| l.id == id)
        .map(|l| l.title)
        .unwrap()
}

fn assert_named(q: &Question, typed: &str, want: Misconception) {
    let m = mark(q, typed);
    assert_eq!(m.verdict, Verdict::Wrong, "{typed}: {}", m.feedback);
    assert_eq!(
        m.misconception,
        Some(want),
        "{typed} for {}: {}\n{}",
        q.answer_text(),
        m.feedback,
        q.prompt
    );
    let title = lesson_title(q, want);
    assert!(m.feedback.contains(&title), "{}: no '{title}'", m.feedback);
}

/// The question-specific mistakes come from the generator's traps: a trap that carries a
/// misconception names it, with its explanation and lesson.
#[test]
fn a_tagged_trap_names_its_misconception_and_lesson() {
    let w = Params::airplane_w();
    // Written from m, b, k directly.
    let (m, b, k) = (w.mass, w.damping, w.stiffness);
    let w0 = (k / m).sqrt();
    let p = b / (2.0 * m);
    let wd = (w0 * w0 - p * p).sqrt();
    let wr = (w0 * w0 - 2.0 * p * p).sqrt();
    let wd_b_over_m = (w0 * w0 - (b / m).powi(2)).sqrt();
    let modulus = ((k - m * w.omega.powi(2)).powi(2) + (b * w.omega).powi(2)).sqrt();
    let a_without_mass = w.force / (modulus / m);
    let tagged = |topic: Topic, value: f64, why: &str, mc: Misconception| {
        let mut q = build(topic, &w);
        q.traps = vec![Trap {
            answer: Answer::Numbers(vec![value]),
            explanation: why.to_string(),
            misconception: Some(mc),
        }];
        q
    };
    use Misconception as M;
    for (topic, value, mc) in [
        (Topic::ResonantFrequency, w0, M::NaturalForResonant),
        (Topic::ResonantFrequency, wd, M::DampedForResonant),
        (Topic::DampedFrequency, w0, M::NaturalForDamped),
        (Topic::NaturalFrequency, wr, M::ResonantForNatural),
        (Topic::DampedFrequency, wd_b_over_m, M::BOverMForP),
        (Topic::Amplitude, a_without_mass, M::ForgotMass),
    ] {
        let q = tagged(topic, value, "The trap's own words.", mc);
        assert_named(&q, &format!("{value:.4}"), mc);
        let fb = mark(&q, &format!("{value:.4}")).feedback;
        assert!(fb.contains("The trap's own words."), "{fb}");
    }
}

/// Questions of `topic` from many seeds.
fn many(topic: Topic) -> Vec<Question> {
    (0..80)
        .map(|i| question_on(topic, &mut Rng::for_item(0x5EED, i)))
        .collect()
}

fn near(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-12)
}

/// φ = arg(k − mω² + i·bω) and the arctan of the same ratio, from m, b, k, ω directly.
fn phase_parts(p: &Params) -> (f64, f64) {
    let re = p.stiffness - p.mass * p.omega * p.omega;
    let im = p.damping * p.omega;
    (im.atan2(re), (im / re).atan())
}

/// The mistakes found from the expected answer alone, each from generated questions and a
/// wrong answer worked out here the way a student would slip.
#[test]
fn every_generic_misconception_is_named_for_a_wrong_answer_of_its_kind() {
    use Misconception as M;
    let mut seen = std::collections::BTreeMap::<&str, usize>::new();
    let mut check = |q: &Question, wrong: String, want: M| {
        assert_named(q, &wrong, want);
        *seen.entry(want.id()).or_default() += 1;
    };
    for q in many(Topic::NaturalFrequency) {
        let w0 = (q.params.stiffness / q.params.mass).sqrt();
        check(&q, format!("{}", -w0), M::Sign);
        let wd = (w0 * w0 - (q.params.damping / (2.0 * q.params.mass)).powi(2)).sqrt();
        // f = ω/2π for ω (unless that happens to be ω_d, another trap).
        let f = w0 / (2.0 * std::f64::consts::PI);
        if !near(f, wd, 0.02) {
            check(&q, format!("{f}"), M::Hertz);
        }
        if (w0 - 1.0).abs() > 0.05 {
            check(&q, format!("{}", w0 * w0), M::Squared);
        }
    }
    for q in many(Topic::Phase) {
        let (phi, naive) = phase_parts(&q.params);
        if q.params.damping == 0.0 {
            continue;
        }
        // 69.3 typed for 69.3°.
        check(&q, format!("{}", phi.to_degrees()), M::DegreesRadians);
        // 1.21 marked as degrees.
        check(&q, format!("{}deg", phi), M::DegreesRadians);
        if naive < 0.0 {
            check(&q, format!("{naive}"), M::ArctanQuadrant);
        }
        if (phi - std::f64::consts::FRAC_PI_2).abs() > 0.05 {
            check(&q, format!("{}", -phi), M::PhaseLead);
        }
    }
    for q in many(Topic::Roots) {
        let p = q.params.damping / (2.0 * q.params.mass);
        if p == 0.0 {
            continue;
        }
        let Answer::Numbers(v) = &q.answer else {
            panic!()
        };
        // +p in place of −p.
        let wrong = format!("{}{:+}i, {}{:+}i", -v[0], v[1], -v[2], v[3]);
        check(&q, wrong, M::Sign);
    }
    for q in many(Topic::Constants) {
        let Answer::Numbers(v) = &q.answer else {
            panic!()
        };
        let (c1, c2) = (v[0], v[1]);
        let scale = c1.abs().max(c2.abs());
        // Swapped constants are named whether the marker finds them itself or the question
        // carries them as a trap (which must then be tagged so).
        // Named only where it is the one reading: not where the constants of x_c alone
        // (another slip) happen to be the same two numbers swapped.
        let another = q.traps.iter().any(|t| {
            t.misconception != Some(M::SwappedConstants)
                && matches!(&t.answer, Answer::Numbers(w)
                    if (w[0] - c2).abs() <= 0.005 * scale && (w[1] - c1).abs() <= 0.005 * scale)
        });
        if (c1 - c2).abs() > 0.05 * scale && (c1 + c2).abs() > 0.05 * scale && !another {
            check(&q, format!("{c2}, {c1}"), M::SwappedConstants);
        }
    }
    for id in [
        "sign",
        "hertz",
        "squared",
        "degrees_radians",
        "arctan_quadrant",
        "phase_lead",
        "swapped_constants",
    ] {
        assert!(seen.get(id).copied().unwrap_or(0) >= 5, "{id}: {seen:?}");
    }
}

// ---- Functions of t, marked on samples.

/// Airplane W's steady state from m, b, k, F0, ω: x_p = A cos(ωt − φ).
fn airplane_xp() -> (f64, f64, f64) {
    let p = Params::airplane_w();
    let re = p.stiffness - p.mass * p.omega * p.omega;
    let im = p.damping * p.omega;
    (p.force / re.hypot(im), p.omega, im.atan2(re))
}

/// A question whose answer is a function of t, sampled over two drive periods (and the
/// transient), with `basis` the functions its free constants multiply.
fn function_question(
    text: &str,
    f: impl Fn(f64) -> f64,
    basis: &[&dyn Fn(f64) -> f64],
) -> Question {
    let (_, w, _) = airplane_xp();
    let end = 2.0 * 2.0 * std::f64::consts::PI / w;
    let times: Vec<f64> = (0..=60).map(|i| end * i as f64 / 60.0).collect();
    let mut q = airplane(Topic::SteadyState);
    q.answer = Answer::Expression(ExpressionAnswer {
        text: text.to_string(),
        values: times.iter().map(|&t| f(t)).collect(),
        basis: basis
            .iter()
            .map(|b| times.iter().map(|&t| b(t)).collect())
            .collect(),
        times,
    });
    q.traps.clear();
    q
}

#[test]
fn a_particular_solution_is_right_in_every_equivalent_form() {
    let (a, w, phi) = airplane_xp();
    let q = function_question(
        "0.3536·cos(2.646t − 1.209)",
        |t| a * (w * t - phi).cos(),
        &[],
    );
    let (c, s) = (a * phi.cos(), a * phi.sin());
    let theta = std::f64::consts::FRAC_PI_2 - phi;
    for typed in [
        "0.3536·cos(2.646t − 1.209)".to_string(),
        "0.354cos(2.65t - 1.21)".to_string(),
        format!("{c:.3} cos(2.646t) + {s:.3} sin(2.646t)"),
        format!("{s:.4}sin(2.646 t) + {c:.4}cos(2.646 t)"),
        format!("{a:.3} sin(2.646t + {theta:.3})"),
        format!("x_p(t) = 1/sqrt(8) cos(sqrt(7) t - {phi:.4})"),
        "35.36 cos(2.646t - 1.209) cm".to_string(),
    ] {
        let m = assert_right(&q, &typed);
        assert!(m.feedback.starts_with("Read as x(t) = "), "{}", m.feedback);
    }
    // The echo is the expression as read, written back.
    let m = mark(&q, "0.354cos(2.65t - 1.21)");
    assert_eq!(m.read_as, "0.354cos(2.65t − 1.21)");
    for (typed, verdict) in [
        ("0.36cos(2.646t - 1.209)", Verdict::Close),
        ("0.37cos(2.646t - 1.209)", Verdict::Wrong),
        ("0.3536cos(2.75t - 1.209)", Verdict::Wrong),
        ("0.3536cos(2.646t - 1.3)", Verdict::Wrong),
        ("0.3536cos(2.646t + 1.209)", Verdict::Wrong),
        ("0.3536sin(2.646t - 1.209)", Verdict::Wrong),
        ("0.3536cos(2.828t - 1.209)", Verdict::Wrong),
    ] {
        assert_eq!(
            mark(&q, typed).verdict,
            verdict,
            "{typed}: {}",
            mark(&q, typed).feedback
        );
    }
    let m = mark(&q, "-0.3536cos(2.646t - 1.209)");
    assert_eq!(m.misconception, Some(Misconception::Sign), "{}", m.feedback);
    // A trap that is a function of t names its mistake: the lead for the lag.
    let mut with_trap = q.clone();
    let Answer::Expression(e) = &q.answer else {
        panic!()
    };
    with_trap.traps = vec![Trap {
        answer: Answer::Expression(ExpressionAnswer {
            text: "0.3536·cos(2.646t + 1.209)".to_string(),
            values: e.times.iter().map(|&t| a * (w * t + phi).cos()).collect(),
            basis: Vec::new(),
            times: e.times.clone(),
        }),
        explanation: "That leads the drive.".to_string(),
        misconception: Some(Misconception::PhaseLead),
    }];
    assert_named(
        &with_trap,
        "0.354cos(2.65t + 1.21)",
        Misconception::PhaseLead,
    );
    assert_right(&with_trap, "0.354cos(2.65t - 1.21)");
    // No free constants in a particular solution: said, not counted.
    let e = q
        .check("A cos(2.646t) + B sin(2.646t)")
        .unwrap_err()
        .message;
    assert!(e.contains("no free constants"), "{e}");
    // A word, or two values, is not a function of t.
    assert!(q.check("underdamped").is_err());
    assert!(q.check("0.35, 2.6").is_err());
}

#[test]
fn a_general_solution_is_right_with_any_names_for_its_constants() {
    let (a, w, phi) = airplane_xp();
    let wd = 8f64.sqrt();
    let e1 = move |t: f64| (-t).exp() * (wd * t).cos();
    let e2 = move |t: f64| (-t).exp() * (wd * t).sin();
    let q = function_question(
        "e^(−t)(A cos(2.828t) + B sin(2.828t)) + 0.3536·cos(2.646t − 1.209)",
        |t| a * (w * t - phi).cos(),
        &[&e1, &e2],
    );
    let (c, s) = (a * phi.cos(), a * phi.sin());
    for typed in [
        "e^(-t)(A cos(2.83t) + B sin(2.83t)) + 0.354cos(2.65t - 1.21)".to_string(),
        format!(
            "c1 e^(-t) cos(2.828t) + c2 e^(-t) sin(2.828t) + {c:.4} cos(2.646t) + {s:.4} sin(2.646t)"
        ),
        "e^(-t)(B sin(sqrt 8 t) + A cos(sqrt(8) t)) + 0.3536cos(2.646t - 1.209)".to_string(),
        // One member of the family written in: still the same family.
        "e^(-t)((A + 0.2) cos(2.828t) + B sin(2.828t)) + 0.3536cos(2.646t - 1.209)".to_string(),
        "exp(-t)(C1 cos(2.828t) + C2 sin(2.828t)) + 0.3536cos(2.646t - 1.209)".to_string(),
    ] {
        assert_right(&q, &typed);
    }
    let m = mark(&q, "A e^(-t) cos(2.828t) + 0.3536cos(2.646t - 1.209)");
    assert_eq!(m.verdict, Verdict::Wrong);
    assert!(m.feedback.contains("2 free constants"), "{}", m.feedback);
    // x_p alone: the transient dropped, and named.
    let m = mark(&q, "0.3536cos(2.646t - 1.209)");
    assert_eq!(m.verdict, Verdict::Wrong);
    assert_eq!(
        m.misconception,
        Some(resonance::practice::Misconception::TransientDropped),
        "{}",
        m.feedback
    );
    for wrong in [
        "e^(-2t)(A cos(2.83t) + B sin(2.83t)) + 0.354cos(2.65t - 1.21)",
        "e^(-t)(A cos(3t) + B sin(3t)) + 0.354cos(2.65t - 1.21)",
        "e^(-t)(A cos(2.83t) + B sin(2.83t)) + 0.5cos(2.65t - 1.21)",
    ] {
        assert_eq!(mark(&q, wrong).verdict, Verdict::Wrong, "{wrong}");
    }
    // A constant inside cos is an amplitude–phase form: the same family.
    assert_right(&q, "A e^(-t) cos(2.83t + B) + 0.354cos(2.65t - 1.21)");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    /// Whatever the generator prints as the answer is marked right, for every topic.
    #[test]
    fn the_printed_answer_is_marked_right(topic in 0..Topic::SINGLE.len(), i in 0u64..100_000) {
        let t = Topic::SINGLE[topic];
        let q = question_on(t, &mut Rng::for_item(0xA5_5E55, i));
        let text = q.answer_text();
        match q.check(&text) {
            Ok(m) => prop_assert!(m.verdict == Verdict::Right, "{}: {text:?} marked {:?}: {}", t.id(), m.verdict, m.feedback),
            Err(e) => prop_assert!(false, "{}: {text:?} refused: {e}", t.id()),
        }
    }

    #[test]
    fn no_function_of_t_makes_the_parser_panic(
        s in "[0-9 .+\\-*/^()etABcsinoqrpx=,±√t12]{0,80}"
    ) {
        if let Ok(Reading::Function(f)) = read(&s, Form::Function) {
            let c = vec![0.5; f.constants.len()];
            let _ = f.at(1.3, &c);
            let _ = f.text();
        }
    }

    #[test]
    fn marking_a_function_never_panics(s in "\\PC{0,50}") {
        let (a, w, phi) = airplane_xp();
        let q = function_question("x", |t| a * (w * t - phi).cos(), &[]);
        let _ = q.check(&s);
    }
}

/// Every example the README gives of the answer box's forms reads.
#[test]
fn the_readme_examples_read() {
    for s in [
        "2.6458",
        "sqrt(7)",
        "√7",
        "1/sqrt(8)",
        "pi/2",
        "2pi",
        "3e-2",
        "atan2(2, -2)",
        "-1 + 2.83i, -1 - 2.83i",
        "-1 ± 2.83i",
        "-1 +- sqrt(-8)",
        "(-4 ± sqrt(16-144))/4",
        "2.65 rad/s",
        "2.65 s^-1",
        "2.65/s",
        "0.354 m",
        "35.4 cm",
        "354 mm",
        "69.3deg",
        "69.3°",
        "1.21 rad",
        "540 kg/s",
        "540 N s/m",
        "0.5 J",
        "2 W",
        "0.42 Hz",
        "c1 = 0.1128, c2 = -1.58",
        "c1=-0.5 c2=-0.125",
        "-0.125 -0.354",
        "0.354 m 2.65 rad/s",
        "underdamped",
        "under",
        "crit",
        "light damping",
        "heavy damping",
        "critical damping",
        "light",
        "heavy",
        "none",
        "2.65 rad/sec",
        "2.65 radians per second",
        "0.354 metres",
        "3.34 sec",
        "3.34 seconds",
        "69.3º",
        "69.3 degrees",
        "900 kilograms",
        "8100 newtons per metre",
        "0.5 joules",
        "75 watts",
        "no damping",
        "simple harmonic motion",
        "underdamped, since b^2 < 4mk",
        "underdamped because the roots are complex",
        "b² = 3.24e6 < 4mk = 2.92e7, so underdamped",
        "none (it does not oscillate)",
        "none, since ζ > 1/sqrt(2)",
    ] {
        assert!(
            read(s, Form::Values).is_ok(),
            "{s}: {:?}",
            read(s, Form::Values)
        );
    }
    for s in ["3,600 kg/s", "3 600 kg/s"] {
        assert!(
            matches!(resonance::practice::answer::read_grouped(s, Form::Values), Some((Reading::Values(v), _)) if v.len() == 1),
            "{s}"
        );
    }
    for (s, n) in [
        ("c1=-0.5 c2=-0.125", 2),
        ("-0.125 -0.354", 2),
        ("2 - 1", 1),
        ("(-4 ± sqrt(16-144))/4", 2),
    ] {
        let Ok(Typed::Values(v)) = parse(s) else {
            panic!("{s}")
        };
        assert_eq!(v.len(), n, "{s}: {v:?}");
    }
    for s in [
        "0.354cos(2.65t - 1.21)",
        "2sin t − cos t",
        "13 sin(t − 0.395)",
        "t sin(3t)/6",
        "e^(-t)(A cos(2.83t) + B sin(2.83t)) + 0.354cos(2.65t - 1.21)",
        "Re((0.125 − 0.331i) e^(2.65it))",
        "R e^(−t) cos(2.83t − δ) + 0.354cos(2.65t - 1.21)",
        "A e^((−1 + 2.83i)t) + B e^((−1 − 2.83i)t) + 0.354cos(2.65t - 1.21)",
    ] {
        assert!(
            matches!(read(s, Form::Function), Ok(Reading::Function(_))),
            "{s}"
        );
    }
}

/// A student who works the constants exactly from the numbers the question prints (x_p
/// and the basis to 4 figures) is right, however much the rounding moves small constants.
#[test]
fn constants_worked_from_the_printed_numbers_are_right() {
    use resonance::model::Complementary;
    let four = |x: f64| resonance::format::num(x).parse::<f64>().unwrap();
    let mut moved = 0;
    for i in 0..1500 {
        let q = question_on(Topic::Constants, &mut Rng::for_item(0xC0DE, i));
        let a = q.analysis();
        // x_p as the question writes it, read back and differentiated numerically.
        let xp_text = resonance::describe::particular(&a);
        let Ok(Reading::Function(xp)) = read(&xp_text, Form::Function) else {
            panic!("{xp_text}")
        };
        let h = 1e-6;
        let x0 = xp.at(0.0, &[]).unwrap();
        let v0 = (xp.at(h, &[]).unwrap() - xp.at(-h, &[]).unwrap()) / (2.0 * h);
        let (y0, y1) = (q.params.x0 - x0, q.params.v0 - v0);
        let (c1, c2) = match a.complementary {
            Complementary::Underdamped { p, omega_d } => (y0, (y1 + four(p) * y0) / four(omega_d)),
            Complementary::Critical { p } => (y0, y1 + four(p) * y0),
            Complementary::Overdamped { r1, r2 } => {
                let (r1, r2) = (four(r1), four(r2));
                let c2 = (y1 - r1 * y0) / (r2 - r1);
                (y0 - c2, c2)
            }
            Complementary::Undamped { omega0 } => (y0, y1 / four(omega0)),
            Complementary::FreeMass => (y0, y1),
        };
        let Answer::Numbers(exact) = &q.answer else {
            panic!()
        };
        let scale = 0.1 * exact[0].abs().max(exact[1].abs());
        if (c1 - exact[0]).abs() > 0.005 * exact[0].abs().max(scale)
            || (c2 - exact[1]).abs() > 0.005 * exact[1].abs().max(scale)
        {
            moved += 1;
        }
        let m = mark(&q, &format!("{c1}, {c2}"));
        assert_eq!(
            m.verdict,
            Verdict::Right,
            "{}\nworked from x_p = {xp_text}: {c1}, {c2} for {}: {}",
            q.prompt,
            q.answer_text(),
            m.feedback
        );
    }
    // The rounding does move some answers out of the plain tolerance.
    assert!(moved > 10, "{moved}");
}

/// A number with a unit for a damping case is not read as a slip of units: the student
/// is told the answer is one of the case words.
#[test]
fn a_number_for_a_damping_case_asks_for_the_case_words() {
    let q = resonance::practice::build(Topic::DampingCase, &resonance::model::Params::airplane_w());
    for typed in ["2.65 rad/s", "3"] {
        let e = q.check(typed).unwrap_err();
        assert!(
            e.message.contains("underdamped") && !e.message.contains("unit"),
            "{typed}: {}",
            e.message
        );
    }
}
