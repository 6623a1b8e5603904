//! A class's answer files marked in one run (`practice --mark FILE...`): each student's
//! mark sheet, then the class summary Moodle's quiz reports give — each question's
//! facility (the share of its marks earned) and discrimination, each topic's facility,
//! each student's total — and on top the misconceptions met, with who met them.
//!
//! Every figure is counted from one list of rows, one per student × question (× part
//! for a question in parts), each with the marks awarded and available — a single
//! question is worth 2 (M1 A1 right, M1 A0 close), a question in parts its scheme's —
//! so a total is in marks and a facility is the share of the marks earned. The `--csv`
//! form is those rows.

use super::table::{self, ascii_if, pad, pad_left};
use crate::practice::command::layout::{TextLayout, indented};
use crate::practice::command::mark::{self, ItemMark};
use crate::practice::question::{Misconception, Topic};
use crate::practice::structured::{Item, SINGLE_MARKS};
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One student's answers, marked.
#[derive(Debug, Clone, PartialEq)]
pub struct Student {
    /// The answer file's name without its extension (the path, where two share a name).
    pub name: String,
    pub file: PathBuf,
    pub marks: Vec<ItemMark>,
}

/// An answer file that could not be marked, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct Unread {
    pub file: PathBuf,
    pub reason: String,
}

/// The class: the students marked and the files that could not be.
#[derive(Debug, Clone, PartialEq)]
pub struct Class {
    pub seed: u64,
    pub students: Vec<Student>,
    pub unread: Vec<Unread>,
}

/// One mark: a student's answer to a question (or to one part of it).
#[derive(Debug, Clone, PartialEq)]
pub struct Row<'a> {
    pub student: &'a str,
    /// The question's index, from 0.
    pub question: usize,
    /// The part's label, for a question in parts.
    pub part: Option<String>,
    pub topic: Topic,
    /// `right`, `close`, `wrong`, `unreadable` or `skipped`.
    pub verdict: &'a str,
    pub awarded: u32,
    pub marks: u32,
    pub misconception: Option<Misconception>,
}

/// The name a file gives its student: its name without the extension; `-` is `stdin`.
pub fn student_name(file: &Path) -> String {
    if file.as_os_str() == "-" {
        return "stdin".to_string();
    }
    file.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| file.display().to_string())
}

/// Reads and marks every file against `items`; a file that cannot be read is kept in
/// [`Class::unread`] with the reason, and the others are still marked.
pub fn mark(seed: u64, items: &[Item], files: &[PathBuf]) -> Class {
    let mut class = Class {
        seed,
        students: Vec::new(),
        unread: Vec::new(),
    };
    for (file, name) in files.iter().zip(table::distinct_names(files, student_name)) {
        match mark::read_answers(file, items) {
            Ok(answers) => class.students.push(Student {
                name,
                file: file.clone(),
                marks: mark::mark_items(items, &answers),
            }),
            Err(reason) => class.unread.push(Unread {
                file: file.clone(),
                reason,
            }),
        }
    }
    class
}

/// A student's rows: one per single question, one per part of a question in parts.
pub fn rows<'a>(student: &'a Student, items: &[Item]) -> Vec<Row<'a>> {
    let mut out = Vec::new();
    for (i, (item, m)) in items.iter().zip(&student.marks).enumerate() {
        match m {
            ItemMark::Single(m) => out.push(Row {
                student: &student.name,
                question: i,
                part: None,
                topic: item.topic(),
                verdict: m.verdict,
                awarded: m.marks(),
                marks: SINGLE_MARKS,
                misconception: m.misconception,
            }),
            ItemMark::Structured(s) => out.extend(s.parts.iter().map(|p| Row {
                student: &student.name,
                question: i,
                part: Some(p.label.to_string()),
                topic: item.topic(),
                verdict: p.verdict.id(),
                awarded: p.awarded,
                marks: p.marks,
                misconception: p.misconception,
            })),
        }
    }
    out
}

impl Class {
    /// Every row of every student, in class order.
    pub fn rows<'a>(&'a self, items: &[Item]) -> Vec<Row<'a>> {
        self.students.iter().flat_map(|s| rows(s, items)).collect()
    }
}

/// One question's figures across the class.
#[derive(Debug, Clone, PartialEq)]
pub struct QuestionFigures {
    pub index: usize,
    pub topic: Topic,
    pub awarded: u32,
    pub marks: u32,
    /// The share of the marks earned; None with no student marked.
    pub facility: Option<f64>,
    /// How well the question tells stronger students from weaker ones: the correlation
    /// of its score with the score on the rest of the paper, as Moodle's discrimination
    /// index (−1 to 1); None with fewer than three students or no spread.
    pub discrimination: Option<f64>,
}

/// One topic's figures across the class.
#[derive(Debug, Clone, PartialEq)]
pub struct TopicFigures {
    pub topic: Topic,
    pub questions: usize,
    pub awarded: u32,
    pub marks: u32,
    pub facility: Option<f64>,
}

/// A misconception met in the class: how often, by whom (in class order) and in which
/// questions (their indexes, in order).
#[derive(Debug, Clone, PartialEq)]
pub struct Met {
    pub misconception: Misconception,
    pub count: u32,
    pub students: Vec<String>,
    pub questions: Vec<usize>,
}

/// One student's total.
#[derive(Debug, Clone, PartialEq)]
pub struct Total {
    pub name: String,
    pub awarded: u32,
    pub marks: u32,
}

/// The class summary.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    /// In question order.
    pub questions: Vec<QuestionFigures>,
    /// Weakest first (on a tie, in the order the paper first asks them).
    pub topics: Vec<TopicFigures>,
    pub totals: Vec<Total>,
    /// Most common first (on a tie, by id).
    pub misconceptions: Vec<Met>,
}

fn share(awarded: u32, marks: u32) -> Option<f64> {
    (marks > 0).then(|| f64::from(awarded) / f64::from(marks))
}

/// The correlation of `x` with `y`; None with fewer than three pairs or no spread.
fn correlation(x: &[f64], y: &[f64]) -> Option<f64> {
    let n = x.len();
    if n < 3 || y.len() != n {
        return None;
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / n as f64;
    let (mx, my) = (mean(x), mean(y));
    let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
    for (a, b) in x.iter().zip(y) {
        sxy += (a - mx) * (b - my);
        sxx += (a - mx) * (a - mx);
        syy += (b - my) * (b - my);
    }
    let d = (sxx * syy).sqrt();
    (d > 1e-12).then(|| sxy / d)
}

/// The summary of `rows` for `students` (by name, in class order).
pub fn summary(items: &[Item], students: &[&str], rows: &[Row]) -> Summary {
    // Each student's marks on each question.
    let mut per: BTreeMap<(&str, usize), (u32, u32)> = BTreeMap::new();
    for r in rows {
        let e = per.entry((r.student, r.question)).or_default();
        e.0 += r.awarded;
        e.1 += r.marks;
    }
    let totals: Vec<Total> = students
        .iter()
        .map(|&name| {
            let (a, m) = rows
                .iter()
                .filter(|r| r.student == name)
                .fold((0, 0), |(a, m), r| (a + r.awarded, m + r.marks));
            Total {
                name: name.to_string(),
                awarded: a,
                marks: m,
            }
        })
        .collect();
    let question_figures: Vec<QuestionFigures> = items
        .iter()
        .enumerate()
        .map(|(i, q)| {
            let (awarded, marks) = rows
                .iter()
                .filter(|r| r.question == i)
                .fold((0, 0), |(a, m), r| (a + r.awarded, m + r.marks));
            let (mut score, mut rest) = (Vec::new(), Vec::new());
            for t in &totals {
                let (a, m) = per.get(&(t.name.as_str(), i)).copied().unwrap_or((0, 0));
                if m > 0 {
                    score.push(f64::from(a) / f64::from(m));
                    rest.push(f64::from(t.awarded - a));
                }
            }
            QuestionFigures {
                index: i,
                topic: q.topic(),
                awarded,
                marks,
                facility: share(awarded, marks),
                discrimination: correlation(&score, &rest),
            }
        })
        .collect();
    let mut topics: Vec<TopicFigures> = Vec::new();
    for qf in &question_figures {
        match topics.iter_mut().find(|t| t.topic == qf.topic) {
            Some(t) => {
                t.questions += 1;
                t.awarded += qf.awarded;
                t.marks += qf.marks;
            }
            None => topics.push(TopicFigures {
                topic: qf.topic,
                questions: 1,
                awarded: qf.awarded,
                marks: qf.marks,
                facility: None,
            }),
        }
    }
    for t in &mut topics {
        t.facility = share(t.awarded, t.marks);
    }
    // A stable sort keeps the paper's order on a tie.
    topics.sort_by(|a, b| {
        a.facility
            .unwrap_or(0.0)
            .partial_cmp(&b.facility.unwrap_or(0.0))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    let mut met: Vec<Met> = Vec::new();
    for &name in students {
        for r in rows.iter().filter(|r| r.student == name) {
            let Some(m) = r.misconception else { continue };
            match met.iter_mut().find(|x| x.misconception == m) {
                Some(x) => {
                    x.count += 1;
                    if !x.students.iter().any(|s| s == name) {
                        x.students.push(name.to_string());
                    }
                    if !x.questions.contains(&r.question) {
                        x.questions.push(r.question);
                    }
                }
                None => met.push(Met {
                    misconception: m,
                    count: 1,
                    students: vec![name.to_string()],
                    questions: vec![r.question],
                }),
            }
        }
    }
    for m in &mut met {
        m.questions.sort_unstable();
    }
    met.sort_by(|a, b| {
        b.count
            .cmp(&a.count)
            .then_with(|| a.misconception.id().cmp(b.misconception.id()))
    });
    Summary {
        questions: question_figures,
        topics,
        totals,
        misconceptions: met,
    }
}

impl Class {
    pub fn summary(&self, items: &[Item]) -> Summary {
        let names: Vec<&str> = self.students.iter().map(|s| s.name.as_str()).collect();
        summary(items, &names, &self.rows(items))
    }
}

/// A share as a percentage: `63%`; `-` with nothing to share.
fn percent(x: Option<f64>) -> String {
    x.map_or_else(|| "-".to_string(), |x| format!("{:.0}%", 100.0 * x))
}

/// The text: each student's mark sheet under their name, then the class summary.
pub fn text(class: &Class, items: &[Item], layout: TextLayout) -> String {
    let mut out = String::new();
    for s in &class.students {
        indented(&mut out, &format!("Student: {}", s.name), 0, layout);
        out.push_str(&mark::mark_sheet(
            class.seed, items, &s.marks, &s.file, layout,
        ));
        out.push('\n');
    }
    out.push_str(&summary_text(class, items, layout));
    layout.finish(&out)
}

/// The class summary as text.
pub fn summary_text(class: &Class, items: &[Item], layout: TextLayout) -> String {
    let sum = class.summary(items);
    let rows = class.rows(items);
    let mut out = String::new();
    let n = class.students.len();
    let line = |out: &mut String, text: &str, indent: usize| indented(out, text, indent, layout);
    let unread = match class.unread.len() {
        0 => String::new(),
        1 => ", 1 file not read".to_string(),
        k => format!(", {k} files not read"),
    };
    line(
        &mut out,
        &format!(
            "Class summary: seed {}, {} question{}, {n} student{} marked{unread}",
            class.seed,
            items.len(),
            if items.len() == 1 { "" } else { "s" },
            if n == 1 { "" } else { "s" },
        ),
        0,
    );
    for u in &class.unread {
        line(
            &mut out,
            &crate::text::sanitize(&format!("Not marked: {}: {}", u.file.display(), u.reason)),
            2,
        );
    }
    out.push('\n');
    line(
        &mut out,
        "Questions. Facility: the share of the marks earned (a single question is worth 2: M1 A1 right, M1 A0 close). Discrimination (discr., −1 to 1): how well the question tells the stronger students from the weaker, as Moodle's quiz statistics give it.",
        0,
    );
    let label = |t: Topic| ascii_if(t.label(), layout);
    let label_w = items
        .iter()
        .map(|q| crate::text::width(&label(q.topic())))
        .max()
        .unwrap_or(5)
        .max(5);
    let num_w = items.len().to_string().len().max(1);
    let marks_w = sum
        .questions
        .iter()
        .map(|q| format!("{}/{}", q.awarded, q.marks).len())
        .max()
        .unwrap_or(3)
        .max(5);
    table::line(
        &mut out,
        &format!(
            "{}  {}  {}  {}  discr.",
            pad("#", num_w),
            pad("topic", label_w),
            pad_left("facility", 8),
            pad_left("marks", marks_w)
        ),
        2,
        layout,
    );
    for qf in &sum.questions {
        let d = qf
            .discrimination
            .map_or_else(|| "-".to_string(), |d| format!("{d:+.2}").replace('-', "−"));
        table::line(
            &mut out,
            &format!(
                "{}  {}  {}  {}  {}",
                pad_left(&(qf.index + 1).to_string(), num_w),
                pad(&label(qf.topic), label_w),
                pad_left(&percent(qf.facility), 8),
                pad_left(&format!("{}/{}", qf.awarded, qf.marks), marks_w),
                pad_left(&d, 6)
            ),
            2,
            layout,
        );
        // A question in parts: each part's facility under it, as Moodle's statistics
        // give a Cloze question's sub-questions.
        let mut parts: Vec<(String, u32, u32)> = Vec::new();
        for r in rows.iter().filter(|r| r.question == qf.index) {
            let Some(label) = &r.part else { continue };
            match parts.iter_mut().find(|(l, _, _)| l == label) {
                Some(p) => {
                    p.1 += r.awarded;
                    p.2 += r.marks;
                }
                None => parts.push((label.clone(), r.awarded, r.marks)),
            }
        }
        for (label, awarded, marks) in parts {
            table::line(
                &mut out,
                &format!(
                    "{}  {}  {}  {}",
                    pad("", num_w),
                    pad(&format!("  ({label})"), label_w),
                    pad_left(&percent(share(awarded, marks)), 8),
                    pad_left(&format!("{awarded}/{marks}"), marks_w),
                ),
                2,
                layout,
            );
        }
    }
    out.push('\n');
    line(&mut out, "Topics, weakest first", 0);
    let topic_w = sum
        .topics
        .iter()
        .map(|t| crate::text::width(&label(t.topic)))
        .max()
        .unwrap_or(0);
    for t in &sum.topics {
        table::line(
            &mut out,
            &format!(
                "{}  {}  {}/{} marks in {} question{}",
                pad(&label(t.topic), topic_w),
                pad_left(&percent(t.facility), 4),
                t.awarded,
                t.marks,
                t.questions,
                if t.questions == 1 { "" } else { "s" }
            ),
            2,
            layout,
        );
    }
    out.push('\n');
    line(&mut out, "Totals", 0);
    let names: Vec<String> = sum
        .totals
        .iter()
        .map(|t| ascii_if(&t.name, layout))
        .collect();
    let name_w = names
        .iter()
        .map(|n| crate::text::width(n))
        .max()
        .unwrap_or(0);
    let total_w = sum
        .totals
        .iter()
        .map(|t| format!("{}/{}", t.awarded, t.marks).len())
        .max()
        .unwrap_or(0);
    for (t, name) in sum.totals.iter().zip(&names) {
        table::line(
            &mut out,
            &format!(
                "{}  {}  {}",
                pad(name, name_w),
                pad_left(&format!("{}/{}", t.awarded, t.marks), total_w),
                pad_left(&percent(share(t.awarded, t.marks)), 4)
            ),
            2,
            layout,
        );
    }
    if !sum.totals.is_empty() {
        let (a, m) = sum
            .totals
            .iter()
            .fold((0, 0), |(a, m), t| (a + t.awarded, m + t.marks));
        let per_student = f64::from(a) / sum.totals.len() as f64;
        let out_of = f64::from(m) / sum.totals.len() as f64;
        line(
            &mut out,
            &format!(
                "Class average: {}/{} ({})",
                crate::format::sig(per_student, 3),
                crate::format::sig(out_of, 3),
                percent(share(a, m))
            ),
            2,
        );
    }
    out.push('\n');
    if sum.misconceptions.is_empty() {
        line(&mut out, "Misconceptions met: none", 0);
    } else {
        line(&mut out, "Misconceptions met, most common first", 0);
        for m in &sum.misconceptions {
            let numbers: Vec<String> = m.questions.iter().map(|i| (i + 1).to_string()).collect();
            // A slip any topic can show has no one lesson; the others name theirs.
            let lesson = match m.misconception {
                Misconception::Sign | Misconception::Squared => String::new(),
                other => format!("; see {}", other.lesson()),
            };
            line(
                &mut out,
                &format!(
                    "{}: {} time{}, by {} (question{} {}{lesson})",
                    m.misconception.id(),
                    m.count,
                    if m.count == 1 { "" } else { "s" },
                    m.students.join(", "),
                    if numbers.len() == 1 { "" } else { "s" },
                    numbers.join(", "),
                ),
                2,
            );
        }
    }
    out
}

/// The `--json` document; each student's `questions` as `--mark FILE --json` gives them.
pub fn json(class: &Class, items: &[Item]) -> String {
    #[derive(Serialize)]
    struct StudentJson<'a> {
        name: &'a str,
        questions: serde_json::Value,
        awarded: u32,
        marks: u32,
    }
    #[derive(Serialize)]
    struct QuestionJson {
        index: usize,
        topic: Topic,
        facility: Option<f64>,
    }
    #[derive(Serialize)]
    struct TopicJson {
        topic: Topic,
        facility: Option<f64>,
    }
    #[derive(Serialize)]
    struct MetJson<'a> {
        id: Misconception,
        count: u32,
        students: &'a [String],
    }
    #[derive(Serialize)]
    struct SummaryJson<'a> {
        questions: Vec<QuestionJson>,
        topics: Vec<TopicJson>,
        misconceptions: Vec<MetJson<'a>>,
    }
    #[derive(Serialize)]
    struct Doc<'a> {
        students: Vec<StudentJson<'a>>,
        summary: SummaryJson<'a>,
    }
    let sum = class.summary(items);
    let students = class
        .students
        .iter()
        .zip(&sum.totals)
        .map(|(s, t)| StudentJson {
            name: &s.name,
            // One document, so that the objects are exactly one file's.
            questions: serde_json::from_str(&mark::marks_json(items, &s.marks))
                .unwrap_or(serde_json::Value::Array(Vec::new())),
            awarded: t.awarded,
            marks: t.marks,
        })
        .collect();
    let doc = Doc {
        students,
        summary: SummaryJson {
            questions: sum
                .questions
                .iter()
                .map(|q| QuestionJson {
                    index: q.index,
                    topic: q.topic,
                    facility: q.facility,
                })
                .collect(),
            topics: sum
                .topics
                .iter()
                .map(|t| TopicJson {
                    topic: t.topic,
                    facility: t.facility,
                })
                .collect(),
            misconceptions: sum
                .misconceptions
                .iter()
                .map(|m| MetJson {
                    id: m.misconception,
                    count: m.count,
                    students: &m.students,
                })
                .collect(),
        },
    };
    serde_json::to_string(&doc).unwrap_or_else(|_| "{}".to_string())
}

/// The `--csv` table: a header, then one row per student × question (× part), the
/// question numbered from 1 as on the sheet.
pub fn csv(class: &Class, items: &[Item]) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    let header = [
        "student",
        "question",
        "part",
        "topic",
        "verdict",
        "awarded",
        "marks",
        "misconception",
    ];
    // Writing to memory cannot fail; were it to, the rows written so far are returned.
    let _ = w.write_record(header);
    for r in class.rows(items) {
        let _ = w.write_record([
            r.student,
            &(r.question + 1).to_string(),
            r.part.as_deref().unwrap_or(""),
            r.topic.id(),
            r.verdict,
            &r.awarded.to_string(),
            &r.marks.to_string(),
            r.misconception.map_or("", Misconception::id),
        ]);
    }
    let bytes = w.into_inner().unwrap_or_default();
    String::from_utf8(bytes).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::correlation;

    #[test]
    fn discrimination_is_the_correlation_with_the_rest_of_the_paper() {
        // The students who got it right did better on the rest: strongly positive.
        let score = [1.0, 1.0, 0.0, 0.0];
        let rest = [9.0, 8.0, 3.0, 2.0];
        let r = correlation(&score, &rest).unwrap_or(f64::NAN);
        // By hand: means 0.5 and 5.5; Σxy = 0.5·(3.5 + 2.5 + 2.5 + 3.5) = 6;
        // Σxx = 1; Σyy = 12.25 + 6.25 + 6.25 + 12.25 = 37; r = 6/√37.
        assert!((r - 6.0 / 37f64.sqrt()).abs() < 1e-12, "{r}");
        let reversed = correlation(&[0.0, 0.0, 1.0, 1.0], &rest).unwrap_or(f64::NAN);
        assert!((reversed + r).abs() < 1e-12);
        // Everyone right: no spread, no figure.
        assert_eq!(correlation(&[1.0; 4], &rest), None);
        assert_eq!(correlation(&[1.0, 0.0], &[3.0, 1.0]), None);
    }
}
