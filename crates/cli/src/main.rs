//! The `aeropad` binary; everything lives in the `aeropad_cli` library.

fn main() -> std::process::ExitCode {
    aeropad_cli::main_with_args(std::env::args_os())
}
