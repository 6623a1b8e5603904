//! A range typed as a student writes one (`0 < b < 3600`, `b in [0, 3600)`, `0 to 3600`,
//! `b less than 3600` …) for the range of b in which the wing oscillates: read, and
//! marked by its ends against a critical b found here by a search for where the
//! auxiliary equation's discriminant changes sign, not by the template's formula.

use resonance::practice::exam::ExamRound;
use resonance::practice::{Item, Rng, StructuredQuestion, Topic, structured_on};
use std::time::{Duration, Instant};

/// Generated damping-design questions on their own wings.
fn designs() -> Vec<StructuredQuestion> {
    (0..10)
        .map(|i| {
            structured_on(Topic::PaperDampingDesign, &mut Rng::for_item(0xB0B, i))
                .expect("a damping-design question")
        })
        .collect()
}

/// The b at which m r² + b r + k = 0 stops having complex roots: bisection on the sign of
/// its discriminant b² − 4mk between b = 0 (complex roots) and a b large enough for real
/// ones.
fn critical_by_search(q: &StructuredQuestion) -> f64 {
    let (m, k) = (q.params.mass, q.params.stiffness);
    let disc = |b: f64| b * b - 4.0 * m * k;
    let (mut lo, mut hi) = (0.0, 1.0);
    while disc(hi) < 0.0 {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if disc(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The part that asks for the range, and its index.
fn range_part(q: &StructuredQuestion) -> usize {
    q.parts
        .iter()
        .position(|p| p.prompt.contains("range of values of b"))
        .expect("a range part")
}

/// Part (c)'s marks and misconception for `answer`, the other parts blank.
fn marks_for(q: &StructuredQuestion, answer: &str) -> (u32, Option<String>, String) {
    let i = range_part(q);
    let mut answers: Vec<Option<&str>> = vec![None; q.parts.len()];
    answers[i] = Some(answer);
    let m = q.mark(&answers);
    let p = &m.parts[i];
    (
        p.awarded,
        p.misconception.map(|mc| mc.id().to_string()),
        format!("{} — {}", p.codes_line(), p.feedback),
    )
}

/// Every form of the range, with the critical b searched for, gets what an examiner
/// following the scheme (B1 the lower end 0, B1 the upper end b_c) gives: both ends in
/// any notation 2; b ≤ b_c as well as b < b_c (a lenient scheme, said in the feedback);
/// the upper end alone 1; the other side of the boundary nothing, named.
#[test]
fn every_way_of_writing_the_range_is_read_and_marked_by_its_ends() {
    for q in designs() {
        let c = critical_by_search(&q);
        let c6 = format!("{:.6}", c);
        let cases: Vec<(String, u32, Option<&str>)> = vec![
            (format!("0 < b < {c6}"), 2, None),
            (format!("0 <= b < {c6}"), 2, None),
            (format!("0 ≤ b < {c6}"), 2, None),
            (format!("0 ≤ b < {c6} kg/s"), 2, None),
            (format!("{c6} > b ≥ 0"), 2, None),
            (format!("b in [0, {c6})"), 2, None),
            (format!("b ∈ [0, {c6})"), 2, None),
            (format!("[0, {c6})"), 2, None),
            (format!("0 to {c6}"), 2, None),
            (format!("0 ≤ b ≤ {c6}"), 2, None),
            (format!("b < {c6}"), 1, None),
            (format!("b less than {c6}"), 1, None),
            (format!("b > {c6}"), 0, Some("range_reversed")),
            (format!("b ≥ {c6}"), 0, Some("range_reversed")),
            // √(mk), from b/m = ω0: named.
            (format!("b < {:.6}", c / 2.0), 0, Some("b_over_m_for_p")),
            // 2% past the critical b: the lower end only.
            (format!("0 ≤ b < {:.6}", c * 1.02), 1, None),
        ];
        for (answer, want, named) in cases {
            let (got, mc, sheet) = marks_for(&q, &answer);
            assert_eq!(got, want, "{answer} (b_c = {c}): {sheet}");
            assert_eq!(mc.as_deref(), named, "{answer}: {sheet}");
        }
        let (_, _, sheet) = marks_for(&q, &format!("0 ≤ b ≤ {c6}"));
        assert!(sheet.contains("either is marked right"), "{sheet}");
        let (_, _, sheet) = marks_for(&q, &format!("b < {c6}"));
        assert!(sheet.contains("Withheld B1"), "{sheet}");
    }
}

/// A range of another quantity, an end in the wrong unit, and a broken range are refused
/// as unreadable, each naming what was wrong; not counted.
#[test]
fn a_range_that_cannot_be_marked_says_why() {
    let q = &designs()[0];
    let i = range_part(q);
    let c = critical_by_search(q);
    for (answer, says) in [
        (format!("0 < k < {c:.1}"), "asks about b, not k"),
        (format!("0 < b < {c:.1} Hz"), "Hz"),
        (format!("0 < b > {c:.1}"), "point different ways"),
        ("0 < b < lots".to_string(), "lots"),
    ] {
        let e = q.read_part(i, &answer).expect_err(&answer);
        assert!(e.message.contains(says), "{answer}: {}", e.message);
        assert!(!q.readable(i, &answer) || says == "Hz", "{answer}");
        let (got, _, sheet) = marks_for(q, &answer);
        assert_eq!(got, 0, "{answer}: {sheet}");
        assert!(sheet.contains("Can't read that"), "{answer}: {sheet}");
    }
}

/// A critical b that is wrong in (b) and carried into the range is followed through:
/// B1 B1ft, as with the two numbers.
#[test]
fn a_range_follows_through_from_the_student_s_own_critical_b() {
    for q in designs().iter().take(4) {
        let i = range_part(q);
        let c = critical_by_search(q);
        // b/m = ω0 for critical: b = √(mk), half the critical b.
        let slip = format!("{:.6}", c / 2.0);
        let mut answers: Vec<Option<&str>> = vec![None; q.parts.len()];
        answers[i - 1] = Some(&slip);
        let range = format!("0 ≤ b < {slip}");
        answers[i] = Some(&range);
        let m = q.mark(&answers);
        assert_eq!(
            m.parts[i].codes_line(),
            "B1 B1ft",
            "{}",
            m.parts[i].feedback
        );
        assert!(m.parts[i].ft, "{}", m.parts[i].feedback);
    }
}

/// In an exam round a range is taken as an answer (not refused as unreadable) and
/// marked with the round.
#[test]
fn an_exam_round_takes_a_range_for_the_part() {
    let q = designs().remove(1);
    let i = range_part(&q);
    let c = critical_by_search(&q);
    let now = Instant::now();
    let mut round = ExamRound::from_items(
        1,
        vec![Item::Structured(q.clone())],
        Some(Duration::from_secs(600)),
        now,
    )
    .unwrap();
    round.select_part(i);
    round
        .answer(&format!("b in [0, {c:.2})"), now)
        .expect("a range is an answer");
    let result = round.finish(now).clone();
    let parts = result.marks[0].parts.as_ref().unwrap();
    assert_eq!(parts.parts[i].awarded, 2, "{}", parts.parts[i].feedback);
}

/// What a parameter-range question asks about: the quantity (`b`, `k` or `m`) and the
/// property, read from its prompt.
fn asked(q: &resonance::practice::Question) -> (&'static str, &'static str) {
    let quantity = if q.prompt.contains("b (kg/s)") {
        "b"
    } else if q.prompt.contains("k (N/m)") {
        "k"
    } else {
        assert!(q.prompt.contains("m (kg)"), "{}", q.prompt);
        "m"
    };
    let property = if q.prompt.contains("resonant peak") {
        "peak"
    } else if q.prompt.contains("never passes") {
        "never passes"
    } else {
        assert!(q.prompt.contains("oscillates"), "{}", q.prompt);
        "oscillates"
    };
    (quantity, property)
}

/// Whether the wing (m, b, k) has `property`: it oscillates when m r² + b r + k = 0 has
/// complex roots; a release from rest never passes equilibrium when they are real; it has
/// a resonant peak when its steady amplitude somewhere above ω = 0 exceeds A(0), looked
/// for on a fine grid of ω.
fn has(property: &str, m: f64, b: f64, k: f64) -> bool {
    let complex = b * b - 4.0 * m * k < 0.0;
    match property {
        "oscillates" => complex,
        "never passes" => !complex,
        _ => {
            let amp = |w: f64| 1.0 / ((k - m * w * w).powi(2) + (b * w).powi(2)).sqrt();
            let w0 = (k / m).sqrt();
            (1..4000).any(|i| amp(w0 * i as f64 / 2000.0) > amp(0.0) * (1.0 + 1e-9))
        }
    }
}

/// The boundary of `property` in the quantity asked about, the others the wing's: a
/// bisection between a value on each side, and the side on which the property holds
/// (true: below the boundary).
fn boundary_by_search(q: &resonance::practice::Question) -> (f64, bool) {
    let (quantity, property) = asked(q);
    let p = &q.params;
    let with = |x: f64| match quantity {
        "b" => has(property, p.mass, x, p.stiffness),
        "k" => has(property, p.mass, p.damping, x),
        _ => has(property, x, p.damping, p.stiffness),
    };
    let here = match quantity {
        "b" => p.damping,
        "k" => p.stiffness,
        _ => p.mass,
    };
    let (mut lo, mut hi) = (here / 8.0, here * 8.0);
    let below = with(lo);
    assert_ne!(below, with(hi), "{property} changes between {lo} and {hi}");
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if with(mid) == below {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    (0.5 * (lo + hi), below)
}

/// A parameter-range question answered with the range it bounds, on the side the property
/// holds (found by the search), is right; the other side is the named mistake; the
/// boundary alone still counts; and an exam round takes the range.
#[test]
fn a_parameter_range_question_takes_the_range_and_names_the_wrong_side() {
    use resonance::practice::{Verdict, question_on};
    let mut seen = std::collections::BTreeSet::new();
    for i in 0..120 {
        let q = question_on(Topic::ParameterRange, &mut Rng::for_item(0xAB, i));
        let (quantity, property) = asked(&q);
        seen.insert((quantity, property));
        let (x, below) = boundary_by_search(&q);
        let x6 = format!("{x:.6}");
        let (right, wrong) = if below {
            (format!("{quantity} < {x6}"), format!("{quantity} > {x6}"))
        } else {
            (format!("{quantity} ≥ {x6}"), format!("{quantity} ≤ {x6}"))
        };
        for answer in [
            right.clone(),
            x6.clone(),
            format!("{quantity} in [{x6}, ∞)"),
        ]
        .into_iter()
        .filter(|a| !below || !a.contains("∞"))
        {
            let m = q.check(&answer).unwrap_or_else(|e| panic!("{answer}: {e}"));
            assert_eq!(
                m.verdict,
                Verdict::Right,
                "{answer}: {}\n{}",
                m.feedback,
                q.prompt
            );
        }
        let m = q.check(&wrong).unwrap();
        assert_eq!(m.verdict, Verdict::Wrong, "{wrong}: {}", m.feedback);
        assert_eq!(
            m.misconception.map(|mc| mc.id()),
            Some("range_reversed"),
            "{wrong}: {}",
            m.feedback
        );
        let now = Instant::now();
        let mut round = ExamRound::from_questions(1, vec![q.clone()], None, now).unwrap();
        round.answer(&right, now).expect("a range is an answer");
        assert!(round.finish(now).marks[0].correct, "{right}");
    }
    // Every quantity and every property came up.
    assert_eq!(seen.len(), 9, "{seen:?}");
}
