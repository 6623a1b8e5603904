//! Plain text: word wrapping by display width, and ASCII transliteration; the width a
//! text output wraps to; and ([`values`]) the rules every numeric flag's text obeys.

pub mod values;

use std::io::IsTerminal;
use unicode_width::UnicodeWidthStr;

/// Narrowest and widest --width the text outputs accept.
pub const MIN_TEXT_WIDTH: u16 = 20;
pub const MAX_TEXT_WIDTH: u16 = 1000;

/// Width of the text when stdout is not a terminal and no --width was given.
pub const PIPE_WIDTH: usize = 80;

/// The width a text output wraps to: --width if given; else the terminal's width when
/// stdout is one, else 80.
pub fn output_width(flag: Option<u16>) -> usize {
    let cols = match flag {
        Some(w) => w,
        None if std::io::stdout().is_terminal() => ratatui::crossterm::terminal::size()
            .map_or(PIPE_WIDTH as u16, |(w, _)| w)
            .clamp(MIN_TEXT_WIDTH, MAX_TEXT_WIDTH),
        None => PIPE_WIDTH as u16,
    };
    usize::from(cols)
}

/// Text from outside the program (a file, a path, an answer, an error message) made safe
/// for a terminal, a page or JSON: every character that could act instead of being read
/// is shown as a visible escape, as `less` and `cat -v` show them. That is every control
/// character but newline and tab (C0, DEL and the C1 range, which can start escape
/// sequences that set the clipboard, retitle the window or hide text) — `^[` for ESC, `^G`
/// for BEL, `^?` for DEL, `<U+009B>` for a C1 control — and the bidirectional embeddings,
/// overrides and isolates (U+202A–U+202E, U+2066–U+2069), which reorder the text around
/// them so that it reads other than it is: `<U+202E>`.
///
/// The one sanitiser: every string from outside goes through it on its way out.
pub fn sanitize(s: &str) -> String {
    if !s.chars().any(acts) {
        return s.to_string();
    }
    let mut out = String::with_capacity(s.len() + 8);
    for c in s.chars() {
        if acts(c) {
            out.push_str(&shown(c));
        } else {
            out.push(c);
        }
    }
    out
}

/// Whether [`sanitize`] shows `c` as an escape: a control character other than newline
/// and tab, or a bidirectional control.
pub fn acts(c: char) -> bool {
    (c.is_control() && c != '\n' && c != '\t') || is_bidi_control(c)
}

/// The bidirectional embeddings and overrides (U+202A–U+202E) and isolates
/// (U+2066–U+2069).
pub fn is_bidi_control(c: char) -> bool {
    matches!(c, '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}')
}

/// How [`sanitize`] shows one character that [`acts`]: `^[`, `^?`, `<U+202E>`.
pub fn shown(c: char) -> String {
    match c {
        '\u{0}'..='\u{1f}' => format!("^{}", char::from(c as u8 + 0x40)),
        '\u{7f}' => "^?".to_string(),
        c if acts(c) => format!("<U+{:04X}>", u32::from(c)),
        c => c.to_string(),
    }
}

/// Display width of `s` in terminal columns.
pub fn width(s: &str) -> usize {
    UnicodeWidthStr::width(s)
}

/// The no-break space: a lesson file writes it (U+00A0) where a line must not break.
pub const NBSP: char = '\u{a0}';

/// Word wrap to `cols` display columns (textwrap, by unicode width), for the screen and
/// for `--print` alike. A line never breaks where a reader would stumble:
/// - at a no-break space (U+00A0) written in the text;
/// - between a number and its unit (`9 s⁻²`, `0.3536 m`, `1800 kg/s`);
/// - inside a short formula: around an operator (`x + y`, `p² − ω0²`, `ω0 = 3`) and
///   inside a short bracket (`L[u + v]`), as long as the formula takes at most half a
///   line;
/// - inside a word (`x''`, `e^(−pt)`), unless the word alone is wider than the line.
///
/// Runs of whitespace (newlines too) count as one space.
pub fn wrap(text: &str, cols: usize) -> Vec<String> {
    let cols = cols.max(1);
    let glued = glue(text, cols);
    let options = textwrap::Options::new(cols)
        .word_separator(textwrap::WordSeparator::AsciiSpace)
        .word_splitter(textwrap::WordSplitter::NoHyphenation)
        .break_words(true);
    textwrap::wrap(&glued, options)
        .into_iter()
        .map(|l| l.replace(NBSP, " ").trim_end().to_string())
        .filter(|l| !l.is_empty())
        .collect()
}

/// Units a number may carry in the lessons, in Unicode and in ASCII spelling.
const UNITS: &[&str] = &[
    "kg", "kg/s", "N", "N/m", "m", "m/s", "m/s²", "m/s^2", "s", "s⁻¹", "s⁻²", "s⁻³", "s^-1",
    "s^-2", "s^-3", "rad", "rad/s", "Hz", "cm", "mm", "J", "W", "%", "°", "deg", "N·s/m", "1/s",
    "1/s²", "1/s^2",
];

/// Signs that make the words either side of them one short formula.
const OPERATORS: &[&str] = &[
    "=", "+", "−", "-", "±", "+/-", "·", "×", "*", "/", "≈", "~", "<", ">", "≤", "≥", "<=", ">=",
    "≠", "!=",
];

fn is_unit(word: &str) -> bool {
    let bare = word.trim_end_matches([',', '.', ';', ':', ')', ']', '!', '?']);
    UNITS.contains(&bare)
}

fn ends_in_number(word: &str) -> bool {
    word.trim_end_matches([')', ']'])
        .chars()
        .last()
        .is_some_and(|c| c.is_ascii_digit())
}

/// The text with the spaces that must not break made no-break spaces.
fn glue(text: &str, cols: usize) -> String {
    let words: Vec<&str> = text
        .split(|c: char| c.is_whitespace() && c != NBSP)
        .filter(|w| !w.is_empty())
        .collect();
    if words.len() < 2 {
        return words.join(" ");
    }
    let gaps = words.len() - 1;
    let widths: Vec<usize> = words.iter().map(|w| width(w)).collect();
    // Whether the space after word i is kept whole: for a unit, or for a formula.
    let mut unit = vec![false; gaps];
    // Joins inside a formula: tight (a function and its argument, a coefficient and
    // what it multiplies, inside a bracket) and loose (around an operator).
    let mut tight = vec![false; gaps];
    let mut formula = vec![false; gaps];
    // Of the loose joins, those before an operator (`x =`) hold longest: a long formula
    // breaks after its operators, as in print, so no line starts with `=`.
    let mut before_op = vec![false; gaps];
    for i in 0..gaps {
        let (a, b) = (words[i], words[i + 1]);
        unit[i] = ends_in_number(a) && is_unit(b);
        // `cos ωt`, `R·sin φ`: a function and its argument.
        let function = ["cos", "sin", "tan", "exp", "ln", "arg"]
            .iter()
            .any(|f| a.ends_with(f) && !a[..a.len() - f.len()].ends_with(char::is_alphabetic));
        // `0.3536 cos(2.646t)`, `2 r`, `9 x`: a coefficient and what it multiplies.
        let symbol = ["r", "r²", "x", "x'", "x''", "λ", "λ²"]
            .contains(&b.trim_end_matches([',', '.', ';', ':', ')']));
        let coefficient = ends_in_number(a)
            && (symbol || ["cos", "sin", "e^", "exp"].iter().any(|f| b.starts_with(f)));
        tight[i] = function || coefficient;
        formula[i] = OPERATORS.contains(&a);
        before_op[i] = OPERATORS.contains(&b);
    }
    // A short bracket is one formula: from the word that opens it to the one that
    // closes it.
    let limit = (cols / 2).max(12).min(cols);
    for start in 0..words.len() {
        let mut depth = 0i32;
        let mut w = 0;
        for (end, word) in words.iter().enumerate().skip(start) {
            for c in word.chars() {
                match c {
                    '(' | '[' => depth += 1,
                    ')' | ']' => depth -= 1,
                    _ => {}
                }
            }
            w += widths[end] + 1;
            if end == start && depth <= 0 {
                break;
            }
            if depth <= 0 {
                if w <= limit + 1 {
                    tight[start..end].iter_mut().for_each(|g| *g = true);
                }
                break;
            }
            if w > limit + 1 {
                break;
            }
        }
    }
    // A formula wider than the limit breaks at its operators first, then anywhere
    // (its units stay).
    let keep: Vec<bool> = (0..gaps)
        .map(|i| unit[i] || tight[i] || before_op[i])
        .collect();
    loosen(&widths, &mut formula, &keep, limit);
    let keep: Vec<bool> = (0..gaps).map(|i| unit[i] || tight[i]).collect();
    loosen(&widths, &mut before_op, &keep, limit);
    let keep: Vec<bool> = (0..gaps)
        .map(|i| unit[i] || formula[i] || before_op[i])
        .collect();
    loosen(&widths, &mut tight, &keep, limit);
    // A run still wider than the line (a long number and unit) breaks as words do.
    let mut joined: Vec<bool> = (0..gaps)
        .map(|i| unit[i] || tight[i] || formula[i] || before_op[i])
        .collect();
    loosen(&widths, &mut joined, &vec![false; gaps], cols);
    let mut out = String::with_capacity(text.len());
    for (i, word) in words.iter().enumerate() {
        if i > 0 {
            out.push(if joined[i - 1] { NBSP } else { ' ' });
        }
        out.push_str(word);
    }
    out
}

/// Unjoins (in `joined`) every run wider than `limit`, except the joins in `keep`.
fn loosen(widths: &[usize], joined: &mut [bool], keep: &[bool], limit: usize) {
    let mut start = 0;
    let mut w = widths[0];
    for i in 0..=joined.len() {
        let joins = i < joined.len() && (joined[i] || keep[i]);
        if joins {
            w += 1 + widths[i + 1];
            continue;
        }
        if w > limit {
            for g in joined.iter_mut().take(i).skip(start) {
                *g = false;
            }
        }
        start = i + 1;
        if i + 1 < widths.len() {
            w = widths[i + 1];
        }
    }
}

/// One minus sign: a hyphen-minus standing for a minus (before a number, a bracket, a
/// root or a one-letter symbol, after a space, an opening bracket or a sign) becomes
/// `−`, and a zero written with a sign (`−0` alone, as `-0` comes from formatting 0 with
/// a sign in front) loses the sign. Hyphens in words (`well-kept`, `1e-5`, `--lesson`)
/// stay. [`to_ascii`] turns `−` back into `-`.
pub fn typeset(s: &str) -> String {
    if !s.contains(['-', '−']) {
        return s.to_string();
    }
    let chars: Vec<char> = s.chars().collect();
    let mut out = String::with_capacity(s.len() + 8);
    for (i, &c) in chars.iter().enumerate() {
        let prev = i.checked_sub(1).map(|j| chars[j]);
        let next = chars.get(i + 1).copied();
        // What may follow a minus sign: a number, a bracket, a root, a one-letter symbol.
        // After a bracket, `=` or `^` any symbol is an operand (`e^(-pt)`); elsewhere
        // only a one-letter one, so that a dash before a word stays a dash.
        let in_math = prev.is_some_and(|p| "(=^".contains(p));
        let operand = |at: usize| {
            let n = chars.get(at).copied();
            let after = chars.get(at + 1).copied();
            n.is_some_and(|n| {
                n.is_ascii_digit()
                    || "(√.∞".contains(n)
                    || (n.is_alphabetic() && (in_math || !after.is_some_and(char::is_alphanumeric)))
                    || ('α'..='ω').contains(&n)
            })
        };
        let minus = match c {
            '−' => true,
            '-' => {
                let opens = prev.is_none_or(|p| p.is_whitespace() || "([{=,;:±+×·/^".contains(p));
                // `a - b` between two operands is the binary minus.
                let binary = prev == Some(' ')
                    && next == Some(' ')
                    && i >= 2
                    && (chars[i - 2].is_alphanumeric() || ")]".contains(chars[i - 2]))
                    && operand(i + 2);
                (opens && operand(i + 1)) || binary
            }
            _ => false,
        };
        if !minus {
            out.push(c);
            continue;
        }
        // A signed zero (−0, −0.00, not −0.5): a zero has no sign.
        let number: Vec<char> = chars[i + 1..]
            .iter()
            .take_while(|d| d.is_ascii_digit() || **d == '.')
            .copied()
            .collect();
        let zero = number.first() == Some(&'0') && number.iter().all(|&d| d == '0' || d == '.');
        if zero {
            continue;
        }
        out.push('−');
    }
    out
}

/// The text with every character outside printable ASCII spelled in ASCII: ω → w,
/// φ → phi, ² → ^2, √ → sqrt, and so on; anything unknown becomes '?'.
pub fn to_ascii(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    let mut chars = s.chars().peekable();
    while let Some(c) = chars.next() {
        // √7 → sqrt 7, but √(…) → sqrt(…).
        if c == '√' {
            out.push_str(if chars.peek() == Some(&'(') {
                "sqrt"
            } else {
                "sqrt "
            });
            continue;
        }
        if c == '\n' || (' '..='~').contains(&c) {
            out.push(c);
            continue;
        }
        // A run of superscripts is one exponent: s⁻² → s^-2, not s^-^2.
        if let Some(first) = superscript(c) {
            out.push('^');
            out.push(first);
            while let Some(next) = chars.peek().copied().and_then(superscript) {
                out.push(next);
                chars.next();
            }
            continue;
        }
        let rep = match c {
            'ω' => "w",
            'Ω' => "W",
            'φ' | 'ϕ' => "phi",
            'ζ' => "zeta",
            'π' => "pi",
            'Δ' => "D",
            'δ' => "d",
            'ε' => "eps",
            'α' => "alpha",
            'θ' => "theta",
            'λ' => "lambda",
            'μ' => "mu",
            'τ' => "tau",
            '₀' => "0",
            '₁' => "1",
            '₂' => "2",
            '₊' => "+",
            '₋' => "-",
            '≈' => "~",
            '≤' => "<=",
            '≥' => ">=",
            '≠' => "!=",
            '≪' => "<<",
            '≫' => ">>",
            '−' | '–' | '‐' => "-",
            '—' => "--",
            '·' | '×' | '⋅' => "*",
            '÷' => "/",
            '±' => "+/-",
            '∓' => "-/+",
            '½' => "(1/2)",
            '°' => " deg",
            '∞' => "inf",
            '→' => "->",
            '←' => "<-",
            '↑' => "^",
            '↓' => "v",
            '⇒' => "=>",
            '…' => "...",
            '‘' | '’' => "'",
            '“' | '”' => "\"",
            '▶' | '►' => ">",
            '•' => "*",
            '∈' => "in",
            '∫' => "integral",
            '∂' => "d",
            '\u{a0}' => " ",
            _ => "?",
        };
        out.push_str(rep);
        // A Greek name runs into a following letter: αt → alpha t, not alphat.
        if rep.len() > 1
            && rep.bytes().all(|b| b.is_ascii_alphabetic())
            && chars.peek().is_some_and(|n| n.is_ascii_alphabetic())
        {
            out.push(' ');
        }
    }
    out
}

/// The plain character a superscript stands for, if `c` is one.
fn superscript(c: char) -> Option<char> {
    Some(match c {
        '⁰' => '0',
        '¹' => '1',
        '²' => '2',
        '³' => '3',
        '⁴' => '4',
        '⁻' => '-',
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_keep_their_units_and_short_formulas_stay_whole() {
        // The break falls before the formula, not inside it.
        assert_eq!(
            wrap("so that ω0² = 9 s⁻² here", 15),
            vec!["so that", "ω0² = 9 s⁻²", "here"]
        );
        assert_eq!(
            wrap("apply L[u + v] now", 10),
            vec!["apply", "L[u + v]", "now"]
        );
        // Where the formula and its unit cannot stay together, the unit stays.
        assert_eq!(
            wrap("b = 1800 kg/s and", 12),
            vec!["b =", "1800 kg/s", "and"]
        );
        assert_eq!(
            wrap(
                "and so, as the lesson says, x_p = 0.3536 cos(2.646t − 1.209) now",
                54
            ),
            vec![
                "and so, as the lesson says, x_p =",
                "0.3536 cos(2.646t − 1.209) now"
            ]
        );
        assert_eq!(
            wrap("damping 1800 kg/s and", 12),
            vec!["damping", "1800 kg/s", "and"]
        );
        // A no-break space written in the text holds, and is a plain space on output.
        assert_eq!(
            wrap("see x''\u{a0}+\u{a0}x here", 8),
            vec!["see", "x'' + x", "here"]
        );
        assert_eq!(wrap("e^(−pt) e^(−pt)", 7), vec!["e^(−pt)", "e^(−pt)"]);
        assert_eq!(
            wrap("so R·cos φ, cosine", 10),
            vec!["so", "R·cos φ,", "cosine"]
        );
        // What cannot fit still breaks: a formula wider than half the line, a word
        // wider than the line.
        assert_eq!(wrap("a + b + c + d", 6), vec!["a +", "b +", "c + d"]);
    }

    #[test]
    fn one_minus_sign_and_no_signed_zero() {
        assert_eq!(typeset("r1 = -3 and r2 = -3i"), "r1 = −3 and r2 = −3i");
        assert_eq!(typeset("−0 ± √(-16)"), "0 ± √(−16)");
        assert_eq!(
            typeset("x = -0, y = -0.5, z = -0.00"),
            "x = 0, y = −0.5, z = 0.00"
        );
        assert_eq!(typeset("= -p and (-k), e^(-pt)"), "= −p and (−k), e^(−pt)");
        assert_eq!(typeset("r2: -1 - 2.828i, a - b"), "r2: −1 − 2.828i, a − b");
        assert_eq!(typeset("- rest, a - then"), "- rest, a - then");
        assert_eq!(
            typeset("well-kept, 1e-5, --lesson 6, x-axis, Ctrl-C"),
            "well-kept, 1e-5, --lesson 6, x-axis, Ctrl-C"
        );
        assert_eq!(to_ascii(&typeset("−0 ± √(-16)")), "0 +/- sqrt(-16)");
    }

    #[test]
    fn wraps_at_word_boundaries() {
        assert_eq!(
            wrap("the quick brown fox", 9),
            vec!["the quick", "brown fox"]
        );
        assert_eq!(wrap("ω0 = √(k/m)", 6), vec!["ω0 =", "√(k/m)"]);
        assert_eq!(wrap("abcdefghij", 4), vec!["abcd", "efgh", "ij"]);
        assert!(wrap("   ", 5).is_empty());
    }

    /// A coefficient stays with what it multiplies: lesson 5's first screen at 80×24
    /// broke `r² + 2 r + 9 = 0` after the 2.
    #[test]
    fn a_coefficient_keeps_its_variable() {
        let text = "is the characteristic equation, here r² + 2 r + 9 = 0. Its";
        for cols in 20..60 {
            let lines = wrap(text, cols);
            assert!(
                lines
                    .iter()
                    .all(|l| !l.ends_with(" 2") && !l.starts_with("r +")),
                "{cols}: {lines:?}"
            );
        }
        for cols in 16..50 {
            let eq = wrap("Substitute into x'' + 2 x' + 9 x = 2 cos(2.646t) and", cols);
            assert!(
                eq.iter()
                    .all(|l| !l.ends_with("+ 2") && !l.ends_with("+ 9")),
                "{cols}: {eq:?}"
            );
        }
    }

    #[test]
    fn control_characters_become_visible() {
        assert_eq!(sanitize("a\tb\nc"), "a\tb\nc");
        assert_eq!(
            sanitize("\x1b]52;c;aGk=\x07 \u{9b}31m \x7f"),
            "^[]52;c;aGk=^G <U+009B>31m ^?"
        );
        // Text that reads backwards after U+202E, and an isolate: shown, not obeyed.
        assert_eq!(
            sanitize("ok \u{202e}txt.exe\u{202c} \u{2066}x\u{2069}"),
            "ok <U+202E>txt.exe<U+202C> <U+2066>x<U+2069>"
        );
        // Their neighbours are text: a left-to-right mark and a no-break space stay.
        assert_eq!(sanitize("a\u{200e}\u{a0}b"), "a\u{200e}\u{a0}b");
        assert!(!acts('\u{2029}') && acts('\u{2068}') && acts('\u{85}'));
    }

    #[test]
    fn every_byte_ascii() {
        let s = to_ascii("ω0² = k/m ≈ 9 s⁻¹, φ ∈ [0, π] — ✓");
        assert!(
            s.bytes().all(|b| b == b'\n' || (32..127).contains(&b)),
            "{s}"
        );
        assert_eq!(to_ascii("ω0² ≈ 9"), "w0^2 ~ 9");
        assert_eq!(to_ascii("√7 and √(k/m)"), "sqrt 7 and sqrt(k/m)");
        assert_eq!(to_ascii("0 s⁻², 2 s⁻¹"), "0 s^-2, 2 s^-1");
        assert_eq!(to_ascii("e^(αt) and e^(iωt)"), "e^(alpha t) and e^(iwt)");
    }
}
