//! Wings with round numbers a student can work by hand, in every damping regime.

use crate::model::Params;
use crate::practice::rng::Rng;

/// The kind of wing a question is set on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Regime {
    /// b = 0.
    Undamped,
    /// Underdamped with a resonant peak: 2p² < ω0².
    Peak,
    /// Underdamped without a peak: ω0²/2 < p² < ω0².
    Flat,
    /// p = ω0.
    Critical,
    /// p > ω0.
    Over,
}

impl Regime {
    pub const ALL: [Regime; 5] = [
        Regime::Undamped,
        Regime::Peak,
        Regime::Flat,
        Regime::Critical,
        Regime::Over,
    ];
}

/// Wing sections of 100–5,000 kg, in round numbers.
const MASSES: [f64; 18] = [
    100.0, 120.0, 150.0, 200.0, 250.0, 300.0, 400.0, 500.0, 600.0, 800.0, 900.0, 1000.0, 1200.0,
    1500.0, 2000.0, 2500.0, 4000.0, 5000.0,
];
const OMEGA0S: [f64; 10] = [2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 15.0, 20.0];
/// ω0² for the wings whose ω0 is a square root: √2, √3, …
const SURD_SQUARES: [f64; 10] = [3.0, 5.0, 6.0, 7.0, 8.0, 10.0, 12.0, 20.0, 32.0, 50.0];
/// p in s⁻¹: short decimals a student can work with.
const PS: [f64; 32] = [
    0.04, 0.05, 0.06, 0.08, 0.1, 0.12, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5, 0.6, 0.75, 0.8, 1.0, 1.2,
    1.25, 1.5, 1.6, 2.0, 2.4, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 15.0, 20.0,
];
/// F0/m in m/s², round, from which F0 is chosen so the steady amplitude is millimetres to
/// tens of centimetres.
const FORCES_PER_MASS: [f64; 27] = [
    0.001, 0.002, 0.0025, 0.004, 0.005, 0.008, 0.01, 0.02, 0.025, 0.04, 0.05, 0.08, 0.1, 0.2, 0.25,
    0.4, 0.5, 0.8, 1.0, 2.0, 2.5, 4.0, 5.0, 8.0, 10.0, 20.0, 40.0,
];
const OMEGAS: [f64; 18] = [
    0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0, 12.0, 15.0, 18.0, 20.0, 25.0, 30.0,
];
const X0S: [f64; 10] = [0.0, 0.0, 0.0, 0.0, 0.01, 0.02, 0.05, 0.1, -0.02, -0.05];
const V0S: [f64; 8] = [0.0, 0.0, 0.0, 0.05, 0.1, -0.1, 0.2, -0.2];

/// Smallest and largest steady amplitude a generated wing is driven to, m.
pub const AMPLITUDE_RANGE: (f64, f64) = (0.002, 0.3);

/// Whether p (s⁻¹) on a wing with ω0² = `w0sq` falls in `regime`, with margins so that
/// no question sits on a boundary a student's rounding could cross. Underdamped wings with
/// a peak have damping ratios ζ = p/ω0 from 0.02 to 0.5, as real wing sections do.
fn p_fits(regime: Regime, p: f64, w0sq: f64) -> bool {
    let z2 = p * p / w0sq;
    match regime {
        Regime::Undamped => p == 0.0,
        Regime::Peak => (0.0004..=0.25).contains(&z2),
        Regime::Flat => (0.55..=0.9).contains(&z2),
        Regime::Critical => z2 == 1.0,
        Regime::Over => (1.2..=12.0).contains(&z2),
    }
}

/// A wing in `regime` with round numbers: m from 100 to 5,000 kg, ω0 a whole number (or,
/// sometimes, the square root of one), p a short decimal, ω a round drive frequency, and
/// F0 = m·(a round F0/m) chosen so the steady amplitude is a few millimetres to tens of
/// centimetres. With `bounded`, ω ≠ ω0 on an undamped wing (so the steady response
/// exists).
pub fn wing(rng: &mut Rng, regime: Regime, bounded: bool) -> Params {
    for _ in 0..100 {
        let m = pick(rng, &MASSES);
        let surd = regime != Regime::Critical && rng.chance(3, 10);
        let (w0sq, w0) = if surd {
            let n = pick(rng, &SURD_SQUARES);
            (n, n.sqrt())
        } else {
            let w = pick(rng, &OMEGA0S);
            (w * w, w)
        };
        let p = match regime {
            Regime::Undamped => 0.0,
            Regime::Critical => w0,
            _ => {
                let fits: Vec<f64> = PS
                    .iter()
                    .copied()
                    .filter(|&p| p_fits(regime, p, w0sq))
                    .collect();
                match rng.pick(&fits) {
                    Some(p) => p,
                    None => continue,
                }
            }
        };
        let near: Vec<f64> = OMEGAS
            .iter()
            .copied()
            .filter(|&w| w >= 0.3 * w0 && w <= 2.5 * w0)
            .filter(|&w| !(p == 0.0 && (w * w - w0sq).abs() <= 0.05 * w0sq))
            .collect();
        let at_omega0 = !(surd || (bounded && p == 0.0)) && rng.chance(1, 5);
        let omega = if at_omega0 {
            w0
        } else {
            match rng.pick(&near) {
                Some(w) => w,
                None => continue,
            }
        };
        let probe = if p == 0.0 && omega == w0 {
            1.2 * w0
        } else {
            omega
        };
        let gain = 1.0 / crate::model::response::p_of_i_omega(p, w0sq, probe).norm();
        let Some(fpm) = force_per_mass(rng, gain) else {
            continue;
        };
        let x0 = pick(rng, &X0S);
        let v0 = pick(rng, &V0S);
        if let Ok(params) = Params::new(m, m * w0sq, 2.0 * m * p, m * fpm, omega, x0, v0) {
            return params;
        }
    }
    // Unreachable with the tables above; Airplane W is a sensible wing in any case.
    Params::airplane_w()
}

/// A round F0/m that drives a response of gain `gain` (s²) to an amplitude inside
/// [`AMPLITUDE_RANGE`].
pub(super) fn force_per_mass(rng: &mut Rng, gain: f64) -> Option<f64> {
    let (lo, hi) = AMPLITUDE_RANGE;
    let fits: Vec<f64> = FORCES_PER_MASS
        .iter()
        .copied()
        .filter(|&f| (lo * 1.5..=hi * 0.8).contains(&(f * gain)))
        .collect();
    rng.pick(&fits)
}

pub(super) fn pick(rng: &mut Rng, items: &[f64]) -> f64 {
    rng.pick(items).unwrap_or(1.0)
}
