//! The live figures on screen: each is drawn from its [`Description`] (see
//! `crate::figures`), which says what to draw; this file only says how, on a ratatui
//! canvas with the theme's colours and marks.

use super::{block, say};
use crate::figures::place::{self, Grid, Taken};
use crate::figures::{At, Coord, Description, Ink, Item, Moment, Pen, Picture, Show};
use crate::lessons::Figure;
use crate::tui::state::App;
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line as TextLine, Span};
use ratatui::widgets::canvas::{Canvas, Circle, Context, Line, Points};
use ratatui::widgets::{Paragraph, Widget};

pub fn render(app: &App, fig: Figure, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let count = app.current_lesson().map_or(0, |l| l.figures.len());
    let moment = Moment {
        t: app.anim.t,
        playing: app.anim.playing,
    };
    let mut d = crate::figures::describe(fig, &app.analysis, &app.curves, moment);
    let swept = app.sweep.as_ref().map(|r| &r.sweep);
    if let Some(s) = swept {
        d = crate::figures::sweep::overlay(d, s, &app.analysis);
    }
    // On X(t) a sweep has its own time axis: a ghost of the unswept X(t) would not match.
    if let Some(g) = &app.ghost
        && !(swept.is_some() && fig == Figure::Displacement)
    {
        let was = crate::figures::describe(fig, &g.analysis, &g.curves, moment);
        let key = crate::figures::ghost::legend(&g.params, &app.params);
        d = crate::figures::ghost::overlay(d, &was, key);
    }
    let frame = block(say(theme, &format!(" {} ", fig.title())), theme);
    let inner = frame.inner(area);
    let drawn = fits(&d, inner, theme, app.anim.playing);
    // The key that trades the text for a larger figure, named where it acts: when the
    // figure is too small to draw, it is what draws it.
    let resize = match (app.figure_large, drawn) {
        (true, _) => " z: text back ",
        (false, true) => " z: larger ",
        (false, false) => " z: draw it ",
    };
    let mut frame = frame.title_bottom(TextLine::from(say(theme, resize)).right_aligned());
    if count > 1 {
        // Which of the lesson's figures this is, under it where the title has its room.
        let which = format!(" {}/{count} · f: next ", app.figure % count + 1);
        frame = frame.title_bottom(TextLine::from(say(theme, &which)).left_aligned());
    }
    frame.render(area, buf);
    if inner.width < 10 || inner.height < 3 {
        return;
    }
    draw(&d, inner, buf, theme, app.anim.playing);
}

/// The fewest canvas rows a figure reads at: its curves, marks and labels each on rows
/// of their own (on fewer, the roots plot printed the circle's top, its bottom and the
/// real axis as three like dotted rows). The wing's drawing reads at 4; a plot at 8.
pub fn min_rows(fig: Figure) -> u16 {
    match fig {
        Figure::Wing => 4,
        Figure::Roots => 9,
        Figure::PhaseTriangle | Figure::Phase | Figure::BodePhase => 7,
        Figure::Displacement
        | Figure::Amplitude
        | Figure::Wings
        | Figure::Energy
        | Figure::Power
        | Figure::Bode
        | Figure::PhasePlane => 8,
    }
}

/// The key under a figure, a line an entry: the legend's symbols with what they mark,
/// then the caption.
fn key_text(d: &Description, theme: &Theme, playing: bool) -> Vec<String> {
    let mut key: Vec<String> = Vec::new();
    let mut caption = d.caption.iter();
    if !d.legend.is_empty() {
        let entries: Vec<String> = d
            .legend
            .iter()
            .map(|(pen, what)| format!("{} {what}", symbol(*pen, theme)))
            .collect();
        let mut line = entries.join(", ");
        // An entry ending in ':' (the ghost's) is followed by its values, the first
        // caption line.
        if line.ends_with(':')
            && let Some(values) = caption.next()
        {
            line = format!("{line} {values}");
        }
        key.push(line);
    }
    key.extend(caption.cloned());
    if d.animated
        && let Some(last) = key.last_mut()
    {
        last.push_str(if playing {
            " (Space pauses)"
        } else {
            " (Space animates)"
        });
    }
    key
}

/// Lines wrapped to `cols` in the theme's alphabet.
fn wrapped(lines: &[String], cols: u16, theme: &Theme) -> Vec<String> {
    lines
        .iter()
        .flat_map(|l| crate::text::wrap(&say(theme, l), usize::from(cols.max(1))))
        .collect()
}

/// Whether `d` can be drawn truthfully in `area` (inside its frame): its picture at
/// [`min_rows`] or more with an axis row under a plot, and its whole key under it.
pub fn fits(d: &Description, area: Rect, theme: &Theme, playing: bool) -> bool {
    let key = wrapped(&key_text(d, theme, playing), area.width, theme).len();
    let key = u16::try_from(key).unwrap_or(u16::MAX);
    let picture = match &d.picture {
        Picture::Plot(_) => min_rows(d.figure).saturating_add(1),
        Picture::Drawing(_) => min_rows(d.figure),
        Picture::Note(text) => {
            u16::try_from(wrapped(std::slice::from_ref(text), area.width, theme).len())
                .unwrap_or(u16::MAX)
        }
    };
    area.width >= 20 && picture.saturating_add(key) <= area.height
}

/// A figure's description drawn into `area` (inside its frame); `playing` says which
/// way Space turns an animated figure. Where it cannot be drawn truthfully there (see
/// [`fits`]), its key numbers are said in words instead, with the key that draws it.
pub fn draw(d: &Description, area: Rect, buf: &mut Buffer, theme: &Theme, playing: bool) {
    if !fits(d, area, theme, playing) {
        in_words(d, area, buf, theme);
        return;
    }
    let key = key_text(d, theme, playing);
    match &d.picture {
        Picture::Note(text) => {
            let area = key_lines(area, buf, theme, &key);
            let lines: Vec<TextLine> =
                crate::text::wrap(&say(theme, text), usize::from(area.width))
                    .into_iter()
                    .map(TextLine::from)
                    .collect();
            Paragraph::new(lines).render(area, buf);
        }
        Picture::Plot(plot) => {
            let area = key_lines(area, buf, theme, &key);
            let axes = Axes {
                x: plot.x.range,
                y: plot.y.range,
                x_ticks: plot
                    .x
                    .ticks
                    .iter()
                    .map(|(v, l)| (*v, say(theme, l)))
                    .collect(),
                y_ticks: plot
                    .y
                    .ticks
                    .iter()
                    .map(|(v, l)| (*v, say(theme, l)))
                    .collect(),
                x_name: plot.x.name,
                x_end: say(theme, &plot.x.ends[1]),
            };
            let rect = axes.draw(area, buf, theme);
            paint(&plot.items, axes.x, axes.y, rect, buf, theme);
        }
        Picture::Drawing(drawing) => {
            let area = key_lines(area, buf, theme, &key);
            let (xb, yb) = if drawing.to_scale {
                to_scale(area, drawing.x, drawing.y)
            } else {
                (drawing.x, drawing.y)
            };
            let (xb, yb) = on_cells(xb, yb, area);
            paint(&drawing.items, xb, yb, area, buf, theme);
        }
    }
}

/// What a figure too large for `area` shows instead: its key numbers, then how to have
/// it drawn. The numbers wrap; the note keeps its row should they ever fill the room
/// (a test holds them to it at 80×24, in every regime of the audit).
fn in_words(d: &Description, area: Rect, buf: &mut Buffer, theme: &Theme) {
    // A figure with nothing to draw (a note saying why) says that first.
    let mut said = match &d.picture {
        Picture::Note(text) => vec![text.clone()],
        Picture::Plot(_) | Picture::Drawing(_) => Vec::new(),
    };
    said.extend(d.numbers.iter().cloned());
    let numbers = wrapped(&said, area.width, theme);
    let note = wrapped(
        &["Too small to draw here: z draws it.".to_string()],
        area.width,
        theme,
    );
    let rows = usize::from(area.height);
    let mut lines: Vec<TextLine> = numbers
        .iter()
        .map(|l| TextLine::from(Span::styled(l.clone(), theme.text())))
        .collect();
    if lines.len() + note.len() < rows {
        lines.push(TextLine::from(""));
    }
    let room = rows.saturating_sub(note.len());
    lines.truncate(room);
    lines.extend(
        note.into_iter()
            .map(|l| TextLine::from(Span::styled(l, theme.dim()))),
    );
    Paragraph::new(lines).render(area, buf);
}

/// The symbol a pen draws with, for the legend.
fn symbol(pen: Pen, theme: &Theme) -> char {
    match (pen, theme.look.ascii) {
        (Pen::Line, false) => '⣿',
        (Pen::Line, true) => '*',
        (Pen::Steady, false) => '•',
        (Pen::Steady, true) => '.',
        (Pen::Envelope | Pen::Dots, false) => '·',
        (Pen::Envelope | Pen::Dots, true) => ':',
        (Pen::Ghost, false) => '░',
        (Pen::Ghost, true) => 'o',
        (Pen::Cross, _) => '+',
    }
}

fn marker(pen: Pen, theme: &Theme) -> Marker {
    match pen {
        Pen::Line => theme.line_marker(),
        Pen::Dots => theme.dot_marker(),
        Pen::Steady => Marker::Custom(if theme.look.ascii { '.' } else { '•' }),
        Pen::Envelope => Marker::Custom(if theme.look.ascii { ':' } else { '·' }),
        Pen::Ghost | Pen::Cross => Marker::Custom(symbol(pen, theme)),
    }
}

fn color(ink: Ink, theme: &Theme) -> Color {
    match ink {
        Ink::Curve => theme.curve(),
        Ink::Companion => theme.companion(),
        Ink::Guide => theme.guide(),
        Ink::Current => theme.current(),
        Ink::Text => theme.text_color(),
        Ink::Ghost => theme.ghost(),
    }
}

/// The pen an item draws with; None for text.
fn pen_of(item: &Item) -> Option<Pen> {
    match item {
        Item::Guide { pen, .. }
        | Item::Curve { pen, .. }
        | Item::Points { pen, .. }
        | Item::Circle { pen, .. } => Some(*pen),
        Item::Segment { .. } => Some(Pen::Line),
        Item::Label { .. } => None,
    }
}

/// Whether an item is a guide (a dotted line or circle to read values against), which a
/// label may cover when nothing better is free, rather than a mark it must never cover.
/// A solid line in the guide's colour (the wing's support bar and its hatching) is a
/// mark: a label over it would cut it.
fn is_guide(item: &Item) -> bool {
    match item {
        Item::Guide { .. } => true,
        Item::Circle { ink, .. } => *ink == Ink::Guide,
        Item::Curve { .. } | Item::Points { .. } | Item::Segment { .. } | Item::Label { .. } => {
            false
        }
    }
}

/// The items on a canvas with bounds `xb`, `yb` filling `rect`. A new pen starts a new
/// layer, drawn over the ones before; labels go on top, each placed where it covers no
/// mark and no other label (`figures::place`), or left out when there is no such place.
fn paint(items: &[Item], xb: [f64; 2], yb: [f64; 2], rect: Rect, buf: &mut Buffer, theme: &Theme) {
    if rect.width == 0 || rect.height == 0 {
        return;
    }
    // The marks, twice: all of them, and those no label may cover.
    let marks: Vec<&Item> = items
        .iter()
        .filter(|i| !matches!(i, Item::Label { .. }))
        .collect();
    if marks.len() == items.len() {
        // Nothing to place: the marks straight onto the screen.
        canvas(&marks, xb, yb, rect, buf, theme);
        return;
    }
    let hard: Vec<&Item> = marks.iter().copied().filter(|i| !is_guide(i)).collect();
    let scratch = Rect { x: 0, y: 0, ..rect };
    let mut all_buf = Buffer::empty(scratch);
    let mut hard_buf = Buffer::empty(scratch);
    canvas(&marks, xb, yb, scratch, &mut all_buf, theme);
    canvas(&hard, xb, yb, scratch, &mut hard_buf, theme);
    let mut grid = Grid::new(rect.width, rect.height);
    for row in 0..rect.height {
        for col in 0..rect.width {
            let cell = &all_buf[(col, row)];
            if hard_buf[(col, row)].symbol() != " " {
                grid.take(i32::from(col), i32::from(row), Taken::Hard);
            } else if cell.symbol() != " " {
                grid.take(i32::from(col), i32::from(row), Taken::Soft);
            }
            if cell.symbol() != " " {
                buf[(rect.x + col, rect.y + row)] = cell.clone();
            }
        }
    }
    // Continuous cell coordinates of a point (column right, row down).
    let (cols, rows) = (f64::from(rect.width - 1), f64::from(rect.height - 1));
    let fx = |x: f64| (x - xb[0]) / (xb[1] - xb[0]) * cols;
    let fy = |y: f64| (yb[1] - y) / (yb[1] - yb[0]) * rows;
    let cell = |v: f64| {
        if v.is_finite() {
            v.round().clamp(-1e6, 1e6) as i32
        } else {
            -1
        }
    };
    let coord = |c: Coord, range: [f64; 2]| match c {
        Coord::At(v) => v,
        Coord::Low => range[0],
        Coord::High => range[1],
    };
    let mut texts = Vec::new();
    let mut wants = Vec::new();
    for item in items {
        let Item::Label {
            at,
            text,
            ascii,
            accent,
        } = item
        else {
            continue;
        };
        let text = match (ascii, theme.look.ascii) {
            (Some(a), true) => (*a).to_string(),
            _ => say(theme, text),
        };
        let width = u16::try_from(crate::text::width(&text)).unwrap_or(u16::MAX);
        let mut line = None;
        let (candidates, fixed) = match *at {
            At::Nudged {
                x,
                y,
                cols: dc,
                rows: dr,
            } => (
                place::around(cell(fx(coord(x, xb)) + dc), cell(fy(coord(y, yb)) - dr)),
                false,
            ),
            At::UnderTop { x, rows: r } => {
                line = Some(cell(fx(x)));
                (
                    place::along_column(
                        cell(fx(x)),
                        if r < 0.0 {
                            i32::from(rect.height) + cell(r)
                        } else {
                            cell(r - 1.0)
                        }
                        .clamp(0, i32::from(rect.height) - 1),
                        rect.height,
                        width,
                    ),
                    false,
                )
            }
            At::Beside { x, y, right, up } => (
                place::beside(
                    cell(fx(coord(x, xb))),
                    cell(fy(coord(y, yb))),
                    width,
                    right,
                    up,
                ),
                false,
            ),
            At::Mark { x, y } => {
                // Off an axis, never on its cell: one cell to the point's side.
                let off = |v: f64, f: &dyn Fn(f64) -> f64, range: [f64; 2], flip: i32| {
                    let c = cell(f(v));
                    let zero = cell(f(0.0));
                    if v != 0.0 && range[0] < 0.0 && range[1] > 0.0 && c == zero {
                        c + if v < 0.0 { -flip } else { flip }
                    } else {
                        c
                    }
                };
                let c = off(x, &fx, xb, 1) - (i32::from(width) - 1) / 2;
                (vec![(c, off(y, &fy, yb, -1))], true)
            }
        };
        let style = if *accent {
            theme.accent()
        } else {
            Style::default()
        };
        texts.push((text, style));
        wants.push(place::Want {
            width,
            candidates,
            fixed,
            line,
        });
    }
    for ((text, style), at) in texts.iter().zip(place::place(&mut grid, &wants)) {
        if let Some((c, r)) = at {
            buf.set_string(rect.x + c, rect.y + r, text, *style);
        }
    }
}

/// The marks `items` drawn on a canvas filling `rect`.
fn canvas(
    items: &[&Item],
    xb: [f64; 2],
    yb: [f64; 2],
    rect: Rect,
    buf: &mut Buffer,
    theme: &Theme,
) {
    let coord = |c: Coord, range: [f64; 2]| match c {
        Coord::At(v) => v,
        Coord::Low => range[0],
        Coord::High => range[1],
    };
    let first = items.iter().find_map(|i| pen_of(i)).unwrap_or(Pen::Line);
    Canvas::default()
        .x_bounds(xb)
        .y_bounds(yb)
        .marker(marker(first, theme))
        .paint(|ctx| {
            // None after an ASCII segment's own marker.
            let mut pen = Some(first);
            for item in items {
                if let Some(p) = pen_of(item)
                    && Some(p) != pen
                {
                    ctx.marker(marker(p, theme));
                    pen = Some(p);
                }
                match item {
                    Item::Guide {
                        from,
                        to,
                        steps,
                        ink,
                        show,
                        ..
                    } => {
                        if *show == Show::Page {
                            continue;
                        }
                        let (x0, y0) = (coord(from.0, xb), coord(from.1, yb));
                        let (x1, y1) = (coord(to.0, xb), coord(to.1, yb));
                        let n = (*steps).max(1);
                        let coords: Vec<(f64, f64)> = (0..=n)
                            .map(|i| {
                                (
                                    x0 + (x1 - x0) * i as f64 / n as f64,
                                    y0 + (y1 - y0) * i as f64 / n as f64,
                                )
                            })
                            .collect();
                        ctx.draw(&Points {
                            coords: &coords,
                            color: color(*ink, theme),
                        });
                    }
                    Item::Curve { points, ink, .. } => {
                        polyline(ctx, points, color(*ink, theme));
                    }
                    Item::Points { points, ink, .. } => ctx.draw(&Points {
                        coords: points,
                        color: color(*ink, theme),
                    }),
                    Item::Segment { from, to, ink } => {
                        if theme.look.ascii {
                            // A line in the character its slope looks like, so a spring
                            // reads /\/\ and a box +--+, not a block of stars.
                            ctx.marker(Marker::Custom(slope_char(*from, *to, xb, yb, rect)));
                            pen = None;
                        }
                        ctx.draw(&Line {
                            x1: from.0,
                            y1: from.1,
                            x2: to.0,
                            y2: to.1,
                            color: color(*ink, theme),
                        });
                    }
                    Item::Circle {
                        centre,
                        radius,
                        ink,
                        ..
                    } => ctx.draw(&Circle {
                        x: centre.0,
                        y: centre.1,
                        radius: *radius,
                        color: color(*ink, theme),
                    }),
                    Item::Label { .. } => {}
                }
            }
        })
        .render(rect, buf);
}

/// The ASCII character a straight line from `a` to `b` looks like on a canvas with
/// bounds `xb`, `yb` filling `rect` (a cell is about twice as tall as wide).
fn slope_char(a: (f64, f64), b: (f64, f64), xb: [f64; 2], yb: [f64; 2], rect: Rect) -> char {
    let across = (b.0 - a.0) / (xb[1] - xb[0]) * f64::from(rect.width);
    let up = (b.1 - a.1) / (yb[1] - yb[0]) * f64::from(rect.height) * 2.0;
    if up.abs() < 0.25 * across.abs() {
        '-'
    } else if across.abs() < 0.4 * up.abs() {
        '|'
    } else if (across > 0.0) == (up > 0.0) {
        '/'
    } else {
        '\\'
    }
}

/// Key lines under a figure, wrapped so no value is cut off (the figure is drawn only
/// where they all fit, see [`fits`]); returns the area left above them.
fn key_lines(area: Rect, buf: &mut Buffer, theme: &Theme, lines: &[String]) -> Rect {
    let cols = usize::from(area.width);
    let wrapped: Vec<String> = lines
        .iter()
        .flat_map(|l| crate::text::wrap(&say(theme, l), cols))
        .collect();
    let n = u16::try_from(wrapped.len()).unwrap_or(0).min(area.height);
    let key = Rect {
        y: area.bottom() - n,
        height: n,
        ..area
    };
    let text: Vec<TextLine> = wrapped
        .into_iter()
        .take(usize::from(n))
        .map(|l| TextLine::from(Span::styled(l, theme.dim())))
        .collect();
    Paragraph::new(text).render(key, buf);
    Rect {
        height: area.height - n,
        ..area
    }
}

/// Axes with tick labels around a plot; returns the rectangle the canvas fills.
struct Axes {
    x: [f64; 2],
    y: [f64; 2],
    x_ticks: Vec<(f64, String)>,
    y_ticks: Vec<(f64, String)>,
    x_name: &'static str,
    /// The label of the range's far end, with its unit (as the page gives it).
    x_end: String,
}

impl Axes {
    fn draw(&self, area: Rect, buf: &mut Buffer, theme: &Theme) -> Rect {
        let label_w = self
            .y_ticks
            .iter()
            .map(|(_, s)| crate::text::width(s))
            .max()
            .unwrap_or(0);
        let label_w = u16::try_from(label_w)
            .unwrap_or(0)
            .saturating_add(1)
            .min(area.width / 3);
        let plot = Rect {
            x: area.x + label_w,
            y: area.y,
            width: area.width - label_w,
            height: area.height.saturating_sub(1),
        };
        if plot.height < 2 || plot.width < 4 {
            return plot;
        }
        let row_of = |y: f64| {
            let f = (self.y[1] - y) / (self.y[1] - self.y[0]);
            plot.y
                + (f * f64::from(plot.height - 1))
                    .round()
                    .clamp(0.0, f64::from(plot.height - 1)) as u16
        };
        for (y, label) in &self.y_ticks {
            let w = u16::try_from(crate::text::width(label)).unwrap_or(0);
            let x = plot.x.saturating_sub(w + 1).max(area.x);
            buf.set_string(x, row_of(*y), label, theme.dim());
        }
        let bottom = plot.bottom();
        let col_of = |x: f64| {
            let f = (x - self.x[0]) / (self.x[1] - self.x[0]);
            plot.x
                + (f * f64::from(plot.width - 1))
                    .round()
                    .clamp(0.0, f64::from(plot.width - 1)) as u16
        };
        // The axis name sits under the y labels when it fits there. When it does not,
        // its symbol alone goes there ("ω" of "ω (s⁻¹)") and the far end of the range
        // is labelled at the right with its unit, as the page labels it, unless a tick
        // already stands at that end.
        let width_of = |s: &str| u16::try_from(crate::text::width(s)).unwrap_or(u16::MAX);
        let mut x_name = say(theme, self.x_name);
        let mut right_limit = area.right();
        let mut ticks = self.x_ticks.clone();
        if width_of(&x_name) >= label_w {
            let bare = x_name.split(" (").next().unwrap_or_default().to_string();
            x_name = if width_of(&bare) < label_w {
                bare
            } else {
                String::new()
            };
            // A tick at the far end gives way to the end's label with its unit.
            if ticks
                .last()
                .is_some_and(|(x, _)| col_of(*x) == col_of(self.x[1]))
            {
                ticks.pop();
            }
            let end_w = width_of(&self.x_end);
            if end_w < plot.width / 2 {
                let x = area.right().saturating_sub(end_w);
                buf.set_string(x, bottom, &self.x_end, theme.dim());
                right_limit = x.saturating_sub(1);
            }
        }
        let name_w = width_of(&x_name);
        let name_x = area.x;
        let mut next_free = if name_w > 0 { plot.x } else { area.x };
        for (x, label) in &ticks {
            let w = u16::try_from(crate::text::width(label)).unwrap_or(0);
            let cx = col_of(*x)
                .saturating_sub(w / 2)
                .max(next_free)
                .min(area.right().saturating_sub(w));
            if cx + w <= right_limit && cx >= next_free {
                buf.set_string(cx, bottom, label, theme.dim());
                next_free = cx + w + 1;
            }
        }
        buf.set_string(name_x, bottom, &x_name, theme.dim());
        plot
    }
}

/// Polyline through consecutive samples.
fn polyline(ctx: &mut Context, pts: &[(f64, f64)], color: Color) {
    for w in pts.windows(2) {
        ctx.draw(&Line {
            x1: w[0].0,
            y1: w[0].1,
            x2: w[1].0,
            y2: w[1].1,
            color,
        });
    }
}

/// Bounds moved (by under a cell) so that x = 0 and y = 0 fall on the middle of a cell:
/// there the dotted axes (one mark a cell) and the fine lines (braille, several dots a
/// cell) agree on which cell holds 0, so a leg lying on the real axis is drawn on it and
/// not on the row under it.
fn on_cells(x: [f64; 2], y: [f64; 2], area: Rect) -> ([f64; 2], [f64; 2]) {
    let shift = |b: [f64; 2], cells: u16, from_top: bool| {
        let span = b[1] - b[0];
        let n = f64::from(cells.saturating_sub(1));
        if !(b[0] < 0.0 && b[1] > 0.0 && span.is_finite() && n > 0.0) {
            return b;
        }
        let f = if from_top { b[1] } else { -b[0] } / span * n;
        let s = (f.round() - f) * span / n;
        let s = if from_top { s } else { -s };
        [b[0] + s, b[1] + s]
    };
    (shift(x, area.width, false), shift(y, area.height, true))
}

/// Bounds for a drawing to scale: a terminal cell is about twice as tall as wide, so one
/// unit must span twice as many columns as rows.
fn to_scale(plot: Rect, x: [f64; 2], y: [f64; 2]) -> ([f64; 2], [f64; 2]) {
    let cols = f64::from(plot.width.max(1));
    let rows = f64::from(plot.height.max(1)) * 2.0;
    let sx = (x[1] - x[0]).max(f64::MIN_POSITIVE);
    let sy = (y[1] - y[0]).max(f64::MIN_POSITIVE);
    let s = (sx / cols).max(sy / rows);
    let (cx, cy) = ((x[0] + x[1]) / 2.0, (y[0] + y[1]) / 2.0);
    let (hx, hy) = (s * cols / 2.0, s * rows / 2.0);
    ([cx - hx, cx + hx], [cy - hy, cy + hy])
}
