//! Numbers as a student reads them: a few significant figures, no "-0", no "NaN".

use num_complex::Complex64;

/// `x` to `digits` significant figures, trailing zeros dropped; scientific notation for
/// very large or very small sizes. Non-finite values print as "undefined" rather than
/// leaking "NaN" onto a screen.
///
/// A half rounds away from zero, as a student rounds by hand: 393.75 J is 393.8 J, and
/// 2.5 to one figure is 3. A value within the model's tolerance of a half counts as the
/// half (the 393.75 J of ½·m·ω²·A² comes out of floating point as 393.74999999999994),
/// so the rounding follows the number the working gives, not its last binary digit.
pub fn sig(x: f64, digits: usize) -> String {
    if !x.is_finite() {
        return "undefined".to_string();
    }
    if x == 0.0 {
        return "0".to_string();
    }
    // Formatting rounds the exact binary value half to even; nudged away from zero by
    // the tolerance, a half (or rounding just short of one) lands above it instead.
    let x = x * (1.0 + crate::model::tolerance::REL_TOL);
    let digits = digits.max(1);
    let mag = x.abs().log10().floor() as i32;
    if !(-4..9).contains(&mag) {
        let s = format!("{:.*e}", digits - 1, x);
        return match s.split_once('e') {
            Some((mantissa, exp)) => format!("{}e{}", trim_zeros(mantissa), exp),
            None => s,
        };
    }
    let decimals = (digits as i32 - 1 - mag).max(0) as usize;
    let s = format!("{:.*}", decimals, x);
    let s = trim_zeros(&s);
    if s == "-0" { "0".to_string() } else { s }
}

fn trim_zeros(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s.to_string()
    }
}

/// The tutor's usual precision: four significant figures (ω_r = 2.646).
pub fn num(x: f64) -> String {
    sig(x, 4)
}

/// A complex number as `a + bi`, `a - bi`, `bi` or `a`.
pub fn complex(z: Complex64, digits: usize) -> String {
    let re = sig(z.re, digits);
    let im_abs = sig(z.im.abs(), digits);
    if im_abs == "0" {
        return re;
    }
    if re == "0" {
        return if z.im < 0.0 {
            format!("-{im_abs}i")
        } else {
            format!("{im_abs}i")
        };
    }
    let sign = if z.im < 0.0 { '-' } else { '+' };
    format!("{re} {sign} {im_abs}i")
}

/// Degrees from radians, to one decimal place: "69.3°".
pub fn degrees(rad: f64) -> String {
    format!("{}°", sig(rad.to_degrees(), 4))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_figures() {
        assert_eq!(sig(7f64.sqrt(), 4), "2.646");
        assert_eq!(sig(0.35355339, 4), "0.3536");
        assert_eq!(sig(900.0, 4), "900");
        assert_eq!(sig(-0.125, 4), "-0.125");
        assert_eq!(sig(1.5, 6), "1.5");
        assert_eq!(sig(-1e-9, 3), "-1e-9");
        assert_eq!(sig(123456789012.0, 3), "1.23e11");
        assert_eq!(sig(-0.00001, 2), "-1e-5");
        assert_eq!(sig(f64::NAN, 4), "undefined");
        assert_eq!(sig(-0.0, 4), "0");
        assert_eq!(sig(-0.00004, 1), "-4e-5");
    }

    /// Halves round away from zero, also where floating point leaves them a hair short.
    #[test]
    fn halves_round_away_from_zero() {
        assert_eq!(sig(393.75, 4), "393.8");
        assert_eq!(sig(0.5 * 900.0 * 7.0 * 0.125, 4), "393.8");
        assert_eq!(sig(393.749_999_999_999_94, 4), "393.8");
        assert_eq!(sig(-393.75, 4), "-393.8");
        assert_eq!(sig(2.5, 1), "3");
        assert_eq!(sig(0.125, 2), "0.13");
        assert_eq!(sig(0.25, 1), "0.3");
        assert_eq!(sig(1.25e-7, 2), "1.3e-7");
        // A value plainly below the half still rounds down.
        assert_eq!(sig(393.7499, 4), "393.7");
        assert_eq!(sig(0.35, 1), "0.4");
    }

    #[test]
    fn complex_numbers() {
        assert_eq!(complex(Complex64::new(-1.0, 8f64.sqrt()), 4), "-1 + 2.828i");
        assert_eq!(
            complex(Complex64::new(-1.0, -8f64.sqrt()), 4),
            "-1 - 2.828i"
        );
        assert_eq!(complex(Complex64::new(0.0, 3.0), 4), "3i");
        assert_eq!(complex(Complex64::new(2.0, 0.0), 4), "2");
    }
}
