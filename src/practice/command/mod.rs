//! `resonance practice`: the question set as JSON, a file of answers marked (`--mark`,
//! one file or a class), a printable worksheet (`--print`), the set exported to an LMS
//! (`--export`), a class's progress (`--report`), each topic's standing (`--due`), the
//! progress file's path, or the Practice screen.
//!
//! - [`layout`]: plain text typeset, in ASCII if asked, wrapped.
//! - [`mark`]: a file of answers read (part labels `3a)`, `3(a)`, `3a:`) and marked, as a
//!   mark sheet or JSON.
//! - [`sheet`]: the worksheet and its answer key (a question in parts as a mark scheme).
//! - [`classroom`]: for teachers: the set exported as GIFT or Moodle XML, a class's answer
//!   files marked in one run with a class summary, a class's progress files reported.
//!
//! Direction: `layout` ← `mark`, `sheet` ← `classroom`

pub mod classroom;
pub mod layout;
pub mod mark;
pub mod sheet;

use super::families::set;
use super::question::{Drive, Question};
use super::records::progress::default_path;
use super::session::fresh_seed;
use super::structured::{Item, StructuredQuestion};
use super::{Answer, Topic};
use crate::model::Params;
use crate::text::values;
use crate::text::{MAX_TEXT_WIDTH, MIN_TEXT_WIDTH};
use clap::Args;
use classroom::export::{self, Format};
use classroom::{class, report};
pub use layout::TextLayout;
pub use mark::{Given, ItemMark, MarkedAnswer, mark_all, mark_items, mark_sheet, marks_json};
use serde::Serialize;
pub use sheet::worksheet;
use std::io::Write;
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
    /// How many questions --json, --print, --mark and --export take [default: 10]
    #[arg(long, value_name = "K", allow_hyphen_values = true,
          value_parser = values::whole("the count", 0, MAX_COUNT),
          conflicts_with_all = ["where_", "due", "exam", "minutes", "review"])]
    pub count: Option<u64>,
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
    /// Mark the answers in FILE (line i answers question i, an empty line skips it, 3a) answers part (a) of question 3; - reads stdin) and print a mark sheet, or with --json one object per question; several files mark a class, each named by its file, with a class summary; no UI, nothing saved
    #[arg(long, value_name = "FILE", num_args = 1.., conflicts_with_all = ["where_", "due", "print", "exam", "minutes", "review", "no_save"])]
    pub mark: Vec<PathBuf>,
    /// With --mark or --report: CSV, one row per student and question (or topic)
    #[arg(long, conflicts_with_all = ["json", "where_", "no_save", "exam", "minutes", "review", "due", "print", "ascii", "width"])]
    pub csv: bool,
    /// Write the questions for an LMS, to stdout or --out FILE: gift or moodle-xml
    #[arg(long, value_name = "FORMAT",
          conflicts_with_all = ["where_", "json", "mark", "print", "due", "review", "exam", "minutes", "report", "csv", "no_save", "ascii", "width"])]
    pub export: Option<Format>,
    /// With --export: write to FILE (replaced atomically) instead of stdout
    #[arg(long, value_name = "FILE", requires = "export",
          conflicts_with_all = ["where_", "json", "mark", "print", "due", "review", "exam", "minutes", "report", "csv", "no_save", "ascii", "width"])]
    pub out: Option<PathBuf>,
    /// Report a class's progress from their progress files (as --where names them): mastery by student and topic, the weakest topics, the misconceptions met; the files are only read
    #[arg(long, value_name = "FILE", num_args = 1..,
          conflicts_with_all = ["where_", "mark", "print", "due", "review", "exam", "minutes", "seed", "count", "no_save"])]
    pub report: Vec<PathBuf>,
    /// Print the questions as a worksheet, numbered, then an answer key with the worked solutions (a question in parts as on a paper, [marks] after each part, its key a mark scheme), as plain text
    #[arg(long, conflicts_with_all = ["where_", "json", "mark", "due", "exam", "minutes", "review", "no_save"])]
    pub print: bool,
    /// The Practice screen as plain lines, for a screen reader, a braille display or a script: one answer or command a line from stdin, `help` lists them (as `resonance --line`; also whenever TERM=dumb)
    #[arg(long, visible_alias = "screen-reader",
          conflicts_with_all = ["where_", "json", "due", "mark", "print", "export", "out", "report", "csv", "count", "ascii", "width"])]
    pub line: bool,
    /// With --print, --mark or --report: ASCII only, every byte printable ASCII
    #[arg(long, conflicts_with_all = ["where_", "json", "due", "exam", "minutes", "review", "no_save"])]
    pub ascii: bool,
    /// With --print, --mark or --report: wrap to W columns [default: the terminal's width, or 80 when not a terminal]
    #[arg(long, value_name = "W",
          allow_hyphen_values = true,
          value_parser = values::whole("the width", MIN_TEXT_WIDTH, MAX_TEXT_WIDTH),
          conflicts_with_all = ["where_", "json", "due", "exam", "minutes", "review", "no_save"])]
    pub width: Option<u16>,
}

impl PracticeArgs {
    /// How many questions the set's outputs take: `--count`, or 10.
    pub fn question_count(&self) -> usize {
        self.count.unwrap_or(DEFAULT_COUNT) as usize
    }
}

/// How many questions `--json`, `--print`, `--mark` and `--export` take without `--count`.
pub const DEFAULT_COUNT: u64 = 10;

/// One question in the `--json` contract: these five fields, in this order.
#[derive(Serialize)]
struct QuestionJson<'a> {
    topic: Topic,
    prompt: &'a str,
    params: ParamsJson<'a>,
    answer: &'a Answer,
    tolerance: f64,
}

/// A question in parts in the `--json` contract: its topic, its stem as the prompt, the
/// parameters, its marks, its parts and the tolerance, in this order.
#[derive(Serialize)]
struct StructuredJson<'a> {
    topic: Topic,
    prompt: &'a str,
    params: ParamsJson<'a>,
    marks: u32,
    parts: Vec<PartJson<'a>>,
    tolerance: f64,
}

/// One part: these four fields, in this order; `answer` as a single question's.
#[derive(Serialize)]
struct PartJson<'a> {
    label: String,
    prompt: &'a str,
    marks: u32,
    answer: &'a Answer,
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
    fn new(params: &'a Params, drive: Drive) -> ParamsJson<'a> {
        ParamsJson {
            params,
            drive: (drive != Drive::Cos).then(|| drive.id()),
        }
    }
}

fn question_json(q: &Question) -> QuestionJson<'_> {
    QuestionJson {
        topic: q.topic,
        prompt: &q.prompt,
        params: ParamsJson::new(&q.params, q.drive),
        answer: &q.answer,
        tolerance: q.tolerance,
    }
}

fn structured_json(s: &StructuredQuestion) -> StructuredJson<'_> {
    StructuredJson {
        topic: s.topic,
        prompt: &s.stem,
        params: ParamsJson::new(&s.params, s.drive),
        marks: s.marks(),
        parts: s
            .parts
            .iter()
            .map(|p| PartJson {
                label: p.label.to_string(),
                prompt: &p.prompt,
                marks: p.marks(),
                answer: &p.question.answer,
            })
            .collect(),
        tolerance: crate::practice::question::TOLERANCE,
    }
}

/// The `--json` document: a JSON array of the first `count` items for `seed`.
pub fn json(seed: u64, count: usize) -> String {
    items_json(&set::items(seed, count))
}

/// Single questions as the `--json` document writes them.
pub fn json_of(questions: &[Question]) -> String {
    let docs: Vec<QuestionJson> = questions.iter().map(question_json).collect();
    // Strings and finite numbers always serialise; an empty array is the safe fallback.
    serde_json::to_string(&docs).unwrap_or_else(|_| "[]".to_string())
}

/// One item of the `--json` document, each kind with its own fields in their order.
#[derive(Serialize)]
#[serde(untagged)]
enum ItemJson<'a> {
    Single(QuestionJson<'a>),
    Structured(StructuredJson<'a>),
}

/// Single questions and questions in parts as the `--json` document writes them.
pub fn items_json(items: &[Item]) -> String {
    let docs: Vec<ItemJson> = items
        .iter()
        .map(|item| match item {
            Item::Single(q) => ItemJson::Single(question_json(q)),
            Item::Structured(s) => ItemJson::Structured(structured_json(s)),
        })
        .collect();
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
    let text_output =
        (args.print || !args.mark.is_empty() || !args.report.is_empty()) && !args.json && !args.csv;
    if !text_output && (args.ascii || args.width.is_some()) {
        let flag = if args.ascii { "--ascii" } else { "--width" };
        return Err(format!(
            "'{flag}' only applies to text: add --print for a worksheet, --mark FILE to mark answers or --report FILE for a class's progress (without --json or --csv)"
        ));
    }
    if args.csv && args.mark.is_empty() && args.report.is_empty() {
        return Err(
            "'--csv' applies to a class's marks or progress: add --mark FILE... or --report FILE..."
                .to_string(),
        );
    }
    let layout = TextLayout {
        width: crate::text::output_width(args.width),
        ascii: args.ascii,
    };
    if let Some(format) = args.export {
        return export_set(seed, args.question_count(), format, args.out.as_deref());
    }
    if !args.report.is_empty() {
        let r = report::read(&args.report, chrono::Utc::now());
        let text = if args.json {
            format!("{}\n", report::json(&r))
        } else if args.csv {
            report::csv(&r)
        } else {
            report::text(&r, layout)
        };
        let failed: Vec<String> = r
            .skipped
            .iter()
            .map(|s| format!("skipped {}: {}", s.file.display(), s.reason))
            .collect();
        return Ok(print_and_warn(&text, &failed));
    }
    if args.mark.iter().filter(|f| f.as_os_str() == "-").count() > 1 {
        return Err("'-' (standard input) can be given to --mark only once".to_string());
    }
    if let [file] = args.mark.as_slice()
        && !args.csv
    {
        let items = set::items(seed, args.question_count());
        let answers = mark::read_answers(file, &items)?;
        let marks = mark_items(&items, &answers);
        let text = if args.json {
            format!("{}\n", marks_json(&items, &marks))
        } else {
            layout.finish(&mark_sheet(seed, &items, &marks, file, layout))
        };
        return Ok(print(&text));
    }
    if !args.mark.is_empty() {
        let items = set::items(seed, args.question_count());
        let marked = class::mark(seed, &items, &args.mark);
        if args.mark.len() == 1
            && let Some(u) = marked.unread.first()
        {
            // One file, as one file is marked: refused, nothing printed.
            return Err(u.reason.clone());
        }
        let text = if args.json {
            format!("{}\n", class::json(&marked, &items))
        } else if args.csv {
            class::csv(&marked, &items)
        } else {
            class::text(&marked, &items, layout)
        };
        let failed: Vec<String> = marked.unread.iter().map(|u| u.reason.clone()).collect();
        return Ok(print_and_warn(&text, &failed));
    }
    if args.print {
        let items = set::items(seed, args.question_count());
        return Ok(print(&layout.finish(&worksheet(seed, &items, layout))));
    }
    if args.json {
        return Ok(print(&format!("{}\n", json(seed, args.question_count()))));
    }
    if args.count.is_some() {
        // The screen asks until the student stops: a count there would be ignored.
        return Err(
            "'--count' sets how many questions --json, --print, --mark and --export take; the Practice screen goes on until you stop (--exam N opens a round of N)"
                .to_string(),
        );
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

fn print(text: &str) -> ExitCode {
    let mut out = std::io::stdout().lock();
    // A closed pipe (`resonance practice --json | head -c 100`) is not worth a message.
    let _ = out.write_all(text.as_bytes());
    let _ = out.flush();
    ExitCode::SUCCESS
}

/// Prints `text`, then each of `failed` on stderr; the exit status is 2 if any failed.
fn print_and_warn(text: &str, failed: &[String]) -> ExitCode {
    let code = print(text);
    for f in failed {
        let _ = writeln!(std::io::stderr(), "resonance: {}", crate::text::sanitize(f));
    }
    if failed.is_empty() {
        code
    } else {
        ExitCode::from(2)
    }
}

/// `--export`: the set to stdout or to `out` (replaced atomically), and the summary of
/// what was left out on stderr.
fn export_set(
    seed: u64,
    count: usize,
    format: Format,
    out: Option<&std::path::Path>,
) -> Result<ExitCode, String> {
    let (text, tally) = export::export(seed, count, format);
    let code = match out {
        Some(path) => {
            super::records::progress::write_atomic(path, text.as_bytes()).map_err(|e| {
                format!("cannot write the export to {} (--out): {e}", path.display())
            })?;
            ExitCode::SUCCESS
        }
        None => print(&text),
    };
    let _ = writeln!(
        std::io::stderr(),
        "resonance: {}",
        export::summary(seed, format, &tally, out)
    );
    Ok(code)
}
