//! Bytes on the wire: what the tutor writes to the terminal for one parameter step,
//! against a full repaint of the same screen, through the tutor's own backend (ratatui's
//! CrosstermBackend inside `Frugal`) over a writer that only counts. A slow SSH link pays for
//! every byte; a step must cost at most a quarter of a repaint.

use ratatui::backend::CrosstermBackend;
use ratatui::layout::Rect;
use ratatui::{Terminal, TerminalOptions, Viewport};
use resonance::lessons;
use resonance::model::Params;
use resonance::tui::wire::Frugal;
use resonance::tui::{Action, App, Look, update};
use std::io::{self, Write};
use std::sync::{Arc, Mutex};

/// A writer that keeps a running count of the bytes written to it.
#[derive(Clone, Default)]
struct Counter(Arc<Mutex<usize>>);

impl Write for Counter {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        *self.0.lock().unwrap() += buf.len();
        Ok(buf.len())
    }
    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}

impl Counter {
    fn take(&self) -> usize {
        std::mem::take(&mut *self.0.lock().unwrap())
    }
}

fn terminal(w: u16, h: u16) -> (Terminal<Frugal<CrosstermBackend<Counter>>>, Counter) {
    let counter = Counter::default();
    let options = TerminalOptions {
        viewport: Viewport::Fixed(Rect::new(0, 0, w, h)),
    };
    let backend = Frugal::new(CrosstermBackend::new(counter.clone()));
    let t = Terminal::with_options(backend, options).unwrap();
    (t, counter)
}

/// Bytes for each of `steps` fine steps up of the parameter `down` the list from the mass,
/// at w×h on `lesson` (0-based), and the bytes for a full repaint of the screen after the
/// first step.
fn measure(lesson: usize, down: usize, (w, h): (u16, u16), steps: usize) -> (Vec<usize>, usize) {
    let mut app = App::new(
        lessons::builtin().unwrap(),
        Params::airplane_w(),
        lesson,
        Look::default(),
    );
    update(&mut app, Action::Resize(w, h));
    for _ in 0..down {
        update(&mut app, Action::SelectNext);
    }
    let (mut term, count) = terminal(w, h);
    term.draw(|f| f.render_widget(&app, f.area())).unwrap();
    count.take();
    let mut per_step = Vec::new();
    let mut full = 0;
    for i in 0..steps {
        update(
            &mut app,
            Action::Step {
                up: true,
                coarse: false,
            },
        );
        term.draw(|f| f.render_widget(&app, f.area())).unwrap();
        per_step.push(count.take());
        if i == 0 {
            // A repaint: a fresh terminal (as after a clear or a resize) draws every
            // non-blank cell.
            let (mut fresh, fresh_count) = terminal(w, h);
            fresh.draw(|f| f.render_widget(&app, f.area())).unwrap();
            full = fresh_count.take();
        }
    }
    (per_step, full)
}

fn median(v: &[usize]) -> usize {
    let mut v = v.to_vec();
    v.sort_unstable();
    v[v.len() / 2]
}

/// Lesson 9 (the general solution: panel, equation text and X(t) all move), mass stepped
/// 900 → 910 → … → 1000 kg at 80×24.
#[test]
fn a_parameter_step_sends_at_most_a_quarter_of_a_repaint() {
    let (steps, full) = measure(8, 0, (80, 24), 10);
    let pct = |b: usize| 100.0 * b as f64 / full as f64;
    let med = median(&steps);
    eprintln!(
        "lesson 9, mass steps at 80x24: repaint {full} B; steps {steps:?} B; median {med} B ({:.1}%), first {:.1}%",
        pct(med),
        pct(steps[0])
    );
    assert!(full > 1000, "a repaint of 80x24 should be sizeable: {full}");
    assert!(
        med * 4 <= full,
        "a step sent {med} bytes (median), more than 25% of a {full}-byte repaint"
    );
    // The first step from Airplane W turns e^(-t) into e^(-0.989t): the equation wraps
    // onto one more line and the text under it moves down a line, so it costs more.
    assert!(
        steps[0] * 10 <= full * 3,
        "the first step sent {} bytes, over 30% of a repaint",
        steps[0]
    );
}

/// An ω step redraws the whole X(t) curve of lesson 9, the dearest kind of step.
#[test]
fn an_omega_step_sends_at_most_a_quarter_of_a_repaint() {
    let (steps, full) = measure(8, 4, (80, 24), 3);
    let med = median(&steps);
    assert!(
        med * 4 <= full,
        "an ω step sent {med} bytes (median of {steps:?}), more than 25% of a {full}-byte repaint"
    );
}

#[test]
fn bytes_per_step_across_lessons_and_parameters() {
    // Reported, not held to 25%: a step that reflows the text or rescales a figure
    // redraws much of the pane.
    for lesson in 0..lessons::builtin().unwrap().len() {
        for down in [0, 2, 4] {
            let (steps, full) = measure(lesson, down, (80, 24), 3);
            let med = median(&steps);
            eprintln!(
                "lesson {:2}, param {down}: steps {steps:?} B, repaint {full:5} B, median {:5.1}%",
                lesson + 1,
                100.0 * med as f64 / full as f64
            );
            assert!(
                steps.iter().all(|&s| s <= full + 200),
                "a step cannot cost much more than a repaint"
            );
        }
    }
}

/// What the screen-equality tests do on each lesson: every kind of step, a figure
/// change, a scroll, the animation and the help overlay; the last step coarse or fine.
fn script(coarse_last: bool) -> Vec<Action> {
    vec![
        Action::Step {
            up: true,
            coarse: false,
        },
        Action::SelectNext,
        Action::Step {
            up: false,
            coarse: true,
        },
        Action::NextFigure,
        Action::ScrollDown,
        Action::TogglePlay,
        Action::Tick(0.7),
        Action::TogglePlay,
        Action::ToggleHelp,
        Action::ToggleHelp,
        Action::SelectNext,
        Action::SelectNext,
        Action::Step {
            up: true,
            coarse: coarse_last,
        },
    ]
}

/// Frugal sends fewer bytes, never a different picture: after every step, lesson change,
/// figure change and resize, the screen it drew shows what the app rendered (the same
/// characters; the same colours wherever a colour can be seen).
#[test]
fn the_frugal_backend_shows_exactly_what_the_app_drew() {
    use ratatui::backend::TestBackend;
    use ratatui::buffer::Buffer;
    use ratatui::style::Modifier;
    let visible = Modifier::REVERSED | Modifier::UNDERLINED | Modifier::CROSSED_OUT;
    let mut app = App::new(
        lessons::builtin().unwrap(),
        Params::airplane_w(),
        0,
        Look::default(),
    );
    let mut term = Terminal::new(Frugal::new(TestBackend::new(80, 24))).unwrap();
    let mut checked = 0;
    let sizes = [(80, 24), (120, 40), (100, 30), (80, 24)];
    for (round, &(w, h)) in sizes.iter().enumerate() {
        term.backend_mut().inner_mut().resize(w, h);
        update(&mut app, Action::Resize(w, h));
        for lesson in 0..app.lessons.len() {
            update(&mut app, Action::GoLesson(lesson));
            for (i, action) in script(round % 2 == 0).into_iter().enumerate() {
                update(&mut app, action);
                term.draw(|f| f.render_widget(&app, f.area())).unwrap();
                let mut want = Buffer::empty(Rect::new(0, 0, w, h));
                ratatui::widgets::Widget::render(&app, want.area, &mut want);
                let got = term.backend().inner().buffer();
                for y in 0..h {
                    for x in 0..w {
                        let (g, e) = (&got[(x, y)], &want[(x, y)]);
                        let at = format!(
                            "lesson {} action {i} at {w}x{h}, cell ({x}, {y})",
                            lesson + 1
                        );
                        assert_eq!(g.symbol(), e.symbol(), "{at}");
                        assert_eq!(g.bg, e.bg, "{at}");
                        assert_eq!(g.modifier & visible, e.modifier & visible, "{at}");
                        if e.symbol() != " " {
                            assert_eq!((g.fg, g.modifier), (e.fg, e.modifier), "{at}");
                        }
                    }
                }
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 4 * app.lessons.len() * script(true).len());
}

/// ratatui's colours as a terminal emulator reports them.
fn as_vt100(c: ratatui::style::Color) -> vt100::Color {
    use ratatui::style::Color as C;
    let idx = |i: u8| vt100::Color::Idx(i);
    match c {
        C::Reset => vt100::Color::Default,
        C::Black => idx(0),
        C::Red => idx(1),
        C::Green => idx(2),
        C::Yellow => idx(3),
        C::Blue => idx(4),
        C::Magenta => idx(5),
        C::Cyan => idx(6),
        C::Gray => idx(7),
        C::DarkGray => idx(8),
        C::LightRed => idx(9),
        C::LightGreen => idx(10),
        C::LightYellow => idx(11),
        C::LightBlue => idx(12),
        C::LightMagenta => idx(13),
        C::LightCyan => idx(14),
        C::White => idx(15),
        C::Indexed(i) => idx(i),
        C::Rgb(r, g, b) => vt100::Color::Rgb(r, g, b),
    }
}

/// The bytes the tutor's backend writes, fed to a terminal emulator, leave on its screen
/// exactly what the app drew: every character, and every colour and attribute that can
/// be seen, after each of many steps, lesson and figure changes, scrolls and animation
/// ticks, in colour and in the plain looks.
#[test]
fn a_terminal_emulator_shows_exactly_what_the_app_drew() {
    use ratatui::buffer::Buffer;
    use ratatui::style::Modifier;
    #[derive(Clone, Default)]
    struct Tape(Arc<Mutex<Vec<u8>>>);
    impl Write for Tape {
        fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
            self.0.lock().unwrap().extend_from_slice(buf);
            Ok(buf.len())
        }
        fn flush(&mut self) -> io::Result<()> {
            Ok(())
        }
    }
    let looks = [
        Look::default(),
        Look {
            ascii: true,
            no_color: true,
        },
    ];
    let mut frames = 0;
    for (look, (w, h)) in looks.into_iter().zip([(80, 24), (120, 40)]) {
        let mut app = App::new(lessons::builtin().unwrap(), Params::airplane_w(), 0, look);
        update(&mut app, Action::Resize(w, h));
        let tape = Tape::default();
        let options = TerminalOptions {
            viewport: Viewport::Fixed(Rect::new(0, 0, w, h)),
        };
        let backend = Frugal::new(CrosstermBackend::new(tape.clone()));
        let mut term = Terminal::with_options(backend, options).unwrap();
        let nz = |n: u16| std::num::NonZeroU16::new(n).unwrap();
        let mut screen = vt100::Parser::new(nz(h), nz(w), 0);
        for lesson in 0..app.lessons.len() {
            update(&mut app, Action::GoLesson(lesson));
            for (i, action) in script(true).into_iter().enumerate() {
                update(&mut app, action);
                term.draw(|f| f.render_widget(&app, f.area())).unwrap();
                screen.process(&std::mem::take(&mut *tape.0.lock().unwrap()));
                let mut want = Buffer::empty(Rect::new(0, 0, w, h));
                ratatui::widgets::Widget::render(&app, want.area, &mut want);
                for y in 0..h {
                    for x in 0..w {
                        let e = &want[(x, y)];
                        let g = screen.screen().cell(y, x).unwrap();
                        let at = format!(
                            "lesson {} action {i} at {w}x{h}, cell ({x}, {y})",
                            lesson + 1
                        );
                        let shown = if g.contents().is_empty() {
                            " "
                        } else {
                            g.contents()
                        };
                        assert_eq!(shown, e.symbol(), "{at}");
                        assert_eq!(g.bgcolor(), as_vt100(e.bg), "{at}");
                        assert_eq!(g.inverse(), e.modifier.contains(Modifier::REVERSED), "{at}");
                        assert_eq!(
                            g.underline(),
                            e.modifier.contains(Modifier::UNDERLINED),
                            "{at}"
                        );
                        if e.symbol() != " " {
                            assert_eq!(g.fgcolor(), as_vt100(e.fg), "{at}");
                            assert_eq!(g.bold(), e.modifier.contains(Modifier::BOLD), "{at}");
                            assert_eq!(g.dim(), e.modifier.contains(Modifier::DIM), "{at}");
                            assert_eq!(g.italic(), e.modifier.contains(Modifier::ITALIC), "{at}");
                        }
                    }
                }
                frames += 1;
            }
        }
    }
    assert_eq!(
        frames,
        2 * lessons::builtin().unwrap().len() * script(true).len()
    );
}

/// A frame of a sweep (1/30 s of it) on X(t) and on A(ω), with a ghost kept and b
/// changed, sends at most a quarter of a repaint, as a step does.
#[test]
fn a_sweep_frame_with_a_ghost_sends_at_most_a_quarter_of_a_repaint() {
    for lesson in [2, 5] {
        let mut app = App::new(
            lessons::builtin().unwrap(),
            Params::airplane_w(),
            lesson,
            Look::default(),
        );
        update(&mut app, Action::Resize(80, 24));
        update(&mut app, Action::KeepGhost);
        update(&mut app, Action::SelectNext);
        update(&mut app, Action::SelectNext);
        update(
            &mut app,
            Action::Step {
                up: true,
                coarse: true,
            },
        );
        update(&mut app, Action::ToggleSweep);
        let (mut term, count) = terminal(80, 24);
        term.draw(|f| f.render_widget(&app, f.area())).unwrap();
        count.take();
        let mut frames = Vec::new();
        for _ in 0..60 {
            update(&mut app, Action::Tick(1.0 / 30.0));
            term.draw(|f| f.render_widget(&app, f.area())).unwrap();
            frames.push(count.take());
        }
        let (mut fresh, fresh_count) = terminal(80, 24);
        fresh.draw(|f| f.render_widget(&app, f.area())).unwrap();
        let full = fresh_count.take();
        let med = median(&frames);
        eprintln!(
            "lesson {}, sweep frames with a ghost at 80x24: repaint {full} B; median {med} B ({:.1}%), largest {} B",
            lesson + 1,
            100.0 * med as f64 / full as f64,
            frames.iter().max().unwrap_or(&0)
        );
        assert!(
            med * 4 <= full,
            "lesson {}: a sweep frame sent {med} bytes (median), over 25% of a {full}-byte repaint",
            lesson + 1
        );
    }
}
