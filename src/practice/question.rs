//! Topics, questions and marking.
//!
//! A mark ([`Mark`]) has a verdict (right within the tolerance, close within 2%, wrong),
//! the answer as read, the misconception it shows if any, and feedback that starts with
//! the echo (`Read as 35.4 cm = 0.354 m.`). Misconceptions come from the question's
//! traps ([`Trap::misconception`], for the mistakes only the question knows: ω0 for ω_r,
//! b/m for p, F0 for F0/m …) and from [`Question::generic_misconception`] (sign, 2π,
//! degrees, squares, swapped constants, phase lead, the arctan quadrant).
//!
//! A new topic needs: its id, label and lesson ([`Topic::id`], [`Topic::label`],
//! [`Topic::lesson_id`]); its [`AnswerKind`] ([`Topic::kind`]; `Function` for an answer
//! that is a function of t, with an [`Answer::Expression`]); the units of each value
//! ([`Topic::units`]); how to type it ([`Topic::answer_form`]). Its
//! [`Question::answer_text`] must be typable: the tests mark it for every topic.

use super::answer::{
    self, Answer, Category, ExpressionAnswer, Form, Function, ParseError, Reading, UnitKind, Value,
};
use crate::format;
use crate::model::{Analysis, Complementary, Params, Particular};
use num_complex::Complex64;
use serde::{Serialize, Serializer};
use std::f64::consts::PI;

/// Relative tolerance of every numeric answer: 3 significant figures.
pub const TOLERANCE: f64 = 0.005;

/// How answers are checked, in the words the Practice screen shows under each question.
pub fn tolerance_sentence() -> String {
    format!(
        "Checked to 3 significant figures (within {}%).",
        TOLERANCE * 100.0
    )
}

/// Beyond the tolerance and within this, an answer is "close": a rounding slip, not
/// counted wrong on the first try.
pub const CLOSE_TOLERANCE: f64 = 0.02;

/// The sentence shown with every question that has a numeric answer.
pub const TOLERANCE_NOTE: &str = "Answers within 0.5% (3 significant figures) are accepted; angles in radians unless you add deg.";

/// What a question asks about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Topic {
    NaturalFrequency,
    DampingCase,
    Roots,
    DampedFrequency,
    ResonantFrequency,
    Amplitude,
    Phase,
    Constants,
    QualityFactor,
    SteadyState,
    CriticalDamping,
    DesignDamping,
    Period,
    FrequencyHz,
    LogDecrement,
    SettlingTime,
    PeakAmplitude,
    EnergyPerCycle,
    AveragePower,
    PureResonance,
    GeneralSolution,
    ParticularSolution,
    IvpSolution,
    SineDrive,
    ConstantDrive,
    RegimeFromSolution,
}

/// The shape of a topic's answer, which decides how input is read and marked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AnswerKind {
    /// One real number.
    Real,
    /// One real number, or `none` when the quantity does not exist.
    RealOrNone,
    /// An angle in [0, π], in radians (or degrees with `deg`).
    Angle,
    /// Two complex roots, in either order.
    Roots,
    /// Two real numbers in a fixed order.
    Pair,
    /// A damping case.
    Case,
    /// A function of t, typed as an expression (the question's answer is an
    /// [`Answer::Expression`]).
    Function,
}

impl Topic {
    pub const ALL: [Topic; 26] = [
        Topic::NaturalFrequency,
        Topic::DampingCase,
        Topic::Roots,
        Topic::DampedFrequency,
        Topic::ResonantFrequency,
        Topic::Amplitude,
        Topic::Phase,
        Topic::Constants,
        Topic::QualityFactor,
        Topic::SteadyState,
        Topic::CriticalDamping,
        Topic::DesignDamping,
        Topic::Period,
        Topic::FrequencyHz,
        Topic::LogDecrement,
        Topic::SettlingTime,
        Topic::PeakAmplitude,
        Topic::EnergyPerCycle,
        Topic::AveragePower,
        Topic::PureResonance,
        Topic::GeneralSolution,
        Topic::ParticularSolution,
        Topic::IvpSolution,
        Topic::SineDrive,
        Topic::ConstantDrive,
        Topic::RegimeFromSolution,
    ];

    /// The machine name used in JSON and in the progress file.
    pub fn id(self) -> &'static str {
        match self {
            Topic::NaturalFrequency => "natural_frequency",
            Topic::DampingCase => "damping_case",
            Topic::Roots => "roots",
            Topic::DampedFrequency => "damped_frequency",
            Topic::ResonantFrequency => "resonant_frequency",
            Topic::Amplitude => "amplitude",
            Topic::Phase => "phase",
            Topic::Constants => "constants",
            Topic::QualityFactor => "quality_factor",
            Topic::SteadyState => "steady_state",
            Topic::CriticalDamping => "critical_damping",
            Topic::DesignDamping => "design_damping",
            Topic::Period => "period",
            Topic::FrequencyHz => "frequency_hz",
            Topic::LogDecrement => "log_decrement",
            Topic::SettlingTime => "settling_time",
            Topic::PeakAmplitude => "peak_amplitude",
            Topic::EnergyPerCycle => "energy_per_cycle",
            Topic::AveragePower => "average_power",
            Topic::PureResonance => "pure_resonance",
            Topic::GeneralSolution => "general_solution",
            Topic::ParticularSolution => "particular_solution",
            Topic::IvpSolution => "ivp_solution",
            Topic::SineDrive => "sine_drive",
            Topic::ConstantDrive => "constant_drive",
            Topic::RegimeFromSolution => "regime_from_solution",
        }
    }

    /// The words a student reads.
    pub fn label(self) -> &'static str {
        match self {
            Topic::NaturalFrequency => "natural frequency ω0",
            Topic::DampingCase => "damping case",
            Topic::Roots => "characteristic roots",
            Topic::DampedFrequency => "damped frequency ω_d",
            Topic::ResonantFrequency => "resonant frequency ω_r",
            Topic::Amplitude => "steady-state amplitude A",
            Topic::Phase => "phase lag φ",
            Topic::Constants => "constants c1, c2",
            Topic::QualityFactor => "quality factor Q",
            Topic::SteadyState => "steady state",
            Topic::CriticalDamping => "critical damping",
            Topic::DesignDamping => "designing the damper",
            Topic::Period => "period of the free motion",
            Topic::FrequencyHz => "frequency in Hz",
            Topic::LogDecrement => "logarithmic decrement",
            Topic::SettlingTime => "settling time",
            Topic::PeakAmplitude => "peak amplitude",
            Topic::EnergyPerCycle => "energy lost per cycle",
            Topic::AveragePower => "average power",
            Topic::PureResonance => "pure resonance",
            Topic::GeneralSolution => "general solution X(t)",
            Topic::ParticularSolution => "particular solution x_p(t)",
            Topic::IvpSolution => "initial-value problem X(t)",
            Topic::SineDrive => "a sine drive",
            Topic::ConstantDrive => "a constant force",
            Topic::RegimeFromSolution => "damping from a solution",
        }
    }

    pub fn from_id(id: &str) -> Option<Topic> {
        Topic::ALL.into_iter().find(|t| t.id() == id)
    }

    /// The shape most of this topic's answers take. A few topics ask some questions for a
    /// number and others for a function of t; [`Question::kind`] gives one question's.
    pub fn kind(self) -> AnswerKind {
        match self {
            Topic::NaturalFrequency
            | Topic::Amplitude
            | Topic::QualityFactor
            | Topic::CriticalDamping
            | Topic::DesignDamping
            | Topic::Period
            | Topic::FrequencyHz
            | Topic::LogDecrement
            | Topic::SettlingTime
            | Topic::PeakAmplitude
            | Topic::EnergyPerCycle
            | Topic::AveragePower
            | Topic::PureResonance
            | Topic::ConstantDrive => AnswerKind::Real,
            Topic::GeneralSolution
            | Topic::ParticularSolution
            | Topic::IvpSolution
            | Topic::SineDrive => AnswerKind::Function,
            Topic::RegimeFromSolution => AnswerKind::Case,
            Topic::DampedFrequency | Topic::ResonantFrequency => AnswerKind::RealOrNone,
            Topic::Phase => AnswerKind::Angle,
            Topic::Roots => AnswerKind::Roots,
            Topic::Constants | Topic::SteadyState => AnswerKind::Pair,
            Topic::DampingCase => AnswerKind::Case,
        }
    }

    /// The kind of quantity of each value of the answer (the last one repeats), which
    /// decides the units a student may type with it: `2.65 rad/s`, `35.4 cm`, `69.4°`.
    /// A new topic adds its line here; see [`UnitKind`] for the units of each kind.
    pub fn units(self) -> &'static [UnitKind] {
        match self {
            Topic::NaturalFrequency
            | Topic::DampedFrequency
            | Topic::ResonantFrequency
            | Topic::Roots => &[UnitKind::AngularFrequency],
            Topic::Amplitude => &[UnitKind::Length],
            Topic::Phase => &[UnitKind::Angle],
            Topic::Constants => &[UnitKind::Constant, UnitKind::Constant],
            Topic::SteadyState => &[UnitKind::Length, UnitKind::AngularFrequency],
            Topic::QualityFactor
            | Topic::DampingCase
            | Topic::RegimeFromSolution
            | Topic::LogDecrement => &[UnitKind::Number],
            Topic::CriticalDamping => &[UnitKind::Coefficient],
            Topic::DesignDamping => &[UnitKind::Damping],
            Topic::Period | Topic::SettlingTime => &[UnitKind::Time],
            Topic::FrequencyHz => &[UnitKind::Frequency],
            Topic::PeakAmplitude
            | Topic::PureResonance
            | Topic::GeneralSolution
            | Topic::ParticularSolution
            | Topic::IvpSolution
            | Topic::SineDrive
            | Topic::ConstantDrive => &[UnitKind::Length],
            Topic::EnergyPerCycle => &[UnitKind::Energy],
            Topic::AveragePower => &[UnitKind::Power],
        }
    }

    /// How to type this topic's answer, shown under the question.
    pub fn answer_form(self) -> &'static str {
        match self {
            Topic::NaturalFrequency => "a number in s⁻¹, e.g. 3 or sqrt(7)",
            Topic::DampingCase => {
                "undamped, underdamped, critically damped or overdamped (a prefix such as crit will do)"
            }
            Topic::Roots => {
                "both roots: -1 + 2.83i, -1 - 2.83i, or -1 ± 2.83i, or -1, -9 for real roots"
            }
            Topic::DampedFrequency => {
                "a number in s⁻¹, or none if the free motion does not oscillate"
            }
            Topic::ResonantFrequency => "a number in s⁻¹, or none if A(ω) has no peak",
            Topic::Amplitude => "a number in m, e.g. 0.3536 or 1/sqrt(8)",
            Topic::Phase => "an angle between 0 and π: radians (1.209, pi/2) or degrees (69.3deg)",
            Topic::Constants => "c1, c2 (two numbers separated by a comma)",
            Topic::SteadyState => {
                "A, ω: the amplitude (m) and angular frequency (s⁻¹) of what remains"
            }
            Topic::QualityFactor => "a number, e.g. 1.5",
            Topic::CriticalDamping => "a number in the unit asked for (kg/s, kg or N/m)",
            Topic::DesignDamping => "a number in kg/s (N·s/m)",
            Topic::Period => "a number in s, e.g. 2.375 or 2pi/sqrt(7)",
            Topic::FrequencyHz => "a number in Hz (cycles per second), e.g. 0.4211",
            Topic::LogDecrement => "a number (a ratio, a decrement, or b in kg/s, as asked)",
            Topic::SettlingTime => "a number in s",
            Topic::PeakAmplitude => "a number in m, e.g. 0.0525",
            Topic::EnergyPerCycle => "a number in J",
            Topic::AveragePower => "a number in W, or in s⁻¹ where the question asks for ω",
            Topic::PureResonance => {
                "a number (m/s or s) or, where asked, an expression in t such as 0.05 t sin(3t)"
            }
            Topic::GeneralSolution => {
                "an expression in t with free constants A, B (or c1, c2), e.g. e^(-t)(A cos(2.828t) + B sin(2.828t)) + 0.3536 cos(2.646t - 1.209)"
            }
            Topic::ParticularSolution => {
                "an expression in t, e.g. 0.3536 cos(2.646t - 1.209) or 0.125 cos(3t) + 0.33 sin(3t)"
            }
            Topic::IvpSolution => {
                "an expression in t with every constant found, e.g. 0.3536 cos(2.646t - 1.209) + e^(-t)(0.1 cos(2.828t) - 0.2 sin(2.828t))"
            }
            Topic::SineDrive => {
                "an expression in t such as 0.3536 sin(2t - 1.209), or a number where the question asks for one"
            }
            Topic::ConstantDrive => {
                "a number in m or, where asked, an expression in t such as 0.02 - 0.02 e^(-t)(cos(3t) + 0.33 sin(3t))"
            }
            Topic::RegimeFromSolution => {
                "undamped, underdamped, critically damped or overdamped (a prefix such as crit will do)"
            }
        }
    }
}

impl Topic {
    /// The id (`id = "…"` in its file) of the lesson that teaches this topic, so the tutor
    /// can open it with the question's parameters loaded.
    pub fn lesson_id(self) -> &'static str {
        match self {
            Topic::NaturalFrequency => "modelling",
            Topic::DampingCase | Topic::Roots | Topic::DampedFrequency => "complementary",
            Topic::ResonantFrequency | Topic::QualityFactor => "resonant-frequency",
            Topic::Amplitude | Topic::Phase => "amplitude-phase",
            Topic::Constants => "initial-conditions",
            Topic::SteadyState => "steady-state",
            Topic::CriticalDamping | Topic::RegimeFromSolution => "complementary",
            Topic::Period | Topic::FrequencyHz | Topic::LogDecrement => "complementary",
            Topic::DesignDamping | Topic::PeakAmplitude => "resonant-frequency",
            Topic::EnergyPerCycle | Topic::AveragePower => "energy-power",
            Topic::SettlingTime => "steady-state",
            Topic::PureResonance => "exponential-response",
            Topic::ParticularSolution | Topic::SineDrive | Topic::ConstantDrive => {
                "exponential-response"
            }
            Topic::GeneralSolution => "general-solution",
            Topic::IvpSolution => "initial-conditions",
        }
    }
}

impl Serialize for Topic {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.id())
    }
}

/// A known wrong answer and what it shows the student got wrong.
#[derive(Debug, Clone, PartialEq)]
pub struct Trap {
    pub answer: Answer,
    pub explanation: String,
    /// The named mistake behind it, where it is one of the documented list.
    pub misconception: Option<Misconception>,
}

/// A named mistake that a wrong answer can reveal. The ids are a contract (`--mark
/// --json` reports them).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Misconception {
    /// ω0 given for ω_r.
    NaturalForResonant,
    /// ω_d given for ω_r.
    DampedForResonant,
    /// ω0 given for ω_d.
    NaturalForDamped,
    /// ω_r given for ω0.
    ResonantForNatural,
    /// The right size with the wrong sign.
    Sign,
    /// f = ω/2π given for ω, or the reverse.
    Hertz,
    /// A degree value typed as radians, or the reverse.
    DegreesRadians,
    /// arctan without the +π past ω0.
    ArctanQuadrant,
    /// b/m used where p = b/(2m).
    BOverMForP,
    /// ω0² given for ω0 (a square for its root).
    Squared,
    /// F0/k and F0/m confused in the amplitude.
    ForgotMass,
    /// c1 and c2 swapped.
    SwappedConstants,
    /// A phase lead given instead of a lag.
    PhaseLead,
    /// ω_r given where the drive's power peaks (at ω0): power in phase with the
    /// displacement rather than the velocity.
    PowerAtResonant,
}

impl Misconception {
    pub const ALL: [Misconception; 14] = [
        Misconception::NaturalForResonant,
        Misconception::DampedForResonant,
        Misconception::NaturalForDamped,
        Misconception::ResonantForNatural,
        Misconception::Sign,
        Misconception::Hertz,
        Misconception::DegreesRadians,
        Misconception::ArctanQuadrant,
        Misconception::BOverMForP,
        Misconception::Squared,
        Misconception::ForgotMass,
        Misconception::SwappedConstants,
        Misconception::PhaseLead,
        Misconception::PowerAtResonant,
    ];

    /// The machine name, as `--mark --json` reports it.
    pub fn id(self) -> &'static str {
        match self {
            Misconception::NaturalForResonant => "natural_for_resonant",
            Misconception::DampedForResonant => "damped_for_resonant",
            Misconception::NaturalForDamped => "natural_for_damped",
            Misconception::ResonantForNatural => "resonant_for_natural",
            Misconception::Sign => "sign",
            Misconception::Hertz => "hertz",
            Misconception::DegreesRadians => "degrees_radians",
            Misconception::ArctanQuadrant => "arctan_quadrant",
            Misconception::BOverMForP => "b_over_m_for_p",
            Misconception::Squared => "squared",
            Misconception::ForgotMass => "forgot_mass",
            Misconception::SwappedConstants => "swapped_constants",
            Misconception::PhaseLead => "phase_lead",
            Misconception::PowerAtResonant => "power_at_resonant",
        }
    }

    pub fn from_id(id: &str) -> Option<Misconception> {
        Misconception::ALL.into_iter().find(|m| m.id() == id)
    }

    /// What the mistake is, in one line for the student.
    pub fn explanation(self) -> &'static str {
        match self {
            Misconception::NaturalForResonant => {
                "That is ω0 = √(k/m); with damping the driven amplitude peaks lower, at ω_r = √(ω0² − 2p²)."
            }
            Misconception::DampedForResonant => {
                "That is ω_d = √(ω0² − p²), the free oscillation's frequency; the driven peak is at ω_r = √(ω0² − 2p²)."
            }
            Misconception::NaturalForDamped => {
                "That is ω0; damping slows the free oscillation to ω_d = √(ω0² − p²)."
            }
            Misconception::ResonantForNatural => {
                "That is ω_r, where the driven amplitude peaks; ω0 = √(k/m) leaves the damping out."
            }
            Misconception::Sign => {
                "The size is right but the sign is wrong: check the signs in your working."
            }
            Misconception::Hertz => {
                "That is off by a factor 2π: f = ω/(2π) counts cycles per second (Hz), ω is in rad/s."
            }
            Misconception::DegreesRadians => {
                "That is the right angle in the other unit: a number alone is read in radians; write deg or ° after degrees."
            }
            Misconception::ArctanQuadrant => {
                "arctan alone gives an angle in (−π/2, π/2); past ω0, Re p(iω) < 0 puts the lag in the second quadrant: φ = π + arctan(2pω/(ω0² − ω²))."
            }
            Misconception::BOverMForP => "That uses b/m where p = b/(2m): halve it.",
            Misconception::Squared => {
                "That is the square of the answer (or its square root): check the square root, as in ω0 = √(k/m)."
            }
            Misconception::ForgotMass => {
                "Divide the equation by m first: the drive is F0/m, so A = (F0/m)/|p(iω)|."
            }
            Misconception::SwappedConstants => {
                "Those are the right constants in the wrong order: c1 goes first, c2 second."
            }
            Misconception::PhaseLead => {
                "That is a lead, not a lag: the response lags the drive by φ = arg p(iω), between 0 and π."
            }
            Misconception::PowerAtResonant => {
                "That is ω_r, where the amplitude peaks; power is force times velocity, largest with F in phase with x' (φ = 90°), at ω0 exactly."
            }
        }
    }

    /// The lesson that covers this mistake, as the feedback names it: "lesson 6, The
    /// resonant frequency" (the lesson's id when the built-in lessons cannot be read).
    pub fn lesson(self) -> String {
        lesson_name(self.topic().lesson_id())
    }

    /// The topic whose lesson covers this mistake (the lesson the feedback points to).
    pub fn topic(self) -> Topic {
        match self {
            Misconception::NaturalForResonant
            | Misconception::DampedForResonant
            | Misconception::ResonantForNatural => Topic::ResonantFrequency,
            Misconception::NaturalForDamped | Misconception::BOverMForP => Topic::Roots,
            Misconception::Squared => Topic::NaturalFrequency,
            Misconception::Hertz | Misconception::Sign => Topic::NaturalFrequency,
            Misconception::DegreesRadians
            | Misconception::ArctanQuadrant
            | Misconception::PhaseLead => Topic::Phase,
            Misconception::ForgotMass => Topic::Amplitude,
            Misconception::SwappedConstants => Topic::Constants,
            Misconception::PowerAtResonant => Topic::AveragePower,
        }
    }
}

impl Serialize for Misconception {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.id())
    }
}

/// The force on the wing. The model's F0·cos(ωt) covers all three: a sine drive is a
/// cosine drive a quarter period late, and a constant force is ω = 0.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Drive {
    #[default]
    Cos,
    /// F0·sin(ωt).
    Sin,
    /// A constant force F0 (a weight).
    Constant,
}

impl Drive {
    /// The id in the question JSON's `params.drive` (absent for `Cos`).
    pub fn id(self) -> &'static str {
        match self {
            Drive::Cos => "cos",
            Drive::Sin => "sin",
            Drive::Constant => "constant",
        }
    }
}

/// One generated question. Every number in it comes from the [`Analysis`] of `params`.
#[derive(Debug, Clone, PartialEq)]
pub struct Question {
    pub topic: Topic,
    /// The question with its numbers (Unicode).
    pub prompt: String,
    pub params: Params,
    /// The force's time dependence; the question JSON adds `"drive"` to `params` unless
    /// it is the usual cosine.
    pub drive: Drive,
    /// The kind of quantity of each value of the answer (the last repeats): the topic's
    /// ([`Topic::units`]) unless this question asks for another (the b, m or k that
    /// makes the wing critical; a decrement or the b behind it).
    pub units: &'static [UnitKind],
    /// In SI units and radians: roots as [re1, im1, re2, im2], constants as [c1, c2],
    /// steady_state as [A, ω] (amplitude and angular frequency of the term that survives).
    pub answer: Answer,
    /// Relative: [`TOLERANCE`].
    pub tolerance: f64,
    /// Up to three, each the next step of the derivation with the numbers filled in.
    pub hints: Vec<String>,
    /// The worked solution, one step per line.
    pub solution: String,
    /// Known mistakes, recognised when marking.
    pub traps: Vec<Trap>,
}

/// How an answer was judged.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Verdict {
    /// Within the tolerance (0.5%).
    Right,
    /// Off by more than the tolerance but within [`CLOSE_TOLERANCE`] (2%): a rounding slip.
    Close,
    Wrong,
}

impl Verdict {
    /// `right`, `close` or `wrong`, as `--mark --json` reports it.
    pub fn id(self) -> &'static str {
        match self {
            Verdict::Right => "right",
            Verdict::Close => "close",
            Verdict::Wrong => "wrong",
        }
    }
}

/// The mark of one readable answer.
#[derive(Debug, Clone, PartialEq)]
pub struct Mark {
    pub verdict: Verdict,
    /// `verdict == Verdict::Right`.
    pub correct: bool,
    /// The named mistake the answer shows, where it matches one.
    pub misconception: Option<Misconception>,
    /// The answer as the program read it: `3`, `35.4 cm = 0.354 m`, `69.4°`,
    /// `0.354cos(2.65t − 1.21)`, `critically damped`.
    pub read_as: String,
    /// For the student: the answer as read, then the verdict and why (one to three
    /// sentences).
    pub feedback: String,
}

/// A function of t is right within this many times the question's tolerance (see
/// [`Question::check_function`]).
pub const FUNCTION_TOLERANCE_FACTOR: f64 = 2.0;

/// The sentence of a "close" verdict.
pub const CLOSE_NOTE: &str = "Close — check your rounding, give 3 significant figures.";

/// The lesson with id `id` as feedback names it ("lesson 6, The resonant frequency"),
/// from the built-in lessons' ids, numbers and titles, read once (the id when they
/// cannot be read).
fn lesson_name(id: &str) -> String {
    use std::sync::OnceLock;
    static TITLES: OnceLock<Vec<(String, String)>> = OnceLock::new();
    let titles = TITLES.get_or_init(|| {
        crate::lessons::builtin()
            .map(|ls| ls.into_iter().map(|l| (l.id, l.title)).collect())
            .unwrap_or_default()
    });
    titles
        .iter()
        .enumerate()
        .find(|(_, (lesson, _))| lesson == id)
        .map(|(i, (_, title))| format!("lesson {}, {title}", i + 1))
        .unwrap_or_else(|| format!("the lesson {id}"))
}

impl Question {
    /// The kind of the `i`-th value of the answer.
    pub fn unit_of(&self, i: usize) -> UnitKind {
        self.units
            .get(i)
            .or(self.units.last())
            .copied()
            .unwrap_or(UnitKind::Number)
    }

    /// The shape of this question's answer: the topic's, except where a topic asks some
    /// questions for a number and others for a function of t.
    pub fn kind(&self) -> AnswerKind {
        match &self.answer {
            Answer::Expression(_) => AnswerKind::Function,
            Answer::Numbers(_) if self.topic.kind() == AnswerKind::Function => AnswerKind::Real,
            _ => self.topic.kind(),
        }
    }

    pub fn analysis(&self) -> Analysis {
        Analysis::new(&self.params)
    }

    /// The expected answer written for people, e.g. `2.646`, `-1 ± 2.828i`, `none`.
    pub fn answer_text(&self) -> String {
        let n = format::num;
        match &self.answer {
            Answer::Category(c) => c.label().to_string(),
            Answer::Expression(e) => e.text.clone(),
            Answer::Numbers(v) => match (self.topic, v.as_slice()) {
                (Topic::Roots, [a, b, c, d]) => {
                    let (r1, r2) = (Complex64::new(*a, *b), Complex64::new(*c, *d));
                    if r1.im != 0.0 && (r1.conj() - r2).norm() == 0.0 {
                        format!("{} ± {}i", n(r1.re), n(r1.im.abs()))
                    } else if r1 == r2 {
                        let r = format::complex(r1, 4);
                        format!("{r}, {r}")
                    } else {
                        format!("{}, {}", format::complex(r1, 4), format::complex(r2, 4))
                    }
                }
                (Topic::Phase, [phi]) => format!("{} rad", n(*phi)),
                (Topic::SteadyState, [a, w]) => format!("A = {} m, ω = {} s⁻¹", n(*a), n(*w)),
                (Topic::Constants, [c1, c2]) => format!("c1 = {}, c2 = {}", n(*c1), n(*c2)),
                (_, vs) => vs.iter().map(|&x| n(x)).collect::<Vec<_>>().join(", "),
            },
        }
    }

    /// The answer a student gets by working exactly from the rounded numbers the prompt
    /// prints, where that can differ from the exact answer by more than the tolerance:
    /// the constants c1, c2 from x_p written to 4 figures (its amplitude, phase and ω)
    /// and the basis numbers p, ω_d, r1, r2 or ω0 written to 4 figures. Small constants
    /// are differences of larger numbers, so rounding x_p can move them by several
    /// percent.
    pub fn printed_working(&self) -> Option<Answer> {
        if self.topic != Topic::Constants {
            return None;
        }
        let a = self.analysis();
        let Particular::Steady {
            amplitude, phase, ..
        } = a.particular
        else {
            return None;
        };
        let r = |x: f64| format::num(x).parse::<f64>().unwrap_or(x);
        let (signed, phi, omega) = (
            r(amplitude.copysign(a.params.force)),
            r(phase),
            r(a.params.omega),
        );
        // x_p = s·cos(ωt − φ): x_p(0) = s·cos φ, x_p'(0) = s·ω·sin φ.
        let (xp0, vp0) = (signed * phi.cos(), signed * omega * phi.sin());
        let basis = match a.complementary {
            Complementary::Underdamped { p, omega_d } => Complementary::Underdamped {
                p: r(p),
                omega_d: r(omega_d),
            },
            Complementary::Critical { p } => Complementary::Critical { p: r(p) },
            Complementary::Overdamped { r1, r2 } => Complementary::Overdamped {
                r1: r(r1),
                r2: r(r2),
            },
            Complementary::Undamped { omega0 } => Complementary::Undamped { omega0: r(omega0) },
            Complementary::FreeMass => Complementary::FreeMass,
        };
        let (c1, c2) = basis.constants(a.params.x0 - xp0, a.params.v0 - vp0);
        (c1.is_finite() && c2.is_finite()).then(|| Answer::Numbers(vec![c1, c2]))
    }

    /// The lesson the feedback on `m` points to: [`Misconception::lesson`], except that a
    /// slip any topic can show (`sign`, `squared`) points to this question's own lesson.
    pub fn lesson_for(&self, m: Misconception) -> String {
        match m {
            Misconception::Sign | Misconception::Squared => lesson_name(self.topic.lesson_id()),
            _ => m.lesson(),
        }
    }

    /// How to type this question's answer: its topic's form, or for a function of t the
    /// form of an expression (with free constants where the answer has them).
    pub fn answer_form(&self) -> &'static str {
        match &self.answer {
            Answer::Expression(e) if e.basis.is_empty() => {
                "a function of t, e.g. 0.354cos(2.65t − 1.21) or 0.125cos(2.65t) + 0.331sin(2.65t)"
            }
            Answer::Expression(_) => {
                "a function of t with free constants, e.g. e^(−t)(A cos(2.83t) + B sin(2.83t)) + 0.354cos(2.65t − 1.21)"
            }
            // A topic whose forms ask for different quantities names the one asked.
            _ if self.units != self.topic.units() => match self.units.first() {
                Some(UnitKind::Damping) => "a number in kg/s (N·s/m)",
                Some(UnitKind::Mass) => "a number in kg",
                Some(UnitKind::Stiffness) => "a number in N/m",
                Some(UnitKind::AngularFrequency) => "a number in s⁻¹ (rad/s)",
                Some(UnitKind::Velocity) => "a number in m/s",
                Some(UnitKind::Time) => "a number in s",
                _ => self.topic.answer_form(),
            },
            _ => self.topic.answer_form(),
        }
    }

    /// The expected answer as the feedback shows it: [`Question::answer_text`] with the
    /// degrees of an angle and the word for a double root.
    pub fn answer_shown(&self) -> String {
        let text = self.answer_text();
        match (&self.answer, self.topic.kind()) {
            (Answer::Numbers(v), AnswerKind::Angle) if v.len() == 1 => {
                format!("{text} ({})", format::degrees(v[0]))
            }
            (Answer::Numbers(_), AnswerKind::Roots) if self.repeated_root() => {
                format!("{text} (a double root)")
            }
            _ => text,
        }
    }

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
        match (self.topic.kind(), e.as_slice()) {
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

    fn repeated_root(&self) -> bool {
        matches!(&self.answer, Answer::Numbers(v) if v.len() == 4 && v[0] == v[2] && v[1] == v[3])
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
    Word(Category),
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
fn fit_error(times: &[f64], reference: &[f64], target: &[f64], columns: &[Vec<f64>]) -> f64 {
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
