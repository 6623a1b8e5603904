//! The terminal loop: raw mode and the alternate screen for as long as the tutor runs, and
//! the terminal given back on every way out — a normal quit, an error, a panic, or a
//! signal (SIGTERM, or SIGHUP when an SSH link drops).

use super::input::action_for;
use super::state::{Action, App, update};
use super::wire::Frugal;
use ratatui::Terminal;
use ratatui::backend::CrosstermBackend;
use ratatui::crossterm::event::{self, Event, KeyEventKind};
use ratatui::crossterm::terminal::{
    EnterAlternateScreen, LeaveAlternateScreen, disable_raw_mode, enable_raw_mode,
};
use ratatui::crossterm::{cursor, execute};
use std::io::{self, Stdout};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// Frames per second while the animation plays.
pub const FPS: u32 = 30;

/// Whether the terminal is ours (raw, alternate screen) and not yet given back.
static TAKEN: AtomicBool = AtomicBool::new(false);

/// Leaves raw mode and the alternate screen and shows the cursor. Safe to call twice: only
/// the first call after taking the terminal writes anything. (A second "leave the
/// alternate screen" would restore the cursor saved on entry, moving it back above a panic
/// message that was printed in between, where the shell's next prompt overwrites it.)
pub fn restore() {
    if TAKEN.swap(false, Ordering::SeqCst) {
        let _ = disable_raw_mode();
        let _ = execute!(io::stdout(), LeaveAlternateScreen, cursor::Show);
    }
}

/// Restores the terminal when dropped, so an early return cannot leave it raw.
struct Guard;

impl Drop for Guard {
    fn drop(&mut self) {
        restore();
    }
}

enum Input {
    Event(Event),
    /// A signal asked the tutor to stop.
    Stop,
    /// Reading the terminal failed; the message says why.
    Failed(String),
}

fn install_panic_hook() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        // Give the terminal back first, so the message lands on a normal screen.
        restore();
        previous(info);
    }));
}

fn spawn_readers(tx: mpsc::Sender<Input>) -> io::Result<()> {
    let keys = tx.clone();
    std::thread::Builder::new()
        .name("input".into())
        .spawn(move || {
            loop {
                let msg = match event::read() {
                    Ok(ev) => Input::Event(ev),
                    Err(e) => Input::Failed(format!("cannot read the terminal: {e}")),
                };
                let failed = matches!(msg, Input::Failed(_));
                if keys.send(msg).is_err() || failed {
                    break;
                }
            }
        })?;
    use signal_hook::consts::{SIGHUP, SIGTERM};
    let mut signals = signal_hook::iterator::Signals::new([SIGTERM, SIGHUP])?;
    std::thread::Builder::new()
        .name("signals".into())
        .spawn(move || {
            if signals.forever().next().is_some() {
                let _ = tx.send(Input::Stop);
            }
        })?;
    Ok(())
}

/// Runs the tutor until the user quits. The terminal is restored however this returns.
pub fn run(mut app: App) -> io::Result<()> {
    install_panic_hook();
    TAKEN.store(true, Ordering::SeqCst);
    enable_raw_mode()?;
    let _guard = Guard;
    execute!(io::stdout(), EnterAlternateScreen, cursor::Hide)?;
    let mut terminal = Terminal::new(Frugal::new(CrosstermBackend::new(io::stdout())))?;
    terminal.clear()?;
    let size = terminal.size()?;
    update(&mut app, Action::Resize(size.width, size.height));

    if app.lesson == 0 && app.params == crate::model::Params::airplane_w() && app.practice.is_none()
    {
        app.offer_resume();
    }

    let (tx, rx) = mpsc::channel();
    spawn_readers(tx)?;
    let result = event_loop(&mut terminal, &mut app, &rx);
    app.remember_place();
    result
}

/// For tests only (tests/cli/pty.rs): in a debug build (the one `cargo test` runs) with
/// RESONANCE_TEST_PANIC=1 in the environment, the key `!` panics, so a test can check that
/// a panic gives the terminal back. A release build never reads the variable, and without
/// it the key does nothing; it is not in the help.
fn test_panic_key(key: &event::KeyEvent) {
    if cfg!(debug_assertions)
        && key.code == event::KeyCode::Char('!')
        && std::env::var_os("RESONANCE_TEST_PANIC").is_some_and(|v| v == "1")
    {
        panic!("test panic: RESONANCE_TEST_PANIC=1 and `!` was pressed");
    }
}

fn event_loop(
    terminal: &mut Terminal<Frugal<CrosstermBackend<Stdout>>>,
    app: &mut App,
    rx: &mpsc::Receiver<Input>,
) -> io::Result<()> {
    let frame = Duration::from_secs(1) / FPS;
    let mut next_frame = Instant::now() + frame;
    let mut last_tick = Instant::now();
    loop {
        terminal.draw(|f| f.render_widget(&*app, f.area()))?;
        if app.quit {
            return Ok(());
        }
        // Idle means idle: block until a key arrives unless the animation is playing.
        let input = if app.anim.playing {
            let now = Instant::now();
            match rx.recv_timeout(next_frame.saturating_duration_since(now)) {
                Ok(input) => Some(input),
                Err(mpsc::RecvTimeoutError::Timeout) => None,
                Err(mpsc::RecvTimeoutError::Disconnected) => return Ok(()),
            }
        } else {
            match rx.recv() {
                Ok(input) => Some(input),
                Err(_) => return Ok(()),
            }
        };
        match input {
            None => {}
            Some(Input::Stop) => return Ok(()),
            Some(Input::Failed(msg)) => return Err(io::Error::other(msg)),
            Some(Input::Event(Event::Key(key))) if key.kind == KeyEventKind::Press => {
                test_panic_key(&key);
                let was_playing = app.anim.playing;
                if let Some(action) = action_for(&app.mode, key) {
                    update(app, action);
                }
                if app.anim.playing && !was_playing {
                    last_tick = Instant::now();
                    next_frame = last_tick + frame;
                }
            }
            Some(Input::Event(Event::Resize(w, h))) => {
                update(app, Action::Resize(w, h));
                terminal.autoresize()?;
            }
            Some(Input::Event(_)) => {}
        }
        // A frame is due (whether or not a key also came): advance by the wall time that
        // passed, and schedule the next frame from the previous deadline so the rate
        // does not drift.
        let now = Instant::now();
        if app.anim.playing && now >= next_frame {
            update(app, Action::Tick((now - last_tick).as_secs_f64()));
            last_tick = now;
            next_frame += frame;
            if next_frame < now {
                next_frame = now + frame;
            }
        }
    }
}
