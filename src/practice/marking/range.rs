//! Marking an answer typed as a range (`0 ≤ b < 3600`, `b < 3600`, `[0, 3600)`) against
//! a question whose answer is one ([`RangeKey`]): by its ends, each within the
//! question's tolerance, and by its direction.
//!
//! The choices a mark scheme makes, as this marker makes them:
//! - the boundary written either way is right (`b < 3600` and `b ≤ 3600`), unless the
//!   question's scheme is strict ([`RangeKey::strict`]); the feedback says which is
//!   exact (at b = 2√(mk) itself the wing is critically damped and does not oscillate);
//! - the lower end 0 of a range of b may be written `0 ≤ b` or `0 < b`;
//! - where the answer is two ends, both must be there: `b < 3600` alone leaves out the
//!   lower end (b ≥ 0) and is not the whole answer (a scheme's part marking gives it
//!   the upper end's mark);
//! - a range on the other side of the boundary (`b > 3600`) is the named mistake
//!   [`Misconception::RangeReversed`];
//! - a trap of the question (√(mk) for 2√(mk)) is named as for a number.

use super::mark::{Mark, Verdict};
use crate::format;
use crate::practice::answer::{self, Answer, End, ParseError, Range, Value};
use crate::practice::question::{CLOSE_TOLERANCE, Misconception, Question, RangeEnds, RangeKey};

/// One end as marked: its value in SI units, and whether it was written strictly (`<`),
/// not (`≤`), or not said (`0 to 3600`).
pub type Bound = (f64, Option<bool>);

/// A range as typed, in SI units, of the question's quantity.
#[derive(Debug, Clone, PartialEq)]
pub struct RangeGiven {
    pub lower: Option<Bound>,
    pub upper: Option<Bound>,
    /// As read: `0 ≤ b < 3600 kg/s`.
    pub read_as: String,
}

/// A number as the feedback writes it.
fn num(x: f64) -> String {
    format::sig(x, 6)
}

/// An end as typed: its number, and its unit where one was typed.
fn typed(v: &Value) -> String {
    match v.unit {
        Some(u) => format!("{} {}", num(v.typed.re), u.shown),
        None => num(v.value.re),
    }
}

impl Question {
    /// `input` read as a range, where this question's answer is one and `input` is
    /// written as one; `Err` names what could not be read (a unit of the wrong kind, a
    /// range of another quantity).
    pub fn given_range(&self, input: &str) -> Option<Result<RangeGiven, ParseError>> {
        let key = self.range.as_ref()?;
        let r = answer::read_range(input)?;
        Some(r.and_then(|r| self.in_units(key, &r)))
    }

    fn in_units(&self, key: &RangeKey, r: &Range) -> Result<RangeGiven, ParseError> {
        if let Some(n) = &r.name
            && !n.eq_ignore_ascii_case(key.name)
        {
            return Err(ParseError::new(format!(
                "this question asks about {0}, not {1}: write the range of {0}, as {2}",
                key.name,
                crate::text::values::cut(n),
                self.range_example(key)
            )));
        }
        let want = self.unit_of(0);
        for e in [&r.lower, &r.upper].into_iter().flatten() {
            if let Some(u) = e.value.unit
                && !want.accepts(u.dimension)
            {
                return Err(ParseError::new(want.refusal(&u)));
            }
        }
        let bound = |e: &Option<End>| e.as_ref().map(|e| (e.value.value.re, e.strict));
        let (lower, upper) = (bound(&r.lower), bound(&r.upper));
        let sign = |e: &End, less: bool| match (e.strict, less) {
            (Some(false), true) => "≤",
            (Some(false), false) => "≥",
            (_, true) => "<",
            (_, false) => ">",
        };
        let read_as = match (&r.lower, &r.upper) {
            (Some(lo), Some(hi)) if lo.strict.is_none() && hi.strict.is_none() => format!(
                "{} from {} to {}",
                key.name,
                typed(&lo.value),
                typed(&hi.value)
            ),
            (Some(lo), Some(hi)) => format!(
                "{} {} {} {} {}",
                typed(&lo.value),
                sign(lo, true),
                key.name,
                sign(hi, true),
                typed(&hi.value)
            ),
            (Some(lo), None) => format!("{} {} {}", key.name, sign(lo, false), typed(&lo.value)),
            (None, Some(hi)) => format!("{} {} {}", key.name, sign(hi, true), typed(&hi.value)),
            (None, None) => format!("any {}", key.name),
        };
        Ok(RangeGiven {
            lower,
            upper,
            read_as,
        })
    }

    /// The key's numbers: the lower end (None: no lower end but 0) and the boundary.
    fn range_numbers(&self, key: &RangeKey, answer: &Answer) -> Option<(Option<f64>, f64)> {
        let Answer::Numbers(k) = answer else {
            return None;
        };
        match key.ends {
            RangeEnds::Between => Some((k.first().copied(), *k.get(1)?)),
            RangeEnds::Below | RangeEnds::Above => Some((None, *k.first()?)),
        }
    }

    /// The key written as a range: `0 ≤ b < 3600 kg/s`, `k > 2025 N/m`.
    pub fn range_text(&self, key: &RangeKey) -> String {
        let unit = self.unit_of(0).default_unit();
        let Some((lower, boundary)) = self.range_numbers(key, &self.answer) else {
            return self.answer_text();
        };
        let (below, above) = if key.boundary_included {
            ("≤", "≥")
        } else {
            ("<", ">")
        };
        let b = format::num(boundary);
        match key.ends {
            RangeEnds::Between => format!(
                "{} ≤ {} {below} {b} {unit}",
                format::num(lower.unwrap_or(0.0)),
                key.name
            ),
            RangeEnds::Below => format!("{} {below} {b} {unit}", key.name),
            RangeEnds::Above => format!("{} {above} {b} {unit}", key.name),
        }
        .trim_end()
        .to_string()
    }

    /// A range of the question's quantity written as one, for a message.
    fn range_example(&self, key: &RangeKey) -> String {
        match key.ends {
            RangeEnds::Between => format!("0 ≤ {} < …", key.name),
            RangeEnds::Below => format!("{} < …", key.name),
            RangeEnds::Above => format!("{} > …", key.name),
        }
    }

    /// How far `g` is from the range with the numbers of `answer` (relative, on the
    /// scale of its boundary): the larger of its ends' errors, infinite where an end is
    /// missing or one is there that the range has not.
    fn range_error(&self, key: &RangeKey, answer: &Answer, g: &RangeGiven) -> f64 {
        let Some((lower, boundary)) = self.range_numbers(key, answer) else {
            return f64::INFINITY;
        };
        let scale = boundary.abs().max(f64::MIN_POSITIVE);
        let rel = |x: f64, e: f64| (x - e).abs() / e.abs().max(scale);
        let end = |given: Option<Bound>, want: Option<f64>| match (given, want) {
            (Some((x, _)), Some(e)) => rel(x, e),
            (None, None) => 0.0,
            _ => f64::INFINITY,
        };
        match key.ends {
            RangeEnds::Between => end(g.lower, lower).max(end(g.upper, Some(boundary))),
            // Below a boundary: from 0, said or not.
            RangeEnds::Below => {
                let from = match g.lower {
                    None => 0.0,
                    Some((x, _)) => rel(x, 0.0),
                };
                from.max(end(g.upper, Some(boundary)))
            }
            RangeEnds::Above => end(g.lower, Some(boundary)).max(end(g.upper, None)),
        }
    }

    /// Why the boundary is written one way: "b = 3600 itself is the boundary and not in
    /// the range, so 0 ≤ b < 3600 kg/s is exact".
    fn end_note(&self, key: &RangeKey, boundary: f64) -> String {
        let (b, shown) = (format::num(boundary), self.range_text(key));
        if key.boundary_included {
            format!(
                "{} = {b} itself belongs to the range, so {shown} is exact",
                key.name
            )
        } else {
            format!(
                "{} = {b} itself is the boundary and not in the range, so {shown} is exact",
                key.name
            )
        }
    }

    /// For a range typed with its boundary right but written the other way (`b ≤ 3600`
    /// for `b < 3600`), what the exact end is and whether it was marked: for a mark
    /// sheet's words. None otherwise.
    pub fn range_remark(&self, input: &str) -> Option<String> {
        let key = self.range.as_ref()?;
        let g = self.given_range(input)?.ok()?;
        let (_, boundary) = self.range_numbers(key, &self.answer)?;
        let end = match key.ends {
            RangeEnds::Between | RangeEnds::Below => g.upper,
            RangeEnds::Above => g.lower,
        }?;
        let written = end.1?;
        let near = (end.0 - boundary).abs() <= self.tolerance * boundary.abs();
        (near && written == key.boundary_included).then(|| {
            let note = self.end_note(key, boundary);
            if key.strict {
                format!("The boundary: {note}, and this question wants it so.")
            } else {
                format!("The boundary: {note}; either is marked right.")
            }
        })
    }

    /// Marks a range typed for this question's range `key`.
    pub(super) fn check_range(&self, key: &RangeKey, g: &RangeGiven) -> Mark {
        let echo = format!("Read as {}.", g.read_as);
        let mark =
            |verdict: Verdict, misconception: Option<Misconception>, feedback: String| Mark {
                verdict,
                correct: verdict == Verdict::Right,
                misconception,
                read_as: g.read_as.clone(),
                feedback,
            };
        let shown = self.range_text(key);
        let Some((_, boundary)) = self.range_numbers(key, &self.answer) else {
            return mark(Verdict::Wrong, None, format!("{echo} Not right."));
        };
        let tol = self.tolerance;
        if let (Some((lo, _)), Some((hi, _))) = (g.lower, g.upper)
            && lo > hi
        {
            return mark(
                Verdict::Wrong,
                None,
                format!(
                    "{echo} Not right: that range is empty, its lower end {} above its upper end {}. The answer: {shown}.",
                    num(lo),
                    num(hi)
                ),
            );
        }
        let error = self.range_error(key, &self.answer, g);
        // The boundary's end as typed, and whether it is written the exact way.
        let at_boundary = match key.ends {
            RangeEnds::Between | RangeEnds::Below => g.upper,
            RangeEnds::Above => g.lower,
        };
        let exact_end = at_boundary
            .and_then(|(_, strict)| strict)
            .is_none_or(|strict| strict != key.boundary_included);
        let end_note = self.end_note(key, boundary);
        if error <= tol {
            if exact_end {
                return mark(Verdict::Right, None, format!("{echo} Right: {shown}."));
            }
            if key.strict {
                return mark(
                    Verdict::Wrong,
                    None,
                    format!("{echo} Not right: {end_note}, and this question wants it so."),
                );
            }
            return mark(
                Verdict::Right,
                None,
                format!("{echo} Right ({end_note}; either is marked right)."),
            );
        }
        // The upper end right and no lower end: half the range.
        if key.ends == RangeEnds::Between
            && g.lower.is_none()
            && g.upper
                .is_some_and(|(x, _)| (x - boundary).abs() <= tol * boundary.abs())
        {
            return mark(
                Verdict::Wrong,
                None,
                format!(
                    "{echo} Not the whole range: its lower end is missing ({} cannot be negative, and {} = 0 oscillates for ever). The answer: {shown}.",
                    key.name, key.name
                ),
            );
        }
        let scale = boundary.abs().max(f64::MIN_POSITIVE);
        let near = |x: f64| (x - boundary).abs() <= tol * scale;
        let reversed = match key.ends {
            RangeEnds::Between | RangeEnds::Below => {
                g.upper.is_none() && g.lower.is_some_and(|(x, _)| near(x))
            }
            RangeEnds::Above => {
                g.lower.is_none_or(|(x, _)| x.abs() <= tol * scale)
                    && g.upper.is_some_and(|(x, _)| near(x))
            }
        };
        if reversed {
            let m = Misconception::RangeReversed;
            return mark(
                Verdict::Wrong,
                Some(m),
                format!(
                    "{echo} Not right: the boundary is right but the range is on its other side. {} The answer: {shown}. See {}.",
                    m.explanation(),
                    self.lesson_for(m)
                ),
            );
        }
        // A trap's boundary, on the right side (with the lower end left out or not).
        let boundary_error = |answer: &Answer| -> f64 {
            let Some((_, t)) = self.range_numbers(key, answer) else {
                return f64::INFINITY;
            };
            let lower_ok = g.lower.is_none_or(|(x, _)| x.abs() <= tol * t.abs());
            match (key.ends, at_boundary) {
                (RangeEnds::Between | RangeEnds::Below, Some((x, _))) if lower_ok => {
                    (x - t).abs() / t.abs().max(f64::MIN_POSITIVE)
                }
                (RangeEnds::Above, Some((x, _))) if g.upper.is_none() => {
                    (x - t).abs() / t.abs().max(f64::MIN_POSITIVE)
                }
                _ => f64::INFINITY,
            }
        };
        for trap in &self.traps {
            if boundary_error(&trap.answer) <= tol {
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
        }
        if error <= CLOSE_TOLERANCE {
            return mark(
                Verdict::Close,
                None,
                format!("{echo} {}", super::mark::CLOSE_NOTE),
            );
        }
        mark(Verdict::Wrong, None, format!("{echo} Not right."))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Params;
    use crate::practice::answer::UnitKind;
    use crate::practice::question::{Drive, TOLERANCE, Topic};

    /// A question whose answer is one boundary, 5400 kg/s, with the range on `side`.
    fn boundary(ends: RangeEnds, included: bool, strict: bool) -> Question {
        Question {
            topic: Topic::CriticalDamping,
            prompt: String::new(),
            params: Params::airplane_w(),
            drive: Drive::Cos,
            units: &[UnitKind::Damping],
            answer: Answer::Numbers(vec![5400.0]),
            tolerance: TOLERANCE,
            hints: Vec::new(),
            solution: String::new(),
            traps: Vec::new(),
            shape: None,
            range: Some(RangeKey {
                name: "b",
                ends,
                boundary_included: included,
                strict,
            }),
        }
    }

    fn verdict(q: &Question, input: &str) -> (Verdict, Option<Misconception>) {
        let m = q.check(input).unwrap_or_else(|e| panic!("{input}: {e}"));
        (m.verdict, m.misconception)
    }

    #[test]
    fn a_boundary_is_marked_by_its_side_and_the_number_alone_still_counts() {
        let below = boundary(RangeEnds::Below, false, false);
        for right in [
            "b < 5400",
            "0 ≤ b < 5400",
            "b less than 5400 kg/s",
            "5400",
            "b ≤ 5400",
        ] {
            assert_eq!(verdict(&below, right), (Verdict::Right, None), "{right}");
        }
        assert_eq!(
            verdict(&below, "b > 5400"),
            (Verdict::Wrong, Some(Misconception::RangeReversed))
        );
        // A lower end above 0 leaves out part of the range.
        assert_eq!(verdict(&below, "1000 < b < 5400").0, Verdict::Wrong);
        assert_eq!(verdict(&below, "b < 5450").0, Verdict::Close);
        let strict = boundary(RangeEnds::Below, false, true);
        assert_eq!(verdict(&strict, "b < 5400").0, Verdict::Right);
        let m = strict.check("b ≤ 5400").unwrap();
        assert_eq!(m.verdict, Verdict::Wrong, "{}", m.feedback);
        assert!(
            m.feedback.contains("b < 5400 kg/s is exact"),
            "{}",
            m.feedback
        );
        // Never passing through equilibrium: from critical damping up, the boundary in.
        let above = boundary(RangeEnds::Above, true, false);
        for right in ["b ≥ 5400", "b > 5400", "[5400, ∞)", "b at least 5400"] {
            assert_eq!(verdict(&above, right), (Verdict::Right, None), "{right}");
        }
        let m = above.check("b > 5400").unwrap();
        assert!(
            m.feedback.contains("belongs to the range"),
            "{}",
            m.feedback
        );
        assert_eq!(
            verdict(&above, "b < 5400"),
            (Verdict::Wrong, Some(Misconception::RangeReversed))
        );
        assert_eq!(verdict(&above, "5400 ≤ b ≤ 9000").0, Verdict::Wrong);
    }
}
