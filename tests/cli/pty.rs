//! The tutor in a real terminal: the test binary runs in a pseudo-terminal, its output
//! goes through a terminal emulator (vt100), and the tests read the screen as a user
//! would — then check that every way out (q, Ctrl-C, SIGTERM, SIGHUP, a panic) gives
//! the terminal back: main screen, cursor visible, raw mode off.
//!
//! Every wait polls with a generous deadline, so a loaded machine only makes them slower.
#![cfg(unix)]

use portable_pty::{Child, CommandBuilder, MasterPty, PtySize, native_pty_system};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use resonance::model::Params;
use resonance::tui::{Action, App, Look, update};
use std::fs::File;
use std::io::{Read, Write};
use std::os::fd::{FromRawFd, OwnedFd};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// How long anything may take before the test gives up: generous, since every wait is
/// for a condition and a passing test never waits it out.
const DEADLINE: Duration = Duration::from_secs(30);
const POLL: Duration = Duration::from_millis(20);
/// "Report the cursor position", which the tutor asks when it starts.
const DSR: &[u8] = b"\x1b[6n";

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

fn nz(n: u16) -> std::num::NonZeroU16 {
    std::num::NonZeroU16::new(n).unwrap()
}

struct Tutor {
    master: Option<Box<dyn MasterPty + Send>>,
    child: Box<dyn Child + Send + Sync>,
    /// The master side, written to (a descriptor of the test's own: portable-pty's
    /// writer sends an end of file when dropped, which the tutor would read as keys).
    writer: Arc<Mutex<Option<File>>>,
    parser: Arc<Mutex<vt100::Parser>>,
    /// Every byte the tutor wrote, in order.
    output: Arc<Mutex<Vec<u8>>>,
    /// Tells the reader to close its descriptor of the master side and stop.
    stop: Arc<AtomicBool>,
    /// The process has ended (and been waited for).
    exited: bool,
    reader: Option<std::thread::JoinHandle<()>>,
    /// The tutor's XDG_DATA_HOME, removed with it.
    data: PathBuf,
}

/// A descriptor of its own for the master side `fd`.
fn dup(fd: std::os::fd::RawFd) -> File {
    let new = unsafe { libc::fcntl(fd, libc::F_DUPFD_CLOEXEC, 0) };
    assert!(new >= 0, "dup: {}", std::io::Error::last_os_error());
    File::from(unsafe { OwnedFd::from_raw_fd(new) })
}

/// Whether `fd` has bytes to read (or has hung up) within 50 ms.
fn readable(fd: &File) -> bool {
    use std::os::fd::AsRawFd;
    let mut p = libc::pollfd {
        fd: fd.as_raw_fd(),
        events: libc::POLLIN,
        revents: 0,
    };
    unsafe { libc::poll(&mut p, 1, 50) == 1 }
}

impl Tutor {
    fn start(cols: u16, rows: u16, args: &[&str], env: &[(&str, &str)]) -> Tutor {
        Tutor::run(env!("CARGO_BIN_EXE_resonance"), cols, rows, args, env)
    }

    /// `program` (the tutor, or a shell that runs it) as the terminal's own command.
    fn run(program: &str, cols: u16, rows: u16, args: &[&str], env: &[(&str, &str)]) -> Tutor {
        let pty = native_pty_system()
            .openpty(PtySize {
                rows,
                cols,
                pixel_width: 0,
                pixel_height: 0,
            })
            .unwrap();
        let mut cmd = CommandBuilder::new(program);
        cmd.args(args);
        cmd.env("TERM", "xterm-256color");
        cmd.env_remove("NO_COLOR");
        cmd.env_remove("RESONANCE_TEST_PANIC");
        // A panic's message, not a backtrace that scrolls it off the screen.
        cmd.env("RUST_BACKTRACE", "0");
        // A data folder of its own: the tutor saves where it was on quit and offers to
        // resume there, which must neither touch the user's file nor leak between tests.
        static NEXT: AtomicUsize = AtomicUsize::new(0);
        let data = std::env::temp_dir().join(format!(
            "resonance-pty-{}-{}",
            std::process::id(),
            NEXT.fetch_add(1, Ordering::SeqCst)
        ));
        std::fs::create_dir_all(&data).unwrap();
        cmd.env("XDG_DATA_HOME", &data);
        for (k, v) in env {
            cmd.env(k, v);
        }
        let child = pty.slave.spawn_command(cmd).unwrap();
        // Only the child holds the terminal's slave side, so its exit ends our reads.
        drop(pty.slave);
        let parser = Arc::new(Mutex::new(vt100::Parser::new(nz(rows), nz(cols), 0)));
        let output = Arc::new(Mutex::new(Vec::new()));
        let fd = pty.master.as_raw_fd().unwrap();
        let mut reader = dup(fd);
        let writer = Arc::new(Mutex::new(Some(dup(fd))));
        let stop = Arc::new(AtomicBool::new(false));
        let (p, o, w, halt) = (
            Arc::clone(&parser),
            Arc::clone(&output),
            Arc::clone(&writer),
            Arc::clone(&stop),
        );
        let reader = std::thread::spawn(move || {
            let mut buf = [0u8; 8192];
            loop {
                if halt.load(Ordering::SeqCst) {
                    // Dropping `reader` closes this descriptor of the master side.
                    return;
                }
                if !readable(&reader) {
                    continue;
                }
                let n = match reader.read(&mut buf) {
                    Ok(0) | Err(_) => break,
                    Ok(n) => n,
                };
                let mut parser = p.lock().unwrap();
                let mut out = o.lock().unwrap();
                let seen = out.len();
                out.extend_from_slice(&buf[..n]);
                // Answer "where is the cursor?" (DSR 6) as a real terminal does, at the
                // point of the output where it was asked.
                let mut done = seen;
                let mut search = seen.saturating_sub(DSR.len() - 1);
                while let Some(at) = find(&out[search..], DSR) {
                    let end = search + at + DSR.len();
                    search = end;
                    parser.process(&out[done..end]);
                    done = end;
                    let (row, col) = parser.screen().cursor_position();
                    let reply = format!("\x1b[{};{}R", row + 1, col + 1);
                    if let Some(w) = w.lock().unwrap().as_mut() {
                        let _ = w.write_all(reply.as_bytes());
                    }
                }
                parser.process(&out[done..]);
            }
        });
        Tutor {
            master: Some(pty.master),
            child,
            writer,
            parser,
            output,
            stop,
            exited: false,
            reader: Some(reader),
            data,
        }
    }

    fn screen(&self) -> vt100::Screen {
        self.parser.lock().unwrap().screen().clone()
    }

    fn text(&self) -> String {
        self.screen().contents()
    }

    /// Waits until `ok` holds for the screen; fails with the screen shown if it never does.
    fn wait_until(&self, what: &str, ok: impl Fn(&vt100::Screen) -> bool) {
        let start = Instant::now();
        loop {
            let screen = self.screen();
            if ok(&screen) {
                return;
            }
            if start.elapsed() > DEADLINE {
                panic!(
                    "waited {DEADLINE:?} for {what}; the screen shows:\n{}",
                    screen.contents()
                );
            }
            std::thread::sleep(POLL);
        }
    }

    fn wait_for_text(&self, needle: &str) {
        self.wait_until(&format!("{needle:?} on screen"), |s| {
            s.contents().contains(needle)
        });
    }

    fn send(&mut self, bytes: &[u8]) {
        let mut w = self.writer.lock().unwrap();
        w.as_mut()
            .expect("the terminal was closed")
            .write_all(bytes)
            .unwrap();
    }

    /// Closes the terminal's master side, every descriptor of it, as when an SSH link
    /// drops or the terminal window is closed: the tutor's terminal hangs up.
    fn hang_up(&mut self) {
        self.stop.store(true, Ordering::SeqCst);
        if let Some(reader) = self.reader.take() {
            reader.join().unwrap();
        }
        self.writer.lock().unwrap().take();
        self.master.take();
    }

    fn master(&self) -> &(dyn MasterPty + Send) {
        self.master.as_deref().expect("the terminal was closed")
    }

    fn resize(&self, cols: u16, rows: u16) {
        // The emulator first, so the redraw that follows lands on a screen of the new size.
        self.parser
            .lock()
            .unwrap()
            .screen_mut()
            .set_size(nz(rows), nz(cols));
        self.master()
            .resize(PtySize {
                rows,
                cols,
                pixel_width: 0,
                pixel_height: 0,
            })
            .unwrap();
    }

    fn pid(&self) -> libc::pid_t {
        self.child.process_id().unwrap() as libc::pid_t
    }

    /// Waits for the process to end; returns its exit code and how long it took.
    fn wait_exit(&mut self) -> (u32, Duration) {
        let start = Instant::now();
        loop {
            if let Some(status) = self.child.try_wait().unwrap() {
                self.exited = true;
                return (status.exit_code(), start.elapsed());
            }
            if start.elapsed() > DEADLINE {
                let _ = self.child.kill();
                panic!(
                    "the tutor did not exit within {DEADLINE:?}; the screen shows:\n{}",
                    self.text()
                );
            }
            std::thread::sleep(POLL);
        }
    }

    /// Waits until the emulator has seen all the output: after the exit the last bytes
    /// may still be in flight through the reader, which ends when the terminal's other
    /// side has closed (every process that had it is gone). While the process lives,
    /// the caller has waited for something it wrote last.
    fn drain(&self) {
        if !self.exited {
            return;
        }
        let start = Instant::now();
        while self.reader.as_ref().is_some_and(|r| !r.is_finished()) {
            assert!(
                start.elapsed() < DEADLINE,
                "the terminal's output never ended"
            );
            std::thread::sleep(POLL);
        }
    }

    /// The terminal's line discipline, read through the master side.
    fn termios(&self) -> libc::termios {
        let fd = self.master().as_raw_fd().unwrap();
        let mut t: libc::termios = unsafe { std::mem::zeroed() };
        let rc = unsafe { libc::tcgetattr(fd, &mut t) };
        assert_eq!(rc, 0, "tcgetattr: {}", std::io::Error::last_os_error());
        t
    }

    /// Raw mode is off when the terminal echoes and reads whole lines again.
    fn cooked(&self) -> bool {
        let lflag = self.termios().c_lflag;
        lflag & libc::ICANON != 0 && lflag & libc::ECHO != 0 && lflag & libc::ISIG != 0
    }

    /// What `stty -a` says of the terminal's line settings (icanon, echo, isig), as a user
    /// would check; None where there is no stty to ask.
    fn stty_cooked(&self) -> Option<bool> {
        let tty = self.master().tty_name()?;
        let out = std::process::Command::new("stty")
            .arg("-a")
            .stdin(std::fs::File::open(tty).ok()?)
            .output()
            .ok()?;
        let text = String::from_utf8_lossy(&out.stdout);
        let words: Vec<&str> = text.split_whitespace().collect();
        Some(["icanon", "echo", "isig"].iter().all(|w| words.contains(w)))
    }
}

impl Drop for Tutor {
    fn drop(&mut self) {
        if !self.exited
            && let Ok(None) = self.child.try_wait()
        {
            let _ = self.child.kill();
            let _ = self.child.wait();
        }
        let _ = std::fs::remove_dir_all(&self.data);
    }
}

/// The screen the tutor should show, rendered by the library into a test buffer: the
/// same `App`, the same actions, the same size.
fn expected_screen(actions: &[Action], cols: u16, rows: u16) -> Vec<String> {
    let lessons = resonance::lessons::builtin().unwrap();
    let mut app = App::new(lessons, Params::airplane_w(), 0, Look::default());
    update(&mut app, Action::Resize(cols, rows));
    for &a in actions {
        update(&mut app, a);
    }
    let mut terminal = Terminal::new(TestBackend::new(cols, rows)).unwrap();
    terminal.draw(|f| f.render_widget(&app, f.area())).unwrap();
    let buf = terminal.backend().buffer().clone();
    (0..rows)
        .map(|y| {
            let row: String = (0..cols).map(|x| buf[(x, y)].symbol()).collect();
            row.trim_end().to_string()
        })
        .collect()
}

fn screen_rows(screen: &vt100::Screen) -> Vec<String> {
    let (_, cols) = screen.size();
    screen
        .rows(0, cols.get())
        .map(|r| r.trim_end().to_string())
        .collect()
}

/// Waits until the emulator shows exactly the screen the library renders.
fn wait_for_screen(tutor: &Tutor, actions: &[Action], cols: u16, rows: u16) {
    let expected = expected_screen(actions, cols, rows);
    let start = Instant::now();
    loop {
        let got = screen_rows(&tutor.screen());
        if got == expected {
            return;
        }
        if start.elapsed() > DEADLINE {
            let diff: Vec<String> = expected
                .iter()
                .zip(got.iter().chain(std::iter::repeat(&String::new())))
                .enumerate()
                .filter(|(_, (e, g))| e != g)
                .map(|(i, (e, g))| format!("row {i}:\n  expected {e:?}\n  got      {g:?}"))
                .collect();
            panic!(
                "the {cols}×{rows} screen never matched the library's rendering:\n{}",
                diff.join("\n")
            );
        }
        std::thread::sleep(POLL);
    }
}

/// The row of the parameter panel for damping b.
fn damping_row(screen: &vt100::Screen) -> Option<String> {
    screen_rows(screen)
        .into_iter()
        .find(|r| r.contains(">b "))
        .map(|r| r.chars().take(26).collect())
}

/// Checks the terminal was given back: main screen, cursor shown, raw mode off.
fn assert_restored(tutor: &Tutor) {
    tutor.drain();
    let screen = tutor.screen();
    assert!(
        !screen.alternate_screen(),
        "still on the alternate screen after exit:\n{}",
        screen.contents()
    );
    assert!(
        !screen.hide_cursor(),
        "the cursor is still hidden after exit"
    );
    assert!(
        tutor.cooked(),
        "the terminal is still in raw mode after exit"
    );
    assert_ne!(
        tutor.stty_cooked(),
        Some(false),
        "stty -a shows the terminal still raw"
    );
}

/// Starts the tutor and waits for lesson 1; checks the terminal is raw while it runs, so
/// the "raw mode off" checks afterwards mean something.
fn started(env: &[(&str, &str)]) -> Tutor {
    let tutor = Tutor::start(80, 24, &[], env);
    tutor.wait_for_text("1/14 Resonance and the wing");
    let screen = tutor.screen();
    assert!(
        screen.alternate_screen(),
        "the tutor should draw on the alternate screen"
    );
    assert!(screen.hide_cursor(), "the tutor should hide the cursor");
    assert!(
        !tutor.cooked(),
        "the terminal should be raw while the tutor runs"
    );
    let stty = tutor.stty_cooked();
    assert_ne!(stty, Some(true), "stty -a shows a cooked terminal");
    tutor
}

#[test]
fn lessons_keys_resize_and_the_minimum_size() {
    let mut t = Tutor::start(80, 24, &[], &[]);
    // Lesson 1, exactly as the library draws it at 80×24.
    wait_for_screen(&t, &[], 80, 24);
    assert!(t.text().contains("1/14 Resonance and the wing"));
    assert!(!t.text().contains("ω_r = 2.646"));

    t.send(b"n");
    t.wait_for_text("2/14 Modelling");

    t.send(b"7");
    t.wait_for_text("7/14 The resonant frequency");
    t.wait_for_text("ω_r = 2.646");

    // mass → stiffness → damping, then one fine step up each way the keys allow.
    t.send(b"jj");
    t.wait_until("damping selected", |s| damping_row(s).is_some());
    let before = damping_row(&t.screen()).unwrap();
    assert!(before.contains("1800 kg/s"), "{before}");
    t.send(b"\x1b[C"); // Right
    t.wait_until("b = 1900 after Right", |s| {
        damping_row(s).is_some_and(|r| r.contains("1900 kg/s"))
    });
    t.send(b"l");
    t.wait_until("b = 2000 after l", |s| {
        damping_row(s).is_some_and(|r| r.contains("2000 kg/s"))
    });
    // The live value in the figure moved with it: ω_r = √(9 − 2·(2000/1800)²) ≈ 2.55.
    t.wait_for_text("ω_r = 2.55");

    let keys = [
        Action::NextLesson,
        Action::GoLesson(6),
        Action::SelectNext,
        Action::SelectNext,
        Action::Step {
            up: true,
            coarse: false,
        },
        Action::Step {
            up: true,
            coarse: false,
        },
    ];
    wait_for_screen(&t, &keys, 80, 24);

    // Larger: everything is laid out again for 100×30, not stretched or left half drawn.
    t.resize(100, 30);
    wait_for_screen(&t, &keys, 100, 30);

    // Below the minimum, a message instead of a broken layout.
    t.resize(60, 18);
    t.wait_for_text("terminal too small");
    t.wait_for_text("need 64×20");

    // And back.
    t.resize(80, 24);
    wait_for_screen(&t, &keys, 80, 24);

    t.send(b"q");
    let (code, _) = t.wait_exit();
    assert_eq!(code, 0);
    assert_restored(&t);
}

/// Each way out ends the process within the deadline with status `status` and a restored
/// terminal.
fn quits_cleanly(how: &str, status: u32, act: impl FnOnce(&mut Tutor)) {
    let mut t = started(&[]);
    act(&mut t);
    let (code, took) = t.wait_exit();
    assert_eq!(code, status, "{how}: exit status");
    assert!(took < DEADLINE, "{how}: took {took:?}");
    assert_restored(&t);
}

#[test]
fn q_quits_and_restores_the_terminal() {
    quits_cleanly("q", 0, |t| t.send(b"q"));
}

#[test]
fn ctrl_c_quits_and_restores_the_terminal() {
    quits_cleanly("Ctrl-C", 0, |t| t.send(b"\x03"));
}

/// A signal that ends the tutor gives the terminal back first, and the exit status is
/// the shell's for a process the signal ended: 128 + its number.
fn signal_quits_cleanly(name: &str, signal: libc::c_int) {
    quits_cleanly(name, 128 + signal as u32, |t| {
        assert_eq!(unsafe { libc::kill(t.pid(), signal) }, 0);
    });
}

#[test]
fn sigterm_quits_and_restores_the_terminal() {
    signal_quits_cleanly("SIGTERM", libc::SIGTERM);
}

#[test]
fn sighup_quits_and_restores_the_terminal() {
    signal_quits_cleanly("SIGHUP", libc::SIGHUP);
}

#[test]
fn sigint_sigquit_and_the_other_stop_signals_quit_and_restore_the_terminal() {
    signal_quits_cleanly("SIGINT", libc::SIGINT);
    signal_quits_cleanly("SIGQUIT", libc::SIGQUIT);
    signal_quits_cleanly("SIGALRM", libc::SIGALRM);
    signal_quits_cleanly("SIGUSR1", libc::SIGUSR1);
    signal_quits_cleanly("SIGUSR2", libc::SIGUSR2);
}

#[test]
fn a_fifo_in_place_of_the_progress_file_is_named_and_never_blocks() {
    let data = std::env::temp_dir().join(format!("resonance-pty-fifo-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&data);
    std::fs::create_dir_all(data.join("resonance")).unwrap();
    let fifo = data.join("resonance").join("progress.json");
    let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o644) }, 0);
    let mut t = Tutor::start(100, 30, &[], &[("XDG_DATA_HOME", data.to_str().unwrap())]);
    t.wait_for_text("1/14 Resonance and the wing");
    t.wait_for_text("FIFO");
    t.send(b"q");
    let (code, _) = t.wait_exit();
    assert_eq!(code, 0);
    assert_restored(&t);
    let _ = std::fs::remove_dir_all(&data);
}

#[test]
fn a_panic_restores_the_terminal_then_prints_its_message() {
    let mut t = started(&[("RESONANCE_TEST_PANIC", "1")]);
    t.send(b"!");
    let (code, _) = t.wait_exit();
    assert_eq!(code, 101, "a panic exits with Rust's panic status");
    assert_restored(&t);

    let screen = t.screen();
    let text = screen.contents();
    assert!(
        text.contains("RESONANCE_TEST_PANIC"),
        "the panic message should be on the main screen:\n{text}"
    );
    // Printed after the terminal was restored: after the last exit from the alternate
    // screen, so nothing drawn later hides it ...
    let out = t.output.lock().unwrap().clone();
    let out = String::from_utf8_lossy(&out);
    let message = out.find("RESONANCE_TEST_PANIC").unwrap();
    let left = out.rfind("\x1b[?1049l").unwrap();
    assert!(
        left < message,
        "the alternate screen was left after the message"
    );
    // ... and the cursor is below it, so the shell's next prompt does not overwrite it.
    let row = screen_rows(&screen)
        .iter()
        .rposition(|r| r.contains("RESONANCE_TEST_PANIC"))
        .unwrap();
    let (cursor_row, _) = screen.cursor_position();
    assert!(
        usize::from(cursor_row) > row,
        "cursor on row {cursor_row}, at or above the message on row {row}:\n{text}"
    );
}

#[test]
fn the_panic_key_does_nothing_without_the_variable() {
    let mut t = started(&[]);
    t.send(b"!n");
    // The key after it is still handled: the tutor did not die on `!`.
    t.wait_for_text("2/14 Modelling");
    t.send(b"q");
    let (code, _) = t.wait_exit();
    assert_eq!(code, 0);
    assert_restored(&t);
}

/// The row of the parameter panel that is selected (starts with `>`), by its symbol.
fn selected(screen: &vt100::Screen) -> Option<String> {
    screen_rows(screen).into_iter().find_map(|r| {
        let panel: String = r.chars().take(26).collect();
        let at = panel.find('>')?;
        panel[at + 1..]
            .split_whitespace()
            .next()
            .map(str::to_string)
    })
}

#[test]
fn an_arrow_split_by_a_slow_link_is_still_an_arrow() {
    // ↑ sent as ESC, then `[A` 80 ms later. The gap is measured: when the machine is
    // so busy that it came out past 95 ms, the try says nothing and is made again.
    for _ in 0..5 {
        let mut t = started(&[]);
        t.send(b"jj");
        t.wait_until("damping selected", |s| selected(s).as_deref() == Some("b"));
        let start = Instant::now();
        t.send(b"\x1b");
        std::thread::sleep(Duration::from_millis(80));
        t.send(b"[A");
        let gap = start.elapsed();
        if gap > Duration::from_millis(95) {
            continue;
        }
        t.wait_until("stiffness selected after ↑", |s| {
            selected(s).as_deref() == Some("k")
        });
        // Still running: the ESC was not a quit.
        assert!(t.child.try_wait().unwrap().is_none(), "the tutor quit");
        // Alt+↑ (ESC ESC [A) moves too, and a lone Esc, once its timeout has passed,
        // is the Esc key: on a lesson it does nothing (q quits).
        t.send(b"\x1b\x1b[A");
        t.wait_until("mass selected after Alt+↑", |s| {
            selected(s).as_deref() == Some("m")
        });
        t.send(b"\x1b");
        std::thread::sleep(Duration::from_millis(400));
        t.send(b"j");
        t.wait_until("stiffness selected after Esc and j", |s| {
            selected(s).as_deref() == Some("k")
        });
        assert!(t.child.try_wait().unwrap().is_none(), "Esc quit the tutor");
        t.send(b"q");
        let (code, _) = t.wait_exit();
        assert_eq!(code, 0);
        assert_restored(&t);
        return;
    }
    panic!("the machine was too busy to send two writes 80 ms apart in five tries");
}

/// The first row of the lesson text (right of the parameter panel).
fn first_text_row(screen: &vt100::Screen) -> String {
    screen_rows(screen)
        .get(1)
        .map(|r| r.chars().skip(26).collect::<String>().trim().to_string())
        .unwrap_or_default()
}

#[test]
fn the_mouse_wheel_scrolls_the_lesson_text_and_is_given_back_on_exit() {
    use vt100::{MouseProtocolEncoding, MouseProtocolMode};
    let mut t = started(&[]);
    let screen = t.screen();
    assert_eq!(
        screen.mouse_protocol_mode(),
        MouseProtocolMode::PressRelease
    );
    assert_eq!(screen.mouse_protocol_encoding(), MouseProtocolEncoding::Sgr);
    let rows: Vec<String> = screen_rows(&screen)
        .iter()
        .map(|r| r.chars().skip(26).collect::<String>().trim().to_string())
        .collect();
    assert!(rows[1].starts_with("Push a child"), "{rows:?}");
    // A notch down over the text (SGR: button 65 at column 40, row 5): three lines.
    t.send(b"\x1b[<65;40;5M");
    let fourth = rows[4].clone();
    t.wait_until("the text three lines down", |s| first_text_row(s) == fourth);
    // Two notches up: back at the top, and no further.
    t.send(b"\x1b[<64;40;5M\x1b[<64;40;5M");
    t.wait_until("the text back at its top", |s| {
        first_text_row(s).starts_with("Push a child")
    });
    // A click is no key: the lesson stays, and keys after it still work.
    t.send(b"\x1b[<0;40;5M\x1b[<0;40;5mn");
    t.wait_for_text("2/14 Modelling");
    t.send(b"q");
    let (code, _) = t.wait_exit();
    assert_eq!(code, 0);
    assert_restored(&t);
    assert_eq!(t.screen().mouse_protocol_mode(), MouseProtocolMode::None);
}

#[test]
fn a_cut_off_report_gives_the_keys_back_and_a_stalled_paste_stays_text() {
    let mut t = started(&[]);
    // A mouse report cut off; after a pause, n is a key again.
    t.send(b"\x1b[<0;10");
    std::thread::sleep(Duration::from_millis(300));
    t.send(b"n");
    t.wait_for_text("2/14 Modelling");
    // A paste that stalls (a slow link) for longer than any key sequence waits, then
    // goes on: its q and n are pasted text, never keys, on a lesson as anywhere.
    t.send(b"\x1b[200~");
    std::thread::sleep(Duration::from_millis(1000));
    t.send(b"nnnq");
    std::thread::sleep(Duration::from_millis(1000));
    t.send(b"\x1b[201~n");
    t.wait_for_text("3/14 ");
    assert!(t.child.try_wait().unwrap().is_none(), "a pasted q quit");
    t.send(b"q");
    let (code, _) = t.wait_exit();
    assert_eq!(code, 0);
    assert_restored(&t);
}

#[test]
fn a_pasted_escape_sequence_is_shown_in_the_answer_and_refused_naming_it() {
    // Seed 5 opens on questions that take one number.
    let mut t = Tutor::start(80, 24, &["practice", "--seed", "5"], &[]);
    t.wait_for_text("Question 1");
    let seen = t.output.lock().unwrap().len();
    // A paste that would retitle the window, with a right-to-left override in it.
    t.send("\x1b[200~1.2\x1b]0;owned\x07\u{202e}5\x1b[201~".as_bytes());
    t.wait_for_text("> 1.2^[]0;owned^G<U+202E>5");
    t.send(b"\r");
    t.wait_for_text("holds the control character ^[");
    let out = t.output.lock().unwrap()[seen..].to_vec();
    assert!(
        find(&out, b"\x1b]0;").is_none() && find(&out, "\u{202e}".as_bytes()).is_none(),
        "the pasted sequence reached the terminal"
    );
    // Not counted: still question 1, nothing marked.
    assert!(t.text().contains("Can't read that"), "{}", t.text());
    t.send(b"\x03");
    let (code, _) = t.wait_exit();
    assert_eq!(code, 0);
}

#[test]
fn y_shows_a_lessons_folder_named_with_escapes_without_obeying_them() {
    // A folder whose name sets the clipboard (OSC 52) and reverses the text after it.
    let dir = std::env::temp_dir().join(format!(
        "resonance-pty-osc-{}-\x1b]52;c;aGk=\x07-\u{202e}x",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for entry in std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/lessons")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            std::fs::copy(&path, dir.join(path.file_name().unwrap())).unwrap();
        }
    }
    let mut t = Tutor::start(100, 30, &["--lessons", dir.to_str().unwrap()], &[]);
    t.wait_for_text("1/14 Resonance and the wing");
    let seen = t.output.lock().unwrap().len();
    t.send(b"y");
    t.wait_for_text("^[]52;c;aGk=^G-<U+202E>x");
    let out = t.output.lock().unwrap()[seen..].to_vec();
    assert!(
        find(&out, b"\x1b]52").is_none(),
        "OSC 52 reached the terminal"
    );
    assert!(
        find(&out, "\u{202e}".as_bytes()).is_none(),
        "U+202E reached the terminal"
    );
    t.send(b"\x1bq");
    let (code, _) = t.wait_exit();
    assert_eq!(code, 0);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_burst_of_keys_is_read_at_once_and_q_after_it_quits() {
    let mut t = started(&[]);
    // What one key's redraw costs: j, the selection a parameter down.
    let before = t.output.lock().unwrap().len();
    t.send(b"j");
    t.wait_until("stiffness selected", |s| {
        selected(s).as_deref() == Some("k")
    });
    let one = t.output.lock().unwrap().len() - before;
    // 5,000 more, each moving the selection back or on, and q: drawn once per batch of
    // input, not once per key (counted in bytes written, so a slow machine cannot fail
    // it: a redraw per key would write thousands of them).
    let before = t.output.lock().unwrap().len();
    let mut burst = b"kj".repeat(2500);
    burst.push(b'q');
    t.send(&burst);
    let (code, took) = t.wait_exit();
    assert_eq!(code, 0);
    assert_restored(&t);
    let burst = t.output.lock().unwrap().len() - before;
    eprintln!("q after 5,000 keys: {burst} bytes written ({one} for one), exited after {took:?}");
    assert!(
        burst < 50 * one,
        "5,000 keys wrote {burst} bytes, as much as {} single redraws",
        burst / one.max(1)
    );
}

/// Whether the process is stopped (state T in /proc).
fn stopped(pid: libc::pid_t) -> bool {
    std::fs::read_to_string(format!("/proc/{pid}/stat"))
        .ok()
        .and_then(|s| {
            s.rsplit_once(')')
                .map(|(_, rest)| rest.trim_start().starts_with('T'))
        })
        .unwrap_or(false)
}

/// The tutor run as a job of a job-control shell (`sh` with `set -m`, as an interactive
/// shell runs it): when it stops, the shell says so and, at a line typed, continues it
/// with `fg` — as a student types `fg` at the prompt.
const JOB_SHELL: &str = r#"set -m
"$0" "$@"
status=$?
while [ "$status" -eq 148 ]; do
  echo "stopped; fg continues"
  read -r line
  fg >/dev/null
  status=$?
done
exit "$status""#;

/// The process whose parent is `parent` (the tutor under the shell), once there is one.
fn child_of(parent: libc::pid_t) -> libc::pid_t {
    let start = Instant::now();
    loop {
        for entry in std::fs::read_dir("/proc").unwrap().flatten() {
            let Ok(pid) = entry.file_name().to_string_lossy().parse::<libc::pid_t>() else {
                continue;
            };
            let stat = std::fs::read_to_string(entry.path().join("stat")).unwrap_or_default();
            let ppid = stat
                .rsplit_once(')')
                .and_then(|(_, rest)| rest.split_whitespace().nth(1)?.parse().ok());
            if ppid == Some(parent) {
                return pid;
            }
        }
        assert!(start.elapsed() < DEADLINE, "no tutor under the shell");
        std::thread::sleep(POLL);
    }
}

#[test]
fn under_a_job_control_shell_ctrl_z_and_sigtstp_stop_and_fg_redraws() {
    let mut t = Tutor::run(
        "/bin/sh",
        80,
        24,
        &["-c", JOB_SHELL, env!("CARGO_BIN_EXE_resonance")],
        &[],
    );
    t.wait_for_text("1/14 Resonance and the wing");
    let tutor = child_of(t.pid());
    for how in ["Ctrl-Z", "SIGTSTP"] {
        if how == "Ctrl-Z" {
            t.send(b"\x1a");
        } else {
            assert_eq!(unsafe { libc::kill(tutor, libc::SIGTSTP) }, 0);
        }
        let start = Instant::now();
        while !stopped(tutor) {
            assert!(start.elapsed() < DEADLINE, "{how}: the tutor did not stop");
            std::thread::sleep(POLL);
        }
        // The shell has the terminal, given back: main screen, cursor, cooked.
        t.wait_for_text("stopped; fg continues");
        assert_restored(&t);
        t.send(b"\n");
        // Raw again, on the alternate screen, and drawn anew there (entering the
        // alternate screen blanks it).
        t.wait_until(&format!("{how}: the tutor redrawn after fg"), |s| {
            s.alternate_screen() && s.contents().contains("1/14 Resonance and the wing")
        });
        let start = Instant::now();
        while t.cooked() {
            assert!(
                start.elapsed() < DEADLINE,
                "{how}: raw mode not taken again"
            );
            std::thread::sleep(POLL);
        }
        // Keys act at once again.
        t.send(b"n");
        t.wait_for_text("2/14 Modelling");
        t.send(b"p");
        t.wait_for_text("1/14 Resonance and the wing");
    }
    t.send(b"q");
    let (code, _) = t.wait_exit();
    assert_eq!(code, 0, "the shell's status is the tutor's");
    assert_restored(&t);
}

#[test]
fn with_no_shell_to_return_to_ctrl_z_says_so_and_carries_on() {
    // The tutor is the terminal's own command (as `ssh -t host resonance` runs it): no
    // job-control shell would ever continue it.
    let mut t = started(&[]);
    for how in ["Ctrl-Z", "SIGTSTP"] {
        if how == "Ctrl-Z" {
            t.send(b"\x1a");
        } else {
            assert_eq!(unsafe { libc::kill(t.pid(), libc::SIGTSTP) }, 0);
        }
        t.wait_for_text("cannot suspend: no shell to return to");
        assert!(!stopped(t.pid()), "{how}: the tutor stopped itself");
        // It carries on: the next key acts, and clears the message.
        t.send(b"n");
        t.wait_for_text("2/14 Modelling");
        assert!(!t.text().contains("cannot suspend"), "{}", t.text());
        t.send(b"p");
        t.wait_for_text("1/14 Resonance and the wing");
    }
    t.send(b"q");
    let (code, _) = t.wait_exit();
    assert_eq!(code, 0);
    assert_restored(&t);
}

/// The peak resident memory of a process, in bytes (VmHWM).
fn peak_memory(pid: libc::pid_t) -> u64 {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap();
    let line = status.lines().find(|l| l.starts_with("VmHWM:")).unwrap();
    let kb: u64 = line.split_whitespace().nth(1).unwrap().parse().unwrap();
    kb * 1024
}

#[test]
fn a_huge_reported_size_is_drawn_clamped_in_bounded_memory() {
    let mut t = started(&[]);
    let seen = t.output.lock().unwrap().len();
    // Only the terminal's size changes: the emulator stays 80×24 (it would need the
    // memory this test says the tutor must not take).
    t.master()
        .resize(PtySize {
            rows: 65535,
            cols: 65535,
            pixel_width: 0,
            pixel_height: 0,
        })
        .unwrap();
    let note = "The terminal reports 65535×65535 cells; the tutor draws the top-left 1000×500.";
    let start = Instant::now();
    loop {
        let out = t.output.lock().unwrap()[seen..].to_vec();
        if String::from_utf8_lossy(&out).contains(note) {
            break;
        }
        assert!(
            start.elapsed() < DEADLINE,
            "the clamped screen never said so"
        );
        std::thread::sleep(POLL);
    }
    let peak = peak_memory(t.pid());
    eprintln!("peak memory at 65535×65535: {} MB", peak >> 20);
    assert!(peak < 200 << 20, "peak memory {} MB", peak >> 20);
    t.send(b"q");
    let (code, took) = t.wait_exit();
    eprintln!("q at 65535×65535: exited after {took:?}");
    assert_eq!(code, 0);
}

#[test]
fn an_allocation_failure_restores_the_terminal_then_prints_its_message() {
    let mut t = started(&[("RESONANCE_TEST_PANIC", "1")]);
    t.send(b"@");
    let _ = t.wait_exit();
    assert_restored(&t);
    let text = t.text();
    assert!(
        text.contains("memory allocation of"),
        "the allocation failure's message should be on the main screen:\n{text}"
    );
}

impl Tutor {
    /// Waits until the tutor has written `needle` (anywhere in its output, however far
    /// it has scrolled); fails with the output shown if it never does.
    fn wait_for_output(&self, needle: &str) {
        let start = Instant::now();
        loop {
            let out = String::from_utf8_lossy(&self.output.lock().unwrap()).into_owned();
            if out.contains(needle) {
                return;
            }
            if start.elapsed() > DEADLINE {
                panic!("waited {DEADLINE:?} for {needle:?}; the tutor wrote:\n{out}");
            }
            std::thread::sleep(POLL);
        }
    }
}

/// TERM=dumb (a terminal that cannot move the cursor, as Emacs' shell and some screen
/// reader setups declare) opens the tutor in lines: the lesson as text, a prompt, one
/// command a line; never the full screen, never an escape code. The Practice screen
/// too.
#[test]
fn term_dumb_opens_the_line_mode() {
    let mut t = Tutor::start(80, 24, &[], &[("TERM", "dumb")]);
    t.wait_for_output("Lesson 1 of 14: Resonance and the wing");
    t.wait_for_output("\n> ");
    t.send(b"next\n");
    t.wait_for_output("Lesson 2 of 14: Modelling");
    t.send(b"set b 5400\n");
    t.wait_for_output("damping case: underdamped → critically damped");
    t.send(b"quit\n");
    let (code, _) = t.wait_exit();
    assert_eq!(code, 0, "a quit in the line mode exits 0");
    t.drain();
    let out = t.output.lock().unwrap().clone();
    assert!(
        !out.contains(&0x1b),
        "an escape byte was written:\n{}",
        String::from_utf8_lossy(&out)
    );
    assert!(!t.screen().alternate_screen(), "the full screen was opened");
    assert!(t.cooked(), "the terminal was left raw");

    let mut t = Tutor::start(80, 24, &["practice", "--seed", "4"], &[("TERM", "dumb")]);
    t.wait_for_output("Practice: exam questions on fresh numbers (seed 4");
    t.wait_for_output("Question 1 (");
    t.send(b"hint\n");
    t.wait_for_output("Hint: ");
    t.send(b"quit\n");
    let (code, _) = t.wait_exit();
    assert_eq!(code, 0);
    t.drain();
    assert!(!t.output.lock().unwrap().contains(&0x1b));
    assert!(!t.screen().alternate_screen());
}

/// A hangup (an SSH link dropping) in the line mode saves before the tutor goes, as the
/// full screen does: the round under way is recorded as abandoned, and the status is
/// 128 + SIGHUP.
#[test]
fn a_hangup_in_the_line_mode_saves_the_round_it_interrupts() {
    let mut t = Tutor::start(80, 24, &["--line"], &[]);
    t.wait_for_output("\n> ");
    t.send(b"exam 2 10\n");
    t.wait_for_output("Question 1 of 2 (");
    unsafe { libc::kill(t.pid(), libc::SIGHUP) };
    let (code, _) = t.wait_exit();
    assert_eq!(code, 128 + libc::SIGHUP as u32);
    let file = t.data.join("resonance").join("progress.json");
    let text = std::fs::read_to_string(&file).unwrap();
    let p: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(p["exams"][0]["ended"], "abandoned", "{p}");
    assert_eq!(p["exams"][0]["total"], 2, "{p}");
}

/// In a real terminal: g keeps a ghost, a changed b is named in the figure's key, G
/// clears it; w starts a sweep (the footer follows its ω) and w stops it.
#[test]
fn g_keeps_a_ghost_capital_g_clears_it_and_w_sweeps() {
    let mut t = Tutor::start(80, 24, &["--lesson", "7"], &[]);
    t.wait_for_text("7/14 The resonant frequency");
    t.send(b"g");
    t.wait_for_text("ghost: the same values");
    t.send(b"jjl");
    t.wait_for_text("ghost: b = 1800 kg/s");
    t.wait_for_text("ghost ░ (G clears)");
    t.send(b"G");
    t.wait_for_text("ghost cleared");
    assert!(!t.text().contains("ghost:"), "{}", t.text());
    t.send(b"w");
    t.wait_for_text("▶ sweep ω =");
    t.send(b"w");
    t.wait_for_text("sweep stopped at");
    assert!(!t.text().contains("▶ sweep ω"), "{}", t.text());
    t.send(b"q");
    let (code, _) = t.wait_exit();
    assert_eq!(code, 0);
    assert_restored(&t);
}

/// A question in parts in a real terminal: a part answered and marked on Enter with its
/// codes, Tab and Shift+Tab between parts, Ctrl-T a hint for the chosen part, and the
/// terminal given back on the way out.
#[test]
fn a_question_in_parts_is_answered_part_by_part_in_a_terminal() {
    // Seed 13 opens on a trial-function question in parts.
    let mut t = Tutor::start(100, 36, &["practice", "--seed", "13", "--no-save"], &[]);
    t.wait_for_text("(a) Find the complementary function. [2]");
    t.send(b"e^(-1.2t)(A cos(19.964t) + B sin(19.964t))\r");
    t.wait_for_text("M1 A1 · 2/2");
    // Enter chose (b); Tab (c), Shift+Tab back to (b).
    t.wait_for_text("▶ (b)");
    t.send(b"\t");
    t.wait_for_text("▶ (c)");
    t.send(b"\x1b[Z");
    t.wait_for_text("▶ (b)");
    t.send(b"\x14");
    t.wait_for_text("Hint 1: With x = C cos(7t) + D sin(7t)");
    t.send(b"\x1b");
    t.wait_for_text("1/14 Resonance and the wing");
    t.send(b"q");
    let (code, _) = t.wait_exit();
    assert_eq!(code, 0);
    assert_restored(&t);
}

/// In a real terminal Ctrl-T and Ctrl-S reach a single question as a hint and its
/// worked solution (Ctrl-S is not taken by the terminal's flow control, which would
/// freeze the screen).
#[test]
fn ctrl_t_and_ctrl_s_give_a_single_question_s_hint_and_solution_in_a_terminal() {
    // Seed 5 opens on a single question.
    let mut t = Tutor::start(100, 36, &["practice", "--seed", "5", "--no-save"], &[]);
    t.wait_for_text("Question 1");
    t.wait_for_text("Ctrl-T hint");
    t.send(b"\x14");
    t.wait_for_text("Hint 1");
    t.send(b"\x13");
    t.wait_for_text("Worked solution");
    t.send(b"\x1b");
    t.wait_for_text("1/14 Resonance and the wing");
    t.send(b"q");
    let (code, _) = t.wait_exit();
    assert_eq!(code, 0);
    assert_restored(&t);
}

// ---- A hangup: the terminal's master side closed ----

/// The progress file the tutor saved, as JSON.
fn saved(t: &Tutor) -> serde_json::Value {
    let path = t.data.join("resonance").join("progress.json");
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("no progress file at {}: {e}", path.display()));
    serde_json::from_str(&text).unwrap()
}

/// Closes the terminal under the tutor and checks that it ended as on a hangup: status
/// 129 (no panic's 101, no error's 1), within the deadline; returns what it saved.
fn hung_up(t: &mut Tutor, mode: &str) -> serde_json::Value {
    t.hang_up();
    let (code, took) = t.wait_exit();
    assert_eq!(code, 129, "{mode}: exit status after the hangup");
    assert!(took < DEADLINE, "{mode}: took {took:?}");
    saved(t)
}

#[test]
fn a_hangup_on_a_lesson_or_in_the_value_box_saves_the_place_and_exits_129() {
    let mut t = started(&[]);
    t.send(b"3");
    t.wait_for_text("3/14 ");
    let file = hung_up(&mut t, "lessons");
    assert_eq!(file["last_lesson"], 3, "{file}");

    // In the value box, with a value typed and not entered: the setup on screen is kept.
    let mut t = Tutor::start(80, 24, &["--lesson", "7"], &[]);
    t.wait_for_text("7/14 The resonant frequency");
    t.send(b"jjl");
    t.wait_until("b = 1900", |s| {
        damping_row(s).is_some_and(|r| r.contains("1900 kg/s"))
    });
    t.send(b"\r25");
    t.wait_until("the value box open", |s| {
        damping_row(s).is_some_and(|r| r.contains("= 25"))
    });
    let file = hung_up(&mut t, "the value box");
    assert_eq!(file["last_lesson"], 7, "{file}");
    assert_eq!(file["last_setup"]["damping"], 1900.0, "{file}");
}

#[test]
fn a_hangup_in_a_checkpoint_keeps_its_answer_and_the_lesson() {
    let mut t = started(&[]);
    t.send(b"c");
    t.wait_for_text("what happens to ω0?");
    t.send(b"b");
    t.wait_until("the checkpoint answered", |s| {
        !s.contents().contains("a letter commits")
    });
    let file = hung_up(&mut t, "a checkpoint");
    assert_eq!(file["checkpoints"]["resonance"]["right"], true, "{file}");
    assert_eq!(file["last_lesson"], 1, "{file}");
}

#[test]
fn a_hangup_in_practice_keeps_the_answers_and_an_exam_round_marked_as_it_stands() {
    // Seed 5 opens on questions that take one number.
    let mut t = Tutor::start(80, 24, &["practice", "--seed", "5"], &[]);
    t.wait_for_text("Question 1");
    t.send(b"1\r");
    t.wait_until("the answer marked", |s| !s.contents().contains("> 1_"));
    // Half typed when the link drops.
    t.send(b"\x0e2");
    let file = hung_up(&mut t, "practice");
    let attempts: u64 = file["topics"]
        .as_object()
        .unwrap()
        .values()
        .map(|r| r["attempts"].as_u64().unwrap())
        .sum();
    assert!(attempts >= 1, "the answer given is lost: {file}");
    assert!(file["last_lesson"].is_u64(), "{file}");

    // An exam round under way is marked as it stands, as on quitting.
    let mut t = Tutor::start(
        80,
        24,
        &["practice", "--seed", "5", "--exam", "2", "--minutes", "5"],
        &[],
    );
    t.wait_for_text(" left");
    t.send(b"4");
    t.wait_for_text("> 4");
    let file = hung_up(&mut t, "an exam round");
    let exams = file["exams"].as_array().unwrap();
    assert_eq!(exams.len(), 1, "{file}");
    assert_eq!(exams[0]["ended"], "abandoned", "{file}");
    assert_eq!(exams[0]["total"], 2, "{file}");
}

// ---- The progress file: a held lock and a failure to save ----

/// Holds the progress file's lock in `data` as another tutor would, until dropped.
fn hold_lock(data: &std::path::Path) -> File {
    std::fs::create_dir_all(data.join("resonance")).unwrap();
    let lock = std::fs::OpenOptions::new()
        .create(true)
        .truncate(false)
        .write(true)
        .open(data.join("resonance").join("progress.json.lock"))
        .unwrap();
    lock.lock().unwrap();
    lock
}

/// The recovery files in `data`'s progress folder.
fn recovery_files(data: &std::path::Path) -> Vec<PathBuf> {
    std::fs::read_dir(data.join("resonance"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.to_string_lossy().contains(".recovery-"))
        .collect()
}

#[test]
fn a_lock_held_at_quit_is_waited_for_with_a_message_then_the_session_is_kept_aside() {
    let mut t = started(&[]);
    let lock = hold_lock(&t.data);
    t.send(b"4");
    t.wait_for_text("4/14 ");
    t.send(b"q");
    let (code, _) = t.wait_exit();
    assert_eq!(code, 0);
    assert_restored(&t);
    t.drain();
    let text = t.text();
    assert!(
        text.contains("waiting for another resonance to let go of"),
        "{text}"
    );
    assert!(text.contains("merged in at the next start"), "{text}");
    let kept = recovery_files(&t.data);
    assert_eq!(kept.len(), 1, "{text}");
    drop(lock);
    // The next start takes the session in: it offers lesson 4 back.
    let data = t.data.to_string_lossy().into_owned();
    let mut next = Tutor::start(80, 24, &[], &[("XDG_DATA_HOME", &data)]);
    next.wait_for_text("kept aside is merged in");
    assert!(
        recovery_files(&t.data).is_empty(),
        "the recovery file stayed"
    );
    next.send(b"R");
    next.wait_for_text("4/14 ");
    next.send(b"q");
    assert_eq!(next.wait_exit().0, 0);
}

#[test]
fn a_hangup_with_the_lock_held_keeps_the_exam_round_aside() {
    let mut t = Tutor::start(
        80,
        24,
        &["practice", "--seed", "5", "--exam", "2", "--minutes", "5"],
        &[],
    );
    t.wait_for_text(" left");
    let lock = hold_lock(&t.data);
    t.send(b"4");
    t.wait_for_text("> 4");
    t.hang_up();
    let (code, _) = t.wait_exit();
    assert_eq!(code, 129);
    let kept = recovery_files(&t.data);
    assert_eq!(kept.len(), 1);
    let text = std::fs::read_to_string(&kept[0]).unwrap();
    assert!(text.contains("\"abandoned\""), "{text}");
    drop(lock);
}

#[test]
fn a_progress_file_that_cannot_be_written_is_said_on_the_practice_screen_and_at_exit() {
    // Seed 5 opens on questions that take one number.
    let mut t = Tutor::start(80, 24, &["practice", "--seed", "5"], &[]);
    t.wait_for_text("Question 1");
    // The folder becomes read-only for the tutor: a file in the way of its save.
    let folder = t.data.join("resonance");
    let _ = std::fs::remove_dir_all(&folder);
    std::fs::write(&folder, "not a folder").unwrap();
    t.send(b"1\r");
    // At 80×24 the record is hidden: the failure is over the bottom rows.
    t.wait_for_text("not saved: cannot create the folder of progress file");
    let rows = screen_rows(&t.screen());
    assert!(
        rows[20..].iter().any(|r| r.contains("not saved")),
        "{rows:#?}"
    );
    // A key clears it; "not saved" stays in the title bar.
    t.send(b"\x0e");
    t.wait_until("the alert cleared", |s| {
        !s.contents().contains("cannot create the folder")
    });
    assert!(
        screen_rows(&t.screen())[0].ends_with("not saved"),
        "{}",
        t.text()
    );
    t.send(b"\x03");
    let (code, _) = t.wait_exit();
    assert_eq!(code, 0);
    t.drain();
    let text = t.text();
    assert!(
        text.contains("resonance: this session's progress was not saved: cannot create"),
        "{text}"
    );
}

/// The Practice answer line in a real terminal: its text and where the cursor (the one
/// underlined cell) stands, as (text, cursor column within the text).
fn answer_line(screen: &vt100::Screen) -> Option<(String, usize)> {
    let (rows, cols) = screen.size();
    let (rows, cols) = (rows.get(), cols.get());
    (0..rows).find_map(|r| {
        let row: String = (0..cols)
            .map(|c| {
                screen
                    .cell(r, c)
                    .map_or(" ".to_string(), |x| x.contents().to_string())
            })
            .map(|s| if s.is_empty() { " ".to_string() } else { s })
            .collect();
        let start = row.find("│ > ")?;
        let text_col = row[..start].chars().count() + 4;
        let under = (0..cols).find(|&c| screen.cell(r, c).is_some_and(|x| x.underline()))?;
        let text: String = row.chars().skip(text_col).collect();
        let text = text.trim_end_matches(['│', ' ']).to_string();
        Some((text, usize::from(under).checked_sub(text_col)?))
    })
}

/// The answer line edits as a shell's does: ← moves the cursor and typing goes in there,
/// Ctrl-W deletes the word before the cursor, Ctrl-U the line before it, and none of them
/// changes the question.
#[test]
fn the_practice_answer_line_edits_with_arrows_and_ctrl_w_and_keeps_its_question() {
    let mut t = Tutor::start(80, 24, &["practice", "--seed", "4", "--no-save"], &[]);
    t.wait_for_text("Question 1 ·");
    let question = |s: &vt100::Screen| {
        s.contents()
            .lines()
            .skip_while(|l| !l.contains("Question 1 ·"))
            .take(3)
            .collect::<Vec<_>>()
            .join("\n")
    };
    let before = question(&t.screen());
    t.send(b"1.5 2.5");
    t.wait_until("the answer typed", |s| {
        answer_line(s) == Some(("1.5 2.5".into(), 7))
    });
    // Three to the left, then a 9 typed before the 2.
    t.send(b"\x1b[D\x1b[D\x1b[D9");
    t.wait_until("9 typed at the cursor", |s| {
        answer_line(s) == Some(("1.5 92.5".into(), 5))
    });
    // Ctrl-W: the word before the cursor; again: the space and the word before that.
    t.send(b"\x17");
    t.wait_until("the word before the cursor deleted", |s| {
        answer_line(s) == Some(("1.5 2.5".into(), 4))
    });
    t.send(b"\x17");
    t.wait_until("the next word deleted", |s| {
        answer_line(s) == Some(("2.5".into(), 0))
    });
    assert_eq!(question(&t.screen()), before, "Ctrl-W changed the question");
    // End, then Ctrl-U: the whole line.
    t.send(b"\x1b[F\x15");
    t.wait_until("the line cleared", |s| {
        answer_line(s) == Some((String::new(), 0))
    });
    assert_eq!(
        question(&t.screen()),
        before,
        "an edit changed the question"
    );
    t.send(b"\x1b");
    t.wait_for_text("1/14 Resonance and the wing");
    t.send(b"q");
    let (code, _) = t.wait_exit();
    assert_eq!(code, 0);
    assert_restored(&t);
}
