//! The full-screen tutor: state and `update` (state.rs), keys (input.rs), drawing (view/),
//! and the terminal loop (terminal.rs).

pub mod input;
pub mod state;
pub mod terminal;
pub mod theme;
pub mod view;

pub use state::{Action, App, Look, Mode, update};
