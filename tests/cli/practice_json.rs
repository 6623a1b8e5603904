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
        "critical_damping",
        "design_damping",
        "period",
        "frequency_hz",
        "log_decrement",
        "settling_time",
        "peak_amplitude",
        "energy_per_cycle",
        "average_power",
        "pure_resonance",
        "general_solution",
        "particular_solution",
        "ivp_solution",
        "sine_drive",
        "constant_drive",
        "regime_from_solution",
        "trial_coefficients",
        "first_order_system",
        "euler_step",
        "time_of_event",
        "parameter_range",
        "inverse_problem",
        "bandwidth",
        "energy_decay_q",
    ];
    let words = [
        "undamped",
        "underdamped",
        "critically_damped",
        "overdamped",
        "none",
    ];
    let papers = [
        "paper_trial_ivp",
        "paper_erf",
        "paper_pure_resonance",
        "paper_constant_load",
        "paper_damping_design",
        "paper_resonance_peak",
        "paper_energy",
        "paper_verify_trial",
    ];
    let mut structured = 0;
    for q in &items {
        let obj = q.as_object().unwrap();
        let keys: BTreeSet<&str> = obj.keys().map(String::as_str).collect();
        if let Some(parts) = q["parts"].as_array() {
            // A question in parts: its stem as the prompt, its marks and its parts.
            structured += 1;
            assert_eq!(
                keys,
                BTreeSet::from(["topic", "prompt", "params", "marks", "parts", "tolerance"]),
                "{q}"
            );
            assert!(papers.contains(&q["topic"].as_str().unwrap()), "{q}");
            assert!((3..=6).contains(&parts.len()), "{q}");
            let mut sum = 0;
            for (i, part) in parts.iter().enumerate() {
                let pk: Vec<&str> = part
                    .as_object()
                    .unwrap()
                    .keys()
                    .map(String::as_str)
                    .collect();
                assert_eq!(pk.len(), 4, "{part}");
                assert_eq!(part["label"], ((b'a' + i as u8) as char).to_string());
                assert!(!part["prompt"].as_str().unwrap().is_empty());
                let m = part["marks"].as_u64().unwrap();
                assert!(m >= 1, "{part}");
                sum += m;
                // The same forms as a single question's answer.
                assert!(
                    part["answer"].is_array()
                        || part["answer"].is_string()
                        || part["answer"]["expression"].is_string(),
                    "{part}"
                );
            }
            assert_eq!(q["marks"].as_u64(), Some(sum), "{q}");
            assert!((6..=15).contains(&sum), "{q}");
            continue;
        }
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
        let seven = BTreeSet::from(["mass", "stiffness", "damping", "force", "omega", "x0", "v0"]);
        let mut with_drive = seven.clone();
        with_drive.insert("drive");
        assert!(params == seven || params == with_drive, "{params:?}");
        for (k, v) in q["params"].as_object().unwrap() {
            if k == "drive" {
                assert!(matches!(v.as_str(), Some("sin" | "constant")), "{q}");
            } else {
                assert!(v.is_f64(), "{q}");
            }
        }
        let topic = q["topic"].as_str().unwrap();
        assert!(
            kinds.contains(&topic) && !papers.contains(&topic),
            "{topic}"
        );
        assert!(!q["prompt"].as_str().unwrap().is_empty());
        assert_eq!(q["tolerance"].as_f64(), Some(0.005));
        match &q["answer"] {
            Value::Array(v) => {
                assert!(v.iter().all(Value::is_f64), "{q}");
                // The first-order system gives its matrix's bottom row or its
                // eigenvalues.
                let want: &[usize] = match topic {
                    "roots" => &[4],
                    "constants" | "steady_state" | "trial_coefficients" => &[2],
                    "first_order_system" => &[2, 4],
                    _ => &[1],
                };
                assert!(want.contains(&v.len()), "{q}");
            }
            Value::String(s) => {
                assert!(words.contains(&s.as_str()), "{q}");
                assert!(
                    matches!(
                        topic,
                        "damping_case"
                            | "resonant_frequency"
                            | "damped_frequency"
                            | "regime_from_solution"
                    ),
                    "{q}"
                );
                assert_eq!(
                    s == "none",
                    !matches!(topic, "damping_case" | "regime_from_solution"),
                    "{q}"
                );
            }
            // A function of t: its text and at least 20 samples (t, x) of the true function.
            Value::Object(e) => {
                assert!(e["expression"].is_string(), "{q}");
                let samples = e["samples"].as_array().unwrap();
                assert!(samples.len() >= 20, "{q}");
                assert!(
                    samples
                        .iter()
                        .all(|s| s.as_array().is_some_and(|p| p.len() == 2))
                );
            }
            other => panic!("answer {other}"),
        }
    }
    assert!(
        structured >= 5,
        "questions in parts in the set: {structured}"
    );
    // Field order as documented.
    let first = &text[..text.find("},{").unwrap_or(text.len())];
    let at = |k: &str| first.find(&format!("\"{k}\":")).unwrap();
    assert!(at("topic") < at("prompt") && at("prompt") < at("params"));
    assert!(at("params") < at("answer") && at("answer") < at("tolerance"));
    assert!(at("mass") < at("stiffness") && at("damping") < at("force") && at("x0") < at("v0"));
    // A question in parts: topic, prompt, params, marks, parts, tolerance; each part
    // label, prompt, marks, answer.
    let parts_at = text.find("\"parts\":").unwrap();
    let raw = &text[text[..parts_at].rfind("{\"topic\"").unwrap()..];
    let one = &raw[..raw.find("\"tolerance\"").unwrap()];
    let at = |k: &str| raw.find(&format!("\"{k}\":")).unwrap();
    assert!(
        at("topic") < at("prompt") && at("prompt") < at("params"),
        "{one}"
    );
    assert!(
        at("params") < at("marks") && at("marks") < at("parts"),
        "{one}"
    );
    let part = &raw[at("parts")..];
    let pat = |k: &str| part.find(&format!("\"{k}\":")).unwrap();
    assert!(pat("label") < pat("prompt") && pat("prompt") < pat("marks"));
    assert!(pat("marks") < pat("answer"));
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

/// A non-cosine drive is named in the question's params; the usual cosine adds nothing.
#[test]
fn a_sine_or_constant_drive_is_named_in_the_params() {
    use resonance::practice::{Drive, Topic, build, command::json_of};
    let mut q = build(Topic::Amplitude, &resonance::model::Params::airplane_w());
    let plain: Vec<Value> = serde_json::from_str(&json_of(std::slice::from_ref(&q))).unwrap();
    assert!(plain[0]["params"].get("drive").is_none(), "{}", plain[0]);
    for (drive, id) in [(Drive::Sin, "sin"), (Drive::Constant, "constant")] {
        q.drive = drive;
        let text = json_of(std::slice::from_ref(&q));
        let doc: Vec<Value> = serde_json::from_str(&text).unwrap();
        assert_eq!(doc[0]["params"]["drive"], id, "{text}");
        assert_eq!(doc[0]["params"]["mass"], 900.0);
        // After the seven numbers.
        assert!(text.find("\"v0\"").unwrap() < text.find("\"drive\"").unwrap());
    }
}

/// What a student would type for an answer in the `--json` contract, to 6 figures.
fn typed_answer(answer: &Value) -> String {
    let n = |x: &Value| resonance::format::sig(x.as_f64().unwrap(), 6);
    match answer {
        Value::String(s) => s.clone(),
        // Two roots, or a first-order system's two eigenvalues: complex numbers.
        Value::Array(v) if v.len() == 4 => {
            format!("{} + {}i, {} + {}i", n(&v[0]), n(&v[1]), n(&v[2]), n(&v[3]))
        }
        Value::Array(v) => v.iter().map(n).collect::<Vec<_>>().join(", "),
        // A function of t: the expression the answer key gives.
        Value::Object(o) => o["expression"].as_str().unwrap().to_string(),
        other => panic!("{other}"),
    }
}

/// The seed the `--mark` tests mark: singles at 1 and 2, one-number singles from 3, and
/// questions in parts at 7 and 9.
const MARK_SEED: u64 = 31576;

fn mark_run(args: &[&str], answers: &str, data: &std::path::Path) -> Output {
    let file = data.join("answers.txt");
    std::fs::write(&file, answers).unwrap();
    let seed = MARK_SEED.to_string();
    let mut all = vec!["practice", "--seed", &seed, "--count", "10", "--mark"];
    let file_arg = file.to_str().unwrap().to_string();
    all.push(&file_arg);
    all.extend_from_slice(args);
    Command::new(env!("CARGO_BIN_EXE_resonance"))
        .args(&all)
        .env("XDG_DATA_HOME", data)
        .output()
        .unwrap()
}

fn temp_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("resonance-mark-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The keys of the question in parts at `index` of the mark seed's set, as labelled
/// lines: `8a) …`, `8(b) …`, `8c: …` in turn.
fn labelled_keys(index: usize) -> Vec<String> {
    let items = resonance::practice::items(MARK_SEED, 10);
    let q = items[index].as_structured().expect("a question in parts");
    q.parts
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let n = index + 1;
            match k % 3 {
                0 => format!("{n}{}) {}", p.label, p.key_typed()),
                1 => format!("{n}({}) {}", p.label, p.key_typed()),
                _ => format!("{n}{}: {}", p.label, p.key_typed()),
            }
        })
        .collect()
}

/// The mark seed's ten questions answered: right, skipped, unreadable, close, a sign slip
/// and the rest right; the questions in parts by labelled lines at the end of the file
/// (their own lines left blank), every part's key.
fn answers_for_the_mark_seed() -> (Vec<Value>, Vec<String>, usize, usize) {
    let (_, questions) = json(MARK_SEED, 10);
    let mut lines: Vec<String> = questions
        .iter()
        .map(|q| {
            if q["parts"].is_array() {
                String::new()
            } else {
                typed_answer(&q["answer"])
            }
        })
        .collect();
    lines[1] = String::new();
    lines[2] = "sqrt(".to_string();
    // The right size with the wrong sign.
    let sign = (3..10).find(|&i| q_is_one_number(&questions[i])).unwrap();
    let x = questions[sign]["answer"][0].as_f64().unwrap();
    lines[sign] = format!("-{}", resonance::format::sig(x, 6));
    // A rounding slip of 1% on another one-number answer.
    let close = (3..10)
        .find(|&i| i != sign && q_is_one_number(&questions[i]))
        .unwrap();
    let x = questions[close]["answer"][0].as_f64().unwrap();
    lines[close] = resonance::format::sig(x * 1.01, 6);
    for (i, q) in questions.iter().enumerate() {
        if q["parts"].is_array() {
            lines.extend(labelled_keys(i));
        }
    }
    (questions, lines, close, sign)
}

fn q_is_one_number(q: &Value) -> bool {
    q["answer"]
        .as_array()
        .is_some_and(|v| v.len() == 1 && v[0].as_f64() != Some(0.0))
}

#[test]
fn mark_json_gives_one_object_per_question_in_the_contract_s_order() {
    let (questions, lines, close, sign) = answers_for_the_mark_seed();
    let data = temp_dir("json");
    let out = mark_run(&["--json"], &(lines.join("\n") + "\n"), &data);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let Value::Array(marks) = serde_json::from_str(&text).unwrap() else {
        panic!("{text}")
    };
    assert_eq!(marks.len(), 10);
    let mut structured = 0;
    for (i, m) in marks.iter().enumerate() {
        let keys: Vec<&str> = m.as_object().unwrap().keys().map(String::as_str).collect();
        assert_eq!(m["index"], i);
        assert_eq!(m["topic"], questions[i]["topic"]);
        if let Some(parts) = m["parts"].as_array() {
            // A question in parts gains its marks and its parts; every key is right.
            structured += 1;
            assert_eq!(keys.len(), 11, "{m}");
            assert_eq!(m["verdict"], "right", "{m}");
            assert_eq!(m["awarded"], questions[i]["marks"], "{m}");
            assert_eq!(m["marks"], questions[i]["marks"], "{m}");
            assert_eq!(parts.len(), questions[i]["parts"].as_array().unwrap().len());
            for p in parts {
                let pk: Vec<&str> = p.as_object().unwrap().keys().map(String::as_str).collect();
                assert_eq!(pk.len(), 9, "{p}");
                assert_eq!(p["verdict"], "right", "{p}");
                assert_eq!(p["awarded"], p["marks"], "{p}");
                assert_eq!(p["ft"], false, "{p}");
                assert!(p["misconception"].is_null(), "{p}");
                let codes = p["codes"].as_array().unwrap();
                assert_eq!(codes.len() as u64, p["marks"].as_u64().unwrap(), "{p}");
                assert!(
                    codes.iter().all(|c| c.as_str().unwrap().contains('1')),
                    "{p}"
                );
                assert!(p["given"].is_string(), "{p}");
            }
            continue;
        }
        assert_eq!(keys.len(), 8, "{m}");
        assert_eq!(m["given"], lines[i].as_str());
        assert_eq!(m["expected"], questions[i]["answer"], "{m}");
        let want = match i {
            1 => "skipped",
            2 => "unreadable",
            _ if i == close => "close",
            _ if i == sign => "wrong",
            _ => "right",
        };
        assert_eq!(m["verdict"], want, "{m}");
        assert!(!m["feedback"].as_str().unwrap().is_empty());
        match want {
            "skipped" | "unreadable" => assert!(m["parsed"].is_null(), "{m}"),
            _ => assert!(m["parsed"].is_string(), "{m}"),
        }
        let named = if i == sign {
            Value::from("sign")
        } else {
            Value::Null
        };
        assert_eq!(m["misconception"], named, "{m}");
    }
    assert_eq!(structured, 2);
    // Typed to six figures, 1% off: close, and never told to give three figures.
    let feedback = marks[close]["feedback"].as_str().unwrap();
    assert!(
        feedback.contains("Close, but not right") && !feedback.contains("give 3 significant"),
        "{feedback}"
    );
    // Field order as the contract spells it.
    let first = &text[..text.find("},{").unwrap()];
    let at = |k: &str| first.find(&format!("\"{k}\":")).unwrap();
    let order = [
        "index",
        "topic",
        "given",
        "parsed",
        "verdict",
        "misconception",
        "feedback",
        "expected",
    ];
    for w in order.windows(2) {
        assert!(at(w[0]) < at(w[1]), "{} before {}", w[0], w[1]);
    }
    // A part's nine fields, in order.
    let part = &text[text.find("\"parts\":[{").unwrap()..];
    let part = &part[..part.find('}').unwrap()];
    let at = |k: &str| part.find(&format!("\"{k}\":")).unwrap();
    let order = [
        "label",
        "given",
        "verdict",
        "awarded",
        "marks",
        "codes",
        "ft",
        "misconception",
        "feedback",
    ];
    for w in order.windows(2) {
        assert!(at(w[0]) < at(w[1]), "{} before {}", w[0], w[1]);
    }
    // Nothing saved: marking leaves no progress file.
    assert!(!data.join("resonance").exists());
    let _ = std::fs::remove_dir_all(&data);
}

#[test]
fn mark_sheet_shows_each_verdict_each_part_s_codes_and_the_totals() {
    let (questions, lines, close, sign) = answers_for_the_mark_seed();
    let data = temp_dir("sheet");
    let out = mark_run(&["--width", "200"], &lines.join("\n"), &data);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains(&format!("seed {MARK_SEED}")), "{text}");
    assert!(
        text.contains(
            "Total: 4/8 right, 1 close, 1 wrong, 1 unreadable, 1 skipped; 2 questions in parts"
        ),
        "{text}"
    );
    // Marks: 4 right singles at 2, the close one at 1, both questions in parts in full.
    let parts: u64 = questions.iter().filter_map(|q| q["marks"].as_u64()).sum();
    assert!(
        text.contains(&format!("Marks: {}/{}", 9 + parts, 16 + parts)),
        "{text}"
    );
    assert!(text.contains(&format!("{}. ", close + 1)));
    assert!(text.contains("(sign)"), "{text}");
    assert!(text.contains(&format!("Given: {}", lines[sign])), "{text}");
    // Each part of a question in parts: its codes and its marks.
    assert!(text.contains("(a) M1 A1: 2/2"), "{text}");
    assert!(text.contains("(b) B1 M1 A1 A1: 4/4"), "{text}");
    assert!(!text.contains('\x1b'));
    // Fewer lines than questions: the rest are skipped.
    let out = mark_run(&[], "3\n", &data);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("7 skipped"), "{text}");
    let _ = std::fs::remove_dir_all(&data);
}

/// A wrong ω_r in the peak question's (b), carried through to (c): (b) loses its A mark,
/// (c) gains M1 A1ft, marked on the student's own ω_r.
#[test]
fn mark_follows_through_from_a_student_s_own_earlier_part() {
    let (_, questions) = json(MARK_SEED, 10);
    let q = &questions[9];
    assert_eq!(q["topic"], "paper_resonance_peak");
    let p = &q["params"];
    let f = |k: &str| p[k].as_f64().unwrap();
    let (m, k, b, f0) = (f("mass"), f("stiffness"), f("damping"), f("force"));
    // ω0 for ω_r; A at ω0 is F0/(bω0), worked here from the parameters alone.
    let w0 = (k / m).sqrt();
    let beta = q["parts"][1]["answer"][0].as_f64().unwrap();
    let at_w0 = f0 / (b * w0);
    let key = |i: usize| {
        let v = &q["parts"][i]["answer"][0];
        resonance::format::sig(v.as_f64().unwrap(), 6)
    };
    let file = format!(
        "10a) {}\n10b) {}, {}\n10c) {}\n10d) {}\n",
        key(0),
        resonance::format::sig(beta, 6),
        resonance::format::sig(w0, 6),
        resonance::format::sig(at_w0, 6),
        key(3)
    );
    let data = temp_dir("ft");
    let out = mark_run(&["--json"], &file, &data);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let marks: Vec<Value> = serde_json::from_slice(&out.stdout).unwrap();
    let parts = marks[9]["parts"].as_array().unwrap();
    let codes = |i: usize| -> Vec<&str> {
        parts[i]["codes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c.as_str().unwrap())
            .collect()
    };
    assert_eq!(codes(0), ["M1", "A1"]);
    assert_eq!(codes(1), ["M1", "A0"]);
    assert_eq!(parts[1]["misconception"], "natural_for_resonant");
    assert_eq!(codes(2), ["M1", "A1ft"]);
    assert_eq!(parts[2]["ft"], true);
    assert!(
        parts[2]["feedback"]
            .as_str()
            .unwrap()
            .contains("Follow-through from your (b)"),
        "{}",
        parts[2]
    );
    assert_eq!(codes(3), ["M1", "A1"]);
    assert_eq!(marks[9]["awarded"], 7);
    assert_eq!(marks[9]["marks"], 8);
    assert_eq!(marks[9]["verdict"], "partial");
    // The text sheet says the same.
    let out = mark_run(&[], &file, &data);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("(c) M1 A1ft: 2/2"), "{text}");
    assert!(
        text.contains("10. in parts: the resonance peak: 7/8 marks"),
        "{text}"
    );
    let _ = std::fs::remove_dir_all(&data);
}

/// An unlabelled line answers the first part of a question in parts; labels that name no
/// question or part, a label on a single question, and two answers to one part are
/// refused, naming the line.
#[test]
fn mark_reads_part_labels_and_refuses_bad_ones_naming_the_line() {
    let data = temp_dir("labels");
    let keys = labelled_keys(7);
    // Line 8, unlabelled, answers 8(a).
    let first = keys[0].split_once(") ").unwrap().1.to_string();
    let mut lines = vec![String::new(); 7];
    lines.push(first);
    lines.extend(keys[1..].iter().cloned());
    let out = mark_run(&["--json"], &lines.join("\n"), &data);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let marks: Vec<Value> = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(marks[7]["verdict"], "right", "{}", marks[7]);
    for (file, says) in [
        ("11a) 3\n", "line 1"),
        ("8z) 3\n", "has parts a–e"),
        ("2a) 3\n", "not in parts"),
        ("8a) 3\n8a) 4\n", "line 2"),
        // Line 8, unlabelled, already answers 8(a).
        ("\n\n\n\n\n\n\n0.1\n8a) 3\n", "which line 8 answers"),
    ] {
        let out = mark_run(&[], file, &data);
        assert_eq!(out.status.code(), Some(2), "{file}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(says), "{file}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(out.stdout.is_empty());
    }
    let _ = std::fs::remove_dir_all(&data);
}

#[test]
fn mark_refuses_too_many_lines_and_an_unreadable_file() {
    let data = temp_dir("errors");
    let out = mark_run(&["--json"], &"3\n".repeat(11), &data);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("11 answer lines") && err.contains("10 questions"),
        "{err}"
    );
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(out.stdout.is_empty());
    // Blank lines past the last question are harmless.
    let out = mark_run(&["--json"], &format!("{}\n\n\n", "3\n".repeat(10)), &data);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for bad in [data.join("missing.txt"), data.clone()] {
        let out = run(&["practice", "--count", "3", "--mark", bad.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(2));
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("cannot read the answers"), "{err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
    }
    std::fs::write(data.join("binary.txt"), [0xff, 0xfe, 0x00, 0x41]).unwrap();
    let out = run(&[
        "practice",
        "--mark",
        data.join("binary.txt").to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("UTF-8"));
    let _ = std::fs::remove_dir_all(&data);
}

#[test]
fn print_writes_a_numbered_worksheet_and_an_answer_key() {
    let (_, questions) = json(7, 10);
    let out = run(&[
        "practice", "--seed", "7", "--count", "10", "--print", "--width", "60",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(!text.contains('\x1b'), "no escape codes");
    for line in text.lines() {
        assert!(line.chars().count() <= 60, "{line:?}");
    }
    let key = text.find("Answer key").expect("an answer key");
    for i in 1..=10 {
        let at = text
            .find(&format!("Question {i} ("))
            .unwrap_or_else(|| panic!("{i}\n{text}"));
        assert!(at < key);
        assert!(text[key..].contains(&format!("\n{i}. ")), "{i}");
    }
    // The key holds every answer, to four figures.
    for q in &questions {
        if let Value::Array(v) = &q["answer"] {
            // Typeset as the lessons are: one minus sign.
            let first = resonance::text::typeset(&resonance::format::num(v[0].as_f64().unwrap()));
            assert!(text[key..].contains(&first), "{first} not in the key");
        }
    }
    let ascii = run(&[
        "practice", "--seed", "7", "--count", "10", "--print", "--ascii",
    ]);
    assert!(ascii.status.success());
    assert!(
        ascii
            .stdout
            .iter()
            .all(|&b| b == b'\n' || (32..127).contains(&b))
    );
    // The same seed prints the same sheet.
    let again = run(&[
        "practice", "--seed", "7", "--count", "10", "--print", "--width", "60",
    ]);
    assert_eq!(again.stdout, text.as_bytes());
    // --ascii and --width are for text output only.
    let out = run(&["practice", "--seed", "7", "--width", "60"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--print"));
}

/// A question in parts prints as a paper sets it, [marks] after each part, and its key is
/// its mark scheme: each part's answer, then every mark with its code and what earns it.
#[test]
fn print_sets_a_question_in_parts_as_a_paper_and_keys_it_as_a_mark_scheme() {
    let (_, questions) = json(MARK_SEED, 10);
    let seed = MARK_SEED.to_string();
    let out = run(&[
        "practice", "--seed", &seed, "--count", "10", "--print", "--width", "100",
    ]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let key = text.find("Answer key").unwrap();
    let (sheet, answers) = text.split_at(key);
    for (i, q) in questions.iter().enumerate() {
        let Some(parts) = q["parts"].as_array() else {
            continue;
        };
        let n = i + 1;
        let head = format!("Question {n} (in parts: ");
        let at = sheet
            .find(&head)
            .unwrap_or_else(|| panic!("{head}\n{sheet}"));
        let rest = &sheet[at..];
        assert!(
            rest.lines()
                .next()
                .unwrap()
                .ends_with(&format!("[{} marks]", q["marks"])),
            "{rest}"
        );
        let mut from = 0;
        for p in parts {
            let line = format!("({}) ", p["label"].as_str().unwrap());
            let k = rest[from..]
                .find(&line)
                .unwrap_or_else(|| panic!("{line}\n{rest}"));
            from += k;
            let prompt_end = &rest[from..rest[from..]
                .find("Answer as")
                .map_or(rest.len(), |e| from + e)];
            assert!(
                prompt_end.contains(&format!("[{}]", p["marks"])),
                "{prompt_end}"
            );
        }
        let scheme = format!("{n}. Mark scheme [{} marks]", q["marks"]);
        let at = answers
            .find(&scheme)
            .unwrap_or_else(|| panic!("{scheme}\n{answers}"));
        let rest = &answers[at..];
        let rest = &rest[..rest.find(&format!("\n{}. ", n + 1)).unwrap_or(rest.len())];
        for code in ["M1 ", "A1 ", "1ft "] {
            assert!(rest.contains(code), "{code}\n{rest}");
        }
        for p in parts {
            assert!(
                rest.contains(&format!("({}) ", p["label"].as_str().unwrap())),
                "{rest}"
            );
        }
    }
    assert!(
        sheet.contains("3a), 3(a) or 3a:"),
        "how to answer a part in --mark"
    );
}

/// `--mark -` reads the answers from standard input.
#[test]
fn mark_reads_standard_input() {
    use std::io::Write as _;
    let (_, questions) = json(7, 2);
    let answers = format!(
        "{}\n{}\n",
        typed_answer(&questions[0]["answer"]),
        typed_answer(&questions[1]["answer"])
    );
    let mut child = Command::new(env!("CARGO_BIN_EXE_resonance"))
        .args([
            "practice", "--seed", "7", "--count", "2", "--mark", "-", "--json",
        ])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(answers.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success());
    let marks: Vec<Value> = serde_json::from_slice(&out.stdout).unwrap();
    assert!(marks.iter().all(|m| m["verdict"] == "right"), "{marks:?}");
}

// ---- `practice --due [--json]` ----

fn run_in(data: &std::path::Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_resonance"))
        .args(args)
        .env("XDG_DATA_HOME", data)
        .output()
        .unwrap()
}

fn due_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("resonance-due-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("resonance")).unwrap();
    dir
}

/// Every topic, tried or not, with exactly the five fields, `due` in RFC 3339.
#[test]
fn due_json_lists_every_topic_with_the_five_fields() {
    let dir = due_dir("json");
    // A record from before scheduling: phase tried, nothing else.
    std::fs::write(
        dir.join("resonance/progress.json"),
        r#"{"version":1,"topics":{"phase":{"attempts":3,"right_first_time":1,"hints_used":0}}}"#,
    )
    .unwrap();
    let out = run_in(&dir, &["practice", "--due", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows: Vec<Value> = serde_json::from_slice(&out.stdout).unwrap();
    let topics: Vec<&str> = rows.iter().map(|r| r["topic"].as_str().unwrap()).collect();
    let ids: Vec<&str> = resonance::practice::Topic::ALL
        .iter()
        .map(|t| t.id())
        .collect();
    assert_eq!(topics, ids);
    for r in &rows {
        let keys: BTreeSet<&str> = r.as_object().unwrap().keys().map(String::as_str).collect();
        assert_eq!(
            keys,
            BTreeSet::from(["topic", "attempts", "right_first_time", "mastery", "due"])
        );
        let due = r["due"].as_str().unwrap();
        assert!(chrono::DateTime::parse_from_rfc3339(due).is_ok(), "{due}");
        let m = r["mastery"].as_u64().unwrap();
        assert!(m <= 100);
    }
    let phase = rows.iter().find(|r| r["topic"] == "phase").unwrap();
    assert_eq!(phase["attempts"], 3);
    assert_eq!(phase["right_first_time"], 1);
    assert!(phase["mastery"].as_u64().unwrap() > 0);
    let roots = rows.iter().find(|r| r["topic"] == "roots").unwrap();
    assert_eq!(
        (roots["attempts"].as_u64(), roots["mastery"].as_u64()),
        (Some(0), Some(0))
    );
    // The plain listing names every topic in full.
    let out = run_in(&dir, &["practice", "--due"]);
    let text = String::from_utf8(out.stdout).unwrap();
    for t in resonance::practice::Topic::ALL {
        assert!(text.contains(t.label()), "{} missing:\n{text}", t.label());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--count` belongs to the set's outputs: on its own (the Practice screen, which asks
/// until the student stops) it is refused, saying where it applies, rather than ignored.
#[test]
fn a_count_the_screen_would_ignore_is_refused_saying_where_it_applies() {
    for args in [
        &["practice", "--count", "5"][..],
        &["practice", "--seed", "3", "--count", "5", "--no-save"][..],
        &["practice", "--count", "5", "--line"][..],
    ] {
        let out = run(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("'--count"), "{args:?}: {err}");
    }
    // Where it applies, it is taken.
    let out = run(&["practice", "--seed", "3", "--count", "5", "--json"]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v.as_array().map(Vec::len), Some(5));
}

#[test]
fn exam_flags_are_checked() {
    for (args, words) in [
        (&["practice", "--exam", "0"][..], "from 1 to 100"),
        (
            &["practice", "--exam", "5", "--minutes", "0"][..],
            "from 1 to 600",
        ),
        (
            &["practice", "--exam", "5", "--json"][..],
            "cannot be used with",
        ),
        (
            &["practice", "--review", "--due"][..],
            "cannot be used with",
        ),
    ] {
        let out = run(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(words), "{args:?}: {err}");
    }
}

/// The listing as a student reads it, on a scripted history at a fixed time.
#[test]
fn due_listing_snapshot() {
    use chrono::TimeZone;
    use resonance::practice::records::schedule::{Grade, listing};
    use resonance::practice::{ProgressStore, Records, Topic};
    let t = |d, h, m| {
        chrono::Utc
            .with_ymd_and_hms(2026, 3, d, h, m, 0)
            .single()
            .unwrap()
    };
    let mut store = ProgressStore::in_memory();
    let mut records = Records::default();
    for (when, topic, grade) in [
        (t(1, 9, 0), Topic::Phase, Grade::Wrong),
        (t(1, 9, 5), Topic::Roots, Grade::RightFirstTime),
        (t(1, 9, 20), Topic::Roots, Grade::RightFirstTime),
        (t(2, 9, 0), Topic::Amplitude, Grade::RightAfterHelp),
        (t(3, 18, 0), Topic::NaturalFrequency, Grade::RightFirstTime),
    ] {
        store.review(topic, grade, when);
        let r = records.entry(topic);
        r.attempts += 1;
        if grade == Grade::RightFirstTime {
            r.right_first_time += 1;
        }
    }
    store.add(&records);
    let text = listing(&store.standings(t(3, 18, 5)), t(3, 18, 5));
    insta::with_settings!({snapshot_path => "../../snapshots", prepend_module_to_snapshot => false, omit_expression => true}, {
        insta::assert_snapshot!("practice_due_listing", text);
    });
}

/// Every pair of `practice` flags that cannot be combined is refused, naming both (two
/// things to do at once, or a flag the other would ignore); every other pair is taken.
/// The teacher's flags (`--csv`, `--export`, `--out`, `--report`) keep the same rule.
#[test]
fn each_pair_of_flags_that_cannot_be_combined_is_refused_naming_both() {
    let dir = due_dir("pairs");
    let answers = dir.join("answers.txt");
    std::fs::write(&answers, "1\n").unwrap();
    let answers = answers.to_str().unwrap();
    let progress = dir.join("progress-copy.json");
    std::fs::write(&progress, "{}").unwrap();
    let progress = progress.to_str().unwrap();
    let out_file = dir.join("quiz.gift");
    let out_file = out_file.to_str().unwrap();
    let flags: [(&str, &[&str]); 18] = [
        ("--seed", &["--seed", "3"]),
        ("--count", &["--count", "2"]),
        ("--json", &["--json"]),
        ("--where", &["--where"]),
        ("--no-save", &["--no-save"]),
        ("--exam", &["--exam", "2"]),
        ("--minutes", &["--minutes", "3"]),
        ("--review", &["--review"]),
        ("--due", &["--due"]),
        ("--mark", &["--mark", answers]),
        ("--print", &["--print"]),
        ("--ascii", &["--ascii"]),
        ("--width", &["--width", "60"]),
        ("--csv", &["--csv"]),
        ("--export", &["--export", "gift"]),
        ("--out", &["--out", out_file]),
        ("--report", &["--report", progress]),
        ("--line", &["--line"]),
    ];
    // What each flag does with the others: the pairs that go together.
    let together = [
        "--seed --count",
        "--seed --json",
        "--seed --no-save",
        "--seed --exam",
        "--seed --minutes",
        "--seed --review",
        "--seed --mark",
        "--seed --print",
        "--seed --ascii",
        "--seed --width",
        "--count --json",
        "--count --no-save",
        "--count --mark",
        "--count --print",
        "--count --ascii",
        "--count --width",
        "--json --due",
        "--json --mark",
        "--no-save --exam",
        "--no-save --minutes",
        "--no-save --review",
        "--exam --minutes",
        "--mark --ascii",
        "--mark --width",
        "--print --ascii",
        "--print --width",
        "--ascii --width",
        "--seed --line",
        "--no-save --line",
        "--exam --line",
        "--minutes --line",
        "--review --line",
        "--seed --csv",
        "--count --csv",
        "--mark --csv",
        "--csv --report",
        "--seed --export",
        "--count --export",
        "--export --out",
        "--seed --out",
        "--count --out",
        "--json --report",
        "--ascii --report",
        "--width --report",
    ];
    let mut refused = 0;
    for (i, (a, a_args)) in flags.iter().enumerate() {
        for (b, b_args) in &flags[i + 1..] {
            let mut args = vec!["practice"];
            args.extend_from_slice(a_args);
            args.extend_from_slice(b_args);
            let out = run_in(&dir, &args);
            let err = String::from_utf8_lossy(&out.stderr);
            if together.contains(&format!("{a} {b}").as_str()) {
                assert!(!err.contains("cannot be used with"), "{args:?}: {err}");
            } else {
                refused += 1;
                assert_eq!(out.status.code(), Some(2), "{args:?} was taken: {err}");
                assert!(
                    err.contains(&format!("'{a}")) && err.contains(&format!("'{b}")),
                    "{args:?}: the message should name both flags: {err}"
                );
            }
        }
    }
    assert_eq!(refused, 18 * 17 / 2 - together.len());
    let _ = std::fs::remove_dir_all(&dir);
}

/// Answers holding a control character (an escape sequence, a C1 CSI, a right-to-left
/// override) are refused, naming the character; on the mark sheet and in JSON what was
/// given is shown with it as an escape, never raw.
#[test]
fn answers_holding_control_characters_are_refused_and_shown_never_raw() {
    let dir = due_dir("controls");
    let file = dir.join("answers.txt");
    std::fs::write(&file, "2.6\u{1b}]0;owned\u{7}\n\u{9b}2J1\n\u{202e}3.1\n").unwrap();
    let file = file.to_str().unwrap();
    for json in [false, true] {
        let mut args = vec!["practice", "--seed", "7", "--count", "3", "--mark", file];
        if json {
            args.push("--json");
        }
        let out = run_in(&dir, &args);
        assert!(out.status.success(), "{args:?}: {out:?}");
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(
            !text.chars().any(|c| resonance::text::acts(c) && c != '\n'),
            "{args:?}: a control character reached stdout: {text:?}"
        );
        for (given, shown) in [
            ("2.6^[]0;owned^G", "^["),
            ("<U+009B>2J1", "<U+009B>"),
            ("<U+202E>3.1", "<U+202E>"),
        ] {
            let named = format!("holds the control character {shown}");
            if json {
                let marks: Vec<Value> = serde_json::from_str(&text).unwrap();
                let m = marks
                    .iter()
                    .find(|m| m["given"] == given)
                    .unwrap_or_else(|| panic!("no mark with given {given:?}: {marks:?}"));
                assert_eq!(m["verdict"], "unreadable", "{m}");
                assert!(m["feedback"].as_str().unwrap().contains(&named), "{m}");
            } else {
                assert!(text.contains(&format!("Given: {given}")), "{text}");
                assert!(text.contains(&named), "{text}");
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
