//! Energy and power: what the wing holds (kinetic ½m·x'² and potential ½k·x²), what the
//! damper has taken (∫b·x'² dt) and the drive has given (∫F·x' dt) along X(t); the
//! steady state's energy per cycle and mean power; P(ω), its peak at ω0 and its
//! half-power points; Q read as energy; the gain in decibels for a Bode plot.
//! Pure functions of an [`Analysis`].

use super::Analysis;
use std::f64::consts::PI;

/// The energy account at one time t, in J.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ledger {
    pub t: f64,
    /// ½·m·X'(t)²
    pub kinetic: f64,
    /// ½·k·X(t)²
    pub potential: f64,
    /// ∫₀ᵗ b·X'² dt: the work the damper has taken (turned to heat).
    pub dissipated: f64,
    /// ∫₀ᵗ F0·cos(ωs)·X'(s) ds: the work the drive has done on the wing.
    pub supplied: f64,
}

impl Ledger {
    /// Kinetic plus potential: the energy the wing holds.
    pub fn stored(&self) -> f64 {
        self.kinetic + self.potential
    }
}

/// Gauss–Legendre nodes and weights on [−1, 1], five points: exact for polynomials of
/// degree 9, so a piece a sixteenth of a period long is integrated to rounding.
const GAUSS: [(f64, f64); 5] = [
    (0.0, 0.568_888_888_888_888_9),
    (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (-0.906_179_845_938_664, 0.236_926_885_056_189_08),
    (0.906_179_845_938_664, 0.236_926_885_056_189_08),
];

/// Most quadrature pieces in one step of a ledger, so a window of very many cycles
/// stays quick to draw (ask for more steps to integrate it finely).
const MAX_PIECES_PER_STEP: usize = 16;

/// The kinetic and potential energy of the wing at t.
pub fn held(a: &Analysis, t: f64) -> (f64, f64) {
    let (x, v) = a.at(t);
    (
        0.5 * a.params.mass * v * v,
        0.5 * a.params.stiffness * x * x,
    )
}

/// The ledger at `steps + 1` evenly spaced times from 0 to `t_end`, the two works
/// integrated along the exact X'(t) by Gauss–Legendre quadrature, each step cut into
/// pieces no longer than a sixteenth of the fastest period on show (at most
/// sixteen pieces a step).
pub fn ledger(a: &Analysis, t_end: f64, steps: usize) -> Vec<Ledger> {
    let steps = steps.max(1);
    let pr = &a.params;
    let fastest = pr
        .omega
        .max(a.damped_frequency.map_or(0.0, |_| a.omega0))
        .max(2.0 * a.p);
    let dt = t_end / steps as f64;
    let per_step = if fastest > 0.0 && dt.is_finite() {
        let longest = std::f64::consts::TAU / fastest / 16.0;
        ((dt / longest).ceil() as usize).clamp(1, MAX_PIECES_PER_STEP)
    } else {
        4
    };
    let h = dt / per_step as f64;
    let rates = |s: f64| {
        let v = a.at(s).1;
        (pr.damping * v * v, pr.force * (pr.omega * s).cos() * v)
    };
    let (mut dissipated, mut supplied) = (0.0, 0.0);
    let mut out = Vec::with_capacity(steps + 1);
    for i in 0..=steps {
        let t = dt * i as f64;
        if i > 0 {
            for j in 0..per_step {
                let mid = dt * (i - 1) as f64 + h * (j as f64 + 0.5);
                for (node, weight) in GAUSS {
                    let (d, s) = rates(mid + 0.5 * h * node);
                    dissipated += 0.5 * h * weight * d;
                    supplied += 0.5 * h * weight * s;
                }
            }
        }
        let (kinetic, potential) = held(a, t);
        out.push(Ledger {
            t,
            kinetic,
            potential,
            dissipated,
            supplied,
        });
    }
    out
}

/// Mean power ½·b·ω²·A(ω)² the drive supplies in the steady state at ω (the damper takes
/// the same), or None where the response is unbounded.
pub fn mean_power_at(a: &Analysis, omega: f64) -> Option<f64> {
    a.amplitude_at(omega)
        .map(|amp| 0.5 * a.params.damping * omega * omega * amp * amp)
}

/// The steady state's energy account at the drive's own ω.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Steady {
    /// π·b·ω·A²: what the damper takes in one cycle (and the drive gives).
    pub per_cycle: f64,
    /// ½·b·ω²·A²: the mean power of the drive (and of the damper).
    pub mean_power: f64,
    /// ½·m·ω²·A²: the largest kinetic energy in a cycle.
    pub kinetic_peak: f64,
    /// ½·k·A²: the largest potential energy in a cycle.
    pub potential_peak: f64,
}

/// The steady state's energy per cycle and mean power at ω, or None when there is no
/// steady swing to count (unbounded, or ω = 0 with no cycle).
pub fn steady(a: &Analysis) -> Option<Steady> {
    let pr = &a.params;
    let amp = a.amplitude()?;
    (pr.omega > 0.0).then_some(Steady {
        per_cycle: PI * pr.damping * pr.omega * amp * amp,
        mean_power: 0.5 * pr.damping * pr.omega * pr.omega * amp * amp,
        kinetic_peak: 0.5 * pr.mass * pr.omega * pr.omega * amp * amp,
        potential_peak: 0.5 * pr.stiffness * amp * amp,
    })
}

/// Where the mean power peaks and how high: P(ω) = ½·F0²·b/((k/ω − mω)² + b²) is
/// largest where k/ω = mω, at ω0 exactly, with P = F0²/(2b). None without damping (P is
/// 0 off ω0 and unbounded at it) or without a drive. With no spring (ω0 = 0) the peak is
/// the limit as ω → 0.
pub fn power_peak(a: &Analysis) -> Option<(f64, f64)> {
    let pr = &a.params;
    (pr.damping > 0.0 && pr.force != 0.0)
        .then(|| (a.omega0, pr.force * pr.force / (2.0 * pr.damping)))
}

/// The half-power points of P(ω), where P = P_max/2: (k/ω − mω)² = b², so
/// ω = √(ω0² + p²) ∓ p, and ω₊ − ω₋ = 2p = ω0/Q exactly. The lower one is None with no
/// spring (it falls at 0). None without damping.
pub fn power_half_points(a: &Analysis) -> Option<(Option<f64>, f64)> {
    if a.p <= 0.0 {
        return None;
    }
    let root = a.omega0.hypot(a.p);
    // √(ω0² + p²) − p written as ω0²/(√(ω0² + p²) + p): no cancellation for heavy damping.
    let lower = (a.omega0 > 0.0).then(|| a.omega0_sq / (root + a.p));
    Some((lower, root + a.p))
}

/// At ω0, Q as energy: (the energy the wing holds, ½·k·A(ω0)²; the energy the damper
/// takes per cycle, π·b·ω0·A(ω0)²). At ω0 the kinetic and potential energy trade
/// places and their sum stays ½·k·A². None without damping, spring or drive.
pub fn q_energies(a: &Analysis) -> Option<(f64, f64)> {
    let pr = &a.params;
    if pr.damping <= 0.0 || pr.stiffness <= 0.0 || pr.force == 0.0 {
        return None;
    }
    let amp = a.amplitude_at(a.omega0)?;
    Some((
        0.5 * pr.stiffness * amp * amp,
        PI * pr.damping * a.omega0 * amp * amp,
    ))
}

/// The Bode gain at ω in dB: 20·log10(A(ω)/A(0)) = 20·log10(ω0²/|p(iω)|), which needs no
/// drive. With no spring there is no A(0), and the gain is 20·log10(1/|p(iω)|), in dB
/// relative to 1 s² (A per unit of F0/m). None where p(iω) = 0.
pub fn gain_db(a: &Analysis, omega: f64) -> Option<f64> {
    let z = super::response::p_of_i_omega(a.p, a.omega0_sq, omega).norm();
    let top = if a.params.stiffness > 0.0 {
        a.omega0_sq
    } else {
        1.0
    };
    (z > 0.0).then(|| 20.0 * (top / z).log10())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Params;

    #[test]
    fn airplane_w_numbers() {
        let a = Analysis::new(&Params::airplane_w());
        let s = steady(&a).unwrap();
        assert!((s.mean_power - 787.5).abs() < 1e-9, "{s:?}");
        assert!((s.per_cycle / (2.0 * PI / a.params.omega) - s.mean_power).abs() < 1e-9);
        let (w, p) = power_peak(&a).unwrap();
        assert_eq!((w, p), (3.0, 900.0));
        let (stored, lost) = q_energies(&a).unwrap();
        assert!((stored - 450.0).abs() < 1e-9 && (lost - 600.0 * PI).abs() < 1e-9);
        let (lo, hi) = power_half_points(&a).unwrap();
        assert!((hi - lo.unwrap() - 2.0).abs() < 1e-12);
    }
}
