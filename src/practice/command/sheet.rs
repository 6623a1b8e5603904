//! `--print`: the question set as a worksheet, numbered, a question in parts as on a
//! paper with [marks] after each part, then the answer key: each single question's
//! answer and worked solution, and each question in parts as its mark scheme.

use super::layout::{TextLayout, hanging, indented};
use crate::practice::question::TOLERANCE_NOTE;
use crate::practice::structured::{Item, StructuredQuestion};

/// `[1 mark]`, `[12 marks]`.
fn marks_text(n: u32) -> String {
    format!("[{n} mark{}]", if n == 1 { "" } else { "s" })
}

/// The worksheet: a heading with the seed, the questions numbered with the form of their
/// answers, then the answer key.
pub fn worksheet(seed: u64, items: &[Item], layout: TextLayout) -> String {
    let mut out = String::new();
    let n = items.len();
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
    if items.iter().any(|i| matches!(i, Item::Structured(_))) {
        indented(
            &mut out,
            "To have answers marked (--mark FILE), put each on its own line: line i answers question i, and a line labelled 3a), 3(a) or 3a: answers part (a) of question 3.",
            0,
            layout,
        );
    }
    for (i, item) in items.iter().enumerate() {
        out.push('\n');
        match item {
            Item::Single(q) => {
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
            Item::Structured(s) => paper(&mut out, i, s, layout),
        }
    }
    out.push('\n');
    indented(&mut out, "Answer key", 0, layout);
    for (i, item) in items.iter().enumerate() {
        out.push('\n');
        match item {
            Item::Single(q) => {
                indented(
                    &mut out,
                    &format!("{}. {}", i + 1, q.answer_shown()),
                    0,
                    layout,
                );
                indented(&mut out, &q.solution, 3, layout);
            }
            Item::Structured(s) => scheme(&mut out, i, s, layout),
        }
    }
    out
}

/// A question in parts as a paper sets it.
fn paper(out: &mut String, i: usize, s: &StructuredQuestion, layout: TextLayout) {
    indented(
        out,
        &format!(
            "Question {} ({}) {}",
            i + 1,
            s.topic.label(),
            marks_text(s.marks())
        ),
        0,
        layout,
    );
    indented(out, &s.stem, 3, layout);
    for p in &s.parts {
        hanging(
            out,
            &format!("({})", p.label),
            &format!("{} [{}]\nAnswer as {}.", p.prompt, p.marks(), p.form),
            3,
            7,
            layout,
        );
    }
}

/// A question in parts' answer key: its mark scheme, each part's answer and its marks
/// with their codes and what earns them.
fn scheme(out: &mut String, i: usize, s: &StructuredQuestion, layout: TextLayout) {
    indented(
        out,
        &format!("{}. Mark scheme {}", i + 1, marks_text(s.marks())),
        0,
        layout,
    );
    for p in &s.parts {
        hanging(
            out,
            &format!("({})", p.label),
            &format!("{} [{}]", p.key, p.marks()),
            3,
            7,
            layout,
        );
        for m in &p.scheme {
            hanging(out, &m.code(), &m.earned_by, 7, 12, layout);
        }
    }
    indented(
        out,
        "M: method; A: accuracy, needs its M; B: independent; dM: needs the M before it; ft: earned on the student's own earlier answer.",
        3,
        layout,
    );
}
