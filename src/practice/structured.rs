//! Questions in parts, as exam papers set them, with their mark schemes.
//!
//! A [`StructuredQuestion`] has a stem (the wing and its equation) and three to six
//! [`Part`]s, (a), (b), …, each worded as papers word them ("Hence", "Deduce", "Show
//! that"). A part carries its own [`Question`]: the key (answer, units, tolerance), its
//! hints and worked solution, and the wrong answers it recognises, so a part is read and
//! marked against its key exactly as a single question is. On top of that a part has its
//! mark scheme: a list of [`SchemeMark`]s, each a code (M1, A1, B1, dM1, with `ft`
//! where follow-through applies) and what earns it, and a [`Rule`] that says how the
//! scheme is applied to what the student typed, and which earlier parts a later part is
//! marked against when it follows through from the student's own answers.
//!
//! The conventions are those of published mark schemes: M (method), A (accuracy, never
//! without the M it follows), B (independent), dM (a method mark that needs an earlier
//! M), ft (earned on the student's own earlier value used correctly). Marking lives in
//! `marking::scheme`; the templates in `families::structured`.

use super::question::{Drive, Misconception, Question, Topic};
use crate::model::Params;
use num_complex::Complex64;

/// The kind of a mark, as its code's letter says.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MarkKind {
    /// M: a correct method applied.
    Method,
    /// A: a correct value, given only with the method mark it needs.
    Accuracy,
    /// B: independent of any method mark.
    Independent,
    /// dM: a method mark that needs an earlier method mark.
    DependentMethod,
}

impl MarkKind {
    /// `M`, `A`, `B` or `dM`.
    pub fn letter(self) -> &'static str {
        match self {
            MarkKind::Method => "M",
            MarkKind::Accuracy => "A",
            MarkKind::Independent => "B",
            MarkKind::DependentMethod => "dM",
        }
    }
}

/// One mark of a part's scheme: worth one mark.
#[derive(Debug, Clone, PartialEq)]
pub struct SchemeMark {
    pub kind: MarkKind,
    /// Whether it may be earned on the student's own earlier answer (follow-through).
    pub ft: bool,
    /// The mark (its index in the part's scheme) this one needs: an A mark its M, a dM
    /// the M it depends on. It is never given without that one.
    pub needs: Option<usize>,
    /// What earns it, with this question's numbers: "auxiliary equation 900r² + 1800r +
    /// 8100 = 0 or equivalent".
    pub earned_by: String,
}

impl SchemeMark {
    /// The code as the scheme prints it: `M1`, `A1`, `B1ft`, `dM1`.
    pub fn code(&self) -> String {
        format!("{}1{}", self.kind.letter(), if self.ft { "ft" } else { "" })
    }

    /// The code as a mark sheet writes it: `M1` or `M0`, and `A1ft` (`B1ft`) only where
    /// a follow-through mark was earned on the student's own earlier answer. A method
    /// mark earned on their own values is written `M1`: a method is applied to whatever
    /// values the student has.
    pub fn awarded_code(&self, earned: bool, on_ft: bool) -> String {
        format!(
            "{}{}{}",
            self.kind.letter(),
            u8::from(earned),
            if earned && on_ft && self.ft { "ft" } else { "" }
        )
    }
}

/// Where a later part finds the student's particular integral.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// A part whose answer is x_p(t), a function of t.
    Function(usize),
    /// A part whose answer is a constant x_p (an equilibrium under a constant load).
    Constant(usize),
    /// A part whose answer is the pair C, D of x_p = C cos(ωt) + D sin(ωt) (or the sine
    /// drive's), at the question's drive frequency.
    Coefficients(usize),
}

/// A value worked out from the student's earlier answers, for a part that follows
/// through: each formula names the parts it reads. Where one of them is blank or cannot
/// be read, the key's value is used in its place.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Formula {
    /// C = (F0/m)/p(iω) from their p(iω) (a complex part).
    ResponseConstant { p: usize, force_per_mass: f64 },
    /// x_p(t) = Re(C·e^(iωt)) from their complex constant C.
    RealPart { c: usize, omega: f64 },
    /// A(ω_r) = (F0/m)/√((ω0² − ω_r²)² + 4p²ω_r²) at their ω_r (the second value of a
    /// pair part).
    PeakAmplitude {
        omega_r: usize,
        force_per_mass: f64,
        p: f64,
        omega0_sq: f64,
    },
    /// E = π·b·ω·A² from their amplitude A.
    EnergyPerCycle {
        amplitude: usize,
        damping: f64,
        omega: f64,
    },
    /// P = E·ω/(2π) from their energy per cycle E.
    MeanPower { energy: usize, omega: f64 },
    /// Q = 2π·(½kA²)/E from their A and E.
    QualityFromEnergy {
        amplitude: usize,
        energy: usize,
        stiffness: f64,
    },
    /// The growth rate of their resonant x_p: the size of its t-terms' coefficients.
    GrowthRate { pi: usize, omega: f64 },
    /// The time for their growing amplitude c·t to reach `reach` m.
    TimeToReach { rate: usize, reach: f64 },
}

/// How a part's scheme is applied: which property of the answer earns each mark, and
/// which earlier parts it is marked against. Every variant lists its marks in the order
/// of the part's scheme.
#[derive(Debug, Clone, PartialEq)]
pub enum Rule {
    /// x_c with two free constants. M1: a complementary function of a second-order
    /// equation whose roots are of the right kind (complex, repeated or real, as the key's
    /// are); A1: the right one. `roots` are the auxiliary equation's.
    Complementary { roots: [Complex64; 2] },
    /// x_p(t) from the trial C cos(ωt) + D sin(ωt). B1: a sinusoid at the drive frequency
    /// with both terms; M1: substituted and solved (one constant right, or a slip that
    /// keeps the method); A1 C; A1 D.
    TrialIntegral { omega: f64, sine: bool },
    /// x_p(t) at resonance, t(C cos(ω0t) + D sin(ω0t)), CF terms allowed. B1: the factor t;
    /// M1: the size of the t-terms right (or a slip); A1: both t-coefficients right.
    ResonantIntegral { omega: f64, coefficients: [f64; 2] },
    /// Their CF plus their PI with exactly two arbitrary constants. B1ft.
    GeneralSolution { cf: usize, pi: Source },
    /// x(t) for the initial conditions within their general solution (from part `gs`
    /// where there is one, else their CF and PI). M1: in their family and x(0) met; dM1:
    /// x'(0) met too, their PI differentiated; A1: the right x(t).
    InitialValues {
        gs: Option<usize>,
        cf: usize,
        pi: Source,
        x0: f64,
        v0: f64,
    },
    /// `A, ω` of what remains for large t. B1: ω the drive's; B1ft: A their PI's.
    LongTerm { pi: Source },
    /// Value(s) marked on the key. M1: right, close, one value of several right, or a
    /// slip in `slips` (the method kept); A1: right (with `each`, one A1 per value).
    Value {
        each: bool,
        slips: Vec<Misconception>,
    },
    /// A value worked from earlier answers. With `method`, M1 A1ft: M1 for the key's or
    /// their value (or close, or a slip), A1ft for either; without, B1ft alone.
    FollowOn {
        formula: Formula,
        method: bool,
        slips: Vec<Misconception>,
    },
    /// The damping case with its reason (`underdamped, since b² < 4mk`, or the value of
    /// b² − 4mk, p² − ω0² or ζ, any of `reasons`, before the case): M1 a reason that is
    /// true of the wing and decides the case, A1 the case.
    CaseWithReason { reasons: Vec<f64> },
    /// `lowest, highest` b for which the wing oscillates. B1: the lower end 0; B1ft: the
    /// upper end their critical b (part `critical`).
    DampingRange { critical: usize },
    /// `β, ω_r` of a "show that" on the peak: M1 β, the coefficient of u in
    /// |p(iω)|² = u² + βu + ω0⁴ (u = ω²), the intermediate result; A1 ω_r.
    ShowPeak,
    /// The first t > 0 at which x'(t) = 0 on their x(t) (part `solution`). M1: a time at
    /// which their (or the true) velocity is 0; A1ft: the first.
    FirstRest { solution: usize },
    /// The general solution from a given trial's constants (part `constants`). M1: a
    /// complementary function of the right kind; A1: the right CF; B1ft: their C, D in
    /// x_p, with exactly two arbitrary constants.
    SolutionFromTrial {
        constants: usize,
        roots: [Complex64; 2],
        omega: f64,
        sine: bool,
    },
}

/// One part of a structured question.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    /// `a`, `b`, …
    pub label: char,
    /// The part as the paper words it.
    pub prompt: String,
    /// How to type its answer.
    pub form: String,
    /// The key, hints, worked solution and known wrong answers. Its prompt is the stem
    /// and the part together, so it reads on its own.
    pub question: Question,
    /// The answer as the mark scheme prints it.
    pub key: String,
    pub scheme: Vec<SchemeMark>,
    pub rule: Rule,
}

impl Part {
    /// The marks this part is worth.
    pub fn marks(&self) -> u32 {
        self.scheme.len() as u32
    }

    /// The key as a student would type it (and as the tests mark it): the question's
    /// answer text, with the reason before the case where the part asks for one.
    pub fn key_typed(&self) -> String {
        match &self.rule {
            Rule::CaseWithReason { .. } => {
                let p = &self.question.params;
                let (b2, four_mk) = (p.damping * p.damping, 4.0 * p.mass * p.stiffness);
                let rel = match b2.partial_cmp(&four_mk) {
                    Some(std::cmp::Ordering::Less) => "<",
                    Some(std::cmp::Ordering::Greater) => ">",
                    _ => "=",
                };
                format!(
                    "{}, since b² = {} {rel} 4mk = {}",
                    self.question.answer_text(),
                    crate::format::sig(b2, 6),
                    crate::format::sig(four_mk, 6)
                )
            }
            _ => self.question.answer_text(),
        }
    }
}

/// A question in parts on one wing.
#[derive(Debug, Clone, PartialEq)]
pub struct StructuredQuestion {
    pub topic: Topic,
    /// The wing and its equation, before the parts.
    pub stem: String,
    pub params: Params,
    pub drive: Drive,
    pub parts: Vec<Part>,
}

impl StructuredQuestion {
    /// The marks the question is worth: the sum of its parts'.
    pub fn marks(&self) -> u32 {
        self.parts.iter().map(Part::marks).sum()
    }

    /// The part labelled `label`, with its index.
    pub fn part(&self, label: char) -> Option<(usize, &Part)> {
        self.parts
            .iter()
            .enumerate()
            .find(|(_, p)| p.label == label.to_ascii_lowercase())
    }

    /// The labels, `a` to the last: "a–e".
    pub fn labels(&self) -> String {
        match (self.parts.first(), self.parts.last()) {
            (Some(a), Some(z)) if a.label != z.label => format!("{}–{}", a.label, z.label),
            (Some(a), _) => a.label.to_string(),
            _ => String::new(),
        }
    }
}

/// What marking a single (short) question is worth where marks are added up (an exam
/// round, a mark sheet): M1 for a right or close answer (the method), A1 for a right one.
pub const SINGLE_MARKS: u32 = 2;

/// One item of a question set: a single question or a question in parts.
#[derive(Debug, Clone, PartialEq)]
#[allow(clippy::large_enum_variant)]
pub enum Item {
    Single(Question),
    Structured(StructuredQuestion),
}

impl Item {
    pub fn topic(&self) -> Topic {
        match self {
            Item::Single(q) => q.topic,
            Item::Structured(s) => s.topic,
        }
    }

    /// The question or the stem.
    pub fn prompt(&self) -> &str {
        match self {
            Item::Single(q) => &q.prompt,
            Item::Structured(s) => &s.stem,
        }
    }

    pub fn params(&self) -> &Params {
        match self {
            Item::Single(q) => &q.params,
            Item::Structured(s) => &s.params,
        }
    }

    /// The marks it is worth: a single question [`SINGLE_MARKS`].
    pub fn marks(&self) -> u32 {
        match self {
            Item::Single(_) => SINGLE_MARKS,
            Item::Structured(s) => s.marks(),
        }
    }

    pub fn as_single(&self) -> Option<&Question> {
        match self {
            Item::Single(q) => Some(q),
            Item::Structured(_) => None,
        }
    }

    pub fn as_structured(&self) -> Option<&StructuredQuestion> {
        match self {
            Item::Structured(s) => Some(s),
            Item::Single(_) => None,
        }
    }
}
