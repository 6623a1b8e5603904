//! An idle tutor costs nothing: in a real terminal (a pseudo-terminal, its output read by
//! a vt100 emulator) the tutor, once its first screen is drawn, blocks on input. Over an
//! idle stretch every one of its threads is asleep each time it is looked at, none wakes
//! more than a stray time (the kernel's count of context switches, /proc/<pid>/task/*/
//! status), and nothing is written to the terminal. Counted, never timed: a loaded
//! machine slows the tutor down but cannot make it look busy. While the animation plays
//! the model time shown never runs ahead of the wall clock; what playing costs in CPU is
//! printed for BENCHMARKS.md, and pausing must bring the tutor back to idle.
#![cfg(target_os = "linux")]

use portable_pty::{CommandBuilder, PtySize, native_pty_system};
use std::io::{Read, Write};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// How long anything may take before the test gives up.
const DEADLINE: Duration = Duration::from_secs(30);
/// The idle stretch watched.
const IDLE: Duration = Duration::from_secs(3);
/// Most wake-ups (context switches of all its threads) an idle tutor may have in a
/// stretch: none are due, one or two strays are allowed for.
const STRAY_WAKEUPS: u64 = 4;
/// "Report the cursor position", which the tutor asks when it starts.
const DSR: &[u8] = b"\x1b[6n";

type Writer = Arc<Mutex<Box<dyn Write + Send>>>;

/// On its own thread: feeds what the tutor writes into `parser`, counts the bytes in
/// `bytes`, and answers the terminal's cursor-position query as a terminal would.
fn read_screen(
    mut reader: Box<dyn Read + Send>,
    writer: Writer,
    parser: Arc<Mutex<vt100::Parser>>,
    bytes: Arc<Mutex<usize>>,
) {
    std::thread::spawn(move || {
        let mut buf = [0u8; 8192];
        while let Ok(n) = reader.read(&mut buf) {
            if n == 0 {
                break;
            }
            *bytes.lock().unwrap() += n;
            let mut p = parser.lock().unwrap();
            p.process(&buf[..n]);
            if buf[..n].windows(DSR.len()).any(|w| w == DSR) {
                let (row, col) = p.screen().cursor_position();
                let mut w = writer.lock().unwrap();
                let _ = write!(w, "\x1b[{};{}R", row + 1, col + 1);
                let _ = w.flush();
            }
        }
    });
}

fn nz(n: u16) -> std::num::NonZeroU16 {
    std::num::NonZeroU16::new(n).unwrap()
}

/// The files of each thread of `pid` in /proc.
fn tasks(pid: u32) -> Vec<std::path::PathBuf> {
    std::fs::read_dir(format!("/proc/{pid}/task"))
        .map(|d| d.flatten().map(|e| e.path()).collect())
        .unwrap_or_default()
}

/// Each thread's state letter (R running, S asleep, …).
fn states(pid: u32) -> Vec<char> {
    tasks(pid)
        .iter()
        .filter_map(|t| {
            let stat = std::fs::read_to_string(t.join("stat")).ok()?;
            stat.rsplit_once(')')?.1.trim_start().chars().next()
        })
        .collect()
}

fn asleep(pid: u32) -> bool {
    let s = states(pid);
    !s.is_empty() && s.iter().all(|&c| c == 'S')
}

/// Context switches of all the threads of `pid` so far: how many times they woke.
fn wakeups(pid: u32) -> u64 {
    tasks(pid)
        .iter()
        .filter_map(|t| std::fs::read_to_string(t.join("status")).ok())
        .flat_map(|status| {
            status
                .lines()
                .filter(|l| l.contains("ctxt_switches"))
                .filter_map(|l| l.split_whitespace().nth(1)?.parse::<u64>().ok())
                .collect::<Vec<_>>()
        })
        .sum()
}

/// utime + stime of `pid` in milliseconds (printed, never asserted).
fn cpu_ms(pid: u32) -> f64 {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).unwrap();
    // Fields after the command name, which is in parentheses and may hold spaces.
    let rest = &stat[stat.rfind(')').unwrap() + 2..];
    let fields: Vec<&str> = rest.split_whitespace().collect();
    // Field 3 of the rest is the state; utime and stime are fields 14 and 15 of the
    // whole line, so 12 and 13 of the rest (0-based, starting at the state).
    let ticks: u64 = fields[11].parse::<u64>().unwrap() + fields[12].parse::<u64>().unwrap();
    let per_second = unsafe { libc::sysconf(libc::_SC_CLK_TCK) } as f64;
    ticks as f64 * 1000.0 / per_second
}

/// Waits until every thread of `pid` is asleep (the last frame drawn).
fn settle(pid: u32, what: &str) {
    let start = Instant::now();
    while !asleep(pid) {
        assert!(
            start.elapsed() < DEADLINE,
            "{what}: the tutor never went to sleep: {:?}",
            states(pid)
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Bytes the tutor has passed to write() so far, by the kernel's count (/proc/PID/io).
/// Counted in the tutor itself, so a frame written just before an idle stretch and read
/// by this test's reader thread late (on a loaded machine) is never taken for a write
/// during it.
fn written(pid: u32) -> u64 {
    let io = std::fs::read_to_string(format!("/proc/{pid}/io")).unwrap();
    io.lines()
        .find_map(|l| l.strip_prefix("wchar:"))
        .and_then(|n| n.trim().parse().ok())
        .unwrap()
}

/// Watches an idle stretch of `length`: every thread asleep at each look, at most
/// [`STRAY_WAKEUPS`] wake-ups, no byte written.
fn assert_idle(pid: u32, length: Duration, what: &str) {
    settle(pid, what);
    let (woke, wrote, cpu) = (wakeups(pid), written(pid), cpu_ms(pid));
    let start = Instant::now();
    let mut looks = 0;
    while start.elapsed() < length {
        let s = states(pid);
        assert!(
            s.iter().all(|&c| c == 'S'),
            "{what}: a thread of the idle tutor is not asleep: {s:?}"
        );
        looks += 1;
        std::thread::sleep(Duration::from_millis(50));
    }
    let (woke, wrote) = (wakeups(pid) - woke, written(pid) - wrote);
    eprintln!(
        "{what}: {looks} looks, all asleep; {woke} wake-ups, {wrote} bytes out, {:.0} ms CPU \
         over {length:?}",
        cpu_ms(pid) - cpu
    );
    assert!(
        woke <= STRAY_WAKEUPS,
        "{what}: the idle tutor woke {woke} times"
    );
    assert_eq!(wrote, 0, "{what}: an idle tutor wrote to the terminal");
}

/// The model time in the footer ("t = 2.0 s"), if shown.
fn model_time(screen: &str) -> Option<f64> {
    let after = &screen[screen.rfind("t = ")? + 4..];
    after.split_whitespace().next()?.parse().ok()
}

#[test]
fn idle_costs_nothing_and_the_animation_keeps_time() {
    let mut t = Pty::start(&[]);
    t.wait_for("Parameters");
    let pid = t.child.process_id().unwrap();
    assert_idle(pid, IDLE, "idle");

    // The animation: Space plays, Space pauses.
    let woke = wakeups(pid);
    let before = cpu_ms(pid);
    let out_before = *t.bytes.lock().unwrap();
    let played = Instant::now();
    t.send(b" ");
    // The footer reads "▶ t = 1.0 s ×1": model time moves at speed 1 ...
    let start = Instant::now();
    let shown = loop {
        if let Some(s) = model_time(&t.text()).filter(|&s| s >= 1.0) {
            break s;
        }
        assert!(
            start.elapsed() < DEADLINE,
            "the model time never reached 1 s"
        );
        std::thread::sleep(Duration::from_millis(20));
    };
    // ... and never ahead of the wall clock (t advances by the wall time that passed),
    // to within the rounding to 0.1 s.
    let wall = played.elapsed().as_secs_f64();
    assert!(
        shown <= wall + 0.06,
        "after {wall:.2} s of play the footer shows t = {shown} s"
    );
    let playing = cpu_ms(pid) - before;
    let playing_bytes = *t.bytes.lock().unwrap() - out_before;
    let frames = wakeups(pid) - woke;
    eprintln!(
        "playing {wall:.2} s: {playing:.0} ms CPU, {playing_bytes} bytes out, {frames} wake-ups, \
         t = {shown} s"
    );
    assert!(playing_bytes > 0, "the animation drew nothing");
    t.send(b" ");
    // Paused once the footer says so (between frames the playing tutor sleeps too).
    let start = Instant::now();
    while t.text().contains("▶") {
        assert!(start.elapsed() < DEADLINE, "Space did not pause");
        std::thread::sleep(Duration::from_millis(20));
    }
    assert_idle(pid, Duration::from_secs(2), "paused");
    t.send(b"q");
    t.wait_exit();
}

/// A tutor in a pseudo-terminal, its screen kept by a vt100 emulator.
struct Pty {
    child: Box<dyn portable_pty::Child + Send + Sync>,
    parser: Arc<Mutex<vt100::Parser>>,
    writer: Arc<Mutex<Box<dyn Write + Send>>>,
    bytes: Arc<Mutex<usize>>,
    data: std::path::PathBuf,
}

impl Pty {
    fn start(args: &[&str]) -> Pty {
        use std::sync::atomic::{AtomicUsize, Ordering};
        static NEXT: AtomicUsize = AtomicUsize::new(0);
        let pty = native_pty_system()
            .openpty(PtySize {
                rows: 24,
                cols: 80,
                pixel_width: 0,
                pixel_height: 0,
            })
            .unwrap();
        let data = std::env::temp_dir().join(format!(
            "resonance-idle-{}-{}",
            std::process::id(),
            NEXT.fetch_add(1, Ordering::SeqCst)
        ));
        std::fs::create_dir_all(&data).unwrap();
        let mut cmd = CommandBuilder::new(env!("CARGO_BIN_EXE_resonance"));
        cmd.args(args);
        cmd.env("TERM", "xterm-256color");
        cmd.env("XDG_DATA_HOME", &data);
        cmd.env("RUST_BACKTRACE", "0");
        let child = pty.slave.spawn_command(cmd).unwrap();
        drop(pty.slave);
        let reader = pty.master.try_clone_reader().unwrap();
        let writer = Arc::new(Mutex::new(pty.master.take_writer().unwrap()));
        let parser = Arc::new(Mutex::new(vt100::Parser::new(nz(24), nz(80), 0)));
        let bytes = Arc::new(Mutex::new(0usize));
        read_screen(reader, writer.clone(), parser.clone(), bytes.clone());
        // The master must outlive the child's use of the terminal.
        std::mem::forget(pty.master);
        Pty {
            child,
            parser,
            writer,
            bytes,
            data,
        }
    }

    fn text(&self) -> String {
        self.parser.lock().unwrap().screen().contents()
    }

    fn wait_for(&mut self, needle: &str) {
        let start = Instant::now();
        while !self.text().contains(needle) {
            if start.elapsed() > DEADLINE {
                let _ = self.child.kill();
                panic!("no {needle:?} after {DEADLINE:?}:\n{}", self.text());
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    fn send(&self, b: &[u8]) {
        let mut w = self.writer.lock().unwrap();
        w.write_all(b).unwrap();
        w.flush().unwrap();
    }

    /// Waits for the tutor to end after a quit.
    fn wait_exit(&mut self) {
        let start = Instant::now();
        while self.child.try_wait().unwrap().is_none() {
            if start.elapsed() > DEADLINE {
                let _ = self.child.kill();
                panic!("the tutor did not quit");
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    /// Waits until the tutor has written more than it had at `seen` bytes.
    fn wait_for_output(&self, seen: usize, what: &str) {
        let start = Instant::now();
        while *self.bytes.lock().unwrap() <= seen {
            assert!(start.elapsed() < DEADLINE, "{what}: nothing drawn");
            std::thread::sleep(Duration::from_millis(20));
        }
    }
}

impl Drop for Pty {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = std::fs::remove_dir_all(&self.data);
    }
}

/// The exam clock on screen, "m:ss left" in the title bar.
fn exam_clock(screen: &str) -> Option<String> {
    let first = screen.lines().next()?;
    let end = first.find(" left")?;
    let start = first[..end].rfind(' ')? + 1;
    Some(first[start..end].to_string())
}

/// In a running exam round the clock on screen moves with no key pressed; once the round
/// is marked the tutor is idle again.
#[test]
fn the_exam_clock_ticks_with_no_key_and_stops_costing_once_marked() {
    let mut t = Pty::start(&[
        "practice",
        "--seed",
        "3",
        "--no-save",
        "--exam",
        "2",
        "--minutes",
        "1",
    ]);
    t.wait_for(" left");
    let pid = t.child.process_id().unwrap();
    let secs = |c: &str| {
        let (m, s) = c.split_once(':').unwrap();
        m.parse::<u64>().unwrap() * 60 + s.parse::<u64>().unwrap()
    };
    let first = exam_clock(&t.text()).expect("a clock in the title bar");
    let start = Instant::now();
    // With no key pressed, the clock shows less: it moved by itself, never by more than
    // the time that passed.
    let later = loop {
        let now = exam_clock(&t.text()).expect("the clock still shown");
        if now != first {
            break now;
        }
        assert!(
            start.elapsed() < DEADLINE,
            "the clock did not move with no key pressed"
        );
        std::thread::sleep(Duration::from_millis(20));
    };
    let moved = secs(&first) - secs(&later);
    assert!(
        moved >= 1 && moved <= start.elapsed().as_secs() + 1,
        "{first} then {later} after {:?}",
        start.elapsed()
    );

    // Hand the round in (Ctrl-N past the last question): the mark sheet, then idle.
    t.send(b"\x0e");
    t.send(b"\x0e");
    t.wait_for("Exam round marked");
    assert_idle(pid, IDLE, "after the round");
    t.send(b"\x03");
    t.wait_exit();
}

/// A sweep draws while it runs; stopped with w, or at its end, it is idle.
#[test]
fn a_sweep_draws_while_it_runs_and_costs_nothing_once_stopped() {
    let mut t = Pty::start(&["--lesson", "3"]);
    t.wait_for("3/14");
    let pid = t.child.process_id().unwrap();
    t.send(b"w");
    t.wait_for("sweep ω =");
    let seen = *t.bytes.lock().unwrap();
    t.wait_for_output(seen, "a running sweep");
    t.send(b"w");
    t.wait_for("sweep stopped at");
    assert_idle(pid, Duration::from_secs(2), "stopped with w");
    // The fastest rate (three W from 0.1 s⁻²: 0.2, 0.5, 1) at ×16: over in a moment.
    t.send(b"WWW++++w");
    t.wait_for("sweep ω =");
    let start = Instant::now();
    while t.text().contains("▶ sweep ω") {
        assert!(start.elapsed() < DEADLINE, "the sweep never ended");
        std::thread::sleep(Duration::from_millis(20));
    }
    assert_idle(pid, Duration::from_secs(2), "at its end");
    t.send(b"\x03");
    t.wait_exit();
}
