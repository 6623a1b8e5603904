//! Sampled curves for the figures, and the numerical residual check, built once per change
//! of parameters (never per frame).

use super::analysis::Analysis;
use super::energy::Ledger;
use std::cell::OnceCell;

/// Points per curve: enough for a smooth braille line at 200 columns.
pub const SAMPLES: usize = 241;

/// Most points on the X(t) curves, for the longest windows (100 cycles, a dozen a cycle).
pub const MAX_TIME_SAMPLES: usize = 1201;

/// The most cycles of the fastest vibration drawn one by one; a longer window (a slow
/// build-up, a long beat) draws X(t) as the band it fills.
pub const MAX_CYCLES: f64 = 100.0;

/// What the X(t) window was chosen to show.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Window {
    /// The transient and its dying away (or a few cycles when there is none).
    Settling,
    /// Undamped, off resonance: one whole beat, which lasts `beat` seconds.
    Beat { beat: f64 },
    /// No settling: growth without bound, or free motion that never fades.
    Other,
}

/// Everything the plots draw, sampled from one [`Analysis`].
#[derive(Debug, Clone, PartialEq)]
pub struct Curves {
    /// Plot window for X(t): 0 ≤ t ≤ t_end, s.
    pub t_end: f64,
    /// (t, X(t))
    pub displacement: Vec<(f64, f64)>,
    /// (t, x_p(t))
    pub particular: Vec<(f64, f64)>,
    /// (t, envelope of x_c(t)): the largest |x_c| from t on, drawn from peak to peak of
    /// |x_c| as an exponential, so it lies on or above |x_c| and touches it at those
    /// peaks. Empty when the transient does not decay (undamped).
    pub envelope: Vec<(f64, f64)>,
    /// Largest |X|, |x_p| or envelope value in the window (for the y axis), m: every
    /// plotted value lies within ±x_max.
    pub x_max: f64,
    /// The largest |X(t)| in the window and where: (t, |X|), each peak of the samples
    /// refined by a golden-section search.
    pub largest: Option<(f64, f64)>,
    /// What the window shows, for the words beside the plot.
    pub window: Window,
    /// Some(cycles) when the window holds more than `MAX_CYCLES` cycles: then
    /// `displacement` runs back and forth between the upper and lower bounds of X over
    /// each cycle (drawn, it fills the band X(t) sweeps) and `particular` between ±A.
    pub banded: Option<f64>,
    /// Frequency window for A(ω) and φ(ω): 0 ≤ ω ≤ omega_end, s⁻¹.
    pub omega_end: f64,
    /// (ω, A(ω)), clipped to a_max where the curve runs off the chart.
    pub amplitude: Vec<(f64, f64)>,
    /// Top of the A(ω) chart, m.
    pub a_max: f64,
    /// (ω, φ(ω)), rad.
    pub phase: Vec<(f64, f64)>,
    /// Largest |m·X'' + b·X' + k·X − F0·cos ωt| over the window, with X'' found by a
    /// central difference of X'(t): an independent check that X(t) solves the equation.
    pub residual: f64,
    /// The same residual relative to the largest of the terms m·X'', b·X', k·X and F0.
    pub relative_residual: f64,
    /// The phase plane's window, 0 ≤ t ≤ phase_end (at most eight periods of the X(t)
    /// window's start), s.
    pub phase_end: f64,
    /// The step of the wing's Euler ladder chosen ([`Curves::with_euler_step`]).
    pub euler_step: usize,
    /// The time Euler's points are checked at, as the student chose it
    /// ([`Curves::with_euler_check`]); None: the tutor's [`super::system::check_time`].
    pub euler_check: Option<f64>,
    /// The paths of the phase plane and Euler's run, worked out on first use (only the
    /// phase plane and the lesson on the system need them): [`Curves::phase_paths`],
    /// [`Curves::euler`].
    paths: OnceCell<PhasePaths>,
    euler: OnceCell<super::system::EulerRun>,
    /// The energy account over the window, worked out the first time a figure asks
    /// ([`Curves::ledger`]): only the energy figure needs it, and every frame of it
    /// would otherwise integrate it again.
    ledger: OnceCell<Vec<Ledger>>,
}

impl Curves {
    pub fn new(a: &Analysis) -> Curves {
        let omega = a.params.omega;
        // The fastest vibration on show: the drive's, and the wing's own when it rings
        // (an overdamped wing has an ω0 but does not vibrate at it).
        let natural = if a.damped_frequency.is_some() {
            a.omega0
        } else {
            0.0
        };
        let fastest = omega.max(natural);
        // The slowest decay of the free motion: the root nearest 0.
        let slowest_decay = a
            .roots
            .exact
            .iter()
            .map(|r| -r.re)
            .filter(|&rate| rate > 0.0)
            .fold(f64::INFINITY, f64::min);
        let period = if fastest > 0.0 {
            std::f64::consts::TAU / fastest
        } else if slowest_decay.is_finite() {
            // No vibration at all: scale time by the slowest decay.
            1.0 / slowest_decay
        } else {
            10.0
        };
        // Undamped and off resonance, with a transient: X beats once every 2π/|ω − ω0|.
        let beat = (a.p == 0.0
            && a.omega0 > 0.0
            && omega > 0.0
            && !a.unbounded()
            && !a.at_omega0()
            && a.params.force != 0.0
            && (a.c1 != 0.0 || a.c2 != 0.0))
            .then(|| std::f64::consts::TAU / (omega - a.omega0).abs());
        let (t_end, window) = match (a.settling_time, beat) {
            // Room for the transient and a few cycles of the drive, but a drive far slower
            // than the decay must not squash the transient against the left edge.
            (Some(ts), _) if ts > 0.0 => (
                (ts * 1.25).max((3.0 * period).min(4.0 * ts)),
                Window::Settling,
            ),
            (Some(_), _) => (3.0 * period, Window::Settling),
            (None, Some(tb)) => (tb.max(8.0 * period), Window::Beat { beat: tb }),
            (None, None) => (8.0 * period, Window::Other),
        };
        let t_end = if t_end.is_finite() && t_end > 0.0 {
            t_end
        } else {
            10.0
        };
        let cycles = t_end / period;
        let banded =
            (cycles.is_finite() && cycles > MAX_CYCLES && !a.unbounded()).then_some(cycles);

        // A long window (a lightly damped wing) holds many cycles: keep about a dozen
        // samples a cycle there, so the plot and its scale do not alias.
        let n = if banded.is_some() {
            // Two points (top and bottom of the band) for each of 300 steps: finer than
            // any plot's columns.
            601
        } else if cycles.is_finite() {
            ((12.0 * cycles) as usize).clamp(SAMPLES, MAX_TIME_SAMPLES)
        } else {
            SAMPLES
        };
        let mut displacement = Vec::with_capacity(n);
        let mut particular = Vec::with_capacity(n);
        let decays = a.p > 0.0 && !a.unbounded();
        let mut x_max: f64 = 0.0;
        let amp = a.amplitude().unwrap_or(0.0);
        // Where the band is widest: the time its bound is largest at, between samples.
        let mut widest = (0.0, f64::NEG_INFINITY);
        for i in 0..n {
            let t = t_end * i as f64 / (n - 1) as f64;
            let (x, xp) = if banded.is_some() {
                let half = 0.5 * t_end / (n - 1) as f64;
                let (lo, hi, at) = band_over(a, (t - half).max(0.0), (t + half).min(t_end));
                if hi > widest.1 {
                    widest = (at, hi);
                }
                let up = i % 2 == 0;
                (if up { hi } else { lo }, if up { amp } else { -amp })
            } else {
                (a.x(t), a.particular_at(t).0)
            };
            displacement.push((t, x));
            particular.push((t, xp));
            x_max = x_max.max(x.abs()).max(xp.abs());
        }
        let size = |t: f64| a.x(t).abs();
        let largest = if banded.is_some() {
            // Near the widest point of the band, the largest swing of X itself.
            (widest.1 > f64::NEG_INFINITY)
                .then_some(widest)
                .map(|(t, _)| {
                    let span = 2.0 * period;
                    let (lo, hi) = ((t - span).max(0.0), (t + span).min(t_end));
                    let near: Vec<(f64, f64)> = (0..=64)
                        .map(|i| {
                            let u = lo + (hi - lo) * i as f64 / 64.0;
                            (u, a.x(u))
                        })
                        .collect();
                    peaks(&near, &size, 0.0)
                        .into_iter()
                        .max_by(|p, q| p.1.total_cmp(&q.1))
                        .unwrap_or((t, size(t)))
                })
        } else {
            peaks(&displacement, &size, 0.96)
                .into_iter()
                .filter(|p| p.1.is_finite())
                .max_by(|p, q| p.1.total_cmp(&q.1))
        };
        let rings = a.damped_frequency.is_some();
        let envelope = if !decays {
            Vec::new()
        } else if banded.is_some() && rings {
            // Cycles too many to draw: e^(−pt)·√(c1² + c2²) touches |x_c| once a half cycle.
            (0..n)
                .map(|i| {
                    let t = t_end * i as f64 / (n - 1) as f64;
                    (t, a.envelope(t))
                })
                .collect()
        } else {
            let transient: Vec<(f64, f64)> = (0..n)
                .map(|i| {
                    let t = t_end * i as f64 / (n - 1) as f64;
                    (t, a.transient_x(t))
                })
                .collect();
            let tail = {
                // The first peak of |x_c| past the window, if it comes within a cycle.
                let beyond: Vec<(f64, f64)> = (0..=24)
                    .map(|i| {
                        let t = t_end + period.min(t_end) * i as f64 / 24.0;
                        (t, a.transient_x(t))
                    })
                    .collect();
                peaks(&beyond, &|t| a.transient_x(t).abs(), 0.0)
                    .into_iter()
                    .map(|p| p.1)
                    .fold(0.0, f64::max)
            };
            upper_envelope(&transient, tail, &|t| a.transient_x(t).abs())
        };
        for &(_, e) in &envelope {
            x_max = x_max.max(e);
        }
        // x_p's own peak belongs on the scale even if no sample lands on it, and so does
        // X's.
        x_max = x_max
            .max(a.amplitude().unwrap_or(0.0))
            .max(largest.map_or(0.0, |p| p.1));
        if !x_max.is_finite() || x_max == 0.0 {
            x_max = 1.0;
        }

        let omega_end = [
            2.0 * a.omega0,
            1.5 * omega,
            2.0 * a.resonance.omega_r().unwrap_or(0.0),
        ]
        .into_iter()
        .fold(0.0, f64::max);
        let omega_end = if omega_end > 0.0 { omega_end } else { 1.0 };
        let mut amplitude = Vec::with_capacity(n);
        let mut phase = Vec::with_capacity(n);
        let mut finite_max: f64 = 0.0;
        let mut raw = Vec::with_capacity(n);
        let n = SAMPLES;
        for i in 0..n {
            let w = omega_end * i as f64 / (n - 1) as f64;
            let amp = a.amplitude_at(w);
            // A(0) = F0/k overflows to ∞ for a spring of k ≈ 1e-310: leave it out of the
            // scale, or the whole axis reads "undefined".
            if let Some(v) = amp.filter(|v| v.is_finite()) {
                finite_max = finite_max.max(v);
            }
            raw.push((w, amp));
            phase.push((w, a.phase_at(w)));
        }
        let reference = [
            a.resonance.peak_amplitude(),
            a.amplitude(),
            a.amplitude_at(0.0).filter(|v| v.is_finite()),
        ]
        .into_iter()
        .flatten()
        .fold(0.0, f64::max);
        let a_max = if finite_max == 0.0 {
            // F0 = 0: A is 0 everywhere; any scale will do, so take 1 m.
            1.0
        } else if a.p == 0.0 || a.omega0 == 0.0 {
            // Unbounded somewhere: show up to a few times the response away from the pole.
            let base = if reference > 0.0 {
                reference
            } else {
                finite_max
            };
            (3.0 * base).min(finite_max).max(f64::MIN_POSITIVE)
        } else {
            (1.1 * finite_max).max(f64::MIN_POSITIVE)
        };
        for (w, amp) in raw {
            amplitude.push((w, amp.map_or(a_max, |v| v.min(a_max))));
        }

        let (residual, relative_residual) = residual(a, t_end);
        let phase_end = phase_window(a, t_end);
        Curves {
            t_end,
            displacement,
            particular,
            envelope,
            x_max,
            largest,
            window,
            banded,
            omega_end,
            amplitude,
            a_max,
            phase,
            residual,
            relative_residual,
            phase_end,
            euler_step: super::system::DEFAULT_STEP,
            euler_check: None,
            paths: OnceCell::new(),
            euler: OnceCell::new(),
            ledger: OnceCell::new(),
        }
    }

    /// These curves with Euler's method at step `index` of the wing's ladder
    /// ([`super::system::ladder`]; 0 is the largest, clamped to the last).
    pub fn with_euler_step(mut self, index: usize) -> Curves {
        self.set_euler_step(index);
        self
    }

    /// Euler's method at step `index` of the ladder from now on (see
    /// [`Curves::with_euler_step`]).
    pub fn set_euler_step(&mut self, index: usize) {
        let index = index.min(super::system::LADDER - 1);
        if index != self.euler_step {
            self.euler_step = index;
            self.euler = OnceCell::new();
        }
    }

    /// These curves with Euler's points checked against the exact motion at `check`
    /// (None: the tutor's check time).
    pub fn with_euler_check(mut self, check: Option<f64>) -> Curves {
        self.set_euler_check(check);
        self
    }

    /// Euler's check time from now on (see [`Curves::with_euler_check`]).
    pub fn set_euler_check(&mut self, check: Option<f64>) {
        if check != self.euler_check {
            self.euler_check = check;
            self.euler = OnceCell::new();
        }
    }

    /// (X, X') and (x_c, x_c') over the phase plane's window, for the Analysis these
    /// curves were sampled from: the wing's path in the phase plane and the free motion
    /// its transient is.
    pub fn phase_paths(&self, a: &Analysis) -> &PhasePaths {
        self.paths.get_or_init(|| phase_paths(a, self.phase_end))
    }

    /// Euler's method on the wing at the chosen step, over the phase plane's window.
    pub fn euler(&self, a: &Analysis) -> &super::system::EulerRun {
        self.euler.get_or_init(|| {
            super::system::EulerRun::new(a, self.euler_step, self.phase_end, self.euler_check)
        })
    }

    /// The energy account at `LEDGER_STEPS` + 1 times over the window of X(t), for the
    /// Analysis these curves were sampled from; worked out once, then kept.
    pub fn ledger(&self, a: &Analysis) -> &[Ledger] {
        self.ledger
            .get_or_init(|| super::energy::ledger(a, self.t_end, LEDGER_STEPS))
    }
}

/// Samples along each path of the phase plane.
pub const PHASE_SAMPLES: usize = 601;

/// The phase plane's window: the X(t) window, cut to eight periods of the wing's time
/// scale (a path drawn over a hundred turns fills its ring and says nothing more), and
/// never shorter than the time Euler is checked at.
fn phase_window(a: &Analysis, t_end: f64) -> f64 {
    let check = super::system::check_time(a);
    let scale = 8.0 * check;
    t_end.min(scale).max(check)
}

/// Two paths in the phase plane over the same times.
#[derive(Debug, Clone, PartialEq)]
pub struct PhasePaths {
    /// (X(t), X'(t)): the wing's own path.
    pub whole: Vec<(f64, f64)>,
    /// (x_c(t), x_c'(t)): the free motion its transient is.
    pub free: Vec<(f64, f64)>,
}

/// (X, X') and (x_c, x_c') at [`PHASE_SAMPLES`] times over [0, end].
fn phase_paths(a: &Analysis, end: f64) -> PhasePaths {
    let n = PHASE_SAMPLES;
    let (whole, free) = (0..n)
        .map(|i| {
            let t = end * i as f64 / (n - 1) as f64;
            (a.at(t), a.transient(t))
        })
        .unzip();
    PhasePaths { whole, free }
}

/// Steps of the energy account over the window (the energy figure's resolution).
pub const LEDGER_STEPS: usize = 200;

/// The bounds (lower, upper) of X over the cycle around t, for a window of too many
/// cycles to draw. With x_p = Re[P·e^(iωt)] and, when the wing rings,
/// x_c = Re[C·e^((−p + iω_d)t)] with C = c1 − i·c2, X = Re[e^(iωt)·Z(t)] where
/// Z = P + C·e^(−pt)·e^(i(ω_d − ω)t) changes slowly, so |X| ≤ |Z| and the band is ±|Z|.
/// When x_c does not ring it is itself slow, and the band is x_c ± A.
/// The band X(t) sweeps out over [t0, t1]: its bounds there and the time the upper
/// bound is largest at. For a ringing wing the bound |P + c·e^((−p + i(ω_d − ω))t)| (see
/// [`band`]) turns at the beat |ω_d − ω|, which may be far faster than the plot's
/// samples: it is followed at a few points a beat, and over a stretch of many beats it
/// reaches |P| + |c|·e^(−p·t0) (the two parts in step), which is taken directly, so the
/// band is never the aliased samples of a fast turn (at ω = 700 they gave 7.146e-6 m for
/// a largest |X| of 8.127e-6 m).
fn band_over(a: &Analysis, t0: f64, t1: f64) -> (f64, f64, f64) {
    let (Some(wd), Some(_)) = (a.damped_frequency, a.gain()) else {
        let (lo, hi) = band(a, t0);
        return (lo, hi, t0);
    };
    let beat = (wd - a.params.omega).abs();
    let turns = (t1 - t0) * beat / std::f64::consts::TAU;
    if turns.is_finite() && turns > 2.0 {
        let big_p = (num_complex::Complex64::new(a.force_per_mass, 0.0) / a.p_of_i_omega).norm();
        let c = a.c1.hypot(a.c2) * (-a.p * t0).exp();
        return (-(big_p + c), big_p + c, t0);
    }
    // A few points a beat (turns ≤ 2 here, so at most 17).
    let n = if turns.is_finite() {
        ((turns * 8.0).ceil() as usize).max(1)
    } else {
        1
    };
    let mut out = (f64::INFINITY, f64::NEG_INFINITY, t0);
    for j in 0..=n {
        let t = t0 + (t1 - t0) * j as f64 / n as f64;
        let (lo, hi) = band(a, t);
        out.0 = out.0.min(lo);
        if hi > out.1 {
            out.1 = hi;
            out.2 = t;
        }
    }
    out
}

fn band(a: &Analysis, t: f64) -> (f64, f64) {
    let amp = a.amplitude().unwrap_or(0.0);
    match (a.damped_frequency, a.gain()) {
        (Some(wd), Some(_)) => {
            let fm = a.force_per_mass;
            let big_p = num_complex::Complex64::new(fm, 0.0) / a.p_of_i_omega;
            let c = num_complex::Complex64::new(a.c1, -a.c2);
            let turn = num_complex::Complex64::new(-a.p * t, (wd - a.params.omega) * t).exp();
            let z = (big_p + c * turn).norm();
            (-z, z)
        }
        _ => {
            let xc = a.transient_x(t);
            (xc - amp, xc + amp)
        }
    }
}

/// The peaks of |f| among samples (t, f(t)) whose sampled size is at least `share` of the
/// largest, each refined by a golden-section search of `size` between its neighbours, and
/// the two ends: (t, size).
fn peaks(samples: &[(f64, f64)], size: &dyn Fn(f64) -> f64, share: f64) -> Vec<(f64, f64)> {
    let n = samples.len();
    if n == 0 {
        return Vec::new();
    }
    let top = samples.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
    let mut out = vec![
        (samples[0].0, samples[0].1.abs()),
        (samples[n - 1].0, samples[n - 1].1.abs()),
    ];
    for i in 1..n.saturating_sub(1) {
        let (before, here, after) = (
            samples[i - 1].1.abs(),
            samples[i].1.abs(),
            samples[i + 1].1.abs(),
        );
        if here >= before && here >= after && stands_out(here, before, after) && here >= share * top
        {
            out.push(golden_max(
                size,
                samples[i - 1].0,
                samples[i + 1].0,
                (samples[i].0, here),
            ));
        }
    }
    out
}

/// Whether a sampled peak rises above its neighbours by more than rounding: a plateau
/// (a transient frozen at a constant) has nothing between its samples to find.
fn stands_out(here: f64, before: f64, after: f64) -> bool {
    here > 0.0 && here - before.min(after) > 1e-9 * here
}

/// The largest value of `size` on [lo, hi] near the sampled best point.
fn golden_max(size: &dyn Fn(f64) -> f64, mut lo: f64, mut hi: f64, best: (f64, f64)) -> (f64, f64) {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut m1, mut m2) = (hi - g * (hi - lo), lo + g * (hi - lo));
    let (mut f1, mut f2) = (size(m1), size(m2));
    for _ in 0..24 {
        if f1 < f2 {
            lo = m1;
            m1 = m2;
            f1 = f2;
            m2 = lo + g * (hi - lo);
            f2 = size(m2);
        } else {
            hi = m2;
            m2 = m1;
            f2 = f1;
            m1 = hi - g * (hi - lo);
            f1 = size(m1);
        }
    }
    let found = if f1 > f2 { (m1, f1) } else { (m2, f2) };
    if found.1 > best.1 { found } else { best }
}

/// An upper envelope of |x_c| over the samples that touches it: the largest |x_c| from t
/// on (with `tail` for what comes after the window), and from each peak of |x_c| to the
/// next lower one no less than the exponential through the two, so that for a ringing
/// wing it falls from peak to peak as e^(−pt) does. The peaks are refined between
/// samples, so the envelope is on or above |x_c| at every sample and equal to it at every
/// peak that nothing later outgrows (and along stretches where |x_c| itself falls).
fn upper_envelope(
    transient: &[(f64, f64)],
    tail: f64,
    size: &dyn Fn(f64) -> f64,
) -> Vec<(f64, f64)> {
    let n = transient.len();
    // From the right: the running largest |x_c| (peaks refined), and the peaks that set it.
    let mut running = vec![0.0; n];
    let mut touch: Vec<(f64, f64)> = Vec::new();
    let mut best = tail;
    if let Some(&(t, _)) = transient.last().filter(|p| p.1.abs() < tail) {
        // Past the window |x_c| rises again to `tail`: the envelope ends there.
        touch.push((t, tail));
    }
    // Peaks far below the largest are refined no further: invisible on the plot, and the
    // samples themselves already bound |x_c| there.
    let top = transient.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
    for i in (0..n).rev() {
        let here = transient[i].1.abs();
        let inner = i > 0 && i + 1 < n;
        let is_peak =
            !inner || (here >= transient[i - 1].1.abs() && here >= transient[i + 1].1.abs());
        let value = if is_peak
            && inner
            && here >= 1e-3 * top
            && stands_out(here, transient[i - 1].1.abs(), transient[i + 1].1.abs())
        {
            golden_max(
                size,
                transient[i - 1].0,
                transient[i + 1].0,
                (transient[i].0, here),
            )
        } else {
            (transient[i].0, here)
        };
        if is_peak && value.1 >= best {
            touch.push(value);
        }
        best = best.max(value.1);
        running[i] = best;
    }
    touch.reverse();
    let mut out = Vec::with_capacity(n);
    let mut k = 0;
    for (i, &(t, _)) in transient.iter().enumerate() {
        while k < touch.len() && touch[k].0 < t {
            k += 1;
        }
        let chord = match (k.checked_sub(1).map(|j| touch[j]), touch.get(k)) {
            (Some((ta, ea)), Some(&(tb, eb))) if tb > ta && ea > 0.0 && eb > 0.0 => {
                ea * (eb / ea).powf((t - ta) / (tb - ta))
            }
            _ => 0.0,
        };
        out.push((t, chord.max(running[i])));
    }
    out
}

/// max |m·X'' + b·X' + k·X − F0·cos ωt| at a few times in [0, t_end], with X'' from a
/// central difference of X' (step chosen for the time scale of the motion).
fn residual(a: &Analysis, t_end: f64) -> (f64, f64) {
    let pr = &a.params;
    // The fastest time scale of the motion, and never slower than the plot window: a
    // fixed floor made h vanish against t for very slow wings (m = 1e50 kg), and the
    // difference quotient then measured rounding, not X''.
    let rate = pr
        .omega
        .max(a.omega0)
        .max(a.roots.exact[1].norm())
        .max(1.0 / t_end);
    let h = 1e-4 / rate;
    let mut worst: f64 = 0.0;
    let mut scale = pr.force.abs();
    for i in 1..=7 {
        let t = t_end * i as f64 / 8.0;
        let (x, v) = a.at(t);
        let acc = (a.at(t + h).1 - a.at(t - h).1) / (2.0 * h);
        let terms = [pr.mass * acc, pr.damping * v, pr.stiffness * x];
        let rhs = pr.force * (pr.omega * t).cos();
        worst = worst.max((terms.iter().sum::<f64>() - rhs).abs());
        scale = terms.iter().fold(scale, |s, term| s.max(term.abs()));
    }
    // Relative to the largest single term, so it reads the same for any units.
    let scale = if scale > 0.0 { scale } else { 1.0 };
    (worst, worst / scale)
}
