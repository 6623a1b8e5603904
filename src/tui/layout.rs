//! Where each part of the screen goes and how far the lesson text scrolls: geometry
//! only, so that `update` (which clamps the scroll) and the view (which draws) share it
//! without the state reaching up into the view.

use crate::text::{to_ascii, typeset, wrap};
use ratatui::layout::Rect;

/// The lesson's text as shown: its paragraphs and the "Try this" prompt.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LessonText {
    pub paragraphs: Vec<String>,
    pub try_this: Option<String>,
}

/// Smallest terminal the layout is drawn in; below it a message says what is needed.
pub const MIN_WIDTH: u16 = 64;
pub const MIN_HEIGHT: u16 = 20;
/// Width of the parameter panel, borders included.
pub const PANEL_WIDTH: u16 = 26;
/// Rows of lesson text at least, where the terminal has them (80×24 has).
const MIN_TEXT_ROWS: u16 = 14;
/// Rows the figure keeps at least beside the text.
const MIN_FIGURE_ROWS: u16 = 8;

/// Where each part of the screen goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Areas {
    pub header: Rect,
    pub panel: Rect,
    pub text: Rect,
    pub figure: Option<Rect>,
    pub footer: Rect,
}

/// The layout for a terminal of `area`, or None when it is too small to be usable.
/// `figure_large`: the figure takes the whole right side and the text none of it.
pub fn areas(area: Rect, has_figure: bool, figure_large: bool) -> Option<Areas> {
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        return None;
    }
    let header = Rect { height: 1, ..area };
    let footer = Rect {
        y: area.bottom() - 1,
        height: 1,
        ..area
    };
    let middle_h = area.height - 2;
    let panel = Rect {
        x: area.x,
        y: area.y + 1,
        width: PANEL_WIDTH,
        height: middle_h,
    };
    let right = Rect {
        x: area.x + PANEL_WIDTH,
        y: area.y + 1,
        width: area.width - PANEL_WIDTH,
        height: middle_h,
    };
    if !has_figure {
        return Some(Areas {
            header,
            panel,
            text: right,
            figure: None,
            footer,
        });
    }
    // The text comes first: at least MIN_TEXT_ROWS rows (a little under half the height
    // on a tall terminal), and the figure the rest. The "more below" mark goes on the
    // figure's top border, so every text row holds text.
    let fig_h = if figure_large {
        middle_h
    } else {
        let text_h = (middle_h * 9 / 20)
            .max(MIN_TEXT_ROWS)
            .min(middle_h.saturating_sub(MIN_FIGURE_ROWS));
        middle_h - text_h
    };
    let text = Rect {
        height: middle_h - fig_h,
        ..right
    };
    let figure = Rect {
        y: right.y + text.height,
        height: fig_h,
        ..right
    };
    Some(Areas {
        header,
        panel,
        text,
        figure: Some(figure),
        footer,
    })
}

/// One wrapping: the text, the alphabet, the pane's width and the lines.
type Wrapped = (LessonText, bool, u16, Vec<(String, bool)>);

thread_local! {
    /// The last few wrappings asked for. One frame and one update ask for the same one
    /// several times (the text pane, the panel's "text 1–14 of N", the scroll limits),
    /// and the text only changes with the lesson, the parameters or the width, while
    /// wrapping with the no-break rules is the largest part of drawing a frame.
    static WRAPPED: std::cell::RefCell<Vec<Wrapped>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// How many wrappings [`WRAPPED`] keeps (a lesson at two widths, in both alphabets).
const KEPT: usize = 4;

/// The lesson text as wrapped lines for a pane `cols` wide: paragraphs separated by blank
/// lines, then the "Try this" prompt. The bool marks lines of the prompt.
pub fn text_lines(text: &LessonText, ascii: bool, cols: u16) -> Vec<(String, bool)> {
    let kept = WRAPPED.with_borrow(|kept| {
        kept.iter()
            .find(|(t, a, w, _)| *a == ascii && *w == cols && t == text)
            .map(|(.., lines)| lines.clone())
    });
    if let Some(lines) = kept {
        return lines;
    }
    let lines = wrap_text(text, ascii, cols);
    WRAPPED.with_borrow_mut(|kept| {
        if kept.len() >= KEPT {
            kept.remove(0);
        }
        kept.push((text.clone(), ascii, cols, lines.clone()));
    });
    lines
}

fn wrap_text(text: &LessonText, ascii: bool, cols: u16) -> Vec<(String, bool)> {
    let cols = usize::from(cols.saturating_sub(2)).max(8);
    let say = |s: &str| {
        let s = typeset(s);
        if ascii { to_ascii(&s) } else { s }
    };
    let mut lines = Vec::new();
    for para in &text.paragraphs {
        if !lines.is_empty() {
            lines.push((String::new(), false));
        }
        lines.extend(wrap(&say(para), cols).into_iter().map(|l| (l, false)));
    }
    if let Some(t) = &text.try_this {
        if !lines.is_empty() {
            lines.push((String::new(), false));
        }
        let prompt = say(&format!("Try this: {t}"));
        lines.extend(wrap(&prompt, cols).into_iter().map(|l| (l, true)));
    }
    lines
}

/// How far `text` can scroll in a terminal of `size` (columns, rows), with or without a
/// figure beside it (`figure_large`: the figure has the whole right side).
pub fn max_scroll(
    size: (u16, u16),
    has_figure: bool,
    figure_large: bool,
    text: &LessonText,
    ascii: bool,
) -> u16 {
    let (n, rows) = fill(size, has_figure, figure_large, text, ascii);
    u16::try_from(n.saturating_sub(rows)).unwrap_or(u16::MAX)
}

/// Whether a line of the "Try this" prompt is in view with the text scrolled to `scroll`.
pub fn prompt_in_view(
    size: (u16, u16),
    has_figure: bool,
    figure_large: bool,
    text: &LessonText,
    ascii: bool,
    scroll: u16,
) -> bool {
    let (w, h) = size;
    let Some(a) = areas(Rect::new(0, 0, w, h), has_figure, figure_large) else {
        return false;
    };
    let lines = text_lines(text, ascii, a.text.width);
    let rows = text_rows(lines.len(), usize::from(a.text.height), a.figure.is_some());
    let top = usize::from(scroll).min(lines.len().saturating_sub(rows));
    lines.iter().skip(top).take(rows).any(|(_, prompt)| *prompt)
}

/// How many rows of lesson text are in view in a terminal of `size` (a page).
pub fn text_page(
    size: (u16, u16),
    has_figure: bool,
    figure_large: bool,
    text: &LessonText,
    ascii: bool,
) -> u16 {
    let (_, rows) = fill(size, has_figure, figure_large, text, ascii);
    u16::try_from(rows).unwrap_or(1).max(1)
}

/// The lines of `text` and the rows that show them, in a terminal of `size`.
fn fill(
    size: (u16, u16),
    has_figure: bool,
    figure_large: bool,
    text: &LessonText,
    ascii: bool,
) -> (usize, usize) {
    let (w, h) = size;
    let Some(a) = areas(Rect::new(0, 0, w, h), has_figure, figure_large) else {
        return (0, 1);
    };
    let n = text_lines(text, ascii, a.text.width).len();
    (
        n,
        text_rows(n, usize::from(a.text.height), a.figure.is_some()),
    )
}

/// How many rows of a pane `height` high hold text: all of them when the text fits or
/// the "more" mark goes on the figure's border below (`marked_below`), otherwise all but
/// the last, which says that there is more, so that no marker ever hides a word.
pub fn text_rows(lines: usize, height: usize, marked_below: bool) -> usize {
    if lines > height && height > 1 && !marked_below {
        height - 1
    } else {
        height
    }
}

#[cfg(test)]
mod kept_wrapping {
    use super::*;

    /// What the kept wrappings hand back is always the wrapping of the text asked for:
    /// a changed word, width or alphabet is wrapped anew, and an old one comes back whole.
    #[test]
    fn a_kept_wrapping_is_never_served_for_another_text() {
        let text = |word: &str| LessonText {
            paragraphs: vec![format!(
                "The amplitude {word} is A = 0.3536 m at ω = 2.646 s⁻¹, which is ω_r."
            )],
            try_this: Some("Predict where the peak moves, then change b.".to_string()),
        };
        let (a, b) = (text("here"), text("there"));
        let asks = [
            (&a, false, 30),
            (&b, false, 30),
            (&a, true, 30),
            (&a, false, 44),
            (&a, false, 30),
        ];
        for _ in 0..2 {
            for &(t, ascii, cols) in &asks {
                assert_eq!(text_lines(t, ascii, cols), wrap_text(t, ascii, cols));
            }
        }
        assert_ne!(text_lines(&a, false, 30), text_lines(&b, false, 30));
    }
}
