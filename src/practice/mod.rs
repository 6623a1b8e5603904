//! Exam practice: generated questions on fresh numbers, answers read and marked, stepwise
//! hints, a score and a record per topic, a timed exam round, and progress kept on disk.
//!
//! - [`rng`]: the seeded generator (SplitMix64), so a seed means the same set everywhere.
//! - [`answer`]: reading what a student types (numbers, expressions, complex roots, units,
//!   words, functions of t) and what an expected answer is.
//! - [`question`]: topics, questions, their traps and the misconceptions they name.
//! - [`structured`]: questions in parts and their mark schemes (codes M1, A1, B1, dM1,
//!   ft), the model the templates build and the marking applies.
//! - [`marking`]: right, close or wrong, with the misconception shown; functions of t on
//!   samples; lesson checkpoints; a question in parts marked by its scheme, later parts
//!   following through from the student's own earlier answers.
//! - [`families`]: the question families: wings for every regime, a generator per
//!   topic, a template per structured topic, and a seed's set of both.
//! - [`records`]: a record per topic, spaced review with FSRS, and the progress file
//!   (atomic writes, corrupt files kept, merge on save).
//! - [`session`]: a practice session: submit, hint, reveal, next; score and records.
//! - [`exam`]: a timed round with no hints, marked at the end.
//! - [`command`]: `resonance practice` (`--json`, `--mark`, `--print`, `--export`,
//!   `--report`, `--where`, and the screen).
//!
//! Answers, in SI units and radians (also the `--json` contract): one number as `[x]`;
//! roots as `[re1, im1, re2, im2]`; constants as `[c1, c2]` in the case's own basis of
//! x_c; the steady state as `[A, ω]`, the amplitude and angular frequency of the term that
//! survives (x_p, at the drive frequency — a student who answers with ω_d has picked the
//! transient); categories as `undamped`, `underdamped`, `critically_damped`,
//! `overdamped` or `none`. Marking accepts a relative error of 0.5% (3 significant
//! figures), "close" within 2%; see [`question::Question::check`] for zeros, roots and
//! functions of t.
//!
//! Direction: `rng`, `answer` ← `question` ← `structured` ← `marking`, `families`, `records` ← `session`, `exam` ← `command`

pub mod answer;
pub mod command;
pub mod exam;
pub mod families;
pub mod marking;
pub mod question;
pub mod records;
pub mod rng;
pub mod session;
pub mod structured;

pub use answer::{
    Answer, Category, Dimension, ExpressionAnswer, Form, Function, ParseError, Reading, Typed,
    Unit, UnitKind, Value, parse, read,
};
pub use command::PracticeArgs;
pub use exam::{Ended, ExamMark, ExamRefusal, ExamResult, ExamRound};
pub use families::{
    build, item_at, item_on, items, question_at, question_on, questions, structured_for,
    structured_on,
};
pub use marking::{
    Awarded, CLOSE_NOTE, FUNCTION_TOLERANCE_FACTOR, Given, Mark, PartMark, PartVerdict,
    StructuredMark, Verdict,
};
pub use question::{
    AnswerKind, CLOSE_TOLERANCE, Drive, Misconception, Question, RangeEnds, RangeKey, TOLERANCE,
    TOLERANCE_NOTE, Topic,
};
pub use records::{ProgressError, ProgressStore, Records, Resume, TopicRecord, default_path};
pub use rng::Rng;
pub use session::{Outcome, PracticeSession, Score, fresh_seed};
pub use structured::{
    Formula, Item, MarkKind, Part, Rule, SINGLE_MARKS, SchemeMark, Source, StructuredQuestion,
};
