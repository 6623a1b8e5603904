//! `--mark FILE`: a file of answers marked, as a mark sheet or as JSON.
//!
//! Line i answers question i; a line labelled `3a)`, `3(a)` or `3a:` answers part (a)
//! of question 3, wherever it stands in the file, and an unlabelled line i answers the
//! first part of question i when that question has parts. An empty line skips a
//! question. A label naming a question or part the set does not have, a part label on a
//! question with no parts, or two answers to one part are refused with the line named.

use super::layout::{TextLayout, as_typed, indented};
use crate::practice::marking::{PartMark, StructuredMark, Verdict};
use crate::practice::question::{Misconception, Question};
use crate::practice::structured::{Item, SINGLE_MARKS};
use crate::practice::{Answer, Topic};
use serde::Serialize;
use std::io::Read;

/// Largest answer file read.
const MAX_MARK_FILE: u64 = 16 * 1024 * 1024;

/// The answers given to one item: a line for a single question, a line a part for a
/// question in parts (empty: not answered).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Given {
    Single(String),
    Parts(Vec<String>),
}

/// A line's part label, `3a)`, `3(a)` or `3a:`: the question's number, the part's
/// letter (lower case) and the answer after the label.
pub fn label(line: &str) -> Option<(u64, char, &str)> {
    let s = line.trim_start();
    let digits = s.find(|c: char| !c.is_ascii_digit()).unwrap_or(s.len());
    if digits == 0 {
        return None;
    }
    let number: u64 = s[..digits].parse().ok()?;
    let rest = s[digits..].trim_start();
    let mut chars = rest.char_indices();
    let (letter, after) = match chars.next()? {
        (_, '(') => {
            let (_, l) = chars.next()?;
            let (i, close) = chars.next()?;
            (close == ')').then_some((l, &rest[i + 1..]))?
        }
        (_, l) => {
            let (i, mark) = chars.next()?;
            matches!(mark, ')' | ':').then_some((l, &rest[i + 1..]))?
        }
    };
    letter
        .is_ascii_alphabetic()
        .then(|| (number, letter.to_ascii_lowercase(), after.trim()))
}

/// Reads the answer file (or standard input for `-`) as text.
fn read_file(file: &std::path::Path) -> Result<String, String> {
    let shown = file.display();
    let mut bytes = Vec::new();
    let read = if file.as_os_str() == "-" {
        std::io::stdin()
            .lock()
            .take(MAX_MARK_FILE + 1)
            .read_to_end(&mut bytes)
    } else {
        std::fs::File::open(file).and_then(|f| f.take(MAX_MARK_FILE + 1).read_to_end(&mut bytes))
    };
    read.map_err(|e| format!("cannot read the answers in '{shown}' (--mark): {e}"))?;
    if bytes.len() as u64 > MAX_MARK_FILE {
        return Err(format!(
            "'{shown}' (--mark) is larger than {} MiB: it should hold one answer a line",
            MAX_MARK_FILE / (1024 * 1024)
        ));
    }
    let text = String::from_utf8(bytes).map_err(|_| {
        format!("'{shown}' (--mark) is not UTF-8 text: save the answers as plain text")
    })?;
    Ok(text.strip_prefix('\u{feff}').unwrap_or(&text).to_string())
}

/// The answers in `file` to each of `items`.
pub fn read_answers(file: &std::path::Path, items: &[Item]) -> Result<Vec<Given>, String> {
    let text = read_file(file)?;
    answers_from(&text, items, &file.display().to_string())
}

/// The answers in `text` (a file's contents, `shown` its name) to each of `items`.
pub fn answers_from(text: &str, items: &[Item], shown: &str) -> Result<Vec<Given>, String> {
    let count = items.len();
    let mut lines: Vec<&str> = text.lines().collect();
    while lines.len() > count && lines.last().is_some_and(|l| l.trim().is_empty()) {
        lines.pop();
    }
    let mut given: Vec<Given> = items
        .iter()
        .map(|item| match item {
            Item::Single(_) => Given::Single(String::new()),
            Item::Structured(s) => Given::Parts(vec![String::new(); s.parts.len()]),
        })
        .collect();
    // Which line answered each part, to name both lines of a repeat.
    let mut answered: Vec<Vec<Option<usize>>> = items
        .iter()
        .map(|item| match item {
            Item::Single(_) => vec![None],
            Item::Structured(s) => vec![None; s.parts.len()],
        })
        .collect();
    let labelled = lines.iter().any(|l| label(l).is_some());
    for (n, line) in lines.iter().enumerate() {
        let at = n + 1;
        let (q, part, answer) = match label(line) {
            Some((q, letter, answer)) => {
                let Some(item) = usize::try_from(q)
                    .ok()
                    .filter(|&q| (1..=count).contains(&q))
                    .and_then(|q| items.get(q - 1))
                else {
                    return Err(format!(
                        "line {at} of '{shown}' (--mark) answers {q}({letter}), but there {} {count} question{}: give --count {q} or remove the line",
                        if count == 1 { "is" } else { "are" },
                        if count == 1 { "" } else { "s" },
                    ));
                };
                let q = q as usize;
                match item {
                    Item::Single(_) => {
                        return Err(format!(
                            "line {at} of '{shown}' (--mark) answers {q}({letter}), but question {q} is not in parts: write its answer without a label on line {q}"
                        ));
                    }
                    Item::Structured(s) => match s.part(letter) {
                        Some((i, _)) => (q - 1, i, answer),
                        None => {
                            return Err(format!(
                                "line {at} of '{shown}' (--mark) answers {q}({letter}), but question {q} has parts {}",
                                s.labels()
                            ));
                        }
                    },
                }
            }
            None => {
                if at > count {
                    return Err(if labelled {
                        format!(
                            "line {at} of '{shown}' (--mark) has no label, so it answers question {at}, but there are only {count} questions: label it (3a) …) or give --count {at}"
                        )
                    } else {
                        format!(
                            "'{shown}' (--mark) has {} answer lines but there are only {count} questions: give --count {} or remove the extra lines",
                            lines.len(),
                            lines.len()
                        )
                    });
                }
                if line.trim().is_empty() {
                    continue;
                }
                (n, 0, line.trim())
            }
        };
        if let Some(before) = answered[q][part] {
            let name = match &given[q] {
                Given::Single(_) => format!("question {}", q + 1),
                Given::Parts(_) => format!("{}({})", q + 1, (b'a' + part as u8) as char),
            };
            return Err(format!(
                "line {at} of '{shown}' (--mark) answers {name}, which line {} answers already: keep one of them",
                before + 1
            ));
        }
        answered[q][part] = Some(n);
        match &mut given[q] {
            Given::Single(s) => *s = answer.to_string(),
            Given::Parts(p) => p[part] = answer.to_string(),
        }
    }
    Ok(given)
}

/// One single question's mark in `--mark`.
#[derive(Debug, Clone, PartialEq)]
pub struct MarkedAnswer {
    /// The line as given (trimmed), its control characters shown as escapes.
    pub given: String,
    /// The answer as read, if it could be.
    pub parsed: Option<String>,
    /// `right`, `close`, `wrong`, `unreadable` or `skipped`.
    pub verdict: &'static str,
    pub misconception: Option<Misconception>,
    pub feedback: String,
}

impl MarkedAnswer {
    /// Marks where marks are added up: M1 A1 right, M1 A0 close, else none.
    pub fn marks(&self) -> u32 {
        match self.verdict {
            "right" => SINGLE_MARKS,
            "close" => SINGLE_MARKS / 2,
            _ => 0,
        }
    }
}

/// One item's mark.
#[derive(Debug, Clone, PartialEq)]
pub enum ItemMark {
    Single(MarkedAnswer),
    Structured(StructuredMark),
}

impl ItemMark {
    /// Marks gained and available.
    pub fn marks(&self) -> (u32, u32) {
        match self {
            ItemMark::Single(m) => (m.marks(), SINGLE_MARKS),
            ItemMark::Structured(s) => (s.awarded, s.marks),
        }
    }
}

/// Marks one answer to a single question; a blank answer is skipped. What was given is
/// kept with its control characters shown as escapes (it is printed and put in JSON),
/// and an answer holding one is refused, naming it.
pub fn mark_one(q: &Question, given: &str) -> MarkedAnswer {
    let raw = given.trim();
    let given = crate::text::sanitize(raw);
    if given.is_empty() {
        return MarkedAnswer {
            given,
            parsed: None,
            verdict: "skipped",
            misconception: None,
            feedback: "Not answered.".to_string(),
        };
    }
    match q.check(raw) {
        Ok(m) => MarkedAnswer {
            given,
            parsed: Some(m.read_as),
            verdict: m.verdict.id(),
            misconception: m.misconception,
            feedback: m.feedback,
        },
        Err(e) => MarkedAnswer {
            given,
            parsed: None,
            verdict: "unreadable",
            misconception: None,
            feedback: format!("Can't read that: {}.", e.message),
        },
    }
}

/// Marks `answers[i]` against `questions[i]`; a missing or blank answer is skipped.
pub fn mark_all(questions: &[Question], answers: &[String]) -> Vec<MarkedAnswer> {
    questions
        .iter()
        .enumerate()
        .map(|(i, q)| mark_one(q, answers.get(i).map_or("", String::as_str)))
        .collect()
}

/// Marks each item on its answers (missing ones skipped).
pub fn mark_items(items: &[Item], answers: &[Given]) -> Vec<ItemMark> {
    items
        .iter()
        .enumerate()
        .map(|(i, item)| match (item, answers.get(i)) {
            (Item::Single(q), Some(Given::Single(a))) => ItemMark::Single(mark_one(q, a)),
            (Item::Single(q), _) => ItemMark::Single(mark_one(q, "")),
            (Item::Structured(s), given) => {
                let parts: Vec<Option<&str>> = match given {
                    Some(Given::Parts(p)) => p.iter().map(|a| Some(a.as_str())).collect(),
                    _ => Vec::new(),
                };
                ItemMark::Structured(s.mark(&parts))
            }
        })
        .collect()
}

/// One single question's object of the `--mark --json` contract: these eight fields, in
/// this order.
#[derive(Serialize)]
struct MarkJson<'a> {
    index: usize,
    topic: Topic,
    given: &'a str,
    parsed: Option<&'a str>,
    verdict: &'a str,
    misconception: Option<Misconception>,
    feedback: &'a str,
    expected: &'a Answer,
}

/// A question in parts in the `--mark --json` contract: the eight fields of a single
/// question's object (those a question in parts answers per part are null: given,
/// parsed, misconception, expected; its verdict is `right` for every mark, `partial`,
/// `wrong` or `skipped`), and its marks gained and available and its parts.
#[derive(Serialize)]
struct StructuredMarkJson<'a> {
    index: usize,
    topic: Topic,
    given: Option<&'a str>,
    parsed: Option<&'a str>,
    verdict: &'a str,
    misconception: Option<Misconception>,
    feedback: String,
    expected: Option<&'a Answer>,
    awarded: u32,
    marks: u32,
    parts: Vec<PartJson<'a>>,
}

/// One part's mark: these nine fields, in this order.
#[derive(Serialize)]
struct PartJson<'a> {
    label: String,
    given: Option<String>,
    verdict: &'static str,
    awarded: u32,
    marks: u32,
    codes: Vec<String>,
    ft: bool,
    misconception: Option<Misconception>,
    feedback: &'a str,
}

/// A question in parts as a whole: every mark, some, none, or nothing answered.
pub fn structured_verdict(m: &StructuredMark) -> &'static str {
    if m.parts.iter().all(|p| p.given.is_none()) {
        "skipped"
    } else if m.awarded == m.marks {
        "right"
    } else if m.awarded > 0 {
        "partial"
    } else {
        "wrong"
    }
}

/// `10/12 marks: (a) M1 A0, (b) B1 M1 A1 A1, …`
pub fn structured_summary(m: &StructuredMark) -> String {
    let parts: Vec<String> = m
        .parts
        .iter()
        .map(|p| format!("({}) {}", p.label, p.codes_line()))
        .collect();
    format!("{}/{} marks: {}", m.awarded, m.marks, parts.join(", "))
}

fn part_json(p: &PartMark) -> PartJson<'_> {
    PartJson {
        label: p.label.to_string(),
        given: p.given.as_ref().map(|g| crate::text::sanitize(g)),
        verdict: p.verdict.id(),
        awarded: p.awarded,
        marks: p.marks,
        codes: p.code_list(),
        ft: p.ft,
        misconception: p.misconception,
        feedback: &p.feedback,
    }
}

/// One object of the `--mark --json` document, each kind with its fields in order.
#[derive(Serialize)]
#[serde(untagged)]
enum ItemMarkJson<'a> {
    Single(MarkJson<'a>),
    Structured(StructuredMarkJson<'a>),
}

/// The `--mark --json` document: one object per item, in order.
pub fn marks_json(items: &[Item], marks: &[ItemMark]) -> String {
    let docs: Vec<ItemMarkJson> = items
        .iter()
        .zip(marks)
        .enumerate()
        .filter_map(|(index, (item, m))| match (item, m) {
            (Item::Single(q), ItemMark::Single(m)) => Some(ItemMarkJson::Single(MarkJson {
                index,
                topic: q.topic,
                given: &m.given,
                parsed: m.parsed.as_deref(),
                verdict: m.verdict,
                misconception: m.misconception,
                feedback: &m.feedback,
                expected: &q.answer,
            })),
            (Item::Structured(s), ItemMark::Structured(m)) => {
                Some(ItemMarkJson::Structured(StructuredMarkJson {
                    index,
                    topic: s.topic,
                    given: None,
                    parsed: None,
                    verdict: structured_verdict(m),
                    misconception: None,
                    feedback: structured_summary(m),
                    expected: None,
                    awarded: m.awarded,
                    marks: m.marks,
                    parts: m.parts.iter().map(part_json).collect(),
                }))
            }
            _ => None,
        })
        .collect();
    serde_json::to_string(&docs).unwrap_or_else(|_| "[]".to_string())
}

/// The mark sheet: each question's verdict (a question in parts: each part's codes and
/// marks), the answer given and as read, the feedback, the expected answer where it was
/// not right, and the totals: single questions right, and marks.
pub fn mark_sheet(
    seed: u64,
    items: &[Item],
    marks: &[ItemMark],
    file: &std::path::Path,
    layout: TextLayout,
) -> String {
    let mut out = String::new();
    indented(
        &mut out,
        &format!(
            "Mark sheet: seed {seed}, {} question{}, answers from {}",
            items.len(),
            if items.len() == 1 { "" } else { "s" },
            crate::text::sanitize(&file.display().to_string())
        ),
        0,
        layout,
    );
    out.push('\n');
    let singles: Vec<&MarkedAnswer> = marks
        .iter()
        .filter_map(|m| match m {
            ItemMark::Single(m) => Some(m),
            ItemMark::Structured(_) => None,
        })
        .collect();
    for (i, (item, m)) in items.iter().zip(marks).enumerate() {
        match (item, m) {
            (Item::Single(q), ItemMark::Single(m)) => single_entry(&mut out, i, q, m, layout),
            (Item::Structured(s), ItemMark::Structured(m)) => {
                indented(
                    &mut out,
                    &format!(
                        "{}. {}: {}/{} marks",
                        i + 1,
                        s.topic.label(),
                        m.awarded,
                        m.marks
                    ),
                    0,
                    layout,
                );
                for p in &m.parts {
                    indented(
                        &mut out,
                        &format!(
                            "({}) {}: {}/{}",
                            p.label,
                            p.codes_line(),
                            p.awarded,
                            p.marks
                        ),
                        4,
                        layout,
                    );
                    if let Some(g) = &p.given {
                        as_typed(
                            &mut out,
                            &format!("Given: {}", crate::text::sanitize(g)),
                            8,
                            layout,
                        );
                    }
                    indented(&mut out, &p.feedback, 8, layout);
                }
            }
            _ => {}
        }
    }
    out.push('\n');
    let count = |v: &str| singles.iter().filter(|m| m.verdict == v).count();
    let structured = items.len() - singles.len();
    indented(
        &mut out,
        &format!(
            "Total: {}/{} right, {} close, {} wrong, {} unreadable, {} skipped{}",
            count("right"),
            singles.len(),
            count("close"),
            count("wrong"),
            count("unreadable"),
            count("skipped"),
            match structured {
                0 => String::new(),
                1 => "; 1 question in parts".to_string(),
                n => format!("; {n} questions in parts"),
            }
        ),
        0,
        layout,
    );
    let (gained, available) = marks
        .iter()
        .map(ItemMark::marks)
        .fold((0, 0), |(g, a), (x, y)| (g + x, a + y));
    indented(
        &mut out,
        &format!(
            "Marks: {gained}/{available} (a single question is worth {SINGLE_MARKS}: M1 A1 when right, M1 A0 when close)"
        ),
        0,
        layout,
    );
    out
}

fn single_entry(out: &mut String, i: usize, q: &Question, m: &MarkedAnswer, layout: TextLayout) {
    let named = m
        .misconception
        .map(|c| format!(" ({})", c.id()))
        .unwrap_or_default();
    indented(
        out,
        &format!("{}. {}: {}{named}", i + 1, q.topic.label(), m.verdict),
        0,
        layout,
    );
    if !m.given.is_empty() {
        as_typed(out, &format!("Given: {}", m.given), 4, layout);
    }
    if m.verdict != "skipped" {
        indented(out, &m.feedback, 4, layout);
    }
    if m.verdict != Verdict::Right.id() {
        indented(out, &format!("Expected: {}", q.answer_shown()), 4, layout);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_are_read_in_the_three_forms() {
        assert_eq!(label("3a) 0.354"), Some((3, 'a', "0.354")));
        assert_eq!(label("12(b) 2 + i"), Some((12, 'b', "2 + i")));
        assert_eq!(label("3C: e^(-t)"), Some((3, 'c', "e^(-t)")));
        assert_eq!(label("  4 (d)x"), Some((4, 'd', "x")));
        for answer in ["2.65", "3e-2", "-1 ± 2.83i", "2pi", "3 rad/s", "1e5", "(a)"] {
            assert_eq!(label(answer), None, "{answer}");
        }
    }
}
