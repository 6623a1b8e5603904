//! Snapshots of the tutor's screens, rendered into a TestBackend and stored under the
//! top-level `snapshots/` folder. Each one was read by eye before it was accepted.

use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use resonance::lessons;
use resonance::model::{Params, SETUPS};
use resonance::tui::input::action_for;
use resonance::tui::{Action, App, Look, update};

fn app_with(params: Params, lesson: usize, look: Look) -> App {
    let mut app = App::new(lessons::builtin().unwrap(), params, lesson, look);
    update(&mut app, Action::Resize(80, 24));
    app
}

fn screen(app: &mut App, w: u16, h: u16) -> String {
    update(app, Action::Resize(w, h));
    let mut terminal = Terminal::new(TestBackend::new(w, h)).unwrap();
    terminal.draw(|f| f.render_widget(&*app, f.area())).unwrap();
    let buf = terminal.backend().buffer();
    let mut out = String::new();
    for y in 0..h {
        let mut line = String::new();
        for x in 0..w {
            line.push_str(buf[(x, y)].symbol());
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

fn keys(app: &mut App, codes: &[KeyCode]) {
    for &code in codes {
        if let Some(action) = action_for(&app.mode, KeyEvent::new(code, KeyModifiers::NONE)) {
            update(app, action);
        }
    }
}

macro_rules! snap {
    ($name:expr, $text:expr) => {
        insta::with_settings!({
            snapshot_path => "../../snapshots",
            prepend_module_to_snapshot => false,
            omit_expression => true,
        }, {
            insta::assert_snapshot!($name, $text);
        })
    };
}

/// Setup names as file-name slugs.
fn slug(name: &str) -> String {
    name.to_lowercase()
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect::<String>()
        .split('_')
        .filter(|s| !s.is_empty())
        .collect::<Vec<_>>()
        .join("_")
}

#[test]
fn every_lesson_with_airplane_w() {
    for lesson in 0..10 {
        for (w, h) in [(80, 24), (120, 40)] {
            let mut app = app_with(Params::airplane_w(), lesson, Look::default());
            snap!(
                format!("lesson{:02}_airplane_w_{w}x{h}", lesson + 1),
                screen(&mut app, w, h)
            );
        }
    }
}

#[test]
fn lessons_4_to_9_under_each_other_setup() {
    for setup in &SETUPS[1..] {
        for lesson in 3..9 {
            let mut app = app_with(setup.params, lesson, Look::default());
            snap!(
                format!("lesson{:02}_{}_80x24", lesson + 1, slug(setup.name)),
                screen(&mut app, 80, 24)
            );
        }
    }
}

#[test]
fn ascii_lessons_5_to_7() {
    let look = Look {
        ascii: true,
        no_color: true,
    };
    for lesson in 4..7 {
        let mut app = app_with(Params::airplane_w(), lesson, look);
        let text = screen(&mut app, 80, 24);
        let odd: String = text
            .chars()
            .filter(|&c| c != '\n' && !(' '..='~').contains(&c))
            .collect();
        assert!(odd.is_empty(), "non-ASCII {odd:?} on lesson {}", lesson + 1);
        snap!(format!("lesson{:02}_ascii_80x24", lesson + 1), text);
    }
}

#[test]
fn phase_triangle_turns_obtuse_above_omega0() {
    let params = Params {
        omega: 4.0,
        ..Params::airplane_w()
    };
    let mut app = app_with(params, 4, Look::default());
    let text = screen(&mut app, 80, 24);
    assert!(text.contains("φ > 90°"), "{text}");
    snap!("flow_phase_triangle_obtuse_80x24", text);
}

#[test]
fn flow_stepping_damping_across_critical() {
    let mut app = app_with(Params::airplane_w(), 6, Look::default());
    keys(&mut app, &[KeyCode::Char('j'), KeyCode::Char('j')]);
    for _ in 0..35 {
        keys(&mut app, &[KeyCode::Right]);
    }
    assert_eq!(app.params.damping, 5300.0);
    snap!("flow_damping_5300_underdamped", screen(&mut app, 80, 24));
    keys(&mut app, &[KeyCode::Right]);
    snap!("flow_damping_5400_critical", screen(&mut app, 80, 24));
    keys(&mut app, &[KeyCode::Right]);
    snap!("flow_damping_5500_overdamped", screen(&mut app, 80, 24));
}

#[test]
fn flow_typing_an_invalid_value() {
    let mut app = app_with(Params::airplane_w(), 0, Look::default());
    keys(
        &mut app,
        &[
            KeyCode::Char('j'),
            KeyCode::Char('j'),
            KeyCode::Enter,
            KeyCode::Char('-'),
            KeyCode::Char('3'),
        ],
    );
    snap!("flow_edit_typing", screen(&mut app, 80, 24));
    keys(&mut app, &[KeyCode::Enter]);
    let text = screen(&mut app, 80, 24);
    assert!(text.contains("error"), "{text}");
    snap!("flow_edit_invalid", text);
}

#[test]
fn flow_overlays() {
    let mut app = app_with(Params::airplane_w(), 0, Look::default());
    keys(&mut app, &[KeyCode::Char('?')]);
    snap!("flow_help_overlay", screen(&mut app, 80, 24));
    keys(&mut app, &[KeyCode::Esc, KeyCode::Char('t')]);
    snap!("flow_contents_overlay", screen(&mut app, 80, 24));
    keys(&mut app, &[KeyCode::Esc, KeyCode::Char('s')]);
    snap!("flow_setups_overlay", screen(&mut app, 80, 24));
    keys(&mut app, &[KeyCode::Esc, KeyCode::Char('y')]);
    snap!("flow_command_overlay", screen(&mut app, 80, 24));
}

#[test]
fn flow_terminal_too_small() {
    let mut app = app_with(Params::airplane_w(), 0, Look::default());
    let text = screen(&mut app, 50, 12);
    assert!(text.contains("terminal too small (need 64×20"), "{text}");
    snap!("flow_too_small_50x12", text);
    // And back to a usable size: the lesson is drawn again.
    let text = screen(&mut app, 80, 24);
    assert!(text.contains("Resonance and the wing"), "{text}");
}

#[test]
fn tiny_and_odd_sizes_never_panic() {
    let mut app = app_with(Params::airplane_w(), 5, Look::default());
    for (w, h) in [
        (1, 1),
        (2, 1),
        (63, 19),
        (64, 20),
        (64, 19),
        (300, 100),
        (200, 60),
    ] {
        let _ = screen(&mut app, w, h);
    }
}

/// The footer names the keys of the moment at 80 columns, in whole words: scrolling on
/// a lesson, the speed keys while the animation plays.
#[test]
fn footer_names_the_keys_of_the_moment() {
    let mut app = app_with(Params::airplane_w(), 8, Look::default());
    let text = screen(&mut app, 80, 24);
    let footer = text.lines().nth(23).unwrap_or_default();
    for key in ["?help", "q quit", "PgDn scroll", "Space play"] {
        assert!(footer.contains(key), "{key:?} missing from {footer:?}");
    }
    assert!(!footer.contains('~'), "a key cut in half: {footer:?}");
    keys(&mut app, &[KeyCode::Char(' ')]);
    let text = screen(&mut app, 80, 24);
    let footer = text.lines().nth(23).unwrap_or_default();
    assert!(footer.contains("+- speed"), "{footer:?}");
    assert!(footer.contains("▶ t = "), "{footer:?}");
}

/// A tutor on lesson `n` whose checkpoint answers go to a store in memory.
fn checkpoint_app(n: usize) -> App {
    let mut app = app_with(Params::airplane_w(), n - 1, Look::default());
    app.checkpoints.store = Some(resonance::practice::ProgressStore::in_memory());
    app
}

/// Lets a checkpoint's change glide all the way, frame by frame.
fn settle(app: &mut App) {
    for _ in 0..resonance::tui::checkpoint::GLIDE_STEPS {
        update(app, Action::Clock);
    }
}

#[test]
fn snapshot_checkpoint_open_right_and_wrong() {
    let mut app = checkpoint_app(6);
    keys(&mut app, &[KeyCode::Char('c')]);
    snap!("checkpoint_open", screen(&mut app, 80, 24));
    keys(&mut app, &[KeyCode::Char('a')]);
    settle(&mut app);
    snap!("checkpoint_right", screen(&mut app, 80, 24));
    let mut app = checkpoint_app(6);
    keys(&mut app, &[KeyCode::Char('c'), KeyCode::Char('b')]);
    settle(&mut app);
    snap!("checkpoint_wrong", screen(&mut app, 80, 24));
}

#[test]
fn a_checkpoint_changes_the_wing_only_after_the_answer_and_r_undoes_it() {
    let w = Params::airplane_w();
    let mut app = checkpoint_app(6);
    keys(&mut app, &[KeyCode::Char('c')]);
    // Open, nothing has moved yet; Enter alone does not answer a choice.
    keys(&mut app, &[KeyCode::Enter, KeyCode::Char('z')]);
    assert_eq!(app.params, w);
    assert!(screen(&mut app, 80, 24).contains("press a letter, a to c"));
    keys(&mut app, &[KeyCode::Char('b')]);
    // The change glides: half way through, the damping and the peak are half way too.
    assert_eq!(app.params, w);
    for _ in 0..resonance::tui::checkpoint::GLIDE_STEPS / 2 {
        update(&mut app, Action::Clock);
    }
    assert_eq!(app.params.damping, 1.5 * w.damping);
    let mid = app.analysis.resonance.omega_r().unwrap();
    assert!(1.0 < mid && mid < 2.645, "{mid}");
    settle(&mut app);
    assert_eq!(app.params.damping, 2.0 * w.damping);
    let shown = screen(&mut app, 80, 24);
    // The new peak, from a search of A(ω) in the changed wing, is what the box reports.
    let peak = (1..=30000)
        .map(|i| f64::from(i) * 1e-4)
        .max_by(|&p, &q| {
            let a = |om| app.analysis.amplitude_at(om).unwrap();
            a(p).total_cmp(&a(q))
        })
        .unwrap();
    assert!((peak - 1.0).abs() < 1e-3, "{peak}");
    assert!(shown.contains("ω_r 2.646 → 1 "), "{shown}");
    assert!(
        shown.contains("Misconception (natural_for_resonant)"),
        "{shown}"
    );
    assert!(
        shown.contains("See the paragraph “Keep three frequencies apart"),
        "{shown}"
    );
    keys(&mut app, &[KeyCode::Char('r')]);
    assert_eq!(app.params, w);
    assert!(screen(&mut app, 80, 24).contains("Undone with r"));
    keys(&mut app, &[KeyCode::Esc]);
    assert_eq!(app.mode, resonance::tui::Mode::Normal);
    // A second answer, now right, is shown but the first stays recorded.
    keys(&mut app, &[KeyCode::Char('c'), KeyCode::Char('a')]);
    // Any key lands a gliding change at once.
    keys(&mut app, &[KeyCode::Char('x')]);
    assert_eq!(app.params.damping, 2.0 * w.damping);
    assert!(screen(&mut app, 80, 24).contains("first answer to this checkpoint is the one kept"));
    let store = app.checkpoints.store.as_ref().unwrap();
    let first = &store.checkpoints()["resonant-frequency"];
    assert!(!first.right);
    assert_eq!(first.misconception.as_deref(), Some("natural_for_resonant"));
    // Met once, it is not yet a reason to review (see the next test).
    assert!(
        !store
            .memories()
            .contains_key(&resonance::practice::Topic::ResonantFrequency)
    );
}

#[test]
fn a_typed_prediction_is_read_like_a_practice_answer() {
    let mut app = checkpoint_app(7);
    keys(&mut app, &[KeyCode::Char('c')]);
    for c in "2 sqrt(900*8100)".chars() {
        keys(&mut app, &[KeyCode::Char(c)]);
    }
    assert_eq!(app.params, Params::airplane_w());
    keys(&mut app, &[KeyCode::Enter]);
    settle(&mut app);
    let shown = screen(&mut app, 80, 24);
    assert!(shown.contains("(right)"), "{shown}");
    assert_eq!(app.params.damping, 5400.0);
    assert!(
        shown.contains("case underdamped → critically damped"),
        "{shown}"
    );
}

/// The right-hand column of a rendered screen, row by row (the text pane starts at the
/// panel's edge), trimmed.
fn right_pane(screen: &str) -> Vec<String> {
    screen
        .lines()
        .map(|l| l.chars().skip(26).collect::<String>().trim().to_string())
        .collect()
}

/// At 80×24 every lesson shows at least 14 rows of its text at once, in order, from
/// the row under the header.
#[test]
fn every_lesson_shows_fourteen_rows_of_text_at_80x24() {
    let count = lessons::builtin().unwrap().len();
    for lesson in 0..count {
        let mut app = app_with(Params::airplane_w(), lesson, Look::default());
        let shown = screen(&mut app, 80, 24);
        let pane = right_pane(&shown);
        let text = resonance::tui::view::text_lines(&app, 54);
        assert!(
            text.len() >= 14,
            "lesson {} is long enough to test",
            lesson + 1
        );
        let matching = text
            .iter()
            .zip(&pane[1..])
            .take_while(|((l, _), row)| l.trim() == row.as_str())
            .count();
        assert!(
            matching >= 14,
            "lesson {}: {matching} rows of text\n{shown}",
            lesson + 1
        );
    }
}

/// Lesson 1 from its top to its "Try this" with PgDn alone, in at most 4 keys, with every
/// line of the text on screen at some point on the way (pages overlap, never skip).
#[test]
fn lesson_one_reads_to_its_try_this_in_four_keys() {
    let mut app = app_with(Params::airplane_w(), 0, Look::default());
    let text: Vec<String> = resonance::tui::view::text_lines(&app, 54)
        .into_iter()
        .map(|(l, _)| l.trim().to_string())
        .collect();
    let mut seen = vec![false; text.len()];
    let mut keys_pressed = 0;
    loop {
        let shown = screen(&mut app, 80, 24);
        let pane = right_pane(&shown);
        let top = usize::from(app.scroll);
        for (i, line) in text.iter().enumerate().skip(top).take(14) {
            assert_eq!(pane[1 + i - top], *line, "line {i} at scroll {top}");
            seen[i] = true;
        }
        if shown.contains("Try this") {
            break;
        }
        assert!(keys_pressed < 4, "no Try this after 4 PgDn\n{shown}");
        keys(&mut app, &[KeyCode::PageDown]);
        keys_pressed += 1;
    }
    let try_at = text.iter().position(|l| l.starts_with("Try this")).unwrap();
    assert!(
        seen[..=try_at].iter().all(|&s| s),
        "a line skipped: {seen:?}"
    );
}

/// A misconception a checkpoint reveals for the first time is recorded, not yet a reason
/// to review; met a second time (here: once before in Practice's marks) it brings its
/// topic back for review at once, however far off the schedule had put it.
#[test]
fn a_checkpoint_brings_a_topic_back_when_its_misconception_repeats() {
    use resonance::practice::Topic;
    use resonance::practice::schedule::Grade;
    let now = chrono::Utc::now();
    let topic = Topic::ResonantFrequency;
    // Once: recorded, and the topic's schedule is left alone.
    let mut app = checkpoint_app(6);
    keys(&mut app, &[KeyCode::Char('c'), KeyCode::Char('b')]);
    settle(&mut app);
    let store = app.checkpoints.store.as_ref().unwrap();
    assert_eq!(store.times_met("natural_for_resonant"), 1);
    assert!(
        !store.memories().contains_key(&topic),
        "reviewed after one meeting"
    );
    // Twice: a topic known well (next due weeks away) is due now.
    let mut app = checkpoint_app(6);
    let store = app.checkpoints.store.as_mut().unwrap();
    for days in [60, 50, 30] {
        store.review(
            topic,
            Grade::RightFirstTime,
            now - chrono::Duration::days(days),
        );
    }
    let before = store.memories()[&topic];
    assert!(before.due > now + chrono::Duration::days(7), "{before:?}");
    store.record_misconception("natural_for_resonant");
    keys(&mut app, &[KeyCode::Char('c'), KeyCode::Char('b')]);
    settle(&mut app);
    let store = app.checkpoints.store.as_ref().unwrap();
    assert_eq!(store.times_met("natural_for_resonant"), 2);
    let after = store.memories()[&topic];
    assert!(after.due <= chrono::Utc::now(), "{after:?}");
    assert_eq!(after.lapses, before.lapses + 1, "graded as a wrong attempt");
}
