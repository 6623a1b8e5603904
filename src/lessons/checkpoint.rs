//! A lesson's checkpoint: a prediction the student commits to before the tutor changes
//! the wing, then what happened beside what was predicted (see `lessons/README.md`).

use super::claim::Claim;
use super::{Lines, RawText, Text, text};
use crate::model::{Analysis, Curves, Param, Params};
use serde::Deserialize;
use std::collections::BTreeMap;

/// A mistaken idea a wrong choice reveals: one of Practice's named misconceptions (by id:
/// Practice explains them, see `practice::marking::checkpoint`), or one of the ideas only a
/// prediction shows. The ids are the lesson files' `misconception` values and what the
/// progress file records.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Idea {
    /// One of Practice's misconceptions (`natural_for_resonant`, `forgot_mass` …).
    Practice(&'static str),
    /// A damped wing's peak is infinite, as if p(iω) could vanish.
    DampedPeakInfinite,
    /// The steady state swings at the natural frequency (ω0 or ω_d), not the drive's.
    SteadyAtNatural,
    /// The most power is delivered with the force in phase with the displacement.
    PowerInPhase,
    /// At pure resonance the amplitude is infinite at once.
    InstantResonance,
    /// Adding a multiple of x_c to x_p spoils the solution.
    SuperpositionBreaks,
    /// More damping moves the peak up, or leaves it where it is.
    PeakRisesWithDamping,
    /// c1 and c2 are x0 and v0, without taking off what x_p supplies at t = 0.
    ConstantsFromStart,
    /// With damping every motion dies away, the forced one too.
    ForcedMotionDies,
    /// A stiffer wing swings more slowly, as if stiffness held it back.
    StifferSlower,
    /// More damping removes the peak at once, rather than moving it down until ζ = 1/√2.
    PeakVanishesEarly,
    /// The peak survives any damping, only moving down, as if it could not go.
    PeakOutlivesDamping,
    /// Euler's points keep the energy of the exact path (or lose it) with no damper.
    EulerKeepsEnergy,
}

/// Practice's misconception ids, in its order (a test holds them to Practice's list).
pub const PRACTICE_IDS: [&str; 36] = [
    "natural_for_resonant",
    "damped_for_resonant",
    "natural_for_damped",
    "resonant_for_natural",
    "sign",
    "hertz",
    "degrees_radians",
    "arctan_quadrant",
    "b_over_m_for_p",
    "squared",
    "forgot_mass",
    "swapped_constants",
    "phase_lead",
    "power_at_resonant",
    "initial_conditions_on_cf",
    "transient_dropped",
    "missing_half",
    "static_for_amplitude",
    "energy_for_power",
    "rule_of_thumb",
    "rounded_intermediate",
    "not_divided_by_m",
    "one_trial_term",
    "no_t_factor",
    "euler_new_slope",
    "euler_step_count",
    "error_of_estimate",
    "peak_for_critical",
    "bandwidth_definition",
    "energy_at_amplitude_rate",
    "damped_for_natural",
    "quarter_period",
    "real_roots_for_complex",
    "constant_count",
    "pi_not_differentiated",
    "range_reversed",
];

impl Idea {
    /// The ideas only checkpoints name, in the order `lessons/README.md` lists them.
    pub const OWN: [Idea; 12] = [
        Idea::DampedPeakInfinite,
        Idea::SteadyAtNatural,
        Idea::PowerInPhase,
        Idea::InstantResonance,
        Idea::SuperpositionBreaks,
        Idea::PeakRisesWithDamping,
        Idea::ConstantsFromStart,
        Idea::ForcedMotionDies,
        Idea::StifferSlower,
        Idea::PeakVanishesEarly,
        Idea::PeakOutlivesDamping,
        Idea::EulerKeepsEnergy,
    ];

    /// Every id a checkpoint may use: Practice's, then the checkpoints' own.
    pub fn all() -> impl Iterator<Item = Idea> {
        PRACTICE_IDS
            .into_iter()
            .map(Idea::Practice)
            .chain(Idea::OWN)
    }

    pub fn id(self) -> &'static str {
        match self {
            Idea::Practice(id) => id,
            Idea::DampedPeakInfinite => "damped_peak_infinite",
            Idea::SteadyAtNatural => "steady_at_natural",
            Idea::PowerInPhase => "power_in_phase",
            Idea::InstantResonance => "instant_resonance",
            Idea::SuperpositionBreaks => "superposition_breaks",
            Idea::PeakRisesWithDamping => "peak_rises_with_damping",
            Idea::ConstantsFromStart => "constants_from_start",
            Idea::ForcedMotionDies => "forced_motion_dies",
            Idea::StifferSlower => "stiffer_slower",
            Idea::PeakVanishesEarly => "peak_vanishes_early",
            Idea::PeakOutlivesDamping => "peak_outlives_damping",
            Idea::EulerKeepsEnergy => "euler_keeps_energy",
        }
    }

    pub fn from_id(id: &str) -> Option<Idea> {
        Idea::all().find(|i| i.id() == id)
    }

    /// The idea in one line, as the student is told it (Practice's own are explained by
    /// Practice: None here).
    pub fn own_explanation(self) -> Option<&'static str> {
        Some(match self {
            Idea::Practice(_) => return None,
            Idea::DampedPeakInfinite => {
                "A damped peak is finite: Im p(iω) = 2pω is never 0 for b > 0, so |p(iω)| cannot vanish."
            }
            Idea::SteadyAtNatural => {
                "The steady state swings at the drive's ω, not at ω0 or ω_d: the free swing is x_c, and it dies."
            }
            Idea::PowerInPhase => {
                "Power is force times velocity: it is largest with F in phase with x', φ = 90°, which is at ω = ω0."
            }
            Idea::InstantResonance => {
                "Pure resonance is not infinite at once: x_p = (F0/(2mω0))·t·sin(ω0 t) grows like t."
            }
            Idea::SuperpositionBreaks => {
                "L is linear and L(x_c) = 0, so L(x_p + c·x_c) = L(x_p): any c still solves it."
            }
            Idea::PeakRisesWithDamping => {
                "ω_r = √(ω0² − 2p²) falls as p = b/(2m) rises: more damping moves the peak down (until it goes, at 2p² = ω0²), never up."
            }
            Idea::ConstantsFromStart => {
                "x_c supplies only what x_p does not: y0 = x0 − x_p(0) and y1 = v0 − x_p'(0), not x0 and v0."
            }
            Idea::ForcedMotionDies => {
                "Damping kills only x_c; the drive keeps feeding x_p, which swings on at amplitude A."
            }
            Idea::StifferSlower => {
                "ω0 = √(k/m) rises with k: a stiffer spring pulls the wing back harder, so it swings faster."
            }
            Idea::PeakVanishesEarly => {
                "The peak survives until 2p² = ω0² (ζ = 1/√2 ≈ 0.707): below that, more damping moves it down, it does not remove it."
            }
            Idea::PeakOutlivesDamping => {
                "A peak needs 2p² < ω0² (ζ below 1/√2 ≈ 0.707): past that, A(ω) only falls from ω = 0, and there is no ω_r."
            }
            Idea::EulerKeepsEnergy => {
                "With no damper each Euler step multiplies the energy ½m·v² + ½k·x² by 1 + ω0²h²: its points spiral out from the exact ellipse."
            }
        })
    }
}

/// A value a checkpoint's `set` or `answer` can name, read from the [`Analysis`] unrounded.
pub const QUANTITIES: [&str; 12] = [
    "m",
    "k",
    "b",
    "F0",
    "omega",
    "x0",
    "v0",
    "omega0",
    "omega_r",
    "b_critical",
    "xp0",
    "vp0",
];

/// The value of one of [`QUANTITIES`] (None where it does not exist, as ω_r without a peak).
pub fn quantity(name: &str, a: &Analysis) -> Option<f64> {
    let p = &a.params;
    Some(match name {
        "m" => p.mass,
        "k" => p.stiffness,
        "b" => p.damping,
        "F0" => p.force,
        "omega" => p.omega,
        "x0" => p.x0,
        "v0" => p.v0,
        "omega0" => a.omega0,
        "omega_r" => return a.resonance.omega_r(),
        "b_critical" => 2.0 * (p.mass * p.stiffness).sqrt(),
        "xp0" => a.particular_start.0,
        "vp0" => a.particular_start.1,
        _ => return None,
    })
}

/// One value of a `set` table: a number, or `"factor*quantity"` read from the live wing.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Number(f64),
    Scaled(f64, &'static str),
}

impl Value {
    fn parse(text: &str) -> Option<Value> {
        let t = text.trim();
        let (factor, name) = match t.split_once('*') {
            Some((f, n)) => (f.trim().parse::<f64>().ok()?, n.trim()),
            None => (1.0, t),
        };
        let name = QUANTITIES.into_iter().find(|&q| q == name)?;
        factor.is_finite().then_some(Value::Scaled(factor, name))
    }

    pub fn eval(&self, a: &Analysis) -> Option<f64> {
        match self {
            Value::Number(x) => Some(*x),
            Value::Scaled(f, name) => quantity(name, a).map(|q| f * q),
        }
    }
}

/// When a choice is right.
#[derive(Debug, Clone, PartialEq)]
pub enum Right {
    /// Always right, or never (`right = true`, or no `right`).
    Fixed(bool),
    /// Right exactly where what it claims happens (see [`super::claim`]).
    Claim(Claim),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Choice {
    pub text: Text,
    pub right: Right,
    /// What a wrong choice reveals.
    pub idea: Option<Idea>,
    /// The lesson paragraph (1-based `[[paragraphs]]` entry) that covers it.
    pub see: Option<usize>,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Ask {
    Choices(Vec<Choice>),
    /// A number: right when within `tolerance` (relative) of the quantity's live value.
    Number {
        answer: &'static str,
        tolerance: f64,
    },
}

#[derive(Debug, Clone, PartialEq)]
pub struct Checkpoint {
    /// The wings it is asked of (`when`, as for paragraphs), and that text, for messages.
    pub when: Vec<super::Condition>,
    pub when_text: Option<String>,
    pub question: Text,
    pub ask: Ask,
    /// The change the tutor makes once the student has answered; empty when the
    /// student makes it (`change` says what to do).
    pub set: Vec<(Param, Value)>,
    pub change: Option<Text>,
    /// Placeholders shown before → after, by name.
    pub watch: Vec<(String, super::Field)>,
    pub explain: Text,
}

/// A checkpoint's answer, marked.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    pub right: bool,
    /// The choice's letter, or the number as read.
    pub given: String,
    pub idea: Option<Idea>,
    pub see: Option<usize>,
}

/// The letter of choice `i`: a, b, c, d.
pub fn letter(i: usize) -> char {
    char::from(b'a' + u8::try_from(i.min(25)).unwrap_or(0))
}

impl Checkpoint {
    /// Why the checkpoint is not asked of this wing, if it is not: "this checkpoint needs
    /// a wing with: …" (the caller says how to get one: every lesson's checkpoint holds
    /// for Airplane W).
    pub fn not_for(&self, a: &Analysis, c: &Curves) -> Option<String> {
        if self.when.iter().all(|w| w.holds(a, c)) {
            return None;
        }
        Some(format!(
            "this checkpoint needs a wing with {}",
            super::in_words(&self.when)
        ))
    }

    /// The question and, for a choice, each choice as "a) …", with the wing's values
    /// filled in, as every front end asks it.
    pub fn asked(&self, a: &Analysis, c: &Curves) -> (String, Vec<String>) {
        let question = one_line(&self.question.render(a, c));
        let choices = match &self.ask {
            Ask::Choices(choices) => choices
                .iter()
                .enumerate()
                .map(|(i, ch)| format!("{}) {}", letter(i), one_line(&ch.text.render(a, c))))
                .collect(),
            Ask::Number { .. } => Vec::new(),
        };
        (question, choices)
    }

    /// The parameters after the change, from `params`; an error names a value the rules
    /// refuse (or one this wing does not have).
    pub fn changed(&self, a: &Analysis) -> Result<Params, String> {
        let mut params = a.params;
        for (param, value) in &self.set {
            let v = value
                .eval(a)
                .ok_or_else(|| format!("this wing has no value for {}", param.name()))?;
            params = params.with(*param, v).map_err(|e| e.to_string())?;
        }
        Ok(params)
    }

    /// The wing after the change, with its curves (the wing itself when the change
    /// cannot be made or there is none).
    pub fn after(&self, a: &Analysis) -> (Analysis, Curves) {
        let after = self.changed(a).map_or(*a, |p| Analysis::new(&p));
        let curves = Curves::new(&after);
        (after, curves)
    }

    /// Which choices are right for the wing `a`: each one whose claim holds for the
    /// change from `a` to `after` (see [`Checkpoint::after`]).
    pub fn right_choices(
        &self,
        a: &Analysis,
        after: &Analysis,
        after_curves: &Curves,
    ) -> Vec<bool> {
        match &self.ask {
            Ask::Choices(choices) => choices
                .iter()
                .map(|ch| match &ch.right {
                    Right::Fixed(r) => *r,
                    Right::Claim(claim) => claim.holds(a, after, after_curves),
                })
                .collect(),
            Ask::Number { .. } => Vec::new(),
        }
    }

    /// The right answer as words: the choice's letter and text, or the number.
    pub fn right_answer(&self, a: &Analysis, c: &Curves) -> String {
        match &self.ask {
            Ask::Choices(choices) => {
                let (after, ac) = self.after(a);
                let right = self.right_choices(a, &after, &ac);
                choices
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| right.get(*i).copied().unwrap_or(false))
                    .map(|(i, ch)| format!("{}) {}", letter(i), one_line(&ch.text.render(a, c))))
                    .collect::<Vec<_>>()
                    .join("; ")
            }
            Ask::Number { answer, .. } => {
                quantity(answer, a).map_or_else(|| "none".to_string(), crate::format::num)
            }
        }
    }
}

/// Text with its whitespace runs folded to one space.
pub fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawCheckpoint {
    when: Option<toml::Spanned<String>>,
    question: toml::Spanned<RawText>,
    #[serde(default)]
    choices: Option<toml::Spanned<Vec<toml::Spanned<RawChoice>>>>,
    answer: Option<toml::Spanned<String>>,
    tolerance: Option<toml::Spanned<f64>>,
    #[serde(default)]
    set: Option<toml::Spanned<BTreeMap<String, toml::Spanned<RawValue>>>>,
    change: Option<toml::Spanned<RawText>>,
    #[serde(default)]
    watch: Vec<toml::Spanned<String>>,
    explain: toml::Spanned<RawText>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawChoice {
    text: toml::Spanned<RawText>,
    #[serde(default)]
    right: Option<toml::Spanned<RawRight>>,
    misconception: Option<toml::Spanned<String>>,
    see: Option<toml::Spanned<i64>>,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum RawRight {
    Fixed(bool),
    Claim(String),
}

#[derive(Deserialize)]
#[serde(untagged)]
enum RawValue {
    Number(f64),
    Text(String),
}

/// Checks a `[checkpoint]` table. Errors carry the line in the file.
pub(super) fn build(
    source: &str,
    lines: &Lines,
    raw: toml::Spanned<RawCheckpoint>,
    paragraphs: usize,
) -> Result<Checkpoint, (usize, String)> {
    let at = |span: std::ops::Range<usize>| lines.of(span.start);
    let table_line = at(raw.span());
    let raw = raw.into_inner();
    let (when, when_text) = match &raw.when {
        None => (Vec::new(), None),
        Some(w) => (
            w.get_ref()
                .split(" and ")
                .map(super::parse_condition)
                .collect::<Result<Vec<_>, _>>()
                .map_err(|m| (at(w.span()), m))?,
            Some(w.get_ref().trim().to_string()),
        ),
    };
    let question = text(source, lines, &raw.question)?;
    let explain = text(source, lines, &raw.explain)?;
    let ask = match (raw.choices, raw.answer) {
        (Some(_), Some(a)) => {
            return Err((
                at(a.span()),
                "a checkpoint asks for choices or for a number (`answer`), not both".to_string(),
            ));
        }
        (None, None) => {
            return Err((
                table_line,
                "a checkpoint needs `choices` (2 to 4) or a number to give (`answer` and `tolerance`)"
                    .to_string(),
            ));
        }
        (Some(cs), None) => {
            let line = at(cs.span());
            let cs = cs.into_inner();
            if !(2..=4).contains(&cs.len()) {
                return Err((
                    line,
                    format!("a checkpoint has 2 to 4 choices, not {}", cs.len()),
                ));
            }
            let mut choices = Vec::new();
            for c in cs {
                let line = at(c.span());
                let c = c.into_inner();
                let words = text(source, lines, &c.text)?;
                let right = match &c.right {
                    None => Right::Fixed(false),
                    Some(r) => match r.get_ref() {
                        RawRight::Fixed(b) => Right::Fixed(*b),
                        RawRight::Claim(t) => {
                            Right::Claim(super::claim::parse(t).map_err(|m| (at(r.span()), m))?)
                        }
                    },
                };
                let idea = match c.misconception {
                    None => None,
                    Some(m) => Some(Idea::from_id(m.get_ref().trim()).ok_or_else(|| {
                        (
                            at(m.span()),
                            format!(
                                "unknown misconception \"{}\" (known: {})",
                                m.get_ref(),
                                Idea::all().map(Idea::id).collect::<Vec<_>>().join(", ")
                            ),
                        )
                    })?),
                };
                let see = match c.see {
                    None => None,
                    Some(s) => {
                        let n = *s.get_ref();
                        if n < 1 || n > paragraphs as i64 {
                            return Err((
                                at(s.span()),
                                format!(
                                    "`see` names paragraph {n}, and the lesson has paragraphs 1 to {paragraphs}"
                                ),
                            ));
                        }
                        usize::try_from(n).ok()
                    }
                };
                match &right {
                    Right::Fixed(true) if idea.is_some() => {
                        return Err((line, "the right choice has no misconception".to_string()));
                    }
                    // A choice that is wrong somewhere says what it reveals there.
                    Right::Fixed(false) | Right::Claim(_) if idea.is_none() || see.is_none() => {
                        return Err((
                            line,
                            "a wrong choice (and one right only where its claim holds) needs `misconception` (what it reveals) and `see` (the paragraph that covers it)"
                                .to_string(),
                        ));
                    }
                    _ => {}
                }
                choices.push(Choice {
                    text: words,
                    right,
                    idea,
                    see,
                });
            }
            if choices.iter().all(|c| c.right == Right::Fixed(false)) {
                return Err((
                    line,
                    "no choice can be right: give one `right = true`, or claims (`right = \"omega_r falls\"`)"
                        .to_string(),
                ));
            }
            Ask::Choices(choices)
        }
        (None, Some(a)) => {
            let name = QUANTITIES
                .into_iter()
                .find(|&q| q == a.get_ref().trim())
                .ok_or_else(|| {
                    (
                        at(a.span()),
                        format!(
                            "unknown answer \"{}\" (known: {})",
                            a.get_ref(),
                            QUANTITIES.join(", ")
                        ),
                    )
                })?;
            let tolerance = raw.tolerance.as_ref().ok_or_else(|| {
                (
                    at(a.span()),
                    "a number to give needs a `tolerance` (relative, as 0.02 for 2%)".to_string(),
                )
            })?;
            let tol = *tolerance.get_ref();
            if !(tol > 0.0 && tol < 1.0) {
                return Err((
                    at(tolerance.span()),
                    format!("the tolerance is relative, above 0 and below 1, not {tol}"),
                ));
            }
            Ask::Number {
                answer: name,
                tolerance: tol,
            }
        }
    };
    if let (Ask::Choices(_), Some(t)) = (&ask, &raw.tolerance) {
        return Err((
            at(t.span()),
            "`tolerance` goes with `answer`, not with choices".to_string(),
        ));
    }
    let mut set = Vec::new();
    if let Some(s) = raw.set {
        for (key, value) in s.into_inner() {
            let line = at(value.span());
            let param = Param::ALL
                .into_iter()
                .find(|p| p.name() == key)
                .ok_or_else(|| {
                    (
                        line,
                        format!(
                            "unknown parameter \"{key}\" in `set` (known: {})",
                            Param::ALL.map(Param::name).join(", ")
                        ),
                    )
                })?;
            let value = match value.into_inner() {
                RawValue::Number(x) => Value::Number(x),
                RawValue::Text(t) => Value::parse(&t).ok_or_else(|| {
                    (
                        line,
                        format!(
                            "cannot read \"{t}\": write a number, a quantity or factor*quantity (quantities: {})",
                            QUANTITIES.join(", ")
                        ),
                    )
                })?,
            };
            if let Value::Number(x) = value {
                param.check(x).map_err(|e| (line, e.to_string()))?;
            }
            set.push((param, value));
        }
    }
    let change = match raw.change {
        None => None,
        Some(c) => Some(text(source, lines, &c)?),
    };
    if set.is_empty() && change.is_none() {
        return Err((
            table_line,
            "a checkpoint needs `set` (the change the tutor makes) or `change` (what the student does)"
                .to_string(),
        ));
    }
    let mut watch = Vec::new();
    for w in raw.watch {
        let field = super::Field::from_name(w.get_ref().trim()).ok_or_else(|| {
            (
                at(w.span()),
                format!(
                    "unknown placeholder \"{}\" in `watch` (see lessons/README.md for the list)",
                    w.get_ref()
                ),
            )
        })?;
        watch.push((w.get_ref().trim().to_string(), field));
    }
    Ok(Checkpoint {
        when,
        when_text,
        question,
        ask,
        set,
        change,
        watch,
        explain,
    })
}

/// The first words of the lesson's paragraph `n` (1-based `[[paragraphs]]` entry), with
/// live values, for pointing the student to it; and whether it shows for this wing.
pub fn opening(
    lesson: &super::Lesson,
    n: usize,
    a: &Analysis,
    c: &Curves,
) -> Option<(String, bool)> {
    let block = lesson.blocks.get(n.checked_sub(1)?)?;
    let out = super::first_words(&block.text.render(a, c), super::OPENING_WORDS);
    Some((out, block.when.iter().all(|w| w.holds(a, c))))
}

/// The key a lesson's checkpoint answer is recorded under: the lesson's id, which stays
/// the same when its file is renamed.
pub fn key(lesson: &super::Lesson) -> String {
    lesson.id.clone()
}

/// How a watched placeholder is named on screen.
pub fn label(name: &str) -> &str {
    match name {
        "two_p" => "2p",
        "omega0_sq" => "ω0²",
        "omega0" => "ω0",
        "omega_ratio" => "ω/ω0",
        "omega" => "ω",
        "omega_r" => "ω_r",
        "omega_d" => "ω_d",
        "phi_deg" => "φ°",
        "p_re" => "Re p(iω)",
        "p_of_i_omega" => "p(iω)",
        "p_abs" => "|p(iω)|",
        "peak_A" => "A(ω_r)",
        "xp" => "x_p",
        "b_critical" => "b_crit",
        "mean_power" => "P (W)",
        other => other,
    }
}
