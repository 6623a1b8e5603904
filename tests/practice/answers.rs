//! Every generated answer checked against an independent path: numerical integration of
//! m·x'' + b·x' + k·x = F0·cos(ωt) by RK4, a golden-section search of A(ω), the residual of
//! the characteristic equation, and formulas written from m, b, k directly rather than
//! through the model's p and ω0.

use num_complex::Complex64;
use resonance::model::Params;
use resonance::practice::{Answer, Category, Question, Rng, Topic, question_on, questions};
use std::f64::consts::PI;

/// Questions of one topic from many seeds, plus that topic's share of a few JSON sets.
fn sample(topic: Topic) -> Vec<Question> {
    let mut out: Vec<Question> = (0..60)
        .map(|i| question_on(topic, &mut Rng::for_item(0xA11CE, i)))
        .collect();
    for seed in 0..4 {
        out.extend(questions(seed, 40).into_iter().filter(|q| q.topic == topic));
    }
    out
}

fn numbers(q: &Question) -> &[f64] {
    match &q.answer {
        Answer::Numbers(v) => v,
        other => panic!("{}: expected numbers, got {other:?}", q.prompt),
    }
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-12)
}

/// The two roots of m r² + b r + k = 0 by the quadratic formula in m, b, k, the faster
/// (more negative, or −i) one second.
fn quadratic_roots(p: &Params) -> [Complex64; 2] {
    let (m, b, k) = (p.mass, p.damping, p.stiffness);
    let disc = b * b - 4.0 * m * k;
    let s = Complex64::new(disc, 0.0).sqrt();
    [(-b + s) / (2.0 * m), (-b - s) / (2.0 * m)]
}

/// The free/forced motion by classical RK4 with a fixed step.
struct Integrator {
    m: f64,
    b: f64,
    k: f64,
    f0: f64,
    w: f64,
}

impl Integrator {
    fn new(p: &Params) -> Integrator {
        Integrator {
            m: p.mass,
            b: p.damping,
            k: p.stiffness,
            f0: p.force,
            w: p.omega,
        }
    }

    fn free(p: &Params) -> Integrator {
        Integrator {
            f0: 0.0,
            ..Integrator::new(p)
        }
    }

    fn accel(&self, t: f64, x: f64, v: f64) -> f64 {
        (self.f0 * (self.w * t).cos() - self.b * v - self.k * x) / self.m
    }

    fn step(&self, t: f64, x: f64, v: f64, h: f64) -> (f64, f64) {
        let (k1x, k1v) = (v, self.accel(t, x, v));
        let (k2x, k2v) = (
            v + 0.5 * h * k1v,
            self.accel(t + 0.5 * h, x + 0.5 * h * k1x, v + 0.5 * h * k1v),
        );
        let (k3x, k3v) = (
            v + 0.5 * h * k2v,
            self.accel(t + 0.5 * h, x + 0.5 * h * k2x, v + 0.5 * h * k2v),
        );
        let (k4x, k4v) = (v + h * k3v, self.accel(t + h, x + h * k3x, v + h * k3v));
        (
            x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x),
            v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v),
        )
    }

    /// A step small against every rate in the problem.
    fn h(&self) -> f64 {
        let fastest = (self.k / self.m)
            .sqrt()
            .max(self.b / self.m)
            .max(self.w)
            .max(1e-3);
        2e-3 / fastest
    }

    /// Samples (t, x) from (x0, v0) at t = 0, h, 2h, … up to `t_end`, with step `h`.
    fn run(&self, x0: f64, v0: f64, t_end: f64, h: f64) -> Vec<(f64, f64)> {
        let n = (t_end / h).ceil() as usize;
        let mut out = Vec::with_capacity(n + 1);
        let (mut x, mut v) = (x0, v0);
        out.push((0.0, x));
        for i in 0..n {
            let t = i as f64 * h;
            (x, v) = self.step(t, x, v, h);
            out.push(((i + 1) as f64 * h, x));
        }
        out
    }
}

/// Zero crossings (linearly interpolated) of sampled x(t).
fn crossings(samples: &[(f64, f64)]) -> Vec<f64> {
    samples
        .windows(2)
        .filter(|w| (w[0].1 > 0.0) != (w[1].1 > 0.0) && w[1].1 != 0.0)
        .map(|w| {
            let ((t0, x0), (t1, x1)) = (w[0], w[1]);
            t0 + (t1 - t0) * x0 / (x0 - x1)
        })
        .collect()
}

/// The slowest decay rate of the free motion, from m, b, k.
fn slowest_rate(p: &Params) -> f64 {
    let (m, b, k) = (p.mass, p.damping, p.stiffness);
    let disc = b * b - 4.0 * m * k;
    if disc <= 0.0 {
        b / (2.0 * m)
    } else {
        2.0 * k / (b + disc.sqrt())
    }
}

/// The steady state measured from the integration: run until the transient is below
/// 1e-9 of its start, then project x(t) on cos ωt and sin ωt over whole periods.
/// Returns (A, φ) with x ≈ A cos(ωt − φ).
fn measured_steady_state(p: &Params) -> (f64, f64) {
    let sim = Integrator::new(p);
    let period = 2.0 * PI / p.omega;
    let per_period = (period / sim.h()).ceil().max(200.0);
    let h = period / per_period;
    let settle = (21.0 / slowest_rate(p) / period).ceil() * period;
    let periods = 4.0;
    let samples = sim.run(p.x0, p.v0, settle + periods * period, h);
    let start = (settle / h).round() as usize;
    let steps = (periods * per_period) as usize;
    let tail = &samples[start..(start + steps + 1).min(samples.len())];
    // Trapezoid rule over whole periods is spectrally accurate for periodic integrands.
    let (mut a, mut c) = (0.0, 0.0);
    for w in tail.windows(2) {
        for &(t, x, weight) in &[(w[0].0, w[0].1, 0.5), (w[1].0, w[1].1, 0.5)] {
            a += weight * h * x * (p.omega * t).cos();
            c += weight * h * x * (p.omega * t).sin();
        }
    }
    let span = periods * period;
    let (a, c) = (2.0 * a / span, 2.0 * c / span);
    (a.hypot(c), c.atan2(a))
}

/// A(ω) = F0 / √((k − mω²)² + (bω)²), from m, b, k.
fn amplitude_formula(p: &Params, w: f64) -> f64 {
    let (m, b, k) = (p.mass, p.damping, p.stiffness);
    p.force.abs() / ((k - m * w * w).powi(2) + (b * w).powi(2)).sqrt()
}

#[test]
fn natural_frequency_is_the_rate_of_the_undamped_free_motion() {
    for q in sample(Topic::NaturalFrequency) {
        let w0 = numbers(&q)[0];
        // Released from x = 1 with no damping, the wing first passes 0 at t = π/(2ω0).
        let undamped = Params {
            damping: 0.0,
            ..q.params
        };
        let sim = Integrator::free(&undamped);
        let h = sim.h();
        let first = crossings(&sim.run(1.0, 0.0, PI / w0, h))[0];
        assert!(
            close(PI / (2.0 * first), w0, 1e-6),
            "{}: {w0} vs {}",
            q.prompt,
            PI / (2.0 * first)
        );
        assert!(close(w0 * w0 * q.params.mass, q.params.stiffness, 1e-12));
    }
}

#[test]
fn damping_case_matches_the_discriminant_and_the_free_motion() {
    let mut seen = Vec::new();
    for q in sample(Topic::DampingCase) {
        let Answer::Category(case) = q.answer else {
            panic!("{}", q.prompt)
        };
        let (m, b, k) = (q.params.mass, q.params.damping, q.params.stiffness);
        let disc = b * b - 4.0 * m * k;
        let expected = if b == 0.0 {
            Category::Undamped
        } else if disc == 0.0 {
            Category::CriticallyDamped
        } else if disc < 0.0 {
            Category::Underdamped
        } else {
            Category::Overdamped
        };
        assert_eq!(case, expected, "{}", q.prompt);
        // Released from x = 1: an oscillating wing crosses zero, the others never do.
        let sim = Integrator::free(&q.params);
        let span = 6.0 * PI / (k / m).sqrt();
        let crosses = !crossings(&sim.run(1.0, 0.0, span, sim.h())).is_empty();
        assert_eq!(
            crosses,
            matches!(case, Category::Undamped | Category::Underdamped),
            "{}",
            q.prompt
        );
        if !seen.contains(&case) {
            seen.push(case);
        }
    }
    assert_eq!(seen.len(), 4, "every case appears: {seen:?}");
}

#[test]
fn roots_solve_the_characteristic_equation() {
    let mut kinds = [false; 3]; // complex, repeated, distinct real
    for q in sample(Topic::Roots) {
        let v = numbers(&q);
        assert_eq!(v.len(), 4);
        let (m, b, k) = (q.params.mass, q.params.damping, q.params.stiffness);
        let r = [Complex64::new(v[0], v[1]), Complex64::new(v[2], v[3])];
        for z in r {
            let residual = (z * z * m + z * b + k).norm();
            let scale = m * z.norm_sqr() + b * z.norm() + k;
            assert!(
                residual <= 1e-9 * scale,
                "{}: residual {residual}",
                q.prompt
            );
        }
        // Vieta: r1 + r2 = −b/m and r1·r2 = k/m.
        assert!(
            (r[0] + r[1] + b / m).norm() <= 1e-9 * (b / m).max(1.0),
            "{}",
            q.prompt
        );
        assert!(
            (r[0] * r[1] - k / m).norm() <= 1e-9 * (k / m),
            "{}",
            q.prompt
        );
        let want = quadratic_roots(&q.params);
        let same = |a: [Complex64; 2], b: [Complex64; 2]| {
            let d = |x: Complex64, y: Complex64| (x - y).norm() <= 1e-6 * y.norm().max(1.0);
            (d(a[0], b[0]) && d(a[1], b[1])) || (d(a[0], b[1]) && d(a[1], b[0]))
        };
        assert!(same(r, want), "{}: {r:?} vs {want:?}", q.prompt);
        let i = if r[0].im != 0.0 {
            0
        } else if r[0] == r[1] {
            1
        } else {
            2
        };
        kinds[i] = true;
    }
    assert_eq!(
        kinds, [true; 3],
        "complex, repeated and distinct real roots all appear"
    );
}

#[test]
fn damped_frequency_is_the_rate_of_the_free_oscillation() {
    let (mut numeric, mut none) = (0, 0);
    for q in sample(Topic::DampedFrequency) {
        let sim = Integrator::free(&q.params);
        let h = sim.h();
        let w0 = (q.params.stiffness / q.params.mass).sqrt();
        match &q.answer {
            Answer::Numbers(v) => {
                numeric += 1;
                let wd = v[0];
                let zeros = crossings(&sim.run(1.0, 0.0, 3.5 * PI / wd, h));
                assert!(zeros.len() >= 3, "{}", q.prompt);
                // Successive zeros of e^(−pt)·cos(ω_d t − δ) are π/ω_d apart.
                let spacing = (zeros[2] - zeros[0]) / 2.0;
                assert!(
                    close(PI / spacing, wd, 1e-5),
                    "{}: {wd} vs {}",
                    q.prompt,
                    PI / spacing
                );
            }
            Answer::Category(c) => {
                none += 1;
                assert_eq!(*c, Category::None);
                let zeros = crossings(&sim.run(1.0, 0.0, 20.0 / w0, h));
                assert!(zeros.is_empty(), "{}: it oscillates", q.prompt);
            }
            Answer::Expression(e) => panic!("{}: a number, not {}", q.prompt, e.text),
        }
    }
    assert!(numeric > 0 && none > 0, "{numeric} numeric, {none} none");
}

/// The maximum of A(ω) on (0, ∞) by golden-section search on [0, 2ω0] (A is unimodal).
fn golden_max(p: &Params) -> f64 {
    let f = |w: f64| amplitude_formula(p, w);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut lo, mut hi) = (0.0, 2.0 * (p.stiffness / p.mass).sqrt());
    for _ in 0..200 {
        let a = hi - g * (hi - lo);
        let b = lo + g * (hi - lo);
        if f(a) < f(b) {
            lo = a;
        } else {
            hi = b;
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn resonant_frequency_maximises_the_amplitude() {
    let (mut peaks, mut none) = (0, 0);
    for q in sample(Topic::ResonantFrequency) {
        let w0 = (q.params.stiffness / q.params.mass).sqrt();
        match &q.answer {
            Answer::Numbers(v) => {
                peaks += 1;
                let found = golden_max(&q.params);
                assert!(
                    close(v[0], found, 1e-6),
                    "{}: {} vs search {found}",
                    q.prompt,
                    v[0]
                );
                assert!(amplitude_formula(&q.params, v[0]) > amplitude_formula(&q.params, 0.0));
            }
            Answer::Category(c) => {
                none += 1;
                assert_eq!(*c, Category::None);
                // No peak: A falls all the way from ω = 0.
                let mut last = amplitude_formula(&q.params, 0.0);
                for i in 1..=600 {
                    let a = amplitude_formula(&q.params, 3.0 * w0 * i as f64 / 600.0);
                    assert!(a < last, "{}: A rises at step {i}", q.prompt);
                    last = a;
                }
            }
            Answer::Expression(e) => panic!("{}: a number, not {}", q.prompt, e.text),
        }
    }
    assert!(peaks > 0 && none > 0, "{peaks} peaks, {none} none");
}

/// x = A cos(ωt − φ) put into an undamped equation leaves no residual.
fn undamped_residual_is_zero(q: &Question, amp: f64, phase: f64) {
    let p = &q.params;
    for t in [0.0, 0.3, 1.1, 2.7] {
        let x = amp * (p.omega * t - phase).cos();
        let xdd = -p.omega * p.omega * x;
        let residual = p.mass * xdd + p.stiffness * x - p.force * (p.omega * t).cos();
        assert!(
            residual.abs() <= 1e-9 * p.force.abs(),
            "{}: residual {residual}",
            q.prompt
        );
    }
}

#[test]
fn amplitude_matches_the_integrated_steady_state() {
    for q in sample(Topic::Amplitude) {
        let amp = numbers(&q)[0];
        if q.params.damping == 0.0 {
            let phase = if q.params.stiffness > q.params.mass * q.params.omega.powi(2) {
                0.0
            } else {
                PI
            };
            undamped_residual_is_zero(&q, amp, phase);
        } else {
            let (measured, _) = measured_steady_state(&q.params);
            assert!(
                close(amp, measured, 1e-5),
                "{}: {amp} vs {measured}",
                q.prompt
            );
        }
    }
}

#[test]
fn phase_matches_the_integrated_steady_state() {
    let mut beyond_omega0 = 0;
    for q in sample(Topic::Phase) {
        let phi = numbers(&q)[0];
        assert!((0.0..=PI).contains(&phi), "{}: φ = {phi}", q.prompt);
        if q.params.mass * q.params.omega.powi(2) > q.params.stiffness {
            beyond_omega0 += 1;
        }
        if q.params.damping == 0.0 {
            undamped_residual_is_zero(&q, amplitude_formula(&q.params, q.params.omega), phi);
        } else {
            let (_, measured) = measured_steady_state(&q.params);
            assert!(
                (phi - measured).abs() < 1e-5,
                "{}: {phi} vs {measured}",
                q.prompt
            );
        }
    }
    assert!(
        beyond_omega0 > 0,
        "some questions drive above ω0, where arctan alone fails"
    );
}

#[test]
fn constants_rebuild_the_integrated_motion() {
    for q in sample(Topic::Constants) {
        let v = numbers(&q);
        let (c1, c2) = (v[0], v[1]);
        let p = &q.params;
        let (m, b, k) = (p.mass, p.damping, p.stiffness);
        // x_p = Re[F0·e^{iωt} / (k − mω² + i·bω)]
        let denom = Complex64::new(k - m * p.omega * p.omega, b * p.omega);
        let xp = |t: f64| (Complex64::new(0.0, p.omega * t).exp() * p.force / denom).re;
        let [r1, r2] = quadratic_roots(p);
        let disc = b * b - 4.0 * m * k;
        let xc = |t: f64| {
            if b == 0.0 {
                let w0 = (k / m).sqrt();
                c1 * (w0 * t).cos() + c2 * (w0 * t).sin()
            } else if disc == 0.0 {
                (c1 + c2 * t) * (r1.re * t).exp()
            } else if disc < 0.0 {
                let (decay, wd) = (r1.re, r1.im.abs());
                (decay * t).exp() * (c1 * (wd * t).cos() + c2 * (wd * t).sin())
            } else {
                // r1 is the slower root.
                c1 * (r1.re * t).exp() + c2 * (r2.re * t).exp()
            }
        };
        let sim = Integrator::new(p);
        let h = sim.h();
        let samples = sim.run(p.x0, p.v0, 5.0, h);
        let scale = samples.iter().fold(0.0f64, |s, &(_, x)| s.max(x.abs()));
        for &t in &[0.0, 0.5, 1.0, 2.0, 5.0] {
            let i = (t / h).round() as usize;
            let (ts, x) = samples[i.min(samples.len() - 1)];
            let rebuilt = xp(ts) + xc(ts);
            assert!(
                (rebuilt - x).abs() <= 1e-6 * scale.max(1e-9),
                "{}: at t = {ts}, c1, c2 give {rebuilt}, the integration {x}",
                q.prompt
            );
        }
    }
}

#[test]
fn quality_factor_is_the_amplification_at_omega0() {
    for q in sample(Topic::QualityFactor) {
        let big_q = numbers(&q)[0];
        let p = &q.params;
        assert!(
            close(big_q * p.damping, (p.stiffness * p.mass).sqrt(), 1e-12),
            "{}",
            q.prompt
        );
        // Driven at ω0, the steady amplitude is Q times the static deflection F0/k.
        let at_w0 = Params {
            omega: (p.stiffness / p.mass).sqrt(),
            ..*p
        };
        let (amp, _) = measured_steady_state(&at_w0);
        assert!(
            close(amp * p.stiffness / p.force, big_q, 1e-5),
            "{}",
            q.prompt
        );
    }
}

#[test]
fn steady_state_is_the_drive_frequency_term_that_survives() {
    for q in sample(Topic::SteadyState) {
        let v = numbers(&q);
        let (amp, w) = (v[0], v[1]);
        let p = &q.params;
        assert!(
            p.damping > 0.0,
            "{}: with no damping nothing dies away",
            q.prompt
        );
        let (measured, _) = measured_steady_state(p);
        assert!(
            close(amp, measured, 1e-5),
            "{}: {amp} vs {measured}",
            q.prompt
        );
        // Long after the start the motion crosses zero every π/ω.
        let sim = Integrator::new(p);
        let h = sim.h();
        let settle = 21.0 / slowest_rate(p);
        let samples = sim.run(p.x0, p.v0, settle + 4.0 * PI / w, h);
        let late: Vec<f64> = crossings(&samples)
            .into_iter()
            .filter(|&t| t > settle)
            .collect();
        assert!(late.len() >= 3, "{}", q.prompt);
        let spacing = (late[2] - late[0]) / 2.0;
        assert!(close(PI / spacing, w, 1e-5), "{}", q.prompt);
    }
}

#[test]
fn every_answer_is_finite_and_every_question_shows_its_numbers() {
    for seed in 0..20 {
        for q in questions(seed, 40) {
            if let Answer::Numbers(v) = &q.answer {
                assert!(v.iter().all(|x| x.is_finite()), "{}: {v:?}", q.prompt);
            }
            assert!(
                q.prompt.contains(&format!("m = {} kg", q.params.mass)),
                "{}",
                q.prompt
            );
            assert!(q.params.force > 0.0);
            assert!((1..=3).contains(&q.hints.len()), "{}", q.prompt);
            assert!(!q.solution.is_empty());
        }
    }
}
