//! `resonance practice`: the question set as JSON, the progress file's path, or the
//! Practice screen.

use super::generate;
use super::progress::default_path;
use super::question::Question;
use super::session::fresh_seed;
use super::{Answer, Topic};
use crate::cli::values;
use crate::model::Params;
use clap::Args;
use serde::Serialize;
use std::io::Write;
use std::process::ExitCode;

/// Most questions `--count` accepts.
pub const MAX_COUNT: u64 = 10_000;

#[derive(Debug, Clone, Default, Args)]
pub struct PracticeArgs {
    /// Seed of the question set: the same seed gives the same questions [default: a fresh one, shown on screen]
    #[arg(long, value_name = "N", allow_hyphen_values = true,
          value_parser = values::whole("a seed", 0, u64::MAX))]
    pub seed: Option<u64>,
    /// How many questions --json prints
    #[arg(long, value_name = "K", default_value_t = 10, allow_hyphen_values = true,
          value_parser = values::whole("the count", 0, MAX_COUNT))]
    pub count: u64,
    /// Print the questions as one JSON array and exit, without the UI
    #[arg(long, conflicts_with = "where_")]
    pub json: bool,
    /// Print the path of the progress file and exit
    #[arg(long = "where")]
    pub where_: bool,
    /// Keep this session's progress in memory only
    #[arg(long)]
    pub no_save: bool,
    /// Open on a timed exam round of N questions (1-100) [default length: 5]
    #[arg(long, value_name = "N", value_parser = parse_exam_questions,
          conflicts_with_all = ["json", "where_", "review", "due"])]
    pub exam: Option<usize>,
    /// Minutes of the exam round (1-600) [default: 15]; on its own it opens a round of 5
    #[arg(long, value_name = "M", value_parser = parse_exam_minutes,
          conflicts_with_all = ["json", "where_", "review", "due"])]
    pub minutes: Option<u64>,
    /// Open on review: the topics that are due, weakest first
    #[arg(long, conflicts_with_all = ["json", "where_", "due"])]
    pub review: bool,
    /// Print each topic's attempts, right first time, mastery and next review, and exit (--json for JSON)
    #[arg(long, conflicts_with = "where_")]
    pub due: bool,
}

/// A whole number in `lo..=hi`, or a message naming what was wanted.
fn parse_in(s: &str, lo: u64, hi: u64, what: &str) -> Result<u64, String> {
    match s.trim().parse::<u64>() {
        Ok(n) if (lo..=hi).contains(&n) => Ok(n),
        _ => Err(format!("{what} is a whole number from {lo} to {hi}")),
    }
}

fn parse_exam_questions(s: &str) -> Result<usize, String> {
    let max = super::exam::MAX_QUESTIONS as u64;
    parse_in(s, 1, max, "the number of exam questions").map(|n| n as usize)
}

fn parse_exam_minutes(s: &str) -> Result<u64, String> {
    parse_in(s, 1, super::exam::MAX_MINUTES, "an exam round's minutes")
}

/// One question in the `--json` contract: these five fields, in this order.
#[derive(Serialize)]
struct QuestionJson<'a> {
    topic: Topic,
    prompt: &'a str,
    params: &'a Params,
    answer: &'a Answer,
    tolerance: f64,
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
            params: &q.params,
            answer: &q.answer,
            tolerance: q.tolerance,
        })
        .collect();
    // Strings and finite numbers always serialise; an empty array is the safe fallback.
    serde_json::to_string(&docs).unwrap_or_else(|_| "[]".to_string())
}

pub fn run(args: &PracticeArgs) -> Result<ExitCode, String> {
    if args.where_ {
        return match default_path() {
            Some(path) => Ok(print(&format!("{}\n", path.display()))),
            None => Err(
                "no data directory for the progress file: set XDG_DATA_HOME to an absolute path"
                    .to_string(),
            ),
        };
    }
    if args.due {
        let (store, warnings) = super::progress::ProgressStore::open_default(args.no_save);
        for w in warnings {
            eprintln!("resonance: {w}");
        }
        let now = chrono::Utc::now();
        let standings = store.standings(now);
        let text = if args.json {
            format!("{}\n", super::schedule::listing_json(&standings))
        } else {
            super::schedule::listing(&standings, now)
        };
        return Ok(print(&text));
    }
    let seed = args.seed.unwrap_or_else(fresh_seed);
    if args.json {
        return Ok(print(&format!("{}\n", json(seed, args.count as usize))));
    }
    let start = match (args.exam, args.minutes) {
        (None, None) if args.review => crate::tui::practice::Start::Review,
        (None, None) => crate::tui::practice::Start::Practice,
        (n, m) => crate::tui::practice::Start::Exam {
            questions: n.unwrap_or(super::exam::DEFAULT_QUESTIONS),
            minutes: m.unwrap_or(super::exam::DEFAULT_MINUTES),
        },
    };
    crate::tui::run_practice_with(seed, args.no_save, start)
}

/// Opens the tutor on its Practice screen, showing the seed so the set can be shared.
pub fn open_practice_screen(seed: u64, no_save: bool) -> Result<ExitCode, String> {
    crate::tui::run_practice(seed, no_save)
}

fn print(text: &str) -> ExitCode {
    let mut out = std::io::stdout().lock();
    // A closed pipe (`resonance practice --json | head -c 100`) is not worth a message.
    let _ = out.write_all(text.as_bytes());
    let _ = out.flush();
    ExitCode::SUCCESS
}
