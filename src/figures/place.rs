//! Labels placed on a grid of character cells so that none overprints another label or
//! a mark of the figure: the renderer says which cells its marks took, each label offers
//! the positions it may take in order of preference, and [`place`] gives each the first
//! that is free. A figure's builder says where a label wants to be (an [`super::At`]);
//! the candidates for each kind of `At` are made here, so every figure, old or new, is
//! placed by the same rules.
//!
//! Cells are counted from the top-left corner of the plot area: `col` to the right, `row`
//! down.

/// What holds a cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Taken {
    Free,
    /// A guide's dot: a label may cover it (a label of a vertical line never does).
    Soft,
    /// A curve, a line of a drawing, a point: never covered.
    Hard,
    /// A label already placed: never covered, and not touched on its row.
    Label,
}

/// Which cells of a `width` × `height` area are taken.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Grid {
    pub width: u16,
    pub height: u16,
    cells: Vec<Taken>,
}

impl Grid {
    pub fn new(width: u16, height: u16) -> Grid {
        Grid {
            width,
            height,
            cells: vec![Taken::Free; usize::from(width) * usize::from(height)],
        }
    }

    fn index(&self, col: i32, row: i32) -> Option<usize> {
        let (w, h) = (i32::from(self.width), i32::from(self.height));
        ((0..w).contains(&col) && (0..h).contains(&row))
            .then(|| usize::try_from(row * w + col).unwrap_or(0))
    }

    /// What holds the cell; outside the grid counts as taken by a mark.
    pub fn get(&self, col: i32, row: i32) -> Taken {
        self.index(col, row).map_or(Taken::Hard, |i| self.cells[i])
    }

    /// Marks the cell as held by `what`, unless something stronger holds it already.
    pub fn take(&mut self, col: i32, row: i32, what: Taken) {
        if let Some(i) = self.index(col, row) {
            self.cells[i] = self.cells[i].max(what);
        }
    }

    /// Whether `width` cells from (col, row) can take a label: inside the grid, over no
    /// mark and no label (guide dots may be covered), and not touching a label on its row.
    fn fits(&self, col: i32, row: i32, width: i32) -> bool {
        width > 0
            && (col..col + width).all(|c| matches!(self.get(c, row), Taken::Free | Taken::Soft))
            // One blank column between two labels, so "ωd" and "ω0" never read as "ωdω0".
            && [col - 1, col + width]
                .iter()
                .all(|&c| self.index(c, row).is_none() || self.get(c, row) != Taken::Label)
    }

    /// Whether `width` cells from (col, row) are free and the cells either side are free
    /// or on the column `own`.
    fn tidy(&self, col: i32, row: i32, width: i32, own: i32) -> bool {
        (col..col + width).all(|c| self.get(c, row) == Taken::Free)
            && [col - 1, col + width].iter().all(|&c| {
                c == own || self.index(c, row).is_none() || self.get(c, row) == Taken::Free
            })
    }
}

/// One label to place: its width in cells and where it may go, best first (the cell of
/// its first character).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Want {
    pub width: u16,
    pub candidates: Vec<(i32, i32)>,
    /// Fixed: it goes on its first candidate whatever is there (a root's ×, which must sit
    /// exactly on its point); it still reserves its cells.
    pub fixed: bool,
    /// A label of the vertical line at this column: it goes only where it covers nothing
    /// and touches no mark but its own line (else it would seem to name a neighbour), or
    /// nowhere.
    pub line: Option<i32>,
}

/// Each label's cell, in order (earlier labels have the first choice), or None for one
/// with no free candidate: left out rather than written over a mark or another label
/// (the figure's key names every marked value, so nothing is lost but the pointer).
/// A label may cover a guide's dots (a label of a vertical line only its own, see
/// [`Want::line`]).
pub fn place(grid: &mut Grid, wants: &[Want]) -> Vec<Option<(u16, u16)>> {
    let mut out = vec![None; wants.len()];
    // Fixed marks first: they are where their points are, and the rest avoid them.
    let order = wants
        .iter()
        .enumerate()
        .filter(|(_, w)| w.fixed)
        .chain(wants.iter().enumerate().filter(|(_, w)| !w.fixed));
    for (i, want) in order {
        let width = i32::from(want.width);
        let chosen = if want.fixed {
            want.candidates.first().copied().filter(|&(c, r)| {
                (0..=i32::from(grid.width) - width).contains(&c) && grid.index(c, r).is_some()
            })
        } else {
            want.candidates
                .iter()
                .copied()
                .find(|&(c, r)| match want.line {
                    Some(own) => grid.tidy(c, r, width, own),
                    None => grid.fits(c, r, width),
                })
        };
        if let Some((c, r)) = chosen {
            for x in c..c + width {
                grid.take(x, r, Taken::Label);
            }
            out[i] = Some((u16::try_from(c).unwrap_or(0), u16::try_from(r).unwrap_or(0)));
        }
    }
    out
}

/// Candidates beside a point's cell (col, row) on the side (right, up) (each −1, 0 or 1:
/// 1 is right of or above the point, 0 centred on it or on its row), nearest first, then
/// further out on the same side, never across the point: a label that must stay on its
/// side of an axis or of a line stays there.
pub fn beside(col: i32, row: i32, width: u16, right: i8, up: i8) -> Vec<(i32, i32)> {
    let w = i32::from(width);
    // The first column of a label whose near edge is `d` cells from the point.
    let x_at = |d: i32| match right.signum() {
        1 => col + d,
        -1 => col - d - w + 1,
        _ => col - (w - 1) / 2,
    };
    let y_at = |d: i32| match up.signum() {
        1 => row - d,
        -1 => row + d,
        _ => row,
    };
    let mut out = Vec::new();
    match (right.signum(), up.signum()) {
        (0, 0) => return around(col, row),
        // Above or below: each row out, slid along it.
        (0, _) => {
            for d in 1..=4 {
                for shift in [0, 1, -1, 2, -2, 3, -3, 4, -4, 5, -5] {
                    out.push((x_at(0) + shift, y_at(d)));
                }
            }
        }
        // Left or right: out along the point's row, then along the rows by it.
        (_, 0) => {
            for shift in [0, -1, 1] {
                let reach = if shift == 0 { 12 } else { 6 };
                for d in 1..=reach {
                    out.push((x_at(d), row + shift));
                }
            }
        }
        // A corner: nearest first.
        _ => {
            for reach in 2..=16 {
                for dx in 1..reach {
                    let dy = reach - dx;
                    if dy <= 3 {
                        out.push((x_at(dx), y_at(dy)));
                    }
                }
            }
        }
    }
    out
}

/// Candidates for a label beside a vertical line at column `col`, starting at `row` and
/// going down the line, then up: on each row just right of the line, then just left,
/// then across it (covering one of its dots).
pub fn along_column(col: i32, row: i32, height: u16, width: u16) -> Vec<(i32, i32)> {
    let w = i32::from(width);
    let rows = (row..i32::from(height)).chain((0..row).rev());
    let mut out = Vec::new();
    for r in rows.clone() {
        out.push((col + 1, r));
        out.push((col - w, r));
    }
    for r in rows {
        out.push((col - (w - 1) / 2, r));
    }
    out
}

/// Candidates around a cell: the cell itself, then the cells around it at growing
/// distance (same row first, then the rows above and below).
pub fn around(col: i32, row: i32) -> Vec<(i32, i32)> {
    let mut out = vec![(col, row)];
    for reach in 1..=3 {
        for dy in [0, -1, 1, -2, 2] {
            for dx in [reach, -reach] {
                out.push((col + dx, row + dy));
            }
        }
        for dy in [-reach, reach] {
            out.push((col, row + dy));
        }
    }
    let mut seen = Vec::new();
    out.retain(|p| {
        let new = !seen.contains(p);
        seen.push(*p);
        new
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_skip_marks_and_each_other() {
        let mut g = Grid::new(10, 3);
        for c in 0..10 {
            g.take(c, 0, Taken::Hard);
        }
        let wants = vec![
            Want {
                width: 2,
                candidates: along_column(4, 0, 3, 2),
                fixed: false,
                line: None,
            },
            Want {
                width: 2,
                candidates: along_column(5, 0, 3, 2),
                fixed: false,
                line: None,
            },
        ];
        let at = place(&mut g, &wants);
        // Row 0 is the curve's: the first goes right of its line on row 1; the second
        // cannot touch it there, so it goes to the row below.
        assert_eq!(at, vec![Some((5, 1)), Some((6, 2))]);
    }

    #[test]
    fn a_label_with_no_room_is_left_out() {
        let mut g = Grid::new(4, 1);
        g.take(1, 0, Taken::Hard);
        let want = Want {
            width: 3,
            candidates: around(0, 0),
            fixed: false,
            line: None,
        };
        assert_eq!(place(&mut g, &[want]), vec![None]);
    }

    #[test]
    fn beside_keeps_to_its_side() {
        for (right, up) in [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (-1, -1)] {
            for (c, r) in beside(10, 10, 3, right, up) {
                match right {
                    1 => assert!(c > 10, "{right} {up}: {c}"),
                    -1 => assert!(c + 2 < 10, "{right} {up}: {c}"),
                    _ => {}
                }
                match up {
                    1 => assert!(r < 10, "{right} {up}: {r}"),
                    -1 => assert!(r > 10, "{right} {up}: {r}"),
                    _ => {}
                }
            }
        }
    }
}
