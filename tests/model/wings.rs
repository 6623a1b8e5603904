//! Several wings on one drive (`figures::wings`): each wing's amplitude and phase are its
//! steady swing, found here by integrating that wing's own equation from rest until the
//! transient has died, with a Runge–Kutta step of this file's own.

use resonance::figures::wings::{SPREAD, loudest, wings};
use resonance::figures::{Figure, Moment, describe};
use resonance::model::{Analysis, Curves, Params};

/// x(t_end) and x'(t_end) of m x'' + b x' + k x = F0 cos ωt from rest, by RK4 at step h.
fn integrate(m: f64, k: f64, b: f64, f0: f64, w: f64, t_end: f64, h: f64) -> Vec<(f64, f64)> {
    let acc = |t: f64, x: f64, v: f64| (f0 * (w * t).cos() - b * v - k * x) / m;
    let (mut t, mut x, mut v) = (0.0, 0.0, 0.0);
    let mut out = Vec::new();
    while t < t_end {
        let (k1x, k1v) = (v, acc(t, x, v));
        let (k2x, k2v) = (
            v + h / 2.0 * k1v,
            acc(t + h / 2.0, x + h / 2.0 * k1x, v + h / 2.0 * k1v),
        );
        let (k3x, k3v) = (
            v + h / 2.0 * k2v,
            acc(t + h / 2.0, x + h / 2.0 * k2x, v + h / 2.0 * k2v),
        );
        let (k4x, k4v) = (v + h * k3v, acc(t + h, x + h * k3x, v + h * k3v));
        x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        t += h;
        out.push((t, x));
    }
    out
}

#[test]
fn each_wing_swings_with_the_steady_amplitude_and_phase_of_its_own_equation() {
    for params in [
        Params::airplane_w(),
        Params {
            damping: 600.0,
            omega: 2.0,
            ..Params::airplane_w()
        },
    ] {
        let a = Analysis::new(&params);
        let ws = wings(&a);
        assert_eq!(ws.len(), SPREAD.len());
        let w = params.omega;
        let period = std::f64::consts::TAU / w;
        // e^{−p t} under 1e-9 by the end.
        let t_end = 21.0 / a.p;
        let mut measured = Vec::new();
        for wing in &ws {
            let run = integrate(
                params.mass,
                wing.stiffness,
                params.damping,
                params.force,
                w,
                t_end,
                1e-3,
            );
            let last: Vec<&(f64, f64)> = run
                .iter()
                .filter(|(t, _)| *t > t_end - 2.0 * period)
                .collect();
            let amp = last.iter().map(|(_, x)| x.abs()).fold(0.0, f64::max);
            let Some(want) = wing.amplitude else {
                panic!("bounded")
            };
            assert!(
                (amp - want).abs() < 2e-4 * want,
                "ω0 = {}: integrated {amp}, figure {want}",
                wing.omega0
            );
            // The phase: x(t) = A cos(ωt − φ) at the last sample.
            let Some(&(t, x)) = run.last() else {
                panic!("no samples")
            };
            let model = want * (w * t - wing.phase).cos();
            assert!(
                (x - model).abs() < 1e-4 * want,
                "ω0 = {}: x {x}, A cos(ωt − φ) {model}",
                wing.omega0
            );
            measured.push(amp);
        }
        // The one that stands out swings most.
        let most = measured
            .iter()
            .enumerate()
            .max_by(|x, y| x.1.total_cmp(y.1))
            .map(|(i, _)| i);
        assert_eq!(loudest(&ws), most);
        // And its label is marked on the figure, with the drive and the spread named.
        let d = describe(Figure::Wings, &a, &Curves::new(&a), Moment::START);
        let Some(i) = most else { panic!() };
        let marked = d
            .values
            .iter()
            .filter(|(_, v)| v.contains("answers most"))
            .count();
        assert_eq!(marked, 1);
        assert!(d.values[i + 1].1.contains("answers most"), "{:?}", d.values);
    }
}

#[test]
fn the_drive_always_falls_among_the_wings() {
    for omega in [0.5, 1.0, 2.646, 3.0, 6.0, 20.0] {
        let params = Params {
            omega,
            ..Params::airplane_w()
        };
        let ws = wings(&Analysis::new(&params));
        let (lo, hi) = (ws[0].omega0, ws[ws.len() - 1].omega0);
        assert!(lo <= omega && omega <= hi, "ω = {omega}: wings {lo}..{hi}");
    }
}

#[test]
fn with_no_drive_no_wing_stands_out() {
    let params = Params {
        force: 0.0,
        ..Params::airplane_w()
    };
    let a = Analysis::new(&params);
    assert_eq!(loudest(&wings(&a)), None);
    let d = describe(Figure::Wings, &a, &Curves::new(&a), Moment::START);
    assert!(
        d.paragraph.contains("every wing stays at rest"),
        "{}",
        d.paragraph
    );
}

#[test]
fn with_no_drive_and_no_damping_at_resonance_nothing_grows() {
    let params = Params {
        force: 0.0,
        damping: 0.0,
        omega: 3.0,
        ..Params::airplane_w()
    };
    let a = Analysis::new(&params);
    assert!(wings(&a).iter().all(|w| w.amplitude == Some(0.0)));
    let d = describe(Figure::Wings, &a, &Curves::new(&a), Moment::START);
    assert!(!d.paragraph.contains("without bound"), "{}", d.paragraph);
}

/// "Nearly against" (or "nearly in step") is said of a wing only where its lag, worked
/// out here from its own k − mω² and bω, is within 30° of 180° (or 0°): with heavy
/// damping the softest wing lags little more than a quarter cycle.
#[test]
fn the_words_on_the_lags_hold_with_heavy_damping_too() {
    for (name, params) in resonance::model::regimes::audit() {
        let a = Analysis::new(&params);
        let c = Curves::new(&a);
        let d = describe(Figure::Wings, &a, &c, Moment::START);
        let ws = wings(&a);
        let lag = |k: f64| {
            (params.damping * params.omega)
                .atan2(k - params.mass * params.omega * params.omega)
                .to_degrees()
        };
        let (soft, stiff) = (lag(ws[0].stiffness), lag(ws[4].stiffness));
        if params.damping > 0.0 && params.omega > 0.0 && params.force != 0.0 {
            assert_eq!(
                d.paragraph.contains("nearly against it"),
                soft > 150.0,
                "{name}: softest lags {soft}°\n{}",
                d.paragraph
            );
            assert_eq!(
                d.paragraph.contains("nearly in step with it"),
                stiff < 30.0,
                "{name}: stiffest lags {stiff}°"
            );
        }
    }
}
