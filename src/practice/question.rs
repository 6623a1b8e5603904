//! Topics, questions and their misconceptions: what a question is, before it is marked.
//!
//! A new topic needs: its id, label and lesson ([`Topic::id`], [`Topic::label`],
//! [`Topic::lesson_id`]); its [`AnswerKind`] ([`Topic::kind`]; `Function` for an answer
//! that is a function of t, with an [`Answer::Expression`]); the units of each value
//! ([`Topic::units`]); how to type it ([`Topic::answer_form`]). Its
//! [`Question::answer_text`] must be typable: the tests mark it for every topic.

use super::answer::{Answer, UnitKind};
use crate::format;
use crate::model::{Analysis, Complementary, Params, Particular};
use num_complex::Complex64;
use serde::{Serialize, Serializer};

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
    TrialCoefficients,
    FirstOrderSystem,
    EulerStep,
    TimeOfEvent,
    ParameterRange,
    InverseProblem,
    Bandwidth,
    EnergyDecayQ,
    /// A question in parts: the complementary function, a trial particular integral, the
    /// general solution, the initial-value problem, the motion for large t.
    PaperTrialIvp,
    /// In parts: the complex replacement, z_p by the exponential response formula, x_p in
    /// amplitude–phase form, the amplitude and lag at another ω.
    PaperErf,
    /// In parts, b = 0 and ω = ω0: the complementary function, a particular integral with
    /// the factor t, the general solution, the growth as t grows.
    PaperPureResonance,
    /// In parts: the equilibrium under a constant load, the complementary function, the
    /// motion from rest, the first instantaneous rest.
    PaperConstantLoad,
    /// In parts: the damping case for a given b, the critical b, the range of b that
    /// oscillates, ω_d for a given b.
    PaperDampingDesign,
    /// In parts: A(ω), "show that" the peak is at √(ω0² − 2p²), the peak amplitude, the
    /// half-power bandwidth.
    PaperResonancePeak,
    /// In parts: the amplitude, the energy lost per cycle, the mean power, Q from energy.
    PaperEnergy,
    /// In parts: the constants of a given trial, the general solution, the motion for
    /// large t.
    PaperVerifyTrial,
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
    /// One complex number `a + bi` (the answer is `[re, im]`), as p(iω) or the complex
    /// constant of z_p: set by [`Question::shape`], no topic has it.
    Complex,
}

impl Topic {
    /// Every topic: the single questions, then the questions in parts.
    pub const ALL: [Topic; 42] = {
        let mut all = [Topic::NaturalFrequency; 42];
        let mut i = 0;
        while i < all.len() {
            all[i] = if i < Topic::SINGLE.len() {
                Topic::SINGLE[i]
            } else {
                Topic::STRUCTURED[i - Topic::SINGLE.len()]
            };
            i += 1;
        }
        all
    };

    /// The topics of questions in parts ([`crate::practice::StructuredQuestion`]).
    pub const STRUCTURED: [Topic; 8] = [
        Topic::PaperTrialIvp,
        Topic::PaperErf,
        Topic::PaperPureResonance,
        Topic::PaperConstantLoad,
        Topic::PaperDampingDesign,
        Topic::PaperResonancePeak,
        Topic::PaperEnergy,
        Topic::PaperVerifyTrial,
    ];

    /// Whether this topic's questions come in parts.
    pub fn is_structured(self) -> bool {
        Topic::STRUCTURED.contains(&self)
    }

    /// The topics of single questions, one answer each.
    pub const SINGLE: [Topic; 34] = [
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
        Topic::TrialCoefficients,
        Topic::FirstOrderSystem,
        Topic::EulerStep,
        Topic::TimeOfEvent,
        Topic::ParameterRange,
        Topic::InverseProblem,
        Topic::Bandwidth,
        Topic::EnergyDecayQ,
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
            Topic::TrialCoefficients => "trial_coefficients",
            Topic::FirstOrderSystem => "first_order_system",
            Topic::EulerStep => "euler_step",
            Topic::TimeOfEvent => "time_of_event",
            Topic::ParameterRange => "parameter_range",
            Topic::InverseProblem => "inverse_problem",
            Topic::Bandwidth => "bandwidth",
            Topic::EnergyDecayQ => "energy_decay_q",
            Topic::PaperTrialIvp => "paper_trial_ivp",
            Topic::PaperErf => "paper_erf",
            Topic::PaperPureResonance => "paper_pure_resonance",
            Topic::PaperConstantLoad => "paper_constant_load",
            Topic::PaperDampingDesign => "paper_damping_design",
            Topic::PaperResonancePeak => "paper_resonance_peak",
            Topic::PaperEnergy => "paper_energy",
            Topic::PaperVerifyTrial => "paper_verify_trial",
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
            Topic::TrialCoefficients => "trial function C, D",
            Topic::FirstOrderSystem => "first-order system",
            Topic::EulerStep => "Euler's method",
            Topic::TimeOfEvent => "time of an event",
            Topic::ParameterRange => "range of a parameter",
            Topic::InverseProblem => "parameters from a solution",
            Topic::Bandwidth => "3 dB and half-power points",
            Topic::EnergyDecayQ => "Q from energy decay",
            Topic::PaperTrialIvp => "in parts: trial PI and IVP",
            Topic::PaperErf => "in parts: exponential response",
            Topic::PaperPureResonance => "in parts: pure resonance",
            Topic::PaperConstantLoad => "in parts: a constant load",
            Topic::PaperDampingDesign => "in parts: choosing damping",
            Topic::PaperResonancePeak => "in parts: the resonance peak",
            Topic::PaperEnergy => "in parts: energy, power, Q",
            Topic::PaperVerifyTrial => "in parts: a given trial",
        }
    }

    pub fn from_id(id: &str) -> Option<Topic> {
        Topic::ALL.into_iter().find(|t| t.id() == id)
    }

    /// The shape most of this topic's answers take. A few topics ask some questions for a
    /// number and others for a function of t; [`Question::kind`] gives one question's. A
    /// question in parts has an answer per part, each with its own shape (its part's
    /// question's); for these topics this is the shape most of their parts take, a
    /// function of t.
    pub fn kind(self) -> AnswerKind {
        match self {
            Topic::PaperTrialIvp
            | Topic::PaperErf
            | Topic::PaperPureResonance
            | Topic::PaperConstantLoad
            | Topic::PaperDampingDesign
            | Topic::PaperResonancePeak
            | Topic::PaperEnergy
            | Topic::PaperVerifyTrial => AnswerKind::Function,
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
            | Topic::ConstantDrive
            | Topic::EulerStep
            | Topic::TimeOfEvent
            | Topic::ParameterRange
            | Topic::InverseProblem
            | Topic::Bandwidth
            | Topic::EnergyDecayQ => AnswerKind::Real,
            Topic::GeneralSolution
            | Topic::ParticularSolution
            | Topic::IvpSolution
            | Topic::SineDrive => AnswerKind::Function,
            Topic::RegimeFromSolution => AnswerKind::Case,
            Topic::DampedFrequency | Topic::ResonantFrequency => AnswerKind::RealOrNone,
            Topic::Phase => AnswerKind::Angle,
            Topic::Roots => AnswerKind::Roots,
            Topic::Constants | Topic::SteadyState | Topic::TrialCoefficients => AnswerKind::Pair,
            // The matrix's two free entries; its eigenvalues are asked as roots (four
            // numbers, see `Question::kind`).
            Topic::FirstOrderSystem => AnswerKind::Pair,
            Topic::DampingCase => AnswerKind::Case,
        }
    }

    /// The kind of quantity of each value of the answer (the last one repeats), which
    /// decides the units a student may type with it: `2.65 rad/s`, `35.4 cm`, `69.4°`.
    /// A new topic adds its line here; see [`UnitKind`] for the units of each kind.
    pub fn units(self) -> &'static [UnitKind] {
        match self {
            // Each part has its own (its question's).
            Topic::PaperTrialIvp
            | Topic::PaperErf
            | Topic::PaperPureResonance
            | Topic::PaperConstantLoad
            | Topic::PaperDampingDesign
            | Topic::PaperResonancePeak
            | Topic::PaperEnergy
            | Topic::PaperVerifyTrial => &[UnitKind::Length],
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
            Topic::TrialCoefficients => &[UnitKind::Length, UnitKind::Length],
            // −k/m in s⁻² and −b/m in s⁻¹: numbers here, so no unit of one is refused.
            Topic::FirstOrderSystem => &[UnitKind::Number, UnitKind::Number],
            Topic::EulerStep | Topic::InverseProblem | Topic::ParameterRange => &[UnitKind::Number],
            Topic::TimeOfEvent => &[UnitKind::Time],
            Topic::Bandwidth => &[UnitKind::AngularFrequency],
            Topic::EnergyDecayQ => &[UnitKind::Number],
        }
    }

    /// How to type this topic's answer, shown under the question.
    pub fn answer_form(self) -> &'static str {
        match self {
            Topic::PaperTrialIvp
            | Topic::PaperErf
            | Topic::PaperPureResonance
            | Topic::PaperConstantLoad
            | Topic::PaperDampingDesign
            | Topic::PaperResonancePeak
            | Topic::PaperEnergy
            | Topic::PaperVerifyTrial => "one answer a part, each in the form its part asks for",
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
            Topic::TrialCoefficients => "C, D (two numbers separated by a comma)",
            Topic::FirstOrderSystem => {
                "the two entries of the bottom row, e.g. -9, -2; or both eigenvalues, e.g. -1 ± 2.83i"
            }
            Topic::EulerStep => "a number (m, m/s, or a percentage without the % sign), as asked",
            Topic::TimeOfEvent => "a number in s",
            Topic::ParameterRange => {
                "a number in the unit asked for (kg/s, N/m or kg), or the range it bounds (b < … or b > …)"
            }
            Topic::InverseProblem => "a number in the unit asked for (kg/s, N/m or kg)",
            Topic::Bandwidth => "a number in s⁻¹ (rad/s)",
            Topic::EnergyDecayQ => "a number (Q), or b in kg/s where the question asks for it",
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
            Topic::ParticularSolution => "exponential-response",
            // The trial function's lesson works the sine drive and the constant force.
            Topic::SineDrive | Topic::ConstantDrive => "trial-function",
            Topic::GeneralSolution => "general-solution",
            Topic::IvpSolution => "initial-conditions",
            Topic::TrialCoefficients => "trial-function",
            Topic::FirstOrderSystem | Topic::EulerStep => "first-order-system",
            Topic::TimeOfEvent | Topic::ParameterRange | Topic::InverseProblem => "complementary",
            Topic::Bandwidth => "resonant-frequency",
            Topic::EnergyDecayQ => "energy-power",
            Topic::PaperTrialIvp | Topic::PaperVerifyTrial => "trial-function",
            Topic::PaperErf | Topic::PaperPureResonance => "exponential-response",
            Topic::PaperConstantLoad => "initial-conditions",
            Topic::PaperDampingDesign => "complementary",
            Topic::PaperResonancePeak => "resonant-frequency",
            Topic::PaperEnergy => "energy-power",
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
    /// The initial conditions fitted to the complementary function alone, before x_p was
    /// added (x_c(0) = x(0) instead of x(0) − x_p(0)).
    InitialConditionsOnCf,
    /// The transient left out of a general solution or an initial-value solution.
    TransientDropped,
    /// The ½ left out of an energy or a mean power (the mean of sin² over a cycle).
    MissingHalf,
    /// The static deflection F0/k given as the amplitude of the forced oscillation.
    StaticForAmplitude,
    /// An energy (per cycle) given for a power, or the reverse.
    EnergyForPower,
    /// The rule of thumb 4/p given for a settling time that can be worked exactly.
    RuleOfThumb,
    /// An intermediate value rounded (to 2 or 3 figures) and carried into a later step.
    RoundedIntermediate,
    /// 2p and ω0² (or the matrix's entries) read off b and k, not b/m and k/m.
    NotDividedByM,
    /// A trial with one term only (C cos ωt without D sin ωt).
    OneTrialTerm,
    /// No factor t where the trial is already in the complementary function.
    NoTFactor,
    /// Euler's x updated with the new v instead of the one at the start of the step.
    EulerNewSlope,
    /// One Euler step too few or too many.
    EulerStepCount,
    /// A percentage error measured against the estimate, not the exact value.
    ErrorOfEstimate,
    /// √(2mk), where the peak goes, and 2√(mk), where oscillation ends, confused.
    PeakForCritical,
    /// The 3 dB points of A and the half-power points of P confused.
    BandwidthDefinition,
    /// Energy taken to fall at the amplitude's rate p rather than 2p.
    EnergyAtAmplitudeRate,
    /// ω_d taken for ω0 when reading k off a solution.
    DampedForNatural,
    /// The first zero of a released wing put at a quarter period.
    QuarterPeriod,
    /// Real roots (two exponentials) given where the auxiliary equation's roots are
    /// complex.
    RealRootsForComplex,
    /// A complementary function or general solution with the wrong number of arbitrary
    /// constants (a second-order equation has two).
    ConstantCount,
    /// x'(0) used without differentiating the particular integral.
    PiNotDifferentiated,
    /// A range on the wrong side of its boundary: b > 2√(mk) for the range of b in which
    /// the wing oscillates.
    RangeReversed,
}

impl Misconception {
    pub const ALL: [Misconception; 36] = [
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
        Misconception::InitialConditionsOnCf,
        Misconception::TransientDropped,
        Misconception::MissingHalf,
        Misconception::StaticForAmplitude,
        Misconception::EnergyForPower,
        Misconception::RuleOfThumb,
        Misconception::RoundedIntermediate,
        Misconception::NotDividedByM,
        Misconception::OneTrialTerm,
        Misconception::NoTFactor,
        Misconception::EulerNewSlope,
        Misconception::EulerStepCount,
        Misconception::ErrorOfEstimate,
        Misconception::PeakForCritical,
        Misconception::BandwidthDefinition,
        Misconception::EnergyAtAmplitudeRate,
        Misconception::DampedForNatural,
        Misconception::QuarterPeriod,
        Misconception::RealRootsForComplex,
        Misconception::ConstantCount,
        Misconception::PiNotDifferentiated,
        Misconception::RangeReversed,
    ];

    /// The mistake in a few words, for the record and the mark sheet.
    pub fn short(self) -> &'static str {
        match self {
            Misconception::NaturalForResonant => "ω0 given for ω_r",
            Misconception::DampedForResonant => "ω_d given for ω_r",
            Misconception::NaturalForDamped => "ω0 given for ω_d",
            Misconception::ResonantForNatural => "ω_r given for ω0",
            Misconception::Sign => "the right size with the wrong sign",
            Misconception::Hertz => "f = ω/2π and ω confused",
            Misconception::DegreesRadians => "degrees and radians confused",
            Misconception::ArctanQuadrant => "arctan without the +π past ω0",
            Misconception::BOverMForP => "b/m used where p = b/(2m)",
            Misconception::Squared => "a square given for its root",
            Misconception::ForgotMass => "F0/k and F0/m confused",
            Misconception::SwappedConstants => "c1 and c2 swapped",
            Misconception::PhaseLead => "a phase lead given for a lag",
            Misconception::PowerAtResonant => "ω_r given where the power peaks (at ω0)",
            Misconception::InitialConditionsOnCf => "initial conditions fitted to x_c alone",
            Misconception::TransientDropped => "the transient left out",
            Misconception::MissingHalf => "the ½ of a mean left out",
            Misconception::StaticForAmplitude => "F0/k given as the amplitude",
            Misconception::EnergyForPower => "energy and power confused",
            Misconception::RuleOfThumb => "the 4/p rule of thumb for an exact time",
            Misconception::RoundedIntermediate => "an intermediate value rounded",
            Misconception::NotDividedByM => "b and k used where b/m and k/m belong",
            Misconception::OneTrialTerm => "a trial with one term only",
            Misconception::NoTFactor => "no factor t at resonance",
            Misconception::EulerNewSlope => "Euler's x stepped with the new v",
            Misconception::EulerStepCount => "one Euler step too few or too many",
            Misconception::ErrorOfEstimate => "the error taken against the estimate",
            Misconception::PeakForCritical => "√(2mk) and 2√(mk) confused",
            Misconception::BandwidthDefinition => "3 dB points and half-power points confused",
            Misconception::EnergyAtAmplitudeRate => "energy taken to fall at the amplitude's rate",
            Misconception::DampedForNatural => "ω_d given for ω0",
            Misconception::QuarterPeriod => "the first zero put at a quarter period",
            Misconception::RealRootsForComplex => "real roots given for complex ones",
            Misconception::ConstantCount => "the wrong number of arbitrary constants",
            Misconception::PiNotDifferentiated => "the PI not differentiated for x'(0)",
            Misconception::RangeReversed => "a range on the wrong side of its boundary",
        }
    }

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
            Misconception::InitialConditionsOnCf => "initial_conditions_on_cf",
            Misconception::TransientDropped => "transient_dropped",
            Misconception::MissingHalf => "missing_half",
            Misconception::StaticForAmplitude => "static_for_amplitude",
            Misconception::EnergyForPower => "energy_for_power",
            Misconception::RuleOfThumb => "rule_of_thumb",
            Misconception::RoundedIntermediate => "rounded_intermediate",
            Misconception::NotDividedByM => "not_divided_by_m",
            Misconception::OneTrialTerm => "one_trial_term",
            Misconception::NoTFactor => "no_t_factor",
            Misconception::EulerNewSlope => "euler_new_slope",
            Misconception::EulerStepCount => "euler_step_count",
            Misconception::ErrorOfEstimate => "error_of_estimate",
            Misconception::PeakForCritical => "peak_for_critical",
            Misconception::BandwidthDefinition => "bandwidth_definition",
            Misconception::EnergyAtAmplitudeRate => "energy_at_amplitude_rate",
            Misconception::DampedForNatural => "damped_for_natural",
            Misconception::QuarterPeriod => "quarter_period",
            Misconception::RealRootsForComplex => "real_roots_for_complex",
            Misconception::ConstantCount => "constant_count",
            Misconception::PiNotDifferentiated => "pi_not_differentiated",
            Misconception::RangeReversed => "range_reversed",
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
            Misconception::InitialConditionsOnCf => {
                "Those constants fit x(0) and x'(0) with x_c alone: X = x_p + x_c, so x_c(0) = x(0) − x_p(0) and x_c'(0) = x'(0) − x_p'(0)."
            }
            Misconception::TransientDropped => {
                "That is x_p alone: the full solution is X = x_p + x_c, and the transient x_c is there until it dies away."
            }
            Misconception::MissingHalf => {
                "That is twice the answer: over a cycle the mean of sin² (or cos²) is ½, so the mean power is ½·b·ω²·A² and the energy per cycle π·b·ω·A²."
            }
            Misconception::StaticForAmplitude => {
                "That is F0/k, the static deflection under a steady force F0; the forced amplitude is (F0/m)/|p(iω)|, which depends on ω."
            }
            Misconception::EnergyForPower => {
                "That confuses energy and power: the energy per cycle (J) is the mean power (W) times the period 2π/ω."
            }
            Misconception::RuleOfThumb => {
                "That is the rule of thumb 4/p; the envelope e^(−pt) reaches the fraction f exactly at t = ln(1/f)/p."
            }
            Misconception::RoundedIntermediate => {
                "That is what a value rounded part-way through gives: keep 4 or more figures in intermediate steps and round only the answer."
            }
            Misconception::NotDividedByM => {
                "2p = b/m and ω0² = k/m: dividing by m puts m under both, so each changes with m (unless it is 0) even when b and k do not."
            }
            Misconception::OneTrialTerm => {
                "A trial needs two unknowns, C cos ωt + D sin ωt: the damper makes part of the response a sine, which C cos ωt alone cannot match."
            }
            Misconception::NoTFactor => {
                "Where the trial is already in the complementary function it gives 0 = F0/m: multiply it by t, x = t(C cos ω0t + D sin ω0t)."
            }
            Misconception::EulerNewSlope => {
                "Euler's method takes each step with the slopes at its start: x(n+1) = x(n) + h·v(n) with the old v(n), not the new one."
            }
            Misconception::EulerStepCount => {
                "Count the steps: from t = 0 to t = n·h takes exactly n steps of size h."
            }
            Misconception::ErrorOfEstimate => {
                "A percentage error is measured against the exact value: 100·|estimate − exact|/|exact|."
            }
            Misconception::PeakForCritical => {
                "Two bounds, √2 apart: the wing oscillates while b < 2√(mk) (p < ω0), but A(ω) has a peak only while b < √(2mk) (2p² < ω0²)."
            }
            Misconception::BandwidthDefinition => {
                "That is the other pair: the 3 dB points are where A = A_max/√2, the half-power points where the mean power P is half its peak, and P carries an extra ω²."
            }
            Misconception::EnergyAtAmplitudeRate => {
                "Energy goes as the amplitude squared: an envelope e^(−pt) makes the energy fall like e^(−2pt), twice as fast."
            }
            Misconception::DampedForNatural => {
                "That takes ω_d, the free oscillation's frequency, for ω0: the spring sets ω0² = k/m = ω_d² + p²."
            }
            Misconception::QuarterPeriod => {
                "x = 0 a quarter period in holds only for a pure cosine: released from rest, x = x0·e^(−pt)(cos ω_d t + (p/ω_d)·sin ω_d t) first vanishes at ω_d·t = π − arctan(ω_d/p)."
            }
            Misconception::RealRootsForComplex => {
                "Those are two real exponentials, but the auxiliary equation's discriminant is negative: its roots are −p ± iω_d, so x_c = e^(−pt)(A cos(ω_d t) + B sin(ω_d t))."
            }
            Misconception::ConstantCount => {
                "A second-order equation's complementary function has exactly two arbitrary constants, one for each root of the auxiliary equation."
            }
            Misconception::PiNotDifferentiated => {
                "x'(0) is the derivative of the whole solution: differentiate the particular integral too, so x_c'(0) = x'(0) − x_p'(0)."
            }
            Misconception::RangeReversed => {
                "That range is on the wrong side of its boundary: the wing oscillates while the auxiliary equation's roots are complex, b² < 4mk, so for b below 2√(mk) (for k or m, above b²/(4m) or b²/(4k)); past it the motion no longer oscillates."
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
            Misconception::InitialConditionsOnCf => Topic::Constants,
            Misconception::TransientDropped => Topic::GeneralSolution,
            Misconception::MissingHalf | Misconception::EnergyForPower => Topic::EnergyPerCycle,
            Misconception::StaticForAmplitude => Topic::Amplitude,
            Misconception::RuleOfThumb => Topic::SettlingTime,
            Misconception::RoundedIntermediate => Topic::NaturalFrequency,
            Misconception::NotDividedByM => Topic::NaturalFrequency,
            Misconception::OneTrialTerm | Misconception::NoTFactor => Topic::TrialCoefficients,
            Misconception::EulerNewSlope
            | Misconception::EulerStepCount
            | Misconception::ErrorOfEstimate => Topic::EulerStep,
            Misconception::PeakForCritical => Topic::ParameterRange,
            Misconception::BandwidthDefinition => Topic::Bandwidth,
            Misconception::EnergyAtAmplitudeRate => Topic::EnergyDecayQ,
            Misconception::DampedForNatural => Topic::InverseProblem,
            Misconception::QuarterPeriod => Topic::TimeOfEvent,
            Misconception::RealRootsForComplex => Topic::Roots,
            Misconception::ConstantCount => Topic::GeneralSolution,
            Misconception::PiNotDifferentiated => Topic::IvpSolution,
            Misconception::RangeReversed => Topic::ParameterRange,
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
    /// The shape of the answer where it is not the topic's: a part of a question in
    /// parts that asks for a complex number, or for two numbers on a topic of one.
    /// `None`: the topic's (see [`Question::kind`]).
    pub shape: Option<AnswerKind>,
    /// Where the answer is a range of a quantity (or its boundary), the range: then it
    /// may be typed as one (`0 ≤ b < 3600`, `b < 3600`, `[0, 3600)`), and marked by its
    /// ends.
    pub range: Option<RangeKey>,
}

/// The range of a quantity a question's answer describes: which quantity, what the
/// answer's numbers are, and how its boundary is to be written.
#[derive(Debug, Clone, PartialEq)]
pub struct RangeKey {
    /// The quantity, as the question names it: `b`, `k`, `m`.
    pub name: &'static str,
    pub ends: RangeEnds,
    /// Whether the boundary (the end that is not 0) belongs to the range: not for
    /// oscillating (at b = 2√(mk) the wing is critically damped), yes for never passing
    /// through equilibrium.
    pub boundary_included: bool,
    /// Whether the mark scheme is strict about the boundary: then `b ≤ 3600` for
    /// `b < 3600` is not right. Otherwise (as most schemes mark) either is right, and the
    /// feedback says which is exact.
    pub strict: bool,
}

/// What the numbers of a range's answer are.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RangeEnds {
    /// Two numbers: the lower end, 0 (which belongs to the range: b ≥ 0), and the
    /// boundary above it.
    Between,
    /// One number, the boundary, with the range below it (from 0): b < 3600.
    Below,
    /// One number, the boundary, with the range above it: k > 2025.
    Above,
}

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
        if let Some(shape) = self.shape {
            return shape;
        }
        match &self.answer {
            Answer::Expression(_) => AnswerKind::Function,
            Answer::Numbers(_) if self.topic.kind() == AnswerKind::Function => AnswerKind::Real,
            // Two roots are four numbers (the eigenvalues of a first-order system too).
            Answer::Numbers(v) if v.len() == 4 => AnswerKind::Roots,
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
                (_, [a, b, c, d]) => {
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
                (Topic::Constants, [c1, c2]) if self.shape.is_none() => {
                    format!("c1 = {}, c2 = {}", n(*c1), n(*c2))
                }
                _ if self.shape == Some(AnswerKind::Complex) && v.len() == 2 => {
                    format::complex(Complex64::new(v[0], v[1]), 4)
                }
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
            Misconception::Sign | Misconception::Squared | Misconception::RoundedIntermediate => {
                lesson_name(self.topic.lesson_id())
            }
            _ => m.lesson(),
        }
    }

    /// How to type this question's answer: its topic's form, or for a function of t the
    /// form of an expression (with free constants where the answer has them).
    pub fn answer_form(&self) -> &'static str {
        if self.shape == Some(AnswerKind::Complex) {
            return "a complex number a + bi, e.g. 4.5 + 1.2i or 3 - 0.5i";
        }
        // A boundary may be typed as the range it bounds.
        if self.range.is_some()
            && let Answer::Numbers(v) = &self.answer
            && v.len() == 1
        {
            return match self.units.first() {
                Some(UnitKind::Damping) => {
                    "a number in kg/s (or the range it bounds, b < … or b > …)"
                }
                Some(UnitKind::Stiffness) => {
                    "a number in N/m (or the range it bounds, k < … or k > …)"
                }
                Some(UnitKind::Mass) => "a number in kg (or the range it bounds, m < … or m > …)",
                _ => self.topic.answer_form(),
            };
        }
        match &self.answer {
            Answer::Expression(e) if e.basis.is_empty() => {
                "a function of t, e.g. 0.354cos(2.65t − 1.21) or 0.125cos(2.65t) + 0.331sin(2.65t)"
            }
            Answer::Expression(_) => {
                "a function of t with free constants, e.g. e^(−t)(A cos(2.83t) + B sin(2.83t)) + 0.354cos(2.65t − 1.21)"
            }
            // A topic whose forms ask for different quantities names the one asked.
            Answer::Numbers(v) if v.len() == 1 && self.units != self.topic.units() => {
                match self.units.first() {
                    Some(UnitKind::Damping) => "a number in kg/s (N·s/m)",
                    Some(UnitKind::Mass) => "a number in kg",
                    Some(UnitKind::Stiffness) => "a number in N/m",
                    Some(UnitKind::AngularFrequency) => "a number in s⁻¹ (rad/s)",
                    Some(UnitKind::Velocity) => "a number in m/s",
                    Some(UnitKind::Time) => "a number in s",
                    _ => self.topic.answer_form(),
                }
            }
            _ => self.topic.answer_form(),
        }
    }

    /// What this question's answer is, in a few neutral words, for a message that must
    /// not teach (an exam round's): "a number in s⁻¹", "both roots", "a damping case".
    pub fn answer_shape(&self) -> String {
        let unit = self.unit_of(0).default_unit();
        let number = if unit.is_empty() || self.unit_of(0) == UnitKind::Coefficient {
            "a number".to_string()
        } else {
            format!("a number in {unit}")
        };
        match self.kind() {
            AnswerKind::Real => number,
            AnswerKind::RealOrNone => format!("{number}, or none"),
            AnswerKind::Angle => "an angle".to_string(),
            AnswerKind::Roots => "two roots".to_string(),
            AnswerKind::Pair => "two numbers".to_string(),
            AnswerKind::Case => "a damping case".to_string(),
            AnswerKind::Function => "a function of t".to_string(),
            AnswerKind::Complex => "a complex number".to_string(),
        }
    }

    /// The expected answer as the feedback shows it: [`Question::answer_text`] with the
    /// degrees of an angle and the word for a double root.
    pub fn answer_shown(&self) -> String {
        let text = self.answer_text();
        match (&self.answer, self.kind()) {
            (Answer::Numbers(v), AnswerKind::Angle) if v.len() == 1 => {
                format!("{text} ({})", format::degrees(v[0]))
            }
            (Answer::Numbers(_), AnswerKind::Roots) if self.repeated_root() => {
                format!("{text} (a double root)")
            }
            _ => text,
        }
    }

    pub(in crate::practice) fn repeated_root(&self) -> bool {
        matches!(&self.answer, Answer::Numbers(v) if v.len() == 4 && v[0] == v[2] && v[1] == v[3])
    }
}
