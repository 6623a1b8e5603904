//! The tutor's screen: one frame of each lesson at three sizes, and one parameter step on
//! lesson 10 (the general solution) from key to terminal diff. `cargo bench --features bench --bench frame`;
//! figures in BENCHMARKS.md. Bytes on the wire are measured (and held) by
//! tests/tui/robust_wire.rs.

use criterion::{Criterion, criterion_group, criterion_main};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::widgets::Widget;
use resonance::lessons;
use resonance::model::Params;
use resonance::tui::wire::Frugal;
use resonance::tui::{Action, App, Look, update};
use std::hint::black_box;
use std::time::Duration;

fn app(lesson: usize, (w, h): (u16, u16)) -> App {
    let lessons = lessons::builtin().expect("the built-in lessons load");
    let mut app = App::new(lessons, Params::airplane_w(), lesson, Look::default());
    update(&mut app, Action::Resize(w, h));
    app
}

fn frames(c: &mut Criterion) {
    let n = lessons::builtin().expect("the built-in lessons load").len();
    for size in [(80, 24), (120, 40), (200, 60)] {
        let mut group = c.benchmark_group(format!("frame/{}x{}", size.0, size.1));
        for lesson in 0..n {
            let app = app(lesson, size);
            let mut buf = Buffer::empty(Rect::new(0, 0, size.0, size.1));
            group.bench_function(format!("lesson {:02}", lesson + 1), |b| {
                b.iter(|| {
                    buf.reset();
                    black_box(&app).render(buf.area, &mut buf);
                })
            });
        }
        group.finish();
    }
}

/// One fine step of the selected parameter (the mass, 900 ⇄ 910 kg) on lesson 10, the general
/// solution (lesson 9 before the trial function's lesson came in): update,
/// which recomputes the Analysis, the Curves and the lesson text, then a draw, which
/// renders and diffs against the previous frame, through the tutor's own backend wrapper
/// (`Frugal`) into a test backend.
fn keypress(c: &mut Criterion) {
    let mut app = app(9, (120, 40));
    let mut terminal =
        Terminal::new(Frugal::new(TestBackend::new(120, 40))).expect("a test terminal");
    terminal
        .draw(|f| f.render_widget(&app, f.area()))
        .expect("draw");
    let mut up = true;
    c.bench_function("keypress/step on lesson 10, 120x40", |b| {
        b.iter(|| {
            update(&mut app, Action::Step { up, coarse: false });
            up = !up;
            terminal
                .draw(|f| f.render_widget(&app, f.area()))
                .expect("draw");
        })
    });
    let mut group = c.benchmark_group("keypress parts");
    group.bench_function("update only", |b| {
        b.iter(|| {
            update(&mut app, Action::Step { up, coarse: false });
            up = !up;
        })
    });
    group.bench_function("draw only (unchanged screen)", |b| {
        b.iter(|| {
            terminal
                .draw(|f| f.render_widget(&app, f.area()))
                .expect("draw");
        })
    });
    group.finish();
}

criterion_group! {
    name = benches;
    // Short runs: the development machine has 2 shared cores.
    config = Criterion::default()
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(2))
        .sample_size(20);
    targets = frames, keypress
}
criterion_main!(benches);
