//! The live figures. Each reads the `Analysis` and the sampled `Curves`; none computes
//! physics of its own.

use super::{block, say};
use crate::format::{degrees, num};
use crate::lessons::Figure;
use crate::tui::state::App;
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Color;
use ratatui::text::{Line as TextLine, Span};
use ratatui::widgets::canvas::{Canvas, Circle, Context, Line, Points};
use ratatui::widgets::{Paragraph, Widget};

pub fn render(app: &App, fig: Figure, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let count = app.current_lesson().map_or(0, |l| l.figures.len());
    let title = if count > 1 {
        format!(
            " {} ({}/{}, f: next) ",
            fig.title(),
            app.figure % count + 1,
            count
        )
    } else {
        format!(" {} ", fig.title())
    };
    let b = block(say(theme, &title), theme);
    let inner = b.inner(area);
    b.render(area, buf);
    if inner.width < 10 || inner.height < 4 {
        return;
    }
    match fig {
        Figure::Displacement => displacement(app, inner, buf, theme),
        Figure::Amplitude => amplitude(app, inner, buf, theme),
        Figure::Phase => phase(app, inner, buf, theme),
        Figure::PhaseTriangle => triangle(app, inner, buf, theme),
        Figure::Roots => roots(app, inner, buf, theme),
        Figure::Wing => wing(app, inner, buf, theme),
    }
}

/// Key lines under a figure, wrapped so no value is cut off (at most a third of the
/// figure's height); returns the area left above them.
fn key_lines(area: Rect, buf: &mut Buffer, theme: &Theme, lines: &[String]) -> Rect {
    let cols = usize::from(area.width);
    let wrapped: Vec<String> = lines
        .iter()
        .flat_map(|l| crate::text::wrap(&say(theme, l), cols))
        .collect();
    let n = u16::try_from(wrapped.len())
        .unwrap_or(0)
        .min(area.height / 3);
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
        // The axis name sits under the y labels when it fits there, else at the far right.
        let x_name = say(theme, self.x_name);
        let name_w = u16::try_from(crate::text::width(&x_name)).unwrap_or(0);
        let (name_x, right_limit) = if name_w < label_w {
            (area.x, area.right())
        } else {
            let x = area.right().saturating_sub(name_w);
            (x, x)
        };
        let mut next_free = if name_w < label_w { plot.x } else { area.x };
        for (x, label) in &self.x_ticks {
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

/// The student's ω: a solid line from the axis to `top`, labelled at the top.
fn current_omega(ctx: &mut Context, omega: f64, top: f64, theme: &Theme) {
    ctx.draw(&Line {
        x1: omega,
        y1: 0.0,
        x2: omega,
        y2: top,
        color: theme.current(),
    });
    ctx.print(omega, top, Span::styled(say(theme, "ω"), theme.accent()));
}

/// A dotted vertical guide from y0 to y1 at x.
fn guide_v(x: f64, y0: f64, y1: f64, steps: usize) -> Vec<(f64, f64)> {
    (0..=steps)
        .map(|i| (x, y0 + (y1 - y0) * i as f64 / steps as f64))
        .collect()
}

fn guide_h(y: f64, x0: f64, x1: f64, steps: usize) -> Vec<(f64, f64)> {
    (0..=steps)
        .map(|i| (x0 + (x1 - x0) * i as f64 / steps as f64, y))
        .collect()
}

fn displacement(app: &App, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let c = &app.curves;
    let (p_mark, e_mark) = if theme.look.ascii {
        ('.', ':')
    } else {
        ('•', '·')
    };
    let keys = vec![if theme.look.ascii {
        "* X(t), . x_p, : +/-envelope of x_c".to_string()
    } else {
        "⣿ X(t), • x_p, · ±envelope of x_c".to_string()
    }];
    let area = key_lines(area, buf, theme, &keys);
    let ym = c.x_max * 1.15;
    let axes = Axes {
        x: [0.0, c.t_end],
        y: [-ym, ym],
        x_ticks: vec![
            (0.0, "0".into()),
            (c.t_end / 2.0, num(c.t_end / 2.0)),
            (c.t_end, num(c.t_end)),
        ],
        y_ticks: vec![(ym, num(ym)), (0.0, "0".into()), (-ym, num(-ym))],
        x_name: "t (s)",
    };
    let plot = axes.draw(area, buf, theme);
    let envelope_up: Vec<(f64, f64)> = c.envelope.iter().step_by(4).copied().collect();
    let particular: Vec<(f64, f64)> = c.particular.iter().step_by(2).copied().collect();
    let envelope_down: Vec<(f64, f64)> = envelope_up.iter().map(|&(t, e)| (t, -e)).collect();
    let cursor = (app.anim.playing || app.anim.t > 0.0).then_some(app.anim.t);
    Canvas::default()
        .x_bounds(axes.x)
        .y_bounds(axes.y)
        .marker(ratatui::symbols::Marker::Custom(e_mark))
        .paint(|ctx| {
            ctx.draw(&Points {
                coords: &guide_h(0.0, 0.0, c.t_end, 60),
                color: theme.guide(),
            });
            // Different marks, not only colours, tell x_p from the envelope.
            ctx.marker(ratatui::symbols::Marker::Custom(e_mark));
            ctx.draw(&Points {
                coords: &envelope_up,
                color: theme.guide(),
            });
            ctx.draw(&Points {
                coords: &envelope_down,
                color: theme.guide(),
            });
            ctx.marker(ratatui::symbols::Marker::Custom(p_mark));
            ctx.draw(&Points {
                coords: &particular,
                color: theme.companion(),
            });
            ctx.marker(theme.line_marker());
            polyline(ctx, &c.displacement, theme.curve());
            if let Some(t) = cursor {
                ctx.draw(&Line {
                    x1: t,
                    y1: -ym,
                    x2: t,
                    y2: ym,
                    color: theme.current(),
                });
            }
        })
        .render(plot, buf);
}

fn amplitude(app: &App, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let a = &app.analysis;
    let c = &app.curves;
    let omega = a.params.omega;
    let mut key = vec![format!("ω0 = {}", num(a.omega0))];
    if let Some(wd) = a.damped_frequency {
        key.push(format!("ω_d = {}", num(wd)));
    }
    match a.resonance.omega_r() {
        Some(wr) => key.push(format!("ω_r = {}", num(wr))),
        None => key.push("no peak".to_string()),
    }
    key.push(format!(
        "ω = {} (A = {})",
        num(omega),
        a.amplitude().map_or("unbounded".to_string(), num)
    ));
    let area = key_lines(area, buf, theme, &[key.join(", ")]);
    let axes = Axes {
        x: [0.0, c.omega_end],
        y: [0.0, c.a_max],
        x_ticks: vec![
            (0.0, "0".into()),
            (c.omega_end / 2.0, num(c.omega_end / 2.0)),
            (c.omega_end, num(c.omega_end)),
        ],
        y_ticks: vec![(c.a_max, num(c.a_max)), (0.0, "0 m".into())],
        x_name: "ω (s⁻¹)",
    };
    let plot = axes.draw(area, buf, theme);
    let top = c.a_max;
    let row = if plot.height > 1 {
        top / f64::from(plot.height - 1)
    } else {
        top
    };
    let half_power = match (a.half_power, a.resonance.peak_amplitude()) {
        (Some(hp), Some(peak)) => hp
            .lower
            .map(|lo| guide_h(peak / std::f64::consts::SQRT_2, lo, hp.upper, 30)),
        _ => None,
    };
    Canvas::default()
        .x_bounds(axes.x)
        .y_bounds(axes.y)
        .marker(theme.dot_marker())
        .paint(|ctx| {
            let mut labels: Vec<(f64, &str)> = vec![(a.omega0, "ω0")];
            if let Some(wd) = a.damped_frequency {
                labels.push((wd, "ωd"));
            }
            if let Some(wr) = a.resonance.omega_r() {
                labels.push((wr, "ωr"));
            }
            for (i, (w, label)) in labels.iter().enumerate() {
                ctx.draw(&Points {
                    coords: &guide_v(*w, 0.0, top, 24),
                    color: theme.guide(),
                });
                ctx.print(*w, top - row * (i as f64 + 1.0), say(theme, label));
            }
            if let Some(pts) = &half_power {
                ctx.draw(&Points {
                    coords: pts,
                    color: theme.companion(),
                });
            }
            ctx.marker(theme.line_marker());
            polyline(ctx, &c.amplitude, theme.curve());
            current_omega(ctx, omega, top, theme);
        })
        .render(plot, buf);
}

fn phase(app: &App, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let a = &app.analysis;
    let c = &app.curves;
    let omega = a.params.omega;
    // With no spring ω0 = 0, where p(iω) = 0 and the phase is undefined.
    let lead = if a.omega0 > 0.0 && a.p == 0.0 {
        "φ jumps 0° → 180° at ω0; "
    } else if a.omega0 > 0.0 {
        "φ(ω0) = 90°; "
    } else {
        ""
    };
    let key = format!(
        "{lead}at ω = {}: φ = {}",
        num(omega),
        a.phase().map_or_else(
            || if a.unbounded() {
                "undefined (unbounded)".to_string()
            } else {
                "undefined (p(iω) = 0)".to_string()
            },
            degrees
        )
    );
    let area = key_lines(area, buf, theme, &[key]);
    let pi = std::f64::consts::PI;
    let axes = Axes {
        x: [0.0, c.omega_end],
        y: [0.0, pi],
        x_ticks: vec![
            (0.0, "0".into()),
            (c.omega_end / 2.0, num(c.omega_end / 2.0)),
            (c.omega_end, num(c.omega_end)),
        ],
        y_ticks: vec![
            (pi, say(theme, "180°")),
            (pi / 2.0, say(theme, "90°")),
            (0.0, say(theme, "0°")),
        ],
        x_name: "ω (s⁻¹)",
    };
    let plot = axes.draw(area, buf, theme);
    Canvas::default()
        .x_bounds(axes.x)
        .y_bounds(axes.y)
        .marker(theme.dot_marker())
        .paint(|ctx| {
            ctx.draw(&Points {
                coords: &guide_h(pi / 2.0, 0.0, c.omega_end, 40),
                color: theme.guide(),
            });
            ctx.draw(&Points {
                coords: &guide_v(a.omega0, 0.0, pi, 20),
                color: theme.guide(),
            });
            ctx.print(a.omega0, pi * 0.08, say(theme, "ω0"));
            ctx.marker(theme.line_marker());
            polyline(ctx, &c.phase, theme.curve());
            current_omega(ctx, omega, pi, theme);
        })
        .render(plot, buf);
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

fn triangle(app: &App, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let a = &app.analysis;
    let z = a.p_of_i_omega;
    let Some(phi) = a.phase() else {
        let msg = if !a.unbounded() {
            "p(iω) = 0: the triangle has shrunk to a point. With F0 = 0, though, there is no drive, so x_p = 0 and nothing grows."
        } else if matches!(a.particular, crate::model::Particular::Quadratic) {
            "p(iω) = 0: the triangle has shrunk to a point. Here p'(iω) = 0 too (a double root at 0), so x_p = t²·(F0/m)/p''(0) = (F0/m)·t²/2: the response grows like t², without bound."
        } else {
            "p(iω) = 0: the triangle has shrunk to a point. The ERF divides by zero here, so the generalized formula x_p = t·(F0/m)·e^{iωt}/p'(iω) takes over and the response grows without bound."
        };
        let lines: Vec<TextLine> = crate::text::wrap(&say(theme, msg), usize::from(area.width))
            .into_iter()
            .map(TextLine::from)
            .collect();
        Paragraph::new(lines).render(area, buf);
        return;
    };
    let mut key = vec![format!(
        "ω0²−ω² = {}, 2pω = {}, |p(iω)| = {}, φ = {}",
        num(z.re),
        num(z.im),
        num(z.norm()),
        degrees(phi)
    )];
    if z.re < 0.0 {
        key.push(format!(
            "past ω0, φ > 90°; arctan would wrongly give {}",
            a.naive_arctan_phase()
                .map_or("undefined".to_string(), degrees)
        ));
    }
    let area = key_lines(area, buf, theme, &key);
    let size = z.norm().max(f64::MIN_POSITIVE);
    let margin = 0.25 * size;
    let (xb, yb) = to_scale(
        area,
        [z.re.min(0.0) - margin, z.re.max(0.0) + margin],
        [-0.15 * size, z.im.max(0.0) + 0.2 * size],
    );
    let arc: Vec<(f64, f64)> = (0..=24)
        .map(|i| {
            let t = phi * f64::from(i) / 24.0;
            (0.22 * size * t.cos(), 0.22 * size * t.sin())
        })
        .collect();
    Canvas::default()
        .x_bounds(xb)
        .y_bounds(yb)
        .marker(theme.dot_marker())
        .paint(|ctx| {
            ctx.draw(&Points {
                coords: &guide_h(0.0, xb[0], xb[1], 50),
                color: theme.guide(),
            });
            ctx.draw(&Points {
                coords: &arc,
                color: theme.current(),
            });
            ctx.marker(theme.line_marker());
            ctx.draw(&Line {
                x1: 0.0,
                y1: 0.0,
                x2: z.re,
                y2: 0.0,
                color: theme.companion(),
            });
            ctx.draw(&Line {
                x1: z.re,
                y1: 0.0,
                x2: z.re,
                y2: z.im,
                color: theme.companion(),
            });
            ctx.draw(&Line {
                x1: 0.0,
                y1: 0.0,
                x2: z.re,
                y2: z.im,
                color: theme.curve(),
            });
            let dy = (yb[1] - yb[0]) / f64::from(area.height.max(2));
            ctx.print(z.re / 2.0, -dy * 1.2, say(theme, "ω0²−ω²"));
            // Each label outside the triangle: the vertical leg's on the far side from the
            // origin, the hypotenuse's on the side away from the vertical leg.
            let dx = (xb[1] - xb[0]) / f64::from(area.width.max(2));
            let acute = z.re >= 0.0;
            let leg_x = if acute {
                z.re + 2.0 * dx
            } else {
                z.re - 5.0 * dx
            };
            ctx.print(leg_x, z.im / 2.0, say(theme, "2pω"));
            let hyp_x = if acute {
                z.re / 2.0 - 9.0 * dx
            } else {
                z.re / 2.0 + 2.0 * dx
            };
            ctx.print(hyp_x, z.im / 2.0, say(theme, "|p(iω)|"));
            ctx.print(
                0.25 * size * (phi / 2.0).cos(),
                0.25 * size * (phi / 2.0).sin(),
                Span::styled(say(theme, "φ"), theme.accent()),
            );
        })
        .render(area, buf);
}

fn roots(app: &App, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let a = &app.analysis;
    let [r1, r2] = a.roots.shown;
    let key = vec![
        format!(
            "r1 = {}, r2 = {} ({})",
            crate::format::complex(r1, 4),
            crate::format::complex(r2, 4),
            a.case().label()
        ),
        match a.case() {
            // No spring: a root at 0 means a term that neither oscillates nor decays.
            crate::model::DampingCase::Undamped if a.omega0 == 0.0 => {
                "a double root at 0: x_c = c1 + c2·t, a steady drift".to_string()
            }
            crate::model::DampingCase::Overdamped if a.omega0 == 0.0 => {
                "roots 0 and −2p: x_c settles to a constant, not to rest".to_string()
            }
            crate::model::DampingCase::Undamped => {
                "on the imaginary axis: oscillation that never decays".to_string()
            }
            crate::model::DampingCase::Underdamped => format!(
                "complex pair on the circle |r| = ω0 = {}: decaying oscillation",
                num(a.omega0)
            ),
            crate::model::DampingCase::CriticallyDamped => {
                "a double real root at −p: the fastest return without oscillation".to_string()
            }
            crate::model::DampingCase::Overdamped => {
                "two real roots: two decaying exponentials, no oscillation".to_string()
            }
        },
    ];
    let area = key_lines(area, buf, theme, &key);
    let reach = [r1.re.abs(), r2.re.abs(), r1.im.abs(), r2.im.abs(), a.omega0]
        .into_iter()
        .fold(0.0, f64::max);
    let reach = if reach > 0.0 { reach * 1.25 } else { 1.0 };
    let left = r1.re.min(r2.re).min(0.0) - 0.2 * reach;
    let right = (0.35 * reach).max(r1.re.max(r2.re) + 0.2 * reach);
    let (xb, yb) = to_scale(area, [left, right], [-reach, reach]);
    let circle = matches!(
        a.case(),
        crate::model::DampingCase::Underdamped | crate::model::DampingCase::Undamped
    ) && a.omega0 > 0.0;
    let mark = if theme.look.ascii { "x" } else { "×" };
    Canvas::default()
        .x_bounds(xb)
        .y_bounds(yb)
        .marker(theme.dot_marker())
        .paint(|ctx| {
            ctx.draw(&Points {
                coords: &guide_h(0.0, xb[0], xb[1], 60),
                color: theme.guide(),
            });
            ctx.draw(&Points {
                coords: &guide_v(0.0, yb[0], yb[1], 30),
                color: theme.guide(),
            });
            if circle {
                ctx.draw(&Circle {
                    x: 0.0,
                    y: 0.0,
                    radius: a.omega0,
                    color: theme.guide(),
                });
            }
            let dx = (xb[1] - xb[0]) / f64::from(area.width.max(2));
            ctx.print(xb[1] - 3.0 * dx, 0.0, "Re");
            let dy = (yb[1] - yb[0]) / f64::from(area.height.max(2));
            ctx.print(dx, yb[0] + dy, "Im");
            // Labels land on the row below their point's; half a row down puts a root
            // at y = 0 on the real axis even when rounding falls just short.
            let nudge = 0.5 * dy;
            for (r, name) in [(r1, "r1"), (r2, "r2")] {
                ctx.print(r.re, r.im - nudge, Span::styled(mark, theme.accent()));
                if r1 != r2 || name == "r1" {
                    let label = if r1 == r2 { "r1 = r2" } else { name };
                    ctx.print(r.re + 2.0 * dx, r.im - nudge, label);
                }
            }
        })
        .render(area, buf);
}

fn wing(app: &App, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let a = &app.analysis;
    let t = app.anim.t;
    let x = a.x(t);
    let scale = app.curves.x_max;
    let drive = a.params.force * (a.params.omega * t).cos();
    let key = vec![format!(
        "t = {} s, X(t) = {} m, drive F0·cos(ωt) = {} N (Space {})",
        num(t),
        num(x),
        num(drive),
        if app.anim.playing {
            "pauses"
        } else {
            "animates"
        }
    )];
    let area = key_lines(area, buf, theme, &key);
    // A schematic, not to scale: it fills the pane.
    let (xb, yb) = ([0.0, 100.0], [0.0, 100.0]);
    // The mass moves up to ±14 units; up is positive x.
    let yc = 42.0 + 14.0 * (x / scale).clamp(-1.2, 1.2);
    let (top, half) = (92.0, 8.0);
    let spring_x = 38.0;
    let damper_x = 62.0;
    let arrow = 14.0 * (drive / a.params.force.abs().max(f64::MIN_POSITIVE)).clamp(-1.0, 1.0);
    Canvas::default()
        .x_bounds(xb)
        .y_bounds(yb)
        .marker(theme.line_marker())
        .paint(|ctx| {
            let line = |ctx: &mut Context, x1: f64, y1: f64, x2: f64, y2: f64, color: Color| {
                ctx.draw(&Line {
                    x1,
                    y1,
                    x2,
                    y2,
                    color,
                })
            };
            // The wing root: a fixed bar with hatching.
            line(ctx, 20.0, top, 80.0, top, theme.guide());
            for i in 0..7 {
                let x0 = 22.0 + 9.0 * f64::from(i);
                line(ctx, x0, top, x0 + 4.0, top + 4.0, theme.guide());
            }
            // Spring: a zigzag from the bar to the top of the mass.
            let bottom = yc + half;
            let n = 8;
            let mut prev = (spring_x, top);
            for i in 1..=n {
                let y = top - (top - bottom) * f64::from(i) / f64::from(n);
                let xz = if i == n {
                    spring_x
                } else if i % 2 == 1 {
                    spring_x - 4.0
                } else {
                    spring_x + 4.0
                };
                line(ctx, prev.0, prev.1, xz, y, theme.curve());
                prev = (xz, y);
            }
            // Damper: a fixed cylinder and a piston on a rod from the mass.
            let cyl_bottom = 66.0;
            line(
                ctx,
                damper_x - 5.0,
                top,
                damper_x - 5.0,
                cyl_bottom,
                theme.companion(),
            );
            line(
                ctx,
                damper_x + 5.0,
                top,
                damper_x + 5.0,
                cyl_bottom,
                theme.companion(),
            );
            line(ctx, damper_x, top, damper_x, top - 4.0, theme.companion());
            let piston = (bottom + 12.0).min(top - 6.0);
            line(
                ctx,
                damper_x - 4.0,
                piston,
                damper_x + 4.0,
                piston,
                theme.companion(),
            );
            line(ctx, damper_x, piston, damper_x, bottom, theme.companion());
            // The mass.
            let (l, r) = (28.0, 72.0);
            line(ctx, l, yc - half, r, yc - half, theme.text_color());
            line(ctx, l, yc + half, r, yc + half, theme.text_color());
            line(ctx, l, yc - half, l, yc + half, theme.text_color());
            line(ctx, r, yc - half, r, yc + half, theme.text_color());
            // Rest position and the drive arrow.
            ctx.print(82.0, 42.0, "- rest");
            if arrow.abs() > 0.5 {
                // Hung below the mass: points up when the drive pushes up.
                let mid = yc - half - 10.0;
                let (tail, tip) = (mid - arrow / 2.0, mid + arrow / 2.0);
                line(ctx, 50.0, tail, 50.0, tip, theme.current());
                let head = if arrow > 0.0 { -3.0 } else { 3.0 };
                line(ctx, 50.0, tip, 47.0, tip + head, theme.current());
                line(ctx, 50.0, tip, 53.0, tip + head, theme.current());
            }
            ctx.print(spring_x - 12.0, (top + bottom) / 2.0, "k");
            ctx.print(damper_x + 10.0, 80.0, "b");
            ctx.print(48.0, yc, "m");
            ctx.print(60.0, yc - half - 10.0, say(theme, "F0 cos ωt"));
        })
        .render(area, buf);
}
