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

const HZ: Unit = unit("Hz", Dimension::Hertz, 1.0);
const N_M: Unit = unit("N/m", Dimension::Stiffness, 1.0);
const KG: Unit = unit("kg", Dimension::Mass, 1.0);
const M_S: Unit = unit("m/s", Dimension::Velocity, 1.0);
const M: Unit = unit("m", Dimension::Length, 1.0);
const CM: Unit = unit("cm", Dimension::Length, 0.01);
const MM: Unit = unit("mm", Dimension::Length, 0.001);
const S: Unit = unit("s", Dimension::Time, 1.0);
const MS: Unit = unit("ms", Dimension::Time, 0.001);
const NEWTON: Unit = unit("N", Dimension::Force, 1.0);
const JOULE: Unit = unit("J", Dimension::Energy, 1.0);
const KJ: Unit = unit("kJ", Dimension::Energy, 1e3);
const MJ: Unit = unit("mJ", Dimension::Energy, 1e-3);
const WATT: Unit = unit("W", Dimension::Power, 1.0);
const KW: Unit = unit("kW", Dimension::Power, 1e3);
const MW: Unit = unit("mW", Dimension::Power, 1e-3);

/// Every unit spelling: symbols as printed (case as written), and words in any case,
/// singular or plural, British or American (`metres`, `meters`, `sec`, `joules`). The
/// longest spelling that fits is taken, so `m/s` is a speed and not metres then `/s`.
const SPELLINGS: &[Spelling] = &[
    // Angular frequency.
    sp("rad s^-1", true, RAD_S),
    sp("rad s^(-1)", true, RAD_S),
    sp("rad s-1", true, RAD_S),
    sp("rad s⁻¹", true, RAD_S),
    sp("rad/s", true, RAD_S),
    sp("rad/sec", true, RAD_S),
    sp("rad/second", true, RAD_S),
    sp("rad per s", true, RAD_S),
    sp("rad per sec", true, RAD_S),
    sp("rad per second", true, RAD_S),
    sp("radians/s", true, RAD_S),
    sp("radians/sec", true, RAD_S),
    sp("radians/second", true, RAD_S),
    sp("radians per s", true, RAD_S),
    sp("radians per sec", true, RAD_S),
    sp("radians per second", true, RAD_S),
    sp("radian per second", true, RAD_S),
    // Per second: an angular frequency or a frequency, as the question asks.
    sp("s^-1", false, PER_S),
    sp("s^(-1)", false, PER_S),
    sp("s-1", false, PER_S),
    sp("s⁻¹", false, PER_S),
    sp("sec^-1", true, PER_S),
    sp("sec⁻¹", true, PER_S),
    sp("/s", false, PER_S),
    sp("/sec", true, PER_S),
    sp("/second", true, PER_S),
    sp("per s", true, PER_S),
    sp("per sec", true, PER_S),
    sp("per second", true, PER_S),
    // Frequency.
    sp("Hz", true, HZ),
    sp("hertz", true, HZ),
    sp("cycles per second", true, HZ),
    sp("cycles/s", true, HZ),
    // Angles.
    sp("radians", true, RAD),
    sp("radian", true, RAD),
    sp("rad", true, RAD),
    sp("rads", true, RAD),
    sp("degrees", true, DEG),
    sp("degree", true, DEG),
    sp("degs", true, DEG),
    sp("deg", true, DEG),
    sp("°", false, DEG),
    // The ordinal sign many keyboards give for °, and the ring above.
    sp("º", false, DEG),
    sp("˚", false, DEG),
    // Damping.
    sp("kg s^-1", false, KG_S),
    sp("kg s^(-1)", false, KG_S),
    sp("kg s-1", false, KG_S),
    sp("kg s⁻¹", false, KG_S),
    sp("kg/s", false, KG_S),
    sp("kg/sec", false, KG_S),
    sp("kg per s", true, KG_S),
    sp("kg per sec", true, KG_S),
    sp("kg per second", true, KG_S),
    sp("kilograms per second", true, KG_S),
    sp("kilogram per second", true, KG_S),
    sp("N s/m", false, KG_S),
    sp("N s m^-1", false, KG_S),
    sp("N s m-1", false, KG_S),
    sp("N s m⁻¹", false, KG_S),
    sp("newton seconds per metre", true, KG_S),
    sp("newton seconds per meter", true, KG_S),
    // Stiffness.
    sp("N/m", false, N_M),
    sp("N m^-1", false, N_M),
    sp("N m-1", false, N_M),
    sp("N m⁻¹", false, N_M),
    sp("N per m", true, N_M),
    sp("newtons per metre", true, N_M),
    sp("newtons per meter", true, N_M),
    sp("newton per metre", true, N_M),
    sp("newton per meter", true, N_M),
    // Mass.
    sp("kg", false, KG),
    sp("kgs", false, KG),
    sp("kilograms", true, KG),
    sp("kilogram", true, KG),
    sp("kilogrammes", true, KG),
    // Speed.
    sp("m/s", false, M_S),
    sp("m/sec", false, M_S),
    sp("m s^-1", false, M_S),
    sp("m s^(-1)", false, M_S),
    sp("m s-1", false, M_S),
    sp("m s⁻¹", false, M_S),
    sp("m per s", true, M_S),
    sp("metres per second", true, M_S),
    sp("meters per second", true, M_S),
    sp("metre per second", true, M_S),
    sp("meter per second", true, M_S),
    // Length.
    sp("m", false, M),
    sp("metres", true, M),
    sp("meters", true, M),
    sp("metre", true, M),
    sp("meter", true, M),
    sp("cm", false, CM),
    sp("centimetres", true, CM),
    sp("centimeters", true, CM),
    sp("centimetre", true, CM),
    sp("centimeter", true, CM),
    sp("mm", false, MM),
    sp("millimetres", true, MM),
    sp("millimeters", true, MM),
    sp("millimetre", true, MM),
    sp("millimeter", true, MM),
    // Time.
    sp("s", false, S),
    sp("sec", true, S),
    sp("secs", true, S),
    sp("second", true, S),
    sp("seconds", true, S),
    sp("ms", false, MS),
    sp("msec", false, MS),
    sp("millisecond", true, MS),
    sp("milliseconds", true, MS),
    // Force, energy, power.
    sp("N", false, NEWTON),
    sp("newtons", true, NEWTON),
    sp("newton", true, NEWTON),
    sp("J", false, JOULE),
    sp("joules", true, JOULE),
    sp("joule", true, JOULE),
    sp("kJ", false, KJ),
    sp("kilojoules", true, KJ),
    sp("kilojoule", true, KJ),
    sp("mJ", false, MJ),
    sp("millijoules", true, MJ),
    sp("millijoule", true, MJ),
    sp("W", false, WATT),
    sp("watts", true, WATT),
    sp("watt", true, WATT),
    sp("kW", false, KW),
    sp("kilowatts", true, KW),
    sp("kilowatt", true, KW),
    sp("mW", false, MW),
    sp("milliwatts", true, MW),
    sp("milliwatt", true, MW),
];

/// The unit spelled at `chars[i..]`, and where it ends, if one is (followed by neither a
/// letter nor a digit).
pub(super) fn unit_at(chars: &[char], i: usize) -> Option<(Unit, usize)> {
    let mut best: Option<(Unit, usize)> = None;
    for s in SPELLINGS {
        if let Some(end) = spelled(chars, i, s) {
            let boundary = chars
                .get(end)
                .is_none_or(|c| !(c.is_alphanumeric() || *c == '_'));
            // A space inside a spelling may match no space at all, but never the space
            // after a value: "3 s 2" is not "3 s2".
            if boundary && best.is_none_or(|(_, e)| end > e) {
                best = Some((s.unit, end));
            }
        }
    }
    best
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
