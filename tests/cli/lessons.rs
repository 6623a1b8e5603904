//! The lesson files: the built-in set loads and reads correctly in every regime, and a
//! teacher's malformed file is refused at start with its file and line.

use resonance::lessons;
use resonance::model::{Analysis, Curves, Params, SETUPS};
use std::process::Command;

#[test]
fn the_twelve_stages_load_in_order() {
    let ls = lessons::builtin().unwrap();
    let titles: Vec<&str> = ls.iter().map(|l| l.title.as_str()).collect();
    assert_eq!(titles.len(), 12, "{titles:?}");
    for (i, word) in [
        "Resonance",
        "Modelling",
        "linear operator",
        "exponential response",
        "Amplitude and phase",
        "resonant frequency",
        "complementary",
        "Initial conditions",
        "general solution",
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
        .args(["--lesson", "13"])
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
    use resonance::lessons::checkpoint::{Ask, Checkpoint, Idea};
    use resonance::lessons::{self, Lesson};
    use resonance::model::{Analysis, Curves, Params, SETUPS};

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

    /// A class that learns "it is always a)" learns nothing from the checkpoints: the
    /// right choice stands at different letters, none holding it in more than half of
    /// the lessons.
    #[test]
    fn the_right_choice_is_not_always_the_same_letter() {
        let mut at = [0usize; 4];
        for l in builtin() {
            if let Some(Ask::Choices(choices)) = l.checkpoint.as_ref().map(|cp| &cp.ask) {
                let i = choices.iter().position(|c| c.right).unwrap();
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
                assert!(choices.iter().any(|c| c.right), "{}", l.file);
                for c in choices.iter().filter(|c| !c.right) {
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
            // The change applies to every setup that is not refused outright, and the
            // checkpoint text fills in for all of them.
            for s in SETUPS {
                let a = Analysis::new(&s.params);
                let c = Curves::new(&a);
                assert!(!cp.question.render(&a, &c).is_empty());
                let _ = cp.changed(&a);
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

    /// The drive's average power over one period, by summing F·x_p' (no closed form).
    fn average_power(params: &Params) -> f64 {
        let a = Analysis::new(params);
        let period = 2.0 * std::f64::consts::PI / params.omega;
        let n = 200;
        let dt = period / n as f64;
        (0..n)
            .map(|i| {
                let t = (i as f64 + 0.5) * dt;
                let (_, v) = a.particular_at(t);
                params.force * (params.omega * t).cos() * v
            })
            .sum::<f64>()
            / n as f64
    }

    #[test]
    fn lesson_1_the_most_power_is_at_omega0_not_at_the_peak() {
        let (_, cp) = checkpoint(1);
        let a = w();
        // A search over ω for the largest average power.
        let best = (500..=6000)
            .map(|i| {
                let om = f64::from(i) * 0.001;
                let params = a.params.with(resonance::model::Param::Omega, om).unwrap();
                (om, average_power(&params))
            })
            .max_by(|x, y| x.1.total_cmp(&y.1))
            .unwrap()
            .0;
        let right = resonance::practice::marking::checkpoint::mark(&cp, "b", &a).unwrap();
        assert!(right.right);
        let after = cp.changed(&a).unwrap();
        assert!(
            (after.omega - best).abs() < 2e-3,
            "{} vs {best}",
            after.omega
        );
        // The peak of the amplitude is elsewhere: the wrong choice a names it.
        let omega_r = a.resonance.omega_r().unwrap();
        assert!((best - omega_r).abs() > 0.3);
        let wrong = resonance::practice::marking::checkpoint::mark(&cp, "a", &a).unwrap();
        assert!(!wrong.right);
        assert_eq!(wrong.idea.map(Idea::id), Some("resonant_for_natural"));
        assert_eq!(idea_of(&cp, "C", &a), Some("power_in_phase"));
        assert!(
            resonance::practice::marking::checkpoint::mark(&cp, "e", &a)
                .unwrap_err()
                .contains("a to c")
        );
    }

    #[test]
    fn lesson_2_doubling_the_mass_halves_both() {
        let (_, cp) = checkpoint(2);
        let a = w();
        let after = Analysis::new(&cp.changed(&a).unwrap());
        assert_eq!(after.params.mass, 2.0 * a.params.mass);
        // The normalized equation's coefficients, read off the characteristic roots:
        // r1 + r2 = −2p and r1·r2 = ω0².
        let coeffs = |x: &Analysis| {
            let [r1, r2] = x.roots.shown;
            (-(r1 + r2).re, (r1 * r2).re)
        };
        let (tp0, w0) = coeffs(&a);
        let (tp1, w1) = coeffs(&after);
        assert!((tp1 / tp0 - 0.5).abs() < 1e-9 && (w1 / w0 - 0.5).abs() < 1e-9);
        assert!(is_right(&cp, "c", &a));
        let c = Curves::new(&after);
        let text = cp.explain.render(&after, &c);
        assert!(
            text.contains("2p = b/m = 1 s⁻¹") && text.contains("ω0² = k/m = 4.5 s⁻²"),
            "{text}"
        );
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
        assert!(why.contains("a wing with: damped"), "{why}");
    }

    #[test]
    fn lesson_6_more_damping_moves_the_peak_down() {
        let (_, cp) = checkpoint(6);
        let a = w();
        let after = Analysis::new(&cp.changed(&a).unwrap());
        assert_eq!(after.params.damping, 3600.0);
        // The peak found by a search of A(ω), against the Analysis's ω_r.
        let peak = |x: &Analysis| {
            (1..=30000)
                .map(|i| f64::from(i) * 1e-4)
                .max_by(|&p, &q| {
                    x.amplitude_at(p)
                        .unwrap()
                        .total_cmp(&x.amplitude_at(q).unwrap())
                })
                .unwrap()
        };
        let (before_peak, after_peak) = (peak(&a), peak(&after));
        assert!(after_peak < before_peak && after_peak < a.omega0);
        assert!((after.resonance.omega_r().unwrap() - after_peak).abs() < 1e-3);
        assert_eq!(idea_of(&cp, "a", &a), Some("natural_for_resonant"));
        assert_eq!(idea_of(&cp, "c", &a), Some("peak_rises_with_damping"));
    }

    #[test]
    fn lesson_7_a_typed_damping_is_marked_against_where_the_roots_meet() {
        let (_, cp) = checkpoint(7);
        let a = w();
        // Where the roots meet, by bisection on the damping case (no formula for b).
        let under = |b: f64| {
            let x = Analysis::new(&a.params.with(resonance::model::Param::Damping, b).unwrap());
            x.roots.shown[0].im.abs() > 0.0
        };
        let (mut lo, mut hi) = (1800.0, 20000.0);
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if under(mid) { lo = mid } else { hi = mid }
        }
        assert!((lo - 5400.0).abs() < 1e-6 * 5400.0, "{lo}");
        // Typed as Practice reads answers: words, units and expressions.
        for typed in ["5400", "5.4e3", "5400 kg/s", "2*sqrt(900*8100)", "5390"] {
            assert!(is_right(&cp, typed, &a), "{typed}");
        }
        for typed in ["3000", "5300", "-5400"] {
            assert!(!is_right(&cp, typed, &a), "{typed}");
        }
        assert!(resonance::practice::marking::checkpoint::mark(&cp, "lots", &a).is_err());
        let after = Analysis::new(&cp.changed(&a).unwrap());
        assert!((after.params.damping - lo).abs() < 1e-6 * lo);
        assert_eq!(after.roots.shown[0], after.roots.shown[1]);
    }

    #[test]
    fn lesson_8_a_start_on_x_p_leaves_nothing_for_x_c() {
        let (_, cp) = checkpoint(8);
        let a = w();
        let after = Analysis::new(&cp.changed(&a).unwrap());
        // X(t) and x_p(t) agree at every time: x_c is zero, so c1 = c2 = 0.
        for i in 0..50 {
            let t = f64::from(i) * 0.2;
            assert!((after.x(t) - after.particular_at(t).0).abs() < 1e-12);
        }
        assert!(after.c1.abs() < 1e-12 && after.c2.abs() < 1e-12);
        assert_eq!(idea_of(&cp, "b", &a), Some("constants_from_start"));
    }

    #[test]
    fn lesson_9_a_new_start_changes_only_the_constants() {
        let (_, cp) = checkpoint(9);
        let a = w();
        let after = Analysis::new(&cp.changed(&a).unwrap());
        assert_eq!(after.params.x0, 0.1);
        // x_p is the drive's alone: the same at every t.
        for t in [0.0, 0.7, 2.1] {
            assert_eq!(a.particular_at(t), after.particular_at(t));
        }
        // The new X starts where it was put, and the constants moved.
        assert!((after.x(0.0) - 0.1).abs() < 1e-12);
        assert!(
            (after.c1 - a.c1 - 0.1).abs() < 1e-12,
            "c1 takes the whole new x0"
        );
        assert!(is_right(&cp, "b", &a));
        assert_eq!(idea_of(&cp, "a", &a), Some("superposition_breaks"));
        assert_eq!(idea_of(&cp, "c", &a), Some("constants_from_start"));
    }

    #[test]
    fn lesson_11_the_drive_gives_most_power_at_omega0() {
        use resonance::model::energy;
        let (_, cp) = checkpoint(11);
        let a = w();
        let after = Analysis::new(&cp.changed(&a).unwrap());
        assert_eq!(after.params.omega, a.omega0);
        // A scan of P(ω) for the wing finds its largest value where the change lands.
        let best = (1..=60000)
            .map(|i| f64::from(i) * 1e-4)
            .max_by(|&p, &q| {
                energy::mean_power_at(&a, p)
                    .unwrap()
                    .total_cmp(&energy::mean_power_at(&a, q).unwrap())
            })
            .unwrap();
        assert!((best - after.params.omega).abs() <= 1e-4, "{best}");
        let before = energy::steady(&a).unwrap().mean_power;
        let now = energy::steady(&after).unwrap().mean_power;
        assert!(now > before, "{now} W at ω0 against {before} W at ω_r");
        assert!(is_right(&cp, "c", &a));
        assert_eq!(idea_of(&cp, "a", &a), Some("power_at_resonant"));
        assert_eq!(idea_of(&cp, "b", &a), Some("power_in_phase"));
    }

    #[test]
    fn lesson_12_pure_resonance_grows_like_t() {
        let (_, cp) = checkpoint(12);
        let a = w();
        let after = Analysis::new(&cp.changed(&a).unwrap());
        assert!(after.unbounded());
        // The swing's size over successive periods grows in equal steps.
        let period = 2.0 * std::f64::consts::PI / after.omega0;
        let peak = |k: f64| {
            (0..400)
                .map(|i| {
                    after
                        .particular_at(k * period + f64::from(i) * period / 400.0)
                        .0
                        .abs()
                })
                .fold(0.0, f64::max)
        };
        let (p1, p2, p3) = (peak(1.0), peak(2.0), peak(3.0));
        assert!(
            ((p3 - p2) - (p2 - p1)).abs() < 0.01 * (p2 - p1),
            "{p1} {p2} {p3}"
        );
        assert_eq!(idea_of(&cp, "a", &a), Some("instant_resonance"));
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
                "right = true",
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
            .args(["lesson", "6", "--print"])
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
