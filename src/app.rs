//! From a parsed command line to output and an exit code.

use crate::cli::{Cli, Command, TutorArgs};
use crate::model::{Analysis, Params};
use crate::solve;
use crate::tui::{App, Look};
use std::io::IsTerminal;
use std::io::Write;
use std::process::ExitCode;

/// Exit status for bad flags or values.
pub const USAGE_ERROR: u8 = 2;

/// Parses `args`, runs what they ask for, and says how the process should exit.
pub fn main_with_args(args: impl IntoIterator<Item = std::ffi::OsString>) -> ExitCode {
    use clap::Parser;
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => return clap_error(e),
    };
    match run(cli) {
        Ok(code) => code,
        Err(message) => {
            // Messages may quote file names and file text: no control characters reach
            // the terminal.
            eprintln!("error: {}", crate::text::sanitize(&message));
            ExitCode::from(USAGE_ERROR)
        }
    }
}

/// Help and version go to stdout with status 0; every other clap error becomes one line
/// on stderr (the first line clap wrote, which names the flag) and status 2.
fn clap_error(e: clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = e.print();
            ExitCode::SUCCESS
        }
        _ => {
            eprintln!("{}", one_line(&e));
            ExitCode::from(USAGE_ERROR)
        }
    }
}

/// Longest error line written for a bad command line, in characters.
pub const MAX_ERROR_LINE: usize = 200;

/// A clap error as one line: its first paragraph joined (so "the following required
/// arguments were not provided: <N>" keeps the argument's name), the value it quotes cut
/// to a readable length and made safe for the terminal, and the whole line bounded.
fn one_line(e: &clap::Error) -> String {
    use clap::error::{ContextKind, ContextValue};
    let text = e.render().to_string();
    let mut line = text
        .lines()
        .take_while(|l| !l.trim().is_empty())
        .map(str::trim)
        .collect::<Vec<_>>()
        .join(" ");
    if let Some(ContextValue::String(value)) = e.get(ContextKind::InvalidValue) {
        line = line.replacen(
            &format!("'{value}'"),
            &format!("'{}'", crate::cli::values::cut(value)),
            1,
        );
    }
    let line = crate::text::sanitize(&line);
    if line.chars().count() <= MAX_ERROR_LINE {
        return line;
    }
    let mut short: String = line.chars().take(MAX_ERROR_LINE - 1).collect();
    short.push('…');
    short
}

fn print(text: &str) -> ExitCode {
    let mut out = std::io::stdout().lock();
    // A closed pipe (`resonance solve | head`) is not an error worth a message.
    let _ = out.write_all(text.as_bytes());
    let _ = out.flush();
    ExitCode::SUCCESS
}

fn run(cli: Cli) -> Result<ExitCode, String> {
    match cli.command {
        Some(Command::Practice(args)) => crate::practice::command::run(&args),
        Some(Command::Lessons(args)) => crate::plain::command::lessons(&args),
        Some(Command::Lesson(args)) => {
            let params = args.params.resolve()?;
            if args.print {
                return crate::plain::command::lesson(&args, params);
            }
            crate::plain::command::check_tutor_flags(&args)?;
            let tutor_args = TutorArgs {
                lesson: Some(args.number),
                lessons: args.tutor.lessons.clone(),
                ascii: args.tutor.ascii,
            };
            tutor(&tutor_args, params, crate::plain::command::out_of_range)
        }
        Some(Command::Plot(args)) => {
            let params = args.params.resolve()?;
            crate::plain::command::plot(&args, params)
        }
        Some(Command::Completions(args)) => Ok(crate::plain::command::completions(&args)),
        Some(Command::Man) => crate::plain::command::man(),
        Some(Command::Solve(args)) => {
            let params = args.params.resolve()?;
            let analysis = Analysis::new(&params);
            if args.json {
                Ok(print(&format!("{}\n", solve::json(&analysis, &args.at))))
            } else {
                Ok(print(&crate::text::typeset(&solve::human(
                    &analysis, &args.at,
                ))))
            }
        }
        None => {
            let params = cli.params.resolve()?;
            tutor(&cli.tutor, params, |n, count| {
                format!("invalid value '{n}' for '--lesson': there are {count} lessons")
            })
        }
    }
}

/// Exit status when the tutor cannot start or its terminal fails — among them "needs a
/// terminal" (stdin or stdout is not one, or TERM=dumb), for the tutor and the Practice
/// screen alike.
pub const RUNTIME_ERROR: u8 = 1;

/// When the full-screen `screen` cannot open here, says why on stderr with what to run
/// `instead`, and returns the exit status ([`RUNTIME_ERROR`]).
pub fn cannot_open(screen: &str, instead: &str) -> Option<ExitCode> {
    let why = if !std::io::stdout().is_terminal() || !std::io::stdin().is_terminal() {
        format!("{screen} needs a terminal")
    } else if std::env::var_os("TERM").is_some_and(|t| t == "dumb") {
        format!("{screen} needs a terminal that can move the cursor, and TERM=dumb cannot")
    } else {
        return None;
    };
    eprintln!("error: {why}; {instead}");
    Some(ExitCode::from(RUNTIME_ERROR))
}

/// The lessons the tutor and the text outputs use: a teacher's folder, or the built-in set.
pub fn load_lessons(tutor: &TutorArgs) -> Result<Vec<crate::lessons::Lesson>, String> {
    match &tutor.lessons {
        Some(dir) => crate::lessons::load_dir(dir),
        None => crate::lessons::builtin(),
    }
    .map_err(|e| format!("cannot load the lessons: {e}"))
}

/// The look the environment asks for: `--ascii`, and NO_COLOR (any non-empty value).
/// How the command y shows starts: `cargo run --` (with the profile) when the tutor was
/// started by `cargo run`, which sets CARGO for what it runs and builds into
/// target/<profile>/; otherwise the name the program was started by (the last part of
/// argv[0], as a shell finds it on PATH), and `resonance` if there is none.
fn program_name() -> String {
    let arg0 = std::env::args_os().next().map(std::path::PathBuf::from);
    let profile = arg0.as_ref().and_then(|p| p.parent()).and_then(|dir| {
        let under_target = dir.parent()?.file_name()? == "target";
        under_target.then(|| dir.file_name()?.to_str().map(str::to_string))?
    });
    if std::env::var_os("CARGO").is_some()
        && let Some(profile) = profile
    {
        return match profile.as_str() {
            "debug" => "cargo run --".to_string(),
            "release" => "cargo run --release --".to_string(),
            other => format!("cargo run --profile {other} --"),
        };
    }
    arg0.as_ref()
        .and_then(|p| p.file_name())
        .and_then(|n| n.to_str())
        .filter(|n| {
            !n.is_empty()
                && n.chars()
                    .all(|c| c.is_ascii_alphanumeric() || "._-+".contains(c))
        })
        .unwrap_or("resonance")
        .to_string()
}

pub fn look(tutor: &TutorArgs) -> Look {
    Look {
        ascii: tutor.ascii,
        no_color: std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty()),
    }
}

/// Opens the tutor; `out_of_range` phrases the error for a lesson number past the last,
/// naming the argument the number came from.
fn tutor(
    args: &TutorArgs,
    params: Params,
    out_of_range: fn(u16, usize) -> String,
) -> Result<ExitCode, String> {
    let lessons = load_lessons(args)?;
    let number = args.lesson.unwrap_or(1);
    let lesson = usize::from(number) - 1;
    if lesson >= lessons.len() {
        return Err(out_of_range(number, lessons.len()));
    }
    let instead = format!(
        "for plain text try `resonance lesson {} --print`, `resonance solve` or `resonance --help`",
        lesson + 1
    );
    if let Some(code) = cannot_open("the tutor", &instead) {
        return Ok(code);
    }
    let mut app = App::new(lessons, params, lesson, look(args));
    app.lessons_dir = args.lessons.clone();
    app.program = program_name();
    match crate::tui::terminal::run(app) {
        Ok(code) => Ok(code),
        Err(e) => {
            eprintln!("error: {e}");
            Ok(ExitCode::from(RUNTIME_ERROR))
        }
    }
}
