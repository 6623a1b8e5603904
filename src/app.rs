//! From a parsed command line to output and an exit code.

use crate::cli::{Cli, Command, TutorArgs};
use crate::model::{Analysis, Params};
use crate::solve;
use crate::tui::{App, Look};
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
            say(&format!("error: {message}"));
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
            say(&one_line(&e));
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

/// A line on stderr, its control characters shown as escapes; a closed stderr is not
/// worth a panic.
fn say(line: &str) {
    let _ = writeln!(std::io::stderr(), "{}", crate::text::sanitize(line));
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
        Some(Command::Practice(args)) => {
            let in_lines = args.line;
            crate::practice::command::run(&args, |seed, no_save, start| {
                if in_lines || crate::tui::term_is_dumb() {
                    // Asked for, or a terminal that cannot move the cursor: the tutor in lines.
                    let front = crate::tui::front::Front::Line;
                    let app = crate::tui::practice_app(seed, no_save, start, front)?;
                    return line(app);
                }
                crate::tui::run_practice_with(seed, no_save, start)
            })
        }
        Some(Command::Lessons(args)) => {
            crate::plain::command::lessons(args.lessons.as_deref(), args.ascii)
        }
        Some(Command::Lesson(args)) => {
            let params = args.params.resolve()?;
            if args.print {
                return crate::plain::command::lesson(
                    args.number,
                    args.width,
                    args.tutor.lessons.as_deref(),
                    args.tutor.ascii,
                    params,
                );
            }
            crate::plain::command::check_tutor_flags(args.number, args.width)?;
            let tutor_args = TutorArgs {
                lesson: Some(args.number),
                lessons: args.tutor.lessons.clone(),
                ascii: args.tutor.ascii,
                line: args.line,
            };
            tutor(&tutor_args, params, crate::plain::command::out_of_range)
        }
        Some(Command::Plot(args)) => {
            let params = args.params.resolve()?;
            crate::plain::command::plot(args.kind, args.width, args.height, args.ascii, params)
        }
        Some(Command::Completions(args)) => Ok(crate::plain::command::completions(
            args.shell,
            <Cli as clap::CommandFactory>::command(),
        )),
        Some(Command::Man) => crate::plain::command::man(<Cli as clap::CommandFactory>::command()),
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
pub const RUNTIME_ERROR: u8 = crate::tui::RUNTIME_ERROR;

/// The lessons the tutor uses: a teacher's folder, or the built-in set.
pub fn load_lessons(tutor: &TutorArgs) -> Result<Vec<crate::lessons::Lesson>, String> {
    crate::lessons::load(tutor.lessons.as_deref())
}

/// What to say when `lessons` lack ids that practice topics link to (Ctrl-L opens a
/// question's lesson by id): a teacher's folder may teach less, but the tutor says so as
/// it starts rather than let the link fail in silence.
pub fn unlinked(lessons: &[crate::lessons::Lesson]) -> Option<String> {
    let mut missing: Vec<&'static str> = Vec::new();
    for topic in crate::practice::Topic::ALL {
        let id = topic.lesson_id();
        if !missing.contains(&id) && !lessons.iter().any(|l| l.id == id) {
            missing.push(id);
        }
    }
    if missing.is_empty() {
        return None;
    }
    // The status line has a few short rows: name two, count the rest.
    let named = match missing.len() {
        1 | 2 => missing.join(", "),
        n => format!(
            "{}, {} and {} more (lessons/README.md lists them)",
            missing[0],
            missing[1],
            n - 2
        ),
    };
    Some(format!(
        "Ctrl-L in practice finds no lesson with id {named}"
    ))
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
    let in_lines = args.line || crate::tui::term_is_dumb();
    let instead = format!(
        "`resonance --line` talks in plain lines; for plain text try `resonance lesson {} --print`, `resonance solve` or `resonance --help`",
        lesson + 1
    );
    if !in_lines && let Some(code) = crate::tui::cannot_open("the tutor", &instead) {
        return Ok(code);
    }
    let missing = unlinked(&lessons);
    let mut app = App::new(lessons, params, lesson, look(args));
    app.lessons_dir = args.lessons.clone();
    if let Some(note) = missing {
        app.status = Some(note);
    }
    app.program = program_name();
    if in_lines {
        app.front = crate::tui::front::Front::Line;
        app.start();
        return line(app);
    }
    match crate::tui::terminal::run(app) {
        Ok(code) => Ok(code),
        Err(e) => {
            say(&format!("error: {e}"));
            Ok(ExitCode::from(RUNTIME_ERROR))
        }
    }
}

/// The tutor on `app` in plain lines, over stdin and stdout.
fn line(app: App) -> Result<ExitCode, String> {
    match crate::line::run(app) {
        Ok(code) => Ok(code),
        Err(e) => {
            say(&format!("error: {e}"));
            Ok(ExitCode::from(RUNTIME_ERROR))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_topic_links_to_a_built_in_lesson_and_a_partial_folder_is_named() {
        let lessons = crate::lessons::builtin().unwrap_or_default();
        assert_eq!(lessons.len(), 14);
        assert_eq!(unlinked(&lessons), None);
        let partial: Vec<_> = lessons
            .into_iter()
            .filter(|l| l.id != "complementary")
            .collect();
        let note = unlinked(&partial).unwrap_or_default();
        assert!(note.ends_with("with id complementary"), "{note}");
        assert!(!note.contains("modelling"), "{note}");
    }
}
