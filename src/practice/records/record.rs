//! A record per topic: attempts, first-time rights and hints.

use crate::practice::question::Topic;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// One topic's record.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct TopicRecord {
    /// Questions attempted: answered at least once, or given up.
    pub attempts: u32,
    /// Questions whose first answer was right (a question in parts: every mark, first
    /// time).
    pub right_first_time: u32,
    /// Hints taken.
    pub hints_used: u32,
    /// Marks gained in the parts of questions in parts (their first answers).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub marks: u32,
    /// Marks those questions were worth.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub marks_out_of: u32,
}

fn is_zero(n: &u32) -> bool {
    *n == 0
}

impl TopicRecord {
    /// How well the topic is known, in (0, 1): the share right first time, with each hint
    /// counting as half a miss, starting from one right and one wrong (so an untried topic
    /// stands at 1/2 and one lucky answer does not make a topic "known"). A topic of
    /// questions in parts counts marks instead: the share of the marks gained, each hint
    /// half a mark missed, from one mark gained of two.
    pub fn mastery(&self) -> f64 {
        if self.marks_out_of > 0 {
            return (self.marks as f64 + 1.0)
                / (self.marks_out_of as f64 + 2.0 + 0.5 * self.hints_used as f64);
        }
        (self.right_first_time as f64 + 1.0)
            / (self.attempts as f64 + 2.0 + 0.5 * self.hints_used as f64)
    }

    pub fn add(&mut self, other: &TopicRecord) {
        self.attempts = self.attempts.saturating_add(other.attempts);
        self.right_first_time = self.right_first_time.saturating_add(other.right_first_time);
        self.hints_used = self.hints_used.saturating_add(other.hints_used);
        self.marks = self.marks.saturating_add(other.marks);
        self.marks_out_of = self.marks_out_of.saturating_add(other.marks_out_of);
    }

    pub fn is_empty(&self) -> bool {
        *self == TopicRecord::default()
    }
}

/// A record for each topic.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Records {
    by_topic: BTreeMap<Topic, TopicRecord>,
}

impl Records {
    pub fn get(&self, topic: Topic) -> TopicRecord {
        self.by_topic.get(&topic).copied().unwrap_or_default()
    }

    pub fn entry(&mut self, topic: Topic) -> &mut TopicRecord {
        self.by_topic.entry(topic).or_default()
    }

    pub fn add(&mut self, other: &Records) {
        for (&topic, record) in &other.by_topic {
            self.entry(topic).add(record);
        }
    }

    /// Every topic with its record, in topic order (untried topics included).
    pub fn all(&self) -> Vec<(Topic, TopicRecord)> {
        Topic::ALL.iter().map(|&t| (t, self.get(t))).collect()
    }

    pub fn is_empty(&self) -> bool {
        self.by_topic.values().all(TopicRecord::is_empty)
    }

    /// The topic to practise next: the lowest [`TopicRecord::mastery`]; on a tie the one
    /// tried least, then the earlier topic.
    pub fn weakest(&self) -> Topic {
        let mut best = Topic::ALL[0];
        let mut best_key = (f64::INFINITY, u32::MAX);
        for (topic, r) in self.all() {
            let key = (r.mastery(), r.attempts);
            if key.0 < best_key.0 || (key.0 == best_key.0 && key.1 < best_key.1) {
                best = topic;
                best_key = key;
            }
        }
        best
    }
}
