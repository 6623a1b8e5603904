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
use super::reason::Judged;
use crate::format;
use crate::practice::answer::{
    self, Answer, Category, Form, ParseError, Reading, Reason, UnitKind, Value,
};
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
            let (reading, note) = match answer::read(input, Form::Function) {
                Ok(r) => (r, None),
                Err(err) => match answer::read_grouped(input, Form::Function) {
                    Some((r, grouped)) => (r, Some(grouped_note(&grouped, true))),
                    None => return Err(err),
                },
            };
            return match reading {
                Reading::Function(f) => self.check_function(e, &f).map(|m| with_note(m, note)),
                _ => Err(ParseError::new(format!(
                    "this question wants {}",
                    self.answer_form()
                ))),
            };
        }
        // A range, where the answer is one and it is typed as one: `0 ≤ b < 3600`.
        if let Some(key) = &self.range
            && let Some(given) = self.given_range(input)
        {
            return given.map(|g| self.check_range(key, &g));
        }
        let (reading, note, comma) = self.read_values(input)?;
        if let Reading::Reasoned(c, reason) = &reading {
            return self.check_reasoned(*c, reason);
        }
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
        let echo = match &note {
            Some(n) => format!("Read as {} ({n}).", shaped.echo),
            None => format!("Read as {}.", shaped.echo),
        };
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
        let close = error <= tol.max(CLOSE_TOLERANCE);
        // `2,646` read as 2646 is wrong where 2.646, a decimal comma, would be right:
        // the reading decides the mark, so ask rather than choose.
        if comma
            && !close
            && let Ok((Reading::Values(v), _, _)) = self.read_values(&input.replace(',', "."))
            && let [one] = v.as_slice()
            && self
                .error(&self.answer, &Given::Numbers(vec![one.value.re]))
                .is_some_and(|e| e <= tol.max(CLOSE_TOLERANCE))
        {
            return Err(ParseError::new(format!(
                "{} could be one number with a thousands separator or a decimal comma: use a point for decimals ({})",
                input.trim(),
                input.trim().replace(',', ".")
            )));
        }
        // The answer rounded to fewer figures than asked is a rounding, whatever else it
        // might also be: that reading comes first, and nothing is named.
        if self.is_coarse_rounding(&shaped) {
            return Ok(mark(Verdict::Close, None, format!("{echo} {CLOSE_NOTE}")));
        }
        let readings = self.readings(given);
        if let Some((named, why)) = one_reading(&readings) {
            let pointer = named
                .map(|m| format!(" See {}.", self.lesson_for(m)))
                .unwrap_or_default();
            // A rounded intermediate is a rounding: close when it is near enough.
            if named == Some(Misconception::RoundedIntermediate) && close {
                return Ok(mark(
                    Verdict::Close,
                    named,
                    format!("{echo} Close, but not right. {why}{pointer}"),
                ));
            }
            return Ok(mark(
                Verdict::Wrong,
                named,
                format!("{echo} Not right. {why}{pointer}"),
            ));
        }
        if readings.len() > 1 {
            let list: Vec<&str> = readings.iter().map(|(_, why)| why.as_str()).collect();
            return Ok(mark(
                Verdict::Wrong,
                None,
                format!(
                    "{echo} Not right. It fits more than one mistake, so none is named: {}",
                    list.join(" Or: ")
                ),
            ));
        }
        if close {
            // Never "give 3 significant figures" to an answer that has them.
            let note = if shaped.figures.iter().any(|f| f.is_some_and(|f| f < 3)) {
                "Close, but not right even to the figures you gave: check your working, and give 3 significant figures."
            } else {
                "Close, but not right: the difference is more than rounding to 3 significant figures; check your working, and carry more figures through the intermediate steps."
            };
            return Ok(mark(Verdict::Close, None, format!("{echo} {note}")));
        }
        if let (AnswerKind::Angle, Given::Numbers(x)) = (self.kind(), given)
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

    /// Reads typed values, with a thousands separator where one value is wanted and the
    /// text reads as one only that way (`3,600`, `3 600`); where a comma could be either,
    /// the note says how it was read.
    fn read_values(&self, input: &str) -> Result<(Reading, Option<String>, bool), ParseError> {
        let wanted = match self.kind() {
            AnswerKind::Real | AnswerKind::RealOrNone | AnswerKind::Angle | AnswerKind::Complex => {
                1
            }
            AnswerKind::Pair | AnswerKind::Roots => 2,
            AnswerKind::Case | AnswerKind::Function => 0,
        };
        let count = |r: &Reading| match r {
            Reading::Values(v) => v.len(),
            _ => 0,
        };
        let plain = answer::read(input, Form::Values);
        let grouped = answer::read_grouped(input, Form::Values);
        let comma = |groups: &[String]| groups.iter().any(|g| g.contains(','));
        match (plain, grouped) {
            (Ok(r), Some((g, groups))) if count(&r) != wanted && count(&g) == wanted => {
                let c = comma(&groups);
                Ok((g, Some(grouped_note(&groups, true)), c))
            }
            (Ok(r), Some((g, groups)))
                if count(&r) == wanted && count(&g) != wanted && comma(&groups) =>
            {
                Ok((r, Some(grouped_note(&groups, false)), false))
            }
            (Ok(r), _) => Ok((r, None, false)),
            (Err(_), Some((g, groups))) if count(&g) == wanted => {
                let c = comma(&groups);
                Ok((g, Some(grouped_note(&groups, true)), c))
            }
            (Err(e), _) => Err(e),
        }
    }

    /// Whether every value is either right or the right value rounded to the two
    /// figures it was typed with (`2.6` for 2.646).
    fn is_coarse_rounding(&self, shaped: &Shaped) -> bool {
        let (Answer::Numbers(e), Given::Numbers(x)) = (&self.answer, &shaped.given) else {
            return false;
        };
        if e.len() != x.len() || self.kind() == AnswerKind::Roots {
            return false;
        }
        let mut coarse = false;
        for ((&e, &x), f) in e.iter().zip(x).zip(&shaped.figures) {
            if (x - e).abs() <= self.tolerance * e.abs() {
                continue;
            }
            match f {
                // Two figures: one is no attempt at three, and `3` may be exact.
                Some(2) if x != 0.0 => {
                    let f = &2u8;
                    let place = 10f64.powi(x.abs().log10().floor() as i32 + 1 - i32::from(*f));
                    if (x - e).abs() > 0.5 * place * (1.0 + 1e-9) {
                        return false;
                    }
                    coarse = true;
                }
                _ => return false,
            }
        }
        coarse
    }

    /// Every known mistake `given` matches: the question's traps (a trap with no name of
    /// its own takes the generic one its answer shows), else the generic mistakes of its
    /// kind. Each reading is the misconception and the sentence that explains it.
    fn readings(&self, given: &Given) -> Vec<(Option<Misconception>, String)> {
        let tol = self.tolerance;
        let mut out: Vec<(Option<Misconception>, String)> = Vec::new();
        for trap in &self.traps {
            if self.error(&trap.answer, given).is_some_and(|e| e <= tol) {
                let named = trap
                    .misconception
                    .or_else(|| self.generic_misconception(given));
                let reading = (named, trap.explanation.clone());
                // The same mistake found twice (two roundings, say) is one reading.
                if !out
                    .iter()
                    .any(|(m, why)| *m == named && (m.is_some() || *why == reading.1))
                {
                    out.push(reading);
                }
            }
        }
        if out.is_empty()
            && let Some(m) = self.generic_misconception(given)
        {
            out.push((Some(m), m.explanation().to_string()));
        }
        out
    }

    /// A verdict with its reason: the verdict marked as a word, the reason judged against
    /// the wing, and a reason that is false, or rules the verdict out, named.
    fn check_reasoned(&self, c: Category, reason: &Reason) -> Result<Mark, ParseError> {
        let reading = Reading::Word(c);
        let shaped = self.shape(&reading)?;
        let given = &shaped.given;
        let right = self.error(&self.answer, given) == Some(0.0);
        let echo = format!("Read as {}, since {}.", shaped.echo, reason.text);
        let read_as = format!("{}, since {}", shaped.read_as, reason.text);
        let mark = |verdict: Verdict, misconception: Option<Misconception>, feedback: String| {
            Ok(Mark {
                verdict,
                correct: verdict == Verdict::Right,
                misconception,
                read_as: read_as.clone(),
                feedback,
            })
        };
        let judged = self.judge_reason(c, reason);
        let answer = self.answer_shown();
        if right {
            return match judged {
                Judged::Holds { shown } => mark(
                    Verdict::Right,
                    None,
                    if shown.is_empty() {
                        format!("{echo} Right: {answer}, and the reason holds.")
                    } else {
                        format!("{echo} Right: {answer}, and the reason holds ({shown}).")
                    },
                ),
                Judged::Irrelevant => mark(
                    Verdict::Right,
                    None,
                    format!(
                        "{echo} Right: {answer}. Your reason is true but does not decide it: compare b² with 4mk (p with ω0)."
                    ),
                ),
                Judged::Unread(text) => mark(
                    Verdict::Right,
                    None,
                    format!(
                        "{echo} Right: {answer}. Your reason (\"{text}\") was not read, so it is not marked: write it as b² < 4mk, or in words such as complex roots."
                    ),
                ),
                Judged::False { detail, .. } => mark(
                    Verdict::Wrong,
                    None,
                    format!(
                        "{echo} Not right: {answer} is right, but the reason is not: {detail}."
                    ),
                ),
                Judged::RulesOut { claim, means } => mark(
                    Verdict::Wrong,
                    None,
                    format!(
                        "{echo} Not right: {answer} is right, but your reason ({claim}) would make it {means}."
                    ),
                ),
            };
        }
        // A wrong verdict: its own mistake first, then what the reason says about it.
        let readings = self.readings(given);
        let (named, why) = match one_reading(&readings) {
            Some((m, why)) => (m, format!(" {why}")),
            None => (None, String::new()),
        };
        let about_reason = match judged {
            Judged::False { detail, .. } => format!(" The reason is false too: {detail}."),
            Judged::RulesOut { claim, means } => format!(
                " Your reason ({claim}) is right, and it makes it {means}, not {}.",
                shaped.echo
            ),
            Judged::Holds { .. } | Judged::Irrelevant | Judged::Unread(_) => String::new(),
        };
        let pointer = named
            .map(|m| format!(" See {}.", self.lesson_for(m)))
            .unwrap_or_default();
        mark(
            Verdict::Wrong,
            named,
            format!("{echo} Not right.{why}{about_reason}{pointer}"),
        )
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
    /// A candidate within 2% of the answer is skipped: there it could be a rounding.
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
        // Found from the answer alone, a candidate is a reading only where it lies clear
        // of the answer (near 1, a square is the answer within rounding).
        let margin = tol.max(CLOSE_TOLERANCE);
        candidates.into_iter().find_map(|(m, cand)| {
            let differs = cand
                .iter()
                .zip(e)
                .any(|(c, e)| (c - e).abs() > margin * e.abs().max(1e-300));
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
            Reading::Word(c) | Reading::Reasoned(c, _) => {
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
                    figures: Vec::new(),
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
            figures: values.iter().map(|v| v.figures).collect(),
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
                && self.kind() != AnswerKind::Roots =>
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
                // On the scale of the question's own constants (or a trial's coefficients), so that a trap of zeros
                // (x(0) = x'(0) = 0 fitted to x_c alone) is not near every small answer.
                let floor = if matches!(self.topic, Topic::Constants | Topic::TrialCoefficients) {
                    let own = match &self.answer {
                        Answer::Numbers(a) if a.len() == e.len() => a,
                        _ => e,
                    };
                    0.1 * own.iter().chain(e).fold(0.0f64, |m, v| m.max(v.abs()))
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
    /// Each value's significant figures as typed (None for an expression).
    figures: Vec<Option<u8>>,
}

/// The one reading of a wrong answer, where its readings agree on it: the misconception
/// and why. None when there is none, or more than one (then nothing is named: a
/// mistake is named only when the answer shows it and no other).
fn one_reading(
    readings: &[(Option<Misconception>, String)],
) -> Option<(Option<Misconception>, String)> {
    let (first, rest) = readings.split_first()?;
    rest.iter()
        .all(|(m, _)| m.is_some() && *m == first.0)
        .then(|| first.clone())
}

/// How numbers with a thousands separator were read: as one number each (`taken`), or
/// (a comma that could be either) as the separator between two values.
fn grouped_note(grouped: &[String], taken: bool) -> String {
    let list = grouped.join(", ");
    let one: String = grouped
        .first()
        .map(|g| {
            g.chars()
                .filter(|c| c.is_ascii_digit() || *c == '.')
                .collect()
        })
        .unwrap_or_default();
    if taken {
        format!("{list} read as one number, {one}: the separator between groups of three digits")
    } else {
        format!("{list} read as two values, the comma between them; for one number write {one}")
    }
}

/// A mark with a note on how its numbers were read, after the echo's first sentence.
fn with_note(mut m: Mark, note: Option<String>) -> Mark {
    if let Some(n) = note
        && let Some(i) = m.feedback.find(". ")
    {
        m.feedback.insert_str(i, &format!(" ({n})"));
    }
    m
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
