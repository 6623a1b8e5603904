//! Input that cannot break the tutor: long random sequences of key events, typed garbage,
//! resizes from 1×1 to 300×100 and animation ticks, rendering after every event (a frame
//! identical in every input of the view to the one before is not drawn twice: the view is
//! a pure function of the App).
//!
//! After each event: no panic, the parameters still pass their rules, the Analysis is the
//! one for those parameters, no "NaN"/"inf" reaches the screen, and nothing is drawn
//! outside the area the tutor was given.
//!
//! `cargo test` runs 40 000 events, in two tests the harness runs in parallel, each with
//! a fixed seed (so a failure reproduces), as sequences of 2000 events (long ones, so
//! sessions get deep: every mode is reached, and every bound key is pressed hundreds of
//! times). Set RESONANCE_ROBUST_EVENTS for more events and
//! RESONANCE_ROBUST_SEED (a number) for other sequences, e.g.
//! `RESONANCE_ROBUST_EVENTS=2000000 RESONANCE_ROBUST_SEED=7 cargo test --release --test robust_keys`.

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyModifiers};
use ratatui::layout::Rect;
use ratatui::widgets::Widget;
use resonance::lessons::{self, Lesson};
use resonance::model::{Params, SETUPS};
use resonance::tui::input::action_for;
use resonance::tui::{Action, App, Look, Mode, update};

const DEFAULT_EVENTS: usize = 40_000;
const EVENTS_PER_CASE: usize = 2_000;
/// The run is split over this many tests, which the harness runs in parallel.
const SHARDS: usize = 2;
/// Drawn around the tutor's area; a cell that changes means something drew outside it.
const SENTINEL: &str = "§";

#[derive(Clone)]
enum Ev {
    Key(KeyEvent),
    Resize(u16, u16),
    Tick(f64),
}

/// Short, so a failing sequence of 2000 events stays readable: `S-Left`, `C-c`, `'x'`,
/// `120x40`, `tick 0.03`; `(release)`/`(repeat)` mark the other key kinds.
impl std::fmt::Debug for Ev {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Ev::Key(k) => {
                for (m, p) in [
                    (KeyModifiers::CONTROL, "C-"),
                    (KeyModifiers::ALT, "M-"),
                    (KeyModifiers::SHIFT, "S-"),
                ] {
                    if k.modifiers.contains(m) {
                        f.write_str(p)?;
                    }
                }
                match k.code {
                    KeyCode::Char(c) => write!(f, "{c:?}")?,
                    code => write!(f, "{code:?}")?,
                }
                match k.kind {
                    KeyEventKind::Press => Ok(()),
                    KeyEventKind::Release => f.write_str("(release)"),
                    KeyEventKind::Repeat => f.write_str("(repeat)"),
                }
            }
            Ev::Resize(w, h) => write!(f, "{w}x{h}"),
            Ev::Tick(dt) => write!(f, "tick {dt}"),
        }
    }
}

fn key(code: KeyCode) -> KeyEvent {
    KeyEvent::new(code, KeyModifiers::NONE)
}

fn shifted(code: KeyCode) -> KeyEvent {
    KeyEvent::new(code, KeyModifiers::SHIFT)
}

/// Every key in the key table (input::KEYS), with and without Shift where it matters.
fn bound_keys() -> Vec<KeyEvent> {
    use KeyCode::*;
    let mut keys = vec![
        key(Up),
        key(Down),
        key(Left),
        key(Right),
        shifted(Up),
        shifted(Down),
        shifted(Left),
        shifted(Right),
        key(Enter),
        key(Backspace),
        key(PageUp),
        key(PageDown),
        shifted(Char('H')),
        shifted(Char('L')),
    ];
    for c in "hjklHLrsnpty?[]f +=-0123456789xRc".chars() {
        keys.push(key(Char(c)));
    }
    // The Practice screen's commands, and the line-editing keys of both input lines.
    keys.extend([key(Tab), shifted(BackTab), key(Home), key(End), key(Delete)]);
    for c in "xglnpro".chars().chain("uwkabefhd".chars()) {
        keys.push(KeyEvent::new(Char(c), KeyModifiers::CONTROL));
    }
    keys
}

/// Keys that leave (or may leave) the tutor; kept rarer so sessions get deep.
fn leaving_keys() -> Vec<KeyEvent> {
    vec![
        key(KeyCode::Esc),
        key(KeyCode::Char('q')),
        KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL),
    ]
}

/// Keys the tutor does not bind, and events it must ignore.
fn unbound_keys() -> Vec<KeyEvent> {
    use KeyCode::*;
    let mut release = key(Char('l'));
    release.kind = KeyEventKind::Release;
    let mut repeat = key(Right);
    repeat.kind = KeyEventKind::Repeat;
    vec![
        key(Insert),
        key(F(1)),
        key(F(12)),
        key(Null),
        KeyEvent::new(Char('y'), KeyModifiers::CONTROL),
        KeyEvent::new(Char('l'), KeyModifiers::ALT),
        KeyEvent::new(Enter, KeyModifiers::CONTROL),
        release,
        repeat,
    ]
}

/// Characters a student might type into the value box, or paste by mistake.
fn typed_char() -> impl Strategy<Value = char> {
    prop_oneof![
        6 => prop::sample::select("0123456789".chars().collect::<Vec<_>>()),
        4 => prop::sample::select(".eE-+".chars().collect::<Vec<_>>()),
        1 => prop::sample::select(" _,xinfNaa∞é√½\u{200b}\u{301}😀".chars().collect::<Vec<_>>()),
        1 => any::<char>(),
    ]
}

/// Terminal sizes from 1×1 to 300×100. Below 64×20 the tutor only says it needs more room,
/// so a third of the sizes are there; most of the rest are the sizes people use, and big
/// screens (slow to draw in a debug build) come up often enough to be covered.
fn size() -> impl Strategy<Value = (u16, u16)> {
    prop_oneof![
        2 => (1u16..64, 1u16..=100),
        1 => (64u16..=300, 1u16..20),
        4 => (64u16..=140, 20u16..=45),
        1 => (140u16..=300, 45u16..=100),
        2 => prop::sample::select(vec![(64, 20), (80, 24), (120, 40), (1, 1), (300, 100)]),
    ]
}

fn event() -> impl Strategy<Value = Ev> {
    prop_oneof![
        38 => prop::sample::select(bound_keys()).prop_map(Ev::Key),
        3 => prop::sample::select(leaving_keys()).prop_map(Ev::Key),
        2 => prop::sample::select(unbound_keys()).prop_map(Ev::Key),
        20 => typed_char().prop_map(|c| Ev::Key(key(KeyCode::Char(c)))),
        8 => size().prop_map(|(w, h)| Ev::Resize(w, h)),
        5 => prop_oneof![0.0..0.1f64, 0.0..100.0f64, Just(1e9)].prop_map(Ev::Tick),
    ]
}

fn fresh(lessons: &[Lesson], size: (u16, u16), seed: u64) -> App {
    // Every look in turn: colour, NO_COLOR, ASCII, both.
    let look = Look {
        ascii: seed % 4 >= 2,
        no_color: seed % 2 == 1,
    };
    let mut app = App::new(lessons.to_vec(), Params::airplane_w(), 0, look);
    // Practice opened once without a progress file, so `x` never writes to the user's data
    // folder; Esc comes back to the lesson.
    app.open_practice(seed, true);
    update(&mut app, Action::Cancel);
    assert_eq!(app.mode, Mode::Normal);
    assert!(
        app.practice.as_ref().and_then(|p| p.store.path()).is_none(),
        "the practice store must be in memory"
    );
    update(&mut app, Action::Resize(size.0, size.1));
    app
}

/// "NaN", or "inf" standing as a word of its own ("infinite" is fine; so is ∞). `row` holds
/// one byte per cell: the cell's symbol if it is one ASCII byte, else 0 (neither word can
/// run through a wider symbol).
fn leaks_non_finite(row: &[u8]) -> bool {
    let Ok(text) = std::str::from_utf8(row) else {
        return true;
    };
    if text.contains("NaN") {
        return true;
    }
    if !text.contains("inf") {
        return false;
    }
    let letter = |j: Option<usize>| {
        j.and_then(|j| row.get(j))
            .is_some_and(u8::is_ascii_alphabetic)
    };
    text.match_indices("inf")
        .any(|(i, _)| !letter(i.checked_sub(1)) && !letter(Some(i + 3)))
}

/// Renders the tutor into a `w`×`h` area inset by one cell in a buffer whose outer ring
/// holds a sentinel, and checks everything a user could see.
fn render_and_check(app: &App, buf: &mut Buffer) -> Result<(), TestCaseError> {
    let (w, h) = app.size;
    let outer = Rect::new(0, 0, w + 2, h + 2);
    if buf.area == outer {
        buf.reset();
    } else {
        *buf = Buffer::empty(outer);
    }
    let ring: Vec<(u16, u16)> = (0..outer.width)
        .flat_map(|x| [(x, 0), (x, outer.height - 1)])
        .chain((1..outer.height - 1).flat_map(|y| [(0, y), (outer.width - 1, y)]))
        .collect();
    for &(x, y) in &ring {
        buf[(x, y)].set_symbol(SENTINEL);
    }
    let inner = Rect::new(1, 1, w, h);
    app.render(inner, buf);
    prop_assert_eq!(buf.area, outer, "rendering resized the buffer");
    for &(x, y) in &ring {
        prop_assert_eq!(
            buf[(x, y)].symbol(),
            SENTINEL,
            "drew outside its {}×{} area at ({}, {})",
            w,
            h,
            x,
            y
        );
    }
    let mut row = Vec::with_capacity(usize::from(w));
    for (y, cells) in buf.content.chunks(usize::from(outer.width)).enumerate() {
        row.clear();
        row.extend(cells.iter().map(|c| match c.symbol().as_bytes() {
            [b] if b.is_ascii() => *b,
            _ => 0,
        }));
        // In ASCII, ∞ is written "inf" on purpose; NaN never is.
        let leak = if app.look.ascii {
            row.windows(3).any(|w| w == b"NaN")
        } else {
            leaks_non_finite(&row)
        };
        if leak {
            let text: String = cells.iter().map(|c| c.symbol()).collect();
            prop_assert!(
                false,
                "non-finite number on screen at {}×{}, row {}: {:?}\nparams {:?}",
                w,
                h,
                y,
                text,
                app.params
            );
        }
    }
    Ok(())
}

fn check_state(app: &App) -> Result<(), TestCaseError> {
    let p = app.params;
    prop_assert!(
        Params::new(p.mass, p.stiffness, p.damping, p.force, p.omega, p.x0, p.v0).is_ok(),
        "parameters broke their rules: {:?}",
        p
    );
    prop_assert_eq!(app.analysis.params, p, "the Analysis is stale");
    prop_assert!(app.lesson < app.lessons.len());
    prop_assert!(app.anim.t.is_finite() && app.anim.t >= 0.0);
    prop_assert!(app.anim.t <= app.curves.t_end);
    if let Mode::Edit { line, .. } = &app.mode {
        prop_assert!(
            line.len() <= resonance::tui::state::MAX_VALUE,
            "the value box grew without bound"
        );
    }
    if let Mode::Setups { cursor } = app.mode {
        prop_assert!(cursor < SETUPS.len());
    }
    if let Mode::Contents { cursor } = app.mode {
        prop_assert!(cursor < app.lessons.len());
    }
    Ok(())
}

/// Everything the view reads. The view is a pure function of the App, so a frame whose
/// fingerprint matches the last one drawn would be the same frame and is not drawn again.
fn fingerprint(app: &App) -> String {
    format!(
        "{:?}|{}|{}|{}|{}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}",
        app.size,
        app.lesson,
        app.scroll,
        app.reading,
        app.figure,
        app.mode,
        app.params,
        app.selected,
        app.status,
        app.anim,
        app.setup,
        app.look,
        app.checkpoints.run
    )
}

/// Where in the sequence a check failed, and in what state.
fn context(i: usize, ev: &Ev, app: &App, e: TestCaseError) -> TestCaseError {
    TestCaseError::fail(format!(
        "after event #{i} ({ev:?}), mode {:?}, lesson {}, {}x{}: {e}",
        app.mode,
        app.lesson + 1,
        app.size.0,
        app.size.1
    ))
}

/// A bit for each mode, to show every one was reached.
fn mode_bit(mode: &Mode) -> u8 {
    match mode {
        Mode::Normal => 1,
        Mode::Edit { .. } => 2,
        Mode::Help => 4,
        Mode::Contents { .. } => 8,
        Mode::Setups { .. } => 16,
        Mode::Command => 32,
        Mode::Practice => 64,
        Mode::Checkpoint => 128,
    }
}
const ALL_MODES: u8 = 255;

/// Bound keys pressed at least this many times in each shard's run.
const PRESSES_PER_KEY: u32 = 100;

/// The bound keys, each once (a key event equals its Shift+ form when the letter is a
/// capital: 'H' is Shift+H).
fn distinct_bound_keys() -> Vec<KeyEvent> {
    let mut keys: Vec<KeyEvent> = Vec::new();
    for k in bound_keys() {
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    keys
}

fn run(
    events: &[Ev],
    lessons: &[Lesson],
    buf: &mut Buffer,
    seen: &mut u8,
    pressed: &mut [u32],
) -> Result<(), TestCaseError> {
    let bound = distinct_bound_keys();
    let mut seed = 1;
    let mut app = fresh(lessons, (80, 24), seed);
    render_and_check(&app, buf)?;
    let mut last = fingerprint(&app);
    for (i, ev) in events.iter().enumerate() {
        match *ev {
            Ev::Key(k) => {
                if let Some(n) = bound.iter().position(|b| *b == k) {
                    pressed[n] += 1;
                }
                if let Some(action) = action_for(&app.mode, k) {
                    update(&mut app, action);
                }
            }
            Ev::Resize(w, h) => update(&mut app, Action::Resize(w, h)),
            Ev::Tick(dt) => update(&mut app, Action::Tick(dt)),
        }
        if app.quit {
            // Quitting is allowed; the run goes on with a new tutor at the same size.
            seed += 1;
            app = fresh(lessons, app.size, seed);
        }
        check_state(&app).map_err(|e| context(i, ev, &app, e))?;
        prop_assert!(
            app.practice.as_ref().and_then(|p| p.store.path()).is_none(),
            "a progress file was opened"
        );
        *seen |= mode_bit(&app.mode);
        let now = fingerprint(&app);
        // The Practice screen's session is not in the fingerprint: always draw it.
        if now != last || app.mode == Mode::Practice {
            render_and_check(&app, buf).map_err(|e| context(i, ev, &app, e))?;
            last = now;
        }
    }
    Ok(())
}

/// Runs `total / SHARDS` events (rounded up to whole cases) with its own seed, so the
/// shards, run in parallel by the test harness, cover different sequences.
fn run_shard(shard: u8) {
    let total = std::env::var("RESONANCE_ROBUST_EVENTS")
        .ok()
        .and_then(|s| s.parse::<usize>().ok())
        .unwrap_or(DEFAULT_EVENTS);
    let cases = total.div_ceil(EVENTS_PER_CASE * SHARDS).max(1);
    let lessons = lessons::builtin().unwrap();
    let config = Config {
        cases: u32::try_from(cases).unwrap(),
        // Shrinking a 2000-event sequence is slow; a failure prints the whole sequence.
        max_shrink_iters: 64,
        failure_persistence: None,
        ..Config::default()
    };
    let mut seed = [0u8; 32];
    seed[0] = shard;
    let extra: u64 = std::env::var("RESONANCE_ROBUST_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    seed[1..9].copy_from_slice(&extra.to_le_bytes());
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &seed);
    let mut runner = TestRunner::new_with_rng(config, rng);
    let buf = std::cell::RefCell::new(Buffer::empty(Rect::new(0, 0, 1, 1)));
    let seen = std::cell::Cell::new(0u8);
    let pressed = std::cell::RefCell::new(vec![0u32; distinct_bound_keys().len()]);
    runner
        .run(&prop::collection::vec(event(), EVENTS_PER_CASE), |events| {
            let mut modes = seen.get();
            let result = run(
                &events,
                &lessons,
                &mut buf.borrow_mut(),
                &mut modes,
                &mut pressed.borrow_mut(),
            );
            seen.set(modes);
            result
        })
        .unwrap();
    // Every key of the table, many times over (unless RESONANCE_ROBUST_EVENTS asked for
    // a short run).
    if total >= DEFAULT_EVENTS {
        let pressed = pressed.borrow();
        for (k, n) in distinct_bound_keys().iter().zip(pressed.iter()) {
            assert!(
                *n >= PRESSES_PER_KEY,
                "{:?} was pressed only {n} times",
                Ev::Key(*k)
            );
        }
    }
    assert_eq!(
        seen.get(),
        ALL_MODES,
        "some mode was never reached (bits: Normal 1, Edit 2, Help 4, Contents 8, Setups 16, \
         Command 32, Practice 64, Checkpoint 128)"
    );
}

#[test]
fn random_keys_resizes_and_ticks_never_break_the_tutor_1() {
    run_shard(1);
}

#[test]
fn random_keys_resizes_and_ticks_never_break_the_tutor_2() {
    run_shard(2);
}

#[test]
fn the_leak_check_sees_nan_and_inf_but_not_words() {
    let leaks = |s: &str| leaks_non_finite(s.as_bytes());
    assert!(leaks("A = NaN m"));
    assert!(leaks("Q = inf"));
    assert!(leaks("inf"));
    assert!(leaks("x = -inf m"));
    assert!(!leaks("grows to infinity"));
    assert!(!leaks("an infinite amplitude, Q = ∞"));
}
