//! Reading a range of a quantity, as a student writes one: an inequality or a chain of
//! two (`0 < b < 3600`, `b < 3600`, `0 <= b < 3600`, `0 ≤ b < 3600`, `3600 > b ≥ 0`), an
//! interval (`b in [0, 3600)`, `b ∈ [0, 3600)`, `[0, 3600)`, `(0, 3600)`, `[2025, ∞)`),
//! words (`b less than 3600`, `b is at most 3600`, `k greater than 2025`, `0 to 3600`,
//! `from 0 to 3600`, `between 0 and 3600`). Each end is read as any value is, with its
//! unit (`b < 3600 kg/s`) or as an expression (`b < 2sqrt(900*3600)`).
//!
//! Only text shaped as a range is read here ([`read_range`] is `None` otherwise), so a
//! plain list of values (`0, 3600`) is still read as values.

use super::error::ParseError;
use super::read::{Form, Reading, Value, read};

/// One end of a range as typed.
#[derive(Debug, Clone, PartialEq)]
pub struct End {
    pub value: Value,
    /// `<` or `>` (true), `≤` or `≥` (false), or not said (`0 to 3600`: None).
    pub strict: Option<bool>,
}

/// A range as typed: the quantity it names, if it names one, and its ends (None: no end
/// on that side, as in `b < 3600` or `[2025, ∞)`).
#[derive(Debug, Clone, PartialEq)]
pub struct Range {
    pub name: Option<String>,
    pub lower: Option<End>,
    pub upper: Option<End>,
}

/// The words of an inequality and the sign each stands for, longest first.
const WORDS: &[(&[&str], char)] = &[
    (&["less", "than", "or", "equal", "to"], '≤'),
    (&["smaller", "than", "or", "equal", "to"], '≤'),
    (&["greater", "than", "or", "equal", "to"], '≥'),
    (&["more", "than", "or", "equal", "to"], '≥'),
    (&["larger", "than", "or", "equal", "to"], '≥'),
    (&["no", "more", "than"], '≤'),
    (&["not", "more", "than"], '≤'),
    (&["no", "less", "than"], '≥'),
    (&["not", "less", "than"], '≥'),
    (&["at", "most"], '≤'),
    (&["up", "to"], '≤'),
    (&["at", "least"], '≥'),
    (&["less", "than"], '<'),
    (&["smaller", "than"], '<'),
    (&["lower", "than"], '<'),
    (&["greater", "than"], '>'),
    (&["more", "than"], '>'),
    (&["larger", "than"], '>'),
    (&["higher", "than"], '>'),
    (&["below"], '<'),
    (&["under"], '<'),
    (&["above"], '>'),
    (&["over"], '>'),
];

/// The forms, for a message.
pub const RANGE_FORMS: &str = "0 ≤ b < 3600, b < 3600, [0, 3600) or 0 to 3600";

fn form_error(what: &str) -> ParseError {
    ParseError::new(format!("{what}: write a range as {RANGE_FORMS}"))
}

/// Reads `input` as a range, or None when it is not written as one (no inequality sign,
/// interval or range words in it). `Err` names what could not be read.
pub fn read_range(input: &str) -> Option<Result<Range, ParseError>> {
    let text = input.trim();
    if text.is_empty() || text.chars().count() > super::read::MAX_INPUT_CHARS {
        return None;
    }
    let signed = signs(&words(text));
    if let Some(r) = interval(&signed) {
        return Some(r);
    }
    if signed.contains(['<', '>', '≤', '≥']) {
        return Some(chain(&signed));
    }
    spans(text)
}

/// The text with the words of an inequality put as its sign (`b less than 3600` is
/// `b < 3600`) and `is` left out (`b is at most 3600`).
fn words(text: &str) -> String {
    let ws: Vec<&str> = text.split_whitespace().collect();
    let mut out: Vec<String> = Vec::new();
    let mut i = 0;
    'next: while i < ws.len() {
        for (phrase, sign) in WORDS {
            let n = phrase.len();
            if i + n <= ws.len()
                && ws[i..i + n]
                    .iter()
                    .zip(phrase.iter())
                    .all(|(w, p)| w.eq_ignore_ascii_case(p))
            {
                out.push(sign.to_string());
                i += n;
                continue 'next;
            }
        }
        if !ws[i].eq_ignore_ascii_case("is") {
            out.push(ws[i].to_string());
        }
        i += 1;
    }
    out.join(" ")
}

/// `<=`, `=<`, `>=`, `=>`, `⩽` and `⩾` as `≤` and `≥`.
fn signs(text: &str) -> String {
    text.replace("<=", "≤")
        .replace("=<", "≤")
        .replace(">=", "≥")
        .replace("=>", "≥")
        .replace('⩽', "≤")
        .replace('⩾', "≥")
}

/// Whether `s` names a quantity: a letter, then letters, digits or `_` (`b`, `k`, `ω`,
/// `b_c`), and not a constant a value may be (`pi`, `e`, `i`).
fn is_name(s: &str) -> bool {
    let mut cs = s.chars();
    let first_ok = cs.next().is_some_and(char::is_alphabetic);
    first_ok
        && cs.all(|c| c.is_alphanumeric() || c == '_')
        && !matches!(s.to_lowercase().as_str(), "pi" | "π" | "e" | "i" | "j")
        && !is_infinity(s)
}

fn is_infinity(s: &str) -> bool {
    matches!(
        s.trim()
            .trim_start_matches(['+', '-', '−'])
            .to_lowercase()
            .as_str(),
        "∞" | "inf" | "infinity"
    )
}

/// One end's value: a number, with its unit if typed. `Ok(None)` for ±∞.
fn value(s: &str) -> Result<Option<Value>, ParseError> {
    let s = s.trim();
    if is_infinity(s) {
        return Ok(None);
    }
    if s.is_empty() {
        return Err(form_error("an end of the range is missing"));
    }
    match read(s, Form::Values) {
        Ok(Reading::Values(v)) if v.len() == 1 && v[0].value.im == 0.0 => Ok(v.into_iter().next()),
        Ok(_) => Err(form_error(&format!(
            "'{}' is not one number",
            crate::text::values::cut(s)
        ))),
        Err(e) => Err(ParseError::new(format!(
            "in the range, '{}': {}",
            crate::text::values::cut(s),
            e.message
        ))),
    }
}

/// `b in [0, 3600)`, `b ∈ [0, 3600)`, `[0, 3600)`, `(0, 3600]`, `[2025, ∞)`.
fn interval(text: &str) -> Option<Result<Range, ParseError>> {
    let (name, body) = match text.split_once('∈') {
        Some((n, b)) => (Some(n.trim()), b.trim()),
        None => {
            let mut ws = text.splitn(3, char::is_whitespace);
            match (ws.next(), ws.next(), ws.next()) {
                (Some(n), Some(kw), Some(b)) if kw.eq_ignore_ascii_case("in") => {
                    (Some(n.trim()), b.trim())
                }
                _ => (None, text),
            }
        }
    };
    let open = body.chars().next()?;
    let close = body.chars().last()?;
    if !matches!(open, '[' | '(') || !matches!(close, ']' | ')') || body.chars().count() < 3 {
        return None;
    }
    let inner = &body[open.len_utf8()..body.len() - close.len_utf8()];
    // One comma outside brackets: two ends.
    let mut depth = 0i32;
    let mut commas = Vec::new();
    for (i, c) in inner.char_indices() {
        match c {
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' => depth -= 1,
            ',' | ';' if depth == 0 => commas.push(i),
            _ => {}
        }
        if depth < 0 {
            return None;
        }
    }
    let [at] = commas[..] else {
        return None;
    };
    if let Some(n) = name
        && !is_name(n)
    {
        return Some(Err(form_error(&format!(
            "'{}' names no quantity",
            crate::text::values::cut(n)
        ))));
    }
    let (lo, hi) = (&inner[..at], &inner[at + 1..]);
    Some((|| {
        let lower = value(lo)?.map(|v| End {
            value: v,
            strict: Some(open == '('),
        });
        let upper = value(hi)?.map(|v| End {
            value: v,
            strict: Some(close == ')'),
        });
        Ok(Range {
            name: name.map(str::to_string),
            lower,
            upper,
        })
    })())
}

/// `0 to 3600`, `from 0 to 3600`, `b from 0 to 3600`, `between 0 and 3600`: both ends,
/// with nothing said of whether they belong to the range.
fn spans(text: &str) -> Option<Result<Range, ParseError>> {
    let ws: Vec<&str> = text.split_whitespace().collect();
    let lower: Vec<String> = ws.iter().map(|w| w.to_lowercase()).collect();
    let (name, rest) = match ws.first() {
        Some(n) if is_name(n) && lower.get(1).is_some_and(|w| w == "from" || w == "between") => {
            (Some(n.to_string()), 1)
        }
        _ => (None, 0),
    };
    let (start, sep) = match lower.get(rest).map(String::as_str) {
        Some("between") => (rest + 1, "and"),
        Some("from") => (rest + 1, "to"),
        _ => (rest, "to"),
    };
    let at = (start + 1..ws.len()).find(|&i| lower[i] == sep)?;
    let (lo, hi) = (ws[start..at].join(" "), ws[at + 1..].join(" "));
    if lo.is_empty() || hi.is_empty() || lo.contains(['<', '>', '≤', '≥']) {
        return None;
    }
    Some((|| {
        Ok(Range {
            name,
            lower: value(&lo)?.map(|v| End {
                value: v,
                strict: None,
            }),
            upper: value(&hi)?.map(|v| End {
                value: v,
                strict: None,
            }),
        })
    })())
}

/// An inequality or a chain of two: `b < 3600`, `3600 > b`, `< 3600`, `0 ≤ b < 3600`,
/// `3600 > b ≥ 0`.
fn chain(text: &str) -> Result<Range, ParseError> {
    let mut pieces = Vec::new();
    let mut ops = Vec::new();
    let mut depth = 0i32;
    let mut from = 0;
    for (i, c) in text.char_indices() {
        match c {
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' => depth -= 1,
            '<' | '>' | '≤' | '≥' if depth == 0 => {
                pieces.push(text[from..i].trim());
                ops.push(c);
                from = i + c.len_utf8();
            }
            _ => {}
        }
    }
    pieces.push(text[from..].trim());
    let less = |op: char| matches!(op, '<' | '≤');
    let strict = |op: char| Some(matches!(op, '<' | '>'));
    let end = |s: &str, op: char| -> Result<Option<End>, ParseError> {
        Ok(value(s)?.map(|v| End {
            value: v,
            strict: strict(op),
        }))
    };
    let named = |s: &str| (!s.is_empty() && is_name(s)).then(|| s.to_string());
    match (pieces.as_slice(), ops.as_slice()) {
        // `b < 3600`, `b ≥ 0`.
        ([n, v], [op]) if named(n).is_some() => {
            let e = end(v, *op)?;
            Ok(if less(*op) {
                Range {
                    name: named(n),
                    lower: None,
                    upper: e,
                }
            } else {
                Range {
                    name: named(n),
                    lower: e,
                    upper: None,
                }
            })
        }
        // `0 ≤ b`, `3600 > b`, and `< 3600` with the quantity left out.
        ([v, n], [op]) if named(n).is_some() || (n.is_empty() && !v.is_empty()) => {
            let e = end(v, *op)?;
            let name = named(n);
            Ok(if less(*op) {
                Range {
                    name,
                    lower: e,
                    upper: None,
                }
            } else {
                Range {
                    name,
                    lower: None,
                    upper: e,
                }
            })
        }
        (["", v], [op]) => {
            let e = end(v, *op)?;
            Ok(if less(*op) {
                Range {
                    name: None,
                    lower: None,
                    upper: e,
                }
            } else {
                Range {
                    name: None,
                    lower: e,
                    upper: None,
                }
            })
        }
        // `0 ≤ b < 3600`, `3600 > b ≥ 0`.
        ([a, n, z], [o1, o2]) if named(n).is_some() => {
            if less(*o1) != less(*o2) {
                return Err(form_error(&format!(
                    "the signs of '{}' point different ways",
                    crate::text::values::cut(text)
                )));
            }
            let (first, second) = (end(a, *o1)?, end(z, *o2)?);
            Ok(if less(*o1) {
                Range {
                    name: named(n),
                    lower: first,
                    upper: second,
                }
            } else {
                Range {
                    name: named(n),
                    lower: second,
                    upper: first,
                }
            })
        }
        (_, ops) if ops.len() > 2 => Err(form_error("a range has at most two signs")),
        _ => Err(form_error(&format!(
            "'{}' does not say which quantity the range is of",
            crate::text::values::cut(text)
        ))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// (name, lower, its strictness, upper, its strictness), the ends in SI units.
    type Ends = (
        Option<String>,
        Option<(f64, Option<bool>)>,
        Option<(f64, Option<bool>)>,
    );

    fn ends(s: &str) -> Ends {
        let r = match read_range(s) {
            Some(Ok(r)) => r,
            other => panic!("{s}: {other:?}"),
        };
        let e = |e: &Option<End>| e.as_ref().map(|e| (e.value.value.re, e.strict));
        (r.name.clone(), e(&r.lower), e(&r.upper))
    }

    fn b() -> Option<String> {
        Some("b".into())
    }

    #[test]
    fn inequalities_intervals_and_words_read_as_the_same_range() {
        let both = |lo: Option<bool>, hi: Option<bool>| (b(), Some((0.0, lo)), Some((3600.0, hi)));
        assert_eq!(ends("0 < b < 3600"), both(Some(true), Some(true)));
        assert_eq!(ends("0 <= b < 3600"), both(Some(false), Some(true)));
        assert_eq!(ends("0 ≤ b < 3600"), both(Some(false), Some(true)));
        assert_eq!(ends("0 =< b <= 3600"), both(Some(false), Some(false)));
        assert_eq!(ends("3600 > b ≥ 0"), both(Some(false), Some(true)));
        assert_eq!(ends("b in [0, 3600)"), both(Some(false), Some(true)));
        assert_eq!(ends("b ∈ [0, 3600)"), both(Some(false), Some(true)));
        assert_eq!(ends("b∈[0,3600)"), both(Some(false), Some(true)));
        let unnamed = |r: Ends| (None, r.1, r.2);
        assert_eq!(ends("[0, 3600)"), unnamed(both(Some(false), Some(true))));
        assert_eq!(ends("(0, 3600)"), unnamed(both(Some(true), Some(true))));
        assert_eq!(ends("0 to 3600"), unnamed(both(None, None)));
        assert_eq!(ends("from 0 to 3600"), unnamed(both(None, None)));
        assert_eq!(ends("between 0 and 3600"), unnamed(both(None, None)));
        assert_eq!(ends("b from 0 to 3600"), both(None, None));
        let upper = (b(), None, Some((3600.0, Some(true))));
        assert_eq!(ends("b < 3600"), upper);
        assert_eq!(ends("b less than 3600"), upper);
        assert_eq!(ends("b is less than 3600"), upper);
        assert_eq!(ends("b below 3600"), upper);
        assert_eq!(ends("3600 > b"), upper);
        assert_eq!(ends("< 3600").2, upper.2);
        assert_eq!(ends("b at most 3600").2, Some((3600.0, Some(false))));
        assert_eq!(
            ends("b less than or equal to 3600").2,
            Some((3600.0, Some(false)))
        );
        assert_eq!(ends("b up to 3600").2, Some((3600.0, Some(false))));
        assert_eq!(ends("b > 3600"), (b(), Some((3600.0, Some(true))), None));
        assert_eq!(ends("k greater than 2025").1, Some((2025.0, Some(true))));
        assert_eq!(ends("[2025, ∞)").2, None);
        assert_eq!(ends("k in (-inf, 2025]").1, None);
    }

    #[test]
    fn each_end_is_read_as_a_value_with_its_unit_or_as_an_expression() {
        let (_, lo, hi) = ends("0 kg/s ≤ b < 3600 kg/s");
        assert_eq!((lo.unwrap().0, hi.unwrap().0), (0.0, 3600.0));
        let r = read_range("b < 3600 kg/s").unwrap().unwrap();
        assert!(r.upper.unwrap().value.unit.is_some());
        let (_, _, hi) = ends("b < 2sqrt(900*3600)");
        assert!((hi.unwrap().0 - 3600.0).abs() < 1e-9);
        let (_, _, hi) = ends("0 < b < 3.6e3");
        assert_eq!(hi.unwrap().0, 3600.0);
    }

    #[test]
    fn what_is_no_range_is_left_to_the_value_reader_and_a_broken_range_is_named() {
        for s in [
            "0, 3600",
            "3600",
            "underdamped",
            "-1 ± 2.83i",
            "e^(-t)(A cos(3t))",
            "[3600]",
        ] {
            assert!(read_range(s).is_none(), "{s}: {:?}", read_range(s));
        }
        for (s, says) in [
            ("0 < b > 3600", "point different ways"),
            ("0 < 3600", "which quantity"),
            ("b < ", "missing"),
            ("b < lots", "in the range"),
            ("0 < b < 1 < 2", "at most two signs"),
            ("b < 1, 2", "not one number"),
            ("3x in [0, 1)", "names no quantity"),
        ] {
            let e = match read_range(s) {
                Some(Err(e)) => e.message,
                other => panic!("{s}: {other:?}"),
            };
            assert!(e.contains(says), "{s}: {e}");
        }
    }
}
