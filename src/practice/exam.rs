//! A timed exam round: N questions, no hints, marked at the end.

use super::generate;
use super::question::{Question, Topic};
use super::session::Records;
use std::time::{Duration, Instant};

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
    pub solution: String,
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
            if self.timed_out { ", time ran out" } else { "" }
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
}

impl ExamRound {
    /// `count` questions (at least 1) covering the topics in turn; `limit` None for no clock.
    pub fn new(seed: u64, count: usize, limit: Option<Duration>, now: Instant) -> ExamRound {
        let count = count.max(1);
        ExamRound {
            seed,
            questions: generate::questions(seed ^ EXAM_SALT, count),
            answers: vec![None; count],
            position: 0,
            started: now,
            limit,
            result: None,
            unsaved: Records::default(),
        }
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

    /// Records (or replaces) the answer to the current question without marking it. Input
    /// that cannot be read is refused with the expected form, and nothing is recorded.
    pub fn answer(&mut self, input: &str, now: Instant) -> Result<(), ExamRefusal> {
        if self.result.is_some() {
            return Err(ExamRefusal::Marked);
        }
        if self.is_time_up(now) {
            self.finish(now);
            return Err(ExamRefusal::TimeUp);
        }
        self.current()
            .check(input)
            .map_err(|e| ExamRefusal::Unreadable(e.message))?;
        let i = self.position.min(self.answers.len() - 1);
        self.answers[i] = Some(input.trim().to_string());
        Ok(())
    }

    /// Marks the round (once; later calls return the same result). Unanswered questions
    /// are wrong. Every question counts as attempted in the topic records.
    pub fn finish(&mut self, now: Instant) -> &ExamResult {
        let result = match self.result.take() {
            Some(r) => r,
            None => self.mark(now),
        };
        self.result.insert(result)
    }

    fn mark(&mut self, now: Instant) -> ExamResult {
        let mut elapsed = now.saturating_duration_since(self.started);
        let mut timed_out = false;
        if let Some(limit) = self.limit
            && elapsed >= limit
        {
            elapsed = limit;
            timed_out = true;
        }
        let mut marks = Vec::with_capacity(self.questions.len());
        for (q, given) in self.questions.iter().zip(&self.answers) {
            let mark = given.as_deref().and_then(|g| q.check(g).ok());
            let correct = mark.as_ref().is_some_and(|m| m.correct);
            let feedback = match &mark {
                Some(m) => m.feedback.clone(),
                None => "Not answered.".to_string(),
            };
            let record = self.unsaved.entry(q.topic);
            record.attempts += 1;
            if correct {
                record.right_first_time += 1;
            }
            marks.push(ExamMark {
                topic: q.topic,
                given: given.clone(),
                correct,
                answer: q.answer_text(),
                feedback,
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
}
