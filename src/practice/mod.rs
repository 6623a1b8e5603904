//! Exam practice: generated questions on fresh numbers, answers read and marked, stepwise
//! hints, a score and a record per topic, a timed exam round, and progress kept on disk.
//!
//! - [`rng`]: the seeded generator (SplitMix64), so a seed means the same set everywhere.
//! - [`generate`]: wings with round numbers in every regime, and a question per topic.
//! - `papers`: the question types beyond the first ten (design, decrement, power, solutions
//!   as functions of t, sine and constant drives).
//! - [`question`]: topics, questions, marking within 3 significant figures.
//! - [`answer`]: the answer parser (numbers, expressions, complex roots, angles, words).
//! - [`session`]: a practice session: submit, hint, reveal, next; score and records.
//! - [`exam`]: a timed round with no hints, marked at the end.
//! - [`progress`]: the progress file: atomic writes, corrupt files kept, merge on save.
//! - [`command`]: `resonance practice` (`--json`, `--where`, and the screen).
//!
//! Answers, in SI units and radians (also the `--json` contract): one number as `[x]`;
//! roots as `[re1, im1, re2, im2]`; constants as `[c1, c2]` in the case's own basis of
//! x_c; the steady state as `[A, ω]`, the amplitude and angular frequency of the term that
//! survives (x_p, at the drive frequency — a student who answers with ω_d has picked the
//! transient); categories as `undamped`, `underdamped`, `critically_damped`,
//! `overdamped` or `none`. Marking accepts a relative error of 0.5% (3 significant
//! figures); see [`question::Question::check`] for zeros and roots.

pub mod answer;
pub mod command;
pub mod exam;
pub mod generate;
mod papers;
pub mod progress;
pub mod question;
pub mod rng;
pub mod session;

pub use answer::{Answer, Category, ExpressionAnswer, ParseError, Typed, parse};
pub use command::PracticeArgs;
pub use exam::{ExamMark, ExamRefusal, ExamResult, ExamRound};
pub use generate::{build, question_at, question_on, questions};
pub use progress::{ProgressError, ProgressStore, Resume, default_path};
pub use question::{
    AnswerKind, Drive, Mark, Misconception, Question, TOLERANCE, TOLERANCE_NOTE, Topic,
};
pub use rng::Rng;
pub use session::{Outcome, PracticeSession, Records, Score, TopicRecord, fresh_seed};
