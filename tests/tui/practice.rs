//! The Practice screen inside the tutor: reached with x, answers checked, hints and the
//! worked solution shown, the score kept; snapshots of each state, read by eye.

use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use resonance::lessons;
use resonance::model::Params;
use resonance::practice::exam::ExamKind;
use resonance::tui::input::action_for;
use resonance::tui::{Action, App, Look, Mode, update};

fn app() -> App {
    let mut app = App::new(
        lessons::builtin().unwrap(),
        Params::airplane_w(),
        0,
        Look::default(),
    );
    // A fixed seed and no file: the same questions every run, nothing written. Seed 141's
    // set and its single questions both open on a roots question (set here all the same,
    // so that the tests below keep to a single question), and its exam round of short
    // questions asks for numbers and words.
    app.open_practice(141, true);
    let p = app.practice.as_mut().unwrap();
    p.session
        .set_question(resonance::practice::question_at(141, 0));
    p.reset_boxes();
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

fn screen(app: &App) -> String {
    let mut t = Terminal::new(TestBackend::new(80, 24)).unwrap();
    t.draw(|f| f.render_widget(app, f.area())).unwrap();
    let buf = t.backend().buffer();
    (0..24)
        .map(|y| {
            (0..80)
                .map(|x| buf[(x, y)].symbol())
                .collect::<String>()
                .trim_end()
                .to_string()
                + "\n"
        })
        .collect()
}

/// A round of short questions, chosen in the setup: the third row, one step left of the
/// mix.
fn start_exam(app: &mut App) {
    key(app, KeyCode::Char('x'), KeyModifiers::CONTROL);
    let s = screen(app);
    assert!(s.contains("Questions") && s.contains("Minutes"), "{s}");
    assert!(s.contains("a mix, as on a paper"), "the default: {s}");
    key(app, KeyCode::Down, KeyModifiers::NONE);
    key(app, KeyCode::Down, KeyModifiers::NONE);
    key(app, KeyCode::Left, KeyModifiers::NONE);
    assert!(screen(app).contains("short questions"), "{}", screen(app));
    key(app, KeyCode::Enter, KeyModifiers::NONE);
    assert!(app.practice.as_ref().unwrap().in_round());
}

macro_rules! snap {
    ($name:expr, $text:expr) => {
        insta::with_settings!({snapshot_path => "../../snapshots", prepend_module_to_snapshot => false, omit_expression => true}, {
            insta::assert_snapshot!($name, $text);
        })
    };
}

/// The expected answer typed the way a student would.
pub(crate) fn answer_text(q: &resonance::practice::question::Question) -> String {
    match serde_json::to_value(&q.answer).unwrap() {
        serde_json::Value::Array(v) => {
            let n: Vec<f64> = v.iter().map(|x| x.as_f64().unwrap()).collect();
            if q.topic.id() == "roots" {
                format!("{}{:+}i, {}{:+}i", n[0], n[1], n[2], n[3])
            } else {
                n.iter().map(f64::to_string).collect::<Vec<_>>().join(", ")
            }
        }
        serde_json::Value::String(s) => s,
        // A function of t: the expression the answer key gives.
        serde_json::Value::Object(o) => o["expression"].as_str().unwrap().to_string(),
        other => panic!("{other:?}"),
    }
}

#[test]
fn x_opens_practice_from_a_lesson_and_esc_returns() {
    let mut a = App::new(
        lessons::builtin().unwrap(),
        Params::airplane_w(),
        3,
        Look::default(),
    );
    key(&mut a, KeyCode::Char('x'), KeyModifiers::NONE);
    assert_eq!(a.mode, Mode::Practice);
    key(&mut a, KeyCode::Esc, KeyModifiers::NONE);
    assert_eq!(a.mode, Mode::Normal);
    assert_eq!(a.lesson, 3);
    assert!(!a.quit);
}

#[test]
fn a_question_its_hint_a_wrong_answer_and_the_worked_solution() {
    let mut a = app();
    let first = screen(&a);
    assert!(
        first.contains("seed 141"),
        "the seed is on screen:\n{first}"
    );
    snap!("practice_question", first);

    key(&mut a, KeyCode::Tab, KeyModifiers::NONE);
    let hinted = screen(&a);
    assert!(hinted.contains("Hint 1"), "{hinted}");
    snap!("practice_hint", hinted);

    typed(&mut a, "0.5, 5");
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    let wrong = screen(&a);
    assert!(wrong.contains("Not right"), "{wrong}");
    snap!("practice_wrong_answer", wrong);

    key(&mut a, KeyCode::BackTab, KeyModifiers::NONE);
    let solved = screen(&a);
    assert!(solved.contains("Worked solution"), "{solved}");
    snap!("practice_worked_solution", solved);
}

#[test]
fn a_right_answer_scores_and_unreadable_input_is_not_counted() {
    let mut a = app();
    let answer = answer_text(a.practice.as_ref().unwrap().session.current());
    typed(&mut a, "sqrt(");
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    assert!(screen(&a).contains("Can't read that"));
    assert_eq!(
        a.practice.as_ref().unwrap().session.score().attempted,
        0,
        "not an attempt"
    );
    for _ in 0..5 {
        key(&mut a, KeyCode::Backspace, KeyModifiers::NONE);
    }
    typed(&mut a, &answer);
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    let s = screen(&a);
    assert!(s.contains("Right"), "{answer}\n{s}");
    snap!("practice_score", s);
    let score = a.practice.as_ref().unwrap().session.score();
    assert_eq!((score.attempted, score.right_first_time), (1, 1));
}

#[test]
fn ctrl_l_opens_the_lesson_behind_the_question_with_its_numbers() {
    let mut a = app();
    let q_params = a.practice.as_ref().unwrap().session.current().params;
    key(&mut a, KeyCode::Char('l'), KeyModifiers::CONTROL);
    assert_eq!(a.mode, Mode::Normal);
    assert_eq!(a.params, q_params);
    assert!(
        a.current_lesson()
            .unwrap()
            .file
            .contains("08-complementary")
    );
}

/// The link is the lesson's id, not its file name: renamed files still open, and a
/// teacher's set without the lesson says so and stays where it was.
#[test]
fn ctrl_l_finds_the_lesson_by_its_id_and_says_so_when_there_is_none() {
    let mut renamed = lessons::builtin().unwrap();
    for (i, l) in renamed.iter_mut().enumerate() {
        l.file = format!("mine/{i}.toml");
    }
    let mut a = App::new(renamed, Params::airplane_w(), 0, Look::default());
    a.open_practice(141, true);
    let topic = a.practice.as_ref().unwrap().session.current().topic;
    key(&mut a, KeyCode::Char('l'), KeyModifiers::CONTROL);
    assert_eq!(a.current_lesson().unwrap().id, topic.lesson_id());
    assert_ne!(a.lesson, 0);

    let own = lessons::parse(
        "mine/01-wing.toml",
        "title = \"My wing\"\n[[paragraphs]]\ntext = \"ω0 is {omega0}.\"\n",
    )
    .unwrap();
    assert_eq!(own.id, "wing");
    let mut a = App::new(vec![own], Params::airplane_w(), 0, Look::default());
    a.open_practice(141, true);
    let q = a.practice.as_ref().unwrap().session.current().clone();
    key(&mut a, KeyCode::Char('l'), KeyModifiers::CONTROL);
    assert_eq!(a.mode, Mode::Normal);
    assert_eq!(a.params, q.params);
    let status = a.status.clone().unwrap_or_default();
    assert!(
        status.contains(&format!("none with id \"{}\"", q.topic.lesson_id())),
        "{status}"
    );
}

#[test]
fn an_exam_round_takes_answers_without_hints_and_marks_at_the_end() {
    let mut a = app();
    start_exam(&mut a);
    key(&mut a, KeyCode::Tab, KeyModifiers::NONE);
    assert!(screen(&a).contains("no hints"));
    for _ in 0..resonance::tui::practice::EXAM_QUESTIONS {
        let text = answer_text(
            a.practice
                .as_ref()
                .unwrap()
                .exam
                .as_ref()
                .unwrap()
                .current(),
        );
        typed(&mut a, &text);
        key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    }
    let s = screen(&a);
    assert!(s.contains("Exam round marked: 10/10 marks"), "{s}");
    // Enter, as the screen says, goes back to practice with hints.
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    assert!(a.practice.as_ref().unwrap().exam.is_none());
}

#[test]
fn skipping_past_the_last_exam_question_hands_the_round_in() {
    let mut a = app();
    start_exam(&mut a);
    for _ in 0..resonance::tui::practice::EXAM_QUESTIONS {
        update(&mut a, Action::NextQuestion);
    }
    let s = screen(&a);
    assert!(s.contains("Exam round marked: 0/10 marks"), "{s}");
    assert!(s.contains("No answer"), "{s}");
}

/// An exam round is marked without help: Ctrl-L does not leave it for a lesson (nor load
/// another question's wing), and says why.
#[test]
fn ctrl_l_is_refused_during_an_exam_round() {
    let mut a = app();
    let before = a.params;
    start_exam(&mut a);
    key(&mut a, KeyCode::Char('l'), KeyModifiers::CONTROL);
    assert_eq!(a.mode, Mode::Practice);
    assert_eq!(a.params, before);
    assert!(a.practice.as_ref().unwrap().exam.is_some());
    let s = screen(&a);
    assert!(s.contains("no lessons during an exam round"), "{s}");
}

/// A long answer stays in view (its end, where the cursor is), and one past the limit is
/// refused out loud rather than cut without a word.
#[test]
fn a_long_answer_shows_its_end_and_the_limit_is_announced() {
    let mut a = app();
    let long = format!("{}7", "1+".repeat(40));
    typed(&mut a, &long);
    let s = screen(&a);
    // Its end in view, the start cut with ~.
    assert!(
        s.lines()
            .any(|l| l.contains("> ~1+1") && l.trim_end_matches(['│', ' ']).ends_with("1+7")),
        "{s}"
    );
    typed(&mut a, &"9".repeat(200));
    let p = a.practice.as_ref().unwrap();
    assert_eq!(p.input.len(), resonance::tui::state::MAX_ANSWER);
    assert!(
        screen(&a).contains("at most 128 characters"),
        "{}",
        screen(&a)
    );
}

/// With --ascii the Practice screen is printable ASCII, footer separators included.
#[test]
fn the_ascii_look_reaches_every_part_of_the_practice_screen() {
    let mut a = App::new(
        lessons::builtin().unwrap(),
        Params::airplane_w(),
        0,
        Look {
            ascii: true,
            no_color: true,
        },
    );
    a.open_practice(141, true);
    key(&mut a, KeyCode::Tab, KeyModifiers::NONE);
    key(&mut a, KeyCode::BackTab, KeyModifiers::NONE);
    let ascii = |a: &App| {
        let s = screen(a);
        let odd: String = s
            .chars()
            .filter(|&c| c != '\n' && !(' '..='~').contains(&c))
            .collect();
        assert!(odd.is_empty(), "non-ASCII {odd:?} in\n{s}");
    };
    ascii(&a);
    // The exam round's setup, the round, the abandon prompt, the sheet and a solution.
    key(&mut a, KeyCode::Char('x'), KeyModifiers::CONTROL);
    ascii(&a);
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    ascii(&a);
    key(&mut a, KeyCode::Esc, KeyModifiers::NONE);
    ascii(&a);
    key(&mut a, KeyCode::Char('y'), KeyModifiers::NONE);
    ascii(&a);
    key(&mut a, KeyCode::BackTab, KeyModifiers::SHIFT);
    ascii(&a);
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    key(&mut a, KeyCode::Char('o'), KeyModifiers::CONTROL);
    ascii(&a);
}

// ---- Exam rounds with a clock a test moves by hand ----

/// Something of the right form that is wrong.
fn wrong_answer(q: &resonance::practice::question::Question) -> String {
    use resonance::practice::{Answer, Category};
    match &q.answer {
        Answer::Category(Category::Overdamped) => "under".to_string(),
        Answer::Category(Category::None) => "1234".to_string(),
        Answer::Category(_) => "over".to_string(),
        Answer::Expression(_) => "1000 t".to_string(),
        Answer::Numbers(_) if q.topic.id() == "roots" => "1000, 2000".to_string(),
        Answer::Numbers(v) if q.topic.id() == "phase" => {
            if v[0] > 1.5 { "0.1" } else { "3" }.to_string()
        }
        Answer::Numbers(v) => v
            .iter()
            .map(|&x| (x * 2.0 + 1.0).to_string())
            .collect::<Vec<_>>()
            .join(", "),
    }
}

use chrono::TimeZone;
use resonance::tui::practice::Clock;
use std::time::Duration;

fn practice(app: &App) -> &resonance::tui::practice::Practice {
    app.practice.as_ref().unwrap()
}

fn practice_mut(app: &mut App) -> &mut resonance::tui::practice::Practice {
    app.practice.as_mut().unwrap()
}

/// A Practice screen on a clock standing still at 9:00 on 1 March 2026.
fn clocked() -> App {
    let mut a = app();
    let t0 = chrono::Utc
        .with_ymd_and_hms(2026, 3, 1, 9, 0, 0)
        .single()
        .unwrap();
    practice_mut(&mut a).clock = Clock::fixed(t0);
    a
}

/// The clock moves on by `secs` and the tutor is woken, as its loop does when asked.
fn wait(app: &mut App, secs: u64) {
    practice_mut(app).clock.advance(Duration::from_secs(secs));
    update(app, Action::Clock);
}

fn title(app: &App) -> String {
    screen(app).lines().next().unwrap_or("").to_string()
}

fn current_exam_question(app: &App) -> resonance::practice::Question {
    practice(app).exam.as_ref().unwrap().current().clone()
}

#[test]
fn the_clock_shows_each_second_and_asks_to_be_woken_for_the_next() {
    let mut a = clocked();
    practice_mut(&mut a).start_exam_with(3, 1, ExamKind::Short);
    assert!(title(&a).contains("1:00 left"), "{}", title(&a));
    let mut seen = vec![title(&a)];
    for _ in 0..3 {
        // Outside a key press the tutor must be woken within a second.
        let now = practice(&a).clock.now();
        let wake = a.wake_at().expect("a running round asks to be woken");
        assert_eq!(wake - now, Duration::from_secs(1));
        wait(&mut a, 1);
        seen.push(title(&a));
    }
    assert!(seen[3].contains("0:57 left"), "{seen:?}");
    let mut distinct = seen.clone();
    distinct.dedup();
    assert_eq!(
        distinct.len(),
        4,
        "the display changes each second: {seen:?}"
    );
    // Outside a round nothing wakes the tutor.
    assert_eq!(app().wake_at(), None);
}

#[test]
fn at_zero_the_round_ends_by_itself_and_the_typed_answer_is_marked() {
    let mut a = clocked();
    practice_mut(&mut a).start_exam_with(3, 1, ExamKind::Short);
    wait(&mut a, 55);
    let s = screen(&a);
    assert!(s.contains("0:05 left"), "{s}");
    snap!("exam_round_0_05_left", s);
    // Typed, never submitted.
    let q = current_exam_question(&a);
    let typed_answer = answer_text(&q);
    typed(&mut a, &typed_answer);
    wait(&mut a, 4);
    assert!(practice(&a).in_round(), "not yet: 0:01 left");
    assert!(title(&a).contains("0:01 left"), "{}", title(&a));
    wait(&mut a, 1);
    let p = practice(&a);
    assert!(
        !p.in_round(),
        "at 0:00 the round is marked with no key pressed"
    );
    let result = p.exam.as_ref().unwrap().result().unwrap();
    assert!(result.timed_out);
    assert_eq!(result.marks[0].given.as_deref(), Some(typed_answer.trim()));
    assert!(result.marks[0].correct, "{:?}", result.marks[0]);
    assert_eq!(result.right, 1);
    assert_eq!(a.wake_at(), None, "no more waking once it is marked");
    let s = screen(&a);
    assert!(s.contains("2/6 marks (33%) in 1:00, time ran out"), "{s}");
    // The score is in the title bar and the record.
    assert!(title(&a).contains("exam 2/6 marks"), "{}", title(&a));
    assert_eq!(practice(&a).store.exams().len(), 1);
    let attempts: u32 = practice(&a)
        .store
        .records()
        .all()
        .iter()
        .map(|(_, r)| r.attempts)
        .sum();
    assert_eq!(attempts, 3);
}

#[test]
fn a_key_pressed_after_zero_finds_the_round_marked_with_what_was_typed() {
    let mut a = clocked();
    practice_mut(&mut a).start_exam_with(2, 1, ExamKind::Short);
    typed(&mut a, "12");
    // The clock passes 0:00 and the next event is a key, not a wake-up.
    practice_mut(&mut a).clock.advance(Duration::from_secs(61));
    key(&mut a, KeyCode::Char('3'), KeyModifiers::NONE);
    let result = practice(&a)
        .exam
        .as_ref()
        .unwrap()
        .result()
        .cloned()
        .unwrap();
    assert_eq!(result.marks[0].given.as_deref(), Some("12"));
    assert!(result.timed_out);
}

#[test]
fn ctrl_x_during_a_round_is_refused_and_the_clock_goes_on() {
    let mut a = clocked();
    start_exam(&mut a);
    let first = current_exam_question(&a);
    update(&mut a, Action::NextQuestion);
    wait(&mut a, 30);
    key(&mut a, KeyCode::Char('x'), KeyModifiers::CONTROL);
    let s = screen(&a);
    assert!(s.contains("cannot be restarted"), "{s}");
    assert!(practice(&a).setup.is_none(), "no new round to set up");
    let round = practice(&a).exam.as_ref().unwrap();
    assert_eq!(round.items()[0].as_single(), Some(&first), "the same round");
    assert_eq!(round.position(), 1);
    assert!(title(&a).contains("14:30 left"), "{}", title(&a));
}

#[test]
fn during_a_round_help_and_the_lessons_are_out_of_reach() {
    let mut a = clocked();
    start_exam(&mut a);
    let params = a.params;
    for (code, m, words) in [
        (KeyCode::Tab, KeyModifiers::NONE, "no hints"),
        (KeyCode::BackTab, KeyModifiers::SHIFT, "no worked solutions"),
        (KeyCode::Char('l'), KeyModifiers::CONTROL, "no lessons"),
        (
            KeyCode::Char('g'),
            KeyModifiers::CONTROL,
            "the round comes first",
        ),
        (
            KeyCode::Char('r'),
            KeyModifiers::CONTROL,
            "the round comes first",
        ),
    ] {
        key(&mut a, code, m);
        let s = screen(&a);
        assert!(s.contains(words), "{code:?}: {s}");
        assert!(practice(&a).in_round());
        assert!(practice(&a).session.hints_shown().is_empty());
    }
    // Esc asks; it does not leave for the lessons (where the parameters are).
    key(&mut a, KeyCode::Esc, KeyModifiers::NONE);
    assert_eq!(a.mode, Mode::Practice);
    assert_eq!(a.params, params);
    assert!(screen(&a).contains("Abandon the round?"));
}

#[test]
fn esc_asks_to_abandon_n_carries_on_and_y_marks_the_round() {
    let mut a = clocked();
    start_exam(&mut a);
    typed(&mut a, "2");
    key(&mut a, KeyCode::Esc, KeyModifiers::NONE);
    let s = screen(&a);
    assert!(s.contains("Abandon the round?") && s.contains("y/n"), "{s}");
    snap!("exam_abandon_prompt", s);
    // n: back to the round, the typed answer kept, the clock still running.
    key(&mut a, KeyCode::Char('n'), KeyModifiers::NONE);
    assert!(practice(&a).in_round());
    assert_eq!(practice(&a).input.text(), "2");
    assert!(!screen(&a).contains("Abandon the round?"));
    // Esc again, then y: marked as it stands.
    wait(&mut a, 65);
    key(&mut a, KeyCode::Esc, KeyModifiers::NONE);
    key(&mut a, KeyCode::Char('y'), KeyModifiers::NONE);
    assert_eq!(a.mode, Mode::Practice);
    let p = practice(&a);
    let result = p.exam.as_ref().unwrap().result().unwrap();
    assert_eq!(result.ended, resonance::practice::Ended::Abandoned);
    assert_eq!(result.marks[0].given.as_deref(), Some("2"));
    assert!(screen(&a).contains("in 1:05, abandoned"), "{}", screen(&a));
    assert_eq!(p.store.exams().last().unwrap().ended, "abandoned");
}

#[test]
fn the_mark_sheet_shows_each_answer_and_its_worked_solution_one_key_away() {
    let mut a = clocked();
    start_exam(&mut a);
    // Right, wrong, then skip the rest and hand it in.
    let q = current_exam_question(&a);
    typed(&mut a, &answer_text(&q));
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    let wrong = wrong_answer(&current_exam_question(&a));
    typed(&mut a, &wrong);
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    assert_eq!(practice(&a).exam.as_ref().unwrap().answered(), 2);
    wait(&mut a, 200);
    for _ in 0..3 {
        key(&mut a, KeyCode::Char('n'), KeyModifiers::CONTROL);
    }
    let s = screen(&a);
    assert!(
        s.contains("Exam round marked: 2/10 marks (20%) in 3:20"),
        "{s}"
    );
    assert!(s.contains(&format!("You gave {wrong}")), "{s}");
    assert!(s.contains("No answer"), "{s}");
    snap!("exam_mark_sheet", s);
    // ↓ chooses question 2; Shift+Tab opens its worked solution.
    key(&mut a, KeyCode::Down, KeyModifiers::NONE);
    key(&mut a, KeyCode::BackTab, KeyModifiers::SHIFT);
    let s = screen(&a);
    assert!(
        s.contains("Question 2 of 5") && s.contains("Worked solution"),
        "{s}"
    );
    assert!(s.contains(&format!("Wrong: you gave {wrong}")), "{s}");
    let second = practice(&a).exam.as_ref().unwrap().items()[1]
        .as_single()
        .cloned()
        .unwrap();
    let first_line = second.solution.lines().next().unwrap();
    assert!(
        s.contains(&first_line.chars().take(30).collect::<String>()),
        "{first_line}\n{s}"
    );
    // Esc back to the sheet, Enter back to practice on a question not yet touched.
    key(&mut a, KeyCode::Esc, KeyModifiers::NONE);
    assert!(screen(&a).contains("Exam round marked"));
    let before = practice(&a).session.current().clone();
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    let p = practice(&a);
    assert!(p.exam.is_none());
    assert_eq!(
        p.session.current(),
        &before,
        "question 1 was never touched: not skipped"
    );
    assert!(title(&a).contains("exam 2/10 marks"), "{}", title(&a));
}

/// Worked solutions longer than the box scroll, with no line left out, and the verdict
/// stays in view.
#[test]
fn a_long_worked_solution_scrolls_and_the_verdict_stays_in_view() {
    let mut a = app();
    // A single question whose hints and solution overflow the box at 80×24.
    for _ in 0..40 {
        if practice(&a).session.structured().is_some() {
            key(&mut a, KeyCode::Char('n'), KeyModifiers::CONTROL);
            continue;
        }
        for _ in 0..3 {
            key(&mut a, KeyCode::Tab, KeyModifiers::NONE);
        }
        key(&mut a, KeyCode::BackTab, KeyModifiers::SHIFT);
        if screen(&a).contains("more above") || screen(&a).contains("more below") {
            break;
        }
        key(&mut a, KeyCode::Char('n'), KeyModifiers::CONTROL);
    }
    let s = screen(&a);
    assert!(s.contains("PgDn") && s.contains("of "), "{s}");
    assert!(!s.contains("left out"), "{s}");
    // Scroll to the top, then page down to the end: every line of the solution is seen.
    for _ in 0..50 {
        key(&mut a, KeyCode::PageUp, KeyModifiers::NONE);
    }
    let top = screen(&a);
    assert!(top.contains("more below"), "{top}");
    let mut seen = top.clone();
    for _ in 0..10 {
        key(&mut a, KeyCode::PageDown, KeyModifiers::NONE);
        seen.push_str(&screen(&a));
    }
    let sol = practice(&a).session.solution().unwrap().to_string();
    for line in sol.lines() {
        let words: String = line
            .split_whitespace()
            .take(3)
            .collect::<Vec<_>>()
            .join(" ");
        // As the screen sets it: one minus sign.
        let words = resonance::text::typeset(&words);
        assert!(seen.contains(&words), "{words:?} never shown");
    }
    key(&mut a, KeyCode::Up, KeyModifiers::NONE);
    let s = screen(&a);
    assert!(
        s.contains("Enter: next question"),
        "the foot stays in view:\n{s}"
    );
    snap!("practice_worked_solution_scrolled", s);
}

#[test]
fn the_verdict_of_a_right_answer_is_in_view_however_long_the_working() {
    let mut a = app();
    for _ in 0..3 {
        key(&mut a, KeyCode::Tab, KeyModifiers::NONE);
    }
    let answer = answer_text(practice(&a).session.current());
    typed(&mut a, &answer);
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    let s = screen(&a);
    assert!(s.contains("Right:"), "{s}");
    // Right after hints is right, not right first time.
    let score = practice(&a).session.score();
    assert_eq!((score.solved, score.right_first_time), (1, 0));
}

#[test]
fn below_100_columns_the_record_gives_its_room_and_ctrl_o_shows_it() {
    let mut a = app();
    let first = practice(&a).session.current().clone();
    let answer = answer_text(&first);
    typed(&mut a, &answer);
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    let s = screen(&a);
    assert!(!s.contains("Your record"), "{s}");
    assert!(s.contains("Ctrl-O record"), "{s}");
    key(&mut a, KeyCode::Char('o'), KeyModifiers::CONTROL);
    let s = screen(&a);
    // The topic just answered is in the record, named in full.
    assert!(
        s.contains("Your record") && s.contains(first.topic.label()),
        "{s}"
    );
    key(&mut a, KeyCode::Esc, KeyModifiers::NONE);
    assert_eq!(a.mode, Mode::Practice, "Esc closes the record first");
    assert!(!screen(&a).contains("Your record"));
    // At 120 columns it sits beside the question, names in full.
    let mut t = Terminal::new(TestBackend::new(120, 30)).unwrap();
    t.draw(|f| f.render_widget(&a, f.area())).unwrap();
    let buf = t.backend().buffer();
    let wide: String = (0..30)
        .map(|y| (0..120).map(|x| buf[(x, y)].symbol()).collect::<String>() + "\n")
        .collect();
    assert!(
        wide.contains("Your record") && wide.contains("Question 1"),
        "{wide}"
    );
    assert!(!wide.contains('~'), "{wide}");
}

#[test]
fn a_fresh_record_suggests_where_to_start() {
    let mut a = app();
    a.practice.as_mut().unwrap().show_record = true;
    let s = screen(&a);
    assert!(s.contains("Start with natural"), "{s}");
    assert!(!s.contains("Weakest"), "{s}");
}

#[test]
fn the_exam_setup_chooses_length_and_time() {
    let mut a = clocked();
    key(&mut a, KeyCode::Char('x'), KeyModifiers::CONTROL);
    key(&mut a, KeyCode::Right, KeyModifiers::NONE);
    key(&mut a, KeyCode::Right, KeyModifiers::NONE);
    key(&mut a, KeyCode::Down, KeyModifiers::NONE);
    key(&mut a, KeyCode::Right, KeyModifiers::SHIFT);
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    let round = practice(&a).exam.as_ref().unwrap();
    assert_eq!(round.len(), 7);
    assert_eq!(round.limit(), Some(Duration::from_secs(20 * 60)));
    assert!(title(&a).contains("20:00 left"), "{}", title(&a));
    // Esc in the setup cancels without a round.
    let mut b = clocked();
    key(&mut b, KeyCode::Char('x'), KeyModifiers::CONTROL);
    key(&mut b, KeyCode::Esc, KeyModifiers::NONE);
    assert!(practice(&b).exam.is_none() && b.mode == Mode::Practice);
}

#[test]
fn ctrl_r_serves_what_is_due_weakest_first_and_says_when_nothing_is() {
    use resonance::practice::Topic;
    use resonance::practice::records::schedule::Grade;
    let mut a = clocked();
    let t0 = practice(&a).clock.wall();
    // Everything known but phase, answered wrong; roots answered right after help.
    for &t in Topic::ALL.iter() {
        let grade = match t {
            Topic::Phase => Grade::Wrong,
            Topic::Roots => Grade::RightAfterHelp,
            _ => Grade::RightFirstTime,
        };
        practice_mut(&mut a).store.review(t, grade, t0);
    }
    // Six minutes on, phase (due after 1 minute) and roots (after 5) are due.
    practice_mut(&mut a).clock.advance(Duration::from_secs(360));
    key(&mut a, KeyCode::Char('r'), KeyModifiers::CONTROL);
    assert_eq!(practice(&a).session.current().topic, Topic::Phase);
    let s = screen(&a);
    assert!(
        s.contains("review: phase lag φ (1 more due after this)"),
        "{s}"
    );
    assert!(s.contains("· review"), "{s}");
    // Phase answered right: the next is roots, then nothing is due.
    let answer = answer_text(practice(&a).session.current());
    typed(&mut a, &answer);
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    assert_eq!(practice(&a).session.current().topic, Topic::Roots);
    let answer = answer_text(practice(&a).session.current());
    typed(&mut a, &answer);
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    let s = screen(&a);
    assert!(s.contains("nothing is due for review; next:"), "{s}");
    assert!(!practice(&a).review);
}

#[test]
fn practice_can_open_on_an_exam_round_or_on_review() {
    use resonance::tui::practice::Start;
    let mut a = clocked();
    practice_mut(&mut a).begin(Start::Exam {
        questions: 8,
        minutes: 40,
    });
    assert_eq!(practice(&a).exam.as_ref().unwrap().len(), 8);
    assert!(title(&a).contains("40:00 left"), "{}", title(&a));
    let mut b = clocked();
    practice_mut(&mut b).begin(Start::Review);
    assert!(practice(&b).review);
    assert!(
        screen(&b).contains("review: natural frequency ω0"),
        "{}",
        screen(&b)
    );
}

/// An answer that falls into a known trap names its misconception on the mark sheet.
#[test]
fn the_mark_sheet_names_the_misconception_behind_a_wrong_answer() {
    use resonance::practice::question::{Misconception, Trap};
    use resonance::practice::{Answer, ExamRound, Topic, build};
    let mut q = build(Topic::ResonantFrequency, &Params::airplane_w());
    let w0 = q.analysis().omega0;
    q.traps.insert(
        0,
        Trap {
            answer: Answer::Numbers(vec![w0]),
            explanation: "That is ω0: the peak of A(ω) sits below it.".to_string(),
            misconception: Some(Misconception::NaturalForResonant),
        },
    );
    let mut a = clocked();
    let now = practice(&a).clock.now();
    practice_mut(&mut a).exam = ExamRound::from_questions(1, vec![q], None, now);
    typed(&mut a, &w0.to_string());
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    let result = practice(&a)
        .exam
        .as_ref()
        .unwrap()
        .result()
        .cloned()
        .unwrap();
    assert_eq!(
        result.marks[0].misconception,
        Some(Misconception::NaturalForResonant)
    );
    let s = screen(&a);
    assert!(s.contains("Misconception: ω0 given for ω_r."), "{s}");
    assert!(s.contains("the peak of A(ω) sits below it"), "{s}");
}

/// One attempt is one review: a first right answer schedules the topic 10 minutes on
/// (FSRS's first short-term step), not as if it had been reviewed twice.
#[test]
fn each_attempt_is_scheduled_once() {
    let mut a = clocked();
    let t0 = practice(&a).clock.wall();
    let q = practice(&a).session.current().clone();
    typed(&mut a, &answer_text(&q));
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    let memory = practice(&a).store.memories()[&q.topic];
    assert_eq!(memory.reviews, 1);
    assert_eq!((memory.due - t0).num_minutes(), 10);
    // Wrong (counted at once), then moving on (graded then): still one review, due in 1.
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    let q = practice(&a).session.current().clone();
    typed(&mut a, &wrong_answer(&q));
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    key(&mut a, KeyCode::Char('n'), KeyModifiers::CONTROL);
    let memory = practice(&a).store.memories()[&q.topic];
    assert_eq!(memory.reviews, 1);
    assert_eq!((memory.due - t0).num_minutes(), 1);
}

/// Quitting in the middle of a round does not make it vanish: it is marked as abandoned,
/// the answer being typed included.
#[test]
fn quitting_during_a_round_marks_it_abandoned() {
    let mut a = clocked();
    start_exam(&mut a);
    typed(&mut a, "4");
    a.remember_place();
    let p = practice(&a);
    assert!(!p.in_round());
    let result = p.exam.as_ref().unwrap().result().unwrap();
    assert_eq!(result.ended, resonance::practice::Ended::Abandoned);
    assert_eq!(result.marks[0].given.as_deref(), Some("4"));
    assert_eq!(p.store.exams().len(), 1);
}

/// Puts a question set by hand on the Practice screen.
fn with_question(q: resonance::practice::Question) -> App {
    let mut a = app();
    a.practice.as_mut().unwrap().session.set_question(q);
    a
}

/// A near miss rounded to two figures is "close", said without the answer, and the
/// answer stays to be fixed.
#[test]
fn a_close_answer_is_told_to_check_its_rounding() {
    use resonance::practice::{Topic, build};
    let mut a = with_question(build(Topic::ResonantFrequency, &Params::airplane_w()));
    typed(&mut a, "2.6 rad/s");
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    let s = screen(&a);
    assert!(s.contains("Read as 2.6 rad/s."), "{s}");
    assert!(s.contains("Close — check your"), "{s}");
    assert!(
        s.contains("> 2.6 rad/s "),
        "the answer stays in the box:\n{s}"
    );
    let score = a.practice.as_ref().unwrap().session.score();
    assert_eq!(score.attempted, 0, "a first close answer is not counted");
    snap!("practice_close", s);
}

/// A wrong answer that shows a known mistake names it and the lesson to read.
#[test]
fn a_named_misconception_points_to_its_lesson() {
    use resonance::practice::question::Trap;
    use resonance::practice::{Answer, Misconception, Topic, build};
    let mut q = build(Topic::ResonantFrequency, &Params::airplane_w());
    q.traps = vec![Trap {
        answer: Answer::Numbers(vec![3.0]),
        explanation: "That is ω0; with damping the amplitude peaks lower, at ω_r = √(ω0² − 2p²)."
            .to_string(),
        misconception: Some(Misconception::NaturalForResonant),
    }];
    let mut a = with_question(q);
    typed(&mut a, "3");
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    let s = screen(&a);
    assert!(s.contains("Read as 3 s⁻¹. Not right."), "{s}");
    assert!(s.contains("lesson 7"), "{s}");
    snap!("practice_misconception", s);
}

/// An answer that is a function of t is echoed back as read, before the verdict.
#[test]
fn an_expression_answer_is_echoed_as_read() {
    use resonance::practice::{Answer, ExpressionAnswer, Topic, build};
    let p = Params::airplane_w();
    let (a_, w, phi) = (1.0 / 8f64.sqrt(), p.omega, (2.0 * 7f64.sqrt()).atan2(2.0));
    let times: Vec<f64> = (0..=40).map(|i| 0.12 * i as f64).collect();
    let mut q = build(Topic::SteadyState, &p);
    q.prompt = "A wing section of mass m = 900 kg on a spring of stiffness k = 8100 N/m with \
                damping b = 1800 kg/s: 900 x'' + 1800 x' + 8100 x = 1800 cos(2.646t).\n\
                Find its steady-state response x_p(t)."
        .to_string();
    q.answer = Answer::Expression(ExpressionAnswer {
        text: "0.3536·cos(2.646t − 1.209)".to_string(),
        values: times.iter().map(|&t| a_ * (w * t - phi).cos()).collect(),
        basis: Vec::new(),
        times,
    });
    q.traps.clear();
    let mut a = with_question(q);
    typed(&mut a, "0.354cos(2.65t - 1.21)");
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    let s = screen(&a);
    assert!(s.contains("Read as x(t) = 0.354cos(2.65t − 1.21)."), "{s}");
    assert!(s.contains("Right"), "{s}");
    snap!("practice_expression_echo", s);
}

/// New kinds of question on the Practice screen: a question that designs the damper, one
/// on the logarithmic decrement, a general solution to type as an expression in t, a
/// sine drive, the trial function's C and D, and Euler's method; each asked, then with
/// its worked solution revealed.
#[test]
fn new_question_kinds_on_the_practice_screen() {
    use resonance::practice::Topic;
    for (topic, name) in [
        (Topic::DesignDamping, "practice_design_damping"),
        (Topic::LogDecrement, "practice_log_decrement"),
        (Topic::GeneralSolution, "practice_general_solution"),
        (Topic::SineDrive, "practice_sine_drive"),
        (Topic::TrialCoefficients, "practice_trial_coefficients"),
        (Topic::EulerStep, "practice_euler_step"),
    ] {
        let mut a = app();
        // A different wing for each: move along the sequence first.
        for _ in 0..name.len() % 5 {
            update(&mut a, Action::NextQuestion);
        }
        let q = a.practice.as_mut().unwrap().session.next_on(topic).clone();
        let s = screen(&a);
        assert!(s.contains(topic.label()), "{s}");
        snap!(name, s);
        key(&mut a, KeyCode::BackTab, KeyModifiers::NONE);
        let solved = screen(&a);
        assert!(solved.contains("Worked solution"), "{solved}");
        assert_eq!(a.practice.as_ref().unwrap().session.current(), &q);
        snap!(format!("{name}_solution"), solved);
    }
}

/// The first line shown of the question box, read from its "(lines A–B of C)" footer.
fn first_line_shown(s: &str) -> Option<usize> {
    let at = s.find("(lines ")? + "(lines ".len();
    s[at..].split('–').next()?.parse().ok()
}

/// With hints and the worked solution open at 64×20 the box scrolls to the solution;
/// ↑ then moves one line up from where it was put, and ↓ one line back down.
#[test]
fn arrows_move_from_where_the_newest_part_was_put() {
    let (w, h) = (64, 20);
    let mut a = app();
    update(&mut a, Action::Resize(w, h));
    for _ in 0..3 {
        key(&mut a, KeyCode::Tab, KeyModifiers::NONE);
    }
    key(&mut a, KeyCode::BackTab, KeyModifiers::NONE);
    let shown = |a: &App| {
        let mut t = Terminal::new(TestBackend::new(w, h)).unwrap();
        t.draw(|f| f.render_widget(a, f.area())).unwrap();
        let buf = t.backend().buffer();
        (0..h)
            .map(|y| (0..w).map(|x| buf[(x, y)].symbol()).collect::<String>() + "\n")
            .collect::<String>()
    };
    let solved = shown(&a);
    assert!(solved.contains("Worked solution"), "{solved}");
    let Some(at) = first_line_shown(&solved) else {
        panic!("the box scrolls at {w}×{h}: {solved}")
    };
    assert!(at > 2, "the solution is below the question: {solved}");
    key(&mut a, KeyCode::Up, KeyModifiers::NONE);
    let up = shown(&a);
    assert_eq!(first_line_shown(&up), Some(at - 1), "{up}");
    key(&mut a, KeyCode::Down, KeyModifiers::NONE);
    assert_eq!(first_line_shown(&shown(&a)), Some(at), "{solved}");
}

/// A resonant-frequency question whose trap for ω0 names the misconception.
fn omega0_trap_question() -> (resonance::practice::Question, f64) {
    use resonance::practice::question::{Misconception, Trap};
    use resonance::practice::{Answer, Topic, build};
    let mut q = build(Topic::ResonantFrequency, &Params::airplane_w());
    let w0 = q.analysis().omega0;
    q.traps.insert(
        0,
        Trap {
            answer: Answer::Numbers(vec![w0]),
            explanation: "That is ω0: the peak of A(ω) sits below it.".to_string(),
            misconception: Some(Misconception::NaturalForResonant),
        },
    );
    (q, w0)
}

/// Practice's marks count the misconceptions they name (once per question, however many
/// tries), the record lists them with the count, and the second meeting brings the topic
/// back at once where the first left it to the schedule.
#[test]
fn a_misconception_met_twice_in_practice_is_counted_and_brings_its_topic_back() {
    use resonance::practice::Topic;
    let mut a = clocked();
    let t0 = practice(&a).clock.wall();
    let (q, w0) = omega0_trap_question();
    practice_mut(&mut a).session.set_question(q.clone());
    // The same trap twice on one question is one meeting.
    for _ in 0..2 {
        typed(&mut a, &w0.to_string());
        key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
        assert!(screen(&a).contains("ω0"));
        for _ in 0..w0.to_string().chars().count() {
            key(&mut a, KeyCode::Backspace, KeyModifiers::NONE);
        }
    }
    assert_eq!(practice(&a).store.times_met("natural_for_resonant"), 1);
    // Moving on grades the question wrong: FSRS brings it back in a minute, not now.
    key(&mut a, KeyCode::Char('n'), KeyModifiers::CONTROL);
    let due = practice(&a).store.memories()[&Topic::ResonantFrequency].due;
    assert_eq!((due - t0).num_minutes(), 1);
    // Met again on another question: due now.
    practice_mut(&mut a).session.set_question(q);
    typed(&mut a, &w0.to_string());
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    let store = &practice(&a).store;
    assert_eq!(store.times_met("natural_for_resonant"), 2);
    assert_eq!(store.memories()[&Topic::ResonantFrequency].due, t0);
    assert_eq!(
        store.misconceptions_met(),
        vec![("natural_for_resonant".to_string(), 2)]
    );
    key(&mut a, KeyCode::Char('o'), KeyModifiers::CONTROL);
    let s = screen(&a);
    assert!(s.contains("Misconceptions met: ω0 given for ω_r ×2"), "{s}");
}

/// A failure to save is shown over the bottom rows of the screen, whatever it shows, until
/// the next key; after it, "not saved" stays at the right of the top row.
#[test]
fn a_failure_to_save_is_shown_where_the_student_looks_in_every_mode() {
    use resonance::practice::ProgressStore;
    let dir = std::env::temp_dir().join(format!("resonance-tui-unsaved-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let (store, warnings) =
        ProgressStore::open(dir.join("resonance").join("progress.json")).unwrap();
    // Then a file where the progress folder should be: every save fails.
    std::fs::write(dir.join("resonance"), "not a folder").unwrap();
    let mut a = App::new(
        lessons::builtin().unwrap(),
        Params::airplane_w(),
        0,
        Look::default(),
    );
    a.practice = Some(Box::new(resonance::tui::practice::Practice::new(
        141, store, warnings,
    )));
    a.mode = Mode::Practice;
    update(&mut a, Action::Resize(80, 24));
    let q = a.practice.as_ref().unwrap().session.current().clone();
    typed(&mut a, &answer_text(&q));
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    let rows: Vec<String> = screen(&a).lines().map(str::to_string).collect();
    let bottom = rows[21..].join(" ");
    assert!(
        bottom.contains("not saved: cannot create the folder of progress file"),
        "{}",
        rows.join("\n")
    );
    // The next key clears it; the title bar keeps saying so.
    key(&mut a, KeyCode::Char('n'), KeyModifiers::CONTROL);
    let s = screen(&a);
    assert!(!s.contains("cannot create the folder"), "{s}");
    assert!(s.lines().next().unwrap().ends_with("not saved"), "{s}");
    // The same failure again is not alerted again.
    let q = a.practice.as_ref().unwrap().session.current().clone();
    typed(&mut a, &answer_text(&q));
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    assert!(!screen(&a).contains("cannot create the folder"));

    // Over the lessons, the value box, the checkpoint and the help alike.
    let alert = "not saved: the disk is full";
    key(&mut a, KeyCode::Esc, KeyModifiers::NONE);
    for (how, keys) in [
        ("a lesson", &[][..]),
        ("the value box", &[KeyCode::Enter][..]),
        ("the checkpoint", &[KeyCode::Esc, KeyCode::Char('c')][..]),
        (
            "the help",
            &[KeyCode::Esc, KeyCode::Esc, KeyCode::Char('?')][..],
        ),
    ] {
        for &k in keys {
            key(&mut a, k, KeyModifiers::NONE);
        }
        a.alert = Some(alert.to_string());
        let rows: Vec<String> = screen(&a).lines().map(str::to_string).collect();
        assert!(
            rows[21..].iter().any(|r| r.contains(alert)),
            "{how}:\n{}",
            rows.join("\n")
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

// ---- The answer line is the value box's editor ----

/// Every editing key, in a sequence a student might press: the answer line ends with
/// the same text and cursor as the parameter value box given the same keys.
#[test]
fn the_answer_line_edits_exactly_as_the_value_box_does() {
    use KeyCode::*;
    let c = KeyModifiers::CONTROL;
    let n = KeyModifiers::NONE;
    let presses: Vec<(KeyCode, KeyModifiers)> = ["c1 = 0.1128, c2 = -1.58"]
        .iter()
        .flat_map(|s| s.chars().map(|ch| (Char(ch), n)))
        .chain([
            (Left, n),
            (Left, n),
            (Backspace, n),
            (Char('7'), n),
            (Home, n),
            (Delete, n),
            (Char('C'), n),
            (Char('e'), c),
            (Char('w'), c),
            (Char('b'), c),
            (Char('a'), c),
            (Char('f'), c),
            (Char('f'), c),
            (Char('d'), c),
            (Char('h'), c),
            (Char('k'), c),
            (Char('x'), n),
            (End, n),
            (Right, n),
        ])
        // A word at a time: Alt-B, Ctrl-←, Alt-F, Ctrl-→, Alt-D, Alt-Backspace.
        .chain(" 2.65t - 1.21".chars().map(|ch| (Char(ch), n)))
        .chain([
            (Char('b'), KeyModifiers::ALT),
            (Left, c),
            (Char('f'), KeyModifiers::ALT),
            (Right, c),
            (Home, n),
            (Char('d'), KeyModifiers::ALT),
            (End, n),
            (Backspace, KeyModifiers::ALT),
        ])
        .collect();
    let mut value = App::new(
        lessons::builtin().unwrap(),
        Params::airplane_w(),
        0,
        Look::default(),
    );
    key(&mut value, Enter, n);
    let mut answer = app();
    let question = practice(&answer).session.current().prompt.clone();
    for &(code, m) in &presses {
        key(&mut value, code, m);
        key(&mut answer, code, m);
        let Mode::Edit { line, .. } = &value.mode else {
            panic!("the value box closed: {:?}", value.mode)
        };
        assert_eq!(&practice(&answer).input, line, "after {code:?} {m:?}");
    }
    assert_eq!(practice(&answer).input.text(), " 2.65t - ");
    assert_eq!(practice(&answer).session.current().prompt, question);
    // Ctrl-U from the end clears both.
    key(&mut answer, Char('u'), c);
    assert!(practice(&answer).input.is_empty());
}

/// After a wrong answer the text stays, its cursor where it was, and is fixed in place:
/// ← to the sign, one key, Enter.
#[test]
fn a_wrong_answer_stays_in_the_line_to_be_edited_in_place() {
    use resonance::practice::{Topic, build};
    let q = build(Topic::ResonantFrequency, &Params::airplane_w());
    let resonance::practice::Answer::Numbers(v) = &q.answer else {
        panic!("{:?}", q.answer)
    };
    let right = v[0];
    let mut a = with_question(q);
    // The right size with the wrong sign, and a unit after it.
    typed(&mut a, &format!("-{right:.4} rad/s"));
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    assert!(screen(&a).contains("Not right"), "{}", screen(&a));
    assert_eq!(practice(&a).input.text(), format!("-{right:.4} rad/s"));
    key(&mut a, KeyCode::Home, KeyModifiers::NONE);
    key(&mut a, KeyCode::Delete, KeyModifiers::NONE);
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    let s = screen(&a);
    assert!(s.contains("Right"), "{s}");
}

/// The Practice commands sit on keys no shell edits with: Ctrl-G gives the weakest
/// topic, Ctrl-X the exam setup, Ctrl-O the record, and Ctrl-W only ever deletes.
#[test]
fn practice_commands_moved_off_the_editing_keys() {
    let mut a = app();
    let number = practice(&a).session.number();
    for _ in 0..3 {
        key(&mut a, KeyCode::Char('w'), KeyModifiers::CONTROL);
    }
    assert_eq!(
        practice(&a).session.number(),
        number,
        "Ctrl-W loaded a question"
    );
    key(&mut a, KeyCode::Char('g'), KeyModifiers::CONTROL);
    assert!(screen(&a).contains("a first question on"), "{}", screen(&a));
    key(&mut a, KeyCode::Char('o'), KeyModifiers::CONTROL);
    assert!(screen(&a).contains("Your record"), "{}", screen(&a));
    key(&mut a, KeyCode::Esc, KeyModifiers::NONE);
    key(&mut a, KeyCode::Char('x'), KeyModifiers::CONTROL);
    assert!(practice(&a).setup.is_some());
    // In the setup ← → change the length; Esc puts it away, and ← moves the cursor again.
    key(&mut a, KeyCode::Right, KeyModifiers::NONE);
    assert_eq!(practice(&a).setup.unwrap().questions, 6);
    key(&mut a, KeyCode::Esc, KeyModifiers::NONE);
    typed(&mut a, "12");
    key(&mut a, KeyCode::Left, KeyModifiers::NONE);
    typed(&mut a, "3");
    assert_eq!(practice(&a).input.text(), "132");
}

// ---- The record explains itself ----

/// A review counts its questions from 1, as practice does.
#[test]
fn a_review_starts_at_question_1_and_counts_on() {
    use resonance::practice::Topic;
    use resonance::practice::records::schedule::Grade;
    let mut a = clocked();
    let t0 = practice(&a).clock.wall();
    for &t in Topic::ALL.iter() {
        practice_mut(&mut a).store.review(t, Grade::Wrong, t0);
    }
    practice_mut(&mut a).clock.advance(Duration::from_secs(600));
    key(&mut a, KeyCode::Char('r'), KeyModifiers::CONTROL);
    let s = screen(&a);
    assert!(s.contains("Question 1 ·") && s.contains("· review"), "{s}");
    let answer = answer_text(practice(&a).session.current());
    typed(&mut a, &answer);
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    assert!(screen(&a).contains("Question 2 ·"), "{}", screen(&a));
}

/// One right answer: the record gives the level in words beside its number and says
/// what the scale means and how a topic rises on it.
#[test]
fn the_record_says_what_its_mastery_means() {
    let mut a = clocked();
    let answer = answer_text(practice(&a).session.current());
    typed(&mut a, &answer);
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    key(&mut a, KeyCode::Char('o'), KeyModifiers::CONTROL);
    let s = screen(&a);
    let standing = practice(&a)
        .store
        .standings(practice(&a).clock.wall())
        .into_iter()
        .find(|s| s.tried)
        .unwrap();
    assert!(
        s.contains(&format!("{} {}", standing.mastery, standing.level())),
        "{s}"
    );
    assert!(
        s.contains("weak under 25") && s.contains("One right answer only starts a"),
        "{s}"
    );
    snap!("practice_record_explained", s);
}

/// At 80×24 a long record scrolls, saying what is above and below, and every line of it
/// can be brought into view.
#[test]
fn a_long_record_scrolls_at_80_by_24() {
    use resonance::practice::Topic;
    use resonance::practice::records::schedule::Grade;
    let mut a = clocked();
    let t0 = practice(&a).clock.wall();
    for &t in Topic::ALL.iter() {
        practice_mut(&mut a)
            .store
            .review(t, Grade::RightFirstTime, t0);
    }
    key(&mut a, KeyCode::Char('o'), KeyModifiers::CONTROL);
    let top = screen(&a);
    assert!(top.contains("↓ PgDn: more below"), "{top}");
    assert!(top.contains("natural frequency"), "{top}");
    // Paging down reaches the end: the notes under the table.
    for _ in 0..20 {
        key(&mut a, KeyCode::PageDown, KeyModifiers::NONE);
    }
    let end = screen(&a);
    assert!(end.contains("↑ PgUp: more above"), "{end}");
    assert!(end.contains("not saved"), "{end}");
    // The table's head has scrolled out of view.
    assert!(!end.contains("tried 1st know"), "{end}");
    assert!(top.contains("tried 1st know"), "{top}");
    // Back to the top, and the question keeps its own place.
    key(&mut a, KeyCode::Up, KeyModifiers::NONE);
    assert!(
        screen(&a).contains("more above and below"),
        "{}",
        screen(&a)
    );
    key(&mut a, KeyCode::Esc, KeyModifiers::NONE);
    assert!(screen(&a).contains("Question 1 ·"), "{}", screen(&a));
}

/// In a round of short questions, an answer typed and not handed in stays in its line
/// when the student moves on with Ctrl-N and back with Ctrl-P, and is marked when the
/// round is handed in.
#[test]
fn a_short_question_s_typed_answer_survives_ctrl_n_and_ctrl_p_and_is_marked() {
    let mut a = clocked();
    practice_mut(&mut a).start_exam_with(2, 5, ExamKind::Short);
    let q = current_exam_question(&a);
    let right = answer_text(&q);
    typed(&mut a, &right);
    key(&mut a, KeyCode::Char('n'), KeyModifiers::CONTROL);
    assert_eq!(
        practice(&a).input.text(),
        "",
        "the second question's line is its own"
    );
    key(&mut a, KeyCode::Char('p'), KeyModifiers::CONTROL);
    assert_eq!(practice(&a).input.text(), right);
    key(&mut a, KeyCode::Char('n'), KeyModifiers::CONTROL);
    key(&mut a, KeyCode::Char('n'), KeyModifiers::CONTROL);
    let result = practice(&a)
        .exam
        .as_ref()
        .unwrap()
        .result()
        .cloned()
        .unwrap();
    assert_eq!(result.marks[0].given.as_deref(), Some(right.trim()));
    assert!(result.marks[0].correct, "{:?}", result.marks[0]);
    assert_eq!(result.marks[1].given, None);
}

/// A single question takes the keys a question in parts uses for a hint and a worked
/// solution, Ctrl-T and Ctrl-S, as well as Tab and Shift+Tab; the footer names Ctrl-T
/// and Ctrl-S, as it does for a question in parts.
#[test]
fn ctrl_t_and_ctrl_s_give_a_single_question_s_hint_and_worked_solution() {
    let mut a = app();
    let footer = |a: &App| {
        let s = screen(a);
        s.lines().rev().take(2).collect::<Vec<_>>().join("\n")
    };
    let f = footer(&a);
    assert!(
        f.contains("Ctrl-T hint") && f.contains("Ctrl-S solution"),
        "{f}"
    );
    assert!(!f.contains("Tab hint"), "{f}");
    assert!(
        screen(&a).contains("Stuck? Ctrl-T gives a hint (3 left)."),
        "{}",
        screen(&a)
    );
    key(&mut a, KeyCode::Char('t'), KeyModifiers::CONTROL);
    let s = screen(&a);
    assert!(s.contains("Hint 1") && !s.contains("Hint 2"), "{s}");
    // Tab still gives the next one.
    key(&mut a, KeyCode::Tab, KeyModifiers::NONE);
    assert!(screen(&a).contains("Hint 2"), "{}", screen(&a));
    assert_eq!(practice(&a).session.score().hints_used, 2);
    key(&mut a, KeyCode::Char('s'), KeyModifiers::CONTROL);
    let s = screen(&a);
    assert!(s.contains("Worked solution"), "{s}");
    assert!(practice(&a).session.solution().is_some());
}
