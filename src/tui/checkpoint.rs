//! The tutor's checkpoint: the student commits to a prediction, then the tutor makes the
//! change and shows what happened beside what was predicted. The change glides: the
//! parameters move from before to after in [`GLIDE_STEPS`] frames, so the roots travel and
//! the peak slides; any key finishes it at once.

use super::front::{Do, Front};
use crate::lessons::Lesson;
use crate::lessons::checkpoint::{Ask, Checkpoint, Idea, Outcome, key, one_line};
use crate::model::{Analysis, Curves, Params};
use crate::practice::records::progress::{CheckpointAnswer, ProgressStore, REPEATED};

/// Frames a change takes to glide from before to after, and the time between them.
pub const GLIDE_STEPS: u32 = 16;
pub const GLIDE_FRAME: std::time::Duration = std::time::Duration::from_millis(50);

/// A change on its way: frame `step` of [`GLIDE_STEPS`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Glide {
    pub from: Params,
    pub to: Params,
    pub step: u32,
}

/// The longest number a checkpoint takes, in characters.
pub const MAX_INPUT: usize = 48;

/// The checkpoint on screen, and the store its first answers go to.
#[derive(Debug, Clone, Default)]
pub struct Checkpoints {
    pub run: Option<Run>,
    /// Where answers are recorded when the Practice screen (whose store is used first)
    /// has not been opened; opened from the progress file at the first answer.
    pub store: Option<ProgressStore>,
    /// The change gliding into place, if it is.
    pub glide: Option<Glide>,
}

impl Checkpoints {
    /// When the next frame of a gliding change is due.
    pub fn next_frame(&self) -> Option<std::time::Instant> {
        self.glide.map(|_| std::time::Instant::now() + GLIDE_FRAME)
    }
}

/// The parameters `f` of the way from `from` to `to` (each value moved in a straight
/// line, so every one stays within its rules); `to` itself at the end.
fn between(from: &Params, to: &Params, f: f64) -> Params {
    if f >= 1.0 {
        return *to;
    }
    let mut p = *from;
    for param in crate::model::Param::ALL {
        let (a, b) = (from.get(param), to.get(param));
        if a != b
            && let Ok(q) = p.with(param, a + (b - a) * f)
        {
            p = q;
        }
    }
    p
}

#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    pub lesson: usize,
    /// A number being typed.
    pub input: String,
    pub error: Option<String>,
    pub answered: Option<Answered>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Answered {
    pub outcome: Outcome,
    /// The right answer, in words.
    pub right_answer: String,
    pub before: Params,
    pub after: Params,
    /// Each watched placeholder: name, value before, value after.
    pub watched: Vec<(String, String, String)>,
    /// The change could not be made (a value the rules refuse for this wing).
    pub change_error: Option<String>,
    /// The explanation, and what the student is to change, with the values just after
    /// the change (kept when `r` undoes it).
    pub explain: String,
    pub change: Option<String>,
    /// Whether this was the checkpoint's first answer (the one recorded).
    pub first: bool,
    pub undone: bool,
}

/// A key, as the checkpoint box reads it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Key {
    Type(char),
    Backspace,
    Submit,
    Cancel,
}

/// What the tutor must do after a key.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Effect {
    Nothing,
    Close,
    /// Put these parameters on screen (an undo).
    Params(Params),
}

impl Checkpoints {
    /// Opens lesson `index`'s checkpoint, or says why it cannot be asked here (and, in
    /// the words of the front end in use, how to get a wing it can be asked of).
    pub fn open(
        &mut self,
        index: usize,
        lesson: &Lesson,
        (a, c): (&Analysis, &Curves),
        front: Front,
    ) -> Result<(), String> {
        let cp = lesson
            .checkpoint
            .as_ref()
            .ok_or_else(|| "this lesson has no checkpoint".to_string())?;
        if let Some(why) = cp.not_for(a, c) {
            return Err(format!("{why}; {}", front.how(Do::AirplaneW)));
        }
        self.run = Some(Run {
            lesson: index,
            input: String::new(),
            error: None,
            answered: None,
        });
        Ok(())
    }

    /// One frame of a gliding change: the parameters to show now.
    pub fn glide_step(&mut self) -> Option<Params> {
        let mut g = self.glide?;
        g.step += 1;
        let f = f64::from(g.step) / f64::from(GLIDE_STEPS);
        self.glide = (g.step < GLIDE_STEPS).then_some(g);
        Some(between(&g.from, &g.to, f))
    }

    /// Where a gliding change is going, ending the glide at once.
    pub fn land(&mut self) -> Option<Params> {
        self.glide.take().map(|g| g.to)
    }

    /// A key while the box is open, on `lesson` with the wing `a`. Answers are recorded
    /// in `practice` (the Practice screen's store) when it is open, else in this one's.
    pub fn key(
        &mut self,
        key: Key,
        lesson: &Lesson,
        a: &Analysis,
        c: &Curves,
        practice: Option<&mut ProgressStore>,
    ) -> Effect {
        let (Some(run), Some(cp)) = (self.run.as_mut(), lesson.checkpoint.as_ref()) else {
            self.run = None;
            return Effect::Close;
        };
        if let Some(done) = run.answered.as_mut() {
            return match key {
                Key::Type('r') if !done.undone && done.after != done.before => {
                    done.undone = true;
                    self.glide = None;
                    Effect::Params(done.before)
                }
                Key::Cancel | Key::Submit | Key::Type('q') => {
                    self.run = None;
                    Effect::Close
                }
                _ => Effect::Nothing,
            };
        }
        let choices = matches!(cp.ask, Ask::Choices(_));
        match key {
            Key::Cancel => {
                self.run = None;
                return Effect::Close;
            }
            Key::Type(ch) if choices => {
                let input = ch.to_string();
                self.answer(cp, lesson, &input, a, c, practice);
            }
            Key::Type(ch) => {
                if run.input.chars().count() < MAX_INPUT {
                    run.input.push(ch);
                    run.error = None;
                } else {
                    run.error = Some(format!("a number has at most {MAX_INPUT} characters"));
                }
            }
            Key::Backspace => {
                run.input.pop();
                run.error = None;
            }
            Key::Submit if !choices => {
                let input = run.input.clone();
                self.answer(cp, lesson, &input, a, c, practice);
            }
            Key::Submit => {}
        }
        Effect::Nothing
    }

    /// Marks `input`; a mark starts the change gliding, records a first answer, and
    /// shows the result.
    fn answer(
        &mut self,
        cp: &Checkpoint,
        lesson: &Lesson,
        input: &str,
        a: &Analysis,
        c: &Curves,
        practice: Option<&mut ProgressStore>,
    ) {
        let outcome = match crate::practice::marking::checkpoint::mark(cp, input, a) {
            Ok(o) => o,
            Err(e) => {
                if let Some(r) = self.run.as_mut() {
                    r.error = Some(e);
                }
                return;
            }
        };
        let right_answer = cp.right_answer(a, c);
        let before = a.params;
        let (after, change_error) = match cp.changed(a) {
            Ok(p) => (p, None),
            Err(e) => (before, Some(e)),
        };
        let a2 = Analysis::new(&after);
        // With the student's Euler step, as the lesson text has it.
        let c2 = Curves::new(&a2)
            .with_euler_step(c.euler_step)
            .with_euler_check(c.euler_check);
        let watched = cp
            .watch
            .iter()
            .map(|(name, f)| (name.clone(), f.value(a, c), f.value(&a2, &c2)))
            .collect();
        let explain = one_line(&cp.explain.render(&a2, &c2));
        let change = cp.change.as_ref().map(|t| one_line(&t.render(&a2, &c2)));
        self.glide = (after != before).then_some(Glide {
            from: before,
            to: after,
            step: 0,
        });
        let store = match practice {
            Some(s) => s,
            None => self
                .store
                .get_or_insert_with(|| ProgressStore::open_default(false).0),
        };
        let first = record(store, &key(lesson), &outcome);
        if let Some(r) = self.run.as_mut() {
            r.error = None;
            r.answered = Some(Answered {
                outcome,
                right_answer,
                before,
                after,
                watched,
                change_error,
                explain,
                change,
                first,
                undone: false,
            });
        }
    }
}

/// Records a first answer in the progress file, and brings the topic behind a revealed
/// misconception back for review when it has been met repeatedly. Returns whether this
/// was the first answer.
fn record(store: &mut ProgressStore, lesson: &str, outcome: &Outcome) -> bool {
    let now = chrono::Utc::now();
    let entry = CheckpointAnswer {
        at: now,
        right: outcome.right,
        misconception: outcome.idea.map(|i| i.id().to_string()),
    };
    let first = store.record_checkpoint(lesson, entry);
    if first {
        review_behind(store, outcome.idea, now);
        let _ = store.save();
    }
    first
}

/// A misconception met in a checkpoint, and met before (in another checkpoint or in
/// Practice's marks: [`REPEATED`] times in all), makes its topic due for review now
/// (graded as a wrong attempt, so the schedule brings it back sooner afterwards too).
/// Call it after the answer is recorded.
pub fn review_behind(
    store: &mut ProgressStore,
    idea: Option<Idea>,
    now: chrono::DateTime<chrono::Utc>,
) {
    let Some(idea) = idea else { return };
    if store.times_met(idea.id()) < REPEATED {
        return;
    }
    if let Some(topic) = crate::practice::marking::checkpoint::topic(idea) {
        store.bring_back(topic, now);
    }
}
