//! The tutor's checkpoint: the student commits to a prediction, then the tutor makes the
//! change and shows what happened beside what was predicted. The change glides: the
//! parameters move from before to after in [`GLIDE_STEPS`] frames, so the roots travel and
//! the peak slides; any key finishes it at once.

use super::state::{Action, App, Mode};
use crate::lessons::checkpoint::{Ask, Idea, Outcome, key, one_line};
use crate::model::{Analysis, Curves, Params};
use crate::practice::progress::{CheckpointAnswer, ProgressStore};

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

/// One frame of a gliding change (the wake-up clock's action).
pub fn glide(app: &mut App) {
    let Some(mut g) = app.checkpoints.glide else {
        return;
    };
    g.step += 1;
    let f = f64::from(g.step) / f64::from(GLIDE_STEPS);
    app.set_params(between(&g.from, &g.to, f));
    app.checkpoints.glide = (g.step < GLIDE_STEPS).then_some(g);
}

/// Puts a gliding change where it is going, at once.
fn land(app: &mut App) {
    if let Some(g) = app.checkpoints.glide.take() {
        app.set_params(g.to);
    }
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

impl App {
    /// Opens the lesson's checkpoint, if it has one.
    pub fn open_checkpoint(&mut self) {
        let cp = self.current_lesson().and_then(|l| l.checkpoint.as_ref());
        if let Some(why) = cp.and_then(|c| c.not_for(&self.analysis, &self.curves)) {
            self.status = Some(why);
        } else if cp.is_some() {
            self.checkpoints.run = Some(Run {
                lesson: self.lesson,
                input: String::new(),
                error: None,
                answered: None,
            });
            self.mode = Mode::Checkpoint;
        } else {
            self.status = Some("this lesson has no checkpoint".to_string());
        }
    }
}

pub fn update(app: &mut App, action: Action) {
    land(app);
    let Some(run) = app.checkpoints.run.clone() else {
        app.mode = Mode::Normal;
        return;
    };
    let Some(cp) = app
        .lessons
        .get(run.lesson)
        .and_then(|l| l.checkpoint.clone())
    else {
        close(app);
        return;
    };
    if let Some(done) = &run.answered {
        match action {
            Action::Type('r') | Action::Reset if !done.undone && done.after != done.before => {
                let before = done.before;
                app.set_params(before);
                if let Some(Run {
                    answered: Some(d), ..
                }) = app.checkpoints.run.as_mut()
                {
                    d.undone = true;
                }
            }
            Action::Cancel | Action::Submit | Action::Type('q') => close(app),
            _ => {}
        }
        return;
    }
    let choices = matches!(cp.ask, Ask::Choices(_));
    match action {
        Action::Cancel => close(app),
        Action::Type(c) if choices => answer(app, &cp, &c.to_string()),
        Action::Type(c) => {
            if let Some(r) = app.checkpoints.run.as_mut() {
                if r.input.chars().count() < MAX_INPUT {
                    r.input.push(c);
                    r.error = None;
                } else {
                    r.error = Some(format!("a number has at most {MAX_INPUT} characters"));
                }
            }
        }
        Action::Backspace => {
            if let Some(r) = app.checkpoints.run.as_mut() {
                r.input.pop();
                r.error = None;
            }
        }
        Action::Submit if !choices => answer(app, &cp, &run.input),
        _ => {}
    }
}

fn close(app: &mut App) {
    app.checkpoints.run = None;
    app.mode = Mode::Normal;
}

fn watched(cp: &crate::lessons::checkpoint::Checkpoint, a: &Analysis, c: &Curves) -> Vec<String> {
    cp.watch.iter().map(|(_, f)| f.value(a, c)).collect()
}

/// Marks `input`; a mark makes the change, records a first answer, and shows the result.
fn answer(app: &mut App, cp: &crate::lessons::checkpoint::Checkpoint, input: &str) {
    let outcome = match cp.mark(input, &app.analysis) {
        Ok(o) => o,
        Err(e) => {
            if let Some(r) = app.checkpoints.run.as_mut() {
                r.error = Some(e);
            }
            return;
        }
    };
    let right_answer = cp.right_answer(&app.analysis, &app.curves);
    let before = app.params;
    let shown_before = watched(cp, &app.analysis, &app.curves);
    let (after, change_error) = match cp.changed(&app.analysis) {
        Ok(p) => (p, None),
        Err(e) => (before, Some(e)),
    };
    let a2 = Analysis::new(&after);
    let c2 = Curves::new(&a2);
    let shown_after = watched(cp, &a2, &c2);
    let explain = one_line(&cp.explain.render(&a2, &c2));
    let change = cp.change.as_ref().map(|t| one_line(&t.render(&a2, &c2)));
    if after != before {
        app.checkpoints.glide = Some(Glide {
            from: before,
            to: after,
            step: 0,
        });
    }
    let watched = cp
        .watch
        .iter()
        .zip(shown_before.into_iter().zip(shown_after))
        .map(|((name, _), (b, a))| (name.clone(), b, a))
        .collect();
    let first = app
        .current_lesson()
        .map(key)
        .is_some_and(|k| record(app, &k, &outcome));
    if let Some(r) = app.checkpoints.run.as_mut() {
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

/// Records a first answer in the progress file, and brings the topic behind a revealed
/// misconception back for review. Returns whether this was the first answer.
fn record(app: &mut App, lesson: &str, outcome: &Outcome) -> bool {
    let now = chrono::Utc::now();
    let entry = CheckpointAnswer {
        at: now,
        right: outcome.right,
        misconception: outcome.idea.map(|i| i.id().to_string()),
    };
    let store = match app.practice.as_mut() {
        Some(p) => &mut p.store,
        None => app
            .checkpoints
            .store
            .get_or_insert_with(|| ProgressStore::open_default(false).0),
    };
    let first = store.record_checkpoint(lesson, entry);
    if first {
        review_behind(store, outcome.idea, now);
        let _ = store.save();
    }
    first
}

/// A misconception met in a checkpoint makes its topic due for review now (graded as a
/// wrong attempt, so the schedule brings it back sooner afterwards too).
pub fn review_behind(
    store: &mut ProgressStore,
    idea: Option<Idea>,
    now: chrono::DateTime<chrono::Utc>,
) {
    if let Some(idea) = idea {
        store.bring_back(idea.topic(), now);
    }
}
