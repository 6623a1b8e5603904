//! Thin entry point: everything lives in the library so tests can drive it.

/// Gives the terminal back before an allocation failure's message and abort.
#[global_allocator]
static ALLOCATOR: resonance::tui::terminal::RestoringAllocator =
    resonance::tui::terminal::RestoringAllocator;

fn main() -> std::process::ExitCode {
    resonance::app::main_with_args(std::env::args_os())
}
