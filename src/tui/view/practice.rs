//! The Practice screen: the question, the answer being typed, feedback, hints, the worked
//! solution, the exam round with its clock, setup, abandon prompt and mark sheet, and the
//! student's record. The question box scrolls (↑↓ PgUp PgDn) and keeps the answer line
//! and the verdict pinned at its foot, so they are always in view.

use super::{block, fit, say};
use crate::practice::exam::ExamRound;
use crate::practice::records::schedule;
use crate::practice::structured::StructuredQuestion;
use crate::text::wrap;
use crate::tui::input::{PARTS_KEYS, PRACTICE_KEYS};
use crate::tui::practice::{Feedback, Practice, Room, Scroll, SetupRow};
use crate::tui::theme::Theme;
use crate::tui::words::{self, Tone};
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

const RECORD_WIDTH: u16 = 30;
/// From this width the record sits beside the question; below it Ctrl-O shows it instead.
pub const RECORD_BESIDE_FROM: u16 = 100;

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

/// Like [`push_wrapped`], every line indented by `indent` spaces.
fn push_indented(
    lines: &mut Vec<Line<'static>>,
    theme: &Theme,
    text: &str,
    cols: usize,
    style: Style,
    indent: usize,
) {
    let pad = " ".repeat(indent);
    for l in wrap(&say(theme, text), cols.saturating_sub(indent).max(8)) {
        lines.push(Line::from(Span::styled(format!(" {pad}{l}"), style)));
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

fn footer_items(p: &Practice, record_hidden: bool) -> Vec<String> {
    let v = |items: &[&str]| items.iter().map(|s| s.to_string()).collect();
    if p.setup.is_some() {
        return v(&["Enter start", "↑↓ choose", "←→ change", "Esc cancel"]);
    }
    if p.abandon {
        return v(&["y abandon (it is marked)", "n carry on"]);
    }
    if p.in_round() {
        if p.structured_on_screen().is_some() {
            return v(&[
                "Enter answer",
                "Tab ↑↓ part",
                "Ctrl-N skip",
                "Ctrl-P back",
                "PgUp PgDn scroll",
                "Esc abandon",
            ]);
        }
        return v(&[
            "Enter answer",
            "Ctrl-N skip",
            "Ctrl-P back",
            "↑↓ PgUp PgDn scroll",
            "Esc abandon",
        ]);
    }
    if p.on_sheet() {
        if p.sheet.open {
            return v(&[
                "↑↓ PgUp PgDn scroll",
                "Ctrl-S or Esc mark sheet",
                "Enter practice",
            ]);
        }
        return v(&[
            "↑↓ choose",
            "Ctrl-S worked solution",
            "Enter practice",
            "Esc lessons",
        ]);
    }
    if p.show_record && record_hidden {
        return v(&["↑↓ PgUp PgDn scroll", "Ctrl-O or Esc back to the question"]);
    }
    let done = p.session.is_finished();
    let keys = if p.structured_on_screen().is_some() {
        PARTS_KEYS
    } else {
        PRACTICE_KEYS
    };
    keys.iter()
        .filter(|(k, _)| *k != "Ctrl-O" || record_hidden)
        .map(|(k, w)| {
            let what = if *k == "Enter" && done {
                "next"
            } else {
                w.split(' ').next().unwrap_or(w)
            };
            format!("{k} {what}")
        })
        .collect()
}

/// Where the parts of the Practice screen go.
struct Layout {
    header: Rect,
    footer: Rect,
    footer_lines: Vec<String>,
    /// The question box (or the record, when Ctrl-O shows it instead).
    main: Rect,
    record: Option<Rect>,
}

fn layout(p: &Practice, area: Rect, theme: &Theme) -> Layout {
    let cols = usize::from(area.width);
    let beside = area.width >= RECORD_BESIDE_FROM;
    let items: Vec<String> = footer_items(p, !beside)
        .iter()
        .map(|i| say(theme, i))
        .collect();
    // Every key in view: a second footer line rather than a key cut off.
    let footer_lines = key_lines(&items, cols);
    let footer_rows = u16::try_from(footer_lines.len().clamp(1, 2)).unwrap_or(1);
    let header = Rect { height: 1, ..area };
    let footer = Rect {
        y: area.bottom().saturating_sub(footer_rows),
        height: footer_rows,
        ..area
    };
    let body = Rect {
        y: area.y + 1,
        height: area.height.saturating_sub(1 + footer_rows),
        ..area
    };
    // Wider screens give the record some of their room, so topic names wrap less.
    let record_width = if beside {
        (RECORD_WIDTH + (area.width - RECORD_BESIDE_FROM) / 2).min(40)
    } else {
        0
    };
    let main = Rect {
        width: body.width - record_width,
        ..body
    };
    let record = beside.then_some(Rect {
        x: body.x + body.width - record_width,
        width: record_width,
        ..body
    });
    Layout {
        header,
        footer,
        footer_lines,
        main,
        record,
    }
}

/// What the question box holds: a title, lines that scroll, and lines pinned at its foot.
struct Content {
    title: String,
    body: Vec<Line<'static>>,
    pinned: Vec<Line<'static>>,
    /// The line a jump in scroll (hint, solution) brings to the top.
    anchor: Option<usize>,
    /// Lines that must be in view (the chosen question of the mark sheet); this decides
    /// the scroll instead of the stored one.
    focus: Option<(usize, usize)>,
}

/// Rows of the scrolling part, and its largest scroll, for `content` in a box with
/// `height` inner rows.
fn rows_and_room(content: &Content, height: usize) -> (usize, usize) {
    let avail = height.saturating_sub(content.pinned.len());
    let n = content.body.len();
    if n > avail {
        let rows = avail.saturating_sub(1).max(1);
        (rows, n.saturating_sub(rows))
    } else {
        (n, 0)
    }
}

/// The page size and largest scroll of the question box at `size`, so keys scroll no
/// further than there is to see.
pub fn scroll_room(p: &Practice, size: (u16, u16), theme: &Theme) -> Room {
    let area = Rect::new(0, 0, size.0, size.1);
    let l = layout(p, area, theme);
    if p.show_record && l.record.is_none() {
        return record_room(p, l.main, theme);
    }
    let inner = block("", theme).inner(l.main);
    let cols = usize::from(inner.width.saturating_sub(2)).max(8);
    let c = content(p, theme, cols);
    let (rows, room) = rows_and_room(&c, usize::from(inner.height));
    let cap = |x: usize| u16::try_from(x).unwrap_or(u16::MAX);
    Room {
        page: cap(rows.saturating_sub(1).max(1)),
        max: cap(room),
        newest: cap(c.anchor.unwrap_or(room).min(room)),
    }
}

pub fn render(p: &Practice, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let cols = usize::from(area.width);
    let l = layout(p, area, theme);
    let seed = p.session.seed();
    let score = p.session.score();
    let now = p.clock.now();
    let title = match p.exam.as_ref().filter(|e| e.is_running()) {
        Some(e) => {
            let left = e.remaining(now).map(words::clock).unwrap_or_default();
            vec![
                format!(" resonance · Exam round · {left} left · seed {seed}"),
                format!(" resonance · Exam · {left} left"),
            ]
        }
        None => {
            let exam = p
                .last_exam
                .as_ref()
                .map(|s| format!(" · exam {s}"))
                .unwrap_or_default();
            vec![
                format!(
                    " resonance · Practice · seed {seed} (resonance practice --seed {seed}) · {}{exam}",
                    score.summary()
                ),
                format!(
                    " resonance · Practice · seed {seed} · {}{exam}",
                    score.summary()
                ),
                format!(" resonance · Practice · seed {seed}{exam}"),
                format!(
                    " resonance · Practice · seed {seed}{}",
                    exam.split(" in ").next().unwrap_or_default()
                ),
            ]
        }
    };
    let title = title
        .iter()
        .find(|t| crate::text::width(&say(theme, t)) <= cols)
        .or(title.last())
        .cloned()
        .unwrap_or_default();
    buf.set_style(l.header, theme.bar());
    buf.set_string(
        l.header.x,
        l.header.y,
        fit(&say(theme, &title), cols),
        theme.bar(),
    );
    buf.set_style(l.footer, theme.bar());
    for (i, line) in l.footer_lines.iter().take(2).enumerate() {
        let y = l.footer.y + u16::try_from(i).unwrap_or(0);
        buf.set_string(l.footer.x, y, fit(&say(theme, line), cols), theme.bar());
    }
    if p.show_record && l.record.is_none() {
        record(p, l.main, buf, theme, true);
        return;
    }
    question_box(p, l.main, buf, theme);
    if let Some(r) = l.record {
        record(p, r, buf, theme, false);
    }
}

fn question_box(p: &Practice, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let probe = block("", theme).inner(area);
    let cols = usize::from(probe.width.saturating_sub(2)).max(8);
    let c = content(p, theme, cols);
    let b = block(say(theme, &c.title), theme);
    let inner = b.inner(area);
    b.render(area, buf);
    let h = usize::from(inner.height);
    let (rows, room) = rows_and_room(&c, h);
    let scroll = match c.focus {
        Some((start, end)) => end.saturating_sub(rows).min(start).min(room),
        None => match p.scroll {
            Scroll::Newest => c.anchor.unwrap_or(room).min(room),
            Scroll::Line(line) => usize::from(line).min(room),
        },
    };
    let mut lines: Vec<Line<'static>> = c.body.iter().skip(scroll).take(rows).cloned().collect();
    if room > 0 {
        let last = (scroll + rows).min(c.body.len());
        // In a question in parts ↑↓ choose a part; only the page keys scroll.
        let parts = p.structured_on_screen().is_some();
        let more = match (scroll > 0, last < c.body.len(), parts) {
            (true, true, false) => "↑↓ PgUp PgDn: more above and below",
            (true, false, false) => "↑ PgUp: more above",
            (_, _, false) => "↓ PgDn: more below",
            (true, true, true) => "PgUp PgDn: more above and below",
            (true, false, true) => "PgUp: more above",
            (_, _, true) => "PgDn: more below",
        };
        lines.push(Line::from(Span::styled(
            fit(
                &say(
                    theme,
                    &format!(" {more} (lines {}–{last} of {})", scroll + 1, c.body.len()),
                ),
                cols + 2,
            ),
            theme.dim(),
        )));
    }
    lines.extend(c.pinned);
    Paragraph::new(lines).render(inner, buf);
}

fn content(p: &Practice, theme: &Theme, cols: usize) -> Content {
    if p.setup.is_some() {
        return setup(p, theme, cols);
    }
    if let Some(s) = p.structured_on_screen() {
        return structured(p, s, theme, cols);
    }
    match &p.exam {
        Some(e) if e.is_running() => exam(p, e, theme, cols),
        Some(e) if p.sheet.open => sheet_solution(p, e, theme, cols),
        Some(e) => sheet(p, e, theme, cols),
        None => question(p, theme, cols),
    }
}

/// A question in parts: its stem and every part, each with its answer box (the chosen
/// part's has the cursor), and in practice each answered part's codes; the chosen part's
/// feedback, hints and worked solution under it. In a round, nothing is marked.
fn structured(p: &Practice, s: &StructuredQuestion, theme: &Theme, cols: usize) -> Content {
    let round = p.exam.as_ref().filter(|e| e.is_running());
    let focus = p.focus();
    let marks = if round.is_none() {
        p.session.part_marks()
    } else {
        None
    };
    let mut body = Vec::new();
    push_wrapped(&mut body, theme, &s.stem, cols, theme.text());
    let mut anchor = None;
    for (i, part) in s.parts.iter().enumerate() {
        let on = i == focus;
        body.push(Line::from(""));
        let start = body.len();
        if on && i > 0 {
            anchor = Some(start);
        }
        let head = format!("({}) {} [{}]", part.label, part.prompt, part.marks());
        for (k, l) in wrap(&say(theme, &head), cols.saturating_sub(4).max(8))
            .into_iter()
            .enumerate()
        {
            let lead = match (k, on) {
                (0, true) => "▶",
                _ => " ",
            };
            body.push(Line::from(Span::styled(
                format!(" {lead} {l}"),
                if on { theme.heading() } else { theme.text() },
            )));
        }
        // The box: the chosen part's with its cursor, the others as typed.
        let mut spans = vec![Span::styled("     > ", theme.heading())];
        match p.boxes.get(i) {
            Some(b) if on => {
                spans.extend(super::edit_spans(b, cols.saturating_sub(6), false, theme))
            }
            Some(b) => spans.push(Span::styled(
                super::fit(&super::alphabet(theme, &b.text()), cols.saturating_sub(6)),
                theme.dim(),
            )),
            None => {}
        }
        body.push(Line::from(spans));
        // Practice: the part's codes once it has an answer.
        if let Some(pm) = marks
            .as_ref()
            .and_then(|m| m.parts.get(i))
            .filter(|pm| pm.given.is_some())
        {
            let style = if pm.awarded == pm.marks {
                theme.accent()
            } else {
                theme.error()
            };
            let ft = if pm.ft { " · follow-through" } else { "" };
            push_indented(
                &mut body,
                theme,
                &format!("{} · {}/{}{ft}", pm.codes_line(), pm.awarded, pm.marks),
                cols,
                style,
                4,
            );
        }
        if on {
            if round.is_none() {
                match p.part_feedback.get(i).cloned().flatten() {
                    Some(Feedback::Right(t)) => {
                        push_indented(&mut body, theme, &t, cols, theme.accent(), 4)
                    }
                    Some(Feedback::Wrong(t)) => {
                        push_indented(&mut body, theme, &t, cols, theme.error(), 4)
                    }
                    Some(Feedback::Unreadable(t)) => push_indented(
                        &mut body,
                        theme,
                        &format!("Can't read that: {t} (not counted)"),
                        cols,
                        theme.error(),
                        4,
                    ),
                    Some(Feedback::Note(t)) => {
                        push_indented(&mut body, theme, &t, cols, theme.dim(), 4)
                    }
                    None => {}
                }
                for (k, h) in p.session.hints_shown().iter().enumerate() {
                    push_indented(
                        &mut body,
                        theme,
                        &format!("Hint {}: {h}", k + 1),
                        cols,
                        theme.text(),
                        4,
                    );
                }
                if let Some(sol) = p.session.solution() {
                    body.push(Line::from(Span::styled(
                        "     Worked solution",
                        theme.heading(),
                    )));
                    for para in sol.split('\n') {
                        push_indented(&mut body, theme, para, cols, theme.text(), 4);
                    }
                }
            } else if let Some(given) = round.and_then(|e| e.part_answer(e.position(), i)) {
                let typed = p.boxes.get(i).map(|b| b.text()).unwrap_or_default();
                push_indented(
                    &mut body,
                    theme,
                    &so_far(given, &typed),
                    cols,
                    theme.dim(),
                    4,
                );
            }
        }
    }
    body.push(Line::from(""));
    let mut pinned = Vec::new();
    let part = s.parts.get(focus);
    if let Some(part) = part {
        push_wrapped(
            &mut pinned,
            theme,
            &format!(
                "Answer ({}) as {}. {}",
                part.label,
                part.form,
                crate::practice::question::tolerance_sentence()
            ),
            cols,
            theme.dim(),
        );
    }
    if p.abandon {
        push_wrapped(
            &mut pinned,
            theme,
            "Abandon the round? It is marked as it stands, unanswered questions wrong. y/n",
            cols,
            theme.error(),
        );
    } else if let Some(e) = round {
        let minutes = e.limit().map_or(0, |l| l.as_secs() / 60);
        push_wrapped(
            &mut pinned,
            theme,
            &format!(
                "Answered {} of {}, {minutes} minute{}, no hints; nothing is marked until the end.",
                e.answered(),
                e.len(),
                if minutes == 1 { "" } else { "s" }
            ),
            cols,
            theme.dim(),
        );
        feedback(p, &mut pinned, theme, cols);
    } else {
        let hints = p.session.hints_left();
        let stuck = if p.session.solution().is_some() {
            String::new()
        } else if hints > 0 {
            format!(
                "Ctrl-T a hint for ({}) ({hints} left), Ctrl-S its worked solution. ",
                part.map_or('a', |q| q.label)
            )
        } else {
            format!(
                "Ctrl-S the worked solution of ({}). ",
                part.map_or('a', |q| q.label)
            )
        };
        push_wrapped(
            &mut pinned,
            theme,
            &format!(
                "{stuck}{}",
                if p.session.is_finished() {
                    "Every part answered: Enter in an empty box for the next question."
                } else {
                    "Tab or ↑↓: another part."
                }
            ),
            cols,
            theme.dim(),
        );
        // A part's marks and an unreadable answer are shown under the part.
        if let Some(Feedback::Note(t)) = &p.feedback {
            push_wrapped(&mut pinned, theme, t, cols, theme.dim());
        }
    }
    let title = match round {
        Some(e) => {
            let left = e
                .remaining(p.clock.now())
                .map_or(String::new(), |d| format!(" · {} left", words::clock(d)));
            format!(
                " Exam {}/{}{left} · {} · {} marks ",
                e.position() + 1,
                e.len(),
                s.topic.label(),
                s.marks()
            )
        }
        None => {
            let review = if p.review { " · review" } else { "" };
            let got = marks
                .as_ref()
                .filter(|m| m.parts.iter().any(|pm| pm.given.is_some()))
                .map(|m| format!("{}/{}", m.awarded, m.marks))
                .unwrap_or_else(|| s.marks().to_string());
            format!(
                " Question {} · {} · {got} marks{review} ",
                p.session.number(),
                s.topic.label()
            )
        }
    };
    Content {
        title,
        body,
        pinned,
        anchor: anchor.or(Some(0)),
        focus: None,
    }
}

fn answer_lines(p: &Practice, theme: &Theme, cols: usize, form: &str) -> Vec<Line<'static>> {
    let mut lines = Vec::new();
    push_wrapped(
        &mut lines,
        theme,
        &format!(
            "Answer as {form}. {}",
            crate::practice::question::tolerance_sentence()
        ),
        cols,
        theme.dim(),
    );
    // What was typed, as typed (no typesetting of its minus signs), with its cursor.
    let mut spans = vec![Span::styled(" > ", theme.heading())];
    spans.extend(super::edit_spans(
        &p.input,
        cols.saturating_sub(3),
        false,
        theme,
    ));
    lines.push(Line::from(spans));
    lines
}

fn feedback(p: &Practice, lines: &mut Vec<Line<'static>>, theme: &Theme, cols: usize) {
    match &p.feedback {
        Some(Feedback::Right(s)) => push_wrapped(lines, theme, s, cols, theme.accent()),
        Some(Feedback::Wrong(s)) => push_wrapped(lines, theme, s, cols, theme.error()),
        // In a round the message is neutral and says only that nothing was taken.
        Some(Feedback::Unreadable(s)) if p.in_round() => push_wrapped(
            lines,
            theme,
            &format!("{}; nothing was taken.", words::capitalised(s)),
            cols,
            theme.error(),
        ),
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

fn solution_lines(lines: &mut Vec<Line<'static>>, theme: &Theme, cols: usize, solution: &str) {
    lines.push(Line::from(Span::styled(
        " Worked solution",
        theme.heading(),
    )));
    for para in solution.split('\n') {
        push_wrapped(lines, theme, para, cols, theme.text());
    }
}

fn question(p: &Practice, theme: &Theme, cols: usize) -> Content {
    let q = p.session.current();
    let mut body = Vec::new();
    push_wrapped(&mut body, theme, &q.prompt, cols, theme.text());
    let mut anchor = None;
    for (i, h) in p.session.hints_shown().iter().enumerate() {
        body.push(Line::from(""));
        anchor = Some(body.len());
        push_wrapped(
            &mut body,
            theme,
            &format!("Hint {}: {h}", i + 1),
            cols,
            theme.text(),
        );
    }
    let mut pinned = Vec::new();
    if let Some(sol) = p.session.solution() {
        body.push(Line::from(""));
        anchor = Some(body.len());
        solution_lines(&mut body, theme, cols, sol);
        feedback(p, &mut pinned, theme, cols);
        push_wrapped(
            &mut pinned,
            theme,
            "Enter: next question. Ctrl-L: see this in its lesson.",
            cols,
            theme.dim(),
        );
    } else {
        if p.session.hints_left() > 0 {
            body.push(Line::from(""));
            push_wrapped(
                &mut body,
                theme,
                &format!(
                    "Stuck? Ctrl-T gives a hint ({} left).",
                    p.session.hints_left()
                ),
                cols,
                theme.dim(),
            );
        }
        body.push(Line::from(""));
        pinned.extend(answer_lines(p, theme, cols, q.answer_form()));
        feedback(p, &mut pinned, theme, cols);
    }
    let review = if p.review { " · review" } else { "" };
    Content {
        title: format!(
            " Question {} · {}{review} ",
            p.session.number(),
            q.topic.label()
        ),
        body,
        pinned,
        anchor,
        focus: None,
    }
}

fn exam(p: &Practice, round: &ExamRound, theme: &Theme, cols: usize) -> Content {
    let now = p.clock.now();
    let left = round
        .remaining(now)
        .map_or(String::new(), |d| format!(" · {} left", words::clock(d)));
    let q = round.current();
    let mut body = Vec::new();
    push_wrapped(&mut body, theme, &q.prompt, cols, theme.text());
    body.push(Line::from(""));
    push_wrapped(
        &mut body,
        theme,
        &format!(
            "Answered {} of {}. {}",
            round.answered(),
            round.len(),
            words::round_terms(round)
        ),
        cols,
        theme.dim(),
    );
    if let Some(given) = round.answer_at(round.position()) {
        // The line is emptied when an answer is handed in: empty, nothing replaces it.
        let typed = p.input.text();
        let typed = if typed.trim().is_empty() {
            given.to_string()
        } else {
            typed
        };
        push_wrapped(&mut body, theme, &so_far(given, &typed), cols, theme.dim());
    }
    body.push(Line::from(""));
    let mut pinned = answer_lines(p, theme, cols, q.answer_form());
    if p.abandon {
        push_wrapped(
            &mut pinned,
            theme,
            "Abandon the round? It is marked as it stands, unanswered questions wrong. y/n",
            cols,
            theme.error(),
        );
    } else {
        feedback(p, &mut pinned, theme, cols);
    }
    Content {
        title: format!(
            " Exam {}/{}{left} · {} ",
            round.position() + 1,
            round.len(),
            q.topic.label()
        ),
        body,
        pinned,
        anchor: None,
        focus: None,
    }
}

fn setup(p: &Practice, theme: &Theme, cols: usize) -> Content {
    let s = p.setup.unwrap_or(p.last_setup);
    let mut body = Vec::new();
    push_wrapped(
        &mut body,
        theme,
        "A timed exam round: questions across the topics, never two of one topic in a row. No hints, solutions or lessons until it is marked; at 0:00 it is marked with what you have typed.",
        cols,
        theme.text(),
    );
    body.push(Line::from(""));
    let row = |label: &str, value: String, on: bool| {
        let text = format!(" {} {label:<10} ◀ {value} ▶", if on { ">" } else { " " });
        Line::from(Span::styled(
            say(theme, &text),
            if on { theme.selected() } else { theme.text() },
        ))
    };
    body.push(row(
        "Questions",
        s.questions.to_string(),
        s.row == SetupRow::Questions,
    ));
    body.push(row(
        "Minutes",
        s.minutes.to_string(),
        s.row == SetupRow::Minutes,
    ));
    body.push(row(
        "Kind",
        s.kind.label().to_string(),
        s.row == SetupRow::Kind,
    ));
    body.push(Line::from(""));
    push_wrapped(
        &mut body,
        theme,
        "A mix sets short questions first and questions in parts after them, a third of the round, as a paper does. The score is in marks: a short question is worth 2.",
        cols,
        theme.dim(),
    );
    let mut pinned = Vec::new();
    push_wrapped(
        &mut pinned,
        theme,
        "↑↓ choose, ←→ change (Shift: by 5), Enter starts the clock, Esc cancels.",
        cols,
        theme.dim(),
    );
    Content {
        title: " Exam round ".to_string(),
        body,
        pinned,
        anchor: None,
        focus: None,
    }
}

fn marked_title(round: &ExamRound) -> String {
    round
        .result()
        .map(|r| format!(" Exam round marked: {} ", r.summary()))
        .unwrap_or_default()
}

fn sheet(p: &Practice, round: &ExamRound, theme: &Theme, cols: usize) -> Content {
    let mut body = Vec::new();
    let mut focus = None;
    let marks = round.result().map(|r| r.marks.as_slice()).unwrap_or(&[]);
    let selected = p.sheet.selected.min(marks.len().saturating_sub(1));
    for (i, m) in marks.iter().enumerate() {
        let start = body.len();
        let on = i == selected;
        let w = words::mark_words(m);
        let verdict = w.verdict;
        let style = match (on, m.correct) {
            (true, _) => theme.selected(),
            (false, true) => theme.accent(),
            (false, false) => theme.error(),
        };
        let marker = if on { "▶" } else { " " };
        for (k, l) in wrap(
            &say(theme, &format!("{}. {}: {verdict}", i + 1, m.topic.label())),
            cols.saturating_sub(2),
        )
        .into_iter()
        .enumerate()
        {
            let lead = if k == 0 { marker } else { " " };
            body.push(Line::from(Span::styled(
                say(theme, &format!(" {lead} {l}")),
                style,
            )));
        }
        if let Some(parts) = &m.parts {
            // Each part's codes, then the parts marked on the student's own answers.
            for pm in &parts.parts {
                let ft = if pm.ft { " (follow-through)" } else { "" };
                let named = pm
                    .misconception
                    .map(|mc| format!("; {}", words::misconception_words(mc)))
                    .unwrap_or_default();
                push_indented(
                    &mut body,
                    theme,
                    &format!(
                        "({}) {} · {}/{}{ft}{named}",
                        pm.label,
                        pm.codes_line(),
                        pm.awarded,
                        pm.marks
                    ),
                    cols,
                    if pm.awarded == pm.marks {
                        theme.text()
                    } else {
                        theme.error()
                    },
                    3,
                );
            }
            if on {
                focus = Some((start, body.len()));
            }
            continue;
        }
        push_indented(
            &mut body,
            theme,
            &format!(
                "{}; the answer is {}.",
                words::capitalised(&w.given),
                m.answer
            ),
            cols,
            theme.text(),
            3,
        );
        if let Some(mc) = &w.misconception {
            push_indented(&mut body, theme, mc, cols, theme.error(), 3);
        }
        if let Some(why) = &w.why {
            push_indented(&mut body, theme, why, cols, theme.dim(), 3);
        }
        if on {
            focus = Some((start, body.len()));
        }
    }
    let mut pinned = Vec::new();
    push_wrapped(
        &mut pinned,
        theme,
        &format!(
            "Ctrl-S: the worked solution of question {}. Enter: back to practice.",
            selected + 1
        ),
        cols,
        theme.dim(),
    );
    Content {
        title: marked_title(round),
        body,
        pinned,
        anchor: None,
        focus,
    }
}

fn sheet_solution(p: &Practice, round: &ExamRound, theme: &Theme, cols: usize) -> Content {
    let marks = round.result().map(|r| r.marks.as_slice()).unwrap_or(&[]);
    let i = p.sheet.selected.min(marks.len().saturating_sub(1));
    let Some(m) = marks.get(i) else {
        return sheet(p, round, theme, cols);
    };
    let w = words::mark_words(m);
    let mut body = Vec::new();
    push_wrapped(&mut body, theme, &m.prompt, cols, theme.text());
    body.push(Line::from(""));
    if let (Some(parts), Some(q)) = (
        &m.parts,
        round.items().get(i).and_then(|it| it.as_structured()),
    ) {
        // Each part: its question, what was given, its codes and why, its worked
        // solution.
        for (part, pm) in q.parts.iter().zip(&parts.parts) {
            push_wrapped(
                &mut body,
                theme,
                &format!("({}) {} [{}]", part.label, part.prompt, part.marks()),
                cols,
                theme.heading(),
            );
            push_indented(
                &mut body,
                theme,
                &format!(
                    "{}: {} · {}/{}",
                    pm.given
                        .as_deref()
                        .map_or("No answer".to_string(), |g| format!("You gave {g}")),
                    pm.codes_line(),
                    pm.awarded,
                    pm.marks
                ),
                cols,
                if pm.awarded == pm.marks {
                    theme.accent()
                } else {
                    theme.error()
                },
                3,
            );
            push_indented(&mut body, theme, &pm.feedback, cols, theme.dim(), 3);
            for para in part.question.solution.split('\n') {
                push_indented(&mut body, theme, para, cols, theme.text(), 3);
            }
            body.push(Line::from(""));
        }
        let mut pinned = Vec::new();
        push_wrapped(
            &mut pinned,
            theme,
            &format!(
                "{}/{} marks. Ctrl-S or Esc: the mark sheet. Enter: back to practice.",
                m.awarded, m.marks
            ),
            cols,
            theme.dim(),
        );
        return Content {
            title: format!(
                " Question {} of {} · {} · {}/{} marks ",
                i + 1,
                marks.len(),
                m.topic.label(),
                m.awarded,
                m.marks
            ),
            body,
            pinned,
            anchor: None,
            focus: None,
        };
    }
    if let Some(mc) = &w.misconception {
        push_wrapped(&mut body, theme, mc, cols, theme.error());
    }
    if let Some(why) = &w.why {
        push_wrapped(&mut body, theme, why, cols, theme.dim());
        body.push(Line::from(""));
    }
    solution_lines(&mut body, theme, cols, &m.solution);
    let given = w.given;
    let mut pinned = Vec::new();
    let (verdict, style) = if m.correct {
        ("Right", theme.accent())
    } else {
        ("Wrong", theme.error())
    };
    push_wrapped(
        &mut pinned,
        theme,
        &format!("{verdict}: {given}; the answer is {}.", m.answer),
        cols,
        style,
    );
    Content {
        title: format!(
            " Question {} of {} · {} · {} ",
            i + 1,
            marks.len(),
            m.topic.label(),
            if m.correct { "right" } else { "wrong" }
        ),
        body,
        pinned,
        anchor: None,
        focus: None,
    }
}

/// The record's lines for `w` columns: each topic tried with its attempts, right first
/// time and mastery (its number and level), the scale explained, then the notes.
fn record_lines(p: &Practice, w: usize, theme: &Theme) -> Vec<Line<'static>> {
    let now = p.clock.wall();
    // Every answer is added to the store as it is given, so the store holds this
    // session's work too.
    let standings = p.store.standings(now);
    // tried (5), 1st (4), a space and know (10: "100 strong").
    let stats_w = 20;
    let name_w = w.saturating_sub(stats_w).max(8);
    let mut lines = vec![Line::from(Span::styled(
        format!(
            " {:<name_w$}{:>5}{:>4} {:<10}",
            "topic", "tried", "1st", "know"
        ),
        theme.heading(),
    ))];
    let tried: Vec<_> = standings.iter().filter(|s| s.tried).collect();
    for s in &tried {
        // Names in full, wrapped at spaces; the numbers on the first line.
        let name = wrap(&say(theme, s.topic.label()), name_w);
        for (k, part) in name.iter().enumerate() {
            let pad = name_w.saturating_sub(crate::text::width(part));
            if k == 0 {
                let know = format!("{:>3} {}", s.mastery, s.level());
                lines.push(Line::from(format!(
                    " {part}{}{:>5}{:>4} {know:<10}",
                    " ".repeat(pad),
                    s.attempts,
                    s.right_first_time,
                )));
            } else {
                lines.push(Line::from(format!("  {part}")));
            }
        }
    }
    if tried.is_empty() {
        lines.push(Line::from(Span::styled(" nothing yet", theme.dim())));
    } else {
        let legend = format!(
            "tried: answers; 1st: right first time, no hints; know: mastery. {}",
            schedule::SCALE
        );
        for l in wrap(&say(theme, &legend), w.saturating_sub(1)) {
            lines.push(Line::from(Span::styled(format!(" {l}"), theme.dim())));
        }
    }
    lines.push(Line::from(""));
    let notes: Vec<(String, Style)> = words::record_notes(p)
        .into_iter()
        .map(|(tone, text)| {
            let style = match tone {
                Tone::Text => theme.text(),
                Tone::Suggestion => theme.accent(),
                Tone::Aside => theme.dim(),
                Tone::Problem => theme.error(),
            };
            (text, style)
        })
        .collect();
    for (text, style) in notes {
        for l in wrap(&say(theme, &text), w.saturating_sub(1)) {
            lines.push(Line::from(Span::styled(format!(" {l}"), style)));
        }
    }
    lines
}

/// The record in `area`; where it stands in for the question (`scrolls`), it scrolls as
/// the question does, with a line saying what is above and below.
fn record(p: &Practice, area: Rect, buf: &mut Buffer, theme: &Theme, scrolls: bool) {
    let b = block(" Your record ", theme);
    let inner = b.inner(area);
    b.render(area, buf);
    let w = usize::from(inner.width.saturating_sub(1));
    let lines = record_lines(p, w, theme);
    let h = usize::from(inner.height);
    if !scrolls || lines.len() <= h {
        Paragraph::new(lines).render(inner, buf);
        return;
    }
    let rows = h.saturating_sub(1).max(1);
    let room = lines.len().saturating_sub(rows);
    let top = match p.scroll {
        Scroll::Line(line) => usize::from(line).min(room),
        Scroll::Newest => 0,
    };
    let last = (top + rows).min(lines.len());
    let more = match (top > 0, last < lines.len()) {
        (true, true) => "↑↓ PgUp PgDn: more above and below",
        (true, false) => "↑ PgUp: more above",
        _ => "↓ PgDn: more below",
    };
    let mut shown: Vec<Line<'static>> = lines.iter().skip(top).take(rows).cloned().collect();
    shown.push(Line::from(Span::styled(
        fit(
            &say(
                theme,
                &format!(" {more} (lines {}–{last} of {})", top + 1, lines.len()),
            ),
            w + 1,
        ),
        theme.dim(),
    )));
    Paragraph::new(shown).render(inner, buf);
}

/// The page size and largest scroll of the record where it stands in for the question.
fn record_room(p: &Practice, area: Rect, theme: &Theme) -> Room {
    let inner = block("", theme).inner(area);
    let w = usize::from(inner.width.saturating_sub(1));
    let n = record_lines(p, w, theme).len();
    let h = usize::from(inner.height);
    let (rows, room) = if n > h {
        let rows = h.saturating_sub(1).max(1);
        (rows, n - rows)
    } else {
        (n, 0)
    };
    let cap = |x: usize| u16::try_from(x).unwrap_or(u16::MAX);
    Room {
        page: cap(rows.saturating_sub(1).max(1)),
        max: cap(room),
        newest: 0,
    }
}

/// The answer handed in for a box in a round, and what the box holding `typed` will
/// give it when the round ends.
fn so_far(given: &str, typed: &str) -> String {
    match typed.trim() {
        t if t == given => format!("Your answer so far: {given} (Enter replaces it)"),
        "" => format!("Your answer so far: {given} (an empty box keeps it)"),
        _ => format!(
            "Your answer so far: {given}; what is typed now replaces it on Enter, or when the round ends if it can be read"
        ),
    }
}
