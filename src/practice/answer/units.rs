//! Units a student may write after a value, and which quantity takes which.

use std::f64::consts::PI;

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
pub(super) fn unit_at(chars: &[char], i: usize) -> Option<(Unit, usize)> {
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
