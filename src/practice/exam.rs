//! A timed exam round: N questions across the topics, single ones and questions in parts
//! (or only one kind, as chosen), no hints, nothing marked until the end, the score in
//! marks.

use super::answer::{Answer, Form, read};
use super::families::{generate, set};
use super::marking::{StructuredMark, Verdict};
use super::question::{Misconception, Question, Topic};
use super::records::Records;
use super::records::schedule::Grade;
use super::rng::Rng;
use super::structured::{Item, SINGLE_MARKS};
use std::time::{Duration, Instant};

/// Questions in a round and its time limit unless the student chooses others.
pub const DEFAULT_QUESTIONS: usize = 5;
pub const DEFAULT_MINUTES: u64 = 15;
/// The range a round's length and time may be set in.
pub const MAX_QUESTIONS: usize = 100;
pub const MAX_MINUTES: u64 = 600;

/// Salt so that an exam for seed N is not the practice sequence for seed N.
const EXAM_SALT: u64 = 0xE8A3_0000_0000_0001;

/// Which questions a round asks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ExamKind {
    /// Short questions first, then questions in parts (about a third), as on a paper.
    #[default]
    Mixed,
    /// Questions in parts only.
    Structured,
    /// Single (short) questions only.
    Short,
}

impl ExamKind {
    pub const ALL: [ExamKind; 3] = [ExamKind::Mixed, ExamKind::Structured, ExamKind::Short];

    /// The words the exam setup shows.
    pub fn label(self) -> &'static str {
        match self {
            ExamKind::Mixed => "a mix, as on a paper",
            ExamKind::Structured => "questions in parts",
            ExamKind::Short => "short questions",
        }
    }

    /// The next kind (with `up`) or the one before, round the list.
    pub fn step(self, up: bool) -> ExamKind {
        let i = ExamKind::ALL.iter().position(|&k| k == self).unwrap_or(0);
        let n = ExamKind::ALL.len();
        ExamKind::ALL[if up { (i + 1) % n } else { (i + n - 1) % n }]
    }
}

/// One question's mark.
#[derive(Debug, Clone, PartialEq)]
pub struct ExamMark {
    pub topic: Topic,
    /// What the student typed, if anything (a question in parts: None; see `parts`).
    pub given: Option<String>,
    /// Every mark gained.
    pub correct: bool,
    /// The expected answer, for people (a question in parts: each part's, in turn).
    pub answer: String,
    /// Why it was wrong, where that is known (a question in parts: its codes part by
    /// part).
    pub feedback: String,
    /// The named mistake the answer shows, where it matched a known one.
    pub misconception: Option<Misconception>,
    pub prompt: String,
    pub solution: String,
    /// Marks gained and available: a single question is worth [`SINGLE_MARKS`] (M1 A1
    /// right, M1 A0 close).
    pub awarded: u32,
    pub marks: u32,
    /// A question in parts: each part's mark, codes and feedback.
    pub parts: Option<StructuredMark>,
}

/// How a round came to be marked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ended {
    /// Every question answered, or the student handed it in.
    Finished,
    /// The clock reached 0:00.
    TimeUp,
    /// The student abandoned it (Esc, then y).
    Abandoned,
}

impl Ended {
    /// The id kept in the progress file.
    pub fn id(self) -> &'static str {
        match self {
            Ended::Finished => "finished",
            Ended::TimeUp => "time_up",
            Ended::Abandoned => "abandoned",
        }
    }
}

/// The marked round.
#[derive(Debug, Clone, PartialEq)]
pub struct ExamResult {
    pub marks: Vec<ExamMark>,
    /// Questions with every mark.
    pub right: usize,
    pub total: usize,
    /// Marks gained and available, over every question.
    pub awarded: u32,
    pub out_of: u32,
    /// Time from the start to the marking (capped at the limit).
    pub elapsed: Duration,
    /// Whether the time ran out before the student finished.
    pub timed_out: bool,
    pub ended: Ended,
}

impl ExamResult {
    /// "31/42 marks (74%) in 12:05"
    pub fn summary(&self) -> String {
        let pct = (100 * self.awarded + self.out_of / 2)
            .checked_div(self.out_of)
            .unwrap_or(0);
        let secs = self.elapsed.as_secs();
        format!(
            "{}/{} marks ({pct}%) in {}:{:02}{}",
            self.awarded,
            self.out_of,
            secs / 60,
            secs % 60,
            match self.ended {
                Ended::TimeUp => ", time ran out",
                Ended::Abandoned => ", abandoned",
                Ended::Finished => "",
            }
        )
    }
}

/// Why an exam answer was not taken.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ExamRefusal {
    /// The input cannot be read as an answer of this question's form.
    Unreadable(String),
    /// Time is up (the round has been marked).
    TimeUp,
    /// The round was already marked.
    Marked,
}

impl std::fmt::Display for ExamRefusal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ExamRefusal::Unreadable(m) => f.write_str(m),
            ExamRefusal::TimeUp => f.write_str("time is up: the round has been marked"),
            ExamRefusal::Marked => f.write_str("this round has been marked already"),
        }
    }
}

/// A timed round. Time is passed in (`now`) so the UI drives the clock and tests can too.
#[derive(Debug, Clone)]
pub struct ExamRound {
    seed: u64,
    items: Vec<Item>,
    /// One answer box a part (a single question has one): the answer handed in with
    /// Enter.
    answers: Vec<Vec<Option<String>>>,
    /// What each box holds now, where that is not its answer: text typed and not (yet)
    /// handed in. When the round is marked, a box's text that is not blank is its
    /// answer; a blank box keeps the answer handed in before.
    drafts: Vec<Vec<Option<String>>>,
    position: usize,
    /// The chosen part of the current question.
    part: usize,
    started: Instant,
    limit: Option<Duration>,
    result: Option<ExamResult>,
    unsaved: Records,
    grades: Vec<(Topic, Grade)>,
    /// Misconceptions the marking met and not yet handed over.
    misconceptions: Vec<Misconception>,
    /// A question to show for a question in parts without parts (the templates never
    /// make one).
    fallback: Question,
}

/// `count` topics from `pool` for a round: every run through the pool in an order
/// shuffled by the seed, and never one topic twice in a row (across runs too).
fn topics_from(seed: u64, count: usize, pool: &[Topic], salt: u64) -> Vec<Topic> {
    let mut out: Vec<Topic> = Vec::with_capacity(count);
    let mut block = 0u64;
    while out.len() < count && !pool.is_empty() {
        let mut order = pool.to_vec();
        Rng::for_item(seed, block | salt).shuffle(&mut order);
        if order.len() > 1 && out.last() == order.first() {
            let j = 1 + Rng::for_item(seed, block | (salt >> 1)).below(order.len() - 1);
            order.swap(0, j);
        }
        out.extend(order.into_iter().take(count - out.len()));
        block += 1;
    }
    out
}

/// `count` topics for a round of every kind: every run through the topics in an order
/// shuffled by the seed, and never one topic twice in a row (across runs too).
pub fn topics(seed: u64, count: usize) -> Vec<Topic> {
    topics_from(seed, count, &Topic::ALL, 1 << 62)
}

/// The topics of a round of `kind`: a mix is its short questions first, then its
/// questions in parts (a third of the round, rounded, at least one in a round of two or
/// more), as a paper orders them.
pub fn round_topics(seed: u64, count: usize, kind: ExamKind) -> Vec<Topic> {
    match kind {
        ExamKind::Short => topics_from(seed, count, &Topic::SINGLE, 1 << 62),
        ExamKind::Structured => topics_from(seed, count, &Topic::STRUCTURED, 1 << 59),
        ExamKind::Mixed => {
            let long = if count >= 2 { (count + 1) / 3 } else { 0 };
            let mut out = topics_from(seed, count - long, &Topic::SINGLE, 1 << 62);
            out.extend(topics_from(seed, long, &Topic::STRUCTURED, 1 << 59));
            out
        }
    }
}

impl ExamRound {
    /// A mixed round of `count` questions (at least 1); `limit` None for no clock.
    pub fn new(seed: u64, count: usize, limit: Option<Duration>, now: Instant) -> ExamRound {
        ExamRound::of_kind(seed, count, ExamKind::Mixed, limit, now)
    }

    /// A round of `count` questions (at least 1) of `kind`.
    pub fn of_kind(
        seed: u64,
        count: usize,
        kind: ExamKind,
        limit: Option<Duration>,
        now: Instant,
    ) -> ExamRound {
        let count = count.clamp(1, MAX_QUESTIONS);
        let salted = seed ^ EXAM_SALT;
        let items = round_topics(salted, count, kind)
            .into_iter()
            .enumerate()
            .map(|(i, t)| set::item_on(t, &mut Rng::for_item(salted, i as u64)))
            .collect();
        ExamRound::with_items(seed, items, limit, now)
    }

    fn with_items(seed: u64, items: Vec<Item>, limit: Option<Duration>, now: Instant) -> ExamRound {
        let answers: Vec<Vec<Option<String>>> = items.iter().map(boxes).collect();
        ExamRound {
            seed,
            items,
            drafts: answers.clone(),
            answers,
            position: 0,
            part: 0,
            started: now,
            limit,
            result: None,
            unsaved: Records::default(),
            grades: Vec::new(),
            misconceptions: Vec::new(),
            fallback: generate::build(Topic::NaturalFrequency, &crate::model::Params::airplane_w()),
        }
    }

    /// The time limit, if any.
    pub fn limit(&self) -> Option<Duration> {
        self.limit
    }

    /// Whether the round is under way: started and not yet marked.
    pub fn is_running(&self) -> bool {
        self.result.is_none()
    }

    /// A round of the given questions (at least one), for a teacher's own set or a test.
    pub fn from_questions(
        seed: u64,
        questions: Vec<Question>,
        limit: Option<Duration>,
        now: Instant,
    ) -> Option<ExamRound> {
        ExamRound::from_items(
            seed,
            questions.into_iter().map(Item::Single).collect(),
            limit,
            now,
        )
    }

    /// A round of the given items (at least one).
    pub fn from_items(
        seed: u64,
        items: Vec<Item>,
        limit: Option<Duration>,
        now: Instant,
    ) -> Option<ExamRound> {
        (!items.is_empty()).then(|| ExamRound::with_items(seed, items, limit, now))
    }

    pub fn seed(&self) -> u64 {
        self.seed
    }

    pub fn len(&self) -> usize {
        self.items.len()
    }

    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// The current question's index, from 0.
    pub fn position(&self) -> usize {
        self.position
    }

    /// The chosen part of the current question (0 for a single question).
    pub fn part(&self) -> usize {
        self.part
    }

    pub fn current_item(&self) -> &Item {
        &self.items[self.position.min(self.items.len() - 1)]
    }

    /// The question answered now: the single question, or the chosen part's.
    pub fn current(&self) -> &Question {
        match self.current_item() {
            Item::Single(q) => q,
            Item::Structured(s) => match s.parts.get(self.part).or(s.parts.first()) {
                Some(p) => &p.question,
                // Every template has parts.
                None => &self.fallback,
            },
        }
    }

    pub fn items(&self) -> &[Item] {
        &self.items
    }

    /// The answer typed for question `i` (its first part), if any.
    pub fn answer_at(&self, i: usize) -> Option<&str> {
        self.part_answer(i, 0)
    }

    /// The answer typed for part `part` of question `i`, if any.
    pub fn part_answer(&self, i: usize, part: usize) -> Option<&str> {
        self.answers.get(i)?.get(part)?.as_deref()
    }

    /// What box `part` of question `i` holds: the text typed in it, else its answer.
    pub fn box_text(&self, i: usize, part: usize) -> Option<&str> {
        match self.drafts.get(i)?.get(part)? {
            Some(d) => Some(d.as_str()),
            None => self.part_answer(i, part),
        }
    }

    /// Keeps `text`, typed in box `part` of the current question and not handed in, so
    /// that it is there when the student comes back to the question and is marked as
    /// it stands when the round ends (see [`ExamRound::end`]).
    pub fn keep_typed(&mut self, part: usize, text: &str) {
        if self.result.is_some() {
            return;
        }
        let i = self.position.min(self.items.len() - 1);
        let same = self.part_answer(i, part) == Some(text);
        if let Some(slot) = self.drafts.get_mut(i).and_then(|d| d.get_mut(part)) {
            *slot = (!same).then(|| text.to_string());
        }
    }

    /// Questions with every box answered (handed in with Enter).
    pub fn answered(&self) -> usize {
        self.answers
            .iter()
            .filter(|a| a.iter().all(Option::is_some))
            .count()
    }

    /// The first question with a box left empty, if any.
    pub fn first_unanswered(&self) -> Option<usize> {
        self.answers
            .iter()
            .position(|a| a.iter().any(Option::is_none))
    }

    pub fn go_to(&mut self, i: usize) {
        self.position = i.min(self.items.len() - 1);
        self.part = 0;
    }

    /// Chooses part `i` of the current question (clamped).
    pub fn select_part(&mut self, i: usize) {
        let n = self.answers.get(self.position).map_or(1, Vec::len);
        self.part = i.min(n.saturating_sub(1));
    }

    /// To the next question; false at the last one.
    pub fn next_question(&mut self) -> bool {
        if self.position + 1 < self.items.len() {
            self.position += 1;
            self.part = 0;
            true
        } else {
            false
        }
    }

    pub fn previous_question(&mut self) -> bool {
        if self.position > 0 {
            self.position -= 1;
            self.part = 0;
            true
        } else {
            false
        }
    }

    /// Time left, or None without a limit.
    pub fn remaining(&self, now: Instant) -> Option<Duration> {
        self.limit
            .map(|l| l.saturating_sub(now.saturating_duration_since(self.started)))
    }

    pub fn is_time_up(&self, now: Instant) -> bool {
        self.remaining(now) == Some(Duration::ZERO)
    }

    /// Records (or replaces) the answer to the current question (or its chosen part)
    /// without marking it: an answer is taken as typed (a unit of the wrong kind, a word
    /// for a number), and marked with everything else at the end. Only input that cannot
    /// be read at all is refused, with a neutral message that says so and nothing more
    /// ("not read as a number in s⁻¹"): a round gives no feedback before its mark sheet.
    pub fn answer(&mut self, input: &str, now: Instant) -> Result<(), ExamRefusal> {
        if self.result.is_some() {
            return Err(ExamRefusal::Marked);
        }
        if self.is_time_up(now) {
            self.finish(now);
            return Err(ExamRefusal::TimeUp);
        }
        if !self.readable(self.position, self.part, input) {
            return Err(ExamRefusal::Unreadable(format!(
                "not read as {}",
                self.current().answer_shape()
            )));
        }
        let (i, part) = (self.position.min(self.answers.len() - 1), self.part);
        if let Some(slot) = self.answers[i].get_mut(part) {
            *slot = Some(input.trim().to_string());
        }
        if let Some(slot) = self.drafts[i].get_mut(part) {
            *slot = None;
        }
        Ok(())
    }

    /// Whether `input` can be read as an answer to box `part` of question `i` (as Enter
    /// takes answers: no feedback on its form or units until the round is marked).
    fn readable(&self, i: usize, part: usize, input: &str) -> bool {
        match self.items.get(i) {
            Some(Item::Structured(s)) => s.readable(part, input),
            Some(Item::Single(q)) => {
                let form = match q.answer {
                    Answer::Expression(_) => Form::Function,
                    _ => Form::Values,
                };
                read(input, form).is_ok() || q.given_range(input).is_some_and(|r| r.is_ok())
            }
            None => false,
        }
    }

    /// After an answer is taken: the next box left empty, this question's later parts
    /// first, then the questions after it (round to the start). False when every box
    /// has an answer.
    pub fn advance(&mut self) -> bool {
        let n = self.items.len();
        let here = self.position.min(n - 1);
        if let Some(k) =
            (self.part + 1..self.answers[here].len()).find(|&k| self.answers[here][k].is_none())
        {
            self.part = k;
            return true;
        }
        for step in 1..=n {
            let i = (here + step) % n;
            if let Some(k) = self.answers[i].iter().position(Option::is_none) {
                self.position = i;
                self.part = k;
                return true;
            }
        }
        false
    }

    /// Marks the round (once; later calls return the same result). Unanswered questions
    /// are wrong. Every question counts as attempted in the topic records.
    pub fn finish(&mut self, now: Instant) -> &ExamResult {
        self.end(now, None, Ended::Finished)
    }

    /// Marks the round with every box as it stands: text typed in a box and not handed
    /// in is its answer, in every question, not only the one on screen — unless the box
    /// is blank, or its text could not be read and an answer was handed in before, which
    /// then stands (as Enter would have refused the text and kept the answer). `pending`,
    /// text typed and not kept with [`ExamRound::keep_typed`], is taken the same way for
    /// the current question (or its chosen part). At 0:00, when the student finishes or
    /// abandons the round, or when the tutor is stopped.
    pub fn end(&mut self, now: Instant, pending: Option<&str>, how: Ended) -> &ExamResult {
        if self.result.is_none() {
            if let Some(text) = pending {
                self.keep_typed(self.part, text);
            }
            let drafts = std::mem::take(&mut self.drafts);
            for (i, row) in drafts.iter().enumerate() {
                for (part, draft) in row.iter().enumerate() {
                    let Some(text) = draft.as_deref().map(str::trim).filter(|t| !t.is_empty())
                    else {
                        continue;
                    };
                    let given = self.part_answer(i, part).is_some();
                    if (!given || self.readable(i, part, text))
                        && let Some(slot) = self.answers.get_mut(i).and_then(|a| a.get_mut(part))
                    {
                        *slot = Some(text.to_string());
                    }
                }
            }
            self.drafts = self.answers.iter().map(|a| vec![None; a.len()]).collect();
        }
        let result = match self.result.take() {
            Some(r) => r,
            None => self.mark(now, how),
        };
        self.result.insert(result)
    }

    fn mark(&mut self, now: Instant, how: Ended) -> ExamResult {
        let mut elapsed = now.saturating_duration_since(self.started);
        let mut timed_out = false;
        let mut ended = how;
        if let Some(limit) = self.limit
            && elapsed >= limit
        {
            elapsed = limit;
            timed_out = true;
            ended = Ended::TimeUp;
        }
        let mut marks = Vec::with_capacity(self.items.len());
        // Taken out while they are marked, so the records can be written to as they go.
        let items = std::mem::take(&mut self.items);
        let answers = std::mem::take(&mut self.answers);
        for (item, given) in items.iter().zip(&answers) {
            let mark = match item {
                Item::Single(q) => self.mark_single(q, given.first().cloned().flatten()),
                Item::Structured(s) => {
                    let answers: Vec<Option<&str>> = given.iter().map(|a| a.as_deref()).collect();
                    let m = s.mark(&answers);
                    let record = self.unsaved.entry(s.topic);
                    record.attempts += 1;
                    record.marks += m.awarded;
                    record.marks_out_of += m.marks;
                    if m.awarded == m.marks {
                        record.right_first_time += 1;
                    }
                    self.grades
                        .push((s.topic, Grade::of_marks(m.awarded, m.marks, false)));
                    for p in &m.parts {
                        if let Some(mc) = p.misconception
                            && !self.misconceptions.contains(&mc)
                        {
                            self.misconceptions.push(mc);
                        }
                    }
                    let codes: Vec<String> = m
                        .parts
                        .iter()
                        .map(|p| format!("({}) {}", p.label, p.codes_line()))
                        .collect();
                    ExamMark {
                        topic: s.topic,
                        given: None,
                        correct: m.awarded == m.marks,
                        answer: s
                            .parts
                            .iter()
                            .map(|p| format!("({}) {}", p.label, p.key))
                            .collect::<Vec<_>>()
                            .join("; "),
                        feedback: codes.join(", "),
                        misconception: None,
                        prompt: s.stem.clone(),
                        solution: s
                            .parts
                            .iter()
                            .map(|p| format!("({}) {}", p.label, p.question.solution))
                            .collect::<Vec<_>>()
                            .join("\n"),
                        awarded: m.awarded,
                        marks: m.marks,
                        parts: Some(m),
                    }
                }
            };
            marks.push(mark);
        }
        self.items = items;
        self.answers = answers;
        let right = marks.iter().filter(|m| m.correct).count();
        ExamResult {
            total: marks.len(),
            awarded: marks.iter().map(|m| m.awarded).sum(),
            out_of: marks.iter().map(|m| m.marks).sum(),
            marks,
            right,
            elapsed,
            timed_out,
            ended,
        }
    }

    fn mark_single(&mut self, q: &Question, given: Option<String>) -> ExamMark {
        let mark = given.as_deref().map(|g| q.check(g));
        let correct = matches!(&mark, Some(Ok(m)) if m.correct);
        let feedback = match &mark {
            Some(Ok(m)) => m.feedback.clone(),
            Some(Err(e)) => format!("Not right: {}.", e.message.trim_end_matches('.')),
            None => "Not answered.".to_string(),
        };
        let misconception = match &mark {
            Some(Ok(m)) => m.misconception,
            _ => None,
        };
        // A close answer is not right in an exam, but the schedule knows it was a slip.
        let close = matches!(&mark, Some(Ok(m)) if m.verdict == Verdict::Close);
        let record = self.unsaved.entry(q.topic);
        record.attempts += 1;
        if correct {
            record.right_first_time += 1;
        }
        self.grades.push((
            q.topic,
            if correct {
                Grade::RightFirstTime
            } else if close {
                Grade::Close
            } else {
                Grade::Wrong
            },
        ));
        if !correct {
            self.misconceptions.extend(misconception);
        }
        ExamMark {
            topic: q.topic,
            given,
            correct,
            answer: q.answer_text(),
            feedback,
            misconception,
            prompt: q.prompt.clone(),
            solution: q.solution.clone(),
            awarded: if correct {
                SINGLE_MARKS
            } else if close {
                SINGLE_MARKS / 2
            } else {
                0
            },
            marks: SINGLE_MARKS,
            parts: None,
        }
    }

    pub fn result(&self) -> Option<&ExamResult> {
        self.result.as_ref()
    }

    /// The topic records the marked round adds (empty before marking, and after the first
    /// call), to hand to the progress store.
    pub fn take_unsaved(&mut self) -> Records {
        std::mem::take(&mut self.unsaved)
    }

    /// The marked questions graded for the scheduler (once).
    pub fn take_grades(&mut self) -> Vec<(Topic, Grade)> {
        std::mem::take(&mut self.grades)
    }

    /// The misconceptions the marking met since the last call, to hand to the progress
    /// store.
    pub fn take_misconceptions(&mut self) -> Vec<Misconception> {
        std::mem::take(&mut self.misconceptions)
    }
}

/// One answer box a part.
fn boxes(item: &Item) -> Vec<Option<String>> {
    match item {
        Item::Single(_) => vec![None],
        Item::Structured(s) => vec![None; s.parts.len().max(1)],
    }
}
