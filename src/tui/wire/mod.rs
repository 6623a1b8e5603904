//! A backend wrapper that sends fewer bytes for the same picture.
//!
//! ratatui's diff hands the backend every changed cell, and the crossterm backend sends a
//! colour change whenever a cell's colours differ from the previous cell's. When a curve
//! moves, most changed cells in a plot become blank, and a blank cell carries the
//! default foreground: between two cyan braille cells it costs two colour changes (about
//! 28 bytes) for a character that shows no foreground at all. [`Frugal`] gives such a
//! blank the colours already in force, so the terminal shows exactly the same thing and
//! the colour change is not sent.
//!
//! The backend also moves the cursor (6 to 8 bytes) over every run of unchanged cells
//! between two changed ones. [`Frugal`] keeps a copy of what the screen shows, and where
//! sending the gap's cells again (with the style changes they need) is shorter than the
//! move, it sends them instead, which leaves the screen as it was.
//!
//! Last, it writes the cells itself ([`sgr`]): the crossterm backend restates both
//! colours in 256-colour form at every change (`ESC[38;5;6;49m`, 12 bytes), where the
//! 16-colour code says the same in 5 (`ESC[36m`).

pub mod sgr;

use ratatui::backend::{Backend, ClearType, CrosstermBackend, TestBackend, WindowSize};
use ratatui::buffer::Cell;
use ratatui::layout::{Position, Size};
use ratatui::style::{Color, Modifier};

/// Modifiers that show on a blank cell, so a blank that has them is sent as it is.
const SHOWS_ON_BLANK: Modifier = Modifier::REVERSED
    .union(Modifier::UNDERLINED)
    .union(Modifier::CROSSED_OUT)
    .union(Modifier::SLOW_BLINK)
    .union(Modifier::RAPID_BLINK);

/// Wraps a backend; see the module documentation.
pub struct Frugal<B> {
    inner: B,
    /// The cells of one draw, reworked; kept to reuse its allocation.
    cells: Vec<(u16, u16, Cell)>,
    /// The same as operations for the sink, with erases for blank row ends.
    ops: Vec<Op>,
    /// What the screen shows, row by row, as far as this backend has drawn it; `None`
    /// when that is not known (after a partial clear), until the next full clear. A new
    /// terminal counts as blank, as ratatui assumes.
    screen: Option<Screen>,
}

struct Screen {
    width: u16,
    height: u16,
    cells: Vec<Cell>,
}

impl Screen {
    /// A blank screen; it grows to cover every cell drawn on it.
    fn blank() -> Screen {
        Screen {
            width: 0,
            height: 0,
            cells: Vec::new(),
        }
    }

    fn grow(&mut self, width: u16, height: u16) {
        if width <= self.width && height <= self.height {
            return;
        }
        // Grow by at least half again each time, so a first frame that fills the screen
        // row by row copies the grid a few times, not once per row.
        let ahead = |want: u16, have: u16| {
            if want <= have {
                have
            } else {
                want.max(have.saturating_add(have / 2))
            }
        };
        let (w, h) = (ahead(width, self.width), ahead(height, self.height));
        let mut cells = vec![Cell::default(); usize::from(w) * usize::from(h)];
        for (y, row) in self
            .cells
            .chunks(usize::from(self.width).max(1))
            .enumerate()
        {
            let start = y * usize::from(w);
            cells[start..start + row.len()].clone_from_slice(row);
        }
        *self = Screen {
            width: w,
            height: h,
            cells,
        };
    }

    /// The first column from which row `y` is erasable blanks to its end (the row's
    /// width when its last cell is not).
    fn blank_from(&self, y: u16) -> u16 {
        if y >= self.height {
            return 0;
        }
        let start = usize::from(y) * usize::from(self.width);
        let row = &self.cells[start..start + usize::from(self.width)];
        let trailing = row.iter().rev().take_while(|c| erasable(c)).count();
        self.width - u16::try_from(trailing).unwrap_or(self.width)
    }

    fn get(&self, x: u16, y: u16) -> Option<&Cell> {
        if x >= self.width || y >= self.height {
            return None;
        }
        self.cells
            .get(usize::from(y) * usize::from(self.width) + usize::from(x))
    }

    fn set(&mut self, x: u16, y: u16, cell: &Cell) {
        self.grow(x.saturating_add(1), y.saturating_add(1));
        if x >= self.width || y >= self.height {
            return;
        }
        let i = usize::from(y) * usize::from(self.width) + usize::from(x);
        if let Some(c) = self.cells.get_mut(i) {
            c.clone_from(cell);
        }
        // A wide character covers the cells after it: mark them unknown (an empty
        // symbol), so that no gap is ever filled over its right half.
        let wide = crate::text::width(cell.symbol());
        let row_end = (usize::from(y) + 1) * usize::from(self.width);
        for c in self
            .cells
            .iter_mut()
            .take(row_end)
            .skip(i + 1)
            .take(wide.saturating_sub(1))
        {
            c.set_symbol("");
        }
    }

    /// The cells of `xs` on row `y` as they would be sent again after `style`, if
    /// sending them (with any style changes they need, and the change to `next` after
    /// them) costs fewer bytes than moving the cursor over them to `next`. Each must be
    /// known and one column wide.
    fn resend(
        &self,
        xs: std::ops::Range<u16>,
        y: u16,
        style: &Cell,
        next: &Cell,
    ) -> Option<Vec<Cell>> {
        let budget = move_cost(xs.end, y) + sgr::change_len(style, next);
        let mut cost = 0;
        let mut running = style;
        let mut gap: Vec<Cell> = Vec::new();
        for x in xs {
            let c = self.get(x, y)?;
            if crate::text::width(c.symbol()) != 1 {
                return None;
            }
            let c = as_sent(c, running);
            cost += c.symbol().len() + sgr::change_len(running, &c);
            if cost >= budget {
                return None;
            }
            gap.push(c);
            running = gap.last()?;
        }
        cost += sgr::change_len(running, next);
        (cost < budget).then_some(gap)
    }
}

/// Bytes of the cursor move to column x, row y (CSI row ; col H, both counted from 1).
fn move_cost(x: u16, y: u16) -> usize {
    let digits = |n: u32| n.checked_ilog10().map_or(1, |d| d as usize + 1);
    4 + digits(u32::from(y) + 1) + digits(u32::from(x) + 1)
}

impl<B> Frugal<B> {
    pub fn new(inner: B) -> Self {
        Frugal {
            inner,
            cells: Vec::new(),
            ops: Vec::new(),
            screen: Some(Screen::blank()),
        }
    }

    pub fn inner(&self) -> &B {
        &self.inner
    }

    pub fn inner_mut(&mut self) -> &mut B {
        &mut self.inner
    }
}

/// Whether `cell` looks the same drawn with foreground `fg` and modifiers `modifier`:
/// a plain space whose background is already in force, with no modifier that shows on a
/// blank on either side.
fn blank_under(cell: &Cell, bg: Color, modifier: Modifier) -> bool {
    cell.symbol() == " "
        && cell.bg == bg
        && !cell.modifier.intersects(SHOWS_ON_BLANK)
        && !modifier.intersects(SHOWS_ON_BLANK)
}

/// A backend that Frugal can hand its reworked cells to.
pub trait Sink: Backend {
    fn send(&mut self, ops: &[Op]) -> Result<(), Self::Error>;
}

/// What Frugal hands its sink.
#[derive(Debug, Clone, PartialEq)]
pub enum Op {
    /// Draw this cell at (column, row).
    Cell(u16, u16, Cell),
    /// Blank the row from this column to its end (the terminal's "erase in line"), in
    /// the default style: cheaper than sending the blanks one by one.
    EraseToEnd(u16, u16),
}

/// The terminal: the cells are written by [`sgr::write_ops`].
impl<W: std::io::Write> Sink for CrosstermBackend<W> {
    fn send(&mut self, ops: &[Op]) -> std::io::Result<()> {
        sgr::write_ops(self, ops)
    }
}

/// Tests: the cells land in the test buffer as they are; an erase writes default blanks.
impl Sink for TestBackend {
    fn send(&mut self, ops: &[Op]) -> Result<(), Self::Error> {
        let width = self.buffer().area.width;
        let blank = Cell::default();
        let cells = ops.iter().flat_map(|op| {
            let (cells, erased) = match op {
                Op::Cell(x, y, cell) => (Some((*x, *y, cell)), None),
                Op::EraseToEnd(x, y) => (None, Some((*x..width).map(move |cx| (cx, *y)))),
            };
            cells.into_iter().chain(
                erased
                    .into_iter()
                    .flatten()
                    .map(|(cx, cy)| (cx, cy, &blank)),
            )
        });
        self.draw(cells)
    }
}

/// Whether the terminal's erase leaves `cell` looking as it is: a space on the default
/// background with no attribute that shows on a blank.
fn erasable(cell: &Cell) -> bool {
    blank_under(cell, Color::Reset, Modifier::empty())
}

/// Fewest blanks at the end of a row worth an erase instead (it costs 3 bytes, and may
/// need a style reset of 4).
const ERASE_FROM: usize = 8;

/// `cell` as it is sent after a cell of style `style`: a blank that shows no
/// foreground or attribute takes them from `style`, so that no style change is sent.
fn as_sent(cell: &Cell, style: &Cell) -> Cell {
    let mut cell = cell.clone();
    if blank_under(&cell, style.bg, style.modifier) {
        cell.fg = style.fg;
        cell.modifier = style.modifier;
        cell.underline_color = style.underline_color;
    }
    cell
}

impl<B: Sink> Frugal<B> {
    /// A blank mirror, sized to the terminal when its size is known.
    fn blank_screen(&self) -> Screen {
        let mut screen = Screen::blank();
        if let Ok(size) = self.inner.size() {
            screen.grow(size.width, size.height);
        }
        screen
    }
}

impl<B: Sink> Backend for Frugal<B> {
    type Error = B::Error;

    fn draw<'a, I>(&mut self, content: I) -> Result<(), Self::Error>
    where
        I: Iterator<Item = (u16, u16, &'a Cell)>,
    {
        // Every draw starts from the default style; `style` holds the one in force.
        let mut style = Cell::default();
        // The last cell sent: where, and how wide.
        let mut last: Option<(u16, u16, usize)> = None;
        self.cells.clear();
        for (x, y, cell) in content {
            let cell = as_sent(cell, &style);
            if let (Some((lx, ly, 1)), Some(screen)) = (last, &self.screen)
                && ly == y
                && x > lx + 1
                && let Some(gap) = screen.resend(lx + 1..x, y, &style, &cell)
            {
                if let Some(c) = gap.last() {
                    style.clone_from(c);
                }
                self.cells
                    .extend((lx + 1..x).zip(gap).map(|(gx, c)| (gx, y, c)));
            }
            style.clone_from(&cell);
            last = Some((x, y, crate::text::width(cell.symbol())));
            self.cells.push((x, y, cell));
        }
        if let Some(screen) = &mut self.screen {
            for (x, y, cell) in &self.cells {
                screen.set(*x, *y, cell);
            }
        }
        // Rows whose changed cells end in enough blanks: erase from where the row is
        // blank to its end (as the mirror shows it once this draw is done).
        let mut erase_from: Vec<(u16, u16)> = Vec::new();
        if let Some(screen) = &self.screen {
            let mut i = 0;
            while i < self.cells.len() {
                let y = self.cells[i].1;
                let row_end = self.cells[i..]
                    .iter()
                    .position(|c| c.1 != y)
                    .map_or(self.cells.len(), |n| i + n);
                let from = screen.blank_from(y);
                let tail = self.cells[i..row_end]
                    .iter()
                    .filter(|c| c.0 >= from)
                    .count();
                if tail >= ERASE_FROM {
                    erase_from.push((y, from));
                }
                i = row_end;
            }
        }
        self.ops.clear();
        let mut rows = erase_from.iter().peekable();
        for (x, y, cell) in self.cells.drain(..) {
            while rows.peek().is_some_and(|(ry, _)| *ry < y) {
                rows.next();
            }
            match rows.peek() {
                Some(&&(ry, from)) if ry == y && x >= from => {
                    if !matches!(self.ops.last(), Some(Op::EraseToEnd(_, ey)) if *ey == y) {
                        self.ops.push(Op::EraseToEnd(x, y));
                    }
                }
                _ => self.ops.push(Op::Cell(x, y, cell)),
            }
        }
        self.inner.send(&self.ops)
    }

    fn append_lines(&mut self, n: u16) -> Result<(), Self::Error> {
        self.screen = None;
        self.inner.append_lines(n)
    }

    fn hide_cursor(&mut self) -> Result<(), Self::Error> {
        self.inner.hide_cursor()
    }

    fn show_cursor(&mut self) -> Result<(), Self::Error> {
        self.inner.show_cursor()
    }

    fn get_cursor_position(&mut self) -> Result<Position, Self::Error> {
        self.inner.get_cursor_position()
    }

    fn set_cursor_position<P: Into<Position>>(&mut self, position: P) -> Result<(), Self::Error> {
        self.inner.set_cursor_position(position)
    }

    fn clear(&mut self) -> Result<(), Self::Error> {
        self.inner.clear()?;
        self.screen = Some(self.blank_screen());
        Ok(())
    }

    fn clear_region(&mut self, clear_type: ClearType) -> Result<(), Self::Error> {
        self.inner.clear_region(clear_type)?;
        self.screen = match clear_type {
            ClearType::All => Some(self.blank_screen()),
            _ => None,
        };
        Ok(())
    }

    fn size(&self) -> Result<Size, Self::Error> {
        self.inner.size()
    }

    fn window_size(&mut self) -> Result<WindowSize, Self::Error> {
        self.inner.window_size()
    }

    fn flush(&mut self) -> Result<(), Self::Error> {
        self.inner.flush()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ratatui::backend::TestBackend;
    use ratatui::style::Style;

    fn cell(symbol: &'static str, style: Style) -> Cell {
        let mut c = Cell::new(symbol);
        c.set_style(style);
        c
    }

    /// Draws one row through Frugal into a TestBackend and returns what each cell got.
    fn drawn(row: &[Cell]) -> Vec<Cell> {
        let width = u16::try_from(row.len()).unwrap();
        let mut f = Frugal::new(TestBackend::new(width, 1));
        f.draw(
            row.iter()
                .enumerate()
                .map(|(x, c)| (u16::try_from(x).unwrap(), 0, c)),
        )
        .unwrap();
        let buf = f.inner().buffer();
        (0..width).map(|x| buf[(x, 0)].clone()).collect()
    }

    #[test]
    fn a_plain_blank_takes_the_colour_in_force() {
        let cyan = Style::new().fg(Color::Cyan);
        let out = drawn(&[cell("⡇", cyan), cell(" ", Style::new()), cell("⡇", cyan)]);
        assert_eq!(out[1].fg, Color::Cyan);
        assert_eq!(out[1].symbol(), " ");
        assert_eq!(out[2].fg, Color::Cyan);
    }

    #[test]
    fn blanks_that_show_their_style_are_sent_as_they_are() {
        let cyan = Style::new().fg(Color::Cyan);
        let bar = Style::new().bg(Color::Blue);
        let under = Style::new().add_modifier(Modifier::UNDERLINED);
        let out = drawn(&[cell("a", cyan), cell(" ", bar), cell(" ", under)]);
        assert_eq!(out[1].bg, Color::Blue, "a blank with its own background");
        assert_eq!(out[1].fg, Color::Reset);
        assert!(out[2].modifier.contains(Modifier::UNDERLINED));
        assert_eq!(
            out[2].fg,
            Color::Reset,
            "an underlined blank keeps its colour"
        );
        // A blank after reversed text would show the reversal; it is sent as it is.
        let rev = Style::new().add_modifier(Modifier::REVERSED);
        let out = drawn(&[cell("a", rev), cell(" ", Style::new())]);
        assert!(!out[1].modifier.contains(Modifier::REVERSED));
    }

    #[test]
    fn text_is_never_touched() {
        let cyan = Style::new().fg(Color::Cyan);
        let out = drawn(&[cell("a", cyan), cell("b", Style::new())]);
        assert_eq!(out[1].fg, Color::Reset);
    }

    /// A writer whose bytes can be read while a backend owns it.
    #[derive(Clone, Default)]
    struct Shared(std::rc::Rc<std::cell::RefCell<Vec<u8>>>);

    impl std::io::Write for Shared {
        fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
            self.0.borrow_mut().extend_from_slice(buf);
            Ok(buf.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }

    fn at(row: &[Cell]) -> impl Iterator<Item = (u16, u16, &Cell)> {
        (0u16..).zip(row).map(|(x, c)| (x, 0, c))
    }

    /// What a crossterm backend inside Frugal sends for the cells of `second` that differ
    /// from `first`, drawn before it; and what the bare backend sends for them.
    fn bytes_for_second(first: &[Cell], second: &[Cell]) -> (String, usize) {
        use ratatui::backend::CrosstermBackend;
        let (out, bare_out) = (Shared::default(), Shared::default());
        let mut f = Frugal {
            inner: CrosstermBackend::new(out.clone()),
            cells: Vec::new(),
            ops: Vec::new(),
            screen: Some(Screen::blank()),
        };
        let mut bare = CrosstermBackend::new(bare_out.clone());
        f.draw(at(first)).unwrap();
        out.0.borrow_mut().clear();
        let changed = || at(second).filter(|(x, _, c)| first[usize::from(*x)] != **c);
        f.draw(changed()).unwrap();
        bare.draw(changed()).unwrap();
        let sent = String::from_utf8(out.0.borrow().clone()).unwrap();
        let bare_len = bare_out.0.borrow().len();
        (sent, bare_len)
    }

    fn row(text: &'static str) -> Vec<Cell> {
        text.char_indices()
            .map(|(i, c)| cell(&text[i..i + c.len_utf8()], Style::new()))
            .collect()
    }

    #[test]
    fn a_short_gap_is_resent_instead_of_moved_over() {
        let (sent, bare) = bytes_for_second(&row("abcdef"), &row("xbcyef"));
        assert!(sent.contains("xbcy"), "the gap 'bc' is resent: {sent:?}");
        assert!(
            sent.len() < bare,
            "{} bytes, not fewer than {bare}",
            sent.len()
        );
        // A long gap is cheaper to move over.
        let (sent, _) = bytes_for_second(&row("abcdefghijkl"), &row("xbcdefghijky"));
        assert!(!sent.contains("bcdefghijk"), "{sent:?}");
    }

    #[test]
    fn a_row_that_ends_blank_is_erased_not_spelled_out() {
        let (sent, bare) =
            bytes_for_second(&row("a line of text here"), &row("a                  "));
        assert!(sent.ends_with("\x1b[K"), "{sent:?}");
        assert!(!sent.contains("    "), "{sent:?}");
        assert!(
            sent.len() < bare,
            "{} bytes, not fewer than {bare}",
            sent.len()
        );
        // A few blanks are cheaper sent as they are.
        let (sent, _) = bytes_for_second(&row("abcdef"), &row("abc   "));
        assert!(!sent.contains("\x1b[K"), "{sent:?}");
    }

    #[test]
    fn a_gap_in_another_colour_is_moved_over() {
        let red = Style::new().fg(Color::Red);
        let plain = Style::new();
        let first = [cell("a", plain), cell("b", red), cell("c", plain)];
        let second = [cell("x", plain), cell("b", red), cell("y", plain)];
        let (sent, _) = bytes_for_second(&first, &second);
        assert!(!sent.contains('b'), "{sent:?}");
    }

    #[test]
    fn no_gap_is_filled_over_half_a_wide_character() {
        let s = Style::new();
        let mut screen = Screen::blank();
        screen.set(3, 0, &cell(" ", s));
        screen.set(0, 0, &cell("コ", s));
        assert_eq!(screen.get(1, 0).map(Cell::symbol), Some(""));
        assert_eq!(screen.get(2, 0).map(Cell::symbol), Some(" "));
    }
}
