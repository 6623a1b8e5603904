//! `practice --export gift|moodle-xml`: the question set in an LMS's format, to stdout or
//! a file written atomically, and a summary on stderr of what was left out.

use super::items::{self, Tally};
use super::{gift, moodle};
use crate::practice::families::set;
use std::path::Path;

/// The formats `--export` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Moodle's GIFT text format
    Gift,
    /// Moodle XML (a <quiz> of <question>s)
    MoodleXml,
}

impl Format {
    pub fn id(self) -> &'static str {
        match self {
            Format::Gift => "gift",
            Format::MoodleXml => "moodle-xml",
        }
    }

    fn name(self) -> &'static str {
        match self {
            Format::Gift => "GIFT",
            Format::MoodleXml => "Moodle XML",
        }
    }
}

/// The first `count` questions of `seed` (the set `--print` writes) in `format`, and what
/// was exported.
pub fn export(seed: u64, count: usize, format: Format) -> (String, Tally) {
    let list = items::items_of_set(seed, &set::items(seed, count));
    let text = match format {
        Format::Gift => gift::write(seed, count, &list),
        Format::MoodleXml => moodle::write(seed, count, &list),
    };
    (text, Tally::of(&list))
}

/// The summary line: how many questions were written, where, and which were left out.
pub fn summary(seed: u64, format: Format, tally: &Tally, out: Option<&Path>) -> String {
    let plural = |n: usize, one: &str, many: &str| {
        if n == 1 {
            format!("{n} {one}")
        } else {
            format!("{n} {many}")
        }
    };
    let numbers = |v: &[usize]| {
        v.iter()
            .map(|n| n.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let whither = out.map_or_else(
        || "to standard output".to_string(),
        |p| format!("to {}", crate::text::sanitize(&p.display().to_string())),
    );
    let mut line = format!(
        "seed {seed}: {} of {} exported as {} {whither}",
        tally.exported,
        plural(tally.questions, "question", "questions"),
        format.name()
    );
    if tally.in_parts > 0 {
        let how = match format {
            Format::Gift => "one GIFT question per answer, GIFT having no Cloze",
            Format::MoodleXml => "each one Cloze question",
        };
        line.push_str(&format!(
            " ({} with several answers: {how})",
            tally.in_parts
        ));
    }
    if tally.left_out.is_empty() && tally.parts_left_out.is_empty() {
        line.push_str("; nothing left out");
    } else {
        if !tally.left_out.is_empty() {
            line.push_str(&format!(
                "; {} left out, answers that are expressions in t, which a plain LMS cannot mark (question{} {})",
                tally.left_out.len(),
                if tally.left_out.len() == 1 { "" } else { "s" },
                numbers(&tally.left_out)
            ));
        }
        if !tally.parts_left_out.is_empty() {
            line.push_str(&format!(
                "; {} left out for the same reason ({})",
                plural(tally.parts_left_out.len(), "part", "parts"),
                tally.parts_left_out.join(", ")
            ));
        }
    }
    line
}
