//! Marking a function of t on its samples, with free constants fitted by least squares.

use super::mark::{CLOSE_NOTE, FUNCTION_TOLERANCE_FACTOR, Mark, Verdict};
use crate::practice::answer::{Answer, ExpressionAnswer, Function, ParseError, UnitKind};
use crate::practice::question::{CLOSE_TOLERANCE, Misconception, Question};

impl Question {
    /// Marks a function of t against `e` on its samples.
    ///
    /// The error at each sample time tᵢ is measured against the scale of the function,
    /// S + tᵢ·|x'(tᵢ)|, where S is the largest |x| over the samples and x' the slope
    /// between neighbouring samples: a 3-significant-figure amplitude or phase moves x by
    /// about 0.5% of S, and a 3-significant-figure frequency by about 0.5% of t·|x'|. The
    /// answer is right when every sample is within [`FUNCTION_TOLERANCE_FACTOR`] times the
    /// tolerance of that scale (several rounded coefficients add up: a·cos + b·sin, each
    /// to 3 figures, can be off by 0.7% of the amplitude), close within
    /// [`CLOSE_TOLERANCE`].
    ///
    /// With free constants (`e.basis` not empty) the student's answer must be linear in
    /// its constants (A, B, c1 …), and its family must equal `values + span(basis)`:
    /// its value with every constant 0 differs from `values` by a member of the span,
    /// each function its constants multiply is in the span, and each basis function is
    /// in the span of the student's (so too few constants is wrong). Membership is by
    /// least squares weighted by the scale above. Equivalent forms (a·cos + b·sin,
    /// R·cos(ωt − φ), R·sin(ωt + θ), other names or orders of constants) are all right.
    ///
    /// A wrong answer is matched against the question's traps that are functions of t
    /// (sampled at the same times, with their own basis), then against `−values` (`sign`).
    pub fn check_function(&self, e: &ExpressionAnswer, f: &Function) -> Result<Mark, ParseError> {
        if let Some(u) = f.unit
            && !UnitKind::Length.accepts(u.dimension)
        {
            return Err(ParseError::new(UnitKind::Length.refusal(&u)));
        }
        let n = e.times.len().min(e.values.len());
        let times = &e.times[..n];
        let values = &e.values[..n];
        let k = f.constants.len();
        if e.basis.is_empty() && k > 0 {
            return Err(ParseError::new(format!(
                "this answer has no free constants, but yours has {}: work out their values \
                 (from x(0) and x'(0), or by putting x_p into the equation)",
                f.constants.join(", ")
            )));
        }
        let sample = |c: &[f64]| -> Result<Vec<f64>, ParseError> {
            times.iter().map(|&t| f.at(t, c)).collect()
        };
        let zeros = vec![0.0; k];
        let g0 = sample(&zeros)?;
        let mut columns = Vec::with_capacity(k);
        for j in 0..k {
            let mut c = zeros.clone();
            c[j] = 1.0;
            let gj = sample(&c)?;
            columns.push(gj.iter().zip(&g0).map(|(a, b)| a - b).collect::<Vec<f64>>());
        }
        // Linear in its constants: two other choices of them agree with g0 + Σ c·h.
        for trial in [0.7, -2.3] {
            let c: Vec<f64> = (0..k).map(|j| trial * (1.0 + 0.37 * j as f64)).collect();
            let got = sample(&c)?;
            let scale = got.iter().chain(&g0).fold(0.0f64, |m, x| m.max(x.abs()))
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
                return Err(ParseError::new(
                    "write each free constant as a multiplier, as in \
                     e^(−t)(A cos(2.83t) + B sin(2.83t)): the constants must not sit inside \
                     cos, sin or a power",
                ));
            }
        }
        let read_as = f.text();
        let echo = format!("Read as x(t) = {read_as}.");
        let mark = |verdict: Verdict, misconception: Option<Misconception>, feedback: String| {
            Ok(Mark {
                verdict,
                correct: verdict == Verdict::Right,
                misconception,
                read_as: read_as.clone(),
                feedback,
            })
        };
        let diff: Vec<f64> = g0.iter().zip(values).map(|(g, v)| g - v).collect();
        let mut error = fit_error(times, values, &diff, &e.basis);
        let mut too_few = false;
        for h in &columns {
            error = error.max(fit_error(times, h, h, &e.basis));
        }
        for b in &e.basis {
            let r = fit_error(times, b, b, &columns);
            if r > self.tolerance * FUNCTION_TOLERANCE_FACTOR {
                too_few = true;
            }
            error = error.max(r);
        }
        let tol = self.tolerance * FUNCTION_TOLERANCE_FACTOR;
        if error <= tol {
            return mark(
                Verdict::Right,
                None,
                format!("{echo} Right: x(t) = {}.", e.text),
            );
        }
        if too_few {
            let need = e.basis.len();
            return mark(
                Verdict::Wrong,
                None,
                format!(
                    "{echo} Not right: the answer has {need} free constant{} (one for each \
                     function of the transient), and {}.",
                    if need == 1 { "" } else { "s" },
                    match k {
                        0 => "yours has none".to_string(),
                        _ if k < need => {
                            format!("yours has only {k} ({})", f.constants.join(", "))
                        }
                        _ => format!(
                            "yours ({}) do not multiply the same functions",
                            f.constants.join(", ")
                        ),
                    }
                ),
            );
        }
        // A trap that is a function of t, sampled at the answer's times.
        let trap = self.traps.iter().find(|t| match &t.answer {
            Answer::Expression(te) if te.values.len() >= n && te.times.len() >= n => {
                let d: Vec<f64> = g0.iter().zip(&te.values).map(|(g, v)| g - v).collect();
                fit_error(times, &te.values[..n], &d, &te.basis) <= tol
            }
            _ => false,
        });
        if let Some(trap) = trap {
            let pointer = trap
                .misconception
                .map(|m| format!(" See {}.", self.lesson_for(m)))
                .unwrap_or_default();
            return mark(
                Verdict::Wrong,
                trap.misconception,
                format!("{echo} Not right. {}{pointer}", trap.explanation),
            );
        }
        if error <= tol.max(CLOSE_TOLERANCE) {
            return mark(Verdict::Close, None, format!("{echo} {CLOSE_NOTE}"));
        }
        let negated: Vec<f64> = g0.iter().zip(values).map(|(g, v)| -g - v).collect();
        if fit_error(times, values, &negated, &e.basis) <= tol {
            let m = Misconception::Sign;
            return mark(
                Verdict::Wrong,
                Some(m),
                format!(
                    "{echo} Not right. {} See {}.",
                    m.explanation(),
                    self.lesson_for(m)
                ),
            );
        }
        mark(Verdict::Wrong, None, format!("{echo} Not right."))
    }
}

/// The scale a function's samples are judged on at each time: S + t·|x'(t)| (see
/// [`Question::check_function`]).
fn scales(times: &[f64], y: &[f64]) -> Vec<f64> {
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
    let scale = scales(times, reference);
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
        for b in &basis {
            let dot: f64 = q.iter().zip(b).map(|(x, y)| x * y).sum();
            for (x, y) in q.iter_mut().zip(b) {
                *x -= dot * y;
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
    for b in &basis {
        let dot: f64 = r.iter().zip(b).map(|(x, y)| x * y).sum();
        for (x, y) in r.iter_mut().zip(b) {
            *x -= dot * y;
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
