//! Spaced review: for each topic, how well it is known (mastery) and when it should come
//! back (next due), scheduled by FSRS, the Free Spaced Repetition Scheduler, from the
//! attempts: right first time, right after hints, close, wrong.
//!
//! The scheduler is the published `rs-fsrs` crate. Its sibling `fsrs` (fsrs-rs) carries
//! the same scheduler together with the optimizer that fits FSRS's 19 weights to a long
//! review history, and with it a machine-learning stack (burn, ndarray, rayon): many more
//! crates to build and ship, for a step this tutor has no use for. A student makes tens of
//! attempts per topic, far too few for fitting weights to be worth anything, so the
//! default weights are the right ones and the scheduler alone is what is needed:
//! `rs-fsrs`, whose only dependency is chrono.
//!
//! Each topic is one FSRS card. An attempt is one review, rated:
//! right first time → Good, right after hints or a wrong try → Hard, close → Hard,
//! wrong or given up → Again. FSRS's short-term steps bring a new topic answered wrong
//! back after a minute and one answered right after ten; from then on each right answer
//! pushes the next review out by days, and a wrong one brings it back within minutes.

use super::record::Records;
use crate::practice::question::Topic;
use chrono::{DateTime, Utc};
use rs_fsrs::{Card, FSRS, Parameters, Rating, State};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// How an attempt at a question went, as the scheduler rates it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Grade {
    /// Right with the first answer and no hints.
    RightFirstTime,
    /// Right in the end, after hints or a wrong answer.
    RightAfterHelp,
    /// Not right, but close (the marking's "close" verdict).
    Close,
    /// Wrong, unanswered or given up.
    Wrong,
    /// A question in parts, graded by the fraction of its marks gained (`helped`: after
    /// hints or worked solutions).
    Marks {
        gained: u32,
        out_of: u32,
        helped: bool,
    },
}

/// A question in parts with at least this share of its marks is recalled well (Good);
/// with at least [`HARD_SHARE`], with effort (Hard); with less, not (Again).
pub const GOOD_SHARE: f64 = 0.8;
pub const HARD_SHARE: f64 = 0.5;

impl Grade {
    /// A question in parts' grade from its marks.
    pub fn of_marks(gained: u32, out_of: u32, helped: bool) -> Grade {
        Grade::Marks {
            gained: gained.min(out_of),
            out_of,
            helped,
        }
    }

    fn rating(self) -> Rating {
        match self {
            Grade::RightFirstTime => Rating::Good,
            Grade::RightAfterHelp | Grade::Close => Rating::Hard,
            Grade::Wrong => Rating::Again,
            Grade::Marks {
                gained,
                out_of,
                helped,
            } => {
                let share = if out_of == 0 {
                    0.0
                } else {
                    f64::from(gained) / f64::from(out_of)
                };
                if share >= GOOD_SHARE && !helped {
                    Rating::Good
                } else if share >= HARD_SHARE {
                    Rating::Hard
                } else {
                    Rating::Again
                }
            }
        }
    }
}

/// Where a topic's memory stands (FSRS's card), as the progress file keeps it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Memory {
    /// When the topic should next be practised.
    pub due: DateTime<Utc>,
    /// Days until the chance of recall falls to 90%.
    pub stability: f64,
    /// 1 (easy) to 10 (hard).
    pub difficulty: f64,
    /// `learning`, `review` or `relearning`.
    pub state: Stage,
    pub reviews: u32,
    /// Times a topic under review was answered wrong.
    pub lapses: u32,
    pub last_review: DateTime<Utc>,
    #[serde(default)]
    pub scheduled_days: i64,
}

/// FSRS's card states (a topic with a memory is never "new").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stage {
    Learning,
    Review,
    Relearning,
}

/// The topic's memory is `mastered` once it would last this many days (mastery 100).
pub const MASTERED_DAYS: f64 = 30.0;

fn fsrs() -> FSRS {
    FSRS::new(Parameters {
        enable_fuzz: false,
        ..Parameters::default()
    })
}

/// The memory after one more attempt graded `grade` at `at`.
pub fn review(before: Option<&Memory>, grade: Grade, at: DateTime<Utc>) -> Memory {
    let card = match before {
        None => Card {
            due: at,
            last_review: at,
            ..Card::default()
        },
        Some(m) => Card {
            due: m.due,
            // A file edited by hand, or written by a clock set wrong, cannot make the
            // formulas divide by zero or go backwards in time.
            stability: if m.stability.is_finite() {
                m.stability.max(0.1)
            } else {
                0.1
            },
            difficulty: if m.difficulty.is_finite() {
                m.difficulty.clamp(1.0, 10.0)
            } else {
                5.0
            },
            elapsed_days: 0,
            scheduled_days: m.scheduled_days,
            reps: i32::try_from(m.reviews).unwrap_or(i32::MAX),
            lapses: i32::try_from(m.lapses).unwrap_or(i32::MAX),
            state: match m.state {
                Stage::Learning => State::Learning,
                Stage::Review => State::Review,
                Stage::Relearning => State::Relearning,
            },
            last_review: m.last_review.min(at),
        },
    };
    let at = at.max(card.last_review);
    let next = fsrs().next(card, at, grade.rating()).card;
    Memory {
        due: next.due,
        stability: next.stability,
        difficulty: next.difficulty,
        state: match next.state {
            State::Review => Stage::Review,
            State::Relearning => Stage::Relearning,
            State::New | State::Learning => Stage::Learning,
        },
        reviews: u32::try_from(next.reps).unwrap_or(0),
        lapses: u32::try_from(next.lapses).unwrap_or(0),
        last_review: next.last_review,
        scheduled_days: next.scheduled_days,
    }
}

/// How well a topic is known at `now`, 0 to 100: the chance of recalling it now (FSRS's
/// forgetting curve, read in fractional days) times how long the memory lasts, on a log
/// scale that reaches 1 at [`MASTERED_DAYS`]. Untried: 0. One wrong answer gives about
/// 10, one right first time about 40, a topic recalled again after days 80 or more.
pub fn mastery(memory: Option<&Memory>, now: DateTime<Utc>) -> u8 {
    let Some(m) = memory else { return 0 };
    let stability = if m.stability.is_finite() {
        m.stability.max(0.1)
    } else {
        0.1
    };
    let days = ((now - m.last_review).num_seconds().max(0) as f64) / 86_400.0;
    let recall = Parameters::forgetting_curve(days, stability);
    let depth = ((1.0 + stability).ln() / (1.0 + MASTERED_DAYS).ln()).min(1.0);
    let value = (100.0 * recall * depth).round();
    if value.is_finite() {
        value.clamp(0.0, 100.0) as u8
    } else {
        0
    }
}

/// The mastery scale in words, for the record: what each level means and how a topic
/// moves up it.
pub const SCALE: &str = "Mastery, 0–100, is how well you would remember a topic now: weak under 25, shaky under 50, good under 75, strong from 75. One right answer only starts a memory, so a new topic begins weak or shaky; each right answer on a later day, when it comes up for review, raises it, and time and wrong answers lower it.";

/// A mastery level in words.
pub fn level(mastery: u8, tried: bool) -> &'static str {
    match mastery {
        _ if !tried => "new",
        0..25 => "weak",
        25..50 => "shaky",
        50..75 => "good",
        _ => "strong",
    }
}

/// One topic's standing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Standing {
    pub topic: Topic,
    pub attempts: u32,
    pub right_first_time: u32,
    pub mastery: u8,
    /// Whether the topic has been tried (a record or a memory).
    pub tried: bool,
    /// When it is next due: an untried topic is due now, to be learnt.
    pub due: DateTime<Utc>,
}

impl Standing {
    pub fn is_due(&self, now: DateTime<Utc>) -> bool {
        self.due <= now
    }

    pub fn level(&self) -> &'static str {
        level(self.mastery, self.tried)
    }
}

/// Every topic of [`Topic::ALL`] with its standing at `now`. A topic with attempts but no
/// memory yet (an attempt not yet graded, or a record from before scheduling) is due now,
/// its mastery read from its record as if each attempt had been one review.
pub fn standings(
    records: &Records,
    memories: &BTreeMap<Topic, Memory>,
    now: DateTime<Utc>,
) -> Vec<Standing> {
    Topic::ALL
        .iter()
        .map(|&topic| {
            let r = records.get(topic);
            let memory = memories.get(&topic).copied().or_else(|| upgraded(r, now));
            let tried = r.attempts > 0 || memory.is_some();
            let due = match memories.get(&topic) {
                Some(m) => m.due,
                None => now,
            };
            Standing {
                topic,
                attempts: r.attempts,
                right_first_time: r.right_first_time,
                mastery: mastery(memory.as_ref(), now),
                tried,
                due,
            }
        })
        .collect()
}

/// A memory for a topic with a record and no memory: its right-first-time answers and
/// misses replayed as reviews a day apart, ending at `now`.
pub fn upgraded(r: super::record::TopicRecord, now: DateTime<Utc>) -> Option<Memory> {
    if r.attempts == 0 {
        return None;
    }
    // A topic of questions in parts: the share of its marks, as questions right.
    let right = if r.marks_out_of > 0 {
        let share = f64::from(r.marks.min(r.marks_out_of)) / f64::from(r.marks_out_of);
        (share * f64::from(r.attempts)).round() as u32
    } else {
        r.right_first_time
    }
    .min(r.attempts);
    let wrong = r.attempts - right;
    // Misses first, then the right answers: the order a record of counts cannot tell,
    // taken as the kinder one; at most 20 replayed, in proportion.
    let total = r.attempts.min(20);
    let wrong_n = (u64::from(wrong) * u64::from(total) / u64::from(r.attempts)) as u32;
    let mut memory = None;
    for i in 0..total {
        let at = now - chrono::Duration::days(i64::from(total - 1 - i));
        let grade = if i < wrong_n {
            Grade::Wrong
        } else {
            Grade::RightFirstTime
        };
        memory = Some(review(memory.as_ref(), grade, at));
    }
    memory
}

/// The order in which due topics are served in review at `now`: the topics tried
/// before, weakest first (on a tie, the longest overdue), then untried ones in course
/// order; never `last` first when another topic is due.
pub fn review_order(standings: &[Standing], now: DateTime<Utc>, last: Option<Topic>) -> Vec<Topic> {
    let mut due: Vec<&Standing> = standings.iter().filter(|s| s.is_due(now)).collect();
    due.sort_by_key(|s| (!s.tried, if s.tried { s.mastery } else { 0 }, s.due));
    let mut order: Vec<Topic> = due.iter().map(|s| s.topic).collect();
    if order.len() > 1 && order.first() == last.as_ref() {
        order.swap(0, 1);
    }
    order
}

/// The next topic to come due after `now`, and when.
pub fn next_due(standings: &[Standing], now: DateTime<Utc>) -> Option<(Topic, DateTime<Utc>)> {
    standings
        .iter()
        .filter(|s| !s.is_due(now))
        .min_by_key(|s| s.due)
        .map(|s| (s.topic, s.due))
}

/// "now", "in 8 min", "in 3 h", "in 4 days", "5 days ago".
pub fn when(due: DateTime<Utc>, now: DateTime<Utc>) -> String {
    let secs = (due - now).num_seconds();
    if secs <= 0 {
        return "now".to_string();
    }
    let mins = (secs + 59) / 60;
    if mins < 60 {
        format!("in {mins} min")
    } else if mins < 48 * 60 {
        format!("in {} h", (mins + 30) / 60)
    } else {
        format!("in {} days", (mins + 12 * 60) / (24 * 60))
    }
}

/// `practice --due`: one line per topic (every topic, tried or not), names in full.
pub fn listing(standings: &[Standing], now: DateTime<Utc>) -> String {
    let name_w = standings
        .iter()
        .map(|s| crate::text::width(s.topic.label()))
        .chain([5])
        .max()
        .unwrap_or(5);
    let pad = |s: &str, w: usize| {
        let n = crate::text::width(s);
        format!("{s}{}", " ".repeat(w.saturating_sub(n)))
    };
    let mut out = format!(
        "{} tried  1st  mastery     next due (UTC)\n",
        pad("topic", name_w)
    );
    for s in standings {
        let due = if s.is_due(now) {
            if s.tried {
                "now".to_string()
            } else {
                "now (not tried yet)".to_string()
            }
        } else {
            format!("{} ({})", when(s.due, now), s.due.format("%b %-d %H:%M"))
        };
        out.push_str(&format!(
            "{} {:>5} {:>4}  {:>3} {:<7} {due}\n",
            pad(s.topic.label(), name_w),
            s.attempts,
            s.right_first_time,
            s.mastery,
            s.level()
        ));
    }
    let due_now = standings.iter().filter(|s| s.is_due(now)).count();
    if due_now > 0 {
        out.push_str(&format!(
            "\n{due_now} due now: `resonance practice --review` serves them, weakest first.\n"
        ));
    } else if let Some((topic, at)) = next_due(standings, now) {
        out.push_str(&format!(
            "\nNothing is due; next: {} {}.\n",
            topic.label(),
            when(at, now)
        ));
    }
    out.push_str(
        "1st: right first time, with no hints (a question in parts: every mark). Mastery\n\
         0-100: the chance of recalling a topic now times how long the memory would last\n\
         (100 at 30 days): weak under 25, shaky under 50, good under 75, strong from 75. One\n\
         right answer only starts a memory; each right answer on a later day, when the topic\n\
         is due, raises it, and time and wrong answers lower it. A question in parts counts\n\
         by the share of its marks.\n",
    );
    out
}

/// `practice --due --json`: `[{"topic", "attempts", "right_first_time", "mastery",
/// "due"}]` for every topic, `due` in RFC 3339.
pub fn listing_json(standings: &[Standing]) -> String {
    #[derive(Serialize)]
    struct Row<'a> {
        topic: &'a str,
        attempts: u32,
        right_first_time: u32,
        mastery: u8,
        due: String,
    }
    let rows: Vec<Row> = standings
        .iter()
        .map(|s| Row {
            topic: s.topic.id(),
            attempts: s.attempts,
            right_first_time: s.right_first_time,
            mastery: s.mastery,
            due: s.due.to_rfc3339_opts(chrono::SecondsFormat::Secs, true),
        })
        .collect();
    serde_json::to_string(&rows).unwrap_or_else(|_| "[]".to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use chrono::TimeZone;

    fn t0() -> DateTime<Utc> {
        Utc.with_ymd_and_hms(2026, 3, 1, 9, 0, 0)
            .single()
            .unwrap_or_default()
    }

    #[test]
    fn a_wrong_answer_is_due_within_minutes_and_a_right_one_later() {
        let wrong = review(None, Grade::Wrong, t0());
        let right = review(None, Grade::RightFirstTime, t0());
        assert!(wrong.due > t0() && wrong.due < right.due);
        assert!((wrong.due - t0()).num_minutes() <= 5);
        assert!(mastery(Some(&wrong), t0()) < mastery(Some(&right), t0()));
    }

    #[test]
    fn mastery_fades_with_time() {
        let m = review(None, Grade::RightFirstTime, t0());
        let soon = mastery(Some(&m), t0());
        let later = mastery(Some(&m), t0() + chrono::Duration::days(60));
        assert!(later < soon, "{later} < {soon}");
        assert_eq!(mastery(None, t0()), 0);
    }
}
