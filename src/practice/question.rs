//! Topics, questions and marking.

use super::answer::{self, Answer, Category, ParseError, Typed};
use crate::format;
use crate::model::{Analysis, Params};
use num_complex::Complex64;
use serde::{Serialize, Serializer};
use std::f64::consts::PI;

/// Relative tolerance of every numeric answer: 3 significant figures.
pub const TOLERANCE: f64 = 0.005;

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
    /// A function of t, typed as an expression in t.
    Expression,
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
            | Topic::SineDrive => AnswerKind::Expression,
            Topic::RegimeFromSolution => AnswerKind::Case,
            Topic::DampedFrequency | Topic::ResonantFrequency => AnswerKind::RealOrNone,
            Topic::Phase => AnswerKind::Angle,
            Topic::Roots => AnswerKind::Roots,
            Topic::Constants | Topic::SteadyState => AnswerKind::Pair,
            Topic::DampingCase => AnswerKind::Case,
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
    /// The lesson file (its name without `.toml`) that teaches this topic, so the tutor
    /// can open it with the question's parameters loaded.
    pub fn lesson_file(self) -> &'static str {
        match self {
            Topic::NaturalFrequency => "02-modelling",
            Topic::DampingCase | Topic::Roots | Topic::DampedFrequency => "07-complementary",
            Topic::ResonantFrequency | Topic::QualityFactor => "06-resonant-frequency",
            Topic::Amplitude | Topic::Phase => "05-amplitude-phase",
            Topic::Constants => "08-initial-conditions",
            Topic::SteadyState => "09-steady-state",
            Topic::CriticalDamping | Topic::RegimeFromSolution => "07-complementary",
            Topic::Period | Topic::FrequencyHz | Topic::LogDecrement => "07-complementary",
            Topic::DesignDamping | Topic::PeakAmplitude => "06-resonant-frequency",
            Topic::EnergyPerCycle | Topic::AveragePower => "06-resonant-frequency",
            Topic::SettlingTime => "09-steady-state",
            Topic::PureResonance => "04-exponential-response",
            Topic::ParticularSolution | Topic::SineDrive | Topic::ConstantDrive => {
                "04-exponential-response"
            }
            Topic::GeneralSolution | Topic::IvpSolution => "08-initial-conditions",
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
}

impl Misconception {
    pub const ALL: [Misconception; 13] = [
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
        }
    }

    pub fn from_id(id: &str) -> Option<Misconception> {
        Misconception::ALL.into_iter().find(|m| m.id() == id)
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

/// The verdict on one readable answer.
#[derive(Debug, Clone, PartialEq)]
pub struct Mark {
    pub correct: bool,
    /// One or two sentences for the student.
    pub feedback: String,
}

impl Question {
    /// The shape of this question's answer: the topic's, except where a topic asks some
    /// questions for a number and others for a function of t.
    pub fn kind(&self) -> AnswerKind {
        match &self.answer {
            Answer::Expression(_) => AnswerKind::Expression,
            Answer::Numbers(_) if self.topic.kind() == AnswerKind::Expression => AnswerKind::Real,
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
                        format!("{} (a double root)", format::complex(r1, 4))
                    } else {
                        format!("{}, {}", format::complex(r1, 4), format::complex(r2, 4))
                    }
                }
                (Topic::Phase, [phi]) => format!("{} rad ({})", n(*phi), format::degrees(*phi)),
                (Topic::SteadyState, [a, w]) => format!("A = {} m, ω = {} s⁻¹", n(*a), n(*w)),
                (Topic::Constants, [c1, c2]) => format!("c1 = {}, c2 = {}", n(*c1), n(*c2)),
                (_, vs) => vs.iter().map(|&x| n(x)).collect::<Vec<_>>().join(", "),
            },
        }
    }

    /// Reads and marks `input`. Input that cannot be read, or that has the wrong form for
    /// this question (a word where a number is wanted, one value where two are, a phase
    /// over π that is surely degrees without `deg`), is an `Err` naming the expected form;
    /// it should not count as an attempt.
    ///
    /// Within the tolerance means: one number |x − e| ≤ tol·|e| (≤ tol when e = 0); each
    /// root |r − e| ≤ tol·|e| as complex numbers, in either order (a double root may be
    /// typed once); constants each within tol·max(|e|, a tenth of the larger constant), so
    /// a constant that is exactly 0 is judged on the scale of its partner; A and ω of the
    /// steady state each relative.
    pub fn check(&self, input: &str) -> Result<Mark, ParseError> {
        let typed = answer::parse(input)?;
        let given = self.shape(&typed)?;
        if self.matches(&self.answer, &given) {
            return Ok(Mark {
                correct: true,
                feedback: format!("Right: {}.", self.answer_text()),
            });
        }
        let mut feedback = format!("Not right (you gave {}).", shown(&given));
        if let Some(trap) = self.traps.iter().find(|t| self.matches(&t.answer, &given)) {
            feedback.push(' ');
            feedback.push_str(&trap.explanation);
        }
        Ok(Mark {
            correct: false,
            feedback,
        })
    }

    /// Puts typed input in this question's shape, or says what shape was expected.
    fn shape(&self, typed: &Typed) -> Result<Given, ParseError> {
        let kind = self.kind();
        let form = || ParseError {
            message: format!("this question wants {}", self.topic.answer_form()),
        };
        let values = match typed {
            Typed::Word(c) => {
                return match (kind, c) {
                    (AnswerKind::Case, c) if c.is_case() => Ok(Given::Word(*c)),
                    (AnswerKind::RealOrNone, Category::None) => Ok(Given::Word(Category::None)),
                    _ => Err(form()),
                };
            }
            Typed::Values(v) => v,
        };
        let real_only = |v: &[Complex64]| -> Result<Vec<f64>, ParseError> {
            v.iter()
                .map(|z| {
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
        match kind {
            AnswerKind::Case | AnswerKind::Expression => Err(form()),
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
                let x = real_only(values)?;
                if kind == AnswerKind::Angle && x[0] > PI * (1.0 + TOLERANCE) {
                    return Err(ParseError {
                        message: format!(
                            "a phase lag lies between 0 and π ≈ 3.142 rad, and {} rad is more; \
                             for degrees write e.g. {}deg",
                            format::num(x[0]),
                            format::num(x[0])
                        ),
                    });
                }
                Ok(Given::Numbers(x))
            }
            AnswerKind::Pair => {
                if values.len() != 2 {
                    return Err(ParseError {
                        message: format!(
                            "this question wants two values separated by a comma: {}",
                            self.topic.answer_form()
                        ),
                    });
                }
                Ok(Given::Numbers(real_only(values)?))
            }
            AnswerKind::Roots => match values.as_slice() {
                [a, b] => Ok(Given::Roots([*a, *b])),
                // A repeated root may be typed once.
                [a] if self.repeated_root() => Ok(Given::Roots([*a, *a])),
                _ => Err(ParseError {
                    message: format!(
                        "this question wants both roots: {}",
                        self.topic.answer_form()
                    ),
                }),
            },
        }
    }

    fn repeated_root(&self) -> bool {
        matches!(&self.answer, Answer::Numbers(v) if v.len() == 4 && v[0] == v[2] && v[1] == v[3])
    }

    /// Whether `given` matches `expected` within the tolerance.
    ///
    /// - one number: |x − e| ≤ tol·|e| (or ≤ tol when e = 0);
    /// - roots: each |r − e| ≤ tol·|e| as complex numbers, in either order;
    /// - pairs: each |x − e| ≤ tol·max(|e|, s) where s is a tenth of the larger expected
    ///   value of a pair of like quantities (constants), so a constant that is 0 is judged
    ///   on the scale of its partner; the two parts of [A, ω] are judged separately.
    fn matches(&self, expected: &Answer, given: &Given) -> bool {
        let tol = self.tolerance;
        let close = |x: f64, e: f64, floor: f64| {
            let scale = e.abs().max(floor);
            let allowed = if scale > 0.0 { tol * scale } else { tol };
            (x - e).abs() <= allowed
        };
        match (expected, given) {
            (Answer::Category(c), Given::Word(w)) => c == w,
            (Answer::Numbers(e), Given::Roots([a, b])) if e.len() == 4 => {
                let (r1, r2) = (Complex64::new(e[0], e[1]), Complex64::new(e[2], e[3]));
                let near = |z: Complex64, r: Complex64| {
                    let scale = r.norm();
                    (z - r).norm() <= if scale > 0.0 { tol * scale } else { tol }
                };
                (near(*a, r1) && near(*b, r2)) || (near(*a, r2) && near(*b, r1))
            }
            (Answer::Numbers(e), Given::Numbers(x)) if e.len() == x.len() => {
                let floor = if self.topic == Topic::Constants {
                    0.1 * e.iter().fold(0.0f64, |m, v| m.max(v.abs()))
                } else {
                    0.0
                };
                e.iter().zip(x).all(|(&e, &x)| close(x, e, floor))
            }
            _ => false,
        }
    }
}

/// Typed input in a question's shape.
#[derive(Debug, Clone, PartialEq)]
enum Given {
    Numbers(Vec<f64>),
    Roots([Complex64; 2]),
    Word(Category),
}

fn shown(given: &Given) -> String {
    match given {
        Given::Numbers(v) => v
            .iter()
            .map(|&x| format::sig(x, 4))
            .collect::<Vec<_>>()
            .join(", "),
        Given::Roots([a, b]) => format!("{}, {}", format::complex(*a, 4), format::complex(*b, 4)),
        Given::Word(c) => c.label().to_string(),
    }
}
