//! Marking an answer: read it in the question's shape, measure its error, and name the
//! misconception a wrong answer shows.
//!
//! A mark ([`Mark`]) has a verdict (right within the tolerance, close within 2%, wrong),
//! the answer as read, the misconception it shows if any, and feedback that starts with
//! the echo (`Read as 35.4 cm = 0.354 m.`). Misconceptions come from the question's
//! traps ([`Trap::misconception`], for the mistakes only the question knows: ω0 for ω_r,
//! b/m for p, F0 for F0/m …) and from [`Question::generic_misconception`] (sign, 2π,
//! degrees, squares, swapped constants, phase lead, the arctan quadrant).

use super::mark::{CLOSE_NOTE, Mark, Verdict};
use crate::format;
use crate::practice::answer::{self, Answer, Category, Form, ParseError, Reading, UnitKind, Value};
use crate::practice::question::{
    AnswerKind, CLOSE_TOLERANCE, Misconception, Question, TOLERANCE, Topic,
};
use num_complex::Complex64;
use std::f64::consts::PI;

impl Question {
    /// Reads and marks `input`. Input that cannot be read, or that has the wrong form for
    /// this question (a word where a number is wanted, one value where two are, a unit of
    /// the wrong kind, a phase over π that is not the answer in degrees), is an `Err`
    /// naming the expected form; it should not count as an attempt.
    ///
    /// The verdict: [`Verdict::Right`] within the tolerance, [`Verdict::Close`] within
    /// [`CLOSE_TOLERANCE`], else [`Verdict::Wrong`], where the error is measured as:
    /// one number |x − e|/|e| (|x − e| when e = 0); each root |r − e|/|e| as complex
    /// numbers, in either order (a double root may be typed once); constants each
    /// |x − e|/max(|e|, a tenth of the larger constant), so a constant that is exactly 0
    /// is judged on the scale of its partner; A and ω of the steady state each relative.
    /// The answer worked from the prompt's rounded numbers ([`Question::printed_working`])
    /// is judged the same way, and the nearer of the two counts. Functions of t: see
    /// [`Question::check_function`].
    ///
    /// A wrong answer is matched against the question's traps first, then against the
    /// mistakes any answer of its kind can show (see [`Question::generic_misconception`]);
    /// the first match names the misconception.
    pub fn check(&self, input: &str) -> Result<Mark, ParseError> {
        if let Answer::Expression(e) = &self.answer {
            return match answer::read(input, Form::Function)? {
                Reading::Function(f) => self.check_function(e, &f),
                _ => Err(ParseError::new(format!(
                    "this question wants {}",
                    self.answer_form()
                ))),
            };
        }
        let reading = answer::read(input, Form::Values)?;
        let shaped = self.shape(&reading)?;
        let given = &shaped.given;
        let tol = self.tolerance;
        let exact = self.error(&self.answer, given).unwrap_or(f64::INFINITY);
        // Working exactly from the numbers the prompt prints is right too.
        let printed = self
            .printed_working()
            .and_then(|p| self.error(&p, given))
            .unwrap_or(f64::INFINITY);
        let error = exact.min(printed);
        let echo = format!("Read as {}.", shaped.echo);
        let mark =
            |verdict: Verdict, misconception: Option<Misconception>, feedback: String| Mark {
                verdict,
                correct: verdict == Verdict::Right,
                misconception,
                read_as: shaped.read_as.clone(),
                feedback,
            };
        if error <= tol {
            return Ok(mark(
                Verdict::Right,
                None,
                format!("{echo} Right: {}.", self.answer_shown()),
            ));
        }
        if let Some(trap) = self
            .traps
            .iter()
            .find(|t| self.error(&t.answer, given).is_some_and(|e| e <= tol))
        {
            let named = trap
                .misconception
                .or_else(|| self.generic_misconception(given));
            let pointer = named
                .map(|m| format!(" See {}.", self.lesson_for(m)))
                .unwrap_or_default();
            return Ok(mark(
                Verdict::Wrong,
                named,
                format!("{echo} Not right. {}{pointer}", trap.explanation),
            ));
        }
        if error <= tol.max(CLOSE_TOLERANCE) {
            return Ok(mark(Verdict::Close, None, format!("{echo} {CLOSE_NOTE}")));
        }
        if let Some(m) = self.generic_misconception(given) {
            return Ok(mark(
                Verdict::Wrong,
                Some(m),
                format!(
                    "{echo} Not right. {} See {}.",
                    m.explanation(),
                    self.lesson_for(m)
                ),
            ));
        }
        if let (AnswerKind::Angle, Given::Numbers(x)) = (self.topic.kind(), given)
            && !shaped.units_typed
            && x.first().is_some_and(|&x| x > PI * (1.0 + TOLERANCE))
        {
            let x = format::num(x[0]);
            return Err(ParseError::new(format!(
                "a phase lag lies between 0 and π ≈ 3.142 rad, and {x} rad is more; \
                 for degrees write e.g. {x}deg"
            )));
        }
        Ok(mark(Verdict::Wrong, None, format!("{echo} Not right.")))
    }

    /// Mistakes any answer of this kind can show, found from the expected answer alone
    /// (the question's traps name the rest), tried in this order:
    ///
    /// - angles: `degrees_radians` (the answer's degrees typed as radians, or its radians
    ///   marked deg), `arctan_quadrant` (φ − π, what arctan(2pω/(ω0² − ω²)) gives past
    ///   ω0 without the +π, or π − φ, the arctan of the ratio's size), `phase_lead` (−φ);
    /// - one number: `hertz` (e/2π or 2π·e, for a frequency), `squared` (e² or √e),
    ///   `sign` (−e);
    /// - two numbers of one kind (constants): `swapped_constants` (e2, e1), then `sign`
    ///   (either or both negated); roots: `sign` (the real parts negated).
    ///
    /// A candidate that is itself within the tolerance of the answer is skipped.
    pub fn generic_misconception(&self, given: &Given) -> Option<Misconception> {
        let Answer::Numbers(e) = &self.answer else {
            return None;
        };
        use Misconception as M;
        let mut candidates: Vec<(Misconception, Vec<f64>)> = Vec::new();
        match (self.kind(), e.as_slice()) {
            (AnswerKind::Complex, &[re, im]) => {
                candidates.push((M::Sign, vec![-re, -im]));
                candidates.push((M::Sign, vec![re, -im]));
            }
            (AnswerKind::Angle, &[phi]) => {
                candidates.push((M::DegreesRadians, vec![phi.to_degrees()]));
                candidates.push((M::DegreesRadians, vec![phi.to_radians()]));
                candidates.push((M::ArctanQuadrant, vec![phi - PI]));
                candidates.push((M::ArctanQuadrant, vec![PI - phi]));
                candidates.push((M::PhaseLead, vec![-phi]));
            }
            (AnswerKind::Real | AnswerKind::RealOrNone, &[x]) => {
                if matches!(
                    self.unit_of(0),
                    UnitKind::AngularFrequency | UnitKind::Frequency
                ) {
                    candidates.push((M::Hertz, vec![x / (2.0 * PI)]));
                    candidates.push((M::Hertz, vec![x * 2.0 * PI]));
                }
                candidates.push((M::Squared, vec![x * x]));
                if x > 0.0 {
                    candidates.push((M::Squared, vec![x.sqrt()]));
                }
                candidates.push((M::Sign, vec![-x]));
            }
            (AnswerKind::Pair, &[a, b]) => {
                if self.unit_of(0) == self.unit_of(1) {
                    candidates.push((M::SwappedConstants, vec![b, a]));
                }
                candidates.push((M::Sign, vec![-a, b]));
                candidates.push((M::Sign, vec![a, -b]));
                candidates.push((M::Sign, vec![-a, -b]));
            }
            (AnswerKind::Roots, &[a, b, c, d]) => {
                candidates.push((M::Sign, vec![-a, b, -c, d]));
            }
            _ => {}
        }
        let tol = self.tolerance;
        candidates.into_iter().find_map(|(m, cand)| {
            let differs = cand
                .iter()
                .zip(e)
                .any(|(c, e)| (c - e).abs() > tol * e.abs().max(1e-300));
            let candidate = Answer::Numbers(cand);
            (differs && self.error(&candidate, given).is_some_and(|r| r <= tol)).then_some(m)
        })
    }

    /// Reads `input` in this question's shape (numbers, roots, a complex number or a
    /// word), as [`Question::check`] reads it before marking; not for functions of t.
    pub fn read_given(&self, input: &str) -> Result<Given, ParseError> {
        let reading = answer::read(input, Form::Values)?;
        self.shape(&reading).map(|s| s.given)
    }

    /// Puts a reading in this question's shape, or says what shape was expected.
    fn shape(&self, reading: &Reading) -> Result<Shaped, ParseError> {
        let kind = self.kind();
        let form = || ParseError {
            message: format!("this question wants {}", self.topic.answer_form()),
        };
        let values = match reading {
            Reading::Word(c) => {
                let given = match (kind, c) {
                    (AnswerKind::Case, c) if c.is_case() => Given::Word(*c),
                    (AnswerKind::RealOrNone, Category::None) => Given::Word(Category::None),
                    _ => return Err(form()),
                };
                return Ok(Shaped {
                    given,
                    read_as: c.label().to_string(),
                    echo: c.label().to_string(),
                    units_typed: false,
                });
            }
            Reading::Function(_) => return Err(form()),
            // A damping case is a word: numbers (with or without a unit) get its form.
            Reading::Values(_) if kind == AnswerKind::Case => return Err(form()),
            Reading::Values(v) => v,
        };
        for (i, v) in values.iter().enumerate() {
            let want = self.unit_of(i);
            if let Some(u) = v.unit
                && !want.accepts(u.dimension)
            {
                return Err(ParseError::new(want.refusal(&u)));
            }
        }
        let units_typed = values.iter().any(|v| v.unit.is_some());
        let read_as = values
            .iter()
            .enumerate()
            .map(|(i, v)| self.echo_value(i, v, false))
            .collect::<Vec<_>>()
            .join(", ");
        let echo = values
            .iter()
            .enumerate()
            .map(|(i, v)| self.echo_value(i, v, true))
            .collect::<Vec<_>>()
            .join(", ");
        let real_only = |v: &[Value]| -> Result<Vec<f64>, ParseError> {
            v.iter()
                .map(|v| {
                    let z = v.value;
                    if z.im.abs() <= 1e-12 * z.re.abs().max(1e-300) || z.im == 0.0 {
                        Ok(z.re)
                    } else {
                        Err(ParseError {
                            message: format!(
                                "this answer is a real number (no i): {}",
                                self.topic.answer_form()
                            ),
                        })
                    }
                })
                .collect()
        };
        let given = match kind {
            AnswerKind::Case | AnswerKind::Function => return Err(form()),
            AnswerKind::Real | AnswerKind::RealOrNone | AnswerKind::Angle => {
                if values.len() != 1 {
                    return Err(ParseError {
                        message: format!(
                            "this question wants one value, not {} (use a point for decimals): {}",
                            values.len(),
                            self.topic.answer_form()
                        ),
                    });
                }
                Given::Numbers(real_only(values)?)
            }
            AnswerKind::Pair => {
                if values.len() != 2 {
                    return Err(ParseError {
                        message: format!(
                            "this question wants two values separated by a comma or a space: {}",
                            self.topic.answer_form()
                        ),
                    });
                }
                Given::Numbers(real_only(values)?)
            }
            AnswerKind::Complex => match values.as_slice() {
                [z] => Given::Complex(z.value),
                _ => {
                    return Err(ParseError::new(format!(
                        "this answer is one complex number, not {}: {}",
                        values.len(),
                        self.answer_form()
                    )));
                }
            },
            AnswerKind::Roots => match values.as_slice() {
                [a, b] => Given::Roots([a.value, b.value]),
                // A repeated root may be typed once.
                [a] if self.repeated_root() => Given::Roots([a.value, a.value]),
                _ => {
                    return Err(ParseError {
                        message: format!(
                            "this question wants both roots: {}",
                            self.topic.answer_form()
                        ),
                    });
                }
            },
        };
        Ok(Shaped {
            given,
            read_as,
            echo,
            units_typed,
        })
    }

    /// One value as read, in the unit it was typed in (`35.4 cm = 0.354 m`, `69.4°`);
    /// with `assumed`, a bare number is shown in the unit it is read in (`3 s⁻¹`).
    fn echo_value(&self, i: usize, v: &Value, assumed: bool) -> String {
        let want = self.unit_of(i);
        let number = |z: Complex64| {
            if z.im == 0.0 {
                format::sig(z.re, 6)
            } else {
                format::complex(z, 6)
            }
        };
        match v.unit {
            Some(u) if u.shown == "°" => format!("{}°", number(v.typed)),
            Some(u) if u.factor != 1.0 && u.dimension != answer::Dimension::Angle => format!(
                "{} {} = {} {}",
                number(v.typed),
                u.shown,
                number(v.value),
                want.default_unit()
            ),
            Some(u) => format!("{} {}", number(v.typed), u.shown),
            None if want == UnitKind::Angle => format!("{} rad", number(v.value)),
            None if assumed
                && !want.default_unit().is_empty()
                && self.topic.kind() != AnswerKind::Roots =>
            {
                format!("{} {}", number(v.value), want.default_unit())
            }
            None => number(v.value),
        }
    }

    /// The relative error of `given` against `expected`, as [`Question::check`] measures
    /// it; `None` when they cannot be compared (a word against numbers).
    fn error(&self, expected: &Answer, given: &Given) -> Option<f64> {
        let rel = |x: f64, e: f64, floor: f64| {
            let scale = e.abs().max(floor);
            if scale > 0.0 {
                (x - e).abs() / scale
            } else {
                (x - e).abs()
            }
        };
        match (expected, given) {
            (Answer::Category(c), Given::Word(w)) => Some(if c == w { 0.0 } else { f64::INFINITY }),
            (Answer::Numbers(e), Given::Roots([a, b])) if e.len() == 4 => {
                let (r1, r2) = (Complex64::new(e[0], e[1]), Complex64::new(e[2], e[3]));
                let far = |z: Complex64, r: Complex64| {
                    let scale = r.norm();
                    if scale > 0.0 {
                        (z - r).norm() / scale
                    } else {
                        (z - r).norm()
                    }
                };
                let straight = far(*a, r1).max(far(*b, r2));
                let crossed = far(*a, r2).max(far(*b, r1));
                Some(straight.min(crossed))
            }
            (Answer::Numbers(e), Given::Complex(z)) if e.len() == 2 => {
                let want = Complex64::new(e[0], e[1]);
                let scale = want.norm();
                Some(if scale > 0.0 {
                    (z - want).norm() / scale
                } else {
                    (z - want).norm()
                })
            }
            (Answer::Numbers(e), Given::Numbers(x)) if e.len() == x.len() => {
                let floor = if self.topic == Topic::Constants {
                    0.1 * e.iter().fold(0.0f64, |m, v| m.max(v.abs()))
                } else {
                    0.0
                };
                Some(
                    e.iter()
                        .zip(x)
                        .map(|(&e, &x)| rel(x, e, floor))
                        .fold(0.0, f64::max),
                )
            }
            _ => None,
        }
    }
}

/// A reading in a question's shape, with how it is echoed back.
struct Shaped {
    given: Given,
    /// As read, in the units typed (`--mark --json`'s `parsed`).
    read_as: String,
    /// As read, a bare number with the unit it is read in (the feedback's first sentence).
    echo: String,
    units_typed: bool,
}

/// Typed input in a question's shape.
#[derive(Debug, Clone, PartialEq)]
pub enum Given {
    Numbers(Vec<f64>),
    Roots([Complex64; 2]),
    /// One complex number (an answer of [`AnswerKind::Complex`]).
    Complex(Complex64),
    Word(Category),
}
