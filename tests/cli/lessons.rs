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
