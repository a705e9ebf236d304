//! The `sagittal` binary: parse, run, and turn every error into one line: exit code 1 for a
//! finding, 2 for bad input.

use std::io::Write as _;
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
    // The last of the output may still sit in the buffer: a closed pipe shows up here too.
    let result = run(cli, &mut stdout).and_then(|()| Ok(stdout.flush()?));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        // The reader went away (`sagittal … | head -1`): what it wanted it has, so the program
        // ends quietly and successfully, as `cat` and `rg` do. Rust ignores SIGPIPE, so the
        // closed pipe arrives as this error from whichever write came first.
        Err(e) if closed_pipe(&e) => ExitCode::SUCCESS,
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

/// Whether `e` is, or was caused by, a write to a pipe whose reader has closed it. serde_json
/// keeps the I/O error inside its own (its `source` skips it), so it is asked directly.
fn closed_pipe(e: &anyhow::Error) -> bool {
    use std::io::ErrorKind::BrokenPipe;
    e.chain().any(|cause| {
        cause
            .downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == BrokenPipe)
            || cause
                .downcast_ref::<serde_json::Error>()
                .is_some_and(|json| json.io_error_kind() == Some(BrokenPipe))
    })
}
