//! The one rule for "equal" and "zero".
//!
//! Floating point leaves rounding in every computed number: with k = 2 and m = 1,
//! ω0 = √2 squares back to 2.0000000000000004, so ω0² − ω² for ω = ω0 comes out as
//! −4.4e-16 rather than 0. A difference that small is not a fact about the wing, and
//! showing it (or letting it pick a regime) contradicts what the student was told. So
//! every regime decision and every printed value asks these functions: two quantities
//! within [`REL_TOL`] of the larger are equal, and a quantity within [`REL_TOL`] of the
//! scale it sits beside is zero, everywhere at once.

/// Relative tolerance for "equal" and "zero": one part in 10¹². It is some 4500 times the
/// rounding of one f64 operation (2.2e-16), so the few roundings behind any quantity the
/// tutor derives stay well inside it, and far below the four to six significant figures
/// it ever prints, so nothing a student could type as different is merged.
pub const REL_TOL: f64 = 1e-12;

/// Whether a and b are equal up to rounding: |a − b| ≤ REL_TOL · max(|a|, |b|).
pub fn equal(a: f64, b: f64) -> bool {
    (a - b).abs() <= REL_TOL * a.abs().max(b.abs())
}

/// Whether x is zero up to rounding beside a quantity of size `scale`.
pub fn zero(x: f64, scale: f64) -> bool {
    x.abs() <= REL_TOL * scale.abs()
}

/// x, or exactly 0 when it is only rounding beside `scale`.
pub fn snap(x: f64, scale: f64) -> f64 {
    if zero(x, scale) { 0.0 } else { x }
}

/// a − b, or exactly 0 when the two are equal up to rounding: what is left of a start
/// minus x_p's start is 0, not 1e-18, when the wing starts on x_p.
pub fn difference(a: f64, b: f64) -> f64 {
    snap(a - b, a.abs().max(b.abs()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounding_of_a_square_root_is_equality() {
        let w0 = 2f64.sqrt();
        assert!(equal(w0 * w0, 2.0));
        assert!(w0 * w0 != 2.0, "the rounding this rule exists for");
        assert!(!equal(2.0, 2.0 * (1.0 + 1e-9)));
        assert_eq!(snap(-2.734e-16, 2.0), 0.0);
        assert_eq!(snap(1e-9, 2.0), 1e-9);
        assert!(zero(0.0, 0.0));
        let xp0 = 0.1 + 1e-17;
        assert_eq!(difference(0.1, xp0), 0.0);
        assert_eq!(difference(0.1, 0.05), 0.05);
    }
}
