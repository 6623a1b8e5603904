//! The tutor's state, the actions that change it, and `update`: the only place state changes.

use super::edit::{EditKey, LineEdit};
use crate::lessons::{Figure, Lesson};
use crate::model::{Analysis, Curves, Param, Params, SETUPS};

/// How the screen is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Look {
    /// ASCII only: no braille, no box drawing.
    pub ascii: bool,
    /// Colours off (NO_COLOR): meaning is carried by bold, reverse and words.
    pub no_color: bool,
}

/// What has the keyboard.
#[derive(Debug, Clone, PartialEq)]
pub enum Mode {
    Normal,
    /// Typing an exact value for the selected parameter.
    Edit {
        line: LineEdit,
        error: Option<String>,
    },
    Help,
    Contents {
        cursor: usize,
    },
    Setups {
        cursor: usize,
    },
    /// Showing the command line that reproduces this setup.
    Command,
    /// The Practice screen: typing answers to generated questions.
    Practice,
    /// The lesson's checkpoint: a prediction, then what happened (`c`).
    Checkpoint,
}

/// Everything a key can ask for. Keys become actions in `input`; nothing else sees keys.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Action {
    Quit,
    SelectPrev,
    SelectNext,
    /// Choose this parameter (the line mode names it; the keys move through them).
    Select(Param),
    /// Change the selected parameter by one step: `up` or down, fine or `coarse`.
    Step {
        up: bool,
        coarse: bool,
    },
    StartEdit,
    Type(char),
    Backspace,
    Submit,
    Cancel,
    Reset,
    OpenSetups,
    NextLesson,
    PrevLesson,
    GoLesson(usize),
    OpenContents,
    CursorUp,
    CursorDown,
    TogglePlay,
    Faster,
    Slower,
    ShowCommand,
    ToggleHelp,
    ScrollUp,
    ScrollDown,
    /// The mouse wheel: a few lines of the text (or of the Practice screen).
    WheelUp,
    WheelDown,
    /// Home and End: the top or end of the text, or of the line in the input box.
    Home,
    End,
    /// In the input box: the cursor a character left or right.
    CursorLeft,
    CursorRight,
    /// In an input line: Delete (or Ctrl-D) the character under the cursor.
    Delete,
    /// In an input line: Ctrl-U clears the line before the cursor, Ctrl-K the line from
    /// it on, Ctrl-W the word before it.
    KillLine,
    KillToEnd,
    KillWord,
    /// In an input line: Alt-D deletes the word after the cursor; Alt-B Alt-F (Ctrl-←
    /// Ctrl-→) move a word.
    KillWordForward,
    WordLeft,
    WordRight,
    /// Give the figure the whole right side, or the text its share back.
    ToggleFigureSize,
    NextFigure,
    /// Time passing while the animation plays, in seconds of wall time.
    Tick(f64),
    /// The terminal is now this many columns and rows.
    Resize(u16, u16),
    /// Open the Practice screen (from any lesson).
    OpenPractice,
    Hint,
    RevealSolution,
    /// Ctrl-T: a hint (of the chosen part, in a question in parts, where Tab moves
    /// between parts).
    ShowHint,
    /// Ctrl-S: the worked solution (of the chosen part).
    ShowSolution,
    NextQuestion,
    WeakestTopic,
    StartExam,
    /// Start an exam round of this many questions and minutes at once (the line mode's
    /// `exam 3 10`; the keys choose them in the round's setup first).
    ExamRound {
        questions: usize,
        minutes: u64,
    },
    /// Open the lesson behind the current question, with its parameters loaded.
    QuestionLesson,
    /// Go back to the lesson and setup saved last time.
    Resume,
    /// Scroll a page (the Practice screen's PgUp PgDn).
    PageUp,
    PageDown,
    /// Back to the previous question of an exam round.
    PrevQuestion,
    /// Serve the practice topics that are due for review.
    Review,
    /// Show or hide the record beside (or instead of) the question.
    ToggleRecord,
    /// Time passed with no key: the exam clock needs redrawing, or has reached 0:00.
    Clock,
    /// Open the lesson's checkpoint.
    OpenCheckpoint,
    /// Keep the figure's curves and the panel's values as a ghost to compare (`g`).
    KeepGhost,
    /// Let the ghost go (`G`).
    ClearGhost,
    /// Start a frequency sweep, or stop the one running (`w`).
    ToggleSweep,
    /// The next sweep rate (`W`).
    SweepRate,
    /// The next, smaller step of Euler's method (`e`), round to the largest again.
    EulerStep,
    /// The next time Euler's points are checked at (`E`): ½, 1, 2 and 4 times the
    /// tutor's own, round again.
    EulerCheck,
    /// Ctrl-Z with no job-control shell to continue the tutor: said, and nothing stops.
    CannotSuspend,
}

/// The animation: a time cursor sweeping X(t) and moving the mass in the drawing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Animation {
    pub playing: bool,
    /// Model time shown, s.
    pub t: f64,
    /// Model seconds per wall second.
    pub speed: f64,
}

pub const SPEEDS: [f64; 7] = [0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0];

/// The rates a sweep's ω can rise at, s⁻² (W steps through them).
pub const SWEEP_RATES: [f64; 6] = [0.02, 0.05, 0.1, 0.2, 0.5, 1.0];

/// Values kept with `g` to compare against, and what they imply.
#[derive(Debug, Clone)]
pub struct Ghost {
    pub params: Params,
    pub analysis: Analysis,
    pub curves: Curves,
}

/// A frequency sweep on screen (`w`): it runs until it reaches its end or `w` stops
/// it, and stays drawn until Esc, another sweep or a change to m, k, b or F0.
#[derive(Debug, Clone)]
pub struct SweepRun {
    pub sweep: crate::model::sweep::Sweep,
    pub running: bool,
}

/// The lesson text with live values filled in, kept until the parameters or lesson change.
pub use super::layout::LessonText;

#[derive(Debug, Clone)]
pub struct App {
    pub lessons: Vec<Lesson>,
    pub lesson: usize,
    /// The setup (an index into `SETUPS`) `r` resets to and the panel names; None for
    /// values of the student's own (a custom setup).
    pub setup: Option<usize>,
    /// The values `r` resets to (a setup's, or those given on the command line).
    pub base: Params,
    /// The values the step sizes come from: the base's, or a value typed since. Steps
    /// stay the same size however far the value moves.
    pub step_ref: Params,
    pub params: Params,
    pub analysis: Analysis,
    pub curves: Curves,
    pub text: LessonText,
    pub selected: Param,
    pub mode: Mode,
    /// First line of the lesson text shown.
    pub scroll: u16,
    /// The student is reading the lesson text: it was last scrolled (PgDn, End, ] …)
    /// since a parameter was chosen or stepped. With the "Try this" prompt in view, Enter
    /// then opens the checkpoint (see [`App::try_this_ready`]).
    pub reading: bool,
    /// The first line shown of each lesson left, so that coming back finds the place.
    pub scrolls: Vec<u16>,
    /// The figure has the whole right side (the text is hidden until toggled back).
    pub figure_large: bool,
    /// How the command y shows starts: the program's name as it was started.
    pub program: String,
    pub figure: usize,
    pub anim: Animation,
    pub look: Look,
    /// A one-line message under the panel (a refused step, a reset …).
    pub status: Option<String>,
    /// The lesson and values the status message was given for: it says something about
    /// them ("reset to the setup's values", "press R to go back there"), so it goes once
    /// either moves on (see [`update_in`]).
    pub status_for: Option<(usize, Params)>,
    /// The lesson number being typed in the contents (`t`, then digits), so that any
    /// lesson, the eleventh and on too, is a number and Enter away.
    pub typed_lesson: String,
    /// Terminal size in columns and rows, for scrolling limits.
    pub size: (u16, u16),
    /// The Practice screen's session, once opened.
    pub practice: Option<Box<super::practice::Practice>>,
    /// Where the student left off last time, offered with R.
    pub resume: Option<crate::practice::records::progress::Resume>,
    /// A teacher's lesson folder the tutor was started with (`--lessons DIR`), so that
    /// the command line y shows opens this very screen.
    pub lessons_dir: Option<std::path::PathBuf>,
    /// The lesson's checkpoint, while open, and where its answers are recorded.
    pub checkpoints: super::checkpoint::Checkpoints,
    /// The ghost kept with `g`, drawn under the figure until `G`.
    pub ghost: Option<Ghost>,
    /// The frequency sweep started with `w`, while it is shown.
    pub sweep: Option<SweepRun>,
    /// How fast the next sweep's ω rises, s⁻² (one of [`SWEEP_RATES`]).
    pub sweep_rate: f64,
    /// A message over the bottom rows of the screen in every mode until the next key: a
    /// failure to save, or a Ctrl-Z with no shell to return to.
    pub alert: Option<String>,
    /// The save problems alerted so far, each shown once.
    pub save_problems: Vec<String>,
    /// The front end in use, whose keys or commands the messages name.
    pub front: super::front::Front,
    pub quit: bool,
}

impl App {
    /// A tutor on lesson `lesson` (0-based, clamped) with `params` as its starting values.
    pub fn new(lessons: Vec<Lesson>, params: Params, lesson: usize, look: Look) -> App {
        let analysis = Analysis::new(&params);
        let curves = Curves::new(&analysis);
        let setup = SETUPS.iter().position(|s| s.params == params);
        let lesson = lesson.min(lessons.len().saturating_sub(1));
        let mut app = App {
            lessons,
            lesson,
            setup,
            base: params,
            step_ref: params,
            params,
            analysis,
            curves,
            text: LessonText {
                paragraphs: Vec::new(),
                try_this: None,
            },
            selected: Param::Mass,
            mode: Mode::Normal,
            scroll: 0,
            reading: false,
            scrolls: Vec::new(),
            figure_large: false,
            program: "resonance".to_string(),
            figure: 0,
            anim: Animation {
                playing: false,
                t: 0.0,
                speed: 1.0,
            },
            look,
            status: None,
            status_for: None,
            typed_lesson: String::new(),
            size: (80, 24),
            practice: None,
            resume: None,
            lessons_dir: None,
            checkpoints: Default::default(),
            ghost: None,
            sweep: None,
            sweep_rate: SWEEP_RATES[2],
            alert: None,
            save_problems: Vec::new(),
            front: super::front::Front::Screen,
            quit: false,
        };
        app.refresh_text();
        app
    }

    pub fn current_lesson(&self) -> Option<&Lesson> {
        self.lessons.get(self.lesson)
    }

    /// The figure on screen, if the lesson has any.
    pub fn current_figure(&self) -> Option<Figure> {
        let figures = &self.current_lesson()?.figures;
        if figures.is_empty() {
            None
        } else {
            figures.get(self.figure % figures.len()).copied()
        }
    }

    pub fn setup_name(&self) -> &'static str {
        match self.setup.and_then(|i| SETUPS.get(i)) {
            Some(s) if s.params == self.params => s.name,
            Some(_) => "custom (edited)",
            None => "custom",
        }
    }

    /// The `resonance …` command that opens this very screen.
    pub fn command_line(&self) -> String {
        let mut line = format!(
            "{} --lesson {} {}",
            self.program,
            self.lesson + 1,
            self.params.command_line()
        );
        if let Some(dir) = &self.lessons_dir {
            line.push_str(" --lessons ");
            // The folder's name is shown, never obeyed: a control character in it is
            // written as its escape (`^[`), as everywhere else.
            line.push_str(&crate::text::sanitize(&shell_quote(&dir.to_string_lossy())));
        }
        if self.look.ascii {
            line.push_str(" --ascii");
        }
        line
    }

    fn refresh_text(&mut self) {
        self.text = match self.lessons.get(self.lesson) {
            Some(lesson) => LessonText {
                paragraphs: lesson.paragraphs(&self.analysis, &self.curves),
                try_this: lesson.try_this(&self.analysis, &self.curves).map(|t| {
                    // Only where the checkpoint is asked of this wing (elsewhere the
                    // prompt says what wing it needs).
                    let asked = lesson
                        .checkpoint
                        .as_ref()
                        .is_some_and(|cp| cp.not_for(&self.analysis, &self.curves).is_none());
                    if asked {
                        format!("{t} (Press c to commit to a prediction.)")
                    } else {
                        t
                    }
                }),
            },
            None => LessonText {
                paragraphs: Vec::new(),
                try_this: None,
            },
        };
        // Text that shrank (a paragraph that no longer applies) leaves the scroll where
        // its new end is, so the place shown and PgUp agree with the lines on screen.
        self.scroll = self.scroll.min(max_scroll(self));
    }

    /// Recomputes everything derived, once, after the parameters changed. A sweep of
    /// another wing (m, k, b or F0 changed) is put away; ω changes nothing in a sweep.
    fn set_params(&mut self, params: Params) {
        if let Some(run) = &self.sweep {
            let was = run.sweep.params;
            let same = Params {
                omega: was.omega,
                x0: was.x0,
                v0: was.v0,
                ..params
            } == was;
            if !same {
                self.sweep = None;
            }
        }
        self.params = params;
        self.analysis = Analysis::new(&params);
        self.curves = Curves::new(&self.analysis)
            .with_euler_step(self.curves.euler_step)
            .with_euler_check(self.curves.euler_check);
        if self.anim.t > self.curves.t_end {
            self.anim.t = 0.0;
        }
        self.refresh_text();
    }

    /// Whether Enter opens the checkpoint: the student is reading the text (see
    /// [`App::reading`]), the lesson has a checkpoint, and a line of its "Try this" prompt
    /// is in view. The view then marks the prompt and the footer says so.
    pub fn try_this_ready(&self) -> bool {
        if !self.reading
            || self.mode != Mode::Normal
            || self.current_lesson().is_none_or(|l| l.checkpoint.is_none())
        {
            return false;
        }
        let has_figure = self.current_figure().is_some();
        super::layout::prompt_in_view(
            self.size,
            has_figure,
            has_figure && self.figure_large,
            &self.text,
            self.look.ascii,
            self.scroll,
        )
    }

    fn go_lesson(&mut self, index: usize) {
        if index < self.lessons.len() && index != self.lesson {
            self.reading = false;
            if self.scrolls.len() <= self.lesson.max(index) {
                self.scrolls.resize(self.lesson.max(index) + 1, 0);
            }
            self.scrolls[self.lesson] = self.scroll;
            self.lesson = index;
            self.scroll = self.scrolls[index];
            self.figure = 0;
            self.refresh_text();
        }
    }

    fn choose_setup(&mut self, index: usize) {
        if let Some(setup) = SETUPS.get(index) {
            self.setup = Some(index);
            self.base = setup.params;
            self.step_ref = setup.params;
            self.set_params(setup.params);
            self.status = Some(format!("setup: {}", setup.name));
        }
    }
}

/// The step sizes for a parameter, fixed by a reference value (the setup's, or one typed
/// since): one unit in the place below (fine) or at (coarse) the reference's leading
/// digit, so from m = 900 kg the steps are 10 kg and 100 kg whether the mass is at 900
/// or 1000, and from ω = 2.646 s⁻¹ they are 0.1 and 1 s⁻¹. A reference of 0 takes the
/// size the parameter has in the wing: the critical damping for b, ω0 for ω.
/// Returned as a power of ten's exponent so stepped values stay exact decimals.
pub fn step_exponent(param: Param, reference: f64, coarse: bool) -> i32 {
    let decade = if reference.is_finite() && reference != 0.0 {
        reference.abs().log10().floor() as i32
    } else {
        match param {
            Param::Stiffness | Param::Damping | Param::Force => 3,
            Param::Mass => 2,
            Param::Omega => 0,
            Param::X0 | Param::V0 => -1,
        }
    };
    if coarse { decade } else { decade - 1 }
}

/// The reference the steps of `param` come from in `app`.
fn step_reference(app: &App, param: Param) -> f64 {
    let r = app.step_ref.get(param);
    if r != 0.0 {
        return r;
    }
    let p = &app.params;
    match param {
        Param::Damping => 2.0 * (p.stiffness * p.mass).sqrt(),
        Param::Omega => app.analysis.omega0,
        _ => 0.0,
    }
}

/// The values a step of `param` never skips in `params`: where the damping is critical
/// (b² = 4km, for b, k and m alike), and for ω the natural frequency ω0 and the
/// resonant frequency ω_r. Each with what it is called.
pub fn landmarks(param: Param, params: &Params) -> Vec<(f64, &'static str)> {
    let (m, k, b) = (params.mass, params.stiffness, params.damping);
    let found = match param {
        Param::Damping => vec![(2.0 * (k * m).sqrt(), "critical damping")],
        Param::Stiffness => vec![(b * b / (4.0 * m), "critical damping")],
        Param::Mass if k > 0.0 => vec![(b * b / (4.0 * k), "critical damping")],
        Param::Omega => {
            let a = Analysis::new(params);
            let mut v = vec![(a.omega0, "ω = ω0")];
            if let Some(r) = a.resonance.omega_r() {
                v.push((r, "ω = ω_r, the peak"));
            }
            v
        }
        _ => Vec::new(),
    };
    found
        .into_iter()
        .filter(|(v, _)| v.is_finite() && *v > 0.0)
        .collect()
}

/// value ± 10^e, landed on the grid of multiples of 10^e (so 2.6458 + 0.1 gives 2.7, and
/// stepping up from 2.6 reaches 3 exactly).
fn stepped(value: f64, exponent: i32, up: bool) -> f64 {
    let scale = 10f64.powi(exponent.abs());
    let units = if exponent >= 0 {
        value / scale
    } else {
        value * scale
    };
    let on_grid = (units - units.round()).abs() < 1e-9;
    let next = match (up, on_grid) {
        (true, true) => units.round() + 1.0,
        (false, true) => units.round() - 1.0,
        (true, false) => units.ceil(),
        (false, false) => units.floor(),
    };
    if exponent >= 0 {
        next * scale
    } else {
        next / scale
    }
}

/// A digit typed in the contents after `typed`, among `count` lessons: the number typed
/// so far and the lesson (0-based) it names, when it names one. A digit that would make
/// too large a number starts a new one ("1" then "5" among 14 is lesson 5), and a lone 0
/// is lesson 10, as on the lesson screen.
pub fn typed_lesson(typed: &str, digit: char, count: usize) -> Option<(String, usize)> {
    if !digit.is_ascii_digit() {
        return None;
    }
    let names = |s: &str| {
        s.parse::<usize>()
            .ok()
            .filter(|&n| (1..=count).contains(&n))
    };
    let longer = format!("{typed}{digit}");
    if let Some(n) = names(&longer) {
        return Some((longer, n - 1));
    }
    if digit == '0' {
        return names("10").map(|n| ("10".to_string(), n - 1));
    }
    let alone = digit.to_string();
    names(&alone).map(|n| (alone, n - 1))
}

/// How far the lesson text can scroll at the current terminal size.
pub fn max_scroll(app: &App) -> u16 {
    let has_figure = app.current_figure().is_some();
    super::layout::max_scroll(
        app.size,
        has_figure,
        has_figure && app.figure_large,
        &app.text,
        app.look.ascii,
    )
}

/// How many rows of lesson text are in view at the current terminal size (a page).
pub fn text_page(app: &App) -> u16 {
    let has_figure = app.current_figure().is_some();
    super::layout::text_page(
        app.size,
        has_figure,
        has_figure && app.figure_large,
        &app.text,
        app.look.ascii,
    )
}

/// The one place state changes. `room` gives the Practice screen's page (rows) and
/// largest scroll at the terminal's size: the view lays that screen out, so it is handed
/// in (see [`super::update`]) rather than reached up to from here.
pub fn update_in(app: &mut App, action: Action, room: fn(&App) -> super::practice::Room) {
    if matches!(action, Action::Tick(_)) {
        return update_action(app, action, room);
    }
    // A key clears the alert (and still does what it does).
    if !matches!(action, Action::Clock | Action::Resize(..)) {
        app.alert = None;
    }
    let here = |app: &App| (app.lesson, app.params);
    if app.status.is_some() && app.status_for.is_none() {
        // A message given before the first key (the offer to resume).
        app.status_for = Some(here(app));
    }
    let before = app.status.clone();
    update_action(app, action, room);
    if app.status != before {
        app.status_for = app.status.as_ref().map(|_| here(app));
    } else if app.status_for.is_some_and(|was| was != here(app)) {
        // The lesson or the values moved on: what the message said is about the past.
        app.status = None;
        app.status_for = None;
    }
    app.notice_save_problems();
}

fn update_action(app: &mut App, action: Action, room: fn(&App) -> super::practice::Room) {
    if let Action::Tick(dt) = action {
        if app.anim.playing {
            let t = app.anim.t + dt * app.anim.speed;
            app.anim.t = if t > app.curves.t_end { 0.0 } else { t };
        }
        if let Some(run) = app.sweep.as_mut()
            && run.running
            && !run.sweep.advance(dt * app.anim.speed)
        {
            run.running = false;
            app.status = Some(format!(
                "{}; w sweeps again",
                crate::figures::sweep::status(&run.sweep, &app.analysis)
            ));
        }
        return;
    }
    if action == Action::Clock {
        if let Some(p) = app.practice.as_mut() {
            p.tick();
        }
        if let Some(p) = app.checkpoints.glide_step() {
            app.set_params(p);
        }
        return;
    }
    if action == Action::Quit {
        app.quit = true;
        return;
    }
    if action == Action::CannotSuspend {
        app.alert = Some("cannot suspend: no shell to return to".to_string());
        return;
    }
    if let Action::Resize(w, h) = action {
        app.size = (w, h);
        app.scroll = app.scroll.min(max_scroll(app));
        return;
    }
    match app.mode.clone() {
        Mode::Edit { line, .. } => update_edit(app, action, line),
        Mode::Help | Mode::Command => {
            if matches!(action, Action::Cancel | Action::Submit | Action::ToggleHelp) {
                app.mode = Mode::Normal;
            }
        }
        Mode::Contents { cursor } => {
            let n = app.lessons.len();
            match action {
                Action::CursorUp => {
                    app.typed_lesson.clear();
                    app.mode = Mode::Contents {
                        cursor: cursor.saturating_sub(1),
                    }
                }
                Action::CursorDown => {
                    app.typed_lesson.clear();
                    app.mode = Mode::Contents {
                        cursor: (cursor + 1).min(n.saturating_sub(1)),
                    }
                }
                Action::Type(c) => {
                    if let Some((typed, i)) = typed_lesson(&app.typed_lesson, c, n) {
                        app.typed_lesson = typed;
                        app.mode = Mode::Contents { cursor: i };
                    }
                }
                Action::Backspace => {
                    app.typed_lesson.pop();
                    if let Some(i) = app.typed_lesson.parse::<usize>().ok().filter(|&i| i >= 1) {
                        app.mode = Mode::Contents { cursor: i - 1 };
                    }
                }
                Action::Submit => {
                    app.typed_lesson.clear();
                    app.mode = Mode::Normal;
                    app.go_lesson(cursor);
                }
                Action::GoLesson(i) => {
                    app.typed_lesson.clear();
                    app.mode = Mode::Normal;
                    app.go_lesson(i);
                }
                Action::Cancel | Action::OpenContents => {
                    app.typed_lesson.clear();
                    app.mode = Mode::Normal
                }
                _ => {}
            }
        }
        Mode::Setups { cursor } => match action {
            Action::CursorUp => {
                app.mode = Mode::Setups {
                    cursor: cursor.saturating_sub(1),
                }
            }
            Action::CursorDown => {
                app.mode = Mode::Setups {
                    cursor: (cursor + 1).min(SETUPS.len() - 1),
                }
            }
            Action::Submit => {
                app.mode = Mode::Normal;
                app.choose_setup(cursor);
            }
            Action::GoLesson(i) if i < SETUPS.len() => {
                app.mode = Mode::Normal;
                app.choose_setup(i);
            }
            Action::Cancel | Action::OpenSetups => app.mode = Mode::Normal,
            _ => {}
        },
        Mode::Practice => update_practice(app, action, room),
        Mode::Checkpoint => update_checkpoint(app, action),
        Mode::Normal => update_normal(app, action),
    }
}

fn update_practice(app: &mut App, action: Action, room: fn(&App) -> super::practice::Room) {
    if let Some(p) = app.practice.as_mut() {
        // A key pressed after 0:00 finds the round already marked, its typed answer in.
        p.tick();
    }
    if action == Action::Cancel {
        if app.practice.as_mut().is_none_or(|p| p.cancel()) {
            app.mode = Mode::Normal;
        }
        return;
    }
    if action == Action::QuestionLesson {
        // An exam round is marked without help, and the lesson is help.
        if let Some(p) = app.practice.as_mut()
            && let Some(exam) = &p.exam
        {
            let note = if !exam.is_running() {
                p.front.how(super::front::Do::SheetThenLesson)
            } else {
                "no lessons during an exam round: it is marked without help"
            };
            p.feedback = Some(super::practice::Feedback::Note(note.to_string()));
            return;
        }
        let target = app.practice.as_ref().map(|p| {
            let q = p.session.current();
            (q.topic.lesson_id(), q.params)
        });
        if let Some((id, params)) = target {
            let index = app.lessons.iter().position(|l| l.id == id);
            app.mode = Mode::Normal;
            app.base = params;
            app.step_ref = params;
            app.set_params(params);
            let back = app.front.how(super::front::Do::BackToPractice);
            app.status = Some(match index {
                Some(i) => {
                    app.go_lesson(i);
                    format!("the question's wing is loaded; {back}")
                }
                // A teacher's folder without the lesson: say so rather than open another.
                None => format!(
                    "the question's wing is loaded, but these lessons have none with id \"{id}\"; {back}"
                ),
            });
        }
        return;
    }
    let room = room(app);
    let page = room.page;
    let Some(p) = app.practice.as_mut() else {
        app.mode = Mode::Normal;
        return;
    };
    match action {
        Action::Type(c) if !p.typed(c, MAX_ANSWER) => {
            p.feedback = Some(super::practice::Feedback::Note(format!(
                "an answer has at most {MAX_ANSWER} characters"
            )));
        }
        // ← → change a value in the exam setup, and move the cursor in the answer line.
        Action::CursorLeft | Action::CursorRight if p.setup.is_some() => {
            p.step_setup(action == Action::CursorRight, false)
        }
        Action::Step { up, .. } if p.setup.is_none() => {
            p.edit(if up { EditKey::Right } else { EditKey::Left });
        }
        Action::Type(_) => {}
        Action::Submit => p.submit(),
        // In a question in parts Tab and Shift+Tab, ↑ and ↓ move between its parts.
        Action::Hint | Action::ScrollDown | Action::SelectNext
            if p.structured_on_screen().is_some() && !p.abandon =>
        {
            p.move_part(true)
        }
        Action::RevealSolution | Action::ScrollUp | Action::SelectPrev
            if p.structured_on_screen().is_some() && !p.abandon =>
        {
            p.move_part(false)
        }
        Action::Hint | Action::ShowHint => p.hint(),
        Action::RevealSolution | Action::ShowSolution => p.reveal(),
        Action::NextQuestion => p.next(),
        Action::PrevQuestion => p.previous(),
        Action::WeakestTopic => p.weakest(),
        Action::StartExam => p.open_exam_setup(),
        Action::ExamRound { questions, minutes } => {
            p.start_exam_with(questions, minutes, crate::practice::exam::ExamKind::Mixed)
        }
        Action::Review => p.start_review(),
        Action::ToggleRecord => {
            // The record and the question each open at their top.
            p.show_record = !p.show_record;
            p.scroll = super::practice::Scroll::Line(0);
        }
        Action::ScrollUp | Action::SelectPrev => p.scroll_by(false, 1, room),
        Action::ScrollDown | Action::SelectNext => p.scroll_by(true, 1, room),
        Action::WheelUp => p.scroll_by(false, 3, room),
        Action::WheelDown => p.scroll_by(true, 3, room),
        Action::PageUp => p.scroll_by(false, page, room),
        Action::PageDown => p.scroll_by(true, page, room),
        Action::Step { up, coarse } => p.step_setup(up, coarse),
        action => {
            if let Some(key) = edit_key(action) {
                p.edit(key);
            }
        }
    }
}

impl App {
    /// Opens the Practice screen, starting a session with `seed` the first time.
    pub fn open_practice(&mut self, seed: u64, no_save: bool) {
        if self.practice.is_none() {
            let (store, warnings) =
                crate::practice::records::progress::ProgressStore::open_default(no_save);
            let mut practice = super::practice::Practice::new(seed, store, warnings);
            practice.front = self.front;
            self.practice = Some(Box::new(practice));
        }
        self.mode = Mode::Practice;
    }

    /// Something moves on its own (the animation or a sweep), so frames are due.
    pub fn moving(&self) -> bool {
        self.anim.playing || self.sweep.as_ref().is_some_and(|r| r.running)
    }

    /// When the screen must next be drawn with no key pressed (the exam clock), if ever.
    pub fn wake_at(&self) -> Option<std::time::Instant> {
        let checkpoint = self.checkpoints.next_frame();
        let practice = self.practice.as_ref().and_then(|p| p.wake_at());
        checkpoint.into_iter().chain(practice).min()
    }

    /// Records the lesson and setup on screen in the progress file, so the next start
    /// can offer to resume, with a question left half done and an exam round still
    /// running marked as they stand. A failure to save is not worth stopping a quit for.
    pub fn remember_place(&mut self) {
        let _ = self.save_at_exit(crate::practice::records::progress::EXIT_WAIT, |_| {});
    }

    /// The end of the session for the progress file: everything is saved (see
    /// [`App::remember_place`]); a save still waiting for another tutor's lock is given
    /// `wait` (`waiting` is called with the lock file when that wait begins), then the
    /// session is kept in a recovery file. Returns what the restored terminal should say:
    /// where the session was kept, or why it was not saved; nothing when all is saved.
    pub fn save_at_exit(
        &mut self,
        wait: std::time::Duration,
        mut waiting: impl FnMut(&std::path::Path),
    ) -> Vec<String> {
        use crate::practice::records::progress::{End, ProgressStore};
        let lesson = u32::try_from(self.lesson + 1).unwrap_or(1);
        let mut opened = None;
        let mut stores: Vec<&mut ProgressStore> = Vec::new();
        if let Some(p) = self.practice.as_mut() {
            p.settle();
            stores.push(&mut p.store);
        }
        if let Some(s) = self.checkpoints.store.as_mut() {
            stores.push(s);
        }
        if stores.is_empty() {
            stores.push(opened.insert(ProgressStore::open_default(false).0));
        }
        if let Some(first) = stores.first_mut() {
            first.set_last_lesson(lesson, &self.params);
        }
        let mut notes = Vec::new();
        for store in stores {
            let _ = store.save();
            let note = match store.finish(wait, &mut waiting) {
                End::Saved => continue,
                End::Recovered(file) => format!(
                    "another resonance held the lock on the progress file, so this session \
                     was kept in {}; it is merged in at the next start",
                    file.display()
                ),
                End::NotSaved(why) => format!("this session's progress was not saved: {why}"),
            };
            if !notes.contains(&note) {
                notes.push(note);
            }
        }
        notes
    }

    /// Shows a save failure not shown before over the bottom of the screen, in every
    /// mode: the Practice screen's, the checkpoint's and the one the lessons use.
    fn notice_save_problems(&mut self) {
        let problems = [
            self.practice.as_ref().and_then(|p| p.store.problem()),
            self.checkpoints.store.as_ref().and_then(|s| s.problem()),
        ];
        for problem in problems.into_iter().flatten() {
            if !self.save_problems.contains(&problem) {
                self.alert = Some(format!("not saved: {problem}"));
                self.save_problems.push(problem);
            }
        }
    }

    /// Whether a store this session writes to has failed (or refused) to save.
    pub fn unsaved(&self) -> bool {
        self.practice
            .as_ref()
            .is_some_and(|p| p.store.problem().is_some())
            || self
                .checkpoints
                .store
                .as_ref()
                .is_some_and(|s| s.problem().is_some())
    }

    /// As the tutor opens: on a plain start (the first lesson, Airplane W, no Practice),
    /// offers the lesson and setup saved last time.
    pub fn start(&mut self) {
        if self.lesson == 0 && self.params == Params::airplane_w() && self.practice.is_none() {
            self.offer_resume();
        }
    }

    /// On a plain start, offers (with R) the lesson and setup saved last time.
    pub fn offer_resume(&mut self) {
        let (store, warnings) =
            crate::practice::records::progress::ProgressStore::open_default(false);
        // The offer first (the panel's rows are few), then what the store said: a
        // corrupt file moved aside, a file that is not written, no data directory, a
        // session kept aside merged in.
        let mut said = Vec::new();
        // A lesson this set does not have (another set of lessons, or an edited file)
        // is not offered.
        let known = |r: &crate::practice::records::progress::Resume| {
            usize::try_from(r.lesson).is_ok_and(|l| (1..=self.lessons.len()).contains(&l))
        };
        if let Some(r) = store.resume().filter(known) {
            let same = usize::try_from(r.lesson).is_ok_and(|l| l == self.lesson + 1)
                && r.params.is_none_or(|p| p == self.params);
            if !same {
                said.push(format!(
                    "last time you were on lesson {}: {}",
                    r.lesson,
                    self.front.how(super::front::Do::Resume)
                ));
                self.resume = Some(r);
            }
        }
        said.extend(warnings);
        if !said.is_empty() {
            self.status = Some(said.join("; "));
        }
    }
}

fn update_normal(app: &mut App, action: Action) {
    let index = |p: Param| Param::ALL.iter().position(|&q| q == p).unwrap_or(0);
    match action {
        Action::ScrollUp
        | Action::ScrollDown
        | Action::WheelUp
        | Action::WheelDown
        | Action::PageUp
        | Action::PageDown
        | Action::Home
        | Action::End => app.reading = true,
        Action::SelectPrev
        | Action::SelectNext
        | Action::Select(_)
        | Action::Step { .. }
        | Action::Reset => app.reading = false,
        _ => {}
    }
    match action {
        Action::SelectPrev => {
            let i = index(app.selected);
            app.selected = Param::ALL[(i + Param::ALL.len() - 1) % Param::ALL.len()];
        }
        Action::SelectNext => {
            let i = index(app.selected);
            app.selected = Param::ALL[(i + 1) % Param::ALL.len()];
        }
        Action::Select(param) => app.selected = param,
        Action::Step { up, coarse } => step(app, up, coarse),
        Action::StartEdit if app.try_this_ready() => update_normal(app, Action::OpenCheckpoint),
        Action::StartEdit => {
            app.reading = false;
            app.mode = Mode::Edit {
                line: LineEdit::new(),
                error: None,
            };
        }
        Action::Reset => {
            let base = app.base;
            // A value typed since the setup no longer sets the step sizes.
            app.step_ref = base;
            app.set_params(base);
            app.status = Some("reset to the setup's values".to_string());
        }
        Action::OpenSetups => {
            // On the current setup, or the first when the values are the student's own.
            let cursor = app.setup.filter(|&i| i < SETUPS.len()).unwrap_or(0);
            app.mode = Mode::Setups { cursor };
        }
        Action::NextLesson => app.go_lesson(app.lesson + 1),
        Action::PrevLesson => app.go_lesson(app.lesson.saturating_sub(1)),
        Action::GoLesson(i) => app.go_lesson(i),
        Action::OpenContents => app.mode = Mode::Contents { cursor: app.lesson },
        Action::TogglePlay => app.anim.playing = !app.anim.playing,
        Action::Faster | Action::Slower => {
            let i = SPEEDS
                .iter()
                .position(|&s| s == app.anim.speed)
                .unwrap_or(2);
            let j = if action == Action::Faster {
                (i + 1).min(SPEEDS.len() - 1)
            } else {
                i.saturating_sub(1)
            };
            app.anim.speed = SPEEDS[j];
            app.status = Some(format!("animation speed ×{}", app.anim.speed));
        }
        Action::ShowCommand => app.mode = Mode::Command,
        Action::ToggleHelp => app.mode = Mode::Help,
        Action::ScrollUp => scroll_text(app, -1),
        Action::ScrollDown => scroll_text(app, 1),
        Action::WheelUp => scroll_text(app, -WHEEL_LINES),
        Action::WheelDown => scroll_text(app, WHEEL_LINES),
        Action::PageUp | Action::PageDown => {
            // A page less one line, as a pager does, so the last line read stays in view.
            let page = i32::from(text_page(app).saturating_sub(1).max(1));
            let before = app.scroll;
            scroll_text(
                app,
                if action == Action::PageDown {
                    page
                } else {
                    -page
                },
            );
            if action == Action::PageDown && app.scroll == before {
                app.status = Some(if app.lesson + 1 < app.lessons.len() {
                    "end of lesson: n for the next".to_string()
                } else {
                    "end of the last lesson: t for the contents".to_string()
                });
            }
        }
        Action::Home => scroll_text(app, i32::MIN),
        Action::End => scroll_text(app, i32::MAX),
        Action::ToggleFigureSize => {
            if app.current_figure().is_some() {
                app.figure_large = !app.figure_large;
                app.scroll = app.scroll.min(max_scroll(app));
            } else {
                app.status = Some("this lesson has no figure".to_string());
            }
        }
        Action::NextFigure => app.figure = app.figure.wrapping_add(1),
        Action::OpenCheckpoint => {
            if let Some(lesson) = app.lessons.get(app.lesson) {
                let opened = app.checkpoints.open(
                    app.lesson,
                    lesson,
                    (&app.analysis, &app.curves),
                    app.front,
                );
                match opened {
                    Ok(()) => app.mode = Mode::Checkpoint,
                    Err(why) => app.status = Some(why),
                }
            }
        }
        // Esc closes boxes; on the lesson itself it only puts a stopped sweep away (q and
        // Ctrl-C quit).
        Action::Cancel if app.sweep.as_ref().is_some_and(|r| !r.running) => {
            app.sweep = None;
            app.status = Some("sweep put away".to_string());
        }
        Action::Cancel => {}
        Action::KeepGhost => {
            app.ghost = Some(Ghost {
                params: app.params,
                analysis: app.analysis,
                curves: app.curves.clone(),
            });
            app.status = Some("ghost kept: change a value to compare; G clears it".to_string());
        }
        Action::ClearGhost if app.ghost.is_some() => {
            app.ghost = None;
            app.status = Some("ghost cleared".to_string());
        }
        Action::ToggleSweep => toggle_sweep(app),
        Action::SweepRate => {
            let i = SWEEP_RATES
                .iter()
                .position(|&r| r == app.sweep_rate)
                .map_or(0, |i| (i + 1) % SWEEP_RATES.len());
            app.sweep_rate = SWEEP_RATES[i];
            let running = app.sweep.as_ref().is_some_and(|r| r.running);
            if running {
                start_sweep(app);
            }
            app.status = Some(format!(
                "sweep rate {} s⁻² (W: the next of {}){}",
                crate::format::num(app.sweep_rate),
                SWEEP_RATES.map(crate::format::num).join(", "),
                if running {
                    ": the sweep starts again"
                } else {
                    ""
                }
            ));
        }
        Action::EulerStep => {
            let i = (app.curves.euler_step + 1) % crate::model::system::LADDER;
            app.curves.set_euler_step(i);
            app.refresh_text();
            let ladder = crate::model::system::ladder(&app.analysis);
            app.status = Some(format!(
                "Euler's h = {} s ({} of {}; {}).",
                crate::format::num(ladder[i]),
                i + 1,
                ladder.len(),
                app.front.how(super::front::Do::EulerStep)
            ));
        }
        Action::EulerCheck => {
            let now = app
                .curves
                .euler_check
                .unwrap_or_else(|| crate::model::system::check_time(&app.analysis));
            let t = crate::model::system::next_check_time(&app.analysis, now);
            set_euler_check(app, t);
        }
        Action::OpenPractice => {
            let seed = crate::practice::session::fresh_seed();
            app.open_practice(seed, false);
        }
        Action::Resume => {
            if let Some(r) = app.resume.take() {
                if let Some(params) = r.params {
                    app.base = params;
                    app.step_ref = params;
                    app.setup = SETUPS.iter().position(|s| s.params == params);
                    app.set_params(params);
                }
                let lesson = usize::try_from(r.lesson).unwrap_or(1).saturating_sub(1);
                app.go_lesson(lesson.min(app.lessons.len().saturating_sub(1)));
                app.status = Some("back where you left off".to_string());
            }
        }
        _ => {}
    }
}

/// `w`: stops the sweep running, else starts one at the chosen rate.
fn toggle_sweep(app: &mut App) {
    if let Some(run) = app.sweep.as_mut()
        && run.running
    {
        run.running = false;
        app.status = Some(format!(
            "sweep stopped at ω = {} s⁻¹ (the panel's ω is still {} s⁻¹); w sweeps again, Esc puts it away",
            crate::format::num(run.sweep.omega()),
            crate::format::num(app.params.omega)
        ));
        return;
    }
    start_sweep(app);
}

fn start_sweep(app: &mut App) {
    let (from, to) = crate::figures::sweep::span(&app.analysis, &app.curves);
    match crate::model::sweep::Sweep::new(&app.params, from, to, app.sweep_rate) {
        Some(sweep) => {
            let shown = app
                .current_figure()
                .is_some_and(crate::figures::sweep::drawn_on);
            app.status = Some(format!(
                "sweeping ω from {} to {} s⁻¹ at {} s⁻² (W: rate; w stops){}",
                crate::format::num(from),
                crate::format::num(to),
                crate::format::num(app.sweep_rate),
                if shown {
                    ""
                } else {
                    "; it is drawn on X(t) and A(ω)"
                }
            ));
            app.sweep = Some(SweepRun {
                sweep,
                running: true,
            });
        }
        None => {
            app.status = Some("no sweep here: this wing has no frequencies to sweep".to_string())
        }
    }
}

/// Keys while the checkpoint box is open: a gliding change lands first.
fn update_checkpoint(app: &mut App, action: Action) {
    use super::checkpoint::{Effect, Key};
    if let Some(p) = app.checkpoints.land() {
        app.set_params(p);
    }
    let key = match action {
        Action::Type(c) => Key::Type(c),
        Action::Backspace => Key::Backspace,
        Action::Submit => Key::Submit,
        Action::Cancel => Key::Cancel,
        _ => return,
    };
    let index = app
        .checkpoints
        .run
        .as_ref()
        .map_or(app.lesson, |r| r.lesson);
    let effect = match app.lessons.get(index) {
        Some(lesson) => app.checkpoints.key(
            key,
            lesson,
            &app.analysis,
            &app.curves,
            app.practice.as_mut().map(|p| &mut p.store),
        ),
        None => Effect::Close,
    };
    match effect {
        Effect::Nothing => {}
        Effect::Close => {
            app.checkpoints.run = None;
            app.mode = Mode::Normal;
        }
        Effect::Params(p) => app.set_params(p),
    }
}

/// Lines the mouse wheel moves the text by, a notch at a time.
const WHEEL_LINES: i32 = 3;

/// Moves the lesson text by `lines` (negative: up), within its ends.
fn scroll_text(app: &mut App, lines: i32) {
    let max = i32::from(max_scroll(app));
    let next = i32::from(app.scroll).saturating_add(lines).clamp(0, max);
    app.scroll = u16::try_from(next).unwrap_or(0);
    if lines < 0 || app.scroll < u16::try_from(max).unwrap_or(0) {
        // Scrolling back up clears "end of lesson".
        if app
            .status
            .as_deref()
            .is_some_and(|s| s.starts_with("end of "))
        {
            app.status = None;
        }
    }
}

fn step(app: &mut App, up: bool, coarse: bool) {
    step_times(app, up, coarse, 1);
}

/// `times` steps of the selected parameter as one change: the value moves step by step
/// (each from where the last left it, stopping at the first a rule refuses), and what is
/// derived from it is computed once. The terminal loop folds a run of queued steps (a
/// held key over a slow link) into one call.
pub fn step_times(app: &mut App, up: bool, coarse: bool, times: usize) {
    let param = app.selected;
    let exponent = step_exponent(param, step_reference(app, param), coarse);
    let mut params = app.params;
    let mut error = None;
    let mut landed = None;
    for _ in 0..times {
        let value = params.get(param);
        let mut next = stepped(value, exponent, up);
        // A step that crosses a landmark stops on it first.
        landed = None;
        for (mark, name) in landmarks(param, &params) {
            let near = (mark - value).abs() <= 1e-9 * mark.abs();
            let between = if up {
                value < mark && mark < next
            } else {
                next < mark && mark < value
            };
            if between && !near {
                next = mark;
                landed = Some(name);
            }
        }
        // Rules with an inclusive bound clamp to it; the mass (> 0) refuses instead.
        let next = match param {
            Param::Stiffness | Param::Damping | Param::Omega if next < 0.0 => 0.0,
            _ => next,
        };
        match params.with(param, next) {
            Ok(p) if p == params => break,
            Ok(p) => params = p,
            Err(e) => {
                error = Some(e.to_string());
                landed = None;
                break;
            }
        }
    }
    app.status = error.or_else(|| {
        landed.map(|name| {
            format!(
                "{} = {} {}: {name}",
                param.symbol(),
                crate::format::num(params.get(param)),
                param.unit()
            )
        })
    });
    if params != app.params {
        app.set_params(params);
    }
}

/// The longest value the parameter editor takes, in characters.
pub const MAX_VALUE: usize = 48;
/// The longest answer the Practice screen takes, in characters.
pub const MAX_ANSWER: usize = 128;

/// The edit an action makes in an input line (the value box, the Practice answer line).
pub fn edit_key(action: Action) -> Option<EditKey> {
    Some(match action {
        Action::Type(c) => EditKey::Insert(c),
        Action::Backspace => EditKey::Backspace,
        Action::Delete => EditKey::Delete,
        Action::CursorLeft => EditKey::Left,
        Action::CursorRight => EditKey::Right,
        Action::Home => EditKey::Home,
        Action::End => EditKey::End,
        Action::KillLine => EditKey::KillToStart,
        Action::KillToEnd => EditKey::KillToEnd,
        Action::KillWord => EditKey::KillWord,
        Action::KillWordForward => EditKey::KillWordForward,
        Action::WordLeft => EditKey::WordLeft,
        Action::WordRight => EditKey::WordRight,
        _ => return None,
    })
}

fn update_edit(app: &mut App, action: Action, mut line: LineEdit) {
    let mut error = None;
    match action {
        Action::Cancel => {
            app.mode = Mode::Normal;
            return;
        }
        Action::Submit => {
            match edited_params(app, &line.text()) {
                Ok(params) => {
                    app.mode = Mode::Normal;
                    app.status = None;
                    let param = app.selected;
                    app.step_ref = app
                        .step_ref
                        .with(param, params.get(param))
                        .unwrap_or(app.step_ref);
                    app.set_params(params);
                }
                Err(e) => {
                    app.mode = Mode::Edit {
                        line,
                        error: Some(e),
                    }
                }
            }
            return;
        }
        action => {
            if let Some(key) = edit_key(action)
                && line.apply(key, MAX_VALUE).is_err()
            {
                error = Some(format!(
                    "a value has at most {MAX_VALUE} characters: write long numbers as, say, 1e-41"
                ));
            }
        }
    }
    app.mode = Mode::Edit { line, error };
}

/// Euler's points checked at `t` from now on, and the status line saying where and how
/// far off they are, and how to choose another time here.
pub fn set_euler_check(app: &mut App, t: f64) {
    let next = app.front.how(super::front::Do::EulerCheck);
    app.curves.set_euler_check(Some(t));
    app.refresh_text();
    let run = app.curves.euler(&app.analysis);
    let error = run.percent_error(&app.analysis).map_or(String::new(), |e| {
        format!(", {}% off", crate::format::num(e))
    });
    app.status = Some(format!(
        "Euler checked at t = {} s ({} steps of h = {} s): x = {} m, exact {} m{error}; {next}",
        crate::format::num(run.t_check),
        run.steps_to_check,
        crate::format::num(run.h),
        crate::format::num(run.euler_at_check.0),
        crate::format::num(run.exact_at_check.0),
    ));
}

/// The value typed in the input box, read as Practice reads answers: a number (`3e3`),
/// an expression (`sqrt(7)`, `2*pi`), a value with its unit (`900 kg`).
pub fn typed_value(param: Param, text: &str) -> Result<f64, String> {
    use crate::practice::answer::{Typed, parse};
    match param.parse(text) {
        Ok(v) => Ok(v),
        // A plain number that a rule refuses: the rule says why.
        Err(e) if text.trim().parse::<f64>().is_ok() => Err(e.to_string()),
        Err(plain) => match parse(text) {
            Ok(Typed::Values(values)) => match values[..] {
                [z] if z.im == 0.0 => param.parse(&z.re.to_string()).map_err(|e| e.to_string()),
                [_] => Err(format!(
                    "{} is a real number: {} is not",
                    param.name(),
                    crate::text::sanitize(text.trim())
                )),
                _ => Err(format!("type one value for {}", param.name())),
            },
            Ok(Typed::Word(_)) => Err(plain.to_string()),
            Err(e) => Err(format!(
                "could not read {} = {}: {e}",
                param.name(),
                crate::text::sanitize(text.trim())
            )),
        },
    }
}

/// The number `text` reads as, before any rule of a parameter is applied.
pub fn reading(text: &str) -> Option<f64> {
    use crate::practice::answer::{Typed, parse};
    text.trim()
        .parse::<f64>()
        .ok()
        .or_else(|| match parse(text) {
            Ok(Typed::Values(values)) => match values[..] {
                [z] if z.im == 0.0 => Some(z.re),
                _ => None,
            },
            _ => None,
        })
}

fn edited_params(app: &App, text: &str) -> Result<Params, String> {
    typed_value(app.selected, text)
        .and_then(|v| app.params.with(app.selected, v).map_err(|e| e.to_string()))
}

/// `s` as one word for a POSIX shell: as it is when it is plainly safe, else in single
/// quotes (a quote inside written as '\'').
fn shell_quote(s: &str) -> String {
    let plain = !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "/._-+,:@%".contains(c));
    if plain {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', "'\\''"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_land_on_round_numbers() {
        assert_eq!(stepped(900.0, 1, true), 910.0);
        assert_eq!(stepped(900.0, 2, false), 800.0);
        assert_eq!(stepped(7f64.sqrt(), -1, true), 2.7);
        assert_eq!(stepped(7f64.sqrt(), -1, false), 2.6);
        assert_eq!(stepped(2.9, -1, true), 3.0);
        assert_eq!(stepped(0.0, -2, true), 0.01);
    }

    #[test]
    fn step_sizes_follow_the_value() {
        assert_eq!(step_exponent(Param::Damping, 1800.0, false), 2);
        assert_eq!(step_exponent(Param::Damping, 1800.0, true), 3);
        assert_eq!(step_exponent(Param::Omega, 2.6, false), -1);
        assert_eq!(step_exponent(Param::Omega, 0.0, false), -1);
    }

    fn wing(lesson: usize) -> App {
        let lessons = crate::lessons::builtin().unwrap_or_default();
        App::new(lessons, Params::airplane_w(), lesson, Look::default())
    }

    /// The fine step of m stays 10 kg across 1000 kg (it used to become 100 kg there).
    #[test]
    fn steps_keep_their_size_as_the_value_grows() {
        let mut app = wing(0);
        app.selected = Param::Mass;
        let mut seen = vec![app.params.mass];
        for _ in 0..15 {
            step(&mut app, true, false);
            seen.push(app.params.mass);
        }
        let gaps: Vec<f64> = seen.windows(2).map(|w| w[1] - w[0]).collect();
        // Critical damping at m = b²/4k = 100 kg lies below, so no landmark on the way.
        assert!(gaps.iter().all(|g| (g - 10.0).abs() < 1e-9), "{seen:?}");
        step(&mut app, true, true);
        // The coarse step (100 kg) from 1050 goes to the next multiple of 100.
        assert!(
            (app.params.mass - 1100.0).abs() < 1e-9,
            "{}",
            app.params.mass
        );
    }

    /// Stepping b up by its coarse step (1000 kg/s from 1800) stops at 2√(km), found here
    /// by bisection on the sign of the discriminant p² − ω0², not by the formula.
    #[test]
    fn a_step_that_crosses_critical_damping_lands_on_it() {
        let mut app = wing(0);
        app.selected = Param::Damping;
        let (m, k) = (app.params.mass, app.params.stiffness);
        let disc = |b: f64| (b / (2.0 * m)).powi(2) - k / m;
        let (mut lo, mut hi) = (0.0, 1e5);
        for _ in 0..200 {
            let mid = (lo + hi) / 2.0;
            if disc(mid) < 0.0 { lo = mid } else { hi = mid }
        }
        let mut values = vec![app.params.damping];
        for _ in 0..6 {
            step(&mut app, true, true);
            values.push(app.params.damping);
        }
        assert!((values[5] - lo).abs() < 1e-6, "{values:?}");
        assert_eq!(values[..5], [1800.0, 2000.0, 3000.0, 4000.0, 5000.0]);
        assert!((values[6] - 6000.0).abs() < 1e-9, "{values:?}");
        // And back down, the same stop.
        step(&mut app, false, true);
        assert!((app.params.damping - lo).abs() < 1e-6);
        assert!(
            app.status
                .as_deref()
                .is_some_and(|s| s.contains("critical"))
        );
    }

    /// ω stepped finely from 2 s⁻¹ stops at ω_r and at ω0, each found by a scan of the
    /// amplitude and by where the phase passes π/2.
    #[test]
    fn fine_steps_of_omega_stop_at_the_peak_and_at_omega0() {
        let mut app = wing(0);
        app.selected = Param::Omega;
        app.set_params(app.params.with(Param::Omega, 2.0).unwrap_or(app.params));
        let mut values = vec![app.params.omega];
        while app.params.omega < 3.2 {
            step(&mut app, true, false);
            values.push(app.params.omega);
        }
        let (m, k, b) = (app.params.mass, app.params.stiffness, app.params.damping);
        let amp = |w: f64| 1.0 / ((k - m * w * w).powi(2) + (b * w).powi(2)).sqrt();
        let peak = (0..=300_000)
            .map(|i| 2.0 + f64::from(i) * 1e-5)
            .max_by(|a, b| amp(*a).total_cmp(&amp(*b)))
            .unwrap_or(0.0);
        // The phase is π/2 where the real part k − mω² of the denominator is 0.
        let (mut lo, mut hi) = (2.0, 4.0);
        for _ in 0..200 {
            let mid = (lo + hi) / 2.0;
            if k - m * mid * mid > 0.0 {
                lo = mid
            } else {
                hi = mid
            }
        }
        assert!(
            values.iter().any(|&w| (w - peak).abs() < 2e-5),
            "{values:?}"
        );
        assert!(values.iter().any(|&w| (w - lo).abs() < 1e-9), "{values:?}");
        let gaps_ok = values.windows(2).all(|w| w[1] - w[0] <= 0.1 + 1e-9);
        assert!(gaps_ok, "{values:?}");
    }
}
