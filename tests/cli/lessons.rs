//! The lesson files: the built-in set loads and reads correctly in every regime, and a
//! teacher's malformed file is refused at start with its file and line.

use resonance::lessons;
use resonance::model::{Analysis, Curves, Params, SETUPS};
use std::process::Command;

#[test]
fn the_fourteen_stages_load_in_order() {
    let ls = lessons::builtin().unwrap();
    let titles: Vec<&str> = ls.iter().map(|l| l.title.as_str()).collect();
    assert_eq!(titles.len(), 14, "{titles:?}");
    for (i, word) in [
        "Resonance",
        "Modelling",
        "linear operator",
        "exponential response",
        "trial function",
        "Amplitude and phase",
        "resonant frequency",
        "complementary",
        "Initial conditions",
        "general solution",
        "first-order system",
        "steady state",
        "Energy and power",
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

/// Every lesson in every regime of the audit (`model::regimes`): no broken value, and the
/// trial function's and the first-order system's lessons never print a value as "none"
/// (each paragraph that needs one is kept to the wings that have it). Their figures are
/// audited with the others (tests/tui/figure_labels.rs, tests/cli/plain_text.rs).
#[test]
fn every_lesson_reads_cleanly_in_every_audit_regime() {
    let ls = lessons::builtin().unwrap();
    for (name, params) in resonance::model::regimes::audit() {
        let a = Analysis::new(&params);
        let c = Curves::new(&a);
        for l in &ls {
            let mut text =
                l.paragraphs(&a, &c).join("\n") + &l.try_this(&a, &c).unwrap_or_default();
            // A checkpoint is asked only of the wings its `when` names.
            if let Some(cp) = l
                .checkpoint
                .as_ref()
                .filter(|cp| cp.not_for(&a, &c).is_none())
            {
                text.push_str(&cp.question.render(&a, &c));
            }
            for bad in ["NaN", "undefined", "inf ", "{", "}"] {
                assert!(
                    !text.contains(bad),
                    "{} in {name} shows {bad:?}:\n{text}",
                    l.file
                );
            }
            if matches!(l.id.as_str(), "trial-function" | "first-order-system") {
                let none = text
                    .split_whitespace()
                    .any(|w| w.trim_matches(|c: char| !c.is_alphanumeric()) == "none");
                assert!(!none, "{} in {name} prints none:\n{text}", l.file);
            }
        }
    }
}

#[test]
fn live_values_reach_the_text() {
    let ls = lessons::builtin().unwrap();
    let a = Analysis::new(&Params::airplane_w());
    let c = Curves::new(&a);
    let seven = ls[6].paragraphs(&a, &c).join(" ");
    assert!(seven.contains("2.646"), "{seven}");
    let heavy = Analysis::new(&SETUPS[4].params);
    let hc = Curves::new(&heavy);
    let seven_heavy = ls[6].paragraphs(&heavy, &hc).join(" ");
    assert!(!seven_heavy.contains("peaks at ω_r"), "{seven_heavy}");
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
        .args(["--lesson", "15"])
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

/// Runs `resonance args…`, failing (not hanging) if it has not ended within 30 s.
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
        if start.elapsed() > Duration::from_secs(30) {
            let _ = child.kill();
            panic!("resonance {args:?} did not end within 30 s");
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
    // OSC 52 (set the clipboard), a window title, a colour, a C1 CSI, BEL, and the
    // bidirectional override and isolate that make text read backwards.
    let body = r#"title = "Clip\u001b]52;c;aGVsbG8=\u0007board \u202etxt.exe"
try_this = "Try \u001b]0;owned\u0007 this \u2067x\u2069"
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
        assert!(
            !text.chars().any(resonance::text::is_bidi_control),
            "{args:?}: a bidirectional control reached stdout: {text:?}"
        );
        // Shown, not hidden: the reader sees that the file had something odd in it.
        assert!(
            text.contains("Clip^[]52;c;aGVsbG8=^Gboard <U+202E>txt.exe"),
            "{text}"
        );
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

/// A lesson of `n` paragraphs, the last of them with an unknown placeholder when `bad`.
fn long_lesson(n: usize, bad: bool) -> String {
    let mut src = String::from("title = \"Long\"\n");
    for i in 0..n {
        src.push_str(&format!(
            "[[paragraphs]]\ntext = \"paragraph {i}: ω0 = {{omega0}}\"\n"
        ));
    }
    if bad {
        src.push_str("[[paragraphs]]\ntext = \"{omgea}\"\n");
    }
    src
}

/// This thread's CPU time for `f`, the least of `tries` runs (other work on a busy
/// machine only ever adds to a run).
#[cfg(unix)]
fn cpu_for(tries: usize, mut f: impl FnMut()) -> std::time::Duration {
    (0..tries)
        .map(|_| {
            let start = thread_cpu_time();
            f();
            thread_cpu_time() - start
        })
        .min()
        .unwrap()
}

#[cfg(unix)]
#[test]
fn a_hundred_thousand_paragraphs_load_in_linear_time() {
    // Ten times the paragraphs cost about ten times the work: a ratio measured in this
    // run, whatever the machine's speed (quadratic loading, as once, costs a hundred).
    let small = long_lesson(10_000, true);
    let large = long_lesson(100_000, true);
    let ten = cpu_for(3, || {
        let e = lessons::parse("long.toml", &small).unwrap_err();
        assert_eq!(e.line, Some(1 + 2 * 10_000 + 2), "{e}");
    });
    let hundred = cpu_for(2, || {
        // The last one is wrong, so its line number is checked too.
        let e = lessons::parse("long.toml", &large).unwrap_err();
        assert_eq!(e.line, Some(1 + 2 * 100_000 + 2), "{e}");
    });
    let ratio = hundred.as_secs_f64() / ten.as_secs_f64().max(1e-9);
    eprintln!("10k paragraphs: {ten:?} of CPU; 100k: {hundred:?}; ratio {ratio:.1}");
    assert!(
        ratio < 20.0,
        "ten times the paragraphs cost {ratio:.1} times the work ({ten:?}, then {hundred:?})"
    );
    let lesson = lessons::parse("long.toml", &long_lesson(100_000, false)).unwrap();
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

mod checkpoints {
    use resonance::lessons::checkpoint::{Ask, Checkpoint, Idea, Right, letter};
    use resonance::lessons::{self, Lesson};
    use resonance::model::{Analysis, Curves, Params};

    fn builtin() -> Vec<Lesson> {
        lessons::builtin().unwrap()
    }

    fn checkpoint(n: usize) -> (Lesson, Checkpoint) {
        let l = builtin().swap_remove(n - 1);
        let c = l.checkpoint.clone().unwrap();
        (l, c)
    }

    fn w() -> Analysis {
        Analysis::new(&Params::airplane_w())
    }

    /// Whether answering `key` to `cp` for the wing `a` is marked right.
    fn is_right(cp: &Checkpoint, key: &str, a: &Analysis) -> bool {
        resonance::practice::marking::checkpoint::mark(cp, key, a)
            .unwrap()
            .right
    }

    /// The misconception answering `key` to `cp` for the wing `a` reveals, by its id.
    fn idea_of(cp: &Checkpoint, key: &str, a: &Analysis) -> Option<&'static str> {
        resonance::practice::marking::checkpoint::mark(cp, key, a)
            .unwrap()
            .idea
            .map(Idea::id)
    }

    /// The choices right for the wing `a`, by the lesson's own marking.
    fn marked_right(cp: &Checkpoint, a: &Analysis) -> Vec<bool> {
        let (after, c) = cp.after(a);
        cp.right_choices(a, &after, &c)
    }

    /// A class that learns "it is always a)" learns nothing from the checkpoints: the
    /// right choice stands at different letters, none holding it in more than half of
    /// the lessons.
    #[test]
    fn the_right_choice_is_not_always_the_same_letter() {
        let mut at = [0usize; 4];
        for l in builtin() {
            let cp = l.checkpoint.clone().unwrap();
            if let Ask::Choices(_) = &cp.ask {
                let i = marked_right(&cp, &w()).iter().position(|&r| r).unwrap();
                at[i] += 1;
            }
        }
        let asked: usize = at.iter().sum();
        assert!(at.iter().filter(|&&n| n > 0).count() >= 3, "{at:?}");
        assert!(at.iter().all(|&n| 2 * n <= asked), "{at:?}");
    }

    #[test]
    fn every_lesson_has_a_checkpoint_tagged_from_the_documented_list() {
        let guide = include_str!("../../lessons/README.md");
        for l in builtin() {
            let cp = l
                .checkpoint
                .as_ref()
                .unwrap_or_else(|| panic!("{} has none", l.file));
            if let Ask::Choices(choices) = &cp.ask {
                assert!((2..=4).contains(&choices.len()), "{}", l.file);
                for c in choices {
                    // Every built-in choice is right where what it claims happens, so the
                    // marking follows the wing; and each says what it reveals when wrong.
                    assert!(
                        matches!(c.right, Right::Claim(_)),
                        "{}: a fixed answer",
                        l.file
                    );
                    let idea = c.idea.unwrap();
                    assert!(
                        guide.contains(&format!("| `{}` |", idea.id())),
                        "{}: {} is not in the documented list",
                        l.file,
                        idea.id()
                    );
                    assert_eq!(Idea::from_id(idea.id()), Some(idea));
                }
            }
            assert!(cp.changed(&w()).is_ok(), "{}", l.file);
            let a = w();
            assert_eq!(cp.not_for(&a, &Curves::new(&a)), None, "{}", l.file);
        }
        // Every documented id is one the loader accepts.
        for id in Idea::all().map(Idea::id) {
            assert!(guide.contains(&format!("`{id}`")), "{id} undocumented");
        }
    }

    #[test]
    fn every_misconception_is_practices_or_explained_and_tied_to_a_topic() {
        use resonance::practice::Misconception;
        let practice: Vec<&str> = Misconception::ALL.iter().map(|m| m.id()).collect();
        assert_eq!(
            resonance::lessons::checkpoint::PRACTICE_IDS.to_vec(),
            practice
        );
        for idea in Idea::all() {
            let said = resonance::practice::marking::checkpoint::explanation(idea);
            assert!(said.len() > 20, "{}: {said:?}", idea.id());
            assert!(
                resonance::practice::marking::checkpoint::topic(idea).is_some(),
                "{}",
                idea.id()
            );
        }
    }

    /// The drive's average power over one period at `omega`, by summing F·x_p' (no
    /// closed form).
    fn average_power(params: &Params, omega: f64) -> f64 {
        let params = Params { omega, ..*params };
        let a = Analysis::new(&params);
        let period = 2.0 * std::f64::consts::PI / omega;
        let n = 64;
        let dt = period / n as f64;
        (0..n)
            .map(|i| {
                let t = (i as f64 + 0.5) * dt;
                let (_, v) = a.particular_at(t);
                params.force * (omega * t).cos() * v
            })
            .sum::<f64>()
            / n as f64
    }

    /// Where a function of ω is largest, by a scan of 0 < ω ≤ top and a finer one
    /// around the best point: 0 when it only falls.
    fn argmax(f: &dyn Fn(f64) -> f64, top: f64) -> f64 {
        let n = 400;
        let grid = |lo: f64, hi: f64| -> (f64, f64) {
            (0..=n)
                .map(|i| lo + (hi - lo) * f64::from(i) / f64::from(n))
                .filter(|&w| w > 0.0)
                .map(|w| (w, f(w)))
                .max_by(|x, y| x.1.total_cmp(&y.1))
                .unwrap()
        };
        let (mut best, _) = grid(0.0, top);
        let mut step = top / f64::from(n);
        for _ in 0..4 {
            best = grid((best - step).max(0.0), best + step).0;
            step /= f64::from(n) / 2.0;
        }
        if best <= 2.0 * top / f64::from(n).powi(3) {
            0.0
        } else {
            best
        }
    }

    /// x'' by a central difference of X' (the tutor's X(t), checked against the equation
    /// by this test's own arithmetic).
    fn solves(a: &Analysis) -> bool {
        let pr = &a.params;
        let scale_t = 1.0 / pr.omega.max(a.omega0).max(a.p).max(1e-3);
        let h = 1e-5 * scale_t;
        let mut worst: f64 = 0.0;
        let mut size = pr.force.abs();
        for i in 1..8 {
            let t = scale_t * f64::from(i);
            let (x, v) = a.at(t);
            let acc = (a.at(t + h).1 - a.at(t - h).1) / (2.0 * h);
            let terms = [pr.mass * acc, pr.damping * v, pr.stiffness * x];
            size = terms.iter().fold(size, |s, x| s.max(x.abs()));
            worst = worst.max((terms.iter().sum::<f64>() - pr.force * (pr.omega * t).cos()).abs());
        }
        worst <= 1e-5 * size
    }

    /// What a checkpoint's answer is in a regime, found without the lesson's claims: the
    /// index of the choice that says what happens, or the number to type.
    enum Judged {
        Choice(usize),
        Number(f64),
    }

    /// The answer to lesson `n`'s checkpoint for the wing `a` (the change making `b`),
    /// each by a method of its own: roots read off the characteristic equation, scans of
    /// A(ω) and of the average of F·x', bisection on the damping case, X(t) sampled and
    /// differentiated.
    fn judge(n: usize, a: &Analysis, b: &Analysis) -> Judged {
        use std::f64::consts::TAU;
        let (p0, p1) = (&a.params, &b.params);
        // r1 + r2 = −2p and r1·r2 = ω0², read off the roots of each wing.
        let coeffs = |x: &Analysis| {
            let [r1, r2] = x.roots.exact;
            (-(r1 + r2).re, (r1 * r2).re)
        };
        let ratio = |new: f64, old: f64| {
            if old == 0.0 && new.abs() < 1e-12 {
                1.0
            } else {
                new / old
            }
        };
        match n {
            1 => {
                let r = ratio(coeffs(b).1.sqrt(), coeffs(a).1.sqrt());
                Judged::Choice(if (r - 4.0).abs() < 1e-6 {
                    0
                } else if (r - 2.0).abs() < 1e-6 {
                    1
                } else {
                    2
                })
            }
            2 => {
                let ((tp0, w0), (tp1, w1)) = (coeffs(a), coeffs(b));
                let half = |new: f64, old: f64| (ratio(new, old) - 0.5).abs() < 1e-6;
                let same = |new: f64, old: f64| (ratio(new, old) - 1.0).abs() < 1e-6;
                Judged::Choice(
                    match (half(tp1, tp0), half(w1, w0), same(tp1, tp0), same(w1, w0)) {
                        (_, _, true, true) => 0,
                        (true, _, _, true) => 1,
                        (true, true, _, _) => 2,
                        _ => 3,
                    },
                )
            }
            3 => Judged::Choice(if solves(b) { 0 } else { 1 }),
            4 => {
                // p(iω) = (k − mω²)/m + i·bω/m, from the parameters.
                let im = p1.damping * p1.omega / p1.mass;
                Judged::Choice(if im > 0.0 { 1 } else { 0 })
            }
            5 => {
                // Whether the plain trial cos ωt, sin ωt is already in the CF: m·x'' +
                // b·x' + k·x by central differences, for each.
                let w = p1.omega;
                let lhs = |x: &dyn Fn(f64) -> f64, t: f64| {
                    let h = 1e-4 / w.max(1e-3);
                    let (x0, xp, xm) = (x(t), x(t + h), x(t - h));
                    p1.mass * (xp - 2.0 * x0 + xm) / (h * h)
                        + p1.damping * (xp - xm) / (2.0 * h)
                        + p1.stiffness * x0
                };
                let cos = |t: f64| (w * t).cos();
                let sin = |t: f64| (w * t).sin();
                let in_cf = [0.3, 1.1, 2.0]
                    .iter()
                    .all(|&t| lhs(&cos, t).abs() + lhs(&sin, t).abs() < 1e-4 * p1.stiffness);
                Judged::Choice(if in_cf { 2 } else { 0 })
            }
            6 => {
                let re = p1.stiffness - p1.mass * p1.omega * p1.omega;
                let lag = (p1.damping * p1.omega).atan2(re).to_degrees();
                Judged::Choice(if re > 0.0 {
                    2
                } else if lag > 90.0 && lag < 180.0 {
                    3
                } else {
                    0
                })
            }
            7 => {
                // Where the response to a drive peaks, by a scan of 1/|k − mω² + ibω|
                // (the wing's, whatever F0): 0 when it only falls from ω = 0.
                let peak = |x: &Analysis| {
                    let pr = x.params;
                    let gain =
                        |w: f64| 1.0 / (pr.stiffness - pr.mass * w * w).hypot(pr.damping * w);
                    argmax(&gain, 2.0 * x.omega0)
                };
                let (before, now) = (peak(a), peak(b));
                Judged::Choice(if now == 0.0 {
                    3
                } else if (now - b.omega0).abs() < 1e-6 * b.omega0 {
                    0
                } else if now < before {
                    1
                } else {
                    2
                })
            }
            8 => {
                // Where the roots stop being complex, by bisection on b.
                let complex = |damping: f64| {
                    Analysis::new(&Params { damping, ..*p0 }).roots.exact[0]
                        .im
                        .abs()
                        > 0.0
                };
                let (mut lo, mut hi) = (0.0, 1.0);
                while complex(hi) {
                    hi *= 2.0;
                }
                for _ in 0..200 {
                    let mid = 0.5 * (lo + hi);
                    if complex(mid) { lo = mid } else { hi = mid }
                }
                Judged::Number(hi)
            }
            9 => {
                let period = TAU / p1.omega.max(b.omega0).max(1e-3);
                let nothing = (0..40).all(|i| {
                    let t = period * f64::from(i) / 7.0;
                    let (x, xp) = (b.x(t), b.particular_at(t).0);
                    (x - xp).abs() <= 1e-9 * xp.abs().max(b.amplitude().unwrap_or(0.0))
                });
                Judged::Choice(if nothing { 2 } else { 1 })
            }
            10 => {
                let same = (0..20).all(|i| {
                    let t = 0.37 * f64::from(i);
                    a.particular_at(t) == b.particular_at(t)
                });
                Judged::Choice(if same { 1 } else { 0 })
            }
            11 => {
                // Euler's method by hand, x += h·v, v += h·(−k·x − b·v)/m, with the
                // tutor's step; its energy after a hundred steps against the start's.
                let h = Curves::new(b).euler(b).h;
                let energy = |x: f64, v: f64| p1.mass * v * v + p1.stiffness * x * x;
                let (mut x, mut v) = (p1.x0, p1.v0);
                let e0 = energy(x, v);
                for _ in 0..100 {
                    let acc = (-p1.stiffness * x - p1.damping * v) / p1.mass;
                    (x, v) = (x + h * v, v + h * acc);
                }
                let e = energy(x, v);
                Judged::Choice(if (e / e0 - 1.0).abs() < 1e-9 {
                    0
                } else if e < e0 {
                    1
                } else {
                    2
                })
            }
            12 => {
                // Long after the start, what is left of X next to x_p.
                let [r1, r2] = b.roots.exact;
                let slowest = r1.re.abs().min(r2.re.abs());
                let late = 40.0 / slowest;
                let amp = b.amplitude().unwrap();
                let gone = (0..20).all(|i| {
                    let t = late + 0.1 * f64::from(i);
                    (b.x(t) - b.particular_at(t).0).abs() < 0.01 * amp
                });
                Judged::Choice(if amp == 0.0 {
                    3
                } else if gone {
                    2
                } else {
                    0
                })
            }
            13 => {
                let best = argmax(&|w| average_power(p1, w), 3.0 * b.omega0);
                let omega_r = b.resonance.omega_r().unwrap();
                Judged::Choice(if (best - b.omega0).abs() < 1e-4 * b.omega0 {
                    2
                } else if (best - omega_r).abs() < 1e-4 * omega_r {
                    0
                } else {
                    1
                })
            }
            14 => {
                // The swing's size over successive periods grows in equal steps.
                let period = TAU / b.omega0;
                let swing = |k: f64| {
                    (0..200)
                        .map(|i| {
                            b.particular_at(k * period + f64::from(i) * period / 200.0)
                                .0
                                .abs()
                        })
                        .fold(0.0, f64::max)
                };
                let (s1, s2, s3) = (swing(1.0), swing(2.0), swing(3.0));
                let linear = s2 > s1 && ((s3 - s2) - (s2 - s1)).abs() < 0.01 * (s2 - s1);
                Judged::Choice(if linear { 1 } else { 2 })
            }
            _ => panic!("no judge for lesson {n}"),
        }
    }

    /// The numbers written in a text (digits not glued to a name, as the 0 of ω0 is).
    fn numbers(text: &str) -> Vec<String> {
        let chars: Vec<char> = text.chars().collect();
        let mut out = Vec::new();
        let mut i = 0;
        while i < chars.len() {
            let starts = chars[i].is_ascii_digit() && (i == 0 || !chars[i - 1].is_alphanumeric());
            if !starts {
                i += 1;
                continue;
            }
            let mut j = i;
            while j < chars.len()
                && (chars[j].is_ascii_digit()
                    || chars[j] == '.'
                    || chars[j] == 'e'
                    || (j > i && chars[j] == '-' && chars[j - 1] == 'e'))
            {
                j += 1;
            }
            out.push(
                chars[i..j]
                    .iter()
                    .collect::<String>()
                    .trim_end_matches('.')
                    .to_string(),
            );
            i = j;
        }
        out
    }

    /// Every checkpoint in every regime of `model::regimes::audit()`: where it is asked,
    /// it reads without a missing value, its "Try this" asks the same prediction with
    /// the same numbers, exactly one choice is marked right, and it is the one an
    /// independent judge finds (or the typed number it finds is marked right); where it
    /// is not asked, it says in words what wing it needs.
    #[test]
    fn every_checkpoint_is_right_in_every_regime() {
        let ls = builtin();
        let mut asked = vec![0usize; ls.len()];
        for (name, params) in resonance::model::regimes::audit() {
            let a = Analysis::new(&params);
            let c = Curves::new(&a);
            for (i, l) in ls.iter().enumerate() {
                let cp = l.checkpoint.as_ref().unwrap();
                let at = format!("{name}, lesson {}", i + 1);
                let try_this = l.try_this(&a, &c).unwrap();
                if let Some(why) = cp.not_for(&a, &c) {
                    assert!(!why.contains('_'), "{at}: {why}");
                    continue;
                }
                asked[i] += 1;
                let (after, ac) = cp.after(&a);
                assert!(cp.changed(&a).is_ok(), "{at}: the change fails");
                let mut said = vec![cp.question.render(&a, &c)];
                if let Ask::Choices(choices) = &cp.ask {
                    said.extend(choices.iter().map(|ch| ch.text.render(&a, &c)));
                }
                let asked_text = said.join(" ");
                let explain = cp.explain.render(&after, &ac);
                for text in [&asked_text, &explain, &try_this] {
                    for word in text.split(|c: char| !c.is_alphanumeric()) {
                        assert!(
                            !["none", "NaN", "undefined", "inf"].contains(&word),
                            "{at}: {word} in {text}"
                        );
                    }
                }
                if i + 1 == 9 {
                    // Started on x_p, x_c has nothing to supply: 0, not rounding noise.
                    assert!(
                        explain.contains("y0 = x0 − x_p(0) = 0 m")
                            && explain.contains("c1 = 0 and c2 = 0"),
                        "{at}: {explain}"
                    );
                }
                // The Try this asks the same prediction: its numbers are the question's.
                let question_numbers = numbers(&asked_text);
                for n in numbers(&try_this) {
                    assert!(
                        question_numbers.contains(&n),
                        "{at}: the Try this has {n}, the checkpoint does not:\n{try_this}\n{asked_text}"
                    );
                }
                match (judge(i + 1, &a, &after), &cp.ask) {
                    (Judged::Choice(want), Ask::Choices(_)) => {
                        let right = cp.right_choices(&a, &after, &ac);
                        let marked: Vec<usize> = (0..right.len()).filter(|&k| right[k]).collect();
                        assert_eq!(marked, vec![want], "{at}: marked {marked:?}, judged {want}");
                        let key = letter(want).to_string();
                        assert!(is_right(cp, &key, &a), "{at}");
                        // The right choice names no misconception; each wrong one does.
                        assert_eq!(idea_of(cp, &key, &a), None, "{at}");
                        for k in (0..right.len()).filter(|&k| k != want) {
                            let other = letter(k).to_string();
                            assert!(idea_of(cp, &other, &a).is_some(), "{at}: {other}");
                        }
                    }
                    (Judged::Number(want), Ask::Number { .. }) => {
                        assert!(is_right(cp, &format!("{want:e}"), &a), "{at}: {want}");
                        assert!(!is_right(cp, &format!("{:e}", 1.05 * want), &a), "{at}");
                    }
                    _ => panic!("{at}: judged the wrong kind of answer"),
                }
            }
        }
        // Each checkpoint is asked in several regimes, not only of Airplane W.
        for (i, n) in asked.iter().enumerate() {
            assert!(*n >= 8, "lesson {}: asked in {n} regimes", i + 1);
        }
    }

    /// No two lessons ask the same prediction: each makes its own change or watches its
    /// own quantities, and the questions differ.
    #[test]
    fn no_two_lessons_share_a_checkpoint_question() {
        let ls = builtin();
        let a = w();
        let c = Curves::new(&a);
        let asks: Vec<(String, String, Vec<String>)> = ls
            .iter()
            .map(|l| {
                let cp = l.checkpoint.as_ref().unwrap();
                (
                    cp.question.render(&a, &c),
                    format!("{:?}", cp.changed(&a)),
                    cp.watch.iter().map(|(n, _)| n.clone()).collect(),
                )
            })
            .collect();
        for (i, x) in asks.iter().enumerate() {
            for (j, y) in asks.iter().enumerate().skip(i + 1) {
                assert_ne!(x.0, y.0, "lessons {} and {}", i + 1, j + 1);
                assert!(
                    x.1 != y.1 || x.2 != y.2,
                    "lessons {} and {} make the same change and watch the same",
                    i + 1,
                    j + 1
                );
            }
        }
    }

    #[test]
    fn lesson_7_doubling_b_moves_the_peak_down_or_removes_it() {
        let (_, cp) = checkpoint(7);
        let a = w();
        let after = Analysis::new(&cp.changed(&a).unwrap());
        assert_eq!(after.params.damping, 3600.0);
        assert!(is_right(&cp, "b", &a));
        assert_eq!(idea_of(&cp, "a", &a), Some("natural_for_resonant"));
        assert_eq!(idea_of(&cp, "c", &a), Some("peak_rises_with_damping"));
        assert_eq!(idea_of(&cp, "d", &a), Some("peak_vanishes_early"));
        // At b = 2700 (ζ = 0.5) doubling reaches critical damping: the peak goes.
        let mid = Analysis::new(
            &a.params
                .with(resonance::model::Param::Damping, 2700.0)
                .unwrap(),
        );
        assert!(is_right(&cp, "d", &mid));
        assert!(!is_right(&cp, "b", &mid));
        assert_eq!(idea_of(&cp, "b", &mid), Some("peak_outlives_damping"));
        let (after, ac) = cp.after(&mid);
        let text = cp.explain.render(&after, &ac);
        assert!(text.contains("the peak has gone"), "{text}");
    }

    #[test]
    fn lesson_2_with_no_spring_halves_2p_alone() {
        let (_, cp) = checkpoint(2);
        let k0 = Analysis::new(&Params {
            stiffness: 0.0,
            omega: 1.0,
            ..Params::airplane_w()
        });
        assert!(is_right(&cp, "b", &k0), "2p halves, ω0² stays");
        assert!(!is_right(&cp, "c", &k0));
        let free = Analysis::new(&Params {
            stiffness: 0.0,
            damping: 0.0,
            omega: 2.0,
            ..Params::airplane_w()
        });
        assert!(is_right(&cp, "a", &free), "neither changes");
        assert!(is_right(&cp, "c", &w()), "both halve");
    }

    #[test]
    fn a_checkpoint_for_damped_wings_is_not_asked_of_an_undamped_one() {
        let (_, cp) = checkpoint(4);
        let a = Analysis::new(
            &Params::airplane_w()
                .with(resonance::model::Param::Damping, 0.0)
                .unwrap(),
        );
        let why = cp.not_for(&a, &Curves::new(&a)).unwrap();
        assert!(
            why.contains("a wing with some damping (b > 0) and a spring (k > 0)"),
            "{why}"
        );
    }

    #[test]
    fn lesson_8_a_typed_damping_is_read_like_a_practice_answer() {
        let (_, cp) = checkpoint(8);
        let a = w();
        // Typed as Practice reads answers: words, units and expressions.
        for typed in ["5400", "5.4e3", "5400 kg/s", "2*sqrt(900*8100)", "5390"] {
            assert!(is_right(&cp, typed, &a), "{typed}");
        }
        for typed in ["3000", "5300", "-5400"] {
            assert!(!is_right(&cp, typed, &a), "{typed}");
        }
        assert!(resonance::practice::marking::checkpoint::mark(&cp, "lots", &a).is_err());
        let after = Analysis::new(&cp.changed(&a).unwrap());
        assert_eq!(after.roots.shown[0], after.roots.shown[1]);
    }

    #[test]
    fn wrong_choices_name_their_misconceptions() {
        let a = w();
        for (n, key, idea) in [
            (1, "a", "squared"),
            (1, "c", "stiffer_slower"),
            (5, "a", "no_t_factor"),
            (5, "b", "one_trial_term"),
            (9, "b", "constants_from_start"),
            (10, "a", "superposition_breaks"),
            (10, "c", "constants_from_start"),
            (11, "a", "euler_keeps_energy"),
            (11, "b", "euler_keeps_energy"),
            (13, "a", "power_at_resonant"),
            (13, "b", "power_in_phase"),
            (14, "a", "instant_resonance"),
        ] {
            let (_, cp) = checkpoint(n);
            assert!(!is_right(&cp, key, &a), "lesson {n} {key}");
            assert_eq!(idea_of(&cp, key, &a), Some(idea), "lesson {n} {key}");
        }
        let (_, one) = checkpoint(1);
        assert!(
            resonance::practice::marking::checkpoint::mark(&one, "e", &a)
                .unwrap_err()
                .contains("a to c")
        );
    }

    /// m·x'' + b·x' + k·x − F0·cos(ωt) for x(t), with x'' and x' by central differences.
    fn residual(a: &Analysis, x: impl Fn(f64) -> f64, t: f64) -> f64 {
        let p = &a.params;
        let h = 1e-4;
        let (x0, xp, xm) = (x(t), x(t + h), x(t - h));
        let v = (xp - xm) / (2.0 * h);
        let acc = (xp - 2.0 * x0 + xm) / (h * h);
        p.mass * acc + p.damping * v + p.stiffness * x0 - p.force * (p.omega * t).cos()
    }

    #[test]
    fn lesson_5_at_resonance_only_the_trial_times_t_solves_the_equation() {
        let (_, cp) = checkpoint(5);
        let a = w();
        let after = Analysis::new(&cp.changed(&a).unwrap());
        assert!(after.unbounded() && after.params.damping == 0.0);
        let (m, w0, f0) = (after.params.mass, after.omega0, after.params.force);
        // The plain trial C cos ω0t + D sin ω0t gives L[x] = 0 for any C, D: never F0.
        for (c, d) in [(1.0, 0.0), (0.0, 1.0), (0.3, -0.2)] {
            let plain = |t: f64| c * (w0 * t).cos() + d * (w0 * t).sin();
            for t in [0.3, 1.1, 2.0] {
                let lhs = residual(&after, plain, t) + f0 * (w0 * t).cos();
                assert!(lhs.abs() < 1e-3 * f0, "L[x] = {lhs} at {t}");
            }
        }
        // The trial times t with D = F0/(2mω0) solves it, found by differencing.
        let d = f0 / (2.0 * m * w0);
        let times_t = |t: f64| d * t * (w0 * t).sin();
        for t in [0.3, 1.1, 2.0, 5.0] {
            assert!(residual(&after, times_t, t).abs() < 1e-3 * f0, "{t}");
        }
        let c = Curves::new(&after);
        assert!(
            cp.explain
                .render(&after, &c)
                .contains(&resonance::format::num(d))
        );
        assert!(is_right(&cp, "c", &a));
        assert_eq!(idea_of(&cp, "a", &a), Some("no_t_factor"));
        assert_eq!(idea_of(&cp, "b", &a), Some("one_trial_term"));
    }

    #[test]
    fn lesson_11_euler_adds_energy_every_step_with_no_damper() {
        let (_, cp) = checkpoint(11);
        let a = w();
        let params = cp.changed(&a).unwrap();
        assert_eq!((params.damping, params.force), (0.0, 0.0));
        let after = Analysis::new(&params);
        let c = Curves::new(&after);
        let run = c.euler(&after);
        let energy = |x: f64, v: f64| 0.5 * params.mass * v * v + 0.5 * params.stiffness * x * x;
        let e0 = energy(params.x0, params.v0);
        // The exact motion keeps its energy; Euler's grows at every step.
        for t in [0.5, 1.0, 2.0] {
            let (x, v) = after.at(t);
            assert!((energy(x, v) / e0 - 1.0).abs() < 1e-9);
        }
        for w in run.points.windows(2).take(200) {
            assert!(energy(w[1].1, w[1].2) > energy(w[0].1, w[0].2));
        }
        assert!(is_right(&cp, "c", &a));
        assert_eq!(idea_of(&cp, "a", &a), Some("euler_keeps_energy"));
    }

    #[test]
    fn a_malformed_checkpoint_is_refused_with_its_line() {
        let head = "title = \"T\"\n[[paragraphs]]\ntext = \"x\"\n[checkpoint]\n";
        let cases = [
            (
                "question = \"q\"\nchoices = [{ text = \"a\", right = true },\n  { text = \"b\", misconception = \"vibes\", see = 1 }]\nset = { damping = 0 }\nexplain = \"e\"\n",
                7,
                "unknown misconception",
            ),
            (
                "question = \"q\"\nchoices = [{ text = \"a\", right = true }]\nset = { damping = 0 }\nexplain = \"e\"\n",
                6,
                "2 to 4 choices",
            ),
            (
                "question = \"q\"\nchoices = [{ text = \"a\", right = true },\n  { text = \"b\", misconception = \"sign\", see = 4 }]\nset = { damping = 0 }\nexplain = \"e\"\n",
                7,
                "paragraphs 1 to 1",
            ),
            (
                "question = \"q\"\nchoices = [{ text = \"a\", right = true },\n  { text = \"b\" }]\nset = { damping = 0 }\nexplain = \"e\"\n",
                7,
                "needs `misconception`",
            ),
            (
                "question = \"q\"\nchoices = [{ text = \"a\", misconception = \"sign\", see = 1 },\n  { text = \"b\", misconception = \"sign\", see = 1 }]\nset = { damping = 0 }\nexplain = \"e\"\n",
                6,
                "no choice can be right",
            ),
            (
                "question = \"q\"\nchoices = [{ text = \"a\", right = \"omega_q falls\", misconception = \"sign\", see = 1 },\n  { text = \"b\", misconception = \"sign\", see = 1 }]\nset = { damping = 0 }\nexplain = \"e\"\n",
                6,
                "unknown quantity",
            ),
            (
                "question = \"q\"\nanswer = \"b_critical\"\nset = { damping = 0 }\nexplain = \"e\"\n",
                6,
                "tolerance",
            ),
            (
                "question = \"q\"\nanswer = \"b_critical\"\ntolerance = 2\nset = { damping = 0 }\nexplain = \"e\"\n",
                7,
                "relative",
            ),
            (
                "question = \"q\"\nanswer = \"Q\"\ntolerance = 0.1\nset = { damping = 0 }\nexplain = \"e\"\n",
                6,
                "unknown answer",
            ),
            (
                "question = \"q\"\nanswer = \"b\"\ntolerance = 0.1\nset = { drag = 0 }\nexplain = \"e\"\n",
                8,
                "unknown parameter",
            ),
            (
                "question = \"q\"\nanswer = \"b\"\ntolerance = 0.1\nset = { damping = -3 }\nexplain = \"e\"\n",
                8,
                "",
            ),
            (
                "question = \"q\"\nanswer = \"b\"\ntolerance = 0.1\nset = { damping = \"3*zeta\" }\nexplain = \"e\"\n",
                8,
                "cannot read",
            ),
            (
                "question = \"q {omgea}\"\nanswer = \"b\"\ntolerance = 0.1\nset = { damping = 1 }\nexplain = \"e\"\n",
                5,
                "unknown placeholder",
            ),
            (
                "question = \"q\"\nanswer = \"b\"\ntolerance = 0.1\nexplain = \"e\"\n",
                4,
                "`set`",
            ),
            (
                "question = \"q\"\nanswer = \"b\"\ntolerance = 0.1\nchange = \"do it\"\nwatch = [\"bee\"]\nexplain = \"e\"\n",
                9,
                "watch",
            ),
            (
                "question = \"q\"\nanswer = \"b\"\ntolerance = 0.1\nchange = \"do it\"\nexplain = \"e\"\nhint = 1\n",
                10,
                "hint",
            ),
        ];
        for (body, line, needle) in cases {
            let src = format!("{head}{body}");
            let e = lessons::parse("bad.toml", &src).unwrap_err();
            assert_eq!(e.line, Some(line), "{body:?} → {e}");
            assert!(
                e.to_string().starts_with(&format!("bad.toml:{line}:")),
                "{e}"
            );
            assert!(e.message.contains(needle), "{e}");
        }
    }

    #[test]
    fn the_printed_lesson_folds_the_answer_below_the_question() {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_resonance"))
            .args(["lesson", "7", "--print"])
            .output()
            .unwrap();
        let text = String::from_utf8(out.stdout).unwrap();
        let (top, bottom) = text
            .split_once(resonance::plain::checkpoint::FOLD)
            .expect("a fold line");
        let q = top.rfind("\nCheckpoint\n").expect("headed Checkpoint");
        let question = &top[q..];
        assert!(question.contains("Double b") && question.contains("c) Higher, toward ω0"));
        assert!(!question.contains("Answer:"));
        assert!(bottom.contains("Answer: b) Lower"));
        assert!(
            bottom.contains("b 1800 → 3600") && bottom.contains("ω_r 2.646 → 1"),
            "{bottom}"
        );
        assert!(bottom.contains("natural_for_resonant"));
    }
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
