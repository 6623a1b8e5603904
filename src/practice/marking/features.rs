//! Properties read off a function of t a student typed, so that a later part can be
//! marked against it (follow-through by properties, as STACK marks an ODE's solution):
//! its value and the functions its free constants multiply, sampled; its slope; how many
//! independent constants it has; its coefficients on given functions; the roots of the
//! second-order recurrence its constants' functions satisfy (so the roots of the
//! auxiliary equation its complementary function comes from); and where its slope first
//! vanishes.

use crate::practice::answer::{Function, ParseError};
use num_complex::Complex64;

/// A function's samples with every constant 0 (`values`) and, for each free constant,
/// the samples of the function it multiplies (`columns`).
#[derive(Debug, Clone, PartialEq)]
pub struct Family {
    pub values: Vec<f64>,
    pub columns: Vec<Vec<f64>>,
}

pub fn samples(f: &Function, times: &[f64], constants: &[f64]) -> Result<Vec<f64>, ParseError> {
    times.iter().map(|&t| f.at(t, constants)).collect()
}

/// A choice of constants, the same on every run: none 0, none alike.
fn choice(i: usize, k: usize) -> Vec<f64> {
    (0..k)
        .map(|j| 0.4 + 0.9 * (1.7 * (i + 1) as f64 + 2.3 * (j + 1) as f64).sin())
        .collect()
}

/// The family `f` describes on `times` (see [`Family`]), whatever the form of its
/// constants: linear (A, B, c1 …: the value with them 0 and what each multiplies),
/// amplitude and phase (R cos(ωt − δ)) or complex (A e^(λt) + B e^(λ̄t), Re(A e^(λt))):
/// then a member and the directions the family spans, read off members at several
/// choices of the constants (complex ones, taking the real part, where real constants
/// give no real value).
pub fn family(f: &Function, times: &[f64]) -> Result<Family, ParseError> {
    let k = f.constants.len();
    if k == 0 {
        return Ok(Family {
            values: samples(f, times, &[])?,
            columns: Vec::new(),
        });
    }
    if let Some(linear) = linear_family(f, times) {
        return Ok(linear);
    }
    let real: Option<Vec<Vec<f64>>> = (0..2 * k + 4)
        .map(|i| samples(f, times, &choice(i, k)).ok())
        .collect();
    let members = match real {
        Some(m) => m,
        None => (0..2 * k + 4)
            .map(|i| {
                let (re, im) = (choice(i, k), choice(i + 17, k));
                let c: Vec<Complex64> = re
                    .iter()
                    .zip(&im)
                    .map(|(&a, &b)| Complex64::new(a, b))
                    .collect();
                times
                    .iter()
                    .map(|&t| f.at_complex(t, &c).map(|z| z.re))
                    .collect::<Result<Vec<f64>, ParseError>>()
            })
            .collect::<Result<Vec<Vec<f64>>, ParseError>>()?,
    };
    let base = members.first().cloned().unwrap_or_default();
    let differences: Vec<Vec<f64>> = members[1..]
        .iter()
        .map(|m| m.iter().zip(&base).map(|(a, b)| a - b).collect())
        .collect();
    Ok(Family {
        values: base,
        columns: orthonormal(&differences, 1e-6),
    })
}

/// The family of `f` where it is linear in real constants: its value with them 0 and
/// what each multiplies (None when it is not, checked at two other choices).
fn linear_family(f: &Function, times: &[f64]) -> Option<Family> {
    let k = f.constants.len();
    let zeros = vec![0.0; k];
    let values = samples(f, times, &zeros).ok()?;
    let mut columns = Vec::with_capacity(k);
    for j in 0..k {
        let mut c = zeros.clone();
        c[j] = 1.0;
        let s = samples(f, times, &c).ok()?;
        columns.push(
            s.iter()
                .zip(&values)
                .map(|(a, b)| a - b)
                .collect::<Vec<f64>>(),
        );
    }
    for i in [3, 8] {
        let c = choice(i, k);
        let got = samples(f, times, &c).ok()?;
        let size = got
            .iter()
            .chain(&values)
            .fold(0.0f64, |m, x| m.max(x.abs()))
            + columns
                .iter()
                .zip(&c)
                .map(|(h, cj)| cj.abs() * h.iter().fold(0.0f64, |m, x| m.max(x.abs())))
                .sum::<f64>();
        let linear = got.iter().enumerate().all(|(s, g)| {
            let want = values[s] + columns.iter().zip(&c).map(|(h, cj)| cj * h[s]).sum::<f64>();
            (g - want).abs() <= 1e-7 * size.max(1e-300)
        });
        if !linear {
            return None;
        }
    }
    Some(Family { values, columns })
}

/// The slope of `f` (constants `c`) at t, by a central difference of step `h`.
pub fn slope(f: &Function, t: f64, c: &[f64], h: f64) -> Result<f64, ParseError> {
    Ok((f.at(t + h, c)? - f.at(t - h, c)?) / (2.0 * h))
}

/// Orthonormal columns spanning `columns` (those adding less than `tol` of their size to
/// the span of the ones before are left out).
fn orthonormal(columns: &[Vec<f64>], tol: f64) -> Vec<Vec<f64>> {
    let mut out: Vec<Vec<f64>> = Vec::new();
    for c in columns {
        let size = c.iter().map(|x| x * x).sum::<f64>().sqrt();
        let mut q = c.clone();
        for b in &out {
            let dot: f64 = q.iter().zip(b).map(|(x, y)| x * y).sum();
            for (x, y) in q.iter_mut().zip(b) {
                *x -= dot * y;
            }
        }
        let left = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        if size > 0.0 && left > tol * size {
            for x in &mut q {
                *x /= left;
            }
            out.push(q);
        }
    }
    out
}

/// How many of `columns` are independent (to one part in a thousand): the number of
/// arbitrary constants an answer really has.
pub fn independent(columns: &[Vec<f64>]) -> usize {
    orthonormal(columns, 1e-3).len()
}

/// Least-squares coefficients of `y` on `basis` and the largest residual relative to
/// the size of `y` (None when the basis is degenerate or empty).
pub fn coefficients(y: &[f64], basis: &[Vec<f64>]) -> Option<(Vec<f64>, f64)> {
    let n = basis.len();
    if n == 0 {
        return None;
    }
    let len = y.len();
    let mut a = vec![vec![0.0; n + 1]; n];
    for i in 0..n {
        for j in 0..n {
            a[i][j] = (0..len).map(|s| basis[i][s] * basis[j][s]).sum();
        }
        a[i][n] = (0..len).map(|s| basis[i][s] * y[s]).sum();
    }
    let scale = (0..n).map(|i| a[i][i].abs()).fold(0.0f64, f64::max);
    if scale == 0.0 {
        return None;
    }
    // Gaussian elimination with partial pivoting.
    for col in 0..n {
        let pivot = (col..n).max_by(|&r, &s| a[r][col].abs().total_cmp(&a[s][col].abs()))?;
        if a[pivot][col].abs() <= 1e-12 * scale {
            return None;
        }
        a.swap(col, pivot);
        let pivot_row = a[col].clone();
        for (r, row) in a.iter_mut().enumerate() {
            if r != col {
                let factor = row[col] / pivot_row[col];
                for (x, p) in row.iter_mut().zip(&pivot_row).skip(col) {
                    *x -= factor * p;
                }
            }
        }
    }
    let coef: Vec<f64> = (0..n).map(|i| a[i][n] / a[i][i]).collect();
    let size = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let worst = (0..len)
        .map(|s| (y[s] - (0..n).map(|i| coef[i] * basis[i][s]).sum::<f64>()).abs())
        .fold(0.0, f64::max);
    let residual = if size > 0.0 { worst / size } else { worst };
    Some((coef, residual))
}

/// The roots of the auxiliary equation behind the functions the free constants of `f`
/// multiply: sampled at steps of `tau`, solutions of a second-order equation with
/// constant coefficients satisfy h(t + 2τ) = s1·h(t + τ) + s0·h(t), whose roots z are
/// e^(rτ) (Prony's method, exact for sums of exponentials). None when the functions
/// satisfy no such recurrence (the answer is not a complementary function of a
/// second-order equation). One function alone that satisfies a first-order recurrence
/// gives one root.
pub fn auxiliary_roots(f: &Function, tau: f64, steps: usize) -> Option<Vec<Complex64>> {
    let times: Vec<f64> = (0..steps).map(|i| tau * i as f64).collect();
    let fam = family(f, &times).ok()?;
    let cols: Vec<Vec<f64>> = fam
        .columns
        .iter()
        .filter_map(|c| {
            let size = c.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            (size > 0.0 && size.is_finite()).then(|| c.iter().map(|v| v / size).collect())
        })
        .collect();
    if cols.is_empty() {
        return None;
    }
    fn rows(c: &[f64]) -> impl Iterator<Item = (f64, f64, f64)> + '_ {
        (0..c.len().saturating_sub(2)).map(|i| (c[i + 2], c[i + 1], c[i]))
    }
    let (mut a11, mut a12, mut a22, mut b1, mut b2) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for c in &cols {
        for (h2, h1, h0) in rows(c) {
            a11 += h1 * h1;
            a12 += h1 * h0;
            a22 += h0 * h0;
            b1 += h2 * h1;
            b2 += h2 * h0;
        }
    }
    let det = a11 * a22 - a12 * a12;
    let fits = |s1: f64, s0: f64| {
        cols.iter()
            .flat_map(|c| rows(c))
            .all(|(h2, h1, h0)| (h2 - s1 * h1 - s0 * h0).abs() <= 1e-6)
    };
    if det.abs() > 1e-10 * (a11 + a22).powi(2) {
        let s1 = (b1 * a22 - b2 * a12) / det;
        let s0 = (a11 * b2 - a12 * b1) / det;
        if !fits(s1, s0) {
            return None;
        }
        let disc = Complex64::new(s1 * s1 + 4.0 * s0, 0.0).sqrt();
        let z1 = (Complex64::new(s1, 0.0) + disc) / 2.0;
        let z2 = (Complex64::new(s1, 0.0) - disc) / 2.0;
        if z1.norm() == 0.0 || z2.norm() == 0.0 {
            return None;
        }
        return Some(vec![z1.ln() / tau, z2.ln() / tau]);
    }
    // One exponential: h(t + τ) = z·h(t).
    let (mut num, mut den) = (0.0, 0.0);
    for c in &cols {
        for i in 0..c.len().saturating_sub(1) {
            num += c[i + 1] * c[i];
            den += c[i] * c[i];
        }
    }
    if den == 0.0 {
        return None;
    }
    let z = num / den;
    let one = cols
        .iter()
        .all(|c| (0..c.len().saturating_sub(1)).all(|i| (c[i + 1] - z * c[i]).abs() <= 1e-6));
    (one && z > 0.0).then(|| vec![Complex64::new(z.ln() / tau, 0.0)])
}

/// The kind of a pair of roots: complex, repeated or two real.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RootKind {
    Complex,
    Repeated,
    Real,
}

/// The kind of `roots` (one root alone counts as real).
pub fn root_kind(roots: &[Complex64]) -> RootKind {
    let size = roots
        .iter()
        .map(|r| r.norm())
        .fold(0.0f64, f64::max)
        .max(1e-12);
    if roots.iter().any(|r| r.im.abs() > 1e-4 * size) {
        RootKind::Complex
    } else if roots.len() == 2 && (roots[0] - roots[1]).norm() <= 1e-3 * size {
        RootKind::Repeated
    } else {
        RootKind::Real
    }
}

/// Whether two sets of two roots agree to `tol` (relative), in either order.
pub fn same_roots(a: &[Complex64], b: &[Complex64; 2], tol: f64) -> bool {
    if a.len() != 2 {
        return false;
    }
    let size = b[0].norm().max(b[1].norm()).max(1e-12);
    let close = |x: Complex64, y: Complex64| (x - y).norm() <= tol * size;
    (close(a[0], b[0]) && close(a[1], b[1])) || (close(a[0], b[1]) && close(a[1], b[0]))
}

/// The first t in (0, `end`] where the slope of `f` changes sign, found on `steps` steps
/// and refined by bisection.
pub fn first_rest(f: &Function, end: f64, steps: usize, h: f64) -> Option<f64> {
    let v = |t: f64| slope(f, t, &[], h).ok();
    let dt = end / steps as f64;
    let mut t0 = dt * 0.5;
    let mut v0 = v(t0)?;
    for i in 1..=steps {
        let t1 = dt * (i as f64 + 0.5);
        let v1 = v(t1)?;
        if v0 == 0.0 {
            return Some(t0);
        }
        if v0.signum() != v1.signum() {
            let (mut lo, mut hi, mut vlo) = (t0, t1, v0);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                let vm = v(mid)?;
                if vm.signum() == vlo.signum() {
                    lo = mid;
                    vlo = vm;
                } else {
                    hi = mid;
                }
            }
            return Some(0.5 * (lo + hi));
        }
        t0 = t1;
        v0 = v1;
    }
    None
}
