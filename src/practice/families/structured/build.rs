//! The pieces every template builds its parts from: the marks of a scheme, a part made
//! from a question, a question written by hand for what no single topic asks, and the
//! complementary-function part most templates open with.

use super::super::generate::{TRAP_MARGIN, build_bare, trap_distance};
use super::super::papers::{basis_samples, expression, sample_times, transient_text};
use super::super::sheet::{Sheet, case_sentence};
use super::super::slips::add as add_slips;
use crate::format::num;
use crate::model::{Analysis, DampingCase, Params};
use crate::practice::answer::{Answer, UnitKind};
use crate::practice::question::{AnswerKind, Drive, Question, TOLERANCE, Topic, Trap};
use crate::practice::structured::{MarkKind, Part, Rule, SchemeMark};

/// A method mark.
pub(super) fn method(text: impl Into<String>) -> SchemeMark {
    mark(MarkKind::Method, false, None, text)
}

/// A method mark that needs the method mark `needs` (its index in the part's scheme).
pub(super) fn dependent(needs: usize, text: impl Into<String>) -> SchemeMark {
    mark(MarkKind::DependentMethod, false, Some(needs), text)
}

/// An accuracy mark that needs the method mark `needs`.
pub(super) fn accuracy(needs: usize, text: impl Into<String>) -> SchemeMark {
    mark(MarkKind::Accuracy, false, Some(needs), text)
}

/// An accuracy mark that needs `needs` and may be earned on the student's own earlier
/// answer.
pub(super) fn accuracy_ft(needs: usize, text: impl Into<String>) -> SchemeMark {
    mark(MarkKind::Accuracy, true, Some(needs), text)
}

/// An independent mark.
pub(super) fn independent(text: impl Into<String>) -> SchemeMark {
    mark(MarkKind::Independent, false, None, text)
}

/// An independent mark that may be earned on the student's own earlier answer.
pub(super) fn independent_ft(text: impl Into<String>) -> SchemeMark {
    mark(MarkKind::Independent, true, None, text)
}

fn mark(kind: MarkKind, ft: bool, needs: Option<usize>, text: impl Into<String>) -> SchemeMark {
    SchemeMark {
        kind,
        ft,
        needs,
        earned_by: text.into(),
    }
}

/// What a template gives for each part.
pub(super) struct Spec {
    pub(super) prompt: String,
    pub(super) form: String,
    pub(super) question: Question,
    /// The answer as the scheme prints it; `None`: the question's own.
    pub(super) key: Option<String>,
    pub(super) scheme: Vec<SchemeMark>,
    pub(super) rule: Rule,
}

/// The parts from their specs, labelled a, b, … , each question's prompt the stem and
/// its part, so it reads on its own.
pub(super) fn parts(stem: &str, specs: Vec<Spec>) -> Vec<Part> {
    specs
        .into_iter()
        .zip('a'..='z')
        .map(|(spec, label)| {
            let mut question = spec.question;
            question.prompt = format!("{stem}\n({label}) {}", spec.prompt);
            let key = spec.key.unwrap_or_else(|| question.answer_shown());
            Part {
                label,
                prompt: spec.prompt,
                form: spec.form,
                question,
                key,
                scheme: spec.scheme,
                rule: spec.rule,
            }
        })
        .collect()
}

/// A single topic's question on `params` (phrasing `v`), to take its key, hints, worked
/// solution and traps from: its family's own traps, which the template's wing must keep
/// clear of the key, and the common slips, less any that gives the key itself on this
/// wing (such a slip cannot be told from a right answer).
pub(super) fn from_topic(topic: Topic, params: &Params, v: usize) -> Question {
    let mut q = build_bare(topic, params, v);
    let own = q.traps.len();
    add_slips(&mut q, v, &|w| build_bare(topic, w, v));
    let answer = q.answer.clone();
    let mut i = 0;
    q.traps.retain(|t| {
        i += 1;
        i <= own || trap_distance(&answer, &t.answer) > TRAP_MARGIN
    });
    q
}

/// A question written by hand, for a part no single topic asks.
pub(super) struct Custom {
    pub(super) topic: Topic,
    pub(super) units: &'static [UnitKind],
    pub(super) answer: Answer,
    pub(super) hints: Vec<String>,
    pub(super) solution: String,
    pub(super) traps: Vec<Trap>,
    pub(super) shape: Option<AnswerKind>,
}

impl Custom {
    pub(super) fn on(self, params: &Params, drive: Drive) -> Question {
        Question {
            topic: self.topic,
            prompt: String::new(),
            params: *params,
            drive,
            units: self.units,
            answer: self.answer,
            tolerance: TOLERANCE,
            hints: self.hints,
            solution: self.solution,
            traps: self.traps,
            shape: self.shape,
            range: None,
        }
    }
}

/// The auxiliary equation with the wing's numbers: `900r² + 1800r + 8100 = 0`.
pub(super) fn auxiliary(s: &Sheet) -> String {
    if s.a.params.damping == 0.0 {
        format!("{}r² + {} = 0", s.m, s.k)
    } else {
        format!("{}r² + {}r + {} = 0", s.m, s.b, s.k)
    }
}

/// The roots as a scheme writes them: `r = −1 ± 2.828i`, `r = −3 (repeated)`,
/// `r = −1, −9`.
pub(super) fn roots_text(a: &Analysis) -> String {
    let [r1, r2] = a.roots.shown;
    match a.case() {
        DampingCase::Undamped => format!("r = ±{}i", num(a.omega0)),
        DampingCase::Underdamped => format!("r = {} ± {}i", num(r1.re), num(r1.im.abs())),
        DampingCase::CriticallyDamped => format!("r = {} (repeated)", num(r1.re)),
        DampingCase::Overdamped => format!("r = {}, {}", num(r1.re), num(r2.re)),
    }
}

/// Samples of the key's functions over about two drive periods and the transient.
pub(super) fn times_for(a: &Analysis, omega: f64) -> Vec<f64> {
    sample_times(a, omega)
}

/// The complementary function as a part: a function of t with two free constants.
pub(super) fn complementary(s: &Sheet, prompt: &str, drive: Drive) -> Spec {
    let a = s.a;
    let c = a.complementary;
    let times = times_for(a, a.params.omega);
    let text = transient_text(&c, None, None);
    let basis = basis_samples(&c, &times);
    let answer = expression(text.clone(), times, |_| 0.0, basis);
    let form_of = match a.case() {
        DampingCase::Undamped => "A cos(ω0 t) + B sin(ω0 t)",
        DampingCase::Underdamped => "e^(−pt)(A cos(ω_d t) + B sin(ω_d t))",
        DampingCase::CriticallyDamped => "(A + Bt)e^(−pt)",
        DampingCase::Overdamped => "A e^(r1 t) + B e^(r2 t)",
    };
    let hints = vec![
        format!(
            "The complementary function solves the equation with no force: try x = e^(rt), which gives the auxiliary equation {}.",
            auxiliary(s)
        ),
        format!(
            "Dividing by m: {}; its roots are r = −p ± √(p² − ω0²) with p = {} and ω0² = {}.",
            crate::describe::characteristic_equation(a),
            s.p,
            s.w0sq
        ),
        format!(
            "{}, so x_c = {form_of} with two arbitrary constants A and B.",
            roots_text(a)
        ),
    ];
    let solution = format!(
        "Auxiliary equation {} (÷m: {}).\n{}: {}\nx_c = {text}",
        auxiliary(s),
        crate::describe::characteristic_equation(a),
        roots_text(a),
        case_sentence(s),
    );
    let question = Custom {
        topic: Topic::Roots,
        units: &[UnitKind::Length],
        answer,
        hints,
        solution,
        traps: Vec::new(),
        shape: None,
    }
    .on(&a.params, drive);
    Spec {
        prompt: prompt.to_string(),
        form: "a function of t with two arbitrary constants A and B, e.g. e^(-t)(A cos(2.83t) + B sin(2.83t))".to_string(),
        question,
        key: Some(format!("x_c = {text}")),
        scheme: vec![
            method(format!(
                "auxiliary equation {} or equivalent, solved (real roots given for complex ones: M0)",
                auxiliary(s)
            )),
            accuracy(0, format!("{}, x_c = {text}", roots_text(a))),
        ],
        rule: Rule::Complementary {
            roots: a.roots.shown,
        },
    }
}
