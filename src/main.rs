//! Thin entry point: everything lives in the library so tests can drive it.
fn main() -> std::process::ExitCode {
    resonance::app::main_with_args(std::env::args_os())
}
