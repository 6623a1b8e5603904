//! Marking: an answer read in a question's shape and judged right, close or wrong, with
//! the misconception a wrong answer shows; functions of t judged on samples; a lesson's
//! checkpoint marked.
//!
//! Direction: `mark` ← `check`, `function`, `checkpoint`

pub mod check;
pub mod checkpoint;
mod function;
pub mod mark;

pub use check::Given;
pub use mark::{CLOSE_NOTE, FUNCTION_TOLERANCE_FACTOR, Mark, Verdict};
