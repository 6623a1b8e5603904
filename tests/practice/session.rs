//! The practice session and the exam round, as the Practice screen will drive them.

use resonance::model::Params;
use resonance::practice::exam::ExamKind;
use resonance::practice::{
    ExamRefusal, ExamRound, Item, Outcome, PracticeSession, Question, Records, Topic, TopicRecord,
    build, items, question_at,
};
use std::time::{Duration, Instant};

/// What a student types to get `q` right.
fn right_answer(q: &Question) -> String {
    use resonance::practice::Answer;
    let f = |x: f64| resonance::format::sig(x, 6);
    match &q.answer {
        Answer::Category(c) => c.label().to_string(),
        Answer::Expression(e) => e.text.clone(),
        Answer::Numbers(v) if q.topic == Topic::Roots => {
            format!("{} + {}i, {} + {}i", f(v[0]), f(v[1]), f(v[2]), f(v[3]))
        }
        Answer::Numbers(v) => v.iter().map(|&x| f(x)).collect::<Vec<_>>().join(", "),
    }
}

/// Something of the right form that is wrong.
fn wrong_answer(q: &Question) -> String {
    use resonance::practice::{Answer, Category};
    match &q.answer {
        Answer::Category(Category::Overdamped) => "under".to_string(),
        Answer::Category(Category::None) => "1234".to_string(),
        Answer::Category(_) => "over".to_string(),
        Answer::Expression(_) => "1000 t".to_string(),
        Answer::Numbers(v) if q.topic == Topic::Roots => "1000, 2000".to_string(),
        Answer::Numbers(v) if q.topic == Topic::Phase => {
            let x = if v[0] > 1.5 { 0.1 } else { 3.0 };
            x.to_string()
        }
        Answer::Numbers(v) => v
            .iter()
            .map(|&x| (x * 2.0 + 1.0).to_string())
            .collect::<Vec<_>>()
            .join(", "),
    }
}

/// A session on the first seed from `seed` whose first two items are single questions
/// (the tests below answer one question, then move to the next).
fn single_session(seed: u64) -> PracticeSession {
    (seed..)
        .find(|&s| items(s, 2).iter().all(|i| matches!(i, Item::Single(_))))
        .map(PracticeSession::new)
        .unwrap()
}

#[test]
fn the_session_asks_the_same_questions_as_the_json_set() {
    let set = items(77, 12);
    let mut s = PracticeSession::new(77);
    assert_eq!(s.seed(), 77);
    for (i, item) in set.iter().enumerate() {
        assert_eq!(s.number(), i as u64 + 1);
        assert_eq!(s.item(), item);
        // The question answered now: the single one, or a question in parts' first part.
        let first = match item {
            Item::Single(q) => q,
            Item::Structured(st) => &st.parts[0].question,
        };
        assert_eq!(s.current(), first);
        s.next_question();
    }
    assert!(set.iter().any(|i| matches!(i, Item::Structured(_))));
    assert!(set.iter().any(|i| matches!(i, Item::Single(_))));
    assert_ne!(PracticeSession::new(78).item(), &set[0]);
}

#[test]
fn right_first_time_is_counted_once() {
    let mut s = single_session(1);
    let topic = s.current().topic;
    let answer = right_answer(s.current());
    match s.submit(&answer) {
        Outcome::Correct {
            first_try,
            feedback,
        } => {
            assert!(first_try);
            assert!(feedback.contains("Right:"), "{feedback}");
        }
        other => panic!("{answer}: {other:?}"),
    }
    assert!(s.is_finished());
    assert_eq!(s.solution(), Some(s.current().solution.as_str()));
    assert_eq!(s.submit(&answer), Outcome::Finished);
    assert_eq!(
        s.records().get(topic),
        TopicRecord {
            attempts: 1,
            right_first_time: 1,
            hints_used: 0,
            ..Default::default()
        }
    );
    assert_eq!(
        s.score().summary(),
        "1/1 right first time, 1 solved, 0 hints"
    );
}

#[test]
fn a_wrong_answer_then_a_right_one_is_not_right_first_time() {
    let mut s = single_session(2);
    s.set_question(question_at(2, 0));
    let topic = s.current().topic;
    assert_eq!(s.solution(), None);
    let wrong = wrong_answer(s.current());
    match s.submit(&wrong) {
        Outcome::Wrong { tries, feedback } => {
            assert_eq!(tries, 1);
            assert!(feedback.contains("Not right"), "{feedback}");
        }
        other => panic!("{wrong}: {other:?}"),
    }
    assert_eq!(s.solution(), None, "no solution until answered or revealed");
    let right = right_answer(s.current());
    assert!(matches!(
        s.submit(&right),
        Outcome::Correct {
            first_try: false,
            ..
        }
    ));
    let r = s.records().get(topic);
    assert_eq!((r.attempts, r.right_first_time), (1, 0));
    assert_eq!(s.score().solved, 1);
}

#[test]
fn unreadable_input_is_not_an_attempt() {
    let mut s = single_session(3);
    s.set_question(question_at(3, 0));
    let topic = s.current().topic;
    match s.submit("banana") {
        Outcome::Unreadable { message } => {
            assert!(message.contains("sqrt") || message.contains("wants"))
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(s.tries(), 0);
    assert!(s.records().get(topic).is_empty());
    // And the first real answer still counts as the first.
    let right = right_answer(s.current());
    assert!(matches!(
        s.submit(&right),
        Outcome::Correct {
            first_try: true,
            ..
        }
    ));
}

#[test]
fn hints_come_in_order_are_counted_and_run_out() {
    let mut s = single_session(4);
    let hints = s.current().hints.clone();
    assert!((1..=3).contains(&hints.len()));
    for (i, h) in hints.iter().enumerate() {
        assert_eq!(s.hints_left(), hints.len() - i);
        assert_eq!(s.hint(), Some(h.as_str()));
        assert_eq!(s.hints_shown(), &hints[..=i]);
    }
    assert_eq!(s.hint(), None);
    let topic = s.current().topic;
    assert_eq!(s.records().get(topic).hints_used, hints.len() as u32);
    assert_eq!(s.score().hints_used, hints.len() as u32);
}

#[test]
fn hints_carry_the_question_numbers() {
    // Airplane W: k/m = 8100/900 = 9.
    let q = build(Topic::NaturalFrequency, &Params::airplane_w());
    assert!(
        q.hints.iter().any(|h| h.contains("8100/900 = 9")),
        "{:?}",
        q.hints
    );
    let q = build(Topic::ResonantFrequency, &Params::airplane_w());
    assert!(
        q.hints.iter().any(|h| h.contains("9 − 2·1 = 7")),
        "{:?}",
        q.hints
    );
    assert!(q.solution.contains("2.646"), "{}", q.solution);
    let q = build(Topic::Constants, &Params::airplane_w());
    assert!(
        q.solution.contains("-0.125") && q.solution.contains("-0.3536"),
        "{}",
        q.solution
    );
}

#[test]
fn giving_up_shows_the_solution_and_counts_an_attempt() {
    let mut s = single_session(5);
    let topic = s.current().topic;
    let solution = s.current().solution.clone();
    assert_eq!(s.reveal(), solution);
    assert!(s.is_finished());
    assert_eq!(s.hint(), None);
    assert_eq!(s.records().get(topic).attempts, 1);
    assert_eq!(s.records().get(topic).right_first_time, 0);
    let before = s.current().clone();
    s.next_question();
    assert_ne!(s.current(), &before);
    assert!(!s.is_finished());
    assert_eq!(s.tries(), 0);
}

#[test]
fn unsaved_records_are_handed_over_once() {
    let mut s = single_session(6);
    let right = right_answer(s.current());
    s.submit(&right);
    let first = s.take_unsaved();
    assert!(!first.is_empty());
    assert!(s.take_unsaved().is_empty());
    assert_eq!(
        s.records().get(s.current().topic).attempts,
        1,
        "the session keeps its own"
    );
}

#[test]
fn the_weakest_topic_is_suggested_and_practised() {
    let mut history = Records::default();
    for t in Topic::ALL {
        *history.entry(t) = TopicRecord {
            attempts: 4,
            right_first_time: 4,
            hints_used: 0,
            ..Default::default()
        };
    }
    *history.entry(Topic::Phase) = TopicRecord {
        attempts: 4,
        right_first_time: 1,
        hints_used: 2,
        ..Default::default()
    };
    let mut s = single_session(7);
    assert_eq!(s.suggestion(&history), Topic::Phase);
    assert_eq!(s.next_on(Topic::Phase).topic, Topic::Phase);
    // An untried topic counts as half known, below a topic mostly right.
    let mut partial = history.clone();
    *partial.entry(Topic::Roots) = TopicRecord::default();
    *partial.entry(Topic::Phase) = TopicRecord {
        attempts: 4,
        right_first_time: 3,
        hints_used: 0,
        ..Default::default()
    };
    assert_eq!(partial.weakest(), Topic::Roots);
    // Hints count against a topic.
    let mut hinted = Records::default();
    for t in Topic::ALL {
        *hinted.entry(t) = TopicRecord {
            attempts: 2,
            right_first_time: 2,
            hints_used: 0,
            ..Default::default()
        };
    }
    hinted.entry(Topic::Amplitude).hints_used = 3;
    assert_eq!(hinted.weakest(), Topic::Amplitude);
}

#[test]
fn an_exam_round_is_marked_at_the_end() {
    let t0 = Instant::now();
    let mut exam = ExamRound::of_kind(14, 5, ExamKind::Short, Some(Duration::from_secs(600)), t0);
    assert_eq!(exam.len(), 5);
    let topics: Vec<Topic> = exam.items().iter().map(|q| q.topic()).collect();
    let mut distinct = topics.clone();
    distinct.sort();
    distinct.dedup();
    assert_eq!(distinct.len(), 5, "five different topics: {topics:?}");
    // Unreadable input is refused and not recorded.
    let e = exam.answer("banana", t0).unwrap_err();
    assert!(matches!(e, ExamRefusal::Unreadable(_)));
    assert_eq!(exam.answered(), 0);
    // Right, wrong, right, unanswered, right.
    for i in 0..5 {
        exam.go_to(i);
        let q = exam.current().clone();
        match i {
            1 => exam.answer(&wrong_answer(&q), t0).unwrap(),
            3 => {}
            _ => exam.answer(&right_answer(&q), t0).unwrap(),
        }
    }
    assert_eq!(exam.answered(), 4);
    assert!(exam.result().is_none(), "nothing is marked before the end");
    let result = exam.finish(t0 + Duration::from_secs(125)).clone();
    assert_eq!(result.right, 3);
    assert_eq!(result.total, 5);
    assert!(!result.timed_out);
    let correct: Vec<bool> = result.marks.iter().map(|m| m.correct).collect();
    assert_eq!(correct, [true, false, true, false, true]);
    assert_eq!(result.marks[3].feedback, "Not answered.");
    // Each short question is worth 2 marks (M1 A1).
    assert_eq!(result.summary(), "6/10 marks (60%) in 2:05");
    assert_eq!(exam.answer("1", t0), Err(ExamRefusal::Marked));
    let records = exam.take_unsaved();
    let total: u32 = records.all().iter().map(|(_, r)| r.attempts).sum();
    let right: u32 = records.all().iter().map(|(_, r)| r.right_first_time).sum();
    assert_eq!((total, right), (5, 3));
    assert!(exam.take_unsaved().is_empty());
}

#[test]
fn when_time_runs_out_answers_are_refused_and_the_round_is_marked() {
    let t0 = Instant::now();
    let mut exam = ExamRound::of_kind(12, 3, ExamKind::Short, Some(Duration::from_secs(60)), t0);
    let q = exam.current().clone();
    exam.answer(&right_answer(&q), t0 + Duration::from_secs(30))
        .unwrap();
    assert_eq!(
        exam.remaining(t0 + Duration::from_secs(45)),
        Some(Duration::from_secs(15))
    );
    exam.next_question();
    let q2 = exam.current().clone();
    let late = exam.answer(&right_answer(&q2), t0 + Duration::from_secs(61));
    assert_eq!(late, Err(ExamRefusal::TimeUp));
    let result = exam.result().expect("marked when time ran out");
    assert!(result.timed_out);
    assert_eq!(result.right, 1);
    assert_eq!(result.elapsed, Duration::from_secs(60));
    assert!(result.summary().contains("time ran out"));
}

// ---- Interleaved rounds, right after hints, and the review schedule ----

use chrono::TimeZone;
use resonance::practice::ProgressStore;
use resonance::practice::records::schedule::{self, Grade};

#[test]
fn an_exam_round_never_asks_two_of_one_topic_in_a_row() {
    for seed in 0..60u64 {
        let topics = resonance::practice::exam::topics(seed, 3 * Topic::ALL.len() + 1);
        for pair in topics.windows(2) {
            assert_ne!(pair[0], pair[1], "seed {seed}: {topics:?}");
        }
        // Each run through covers every topic once.
        let mut first: Vec<Topic> = topics[..Topic::ALL.len()].to_vec();
        first.sort();
        first.dedup();
        assert_eq!(first.len(), Topic::ALL.len());
    }
    for kind in ExamKind::ALL {
        let round = ExamRound::of_kind(3, 12, kind, None, Instant::now());
        for pair in round.items().windows(2) {
            assert_ne!(pair[0].topic(), pair[1].topic(), "{kind:?}");
        }
    }
}

#[test]
fn right_after_a_hint_is_right_but_not_right_first_time() {
    let mut s = single_session(5);
    s.hint();
    let q = s.current().clone();
    assert!(matches!(
        s.submit(&right_answer(&q)),
        Outcome::Correct { .. }
    ));
    assert_eq!(s.score().right_first_time, 0);
    assert_eq!(s.score().solved, 1);
    assert_eq!(s.records().get(q.topic).right_first_time, 0);
    assert_eq!(s.take_grades(), vec![(q.topic, Grade::RightAfterHelp)]);
    // Wrong, then moving on, is graded wrong once.
    s.next_question();
    let q = s.current().clone();
    s.submit(&wrong_answer(&q));
    s.next_question();
    assert_eq!(s.take_grades(), vec![(q.topic, Grade::Wrong)]);
}

fn at(day: u32, hour: u32, min: u32) -> chrono::DateTime<chrono::Utc> {
    chrono::Utc
        .with_ymd_and_hms(2026, 3, day, hour, min, 0)
        .single()
        .unwrap()
}

/// A scripted week: phase lag answered wrong and then right only after help, roots right
/// first time at every sitting. Phase comes back sooner, and review serves it first.
#[test]
fn a_topic_answered_wrong_comes_back_sooner_than_one_right_first_time() {
    let mut store = ProgressStore::in_memory();
    let script = [
        (at(1, 9, 0), Topic::Phase, Grade::Wrong),
        (at(1, 9, 1), Topic::Roots, Grade::RightFirstTime),
        (at(1, 9, 12), Topic::Phase, Grade::Wrong),
        (at(1, 9, 13), Topic::Roots, Grade::RightFirstTime),
        (at(2, 9, 0), Topic::Phase, Grade::RightAfterHelp),
        (at(5, 9, 0), Topic::Roots, Grade::RightFirstTime),
    ];
    for (when, topic, grade) in script {
        store.review(topic, grade, when);
    }
    let now = at(5, 9, 30);
    let standings = store.standings(now);
    let get = |t: Topic| *standings.iter().find(|s| s.topic == t).unwrap();
    let (phase, roots) = (get(Topic::Phase), get(Topic::Roots));
    assert!(phase.due < roots.due, "{phase:?} {roots:?}");
    assert!(phase.mastery < roots.mastery, "{phase:?} {roots:?}");
    assert!(phase.is_due(now) && !roots.is_due(now));
    // Review: phase (tried, weakest) before the untried topics; roots not served.
    let order = schedule::review_order(&standings, now, None);
    assert_eq!(order[0], Topic::Phase, "{order:?}");
    assert!(!order.contains(&Topic::Roots));
    // Untried topics follow in course order.
    let untried: Vec<Topic> = Topic::ALL
        .iter()
        .copied()
        .filter(|t| ![Topic::Phase, Topic::Roots].contains(t))
        .collect();
    assert_eq!(order[1..], untried[..]);
}

/// FSRS-5's own numbers, worked by hand from its published formulas and default weights:
/// a first answer right is seen again after 10 minutes (a short-term step), a first
/// answer wrong after 1; a second right answer 10 minutes later gives stability
/// S = w2·e^(w17·w18) = 3.1262·e^(0.5034·0.6567) ≈ 4.19 days, and at 90% retention the
/// interval in days equals S, so it is due 4 days later.
#[test]
fn the_first_intervals_are_fsrs_s() {
    let t = at(1, 9, 0);
    let right = schedule::review(None, Grade::RightFirstTime, t);
    assert_eq!((right.due - t).num_minutes(), 10);
    let wrong = schedule::review(None, Grade::Wrong, t);
    assert_eq!((wrong.due - t).num_minutes(), 1);
    let t2 = t + chrono::Duration::minutes(10);
    let again = schedule::review(Some(&right), Grade::RightFirstTime, t2);
    let s = 3.1262 * (0.5034f64 * 0.6567).exp();
    assert!((again.stability - s).abs() < 1e-9, "{}", again.stability);
    assert_eq!((again.due - t2).num_days(), s.round() as i64);
    // Right after help is rated Hard: sooner than right first time from the same state.
    let helped = schedule::review(Some(&right), Grade::RightAfterHelp, t2);
    assert!(helped.due < again.due);
}

#[test]
fn a_fresh_record_is_all_due_and_mastery_zero() {
    let store = ProgressStore::in_memory();
    let now = at(1, 9, 0);
    let standings = store.standings(now);
    assert_eq!(standings.len(), Topic::ALL.len());
    assert!(
        standings
            .iter()
            .all(|s| s.mastery == 0 && !s.tried && s.is_due(now))
    );
    assert_eq!(
        schedule::review_order(&standings, now, None),
        Topic::ALL.to_vec()
    );
}

/// An exam round takes an answer as typed and teaches nothing before the mark sheet: a
/// unit of the wrong kind is taken (and marked wrong at the end, with the reason), and
/// text that cannot be read gets a neutral message that only says so.
#[test]
fn an_exam_round_takes_answers_as_typed_and_refuses_only_the_unreadable_neutrally() {
    let t0 = Instant::now();
    let q = build(Topic::DampedFrequency, &Params::airplane_w());
    let wd = 8f64.sqrt();
    let mut exam =
        ExamRound::from_questions(5, vec![q.clone(), q.clone()], None, t0).expect("a round");
    // ω_d in Hz: taken, not taught.
    exam.answer(&format!("{wd:.3} Hz"), t0).unwrap();
    assert_eq!(exam.answered(), 1);
    exam.go_to(1);
    for unreadable in ["sqrt(", "2.83 rad/s)", "banana"] {
        assert_eq!(
            exam.answer(unreadable, t0),
            Err(ExamRefusal::Unreadable(
                "not read as a number in s⁻¹, or none".to_string()
            )),
            "{unreadable}"
        );
    }
    exam.answer(&format!("{wd:.4}"), t0).unwrap();
    let result = exam.finish(t0 + Duration::from_secs(10)).clone();
    assert!(!result.marks[0].correct);
    // The mark sheet says why: Hz counts cycles, ω is in rad/s.
    assert!(
        result.marks[0].feedback.contains("2π"),
        "{}",
        result.marks[0].feedback
    );
    assert!(result.marks[1].correct, "{}", result.marks[1].feedback);
}
