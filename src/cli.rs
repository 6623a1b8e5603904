//! The command line: the tutor and its subcommands, sharing one set of parameter flags.

/// The rules every numeric flag shares (kept with the text they read, so that practice's
/// own flags obey them too).
pub use crate::text::values;

use crate::model::{Param, ParamError, Params};
use clap::{Args, Parser, Subcommand};

/// A terminal tutor for the forced, damped oscillator m·x'' + b·x' + k·x = F0·cos(ωt),
/// taught through the vibration of an airplane wing.
#[derive(Debug, Parser)]
#[command(
    name = "resonance",
    version,
    about,
    args_conflicts_with_subcommands = true
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    #[command(flatten)]
    pub params: ParamArgs,
    #[command(flatten)]
    pub tutor: TutorArgs,
}

/// How the tutor opens and looks.
#[derive(Debug, Clone, Default, Args)]
pub struct TutorArgs {
    /// Open on lesson N (1 is the first)
    #[arg(long, value_name = "N", allow_hyphen_values = true, value_parser = parse_lesson_number)]
    pub lesson: Option<u16>,
    /// Load the lesson files (*.toml) in DIR instead of the built-in ones
    #[arg(long, value_name = "DIR")]
    pub lessons: Option<std::path::PathBuf>,
    /// ASCII only: no braille or box-drawing characters, for terminals without Unicode
    #[arg(long)]
    pub ascii: bool,
    /// The tutor as plain lines, for a screen reader, a braille display or a script: one
    /// command a line from stdin, `help` lists them (also whenever TERM=dumb)
    #[arg(long, visible_alias = "screen-reader")]
    pub line: bool,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Solve the equation for one set of parameters and print every derived quantity.
    Solve(SolveArgs),
    /// Practise exam questions on fresh numbers: answers checked, hints, progress saved.
    Practice(crate::practice::PracticeArgs),
    /// List the lessons, one a line: number and title.
    Lessons(LessonsArgs),
    /// Open the tutor on lesson N, or with --print write it as plain text with its figures.
    Lesson(LessonArgs),
    /// Print one plot as text, with its axes' ranges and units in words.
    Plot(PlotArgs),
    /// Print a shell completion script (source it from your shell's start-up file).
    Completions(CompletionsArgs),
    /// Print the man page (roff), e.g. `resonance man > resonance.1`.
    Man,
}

/// The seven parameters, each optional: what is left out takes the Airplane W value.
#[derive(Debug, Clone, Default, Args)]
pub struct ParamArgs {
    /// Mass m in kg (> 0) [default: 900]
    #[arg(long, value_name = "KG", allow_hyphen_values = true, value_parser = values::param(Param::Mass))]
    pub mass: Option<f64>,
    /// Stiffness k in N/m (≥ 0) [default: 8100]
    #[arg(long, value_name = "N_PER_M", allow_hyphen_values = true, value_parser = values::param(Param::Stiffness))]
    pub stiffness: Option<f64>,
    /// Damping b in kg/s (≥ 0) [default: 1800]
    #[arg(long, value_name = "KG_PER_S", allow_hyphen_values = true, value_parser = values::param(Param::Damping))]
    pub damping: Option<f64>,
    /// Force amplitude F0 in N [default: 1800]
    #[arg(long, value_name = "N", allow_hyphen_values = true, value_parser = values::param(Param::Force))]
    pub force: Option<f64>,
    /// Driving angular frequency ω in 1/s (≥ 0) [default: ω_r, or ω0 when there is no peak]
    #[arg(long, value_name = "PER_S", allow_hyphen_values = true, value_parser = values::param(Param::Omega))]
    pub omega: Option<f64>,
    /// Initial displacement x(0) in m [default: 0]
    #[arg(long, value_name = "M", allow_hyphen_values = true, value_parser = values::param(Param::X0))]
    pub x0: Option<f64>,
    /// Initial velocity x'(0) in m/s [default: 0]
    #[arg(long, value_name = "M_PER_S", allow_hyphen_values = true, value_parser = values::param(Param::V0))]
    pub v0: Option<f64>,
}

impl ParamArgs {
    /// The parameters these flags describe, with Airplane W filling the gaps and ω
    /// defaulting to the resonant frequency of the wing that was described. The error
    /// is phrased for the command line: it names the flag, or says that the default ω
    /// was refused when no --omega was given.
    pub fn resolve(&self) -> Result<Params, String> {
        let base = Params::airplane_w();
        let mass = self.mass.unwrap_or(base.mass);
        let stiffness = self.stiffness.unwrap_or(base.stiffness);
        let damping = self.damping.unwrap_or(base.damping);
        let omega = self
            .omega
            .unwrap_or_else(|| Params::default_omega(mass, stiffness, damping));
        Params::new(
            mass,
            stiffness,
            damping,
            self.force.unwrap_or(base.force),
            omega,
            self.x0.unwrap_or(base.x0),
            self.v0.unwrap_or(base.v0),
        )
        .map_err(|e| {
            if e.param == Param::Omega && self.omega.is_none() {
                format!(
                    "this wing's default drive frequency (its resonant frequency, or ω0 when \
                     there is no peak) is ω = {}, which is not allowed: omega {}; give one \
                     with --omega",
                    e.given, e.rule
                )
            } else {
                flagged(&e)
            }
        })
    }

    /// Flags that reproduce `params` exactly (shortest round-trip digits).
    pub fn command_line(params: &Params) -> String {
        params.command_line()
    }
}

#[derive(Debug, Args)]
pub struct SolveArgs {
    #[command(flatten)]
    pub params: ParamArgs,
    /// Times (s, ≥ 0) at which to evaluate X(t) and X'(t), separated by commas
    #[arg(long, value_name = "T1,T2,…", value_delimiter = ',', default_value = "0,1,2,5,10",
          allow_hyphen_values = true, value_parser = values::non_negative("a time", "seconds, like 2.5"))]
    pub at: Vec<f64>,
    /// Print one JSON object instead of the report
    #[arg(long)]
    pub json: bool,
}

/// Where the lessons come from and the alphabet, for `resonance lessons`.
#[derive(Debug, Clone, Default, Args)]
pub struct LessonsArgs {
    /// Load the lesson files (*.toml) in DIR instead of the built-in ones
    #[arg(long, value_name = "DIR")]
    pub lessons: Option<std::path::PathBuf>,
    /// ASCII only: every byte printable ASCII
    #[arg(long)]
    pub ascii: bool,
}

pub use crate::text::{MAX_TEXT_WIDTH, MIN_TEXT_WIDTH};

#[derive(Debug, Clone, Args)]
pub struct LessonArgs {
    /// The lesson's number (1 is the first; `resonance lessons` lists them)
    #[arg(value_name = "N", allow_hyphen_values = true, value_parser = parse_lesson_number)]
    pub number: u16,
    /// Write the lesson as plain text on stdout instead of opening the tutor
    #[arg(long)]
    pub print: bool,
    /// Open the tutor on lesson N as plain lines (see `resonance --line`)
    #[arg(long, visible_alias = "screen-reader", conflicts_with = "print")]
    pub line: bool,
    /// With --print: wrap to W columns [default: the terminal's width, or 80 when not a terminal]
    #[arg(long, value_name = "W", allow_hyphen_values = true,
          value_parser = values::whole("the width", MIN_TEXT_WIDTH, MAX_TEXT_WIDTH))]
    pub width: Option<u16>,
    #[command(flatten)]
    pub tutor: LessonsArgs,
    #[command(flatten)]
    pub params: ParamArgs,
}

#[derive(Debug, Clone, Args)]
pub struct PlotArgs {
    /// Which plot: X(t) with x_p, A(ω) with ω_r marked, φ(ω), the Bode plots (gain in dB and
    /// phase against log ω), the mean power P(ω), the wings on one drive, or the phase
    /// plane (x against x') with Euler's points
    #[arg(value_name = "PLOT")]
    pub kind: crate::plain::PlotKind,
    /// Columns of the whole plot, labels included [default: the terminal's width, or 80]
    #[arg(long, value_name = "W", allow_hyphen_values = true,
          value_parser = values::whole("the width", MIN_TEXT_WIDTH, MAX_TEXT_WIDTH))]
    pub width: Option<u16>,
    /// Rows of the plot area
    #[arg(long, value_name = "H", default_value_t = 16, allow_hyphen_values = true,
          value_parser = values::whole::<u16>("the height", 3, 500))]
    pub height: u16,
    /// ASCII only: the plot drawn with ASCII characters instead of braille
    #[arg(long)]
    pub ascii: bool,
    #[command(flatten)]
    pub params: ParamArgs,
}

#[derive(Debug, Clone, Args)]
pub struct CompletionsArgs {
    /// The shell to complete for
    #[arg(value_name = "SHELL")]
    pub shell: crate::plain::command::Shell,
}

/// A lesson number: a whole number from 1 (how many lessons there are is checked once
/// they are loaded).
fn parse_lesson_number(s: &str) -> Result<u16, String> {
    let s = values::plain(s)?;
    let whole = || "a lesson number is a whole number, such as 1 or 6".to_string();
    if !s.bytes().all(|b| b.is_ascii_digit()) {
        return Err(whole());
    }
    match s.parse::<u64>() {
        Ok(0) => Err("lessons are numbered from 1".to_string()),
        Ok(n) => u16::try_from(n).map_err(|_| "there are not that many lessons".to_string()),
        Err(_) => Err("there are not that many lessons".to_string()),
    }
}

/// A parameter error phrased for the command line: it names the flag.
pub fn flagged(e: &ParamError) -> String {
    format!(
        "invalid value '{}' for '{}': {}",
        e.given,
        e.param.flag(),
        e
    )
}
