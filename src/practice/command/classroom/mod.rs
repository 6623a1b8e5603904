//! For teachers and classes: the questions exported to an LMS, a class's answer files
//! marked in one run, and a class's progress in one table.
//!
//! - [`items`]: a question as an LMS holds it: a number with its tolerance, a choice, a
//!   word, several answers, or left out with the reason.
//! - [`gift`], [`moodle`]: Moodle's GIFT and Moodle XML formats.
//! - [`class`]: several answer files marked, each student's sheet and the class summary
//!   (facility, discrimination, totals, misconceptions), as text, JSON or CSV.
//! - [`report`]: several progress files read without changing them: a students × topics
//!   grid of mastery, the weakest topics, the misconceptions met most.
//! - [`table`]: columns in plain text.
//! - [`export`]: `--export`, the set in one of the formats, and its summary.
//!
//! Direction: `items`, `table` ← `gift`, `moodle`, `class`, `report` ← `export`

pub mod class;
pub mod export;
pub mod gift;
pub mod items;
pub mod moodle;
pub mod report;
pub mod table;
