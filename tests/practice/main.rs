//! Exam practice through its library: answers read and marked, the parser, sessions, the
//! progress file, the questions exported to an LMS, and the fuzz corpus replayed.

mod answers;
mod classroom;
mod forms;
mod fuzz_corpus;
mod parser;
mod progress;
mod ranges;
mod routes;
mod session;
mod slips;
mod structured;
