//! Reading a whole answer: values with units and labels, a case, or a function of t.

use super::error::{FORMS, FUNCTION_FORMS, ParseError};
use super::expr::{ComplexEnv, Env, Expr, Item, Parser, eval, eval_complex, show};
use super::key::Category;
use super::lex::{Lexing, T, lex};
use super::reason::{Reason, verdict_with_reason};
use super::units::Unit;
use super::words::{WordMatch, word};
use num_complex::Complex64;

/// Longest answer read; anything longer is refused before parsing.
pub const MAX_INPUT_CHARS: usize = 400;

/// What a student typed, once read (the numbers in SI units and radians).
#[derive(Debug, Clone, PartialEq)]
pub enum Typed {
    /// One or more values (complex in general; most are real).
    Values(Vec<Complex64>),
    Word(Category),
}

/// How an answer is read: as values (numbers, roots, a case) or as one function of t.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Form {
    #[default]
    Values,
    /// One expression in t, with free constants allowed (the marker decides whether the
    /// question takes them).
    Function,
}

/// One value as read: in SI units and radians, with the unit and label it was typed with.
#[derive(Debug, Clone, PartialEq)]
pub struct Value {
    /// In SI units and radians.
    pub value: Complex64,
    /// The number as typed, in the unit typed (69.4 for `69.4°`, 35.4 for `35.4 cm`).
    pub typed: Complex64,
    pub unit: Option<Unit>,
    pub label: Option<String>,
    /// Its significant figures, where it was typed as one number (`2.63`: 3); None for an
    /// expression (`sqrt(7)` is exact).
    pub figures: Option<u8>,
}

/// An answer read in full.
#[derive(Debug, Clone, PartialEq)]
pub enum Reading {
    Word(Category),
    /// A case (or `none`) with the reason given for it: `underdamped, since b² < 4mk`.
    Reasoned(Category, Reason),
    Values(Vec<Value>),
    Function(Function),
}

/// A function of t typed by a student, with its free constants.
#[derive(Debug, Clone, PartialEq)]
pub struct Function {
    expr: Expr,
    /// The free constants in the order they first appear (`A`, `B`, `c1` …).
    pub constants: Vec<String>,
    /// Whether t appears at all.
    pub uses_t: bool,
    /// A unit typed after the expression, if any.
    pub unit: Option<Unit>,
}

impl Function {
    /// The value at time `t` with complex constants, in SI units; `Err` where it has no
    /// finite value. A complex value is allowed (`A e^((−1 + 2.83i)t)` with A complex).
    pub fn at_complex(&self, t: f64, constants: &[Complex64]) -> Result<Complex64, ParseError> {
        let env = ComplexEnv { t, constants };
        let z = eval_complex(&self.expr, &env)? * self.unit.map_or(1.0, |u| u.factor);
        if z.re.is_finite() && z.im.is_finite() {
            Ok(z)
        } else {
            Err(ParseError::new(format!(
                "your expression has no finite value at t = {} s",
                crate::format::sig(t, 4)
            )))
        }
    }

    /// The value at time `t` with the free constants set to `constants` (missing ones are
    /// 0), in SI units; `Err` where the expression has no finite real value.
    pub fn at(&self, t: f64, constants: &[f64]) -> Result<f64, ParseError> {
        let env = Env {
            t,
            constants,
            pm: 1.0,
        };
        let z = eval(&self.expr, &env)?;
        let factor = self.unit.map_or(1.0, |u| u.factor);
        let z = z * factor;
        if !(z.re.is_finite() && z.im.is_finite()) {
            return Err(ParseError::new(format!(
                "your expression has no finite value at t = {} s",
                crate::format::sig(t, 4)
            )));
        }
        if z.im.abs() > 1e-9 * z.re.abs().max(1e-12) {
            return Err(ParseError::new(format!(
                "your expression is not a real number at t = {} s (it has an i in it)",
                crate::format::sig(t, 4)
            )));
        }
        Ok(z.re)
    }

    /// The expression as it was read, written out again: `0.354·cos(2.65t − 1.21)`.
    pub fn text(&self) -> String {
        let mut s = show(&self.expr, &self.constants);
        if let Some(u) = self.unit {
            s.push(' ');
            s.push_str(u.shown);
        }
        s
    }
}

/// Reads an answer as values or a word. Never panics.
pub fn parse(input: &str) -> Result<Typed, ParseError> {
    match read(input, Form::Values)? {
        Reading::Word(c) | Reading::Reasoned(c, _) => Ok(Typed::Word(c)),
        Reading::Values(v) => Ok(Typed::Values(v.into_iter().map(|v| v.value).collect())),
        Reading::Function(_) => Err(ParseError::new(format!(
            "could not read that answer: {FORMS}"
        ))),
    }
}

/// Reads an answer in `form`. Never panics.
pub fn read(input: &str, form: Form) -> Result<Reading, ParseError> {
    read_as(input, form, false).map(|(r, _)| r)
}

/// Reads an answer with a comma or a space between groups of three digits taken as a
/// thousands separator (`3,600`, `3 600`): the reading, and the numbers so grouped as
/// typed. None when no number was grouped, or the text cannot be read that way.
pub fn read_grouped(input: &str, form: Form) -> Option<(Reading, Vec<String>)> {
    read_as(input, form, true)
        .ok()
        .filter(|(_, grouped)| !grouped.is_empty())
}

fn read_as(input: &str, form: Form, thousands: bool) -> Result<(Reading, Vec<String>), ParseError> {
    let forms = match form {
        Form::Values => FORMS,
        Form::Function => FUNCTION_FORMS,
    };
    let text = input.trim();
    if text.is_empty() {
        return Err(ParseError::new(format!("nothing typed: {forms}")));
    }
    if text.chars().count() > MAX_INPUT_CHARS {
        return Err(ParseError::new(format!(
            "that answer is longer than {MAX_INPUT_CHARS} characters: {forms}"
        )));
    }
    if let Some(c) = text.chars().find(|&c| crate::text::acts(c)) {
        // Shown, not dropped: a pasted escape sequence or a right-to-left override is
        // named, so the student sees why the answer reads other than it looks.
        return Err(ParseError::new(format!(
            "'{}' holds the control character {}, which no answer uses: type the answer \
             again without it",
            crate::text::values::cut(text),
            crate::text::shown(c)
        )));
    }
    match word(text) {
        WordMatch::One(c) => return Ok((Reading::Word(c), Vec::new())),
        WordMatch::Ambiguous(names) => {
            return Err(ParseError::new(format!(
                "'{text}' could mean {}: type a few more letters",
                names.join(" or ")
            )));
        }
        WordMatch::NoWord => {}
    }
    // A case with its reason, before or after it.
    if form == Form::Values
        && let Some((c, reason)) = verdict_with_reason(text)
    {
        return Ok((Reading::Reasoned(c, reason), Vec::new()));
    }
    let function = form == Form::Function;
    let lexed = lex(
        text,
        Lexing {
            function,
            thousands,
            ..Lexing::default()
        },
    )?;
    let grouped = lexed.grouped;
    let tokens = lexed.tokens;
    let split_signs = !function && !tokens.iter().any(|t| t.t == T::Comma);
    let mut parser = Parser {
        tokens,
        pos: 0,
        depth: 0,
        function,
        split_signs,
        constants: Vec::new(),
        uses_t: false,
    };
    let items = parser.list()?;
    if function {
        let [item] = <[Item; 1]>::try_from(items).map_err(|items| {
            ParseError::new(format!(
                "an answer that is a function of t is one expression, not {} (no commas): {FUNCTION_FORMS}",
                items.len()
            ))
        })?;
        if item.plus_minus > 0 {
            return Err(ParseError::new(
                "a function of t has one value: leave out the ±",
            ));
        }
        let f = Function {
            expr: item.expr,
            constants: parser.constants,
            uses_t: parser.uses_t,
            unit: item.unit,
        };
        // Read once at a typical time so that a slip (1/0, ln 0) is named at once.
        let ones = vec![Complex64::new(1.0, 0.0); f.constants.len()];
        f.at_complex(0.7, &ones)?;
        return Ok((Reading::Function(f), grouped));
    }
    check_places(&items)?;
    let mut values = Vec::new();
    for item in items {
        if item.plus_minus > 1 {
            return Err(ParseError::new(
                "write one ± per value (a ± b gives the two values a + b and a − b)",
            ));
        }
        let signs: &[f64] = if item.plus_minus == 1 {
            &[1.0, -1.0]
        } else {
            &[1.0]
        };
        let angle = angle_unit(&item.expr);
        for &pm in signs {
            let env = Env {
                t: 0.0,
                constants: &[],
                pm,
            };
            let z = eval(&item.expr, &env)?;
            let (value, typed, unit) = match (item.unit, angle) {
                (Some(u), _) => (z * u.factor, z, Some(u)),
                (None, Some(u)) => (z, z / u.factor, Some(u)),
                (None, None) => (z, z, None),
            };
            if !(value.re.is_finite() && value.im.is_finite()) {
                return Err(ParseError::new(
                    "that expression has no finite value (a division by zero?)",
                ));
            }
            values.push(Value {
                value,
                typed,
                unit,
                label: item.label.clone(),
                figures: item.figures,
            });
        }
    }
    Ok((Reading::Values(values), grouped))
}

/// The angle unit of a value typed as `69.4°` or `1.21 rad`: the unit of its outermost
/// term, where the whole value is one angle (not `cos(30°)`).
fn angle_unit(e: &Expr) -> Option<Unit> {
    match e {
        Expr::Scale(_, u) => Some(*u),
        Expr::Neg(a) => angle_unit(a),
        Expr::PlusMinus(a, b) | Expr::Add(a, b) | Expr::Sub(a, b) => {
            angle_unit(a).or_else(|| angle_unit(b))
        }
        _ => None,
    }
}

/// Labels that fix a value's place in a two-value answer: (label, place).
const PLACED_LABELS: &[(&str, usize)] = &[
    ("c1", 0),
    ("c2", 1),
    ("C1", 0),
    ("C2", 1),
    ("r1", 0),
    ("r2", 1),
    ("A", 0),
    ("ω", 1),
    ("w", 1),
    ("omega", 1),
];

/// A label that names a place (c1 first, c2 second, …) must be in that place, so that a
/// value is never read into the wrong slot.
fn check_places(items: &[Item]) -> Result<(), ParseError> {
    if items.len() != 2 {
        return Ok(());
    }
    for (place, item) in items.iter().enumerate() {
        let Some(name) = &item.label else { continue };
        if let Some(&(_, want)) = PLACED_LABELS.iter().find(|(l, _)| l == name)
            && want != place
        {
            let order = if want == 0 { "first" } else { "second" };
            return Err(ParseError::new(format!(
                "{name} goes {order}: write the values in the order the question asks for"
            )));
        }
    }
    Ok(())
}
#[cfg(test)]
mod tests {
    use super::*;
    use crate::practice::answer::{Dimension, UnitKind};
    use std::f64::consts::PI;

    fn one(s: &str) -> Complex64 {
        match parse(s) {
            Ok(Typed::Values(v)) if v.len() == 1 => v[0],
            other => panic!("{s}: {other:?}"),
        }
    }

    fn near(a: Complex64, re: f64, im: f64) -> bool {
        (a.re - re).abs() < 1e-12 && (a.im - im).abs() < 1e-12
    }

    #[test]
    fn numbers_and_expressions() {
        assert!(near(one("2.6458"), 2.6458, 0.0));
        assert!(near(one("sqrt(7)"), 7f64.sqrt(), 0.0));
        assert!(near(one("1/sqrt(8)"), 1.0 / 8f64.sqrt(), 0.0));
        assert!(near(one("pi/2"), PI / 2.0, 0.0));
        assert!(near(one("69.3deg"), 69.3f64.to_radians(), 0.0));
        assert!(near(one("69.3°"), 69.3f64.to_radians(), 0.0));
        assert!(near(one("-1 + 2.83i"), -1.0, 2.83));
        assert!(near(one("2^3^2"), 512.0, 0.0));
        assert!(near(one("-2^2"), -4.0, 0.0));
        assert!(near(one("2pi"), 2.0 * PI, 0.0));
        assert!(near(one("1/2pi"), PI / 2.0, 0.0));
        assert!(near(one("2√7"), 2.0 * 7f64.sqrt(), 0.0));
        assert!(near(one("√(7)/2"), 7f64.sqrt() / 2.0, 0.0));
        assert!(near(one("3e-2"), 0.03, 0.0));
        assert!(near(one("2e"), 2.0 * std::f64::consts::E, 0.0));
        assert!(near(one("e^2"), std::f64::consts::E.powi(2), 0.0));
        assert!(near(one("isqrt(8)"), 0.0, 8f64.sqrt()));
        assert!(near(one("sqrt(-8)"), 0.0, 8f64.sqrt()));
        assert!(near(one("arctan(sqrt 7)"), 7f64.sqrt().atan(), 0.0));
        assert!(near(one("atan2(2, -2)"), 0.75 * PI, 0.0));
        assert!(near(one("(1 + 2) * 3 − 1"), 8.0, 0.0));
        assert!(near(one(".5"), 0.5, 0.0));
    }

    /// An answer written the way the worked solution writes it reads as its numbers; a
    /// label in the wrong place is refused with a reason, never misread.
    #[test]
    fn labels_are_read_past_and_misplaced_ones_refused() {
        let Ok(Typed::Values(v)) = parse("c1=0.1128, c2=-1.58") else {
            panic!()
        };
        assert!(near(v[0], 0.1128, 0.0) && near(v[1], -1.58, 0.0));
        let Ok(Typed::Values(v)) = parse("r1 = -1 + 2.83i, r2 = -1 - 2.83i") else {
            panic!()
        };
        assert!(near(v[0], -1.0, 2.83) && near(v[1], -1.0, -2.83));
        assert!(near(one("ω0 = sqrt(7)"), 7f64.sqrt(), 0.0));
        assert!(near(one("atan2(2, -2)"), 0.75 * PI, 0.0));
        let e = parse("ω = 5, A = 0.3").unwrap_err().to_string();
        assert!(e.contains("goes second"), "{e}");
        let e = parse("c2 = 1, c1 = 2").unwrap_err().to_string();
        assert!(e.contains("goes second"), "{e}");
        assert!(parse("1 = 2").is_err());
        assert!(parse("x = y = 2").is_err());
        // Without commas: labels and spaced numbers separate values.
        let Ok(Typed::Values(v)) = parse("c1=-0.5 c2=-0.125") else {
            panic!()
        };
        assert!(near(v[0], -0.5, 0.0) && near(v[1], -0.125, 0.0), "{v:?}");
        let Ok(Typed::Values(v)) = parse("0.354 m 2.65 rad/s") else {
            panic!()
        };
        assert!(near(v[0], 0.354, 0.0) && near(v[1], 2.65, 0.0), "{v:?}");
    }

    #[test]
    fn units_are_read_and_converted() {
        let unit = |s: &str| match read(s, Form::Values) {
            Ok(Reading::Values(v)) if v.len() == 1 => (v[0].value.re, v[0].unit),
            other => panic!("{s}: {other:?}"),
        };
        for (s, want, dim) in [
            ("2.65 rad/s", 2.65, Dimension::AngularFrequency),
            ("2.65rad s^-1", 2.65, Dimension::AngularFrequency),
            ("2.65 s^-1", 2.65, Dimension::PerSecond),
            ("2.65 s⁻¹", 2.65, Dimension::PerSecond),
            ("2.65/s", 2.65, Dimension::PerSecond),
            ("2.65 1/s", 2.65, Dimension::PerSecond),
            ("0.354 m", 0.354, Dimension::Length),
            ("35.4 cm", 0.354, Dimension::Length),
            ("354 mm", 0.354, Dimension::Length),
            ("540 kg/s", 540.0, Dimension::Damping),
            ("540 N s/m", 540.0, Dimension::Damping),
            ("540 Ns/m", 540.0, Dimension::Damping),
            ("0.5 J", 0.5, Dimension::Energy),
            ("2 W", 2.0, Dimension::Power),
            ("0.42 Hz", 0.42, Dimension::Hertz),
            ("2.4 s", 2.4, Dimension::Time),
            ("2400 ms", 2.4, Dimension::Time),
            ("1.21 rad", 1.21, Dimension::Angle),
        ] {
            let (v, u) = unit(s);
            assert!((v - want).abs() < 1e-12, "{s}: {v}");
            assert_eq!(u.map(|u| u.dimension), Some(dim), "{s}");
        }
        let (v, u) = unit("69.4°");
        assert!((v - 69.4f64.to_radians()).abs() < 1e-12);
        assert_eq!(u.map(|u| u.shown), Some("°"));
        // Which units each kind of answer takes.
        assert!(UnitKind::AngularFrequency.accepts(Dimension::PerSecond));
        assert!(!UnitKind::AngularFrequency.accepts(Dimension::Hertz));
        assert!(UnitKind::Frequency.accepts(Dimension::Hertz));
        assert!(!UnitKind::Frequency.accepts(Dimension::AngularFrequency));
        for d in [Dimension::Damping, Dimension::Mass, Dimension::Stiffness] {
            assert!(UnitKind::Coefficient.accepts(d));
        }
        assert!(!UnitKind::Coefficient.accepts(Dimension::Length));
        assert!(!UnitKind::Number.accepts(Dimension::Length));
        // The unit must follow a value; spelt out, it is the same unit.
        assert!(parse("m").is_err());
        assert!(parse("metres").is_err());
        assert_eq!(unit("3 meters").1.map(|u| u.shown), Some("m"));
        assert_eq!(unit("14.8º").1.map(|u| u.shown), Some("°"));
    }

    #[test]
    fn a_number_too_large_says_so() {
        let e = parse("1e400").unwrap_err().to_string();
        assert!(e.contains("too large"), "{e}");
    }

    #[test]
    fn several_values() {
        let Ok(Typed::Values(v)) = parse("-1+2.83i, -1-2.83i") else {
            panic!()
        };
        assert_eq!(v.len(), 2);
        assert!(near(v[1], -1.0, -2.83));
        for s in [
            "-1 ± 2.83i",
            "-1 +- 2.83i",
            "-1 +/- 2.83i",
            "-1 ± sqrt(-8.0089)",
        ] {
            let Ok(Typed::Values(v)) = parse(s) else {
                panic!("{s}")
            };
            assert_eq!(v.len(), 2, "{s}");
            assert!((v[0] - Complex64::new(-1.0, 2.83)).norm() < 1e-4, "{s}");
            assert!((v[1] - Complex64::new(-1.0, -2.83)).norm() < 1e-4, "{s}");
        }
        let Ok(Typed::Values(v)) = parse("±3i") else {
            panic!()
        };
        assert!(near(v[0], 0.0, 3.0) && near(v[1], 0.0, -3.0));
    }

    #[test]
    fn words_and_prefixes() {
        let w = |s: &str| match parse(s) {
            Ok(Typed::Word(c)) => c,
            other => panic!("{s}: {other:?}"),
        };
        assert_eq!(w("underdamped"), Category::Underdamped);
        assert_eq!(w("Under"), Category::Underdamped);
        assert_eq!(w("crit"), Category::CriticallyDamped);
        assert_eq!(w("critically damped"), Category::CriticallyDamped);
        assert_eq!(w("critically_damped"), Category::CriticallyDamped);
        assert_eq!(w("over"), Category::Overdamped);
        assert_eq!(w("unda"), Category::Undamped);
        assert_eq!(w("none"), Category::None);
        assert_eq!(w("No peak"), Category::None);
        for s in ["un", "und"] {
            let err = parse(s).unwrap_err();
            assert!(err.message.contains("undamped or underdamped"), "{err}");
        }
    }

    #[test]
    fn garbage_says_what_form_is_expected() {
        for s in [
            "", "   ", "abc", "2 +", "(2", "2)", "1.2.3", "sqrt(", "*3", "5 % 2", "1/0", "deg",
            "0^-1", "ln(0)", ",", "2,,3",
        ] {
            let err = parse(s).unwrap_err();
            assert!(!err.message.is_empty(), "{s}");
        }
        assert!(parse("abc").unwrap_err().message.contains("sqrt"));
        assert!(parse("2 +").unwrap_err().message.contains("2.646"));
        assert!(parse(&"(".repeat(1000)).is_err());
        assert!(parse(&format!("{}1", "(".repeat(200))).is_err());
        assert!(parse(&"-".repeat(300)).is_err());
        assert!(parse(&format!("{}1{}", "(".repeat(40), ")".repeat(40))).is_ok());
    }
}

#[cfg(test)]
mod function_tests {
    use super::*;

    fn f(s: &str) -> Function {
        match read(s, Form::Function) {
            Ok(Reading::Function(f)) => f,
            other => panic!("{s}: {other:?}"),
        }
    }

    #[test]
    fn functions_of_t_in_exam_notation() {
        type Case = (&'static str, fn(f64) -> f64);
        let cases: &[Case] = &[
            ("2sin t − cos t", |t| 2.0 * t.sin() - t.cos()),
            ("13 sin(t − 0.395)", |t| 13.0 * (t - 0.395).sin()),
            ("t sin(3t)/6", |t| t * (3.0 * t).sin() / 6.0),
            ("sin 2t", |t| (2.0 * t).sin()),
            ("sin t cos t", |t| t.sin() * t.cos()),
            ("e^-2t", |t| (-2.0 * t).exp()),
            ("x(t) = 0.354cos(2.65t - 1.21)", |t| {
                0.354 * (2.65 * t - 1.21).cos()
            }),
            ("te^(-t)", |t| t * (-t).exp()),
            ("te^{-t}", |t| t * (-t).exp()),
            ("exp(-t)cos(2.83t)", |t| (-t).exp() * (2.83 * t).cos()),
        ];
        for &(s, want) in cases {
            let g = f(s);
            assert!(g.constants.is_empty(), "{s}");
            for t in [0.0, 0.3, 1.7, 4.0] {
                let got = g.at(t, &[]).unwrap();
                assert!(
                    (got - want(t)).abs() < 1e-12,
                    "{s} at {t}: {got} vs {}",
                    want(t)
                );
            }
        }
    }

    #[test]
    fn free_constants_are_found_in_order() {
        let g = f("e^(-t)(A cos(2.83t) + B sin(2.83t)) + 0.354cos(2.65t - 1.21)");
        assert_eq!(g.constants, ["A", "B"]);
        let t: f64 = 0.8;
        let want = (-t).exp() * (2.0 * (2.83 * t).cos() + 3.0 * (2.83 * t).sin())
            + 0.354 * (2.65 * t - 1.21).cos();
        assert!((g.at(t, &[2.0, 3.0]).unwrap() - want).abs() < 1e-12);
        assert_eq!(f("c1 e^(-t) + c2 t e^(-t)").constants, ["c1", "c2"]);
        assert_eq!(f("C1cos(3t)+C2sin(3t)").constants, ["C1", "C2"]);
        assert_eq!(f("Acos(t)").constants, ["A"]);
        assert!(f("Cos(t)").constants.is_empty());
    }

    #[test]
    fn the_expression_is_written_back_as_read() {
        assert_eq!(f("0.354cos(2.65t - 1.21)").text(), "0.354cos(2.65t − 1.21)");
        assert_eq!(f("2sin t − cos t").text(), "2sin(t) − cos(t)");
        assert_eq!(f("e^(-t)*(A cos(2.83t))").text(), "e^(−t)·(A·cos(2.83t))");
    }

    #[test]
    fn slips_in_functions_are_named() {
        assert!(read("2 + ", Form::Function).is_err());
        assert!(read("sin(t", Form::Function).is_err());
        assert!(read("1, 2", Form::Function).is_err());
        assert!(read("1 ± t", Form::Function).is_err());
        assert!(read("cos(ωt)", Form::Function).is_err());
        // t is not a number.
        assert!(parse("2t").is_err());
    }
}
