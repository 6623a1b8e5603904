//! The checkpoint box: over the panel and the lesson text, leaving the figure below it
//! in view (as much of it as the box leaves room for), so the change can be watched.

use super::{block, say};
use crate::lessons::checkpoint::Ask;
use crate::text::wrap;
use crate::tui::state::App;
use crate::tui::theme::Theme;
use crate::tui::words::{self, Happened};
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Clear, Paragraph, Widget};

/// The footer's keys while the checkpoint is open.
pub fn keys(app: &App) -> &'static str {
    let Some(run) = &app.checkpoints.run else {
        return "";
    };
    let number = app
        .lessons
        .get(run.lesson)
        .and_then(|l| l.checkpoint.as_ref())
        .is_some_and(|c| matches!(c.ask, Ask::Number { .. }));
    match (&run.answered, number) {
        (Some(d), _) if !d.undone && d.after != d.before => "r undo the change · Esc close",
        (Some(_), _) => "Esc close",
        (None, true) => "type a number · Enter commit · Esc close",
        (None, false) => "a letter commits · Esc close",
    }
}

/// The lines of the box, `cols` wide.
pub fn lines(app: &App, cols: usize, theme: &Theme) -> Vec<Line<'static>> {
    let mut out = Vec::new();
    let Some(run) = &app.checkpoints.run else {
        return out;
    };
    let Some(lesson) = app.lessons.get(run.lesson) else {
        return out;
    };
    let Some(cp) = &lesson.checkpoint else {
        return out;
    };
    let push = |out: &mut Vec<Line<'static>>, text: &str, style: Style, indent: usize| {
        let w = cols.saturating_sub(indent).max(8);
        for (i, l) in wrap(&say(theme, text), w).into_iter().enumerate() {
            let pad = if i == 0 { 1 } else { indent.max(1) };
            out.push(Line::from(Span::styled(
                format!("{}{l}", " ".repeat(pad)),
                style,
            )));
        }
    };
    let (a, c) = (&app.analysis, &app.curves);
    let Some(done) = &run.answered else {
        let (question, choices) = cp.asked(a, c);
        push(&mut out, &question, theme.heading(), 1);
        for choice in &choices {
            push(&mut out, choice, theme.text(), 4);
        }
        if let Ask::Number { .. } = &cp.ask {
            let cursor = if theme.look.ascii { "_" } else { "▏" };
            push(
                &mut out,
                &format!("Your prediction: {}{cursor}", run.input),
                theme.accent(),
                1,
            );
        }
        if let Some(e) = &run.error {
            push(&mut out, e, theme.error(), 1);
        }
        return out;
    };
    let Some(w) = words::checkpoint_words(lesson, done, a, c) else {
        return out;
    };
    let style = if w.right {
        theme.accent()
    } else {
        theme.error()
    };
    push(
        &mut out,
        &format!("You predicted: {}  ({})", w.given, w.mark),
        style,
        3,
    );
    if let Some(answer) = &w.answer {
        push(&mut out, &format!("The answer: {answer}"), theme.text(), 3);
    }
    match &w.happened {
        Happened::Refused(e) => push(&mut out, &format!("No change made: {e}"), theme.error(), 3),
        Happened::Told(change) => push(&mut out, change, theme.accent(), 3),
        Happened::Watched(what) => {
            let lead = if done.undone {
                "Undone with r; the change was"
            } else {
                "What happened"
            };
            push(
                &mut out,
                &format!("{lead}: {}", what.join(" · ")),
                theme.text(),
                3,
            );
        }
        Happened::Nothing => {}
    }
    push(&mut out, &w.explain, theme.text(), 1);
    if let Some(m) = &w.misconception {
        push(&mut out, m, theme.error(), 3);
    }
    if let Some(see) = &w.see {
        push(&mut out, see, theme.dim(), 3);
    }
    if !w.first {
        push(&mut out, words::FIRST_ANSWER_KEPT, theme.dim(), 1);
    }
    out
}

/// Draws the box from under the header down as far as its lines need, at most to the
/// footer.
pub fn render(app: &App, header: Rect, footer: Rect, buf: &mut Buffer, theme: &Theme) {
    let width = header.width;
    let lines = lines(app, usize::from(width.saturating_sub(3)), theme);
    let room = footer.y.saturating_sub(header.bottom());
    let h = u16::try_from(lines.len())
        .unwrap_or(u16::MAX)
        .saturating_add(2)
        .min(room);
    let rect = Rect {
        x: header.x,
        y: header.bottom(),
        width,
        height: h,
    };
    Clear.render(rect, buf);
    let b = block(" Checkpoint ", theme);
    let inner = b.inner(rect);
    b.render(rect, buf);
    Paragraph::new(lines).render(inner, buf);
}
