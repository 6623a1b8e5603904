//! Plain text on stdout, for whoever cannot or will not use the full screen: the lesson
//! list, a lesson with its figures in words (`lesson N --print`), and one plot (`plot`).
//! Nothing here writes an escape code.
//!
//! - [`chart`]: a plot as lines of text, in braille (textplots) or ASCII.
//! - [`command`]: the subcommands' glue: widths, completions, the man page.
//!
//! Direction: `chart`, `checkpoint`, `command`

pub mod chart;
pub mod checkpoint;
pub mod command;

use crate::figures::{self, Description, Item, Moment, Pen, Picture, Plot, Show};
use crate::lessons::{Figure, Lesson};
use crate::model::{Analysis, Curves, Param, SETUPS};
use crate::text::{to_ascii, width, wrap};

/// The plots `resonance plot` draws.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum PlotKind {
    /// X(t), with the steady state x_p(t)
    Displacement,
    /// A(ω), with ω_r marked
    Amplitude,
    /// φ(ω), with ω0 marked
    Phase,
    /// Five wings of different ω0 on one drive: each one's amplitude and phase, in words
    Wings,
    /// Bode plots: the gain in dB and the phase lag against log ω, two decades around ω0
    Bode,
    /// P(ω), the steady state's mean power, with ω0, ω_r and the half-power points marked
    Power,
    /// The phase plane: the path (X, X') from the start, with Euler's points beside it
    PhasePlane,
}

impl PlotKind {
    /// The figure it prints first.
    pub fn figure(self) -> Figure {
        self.figures()[0]
    }

    /// The figures it prints, one under another (the Bode plot is two).
    pub fn figures(self) -> &'static [Figure] {
        match self {
            PlotKind::Displacement => &[Figure::Displacement],
            PlotKind::Amplitude => &[Figure::Amplitude],
            PlotKind::Phase => &[Figure::Phase],
            PlotKind::Bode => &[Figure::Bode, Figure::BodePhase],
            PlotKind::Power => &[Figure::Power],
            PlotKind::Wings => &[Figure::Wings],
            PlotKind::PhasePlane => &[Figure::PhasePlane],
        }
    }
}

/// Rows of each plot inside a printed lesson.
pub const LESSON_PLOT_ROWS: usize = 12;

/// How text is laid out: the column limit and the alphabet.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    /// No line is wider than this many columns.
    pub width: usize,
    /// Every byte printable ASCII.
    pub ascii: bool,
}

/// Lines of output under a [`Layout`].
struct Out {
    layout: Layout,
    lines: Vec<String>,
}

impl Out {
    fn new(layout: Layout) -> Out {
        Out {
            layout,
            lines: Vec::new(),
        }
    }

    /// Text in the layout's alphabet.
    fn say(&self, s: &str) -> String {
        let s = crate::text::typeset(s);
        if self.layout.ascii { to_ascii(&s) } else { s }
    }

    /// A paragraph, wrapped.
    fn para(&mut self, s: &str) {
        let s = self.say(s);
        self.lines.extend(wrap(&s, self.layout.width));
    }

    /// A paragraph wrapped with every line after the first indented by `indent` columns.
    fn hanging(&mut self, s: &str, indent: usize) {
        let s = self.say(s);
        let cols = self.layout.width;
        let lines = wrap(&s, cols);
        let Some((first, rest)) = lines.split_first() else {
            return;
        };
        self.lines.push(first.clone());
        let pad = " ".repeat(indent.min(cols / 2));
        for line in wrap(&rest.join(" "), cols - pad.len()) {
            self.lines.push(format!("{pad}{line}"));
        }
    }

    fn blank(&mut self) {
        if self.lines.last().is_some_and(|l| !l.is_empty()) {
            self.lines.push(String::new());
        }
    }

    /// A heading underlined with `mark`.
    fn heading(&mut self, s: &str, mark: char) {
        let start = self.lines.len();
        self.para(s);
        let w = self.lines[start..]
            .iter()
            .map(|l| width(l))
            .max()
            .unwrap_or(0);
        self.lines.push(mark.to_string().repeat(w));
    }

    fn text(mut self) -> String {
        while self.lines.last().is_some_and(|l| l.is_empty()) {
            self.lines.pop();
        }
        let mut s = self.lines.join("\n");
        s.push('\n');
        s
    }
}

/// `resonance lessons`: one line per lesson, number then title.
pub fn lesson_list(lessons: &[Lesson], ascii: bool) -> String {
    let digits = lessons.len().to_string().len();
    let mut s = String::new();
    for (i, lesson) in lessons.iter().enumerate() {
        let title = if ascii {
            to_ascii(&lesson.title)
        } else {
            lesson.title.clone()
        };
        s.push_str(&format!("{:>digits$}  {title}\n", i + 1));
    }
    s
}

/// The parameters in one sentence, with the setup's name when they are one.
pub fn parameters_sentence(a: &Analysis) -> String {
    let values: Vec<String> = Param::ALL
        .iter()
        .map(|&p| {
            let unit = p.unit();
            format!(
                "{} = {} {unit}",
                p.symbol(),
                crate::describe::param_value(a, p)
            )
        })
        .collect();
    let setup = SETUPS
        .iter()
        .find(|s| s.params == a.params)
        .map_or("custom".to_string(), |s| format!("the {} setup", s.name));
    format!("Parameters ({setup}): {}.", values.join(", "))
}

/// How a lesson is printed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Form {
    /// A handout (`lesson N --print`): headings underlined, each plot drawn, and the
    /// checkpoint with its answer below a fold line.
    Page,
    /// To be heard or read line by line (the line mode): headings on a line of their
    /// own, each figure in words alone (its axes, where its marks are, its values, its
    /// key and what it shows) and no checkpoint, which is asked, not printed.
    Words,
}

/// `resonance lesson N --print`: lesson `index` (0-based) of `lessons` as plain text.
pub fn lesson(
    lessons: &[Lesson],
    index: usize,
    a: &Analysis,
    c: &Curves,
    layout: Layout,
) -> Option<String> {
    lesson_in(lessons, index, a, c, layout, Form::Page)
}

/// Lesson `index` (0-based) of `lessons` as plain text in `form`.
pub fn lesson_in(
    lessons: &[Lesson],
    index: usize,
    a: &Analysis,
    c: &Curves,
    layout: Layout,
    form: Form,
) -> Option<String> {
    let lesson = lessons.get(index)?;
    let mut out = Out::new(layout);
    let underline = |out: &mut Out, text: &str, mark: char| match form {
        Form::Page => out.heading(text, mark),
        Form::Words => out.para(text),
    };
    underline(
        &mut out,
        &format!(
            "Lesson {} of {}: {}",
            index + 1,
            lessons.len(),
            lesson.title
        ),
        '=',
    );
    out.para(&parameters_sentence(a));
    for para in lesson.paragraphs(a, c) {
        out.blank();
        out.para(&para);
    }
    if let Some(t) = lesson.try_this(a, c) {
        out.blank();
        out.para(&format!("Try this: {t}"));
    }
    let count = lesson.figures.len();
    for (i, &fig) in lesson.figures.iter().enumerate() {
        out.blank();
        let title = if count > 1 {
            format!("Figure {} of {count}: {}", i + 1, fig.title())
        } else {
            format!("Figure: {}", fig.title())
        };
        underline(&mut out, &title, '-');
        let d = figures::describe(fig, a, c, Moment::START);
        match form {
            Form::Page => body(&mut out, &d, Draw::Page(LESSON_PLOT_ROWS)),
            Form::Words => body(&mut out, &d, Draw::Words),
        }
    }
    if form == Form::Page {
        checkpoint::print(&mut out, lesson, a, c);
    }
    Some(out.text())
}

/// How a figure's plot is given.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Draw {
    /// Drawn this many rows high, in the layout's characters (braille, or ASCII).
    Page(usize),
    /// Drawn this many rows high in ASCII characters whatever the layout's alphabet (a
    /// reader or a braille display reads them as text, where braille dots are noise).
    Ascii(usize),
    /// Not drawn: the marks it would carry are said in words.
    Words,
}

/// A figure's description as text under `out`'s layout: the plot (see [`Draw`]) with
/// its axes in words, or the labelled values; the key; then what it shows.
fn body(out: &mut Out, d: &Description, draw: Draw) {
    if let Some(axes) = &d.axes {
        out.para(axes);
    }
    let (rows, glyphs_ascii) = match draw {
        Draw::Page(rows) => (rows, out.layout.ascii),
        Draw::Ascii(rows) => (rows, true),
        Draw::Words => (0, true),
    };
    match (&d.picture, draw) {
        (Picture::Plot(plot), Draw::Words) => {
            for (_, mark) in &plot.markers {
                out.para(&format!("Marked on the plot: {mark}."));
            }
        }
        (Picture::Plot(plot), _) => {
            let chart = chart_of(plot, out.layout.ascii);
            match chart.render(out.layout.width, rows, glyphs_ascii) {
                Some(lines) => {
                    out.blank();
                    out.lines.extend(lines);
                }
                None => {
                    out.para(&format!(
                        "(The plot needs at least {} columns; --width {} shows it.)",
                        chart.min_width(),
                        chart.min_width()
                    ));
                }
            }
        }
        (Picture::Note(note), Draw::Ascii(_)) => out.para(note),
        _ => {}
    }
    if !d.values.is_empty() {
        out.blank();
        for (label, value) in &d.values {
            out.hanging(&format!("{label}: {value}"), 2);
        }
    }
    // A still moment of the animation means nothing on the page.
    if !d.animated && !d.caption.is_empty() {
        out.blank();
        out.para(&format!("Key: {}.", d.caption.join("; ")));
    }
    out.blank();
    out.para(&d.paragraph);
}

/// A figure's description as plain text `width` columns wide (plots `rows` high).
pub fn figure_text(d: &Description, layout: Layout, rows: usize) -> String {
    let mut out = Out::new(layout);
    body(&mut out, d, Draw::Page(rows));
    out.text()
}

/// One figure for the line mode's `figure NAME`: its title, then the plot drawn in
/// ASCII characters `rows` high with the words in the layout's alphabet, its axes,
/// marks, values, key and paragraph. A drawing (the wing, the triangle, the roots, the
/// wings) is its words alone.
pub fn figure_drawn(d: &Description, layout: Layout, rows: usize) -> String {
    let mut out = Out::new(layout);
    out.para(d.figure.title());
    body(&mut out, d, Draw::Ascii(rows));
    out.text()
}

/// A plot as the page draws it: its curves, the steady state's dots, the guides the
/// page shows and the markers with their sentences, in the output's alphabet. The
/// envelope and the student's ω are left to the screen: braille has one kind of dot, so
/// a second dotted curve could not be told from x_p, and the page names ω in words.
pub fn chart_of(plot: &Plot, ascii: bool) -> chart::Chart {
    let say = |s: &str| if ascii { to_ascii(s) } else { s.to_string() };
    let mut series = Vec::new();
    let (mut guides_v, mut guides_h) = (Vec::new(), Vec::new());
    for item in &plot.items {
        match item {
            Item::Curve { points, pen, .. } | Item::Points { points, pen, .. } => match pen {
                // The page draws a second line as a line too: its words tell them apart.
                Pen::Line | Pen::Cross => series.push(chart::Series {
                    points: points.clone(),
                    mark: chart::Mark::Line,
                }),
                // Every other of the screen's dots: closer ones merge into a line.
                Pen::Steady => series.push(chart::Series {
                    points: points.iter().step_by(2).copied().collect(),
                    mark: chart::Mark::Dots,
                }),
                Pen::Dots | Pen::Envelope => {}
                // No printed command keeps a ghost; a third mark would need its own.
                Pen::Ghost => {}
            },
            Item::Guide { from, to, show, .. } if *show != Show::Screen => {
                use figures::Coord::At;
                match (from, to) {
                    ((At(x0), _), (At(x1), _)) if x0 == x1 => guides_v.push(*x0),
                    ((_, At(y0)), (_, At(y1))) if y0 == y1 => guides_h.push(*y0),
                    _ => {}
                }
            }
            _ => {}
        }
    }
    chart::Chart {
        x: plot.x.range,
        y: plot.y.range,
        series,
        guides_v,
        guides_h,
        markers: plot
            .markers
            .iter()
            .map(|(x, label)| (*x, say(label)))
            .collect(),
        x_labels: plot.x.ends.clone().map(|l: String| say(&l)),
        y_labels: plot.y.ends.clone().map(|l: String| say(&l)),
    }
}

/// Why a plot cannot be drawn at the width asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TooNarrow {
    pub needed: usize,
}

/// `resonance plot KIND`: the plot `width` columns wide with `rows` rows of plot area, the
/// axes and marks in words above it (each plot in turn, when the kind has several). A
/// figure that cannot be drawn for these parameters (no damping, no power) is said in
/// words.
pub fn plot(
    kind: PlotKind,
    a: &Analysis,
    c: &Curves,
    width: usize,
    rows: usize,
    ascii: bool,
) -> Result<String, TooNarrow> {
    let mut out = Out::new(Layout { width, ascii });
    for (i, &fig) in kind.figures().iter().enumerate() {
        let d = figures::describe(fig, a, c, Moment::START);
        if i > 0 {
            out.blank();
        }
        out.heading(fig.title(), '=');
        if i == 0 {
            out.para(&parameters_sentence(a));
        }
        match &d.picture {
            Picture::Plot(plot) => {
                let chart = chart_of(plot, ascii);
                let lines = chart.render(width, rows, ascii).ok_or(TooNarrow {
                    needed: chart.min_width(),
                })?;
                if let Some(axes) = &d.axes {
                    out.para(axes);
                }
                out.blank();
                out.lines.extend(lines);
                // The phase plane's key is its result, Euler against the exact motion:
                // it is printed under the plot, with what the plot shows.
                if fig == Figure::PhasePlane {
                    out.blank();
                    out.para(&format!("Key: {}.", d.caption.join("; ")));
                    out.blank();
                    out.para(&d.paragraph);
                }
            }
            Picture::Note(note) => out.para(note),
            Picture::Drawing(_) => {
                // A drawing (the wings) is printed as its values and what it shows.
                out.blank();
                body(&mut out, &d, Draw::Page(rows));
            }
        }
    }
    Ok(out.text())
}
