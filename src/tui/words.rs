//! What the tutor says about a checkpoint's answer, an exam round's marks and the
//! student's record, composed once from the state for both front ends: the full screen
//! styles, indents and boxes these words (`view`), the line mode prints them under
//! labels a screen reader announces (`crate::line`). Plain strings, no styles.

use super::checkpoint::Answered;
use super::front::Do;
use super::practice::Practice;
use crate::lessons::Lesson;
use crate::lessons::checkpoint::{Ask, label, letter, one_line, opening};
use crate::model::{Analysis, Curves};
use crate::practice::exam::{ExamMark, ExamRound};
use crate::practice::question::Misconception;
use crate::practice::records::schedule;

/// What the change a checkpoint made did, in words.
#[derive(Debug, Clone, PartialEq)]
pub enum Happened {
    /// The change could not be made: why.
    Refused(String),
    /// What the student is to change themselves, with the new values.
    Told(String),
    /// Each watched value, "ω_r 2.646 → 1".
    Watched(Vec<String>),
    Nothing,
}

/// A marked checkpoint, in words.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckpointWords {
    /// What was predicted: "a) Nowhere: …", or the number.
    pub given: String,
    pub right: bool,
    /// The mark: "right", "not what happens", "not within 5% of it".
    pub mark: String,
    /// The right answer, when the prediction was not it.
    pub answer: Option<String>,
    pub happened: Happened,
    pub explain: String,
    /// "Misconception (id): …" when the prediction revealed one.
    pub misconception: Option<String>,
    /// "See the paragraph “…” in the lesson." when a paragraph answers the mistake.
    pub see: Option<String>,
    /// Whether this was the first answer (the one the record keeps).
    pub first: bool,
}

/// The words for `done`, an answer to `lesson`'s checkpoint, with the wing now on
/// screen (`a`, `c`).
pub fn checkpoint_words(
    lesson: &Lesson,
    done: &Answered,
    a: &Analysis,
    c: &Curves,
) -> Option<CheckpointWords> {
    let cp = lesson.checkpoint.as_ref()?;
    let o = &done.outcome;
    let given = match &cp.ask {
        Ask::Choices(choices) => choices
            .iter()
            .enumerate()
            .find(|(i, _)| letter(*i).to_string() == o.given)
            .map(|(i, ch)| format!("{}) {}", letter(i), one_line(&ch.text.render(a, c))))
            .unwrap_or_else(|| o.given.clone()),
        Ask::Number { .. } => o.given.clone(),
    };
    let mark = match (&cp.ask, o.right) {
        (_, true) => "right".to_string(),
        (Ask::Number { tolerance, .. }, false) => format!(
            "not within {}% of it",
            crate::format::num(tolerance * 100.0)
        ),
        (Ask::Choices(_), false) => "not what happens".to_string(),
    };
    let happened = if let Some(e) = &done.change_error {
        Happened::Refused(e.clone())
    } else if let Some(change) = &done.change {
        Happened::Told(change.clone())
    } else if !done.watched.is_empty() {
        Happened::Watched(
            done.watched
                .iter()
                .map(|(n, b, after)| format!("{} {b} → {after}", label(n)))
                .collect(),
        )
    } else {
        Happened::Nothing
    };
    let misconception = o.idea.map(|idea| {
        format!(
            "Misconception ({}): {}",
            idea.id(),
            crate::practice::marking::checkpoint::explanation(idea)
        )
    });
    let see = o
        .see
        .and_then(|n| opening(lesson, n, a, c))
        .map(|(words, shown)| {
            let note = if shown {
                " in the lesson"
            } else {
                " (not shown for this wing)"
            };
            format!("See the paragraph “{words}”{note}.")
        });
    Some(CheckpointWords {
        given,
        right: o.right,
        mark,
        answer: (!o.right).then(|| done.right_answer.clone()),
        happened,
        explain: done.explain.clone(),
        misconception,
        see,
        first: done.first,
    })
}

/// Said when a checkpoint is answered again.
pub const FIRST_ANSWER_KEPT: &str =
    "Your first answer to this checkpoint is the one kept in your record.";

/// A named mistake in words.
pub fn misconception_words(m: Misconception) -> &'static str {
    m.short()
}

/// What the marking said beyond "Not right (you gave …).", if anything.
pub fn explanation(feedback: &str) -> Option<&str> {
    let rest = match feedback.strip_prefix("Not right (you gave ") {
        Some(r) => r.split_once(").").map(|(_, rest)| rest.trim())?,
        None => feedback.trim(),
    };
    (!rest.is_empty()).then_some(rest)
}

/// One question of a marked round, in words.
#[derive(Debug, Clone, PartialEq)]
pub struct MarkWords {
    /// "right, 2/2" or "wrong, 0/2"; a question in parts its marks, "9/12 marks".
    pub verdict: String,
    /// "you gave 800" or "no answer".
    pub given: String,
    /// "Misconception: ω0 given for ω_r." when the answer showed one.
    pub misconception: Option<String>,
    /// Why a given answer was wrong, beyond "not right", when the marking said.
    pub why: Option<String>,
}

pub fn mark_words(m: &ExamMark) -> MarkWords {
    // A question in parts: each part's codes, where any part was answered.
    if let Some(parts) = m
        .parts
        .as_ref()
        .filter(|p| p.parts.iter().any(|pm| pm.given.is_some()))
    {
        let codes: Vec<String> = parts
            .parts
            .iter()
            .map(|pm| format!("({}) {}", pm.label, pm.codes_line()))
            .collect();
        return MarkWords {
            verdict: format!("{}/{} marks", m.awarded, m.marks),
            given: format!("marked part by part: {}", codes.join(", ")),
            misconception: None,
            why: None,
        };
    }
    MarkWords {
        verdict: match (&m.parts, m.correct) {
            (Some(_), _) => format!("{}/{} marks", m.awarded, m.marks),
            (None, true) => format!("right, {}/{}", m.awarded, m.marks),
            (None, false) => format!("wrong, {}/{}", m.awarded, m.marks),
        },
        given: match m.given.as_deref() {
            Some(g) => format!("you gave {g}"),
            None => "no answer".to_string(),
        },
        misconception: m
            .misconception
            .map(|mc| format!("Misconception: {}.", misconception_words(mc))),
        why: explanation(&m.feedback)
            .filter(|_| !m.correct && m.given.is_some())
            .map(str::to_string),
    }
}

/// The question asked now as a front end heads it: its topic, and for a question in
/// parts the part chosen, "in parts: pure resonance, part (a) of a–e, 2 marks".
pub fn question_heading(item: &crate::practice::Item, part: usize) -> String {
    match item {
        crate::practice::Item::Single(q) => q.topic.label().to_string(),
        crate::practice::Item::Structured(s) => match s.parts.get(part) {
            Some(p) => format!(
                "{}, part ({}) of {}, {} mark{}",
                s.topic.label(),
                p.label,
                s.labels(),
                p.marks(),
                if p.marks() == 1 { "" } else { "s" }
            ),
            None => s.topic.label().to_string(),
        },
    }
}

/// How to type the answer asked now: the part's form, or the question's.
pub fn answer_form(item: &crate::practice::Item, part: usize) -> String {
    match item {
        crate::practice::Item::Single(q) => q.answer_form().to_string(),
        crate::practice::Item::Structured(s) => s
            .parts
            .get(part)
            .map(|p| p.form.clone())
            .unwrap_or_default(),
    }
}

/// `s` with its first letter a capital.
pub fn capitalised(s: &str) -> String {
    let mut chars = s.chars();
    match chars.next() {
        Some(first) => first.to_uppercase().chain(chars).collect(),
        None => String::new(),
    }
}

/// A round's terms: "3 questions, 10 minutes, no hints or lessons; marked at the end,
/// or when time is up."
pub fn round_terms(round: &ExamRound) -> String {
    let minutes = round.limit().map_or(0, |l| l.as_secs() / 60);
    format!(
        "{} question{}, {minutes} minute{}, no hints or lessons; marked at the end, or when time is up.",
        round.len(),
        if round.len() == 1 { "" } else { "s" },
        if minutes == 1 { "" } else { "s" }
    )
}

/// "4:59": the time left, counting a started second as whole, so 0:00 is shown only
/// once time is up.
pub fn clock(left: std::time::Duration) -> String {
    let secs = left.as_secs() + u64::from(left.subsec_nanos() > 0);
    format!("{}:{:02}", secs / 60, secs % 60)
}

/// How a note about the record is meant: as plain information, as the next thing to do,
/// as a side remark, or as a problem.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tone {
    Text,
    Suggestion,
    Aside,
    Problem,
}

/// The notes under the record's table: the last exam, what to do next, what is due,
/// the misconceptions met, where it is saved and any problem with the file.
pub fn record_notes(p: &Practice) -> Vec<(Tone, String)> {
    let now = p.clock.wall();
    let standings = p.store.standings(now);
    let mut notes = Vec::new();
    if let Some(e) = p.store.exams().last() {
        let score = if e.out_of > 0 {
            format!("{}/{} marks", e.marks, e.out_of)
        } else {
            format!("{}/{}", e.right, e.total)
        };
        notes.push((
            Tone::Text,
            format!(
                "Last exam: {score} in {}:{:02}{}",
                e.seconds / 60,
                e.seconds % 60,
                match e.ended.as_str() {
                    "time_up" => ", time ran out",
                    "abandoned" => ", abandoned",
                    _ => "",
                }
            ),
        ));
    }
    let (topic, start) = p.suggestion();
    let weakest = p.front.key(Do::Weakest);
    notes.push((
        Tone::Suggestion,
        if start {
            format!("Start with {} ({weakest})", topic.label())
        } else {
            format!("Weakest: {} ({weakest})", topic.label())
        },
    ));
    let due = standings
        .iter()
        .filter(|s| s.tried && s.is_due(now))
        .count();
    if due > 0 {
        notes.push((
            Tone::Suggestion,
            format!(
                "{due} topic{} due for review ({})",
                if due == 1 { "" } else { "s" },
                p.front.key(Do::Review)
            ),
        ));
    } else if let Some((t, at)) = schedule::next_due(&standings, now) {
        notes.push((
            Tone::Aside,
            format!("Next review: {} {}", t.label(), schedule::when(at, now)),
        ));
    }
    let met = p.store.misconceptions_met();
    if !met.is_empty() {
        let list: Vec<String> = met
            .iter()
            .map(|(id, n)| {
                let name = match Misconception::from_id(id) {
                    Some(m) => misconception_words(m).to_string(),
                    None => id.replace('_', " "),
                };
                if *n > 1 {
                    format!("{name} ×{n}")
                } else {
                    name
                }
            })
            .collect();
        notes.push((
            Tone::Text,
            format!("Misconceptions met: {}", list.join(", ")),
        ));
    }
    notes.push((
        Tone::Aside,
        match (p.store.path(), p.store.problem()) {
            // Why follows, among the warnings.
            (_, Some(_)) => "not saved: this session's progress is kept in memory".to_string(),
            (Some(path), None) => format!("saved to {}", path.display()),
            (None, None) => "not saved (this session only)".to_string(),
        },
    ));
    for w in &p.warnings {
        notes.push((Tone::Problem, w.clone()));
    }
    notes
}
