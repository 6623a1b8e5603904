//! A question in parts on the Practice screen: its stem and every part, a box a part,
//! Tab and Shift+Tab or ↑ ↓ between them, each part marked on Enter with its codes,
//! hints and worked solutions per part, and in an exam round nothing marked until the
//! end, the score in marks; snapshots read by eye.

use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use resonance::lessons;
use resonance::model::Params;
use resonance::practice::{Item, Topic, structured_for};
use resonance::tui::input::action_for;
use resonance::tui::{App, Look, update};

/// Airplane W driven at ω = 2 from x(0) = 0.1 (the trial-and-IVP question the marking
/// tests mark by hand), in practice.
fn app() -> App {
    let mut app = App::new(
        lessons::builtin().unwrap(),
        Params::airplane_w(),
        0,
        Look::default(),
    );
    app.open_practice(9, true);
    let p = Params {
        omega: 2.0,
        x0: 0.1,
        ..Params::airplane_w()
    };
    let q = structured_for(Topic::PaperTrialIvp, &p, 0, 0.0).unwrap();
    let practice = app.practice.as_mut().unwrap();
    practice.session.set_item(Item::Structured(q));
    practice.reset_boxes();
    app
}

fn key(app: &mut App, code: KeyCode, m: KeyModifiers) {
    if let Some(a) = action_for(&app.mode, KeyEvent::new(code, m)) {
        update(app, a);
    }
}

fn typed(app: &mut App, s: &str) {
    for c in s.chars() {
        key(app, KeyCode::Char(c), KeyModifiers::NONE);
    }
}

fn enter(app: &mut App) {
    key(app, KeyCode::Enter, KeyModifiers::NONE);
}

fn screen_at(app: &App, w: u16, h: u16) -> String {
    let mut t = Terminal::new(TestBackend::new(w, h)).unwrap();
    t.draw(|f| f.render_widget(app, f.area())).unwrap();
    let buf = t.backend().buffer();
    (0..h)
        .map(|y| {
            (0..w)
                .map(|x| buf[(x, y)].symbol())
                .collect::<String>()
                .trim_end()
                .to_string()
                + "\n"
        })
        .collect()
}

fn screen(app: &App) -> String {
    screen_at(app, 100, 36)
}

fn focus(app: &App) -> usize {
    app.practice.as_ref().unwrap().focus()
}

macro_rules! snap {
    ($name:expr, $text:expr) => {
        insta::with_settings!({snapshot_path => "../../snapshots", prepend_module_to_snapshot => false, omit_expression => true}, {
            insta::assert_snapshot!($name, $text);
        })
    };
}

#[test]
fn the_stem_and_every_part_show_with_a_box_each_and_tab_or_arrows_move_between_them() {
    let mut a = app();
    let s = screen(&a);
    for part in [
        "(a) Find the complementary function. [2]",
        "(b) Using a trial",
        "(e) Describe",
    ] {
        assert!(s.contains(part), "{part}\n{s}");
    }
    assert!(s.contains("12 marks"), "{s}");
    snap!("parts_question", s);
    assert_eq!(focus(&a), 0);
    key(&mut a, KeyCode::Tab, KeyModifiers::NONE);
    assert_eq!(focus(&a), 1);
    key(&mut a, KeyCode::Down, KeyModifiers::NONE);
    assert_eq!(focus(&a), 2);
    key(&mut a, KeyCode::Up, KeyModifiers::NONE);
    key(&mut a, KeyCode::BackTab, KeyModifiers::SHIFT);
    assert_eq!(focus(&a), 0);
    // Round the ends.
    key(&mut a, KeyCode::BackTab, KeyModifiers::SHIFT);
    assert_eq!(focus(&a), 4);
    // Each box keeps its own text, and edits like the value box.
    typed(&mut a, "0.3123, 3");
    key(&mut a, KeyCode::Left, KeyModifiers::NONE);
    key(&mut a, KeyCode::Backspace, KeyModifiers::NONE);
    typed(&mut a, "2");
    key(&mut a, KeyCode::Tab, KeyModifiers::NONE);
    typed(&mut a, "e^(-t)");
    key(&mut a, KeyCode::Char('u'), KeyModifiers::CONTROL);
    let p = a.practice.as_ref().unwrap();
    // ← put the cursor before the 3, Backspace took the space before it, and the 2 went in
    // at the cursor.
    assert_eq!(p.boxes[4].text(), "0.3123,23", "{:?}", p.boxes[4]);
    assert_eq!(p.boxes[0].text(), "", "Ctrl-U cleared (a) alone");
}

#[test]
fn each_part_is_marked_on_enter_with_its_codes_and_later_parts_follow_through() {
    let mut a = app();
    // ω0 for ω_d in (a), carried through: the transcript the marking tests mark by hand.
    typed(&mut a, "e^(-t)(A cos(3t) + B sin(3t))");
    enter(&mut a);
    let s = screen(&a);
    assert!(s.contains("M1 A0 · 1/2"), "{s}");
    assert_eq!(focus(&a), 1, "on to the next part without an answer");
    typed(&mut a, "0.2439cos(2t) + 0.1951sin(2t)");
    enter(&mut a);
    typed(
        &mut a,
        "e^(-t)(A cos(3t) + B sin(3t)) + 0.2439cos(2t) + 0.1951sin(2t)",
    );
    enter(&mut a);
    // (c)'s feedback is shown under it while it is chosen.
    key(&mut a, KeyCode::Up, KeyModifiers::NONE);
    let s = screen(&a);
    assert!(s.contains("B1ft · 1/1 · follow-through"), "{s}");
    assert!(s.contains("Follow-through from your (a)"), "{s}");
    snap!("parts_follow_through", s);
    key(&mut a, KeyCode::Down, KeyModifiers::NONE);
    typed(
        &mut a,
        "0.2439cos(2t) + 0.1951sin(2t) + e^(-t)(-0.1439cos(3t) - 0.1780sin(3t))",
    );
    enter(&mut a);
    typed(&mut a, "0.3123, 2");
    enter(&mut a);
    let s = screen(&a);
    assert!(s.contains("10/12 marks"), "{s}");
    let p = a.practice.as_ref().unwrap();
    assert!(p.session.is_finished());
    let r = p.store.records().get(Topic::PaperTrialIvp);
    assert_eq!((r.marks, r.marks_out_of), (10, 12));
    // Unreadable text in a part: said so, not counted, kept to be mended.
    let mut b = app();
    typed(&mut b, "e^(");
    enter(&mut b);
    assert!(screen(&b).contains("Can't read that"), "{}", screen(&b));
    assert_eq!(b.practice.as_ref().unwrap().boxes[0].text(), "e^(");
    assert_eq!(focus(&b), 0);
}

#[test]
fn hints_and_the_worked_solution_are_the_chosen_part_s() {
    let mut a = app();
    key(&mut a, KeyCode::Tab, KeyModifiers::NONE);
    key(&mut a, KeyCode::Char('t'), KeyModifiers::CONTROL);
    let s = screen(&a);
    assert!(s.contains("Hint 1: With x = C cos(2t) + D sin(2t)"), "{s}");
    key(&mut a, KeyCode::Char('s'), KeyModifiers::CONTROL);
    let s = screen(&a);
    assert!(s.contains("Worked solution"), "{s}");
    assert!(s.contains("4500C + 3600D = 1800"), "{s}");
    snap!("parts_hint_and_solution", s);
    // Another part has neither.
    key(&mut a, KeyCode::Tab, KeyModifiers::NONE);
    let s = screen(&a);
    assert!(
        !s.contains("Hint 1") && !s.contains("Worked solution"),
        "{s}"
    );
}

/// Ctrl-X's setup chooses the kind of round; a mix sets short questions first, then
/// questions in parts; nothing is marked until the end, and the sheet is in marks with
/// each part's codes.
#[test]
fn an_exam_round_of_questions_in_parts_is_marked_at_the_end_in_marks() {
    let mut a = app();
    key(&mut a, KeyCode::Char('x'), KeyModifiers::CONTROL);
    let s = screen(&a);
    assert!(
        s.contains("Kind") && s.contains("a mix, as on a paper"),
        "{s}"
    );
    snap!("exam_setup_kinds", s);
    key(&mut a, KeyCode::Down, KeyModifiers::NONE);
    key(&mut a, KeyCode::Down, KeyModifiers::NONE);
    key(&mut a, KeyCode::Right, KeyModifiers::NONE);
    assert!(screen(&a).contains("questions in parts"), "{}", screen(&a));
    // Two questions in parts.
    key(&mut a, KeyCode::Up, KeyModifiers::NONE);
    key(&mut a, KeyCode::Up, KeyModifiers::NONE);
    for _ in 0..3 {
        key(&mut a, KeyCode::Left, KeyModifiers::NONE);
    }
    enter(&mut a);
    let p = a.practice.as_ref().unwrap();
    let round = p.exam.as_ref().unwrap();
    assert_eq!(round.len(), 2);
    assert!(
        round
            .items()
            .iter()
            .all(|i| matches!(i, Item::Structured(_)))
    );
    // Every part of the first question answered with its key: taken, not marked.
    let first = round.items()[0].as_structured().unwrap().clone();
    for part in &first.parts {
        typed(&mut a, &part.key_typed());
        enter(&mut a);
        let s = screen(&a);
        assert!(
            !s.contains("M1") && !s.contains("A1"),
            "nothing marked in a round:\n{s}"
        );
    }
    let s = screen(&a);
    assert!(s.contains("Exam 2/2"), "on to the second question:\n{s}");
    // Hand it in with the second unanswered.
    key(&mut a, KeyCode::Char('n'), KeyModifiers::CONTROL);
    let s = screen(&a);
    let marks = first.marks();
    assert!(
        s.contains(&format!(
            "1. {}: {marks}/{marks} marks",
            first.topic.label()
        )),
        "{s}"
    );
    assert!(s.contains("(a) "), "{s}");
    snap!("exam_parts_mark_sheet", s);
    // The worked solution of a question in parts: each part with its codes.
    key(&mut a, KeyCode::BackTab, KeyModifiers::SHIFT);
    let s = screen_at(&a, 100, 60);
    assert!(s.contains("You gave"), "{s}");
    assert!(s.contains(&format!("{marks}/{marks} marks")), "{s}");
}

/// The app of [`app`] on a clock standing still, in a round of two questions in parts
/// of `minutes` minutes: the questions, as the round set them.
fn in_round(minutes: u64) -> (App, Vec<resonance::practice::StructuredQuestion>) {
    use chrono::TimeZone;
    let mut a = app();
    let p = a.practice.as_mut().unwrap();
    let t0 = chrono::Utc
        .with_ymd_and_hms(2026, 3, 1, 9, 0, 0)
        .single()
        .unwrap();
    p.clock = resonance::tui::practice::Clock::fixed(t0);
    p.start_exam_with(2, minutes, resonance::practice::exam::ExamKind::Structured);
    let qs = p
        .exam
        .as_ref()
        .unwrap()
        .items()
        .iter()
        .map(|i| i.as_structured().unwrap().clone())
        .collect();
    (a, qs)
}

/// The marked round's marks of question `i`'s parts: (what was given, marks gained).
fn sheet_parts(a: &App, i: usize) -> Vec<(Option<String>, u32)> {
    let round = a.practice.as_ref().unwrap().exam.as_ref().unwrap();
    let result = round.result().expect("the round is marked");
    result.marks[i]
        .parts
        .as_ref()
        .unwrap()
        .parts
        .iter()
        .map(|p| (p.given.clone(), p.awarded))
        .collect()
}

fn tab(a: &mut App) {
    key(a, KeyCode::Tab, KeyModifiers::NONE);
}

/// Text typed in the boxes of (a) and (b) and never handed in with Enter is what is
/// marked when time runs out: (a) typed right earns its marks, (b) typed wrong is
/// marked wrong, and both are named as given on the sheet.
#[test]
fn at_zero_every_part_s_typed_text_is_marked_though_enter_was_never_pressed() {
    let (mut a, qs) = in_round(1);
    let q = &qs[0];
    typed(&mut a, &q.parts[0].key_typed());
    tab(&mut a);
    typed(&mut a, "12345");
    // Back on (a), as a student checking it.
    key(&mut a, KeyCode::BackTab, KeyModifiers::SHIFT);
    let p = a.practice.as_mut().unwrap();
    p.clock.advance(std::time::Duration::from_secs(60));
    update(&mut a, resonance::tui::Action::Clock);
    let parts = sheet_parts(&a, 0);
    assert_eq!(parts[0].0.as_deref(), Some(q.parts[0].key_typed().as_str()));
    assert_eq!(parts[0].1, q.parts[0].marks(), "{parts:?}");
    assert_eq!(parts[1].0.as_deref(), Some("12345"), "{parts:?}");
    assert_eq!(parts[1].1, 0, "{parts:?}");
    assert!(parts[2..].iter().all(|(g, _)| g.is_none()), "{parts:?}");
    let s = screen_at(&a, 100, 40);
    assert!(!s.contains("No answer"), "{s}");
    assert!(s.contains(&format!("/{} marks", q.marks())), "{s}");
}

/// Ctrl-N and Ctrl-P between the questions of a round keep every box's text (shown
/// again on coming back), and a round handed in with Ctrl-N past the last question
/// marks the text of every box in both questions.
#[test]
fn moving_between_questions_keeps_each_box_s_text_and_finishing_marks_it() {
    let (mut a, qs) = in_round(15);
    typed(&mut a, &qs[0].parts[0].key_typed());
    tab(&mut a);
    typed(&mut a, &qs[0].parts[1].key_typed());
    key(&mut a, KeyCode::Char('n'), KeyModifiers::CONTROL);
    assert_eq!(
        a.practice
            .as_ref()
            .unwrap()
            .exam
            .as_ref()
            .unwrap()
            .position(),
        1
    );
    tab(&mut a);
    tab(&mut a);
    typed(&mut a, &qs[1].parts[2].key_typed());
    key(&mut a, KeyCode::Char('p'), KeyModifiers::CONTROL);
    let p = a.practice.as_ref().unwrap();
    assert_eq!(p.boxes[0].text(), qs[0].parts[0].key_typed());
    assert_eq!(p.boxes[1].text(), qs[0].parts[1].key_typed());
    let s = screen(&a);
    assert!(s.contains(&qs[0].parts[1].key_typed()[..8]), "{s}");
    key(&mut a, KeyCode::Char('n'), KeyModifiers::CONTROL);
    assert_eq!(
        a.practice.as_ref().unwrap().boxes[2].text(),
        qs[1].parts[2].key_typed()
    );
    // Past the last question: handed in.
    key(&mut a, KeyCode::Char('n'), KeyModifiers::CONTROL);
    let first = sheet_parts(&a, 0);
    assert_eq!(first[0].1, qs[0].parts[0].marks(), "{first:?}");
    assert_eq!(first[1].1, qs[0].parts[1].marks(), "{first:?}");
    let second = sheet_parts(&a, 1);
    assert_eq!(
        second[2].0.as_deref(),
        Some(qs[1].parts[2].key_typed().as_str())
    );
    assert!(second[2].1 > 0, "{second:?}");
    let result = a
        .practice
        .as_ref()
        .unwrap()
        .exam
        .as_ref()
        .unwrap()
        .result()
        .unwrap()
        .clone();
    assert_eq!(result.ended, resonance::practice::Ended::Finished);
}

/// A part handed in with Enter and then edited is marked as the box now stands; a box
/// emptied, or edited into text that cannot be read, keeps the answer handed in, as the
/// round's screen says.
#[test]
fn an_answer_edited_after_enter_is_marked_as_it_stands_and_an_emptied_box_keeps_it() {
    let (mut a, qs) = in_round(15);
    typed(&mut a, "12345");
    enter(&mut a);
    assert_eq!(focus(&a), 1, "on to (b)");
    typed(&mut a, "999");
    enter(&mut a);
    assert_eq!(focus(&a), 2, "on to (c)");
    // Back to (a): put the key in place of 12345, no Enter.
    key(&mut a, KeyCode::BackTab, KeyModifiers::SHIFT);
    key(&mut a, KeyCode::BackTab, KeyModifiers::SHIFT);
    key(&mut a, KeyCode::Char('u'), KeyModifiers::CONTROL);
    typed(&mut a, &qs[0].parts[0].key_typed());
    let s = screen(&a);
    assert!(s.contains("what is typed now replaces it"), "{s}");
    // (b) emptied.
    tab(&mut a);
    key(&mut a, KeyCode::Char('u'), KeyModifiers::CONTROL);
    assert!(
        screen(&a).contains("an empty box keeps it"),
        "{}",
        screen(&a)
    );
    // (c) handed in, then edited into text that cannot be read: the answer stands.
    tab(&mut a);
    typed(&mut a, &qs[0].parts[2].key_typed());
    enter(&mut a);
    key(&mut a, KeyCode::BackTab, KeyModifiers::SHIFT);
    assert_eq!(focus(&a), 2);
    typed(&mut a, " + e^(");
    // Abandoned: Esc, y.
    key(&mut a, KeyCode::Esc, KeyModifiers::NONE);
    key(&mut a, KeyCode::Char('y'), KeyModifiers::NONE);
    let parts = sheet_parts(&a, 0);
    assert_eq!(parts[0].1, qs[0].parts[0].marks(), "{parts:?}");
    assert_eq!(parts[1].0.as_deref(), Some("999"), "{parts:?}");
    assert_eq!(
        parts[2].0.as_deref(),
        Some(qs[0].parts[2].key_typed().as_str()),
        "{parts:?}"
    );
}

/// The tutor stopped in the middle of a round (a quit, or a hangup, which saves the
/// same way) marks every box's typed text, and the saved round has those marks.
#[test]
fn a_round_stopped_by_a_hangup_save_marks_every_box_s_typed_text() {
    let (mut a, qs) = in_round(15);
    typed(&mut a, &qs[0].parts[0].key_typed());
    tab(&mut a);
    typed(&mut a, &qs[0].parts[1].key_typed());
    a.remember_place();
    let parts = sheet_parts(&a, 0);
    let want = qs[0].parts[0].marks() + qs[0].parts[1].marks();
    assert_eq!(parts[0].1 + parts[1].1, want, "{parts:?}");
    let p = a.practice.as_ref().unwrap();
    let saved = p.store.exams().last().unwrap();
    assert!(saved.marks >= want, "{saved:?}");
    assert_eq!(saved.ended, "abandoned");
}

/// In practice, text typed in parts and not checked with Enter is marked as it stands
/// when the student moves on (Ctrl-N), said in a note, and counted in the record.
#[test]
fn moving_on_in_practice_marks_the_parts_typed_and_not_checked() {
    let mut a = app();
    let q = a
        .practice
        .as_ref()
        .unwrap()
        .session
        .structured()
        .unwrap()
        .clone();
    typed(&mut a, &q.parts[0].key_typed());
    tab(&mut a);
    typed(&mut a, &q.parts[1].key_typed());
    tab(&mut a);
    typed(&mut a, "e^(");
    key(&mut a, KeyCode::Char('n'), KeyModifiers::CONTROL);
    let p = a.practice.as_ref().unwrap();
    let r = p.store.records().get(Topic::PaperTrialIvp);
    assert_eq!(r.attempts, 1);
    assert_eq!(
        (r.marks, r.marks_out_of),
        (q.parts[0].marks() + q.parts[1].marks(), q.marks()),
        "{r:?}"
    );
    let s = screen(&a);
    assert!(s.contains("On the last question, what was typed"), "{s}");
    let Some(resonance::tui::practice::Feedback::Note(note)) = &p.feedback else {
        panic!("{s}")
    };
    assert!(note.contains("(a) M1 A1 2/2"), "{note}");
    assert!(note.contains("(c) could not be read"), "{note}");
}

/// Leaving Practice for the lessons (Esc) and coming back (x) finds each box as it was
/// left; quitting then marks what was typed, as moving on does.
#[test]
fn leaving_practice_keeps_the_boxes_and_quitting_marks_them() {
    let mut a = app();
    let q = a
        .practice
        .as_ref()
        .unwrap()
        .session
        .structured()
        .unwrap()
        .clone();
    tab(&mut a);
    typed(&mut a, &q.parts[1].key_typed());
    key(&mut a, KeyCode::Esc, KeyModifiers::NONE);
    assert_eq!(a.mode, resonance::tui::Mode::Normal);
    key(&mut a, KeyCode::Char('x'), KeyModifiers::NONE);
    assert_eq!(a.mode, resonance::tui::Mode::Practice);
    assert_eq!(
        a.practice.as_ref().unwrap().boxes[1].text(),
        q.parts[1].key_typed()
    );
    a.remember_place();
    let r = a
        .practice
        .as_ref()
        .unwrap()
        .store
        .records()
        .get(Topic::PaperTrialIvp);
    assert_eq!((r.attempts, r.marks), (1, q.parts[1].marks()), "{r:?}");
}
