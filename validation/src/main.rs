//! The `sagittal` binary: parse, run, and turn every error into one line and exit code 2.

use std::process::ExitCode;

use clap::error::ErrorKind;
use clap::Parser;
use sagittal_validation::cli::Cli;
use sagittal_validation::commands::{run, Discrepancy};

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
        // A discrepancy is a finding, not bad input.
        Err(e) if e.downcast_ref::<Discrepancy>().is_some() => {
            eprintln!("discrepancy: {e}");
            ExitCode::from(1)
        }
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}
