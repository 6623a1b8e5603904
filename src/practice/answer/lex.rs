//! Splitting typed text into tokens: numbers, names, units, labels, operators.

use super::error::{FORMS, FUNCTION_FORMS, ParseError};
use super::units::{Unit, unit_at};

#[derive(Debug, Clone, PartialEq)]
pub(super) enum T {
    Num(f64),
    Name(Name),
    /// The variable t.
    Var,
    /// A free constant, by its index in the parser's list (filled in by the parser).
    Const(String),
    Unit(Unit),
    Label(String),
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
}

/// A token, and whether white space came before it.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Tok {
    pub(super) t: T,
    pub(super) space: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Name {
    Pi,
    E,
    I,
    Func(Func),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Func {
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

impl Func {
    pub(super) fn name(self) -> &'static str {
        match self {
            Func::Sqrt => "sqrt",
            Func::Atan => "atan",
            Func::Atan2 => "atan2",
            Func::Sin => "sin",
            Func::Cos => "cos",
            Func::Tan => "tan",
            Func::Exp => "exp",
            Func::Ln => "ln",
            Func::Abs => "abs",
        }
    }
}

/// Known names, longest first so that a run of letters splits greedily (`isqrt` = i·sqrt).
const NAMES: &[(&str, Name)] = &[
    ("arctan", Name::Func(Func::Atan)),
    ("atan2", Name::Func(Func::Atan2)),
    ("sqrt", Name::Func(Func::Sqrt)),
    ("atan", Name::Func(Func::Atan)),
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

/// A character that may continue a label (`c1`, `ω_r`, `x_p`, `ω₀`).
fn label_char(c: char) -> bool {
    c.is_alphanumeric() || "_₀₁₂'′".contains(c)
}

/// A label at `chars[i..]`: a name (optionally `(t)`), spaces and one `=`. Returns the
/// name and where the value after it starts.
fn label_at(chars: &[char], i: usize) -> Option<(String, usize)> {
    if !chars.get(i).is_some_and(|c| c.is_alphabetic()) {
        return None;
    }
    let mut j = i;
    while chars.get(j).is_some_and(|&c| label_char(c)) {
        j += 1;
    }
    let name: String = chars[i..j].iter().collect();
    if chars.get(j) == Some(&'(')
        && chars.get(j + 1) == Some(&'t')
        && chars.get(j + 2) == Some(&')')
    {
        j += 3;
    }
    while chars.get(j).is_some_and(|c| c.is_whitespace()) {
        j += 1;
    }
    (chars.get(j) == Some(&'=') && chars.get(j + 1) != Some(&'=')).then_some((name, j + 1))
}

pub(super) fn lex(text: &str, function: bool) -> Result<Vec<Tok>, ParseError> {
    let chars: Vec<char> = text.chars().collect();
    let mut out: Vec<Tok> = Vec::new();
    let mut i = 0;
    let mut space = false;
    while i < chars.len() {
        let c = chars[i];
        let push = |out: &mut Vec<Tok>, t: T, space: &mut bool| {
            out.push(Tok { t, space: *space });
            *space = false;
        };
        if c.is_whitespace() {
            space = true;
            i += 1;
            continue;
        }
        if let Some((name, next)) = label_at(&chars, i) {
            push(&mut out, T::Label(name), &mut space);
            i = next;
            continue;
        }
        // `1/s` after a value is a unit, not a new value 1 divided by seconds.
        let per_second = c == '1'
            && chars.get(i + 1) == Some(&'/')
            && out.last().is_some_and(|t| {
                matches!(
                    t.t,
                    T::Num(_) | T::Close | T::Name(Name::Pi | Name::E | Name::I)
                )
            });
        if per_second && let Some((u, next)) = unit_at(&chars, i + 1) {
            push(&mut out, T::Unit(u), &mut space);
            i = next;
            continue;
        }
        if (c.is_alphabetic() || c == '/' || c == '°')
            && let Some((u, next)) = unit_at(&chars, i)
        {
            push(&mut out, T::Unit(u), &mut space);
            i = next;
            continue;
        }
        match c {
            '0'..='9' | '.' => {
                let (value, next) = number(&chars, i)?;
                push(&mut out, T::Num(value), &mut space);
                i = next;
            }
            '+' => {
                // `+-` and `+/-` are typed for ±.
                if matches!(chars.get(i + 1), Some('-') | Some('−')) {
                    push(&mut out, T::PlusMinus, &mut space);
                    i += 2;
                } else if chars.get(i + 1) == Some(&'/')
                    && matches!(chars.get(i + 2), Some('-') | Some('−'))
                {
                    push(&mut out, T::PlusMinus, &mut space);
                    i += 3;
                } else {
                    push(&mut out, T::Plus, &mut space);
                    i += 1;
                }
            }
            '-' | '−' | '–' => {
                push(&mut out, T::Minus, &mut space);
                i += 1;
            }
            '±' => {
                push(&mut out, T::PlusMinus, &mut space);
                i += 1;
            }
            '*' | '×' | '·' | '⋅' => {
                push(&mut out, T::Star, &mut space);
                i += 1;
            }
            '/' | '÷' => {
                push(&mut out, T::Slash, &mut space);
                i += 1;
            }
            '^' => {
                push(&mut out, T::Caret, &mut space);
                i += 1;
            }
            '(' | '[' | '{' => {
                push(&mut out, T::Open, &mut space);
                i += 1;
            }
            ')' | ']' | '}' => {
                push(&mut out, T::Close, &mut space);
                i += 1;
            }
            ',' | ';' => {
                push(&mut out, T::Comma, &mut space);
                i += 1;
            }
            '√' => {
                push(&mut out, T::Root, &mut space);
                i += 1;
            }
            'π' => {
                push(&mut out, T::Name(Name::Pi), &mut space);
                i += 1;
            }
            '²' | '³' => {
                push(&mut out, T::Caret, &mut space);
                out.push(Tok {
                    t: T::Num(if c == '²' { 2.0 } else { 3.0 }),
                    space: false,
                });
                i += 1;
            }
            '=' => {
                return Err(ParseError::new(
                    "'=' goes after a label, as in c1 = 0.5: check what comes before it",
                ));
            }
            c if c.is_alphabetic() => {
                let start = i;
                while i < chars.len() && chars[i].is_alphabetic() {
                    i += 1;
                }
                let run: String = chars[start..i].iter().collect();
                // `atan2` is the one name with a digit in it.
                let mut lower: String = run.chars().flat_map(char::to_lowercase).collect();
                if lower.ends_with("atan") && chars.get(i) == Some(&'2') {
                    lower.push('2');
                    i += 1;
                }
                if function {
                    i = start + function_names(&chars[start..], &mut out, &mut space)?;
                } else {
                    split_names(&run, &lower, &mut out, &mut space)?;
                }
            }
            other => {
                let forms = if function { FUNCTION_FORMS } else { FORMS };
                return Err(ParseError::new(format!(
                    "'{other}' is not part of any answer form: {forms}"
                )));
            }
        }
    }
    Ok(out)
}

fn unknown_name(run: &str) -> ParseError {
    ParseError::new(format!(
        "'{run}' is not a name I know: use sqrt, pi, e, i, deg, atan, a unit (m, rad/s), \
         or a case (underdamped, critically damped, overdamped, undamped) or none"
    ))
}

fn split_names(
    run: &str,
    lower: &str,
    out: &mut Vec<Tok>,
    space: &mut bool,
) -> Result<(), ParseError> {
    let mut rest = lower;
    if rest == "t" {
        return Err(ParseError::new(
            "this answer is a number, not a function of t: work out its value",
        ));
    }
    while !rest.is_empty() {
        match NAMES.iter().find(|(n, _)| rest.starts_with(n)) {
            Some(&(n, name)) => {
                out.push(Tok {
                    t: T::Name(name),
                    space: *space,
                });
                *space = false;
                rest = &rest[n.len()..];
            }
            None => return Err(unknown_name(run)),
        }
    }
    Ok(())
}

/// Splits a run of letters in a function of t into names, `t` and free constants: a
/// name of two or more letters first (`cos`, `Cos`, `pi`), then a constant (`A`–`D`, or
/// c, C, k, K with digits: `c1`), then `t`, then `e`, `i`, `j`. Returns how many
/// characters it used (a constant takes the digits after it).
fn function_names(
    chars: &[char],
    out: &mut Vec<Tok>,
    space: &mut bool,
) -> Result<usize, ParseError> {
    let mut used = 0;
    while used < chars.len() && chars[used].is_alphabetic() {
        let rest: String = chars[used..]
            .iter()
            .take_while(|c| c.is_alphabetic())
            .flat_map(|c| c.to_lowercase())
            .collect();
        let first = chars[used];
        let digits = chars[used + 1..]
            .iter()
            .take_while(|c| c.is_ascii_digit())
            .count();
        let long = NAMES
            .iter()
            .find(|(n, _)| n.len() > 1 && rest.starts_with(n));
        let (t, n) = if let Some(&(n, name)) = long {
            // `atan2`: the digit is part of the name.
            if n == "atan" && chars.get(used + 4) == Some(&'2') {
                (T::Name(Name::Func(Func::Atan2)), 5)
            } else {
                (T::Name(name), n.chars().count())
            }
        } else if ('A'..='D').contains(&first)
            || (matches!(first, 'c' | 'C' | 'k' | 'K') && digits > 0)
        {
            let text: String = chars[used..used + 1 + digits].iter().collect();
            (T::Const(text), 1 + digits)
        } else if first == 't' {
            (T::Var, 1)
        } else if let Some(&(_, name)) = NAMES
            .iter()
            .find(|(n, _)| n.len() == 1 && rest.starts_with(n))
        {
            (T::Name(name), 1)
        } else {
            let run: String = chars[used..]
                .iter()
                .take_while(|c| c.is_alphabetic())
                .collect();
            return Err(ParseError::new(format!(
                "'{run}' is not a name I know here: {FUNCTION_FORMS}"
            )));
        };
        out.push(Tok { t, space: *space });
        *space = false;
        used += n;
    }
    Ok(used.max(1))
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
