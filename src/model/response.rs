//! The driven response: the exponential response formula, amplitude and phase, and the
//! resonance curve with its peak, quality factor and 3 dB bandwidth.

use num_complex::Complex64;

/// p(s) = s² + 2p·s + ω0², the characteristic polynomial, at any complex s.
pub fn char_poly(p: f64, omega0_sq: f64, s: Complex64) -> Complex64 {
    s * s + s * (2.0 * p) + omega0_sq
}

/// p(iω) = (ω0² − ω²) + i·2pω; the real part with one rounding (fused multiply-add), so it
/// keeps its digits when ω is close to ω0.
pub fn p_of_i_omega(p: f64, omega0_sq: f64, omega: f64) -> Complex64 {
    Complex64::new(omega.mul_add(-omega, omega0_sq), 2.0 * p * omega)
}

/// Amplitude of the steady response at drive frequency ω: A(ω) = |F0| / (m·|p(iω)|),
/// `None` where p(iω) = 0 (the response grows without bound).
pub fn amplitude_at(force_per_mass: f64, p: f64, omega0_sq: f64, omega: f64) -> Option<f64> {
    let denom = p_of_i_omega(p, omega0_sq, omega).norm();
    (denom > 0.0).then(|| force_per_mass.abs() / denom)
}

/// Phase lag of the steady response behind the drive, φ(ω) = arg p(iω) ∈ [0, π]. Uses atan2:
/// arctan(2pω / (ω0² − ω²)) would go negative once ω passes ω0.
pub fn phase_at(p: f64, omega0_sq: f64, omega: f64) -> f64 {
    let z = p_of_i_omega(p, omega0_sq, omega);
    z.im.atan2(z.re)
}

/// The particular solution chosen by the exponential response formula.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Particular {
    /// p(iω) ≠ 0: x_p = Re[(F0/m)·e^{iωt}/p(iω)] = sign(F0)·A·cos(ωt − φ).
    Steady {
        /// 1/|p(iω)|, in s².
        gain: f64,
        /// A = |F0|/(m·|p(iω)|) ≥ 0, in m.
        amplitude: f64,
        /// φ = arg p(iω) ∈ [0, π], in rad.
        phase: f64,
    },
    /// p(iω) = 0 and p'(iω) ≠ 0: x_p = Re[t·(F0/m)·e^{iωt}/p'(iω)], growing like t.
    Linear {
        /// p'(iω) = 2iω + 2p.
        p_prime: Complex64,
    },
    /// p(iω) = p'(iω) = 0 (b = k = ω = 0): x_p = (F0/m)·t²/p''(0) = (F0/m)·t²/2.
    Quadratic,
}

impl Particular {
    /// Whether the response grows without bound.
    pub fn unbounded(&self) -> bool {
        !matches!(self, Particular::Steady { .. })
    }
}

/// Why the amplitude curve A(ω) has no peak at a positive ω_r.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NoPeak {
    /// b = 0: A(ω) is unbounded at ω = ω0 (pure resonance).
    Undamped,
    /// b > 0 and 2p² ≥ ω0² (k > 0): A(ω) falls from its largest value |F0|/k at ω = 0.
    HeavilyDamped,
    /// b > 0 and k = 0: no spring, A(ω) grows without bound as ω → 0.
    NoSpring,
}

impl NoPeak {
    pub fn reason(self) -> &'static str {
        match self {
            NoPeak::Undamped => "with no damping the amplitude is unbounded at ω = ω0",
            NoPeak::HeavilyDamped => {
                "2p² ≥ ω0², so A(ω) falls steadily from its largest value at ω = 0"
            }
            NoPeak::NoSpring => "with no spring the amplitude grows without bound as ω → 0",
        }
    }
}

/// The resonance peak of A(ω), or why there is none.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Resonance {
    /// ω_r = √(ω0² − 2p²) > 0 and A(ω_r) = |F0| / (2m·p·ω_d).
    Peak {
        omega_r: f64,
        peak_amplitude: f64,
    },
    None(NoPeak),
}

impl Resonance {
    pub fn new(force_per_mass: f64, p: f64, omega0_sq: f64, damped_frequency: Option<f64>) -> Self {
        if p == 0.0 {
            return Resonance::None(NoPeak::Undamped);
        }
        if omega0_sq == 0.0 {
            return Resonance::None(NoPeak::NoSpring);
        }
        let wr_sq = resonance_sq(p, omega0_sq);
        match damped_frequency {
            Some(wd) if wr_sq > 0.0 => Resonance::Peak {
                omega_r: wr_sq.sqrt(),
                // |p(iω_r)|² = 4p²(ω0² − p²) = (2p·ω_d)²
                peak_amplitude: force_per_mass.abs() / (2.0 * p * wd),
            },
            _ => Resonance::None(NoPeak::HeavilyDamped),
        }
    }

    pub fn omega_r(&self) -> Option<f64> {
        match self {
            Resonance::Peak { omega_r, .. } => Some(*omega_r),
            Resonance::None(_) => None,
        }
    }

    pub fn peak_amplitude(&self) -> Option<f64> {
        match self {
            Resonance::Peak { peak_amplitude, .. } => Some(*peak_amplitude),
            Resonance::None(_) => None,
        }
    }
}

/// ω_r² = ω0² − 2p², with one rounding; 0 when 2p² = ω0² up to rounding (the one rule
/// of `tolerance`), where the peak has just reached ω = 0.
pub fn resonance_sq(p: f64, omega0_sq: f64) -> f64 {
    super::tolerance::snap((-2.0 * p).mul_add(p, omega0_sq), omega0_sq)
}

/// The frequencies where A(ω) is its largest value over √2: the 3 dB points (the
/// half-power points, where the mean power P(ω) is half its peak, are another pair:
/// `energy::power_half_points`). The type keeps its old name.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfPower {
    /// The 3 dB point below the peak; `None` when A(0) is already above A_max/√2.
    pub lower: Option<f64>,
    pub upper: f64,
    /// ω₊² − ω₋² = 4p·ω_d, kept so the width needs no subtraction of close numbers.
    span_sq: f64,
}

impl HalfPower {
    /// Exact 3 dB points, with u = ω²: |p(iω)|² = (u − u_r)² + D_min, where
    /// u_r = ω0² − 2p² and D_min = (2p·ω_d)², so A = A_max/√2 at u = u_r ± 2p·ω_d.
    /// With no peak (u_r ≤ 0, k > 0) the largest value is A(0) and only the upper point
    /// exists, at u = u_r + √(u_r² + ω0⁴).
    pub fn new(p: f64, omega0_sq: f64, damped_frequency: Option<f64>) -> Option<HalfPower> {
        if p == 0.0 || omega0_sq == 0.0 {
            return None;
        }
        let u_r = resonance_sq(p, omega0_sq);
        match damped_frequency {
            Some(wd) if u_r > 0.0 => {
                let half = 2.0 * p * wd;
                let upper = (u_r + half).sqrt();
                // u_r = 2p·ω_d up to rounding puts ω₋ at 0: A(0) is then exactly A_max/√2,
                // and a lower point made of rounding would print as noise.
                let lower = (u_r > half && !super::tolerance::equal(u_r, half))
                    .then(|| ((u_r - half) / (u_r + half)).sqrt() * upper);
                Some(HalfPower {
                    lower,
                    upper,
                    span_sq: 2.0 * half,
                })
            }
            _ => {
                let w0sq = omega0_sq;
                // u_r ≤ 0 here, so write u_r + √(u_r² + ω0⁴) as ω0⁴ / (√(u_r² + ω0⁴) − u_r),
                // which subtracts nothing.
                let upper_sq = w0sq * (w0sq / (u_r.hypot(w0sq) - u_r));
                Some(HalfPower {
                    lower: None,
                    upper: upper_sq.sqrt(),
                    span_sq: 0.0, // no width: there is no lower point
                })
            }
        }
    }

    /// Δω = ω₊ − ω₋ when both points exist.
    /// Δω = ω₊ − ω₋ = (ω₊² − ω₋²)/(ω₊ + ω₋) = 4p·ω_d/(ω₊ + ω₋) when both points exist:
    /// the quotient keeps its digits for a sharp peak, where ω₊ − ω₋ would cancel.
    pub fn width(&self) -> Option<f64> {
        self.lower.map(|lo| self.span_sq / (self.upper + lo))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phase_passes_a_right_angle_at_omega0() {
        assert!((phase_at(1.0, 9.0, 3.0) - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert!(phase_at(1.0, 9.0, 5.0) > std::f64::consts::FRAC_PI_2);
        assert!(phase_at(1.0, 9.0, 1.0) < std::f64::consts::FRAC_PI_2);
        assert_eq!(phase_at(1.0, 9.0, 0.0), 0.0);
    }

    #[test]
    fn a_sharp_peak_keeps_its_bandwidth() {
        // Q ≈ 1.4e13: the width 2p·(1 + …) is far below the rounding of ω₊ and ω₋.
        let (p, w0sq): (f64, f64) = (1e-13, 9.0);
        let wd = (w0sq - p * p).sqrt();
        let width = HalfPower::new(p, w0sq, Some(wd)).unwrap().width().unwrap();
        assert!((width / (2.0 * p) - 1.0).abs() < 1e-6, "{width}");
    }

    #[test]
    fn the_3_db_points_are_where_a_falls_to_a_max_over_root_2() {
        let (fm, p, w0sq): (f64, f64, f64) = (2.0, 0.4, 9.0);
        let wd = (w0sq - p * p).sqrt();
        let peak = Resonance::new(fm, p, w0sq, Some(wd))
            .peak_amplitude()
            .unwrap();
        let hp = HalfPower::new(p, w0sq, Some(wd)).unwrap();
        for w in [hp.lower.unwrap(), hp.upper] {
            let a = amplitude_at(fm, p, w0sq, w).unwrap();
            assert!((a * std::f64::consts::SQRT_2 / peak - 1.0).abs() < 1e-12);
        }
    }
}
