//! The terminal loop: raw mode and the alternate screen for as long as the tutor runs, and
//! the terminal given back on every way out — a normal quit, an error, a panic, an
//! allocation failure, or a signal.
//!
//! Input is read from the terminal by this module itself, not by crossterm's event reader
//! (see tty.rs for why): a thread blocks in `read(2)` on stdin and hands the bytes over a
//! bounded channel; the loop decodes them with [`Decoder`], which knows when a partial
//! escape sequence has waited long enough.
//!
//! One wake-up rule drives the loop ([`wake_at`]): it sleeps until input comes, or until
//! the earliest moment the state asks for — the next animation frame while it plays, or
//! the decoder's deadline while an `ESC` waits for the rest of its sequence. Nothing
//! else wakes it, so an idle tutor uses no CPU.
//!
//! Signals (through signal-hook's iterator, on a thread of their own):
//! - SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGALRM, SIGUSR1, SIGUSR2: the terminal is given back
//!   and the process exits with 128 + the signal's number, as a shell reports a process
//!   the signal ended.
//! - SIGTSTP, or Ctrl-Z (which raw mode delivers as a byte): the terminal is given back
//!   and the process stops; SIGCONT takes the terminal again and redraws everything. Only
//!   when a job-control shell can continue it ([`can_suspend`]); otherwise the tutor says
//!   "cannot suspend: no shell to return to" and carries on.
//! - SIGWINCH: the screen is laid out again for the new size.
//!
//! A hangup (the SSH link drops, the window is closed: the terminal's master side goes)
//! is a clean exit, as in `less`, `vim` and `tmux`: an end of file or an error reading the
//! terminal, a failed write to it, or a SIGHUP with the terminal gone stops the drawing;
//! everything is saved as on a quit (an exam round marked as it stands, the lesson and
//! setup being read) and the process exits with 129, writing nothing more to the
//! terminal that went. SIGPIPE stays ignored (Rust's default), so a write to a closed
//! terminal is an error, never a death.
//!
//! The drawing area is at most [`MAX_COLS`]×[`MAX_ROWS`] cells, whatever size the terminal
//! reports: beyond that the tutor draws in the top-left corner and says so on its last
//! row, so memory stays bounded (a 65535×65535 report would otherwise ask for hundreds
//! of gigabytes of cells).

use super::input::action_for;
use super::state::{Action, App, Mode};
use super::tty::Decoder;
use super::update;
use super::wire::{Frugal, Op, Sink};
use crate::practice::records::progress::EXIT_WAIT;
use ratatui::Terminal;
use ratatui::backend::{Backend, ClearType, CrosstermBackend, WindowSize};
use ratatui::buffer::Cell;
use ratatui::crossterm::event::{
    DisableBracketedPaste, EnableBracketedPaste, Event, KeyCode, KeyEvent, KeyModifiers,
};
use ratatui::crossterm::terminal::{
    EnterAlternateScreen, LeaveAlternateScreen, disable_raw_mode, enable_raw_mode,
};
use ratatui::crossterm::{cursor, execute};
use ratatui::layout::{Position, Rect, Size};
use ratatui::style::{Modifier, Style};
use ratatui::text::Line;
use std::io::{self, Read, Stdout, Write};
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// Frames per second while the animation plays.
pub const FPS: u32 = 30;
/// Widest and tallest area drawn, in cells.
pub const MAX_COLS: u16 = 1000;
pub const MAX_ROWS: u16 = 500;
/// Most bytes of input decoded before the screen is drawn again, so a flood of input
/// still shows progress (and a q in it is still read soon after).
const MAX_BATCH: usize = 1 << 20;

/// Whether the terminal is ours (raw, alternate screen) and not yet given back.
static TAKEN: AtomicBool = AtomicBool::new(false);

/// What the emergency path writes to leave the tutor's screen: no bracketed paste, the
/// main screen, the cursor shown.
const LEAVE: &[u8] = b"\x1b[?1006l\x1b[?1000l\x1b[?2004l\x1b[?1049l\x1b[?25h";

/// Mouse reporting for the wheel: button presses (1000) in SGR form (1006), which has
/// no limit on the column and ends in a letter the decoder bounds. Motion (1002, 1003)
/// is never asked for, so a moving mouse sends nothing.
const MOUSE_ON: &[u8] = b"\x1b[?1000h\x1b[?1006h";
const MOUSE_OFF: &[u8] = b"\x1b[?1006l\x1b[?1000l";

/// The terminal's settings before raw mode, for the emergency path (which may not lock or
/// allocate, so cannot go through crossterm).
#[cfg(unix)]
static SAVED: std::sync::OnceLock<libc::termios> = std::sync::OnceLock::new();
/// Set when the emergency path gave the terminal back and the tutor went on (a fallible
/// allocation that failed): the loop takes the terminal again.
static EMERGENCY: AtomicBool = AtomicBool::new(false);

/// Leaves raw mode and the alternate screen and shows the cursor. Safe to call twice: only
/// the first call after taking the terminal writes anything. (A second "leave the
/// alternate screen" would restore the cursor saved on entry, moving it back above a panic
/// message that was printed in between, where the shell's next prompt overwrites it.)
pub fn restore() {
    if TAKEN.swap(false, Ordering::SeqCst) {
        let _ = disable_raw_mode();
        let _ = io::Write::write_all(&mut io::stdout(), MOUSE_OFF);
        let _ = execute!(
            io::stdout(),
            DisableBracketedPaste,
            LeaveAlternateScreen,
            cursor::Show
        );
    }
}

/// Gives the terminal back using only async-signal-safe calls (`write`, `tcsetattr`), for
/// an abort and an allocation failure, where neither locks nor memory can be had.
pub fn restore_in_emergency() {
    if TAKEN.swap(false, Ordering::SeqCst) {
        EMERGENCY.store(true, Ordering::SeqCst);
        #[cfg(unix)]
        // SAFETY: write(2) and tcsetattr(3) are async-signal-safe; the buffer and the
        // saved settings are statics that live for the whole process.
        unsafe {
            let _ = libc::write(1, LEAVE.as_ptr().cast(), LEAVE.len());
            if let Some(t) = SAVED.get() {
                let _ = libc::tcsetattr(0, libc::TCSANOW, t);
            }
        }
    }
}

/// The system allocator, giving the terminal back before an allocation fails, so the
/// "memory allocation of N bytes failed" message that follows lands on a usable screen.
/// Installed as the global allocator by the binary (src/main.rs). A failure that the
/// program survives (a fallible reservation) costs one full redraw: the loop takes the
/// terminal again.
pub struct RestoringAllocator;

// SAFETY: every call is forwarded to the system allocator unchanged.
unsafe impl std::alloc::GlobalAlloc for RestoringAllocator {
    unsafe fn alloc(&self, layout: std::alloc::Layout) -> *mut u8 {
        let p = unsafe { std::alloc::System.alloc(layout) };
        if p.is_null() {
            restore_in_emergency();
        }
        p
    }
    unsafe fn alloc_zeroed(&self, layout: std::alloc::Layout) -> *mut u8 {
        let p = unsafe { std::alloc::System.alloc_zeroed(layout) };
        if p.is_null() {
            restore_in_emergency();
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: std::alloc::Layout) {
        unsafe { std::alloc::System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: std::alloc::Layout, size: usize) -> *mut u8 {
        let p = unsafe { std::alloc::System.realloc(ptr, layout, size) };
        if p.is_null() {
            restore_in_emergency();
        }
        p
    }
}

/// Takes the terminal: raw mode, the alternate screen, the cursor hidden, bracketed paste.
fn take() -> io::Result<()> {
    #[cfg(unix)]
    if SAVED.get().is_none() {
        // SAFETY: tcgetattr fills the zeroed struct it is given.
        unsafe {
            let mut t: libc::termios = std::mem::zeroed();
            if libc::tcgetattr(0, &mut t) == 0 {
                let _ = SAVED.set(t);
            }
        }
    }
    TAKEN.store(true, Ordering::SeqCst);
    EMERGENCY.store(false, Ordering::SeqCst);
    enable_raw_mode()?;
    execute!(
        io::stdout(),
        EnterAlternateScreen,
        cursor::Hide,
        EnableBracketedPaste
    )?;
    let mut out = io::stdout();
    io::Write::write_all(&mut out, MOUSE_ON)?;
    io::Write::flush(&mut out)
}

/// Restores the terminal when dropped, so an early return cannot leave it raw.
struct Guard;

impl Drop for Guard {
    fn drop(&mut self) {
        restore();
    }
}

/// The crossterm backend with the two things a full-screen tutor must not trust: the size
/// (clamped to [`MAX_COLS`]×[`MAX_ROWS`]) and the cursor position (never asked of the
/// terminal: the reply would arrive in the input this module reads itself, and a
/// full-screen program has no use for it).
pub struct Tty<W: Write> {
    inner: CrosstermBackend<W>,
}

/// The size the terminal reports.
fn reported_size() -> io::Result<(u16, u16)> {
    ratatui::crossterm::terminal::size()
}

/// The area drawn for a reported size.
pub fn clamped(cols: u16, rows: u16) -> (u16, u16) {
    (cols.min(MAX_COLS), rows.min(MAX_ROWS))
}

impl<W: Write> Write for Tty<W> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.inner.write(buf)
    }
    fn flush(&mut self) -> io::Result<()> {
        Write::flush(&mut self.inner)
    }
}

impl<W: Write> Sink for Tty<W> {
    fn send(&mut self, ops: &[Op]) -> io::Result<()> {
        super::wire::sgr::write_ops(&mut self.inner, ops)
    }
}

impl<W: Write> Backend for Tty<W> {
    type Error = io::Error;

    fn draw<'a, I>(&mut self, content: I) -> io::Result<()>
    where
        I: Iterator<Item = (u16, u16, &'a Cell)>,
    {
        self.inner.draw(content)
    }
    fn hide_cursor(&mut self) -> io::Result<()> {
        self.inner.hide_cursor()
    }
    fn show_cursor(&mut self) -> io::Result<()> {
        self.inner.show_cursor()
    }
    fn get_cursor_position(&mut self) -> io::Result<Position> {
        Ok(Position::ORIGIN)
    }
    fn set_cursor_position<P: Into<Position>>(&mut self, position: P) -> io::Result<()> {
        self.inner.set_cursor_position(position)
    }
    fn clear(&mut self) -> io::Result<()> {
        self.inner.clear()
    }
    fn clear_region(&mut self, clear_type: ClearType) -> io::Result<()> {
        self.inner.clear_region(clear_type)
    }
    fn size(&self) -> io::Result<Size> {
        let (w, h) = reported_size()?;
        let (w, h) = clamped(w, h);
        Ok(Size::new(w, h))
    }
    fn window_size(&mut self) -> io::Result<WindowSize> {
        self.inner.window_size()
    }
    fn flush(&mut self) -> io::Result<()> {
        Backend::flush(&mut self.inner)
    }
}

type Term = Terminal<Frugal<Tty<Stdout>>>;

enum Input {
    /// Bytes from the terminal, and when they were read.
    Bytes(Vec<u8>, Instant),
    Signal(i32),
    /// The terminal closed (end of file) or cannot be read: it hung up.
    HungUp,
}

/// How the loop ended.
enum Exit {
    Quit,
    /// A signal asked the tutor to stop: exit with 128 + its number.
    Signal(i32),
    /// The terminal went: exit with 129 (as after SIGHUP), writing nothing to it.
    HungUp,
}

/// Exit status after a hangup: 128 + SIGHUP, as a shell reports a process a hangup ended.
pub const HANGUP_STATUS: u8 = 129;

fn install_panic_hook() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        // Give the terminal back first, so the message lands on a normal screen.
        restore();
        previous(info);
    }));
}

/// Signals that end the tutor (after it gives the terminal back).
#[cfg(unix)]
const STOPPING: [i32; 7] = [
    libc::SIGINT,
    libc::SIGTERM,
    libc::SIGHUP,
    libc::SIGQUIT,
    libc::SIGALRM,
    libc::SIGUSR1,
    libc::SIGUSR2,
];

fn spawn_readers(tx: mpsc::SyncSender<Input>) -> io::Result<()> {
    // A bounded channel: if the loop falls behind, the reader waits and the terminal's
    // own buffer holds the rest, instead of this process's memory.
    let keys = tx.clone();
    std::thread::Builder::new()
        .name("input".into())
        .spawn(move || {
            let mut stdin = io::stdin().lock();
            let mut buf = [0u8; 4096];
            loop {
                // Raw mode reads Ctrl-D as a byte: an end of file is the terminal
                // going (a hung-up terminal reads as one), and EIO too.
                let msg = match stdin.read(&mut buf) {
                    Ok(0) => Input::HungUp,
                    Ok(n) => Input::Bytes(buf[..n].to_vec(), Instant::now()),
                    Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
                    Err(_) => Input::HungUp,
                };
                let failed = matches!(msg, Input::HungUp);
                if keys.send(msg).is_err() || failed {
                    break;
                }
            }
        })?;
    #[cfg(unix)]
    {
        use signal_hook::consts::{SIGCONT, SIGTSTP, SIGWINCH};
        let mut all = STOPPING.to_vec();
        all.extend([SIGTSTP, SIGCONT, SIGWINCH]);
        let mut signals = signal_hook::iterator::Signals::new(&all)?;
        // An abort (after a failed allocation or a stack overflow) gives the terminal
        // back before the process ends.
        // SAFETY: the action only makes async-signal-safe calls.
        unsafe {
            signal_hook::low_level::register(libc::SIGABRT, restore_in_emergency)?;
        }
        std::thread::Builder::new()
            .name("signals".into())
            .spawn(move || {
                for signal in signals.forever() {
                    if tx.send(Input::Signal(signal)).is_err() {
                        break;
                    }
                }
            })?;
    }
    Ok(())
}

/// Runs the tutor until the user quits, and says how the process should exit: 0 after a
/// quit, 128 + N after signal N. The terminal is restored however this returns.
pub fn run(mut app: App) -> io::Result<ExitCode> {
    install_panic_hook();
    let _guard = Guard;
    take()?;
    let mut terminal = Terminal::new(Frugal::new(Tty {
        inner: CrosstermBackend::new(io::stdout()),
    }))?;
    terminal.clear()?;
    resize(&mut terminal, &mut app)?;

    app.start();

    let (tx, rx) = mpsc::sync_channel(64);
    spawn_readers(tx)?;
    // Once the loop runs, a failure of the terminal (a write, its size) is the terminal
    // going: the session ends as on a hangup.
    let exit = event_loop(&mut terminal, &mut app, &rx).unwrap_or(Exit::HungUp);
    #[cfg(unix)]
    let exit = match exit {
        Exit::Signal(libc::SIGHUP) if terminal_gone() => Exit::HungUp,
        other => other,
    };
    let gone = matches!(exit, Exit::HungUp);
    // The screen goes first, so a save that waits for another tutor's lock does not
    // leave a frozen screen behind. Not through ratatui's own drop: it shows the cursor,
    // and when that fails it prints to stderr, which panics when stderr is the terminal
    // that went. `restore` shows the cursor instead, and a gone terminal is left alone.
    std::mem::forget(terminal);
    if gone {
        TAKEN.store(false, Ordering::SeqCst);
    } else {
        restore();
    }
    let waiting = |lock: &std::path::Path| {
        if !gone {
            say(&format!(
                "waiting for another resonance to let go of {} (at most {} s)…",
                lock.display(),
                EXIT_WAIT.as_secs()
            ));
        }
    };
    let notes = app.save_at_exit(EXIT_WAIT, waiting);
    if !gone {
        for note in notes {
            say(&note);
        }
    }
    Ok(match exit {
        Exit::Quit => ExitCode::SUCCESS,
        Exit::Signal(n) => ExitCode::from(u8::try_from(128 + n).unwrap_or(1)),
        Exit::HungUp => ExitCode::from(HANGUP_STATUS),
    })
}

/// A line on the restored terminal (stderr), its control characters shown as escapes;
/// a terminal that cannot take it is not worth a panic.
fn say(line: &str) {
    let _ = writeln!(io::stderr(), "resonance: {}", crate::text::sanitize(line));
}

/// Whether the terminal has hung up (its other side closed): stdin polls as hung up.
#[cfg(unix)]
fn terminal_gone() -> bool {
    let mut fd = libc::pollfd {
        fd: 0,
        events: libc::POLLIN,
        revents: 0,
    };
    // SAFETY: one pollfd, a zero timeout: poll only reports.
    let n = unsafe { libc::poll(&mut fd, 1, 0) };
    n == 1 && fd.revents & (libc::POLLHUP | libc::POLLERR | libc::POLLNVAL) != 0
}

/// Whether a stop (Ctrl-Z) would be undone: a job-control shell is waiting to continue
/// the tutor with `fg`. That shell made the tutor's process group a job of its own: some
/// process in the group has a parent in another group of the same session (the group is
/// not orphaned, and that parent handles job control). With none — the tutor as the
/// terminal's own command (`ssh -t host resonance`, `xterm -e resonance`), or under a
/// shell without job control — nothing would ever continue it, and the kernel discards a
/// stop sent to an orphaned group anyway. The ancestors in the tutor's group are walked up
/// through /proc, so `cargo run` (the tutor in cargo's group) counts as the shell's job.
#[cfg(unix)]
pub fn can_suspend() -> bool {
    // SAFETY: these calls only read the process table; a pid that is gone gives -1.
    unsafe {
        let group = libc::getpgrp();
        let session = libc::getsid(0);
        let mut parent = libc::getppid();
        for _ in 0..64 {
            if parent <= 1 {
                return false;
            }
            let (their_group, their_session) = (libc::getpgid(parent), libc::getsid(parent));
            if their_group < 0 || their_session != session {
                return false;
            }
            if their_group != group {
                return true;
            }
            match parent_of(parent) {
                Some(p) => parent = p,
                // No way to look further up (not Linux): a parent in the same group
                // and session is taken to be under the shell's job control.
                None => return true,
            }
        }
        false
    }
}

/// The parent of process `pid`, from /proc (Linux); None where there is no /proc.
#[cfg(unix)]
fn parent_of(pid: libc::pid_t) -> Option<libc::pid_t> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // After the command name (in parentheses, which may hold anything): state, ppid.
    let rest = &stat[stat.rfind(')')? + 1..];
    rest.split_whitespace().nth(1)?.parse().ok()
}

#[cfg(not(unix))]
pub fn can_suspend() -> bool {
    false
}

/// For tests only (tests/cli/pty.rs): in a debug build (the one `cargo test` runs) with
/// RESONANCE_TEST_PANIC=1 in the environment, the key `!` panics and `@` asks for more
/// memory than there is, so a test can check that both give the terminal back. A release
/// build never reads the variable, and without it the keys do nothing; they are not in
/// the help.
fn test_keys(key: &KeyEvent) {
    if !cfg!(debug_assertions) || std::env::var_os("RESONANCE_TEST_PANIC").is_none_or(|v| v != "1")
    {
        return;
    }
    match key.code {
        KeyCode::Char('!') => panic!("test panic: RESONANCE_TEST_PANIC=1 and `!` was pressed"),
        KeyCode::Char('@') => {
            // 4 EiB: more than any address space, whatever the overcommit policy.
            let huge: Vec<u8> = Vec::with_capacity(1 << 62);
            std::hint::black_box(huge);
        }
        _ => {}
    }
}

/// Lays the screen out for the terminal's size: the area drawn is clamped, and when it
/// is, its last row is kept for saying so.
fn resize(terminal: &mut Term, app: &mut App) -> io::Result<()> {
    let (w, h) = reported_size()?;
    let (cw, ch) = clamped(w, h);
    let note = u16::from((cw, ch) != (w, h));
    update(app, Action::Resize(cw, ch.saturating_sub(note)));
    terminal.autoresize()
}

fn draw(terminal: &mut Term, app: &App) -> io::Result<()> {
    let (w, h) = reported_size().unwrap_or((0, 0));
    terminal.draw(|f| {
        let area = f.area();
        if (area.width, area.height) == (w, h) || area.height < 2 {
            f.render_widget(app, area);
            return;
        }
        let (body, last) = (
            Rect::new(0, 0, area.width, area.height - 1),
            Rect::new(0, area.height - 1, area.width, 1),
        );
        f.render_widget(app, body);
        let note = format!(
            " The terminal reports {w}×{h} cells; the tutor draws the top-left {}×{}. ",
            area.width, area.height
        );
        f.render_widget(
            Line::styled(note, Style::default().add_modifier(Modifier::REVERSED)),
            last,
        );
    })?;
    if app.mode == Mode::Command && terminal.get_frame().area().width == w {
        // The command line again, as one run of text the terminal wraps itself: a
        // selection across its rows then copies as one line, not one per row.
        let area = terminal.get_frame().area();
        let (row, line) = crate::tui::view::command_rows(app, area);
        let mut out = io::stdout();
        write!(out, "\x1b[0m\x1b[{};1H{line}", row + 1)?;
        out.flush()?;
    }
    Ok(())
}

/// When the loop must wake with no input: the earliest of the moments the state asks
/// for — the next animation frame while it plays, and the moment a partial escape
/// sequence is given up on. None: sleep until input comes. A wake-up with no input still
/// redraws, so anything that must change on screen by itself (a clock) adds its next
/// moment here.
fn wake_at(app: &App, next_frame: Instant, decoder: &Decoder) -> Option<Instant> {
    let deadlines = [
        app.moving().then_some(next_frame),
        app.wake_at(),
        decoder.deadline(),
    ];
    deadlines.into_iter().flatten().min()
}

/// Gives the terminal back and stops the process (SIGTSTP, Ctrl-Z); SIGCONT takes it
/// again (see [`resume`]).
fn suspend() {
    restore();
    #[cfg(unix)]
    stop_self();
}

/// Stops the process with SIGTSTP, as `less` and `vim` do (so the shell reports it
/// "Stopped", as for any job stopped from the keyboard): its default action for a
/// moment, raised, and the tutor's handler back once SIGCONT has continued it.
#[cfg(unix)]
fn stop_self() {
    // SAFETY: sigaction reads and writes the structs given; the zeroed struct with
    // SIG_DFL and an empty mask is the default action. The old action is put back as it
    // was, flags and all.
    unsafe {
        let mut default: libc::sigaction = std::mem::zeroed();
        default.sa_sigaction = libc::SIG_DFL;
        libc::sigemptyset(&mut default.sa_mask);
        let mut old: libc::sigaction = std::mem::zeroed();
        if libc::sigaction(libc::SIGTSTP, &default, &mut old) == 0 {
            libc::raise(libc::SIGTSTP);
            libc::sigaction(libc::SIGTSTP, &old, std::ptr::null_mut());
        } else {
            let _ = signal_hook::low_level::emulate_default_handler(libc::SIGTSTP);
        }
    }
}

/// Takes the terminal again after a stop (or after the emergency path gave it back), and
/// draws everything anew: the shell may have drawn over the screen meanwhile.
fn resume(terminal: &mut Term, app: &mut App) -> io::Result<()> {
    restore();
    take()?;
    terminal.clear()?;
    resize(terminal, app)
}

/// Whether the terminal has bytes waiting to be read (by the reader thread).
fn input_waiting() -> bool {
    #[cfg(unix)]
    {
        let mut fd = libc::pollfd {
            fd: 0,
            events: libc::POLLIN,
            revents: 0,
        };
        // SAFETY: one pollfd, a zero timeout: poll only reports.
        unsafe { libc::poll(&mut fd, 1, 0) == 1 && fd.revents & libc::POLLIN != 0 }
    }
    #[cfg(not(unix))]
    false
}

/// What the loop does after a batch of input.
#[derive(Default)]
struct After {
    suspend: bool,
    resume: bool,
    resize: bool,
    exit: Option<Exit>,
}

fn event_loop(terminal: &mut Term, app: &mut App, rx: &mpsc::Receiver<Input>) -> io::Result<Exit> {
    let frame = Duration::from_secs(1) / FPS;
    let mut next_frame = Instant::now() + frame;
    let mut last_tick = Instant::now();
    let mut decoder = Decoder::new();
    let mut events = Vec::new();
    // After a stop of our own the terminal is taken back at once, so the SIGCONT that
    // follows has nothing left to do.
    let mut cont_expected = false;
    loop {
        if app.quit {
            return Ok(Exit::Quit);
        }
        if EMERGENCY.swap(false, Ordering::SeqCst) {
            resume(terminal, app)?;
        }
        draw(terminal, app)?;
        // The state's own wake-up (an exam clock showing one second less), if any.
        let wake = app.wake_at();
        // Sleep until input, or until the state needs a wake-up (wake_at).
        let first = match wake_at(app, next_frame, &decoder) {
            Some(at) => match rx.recv_timeout(at.saturating_duration_since(Instant::now())) {
                Ok(input) => Some(input),
                // Bytes already on the terminal but not yet through the reader are not
                // silence: an ESC waits for them before it counts as Esc.
                Err(mpsc::RecvTimeoutError::Timeout) if decoder.is_partial() && input_waiting() => {
                    rx.recv_timeout(Duration::from_millis(50)).ok()
                }
                Err(mpsc::RecvTimeoutError::Timeout) => None,
                Err(mpsc::RecvTimeoutError::Disconnected) => return Ok(Exit::Quit),
            },
            None => match rx.recv() {
                Ok(input) => Some(input),
                Err(_) => return Ok(Exit::Quit),
            },
        };
        // Everything already waiting is taken before the next draw, so a burst of keys
        // costs one frame, not one per key.
        let mut after = After::default();
        let mut taken = 0;
        let mut next = first;
        while let Some(input) = next {
            match input {
                Input::Bytes(bytes, at) => {
                    taken += bytes.len();
                    // Silence is judged by when bytes came, not when the loop got to
                    // them: a partial sequence that waited its time before these bytes
                    // is over, even if both are taken now.
                    decoder.timeout(at, &mut events);
                    decoder.feed(&bytes, at, &mut events);
                }
                Input::HungUp => return Ok(Exit::HungUp),
                #[cfg(unix)]
                Input::Signal(libc::SIGCONT) if cont_expected => cont_expected = false,
                Input::Signal(signal) => on_signal(signal, &mut after),
            }
            if after.exit.is_some() || after.suspend || taken >= MAX_BATCH {
                break;
            }
            next = rx.try_recv().ok();
        }
        decoder.timeout(Instant::now(), &mut events);
        let was_playing = app.moving();
        apply(app, &mut events, &mut after);
        if let Some(exit) = after.exit {
            return Ok(exit);
        }
        if app.quit {
            continue;
        }
        if after.suspend && !can_suspend() {
            update(app, Action::CannotSuspend);
        } else if after.suspend {
            // Returns when the process is continued. (A SIGCONT after a SIGSTOP this
            // process never saw takes the terminal again too.)
            suspend();
            after.resume = true;
            cont_expected = true;
        }
        if after.resume {
            resume(terminal, app)?;
        } else if after.resize {
            resize(terminal, app)?;
        }
        if app.moving() && !was_playing {
            last_tick = Instant::now();
            next_frame = last_tick + frame;
        }
        if wake.is_some_and(|w| Instant::now() >= w) {
            update(app, Action::Clock);
        }
        // A frame is due (whether or not a key also came): advance by the wall time that
        // passed, and schedule the next frame from the previous deadline so the rate
        // does not drift.
        let now = Instant::now();
        if app.moving() && now >= next_frame {
            update(app, Action::Tick((now - last_tick).as_secs_f64()));
            last_tick = now;
            next_frame += frame;
            if next_frame < now {
                next_frame = now + frame;
            }
        }
    }
}

fn on_signal(signal: i32, after: &mut After) {
    #[cfg(unix)]
    {
        use signal_hook::consts::{SIGCONT, SIGTSTP, SIGWINCH};
        match signal {
            SIGTSTP => after.suspend = true,
            SIGCONT => after.resume = true,
            SIGWINCH => after.resize = true,
            s if STOPPING.contains(&s) => after.exit = Some(Exit::Signal(s)),
            _ => {}
        }
    }
    #[cfg(not(unix))]
    let _ = (signal, after);
}

/// Applies decoded events in order, stopping at a quit. A run of the same parameter step
/// (a held → over a slow link) is one change: the value moves as many steps, and what is
/// derived from it is computed once.
fn apply(app: &mut App, events: &mut Vec<Event>, after: &mut After) {
    let mut i = 0;
    while i < events.len() && !app.quit {
        match &events[i] {
            Event::Key(key) => {
                test_keys(key);
                if key.code == KeyCode::Char('z') && key.modifiers == KeyModifiers::CONTROL {
                    // Like every full-screen program: Ctrl-Z stops, `fg` comes back. Keys
                    // typed after it in the same read were meant for the shell, not for
                    // the screen that comes back later.
                    after.suspend = true;
                    events.clear();
                    return;
                }
                match action_for(&app.mode, *key) {
                    Some(Action::Step { up, coarse }) if app.mode == Mode::Normal => {
                        let mut run = 1;
                        while let Some(Event::Key(k)) = events.get(i + run) {
                            if action_for(&app.mode, *k) != Some(Action::Step { up, coarse }) {
                                break;
                            }
                            run += 1;
                        }
                        super::state::step_times(app, up, coarse, run);
                        i += run - 1;
                    }
                    Some(action) => update(app, action),
                    None => {}
                }
            }
            Event::Mouse(mouse) => {
                use ratatui::crossterm::event::MouseEventKind;
                let action = match mouse.kind {
                    MouseEventKind::ScrollUp => Some(Action::WheelUp),
                    MouseEventKind::ScrollDown => Some(Action::WheelDown),
                    _ => None,
                };
                if let Some(action) = action {
                    update(app, action);
                }
            }
            Event::Paste(text) => {
                // Pasted text is typed into the box that has the keyboard; anywhere else a
                // paste does nothing (its letters are not commands). Line breaks and tabs
                // are spaces; any other control character is typed as it came, so the box
                // shows it (`^[`) and the answer is refused naming it, never altered
                // silently.
                if matches!(app.mode, Mode::Edit { .. } | Mode::Practice) {
                    for c in text.chars() {
                        let c = if matches!(c, '\n' | '\r' | '\t') {
                            ' '
                        } else {
                            c
                        };
                        update(app, Action::Type(c));
                    }
                }
            }
            _ => {}
        }
        i += 1;
    }
    events.clear();
}
