//! Shared by the integration tests: an independent high-precision reference for X(t), the
//! scale that errors are measured against, and generators for every regime of the model.
//!
//! The reference knows nothing of the crate's formulas (no roots, no ERF, no divided
//! differences, no transcendental functions). It integrates the augmented linear system
//!
//!   x' = v,   v' = −(k/m)·x − (b/m)·v + c,   c' = −ω·s,   s' = ω·c,
//!
//! with c(0) = F0/m and s(0) = 0 (so c(t) = (F0/m)·cos ωt), by the Taylor series of the
//! matrix exponential, in double-double arithmetic (about 32 significant digits), starting
//! from the exact f64 values of the seven parameters.
// Each test binary uses a different part of this module.
#![allow(dead_code)]

use resonance::model::{Analysis, Params};
use std::ops::{Add, Div, Mul, Neg, Sub};

// ---------------------------------------------------------------------------------------
// Double-double arithmetic: a value is hi + lo with |lo| ≤ ulp(hi)/2.
// ---------------------------------------------------------------------------------------

/// A double-double number, exact to about 2⁻¹⁰⁶ relative.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dd {
    pub hi: f64,
    pub lo: f64,
}

/// s + e = a + b exactly (Knuth).
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e)
}

/// s + e = a + b exactly, when |a| ≥ |b| (Dekker).
fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let e = b - (s - a);
    (s, e)
}

/// p + e = a·b exactly, with a fused multiply-add.
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let e = a.mul_add(b, -p);
    (p, e)
}

impl Dd {
    pub const ZERO: Dd = Dd { hi: 0.0, lo: 0.0 };
    pub const ONE: Dd = Dd { hi: 1.0, lo: 0.0 };

    pub fn new(x: f64) -> Dd {
        Dd { hi: x, lo: 0.0 }
    }

    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    pub fn abs(self) -> Dd {
        if self.hi < 0.0 { -self } else { self }
    }
}

impl From<f64> for Dd {
    fn from(x: f64) -> Dd {
        Dd::new(x)
    }
}

impl Neg for Dd {
    type Output = Dd;
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl Add for Dd {
    type Output = Dd;
    /// The accurate ("IEEE") double-double sum.
    fn add(self, y: Dd) -> Dd {
        let (s, e) = two_sum(self.hi, y.hi);
        let (t, f) = two_sum(self.lo, y.lo);
        let (s, e) = quick_two_sum(s, e + t);
        let (hi, lo) = quick_two_sum(s, e + f);
        Dd { hi, lo }
    }
}

impl Sub for Dd {
    type Output = Dd;
    fn sub(self, y: Dd) -> Dd {
        self + (-y)
    }
}

impl Mul for Dd {
    type Output = Dd;
    fn mul(self, y: Dd) -> Dd {
        let (p, e) = two_prod(self.hi, y.hi);
        let e = e + (self.hi * y.lo + self.lo * y.hi);
        let (hi, lo) = quick_two_sum(p, e);
        Dd { hi, lo }
    }
}

impl Div for Dd {
    type Output = Dd;
    /// Long division with three f64 quotient digits.
    fn div(self, y: Dd) -> Dd {
        let q1 = self.hi / y.hi;
        let r = self - y * Dd::new(q1);
        let q2 = r.hi / y.hi;
        let r = r - y * Dd::new(q2);
        let q3 = r.hi / y.hi;
        let (hi, lo) = quick_two_sum(q1, q2);
        Dd { hi, lo } + Dd::new(q3)
    }
}

// ---------------------------------------------------------------------------------------
// The reference integrator.
// ---------------------------------------------------------------------------------------

type Mat = [[Dd; 4]; 4];
type Vec4 = [Dd; 4];

fn mat_mul(a: &Mat, b: &Mat) -> Mat {
    let mut out = [[Dd::ZERO; 4]; 4];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            let mut acc = Dd::ZERO;
            for (l, bl) in b.iter().enumerate() {
                if a[i][l].hi != 0.0 && bl[j].hi != 0.0 {
                    acc = acc + a[i][l] * bl[j];
                }
            }
            *cell = acc;
        }
    }
    out
}

fn mat_vec(a: &Mat, y: &Vec4) -> Vec4 {
    let mut out = [Dd::ZERO; 4];
    for (i, o) in out.iter_mut().enumerate() {
        let mut acc = Dd::ZERO;
        for (j, yj) in y.iter().enumerate() {
            if a[i][j].hi != 0.0 {
                acc = acc + a[i][j] * *yj;
            }
        }
        *o = acc;
    }
    out
}

/// Number of Taylor terms per step; with ‖hM‖∞ ≤ 1/2 the tail after 34 terms is below
/// 0.5³⁵/35! ≈ 1e-51, far under double-double rounding.
const TAYLOR_TERMS: usize = 34;
/// Largest ‖hM‖∞ of one step.
const STEP_NORM: f64 = 0.5;

/// X(t), X'(t) of m·x'' + b·x' + k·x = F0·cos ωt, x(0) = x0, x'(0) = v0, to ~30 digits.
pub struct Reference {
    /// The system matrix in the scaled state [σ·x, v, c/σ, s/σ], σ a power of two (so
    /// scaling is exact) near the fastest rate, which keeps ‖M‖ close to that rate.
    m: Mat,
    norm: f64,
    sigma: f64,
    start: Vec4,
    step_norm: f64,
}

impl Reference {
    pub fn new(params: &Params) -> Reference {
        Reference::with_step_norm(params, STEP_NORM)
    }

    /// The same with steps of ‖hM‖∞ ≤ `step_norm` (≤ 1/2), to check the reference against
    /// itself.
    pub fn with_step_norm(params: &Params, step_norm: f64) -> Reference {
        assert!(step_norm > 0.0 && step_norm <= STEP_NORM);
        let mass = Dd::new(params.mass);
        let a = Dd::new(params.stiffness) / mass; // ω0² = k/m
        let b2 = Dd::new(params.damping) / mass; // 2p = b/m
        let f = Dd::new(params.force) / mass; // F0/m
        let w = Dd::new(params.omega);
        let rate = [a.hi.sqrt(), b2.hi, params.omega]
            .into_iter()
            .fold(0.0, f64::max);
        // With no rate at all (a free mass under a constant force) any σ works, and M is
        // nilpotent (M³ = 0), so one step of any length is exact.
        let nilpotent = rate == 0.0;
        let rate = if nilpotent { 1.0 } else { rate };
        let sigma = 2f64.powi(rate.log2().round() as i32);
        let s = Dd::new(sigma);
        let z = Dd::ZERO;
        let m = [
            [z, s, z, z],
            [-(a / s), -b2, s, z],
            [z, z, z, -w],
            [z, z, w, z],
        ];
        let norm = m
            .iter()
            .map(|row| row.iter().map(|c| c.to_f64().abs()).sum::<f64>())
            .fold(0.0, f64::max);
        let norm = if nilpotent { 0.0 } else { norm };
        let start = [Dd::new(params.x0) * s, Dd::new(params.v0), f / s, Dd::ZERO];
        Reference {
            m,
            norm,
            sigma,
            start,
            step_norm,
        }
    }

    /// e^{hM} by its Taylor series (requires ‖hM‖ ≤ 1/2).
    fn step_matrix(&self, h: Dd) -> Mat {
        let mut hm = self.m;
        for row in hm.iter_mut() {
            for c in row.iter_mut() {
                *c = *c * h;
            }
        }
        let mut term = [[Dd::ZERO; 4]; 4];
        for (i, row) in term.iter_mut().enumerate() {
            row[i] = Dd::ONE;
        }
        let mut sum = term;
        for n in 1..=TAYLOR_TERMS {
            term = mat_mul(&term, &hm);
            let inv = Dd::new(n as f64);
            for (srow, trow) in sum.iter_mut().zip(term.iter_mut()) {
                for (sc, tc) in srow.iter_mut().zip(trow.iter_mut()) {
                    *tc = *tc / inv;
                    *sc = *sc + *tc;
                }
            }
        }
        sum
    }

    /// (X(t), X'(t)) at each of `times` (sorted, ≥ 0), as double-doubles rounded to f64,
    /// with the largest |X| and |X'| met at any step on the way.
    pub fn run(&self, times: &[f64]) -> Run {
        let mut y = self.start;
        let mut now = 0.0f64;
        let sigma = Dd::new(self.sigma);
        let x_of = |y: &Vec4| (y[0] / sigma).to_f64();
        let mut run = Run {
            values: Vec::with_capacity(times.len()),
            max_x: x_of(&y).abs(),
            max_v: y[1].to_f64().abs(),
        };
        for &t in times {
            assert!(t >= now, "reference times must be sorted and ≥ 0");
            // t − now exactly, as a double-double.
            let (dh, dl) = two_sum(t, -now);
            let delta = Dd { hi: dh, lo: dl };
            let dt = delta.to_f64();
            if dt > 0.0 {
                let steps = ((dt * self.norm / self.step_norm).ceil() as usize).max(1);
                let h = delta / Dd::new(steps as f64);
                let e = self.step_matrix(h);
                for _ in 0..steps {
                    y = mat_vec(&e, &y);
                    run.max_x = run.max_x.max(x_of(&y).abs());
                    run.max_v = run.max_v.max(y[1].to_f64().abs());
                }
            }
            now = t;
            run.values.push((x_of(&y), y[1].to_f64()));
        }
        run
    }

    /// (X(t), X'(t)) at each of `times` (sorted, ≥ 0).
    pub fn at_times(&self, times: &[f64]) -> Vec<(f64, f64)> {
        self.run(times).values
    }
}

/// What [`Reference::run`] found.
pub struct Run {
    pub values: Vec<(f64, f64)>,
    /// max |X| and |X'| over every step from 0 to the last time (steps are at most
    /// 1/(2‖M‖) apart, many per period, so these are the solution's size on the window).
    pub max_x: f64,
    pub max_v: f64,
}

// ---------------------------------------------------------------------------------------
// How an error is measured.
// ---------------------------------------------------------------------------------------

/// The fastest rate in the problem, Ω = max(ω0, ω, p), or 1/T when all three are zero.
pub fn rate(params: &Params, t_max: f64) -> f64 {
    let w0 = (params.stiffness / params.mass).sqrt();
    let p = params.damping / (2.0 * params.mass);
    let r = w0.max(params.omega).max(p);
    if r > 0.0 { r } else { 1.0 / t_max.max(1.0) }
}

/// The scales that errors in X and in X' are divided by:
///
///   S_x = max( max_{0≤t≤T} |X(t)|, |x0|, |F0/m|/Ω² ),
///   S_v = max( max_{0≤t≤T} |X'(t)|, |v0|, |F0/m|/Ω ),
///
/// the largest the solution gets on the sampled window [0, T] (read off every step of the
/// reference, not only at the sampled times, which can all fall near zeros of an
/// oscillation), or the size the inputs give it when that is larger: |F0/m|/Ω² is how far
/// the force moves the mass within a time 1/Ω. Ω is [`rate`].
pub fn scales(params: &Params, run: &Run, t_max: f64) -> (f64, f64) {
    let omega = rate(params, t_max);
    let f = (params.force / params.mass).abs();
    let sx = run.max_x.max(params.x0.abs()).max(f / (omega * omega));
    let sv = run.max_v.max(params.v0.abs()).max(f / omega);
    (sx, sv)
}

/// The worst relative errors of Analysis::at against the reference over `times`.
#[derive(Debug, Clone, Copy, Default)]
pub struct Errors {
    pub x: f64,
    pub v: f64,
    /// The time of the worst of the two.
    pub worst_t: f64,
}

impl Errors {
    pub fn max(&self) -> f64 {
        self.x.max(self.v)
    }
}

pub fn errors(params: &Params, times: &[f64]) -> Errors {
    let analysis = Analysis::new(params);
    let run = Reference::new(params).run(times);
    let t_max = times.iter().copied().fold(0.0, f64::max);
    let (sx, sv) = scales(params, &run, t_max);
    let mut e = Errors::default();
    for (&t, &(xr, vr)) in times.iter().zip(run.values.iter()) {
        let (x, v) = analysis.at(t);
        assert!(
            x.is_finite() && v.is_finite(),
            "X({t}) = {x}, X'({t}) = {v}"
        );
        let ex = if sx > 0.0 {
            (x - xr).abs() / sx
        } else {
            x.abs()
        };
        let ev = if sv > 0.0 {
            (v - vr).abs() / sv
        } else {
            v.abs()
        };
        if ex.max(ev) > e.max() {
            e.worst_t = t;
        }
        e.x = e.x.max(ex);
        e.v = e.v.max(ev);
    }
    e
}

// ---------------------------------------------------------------------------------------
// Every regime of the model, generated from uniform numbers in [0, 1).
// ---------------------------------------------------------------------------------------

/// The regimes the property tests sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Regime {
    Underdamped,
    /// b² = 4mk exactly in f64.
    Critical,
    Overdamped,
    /// b = 0, ω anywhere (not tuned to ω0).
    Undamped,
    /// k = 0, with or without damping and drive frequency.
    NoSpring,
    /// ω = 0: a constant force.
    ZeroOmega,
    /// b = 2√(mk)(1 ± ε), ε from 1e-14 to 1e-3.
    NearCritical,
    /// b = 0, ω = ω0(1 ± ε), ε from 1e-14 to 1e-3.
    NearPureResonance,
    /// b = 0 and ω² = k/m exactly in f64.
    PureResonance,
    /// ζ from 1e-8 to 1e-2 and ω = ω0(1 ± ε), ε from 1e-12 to 1e-1.
    LightDampingNearOmega0,
    /// Always x0 ≠ 0 and v0 ≠ 0, damping anywhere from 0 to heavy, F0 sometimes 0.
    InitialConditions,
}

impl Regime {
    pub const ALL: [Regime; 11] = [
        Regime::Underdamped,
        Regime::Critical,
        Regime::Overdamped,
        Regime::Undamped,
        Regime::NoSpring,
        Regime::ZeroOmega,
        Regime::NearCritical,
        Regime::NearPureResonance,
        Regime::PureResonance,
        Regime::LightDampingNearOmega0,
        Regime::InitialConditions,
    ];
}

/// 10^(lo + (hi − lo)·u)
fn log_uniform(u: f64, lo: f64, hi: f64) -> f64 {
    10f64.powf(lo + (hi - lo) * u)
}

fn sign(u: f64) -> f64 {
    if u < 0.5 { -1.0 } else { 1.0 }
}

/// A dyadic mass 2^j (j from −3 to 7) and a dyadic ω0 = n/8 (n from 1 to 64), so that
/// k = m·ω0² and b = 2m·ω0 are exact.
fn dyadic(u_m: f64, u_w: f64) -> (f64, f64) {
    let m = 2f64.powi((-3.0 + 10.0 * u_m).round() as i32);
    let w0 = (1.0 + (63.0 * u_w).floor()) / 8.0;
    (m, w0)
}

/// One test case: parameters (all within their rules) and sorted sample times from 0.
#[derive(Debug, Clone)]
pub struct Case {
    pub regime: Regime,
    pub params: Params,
    pub times: Vec<f64>,
}

/// Fractions of the window at which X is sampled (t = 0 always included).
const FRACTIONS: [f64; 10] = [
    0.0, 0.000_37, 0.0123, 0.071, 0.19, 0.333, 0.5, 0.618, 0.87, 1.0,
];

impl Case {
    /// Builds a case of `regime` from twelve uniform numbers in [0, 1).
    pub fn generate(regime: Regime, u: [f64; 12]) -> Case {
        let mut m = log_uniform(u[0], -1.0, 3.0);
        let mut w0 = log_uniform(u[1], -1.0, 1.0);
        let mut zeta = 0.0;
        let mut ratio = 3.0 * u[3]; // ω/ω0
        let mut no_spring = false;
        let mut exact_b = None;
        let mut exact_omega = None;
        let mut force_on = true;
        let mut ic_always = false;
        match regime {
            Regime::Underdamped => zeta = 0.01 + 0.98 * u[2],
            Regime::Critical => {
                let (mm, ww) = dyadic(u[0], u[1]);
                m = mm;
                w0 = ww;
                exact_b = Some(2.0 * m * w0);
            }
            Regime::Overdamped => zeta = 1.01 * log_uniform(u[2], 0.0, 30f64.log10()),
            Regime::Undamped => {}
            Regime::NoSpring => {
                no_spring = true;
                // b = 2m·p with p up to 10, or 0 one time in five.
                zeta = if u[2] < 0.2 {
                    0.0
                } else {
                    log_uniform(u[2], -1.0, 1.0)
                };
                exact_omega = Some(if u[3] < 0.2 {
                    0.0
                } else {
                    log_uniform(u[3], -1.0, 1.0)
                });
            }
            Regime::ZeroOmega => {
                zeta = if u[2] < 0.2 {
                    0.0
                } else {
                    log_uniform(u[2], -3.0, 1.5)
                };
                ratio = 0.0;
            }
            Regime::NearCritical => {
                let eps = log_uniform(u[2], -14.0, -3.0);
                let k = m * w0 * w0;
                exact_b = Some(2.0 * (m * k).sqrt() * (1.0 + sign(u[4]) * eps));
            }
            Regime::NearPureResonance => {
                let eps = log_uniform(u[2], -14.0, -3.0);
                ratio = 1.0 + sign(u[4]) * eps;
            }
            Regime::PureResonance => {
                let (mm, ww) = dyadic(u[0], u[1]);
                m = mm;
                w0 = ww;
                exact_omega = Some(w0);
            }
            Regime::LightDampingNearOmega0 => {
                zeta = log_uniform(u[2], -8.0, -2.0);
                ratio = 1.0 + sign(u[4]) * log_uniform(u[3], -12.0, -1.0);
            }
            Regime::InitialConditions => {
                zeta = if u[2] < 0.1 { 0.0 } else { 5.0 * u[2] };
                force_on = u[4] >= 0.3;
                ic_always = true;
            }
        }
        let k = if no_spring { 0.0 } else { m * w0 * w0 };
        let rate_for_b = if no_spring { 1.0 } else { w0 };
        let b = exact_b.unwrap_or(2.0 * m * zeta * rate_for_b);
        let omega = exact_omega.unwrap_or(ratio * w0);
        let p = b / (2.0 * m);
        let w0_eff = (k / m).sqrt();
        let fast = w0_eff
            .max(omega)
            .max(p)
            .max(if no_spring { 0.1 } else { 0.0 });
        // F0/m from 0.1 to 10 (either sign), or none.
        let f = if force_on {
            sign(u[5]) * log_uniform(u[6], -1.0, 1.0)
        } else {
            0.0
        };
        let force = f * m;
        // x0 and v0 on the scale the force gives (or 1 without one); zero half the time
        // each, unless the regime is about them.
        let len = if f != 0.0 {
            f.abs() / (fast * fast)
        } else {
            1.0
        };
        let x0 = if ic_always || u[7] < 0.5 {
            sign(u[8]) * len * log_uniform(u[8], -1.0, 1.0)
        } else {
            0.0
        };
        let v0 = if ic_always || u[9] < 0.5 {
            sign(u[10]) * len * fast * log_uniform(u[10], -1.0, 1.0)
        } else {
            0.0
        };
        let params = Params::new(m, k, b, force, omega, x0, v0)
            .unwrap_or_else(|e| panic!("generated parameters break a rule: {e}"));
        // A window of 10 to 50 units of 1/Ω.
        let window = (10.0 + 40.0 * u[11]) / fast;
        let times = FRACTIONS.iter().map(|fr| fr * window).collect();
        Case {
            regime,
            params,
            times,
        }
    }
}

/// A small deterministic generator (SplitMix64) for surveys outside proptest.
pub struct SplitMix(pub u64);

impl SplitMix {
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }

    pub fn uniforms(&mut self) -> [f64; 12] {
        std::array::from_fn(|_| self.next_f64())
    }
}
