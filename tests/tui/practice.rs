//! The Practice screen inside the tutor: reached with x, answers checked, hints and the
//! worked solution shown, the score kept; snapshots of each state, read by eye.

use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use resonance::lessons;
use resonance::model::Params;
use resonance::tui::input::action_for;
use resonance::tui::{Action, App, Look, Mode, update};

fn app() -> App {
    let mut app = App::new(
        lessons::builtin().unwrap(),
        Params::airplane_w(),
        0,
        Look::default(),
    );
    // A fixed seed and no file: the same questions every run, nothing written.
    app.open_practice(7, true);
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

macro_rules! snap {
    ($name:expr, $text:expr) => {
        insta::with_settings!({snapshot_path => "../../snapshots", prepend_module_to_snapshot => false, omit_expression => true}, {
            insta::assert_snapshot!($name, $text);
        })
    };
}

/// The expected answer typed the way a student would.
fn answer_text(q: &resonance::practice::question::Question) -> String {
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
    assert!(first.contains("seed 7"), "the seed is on screen:\n{first}");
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
    assert!(a.current_lesson().unwrap().file.contains("09-steady-state"));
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
    a.open_practice(7, true);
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
    a.open_practice(7, true);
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
    key(&mut a, KeyCode::Char('e'), KeyModifiers::CONTROL);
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
    assert!(s.contains("Exam round marked: 5/5"), "{s}");
    // Enter, as the screen says, goes back to practice with hints.
    key(&mut a, KeyCode::Enter, KeyModifiers::NONE);
    assert!(a.practice.as_ref().unwrap().exam.is_none());
}

#[test]
fn skipping_past_the_last_exam_question_hands_the_round_in() {
    let mut a = app();
    key(&mut a, KeyCode::Char('e'), KeyModifiers::CONTROL);
    for _ in 0..resonance::tui::practice::EXAM_QUESTIONS {
        update(&mut a, Action::NextQuestion);
    }
    let s = screen(&a);
    assert!(s.contains("Exam round marked: 0/5"), "{s}");
    assert!(s.contains("(no answer)"), "{s}");
}

/// An exam round is marked without help: Ctrl-L does not leave it for a lesson (nor load
/// another question's wing), and says why.
#[test]
fn ctrl_l_is_refused_during_an_exam_round() {
    let mut a = app();
    let before = a.params;
    key(&mut a, KeyCode::Char('e'), KeyModifiers::CONTROL);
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
    assert!(s.contains("1+1+7_"), "{s}");
    typed(&mut a, &"9".repeat(200));
    let p = a.practice.as_ref().unwrap();
    assert_eq!(p.input.chars().count(), resonance::tui::state::MAX_ANSWER);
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
    a.open_practice(7, true);
    key(&mut a, KeyCode::Tab, KeyModifiers::NONE);
    key(&mut a, KeyCode::BackTab, KeyModifiers::NONE);
    let s = screen(&a);
    let odd: String = s
        .chars()
        .filter(|&c| c != '\n' && !(' '..='~').contains(&c))
        .collect();
    assert!(odd.is_empty(), "non-ASCII {odd:?} in\n{s}");
}
