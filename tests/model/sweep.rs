//! The frequency sweep (`model::sweep`) checked independently: a very slow sweep keeps
//! up with the steady amplitude written out here from the equation, halving the step
//! changes nothing a plot could show, and a fast sweep peaks later and lower.

use resonance::model::Params;
use resonance::model::sweep::Sweep;

/// The steady amplitude F0/√((k − mω²)² + (bω)²), from the equation by hand.
fn steady(p: &Params, w: f64) -> f64 {
    p.force / ((p.stiffness - p.mass * w * w).powi(2) + (p.damping * w).powi(2)).sqrt()
}

fn run(p: &Params, from: f64, to: f64, rate: f64) -> Sweep {
    let Some(mut s) = Sweep::new(p, from, to, rate) else {
        panic!("sweep refused");
    };
    while s.advance(1.0) {}
    s
}

/// The largest steady amplitude and where it is, by a fine scan.
fn steady_peak(p: &Params) -> (f64, f64) {
    (0..=400_000)
        .map(|i| 0.5 + f64::from(i) * 1e-5)
        .map(|w| (w, steady(p, w)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap_or((0.0, 0.0))
}

#[test]
fn a_very_slow_sweep_follows_the_steady_amplitude() {
    let p = Params::airplane_w();
    let s = run(&p, 1.5, 4.0, 0.002);
    let mut checked = 0;
    for &(w, a) in &s.envelope {
        let want = steady(&p, w);
        assert!(
            (a - want).abs() <= 0.02 * want,
            "at ω = {w}: swing {a}, steady A {want}"
        );
        checked += 1;
    }
    assert!(checked > 500, "{checked} turning points");
    // Its peak is the steady peak: at ω_r, as high as A(ω_r).
    let (wr, amax) = steady_peak(&p);
    let Some((w, a)) = s.peak() else {
        panic!("no peak")
    };
    assert!((w - wr).abs() < 0.05, "peak at ω = {w}, ω_r = {wr}");
    assert!((a - amax).abs() < 0.005 * amax, "peak {a}, A(ω_r) = {amax}");
}

#[test]
fn halving_the_step_changes_nothing_a_plot_could_show() {
    let p = Params::airplane_w();
    let sweep = |h: f64| {
        let Some(mut s) = Sweep::with_step(&p, 1.0, 4.5, 0.2, h) else {
            panic!("sweep refused");
        };
        while s.advance(1.0) {}
        s
    };
    let (a, b) = (sweep(0.01), sweep(0.005));
    let scale = steady_peak(&p).1;
    assert!((a.t - b.t).abs() < 1e-9);
    for i in 0..3 {
        let d = (a.state[i] - b.state[i]).abs();
        assert!(d < 1e-7 * scale.max(1.0), "state {i}: {d:e}");
    }
    let (pa, pb) = (a.peak(), b.peak());
    let (Some(pa), Some(pb)) = (pa, pb) else {
        panic!("no peak")
    };
    assert!((pa.0 - pb.0).abs() < 1e-4 && (pa.1 - pb.1).abs() < 1e-7);
}

#[test]
fn a_fast_sweep_peaks_later_and_lower() {
    let p = Params::airplane_w();
    let (wr, amax) = steady_peak(&p);
    let mut last: Option<(f64, f64)> = None;
    // Each faster sweep's peak comes at a higher ω and is lower than the one before.
    for rate in [0.01, 0.1, 0.3, 1.0] {
        let s = run(&p, 1.0, 5.0, rate);
        let Some((w, a)) = s.peak() else {
            panic!("no peak")
        };
        assert!(
            a <= amax * 1.001,
            "rate {rate}: peak {a} above A(ω_r) {amax}"
        );
        if let Some((w0, a0)) = last {
            assert!(
                w > w0,
                "rate {rate}: peak at ω = {w}, slower sweep's at {w0}"
            );
            assert!(a < a0, "rate {rate}: peak {a}, slower sweep's {a0}");
        }
        last = Some((w, a));
    }
    let Some((w, a)) = last else { panic!() };
    assert!(w > wr + 0.2 && a < 0.9 * amax, "fastest: ω = {w}, A = {a}");
}

#[test]
fn without_damping_the_sweep_stays_finite_through_omega0() {
    let p = Params {
        damping: 0.0,
        ..Params::airplane_w()
    };
    let s = run(&p, 2.0, 4.0, 0.1);
    let Some((w, a)) = s.peak() else {
        panic!("no peak")
    };
    // No steady amplitude at ω0, but a sweep passes it in finite time: the swing peaks
    // past ω0 (never before it) and is finite.
    assert!(a.is_finite() && a > steady(&p, 2.0) * 5.0, "peak {a}");
    assert!(w > 3.0, "peak at ω = {w}");
}
