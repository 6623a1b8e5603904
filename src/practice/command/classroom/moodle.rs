//! Moodle XML: a `<quiz>` of `<question>`s in the format Moodle imports and exports,
//! written with `quick-xml` (every text and attribute escaped by the writer; HTML in CDATA
//! sections, split where the text holds `]]>`).
//!
//! - a number: `type="numerical"`, its right value as `<answer fraction="100">` with a
//!   `<tolerance>` (absolute), its known wrong values as `fraction="0"` answers whose
//!   feedback says what each shows, and no unit to type (`<showunits>3</showunits>`: the
//!   unit is in the text);
//! - a choice: `type="multichoice"`, one right, the cases in their usual order;
//! - a word: `type="shortanswer"`, case ignored;
//! - several answers: `type="cloze"`, one `{w:NUMERICAL:=value:tolerance}` (or
//!   `{w:MULTICHOICE:…}`) per part, `w` its marks;
//! - left out: an XML comment naming the question and why.
//!
//! The worked solution is each question's general feedback, one paragraph a step; every
//! question lands in the category `resonance/seed N`.

use super::items::{
    self, Body, Choice, Item, NumberAnswer, Part, PartAnswer, left_out_note, part_left_out_note,
};
use quick_xml::Writer;
use quick_xml::events::{BytesCData, BytesDecl, BytesText, Event};
use std::io::{self, Write};

/// `text` as HTML: each line a paragraph, `<`, `>` and `&` escaped.
pub fn html(text: &str) -> String {
    text.lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| format!("<p>{}</p>", quick_xml::escape::partial_escape(l)))
        .collect()
}

/// The whole Moodle XML file for the items of `seed`.
pub fn write(seed: u64, count: usize, list: &[Item]) -> String {
    let mut bytes = Vec::new();
    // Writing to memory cannot fail; were it to, the part written is returned.
    let _ = write_to(&mut bytes, seed, count, list);
    bytes.push(b'\n');
    String::from_utf8(bytes).unwrap_or_default()
}

fn write_to(out: &mut Vec<u8>, seed: u64, count: usize, list: &[Item]) -> io::Result<()> {
    let mut w = Writer::new_with_indent(out, b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    w.create_element("quiz").write_inner_content(|w| {
        comment(w, &items::heading(seed, count, false))?;
        w.create_element("question")
            .with_attribute(("type", "category"))
            .write_inner_content(|w| {
                w.create_element("category").write_inner_content(|w| {
                    text(w, "text", &format!("$course$/top/resonance/seed {seed}"))
                })?;
                Ok(())
            })?;
        for item in list {
            question(w, item, seed, count)?;
        }
        Ok(())
    })?;
    Ok(())
}

/// `<!-- text -->` (the notes are written without `--`, which a comment cannot hold; were
/// one there, it is written `- -`).
fn comment<W: Write>(w: &mut Writer<W>, text: &str) -> io::Result<()> {
    let mut safe = format!(" {text} ");
    while safe.contains("--") {
        safe = safe.replace("--", "- -");
    }
    // A comment's text is not escaped: `&` and `<` stand as they are.
    w.write_event(Event::Comment(BytesText::from_escaped(safe)))
}

/// `<tag>text</tag>`.
fn text<W: Write>(w: &mut Writer<W>, tag: &str, content: &str) -> io::Result<()> {
    w.create_element(tag)
        .write_text_content(BytesText::new(content))?;
    Ok(())
}

/// `<tag format="html"><text><![CDATA[html]]></text></tag>`.
fn html_field<W: Write>(w: &mut Writer<W>, tag: &str, content: &str) -> io::Result<()> {
    w.create_element(tag)
        .with_attribute(("format", "html"))
        .write_inner_content(|w| cdata_text(w, content))?;
    Ok(())
}

fn cdata_text<W: Write>(w: &mut Writer<W>, content: &str) -> io::Result<()> {
    if content.is_empty() {
        // `<text></text>`: nothing, not a line break and an indent.
        return text(w, "text", "");
    }
    w.create_element("text").write_inner_content(|w| {
        for part in BytesCData::escaped(content) {
            w.write_event(Event::CData(part))?;
        }
        Ok(())
    })?;
    Ok(())
}

fn question<W: Write>(w: &mut Writer<W>, item: &Item, seed: u64, count: usize) -> io::Result<()> {
    let kind = match &item.body {
        Body::LeftOut(why) => return comment(w, &left_out_note(item, seed, count, why, false)),
        Body::Parts(parts)
            if parts
                .iter()
                .all(|p| matches!(p.answer, PartAnswer::LeftOut(_))) =>
        {
            return comment(
                w,
                &left_out_note(item, seed, count, items::EXPRESSION_LEFT_OUT, false),
            );
        }
        Body::Number(_) => "numerical",
        Body::Choice(_) => "multichoice",
        Body::Words(_) => "shortanswer",
        Body::Parts(_) => "cloze",
    };
    if let Some(note) = &item.note {
        comment(w, note)?;
    }
    if let Body::Parts(parts) = &item.body {
        for p in parts {
            if let PartAnswer::LeftOut(why) = &p.answer {
                comment(w, &part_left_out_note(item, p, why))?;
            }
        }
    }
    w.create_element("question")
        .with_attribute(("type", kind))
        .write_inner_content(|w| {
            w.create_element("name")
                .write_inner_content(|w| text(w, "text", &item.name))?;
            let question_text = match &item.body {
                Body::Parts(parts) => cloze_text(item, parts),
                _ => html(&format!("{}\n{}", item.stem, item.instruction)),
            };
            html_field(w, "questiontext", &question_text)?;
            html_field(w, "generalfeedback", &html(&item.solution))?;
            if !matches!(item.body, Body::Parts(_)) {
                text(w, "defaultgrade", "1")?;
            }
            text(w, "penalty", "0.3333333")?;
            text(w, "hidden", "0")?;
            match &item.body {
                Body::Number(n) => numerical(w, n),
                Body::Choice(c) => multichoice(w, c),
                Body::Words(words) => shortanswer(w, words),
                Body::Parts(_) | Body::LeftOut(_) => Ok(()),
            }
        })?;
    Ok(())
}

fn answer<W: Write>(
    w: &mut Writer<W>,
    fraction: &str,
    format: &str,
    value: &str,
    feedback: &str,
    tolerance: Option<&str>,
) -> io::Result<()> {
    w.create_element("answer")
        .with_attribute(("fraction", fraction))
        .with_attribute(("format", format))
        .write_inner_content(|w| {
            text(w, "text", value)?;
            html_field(w, "feedback", &html(feedback))?;
            if let Some(t) = tolerance {
                text(w, "tolerance", t)?;
            }
            Ok(())
        })?;
    Ok(())
}

fn numerical<W: Write>(w: &mut Writer<W>, n: &NumberAnswer) -> io::Result<()> {
    for r in &n.right {
        answer(
            w,
            "100",
            "moodle_auto_format",
            &r.value,
            "",
            Some(&r.tolerance),
        )?;
    }
    for x in &n.wrong {
        answer(
            w,
            "0",
            "moodle_auto_format",
            &x.answer.value,
            &x.feedback,
            Some(&x.answer.tolerance),
        )?;
    }
    // The number alone is typed: no unit is asked for or graded.
    text(w, "unitgradingtype", "0")?;
    text(w, "unitpenalty", "0.1000000")?;
    text(w, "showunits", "3")?;
    text(w, "unitsleft", "0")
}

fn multichoice<W: Write>(w: &mut Writer<W>, choices: &[Choice]) -> io::Result<()> {
    text(w, "single", "true")?;
    text(w, "shuffleanswers", "false")?;
    text(w, "answernumbering", "abc")?;
    for c in choices {
        answer(
            w,
            if c.right { "100" } else { "0" },
            "html",
            &c.text,
            c.feedback.as_deref().unwrap_or(""),
            None,
        )?;
    }
    Ok(())
}

fn shortanswer<W: Write>(w: &mut Writer<W>, words: &[String]) -> io::Result<()> {
    text(w, "usecase", "0")?;
    for word in words {
        answer(w, "100", "moodle_auto_format", word, "", None)?;
    }
    Ok(())
}

/// The Cloze question's text: the question, then each part with its sub-question (a
/// part left out keeps its words, so that the parts after it still read).
fn cloze_text(item: &Item, parts: &[Part]) -> String {
    let esc = |t: &str| quick_xml::escape::partial_escape(t).into_owned();
    let mut out = html(&format!("{}\n{}", item.stem, item.instruction));
    let mut last_lead = None;
    for p in parts {
        if let Some(lead) = items::lead_line(p)
            && last_lead.as_ref() != Some(&lead)
        {
            out.push_str(&format!("<p>{}</p>", esc(&lead)));
            last_lead = Some(lead);
        }
        let blank = match &p.answer {
            PartAnswer::LeftOut(_) => {
                out.push_str(&format!(
                    "<p>{} (Not marked here: an expression in t.)</p>",
                    esc(&items::part_line(p))
                ));
                continue;
            }
            PartAnswer::Number(n) => {
                let answers: Vec<String> = n
                    .right
                    .iter()
                    .map(|r| format!("={}:{}", r.value, r.tolerance))
                    .collect();
                format!("{{{}:NUMERICAL:{}}}", p.marks, answers.join("~"))
            }
            PartAnswer::Choice(choices) => {
                let answers: Vec<String> = choices
                    .iter()
                    .map(|c| format!("{}{}", if c.right { "=" } else { "" }, c.text))
                    .collect();
                format!("{{{}:MULTICHOICE:{}}}", p.marks, answers.join("~"))
            }
            PartAnswer::Words(words) => {
                let answers: Vec<String> = words.iter().map(|w| format!("={w}")).collect();
                format!("{{{}:SHORTANSWER:{}}}", p.marks, answers.join("~"))
            }
        };
        let line = items::part_line(p);
        let sep = if line.ends_with(['.', '?', ']']) {
            " "
        } else {
            ": "
        };
        out.push_str(&format!("<p>{}{sep}{blank}</p>", esc(&line)));
    }
    out
}
