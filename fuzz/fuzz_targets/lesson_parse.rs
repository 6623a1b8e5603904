//! Any text as a lesson file: parse must return a lesson or an error naming the file
//! (and a line inside it), never panic; a parsed lesson must fill in for Airplane W.
#![no_main]

use libfuzzer_sys::fuzz_target;
use resonance::lessons;
use resonance::model::{Analysis, Curves, Params};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match lessons::parse("fuzz.toml", text) {
        Ok(lesson) => {
            let a = Analysis::new(&Params::airplane_w());
            let c = Curves::new(&a);
            let _ = lesson.paragraphs(&a, &c);
            let _ = lesson.try_this(&a, &c);
        }
        Err(e) => {
            assert_eq!(e.file, "fuzz.toml");
            if let Some(line) = e.line {
                assert!(line >= 1 && line <= text.lines().count() + 1, "{e}");
            }
        }
    }
});
