//! Marking a question in parts by its mark scheme, with follow-through.
//!
//! Each part is read as its own question reads it, then its scheme is applied mark by
//! mark (see [`Rule`] for what earns each mark of each kind of part). Follow-through is
//! done as Numbas's adaptive marking and STACK's answer tests do it: a part is marked
//! first against the key; where that does not give every mark, it is marked again with
//! the student's own earlier answers put in place of the key's values (their CF and PI
//! as the general solution's family, their general solution as the family an
//! initial-value answer must lie in, their x_p's amplitude for large t, their ω_r in
//! A(ω), …), checked by properties (membership of a family by least squares, the initial
//! conditions, the count of free constants), not by comparing forms. A mark earned only
//! the second way is given as ft (`A1ft`), and the part says which earlier parts it
//! followed through from. An earlier part that is blank or cannot be read is replaced by
//! the key's value. A and dM marks are never given without the M mark they need.

use super::check::Given;
use super::family::fit_error;
use super::features::{
    self, Family, RootKind, auxiliary_roots, coefficients, family, independent, root_kind,
    same_roots, slope,
};
use super::mark::{FUNCTION_TOLERANCE_FACTOR, Mark, Verdict};
use super::reason::Judged;
use crate::format;
use crate::practice::answer::{
    self, Answer, Category, ExpressionAnswer, Form, Function, ParseError, Reading,
};
use crate::practice::question::{CLOSE_TOLERANCE, Misconception, Question, TOLERANCE};
use crate::practice::structured::{Formula, Part, Rule, Source, StructuredQuestion};
use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::PI;

/// How a part came out as a whole.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PartVerdict {
    /// Every mark.
    Right,
    /// Off the key by a rounding slip (within 2%): the method marks, not the accuracy.
    Close,
    /// Some marks.
    Partial,
    /// No marks.
    Wrong,
    /// Could not be read as an answer of the part's form.
    Unreadable,
    /// Not answered.
    Skipped,
}

impl PartVerdict {
    /// `right`, `close`, `partial`, `wrong`, `unreadable` or `skipped`.
    pub fn id(self) -> &'static str {
        match self {
            PartVerdict::Right => "right",
            PartVerdict::Close => "close",
            PartVerdict::Partial => "partial",
            PartVerdict::Wrong => "wrong",
            PartVerdict::Unreadable => "unreadable",
            PartVerdict::Skipped => "skipped",
        }
    }
}

impl Serialize for PartVerdict {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.id())
    }
}

/// One mark of a part's scheme as the marking gave or withheld it.
#[derive(Debug, Clone, PartialEq)]
pub struct Awarded {
    /// As the mark sheet writes it: `M1`, `A0`, `A1ft`, `dM1`.
    pub code: String,
    pub earned: bool,
    /// Earned on the student's own earlier answer.
    pub ft: bool,
    /// What earns it (the scheme's words).
    pub earned_by: String,
}

/// One part's mark.
#[derive(Debug, Clone, PartialEq)]
pub struct PartMark {
    pub label: char,
    /// What was typed (trimmed), or None when the part was not answered.
    pub given: Option<String>,
    pub verdict: PartVerdict,
    pub awarded: u32,
    pub marks: u32,
    /// Every mark of the scheme, given or withheld, in the scheme's order.
    pub codes: Vec<Awarded>,
    /// Whether any mark was earned on the student's own earlier answers.
    pub ft: bool,
    /// The earlier parts (their labels) it followed through from.
    pub ft_from: Vec<char>,
    pub misconception: Option<Misconception>,
    /// For the student: the answer as read, each mark withheld and why, the
    /// follow-through, the misconception and its lesson.
    pub feedback: String,
}

impl PartMark {
    /// The codes alone: `["M1", "A0", "A1ft"]`.
    pub fn code_list(&self) -> Vec<String> {
        self.codes.iter().map(|c| c.code.clone()).collect()
    }

    /// The codes in a line: `M1 A0 A1ft`.
    pub fn codes_line(&self) -> String {
        self.code_list().join(" ")
    }
}

/// A question in parts, marked.
#[derive(Debug, Clone, PartialEq)]
pub struct StructuredMark {
    pub parts: Vec<PartMark>,
    pub awarded: u32,
    pub marks: u32,
}

impl StructuredMark {
    /// The share of the marks gained, 0 to 1.
    pub fn fraction(&self) -> f64 {
        if self.marks == 0 {
            0.0
        } else {
            f64::from(self.awarded) / f64::from(self.marks)
        }
    }
}

/// The tolerance a function of t is judged to (as a single question judges one).
fn function_tol() -> f64 {
    TOLERANCE * FUNCTION_TOLERANCE_FACTOR
}

/// Whether `x` is within the tolerance of `e`, relative to `scale` (at least |e|).
fn near(x: f64, e: f64, scale: f64, tol: f64) -> bool {
    let s = e.abs().max(scale.abs());
    if s > 0.0 {
        (x - e).abs() <= tol * s
    } else {
        x == e
    }
}

fn read_function(input: &str) -> Result<Function, ParseError> {
    match answer::read(input, Form::Function)? {
        Reading::Function(f) => Ok(f),
        _ => Err(ParseError::new(
            "this part wants a function of t, such as 0.354cos(2.65t - 1.21)",
        )),
    }
}

/// The samples a part's key is judged on.
fn key_times(q: &Question) -> Option<&[f64]> {
    match &q.answer {
        Answer::Expression(e) => Some(&e.times),
        _ => None,
    }
}

/// `reason, case` split into its number and its word, in either order.
fn reason_and_case(input: &str) -> Result<(Option<f64>, Category), ParseError> {
    let pieces: Vec<&str> = input
        .split([',', ';'])
        .map(str::trim)
        .filter(|p| !p.is_empty())
        .collect();
    let word = |p: &str| match answer::read(p, Form::Values) {
        Ok(Reading::Word(c)) if c.is_case() => Some(c),
        _ => None,
    };
    let number = |p: &str| match answer::read(p, Form::Values) {
        Ok(Reading::Values(v)) if v.len() == 1 && v[0].value.im == 0.0 => Some(v[0].value.re),
        _ => None,
    };
    let form = || {
        ParseError::new(
            "this part wants a reason and the case: the value of b² − 4mk (or p² − ω0², or ζ), a comma, then the case, e.g. -1.2e6, underdamped",
        )
    };
    match pieces.as_slice() {
        [one] => word(one).map(|c| (None, c)).ok_or_else(form),
        [x, y] => match (number(x), word(y), word(x), number(y)) {
            (Some(n), Some(c), _, _) | (_, _, Some(c), Some(n)) => Ok((Some(n), c)),
            _ => Err(form()),
        },
        _ => Err(form()),
    }
}

impl StructuredQuestion {
    /// Reads `input` as an answer to part `i`, as the marking reads it: `Err` (with the
    /// form expected) for input that cannot be read, which is not counted.
    pub fn read_part(&self, i: usize, input: &str) -> Result<(), ParseError> {
        let Some(part) = self.parts.get(i) else {
            return Err(ParseError::new("this question has no such part"));
        };
        match part.rule {
            Rule::CaseWithReason { .. } => match part.question.check(input) {
                Ok(_) => Ok(()),
                Err(e) => reason_and_case(input).map(|_| ()).map_err(|_| e),
            },
            _ => part.question.check(input).map(|_| ()),
        }
    }

    /// Whether `input` can be read at all as an answer to part `i` (as an exam round
    /// takes answers: no feedback on its form or units until the round is marked).
    pub fn readable(&self, i: usize, input: &str) -> bool {
        let Some(part) = self.parts.get(i) else {
            return false;
        };
        if part.question.given_range(input).is_some_and(|r| r.is_ok()) {
            return true;
        }
        match (&part.rule, &part.question.answer) {
            (Rule::CaseWithReason { .. }, _) => {
                answer::read(input, Form::Values).is_ok() || reason_and_case(input).is_ok()
            }
            (_, Answer::Expression(_)) => answer::read(input, Form::Function).is_ok(),
            _ => answer::read(input, Form::Values).is_ok(),
        }
    }

    /// Marks every part: `answers[i]` answers part i (None or blank: not answered).
    pub fn mark(&self, answers: &[Option<&str>]) -> StructuredMark {
        let ctx = Context {
            q: self,
            answers: (0..self.parts.len())
                .map(|i| {
                    answers
                        .get(i)
                        .copied()
                        .flatten()
                        .map(str::trim)
                        .filter(|s| !s.is_empty())
                })
                .collect(),
        };
        let parts: Vec<PartMark> = (0..self.parts.len()).map(|i| ctx.part(i)).collect();
        StructuredMark {
            awarded: parts.iter().map(|p| p.awarded).sum(),
            marks: self.marks(),
            parts,
        }
    }
}

/// The marks of one part before the codes are written: each earned, each on ft.
struct Outcome {
    earned: Vec<bool>,
    on_ft: Vec<bool>,
    /// Earlier parts whose own answers were used.
    from: Vec<usize>,
    misconception: Option<Misconception>,
    /// The answer as read, for the feedback's first sentence.
    read_as: String,
    /// A note on what was found (their roots, their x(0) …).
    notes: Vec<String>,
    /// Whether the key check called it close.
    close: bool,
    /// A word the mark sheet gives whatever the marks (how a range's boundary is
    /// written).
    remark: Option<String>,
    /// What the key check said about the mistake it named (the trap's own words and
    /// its lesson), where it named one.
    explained: Option<(Misconception, String)>,
}

impl Outcome {
    fn new(n: usize, read_as: String) -> Outcome {
        Outcome {
            earned: vec![false; n],
            on_ft: vec![false; n],
            from: Vec::new(),
            misconception: None,
            read_as,
            notes: Vec::new(),
            close: false,
            remark: None,
            explained: None,
        }
    }

    fn all(n: usize, read_as: String) -> Outcome {
        let mut o = Outcome::new(n, read_as);
        o.earned = vec![true; n];
        o
    }

    /// Gives mark `i`, on the student's earlier answers from parts `from` when `ft`.
    fn give(&mut self, i: usize, ft: bool, from: &[usize]) {
        if let Some(e) = self.earned.get_mut(i)
            && !*e
        {
            *e = true;
            self.on_ft[i] = ft;
            if ft {
                for &j in from {
                    if !self.from.contains(&j) {
                        self.from.push(j);
                    }
                }
            }
        }
    }

    fn name(&mut self, m: Option<Misconception>) {
        if self.misconception.is_none() {
            self.misconception = m;
        }
    }
}

/// The student's answers to a structured question, read as later parts need them.
struct Context<'a> {
    q: &'a StructuredQuestion,
    answers: Vec<Option<&'a str>>,
}

/// A value of the student's (or the key's, where theirs cannot be read), and whether it
/// is theirs and differs from the key's.
#[derive(Debug, Clone)]
struct Their<T> {
    value: T,
    /// The part it came from, where it is the student's own and not the key's.
    from: Option<usize>,
}

impl<'a> Context<'a> {
    fn part_q(&self, i: usize) -> Option<&'a Part> {
        self.q.parts.get(i)
    }

    /// Part `j`'s answer, where it was given and is marked wrong (or not right) against
    /// the key: the answers a later part follows through from.
    fn wrong_input(&self, j: usize) -> Option<&'a str> {
        let input = self.answers.get(j).copied().flatten()?;
        let part = self.part_q(j)?;
        let right = match part.rule {
            Rule::CaseWithReason { .. } => false,
            _ => part.question.check(input).is_ok_and(|m| m.correct),
        };
        (!right).then_some(input)
    }

    /// Their function of t from part `j` (its family on `times`), or the key's.
    fn function(&self, j: usize, times: &[f64]) -> Option<Their<Family>> {
        let part = self.part_q(j)?;
        if let Some(input) = self.wrong_input(j)
            && let Ok(f) = read_function(input)
            && part.question.check(input).is_ok()
            && let Ok(fam) = family(&f, times)
        {
            return Some(Their {
                value: fam,
                from: Some(j),
            });
        }
        key_family(&part.question, times).map(|value| Their { value, from: None })
    }

    /// Their numbers from part `j` (as the part reads them), or the key's.
    fn numbers(&self, j: usize) -> Option<Their<Vec<f64>>> {
        let part = self.part_q(j)?;
        let key = match &part.question.answer {
            Answer::Numbers(v) => v.clone(),
            _ => return None,
        };
        if let Some(input) = self.wrong_input(j) {
            match part.question.read_given(input) {
                Ok(Given::Numbers(v)) if v.len() == key.len() => {
                    return Some(Their {
                        value: v,
                        from: Some(j),
                    });
                }
                Ok(Given::Complex(z)) if key.len() == 2 => {
                    return Some(Their {
                        value: vec![z.re, z.im],
                        from: Some(j),
                    });
                }
                _ => {}
            }
        }
        Some(Their {
            value: key,
            from: None,
        })
    }

    /// Their particular integral on `times`, from `source`.
    fn particular(&self, source: Source, times: &[f64]) -> Option<Their<Vec<f64>>> {
        let omega = self.q.params.omega;
        match source {
            Source::Function(j) => self.function(j, times).map(|t| Their {
                value: t.value.values,
                from: t.from,
            }),
            Source::Constant(j) => self.numbers(j).map(|t| Their {
                value: vec![t.value.first().copied().unwrap_or(0.0); times.len()],
                from: t.from,
            }),
            Source::Coefficients(j) => self.numbers(j).map(|t| {
                let (c, d) = (t.value[0], t.value.get(1).copied().unwrap_or(0.0));
                Their {
                    value: times
                        .iter()
                        .map(|&s| c * (omega * s).cos() + d * (omega * s).sin())
                        .collect(),
                    from: t.from,
                }
            }),
        }
    }

    /// The amplitude of their x_p at the drive frequency, from `source`.
    fn particular_amplitude(&self, source: Source) -> Option<Their<f64>> {
        let omega = self.q.params.omega;
        match source {
            Source::Coefficients(j) => self.numbers(j).map(|t| Their {
                value: t.value[0].hypot(t.value.get(1).copied().unwrap_or(0.0)),
                from: t.from,
            }),
            Source::Function(j) => {
                let part = self.part_q(j)?;
                let times = key_times(&part.question)?;
                let t = self.function(j, times)?;
                let (c, residual) = coefficients(&t.value.values, &trig_basis(times, omega))?;
                (residual <= function_tol()).then(|| Their {
                    value: c[0].hypot(c[1]),
                    from: t.from,
                })
            }
            Source::Constant(_) => None,
        }
    }

    /// Marks part `i`.
    fn part(&self, i: usize) -> PartMark {
        let Some(part) = self.part_q(i) else {
            return PartMark {
                label: '?',
                given: None,
                verdict: PartVerdict::Skipped,
                awarded: 0,
                marks: 0,
                codes: Vec::new(),
                ft: false,
                ft_from: Vec::new(),
                misconception: None,
                feedback: String::new(),
            };
        };
        let n = part.scheme.len();
        let Some(input) = self.answers.get(i).copied().flatten() else {
            return written(part, None, Outcome::new(n, String::new()), None);
        };
        match self.apply(part, input) {
            Ok(outcome) => written(part, Some(input), outcome, None),
            Err(e) => written(
                part,
                Some(input),
                Outcome::new(n, String::new()),
                Some(e.message),
            ),
        }
    }

    fn apply(&self, part: &Part, input: &str) -> Result<Outcome, ParseError> {
        let mut o = self.apply_rule(part, input)?;
        o.remark = part.question.range_remark(input);
        Ok(o)
    }

    fn apply_rule(&self, part: &Part, input: &str) -> Result<Outcome, ParseError> {
        let n = part.scheme.len();
        if let Rule::CaseWithReason { reasons } = &part.rule {
            return Ok(self.case_with_reason(part, input, reasons));
        }
        let key = part.question.check(input)?;
        if key.correct {
            return Ok(Outcome::all(n, key.read_as));
        }
        let mut o = Outcome::new(n, key.read_as.clone());
        o.close = key.verdict == Verdict::Close;
        o.name(key.misconception);
        if let (Some(m), Some((_, words))) =
            (key.misconception, key.feedback.split_once("Not right. "))
        {
            o.explained = Some((m, words.trim().to_string()));
        }
        match &part.rule {
            Rule::Complementary { roots } => self.complementary(part, input, roots, &mut o)?,
            Rule::TrialIntegral { omega, .. } => self.trial(part, input, *omega, &key, &mut o)?,
            Rule::ResonantIntegral {
                omega,
                coefficients,
            } => self.resonant(part, input, *omega, coefficients, &mut o)?,
            Rule::GeneralSolution { cf, pi } => self.general(part, input, *cf, *pi, &mut o),
            Rule::InitialValues { gs, cf, pi, x0, v0 } => {
                self.initial(part, input, *gs, *cf, *pi, (*x0, *v0), &mut o)?
            }
            Rule::LongTerm { pi } => self.long_term(part, input, *pi, &mut o)?,
            Rule::Value { each, slips } => self.value(part, input, *each, slips, &key, &mut o)?,
            Rule::FollowOn {
                formula,
                method,
                slips,
            } => self.follow_on(part, input, formula, *method, slips, &key, &mut o),
            Rule::DampingRange { critical } => self.range(part, input, *critical, &mut o)?,
            Rule::ShowPeak => self.show_peak(part, input, &mut o)?,
            Rule::FirstRest { solution } => {
                self.first_rest(part, input, *solution, &key, &mut o)?
            }
            Rule::SolutionFromTrial {
                constants,
                roots,
                omega,
                sine: _,
            } => self.solution_from_trial(part, input, *constants, roots, *omega, &mut o)?,
            Rule::CaseWithReason { .. } => {}
        }
        Ok(o)
    }

    fn complementary(
        &self,
        part: &Part,
        input: &str,
        roots: &[Complex64; 2],
        o: &mut Outcome,
    ) -> Result<(), ParseError> {
        let f = read_function(input)?;
        let their = their_roots(&f, roots);
        let Some(theirs) = their else {
            if f.constants.is_empty() {
                o.name(Some(Misconception::ConstantCount));
                o.notes.push("It has no arbitrary constants.".to_string());
            } else {
                o.notes.push(
                    "It is not the complementary function of a second-order equation with constant coefficients."
                        .to_string(),
                );
            }
            return Ok(());
        };
        o.notes
            .push(format!("Its roots: {}.", roots_words(&theirs)));
        let want = root_kind(roots);
        let got = root_kind(&theirs);
        if got == want {
            o.give(0, false, &[]);
        } else if want == RootKind::Complex && got == RootKind::Real {
            o.name(Some(Misconception::RealRootsForComplex));
        }
        if let Some(times) = key_times(&part.question)
            && let Ok(fam) = family(&f, times)
            && independent(&fam.columns) != 2
        {
            o.name(Some(Misconception::ConstantCount));
        }
        o.name(root_slip(&theirs, roots, &self.q.params));
        Ok(())
    }

    fn trial(
        &self,
        part: &Part,
        input: &str,
        omega: f64,
        key: &Mark,
        o: &mut Outcome,
    ) -> Result<(), ParseError> {
        let f = read_function(input)?;
        let times = key_times(&part.question).unwrap_or(&[]);
        let y = features::samples(&f, times, &[])?;
        let basis = trig_basis(times, omega);
        let Some((k, _)) = key_values(&part.question, times).and_then(|v| coefficients(&v, &basis))
        else {
            return Ok(());
        };
        let Some((c, residual)) = coefficients(&y, &basis) else {
            return Ok(());
        };
        let size = k[0].hypot(k[1]);
        let theirs = c[0].hypot(c[1]);
        let sinusoid = residual <= function_tol() && theirs > 0.0;
        let both = k[0].abs() > 0.05 * size && k[1].abs() > 0.05 * size;
        let one_term = sinusoid && both && c.iter().any(|x| x.abs() <= 1e-9 * theirs);
        if sinusoid && !one_term {
            o.give(0, false, &[]);
        }
        if one_term {
            o.name(Some(Misconception::OneTrialTerm));
        }
        if !sinusoid {
            o.notes.push(format!(
                "It is not of the form C cos({0}) + D sin({0}) at the drive frequency.",
                rate_words(omega)
            ));
            return Ok(());
        }
        o.notes
            .push(format!("Your C = {}, D = {}.", num(c[0]), num(c[1])));
        let tol = function_tol();
        let right_c = near(c[0], k[0], size, tol);
        let right_d = near(c[1], k[1], size, tol);
        let slip = matches!(
            key.misconception,
            Some(Misconception::ForgotMass | Misconception::PhaseLead | Misconception::Sign)
        );
        if right_c || right_d || slip || o.close {
            o.give(1, false, &[]);
        }
        if right_c {
            o.give(2, false, &[]);
        }
        if right_d {
            o.give(3, false, &[]);
        }
        Ok(())
    }

    fn resonant(
        &self,
        part: &Part,
        input: &str,
        omega: f64,
        coefficients_key: &[f64; 2],
        o: &mut Outcome,
    ) -> Result<(), ParseError> {
        let f = read_function(input)?;
        let times = key_times(&part.question).unwrap_or(&[]);
        let y = features::samples(&f, times, &[])?;
        let mut basis: Vec<Vec<f64>> = trig_basis(times, omega)
            .into_iter()
            .map(|b| b.iter().zip(times).map(|(x, t)| x * t).collect())
            .collect();
        basis.extend(trig_basis(times, omega));
        let Some((c, residual)) = coefficients(&y, &basis) else {
            return Ok(());
        };
        let rate = coefficients_key[0].hypot(coefficients_key[1]);
        let grows = c[0].hypot(c[1]);
        if residual > function_tol() {
            o.notes.push(format!(
                "It is not of the form t(C cos({0}) + D sin({0})) plus terms of the CF.",
                rate_words(omega)
            ));
            return Ok(());
        }
        if grows <= 1e-6 * rate {
            o.name(Some(Misconception::NoTFactor));
            o.notes
                .push("It has no factor t: it is a solution of the unforced equation.".to_string());
            return Ok(());
        }
        o.give(0, false, &[]);
        let tol = function_tol();
        let m = self.q.params.mass;
        let size_right = near(grows, rate, rate, tol);
        let slipped = [m, 2.0, 0.5]
            .iter()
            .any(|k| near(grows, k * rate, rate, tol));
        if size_right || slipped {
            o.give(1, false, &[]);
        }
        if near(grows, m * rate, rate, tol) {
            o.name(Some(Misconception::ForgotMass));
        }
        if near(c[0], coefficients_key[0], rate, tol) && near(c[1], coefficients_key[1], rate, tol)
        {
            o.give(2, false, &[]);
        } else {
            o.notes.push(format!(
                "Your t-terms: {} t cos + {} t sin.",
                num(c[0]),
                num(c[1])
            ));
        }
        Ok(())
    }

    fn general(&self, part: &Part, input: &str, cf: usize, pi: Source, o: &mut Outcome) {
        let Some(times) = key_times(&part.question) else {
            return;
        };
        let (Some(their_cf), Some(their_pi)) =
            (self.function(cf, times), self.particular(pi, times))
        else {
            return;
        };
        let from: Vec<usize> = their_cf.from.into_iter().chain(their_pi.from).collect();
        if from.is_empty() {
            self.constant_count(input, times, o);
            return;
        }
        let values: Vec<f64> = their_cf
            .value
            .values
            .iter()
            .zip(&their_pi.value)
            .map(|(a, b)| a + b)
            .collect();
        let theirs = with_answer(&part.question, times, values, their_cf.value.columns);
        if theirs.check(input).is_ok_and(|m| m.correct) {
            o.give(0, true, &from);
        } else {
            self.constant_count(input, times, o);
        }
    }

    /// Names the wrong number of arbitrary constants, where that is what is wrong.
    fn constant_count(&self, input: &str, times: &[f64], o: &mut Outcome) {
        if let Ok(f) = read_function(input)
            && let Ok(fam) = family(&f, times)
            && independent(&fam.columns) != 2
        {
            o.name(Some(Misconception::ConstantCount));
            o.notes.push(format!(
                "It has {} independent arbitrary constant{}; a second-order equation needs two.",
                independent(&fam.columns),
                if independent(&fam.columns) == 1 {
                    ""
                } else {
                    "s"
                }
            ));
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn initial(
        &self,
        part: &Part,
        input: &str,
        gs: Option<usize>,
        cf: usize,
        pi: Source,
        (x0, v0): (f64, f64),
        o: &mut Outcome,
    ) -> Result<(), ParseError> {
        let f = read_function(input)?;
        let Some(times) = key_times(&part.question) else {
            return Ok(());
        };
        let y = features::samples(&f, times, &[])?;
        let span = times.last().copied().unwrap_or(1.0).max(1e-6);
        let h = 1e-6 * span;
        let rates: Vec<f64> = times
            .iter()
            .map(|&t| slope(&f, t, &[], h))
            .collect::<Result<_, _>>()?;
        let size = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let speed = rates.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let tol = function_tol();
        let y0 = f.at(0.0, &[])?;
        let y1 = slope(&f, 0.0, &[], h)?;
        let meets_x0 = near(y0, x0, size, tol);
        let meets_v0 = near(y1, v0, speed, tol);
        // The families the answer may lie in: the key's, then theirs, each with its
        // x_p(0) and x_p'(0).
        let mut families: Vec<(Family, Vec<usize>, (f64, f64))> = Vec::new();
        if let Some(g) = self.key_general(cf, pi, times)
            && let Some(start) = self.particular_start(pi, false)
        {
            families.push((g, Vec::new(), start));
        }
        if let Some((g, from)) = self.their_general(gs, cf, pi, times)
            && !from.is_empty()
            && let Some(start) = self.particular_start(pi, true)
        {
            families.push((g, from, start));
        }
        for (fam, from, (xp0, xp1)) in &families {
            let diff: Vec<f64> = y.iter().zip(&fam.values).map(|(a, b)| a - b).collect();
            if fit_error(times, &y, &diff, &fam.columns) > tol {
                continue;
            }
            let ft = !from.is_empty();
            if meets_x0 {
                o.give(0, ft, from);
                if meets_v0 {
                    o.give(1, ft, from);
                }
            }
            // The slips the scheme names, read off x(0) and x'(0).
            if !meets_x0 && near(y0, x0 + xp0, size, tol) && near(y1, v0 + xp1, speed, tol) {
                o.name(Some(Misconception::InitialConditionsOnCf));
            } else if meets_x0 && !meets_v0 && near(y1, v0 + xp1, speed, tol) {
                o.name(Some(Misconception::PiNotDifferentiated));
            }
        }
        if o.close {
            o.give(0, false, &[]);
            o.give(1, false, &[]);
        }
        o.notes
            .push(format!("Your x(0) = {}, x'(0) = {}.", num(y0), num(y1)));
        Ok(())
    }

    /// x_p(0) and x_p'(0) of the key's particular integral, or (with `theirs`) of the
    /// student's where they gave one that is not the key's.
    fn particular_start(&self, pi: Source, theirs: bool) -> Option<(f64, f64)> {
        let omega = self.q.params.omega;
        match pi {
            Source::Function(j) => {
                if theirs
                    && let Some(input) = self.wrong_input(j)
                    && let Ok(f) = read_function(input)
                {
                    let h = 1e-6 / omega.max(1e-3);
                    return Some((f.at(0.0, &[]).ok()?, slope(&f, 0.0, &[], h).ok()?));
                }
                Some(crate::model::Analysis::new(&self.q.params).particular_start)
            }
            Source::Constant(j) => {
                let v = if theirs {
                    self.numbers(j)?.value
                } else {
                    key_numbers(self.part_q(j)?)?
                };
                Some((*v.first()?, 0.0))
            }
            Source::Coefficients(j) => {
                let v = if theirs {
                    self.numbers(j)?.value
                } else {
                    key_numbers(self.part_q(j)?)?
                };
                Some((*v.first()?, v.get(1)? * omega))
            }
        }
    }

    /// The key's general solution on `times`.
    fn key_general(&self, cf: usize, pi: Source, times: &[f64]) -> Option<Family> {
        let basis = key_family(&self.part_q(cf)?.question, times)?.columns;
        let w = self.q.params.omega;
        let values = match pi {
            Source::Function(j) => key_family(&self.part_q(j)?.question, times)?.values,
            Source::Constant(j) => vec![*key_numbers(self.part_q(j)?)?.first()?; times.len()],
            Source::Coefficients(j) => {
                let v = key_numbers(self.part_q(j)?)?;
                let (c, d) = (*v.first()?, *v.get(1)?);
                times
                    .iter()
                    .map(|&t| c * (w * t).cos() + d * (w * t).sin())
                    .collect()
            }
        };
        Some(Family {
            values,
            columns: basis,
        })
    }

    /// Their general solution on `times`: from part `gs` where it was answered (with free
    /// constants), else their CF and PI; with the parts it came from.
    fn their_general(
        &self,
        gs: Option<usize>,
        cf: usize,
        pi: Source,
        times: &[f64],
    ) -> Option<(Family, Vec<usize>)> {
        if let Some(g) = gs
            && let Some(t) = self.function(g, times)
            && t.from.is_some()
            && !t.value.columns.is_empty()
        {
            return Some((t.value, vec![g]));
        }
        let their_pi = self.particular(pi, times)?;
        let their_cf = self.function(cf, times)?;
        let from: Vec<usize> = their_cf.from.into_iter().chain(their_pi.from).collect();
        let values = their_cf
            .value
            .values
            .iter()
            .zip(&their_pi.value)
            .map(|(a, b)| a + b)
            .collect();
        Some((
            Family {
                values,
                columns: their_cf.value.columns,
            },
            from,
        ))
    }

    fn long_term(
        &self,
        part: &Part,
        input: &str,
        pi: Source,
        o: &mut Outcome,
    ) -> Result<(), ParseError> {
        let Given::Numbers(v) = part.question.read_given(input)? else {
            return Ok(());
        };
        let Answer::Numbers(k) = &part.question.answer else {
            return Ok(());
        };
        let (Some(&amp), Some(&w), Some(&ka), Some(&kw)) =
            (v.first(), v.get(1), k.first(), k.get(1))
        else {
            return Ok(());
        };
        if near(w, kw, kw, TOLERANCE) {
            o.give(0, false, &[]);
        }
        if near(amp, ka, ka, TOLERANCE) {
            o.give(1, false, &[]);
        } else if let Some(t) = self.particular_amplitude(pi)
            && let Some(j) = t.from
            && near(amp, t.value, t.value, function_tol())
        {
            o.give(1, true, &[j]);
        }
        Ok(())
    }

    fn value(
        &self,
        part: &Part,
        input: &str,
        each: bool,
        slips: &[Misconception],
        key: &Mark,
        o: &mut Outcome,
    ) -> Result<(), ParseError> {
        let given = part.question.read_given(input)?;
        let Answer::Numbers(k) = &part.question.answer else {
            return Ok(());
        };
        let right = components_right(&given, k, part.question.tolerance);
        let slip = key.misconception.is_some_and(|m| slips.contains(&m));
        if o.close || slip || right.iter().any(|&r| r) {
            o.give(0, false, &[]);
        }
        if each {
            for (i, r) in right.iter().enumerate() {
                if *r {
                    o.give(i + 1, false, &[]);
                }
            }
        }
        Ok(())
    }

    #[allow(clippy::too_many_arguments)]
    fn follow_on(
        &self,
        part: &Part,
        input: &str,
        formula: &Formula,
        method: bool,
        slips: &[Misconception],
        key: &Mark,
        o: &mut Outcome,
    ) {
        let slip = key.misconception.is_some_and(|m| slips.contains(&m));
        let mut close = o.close;
        if let Some((answer, from)) = self.worked(part, formula)
            && !from.is_empty()
        {
            let mut theirs = part.question.clone();
            theirs.answer = answer;
            theirs.traps.clear();
            if let Ok(m) = theirs.check(input) {
                if m.correct {
                    let last = if method { 1 } else { 0 };
                    if method {
                        o.give(0, true, &from);
                    }
                    o.give(last, true, &from);
                    return;
                }
                close |= m.verdict == Verdict::Close;
            }
        }
        if method && (close || slip) {
            o.give(0, false, &[]);
        }
    }

    /// The answer worked from the student's earlier answers by `formula`, and the parts
    /// whose own (wrong) answers went into it.
    fn worked(&self, part: &Part, formula: &Formula) -> Option<(Answer, Vec<usize>)> {
        let from =
            |xs: &[&Option<usize>]| -> Vec<usize> { xs.iter().filter_map(|x| **x).collect() };
        let one = |v: f64| Answer::Numbers(vec![v]);
        Some(match *formula {
            Formula::ResponseConstant { p, force_per_mass } => {
                let t = self.numbers(p)?;
                let z = Complex64::new(t.value[0], *t.value.get(1)?);
                (z.norm() > 0.0).then_some(())?;
                let c = Complex64::new(force_per_mass, 0.0) / z;
                (Answer::Numbers(vec![c.re, c.im]), from(&[&t.from]))
            }
            Formula::RealPart { c, omega } => {
                let t = self.numbers(c)?;
                let (re, im) = (t.value[0], *t.value.get(1)?);
                let times = key_times(&part.question)?.to_vec();
                let values = times
                    .iter()
                    .map(|&s| re * (omega * s).cos() - im * (omega * s).sin())
                    .collect();
                (
                    Answer::Expression(ExpressionAnswer {
                        text: String::new(),
                        times,
                        values,
                        basis: Vec::new(),
                    }),
                    from(&[&t.from]),
                )
            }
            Formula::PeakAmplitude {
                omega_r,
                force_per_mass,
                p,
                omega0_sq,
            } => {
                let t = self.numbers(omega_r)?;
                let w = *t.value.get(1)?;
                let d = ((omega0_sq - w * w).powi(2) + 4.0 * p * p * w * w).sqrt();
                (d > 0.0).then_some(())?;
                (one(force_per_mass / d), from(&[&t.from]))
            }
            Formula::EnergyPerCycle {
                amplitude,
                damping,
                omega,
            } => {
                let t = self.numbers(amplitude)?;
                let amp = t.value[0];
                (one(PI * damping * omega * amp * amp), from(&[&t.from]))
            }
            Formula::MeanPower { energy, omega } => {
                let t = self.numbers(energy)?;
                (one(t.value[0] * omega / (2.0 * PI)), from(&[&t.from]))
            }
            Formula::QualityFromEnergy {
                amplitude,
                energy,
                stiffness,
            } => {
                let ta = self.numbers(amplitude)?;
                let te = self.numbers(energy)?;
                let e = te.value[0];
                (e != 0.0).then_some(())?;
                let amp = ta.value[0];
                (
                    one(PI * stiffness * amp * amp / e),
                    from(&[&ta.from, &te.from]),
                )
            }
            Formula::GrowthRate { pi, omega } => {
                let pi_part = self.part_q(pi)?;
                let times = key_times(&pi_part.question)?;
                let t = self.function(pi, times)?;
                let mut basis: Vec<Vec<f64>> = trig_basis(times, omega)
                    .into_iter()
                    .map(|b| b.iter().zip(times).map(|(x, s)| x * s).collect())
                    .collect();
                basis.extend(trig_basis(times, omega));
                let (c, residual) = coefficients(&t.value.values, &basis)?;
                (residual <= function_tol()).then_some(())?;
                (one(c[0].hypot(c[1])), from(&[&t.from]))
            }
            Formula::TimeToReach { rate, reach } => {
                let t = self.numbers(rate)?;
                let r = t.value[0];
                (r > 0.0).then_some(())?;
                (one(reach / r), from(&[&t.from]))
            }
        })
    }

    fn case_with_reason(&self, part: &Part, input: &str, reasons: &[f64]) -> Outcome {
        let n = part.scheme.len();
        let q = &part.question;
        // The case with a reason in words or symbols, judged against the wing (a bare
        // number for the reason is read below).
        let number = reason_and_case(input).is_ok_and(|(r, _)| r.is_some());
        if let Ok(Reading::Reasoned(c, reason)) = answer::read(input, Form::Values)
            && !number
        {
            let mut o = Outcome::new(n, format!("{}, since {}", c.label(), reason.text));
            match q.judge_reason(c, &reason) {
                Judged::Holds { .. } | Judged::RulesOut { .. } => o.give(0, false, &[]),
                Judged::False { claim, detail } => {
                    o.notes.push(format!("The reason is not true of this wing: {claim} ({detail})."))
                }
                Judged::Irrelevant => o.notes.push(
                    "The reason is true but does not decide the case: compare b² with 4mk (p with ω0)."
                        .to_string(),
                ),
                Judged::Unread(text) => o.notes.push(format!(
                    "The reason (\"{text}\") was not read: write it as b² < 4mk, or as the value of b² − 4mk."
                )),
            }
            self.case_mark(q, c, &mut o);
            return o;
        }
        // The value of b² − 4mk, p² − ω0² or ζ, and the case; or the case alone.
        let Ok((reason, case)) = reason_and_case(input) else {
            return Outcome::new(n, String::new());
        };
        let read_as = match reason {
            Some(r) => format!("{}, {}", format::sig(r, 6), case.label()),
            None => case.label().to_string(),
        };
        let mut o = Outcome::new(n, read_as);
        let p = &self.q.params;
        // The scale a reason of 0 (critical damping) is judged on: b², ω0², 1.
        let scales = [4.0 * p.mass * p.stiffness, p.stiffness / p.mass, 1.0];
        let good = reason.is_some_and(|r| {
            reasons.iter().zip(scales).any(|(&c, s)| {
                let tol = q.tolerance;
                near(r, c, if c == 0.0 { s } else { c }, tol)
                    || near(-r, c, if c == 0.0 { s } else { c }, tol)
            })
        });
        if good {
            o.give(0, false, &[]);
        } else if reason.is_none() {
            o.notes
                .push("No reason given: the case earns its mark with the reason.".to_string());
        }
        self.case_mark(q, case, &mut o);
        o
    }

    /// The case's own mark (A1, after the reason's M1), and its misconception.
    fn case_mark(&self, q: &Question, case: Category, o: &mut Outcome) {
        match q.check(case.label()) {
            Ok(m) if m.correct => o.give(1, false, &[]),
            Ok(m) => o.name(m.misconception),
            Err(_) => {}
        }
    }

    fn range(
        &self,
        part: &Part,
        input: &str,
        critical: usize,
        o: &mut Outcome,
    ) -> Result<(), ParseError> {
        let Answer::Numbers(k) = &part.question.answer else {
            return Ok(());
        };
        // The two ends, typed as a range (`0 ≤ b < 3600`, where an end may be missing)
        // or as the two numbers; the upper end's strictness where it was written.
        let (lo, hi, hi_strict) = match part.question.given_range(input) {
            Some(r) => {
                let r = r?;
                (
                    r.lower.map(|(x, _)| x),
                    r.upper.map(|(x, _)| x),
                    r.upper.and_then(|(_, s)| s),
                )
            }
            None => {
                let Given::Numbers(v) = part.question.read_given(input)? else {
                    return Ok(());
                };
                (v.first().copied(), v.get(1).copied(), None)
            }
        };
        let Some(&khi) = k.get(1) else {
            return Ok(());
        };
        if lo.is_some_and(|lo| lo.abs() <= TOLERANCE * khi.abs()) {
            o.give(0, false, &[]);
        }
        // A strict scheme wants the critical value left out: b < 3600, not b ≤ 3600.
        let strict = part.question.range.as_ref().is_some_and(|r| r.strict);
        let Some(hi) = hi.filter(|_| !(strict && hi_strict == Some(false))) else {
            return Ok(());
        };
        if near(hi, khi, khi, TOLERANCE) {
            o.give(1, false, &[]);
        } else if let Some(t) = self.numbers(critical)
            && let Some(j) = t.from
            && near(hi, t.value[0], t.value[0], TOLERANCE)
        {
            o.give(1, true, &[j]);
        }
        Ok(())
    }

    fn show_peak(&self, part: &Part, input: &str, o: &mut Outcome) -> Result<(), ParseError> {
        let given = part.question.read_given(input)?;
        let Answer::Numbers(k) = &part.question.answer else {
            return Ok(());
        };
        let right = components_right(&given, k, part.question.tolerance);
        if right.first() == Some(&true) {
            o.give(0, false, &[]);
        }
        if right.get(1) == Some(&true) {
            o.give(1, false, &[]);
        }
        Ok(())
    }

    fn first_rest(
        &self,
        part: &Part,
        input: &str,
        solution: usize,
        key: &Mark,
        o: &mut Outcome,
    ) -> Result<(), ParseError> {
        let Given::Numbers(v) = part.question.read_given(input)? else {
            return Ok(());
        };
        let Some(&t) = v.first() else {
            return Ok(());
        };
        let Answer::Numbers(k) = &part.question.answer else {
            return Ok(());
        };
        let t_key = k.first().copied().unwrap_or(f64::NAN);
        let tol = part.question.tolerance;
        if o.close {
            o.give(0, false, &[]);
        }
        // Their x(t), where they gave one that is not the key's.
        let their = self
            .wrong_input(solution)
            .and_then(|s| read_function(s).ok());
        let end = 6.0 * t_key;
        let h = 1e-6 * end.max(1e-9);
        if let Some(f) = &their
            && let Some(t1) = features::first_rest(f, end, 600, h)
        {
            if near(t, t1, t1, tol) {
                o.give(0, true, &[solution]);
                o.give(1, true, &[solution]);
                return Ok(());
            }
            o.notes.push(format!(
                "Your x(t) first comes to rest at t = {} s.",
                num(t1)
            ));
        }
        // Any later rest of the true motion (a whole number of half periods) shows the
        // method.
        let ratio = t / t_key;
        if t > 0.0 && ratio >= 1.5 && (ratio - ratio.round()).abs() <= tol * ratio {
            o.give(0, false, &[]);
        }
        if key.misconception == Some(Misconception::NaturalForDamped) {
            o.give(0, false, &[]);
        }
        Ok(())
    }

    fn solution_from_trial(
        &self,
        part: &Part,
        input: &str,
        constants: usize,
        roots: &[Complex64; 2],
        omega: f64,
        o: &mut Outcome,
    ) -> Result<(), ParseError> {
        let f = read_function(input)?;
        let Some(times) = key_times(&part.question) else {
            return Ok(());
        };
        let fam = family(&f, times)?;
        if let Some(theirs) = their_roots(&f, roots) {
            if root_kind(&theirs) == root_kind(roots) {
                o.give(0, false, &[]);
            } else if root_kind(roots) == RootKind::Complex && root_kind(&theirs) == RootKind::Real
            {
                o.name(Some(Misconception::RealRootsForComplex));
            }
            o.notes
                .push(format!("Its roots: {}.", roots_words(&theirs)));
        }
        let tol = function_tol();
        let key = key_family(&part.question, times);
        if let Some(k) = &key {
            let inside = |a: &[Vec<f64>], b: &[Vec<f64>]| {
                a.iter().all(|col| fit_error(times, col, col, b) <= tol)
            };
            if independent(&fam.columns) == 2
                && inside(&k.columns, &fam.columns)
                && inside(&fam.columns, &k.columns)
            {
                o.give(1, false, &[]);
            }
        }
        let two = independent(&fam.columns) == 2;
        if !two {
            o.name(Some(Misconception::ConstantCount));
        }
        let holds = |xp: &[f64]| {
            let diff: Vec<f64> = fam.values.iter().zip(xp).map(|(a, b)| a - b).collect();
            fit_error(times, &fam.values, &diff, &fam.columns) <= tol
        };
        if let Some(k) = &key
            && two
            && holds(&k.values)
        {
            o.give(2, false, &[]);
        } else if let Some(t) = self.particular(Source::Coefficients(constants), times)
            && let Some(j) = t.from
            && two
            && holds(&t.value)
        {
            o.give(2, true, &[j]);
        }
        let _ = omega;
        Ok(())
    }
}

/// `q` with `values + span(columns)` on `times` as its answer, and no traps: the
/// question the student's own earlier answers make.
fn with_answer(q: &Question, times: &[f64], values: Vec<f64>, columns: Vec<Vec<f64>>) -> Question {
    let mut out = q.clone();
    out.answer = Answer::Expression(ExpressionAnswer {
        text: String::new(),
        times: times.to_vec(),
        values,
        basis: columns,
    });
    out.traps.clear();
    out
}

/// The key's function on `times` as a family (its samples and its free constants'
/// functions), where the key is a function of t sampled at those times.
fn key_family(q: &Question, times: &[f64]) -> Option<Family> {
    match &q.answer {
        Answer::Expression(e) if e.times == times => Some(Family {
            values: e.values.clone(),
            columns: e.basis.clone(),
        }),
        _ => None,
    }
}

fn key_numbers(part: &Part) -> Option<Vec<f64>> {
    match &part.question.answer {
        Answer::Numbers(v) => Some(v.clone()),
        _ => None,
    }
}

fn key_values(q: &Question, times: &[f64]) -> Option<Vec<f64>> {
    key_family(q, times).map(|f| f.values)
}

fn trig_basis(times: &[f64], omega: f64) -> Vec<Vec<f64>> {
    vec![
        times.iter().map(|&t| (omega * t).cos()).collect(),
        times.iter().map(|&t| (omega * t).sin()).collect(),
    ]
}

/// Which values of `given` are within `tol` of the key's, one by one (a complex number
/// as its real and imaginary parts, each on the scale of its size).
fn components_right(given: &Given, key: &[f64], tol: f64) -> Vec<bool> {
    match given {
        Given::Numbers(v) if v.len() == key.len() => {
            let floor = if key.len() == 2 {
                0.1 * key.iter().fold(0.0f64, |m, x| m.max(x.abs()))
            } else {
                0.0
            };
            v.iter()
                .zip(key)
                .map(|(x, e)| near(*x, *e, floor, tol))
                .collect()
        }
        Given::Complex(z) if key.len() == 2 => {
            let size = key[0].hypot(key[1]);
            vec![near(z.re, key[0], size, tol), near(z.im, key[1], size, tol)]
        }
        _ => vec![false; key.len()],
    }
}

/// The roots behind the functions `f`'s constants multiply, sampled finely enough for
/// roots up to twenty times the key's.
fn their_roots(f: &Function, key: &[Complex64; 2]) -> Option<Vec<Complex64>> {
    let size = key[0].norm().max(key[1].norm()).max(1e-3);
    auxiliary_roots(f, 0.05 / size, 120)
}

/// A named slip behind wrong roots: b/m for p, ω0 for ω_d, the sign of p.
fn root_slip(
    theirs: &[Complex64],
    key: &[Complex64; 2],
    p: &crate::model::Params,
) -> Option<Misconception> {
    let a = crate::model::Analysis::new(p);
    let roots_of = |pp: f64, w0sq: f64| -> [Complex64; 2] {
        let d = Complex64::new(pp * pp - w0sq, 0.0).sqrt();
        [Complex64::new(-pp, 0.0) + d, Complex64::new(-pp, 0.0) - d]
    };
    let tol = function_tol();
    if same_roots(theirs, key, tol) {
        return None;
    }
    [
        (roots_of(2.0 * a.p, a.omega0_sq), Misconception::BOverMForP),
        (
            [
                Complex64::new(-a.p, a.omega0),
                Complex64::new(-a.p, -a.omega0),
            ],
            Misconception::NaturalForDamped,
        ),
        ([-key[0], -key[1]], Misconception::Sign),
        (
            [key[0].conj() * -1.0, key[1].conj() * -1.0],
            Misconception::Sign,
        ),
    ]
    .into_iter()
    .find(|(r, _)| same_roots(theirs, r, tol))
    .map(|(_, m)| m)
}

fn num(x: f64) -> String {
    format::num(x)
}

/// `3t`, or `t` for a rate of 1.
fn rate_words(omega: f64) -> String {
    let s = format::sig(omega, 5);
    if s == "1" {
        "t".to_string()
    } else {
        format!("{s}t")
    }
}

/// Roots in words: `−1 ± 3i`, `−2 (repeated)`, `−1, −4`.
fn roots_words(r: &[Complex64]) -> String {
    match r {
        [a, b] if root_kind(r) == RootKind::Complex => {
            // Roots fitted to a student's function carry the fit's noise: a real part a
            // millionth of the imaginary one is 0, not −4.7e-12.
            let re = 0.5 * (a.re + b.re);
            let re = if re.abs() < 1e-6 * a.im.abs() {
                0.0
            } else {
                re
            };
            format!("{} ± {}i", num(re), num(a.im.abs()))
        }
        [a, _] if root_kind(r) == RootKind::Repeated => format!("{} (repeated)", num(a.re)),
        [a, b] => format!("{}, {}", num(a.re), num(b.re)),
        [a] => num(a.re),
        _ => String::new(),
    }
}

/// The part's mark written out: the codes after the dependencies are applied, the
/// verdict, and the feedback.
fn written(
    part: &Part,
    input: Option<&str>,
    mut o: Outcome,
    unreadable: Option<String>,
) -> PartMark {
    // No A or dM without the mark it needs.
    for i in 0..part.scheme.len() {
        if let Some(j) = part.scheme[i].needs
            && !o.earned.get(j).copied().unwrap_or(false)
        {
            o.earned[i] = false;
            o.on_ft[i] = false;
        }
    }
    let codes: Vec<Awarded> = part
        .scheme
        .iter()
        .zip(o.earned.iter().zip(&o.on_ft))
        .map(|(s, (&earned, &ft))| Awarded {
            code: s.awarded_code(earned, ft),
            earned,
            ft: earned && ft,
            earned_by: s.earned_by.clone(),
        })
        .collect();
    let awarded = codes.iter().filter(|c| c.earned).count() as u32;
    let marks = part.marks();
    let ft = codes.iter().any(|c| c.ft);
    let mut from: Vec<usize> = if ft { o.from.clone() } else { Vec::new() };
    from.sort_unstable();
    let ft_from: Vec<char> = from.iter().map(|&j| (b'a' + j as u8) as char).collect();
    let verdict = match (input, &unreadable) {
        (None, _) => PartVerdict::Skipped,
        (_, Some(_)) => PartVerdict::Unreadable,
        _ if awarded == marks => PartVerdict::Right,
        _ if o.close => PartVerdict::Close,
        _ if awarded > 0 => PartVerdict::Partial,
        _ => PartVerdict::Wrong,
    };
    // A part marked on the student's own earlier answers carries that answer's mistake,
    // already named where it was made.
    let misconception = if verdict == PartVerdict::Right || ft {
        None
    } else {
        o.misconception
    };
    let feedback = feedback(
        part,
        &o,
        &codes,
        verdict,
        &ft_from,
        misconception,
        unreadable,
    );
    PartMark {
        label: part.label,
        given: input.map(str::to_string),
        verdict,
        awarded,
        marks,
        codes,
        ft,
        ft_from,
        misconception,
        feedback,
    }
}

fn feedback(
    part: &Part,
    o: &Outcome,
    codes: &[Awarded],
    verdict: PartVerdict,
    ft_from: &[char],
    misconception: Option<Misconception>,
    unreadable: Option<String>,
) -> String {
    match verdict {
        PartVerdict::Skipped => {
            let n = part.marks();
            return format!(
                "Not answered: {n} mark{} withheld.",
                if n == 1 { "" } else { "s" }
            );
        }
        PartVerdict::Unreadable => {
            return format!(
                "Can't read that: {}. No marks.",
                unreadable.unwrap_or_default()
            );
        }
        _ => {}
    }
    let mut out = Vec::new();
    if !o.read_as.is_empty() {
        out.push(format!("Read as {}.", o.read_as));
    }
    let line = codes
        .iter()
        .map(|c| c.code.as_str())
        .collect::<Vec<_>>()
        .join(" ");
    let got = codes.iter().filter(|c| c.earned).count();
    out.push(format!("{line}: {got}/{} marks.", codes.len()));
    if !ft_from.is_empty() {
        let parts: Vec<String> = ft_from.iter().map(|c| format!("({c})")).collect();
        out.push(format!(
            "Follow-through from your {}: marked on your own earlier answer{}.",
            parts.join(" and "),
            if parts.len() == 1 { "" } else { "s" }
        ));
    }
    for (s, c) in part.scheme.iter().zip(codes).filter(|(_, c)| !c.earned) {
        let needs = s
            .needs
            .filter(|&j| !codes.get(j).is_some_and(|n| n.earned))
            .map(|j| format!(" (it needs {})", part.scheme[j].code()))
            .unwrap_or_default();
        out.push(format!("Withheld {}: {}{needs}.", s.code(), c.earned_by));
    }
    if verdict != PartVerdict::Right {
        for n in &o.notes {
            out.push(n.clone());
        }
    }
    out.extend(o.remark.clone());
    if verdict == PartVerdict::Close {
        out.push(format!(
            "Close, but not right (within {}%): the accuracy mark needs 3 significant figures right; carry more figures through the working.",
            CLOSE_TOLERANCE * 100.0
        ));
    }
    if let Some(m) = misconception {
        match &o.explained {
            Some((named, words)) if *named == m => out.push(words.clone()),
            _ => out.push(format!(
                "{} See {}.",
                m.explanation(),
                part.question.lesson_for(m)
            )),
        }
    }
    if verdict != PartVerdict::Right {
        out.push(format!("The answer: {}.", part.key));
    }
    out.join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fit's noise in the real part of a centre's roots is not printed as a value.
    #[test]
    fn roots_fitted_with_noise_read_as_a_student_writes_them() {
        let centre = [
            Complex64::new(-4.7e-12, 3.0),
            Complex64::new(-4.7e-12, -3.0),
        ];
        assert_eq!(roots_words(&centre), "0 ± 3i");
        let spiral = [Complex64::new(-0.25, 5.995), Complex64::new(-0.25, -5.995)];
        assert_eq!(roots_words(&spiral), "-0.25 ± 5.995i");
    }

    #[test]
    fn a_reason_and_a_case_are_read_in_either_order() {
        let (r, c) = reason_and_case("-2.9e7, underdamped").unwrap_or((None, Category::None));
        assert_eq!((r, c), (Some(-2.9e7), Category::Underdamped));
        let (r, c) = reason_and_case("over; 1.5").unwrap_or((None, Category::None));
        assert_eq!((r, c), (Some(1.5), Category::Overdamped));
        assert!(reason_and_case("1.5, 2").is_err());
    }
}
