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
    /// For a number, its significant figures as typed (`2.63` 3, `0.0854` 3, `3600` 4).
    pub(super) figures: Option<u8>,
}

/// How text is split into tokens.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(super) struct Lexing {
    /// A function of t: free constants and t.
    pub(super) function: bool,
    /// `3,600` and `3 600` are one number (a thousands separator), not two values.
    pub(super) thousands: bool,
    /// The quantities of the wing (b, m, k, p, ω0, ζ …) as names, for a reason such as
    /// b² < 4mk.
    pub(super) symbols: bool,
}

/// Tokens, and the numbers read with a thousands separator, as typed (`3,600`).
pub(super) struct Lexed {
    pub(super) tokens: Vec<Tok>,
    pub(super) grouped: Vec<String>,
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
    /// The real part, `Re(…)`, as the exponential response formula writes x_p.
    Re,
    Im,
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
            Func::Re => "Re",
            Func::Im => "Im",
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

pub(super) fn lex(text: &str, how: Lexing) -> Result<Lexed, ParseError> {
    let function = how.function || how.symbols;
    let chars: Vec<char> = text.chars().collect();
    let mut out: Vec<Tok> = Vec::new();
    let mut grouped = Vec::new();
    let mut i = 0;
    let mut space = false;
    while i < chars.len() {
        let c = chars[i];
        let push = |out: &mut Vec<Tok>, t: T, space: &mut bool| {
            out.push(Tok {
                t,
                space: *space,
                figures: None,
            });
            *space = false;
        };
        if c.is_whitespace() {
            space = true;
            i += 1;
            continue;
        }
        if let Some((name, next)) = label_at(&chars, i).filter(|_| !how.symbols) {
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
        if (c.is_alphabetic() || c == '/' || c == '°' || c == '˚')
            && let Some((u, next)) = unit_at(&chars, i)
        {
            push(&mut out, T::Unit(u), &mut space);
            i = next;
            continue;
        }
        match c {
            '0'..='9' | '.' => {
                let (value, next, figures, group) = number(&chars, i, how.thousands)?;
                out.push(Tok {
                    t: T::Num(value),
                    space,
                    figures: Some(figures),
                });
                space = false;
                if group {
                    grouped.push(chars[i..next].iter().collect());
                }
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
                    figures: None,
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
                if how.symbols {
                    i = start + symbol_names(&chars[start..], &mut out, &mut space)?;
                } else if function {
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
    Ok(Lexed {
        tokens: out,
        grouped,
    })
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
                    figures: None,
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
        // `Re(…)` and `Im(…)` with their bracket: `Re^(−t)` is R·e^(−t).
        let part = ["real", "re", "imag", "im"]
            .into_iter()
            .find(|w| rest.starts_with(w) && matches!(chars.get(used + w.len()), Some('(' | '[')));
        let (t, n) = if let Some(w) = part {
            let f = if w.starts_with('r') {
                Func::Re
            } else {
                Func::Im
            };
            (T::Name(Name::Func(f)), w.len())
        } else if let Some(&(n, name)) = long {
            // `atan2`: the digit is part of the name.
            if n == "atan" && chars.get(used + 4) == Some(&'2') {
                (T::Name(Name::Func(Func::Atan2)), 5)
            } else {
                (T::Name(name), n.chars().count())
            }
        } else if let Some(w) = ["phi", "theta", "delta"]
            .into_iter()
            .find(|w| rest.starts_with(w))
        {
            // φ, θ, δ spelt out.
            let symbol = match w {
                "phi" => "φ",
                "theta" => "θ",
                _ => "δ",
            };
            (T::Const(symbol.to_string()), w.len())
        } else if ('A'..='D').contains(&first)
            || matches!(first, 'R' | 'K' | 'd' | 'δ' | 'φ' | 'ϕ' | 'θ')
            || (matches!(first, 'c' | 'C' | 'k' | 'K') && digits > 0)
        {
            let text: String = chars[used..used + 1 + digits].iter().collect();
            let text = if text == "ϕ" { "φ".to_string() } else { text };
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
        out.push(Tok {
            t,
            space: *space,
            figures: None,
        });
        *space = false;
        used += n;
    }
    Ok(used.max(1))
}

/// The quantities a reason may name, each with its spellings, longest first where one
/// starts another: `b² < 4mk`, `ζ < 1`, `p < ω0`, `b < b_c`.
const SYMBOLS: &[(&str, &str)] = &[
    ("omega_0", "ω0"),
    ("omega0", "ω0"),
    ("omega_n", "ω0"),
    ("omegan", "ω0"),
    ("omega_d", "ω_d"),
    ("omegad", "ω_d"),
    ("omega_r", "ω_r"),
    ("omegar", "ω_r"),
    ("omega", "ω"),
    ("ω_0", "ω0"),
    ("ω0", "ω0"),
    ("ω₀", "ω0"),
    ("ωₒ", "ω0"),
    ("ω_n", "ω0"),
    ("ωn", "ω0"),
    ("ω_d", "ω_d"),
    ("ωd", "ω_d"),
    ("ω_r", "ω_r"),
    ("ωr", "ω_r"),
    ("ω", "ω"),
    ("w_0", "ω0"),
    ("w0", "ω0"),
    ("w_n", "ω0"),
    ("wn", "ω0"),
    ("w_d", "ω_d"),
    ("wd", "ω_d"),
    ("w_r", "ω_r"),
    ("wr", "ω_r"),
    ("zeta", "ζ"),
    ("ζ", "ζ"),
    ("b_crit", "b_c"),
    ("b_c", "b_c"),
    ("bc", "b_c"),
    ("c_c", "b_c"),
    ("discriminant", "Δ"),
    ("disc", "Δ"),
    ("Δ", "Δ"),
    ("b", "b"),
    ("c", "b"),
    ("m", "m"),
    ("k", "k"),
    ("p", "p"),
    ("w", "ω"),
];

/// Splits a run of letters in a reason into names (sqrt, pi) and the wing's quantities
/// (each a free constant named by its symbol: `4mk` is 4·m·k). Returns how many
/// characters it used.
fn symbol_names(chars: &[char], out: &mut Vec<Tok>, space: &mut bool) -> Result<usize, ParseError> {
    let mut used = 0;
    let letter = |c: char| c.is_alphabetic() || matches!(c, '_' | '₀' | 'ₒ');
    while used < chars.len() && letter(chars[used]) {
        let rest: String = chars[used..]
            .iter()
            .take_while(|&&c| letter(c) || c.is_ascii_digit())
            .flat_map(|c| c.to_lowercase())
            .collect();
        let long = NAMES
            .iter()
            .find(|(n, _)| n.len() > 1 && rest.starts_with(n));
        let (t, n) = if let Some(&(n, name)) = long {
            (T::Name(name), n.chars().count())
        } else if let Some(&(spelling, symbol)) = SYMBOLS
            .iter()
            .find(|(s, _)| rest.starts_with(&s.to_lowercase()))
        {
            (T::Const(symbol.to_string()), spelling.chars().count())
        } else {
            let run: String = chars[used..].iter().take_while(|&&c| letter(c)).collect();
            return Err(ParseError::new(format!(
                "'{run}' is not a quantity I know in a reason: use b, m, k, p, ω0, ζ"
            )));
        };
        out.push(Tok {
            t,
            space: *space,
            figures: None,
        });
        *space = false;
        used += n;
    }
    Ok(used.max(1))
}

/// A decimal number starting at `start`: digits, an optional point and digits, an
/// optional exponent `e±digits` (only when digits follow, so `2e` is 2·e). With
/// `thousands`, groups of three digits after a comma or a single space continue the
/// whole part (`3,600`, `12 345.6`). Returns the value, where it ends, its significant
/// figures, and whether it was grouped.
fn number(
    chars: &[char],
    start: usize,
    thousands: bool,
) -> Result<(f64, usize, u8, bool), ParseError> {
    let mut i = start;
    let digits = |i: &mut usize| {
        let from = *i;
        while *i < chars.len() && chars[*i].is_ascii_digit() {
            *i += 1;
        }
        *i - from
    };
    let mut text = String::new();
    let whole = digits(&mut i);
    text.extend(&chars[start..i]);
    let mut group = false;
    if thousands && (1..=3).contains(&whole) && chars[start] != '0' {
        // The separator of the first group is the separator of them all.
        let sep = chars.get(i).copied();
        let is_sep =
            |c: char| c == ',' || c == ' ' || c == '\u{2009}' || c == '\u{202f}' || c == '\u{a0}';
        if let Some(sep) = sep.filter(|&c| is_sep(c)) {
            loop {
                let three = (1..=3).all(|k| chars.get(i + k).is_some_and(|c| c.is_ascii_digit()));
                let ends = !chars.get(i + 4).is_some_and(|c| c.is_ascii_digit());
                if chars.get(i) == Some(&sep) && three && ends {
                    text.extend(&chars[i + 1..i + 4]);
                    i += 4;
                    group = true;
                } else {
                    break;
                }
            }
        }
    }
    let mut frac = 0;
    if i < chars.len() && chars[i] == '.' {
        let from = i;
        i += 1;
        frac = digits(&mut i);
        text.extend(&chars[from..i]);
    }
    if whole + frac == 0 {
        return Err(ParseError::new(format!(
            "a lone '.' is not a number: {FORMS}"
        )));
    }
    // Significant figures: every digit after the leading zeros.
    let figures = {
        let ds: Vec<char> = text.chars().filter(char::is_ascii_digit).collect();
        let lead = ds.iter().take_while(|&&c| c == '0').count();
        u8::try_from((ds.len() - lead).max(1)).unwrap_or(u8::MAX)
    };
    if i < chars.len() && matches!(chars[i], 'e' | 'E') {
        let mut j = i + 1;
        if j < chars.len() && matches!(chars[j], '+' | '-') {
            j += 1;
        }
        if j < chars.len() && chars[j].is_ascii_digit() {
            let from = i;
            i = j;
            digits(&mut i);
            text.extend(&chars[from..i]);
        }
    }
    if i < chars.len() && chars[i] == '.' {
        return Err(ParseError::new(
            "a number has at most one decimal point (use a point for decimals and a comma \
             between values)",
        ));
    }
    match text.parse::<f64>() {
        Ok(v) if v.is_infinite() => Err(ParseError::new(format!(
            "'{text}' is too large to be a number here"
        ))),
        Ok(v) => Ok((v, i, figures, group)),
        Err(_) => Err(ParseError::new(format!(
            "'{text}' is not a number: {FORMS}"
        ))),
    }
}
