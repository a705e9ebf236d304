//! The `sagittal` binary: parse, run, and turn every error into one line and exit code 2.

use std::process::ExitCode;

use clap::Parser;
use sagittal_validation::cli::Cli;
use sagittal_validation::commands::run;

fn main() -> ExitCode {
    // clap prints its own usage errors and exits with code 2 (0 for --help and --version).
    let cli = Cli::parse();
    let mut stdout = std::io::stdout().lock();
    match run(cli, &mut stdout) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}
