//! Columns in plain text: a table's line as it is (within the width), padding by the
//! width a reader sees; and the names of a table's rows, one per student's file.

use crate::practice::command::layout::{TextLayout, as_typed};
use std::path::{Path, PathBuf};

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

/// A name for each of `files` from `name_of`, or the file's path where two would share
/// one, so that no two rows of a class have the same name; a control character or a
/// bidirectional override in it is shown as its escape (a name is printed and put in
/// JSON and CSV).
pub fn distinct_names(files: &[PathBuf], name_of: impl Fn(&Path) -> String) -> Vec<String> {
    let names: Vec<String> = files.iter().map(|f| name_of(f)).collect();
    names
        .iter()
        .zip(files)
        .map(|(n, f)| {
            let name = if names.iter().filter(|m| *m == n).count() > 1 {
                f.display().to_string()
            } else {
                n.clone()
            };
            crate::text::sanitize(&name)
        })
        .collect()
}
