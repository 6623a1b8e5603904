//! The topics of the other routes and of the questions papers ask about them, each answer
//! checked by a path of its own: the trial substituted back into the equation by
//! numerical differentiation, the system's eigenvalues read off the integrated motion's
//! matrix exponential, Euler's steps summed in closed form through the powers of its
//! matrix, events found on the integrated motion, ranges found by searching the property
//! itself, parameters read back by making the printed motion satisfy the equation, the
//! 3 dB and half-power points found by searching A(ω) and P(ω), and energy decay measured
//! on the integrated free motion.

use super::answers::{
    Integrator, amplitude_formula, close, crossings, maxima, number_after, numbers, percent_in,
    quadratic_roots, sample,
};
use num_complex::Complex64;
use resonance::model::Params;
use resonance::practice::{Answer, Drive, Misconception, Question, Topic, UnitKind};
use std::f64::consts::PI;

/// The force of the question's drive at t.
fn force(q: &Question, t: f64) -> f64 {
    let p = &q.params;
    match q.drive {
        Drive::Cos => p.force * (p.omega * t).cos(),
        Drive::Sin => p.force * (p.omega * t).sin(),
        Drive::Constant => p.force,
    }
}

/// m·x'' + b·x' + k·x − F(t) for the function x, by central differences.
fn residual(q: &Question, x: &dyn Fn(f64) -> f64, t: f64) -> f64 {
    let p = &q.params;
    let h = 1e-4 / p.omega.max((p.stiffness / p.mass).sqrt()).max(1.0);
    let (x0, xp, xm) = (x(t), x(t + h), x(t - h));
    let v = (xp - xm) / (2.0 * h);
    let acc = (xp - 2.0 * x0 + xm) / (h * h);
    p.mass * acc + p.damping * v + p.stiffness * x0 - force(q, t)
}

#[test]
fn trial_coefficients_make_the_trial_solve_the_equation() {
    let mut forms = [0; 3];
    for q in sample(Topic::TrialCoefficients) {
        let [c, d] = numbers(&q) else {
            panic!("{}: two numbers", q.prompt)
        };
        let (c, d) = (*c, *d);
        let w = q.params.omega;
        let resonant = q.units == [UnitKind::Velocity, UnitKind::Velocity];
        forms[if resonant {
            2
        } else if q.drive == Drive::Sin {
            1
        } else {
            0
        }] += 1;
        let trial = move |t: f64| {
            let plain = c * (w * t).cos() + d * (w * t).sin();
            if resonant { t * plain } else { plain }
        };
        for t in [0.37, 1.3, 2.9, 6.1] {
            let r = residual(&q, &trial, t);
            assert!(
                r.abs() <= 1e-4 * q.params.force.abs(),
                "{}\nC = {c}, D = {d}: residual {r} at t = {t}",
                q.prompt
            );
        }
        if resonant {
            // Without the t the trial solves the unforced equation: it cannot give F0.
            let plain = move |t: f64| c * (w * t).cos() + d * (w * t).sin();
            let unforced = residual(&q, &plain, 0.9) + force(&q, 0.9);
            assert!(
                unforced.abs() <= 1e-4 * q.params.force.abs(),
                "{}",
                q.prompt
            );
        }
        assert!(q.check(&q.answer_text()).unwrap().correct, "{}", q.prompt);
    }
    assert!(forms.iter().all(|&n| n > 0), "{forms:?}");
}

/// (x, x') at `tau` from the free equation integrated from `start`.
fn propagate(p: &Params, start: (f64, f64), tau: f64) -> (f64, f64) {
    let sim = Integrator::free(p);
    let n = (tau / sim.h()).ceil().max(50.0);
    let h = tau / n;
    let (mut x, mut v) = start;
    for i in 0..n as usize {
        (x, v) = sim.step(i as f64 * h, x, v, h);
    }
    (x, v)
}

#[test]
fn first_order_system_matches_the_integrated_motion() {
    let (mut matrices, mut eigen) = (0, 0);
    for q in sample(Topic::FirstOrderSystem) {
        let p = &q.params;
        match numbers(&q) {
            // The bottom row (α, β): the system x' = v, v' = αx + βv, integrated by RK4,
            // follows the wing's own equation.
            [alpha, beta] => {
                matrices += 1;
                let (alpha, beta) = (*alpha, *beta);
                let mut sys = (0.1, 0.0);
                let h = Integrator::free(p).h();
                let deriv = |(x, v): (f64, f64)| (v, alpha * x + beta * v);
                for _ in 0..2000 {
                    let k1 = deriv(sys);
                    let k2 = deriv((sys.0 + 0.5 * h * k1.0, sys.1 + 0.5 * h * k1.1));
                    let k3 = deriv((sys.0 + 0.5 * h * k2.0, sys.1 + 0.5 * h * k2.1));
                    let k4 = deriv((sys.0 + h * k3.0, sys.1 + h * k3.1));
                    sys = (
                        sys.0 + h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0),
                        sys.1 + h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1),
                    );
                }
                let wing = propagate(p, (0.1, 0.0), 2000.0 * h);
                assert!(
                    (sys.0 - wing.0).abs() <= 1e-6 * 0.1 && (sys.1 - wing.1).abs() <= 1e-5,
                    "{}: {sys:?} vs {wing:?}",
                    q.prompt
                );
            }
            // The eigenvalues: the integrated motion over τ is the matrix e^(Mτ), whose
            // eigenvalues are e^(λτ).
            [a, b, c, d] => {
                eigen += 1;
                let given = [Complex64::new(*a, *b), Complex64::new(*c, *d)];
                let fastest = given.iter().map(|z| z.norm()).fold(0.0, f64::max);
                let tau = 0.5 / fastest;
                let col1 = propagate(p, (1.0, 0.0), tau);
                let col2 = propagate(p, (0.0, 1.0), tau);
                let tr = col1.0 + col2.1;
                let det = col1.0 * col2.1 - col2.0 * col1.1;
                let disc = Complex64::new(tr * tr / 4.0 - det, 0.0).sqrt();
                let mus = [tr / 2.0 + disc, tr / 2.0 - disc];
                let measured: Vec<Complex64> = mus.iter().map(|mu| mu.ln() / tau).collect();
                let near = |z: Complex64| {
                    measured
                        .iter()
                        .map(|m| (m - z).norm())
                        .fold(f64::INFINITY, f64::min)
                };
                for z in given {
                    // A double root splits by √(rounding) in the measurement.
                    assert!(
                        near(z) <= 1e-3 * fastest,
                        "{}: {z} vs {measured:?}",
                        q.prompt
                    );
                }
            }
            other => panic!("{}: {other:?}", q.prompt),
        }
        assert!(q.check(&q.answer_text()).unwrap().correct, "{}", q.prompt);
    }
    assert!(matrices > 5 && eigen > 5, "{matrices} {eigen}");
}

/// The step h and count n a question states: "h = 0.05 s" with "3 steps" (or "3 Euler
/// steps"), or with the time reached, "at t = 0.15 s" or "estimate x(0.15)".
fn step_and_count(q: &Question) -> (f64, usize) {
    let h = number_after(&q.prompt, "h = ");
    let words: Vec<&str> = q.prompt.split_whitespace().collect();
    let word = |i: usize| words.get(i).map_or("", |w| w.trim_end_matches(['.', ',']));
    let counted = (0..words.len()).find_map(|i| {
        let n = words[i].parse::<usize>().ok()?;
        (word(i + 1) == "steps" || (word(i + 1) == "Euler" && word(i + 2) == "steps")).then_some(n)
    });
    let n = counted.unwrap_or_else(|| {
        let t = if q.prompt.contains("at t = ") {
            number_after(&q.prompt, "at t = ")
        } else {
            number_after(&q.prompt, "estimate x(")
        };
        (t / h).round() as usize
    });
    (h, n)
}

/// Euler's n-th point in closed form: X_n = Mⁿ·X_0 + Σ_j M^(n−1−j)·g_j with M = I + hA
/// and g_j = (0, h·F(t_j)/m), the powers of M by Sylvester's formula through its
/// eigenvalues 1 + hλ (λ the roots of m r² + b r + k, by the quadratic formula).
fn euler_closed_form(q: &Question, h: f64, n: usize) -> (f64, f64) {
    let p = &q.params;
    let (a21, a22) = (-p.stiffness / p.mass, -p.damping / p.mass);
    let m = [[1.0, h], [h * a21, 1.0 + h * a22]];
    let [l1, l2] = quadratic_roots(p);
    let (mu1, mu2) = (1.0 + h * l1, 1.0 + h * l2);
    let power = |k: usize| -> [[f64; 2]; 2] {
        let id = |i: usize, j: usize| if i == j { 1.0 } else { 0.0 };
        let mut out = [[0.0; 2]; 2];
        for i in 0..2 {
            for j in 0..2 {
                let mij = Complex64::new(m[i][j], 0.0);
                let e = Complex64::new(id(i, j), 0.0);
                let z = if (mu1 - mu2).norm() > 1e-9 * mu1.norm() {
                    (mu1.powu(k as u32) * (mij - mu2 * e) - mu2.powu(k as u32) * (mij - mu1 * e))
                        / (mu1 - mu2)
                } else if k == 0 {
                    e
                } else {
                    // A repeated eigenvalue μ: Mᵏ = μ^(k−1)(k·M − (k − 1)·μ·I).
                    mu1.powu(k as u32 - 1) * (mij * k as f64 - mu1 * e * (k as f64 - 1.0))
                };
                out[i][j] = z.re;
            }
        }
        out
    };
    let apply = |a: [[f64; 2]; 2], x: (f64, f64)| {
        (a[0][0] * x.0 + a[0][1] * x.1, a[1][0] * x.0 + a[1][1] * x.1)
    };
    let mut total = apply(power(n), (p.x0, p.v0));
    for j in 0..n {
        let g = (0.0, h * force(q, j as f64 * h) / p.mass);
        let part = apply(power(n - 1 - j), g);
        total = (total.0 + part.0, total.1 + part.1);
    }
    total
}

#[test]
fn euler_step_answers_are_mathematically_eulers_and_the_error_is_against_the_exact_value() {
    let mut forms = [0; 3];
    for q in sample(Topic::EulerStep) {
        let (h, n) = step_and_count(&q);
        assert!(n >= 2 && h > 0.0, "{}: h {h}, n {n}", q.prompt);
        let (x, v) = euler_closed_form(&q, h, n);
        let answer = numbers(&q)[0];
        match q.units.first() {
            Some(UnitKind::Length) => {
                forms[0] += 1;
                assert!(close(answer, x, 1e-9), "{}: {answer} vs {x}", q.prompt);
            }
            Some(UnitKind::Velocity) => {
                forms[1] += 1;
                assert!(close(answer, v, 1e-9), "{}: {answer} vs {v}", q.prompt);
            }
            _ => {
                forms[2] += 1;
                // The exact value the prompt quotes is the integrated motion's.
                let t = n as f64 * h;
                let exact = Integrator::of(&q).at_times(q.params.x0, q.params.v0, &[t])[0].0;
                let quoted = quoted_exact(&q.prompt);
                assert!(
                    close(quoted, exact, 1e-4),
                    "{}: {quoted} vs {exact}",
                    q.prompt
                );
                let percent = 100.0 * (x - quoted).abs() / quoted.abs();
                assert!(
                    close(answer, percent, 1e-6),
                    "{}: {answer} vs {percent}",
                    q.prompt
                );
            }
        }
        assert!(q.check(&q.answer_text()).unwrap().correct, "{}", q.prompt);
    }
    assert!(forms.iter().all(|&n| n > 0), "{forms:?}");
}

/// The exact value a percentage question quotes: "x(0.15) = 0.17213 m" (the last
/// ") = " of the prompt) or "The true value is 0.074194 m".
fn quoted_exact(prompt: &str) -> f64 {
    match prompt.find("true value is ") {
        Some(_) => number_after(prompt, "true value is "),
        None => {
            let at = prompt.rfind(") = ").unwrap_or(0);
            number_after(&prompt[at..], ") = ")
        }
    }
}

#[test]
fn the_times_of_events_are_found_on_the_integrated_release() {
    let mut forms = [0; 3];
    for q in sample(Topic::TimeOfEvent) {
        let p = q.params;
        let sim = Integrator::free(&p);
        let t = numbers(&q)[0];
        let h = sim.h() / 4.0;
        let rate = p.damping / (2.0 * p.mass);
        let period = 2.0 * PI / (p.stiffness / p.mass - rate * rate).sqrt();
        let samples = sim.run_v(p.x0, 0.0, 3.0 * t + 3.0 * period, h);
        let asked = q.prompt.lines().last().unwrap_or("").to_lowercase();
        if asked.contains("halve") || asked.contains("half") {
            forms[2] += 1;
            // The decay rate from two maxima one free period apart, measured.
            let xs: Vec<(f64, f64)> = samples.iter().map(|&(t, x, _)| (t, x)).collect();
            let peaks = maxima(&xs);
            let zeros = crossings(&xs);
            let period = zeros[2] - zeros[0];
            let rate = (peaks[0] / peaks[1]).ln() / period;
            let half = std::f64::consts::LN_2 / rate;
            assert!(close(t, half, 2e-3), "{}: {t} vs {half}", q.prompt);
        } else if asked.contains("rest for an instant")
            || asked.contains("instantaneous rest")
            || asked.contains("velocity")
        {
            forms[0] += 1;
            let vs: Vec<(f64, f64)> = samples.iter().skip(2).map(|&(t, _, v)| (t, v)).collect();
            let first = crossings(&vs)[0];
            assert!(close(t, first, 1e-4), "{}: {t} vs {first}", q.prompt);
        } else {
            forms[1] += 1;
            let xs: Vec<(f64, f64)> = samples.iter().map(|&(t, x, _)| (t, x)).collect();
            let first = crossings(&xs)[0];
            assert!(close(t, first, 1e-4), "{}: {t} vs {first}", q.prompt);
        }
    }
    assert!(forms.iter().all(|&n| n > 0), "{forms:?}");
}

/// Whether the free wing released from rest at x = 1 passes through x = 0 within `span`.
fn crosses(p: &Params, span: f64) -> bool {
    let sim = Integrator::free(p);
    let samples = sim.run(1.0, 0.0, span, sim.h());
    samples.iter().any(|&(_, x)| x < 0.0)
}

/// Whether A(ω) rises above A(0) somewhere on (0, 3ω0]: a resonant peak.
fn has_peak(p: &Params) -> bool {
    let w0 = (p.stiffness / p.mass).sqrt();
    let a0 = amplitude_formula(p, 0.0);
    (1..=3000).any(|i| amplitude_formula(p, 3.0 * w0 * f64::from(i) / 3000.0) > a0 * (1.0 + 1e-9))
}

/// The value of one coefficient where `property` changes, by bisection on [lo, hi].
fn boundary(
    p: &Params,
    which: UnitKind,
    lo: f64,
    hi: f64,
    property: &dyn Fn(&Params) -> bool,
) -> f64 {
    let with = |x: f64| match which {
        UnitKind::Damping => Params { damping: x, ..*p },
        UnitKind::Stiffness => Params { stiffness: x, ..*p },
        _ => Params { mass: x, ..*p },
    };
    let at_lo = property(&with(lo));
    let (mut lo, mut hi) = (lo, hi);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if property(&with(mid)) == at_lo {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn parameter_ranges_end_where_a_search_finds_the_property_change() {
    let mut seen = std::collections::BTreeSet::new();
    for q in sample(Topic::ParameterRange) {
        let p = q.params;
        let answer = numbers(&q)[0];
        let which = q.units[0];
        let peak = q.prompt.contains("resonant peak");
        let property = if peak {
            "peak"
        } else if q.prompt.contains("never passes through") {
            "never passes"
        } else {
            assert!(q.prompt.contains("oscillates"), "{}", q.prompt);
            "oscillates"
        };
        seen.insert((format!("{which:?}"), property));
        if peak {
            // A search over the coefficient for where A(ω) stops (or starts) peaking.
            let found = boundary(&p, which, 0.5 * answer, 1.5 * answer, &has_peak);
            assert!(
                close(answer, found, 1e-3),
                "{}: {answer} vs {found}",
                q.prompt
            );
        } else {
            // Where the characteristic roots of m r² + b r + k turn real, by a search…
            let complex = |p: &Params| quadratic_roots(p)[0].im.abs() > 0.0;
            let found = boundary(&p, which, 0.5 * answer, 1.5 * answer, &complex);
            assert!(
                close(answer, found, 1e-6),
                "{}: {answer} vs {found}",
                q.prompt
            );
            // …and the integrated release crosses x = 0 on one side and not the other.
            let with = |f: f64| match which {
                UnitKind::Damping => Params {
                    damping: answer * f,
                    ..p
                },
                UnitKind::Stiffness => Params {
                    stiffness: answer * f,
                    ..p
                },
                _ => Params {
                    mass: answer * f,
                    ..p
                },
            };
            let (oscillating, creeping) = match which {
                UnitKind::Damping => (with(0.97), with(1.03)),
                _ => (with(1.03), with(0.97)),
            };
            let span = 40.0 / (p.stiffness / p.mass).sqrt();
            assert!(crosses(&oscillating, span), "{}", q.prompt);
            assert!(!crosses(&creeping, span), "{}", q.prompt);
        }
    }
    // Each property asked of each of b, k and m.
    assert_eq!(seen.len(), 9, "{seen:?}");
}

/// The rate written before t right after `key`: `2.5t` is 2.5, and `t` alone is 1.
fn rate_after(text: &str, key: &str) -> f64 {
    let start = text.find(key).map_or(text.len(), |i| i + key.len());
    if text[start..].starts_with('t') {
        1.0
    } else {
        number_after(&text[start..], "")
    }
}

/// The numbers of a printed free motion e^(−pt)(c1 cos(ω_d t) ± c2 sin(ω_d t)), the sine
/// term left out where c2 is 0.
fn printed_motion(prompt: &str) -> (f64, f64, f64, f64) {
    let p = rate_after(prompt, "e^(−");
    let c1 = number_after(prompt, "t)(");
    let wd = rate_after(prompt, "cos(");
    let c2 = prompt.split_once(" sin(").map_or(0.0, |(head, _)| {
        let (before, c2) = head.rsplit_once(' ').unwrap_or(("", head));
        let sign = if before.ends_with('−') { -1.0 } else { 1.0 };
        sign * number_after(c2, "")
    });
    (p, c1, wd, c2)
}

#[test]
fn parameters_read_back_make_the_printed_motion_satisfy_the_equation() {
    // b, k and m off a free motion; k off a measured peak.
    let mut forms = [0; 4];
    for q in sample(Topic::InverseProblem) {
        let p = q.params;
        let answer = numbers(&q)[0];
        if !q.prompt.contains("e^(−") {
            forms[2] += 1;
            // With the answer's k, a search of A(ω) peaks where the prompt says.
            // "… at ω = 2.6458 s⁻¹": the number before the first s⁻¹.
            let head = q.prompt.split_once(" s⁻¹").map_or("", |(h, _)| h);
            let wr: f64 = head
                .rsplit(' ')
                .next()
                .unwrap_or("")
                .parse()
                .unwrap_or(f64::NAN);
            let with = Params {
                stiffness: answer,
                ..p
            };
            let w0 = (answer / p.mass).sqrt();
            let best = (1..=20000)
                .map(|i| w0 * f64::from(i) / 10000.0)
                .max_by(|a, b| {
                    amplitude_formula(&with, *a).total_cmp(&amplitude_formula(&with, *b))
                })
                .unwrap_or(0.0);
            assert!(close(best, wr, 2e-4), "{}: {best} vs {wr}", q.prompt);
            continue;
        }
        let (rate, c1, wd, c2) = printed_motion(&q.prompt);
        let x = move |t: f64| (-rate * t).exp() * (c1 * (wd * t).cos() + c2 * (wd * t).sin());
        let wing = match q.units[0] {
            UnitKind::Damping => {
                forms[0] += 1;
                Params {
                    damping: answer,
                    ..p
                }
            }
            UnitKind::Mass => {
                forms[3] += 1;
                // The prompt gives k and not m: the m it is asked for is the answer alone.
                assert!(!q.prompt.contains("m = "), "{}: m is given away", q.prompt);
                Params { mass: answer, ..p }
            }
            _ => {
                forms[1] += 1;
                Params {
                    stiffness: answer,
                    ..p
                }
            }
        };
        // The unforced equation with the answer in place holds along the printed motion.
        let free = Question {
            params: Params { force: 0.0, ..wing },
            ..q.clone()
        };
        for t in [0.1, 0.45, 1.2] {
            let r = residual(&free, &x, t);
            let scale = wing.stiffness * c1.abs().max(c2.abs());
            assert!(r.abs() <= 2e-4 * scale, "{}: residual {r} at {t}", q.prompt);
        }
    }
    assert!(forms.iter().all(|&n| n > 0), "{forms:?}");
}

/// The frequency where f crosses `level` between lo and hi (f − level changes sign once).
fn crossing(f: &dyn Fn(f64) -> f64, level: f64, mut lo: f64, mut hi: f64) -> f64 {
    let below = f(lo) < level;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if (f(mid) < level) == below {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The largest value of f on [lo, hi] and where, by a fine scan and golden section.
fn peak_of(f: &dyn Fn(f64) -> f64, lo: f64, hi: f64) -> (f64, f64) {
    let n = 4000;
    let best = (0..=n)
        .map(|i| lo + (hi - lo) * f64::from(i) / f64::from(n))
        .max_by(|a, b| f(*a).total_cmp(&f(*b)))
        .unwrap_or(lo);
    let step = (hi - lo) / f64::from(n);
    let (mut a, mut b) = ((best - step).max(lo), (best + step).min(hi));
    let g = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..100 {
        let (c, d) = (b - g * (b - a), a + g * (b - a));
        if f(c) < f(d) {
            a = c;
        } else {
            b = d;
        }
    }
    let w = 0.5 * (a + b);
    (w, f(w))
}

/// Every bandwidth question names its definition, and asks one of six things: the
/// lower point, the upper point or the width of the 3 dB pair of A(ω) or of the
/// half-power pair of P(ω). Each answer is where a search on A(ω) or P(ω) crosses
/// A_max/√2 or P_max/2, and typing the other definition's value of the same thing is
/// met as the bandwidth_definition slip, with a solution in worked steps.
#[test]
fn bandwidths_are_where_a_search_finds_a_over_root_2_or_half_the_power() {
    let mut forms = std::collections::BTreeSet::new();
    for q in sample(Topic::Bandwidth) {
        let p = q.params;
        let answer = numbers(&q)[0];
        let w0 = (p.stiffness / p.mass).sqrt();
        let top = 4.0 * w0;
        let amp = |w: f64| amplitude_formula(&p, w);
        let power = |w: f64| 0.5 * p.damping * w * w * amplitude_formula(&p, w).powi(2);
        let three_db = q.prompt.contains("3 dB");
        assert_ne!(
            three_db,
            q.prompt.contains("half-power"),
            "one definition named: {}",
            q.prompt
        );
        // (lower, upper) where f crosses `fraction` of its peak, by bisection.
        let pair = |f: &dyn Fn(f64) -> f64, fraction: f64| {
            let (at, top_value) = peak_of(f, 1e-9, top);
            let level = top_value * fraction;
            (crossing(f, level, 1e-9, at), crossing(f, level, at, top))
        };
        let by_a = pair(&amp, 1.0 / 2f64.sqrt());
        let by_p = pair(&power, 0.5);
        let last = q.prompt.lines().last().unwrap_or("");
        let what = if last.contains("bandwidth") {
            "width"
        } else if last.contains("lower")
            || last.contains("ω₋")
            || last.contains("ω₁")
            || last.contains("below")
        {
            "lower"
        } else if last.contains("upper")
            || last.contains("ω₊")
            || last.contains("ω₂")
            || last.contains("above")
        {
            "upper"
        } else {
            panic!("no point or width asked: {}", q.prompt)
        };
        forms.insert((three_db, what));
        let of = |(lo, hi): (f64, f64)| match what {
            "lower" => lo,
            "upper" => hi,
            _ => hi - lo,
        };
        let (want, other) = if three_db {
            (of(by_a), of(by_p))
        } else {
            (of(by_p), of(by_a))
        };
        assert!(
            close(answer, want, 1e-6),
            "{}: {answer} vs {want}",
            q.prompt
        );
        let trap = q
            .traps
            .iter()
            .find(|t| t.misconception == Some(Misconception::BandwidthDefinition))
            .unwrap_or_else(|| panic!("no bandwidth_definition trap: {}", q.prompt));
        match &trap.answer {
            Answer::Numbers(v) => assert!(
                close(v[0], other, 1e-6),
                "{}: trap {} vs the other definition's {other}",
                q.prompt,
                v[0]
            ),
            a => panic!("{}: a trap {a:?}", q.prompt),
        }
        assert!(q.hints.len() >= 2, "{}", q.prompt);
        assert!(q.solution.lines().count() >= 2, "{}", q.prompt);
    }
    assert_eq!(forms.len(), 6, "{forms:?}");
}

/// The time a prompt states in seconds: the number before the first " s." or " s ".
fn seconds_in(prompt: &str) -> f64 {
    let words: Vec<&str> = prompt.split(' ').collect();
    words
        .windows(2)
        .find_map(|w| {
            let unit = w[1].trim_end_matches(['.', ',']);
            (unit == "s").then(|| w[0].parse::<f64>().ok()).flatten()
        })
        .unwrap_or(f64::NAN)
}

/// The heights of the maxima of the free motion released from x = 0.1 at rest with
/// damping `b`, integrated over `cycles` free periods and a bit.
fn free_maxima(p: &Params, b: f64, cycles: usize) -> (Vec<f64>, f64) {
    let wing = Params { damping: b, ..*p };
    let sim = Integrator::free(&wing);
    let w0 = (p.stiffness / p.mass).sqrt();
    let span = (cycles as f64 + 1.5) * 2.0 * PI / w0 * 1.2;
    let samples = sim.run(0.1, 0.0, span, sim.h() / 2.0);
    let peaks = maxima(&samples);
    let zeros = crossings(&samples);
    (peaks, zeros[2] - zeros[0])
}

#[test]
fn energy_decay_gives_the_q_or_b_that_integrates_to_the_stated_loss() {
    let mut forms = [0; 4];
    for q in sample(Topic::EnergyDecayQ) {
        let p = q.params;
        let answer = numbers(&q)[0];
        let w0 = (p.stiffness / p.mass).sqrt();
        // The damping the answer means: b itself, or Q = ω0/(2p) read back as b.
        let b = if q.units[0] == UnitKind::Damping {
            answer
        } else {
            p.mass * w0 / answer
        };
        if !q.prompt.contains("cycles") {
            forms[3] += 1;
            // The energy envelope e^(−2pt) over the stated time, with p measured from
            // the integrated maxima.
            let stated = percent_in(&q.prompt) / 100.0;
            let t = seconds_in(&q.prompt);
            let (peaks, period) = free_maxima(&p, b, 3);
            let rate = (peaks[0] / peaks[1]).ln() / period;
            let left = (-2.0 * rate * t).exp();
            assert!(
                close(left, stated, 2e-3),
                "{}: {left} vs {stated}",
                q.prompt
            );
            continue;
        }
        let n = number_after(
            &q.prompt,
            if q.prompt.contains("every ") {
                "every "
            } else {
                "over "
            },
        ) as usize;
        let (peaks, _) = free_maxima(&p, b, n);
        let ratio = peaks[n] / peaks[0];
        if q.prompt.contains("halves") {
            forms[2] += 1;
            assert!(close(ratio, 0.5, 1e-3), "{}: {ratio}", q.prompt);
        } else {
            forms[if q.units[0] == UnitKind::Damping {
                1
            } else {
                0
            }] += 1;
            let stated = percent_in(&q.prompt) / 100.0;
            // At a maximum x' = 0: the energy is ½k·x², so its ratio is the square.
            assert!(
                close(ratio * ratio, stated, 2e-3),
                "{}: {} vs {stated}",
                q.prompt,
                ratio * ratio
            );
        }
    }
    assert!(forms.iter().all(|&n| n > 0), "{forms:?}");
}
