use std::process::ExitCode;

fn main() -> ExitCode {
    quadrant::cli::main()
}
