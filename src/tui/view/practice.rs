//! The Practice screen: the question, the answer being typed, feedback, hints, the worked
//! solution, and the student's record.

use super::{block, fit, say};
use crate::practice::question::{Question, Topic};
use crate::text::wrap;
use crate::tui::input::PRACTICE_KEYS;
use crate::tui::practice::{EXAM_MINUTES, Feedback, Practice};
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

const RECORD_WIDTH: u16 = 30;

fn push_wrapped(
    lines: &mut Vec<Line<'static>>,
    theme: &Theme,
    text: &str,
    cols: usize,
    style: Style,
) {
    for l in wrap(&say(theme, text), cols) {
        lines.push(Line::from(Span::styled(format!(" {l}"), style)));
    }
}

/// Items laid out on lines `cols` wide, joined by " · ", as few lines as they take.
fn key_lines(items: &[String], cols: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for item in items {
        let candidate = if line.is_empty() {
            format!(" {item}")
        } else {
            format!("{line} · {item}")
        };
        if crate::text::width(&candidate) > cols && !line.is_empty() {
            lines.push(std::mem::take(&mut line));
            line = format!(" {item}");
        } else {
            line = candidate;
        }
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

pub fn render(p: &Practice, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let cols = usize::from(area.width);
    let items: Vec<String> = if p.exam.as_ref().is_some_and(|e| e.result().is_some()) {
        vec![
            "Enter or PgDn back to practice".into(),
            "Esc lessons".into(),
        ]
    } else if p.exam.is_some() {
        vec![
            "Enter answer".into(),
            "PgDn skip".into(),
            "Esc back to lessons (the round goes on)".into(),
        ]
    } else {
        let done = p.session.is_finished();
        PRACTICE_KEYS
            .iter()
            .map(|(k, w)| {
                let what = if *k == "Enter" && done {
                    "next"
                } else {
                    w.split(' ').next().unwrap_or(w)
                };
                format!("{k} {what}")
            })
            .collect()
    };
    let items: Vec<String> = items.iter().map(|i| say(theme, i)).collect();
    // Every key in view: a second footer line rather than a key cut off.
    let footer_lines = key_lines(&items, cols);
    let footer_rows = u16::try_from(footer_lines.len().clamp(1, 2)).unwrap_or(1);
    let header = Rect { height: 1, ..area };
    let footer = Rect {
        y: area.bottom() - footer_rows,
        height: footer_rows,
        ..area
    };
    let body = Rect {
        y: area.y + 1,
        height: area.height - 1 - footer_rows,
        ..area
    };
    let seed = p.session.seed();
    let score = p.session.score();
    let short = format!(" resonance · Practice · seed {seed} · {}", score.summary());
    let long = format!(
        " resonance · Practice · seed {seed} (resonance practice --seed {seed}) · {}",
        score.summary()
    );
    let title = if crate::text::width(&say(theme, &long)) <= cols {
        long
    } else {
        short
    };
    buf.set_style(header, theme.bar());
    buf.set_string(
        header.x,
        header.y,
        fit(&say(theme, &title), cols),
        theme.bar(),
    );
    buf.set_style(footer, theme.bar());
    for (i, line) in footer_lines.iter().take(2).enumerate() {
        let y = footer.y + u16::try_from(i).unwrap_or(0);
        buf.set_string(footer.x, y, fit(&say(theme, line), cols), theme.bar());
    }

    // Below 80 columns the question needs the whole width; the score stays in the title.
    let record_width = if body.width >= 80 { RECORD_WIDTH } else { 0 };
    let question_area = Rect {
        width: body.width - record_width,
        ..body
    };
    let record_area = Rect {
        x: body.x + body.width - record_width,
        width: record_width,
        ..body
    };
    match &p.exam {
        Some(_) => exam(p, question_area, buf, theme),
        None => question(p, question_area, buf, theme),
    }
    if record_width > 0 {
        record(p, record_area, buf, theme);
    }
}

fn answer_line(p: &Practice, theme: &Theme, cols: usize, form: &str) -> Vec<Line<'static>> {
    let mut lines = Vec::new();
    push_wrapped(
        &mut lines,
        theme,
        &format!("Answer as {form}. Checked to 3 significant figures (within 0.5%)."),
        cols,
        theme.dim(),
    );
    let typed = super::tail_fit(
        &format!("{}_", say(theme, &p.input)),
        cols.saturating_sub(3),
    );
    lines.push(Line::from(vec![
        Span::styled(" > ", theme.heading()),
        Span::styled(typed, theme.selected()),
    ]));
    lines
}

/// The prompt, the answer being typed and the feedback on the last try.
fn question_body(p: &Practice, q: &Question, theme: &Theme, cols: usize) -> Vec<Line<'static>> {
    let mut lines = Vec::new();
    push_wrapped(&mut lines, theme, &q.prompt, cols, theme.text());
    lines.push(Line::from(""));
    // Once the question is done, the answer box has nothing more to take: its rows go to
    // the worked solution.
    if !(p.exam.is_none() && p.session.is_finished()) {
        lines.extend(answer_line(p, theme, cols, q.answer_form()));
    }
    feedback(p, &mut lines, theme, cols);
    lines
}

/// How many lines [`feedback`] takes.
fn feedback_len(p: &Practice, theme: &Theme, cols: usize) -> usize {
    let mut lines = Vec::new();
    feedback(p, &mut lines, theme, cols);
    lines.len()
}

fn feedback(p: &Practice, lines: &mut Vec<Line<'static>>, theme: &Theme, cols: usize) {
    match &p.feedback {
        Some(Feedback::Right(s)) => push_wrapped(lines, theme, s, cols, theme.accent()),
        Some(Feedback::Wrong(s)) => push_wrapped(lines, theme, s, cols, theme.error()),
        Some(Feedback::Unreadable(s)) => push_wrapped(
            lines,
            theme,
            &format!("Can't read that: {s} (not counted)"),
            cols,
            theme.error(),
        ),
        Some(Feedback::Note(s)) => push_wrapped(lines, theme, s, cols, theme.dim()),
        None => {}
    }
}

fn question(p: &Practice, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let q = p.session.current();
    let b = block(
        say(
            theme,
            &format!(" Question {} · {} ", p.session.number(), q.topic.label()),
        ),
        theme,
    );
    let inner = b.inner(area);
    b.render(area, buf);
    let cols = usize::from(inner.width.saturating_sub(2));
    let mut lines = question_body(p, q, theme, cols);
    // The verdict on the last answer stays in view under the question, whatever is cut.
    let verdict = feedback_len(p, theme, cols);
    let head = lines.len();
    for (i, h) in p.session.hints_shown().iter().enumerate() {
        push_wrapped(
            &mut lines,
            theme,
            &format!("Hint {}: {h}", i + 1),
            cols,
            theme.text(),
        );
    }
    if let Some(sol) = p.session.solution() {
        lines.push(Line::from(""));
        lines.push(Line::from(Span::styled(
            " Worked solution",
            theme.heading(),
        )));
        for para in sol.split('\n') {
            push_wrapped(&mut lines, theme, para, cols, theme.text());
        }
        push_wrapped(
            &mut lines,
            theme,
            "Enter or PgDn: next question. Ctrl-L: see this in its lesson.",
            cols,
            theme.dim(),
        );
    } else if p.session.hints_left() > 0 {
        push_wrapped(
            &mut lines,
            theme,
            &format!("Stuck? Tab gives a hint ({} left).", p.session.hints_left()),
            cols,
            theme.dim(),
        );
    }
    // Longer than the box: keep the question and the answer line at the top and the
    // newest lines under them, and say that lines between were left out.
    let h = usize::from(inner.height);
    if lines.len() > h {
        // The question gets at most half the box, so the newest lines (the worked
        // solution) always have room.
        let question = (head - verdict).min(h / 2);
        let verdict = verdict.min(h.saturating_sub(question + 2));
        let tail = h.saturating_sub(question + verdict + 1);
        let mut shown: Vec<Line<'static>> = lines.iter().take(question).cloned().collect();
        shown.extend(lines[head - verdict..head].iter().cloned());
        shown.push(Line::from(Span::styled(
            fit(&say(theme, " … (lines left out for room)"), cols + 2),
            theme.dim(),
        )));
        shown.extend(lines.iter().skip(lines.len() - tail).cloned());
        lines = shown;
    }
    Paragraph::new(lines).render(inner, buf);
}

fn exam(p: &Practice, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let Some(round) = &p.exam else { return };
    let now = std::time::Instant::now();
    if let Some(result) = round.result() {
        let b = block(
            say(theme, &format!(" Exam round marked: {} ", result.summary())),
            theme,
        );
        let inner = b.inner(area);
        b.render(area, buf);
        let cols = usize::from(inner.width.saturating_sub(2));
        let mut lines = Vec::new();
        for (i, m) in result.marks.iter().enumerate() {
            let verdict = if m.correct { "right" } else { "wrong" };
            let given = m.given.as_deref().unwrap_or("(no answer)");
            let style = if m.correct {
                theme.accent()
            } else {
                theme.error()
            };
            push_wrapped(
                &mut lines,
                theme,
                &format!(
                    "{}. {}: {verdict}. You: {given}. Answer: {}",
                    i + 1,
                    m.topic.label(),
                    m.answer
                ),
                cols,
                style,
            );
        }
        lines.push(Line::from(""));
        push_wrapped(
            &mut lines,
            theme,
            "Enter or PgDn: back to practice with hints.",
            cols,
            theme.dim(),
        );
        Paragraph::new(lines).render(inner, buf);
        return;
    }
    let left = round.remaining(now).map_or(String::new(), |d| {
        format!(", {}:{:02} left", d.as_secs() / 60, d.as_secs() % 60)
    });
    let q = round.current();
    let b = block(
        say(
            theme,
            &format!(
                " Exam {}/{}{left} · {} ",
                round.position() + 1,
                round.len(),
                q.topic.label()
            ),
        ),
        theme,
    );
    let inner = b.inner(area);
    b.render(area, buf);
    let cols = usize::from(inner.width.saturating_sub(2));
    let mut lines = question_body(p, q, theme, cols);
    push_wrapped(
        &mut lines,
        theme,
        &format!(
            "{} questions, {EXAM_MINUTES} minutes, no hints; marked at the end.",
            round.len()
        ),
        cols,
        theme.dim(),
    );
    Paragraph::new(lines).render(inner, buf);
}

fn record(p: &Practice, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let b = block(" Your record ", theme);
    let inner = b.inner(area);
    b.render(area, buf);
    // Every answer is added to the store as it is given, so the store holds this
    // session's work too.
    let history = p.store.records();
    let mut lines = vec![Line::from(Span::styled(
        " topic        done 1st hint",
        theme.heading(),
    ))];
    for (topic, r) in history.all().into_iter().filter(|(_, r)| !r.is_empty()) {
        let name: String = fit(&say(theme, topic.label()), 12);
        lines.push(Line::from(format!(
            " {name:<12} {:>4} {:>3} {:>4}",
            r.attempts, r.right_first_time, r.hints_used
        )));
    }
    if history.is_empty() {
        lines.push(Line::from(Span::styled(" nothing yet", theme.dim())));
    }
    lines.push(Line::from(""));
    let weakest: Topic = p.session.suggestion(&p.store.records());
    for l in wrap(
        &say(theme, &format!("Weakest: {} (Ctrl-W)", weakest.label())),
        usize::from(inner.width.saturating_sub(1)),
    ) {
        lines.push(Line::from(Span::styled(format!(" {l}"), theme.accent())));
    }
    let saved = match p.store.path() {
        Some(path) => format!("saved to {}", path.display()),
        None => "not saved (this session only)".to_string(),
    };
    for l in wrap(&saved, usize::from(inner.width.saturating_sub(1))) {
        lines.push(Line::from(Span::styled(format!(" {l}"), theme.dim())));
    }
    for w in &p.warnings {
        for l in wrap(&say(theme, w), usize::from(inner.width.saturating_sub(1))) {
            lines.push(Line::from(Span::styled(format!(" {l}"), theme.error())));
        }
    }
    Paragraph::new(lines).render(inner, buf);
}
