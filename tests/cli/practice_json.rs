//! The `resonance practice --json` contract, and `--where`, through the real binary.

use serde_json::Value;
use std::collections::BTreeSet;
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_resonance"))
        .args(args)
        .env_remove("XDG_DATA_HOME")
        .output()
        .unwrap()
}

fn json(seed: u64, count: usize) -> (String, Vec<Value>) {
    let out = run(&[
        "practice",
        "--seed",
        &seed.to_string(),
        "--count",
        &count.to_string(),
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let Value::Array(items) = serde_json::from_str(&text).unwrap() else {
        panic!("not an array: {text}")
    };
    (text, items)
}

#[test]
fn same_seed_same_output_and_seeds_differ() {
    let (a, _) = json(2024, 40);
    let (b, _) = json(2024, 40);
    assert_eq!(a, b);
    let (c, _) = json(2025, 40);
    assert_ne!(a, c);
    // A longer set starts with the shorter one.
    let (_, short) = json(2024, 5);
    let (_, long) = json(2024, 40);
    assert_eq!(short[..], long[..5]);
}

#[test]
fn forty_questions_cover_at_least_eight_topics() {
    for seed in [0, 1, 42, 987_654_321, u64::MAX] {
        let (_, items) = json(seed, 40);
        assert_eq!(items.len(), 40);
        let topics: BTreeSet<&str> = items.iter().map(|q| q["topic"].as_str().unwrap()).collect();
        assert!(topics.len() >= 8, "seed {seed}: {topics:?}");
    }
}

#[test]
fn every_field_is_named_and_shaped_as_the_contract_says() {
    let (text, items) = json(7, 60);
    let kinds = [
        "natural_frequency",
        "damping_case",
        "roots",
        "damped_frequency",
        "resonant_frequency",
        "amplitude",
        "phase",
        "constants",
        "quality_factor",
        "steady_state",
    ];
    let words = [
        "undamped",
        "underdamped",
        "critically_damped",
        "overdamped",
        "none",
    ];
    for q in &items {
        let obj = q.as_object().unwrap();
        let keys: BTreeSet<&str> = obj.keys().map(String::as_str).collect();
        assert_eq!(
            keys,
            BTreeSet::from(["topic", "prompt", "params", "answer", "tolerance"]),
            "{q}"
        );
        let params: BTreeSet<&str> = q["params"]
            .as_object()
            .unwrap()
            .keys()
            .map(String::as_str)
            .collect();
        assert_eq!(
            params,
            BTreeSet::from(["mass", "stiffness", "damping", "force", "omega", "x0", "v0"])
        );
        assert!(q["params"].as_object().unwrap().values().all(Value::is_f64));
        let topic = q["topic"].as_str().unwrap();
        assert!(kinds.contains(&topic), "{topic}");
        assert!(!q["prompt"].as_str().unwrap().is_empty());
        assert_eq!(q["tolerance"].as_f64(), Some(0.005));
        match &q["answer"] {
            Value::Array(v) => {
                assert!(v.iter().all(Value::is_f64), "{q}");
                let want = match topic {
                    "roots" => 4,
                    "constants" | "steady_state" => 2,
                    _ => 1,
                };
                assert_eq!(v.len(), want, "{q}");
            }
            Value::String(s) => {
                assert!(words.contains(&s.as_str()), "{q}");
                assert!(
                    matches!(
                        topic,
                        "damping_case" | "resonant_frequency" | "damped_frequency"
                    ),
                    "{q}"
                );
                assert_eq!(s == "none", topic != "damping_case", "{q}");
            }
            other => panic!("answer {other}"),
        }
    }
    // Field order as documented.
    let first = &text[..text.find("},{").unwrap_or(text.len())];
    let at = |k: &str| first.find(&format!("\"{k}\":")).unwrap();
    assert!(at("topic") < at("prompt") && at("prompt") < at("params"));
    assert!(at("params") < at("answer") && at("answer") < at("tolerance"));
    assert!(at("mass") < at("stiffness") && at("damping") < at("force") && at("x0") < at("v0"));
}

#[test]
fn numbers_are_printed_at_full_precision() {
    // Some question in a long set has ω_r = √7 or another irrational answer: all digits of
    // the f64 are printed so a checker can compare exactly.
    let (_, items) = json(3, 200);
    let long = items.iter().any(|q| {
        q["answer"]
            .as_array()
            .is_some_and(|v| v.iter().any(|x| x.to_string().len() >= 17))
    });
    assert!(long);
}

#[test]
fn zero_questions_is_an_empty_array_and_too_many_is_refused() {
    let (text, items) = json(1, 0);
    assert_eq!(text.trim(), "[]");
    assert!(items.is_empty());
    let out = run(&["practice", "--count", "1000000", "--json"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--count"));
    let out = run(&["practice", "--seed", "-3", "--json"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--seed"));
}

#[test]
fn where_prints_the_progress_file_under_xdg_data_home() {
    let out = Command::new(env!("CARGO_BIN_EXE_resonance"))
        .args(["practice", "--where"])
        .env("XDG_DATA_HOME", "/srv/student/data")
        .output()
        .unwrap();
    assert!(out.status.success());
    assert_eq!(
        String::from_utf8(out.stdout).unwrap(),
        "/srv/student/data/resonance/progress.json\n"
    );
    // Without XDG_DATA_HOME it falls back to the platform's data directory.
    let out = Command::new(env!("CARGO_BIN_EXE_resonance"))
        .args(["practice", "--where"])
        .env_remove("XDG_DATA_HOME")
        .env("HOME", "/home/student")
        .output()
        .unwrap();
    assert!(out.status.success());
    let path = String::from_utf8(out.stdout).unwrap();
    assert!(path.ends_with("resonance/progress.json\n"), "{path}");
    #[cfg(target_os = "linux")]
    assert_eq!(path, "/home/student/.local/share/resonance/progress.json\n");
}
