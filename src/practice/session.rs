//! A practice session: one question at a time, answers marked at once, hints on request,
//! a score, and a record per topic.

use super::families::generate;
use super::marking::Verdict;
use super::question::{Misconception, Question, Topic};
use super::records::schedule::Grade;
use super::records::{Records, TopicRecord};
use super::rng::Rng;

/// The session's score.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Score {
    /// Questions attempted.
    pub attempted: u32,
    pub right_first_time: u32,
    /// Questions answered right in the end (not given up).
    pub solved: u32,
    pub hints_used: u32,
}

impl Score {
    /// "3/5 right first time, 4 solved, 2 hints"
    pub fn summary(&self) -> String {
        format!(
            "{}/{} right first time, {} solved, {} hint{}",
            self.right_first_time,
            self.attempted,
            self.solved,
            self.hints_used,
            if self.hints_used == 1 { "" } else { "s" }
        )
    }
}

/// What happened to one submitted answer.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// Right; the worked solution is now available.
    Correct { feedback: String, first_try: bool },
    /// Wrong; the student may try again, take a hint, or reveal the solution.
    Wrong { feedback: String, tries: u32 },
    /// Close (a rounding slip, within 2%): the student may try again. The first close
    /// answer to a question is not counted; a later one counts as a wrong try.
    Close { feedback: String, counted: bool },
    /// The input could not be read as an answer of this question's form; not counted.
    Unreadable { message: String },
    /// The question is already answered or revealed; move on with `next_question`.
    Finished,
}

#[derive(Debug, Clone, Default, PartialEq)]
struct Progress {
    tries: u32,
    /// Whether a close answer has been forgiven already.
    close_forgiven: bool,
    hints_shown: usize,
    solved: bool,
    revealed: bool,
    /// Whether this question's grade has gone to the scheduler.
    graded: bool,
    /// The misconceptions its wrong answers showed (each counted once per question).
    met: Vec<Misconception>,
}

/// Salt for questions picked by topic rather than taken from the seed's sequence.
const TOPIC_SALT: u64 = 0x7F4A_7C15_9E37_79B9;

/// A practice session. Reproducible: the same seed and the same actions give the same
/// questions (the plain sequence is the one `resonance practice --seed N --json` prints).
#[derive(Debug, Clone)]
pub struct PracticeSession {
    seed: u64,
    index: u64,
    question: Question,
    progress: Progress,
    score: Score,
    records: Records,
    unsaved: Records,
    /// Attempts graded for the scheduler and not yet handed over.
    grades: Vec<(Topic, Grade)>,
    /// Misconceptions the marking met and not yet handed over.
    misconceptions: Vec<Misconception>,
}

impl PracticeSession {
    pub fn new(seed: u64) -> PracticeSession {
        PracticeSession {
            seed,
            index: 0,
            question: generate::question_at(seed, 0),
            progress: Progress::default(),
            score: Score::default(),
            records: Records::default(),
            unsaved: Records::default(),
            grades: Vec::new(),
            misconceptions: Vec::new(),
        }
    }

    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Which question this is, from 1.
    pub fn number(&self) -> u64 {
        self.index + 1
    }

    pub fn current(&self) -> &Question {
        &self.question
    }

    /// Counted answers to the current question so far.
    pub fn tries(&self) -> u32 {
        self.progress.tries
    }

    /// Whether the current question is done with (answered right or revealed).
    pub fn is_finished(&self) -> bool {
        self.progress.solved || self.progress.revealed
    }

    pub fn submit(&mut self, input: &str) -> Outcome {
        if self.is_finished() {
            return Outcome::Finished;
        }
        let mark = match self.question.check(input) {
            Ok(mark) => mark,
            Err(e) => return Outcome::Unreadable { message: e.message },
        };
        if mark.verdict == Verdict::Close && !self.progress.close_forgiven {
            // A first close answer is a rounding slip, not a wrong try: nothing is counted.
            self.progress.close_forgiven = true;
            return Outcome::Close {
                feedback: mark.feedback,
                counted: false,
            };
        }
        let first = self.progress.tries == 0;
        // Right after a hint is right, not right first time.
        let unaided = first && self.progress.hints_shown == 0;
        self.progress.tries += 1;
        if first {
            self.count(|r| r.attempts += 1);
            self.score.attempted += 1;
            if mark.correct && unaided {
                self.count(|r| r.right_first_time += 1);
                self.score.right_first_time += 1;
            }
        }
        if !mark.correct
            && let Some(m) = mark.misconception
            && !self.progress.met.contains(&m)
        {
            self.progress.met.push(m);
            self.misconceptions.push(m);
        }
        if mark.correct {
            self.progress.solved = true;
            self.score.solved += 1;
            self.grade(if unaided {
                Grade::RightFirstTime
            } else {
                Grade::RightAfterHelp
            });
            Outcome::Correct {
                feedback: mark.feedback,
                first_try: first,
            }
        } else if mark.verdict == Verdict::Close {
            Outcome::Close {
                feedback: mark.feedback,
                counted: true,
            }
        } else {
            Outcome::Wrong {
                feedback: mark.feedback,
                tries: self.progress.tries,
            }
        }
    }

    /// Shows the next hint and counts it, or `None` when there are no more (or the question
    /// is finished).
    pub fn hint(&mut self) -> Option<&str> {
        if self.is_finished() || self.progress.hints_shown >= self.question.hints.len() {
            return None;
        }
        self.progress.hints_shown += 1;
        self.count(|r| r.hints_used += 1);
        self.score.hints_used += 1;
        self.question
            .hints
            .get(self.progress.hints_shown - 1)
            .map(String::as_str)
    }

    /// The hints shown so far, in order.
    pub fn hints_shown(&self) -> &[String] {
        let n = self.progress.hints_shown.min(self.question.hints.len());
        &self.question.hints[..n]
    }

    pub fn hints_left(&self) -> usize {
        self.question
            .hints
            .len()
            .saturating_sub(self.progress.hints_shown)
    }

    /// Gives up and returns the worked solution. A question given up before any answer
    /// counts as attempted and not right first time.
    pub fn reveal(&mut self) -> &str {
        if !self.is_finished() {
            if self.progress.tries == 0 {
                self.count(|r| r.attempts += 1);
                self.score.attempted += 1;
            }
            self.progress.revealed = true;
            self.grade(Grade::Wrong);
        }
        &self.question.solution
    }

    /// The worked solution, once the question is answered right or revealed.
    pub fn solution(&self) -> Option<&str> {
        self.is_finished()
            .then_some(self.question.solution.as_str())
    }

    /// Whether the current question is as it was served: no answer, hint or reveal.
    pub fn is_untouched(&self) -> bool {
        self.progress == Progress::default()
    }

    /// Grades a question left after wrong answers as wrong (moving on, or quitting).
    pub fn settle(&mut self) {
        if self.progress.tries > 0 && !self.is_finished() {
            self.grade(Grade::Wrong);
        }
    }

    fn grade(&mut self, grade: Grade) {
        if !self.progress.graded {
            self.progress.graded = true;
            self.grades.push((self.question.topic, grade));
        }
    }

    /// The attempts graded since the last call, to hand to the scheduler.
    pub fn take_grades(&mut self) -> Vec<(Topic, Grade)> {
        std::mem::take(&mut self.grades)
    }

    /// The misconceptions the marking met since the last call (each once per question),
    /// to hand to the progress store.
    pub fn take_misconceptions(&mut self) -> Vec<Misconception> {
        std::mem::take(&mut self.misconceptions)
    }

    /// Moves to the next question of the seed's sequence.
    pub fn next_question(&mut self) -> &Question {
        self.settle();
        self.index += 1;
        self.question = generate::question_at(self.seed, self.index);
        self.progress = Progress::default();
        &self.question
    }

    /// Puts `question` in place of the current one, as a fresh question (a question set by
    /// hand: a lesson's own setup, or a test's).
    pub fn set_question(&mut self, question: Question) {
        self.question = question;
        self.progress = Progress::default();
    }

    /// Moves on to a question on `topic` (for "practise your weakest topic", or review):
    /// in place of the current question where it was never touched, so that the first
    /// question of a review is question 1.
    pub fn next_on(&mut self, topic: Topic) -> &Question {
        self.settle();
        if !self.is_untouched() {
            self.index += 1;
        }
        let mut rng = Rng::for_item(self.seed ^ TOPIC_SALT, self.index);
        self.question = generate::question_on(topic, &mut rng);
        self.progress = Progress::default();
        &self.question
    }

    pub fn score(&self) -> Score {
        self.score
    }

    /// This session's record per topic.
    pub fn records(&self) -> &Records {
        &self.records
    }

    /// The weakest topic counting `history` (e.g. the saved progress) and this session.
    pub fn suggestion(&self, history: &Records) -> Topic {
        let mut all = history.clone();
        all.add(&self.records);
        all.weakest()
    }

    /// What the session has added since the last call, to hand to the progress store.
    pub fn take_unsaved(&mut self) -> Records {
        std::mem::take(&mut self.unsaved)
    }

    fn count(&mut self, change: impl Fn(&mut TopicRecord)) {
        let topic = self.question.topic;
        change(self.records.entry(topic));
        change(self.unsaved.entry(topic));
    }
}

/// A seed for a session started without `--seed`: six digits, short enough to read out
/// to a class.
pub fn fresh_seed() -> u64 {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_nanos() as u64)
        .unwrap_or(0);
    Rng::new(nanos ^ u64::from(std::process::id())).next_u64() % 1_000_000
}
