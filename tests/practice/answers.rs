//! Every generated answer checked against an independent path: numerical integration of
//! m·x'' + b·x' + k·x = F0·cos(ωt) by RK4, a golden-section search of A(ω), the residual of
//! the characteristic equation, and formulas written from m, b, k directly rather than
//! through the model's p and ω0.

use num_complex::Complex64;
use resonance::model::Params;
use resonance::practice::{
    Answer, Category, Drive, ExpressionAnswer, Question, Rng, Topic, question_on, questions,
};
use std::f64::consts::PI;

/// Questions of one topic from many seeds, plus that topic's share of a few JSON sets.
pub(crate) fn sample(topic: Topic) -> Vec<Question> {
    let mut out: Vec<Question> = (0..60)
        .map(|i| question_on(topic, &mut Rng::for_item(0xA11CE, i)))
        .collect();
    for seed in 0..4 {
        out.extend(questions(seed, 40).into_iter().filter(|q| q.topic == topic));
    }
    out
}

pub(crate) fn numbers(q: &Question) -> &[f64] {
    match &q.answer {
        Answer::Numbers(v) => v,
        other => panic!("{}: expected numbers, got {other:?}", q.prompt),
    }
}

pub(crate) fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-12)
}

/// The two roots of m r² + b r + k = 0 by the quadratic formula in m, b, k, the faster
/// (more negative, or −i) one second.
pub(crate) fn quadratic_roots(p: &Params) -> [Complex64; 2] {
    let (m, b, k) = (p.mass, p.damping, p.stiffness);
    let disc = b * b - 4.0 * m * k;
    let s = Complex64::new(disc, 0.0).sqrt();
    [(-b + s) / (2.0 * m), (-b - s) / (2.0 * m)]
}

/// The free/forced motion by classical RK4 with a fixed step.
pub(crate) struct Integrator {
    pub(crate) m: f64,
    pub(crate) b: f64,
    pub(crate) k: f64,
    pub(crate) f0: f64,
    pub(crate) w: f64,
    pub(crate) drive: Drive,
}

impl Integrator {
    pub(crate) fn new(p: &Params) -> Integrator {
        Integrator {
            m: p.mass,
            b: p.damping,
            k: p.stiffness,
            f0: p.force,
            w: p.omega,
            drive: Drive::Cos,
        }
    }

    /// The question's own equation: its wing and its drive.
    pub(crate) fn of(q: &Question) -> Integrator {
        Integrator {
            drive: q.drive,
            ..Integrator::new(&q.params)
        }
    }

    fn force(&self, t: f64) -> f64 {
        match self.drive {
            Drive::Cos => self.f0 * (self.w * t).cos(),
            Drive::Sin => self.f0 * (self.w * t).sin(),
            Drive::Constant => self.f0,
        }
    }

    pub(crate) fn free(p: &Params) -> Integrator {
        Integrator {
            f0: 0.0,
            ..Integrator::new(p)
        }
    }

    fn accel(&self, t: f64, x: f64, v: f64) -> f64 {
        (self.force(t) - self.b * v - self.k * x) / self.m
    }

    pub(crate) fn step(&self, t: f64, x: f64, v: f64, h: f64) -> (f64, f64) {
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
    pub(crate) fn h(&self) -> f64 {
        let fastest = (self.k / self.m)
            .sqrt()
            .max(self.b / self.m)
            .max(self.w)
            .max(1e-3);
        2e-3 / fastest
    }

    /// Samples (t, x) from (x0, v0) at t = 0, h, 2h, … up to `t_end`, with step `h`.
    pub(crate) fn run(&self, x0: f64, v0: f64, t_end: f64, h: f64) -> Vec<(f64, f64)> {
        self.run_v(x0, v0, t_end, h)
            .into_iter()
            .map(|(t, x, _)| (t, x))
            .collect()
    }

    /// Samples (t, x, x') from (x0, v0) at t = 0, h, 2h, … up to `t_end`.
    pub(crate) fn run_v(&self, x0: f64, v0: f64, t_end: f64, h: f64) -> Vec<(f64, f64, f64)> {
        let n = (t_end / h).ceil() as usize;
        let mut out = Vec::with_capacity(n + 1);
        let (mut x, mut v) = (x0, v0);
        out.push((0.0, x, v));
        for i in 0..n {
            let t = i as f64 * h;
            (x, v) = self.step(t, x, v, h);
            out.push(((i + 1) as f64 * h, x, v));
        }
        out
    }

    /// (x, x') at each of `times` (increasing, from 0), stepping at most `self.h()`.
    pub(crate) fn at_times(&self, x0: f64, v0: f64, times: &[f64]) -> Vec<(f64, f64)> {
        let (mut t, mut x, mut v) = (0.0, x0, v0);
        let mut out = Vec::with_capacity(times.len());
        for &target in times {
            let span = target - t;
            if span > 0.0 {
                let n = (span / self.h()).ceil().max(1.0);
                let h = span / n;
                for i in 0..n as usize {
                    (x, v) = self.step(t + i as f64 * h, x, v, h);
                }
                t = target;
            }
            out.push((x, v));
        }
        out
    }
}

/// Zero crossings (linearly interpolated) of sampled x(t).
pub(crate) fn crossings(samples: &[(f64, f64)]) -> Vec<f64> {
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
pub(crate) fn amplitude_formula(p: &Params, w: f64) -> f64 {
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

/// The damping case from m r² + b r + k = 0's discriminant b² − 4mk, in m, b, k.
fn case_by_discriminant(p: &Params) -> Category {
    let (m, b, k) = (p.mass, p.damping, p.stiffness);
    let disc = b * b - 4.0 * m * k;
    if b == 0.0 {
        Category::Undamped
    } else if disc == 0.0 {
        Category::CriticallyDamped
    } else if disc < 0.0 {
        Category::Underdamped
    } else {
        Category::Overdamped
    }
}

#[test]
fn damping_case_matches_the_discriminant_and_the_free_motion() {
    let mut seen = Vec::new();
    for q in sample(Topic::DampingCase) {
        let Answer::Category(case) = q.answer else {
            panic!("{}", q.prompt)
        };
        let (m, k) = (q.params.mass, q.params.stiffness);
        assert_eq!(case, case_by_discriminant(&q.params), "{}", q.prompt);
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
    // Lightly damped wings take long to settle: thirty of them are enough.
    for q in sample(Topic::Amplitude).into_iter().take(30) {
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
    // Lightly damped wings take long to settle: thirty of them are enough.
    for q in sample(Topic::Phase).into_iter().take(30) {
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
    // Lightly damped wings take long to settle: thirty of them are enough.
    for q in sample(Topic::QualityFactor).into_iter().take(30) {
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
    // Lightly damped wings take long to settle: thirty of them are enough.
    for q in sample(Topic::SteadyState).into_iter().take(30) {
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
            // The mass is on show, unless it is what the question asks for.
            let mass_asked = q.answer == Answer::Numbers(vec![q.params.mass]);
            assert!(
                mass_asked || q.prompt.contains(&format!("m = {} kg", q.params.mass)),
                "{}",
                q.prompt
            );
            assert!(q.params.force > 0.0);
            assert!((1..=3).contains(&q.hints.len()), "{}", q.prompt);
            assert!(!q.solution.is_empty());
        }
    }
}

// ----- the question types beyond the first ten -----

/// The number written right after `key` in `text` (the first occurrence).
pub(crate) fn number_after(text: &str, key: &str) -> f64 {
    let start = text
        .find(key)
        .unwrap_or_else(|| panic!("no {key:?} in {text}"))
        + key.len();
    let tail: String = text[start..]
        .chars()
        .take_while(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | 'e'))
        .collect();
    let tail = tail.trim_end_matches(['.', 'e']);
    tail.parse()
        .unwrap_or_else(|_| panic!("{tail:?} after {key:?} in {text}"))
}

/// The percentage a prompt states, e.g. 5 for "5%".
pub(crate) fn percent_in(text: &str) -> f64 {
    let at = text.find('%').unwrap_or_else(|| panic!("no % in {text}"));
    let head: String = text[..at]
        .chars()
        .rev()
        .take_while(|c| c.is_ascii_digit() || *c == '.')
        .collect();
    head.chars().rev().collect::<String>().parse().unwrap()
}

fn expression(q: &Question) -> &ExpressionAnswer {
    match &q.answer {
        Answer::Expression(e) => e,
        other => panic!("{}: expected an expression, got {other:?}", q.prompt),
    }
}

/// Least-squares residual of `y` on the span of `basis`, relative to the size of `y`.
fn residual_off_span(y: &[f64], basis: &[Vec<f64>]) -> f64 {
    // Normal equations, by Gram–Schmidt for stability.
    let mut q: Vec<Vec<f64>> = Vec::new();
    for b in basis {
        let mut v = b.clone();
        for u in &q {
            let d: f64 = v.iter().zip(u).map(|(a, b)| a * b).sum();
            v.iter_mut().zip(u).for_each(|(a, b)| *a -= d * b);
        }
        let n = v.iter().map(|a| a * a).sum::<f64>().sqrt();
        if n > 1e-12 {
            q.push(v.iter().map(|a| a / n).collect());
        }
    }
    let mut r = y.to_vec();
    for u in &q {
        let d: f64 = r.iter().zip(u).map(|(a, b)| a * b).sum();
        r.iter_mut().zip(u).for_each(|(a, b)| *a -= d * b);
    }
    let size = y.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-12);
    r.iter().fold(0.0f64, |m, v| m.max(v.abs())) / size
}

/// The two free motions from (1, 0) and (0, 1), sampled at `times`.
fn free_span(q: &Question, times: &[f64]) -> Vec<Vec<f64>> {
    let free = Integrator::free(&q.params);
    [(1.0, 0.0), (0.0, 1.0)]
        .iter()
        .map(|&(x0, v0)| free.at_times(x0, v0, times).iter().map(|s| s.0).collect())
        .collect()
}

/// An expression answer that is one exact solution of the question's equation from its
/// own initial conditions: its values match RK4 of the equation from (x0, v0).
fn values_follow_the_equation(q: &Question, x0: f64, v0: f64) {
    let e = expression(q);
    assert!(e.times.len() >= 20, "{}", q.prompt);
    let sim = Integrator::of(q).at_times(x0, v0, &e.times);
    let scale = e
        .values
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .max(1e-9);
    for ((t, v), (x, _)) in e.times.iter().zip(&e.values).zip(&sim) {
        assert!(
            (v - x).abs() <= 1e-6 * scale,
            "{}: at t = {t} the answer is {v}, the integration {x}",
            q.prompt
        );
    }
}

/// The sampled times cover about two drive periods (or free periods) and the transient.
fn times_cover_the_motion(q: &Question) {
    let e = expression(q);
    let end = e.times.last().copied().unwrap_or(0.0);
    let w = if q.params.omega > 0.0 {
        q.params.omega
    } else {
        (q.params.stiffness / q.params.mass).sqrt()
    };
    assert!(
        end >= 2.0 * 2.0 * PI / w * 0.999,
        "{}: only to {end}",
        q.prompt
    );
    assert!(
        e.times.windows(2).all(|w| w[1] > w[0]),
        "{}: times increase",
        q.prompt
    );
}

#[test]
fn critical_damping_gives_a_double_root_and_the_fastest_return_without_oscillation() {
    let mut asked = [0; 3];
    for q in sample(Topic::CriticalDamping) {
        let x = numbers(&q)[0];
        let (m, b, k) = (q.params.mass, q.params.damping, q.params.stiffness);
        // Put the answer in place of the unknown: the discriminant of m r² + b r + k vanishes.
        let (mm, bb, kk, i) = if q.prompt.contains("value of b") {
            (m, x, k, 0)
        } else if q.prompt.contains("what mass") {
            (x, b, k, 1)
        } else {
            assert!(q.prompt.contains("What stiffness"), "{}", q.prompt);
            (m, b, x, 2)
        };
        asked[i] += 1;
        assert!(
            (bb * bb - 4.0 * mm * kk).abs() <= 1e-9 * bb * bb,
            "{}: {x}",
            q.prompt
        );
        // Released from x = 1, the wing never crosses zero; with 10% less damping it does.
        let wing = Params {
            mass: mm,
            damping: bb,
            stiffness: kk,
            ..q.params
        };
        let span = 12.0 * PI / (kk / mm).sqrt();
        let sim = Integrator::free(&wing);
        assert!(crossings(&sim.run(1.0, 0.0, span, sim.h())).is_empty());
        let lighter = Integrator::free(&Params {
            damping: 0.9 * bb,
            ..wing
        });
        assert!(!crossings(&lighter.run(1.0, 0.0, span, lighter.h())).is_empty());
    }
    assert!(
        asked.iter().all(|&n| n > 0),
        "b, m and k all asked: {asked:?}"
    );
}

/// The smallest b for which `amp(b) ≤ bound`, by bisection (amp falls as b grows).
fn bisect_b(amp: impl Fn(f64) -> f64, bound: f64, hi: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, hi);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if amp(mid) > bound {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn design_damping_is_the_least_b_that_keeps_the_amplitude_under_the_bound() {
    let (mut at_omega, mut at_peak) = (0, 0);
    for q in sample(Topic::DesignDamping).into_iter().take(30) {
        let b = numbers(&q)[0];
        let key = if q.prompt.contains("exceeds ") {
            "exceeds "
        } else {
            "exceed "
        };
        let bound = number_after(&q.prompt, key);
        let p = q.params;
        let found = if q.prompt.contains("whatever ω") {
            at_peak += 1;
            bisect_b(
                |b| {
                    let wing = Params { damping: b, ..p };
                    amplitude_formula(&wing, golden_max(&wing))
                },
                bound,
                4.0 * (p.mass * p.stiffness).sqrt(),
            )
        } else {
            at_omega += 1;
            bisect_b(
                |b| amplitude_formula(&Params { damping: b, ..p }, p.omega),
                bound,
                4.0 * (p.mass * p.stiffness).sqrt() + p.force / (bound * p.omega),
            )
        };
        assert!(close(b, found, 1e-6), "{}: {b} vs {found}", q.prompt);
        // The simulated wing with that damper stays at the bound; 3% less and it exceeds it.
        let drive = if q.prompt.contains("whatever ω") {
            golden_max(&Params { damping: b, ..p })
        } else {
            p.omega
        };
        let (amp, _) = measured_steady_state(&Params {
            damping: b,
            omega: drive,
            ..p
        });
        assert!(close(amp, bound, 1e-4), "{}: {amp} vs {bound}", q.prompt);
        let (over, _) = measured_steady_state(&Params {
            damping: 0.97 * b,
            omega: drive,
            ..p
        });
        assert!(over > bound, "{}", q.prompt);
    }
    assert!(
        at_omega > 0 && at_peak > 0,
        "{at_omega} at ω, {at_peak} at the peak"
    );
}

#[test]
fn period_is_the_time_between_crossings_of_the_free_motion() {
    for q in sample(Topic::Period) {
        let t = numbers(&q)[0];
        let sim = Integrator::free(&q.params);
        let zeros = crossings(&sim.run(1.0, 0.0, 2.5 * t, sim.h()));
        assert!(zeros.len() >= 3, "{}", q.prompt);
        let measured = zeros[2] - zeros[0];
        assert!(close(t, measured, 1e-5), "{}: {t} vs {measured}", q.prompt);
    }
}

#[test]
fn frequency_in_hertz_counts_cycles_per_second() {
    let (mut natural, mut damped) = (0, 0);
    for q in sample(Topic::FrequencyHz) {
        let f = numbers(&q)[0];
        let undamped = q.prompt.contains("undamped")
            || q.prompt.contains("removed")
            || q.prompt.contains("without its damper");
        let wing = if undamped {
            natural += 1;
            Params {
                damping: 0.0,
                ..q.params
            }
        } else {
            damped += 1;
            q.params
        };
        let sim = Integrator::free(&wing);
        let zeros = crossings(&sim.run(1.0, 0.0, 2.5 / f, sim.h()));
        let cycles_per_second = 1.0 / (zeros[2] - zeros[0]);
        assert!(
            close(f, cycles_per_second, 1e-5),
            "{}: {f} vs {cycles_per_second}",
            q.prompt
        );
    }
    assert!(
        natural > 0 && damped > 0,
        "{natural} natural, {damped} damped"
    );
}

/// Heights of the local maxima of x(t) (refined by a parabola through three samples).
pub(crate) fn maxima(samples: &[(f64, f64)]) -> Vec<f64> {
    samples
        .windows(3)
        .filter(|w| w[1].1 > w[0].1 && w[1].1 >= w[2].1 && w[1].1 > 0.0)
        .map(|w| {
            let (a, b, c) = (w[0].1, w[1].1, w[2].1);
            let d = a - 2.0 * b + c;
            if d == 0.0 {
                b
            } else {
                b - (a - c) * (a - c) / (8.0 * d)
            }
        })
        .collect()
}

#[test]
fn log_decrement_matches_successive_peaks_of_the_free_motion() {
    let mut forms = [0; 3];
    for q in sample(Topic::LogDecrement) {
        let x = numbers(&q)[0];
        let sim = Integrator::free(&q.params);
        let (m, b, k) = (q.params.mass, q.params.damping, q.params.stiffness);
        let wd = (4.0 * m * k - b * b).sqrt() / (2.0 * m);
        let peaks = maxima(&sim.run(1.0, 0.0, 3.5 * 2.0 * PI / wd, sim.h() / 4.0));
        assert!(peaks.len() >= 3, "{}", q.prompt);
        let ratio = peaks[2] / peaks[1];
        if q.prompt.contains("unknown constant b") {
            forms[2] += 1;
            // The damper found makes each swing the stated fraction of the last.
            let stated = if q.prompt.contains('%') {
                percent_in(&q.prompt) / 100.0
            } else if q.prompt.contains("x_(n+1)/x_n = ") {
                number_after(&q.prompt, "x_(n+1)/x_n = ")
            } else {
                number_after(&q.prompt, "each maximum is ")
            };
            assert!(close(b, x, 1e-12), "{}", q.prompt);
            assert!(
                close(ratio, stated, 1e-5),
                "{}: {ratio} vs {stated}",
                q.prompt
            );
        } else if q.prompt.contains("decrement") {
            forms[1] += 1;
            assert!(
                close(x, (1.0 / ratio).ln(), 1e-5),
                "{}: {x} vs {ratio}",
                q.prompt
            );
        } else {
            forms[0] += 1;
            assert!(close(x, ratio, 1e-5), "{}: {x} vs {ratio}", q.prompt);
        }
    }
    assert!(forms.iter().all(|&n| n > 0), "every form asked: {forms:?}");
}

/// The envelope of a free underdamped motion from its state: with p = b/2m and
/// ω_d² = k/m − p², x = R e^(−pt) cos(ω_d t − δ) has R e^(−pt) = √(x² + ((x' + p x)/ω_d)²).
fn envelope_of(p: &Params, x: f64, v: f64) -> f64 {
    let (m, b, k) = (p.mass, p.damping, p.stiffness);
    let rate = b / (2.0 * m);
    let wd = (k / m - rate * rate).sqrt();
    x.hypot((v + rate * x) / wd)
}

#[test]
fn settling_time_is_when_the_integrated_transient_envelope_falls_below_the_fraction() {
    let (mut free, mut driven) = (0, 0);
    for q in sample(Topic::SettlingTime).into_iter().take(40) {
        let t = numbers(&q)[0];
        let f = percent_in(&q.prompt) / 100.0;
        let p = q.params;
        let (m, b, k) = (p.mass, p.damping, p.stiffness);
        let h = Integrator::new(&p).h();
        let first_below = |samples: &[(f64, f64)], level: f64| {
            samples
                .iter()
                .find(|&&(_, e)| e <= level)
                .map(|&(t, _)| t)
                .unwrap_or(f64::INFINITY)
        };
        let found = if q.prompt.contains("transient is x_c") {
            driven += 1;
            // The transient = the integrated motion minus x_p = Re[F0 e^{iωt}/(k − mω² + ibω)].
            let denom = Complex64::new(k - m * p.omega * p.omega, b * p.omega);
            let z = |t: f64| Complex64::new(0.0, p.omega * t).exp() * p.force / denom;
            let sim = Integrator::new(&p).run_v(p.x0, p.v0, 1.5 * t, h);
            let env: Vec<(f64, f64)> = sim
                .iter()
                .map(|&(t, x, v)| {
                    let xp = z(t);
                    let vp = xp * Complex64::new(0.0, p.omega);
                    (t, envelope_of(&p, x - xp.re, v - vp.re))
                })
                .collect();
            first_below(&env, f * amplitude_formula(&p, p.omega))
        } else {
            free += 1;
            let sim = Integrator::free(&p).run_v(1.0, 0.0, 1.5 * t, h);
            let start = envelope_of(&p, 1.0, 0.0);
            let env: Vec<(f64, f64)> = sim
                .iter()
                .map(|&(t, x, v)| (t, envelope_of(&p, x, v)))
                .collect();
            first_below(&env, f * start)
        };
        assert!(
            (found - t).abs() <= 2.0 * h + 1e-6 * t,
            "{}: {t} vs scan {found}",
            q.prompt
        );
    }
    assert!(free > 0 && driven > 0, "{free} free, {driven} driven");
}

#[test]
fn peak_amplitude_is_the_maximum_of_the_amplitude_curve() {
    for (i, q) in sample(Topic::PeakAmplitude).into_iter().enumerate() {
        let peak = numbers(&q)[0];
        let found = amplitude_formula(&q.params, golden_max(&q.params));
        assert!(close(peak, found, 1e-9), "{}: {peak} vs {found}", q.prompt);
        if i < 8 {
            let at = Params {
                omega: golden_max(&q.params),
                ..q.params
            };
            let (amp, _) = measured_steady_state(&at);
            assert!(close(peak, amp, 1e-4), "{}: {peak} vs {amp}", q.prompt);
        }
    }
}

/// ∫ g(t, x, x') dt over one period of the integrated steady motion (trapezoid rule,
/// spectrally accurate for a periodic integrand).
fn steady_cycle_integral(q: &Question, g: impl Fn(f64, f64, f64) -> f64) -> f64 {
    let p = &q.params;
    let sim = Integrator::of(q);
    let period = 2.0 * PI / p.omega;
    let n = (period / sim.h()).ceil().max(400.0);
    let h = period / n;
    let settle = (21.0 / slowest_rate(p) / period).ceil() * period;
    let samples = sim.run_v(p.x0, p.v0, settle + period, h);
    let start = (settle / h).round() as usize;
    let tail = &samples[start..(start + n as usize + 1).min(samples.len())];
    tail.windows(2)
        .map(|w| 0.5 * h * (g(w[0].0, w[0].1, w[0].2) + g(w[1].0, w[1].1, w[1].2)))
        .sum()
}

#[test]
fn energy_per_cycle_is_what_the_damper_takes_in_one_integrated_period() {
    for q in sample(Topic::EnergyPerCycle).into_iter().take(30) {
        let e = numbers(&q)[0];
        let b = q.params.damping;
        let measured = steady_cycle_integral(&q, |_, _, v| b * v * v);
        assert!(close(e, measured, 1e-4), "{}: {e} vs {measured}", q.prompt);
    }
}

/// The mean power the drive F0 cos ωt supplies in the integrated steady state.
fn measured_power(q: &Question) -> f64 {
    let (f0, w) = (q.params.force, q.params.omega);
    steady_cycle_integral(q, |t, _, v| f0 * (w * t).cos() * v) * w / (2.0 * PI)
}

#[test]
fn average_power_is_the_integrated_drive_power_and_peaks_at_omega0() {
    let mut forms = [0; 3];
    for q in sample(Topic::AveragePower).into_iter().take(36) {
        let x = numbers(&q)[0];
        let p = q.params;
        let w0 = (p.stiffness / p.mass).sqrt();
        let asks_omega = ["At what drive frequency", "For which ω", "Find the ω"]
            .iter()
            .any(|s| q.prompt.contains(s));
        let asks_max = ["largest mean power", "maximum, over all", "greatest power"]
            .iter()
            .any(|s| q.prompt.contains(s));
        // P(ω) = ½bω²A(ω)², searched over ω by golden section.
        let power = |w: f64| 0.5 * p.damping * w * w * amplitude_formula(&p, w).powi(2);
        let g = (5f64.sqrt() - 1.0) / 2.0;
        let (mut lo, mut hi) = (0.0, 3.0 * w0);
        for _ in 0..200 {
            let a = hi - g * (hi - lo);
            let b = lo + g * (hi - lo);
            if power(a) < power(b) {
                lo = a;
            } else {
                hi = b;
            }
        }
        let best = 0.5 * (lo + hi);
        let at = |w: f64| {
            measured_power(&Question {
                params: Params { omega: w, ..p },
                ..q.clone()
            })
        };
        if asks_omega {
            forms[1] += 1;
            assert!(close(x, best, 1e-6), "{}: {x} vs search {best}", q.prompt);
            assert!(close(x, w0, 1e-9), "{}: ω0 exactly", q.prompt);
            // Simulated, ω0 takes in more power than ω_r, where the amplitude peaks.
            let wr = golden_max(&p);
            assert!(at(x) > at(wr), "{}", q.prompt);
        } else if asks_max {
            forms[2] += 1;
            assert!(
                close(x, at(best), 1e-4),
                "{}: {x} vs {}",
                q.prompt,
                at(best)
            );
        } else {
            forms[0] += 1;
            assert!(close(x, measured_power(&q), 1e-4), "{}", q.prompt);
            // The drive's power is the damper's.
            let b = p.damping;
            let damper = steady_cycle_integral(&q, |_, _, v| b * v * v) * p.omega / (2.0 * PI);
            assert!(close(x, damper, 1e-4), "{}", q.prompt);
        }
    }
    assert!(forms.iter().all(|&n| n > 0), "every form asked: {forms:?}");
}

#[test]
fn pure_resonance_grows_linearly_as_integrated() {
    let mut forms = [0; 3];
    for q in sample(Topic::PureResonance) {
        let p = q.params;
        assert_eq!(p.damping, 0.0);
        let w0 = (p.stiffness / p.mass).sqrt();
        assert!(close(p.omega, w0, 1e-12), "{}: driven at ω0", q.prompt);
        let sim = Integrator::new(&p);
        match &q.answer {
            Answer::Expression(_) => {
                forms[1] += 1;
                // From rest the motion is x_p alone (x_p(0) = x_p'(0) = 0).
                values_follow_the_equation(&q, 0.0, 0.0);
                times_cover_the_motion(&q);
                assert!(expression(&q).basis.is_empty());
            }
            Answer::Numbers(v) if q.prompt.contains("rate") || q.prompt.contains("grows like") => {
                forms[0] += 1;
                // Peaks of the motion from rest lie on the line c·t.
                let samples = sim.run(0.0, 0.0, 20.0 * PI / w0, sim.h() / 4.0);
                let late = samples.len() / 2;
                let (t, x) = samples[late..].iter().fold((0.0, 0.0f64), |b, &(t, x)| {
                    if x.abs() > b.1.abs() { (t, x) } else { b }
                });
                assert!(
                    close(v[0], x.abs() / t, 2e-3),
                    "{}: {} vs {}",
                    q.prompt,
                    v[0],
                    x.abs() / t
                );
            }
            Answer::Numbers(v) => {
                forms[2] += 1;
                let l = ["reach ", "swings ", "reaches "]
                    .iter()
                    .find(|k| q.prompt.contains(*k))
                    .map(|k| number_after(&q.prompt, k))
                    .unwrap_or_else(|| panic!("no distance in {}", q.prompt));
                // The integrated swing reaches L within the last period before t.
                let t = v[0];
                let samples = sim.run(0.0, 0.0, t, sim.h());
                let biggest = samples.iter().fold(0.0f64, |m, s| m.max(s.1.abs()));
                let period = 2.0 * PI / w0;
                assert!(
                    biggest <= l * (1.0 + 1e-3) && biggest >= l * (1.0 - period / t) * (1.0 - 1e-3),
                    "{}: {biggest} by t = {t}",
                    q.prompt
                );
            }
            Answer::Category(_) => panic!("{}", q.prompt),
        }
    }
    assert!(forms.iter().all(|&n| n > 0), "every form asked: {forms:?}");
}

#[test]
fn general_solution_is_a_particular_solution_plus_the_free_span() {
    for q in sample(Topic::GeneralSolution) {
        let e = expression(&q);
        times_cover_the_motion(&q);
        assert_eq!(e.basis.len(), 2, "{}", q.prompt);
        // Each basis function solves the unforced equation: it lies in the span of the two
        // integrated free motions.
        let span = free_span(&q, &e.times);
        for b in &e.basis {
            assert!(residual_off_span(b, &span) < 1e-6, "{}", q.prompt);
        }
        // Values minus the integrated forced motion from rest is a free motion.
        let sim = Integrator::of(&q).at_times(0.0, 0.0, &e.times);
        let diff: Vec<f64> = e.values.iter().zip(&sim).map(|(v, s)| v - s.0).collect();
        assert!(residual_off_span(&diff, &e.basis) < 1e-6, "{}", q.prompt);
        for c in ["A", "B"] {
            assert!(
                e.text.contains(c),
                "{}: free constants in {}",
                q.prompt,
                e.text
            );
        }
    }
}

/// x_p is the bounded steady motion: the integrated motion minus it is free, and it is a
/// pure oscillation at the drive frequency.
fn is_the_steady_response(q: &Question) {
    let e = expression(q);
    assert!(e.basis.is_empty());
    times_cover_the_motion(q);
    let sim = Integrator::of(q).at_times(0.0, 0.0, &e.times);
    let diff: Vec<f64> = e.values.iter().zip(&sim).map(|(v, s)| v - s.0).collect();
    assert!(
        residual_off_span(&diff, &free_span(q, &e.times)) < 1e-6,
        "{}",
        q.prompt
    );
    let w = q.params.omega;
    let waves: Vec<Vec<f64>> = vec![
        e.times.iter().map(|t| (w * t).cos()).collect(),
        e.times.iter().map(|t| (w * t).sin()).collect(),
    ];
    assert!(residual_off_span(&e.values, &waves) < 1e-9, "{}", q.prompt);
}

#[test]
fn particular_solution_is_the_steady_response_of_the_integrated_equation() {
    for q in sample(Topic::ParticularSolution) {
        is_the_steady_response(&q);
    }
}

#[test]
fn ivp_solution_is_the_integrated_motion_from_the_initial_conditions() {
    for q in sample(Topic::IvpSolution) {
        let p = q.params;
        values_follow_the_equation(&q, p.x0, p.v0);
        times_cover_the_motion(&q);
    }
}

#[test]
fn sine_drive_answers_follow_the_sine_driven_equation() {
    let mut forms = [0; 3];
    for q in sample(Topic::SineDrive) {
        assert_eq!(q.drive, Drive::Sin);
        match &q.answer {
            Answer::Expression(_) if q.prompt.contains("x(0) =") => {
                forms[2] += 1;
                values_follow_the_equation(&q, q.params.x0, q.params.v0);
            }
            Answer::Expression(_) => {
                forms[0] += 1;
                is_the_steady_response(&q);
                let e = expression(&q);
                let sim = Integrator::of(&q).at_times(0.0, 0.0, &e.times);
                let scale = e.values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                if q.params.damping > 0.0 {
                    // A cosine-driven x_p would differ from the integrated sine motion by
                    // more than a free motion.
                    let cos_like: Vec<f64> = e
                        .times
                        .iter()
                        .map(|t| (q.params.omega * t).cos() * scale)
                        .collect();
                    let diff: Vec<f64> = cos_like.iter().zip(&sim).map(|(v, s)| v - s.0).collect();
                    assert!(residual_off_span(&diff, &free_span(&q, &e.times)) > 1e-3);
                }
            }
            Answer::Numbers(v) => {
                forms[1] += 1;
                if q.params.damping > 0.0 {
                    let e = steady_cycle_integral(&q, |_, x, _| x * x);
                    // ⟨x²⟩ over a period is A²/2.
                    let amp = (2.0 * e * q.params.omega / (2.0 * PI)).sqrt();
                    assert!(close(v[0], amp, 1e-4), "{}: {} vs {amp}", q.prompt, v[0]);
                } else {
                    assert!(close(
                        v[0],
                        amplitude_formula(&q.params, q.params.omega),
                        1e-12
                    ));
                }
            }
            Answer::Category(_) => panic!("{}", q.prompt),
        }
    }
    assert!(forms.iter().all(|&n| n > 0), "every form asked: {forms:?}");
}

#[test]
fn constant_drive_answers_follow_the_loaded_equation() {
    let mut forms = [0; 3];
    for q in sample(Topic::ConstantDrive) {
        assert_eq!(q.drive, Drive::Constant);
        let p = q.params;
        let sim = Integrator::of(&q);
        match &q.answer {
            Answer::Expression(_) => {
                forms[1] += 1;
                values_follow_the_equation(&q, p.x0, p.v0);
                times_cover_the_motion(&q);
            }
            Answer::Numbers(v)
                if q.prompt.contains("overshoots")
                    || q.prompt.contains("maximum")
                    || q.prompt.contains("dip") =>
            {
                forms[2] += 1;
                let w0 = (p.stiffness / p.mass).sqrt();
                let samples = sim.run(0.0, 0.0, 4.0 * PI / w0, sim.h() / 4.0);
                let biggest = samples.iter().fold(0.0f64, |m, s| m.max(s.1));
                assert!(
                    close(v[0], biggest, 1e-5),
                    "{}: {} vs {biggest}",
                    q.prompt,
                    v[0]
                );
            }
            Answer::Numbers(v) => {
                forms[0] += 1;
                // Long after the load goes on, the wing rests where it settled.
                let settle = 30.0 / slowest_rate(&p);
                let samples = sim.run(0.0, 0.0, settle, sim.h());
                let last = samples.last().map(|s| s.1).unwrap_or(f64::NAN);
                assert!(close(v[0], last, 1e-6), "{}: {} vs {last}", q.prompt, v[0]);
            }
            Answer::Category(_) => panic!("{}", q.prompt),
        }
    }
    assert!(forms.iter().all(|&n| n > 0), "every form asked: {forms:?}");
}

#[test]
fn regime_from_solution_reads_the_case_off_the_shape_of_the_solution() {
    let mut seen = Vec::new();
    for q in sample(Topic::RegimeFromSolution) {
        let Answer::Category(case) = q.answer else {
            panic!("{}", q.prompt)
        };
        assert_eq!(case, case_by_discriminant(&q.params), "{}", q.prompt);
        // Read the printed solution as a student would.
        let shown = q.prompt.split("x(t) = ").nth(1).unwrap_or("");
        let shown = shown.split(".\n").next().unwrap_or(shown);
        let exps = shown.matches("e^(").count();
        let by_eye = if [" t)", "+ t)", "- t)"].iter().any(|p| shown.contains(p)) {
            Category::CriticallyDamped
        } else if exps >= 2 {
            Category::Overdamped
        } else if exps == 1 {
            Category::Underdamped
        } else {
            Category::Undamped
        };
        assert_eq!(case, by_eye, "{}", q.prompt);
        if !seen.contains(&case) {
            seen.push(case);
        }
    }
    assert_eq!(seen.len(), 4, "every case appears: {seen:?}");
}

// ----- realistic wings, phrasings, traps -----

/// Questions of every topic from many seeds.
fn many() -> Vec<Question> {
    let mut out: Vec<Question> = (0..12)
        .flat_map(|s| questions(s, 2 * Topic::SINGLE.len()))
        .collect();
    for t in Topic::SINGLE {
        out.extend((0..40).map(|i| question_on(t, &mut Rng::for_item(0xBEEF, i))));
    }
    out
}

/// The steady amplitude the question's wing is driven to, where it has one.
fn driven_amplitude(q: &Question) -> Option<f64> {
    let p = &q.params;
    if p.force == 0.0
        || (p.damping == 0.0
            && (p.mass * p.omega * p.omega - p.stiffness).abs() <= 1e-9 * p.stiffness)
    {
        return None;
    }
    Some(amplitude_formula(p, p.omega))
}

#[test]
fn wings_are_realistic() {
    let qs = many();
    let (mut light, mut critical, mut over, mut undamped, mut total) = (0, 0, 0, 0, 0);
    let mut amps = Vec::new();
    // A range question's wing stands on the boundary it asks for (critical damping, or
    // the last b with a peak), not a wing a student would meet.
    for q in qs.iter().filter(|q| q.topic != Topic::ParameterRange) {
        let p = &q.params;
        assert!(
            (100.0..=5000.0).contains(&p.mass),
            "{}: m = {}",
            q.prompt,
            p.mass
        );
        let zeta = p.damping / (2.0 * (p.mass * p.stiffness).sqrt());
        total += 1;
        if p.damping == 0.0 {
            undamped += 1;
        } else if (zeta - 1.0).abs() < 1e-9 {
            critical += 1;
        } else if zeta > 1.0 {
            over += 1;
        } else if (0.02..=0.5).contains(&zeta) {
            light += 1;
        }
        if let Some(a) = driven_amplitude(q) {
            amps.push(a);
        }
    }
    let share = |n: usize| n as f64 / total as f64;
    assert!(share(light) >= 0.65, "ζ in 0.02–0.5: {light}/{total}");
    for (name, n) in [
        ("critical", critical),
        ("over", over),
        ("undamped", undamped),
    ] {
        assert!(n > 0, "{name} wings appear");
        assert!(share(n) < 0.2, "{name}: {n}/{total}");
    }
    assert!(share(critical + over + undamped) < 0.35);
    // Steady amplitudes of millimetres to tens of centimetres.
    let within = amps.iter().filter(|&&a| (0.001..=0.5).contains(&a)).count();
    assert!(
        within as f64 >= 0.95 * amps.len() as f64,
        "{within} of {} amplitudes in 1 mm – 50 cm",
        amps.len()
    );
    assert!(amps.iter().all(|&a| a < 2.0), "no amplitude of metres");
}

#[test]
fn none_is_the_answer_to_at_most_a_quarter_of_any_topic() {
    for t in Topic::SINGLE {
        let qs: Vec<Question> = (0..200)
            .map(|i| question_on(t, &mut Rng::for_item(0x0D0E, i)))
            .collect();
        let none = qs
            .iter()
            .filter(|q| q.answer == Answer::Category(Category::None))
            .count();
        assert!(
            none * 4 <= qs.len(),
            "{}: none {none} of {}",
            t.id(),
            qs.len()
        );
    }
}

/// The relative distance of a trap from the answer, computed here independently: the
/// largest relative difference of the parts (roots in the nearer order, constants on the
/// scale of the larger).
fn distance(q: &Question, trap: &Answer) -> f64 {
    match (&q.answer, trap) {
        (Answer::Category(a), Answer::Category(b)) if a == b => 0.0,
        (Answer::Numbers(e), Answer::Numbers(t)) if q.topic == Topic::Roots => {
            let z = |v: &[f64], i: usize| Complex64::new(v[2 * i], v[2 * i + 1]);
            let d = |a: Complex64, b: Complex64| (a - b).norm() / b.norm();
            let same = d(z(t, 0), z(e, 0)).max(d(z(t, 1), z(e, 1)));
            let swapped = d(z(t, 0), z(e, 1)).max(d(z(t, 1), z(e, 0)));
            same.min(swapped)
        }
        (Answer::Numbers(e), Answer::Numbers(t)) => {
            assert_eq!(e.len(), t.len(), "{}", q.prompt);
            // The constants of x_c on the scale of the larger; A and ω each on its own.
            let big = if q.topic == Topic::Constants {
                e.iter().fold(0.0f64, |m, x| m.max(x.abs()))
            } else {
                0.0
            };
            e.iter()
                .zip(t)
                .map(|(e, t)| (t - e).abs() / e.abs().max(0.1 * big))
                .fold(0.0, f64::max)
        }
        // Functions of t: the largest difference on the samples, on the answer's scale;
        // for a family, of its free functions too (each on its own scale).
        (Answer::Expression(e), Answer::Expression(t)) => {
            assert_eq!(e.times, t.times, "{}", q.prompt);
            let big = e.values.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let values = e
                .values
                .iter()
                .zip(&t.values)
                .map(|(a, b)| (a - b).abs() / big)
                .fold(0.0, f64::max);
            let free = e
                .basis
                .iter()
                .zip(&t.basis)
                .map(|(u, w)| {
                    let s = u.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                    u.iter()
                        .zip(w)
                        .map(|(a, b)| (a - b).abs() / s)
                        .fold(0.0, f64::max)
                })
                .fold(0.0, f64::max);
            values.max(free)
        }
        _ => 1.0,
    }
}

#[test]
fn every_trap_is_clear_of_the_answer() {
    let mut named = std::collections::BTreeSet::new();
    for q in many() {
        for t in &q.traps {
            let d = distance(&q, &t.answer);
            // A rounded intermediate is a rounding: near the answer is where it is.
            if t.misconception == Some(resonance::practice::Misconception::RoundedIntermediate) {
                assert!(d > 0.0, "{}: {}", q.prompt, t.explanation);
                named.insert("rounded_intermediate");
                continue;
            }
            // A family's own traps are more than 2% away (the wing is redrawn until they
            // are); the common slips more than twice the tolerance.
            assert!(
                d > 0.01,
                "{}\ntrap {:?} ({}) is {d} from {:?}",
                q.prompt,
                t.answer,
                t.explanation,
                q.answer
            );
            assert!(!t.explanation.is_empty() && !t.explanation.contains('\n'));
            if let Some(m) = t.misconception {
                named.insert(m.id());
            }
        }
    }
    for id in [
        "natural_for_resonant",
        "damped_for_resonant",
        "natural_for_damped",
        "resonant_for_natural",
        "b_over_m_for_p",
        "forgot_mass",
        "sign",
        "hertz",
        "degrees_radians",
        "arctan_quadrant",
        "squared",
        "swapped_constants",
        "phase_lead",
        "initial_conditions_on_cf",
        "transient_dropped",
        "missing_half",
        "static_for_amplitude",
        "energy_for_power",
        "rule_of_thumb",
        "rounded_intermediate",
    ] {
        assert!(named.contains(id), "some trap is tagged {id}: {named:?}");
    }
}

#[test]
fn every_topic_is_asked_in_at_least_three_ways() {
    for t in Topic::SINGLE {
        let mut asks = std::collections::BTreeSet::new();
        for i in 0..60 {
            let q = question_on(t, &mut Rng::for_item(0xF00D, i));
            // The wording, with the numbers taken out.
            let words: String = q
                .prompt
                .chars()
                .map(|c| if c.is_ascii_digit() { '#' } else { c })
                .collect();
            asks.insert(words.lines().last().unwrap_or("").to_string());
        }
        assert!(asks.len() >= 3, "{}: {asks:#?}", t.id());
    }
}

/// The `constants` prompt's numbers, read back from its text: x_p = A cos(ωt − φ) and the
/// basis rates. Working exactly from them gives c1, c2 within the 0.5% tolerance.
#[test]
fn constants_worked_from_the_printed_numbers_are_marked_right() {
    for i in 0..600 {
        let q = question_on(Topic::Constants, &mut Rng::for_item(0xC0C0, i));
        let p = q.params;
        let text = &q.prompt;
        let xp = text
            .split("x_p(t) = ")
            .nth(1)
            .unwrap_or_else(|| panic!("{text}"));
        let amp = number_after(xp, "");
        let w = number_after(xp, "cos(");
        assert_eq!(w, p.omega, "{text}");
        let phi = if xp.split(')').next().unwrap_or("").contains("t - ") {
            number_after(xp, "t - ")
        } else {
            0.0
        };
        for v in [p.x0, p.v0] {
            assert!(text.contains(&format!("= {v} m")), "{text}: {v}");
        }
        let (y0, y1) = (p.x0 - amp * phi.cos(), p.v0 - amp * w * phi.sin());
        let (c1, c2) = if text.contains("ω_d = ") {
            let (rate, wd) = (
                number_after(text, "with p = "),
                number_after(text, "ω_d = "),
            );
            (y0, (y1 + rate * y0) / wd)
        } else if text.contains("r1 = ") {
            let (r1, r2) = (number_after(text, "r1 = "), number_after(text, "r2 = "));
            ((y1 - r2 * y0) / (r1 - r2), (r1 * y0 - y1) / (r1 - r2))
        } else if text.contains("with p = ") {
            (y0, y1 + number_after(text, "with p = ") * y0)
        } else {
            (y0, y1 / number_after(text, "with ω0 = "))
        };
        let e = numbers(&q);
        let floor = 0.1 * e[0].abs().max(e[1].abs());
        for (got, want) in [(c1, e[0]), (c2, e[1])] {
            assert!(
                (got - want).abs() <= 0.005 * want.abs().max(floor),
                "{text}\nworked {c1}, {c2} vs {e:?}"
            );
        }
    }
}

/// A small reader for the expressions the generator writes (numbers, t, A, B, e^(…),
/// cos, sin, + − · /, brackets, implicit products), written here so the check does not
/// go through the program's own parser or formatter.
struct Reader<'a> {
    s: &'a [u8],
    i: usize,
    t: f64,
    free: f64,
}

impl Reader<'_> {
    fn eval(text: &str, t: f64, free: f64) -> f64 {
        let mut r = Reader {
            s: text.as_bytes(),
            i: 0,
            t,
            free,
        };
        let v = r.sum();
        r.space();
        assert_eq!(r.i, r.s.len(), "unread: {:?} in {text}", &text[r.i..]);
        v
    }
    fn space(&mut self) {
        while self.s.get(self.i) == Some(&b' ') {
            self.i += 1;
        }
    }
    fn peek(&mut self) -> Option<u8> {
        self.space();
        self.s.get(self.i).copied()
    }
    fn sum(&mut self) -> f64 {
        let mut v = self.product();
        while let Some(c @ (b'+' | b'-')) = self.peek() {
            self.i += 1;
            let w = self.product();
            v = if c == b'+' { v + w } else { v - w };
        }
        v
    }
    fn product(&mut self) -> f64 {
        let mut v = self.unary();
        loop {
            match self.peek() {
                Some(b'*') => {
                    self.i += 1;
                    v *= self.unary();
                }
                Some(b'/') => {
                    self.i += 1;
                    v /= self.unary();
                }
                Some(c) if c.is_ascii_alphanumeric() || c == b'(' || c == b'.' => v *= self.unary(),
                _ => return v,
            }
        }
    }
    fn unary(&mut self) -> f64 {
        if self.peek() == Some(b'-') {
            self.i += 1;
            return -self.unary();
        }
        let base = self.atom();
        if self.peek() == Some(b'^') {
            self.i += 1;
            let e = self.atom();
            return base.powf(e);
        }
        base
    }
    fn atom(&mut self) -> f64 {
        match self.peek() {
            Some(b'(') => {
                self.i += 1;
                let v = self.sum();
                assert_eq!(self.peek(), Some(b')'));
                self.i += 1;
                v
            }
            Some(c) if c.is_ascii_digit() || c == b'.' => {
                let start = self.i;
                while let Some(&c) = self.s.get(self.i) {
                    let exp_sign = matches!(c, b'-' | b'+') && self.s[self.i - 1] == b'e';
                    if c.is_ascii_digit() || c == b'.' || c == b'e' || exp_sign {
                        // `e` is an exponent only when a digit or sign follows.
                        if c == b'e'
                            && !self
                                .s
                                .get(self.i + 1)
                                .is_some_and(|d| d.is_ascii_digit() || *d == b'-')
                        {
                            break;
                        }
                        self.i += 1;
                    } else {
                        break;
                    }
                }
                std::str::from_utf8(&self.s[start..self.i])
                    .unwrap()
                    .parse()
                    .unwrap()
            }
            _ => {
                let start = self.i;
                while self.s.get(self.i).is_some_and(u8::is_ascii_alphabetic) {
                    self.i += 1;
                }
                match std::str::from_utf8(&self.s[start..self.i]).unwrap() {
                    "t" => self.t,
                    "A" | "B" => self.free,
                    "e" => std::f64::consts::E,
                    "cos" => self.atom().cos(),
                    "sin" => self.atom().sin(),
                    other => panic!("{other:?} at {start}"),
                }
            }
        }
    }
}

#[test]
fn expression_texts_are_typable_and_give_the_sampled_values() {
    let mut checked = 0;
    for q in many() {
        let Answer::Expression(e) = &q.answer else {
            continue;
        };
        // A wrong function of t a trap names is written as faithfully as the answer.
        for t in &q.traps {
            let Answer::Expression(w) = &t.answer else {
                panic!("{}: a trap of another shape", q.prompt)
            };
            let scale = w.values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for (&tt, &v) in w.times.iter().zip(&w.values) {
                let x = Reader::eval(&w.text, tt, 0.0);
                assert!(
                    (x - v).abs() <= 1e-3 * scale,
                    "{}: trap {}",
                    q.prompt,
                    w.text
                );
            }
        }
        assert!(e.text.is_ascii(), "{}", e.text);
        let scale = e.values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (&t, &v) in e.times.iter().zip(&e.values) {
            let x = Reader::eval(&e.text, t, 0.0);
            assert!(
                (x - v).abs() <= 1e-3 * scale,
                "{}: {} at t = {t} is {x}, not {v}",
                q.prompt,
                e.text
            );
        }
        // With free constants, other values of A and B are other members of the family.
        if !e.basis.is_empty() {
            let shifted: Vec<f64> = e
                .times
                .iter()
                .map(|&t| Reader::eval(&e.text, t, 1.0))
                .collect();
            let diff: Vec<f64> = shifted.iter().zip(&e.values).map(|(a, b)| a - b).collect();
            assert!(residual_off_span(&diff, &e.basis) < 1e-3, "{}", e.text);
        }
        checked += 1;
    }
    assert!(checked > 50, "{checked}");
}

/// The lesson a topic's feedback names teaches what the topic asks: its text, for the
/// Airplane W wing, holds the words of the topic's question.
#[test]
fn the_lesson_a_topic_names_teaches_it() {
    use resonance::model::{Analysis, Curves};
    let lessons = resonance::lessons::builtin().unwrap();
    let a = Analysis::new(&Params::airplane_w());
    let c = Curves::new(&a);
    let said = |id: &str| {
        let l = lessons.iter().find(|l| l.id == id).unwrap();
        l.paragraphs(&a, &c).join(" ")
    };
    let mut missing = Vec::new();
    for t in Topic::ALL {
        let words: &[&str] = match t {
            Topic::NaturalFrequency => &["ω0² = k/m", "natural frequency"],
            Topic::DampingCase | Topic::RegimeFromSolution => &["underdamped", "overdamped"],
            Topic::Roots => &["r1 = ", "r2 = "],
            Topic::DampedFrequency => &["ω_d = √(ω0² − p²)"],
            Topic::ResonantFrequency | Topic::PeakAmplitude => &["ω_r = √(ω0² − 2p²)"],
            Topic::QualityFactor => &["Q = ω0/(2p)"],
            Topic::DesignDamping => &["A_max"],
            Topic::Amplitude | Topic::Phase => &["A = |F0|/(m·|p(iω)|)", "lags"],
            Topic::Constants | Topic::IvpSolution => &["c1", "c2", "x_p(0)"],
            Topic::SteadyState => &["steady state"],
            Topic::CriticalDamping => &["2√(mk)"],
            Topic::Period => &["period", "T_d = 2π/ω_d"],
            Topic::FrequencyHz => &["f_d = ω_d/2π", "f0 = ω0/2π", "Hz"],
            // The decrement, and its light-damping approximation beside the exact value.
            Topic::LogDecrement => &[
                "logarithmic decrement is δ = ln(x_n/x_(n+1))",
                "δ ≈ 2πp/ω0 = 2πζ",
                "δ = 2πζ/√(1 − ζ²)",
            ],
            // The rule of thumb next to the exact time.
            Topic::SettlingTime => &["t_s ≈ 4/p", "ln 50/p", "last reaches 1% of A"],
            Topic::EnergyPerCycle => &["π·b·ω0·A(ω0)²"],
            Topic::AveragePower => &["P = "],
            Topic::PureResonance => &["pure resonance"],
            Topic::GeneralSolution => &["general solution"],
            Topic::ParticularSolution => &["x_p = "],
            Topic::SineDrive => &["sine drive"],
            Topic::ConstantDrive => &["constant trial", "F0/k"],
            // The plain trial, the one with a factor t at resonance, and the sine drive.
            Topic::TrialCoefficients => &[
                "C cos ωt + D sin ωt",
                "equating coefficients",
                "t(C cos ω0t + D sin ω0t)",
                "sine drive",
            ],
            Topic::FirstOrderSystem => &[
                "[[0, 1], [−k/m, −b/m]]",
                "eigenvalues of M are the characteristic roots",
            ],
            Topic::EulerStep => &[
                "x(n+1) = x(n) + h·v(n)",
                "v(n+1) = v(n) + h·(",
                "percentage error",
                "measured against the exact value",
            ],
            // At rest again, the first x = 0, the swing halved.
            Topic::TimeOfEvent => &["t = π/ω_d", "π − arctan(ω_d/p)", "halves every ln 2/p"],
            // Each of the three properties, in b, in k and in m.
            Topic::ParameterRange => &[
                "oscillates freely while b < 2√(mk)",
                "never passes through equilibrium once b ≥ 2√(mk)",
                "has a peak only while b < √(2mk)",
                "k > b²/(4m), or m > b²/(4k)",
                "k ≤ b²/(4m), or m ≤ b²/(4k)",
                "k > b²/(2m), or m > b²/(2k)",
            ],
            // b, k or m from a solution; k from a measured peak.
            Topic::InverseProblem => &[
                "b = 2mp",
                "ω0² = ω_d² + p²",
                "k = m·ω0², or m = k/ω0²",
                "ω0² = ω_r² + 2p²",
            ],
            // Both pairs, each with its width, and how the two differ.
            Topic::Bandwidth => &[
                "3 dB points, where A = A_max/√2",
                "3 dB bandwidth",
                "half-power points are another pair",
                "half-power bandwidth is exactly 2p",
                "defined on A and the half-power points on P",
            ],
            // From the energy or the amplitude, to Q or b.
            Topic::EnergyDecayQ => &[
                "e^(−2pt)",
                "how fast the energy (or the swing) falls",
                "b = 2mp",
                "Q = 1/(2ζ)",
            ],
            Topic::PaperTrialIvp | Topic::PaperVerifyTrial => &[
                "complementary function",
                "particular integral",
                "C cos ωt + D sin ωt",
            ],
            Topic::PaperErf => &["complexify", "x_p = "],
            Topic::PaperPureResonance => &["pure resonance"],
            Topic::PaperConstantLoad => &["c1", "c2", "x_p(0)"],
            Topic::PaperDampingDesign => &["2√(mk)", "underdamped"],
            Topic::PaperResonancePeak => &["ω_r = √(ω0² − 2p²)"],
            Topic::PaperEnergy => &["P = "],
        };
        let text = said(t.lesson_id());
        for w in words {
            if !text.contains(w) {
                missing.push(format!(
                    "{} links to {}, which never says {w:?}",
                    t.id(),
                    t.lesson_id()
                ));
            }
        }
    }
    assert!(missing.is_empty(), "{missing:#?}");
}

#[test]
fn topics_have_distinct_ids_labels_and_lessons_that_exist() {
    let lessons = resonance::lessons::builtin().unwrap();
    let mut ids = std::collections::BTreeSet::new();
    for t in Topic::ALL {
        assert!(ids.insert(t.id()), "{} twice", t.id());
        assert_eq!(Topic::from_id(t.id()), Some(t));
        assert!(!t.label().is_empty() && !t.answer_form().is_empty());
        assert!(
            lessons.iter().any(|l| l.id == t.lesson_id()),
            "{}: no lesson {}",
            t.id(),
            t.lesson_id()
        );
    }
    assert_eq!(ids.len(), 42);
    assert_eq!(
        Topic::SINGLE.len() + Topic::STRUCTURED.len(),
        Topic::ALL.len()
    );
}

/// Worked by hand: ω0² = k/m a whole number and p = b/(2m) a short decimal, except where
/// b is what the question designs.
#[test]
fn hand_worked_wings_have_round_numbers() {
    for q in many() {
        // A designed b, or a wing set on the boundary a range question asks for.
        if matches!(q.topic, Topic::DesignDamping | Topic::ParameterRange)
            || q.prompt.contains("unknown constant b")
        {
            continue;
        }
        let p = &q.params;
        let w0sq = p.stiffness / p.mass;
        assert!(
            (w0sq - w0sq.round()).abs() < 1e-9,
            "{}: ω0² = {w0sq}",
            q.prompt
        );
        let rate = p.damping / (2.0 * p.mass);
        let cents = 100.0 * rate;
        assert!(
            (cents - cents.round()).abs() < 1e-6 || (rate - w0sq.sqrt()).abs() < 1e-9,
            "{}: p = {rate}",
            q.prompt
        );
    }
}

/// The number that follows `key` in `line` (up to a space, comma or unit).
fn value_after(line: &str, key: &str) -> Option<f64> {
    let rest = &line[line.rfind(key)? + key.len()..];
    let text: String = rest
        .trim_start()
        .chars()
        .take_while(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | 'e'))
        .collect();
    text.parse().ok()
}

/// Worked solutions for x_p show each step a mark scheme credits, in order and with the
/// wing's numbers: p(iω), then |p(iω)| and its argument φ, then A — each checked here
/// against k − mω², bω and F0 directly.
#[test]
fn worked_solutions_give_p_of_i_omega_its_size_and_angle_then_the_amplitude() {
    let mut checked = 0;
    for topic in [
        Topic::ParticularSolution,
        Topic::GeneralSolution,
        Topic::IvpSolution,
        Topic::SineDrive,
    ] {
        for q in sample(topic) {
            let p = &q.params;
            if !matches!(q.answer, Answer::Expression(_)) || p.omega == 0.0 {
                continue;
            }
            let re = p.stiffness / p.mass - p.omega * p.omega;
            let im = p.damping * p.omega / p.mass;
            let lines: Vec<&str> = q.solution.lines().collect();
            let at = |key: &str| lines.iter().position(|l| l.contains(key));
            let (Some(i), Some(j), Some(k)) =
                (at("p(iω) = (ω0²"), at("|p(iω)| ="), at("A = (F0/m)"))
            else {
                panic!("{topic:?} lacks a step:\n{}", q.solution)
            };
            assert!(
                i < j && j <= k,
                "{topic:?}: steps out of order\n{}",
                q.solution
            );
            // p(iω) = Re + Im·i, its real part as printed.
            let z = lines[i].rsplit(" = ").next().unwrap_or("").trim();
            let shown_re = if let Some((r, _)) = z.split_once(" + ").or(z.split_once(" - ")) {
                r.trim().parse::<f64>().unwrap_or(f64::NAN)
            } else if z.ends_with('i') {
                0.0
            } else {
                z.parse::<f64>().unwrap_or(f64::NAN)
            };
            assert!(
                close(shown_re, re, 2e-3) || (re.abs() < 1e-9 && shown_re.abs() < 1e-6),
                "{}: Re p(iω) {shown_re} vs {re}",
                lines[i]
            );
            let size = value_after(lines[j], "²) = ").unwrap_or(f64::NAN);
            assert!(close(size, re.hypot(im), 2e-3), "{}", lines[j]);
            let phi = value_after(lines[j], ") = ").unwrap_or(f64::NAN);
            assert!(close(phi, im.atan2(re), 2e-3), "{}: φ", lines[j]);
            let amp =
                p.force / (p.stiffness - p.mass * p.omega * p.omega).hypot(p.damping * p.omega);
            let shown = lines[k]
                .split(" m, so")
                .next()
                .and_then(|l| l.rsplit(" = ").next())
                .and_then(|x| x.trim().parse::<f64>().ok())
                .unwrap_or(f64::NAN);
            assert!(close(shown, amp.abs(), 2e-3), "{}: A vs {amp}", lines[k]);
            checked += 1;
        }
    }
    assert!(checked > 40, "{checked}");
}

/// With no damper the free motion never dies away, so no question on an undamped wing
/// says that it has (the forced part is asked for instead), nor calls it damped or gives
/// it a damper.
#[test]
fn no_question_says_an_undamped_transient_dies_away() {
    let mut undamped = 0;
    for q in many() {
        if q.params.damping == 0.0 && q.params.stiffness > 0.0 {
            undamped += 1;
            for said in [
                "transient has died away",
                "a damped spring",
                "a damper of constant",
            ] {
                assert!(!q.prompt.contains(said), "{:?}: {}", q.topic, q.prompt);
            }
        }
    }
    assert!(undamped > 20, "only {undamped} undamped wings asked about");
}

/// What no question writes where a student reads it (prompt, hints, worked solution, the
/// words on a wrong answer): a sign after a plus (`+ −23400D`), a double minus, or a rate
/// of 1 spelled out (`e^(−1t)`, `cos(1t)`).
fn clumsy(text: &str) -> Option<&'static str> {
    let typeset = resonance::text::typeset(text);
    ["+ −", "− −", "+ +", "e^(−1t)", "(1t)"]
        .into_iter()
        .find(|bad| typeset.contains(bad))
}

#[test]
fn no_question_writes_plus_minus_or_a_rate_of_one() {
    for t in Topic::SINGLE {
        for i in 0..30 {
            let q = question_on(t, &mut Rng::for_item(0x5165, i));
            let traps = q.traps.iter().map(|t| t.explanation.as_str());
            for text in [q.prompt.as_str(), q.solution.as_str()]
                .into_iter()
                .chain(q.hints.iter().map(String::as_str))
                .chain(traps)
            {
                if let Some(bad) = clumsy(text) {
                    panic!("{}: {bad:?} in\n{text}", t.id());
                }
            }
        }
    }
    // The questions in parts: the stem, each part, its key and its mark scheme too.
    for t in Topic::STRUCTURED {
        for i in 0..12 {
            let Some(s) = resonance::practice::structured_on(t, &mut Rng::for_item(0x5165, i))
            else {
                continue;
            };
            for part in &s.parts {
                let q = &part.question;
                let texts = [&s.stem, &part.prompt, &part.key, &q.solution]
                    .into_iter()
                    .chain(&q.hints)
                    .chain(q.traps.iter().map(|t| &t.explanation))
                    .chain(part.scheme.iter().map(|m| &m.earned_by));
                for text in texts {
                    if let Some(bad) = clumsy(text) {
                        panic!("{} ({}): {bad:?} in\n{text}", t.id(), part.label);
                    }
                }
            }
        }
    }
}
