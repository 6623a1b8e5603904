//! Cells to terminal bytes, as short as the terminal allows: one cursor move where the
//! next cell is not the one after the last, and one SGR sequence that changes only what
//! differs (`ESC[36m` for cyan, not `ESC[38;5;6;49m` with the background restated).

use super::Op;
use ratatui::buffer::Cell;
use ratatui::style::{Color, Modifier};
use std::io::{self, Write};

/// Writes `ops` to `out`, starting from and returning to the default style, as
/// ratatui's crossterm backend does.
pub fn write_ops<W: Write>(out: &mut W, ops: &[Op]) -> io::Result<()> {
    let mut style = Style::default();
    let mut last: Option<(u16, u16)> = None;
    let mut params = Params::default();
    let moved = |last: Option<(u16, u16)>, x: u16, y: u16| !matches!(last, Some((lx, ly)) if ly == y && lx.checked_add(1) == Some(x));
    for op in ops {
        let (x, y, cell) = match op {
            Op::Cell(x, y, cell) => (x, y, cell),
            Op::EraseToEnd(x, y) => {
                if moved(last, *x, *y) {
                    write!(out, "\x1b[{};{}H", u32::from(*y) + 1, u32::from(*x) + 1)?;
                }
                // The erase fills with the current background: make it the default.
                if style != Style::default() {
                    out.write_all(b"\x1b[0m")?;
                    style = Style::default();
                }
                out.write_all(b"\x1b[K")?;
                last = None;
                continue;
            }
        };
        if moved(last, *x, *y) {
            write!(out, "\x1b[{};{}H", u32::from(*y) + 1, u32::from(*x) + 1)?;
        }
        last = Some((*x, *y));
        let next = Style::of(cell);
        params.text.clear();
        style.changes_to(&next, &mut params);
        if !params.text.is_empty() {
            write!(out, "\x1b[{}m", params.text)?;
        }
        style = next;
        out.write_all(cell.symbol().as_bytes())?;
    }
    if style != Style::default() {
        out.write_all(b"\x1b[0m")?;
    }
    Ok(())
}

/// Bytes of the SGR sequence that [`write_ops`] sends between a cell styled like
/// `from` and one styled like `to` (0 when the style does not change).
pub fn change_len(from: &Cell, to: &Cell) -> usize {
    let mut count = Count::default();
    Style::of(from).changes_to(&Style::of(to), &mut count);
    // ESC [ … m around the parameters.
    if count.0 == 0 { 0 } else { count.0 + 3 }
}

/// Somewhere to put SGR parameters, separated by ';'.
trait Out {
    fn param(&mut self, p: std::fmt::Arguments);
}

/// The parameters as text.
#[derive(Default)]
struct Params {
    text: String,
}

impl Out for Params {
    fn param(&mut self, p: std::fmt::Arguments) {
        use std::fmt::Write as _;
        if !self.text.is_empty() {
            self.text.push(';');
        }
        // Writing to a String cannot fail.
        let _ = self.text.write_fmt(p);
    }
}

/// Only their length, without building them.
#[derive(Default)]
struct Count(usize);

impl Out for Count {
    fn param(&mut self, p: std::fmt::Arguments) {
        struct Len(usize);
        impl std::fmt::Write for Len {
            fn write_str(&mut self, s: &str) -> std::fmt::Result {
                self.0 += s.len();
                Ok(())
            }
        }
        let mut len = Len(0);
        let _ = std::fmt::Write::write_fmt(&mut len, p);
        self.0 += len.0 + usize::from(self.0 > 0);
    }
}

#[derive(Clone, Copy, PartialEq, Eq, Default)]
struct Style {
    fg: Option<Color>,
    bg: Option<Color>,
    underline: Option<Color>,
    modifier: Modifier,
}

impl Style {
    fn of(cell: &Cell) -> Style {
        let some = |c: Color| (c != Color::Reset).then_some(c);
        Style {
            fg: some(cell.fg),
            bg: some(cell.bg),
            underline: some(cell.underline_color),
            modifier: cell.modifier,
        }
    }

    /// The SGR parameters that turn this style into `next`.
    fn changes_to(&self, next: &Style, params: &mut impl Out) {
        let (from, to) = (self.modifier, next.modifier);
        // Attributes that go off. Bold and dim share one "off" (22), so one that stays
        // is turned on again below.
        let mut on = to - from;
        let off = from - to;
        if off.intersects(Modifier::BOLD | Modifier::DIM) {
            params.param(format_args!("22"));
            on |= to & (Modifier::BOLD | Modifier::DIM);
        }
        for (m, code) in [
            (Modifier::ITALIC, "23"),
            (Modifier::UNDERLINED, "24"),
            (Modifier::SLOW_BLINK | Modifier::RAPID_BLINK, "25"),
            (Modifier::REVERSED, "27"),
            (Modifier::HIDDEN, "28"),
            (Modifier::CROSSED_OUT, "29"),
        ] {
            if off.intersects(m) {
                params.param(format_args!("{code}"));
                if m.contains(Modifier::SLOW_BLINK | Modifier::RAPID_BLINK) {
                    on |= to & m;
                }
            }
        }
        for (m, code) in [
            (Modifier::BOLD, "1"),
            (Modifier::DIM, "2"),
            (Modifier::ITALIC, "3"),
            (Modifier::UNDERLINED, "4"),
            (Modifier::SLOW_BLINK, "5"),
            (Modifier::RAPID_BLINK, "6"),
            (Modifier::REVERSED, "7"),
            (Modifier::HIDDEN, "8"),
            (Modifier::CROSSED_OUT, "9"),
        ] {
            if on.contains(m) {
                params.param(format_args!("{code}"));
            }
        }
        if next.fg != self.fg {
            colour(next.fg, Layer::Fore, params);
        }
        if next.bg != self.bg {
            colour(next.bg, Layer::Back, params);
        }
        if next.underline != self.underline {
            colour(next.underline, Layer::Under, params);
        }
    }
}

#[derive(Clone, Copy)]
enum Layer {
    Fore,
    Back,
    Under,
}

/// The SGR parameter for a colour: the short 16-colour codes where there is one (the
/// same colours as 256-colour indices 0–15), else indexed or true colour.
fn colour(c: Option<Color>, layer: Layer, out: &mut impl Out) {
    let (reset, base, bright, extended) = match layer {
        Layer::Fore => (39, 30, 90, 38),
        Layer::Back => (49, 40, 100, 48),
        Layer::Under => (59, 0, 0, 58),
    };
    let i = match c {
        None | Some(Color::Reset) => return out.param(format_args!("{reset}")),
        Some(Color::Rgb(r, g, b)) => return out.param(format_args!("{extended};2;{r};{g};{b}")),
        Some(Color::Indexed(i)) => return out.param(format_args!("{extended};5;{i}")),
        Some(Color::Black) => 0,
        Some(Color::Red) => 1,
        Some(Color::Green) => 2,
        Some(Color::Yellow) => 3,
        Some(Color::Blue) => 4,
        Some(Color::Magenta) => 5,
        Some(Color::Cyan) => 6,
        Some(Color::Gray) => 7,
        Some(Color::DarkGray) => 8,
        Some(Color::LightRed) => 9,
        Some(Color::LightGreen) => 10,
        Some(Color::LightYellow) => 11,
        Some(Color::LightBlue) => 12,
        Some(Color::LightMagenta) => 13,
        Some(Color::LightCyan) => 14,
        Some(Color::White) => 15,
    };
    match layer {
        // Underline colours have no short codes.
        Layer::Under => out.param(format_args!("{extended};5;{i}")),
        _ if i < 8 => out.param(format_args!("{}", base + i)),
        _ => out.param(format_args!("{}", bright + i - 8)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ratatui::style::Style as S;

    fn cell(symbol: &'static str, style: S) -> Cell {
        let mut c = Cell::new(symbol);
        c.set_style(style);
        c
    }

    fn written(cells: &[(u16, u16, Cell)]) -> String {
        let ops: Vec<Op> = cells
            .iter()
            .map(|(x, y, c)| Op::Cell(*x, *y, c.clone()))
            .collect();
        let mut out = Vec::new();
        write_ops(&mut out, &ops).unwrap();
        String::from_utf8(out).unwrap()
    }

    #[test]
    fn short_codes_and_one_move_per_jump() {
        let cyan = S::new().fg(Color::Cyan);
        let text = written(&[
            (0, 0, cell("a", cyan)),
            (1, 0, cell("b", cyan)),
            (5, 2, cell("c", S::new())),
        ]);
        assert_eq!(text, "\x1b[1;1H\x1b[36mab\x1b[3;6H\x1b[39mc");
        let text = written(&[(
            0,
            0,
            cell("x", S::new().fg(Color::DarkGray).bg(Color::Blue)),
        )]);
        assert_eq!(text, "\x1b[1;1H\x1b[90;44mx\x1b[0m");
        let text = written(&[(0, 0, cell("x", S::new().fg(Color::Indexed(200))))]);
        assert_eq!(text, "\x1b[1;1H\x1b[38;5;200mx\x1b[0m");
    }

    #[test]
    fn bold_off_keeps_dim_on() {
        let both = S::new().add_modifier(Modifier::BOLD | Modifier::DIM);
        let dim = S::new().add_modifier(Modifier::DIM);
        let text = written(&[(0, 0, cell("a", both)), (1, 0, cell("b", dim))]);
        assert_eq!(text, "\x1b[1;1H\x1b[1;2ma\x1b[22;2mb\x1b[0m");
    }

    /// The cost model Frugal uses is the length of what is really written.
    #[test]
    fn change_len_is_what_is_written() {
        let styles = [
            S::new(),
            S::new().fg(Color::Cyan),
            S::new().fg(Color::LightCyan).bg(Color::Black),
            S::new().add_modifier(Modifier::BOLD | Modifier::REVERSED),
            S::new()
                .fg(Color::Rgb(1, 20, 255))
                .add_modifier(Modifier::DIM),
            S::new()
                .underline_color(Color::Red)
                .add_modifier(Modifier::UNDERLINED),
        ];
        for a in styles {
            for b in styles {
                let (ca, cb) = (cell("a", a), cell("b", b));
                let text = written(&[(0, 0, ca.clone()), (1, 0, cb.clone())]);
                let start = text.find('a').unwrap() + 1;
                let end = text[start..].find('b').unwrap() + start;
                assert_eq!(change_len(&ca, &cb), end - start, "{a:?} → {b:?}: {text:?}");
            }
        }
    }
}
