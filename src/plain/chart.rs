//! A plot as text: curves, dotted guides and labelled markers, drawn in braille through
//! `textplots`, or in plain ASCII characters on a grid of our own.
//!
//! Both renderers lay the chart out the same way, so a line never runs past the width
//! asked for: the plot, then the y range's top and bottom labels at the right of its first
//! and last rows, then a row with the x range's ends, then one row per marker with a caret
//! under its x position.

use crate::text::width;

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mark {
    /// Consecutive points joined (braille line, or `*` in ASCII).
    Line,
    /// Isolated points (braille dots, or `o` in ASCII).
    Dots,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// (x, y) in the axes' own units.
    pub points: Vec<(f64, f64)>,
    pub mark: Mark,
}

/// Everything one plot shows, in the axes' own units.
#[derive(Debug, Clone, PartialEq)]
pub struct Chart {
    /// x range shown (left, right).
    pub x: [f64; 2],
    /// y range shown (bottom, top).
    pub y: [f64; 2],
    pub series: Vec<Series>,
    /// x positions of dotted vertical guides.
    pub guides_v: Vec<f64>,
    /// y positions of dotted horizontal guides.
    pub guides_h: Vec<f64>,
    /// A caret under the x axis at each position, with its label.
    pub markers: Vec<(f64, String)>,
    /// Labels of the x range's ends (left, right).
    pub x_labels: [String; 2],
    /// Labels of the y range's ends (bottom, top).
    pub y_labels: [String; 2],
}

/// Narrowest plot area, in columns (textplots needs 32 braille dots, 16 columns, across).
pub const MIN_PLOT_COLUMNS: usize = 17;
/// Fewest rows a plot area may have.
pub const MIN_ROWS: usize = 3;

impl Chart {
    fn label_width(&self) -> usize {
        self.y_labels.iter().map(|l| width(l)).max().unwrap_or(0)
    }

    /// The columns the plot area gets in a chart `total` columns wide, if it is enough.
    fn plot_columns(&self, total: usize) -> Option<usize> {
        // Plot columns, a space, the widest y label.
        let cols = total.checked_sub(1 + self.label_width())?;
        let ends = width(&self.x_labels[0]) + width(&self.x_labels[1]) + 1;
        (cols >= MIN_PLOT_COLUMNS && cols >= ends).then_some(cols)
    }

    /// The narrowest `total` width at which the chart can be drawn.
    pub fn min_width(&self) -> usize {
        let ends = width(&self.x_labels[0]) + width(&self.x_labels[1]) + 1;
        1 + self.label_width() + MIN_PLOT_COLUMNS.max(ends)
    }

    /// The chart as lines at most `total` columns wide with a plot area `rows` high, or
    /// None when `total` is too narrow for it.
    pub fn render(&self, total: usize, rows: usize, ascii: bool) -> Option<Vec<String>> {
        let cols = self.plot_columns(total)?;
        let rows = rows.max(MIN_ROWS);
        let plot = if ascii {
            self.ascii_rows(cols, rows)
        } else {
            self.braille_rows(cols, rows)
        };
        // The column a normalized x lands in, as each renderer places it.
        let col_of = |nx: f64| -> usize {
            let c = if ascii {
                (nx * (cols - 1) as f64).round()
            } else {
                (nx * (2 * (cols - 1)) as f64).round() / 2.0
            };
            c.clamp(0.0, (cols - 1) as f64) as usize
        };
        let mut lines = Vec::with_capacity(rows + 2 + self.markers.len());
        let last = plot.len().saturating_sub(1);
        for (i, row) in plot.into_iter().enumerate() {
            let line = if i == 0 {
                format!("{row} {}", self.y_labels[1])
            } else if i == last {
                format!("{row} {}", self.y_labels[0])
            } else {
                row
            };
            lines.push(line.trim_end().to_string());
        }
        // The x range's ends, the right one ending under the plot's last column.
        let [lo, hi] = &self.x_labels;
        let gap = cols.saturating_sub(width(lo) + width(hi));
        lines.push(format!("{lo}{}{hi}", " ".repeat(gap)));
        for (x, label) in &self.markers {
            let col = col_of(self.norm_x(*x));
            let label_w = width(label);
            let caret = " ".repeat(col);
            if col + 2 + label_w <= total {
                lines.push(format!("{caret}^ {label}"));
            } else if label_w < col {
                // The label, a space, and the caret in the marker's own column.
                let start = col - label_w - 1;
                lines.push(format!("{}{label} ^", " ".repeat(start)));
            } else {
                // Neither side has room: the caret alone, the label wrapped under it.
                lines.push(format!("{caret}^"));
                lines.extend(crate::text::wrap(label, total));
            }
        }
        Some(lines)
    }

    fn norm_x(&self, x: f64) -> f64 {
        norm(x, self.x)
    }

    fn norm_y(&self, y: f64) -> f64 {
        norm(y, self.y)
    }

    /// Rows of braille from textplots, each `cols` wide (blank dots as spaces).
    fn braille_rows(&self, cols: usize, rows: usize) -> Vec<String> {
        use textplots::{LabelBuilder, LabelFormat, Plot, Shape};
        // textplots draws (w/2 + 1) columns and (h/4 + 1) rows for a w × h dot canvas.
        let w = u32::try_from(2 * (cols - 1)).unwrap_or(u32::MAX);
        let h = u32::try_from(4 * (rows - 1)).unwrap_or(u32::MAX);
        // Everything is handed over normalized to [0, 1], so f32 loses nothing visible
        // whatever the size of the numbers.
        let to_f32 = |pts: &[(f64, f64)]| -> Vec<(f32, f32)> {
            pts.iter()
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                .map(|&(x, y)| (self.norm_x(x) as f32, self.norm_y(y) as f32))
                .collect()
        };
        let mut data: Vec<(Mark, Vec<(f32, f32)>)> = Vec::new();
        // Guides first, dotted every other dot.
        let step_v = 2.0 / f64::from(h.max(1));
        let step_h = 2.0 / f64::from(w.max(1));
        for &gx in &self.guides_v {
            let x = self.norm_x(gx) as f32;
            let pts = (0..)
                .map(|i| f64::from(i) * step_v)
                .take_while(|y| *y <= 1.0)
                .map(|y| (x, y as f32))
                .collect();
            data.push((Mark::Dots, pts));
        }
        for &gy in &self.guides_h {
            let y = self.norm_y(gy) as f32;
            let pts = (0..)
                .map(|i| f64::from(i) * step_h)
                .take_while(|x| *x <= 1.0)
                .map(|x| (x as f32, y))
                .collect();
            data.push((Mark::Dots, pts));
        }
        for s in &self.series {
            data.push((s.mark, to_f32(&s.points)));
        }
        let shapes: Vec<Shape> = data
            .iter()
            .map(|(mark, pts)| match mark {
                Mark::Line => Shape::Lines(pts),
                Mark::Dots => Shape::Points(pts),
            })
            .collect();
        // Labels are written by `render`; textplots' own are blanked and trimmed away.
        let mut chart = textplots::Chart::new_with_y_range(w, h, 0.0, 1.0, 0.0, 1.0);
        let chart = chart
            .x_label_format(LabelFormat::None)
            .y_label_format(LabelFormat::None);
        let chart = shapes.iter().fold(chart, |c, s| c.lineplot(s));
        chart.axis();
        chart.figures();
        let text = chart.to_string();
        // textplots pads with the blank braille pattern; plain text reads better with
        // spaces (and the lines are trimmed once labelled).
        // Only the dots: textplots' (blank) labels after them are dropped.
        text.lines()
            .take(rows)
            .map(|l| {
                l.chars()
                    .take(cols)
                    .map(|c| if c == '\u{2800}' { ' ' } else { c })
                    .collect()
            })
            .collect()
    }

    /// Rows of ASCII characters, each `cols` wide.
    fn ascii_rows(&self, cols: usize, rows: usize) -> Vec<String> {
        let mut grid = vec![vec![' '; cols]; rows];
        let cell = |nx: f64, ny: f64| -> (usize, usize) {
            let c = (nx * (cols - 1) as f64)
                .round()
                .clamp(0.0, (cols - 1) as f64) as usize;
            let r = ((1.0 - ny) * (rows - 1) as f64)
                .round()
                .clamp(0.0, (rows - 1) as f64) as usize;
            (c, r)
        };
        // Axes: the left edge and the bottom, as textplots draws them.
        for row in grid.iter_mut() {
            row[0] = '|';
        }
        for c in grid[rows - 1].iter_mut() {
            *c = '-';
        }
        grid[rows - 1][0] = '+';
        for &gx in &self.guides_v {
            let (c, _) = cell(self.norm_x(gx), 0.0);
            for (r, row) in grid.iter_mut().enumerate() {
                if r % 2 == 0 && row[c] == ' ' {
                    row[c] = ':';
                }
            }
        }
        for &gy in &self.guides_h {
            let (_, r) = cell(0.0, self.norm_y(gy));
            for (c, ch) in grid[r].iter_mut().enumerate() {
                if c % 2 == 1 && *ch == ' ' {
                    *ch = '-';
                }
            }
        }
        let mut order: Vec<&Series> = self.series.iter().collect();
        // Lines last, so the main curve stays on top.
        order.sort_by_key(|s| s.mark == Mark::Line);
        for s in order {
            let cells: Vec<(usize, usize)> = s
                .points
                .iter()
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                .map(|&(x, y)| cell(self.norm_x(x), self.norm_y(y)))
                .collect();
            match s.mark {
                Mark::Dots => {
                    for (c, r) in cells {
                        grid[r][c] = 'o';
                    }
                }
                Mark::Line => {
                    for pair in cells.windows(2) {
                        let ((c0, r0), (c1, r1)) = (pair[0], pair[1]);
                        let steps = c0.abs_diff(c1).max(r0.abs_diff(r1)).max(1);
                        for i in 0..=steps {
                            let f = i as f64 / steps as f64;
                            let c = (c0 as f64 + (c1 as f64 - c0 as f64) * f).round() as usize;
                            let r = (r0 as f64 + (r1 as f64 - r0 as f64) * f).round() as usize;
                            grid[r.min(rows - 1)][c.min(cols - 1)] = '*';
                        }
                    }
                    if let [(c, r)] = cells[..] {
                        grid[r][c] = '*';
                    }
                }
            }
        }
        grid.into_iter()
            .map(|row| row.into_iter().collect::<String>())
            .collect()
    }
}

/// x in `range` as a fraction of it, clamped to [0, 1].
fn norm(v: f64, range: [f64; 2]) -> f64 {
    let span = range[1] - range[0];
    if !(span.is_finite() && span > 0.0) {
        return 0.0;
    }
    ((v - range[0]) / span).clamp(0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn diagonal() -> Chart {
        Chart {
            x: [0.0, 10.0],
            y: [0.0, 5.0],
            series: vec![Series {
                points: vec![(0.0, 0.0), (10.0, 5.0)],
                mark: Mark::Line,
            }],
            guides_v: vec![5.0],
            guides_h: Vec::new(),
            markers: vec![(5.0, "middle".to_string())],
            x_labels: ["0 s".to_string(), "10 s".to_string()],
            y_labels: ["0 m".to_string(), "5 m".to_string()],
        }
    }

    #[test]
    fn fills_the_width_exactly_and_never_more() {
        for ascii in [false, true] {
            for total in [30, 41, 80, 133] {
                let lines = diagonal().render(total, 9, ascii).unwrap();
                assert!(
                    lines.iter().all(|l| width(l) <= total),
                    "{ascii} {total}: {lines:#?}"
                );
                // The labelled top row reaches the last column.
                assert_eq!(width(&lines[0]), total, "{ascii} {total}: {:?}", lines[0]);
                assert!(lines[0].ends_with(" 5 m") && lines[8].ends_with(" 0 m"));
                assert!(lines[9].starts_with("0 s") && lines[9].ends_with("10 s"));
            }
        }
    }

    #[test]
    fn ascii_draws_the_line_corner_to_corner() {
        let lines = diagonal().render(40, 9, true).unwrap();
        // 40 columns less " 5 m": 36 plot columns; bottom left to top right.
        assert_eq!(lines[0].chars().nth(35), Some('*'), "{lines:#?}");
        assert_eq!(lines[8].chars().next(), Some('*'), "{lines:#?}");
        assert!(lines.iter().all(|l| l.is_ascii()));
        // The guide at x = 5 and the caret under it share a column.
        let caret = lines[10].find('^').unwrap();
        assert_eq!(lines[2].chars().nth(caret), Some(':'), "{lines:#?}");
        assert_eq!(&lines[10][caret..], "^ middle");
    }

    #[test]
    fn braille_rows_are_braille() {
        let lines = diagonal().render(40, 9, false).unwrap();
        for l in &lines[..9] {
            assert!(
                l.chars().any(|c| ('\u{2801}'..='\u{28ff}').contains(&c)),
                "{l}"
            );
        }
    }

    #[test]
    fn too_narrow_is_refused_and_says_how_wide() {
        let c = diagonal();
        let min = c.min_width();
        assert!(c.render(min - 1, 9, false).is_none());
        assert!(c.render(min, 9, false).is_some());
        assert!(c.render(min, 9, true).is_some());
    }

    #[test]
    fn a_marker_with_no_room_either_side_goes_under_its_caret() {
        let mut c = diagonal();
        c.markers = vec![(
            5.0,
            "a label far too long to sit beside the caret".to_string(),
        )];
        let lines = c.render(30, 5, true).unwrap();
        let caret_line = &lines[6];
        assert_eq!(caret_line.trim(), "^");
        assert!(lines[7..].join(" ").contains("far too long"));
        assert!(lines.iter().all(|l| width(l) <= 30));
    }
}
