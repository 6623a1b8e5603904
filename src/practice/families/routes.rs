//! The routes other courses take to the same equation: the trial function of A-level
//! (its coefficients C and D, with a factor t at resonance), the first-order system of
//! IB (its matrix and eigenvalues), and Euler's method stepping that system.
//!
//! Each question is a function of the wing and the variant alone, so a structured
//! question can ask one as a part.

use super::sheet::{Parts, Sheet, ask, exact, form, named, numbers, trap};
use super::wing::{Regime, force_per_mass};
use crate::format::num;
use crate::model::{Analysis, Params};
use crate::practice::answer::UnitKind;
use crate::practice::question::{Drive, Misconception, Topic};
use crate::practice::rng::Rng;

/// How many forms (what is asked) each topic has.
fn forms(topic: Topic) -> usize {
    match topic {
        Topic::TrialCoefficients | Topic::EulerStep => 3,
        _ => 2,
    }
}

/// The regimes the wings are drawn from.
pub(super) fn regimes(topic: Topic) -> &'static [Regime] {
    use Regime::*;
    match topic {
        Topic::TrialCoefficients => &[
            Peak, Peak, Peak, Peak, Peak, Peak, Flat, Critical, Over, Undamped,
        ],
        Topic::FirstOrderSystem => &[Peak, Peak, Peak, Peak, Peak, Flat, Critical, Over, Undamped],
        _ => &[Peak, Peak, Peak, Peak, Flat, Over, Undamped],
    }
}

/// The force's time dependence: the trial for a sine drive is the second form.
pub(super) fn drive(topic: Topic, v: usize) -> Drive {
    match (topic, form(v, forms(topic))) {
        (Topic::TrialCoefficients, 1) => Drive::Sin,
        _ => Drive::Cos,
    }
}

/// The kind of each value asked, where a form asks for another than the topic's own.
pub(super) fn units(topic: Topic, v: usize) -> Option<&'static [UnitKind]> {
    Some(match (topic, form(v, forms(topic))) {
        // x = t(C cos ω0t + D sin ω0t): C and D are in m/s.
        (Topic::TrialCoefficients, 2) => &[UnitKind::Velocity, UnitKind::Velocity],
        (Topic::EulerStep, 0) => &[UnitKind::Length],
        (Topic::EulerStep, 1) => &[UnitKind::Velocity],
        _ => return None,
    })
}

/// Euler steps a question takes, and their sizes, s.
const STEPS: [usize; 3] = [2, 3, 4];
const SIZES: [f64; 4] = [0.1, 0.05, 0.2, 0.02];
/// Starts of an Euler question: (x0, v0).
const STARTS: [(f64, f64); 6] = [
    (0.0, 0.0),
    (0.1, 0.0),
    (0.05, 0.0),
    (0.2, 0.0),
    (0.0, 0.1),
    (0.1, -0.2),
];

fn euler_h(v: usize) -> f64 {
    SIZES[(v / 27) % SIZES.len()]
}

fn euler_n(v: usize) -> usize {
    STEPS[(v / 108) % STEPS.len()]
}

fn euler_start(v: usize) -> (f64, f64) {
    STARTS[(v / 324) % STARTS.len()]
}

/// Sets a wing up for the topic, or None to draw another.
pub(super) fn prepare(topic: Topic, v: usize, p: &Params, rng: &mut Rng) -> Option<Params> {
    let a = Analysis::new(p);
    let f = form(v, forms(topic));
    match (topic, f) {
        // Pure resonance: b = 0 and ω = ω0, with D = F0/(2mω0) a few cm/s.
        (Topic::TrialCoefficients, 2) => {
            let fpm = force_per_mass(rng, 1.0 / (2.0 * a.omega0))?;
            Params::new(p.mass, p.stiffness, 0.0, p.mass * fpm, a.omega0, 0.0, 0.0).ok()
        }
        // Off resonance: the plain trial must work.
        (Topic::TrialCoefficients, _) => (!a.unbounded()).then_some(*p),
        (Topic::EulerStep, _) => {
            let h = euler_h(v);
            // Steps a hand calculation can follow: h small against every rate.
            let fastest = a.omega0.max(2.0 * a.p).max(p.omega);
            if h * fastest > 0.6 {
                return None;
            }
            let (x0, v0) = euler_start(v);
            let q = Params { x0, v0, ..*p };
            let qa = Analysis::new(&q);
            let n = euler_n(v);
            let t = n as f64 * h;
            // The exact x at the end must not be near 0, or a percentage means little.
            let scale = (0..=32)
                .map(|i| qa.x(t * f64::from(i) / 32.0).abs())
                .fold(0.0, f64::max);
            // A percentage to find must be one a student can work to 3 figures.
            let euler = euler_points(&q, h, n, false)[n].0;
            let percent = 100.0 * (euler - qa.x(t)).abs() / qa.x(t).abs();
            let fair = f != 2 || (1.0..=60.0).contains(&percent);
            (qa.x(t).abs() >= 0.2 * scale && scale > 0.0 && !qa.unbounded() && fair).then_some(q)
        }
        _ => Some(*p),
    }
}

pub(super) fn parts(topic: Topic, s: &Sheet, v: usize) -> Parts {
    match topic {
        Topic::TrialCoefficients => trial_coefficients(s, v),
        Topic::FirstOrderSystem => first_order_system(s, v),
        _ => euler_step(s, v),
    }
}

/// The normalised equation with the drive as the form asks: cos, sin.
fn normalised(s: &Sheet, sine: bool) -> String {
    let e = crate::describe::normalized_equation(s.a);
    if sine { e.replace("cos(", "sin(") } else { e }
}

fn trial_coefficients(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let pr = &a.params;
    let f = form(v, 3);
    let (re, im, _) = s.p_of_i_omega();
    let n2 = re * re + im * im;
    let fpm = a.force_per_mass;
    // `2.5`, or nothing when ω = 1: cos(2.5t), cos(t).
    let w = if s.w == "1" {
        String::new()
    } else {
        s.w.clone()
    };
    let intro = match (v / 3) % 3 {
        0 => format!(
            "A wing section of mass m = {} kg has displacement x (m) satisfying {}.",
            s.m,
            normalised(s, f == 1)
        ),
        1 => format!(
            "The equation of a wing section of mass m = {} kg, divided by m, is {}.",
            s.m,
            normalised(s, f == 1)
        ),
        _ => format!(
            "For a wing section (m = {} kg), x(t) satisfies {}.",
            s.m,
            normalised(s, f == 1)
        ),
    };
    if f == 2 {
        let w0 = if s.w0 == "1" {
            String::new()
        } else {
            s.w0.clone()
        };
        let d = fpm / (2.0 * a.omega0);
        let ask_text = match ask(v) {
            0 => format!(
                "The complementary function contains cos({w0}t) and sin({w0}t), so take the trial x = t(C cos({w0}t) + D sin({w0}t)). Find C and D (m/s)."
            ),
            1 => format!(
                "Find the particular integral in the form x = t(C cos({w0}t) + D sin({w0}t)): give C and D."
            ),
            _ => format!(
                "Explain why x = C cos({w0}t) + D sin({w0}t) fails here, and find C and D in the trial x = t(C cos({w0}t) + D sin({w0}t))."
            ),
        };
        let hints = vec![
            format!(
                "The CF is c1 cos({w0}t) + c2 sin({w0}t) (b = 0): the plain trial gives 0 = F0/m. Multiply by t."
            ),
            format!(
                "With x = t(C cos ω0t + D sin ω0t), x'' + ω0²x = 2ω0(D cos ω0t − C sin ω0t): equate with {} cos({w0}t).",
                s.fpm
            ),
            format!("So C = 0 and 2ω0·D = F0/m: D = {}/(2·{}).", s.fpm, s.w0),
        ];
        let solution = format!(
            "The trial is in the CF (b = 0, ω = ω0 = {} s⁻¹), so x = t(C cos ω0t + D sin ω0t).\n\
             x'' + ω0²x = 2ω0(D cos ω0t − C sin ω0t) = {} cos ω0t\n\
             C = 0, D = (F0/m)/(2ω0) = {}/(2·{}) = {} m/s: x_p = {}·t·sin({w0}t).",
            s.w0,
            s.fpm,
            s.fpm,
            s.w0,
            num(d),
            num(d)
        );
        let traps = vec![trap(
            &[0.0, fpm / a.omega0],
            "That drops the 2 from differentiating t·sin ω0t twice: x'' + ω0²x = 2ω0·D cos ω0t, so D = F0/(2mω0).",
        )];
        return (
            prompt(&intro, &ask_text),
            numbers(&[0.0, d]),
            hints,
            solution,
            traps,
        );
    }
    let sine = f == 1;
    let (c, d) = if sine {
        (-fpm * im / n2, fpm * re / n2)
    } else {
        (fpm * re / n2, fpm * im / n2)
    };
    let ask_text = match ask(v) {
        0 => format!(
            "Using the trial function x = C cos({w}t) + D sin({w}t), find the particular integral: give C and D (m)."
        ),
        1 => format!(
            "A particular integral has the form x = C cos({w}t) + D sin({w}t). Find the constants C and D."
        ),
        _ => format!(
            "By substituting x = C cos({w}t) + D sin({w}t) and equating the coefficients of cos({w}t) and sin({w}t), find C and D."
        ),
    };
    let (rhs_cos, rhs_sin) = if sine {
        ("0".to_string(), s.fpm.clone())
    } else {
        (s.fpm.clone(), "0".to_string())
    };
    let hints = vec![
        format!(
            "x' = −{w}C sin({w}t) + {w}D cos({w}t) and x'' = −{}C cos({w}t) − {}D sin({w}t): substitute.",
            num(pr.omega * pr.omega),
            num(pr.omega * pr.omega)
        ),
        format!(
            "cos: (ω0² − ω²)C + 2pω·D = {rhs_cos}; sin: −2pω·C + (ω0² − ω²)D = {rhs_sin}, with ω0² − ω² = {} and 2pω = {}.",
            num(re),
            num(im)
        ),
        format!(
            "Solve the pair: N = (ω0² − ω²)² + (2pω)² = {}, then C and D over N.",
            num(n2)
        ),
    ];
    let solution = format!(
        "Equating coefficients of cos({w}t) and sin({w}t):\n\
         {} = {rhs_cos}\n\
         {} = {rhs_sin}\n\
         N = {} + {} = {}\n\
         C = {} m, D = {} m (√(C² + D²) = {} m, the amplitude A).",
        linear(re, im),
        linear(-im, re),
        squared(re),
        squared(im),
        num(n2),
        num(c),
        num(d),
        num(c.hypot(d))
    );
    // x'' left out of the substitution: ω0² in place of ω0² − ω².
    let w0sq = a.omega0_sq;
    let n_slip = w0sq * w0sq + im * im;
    let slipped = if sine {
        [-fpm * im / n_slip, fpm * w0sq / n_slip]
    } else {
        [fpm * w0sq / n_slip, fpm * im / n_slip]
    };
    let mut traps = vec![trap(
        &slipped,
        "That leaves x'' out of the substitution: its −ω²C cos ωt and −ω²D sin ωt turn ω0² into ω0² − ω² in both equations.",
    )];
    if im != 0.0 && re != 0.0 {
        // One term only: one equation alone, the other unknown left out.
        let alone = if sine {
            [0.0, fpm / re]
        } else {
            [fpm / re, 0.0]
        };
        traps.push(named(
            &alone,
            Misconception::OneTrialTerm,
            "That is a trial with one term: a single term cannot satisfy both the cos and the sin equation once the damper couples them; keep both C and D.",
        ));
    }
    (
        prompt(&intro, &ask_text),
        numbers(&[c, d]),
        hints,
        solution,
        traps,
    )
}

/// `x²`, with a negative x in brackets: `2.75²`, `(−50)²`.
fn squared(x: f64) -> String {
    if x < 0.0 {
        format!("(−{})²", num(-x))
    } else {
        format!("{}²", num(x))
    }
}

/// `aC + bD` with the signs folded in: `2.75C + 20D`, `−20C + 2.75D`, `−50C`.
fn linear(a: f64, b: f64) -> String {
    let term = |x: f64, u: &str| format!("{}{u}", num(x.abs()));
    match (a == 0.0, b == 0.0) {
        (true, true) => "0".to_string(),
        (false, true) => format!("{}{}", if a < 0.0 { "−" } else { "" }, term(a, "C")),
        (true, false) => format!("{}{}", if b < 0.0 { "−" } else { "" }, term(b, "D")),
        (false, false) => format!(
            "{}{} {} {}",
            if a < 0.0 { "−" } else { "" },
            term(a, "C"),
            if b < 0.0 { "−" } else { "+" },
            term(b, "D")
        ),
    }
}

fn prompt(intro: &str, ask_text: &str) -> String {
    format!("{intro}\n{ask_text}")
}

fn first_order_system(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let pr = &a.params;
    let (m, k, b) = (pr.mass, pr.stiffness, pr.damping);
    let intro = s.free_intro(v);
    if form(v, 2) == 0 {
        let ask_text = match ask(v) {
            0 => "Writing v = x', the free motion becomes x' = v, v' = αx + βv. Find α and β.",
            1 => {
                "Express the free motion as the system (x, v)' = M(x, v) with v = x' and M = [[0, 1], [α, β]]. Give α and β."
            }
            _ => "Let v = dx/dt. Find the constants α and β for which dv/dt = αx + βv.",
        };
        let (alpha, beta) = (-k / m, -b / m);
        let hints = vec![
            "Make x'' the subject: m x'' = −k x − b x', then divide by m.".to_string(),
            format!(
                "v' = x'' = −(k/m)x − (b/m)v, with k/m = {}/{} and b/m = {}/{}.",
                s.k, s.m, s.b, s.m
            ),
        ];
        let solution = format!(
            "x'' = −(k/m)x − (b/m)x', so with v = x': x' = v, v' = −(k/m)x − (b/m)v\n\
             α = −k/m = −{}/{} = {} s⁻², β = −b/m = −{}/{} = {} s⁻¹\n\
             M = [[0, 1], [{}, {}]].",
            s.k,
            s.m,
            num(alpha),
            s.b,
            s.m,
            num(beta + 0.0),
            num(alpha),
            num(beta + 0.0)
        );
        let mut traps = vec![named(
            &[-k, -b],
            Misconception::NotDividedByM,
            "Those are −k and −b: the system needs x'' alone, so divide by m: α = −k/m, β = −b/m.",
        )];
        if b > 0.0 {
            traps.push(trap(
                &[alpha, -a.p],
                "That takes p = b/(2m) for the second entry: the matrix has −b/m = −2p.",
            ));
        }
        return (
            prompt(&intro, ask_text),
            numbers(&[alpha, beta + 0.0]),
            hints,
            solution,
            traps,
        );
    }
    let ask_text = match ask(v) {
        0 => "With v = x', the free motion is (x, v)' = M(x, v). Find the eigenvalues of M.",
        1 => {
            "Write the free motion as a first-order system in x and v = x', and find the eigenvalues of its matrix."
        }
        _ => "Find the eigenvalues λ of the matrix M = [[0, 1], [−k/m, −b/m]] of this wing.",
    };
    let [r1, r2] = a.roots.shown;
    let equation = crate::describe::characteristic_equation(a).replace('r', "λ");
    let hints = vec![
        "M = [[0, 1], [−k/m, −b/m]]; det(M − λI) = λ² + (b/m)λ + k/m.".to_string(),
        format!("{equation}: the characteristic equation, with λ for r."),
        format!("λ = −p ± √(p² − ω0²) with p = b/(2m) = {}.", s.p),
    ];
    let both = if r1 == r2 {
        format!(
            "λ = {} twice (a double eigenvalue)",
            crate::format::complex(r1, 4)
        )
    } else {
        format!(
            "λ = {} and {}",
            crate::format::complex(r1, 4),
            crate::format::complex(r2, 4)
        )
    };
    let solution = format!(
        "M = [[0, 1], [{}, {}]]\n\
         det(M − λI) = (−λ)(−b/m − λ) + k/m = λ² + (b/m)λ + k/m: {equation}\n\
         {both} s⁻¹, the characteristic roots.",
        num(-k / m),
        num(-b / m + 0.0),
    );
    let roots = |p: f64, w0sq: f64| {
        let r = crate::model::Roots::new(p, w0sq, p == 0.0).exact;
        [r[0].re, r[0].im, r[1].re, r[1].im]
    };
    let mut traps = vec![named(
        &roots(b / 2.0, k),
        Misconception::NotDividedByM,
        "Those solve λ² + bλ + k = 0: divide by m first, so the equation is λ² + (b/m)λ + k/m = 0.",
    )];
    if b > 0.0 {
        traps.push(named(
            &roots(s.slipped_p(), a.omega0_sq),
            Misconception::BOverMForP,
            format!(
                "That uses p = b/m; in λ = −p ± √(p² − ω0²), p = b/(2m) = {}.",
                s.p
            ),
        ));
    }
    let answer = [r1.re, r1.im, r2.re, r2.im];
    (
        prompt(&intro, ask_text),
        numbers(&answer),
        hints,
        solution,
        traps,
    )
}

/// Euler's points (x, v) from the wing's start with step h, for n steps; with
/// `new_slope` the slip of moving x with the velocity just found.
fn euler_points(p: &Params, h: f64, n: usize, new_slope: bool) -> Vec<(f64, f64)> {
    let mut out = vec![(p.x0, p.v0)];
    let (mut x, mut v) = (p.x0, p.v0);
    for i in 0..n {
        let t = i as f64 * h;
        let acc = (p.force * (p.omega * t).cos() - p.damping * v - p.stiffness * x) / p.mass;
        let v1 = v + h * acc;
        x += h * if new_slope { v1 } else { v };
        v = v1;
        out.push((x, v));
    }
    out
}

/// A factor in a product, a negative one in brackets: `0.2`, `(−0.2)`.
fn bracketed(x: f64) -> String {
    if x < 0.0 {
        format!("(−{})", exact(-x))
    } else {
        exact(x)
    }
}

/// A number for a prompt: 5 significant figures.
fn five(x: f64) -> String {
    crate::format::sig(x, 5)
}

fn euler_step(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let pr = &a.params;
    let (h, n) = (euler_h(v), euler_n(v));
    let t = n as f64 * h;
    let pts = euler_points(pr, h, n, false);
    let (xn, vn) = pts[n];
    let f = form(v, 3);
    let exact_x = a.x(t);
    // As the prompt prints it: the percentage is worked from that.
    let exact_shown: f64 = five(exact_x).parse().unwrap_or(exact_x);
    let rate = if s.w == "1" {
        String::new()
    } else {
        s.w.clone()
    };
    let damper = if a.p > 0.0 {
        format!(" − {}v", num(2.0 * a.p))
    } else {
        String::new()
    };
    let system = format!(
        "With v = x', x' = v and v' = −{}x{damper} + {}cos({rate}t).",
        s.w0sq, s.fpm
    );
    let start = format!(
        "It starts from x(0) = {} m, x'(0) = {} m/s.",
        exact(pr.x0),
        exact(pr.v0)
    );
    let ask_text = match (f, ask(v)) {
        (0, 0) => format!(
            "Use Euler's method with step h = {} s to estimate x at t = {} s.",
            exact(h),
            exact(t)
        ),
        (0, 1) => format!(
            "Take {n} steps of Euler's method, h = {} s, and give the estimate of x({}) in m.",
            exact(h),
            exact(t)
        ),
        (0, _) => format!(
            "Applying x(n+1) = x(n) + h·v(n), v(n+1) = v(n) + h·v'(n) with h = {} s, find x after {n} steps.",
            exact(h)
        ),
        (1, 0) => format!(
            "Use Euler's method with step h = {} s to estimate the velocity x' at t = {} s.",
            exact(h),
            exact(t)
        ),
        (1, 1) => format!(
            "Take {n} steps of Euler's method, h = {} s, and give the estimate of v = x' at t = {} s, in m/s.",
            exact(h),
            exact(t)
        ),
        (1, _) => format!(
            "Applying Euler's method to the system with h = {} s, find v after {n} steps.",
            exact(h)
        ),
        (_, 0) => format!(
            "The exact solution gives x({}) = {} m. Use Euler's method with h = {} s to estimate x({}) and find the percentage error of the estimate.",
            exact(t),
            five(exact_x),
            exact(h),
            exact(t)
        ),
        (_, 1) => format!(
            "Estimate x at t = {} s by Euler's method with step h = {} s. The true value is {} m: find the percentage error (a number, without the %).",
            exact(t),
            exact(h),
            five(exact_x)
        ),
        (_, _) => format!(
            "After {n} Euler steps of h = {} s, by what percentage does the estimate of x differ from the exact x({}) = {} m?",
            exact(h),
            exact(t),
            five(exact_x)
        ),
    };
    let prompt = format!("{}\n{system} {start}\n{ask_text}", s.intro(v));
    let step_line = |i: usize| {
        let (x, vv) = pts[i];
        format!(
            "t = {}: x = {}, v = {}",
            exact(i as f64 * h),
            five(x),
            five(vv)
        )
    };
    let (x1, v1) = pts[1];
    let hints = vec![
        "x(n+1) = x(n) + h·v(n) and v(n+1) = v(n) + h·v'(n), both with the values at the start of the step.".to_string(),
        format!(
            "First step: x1 = {} + {}·{} = {}, v1 = {} + {}·(−{}·{} − {}·{} + {}) = {}.",
            exact(pr.x0),
            exact(h),
            bracketed(pr.v0),
            five(x1),
            exact(pr.v0),
            exact(h),
            s.w0sq,
            bracketed(pr.x0),
            num(2.0 * a.p),
            bracketed(pr.v0),
            s.fpm,
            five(v1)
        ),
        format!(
            "Keep going to t = {} s: {n} steps in all.",
            exact(t)
        ),
    ];
    let mut lines: Vec<String> = (0..=n).map(step_line).collect();
    let slipped = euler_points(pr, h, n, true)[n];
    let fewer = pts[n - 1];
    let more = euler_points(pr, h, n + 1, false)[n + 1];
    let percent = 100.0 * (xn - exact_shown).abs() / exact_shown.abs();
    let (answer, traps) = match f {
        0 => {
            lines.push(format!("x({}) ≈ {} m.", exact(t), five(xn)));
            (
                xn,
                vec![
                    named(
                        &[slipped.0],
                        Misconception::EulerNewSlope,
                        "That moves x with the new v: Euler's step uses v(n), the velocity at the start of the step.",
                    ),
                    named(
                        &[fewer.0],
                        Misconception::EulerStepCount,
                        format!(
                            "That is after {} steps; t = {} s takes {n}.",
                            n - 1,
                            exact(t)
                        ),
                    ),
                    named(
                        &[more.0],
                        Misconception::EulerStepCount,
                        format!(
                            "That is after {} steps; t = {} s takes {n}.",
                            n + 1,
                            exact(t)
                        ),
                    ),
                ],
            )
        }
        1 => {
            lines.push(format!("x'({}) ≈ {} m/s.", exact(t), five(vn)));
            (
                vn,
                vec![
                    named(
                        &[slipped.1],
                        Misconception::EulerNewSlope,
                        "That moves x with the new v, which changes every later slope: each step uses the values at its start.",
                    ),
                    named(
                        &[fewer.1],
                        Misconception::EulerStepCount,
                        format!(
                            "That is after {} steps; t = {} s takes {n}.",
                            n - 1,
                            exact(t)
                        ),
                    ),
                    named(
                        &[more.1],
                        Misconception::EulerStepCount,
                        format!(
                            "That is after {} steps; t = {} s takes {n}.",
                            n + 1,
                            exact(t)
                        ),
                    ),
                ],
            )
        }
        _ => {
            lines.push(format!(
                "Error = 100·|{} − {}|/|{}| = {}%.",
                five(xn),
                five(exact_shown),
                five(exact_shown),
                num(percent)
            ));
            (
                percent,
                vec![
                    named(
                        &[100.0 * (xn - exact_shown).abs() / xn.abs()],
                        Misconception::ErrorOfEstimate,
                        "That divides by the estimate: a percentage error is measured against the exact value.",
                    ),
                    named(
                        &[100.0 * (slipped.0 - exact_shown).abs() / exact_shown.abs()],
                        Misconception::EulerNewSlope,
                        "That estimate moved x with the new v: Euler's step uses v(n), from the start of the step.",
                    ),
                    named(
                        &[100.0 * (fewer.0 - exact_shown).abs() / exact_shown.abs()],
                        Misconception::EulerStepCount,
                        format!("That uses {} steps; t = {} s takes {n}.", n - 1, exact(t)),
                    ),
                ],
            )
        }
    };
    (prompt, numbers(&[answer]), hints, lines.join("\n"), traps)
}
