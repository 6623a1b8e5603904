//! Marking a function of t on its samples, with free constants in any form (see
//! `family`).

use super::family::{
    Constants, Fit, complex_fit, fit_error, is_linear, linear_fit, nonlinear_fit, real_samples,
};
use super::mark::{FUNCTION_TOLERANCE_FACTOR, Mark, Verdict};
use crate::practice::answer::{Answer, ExpressionAnswer, Function, ParseError, UnitKind};
use crate::practice::question::{CLOSE_TOLERANCE, Misconception, Question};
use num_complex::Complex64;

/// The sentence of a function that is close: never "give 3 significant figures" (an
/// expression has many numbers, and they may all have three).
const CLOSE_FUNCTION: &str = "Close, but not right: a number in it is off by more than rounding to 3 significant figures allows; carry more figures through the working.";

/// A student's family of functions, once its constants are understood.
enum Family {
    /// Linear in real parameters: the value with them 0, and what each multiplies.
    Linear {
        g0: Vec<f64>,
        columns: Vec<Vec<f64>>,
    },
    /// Judged by [`nonlinear_fit`] (no value at zero constants to compare traps with).
    Nonlinear(Fit),
    /// Linear in complex constants.
    Complex(Fit),
}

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
    /// With free constants (`e.basis` not empty) the student's family must equal
    /// `values + span(basis)`, whatever the form of its constants: linear (A, B, c1, …),
    /// amplitude and phase (R, δ), or complex (A e^(λt) + B e^(λ̄t), Re(A e^(λt)) with A
    /// complex); see `marking::family`. Too few constants is wrong.
    ///
    /// A wrong answer is matched against the question's traps that are functions of t
    /// (sampled at the same times, with their own basis), then against `−values` (`sign`);
    /// a general solution that is x_p alone has its transient dropped.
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
        let tol = self.tolerance * FUNCTION_TOLERANCE_FACTOR;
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
        let right = || {
            mark(
                Verdict::Right,
                None,
                format!("{echo} Right: x(t) = {}.", e.text),
            )
        };
        // The forms its constants may take, in turn; the first that fits is right, else
        // the first that applies is marked.
        let mut first: Option<(Family, Fit)> = None;
        for family in self.families(f, e, times, values, tol)? {
            let fit = match &family {
                Family::Linear { g0, columns } => {
                    linear_fit(times, values, &e.basis, g0, columns, tol)
                }
                Family::Nonlinear(fit) | Family::Complex(fit) => *fit,
            };
            if fit.error <= tol {
                return right();
            }
            if first.is_none() {
                first = Some((family, fit));
            }
        }
        let Some((family, fit)) = first else {
            return Err(self.unreal(f, times, values, tol));
        };
        // The traps that are functions of t, sampled at the answer's times: the same
        // family as the trap's. A mistake is named only when it is the one reading.
        if let Family::Linear { g0, columns } = &family {
            let found: Vec<&crate::practice::question::Trap> = self
                .traps
                .iter()
                .filter(|t| match &t.answer {
                    Answer::Expression(te) if te.values.len() >= n && te.times.len() >= n => {
                        let basis: Vec<Vec<f64>> = te
                            .basis
                            .iter()
                            .map(|b| b[..n.min(b.len())].to_vec())
                            .collect();
                        linear_fit(times, &te.values[..n], &basis, g0, columns, tol).error <= tol
                    }
                    _ => false,
                })
                .collect();
            if let Some(first) = found.first() {
                let agree = found
                    .iter()
                    .all(|t| t.misconception.is_some() && t.misconception == first.misconception);
                if agree {
                    let pointer = first
                        .misconception
                        .map(|m| format!(" See {}.", self.lesson_for(m)))
                        .unwrap_or_default();
                    return mark(
                        Verdict::Wrong,
                        first.misconception,
                        format!("{echo} Not right. {}{pointer}", first.explanation),
                    );
                }
                let list: Vec<&str> = found.iter().map(|t| t.explanation.as_str()).collect();
                return mark(
                    Verdict::Wrong,
                    None,
                    format!(
                        "{echo} Not right. It fits more than one mistake, so none is named: {}",
                        list.join(" Or: ")
                    ),
                );
            }
        }
        if fit.too_few {
            let need = e.basis.len();
            // x_p alone, where the transient belongs: the transient dropped.
            if let Family::Linear { g0, columns } = &family
                && columns.is_empty()
                && linear_fit(times, values, &[], g0, &[], tol).error <= tol
            {
                let m = Misconception::TransientDropped;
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
        if fit.error <= tol.max(CLOSE_TOLERANCE) {
            return mark(Verdict::Close, None, format!("{echo} {CLOSE_FUNCTION}"));
        }
        if let Family::Linear { g0, columns } = &family {
            let negated: Vec<f64> = g0.iter().map(|g| -g).collect();
            let flipped: Vec<Vec<f64>> = columns
                .iter()
                .map(|h| h.iter().map(|x| -x).collect())
                .collect();
            if linear_fit(times, values, &e.basis, &negated, &flipped, tol).error <= tol {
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
        }
        mark(Verdict::Wrong, None, format!("{echo} Not right."))
    }

    /// The ways the student's constants may be read, each as a family: real constants,
    /// then constants with real and imaginary parts (where the expression stays real),
    /// then complex constants in a complex expression.
    fn families(
        &self,
        f: &Function,
        e: &ExpressionAnswer,
        times: &[f64],
        values: &[f64],
        tol: f64,
    ) -> Result<Vec<Family>, ParseError> {
        let k = f.constants.len();
        let mut out = Vec::new();
        let modes: &[Constants] = if k == 0 {
            &[Constants::Real]
        } else {
            &[Constants::Real, Constants::Complex]
        };
        for &how in modes {
            let params = how.count(k);
            let sample = |c: &[f64]| real_samples(f, times, how, c);
            let zeros = vec![0.0; params];
            // Real at the trials (not only at 0, where A e^(λt) vanishes).
            let real =
                (0..2).all(|i| matches!(sample(&super::family::trial(i, params)), Ok(Some(_))));
            let Some(g0) = sample(&zeros)? else { continue };
            if !real && params > 0 {
                continue;
            }
            let mut columns = Vec::with_capacity(params);
            let mut all_real = true;
            for j in 0..params {
                let mut c = zeros.clone();
                c[j] = 1.0;
                match sample(&c)? {
                    Some(gj) => columns.push(gj.iter().zip(&g0).map(|(a, b)| a - b).collect()),
                    None => all_real = false,
                }
            }
            if all_real && is_linear(&sample, &g0, &columns)? {
                out.push(Family::Linear { g0, columns });
            } else if let Some(fit) = nonlinear_fit(times, values, &e.basis, &sample, params, tol)?
            {
                out.push(Family::Nonlinear(fit));
            }
        }
        // Complex constants in a complex expression, linear in them.
        if k > 0 {
            let at = |c: &[Complex64]| -> Result<Vec<Complex64>, ParseError> {
                times.iter().map(|&t| f.at_complex(t, c)).collect()
            };
            let zero = vec![Complex64::new(0.0, 0.0); k];
            let g0 = at(&zero)?;
            let mut columns = Vec::with_capacity(k);
            for j in 0..k {
                let mut c = zero.clone();
                c[j] = Complex64::new(1.0, 0.0);
                columns.push(
                    at(&c)?
                        .iter()
                        .zip(&g0)
                        .map(|(a, b)| a - b)
                        .collect::<Vec<_>>(),
                );
            }
            let trial: Vec<Complex64> = (0..k)
                .map(|j| Complex64::new(0.7 + 0.3 * j as f64, -1.1 + 0.4 * j as f64))
                .collect();
            let got = at(&trial)?;
            let scale = got
                .iter()
                .chain(&g0)
                .fold(0.0f64, |m, z| m.max(z.norm()))
                .max(1e-300);
            let linear = got.iter().enumerate().all(|(i, z)| {
                let want = g0[i]
                    + columns
                        .iter()
                        .zip(&trial)
                        .map(|(h, c)| h[i] * c)
                        .sum::<Complex64>();
                (z - want).norm() <= 1e-7 * scale
            });
            let complex = g0
                .iter()
                .chain(&got)
                .any(|z| z.im.abs() > 1e-9 * z.re.abs().max(1e-12));
            if linear && complex {
                out.push(Family::Complex(complex_fit(
                    times, values, &e.basis, &g0, &columns, tol,
                )));
            }
        }
        Ok(out)
    }

    /// Why a function of t with no real reading is refused: a complex x_p whose real part
    /// is the answer wants its Re(…), anything else is not a real function of t.
    fn unreal(&self, f: &Function, times: &[f64], values: &[f64], tol: f64) -> ParseError {
        let zeros = vec![Complex64::new(0.0, 0.0); f.constants.len()];
        let re: Option<Vec<f64>> = times
            .iter()
            .map(|&t| f.at_complex(t, &zeros).ok().map(|z| z.re))
            .collect();
        if let Some(re) = re {
            let diff: Vec<f64> = re.iter().zip(values).map(|(a, b)| a - b).collect();
            if f.constants.is_empty() && fit_error(times, values, &diff, &[]) <= tol {
                return ParseError::new(
                    "that is complex, and its real part is right: x_p is the real part, so write Re(…) around it",
                );
            }
        }
        ParseError::new(
            "your expression is not a real function of t (it has an i in it): take its real part, Re(…), or write it with cos and sin",
        )
    }
}
