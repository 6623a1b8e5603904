//! The line mode as a script drives it: each transcript is made by piping a script of
//! commands, a line each, through the reader standard input goes through, into a
//! session over the tutor's own state, on a Practice clock standing still until the
//! script says time passes (`@wait M:SS`). Every transcript is snapshotted (each read
//! by eye before it was accepted), and all of them are checked for what a screen
//! reader or a braille display must never be sent.

use chrono::TimeZone;
use resonance::line::{self, Event, Session, Source};
use resonance::model::Params;
use resonance::practice::Item;
use resonance::practice::exam::ExamKind;
use resonance::tui::practice::Clock;
use resonance::tui::{App, Look, Mode};
use std::io::BufRead;
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// A script, read line by line as standard input is: `@wait M:SS` moves the clock on.
struct Script<R: BufRead> {
    input: R,
}

impl<R: BufRead> Source for Script<R> {
    fn next(&mut self, _until: Option<Instant>) -> Option<Event> {
        Some(match line::read_line(&mut self.input).unwrap() {
            None => Event::End,
            Some(l) => match l.strip_prefix("@wait ") {
                Some(t) => {
                    let (m, s) = t.split_once(':').unwrap();
                    let secs = m.parse::<u64>().unwrap() * 60 + s.parse::<u64>().unwrap();
                    Event::Elapsed(Duration::from_secs(secs))
                }
                None => Event::Line(l),
            },
        })
    }
}

/// The tutor on lesson `lesson` (0-based) with Airplane W, its Practice session of seed
/// 141 kept in memory (nothing is written) and opening on that seed's first single
/// question (a roots question), on a clock standing still at 9:00 on 1 March 2026.
fn app(lesson: usize, look: Look) -> App {
    let mut app = App::new(
        resonance::lessons::builtin().unwrap(),
        Params::airplane_w(),
        lesson,
        look,
    );
    app.open_practice(141, true);
    app.mode = Mode::Normal;
    let t0 = chrono::Utc
        .with_ymd_and_hms(2026, 3, 1, 9, 0, 0)
        .single()
        .unwrap();
    let p = app.practice.as_mut().unwrap();
    p.clock = Clock::fixed(t0);
    p.session
        .set_question(resonance::practice::question_at(141, 0));
    p.reset_boxes();
    app
}

/// The output of a session on `app` fed `script`, each command echoed after its prompt.
fn transcript(app: App, script: &str) -> String {
    let mut session = Session::new(app, Vec::new(), line::WIDTH);
    let mut source = Script {
        input: script.as_bytes(),
    };
    line::converse(&mut session, &mut source, true);
    String::from_utf8(session.out().clone()).unwrap()
}

/// The right answer to a question whose answer is a boundary, typed as the range it
/// bounds (`k > 160000`); `next` for any other.
fn as_range(item: &Item) -> String {
    use resonance::practice::RangeEnds;
    match item
        .as_single()
        .and_then(|q| q.range.clone().map(|r| (q, r)))
    {
        Some((q, r)) => format!(
            "{} {} {}",
            r.name,
            if r.ends == RangeEnds::Above { ">" } else { "<" },
            crate::practice::answer_text(q)
        ),
        None => "next".to_string(),
    }
}

/// The right answer to each item (a question in parts: its first part's).
fn answers_of(items: &[Item]) -> Vec<String> {
    items
        .iter()
        .map(|item| match item {
            Item::Single(q) => crate::practice::answer_text(q),
            Item::Structured(s) => s.parts[0].key_typed(),
        })
        .collect()
}

/// The right answer to the first questions of the round `exam Q M` starts in the
/// session of [`app`], found by starting the same round in a twin of it.
fn exam_answers(questions: usize, minutes: u64) -> Vec<String> {
    let mut twin = app(0, Look::default());
    let p = twin.practice.as_mut().unwrap();
    p.start_exam_with(questions, minutes, ExamKind::Mixed);
    p.exam
        .as_ref()
        .unwrap()
        .items()
        .iter()
        .map(|item| match item {
            Item::Single(q) => crate::practice::answer_text(q),
            Item::Structured(s) => s.parts[0].key_typed(),
        })
        .collect()
}

/// The tutor of [`app`] with a question in parts on its Practice screen: Airplane W
/// driven at ω = 2 from x(0) = 0.1, the trial-function question the marking tests mark by
/// hand.
fn parts_app() -> (App, resonance::practice::StructuredQuestion) {
    let mut a = app(0, Look::default());
    let p = Params {
        omega: 2.0,
        x0: 0.1,
        ..Params::airplane_w()
    };
    let q =
        resonance::practice::structured_for(resonance::practice::Topic::PaperTrialIvp, &p, 0, 0.0)
            .unwrap();
    let practice = a.practice.as_mut().unwrap();
    practice.session.set_item(Item::Structured(q.clone()));
    practice.reset_boxes();
    (a, q)
}

/// The items of the round `exam Q M` starts in the session of [`app`].
fn exam_items(questions: usize, minutes: u64) -> Vec<Item> {
    let mut twin = app(0, Look::default());
    let p = twin.practice.as_mut().unwrap();
    p.start_exam_with(questions, minutes, ExamKind::Mixed);
    p.exam.as_ref().unwrap().items().to_vec()
}

/// Every transcript, by name: each lesson (however many there are) opened and its
/// damping made critical; a checkpoint answered wrong, undone, then answered right; a
/// typed prediction; a practice question; an exam round on the fixed clock, marked by
/// itself at 0:00; help and typos; a lesson in ASCII.
fn transcripts() -> &'static [(String, String)] {
    static ALL: OnceLock<Vec<(String, String)>> = OnceLock::new();
    ALL.get_or_init(|| {
        let mut all = Vec::new();
        let count = resonance::lessons::builtin().unwrap().len();
        for i in 0..count {
            all.push((
                format!("line_lesson{:02}", i + 1),
                transcript(app(i, Look::default()), "set b 5400\n"),
            ));
        }
        all.push((
            "line_checkpoint_wrong_then_right".into(),
            transcript(
                app(6, Look::default()),
                "checkpoint\na\nundo\nchekpoint\ncheckpoint\nanswer b\nnext\n",
            ),
        ));
        all.push((
            "line_checkpoint_number".into(),
            transcript(
                app(7, Look::default()),
                "c\nanswer about 5000\nanswer 2*sqrt(900*8100)\n",
            ),
        ));
        let q1 = {
            let twin = app(0, Look::default());
            crate::practice::answer_text(twin.practice.as_ref().unwrap().session.current())
        };
        all.push((
            "line_practice_question".into(),
            transcript(
                app(0, Look::default()),
                &format!("practice\n0.5, 5\nhint\nhnit\n{q1}\nnext\nrecord\nlessons\n"),
            ),
        ));
        let answers = exam_answers(3, 10);
        all.push((
            "line_exam_round".into(),
            transcript(
                app(0, Look::default()),
                &format!(
                    "exam 3 10\ntime\n{}\n@wait 2:30\ntime\n800\nback\n@wait 6:00\nabandon\nno\n@wait 1:30\nsolution 1\nnext\n",
                    answers[0]
                ),
            ),
        ));
        // A question in parts in practice: (a) with ω0 for ω_d, a hint for (b), (b)
        // right, (e)'s hint and worked solution out of order, (c) followed through from
        // (a), (a) put right (the later parts marked again), (d), and the total.
        let (pa, q) = parts_app();
        let key = |i: usize| q.parts[i].key_typed();
        all.push((
            "line_practice_parts".into(),
            transcript(
                pa,
                &format!(
                    "practice\ne^(-t)(A cos(3t) + B sin(3t))\nhint\n{}\npart e\nhint\nsolution\n(c) e^(-t)(A cos(3t) + B sin(3t)) + {}\npart z\npart a\n{}\n(d) {}\n(e) {}\nnext\n",
                    key(1),
                    key(1),
                    key(0),
                    // Short enough for one line of 80 columns after the prompt.
                    key(3).replace(' ', ""),
                    key(4)
                ),
            ),
        ));
        // An exam round whose third question is in parts: its parts answered out of
        // order, one left typed-over, hints refused, then marked at 0:00 part by part.
        let items = exam_items(3, 10);
        let Item::Structured(s3) = &items[2] else {
            panic!("the round's third question is in parts: {:?}", items[2].topic())
        };
        all.push((
            "line_exam_parts".into(),
            transcript(
                app(0, Look::default()),
                &format!(
                    "exam 3 10\n{}\n{}\n(c) {}\npart a\nhint\n{}\n(z) 1\n({}) 12345\nread\n@wait 10:00\nsolution 3\n",
                    answers_of(&items)[0],
                    as_range(&items[1]),
                    s3.parts[2].key_typed(),
                    s3.parts[0].key_typed(),
                    s3.parts.last().unwrap().label,
                ),
            ),
        ));
        all.push((
            "line_help_and_typos".into(),
            transcript(
                app(0, Look::default()),
                "help\nnxet\nset q 3\nset b lots\nb 1e99\nsetup\nsetup damped\nlesson 40\nback\nfigure nonsense\nfigure 1\nhint\npractice\nhelp\nquit\nnext\n",
            ),
        ));
        all.push((
            "line_ascii_lesson07".into(),
            transcript(
                app(6, Look {
                    ascii: true,
                    no_color: false,
                }),
                "figure amplitude\nset omega sqrt(7)+0.5\n",
            ),
        ));
        all
    })
}

macro_rules! snap {
    ($name:expr, $text:expr) => {
        insta::with_settings!({snapshot_path => "../../snapshots", prepend_module_to_snapshot => false, omit_expression => true}, {
            insta::assert_snapshot!($name, $text);
        })
    };
}

#[test]
fn transcripts_read_as_they_were_reviewed() {
    for (name, text) in transcripts() {
        snap!(name.as_str(), text.as_str());
    }
}

/// Box drawing (U+2500–U+257F), block elements (U+2580–U+259F), the geometric shapes a
/// screen draws with (U+25A0–U+25FF) and braille (U+2800–U+28FF): a screen reader spells
/// each out, a braille display shows dots that mean nothing.
fn drawn(c: char) -> bool {
    matches!(u32::from(c), 0x2500..=0x25FF | 0x2800..=0x28FF)
}

#[test]
fn no_transcript_holds_an_escape_a_drawing_character_or_a_line_over_80_columns() {
    let all = transcripts();
    assert!(all.len() > 12, "{}", all.len());
    for (name, text) in all {
        assert!(!text.is_empty(), "{name}");
        for (i, line) in text.lines().enumerate() {
            let at = format!("{name}, line {}: {line:?}", i + 1);
            assert!(
                !line.chars().any(|c| c.is_control() && c != '\t'),
                "a control character (an escape sequence starts with one): {at}"
            );
            assert!(!line.chars().any(drawn), "a drawing character: {at}");
            let w = resonance::text::width(line);
            let one_token = !line.trim().contains(' ');
            assert!(w <= 80 || one_token, "{w} columns: {at}");
        }
        assert!(
            !text.contains('\r'),
            "{name}: a carriage return moves the cursor"
        );
    }
    let ascii = &all
        .iter()
        .find(|(n, _)| n == "line_ascii_lesson07")
        .unwrap()
        .1;
    assert!(ascii.is_ascii(), "{ascii}");
}

/// The new value after `set` is the wing's own: A read from "A: old → new m" agrees
/// with |F0|/√((k − mω²)² + (bω)²) worked out here, and the damping case named agrees
/// with the sign of b² − 4mk, for dampers either side of critical and on it.
#[test]
fn what_set_reports_agrees_with_the_equation_worked_by_hand() {
    let (m, k, f0, w) = (900.0_f64, 8100.0_f64, 1800.0_f64, 7f64.sqrt());
    for b in [600.0, 2500.0, 5400.0, 9000.0] {
        let t = transcript(app(0, Look::default()), &format!("set b {b}\n"));
        let after = t.split("> set b").nth(1).unwrap();
        let a_line = after
            .lines()
            .find(|l| l.starts_with("A: "))
            .unwrap_or_else(|| panic!("{after}"));
        let new: f64 = a_line
            .split('→')
            .nth(1)
            .unwrap()
            .trim()
            .trim_end_matches(" m")
            .parse()
            .unwrap();
        let want = f0 / ((k - m * w * w).powi(2) + (b * w).powi(2)).sqrt();
        assert!(
            (new - want).abs() <= 5e-4 * want,
            "b = {b}: {new} against {want}"
        );
        let disc = b * b - 4.0 * m * k;
        let case = if disc.abs() < 1e-9 {
            "critically damped"
        } else if disc < 0.0 {
            "underdamped"
        } else {
            "overdamped"
        };
        let case_line = after.lines().find(|l| l.starts_with("damping case: "));
        match case_line {
            Some(l) => assert!(l.ends_with(case), "b = {b}: {l}"),
            // Airplane W is underdamped: no line when it stays so.
            None => assert_eq!(case, "underdamped", "b = {b}:\n{after}"),
        }
    }
}

/// The number after the arrow in "label: old → new unit", its minus sign read.
fn new_value(text: &str, label: &str) -> f64 {
    let line = text
        .lines()
        .find(|l| l.starts_with(label))
        .unwrap_or_else(|| panic!("no {label:?} in {text}"));
    let new = line.split('→').nth(1).unwrap().trim();
    let number = new.split_whitespace().next().unwrap().replace('−', "-");
    number.parse().unwrap_or_else(|_| panic!("{line}"))
}

/// `euler` takes Euler's next, smaller step as `e` does on the screen (`e` is the exam
/// round here), and says what follows it in the first-order system lesson: Euler's x at
/// the check time and its percentage error, each what Euler's method stepped here and an
/// RK4 integration of the wing give.
#[test]
fn euler_steps_h_down_and_says_the_error_against_an_integration() {
    let at = resonance::lessons::builtin()
        .unwrap()
        .iter()
        .position(|l| l.id == "first-order-system")
        .unwrap();
    let t = transcript(app(at, Look::default()), "help\neuler\n");
    assert!(t.contains("euler (eu): the next, smaller step h"), "{t}");
    let after = t.split("> euler").nth(1).unwrap();
    assert!(
        after.contains("Euler's h = 0.01 s (3 of 5; euler again for the next)."),
        "{after}"
    );
    // Euler with h = 0.01 s to the check time, t = 2 s, and RK4 for the exact value.
    let x = euler_by_hand(0.01, 200);
    let y = (rk4_airplane_w(2.0), 0.0);
    let said_x = new_value(after, "Euler's x: ");
    assert!((said_x - x).abs() <= 5e-4 * x.abs(), "{said_x} against {x}");
    let percent = 100.0 * (x - y.0).abs() / y.0.abs();
    let said = new_value(after, "Euler's percentage error: ");
    assert!(
        (said - percent).abs() <= 1e-3 * percent,
        "{said}% against {percent}%"
    );
    // Halving h about halves the error: the method's first order, as the lesson says.
    let before: f64 = after
        .lines()
        .find(|l| l.starts_with("Euler's percentage error: "))
        .and_then(|l| l.split(": ").nth(1))
        .and_then(|l| l.split(' ').next())
        .and_then(|s| s.parse().ok())
        .unwrap();
    assert!((1.8..2.2).contains(&(before / said)), "{before} → {said}");
}

/// Airplane W's acceleration x'' = (F0·cos ωt − b·x' − k·x)/m, from rest at 0.
fn airplane_w_accel(t: f64, x: f64, v: f64) -> f64 {
    let (m, k, b, f0, w) = (900.0_f64, 8100.0_f64, 1800.0_f64, 1800.0_f64, 7f64.sqrt());
    (f0 * (w * t).cos() - b * v - k * x) / m
}

/// Airplane W's x after n Euler steps of h from rest at 0, stepped here.
fn euler_by_hand(h: f64, n: u32) -> f64 {
    let (mut x, mut v) = (0.0, 0.0);
    for i in 0..n {
        let t = f64::from(i) * h;
        (x, v) = (x + h * v, v + h * airplane_w_accel(t, x, v));
    }
    x
}

/// Airplane W's exact x at `t_end` by RK4 with a step of 10⁻⁴ s, far finer than Euler's.
fn rk4_airplane_w(t_end: f64) -> f64 {
    let hh = 1e-4;
    let n = (t_end / hh).round() as u32;
    let mut y = (0.0_f64, 0.0_f64);
    let f = |t: f64, (x, v): (f64, f64)| (v, airplane_w_accel(t, x, v));
    for i in 0..n {
        let t = f64::from(i) * hh;
        let k1 = f(t, y);
        let k2 = f(t + hh / 2.0, (y.0 + hh / 2.0 * k1.0, y.1 + hh / 2.0 * k1.1));
        let k3 = f(t + hh / 2.0, (y.0 + hh / 2.0 * k2.0, y.1 + hh / 2.0 * k2.1));
        let k4 = f(t + hh, (y.0 + hh * k3.0, y.1 + hh * k3.1));
        y = (
            y.0 + hh / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0),
            y.1 + hh / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1),
        );
    }
    y.0
}

/// `euler t 3` checks Euler's points at t = 3 s: the lesson's Euler x there and its
/// percentage error are said as they change, each what Euler stepped here (150 steps
/// of 0.02 s) and an RK4 integration give. A time that is not one is refused, saying
/// why, and the check time stays; `euler` alone still takes the next step.
#[test]
fn euler_t_sets_the_check_time_and_says_the_error_against_an_integration() {
    let at = resonance::lessons::builtin()
        .unwrap()
        .iter()
        .position(|l| l.id == "first-order-system")
        .unwrap();
    let t = transcript(
        app(at, Look::default()),
        "euler t 3\neuler t 0\neuler t soon\neu t 2*pi s\neuler t 200\neuler x\n",
    );
    let after = t.split("> euler t 3").nth(1).unwrap();
    let after = after.split("> euler t 0").next().unwrap();
    assert!(
        after.contains("Euler checked at t = 3 s (150 steps of h = 0.02 s)"),
        "{after}"
    );
    assert_eq!(new_value(after, "the time Euler is checked at: "), 3.0);
    let x = euler_by_hand(0.02, 150);
    let exact = rk4_airplane_w(3.0);
    let said_x = new_value(after, "Euler's x: ");
    assert!((said_x - x).abs() <= 5e-4 * x.abs(), "{said_x} against {x}");
    let percent = 100.0 * (x - exact).abs() / exact.abs();
    let said = new_value(after, "Euler's percentage error: ");
    assert!(
        (said - percent).abs() <= 1e-3 * percent,
        "{said}% against {percent}%"
    );
    // The refusals as one line each, as a screen reader says them.
    let flat = t.replace('\n', " ");
    let zero = flat.split("> euler t 0").nth(1).unwrap();
    assert!(
        zero.contains(
            "Euler's check time stays t = 3 s: the check time is a time after the start, above 0 s"
        ),
        "{zero}"
    );
    let word = flat.split("> euler t soon").nth(1).unwrap();
    assert!(
        word.contains("could not read \"soon\" as a time in seconds"),
        "{word}"
    );
    // 2π s, read as a value is read, and rounded to 314 whole steps of 0.02 s.
    let tau = flat.split("> eu t 2*pi s").nth(1).unwrap();
    assert!(
        tau.contains("Euler checked at t = 6.28 s (314 steps"),
        "{tau}"
    );
    let far = flat.split("> euler t 200").nth(1).unwrap();
    assert!(
        far.contains("t = 200 s is more than 5000 steps of h = 0.02 s: at most 100 s"),
        "{far}"
    );
    let odd = flat.split("> euler x").nth(1).unwrap();
    assert!(
        odd.contains("euler takes nothing, or t and a time"),
        "{odd}"
    );
}

fn transcript_named(name: &str) -> &'static str {
    &transcripts()
        .iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("no transcript {name}"))
        .1
}

/// What follows the prompt line `> command`, up to the next prompt.
fn after<'a>(t: &'a str, command: &str) -> &'a str {
    let at = t
        .find(&format!("> {command}\n"))
        .unwrap_or_else(|| panic!("no `{command}` in\n{t}"));
    let rest = &t[at + command.len() + 3..];
    &rest[..rest.find("\n> ").unwrap_or(rest.len())]
}

/// In a question in parts each part is announced as it comes up, with its marks; a hint
/// and the worked solution are the part's; `part X` and `(X) answer` reach any part;
/// and a marked round lists each part's marks.
#[test]
fn a_question_in_parts_announces_each_part_and_marks_each_in_the_line_mode() {
    let t = transcript_named("line_practice_parts");
    let first = after(t, "e^(-t)(A cos(3t) + B sin(3t))");
    assert!(first.starts_with("Mark, part (a): "), "{first}");
    assert!(first.contains("M1 A0: 1/2 marks"), "{first}");
    assert!(
        first.contains("\nPart (b) [4 marks]: Using a trial function"),
        "{first}"
    );
    let hint = after(t, "hint");
    assert!(
        hint.starts_with("Hint: With x = C cos(2t) + D sin(2t)"),
        "{hint}"
    );
    let e = after(t, "part e");
    assert!(
        e.starts_with("Part (e) [2 marks]: Describe the motion"),
        "{e}"
    );
    let sol = after(t, "solution");
    assert!(sol.starts_with("Solution: x_c = e^(−t)"), "{sol}");
    assert!(t.contains("Mark, part (c): ") && t.contains("Follow-through from your (a)"));
    assert!(
        t.contains("Part (c) marked again on your new (a): B0 (0/1)."),
        "{t}"
    );
    assert!(t.contains("Every part answered: 11/12 marks."), "{t}");

    let x = transcript_named("line_exam_parts");
    let marked = &x[x.find("Exam round marked").unwrap()..];
    let items = exam_items(3, 10);
    let s3 = items[2].as_structured().unwrap();
    // (a) and (c) answered with their keys, the last part wrong, the others blank.
    let last = s3.parts.len() - 1;
    for (i, part) in s3.parts.iter().enumerate() {
        let m = part.marks();
        let got = if i == 0 || i == 2 { m } else { 0 };
        let line = format!("Part ({}) [{m} mark", part.label);
        let at = marked
            .find(&line)
            .unwrap_or_else(|| panic!("{line}:\n{marked}"));
        let given = if i == last {
            "you gave 12345"
        } else if got == 0 {
            "no answer"
        } else {
            "you gave"
        };
        assert!(
            marked[at..].contains(&format!("]: {got}/{m}, {given}")),
            "({}) {got}/{m}:\n{marked}",
            part.label
        );
    }
    assert!(x.contains("This question has no part (z)"), "{x}");
    assert!(
        after(x, "hint").starts_with("Note: no hints in an exam round"),
        "{x}"
    );
}
