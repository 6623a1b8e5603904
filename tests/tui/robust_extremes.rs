//! Parameter editing at the extremes: fine and coarse steps up and down from every
//! boundary (the smallest mass, no damping, no drive, no spring, the largest values, …)
//! and exact values typed at and past the limits. No step may put NaN or ∞ into the
//! Analysis or on the screen; a step past a rule clamps to its bound or is refused with a
//! message naming the parameter.

use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use ratatui::layout::Rect;
use ratatui::widgets::Widget;
use resonance::lessons::{self, Lesson};
use resonance::model::params::{MAX_MAGNITUDE, MIN_MASS};
use resonance::model::{Analysis, Curves, Param, Params, SETUPS};

/// Steps in each direction from each starting point.
const STEPS: usize = 4;
use resonance::tui::input::action_for;
use resonance::tui::{Action, App, Look, Mode, update};

/// Values at and near each parameter's bounds.
fn extremes(param: Param) -> Vec<f64> {
    let huge = [MAX_MAGNITUDE, 9.9e49, 1e49, 1e30];
    let tiny = [1e-50, 1e-49, 1e-30, 1e-10];
    let mut v: Vec<f64> = match param {
        Param::Mass => vec![MIN_MASS, 1.1e-50, 1e-3],
        Param::Stiffness | Param::Damping | Param::Omega => vec![0.0],
        Param::Force | Param::X0 | Param::V0 => {
            vec![0.0, -MAX_MAGNITUDE, -1e-50, -1.0]
        }
    };
    v.extend(huge);
    v.extend(tiny);
    v
}

/// Starting points: Airplane W, every setup, and the corners where derived quantities are
/// largest or vanish.
fn bases() -> Vec<Params> {
    let w = Params::airplane_w();
    // Airplane W and the undamped pure resonance (the other setups only move b and ω).
    let mut bases: Vec<Params> = vec![w, SETUPS[3].params];
    bases.push(Params {
        mass: MIN_MASS,
        stiffness: MAX_MAGNITUDE,
        damping: 0.0,
        ..w
    });
    bases.push(Params {
        mass: MAX_MAGNITUDE,
        stiffness: 0.0,
        damping: 0.0,
        omega: 0.0,
        ..w
    });
    bases.push(Params {
        mass: MIN_MASS,
        stiffness: 0.0,
        damping: MAX_MAGNITUDE,
        force: -MAX_MAGNITUDE,
        omega: MAX_MAGNITUDE,
        x0: MAX_MAGNITUDE,
        v0: -MAX_MAGNITUDE,
    });
    bases
}

/// Debug text of every number derived (f64's Debug writes NaN, inf and -inf as such).
/// Returns the text around the first non-finite number, if any.
fn non_finite_in(a: &Analysis, c: &Curves) -> Option<String> {
    let text = format!("{a:?}\n{c:?}");
    let at = text.find("NaN").or_else(|| text.find("inf"))?;
    let from = text[..at]
        .char_indices()
        .rev()
        .nth(300)
        .map_or(0, |(i, _)| i);
    let to = text[at..]
        .char_indices()
        .nth(100)
        .map_or(text.len(), |(i, _)| at + i);
    Some(format!("…{}…", &text[from..to]))
}

fn render(app: &App, w: u16, h: u16) -> String {
    let mut buf = Buffer::empty(Rect::new(0, 0, w, h));
    app.render(buf.area, &mut buf);
    buf.content
        .chunks(usize::from(w))
        .map(|row| row.iter().map(|c| c.symbol()).collect::<String>() + "\n")
        .collect()
}

/// "NaN", or "inf" as a word of its own (the lesson text says "infinite"; ∞ is fine).
fn leaks(screen: &str) -> bool {
    let b = screen.as_bytes();
    let letter = |j: Option<usize>| {
        j.and_then(|j| b.get(j))
            .is_some_and(u8::is_ascii_alphabetic)
    };
    screen.contains("NaN")
        || screen
            .match_indices("inf")
            .any(|(i, _)| !letter(i.checked_sub(1)) && !letter(Some(i + 3)))
}

fn check(app: &App, what: &str) {
    check_at(app, what, (80, 24));
}

fn check_at(app: &App, what: &str, (w, h): (u16, u16)) {
    let p = app.params;
    assert!(
        Params::new(p.mass, p.stiffness, p.damping, p.force, p.omega, p.x0, p.v0).is_ok(),
        "{what}: parameters broke a rule: {p:?}"
    );
    assert_eq!(app.analysis.params, p, "{what}: stale Analysis");
    if let Some(text) = non_finite_in(&app.analysis, &app.curves) {
        panic!("{what}: a derived number is not finite for {p:?}:\n{text}");
    }
    let screen = render(app, w, h);
    assert!(
        !leaks(&screen),
        "{what}: NaN/inf on screen at {w}x{h} for {p:?}:\n{screen}"
    );
}

fn select(app: &mut App, param: Param) {
    while app.selected != param {
        update(app, Action::SelectNext);
    }
}

fn press(app: &mut App, code: KeyCode) {
    if let Some(a) = action_for(&app.mode, KeyEvent::new(code, KeyModifiers::NONE)) {
        update(app, a);
    }
}

fn new_app(lessons: &[Lesson], params: Params, lesson: usize) -> App {
    let mut app = App::new(lessons.to_vec(), params, lesson, Look::default());
    update(&mut app, Action::Resize(80, 24));
    app
}

/// A step either changed the value (status cleared), held it at an inclusive bound it
/// clamps to, or was refused with a message naming the parameter.
fn check_step(app: &App, param: Param, before: f64, what: &str) {
    let after = app.params.get(param);
    if after == before {
        let at_clamp = after == 0.0
            && matches!(param, Param::Stiffness | Param::Damping | Param::Omega)
            && app.status.is_none();
        let refused = app
            .status
            .as_deref()
            .is_some_and(|s| s.contains(param.name()) && s.contains("must be"));
        assert!(
            at_clamp || refused,
            "{what}: {param} stayed at {before:e} without a reason: status {:?}",
            app.status
        );
    } else {
        // The one note a step leaves: that it stopped on a landmark on its way.
        let landmark = app.status.as_deref().is_some_and(|s| {
            s.starts_with(&format!("{} = ", param.symbol()))
                && (s.ends_with("critical damping")
                    || s.contains("ω = ω0")
                    || s.contains("ω = ω_r"))
        });
        assert!(
            app.status.is_none() || landmark,
            "{what}: stale status {:?}",
            app.status
        );
    }
}

/// Steps from every boundary of the starting points `bases` (an index range of
/// [`bases`]); returns how many screens were drawn and checked. A state identical to the
/// one just checked (a step refused again, with the same message) is the same screen (the
/// view is a pure function of the App) and is not drawn twice.
fn steps_from_boundaries(which: std::ops::Range<usize>) -> usize {
    let lessons = lessons::builtin().unwrap();
    let mut screens = 0;
    for (b, base) in bases().into_iter().enumerate() {
        if !which.contains(&b) {
            continue;
        }
        for param in Param::ALL {
            for value in extremes(param) {
                let Ok(start) = base.with(param, value) else {
                    continue;
                };
                // Spread the lessons (and so the figures) over the starting points.
                let lesson = (screens + b) % lessons.len();
                let mut first = new_app(&lessons, start, lesson);
                select(&mut first, param);
                check(&first, &format!("base {b}, {param} = {value:e}"));
                for (up, coarse) in [(true, false), (false, false), (true, true), (false, true)] {
                    let mut app = first.clone();
                    let what = format!("base {b}, {param} = {value:e}, up {up}, coarse {coarse}");
                    let mut last = (app.params, app.status.clone(), (80, 24));
                    for i in 0..STEPS {
                        let before = app.params.get(param);
                        update(&mut app, Action::Step { up, coarse });
                        let what = format!("{what}, step {i}");
                        check_step(&app, param, before, &what);
                        // Every fourth screen wide, where the plots have room for detail.
                        let size = if screens % 4 == 3 {
                            (160, 50)
                        } else {
                            (80, 24)
                        };
                        let now = (app.params, app.status.clone(), size);
                        if now == last {
                            continue;
                        }
                        check_at(&app, &what, size);
                        last = now;
                        screens += 1;
                    }
                }
                // The other parameters, stepped while this one sits at its extreme.
                let mut app = first;
                for other in Param::ALL {
                    select(&mut app, other);
                    let before = app.params.get(other);
                    update(
                        &mut app,
                        Action::Step {
                            up: true,
                            coarse: true,
                        },
                    );
                    let what = format!("base {b}, {param} = {value:e}, then {other} stepped up");
                    check_step(&app, other, before, &what);
                    check(&app, &what);
                }
            }
        }
    }
    screens
}

// In two halves, which the harness runs in parallel.
#[test]
fn steps_from_every_boundary_keep_every_number_finite_1() {
    let screens = steps_from_boundaries(0..3);
    assert!(screens > 500, "{screens}");
}

#[test]
fn steps_from_every_boundary_keep_every_number_finite_2() {
    let screens = steps_from_boundaries(3..5);
    assert!(screens > 500, "{screens}");
}

#[test]
fn values_typed_at_and_past_the_limits_are_taken_or_refused_with_a_reason() {
    let lessons = lessons::builtin().unwrap();
    let typed = [
        "1e50", "1e51", "-1e50", "-1e51", "1e-50", "1e-51", "5e-324", "1e-310", "-0", "0", "1e308",
        "1e309", "inf", "-inf", "NaN", "1e", "e5", ".", "-", "--1", "0x10", "1_000", "１２", "",
    ];
    for param in Param::ALL {
        for text in typed {
            let mut app = new_app(&lessons, Params::airplane_w(), 8);
            select(&mut app, param);
            press(&mut app, KeyCode::Enter);
            for c in text.chars() {
                press(&mut app, KeyCode::Char(c));
            }
            let before = app.params;
            press(&mut app, KeyCode::Enter);
            let what = format!("{param} typed {text:?}");
            if text.trim().parse::<f64>().is_ok_and(|v| !v.is_finite()) {
                // The refusal names the value ("mass = inf is not allowed: mass must be a
                // finite number", or for 1e309 that it is beyond what a number can hold);
                // the screen is checked once it is closed.
                assert!(
                    matches!(&app.mode, Mode::Edit { error: Some(e), .. }
                        if e.contains("finite") || e.contains("beyond what a number can hold")),
                    "{what}: {:?}",
                    app.mode
                );
                assert_eq!(app.params, before, "{what}");
                press(&mut app, KeyCode::Esc);
            }
            match &app.mode {
                Mode::Normal => assert!(app.status.is_none(), "{what}: {:?}", app.status),
                Mode::Edit { error: Some(e), .. } => {
                    assert!(e.contains(param.name()), "{what}: {e}");
                    assert_eq!(app.params, before, "{what}");
                }
                other => panic!("{what}: {other:?}"),
            }
            check(&app, &what);
            // And stepping on from whatever was accepted.
            press(&mut app, KeyCode::Esc);
            for (up, coarse) in [(true, false), (false, false), (true, true), (false, true)] {
                let before = app.params.get(param);
                update(&mut app, Action::Step { up, coarse });
                check_step(&app, param, before, &format!("{what}, then a step"));
                check(&app, &format!("{what}, then a step"));
            }
        }
    }
}
