//! The subcommands, one file each: glue from parsed arguments to the model, the probes and the
//! reports, and back to a printout, a JSON document or a file. No mechanics and no rendering
//! here: every number comes from `sagittal_model` or `sagittal_sim`, every text from `render`.
//! Nothing in the crate depends on this layer but the binary.

use std::io::Write;
use std::process::ExitCode;

use clap::error::ErrorKind;
use clap::Parser;

use crate::args::Cli;
use crate::error::{one_line, Failure};

use crate::error::InputError;
use anyhow::Result;
use sagittal_model::ModelError;

use crate::args::Command;

mod case;
mod critical;
mod diff;
mod dynamic;
mod explain;
mod golden;
mod merge;
mod opensim;
mod reproduce;
mod simulate;
mod static_posture;
mod validate;

/// Runs one parsed command line, writing its output to `out`.
pub fn run(cli: Cli, out: &mut dyn Write) -> Result<()> {
    match cli.command {
        Command::Static(args) => static_posture::run(
            &static_posture::StaticInputs {
                case: &args.case,
                formulation: None,
                posture: &args.posture,
                allow_any_posture: args.allow_any_posture,
                figure: args.figure.as_deref(),
            },
            "static",
            out,
        ),
        Command::MaxLoad(args) => {
            if let Some(load) = &args.case.load {
                return Err(InputError::new(
                    "--load",
                    load,
                    "no --load with max-load, which solves for the load",
                )
                .into());
            }
            if args.dynamic {
                dynamic::run(
                    &dynamic::DynamicInputs {
                        case: &args.case,
                        formulation: args.dynamics.formulation,
                        motion: &args.motion,
                        allow_any_posture: args.allow_any_posture,
                        csv: None,
                        plot: args.plot.as_deref(),
                        opensim_out: &args.opensim_out,
                    },
                    "max-load",
                    out,
                )
            } else {
                let posture = args.posture.as_deref().unwrap_or_default();
                static_posture::run(
                    &static_posture::StaticInputs {
                        case: &args.case,
                        formulation: Some(args.dynamics.formulation),
                        posture,
                        allow_any_posture: args.allow_any_posture,
                        figure: args.figure.as_deref(),
                    },
                    "max-load",
                    out,
                )
            }
        }
        Command::Dynamic(args) => dynamic::run(
            &dynamic::DynamicInputs {
                case: &args.case,
                formulation: args.dynamics.formulation,
                motion: &args.motion,
                allow_any_posture: args.allow_any_posture,
                csv: args.csv.as_deref(),
                plot: args.plot.as_deref(),
                opensim_out: &args.opensim_out,
            },
            "dynamic",
            out,
        ),
        Command::Critical(args) => critical::run(&args, out),
        Command::Golden(args) => golden::run(&args, out),
        Command::Diff(args) => diff::run(&args, out),
        Command::Simulate(args) => simulate::run(&args, out),
        Command::Validate(args) => validate::run(&args, out),
        Command::Merge(args) => merge::run(&args, out),
        Command::Explain(args) => explain::run(&args, out),
        Command::Reproduce(args) => reproduce::run(args.what, out),
    }
}

/// The `sagittal` binary: parse, run, and turn every error into one line on stderr with its
/// exit code (`crate::error::Failure`). `src/main.rs` calls only this, and so does the
/// integration tests' copy of the binary, so that the tests run exactly what is installed.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => match e.kind() {
            // --help and --version: clap's text on stdout, and a write that fails is an I/O
            // failure like any other output's (clap's own printing ignores it).
            ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                let text = e.render().to_string();
                let mut out = std::io::stdout().lock();
                return match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
                    Ok(()) => ExitCode::SUCCESS,
                    Err(io) if io.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
                    Err(io) => {
                        eprintln!("error: writing the standard output: {io}");
                        ExitCode::from(Failure::Io.exit_code())
                    }
                };
            }
            // A bare `sagittal`: clap's own text and exit code.
            ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => e.exit(),
            // A usage error: clap's message on one line (it spreads lists of arguments over
            // several), without the usage block.
            _ => {
                let rendered = e.render().to_string();
                let message: Vec<&str> = rendered
                    .lines()
                    .take_while(|l| !l.trim().is_empty())
                    .map(str::trim)
                    .collect();
                eprintln!("{} (see --help)", one_line(&message.join(" ")));
                return ExitCode::from(2);
            }
        },
    };
    // Through a buffer: serde_json writes a document a token at a time, and the standard
    // output of Rust is line-buffered (268,424 write calls for a 1,000-instant JSON).
    let mut stdout = std::io::BufWriter::with_capacity(
        1 << 16,
        Stdout {
            inner: std::io::stdout().lock(),
            failed: false,
        },
    );
    // The last of the output may still sit in the buffer: a closed pipe shows up here too,
    // and a failed run's document (a probe's failure) is written before its error.
    let ran = run(cli, &mut stdout);
    let flushed = stdout.flush();
    let result = ran.and_then(|()| Ok(flushed?));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        // The reader went away (`sagittal … | head -1`): what it wanted it has, so the program
        // ends quietly and successfully, as `cat` and `rg` do. Rust ignores SIGPIPE, so the
        // closed pipe arrives as this error from whichever write came first.
        Err(e) if closed_pipe(&e) => ExitCode::SUCCESS,
        Err(mut e) => {
            // Whatever the model refused is named by the user's option (the inputs in units
            // other than SI have been named where the units were known).
            e = match e.downcast::<ModelError>() {
                Ok(m) => InputError::from(m).into(),
                Err(e) => e,
            };
            if stdout.get_ref().failed {
                e = e.context("writing the standard output");
            }
            let failure = Failure::of(&e);
            let kind = if failure == Failure::Finding {
                "finding"
            } else {
                "error"
            };
            eprintln!("{kind}: {}", one_line(&format!("{e:#}")));
            ExitCode::from(failure.exit_code())
        }
    }
}

/// The standard output, remembering whether a write to it failed (so that a full disk under
/// `> file` is reported as the standard output's, not as some unnamed write's).
struct Stdout<W> {
    inner: W,
    failed: bool,
}

impl<W: Write> Write for Stdout<W> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let written = self.inner.write(buf);
        self.failed |= written.is_err();
        written
    }

    fn flush(&mut self) -> std::io::Result<()> {
        let flushed = self.inner.flush();
        self.failed |= flushed.is_err();
        flushed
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
