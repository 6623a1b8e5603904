//! The characteristic equation r² + 2p·r + ω0² = 0, its roots and the damping case.

use num_complex::Complex64;
use serde::Serialize;

/// Relative tolerance that decides "critically damped": the case is critical when
/// p² and ω0² are equal by the one rule of [`super::tolerance`], |p² − ω0²| ≤
/// `CRITICAL_TOLERANCE` · max(p², ω0²). The roots of a snapped case differ from −p by
/// about one part in a million (invisible at the digits the tutor prints), and X(t)
/// itself never uses the label, so it does not jump.
pub const CRITICAL_TOLERANCE: f64 = super::tolerance::REL_TOL;

/// Which of the four kinds of free motion the wing has.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DampingCase {
    /// b = 0: the free motion never dies out.
    Undamped,
    /// 0 < p < ω0: a decaying oscillation at ω_d.
    Underdamped,
    /// p = ω0: the fastest return without oscillating.
    CriticallyDamped,
    /// p > ω0: a slow return without oscillating.
    Overdamped,
}

impl DampingCase {
    pub const ALL: [DampingCase; 4] = [
        DampingCase::Undamped,
        DampingCase::Underdamped,
        DampingCase::CriticallyDamped,
        DampingCase::Overdamped,
    ];

    /// The machine name, as in JSON and lesson conditions: `critically_damped`.
    pub fn id(self) -> &'static str {
        match self {
            DampingCase::Undamped => "undamped",
            DampingCase::Underdamped => "underdamped",
            DampingCase::CriticallyDamped => "critically_damped",
            DampingCase::Overdamped => "overdamped",
        }
    }

    /// The words a student reads: "critically damped".
    pub fn label(self) -> &'static str {
        match self {
            DampingCase::Undamped => "undamped",
            DampingCase::Underdamped => "underdamped",
            DampingCase::CriticallyDamped => "critically damped",
            DampingCase::Overdamped => "overdamped",
        }
    }
}

/// The two roots, kept in the order r1 (the slower, or the one with +i) then r2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Roots {
    pub case: DampingCase,
    /// Roots as shown: in the critical case both are exactly −p.
    pub shown: [Complex64; 2],
    /// Roots as computed from the parameters, used to evaluate X(t) so that it varies
    /// continuously however the label snaps.
    pub exact: [Complex64; 2],
}

impl Roots {
    /// Roots of r² + 2p·r + ω0² = 0 without cancellation: p² − ω0² is formed with one
    /// rounding, and the small overdamped root as ω0²/r2 rather than −p + √(p² − ω0²).
    pub fn new(p: f64, omega0_sq: f64, damping_is_zero: bool) -> Roots {
        let w0sq = omega0_sq;
        let disc = p.mul_add(p, -w0sq);
        let exact = if disc > 0.0 {
            let s = disc.sqrt();
            let r2 = -p - s;
            let r1 = if r2 != 0.0 { w0sq / r2 } else { 0.0 };
            [Complex64::new(r1, 0.0), Complex64::new(r2, 0.0)]
        } else if disc < 0.0 {
            let wd = (-disc).sqrt();
            [Complex64::new(-p, wd), Complex64::new(-p, -wd)]
        } else {
            [Complex64::new(-p, 0.0); 2]
        };
        let case = if damping_is_zero {
            DampingCase::Undamped
        } else if disc.abs() <= CRITICAL_TOLERANCE * (p * p).max(w0sq) {
            DampingCase::CriticallyDamped
        } else if disc < 0.0 {
            DampingCase::Underdamped
        } else {
            DampingCase::Overdamped
        };
        let shown = if case == DampingCase::CriticallyDamped {
            [Complex64::new(-p, 0.0); 2]
        } else {
            exact
        };
        Roots { case, shown, exact }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overdamped_small_root_keeps_its_digits() {
        // p = 1e8, ω0 = 1: r1 = −ω0²/(p + √(p² − ω0²)) ≈ −5e-9, which −p + √… would lose.
        let r = Roots::new(1e8, 1.0, false);
        assert_eq!(r.case, DampingCase::Overdamped);
        let r1 = r.exact[0].re;
        assert!((r1 - (-5e-9)).abs() < 1e-22, "{r1}");
    }

    #[test]
    fn critical_snaps_only_within_tolerance() {
        assert_eq!(
            Roots::new(3.0, 9.0, false).case,
            DampingCase::CriticallyDamped
        );
        assert_eq!(
            Roots::new(3.0 * (1.0 + 1e-9), 9.0, false).case,
            DampingCase::Overdamped
        );
        assert_eq!(
            Roots::new(3.0 * (1.0 - 1e-9), 9.0, false).case,
            DampingCase::Underdamped
        );
    }
}
