//! The `sagittal` binary: parse, run, and turn every error into one line: exit code 1 for a
//! finding, 2 for bad input.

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
            // A finding (a probe that failed, a discrepancy over tolerance) exits with 1; bad
            // input with 2.
            let code = sagittal_validation::finding::exit_code(&e);
            let kind = if code == 1 { "finding" } else { "error" };
            eprintln!("{kind}: {e:#}");
            ExitCode::from(code)
        }
    }
}
