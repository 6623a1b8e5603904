//! The plain-text subcommands: `lessons`, `lesson N --print`, `plot`, `completions`, `man`.

use super::{Layout, PlotKind};
use crate::cli::{
    Cli, CompletionsArgs, LessonArgs, LessonsArgs, MAX_TEXT_WIDTH, MIN_TEXT_WIDTH, PlotArgs,
    TutorArgs,
};
use crate::model::{Analysis, Curves, Params};
use std::io::{IsTerminal, Write};
use std::process::ExitCode;

/// Width of the text when stdout is not a terminal and no --width was given.
pub const PIPE_WIDTH: usize = 80;

/// The shells `resonance completions` writes scripts for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Shell {
    Bash,
    Zsh,
    Fish,
}

fn print(text: &[u8]) -> ExitCode {
    let mut out = std::io::stdout().lock();
    // A closed pipe (`resonance lesson 1 --print | head`) is not worth a message.
    let _ = out.write_all(text);
    let _ = out.flush();
    ExitCode::SUCCESS
}

/// --width if given; else the terminal's width when stdout is one, else 80.
pub(crate) fn width(flag: Option<u16>) -> usize {
    let cols = match flag {
        Some(w) => w,
        None if std::io::stdout().is_terminal() => ratatui::crossterm::terminal::size()
            .map_or(PIPE_WIDTH as u16, |(w, _)| w)
            .clamp(MIN_TEXT_WIDTH, MAX_TEXT_WIDTH),
        None => PIPE_WIDTH as u16,
    };
    usize::from(cols)
}

fn load(args: &LessonsArgs) -> Result<Vec<crate::lessons::Lesson>, String> {
    crate::app::load_lessons(&TutorArgs {
        lesson: None,
        lessons: args.lessons.clone(),
        ascii: args.ascii,
    })
}

/// `resonance lessons`
pub fn lessons(args: &LessonsArgs) -> Result<ExitCode, String> {
    let lessons = load(args)?;
    Ok(print(super::lesson_list(&lessons, args.ascii).as_bytes()))
}

/// `resonance lesson N --print`, with the parameters already checked.
pub fn lesson(args: &LessonArgs, params: Params) -> Result<ExitCode, String> {
    let lessons = load(&args.tutor)?;
    let index = usize::from(args.number).saturating_sub(1);
    let a = Analysis::new(&params);
    let c = Curves::new(&a);
    let layout = Layout {
        width: width(args.width),
        ascii: args.tutor.ascii,
    };
    match super::lesson(&lessons, index, &a, &c, layout) {
        Some(text) => Ok(print(text.as_bytes())),
        None => Err(out_of_range(args.number, lessons.len())),
    }
}

/// `lesson N` without --print opens the tutor, where a text width means nothing.
pub fn check_tutor_flags(args: &LessonArgs) -> Result<(), String> {
    match args.width {
        Some(w) => Err(format!(
            "'--width {w}' only applies to text: add --print to write lesson {} as plain text",
            args.number
        )),
        None => Ok(()),
    }
}

/// The error for a lesson number past the last lesson.
pub fn out_of_range(number: u16, count: usize) -> String {
    let there = match count {
        1 => "there is 1 lesson".to_string(),
        n => format!("there are {n} lessons, numbered 1 to {n}"),
    };
    format!("invalid value '{number}' for '<N>': {there} (`resonance lessons` lists them)")
}

/// `resonance plot KIND`, with the parameters already checked.
pub fn plot(args: &PlotArgs, params: Params) -> Result<ExitCode, String> {
    let a = Analysis::new(&params);
    let c = Curves::new(&a);
    let cols = width(args.width);
    let text = super::plot(
        args.kind,
        &a,
        &c,
        cols,
        usize::from(args.height),
        args.ascii,
    )
    .map_err(|e| match args.width {
        Some(_) => format!(
            "invalid value '{cols}' for '--width': the {} plot needs at least {} columns",
            plot_name(args.kind),
            e.needed
        ),
        None => format!(
            "the terminal is {cols} columns wide, and the {} plot needs at least {}: widen it, \
             or give --width {}",
            plot_name(args.kind),
            e.needed,
            e.needed
        ),
    })?;
    Ok(print(text.as_bytes()))
}

fn plot_name(kind: PlotKind) -> &'static str {
    match kind {
        PlotKind::Displacement => "displacement",
        PlotKind::Amplitude => "amplitude",
        PlotKind::Phase => "phase",
    }
}

/// `resonance completions SHELL`: the script clap_complete generates from the command line.
pub fn completions(args: &CompletionsArgs) -> ExitCode {
    use clap::CommandFactory;
    let shell = match args.shell {
        Shell::Bash => clap_complete::Shell::Bash,
        Shell::Zsh => clap_complete::Shell::Zsh,
        Shell::Fish => clap_complete::Shell::Fish,
    };
    let mut out = Vec::new();
    clap_complete::generate(shell, &mut Cli::command(), "resonance", &mut out);
    print(&out)
}

/// `resonance man`: the man page clap_mangen renders from the command line.
pub fn man() -> Result<ExitCode, String> {
    use clap::CommandFactory;
    let mut out = Vec::new();
    clap_mangen::Man::new(Cli::command())
        .render(&mut out)
        .map_err(|e| format!("cannot render the man page: {e}"))?;
    Ok(print(&out))
}
