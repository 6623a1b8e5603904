//! The full-screen tutor: state and `update` (state.rs), keys (input.rs), the one line
//! editor of the value box and the answer line (edit.rs), the screen's
//! geometry (layout.rs), drawing (view/), the terminal's bytes read into keys (tty.rs)
//! and the terminal loop (terminal.rs). The state is shared with the line mode
//! (`crate::line`), as are the words of answers and records (words.rs) and the naming of
//! keys or commands in messages (front.rs). Inside, as for the crate (see `lib.rs`):
//!
//! Direction: `edit`, `front` ← `layout`, `wire`, `tty`, `practice`, `checkpoint` ← `state`, `words` ← `theme`, `input` ← `view` ← `terminal`

pub mod checkpoint;
pub mod edit;
pub mod front;
pub mod input;
pub mod layout;
pub mod practice;
pub mod state;
pub mod terminal;
pub mod theme;
pub mod tty;
pub mod view;
pub mod wire;
pub mod words;

pub use state::{Action, App, Look, Mode};

/// The one place state changes ([`state::update_in`]), with the Practice screen's
/// scroll bounds as the view lays that screen out.
pub fn update(app: &mut App, action: Action) {
    state::update_in(app, action, view::practice_scroll);
}

/// Exit status when a full-screen screen cannot open or its terminal fails.
pub const RUNTIME_ERROR: u8 = 1;

/// Whether TERM says the terminal cannot move the cursor (`dumb`): the tutor then
/// talks in lines (see `crate::line`) instead of drawing a screen.
pub fn term_is_dumb() -> bool {
    std::env::var_os("TERM").is_some_and(|t| t == "dumb")
}

/// When the full-screen `screen` cannot open here, says why on stderr with what to run
/// `instead`, and returns the exit status ([`RUNTIME_ERROR`]).
pub fn cannot_open(screen: &str, instead: &str) -> Option<std::process::ExitCode> {
    use std::io::IsTerminal;
    let why = if !std::io::stdout().is_terminal() || !std::io::stdin().is_terminal() {
        format!("{screen} needs a terminal")
    } else if term_is_dumb() {
        format!("{screen} needs a terminal that can move the cursor, and TERM=dumb cannot")
    } else {
        return None;
    };
    let _ = std::io::Write::write_all(
        &mut std::io::stderr(),
        format!("error: {why}; {instead}\n").as_bytes(),
    );
    Some(std::process::ExitCode::from(RUNTIME_ERROR))
}

/// The tutor opened straight on its Practice screen, on `start`: a question, an exam
/// round, or review (`resonance practice`, on the screen or in lines).
pub fn practice_app(
    seed: u64,
    no_save: bool,
    start: practice::Start,
    front: front::Front,
) -> Result<App, String> {
    let lessons = crate::lessons::builtin().map_err(|e| format!("cannot load the lessons: {e}"))?;
    let look = Look {
        ascii: false,
        no_color: std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty()),
    };
    let mut app = App::new(lessons, crate::model::Params::airplane_w(), 0, look);
    app.front = front;
    app.open_practice(seed, no_save);
    if let Some(p) = app.practice.as_mut() {
        p.begin(start);
    }
    Ok(app)
}

/// `resonance practice` on the full screen.
pub fn run_practice_with(
    seed: u64,
    no_save: bool,
    start: practice::Start,
) -> Result<std::process::ExitCode, String> {
    let instead = format!("`resonance practice --seed {seed} --json` prints the questions instead");
    if let Some(code) = cannot_open("the Practice screen", &instead) {
        return Ok(code);
    }
    let app = practice_app(seed, no_save, start, front::Front::Screen)?;
    match terminal::run(app) {
        Ok(code) => Ok(code),
        // The terminal could not be taken: a runtime failure, not a bad command line.
        Err(e) => {
            let _ = std::io::Write::write_all(
                &mut std::io::stderr(),
                crate::text::sanitize(&format!("error: {e}\n")).as_bytes(),
            );
            Ok(std::process::ExitCode::from(RUNTIME_ERROR))
        }
    }
}
