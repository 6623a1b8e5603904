//! Where each part of the screen goes and how far the lesson text scrolls: geometry
//! only, so that `update` (which clamps the scroll) and the view (which draws) share it
//! without the state reaching up into the view.

use crate::text::{to_ascii, wrap};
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
pub fn areas(area: Rect, has_figure: bool) -> Option<Areas> {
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
    // The figure takes a little over half the height; the text scrolls in the rest.
    let fig_h = (middle_h * 11 / 20).clamp(11, middle_h.saturating_sub(6).max(11));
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

/// The lesson text as wrapped lines for a pane `cols` wide: paragraphs separated by blank
/// lines, then the "Try this" prompt. The bool marks lines of the prompt.
pub fn text_lines(text: &LessonText, ascii: bool, cols: u16) -> Vec<(String, bool)> {
    let cols = usize::from(cols.saturating_sub(2)).max(8);
    let say = |s: &str| if ascii { to_ascii(s) } else { s.to_string() };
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
/// figure beside it.
pub fn max_scroll(size: (u16, u16), has_figure: bool, text: &LessonText, ascii: bool) -> u16 {
    let (w, h) = size;
    let Some(a) = areas(Rect::new(0, 0, w, h), has_figure) else {
        return 0;
    };
    let n = text_lines(text, ascii, a.text.width).len();
    let rows = text_rows(n, usize::from(a.text.height));
    u16::try_from(n.saturating_sub(rows)).unwrap_or(u16::MAX)
}

/// How many rows of a pane `height` high hold text: all of them when the text fits,
/// otherwise all but the last, which says that there is more, so that no marker ever
/// hides a word.
pub fn text_rows(lines: usize, height: usize) -> usize {
    if lines > height && height > 1 {
        height - 1
    } else {
        height
    }
}
