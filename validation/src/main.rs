//! The `sagittal` binary: parse, run, and turn every error into one line: exit code 1 for a
//! finding, 2 for bad input.

use std::process::ExitCode;

use clap::error::ErrorKind;
use clap::Parser;
use sagittal_validation::cli::Cli;
use sagittal_validation::commands::run;

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => match e.kind() {
            // --help, --version, and a bare `sagittal`: clap's own text and exit code.
            ErrorKind::DisplayHelp
            | ErrorKind::DisplayVersion
            | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => e.exit(),
            // A usage error: clap's message on one line (it spreads lists of arguments over
            // several), without the usage block.
            _ => {
                let rendered = e.render().to_string();
                let message: Vec<&str> = rendered
                    .lines()
                    .take_while(|l| !l.trim().is_empty())
                    .map(str::trim)
                    .collect();
                eprintln!("{} (see --help)", message.join(" "));
                return ExitCode::from(2);
            }
        },
    };
    let mut stdout = std::io::stdout().lock();
    match run(cli, &mut stdout) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // A finding (a probe that failed, a discrepancy over tolerance) exits with 1; bad
            // input with 2.
            let code = sagittal_validation::error::exit_code(&e);
            let kind = if code == 1 { "finding" } else { "error" };
            eprintln!("{kind}: {e:#}");
            ExitCode::from(code)
        }
    }
}
