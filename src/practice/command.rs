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
    let seed = args.seed.unwrap_or_else(fresh_seed);
    if args.json {
        return Ok(print(&format!("{}\n", json(seed, args.count as usize))));
    }
    open_practice_screen(seed, args.no_save)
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
