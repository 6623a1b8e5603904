//! `resonance solve` through the real binary: every refusal, the JSON contract and the
//! report for people.

use serde::Deserialize;
use serde_json::Value;
use std::f64::consts::FRAC_PI_2;
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_resonance"))
        .args(args)
        .output()
        .expect("the resonance binary runs")
}

fn solve(args: &[&str]) -> Output {
    let mut all = vec!["solve"];
    all.extend_from_slice(args);
    run(&all)
}

/// `solve --json <args>` must succeed and print one JSON object on one line.
fn solve_json(args: &[&str]) -> Value {
    let mut all = vec!["--json"];
    all.extend_from_slice(args);
    let out = solve(&all);
    assert!(out.status.success(), "solve --json {args:?}: {out:?}");
    assert!(
        out.stderr.is_empty(),
        "solve --json {args:?} wrote to stderr: {out:?}"
    );
    let text = String::from_utf8(out.stdout).expect("UTF-8 output");
    assert_eq!(text.lines().count(), 1, "one line: {text}");
    assert!(text.ends_with('\n'));
    serde_json::from_str(&text).expect("one JSON value and nothing else")
}

fn num(v: &Value, path: &str) -> f64 {
    let mut cur = v;
    for key in path.split('.') {
        cur = match key.parse::<usize>() {
            Ok(i) => &cur[i],
            Err(_) => &cur[key],
        };
    }
    cur.as_f64()
        .unwrap_or_else(|| panic!("{path} is not a number: {cur}"))
}

fn assert_num(v: &Value, path: &str, want: f64) {
    let got = num(v, path);
    assert!(
        (got - want).abs() <= 1e-12 * want.abs().max(1.0),
        "{path}: got {got}, want {want}"
    );
}

// ---------------------------------------------------------------------------------------
// Refusals: status 2, nothing on stdout, one line on stderr naming the flag.
// ---------------------------------------------------------------------------------------

fn assert_refused(args: &[&str], flag: &str) {
    let out = solve(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(2),
        "solve {args:?} should exit 2; stderr: {stderr}"
    );
    assert!(
        out.stdout.is_empty(),
        "solve {args:?} printed on stdout: {}",
        String::from_utf8_lossy(&out.stdout)
    );
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(
        lines.len(),
        1,
        "solve {args:?}: one line on stderr, got {stderr:?}"
    );
    assert!(
        lines[0].contains(flag),
        "solve {args:?}: stderr does not name {flag}: {stderr:?}"
    );
}

/// Every bad value, written as `--flag value` and as `--flag=value`, for every flag whose
/// rule it breaks.
#[test]
fn every_rejected_value_names_its_flag() {
    let not_finite = [
        "NaN", "nan", "inf", "1e400", "-1e400", "abc", "", "1,5", "3kg",
    ];
    let every = [
        "--mass",
        "--stiffness",
        "--damping",
        "--force",
        "--omega",
        "--x0",
        "--v0",
    ];
    for flag in every {
        for value in not_finite {
            assert_refused(&[flag, value], flag);
            assert_refused(&[&format!("{flag}={value}"), "--json"], flag);
        }
        assert_refused(&[flag, "1e51"], flag);
        assert_refused(&[&format!("{flag}=-inf")], flag);
    }
    for value in ["0", "-1", "-900", "1e-60", "-0.0001"] {
        assert_refused(&["--mass", value], "--mass");
    }
    for flag in ["--stiffness", "--damping", "--omega"] {
        for value in ["-1", "-0.5", "-8100"] {
            assert_refused(&[flag, value], flag);
            assert_refused(&[&format!("{flag}={value}")], flag);
        }
    }
    assert_refused(&["--x0", "-1e51"], "--x0");
    // A good flag does not rescue a bad one.
    assert_refused(&["--mass", "900", "--damping", "-1", "--json"], "--damping");
}

/// Values clap does not recognise as negative numbers (`-inf`, `-1e-300`): they must be
/// taken as the flag's value, and refused by its rule, not read as an unknown flag `-i`.
#[test]
fn hyphen_values_that_are_not_plain_negatives_name_their_flag() {
    for flag in ["--mass", "--force", "--x0", "--v0", "--stiffness"] {
        assert_refused(&[flag, "-inf"], flag);
    }
    assert_refused(&["--omega", "-1e-300"], "--omega");
    assert_refused(&["--damping", "-2.5e-3"], "--damping");
    assert_refused(&["--at", "-inf"], "--at");
    // A negative force written this way is allowed.
    assert!(solve(&["--force", "-1.8e3", "--json"]).status.success());
}

#[test]
fn every_rejected_time_names_at() {
    for value in [
        "-1", "-0.5", "abc", "NaN", "nan", "inf", "1e400", "1,-2", "0,,1", "1;2", "",
    ] {
        assert_refused(&["--at", value], "--at");
        assert_refused(&[&format!("--at={value}"), "--json"], "--at");
    }
}

#[test]
fn a_missing_value_or_unknown_flag_is_refused_too() {
    assert_refused(&["--mass"], "--mass");
    assert_refused(&["--damping", "1", "--speed", "3"], "--speed");
}

// ---------------------------------------------------------------------------------------
// The JSON contract.
// ---------------------------------------------------------------------------------------

/// The structure of a JSON document with every object's keys in the order they were
/// written (serde_json::Value sorts them).
#[derive(Debug)]
enum Shape {
    Object(Vec<(String, Shape)>),
    Array(Vec<Shape>),
    Scalar,
}

impl Shape {
    fn keys(&self) -> Vec<&str> {
        match self {
            Shape::Object(fields) => fields.iter().map(|(k, _)| k.as_str()).collect(),
            _ => panic!("not an object: {self:?}"),
        }
    }

    fn get(&self, key: &str) -> &Shape {
        match self {
            Shape::Object(fields) => &fields.iter().find(|(k, _)| k == key).unwrap().1,
            _ => panic!("not an object: {self:?}"),
        }
    }

    fn items(&self) -> &[Shape] {
        match self {
            Shape::Array(items) => items,
            _ => panic!("not an array: {self:?}"),
        }
    }
}

impl<'de> Deserialize<'de> for Shape {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Shape, D::Error> {
        struct Visitor;
        impl<'de> serde::de::Visitor<'de> for Visitor {
            type Value = Shape;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("JSON")
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                mut map: A,
            ) -> Result<Shape, A::Error> {
                let mut fields = Vec::new();
                while let Some(key) = map.next_key::<String>()? {
                    fields.push((key, map.next_value::<Shape>()?));
                }
                Ok(Shape::Object(fields))
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                mut seq: A,
            ) -> Result<Shape, A::Error> {
                let mut items = Vec::new();
                while let Some(item) = seq.next_element::<Shape>()? {
                    items.push(item);
                }
                Ok(Shape::Array(items))
            }
            fn visit_bool<E>(self, _: bool) -> Result<Shape, E> {
                Ok(Shape::Scalar)
            }
            fn visit_i64<E>(self, _: i64) -> Result<Shape, E> {
                Ok(Shape::Scalar)
            }
            fn visit_u64<E>(self, _: u64) -> Result<Shape, E> {
                Ok(Shape::Scalar)
            }
            fn visit_f64<E>(self, _: f64) -> Result<Shape, E> {
                Ok(Shape::Scalar)
            }
            fn visit_str<E>(self, _: &str) -> Result<Shape, E> {
                Ok(Shape::Scalar)
            }
            fn visit_unit<E>(self) -> Result<Shape, E> {
                Ok(Shape::Scalar)
            }
        }
        d.deserialize_any(Visitor)
    }
}

const FIELDS: [&str; 18] = [
    "params",
    "p",
    "omega0",
    "zeta",
    "damping",
    "roots",
    "damped_frequency",
    "p_of_i_omega",
    "amplitude",
    "phase",
    "unbounded",
    "resonant_frequency",
    "peak_amplitude",
    "quality_factor",
    "bandwidth",
    "c1",
    "c2",
    "samples",
];

#[test]
fn json_has_exactly_the_contract_fields_in_order() {
    // For each kind of wing, since null-valued fields must still be present.
    for args in [
        &[][..],
        &["--damping", "0", "--omega", "3"],
        &["--damping", "9000"],
        &["--stiffness", "0", "--damping", "0", "--omega", "0"],
    ] {
        let out = solve(&[&["--json"][..], args].concat());
        let text = String::from_utf8(out.stdout).unwrap();
        let doc: Shape = serde_json::from_str(&text).unwrap();
        assert_eq!(doc.keys(), FIELDS, "{args:?}");
        assert_eq!(
            doc.get("params").keys(),
            ["mass", "stiffness", "damping", "force", "omega", "x0", "v0"]
        );
        let roots = doc.get("roots").items();
        assert_eq!(roots.len(), 2);
        for root in roots {
            assert_eq!(root.keys(), ["re", "im"]);
        }
        assert_eq!(doc.get("p_of_i_omega").keys(), ["re", "im"]);
        let samples = doc.get("samples").items();
        assert_eq!(samples.len(), 5);
        for sample in samples {
            assert_eq!(sample.keys(), ["t", "x", "v"]);
        }
        // Every number finite (JSON has no NaN; a non-finite f64 would print as null).
        let v: Value = serde_json::from_str(&text).unwrap();
        for s in v["samples"].as_array().unwrap() {
            assert!(s["x"].is_f64() && s["v"].is_f64(), "{args:?}: {s}");
        }
        for key in ["p", "omega0", "c1", "c2"] {
            assert!(v[key].is_f64(), "{args:?}: {key} = {}", v[key]);
        }
    }
}

#[test]
fn json_airplane_w() {
    let v = solve_json(&[]);
    let (s7, s8) = (7f64.sqrt(), 8f64.sqrt());
    assert_num(&v, "params.mass", 900.0);
    assert_num(&v, "params.stiffness", 8100.0);
    assert_num(&v, "params.damping", 1800.0);
    assert_num(&v, "params.force", 1800.0);
    assert_num(&v, "params.omega", s7);
    assert_num(&v, "params.x0", 0.0);
    assert_num(&v, "params.v0", 0.0);
    assert_num(&v, "p", 1.0);
    assert_num(&v, "omega0", 3.0);
    assert_num(&v, "zeta", 1.0 / 3.0);
    assert_eq!(v["damping"], "underdamped");
    assert_num(&v, "roots.0.re", -1.0);
    assert_num(&v, "roots.0.im", s8);
    assert_num(&v, "roots.1.re", -1.0);
    assert_num(&v, "roots.1.im", -s8);
    assert_num(&v, "damped_frequency", s8);
    assert_num(&v, "p_of_i_omega.re", 2.0);
    assert_num(&v, "p_of_i_omega.im", 2.0 * s7);
    assert_num(&v, "amplitude", 1.0 / s8);
    assert_num(&v, "phase", s7.atan());
    assert_eq!(v["unbounded"], false);
    assert_num(&v, "resonant_frequency", s7);
    assert_num(&v, "peak_amplitude", 1.0 / s8);
    assert_num(&v, "quality_factor", 1.5);
    let r = 32f64.sqrt();
    assert_num(&v, "bandwidth", (7.0 + r).sqrt() - (7.0 - r).sqrt());
    assert_num(&v, "c1", -1.0 / 8.0);
    assert_num(&v, "c2", -1.0 / s8);

    // The default samples, against the closed form.
    let samples = v["samples"].as_array().unwrap();
    let times: Vec<f64> = samples.iter().map(|s| s["t"].as_f64().unwrap()).collect();
    assert_eq!(times, [0.0, 1.0, 2.0, 5.0, 10.0]);
    for s in samples {
        let t = s["t"].as_f64().unwrap();
        let x = (s7 * t - s7.atan()).cos() / s8
            - (-t).exp() * ((s8 * t).cos() / 8.0 + (s8 * t).sin() / s8);
        let got = s["x"].as_f64().unwrap();
        assert!((got - x).abs() < 1e-13, "X({t}) = {got}, want {x}");
        assert!(s["v"].as_f64().unwrap().is_finite());
    }
}

#[test]
fn json_samples_follow_at() {
    let v = solve_json(&["--at", "0,0.5,3,1e3"]);
    let times: Vec<f64> = v["samples"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["t"].as_f64().unwrap())
        .collect();
    assert_eq!(times, [0.0, 0.5, 3.0, 1000.0]);
    let v = solve_json(&["--at=2"]);
    assert_eq!(v["samples"].as_array().unwrap().len(), 1);
}

#[test]
fn omitted_omega_defaults_to_the_peak_or_omega0() {
    // With a peak: ω_r = √(ω0² − 2p²). b = 900 gives p = 0.5, ω_r = √8.5.
    let v = solve_json(&["--damping", "900"]);
    assert_num(&v, "params.omega", 8.5f64.sqrt());
    assert_num(&v, "resonant_frequency", 8.5f64.sqrt());
    // No peak (2p² ≥ ω0²): ω0. b = 9000: p = 5, overdamped, roots −1 and −9.
    let v = solve_json(&["--damping", "9000"]);
    assert_num(&v, "params.omega", 3.0);
    assert_eq!(v["damping"], "overdamped");
    assert!(v["resonant_frequency"].is_null());
    assert!(v["peak_amplitude"].is_null());
    assert!(v["damped_frequency"].is_null());
    assert_num(&v, "roots.0.re", -1.0);
    assert_num(&v, "roots.1.re", -9.0);
    assert_num(&v, "roots.0.im", 0.0);
    // The default follows the mass and stiffness given: m = 1, k = 16, b = 0 → ω0 = 4.
    let v = solve_json(&["--mass", "1", "--stiffness", "16", "--damping", "0"]);
    assert_num(&v, "params.omega", 4.0);
    assert_eq!(v["unbounded"], true);
    // Critical damping, b = 5400: no peak, ω = ω0 = 3, both roots −3.
    let v = solve_json(&["--damping", "5400"]);
    assert_eq!(v["damping"], "critically_damped");
    assert_num(&v, "params.omega", 3.0);
    assert_num(&v, "roots.0.re", -3.0);
    assert_num(&v, "roots.1.re", -3.0);
}

/// When the ω the tutor would pick breaks the small-value rule, the error says so and
/// asks for --omega, instead of blaming a flag the user never gave.
#[test]
fn a_refused_default_omega_says_it_was_the_default() {
    // m = 1e50, k = 1e-50: ω0 = 1e-50 (just under, by rounding), no peak.
    assert_refused(
        &["--mass", "1e50", "--stiffness", "1e-50"],
        "default drive frequency",
    );
    let out = solve(&["--mass", "1e50", "--stiffness", "1e-50"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("for '--omega'"), "{stderr}");
    assert!(stderr.contains("give one with --omega"), "{stderr}");
    // Giving ω settles it.
    let v = solve_json(&["--mass", "1e50", "--stiffness", "1e-50", "--omega", "0"]);
    assert_num(&v, "params.omega", 0.0);
}

/// A zero is written 0.0, never -0.0 (the roots ±iω0 of an undamped wing have real part
/// −p = −0 in floating point).
#[test]
fn json_writes_no_negative_zero() {
    let out = solve(&["--damping", "0", "--x0", "0", "--json"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(!text.contains("-0.0,") && !text.contains("-0.0}"), "{text}");
    let v: Value = serde_json::from_str(&text).unwrap();
    assert_num(&v, "roots.0.re", 0.0);
}

/// At a time so late that ωt is past what a float can place within a cycle, the report
/// says the phase is lost instead of printing digits that mean nothing.
#[test]
fn a_time_past_the_phase_limit_is_flagged() {
    let text = human(&["--at", "1,1e300"]);
    assert!(text.contains("phase lost"), "{text}");
    assert!(!human(&["--at", "1,1e6"]).contains("phase lost"));
    // A steady push has no phase to lose: X = F0/k at any time.
    let text = human(&["--omega", "0", "--at", "1e16"]);
    assert!(
        !text.contains("phase lost") && text.contains("0.222222"),
        "{text}"
    );
}

#[test]
fn pure_resonance_is_unbounded() {
    let v = solve_json(&["--damping", "0", "--omega", "3"]);
    assert!(v["amplitude"].is_null(), "{}", v["amplitude"]);
    assert!(v["phase"].is_null(), "{}", v["phase"]);
    assert_eq!(v["unbounded"], true);
    assert_eq!(v["damping"], "undamped");
    assert!(v["quality_factor"].is_null());
    assert!(v["bandwidth"].is_null());
    assert!(v["resonant_frequency"].is_null());
    assert_num(&v, "p_of_i_omega.re", 0.0);
    assert_num(&v, "p_of_i_omega.im", 0.0);
    assert_num(&v, "damped_frequency", 3.0);
    // X = (1/3)·t·sin 3t grows without bound.
    for s in v["samples"].as_array().unwrap() {
        let t = s["t"].as_f64().unwrap();
        let want = t * (3.0 * t).sin() / 3.0;
        assert!((s["x"].as_f64().unwrap() - want).abs() < 1e-12 * (1.0 + t));
    }
    // Near it, but not at it: bounded, with a huge amplitude.
    let v = solve_json(&["--damping", "0", "--omega", "3.001"]);
    assert_eq!(v["unbounded"], false);
    assert!(num(&v, "amplitude") > 100.0);
}

#[test]
fn phase_passes_a_right_angle_above_omega0() {
    let below = num(&solve_json(&["--omega", "2"]), "phase");
    let at = num(&solve_json(&["--omega", "3"]), "phase");
    let above = solve_json(&["--omega", "5"]);
    assert!(below > 0.0 && below < FRAC_PI_2, "{below}");
    assert!((at - FRAC_PI_2).abs() < 1e-15, "{at}");
    let phase = num(&above, "phase");
    assert!(phase > FRAC_PI_2 && phase < std::f64::consts::PI, "{phase}");
    // arg p(iω) = atan2(2pω, ω0² − ω²) = atan2(10, −16), not arctan(10/−16) < 0.
    assert_num(&above, "phase", 10f64.atan2(-16.0));
    // Undamped above ω0: the response is exactly out of phase.
    let v = solve_json(&["--damping", "0", "--omega", "4"]);
    assert_num(&v, "phase", std::f64::consts::PI);
}

#[test]
fn negative_force_and_initial_conditions_are_accepted() {
    let v = solve_json(&[
        "--force", "-1800", "--x0", "0.1", "--v0", "-0.2", "--at", "0",
    ]);
    assert_num(&v, "params.force", -1800.0);
    assert_num(&v, "samples.0.x", 0.1);
    assert_num(&v, "samples.0.v", -0.2);
    // |F0| sets A; the sign goes into the motion.
    assert_num(&v, "amplitude", 1.0 / 8f64.sqrt());
    let plus = solve_json(&["--at", "1.5"]);
    let minus = solve_json(&["--force", "-1800", "--at", "1.5"]);
    assert_eq!(num(&minus, "samples.0.x"), -num(&plus, "samples.0.x"));
}

// ---------------------------------------------------------------------------------------
// The report for people.
// ---------------------------------------------------------------------------------------

fn human(args: &[&str]) -> String {
    let out = solve(args);
    assert!(out.status.success(), "solve {args:?}: {out:?}");
    assert!(out.stderr.is_empty(), "{out:?}");
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn human_report_shows_the_key_numbers() {
    let text = human(&[]);
    for needle in [
        "underdamped",
        "2.646",   // ω_r = √7
        "2.82843", // ω_d = √8
        "0.3536",  // A = 1/√8
        "1.209",   // φ = arctan √7
        "69.3°",
        "= 1.5",  // Q
        "−0.125", // c1, with the one minus sign
        "−0.353553",
        "x'' + 2 x' + 9 x = 2 cos(2.646t)",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in:\n{text}");
    }
    assert!(!text.trim_start().starts_with('{'));
}

#[test]
fn human_report_names_every_case() {
    assert!(human(&["--damping", "5400"]).contains("critically damped"));
    assert!(human(&["--damping", "9000"]).contains("overdamped"));
    let pure = human(&["--damping", "0", "--omega", "3"]);
    assert!(pure.contains("undamped"), "{pure}");
    assert!(pure.contains("grows without bound"), "{pure}");
}

// ---------------------------------------------------------------------------------------
// Every numeric flag of every subcommand under the same rules.
// ---------------------------------------------------------------------------------------

/// One numeric flag: the command line that gives it `value` (in a form that runs without
/// a terminal), its name as errors say it, and which of [`table_values`] its own rule
/// accepts. New numeric flags are one more row.
struct NumericFlag {
    name: &'static str,
    args: fn(&str) -> Vec<String>,
    accepts: &'static [&'static str],
}

fn with(prefix: &[&str], flag: &str, value: &str) -> Vec<String> {
    let mut v: Vec<String> = prefix.iter().map(|s| s.to_string()).collect();
    v.push(flag.to_string());
    v.push(value.to_string());
    v
}

const NUMERIC_FLAGS: &[NumericFlag] = &[
    NumericFlag {
        name: "--mass",
        args: |v| with(&["solve"], "--mass", v),
        accepts: &[],
    },
    NumericFlag {
        name: "--stiffness",
        args: |v| with(&["solve"], "--stiffness", v),
        accepts: &["-0"],
    },
    NumericFlag {
        name: "--damping",
        args: |v| with(&["solve"], "--damping", v),
        accepts: &["-0"],
    },
    NumericFlag {
        name: "--force",
        args: |v| with(&["solve"], "--force", v),
        accepts: &["-5", "-0"],
    },
    NumericFlag {
        name: "--omega",
        args: |v| with(&["solve"], "--omega", v),
        accepts: &["-0"],
    },
    NumericFlag {
        name: "--x0",
        args: |v| with(&["solve"], "--x0", v),
        accepts: &["-5", "-0"],
    },
    NumericFlag {
        name: "--v0",
        args: |v| with(&["solve"], "--v0", v),
        accepts: &["-5", "-0"],
    },
    NumericFlag {
        name: "--at",
        args: |v| with(&["solve"], "--at", v),
        accepts: &["-0"],
    },
    NumericFlag {
        name: "--mass",
        args: |v| with(&["lesson", "1", "--print"], "--mass", v),
        accepts: &[],
    },
    NumericFlag {
        name: "--lesson",
        args: |v| with(&[], "--lesson", v),
        accepts: &[],
    },
    NumericFlag {
        name: "<N>",
        args: |v| vec!["lesson".into(), v.into(), "--print".into()],
        accepts: &[],
    },
    NumericFlag {
        name: "--width",
        args: |v| with(&["lesson", "1", "--print"], "--width", v),
        accepts: &[],
    },
    NumericFlag {
        name: "--width",
        args: |v| with(&["plot", "amplitude"], "--width", v),
        accepts: &[],
    },
    NumericFlag {
        name: "--height",
        args: |v| with(&["plot", "amplitude"], "--height", v),
        accepts: &[],
    },
    NumericFlag {
        name: "--seed",
        args: |v| with(&["practice", "--json", "--count", "1"], "--seed", v),
        accepts: &[],
    },
    NumericFlag {
        name: "--count",
        args: |v| with(&["practice", "--json", "--seed", "1"], "--count", v),
        accepts: &[],
    },
];

fn table_values() -> Vec<String> {
    let huge = "9".repeat(100_000);
    ["-5", "-0", "-inf", " 5", "1e-400", &huge]
        .iter()
        .map(|s| s.to_string())
        .collect()
}

fn assert_one_line_naming(args: &[String], name: &str, out: &Output) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    let shown = |a: &[String]| {
        a.iter()
            .map(|s| s.chars().take(12).collect::<String>())
            .collect::<Vec<_>>()
    };
    assert_eq!(out.status.code(), Some(2), "{:?}: {stderr}", shown(args));
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(
        lines.len(),
        1,
        "{:?}: one line, got {stderr:?}",
        shown(args)
    );
    assert!(
        lines[0].contains(name),
        "{:?}: does not name {name}: {}",
        shown(args),
        lines[0]
    );
    assert!(
        lines[0].chars().count() < 200,
        "{:?}: {} characters",
        shown(args),
        lines[0].chars().count()
    );
}

#[test]
fn every_numeric_flag_takes_negative_looking_values_and_names_itself() {
    for flag in NUMERIC_FLAGS {
        for value in table_values() {
            let args = (flag.args)(&value);
            let out = Command::new(env!("CARGO_BIN_EXE_resonance"))
                .args(&args)
                .output()
                .unwrap();
            if flag.accepts.contains(&value.as_str()) {
                assert!(
                    out.status.success(),
                    "{args:?} is within {}'s rule: {}",
                    flag.name,
                    String::from_utf8_lossy(&out.stderr)
                );
            } else {
                assert_one_line_naming(&args, flag.name, &out);
            }
        }
        // Missing: the flag last, with no value after it.
        let mut args = (flag.args)("");
        args.pop();
        if flag.name == "<N>" {
            args = vec!["lesson".to_string()];
        }
        let out = Command::new(env!("CARGO_BIN_EXE_resonance"))
            .args(&args)
            .output()
            .unwrap();
        assert_one_line_naming(&args, flag.name, &out);
    }
}
