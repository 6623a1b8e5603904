//! Any text as a typed answer: parse must return a value or a message, never panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use resonance::practice;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Err(e) = practice::parse(text) {
            assert!(!e.to_string().is_empty());
        }
    }
});
