//! What the line mode says, as paragraphs from the state: each a line of text to be
//! wrapped, most starting with the label a screen reader announces ("Mark: right").
//! Nothing here changes the state or writes; `session` decides when each is said.

use crate::figures::{Figure, Moment, Picture};
use crate::lessons::{Changes, Field, checkpoint::Ask};
use crate::plain::{Form, Layout};
use crate::practice::exam::ExamMark;
use crate::practice::{Item, StructuredQuestion};
use crate::tui::App;
use crate::tui::practice::{Feedback, Practice};
use crate::tui::words::{self, Happened};

/// The values reported after every change, whatever the lesson writes: the parameters
/// and what they decide first (the damping case, the frequencies, the response).
pub const HEADLINE: &[Field] = &[
    Field::Mass,
    Field::Stiffness,
    Field::Damping,
    Field::Force,
    Field::Omega,
    Field::X0,
    Field::V0,
    Field::Case,
    Field::P,
    Field::Omega0,
    Field::OmegaR,
    Field::Zeta,
    Field::Amplitude,
    Field::Phi,
];

/// A value longer than this is reported as its new form only, not old → new.
const SHORT_VALUE: usize = 24;

/// A figure's name as `figure NAME` takes it.
pub fn figure_name(f: Figure) -> &'static str {
    Figure::names()
        .find(|n| Figure::from_name(n) == Some(f))
        .unwrap_or("")
}

/// The lesson on screen as `lesson N --print` writes it, its figures in words (already
/// wrapped), then paragraphs on how to see its plots and answer its checkpoint here.
pub fn lesson(app: &App, layout: Layout) -> Option<(String, Vec<String>)> {
    let text = crate::plain::lesson_in(
        &app.lessons,
        app.lesson,
        &app.analysis,
        &app.curves,
        layout,
        Form::Words,
    )?;
    let lesson = app.current_lesson()?;
    // The figures that are plots, which `figure NAME` draws; a drawing's words are all
    // there is to it here.
    let plots: Vec<&str> = lesson
        .figures
        .iter()
        .filter(|&&f| {
            let d = crate::figures::describe(f, &app.analysis, &app.curves, Moment::START);
            matches!(d.picture, Picture::Plot(_))
        })
        .map(|&f| figure_name(f))
        .collect();
    let mut after = Vec::new();
    match &plots[..] {
        [] => {}
        [one] => after.push(format!("figure {one} draws its plot as text.")),
        [first, rest @ ..] => after.push(format!(
            "figure {first} draws its plot as text (so does figure {}).",
            rest.join(", figure ")
        )),
    }
    if lesson.try_this.is_some() {
        // "Try this" is written for the keys of the full screen.
        after.push(
            "To try it here, the keys are commands: set P V or step P + change a value,              setup NAME chooses a wing, figure NAME draws a plot."
                .to_string(),
        );
    }
    if lesson.checkpoint.is_some() {
        after.push("This lesson has a checkpoint: checkpoint asks it.".to_string());
    }
    Some((text, after))
}

/// "A: 0.3536 → 0.3333 m", "ω_r: 2.646 s⁻¹ → none", "damping case: underdamped →
/// critically damped"; a long value (a formula, a sentence) as its new form only.
pub fn change(field: Field, old: &str, new: &str) -> String {
    let unit = field.unit();
    let with = |v: &str| match unit {
        _ if unit.is_empty() || v == "none" => v.to_string(),
        "°" => format!("{v}°"),
        _ => format!("{v} {unit}"),
    };
    if old.chars().count() > SHORT_VALUE || new.chars().count() > SHORT_VALUE {
        return format!("{}, now: {}", field.label(), with(new));
    }
    if old != "none" && new != "none" {
        format!("{}: {old} → {}", field.label(), with(new))
    } else {
        format!("{}: {} → {}", field.label(), with(old), with(new))
    }
}

/// What a change did to the lesson: each value (with `values`), then each paragraph
/// that came (the first of an entry labelled) and each that went.
pub fn changes(c: &Changes, values: bool) -> Vec<String> {
    let mut out = Vec::new();
    if values {
        out.extend(c.values.iter().map(|(f, old, new)| change(*f, old, new)));
    }
    for block in &c.shown {
        for (i, para) in block.iter().enumerate() {
            out.push(if i == 0 {
                format!("Now in the lesson: {para}")
            } else {
                para.clone()
            });
        }
    }
    for opening in &c.hidden {
        out.push(format!(
            "No longer in the lesson: the paragraph “{opening}”."
        ));
    }
    out
}

/// Every lesson, one a line, this one marked.
pub fn contents(app: &App) -> Vec<String> {
    app.lessons
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let here = if i == app.lesson {
                " (you are here)"
            } else {
                ""
            };
            format!("Lesson {}: {}{here}", i + 1, l.title)
        })
        .collect()
}

/// The lesson's figures by number and name, and every figure `figure` draws.
pub fn figures(app: &App) -> Vec<String> {
    let list: Vec<String> = app
        .current_lesson()
        .map(|l| {
            l.figures
                .iter()
                .enumerate()
                .map(|(i, f)| format!("{} {} ({})", i + 1, figure_name(*f), f.title()))
                .collect()
        })
        .unwrap_or_default();
    let every = Figure::names().collect::<Vec<_>>().join(", ");
    vec![
        if list.is_empty() {
            "This lesson has no figure.".to_string()
        } else {
            format!("This lesson's figures: {}.", list.join("; "))
        },
        format!("figure NAME (or its number) draws one as text; every figure: {every}."),
    ]
}

/// The checkpoint open on `app`, asked: the question, its choices, how to answer.
pub fn checkpoint_question(app: &App) -> Vec<String> {
    let Some(run) = &app.checkpoints.run else {
        return Vec::new();
    };
    let Some(cp) = app
        .lessons
        .get(run.lesson)
        .and_then(|l| l.checkpoint.as_ref())
    else {
        return Vec::new();
    };
    let (question, choices) = cp.asked(&app.analysis, &app.curves);
    let how = match &cp.ask {
        Ask::Choices(_) => format!(
            "Answer with a letter, a to {}: answer b, or the letter alone.",
            crate::lessons::checkpoint::letter(choices.len().saturating_sub(1))
        ),
        Ask::Number { .. } => "Answer with a number (read as Practice reads answers): \
                               answer 0.33, or the number alone."
            .to_string(),
    };
    let mut out = vec![format!("Checkpoint: {question}")];
    out.extend(choices);
    out.push(how);
    out
}

/// The checkpoint's answer on `app`, marked: the shared words under labels.
pub fn checkpoint_result(app: &App) -> Vec<String> {
    let Some(run) = &app.checkpoints.run else {
        return Vec::new();
    };
    let (Some(lesson), Some(done)) = (app.lessons.get(run.lesson), &run.answered) else {
        return Vec::new();
    };
    let Some(w) = words::checkpoint_words(lesson, done, &app.analysis, &app.curves) else {
        return Vec::new();
    };
    let mut out = vec![
        format!("You predicted: {}", w.given),
        format!("Mark: {}", w.mark),
    ];
    if let Some(answer) = &w.answer {
        out.push(format!("The answer: {answer}"));
    }
    match &w.happened {
        Happened::Refused(e) => out.push(format!("No change made: {e}")),
        Happened::Told(change) => out.push(change.clone()),
        Happened::Watched(what) => out.push(format!("What happened: {}.", what.join("; "))),
        Happened::Nothing => {}
    }
    out.push(w.explain.clone());
    out.extend(w.misconception.clone());
    out.extend(w.see.clone());
    if !w.first {
        out.push(words::FIRST_ANSWER_KEPT.to_string());
    }
    if done.after != done.before {
        out.push("undo puts the values back as they were.".to_string());
    }
    out
}

/// On opening Practice: what it is, its seed, where answers go.
pub fn practice_opening(p: &Practice) -> String {
    let seed = p.session.seed();
    let saved = match p.store.path() {
        Some(path) => format!("answers are saved to {}", path.display()),
        None => "answers are kept for this session only".to_string(),
    };
    format!(
        "Practice: exam questions on fresh numbers (seed {seed}: resonance practice --seed \
         {seed} asks them again); {saved}. help lists what you can type, lessons goes back."
    )
}

fn answer_as(form: &str) -> String {
    format!(
        "Answer: type {form}. {}",
        crate::practice::question::tolerance_sentence()
    )
}

/// "2 marks", "1 mark".
fn marks(n: u32) -> String {
    format!("{n} mark{}", if n == 1 { "" } else { "s" })
}

/// One question of a marked round: its number and topic, its mark; a question in parts
/// (`item`) part by part, each with what was given, the key and the marking's words.
fn marked(m: &ExamMark, item: Option<&Item>, i: usize, n: usize) -> Vec<String> {
    if let (Some(sm), Some(Item::Structured(s))) = (&m.parts, item) {
        let mut out = vec![
            format!("Question {} of {n} ({}):", i + 1, m.topic.label()),
            format!("Mark: {}/{} marks.", m.awarded, m.marks),
        ];
        for (part, pm) in s.parts.iter().zip(&sm.parts) {
            let given = match &pm.given {
                Some(g) => format!("you gave {g}"),
                None => "no answer".to_string(),
            };
            out.push(format!(
                "Part ({}) [{}]: {}/{}, {}; the answer is {}.",
                part.label,
                marks(part.marks()),
                pm.awarded,
                pm.marks,
                given,
                part.key
            ));
            // A part left blank needs no more words than "no answer".
            if pm.given.is_some() {
                out.push(pm.feedback.clone());
            }
        }
        return out;
    }
    let w = words::mark_words(m);
    let mut out = vec![
        format!("Question {} of {n} ({}):", i + 1, m.topic.label()),
        format!(
            "Mark: {}. {}; the answer is {}.",
            w.verdict,
            words::capitalised(&w.given),
            m.answer
        ),
    ];
    out.extend(w.misconception);
    out.extend(w.why);
    out
}

/// What Practice asks now: the question (with the hints shown), the exam round's
/// question, or the mark sheet.
pub fn practice_item(p: &Practice) -> Vec<String> {
    let mut out = Vec::new();
    match &p.exam {
        Some(round) if round.is_running() => {
            if round.answered() == 0 && round.position() == 0 {
                out.push(format!(
                    "Exam round: {} The clock runs: time says how long is left, and each \
                     whole minute left is said.",
                    words::round_terms(round)
                ));
            }
            let item = round.current_item();
            let number = format!("Question {} of {}", round.position() + 1, round.len());
            if let Item::Structured(s) = item {
                out.extend(structured(s, &number));
                out.extend(part_now(p));
                return out;
            }
            let q = round.current();
            out.push(format!(
                "{number} ({}): {}",
                words::question_heading(item, round.part()),
                q.prompt
            ));
            if let Some(given) = round.part_answer(round.position(), round.part()) {
                out.push(format!(
                    "Your answer so far: {given} (a new answer replaces it)."
                ));
            }
            out.push(answer_as(&words::answer_form(item, round.part())));
        }
        Some(round) => {
            if let Some(result) = round.result() {
                out.push(format!("Exam round marked: {}.", result.summary()));
                let n = result.marks.len();
                for (i, m) in result.marks.iter().enumerate() {
                    out.extend(marked(m, round.items().get(i), i, n));
                }
                out.push(
                    "solution N gives question N's worked solution; next goes back to practice."
                        .to_string(),
                );
            }
        }
        None => {
            let review = if p.review { ", review" } else { "" };
            if let Item::Structured(s) = p.session.item() {
                out.extend(structured(
                    s,
                    &format!("Question {}{review}", p.session.number()),
                ));
                out.extend(part_now(p));
                return out;
            }
            let q = p.session.current();
            out.push(format!(
                "Question {} ({}{review}): {}",
                p.session.number(),
                words::question_heading(p.session.item(), p.session.part()),
                q.prompt
            ));
            let shown = p.session.hints_shown();
            let total = shown.len() + p.session.hints_left();
            for (i, h) in shown.iter().enumerate() {
                out.push(hint(h, i + 1, total));
            }
            if p.session.solution().is_none() {
                out.push(answer_as(&words::answer_form(
                    p.session.item(),
                    p.session.part(),
                )));
                if p.session.hints_left() > 0 {
                    out.push(format!(
                        "Stuck? hint gives one ({} left).",
                        p.session.hints_left()
                    ));
                }
            }
        }
    }
    out
}

/// A question in parts set out: "Question 2 (in parts: …, 12 marks): the stem", then
/// every part with its marks, as a paper lists them, and how to move between them.
fn structured(s: &StructuredQuestion, number: &str) -> Vec<String> {
    let mut out = vec![format!(
        "{number} ({}, parts {}, {}): {}",
        s.topic.label(),
        s.labels(),
        marks(s.marks()),
        s.stem
    )];
    for part in &s.parts {
        out.push(format!(
            "({}) {} [{}]",
            part.label,
            part.prompt,
            marks(part.marks())
        ));
    }
    out.push(
        "Answer the parts in any order: part b goes to part (b), and (b) before an answer \
         answers that part at once; an answer alone answers the part announced last."
            .to_string(),
    );
    out
}

/// The part of the question in parts on `p` that is answered now, as it becomes so:
/// "Part (b) [4 marks]: …", its answer so far, how to type its answer, and in practice
/// its hints shown and how many are left. Empty when no question in parts is on screen.
pub fn part_now(p: &Practice) -> Vec<String> {
    let Some(s) = p.structured_on_screen() else {
        return Vec::new();
    };
    let i = p.focus();
    let Some(part) = s.parts.get(i) else {
        return Vec::new();
    };
    let mut out = vec![format!(
        "Part ({}) [{}]: {}",
        part.label,
        marks(part.marks()),
        part.prompt
    )];
    match &p.exam {
        Some(round) => {
            if let Some(given) = round.part_answer(round.position(), i) {
                out.push(format!(
                    "Your answer so far: {given} (a new answer replaces it)."
                ));
            }
            out.push(answer_as(&part.form));
        }
        None => {
            if let (Some(given), Some(pm)) = (
                p.session.part_answer(i),
                p.session.part_marks().and_then(|m| m.parts.get(i)),
            ) {
                out.push(format!(
                    "Your answer so far: {given}, marked {} ({}/{}); a new answer is marked again.",
                    pm.codes_line(),
                    pm.awarded,
                    pm.marks
                ));
            }
            let shown = p.session.hints_shown();
            let total = p.session.current().hints.len();
            for (k, h) in shown.iter().enumerate() {
                out.push(hint(h, k + 1, total));
            }
            if let Some(sol) = p.session.solution() {
                out.extend(solution(sol));
            }
            // A part can be answered again after its worked solution.
            out.push(answer_as(&part.form));
            if p.session.solution().is_none() && p.session.hints_left() > 0 {
                out.push(format!(
                    "Stuck? hint gives one for this part ({} left).",
                    p.session.hints_left()
                ));
            }
        }
    }
    out
}

/// Question `i` (0-based) of a marked round of `n`: its prompt, its mark, its worked
/// solution.
pub fn sheet_solution(m: &ExamMark, item: Option<&Item>, i: usize, n: usize) -> Vec<String> {
    let mut out = marked(m, item, i, n);
    out[0] = format!(
        "Question {} of {n} ({}): {}",
        i + 1,
        m.topic.label(),
        m.prompt
    );
    out.extend(solution(&m.solution));
    out
}

/// Hint `i` of `total`: "Hint: … (1 of 3)".
pub fn hint(text: &str, i: usize, total: usize) -> String {
    format!("Hint: {text} ({i} of {total})")
}

/// A worked solution, a step a line, the first labelled.
pub fn solution(text: &str) -> Vec<String> {
    text.split('\n')
        .enumerate()
        .map(|(i, step)| {
            if i == 0 {
                format!("Solution: {step}")
            } else {
                step.to_string()
            }
        })
        .collect()
}

/// The marking's words, or a note, under its label; and whether the answer could not
/// be read as one.
pub fn feedback(f: &Feedback) -> (String, bool) {
    match f {
        Feedback::Right(s) => (format!("Mark: right. {s}"), false),
        Feedback::Wrong(s) => (format!("Mark: wrong. {s}"), false),
        Feedback::Unreadable(s) => (format!("Can't read that (not counted): {s}"), true),
        Feedback::Note(s) => (format!("Note: {s}"), false),
    }
}

/// The record: each topic tried, then the notes the Practice screen shows under it.
pub fn record(p: &Practice) -> Vec<String> {
    let mut out = vec!["Your record:".to_string()];
    let standings = p.store.standings(p.clock.wall());
    let tried: Vec<String> = standings
        .iter()
        .filter(|s| s.tried)
        .map(|s| {
            format!(
                "{}: {} tried, {} right first time, mastery {} of 100 ({}).",
                s.topic.label(),
                s.attempts,
                s.right_first_time,
                s.mastery,
                s.level()
            )
        })
        .collect();
    if tried.is_empty() {
        out.push("Nothing tried yet.".to_string());
    } else {
        out.extend(tried);
        out.push(crate::practice::records::schedule::SCALE.to_string());
    }
    out.extend(
        words::record_notes(p)
            .into_iter()
            .map(|(_, note)| format!("{note}.")),
    );
    out
}

/// The time left in the running round, where it stands; None outside a round.
pub fn time(p: &Practice) -> Option<String> {
    let e = p.exam.as_ref().filter(|e| e.is_running())?;
    let left = e.remaining(p.clock.now()).map(words::clock)?;
    Some(format!(
        "Time: {left} left; question {} of {}, {} answered.",
        e.position() + 1,
        e.len(),
        e.answered()
    ))
}
