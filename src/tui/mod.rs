//! The full-screen tutor: state and `update` (state.rs), keys (input.rs), drawing (view/),
//! and the terminal loop (terminal.rs).

pub mod checkpoint;
pub mod input;
pub mod practice;
pub mod state;
pub mod terminal;
pub mod theme;
pub mod tty;
pub mod view;
pub mod wire;

pub use state::{Action, App, Look, Mode, update};

/// `resonance practice`: the tutor opened straight on its Practice screen.
pub fn run_practice(seed: u64, no_save: bool) -> Result<std::process::ExitCode, String> {
    run_practice_with(seed, no_save, practice::Start::Practice)
}

/// `resonance practice` opening on `start`: a question, an exam round, or review.
pub fn run_practice_with(
    seed: u64,
    no_save: bool,
    start: practice::Start,
) -> Result<std::process::ExitCode, String> {
    let lessons = crate::lessons::builtin().map_err(|e| format!("cannot load the lessons: {e}"))?;
    let instead = format!("`resonance practice --seed {seed} --json` prints the questions instead");
    if let Some(code) = crate::app::cannot_open("the Practice screen", &instead) {
        return Ok(code);
    }
    let look = Look {
        ascii: false,
        no_color: std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty()),
    };
    let mut app = App::new(lessons, crate::model::Params::airplane_w(), 0, look);
    app.open_practice(seed, no_save);
    if let Some(p) = app.practice.as_mut() {
        p.begin(start);
    }
    terminal::run(app).map_err(|e| e.to_string())
}
