//! The teacher's papers in plain text: the worksheet (`--print`), an answer file read
//! and marked (`--mark`), the mark sheet and its `--json` form.

use crate::practice::marking::Verdict;
use crate::practice::question::{Misconception, Question, TOLERANCE_NOTE};
use crate::practice::{Answer, Topic};
use serde::Serialize;
use std::io::Read;

impl TextLayout {
    /// The text as printed: no control characters but newlines.
    pub fn finish(&self, text: &str) -> String {
        text.chars()
            .filter(|&c| c == '\n' || !c.is_control())
            .collect()
    }
}

/// Largest answer file read.
const MAX_MARK_FILE: u64 = 16 * 1024 * 1024;

/// The lines of an answer file, one per question (fewer lines leave the rest skipped;
/// blank lines past the last question are ignored).
pub fn read_answers(file: &std::path::Path, count: u64) -> Result<Vec<String>, String> {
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
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    while lines.len() as u64 > count && lines.last().is_some_and(|l| l.trim().is_empty()) {
        lines.pop();
    }
    if lines.len() as u64 > count {
        return Err(format!(
            "'{shown}' (--mark) has {} answer lines but there are only {count} questions: give --count {} or remove the extra lines",
            lines.len(),
            lines.len()
        ));
    }
    Ok(lines)
}

/// One question's mark in `--mark`.
#[derive(Debug, Clone, PartialEq)]
pub struct MarkedAnswer {
    /// The line as given (trimmed).
    pub given: String,
    /// The answer as read, if it could be.
    pub parsed: Option<String>,
    /// `right`, `close`, `wrong`, `unreadable` or `skipped`.
    pub verdict: &'static str,
    pub misconception: Option<Misconception>,
    pub feedback: String,
}

/// Marks `answers[i]` against `questions[i]`; a missing or blank answer is skipped.
pub fn mark_all(questions: &[Question], answers: &[String]) -> Vec<MarkedAnswer> {
    questions
        .iter()
        .enumerate()
        .map(|(i, q)| {
            let given = answers.get(i).map_or("", |a| a.trim()).to_string();
            if given.is_empty() {
                return MarkedAnswer {
                    given,
                    parsed: None,
                    verdict: "skipped",
                    misconception: None,
                    feedback: "Not answered.".to_string(),
                };
            }
            match q.check(&given) {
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
        })
        .collect()
}

/// One object of the `--mark --json` contract: these eight fields, in this order.
#[derive(Serialize)]
pub struct MarkJson<'a> {
    index: usize,
    topic: Topic,
    given: &'a str,
    parsed: Option<&'a str>,
    verdict: &'a str,
    misconception: Option<Misconception>,
    feedback: &'a str,
    expected: &'a Answer,
}

/// The objects of the `--mark --json` document: one per question, in order.
pub fn mark_docs<'a>(questions: &'a [Question], marks: &'a [MarkedAnswer]) -> Vec<MarkJson<'a>> {
    questions
        .iter()
        .zip(marks)
        .enumerate()
        .map(|(index, (q, m))| MarkJson {
            index,
            topic: q.topic,
            given: &m.given,
            parsed: m.parsed.as_deref(),
            verdict: m.verdict,
            misconception: m.misconception,
            feedback: &m.feedback,
            expected: &q.answer,
        })
        .collect()
}

/// The `--mark --json` document: one object per question, in order.
pub fn marks_json(questions: &[Question], marks: &[MarkedAnswer]) -> String {
    serde_json::to_string(&mark_docs(questions, marks)).unwrap_or_else(|_| "[]".to_string())
}

/// Width and alphabet of a plain-text output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TextLayout {
    pub width: usize,
    pub ascii: bool,
}

/// `text` typeset as the lessons are (one minus sign), in ASCII if asked for, wrapped to
/// the width, every line indented by `indent` spaces.
pub(super) fn indented(out: &mut String, text: &str, indent: usize, layout: TextLayout) {
    as_typed(out, &crate::text::typeset(text), indent, layout);
}

/// One line of a table, as it is (wrapping would close up its columns), in ASCII if
/// asked for, indented by `indent` spaces; a line wider than the layout is wrapped all
/// the same, so nothing runs past the width.
pub(super) fn table_line(out: &mut String, text: &str, indent: usize, layout: TextLayout) {
    let text = ascii_if(text, layout);
    if indent + crate::text::width(&text) > layout.width {
        as_typed(out, &text, indent, layout);
        return;
    }
    out.push_str(&" ".repeat(indent));
    out.push_str(&text);
    out.push('\n');
}

/// `text` in ASCII if the layout asks for it.
pub(super) fn ascii_if(text: &str, layout: TextLayout) -> String {
    if layout.ascii {
        crate::text::to_ascii(text)
    } else {
        text.to_string()
    }
}

/// [`indented`] without typesetting: what a student typed, as they typed it.
pub(super) fn as_typed(out: &mut String, text: &str, indent: usize, layout: TextLayout) {
    let width = layout.width;
    let pad = " ".repeat(indent);
    let text = if layout.ascii {
        crate::text::to_ascii(text)
    } else {
        text.to_string()
    };
    for paragraph in text.split('\n') {
        for line in crate::text::wrap(paragraph, width.saturating_sub(indent).max(10)) {
            out.push_str(&pad);
            out.push_str(&line);
            out.push('\n');
        }
    }
}

/// The mark sheet (headed with the student's name when one is given): each question's verdict, the answer given and as read, the feedback,
/// the expected answer where it was not right, and a total.
pub fn mark_sheet(
    seed: u64,
    questions: &[Question],
    marks: &[MarkedAnswer],
    file: &std::path::Path,
    student: Option<&str>,
    layout: TextLayout,
) -> String {
    let mut out = String::new();
    let whose = student.map(|s| format!(" for {s}")).unwrap_or_default();
    indented(
        &mut out,
        &format!(
            "Mark sheet{whose}: seed {seed}, {} question{}, answers from {}",
            questions.len(),
            if questions.len() == 1 { "" } else { "s" },
            file.display()
        ),
        0,
        layout,
    );
    out.push('\n');
    let count = |v: &str| marks.iter().filter(|m| m.verdict == v).count();
    for (i, (q, m)) in questions.iter().zip(marks).enumerate() {
        let named = m
            .misconception
            .map(|c| format!(" ({})", c.id()))
            .unwrap_or_default();
        indented(
            &mut out,
            &format!("{}. {}: {}{named}", i + 1, q.topic.label(), m.verdict),
            0,
            layout,
        );
        if !m.given.is_empty() {
            as_typed(&mut out, &format!("Given: {}", m.given), 4, layout);
        }
        if m.verdict != "skipped" {
            indented(&mut out, &m.feedback, 4, layout);
        }
        if m.verdict != Verdict::Right.id() {
            indented(
                &mut out,
                &format!("Expected: {}", q.answer_shown()),
                4,
                layout,
            );
        }
    }
    out.push('\n');
    indented(
        &mut out,
        &format!(
            "Total: {}/{} right, {} close, {} wrong, {} unreadable, {} skipped",
            count("right"),
            questions.len(),
            count("close"),
            count("wrong"),
            count("unreadable"),
            count("skipped")
        ),
        0,
        layout,
    );
    out
}

/// The worksheet: a heading with the seed, the questions numbered with the form of their
/// answers, then the answer key with each worked solution.
pub fn worksheet(seed: u64, questions: &[Question], layout: TextLayout) -> String {
    let mut out = String::new();
    let n = questions.len();
    indented(
        &mut out,
        &format!(
            "Exam practice: {n} question{}, seed {seed}",
            if n == 1 { "" } else { "s" }
        ),
        0,
        layout,
    );
    indented(
        &mut out,
        &format!("The same set: resonance practice --seed {seed} --count {n} --print"),
        0,
        layout,
    );
    out.push('\n');
    indented(&mut out, TOLERANCE_NOTE, 0, layout);
    for (i, q) in questions.iter().enumerate() {
        out.push('\n');
        indented(
            &mut out,
            &format!("Question {} ({})", i + 1, q.topic.label()),
            0,
            layout,
        );
        indented(&mut out, &q.prompt, 3, layout);
        indented(
            &mut out,
            &format!("Answer as {}.", q.topic.answer_form()),
            3,
            layout,
        );
    }
    out.push('\n');
    indented(&mut out, "Answer key", 0, layout);
    for (i, q) in questions.iter().enumerate() {
        out.push('\n');
        indented(
            &mut out,
            &format!("{}. {}", i + 1, q.answer_shown()),
            0,
            layout,
        );
        indented(&mut out, &q.solution, 3, layout);
    }
    out
}
