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
    let count = lessons::builtin().unwrap().len();
    assert_eq!(count, 14);
    for lesson in 0..count {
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
fn lessons_4_to_13_under_each_other_setup() {
    for setup in &SETUPS[1..] {
        for lesson in 3..13 {
            let mut app = app_with(setup.params, lesson, Look::default());
            snap!(
                format!("lesson{:02}_{}_80x24", lesson + 1, slug(setup.name)),
                screen(&mut app, 80, 24)
            );
        }
    }
}

#[test]
fn ascii_lessons_5_to_8_and_11() {
    let look = Look {
        ascii: true,
        no_color: true,
    };
    for lesson in [4, 5, 6, 7, 10] {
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

/// Lesson 13's four figures one after another (f), in Unicode and in ASCII without
/// colour, at both sizes; at 80×24 also given the whole right side (z).
#[test]
fn lesson_13_energy_power_and_bode_figures() {
    let figures = [
        ("energy", "Energy along X(t)"),
        ("power", "Mean power P(ω)"),
        ("bode", "Bode plot: gain in dB"),
        ("bode_phase", "Bode plot: phase lag"),
    ];
    let ascii = Look {
        ascii: true,
        no_color: true,
    };
    for (look, tag) in [(Look::default(), ""), (ascii, "_ascii")] {
        for (w, h, zoom) in [(80, 24, false), (120, 40, false), (80, 24, true)] {
            if zoom && look.ascii {
                continue;
            }
            let mut app = app_with(Params::airplane_w(), 12, look);
            if zoom {
                keys(&mut app, &[KeyCode::Char('z')]);
            }
            for (i, (name, title)) in figures.iter().enumerate() {
                if i > 0 {
                    keys(&mut app, &[KeyCode::Char('f')]);
                }
                let text = screen(&mut app, w, h);
                let title = if look.ascii {
                    resonance::text::to_ascii(title)
                } else {
                    title.to_string()
                };
                assert!(text.contains(&title), "{name}:\n{text}");
                if look.ascii {
                    let odd: String = text
                        .chars()
                        .filter(|&c| c != '\n' && !(' '..='~').contains(&c))
                        .collect();
                    assert!(odd.is_empty(), "non-ASCII {odd:?} on {name}");
                }
                let size = if zoom {
                    "zoom_80x24".to_string()
                } else {
                    format!("{w}x{h}")
                };
                snap!(format!("lesson13_{name}{tag}_{size}"), text);
            }
        }
    }
}

/// Lesson 11's phase plane with a ghost: b raised from 1800 to 3000 kg/s draws a tighter
/// path inside the old one, which stays in the ghost's own character, named in the key;
/// given the whole right side at 80×24, as its three rows there are too few to compare.
#[test]
fn a_ghost_on_the_phase_plane() {
    for (look, tag, mark) in [(Look::default(), "", '░'), (ASCII, "_ascii", 'o')] {
        for (w, h) in [(80, 24), (120, 40)] {
            let mut app = app_with(Params::airplane_w(), 10, look);
            if w == 80 {
                keys(&mut app, &[KeyCode::Char('z')]);
            }
            let text = ghost_with_b_raised(&mut app, look, mark, w, h);
            assert!(text.contains("Phase plane"), "{text}");
            snap!(format!("ghost_phase_plane{tag}_{w}x{h}"), text);
        }
    }
}

/// Lesson 11's phase plane, in Unicode and in ASCII without colour, at both sizes and
/// given the whole right side at 80×24; then an undamped free wing, where Euler's points
/// spiral out from the closed ellipse of the exact path.
#[test]
fn lesson_11_phase_plane() {
    let ascii = Look {
        ascii: true,
        no_color: true,
    };
    for (look, tag) in [(Look::default(), ""), (ascii, "_ascii")] {
        for (w, h, zoom) in [(80, 24, false), (120, 40, false), (80, 24, true)] {
            let mut app = app_with(Params::airplane_w(), 10, look);
            if zoom {
                keys(&mut app, &[KeyCode::Char('z')]);
            }
            let text = screen(&mut app, w, h);
            assert!(text.contains("Phase plane (x, x')"), "{text}");
            assert!(text.contains("Euler h = 0.02 s"), "{text}");
            if look.ascii {
                assert!(all_ascii(&text), "{text}");
            }
            let size = if zoom {
                "zoom_80x24".to_string()
            } else {
                format!("{w}x{h}")
            };
            snap!(format!("lesson11_phase_plane{tag}_{size}"), text);
        }
    }
    let free = Params {
        damping: 0.0,
        force: 0.0,
        x0: 0.1,
        ..Params::airplane_w()
    };
    let mut app = app_with(free, 10, Look::default());
    keys(&mut app, &[KeyCode::Char('z')]);
    let text = screen(&mut app, 120, 40);
    assert!(text.contains("a centre"), "{text}");
    snap!("lesson11_phase_plane_undamped_free_120x40", text);
}

/// e takes the next, smaller Euler step (round to the largest again): the lesson text,
/// the figure's key and the status line all follow on the same keypress.
#[test]
fn e_steps_through_the_euler_ladder() {
    let mut app = app_with(Params::airplane_w(), 10, Look::default());
    let before = screen(&mut app, 120, 40);
    assert!(before.contains("h = 0.02 s"), "{before}");
    keys(&mut app, &[KeyCode::Char('e')]);
    let after = screen(&mut app, 120, 40);
    assert!(after.contains("Euler h = 0.01 s"), "{after}");
    assert!(
        app.status
            .as_deref()
            .is_some_and(|s| s.contains("h = 0.01 s") && s.contains("3 of 5")),
        "{:?}",
        app.status
    );
    assert!(
        app.text
            .paragraphs
            .iter()
            .any(|p| p.contains("Here h = 0.01 s")),
        "{:?}",
        app.text.paragraphs
    );
    for _ in 0..3 {
        keys(&mut app, &[KeyCode::Char('e')]);
    }
    assert_eq!(app.curves.euler(&app.analysis).h, 0.05);
    // A change of the wing keeps the step chosen.
    keys(
        &mut app,
        &[KeyCode::Char('j'), KeyCode::Char('j'), KeyCode::Right],
    );
    assert_eq!(app.curves.euler_step, 0);
}

/// E checks Euler's points at the next of ½, 1, 2 and 4 times the tutor's time (1, 2,
/// 4 and 8 s for Airplane W), round again: the lesson's sentence, the figure's key and
/// the status line follow, with Euler's x there what 200 steps of 0.02 s by hand give.
#[test]
fn shift_e_steps_through_the_check_times() {
    let mut app = app_with(Params::airplane_w(), 10, Look::default());
    let before = screen(&mut app, 120, 40);
    assert!(before.contains("at t = 2 s (100 steps)"), "{before}");
    keys(&mut app, &[KeyCode::Char('E')]);
    let after = screen(&mut app, 120, 40);
    assert!(after.contains("at t = 4 s (200 steps)"), "{after}");
    // Euler by hand: x += h·v, v += h·(F0·cos ωt − b·v − k·x)/m, 200 steps of 0.02 s.
    let (h, mut x, mut v) = (0.02, 0.0_f64, 0.0_f64);
    for i in 0..200 {
        let t = f64::from(i) * h;
        let a = (1800.0 * (7f64.sqrt() * t).cos() - 1800.0 * v - 8100.0 * x) / 900.0;
        (x, v) = (x + h * v, v + h * a);
    }
    let run = app.curves.euler(&app.analysis);
    assert!((run.euler_at_check.0 - x).abs() < 1e-12, "{:?} {x}", run);
    let said = resonance::format::num(x);
    let status = app.status.clone().unwrap_or_default();
    assert!(
        status.contains("Euler checked at t = 4 s (200 steps of h = 0.02 s)")
            && status.contains(&format!("x = {said} m"))
            && status.ends_with("E: next"),
        "{status}"
    );
    assert!(
        app.text
            .paragraphs
            .iter()
            .any(|p| p.contains("at t = 4 s") && p.contains(&format!("Euler gives x = {said} m"))),
        "{:?}",
        app.text.paragraphs
    );
    let mut seen = vec![run.t_check];
    for _ in 0..3 {
        keys(&mut app, &[KeyCode::Char('E')]);
        seen.push(app.curves.euler(&app.analysis).t_check);
    }
    assert_eq!(seen, [4.0, 8.0, 1.0, 2.0]);
    // A smaller step and a change of the wing keep the time chosen.
    keys(&mut app, &[KeyCode::Char('E'), KeyCode::Char('e')]);
    keys(
        &mut app,
        &[KeyCode::Char('j'), KeyCode::Char('j'), KeyCode::Right],
    );
    let run = app.curves.euler(&app.analysis);
    assert_eq!((run.t_check, run.steps_to_check), (4.0, 400));
}

/// Every figure at 80×24 as it comes, beside the text (said in words where it cannot be
/// drawn truthfully there, the wing drawn), and enlarged with z (drawn, its key whole).
#[test]
fn every_figure_at_80x24_in_both_views() {
    let w = Params::airplane_w();
    // (figure, lesson, f presses to reach it)
    let figures = [
        ("wing", 0, 0),
        ("displacement", 2, 0),
        ("phase_triangle", 5, 0),
        ("amplitude", 6, 0),
        ("phase", 6, 1),
        ("wings", 6, 2),
        ("roots", 7, 0),
        ("phase_plane", 10, 0),
        ("energy", 12, 0),
        ("power", 12, 1),
        ("bode", 12, 2),
        ("bode_phase", 12, 3),
    ];
    for (name, lesson, flips) in figures {
        for big in [false, true] {
            let mut app = app_with(w, lesson, Look::default());
            for _ in 0..flips {
                keys(&mut app, &[KeyCode::Char('f')]);
            }
            if big {
                keys(&mut app, &[KeyCode::Char('z')]);
            }
            let text = screen(&mut app, 80, 24);
            let drawn_here = name == "wing" || big;
            assert_eq!(
                !text.contains("Too small to draw here: z draws it."),
                drawn_here,
                "{name}, z {big}:\n{text}"
            );
            assert!(!text.contains('~'), "{name}: a line cut:\n{text}");
            let tag = if big { "_z" } else { "" };
            snap!(format!("figure_{name}_80x24{tag}"), text);
        }
    }
}

/// With the figure enlarged (z) the parameter keys still step the values, and the figure
/// follows at once: A(ω)'s key moves with b.
#[test]
fn the_enlarged_figure_follows_the_keys_live() {
    let mut app = app_with(Params::airplane_w(), 6, Look::default());
    keys(&mut app, &[KeyCode::Char('z')]);
    let before = screen(&mut app, 80, 24);
    assert!(before.contains("ω = 2.646 s⁻¹, A = 0.3536 m"), "{before}");
    keys(
        &mut app,
        &[KeyCode::Char('j'), KeyCode::Char('j'), KeyCode::Char('l')],
    );
    assert_eq!(app.params.damping, 1900.0);
    let after = screen(&mut app, 80, 24);
    let a = app.analysis.amplitude().unwrap();
    let key = format!("A = {} m", resonance::format::num(a));
    assert!(after.contains(&key), "{key}:\n{after}");
    assert!(after.contains("b        1900 kg/s"), "{after}");
    assert!(after.contains("z: text back"), "still enlarged:\n{after}");
    assert_ne!(before, after);
}

/// The energy figure half way through its window, playing: the cursor stands at t and
/// the key gives the account at that moment.
#[test]
fn the_energy_cursor_moves_through_the_account() {
    let mut app = app_with(Params::airplane_w(), 12, Look::default());
    keys(&mut app, &[KeyCode::Char('z')]);
    app.anim.t = 3.0;
    let text = screen(&mut app, 80, 24);
    assert!(text.contains("t = 3 s: KE"), "{text}");
    snap!("lesson13_energy_cursor_at_3s_zoom_80x24", text);
}

#[test]
fn phase_triangle_turns_obtuse_above_omega0() {
    let params = Params {
        omega: 4.0,
        ..Params::airplane_w()
    };
    let mut app = app_with(params, 5, Look::default());
    let text = screen(&mut app, 80, 24);
    assert!(text.contains("φ > 90°"), "{text}");
    snap!("flow_phase_triangle_obtuse_80x24", text);
}

#[test]
fn flow_stepping_damping_across_critical() {
    let mut app = app_with(Params::airplane_w(), 7, Look::default());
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
    let mut app = app_with(Params::airplane_w(), 6, Look::default());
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
    let mut app = app_with(Params::airplane_w(), 9, Look::default());
    let text = screen(&mut app, 80, 24);
    let footer = text.lines().nth(23).unwrap_or_default();
    for key in ["?help", "q quit", "PgDn scroll", "c checkpoint"] {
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
    let mut app = checkpoint_app(7);
    keys(&mut app, &[KeyCode::Char('c')]);
    snap!("checkpoint_open", screen(&mut app, 80, 24));
    keys(&mut app, &[KeyCode::Char('b')]);
    settle(&mut app);
    snap!("checkpoint_right", screen(&mut app, 80, 24));
    let mut app = checkpoint_app(7);
    keys(&mut app, &[KeyCode::Char('c'), KeyCode::Char('a')]);
    settle(&mut app);
    snap!("checkpoint_wrong", screen(&mut app, 80, 24));
}

#[test]
fn a_checkpoint_changes_the_wing_only_after_the_answer_and_r_undoes_it() {
    let w = Params::airplane_w();
    let mut app = checkpoint_app(7);
    keys(&mut app, &[KeyCode::Char('c')]);
    // Open, nothing has moved yet; Enter alone does not answer a choice.
    keys(&mut app, &[KeyCode::Enter, KeyCode::Char('z')]);
    assert_eq!(app.params, w);
    assert!(screen(&mut app, 80, 24).contains("press a letter, a to d"));
    keys(&mut app, &[KeyCode::Char('a')]);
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
    keys(&mut app, &[KeyCode::Char('c'), KeyCode::Char('b')]);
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
    let mut app = checkpoint_app(8);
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

const ASCII: Look = Look {
    ascii: true,
    no_color: true,
};

/// Every character printable ASCII (or a line break).
fn all_ascii(text: &str) -> bool {
    text.chars().all(|c| c == '\n' || (' '..='~').contains(&c))
}

/// Lesson 7's third figure: five wings on one drive, the loudest marked in words and
/// with a character, in Unicode and ASCII, at 80×24 (as it comes and with z) and 120×40.
#[test]
fn wings_on_one_drive() {
    for (look, tag, mark) in [
        (Look::default(), "", "▶A=0.355"),
        (ASCII, "_ascii", ">A=0.355"),
    ] {
        for (w, h, big) in [(80, 24, false), (80, 24, true), (120, 40, false)] {
            let mut app = app_with(Params::airplane_w(), 6, look);
            keys(&mut app, &[KeyCode::Char('f'), KeyCode::Char('f')]);
            if big {
                keys(&mut app, &[KeyCode::Char('z')]);
            }
            let text = screen(&mut app, w, h);
            assert!(text.contains("Five wings on one drive"), "{text}");
            let marked = &mark[..mark.len() - "A=0.355".len()];
            if w == 80 && !big {
                // Beside the text, in words: the marked amplitude among the five.
                assert!(text.contains(&format!("{marked}0.355")), "{text}");
                assert!(text.contains("z draws it"), "{text}");
            } else {
                // One wing is marked: its label alone carries the mark.
                assert_eq!(text.matches(mark).count(), 1, "{text}");
                let label = &mark[..mark.len() - "0.355".len()];
                assert_eq!(text.matches(label).count(), 1, "{text}");
            }
            if look.ascii {
                assert!(all_ascii(&text), "{text}");
            }
            let big = if big { "_big" } else { "" };
            snap!(format!("wings{tag}_{w}x{h}{big}"), text);
        }
    }
}

/// Keeps a ghost (g), raises b from 1800 to 3000 kg/s and returns the screen, checked: the
/// key names the ghost's b in the ghost's own character (never colour alone), the ghost's
/// marks stand in the plot itself, not only in the key, and ASCII stays ASCII.
fn ghost_with_b_raised(app: &mut App, look: Look, mark: char, w: u16, h: u16) -> String {
    keys(
        app,
        &[
            KeyCode::Char('g'),
            KeyCode::Char('j'),
            KeyCode::Char('j'),
            KeyCode::Char('L'),
            KeyCode::Char('L'),
        ],
    );
    assert_eq!(app.params.damping, 3000.0);
    let text = screen(app, w, h);
    assert!(
        text.contains(&format!("{mark} ghost: b = 1800 kg/s")),
        "{text}"
    );
    let plotted = text
        .lines()
        .filter(|l| !l.contains("ghost"))
        .any(|l| l.contains(&format!("{mark}{mark}")));
    assert!(plotted, "{text}");
    if look.ascii {
        assert!(all_ascii(&text), "{text}");
    }
    text
}

/// g keeps A(ω) as a ghost; b raised to 3000 kg/s draws both (at 80×24 with z: beside
/// the text the figure is said in words).
#[test]
fn a_ghost_of_a_with_b_raised() {
    for (look, tag, mark) in [(Look::default(), "", '░'), (ASCII, "_ascii", 'o')] {
        for (w, h) in [(80, 24), (120, 40)] {
            let mut app = app_with(Params::airplane_w(), 6, look);
            let zoom = if w == 80 {
                keys(&mut app, &[KeyCode::Char('z')]);
                "_zoom"
            } else {
                ""
            };
            let text = ghost_with_b_raised(&mut app, look, mark, w, h);
            snap!(format!("ghost_amplitude{tag}_{w}x{h}{zoom}"), text);
        }
    }
}

/// Lesson 13's plots against ω with a ghost: b raised from 1800 to 3000 kg/s lowers the
/// power peak and the Bode gain, and the old curves stay under the new, named in the key.
#[test]
fn a_ghost_on_the_power_and_bode_plots() {
    for (look, tag, mark) in [(Look::default(), "", '░'), (ASCII, "_ascii", 'o')] {
        // Beside the text at 80×24 a plot is said in words: there it is enlarged (z), as
        // a student would look at it.
        for (fig, flips, zoom_at_80) in [("power", 1, true), ("bode", 2, true)] {
            for (w, h) in [(80, 24), (120, 40)] {
                let mut app = app_with(Params::airplane_w(), 12, look);
                for _ in 0..flips {
                    keys(&mut app, &[KeyCode::Char('f')]);
                }
                let zoom = zoom_at_80 && w == 80;
                if zoom {
                    keys(&mut app, &[KeyCode::Char('z')]);
                }
                let text = ghost_with_b_raised(&mut app, look, mark, w, h);
                let zoom = if zoom { "_zoom" } else { "" };
                snap!(format!("ghost_{fig}{tag}_{w}x{h}{zoom}"), text);
            }
        }
    }
}

/// A ghost on X(t) with NO_COLOR in Unicode: drawn in its own character too.
#[test]
fn a_ghost_of_x_without_colour() {
    let look = Look {
        ascii: false,
        no_color: true,
    };
    let mut app = app_with(Params::airplane_w(), 2, look);
    keys(&mut app, &[KeyCode::Char('g')]);
    for _ in 0..4 {
        keys(&mut app, &[KeyCode::Char('j')]);
    }
    keys(
        &mut app,
        &[KeyCode::Char('l'), KeyCode::Char('l'), KeyCode::Char('l')],
    );
    let text = screen(&mut app, 120, 40);
    assert!(text.contains("░ ghost: ω = 2.646 s⁻¹"), "{text}");
    assert!(text.contains("░░"), "{text}");
    snap!("ghost_displacement_no_color_120x40", text);
}

/// g, then b changed: the key names the ghost's b; G clears it, and the ghost's lines go.
#[test]
fn g_then_b_shows_the_ghost_key_and_capital_g_clears_it() {
    let mut app = app_with(Params::airplane_w(), 6, Look::default());
    keys(&mut app, &[KeyCode::Char('g')]);
    let same = screen(&mut app, 80, 24);
    assert!(same.contains("ghost: the same values"), "{same}");
    keys(
        &mut app,
        &[KeyCode::Char('j'), KeyCode::Char('j'), KeyCode::Char('l')],
    );
    let text = screen(&mut app, 80, 24);
    assert!(text.contains("ghost: b = 1800 kg/s"), "{text}");
    assert!(
        text.contains("ghost ░ (G clears)"),
        "the panel keeps the values: {text}"
    );
    // Two values changed: both named.
    keys(&mut app, &[KeyCode::Char('j'), KeyCode::Char('l')]);
    let text = screen(&mut app, 120, 40);
    assert!(text.contains("ghost: b = 1800 kg/s, F0 = 1800 N"), "{text}");
    keys(&mut app, &[KeyCode::Char('G')]);
    let text = screen(&mut app, 80, 24);
    assert!(!text.contains("ghost:") && !text.contains('░'), "{text}");
    assert!(text.contains("ghost cleared"), "{text}");
}

fn sweeping(lesson: usize, look: Look, rate_keys: usize, seconds: f64) -> App {
    let mut app = app_with(Params::airplane_w(), lesson, look);
    for _ in 0..rate_keys {
        keys(&mut app, &[KeyCode::Char('W')]);
    }
    keys(&mut app, &[KeyCode::Char('w')]);
    let mut t = 0.0;
    while t < seconds {
        update(&mut app, Action::Tick(0.25));
        t += 0.25;
    }
    app
}

/// A sweep at 0.5 s⁻² half way (3 s of 6.35) on X(t) and, further on, on A(ω).
#[test]
fn a_sweep_in_progress() {
    for (look, tag) in [(Look::default(), ""), (ASCII, "_ascii")] {
        for (w, h) in [(80, 24), (120, 40)] {
            let mut app = sweeping(2, look, 2, 3.0);
            if w == 80 {
                // Beside the text X(t) is said in words; z draws the sweep on it.
                keys(&mut app, &[KeyCode::Char('z')]);
            }
            let text = screen(&mut app, w, h);
            assert!(text.contains("x(t) swept"), "{text}");
            assert!(
                text.contains(if look.ascii {
                    "sweep w ="
                } else {
                    "sweep ω ="
                }),
                "{text}"
            );
            if look.ascii {
                assert!(all_ascii(&text), "{text}");
            }
            snap!(format!("sweep_displacement{tag}_{w}x{h}"), text);
        }
    }
    let mut app = sweeping(6, Look::default(), 2, 4.5);
    let text = screen(&mut app, 120, 40);
    assert!(
        text.contains("swept swing") && text.contains("ω(t)"),
        "{text}"
    );
    snap!("sweep_amplitude_120x40", text);
}

/// w starts a sweep that moves only with time, keeps the panel's ω, stops with w, and
/// once stopped (or at its end) asks for no more frames.
#[test]
fn w_sweeps_and_stops_leaving_the_panel_omega() {
    let mut app = sweeping(2, Look::default(), 0, 0.0);
    let omega = app.params.omega;
    assert!(app.moving(), "a running sweep needs frames");
    let start = app.sweep.as_ref().map(|r| r.sweep.omega());
    update(&mut app, Action::Tick(1.0));
    let later = app.sweep.as_ref().map(|r| r.sweep.omega());
    assert!(later > start, "{start:?} then {later:?}");
    keys(&mut app, &[KeyCode::Char('w')]);
    assert!(!app.moving(), "a stopped sweep needs no frames");
    assert_eq!(app.params.omega, omega);
    assert!(
        app.status
            .as_deref()
            .is_some_and(|s| s.contains("sweep stopped"))
    );
    // Esc puts it away; w then starts afresh and, run to the end, stops by itself.
    keys(&mut app, &[KeyCode::Esc]);
    assert!(app.sweep.is_none());
    keys(&mut app, &[KeyCode::Char('w')]);
    for _ in 0..400 {
        update(&mut app, Action::Tick(0.25));
    }
    assert!(!app.moving());
    assert!(app.sweep.as_ref().is_some_and(|r| r.sweep.done()));
    assert_eq!(app.params.omega, omega);
    // Changing b puts a sweep of the old wing away; changing ω does not.
    keys(
        &mut app,
        &[
            KeyCode::Char('k'),
            KeyCode::Char('k'),
            KeyCode::Char('k'),
            KeyCode::Char('l'),
        ],
    );
    assert_eq!(app.selected, resonance::model::Param::Omega);
    assert!(app.sweep.is_some());
    keys(
        &mut app,
        &[KeyCode::Char('k'), KeyCode::Char('k'), KeyCode::Char('l')],
    );
    assert!(app.sweep.is_none());
}

/// The airplane wing with `damping` and the drive at the new ω_r (or ω0 with no peak), as
/// `--damping` starts the tutor.
fn with_damping(damping: f64) -> Params {
    let params = Params {
        damping,
        ..Params::airplane_w()
    };
    let a = resonance::model::Analysis::new(&params);
    Params {
        omega: a.resonance.omega_r().unwrap_or(a.omega0),
        ..params
    }
}

/// The figures of the audit at both sizes: lesson 7's A(ω) near the damping where its
/// marks crowd, lesson 8's roots on the axes, double, far apart and at 0, the flat and
/// obtuse phase triangles, and the ASCII wing (also enlarged with z at 80×24).
#[test]
fn figures_that_never_mislead() {
    let w = Params::airplane_w();
    let mut cases: Vec<(String, Params, usize)> = Vec::new();
    for b in [1800, 1900, 3000] {
        cases.push((format!("lesson07_b{b}"), with_damping(f64::from(b)), 6));
    }
    for b in [0, 5400, 9000] {
        cases.push((format!("lesson08_b{b}"), with_damping(f64::from(b)), 7));
    }
    cases.push((
        "lesson08_k0".to_string(),
        Params {
            stiffness: 0.0,
            omega: 1.0,
            ..w
        },
        7,
    ));
    cases.push((
        "lesson06_triangle_flat_b100".to_string(),
        Params {
            damping: 100.0,
            ..w
        },
        5,
    ));
    cases.push((
        "lesson06_triangle_flat_near_omega0".to_string(),
        Params { omega: 2.99, ..w },
        5,
    ));
    cases.push((
        "lesson06_triangle_obtuse".to_string(),
        Params { omega: 4.0, ..w },
        5,
    ));
    for (name, params, lesson) in cases {
        for (cols, rows) in [(80, 24), (120, 40)] {
            let mut app = app_with(params, lesson, Look::default());
            snap!(
                format!("{name}_{cols}x{rows}"),
                screen(&mut app, cols, rows)
            );
        }
    }
    let ascii = Look {
        ascii: true,
        no_color: true,
    };
    for (cols, rows) in [(80, 24), (120, 40)] {
        let mut app = app_with(w, 1, ascii);
        snap!(
            format!("lesson02_ascii_wing_{cols}x{rows}"),
            screen(&mut app, cols, rows)
        );
    }
    let mut app = app_with(w, 1, ascii);
    keys(&mut app, &[KeyCode::Char('z')]);
    let text = screen(&mut app, 80, 24);
    // The spring's coils, the damper's walls and the mass's box, in ASCII.
    assert!(text.contains("\\\\") && text.contains("//"), "{text}");
    assert!(text.contains("|   ") && text.contains("|----"), "{text}");
    snap!("lesson02_ascii_wing_80x24_enlarged", text);
}

/// A misconception a checkpoint reveals for the first time is recorded, not yet a reason
/// to review; met a second time (here: once before in Practice's marks) it brings its
/// topic back for review at once, however far off the schedule had put it.
#[test]
fn a_checkpoint_brings_a_topic_back_when_its_misconception_repeats() {
    use resonance::practice::Topic;
    use resonance::practice::records::schedule::Grade;
    let now = chrono::Utc::now();
    let topic = Topic::ResonantFrequency;
    // Once: recorded, and the topic's schedule is left alone.
    let mut app = checkpoint_app(7);
    keys(&mut app, &[KeyCode::Char('c'), KeyCode::Char('a')]);
    settle(&mut app);
    let store = app.checkpoints.store.as_ref().unwrap();
    assert_eq!(store.times_met("natural_for_resonant"), 1);
    assert!(
        !store.memories().contains_key(&topic),
        "reviewed after one meeting"
    );
    // Twice: a topic known well (next due weeks away) is due now.
    let mut app = checkpoint_app(7);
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
    keys(&mut app, &[KeyCode::Char('c'), KeyCode::Char('a')]);
    settle(&mut app);
    let store = app.checkpoints.store.as_ref().unwrap();
    assert_eq!(store.times_met("natural_for_resonant"), 2);
    let after = store.memories()[&topic];
    assert!(after.due <= chrono::Utc::now(), "{after:?}");
    assert_eq!(after.lapses, before.lapses + 1, "graded as a wrong attempt");
}
