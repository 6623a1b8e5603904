//! The Practice screen's state: a session of generated questions, an optional timed exam
//! round, and the progress store every answer is saved to.

use crate::practice::exam::ExamRound;
use crate::practice::progress::ProgressStore;
use crate::practice::session::{Outcome, PracticeSession};
use std::time::{Duration, Instant};

/// Questions in an exam round, and its time limit.
pub const EXAM_QUESTIONS: usize = 5;
pub const EXAM_MINUTES: u64 = 15;

/// What the student last saw happen.
#[derive(Debug, Clone, PartialEq)]
pub enum Feedback {
    Right(String),
    Wrong(String),
    /// Not an answer of the expected form; not counted.
    Unreadable(String),
    Note(String),
}

#[derive(Debug, Clone)]
pub struct Practice {
    pub session: PracticeSession,
    pub store: ProgressStore,
    pub input: String,
    pub feedback: Option<Feedback>,
    /// Problems with the progress file (a corrupt file moved aside, a failed save …).
    pub warnings: Vec<String>,
    pub exam: Option<ExamRound>,
}

impl Practice {
    pub fn new(seed: u64, store: ProgressStore, warnings: Vec<String>) -> Practice {
        Practice {
            session: PracticeSession::new(seed),
            store,
            input: String::new(),
            feedback: None,
            warnings,
            exam: None,
        }
    }

    /// Saves what this session added to the records; a failure becomes a warning.
    fn save(&mut self) {
        let unsaved = self.session.take_unsaved();
        self.store.add(&unsaved);
        if let Some(exam) = &mut self.exam {
            let marked = exam.take_unsaved();
            self.store.add(&marked);
        }
        match self.store.save() {
            Ok(w) => self.warnings.extend(w),
            Err(e) => self
                .warnings
                .push(format!("{e}; your records stay in memory")),
        }
    }

    pub fn submit(&mut self, now: Instant) {
        let input = std::mem::take(&mut self.input);
        if let Some(exam) = &mut self.exam {
            if exam.result().is_some() {
                // The marked round is on screen: Enter goes back to practice.
                self.next();
                return;
            }
            match exam.answer(&input, now) {
                Ok(()) => {
                    if !exam.next_question() {
                        exam.finish(now);
                        self.feedback = None;
                        self.save();
                    } else {
                        self.feedback = Some(Feedback::Note("answer taken".to_string()));
                    }
                }
                Err(refusal) => {
                    self.feedback = Some(Feedback::Unreadable(refusal.to_string()));
                    self.input = input;
                    if exam.is_time_up(now) {
                        exam.finish(now);
                        self.save();
                    }
                }
            }
            return;
        }
        if input.trim().is_empty() {
            if self.session.is_finished() {
                self.next();
            }
            return;
        }
        match self.session.submit(&input) {
            Outcome::Correct { feedback, .. } => {
                self.feedback = Some(Feedback::Right(feedback));
                self.save();
            }
            Outcome::Wrong { feedback, .. } => {
                self.feedback = Some(Feedback::Wrong(feedback));
                self.input = input;
                self.save();
            }
            // Close: the answer stays in the box to be corrected.
            Outcome::Close { feedback, counted } => {
                self.feedback = Some(Feedback::Note(feedback));
                self.input = input;
                if counted {
                    self.save();
                }
            }
            Outcome::Unreadable { message } => {
                self.feedback = Some(Feedback::Unreadable(message));
                self.input = input;
            }
            Outcome::Finished => self.next(),
        }
    }

    pub fn hint(&mut self) {
        if self.exam.is_some() {
            self.feedback = Some(Feedback::Note("no hints in an exam round".to_string()));
            return;
        }
        if self.session.hint().is_none() {
            self.feedback = Some(Feedback::Note(
                "no more hints: Shift+Tab shows the worked solution".to_string(),
            ));
        }
    }

    pub fn reveal(&mut self) {
        if self.exam.is_none() {
            self.session.reveal();
            self.save();
        }
    }

    pub fn next(&mut self) {
        if self.exam.as_ref().is_some_and(|e| e.result().is_some()) {
            self.exam = None;
        }
        match &mut self.exam {
            None => {
                self.session.next_question();
            }
            // Skipping past the last question hands the round in for marking.
            Some(exam) => {
                if !exam.next_question() {
                    exam.finish(Instant::now());
                    self.save();
                }
            }
        }
        self.input.clear();
        self.feedback = None;
    }

    pub fn weakest(&mut self) {
        if self.exam.is_none() {
            let history = self.store.records();
            let topic = self.session.suggestion(&history);
            self.session.next_on(topic);
            self.input.clear();
            self.feedback = Some(Feedback::Note(format!(
                "a question on your weakest topic: {}",
                topic.label()
            )));
        }
    }

    pub fn start_exam(&mut self, now: Instant) {
        let seed = self.session.seed().wrapping_add(self.session.number());
        self.exam = Some(ExamRound::new(
            seed,
            EXAM_QUESTIONS,
            Some(Duration::from_secs(EXAM_MINUTES * 60)),
            now,
        ));
        self.input.clear();
        self.feedback = None;
    }
}
