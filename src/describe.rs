//! Equations and formulas with the numbers of one [`Analysis`] written in. Every screen,
//! the `solve` report and the plain-text lessons share these, so they always agree.

use crate::format::{num, sig};
use crate::model::{Analysis, Complementary, DampingCase, NoPeak, Param, Particular, Resonance};

/// `a·u + b·v` with the signs folded in: `-0.125 cos(2.828t) - 0.3536 sin(2.828t)`.
/// Terms whose coefficient prints as zero are left out; all zero gives "0".
fn combine(terms: &[(f64, &str)], digits: usize) -> String {
    let mut out = String::new();
    for &(coef, basis) in terms {
        let mag = sig(coef.abs(), digits);
        if mag == "0" {
            continue;
        }
        let body = match (mag.as_str(), basis) {
            (m, "") => m.to_string(),
            ("1", b) => b.to_string(),
            (m, b) => format!("{m} {b}"),
        };
        if out.is_empty() {
            if coef < 0.0 {
                out.push('-');
            }
        } else {
            out.push_str(if coef < 0.0 { " - " } else { " + " });
        }
        out.push_str(&body);
    }
    if out.is_empty() { "0".to_string() } else { out }
}

/// Significant figures for the numbers that decide the damping case (b, p, 2p, ζ and
/// the coefficients of r² + 2p·r + ω0²): four, or as many more as it takes for a wing
/// that is not critically damped not to read as if it were (ζ = 0.999998, never "1"
/// beside "underdamped").
pub fn case_digits(a: &Analysis) -> usize {
    match (a.case(), a.zeta) {
        (DampingCase::Underdamped | DampingCase::Overdamped, Some(zeta)) => {
            let mut digits = 4;
            while digits < 17 && sig(zeta, digits) == "1" {
                digits += 1;
            }
            digits
        }
        _ => 4,
    }
}

/// Significant figures for 2p² and ω0² side by side: four, or as many more as make the
/// difference of the two printed values the difference ω0² − 2p² itself (to a part in
/// 2000, its own four figures), so that √(ω0² − 2p²) can be followed from the printed
/// numbers: √(9 − 8.999403) = 0.02443, where four figures gave √(9 − 8.999).
pub fn peak_digits(a: &Analysis) -> usize {
    let (two_p_sq, w0sq) = (2.0 * a.p * a.p, a.omega0_sq);
    let diff = crate::model::response::resonance_sq(a.p, w0sq);
    if diff == 0.0 {
        return 4;
    }
    let printed = |x: f64, d: usize| sig(x, d).parse::<f64>().unwrap_or(x);
    let mut digits = 4;
    while digits < 17
        && ((printed(w0sq, digits) - printed(two_p_sq, digits)) - diff).abs() > 5e-4 * diff.abs()
    {
        digits += 1;
    }
    digits
}

/// A parameter as the lesson and panel print it: b with the digits of [`case_digits`].
pub fn param_value(a: &Analysis, param: Param) -> String {
    let value = a.params.get(param);
    if param == Param::Damping {
        sig(value, case_digits(a))
    } else {
        num(value)
    }
}

/// The damping case in words, saying "just below/above critical (ζ = …)" when ζ reads
/// as 1 to four figures but the case is not critical.
pub fn case_words(a: &Analysis) -> String {
    let digits = case_digits(a);
    match (a.case(), a.zeta) {
        (DampingCase::Underdamped, Some(zeta)) if digits > 4 => format!(
            "underdamped, just below critical (ζ = {})",
            sig(zeta, digits)
        ),
        (DampingCase::Overdamped, Some(zeta)) if digits > 4 => format!(
            "overdamped, just above critical (ζ = {})",
            sig(zeta, digits)
        ),
        (case, _) => case.label().to_string(),
    }
}

/// `(ωt)` as `2.646t`; `t` alone when the factor is 1.
fn rate_t(rate: f64) -> String {
    let r = num(rate);
    if r == "1" {
        "t".to_string()
    } else {
        format!("{r}t")
    }
}

/// `e^(-pt)`: the decay factor, or nothing when p = 0.
fn decay(rate: f64) -> String {
    if num(rate) == "0" {
        String::new()
    } else {
        format!("e^(-{})", rate_t(rate))
    }
}

/// m·x'' + b·x' + k·x = F0·cos(ωt) with the numbers in.
pub fn equation(a: &Analysis) -> String {
    let pr = &a.params;
    format!(
        "{} = {}",
        combine(
            &[(pr.mass, "x''"), (pr.damping, "x'"), (pr.stiffness, "x")],
            case_digits(a)
        ),
        drive(pr.force, pr.omega)
    )
}

/// x'' + 2p·x' + ω0²·x = (F0/m)·cos(ωt) with the numbers in.
pub fn normalized_equation(a: &Analysis) -> String {
    format!(
        "{} = {}",
        combine(
            &[(1.0, "x''"), (2.0 * a.p, "x'"), (a.omega0_sq, "x")],
            case_digits(a)
        ),
        drive(a.force_per_mass, a.params.omega)
    )
}

fn drive(amplitude: f64, omega: f64) -> String {
    if num(omega) == "0" {
        num(amplitude)
    } else {
        combine(&[(amplitude, &format!("cos({})", rate_t(omega)))], 4)
    }
}

/// The characteristic equation r² + 2p·r + ω0² = 0.
pub fn characteristic_equation(a: &Analysis) -> String {
    format!(
        "{} = 0",
        combine(
            &[(1.0, "r²"), (2.0 * a.p, "r"), (a.omega0_sq, "")],
            case_digits(a)
        )
    )
}

/// The particular solution's right-hand side, e.g. `0.3536 cos(2.646t - 1.209)`.
pub fn particular(a: &Analysis) -> String {
    let omega = a.params.omega;
    match a.particular {
        Particular::Steady {
            amplitude, phase, ..
        } => {
            let signed = amplitude.copysign(a.params.force);
            if num(omega) == "0" {
                // A constant drive: x_p = F0/k.
                return num(signed);
            }
            let arg = if num(phase) == "0" {
                rate_t(omega)
            } else {
                format!("{} - {}", rate_t(omega), num(phase))
            };
            combine(&[(signed, &format!("cos({arg})"))], 4)
        }
        Particular::Linear { p_prime } => {
            // Re[t·(F0/m)·e^{iωt}/p'(iω)], written out for the two ways p(iω) can vanish.
            if a.p == 0.0 {
                let coef = a.force_per_mass / (2.0 * omega);
                combine(&[(coef, &format!("t sin({})", rate_t(omega)))], 4)
            } else {
                let coef = a.force_per_mass / p_prime.re;
                combine(&[(coef, "t")], 4)
            }
        }
        Particular::Quadratic => combine(&[(0.5 * a.force_per_mass, "t²")], 4),
    }
}

/// x_p = a·cos ωt + b·sin ωt by rationalising 1/p(iω): a = (F0/m)(ω0² − ω²)/N and
/// b = (F0/m)·2pω/N with N = |p(iω)|². None where p(iω) = 0.
pub fn rationalised(a: &Analysis) -> Option<(f64, f64)> {
    let z = a.p_of_i_omega;
    let n = z.norm_sqr();
    (a.amplitude().is_some() && n > 0.0)
        .then(|| (a.force_per_mass * z.re / n, a.force_per_mass * z.im / n))
}

/// The rationalised x_p with numbers: `0.125 cos(2.646t) + 0.3307 sin(2.646t)`.
pub fn rationalised_form(a: &Analysis) -> String {
    match rationalised(a) {
        Some((c, s)) => {
            let w = rate_t(a.params.omega);
            combine(&[(c, &format!("cos({w})")), (s, &format!("sin({w})"))], 4)
        }
        None => "none".to_string(),
    }
}

/// The complementary solution with its constants, e.g.
/// `e^(-t)(-0.125 cos(2.828t) - 0.3536 sin(2.828t))`.
pub fn complementary(a: &Analysis) -> String {
    let (c1, c2) = (a.c1, a.c2);
    match a.complementary {
        Complementary::Underdamped { p, omega_d } => {
            let w = rate_t(omega_d);
            let inner = combine(&[(c1, &format!("cos({w})")), (c2, &format!("sin({w})"))], 4);
            wrap_decay(&decay(p), &inner)
        }
        Complementary::Critical { p } => {
            let inner = combine(&[(c1, ""), (c2, "t")], 4);
            wrap_decay(&decay(p), &inner)
        }
        Complementary::Overdamped { r1, r2 } => {
            // A zero root (no spring) leaves a bare constant term.
            combine(&[(c1, &decay(-r1)), (c2, &decay(-r2))], 4)
        }
        Complementary::Undamped { omega0 } => {
            let w = rate_t(omega0);
            combine(&[(c1, &format!("cos({w})")), (c2, &format!("sin({w})"))], 4)
        }
        Complementary::FreeMass => combine(&[(c1, ""), (c2, "t")], 4),
    }
}

fn wrap_decay(factor: &str, inner: &str) -> String {
    if inner == "0" {
        "0".to_string()
    } else if factor.is_empty() {
        inner.to_string()
    } else {
        format!("{factor}({inner})")
    }
}

/// The general form of x_c for the case, with symbols: `e^(-pt)(c1 cos ω_d t + c2 sin ω_d t)`.
pub fn complementary_form(a: &Analysis) -> &'static str {
    match a.complementary {
        Complementary::Underdamped { .. } => "e^(-pt)(c1 cos(ω_d t) + c2 sin(ω_d t))",
        Complementary::Critical { .. } => "(c1 + c2 t) e^(-pt)",
        Complementary::Overdamped { .. } => "c1 e^(r1 t) + c2 e^(r2 t)",
        Complementary::Undamped { .. } => "c1 cos(ω0 t) + c2 sin(ω0 t)",
        Complementary::FreeMass => "c1 + c2 t",
    }
}

/// X(t) = x_p + x_c with every number in.
pub fn general_solution(a: &Analysis) -> String {
    let xp = particular(a);
    let xc = complementary(a);
    match (xp.as_str(), xc.as_str()) {
        (_, "0") => xp,
        ("0", _) => xc,
        _ if xc.starts_with('-') => format!("{xp} - {}", &xc[1..]),
        _ => format!("{xp} + {xc}"),
    }
}

/// One sentence on the resonance peak, or why there is none.
pub fn resonance_sentence(a: &Analysis) -> String {
    if a.params.force == 0.0 {
        return match a.resonance.omega_r() {
            Some(omega_r) => format!(
                "with F0 = 0 there is no drive and A = 0 at every ω, but the gain \
                 1/|p(iω)| peaks at ω_r = {} s⁻¹, where any drive would resonate",
                num(omega_r)
            ),
            None => "with F0 = 0 there is no drive, and A = 0 at every ω".to_string(),
        };
    }
    match a.resonance {
        Resonance::Peak {
            omega_r,
            peak_amplitude,
        } => format!(
            "the amplitude peaks at ω_r = {} s⁻¹, where A = {} m",
            num(omega_r),
            num(peak_amplitude)
        ),
        Resonance::None(NoPeak::HeavilyDamped) => format!(
            "no resonant peak: {}; A(0) = |F0|/k = {} m",
            NoPeak::HeavilyDamped.reason(),
            num(a.force_per_mass.abs() / a.omega0_sq)
        ),
        Resonance::None(NoPeak::Undamped) if a.omega0 > 0.0 => format!(
            "no finite peak: with no damping A is infinite at ω = ω0 = {} s⁻¹, the pure \
             resonance where the response grows like t",
            num(a.omega0)
        ),
        Resonance::None(reason) => format!("no resonant peak: {}", reason.reason()),
    }
}

/// One sentence on the 3 dB points of A(ω), where A = A_max/√2, and their bandwidth
/// (the half-power points are P(ω)'s: see `model::energy::power_half_points`).
pub fn bandwidth_sentence(a: &Analysis) -> String {
    match a.half_power {
        Some(hp) => match (hp.lower, hp.width()) {
            (Some(lo), Some(w)) => format!(
                "3 dB points (A = A_max/√2) ω₋ = {} and ω₊ = {} s⁻¹, so the 3 dB bandwidth is Δω = {} s⁻¹",
                num(lo),
                num(hp.upper),
                num(w)
            ),
            _ if a.resonance.omega_r().is_none() => format!(
                "only one 3 dB point (A = A_max/√2), ω₊ = {} s⁻¹: A is largest at ω = 0, so \
                 there is no lower one and no 3 dB bandwidth",
                num(hp.upper)
            ),
            _ => format!(
                "only one 3 dB point (A = A_max/√2), ω₊ = {} s⁻¹: A never falls to A_max/√2 \
                 below the peak, so there is no 3 dB bandwidth",
                num(hp.upper)
            ),
        },
        None => "no 3 dB bandwidth: the amplitude has no finite maximum".to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Params;

    #[test]
    fn airplane_w_formulas() {
        let a = Analysis::new(&Params::airplane_w());
        assert_eq!(
            equation(&a),
            "900 x'' + 1800 x' + 8100 x = 1800 cos(2.646t)"
        );
        assert_eq!(normalized_equation(&a), "x'' + 2 x' + 9 x = 2 cos(2.646t)");
        assert_eq!(characteristic_equation(&a), "r² + 2 r + 9 = 0");
        assert_eq!(particular(&a), "0.3536 cos(2.646t - 1.209)");
        assert_eq!(
            complementary(&a),
            "e^(-t)(-0.125 cos(2.828t) - 0.3536 sin(2.828t))"
        );
        assert_eq!(
            general_solution(&a),
            "0.3536 cos(2.646t - 1.209) + e^(-t)(-0.125 cos(2.828t) - 0.3536 sin(2.828t))"
        );
    }

    #[test]
    fn a_zero_root_gives_a_bare_constant() {
        let params = Params {
            stiffness: 0.0,
            x0: 0.1,
            ..Params::airplane_w()
        };
        let a = Analysis::new(&params);
        assert!(!complementary(&a).contains(" 1 "), "{}", complementary(&a));
        assert!(
            complementary(&a).contains("e^(-2t)"),
            "{}",
            complementary(&a)
        );
    }

    #[test]
    fn pure_resonance_grows_like_t() {
        let params = Params {
            damping: 0.0,
            omega: 3.0,
            ..Params::airplane_w()
        };
        let a = Analysis::new(&params);
        assert_eq!(particular(&a), "0.3333 t sin(3t)");
    }
}
