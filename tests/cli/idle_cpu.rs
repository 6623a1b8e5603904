//! An idle tutor costs nothing: in a real terminal (a pseudo-terminal, its output read by
//! a vt100 emulator) the tutor, once its first screen is drawn, blocks on input. Over 5 s
//! of idle it may use at most 10 ms of CPU, read from /proc/<pid>/stat (user + system
//! time of all its threads). While the animation plays, the model time it shows keeps pace
//! with the wall clock (no drift); the cost of playing is printed for BENCHMARKS.md, and
//! pausing must bring it back to idle.
#![cfg(target_os = "linux")]

use portable_pty::{CommandBuilder, PtySize, native_pty_system};
use std::io::{Read, Write};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

const DEADLINE: Duration = Duration::from_secs(20);
const IDLE: Duration = Duration::from_secs(5);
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

/// utime + stime of `pid` in milliseconds.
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

/// The model time in the footer ("t = 2.0 s"), if shown.
fn model_time(screen: &str) -> Option<f64> {
    let after = &screen[screen.rfind("t = ")? + 4..];
    after.split_whitespace().next()?.parse().ok()
}

#[test]
fn idle_costs_nothing_and_the_animation_keeps_time() {
    let pty = native_pty_system()
        .openpty(PtySize {
            rows: 24,
            cols: 80,
            pixel_width: 0,
            pixel_height: 0,
        })
        .unwrap();
    let data = std::env::temp_dir().join(format!("resonance-idle-{}", std::process::id()));
    std::fs::create_dir_all(&data).unwrap();
    let mut cmd = CommandBuilder::new(env!("CARGO_BIN_EXE_resonance"));
    cmd.env("TERM", "xterm-256color");
    cmd.env("XDG_DATA_HOME", &data);
    cmd.env("RUST_BACKTRACE", "0");
    let mut child = pty.slave.spawn_command(cmd).unwrap();
    drop(pty.slave);
    let pid = child.process_id().unwrap();

    let reader = pty.master.try_clone_reader().unwrap();
    let writer = Arc::new(Mutex::new(pty.master.take_writer().unwrap()));
    let parser = Arc::new(Mutex::new(vt100::Parser::new(nz(24), nz(80), 0)));
    let bytes = Arc::new(Mutex::new(0usize));
    read_screen(reader, writer.clone(), parser.clone(), bytes.clone());
    let send = |b: &[u8]| {
        let mut w = writer.lock().unwrap();
        w.write_all(b).unwrap();
        w.flush().unwrap();
    };
    let start = Instant::now();
    while !parser
        .lock()
        .unwrap()
        .screen()
        .contents()
        .contains("Parameters")
    {
        if start.elapsed() > DEADLINE {
            let _ = child.kill();
            panic!(
                "no first screen after {DEADLINE:?}:\n{}",
                parser.lock().unwrap().screen().contents()
            );
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    // Let the first frame finish.
    std::thread::sleep(Duration::from_millis(300));

    let before = cpu_ms(pid);
    let out_before = *bytes.lock().unwrap();
    std::thread::sleep(IDLE);
    let idle = cpu_ms(pid) - before;
    let idle_bytes = *bytes.lock().unwrap() - out_before;

    // The animation: Space plays, Space pauses.
    send(b" ");
    let played = Instant::now();
    let before = cpu_ms(pid);
    let out_before = *bytes.lock().unwrap();
    std::thread::sleep(Duration::from_secs(2));
    let playing = cpu_ms(pid) - before;
    let playing_bytes = *bytes.lock().unwrap() - out_before;
    // The footer reads "▶ t = 2.0 s ×1": model time at speed 1 keeps up with the wall
    // clock (frames are scheduled from the previous deadline, and t advances by the wall
    // time that passed), to within a frame and the rounding to 0.1 s.
    let shown = model_time(&parser.lock().unwrap().screen().contents());
    let wall = played.elapsed().as_secs_f64();
    send(b" ");
    std::thread::sleep(Duration::from_millis(300));
    let before = cpu_ms(pid);
    std::thread::sleep(Duration::from_secs(2));
    let paused = cpu_ms(pid) - before;

    send(b"q");
    let start = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > DEADLINE {
            let _ = child.kill();
            panic!("the tutor did not quit");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let _ = std::fs::remove_dir_all(&data);

    eprintln!(
        "idle 5 s: {idle:.0} ms CPU, {idle_bytes} bytes out; playing 2 s: {playing:.0} ms CPU, \
         {playing_bytes} bytes out, t = {shown:?} s after {wall:.2} s; paused 2 s: {paused:.0} ms CPU"
    );
    let shown = shown.expect("the footer shows the model time while playing");
    assert!(
        (shown - wall).abs() <= 0.25,
        "after {wall:.2} s of play the footer shows t = {shown} s"
    );
    assert!(idle <= 10.0, "5 s idle used {idle} ms of CPU");
    assert_eq!(idle_bytes, 0, "an idle tutor wrote to the terminal");
    assert!(playing_bytes > 0, "the animation drew nothing");
    assert!(paused <= 10.0, "2 s paused used {paused} ms of CPU");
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
        let pty = native_pty_system()
            .openpty(PtySize {
                rows: 24,
                cols: 80,
                pixel_width: 0,
                pixel_height: 0,
            })
            .unwrap();
        let data = std::env::temp_dir().join(format!("resonance-exam-{}", std::process::id()));
        std::fs::create_dir_all(&data).unwrap();
        let mut cmd = CommandBuilder::new(env!("CARGO_BIN_EXE_resonance"));
        cmd.args(args);
        cmd.env("TERM", "xterm-256color");
        cmd.env("XDG_DATA_HOME", &data);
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
/// is marked the tutor is idle again and uses no CPU.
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
    let first = exam_clock(&t.text()).expect("a clock in the title bar");
    std::thread::sleep(Duration::from_millis(2500));
    let later = exam_clock(&t.text()).expect("the clock still shown");
    assert_ne!(first, later, "the clock did not move with no key pressed");
    let secs = |c: &str| {
        let (m, s) = c.split_once(':').unwrap();
        m.parse::<u64>().unwrap() * 60 + s.parse::<u64>().unwrap()
    };
    let moved = secs(&first) - secs(&later);
    assert!((2..=3).contains(&moved), "{first} then {later} after 2.5 s");

    // Hand the round in (Ctrl-N past the last question): the mark sheet, then idle.
    t.send(b"\x0e");
    t.send(b"\x0e");
    t.wait_for("Exam round marked");
    std::thread::sleep(Duration::from_millis(300));
    let before = cpu_ms(pid);
    let out_before = *t.bytes.lock().unwrap();
    std::thread::sleep(IDLE);
    let idle = cpu_ms(pid) - before;
    let idle_bytes = *t.bytes.lock().unwrap() - out_before;
    eprintln!("after the round: idle 5 s used {idle:.0} ms CPU, {idle_bytes} bytes out");
    assert!(
        idle <= 10.0,
        "5 s idle after the round used {idle} ms of CPU"
    );
    assert_eq!(
        idle_bytes, 0,
        "the tutor kept drawing after the round was marked"
    );
    t.send(b"\x03");
}

/// A sweep draws while it runs; stopped with w, or at its end, it costs nothing.
#[test]
fn a_sweep_draws_while_it_runs_and_costs_nothing_once_stopped() {
    let mut t = Pty::start(&["--lesson", "3"]);
    t.wait_for("3/14");
    let pid = t.child.process_id().unwrap();
    let quiet = |t: &Pty, what: &str| {
        std::thread::sleep(Duration::from_millis(300));
        let before = cpu_ms(pid);
        let out_before = *t.bytes.lock().unwrap();
        std::thread::sleep(Duration::from_secs(2));
        let cpu = cpu_ms(pid) - before;
        let bytes = *t.bytes.lock().unwrap() - out_before;
        eprintln!("{what}: 2 s used {cpu:.0} ms CPU, {bytes} bytes out");
        assert!(cpu <= 10.0, "{what}: 2 s used {cpu} ms of CPU");
        assert_eq!(bytes, 0, "{what}: the tutor kept drawing");
    };
    t.send(b"w");
    t.wait_for("sweep ω =");
    let out_before = *t.bytes.lock().unwrap();
    std::thread::sleep(Duration::from_secs(1));
    assert!(
        *t.bytes.lock().unwrap() > out_before,
        "a running sweep drew nothing"
    );
    t.send(b"w");
    t.wait_for("sweep stopped at");
    quiet(&t, "stopped with w");
    // The fastest rate (three W from 0.1 s⁻²: 0.2, 0.5, 1) at ×16: over in a moment.
    t.send(b"WWW++++w");
    t.wait_for("sweep ω =");
    let start = Instant::now();
    while t.text().contains("▶ sweep ω") {
        assert!(start.elapsed() < DEADLINE, "the sweep never ended");
        std::thread::sleep(Duration::from_millis(20));
    }
    quiet(&t, "at its end");
    t.send(b"\x03");
}
