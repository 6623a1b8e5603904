//! The parameter panel: the seven inputs, then what they imply.

use super::{block, say};
use crate::format::num;
use crate::model::Param;
use crate::text::wrap;
use crate::tui::edit::LineEdit;
use crate::tui::state::{App, Mode};
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

pub fn render(app: &App, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let block = block(" Parameters ", theme);
    let inner = block.inner(area);
    block.render(area, buf);
    let cols = usize::from(inner.width);
    let a = &app.analysis;
    let mut lines: Vec<Line> = Vec::new();

    for &param in &Param::ALL {
        let selected = param == app.selected;
        let symbol = say(theme, param.symbol());
        let unit = say(theme, param.unit());
        let row = match (&app.mode, selected) {
            (Mode::Edit { line, .. }, true) => edit_row(&symbol, line, cols, theme),
            _ => {
                let marker = if selected { ">" } else { " " };
                let text = format!(
                    "{marker}{symbol:<3}{:>10} {unit}",
                    crate::describe::param_value(a, param)
                );
                let style = if selected {
                    theme.selected()
                } else {
                    theme.text()
                };
                Line::from(Span::styled(pad(&text, cols), style))
            }
        };
        lines.push(row);
    }
    lines.push(Line::from(Span::styled(
        if theme.look.ascii {
            "-".repeat(cols)
        } else {
            "─".repeat(cols)
        },
        theme.dim(),
    )));
    let derived = |label: &str, value: String, unit: &str| {
        Line::from(format!(
            " {:<3}{:>10} {}",
            say(theme, label),
            value,
            say(theme, unit)
        ))
    };
    lines.push(derived(
        "p",
        crate::format::sig(a.p, crate::describe::case_digits(a)),
        "s⁻¹",
    ));
    lines.push(derived("ω0", num(a.omega0), "s⁻¹"));
    lines.push(derived(
        "ω_r",
        a.resonance.omega_r().map_or("none".to_string(), num),
        if a.resonance.omega_r().is_some() {
            "s⁻¹"
        } else {
            ""
        },
    ));
    // More of what the values imply, in the rows that are free under the panel.
    let mut extra: Vec<Line> = Vec::new();
    if let Some(z) = a.zeta {
        extra.push(derived("ζ", crate::format::sig(z, 4), ""));
    }
    if let (Some(amp), Some(phi)) = (a.amplitude(), a.phase()) {
        extra.push(derived("A", num(amp), "m"));
        extra.push(derived("φ", num(phi), "rad"));
    }
    let at = lines.len();
    lines.push(Line::from(vec![
        Span::raw(" "),
        Span::styled(a.case().label(), theme.heading()),
    ]));
    if a.unbounded() {
        lines.push(Line::from(Span::styled(
            " grows without bound",
            theme.error(),
        )));
    }
    lines.push(Line::from(Span::styled(
        format!(" {}", super::fit(app.setup_name(), cols.saturating_sub(1))),
        theme.dim(),
    )));
    // The ghost's values where they differ, and its amplitude: what `g` kept.
    if let Some(g) = &app.ghost {
        let mark = if theme.look.ascii { "o" } else { "░" };
        lines.push(Line::from(Span::styled(
            format!(" ghost {mark} (G clears)"),
            theme.dim(),
        )));
        for &param in &Param::ALL {
            if g.params.get(param) != app.params.get(param) {
                lines.push(Line::from(Span::styled(
                    format!(
                        " {:<3}{:>10} {}",
                        say(theme, param.symbol()),
                        num(g.params.get(param)),
                        say(theme, param.unit())
                    ),
                    theme.dim(),
                )));
            }
        }
        if let Some(amp) = g.analysis.amplitude() {
            lines.push(Line::from(Span::styled(
                format!(" {:<3}{:>10} m", "A", num(amp)),
                theme.dim(),
            )));
        }
    }

    // Messages: an input error first, else the last status.
    let message = match &app.mode {
        Mode::Edit { error: Some(e), .. } => Some((format!("error: {e}"), theme.error())),
        Mode::Edit { line, .. } => {
            let buffer = &line.text();
            // What Enter would set, read as it is typed.
            let reading = if buffer.trim().is_empty() {
                String::new()
            } else {
                let allowed = crate::tui::state::typed_value(app.selected, buffer).is_ok();
                match crate::tui::state::reading(buffer) {
                    Some(v) => format!(
                        "reads as {} = {} {}{}; ",
                        app.selected.symbol(),
                        crate::format::sig(v, 4),
                        app.selected.unit(),
                        if allowed { "" } else { ", not allowed" }
                    ),
                    None => "not a value yet; ".to_string(),
                }
            };
            Some((
                format!(
                    "{reading}{} in {}, {}",
                    app.selected.name(),
                    app.selected.unit(),
                    app.selected.rule()
                ),
                theme.dim(),
            ))
        }
        _ => app.status.as_ref().map(|s| (s.clone(), theme.dim())),
    };
    let mut place_lines = Vec::new();
    if let Some(place) = reading_place(app) {
        place_lines.push(Line::from(""));
        for l in wrap(&say(theme, &place), cols.saturating_sub(1)) {
            place_lines.push(Line::from(Span::styled(format!(" {l}"), theme.dim())));
        }
    }
    let mut message_lines = Vec::new();
    if let Some((text, style)) = message {
        message_lines.push(Line::from(""));
        for l in wrap(&say(theme, &text), cols.saturating_sub(1)) {
            message_lines.push(Line::from(Span::styled(format!(" {l}"), style)));
        }
    }
    // The extra rows only where the message still fits under them.
    let room = usize::from(inner.height);
    if lines.len() + extra.len() + place_lines.len() + message_lines.len() <= room {
        lines.splice(at..at, extra);
        lines.extend(place_lines);
    } else if lines.len() + extra.len() + message_lines.len() <= room {
        lines.splice(at..at, extra);
    }
    lines.extend(message_lines);
    Paragraph::new(lines).render(inner, buf);
}

/// Where the reader is in the lesson text: "text 1–14 of 39", when it does not all fit.
fn reading_place(app: &App) -> Option<String> {
    if app.mode != Mode::Normal {
        return None;
    }
    let (w, h) = app.size;
    let areas = super::app_areas(app, Rect::new(0, 0, w, h))?;
    let n = super::text_lines(app, areas.text.width).len();
    let rows = usize::from(super::text_page(app));
    if n <= rows && !app.figure_large {
        return None;
    }
    // The first line the text pane shows: the scroll, within its end (as drawn).
    let top = usize::from(app.scroll)
        .min(n.saturating_sub(rows))
        .min(n.saturating_sub(1));
    if app.figure_large || rows == 0 {
        return Some(format!("text hidden (z shows it), line {} of {n}", top + 1));
    }
    Some(format!("text {}–{} of {n}", top + 1, (top + rows).min(n)))
}

/// The row being typed in: the panel's own margin and columns, `symbol = ` and the text,
/// with the cursor a cell of its own and the text scrolled to keep it in view.
fn edit_row<'a>(symbol: &str, line: &LineEdit, cols: usize, theme: &Theme) -> Line<'a> {
    let head = format!(">{symbol:<3}= ");
    let room = cols.saturating_sub(crate::text::width(&head)).max(1);
    let mut spans = vec![Span::styled(head, theme.selected())];
    spans.extend(super::edit_spans(line, room, true, theme));
    Line::from(spans)
}

/// `s` padded with spaces to `cols` columns, so a reversed row spans the panel.
fn pad(s: &str, cols: usize) -> String {
    let w = crate::text::width(s);
    if w >= cols {
        super::fit(s, cols)
    } else {
        format!("{s}{}", " ".repeat(cols - w))
    }
}
