//! Moodle's GIFT format: one question per paragraph, `::name::text{answers}`.
//!
//! - a number: `{#=value:tolerance =%0%trap:tolerance#feedback ####worked solution}`,
//!   the right value first, then the known wrong values worth nothing, with what each
//!   shows;
//! - a choice: `{=right ~wrong#feedback …}`; a word: `{=none =no peak …}`;
//! - GIFT has no Cloze question: a question with several answers becomes one question per
//!   answer, named `Q11a`, `Q11b`, …, each with the whole question, after a comment
//!   saying so (the Moodle XML export keeps them in one Cloze question);
//! - a question or part that cannot be marked is a `//` comment naming it and why.
//!
//! Text is written as `[plain]` (Moodle shows it as typed, with its line breaks), through
//! [`escape`], the one place GIFT's special characters are escaped.

use super::items::{
    self, Body, Choice, Item, NumberAnswer, Part, PartAnswer, Tolerated, left_out_note,
    part_left_out_note,
};

/// `text` as GIFT text: `~ = # { } :` and the backslash escaped with a backslash, a line
/// break written `\n` (a blank line would end the question), a tab as a space, other
/// control characters dropped.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        match c {
            '\\' | '~' | '=' | '#' | '{' | '}' | ':' => {
                out.push('\\');
                out.push(c);
            }
            '\n' => out.push_str("\\n"),
            '\t' => out.push(' '),
            c if c.is_control() => {}
            c => out.push(c),
        }
    }
    out
}

/// A comment line (or lines) of GIFT: each line of `text` after `// `.
fn comment(out: &mut String, text: &str) {
    for line in text.lines() {
        out.push_str("// ");
        out.push_str(line);
        out.push('\n');
    }
}

/// The whole GIFT file for the items of `seed`.
pub fn write(seed: u64, count: usize, list: &[Item]) -> String {
    let mut out = String::new();
    comment(&mut out, &items::heading(seed, count, true));
    comment(
        &mut out,
        "A number is right within 0.5% of the exact value (value:tolerance); its unit is in the question's text.",
    );
    out.push_str(&format!("$CATEGORY: $course$/top/resonance/seed {seed}\n"));
    for item in list {
        out.push('\n');
        question(&mut out, item, seed, count);
    }
    out
}

fn question(out: &mut String, item: &Item, seed: u64, count: usize) {
    match &item.body {
        Body::LeftOut(why) => comment(out, &left_out_note(item, seed, count, why, true)),
        Body::Parts(parts) => in_parts(out, item, parts, seed, count),
        body => {
            let text = format!("{}\n{}", item.stem, item.instruction);
            out.push_str(&head(&item.name, &text));
            answers(out, body_answers(body), &item.solution);
        }
    }
}

/// `::name::[plain]text`, both escaped.
fn head(name: &str, text: &str) -> String {
    format!("::{}::[plain]{}", escape(name), escape(text))
}

/// What goes inside a question's braces, one line each.
enum Answers<'a> {
    Number(&'a NumberAnswer),
    Choice(&'a [Choice]),
    Words(&'a [String]),
}

fn body_answers(body: &Body) -> Answers<'_> {
    match body {
        Body::Number(n) => Answers::Number(n),
        Body::Choice(c) => Answers::Choice(c),
        Body::Words(w) => Answers::Words(w),
        // Handled before: a question in parts or left out has no one answer block.
        Body::Parts(_) | Body::LeftOut(_) => Answers::Words(&[]),
    }
}

fn tolerated(t: &Tolerated) -> String {
    format!("{}:{}", t.value, t.tolerance)
}

/// ` {…}` with the answers and the worked solution as general feedback.
fn answers(out: &mut String, answers: Answers, solution: &str) {
    out.push_str(" {");
    match answers {
        Answers::Number(n) => {
            out.push_str("#\n");
            for r in &n.right {
                out.push_str(&format!("\t={}\n", tolerated(r)));
            }
            for w in &n.wrong {
                out.push_str(&format!(
                    "\t=%0%{}#{}\n",
                    tolerated(&w.answer),
                    escape(&w.feedback)
                ));
            }
        }
        Answers::Choice(choices) => {
            out.push('\n');
            for c in choices {
                let mark = if c.right { '=' } else { '~' };
                out.push_str(&format!("\t{mark}{}", escape(&c.text)));
                if let Some(f) = &c.feedback {
                    out.push_str(&format!("#{}", escape(f)));
                }
                out.push('\n');
            }
        }
        Answers::Words(words) => {
            out.push('\n');
            for w in words {
                out.push_str(&format!("\t={}\n", escape(w)));
            }
        }
    }
    out.push_str(&format!("\t####{}\n}}\n", escape(solution)));
}

/// A question with several answers: a comment, then one question per answer.
fn in_parts(out: &mut String, item: &Item, parts: &[Part], seed: u64, count: usize) {
    let marked: Vec<&Part> = parts
        .iter()
        .filter(|p| !matches!(p.answer, PartAnswer::LeftOut(_)))
        .collect();
    if marked.is_empty() {
        comment(
            out,
            &left_out_note(item, seed, count, items::EXPRESSION_LEFT_OUT, true),
        );
        return;
    }
    let labels: Vec<String> = marked
        .iter()
        .map(|p| format!("{}{}", item.number, p.label))
        .collect();
    if let Some(note) = &item.note {
        comment(out, note);
    }
    comment(
        out,
        &format!(
            "Question {} has {} answers an LMS can mark; GIFT has no question with several, so each is a question of its own: {} (the Moodle XML export keeps them together, as one Cloze question).",
            item.number,
            marked.len(),
            labels.join(", ")
        ),
    );
    let mut first = true;
    for part in parts {
        let answer = match &part.answer {
            PartAnswer::LeftOut(why) => {
                if !first {
                    out.push('\n');
                }
                comment(out, &part_left_out_note(item, part, why));
                continue;
            }
            PartAnswer::Number(a) => Answers::Number(a),
            PartAnswer::Choice(c) => Answers::Choice(c),
            PartAnswer::Words(w) => Answers::Words(w),
        };
        if !first {
            out.push('\n');
        }
        first = false;
        let mut text = format!("{}\n{}\n", item.stem, item.instruction);
        if let Some(lead) = items::lead_line(part) {
            text.push_str(&lead);
            text.push('\n');
        }
        text.push_str(&items::part_line(part));
        let name = part_name(item, part);
        out.push_str(&head(&name, &text));
        self::answers(out, answer, &item.solution);
    }
}

/// `Q11a characteristic roots, seed 42` from `Q11 characteristic roots, seed 42`.
fn part_name(item: &Item, part: &Part) -> String {
    match item.name.split_once(' ') {
        Some((q, rest)) => format!("{q}{} {rest}", part.label),
        None => format!("{}{}", item.name, part.label),
    }
}

#[cfg(test)]
mod tests {
    use super::escape;

    #[test]
    fn every_special_character_is_escaped_and_nothing_else() {
        assert_eq!(escape("a ~ b"), "a \\~ b");
        assert_eq!(escape("m = 900 kg"), "m \\= 900 kg");
        assert_eq!(escape("#1"), "\\#1");
        assert_eq!(escape("{x}"), "\\{x\\}");
        assert_eq!(escape("ratio 2:1"), "ratio 2\\:1");
        assert_eq!(escape("a\\b"), "a\\\\b");
        // Unicode, signs and brackets GIFT does not use pass as they are.
        assert_eq!(
            escape("ω0² − p² < 0; (x'') [ok] 50%"),
            "ω0² − p² < 0; (x'') [ok] 50%"
        );
    }

    #[test]
    fn a_line_break_is_written_so_the_question_stays_one_paragraph() {
        let e = escape("first line\n\nafter a blank line\r\tend");
        assert_eq!(e, "first line\\n\\nafter a blank line end");
        assert!(!e.contains('\n') && !e.contains('\r') && !e.contains('\t'));
    }

    #[test]
    fn escaping_then_reading_back_gives_the_text() {
        // Read back as GIFT does: a backslash takes the next character as it is, and \n
        // is a line break.
        let unescape = |s: &str| {
            let mut out = String::new();
            let mut chars = s.chars();
            while let Some(c) = chars.next() {
                match (c, c == '\\') {
                    (_, true) => match chars.next() {
                        Some('n') => out.push('\n'),
                        Some(next) => out.push(next),
                        None => out.push('\\'),
                    },
                    (c, false) => out.push(c),
                }
            }
            out
        };
        for text in [
            "::name:: {=a ~b #c}",
            "x(t) = e^(−t)(A cos 2t + B sin 2t)\nsecond line",
            "\\n is not a line break here",
        ] {
            assert_eq!(unescape(&escape(text)), text);
        }
    }
}
