//! The program as a user runs it, as a process: its commands' output, errors and exit
//! codes, lesson folders, the tutor in a pseudo-terminal, and its CPU while idle. One
//! test binary for all of them (each binary links the whole crate).

mod classroom;
mod idle_cpu;
mod lessons;
mod line;
mod plain_text;
mod practice_json;
mod pty;
mod solve;
