//! What a student has done and when to review it: a record per topic, spaced review with
//! FSRS, and the progress file that keeps both on disk.
//!
//! Direction: `record` ← `schedule` ← `progress`

pub mod progress;
pub mod record;
pub mod schedule;

pub use progress::{ProgressError, ProgressStore, Resume, default_path};
pub use record::{Records, TopicRecord};
