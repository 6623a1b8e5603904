//! Boxes drawn over the lesson: help, contents, setups, the command line.

use super::{block, fit, say};
use crate::model::SETUPS;
use crate::text::wrap;
use crate::tui::input::KEYS;
use crate::tui::state::App;
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Clear, Paragraph, Widget};

/// A centred rectangle of at most `w`×`h` inside `area`.
fn centred(area: Rect, w: u16, h: u16) -> Rect {
    let w = w.min(area.width);
    let h = h.min(area.height);
    Rect {
        x: area.x + (area.width - w) / 2,
        y: area.y + (area.height - h) / 2,
        width: w,
        height: h,
    }
}

fn boxed(area: Rect, buf: &mut Buffer, theme: &Theme, title: &str, lines: Vec<Line>, w: u16) {
    let h = u16::try_from(lines.len())
        .unwrap_or(u16::MAX)
        .saturating_add(2);
    let rect = centred(area, w, h);
    Clear.render(rect, buf);
    let b = block(format!(" {} ", say(theme, title)), theme);
    let inner = b.inner(rect);
    b.render(rect, buf);
    Paragraph::new(lines).render(inner, buf);
}

pub fn help(area: Rect, buf: &mut Buffer, theme: &Theme) {
    let key_w = KEYS
        .iter()
        .map(|(k, _)| crate::text::width(&say(theme, k)))
        .max()
        .unwrap_or(0);
    let what_w = KEYS
        .iter()
        .map(|(_, w)| crate::text::width(&say(theme, w)))
        .max()
        .unwrap_or(0);
    // The box as wide as its longest row, or the screen; a row too long for a narrow
    // screen wraps under its description rather than being cut.
    let w = u16::try_from(key_w + what_w + 5)
        .unwrap_or(u16::MAX)
        .min(area.width);
    let room = usize::from(w).saturating_sub(key_w + 5).max(8);
    let mut lines: Vec<Line> = Vec::new();
    for (k, what) in KEYS {
        let k = say(theme, k);
        let pad = key_w.saturating_sub(crate::text::width(&k));
        for (i, part) in wrap(&say(theme, what), room).into_iter().enumerate() {
            let head = if i == 0 {
                format!(" {k}{} ", " ".repeat(pad))
            } else {
                " ".repeat(key_w + 2)
            };
            lines.push(Line::from(vec![
                Span::styled(head, theme.heading()),
                Span::raw(part),
            ]));
        }
    }
    // The way out is in the title, so it shows however short the screen.
    boxed(area, buf, theme, "Keys · Esc or ? closes", lines, w);
}

pub fn contents(app: &App, cursor: usize, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let w = area.width.saturating_sub(8).min(60);
    let cols = usize::from(w.saturating_sub(4));
    let lines = app
        .lessons
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let marker = if i == cursor { ">" } else { " " };
            let text = fit(
                &say(theme, &format!("{marker}{:>2}  {}", i + 1, l.title)),
                cols,
            );
            let style = if i == cursor {
                theme.selected()
            } else if i == app.lesson {
                theme.heading()
            } else {
                theme.text()
            };
            Line::from(Span::styled(text, style))
        })
        .collect();
    boxed(
        area,
        buf,
        theme,
        "Contents · a number or ↑↓, Enter opens",
        lines,
        w,
    );
}

pub fn setups(cursor: usize, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let w = area.width.saturating_sub(6).min(72);
    let cols = usize::from(w.saturating_sub(4));
    let mut lines = Vec::new();
    for (i, s) in SETUPS.iter().enumerate() {
        let marker = if i == cursor { ">" } else { " " };
        let style = if i == cursor {
            theme.selected()
        } else {
            theme.heading()
        };
        lines.push(Line::from(Span::styled(
            fit(&say(theme, &format!("{marker}{} {}", i + 1, s.name)), cols),
            style,
        )));
        for l in wrap(&say(theme, s.shows), cols.saturating_sub(4)) {
            lines.push(Line::from(Span::styled(format!("    {l}"), theme.dim())));
        }
    }
    boxed(area, buf, theme, "Choose a setup (Enter)", lines, w);
}

/// The command line's screen: the line itself from the left edge, one row after another
/// in full (never wrapped at a word), so that a selection of it is the whole command.
/// The terminal loop writes the same characters again as one run of text, which the
/// terminal wraps itself and so copies as one line.
pub fn command(app: &App, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let rect = Rect {
        y: area.y + 1,
        height: area.height.saturating_sub(2),
        ..area
    };
    Clear.render(rect, buf);
    let cols = usize::from(area.width.max(1));
    let mut lines: Vec<Line> = vec![Line::from(Span::styled(
        fit(
            &say(theme, " This command opens this screen with these values:"),
            cols,
        ),
        theme.heading(),
    ))];
    lines.push(Line::from(""));
    let (_, command) = command_rows(app, area);
    let chars: Vec<char> = command.chars().collect();
    for chunk in chars.chunks(cols) {
        lines.push(Line::from(chunk.iter().collect::<String>()));
    }
    lines.push(Line::from(""));
    for l in wrap(
        &say(
            theme,
            "Select it to copy (most terminals need Shift held while the tutor reads the \
             mouse wheel). Esc closes.",
        ),
        cols.saturating_sub(1),
    ) {
        lines.push(Line::from(Span::styled(format!(" {l}"), theme.dim())));
    }
    Paragraph::new(lines).render(rect, buf);
}

/// The row the command line starts on in `area`, and the line (in the screen's
/// alphabet, one cell a character).
pub fn command_rows(app: &App, area: Rect) -> (u16, String) {
    let line: String = app
        .command_line()
        .chars()
        .map(|c| {
            if crate::text::width(c.encode_utf8(&mut [0; 4])) == 1 {
                c
            } else {
                '?'
            }
        })
        .collect();
    (area.y + 3, line)
}
