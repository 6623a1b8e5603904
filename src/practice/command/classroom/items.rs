//! A question as a quiz in a learning management system (Moodle and the like) holds it,
//! before it is written in one of their formats: a number with its tolerance, a choice,
//! a word, several answers in one question, or nothing (left out, with the reason).
//!
//! The tutor's marking carries over as far as an LMS can mark it:
//! - a number is right within 0.5% of the exact value: that band becomes an absolute
//!   tolerance, [`TOLERANCE`] × |value| (0.005 when the value is 0), and the unit goes in
//!   the question's text (the student types the number alone);
//! - the constants c1, c2 are judged on the scale of the larger (a constant that is
//!   exactly 0 has the tolerance of a tenth of its partner), and the answer worked from
//!   the prompt's rounded numbers is right too, as the tutor marks them;
//! - a root is judged as a complex number within 0.5% of its size: its real and imaginary
//!   parts each get that tolerance;
//! - a known wrong answer (a trap) that is one number becomes a wrong answer with its
//!   explanation as feedback, so the LMS says what the mistake was, as the tutor does;
//! - a damping case becomes a choice of the four cases the tutor accepts; `none` (a
//!   quantity that does not exist) a word answer, with the words the tutor reads as none;
//! - an answer that is an expression in t cannot be marked by a plain LMS: the question
//!   (or, in a question in parts, the part) is left out, with the reason;
//! - a question in parts is one question with a numeric (or choice) answer per part that
//!   has one, each weighted by the part's marks; the parts are marked against the key
//!   alone, since a plain LMS cannot follow through from a student's own earlier answer
//!   (a note says so to the teacher).

use crate::practice::answer::{Answer, Category, UnitKind};
use crate::practice::question::{AnswerKind, Question, TOLERANCE, Topic};
use crate::practice::structured::{self, Item as SetItem, Rule, StructuredQuestion};
use crate::text::typeset;

/// One question as an LMS holds it.
#[derive(Debug, Clone, PartialEq)]
pub struct Item {
    /// Numbered from 1, as `--print` numbers it.
    pub number: usize,
    pub topic: Topic,
    /// Its topic and seed: `Q03 steady state, seed 42`.
    pub name: String,
    /// The question as `--print` writes it, typeset with one minus sign (lines separated
    /// by `\n`).
    pub stem: String,
    /// How to give the answer: the unit and the tolerance, in words.
    pub instruction: String,
    pub body: Body,
    /// The worked solution, one step a line (the LMS shows it after an attempt).
    pub solution: String,
    /// For the teacher, beside the question: how a question in parts is marked there.
    pub note: Option<String>,
}

/// What the student gives.
#[derive(Debug, Clone, PartialEq)]
pub enum Body {
    /// One number.
    Number(NumberAnswer),
    /// One of several choices.
    Choice(Vec<Choice>),
    /// A word: any of these is right.
    Words(Vec<String>),
    /// Several answers in one question (Moodle's Cloze question): the values of a pair,
    /// the real and imaginary parts of roots, or the parts of a question in parts.
    Parts(Vec<Part>),
    /// Not exported; the reason, for the comment left in its place.
    LeftOut(String),
}

/// A number: the values that are right (the exact one first) and the known wrong ones.
#[derive(Debug, Clone, PartialEq)]
pub struct NumberAnswer {
    pub right: Vec<Tolerated>,
    pub wrong: Vec<WrongNumber>,
    /// The unit the number is given in (`s⁻¹`, `m`, `rad`; empty for a pure number).
    pub unit: &'static str,
}

/// A value and the absolute tolerance either side of it, as written.
#[derive(Debug, Clone, PartialEq)]
pub struct Tolerated {
    pub value: String,
    pub tolerance: String,
}

/// A known wrong answer and what it shows.
#[derive(Debug, Clone, PartialEq)]
pub struct WrongNumber {
    pub answer: Tolerated,
    pub feedback: String,
}

/// One choice of a multiple-choice question.
#[derive(Debug, Clone, PartialEq)]
pub struct Choice {
    pub text: String,
    pub right: bool,
    /// What choosing it shows, for a known wrong choice.
    pub feedback: Option<String>,
}

/// One answer of a question with several.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    /// `a`, `b`, … (for a question in parts, the part's own label; `e(i)`, `e(ii)` for
    /// the values of a part that asks for two).
    pub label: String,
    /// For each value of a part that asks for several: the part's own words, shown once
    /// before its values (and with each, where each is a question of its own).
    pub lead: Option<String>,
    /// What it asks for: `c1`, `the amplitude A` (a question in parts: the part's prompt).
    pub ask: String,
    /// Its weight in the question's mark.
    pub marks: u32,
    pub answer: PartAnswer,
}

#[derive(Debug, Clone, PartialEq)]
pub enum PartAnswer {
    Number(NumberAnswer),
    Choice(Vec<Choice>),
    /// A word: any of these is right.
    Words(Vec<String>),
    /// Not exported; the reason.
    LeftOut(String),
}

/// Why a function of t is left out.
pub const EXPRESSION_LEFT_OUT: &str =
    "its answer is an expression in t, which a plain LMS cannot mark";

/// The sentence on the tolerance, under every numeric question.
pub const WITHIN: &str = "answers within 0.5% (3 significant figures) are right";

/// A value as written in an export: six significant figures (a millionth of the value
/// off the exact one, a five-thousandth of the tolerance), in plain decimals.
pub fn value_text(x: f64) -> String {
    decimal(x, 6)
}

/// The absolute tolerance for the exact value `e` with relative tolerance `rel`, on the
/// scale `scale` (|e| for most answers), as written: three significant figures.
pub fn tolerance_text(scale: f64, rel: f64) -> String {
    let abs = if scale > 0.0 { rel * scale } else { rel };
    decimal(abs, 3)
}

/// `x` to `digits` significant figures in plain decimals, never with an exponent (which
/// not every reader of these formats takes): `0.0000639`, `135000`.
pub fn decimal(x: f64, digits: usize) -> String {
    if !x.is_finite() || x == 0.0 {
        return "0".to_string();
    }
    let digits = digits.max(1) as i32;
    let mag = x.abs().log10().floor() as i32;
    let decimals = (digits - 1 - mag).max(0) as usize;
    let rounded = if mag >= digits {
        let scale = 10f64.powi(mag - digits + 1);
        (x / scale).round() * scale
    } else {
        x
    };
    let s = format!("{rounded:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" { "0".to_string() } else { s }
}

fn tolerated(value: f64, scale: f64, rel: f64) -> Tolerated {
    Tolerated {
        value: value_text(value),
        tolerance: tolerance_text(scale, rel),
    }
}

/// The name of question `number` (of `count`) of `seed`: `Q03 steady state, seed 42`,
/// numbered with as many digits as the count needs (at least two), so names sort in order.
pub fn name(number: usize, count: usize, topic: Topic, seed: u64) -> String {
    let digits = count.max(10).to_string().len();
    format!("Q{number:0digits$} {}, seed {seed}", topic.label())
}

/// A question set of `seed` (single questions and questions in parts) as an LMS holds
/// it, numbered from 1.
pub fn items_of_set(seed: u64, set: &[SetItem]) -> Vec<Item> {
    set.iter()
        .enumerate()
        .map(|(i, it)| match it {
            SetItem::Single(q) => item(seed, i + 1, set.len(), q),
            SetItem::Structured(s) => in_parts(seed, i + 1, set.len(), s),
        })
        .collect()
}

/// The questions of `seed` as an LMS holds them, numbered from 1.
pub fn items(seed: u64, questions: &[Question]) -> Vec<Item> {
    questions
        .iter()
        .enumerate()
        .map(|(i, q)| item(seed, i + 1, questions.len(), q))
        .collect()
}

/// Question `number` (of `count`) as an LMS holds it.
pub fn item(seed: u64, number: usize, count: usize, q: &Question) -> Item {
    let unit = q.unit_of(0).default_unit();
    let (instruction, body) = match (q.kind(), &q.answer) {
        (_, Answer::Expression(_)) | (AnswerKind::Function, _) => (
            String::new(),
            Body::LeftOut(EXPRESSION_LEFT_OUT.to_string()),
        ),
        (AnswerKind::Case, Answer::Category(right)) => (
            "Choose one.".to_string(),
            Body::Choice(case_choices(q, *right)),
        ),
        (AnswerKind::RealOrNone, Answer::Category(Category::None)) => (
            none_instruction(unit),
            Body::Words(NONE_WORDS.iter().map(|w| w.to_string()).collect()),
        ),
        (AnswerKind::Roots, Answer::Numbers(v)) if v.len() == 4 => roots(v),
        (AnswerKind::Pair, Answer::Numbers(v)) if v.len() == 2 => {
            (format!("{}.", capitalised(WITHIN)), Body::Parts(pair(q, v)))
        }
        (AnswerKind::Complex, Answer::Numbers(v)) if v.len() == 2 => (
            format!("{}.", capitalised(WITHIN)),
            Body::Parts(complex(q, v)),
        ),
        (kind, Answer::Numbers(v)) if v.len() == 1 => {
            let instruction = match kind {
                AnswerKind::Angle => format!("Give the angle in radians; {WITHIN}."),
                AnswerKind::RealOrNone => format!(
                    "{}; {WITHIN}.",
                    none_instruction(unit).trim_end_matches('.')
                ),
                _ if unit.is_empty() => format!("Give the answer as a number; {WITHIN}."),
                _ => format!("Give the answer in {unit}; {WITHIN}."),
            };
            (instruction, Body::Number(one_number(q, v[0], unit)))
        }
        // No topic has another shape; were one added, it is left out rather than
        // exported wrong.
        _ => (
            String::new(),
            Body::LeftOut("its answer has a shape the export does not know".to_string()),
        ),
    };
    Item {
        number,
        topic: q.topic,
        name: name(number, count, q.topic, seed),
        stem: typeset(&q.prompt),
        instruction,
        body,
        solution: typeset(&q.solution),
        note: None,
    }
}

/// The words the tutor reads as `none`, written out.
pub const NONE_WORDS: [&str; 4] = ["none", "no peak", "no resonance", "does not exist"];

fn none_instruction(unit: &str) -> String {
    format!("Give the answer in {unit}, or the word none if it does not exist.")
}

fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map(|f| f.to_uppercase().chain(c).collect())
        .unwrap_or_default()
}

/// One number: right within the tolerance, and its one-number traps as wrong answers.
fn one_number(q: &Question, e: f64, unit: &'static str) -> NumberAnswer {
    let mut wrong: Vec<WrongNumber> = q
        .traps
        .iter()
        .filter_map(|t| match &t.answer {
            // A trap the tutor itself marks right (worked from the prompt's rounded
            // numbers, within the band) is not a wrong answer there either.
            Answer::Numbers(v)
                if v.len() == 1
                    && v[0].is_finite()
                    && !q.check(&value_text(v[0])).is_ok_and(|m| m.correct) =>
            {
                Some(WrongNumber {
                    answer: tolerated(v[0], v[0].abs(), q.tolerance),
                    feedback: trap_feedback(q, t),
                })
            }
            _ => None,
        })
        .collect();
    // Two traps of one value: the first's words, as the tutor (which takes the first)
    // would give them.
    let mut seen = Vec::new();
    wrong.retain(|w| {
        let fresh = !seen.contains(&w.answer.value);
        seen.push(w.answer.value.clone());
        fresh
    });
    NumberAnswer {
        right: vec![tolerated(e, e.abs(), q.tolerance)],
        wrong,
        unit,
    }
}

/// A trap's explanation, and the lesson that covers it where it names a misconception.
fn trap_feedback(q: &Question, t: &crate::practice::question::Trap) -> String {
    match t.misconception {
        Some(m) => typeset(&format!("{} See {}.", t.explanation, q.lesson_for(m))),
        None => typeset(&t.explanation),
    }
}

/// The four damping cases in their usual order, the right one marked, a trap's
/// explanation on the wrong choice it names.
fn case_choices(q: &Question, right: Category) -> Vec<Choice> {
    Category::ALL
        .into_iter()
        .filter(|c| c.is_case())
        .map(|c| Choice {
            text: c.label().to_string(),
            right: c == right,
            feedback: q
                .traps
                .iter()
                .find(|t| t.answer == Answer::Category(c) && c != right)
                .map(|t| trap_feedback(q, t)),
        })
        .collect()
}

/// The two values of a pair (c1, c2 or A, ω), each with its unit and tolerance.
fn pair(q: &Question, v: &[f64]) -> Vec<Part> {
    // The tutor judges these pairs on the scale of the larger value, as the LMS must.
    let floor = if matches!(q.topic, Topic::Constants | Topic::TrialCoefficients) {
        0.1 * v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
    } else {
        0.0
    };
    let printed = match q.printed_working() {
        Some(Answer::Numbers(p)) if p.len() == v.len() => Some(p),
        _ => None,
    };
    let asks: [&str; 2] = match q.topic {
        Topic::SteadyState => ["the amplitude A", "the angular frequency ω"],
        Topic::Constants => ["c1", "c2"],
        Topic::TrialCoefficients => ["C", "D"],
        _ => ["the first value", "the second value"],
    };
    v.iter()
        .enumerate()
        .map(|(i, &e)| {
            let scale = e.abs().max(floor);
            let mut right = vec![tolerated(e, scale, q.tolerance)];
            // Working from the prompt's rounded numbers is right too, where it differs.
            if let Some(p) = printed.as_ref().and_then(|p| p.get(i).copied())
                && p.is_finite()
                && (p - e).abs() > q.tolerance * scale
            {
                right.push(tolerated(p, p.abs().max(floor), q.tolerance));
            }
            Part {
                label: part_label(i),
                lead: None,
                ask: asks[i.min(1)].to_string(),
                marks: 1,
                answer: PartAnswer::Number(NumberAnswer {
                    right,
                    wrong: Vec::new(),
                    unit: unit_shown(q.unit_of(i)),
                }),
            }
        })
        .collect()
}

/// The unit a value is given in; a constant of x_c has none of its own (c2 of the
/// critical case is in m/s), so none is named.
fn unit_shown(kind: UnitKind) -> &'static str {
    match kind {
        UnitKind::Constant => "",
        k => k.default_unit(),
    }
}

/// `a`, `b`, … `z`, then `27`, …
pub fn part_label(i: usize) -> String {
    u8::try_from(i)
        .ok()
        .filter(|&i| i < 26)
        .map(|i| char::from(b'a' + i).to_string())
        .unwrap_or_else(|| (i + 1).to_string())
}

/// Two roots: a double root is one number; a complex pair its real part and the size of
/// its imaginary part; two real roots the larger and the smaller. Each part is within
/// 0.5% of the size of its root.
fn roots(v: &[f64]) -> (String, Body) {
    let rel = TOLERANCE;
    let (re1, im1, re2, im2) = (v[0], v[1], v[2], v[3]);
    let size1 = re1.hypot(im1);
    let number = |value: f64, scale: f64| {
        PartAnswer::Number(NumberAnswer {
            right: vec![tolerated(value, scale, rel)],
            wrong: Vec::new(),
            unit: "s⁻¹",
        })
    };
    let part = |i: usize, ask: &str, answer: PartAnswer| Part {
        label: part_label(i),
        lead: None,
        ask: ask.to_string(),
        marks: 1,
        answer,
    };
    if re1 == re2 && im1 == im2 {
        let body = Body::Number(NumberAnswer {
            right: vec![tolerated(re1, size1, rel)],
            wrong: Vec::new(),
            unit: "s⁻¹",
        });
        return (
            format!("The roots are equal: give the double root in s⁻¹; {WITHIN}."),
            body,
        );
    }
    if im1 != 0.0 {
        let parts = vec![
            part(0, "the real part of the roots", number(re1, size1)),
            part(
                1,
                "the positive imaginary part (the roots are the real part ± i times this)",
                number(im1.abs(), size1),
            ),
        ];
        return (
            format!("The roots are a complex pair; {WITHIN}."),
            Body::Parts(parts),
        );
    }
    let (hi, lo) = if re1 >= re2 { (re1, re2) } else { (re2, re1) };
    let parts = vec![
        part(0, "the larger root (nearer 0)", number(hi, hi.abs())),
        part(1, "the smaller root", number(lo, lo.abs())),
    ];
    (
        format!("The roots are real and different; {WITHIN}."),
        Body::Parts(parts),
    )
}

/// A complex number: its real and imaginary parts, each within 0.5% of its size.
fn complex(q: &Question, v: &[f64]) -> Vec<Part> {
    let size = v[0].hypot(v[1]);
    ["the real part", "the imaginary part"]
        .iter()
        .enumerate()
        .map(|(i, ask)| Part {
            label: part_label(i),
            lead: None,
            ask: ask.to_string(),
            marks: 1,
            answer: PartAnswer::Number(NumberAnswer {
                right: vec![tolerated(v[i], size, q.tolerance)],
                wrong: Vec::new(),
                unit: unit_shown(q.unit_of(0)),
            }),
        })
        .collect()
}

/// `n` marks shared over `k` answers, as whole marks of at least 1 each, the first
/// taking what does not share evenly.
fn share_marks(n: u32, k: usize) -> Vec<u32> {
    let k32 = u32::try_from(k.max(1)).unwrap_or(1);
    let base = n / k32;
    let extra = n % k32;
    (0..k32)
        .map(|i| (base + u32::from(i < extra)).max(1))
        .collect()
}

/// Roman numerals for the values of one part: `i`, `ii`, …
fn roman(i: usize) -> &'static str {
    ["i", "ii", "iii", "iv", "v", "vi"]
        .get(i)
        .copied()
        .unwrap_or("vii")
}

/// What each value of a part that asks for two is: from its form (`A, ω: …`,
/// `β, ω_r: …`), or as the single question names them (`the real part`).
fn asks_of(part: &structured::Part, values: &[Part]) -> Vec<String> {
    if let Rule::DampingRange { .. } = &part.rule {
        return vec!["the lowest b".to_string(), "the highest b".to_string()];
    }
    if let Some((head, _)) = part.form.split_once(':') {
        let names: Vec<String> = head.split(',').map(|s| s.trim().to_string()).collect();
        if names.len() == values.len() && names.iter().all(|s| !s.is_empty() && s.len() <= 12) {
            return names;
        }
    }
    values.iter().map(|v| v.ask.clone()).collect()
}

/// A question in parts as one question with an answer per part: each part's own
/// question exported as a single one would be, its marks shared over its answers.
fn in_parts(seed: u64, number: usize, count: usize, s: &StructuredQuestion) -> Item {
    let mut parts = Vec::new();
    let mut solution = Vec::new();
    for p in &s.parts {
        let label = p.label.to_string();
        let prompt = typeset(&p.prompt);
        solution.push(format!("({label}) {}", typeset(&p.question.solution)));
        if let Rule::CaseWithReason { reasons } = &p.rule {
            parts.extend(case_with_reason(s, p, &prompt, reasons));
            continue;
        }
        let single = item(seed, number, count, &p.question);
        let one = |answer: PartAnswer| Part {
            label: label.clone(),
            lead: None,
            ask: prompt.clone(),
            marks: p.marks(),
            answer,
        };
        match single.body {
            Body::Number(n) => parts.push(one(PartAnswer::Number(n))),
            Body::Choice(c) => parts.push(one(PartAnswer::Choice(c))),
            Body::Words(w) => parts.push(one(PartAnswer::Words(w))),
            Body::LeftOut(why) => parts.push(one(PartAnswer::LeftOut(why))),
            Body::Parts(mut values) => {
                if let (Answer::Numbers(v), false) =
                    (&p.question.answer, p.question.kind() == AnswerKind::Complex)
                {
                    rescale(p, v, &mut values);
                }
                let asks = asks_of(p, &values);
                let marks = share_marks(p.marks(), values.len());
                for (i, ((v, ask), m)) in values.into_iter().zip(asks).zip(marks).enumerate() {
                    parts.push(Part {
                        label: format!("{label}({})", roman(i)),
                        lead: Some(prompt.clone()),
                        ask,
                        marks: m,
                        answer: v.answer,
                    });
                }
            }
        }
    }
    let follow_through = s.parts.iter().any(|p| p.scheme.iter().any(|m| m.ft));
    let note = format!(
        "Question {number} is in parts, {} marks, each answer weighted by its part's marks. The LMS marks each answer against the key alone: it gives no method mark for a wrong value{}.",
        s.marks(),
        if follow_through {
            ", and no follow-through (ft) mark on a student's own earlier answer"
        } else {
            ""
        }
    );
    Item {
        number,
        topic: s.topic,
        name: name(number, count, s.topic, seed),
        stem: typeset(&s.stem),
        instruction: format!("{}.", capitalised(WITHIN)),
        body: Body::Parts(parts),
        solution: solution.join("\n"),
        note: Some(note),
    }
}

/// A pair within a part, judged as its scheme judges it rather than as the single
/// question would: each value against the key alone (no second answer from rounded
/// working); on the scale of the larger of the two where one is small (a part's pair of
/// constants, β and ω_r), except the long-term A, ω, each on its own scale; and the
/// lowest b of a range, which is 0, on the scale of the highest.
fn rescale(p: &structured::Part, v: &[f64], values: &mut [Part]) {
    let larger = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let scales: Vec<f64> = match &p.rule {
        Rule::DampingRange { .. } => vec![v.get(1).copied().unwrap_or(0.0).abs(); v.len()],
        Rule::LongTerm { .. } => v.iter().map(|x| x.abs()).collect(),
        _ => v.iter().map(|x| x.abs().max(0.1 * larger)).collect(),
    };
    for ((part, &e), &scale) in values.iter_mut().zip(v).zip(&scales) {
        if let PartAnswer::Number(n) = &mut part.answer {
            n.right = vec![tolerated(e, scale.max(e.abs()), p.question.tolerance)];
        }
    }
}

/// "The reason, then the case": a number (b² − 4mk, p² − ω0² or ζ, of either sign) and
/// a choice of the four cases.
fn case_with_reason(
    s: &StructuredQuestion,
    p: &structured::Part,
    prompt: &str,
    reasons: &[f64],
) -> Vec<Part> {
    let pr = &s.params;
    // The scale a reason of 0 (critical damping) is judged on: b², ω0², 1.
    let scales = [4.0 * pr.mass * pr.stiffness, pr.stiffness / pr.mass, 1.0];
    let mut right = Vec::new();
    for (&c, &scale) in reasons.iter().zip(&scales) {
        let on = if c == 0.0 { scale } else { c.abs() };
        right.push(tolerated(c, on, p.question.tolerance));
        if c != 0.0 {
            right.push(tolerated(-c, on, p.question.tolerance));
        }
    }
    let marks = share_marks(p.marks(), 2);
    let label = p.label;
    let choices = match &p.question.answer {
        Answer::Category(c) => case_choices(&p.question, *c),
        _ => Vec::new(),
    };
    vec![
        Part {
            label: format!("{label}(i)"),
            lead: Some(prompt.to_string()),
            ask: "the reason: b² − 4mk, p² − ω0² or ζ = b/(2√(mk))".to_string(),
            marks: marks[0],
            answer: PartAnswer::Number(NumberAnswer {
                right,
                wrong: Vec::new(),
                unit: "",
            }),
        },
        Part {
            label: format!("{label}(ii)"),
            lead: Some(prompt.to_string()),
            ask: "the damping case".to_string(),
            marks: marks.get(1).copied().unwrap_or(1),
            answer: PartAnswer::Choice(choices),
        },
    ]
}

/// How many of the items were exported whole, as several answers, or left out.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Tally {
    pub questions: usize,
    /// Exported, one answer or several.
    pub exported: usize,
    /// Of those, the ones with several answers (a Cloze question in Moodle XML).
    pub in_parts: usize,
    /// The numbers of the questions left out.
    pub left_out: Vec<usize>,
    /// Parts left out of questions that are exported: `4b`.
    pub parts_left_out: Vec<String>,
}

impl Tally {
    pub fn of(items: &[Item]) -> Tally {
        let mut t = Tally {
            questions: items.len(),
            ..Tally::default()
        };
        for item in items {
            match &item.body {
                Body::LeftOut(_) => t.left_out.push(item.number),
                Body::Parts(parts) => {
                    let out: Vec<String> = parts
                        .iter()
                        .filter(|p| matches!(p.answer, PartAnswer::LeftOut(_)))
                        .map(|p| format!("{}{}", item.number, p.label))
                        .collect();
                    if out.len() == parts.len() {
                        t.left_out.push(item.number);
                    } else {
                        t.exported += 1;
                        t.in_parts += 1;
                        t.parts_left_out.extend(out);
                    }
                }
                _ => t.exported += 1,
            }
        }
        t
    }
}

/// The comment left where a question is left out: what it was and why, and (with
/// `command`, where the format's comments can hold `--`) how to mark it instead.
pub fn left_out_note(item: &Item, seed: u64, count: usize, why: &str, command: bool) -> String {
    let how = if command {
        format!(" Mark it with: resonance practice --seed {seed} --count {count} --mark FILE")
    } else {
        " resonance practice marks it, given the same seed and count.".to_string()
    };
    format!(
        "Question {} ({}) is left out: {why}.{how}",
        item.number,
        item.topic.label()
    )
}

/// A part's line: `(b) Find the critical b. Give it in kg/s. [2 marks]` for a part in
/// its own words, `(a) c1, in m` for a value named.
pub fn part_line(part: &Part) -> String {
    let unit = match &part.answer {
        PartAnswer::Number(n) => n.unit,
        _ => "",
    };
    let sentence = part.ask.ends_with(['.', '?']);
    let unit = match (unit.is_empty(), sentence) {
        (true, _) => String::new(),
        (false, true) => format!(" Give it in {unit}."),
        (false, false) => format!(", in {unit}"),
    };
    // A part in its own words shows its marks, as a paper does; a value named (c1 of a
    // pair) is one mark of one question.
    let marks = match (part.marks, sentence) {
        (1, false) => String::new(),
        (1, true) => " [1 mark]".to_string(),
        (n, _) => format!(" [{n} marks]"),
    };
    format!("{} {}{unit}{marks}", shown_label(&part.label), part.ask)
}

/// `(a)`, and `(e)(ii)` for the second value of part e.
pub fn shown_label(label: &str) -> String {
    match label.split_once('(') {
        // `e(ii)`: the part, then the value (its closing bracket is in `sub`).
        Some((part, sub)) => format!("({part})({sub}"),
        None => format!("({label})"),
    }
}

/// The line before the values of a part that asks for several: `(e) Describe …`.
pub fn lead_line(part: &Part) -> Option<String> {
    let lead = part.lead.as_ref()?;
    let base = part.label.split('(').next().unwrap_or(&part.label);
    Some(format!("({base}) {lead}"))
}

/// The comment left where a part is left out.
pub fn part_left_out_note(item: &Item, part: &Part, why: &str) -> String {
    format!(
        "Part {}{} of question {} ({}) is left out: {why}.",
        item.number,
        part.label,
        item.number,
        item.topic.label()
    )
}

/// The first line of an export: what it holds and (with `command`) how to get the same
/// set again.
pub fn heading(seed: u64, count: usize, command: bool) -> String {
    if command {
        format!(
            "resonance practice --seed {seed} --count {count} --export gift: the same questions as --print, numbered as it numbers them"
        )
    } else {
        format!(
            "resonance practice, seed {seed}, {count} questions: the same questions as its worksheet for this seed and count, numbered as it numbers them"
        )
    }
}
