//! The plain-text outputs as a user runs them, with stdout a pipe: `lessons`,
//! `lesson N --print`, `plot`, `completions` and `man`.

use resonance::text::width;
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_resonance"))
        .args(args)
        .env_remove("NO_COLOR")
        .output()
        .unwrap()
}

/// stdout of a run that must succeed.
fn ok(args: &[&str]) -> String {
    let out = run(args);
    assert!(
        out.status.success(),
        "{args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.stderr.is_empty(), "{args:?} wrote to stderr");
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        !text.contains('\x1b'),
        "{args:?}: an escape code in piped output"
    );
    text
}

/// stderr of a run that must fail with status 2 and print nothing on stdout.
fn usage_error(args: &[&str]) -> String {
    let out = run(args);
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    assert!(out.stdout.is_empty(), "{args:?}");
    String::from_utf8(out.stderr).unwrap()
}

/// Whether `phrase` is in `text`, however the lines were wrapped.
fn says(text: &str, phrase: &str) -> bool {
    let flat = |s: &str| s.split_whitespace().collect::<Vec<_>>().join(" ");
    flat(text).contains(&flat(phrase))
}

fn widest(text: &str) -> usize {
    text.lines().map(width).max().unwrap_or(0)
}

fn titles() -> Vec<String> {
    resonance::lessons::builtin()
        .unwrap()
        .into_iter()
        .map(|l| l.title)
        .collect()
}

#[test]
fn lessons_lists_number_and_title_one_a_line() {
    let text = ok(&["lessons"]);
    let titles = titles();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), titles.len());
    for (i, (line, title)) in lines.iter().zip(&titles).enumerate() {
        let (number, rest) = line.trim_start().split_once("  ").unwrap();
        assert_eq!(number, (i + 1).to_string());
        assert_eq!(rest, title);
    }
}

#[test]
fn every_lesson_prints_its_text_try_this_and_figures() {
    let lessons = resonance::lessons::builtin().unwrap();
    for (i, lesson) in lessons.iter().enumerate() {
        let n = (i + 1).to_string();
        let text = ok(&["lesson", &n, "--print"]);
        assert!(
            text.starts_with(&format!(
                "Lesson {n} of {}: {}",
                lessons.len(),
                lesson.title
            )),
            "{text}"
        );
        if lesson.try_this.is_some() {
            assert!(says(&text, "Try this: "), "lesson {n}");
        }
        for fig in &lesson.figures {
            assert!(
                text.contains(fig.title()),
                "lesson {n} lacks {:?}",
                fig.title()
            );
        }
        // Text, figures and descriptions: far more than a title.
        assert!(text.lines().count() > 25, "lesson {n}: {text}");
    }
}

#[test]
fn lesson_7_shows_the_live_resonance_and_its_plots() {
    let text = ok(&["lesson", "7", "--print"]);
    assert!(
        says(&text, "Verdict: the amplitude peaks at ω_r = 2.646 s⁻¹"),
        "{text}"
    );
    // The amplitude figure: a braille plot, ω_r marked under it, and the words.
    assert!(says(&text, "^ ω_r = 2.646 s⁻¹, the peak"), "{text}");
    assert!(text.chars().any(|c| ('\u{2801}'..='\u{28ff}').contains(&c)));
    assert!(
        says(
            &text,
            "the peak is at ω = ω_r = 2.646 s⁻¹ where A = 0.3536 m"
        ),
        "{text}"
    );
    assert!(says(&text, "past ω0 the phase lag exceeds 90°"), "{text}");
}

#[test]
fn drawings_become_labelled_values() {
    let text = ok(&["lesson", "6", "--print"]);
    assert!(says(&text, "horizontal leg ω0² − ω²: 2 s⁻²"), "{text}");
    assert!(says(&text, "hypotenuse |p(iω)|: 5.657 s⁻²"), "{text}");
    assert!(says(&text, "angle φ: 69.3° = 1.209 rad"), "{text}");
    let text = ok(&["lesson", "8", "--print"]);
    assert!(says(&text, "r1: −1 + 2.828i s⁻¹"), "{text}");
    assert!(says(&text, "r2: −1 − 2.828i s⁻¹"), "{text}");
    assert!(says(&text, "case: underdamped"), "{text}");
}

#[test]
fn parameter_flags_change_the_numbers() {
    let text = ok(&["lesson", "7", "--print", "--damping", "2000"]);
    // p = 10/9, ω_r = √(9 − 2p²) ≈ 2.556.
    assert!(says(&text, "peaks at ω_r = 2.556 s⁻¹"), "{text}");
    assert!(says(&text, "b = 2000 kg/s"), "{text}");
    let text = ok(&["lesson", "7", "--print", "--damping", "6000"]);
    assert!(says(&text, "Verdict: no resonant peak"), "{text}");
    assert!(says(&text, "It has no peak"), "{text}");
    let text = ok(&["lesson", "8", "--print", "--damping", "5400"]);
    assert!(says(&text, "case: critically damped"), "{text}");
}

#[test]
fn width_is_honoured_for_every_lesson() {
    for w in [20usize, 40, 57, 100] {
        for n in 1..=titles().len() {
            let n = n.to_string();
            let ws = w.to_string();
            for ascii in [false, true] {
                let mut args = vec!["lesson", &n, "--print", "--width", &ws];
                if ascii {
                    args.push("--ascii");
                }
                let text = ok(&args);
                let widest = widest(&text);
                assert!(widest <= w, "{args:?}: a line of {widest} columns");
                // Wrapped to the width, not far narrower.
                assert!(widest + 8 >= w, "{args:?}: widest line only {widest}");
            }
        }
    }
}

#[test]
fn piped_output_defaults_to_80_columns() {
    let text = ok(&["lesson", "7", "--print"]);
    let widest = widest(&text);
    assert!((72..=80).contains(&widest), "{widest}");
}

#[test]
fn narrow_lessons_say_how_to_see_the_plot() {
    let text = ok(&["lesson", "7", "--print", "--width", "24"]);
    assert!(says(&text, "(The plot needs at least"), "{text}");
    // The description is there all the same.
    assert!(says(&text, "past ω0 the phase lag exceeds 90°"), "{text}");
}

fn printable_ascii(text: &str) -> bool {
    text.bytes()
        .all(|b| b == b'\n' || (0x20..0x7f).contains(&b))
}

#[test]
fn ascii_is_every_byte_printable_ascii() {
    for n in 1..=titles().len() {
        let n = n.to_string();
        let text = ok(&["lesson", &n, "--print", "--ascii"]);
        assert!(printable_ascii(&text), "lesson {n}");
    }
    let text = ok(&["lesson", "7", "--print", "--ascii"]);
    assert!(says(&text, "w_r = 2.646 s^-1"), "{text}");
    assert!(
        text.contains('*'),
        "the plot is drawn with ASCII characters"
    );
    assert!(printable_ascii(&ok(&["lessons", "--ascii"])));
}

#[test]
fn bad_lesson_numbers_and_flags_name_what_was_wrong() {
    let err = usage_error(&["lesson", "15", "--print"]);
    assert!(err.contains("'15'") && err.contains("<N>"), "{err}");
    assert!(err.contains("14 lessons"), "{err}");
    let err = usage_error(&["lesson", "0", "--print"]);
    assert!(err.contains("'0'") && err.contains("<N>"), "{err}");
    assert!(err.contains("numbered from 1"), "{err}");
    // Without --print the number opens the tutor, and the error still names <N>.
    let err = usage_error(&["lesson", "15"]);
    assert!(err.contains("'15'") && err.contains("<N>"), "{err}");
    assert!(!err.contains("--lesson"), "{err}");
    let err = usage_error(&["--lesson", "15"]);
    assert!(err.contains("'15'") && err.contains("--lesson"), "{err}");
    let err = usage_error(&["lesson", "six", "--print"]);
    assert!(err.contains("whole number"), "{err}");
    let err = usage_error(&["lesson", "2", "--print", "--mass", "-1"]);
    assert!(err.contains("--mass"), "{err}");
    let err = usage_error(&["lesson", "2", "--width", "60"]);
    assert!(err.contains("--print"), "{err}");
    let err = usage_error(&["lesson", "2", "--print", "--width", "5"]);
    assert!(err.contains("--width"), "{err}");
}

#[test]
fn without_a_terminal_the_tutor_points_to_the_text() {
    let out = run(&["lesson", "3"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("`resonance lesson 3 --print`"), "{err}");
    // The Practice screen needs one just as much, with the same status.
    let out = run(&["practice", "--seed", "3"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("--seed 3 --json"), "{err}");
}

#[test]
fn a_lesson_folder_of_ones_own() {
    let dir = std::env::temp_dir().join(format!("resonance-plain-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("01-mine.toml"),
        "title = \"My wing\"\nfigures = [\"roots\"]\n[[paragraphs]]\ntext = \"ω0 is {omega0}.\"\n",
    )
    .unwrap();
    let d = dir.to_str().unwrap();
    assert_eq!(ok(&["lessons", "--lessons", d]), "1  My wing\n");
    let text = ok(&[
        "lesson",
        "1",
        "--print",
        "--lessons",
        d,
        "--stiffness",
        "3600",
    ]);
    assert!(says(&text, "ω0 is 2."), "{text}");
    assert!(says(&text, "Figure: Roots in the complex plane"), "{text}");
    let err = usage_error(&["lesson", "2", "--print", "--lessons", d]);
    assert!(err.contains("there is 1 lesson"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Rows of a braille plot: lines holding braille dots.
fn braille_rows(text: &str) -> usize {
    text.lines()
        .filter(|l| l.chars().any(|c| ('\u{2801}'..='\u{28ff}').contains(&c)))
        .count()
}

#[test]
fn plots_have_their_axes_in_words_and_fit_the_size_asked() {
    let text = ok(&["plot", "displacement", "--width", "70", "--height", "12"]);
    assert!(text.starts_with("Displacement X(t)"), "{text}");
    assert!(says(&text, "Across: time t from 0 to"), "{text}");
    assert!(says(&text, "Up: displacement from"), "{text}");
    assert!(says(&text, "x_p(t) = 0.3536 cos(2.646t − 1.209)"), "{text}");
    assert_eq!(braille_rows(&text), 12);
    assert!(widest(&text) <= 70);

    let text = ok(&["plot", "amplitude", "--width", "90", "--height", "20"]);
    assert!(
        says(&text, "Across: drive frequency ω from 0 to 6 s⁻¹"),
        "{text}"
    );
    assert!(says(&text, "^ ω_r = 2.646 s⁻¹"), "{text}");
    assert_eq!(braille_rows(&text), 20);
    assert!(widest(&text) <= 90);

    let text = ok(&["plot", "phase", "--width", "50", "--height", "6"]);
    assert!(says(&text, "Up: phase lag φ from 0° to 180°"), "{text}");
    assert!(says(&text, " 180°") && says(&text, " 0°"), "{text}");
    assert!(says(&text, "^ ω0 = 3 s⁻¹, where φ = 90°"), "{text}");
    assert_eq!(braille_rows(&text), 6);
    assert!(widest(&text) <= 50);

    // Defaults when piped: 80 columns.
    let text = ok(&["plot", "amplitude"]);
    assert_eq!(widest(&text), 80);
}

#[test]
fn plot_flags_change_the_plot() {
    let a = ok(&["plot", "amplitude"]);
    let b = ok(&["plot", "amplitude", "--damping", "900"]);
    // p = 0.5, ω_r = √(9 − 0.5) ≈ 2.915.
    assert!(says(&b, "ω_r = 2.915 s⁻¹"), "{b}");
    assert_ne!(a, b);
    let text = ok(&["plot", "phase", "--damping", "0", "--omega", "3"]);
    assert!(says(&text, "where φ jumps from 0 to 180°"), "{text}");
}

#[test]
fn ascii_plots_use_ascii_characters() {
    for kind in ["displacement", "amplitude", "phase", "power"] {
        let text = ok(&["plot", kind, "--ascii", "--width", "60", "--height", "10"]);
        assert!(printable_ascii(&text), "{kind}");
        assert!(text.contains('*'), "{kind}: {text}");
        assert!(widest(&text) <= 60, "{kind}");
        // Ten plot rows, each starting on the left axis or the curve.
        let rows = text
            .lines()
            .filter(|l| l.starts_with(['|', '+', '*', 'o']))
            .count();
        assert_eq!(rows, 10, "{kind}: {text}");
    }
}

#[test]
fn plot_errors_name_the_flag() {
    let err = usage_error(&["plot", "amplitude", "--width", "22"]);
    assert!(
        err.contains("--width") && err.contains("needs at least"),
        "{err}"
    );
    let err = usage_error(&["plot", "pie"]);
    assert!(err.contains("pie"), "{err}");
    let err = usage_error(&["plot", "phase", "--height", "1"]);
    assert!(err.contains("--height"), "{err}");
    let err = usage_error(&["plot", "phase", "--omega", "-2"]);
    assert!(err.contains("--omega"), "{err}");
}

#[test]
fn completions_and_the_man_page_come_from_the_command_line() {
    for shell in ["bash", "zsh", "fish"] {
        let text = ok(&["completions", shell]);
        for word in ["resonance", "lesson", "plot", "damping", "print", "ascii"] {
            assert!(text.contains(word), "{shell} completions lack {word}");
        }
    }
    let err = usage_error(&["completions", "tcsh"]);
    assert!(err.contains("tcsh"), "{err}");
    let man = ok(&["man"]);
    assert!(
        man.starts_with(".ie") || says(&man, ".TH resonance"),
        "{man}"
    );
    for word in ["lesson", "plot", "completions", "damping"] {
        assert!(man.contains(word), "the man page lacks {word}");
    }
    // The synopsis names what each flag takes, as --help does.
    let synopsis = man
        .lines()
        .skip_while(|l| *l != ".SH SYNOPSIS")
        .nth(1)
        .unwrap_or_default();
    for flag in [
        r"\fB\-\-mass\fR \fI<KG>\fR",
        r"\fB\-\-omega\fR \fI<PER_S>\fR",
        r"\fB\-\-lessons\fR \fI<DIR>\fR",
        r"[\fB\-\-ascii\fR]",
    ] {
        assert!(synopsis.contains(flag), "{flag} not in {synopsis}");
    }
}

/// With no spring the free motion keeps a constant part and the peak formulas lose
/// their meaning; the prose must say so instead of repeating the spring's story.
#[test]
fn lessons_tell_the_truth_without_a_spring() {
    let damped = ["--stiffness", "0", "--omega", "1", "--x0", "0.1"];
    let lesson = |n: &str, extra: &[&str]| {
        let mut args = vec!["lesson", n, "--print", "--width", "200"];
        args.extend_from_slice(extra);
        ok(&args)
    };
    let seven = lesson("8", &damped);
    assert!(!says(&seven, "x_c → 0"), "{seven}");
    assert!(says(&seven, "x_c = c1 + c2·e^(−2pt)"), "{seven}");
    let nine = lesson("12", &damped);
    assert!(
        !says(&nine, "each term of x_c carries a decaying"),
        "{nine}"
    );
    assert!(says(&nine, "comes ever closer to x_p + c1"), "{nine}");
    let six = lesson("7", &damped);
    assert!(!says(&six, "A(0) = |F0|/k"), "{six}");

    // A steady push on a free mass: p(0) = p'(0) = 0, so x_p grows like t², not t.
    let free = ["--stiffness", "0", "--damping", "0", "--omega", "0"];
    let four = lesson("4", &free);
    assert!(says(&four, "x_p = t²"), "{four}");
    assert!(!says(&four, "grow linearly"), "{four}");
    let five = lesson("6", &free);
    assert!(says(&five, "grows like t² instead"), "{five}");

    // Damped but springless under a steady push: a drift at F0/b, not swings.
    let drift = ["--stiffness", "0", "--omega", "0"];
    let one = lesson("1", &drift);
    assert!(says(&one, "constant speed F0/b"), "{one}");
    assert!(!says(&one, "nothing absorbs the energy"), "{one}");
    assert!(!says(&one, "swings grow"), "{one}");
}

/// The number after `before` in `text` (flattened), e.g. "is 27.12 m" → 27.12.
fn number_after(text: &str, before: &str) -> f64 {
    let flat = text.split_whitespace().collect::<Vec<_>>().join(" ");
    let at = flat
        .find(before)
        .unwrap_or_else(|| panic!("{before:?} not in {flat}"))
        + before.len();
    flat[at..]
        .split([' ', ','])
        .find(|w| !w.is_empty())
        .and_then(|w| w.parse().ok())
        .unwrap_or_else(|| panic!("no number after {before:?} in {flat}"))
}

/// max |X(t)| over [0, t_end] for m x'' + b x' + k x = F0 cos ωt ([m, b, k, F0, ω, x0,
/// v0]), and when, by classical RK4 with
/// a small step: independent of the tutor's closed form.
fn rk4_max([m, b, k, f0, w, x0, v0]: [f64; 7], t_end: f64) -> (f64, f64) {
    let acc = |t: f64, x: f64, v: f64| (f0 * (w * t).cos() - b * v - k * x) / m;
    let n = (t_end / 2e-4).ceil() as usize;
    let h = t_end / n as f64;
    let (mut x, mut v) = (x0, v0);
    let mut best = (x0.abs(), 0.0);
    for i in 0..n {
        let t = i as f64 * h;
        let (k1x, k1v) = (v, acc(t, x, v));
        let (k2x, k2v) = (
            v + 0.5 * h * k1v,
            acc(t + 0.5 * h, x + 0.5 * h * k1x, v + 0.5 * h * k1v),
        );
        let (k3x, k3v) = (
            v + 0.5 * h * k2v,
            acc(t + 0.5 * h, x + 0.5 * h * k2x, v + 0.5 * h * k2v),
        );
        let (k4x, k4v) = (v + h * k3v, acc(t + h, x + h * k3x, v + h * k3v));
        x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        if x.abs() > best.0 {
            best = (x.abs(), t + h);
        }
    }
    best
}

/// The edge regimes read true: beats that never settle, a steady push that deflects
/// without swinging, no drive at all; and the largest |X| quoted under the plot is the
/// true one, checked by integrating the equation.
#[test]
fn edge_regimes_read_true_and_the_largest_swing_is_right() {
    let lesson = |n: &str, extra: &[&str]| {
        let mut args = vec!["lesson", n, "--print", "--width", "200"];
        args.extend_from_slice(extra);
        ok(&args)
    };
    // Undamped, ω = 2.8 near ω0 = 3: beats between A − C and A + C, never settling.
    let beats = lesson("12", &["--damping", "0", "--omega", "2.8", "--x0", "0.1"]);
    assert!(says(&beats, "never settles onto x_p"), "{beats}");
    assert!(
        !says(&beats, "X(t) then follows the steady state"),
        "{beats}"
    );
    let high = number_after(&beats, "beats between 0.1 m and");
    let (want, _) = rk4_max([900.0, 0.0, 8100.0, 1800.0, 2.8, 0.1, 0.0], 16.0);
    assert!(
        (high - want).abs() <= 5e-4 * want,
        "A + C = {high}, integrated max {want}"
    );
    // Very light damping over 40 cycles: the quoted largest |X| is the true maximum.
    let light = lesson("12", &["--damping", "1", "--omega", "3"]);
    let t_end = number_after(&light, "over the first");
    let quoted = number_after(&light, "The largest |X| on the plot is");
    let (want, _) = rk4_max([900.0, 1.0, 8100.0, 1800.0, 3.0, 0.0, 0.0], t_end);
    assert!(
        (quoted - want).abs() <= 5e-4 * want,
        "quoted {quoted}, integrated {want}"
    );
    // A steady push deflects the wing to F0/k; nothing swings.
    let push = lesson("12", &["--omega", "0", "--x0", "0.1"]);
    assert!(says(&push, "static deflection F0/k = 0.2222 m"), "{push}");
    assert!(!says(&push, "swings with amplitude"), "{push}");
    assert!(!says(&push, "moves at the drive's frequency"), "{push}");
    let five = lesson("6", &["--omega", "0"]);
    assert!(!says(&five, "φ/ω seconds"), "{five}");
    // No drive: no peak of A, no swing, no growth.
    let six = lesson("7", &["--force", "0"]);
    assert!(says(&six, "with F0 = 0 there is no drive"), "{six}");
    assert!(!says(&six, "the amplitude peaks at"), "{six}");
    assert!(!says(&six, "from 0 to 2.225e-308"), "{six}");
    let nine = lesson("12", &["--force", "0", "--x0", "0.1"]);
    assert!(says(&nine, "comes back to rest at x = 0"), "{nine}");
    assert!(!says(&nine, "swinging between ±0 m"), "{nine}");
    for n in ["4", "5", "6", "7", "10", "11", "12", "13"] {
        let text = lesson(n, &["--damping", "0", "--omega", "3", "--force", "0"]);
        assert!(!says(&text, "grows without bound"), "lesson {n}: {text}");
        assert!(!says(&text, "grows like t"), "lesson {n}: {text}");
    }
    let free = lesson(
        "5",
        &[
            "--stiffness",
            "0",
            "--damping",
            "0",
            "--omega",
            "0",
            "--force",
            "0",
        ],
    );
    assert!(!says(&free, "grows like t²"), "{free}");
    // A steady push on an undamped wing: one vibration about F0/k, not beats.
    let push = lesson("12", &["--damping", "0", "--omega", "0", "--x0", "0.1"]);
    assert!(!says(&push, "beats"), "{push}");
    assert!(says(&push, "about the static deflection"), "{push}");
}

/// The numbers quoted in `text`: a run of digits (with sign, point and exponent) that is
/// not part of a name like r1, ω0 or F0, and not a coefficient like the 2 of 2pω.
fn numbers(text: &str) -> std::collections::BTreeSet<String> {
    let chars: Vec<char> = text.chars().collect();
    let mut found = std::collections::BTreeSet::new();
    let mut i = 0;
    while i < chars.len() {
        let start = i;
        let negative = chars[i] == '-' && chars.get(i + 1).is_some_and(char::is_ascii_digit);
        if !(chars[i].is_ascii_digit() || negative) {
            i += 1;
            continue;
        }
        let named = start > 0 && (chars[start - 1].is_alphanumeric() || chars[start - 1] == '_');
        i += 1;
        while i < chars.len()
            && (chars[i].is_ascii_digit()
                || (chars[i] == '.' && chars.get(i + 1).is_some_and(char::is_ascii_digit))
                || (chars[i] == 'e'
                    && chars
                        .get(i + 1)
                        .is_some_and(|c| c.is_ascii_digit() || *c == '-' || *c == '+')))
        {
            i += if chars[i] == 'e' { 2 } else { 1 };
        }
        let mut token: String = chars[start..i].iter().collect();
        // An imaginary part (2.828i) counts; a coefficient (2pω, 3t) does not.
        let imaginary =
            chars.get(i) == Some(&'i') && !chars.get(i + 1).is_some_and(|c| c.is_alphanumeric());
        if imaginary {
            token.push('i');
            i += 1;
        }
        let coefficient = !imaginary && chars.get(i).is_some_and(|c| c.is_alphabetic());
        if !named && !coefficient {
            found.insert(token);
        }
    }
    found
}

#[test]
fn every_figure_quotes_the_same_numbers_on_screen_and_on_the_page() {
    use resonance::figures::{Figure, Moment, Picture, describe};
    use resonance::model::{Analysis, Curves};
    use resonance::plain::{Layout, figure_text};
    use resonance::tui::theme::Theme;
    use resonance::tui::{Look, view::figures::draw};
    // Every regime of the audit.
    let regimes = resonance::model::regimes::audit()
        .into_iter()
        .map(|(_, p)| p);
    // Every figure, so a new one is checked as soon as it exists.
    let figures: Vec<Figure> = Figure::all().collect();
    for params in regimes {
        let a = Analysis::new(&params);
        let c = Curves::new(&a);
        for &fig in &figures {
            let d = describe(fig, &a, &c, Moment::START);
            for ascii in [false, true] {
                // As both renderers write text: one minus sign, then ASCII if asked.
                let say = |s: &str| {
                    let s = resonance::text::typeset(s);
                    if ascii {
                        resonance::text::to_ascii(&s)
                    } else {
                        s
                    }
                };
                let area = ratatui::layout::Rect::new(0, 0, 100, 40);
                let mut buf = ratatui::buffer::Buffer::empty(area);
                let theme = Theme::new(Look {
                    ascii,
                    no_color: true,
                });
                draw(&d, area, &mut buf, &theme, false);
                let screen: String = (0..area.height)
                    .map(|y| {
                        let row: String = (0..area.width).map(|x| buf[(x, y)].symbol()).collect();
                        row + "\n"
                    })
                    .collect();
                let page = figure_text(&d, Layout { width: 100, ascii }, 12);
                let case = format!("{fig:?} {params:?} ascii {ascii}");
                assert!(widest(&page) <= 100, "{case}:\n{page}");

                // What each renderer may quote: the description's strings, and nothing else.
                let mut given: Vec<String> = d.caption.clone();
                given.extend(d.axes.clone());
                given.push(d.paragraph.clone());
                given.extend(d.values.iter().map(|(l, v)| format!("{l}: {v}")));
                let mut quoted_both: Vec<String> = d.caption.clone();
                match &d.picture {
                    Picture::Plot(p) => {
                        for axis in [&p.x, &p.y] {
                            given.extend(axis.ticks.iter().map(|(_, l)| l.clone()));
                            given.extend(axis.ends.iter().cloned());
                        }
                        given.extend(p.markers.iter().map(|(_, l)| l.clone()));
                        // The range the values span, as both show it. (The screen gives
                        // the x axis's name where the page gives its far end.)
                        quoted_both.extend(p.y.ends.iter().cloned());
                    }
                    Picture::Note(text) => given.push(text.clone()),
                    // A drawing's labels (the roots plot's scale ticks) are its own.
                    Picture::Drawing(dr) => given.extend(dr.items.iter().filter_map(|i| match i {
                        resonance::figures::Item::Label { text, .. } => Some(text.clone()),
                        _ => None,
                    })),
                }
                let allowed = numbers(&say(&given.join("\n")));
                for (name, text) in [("screen", &screen), ("page", &page)] {
                    let extra: Vec<_> = numbers(text).difference(&allowed).cloned().collect();
                    assert!(
                        extra.is_empty(),
                        "{case}: the {name} quotes {extra:?}:\n{text}"
                    );
                }
                for number in numbers(&say(&quoted_both.join("\n"))) {
                    assert!(
                        numbers(&screen).contains(&number),
                        "{case}: {number} missing on screen:\n{screen}"
                    );
                    // The animated wing's key is for the screen: the page has no moment.
                    if !d.animated {
                        assert!(
                            numbers(&page).contains(&number),
                            "{case}: {number} missing on the page:\n{page}"
                        );
                    }
                }
                // The page gives every labelled value of a drawing.
                for (_, value) in &d.values {
                    for number in numbers(&say(value)) {
                        assert!(
                            numbers(&page).contains(&number),
                            "{case}: {number}:\n{page}"
                        );
                    }
                }
            }
        }
    }
}

/// The phase key's lead follows the damping, and the screen and the page both give it:
/// with no damping φ jumps at ω0 instead of passing 90° there.
#[test]
fn the_phase_key_says_how_phi_crosses_omega0_on_screen_and_page() {
    use resonance::figures::{Figure, Moment, describe};
    use resonance::model::{Analysis, Curves, Params};
    use resonance::plain::{Layout, figure_text};
    use resonance::tui::theme::Theme;
    use resonance::tui::{Look, view::figures::draw};
    let w = Params::airplane_w();
    for (params, lead, not) in [
        (
            Params { damping: 0.0, ..w },
            "φ jumps 0° → 180° at ω0",
            "φ(ω0) = 90°",
        ),
        (w, "φ(ω0) = 90°", "φ jumps"),
    ] {
        let a = Analysis::new(&params);
        let c = Curves::new(&a);
        let d = describe(Figure::Phase, &a, &c, Moment::START);
        let area = ratatui::layout::Rect::new(0, 0, 100, 30);
        let mut buf = ratatui::buffer::Buffer::empty(area);
        let theme = Theme::new(Look {
            ascii: false,
            no_color: true,
        });
        draw(&d, area, &mut buf, &theme, false);
        let screen: String = (0..area.height)
            .map(|y| {
                let row: String = (0..area.width).map(|x| buf[(x, y)].symbol()).collect();
                row + "\n"
            })
            .collect();
        let page = figure_text(
            &d,
            Layout {
                width: 100,
                ascii: false,
            },
            12,
        );
        for (name, text) in [("screen", &screen), ("page", &page)] {
            assert!(
                text.contains(lead) && !text.contains(not),
                "b = {}: the {name} should say {lead:?}:\n{text}",
                params.damping
            );
        }
    }
}

/// `plot phase-plane` draws the path (x, x') with Euler's points and says how far Euler is
/// off at the time it checks, the exact value there being the integrated motion's; `plot
/// phase` stays φ(ω).
#[test]
fn plot_phase_plane_is_the_phase_plane_and_plot_phase_stays_the_lag() {
    let text = ok(&["plot", "phase-plane", "--x0", "0.1", "--width", "90"]);
    assert!(text.starts_with("Phase plane (x, x')"), "{text}");
    assert!(widest(&text) <= 90, "{text}");
    assert!(text.chars().any(|c| ('\u{2801}'..='\u{28ff}').contains(&c)));
    assert!(
        says(&text, "Euler's points with the step h = 0.02 s"),
        "{text}"
    );
    assert!(says(&text, "a stable spiral"), "{text}");
    // "… reaches t = 2 s in 100 steps with x = … m, where the exact value is X m".
    let exact = number_after(&text.replace('−', "-"), "where the exact value is");
    let (x2, _) = rk4_at([900.0, 1800.0, 8100.0, 1800.0, 7f64.sqrt(), 0.1, 0.0], 2.0);
    assert!((exact - x2).abs() <= 5e-4 * x2.abs(), "{exact} vs {x2}");
    let ascii = ok(&[
        "plot",
        "phase-plane",
        "--ascii",
        "--damping",
        "0",
        "--force",
        "0",
        "--x0",
        "0.1",
    ]);
    assert!(printable_ascii(&ascii), "{ascii}");
    assert!(says(&ascii, "a centre"), "{ascii}");
    assert!(says(&ascii, "spiral outward"), "{ascii}");
    let phase = ok(&["plot", "phase"]);
    assert!(phase.starts_with("Phase lag φ(ω)"), "{phase}");
}

/// (x, x') at `t` by RK4 from the start, for m, b, k, F0, ω, x0, v0.
fn rk4_at([m, b, k, f0, w, x0, v0]: [f64; 7], t: f64) -> (f64, f64) {
    let acc = |t: f64, x: f64, v: f64| (f0 * (w * t).cos() - b * v - k * x) / m;
    let n = (t / 1e-4).ceil() as usize;
    let h = t / n as f64;
    let (mut x, mut v) = (x0, v0);
    for i in 0..n {
        let s = i as f64 * h;
        let (k1x, k1v) = (v, acc(s, x, v));
        let (k2x, k2v) = (
            v + 0.5 * h * k1v,
            acc(s + 0.5 * h, x + 0.5 * h * k1x, v + 0.5 * h * k1v),
        );
        let (k3x, k3v) = (
            v + 0.5 * h * k2v,
            acc(s + 0.5 * h, x + 0.5 * h * k2x, v + 0.5 * h * k2v),
        );
        let (k4x, k4v) = (v + h * k3v, acc(s + h, x + h * k3x, v + h * k3v));
        x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
    (x, v)
}

/// `plot wings` (and lesson 7's third figure) say each wing's ω0, amplitude and phase in
/// words, the loudest named once; the amplitude is the one worked here from the equation.
#[test]
fn plot_wings_names_each_wing_and_the_one_that_answers() {
    let text = ok(&["plot", "wings", "--width", "70"]);
    assert!(text.starts_with("Five wings on one drive"), "{text}");
    assert!(widest(&text) <= 70, "{text}");
    // Wing 2 has ω0 = 0.75·3 s⁻¹, so k = 900·2.25² N/m; the drive is √7 s⁻¹.
    let (m, b, f0, w) = (900.0, 1800.0, 1800.0, 7f64.sqrt());
    let k = m * 2.25f64.powi(2);
    let want = f0 / ((k - m * w * w).powi(2) + (b * w).powi(2)).sqrt();
    let quoted = number_after(&text, "wing 2: ω0 = 2.25 s⁻¹ (k = 4556 N/m): A =");
    assert!((quoted - want).abs() <= 5e-4 * want, "{quoted} vs {want}");
    let flat = text.split_whitespace().collect::<Vec<_>>().join(" ");
    assert_eq!(flat.matches("rad), answers most").count(), 1, "{text}");
    assert!(
        says(&text, "A = 0.3549 m, φ = 110.1° (1.922 rad), answers most"),
        "{text}"
    );
    let ascii = ok(&["plot", "wings", "--ascii", "--damping", "600"]);
    assert!(printable_ascii(&ascii), "{ascii}");
    assert!(
        says(&ascii, "wing 3: w0 = 3 s^-1 (k = 8100 N/m), your wing"),
        "{ascii}"
    );
    let lesson = ok(&["lesson", "7", "--print"]);
    assert!(
        says(&lesson, "Figure 3 of 3: Five wings on one drive"),
        "{lesson}"
    );
    assert!(says(&lesson, "answers most"), "{lesson}");
}

macro_rules! snap {
    ($name:expr, $text:expr) => {
        insta::with_settings!({
            snapshot_path => "../../snapshots",
            prepend_module_to_snapshot => false,
            omit_expression => true,
        }, {
            insta::assert_snapshot!($name, $text);
        })
    };
}

/// `lesson 13 --print`, `plot bode` and `plot power` as a user pipes them, at the two
/// sizes the screen snapshots use, in Unicode and in ASCII.
#[test]
fn snapshots_of_lesson_13_and_the_bode_and_power_plots() {
    for (w, h) in [(80, 24), (120, 40)] {
        for ascii in [false, true] {
            let tag = if ascii { "_ascii" } else { "" };
            let (ws, hs) = (w.to_string(), (h - 8).to_string());
            let mut args = vec!["lesson", "13", "--print", "--width", &ws];
            if ascii {
                args.push("--ascii");
            }
            let text = ok(&args);
            assert!(widest(&text) <= w);
            if ascii {
                assert!(printable_ascii(&text));
            }
            snap!(format!("print_lesson13{tag}_{w}"), text);
            for kind in ["bode", "power"] {
                let mut args = vec!["plot", kind, "--width", &ws, "--height", &hs];
                if ascii {
                    args.push("--ascii");
                }
                let text = ok(&args);
                assert!(widest(&text) <= w, "{kind}");
                if ascii {
                    assert!(printable_ascii(&text), "{kind}");
                }
                snap!(format!("plot_{kind}{tag}_{w}x{hs}"), text);
            }
        }
    }
}

/// Airplane W's power and Bode numbers, each worked here by a second route: P(ω0) =
/// F0²/(2b), P(ω_r) from A(ω_r) = 1/√8, the half-power points √10 ∓ 1, the peak gain
/// 20·log10(A(ω_r)/A(0)) with A(0) = 2/9 m.
#[test]
fn plot_power_and_plot_bode_mark_the_right_frequencies() {
    let text = ok(&["plot", "power"]);
    assert!(text.starts_with("Mean power P(ω)"), "{text}");
    assert!(
        says(&text, "ω0 = 3 s⁻¹: the peak, P = F0²/(2b) = 900 W"),
        "{text}"
    );
    let lo = 10f64.sqrt() - 1.0;
    let hi = 10f64.sqrt() + 1.0;
    for w in [lo, hi] {
        let want = format!("ω = {}", resonance::format::num(w));
        assert!(
            says(&text, &format!("{want} s⁻¹: a half-power point, P = 450 W")),
            "{want}: {text}"
        );
    }
    let text = ok(&["plot", "bode", "--width", "100"]);
    assert!(text.starts_with("Bode plot: gain in dB"), "{text}");
    assert!(says(&text, "Bode plot: phase lag"), "{text}");
    assert!(says(&text, "from 0.3 to 30 s⁻¹, two decades"), "{text}");
    assert!(says(&text, "the −40 dB/decade asymptote"), "{text}");
    let peak = 20.0 * ((1.0 / 8f64.sqrt()) / (2.0 / 9.0)).log10();
    let want = format!(
        "ω_r = 2.646 s⁻¹: the peak, {} dB",
        resonance::format::sig(peak, 3)
    );
    assert!(says(&text, &want), "{want}: {text}");
    // At ω0 the gain is 20·log10 Q, Q = 1.5.
    let at_w0 = format!(
        "the gain here is {} dB",
        resonance::format::sig(20.0 * 1.5f64.log10(), 3)
    );
    assert!(says(&text, &at_w0), "{at_w0}: {text}");
    assert!(says(&text, "^ ω0 = 3 s⁻¹, where φ = 90°"), "{text}");
}

/// Where power or gain changes its nature the plots say so, never draw nonsense: no
/// damping, no drive, no spring.
#[test]
fn power_and_bode_in_the_edge_regimes() {
    let text = ok(&["plot", "power", "--damping", "0"]);
    assert!(
        says(&text, "With no damping nothing takes energy out"),
        "{text}"
    );
    assert!(!text.contains('⠁'), "no plot is drawn: {text}");
    let text = ok(&["plot", "power", "--force", "0"]);
    assert!(says(&text, "With F0 = 0 there is no drive"), "{text}");
    let text = ok(&["plot", "power", "--stiffness", "0", "--omega", "1"]);
    assert!(says(&text, "ω → 0: P rises to F0²/(2b) = 900 W"), "{text}");
    let text = ok(&["plot", "bode", "--stiffness", "0", "--omega", "1"]);
    assert!(says(&text, "relative to 1 s²"), "{text}");
    let text = ok(&["plot", "bode", "--damping", "0", "--omega", "2"]);
    assert!(says(&text, "no damping, the gain is infinite"), "{text}");
    assert!(says(&text, "where φ jumps from 0 to 180°"), "{text}");
    let text = ok(&["lesson", "13", "--print", "--damping", "0", "--omega", "3"]);
    assert!(
        says(
            &text,
            "the swing x_p = 0.3333 t sin(3t) grows without bound"
        ),
        "{text}"
    );
    let text = ok(&["lesson", "13", "--print"]);
    for phrase in [
        "P = F0²/(2b) = 900 W",
        "P is only 787.5 W",
        "2π × 450 J / 1885 J = 1.5",
        "Δω = 2 s⁻¹ = 2p = ω0/Q exactly",
        "π·b·ω·A² = 1870 J",
    ] {
        assert!(says(&text, phrase), "{phrase}: {text}");
    }
}

/// Whether `text` writes a minus as a hyphen: `-` before a digit or a bracket, after a
/// space, a bracket or `=` (a hyphen in a word or a flag, `1e-5`, `--seed`, stays).
fn hyphen_minus(text: &str) -> Option<String> {
    let chars: Vec<char> = text.chars().collect();
    chars.windows(3).find_map(|w| {
        (" (=^".contains(w[0]) && w[1] == '-' && (w[2].is_ascii_digit() || w[2] == '('))
            .then(|| w.iter().collect())
    })
}

/// The practice worksheet and its answer key are typeset as the lessons are: one minus
/// sign (−), and `-` only under --ascii.
#[test]
fn practice_worksheet_writes_one_minus_sign() {
    for seed in ["1", "7"] {
        let text = ok(&[
            "practice", "--seed", seed, "--count", "10", "--print", "--width", "70",
        ]);
        assert!(text.contains('−'), "{text}");
        if let Some(bad) = hyphen_minus(&text) {
            panic!("seed {seed}: {bad:?} in\n{text}");
        }
        let ascii = ok(&[
            "practice", "--seed", seed, "--count", "10", "--print", "--ascii",
        ]);
        assert!(printable_ascii(&ascii) && ascii.contains(" -"), "{ascii}");
    }
}

/// The printed plots in the audit's regimes: each marked value's sentence is written
/// whole, with its caret under the dotted guide it names, in ASCII (where the guide is a
/// column of `:`) and braille alike, at the widths a page is printed at.
#[test]
fn printed_plots_keep_each_marker_whole_and_under_its_guide() {
    use resonance::figures::{Figure, Moment, Picture, describe};
    use resonance::model::{Analysis, Curves, Params};
    use resonance::plain::chart_of;
    let w = Params::airplane_w();
    let regimes = [
        w,
        Params {
            damping: 0.0,
            omega: 3.0,
            ..w
        },
        Params {
            damping: 100.0,
            ..w
        },
        Params {
            damping: 1900.0,
            ..w
        },
        Params {
            damping: 5400.0,
            omega: 3.0,
            ..w
        },
        Params {
            damping: 20000.0,
            omega: 3.0,
            ..w
        },
        Params {
            stiffness: 0.0,
            omega: 1.0,
            ..w
        },
        Params { omega: 0.0, ..w },
        Params { omega: 20.0, ..w },
        Params {
            mass: 1e-40,
            stiffness: 1e-38,
            damping: 1e-41,
            omega: 10.0,
            ..w
        },
    ];
    let mut marked = 0;
    for params in regimes {
        let a = Analysis::new(&params);
        let c = Curves::new(&a);
        for fig in [Figure::Displacement, Figure::Amplitude, Figure::Phase] {
            let d = describe(fig, &a, &c, Moment::START);
            let Picture::Plot(plot) = &d.picture else {
                panic!("{fig:?} is a plot");
            };
            for ascii in [false, true] {
                let chart = chart_of(plot, ascii);
                for total in [60, 80, 120] {
                    let lines = chart.render(total, 12, ascii).unwrap();
                    let rows = &lines[..12];
                    for (_, label) in &chart.markers {
                        let at = lines
                            .iter()
                            .enumerate()
                            .position(|(i, l)| {
                                l.trim_start().starts_with(&format!("^ {label}"))
                                    || l.trim_end().ends_with(&format!("{label} ^"))
                                    // No room beside the caret: the label wrapped under it.
                                    || (l.trim() == "^"
                                        && lines[i + 1..].join(" ").starts_with(label.as_str()))
                            })
                            .unwrap_or_else(|| {
                                panic!("{fig:?} {params:?}: {label:?} not whole\n{lines:#?}")
                            });
                        marked += 1;
                        if !ascii {
                            continue;
                        }
                        // The caret's column holds the guide's dots in the plot (on every
                        // other row), or the curve where it runs along the guide.
                        let caret = lines[at].find('^').unwrap();
                        let dots = rows
                            .iter()
                            .filter(|r| matches!(r.as_bytes().get(caret), Some(b':' | b'*')))
                            .count();
                        assert!(
                            dots >= 6,
                            "{fig:?} {params:?} at {total}: caret at {caret} under no guide\n{}",
                            lines.join("\n")
                        );
                    }
                }
            }
        }
    }
    assert!(marked > 30, "{marked} markers checked");
}

/// The lesson as printed at 200 columns, with parameter flags.
fn print_lesson(n: &str, extra: &[&str]) -> String {
    let mut args = vec!["lesson", n, "--print", "--width", "200"];
    args.extend_from_slice(extra);
    ok(&args)
}

/// Lessons 10 to 14 (and the trial function and the complementary solution) in every
/// setup and edge regime: no value prints as "none" (a gain,
/// a peak power or a mean power that does not exist there), and no sentence claims what
/// the regime rules out.
#[test]
fn the_late_lessons_read_true_in_every_regime() {
    let regimes: &[&[&str]] = &[
        &[],
        &["--damping", "5400", "--omega", "3"],
        &["--damping", "20000", "--omega", "3"],
        &["--damping", "0", "--omega", "3"],
        &["--damping", "4000", "--omega", "3"],
        &["--damping", "9000"],
        &["--stiffness", "0"],
        &["--stiffness", "0", "--damping", "0"],
        &["--stiffness", "0", "--damping", "0", "--omega", "1"],
        &["--force", "0"],
        &["--force", "0", "--x0", "0.1"],
        &["--force", "0", "--damping", "0", "--x0", "0.1"],
        &["--omega", "0"],
        &["--omega", "0", "--damping", "0"],
        &["--omega", "10"],
        &["--damping", "0", "--omega", "1"],
        &["--mass", "1e-6"],
        &["--mass", "1e9"],
    ];
    for extra in regimes {
        for n in ["5", "8", "10", "11", "12", "13", "14"] {
            let text = print_lesson(n, extra);
            let flat = text.split_whitespace().collect::<Vec<_>>();
            assert!(
                !flat
                    .iter()
                    .any(|w| w.trim_matches(|c: char| !c.is_alphanumeric()) == "none"),
                "lesson {n} {extra:?}: a value printed as none\n{text}"
            );
            if extra.contains(&"--force") {
                assert!(
                    !says(&text, "It grows like t, without bound"),
                    "{n} {extra:?}"
                );
            }
        }
    }

    // A steady push is bounded with a spring: the mean power is 0, not missing.
    let push = print_lesson("13", &["--omega", "0"]);
    assert!(says(&push, "now P = 0 W"), "{push}");
    // Undamped under a steady push: the wing never stops, and it does not beat.
    let push = print_lesson("13", &["--omega", "0", "--damping", "0"]);
    assert!(!says(&push, "once the wing has stopped moving"), "{push}");
    assert!(!says(&push, "which beats"), "{push}");
    assert!(says(&push, "swings about the static deflection"), "{push}");
    assert!(!says(&push, "0 on average over a long run"), "{push}");
    // No damper: its line in the energy figure stays at 0, it does not climb.
    assert!(!says(&push, "The line that climbs from 0"), "{push}");

    // No spring, a damper and a steady push: a drift at F0/b, the kinetic energy
    // steady, the drive's power F0·v, all of it taken by the damper. The speed is read
    // off an integration of the equation, not the formula.
    let drift = print_lesson("13", &["--stiffness", "0", "--omega", "0"]);
    assert!(!says(&drift, "grows without bound, like t²"), "{drift}");
    assert!(!says(&drift, "once the wing has stopped moving"), "{drift}");
    assert!(!says(&drift, "P = unbounded"), "{drift}");
    let (x5, _) = rk4_max([900.0, 1800.0, 0.0, 1800.0, 0.0, 0.0, 0.0], 5.0);
    let (x4, _) = rk4_max([900.0, 1800.0, 0.0, 1800.0, 0.0, 0.0, 0.0], 4.0);
    let power = 1800.0 * (x5 - x4);
    let quoted = number_after(&drift, "a steady drift, P = F0²/b =");
    assert!(
        (quoted - power).abs() <= 1e-3 * power,
        "quoted {quoted} W, integrated F0·v = {power} W"
    );
    assert!(says(&drift, "P is largest as ω → 0"), "{drift}");
    assert!(!says(&drift, "P falls from F0²/(2b)"), "{drift}");
    assert!(!says(&drift, "= ω0, where φ jumps"), "{drift}");

    // Neither spring nor damper: the gain is 1/ω² and the lag 180° at every ω, there is
    // no 2p to bend at.
    let free = print_lesson(
        "13",
        &["--stiffness", "0", "--damping", "0", "--omega", "1"],
    );
    assert!(!says(&free, "below 2p"), "{free}");
    assert!(!says(&free, "at 2p"), "{free}");
    assert!(says(&free, "φ = 180° at every ω > 0"), "{free}");

    // No peak of A: the summary cannot say the power peaks "not at ω_r".
    let heavy = print_lesson("14", &["--damping", "4000", "--omega", "3"]);
    assert!(!says(&heavy, "not at ω_r"), "{heavy}");

    // Lesson 12's checkpoint at ω = ω0: the right answer and "a swing at ω0" must not
    // name the same frequency, and ω_d (none when critically damped) is not quoted.
    let crit = print_lesson("12", &["--damping", "5400", "--omega", "3"]);
    let after = number_after(&crit, "x_p swings on at the drive's ω =");
    assert!((after - 1.5).abs() < 1e-9, "{crit}");
    assert!(!says(&crit, "ω_d ="), "{crit}");

    // Lesson 10's checkpoint at ω = ω0: x_p(0) = A·cos 90° = 0, so c1 does become
    // x0 = 0.1 m; no wrong choice may say just that.
    let nine = print_lesson("10", &["--damping", "5400", "--omega", "3"]);
    assert!(says(&nine, "c1 0 → 0.1;"), "{nine}");
    assert!(!says(&nine, "c1 becomes x0"), "{nine}");
}

/// The wings on one drive, with no spring and a steady push: the spread is not said to
/// be around a drive frequency the drive does not have, and nothing swings.
#[test]
fn plot_wings_under_a_steady_push_says_what_it_drew() {
    let text = ok(&["plot", "wings", "--stiffness", "0", "--omega", "0"]);
    assert!(!says(&text, "the drive's ω = 1"), "{text}");
    assert!(!says(&text, "steady swing A·cos(ωt − φ)"), "{text}");
    // The softest wing, ω0 = 0.5 s⁻¹ (k = m·ω0² = 225 N/m), sags F0/k = 8 m.
    assert!(says(&text, "sags most, A = 8 m"), "{text}");
    // No drive: no wing is said to settle into a swing.
    let text = ok(&["plot", "wings", "--force", "0"]);
    assert!(!says(&text, "settles into its own steady swing"), "{text}");
    assert!(says(&text, "every wing stays at rest"), "{text}");
}
