//! The `sagittal` binary: all of it is `sagittal_validation::commands::main`.

fn main() -> std::process::ExitCode {
    sagittal_validation::commands::main()
}
