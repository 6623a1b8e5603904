//! Columns in plain text: a table's line as it is (within the width), padding by the
//! width a reader sees.

use crate::practice::command::layout::{TextLayout, as_typed};

/// One line of a table, as it is (wrapping would close up its columns), in ASCII if
/// asked for, indented by `indent` spaces; a line wider than the layout is wrapped all
/// the same, so nothing runs past the width.
pub fn line(out: &mut String, text: &str, indent: usize, layout: TextLayout) {
    let text = ascii_if(text, layout);
    if indent + crate::text::width(&text) > layout.width {
        as_typed(out, &text, indent, layout);
        return;
    }
    out.push_str(&" ".repeat(indent));
    out.push_str(&text);
    out.push('\n');
}

/// `text` in ASCII if the layout asks for it.
pub fn ascii_if(text: &str, layout: TextLayout) -> String {
    if layout.ascii {
        crate::text::to_ascii(text)
    } else {
        text.to_string()
    }
}

/// `s` padded on the right to `w` columns.
pub fn pad(s: &str, w: usize) -> String {
    format!("{s}{}", " ".repeat(w.saturating_sub(crate::text::width(s))))
}

/// `s` padded on the left to `w` columns.
pub fn pad_left(s: &str, w: usize) -> String {
    format!("{}{s}", " ".repeat(w.saturating_sub(crate::text::width(s))))
}
