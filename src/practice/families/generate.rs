//! Question generators: a topic per question in a seeded order, a wing for the topic,
//! and a question built from its [`Analysis`], with wings redrawn until no known wrong
//! answer comes close to the right one.

use super::basics;
use super::sheet::Sheet;
pub use super::sheet::{TRAP_MARGIN, trap_distance};
use super::wing::{Regime, wing};
use super::{events, papers, routes, widths};
use crate::model::{Analysis, Params};
use crate::practice::answer::Answer;
use crate::practice::question::{Question, TOLERANCE, Topic};
use crate::practice::rng::Rng;

/// The regimes a topic's questions are drawn from, each listed once per share. Most
/// wings are lightly damped with a resonant peak; critical, over- and undamped wings are a
/// minority but present, and where one of them makes the answer `none` they are kept to
/// under a quarter of the questions.
fn regimes(topic: Topic) -> &'static [Regime] {
    use Regime::*;
    match topic {
        Topic::DampingCase => &[Peak, Peak, Peak, Peak, Peak, Flat, Undamped, Critical, Over],
        // `none` (Flat, Critical, Over) one time in six.
        Topic::ResonantFrequency => &[
            Peak, Peak, Peak, Peak, Peak, Peak, Peak, Peak, Peak, Peak, Flat, Over,
        ],
        // `none` (Critical, Over) one time in six.
        Topic::DampedFrequency => &[
            Peak, Peak, Peak, Peak, Peak, Peak, Peak, Flat, Undamped, Undamped, Critical, Over,
        ],
        Topic::QualityFactor => &[Peak, Peak, Peak, Peak, Peak, Peak, Flat, Critical, Over],
        // Something has to die away for a steady state to be reached.
        Topic::SteadyState | Topic::SettlingTime => &[Peak, Peak, Peak, Peak, Peak, Peak, Flat],
        Topic::Phase | Topic::Amplitude => &[
            Peak, Peak, Peak, Peak, Peak, Peak, Peak, Flat, Critical, Over, Undamped,
        ],
        Topic::Roots | Topic::NaturalFrequency | Topic::Constants => &[
            Peak, Peak, Peak, Peak, Peak, Peak, Flat, Undamped, Critical, Over,
        ],
        _ => match Family::of(topic) {
            Family::Routes => routes::regimes(topic),
            Family::Events => events::regimes(topic),
            Family::Widths => widths::regimes(topic),
            Family::Papers => papers::regimes(topic),
        },
    }
}

/// The module a topic's questions come from (the first ten topics' are `basics`, and
/// pass through `papers` for their set-up).
#[derive(Clone, Copy, PartialEq, Eq)]
enum Family {
    Papers,
    Routes,
    Events,
    Widths,
}

impl Family {
    fn of(topic: Topic) -> Family {
        match topic {
            Topic::TrialCoefficients | Topic::FirstOrderSystem | Topic::EulerStep => Family::Routes,
            Topic::TimeOfEvent | Topic::ParameterRange | Topic::InverseProblem => Family::Events,
            Topic::Bandwidth | Topic::EnergyDecayQ => Family::Widths,
            _ => Family::Papers,
        }
    }
}

/// The wing set up for `topic` and `variant` (a designed b, a drive at ω0, a release…),
/// or None to draw another.
fn prepare(topic: Topic, variant: usize, params: &Params, rng: &mut Rng) -> Option<Params> {
    match Family::of(topic) {
        Family::Routes => routes::prepare(topic, variant, params, rng),
        Family::Events => events::prepare(topic, variant, params, rng),
        Family::Widths => widths::prepare(topic, variant, params, rng),
        Family::Papers => papers::prepare(topic, variant, params, rng),
    }
}

/// The force's time dependence for a question.
fn drive(topic: Topic, variant: usize) -> crate::practice::question::Drive {
    match Family::of(topic) {
        Family::Routes => routes::drive(topic, variant),
        _ => papers::drive(topic, variant),
    }
}

/// The kind of each value asked, where a form asks for another than the topic's own.
fn units(topic: Topic, variant: usize) -> Option<&'static [crate::practice::answer::UnitKind]> {
    match Family::of(topic) {
        Family::Routes => routes::units(topic, variant),
        Family::Events => events::units(topic, variant),
        Family::Widths => widths::units(topic, variant),
        Family::Papers => papers::units(topic, variant),
    }
}

/// The topic of the `index`-th single question of a seed's sequence: every run of
/// `Topic::SINGLE.len()` questions covers every single topic once, in an order shuffled
/// by the seed. (A seed's set of single questions and questions in parts is
/// [`super::set`]'s.)
pub fn topic_at(seed: u64, index: u64) -> Topic {
    let mut order = Topic::SINGLE;
    let block = index / order.len() as u64;
    Rng::for_item(seed, block | (1 << 63)).shuffle(&mut order);
    order[(index % order.len() as u64) as usize]
}

/// The `index`-th single question of the sequence for `seed`.
pub fn question_at(seed: u64, index: u64) -> Question {
    question_on(topic_at(seed, index), &mut Rng::for_item(seed, index))
}

/// The first `count` single questions for `seed`.
pub fn questions(seed: u64, count: usize) -> Vec<Question> {
    (0..count as u64).map(|i| question_at(seed, i)).collect()
}

/// A fresh question on `topic`: a wing for the topic, a phrasing and (for topics that ask
/// in several ways) a form, both chosen by `rng`. Wings on which a known wrong answer
/// would come within [`TRAP_MARGIN`] of the right one are drawn again.
pub fn question_on(topic: Topic, rng: &mut Rng) -> Question {
    let mut last = None;
    // The regime is drawn once, so that redrawing a wing keeps each regime's share.
    let regime = rng.pick(regimes(topic)).unwrap_or(Regime::Peak);
    for _ in 0..60 {
        let bounded = !matches!(
            topic,
            Topic::NaturalFrequency
                | Topic::DampingCase
                | Topic::Roots
                | Topic::DampedFrequency
                | Topic::QualityFactor
                | Topic::ResonantFrequency
        );
        let variant = rng.below(1 << 20);
        let params = wing(rng, regime, bounded);
        let Some(params) = prepare(topic, variant, &params, rng) else {
            continue;
        };
        let mut q = build_bare(topic, &params, variant);
        if traps_clear(&q) && answer_finite(&q) {
            // The common slips join once the wing is chosen: they never send it back.
            super::slips::add(&mut q, variant, &|w| build_bare(topic, w, variant));
            return q;
        }
        last = Some(q);
    }
    // Not reached with the tables above; Airplane W, set up for the topic, in any case.
    last.unwrap_or_else(|| {
        let w = Params::airplane_w();
        let p = prepare(topic, 0, &w, rng).unwrap_or(w);
        build(topic, &p)
    })
}

fn answer_finite(q: &Question) -> bool {
    match &q.answer {
        Answer::Numbers(v) => v.iter().all(|x| x.is_finite()),
        Answer::Expression(e) => e.values.iter().all(|x| x.is_finite()) && !e.values.is_empty(),
        Answer::Category(_) => true,
    }
}

/// Whether every trap of `q` is more than [`TRAP_MARGIN`] from its answer.
pub fn traps_clear(q: &Question) -> bool {
    q.traps
        .iter()
        .all(|t| trap_distance(&q.answer, &t.answer) > TRAP_MARGIN)
}

/// The question on `topic` for one wing, in its first phrasing. Public so a lesson can ask
/// about its own setup.
pub fn build(topic: Topic, params: &Params) -> Question {
    build_variant(topic, params, 0)
}

/// The question on `topic` for one wing; `variant` chooses the phrasing (and, for topics
/// that ask in several ways, what is asked). Its traps include the common slips.
pub fn build_variant(topic: Topic, params: &Params, variant: usize) -> Question {
    let mut q = build_bare(topic, params, variant);
    super::slips::add(&mut q, variant, &|w| build_bare(topic, w, variant));
    q
}

/// The question with its family's own traps only.
pub(super) fn build_bare(topic: Topic, params: &Params, variant: usize) -> Question {
    let a = Analysis::new(params);
    let s = Sheet::new(&a);
    let v = variant;
    let (prompt, answer, hints, solution, traps) = match topic {
        Topic::NaturalFrequency => basics::natural_frequency(&s, v),
        Topic::DampingCase => basics::damping_case(&s, v),
        Topic::Roots => basics::roots(&s, v),
        Topic::DampedFrequency => basics::damped_frequency(&s, v),
        Topic::ResonantFrequency => basics::resonant_frequency(&s, v),
        Topic::Amplitude => basics::amplitude(&s, v),
        Topic::Phase => basics::phase(&s, v),
        Topic::Constants => basics::constants(&s, v),
        Topic::QualityFactor => basics::quality_factor(&s, v),
        Topic::SteadyState => basics::steady_state(&s, v),
        other => match Family::of(other) {
            Family::Routes => routes::parts(other, &s, v),
            Family::Events => events::parts(other, &s, v),
            Family::Widths => widths::parts(other, &s, v),
            Family::Papers => papers::parts(other, &s, v),
        },
    };
    Question {
        topic,
        prompt,
        params: *params,
        drive: drive(topic, v),
        units: units(topic, v).unwrap_or_else(|| topic.units()),
        answer,
        tolerance: TOLERANCE,
        hints,
        solution,
        traps,
        shape: None,
        range: match Family::of(topic) {
            Family::Events => events::range(topic, v),
            _ => None,
        },
    }
}
