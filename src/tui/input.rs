//! Keys become actions. Nothing past this file sees a raw key.

use super::state::{Action, Mode};
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyModifiers};

/// The action a key asks for in `mode`, if any. Only presses count (not repeats'
/// releases), so a key never acts twice on terminals that report both.
pub fn action_for(mode: &Mode, key: KeyEvent) -> Option<Action> {
    if key.kind == KeyEventKind::Release {
        return None;
    }
    let ctrl = key.modifiers.contains(KeyModifiers::CONTROL);
    let shift = key.modifiers.contains(KeyModifiers::SHIFT);
    let alt = key.modifiers.contains(KeyModifiers::ALT);
    if ctrl && matches!(key.code, KeyCode::Char('c') | KeyCode::Char('C')) {
        return Some(Action::Quit);
    }
    // A shell's Alt keys edit in both input lines, and type nothing.
    if alt && matches!(mode, Mode::Practice | Mode::Edit { .. }) {
        return edit_alt(key.code);
    }
    if let Mode::Practice = mode {
        return practice_action(key.code, ctrl, shift);
    }
    if let Mode::Edit { .. } = mode
        && ctrl
    {
        return edit_ctrl(key.code);
    }
    if ctrl {
        return None;
    }
    match mode {
        Mode::Edit { .. } => match key.code {
            KeyCode::Enter => Some(Action::Submit),
            KeyCode::Esc => Some(Action::Cancel),
            code => edit_plain(code),
        },
        Mode::Checkpoint => match key.code {
            KeyCode::Enter => Some(Action::Submit),
            KeyCode::Esc => Some(Action::Cancel),
            KeyCode::Backspace => Some(Action::Backspace),
            KeyCode::Char(c) if !c.is_control() => Some(Action::Type(c)),
            _ => None,
        },
        Mode::Help | Mode::Command => match key.code {
            KeyCode::Char('q') => Some(Action::Quit),
            KeyCode::Esc | KeyCode::Enter => Some(Action::Cancel),
            KeyCode::Char('?') => Some(Action::ToggleHelp),
            _ => None,
        },
        Mode::Contents { .. } | Mode::Setups { .. } => match key.code {
            KeyCode::Char('q') => Some(Action::Quit),
            KeyCode::Esc => Some(Action::Cancel),
            KeyCode::Enter => Some(Action::Submit),
            KeyCode::Up | KeyCode::Char('k') => Some(Action::CursorUp),
            KeyCode::Down | KeyCode::Char('j') => Some(Action::CursorDown),
            KeyCode::Char('t') if matches!(mode, Mode::Contents { .. }) => {
                Some(Action::OpenContents)
            }
            KeyCode::Char('s') if matches!(mode, Mode::Setups { .. }) => Some(Action::OpenSetups),
            // In the contents digits spell a lesson's number, Enter opens it.
            KeyCode::Char(c) if c.is_ascii_digit() && matches!(mode, Mode::Contents { .. }) => {
                Some(Action::Type(c))
            }
            KeyCode::Backspace if matches!(mode, Mode::Contents { .. }) => Some(Action::Backspace),
            KeyCode::Char(c) => digit_lesson(c),
            _ => None,
        },
        Mode::Practice => None,
        Mode::Normal => match key.code {
            KeyCode::Char('q') => Some(Action::Quit),
            KeyCode::Esc => Some(Action::Cancel),
            KeyCode::Up | KeyCode::Char('k') => Some(Action::SelectPrev),
            KeyCode::Down | KeyCode::Char('j') => Some(Action::SelectNext),
            KeyCode::Left => Some(Action::Step {
                up: false,
                coarse: shift,
            }),
            KeyCode::Right => Some(Action::Step {
                up: true,
                coarse: shift,
            }),
            KeyCode::Char('h') => Some(Action::Step {
                up: false,
                coarse: false,
            }),
            KeyCode::Char('l') => Some(Action::Step {
                up: true,
                coarse: false,
            }),
            KeyCode::Char('H') => Some(Action::Step {
                up: false,
                coarse: true,
            }),
            KeyCode::Char('L') => Some(Action::Step {
                up: true,
                coarse: true,
            }),
            KeyCode::Enter => Some(Action::StartEdit),
            KeyCode::Char('r') => Some(Action::Reset),
            KeyCode::Char('s') => Some(Action::OpenSetups),
            KeyCode::Char('n') => Some(Action::NextLesson),
            KeyCode::Char('p') => Some(Action::PrevLesson),
            KeyCode::PageDown => Some(Action::PageDown),
            KeyCode::PageUp => Some(Action::PageUp),
            KeyCode::Home => Some(Action::Home),
            KeyCode::End => Some(Action::End),
            KeyCode::Char('z') => Some(Action::ToggleFigureSize),
            KeyCode::Char('t') => Some(Action::OpenContents),
            KeyCode::Char(' ') => Some(Action::TogglePlay),
            KeyCode::Char('+') | KeyCode::Char('=') => Some(Action::Faster),
            KeyCode::Char('-') => Some(Action::Slower),
            KeyCode::Char('y') => Some(Action::ShowCommand),
            KeyCode::Char('?') => Some(Action::ToggleHelp),
            KeyCode::Char('[') => Some(Action::ScrollUp),
            KeyCode::Char(']') => Some(Action::ScrollDown),
            KeyCode::Char('f') => Some(Action::NextFigure),
            KeyCode::Char('c') => Some(Action::OpenCheckpoint),
            KeyCode::Char('x') => Some(Action::OpenPractice),
            KeyCode::Char('R') => Some(Action::Resume),
            KeyCode::Char('g') => Some(Action::KeepGhost),
            KeyCode::Char('G') => Some(Action::ClearGhost),
            KeyCode::Char('w') => Some(Action::ToggleSweep),
            KeyCode::Char('W') => Some(Action::SweepRate),
            KeyCode::Char('e') => Some(Action::EulerStep),
            KeyCode::Char('E') => Some(Action::EulerCheck),
            KeyCode::Char(c) => digit_lesson(c),
            _ => None,
        },
    }
}

/// The line-editing keys of a shell, with Ctrl held: the same in the value box and the
/// Practice answer line.
fn edit_ctrl(code: KeyCode) -> Option<Action> {
    match code {
        KeyCode::Char('u') => Some(Action::KillLine),
        KeyCode::Char('k') => Some(Action::KillToEnd),
        KeyCode::Char('w') => Some(Action::KillWord),
        KeyCode::Char('a') => Some(Action::Home),
        KeyCode::Char('e') => Some(Action::End),
        KeyCode::Char('b') => Some(Action::CursorLeft),
        KeyCode::Char('f') => Some(Action::CursorRight),
        KeyCode::Char('h') => Some(Action::Backspace),
        KeyCode::Char('d') => Some(Action::Delete),
        KeyCode::Left => Some(Action::WordLeft),
        KeyCode::Right => Some(Action::WordRight),
        _ => None,
    }
}

/// The line-editing keys of a shell, with Alt held.
fn edit_alt(code: KeyCode) -> Option<Action> {
    match code {
        KeyCode::Char('b') => Some(Action::WordLeft),
        KeyCode::Char('f') => Some(Action::WordRight),
        KeyCode::Char('d') => Some(Action::KillWordForward),
        KeyCode::Backspace => Some(Action::KillWord),
        _ => None,
    }
}

/// The line-editing keys without Ctrl, and text: the same in both boxes.
fn edit_plain(code: KeyCode) -> Option<Action> {
    match code {
        KeyCode::Backspace => Some(Action::Backspace),
        KeyCode::Delete => Some(Action::Delete),
        KeyCode::Left => Some(Action::CursorLeft),
        KeyCode::Right => Some(Action::CursorRight),
        KeyCode::Home => Some(Action::Home),
        KeyCode::End => Some(Action::End),
        KeyCode::Char(c) if !c.is_control() => Some(Action::Type(c)),
        _ => None,
    }
}

/// Keys on the Practice screen: letters are answer text and the answer line edits as the
/// value box does, so commands use Enter, Tab, PgDn, Esc and the Ctrl keys no shell
/// edits with (Ctrl-N, P, R, L: a shell's history and screen; Ctrl-G, O, X).
fn practice_action(code: KeyCode, ctrl: bool, shift: bool) -> Option<Action> {
    if ctrl {
        return match code {
            KeyCode::Char('x') => Some(Action::StartExam),
            KeyCode::Char('g') => Some(Action::WeakestTopic),
            KeyCode::Char('l') => Some(Action::QuestionLesson),
            KeyCode::Char('n') => Some(Action::NextQuestion),
            KeyCode::Char('p') => Some(Action::PrevQuestion),
            KeyCode::Char('r') => Some(Action::Review),
            KeyCode::Char('o') => Some(Action::ToggleRecord),
            // A hint and a worked solution, in a single question and in a question in
            // parts alike (where Tab moves between the parts; in a single question Tab
            // and Shift+Tab give them too).
            KeyCode::Char('t') => Some(Action::ShowHint),
            KeyCode::Char('s') => Some(Action::ShowSolution),
            code => edit_ctrl(code),
        };
    }
    match code {
        KeyCode::Enter => Some(Action::Submit),
        KeyCode::Esc => Some(Action::Cancel),
        KeyCode::Tab => Some(Action::Hint),
        KeyCode::BackTab => Some(Action::RevealSolution),
        KeyCode::Up => Some(Action::ScrollUp),
        KeyCode::Down => Some(Action::ScrollDown),
        KeyCode::PageUp => Some(Action::PageUp),
        KeyCode::PageDown => Some(Action::PageDown),
        // In the exam setup ← → change a value (Shift: by 5); in the answer line they
        // move the cursor, with Shift as without.
        KeyCode::Left | KeyCode::Right if shift => Some(Action::Step {
            up: code == KeyCode::Right,
            coarse: true,
        }),
        code => edit_plain(code),
    }
}

/// 1–9 jump to lessons 1–9 and 0 to lesson 10 (0-based indices 0–9).
fn digit_lesson(c: char) -> Option<Action> {
    match c {
        '1'..='9' => Some(Action::GoLesson(c as usize - '1' as usize)),
        '0' => Some(Action::GoLesson(9)),
        _ => None,
    }
}

/// Every key the tutor knows, for the help overlay: (keys, what they do). Short enough
/// that the whole list fits an 80×24 terminal, one key a row.
pub const KEYS: &[(&str, &str)] = &[
    ("↑ ↓  k j", "choose a parameter"),
    (
        "← →  h l",
        "a fine step (from 900 kg: 10 kg; from 2.646: 0.1)",
    ),
    (
        "Shift+← →  H L",
        "a coarse step (ten fine); steps stop on b_crit, ω0, ω_r",
    ),
    ("Enter", "type a value (3e3, sqrt(7), 2*pi)"),
    ("r  s", "reset to the setup's values; choose a setup"),
    ("n  p", "next, previous lesson"),
    (
        "1–9  0  t",
        "lessons 1–9 and 10; t the contents (a number, Enter)",
    ),
    (
        "PgDn PgUp Home End",
        "lesson text: a page, the top, the end",
    ),
    ("[ ]  wheel", "scroll it a line (the wheel: 3)"),
    (
        "f  z  e  E",
        "next figure; z large or text; e Euler's h, E check time",
    ),
    ("c", "checkpoint: predict, then see (or Enter on Try this)"),
    (
        "Space  + -",
        "play / pause the animation; + - faster, slower",
    ),
    ("g  G", "keep a ghost to compare; G clears it"),
    ("w  W", "sweep ω through ω_r (w again stops); W its rate"),
    ("y", "the command line that opens this screen"),
    ("x", "exam practice (Esc returns)"),
    ("R", "resume where you were last time"),
    ("?  q  Ctrl-C", "this help; quit (Esc only closes a box)"),
];

/// Keys on the Practice screen with a question in parts (outside an exam round).
pub const PARTS_KEYS: &[(&str, &str)] = &[
    ("Enter", "check this part (again: next question)"),
    ("Tab ↑↓", "part (Shift+Tab: back)"),
    ("Ctrl-T", "hint for this part"),
    ("Ctrl-S", "solution of this part (worked)"),
    ("PgUp PgDn", "scroll"),
    ("Ctrl-N", "next question"),
    ("Ctrl-G", "weakest topic next"),
    ("Ctrl-R", "review what is due"),
    ("Ctrl-X", "exam (timed, no hints)"),
    ("Ctrl-L", "lesson behind this part"),
    ("Ctrl-O", "record (shown or hidden)"),
    ("Esc", "lessons"),
];

/// Keys on the Practice screen (outside an exam round).
pub const PRACTICE_KEYS: &[(&str, &str)] = &[
    ("Enter", "check (again: next question)"),
    ("Ctrl-T", "hint (the next step; Tab too)"),
    ("Ctrl-S", "solution (worked; Shift+Tab too)"),
    ("↑↓ PgUp PgDn", "scroll"),
    ("Ctrl-N", "next question"),
    ("Ctrl-G", "weakest topic next"),
    ("Ctrl-R", "review what is due"),
    ("Ctrl-X", "exam (timed, no hints)"),
    ("Ctrl-L", "lesson behind this question"),
    ("Ctrl-O", "record (shown or hidden)"),
    ("Esc", "lessons"),
];
