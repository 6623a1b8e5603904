//! The equation as a first-order system, as the IB course writes it. With v = x',
//!
//! ```text
//! x' = v
//! v' = −(k/m)·x − (b/m)·v + (F0/m)·cos(ωt)
//! ```
//!
//! that is (x, v)' = M·(x, v) + (0, F(t)/m) with M = [[0, 1], [−k/m, −b/m]]. The
//! eigenvalues of M solve det(M − λI) = λ² + (b/m)·λ + k/m = 0, the characteristic
//! equation, so they are the characteristic roots; their kind names the phase portrait
//! (a spiral, a node, a degenerate node or a centre). Euler's method steps the system
//! with a step h: (x, v)ₙ₊₁ = (x, v)ₙ + h·(vₙ, −ω0²xₙ − 2p·vₙ + F(tₙ)/m).

use super::analysis::Analysis;
use super::params::Params;
use super::roots::DampingCase;
use super::tolerance;
use num_complex::Complex64;
use std::f64::consts::TAU;

/// The matrix M = [[0, 1], [−k/m, −b/m]] of the free system, row by row.
pub fn matrix(p: &Params) -> [[f64; 2]; 2] {
    [[0.0, 1.0], [-p.stiffness / p.mass, -p.damping / p.mass]]
}

/// The eigenvalues of a 2×2 matrix, from its trace and determinant: λ² − tr·λ + det = 0,
/// the one with the larger real part (or +i) first. A discriminant that is only rounding
/// beside tr²/4 and det is 0, as for the characteristic roots.
pub fn eigenvalues(m: [[f64; 2]; 2]) -> [Complex64; 2] {
    let tr = m[0][0] + m[1][1];
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let half = tr / 2.0;
    let disc = tolerance::snap(half.mul_add(half, -det), (half * half).max(det.abs()));
    if disc >= 0.0 {
        let s = disc.sqrt();
        // The root of larger size without cancellation, the other from the product det.
        let big = if half <= 0.0 { half - s } else { half + s };
        let small = if big != 0.0 { det / big } else { 0.0 };
        let (hi, lo) = if small >= big {
            (small, big)
        } else {
            (big, small)
        };
        [Complex64::new(hi, 0.0), Complex64::new(lo, 0.0)]
    } else {
        let s = (-disc).sqrt();
        [Complex64::new(half, s), Complex64::new(half, -s)]
    }
}

/// The kind of phase portrait of the free system (x against v), named by its eigenvalues.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Portrait {
    /// Imaginary eigenvalues (undamped): closed ellipses round the origin.
    Centre,
    /// Complex eigenvalues with a negative real part (underdamped): paths spiral in.
    Spiral,
    /// A repeated real eigenvalue (critically damped): paths come in along one line.
    DegenerateNode,
    /// Two negative real eigenvalues (overdamped): paths come in along the slower
    /// eigenvector's line.
    Node,
    /// No spring, with a damper: eigenvalues 0 and −b/m; every point of the x axis is a
    /// rest point, and each path runs straight to one of them.
    RestLine,
    /// No spring and no damper: a double eigenvalue 0; v never changes and x drifts.
    Drift,
}

impl Portrait {
    pub fn of(a: &Analysis) -> Portrait {
        if a.omega0 == 0.0 {
            return if a.p > 0.0 {
                Portrait::RestLine
            } else {
                Portrait::Drift
            };
        }
        match a.case() {
            DampingCase::Undamped => Portrait::Centre,
            DampingCase::Underdamped => Portrait::Spiral,
            DampingCase::CriticallyDamped => Portrait::DegenerateNode,
            DampingCase::Overdamped => Portrait::Node,
        }
    }

    /// Its name with an article: "a stable spiral".
    pub fn name(self) -> &'static str {
        match self {
            Portrait::Centre => "a centre",
            Portrait::Spiral => "a stable spiral",
            Portrait::DegenerateNode => "a degenerate (improper) node",
            Portrait::Node => "a stable node",
            Portrait::RestLine => "a line of rest points",
            Portrait::Drift => "a drift at constant speed",
        }
    }

    /// What the free paths do, in a few words.
    pub fn paths(self) -> &'static str {
        match self {
            Portrait::Centre => "closed ellipses round the origin, never reaching it",
            Portrait::Spiral => "paths that spiral in to the origin, once round each free period",
            Portrait::DegenerateNode => {
                "paths that come in to the origin along the one line v = −p·x, without circling"
            }
            Portrait::Node => {
                "paths that come in to the origin without circling, at the last along the slower line v = r1·x"
            }
            Portrait::RestLine => {
                "straight paths of slope −b/m, each stopping on the x axis, where every point is at rest"
            }
            Portrait::Drift => {
                "horizontal paths: the speed never changes, so x drifts for ever (every point of the x axis is at rest)"
            }
        }
    }
}

/// Steps of Euler's method offered for one wing (`e` in the tutor goes through them).
pub const LADDER: usize = 5;
/// The step a wing starts with: the second largest of its ladder.
pub const DEFAULT_STEP: usize = 1;
/// Most Euler steps kept for a figure: past it the points are not drawn further.
pub const MAX_STEPS: usize = 5_000;

/// The largest of 1, 2 and 5 times a power of ten that is at most `v` (> 0).
fn one_two_five_below(v: f64) -> f64 {
    let p = 10f64.powf(v.log10().floor());
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|m| m * p)
        .find(|&t| t <= v * (1.0 + 1e-9))
        .unwrap_or(p)
}

/// The 1, 2 or 5 times a power of ten nearest `v` (> 0) on a log scale.
fn one_two_five_nearest(v: f64) -> f64 {
    let below = one_two_five_below(v);
    let mantissa = (below / 10f64.powf(below.log10().floor())).round();
    // The next one up: 1 → 2, 2 → 5, 5 → 10.
    let next = below * if mantissa == 2.0 { 2.5 } else { 2.0 };
    if (v / below).ln() <= (next / v).ln() {
        below
    } else {
        next
    }
}

/// The wing's time scale: a period of the drive or of the spring, whichever is shorter,
/// or 1/(2p) with neither, or 1 s with nothing at all.
fn time_scale(a: &Analysis) -> f64 {
    let fastest = a.omega0.max(a.params.omega);
    let t = if fastest > 0.0 {
        TAU / fastest
    } else if a.p > 0.0 {
        1.0 / (2.0 * a.p)
    } else {
        1.0
    };
    if t.is_finite() && t > 0.0 { t } else { 1.0 }
}

/// The time Euler's estimate is compared with the exact value at: about one period,
/// rounded to 1, 2 or 5 times a power of ten, so every step of the ladder reaches it
/// in a whole number of steps (a 1-2-5 step at most a fifth of a 1-2-5 time divides it).
pub fn check_time(a: &Analysis) -> f64 {
    one_two_five_nearest(time_scale(a))
}

/// The check times `E` in the tutor goes through, round from the tutor's own: ½, 1, 2
/// and 4 times [`check_time`] (about half a period to four periods).
pub fn check_times(a: &Analysis) -> [f64; 4] {
    let t = check_time(a);
    [0.5 * t, t, 2.0 * t, 4.0 * t]
}

/// The check time after `now` in [`check_times`]: the next larger, round to the smallest
/// (a time of the student's own between two goes to the next above it).
pub fn next_check_time(a: &Analysis, now: f64) -> f64 {
    let times = check_times(a);
    times
        .into_iter()
        .find(|&t| t > now * (1.0 + 1e-9))
        .unwrap_or(times[0])
}

/// The latest check time a step h reaches within [`MAX_STEPS`] steps.
pub fn latest_check(h: f64) -> f64 {
    MAX_STEPS as f64 * h
}

/// The steps offered, largest first: 1, 2 and 5 times powers of ten from the largest
/// that is at most a twentieth of the check time and at most 0.2/|λ| for the fastest
/// eigenvalue (and 0.2/ω for the drive), down four more. Euler's error over a period is
/// about π·|λ|·h, so the largest step is off by tens of percent there and the smallest
/// by about one.
pub fn ladder(a: &Analysis) -> [f64; LADDER] {
    let fastest = a
        .roots
        .exact
        .iter()
        .map(|r| r.norm())
        .fold(a.params.omega, f64::max);
    let mut top = check_time(a) / 20.0;
    if fastest > 0.0 && fastest.is_finite() && 0.2 / fastest > 0.0 {
        top = top.min(0.2 / fastest);
    }
    let mut h = one_two_five_below(top);
    let mut out = [h; LADDER];
    for slot in out.iter_mut().skip(1) {
        h = one_two_five_below(h * (1.0 - 1e-6));
        *slot = h;
    }
    out
}

/// One Euler step of the wing's system from (t, x, v) with step h.
fn step(p: &Params, t: f64, x: f64, v: f64, h: f64) -> (f64, f64) {
    let force = p.force * (p.omega * t).cos();
    let accel = (force - p.damping * v - p.stiffness * x) / p.mass;
    (x + h * v, v + h * accel)
}

/// Euler's points (t, x, v) from (x0, v0) at t = 0, h, 2h, … for `steps` steps.
pub fn euler(p: &Params, h: f64, steps: usize) -> Vec<(f64, f64, f64)> {
    let mut out = Vec::with_capacity(steps + 1);
    let (mut x, mut v) = (p.x0, p.v0);
    out.push((0.0, x, v));
    for n in 0..steps {
        let t = n as f64 * h;
        (x, v) = step(p, t, x, v, h);
        out.push(((n + 1) as f64 * h, x, v));
    }
    out
}

/// Euler's method on one wing with one step: its points, and the comparison with the
/// exact motion at the check time (the tutor's [`check_time`], or the student's).
#[derive(Debug, Clone, PartialEq)]
pub struct EulerRun {
    /// Which step of the ladder (0 is the largest).
    pub index: usize,
    pub h: f64,
    /// (t, x, v) from t = 0 by steps of h to the end of the window (or [`MAX_STEPS`]).
    pub points: Vec<(f64, f64, f64)>,
    /// The time of the comparison: the check time asked for, rounded to a whole number
    /// of steps (at least one, at most [`MAX_STEPS`]).
    pub t_check: f64,
    pub steps_to_check: usize,
    /// Euler's (x, v) at the check time, and the exact (X, X').
    pub euler_at_check: (f64, f64),
    pub exact_at_check: (f64, f64),
}

impl EulerRun {
    /// Step `index` of the wing's ladder (clamped), run over the window [0, `t_end`] and
    /// compared with the exact motion at `check` (None, or a time that is not positive
    /// and finite: the tutor's [`check_time`]).
    pub fn new(a: &Analysis, index: usize, t_end: f64, check: Option<f64>) -> EulerRun {
        let index = index.min(LADDER - 1);
        let t_check = check
            .filter(|t| t.is_finite() && *t > 0.0)
            .unwrap_or_else(|| check_time(a));
        let h = Some(ladder(a)[index])
            .filter(|h| h.is_finite() && *h > 0.0)
            .unwrap_or(t_check / 20.0);
        // Whole steps, never more than MAX_STEPS (a NaN ratio counts as one step).
        let count = |span: f64, round: fn(f64) -> f64| {
            let n = round(span / h);
            if n.is_finite() && n >= 1.0 {
                n.min(MAX_STEPS as f64) as usize
            } else if n.is_nan() || n < 1.0 {
                1
            } else {
                MAX_STEPS
            }
        };
        let steps_to_check = count(t_check, f64::round);
        let steps = count(t_end.max(t_check), f64::ceil).max(steps_to_check);
        let points = euler(&a.params, h, steps);
        let euler_at_check = points
            .get(steps_to_check)
            .map_or((f64::NAN, f64::NAN), |&(_, x, v)| (x, v));
        let exact_at_check = a.at(steps_to_check as f64 * h);
        EulerRun {
            index,
            h,
            points,
            t_check: steps_to_check as f64 * h,
            steps_to_check,
            euler_at_check,
            exact_at_check,
        }
    }

    /// The first step: (x1, v1) = (x0 + h·v0, v0 + h·(−ω0²x0 − 2p·v0 + F0/m)).
    pub fn first(&self) -> (f64, f64) {
        self.points.get(1).map_or((0.0, 0.0), |&(_, x, v)| (x, v))
    }

    /// The percentage error of Euler's x at the check time, 100·|x_E − x|/|x|, or None
    /// when the exact x is too near 0 there for a percentage to mean much (under a
    /// twentieth of the largest |X| up to then).
    pub fn percent_error(&self, a: &Analysis) -> Option<f64> {
        let exact = self.exact_at_check.0;
        let scale = (0..=64)
            .map(|i| a.x(self.t_check * f64::from(i) / 64.0).abs())
            .fold(0.0, f64::max);
        let e = self.euler_at_check.0;
        (exact.is_finite() && e.is_finite() && exact.abs() >= 0.05 * scale && exact != 0.0)
            .then(|| 100.0 * (e - exact).abs() / exact.abs())
    }
}

/// With no damper and no drive, what one Euler step multiplies the energy
/// ½m·v² + ½k·x² by: exactly 1 + ω0²h².
pub fn energy_gain(a: &Analysis, h: f64) -> f64 {
    1.0 + a.omega0_sq * h * h
}

/// What one Euler step multiplies the size of the free motion by along its slower
/// eigenvalue: |1 + hλ|, against e^(Re λ·h) for the exact motion.
pub fn step_factor(a: &Analysis, h: f64) -> (f64, f64) {
    let [l1, l2] = eigenvalues(matrix(&a.params));
    let slow = if (Complex64::new(1.0, 0.0) + l1 * h).norm()
        >= (Complex64::new(1.0, 0.0) + l2 * h).norm()
    {
        l1
    } else {
        l2
    };
    (
        (Complex64::new(1.0, 0.0) + slow * h).norm(),
        (slow.re * h).exp(),
    )
}

/// The largest step for which Euler's free motion of an underdamped (or undamped) wing
/// does not grow: |1 + hλ|² = 1 − 2ph + ω0²h² ≤ 1, so h ≤ 2p/ω0². None without a spring.
pub fn stable_step(a: &Analysis) -> Option<f64> {
    (a.omega0_sq > 0.0).then(|| 2.0 * a.p / a.omega0_sq)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_eigenvalues_of_the_matrix_are_the_roots_in_every_regime() {
        for (name, p) in crate::model::regimes::audit() {
            let a = Analysis::new(&p);
            let e = eigenvalues(matrix(&p));
            for (x, r) in e.iter().zip(a.roots.shown) {
                let scale = r.norm().max(a.omega0).max(a.p);
                assert!((x - r).norm() <= 1e-9 * scale, "{name}: {e:?} vs {r:?}");
            }
        }
    }

    #[test]
    fn each_damping_case_has_its_portrait() {
        let w = Params::airplane_w();
        let of = |b: f64| Portrait::of(&Analysis::new(&Params { damping: b, ..w }));
        assert_eq!(of(0.0), Portrait::Centre);
        assert_eq!(of(1800.0), Portrait::Spiral);
        assert_eq!(of(5400.0), Portrait::DegenerateNode);
        assert_eq!(of(9000.0), Portrait::Node);
        let free = Params {
            stiffness: 0.0,
            ..w
        };
        assert_eq!(Portrait::of(&Analysis::new(&free)), Portrait::RestLine);
        let loose = Params {
            damping: 0.0,
            ..free
        };
        assert_eq!(Portrait::of(&Analysis::new(&loose)), Portrait::Drift);
    }

    #[test]
    fn the_ladder_is_round_and_reaches_the_check_time_in_whole_steps() {
        for (name, p) in crate::model::regimes::audit() {
            let a = Analysis::new(&p);
            let t = check_time(&a);
            let steps = ladder(&a);
            for w in steps.windows(2) {
                assert!(w[1] < w[0], "{name}: {steps:?}");
            }
            for h in steps {
                let n = t / h;
                assert!((n - n.round()).abs() < 1e-6, "{name}: {t} / {h}");
                assert!(n >= 20.0 - 1e-9, "{name}: {t} / {h}");
            }
        }
        let a = Analysis::new(&Params::airplane_w());
        assert_eq!(check_time(&a), 2.0);
        assert_eq!(ladder(&a), [0.05, 0.02, 0.01, 0.005, 0.002]);
    }

    #[test]
    fn euler_adds_the_energy_one_plus_omega0_sq_h_sq_each_step_with_no_damping() {
        let p = Params {
            damping: 0.0,
            force: 0.0,
            x0: 0.1,
            ..Params::airplane_w()
        };
        let a = Analysis::new(&p);
        let h = 0.1;
        let pts = euler(&p, h, 40);
        let energy = |x: f64, v: f64| 0.5 * p.mass * v * v + 0.5 * p.stiffness * x * x;
        for w in pts.windows(2) {
            let ratio = energy(w[1].1, w[1].2) / energy(w[0].1, w[0].2);
            assert!((ratio - energy_gain(&a, h)).abs() < 1e-12, "{ratio}");
        }
    }

    #[test]
    fn euler_converges_to_the_exact_motion_as_h_shrinks() {
        let a = Analysis::new(&Params {
            x0: 0.1,
            ..Params::airplane_w()
        });
        let errors: Vec<f64> = (0..LADDER)
            .map(|i| {
                let run = EulerRun::new(&a, i, 1.0, None);
                (run.euler_at_check.0 - run.exact_at_check.0).abs()
            })
            .collect();
        for w in errors.windows(2) {
            assert!(w[1] < w[0], "{errors:?}");
        }
        // First order: a tenth of the step, about a tenth of the error.
        let ratio = errors[4] / errors[1];
        assert!((0.05..0.2).contains(&ratio), "{ratio}");
    }
}
