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
    if ctrl && matches!(key.code, KeyCode::Char('c') | KeyCode::Char('C')) {
        return Some(Action::Quit);
    }
    if let Mode::Practice = mode {
        return practice_action(key.code, ctrl, shift);
    }
    if ctrl {
        return None;
    }
    match mode {
        Mode::Edit { .. } => match key.code {
            KeyCode::Enter => Some(Action::Submit),
            KeyCode::Esc => Some(Action::Cancel),
            KeyCode::Backspace => Some(Action::Backspace),
            KeyCode::Char(c) if !c.is_control() => Some(Action::Type(c)),
            _ => None,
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
            KeyCode::Char('n') | KeyCode::PageDown => Some(Action::NextLesson),
            KeyCode::Char('p') | KeyCode::PageUp => Some(Action::PrevLesson),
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
            KeyCode::Char(c) => digit_lesson(c),
            _ => None,
        },
    }
}

/// Keys on the Practice screen: letters are answer text, so commands use Enter, Tab,
/// PgDn, Esc and Ctrl.
fn practice_action(code: KeyCode, ctrl: bool, shift: bool) -> Option<Action> {
    if ctrl {
        return match code {
            KeyCode::Char('e') => Some(Action::StartExam),
            KeyCode::Char('w') => Some(Action::WeakestTopic),
            KeyCode::Char('l') => Some(Action::QuestionLesson),
            KeyCode::Char('n') => Some(Action::NextQuestion),
            KeyCode::Char('p') => Some(Action::PrevQuestion),
            KeyCode::Char('r') => Some(Action::Review),
            KeyCode::Char('t') => Some(Action::ToggleRecord),
            _ => None,
        };
    }
    match code {
        KeyCode::Enter => Some(Action::Submit),
        KeyCode::Esc => Some(Action::Cancel),
        KeyCode::Backspace => Some(Action::Backspace),
        KeyCode::Tab => Some(Action::Hint),
        KeyCode::BackTab => Some(Action::RevealSolution),
        KeyCode::Up => Some(Action::ScrollUp),
        KeyCode::Down => Some(Action::ScrollDown),
        KeyCode::PageUp => Some(Action::PageUp),
        KeyCode::PageDown => Some(Action::PageDown),
        KeyCode::Left | KeyCode::Right => Some(Action::Step {
            up: code == KeyCode::Right,
            coarse: shift,
        }),
        KeyCode::Char(c) if !c.is_control() => Some(Action::Type(c)),
        _ => None,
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

/// Every key the tutor knows, for the help overlay and the footer: (keys, what they do).
pub const KEYS: &[(&str, &str)] = &[
    ("↑ ↓  k j", "choose a parameter"),
    ("← →  h l", "change it a fine step"),
    ("Shift+← →  H L", "change it a coarse step"),
    ("Enter", "type an exact value (Esc cancels)"),
    ("r", "reset to the setup's values"),
    ("s", "choose a setup"),
    ("n PgDn / p PgUp", "next / previous lesson"),
    ("1–9, 0", "jump to lesson 1–9, 10"),
    ("t", "table of contents"),
    ("[ ]", "scroll the lesson text"),
    ("f", "next figure of this lesson"),
    ("c", "checkpoint: predict, then see it happen"),
    ("Space", "play / pause the animation"),
    ("+ -", "animation faster / slower"),
    ("y", "show the command line for this setup"),
    ("x", "practice exam questions (Esc returns)"),
    ("R", "resume the lesson you were on last time"),
    ("?", "this help"),
    ("q  Ctrl-C  Esc", "quit (Esc closes an overlay first)"),
];

/// Keys on the Practice screen (outside an exam round).
pub const PRACTICE_KEYS: &[(&str, &str)] = &[
    ("Enter", "check (again: next question)"),
    ("Tab", "hint (the next step)"),
    ("Shift+Tab", "solution (worked)"),
    ("↑↓ PgUp PgDn", "scroll"),
    ("Ctrl-N", "next question"),
    ("Ctrl-W", "weakest topic next"),
    ("Ctrl-R", "review what is due"),
    ("Ctrl-E", "exam (timed, no hints)"),
    ("Ctrl-L", "lesson behind this question"),
    ("Ctrl-T", "record (shown or hidden)"),
    ("Esc", "lessons"),
];
