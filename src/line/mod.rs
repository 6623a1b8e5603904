//! The line mode (`resonance --line`, also `--screen-reader`, and whenever TERM=dumb):
//! the whole tutor as a conversation on plain lines, for a screen reader, a braille
//! display, a slow link or a script. No alternate screen, no cursor movement, no
//! colour, no box or braille characters: text, newlines and the prompt `> `.
//!
//! It is a second front end over the full-screen tutor's state: a typed command
//! becomes the very [`crate::tui::Action`]s its keys send, the shared
//! [`crate::tui::state::update_in`] changes the [`crate::tui::App`], and the session
//! says what changed — the lesson as `lesson N --print` writes it (its figures in the
//! figure model's words), the values and paragraphs a change of the wing changed, the
//! checkpoint's and Practice's words (`tui::words`). The progress file is the same
//! and is written by the same code. It reaches nothing of the full screen's drawing:
//! not `tui::view`, `tui::terminal`, the keys or ratatui (`direction.rs` checks).
//!
//! - [`command`]: the commands, their long and short forms, the help, the nearest
//!   command to a typo.
//! - [`session`]: one session: commands to actions, and what is said of the result.
//!
//! Direction: `command`, `say` ← `session`

pub mod command;
pub mod say;
pub mod session;

pub use session::Session;

use std::io::{self, BufRead, IsTerminal, Write};
use std::time::{Duration, Instant};

/// The longest line read, in bytes: the rest of a longer line is dropped (a paste of a
/// file by mistake must not fill the memory).
pub const MAX_LINE: usize = 4096;

/// Columns of the lines written, at most (a narrower terminal's width otherwise).
pub const WIDTH: usize = 80;

/// What the input gave.
#[derive(Debug, Clone, PartialEq)]
pub enum Event {
    /// A typed line, without its newline.
    Line(String),
    /// Time passed with nothing typed (a test's fixed clock moved on this far).
    Elapsed(Duration),
    /// The end of the input.
    End,
    /// A signal asked the tutor to stop (SIGINT, SIGTERM, SIGHUP when an SSH link
    /// drops): it saves, then exits with 128 + its number.
    Signal(i32),
}

/// Signals that end the line mode, after it saves.
#[cfg(unix)]
const STOPPING: [i32; 3] = [libc::SIGINT, libc::SIGTERM, libc::SIGHUP];

/// Where the lines come from.
pub trait Source {
    /// The next event, waiting no later than `until` (None: as long as it takes);
    /// None when `until` came first.
    fn next(&mut self, until: Option<Instant>) -> Option<Event>;
}

/// Reads one line of at most [`MAX_LINE`] bytes (the rest of a longer one is read and
/// dropped), without its line ending, as UTF-8 with anything else replaced. None at the
/// end of the input.
pub fn read_line(input: &mut impl BufRead) -> io::Result<Option<String>> {
    let mut line = Vec::new();
    let mut any = false;
    loop {
        let buf = match input.fill_buf() {
            Ok(b) => b,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e),
        };
        if buf.is_empty() {
            break;
        }
        any = true;
        let (chunk, done) = match buf.iter().position(|&b| b == b'\n') {
            Some(i) => (&buf[..i], Some(i + 1)),
            None => (buf, None),
        };
        let room = MAX_LINE.saturating_sub(line.len());
        line.extend_from_slice(&chunk[..chunk.len().min(room)]);
        let used = done.unwrap_or(buf.len());
        input.consume(used);
        if done.is_some() {
            break;
        }
    }
    if !any {
        return Ok(None);
    }
    if line.last() == Some(&b'\r') {
        line.pop();
    }
    Ok(Some(String::from_utf8_lossy(&line).into_owned()))
}

/// Standard input, read on a thread of its own so that the exam clock can speak while
/// a line is awaited, and the stopping signals, which arrive the same way.
pub struct Stdin {
    rx: std::sync::mpsc::Receiver<Event>,
}

impl Stdin {
    pub fn spawn() -> io::Result<Stdin> {
        let (tx, rx) = std::sync::mpsc::sync_channel(16);
        #[cfg(unix)]
        {
            let mut signals = signal_hook::iterator::Signals::new(STOPPING)?;
            let tx = tx.clone();
            std::thread::Builder::new()
                .name("line signals".into())
                .spawn(move || {
                    for signal in signals.forever() {
                        if tx.send(Event::Signal(signal)).is_err() {
                            break;
                        }
                    }
                })?;
        }
        std::thread::Builder::new()
            .name("line input".into())
            .spawn(move || {
                let stdin = io::stdin();
                let mut input = stdin.lock();
                loop {
                    let event = match read_line(&mut input) {
                        Ok(Some(line)) => Event::Line(line),
                        Ok(None) | Err(_) => Event::End,
                    };
                    let end = event == Event::End;
                    if tx.send(event).is_err() || end {
                        break;
                    }
                }
            })?;
        Ok(Stdin { rx })
    }
}

impl Source for Stdin {
    fn next(&mut self, until: Option<Instant>) -> Option<Event> {
        use std::sync::mpsc::RecvTimeoutError;
        match until {
            None => Some(self.rx.recv().unwrap_or(Event::End)),
            Some(at) => match self
                .rx
                .recv_timeout(at.saturating_duration_since(Instant::now()))
            {
                Ok(event) => Some(event),
                Err(RecvTimeoutError::Timeout) => None,
                Err(RecvTimeoutError::Disconnected) => Some(Event::End),
            },
        }
    }
}

/// How a conversation ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ended {
    /// A quit, the end of the input, or a reader gone away.
    Quit,
    /// A stopping signal, by number.
    Signal(i32),
}

/// Runs `session` on `source` until a quit, the end of the input or a stopping signal,
/// then saves (a round under way is marked as abandoned, as on the full screen). With
/// `echo`, each line read is written after its prompt (input from a pipe, which no
/// terminal echoes), so the output reads as the conversation it was.
pub fn converse<W: Write>(session: &mut Session<W>, source: &mut dyn Source, echo: bool) -> Ended {
    let mut ended = Ended::Quit;
    session.open();
    while !session.quit() && !session.broken {
        session.prompt();
        let event = loop {
            match source.next(session.wake_at()) {
                Some(event) => break event,
                None => {
                    // The clock spoke while the prompt waited: what it said is on lines
                    // of its own, and the prompt comes again.
                    session.tick();
                    if !session.prompting() {
                        session.prompt();
                    }
                }
            }
        };
        match event {
            Event::Line(line) => {
                session.typed(echo.then_some(line.as_str()));
                session.line(&line);
            }
            Event::Elapsed(by) => {
                let said = format!("({} later)", crate::tui::words::clock(by));
                session.typed(echo.then_some(said.as_str()));
                session.elapse(by);
            }
            Event::End => {
                session.typed(Some(""));
                break;
            }
            Event::Signal(n) => {
                session.typed(Some(""));
                ended = Ended::Signal(n);
                break;
            }
        }
    }
    session.close();
    ended
}

/// The width of the lines: the terminal's when stdout is a narrower one, else [`WIDTH`].
pub fn width() -> usize {
    crate::text::output_width(None).min(WIDTH)
}

/// `resonance --line`: the tutor on `app`, talking over stdin and stdout.
pub fn run(app: crate::tui::App) -> io::Result<std::process::ExitCode> {
    let mut source = Stdin::spawn()?;
    let echo = !io::stdin().is_terminal();
    let mut session = Session::new(app, io::stdout(), width());
    Ok(match converse(&mut session, &mut source, echo) {
        Ended::Quit => std::process::ExitCode::SUCCESS,
        Ended::Signal(n) => std::process::ExitCode::from(u8::try_from(128 + n).unwrap_or(1)),
    })
}
