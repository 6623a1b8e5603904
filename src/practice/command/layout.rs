//! Plain text as `--print` and `--mark` write it: typeset as the lessons are, ASCII if
//! asked for, wrapped to a width.

/// Width and alphabet of a plain-text output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TextLayout {
    pub width: usize,
    pub ascii: bool,
}

impl TextLayout {
    /// The text as printed: no control characters but newlines.
    pub fn finish(&self, text: &str) -> String {
        text.chars()
            .filter(|&c| c == '\n' || !c.is_control())
            .collect()
    }
}

/// `text` typeset as the lessons are (one minus sign), in ASCII if asked for, wrapped to
/// the width, every line indented by `indent` spaces.
pub fn indented(out: &mut String, text: &str, indent: usize, layout: TextLayout) {
    as_typed(out, &crate::text::typeset(text), indent, layout);
}

/// [`indented`] without typesetting: what a student typed, as they typed it.
pub fn as_typed(out: &mut String, text: &str, indent: usize, layout: TextLayout) {
    let width = layout.width;
    let pad = " ".repeat(indent);
    let text = if layout.ascii {
        crate::text::to_ascii(text)
    } else {
        text.to_string()
    };
    for paragraph in text.split('\n') {
        for line in crate::text::wrap(paragraph, width.saturating_sub(indent).max(10)) {
            out.push_str(&pad);
            out.push_str(&line);
            out.push('\n');
        }
    }
}

/// `text` after `lead` (`(a)`), wrapped with every line after the first indented under
/// the text, not the lead: `lead` starts at column `indent`, the text at `hang`.
pub fn hanging(
    out: &mut String,
    lead: &str,
    text: &str,
    indent: usize,
    hang: usize,
    layout: TextLayout,
) {
    let text = crate::text::typeset(text);
    let text = if layout.ascii {
        crate::text::to_ascii(&text)
    } else {
        text
    };
    let lead = if layout.ascii {
        crate::text::to_ascii(lead)
    } else {
        lead.to_string()
    };
    let first = format!("{}{lead}", " ".repeat(indent));
    let gap = hang.saturating_sub(crate::text::width(&first)).max(1);
    let mut start = format!("{first}{}", " ".repeat(gap));
    let pad = " ".repeat(crate::text::width(&start));
    for paragraph in text.split('\n') {
        for line in crate::text::wrap(paragraph, layout.width.saturating_sub(pad.len()).max(10)) {
            out.push_str(&start);
            out.push_str(&line);
            out.push('\n');
            start = pad.clone();
        }
    }
}
