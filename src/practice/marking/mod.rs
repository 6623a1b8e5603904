//! Marking: an answer read in a question's shape and judged right, close or wrong, with
//! the misconception a wrong answer shows; functions of t judged on samples; a lesson's
//! checkpoint marked; a range marked by its ends (`range`); a question in parts marked by its scheme, with follow-through from
//! the student's own earlier answers (`scheme`, reading properties off typed functions
//! with `features`).
//!
//! Direction: `mark`, `family`, `features` ← `reason`, `range` ← `check`, `function`, `checkpoint` ← `scheme`

pub mod check;
pub mod checkpoint;
mod family;
pub mod features;
mod function;
pub mod mark;
mod range;
mod reason;
pub mod scheme;

pub use check::Given;
pub use mark::{CLOSE_NOTE, FUNCTION_TOLERANCE_FACTOR, Mark, Verdict};
pub use range::{Bound, RangeGiven};
pub use scheme::{Awarded, PartMark, PartVerdict, StructuredMark};
