//! Marking: an answer read in a question's shape and judged right, close or wrong, with
//! the misconception a wrong answer shows; functions of t judged on samples; a lesson's
//! checkpoint marked.
//!
//! Direction: `mark`, `family` ← `reason` ← `check`, `function`, `checkpoint`

pub mod check;
pub mod checkpoint;
mod family;
mod function;
pub mod mark;
mod reason;

pub use check::Given;
pub use mark::{CLOSE_NOTE, FUNCTION_TOLERANCE_FACTOR, Mark, Verdict};
