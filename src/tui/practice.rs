//! The Practice screen's state: a session of generated questions, review of the topics
//! that are due, an optional timed exam round with its mark sheet, and the progress store
//! every answer is saved to.

use super::edit::{EditKey, LineEdit};
use super::front::{Do, Front};
use crate::practice::exam::{self, Ended, ExamKind, ExamRound};
use crate::practice::question::Misconception;
use crate::practice::records::progress::{ExamEntry, ProgressStore, REPEATED};
use crate::practice::records::schedule;
use crate::practice::session::{Outcome, PracticeSession};
use crate::practice::structured::StructuredQuestion;
use chrono::{DateTime, Utc};
use std::time::{Duration, Instant};

/// Questions in an exam round, and its time limit, unless chosen otherwise.
pub const EXAM_QUESTIONS: usize = exam::DEFAULT_QUESTIONS;
pub const EXAM_MINUTES: u64 = exam::DEFAULT_MINUTES;

/// What the student last saw happen.
#[derive(Debug, Clone, PartialEq)]
pub enum Feedback {
    Right(String),
    Wrong(String),
    /// Not an answer of the expected form; not counted.
    Unreadable(String),
    Note(String),
}

/// Where the Practice screen reads the time: the system's clocks, or a clock a test sets
/// and moves on by hand.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Clock {
    System,
    Fixed { at: Instant, wall: DateTime<Utc> },
}

impl Clock {
    /// A clock standing still at `wall` until [`Clock::advance`] moves it.
    pub fn fixed(wall: DateTime<Utc>) -> Clock {
        Clock::Fixed {
            at: Instant::now(),
            wall,
        }
    }

    pub fn now(&self) -> Instant {
        match self {
            Clock::System => Instant::now(),
            Clock::Fixed { at, .. } => *at,
        }
    }

    pub fn wall(&self) -> DateTime<Utc> {
        match self {
            Clock::System => Utc::now(),
            Clock::Fixed { wall, .. } => *wall,
        }
    }

    pub fn advance(&mut self, by: Duration) {
        if let Clock::Fixed { at, wall } = self {
            *at += by;
            *wall += chrono::Duration::from_std(by).unwrap_or_default();
        }
    }
}

/// What the Practice screen opens on (chosen by `resonance practice`'s flags).
pub use crate::practice::command::Start;

/// An exam round's length, time and kind of questions, as chosen before it starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ExamSetup {
    pub questions: usize,
    pub minutes: u64,
    /// Short questions, questions in parts, or a mix as on a paper.
    pub kind: ExamKind,
    /// Which of the three ↑↓ has chosen.
    pub row: SetupRow,
}

/// The rows of the exam setup.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SetupRow {
    #[default]
    Questions,
    Minutes,
    Kind,
}

impl SetupRow {
    /// The row below (with `down`) or above, stopping at the ends.
    fn step(self, down: bool) -> SetupRow {
        match (self, down) {
            (SetupRow::Questions, true) => SetupRow::Minutes,
            (SetupRow::Minutes, true) | (SetupRow::Kind, _) if down => SetupRow::Kind,
            (SetupRow::Kind, false) => SetupRow::Minutes,
            _ => SetupRow::Questions,
        }
    }
}

impl Default for ExamSetup {
    fn default() -> Self {
        ExamSetup {
            questions: EXAM_QUESTIONS,
            minutes: EXAM_MINUTES,
            kind: ExamKind::Mixed,
            row: SetupRow::Questions,
        }
    }
}

/// The marked round on screen: which question is chosen, and whether its worked solution
/// is open.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Sheet {
    pub selected: usize,
    pub open: bool,
}

/// Where the question box's scrolling part stands: at a line, or at the newest part
/// (the newest hint, the solution, the verdict), wherever the layout puts it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scroll {
    /// The first line shown.
    Line(u16),
    /// The newest part in view: its first line, as far as the box can scroll.
    Newest,
}

/// What the question box can scroll, as the layout of the screen has it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Room {
    /// Lines a page moves.
    pub page: u16,
    /// The last first line (0: everything fits).
    pub max: u16,
    /// The first line of the newest part ([`Scroll::Newest`]).
    pub newest: u16,
}

#[derive(Debug, Clone)]
pub struct Practice {
    pub session: PracticeSession,
    pub store: ProgressStore,
    /// The answer line: an editor, as the value box is.
    pub input: LineEdit,
    /// The answer boxes of a question in parts on screen, one a part, each an editor as
    /// the answer line is; the chosen part's has the keys. Empty for a single question.
    pub boxes: Vec<LineEdit>,
    /// Each part's last word from the marking (in practice: its codes and feedback; in a
    /// round only an unreadable answer is remarked on).
    pub part_feedback: Vec<Option<Feedback>>,
    pub feedback: Option<Feedback>,
    /// Problems with the progress file (a corrupt file moved aside, a failed save …).
    pub warnings: Vec<String>,
    pub exam: Option<ExamRound>,
    pub clock: Clock,
    /// The exam round being set up (Ctrl-X), before it starts.
    pub setup: Option<ExamSetup>,
    /// The length and time of the last round, offered for the next.
    pub last_setup: ExamSetup,
    /// Asking "abandon the round? y/n".
    pub abandon: bool,
    pub sheet: Sheet,
    /// Where the question box's scrolling part stands.
    pub scroll: Scroll,
    /// Below the width where the record sits beside the question, whether it is shown
    /// instead of the question.
    pub show_record: bool,
    /// Serving the topics that are due, one after another.
    pub review: bool,
    /// Exam rounds started, so that each gets its own questions.
    pub rounds: u64,
    /// The last marked round's score this session, for the title bar.
    pub last_exam: Option<String>,
    /// The front end in use, whose keys or commands the notes name.
    pub front: Front,
}

impl Practice {
    pub fn new(seed: u64, store: ProgressStore, warnings: Vec<String>) -> Practice {
        Practice {
            session: PracticeSession::new(seed),
            store,
            input: LineEdit::new(),
            boxes: Vec::new(),
            part_feedback: Vec::new(),
            feedback: None,
            warnings,
            exam: None,
            clock: Clock::System,
            setup: None,
            last_setup: ExamSetup::default(),
            abandon: false,
            sheet: Sheet::default(),
            scroll: Scroll::Line(0),
            show_record: false,
            review: false,
            rounds: 0,
            last_exam: None,
            front: Front::Screen,
        }
    }

    /// Opens on `start`.
    pub fn begin(&mut self, start: Start) {
        match start {
            Start::Practice => self.reset_boxes(),
            Start::Exam { questions, minutes } => {
                self.start_exam_with(questions, minutes, ExamKind::Mixed)
            }
            Start::Review => self.start_review(),
        }
    }

    /// The question in parts on screen (in practice or in a running round), if it is one.
    pub fn structured_on_screen(&self) -> Option<&StructuredQuestion> {
        if self.setup.is_some() {
            return None;
        }
        match &self.exam {
            Some(e) if e.is_running() => e.current_item().as_structured(),
            Some(_) => None,
            None => self.session.structured(),
        }
    }

    /// The chosen part of the question in parts on screen.
    pub fn focus(&self) -> usize {
        match &self.exam {
            Some(e) if e.is_running() => e.part(),
            _ => self.session.part(),
        }
    }

    /// One answer box a part for the question in parts now on screen (each holding what
    /// was typed in it, or the answer given), or none for a single question; in a round a
    /// single question's answer line holds what was typed in it and not handed in.
    pub fn reset_boxes(&mut self) {
        let n = self.structured_on_screen().map_or(0, |s| s.parts.len());
        let given: Vec<Option<String>> = (0..n)
            .map(|i| match &self.exam {
                Some(e) if e.is_running() => e.box_text(e.position(), i).map(str::to_string),
                _ => self.session.part_answer(i).map(str::to_string),
            })
            .collect();
        self.boxes = given
            .iter()
            .map(|g| LineEdit::with_text(g.as_deref().unwrap_or("")))
            .collect();
        self.part_feedback = vec![None; n];
        if n == 0
            && let Some(e) = self.exam.as_ref().filter(|e| e.is_running())
        {
            // A single question's line is emptied when its answer is handed in: only
            // text typed since comes back.
            let typed = match e.part_answer(e.position(), 0) {
                Some(given) if e.box_text(e.position(), 0) == Some(given) => "",
                _ => e.box_text(e.position(), 0).unwrap_or(""),
            };
            self.input = LineEdit::with_text(typed);
        }
    }

    /// In a round, what the line being edited holds is kept by the round, so that it is
    /// there when the student comes back and is marked as it stands when the round ends.
    fn keep_typed(&mut self) {
        let i = self.focus();
        let text = self.line().text();
        if let Some(e) = self.exam.as_mut().filter(|e| e.is_running()) {
            e.keep_typed(i, &text);
        }
    }

    /// In practice, leaving a question in parts: each box whose text was typed and not
    /// marked is marked as it stands (as Enter would), so that nothing typed is lost
    /// from the question's marks. Text that cannot be read is named in a note. Returns
    /// the note to show after moving on, if any.
    fn mark_typed_parts(&mut self) -> Option<String> {
        if self.exam.is_some() || self.session.structured().is_none() {
            return None;
        }
        let chosen = self.session.part();
        let mut marked = Vec::new();
        let mut unread = Vec::new();
        let typed: Vec<(usize, String)> = self
            .boxes
            .iter()
            .enumerate()
            .map(|(i, b)| (i, b.text().trim().to_string()))
            .filter(|(i, t)| !t.is_empty() && self.session.part_answer(*i) != Some(t.as_str()))
            .collect();
        for (i, text) in typed {
            let label = self
                .session
                .structured()
                .and_then(|s| s.parts.get(i))
                .map_or('?', |p| p.label);
            self.session.select_part(i);
            match self.session.submit(&text) {
                Outcome::Part { mark } => marked.push(format!(
                    "({label}) {} {}/{}",
                    mark.codes_line(),
                    mark.awarded,
                    mark.marks
                )),
                _ => unread.push(format!("({label})")),
            }
        }
        self.session.select_part(chosen);
        let mut said = Vec::new();
        if !marked.is_empty() {
            said.push(format!(
                "what was typed and not checked was marked as it stood: {}",
                marked.join(", ")
            ));
        }
        if !unread.is_empty() {
            said.push(format!(
                "{} could not be read, so not marked",
                unread.join(" and ")
            ));
        }
        (!said.is_empty()).then(|| said.join("; "))
    }

    /// The line the keys edit: the chosen part's box, or the answer line.
    pub fn line(&self) -> &LineEdit {
        self.boxes.get(self.focus()).unwrap_or(&self.input)
    }

    /// The line the keys edit, to edit.
    fn line_mut(&mut self) -> &mut LineEdit {
        let i = self.focus();
        match self.boxes.get_mut(i) {
            Some(b) => b,
            None => &mut self.input,
        }
    }

    /// The text being typed, taken out of its line (for a round marked as it stands).
    fn pending(&mut self) -> String {
        self.line_mut().take()
    }

    /// Tab or ↓ (`down`), Shift+Tab or ↑: the next or previous part, round the parts.
    pub fn move_part(&mut self, down: bool) {
        let Some(n) = self.structured_on_screen().map(|s| s.parts.len()) else {
            return;
        };
        if n == 0 {
            return;
        }
        let i = self.focus();
        let to = if down { (i + 1) % n } else { (i + n - 1) % n };
        match &mut self.exam {
            Some(e) if e.is_running() => e.select_part(to),
            _ => self.session.select_part(to),
        }
        self.feedback = None;
        self.scroll = Scroll::Newest;
    }

    /// Whether an exam round is under way (started, not yet marked).
    pub fn in_round(&self) -> bool {
        self.exam.as_ref().is_some_and(ExamRound::is_running)
    }

    /// Whether a marked round's sheet is on screen.
    pub fn on_sheet(&self) -> bool {
        self.exam.as_ref().is_some_and(|e| !e.is_running())
    }

    fn note(&mut self, text: &str) {
        self.feedback = Some(Feedback::Note(text.to_string()));
    }

    /// Saves what this session added to the records and the schedule; a failure becomes a
    /// warning.
    fn save(&mut self) {
        let at = self.clock.wall();
        // Each review before its attempt is counted: a record with no schedule yet is one
        // from before scheduling, and is replayed as such.
        for (topic, grade) in self.session.take_grades() {
            self.store.review(topic, grade, at);
        }
        let unsaved = self.session.take_unsaved();
        self.store.add(&unsaved);
        let mut met = self.session.take_misconceptions();
        if let Some(exam) = &mut self.exam {
            for (topic, grade) in exam.take_grades() {
                self.store.review(topic, grade, at);
            }
            let marked = exam.take_unsaved();
            self.store.add(&marked);
            met.extend(exam.take_misconceptions());
        }
        // After the reviews, so that a topic made due now stays due.
        self.met(&met, at);
        match self.store.save() {
            Ok(w) => self.warnings.extend(w),
            Err(e) => self
                .warnings
                .push(format!("{e}; your records stay in memory")),
        }
    }

    /// Counts misconceptions the marking met; the topic behind one met repeatedly (here or
    /// in checkpoints) is due for review at once.
    fn met(&mut self, met: &[Misconception], at: chrono::DateTime<chrono::Utc>) {
        for m in met {
            if self.store.record_misconception(m.id()) >= REPEATED {
                self.store.due_now(m.topic(), at);
            }
        }
    }

    /// Grades a question left half done and marks a round still running (as abandoned),
    /// before the tutor quits, so that neither is lost.
    pub fn settle(&mut self) {
        self.mark_typed_parts();
        self.session.settle();
        if self.in_round() {
            let input = self.pending();
            self.end_round(Some(&input), Ended::Abandoned);
        } else {
            self.save();
        }
    }

    /// Time moved on: at 0:00 the round ends by itself, with the answer being typed
    /// marked as it stands.
    pub fn tick(&mut self) {
        let now = self.clock.now();
        if self.in_round() && self.exam.as_ref().is_some_and(|e| e.is_time_up(now)) {
            let input = self.pending();
            self.end_round(Some(&input), Ended::TimeUp);
        }
    }

    /// When the screen next needs drawing with no key pressed: the moment the exam clock
    /// shows one second less (or at once when time is up). None outside a round.
    pub fn wake_at(&self) -> Option<Instant> {
        let exam = self.exam.as_ref().filter(|e| e.is_running())?;
        let now = self.clock.now();
        let left = exam.remaining(now)?;
        let into_second = left - Duration::from_secs(left.as_secs());
        Some(if left.is_zero() {
            now
        } else if into_second.is_zero() {
            now + Duration::from_secs(1)
        } else {
            now + into_second
        })
    }

    fn end_round(&mut self, pending: Option<&str>, how: Ended) {
        let now = self.clock.now();
        let at = self.clock.wall();
        let Some(exam) = &mut self.exam else { return };
        let result = exam.end(now, pending, how).clone();
        self.input.clear();
        self.boxes.clear();
        self.part_feedback.clear();
        self.abandon = false;
        self.sheet = Sheet::default();
        self.scroll = Scroll::Line(0);
        self.feedback = None;
        self.last_exam = Some(result.summary());
        self.store.add_exam(ExamEntry {
            at,
            right: u32::try_from(result.right).unwrap_or(u32::MAX),
            total: u32::try_from(result.total).unwrap_or(u32::MAX),
            seconds: result.elapsed.as_secs(),
            ended: result.ended.id().to_string(),
            marks: result.awarded,
            out_of: result.out_of,
        });
        self.save();
    }

    pub fn submit(&mut self) {
        let now = self.clock.now();
        if let Some(setup) = self.setup.take() {
            self.start_exam_with(setup.questions, setup.minutes, setup.kind);
            return;
        }
        if self.abandon {
            return;
        }
        if self.on_sheet() {
            self.back_to_practice();
            return;
        }
        if self.structured_on_screen().is_some() {
            self.submit_part(now);
            return;
        }
        // The text stays in the line, its cursor where it was, until an answer is taken.
        let input = self.input.text();
        if let Some(exam) = &mut self.exam {
            match exam.answer(&input, now) {
                Ok(()) => {
                    self.input.clear();
                    // On to the next question without an answer, after this one first.
                    let n = exam.len();
                    let from = exam.position();
                    let next = (1..n)
                        .map(|k| (from + k) % n)
                        .find(|&i| exam.answer_at(i).is_none());
                    match next {
                        Some(i) => {
                            exam.go_to(i);
                            self.reset_boxes();
                            self.scroll = Scroll::Line(0);
                            self.note("answer taken");
                        }
                        None => self.end_round(None, Ended::Finished),
                    }
                }
                Err(refusal) => {
                    self.feedback = Some(Feedback::Unreadable(refusal.to_string()));
                    self.tick();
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
                self.input.clear();
                self.feedback = Some(Feedback::Right(feedback));
                self.save();
                self.scroll = Scroll::Newest;
            }
            // Wrong: the answer stays in the line, to be edited in place.
            Outcome::Wrong { feedback, .. } => {
                self.feedback = Some(Feedback::Wrong(feedback));
                self.save();
            }
            // Close: the answer stays in the box to be corrected.
            Outcome::Close { feedback, counted } => {
                self.feedback = Some(Feedback::Note(feedback));
                if counted {
                    self.save();
                }
            }
            Outcome::Unreadable { message } => {
                self.feedback = Some(Feedback::Unreadable(message));
            }
            Outcome::Finished => {
                self.input.clear();
                self.next()
            }
            // A single question is never marked part by part.
            Outcome::Part { .. } => {}
        }
    }

    /// Enter in a part's box: in a round the answer is taken (and the next empty box
    /// chosen); in practice the part is marked by its scheme, its codes and feedback shown
    /// under it, and the next part without an answer chosen.
    fn submit_part(&mut self, now: Instant) {
        let i = self.focus();
        let text = self.boxes.get(i).map(LineEdit::text).unwrap_or_default();
        if let Some(exam) = &mut self.exam {
            match exam.answer(&text, now) {
                Ok(()) => {
                    let at = exam.position();
                    if !exam.advance() {
                        self.end_round(None, Ended::Finished);
                        return;
                    }
                    if exam.position() != at {
                        self.reset_boxes();
                    }
                    self.scroll = Scroll::Newest;
                    self.note("answer taken");
                }
                Err(refusal) => {
                    self.feedback = Some(Feedback::Unreadable(refusal.to_string()));
                    self.tick();
                }
            }
            return;
        }
        if text.trim().is_empty() {
            if self.session.is_finished() {
                self.next();
            } else {
                self.note("nothing typed in this part: Tab moves to another");
            }
            return;
        }
        match self.session.submit(&text) {
            Outcome::Part { mark } => {
                let said = if mark.awarded == mark.marks {
                    Feedback::Right(mark.feedback.clone())
                } else {
                    Feedback::Wrong(mark.feedback.clone())
                };
                if let Some(slot) = self.part_feedback.get_mut(i) {
                    *slot = Some(said.clone());
                }
                // A later part's marks follow through from this one: those answered are
                // marked again, as they now stand.
                if let Some(marks) = self.session.part_marks() {
                    for (j, pm) in marks.parts.iter().enumerate().skip(i + 1) {
                        if pm.given.is_some()
                            && let Some(slot) = self.part_feedback.get_mut(j)
                        {
                            *slot = Some(if pm.awarded == pm.marks {
                                Feedback::Right(pm.feedback.clone())
                            } else {
                                Feedback::Wrong(pm.feedback.clone())
                            });
                        }
                    }
                }
                // The screen shows it under the part; the line mode says it once.
                self.feedback = Some(said);
                self.save();
                let n = self.boxes.len();
                if let Some(next) = (1..n)
                    .map(|k| (i + k) % n)
                    .find(|&j| self.session.part_answer(j).is_none())
                {
                    self.session.select_part(next);
                }
                self.scroll = Scroll::Newest;
            }
            Outcome::Unreadable { message } => {
                if let Some(slot) = self.part_feedback.get_mut(i) {
                    *slot = Some(Feedback::Unreadable(message.clone()));
                }
                self.feedback = Some(Feedback::Unreadable(message));
            }
            _ => {}
        }
    }

    pub fn hint(&mut self) {
        if self.on_sheet() {
            self.toggle_sheet_solution();
            return;
        }
        if self.exam.is_some() {
            self.note("no hints in an exam round: it is marked without help");
            return;
        }
        if self.session.hint().is_none() {
            let how = self.front.how(Do::Solution);
            self.note(&format!("no more hints: {how}"));
        } else {
            // The newest hint in view.
            self.scroll = Scroll::Newest;
        }
    }

    pub fn reveal(&mut self) {
        if self.on_sheet() {
            self.toggle_sheet_solution();
            return;
        }
        if self.exam.is_some() {
            self.note("no worked solutions until the round is marked");
            return;
        }
        self.session.reveal();
        self.save();
        self.scroll = Scroll::Newest;
    }

    fn toggle_sheet_solution(&mut self) {
        self.sheet.open = !self.sheet.open;
        self.scroll = Scroll::Line(0);
    }

    /// From the mark sheet to practice: the question left for the round if it was never
    /// touched, otherwise a fresh one.
    fn back_to_practice(&mut self) {
        self.exam = None;
        self.sheet = Sheet::default();
        self.input.clear();
        self.feedback = None;
        self.scroll = Scroll::Line(0);
        if !self.session.is_untouched() {
            self.session.next_question();
            self.save();
        }
        self.reset_boxes();
    }

    /// Ctrl-N: the next question (in a round: the next one, and past the last, hand it in).
    pub fn next(&mut self) {
        if self.on_sheet() {
            self.back_to_practice();
            return;
        }
        self.scroll = Scroll::Line(0);
        self.input.clear();
        self.feedback = None;
        if let Some(exam) = &mut self.exam {
            if !exam.next_question() {
                self.end_round(None, Ended::Finished);
            } else {
                self.reset_boxes();
            }
            return;
        }
        if self.review {
            self.serve_due();
        } else {
            let typed = self.mark_typed_parts();
            self.session.next_question();
            self.save();
            if let Some(t) = typed {
                self.note(&format!("On the last question, {t}."));
            }
        }
        self.reset_boxes();
    }

    /// Ctrl-P in a round: back to the previous question.
    pub fn previous(&mut self) {
        if let Some(exam) = self.exam.as_mut().filter(|e| e.is_running()) {
            exam.previous_question();
            self.scroll = Scroll::Line(0);
            self.input.clear();
            self.feedback = None;
            self.reset_boxes();
        }
    }

    pub fn weakest(&mut self) {
        if self.exam.is_some() {
            self.note(&format!(
                "the round comes first: {}",
                self.front.how(Do::Weakest)
            ));
            return;
        }
        let typed = self.mark_typed_parts();
        let (topic, start) = self.suggestion();
        self.review = false;
        self.session.next_on(topic);
        self.save();
        self.input.clear();
        self.reset_boxes();
        self.scroll = Scroll::Line(0);
        let text = if start {
            format!("a first question on {}", topic.label())
        } else {
            format!("a question on your weakest topic: {}", topic.label())
        };
        self.note(&with_typed(text, typed));
    }

    /// The topic to suggest and whether it is a start (nothing tried yet) rather than
    /// the weakest topic.
    pub fn suggestion(&self) -> (crate::practice::Topic, bool) {
        let standings = self.store.standings(self.clock.wall());
        let weakest = standings
            .iter()
            .filter(|s| s.tried)
            .min_by_key(|s| (s.mastery, s.due));
        match weakest {
            Some(s) => (s.topic, false),
            None => (crate::practice::Topic::ALL[0], true),
        }
    }

    /// Ctrl-R: serve the topics that are due, weakest first.
    pub fn start_review(&mut self) {
        if self.exam.is_some() {
            self.note(&format!(
                "the round comes first: {}",
                self.front.how(Do::Review)
            ));
            return;
        }
        self.review = true;
        self.serve_due();
    }

    fn serve_due(&mut self) {
        let now = self.clock.wall();
        let standings = self.store.standings(now);
        let order = schedule::review_order(&standings, now, Some(self.session.item().topic()));
        self.scroll = Scroll::Line(0);
        self.input.clear();
        match order.first() {
            Some(&topic) => {
                let typed = self.mark_typed_parts();
                self.session.next_on(topic);
                self.save();
                self.reset_boxes();
                let more = order.len() - 1;
                self.note(&with_typed(
                    format!("review: {} ({} more due after this)", topic.label(), more),
                    typed,
                ));
            }
            None => {
                self.review = false;
                let text = match schedule::next_due(&standings, now) {
                    Some((t, at)) => format!(
                        "nothing is due for review; next: {} {}",
                        t.label(),
                        schedule::when(at, now)
                    ),
                    None => "nothing is due for review".to_string(),
                };
                self.note(&text);
            }
        }
    }

    /// Ctrl-X: choose a round's length and time (refused while a round runs).
    pub fn open_exam_setup(&mut self) {
        if self.in_round() {
            self.note(&format!(
                "a round is running and cannot be restarted: finish it, or {} (it is then marked)",
                self.front.how(Do::Abandon)
            ));
            return;
        }
        self.setup = Some(ExamSetup {
            row: SetupRow::Questions,
            ..self.last_setup
        });
    }

    /// Starts a round of `questions` questions of `kind` and `minutes` minutes at once.
    pub fn start_exam_with(&mut self, questions: usize, minutes: u64, kind: ExamKind) {
        if self.in_round() {
            return;
        }
        let questions = questions.clamp(1, exam::MAX_QUESTIONS);
        let minutes = minutes.clamp(1, exam::MAX_MINUTES);
        self.last_setup = ExamSetup {
            questions,
            minutes,
            kind,
            row: SetupRow::Questions,
        };
        self.rounds += 1;
        let seed = self
            .session
            .seed()
            .wrapping_add(self.session.number())
            .wrapping_add(self.rounds.wrapping_mul(0x9E37_79B9_7F4A_7C15));
        self.mark_typed_parts();
        self.session.settle();
        self.save();
        self.review = false;
        self.setup = None;
        self.exam = Some(ExamRound::of_kind(
            seed,
            questions,
            kind,
            Some(Duration::from_secs(minutes * 60)),
            self.clock.now(),
        ));
        self.input.clear();
        self.feedback = None;
        self.scroll = Scroll::Line(0);
        self.reset_boxes();
    }

    /// The default round, as Ctrl-X then Enter starts it.
    pub fn start_exam(&mut self) {
        self.start_exam_with(EXAM_QUESTIONS, EXAM_MINUTES, ExamKind::Mixed);
    }

    /// ←→ in the exam setup: change the chosen value (by 5 with `coarse`), or the kind
    /// of questions.
    pub fn step_setup(&mut self, up: bool, coarse: bool) {
        if let Some(s) = &mut self.setup {
            let by = if coarse { 5 } else { 1 };
            match s.row {
                SetupRow::Minutes => {
                    s.minutes = if up {
                        s.minutes.saturating_add(by)
                    } else {
                        s.minutes.saturating_sub(by)
                    }
                    .clamp(1, exam::MAX_MINUTES);
                }
                SetupRow::Questions => {
                    s.questions = if up {
                        s.questions.saturating_add(by as usize)
                    } else {
                        s.questions.saturating_sub(by as usize)
                    }
                    .clamp(1, exam::MAX_QUESTIONS);
                }
                SetupRow::Kind => s.kind = s.kind.step(up),
            }
        }
    }

    /// Esc: closes what is open (setup, prompt, a worked solution, the record); in a
    /// round it asks whether to abandon it. True when nothing was open and the screen
    /// should go back to the lessons.
    pub fn cancel(&mut self) -> bool {
        if self.setup.take().is_some() {
            return false;
        }
        if self.abandon {
            self.abandon = false;
            return false;
        }
        if self.in_round() {
            self.abandon = true;
            return false;
        }
        if self.on_sheet() && self.sheet.open {
            self.sheet.open = false;
            self.scroll = Scroll::Line(0);
            return false;
        }
        if self.show_record {
            self.show_record = false;
            self.scroll = Scroll::Line(0);
            return false;
        }
        true
    }

    /// A letter typed: the answer to the abandon prompt when it is asked, else answer text.
    /// Returns false when the character was not taken.
    pub fn typed(&mut self, c: char, max: usize) -> bool {
        if self.abandon {
            match c {
                'y' | 'Y' => {
                    let input = self.pending();
                    self.end_round(Some(&input), Ended::Abandoned);
                }
                'n' | 'N' => self.abandon = false,
                _ => {}
            }
            return true;
        }
        if self.setup.is_some() || self.on_sheet() {
            return true;
        }
        let taken = self.line_mut().apply(EditKey::Insert(c), max).is_ok();
        self.keep_typed();
        taken
    }

    /// An edit of the answer line (← → Home End, Backspace Delete, Ctrl-U Ctrl-K Ctrl-W);
    /// nothing while the exam setup, the abandon prompt or the mark sheet has the keys.
    pub fn edit(&mut self, key: EditKey) {
        if self.abandon || self.setup.is_some() || self.on_sheet() {
            return;
        }
        // Only a character can fill the line, and `typed` takes those.
        let _ = self.line_mut().apply(key, usize::MAX);
        self.keep_typed();
    }

    /// ↑↓ (by one) and PgUp PgDn (by `page`): on the mark sheet they choose a question,
    /// in the exam setup ↑↓ choose between its two values; elsewhere they scroll.
    pub fn scroll_by(&mut self, down: bool, page: u16, room: Room) {
        if let Some(s) = &mut self.setup {
            s.row = s.row.step(down);
            return;
        }
        if self.on_sheet() && !self.sheet.open {
            let n = self.exam.as_ref().map_or(1, ExamRound::len);
            let step = if page > 1 { 3 } else { 1 };
            self.sheet.selected = if down {
                (self.sheet.selected + step).min(n.saturating_sub(1))
            } else {
                self.sheet.selected.saturating_sub(step)
            };
            return;
        }
        let from = match self.scroll {
            Scroll::Line(line) => line,
            Scroll::Newest => room.newest,
        }
        .min(room.max);
        self.scroll = Scroll::Line(if down {
            from.saturating_add(page).min(room.max)
        } else {
            from.saturating_sub(page)
        });
    }
}

/// A note on moving on, with what was marked of the question left, if anything was.
fn with_typed(text: String, typed: Option<String>) -> String {
    match typed {
        Some(t) => format!("{text}; on the last question, {t}"),
        None => text,
    }
}
