//! A practice session: one question at a time, answers marked at once, hints on request,
//! a score, and a record per topic. A question in parts is answered part by part: each
//! part is marked on Enter by its scheme (later parts following through from the
//! answers given so far), with hints and a worked solution per part; its record and its
//! review grade count the marks its parts' first answers gained.

use super::families::set;
use super::marking::{PartMark, Verdict};
use super::question::{Misconception, Question, Topic};
use super::records::schedule::Grade;
use super::records::{Records, TopicRecord};
use super::rng::Rng;
use super::structured::{Item, StructuredQuestion};

/// The session's score.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Score {
    /// Questions attempted.
    pub attempted: u32,
    pub right_first_time: u32,
    /// Questions answered right in the end (not given up).
    pub solved: u32,
    pub hints_used: u32,
    /// Marks gained by the first answers to the parts of questions in parts.
    pub marks: u32,
    /// Marks those questions were worth.
    pub marks_out_of: u32,
}

impl Score {
    /// "3/5 right first time, 4 solved, 2 hints", and ", 9/12 marks" once a question in
    /// parts has been marked.
    pub fn summary(&self) -> String {
        let marks = if self.marks_out_of > 0 {
            format!(", {}/{} marks", self.marks, self.marks_out_of)
        } else {
            String::new()
        };
        format!(
            "{}/{} right first time, {} solved, {} hint{}{marks}",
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
    /// A part of a question in parts, marked by its scheme (on the answers given to the
    /// parts so far).
    Part { mark: PartMark },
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

/// Where one part of a question in parts stands.
#[derive(Debug, Clone, Default, PartialEq)]
struct PartProgress {
    /// The first answer given (what the record counts).
    first: Option<String>,
    /// The latest answer given (what later parts follow through from).
    latest: Option<String>,
    hints_shown: usize,
    revealed: bool,
}

/// Salt for questions picked by topic rather than taken from the seed's sequence.
const TOPIC_SALT: u64 = 0x7F4A_7C15_9E37_79B9;

/// A practice session. Reproducible: the same seed and the same actions give the same
/// questions (the plain sequence is the one `resonance practice --seed N --json` prints).
#[derive(Debug, Clone)]
pub struct PracticeSession {
    seed: u64,
    index: u64,
    item: Item,
    /// The question answered now: the single question, or the chosen part's.
    question: Question,
    progress: Progress,
    /// Each part's progress, for a question in parts.
    parts: Vec<PartProgress>,
    /// The chosen part.
    part: usize,
    /// The marks of every part on the latest answers, worked out when an answer is
    /// given (the screen reads them every frame).
    part_marks: Option<crate::practice::marking::StructuredMark>,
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
        let item = set::item_at(seed, 0);
        let question = first_question(&item);
        let mut s = PracticeSession {
            seed,
            index: 0,
            item,
            question,
            progress: Progress::default(),
            parts: Vec::new(),
            part: 0,
            part_marks: None,
            score: Score::default(),
            records: Records::default(),
            unsaved: Records::default(),
            grades: Vec::new(),
            misconceptions: Vec::new(),
        };
        s.serve();
        s
    }

    /// Sets the question answered now and each part's progress from the item.
    fn serve(&mut self) {
        self.progress = Progress::default();
        self.part = 0;
        self.question = first_question(&self.item);
        self.parts = match &self.item {
            Item::Single(_) => Vec::new(),
            Item::Structured(s) => vec![PartProgress::default(); s.parts.len()],
        };
        self.remark();
    }

    /// Marks every part again on the latest answers.
    fn remark(&mut self) {
        self.part_marks = self.item.as_structured().map(|s| {
            let answers: Vec<Option<&str>> =
                self.parts.iter().map(|p| p.latest.as_deref()).collect();
            s.mark(&answers)
        });
    }

    /// The item served: a single question or a question in parts.
    pub fn item(&self) -> &Item {
        &self.item
    }

    pub fn structured(&self) -> Option<&StructuredQuestion> {
        self.item.as_structured()
    }

    /// The chosen part of a question in parts (0 for a single question).
    pub fn part(&self) -> usize {
        self.part
    }

    /// Chooses part `i` (clamped to the parts there are).
    pub fn select_part(&mut self, i: usize) {
        if let Item::Structured(s) = &self.item
            && !s.parts.is_empty()
        {
            self.part = i.min(s.parts.len() - 1);
            self.question = s.parts[self.part].question.clone();
        }
    }

    /// The latest answer given to part `i`, if any.
    pub fn part_answer(&self, i: usize) -> Option<&str> {
        self.parts.get(i).and_then(|p| p.latest.as_deref())
    }

    /// The marks of every part on the answers given so far (None for a single question).
    pub fn part_marks(&self) -> Option<&crate::practice::marking::StructuredMark> {
        self.part_marks.as_ref()
    }

    /// Whether part `i`'s worked solution is open (revealed, or every mark gained).
    pub fn part_solution_open(&self, i: usize) -> bool {
        let Some(p) = self.parts.get(i) else {
            return false;
        };
        p.revealed
            || self
                .part_marks()
                .and_then(|m| m.parts.get(i).map(|pm| pm.awarded == pm.marks))
                .unwrap_or(false)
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

    /// Whether the current question is done with (answered right or revealed; a question
    /// in parts: every part answered or its solution shown).
    pub fn is_finished(&self) -> bool {
        if self.item.as_structured().is_some() {
            return !self.parts.is_empty()
                && self.parts.iter().all(|p| p.latest.is_some() || p.revealed);
        }
        self.progress.solved || self.progress.revealed
    }

    pub fn submit(&mut self, input: &str) -> Outcome {
        if self.item.as_structured().is_some() {
            return self.submit_part(input);
        }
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
        if self.item.as_structured().is_some() {
            let i = self.part;
            let p = self.parts.get(i)?;
            if p.revealed || p.hints_shown >= self.question.hints.len() {
                return None;
            }
            self.parts[i].hints_shown += 1;
            self.count(|r| r.hints_used += 1);
            self.score.hints_used += 1;
            let n = self.parts[i].hints_shown;
            return self.question.hints.get(n - 1).map(String::as_str);
        }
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

    /// The hints shown so far, in order (of the chosen part, in a question in parts).
    pub fn hints_shown(&self) -> &[String] {
        let shown = match self.parts.get(self.part) {
            Some(p) => p.hints_shown,
            None => self.progress.hints_shown,
        };
        let n = shown.min(self.question.hints.len());
        &self.question.hints[..n]
    }

    pub fn hints_left(&self) -> usize {
        let shown = match self.parts.get(self.part) {
            Some(p) if p.revealed => return 0,
            Some(p) => p.hints_shown,
            None => self.progress.hints_shown,
        };
        self.question.hints.len().saturating_sub(shown)
    }

    /// Gives up and returns the worked solution. A question given up before any answer
    /// counts as attempted and not right first time.
    pub fn reveal(&mut self) -> &str {
        if self.item.as_structured().is_some() {
            if let Some(p) = self.parts.get_mut(self.part) {
                p.revealed = true;
            }
            self.settle_parts(false);
            return &self.question.solution;
        }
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

    /// The worked solution, once the question is answered right or revealed (the chosen
    /// part's, once it has every mark or is revealed).
    pub fn solution(&self) -> Option<&str> {
        if self.item.as_structured().is_some() {
            return self
                .part_solution_open(self.part)
                .then_some(self.question.solution.as_str());
        }
        self.is_finished()
            .then_some(self.question.solution.as_str())
    }

    /// Whether the current question is as it was served: no answer, hint or reveal.
    pub fn is_untouched(&self) -> bool {
        self.progress == Progress::default()
            && self.parts.iter().all(|p| *p == PartProgress::default())
    }

    /// Grades a question left after wrong answers as wrong (moving on, or quitting); a
    /// question in parts with any part answered or revealed is counted as it stands.
    pub fn settle(&mut self) {
        if self.item.as_structured().is_some() {
            self.settle_parts(true);
            return;
        }
        if self.progress.tries > 0 && !self.is_finished() {
            self.grade(Grade::Wrong);
        }
    }

    /// Marks a part of a question in parts: the answer is kept as the part's latest (and
    /// its first, the first time), and the part is marked by its scheme on every part's
    /// latest answer.
    fn submit_part(&mut self, input: &str) -> Outcome {
        let Some(s) = self.item.as_structured() else {
            return Outcome::Finished;
        };
        let i = self.part;
        if let Err(e) = s.read_part(i, input) {
            return Outcome::Unreadable { message: e.message };
        }
        let Some(p) = self.parts.get_mut(i) else {
            return Outcome::Finished;
        };
        let text = input.trim().to_string();
        if p.first.is_none() {
            p.first = Some(text.clone());
        }
        p.latest = Some(text);
        self.remark();
        let mark = self.part_marks().and_then(|m| m.parts.get(i).cloned());
        self.settle_parts(false);
        match mark {
            Some(mark) => Outcome::Part { mark },
            None => Outcome::Finished,
        }
    }

    /// Counts a question in parts once: when every part is answered or revealed, or (with
    /// `leaving`) when the student moves on with any part answered or revealed. The
    /// record gains the marks of the parts' first answers, the review a grade by their
    /// share.
    fn settle_parts(&mut self, leaving: bool) {
        if self.progress.graded {
            return;
        }
        let Some(s) = self.item.as_structured() else {
            return;
        };
        let started = self.parts.iter().any(|p| p.first.is_some() || p.revealed);
        let done = self.parts.iter().all(|p| p.first.is_some() || p.revealed);
        if !(done || (leaving && started)) {
            return;
        }
        // A part revealed before it was answered gets nothing.
        let answers: Vec<Option<&str>> = self.parts.iter().map(|p| p.first.as_deref()).collect();
        let mark = s.mark(&answers);
        let helped = self.parts.iter().any(|p| p.hints_shown > 0 || p.revealed);
        let (gained, out_of) = (mark.awarded, mark.marks);
        let full = gained == out_of && !helped;
        let mut met = Vec::new();
        for p in &mark.parts {
            if let Some(m) = p.misconception
                && !met.contains(&m)
            {
                met.push(m);
            }
        }
        self.count(|r| {
            r.attempts += 1;
            r.marks += gained;
            r.marks_out_of += out_of;
            if full {
                r.right_first_time += 1;
            }
        });
        self.score.attempted += 1;
        self.score.marks += gained;
        self.score.marks_out_of += out_of;
        if full {
            self.score.right_first_time += 1;
        }
        if gained == out_of {
            self.score.solved += 1;
        }
        self.misconceptions.extend(met);
        self.grade(Grade::of_marks(gained, out_of, helped));
    }

    fn grade(&mut self, grade: Grade) {
        if !self.progress.graded {
            self.progress.graded = true;
            self.grades.push((self.item.topic(), grade));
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

    /// Moves to the next item of the seed's set.
    pub fn next_question(&mut self) -> &Question {
        self.settle();
        self.index += 1;
        self.item = set::item_at(self.seed, self.index);
        self.serve();
        &self.question
    }

    /// Puts `question` in place of the current one, as a fresh question (a question set by
    /// hand: a lesson's own setup, or a test's).
    pub fn set_question(&mut self, question: Question) {
        self.set_item(Item::Single(question));
    }

    /// Puts `item` in place of the current one, as fresh.
    pub fn set_item(&mut self, item: Item) {
        self.item = item;
        self.serve();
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
        self.item = set::item_on(topic, &mut rng);
        self.serve();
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
        let topic = self.item.topic();
        change(self.records.entry(topic));
        change(self.unsaved.entry(topic));
    }
}

/// The question answered first: the single question, or the first part's.
fn first_question(item: &Item) -> Question {
    match item {
        Item::Single(q) => q.clone(),
        Item::Structured(s) => match s.parts.first() {
            Some(p) => p.question.clone(),
            // Every template has parts; a question on the same wing in any case.
            None => super::families::build(Topic::NaturalFrequency, &s.params),
        },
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
