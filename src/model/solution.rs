//! The complementary solution in each case's own basis, its constants from the initial
//! conditions, and the full motion X(t) = x_p + x_c.

use super::divided;
use super::response::Particular;
use super::roots::DampingCase;
use super::tolerance;
use num_complex::Complex64;

/// The form of x_c(t) with its two constants, in the basis a student writes for the case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Complementary {
    /// e^{−pt}(c1·cos ω_d t + c2·sin ω_d t)
    Underdamped { p: f64, omega_d: f64 },
    /// (c1 + c2·t)·e^{−pt}
    Critical { p: f64 },
    /// c1·e^{r1 t} + c2·e^{r2 t}, with r1 the slower root
    Overdamped { r1: f64, r2: f64 },
    /// c1·cos ω0 t + c2·sin ω0 t
    Undamped { omega0: f64 },
    /// c1 + c2·t (no spring and no damper)
    FreeMass,
}

impl Complementary {
    pub fn new(case: DampingCase, p: f64, omega0: f64, roots: [Complex64; 2]) -> Self {
        match case {
            DampingCase::Undamped if omega0 == 0.0 => Complementary::FreeMass,
            DampingCase::Undamped => Complementary::Undamped { omega0 },
            DampingCase::Underdamped => Complementary::Underdamped {
                p,
                omega_d: roots[0].im.abs(),
            },
            DampingCase::CriticallyDamped => Complementary::Critical { p },
            DampingCase::Overdamped => Complementary::Overdamped {
                r1: roots[0].re,
                r2: roots[1].re,
            },
        }
    }

    /// c1, c2 so that x_c(0) = y0 and x_c'(0) = y1.
    /// A sum whose terms cancel down to rounding is 0 (the one rule of `tolerance`).
    pub fn constants(&self, y0: f64, y1: f64) -> (f64, f64) {
        let sum = |u: f64, v: f64| tolerance::snap(u + v, u.abs().max(v.abs()));
        match *self {
            Complementary::Underdamped { p, omega_d } => (y0, sum(y1, p * y0) / omega_d),
            Complementary::Critical { p } => (y0, sum(y1, p * y0)),
            Complementary::Overdamped { r1, r2 } => {
                let d = r1 - r2;
                (sum(y1, -r2 * y0) / d, sum(r1 * y0, -y1) / d)
            }
            Complementary::Undamped { omega0 } => (y0, y1 / omega0),
            Complementary::FreeMass => (y0, y1),
        }
    }

    /// A bound on x_c at time t from the sizes of its constants: |x_c(t)| never exceeds
    /// it, and it falls for large t in every damped case. It can be far above |x_c| (near
    /// critical damping c1 and c2 are large and nearly cancel), so it only brackets the
    /// settling time; the envelope drawn is [`crate::model::Curves::envelope`].
    pub fn envelope(&self, c1: f64, c2: f64, t: f64) -> f64 {
        match *self {
            Complementary::Underdamped { p, .. } => c1.hypot(c2) * (-p * t).exp(),
            Complementary::Critical { p } => (c1.abs() + c2.abs() * t) * (-p * t).exp(),
            Complementary::Overdamped { r1, r2 } => {
                c1.abs() * (r1 * t).exp() + c2.abs() * (r2 * t).exp()
            }
            Complementary::Undamped { .. } => c1.hypot(c2),
            Complementary::FreeMass => c1.abs() + c2.abs() * t,
        }
    }
}

/// Everything needed to evaluate X(t) and X'(t) stably at any t ≥ 0.
///
/// X(t) = x_free(t) + Re[(F0/m)·e^{zt}[iω, r1, r2]], where x_free is the motion from
/// (x0, v0) with no drive and the divided difference is the response to the drive from
/// rest. This one expression is the textbook x_p + x_c rearranged so that nothing cancels,
/// and it needs no case distinction, so X(t) cannot jump when the case label does.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion {
    pub(crate) nodes: [Complex64; 3],
    pub(crate) p: f64,
    pub(crate) omega0_sq: f64,
    pub(crate) force_per_mass: f64,
    pub(crate) x0: f64,
    pub(crate) v0: f64,
}

impl Motion {
    /// (X(t), X'(t)).
    pub fn at(&self, t: f64) -> (f64, f64) {
        let (even, odd) = self.free_parts(t);
        let free_v = self.v0 * even - (self.omega0_sq * self.x0 + self.p * self.v0) * odd;
        let forced_v = divided::second_rate(self.nodes, t).re * self.force_per_mass;
        (self.x_from(even, odd, t), free_v + forced_v)
    }

    /// X(t) alone, the same value as `at(t).0` without the work for X'(t) (the plots
    /// sample X at 241 times per change of parameters).
    pub fn x(&self, t: f64) -> f64 {
        let (even, odd) = self.free_parts(t);
        self.x_from(even, odd, t)
    }

    /// e^{−pt}·cos-like and e^{−pt}·sin-like parts of the free motion.
    fn free_parts(&self, t: f64) -> (f64, f64) {
        let [_, r1, r2] = self.nodes;
        let even = ((r1 * t).exp() + (r2 * t).exp()).re * 0.5;
        let odd = divided::first(r1, r2, t).re;
        (even, odd)
    }

    fn x_from(&self, even: f64, odd: f64, t: f64) -> f64 {
        let free_x = self.x0 * even + (self.v0 + self.p * self.x0) * odd;
        let forced_x = divided::second(self.nodes, t).re * self.force_per_mass;
        free_x + forced_x
    }
}

/// x_p(t) and x_p'(t) for the chosen particular solution.
pub fn particular_at(
    particular: &Particular,
    force_per_mass: f64,
    omega: f64,
    p_of_i_omega: Complex64,
    t: f64,
) -> (f64, f64) {
    let drive = Complex64::new(0.0, omega * t).exp();
    let i_omega = Complex64::new(0.0, omega);
    match particular {
        Particular::Steady { .. } => {
            let z = drive * force_per_mass / p_of_i_omega;
            (z.re, (z * i_omega).re)
        }
        Particular::Linear { p_prime } => {
            let z = drive * force_per_mass / *p_prime;
            (
                (z * t).re,
                (z * (Complex64::new(1.0, 0.0) + i_omega * t)).re,
            )
        }
        Particular::Quadratic => (0.5 * force_per_mass * t * t, force_per_mass * t),
    }
}
