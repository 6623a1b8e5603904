//! Input that could not be read, and the forms the messages name.

use std::fmt;

/// Input that could not be read, with what form was expected.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseError {
    pub message: String,
}

impl ParseError {
    pub fn new(message: impl Into<String>) -> ParseError {
        ParseError {
            message: message.into(),
        }
    }
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ParseError {}

pub(super) const FORMS: &str = "write a number (2.646, 0.354 m), an expression (sqrt(7), 1/sqrt(8), pi/2, \
                     -1 + 2.83i, 69.3deg), or a word (underdamped, none)";
pub(super) const FUNCTION_FORMS: &str = "write a function of t with numbers, t, sin, cos, exp or e^(…), \
                              sqrt, pi, and free constants A, B (or c1, c2), e.g. \
                              0.354cos(2.65t − 1.21)";
