//! The parameter panel: the seven inputs, then what they imply.

use super::{block, say};
use crate::format::num;
use crate::model::Param;
use crate::text::wrap;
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
            (Mode::Edit { buffer, .. }, true) => {
                let head = format!("{symbol:<3}= ");
                let room = cols.saturating_sub(crate::text::width(&head));
                let text = format!("{head}{}", super::tail_fit(&format!("{buffer}_"), room));
                Line::from(Span::styled(pad(&text, cols), theme.selected()))
            }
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

    // Messages: an input error first, else the last status.
    let message = match &app.mode {
        Mode::Edit { error: Some(e), .. } => Some((format!("error: {e}"), theme.error())),
        Mode::Edit { .. } => Some((
            format!(
                "{} in {}, {}",
                app.selected.name(),
                app.selected.unit(),
                app.selected.rule()
            ),
            theme.dim(),
        )),
        _ => app.status.as_ref().map(|s| (s.clone(), theme.dim())),
    };
    if let Some((text, style)) = message {
        lines.push(Line::from(""));
        for l in wrap(&say(theme, &text), cols.saturating_sub(1)) {
            lines.push(Line::from(Span::styled(format!(" {l}"), style)));
        }
    }
    Paragraph::new(lines).render(inner, buf);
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
