//! Exam practice: generated questions on fresh numbers, answers read and marked, stepwise
//! hints, a score and a record per topic, a timed exam round, and progress kept on disk.
//!
//! - [`rng`]: the seeded generator (SplitMix64), so a seed means the same set everywhere.
//! - [`generate`]: wings with round numbers in every regime, and a question per topic.
//! - `papers`: the question types beyond the first ten (design, decrement, power, solutions
//!   as functions of t, sine and constant drives).
//! - [`question`]: topics, questions, marking: right, close or wrong, with named
//!   misconceptions.
//! - [`answer`]: the answer parser (numbers, expressions, complex roots, units, words,
//!   functions of t).
//! - [`session`]: a practice session: submit, hint, reveal, next; score and records.
//! - [`exam`]: a timed round with no hints, marked at the end.
//! - [`schedule`]: spaced review with FSRS: mastery and next due per topic.
//! - [`progress`]: the progress file: atomic writes, corrupt files kept, merge on save.
//! - [`command`]: `resonance practice` (`--json`, `--mark`, `--print`, `--where`, and the
//!   screen).
//!
//! Answers, in SI units and radians (also the `--json` contract): one number as `[x]`;
//! roots as `[re1, im1, re2, im2]`; constants as `[c1, c2]` in the case's own basis of
//! x_c; the steady state as `[A, ω]`, the amplitude and angular frequency of the term that
//! survives (x_p, at the drive frequency — a student who answers with ω_d has picked the
//! transient); categories as `undamped`, `underdamped`, `critically_damped`,
//! `overdamped` or `none`. Marking accepts a relative error of 0.5% (3 significant
//! figures), "close" within 2%; see [`question::Question::check`] for zeros, roots and
//! functions of t.

pub mod answer;
pub mod checkpoint;
pub mod command;
pub mod exam;
pub mod generate;
mod papers;
pub mod progress;
pub mod question;
pub mod rng;
pub mod schedule;
pub mod session;

pub use answer::{
    Answer, Category, Dimension, ExpressionAnswer, Form, Function, ParseError, Reading, Typed,
    Unit, UnitKind, Value, parse, read,
};
pub use command::PracticeArgs;
pub use exam::{Ended, ExamMark, ExamRefusal, ExamResult, ExamRound};
pub use generate::{build, question_at, question_on, questions};
pub use progress::{ProgressError, ProgressStore, Resume, default_path};
pub use question::{
    AnswerKind, CLOSE_NOTE, CLOSE_TOLERANCE, Drive, FUNCTION_TOLERANCE_FACTOR, Given, Mark,
    Misconception, Question, TOLERANCE, TOLERANCE_NOTE, Topic, Verdict,
};
pub use rng::Rng;
pub use session::{Outcome, PracticeSession, Records, Score, TopicRecord, fresh_seed};
