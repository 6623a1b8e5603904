//! The fuzz corpus (fuzz/corpus/, see fuzz/Cargo.toml), replayed as ordinary tests so every
//! input the fuzzers were seeded with, or found, keeps passing in `cargo test`.
//!
//! Lesson files: `bad-*` must be refused with an error naming the file and a line inside
//! it; the built-in lessons and `ok-*` must load and fill in; `found-*` (inputs the fuzzer
//! found, kept for their coverage) may go either way, but an error names file and line. Answers: anything typed
//! gives a value or a message, never a panic.

use resonance::lessons;
use resonance::model::{Analysis, Curves, Params};
use resonance::practice;
use std::fs;
use std::path::{Path, PathBuf};

fn corpus(target: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/corpus")
        .join(target);
    let mut files: Vec<PathBuf> = fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file())
        .collect();
    files.sort();
    assert!(files.len() >= 10, "{}: corpus too small", dir.display());
    files
}

#[test]
fn lesson_corpus_loads_or_names_file_and_line() {
    let a = Analysis::new(&Params::airplane_w());
    let c = Curves::new(&a);
    for path in corpus("lesson_parse") {
        let bytes = fs::read(&path).unwrap();
        // The fuzz target skips input that is not UTF-8; so does this.
        let Ok(text) = std::str::from_utf8(&bytes) else {
            continue;
        };
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let lines = text.lines().count().max(1);
        match lessons::parse(&name, text) {
            Ok(lesson) => {
                assert!(!name.starts_with("bad-"), "{name} should be refused");
                // `found-*` came from the fuzzer: any outcome but a panic will do.
                if name.starts_with("ok-") {
                    assert!(!lesson.paragraphs(&a, &c).is_empty() || text.contains("when"));
                }
                let _ = lesson.try_this(&a, &c);
            }
            Err(e) => {
                assert!(
                    name.starts_with("bad-") || name.starts_with("found-"),
                    "{name} should load: {e}"
                );
                assert_eq!(e.file, name, "the error names the file");
                let line = e
                    .line
                    .unwrap_or_else(|| panic!("{name}: the error has no line: {e}"));
                assert!(
                    (1..=lines + 1).contains(&line),
                    "{name}: line {line} is outside the file's {lines} lines: {e}"
                );
                assert!(
                    e.to_string().starts_with(&format!("{name}:{line}: ")),
                    "{e}"
                );
            }
        }
    }
}

#[test]
fn answer_corpus_gives_a_value_or_a_message() {
    for path in corpus("answer_parse") {
        let bytes = fs::read(&path).unwrap();
        let Ok(text) = std::str::from_utf8(&bytes) else {
            continue;
        };
        if let Err(e) = practice::parse(text) {
            assert!(!e.to_string().trim().is_empty(), "{path:?}: empty message");
        }
    }
}
