//! Every figure, in every regime of the audit, drawn the way the tutor draws it (describe,
//! then the screen's renderer into a ratatui Buffer) at the sizes a student meets: no
//! label may cover a curve or a line, or be covered by another label; the roots sit on
//! their axes when they are on them and in order on a stated scale; labels keep to their
//! side of an axis.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use resonance::figures::{self, At, Description, Item, Moment, Picture};
use resonance::lessons::Figure;
use resonance::model::{Analysis, Curves, Params};
use resonance::tui::Look;
use resonance::tui::theme::Theme;
use resonance::tui::view::figures::{draw, fits};

/// Every figure the tutor has, so a new one is scanned as soon as it exists.
fn all() -> Vec<Figure> {
    Figure::all().collect()
}

/// The inner areas of the figure's frame: 80×24, 80×24 with the figure enlarged (z),
/// 120×40.
const SIZES: [(u16, u16); 3] = [(52, 6), (52, 20), (92, 19)];

/// The regimes of the audit, each named.
fn regimes() -> Vec<(&'static str, Params)> {
    resonance::model::regimes::audit()
}

fn describe(fig: Figure, params: &Params) -> Description {
    let a = Analysis::new(params);
    let c = Curves::new(&a);
    figures::describe(fig, &a, &c, Moment::START)
}

fn items_mut(d: &mut Description) -> Option<&mut Vec<Item>> {
    match &mut d.picture {
        Picture::Plot(p) => Some(&mut p.items),
        Picture::Drawing(dr) => Some(&mut dr.items),
        Picture::Note(_) => None,
    }
}

/// The labels of a figure as the screen writes them, and whether each must be shown (a
/// label of a vertical guide may be left out: the key names the guides in order).
fn labels(d: &Description, ascii: bool) -> Vec<(String, bool)> {
    let mut d = d.clone();
    let Some(items) = items_mut(&mut d) else {
        return Vec::new();
    };
    items
        .iter()
        .filter_map(|i| match i {
            Item::Label {
                at, text, ascii: a, ..
            } => {
                let text = match (a, ascii) {
                    (Some(a), true) => (*a).to_string(),
                    (_, true) => resonance::text::to_ascii(&resonance::text::typeset(text)),
                    _ => resonance::text::typeset(text),
                };
                Some((text, !matches!(at, At::UnderTop { .. })))
            }
            _ => None,
        })
        .collect()
}

/// Whether the screen draws `d` in w × h (or says its numbers in words instead).
fn drawn(d: &Description, w: u16, h: u16, look: Look) -> bool {
    fits(d, Rect::new(0, 0, w, h), &Theme::new(look), false)
}

/// The figure drawn into a w × h buffer, as rows of cells.
fn render(d: &Description, w: u16, h: u16, look: Look) -> Vec<Vec<String>> {
    let area = Rect::new(0, 0, w, h);
    let mut buf = Buffer::empty(area);
    draw(d, area, &mut buf, &Theme::new(look), false);
    (0..h)
        .map(|y| (0..w).map(|x| buf[(x, y)].symbol().to_string()).collect())
        .collect()
}

/// What a label may cover: a blank, or a dot of a dotted guide.
fn coverable(s: &str) -> bool {
    matches!(s, " " | "•" | "·" | "." | ":")
}

/// Where each label is on screen (row, first column), checking that what the labels
/// changed is exactly the labels, written intact over nothing but blanks and guide dots.
fn audit(
    d: &Description,
    w: u16,
    h: u16,
    look: Look,
) -> Result<Vec<(String, usize, usize)>, String> {
    if !drawn(d, w, h, look) {
        // Said in words, not drawn: no label to place (see the test of the words).
        return Ok(Vec::new());
    }
    let with = render(d, w, h, look);
    let mut bare = d.clone();
    if let Some(items) = items_mut(&mut bare) {
        items.retain(|i| !matches!(i, Item::Label { .. }));
    }
    let without = render(&bare, w, h, look);
    let mut wanted = labels(d, look.ascii);
    // Longest first, so "ω" never claims the cells of "ω0".
    wanted.sort_by_key(|(t, _)| std::cmp::Reverse(t.chars().count()));
    let show = |rows: &Vec<Vec<String>>| {
        rows.iter()
            .map(|r| r.concat())
            .collect::<Vec<_>>()
            .join("\n")
    };
    let mut found = Vec::new();
    for (y, (row, under)) in with.iter().zip(&without).enumerate() {
        let changed: Vec<bool> = row.iter().zip(under).map(|(a, b)| a != b).collect();
        let mut explained = vec![false; row.len()];
        for (text, _) in &wanted {
            let chars: Vec<String> = text.chars().map(|c| c.to_string()).collect();
            let n = chars.len();
            if n == 0 || n > row.len() {
                continue;
            }
            for x in 0..=row.len() - n {
                let here = row[x..x + n] == chars[..];
                let new = (x..x + n).any(|i| changed[i] && !explained[i]);
                if here && new && (x..x + n).all(|i| !explained[i]) {
                    for i in x..x + n {
                        if !coverable(&under[i]) && changed[i] {
                            return Err(format!(
                                "label {text:?} at row {y} covers {:?}\n{}\n--- without labels:\n{}",
                                under[i],
                                show(&with),
                                show(&without)
                            ));
                        }
                        explained[i] = true;
                    }
                    found.push((text.clone(), y, x));
                }
            }
        }
        if let Some(x) = (0..row.len()).find(|&i| changed[i] && !explained[i]) {
            return Err(format!(
                "row {y} col {x}: {:?} is no whole label (overprinted?)\n{}\n--- without labels:\n{}",
                row[x],
                show(&with),
                show(&without)
            ));
        }
    }
    for (text, must) in labels(d, look.ascii) {
        if must && !found.iter().any(|(t, _, _)| *t == text) {
            return Err(format!("label {text:?} left out\n{}", show(&with)));
        }
    }
    Ok(found)
}

#[test]
fn no_label_overprints_a_curve_or_another_label_in_any_regime() {
    let mut failures = Vec::new();
    for (name, params) in regimes() {
        for fig in all() {
            let d = describe(fig, &params);
            for (w, h) in SIZES {
                for look in [
                    Look::default(),
                    Look {
                        ascii: true,
                        no_color: true,
                    },
                ] {
                    if let Err(e) = audit(&d, w, h, look) {
                        failures.push(format!(
                            "{fig:?}, {name}, {w}×{h}, ascii {}: {e}",
                            look.ascii
                        ));
                    }
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures; the first:\n{}\n\nall:\n{}",
        failures.len(),
        failures[0],
        failures
            .iter()
            .map(|f| f.lines().next().unwrap_or(""))
            .collect::<Vec<_>>()
            .join("\n")
    );
}

/// The column holding most guide dots (the imaginary axis) and the row holding most (the
/// real axis), in the roots plot drawn without its labels.
fn axes_of_roots(d: &Description, w: u16, h: u16) -> (usize, usize) {
    let mut bare = d.clone();
    if let Some(items) = items_mut(&mut bare) {
        items.retain(|i| !matches!(i, Item::Label { .. }));
    }
    let rows = render(&bare, w, h, Look::default());
    let dots = |s: &String| s == "•";
    let col = (0..usize::from(w))
        .max_by_key(|&x| rows.iter().filter(|r| dots(&r[x])).count())
        .unwrap();
    let row = (0..usize::from(h))
        .max_by_key(|&y| rows[y].iter().filter(|s| dots(s)).count())
        .unwrap();
    (col, row)
}

fn marks(found: &[(String, usize, usize)]) -> Vec<(usize, usize)> {
    let mut v: Vec<(usize, usize)> = found
        .iter()
        .filter(|(t, _, _)| t == "×")
        .map(|(_, y, x)| (*x, *y))
        .collect();
    v.sort();
    v
}

#[test]
fn roots_on_an_axis_are_drawn_on_it() {
    let w = Params::airplane_w();
    for (w_, h) in SIZES {
        // b = 0: ±3i, both on the imaginary axis.
        let d = describe(
            Figure::Roots,
            &Params {
                damping: 0.0,
                omega: 3.0,
                ..w
            },
        );
        if !drawn(&d, w_, h, Look::default()) {
            continue;
        }
        let found = audit(&d, w_, h, Look::default()).unwrap();
        let (axis_col, axis_row) = axes_of_roots(&d, w_, h);
        let m = marks(&found);
        assert_eq!(m.len(), 2, "{w_}×{h}: {found:?}");
        for (x, y) in &m {
            assert_eq!(
                *x, axis_col,
                "{w_}×{h}: a root on the imaginary axis drawn off it"
            );
            assert_ne!(*y, axis_row, "{w_}×{h}");
        }
        // k = 0: roots 0 and −2, the first at the origin.
        let d = describe(
            Figure::Roots,
            &Params {
                stiffness: 0.0,
                omega: 1.0,
                ..w
            },
        );
        let found = audit(&d, w_, h, Look::default()).unwrap();
        let (axis_col, axis_row) = axes_of_roots(&d, w_, h);
        let m = marks(&found);
        assert!(
            m.contains(&(axis_col, axis_row)),
            "{w_}×{h}: {m:?} {axis_col} {axis_row}"
        );
        assert!(
            m.iter().any(|&(x, y)| x < axis_col && y == axis_row),
            "{m:?}"
        );
    }
}

#[test]
fn real_roots_keep_their_order_and_spacing_on_the_stated_scale() {
    let w = Params::airplane_w();
    // (b, r1, r2, the tick the plot states its scale by)
    for (b, tick) in [(9000.0, 5.0), (20000.0, 20.0)] {
        let params = Params {
            damping: b,
            omega: 3.0,
            ..w
        };
        let a = Analysis::new(&params);
        let [r1, r2] = a.roots.shown;
        for (w_, h) in SIZES {
            let d = describe(Figure::Roots, &params);
            if !drawn(&d, w_, h, Look::default()) {
                continue;
            }
            let found = audit(&d, w_, h, Look::default()).unwrap();
            let (axis_col, axis_row) = axes_of_roots(&d, w_, h);
            let m = marks(&found);
            assert_eq!(m.len(), 2, "b = {b}, {w_}×{h}: {found:?}");
            // Both left of the imaginary axis (they decay), in distinct cells, on the real axis.
            assert!(
                m.iter().all(|&(x, y)| x < axis_col && y == axis_row),
                "{m:?}"
            );
            let (far, near) = (m[0].0, m[1].0);
            assert!(far < near, "b = {b}: {m:?}");
            // The tick under the axis states the scale: its distance from the axis and the
            // far root's agree with their values, to a cell.
            let label = format!("−{tick}");
            let (_, ty, tx) = found
                .iter()
                .find(|(t, _, _)| *t == label)
                .unwrap_or_else(|| panic!("no {label} tick, b = {b}: {found:?}"));
            assert!(*ty > axis_row, "the tick sits under the real axis");
            let per_unit = (axis_col - far) as f64 / -r2.re.min(r1.re);
            let tick_centre = *tx as f64 + (label.chars().count() - 1) as f64 / 2.0;
            let expected = axis_col as f64 - tick * per_unit;
            assert!(
                (tick_centre - expected).abs() <= 1.5,
                "b = {b}, {w_}×{h}: tick at {tick_centre}, expected {expected}"
            );
            let near_expected = axis_col as f64 + r1.re.max(r2.re) * per_unit;
            assert!(
                (near as f64 - near_expected).abs() <= 1.5,
                "b = {b}, {w_}×{h}: near root at {near}, expected {near_expected}"
            );
        }
    }
}

#[test]
fn labels_keep_to_their_side_of_the_real_axis() {
    let w = Params::airplane_w();
    for (w_, h) in SIZES {
        let d = describe(
            Figure::Roots,
            &Params {
                damping: 5400.0,
                omega: 3.0,
                ..w
            },
        );
        if !drawn(&d, w_, h, Look::default()) {
            continue;
        }
        let found = audit(&d, w_, h, Look::default()).unwrap();
        let (_, axis_row) = axes_of_roots(&d, w_, h);
        for name in ["Im", "Re", "r1 = r2"] {
            let (_, y, _) = found
                .iter()
                .find(|(t, _, _)| t == name)
                .unwrap_or_else(|| panic!("{name} missing: {found:?}"));
            assert!(
                *y < axis_row,
                "{w_}×{h}: {name} on row {y}, axis on {axis_row}"
            );
        }
        // The phase triangle stands on the real axis; its horizontal leg is named under it.
        for omega in [2.0, 2.99, 4.0, 20.0] {
            let d = describe(Figure::PhaseTriangle, &Params { omega, ..w });
            if !drawn(&d, w_, h, Look::default()) {
                continue;
            }
            let found = audit(&d, w_, h, Look::default()).unwrap();
            let leg = found
                .iter()
                .find(|(t, _, _)| t == "ω0²−ω²")
                .unwrap_or_else(|| panic!("{w_}×{h} ω = {omega}: {found:?}"));
            let top = found.iter().find(|(t, _, _)| t == "|p(iω)|").unwrap();
            assert!(leg.1 > top.1, "ω = {omega}: {found:?}");
        }
    }
}

/// The phase triangle stands on the real axis: its lowest line is drawn on the row of the
/// dotted axis, not on the row under it.
#[test]
fn the_phase_triangle_stands_on_the_real_axis() {
    let w = Params::airplane_w();
    for (cols, rows) in SIZES {
        for params in [
            w,
            Params { omega: 4.0, ..w },
            Params { omega: 2.99, ..w },
            Params {
                damping: 100.0,
                ..w
            },
        ] {
            let mut d = describe(Figure::PhaseTriangle, &params);
            if !drawn(&d, cols, rows, Look::default()) {
                continue;
            }
            if let Some(items) = items_mut(&mut d) {
                items.retain(|i| !matches!(i, Item::Label { .. }));
            }
            let screen = render(&d, cols, rows, Look::default());
            let braille = |s: &String| s.chars().any(|c| ('\u{2801}'..='\u{28ff}').contains(&c));
            let lowest = (0..screen.len())
                .rev()
                .find(|&y| screen[y].iter().any(braille))
                .unwrap();
            let (_, axis) = axes_of_roots(&d, cols, rows);
            assert_eq!(
                lowest,
                axis,
                "ω = {}, {cols}×{rows}:\n{}",
                params.omega,
                screen
                    .iter()
                    .map(|r| r.concat())
                    .collect::<Vec<_>>()
                    .join("\n")
            );
        }
    }
}

/// Every line of every figure's key that gives a value gives its unit, in every regime.
#[test]
fn every_caption_carries_units() {
    let units = ["s⁻¹", "s⁻²", " m", " s", " N", "°", " W", " J", " dB"];
    for (name, params) in regimes() {
        for fig in all() {
            for line in describe(fig, &params).caption {
                let chars: Vec<char> = line.chars().collect();
                let gives_value = chars
                    .windows(3)
                    .any(|w| w[0] == '=' && w[1] == ' ' && (w[2].is_ascii_digit() || w[2] == '−'));
                if gives_value {
                    assert!(
                        units.iter().any(|u| line.contains(u)),
                        "{fig:?}, {name}: {line:?} gives no unit"
                    );
                }
            }
        }
    }
}

/// Every plot's far end is read on screen as on the page, with its unit ("6 s⁻¹", not
/// only the axis name), at each size and in both alphabets.
#[test]
fn the_far_end_of_every_plot_is_labelled_with_its_unit() {
    for (name, params) in regimes() {
        for fig in all() {
            let d = describe(fig, &params);
            let Picture::Plot(plot) = &d.picture else {
                continue;
            };
            for (w, h) in SIZES {
                for ascii in [false, true] {
                    let look = Look {
                        ascii,
                        no_color: true,
                    };
                    if !drawn(&d, w, h, look) {
                        continue;
                    }
                    let rows: Vec<String> = render(&d, w, h, look)
                        .into_iter()
                        .map(|r| r.concat())
                        .collect();
                    let end = resonance::text::typeset(&plot.x.ends[1]);
                    let end = if ascii {
                        resonance::text::to_ascii(&end)
                    } else {
                        end
                    };
                    // The number at the right end of the axis row, its unit on that row
                    // (after the number, or in the axis name under the y labels).
                    let (number, unit) = end.split_once(' ').unwrap_or((&end, ""));
                    let labelled = |r: &String| {
                        let r = r.trim_end();
                        r.ends_with(&end) || (r.ends_with(number) && r.contains(unit))
                    };
                    assert!(
                        rows.iter().any(labelled),
                        "{fig:?}, {name}, {w}×{h}, ascii {ascii}: no {end:?}\n{}",
                        rows.join("\n")
                    );
                }
            }
        }
    }
}

/// Text with its whitespace runs folded to one space.
fn flat(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// At every size a student meets, every figure in every regime either is drawn with its
/// whole key under it (no line cut), or, where it cannot be drawn truthfully (beside the
/// text at 80×24), says all its key numbers in words and the key that draws it. Either
/// way nothing is cut. The wing's drawing reads at the small size; the plots need the
/// room z gives them; with z at 80×24 and at 120×40 every figure is drawn.
#[test]
fn a_figure_is_drawn_whole_or_said_in_words_with_the_key_that_draws_it() {
    for (name, params) in regimes() {
        for fig in all() {
            let d = describe(fig, &params);
            for (w, h) in SIZES {
                for look in [
                    Look::default(),
                    Look {
                        ascii: true,
                        no_color: true,
                    },
                ] {
                    let say = |s: &str| {
                        let s = resonance::text::typeset(s);
                        if look.ascii {
                            resonance::text::to_ascii(&s)
                        } else {
                            s
                        }
                    };
                    let shown = flat(
                        &render(&d, w, h, look)
                            .into_iter()
                            .map(|r| r.concat())
                            .collect::<Vec<_>>()
                            .join(" "),
                    );
                    let at = format!("{fig:?}, {name}, {w}×{h}, ascii {}", look.ascii);
                    let big = h >= 19;
                    if drawn(&d, w, h, look) {
                        for line in &d.caption {
                            assert!(
                                shown.contains(&flat(&say(line))),
                                "{at}: {line:?} cut:\n{shown}"
                            );
                        }
                    } else {
                        assert!(!big, "{at}: not drawn with the room z gives");
                        for line in &d.numbers {
                            assert!(
                                shown.contains(&flat(&say(line))),
                                "{at}: {line:?} cut:\n{shown}"
                            );
                        }
                        assert!(shown.contains("z draws it"), "{at}: {shown}");
                    }
                    if fig == Figure::Wing {
                        assert!(drawn(&d, w, h, look), "{at}: the wing reads small");
                    }
                }
            }
        }
    }
}
