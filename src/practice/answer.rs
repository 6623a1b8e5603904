//! Reading what a student types.
//!
//! Accepted forms (spaces anywhere; names in any case, units as written):
//! - numbers `2.6458`, `.5`, `3e-2`; constants `pi` (`π`), `e`, `i` (or `j`, the imaginary unit);
//! - `+ - * / ^ ( )` (`[ ]` and `{ }` as brackets too), implicit products (`2pi`, `2.83i`, `2 sqrt(7)`, `2√7`), left to
//!   right, so `1/2pi` is π/2; `−`, `×`, `·` and `÷` work too;
//! - functions `sqrt` (`√`), `atan`/`arctan`, `atan2(y, x)`, `sin`, `cos`, `tan`, `exp`,
//!   `ln`, `abs`; `sqrt` of a negative number is imaginary, so `-1 ± sqrt(-8)` is a pair;
//!   without brackets a function takes the product right after it: `sin 2t` is sin(2t),
//!   `sin t cos t` is sin(t)·cos(t); likewise `e^-2t` is e^(−2t);
//! - a unit after a value: `2.65 rad/s`, `2.65 s^-1` (`s⁻¹`, `/s`, `1/s`), `0.354 m`, `35.4 cm`,
//!   `354 mm`, `69.4deg` (`°`, `degrees`), `1.21 rad`, `540 kg/s` (`N s/m`), `0.5 J`, `2 W`,
//!   `0.42 Hz`, `2.4 s`, `900 kg`, `8100 N/m`, `1800 N`, `0.1 m/s`; angles are radians
//!   unless marked in degrees. Which units an answer takes is its [`UnitKind`]: a unit of
//!   another kind (`Hz` for an angular frequency) is refused with the reason;
//! - several values separated by `,`, `;` or spaces (`0.354 m 2.65 rad/s`: a number after
//!   a space starts a new value, and so does `-` written against a number after a space
//!   when there is no comma: `-0.125 -0.354`, but `2 - 1` is 1), each with an optional label (`c1=-0.5 c2=-0.125`,
//!   `A = 0.354, ω = 2.65`); a label that names a place (c1, c2, r1, r2, A, ω) must be in
//!   that place;
//! - `a ± b` (also `+-`, `+/-`) for the two values a + b and a − b, also inside brackets:
//!   `(-4 ± sqrt(16-144))/4`; one ± per value;
//! - a damping case by name or by a prefix of at least two letters that fits only one name
//!   (`under`, `crit`, `over`, `unda`; `un` and `und` are ambiguous and refused), in the
//!   A-level wording too (`light damping`, `heavy damping`, `critical damping`, `light`,
//!   `heavy`), and `none` (or `no`, `no peak`) where a quantity does not exist;
//! - for an answer that is a function of t ([`Form::Function`]): one expression in `t`,
//!   optionally labelled (`x(t) =`, `x_p =`), e.g. `2sin t − cos t`, `13 sin(t − 0.395)`,
//!   `t sin(3t)/6`, `e^(-t)(A cos(2.83t) + B sin(2.83t)) + 0.354cos(2.65t - 1.21)`, with
//!   free constants `A`–`D`, `c1`, `c2`, `C1`, `C2`, `k1`, `k2` (a letter, with digits
//!   for c and k) where the question allows them.
//!
//! Parsing never panics and is bounded: at most [`MAX_INPUT_CHARS`] characters and a
//! nesting depth of 128; anything it cannot read comes back as a [`ParseError`] that says
//! which form was expected, and such input is not counted as an attempt.
//!
//! A topic says which units its answer takes with `Topic::units` (one [`UnitKind`] per
//! value, the last repeated), a small match in `question.rs`; a new quantity needs a
//! [`UnitKind`] here only if none of the existing ones fits (a kind is a name, the units
//! it accepts in [`UnitKind::accepts`], and its words for messages). A topic whose
//! questions ask for different quantities takes a kind that accepts each of them, as
//! [`UnitKind::Coefficient`] does for b, m or k.

use num_complex::Complex64;
use serde::{Serialize, Serializer};
use std::f64::consts::PI;
use std::fmt;

/// Longest answer read; anything longer is refused before parsing.
pub const MAX_INPUT_CHARS: usize = 400;
/// Deepest nesting of brackets, signs and powers accepted.
const MAX_DEPTH: usize = 128;

/// A categorical answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Category {
    Undamped,
    Underdamped,
    CriticallyDamped,
    Overdamped,
    /// The quantity does not exist for these parameters (no peak, no oscillation).
    None,
}

impl Category {
    pub const ALL: [Category; 5] = [
        Category::Undamped,
        Category::Underdamped,
        Category::CriticallyDamped,
        Category::Overdamped,
        Category::None,
    ];

    /// The machine name used in JSON: `critically_damped`, `none`.
    pub fn id(self) -> &'static str {
        match self {
            Category::Undamped => "undamped",
            Category::Underdamped => "underdamped",
            Category::CriticallyDamped => "critically_damped",
            Category::Overdamped => "overdamped",
            Category::None => "none",
        }
    }

    /// The words a student reads.
    pub fn label(self) -> &'static str {
        match self {
            Category::CriticallyDamped => "critically damped",
            other => other.id(),
        }
    }

    pub fn from_case(case: crate::model::DampingCase) -> Category {
        use crate::model::DampingCase as D;
        match case {
            D::Undamped => Category::Undamped,
            D::Underdamped => Category::Underdamped,
            D::CriticallyDamped => Category::CriticallyDamped,
            D::Overdamped => Category::Overdamped,
        }
    }

    pub fn is_case(self) -> bool {
        self != Category::None
    }
}

/// The expected answer of a question: numbers in SI units and radians, or a category.
/// Serialises as a JSON array of numbers or as the category's id string.
#[derive(Debug, Clone, PartialEq)]
pub enum Answer {
    Numbers(Vec<f64>),
    Category(Category),
    /// A function of t, typed as an expression (`x_p(t)`, `X(t)`).
    Expression(ExpressionAnswer),
}

/// The expected answer of a question that asks for a function of t.
///
/// The answer is judged on samples: the student's expression is evaluated at `times` and
/// compared with `values`. Where the question allows arbitrary constants (a general
/// solution: A, B, c1, c2 free), `basis` holds the functions those constants multiply,
/// and a student's answer is right when its family is `values + span(basis)`.
#[derive(Debug, Clone, PartialEq)]
pub struct ExpressionAnswer {
    /// The true function as the worked solution writes it, in t, e.g.
    /// `0.3536·cos(2.646t − 1.209)`.
    pub text: String,
    /// Times (s) at which the answer is judged: about two drive periods and the transient.
    pub times: Vec<f64>,
    /// The true function at `times` (m); with free constants, one member of the family.
    pub values: Vec<f64>,
    /// The functions the free constants multiply, each sampled at `times`; empty when
    /// the answer has no free constants.
    pub basis: Vec<Vec<f64>>,
}

impl Serialize for Answer {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Answer::Numbers(v) => v.serialize(s),
            Answer::Category(c) => s.serialize_str(c.id()),
            Answer::Expression(e) => {
                use serde::ser::SerializeMap;
                let samples: Vec<[f64; 2]> = e
                    .times
                    .iter()
                    .zip(&e.values)
                    .map(|(&t, &x)| [t, x])
                    .collect();
                let mut map = s.serialize_map(Some(2))?;
                map.serialize_entry("expression", &e.text)?;
                map.serialize_entry("samples", &samples)?;
                map.end()
            }
        }
    }
}

/// What kind of quantity an answer is, which decides the units it may carry.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum UnitKind {
    /// A pure number (Q, a ratio, a decrement): no unit.
    Number,
    /// ω, p, a root: rad/s or s⁻¹ (`/s`); Hz is refused (f = ω/2π is another quantity).
    AngularFrequency,
    /// f in Hz: Hz or s⁻¹; rad/s is refused.
    Frequency,
    /// A time (a period, a settling time): s or ms.
    Time,
    /// A displacement or amplitude: m, cm, mm.
    Length,
    /// A constant of x_c: m, cm, mm, or m/s for the one that multiplies t·e^(−pt).
    Constant,
    /// An angle: radians unless marked in degrees.
    Angle,
    /// A damping coefficient b: kg/s or N s/m.
    Damping,
    /// A mass: kg.
    Mass,
    /// A stiffness k: N/m.
    Stiffness,
    /// A force: N.
    Force,
    /// An energy: J (mJ, kJ).
    Energy,
    /// A power: W (mW, kW).
    Power,
    /// A speed or growth rate of an amplitude: m/s.
    Velocity,
    /// One of the equation's coefficients, whichever the question asks for (b, m or k):
    /// kg/s (N s/m), kg or N/m.
    Coefficient,
}

impl UnitKind {
    /// The quantity in words, for messages: "an angular frequency ω".
    pub fn name(self) -> &'static str {
        match self {
            UnitKind::Number => "a pure number",
            UnitKind::AngularFrequency => "an angular frequency (rad/s)",
            UnitKind::Frequency => "a frequency f in Hz",
            UnitKind::Time => "a time",
            UnitKind::Length => "a displacement",
            UnitKind::Constant => "a constant of x_c",
            UnitKind::Angle => "an angle",
            UnitKind::Damping => "a damping coefficient",
            UnitKind::Mass => "a mass",
            UnitKind::Stiffness => "a stiffness",
            UnitKind::Force => "a force",
            UnitKind::Energy => "an energy",
            UnitKind::Power => "a power",
            UnitKind::Velocity => "a speed",
            UnitKind::Coefficient => "a coefficient of the equation (b, m or k)",
        }
    }

    /// The units it may be given in, for messages.
    pub fn units(self) -> &'static str {
        match self {
            UnitKind::Number => "no unit",
            UnitKind::AngularFrequency => "rad/s or s⁻¹",
            UnitKind::Frequency => "Hz or s⁻¹",
            UnitKind::Time => "s or ms",
            UnitKind::Length => "m, cm or mm",
            UnitKind::Constant => "m, cm, mm (or m/s)",
            UnitKind::Angle => "rad, deg or °",
            UnitKind::Damping => "kg/s or N s/m",
            UnitKind::Mass => "kg",
            UnitKind::Stiffness => "N/m",
            UnitKind::Force => "N",
            UnitKind::Energy => "J",
            UnitKind::Power => "W",
            UnitKind::Velocity => "m/s",
            UnitKind::Coefficient => "kg/s (N s/m) for b, kg for m, N/m for k",
        }
    }

    /// The unit a bare number is read in, as the echo writes it ("" for none).
    pub fn default_unit(self) -> &'static str {
        match self {
            UnitKind::Number => "",
            UnitKind::AngularFrequency => "s⁻¹",
            UnitKind::Frequency => "Hz",
            UnitKind::Time => "s",
            UnitKind::Length | UnitKind::Constant => "m",
            UnitKind::Angle => "rad",
            UnitKind::Damping => "kg/s",
            UnitKind::Mass => "kg",
            UnitKind::Stiffness => "N/m",
            UnitKind::Force => "N",
            UnitKind::Energy => "J",
            UnitKind::Power => "W",
            UnitKind::Velocity => "m/s",
            UnitKind::Coefficient => "",
        }
    }

    /// Whether a unit of dimension `d` may be given for this kind of answer.
    pub fn accepts(self, d: Dimension) -> bool {
        use Dimension as D;
        match self {
            UnitKind::Number => false,
            UnitKind::AngularFrequency => matches!(d, D::AngularFrequency | D::PerSecond),
            UnitKind::Frequency => matches!(d, D::Hertz | D::PerSecond),
            UnitKind::Time => d == D::Time,
            UnitKind::Length => d == D::Length,
            UnitKind::Constant => matches!(d, D::Length | D::Velocity),
            UnitKind::Angle => d == D::Angle,
            UnitKind::Damping => d == D::Damping,
            UnitKind::Mass => d == D::Mass,
            UnitKind::Stiffness => d == D::Stiffness,
            UnitKind::Force => d == D::Force,
            UnitKind::Energy => d == D::Energy,
            UnitKind::Power => d == D::Power,
            UnitKind::Velocity => d == D::Velocity,
            UnitKind::Coefficient => matches!(d, D::Damping | D::Mass | D::Stiffness),
        }
    }

    /// Why a unit is refused for this kind of answer, in one sentence.
    pub fn refusal(self, unit: &Unit) -> String {
        if self == UnitKind::Number {
            return format!(
                "this answer is a pure number: leave out the unit '{}'",
                unit.shown
            );
        }
        match (self, unit.dimension) {
            (UnitKind::AngularFrequency, Dimension::Hertz) => format!(
                "'{}' counts cycles per second, f = ω/2π, but this answer is an angular \
                 frequency ω: give it in rad/s or s⁻¹ (ω = 2πf), or as a number alone",
                unit.shown
            ),
            (UnitKind::Frequency, Dimension::AngularFrequency) => format!(
                "'{}' is for an angular frequency ω = 2πf, but this answer is a frequency f \
                 in cycles per second: give it in Hz or s⁻¹, or as a number alone",
                unit.shown
            ),
            _ => format!(
                "'{}' is a unit of {}, but this answer is {}: give it in {}, or as a number alone",
                unit.shown,
                unit.dimension.name(),
                self.name(),
                self.units()
            ),
        }
    }
}

/// What a unit measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Dimension {
    AngularFrequency,
    /// s⁻¹: an angular frequency or a frequency, whichever the question asks for.
    PerSecond,
    Hertz,
    Time,
    Length,
    Velocity,
    Angle,
    Damping,
    Mass,
    Stiffness,
    Force,
    Energy,
    Power,
}

impl Dimension {
    fn name(self) -> &'static str {
        match self {
            Dimension::AngularFrequency => "angular frequency",
            Dimension::PerSecond => "rate (per second)",
            Dimension::Hertz => "frequency in cycles per second",
            Dimension::Time => "time",
            Dimension::Length => "length",
            Dimension::Velocity => "speed",
            Dimension::Angle => "angle",
            Dimension::Damping => "damping",
            Dimension::Mass => "mass",
            Dimension::Stiffness => "stiffness",
            Dimension::Force => "force",
            Dimension::Energy => "energy",
            Dimension::Power => "power",
        }
    }
}

/// A unit a student may write after a value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    /// How it is written back in the echo: `cm`, `°`, `s⁻¹`.
    pub shown: &'static str,
    pub dimension: Dimension,
    /// The value in this unit times `factor` is the value in SI units and radians.
    pub factor: f64,
}

/// A spelling of a unit: a space in it matches any run (or none) of spaces, `·` and `*`;
/// `any_case` spellings match in any letter case.
struct Spelling {
    text: &'static str,
    any_case: bool,
    unit: Unit,
}

const fn unit(shown: &'static str, dimension: Dimension, factor: f64) -> Unit {
    Unit {
        shown,
        dimension,
        factor,
    }
}

const RAD_S: Unit = unit("rad/s", Dimension::AngularFrequency, 1.0);
const PER_S: Unit = unit("s⁻¹", Dimension::PerSecond, 1.0);
const DEG: Unit = unit("°", Dimension::Angle, PI / 180.0);
const RAD: Unit = unit("rad", Dimension::Angle, 1.0);
const KG_S: Unit = unit("kg/s", Dimension::Damping, 1.0);

const fn sp(text: &'static str, any_case: bool, unit: Unit) -> Spelling {
    Spelling {
        text,
        any_case,
        unit,
    }
}

/// Every unit spelling, longest first where one is the start of another.
const SPELLINGS: &[Spelling] = &[
    sp("rad s^-1", true, RAD_S),
    sp("rad s⁻¹", true, RAD_S),
    sp("rad/s", true, RAD_S),
    sp("radians", true, RAD),
    sp("radian", true, RAD),
    sp("degrees", true, DEG),
    sp("degree", true, DEG),
    sp("deg", true, DEG),
    sp("rad", true, RAD),
    sp("°", false, DEG),
    sp("kg s^-1", false, KG_S),
    sp("kg s⁻¹", false, KG_S),
    sp("kg/s", false, KG_S),
    sp("N s/m", false, KG_S),
    sp("N s m^-1", false, KG_S),
    sp("N s m⁻¹", false, KG_S),
    sp("N/m", false, unit("N/m", Dimension::Stiffness, 1.0)),
    sp("N m^-1", false, unit("N/m", Dimension::Stiffness, 1.0)),
    sp("N m⁻¹", false, unit("N/m", Dimension::Stiffness, 1.0)),
    sp("kg", false, unit("kg", Dimension::Mass, 1.0)),
    sp("kJ", false, unit("kJ", Dimension::Energy, 1e3)),
    sp("mJ", false, unit("mJ", Dimension::Energy, 1e-3)),
    sp("kW", false, unit("kW", Dimension::Power, 1e3)),
    sp("mW", false, unit("mW", Dimension::Power, 1e-3)),
    sp("m/s", false, unit("m/s", Dimension::Velocity, 1.0)),
    sp("m s^-1", false, unit("m/s", Dimension::Velocity, 1.0)),
    sp("m s⁻¹", false, unit("m/s", Dimension::Velocity, 1.0)),
    sp("cm", false, unit("cm", Dimension::Length, 0.01)),
    sp("mm", false, unit("mm", Dimension::Length, 0.001)),
    sp("ms", false, unit("ms", Dimension::Time, 0.001)),
    sp("Hz", true, unit("Hz", Dimension::Hertz, 1.0)),
    sp("s^-1", false, PER_S),
    sp("s⁻¹", false, PER_S),
    sp("/s", false, PER_S),
    sp("m", false, unit("m", Dimension::Length, 1.0)),
    sp("s", false, unit("s", Dimension::Time, 1.0)),
    sp("N", false, unit("N", Dimension::Force, 1.0)),
    sp("J", false, unit("J", Dimension::Energy, 1.0)),
    sp("W", false, unit("W", Dimension::Power, 1.0)),
];

/// The unit spelled at `chars[i..]`, and where it ends, if one is (followed by neither a
/// letter nor a digit).
fn unit_at(chars: &[char], i: usize) -> Option<(Unit, usize)> {
    for s in SPELLINGS {
        if let Some(end) = spelled(chars, i, s) {
            let boundary = chars
                .get(end)
                .is_none_or(|c| !(c.is_alphanumeric() || *c == '_'));
            if boundary {
                return Some((s.unit, end));
            }
        }
    }
    None
}

fn spelled(chars: &[char], start: usize, s: &Spelling) -> Option<usize> {
    let mut i = start;
    for want in s.text.chars() {
        if want == ' ' {
            while chars
                .get(i)
                .is_some_and(|c| matches!(c, ' ' | '\t' | '·' | '⋅' | '*'))
            {
                i += 1;
            }
            continue;
        }
        let got = *chars.get(i)?;
        let same = got == want || (s.any_case && got.to_lowercase().eq(want.to_lowercase()));
        if !same {
            return None;
        }
        i += 1;
    }
    Some(i)
}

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
}

/// An answer read in full.
#[derive(Debug, Clone, PartialEq)]
pub enum Reading {
    Word(Category),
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

/// Input that could not be read, with what form was expected.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseError {
    pub message: String,
}

impl ParseError {
    pub fn new(message: impl Into<String>) -> ParseError {
        ParseError {
            message: message.into(),
        }
    }
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ParseError {}

const FORMS: &str = "write a number (2.646, 0.354 m), an expression (sqrt(7), 1/sqrt(8), pi/2, \
                     -1 + 2.83i, 69.3deg), or a word (underdamped, none)";
const FUNCTION_FORMS: &str = "write a function of t with numbers, t, sin, cos, exp or e^(…), \
                              sqrt, pi, and free constants A, B (or c1, c2), e.g. \
                              0.354cos(2.65t − 1.21)";

/// Reads an answer as values or a word. Never panics.
pub fn parse(input: &str) -> Result<Typed, ParseError> {
    match read(input, Form::Values)? {
        Reading::Word(c) => Ok(Typed::Word(c)),
        Reading::Values(v) => Ok(Typed::Values(v.into_iter().map(|v| v.value).collect())),
        Reading::Function(_) => Err(ParseError::new(format!(
            "could not read that answer: {FORMS}"
        ))),
    }
}

/// Reads an answer in `form`. Never panics.
pub fn read(input: &str, form: Form) -> Result<Reading, ParseError> {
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
        WordMatch::One(c) => return Ok(Reading::Word(c)),
        WordMatch::Ambiguous(names) => {
            return Err(ParseError::new(format!(
                "'{text}' could mean {}: type a few more letters",
                names.join(" or ")
            )));
        }
        WordMatch::NoWord => {}
    }
    let function = form == Form::Function;
    let tokens = lex(text, function)?;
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
        let ones = vec![1.0; f.constants.len()];
        f.at(0.7, &ones)?;
        return Ok(Reading::Function(f));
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
            });
        }
    }
    Ok(Reading::Values(values))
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

enum WordMatch {
    One(Category),
    Ambiguous(Vec<&'static str>),
    NoWord,
}

/// Names a student may type for each category, with separators removed.
const WORDS: &[(&str, Category)] = &[
    ("undamped", Category::Undamped),
    ("underdamped", Category::Underdamped),
    ("lightdamping", Category::Underdamped),
    ("lightlydamped", Category::Underdamped),
    ("light", Category::Underdamped),
    ("criticallydamped", Category::CriticallyDamped),
    ("criticaldamping", Category::CriticallyDamped),
    ("critical", Category::CriticallyDamped),
    ("overdamped", Category::Overdamped),
    ("heavydamping", Category::Overdamped),
    ("heavilydamped", Category::Overdamped),
    ("heavy", Category::Overdamped),
    ("none", Category::None),
    ("nopeak", Category::None),
    ("noresonance", Category::None),
    ("doesnotexist", Category::None),
];

fn word(text: &str) -> WordMatch {
    let squashed: String = text
        .chars()
        .filter(|c| !matches!(c, ' ' | '-' | '_' | '\t'))
        .flat_map(char::to_lowercase)
        .collect();
    if squashed.is_empty() || !squashed.chars().all(|c| c.is_ascii_lowercase()) {
        return WordMatch::NoWord;
    }
    if let Some(&(_, c)) = WORDS.iter().find(|(w, _)| *w == squashed) {
        return WordMatch::One(c);
    }
    if squashed.len() < 2 {
        return WordMatch::NoWord;
    }
    let mut found: Vec<Category> = Vec::new();
    for &(w, c) in WORDS {
        if w.starts_with(&squashed) && !found.contains(&c) {
            found.push(c);
        }
    }
    match found.as_slice() {
        [] => WordMatch::NoWord,
        [one] => WordMatch::One(*one),
        many => WordMatch::Ambiguous(many.iter().map(|c| c.label()).collect()),
    }
}

#[derive(Debug, Clone, PartialEq)]
enum T {
    Num(f64),
    Name(Name),
    /// The variable t.
    Var,
    /// A free constant, by its index in the parser's list (filled in by the parser).
    Const(String),
    Unit(Unit),
    Label(String),
    Plus,
    Minus,
    PlusMinus,
    Star,
    Slash,
    Caret,
    Open,
    Close,
    Comma,
    Root,
}

/// A token, and whether white space came before it.
#[derive(Debug, Clone, PartialEq)]
struct Tok {
    t: T,
    space: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Name {
    Pi,
    E,
    I,
    Func(Func),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Func {
    Sqrt,
    Atan,
    Atan2,
    Sin,
    Cos,
    Tan,
    Exp,
    Ln,
    Abs,
}

impl Func {
    fn name(self) -> &'static str {
        match self {
            Func::Sqrt => "sqrt",
            Func::Atan => "atan",
            Func::Atan2 => "atan2",
            Func::Sin => "sin",
            Func::Cos => "cos",
            Func::Tan => "tan",
            Func::Exp => "exp",
            Func::Ln => "ln",
            Func::Abs => "abs",
        }
    }
}

/// Known names, longest first so that a run of letters splits greedily (`isqrt` = i·sqrt).
const NAMES: &[(&str, Name)] = &[
    ("arctan", Name::Func(Func::Atan)),
    ("atan2", Name::Func(Func::Atan2)),
    ("sqrt", Name::Func(Func::Sqrt)),
    ("atan", Name::Func(Func::Atan)),
    ("sin", Name::Func(Func::Sin)),
    ("cos", Name::Func(Func::Cos)),
    ("tan", Name::Func(Func::Tan)),
    ("exp", Name::Func(Func::Exp)),
    ("abs", Name::Func(Func::Abs)),
    ("pi", Name::Pi),
    ("ln", Name::Func(Func::Ln)),
    ("e", Name::E),
    ("i", Name::I),
    ("j", Name::I),
];

/// A character that may continue a label (`c1`, `ω_r`, `x_p`, `ω₀`).
fn label_char(c: char) -> bool {
    c.is_alphanumeric() || "_₀₁₂'′".contains(c)
}

/// A label at `chars[i..]`: a name (optionally `(t)`), spaces and one `=`. Returns the
/// name and where the value after it starts.
fn label_at(chars: &[char], i: usize) -> Option<(String, usize)> {
    if !chars.get(i).is_some_and(|c| c.is_alphabetic()) {
        return None;
    }
    let mut j = i;
    while chars.get(j).is_some_and(|&c| label_char(c)) {
        j += 1;
    }
    let name: String = chars[i..j].iter().collect();
    if chars.get(j) == Some(&'(')
        && chars.get(j + 1) == Some(&'t')
        && chars.get(j + 2) == Some(&')')
    {
        j += 3;
    }
    while chars.get(j).is_some_and(|c| c.is_whitespace()) {
        j += 1;
    }
    (chars.get(j) == Some(&'=') && chars.get(j + 1) != Some(&'=')).then_some((name, j + 1))
}

fn lex(text: &str, function: bool) -> Result<Vec<Tok>, ParseError> {
    let chars: Vec<char> = text.chars().collect();
    let mut out: Vec<Tok> = Vec::new();
    let mut i = 0;
    let mut space = false;
    while i < chars.len() {
        let c = chars[i];
        let push = |out: &mut Vec<Tok>, t: T, space: &mut bool| {
            out.push(Tok { t, space: *space });
            *space = false;
        };
        if c.is_whitespace() {
            space = true;
            i += 1;
            continue;
        }
        if let Some((name, next)) = label_at(&chars, i) {
            push(&mut out, T::Label(name), &mut space);
            i = next;
            continue;
        }
        // `1/s` after a value is a unit, not a new value 1 divided by seconds.
        let per_second = c == '1'
            && chars.get(i + 1) == Some(&'/')
            && out.last().is_some_and(|t| {
                matches!(
                    t.t,
                    T::Num(_) | T::Close | T::Name(Name::Pi | Name::E | Name::I)
                )
            });
        if per_second && let Some((u, next)) = unit_at(&chars, i + 1) {
            push(&mut out, T::Unit(u), &mut space);
            i = next;
            continue;
        }
        if (c.is_alphabetic() || c == '/' || c == '°')
            && let Some((u, next)) = unit_at(&chars, i)
        {
            push(&mut out, T::Unit(u), &mut space);
            i = next;
            continue;
        }
        match c {
            '0'..='9' | '.' => {
                let (value, next) = number(&chars, i)?;
                push(&mut out, T::Num(value), &mut space);
                i = next;
            }
            '+' => {
                // `+-` and `+/-` are typed for ±.
                if matches!(chars.get(i + 1), Some('-') | Some('−')) {
                    push(&mut out, T::PlusMinus, &mut space);
                    i += 2;
                } else if chars.get(i + 1) == Some(&'/')
                    && matches!(chars.get(i + 2), Some('-') | Some('−'))
                {
                    push(&mut out, T::PlusMinus, &mut space);
                    i += 3;
                } else {
                    push(&mut out, T::Plus, &mut space);
                    i += 1;
                }
            }
            '-' | '−' | '–' => {
                push(&mut out, T::Minus, &mut space);
                i += 1;
            }
            '±' => {
                push(&mut out, T::PlusMinus, &mut space);
                i += 1;
            }
            '*' | '×' | '·' | '⋅' => {
                push(&mut out, T::Star, &mut space);
                i += 1;
            }
            '/' | '÷' => {
                push(&mut out, T::Slash, &mut space);
                i += 1;
            }
            '^' => {
                push(&mut out, T::Caret, &mut space);
                i += 1;
            }
            '(' | '[' | '{' => {
                push(&mut out, T::Open, &mut space);
                i += 1;
            }
            ')' | ']' | '}' => {
                push(&mut out, T::Close, &mut space);
                i += 1;
            }
            ',' | ';' => {
                push(&mut out, T::Comma, &mut space);
                i += 1;
            }
            '√' => {
                push(&mut out, T::Root, &mut space);
                i += 1;
            }
            'π' => {
                push(&mut out, T::Name(Name::Pi), &mut space);
                i += 1;
            }
            '²' | '³' => {
                push(&mut out, T::Caret, &mut space);
                out.push(Tok {
                    t: T::Num(if c == '²' { 2.0 } else { 3.0 }),
                    space: false,
                });
                i += 1;
            }
            '=' => {
                return Err(ParseError::new(
                    "'=' goes after a label, as in c1 = 0.5: check what comes before it",
                ));
            }
            c if c.is_alphabetic() => {
                let start = i;
                while i < chars.len() && chars[i].is_alphabetic() {
                    i += 1;
                }
                let run: String = chars[start..i].iter().collect();
                // `atan2` is the one name with a digit in it.
                let mut lower: String = run.chars().flat_map(char::to_lowercase).collect();
                if lower.ends_with("atan") && chars.get(i) == Some(&'2') {
                    lower.push('2');
                    i += 1;
                }
                if function {
                    i = start + function_names(&chars[start..], &mut out, &mut space)?;
                } else {
                    split_names(&run, &lower, &mut out, &mut space)?;
                }
            }
            other => {
                let forms = if function { FUNCTION_FORMS } else { FORMS };
                return Err(ParseError::new(format!(
                    "'{other}' is not part of any answer form: {forms}"
                )));
            }
        }
    }
    Ok(out)
}

fn unknown_name(run: &str) -> ParseError {
    ParseError::new(format!(
        "'{run}' is not a name I know: use sqrt, pi, e, i, deg, atan, a unit (m, rad/s), \
         or a case (underdamped, critically damped, overdamped, undamped) or none"
    ))
}

fn split_names(
    run: &str,
    lower: &str,
    out: &mut Vec<Tok>,
    space: &mut bool,
) -> Result<(), ParseError> {
    let mut rest = lower;
    if rest == "t" {
        return Err(ParseError::new(
            "this answer is a number, not a function of t: work out its value",
        ));
    }
    while !rest.is_empty() {
        match NAMES.iter().find(|(n, _)| rest.starts_with(n)) {
            Some(&(n, name)) => {
                out.push(Tok {
                    t: T::Name(name),
                    space: *space,
                });
                *space = false;
                rest = &rest[n.len()..];
            }
            None => return Err(unknown_name(run)),
        }
    }
    Ok(())
}

/// Splits a run of letters in a function of t into names, `t` and free constants: a
/// name of two or more letters first (`cos`, `Cos`, `pi`), then a constant (`A`–`D`, or
/// c, C, k, K with digits: `c1`), then `t`, then `e`, `i`, `j`. Returns how many
/// characters it used (a constant takes the digits after it).
fn function_names(
    chars: &[char],
    out: &mut Vec<Tok>,
    space: &mut bool,
) -> Result<usize, ParseError> {
    let mut used = 0;
    while used < chars.len() && chars[used].is_alphabetic() {
        let rest: String = chars[used..]
            .iter()
            .take_while(|c| c.is_alphabetic())
            .flat_map(|c| c.to_lowercase())
            .collect();
        let first = chars[used];
        let digits = chars[used + 1..]
            .iter()
            .take_while(|c| c.is_ascii_digit())
            .count();
        let long = NAMES
            .iter()
            .find(|(n, _)| n.len() > 1 && rest.starts_with(n));
        let (t, n) = if let Some(&(n, name)) = long {
            // `atan2`: the digit is part of the name.
            if n == "atan" && chars.get(used + 4) == Some(&'2') {
                (T::Name(Name::Func(Func::Atan2)), 5)
            } else {
                (T::Name(name), n.chars().count())
            }
        } else if ('A'..='D').contains(&first)
            || (matches!(first, 'c' | 'C' | 'k' | 'K') && digits > 0)
        {
            let text: String = chars[used..used + 1 + digits].iter().collect();
            (T::Const(text), 1 + digits)
        } else if first == 't' {
            (T::Var, 1)
        } else if let Some(&(_, name)) = NAMES
            .iter()
            .find(|(n, _)| n.len() == 1 && rest.starts_with(n))
        {
            (T::Name(name), 1)
        } else {
            let run: String = chars[used..]
                .iter()
                .take_while(|c| c.is_alphabetic())
                .collect();
            return Err(ParseError::new(format!(
                "'{run}' is not a name I know here: {FUNCTION_FORMS}"
            )));
        };
        out.push(Tok { t, space: *space });
        *space = false;
        used += n;
    }
    Ok(used.max(1))
}

/// A decimal number starting at `start`: digits, an optional point and digits, an
/// optional exponent `e±digits` (only when digits follow, so `2e` is 2·e).
fn number(chars: &[char], start: usize) -> Result<(f64, usize), ParseError> {
    let mut i = start;
    let digits = |i: &mut usize| {
        let from = *i;
        while *i < chars.len() && chars[*i].is_ascii_digit() {
            *i += 1;
        }
        *i - from
    };
    let whole = digits(&mut i);
    let mut frac = 0;
    if i < chars.len() && chars[i] == '.' {
        i += 1;
        frac = digits(&mut i);
    }
    if whole + frac == 0 {
        return Err(ParseError::new(format!(
            "a lone '.' is not a number: {FORMS}"
        )));
    }
    if i < chars.len() && matches!(chars[i], 'e' | 'E') {
        let mut j = i + 1;
        if j < chars.len() && matches!(chars[j], '+' | '-') {
            j += 1;
        }
        if j < chars.len() && chars[j].is_ascii_digit() {
            i = j;
            digits(&mut i);
        }
    }
    if i < chars.len() && chars[i] == '.' {
        return Err(ParseError::new(
            "a number has at most one decimal point (use a point for decimals and a comma \
             between values)",
        ));
    }
    let text: String = chars[start..i].iter().collect();
    match text.parse::<f64>() {
        Ok(v) if v.is_infinite() => Err(ParseError::new(format!(
            "'{text}' is too large to be a number here"
        ))),
        Ok(v) => Ok((v, i)),
        Err(_) => Err(ParseError::new(format!(
            "'{text}' is not a number: {FORMS}"
        ))),
    }
}

/// An expression as read.
#[derive(Debug, Clone, PartialEq)]
enum Expr {
    Num(f64),
    Pi,
    E,
    I,
    T,
    /// A free constant, by its index in [`Function::constants`].
    Const(usize),
    Neg(Box<Expr>),
    Add(Box<Expr>, Box<Expr>),
    Sub(Box<Expr>, Box<Expr>),
    /// a ± b: a + b on the first reading, a − b on the second.
    PlusMinus(Box<Expr>, Box<Expr>),
    Mul(Box<Expr>, Box<Expr>),
    Div(Box<Expr>, Box<Expr>),
    Pow(Box<Expr>, Box<Expr>),
    Call(Func, Box<Expr>),
    Atan2(Box<Expr>, Box<Expr>),
    /// An angle with its unit: `69.4°` is Scale(69.4, °).
    Scale(Box<Expr>, Unit),
}

/// One value of a list, with its label and unit.
struct Item {
    label: Option<String>,
    expr: Expr,
    unit: Option<Unit>,
    plus_minus: usize,
}

struct Parser {
    tokens: Vec<Tok>,
    pos: usize,
    depth: usize,
    function: bool,
    /// Values without commas: `-0.125 -0.354` is two values (see [`Parser::sign_starts_value`]).
    split_signs: bool,
    constants: Vec<String>,
    uses_t: bool,
}

fn bx(e: Expr) -> Box<Expr> {
    Box::new(e)
}

fn count_pm(e: &Expr) -> usize {
    match e {
        Expr::PlusMinus(a, b) => 1 + count_pm(a) + count_pm(b),
        Expr::Neg(a) | Expr::Call(_, a) | Expr::Scale(a, _) => count_pm(a),
        Expr::Add(a, b)
        | Expr::Sub(a, b)
        | Expr::Mul(a, b)
        | Expr::Div(a, b)
        | Expr::Pow(a, b)
        | Expr::Atan2(a, b) => count_pm(a) + count_pm(b),
        _ => 0,
    }
}

impl Parser {
    fn forms(&self) -> &'static str {
        if self.function { FUNCTION_FORMS } else { FORMS }
    }

    fn peek(&self) -> Option<&T> {
        self.tokens.get(self.pos).map(|t| &t.t)
    }

    /// Whether the next token has white space before it.
    fn spaced(&self) -> bool {
        self.tokens.get(self.pos).is_some_and(|t| t.space)
    }

    fn bump(&mut self) -> Option<T> {
        let t = self.tokens.get(self.pos).map(|t| t.t.clone());
        if t.is_some() {
            self.pos += 1;
        }
        t
    }

    fn enter(&mut self) -> Result<(), ParseError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            Err(ParseError::new(
                "that expression nests too deeply to read: simplify it",
            ))
        } else {
            Ok(())
        }
    }

    fn leave(&mut self) {
        self.depth = self.depth.saturating_sub(1);
    }

    /// In a list without commas, a minus with a space before it and none after, followed
    /// by a real number, starts a new value: `-0.125 -0.354` is two values, `2 - 1`,
    /// `2-1` and `(2 -1)` are one, and `-1 -2.83i` stays one complex number.
    fn sign_starts_value(&self) -> bool {
        let at = |k: usize| self.tokens.get(self.pos + k);
        self.split_signs
            && self.depth == 0
            && matches!(
                at(0),
                Some(Tok {
                    t: T::Minus,
                    space: true
                })
            )
            && matches!(
                at(1),
                Some(Tok {
                    t: T::Num(_),
                    space: false
                })
            )
            && !matches!(
                at(2),
                Some(Tok {
                    t: T::Name(Name::I),
                    ..
                })
            )
    }

    /// list := item ((',' | label | spaced number | spaced sign) item)*
    fn list(&mut self) -> Result<Vec<Item>, ParseError> {
        let mut items = vec![self.item()?];
        loop {
            match self.peek() {
                None => return Ok(items),
                Some(T::Comma) => {
                    self.bump();
                }
                Some(T::Label(_)) => {}
                Some(T::Num(_)) if self.spaced() => {}
                Some(T::Minus) if self.sign_starts_value() => {}
                Some(T::Close) => {
                    return Err(ParseError::new(
                        "there is a ')' without a matching '(': check the brackets",
                    ));
                }
                Some(T::Unit(_)) => {
                    return Err(ParseError::new(
                        "one unit per value, right after it (0.354 m, 2.65 rad/s)",
                    ));
                }
                Some(_) => {
                    return Err(ParseError::new(format!(
                        "could not read the end of that answer: {}",
                        self.forms()
                    )));
                }
            }
            items.push(self.item()?);
        }
    }

    /// item := [label] expr [unit]
    fn item(&mut self) -> Result<Item, ParseError> {
        let label = match self.peek() {
            Some(T::Label(name)) => {
                let name = name.clone();
                self.bump();
                if matches!(self.peek(), Some(T::Label(_))) {
                    return Err(ParseError::new(
                        "one label per value, as in c1 = 0.5, c2 = -0.125",
                    ));
                }
                Some(name)
            }
            _ => None,
        };
        let expr = self.expr()?;
        let unit = match self.peek() {
            Some(T::Unit(u)) => {
                let u = *u;
                self.bump();
                Some(u)
            }
            _ => None,
        };
        let plus_minus = count_pm(&expr);
        Ok(Item {
            label,
            expr,
            unit,
            plus_minus,
        })
    }

    /// expr := term (('+' | '-' | '±') term)*
    fn expr(&mut self) -> Result<Expr, ParseError> {
        let mut acc = self.term()?;
        loop {
            match self.peek() {
                Some(T::Plus) => {
                    self.bump();
                    acc = Expr::Add(bx(acc), bx(self.term()?));
                }
                Some(T::Minus) if !self.sign_starts_value() => {
                    self.bump();
                    acc = Expr::Sub(bx(acc), bx(self.term()?));
                }
                Some(T::PlusMinus) => {
                    self.bump();
                    acc = Expr::PlusMinus(bx(acc), bx(self.term()?));
                }
                _ => return Ok(acc),
            }
        }
    }

    /// Whether the next token continues a product without a `*` (`2pi`, `2 sqrt(7)`,
    /// `e^(-t)(A + B)`). A number after a space starts a new value instead.
    fn implicit(&self) -> bool {
        match self.peek() {
            Some(T::Num(_)) => !self.spaced(),
            Some(T::Open | T::Root | T::Name(_) | T::Var | T::Const(_)) => true,
            _ => false,
        }
    }

    /// term := signed (('*' | '/') signed | power)*, the bare `power` being an implicit product.
    fn term(&mut self) -> Result<Expr, ParseError> {
        let mut acc = self.signed()?;
        loop {
            match self.peek() {
                Some(T::Star) => {
                    self.bump();
                    acc = Expr::Mul(bx(acc), bx(self.signed()?));
                }
                Some(T::Slash) => {
                    self.bump();
                    acc = Expr::Div(bx(acc), bx(self.signed()?));
                }
                _ if self.implicit() => {
                    acc = Expr::Mul(bx(acc), bx(self.power()?));
                }
                _ => return Ok(acc),
            }
        }
    }

    /// signed := ('+' | '-' | '±') signed | power
    fn signed(&mut self) -> Result<Expr, ParseError> {
        self.enter()?;
        let result = match self.peek() {
            Some(T::Minus) => {
                self.bump();
                self.signed().map(|v| Expr::Neg(bx(v)))
            }
            Some(T::Plus) => {
                self.bump();
                self.signed()
            }
            Some(T::PlusMinus) => {
                self.bump();
                self.signed()
                    .map(|v| Expr::PlusMinus(bx(Expr::Num(0.0)), bx(v)))
            }
            _ => self.power(),
        };
        self.leave();
        result
    }

    /// power := postfix ('^' exponent)?
    fn power(&mut self) -> Result<Expr, ParseError> {
        let base = self.postfix()?;
        if self.peek() == Some(&T::Caret) {
            self.bump();
            self.enter()?;
            let exponent = self.exponent();
            self.leave();
            return Ok(Expr::Pow(bx(base), bx(exponent?)));
        }
        Ok(base)
    }

    /// An exponent: a sign, then a power, and (when it starts with a number or a name) the
    /// letters and numbers written right after it: `e^-2t` is e^(−2t), `e^(-t)(…)` is
    /// e^(−t)·(…).
    fn exponent(&mut self) -> Result<Expr, ParseError> {
        self.enter()?;
        let result = match self.peek() {
            Some(T::Minus) => {
                self.bump();
                self.exponent().map(|v| Expr::Neg(bx(v)))
            }
            Some(T::Plus) => {
                self.bump();
                self.exponent()
            }
            _ => self.tight_product(),
        };
        self.leave();
        result
    }

    /// A power, then any `t`, constants, π, e, i written against it (`2t`, `2.83t`, `2pi`).
    fn tight_product(&mut self) -> Result<Expr, ParseError> {
        let plain = matches!(
            self.peek(),
            Some(T::Num(_) | T::Var | T::Const(_) | T::Name(Name::Pi | Name::E | Name::I))
        );
        let mut acc = self.power()?;
        while plain
            && !self.spaced()
            && matches!(
                self.peek(),
                Some(T::Var | T::Const(_) | T::Name(Name::Pi | Name::E | Name::I))
            )
        {
            acc = Expr::Mul(bx(acc), bx(self.power()?));
        }
        Ok(acc)
    }

    /// postfix := primary (angle unit)*
    fn postfix(&mut self) -> Result<Expr, ParseError> {
        let mut v = self.primary()?;
        while let Some(T::Unit(u)) = self.peek() {
            if u.dimension != Dimension::Angle {
                break;
            }
            let u = *u;
            self.bump();
            v = Expr::Scale(bx(v), u);
        }
        Ok(v)
    }

    fn primary(&mut self) -> Result<Expr, ParseError> {
        self.enter()?;
        let result = self.primary_inner();
        self.leave();
        result
    }

    fn constant(&mut self, name: String) -> Expr {
        let i = match self.constants.iter().position(|c| *c == name) {
            Some(i) => i,
            None => {
                self.constants.push(name);
                self.constants.len() - 1
            }
        };
        Expr::Const(i)
    }

    fn primary_inner(&mut self) -> Result<Expr, ParseError> {
        let forms = self.forms();
        match self.bump() {
            Some(T::Num(v)) => Ok(Expr::Num(v)),
            Some(T::Name(Name::Pi)) => Ok(Expr::Pi),
            Some(T::Name(Name::E)) => Ok(Expr::E),
            Some(T::Name(Name::I)) => Ok(Expr::I),
            Some(T::Var) => {
                self.uses_t = true;
                Ok(Expr::T)
            }
            Some(T::Const(name)) => Ok(self.constant(name)),
            Some(T::Open) => {
                let v = self.expr()?;
                self.close("(")?;
                Ok(v)
            }
            Some(T::Root) => {
                let v = self.postfix()?;
                Ok(Expr::Call(Func::Sqrt, bx(v)))
            }
            Some(T::Name(Name::Func(f))) => self.call(f),
            Some(T::Unit(u)) => Err(ParseError::new(format!(
                "a unit ('{}') goes after a number, as in 0.354 m or 69.3deg",
                u.shown
            ))),
            Some(T::Label(name)) => Err(ParseError::new(format!(
                "the label '{name} =' goes before a value, as in c1 = 0.5"
            ))),
            Some(T::Close) => Err(ParseError::new(
                "a ')' came where a number was expected: check the brackets",
            )),
            Some(T::Comma) | Some(T::PlusMinus) => Err(ParseError::new(format!(
                "a value is missing before or after a ',' or '±': {forms}"
            ))),
            Some(T::Plus) | Some(T::Minus) | Some(T::Star) | Some(T::Slash) | Some(T::Caret) => {
                Err(ParseError::new(format!(
                    "two operators in a row, or one with nothing on its left: {forms}"
                )))
            }
            None => Err(ParseError::new(format!(
                "the answer stops where a number was expected: {forms}"
            ))),
        }
    }

    fn close(&mut self, what: &str) -> Result<(), ParseError> {
        match self.bump() {
            Some(T::Close) => Ok(()),
            _ => Err(ParseError::new(format!(
                "a '{what}' is not closed: add ')'"
            ))),
        }
    }

    fn call(&mut self, f: Func) -> Result<Expr, ParseError> {
        if f == Func::Atan2 {
            if self.bump() != Some(T::Open) {
                return Err(ParseError::new("write atan2 as atan2(y, x)"));
            }
            let y = self.expr()?;
            if self.bump() != Some(T::Comma) {
                return Err(ParseError::new("write atan2 as atan2(y, x)"));
            }
            let x = self.expr()?;
            self.close("atan2(")?;
            return Ok(Expr::Atan2(bx(y), bx(x)));
        }
        // `sqrt(7)`, or without brackets `sqrt 7`, `sin 2t` (the product written against it).
        let arg = if self.peek() == Some(&T::Open) {
            self.bump();
            let v = self.expr()?;
            self.close("(")?;
            v
        } else {
            self.enter()?;
            let v = self.tight_product();
            self.leave();
            v?
        };
        Ok(Expr::Call(f, bx(arg)))
    }
}

/// Where an expression is evaluated.
struct Env<'a> {
    t: f64,
    constants: &'a [f64],
    /// +1 or −1: which branch of a ± is taken.
    pm: f64,
}

fn real(x: f64) -> Complex64 {
    Complex64::new(x, 0.0)
}

fn eval(e: &Expr, env: &Env) -> Result<Complex64, ParseError> {
    Ok(match e {
        Expr::Num(v) => real(*v),
        Expr::Pi => real(PI),
        Expr::E => real(std::f64::consts::E),
        Expr::I => Complex64::new(0.0, 1.0),
        Expr::T => real(env.t),
        Expr::Const(i) => real(env.constants.get(*i).copied().unwrap_or(0.0)),
        Expr::Neg(a) => -eval(a, env)?,
        Expr::Add(a, b) => eval(a, env)? + eval(b, env)?,
        Expr::Sub(a, b) => eval(a, env)? - eval(b, env)?,
        Expr::PlusMinus(a, b) => eval(a, env)? + eval(b, env)? * env.pm,
        Expr::Mul(a, b) => {
            let (x, y) = (eval(a, env)?, eval(b, env)?);
            if x.im == 0.0 && y.im == 0.0 {
                real(x.re * y.re)
            } else {
                x * y
            }
        }
        Expr::Div(a, b) => divide(eval(a, env)?, eval(b, env)?)?,
        Expr::Pow(a, b) => pow(eval(a, env)?, eval(b, env)?)?,
        Expr::Scale(a, u) => eval(a, env)? * u.factor,
        Expr::Atan2(y, x) => {
            let (y, x) = (eval(y, env)?, eval(x, env)?);
            if y.im != 0.0 || x.im != 0.0 {
                return Err(ParseError::new("atan2 takes two real numbers"));
            }
            real(y.re.atan2(x.re))
        }
        Expr::Call(f, a) => {
            let arg = eval(a, env)?;
            match f {
                Func::Sqrt => sqrt(arg),
                Func::Atan => {
                    if arg.im == 0.0 {
                        real(arg.re.atan())
                    } else {
                        arg.atan()
                    }
                }
                Func::Sin if arg.im == 0.0 => real(arg.re.sin()),
                Func::Cos if arg.im == 0.0 => real(arg.re.cos()),
                Func::Tan if arg.im == 0.0 => real(arg.re.tan()),
                Func::Exp if arg.im == 0.0 => real(arg.re.exp()),
                Func::Sin => arg.sin(),
                Func::Cos => arg.cos(),
                Func::Tan => arg.tan(),
                Func::Exp => arg.exp(),
                Func::Ln => {
                    if arg.norm() == 0.0 {
                        return Err(ParseError::new("ln(0) has no value"));
                    }
                    if arg.im == 0.0 && arg.re > 0.0 {
                        real(arg.re.ln())
                    } else {
                        arg.ln()
                    }
                }
                Func::Abs => real(arg.norm()),
                Func::Atan2 => real(f64::NAN),
            }
        }
    })
}

fn sqrt(v: Complex64) -> Complex64 {
    if v.im == 0.0 && v.re >= 0.0 {
        real(v.re.sqrt())
    } else if v.im == 0.0 {
        Complex64::new(0.0, (-v.re).sqrt())
    } else {
        v.sqrt()
    }
}

fn divide(a: Complex64, b: Complex64) -> Result<Complex64, ParseError> {
    if b.norm() == 0.0 {
        return Err(ParseError::new("that expression divides by zero"));
    }
    if a.im == 0.0 && b.im == 0.0 {
        return Ok(real(a.re / b.re));
    }
    Ok(a / b)
}

fn pow(base: Complex64, exponent: Complex64) -> Result<Complex64, ParseError> {
    if base.im == 0.0 && exponent.im == 0.0 {
        let (b, x) = (base.re, exponent.re);
        if b >= 0.0 {
            if b == 0.0 && x < 0.0 {
                return Err(ParseError::new(
                    "that expression divides by zero (0 to a negative power)",
                ));
            }
            return Ok(real(b.powf(x)));
        }
        if x.fract() == 0.0 && x.abs() <= 1024.0 {
            return Ok(real(b.powi(x as i32)));
        }
    }
    if base.norm() == 0.0 {
        return if exponent.re > 0.0 {
            Ok(real(0.0))
        } else {
            Err(ParseError::new("0 to that power has no value"))
        };
    }
    Ok(base.powc(exponent))
}

/// How tightly an expression binds, for writing it back with the brackets it needs.
fn precedence(e: &Expr) -> u8 {
    match e {
        Expr::Add(..) | Expr::Sub(..) | Expr::PlusMinus(..) => 1,
        Expr::Mul(..) | Expr::Div(..) => 2,
        Expr::Neg(..) => 3,
        Expr::Pow(..) => 4,
        Expr::Scale(..) => 4,
        _ => 5,
    }
}

fn number_text(x: f64) -> String {
    let s = format!("{x}");
    if s.len() > 12 {
        crate::format::sig(x, 10)
    } else {
        s
    }
}

/// Writes an expression back in the tutor's notation: `0.354·cos(2.65t − 1.21)`.
fn show(e: &Expr, names: &[String]) -> String {
    let wrap = |child: &Expr, min: u8| {
        let s = show(child, names);
        if precedence(child) < min {
            format!("({s})")
        } else {
            s
        }
    };
    match e {
        Expr::Num(v) => number_text(*v),
        Expr::Pi => "π".to_string(),
        Expr::E => "e".to_string(),
        Expr::I => "i".to_string(),
        Expr::T => "t".to_string(),
        Expr::Const(i) => names.get(*i).cloned().unwrap_or_else(|| "?".to_string()),
        Expr::Neg(a) => format!("−{}", wrap(a, 3)),
        Expr::Add(a, b) => match &**b {
            Expr::Neg(inner) => format!("{} − {}", wrap(a, 1), wrap(inner, 2)),
            _ => format!("{} + {}", wrap(a, 1), wrap(b, 2)),
        },
        Expr::Sub(a, b) => format!("{} − {}", wrap(a, 1), wrap(b, 2)),
        Expr::PlusMinus(a, b) => {
            if **a == Expr::Num(0.0) {
                format!("±{}", wrap(b, 2))
            } else {
                format!("{} ± {}", wrap(a, 1), wrap(b, 2))
            }
        }
        Expr::Mul(a, b) => {
            let left = wrap(a, 2);
            let right = wrap(b, 4);
            // A number against a letter or a bracket reads as a product: 2.65t, 3sin(t).
            let number = match &**a {
                Expr::Num(_) => true,
                Expr::Neg(inner) => matches!(**inner, Expr::Num(_)),
                _ => false,
            };
            let tight = number
                && right
                    .chars()
                    .next()
                    .is_some_and(|c| c.is_alphabetic() || c == '(' || c == 'π');
            if tight {
                format!("{left}{right}")
            } else {
                format!("{left}·{right}")
            }
        }
        Expr::Div(a, b) => format!("{}/{}", wrap(a, 2), wrap(b, 3)),
        Expr::Pow(a, b) => format!("{}^{}", wrap(a, 5), wrap(b, 5)),
        Expr::Scale(a, u) => {
            if u.shown == "°" {
                format!("{}°", wrap(a, 5))
            } else {
                format!("{} {}", wrap(a, 5), u.shown)
            }
        }
        Expr::Call(f, a) => format!("{}({})", f.name(), show(a, names)),
        Expr::Atan2(y, x) => format!("atan2({}, {})", show(y, names), show(x, names)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
        // The unit must follow a value.
        assert!(parse("m").is_err());
        assert!(parse("3 meters").is_err());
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
