//! What marking gives back: a verdict and a mark.

use crate::practice::question::Misconception;

/// How an answer was judged.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Verdict {
    /// Within the tolerance (0.5%).
    Right,
    /// Off by more than the tolerance but within [`CLOSE_TOLERANCE`] (2%): a rounding slip.
    Close,
    Wrong,
}

impl Verdict {
    /// `right`, `close` or `wrong`, as `--mark --json` reports it.
    pub fn id(self) -> &'static str {
        match self {
            Verdict::Right => "right",
            Verdict::Close => "close",
            Verdict::Wrong => "wrong",
        }
    }
}

/// The mark of one readable answer.
#[derive(Debug, Clone, PartialEq)]
pub struct Mark {
    pub verdict: Verdict,
    /// `verdict == Verdict::Right`.
    pub correct: bool,
    /// The named mistake the answer shows, where it matches one.
    pub misconception: Option<Misconception>,
    /// The answer as the program read it: `3`, `35.4 cm = 0.354 m`, `69.4°`,
    /// `0.354cos(2.65t − 1.21)`, `critically damped`.
    pub read_as: String,
    /// For the student: the answer as read, then the verdict and why (one to three
    /// sentences).
    pub feedback: String,
}

/// A function of t is right within this many times the question's tolerance (see
/// [`Question::check_function`]).
pub const FUNCTION_TOLERANCE_FACTOR: f64 = 2.0;

/// The sentence of a "close" verdict.
pub const CLOSE_NOTE: &str = "Close — check your rounding, give 3 significant figures.";
