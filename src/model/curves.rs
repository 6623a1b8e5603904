//! Sampled curves for the figures, and the numerical residual check, built once per change
//! of parameters (never per frame).

use super::analysis::Analysis;

/// Points per curve: enough for a smooth braille line at 200 columns.
pub const SAMPLES: usize = 241;

/// Most points on the X(t) curves, for the longest windows (40 cycles).
pub const MAX_TIME_SAMPLES: usize = 601;

/// Everything the plots draw, sampled from one [`Analysis`].
#[derive(Debug, Clone, PartialEq)]
pub struct Curves {
    /// Plot window for X(t): 0 ≤ t ≤ t_end, s.
    pub t_end: f64,
    /// (t, X(t))
    pub displacement: Vec<(f64, f64)>,
    /// (t, x_p(t))
    pub particular: Vec<(f64, f64)>,
    /// (t, envelope of x_c(t)); empty when the transient does not decay (undamped).
    pub envelope: Vec<(f64, f64)>,
    /// Largest |X|, |x_p| or envelope value in the window (for the y axis), m.
    pub x_max: f64,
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
        let t_end = match a.settling_time {
            // Room for the transient and a few cycles of the drive, but a drive far slower
            // than the decay must not squash the transient against the left edge.
            Some(ts) if ts > 0.0 => (ts * 1.25).clamp((3.0 * period).min(4.0 * ts), 40.0 * period),
            Some(_) => 3.0 * period,
            None => 8.0 * period,
        };
        let t_end = if t_end.is_finite() && t_end > 0.0 {
            t_end
        } else {
            10.0
        };

        // A long window (a lightly damped wing) holds many cycles: keep about a dozen
        // samples a cycle there, so the plot and its scale do not alias.
        let cycles = t_end / period;
        let n = if cycles.is_finite() {
            ((12.0 * cycles) as usize).clamp(SAMPLES, MAX_TIME_SAMPLES)
        } else {
            SAMPLES
        };
        let mut displacement = Vec::with_capacity(n);
        let mut particular = Vec::with_capacity(n);
        let mut envelope = Vec::new();
        let decays = a.p > 0.0;
        let mut x_max: f64 = 0.0;
        for i in 0..n {
            let t = t_end * i as f64 / (n - 1) as f64;
            let x = a.x(t);
            let xp = a.particular_at(t).0;
            displacement.push((t, x));
            particular.push((t, xp));
            x_max = x_max.max(x.abs()).max(xp.abs());
            if decays {
                let e = a.envelope(t);
                envelope.push((t, e));
            }
        }
        // x_p's own peak belongs on the scale even if no sample lands on it. (The envelope
        // can start far above X, a fast decay: it does not set the scale.)
        x_max = x_max.max(a.amplitude().unwrap_or(0.0));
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
        Curves {
            t_end,
            displacement,
            particular,
            envelope,
            x_max,
            omega_end,
            amplitude,
            a_max,
            phase,
            residual,
            relative_residual,
        }
    }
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
