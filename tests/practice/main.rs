//! Exam practice through its library: answers read and marked, the parser, sessions, the
//! progress file, and the fuzz corpus replayed.

mod answers;
mod forms;
mod fuzz_corpus;
mod parser;
mod progress;
mod session;
mod slips;
mod structured;
