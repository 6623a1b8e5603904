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

/// Text from a file or a command line made safe for a terminal: every control character
/// but newline and tab (C0, DEL and the C1 range, which can start escape sequences that
/// set the clipboard, retitle the window or hide text) is shown as a visible escape —
/// `^[` for ESC, `^G` for BEL, `^?` for DEL, `<U+009B>` for a C1 control — as `less` and
/// `cat -v` show them.
pub fn sanitize(s: &str) -> String {
    if !s.chars().any(|c| c.is_control() && c != '\n' && c != '\t') {
        return s.to_string();
    }
    let mut out = String::with_capacity(s.len() + 8);
    for c in s.chars() {
        match c {
            '\n' | '\t' => out.push(c),
            '\u{0}'..='\u{1f}' => {
                out.push('^');
                out.push(char::from(c as u8 + 0x40));
            }
            '\u{7f}' => out.push_str("^?"),
            c if c.is_control() => out.push_str(&format!("<U+{:04X}>", u32::from(c))),
            c => out.push(c),
        }
    }
    out
}

/// Display width of `s` in terminal columns.
pub fn width(s: &str) -> usize {
    UnicodeWidthStr::width(s)
}

/// Greedy word wrap to `cols` columns. Words longer than a line are split.
pub fn wrap(text: &str, cols: usize) -> Vec<String> {
    let cols = cols.max(1);
    let mut lines = Vec::new();
    let mut line = String::new();
    let mut line_w = 0;
    for word in text.split_whitespace() {
        let mut word = word.to_string();
        loop {
            let w = width(&word);
            let need = if line.is_empty() { w } else { line_w + 1 + w };
            if need <= cols {
                if !line.is_empty() {
                    line.push(' ');
                    line_w += 1;
                }
                line.push_str(&word);
                line_w += w;
                break;
            }
            if !line.is_empty() {
                lines.push(std::mem::take(&mut line));
                line_w = 0;
                continue;
            }
            // A word wider than the line: cut it at the column limit (at least one
            // character, so a line narrower than one wide character still progresses).
            let mut cut = word.len();
            let mut head_w = 0;
            for (i, c) in word.char_indices() {
                let cw = width(c.encode_utf8(&mut [0; 4]));
                if head_w + cw > cols && i > 0 {
                    cut = i;
                    break;
                }
                head_w += cw;
            }
            let tail = word.split_off(cut);
            if tail.is_empty() {
                line = word;
                line_w = head_w;
                break;
            }
            lines.push(word);
            word = tail;
        }
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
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
    fn wraps_at_word_boundaries() {
        assert_eq!(
            wrap("the quick brown fox", 9),
            vec!["the quick", "brown fox"]
        );
        assert_eq!(wrap("ω0 = √(k/m)", 6), vec!["ω0 =", "√(k/m)"]);
        assert_eq!(wrap("abcdefghij", 4), vec!["abcd", "efgh", "ij"]);
        assert!(wrap("   ", 5).is_empty());
    }

    #[test]
    fn control_characters_become_visible() {
        assert_eq!(sanitize("a\tb\nc"), "a\tb\nc");
        assert_eq!(
            sanitize("\x1b]52;c;aGk=\x07 \u{9b}31m \x7f"),
            "^[]52;c;aGk=^G <U+009B>31m ^?"
        );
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
