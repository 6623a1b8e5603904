//! resonance: a terminal tutor for the forced, damped oscillator
//! m·x'' + b·x' + k·x = F0·cos(ωt), taught through an airplane wing.
//!
//! Module map:
//! - [`model`]: the mathematics (parameters, roots, ERF, resonance, X(t)); no I/O.
//! - [`format`]: numbers as a student reads them.
//! - [`describe`]: equations and formulas with the numbers written in.
//! - [`lessons`]: lesson files: load, check, fill placeholders from an Analysis.
//! - [`figures`]: each figure once, as a description both the screen and the page draw.
//! - [`cli`]: the command line, one shared set of parameter flags.
//! - [`solve`]: `resonance solve`, for people and as JSON.
//! - [`practice`]: exam practice: generated questions, answer checking, hints, progress.
//! - [`plain`]: `lessons`, `lesson N --print`, `plot`, completions and the man page.
//! - [`text`]: word wrapping, ASCII transliteration and the width of plain-text output;
//!   the rules every numeric flag's value obeys (`text::values`).
//! - [`tui`]: the full-screen tutor: state, keys, update, view.
//! - [`line`]: the line mode, the second front end over `tui`'s state and update: the
//!   tutor as plain lines for a screen reader, a braille display or a script.
//! - [`app`]: dispatching a parsed command line, mapping errors to exit codes.
//!
//! Modules point one way: each uses only those to its left, and those between commas do
//! not use each other (`cargo test` checks it, see `direction.rs`):
//!
//! Direction: `model` ← `format`, `text` ← `describe` ← `lessons` ← `figures`, `practice` ← `solve`, `plain`, `tui` ← `cli`, `line` ← `app`
#![deny(clippy::unwrap_used, clippy::expect_used)]

#[cfg(test)]
mod direction;

pub mod app;
pub mod cli;
pub mod describe;
pub mod figures;
pub mod format;
pub mod lessons;
pub mod line;
pub mod model;
pub mod plain;
pub mod practice;
pub mod solve;
pub mod text;
pub mod tui;
