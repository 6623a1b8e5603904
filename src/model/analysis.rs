//! `Analysis`: every quantity derived from `Params`, computed once per change.

use super::params::Params;
use super::response::{self, HalfPower, Particular, Resonance};
use super::roots::{DampingCase, Roots};
use super::solution::{self, Complementary, Motion};
use super::tolerance;
use num_complex::Complex64;

/// The transient counts as gone once |x_c| stays below this fraction of A.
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
    /// The last time |x_c| is at least 1% of A (None if it never falls under it).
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
        // ω = ω0 up to rounding (the one rule of `tolerance`): the horizontal leg is 0,
        // exactly, so φ is exactly 90° and x_p(0) exactly 0, with no e-16 left over.
        let p_of_i_omega = Complex64::new(
            tolerance::snap(p_of_i_omega.re, omega0_sq.max(omega * omega)),
            p_of_i_omega.im,
        );
        // p(iω) = 0 needs b = 0 or ω = 0 (imaginary part) and ω = ω0.
        let exact_zero = p_of_i_omega.im == 0.0 && p_of_i_omega.re == 0.0;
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
        // What x_c must supply at t = 0; a difference that is only rounding is 0.
        let y0 = tolerance::snap(
            params.x0 - particular_start.0,
            params.x0.abs().max(particular_start.0.abs()),
        );
        let y1 = tolerance::snap(
            params.v0 - particular_start.1,
            params.v0.abs().max(particular_start.1.abs()),
        );
        let (c1, c2) = complementary.constants(y0, y1);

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

    /// A bound on the transient x_c at t from its constants (|x_c(t)| stays below it; it
    /// can be far above, so it is not what the figures draw).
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

    /// The light-damping estimate of the 3 dB bandwidth, Δω ≈ 2p = ω0/Q (which is the
    /// half-power bandwidth of P(ω) exactly).
    pub fn approximate_bandwidth(&self) -> Option<f64> {
        (self.p > 0.0).then_some(2.0 * self.p)
    }

    /// Whether ω = ω0 (by the one rule of `tolerance`): the horizontal leg of p(iω) is 0.
    pub fn at_omega0(&self) -> bool {
        self.p_of_i_omega.re == 0.0
    }

    /// p² − ω0², exactly 0 when the case is critical.
    pub fn disc(&self) -> f64 {
        if self.case() == DampingCase::CriticallyDamped {
            0.0
        } else {
            self.p.mul_add(self.p, -self.omega0_sq)
        }
    }

    /// The transient (x_c(t), x_c'(t)) = X − x_p, from the stable X(t): no cancellation of
    /// large constants near critical damping, whatever the case label says.
    pub fn transient(&self, t: f64) -> (f64, f64) {
        let (x, v) = self.at(t);
        let (xp, vp) = self.particular_at(t);
        (
            tolerance::snap(x - xp, x.abs().max(xp.abs())),
            tolerance::snap(v - vp, v.abs().max(vp.abs())),
        )
    }

    /// x_c(t) alone, as [`Analysis::transient`] without the work for x_c'(t).
    pub fn transient_x(&self, t: f64) -> f64 {
        let (x, xp) = (self.x(t), self.particular_at(t).0);
        // What is left of X − x_p once x_c has died to rounding is 0, not noise.
        tolerance::snap(x - xp, x.abs().max(xp.abs()))
    }

    /// The last time |x_c(t)| ≥ `SETTLED_FRACTION`·A, found on |x_c| itself: the bound
    /// [`Analysis::envelope`] only brackets it from above, then a backward scan (steps
    /// short enough that each holds at most one extremum of x_c) finds the last step
    /// where |x_c| reaches the target, and bisection the crossing inside it. The same
    /// search in every case, so the time is continuous across critical damping.
    fn find_settling_time(&self) -> Option<f64> {
        let amplitude = self.amplitude()?;
        if amplitude == 0.0 || self.p == 0.0 {
            return None;
        }
        let target = SETTLED_FRACTION * amplitude;
        let t_hi = self.bound_time(target)?;
        if t_hi == 0.0 {
            return Some(0.0);
        }
        let size = |t: f64| self.transient_x(t).abs();
        let rate = |t: f64| self.transient(t).1;
        // Each step holds at most one zero of x_c' (those are π/ω_d apart when it rings,
        // and there is at most one otherwise).
        let mut h = t_hi / 64.0;
        if let Some(wd) = self.damped_frequency.filter(|&w| w > 0.0) {
            h = h.min(std::f64::consts::TAU / wd / 8.0);
        }
        let h = h.max(t_hi / 20_000.0);
        let crossing = |mut lo: f64, mut hi: f64| {
            // |x_c(lo)| ≥ target > |x_c(hi)|
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if size(mid) >= target {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            lo
        };
        let mut b = t_hi;
        let mut rate_b = rate(b);
        while b > 0.0 {
            let a = (b - h).max(0.0);
            if size(a) >= target {
                return Some(crossing(a, b));
            }
            let rate_a = rate(a);
            if (rate_a > 0.0) != (rate_b > 0.0) {
                // An extremum of x_c, a peak of |x_c|, lies inside: find it.
                let (mut lo, mut hi) = (a, b);
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if (rate(mid) > 0.0) == (rate_a > 0.0) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                if size(lo) >= target {
                    return Some(crossing(lo, b));
                }
            }
            b = a;
            rate_b = rate_a;
        }
        Some(0.0)
    }

    /// A time after which |x_c| stays under `target`, from the bound on x_c (0 when the
    /// bound is under it from the start; None when x_c keeps a constant part that size).
    fn bound_time(&self, target: f64) -> Option<f64> {
        let env = |t: f64| self.envelope(t);
        // The bound falls from t_lo on (critical: (a + bt)e^{−pt} peaks at 1/p − a/b).
        let t_lo = match self.complementary {
            Complementary::Critical { p } if self.c2 != 0.0 => {
                (1.0 / p - self.c1.abs() / self.c2.abs()).max(0.0)
            }
            _ => 0.0,
        };
        if env(t_lo) <= target {
            // The bound's largest value is at t_lo, so it is under the target throughout.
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
    fn settling_time_is_the_last_time_the_transient_reaches_one_percent() {
        for b in [1800.0, 5399.0, 5399.99, 5400.0, 5400.01, 20000.0] {
            let params = Params {
                damping: b,
                ..Params::airplane_w()
            };
            let a = Analysis::new(&params);
            let ts = a.settling_time.unwrap();
            let target = SETTLED_FRACTION * a.amplitude().unwrap();
            assert!((a.transient(ts).0.abs() / target - 1.0).abs() < 1e-6, "{b}");
            // Under the target from then on: a scan well past it.
            for i in 1..=4000 {
                let t = ts * (1.0 + 3.0 * i as f64 / 4000.0);
                assert!(a.transient(t).0.abs() < target, "{b} at {t}");
            }
        }
    }
}
