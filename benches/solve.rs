//! The math core: building the Analysis (and the sampled Curves) for Airplane W and each
//! setup, and sampling X(t). `cargo bench --features bench --bench solve`; figures in
//! BENCHMARKS.md.

use criterion::{Criterion, criterion_group, criterion_main};
use resonance::model::{Analysis, Curves, Params, SETUPS};
use std::hint::black_box;
use std::time::Duration;

fn analysis(c: &mut Criterion) {
    let mut group = c.benchmark_group("analysis");
    for setup in &SETUPS {
        group.bench_function(setup.name, |b| {
            b.iter(|| Analysis::new(black_box(&setup.params)))
        });
    }
    group.finish();

    let mut group = c.benchmark_group("curves");
    for setup in &SETUPS {
        let a = Analysis::new(&setup.params);
        group.bench_function(setup.name, |b| b.iter(|| Curves::new(black_box(&a))));
    }
    group.finish();

    let a = Analysis::new(&Params::airplane_w());
    let t_end = Curves::new(&a).t_end;
    c.bench_function("x_of_t/1000 points, Airplane W", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for i in 0..1000 {
                sum += a.x(black_box(t_end * f64::from(i) / 999.0));
            }
            sum
        })
    });
}

criterion_group! {
    name = benches;
    // Short runs: the development machine has 2 shared cores.
    config = Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .sample_size(30);
    targets = analysis
}
criterion_main!(benches);
