//! Every key in the tutor's table, from KeyEvent through Action to the state a student sees,
//! with no terminal involved.

use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyModifiers};
use resonance::lessons;
use resonance::model::{DampingCase, Param, Params, SETUPS};
use resonance::tui::input::action_for;
use resonance::tui::{App, Look, Mode, update};

fn app() -> App {
    App::new(
        lessons::builtin().unwrap(),
        Params::airplane_w(),
        0,
        Look::default(),
    )
}

fn press(app: &mut App, code: KeyCode) {
    press_mod(app, code, KeyModifiers::NONE);
}

fn press_mod(app: &mut App, code: KeyCode, modifiers: KeyModifiers) {
    let key = KeyEvent::new(code, modifiers);
    if let Some(action) = action_for(&app.mode, key) {
        update(app, action);
    }
}

fn chars(app: &mut App, s: &str) {
    for c in s.chars() {
        press(app, KeyCode::Char(c));
    }
}

#[test]
fn arrows_and_vim_keys_choose_a_parameter() {
    let mut a = app();
    assert_eq!(a.selected, Param::Mass);
    press(&mut a, KeyCode::Down);
    assert_eq!(a.selected, Param::Stiffness);
    press(&mut a, KeyCode::Char('j'));
    assert_eq!(a.selected, Param::Damping);
    press(&mut a, KeyCode::Up);
    assert_eq!(a.selected, Param::Stiffness);
    press(&mut a, KeyCode::Char('k'));
    assert_eq!(a.selected, Param::Mass);
    press(&mut a, KeyCode::Up);
    assert_eq!(a.selected, Param::V0, "the choice wraps around");
}

#[test]
fn fine_and_coarse_steps_move_the_value_and_every_number() {
    let mut a = app();
    chars(&mut a, "jj"); // damping
    press(&mut a, KeyCode::Right);
    assert_eq!(a.params.damping, 1900.0);
    assert_eq!(a.analysis.params.damping, 1900.0, "analysis follows");
    press(&mut a, KeyCode::Char('l'));
    assert_eq!(a.params.damping, 2000.0);
    press(&mut a, KeyCode::Left);
    press(&mut a, KeyCode::Char('h'));
    assert_eq!(a.params.damping, 1800.0);
    press_mod(&mut a, KeyCode::Right, KeyModifiers::SHIFT);
    assert_eq!(
        a.params.damping, 2000.0,
        "coarse steps land on round numbers"
    );
    press(&mut a, KeyCode::Char('L'));
    assert_eq!(a.params.damping, 3000.0);
    press(&mut a, KeyCode::Char('H'));
    press_mod(&mut a, KeyCode::Left, KeyModifiers::SHIFT);
    assert_eq!(a.params.damping, 1000.0);
}

#[test]
fn stepping_damping_up_reaches_critical_then_overdamped() {
    let mut a = app();
    chars(&mut a, "jj");
    let mut seen = Vec::new();
    for _ in 0..40 {
        press(&mut a, KeyCode::Right);
        seen.push(a.analysis.case());
    }
    assert_eq!(a.params.damping, 5800.0);
    assert!(seen.contains(&DampingCase::Underdamped));
    assert!(
        seen.contains(&DampingCase::CriticallyDamped),
        "5400 is hit exactly"
    );
    assert_eq!(a.analysis.case(), DampingCase::Overdamped);
}

#[test]
fn steps_stop_at_the_rules() {
    let mut a = app();
    chars(&mut a, "jj");
    for _ in 0..5 {
        press(&mut a, KeyCode::Char('H'));
    }
    assert_eq!(a.params.damping, 0.0, "damping clamps at 0");
    assert_eq!(a.analysis.case(), DampingCase::Undamped);
    let mut a = app();
    for _ in 0..20 {
        press(&mut a, KeyCode::Char('H'));
    }
    assert!(a.params.mass > 0.0, "mass never reaches 0");
    assert!(
        a.status.as_deref().unwrap_or("").contains("mass"),
        "{:?}",
        a.status
    );
}

#[test]
fn enter_types_an_exact_value_and_esc_cancels() {
    let mut a = app();
    chars(&mut a, "jjjj"); // omega
    press(&mut a, KeyCode::Enter);
    assert!(matches!(a.mode, Mode::Edit { .. }));
    chars(&mut a, "3.5");
    press(&mut a, KeyCode::Backspace);
    chars(&mut a, "25");
    press(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Normal);
    assert_eq!(a.params.omega, 3.25);

    press(&mut a, KeyCode::Enter);
    chars(&mut a, "9");
    press(&mut a, KeyCode::Esc);
    assert_eq!(a.mode, Mode::Normal);
    assert_eq!(a.params.omega, 3.25, "Esc keeps the old value");
    assert!(!a.quit, "Esc in the input box does not quit");
}

/// A value longer than the box keeps its end in view, and one past the limit is refused
/// out loud, not cut silently into another number.
#[test]
fn a_long_value_is_refused_out_loud_at_the_limit() {
    let mut a = app();
    press(&mut a, KeyCode::Enter);
    let long = format!("0.{}1", "0".repeat(40)); // 1e-41, written out: 43 characters
    chars(&mut a, &long);
    press(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Normal);
    assert_eq!(a.params.mass, 1e-41);
    press(&mut a, KeyCode::Enter);
    chars(&mut a, &"1".repeat(60));
    match &a.mode {
        Mode::Edit { line, error, .. } => {
            assert_eq!(line.len(), resonance::tui::state::MAX_VALUE);
            assert!(
                error.as_deref().is_some_and(|e| e.contains("at most")),
                "{error:?}"
            );
        }
        other => panic!("expected the editor, got {other:?}"),
    }
}

#[test]
fn invalid_text_shows_an_error_and_keeps_the_old_value() {
    let mut a = app();
    chars(&mut a, "jj");
    press(&mut a, KeyCode::Enter);
    chars(&mut a, "-5");
    press(&mut a, KeyCode::Enter);
    match &a.mode {
        Mode::Edit { error: Some(e), .. } => {
            assert!(e.contains("damping") && e.contains("-5"), "{e}")
        }
        other => panic!("expected an inline error, got {other:?}"),
    }
    assert_eq!(a.params.damping, 1800.0);
    press(&mut a, KeyCode::Esc);
    press(&mut a, KeyCode::Enter);
    chars(&mut a, "lots");
    press(&mut a, KeyCode::Enter);
    assert!(
        matches!(&a.mode, Mode::Edit { error: Some(e), .. } if e.contains("damping") && e.contains("lots")),
        "{:?}",
        a.mode
    );
    // q is text while typing, not quit.
    chars(&mut a, "q");
    assert!(!a.quit);
}

#[test]
fn r_resets_to_the_setup() {
    let mut a = app();
    chars(&mut a, "jjll");
    assert_ne!(a.params, Params::airplane_w());
    press(&mut a, KeyCode::Char('r'));
    assert_eq!(a.params, Params::airplane_w());
}

#[test]
fn s_chooses_each_setup() {
    for (i, setup) in SETUPS.iter().enumerate() {
        let mut a = app();
        press(&mut a, KeyCode::Char('s'));
        assert!(matches!(a.mode, Mode::Setups { .. }));
        for _ in 0..i {
            press(&mut a, KeyCode::Down);
        }
        press(&mut a, KeyCode::Enter);
        assert_eq!(a.mode, Mode::Normal);
        assert_eq!(a.params, setup.params, "{}", setup.name);
        assert_eq!(a.setup_name(), setup.name);
        // r now resets to this setup.
        chars(&mut a, "jjl");
        press(&mut a, KeyCode::Char('r'));
        assert_eq!(a.params, setup.params);
    }
    let mut a = app();
    press(&mut a, KeyCode::Char('s'));
    press(&mut a, KeyCode::Esc);
    assert_eq!(a.mode, Mode::Normal);
    assert!(!a.quit, "Esc closes the menu first");
}

#[test]
fn lesson_navigation_keys() {
    let mut a = app();
    press(&mut a, KeyCode::Char('n'));
    assert_eq!(a.lesson, 1);
    // PgDn and PgUp scroll the text; they never change the lesson.
    press(&mut a, KeyCode::PageDown);
    assert_eq!(a.lesson, 1);
    press(&mut a, KeyCode::Char('n'));
    assert_eq!(a.lesson, 2);
    press(&mut a, KeyCode::Char('p'));
    assert_eq!(a.lesson, 1);
    press(&mut a, KeyCode::PageUp);
    press(&mut a, KeyCode::Char('p'));
    press(&mut a, KeyCode::Char('p'));
    assert_eq!(a.lesson, 0, "no lesson before the first");
    for (key, lesson) in [('1', 0), ('5', 4), ('9', 8), ('0', 9)] {
        press(&mut a, KeyCode::Char(key));
        assert_eq!(a.lesson, lesson, "key {key}");
    }
    // 0 is lesson 10; the last four are reached with n (or the contents).
    for _ in 0..4 {
        press(&mut a, KeyCode::Char('n'));
    }
    assert_eq!(a.lesson, 13);
    press(&mut a, KeyCode::Char('n'));
    assert_eq!(a.lesson, 13, "no lesson after the last");
}

#[test]
fn t_opens_the_contents_and_enter_jumps() {
    let mut a = app();
    press(&mut a, KeyCode::Char('t'));
    assert_eq!(a.mode, Mode::Contents { cursor: 0 });
    press(&mut a, KeyCode::Down);
    press(&mut a, KeyCode::Down);
    press(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Normal);
    assert_eq!(a.lesson, 2);
}

#[test]
fn space_plays_and_pauses_and_ticks_move_time_only_while_playing() {
    let mut a = app();
    press(&mut a, KeyCode::Char(' '));
    assert!(a.anim.playing);
    update(&mut a, resonance::tui::Action::Tick(0.5));
    assert!((a.anim.t - 0.5).abs() < 1e-12);
    press(&mut a, KeyCode::Char('+'));
    update(&mut a, resonance::tui::Action::Tick(0.5));
    assert!((a.anim.t - 1.5).abs() < 1e-12, "speed doubled");
    press(&mut a, KeyCode::Char('-'));
    press(&mut a, KeyCode::Char(' '));
    update(&mut a, resonance::tui::Action::Tick(0.5));
    assert!((a.anim.t - 1.5).abs() < 1e-12, "paused time stands still");
}

#[test]
fn y_shows_a_command_line_that_reproduces_the_setup() {
    let mut a = app();
    chars(&mut a, "jjl6");
    press(&mut a, KeyCode::Char('y'));
    assert_eq!(a.mode, Mode::Command);
    let line = a.command_line();
    assert!(line.starts_with("resonance --lesson 6 "), "{line}");
    // Parse it back with the real CLI: the same parameters come out.
    let args: Vec<String> = line.split_whitespace().map(String::from).collect();
    let cli = <resonance::cli::Cli as clap::Parser>::try_parse_from(args).unwrap();
    assert_eq!(cli.params.resolve().unwrap(), a.params);
    assert_eq!(cli.tutor.lesson, Some(6));
    press(&mut a, KeyCode::Esc);
    assert_eq!(a.mode, Mode::Normal);
}

/// The command line keeps the flags that shaped the screen: a teacher's lesson folder
/// (quoted for the shell) and the ASCII look.
#[test]
fn y_keeps_the_lesson_folder_and_ascii() {
    let mut a = App::new(
        lessons::builtin().unwrap(),
        Params::airplane_w(),
        2,
        Look {
            ascii: true,
            no_color: false,
        },
    );
    a.lessons_dir = Some("/tmp/my lessons/it's".into());
    let line = a.command_line();
    assert!(
        line.ends_with(" --lessons '/tmp/my lessons/it'\\''s' --ascii"),
        "{line}"
    );
    a.lessons_dir = Some("/srv/course/lessons".into());
    let line = a.command_line();
    let args: Vec<String> = line.split_whitespace().map(String::from).collect();
    let cli = <resonance::cli::Cli as clap::Parser>::try_parse_from(args).unwrap();
    assert_eq!(
        cli.tutor.lessons.as_deref(),
        Some("/srv/course/lessons".as_ref())
    );
    assert!(cli.tutor.ascii);
    assert_eq!(cli.tutor.lesson, Some(3));
}

#[test]
fn help_opens_and_closes() {
    let mut a = app();
    press(&mut a, KeyCode::Char('?'));
    assert_eq!(a.mode, Mode::Help);
    press(&mut a, KeyCode::Char('?'));
    assert_eq!(a.mode, Mode::Normal);
    press(&mut a, KeyCode::Char('?'));
    press(&mut a, KeyCode::Esc);
    assert_eq!(a.mode, Mode::Normal);
    assert!(!a.quit);
}

#[test]
fn scroll_and_figure_keys() {
    let mut a = app();
    update(&mut a, resonance::tui::Action::Resize(80, 24));
    press(&mut a, KeyCode::Char(']'));
    assert_eq!(a.scroll, 1);
    press(&mut a, KeyCode::Char('['));
    press(&mut a, KeyCode::Char('['));
    assert_eq!(a.scroll, 0);
    for _ in 0..500 {
        press(&mut a, KeyCode::Char(']'));
    }
    assert!(a.scroll < 100, "scrolling stops at the end of the text");
    press(&mut a, KeyCode::Char('7'));
    let first = a.current_figure();
    let mut seen = vec![first];
    for _ in 0..2 {
        press(&mut a, KeyCode::Char('f'));
        assert!(
            !seen.contains(&a.current_figure()),
            "lesson 7 has three figures"
        );
        seen.push(a.current_figure());
    }
    press(&mut a, KeyCode::Char('f'));
    assert_eq!(a.current_figure(), first);
}

#[test]
fn pages_home_end_and_the_end_of_a_lesson() {
    let mut a = app();
    update(&mut a, resonance::tui::Action::Resize(80, 24));
    let page = resonance::tui::view::text_page(&a);
    assert!(page >= 14, "{page} rows of text at 80×24");
    press(&mut a, KeyCode::PageDown);
    assert_eq!(a.scroll, page - 1, "a page less one line of overlap");
    press(&mut a, KeyCode::PageUp);
    assert_eq!(a.scroll, 0);
    press(&mut a, KeyCode::End);
    let end = a.scroll;
    assert!(end > 0 && end == resonance::tui::view::max_scroll(&a));
    assert!(a.status.is_none());
    press(&mut a, KeyCode::PageDown);
    assert_eq!(a.scroll, end);
    assert_eq!(a.lesson, 0, "PgDn at the end stays on the lesson");
    assert_eq!(a.status.as_deref(), Some("end of lesson: n for the next"));
    press(&mut a, KeyCode::Home);
    assert_eq!(a.scroll, 0);
    assert!(a.status.is_none(), "the note goes once the text moves back");
}

#[test]
fn each_lesson_keeps_its_place_while_the_tutor_runs() {
    let mut a = app();
    update(&mut a, resonance::tui::Action::Resize(80, 24));
    chars(&mut a, "]]]");
    press(&mut a, KeyCode::Char('n'));
    assert_eq!(a.scroll, 0, "a lesson not read yet starts at its top");
    press(&mut a, KeyCode::Char(']'));
    press(&mut a, KeyCode::Char('p'));
    assert_eq!(a.scroll, 3, "back on lesson 1 where it was left");
    press(&mut a, KeyCode::Char('2'));
    assert_eq!(a.scroll, 1);
    press(&mut a, KeyCode::Char('t'));
    press(&mut a, KeyCode::Enter);
    assert_eq!((a.lesson, a.scroll), (1, 1));
}

#[test]
fn z_gives_the_figure_the_right_side_and_back() {
    let mut a = app();
    update(&mut a, resonance::tui::Action::Resize(80, 24));
    let rect = ratatui::layout::Rect::new(0, 0, 80, 24);
    let normal = resonance::tui::view::app_areas(&a, rect).unwrap();
    press(&mut a, KeyCode::Char('z'));
    let big = resonance::tui::view::app_areas(&a, rect).unwrap();
    assert_eq!(big.text.height, 0);
    assert_eq!(
        big.figure.unwrap().height,
        normal.text.height + normal.figure.unwrap().height
    );
    press(&mut a, KeyCode::Char('z'));
    assert_eq!(resonance::tui::view::app_areas(&a, rect).unwrap(), normal);
}

#[test]
fn q_and_ctrl_c_quit_and_esc_does_not() {
    let mut a = app();
    press(&mut a, KeyCode::Char('q'));
    assert!(a.quit);
    let mut a = app();
    press_mod(&mut a, KeyCode::Char('c'), KeyModifiers::CONTROL);
    assert!(a.quit);
    let mut a = app();
    press(&mut a, KeyCode::Esc);
    assert!(!a.quit, "Esc on a lesson does nothing");
    assert_eq!(a.mode, Mode::Normal);
    // Ctrl-C quits even while typing a value.
    let mut a = app();
    press(&mut a, KeyCode::Enter);
    press_mod(&mut a, KeyCode::Char('c'), KeyModifiers::CONTROL);
    assert!(a.quit);
}

#[test]
fn key_releases_are_ignored() {
    let a = app();
    let mut release = KeyEvent::new(KeyCode::Char('q'), KeyModifiers::NONE);
    release.kind = KeyEventKind::Release;
    assert_eq!(action_for(&a.mode, release), None);
}

#[test]
fn capital_r_resumes_the_saved_lesson_and_setup() {
    let mut a = app();
    let saved = SETUPS[2].params;
    a.resume = Some(resonance::practice::records::progress::Resume {
        lesson: 7,
        params: Some(saved),
    });
    press(&mut a, KeyCode::Char('R'));
    assert_eq!(a.lesson, 6);
    assert_eq!(a.params, saved);
    assert_eq!(a.setup_name(), SETUPS[2].name, "the setup is named again");
    assert!(a.resume.is_none(), "offered once");
}

/// The terminal loop folds a run of queued steps into one `step_times`: it must land
/// where the same steps one key at a time land, including where a rule stops them.
#[test]
fn a_run_of_steps_folded_into_one_lands_where_the_keys_one_by_one_do() {
    let cases = [
        (Param::Damping, false, false, 40), // down to 0 and held there (b ≥ 0)
        (Param::Mass, false, true, 30),     // the mass refuses to reach 0
        (Param::Omega, true, false, 25),
        (Param::Force, false, true, 5),
        (Param::Stiffness, true, true, 3),
    ];
    for (param, up, coarse, n) in cases {
        let mut one_by_one = app();
        let mut folded = app();
        for a in [&mut one_by_one, &mut folded] {
            a.selected = param;
        }
        let code = match (up, coarse) {
            (true, false) => KeyCode::Char('l'),
            (false, false) => KeyCode::Char('h'),
            (true, true) => KeyCode::Char('L'),
            (false, true) => KeyCode::Char('H'),
        };
        for _ in 0..n {
            press(&mut one_by_one, code);
        }
        resonance::tui::state::step_times(&mut folded, up, coarse, n);
        assert_eq!(folded.params, one_by_one.params, "{param:?} ×{n}");
        assert_eq!(folded.status, one_by_one.status, "{param:?} ×{n}");
    }
}

#[test]
fn the_value_box_reads_expressions_and_edits_like_a_shell_line() {
    // ω: the fifth parameter.
    let typed = |text: &str| {
        let mut a = app();
        chars(&mut a, "jjjj");
        press(&mut a, KeyCode::Enter);
        chars(&mut a, text);
        press(&mut a, KeyCode::Enter);
        assert_eq!(a.mode, Mode::Normal, "{text}: {:?}", a.mode);
        a.params.omega
    };
    // Checked against the values written out, not the parser's own arithmetic.
    assert!((typed("sqrt(7)") - 2.6457513110645907).abs() < 1e-12);
    assert!((typed("2*pi") - std::f64::consts::TAU).abs() < 1e-12);
    assert!((typed("√7") - 2.6457513110645907).abs() < 1e-12);
    assert_eq!(typed("3e0"), 3.0);
    let mut a = app();
    chars(&mut a, "jj");
    press(&mut a, KeyCode::Enter);
    chars(&mut a, "3e3");
    press(&mut a, KeyCode::Enter);
    assert_eq!(a.params.damping, 3000.0);

    // ← → Home End move the cursor; typing goes in at it.
    let mut a = app();
    chars(&mut a, "jj");
    press(&mut a, KeyCode::Enter);
    chars(&mut a, "2000");
    press(&mut a, KeyCode::Home);
    chars(&mut a, "1");
    press(&mut a, KeyCode::End);
    press(&mut a, KeyCode::Left);
    press(&mut a, KeyCode::Backspace);
    press(&mut a, KeyCode::Right);
    chars(&mut a, "5");
    match &a.mode {
        Mode::Edit { line, .. } => assert_eq!((line.text().as_str(), line.cursor()), ("12005", 5)),
        other => panic!("{other:?}"),
    }
    // Ctrl-W deletes the word before the cursor, Ctrl-U the whole line before it.
    chars(&mut a, " kg/s");
    press_mod(&mut a, KeyCode::Char('w'), KeyModifiers::CONTROL);
    assert!(matches!(&a.mode, Mode::Edit { line, .. } if line.text() == "12005 "));
    press(&mut a, KeyCode::Left);
    press(&mut a, KeyCode::Left);
    press(&mut a, KeyCode::Left);
    press_mod(&mut a, KeyCode::Char('u'), KeyModifiers::CONTROL);
    assert!(
        matches!(&a.mode, Mode::Edit { line, .. } if line.text() == "05 " && line.cursor() == 0)
    );
    press(&mut a, KeyCode::Enter);
    assert_eq!(a.params.damping, 5.0);
    assert!(!a.quit);
}

/// The screen at 80×24, row by row.
fn screen_80x24(app: &mut App) -> String {
    use ratatui::Terminal;
    use ratatui::backend::TestBackend;
    update(app, resonance::tui::Action::Resize(80, 24));
    let mut t = Terminal::new(TestBackend::new(80, 24)).unwrap();
    t.draw(|f| f.render_widget(&*app, f.area())).unwrap();
    let buf = t.backend().buffer();
    (0..24)
        .map(|y| (0..80).map(|x| buf[(x, y)].symbol()).collect::<String>() + "\n")
        .collect()
}

/// Enter on the "Try this" line opens the checkpoint, as c does: once the student has
/// scrolled the text and the line is in view (marked, and the footer says so). Choosing
/// or stepping a parameter gives Enter back to typing a value.
#[test]
fn enter_on_the_try_this_line_opens_the_checkpoint_and_types_a_value_elsewhere() {
    let mut a = app();
    let top = screen_80x24(&mut a);
    assert!(
        !top.contains("Try this"),
        "lesson 1 opens above its prompt:\n{top}"
    );
    assert!(top.contains("Enter type"), "{top}");
    // Scrolled to the top: still reading, but the prompt is not in view: Enter types.
    press(&mut a, KeyCode::Home);
    press(&mut a, KeyCode::Enter);
    assert!(matches!(a.mode, Mode::Edit { .. }), "{:?}", a.mode);
    press(&mut a, KeyCode::Esc);
    // At the end the prompt is in view, marked, and the footer names Enter's new job.
    press(&mut a, KeyCode::End);
    let end = screen_80x24(&mut a);
    assert!(end.contains("Try this"), "{end}");
    assert!(end.contains("Enter checkpoint"), "{end}");
    assert!(!end.contains("Enter type"), "{end}");
    press(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Checkpoint);
    assert!(screen_80x24(&mut a).contains("Checkpoint"));
    assert_eq!(
        a.params,
        Params::airplane_w(),
        "nothing moved before an answer"
    );
    press(&mut a, KeyCode::Esc);
    assert_eq!(a.mode, Mode::Normal);
    // Choosing a parameter: the prompt stays in view, Enter types a value again.
    press(&mut a, KeyCode::Down);
    let chosen = screen_80x24(&mut a);
    assert!(
        chosen.contains("Try this") && chosen.contains("Enter type"),
        "{chosen}"
    );
    press(&mut a, KeyCode::Enter);
    assert!(matches!(a.mode, Mode::Edit { .. }), "{:?}", a.mode);
    press(&mut a, KeyCode::Esc);
    // Stepping does the same; a line scrolled (] at the end) makes it the prompt's again.
    press(&mut a, KeyCode::Char(']'));
    press(&mut a, KeyCode::Right);
    press(&mut a, KeyCode::Enter);
    assert!(matches!(a.mode, Mode::Edit { .. }), "{:?}", a.mode);
    press(&mut a, KeyCode::Esc);
    press(&mut a, KeyCode::Char(']'));
    press(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Checkpoint);
    press(&mut a, KeyCode::Esc);
    // A new lesson starts with Enter typing values.
    press(&mut a, KeyCode::Char('n'));
    press(&mut a, KeyCode::Enter);
    assert!(matches!(a.mode, Mode::Edit { .. }), "{:?}", a.mode);
}

/// A value typed for b once sets the step sizes only until `r`: after the reset a coarse
/// step from 1800 kg/s is the setup's 1000 kg/s again (it went straight to 5400, the
/// critical damping, from steps of 10 000 fixed by a typed 2e4).
#[test]
fn a_typed_value_no_longer_sets_the_steps_after_r() {
    let mut a = app();
    chars(&mut a, "jj");
    press(&mut a, KeyCode::Enter);
    chars(&mut a, "2e4");
    press(&mut a, KeyCode::Enter);
    assert_eq!(a.params.damping, 20000.0);
    press_mod(&mut a, KeyCode::Right, KeyModifiers::SHIFT);
    assert_eq!(a.params.damping, 30000.0, "a typed value's own step");
    press(&mut a, KeyCode::Char('r'));
    assert_eq!(a.params.damping, 1800.0);
    press_mod(&mut a, KeyCode::Right, KeyModifiers::SHIFT);
    assert_eq!(a.params.damping, 2000.0, "the setup's step again");
    press(&mut a, KeyCode::Right);
    assert_eq!(a.params.damping, 2100.0);
}

/// A message says something about the lesson and the values it was given for; once
/// either moves on it is gone, and until then it stays.
#[test]
fn a_status_message_goes_once_it_is_no_longer_true() {
    let mut a = app();
    chars(&mut a, "jjl");
    press(&mut a, KeyCode::Char('r'));
    assert_eq!(a.status.as_deref(), Some("reset to the setup's values"));
    press(&mut a, KeyCode::PageDown);
    assert!(a.status.is_some(), "still true after scrolling");
    press(&mut a, KeyCode::Char('l'));
    assert_eq!(a.status, None, "the values have moved on from the reset");

    let mut a = app();
    a.status = Some("last time you were on lesson 7: press R to go back there".into());
    press(&mut a, KeyCode::Char(']'));
    assert!(a.status.is_some());
    press(&mut a, KeyCode::Char('n'));
    assert_eq!(a.status, None, "another lesson: the offer is old news");

    // A checkpoint's "needs a wing with" goes when the wing is changed.
    let mut a = app();
    chars(&mut a, "jj");
    press(&mut a, KeyCode::Enter);
    chars(&mut a, "0");
    press(&mut a, KeyCode::Enter);
    chars(&mut a, "4c");
    assert!(
        a.status.as_deref().is_some_and(|s| s.contains("needs")),
        "{:?}",
        a.status
    );
    press(&mut a, KeyCode::Char('n'));
    assert_eq!(a.status, None, "lesson 5's checkpoint is not lesson 4's");
}

/// After the text shrinks under the scroll (a paragraph stops applying), the place the
/// panel gives is the lines on screen, and PgUp moves the text at the first press.
#[test]
fn the_place_in_the_text_matches_the_lines_shown_after_the_text_shrinks() {
    let mut a = app();
    chars(&mut a, "7");
    update(&mut a, resonance::tui::Action::Resize(80, 24));
    press(&mut a, KeyCode::End);
    let long = resonance::tui::view::max_scroll(&a);
    assert_eq!(a.scroll, long);
    // b = 0: lesson 7 loses its peak paragraphs and its Q.
    chars(&mut a, "jj");
    press(&mut a, KeyCode::Enter);
    chars(&mut a, "0");
    press(&mut a, KeyCode::Enter);
    let short = resonance::tui::view::max_scroll(&a);
    assert!(short < long, "{short} < {long}");
    assert_eq!(a.scroll, short, "the scroll follows the end in");
    let shown = screen_80x24(&mut a);
    let page = usize::from(resonance::tui::view::text_page(&a));
    let n = resonance::tui::view::text_lines(&a, 54).len();
    let place = format!("text {}–{} of {n}", n - page + 1, n);
    assert!(shown.contains(&place), "{place}\n{shown}");
    press(&mut a, KeyCode::PageUp);
    assert!(a.scroll < short, "PgUp moves at once");
}

/// Any lesson is a few keys away: 1–9 and 0 directly, and in the contents its number
/// and Enter (the eleventh and twelfth too, and any later one).
#[test]
fn a_number_typed_in_the_contents_opens_any_lesson() {
    let mut a = app();
    let last = a.lessons.len();
    for (typed, want) in [
        ("12", 12),
        ("11", 11),
        ("10", 10),
        ("0", 10),
        ("7", 7),
        ("15", 5),
    ] {
        press(&mut a, KeyCode::Char('t'));
        chars(&mut a, typed);
        if let Mode::Contents { cursor } = a.mode {
            assert_eq!(cursor + 1, want.min(last), "{typed}: the cursor on it");
        } else {
            panic!("{typed}: the contents closed early");
        }
        press(&mut a, KeyCode::Enter);
        assert_eq!(a.lesson + 1, want.min(last), "{typed}");
    }
    // A digit mistyped is taken back with Backspace.
    press(&mut a, KeyCode::Char('t'));
    chars(&mut a, "12");
    press(&mut a, KeyCode::Backspace);
    press(&mut a, KeyCode::Enter);
    assert_eq!(a.lesson, 0);
}

/// `?` at 80×24 shows every key of the table, each on a row, inside the screen.
#[test]
fn the_key_list_fits_80x24() {
    let mut a = app();
    press(&mut a, KeyCode::Char('?'));
    let shown = screen_80x24(&mut a);
    for (_, what) in resonance::tui::input::KEYS {
        assert!(shown.contains(what), "{what} missing:\n{shown}");
    }
    let rows: Vec<&str> = shown.lines().collect();
    let top = rows.iter().position(|r| r.contains("Keys · Esc")).unwrap();
    let bottom = rows
        .iter()
        .rposition(|r| r.contains('╰') && r.contains('╯'));
    assert!(
        bottom.is_some_and(|b| b > top),
        "the box closes on screen:\n{shown}"
    );
    // Every key the lesson screen answers to is named in it.
    for key in ["c", "x", "R", "f", "z", "e", "g", "w", "y", "t", "r", "s"] {
        assert!(
            resonance::tui::input::KEYS
                .iter()
                .any(|(k, _)| k.split_whitespace().any(|w| w == key)),
            "{key}"
        );
    }
}

/// The README's key table for the lesson screen names every key the help lists.
#[test]
fn the_readme_names_every_key() {
    let readme = include_str!("../../README.md");
    let start = readme.find("| key | does |").unwrap();
    let table: Vec<&str> = readme[start..]
        .lines()
        .take_while(|l| l.starts_with('|'))
        .collect();
    let named: Vec<String> = table
        .iter()
        .filter_map(|row| row.split('|').nth(1))
        .flat_map(|cell| {
            cell.split([' ', ',', '(', ')'])
                .filter(|t| !t.is_empty())
                .map(str::to_string)
                .collect::<Vec<_>>()
        })
        .collect();
    for (keys, _) in resonance::tui::input::KEYS {
        for key in keys.split_whitespace() {
            let key = key.trim_start_matches("Shift+");
            if ["wheel", "1–9"].contains(&key) {
                continue;
            }
            assert!(
                named
                    .iter()
                    .any(|n| n == key || n.trim_start_matches("Shift+") == key),
                "{key} is not in the README's key table"
            );
        }
    }
    // Examples are written for the installed command, with one line on Cargo.
    assert_eq!(readme.matches("cargo run --release --").count(), 2);
    assert!(readme.contains("resonance lesson 7 --print"));
}
