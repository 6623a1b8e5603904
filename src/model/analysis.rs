//! `Analysis`: every quantity derived from `Params`, computed once per change.

use super::params::Params;
use super::response::{self, HalfPower, Particular, Resonance};
use super::roots::{DampingCase, Roots};
use super::solution::{self, Complementary, Motion};
use num_complex::Complex64;

/// The transient counts as gone once its envelope is below this fraction of A.
pub const SETTLED_FRACTION: f64 = 0.01;

/// Everything the tutor shows about one set of parameters. Build it with
/// [`Analysis::new`]; read it everywhere else.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Analysis {
    pub params: Params,
    /// p = b/(2m), s⁻¹
    pub p: f64,
    /// ω0 = √(k/m), s⁻¹
    pub omega0: f64,
    /// ω0² = k/m, s⁻²
    pub omega0_sq: f64,
    /// F0/m, m/s²
    pub force_per_mass: f64,
    /// ζ = p/ω0, when ω0 > 0
    pub zeta: Option<f64>,
    pub roots: Roots,
    /// ω_d = √(ω0² − p²), when the free motion oscillates (under- and undamped, k > 0)
    pub damped_frequency: Option<f64>,
    /// p(iω) = (ω0² − ω²) + i·2pω
    pub p_of_i_omega: Complex64,
    pub particular: Particular,
    pub resonance: Resonance,
    /// Q = ω0/(2p), when b > 0
    pub quality_factor: Option<f64>,
    pub half_power: Option<HalfPower>,
    pub complementary: Complementary,
    /// The constants of x_c in its case's basis, fitted to x0 and v0.
    pub c1: f64,
    pub c2: f64,
    /// x_p(0) and x_p'(0), which the constants have to make up.
    pub particular_start: (f64, f64),
    /// When the transient's envelope falls under 1% of A (None if it never does).
    pub settling_time: Option<f64>,
    motion: Motion,
}

impl Analysis {
    pub fn new(params: &Params) -> Analysis {
        let params = *params;
        let m = params.mass;
        let p = params.damping / (2.0 * m);
        let omega0_sq = params.stiffness / m;
        let omega0 = omega0_sq.sqrt();
        let force_per_mass = params.force / m;
        let omega = params.omega;
        let zeta = (omega0 > 0.0).then(|| p / omega0);

        let roots = Roots::new(p, omega0_sq, params.damping == 0.0);
        let case = roots.case;
        let damped_frequency = match case {
            DampingCase::Undamped if omega0 > 0.0 => Some(omega0),
            DampingCase::Underdamped => Some(roots.exact[0].im.abs()),
            _ => None,
        };

        let p_of_i_omega = response::p_of_i_omega(p, omega0_sq, omega);
        let i_omega = Complex64::new(0.0, omega);
        // p(iω) = 0 needs b = 0 or ω = 0 (imaginary part) and ω = ω0 up to rounding of √(k/m).
        let exact_zero = p_of_i_omega.im == 0.0
            && p_of_i_omega.re.abs() <= 4.0 * f64::EPSILON * omega0_sq.max(omega * omega);
        let particular = if !exact_zero {
            let gain = 1.0 / p_of_i_omega.norm();
            Particular::Steady {
                gain,
                amplitude: force_per_mass.abs() * gain,
                phase: p_of_i_omega.im.atan2(p_of_i_omega.re),
            }
        } else {
            let p_prime = i_omega * 2.0 + 2.0 * p;
            if p_prime.norm() > 0.0 {
                Particular::Linear { p_prime }
            } else {
                Particular::Quadratic
            }
        };
        let p_of_i_omega = if exact_zero {
            Complex64::new(0.0, 0.0)
        } else {
            p_of_i_omega
        };

        let resonance = Resonance::new(force_per_mass, p, omega0_sq, damped_frequency);
        let quality_factor = (p > 0.0).then(|| omega0 / (2.0 * p));
        let half_power = HalfPower::new(p, omega0_sq, damped_frequency);

        let complementary = Complementary::new(case, p, omega0, roots.shown);
        let particular_start =
            solution::particular_at(&particular, force_per_mass, omega, p_of_i_omega, 0.0);
        let (c1, c2) = complementary.constants(
            params.x0 - particular_start.0,
            params.v0 - particular_start.1,
        );

        let motion = Motion {
            nodes: [i_omega, roots.exact[0], roots.exact[1]],
            p,
            omega0_sq,
            force_per_mass,
            x0: params.x0,
            v0: params.v0,
        };

        let mut analysis = Analysis {
            params,
            p,
            omega0,
            omega0_sq,
            force_per_mass,
            zeta,
            roots,
            damped_frequency,
            p_of_i_omega,
            particular,
            resonance,
            quality_factor,
            half_power,
            complementary,
            c1,
            c2,
            particular_start,
            settling_time: None,
            motion,
        };
        analysis.settling_time = analysis.find_settling_time();
        analysis
    }

    pub fn case(&self) -> DampingCase {
        self.roots.case
    }

    /// Whether the response grows without bound: p(iω) = 0 and there is a drive. (With
    /// F0 = 0 the generalized ERF gives x_p = 0, which stays put.)
    pub fn unbounded(&self) -> bool {
        self.particular.unbounded() && self.force_per_mass != 0.0
    }

    /// A = |F0|/(m·|p(iω)|), or None when the response is unbounded. With F0 = 0 it is 0
    /// at every ω, even where p(iω) = 0.
    pub fn amplitude(&self) -> Option<f64> {
        match self.particular {
            Particular::Steady { amplitude, .. } => Some(amplitude),
            _ if self.force_per_mass == 0.0 => Some(0.0),
            _ => None,
        }
    }

    /// φ = arg p(iω) ∈ [0, π], or None where p(iω) = 0 (there it has no argument).
    pub fn phase(&self) -> Option<f64> {
        match self.particular {
            Particular::Steady { phase, .. } => Some(phase),
            _ => None,
        }
    }

    /// 1/|p(iω)|, or None where p(iω) = 0.
    pub fn gain(&self) -> Option<f64> {
        match self.particular {
            Particular::Steady { gain, .. } => Some(gain),
            _ => None,
        }
    }

    /// The phase arctan(2pω/(ω0² − ω²)) would give: what a student gets who forgets that
    /// the angle lives in [0, π]. None where the quotient is undefined (ω = ω0).
    pub fn naive_arctan_phase(&self) -> Option<f64> {
        let z = self.p_of_i_omega;
        (z.re != 0.0).then(|| (z.im / z.re).atan())
    }

    /// The full motion (X(t), X'(t)).
    pub fn at(&self, t: f64) -> (f64, f64) {
        self.motion.at(t)
    }

    /// X(t)
    pub fn x(&self, t: f64) -> f64 {
        self.motion.x(t)
    }

    /// (x_p(t), x_p'(t)) for the particular solution the ERF chose.
    pub fn particular_at(&self, t: f64) -> (f64, f64) {
        solution::particular_at(
            &self.particular,
            self.force_per_mass,
            self.params.omega,
            self.p_of_i_omega,
            t,
        )
    }

    /// The envelope of the transient x_c at t (|x_c(t)| stays below it).
    pub fn envelope(&self, t: f64) -> f64 {
        self.complementary.envelope(self.c1, self.c2, t)
    }

    /// A(ω) for this wing at any drive frequency.
    pub fn amplitude_at(&self, omega: f64) -> Option<f64> {
        response::amplitude_at(self.force_per_mass, self.p, self.omega0_sq, omega)
    }

    /// φ(ω) for this wing at any drive frequency.
    pub fn phase_at(&self, omega: f64) -> f64 {
        response::phase_at(self.p, self.omega0_sq, omega)
    }

    /// The light-damping estimate of the half-power bandwidth, Δω ≈ 2p = ω0/Q.
    pub fn approximate_bandwidth(&self) -> Option<f64> {
        (self.p > 0.0).then_some(2.0 * self.p)
    }

    fn find_settling_time(&self) -> Option<f64> {
        let amplitude = self.amplitude()?;
        if amplitude == 0.0 || self.p == 0.0 {
            return None;
        }
        let target = SETTLED_FRACTION * amplitude;
        if let Complementary::Underdamped { p, .. } = self.complementary {
            let r = self.c1.hypot(self.c2);
            return Some(if r <= target {
                0.0
            } else {
                (r / target).ln() / p
            });
        }
        let env = |t: f64| self.envelope(t);
        // The envelope falls from t_lo on (critical: (a + bt)e^{−pt} peaks at 1/p − a/b).
        let t_lo = match self.complementary {
            Complementary::Critical { p } if self.c2 != 0.0 => {
                (1.0 / p - self.c1.abs() / self.c2.abs()).max(0.0)
            }
            _ => 0.0,
        };
        if env(t_lo) <= target {
            // The envelope's largest value is at t_lo, so it is under the target throughout.
            return Some(0.0);
        }
        // A zero root (no spring) leaves a constant c1 in x_c that never decays.
        let slowest = match self.complementary {
            Complementary::Overdamped { r1: 0.0, r2 } => {
                if self.c1.abs() >= target {
                    return None;
                }
                r2.abs()
            }
            Complementary::Overdamped { r1, .. } => r1.abs(),
            _ => self.p,
        }
        .max(f64::MIN_POSITIVE);
        let mut t_hi = t_lo + 1.0 / slowest;
        let mut t_lo = t_lo;
        for _ in 0..200 {
            if env(t_hi) <= target {
                break;
            }
            t_lo = t_hi;
            t_hi *= 2.0;
        }
        for _ in 0..60 {
            let mid = 0.5 * (t_lo + t_hi);
            if env(mid) > target {
                t_lo = mid;
            } else {
                t_hi = mid;
            }
        }
        Some(t_hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * b.abs().max(1.0)
    }

    #[test]
    fn airplane_w_by_hand() {
        let a = Analysis::new(&Params::airplane_w());
        let s8 = 8f64.sqrt();
        assert!(close(a.omega0, 3.0) && close(a.p, 1.0));
        assert_eq!(a.case(), DampingCase::Underdamped);
        assert!(close(a.roots.shown[0].re, -1.0) && close(a.roots.shown[0].im, s8));
        assert!(close(a.damped_frequency.unwrap(), s8));
        assert!(close(a.resonance.omega_r().unwrap(), 7f64.sqrt()));
        assert!(close(a.amplitude().unwrap(), 1.0 / s8));
        assert!(close(a.resonance.peak_amplitude().unwrap(), 1.0 / s8));
        assert!(close(a.phase().unwrap(), 7f64.sqrt().atan()));
        assert!(close(a.c1, -0.125) && close(a.c2, -1.0 / s8));
        assert!(close(a.quality_factor.unwrap(), 1.5));
        assert!(close(a.x(0.0), 0.0) && close(a.at(0.0).1, 0.0));
    }

    #[test]
    fn no_spring_settles_only_when_the_constant_term_is_small() {
        let free = Params {
            stiffness: 0.0,
            omega: 2.0,
            ..Params::airplane_w()
        };
        let a = Analysis::new(&free);
        let ts = a.settling_time.unwrap();
        // x_c = c1 + c2·e^{-2t} with c1 = 0 here: the decay e^{-2t} sets the time.
        assert!(ts > 0.5 && ts < 5.0, "{ts}");
        let displaced = Params { x0: 1.0, ..free };
        assert_eq!(Analysis::new(&displaced).settling_time, None);
    }

    #[test]
    fn settling_time_is_where_envelope_hits_one_percent() {
        for b in [1800.0, 5400.0, 20000.0] {
            let params = Params {
                damping: b,
                ..Params::airplane_w()
            };
            let a = Analysis::new(&params);
            let ts = a.settling_time.unwrap();
            let target = SETTLED_FRACTION * a.amplitude().unwrap();
            assert!((a.envelope(ts) / target - 1.0).abs() < 1e-9, "{b}");
            assert!(a.envelope(ts * 1.01) < target, "{b}");
        }
    }
}
