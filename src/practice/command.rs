//! `resonance practice`: the question set as JSON, a file of answers marked (`--mark`),
//! a printable worksheet (`--print`), the progress file's path, or the Practice screen.

use super::families::generate;
use super::marking::Verdict;
use super::question::{Drive, Misconception, Question, TOLERANCE_NOTE};
use super::records::progress::default_path;
use super::session::fresh_seed;
use super::{Answer, Topic};
use crate::model::Params;
use crate::text::values;
use crate::text::{MAX_TEXT_WIDTH, MIN_TEXT_WIDTH};
use clap::Args;
use serde::Serialize;
use std::io::{Read, Write};
use std::path::PathBuf;
use std::process::ExitCode;

/// Most questions `--count` accepts.
pub const MAX_COUNT: u64 = 10_000;

/// The flags of `resonance practice`. Each pair that cannot be combined — two things to
/// do (`--due` and `--mark`), or a flag the other would ignore (`--seed` with `--due`,
/// `--ascii` with `--json`) — is refused, naming both.
#[derive(Debug, Clone, Default, Args)]
pub struct PracticeArgs {
    /// Seed of the question set: the same seed gives the same questions [default: a fresh one, shown on screen]
    #[arg(long, value_name = "N", allow_hyphen_values = true,
          value_parser = values::whole("a seed", 0, u64::MAX),
          conflicts_with_all = ["where_", "due"])]
    pub seed: Option<u64>,
    /// How many questions --json, --print and --mark take
    #[arg(long, value_name = "K", default_value_t = 10, allow_hyphen_values = true,
          value_parser = values::whole("the count", 0, MAX_COUNT),
          conflicts_with_all = ["where_", "due", "exam", "minutes", "review"])]
    pub count: u64,
    /// Print the questions as one JSON array and exit, without the UI
    #[arg(long, conflicts_with_all = ["where_", "print", "exam", "minutes", "review", "no_save", "ascii", "width"])]
    pub json: bool,
    /// Print the path of the progress file and exit
    #[arg(long = "where", conflicts_with_all = ["seed", "count", "json", "no_save", "exam", "minutes", "review", "due", "mark", "print", "ascii", "width"])]
    pub where_: bool,
    /// Keep this session's progress in memory only
    #[arg(long, conflicts_with_all = ["where_", "json", "due", "mark", "print", "ascii", "width"])]
    pub no_save: bool,
    /// Open on a timed exam round of N questions (1-100) [default length: 5]
    #[arg(long, value_name = "N", allow_hyphen_values = true,
          value_parser = values::whole("the number of exam questions", 1, super::exam::MAX_QUESTIONS as u32),
          conflicts_with_all = ["json", "where_", "review", "due", "mark", "print", "count", "ascii", "width"])]
    pub exam: Option<u32>,
    /// Minutes of the exam round (1-600) [default: 15]; on its own it opens a round of 5
    #[arg(long, value_name = "M", allow_hyphen_values = true,
          value_parser = values::whole("an exam round's minutes", 1, super::exam::MAX_MINUTES),
          conflicts_with_all = ["json", "where_", "review", "due", "mark", "print", "count", "ascii", "width"])]
    pub minutes: Option<u64>,
    /// Open on review: the topics that are due, weakest first
    #[arg(long, conflicts_with_all = ["json", "where_", "due", "mark", "print", "exam", "minutes", "count", "ascii", "width"])]
    pub review: bool,
    /// Print each topic's attempts, right first time, mastery and next review, and exit (--json for JSON)
    #[arg(long, conflicts_with_all = ["where_", "mark", "print", "exam", "minutes", "review", "seed", "count", "no_save", "ascii", "width"])]
    pub due: bool,
    /// Mark the answers in FILE (line i answers question i, an empty line skips it; - reads stdin) and print a mark sheet, or with --json one object per question; no UI, nothing saved
    #[arg(long, value_name = "FILE", conflicts_with_all = ["where_", "due", "print", "exam", "minutes", "review", "no_save"])]
    pub mark: Option<PathBuf>,
    /// Print the questions as a worksheet, numbered, then an answer key with the worked solutions, as plain text
    #[arg(long, conflicts_with_all = ["where_", "json", "mark", "due", "exam", "minutes", "review", "no_save"])]
    pub print: bool,
    /// With --print or --mark: ASCII only, every byte printable ASCII
    #[arg(long, conflicts_with_all = ["where_", "json", "due", "exam", "minutes", "review", "no_save"])]
    pub ascii: bool,
    /// With --print or --mark: wrap to W columns [default: the terminal's width, or 80 when not a terminal]
    #[arg(long, value_name = "W",
          allow_hyphen_values = true,
          value_parser = values::whole("the width", MIN_TEXT_WIDTH, MAX_TEXT_WIDTH),
          conflicts_with_all = ["where_", "json", "due", "exam", "minutes", "review", "no_save"])]
    pub width: Option<u16>,
}

/// One question in the `--json` contract: these five fields, in this order.
#[derive(Serialize)]
struct QuestionJson<'a> {
    topic: Topic,
    prompt: &'a str,
    params: ParamsJson<'a>,
    answer: &'a Answer,
    tolerance: f64,
}

/// The seven parameters, and `drive` (`sin` or `constant`) when the force is not the
/// usual F0·cos(ωt).
#[derive(Serialize)]
struct ParamsJson<'a> {
    #[serde(flatten)]
    params: &'a Params,
    #[serde(skip_serializing_if = "Option::is_none")]
    drive: Option<&'static str>,
}

impl<'a> ParamsJson<'a> {
    fn of(q: &'a Question) -> ParamsJson<'a> {
        ParamsJson {
            params: &q.params,
            drive: (q.drive != Drive::Cos).then(|| q.drive.id()),
        }
    }
}

/// The `--json` document: a JSON array of the first `count` questions for `seed`.
pub fn json(seed: u64, count: usize) -> String {
    let questions = generate::questions(seed, count);
    json_of(&questions)
}

pub fn json_of(questions: &[Question]) -> String {
    let docs: Vec<QuestionJson> = questions
        .iter()
        .map(|q| QuestionJson {
            topic: q.topic,
            prompt: &q.prompt,
            params: ParamsJson::of(q),
            answer: &q.answer,
            tolerance: q.tolerance,
        })
        .collect();
    // Strings and finite numbers always serialise; an empty array is the safe fallback.
    serde_json::to_string(&docs).unwrap_or_else(|_| "[]".to_string())
}

/// What the Practice screen opens on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    Practice,
    Exam { questions: usize, minutes: u64 },
    Review,
}

/// `resonance practice`; `screen` opens the Practice screen with the seed, whether to
/// save and what to open on (the tutor's, handed down by the caller so practice never
/// reaches up to it).
pub fn run(
    args: &PracticeArgs,
    screen: impl FnOnce(u64, bool, Start) -> Result<ExitCode, String>,
) -> Result<ExitCode, String> {
    if args.where_ {
        return match default_path() {
            Some(path) => Ok(print(&format!(
                "{}\n",
                crate::text::sanitize(&path.display().to_string())
            ))),
            None => Err(
                "no data directory for the progress file: set XDG_DATA_HOME to an absolute path"
                    .to_string(),
            ),
        };
    }
    if args.due {
        let (store, warnings) = super::records::progress::ProgressStore::open_default(args.no_save);
        for w in warnings {
            let _ = writeln!(
                std::io::stderr(),
                "resonance: {}",
                crate::text::sanitize(&w)
            );
        }
        let now = chrono::Utc::now();
        let standings = store.standings(now);
        let text = if args.json {
            format!("{}\n", super::records::schedule::listing_json(&standings))
        } else {
            super::records::schedule::listing(&standings, now)
        };
        return Ok(print(&text));
    }
    let seed = args.seed.unwrap_or_else(fresh_seed);
    let text_output = args.print || args.mark.is_some();
    if !text_output && (args.ascii || args.width.is_some()) {
        let flag = if args.ascii { "--ascii" } else { "--width" };
        return Err(format!(
            "'{flag}' only applies to text: add --print for a worksheet or --mark FILE to mark answers"
        ));
    }
    let layout = TextLayout {
        width: crate::text::output_width(args.width),
        ascii: args.ascii,
    };
    if let Some(file) = &args.mark {
        let answers = read_answers(file, args.count)?;
        let questions = generate::questions(seed, args.count as usize);
        let marks = mark_all(&questions, &answers);
        let text = if args.json {
            format!("{}\n", marks_json(&questions, &marks))
        } else {
            layout.finish(&mark_sheet(seed, &questions, &marks, file, layout))
        };
        return Ok(print(&text));
    }
    if args.print {
        let questions = generate::questions(seed, args.count as usize);
        return Ok(print(&layout.finish(&worksheet(seed, &questions, layout))));
    }
    if args.json {
        return Ok(print(&format!("{}\n", json(seed, args.count as usize))));
    }
    let start = match (args.exam, args.minutes) {
        (None, None) if args.review => Start::Review,
        (None, None) => Start::Practice,
        (n, m) => Start::Exam {
            questions: n.map_or(super::exam::DEFAULT_QUESTIONS, |n| n as usize),
            minutes: m.unwrap_or(super::exam::DEFAULT_MINUTES),
        },
    };
    screen(seed, args.no_save, start)
}

impl TextLayout {
    /// The text as printed: no control characters but newlines.
    fn finish(&self, text: &str) -> String {
        text.chars()
            .filter(|&c| c == '\n' || !c.is_control())
            .collect()
    }
}

/// Largest answer file read.
const MAX_MARK_FILE: u64 = 16 * 1024 * 1024;

/// The lines of an answer file, one per question (fewer lines leave the rest skipped;
/// blank lines past the last question are ignored).
fn read_answers(file: &std::path::Path, count: u64) -> Result<Vec<String>, String> {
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
    /// The line as given (trimmed), its control characters shown as escapes.
    pub given: String,
    /// The answer as read, if it could be.
    pub parsed: Option<String>,
    /// `right`, `close`, `wrong`, `unreadable` or `skipped`.
    pub verdict: &'static str,
    pub misconception: Option<Misconception>,
    pub feedback: String,
}

/// Marks `answers[i]` against `questions[i]`; a missing or blank answer is skipped. What
/// was given is kept with its control characters shown as escapes (it is printed and
/// put in JSON), and an answer holding one is refused, naming it.
pub fn mark_all(questions: &[Question], answers: &[String]) -> Vec<MarkedAnswer> {
    questions
        .iter()
        .enumerate()
        .map(|(i, q)| {
            let raw = answers.get(i).map_or("", |a| a.trim());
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
        })
        .collect()
}

/// One object of the `--mark --json` contract: these eight fields, in this order.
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

/// The `--mark --json` document: one object per question, in order.
pub fn marks_json(questions: &[Question], marks: &[MarkedAnswer]) -> String {
    let docs: Vec<MarkJson> = questions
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
        .collect();
    serde_json::to_string(&docs).unwrap_or_else(|_| "[]".to_string())
}

/// Width and alphabet of a plain-text output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TextLayout {
    pub width: usize,
    pub ascii: bool,
}

/// `text` typeset as the lessons are (one minus sign), in ASCII if asked for, wrapped to
/// the width, every line indented by `indent` spaces.
fn indented(out: &mut String, text: &str, indent: usize, layout: TextLayout) {
    as_typed(out, &crate::text::typeset(text), indent, layout);
}

/// [`indented`] without typesetting: what a student typed, as they typed it.
fn as_typed(out: &mut String, text: &str, indent: usize, layout: TextLayout) {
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

/// The mark sheet: each question's verdict, the answer given and as read, the feedback,
/// the expected answer where it was not right, and a total.
pub fn mark_sheet(
    seed: u64,
    questions: &[Question],
    marks: &[MarkedAnswer],
    file: &std::path::Path,
    layout: TextLayout,
) -> String {
    let mut out = String::new();
    indented(
        &mut out,
        &format!(
            "Mark sheet: seed {seed}, {} question{}, answers from {}",
            questions.len(),
            if questions.len() == 1 { "" } else { "s" },
            crate::text::sanitize(&file.display().to_string())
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

fn print(text: &str) -> ExitCode {
    let mut out = std::io::stdout().lock();
    // A closed pipe (`resonance practice --json | head -c 100`) is not worth a message.
    let _ = out.write_all(text.as_bytes());
    let _ = out.flush();
    ExitCode::SUCCESS
}
