//! Families of functions of t on samples: how far a function is from the span of others,
//! and whether a student's family (an expression with free constants, in any form) is
//! the expected one, `values + span(basis)`.
//!
//! A family is judged by evaluation alone, in whichever of three ways its expression
//! allows:
//! - linear in real constants (`A cos ωt + B sin ωt`, `c1 e^(r1 t) + c2 e^(r2 t)`): its
//!   value with the constants 0 and the function each constant multiplies, fitted by
//!   least squares;
//! - nonlinear in real constants (`R e^(−t) cos(2.83t − δ)`): at several choices of the
//!   constants, each member must lie in the expected family and the derivatives with
//!   respect to the constants (central differences) must span its basis, so the family
//!   is all of it and not a part;
//! - linear in complex constants (`A e^((−1 + 2.83i)t) + B e^((−1 − 2.83i)t)`): its
//!   complex span must be the expected basis's, whose real members are then the same.

use crate::practice::answer::{Function, ParseError};
use num_complex::Complex64;

/// The scale a function's samples are judged on at each time: S + t·|x'(t)| (see
/// `Question::check_function`).
pub(super) fn scales(times: &[f64], y: &[f64]) -> Vec<f64> {
    let size = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let slope = |i: usize, j: usize| {
        let dt = times[j] - times[i];
        if dt.abs() > 0.0 {
            ((y[j] - y[i]) / dt).abs()
        } else {
            0.0
        }
    };
    (0..y.len())
        .map(|i| {
            let left = if i > 0 { slope(i - 1, i) } else { 0.0 };
            let right = if i + 1 < y.len() {
                slope(i, i + 1)
            } else {
                0.0
            };
            size + times[i].abs() * left.max(right)
        })
        .collect()
}

/// How far `target` is from the span of `columns`, on the scale of `reference`: the
/// largest |residual|/scale over the samples after a least-squares fit weighted by
/// 1/scale. 0 for a perfect fit; infinite when the reference is zero and the target not.
pub(super) fn fit_error(
    times: &[f64],
    reference: &[f64],
    target: &[f64],
    columns: &[Vec<f64>],
) -> f64 {
    fit_error_on(&scales(times, reference), target, columns)
}

/// [`fit_error`] on a given scale per sample.
pub(super) fn fit_error_on(scale: &[f64], target: &[f64], columns: &[Vec<f64>]) -> f64 {
    let n = target.len().min(scale.len());
    let floor = scale.iter().fold(0.0f64, |m, s| m.max(*s)) * 1e-12;
    let w: Vec<f64> = scale[..n]
        .iter()
        .map(|s| if *s > floor && *s > 0.0 { 1.0 / s } else { 0.0 })
        .collect();
    // Weighted residual r = W·target − projection onto span(W·columns), by modified
    // Gram–Schmidt (columns that add nothing new are skipped).
    let mut r: Vec<f64> = (0..n).map(|i| target[i] * w[i]).collect();
    let mut basis: Vec<Vec<f64>> = Vec::new();
    let norm_of = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    for c in columns {
        let mut q: Vec<f64> = (0..n)
            .map(|i| c.get(i).copied().unwrap_or(0.0) * w[i])
            .collect();
        let original = norm_of(&q);
        for _ in 0..2 {
            for b in &basis {
                let dot: f64 = q.iter().zip(b).map(|(x, y)| x * y).sum();
                for (x, y) in q.iter_mut().zip(b) {
                    *x -= dot * y;
                }
            }
        }
        let left = norm_of(&q);
        if original > 0.0 && left > 1e-9 * original {
            for x in &mut q {
                *x /= left;
            }
            basis.push(q);
        }
    }
    for _ in 0..2 {
        for b in &basis {
            let dot: f64 = r.iter().zip(b).map(|(x, y)| x * y).sum();
            for (x, y) in r.iter_mut().zip(b) {
                *x -= dot * y;
            }
        }
    }
    let mut worst = 0.0f64;
    for i in 0..n {
        if w[i] > 0.0 {
            worst = worst.max(r[i].abs());
        } else if target[i].abs() > 0.0 && scale[i] == 0.0 {
            return f64::INFINITY;
        }
    }
    worst
}

/// How a family compares with the expected one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Fit {
    /// The largest error of any test (0 for the same family).
    pub(super) error: f64,
    /// Whether some basis function lies outside the student's family: too few
    /// constants, or constants on the wrong functions.
    pub(super) too_few: bool,
}

/// A linear family `g0 + span(columns)` against `values + span(basis)`, each test on the
/// scale of what it measures (the difference g0 − values on the scale of `values`).
pub(super) fn linear_fit(
    times: &[f64],
    values: &[f64],
    basis: &[Vec<f64>],
    g0: &[f64],
    columns: &[Vec<f64>],
    tol: f64,
) -> Fit {
    let diff: Vec<f64> = g0.iter().zip(values).map(|(g, v)| g - v).collect();
    let reference = if values.iter().any(|v| *v != 0.0) {
        values
    } else {
        g0
    };
    let mut error = fit_error(times, reference, &diff, basis);
    for h in columns {
        error = error.max(fit_error(times, h, h, basis));
    }
    let mut too_few = false;
    for b in basis {
        let r = fit_error(times, b, b, columns);
        too_few |= r > tol;
        error = error.max(r);
    }
    Fit { error, too_few }
}

/// How a student's constants are set from real parameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Constants {
    /// One real parameter per constant.
    Real,
    /// Two per constant, its real and imaginary parts (`Re(A e^(λt))` with A complex).
    Complex,
}

impl Constants {
    pub(super) fn count(self, k: usize) -> usize {
        match self {
            Constants::Real => k,
            Constants::Complex => 2 * k,
        }
    }

    fn of(self, params: &[f64]) -> Vec<Complex64> {
        match self {
            Constants::Real => params.iter().map(|&x| Complex64::new(x, 0.0)).collect(),
            Constants::Complex => params
                .chunks(2)
                .map(|c| Complex64::new(c[0], c.get(1).copied().unwrap_or(0.0)))
                .collect(),
        }
    }
}

/// The student's function sampled at `times` with real parameters, when every sample is
/// real (None when some has an imaginary part).
pub(super) fn real_samples(
    f: &Function,
    times: &[f64],
    how: Constants,
    params: &[f64],
) -> Result<Option<Vec<f64>>, ParseError> {
    let c = how.of(params);
    let mut out = Vec::with_capacity(times.len());
    for &t in times {
        let z = f.at_complex(t, &c)?;
        if z.im.abs() > 1e-9 * z.re.abs().max(1e-12) {
            return Ok(None);
        }
        out.push(z.re);
    }
    Ok(Some(out))
}

/// Parameters for the tests of a family, the same every time: sizes 0.3 to 1.7, both
/// signs, none 0.
pub(super) fn trial(i: usize, n: usize) -> Vec<f64> {
    (0..n)
        .map(|j| {
            let x = 0.3 + ((i * 7 + j * 5 + 3) % 11) as f64 * 0.14;
            if (i + j) % 3 == 1 { -x } else { x }
        })
        .collect()
}

/// A function sampled at real parameters: its samples when all are real.
pub(super) type Sampler<'a> = dyn Fn(&[f64]) -> Result<Option<Vec<f64>>, ParseError> + 'a;

/// Whether the function is linear in its parameters: at two trials its value is g0 plus
/// the sum of each column times its parameter.
pub(super) fn is_linear(
    sample: &Sampler,
    g0: &[f64],
    columns: &[Vec<f64>],
) -> Result<bool, ParseError> {
    for i in 0..2 {
        let c = trial(i, columns.len());
        let Some(got) = sample(&c)? else {
            return Ok(false);
        };
        let scale = got.iter().chain(g0).fold(0.0f64, |m, x| m.max(x.abs()))
            + columns
                .iter()
                .zip(&c)
                .map(|(h, cj)| cj.abs() * h.iter().fold(0.0f64, |m, x| m.max(x.abs())))
                .sum::<f64>();
        let linear = got.iter().enumerate().all(|(i, g)| {
            let want = g0[i] + columns.iter().zip(&c).map(|(h, cj)| cj * h[i]).sum::<f64>();
            (g - want).abs() <= 1e-7 * scale.max(1e-300)
        });
        if !linear {
            return Ok(false);
        }
    }
    Ok(true)
}

/// A family nonlinear in its parameters: at three trials, the member lies in the
/// expected family (its difference from `values` in span(basis), on the scale of
/// `values`), and the derivatives with respect to the parameters lie in span(basis) and
/// span it. None when some trial has no real value.
pub(super) fn nonlinear_fit(
    times: &[f64],
    values: &[f64],
    basis: &[Vec<f64>],
    sample: &Sampler,
    params: usize,
    tol: f64,
) -> Result<Option<Fit>, ParseError> {
    let mut error = 0.0f64;
    let mut too_few = false;
    for i in 0..3 {
        let c = trial(i + 2, params);
        let Some(y) = sample(&c)? else {
            return Ok(None);
        };
        let r: Vec<f64> = y.iter().zip(values).map(|(a, b)| a - b).collect();
        let reference = if values.iter().any(|v| *v != 0.0) {
            values
        } else {
            &y
        };
        error = error.max(fit_error(times, reference, &r, basis));
        let mut jacobian = Vec::with_capacity(params);
        for j in 0..params {
            let h = 1e-5 * c[j].abs().max(1.0);
            let (mut up, mut down) = (c.clone(), c.clone());
            up[j] += h;
            down[j] -= h;
            let (Some(a), Some(b)) = (sample(&up)?, sample(&down)?) else {
                return Ok(None);
            };
            let d: Vec<f64> = a.iter().zip(&b).map(|(a, b)| (a - b) / (2.0 * h)).collect();
            if d.iter().any(|x| *x != 0.0) {
                error = error.max(fit_error(times, &d, &d, basis));
            }
            jacobian.push(d);
        }
        for b in basis {
            let e = fit_error(times, b, b, &jacobian);
            too_few |= e > tol;
            error = error.max(e);
        }
    }
    Ok(Some(Fit { error, too_few }))
}

/// A family linear in complex constants, `g0 + span_C(columns)`, against
/// `values + span_C(basis)` (the basis real): as real vectors of the real and imaginary
/// parts, each complex column c giving c and i·c.
pub(super) fn complex_fit(
    times: &[f64],
    values: &[f64],
    basis: &[Vec<f64>],
    g0: &[Complex64],
    columns: &[Vec<Complex64>],
    tol: f64,
) -> Fit {
    let split = |v: &[Complex64]| -> Vec<f64> {
        v.iter()
            .map(|z| z.re)
            .chain(v.iter().map(|z| z.im))
            .collect()
    };
    let real = |v: &[f64]| -> Vec<f64> { v.iter().copied().chain(v.iter().map(|_| 0.0)).collect() };
    let imag = |v: &[f64]| -> Vec<f64> { v.iter().map(|_| 0.0).chain(v.iter().copied()).collect() };
    let twice = |s: Vec<f64>| -> Vec<f64> { s.iter().chain(&s).copied().collect() };
    let basis2: Vec<Vec<f64>> = basis.iter().flat_map(|b| [real(b), imag(b)]).collect();
    let columns2: Vec<Vec<f64>> = columns
        .iter()
        .flat_map(|c| {
            let ic: Vec<Complex64> = c.iter().map(|z| z * Complex64::i()).collect();
            [split(c), split(&ic)]
        })
        .collect();
    let diff: Vec<Complex64> = g0
        .iter()
        .zip(values)
        .map(|(g, v)| g - Complex64::new(*v, 0.0))
        .collect();
    let mut error = fit_error_on(&twice(scales(times, values)), &split(&diff), &basis2);
    for c in &columns2 {
        let n = c.len() / 2;
        let own: Vec<f64> = (0..n).map(|i| c[i].hypot(c[n + i])).collect();
        error = error.max(fit_error_on(&twice(scales(times, &own)), c, &basis2));
    }
    let mut too_few = false;
    for b in basis {
        let e = fit_error_on(&twice(scales(times, b)), &real(b), &columns2);
        too_few |= e > tol;
        error = error.max(e);
    }
    Fit { error, too_few }
}
