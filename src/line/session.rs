//! One line-mode session: a typed command becomes the actions a key would send, the
//! shared `update` changes the state, and what changed is said in lines.

use super::command::{self, Command, Parsed};
use super::say;
use crate::figures::{Figure, Moment};
use crate::lessons::checkpoint::Ask;
use crate::model::{Analysis, Curves, Param};
use crate::plain::Layout;
use crate::tui::practice::{Feedback, Room};
use crate::tui::state;
use crate::tui::{Action, App, Mode};
use std::io::Write;
use std::time::Instant;

/// Rows of a plot that `figure NAME` draws.
pub const FIGURE_ROWS: usize = 16;

/// The line mode has no scrolling: every part of the Practice screen is printed whole.
fn no_room(_: &App) -> Room {
    Room {
        page: 1,
        max: 0,
        newest: 0,
    }
}

/// Where the Practice screen stands, as far as what is printed depends on it.
#[derive(Debug, Clone, PartialEq)]
struct PracticeSeen {
    /// Which question is asked: its number, review, the exam round's question and
    /// whether the round runs, and whether the mark sheet is up.
    item: (u64, bool, Option<(usize, bool)>, bool),
    hints: usize,
    solution: bool,
    abandon: bool,
    /// In a question in parts: the part answered now, what each part was given, and
    /// each part's marks in practice (its codes), to say what a marking changed.
    part: usize,
    given: Vec<Option<String>>,
    codes: Vec<String>,
}

/// What the student has seen, taken before a command to say what it changed.
struct Seen {
    lesson: usize,
    analysis: Analysis,
    curves: Curves,
    mode: Mode,
    /// The checkpoint open, and whether it is answered.
    checkpoint: Option<bool>,
    practice: Option<PracticeSeen>,
}

impl Seen {
    fn of(app: &App) -> Seen {
        Seen {
            lesson: app.lesson,
            analysis: app.analysis,
            curves: app.curves.clone(),
            mode: app.mode.clone(),
            checkpoint: checkpoint_seen(app),
            practice: practice_seen(app),
        }
    }
}

fn checkpoint_seen(app: &App) -> Option<bool> {
    if app.mode != Mode::Checkpoint {
        return None;
    }
    app.checkpoints.run.as_ref().map(|r| r.answered.is_some())
}

fn answered(app: &App) -> bool {
    app.checkpoints
        .run
        .as_ref()
        .is_some_and(|r| r.answered.is_some())
}

fn practice_seen(app: &App) -> Option<PracticeSeen> {
    let p = app.practice.as_ref()?;
    Some(PracticeSeen {
        item: (
            p.session.number(),
            p.review,
            p.exam.as_ref().map(|e| (e.position(), e.is_running())),
            p.on_sheet(),
        ),
        hints: p.session.hints_shown().len(),
        solution: p.session.solution().is_some(),
        abandon: p.abandon,
        part: p.focus(),
        given: p
            .structured_on_screen()
            .map(|s| {
                (0..s.parts.len())
                    .map(|i| match &p.exam {
                        Some(e) => e.part_answer(e.position(), i).map(str::to_string),
                        None => p.session.part_answer(i).map(str::to_string),
                    })
                    .collect()
            })
            .unwrap_or_default(),
        codes: match (&p.exam, p.session.part_marks()) {
            (None, Some(m)) => m
                .parts
                .iter()
                .map(|pm| format!("{} ({}/{})", pm.codes_line(), pm.awarded, pm.marks))
                .collect(),
            _ => Vec::new(),
        },
    })
}

/// A session of the line mode over `out`.
pub struct Session<W: Write> {
    pub app: App,
    out: W,
    layout: Layout,
    /// The exam round (its number this session) and the minutes left last said of it.
    announced: (u64, u64),
    /// Writing failed (the reader went away): the session ends.
    pub broken: bool,
    /// The last answer given in practice could not be read as one.
    unreadable: bool,
    /// The prompt is written and nothing after it yet.
    prompting: bool,
}

impl<W: Write> Session<W> {
    /// A session on `app`, its lines at most `width` columns wide.
    pub fn new(mut app: App, out: W, width: usize) -> Session<W> {
        app.front = crate::tui::front::Front::Line;
        if let Some(p) = app.practice.as_mut() {
            p.front = app.front;
        }
        let layout = Layout {
            width,
            ascii: app.look.ascii,
        };
        Session {
            app,
            out,
            layout,
            announced: (0, 0),
            broken: false,
            unreadable: false,
            prompting: false,
        }
    }

    /// The shared `update`, without the screen's scrolling.
    fn act(&mut self, action: Action) {
        state::update_in(&mut self.app, action, no_room);
    }

    /// What has been written (a test reads its transcript here).
    pub fn out(&mut self) -> &mut W {
        &mut self.out
    }

    /// Writes `text` on a line of its own when the prompt waits, any control character
    /// in it but the newline shown as a visible escape (a path or a teacher's lesson
    /// file cannot send the reader an escape sequence).
    fn raw(&mut self, text: &str) {
        if self.prompting {
            self.prompting = false;
            self.write("\n");
        }
        let text = crate::text::sanitize(text);
        self.write(&text);
    }

    fn write(&mut self, text: &str) {
        if self.out.write_all(text.as_bytes()).is_err() || self.out.flush().is_err() {
            self.broken = true;
        }
    }

    /// Writes the prompt and waits on it.
    pub fn prompt(&mut self) {
        self.write("> ");
        self.prompting = true;
    }

    /// Whether the prompt waits with nothing written after it.
    pub fn prompting(&self) -> bool {
        self.prompting
    }

    /// A line was typed after the prompt: `echo` writes it there (a terminal has echoed
    /// it already), made safe to show.
    pub fn typed(&mut self, echo: Option<&str>) {
        if self.prompting {
            self.prompting = false;
            if let Some(line) = echo {
                let line = crate::text::sanitize(line);
                self.write(&format!("{line}\n"));
            }
        }
    }

    /// Text for the reader: one minus sign, in the session's alphabet.
    fn spelled(&self, s: &str) -> String {
        let s = crate::text::typeset(s);
        if self.layout.ascii {
            crate::text::to_ascii(&s)
        } else {
            s
        }
    }

    /// A paragraph, wrapped.
    fn say(&mut self, text: &str) {
        let lines = crate::text::wrap(&self.spelled(text), self.layout.width);
        let mut s = lines.join("\n");
        s.push('\n');
        self.raw(&s);
    }

    /// A paragraph that starts with a label the reader announces: "Mark: right".
    fn labelled(&mut self, label: &str, text: &str) {
        self.say(&format!("{label}: {text}"));
    }

    /// Paragraphs, each wrapped.
    fn paragraphs(&mut self, lines: Vec<String>) {
        for line in lines {
            self.say(&line);
        }
    }

    /// The opening: what this is, the lesson, and any message from the start (an offer to
    /// resume, a warning about the progress file).
    pub fn open(&mut self) {
        self.say(
            "resonance, line mode: the tutor in plain lines. Type a command at the prompt; \
             help lists them, quit (or the end of the input) saves and leaves.",
        );
        self.raw("\n");
        if self.app.mode == Mode::Practice {
            self.print_practice_opening();
        } else {
            self.print_lesson();
        }
        self.status();
    }

    /// Saves where the student is, as the full screen does on quitting, and says where
    /// the session was kept or why it was not saved, if it was not.
    pub fn close(&mut self) {
        use crate::practice::records::progress::EXIT_WAIT;
        let notes = self.app.save_at_exit(EXIT_WAIT, |lock| {
            let _ = writeln!(
                std::io::stderr(),
                "resonance: waiting for another resonance to let go of {} (at most {} s)…",
                crate::text::sanitize(&lock.display().to_string()),
                EXIT_WAIT.as_secs()
            );
        });
        for note in notes {
            self.say(&note);
        }
    }

    pub fn quit(&self) -> bool {
        self.app.quit
    }

    /// One typed line.
    pub fn line(&mut self, text: &str) {
        let before = Seen::of(&self.app);
        self.unreadable = false;
        let in_practice = self.app.mode == Mode::Practice;
        let (cmd, unknown) = match self.read(text) {
            // In practice a line that starts with a parameter's name and is no `set` or
            // `step` is an answer: B sin(3t) + A cos(3t), k = 3600.
            Ok(Command::Set(..) | Command::Step { .. })
                if in_practice && !starts_with_word(text, &["set", "step"]) =>
            {
                (Command::Answer(text.trim().into()), None)
            }
            Ok(cmd) => (cmd, None),
            // In practice, a line that is no command is an answer; if it cannot be read
            // as one either, a command near its first word is named.
            Err(Parsed::Wrong(_)) if in_practice => (Command::Answer(text.trim().into()), None),
            Err(Parsed::Unknown { message, near }) if in_practice => {
                (Command::Answer(text.trim().into()), near.then_some(message))
            }
            Err(Parsed::Wrong(m) | Parsed::Unknown { message: m, .. }) => return self.say(&m),
            Err(Parsed::Nothing | Parsed::Command(_)) => return,
        };
        self.run(cmd);
        self.report(&before);
        if let Some(m) = unknown.filter(|_| self.unreadable) {
            self.say(&format!("If you meant a command: {m}"));
        }
    }

    /// What a typed line asks for here: an answer where one is awaited (a letter of the
    /// checkpoint's choices, a number it asks for, yes or no to abandoning a round),
    /// else a command.
    fn read(&self, text: &str) -> Result<Command, Parsed> {
        let t = text.trim();
        if let Some(ask) = self.open_checkpoint() {
            match ask {
                Ask::Choices(choices) => {
                    let letter = t.trim_end_matches([')', '.']);
                    let mut cs = letter.chars();
                    if let (Some(c), None) = (cs.next(), cs.next())
                        && (0..choices.len()).any(|i| {
                            crate::lessons::checkpoint::letter(i) == c.to_ascii_lowercase()
                        })
                    {
                        return Ok(Command::Answer(c.to_string()));
                    }
                }
                Ask::Number { .. } => {
                    if state::reading(t).is_some() {
                        return Ok(Command::Answer(t.to_string()));
                    }
                }
            }
        }
        if self.app.practice.as_ref().is_some_and(|p| p.abandon) && self.app.mode == Mode::Practice
        {
            match t.to_lowercase().as_str() {
                "y" | "yes" => return Ok(Command::Yes),
                "n" | "no" => return Ok(Command::No),
                _ => {}
            }
        }
        match command::parse(t) {
            Parsed::Command(c) => Ok(c),
            other => Err(other),
        }
    }

    /// The open checkpoint's kind of question, while it waits for an answer.
    fn open_checkpoint(&self) -> Option<&Ask> {
        if self.app.mode != Mode::Checkpoint {
            return None;
        }
        let run = self.app.checkpoints.run.as_ref()?;
        if run.answered.is_some() {
            return None;
        }
        let cp = self.app.lessons.get(run.lesson)?.checkpoint.as_ref()?;
        Some(&cp.ask)
    }

    fn in_practice(&self) -> bool {
        self.app.mode == Mode::Practice
    }

    fn in_round(&self) -> bool {
        self.app.practice.as_ref().is_some_and(|p| p.in_round())
    }

    /// Runs a command: the actions its key would send, or a printout.
    fn run(&mut self, cmd: Command) {
        use Command as C;
        match cmd {
            C::Help => {
                for line in command::help(self.in_practice()) {
                    self.say(&line);
                }
            }
            C::Quit => self.act(Action::Quit),
            C::Practice if self.in_practice() => self.print_item(),
            C::Practice => self.act(Action::OpenPractice),
            C::Exam(q, m) => self.exam(q.as_deref(), m.as_deref()),
            C::Review => {
                self.enter_practice();
                self.act(Action::Review);
            }
            C::Record => self.record(),
            C::Time => self.time(),
            C::Figures => self.paragraphs(say::figures(&self.app)),
            C::Figure(name) => self.figure(&name),
            C::Contents => self.paragraphs(say::contents(&self.app)),
            cmd if self.in_practice() => self.practice_command(cmd),
            cmd => self.lesson_command(cmd),
        }
    }

    /// Opens the Practice screen, if it is not open.
    fn enter_practice(&mut self) {
        if !self.in_practice() {
            self.leave_checkpoint();
            self.act(Action::OpenPractice);
        }
    }

    fn leave_checkpoint(&mut self) {
        if self.app.mode == Mode::Checkpoint {
            self.act(Action::Cancel);
        }
    }

    fn exam(&mut self, q: Option<&str>, m: Option<&str>) {
        use crate::practice::exam::{MAX_MINUTES, MAX_QUESTIONS};
        let last = self
            .app
            .practice
            .as_ref()
            .map(|p| p.last_setup)
            .unwrap_or_default();
        let questions = match q {
            Some(q) => crate::text::values::whole(
                "the number of questions",
                1,
                u32::try_from(MAX_QUESTIONS).unwrap_or(u32::MAX),
            )(q)
            .map(|n| usize::try_from(n).unwrap_or(1)),
            None => Ok(last.questions),
        };
        let minutes = match m {
            Some(m) => crate::text::values::whole("the minutes", 1, MAX_MINUTES)(m),
            None => Ok(last.minutes),
        };
        match (questions, minutes) {
            (Ok(questions), Ok(minutes)) => {
                self.enter_practice();
                self.act(Action::ExamRound { questions, minutes });
            }
            (Err(e), _) | (_, Err(e)) => {
                self.say(&format!("exam: {e} (exam 3 10: 3 questions, 10 minutes)"))
            }
        }
    }

    /// Commands on the Practice screen.
    fn practice_command(&mut self, cmd: Command) {
        use Command as C;
        match cmd {
            C::Next => self.act(Action::NextQuestion),
            C::Back if self.in_round() => self.act(Action::PrevQuestion),
            C::Back => self.say(
                "back goes to the previous question of an exam round; lessons goes back to the lessons.",
            ),
            // Ctrl-T and Ctrl-S: in a question in parts Tab moves between the parts.
            C::Hint => self.act(Action::ShowHint),
            C::Solution(Some(n)) => self.sheet_solution(&n),
            C::Solution(None) => self.act(Action::ShowSolution),
            C::Part(label) => {
                let t = label.trim().trim_start_matches('(').trim_end_matches(')');
                let mut cs = t.chars();
                match (cs.next(), cs.next()) {
                    (Some(c), None) => {
                        self.choose_part(c);
                    }
                    _ => self.say("part takes one letter: part b."),
                }
            }
            C::Weakest => self.act(Action::WeakestTopic),
            C::Answer(text) => self.practice_answer(&text),
            C::Abandon if self.in_round() => self.act(Action::Cancel),
            C::Abandon => self.say("No exam round is running."),
            C::Yes | C::No if !self.app.practice.as_ref().is_some_and(|p| p.abandon) => {
                self.say("Nothing is asked of you to say yes or no to.")
            }
            C::Yes => self.act(Action::Type('y')),
            C::No => self.act(Action::Type('n')),
            C::Lessons => self.act(Action::Cancel),
            C::Lesson(None) => self.act(Action::QuestionLesson),
            C::Lesson(Some(n)) => {
                self.act(Action::Cancel);
                if !self.in_practice() {
                    self.lesson_command(C::Lesson(Some(n)));
                }
            }
            C::Read => self.print_item(),
            _ => self.say(
                "That works in the lessons: lessons goes back to them (practice stays as you left it).",
            ),
        }
    }

    /// Empties the box that has the keyboard of its `typed` characters and types `text`
    /// into it, as the keys would.
    fn retype(&mut self, typed: usize, text: &str) {
        // From the end of the line (an editor's cursor may stand anywhere in it).
        if typed > 0 {
            self.act(Action::End);
        }
        for _ in 0..typed {
            self.act(Action::Backspace);
        }
        // A control character is typed as it came (a tab as a space), so the answer is
        // refused naming it rather than changed in silence.
        for c in text.chars() {
            self.act(Action::Type(if c == '\t' { ' ' } else { c }));
        }
    }

    /// In a question in parts, makes part `label` the one answered, as ↓ and ↑ would;
    /// false (said why) when there is no such part or no question in parts.
    fn choose_part(&mut self, label: char) -> bool {
        let Some(p) = self.app.practice.as_ref() else {
            return false;
        };
        let Some(s) = p.structured_on_screen() else {
            self.say("part works in a question in parts; this question has one answer.");
            return false;
        };
        let Some((to, _)) = s.part(label) else {
            let labels = s.labels();
            self.say(&format!(
                "This question has no part ({label}): its parts are {labels}."
            ));
            return false;
        };
        let (n, from) = (s.parts.len(), p.focus());
        for _ in 0..(to + n - from) % n {
            self.act(Action::SelectNext);
        }
        true
    }

    /// Types `text` into the answer box, as the keys would, and hands it in; in a
    /// question in parts an answer that names its part first (`(c) …`) answers that part.
    fn practice_answer(&mut self, text: &str) {
        let mut text = text;
        let parts = self
            .app
            .practice
            .as_ref()
            .and_then(|p| p.structured_on_screen())
            .is_some();
        if let Some((label, rest)) = super::command::labelled(text).filter(|_| parts) {
            // A part that is not there is said so (choose_part says which there are),
            // not typed into the part announced last.
            if !self.choose_part(label) || rest.is_empty() {
                return;
            }
            text = rest;
        }
        let typed = self.app.practice.as_ref().map_or(0, |p| p.line().len());
        self.retype(typed, text);
        if self.app.practice.as_ref().is_some_and(|p| {
            matches!(p.feedback, Some(Feedback::Note(_))) && p.line().len() < text.chars().count()
        }) {
            // Too long to type: the note says so, and nothing is handed in.
            return;
        }
        self.act(Action::Submit);
        // An answer refused is not kept in the box: nothing unseen is marked later.
        if self
            .app
            .practice
            .as_ref()
            .is_some_and(|p| matches!(p.feedback, Some(Feedback::Unreadable(_))))
        {
            let typed = self.app.practice.as_ref().map_or(0, |p| p.line().len());
            let feedback = self.app.practice.as_mut().and_then(|p| p.feedback.take());
            self.retype(typed, "");
            if let Some(p) = self.app.practice.as_mut() {
                p.feedback = feedback;
            }
        }
    }

    /// `solution N` on a marked round: question N's worked solution.
    fn sheet_solution(&mut self, n: &str) {
        let Some(round) = self
            .app
            .practice
            .as_ref()
            .and_then(|p| p.exam.as_ref())
            .filter(|e| !e.is_running())
        else {
            return self.say(
                "solution N works on a marked exam round; solution alone gives this question's.",
            );
        };
        let count = round.len();
        let i =
            match crate::text::values::whole("the question", 1, u32::try_from(count).unwrap_or(1))(
                n,
            ) {
                Ok(i) => usize::try_from(i).unwrap_or(1) - 1,
                Err(e) => return self.say(&format!("solution: {e}")),
            };
        let Some(p) = self.app.practice.as_ref() else {
            return;
        };
        let Some(m) = p
            .exam
            .as_ref()
            .and_then(|e| e.result())
            .and_then(|r| r.marks.get(i))
            .cloned()
        else {
            return;
        };
        let item = round.items().get(i).cloned();
        self.paragraphs(say::sheet_solution(&m, item.as_ref(), i, count));
    }

    fn solution_text(&mut self, solution: &str) {
        self.paragraphs(say::solution(solution));
    }

    /// Commands on the lessons (the checkpoint, while it is open, closes first).
    fn lesson_command(&mut self, cmd: Command) {
        use Command as C;
        if !matches!(cmd, C::Answer(_) | C::Undo) {
            self.leave_checkpoint();
        }
        match cmd {
            C::Next | C::Back => {
                let (was, next) = (self.app.lesson, cmd == C::Next);
                self.act(if next {
                    Action::NextLesson
                } else {
                    Action::PrevLesson
                });
                if self.app.lesson == was {
                    self.say(if next {
                        "This is the last lesson (contents lists them all)."
                    } else {
                        "This is the first lesson."
                    });
                }
            }
            C::Lesson(None) => self.say("lesson needs a number: lesson 3 (contents lists them)."),
            C::Lesson(Some(n)) => {
                let count = u16::try_from(self.app.lessons.len()).unwrap_or(u16::MAX);
                match crate::text::values::whole("a lesson number", 1, count)(&n) {
                    Ok(n) if usize::from(n) == self.app.lesson + 1 => self.print_lesson(),
                    Ok(n) => self.act(Action::GoLesson(usize::from(n) - 1)),
                    Err(e) => self.say(&format!("lesson: {e}")),
                }
            }
            C::Read => self.print_lesson(),
            C::Set(param, value) => self.set(param, &value),
            C::Step { param, up, coarse } => {
                let was = self.app.params;
                self.act(Action::Select(param));
                self.act(Action::Step { up, coarse });
                if self.app.params == was && self.app.status.is_none() {
                    self.say(&format!(
                        "{} stays {} {}.",
                        param.symbol(),
                        crate::describe::param_value(&self.app.analysis, param),
                        param.unit()
                    ));
                }
            }
            C::Setup(i) => {
                self.act(Action::OpenSetups);
                self.act(Action::GoLesson(i));
            }
            C::Reset => self.act(Action::Reset),
            C::Euler => self.act(Action::EulerStep),
            C::EulerCheck(text) => self.euler_check(&text),
            C::Checkpoint => self.act(Action::OpenCheckpoint),
            C::Answer(text) => self.checkpoint_answer(&text),
            C::Undo => {
                let undoable = self
                    .app
                    .checkpoints
                    .run
                    .as_ref()
                    .and_then(|r| r.answered.as_ref())
                    .is_some_and(|d| !d.undone && d.after != d.before);
                if undoable {
                    self.act(Action::Type('r'));
                } else {
                    self.say("Nothing to undo: undo puts back what a checkpoint's answer changed.");
                }
            }
            C::Resume if self.app.resume.is_none() => {
                self.say("There is no earlier place to go back to.")
            }
            C::Resume => self.act(Action::Resume),
            C::Hint | C::Solution(_) | C::Weakest | C::Abandon | C::Yes | C::No => {
                self.say("That works in practice: practice opens it.")
            }
            C::Lessons => self.say("You are in the lessons."),
            _ => {}
        }
    }

    /// Types `value` into the value box for `param` and hands it in; an error is said
    /// and the box closed, the value kept.
    fn set(&mut self, param: Param, value: &str) {
        self.act(Action::Select(param));
        self.act(Action::StartEdit);
        self.retype(0, value);
        if !matches!(self.app.mode, Mode::Edit { error: Some(_), .. }) {
            self.act(Action::Submit);
        }
        if let Mode::Edit { error: Some(e), .. } = &self.app.mode {
            let e = e.clone();
            self.act(Action::Cancel);
            self.say(&format!(
                "{} stays {} {}: {e}",
                param.symbol(),
                crate::describe::param_value(&self.app.analysis, param),
                param.unit()
            ));
        }
    }

    /// `euler t 3`: Euler's points checked at the time typed (read as a value is read:
    /// 3, 2*pi, 1.5 s), or a clear word on why not, the check time kept.
    fn euler_check(&mut self, text: &str) {
        let typed = text.trim();
        let bare = typed
            .strip_suffix('s')
            .filter(|n| n.trim_end().parse::<f64>().is_ok() || n.ends_with(' '))
            .map_or(typed, str::trim_end);
        let h = self.app.curves.euler(&self.app.analysis).h;
        let latest = crate::model::system::latest_check(h);
        let num = crate::format::num;
        let why = match crate::tui::state::reading(bare) {
            None => format!(
                "could not read \"{}\" as a time in seconds: euler t 3",
                crate::text::sanitize(typed)
            ),
            Some(t) if !(t.is_finite() && t > 0.0) => {
                format!(
                    "the check time is a time after the start, above 0 s, not {}",
                    num(t)
                )
            }
            Some(t) if t > latest * (1.0 + 1e-9) => format!(
                "t = {} s is more than {} steps of h = {} s: at most {} s with this step",
                num(t),
                crate::model::system::MAX_STEPS,
                num(h),
                num(latest)
            ),
            Some(t) => {
                return crate::tui::state::set_euler_check(&mut self.app, t);
            }
        };
        let run = self.app.curves.euler(&self.app.analysis);
        self.say(&format!(
            "Euler's check time stays t = {} s: {why}.",
            num(run.t_check)
        ));
    }

    /// An answer to the lesson's checkpoint (opened first if it is not open).
    fn checkpoint_answer(&mut self, text: &str) {
        if answered(&self.app) {
            return self.say("This checkpoint is answered: checkpoint asks it again.");
        }
        if self.app.mode != Mode::Checkpoint {
            self.act(Action::OpenCheckpoint);
            if self.app.mode != Mode::Checkpoint {
                return;
            }
        }
        match self.open_checkpoint() {
            Some(Ask::Choices(_)) => {
                let t = text.trim().trim_end_matches([')', '.']);
                let mut cs = t.chars();
                match (cs.next(), cs.next()) {
                    (Some(c), None) => self.act(Action::Type(c)),
                    _ => self.say("Answer with one letter: answer b."),
                }
            }
            Some(Ask::Number { .. }) => {
                let typed = self
                    .app
                    .checkpoints
                    .run
                    .as_ref()
                    .map_or(0, |r| r.input.chars().count());
                self.retype(typed, text.trim());
                let refused = self
                    .app
                    .checkpoints
                    .run
                    .as_ref()
                    .is_some_and(|r| r.error.is_some());
                if !refused {
                    self.act(Action::Submit);
                }
            }
            None => {}
        }
    }

    fn figure(&mut self, name: &str) {
        let wanted = name.trim().to_lowercase().replace([' ', '-'], "_");
        let in_lesson = self
            .app
            .current_lesson()
            .map(|l| l.figures.clone())
            .unwrap_or_default();
        let fig = match wanted.parse::<usize>() {
            Ok(n) => in_lesson.get(n.wrapping_sub(1)).copied(),
            Err(_) => Figure::from_name(&wanted),
        };
        let Some(fig) = fig else {
            let shown = crate::text::sanitize(&crate::text::values::cut(name));
            return self.say(&format!(
                "No figure \"{shown}\": the figures are {} (or a number of this lesson's).",
                Figure::names().collect::<Vec<_>>().join(", ")
            ));
        };
        let d = crate::figures::describe(fig, &self.app.analysis, &self.app.curves, Moment::START);
        let text = crate::plain::figure_drawn(&d, self.layout, FIGURE_ROWS);
        self.raw(&text);
    }

    /// The record, which lives on the Practice screen: opened for it, and left again
    /// when it was not open.
    fn record(&mut self) {
        let was = self.app.mode.clone();
        self.enter_practice();
        if let Some(lines) = self.app.practice.as_deref().map(say::record) {
            self.paragraphs(lines);
        }
        if was != Mode::Practice {
            self.act(Action::Cancel);
        }
    }

    fn time(&mut self) {
        match self.app.practice.as_deref().and_then(say::time) {
            Some(line) => self.say(&line),
            None => self.say("No exam round is running: exam 3 10 starts one."),
        }
    }

    /// The lesson as `lesson N --print` writes it, its figures in words, then how to see
    /// its plots and answer its checkpoint here.
    fn print_lesson(&mut self) {
        if let Some((text, after)) = say::lesson(&self.app, self.layout) {
            self.raw(&text);
            self.paragraphs(after);
        }
    }

    /// A message the state left for the student, said once.
    fn status(&mut self) {
        if let Some(s) = self.app.status.take() {
            self.say(&s);
        }
        // A failure to save, said where the student reads, as the screen shows it.
        if let Some(a) = self.app.alert.take() {
            self.say(&a);
        }
    }

    /// Says what the command changed, from what was seen before it.
    fn report(&mut self, before: &Seen) {
        let now_mode = self.app.mode.clone();
        let checkpoint = checkpoint_seen(&self.app);
        let answered_now = checkpoint == Some(true) && before.checkpoint != Some(true);
        // A message first (where the student now is, why nothing happened), unless a
        // checkpoint was just answered: its result comes first then.
        if !answered_now {
            self.status();
        }
        if before.mode == Mode::Practice
            && now_mode != Mode::Practice
            && self.app.lesson == before.lesson
        {
            let title = self
                .app
                .current_lesson()
                .map(|l| l.title.clone())
                .unwrap_or_default();
            self.say(&format!(
                "Back to the lessons: lesson {}, {title} (read prints it).",
                self.app.lesson + 1
            ));
        }
        if self.app.lesson != before.lesson {
            self.print_lesson();
        }
        if answered_now {
            self.paragraphs(say::checkpoint_result(&self.app));
            // Any key lands the change a checkpoint glides in: the wing is final now.
            self.act(Action::Backspace);
            self.print_changes(before, false);
            self.status();
        } else {
            // A new wing, or a new Euler step: the values the lesson writes that moved.
            if self.app.lesson == before.lesson
                && (self.app.analysis.params != before.analysis.params
                    || self.app.curves.euler_step != before.curves.euler_step
                    || self.app.curves.euler_check != before.curves.euler_check)
            {
                self.print_changes(before, true);
            }
            if checkpoint == Some(false) && before.checkpoint != Some(false) {
                self.paragraphs(say::checkpoint_question(&self.app));
            }
            self.checkpoint_error();
        }
        if now_mode == Mode::Practice {
            if before.mode != Mode::Practice {
                self.print_practice_opening();
                self.take_feedback();
            } else {
                self.print_practice_changes(before.practice.as_ref());
            }
        }
    }

    /// What the last change of the wing changed in the lesson: its values (with
    /// `values`) and its paragraphs.
    fn print_changes(&mut self, before: &Seen, values: bool) {
        let Some(lesson) = self.app.current_lesson() else {
            return;
        };
        let changes = lesson.changes(
            (&before.analysis, &before.curves),
            (&self.app.analysis, &self.app.curves),
            say::HEADLINE,
        );
        self.paragraphs(say::changes(&changes, values));
    }

    /// A prediction the checkpoint could not read: said, and the box emptied for the
    /// next one.
    fn checkpoint_error(&mut self) {
        let Some(run) = self
            .app
            .checkpoints
            .run
            .as_ref()
            .filter(|r| r.answered.is_none())
        else {
            return;
        };
        let Some(e) = run.error.clone() else {
            return;
        };
        let typed = run.input.chars().count();
        self.retype(typed, "");
        self.labelled("Can't read that", &e);
    }

    /// On opening Practice: what it is, then the question (or round) on it.
    fn print_practice_opening(&mut self) {
        if let Some(opening) = self.app.practice.as_deref().map(say::practice_opening) {
            self.say(&opening);
        }
        self.take_feedback();
        self.print_item();
    }

    /// The question asked now, the exam round's, or the mark sheet.
    fn print_item(&mut self) {
        if let Some(lines) = self.app.practice.as_deref().map(say::practice_item) {
            self.paragraphs(lines);
        }
    }

    /// The marking's words (or a note), said once.
    fn take_feedback(&mut self) {
        if let Some(f) = self.app.practice.as_mut().and_then(|p| p.feedback.take()) {
            let (line, unreadable) = say::feedback(&f);
            self.unreadable |= unreadable;
            self.say(&line);
        }
    }

    fn print_practice_changes(&mut self, before: Option<&PracticeSeen>) {
        let Some(now) = practice_seen(&self.app) else {
            return;
        };
        let was_running = before.is_some_and(|b| matches!(b.item.2, Some((_, true))));
        let ended = was_running && !self.in_round();
        if ended
            && let Some(r) = self
                .app
                .practice
                .as_ref()
                .and_then(|p| p.exam.as_ref())
                .and_then(|e| e.result())
            && r.timed_out
        {
            self.say("Time is up: the round is marked as it stands.");
        }
        if let Some(b) = before
            && now.item == b.item
            && !now.given.is_empty()
        {
            return self.print_part_changes(b, &now);
        }
        self.take_feedback();
        if let Some(b) = before
            && now.item == b.item
        {
            self.say_new_help(
                b,
                &now,
                "next gives the next question; lesson opens this question's lesson.",
            );
            self.say_abandon_change(b, &now);
            return;
        }
        self.print_item();
    }

    /// What a command changed in a question in parts, the question the same: a part's
    /// marks (and those of later parts marked again on it), its hints and worked
    /// solution, the abandon prompt, and the part answered next, announced.
    /// The hints and the worked solution that came since `b`, then `after` under the
    /// solution (what to type next).
    fn say_new_help(&mut self, b: &PracticeSeen, now: &PracticeSeen, after: &str) {
        if now.hints > b.hints
            && let Some(p) = self.app.practice.as_ref()
        {
            let total = now.hints + p.session.hints_left();
            let new: Vec<(usize, String)> = p.session.hints_shown()[b.hints..]
                .iter()
                .enumerate()
                .map(|(i, h)| (b.hints + i + 1, h.clone()))
                .collect();
            for (i, h) in new {
                self.say(&say::hint(&h, i, total));
            }
        }
        if now.solution
            && !b.solution
            && let Some(sol) = self
                .app
                .practice
                .as_ref()
                .and_then(|p| p.session.solution())
                .map(str::to_string)
        {
            self.solution_text(&sol);
            self.say(after);
        }
    }

    /// The abandon prompt opened or closed since `b`.
    fn say_abandon_change(&mut self, b: &PracticeSeen, now: &PracticeSeen) {
        if now.abandon && !b.abandon {
            self.say("Abandon the round? It is marked as it stands, unanswered questions wrong. Type yes or no.");
        }
        if b.abandon && !now.abandon {
            self.say("The round goes on (time says how long is left).");
        }
    }

    fn print_part_changes(&mut self, b: &PracticeSeen, now: &PracticeSeen) {
        let Some(p) = self.app.practice.as_ref() else {
            return;
        };
        let in_round = p.exam.is_some();
        let labels: Vec<char> = p
            .structured_on_screen()
            .map(|s| s.parts.iter().map(|q| q.label).collect())
            .unwrap_or_default();
        let label = |i: usize| labels.get(i).copied().unwrap_or('?');
        // The part just marked: the one whose answer changed (it may have been chosen
        // by the same line, `(c) …`).
        let marked = (!in_round)
            .then(|| (0..now.given.len()).find(|&i| b.given.get(i) != now.given.get(i)))
            .flatten();
        match self.app.practice.as_mut().and_then(|p| p.feedback.take()) {
            Some(Feedback::Right(f) | Feedback::Wrong(f)) if marked.is_some() => {
                let i = marked.unwrap_or(b.part);
                self.labelled(&format!("Mark, part ({})", label(i)), &f);
            }
            Some(f) => {
                let (line, unreadable) = say::feedback(&f);
                self.unreadable |= unreadable;
                self.say(&line);
            }
            None => {}
        }
        if let Some(i) = marked {
            // Later parts answered already are marked again, following through.
            for (j, (was, is)) in b.codes.iter().zip(&now.codes).enumerate() {
                if j != i && was != is && now.given.get(j).is_some_and(Option::is_some) {
                    self.say(&format!(
                        "Part ({}) marked again on your new ({}): {is}.",
                        label(j),
                        label(i)
                    ));
                }
            }
        }
        if now.part == b.part {
            self.say_new_help(
                b,
                now,
                "part X goes to another part; next gives the next question.",
            );
        }
        self.say_abandon_change(b, now);
        let finished = !in_round
            && self
                .app
                .practice
                .as_ref()
                .is_some_and(|p| p.session.is_finished());
        if marked.is_some() && finished && now.part == b.part {
            if let Some(m) = self
                .app
                .practice
                .as_ref()
                .and_then(|p| p.session.part_marks())
            {
                let (awarded, out_of) = (m.awarded, m.marks);
                self.say(&format!(
                    "Every part answered: {awarded}/{out_of} marks. next gives the next \
                     question; part X answers a part again."
                ));
            }
        } else if now.part != b.part
            && let Some(lines) = self.app.practice.as_deref().map(say::part_now)
        {
            self.paragraphs(lines);
        }
    }

    /// When the session next needs the time, with no line typed: the next whole minute
    /// left in a running exam round, or its end.
    pub fn wake_at(&self) -> Option<Instant> {
        let p = self.app.practice.as_ref()?;
        let round = p.exam.as_ref().filter(|e| e.is_running())?;
        let now = p.clock.now();
        let left = round.remaining(now)?;
        let minutes = minutes_left(left);
        let to_next = left.saturating_sub(std::time::Duration::from_secs(
            60 * minutes.saturating_sub(1),
        ));
        Some(now + to_next)
    }

    /// Time passed: at each whole minute left in a round it is said, and at 0:00 the
    /// round is marked by itself.
    pub fn tick(&mut self) {
        let before = Seen::of(&self.app);
        let Some((round, limit, left)) = self.app.practice.as_ref().and_then(|p| {
            let e = p.exam.as_ref().filter(|e| e.is_running())?;
            Some((p.rounds, e.limit()?, e.remaining(p.clock.now())?))
        }) else {
            return;
        };
        if left.is_zero() {
            self.act(Action::Clock);
            self.report(&before);
            return;
        }
        if self.announced.0 != round {
            self.announced = (round, minutes_left(limit));
        }
        let minutes = minutes_left(left);
        if minutes < self.announced.1 {
            self.announced.1 = minutes;
            self.labelled(
                "Time",
                &format!(
                    "{minutes} minute{} left.",
                    if minutes == 1 { "" } else { "s" }
                ),
            );
        }
    }

    /// Moves a fixed clock on by `by` (a test's clock), stopping at each moment the
    /// session wakes for, as real time would.
    pub fn elapse(&mut self, by: std::time::Duration) {
        let Some(start) = self.app.practice.as_ref().map(|p| p.clock.now()) else {
            return;
        };
        let end = start + by;
        loop {
            let now = self.app.practice.as_ref().map_or(end, |p| p.clock.now());
            match self.wake_at() {
                Some(at) if at <= end => {
                    if let Some(p) = self.app.practice.as_mut() {
                        p.clock.advance(at.saturating_duration_since(now));
                    }
                    self.tick();
                }
                _ => {
                    if let Some(p) = self.app.practice.as_mut() {
                        p.clock.advance(end.saturating_duration_since(now));
                    }
                    return;
                }
            }
        }
    }
}

/// Whole minutes left, counting a started minute (as the clock counts a started
/// second): 4:37 is 5, 4:00 is 4.
fn minutes_left(left: std::time::Duration) -> u64 {
    (left.as_secs() + u64::from(left.subsec_nanos() > 0)).div_ceil(60)
}

/// Whether the first word of `text` is one of `words` (in any case).
fn starts_with_word(text: &str, words: &[&str]) -> bool {
    let first = text.split_whitespace().next().unwrap_or("").to_lowercase();
    words.contains(&first.as_str())
}
