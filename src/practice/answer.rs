//! Reading what a student types, and marking it.
//!
//! Accepted forms (case-insensitive, spaces anywhere):
//! - numbers `2.6458`, `.5`, `3e-2`; constants `pi` (`π`), `e`, `i` (or `j`, the imaginary unit);
//! - `+ - * / ^ ( )`, implicit products (`2pi`, `2.83i`, `2 sqrt(7)`, `2√7`), left to
//!   right, so `1/2pi` is π/2; `−`, `×`, `·` and `÷` work too;
//! - functions `sqrt` (`√`), `atan`/`arctan`, `atan2(y, x)`, `sin`, `cos`, `tan`, `exp`,
//!   `ln`, `abs`; `sqrt` of a negative number is imaginary, so `-1 ± sqrt(-8)` is a pair;
//! - angles in degrees as `69.3deg`, `69.3°` (radians otherwise; `rad` is allowed);
//! - several values separated by `,` or `;` (`-1+2.83i, -1-2.83i`), and `a ± b` (also `+-`,
//!   `+/-`) for the two values a + b and a − b;
//! - a damping case by name or by a prefix of at least two letters that fits only one name
//!   (`under`, `crit`, `over`, `unda`; `un` and `und` are ambiguous and refused), and
//!   `none` (or `no`, `no peak`) where a quantity does not exist.
//!
//! Parsing never panics; anything it cannot read comes back as a [`ParseError`] that says
//! which form was expected, and such input is not counted as an attempt.

use num_complex::Complex64;
use serde::{Serialize, Serializer};
use std::f64::consts::PI;
use std::fmt;

/// Longest answer read; anything longer is refused before parsing.
pub const MAX_INPUT_CHARS: usize = 400;
/// Deepest nesting of brackets, signs and powers accepted.
const MAX_DEPTH: usize = 128;

/// A categorical answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Category {
    Undamped,
    Underdamped,
    CriticallyDamped,
    Overdamped,
    /// The quantity does not exist for these parameters (no peak, no oscillation).
    None,
}

impl Category {
    pub const ALL: [Category; 5] = [
        Category::Undamped,
        Category::Underdamped,
        Category::CriticallyDamped,
        Category::Overdamped,
        Category::None,
    ];

    /// The machine name used in JSON: `critically_damped`, `none`.
    pub fn id(self) -> &'static str {
        match self {
            Category::Undamped => "undamped",
            Category::Underdamped => "underdamped",
            Category::CriticallyDamped => "critically_damped",
            Category::Overdamped => "overdamped",
            Category::None => "none",
        }
    }

    /// The words a student reads.
    pub fn label(self) -> &'static str {
        match self {
            Category::CriticallyDamped => "critically damped",
            other => other.id(),
        }
    }

    pub fn from_case(case: crate::model::DampingCase) -> Category {
        use crate::model::DampingCase as D;
        match case {
            D::Undamped => Category::Undamped,
            D::Underdamped => Category::Underdamped,
            D::CriticallyDamped => Category::CriticallyDamped,
            D::Overdamped => Category::Overdamped,
        }
    }

    pub fn is_case(self) -> bool {
        self != Category::None
    }
}

/// The expected answer of a question: numbers in SI units and radians, or a category.
/// Serialises as a JSON array of numbers or as the category's id string.
#[derive(Debug, Clone, PartialEq)]
pub enum Answer {
    Numbers(Vec<f64>),
    Category(Category),
    /// A function of t, typed as an expression (`x_p(t)`, `X(t)`).
    Expression(ExpressionAnswer),
}

/// The expected answer of a question that asks for a function of t.
///
/// The answer is judged on samples: the student's expression is evaluated at `times` and
/// compared with `values`. Where the question allows arbitrary constants (a general
/// solution: A, B, c1, c2 free), `basis` holds the functions those constants multiply,
/// and a student's answer is right when its family is `values + span(basis)`.
#[derive(Debug, Clone, PartialEq)]
pub struct ExpressionAnswer {
    /// The true function as the worked solution writes it, in t, e.g.
    /// `0.3536·cos(2.646t − 1.209)`.
    pub text: String,
    /// Times (s) at which the answer is judged: about two drive periods and the transient.
    pub times: Vec<f64>,
    /// The true function at `times` (m); with free constants, one member of the family.
    pub values: Vec<f64>,
    /// The functions the free constants multiply, each sampled at `times`; empty when
    /// the answer has no free constants.
    pub basis: Vec<Vec<f64>>,
}

impl Serialize for Answer {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Answer::Numbers(v) => v.serialize(s),
            Answer::Category(c) => s.serialize_str(c.id()),
            Answer::Expression(e) => {
                use serde::ser::SerializeMap;
                let samples: Vec<[f64; 2]> = e
                    .times
                    .iter()
                    .zip(&e.values)
                    .map(|(&t, &x)| [t, x])
                    .collect();
                let mut map = s.serialize_map(Some(2))?;
                map.serialize_entry("expression", &e.text)?;
                map.serialize_entry("samples", &samples)?;
                map.end()
            }
        }
    }
}

/// What a student typed, once read.
#[derive(Debug, Clone, PartialEq)]
pub enum Typed {
    /// One or more values (complex in general; most are real).
    Values(Vec<Complex64>),
    Word(Category),
}

/// Input that could not be read, with what form was expected.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseError {
    pub message: String,
}

impl ParseError {
    fn new(message: impl Into<String>) -> ParseError {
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

const FORMS: &str = "write a number (2.646), an expression (sqrt(7), 1/sqrt(8), pi/2, \
                     -1 + 2.83i, 69.3deg), or a word (underdamped, none)";

/// Reads an answer. Never panics.
pub fn parse(input: &str) -> Result<Typed, ParseError> {
    let text = input.trim();
    if text.is_empty() {
        return Err(ParseError::new(format!("nothing typed: {FORMS}")));
    }
    if text.chars().count() > MAX_INPUT_CHARS {
        return Err(ParseError::new(format!(
            "that answer is longer than {MAX_INPUT_CHARS} characters: {FORMS}"
        )));
    }
    match word(text) {
        WordMatch::One(c) => return Ok(Typed::Word(c)),
        WordMatch::Ambiguous(names) => {
            return Err(ParseError::new(format!(
                "'{text}' could mean {}: type a few more letters",
                names.join(" or ")
            )));
        }
        WordMatch::NoWord => {}
    }
    let cleaned = strip_labels(text)?;
    let tokens = lex(&cleaned)?;
    let mut parser = Parser {
        tokens,
        pos: 0,
        depth: 0,
    };
    let values = parser.list()?;
    for v in &values {
        if !(v.re.is_finite() && v.im.is_finite()) {
            return Err(ParseError::new(
                "that expression has no finite value (a division by zero?)",
            ));
        }
    }
    Ok(Typed::Values(values))
}

enum WordMatch {
    One(Category),
    Ambiguous(Vec<&'static str>),
    NoWord,
}

/// Names a student may type for each category, with separators removed.
const WORDS: &[(&str, Category)] = &[
    ("undamped", Category::Undamped),
    ("underdamped", Category::Underdamped),
    ("criticallydamped", Category::CriticallyDamped),
    ("critical", Category::CriticallyDamped),
    ("overdamped", Category::Overdamped),
    ("none", Category::None),
    ("nopeak", Category::None),
    ("noresonance", Category::None),
    ("doesnotexist", Category::None),
];

fn word(text: &str) -> WordMatch {
    let squashed: String = text
        .chars()
        .filter(|c| !matches!(c, ' ' | '-' | '_' | '\t'))
        .flat_map(char::to_lowercase)
        .collect();
    if squashed.is_empty() || !squashed.chars().all(|c| c.is_ascii_lowercase()) {
        return WordMatch::NoWord;
    }
    if let Some(&(_, c)) = WORDS.iter().find(|(w, _)| *w == squashed) {
        return WordMatch::One(c);
    }
    if squashed.len() < 2 {
        return WordMatch::NoWord;
    }
    let mut found: Vec<Category> = Vec::new();
    for &(w, c) in WORDS {
        if w.starts_with(&squashed) && !found.contains(&c) {
            found.push(c);
        }
    }
    match found.as_slice() {
        [] => WordMatch::NoWord,
        [one] => WordMatch::One(*one),
        many => WordMatch::Ambiguous(many.iter().map(|c| c.label()).collect()),
    }
}

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Num(f64),
    Name(Name),
    Plus,
    Minus,
    PlusMinus,
    Star,
    Slash,
    Caret,
    Open,
    Close,
    Comma,
    Root,
    Degree,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Name {
    Pi,
    E,
    I,
    Deg,
    Rad,
    Func(Func),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Func {
    Sqrt,
    Atan,
    Atan2,
    Sin,
    Cos,
    Tan,
    Exp,
    Ln,
    Abs,
}

/// Known names, longest first so that a run of letters splits greedily (`isqrt` = i·sqrt).
const NAMES: &[(&str, Name)] = &[
    ("degrees", Name::Deg),
    ("arctan", Name::Func(Func::Atan)),
    ("degree", Name::Deg),
    ("atan2", Name::Func(Func::Atan2)),
    ("sqrt", Name::Func(Func::Sqrt)),
    ("atan", Name::Func(Func::Atan)),
    ("deg", Name::Deg),
    ("rad", Name::Rad),
    ("sin", Name::Func(Func::Sin)),
    ("cos", Name::Func(Func::Cos)),
    ("tan", Name::Func(Func::Tan)),
    ("exp", Name::Func(Func::Exp)),
    ("abs", Name::Func(Func::Abs)),
    ("pi", Name::Pi),
    ("ln", Name::Func(Func::Ln)),
    ("e", Name::E),
    ("i", Name::I),
    ("j", Name::I),
];

fn lex(text: &str) -> Result<Vec<Tok>, ParseError> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        match c {
            ' ' | '\t' | '\n' | '\r' => i += 1,
            '0'..='9' | '.' => {
                let (value, next) = number(&chars, i)?;
                out.push(Tok::Num(value));
                i = next;
            }
            '+' => {
                // `+-` and `+/-` are typed for ±.
                if chars.get(i + 1) == Some(&'-') || chars.get(i + 1) == Some(&'−') {
                    out.push(Tok::PlusMinus);
                    i += 2;
                } else if chars.get(i + 1) == Some(&'/')
                    && matches!(chars.get(i + 2), Some('-') | Some('−'))
                {
                    out.push(Tok::PlusMinus);
                    i += 3;
                } else {
                    out.push(Tok::Plus);
                    i += 1;
                }
            }
            '-' | '−' | '–' => {
                out.push(Tok::Minus);
                i += 1;
            }
            '±' => {
                out.push(Tok::PlusMinus);
                i += 1;
            }
            '*' | '×' | '·' | '⋅' => {
                out.push(Tok::Star);
                i += 1;
            }
            '/' | '÷' => {
                out.push(Tok::Slash);
                i += 1;
            }
            '^' => {
                out.push(Tok::Caret);
                i += 1;
            }
            '(' | '[' => {
                out.push(Tok::Open);
                i += 1;
            }
            ')' | ']' => {
                out.push(Tok::Close);
                i += 1;
            }
            ',' | ';' => {
                out.push(Tok::Comma);
                i += 1;
            }
            '√' => {
                out.push(Tok::Root);
                i += 1;
            }
            '°' => {
                out.push(Tok::Degree);
                i += 1;
            }
            'π' => {
                out.push(Tok::Name(Name::Pi));
                i += 1;
            }
            '²' => {
                out.push(Tok::Caret);
                out.push(Tok::Num(2.0));
                i += 1;
            }
            c if c.is_alphabetic() => {
                let start = i;
                while i < chars.len() && chars[i].is_alphabetic() {
                    i += 1;
                }
                let mut run: String = chars[start..i]
                    .iter()
                    .flat_map(|c| c.to_lowercase())
                    .collect();
                // `atan2` is the one name with a digit in it.
                if run.ends_with("atan") && chars.get(i) == Some(&'2') {
                    run.push('2');
                    i += 1;
                }
                split_names(&run, &mut out)?;
            }
            other => {
                return Err(ParseError::new(format!(
                    "'{other}' is not part of any answer form: {FORMS}"
                )));
            }
        }
    }
    Ok(out)
}

/// Unit names a student may add out of habit; they get their own message.
const UNIT_WORDS: &[&str] = &["m", "s", "kg", "N", "mm", "cm", "Hz", "ms"];

fn split_names(run: &str, out: &mut Vec<Tok>) -> Result<(), ParseError> {
    let mut rest = run;
    while !rest.is_empty() {
        match NAMES.iter().find(|(n, _)| rest.starts_with(n)) {
            Some(&(n, name)) => {
                out.push(Tok::Name(name));
                rest = &rest[n.len()..];
            }
            None if UNIT_WORDS.contains(&run) => {
                return Err(ParseError::new(format!(
                    "leave out the unit '{run}': the answer is read in the unit the question \
                     names (radians for angles, or write deg)"
                )));
            }
            None => {
                return Err(ParseError::new(format!(
                    "'{run}' is not a name I know: use sqrt, pi, e, i, deg, atan, \
                     or a case (underdamped, critically damped, overdamped, undamped) or none"
                )));
            }
        }
    }
    Ok(())
}

/// A decimal number starting at `start`: digits, an optional point and digits, an
/// optional exponent `e±digits` (only when digits follow, so `2e` is 2·e).
fn number(chars: &[char], start: usize) -> Result<(f64, usize), ParseError> {
    let mut i = start;
    let digits = |i: &mut usize| {
        let from = *i;
        while *i < chars.len() && chars[*i].is_ascii_digit() {
            *i += 1;
        }
        *i - from
    };
    let whole = digits(&mut i);
    let mut frac = 0;
    if i < chars.len() && chars[i] == '.' {
        i += 1;
        frac = digits(&mut i);
    }
    if whole + frac == 0 {
        return Err(ParseError::new(format!(
            "a lone '.' is not a number: {FORMS}"
        )));
    }
    if i < chars.len() && matches!(chars[i], 'e' | 'E') {
        let mut j = i + 1;
        if j < chars.len() && matches!(chars[j], '+' | '-') {
            j += 1;
        }
        if j < chars.len() && chars[j].is_ascii_digit() {
            i = j;
            digits(&mut i);
        }
    }
    if i < chars.len() && chars[i] == '.' {
        return Err(ParseError::new(
            "a number has at most one decimal point (use a point for decimals and a comma \
             between values)",
        ));
    }
    let text: String = chars[start..i].iter().collect();
    match text.parse::<f64>() {
        Ok(v) if v.is_infinite() => Err(ParseError::new(format!(
            "'{text}' is too large to be a number here"
        ))),
        Ok(v) => Ok((v, i)),
        Err(_) => Err(ParseError::new(format!(
            "'{text}' is not a number: {FORMS}"
        ))),
    }
}

/// Labels that fix a value's place in a two-value answer: (label, place).
const PLACED_LABELS: &[(&str, usize)] = &[
    ("c1", 0),
    ("c2", 1),
    ("r1", 0),
    ("r2", 1),
    ("A", 0),
    ("ω", 1),
    ("w", 1),
    ("omega", 1),
];

/// The answer with a label taken off each comma-separated value ("c1 = 0.1128, c2 =
/// -1.58", as the worked solutions write it). A label must start with a letter; one
/// that names a place (c1 first, c2 second, …) must be in that place, so that a value is
/// never read into the wrong slot.
fn strip_labels(text: &str) -> Result<String, ParseError> {
    let parts: Vec<&str> = text.split(',').collect();
    let mut out = Vec::with_capacity(parts.len());
    for (place, part) in parts.iter().enumerate() {
        let part = part.trim();
        let Some((name, value)) = part.split_once('=') else {
            out.push(part.to_string());
            continue;
        };
        let name = name.trim();
        let plain = name.chars().next().is_some_and(char::is_alphabetic)
            && !value.contains('=')
            && name
                .chars()
                .all(|c| c.is_alphanumeric() || "_₀₁₂'".contains(c));
        if !plain {
            out.push(part.to_string());
            continue;
        }
        if let Some(&(_, want)) = PLACED_LABELS.iter().find(|(l, _)| *l == name)
            && parts.len() == 2
            && want != place
        {
            let order = if want == 0 { "first" } else { "second" };
            return Err(ParseError::new(format!(
                "{name} goes {order}: write the values in the order the question asks for"
            )));
        }
        out.push(value.trim().to_string());
    }
    Ok(out.join(", "))
}

struct Parser {
    tokens: Vec<Tok>,
    pos: usize,
    depth: usize,
}

fn real(x: f64) -> Complex64 {
    Complex64::new(x, 0.0)
}

impl Parser {
    fn peek(&self) -> Option<&Tok> {
        self.tokens.get(self.pos)
    }

    fn bump(&mut self) -> Option<Tok> {
        let t = self.tokens.get(self.pos).cloned();
        if t.is_some() {
            self.pos += 1;
        }
        t
    }

    fn enter(&mut self) -> Result<(), ParseError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            Err(ParseError::new(
                "that expression nests too deeply to read: simplify it",
            ))
        } else {
            Ok(())
        }
    }

    fn leave(&mut self) {
        self.depth = self.depth.saturating_sub(1);
    }

    /// values := item (',' item)*
    fn list(&mut self) -> Result<Vec<Complex64>, ParseError> {
        let mut values = self.item()?;
        while self.peek() == Some(&Tok::Comma) {
            self.bump();
            values.extend(self.item()?);
        }
        match self.peek() {
            None => Ok(values),
            Some(Tok::Close) => Err(ParseError::new(
                "there is a ')' without a matching '(': check the brackets",
            )),
            Some(_) => Err(ParseError::new(format!(
                "could not read the end of that answer: {FORMS}"
            ))),
        }
    }

    /// item := ['±'] expr ['±' expr] — one value, or the two values a + b and a − b.
    fn item(&mut self) -> Result<Vec<Complex64>, ParseError> {
        if self.peek() == Some(&Tok::PlusMinus) {
            self.bump();
            let b = self.expr()?;
            return Ok(vec![b, -b]);
        }
        let a = self.expr()?;
        if self.peek() == Some(&Tok::PlusMinus) {
            self.bump();
            let b = self.expr()?;
            return Ok(vec![a + b, a - b]);
        }
        Ok(vec![a])
    }

    /// expr := term (('+' | '-') term)*
    fn expr(&mut self) -> Result<Complex64, ParseError> {
        let mut acc = self.term()?;
        loop {
            match self.peek() {
                Some(Tok::Plus) => {
                    self.bump();
                    acc += self.term()?;
                }
                Some(Tok::Minus) => {
                    self.bump();
                    acc -= self.term()?;
                }
                _ => return Ok(acc),
            }
        }
    }

    /// term := signed (('*' | '/') signed | power)*, the bare `power` being an implicit product.
    fn term(&mut self) -> Result<Complex64, ParseError> {
        let mut acc = self.signed()?;
        loop {
            match self.peek() {
                Some(Tok::Star) => {
                    self.bump();
                    acc *= self.signed()?;
                }
                Some(Tok::Slash) => {
                    self.bump();
                    let d = self.signed()?;
                    acc = divide(acc, d)?;
                }
                Some(Tok::Num(_)) | Some(Tok::Open) | Some(Tok::Root) => {
                    acc *= self.power()?;
                }
                Some(Tok::Name(n)) if !matches!(n, Name::Deg | Name::Rad) => {
                    acc *= self.power()?;
                }
                _ => return Ok(acc),
            }
        }
    }

    /// signed := ('+' | '-') signed | power
    fn signed(&mut self) -> Result<Complex64, ParseError> {
        self.enter()?;
        let result = match self.peek() {
            Some(Tok::Minus) => {
                self.bump();
                self.signed().map(|v| -v)
            }
            Some(Tok::Plus) => {
                self.bump();
                self.signed()
            }
            _ => self.power(),
        };
        self.leave();
        result
    }

    /// power := postfix ('^' signed)?
    fn power(&mut self) -> Result<Complex64, ParseError> {
        let base = self.postfix()?;
        if self.peek() == Some(&Tok::Caret) {
            self.bump();
            self.enter()?;
            let exponent = self.signed();
            self.leave();
            return pow(base, exponent?);
        }
        Ok(base)
    }

    /// postfix := primary ('deg' | '°' | 'rad')*
    fn postfix(&mut self) -> Result<Complex64, ParseError> {
        let mut v = self.primary()?;
        loop {
            match self.peek() {
                Some(Tok::Degree) | Some(Tok::Name(Name::Deg)) => {
                    self.bump();
                    v *= PI / 180.0;
                }
                Some(Tok::Name(Name::Rad)) => {
                    self.bump();
                }
                _ => return Ok(v),
            }
        }
    }

    fn primary(&mut self) -> Result<Complex64, ParseError> {
        self.enter()?;
        let result = self.primary_inner();
        self.leave();
        result
    }

    fn primary_inner(&mut self) -> Result<Complex64, ParseError> {
        match self.bump() {
            Some(Tok::Num(v)) => Ok(real(v)),
            Some(Tok::Name(Name::Pi)) => Ok(real(PI)),
            Some(Tok::Name(Name::E)) => Ok(real(std::f64::consts::E)),
            Some(Tok::Name(Name::I)) => Ok(Complex64::new(0.0, 1.0)),
            Some(Tok::Open) => {
                let v = self.expr()?;
                self.close("(")?;
                Ok(v)
            }
            Some(Tok::Root) => {
                let v = self.postfix()?;
                Ok(sqrt(v))
            }
            Some(Tok::Name(Name::Func(f))) => self.call(f),
            Some(Tok::Name(Name::Deg)) | Some(Tok::Degree) | Some(Tok::Name(Name::Rad)) => Err(
                ParseError::new("a unit (deg, °, rad) goes after a number, as in 69.3deg"),
            ),
            Some(Tok::Close) => Err(ParseError::new(
                "a ')' came where a number was expected: check the brackets",
            )),
            Some(Tok::Comma) | Some(Tok::PlusMinus) => Err(ParseError::new(format!(
                "a value is missing before or after a ',' or '±': {FORMS}"
            ))),
            Some(Tok::Plus) | Some(Tok::Minus) | Some(Tok::Star) | Some(Tok::Slash)
            | Some(Tok::Caret) => Err(ParseError::new(format!(
                "two operators in a row, or one with nothing on its left: {FORMS}"
            ))),
            None => Err(ParseError::new(format!(
                "the answer stops where a number was expected: {FORMS}"
            ))),
        }
    }

    fn close(&mut self, what: &str) -> Result<(), ParseError> {
        match self.bump() {
            Some(Tok::Close) => Ok(()),
            _ => Err(ParseError::new(format!(
                "a '{what}' is not closed: add ')'"
            ))),
        }
    }

    fn call(&mut self, f: Func) -> Result<Complex64, ParseError> {
        if f == Func::Atan2 {
            if self.bump() != Some(Tok::Open) {
                return Err(ParseError::new("write atan2 as atan2(y, x)"));
            }
            let y = self.expr()?;
            if self.bump() != Some(Tok::Comma) {
                return Err(ParseError::new("write atan2 as atan2(y, x)"));
            }
            let x = self.expr()?;
            self.close("atan2(")?;
            if y.im != 0.0 || x.im != 0.0 {
                return Err(ParseError::new("atan2 takes two real numbers"));
            }
            return Ok(real(y.re.atan2(x.re)));
        }
        // `sqrt(7)`, or without brackets `sqrt 7` (then it takes one number or name).
        let arg = if self.peek() == Some(&Tok::Open) {
            self.bump();
            let v = self.expr()?;
            self.close("(")?;
            v
        } else {
            self.postfix()?
        };
        Ok(match f {
            Func::Sqrt => sqrt(arg),
            Func::Atan => {
                if arg.im == 0.0 {
                    real(arg.re.atan())
                } else {
                    arg.atan()
                }
            }
            Func::Sin => arg.sin(),
            Func::Cos => arg.cos(),
            Func::Tan => arg.tan(),
            Func::Exp => arg.exp(),
            Func::Ln => {
                if arg.norm() == 0.0 {
                    return Err(ParseError::new("ln(0) has no value"));
                }
                arg.ln()
            }
            Func::Abs => real(arg.norm()),
            Func::Atan2 => real(f64::NAN),
        })
    }
}

fn sqrt(v: Complex64) -> Complex64 {
    if v.im == 0.0 && v.re >= 0.0 {
        real(v.re.sqrt())
    } else if v.im == 0.0 {
        Complex64::new(0.0, (-v.re).sqrt())
    } else {
        v.sqrt()
    }
}

fn divide(a: Complex64, b: Complex64) -> Result<Complex64, ParseError> {
    if b.norm() == 0.0 {
        return Err(ParseError::new("that expression divides by zero"));
    }
    if a.im == 0.0 && b.im == 0.0 {
        return Ok(real(a.re / b.re));
    }
    Ok(a / b)
}

fn pow(base: Complex64, exponent: Complex64) -> Result<Complex64, ParseError> {
    if base.im == 0.0 && exponent.im == 0.0 {
        let (b, x) = (base.re, exponent.re);
        if b >= 0.0 {
            if b == 0.0 && x < 0.0 {
                return Err(ParseError::new(
                    "that expression divides by zero (0 to a negative power)",
                ));
            }
            return Ok(real(b.powf(x)));
        }
        if x.fract() == 0.0 && x.abs() <= 1024.0 {
            return Ok(real(b.powi(x as i32)));
        }
    }
    if base.norm() == 0.0 {
        return if exponent.re > 0.0 {
            Ok(real(0.0))
        } else {
            Err(ParseError::new("0 to that power has no value"))
        };
    }
    Ok(base.powc(exponent))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one(s: &str) -> Complex64 {
        match parse(s) {
            Ok(Typed::Values(v)) if v.len() == 1 => v[0],
            other => panic!("{s}: {other:?}"),
        }
    }

    fn near(a: Complex64, re: f64, im: f64) -> bool {
        (a.re - re).abs() < 1e-12 && (a.im - im).abs() < 1e-12
    }

    #[test]
    fn numbers_and_expressions() {
        assert!(near(one("2.6458"), 2.6458, 0.0));
        assert!(near(one("sqrt(7)"), 7f64.sqrt(), 0.0));
        assert!(near(one("1/sqrt(8)"), 1.0 / 8f64.sqrt(), 0.0));
        assert!(near(one("pi/2"), PI / 2.0, 0.0));
        assert!(near(one("69.3deg"), 69.3f64.to_radians(), 0.0));
        assert!(near(one("69.3°"), 69.3f64.to_radians(), 0.0));
        assert!(near(one("-1 + 2.83i"), -1.0, 2.83));
        assert!(near(one("2^3^2"), 512.0, 0.0));
        assert!(near(one("-2^2"), -4.0, 0.0));
        assert!(near(one("2pi"), 2.0 * PI, 0.0));
        assert!(near(one("1/2pi"), PI / 2.0, 0.0));
        assert!(near(one("2√7"), 2.0 * 7f64.sqrt(), 0.0));
        assert!(near(one("√(7)/2"), 7f64.sqrt() / 2.0, 0.0));
        assert!(near(one("3e-2"), 0.03, 0.0));
        assert!(near(one("2e"), 2.0 * std::f64::consts::E, 0.0));
        assert!(near(one("e^2"), std::f64::consts::E.powi(2), 0.0));
        assert!(near(one("isqrt(8)"), 0.0, 8f64.sqrt()));
        assert!(near(one("sqrt(-8)"), 0.0, 8f64.sqrt()));
        assert!(near(one("arctan(sqrt 7)"), 7f64.sqrt().atan(), 0.0));
        assert!(near(one("atan2(2, -2)"), 0.75 * PI, 0.0));
        assert!(near(one("(1 + 2) * 3 − 1"), 8.0, 0.0));
        assert!(near(one(".5"), 0.5, 0.0));
    }

    /// An answer written the way the worked solution writes it reads as its numbers; a
    /// label in the wrong place, or a unit, is refused with a reason, never misread.
    #[test]
    fn labels_are_read_past_and_units_refused() {
        let Ok(Typed::Values(v)) = parse("c1=0.1128, c2=-1.58") else {
            panic!()
        };
        assert!(near(v[0], 0.1128, 0.0) && near(v[1], -1.58, 0.0));
        let Ok(Typed::Values(v)) = parse("r1 = -1 + 2.83i, r2 = -1 - 2.83i") else {
            panic!()
        };
        assert!(near(v[0], -1.0, 2.83) && near(v[1], -1.0, -2.83));
        assert!(near(one("ω0 = sqrt(7)"), 7f64.sqrt(), 0.0));
        assert!(near(one("atan2(2, -2)"), 0.75 * PI, 0.0));
        let e = parse("ω = 5, A = 0.3").unwrap_err().to_string();
        assert!(e.contains("goes second"), "{e}");
        let e = parse("c2 = 1, c1 = 2").unwrap_err().to_string();
        assert!(e.contains("goes second"), "{e}");
        assert!(parse("1 = 2").is_err());
        assert!(parse("x = y = 2").is_err());
        for unit in ["0.0308 m", "4 s", "2 kg"] {
            let e = parse(unit).unwrap_err().to_string();
            assert!(e.contains("leave out the unit"), "{unit}: {e}");
        }
    }

    #[test]
    fn a_number_too_large_says_so() {
        let e = parse("1e400").unwrap_err().to_string();
        assert!(e.contains("too large"), "{e}");
    }

    #[test]
    fn several_values() {
        let Ok(Typed::Values(v)) = parse("-1+2.83i, -1-2.83i") else {
            panic!()
        };
        assert_eq!(v.len(), 2);
        assert!(near(v[1], -1.0, -2.83));
        for s in [
            "-1 ± 2.83i",
            "-1 +- 2.83i",
            "-1 +/- 2.83i",
            "-1 ± sqrt(-8.0089)",
        ] {
            let Ok(Typed::Values(v)) = parse(s) else {
                panic!("{s}")
            };
            assert_eq!(v.len(), 2, "{s}");
            assert!((v[0] - Complex64::new(-1.0, 2.83)).norm() < 1e-4, "{s}");
            assert!((v[1] - Complex64::new(-1.0, -2.83)).norm() < 1e-4, "{s}");
        }
        let Ok(Typed::Values(v)) = parse("±3i") else {
            panic!()
        };
        assert!(near(v[0], 0.0, 3.0) && near(v[1], 0.0, -3.0));
    }

    #[test]
    fn words_and_prefixes() {
        let w = |s: &str| match parse(s) {
            Ok(Typed::Word(c)) => c,
            other => panic!("{s}: {other:?}"),
        };
        assert_eq!(w("underdamped"), Category::Underdamped);
        assert_eq!(w("Under"), Category::Underdamped);
        assert_eq!(w("crit"), Category::CriticallyDamped);
        assert_eq!(w("critically damped"), Category::CriticallyDamped);
        assert_eq!(w("critically_damped"), Category::CriticallyDamped);
        assert_eq!(w("over"), Category::Overdamped);
        assert_eq!(w("unda"), Category::Undamped);
        assert_eq!(w("none"), Category::None);
        assert_eq!(w("No peak"), Category::None);
        for s in ["un", "und"] {
            let err = parse(s).unwrap_err();
            assert!(err.message.contains("undamped or underdamped"), "{err}");
        }
    }

    #[test]
    fn garbage_says_what_form_is_expected() {
        for s in [
            "", "   ", "abc", "2 +", "(2", "2)", "1.2.3", "sqrt(", "*3", "5 % 2", "1/0", "deg",
            "0^-1", "ln(0)", ",", "2,,3",
        ] {
            let err = parse(s).unwrap_err();
            assert!(!err.message.is_empty(), "{s}");
        }
        assert!(parse("abc").unwrap_err().message.contains("sqrt"));
        assert!(parse("2 +").unwrap_err().message.contains("2.646"));
        assert!(parse(&"(".repeat(1000)).is_err());
        assert!(parse(&"-".repeat(300)).is_err());
        assert!(parse(&format!("{}1{}", "(".repeat(40), ")".repeat(40))).is_ok());
    }
}
