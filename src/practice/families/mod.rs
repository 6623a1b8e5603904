//! Question families: the wings questions are set on, and a generator per topic, each
//! with its phrasings, hints, worked solution and the known wrong answers it marks.
//!
//! - [`wing`]: wings with round numbers in every regime.
//! - [`sheet`]: one wing's numbers written once, and the pieces every family uses.
//! - `basics`: the first ten topics.
//! - `papers`: the question types beyond them (design, decrement, power, solutions as
//!   functions of t, sine and constant drives).
//! - `routes`: the other courses' routes: the trial function's C and D, the first-order
//!   system's matrix and eigenvalues, Euler's method.
//! - `events`: times and bounds of the free motion, and parameters read back from it.
//! - `widths`: the 3 dB and half-power points and bandwidths, Q from energy decay.
//! - `slips`: the common slips every topic where they can occur marks (p = b/m, F0/k for
//!   A, ω0 for ω_d, a lead for the lag, the transient dropped …), once its wing is chosen.
//! - [`generate`]: which single topic comes next, and a question on it.
//! - [`structured`]: questions in parts, a template per structured topic, with their mark
//!   schemes.
//! - [`set`]: a seed's set of single questions and questions in parts, in one sequence.
//!
//! Direction: `wing`, `sheet` ← `basics`, `papers`, `routes`, `events`, `widths` ← `slips` ← `generate` ← `structured` ← `set`

mod basics;
mod events;
pub mod generate;
mod papers;
mod routes;
pub mod set;
pub mod sheet;
mod slips;
pub mod structured;
mod widths;
pub mod wing;

pub use generate::{build, question_at, question_on, questions};
pub use set::{item_at, item_on, items};
pub use structured::{structured_for, structured_on};
