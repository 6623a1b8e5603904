//! The question set of a seed: single questions and questions in parts in one sequence,
//! as `resonance practice --json`, `--print`, `--mark` and the Practice screen serve it.

use super::generate::question_on;
use super::structured::structured_on;
use crate::practice::question::Topic;
use crate::practice::rng::Rng;
use crate::practice::structured::Item;

/// The topic of the `index`-th item of a seed's set: every run of `Topic::ALL.len()`
/// items covers every topic once, single and in parts, in an order shuffled by the seed.
pub fn topic_at(seed: u64, index: u64) -> Topic {
    let mut order = Topic::ALL;
    let block = index / order.len() as u64;
    Rng::for_item(seed, block | (1 << 60)).shuffle(&mut order);
    order[(index % order.len() as u64) as usize]
}

/// A fresh item on `topic`: a question in parts for a structured topic, else a single
/// question.
pub fn item_on(topic: Topic, rng: &mut Rng) -> Item {
    match structured_on(topic, rng) {
        Some(s) => Item::Structured(s),
        None => Item::Single(question_on(topic, rng)),
    }
}

/// The `index`-th item of the set for `seed`.
pub fn item_at(seed: u64, index: u64) -> Item {
    item_on(topic_at(seed, index), &mut Rng::for_item(seed, index))
}

/// The first `count` items for `seed`.
pub fn items(seed: u64, count: usize) -> Vec<Item> {
    (0..count as u64).map(|i| item_at(seed, i)).collect()
}
