//! A class's progress in one table (`practice --report FILE...`): the students' progress
//! files (the ones `practice --where` names) read without changing them, a grid of
//! students × topics with each topic's mastery today, the topics weakest across the
//! class, and the misconceptions met most, with who met them.
//!
//! A student is named by the file's name without its extension, or — for a file called
//! `progress.json`, as every student's is — by its folder (passing over a folder named
//! `resonance`, the one the file sits in): `class/ann.json` and
//! `class/ann/resonance/progress.json` are both ann.

use super::table::{self, ascii_if, pad, pad_left};
use crate::practice::command::layout::{TextLayout, as_typed, indented};
use crate::practice::question::{Misconception, Topic};
use crate::practice::records::progress;
use crate::practice::records::schedule::{self, Standing};
use chrono::{DateTime, Utc};
use serde::Serialize;
use std::path::{Path, PathBuf};

/// Mastery under this is "weak" (see [`schedule::level`]).
pub const WEAK: u8 = 25;

/// How many of the weakest topics the text lists.
pub const WEAKEST_SHOWN: usize = 5;

/// One student's progress.
#[derive(Debug, Clone, PartialEq)]
pub struct StudentProgress {
    pub name: String,
    pub file: PathBuf,
    /// Every topic of [`Topic::ALL`], in order.
    pub standings: Vec<Standing>,
    /// Each misconception met, by id, most often first.
    pub misconceptions: Vec<(String, u32)>,
}

/// A file left out of the report, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct Skipped {
    pub file: PathBuf,
    pub reason: String,
}

/// One topic across the class.
#[derive(Debug, Clone, PartialEq)]
pub struct TopicAcross {
    pub topic: Topic,
    /// The mean mastery of the students who tried it; None if none did.
    pub mastery: Option<f64>,
    /// How many students tried it.
    pub tried: usize,
    /// The students who tried it and stand below [`WEAK`].
    pub weak: Vec<String>,
}

/// A misconception met across the class.
#[derive(Debug, Clone, PartialEq)]
pub struct MetAcross {
    pub id: String,
    pub count: u32,
    pub students: Vec<String>,
}

/// The report.
#[derive(Debug, Clone, PartialEq)]
pub struct Report {
    pub at: DateTime<Utc>,
    pub students: Vec<StudentProgress>,
    pub skipped: Vec<Skipped>,
    /// Weakest first; topics nobody tried last, in course order.
    pub topics: Vec<TopicAcross>,
    /// Most often first (on a tie, by id).
    pub misconceptions: Vec<MetAcross>,
}

/// The name a progress file gives its student.
pub fn student_name(file: &Path) -> String {
    let stem = file
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    if stem != "progress" && !stem.is_empty() {
        return stem;
    }
    let mut folder = file.parent();
    if folder
        .and_then(Path::file_name)
        .is_some_and(|n| n == "resonance")
    {
        folder = folder.and_then(Path::parent);
    }
    folder
        .and_then(Path::file_name)
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| file.display().to_string())
}

/// Reads every file (read-only: nothing is locked, written or moved) and builds the
/// report at `at`; a file that cannot be read, or is of a newer format, is skipped with
/// the reason.
pub fn read(files: &[PathBuf], at: DateTime<Utc>) -> Report {
    let mut students = Vec::new();
    let mut skipped = Vec::new();
    for (file, name) in files.iter().zip(table::distinct_names(files, student_name)) {
        match progress::read_only(file) {
            Ok(store) => students.push(StudentProgress {
                name,
                file: file.clone(),
                standings: store.standings(at),
                misconceptions: store.misconceptions_met(),
            }),
            Err(reason) => skipped.push(Skipped {
                file: file.clone(),
                reason,
            }),
        }
    }
    build(at, students, skipped)
}

/// The report of `students` at `at`.
pub fn build(at: DateTime<Utc>, students: Vec<StudentProgress>, skipped: Vec<Skipped>) -> Report {
    let mut topics: Vec<TopicAcross> = Topic::ALL
        .iter()
        .map(|&topic| {
            let tried: Vec<(&str, u8)> = students
                .iter()
                .filter_map(|s| {
                    s.standings
                        .iter()
                        .find(|st| st.topic == topic && st.tried)
                        .map(|st| (s.name.as_str(), st.mastery))
                })
                .collect();
            let mastery = (!tried.is_empty()).then(|| {
                tried.iter().map(|(_, m)| f64::from(*m)).sum::<f64>() / tried.len() as f64
            });
            TopicAcross {
                topic,
                mastery,
                tried: tried.len(),
                weak: tried
                    .iter()
                    .filter(|(_, m)| *m < WEAK)
                    .map(|(n, _)| n.to_string())
                    .collect(),
            }
        })
        .collect();
    // Stable: course order on a tie, and untried topics after every tried one.
    topics.sort_by(|a, b| match (a.mastery, b.mastery) {
        (Some(x), Some(y)) => x.partial_cmp(&y).unwrap_or(std::cmp::Ordering::Equal),
        (Some(_), None) => std::cmp::Ordering::Less,
        (None, Some(_)) => std::cmp::Ordering::Greater,
        (None, None) => std::cmp::Ordering::Equal,
    });
    let mut misconceptions: Vec<MetAcross> = Vec::new();
    for s in &students {
        for (id, n) in &s.misconceptions {
            match misconceptions.iter_mut().find(|m| &m.id == id) {
                Some(m) => {
                    m.count = m.count.saturating_add(*n);
                    m.students.push(s.name.clone());
                }
                None => misconceptions.push(MetAcross {
                    id: id.clone(),
                    count: *n,
                    students: vec![s.name.clone()],
                }),
            }
        }
    }
    misconceptions.sort_by(|a, b| b.count.cmp(&a.count).then_with(|| a.id.cmp(&b.id)));
    Report {
        at,
        students,
        skipped,
        topics,
        misconceptions,
    }
}

/// A misconception's lesson, from its id: none for a slip any topic can show (`sign`,
/// `squared`), or for one this version does not know (met in a newer tutor's
/// checkpoint).
fn lesson_of(id: &str) -> String {
    match Misconception::from_id(id) {
        Some(Misconception::Sign | Misconception::Squared) | None => String::new(),
        Some(m) => format!(" (see {})", m.lesson()),
    }
}

/// The report as text: the grid (in as many blocks of topic columns as the width
/// needs), the weakest topics, the misconceptions met most.
pub fn text(r: &Report, layout: TextLayout) -> String {
    let mut out = String::new();
    let line = |out: &mut String, text: &str, indent: usize| indented(out, text, indent, layout);
    let n = r.students.len();
    line(
        &mut out,
        &format!(
            "Class progress on {}: {n} student{}{}",
            r.at.format("%Y-%m-%d %H:%M UTC"),
            if n == 1 { "" } else { "s" },
            match r.skipped.len() {
                0 => String::new(),
                1 => ", 1 file skipped".to_string(),
                k => format!(", {k} files skipped"),
            }
        ),
        0,
    );
    for s in &r.skipped {
        line(
            &mut out,
            &crate::text::sanitize(&format!("Skipped: {}: {}", s.file.display(), s.reason)),
            2,
        );
    }
    out.push('\n');
    line(
        &mut out,
        "Mastery today, 0-100 (under 25 weak, under 50 shaky, under 75 good, then strong); - not tried. Topics by number:",
        0,
    );
    let key: Vec<String> = Topic::ALL
        .iter()
        .enumerate()
        .map(|(i, t)| format!("{} {}", i + 1, t.label()))
        .collect();
    line(&mut out, &key.join(", "), 2);
    out.push('\n');
    grid(&mut out, r, layout);
    out.push('\n');
    let tried: Vec<&TopicAcross> = r.topics.iter().filter(|t| t.mastery.is_some()).collect();
    if tried.is_empty() {
        line(&mut out, "Weakest topics: no topic has been tried yet", 0);
    } else {
        line(
            &mut out,
            "Weakest topics across the class (mean mastery of those who tried them)",
            0,
        );
        let label = |t: Topic| ascii_if(t.label(), layout);
        let label_w = tried
            .iter()
            .take(WEAKEST_SHOWN)
            .map(|t| crate::text::width(&label(t.topic)))
            .max()
            .unwrap_or(0);
        for t in tried.iter().take(WEAKEST_SHOWN) {
            table::line(
                &mut out,
                &format!(
                    "{}  {:>3}  tried by {} of {n}",
                    pad(&label(t.topic), label_w),
                    t.mastery.map_or(0, |m| m.round() as i64),
                    t.tried
                ),
                2,
                layout,
            );
            if !t.weak.is_empty() {
                as_typed(&mut out, &format!("weak: {}", t.weak.join(", ")), 4, layout);
            }
        }
    }
    let untried: Vec<&str> = r
        .topics
        .iter()
        .filter(|t| t.mastery.is_none())
        .map(|t| t.topic.label())
        .collect();
    if !untried.is_empty() && n > 0 {
        line(
            &mut out,
            &format!("Not tried by anyone: {}", untried.join(", ")),
            2,
        );
    }
    out.push('\n');
    if r.misconceptions.is_empty() {
        line(&mut out, "Misconceptions met: none", 0);
    } else {
        line(&mut out, "Misconceptions met most", 0);
        for m in &r.misconceptions {
            line(
                &mut out,
                &format!(
                    "{}: {} time{}, by {}{}",
                    m.id,
                    m.count,
                    if m.count == 1 { "" } else { "s" },
                    m.students.join(", "),
                    lesson_of(&m.id)
                ),
                2,
            );
        }
    }
    layout.finish(&out)
}

/// The grid, split into blocks of topic columns that fit the width, each block with the
/// students' names down its left.
fn grid(out: &mut String, r: &Report, layout: TextLayout) {
    const CELL: usize = 4;
    let name_w = r
        .students
        .iter()
        .map(|s| crate::text::width(&s.name))
        .chain([7])
        .max()
        .unwrap_or(7);
    let per_block = (layout.width.saturating_sub(name_w) / CELL).max(1);
    let columns: Vec<usize> = (0..Topic::ALL.len()).collect();
    for (b, block) in columns.chunks(per_block).enumerate() {
        if b > 0 {
            out.push('\n');
        }
        let mut head = pad("student", name_w);
        for &c in block {
            head.push_str(&pad_left(&(c + 1).to_string(), CELL));
        }
        out.push_str(&head);
        out.push('\n');
        for s in &r.students {
            let name = if layout.ascii {
                crate::text::to_ascii(&s.name)
            } else {
                s.name.clone()
            };
            let mut row = pad(&name, name_w);
            for &c in block {
                let cell = s
                    .standings
                    .get(c)
                    .filter(|st| st.tried)
                    .map_or_else(|| "-".to_string(), |st| st.mastery.to_string());
                row.push_str(&pad_left(&cell, CELL));
            }
            out.push_str(&row);
            out.push('\n');
        }
    }
}

#[derive(Serialize)]
struct TopicJson {
    topic: Topic,
    attempts: u32,
    right_first_time: u32,
    mastery: u8,
    level: &'static str,
}

/// The `--json` document: `{"students": [{"name", "file", "topics": [{"topic",
/// "attempts", "right_first_time", "mastery", "level"}], "misconceptions": [{"id",
/// "count"}]}], "summary": {"topics": [{"topic", "mastery", "tried", "weak"}],
/// "misconceptions": [{"id", "count", "students"}]}}`, the summary's topics weakest first.
pub fn json(r: &Report) -> String {
    #[derive(Serialize)]
    struct Count<'a> {
        id: &'a str,
        count: u32,
    }
    #[derive(Serialize)]
    struct StudentJson<'a> {
        name: &'a str,
        file: String,
        topics: Vec<TopicJson>,
        misconceptions: Vec<Count<'a>>,
    }
    #[derive(Serialize)]
    struct AcrossJson<'a> {
        topic: Topic,
        mastery: Option<f64>,
        tried: usize,
        weak: &'a [String],
    }
    #[derive(Serialize)]
    struct MetJson<'a> {
        id: &'a str,
        count: u32,
        students: &'a [String],
    }
    #[derive(Serialize)]
    struct Summary<'a> {
        topics: Vec<AcrossJson<'a>>,
        misconceptions: Vec<MetJson<'a>>,
    }
    #[derive(Serialize)]
    struct Doc<'a> {
        students: Vec<StudentJson<'a>>,
        summary: Summary<'a>,
    }
    let doc = Doc {
        students: r
            .students
            .iter()
            .map(|s| StudentJson {
                name: &s.name,
                file: crate::text::sanitize(&s.file.display().to_string()),
                topics: s.standings.iter().map(topic_json).collect(),
                misconceptions: s
                    .misconceptions
                    .iter()
                    .map(|(id, count)| Count { id, count: *count })
                    .collect(),
            })
            .collect(),
        summary: Summary {
            topics: r
                .topics
                .iter()
                .map(|t| AcrossJson {
                    topic: t.topic,
                    // The mean, to a tenth.
                    mastery: t.mastery.map(|m| (m * 10.0).round() / 10.0),
                    tried: t.tried,
                    weak: &t.weak,
                })
                .collect(),
            misconceptions: r
                .misconceptions
                .iter()
                .map(|m| MetJson {
                    id: &m.id,
                    count: m.count,
                    students: &m.students,
                })
                .collect(),
        },
    };
    serde_json::to_string(&doc).unwrap_or_else(|_| "{}".to_string())
}

fn topic_json(s: &Standing) -> TopicJson {
    TopicJson {
        topic: s.topic,
        attempts: s.attempts,
        right_first_time: s.right_first_time,
        mastery: s.mastery,
        level: s.level(),
    }
}

/// The `--csv` table: one row per student × topic, with the header
/// `student,topic,attempts,right_first_time,mastery,level`.
pub fn csv(r: &Report) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    // Writing to memory cannot fail; were it to, the rows written so far are returned.
    let _ = w.write_record([
        "student",
        "topic",
        "attempts",
        "right_first_time",
        "mastery",
        "level",
    ]);
    for s in &r.students {
        for st in &s.standings {
            let _ = w.write_record([
                s.name.as_str(),
                st.topic.id(),
                &st.attempts.to_string(),
                &st.right_first_time.to_string(),
                &st.mastery.to_string(),
                schedule::level(st.mastery, st.tried),
            ]);
        }
    }
    let bytes = w.into_inner().unwrap_or_default();
    String::from_utf8(bytes).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::student_name;
    use std::path::Path;

    #[test]
    fn a_student_is_named_by_the_file_or_its_folder() {
        assert_eq!(student_name(Path::new("class/ann.json")), "ann");
        assert_eq!(student_name(Path::new("class/bob/progress.json")), "bob");
        assert_eq!(
            student_name(Path::new("class/cara/resonance/progress.json")),
            "cara"
        );
    }
}
