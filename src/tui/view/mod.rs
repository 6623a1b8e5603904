//! Drawing: a pure function of the `App`. Nothing here changes state or computes physics;
//! every number is read from the `Analysis` and `Curves` the state holds.
//!
//! Direction: `checkpoint`, `figures`, `overlay`, `panel`, `practice`

mod checkpoint;
pub mod figures;
mod overlay;
mod panel;
mod practice;

use super::practice::Room;
use super::state::{App, Mode};
use super::theme::Theme;
use crate::text::wrap;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Widget};

use super::layout::text_rows;
pub use super::layout::{Areas, MIN_HEIGHT, MIN_WIDTH, areas};
pub use super::state::{max_scroll, text_page};

/// The lesson text as wrapped lines for the text pane `cols` wide (see
/// [`super::layout::text_lines`]).
pub fn text_lines(app: &App, cols: u16) -> Vec<(String, bool)> {
    super::layout::text_lines(&app.text, app.look.ascii, cols)
}

/// The layout of `app`'s screen in `area`.
pub fn app_areas(app: &App, area: Rect) -> Option<Areas> {
    let has_figure = app.current_figure().is_some();
    areas(area, has_figure, has_figure && app.figure_large)
}

/// Where the command line of `y` is drawn in `area` (its first row) and the line.
pub fn command_rows(app: &App, area: Rect) -> (u16, String) {
    overlay::command_rows(app, area)
}

/// The Practice screen's page (rows) and largest scroll at the terminal's size.
pub fn practice_scroll(app: &App) -> Room {
    match &app.practice {
        Some(p) => practice::scroll_room(p, app.size, &Theme::new(app.look)),
        None => Room {
            page: 1,
            max: 0,
            newest: 0,
        },
    }
}

impl Widget for &App {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let theme = Theme::new(self.look);
        let Some(a) = app_areas(self, area) else {
            too_small(area, buf, &theme);
            return;
        };
        if let (Mode::Practice, Some(p)) = (&self.mode, &self.practice) {
            practice::render(p, area, buf, &theme);
            alert(self, area, buf, &theme);
            return;
        }
        header(self, a.header, buf, &theme);
        panel::render(self, a.panel, buf, &theme);
        if let (Some(rect), Some(fig)) = (a.figure, self.current_figure()) {
            figures::render(self, fig, rect, buf, &theme);
        }
        lesson_text(self, a.text, a.figure.is_some(), buf, &theme);
        footer(self, a.footer, buf, &theme);
        match &self.mode {
            Mode::Help => overlay::help(area, buf, &theme),
            Mode::Contents { cursor } => overlay::contents(self, *cursor, area, buf, &theme),
            Mode::Setups { cursor } => overlay::setups(*cursor, area, buf, &theme),
            Mode::Command => overlay::command(self, area, buf, &theme),
            Mode::Checkpoint => checkpoint::render(self, a.header, a.footer, buf, &theme),
            Mode::Normal | Mode::Edit { .. } | Mode::Practice => {}
        }
        alert(self, area, buf, &theme);
    }
}

/// Most rows the alert takes at the bottom of the screen.
const ALERT_ROWS: usize = 3;

/// Where the student is looking, whatever the mode: the alert (a failure to save, a
/// Ctrl-Z with no shell to return to) over the bottom rows until the next key; after it,
/// while the session's progress is not being saved, "not saved" at the right of the top
/// row.
fn alert(app: &App, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let style = theme
        .error()
        .add_modifier(ratatui::style::Modifier::REVERSED);
    let cols = usize::from(area.width);
    if let Some(text) = &app.alert {
        let mut lines = wrap(&say(theme, text), cols.saturating_sub(2).max(1));
        if lines.len() > ALERT_ROWS {
            lines.truncate(ALERT_ROWS);
            if let Some(last) = lines.last_mut() {
                *last = fit(&format!("{last} and more"), cols.saturating_sub(2));
            }
        }
        let rows = u16::try_from(lines.len()).unwrap_or(0).min(area.height);
        for (i, line) in lines.iter().take(usize::from(rows)).enumerate() {
            let y = area.bottom() - rows + u16::try_from(i).unwrap_or(0);
            let pad = cols.saturating_sub(1 + crate::text::width(line));
            buf.set_stringn(
                area.x,
                y,
                format!(" {line}{}", " ".repeat(pad)),
                cols,
                style,
            );
        }
    } else if app.unsaved() {
        let mark = " not saved ";
        let w = u16::try_from(crate::text::width(mark)).unwrap_or(0);
        if area.width > w {
            buf.set_string(area.right() - w, area.y, mark, style);
        }
    }
}

fn too_small(area: Rect, buf: &mut Buffer, theme: &Theme) {
    let msg = format!(
        "terminal too small (need {MIN_WIDTH}×{MIN_HEIGHT}, have {}×{}) — enlarge it, or press q to quit",
        area.width, area.height
    );
    let msg = if theme.look.ascii {
        crate::text::to_ascii(&msg)
    } else {
        msg
    };
    let lines: Vec<Line> = wrap(&msg, usize::from(area.width.max(1)))
        .into_iter()
        .map(Line::from)
        .collect();
    Paragraph::new(lines).render(area, buf);
}

fn header(app: &App, area: Rect, buf: &mut Buffer, theme: &Theme) {
    buf.set_style(area, theme.bar());
    let title = app
        .current_lesson()
        .map_or("", |l| l.title.as_str())
        .to_string();
    let left = say(
        theme,
        &format!(
            " resonance · {}/{} {}",
            app.lesson + 1,
            app.lessons.len(),
            title
        ),
    );
    let right = format!("setup: {} ", app.setup_name());
    let width = usize::from(area.width);
    // The title whole: the setup's name gives way first (the panel names it too), then
    // the program's; only a title longer than the screen itself is cut.
    let right_w = crate::text::width(&right);
    let short = say(
        theme,
        &format!(" {}/{} {}", app.lesson + 1, app.lessons.len(), title),
    );
    let (left, right_w) = if crate::text::width(&left) + right_w < width {
        (left, right_w)
    } else if crate::text::width(&left) <= width {
        (left, usize::MAX)
    } else {
        (fit(&short, width), usize::MAX)
    };
    buf.set_string(
        area.x,
        area.y,
        &left,
        theme.bar().add_modifier(ratatui::style::Modifier::BOLD),
    );
    if right_w.saturating_add(crate::text::width(&left)) < width {
        let x = area
            .right()
            .saturating_sub(u16::try_from(right_w).unwrap_or(0));
        buf.set_string(x, area.y, &right, theme.bar());
    }
}

/// An input line (the value box, the Practice answer line) drawn in `cols` columns: the
/// text reversed, the cell under the cursor plain and underlined, scrolled so that the
/// cursor stays in view (~ where the text is cut), and padded to `cols` when `pad`.
pub(crate) fn edit_spans(
    line: &super::edit::LineEdit,
    cols: usize,
    pad: bool,
    theme: &Theme,
) -> Vec<Span<'static>> {
    let (before, under, after) = line.split();
    // A pasted control character is shown as its escape (`^[`), never sent raw.
    let shown = |cs: &[char]| {
        cs.iter()
            .map(|c| crate::text::shown(*c))
            .collect::<String>()
    };
    let text = |cs: &[char]| alphabet(theme, &shown(cs));
    let under = under.map_or(" ".to_string(), |c| alphabet(theme, &shown(&[c])));
    let (before, after) = (text(before), text(after));
    let room = cols.saturating_sub(crate::text::width(&under));
    let after_w = crate::text::width(&after);
    // The text before the cursor keeps at least two thirds of the room, so some of what
    // follows the cursor shows too.
    let before_room = room.saturating_sub(after_w).max(room * 2 / 3);
    let before = tail_fit(&before, before_room);
    let after = fit(&after, room.saturating_sub(crate::text::width(&before)));
    let used =
        crate::text::width(&before) + crate::text::width(&under) + crate::text::width(&after);
    let mut spans = vec![
        Span::styled(before, theme.selected()),
        Span::styled(
            under,
            theme
                .text()
                .add_modifier(ratatui::style::Modifier::UNDERLINED),
        ),
        Span::styled(after, theme.selected()),
    ];
    if pad && used < cols {
        spans.push(Span::styled(" ".repeat(cols - used), theme.selected()));
    }
    spans
}

/// `s` cut to `cols` display columns, with ~ when cut (ASCII, so it suits every look).
pub(crate) fn fit(s: &str, cols: usize) -> String {
    if crate::text::width(s) <= cols {
        return s.to_string();
    }
    let mut out = String::new();
    let mut w = 0;
    for c in s.chars() {
        let cw = crate::text::width(c.encode_utf8(&mut [0; 4]));
        if w + cw + 1 > cols {
            break;
        }
        out.push(c);
        w += cw;
    }
    out.push('~');
    out
}

/// The end of `s` in `cols` display columns, with ~ in front when the start is cut: an
/// input line keeps its cursor in view however long it grows.
pub(crate) fn tail_fit(s: &str, cols: usize) -> String {
    if crate::text::width(s) <= cols {
        return s.to_string();
    }
    let mut kept: Vec<char> = Vec::new();
    let mut w = 0;
    for c in s.chars().rev() {
        let cw = crate::text::width(c.encode_utf8(&mut [0; 4]));
        if w + cw + 1 > cols {
            break;
        }
        kept.push(c);
        w += cw;
    }
    std::iter::once('~').chain(kept.into_iter().rev()).collect()
}

/// The lesson text in `area`; with `marked_below` the "more" mark goes on the row just
/// under it (the figure's top border) instead of the pane's last row.
fn lesson_text(app: &App, area: Rect, marked_below: bool, buf: &mut Buffer, theme: &Theme) {
    if area.height == 0 {
        return;
    }
    let lines = text_lines(app, area.width);
    let rows = text_rows(lines.len(), usize::from(area.height), marked_below);
    let max = lines.len().saturating_sub(rows);
    let top = usize::from(app.scroll).min(max);
    // Marked when Enter opens the checkpoint from it.
    let prompt_style = if app.try_this_ready() {
        theme
            .accent()
            .add_modifier(ratatui::style::Modifier::REVERSED)
    } else {
        theme.accent()
    };
    let shown: Vec<Line> = lines
        .iter()
        .skip(top)
        .take(rows)
        .map(|(l, prompt)| {
            let style = if *prompt { prompt_style } else { theme.text() };
            Line::from(Span::styled(format!(" {l}"), style))
        })
        .collect();
    Paragraph::new(shown).render(area, buf);
    if lines.len() <= rows {
        return;
    }
    let mark_row = if marked_below {
        area.bottom()
    } else {
        area.bottom() - 1
    };
    // On the figure's border the marks are short, to leave the figure's title be (the
    // panel says which lines are in view).
    let (above, below) = match (theme.look.ascii, marked_below) {
        (true, true) => ("^ PgUp", "PgDn v more"),
        (false, true) => ("↑ PgUp", "PgDn ↓ more"),
        (true, false) => ("PgUp more above", "PgDn more below"),
        (false, false) => ("PgUp ↑ more above", "PgDn ↓ more below"),
    };
    let marks: Vec<&str> = [(top > 0, above), (top < max, below)]
        .into_iter()
        .filter_map(|(on, label)| on.then_some(label))
        .collect();
    let mut s = if marked_below {
        format!(" {} ", marks.join(" "))
    } else {
        format!("{} ", marks.join("   "))
    };
    // On the border, the corner and the figure's title stay: where both marks do not
    // fit beside the title, the arrows alone do (the panel says which lines are shown).
    let right = area.right().saturating_sub(u16::from(marked_below) * 2);
    let title_end = if marked_below {
        let title = app.current_figure().map_or("", |f| f.title());
        area.x + 2 + u16::try_from(crate::text::width(&say(theme, title))).unwrap_or(0) + 1
    } else {
        area.x
    };
    let width_of = |s: &str| u16::try_from(crate::text::width(s)).unwrap_or(u16::MAX);
    if marked_below && title_end + width_of(&s) > right {
        let arrows: Vec<&str> = [(top > 0, "↑"), (top < max, "↓")]
            .into_iter()
            .filter_map(|(on, a)| on.then_some(a))
            .collect();
        s = alphabet(theme, &format!(" {} ", arrows.join(" ")));
    }
    let w = width_of(&s);
    if marked_below && title_end + w > right {
        return;
    }
    let x = right.saturating_sub(w).max(area.x);
    let room = usize::from(right.saturating_sub(x));
    buf.set_stringn(x, mark_row, s, room, theme.dim());
}

/// The footer's keys on a lesson, most needed first (the lessons' "Try this" prompts
/// name s and the arrows themselves).
const NORMAL_KEYS: [&str; 16] = [
    "?help",
    "q quit",
    "↑↓ param",
    "←→ step",
    "Enter type",
    "n/p lesson",
    "c checkpoint",
    "PgDn scroll",
    "Space play",
    "f figure",
    "x practice",
    "s setup",
    "z big figure",
    "t contents",
    "g ghost",
    "w sweep",
];

fn footer(app: &App, area: Rect, buf: &mut Buffer, theme: &Theme) {
    buf.set_style(area, theme.bar());
    let keys = match &app.mode {
        Mode::Edit { .. } => {
            "type a value (sqrt(7), 2*pi) · Enter set · Esc cancel · ←→ Home End Ctrl-U/W"
        }
        Mode::Help | Mode::Command => "Esc close · q quit",
        Mode::Practice => "Esc back to the lessons",
        Mode::Checkpoint => checkpoint::keys(app),
        Mode::Contents { .. } | Mode::Setups { .. } => "↑↓ choose · Enter open · Esc close",
        Mode::Normal => "",
    };
    let keys = if theme.look.ascii {
        crate::text::to_ascii(keys)
    } else {
        keys.to_string()
    };
    let sweeping = app.sweep.as_ref().filter(|r| r.running);
    let play = if let Some(r) = sweeping {
        format!(
            " ▶ sweep ω = {:.2} s⁻¹ ×{} (w stops) ",
            r.sweep.omega(),
            app.anim.speed
        )
    } else if app.anim.playing {
        format!(" ▶ t = {:.1} s ×{} (+- speed) ", app.anim.t, app.anim.speed)
    } else {
        String::new()
    };
    let play = if theme.look.ascii {
        crate::text::to_ascii(&play)
    } else {
        play
    };
    let width = usize::from(area.width);
    let room = width.saturating_sub(crate::text::width(&play));
    let left = if matches!(app.mode, Mode::Normal) {
        // As many whole keys as fit, most needed first; ? lists them all.
        let mut line = String::new();
        let ready = app.try_this_ready();
        for key in NORMAL_KEYS {
            if ready && key == "c checkpoint" {
                // Enter says it already.
                continue;
            }
            let key = if app.anim.playing && key == "Space play" {
                "Space pause"
            } else if key == "Enter type" && ready {
                "Enter checkpoint"
            } else {
                key
            };
            let key = if theme.look.ascii {
                crate::text::to_ascii(key)
            } else {
                key.to_string()
            };
            if crate::text::width(&line) + 1 + crate::text::width(&key) > room {
                continue;
            }
            line.push(' ');
            line.push_str(&key);
        }
        line
    } else {
        fit(&format!(" {keys}"), room)
    };
    buf.set_string(area.x, area.y, &left, theme.bar());
    let pw = u16::try_from(crate::text::width(&play)).unwrap_or(0);
    buf.set_string(area.right().saturating_sub(pw), area.y, &play, theme.bar());
}

/// A bordered block in the theme's border set.
pub(crate) fn block<'a>(title: impl Into<Line<'a>>, theme: &Theme) -> Block<'a> {
    Block::bordered()
        .border_set(theme.border())
        .border_style(theme.dim())
        .title(title)
        .title_style(Style::default())
}

/// Text in the theme's alphabet, otherwise as it is (what a student typed), with any
/// control character shown as an escape ([`crate::text::sanitize`]).
pub(crate) fn alphabet(theme: &Theme, s: &str) -> String {
    let s = crate::text::sanitize(s);
    if theme.look.ascii {
        crate::text::to_ascii(&s)
    } else {
        s
    }
}

/// Text for the screen in the theme's alphabet, with one minus sign (− or -). Every
/// message the screen shows comes through here, so what it quotes from outside (a path,
/// an answer, an error) shows its control characters as escapes.
pub(crate) fn say(theme: &Theme, s: &str) -> String {
    let s = crate::text::typeset(&crate::text::sanitize(s));
    if theme.look.ascii {
        crate::text::to_ascii(&s)
    } else {
        s
    }
}
