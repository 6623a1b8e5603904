//! For teachers, through the real binary: the set exported (`--export`, `--out`), a class
//! of answer files marked in one run (`--mark FILE...` as text, JSON and CSV) checked
//! against each student's own mark sheet, and a class's progress files reported without
//! being changed (`--report`).

use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_resonance"))
        .args(args)
        .env_remove("XDG_DATA_HOME")
        .output()
        .unwrap()
}

fn temp_dir(name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("resonance-classroom-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn stdout(out: &Output) -> String {
    String::from_utf8(out.stdout.clone()).unwrap()
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn questions(seed: u64, count: usize) -> Vec<Value> {
    let out = run(&[
        "practice",
        "--seed",
        &seed.to_string(),
        "--count",
        &count.to_string(),
        "--json",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    serde_json::from_slice(&out.stdout).unwrap()
}

/// The expected answer as a student would type it (`answer` of a question or a part).
fn typed_answer(topic: &Value, answer: &Value) -> String {
    let n = |x: &Value| resonance::format::sig(x.as_f64().unwrap(), 6);
    match answer {
        Value::String(s) => s.clone(),
        Value::Array(v) if topic == "roots" => {
            format!("{} + {}i, {} + {}i", n(&v[0]), n(&v[1]), n(&v[2]), n(&v[3]))
        }
        Value::Array(v) => v.iter().map(n).collect::<Vec<_>>().join(", "),
        Value::Object(o) => o["expression"].as_str().unwrap().to_string(),
        other => panic!("{other}"),
    }
}

/// One answer in a student's pattern: right, a sign slip, a wild value, skipped (None),
/// unreadable.
fn patterned(k: usize, topic: &Value, answer: &Value) -> Option<String> {
    match k % 7 {
        0..=2 => Some(typed_answer(topic, answer)),
        3 => Some(match answer {
            Value::Array(v) if v.len() == 1 => format!("{}", -v[0].as_f64().unwrap()),
            _ => typed_answer(topic, answer),
        }),
        4 => Some("123456".to_string()),
        5 => None,
        _ => Some("sqrt(".to_string()),
    }
}

// ---- `--export` ----

#[test]
fn the_export_goes_to_stdout_or_a_file_with_what_was_left_out_on_stderr() {
    let dir = temp_dir("export");
    let qs = questions(5, 26);
    let functions: Vec<usize> = qs
        .iter()
        .enumerate()
        .filter(|(_, q)| {
            q["answer"].is_object()
                || q["parts"]
                    .as_array()
                    .is_some_and(|p| p.iter().all(|p| p["answer"].is_object()))
        })
        .map(|(i, _)| i + 1)
        .collect();
    assert!(!functions.is_empty());
    for format in ["gift", "moodle-xml"] {
        let to_stdout = run(&[
            "practice", "--seed", "5", "--count", "26", "--export", format,
        ]);
        assert!(to_stdout.status.success(), "{}", stderr(&to_stdout));
        let err = stderr(&to_stdout);
        let listed: Vec<String> = functions.iter().map(|n| n.to_string()).collect();
        assert!(
            err.contains(&format!("{} left out", functions.len()))
                && err.contains(&listed.join(", ")),
            "the summary counts and names what was left out: {err}"
        );
        assert!(
            err.contains(&format!(
                "{} of 26 questions exported",
                26 - functions.len()
            )),
            "{err}"
        );
        // The same bytes in a file, which replaces the old one whole.
        let file = dir.join(format!("quiz.{format}"));
        std::fs::write(
            &file,
            "an older export, much longer than nothing\n".repeat(1000),
        )
        .unwrap();
        let f = file.to_str().unwrap();
        let to_file = run(&[
            "practice", "--seed", "5", "--count", "26", "--export", format, "--out", f,
        ]);
        assert!(to_file.status.success(), "{}", stderr(&to_file));
        assert!(to_file.stdout.is_empty());
        assert_eq!(std::fs::read(&file).unwrap(), to_stdout.stdout);
        assert!(stderr(&to_file).contains(f));
    }
    // Nothing left beside the files: the write went through a temporary file, renamed.
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["quiz.gift", "quiz.moodle-xml"]);
    // A folder that is not there: refused, naming the file.
    let nowhere = dir.join("no-such-folder").join("quiz.gift");
    let out = run(&[
        "practice",
        "--export",
        "gift",
        "--out",
        nowhere.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("quiz.gift"), "{}", stderr(&out));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_new_flags_refuse_what_they_cannot_go_with_naming_both() {
    for (args, a, b) in [
        (
            &["--export", "gift", "--mark", "x.txt"][..],
            "--export",
            "--mark",
        ),
        (&["--export", "gift", "--print"][..], "--export", "--print"),
        (&["--export", "gift", "--json"][..], "--export", "--json"),
        (
            &["--out", "q.gift", "--mark", "x.txt"][..],
            "--out",
            "--mark",
        ),
        (&["--report", "p.json", "--due"][..], "--report", "--due"),
        (
            &["--report", "p.json", "--mark", "x.txt"][..],
            "--report",
            "--mark",
        ),
        (
            &["--report", "p.json", "--seed", "3"][..],
            "--report",
            "--seed",
        ),
        (
            &["--csv", "--json", "--mark", "x.txt"][..],
            "--csv",
            "--json",
        ),
    ] {
        let mut all = vec!["practice"];
        all.extend_from_slice(args);
        let out = run(&all);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = stderr(&out);
        assert!(
            err.contains(&format!("'{a}")) && err.contains(&format!("'{b}")),
            "{args:?}: {err}"
        );
    }
    let out = run(&["practice", "--out", "q.gift"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--export"));
    let out = run(&["practice", "--csv"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--mark") && stderr(&out).contains("--report"));
}

// ---- a class marked in one run ----

/// A class of 24 students (one named with a comma and a quote, for the CSV), each
/// answering seed 11's ten questions (three of them in parts) in their own pattern:
/// right, a sign slip, a wild value, skipped, unreadable; a part's answer on a line
/// labelled `3a)` after the others.
fn write_class(dir: &Path, qs: &[Value]) -> Vec<PathBuf> {
    (0..24)
        .map(|i| {
            let name = if i == 5 {
                "o\"neil, pat".to_string()
            } else {
                format!("s{i:02}")
            };
            let mut lines: Vec<String> = Vec::new();
            let mut labelled: Vec<String> = Vec::new();
            for (j, q) in qs.iter().enumerate() {
                match q["parts"].as_array() {
                    None => lines.push(
                        patterned(i * 7 + j * 3 + i / 5, &q["topic"], &q["answer"])
                            .unwrap_or_default(),
                    ),
                    Some(parts) => {
                        lines.push(String::new());
                        for (k, p) in parts.iter().enumerate() {
                            let k = i * 7 + j * 3 + k * 5 + i / 5;
                            if let Some(a) = patterned(k, &q["topic"], &p["answer"]) {
                                let label = p["label"].as_str().unwrap();
                                labelled.push(format!("{}{label}) {a}", j + 1));
                            }
                        }
                    }
                }
            }
            lines.extend(labelled);
            let file = dir.join(format!("{name}.txt"));
            std::fs::write(&file, lines.join("\n") + "\n").unwrap();
            file
        })
        .collect()
}

/// A question's marks gained and available on a student's own `--mark --json` object:
/// a single question is worth 2 (M1 A1 right, M1 A0 close), a question in parts its own.
fn marks_of(m: &Value) -> (u64, u64) {
    match m["marks"].as_u64() {
        Some(marks) => (m["awarded"].as_u64().unwrap(), marks),
        None => (
            match m["verdict"].as_str().unwrap() {
                "right" => 2,
                "close" => 1,
                _ => 0,
            },
            2,
        ),
    }
}

/// The misconceptions a student's object names: its own, or each of its parts'.
fn named_in(m: &Value) -> Vec<String> {
    match m["parts"].as_array() {
        Some(parts) => parts
            .iter()
            .filter_map(|p| p["misconception"].as_str().map(String::from))
            .collect(),
        None => m["misconception"]
            .as_str()
            .map(String::from)
            .into_iter()
            .collect(),
    }
}

/// Each student's marks as `--mark FILE --json` gives them alone.
fn alone(file: &Path, seed: &str, count: &str) -> Vec<Value> {
    let out = run(&[
        "practice",
        "--seed",
        seed,
        "--count",
        count,
        "--mark",
        file.to_str().unwrap(),
        "--json",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn a_class_marked_in_one_run_agrees_with_each_student_s_own_marks() {
    let dir = temp_dir("class");
    let qs = questions(11, 10);
    let files = write_class(&dir, &qs);
    let names: Vec<String> = files
        .iter()
        .map(|f| f.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    let own: Vec<Vec<Value>> = files.iter().map(|f| alone(f, "11", "10")).collect();
    let mut args = vec!["practice", "--seed", "11", "--count", "10", "--mark"];
    let paths: Vec<&str> = files.iter().map(|f| f.to_str().unwrap()).collect();
    args.extend_from_slice(&paths);
    let mut json_args = args.clone();
    json_args.push("--json");
    let out = run(&json_args);
    assert!(out.status.success(), "{}", stderr(&out));
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap();
    let keys: Vec<&str> = doc
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    assert_eq!(keys, ["students", "summary"]);
    // In the order the contract gives them.
    let raw = stdout(&out);
    let at = |k: &str| raw.find(&format!("\"{k}\":")).unwrap();
    assert!(at("students") < at("name") && at("name") < at("questions"));
    assert!(at("questions") < at("awarded") && at("awarded") < at("marks"));
    assert!(at("marks") < at("summary"));

    // Each student: the questions exactly as their own mark sheet gives them, and the
    // total counted from those.
    let students = doc["students"].as_array().unwrap();
    assert_eq!(students.len(), 24);
    let mut verdicts = BTreeSet::new();
    for ((s, name), marks) in students.iter().zip(&names).zip(&own) {
        let keys: BTreeSet<&str> = s.as_object().unwrap().keys().map(String::as_str).collect();
        assert_eq!(
            keys,
            BTreeSet::from(["name", "questions", "awarded", "marks"])
        );
        assert_eq!(s["name"], name.as_str());
        assert_eq!(s["questions"].as_array().unwrap(), marks);
        let (gained, available) = marks
            .iter()
            .map(marks_of)
            .fold((0, 0), |(g, a), (x, y)| (g + x, a + y));
        assert_eq!(s["awarded"], gained);
        assert_eq!(s["marks"], available);
        verdicts.extend(
            marks
                .iter()
                .map(|m| m["verdict"].as_str().unwrap().to_string()),
        );
    }
    // The class is right and wrong in every way a mark can be.
    for v in ["right", "wrong", "skipped", "unreadable", "partial"] {
        assert!(verdicts.contains(v), "no {v} in {verdicts:?}");
    }

    // The summary, counted here from the students' own marks.
    let summary = &doc["summary"];
    let facility = |q: usize| {
        let (g, a) = own
            .iter()
            .map(|m| marks_of(&m[q]))
            .fold((0, 0), |(g, a), (x, y)| (g + x, a + y));
        g as f64 / a as f64
    };
    for (j, q) in summary["questions"].as_array().unwrap().iter().enumerate() {
        assert_eq!(q["index"], j);
        assert_eq!(q["topic"], qs[j]["topic"]);
        assert!(
            (q["facility"].as_f64().unwrap() - facility(j)).abs() < 1e-12,
            "{q}"
        );
    }
    let mut by_topic: BTreeMap<&str, (u64, u64)> = BTreeMap::new();
    for m in own.iter().flatten() {
        let e = by_topic.entry(m["topic"].as_str().unwrap()).or_default();
        let (g, a) = marks_of(m);
        e.0 += g;
        e.1 += a;
    }
    let topics = summary["topics"].as_array().unwrap();
    assert_eq!(topics.len(), by_topic.len());
    let mut last = 0.0;
    for t in topics {
        let (right, all) = by_topic[t["topic"].as_str().unwrap()];
        let f = t["facility"].as_f64().unwrap();
        assert!((f - right as f64 / all as f64).abs() < 1e-12, "{t}");
        assert!(f >= last, "weakest first: {topics:?}");
        last = f;
    }
    let mut met: BTreeMap<String, (usize, Vec<String>)> = BTreeMap::new();
    for (marks, name) in own.iter().zip(&names) {
        for m in marks {
            for id in named_in(m) {
                let e = met.entry(id).or_default();
                e.0 += 1;
                if !e.1.contains(name) {
                    e.1.push(name.clone());
                }
            }
        }
    }
    assert!(
        !met.is_empty(),
        "the class shows at least one misconception"
    );
    let listed = summary["misconceptions"].as_array().unwrap();
    assert_eq!(listed.len(), met.len());
    let mut last = usize::MAX;
    for m in listed {
        let (count, who) = &met[m["id"].as_str().unwrap()];
        assert_eq!(m["count"], *count);
        let students: Vec<&str> = m["students"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s.as_str().unwrap())
            .collect();
        assert_eq!(students, *who);
        assert!(*count <= last, "most common first");
        last = *count;
    }

    // The CSV, read back by a CSV reader: one row per student and question.
    let mut csv_args = args.clone();
    csv_args.push("--csv");
    let out = run(&csv_args);
    assert!(out.status.success(), "{}", stderr(&out));
    let mut reader = csv::Reader::from_reader(out.stdout.as_slice());
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    assert_eq!(
        header,
        [
            "student",
            "question",
            "part",
            "topic",
            "verdict",
            "awarded",
            "marks",
            "misconception"
        ]
    );
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    // The rows each student's own marks call for: one per single question, one per part.
    let mut wanted: Vec<Vec<String>> = Vec::new();
    for (marks, name) in own.iter().zip(&names) {
        for (j, m) in marks.iter().enumerate() {
            let topic = m["topic"].as_str().unwrap().to_string();
            match m["parts"].as_array() {
                None => {
                    let (g, a) = marks_of(m);
                    wanted.push(vec![
                        name.clone(),
                        (j + 1).to_string(),
                        String::new(),
                        topic,
                        m["verdict"].as_str().unwrap().to_string(),
                        g.to_string(),
                        a.to_string(),
                        m["misconception"].as_str().unwrap_or("").to_string(),
                    ]);
                }
                Some(parts) => {
                    for p in parts {
                        wanted.push(vec![
                            name.clone(),
                            (j + 1).to_string(),
                            p["label"].as_str().unwrap().to_string(),
                            topic.clone(),
                            p["verdict"].as_str().unwrap().to_string(),
                            p["awarded"].to_string(),
                            p["marks"].to_string(),
                            p["misconception"].as_str().unwrap_or("").to_string(),
                        ]);
                    }
                }
            }
        }
    }
    assert!(wanted.iter().any(|w| !w[2].is_empty()), "rows for parts");
    assert_eq!(rows.len(), wanted.len());
    for (row, w) in rows.iter().zip(&wanted) {
        let got: Vec<&str> = row.iter().collect();
        assert_eq!(got, w.iter().map(String::as_str).collect::<Vec<_>>());
    }
    assert!(
        stdout(&out).contains("\"o\"\"neil, pat\""),
        "RFC 4180 quoting"
    );

    // As text, with a file that cannot be read among them: named, the rest marked, and
    // the exit status says so.
    let missing = dir.join("absent.txt");
    let mut text_args = args.clone();
    text_args.push(missing.to_str().unwrap());
    let out = run(&text_args);
    assert_eq!(out.status.code(), Some(2));
    let text = stdout(&out);
    assert!(stderr(&out).contains("absent.txt"), "{}", stderr(&out));
    assert!(
        text.contains("24 students marked, 1 file not read"),
        "{text}"
    );
    assert!(text.contains("Not marked:") && text.contains("absent.txt"));
    assert_eq!(text.matches("Mark sheet: seed 11").count(), 24);
    for (name, marks) in names.iter().zip(&own) {
        assert!(text.contains(&format!("Student: {name}\n")), "{name}");
        let (gained, available) = marks
            .iter()
            .map(marks_of)
            .fold((0, 0), |(g, a), (x, y)| (g + x, a + y));
        let line = text
            .lines()
            .skip_while(|l| l.trim() != "Totals")
            .find(|l| l.trim_start().starts_with(&format!("{name} ")))
            .unwrap_or_else(|| panic!("no total for {name}"));
        assert!(line.contains(&format!("{gained}/{available}")), "{line}");
    }
    for j in 0..qs.len() {
        let pct = format!("{:.0}%", 100.0 * facility(j));
        let line = text
            .lines()
            .skip_while(|l| !l.starts_with("Questions."))
            .find(|l| l.trim_start().starts_with(&format!("{} ", j + 1)))
            .unwrap();
        assert!(line.contains(&pct), "{line} should show {pct}");
        // Under a question in parts, each part's facility.
        let Some(parts) = qs[j]["parts"].as_array() else {
            continue;
        };
        let below: Vec<&str> = text
            .lines()
            .skip_while(|l| !l.starts_with("Questions."))
            .skip_while(|l| !l.trim_start().starts_with(&format!("{} ", j + 1)))
            .skip(1)
            .take(parts.len())
            .collect();
        for (k, (p, l)) in parts.iter().zip(&below).enumerate() {
            let (g, a) = own.iter().fold((0, 0), |(g, a), m| {
                let part = &m[j]["parts"][k];
                (
                    g + part["awarded"].as_u64().unwrap(),
                    a + part["marks"].as_u64().unwrap(),
                )
            });
            let label = format!("({})", p["label"].as_str().unwrap());
            assert!(l.trim_start().starts_with(&label), "{l}");
            assert!(l.contains(&format!("{g}/{a}")), "{l} should show {g}/{a}");
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn one_answer_file_with_csv_is_the_class_table_for_one_student() {
    let dir = temp_dir("one-csv");
    let qs = questions(11, 10);
    let files = write_class(&dir, &qs);
    let out = run(&[
        "practice",
        "--seed",
        "11",
        "--mark",
        files[0].to_str().unwrap(),
        "--csv",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let own = alone(&files[0], "11", "10");
    let mut reader = csv::Reader::from_reader(out.stdout.as_slice());
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    let parts: usize = own
        .iter()
        .map(|m| m["parts"].as_array().map_or(1, Vec::len))
        .sum();
    assert_eq!(rows.len(), parts);
    assert!(rows.iter().all(|r| &r[0] == "s00"));
    let singles: Vec<&csv::StringRecord> = rows.iter().filter(|r| r[2].is_empty()).collect();
    let own_singles: Vec<&Value> = own.iter().filter(|m| m["parts"].is_null()).collect();
    assert_eq!(singles.len(), own_singles.len());
    for (row, m) in singles.iter().zip(own_singles) {
        assert_eq!(&row[4], m["verdict"].as_str().unwrap());
    }
    // One file that cannot be read is refused as one file always was.
    let out = run(&["practice", "--mark", "/no/such/answers.txt", "--csv"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    assert!(stderr(&out).contains("cannot read the answers"));
    let _ = std::fs::remove_dir_all(&dir);
}

// ---- `--report` ----

/// A real progress file, written through the store as the tutor writes it.
fn progress_file(path: &Path, history: &[(&str, bool)], slips: &[&str]) {
    use resonance::practice::records::schedule::Grade;
    use resonance::practice::{ProgressStore, Records, Topic};
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    let (mut store, _) = ProgressStore::open(path).unwrap();
    let mut records = Records::default();
    let start = chrono::Utc::now() - chrono::Duration::days(20);
    for (i, (topic, right)) in history.iter().enumerate() {
        let topic = Topic::from_id(topic).unwrap();
        let grade = if *right {
            Grade::RightFirstTime
        } else {
            Grade::Wrong
        };
        store.review(topic, grade, start + chrono::Duration::days(i as i64 * 2));
        let r = records.entry(topic);
        r.attempts += 1;
        r.right_first_time += u32::from(*right);
    }
    store.add(&records);
    for s in slips {
        store.record_misconception(s);
    }
    store.save().unwrap();
    // The save is done (no other tutor holds the lock) before the store goes.
    let _ = store.finish(std::time::Duration::from_secs(10), |_| {});
}

/// Every file under `dir` with its bytes and modification time.
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, (Vec<u8>, std::time::SystemTime)> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                let meta = std::fs::metadata(&p).unwrap();
                out.insert(
                    p.clone(),
                    (std::fs::read(&p).unwrap(), meta.modified().unwrap()),
                );
            }
        }
    }
    out
}

#[test]
fn a_class_s_progress_is_reported_from_files_that_are_never_changed() {
    let dir = temp_dir("report");
    let ann = dir.join("ann").join("resonance").join("progress.json");
    let bob = dir.join("bob.json");
    let cara = dir.join("cara").join("progress.json");
    progress_file(
        &ann,
        &[
            ("roots", false),
            ("roots", true),
            ("phase", true),
            ("phase", true),
        ],
        &["sign", "arctan_quadrant"],
    );
    progress_file(
        &bob,
        &[("roots", false), ("roots", false), ("damping_case", true)],
        &["sign"],
    );
    progress_file(
        &cara,
        &[("phase", false), ("roots", true)],
        &["sign", "sign"],
    );
    let corrupt = dir.join("dan.json");
    std::fs::write(&corrupt, "{ not json").unwrap();
    let newer = dir.join("eve.json");
    std::fs::write(&newer, r#"{"version": 99, "topics": {}}"#).unwrap();
    let missing = dir.join("fay.json");
    let before = snapshot(&dir);
    let files = [&ann, &bob, &cara, &corrupt, &newer, &missing];
    let paths: Vec<&str> = files.iter().map(|f| f.to_str().unwrap()).collect();
    let mut args = vec!["practice", "--report"];
    args.extend_from_slice(&paths);

    let out = run(&args);
    assert_eq!(out.status.code(), Some(2), "three files were skipped");
    let text = stdout(&out);
    let err = stderr(&out);
    for skipped in ["dan.json", "eve.json", "fay.json"] {
        assert!(
            err.contains(skipped) && text.contains(skipped),
            "{skipped}: {err}"
        );
    }
    assert!(text.contains("newer resonance"), "{text}");
    assert!(text.contains("3 students, 3 files skipped"), "{text}");
    let mut json_args = args.clone();
    json_args.push("--json");
    let json_out = run(&json_args);
    let mut csv_args = args.clone();
    csv_args.push("--csv");
    let csv_out = run(&csv_args);
    // Nothing changed, nothing added: no lock, no file moved aside, no temporary file.
    assert_eq!(snapshot(&dir), before);

    // Each student's topics as their own `--due --json` gives them (on a copy, in the
    // place the tutor keeps it).
    let doc: Value = serde_json::from_slice(&json_out.stdout).unwrap();
    let students = doc["students"].as_array().unwrap();
    let names: Vec<&str> = students
        .iter()
        .map(|s| s["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["ann", "bob", "cara"]);
    for (s, file) in students.iter().zip([&ann, &bob, &cara]) {
        let home = temp_dir(&format!("due-{}", s["name"].as_str().unwrap()));
        std::fs::create_dir_all(home.join("resonance")).unwrap();
        std::fs::copy(file, home.join("resonance").join("progress.json")).unwrap();
        let due = Command::new(env!("CARGO_BIN_EXE_resonance"))
            .args(["practice", "--due", "--json"])
            .env("XDG_DATA_HOME", &home)
            .output()
            .unwrap();
        let due: Vec<Value> = serde_json::from_slice(&due.stdout).unwrap();
        let topics = s["topics"].as_array().unwrap();
        assert_eq!(topics.len(), due.len());
        for (t, d) in topics.iter().zip(&due) {
            assert_eq!(t["topic"], d["topic"]);
            assert_eq!(t["attempts"], d["attempts"]);
            assert_eq!(t["right_first_time"], d["right_first_time"]);
            let (a, b) = (
                t["mastery"].as_i64().unwrap(),
                d["mastery"].as_i64().unwrap(),
            );
            assert!((a - b).abs() <= 1, "{t} against {d}");
        }
        let _ = std::fs::remove_dir_all(&home);
    }
    // The weakest topics: the mean mastery of those who tried each, weakest first.
    let summary = &doc["summary"];
    let across = summary["topics"].as_array().unwrap();
    let mean = |topic: &str| {
        let tried: Vec<f64> = students
            .iter()
            .filter_map(|s| {
                s["topics"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .find(|t| t["topic"] == topic && t["attempts"].as_u64().unwrap() > 0)
                    .map(|t| t["mastery"].as_f64().unwrap())
            })
            .collect();
        (!tried.is_empty()).then(|| tried.iter().sum::<f64>() / tried.len() as f64)
    };
    let first: Vec<&str> = across
        .iter()
        .take(3)
        .map(|t| t["topic"].as_str().unwrap())
        .collect();
    let mut tried = vec!["roots", "phase", "damping_case"];
    tried.sort_by(|a, b| mean(a).partial_cmp(&mean(b)).unwrap());
    assert_eq!(first, tried);
    for t in across.iter().take(3) {
        let m = mean(t["topic"].as_str().unwrap()).unwrap();
        assert!((t["mastery"].as_f64().unwrap() - m).abs() <= 0.05, "{t}");
    }
    for t in across.iter().take(3) {
        let topic = t["topic"].as_str().unwrap();
        let tried = students
            .iter()
            .filter(|s| {
                s["topics"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .any(|x| x["topic"] == topic && x["attempts"].as_u64().unwrap() > 0)
            })
            .count();
        assert_eq!(t["tried"], tried, "{t}");
    }
    assert!(
        across[3..]
            .iter()
            .all(|t| t["mastery"].is_null() && t["tried"] == 0)
    );
    // The misconceptions met, most first, with who met them.
    assert_eq!(
        summary["misconceptions"],
        serde_json::json!([
            {"id": "sign", "count": 4, "students": ["ann", "bob", "cara"]},
            {"id": "arctan_quadrant", "count": 1, "students": ["ann"]},
        ])
    );
    // The grid as text: a row per student, a column per topic.
    let grid_row = text
        .lines()
        .find(|l| l.starts_with("bob "))
        .expect("a row for bob");
    assert_eq!(
        grid_row.split_whitespace().count(),
        1 + grid_row_columns(&text)
    );
    // The CSV, read back: one row per student and topic.
    let mut reader = csv::Reader::from_reader(csv_out.stdout.as_slice());
    assert_eq!(
        reader.headers().unwrap().iter().collect::<Vec<_>>(),
        [
            "student",
            "topic",
            "attempts",
            "right_first_time",
            "mastery",
            "level"
        ]
    );
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 3 * resonance::practice::Topic::ALL.len());
    for (k, row) in rows.iter().enumerate() {
        let s = &students[k / resonance::practice::Topic::ALL.len()];
        let t = &s["topics"][k % resonance::practice::Topic::ALL.len()];
        assert_eq!(&row[0], s["name"].as_str().unwrap());
        assert_eq!(&row[1], t["topic"].as_str().unwrap());
        assert_eq!(&row[2], t["attempts"].to_string().as_str());
        assert_eq!(&row[5], t["level"].as_str().unwrap());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// How many topic columns the grid's first block has.
fn grid_row_columns(text: &str) -> usize {
    text.lines()
        .find(|l| l.starts_with("student "))
        .map(|l| l.split_whitespace().count() - 1)
        .unwrap_or(0)
}

/// `--ascii` holds for the class's sheets and summary and for the progress report: every
/// byte printable ASCII, and `--width` is kept.
#[test]
fn the_class_and_the_report_in_ascii_fit_the_width() {
    let dir = temp_dir("ascii");
    let qs = questions(11, 10);
    let files = write_class(&dir, &qs);
    let paths: Vec<&str> = files.iter().take(4).map(|f| f.to_str().unwrap()).collect();
    let mut args = vec![
        "practice", "--seed", "11", "--count", "10", "--ascii", "--width", "60", "--mark",
    ];
    args.extend_from_slice(&paths);
    let out = run(&args);
    assert!(out.status.success(), "{}", stderr(&out));
    let progress = dir.join("ann.json");
    progress_file(
        &progress,
        &[("phase", true), ("roots", false)],
        &["phase_lead"],
    );
    let report = run(&[
        "practice",
        "--report",
        progress.to_str().unwrap(),
        "--ascii",
        "--width",
        "60",
    ]);
    assert!(report.status.success(), "{}", stderr(&report));
    for text in [stdout(&out), stdout(&report)] {
        assert!(
            text.bytes()
                .all(|b| b == b'\n' || (b' '..=b'~').contains(&b)),
            "{text}"
        );
        for line in text.lines() {
            assert!(line.len() <= 60, "{} columns: {line}", line.len());
        }
    }
    assert!(stdout(&out).contains("Class summary"));
    assert!(stdout(&report).contains("phase_lead"));
    let _ = std::fs::remove_dir_all(&dir);
}
