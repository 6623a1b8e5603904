//! A timed exam round: N questions across the topics, no hints, marked at the end.

use super::answer::{Answer, Form, read};
use super::families::generate;
use super::marking::Verdict;
use super::question::{Misconception, Question, Topic};
use super::records::Records;
use super::records::schedule::Grade;
use super::rng::Rng;
use std::time::{Duration, Instant};

/// Questions in a round and its time limit unless the student chooses others.
pub const DEFAULT_QUESTIONS: usize = 5;
pub const DEFAULT_MINUTES: u64 = 15;
/// The range a round's length and time may be set in.
pub const MAX_QUESTIONS: usize = 100;
pub const MAX_MINUTES: u64 = 600;

/// Salt so that an exam for seed N is not the practice sequence for seed N.
const EXAM_SALT: u64 = 0xE8A3_0000_0000_0001;

/// One question's mark.
#[derive(Debug, Clone, PartialEq)]
pub struct ExamMark {
    pub topic: Topic,
    /// What the student typed, if anything.
    pub given: Option<String>,
    pub correct: bool,
    /// The expected answer, for people.
    pub answer: String,
    /// Why it was wrong, where that is known.
    pub feedback: String,
    /// The named mistake the answer shows, where it matched a known one.
    pub misconception: Option<Misconception>,
    pub prompt: String,
    pub solution: String,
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
    pub right: usize,
    pub total: usize,
    /// Time from the start to the marking (capped at the limit).
    pub elapsed: Duration,
    /// Whether the time ran out before the student finished.
    pub timed_out: bool,
    pub ended: Ended,
}

impl ExamResult {
    /// "7/10 (70%) in 12:05"
    pub fn summary(&self) -> String {
        let pct = (100 * self.right + self.total / 2)
            .checked_div(self.total)
            .unwrap_or(0);
        let secs = self.elapsed.as_secs();
        format!(
            "{}/{} ({pct}%) in {}:{:02}{}",
            self.right,
            self.total,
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
    questions: Vec<Question>,
    answers: Vec<Option<String>>,
    position: usize,
    started: Instant,
    limit: Option<Duration>,
    result: Option<ExamResult>,
    unsaved: Records,
    grades: Vec<(Topic, Grade)>,
    /// Misconceptions the marking met and not yet handed over.
    misconceptions: Vec<Misconception>,
}

/// `count` topics for a round: every run through the topics in an order shuffled by the
/// seed, and never one topic twice in a row (across runs too).
pub fn topics(seed: u64, count: usize) -> Vec<Topic> {
    let mut out: Vec<Topic> = Vec::with_capacity(count);
    let mut block = 0u64;
    while out.len() < count {
        let mut order = Topic::ALL.to_vec();
        Rng::for_item(seed, block | (1 << 62)).shuffle(&mut order);
        if order.len() > 1 && out.last() == order.first() {
            let j = 1 + Rng::for_item(seed, block | (1 << 61)).below(order.len() - 1);
            order.swap(0, j);
        }
        out.extend(order.into_iter().take(count - out.len()));
        block += 1;
    }
    out
}

impl ExamRound {
    /// `count` questions (at least 1) covering the topics in turn; `limit` None for no clock.
    pub fn new(seed: u64, count: usize, limit: Option<Duration>, now: Instant) -> ExamRound {
        let count = count.clamp(1, MAX_QUESTIONS);
        let salted = seed ^ EXAM_SALT;
        let questions = topics(salted, count)
            .into_iter()
            .enumerate()
            .map(|(i, t)| generate::question_on(t, &mut Rng::for_item(salted, i as u64)))
            .collect();
        ExamRound {
            seed,
            questions,
            answers: vec![None; count],
            position: 0,
            started: now,
            limit,
            result: None,
            unsaved: Records::default(),
            grades: Vec::new(),
            misconceptions: Vec::new(),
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
        if questions.is_empty() {
            return None;
        }
        let mut round = ExamRound::new(seed, 1, limit, now);
        round.answers = vec![None; questions.len()];
        round.questions = questions;
        Some(round)
    }

    pub fn seed(&self) -> u64 {
        self.seed
    }

    pub fn len(&self) -> usize {
        self.questions.len()
    }

    pub fn is_empty(&self) -> bool {
        self.questions.is_empty()
    }

    /// The current question's index, from 0.
    pub fn position(&self) -> usize {
        self.position
    }

    pub fn current(&self) -> &Question {
        &self.questions[self.position.min(self.questions.len() - 1)]
    }

    pub fn questions(&self) -> &[Question] {
        &self.questions
    }

    /// The answer typed for question `i`, if any.
    pub fn answer_at(&self, i: usize) -> Option<&str> {
        self.answers.get(i).and_then(|a| a.as_deref())
    }

    pub fn answered(&self) -> usize {
        self.answers.iter().filter(|a| a.is_some()).count()
    }

    /// The first question without an answer, if any.
    pub fn first_unanswered(&self) -> Option<usize> {
        self.answers.iter().position(Option::is_none)
    }

    pub fn go_to(&mut self, i: usize) {
        self.position = i.min(self.questions.len() - 1);
    }

    /// To the next question; false at the last one.
    pub fn next_question(&mut self) -> bool {
        if self.position + 1 < self.questions.len() {
            self.position += 1;
            true
        } else {
            false
        }
    }

    pub fn previous_question(&mut self) -> bool {
        if self.position > 0 {
            self.position -= 1;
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

    /// Records (or replaces) the answer to the current question without marking it: an
    /// answer is taken as typed (a unit of the wrong kind, a word for a number), and
    /// marked with everything else at the end. Only input that cannot be read at all is
    /// refused, with a neutral message that says so and nothing more ("not read as a
    /// number in s⁻¹"): a round gives no feedback before its mark sheet.
    pub fn answer(&mut self, input: &str, now: Instant) -> Result<(), ExamRefusal> {
        if self.result.is_some() {
            return Err(ExamRefusal::Marked);
        }
        if self.is_time_up(now) {
            self.finish(now);
            return Err(ExamRefusal::TimeUp);
        }
        let q = self.current();
        let form = match q.answer {
            Answer::Expression(_) => Form::Function,
            _ => Form::Values,
        };
        if read(input, form).is_err() {
            return Err(ExamRefusal::Unreadable(format!(
                "not read as {}",
                q.answer_shape()
            )));
        }
        let i = self.position.min(self.answers.len() - 1);
        self.answers[i] = Some(input.trim().to_string());
        Ok(())
    }

    /// Marks the round (once; later calls return the same result). Unanswered questions
    /// are wrong. Every question counts as attempted in the topic records.
    pub fn finish(&mut self, now: Instant) -> &ExamResult {
        self.end(now, None, Ended::Finished)
    }

    /// Marks the round with `pending`, an answer typed and not yet submitted, taken as it
    /// stands for the current question (when not blank): at 0:00, or when the student
    /// abandons the round.
    pub fn end(&mut self, now: Instant, pending: Option<&str>, how: Ended) -> &ExamResult {
        if self.result.is_none()
            && let Some(text) = pending.map(str::trim).filter(|t| !t.is_empty())
        {
            let i = self.position.min(self.answers.len() - 1);
            self.answers[i] = Some(text.to_string());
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
        let mut marks = Vec::with_capacity(self.questions.len());
        for (q, given) in self.questions.iter().zip(&self.answers) {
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
            marks.push(ExamMark {
                topic: q.topic,
                given: given.clone(),
                correct,
                answer: q.answer_text(),
                feedback,
                misconception,
                prompt: q.prompt.clone(),
                solution: q.solution.clone(),
            });
        }
        let right = marks.iter().filter(|m| m.correct).count();
        ExamResult {
            total: marks.len(),
            marks,
            right,
            elapsed,
            timed_out,
            ended,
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
