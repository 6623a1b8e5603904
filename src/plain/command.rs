//! The plain-text subcommands: `lessons`, `lesson N --print`, `plot`, `completions`, `man`.

//!
//! Each takes the values its flags gave (the command line itself is `cli`'s, above this
//! module), so nothing here reaches up to the parser.

use super::{Layout, PlotKind};
use crate::model::{Analysis, Curves, Params};
use std::io::Write;
use std::path::Path;
use std::process::ExitCode;

pub use crate::text::{MAX_TEXT_WIDTH, MIN_TEXT_WIDTH, PIPE_WIDTH};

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

use crate::text::output_width as width;

/// `resonance lessons [--lessons DIR] [--ascii]`
pub fn lessons(dir: Option<&Path>, ascii: bool) -> Result<ExitCode, String> {
    let lessons = crate::lessons::load(dir)?;
    Ok(print(super::lesson_list(&lessons, ascii).as_bytes()))
}

/// `resonance lesson N --print [--width W]`, with the parameters already checked.
pub fn lesson(
    number: u16,
    width_flag: Option<u16>,
    dir: Option<&Path>,
    ascii: bool,
    params: Params,
) -> Result<ExitCode, String> {
    let lessons = crate::lessons::load(dir)?;
    let index = usize::from(number).saturating_sub(1);
    let a = Analysis::new(&params);
    let c = Curves::new(&a);
    let layout = Layout {
        width: width(width_flag),
        ascii,
    };
    match super::lesson(&lessons, index, &a, &c, layout) {
        Some(text) => Ok(print(text.as_bytes())),
        None => Err(out_of_range(number, lessons.len())),
    }
}

/// `lesson N` without --print opens the tutor, where a text width means nothing.
pub fn check_tutor_flags(number: u16, width: Option<u16>) -> Result<(), String> {
    match width {
        Some(w) => Err(format!(
            "'--width {w}' only applies to text: add --print to write lesson {number} as plain text"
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

/// `resonance plot KIND [--width W] [--height H] [--ascii]`, with the parameters
/// already checked.
pub fn plot(
    kind: PlotKind,
    width_flag: Option<u16>,
    height: u16,
    ascii: bool,
    params: Params,
) -> Result<ExitCode, String> {
    let a = Analysis::new(&params);
    let c = Curves::new(&a);
    let cols = width(width_flag);
    let text = super::plot(kind, &a, &c, cols, usize::from(height), ascii).map_err(|e| {
        match width_flag {
            Some(_) => format!(
                "invalid value '{cols}' for '--width': the {} plot needs at least {} columns",
                plot_name(kind),
                e.needed
            ),
            None => format!(
                "the terminal is {cols} columns wide, and the {} plot needs at least {}: widen it, \
             or give --width {}",
                plot_name(kind),
                e.needed,
                e.needed
            ),
        }
    })?;
    Ok(print(text.as_bytes()))
}

fn plot_name(kind: PlotKind) -> &'static str {
    match kind {
        PlotKind::Displacement => "displacement",
        PlotKind::Amplitude => "amplitude",
        PlotKind::Phase => "phase",
        PlotKind::Wings => "wings",
        PlotKind::Bode => "bode",
        PlotKind::Power => "power",
        PlotKind::PhasePlane => "phase-plane",
    }
}

/// `resonance completions SHELL`: the script clap_complete generates from the command
/// line `cli`.
pub fn completions(shell: Shell, mut cli: clap::Command) -> ExitCode {
    let shell = match shell {
        Shell::Bash => clap_complete::Shell::Bash,
        Shell::Zsh => clap_complete::Shell::Zsh,
        Shell::Fish => clap_complete::Shell::Fish,
    };
    let mut out = Vec::new();
    clap_complete::generate(shell, &mut cli, "resonance", &mut out);
    print(&out)
}

/// `resonance man`: the man page clap_mangen renders from the command line `cli`, with a
/// synopsis that names each flag's value (`--mass <KG>`), which clap_mangen leaves out.
pub fn man(cli: clap::Command) -> Result<ExitCode, String> {
    let mut cli = cli;
    cli.build();
    let synopsis = synopsis(&cli);
    let mut out = Vec::new();
    clap_mangen::Man::new(cli)
        .render(&mut out)
        .map_err(|e| format!("cannot render the man page: {e}"))?;
    let page = String::from_utf8_lossy(&out);
    let mut lines: Vec<&str> = page.lines().collect();
    if let Some(i) = lines.iter().position(|l| *l == ".SH SYNOPSIS")
        && i + 1 < lines.len()
    {
        lines[i + 1] = &synopsis;
    }
    let mut text = lines.join("\n");
    text.push('\n');
    Ok(print(text.as_bytes()))
}

/// The synopsis line in roff: every flag in brackets with its value's name in italics.
fn synopsis(cmd: &clap::Command) -> String {
    let esc = |s: &str| s.replace('-', "\\-");
    let mut parts = vec![format!("\\fB{}\\fR", esc(cmd.get_name()))];
    for arg in cmd.get_arguments().filter(|a| !a.is_hide_set()) {
        let values = || {
            arg.get_value_names()
                .map(|names| {
                    names
                        .iter()
                        .map(|n| format!("\\fI<{}>\\fR", esc(n)))
                        .collect::<Vec<_>>()
                        .join(" ")
                })
                .unwrap_or_else(|| format!("\\fI<{}>\\fR", esc(arg.get_id().as_str())))
        };
        if arg.is_positional() {
            parts.push(values());
            continue;
        }
        let flag = match (arg.get_short(), arg.get_long()) {
            (Some(s), Some(l)) => format!("\\fB\\-{s}\\fR|\\fB\\-\\-{}\\fR", esc(l)),
            (None, Some(l)) => format!("\\fB\\-\\-{}\\fR", esc(l)),
            (Some(s), None) => format!("\\fB\\-{s}\\fR"),
            (None, None) => continue,
        };
        if arg.get_action().takes_values() {
            parts.push(format!("[{flag} {}]", values()));
        } else {
            parts.push(format!("[{flag}]"));
        }
    }
    if cmd.has_subcommands() {
        parts.push("[\\fIsubcommand\\fR]".to_string());
    }
    parts.join(" ")
}
