//! The lesson files: the built-in set loads and reads correctly in every regime, and a
//! teacher's malformed file is refused at start with its file and line.

use resonance::lessons;
use resonance::model::{Analysis, Curves, Params, SETUPS};
use std::process::Command;

#[test]
fn the_ten_stages_load_in_order() {
    let ls = lessons::builtin().unwrap();
    let titles: Vec<&str> = ls.iter().map(|l| l.title.as_str()).collect();
    assert_eq!(titles.len(), 10, "{titles:?}");
    for (i, word) in [
        "Resonance",
        "Modelling",
        "linear operator",
        "exponential response",
        "Amplitude and phase",
        "resonant frequency",
        "complementary",
        "Initial conditions",
        "steady state",
        "Summary",
    ]
    .iter()
    .enumerate()
    {
        assert!(titles[i].contains(word), "lesson {}: {}", i + 1, titles[i]);
    }
    assert!(
        ls.iter().all(|l| l.try_this.is_some()),
        "every stage ends with a prompt"
    );
}

fn regimes() -> Vec<Params> {
    let w = Params::airplane_w();
    let mut v: Vec<Params> = SETUPS.iter().map(|s| s.params).collect();
    v.extend([
        Params { omega: 4.0, ..w },
        Params { omega: 0.0, ..w },
        Params {
            stiffness: 0.0,
            omega: 2.0,
            ..w
        },
        Params {
            stiffness: 0.0,
            damping: 0.0,
            omega: 0.0,
            ..w
        },
        Params {
            force: -1800.0,
            x0: 0.2,
            v0: -1.0,
            ..w
        },
        Params {
            damping: 0.0,
            omega: 2.0,
            ..w
        },
    ]);
    v
}

#[test]
fn every_lesson_reads_cleanly_in_every_regime() {
    let ls = lessons::builtin().unwrap();
    for params in regimes() {
        let a = Analysis::new(&params);
        let c = Curves::new(&a);
        for l in &ls {
            let text = l.paragraphs(&a, &c).join("\n") + &l.try_this(&a, &c).unwrap_or_default();
            assert!(!text.trim().is_empty());
            for bad in ["NaN", "undefined", "inf ", "{", "}"] {
                assert!(
                    !text.contains(bad),
                    "{} under {params:?} shows {bad:?}:\n{text}",
                    l.file
                );
            }
        }
    }
}

#[test]
fn live_values_reach_the_text() {
    let ls = lessons::builtin().unwrap();
    let a = Analysis::new(&Params::airplane_w());
    let c = Curves::new(&a);
    let six = ls[5].paragraphs(&a, &c).join(" ");
    assert!(six.contains("2.646"), "{six}");
    let heavy = Analysis::new(&SETUPS[4].params);
    let hc = Curves::new(&heavy);
    let six_heavy = ls[5].paragraphs(&heavy, &hc).join(" ");
    assert!(!six_heavy.contains("peaks at ω_r"), "{six_heavy}");
}

fn bad_dir(name: &str, body: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("resonance-lessons-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("01-good.toml"),
        "title = \"Good\"\n[[paragraphs]]\ntext = \"ok {omega0}\"\n",
    )
    .unwrap();
    std::fs::write(dir.join(format!("02-{name}.toml")), body).unwrap();
    dir
}

#[test]
fn a_malformed_teacher_file_is_refused_with_file_and_line() {
    let cases = [
        (
            "placeholder",
            "title = \"T\"\n[[paragraphs]]\ntext = \"\"\"\nfine\nω = {omgea}\n\"\"\"\n",
            5,
            "unknown placeholder {omgea}",
        ),
        (
            "condition",
            "title = \"T\"\n\n[[paragraphs]]\nwhen = \"sunny\"\ntext = \"x\"\n",
            4,
            "unknown condition",
        ),
        (
            "figure",
            "title = \"T\"\nfigures = [\"pie\"]\n[[paragraphs]]\ntext = \"x\"\n",
            2,
            "unknown figure",
        ),
        (
            "syntax",
            "title = \"T\"\n[[paragraphs]\ntext = \"x\"\n",
            2,
            "",
        ),
    ];
    for (name, body, line, needle) in cases {
        let dir = bad_dir(name, body);
        let out = Command::new(env!("CARGO_BIN_EXE_resonance"))
            .arg("--lessons")
            .arg(&dir)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{name}: {err}");
        assert!(out.stdout.is_empty(), "nothing drawn for {name}");
        let file = format!("02-{name}.toml:{line}:");
        assert!(err.contains(&file), "{name}: {err}");
        assert!(err.contains(needle), "{name}: {err}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}

#[test]
fn lesson_number_out_of_range_is_refused() {
    let out = Command::new(env!("CARGO_BIN_EXE_resonance"))
        .args(["--lesson", "11"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--lesson"));
    let out = Command::new(env!("CARGO_BIN_EXE_resonance"))
        .args(["--lesson", "0"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

fn os(args: &[&str]) -> Vec<std::ffi::OsString> {
    args.iter().map(|a| a.into()).collect()
}

/// Runs `resonance args…`, failing (not hanging) if it has not ended within 10 s.
fn run_bounded(args: &[std::ffi::OsString]) -> std::process::Output {
    use std::time::{Duration, Instant};
    let mut child = Command::new(env!("CARGO_BIN_EXE_resonance"))
        .args(args)
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > Duration::from_secs(10) {
            let _ = child.kill();
            panic!("resonance {args:?} did not end within 10 s");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output().unwrap()
}

#[cfg(unix)]
#[test]
fn a_fifo_in_the_lesson_folder_is_refused_by_name_without_blocking() {
    let dir = bad_dir("fifo", "");
    let fifo = dir.join("02-fifo.toml");
    std::fs::remove_file(&fifo).unwrap();
    let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o644) }, 0);
    for sub in ["lessons", "lesson"] {
        let mut args = os(&[sub]);
        if sub == "lesson" {
            args.extend(os(&["1", "--print"]));
        }
        args.extend(os(&["--lessons"]));
        args.push(dir.clone().into());
        let out = run_bounded(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{err}");
        assert!(
            err.contains("02-fifo.toml") && err.contains("FIFO"),
            "{err}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn escape_sequences_in_a_lesson_file_never_reach_the_terminal() {
    // OSC 52 (set the clipboard), a window title, a colour, a C1 CSI and BEL.
    let body = r#"title = "Clip\u001b]52;c;aGVsbG8=\u0007board"
try_this = "Try \u001b]0;owned\u0007 this"
[[paragraphs]]
text = "red \u001b[31m text \u009b2J and a bell \u0007."
"#;
    let dir = bad_dir("escapes", body);
    for mut args in [
        os(&["lessons", "--lessons"]),
        os(&["lesson", "2", "--print", "--lessons"]),
    ] {
        args.push(dir.clone().into());
        let out = run_bounded(&args);
        assert!(out.status.success(), "{args:?}: {out:?}");
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(
            !text
                .chars()
                .any(|c| c.is_control() && c != '\n' && c != '\t'),
            "{args:?}: a control character reached stdout: {text:?}"
        );
        // Shown, not hidden: the reader sees that the file had something odd in it.
        assert!(text.contains("Clip^[]52;c;aGVsbG8=^Gboard"), "{text}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_word_of_a_megabyte_is_refused_with_its_line() {
    let word = "w".repeat(1 << 20);
    let src = format!("title = \"T\"\n[[paragraphs]]\ntext = \"\"\"\nfine\n{word}\n\"\"\"\n");
    let e = lessons::parse("big.toml", &src).unwrap_err();
    assert_eq!(e.line, Some(5), "{e}");
    assert!(e.message.contains("1048576 characters"), "{e}");
    let title = format!("title = \"{word}\"\n[[paragraphs]]\ntext = \"x\"\n");
    assert_eq!(lessons::parse("t.toml", &title).unwrap_err().line, Some(1));
}

/// CPU time used by the calling thread.
#[cfg(unix)]
fn thread_cpu_time() -> std::time::Duration {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    assert_eq!(
        unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) },
        0
    );
    std::time::Duration::new(t.tv_sec as u64, t.tv_nsec as u32)
}

#[cfg(unix)]
#[test]
fn a_hundred_thousand_paragraphs_load_in_linear_time() {
    let mut src = String::from("title = \"Long\"\n");
    for i in 0..100_000 {
        src.push_str(&format!(
            "[[paragraphs]]\ntext = \"paragraph {i}: ω0 = {{omega0}}\"\n"
        ));
    }
    // The last one is wrong, so its line number is checked too.
    src.push_str("[[paragraphs]]\ntext = \"{omgea}\"\n");
    // A behaviour bound with a wide margin: quadratic loading took over a minute. The
    // time is this thread's CPU time, so other work on a busy machine does not count.
    let start = thread_cpu_time();
    let e = lessons::parse("long.toml", &src).unwrap_err();
    let took = thread_cpu_time() - start;
    assert_eq!(e.line, Some(1 + 2 * 100_000 + 2), "{e}");
    eprintln!("100k paragraphs: {took:?} of CPU");
    assert!(took < std::time::Duration::from_secs(1), "took {took:?}");
    src.truncate(src.len() - "[[paragraphs]]\ntext = \"{omgea}\"\n".len());
    let lesson = lessons::parse("long.toml", &src).unwrap();
    assert_eq!(lesson.blocks.len(), 100_000);
}

#[test]
fn text_that_is_not_utf8_is_refused_with_its_line() {
    let dir = bad_dir("latin1", "");
    std::fs::write(
        dir.join("02-latin1.toml"),
        b"title = \"T\"\n[[paragraphs]]\ntext = \"caf\xe9\"\n",
    )
    .unwrap();
    let mut args = os(&["lessons", "--lessons"]);
    args.push(dir.clone().into());
    let out = run_bounded(&args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("02-latin1.toml:3:") && err.contains("UTF-8"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Units as a reader sees them after a number, written out here independently of the
/// wrapping code's own list.
const UNIT_WORDS: &[&str] = &[
    "kg", "kg/s", "N", "N/m", "m", "m/s", "m/s²", "s", "s⁻¹", "s⁻²", "s⁻³", "rad", "rad/s", "Hz",
    "°", "m/s^2", "s^-1", "s^-2", "s^-3", "deg",
];

/// The places in `lines` where a number ends one line and its unit starts the next.
fn split_units(lines: &[String]) -> Vec<String> {
    lines
        .windows(2)
        .filter(|pair| {
            let end = pair[0].split_whitespace().last().unwrap_or("");
            let start = pair[1].split_whitespace().next().unwrap_or("");
            let unit = start.trim_end_matches([',', '.', ';', ':', ')']);
            end.trim_end_matches(')')
                .ends_with(|c: char| c.is_ascii_digit())
                && UNIT_WORDS.contains(&unit)
        })
        .map(|pair| format!("{:?} / {:?}", pair[0], pair[1]))
        .collect()
}

/// No line break between a number and its unit, in any lesson, at any width from 40 to
/// 200 columns, on the screen and in `lesson N --print` (Unicode and ASCII), for the
/// Airplane W wing and the undamped one (whose numbers carry signs).
#[test]
fn numbers_keep_their_units_at_every_width() {
    use resonance::plain::Layout;
    use resonance::tui::{Action, App, Look, update};
    let ls = lessons::builtin().unwrap();
    let wings = [Params::airplane_w(), SETUPS[3].params];
    let mut checked = 0;
    for params in wings {
        let a = Analysis::new(&params);
        let c = Curves::new(&a);
        for index in 0..ls.len() {
            let mut app = App::new(ls.clone(), params, index, Look::default());
            update(&mut app, Action::Resize(120, 40));
            for width in 40..=200usize {
                let pane = u16::try_from(width + 2).unwrap();
                let screen: Vec<String> = resonance::tui::view::text_lines(&app, pane)
                    .into_iter()
                    .map(|(l, _)| l)
                    .collect();
                let bad = split_units(&screen);
                assert!(
                    bad.is_empty(),
                    "screen, lesson {}, {width} columns: {bad:?}",
                    index + 1
                );
                for ascii in [false, true] {
                    if ascii && width % 7 != 0 {
                        continue;
                    }
                    let text =
                        resonance::plain::lesson(&ls, index, &a, &c, Layout { width, ascii })
                            .unwrap();
                    let lines: Vec<String> = text.lines().map(str::to_string).collect();
                    let bad = split_units(&lines);
                    assert!(
                        bad.is_empty(),
                        "--print, lesson {}, {width} columns, ascii {ascii}: {bad:?}",
                        index + 1
                    );
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 3000, "{checked}");
}
