//! The subcommands: glue from parsed arguments to the model and back to a printout, a JSON
//! document or a file. No mechanics here: every number comes from `sagittal_model`.

use std::io::Write;

use anyhow::{Context, Result};
use sagittal_model::evaluation::resolve_posture;
use sagittal_model::{evaluate_static, MaxLoad, ModelError};

use crate::cli::{Cli, Command, ReproduceWhat, StaticArgs};
use crate::figure::write_stick_figure;
use crate::inputs;
use crate::reproduce;
use crate::static_report::StaticCase;
use crate::units::Units;

/// Runs one parsed command line, writing its output to `out`. Every error is the user's to
/// fix (bad input or an unwritable file): the binary exits with code 2.
pub fn run(cli: Cli, out: &mut dyn Write) -> Result<()> {
    match cli.command {
        Command::Static(args) => run_static(&args, "static", out),
        Command::MaxLoad(args) => run_static(&args, "max-load", out),
        Command::Critical(args) => crate::critical_report::run(&args, out),
        Command::Reproduce(args) => match args.what {
            ReproduceWhat::Table3 { json } => {
                let report = reproduce::table3()?;
                if json {
                    serde_json::to_writer_pretty(&mut *out, &report)?;
                    writeln!(out)?;
                } else {
                    write!(out, "{}", reproduce::table3_text(&report))?;
                }
                Ok(())
            }
        },
    }
}

/// Adds the way out to a range-of-motion error.
fn with_posture_hint(e: ModelError) -> ModelError {
    if e.field.starts_with("posture (") {
        ModelError {
            expected: format!("{}; --allow-any-posture accepts it", e.expected),
            ..e
        }
    } else {
        e
    }
}

fn run_static(args: &StaticArgs, command: &'static str, out: &mut dyn Write) -> Result<()> {
    let units: Units = args.output.units.into();
    if command == "max-load" && args.load.is_some() {
        return Err(ModelError::new(
            "--load",
            args.load.as_deref().unwrap_or_default(),
            "no --load with max-load, which solves for the load",
        )
        .into());
    }
    let body = inputs::body(&args.body, &args.choices, units)?;
    let options = inputs::options(&args.choices, units, args.allow_any_posture)?;
    let posture = inputs::posture(&args.posture)?;
    let link_angles = resolve_posture(&body, &posture, &options).map_err(with_posture_hint)?;
    let given_load = inputs::load(args.load.as_deref(), units)?;

    // max-load reports the joint loads with the largest safe load in the hands.
    let unloaded = evaluate_static(&body, &posture, given_load, &options)?;
    let (evaluation, max_load, min_safe_load) = if command == "max-load" {
        let safe = unloaded.safe_loads;
        let max = safe.max_load();
        let at = match max {
            MaxLoad::Largest(w) => w,
            _ => safe.smallest_above_zero().unwrap_or(0.0),
        };
        (
            evaluate_static(&body, &posture, at, &options)?,
            Some(max),
            safe.smallest_above_zero(),
        )
    } else {
        (unloaded, None, None)
    };

    let case = StaticCase {
        command,
        body: &body,
        options: &options,
        pelvis_fraction: inputs::pelvis_fraction(&args.choices)?,
        posture,
        link_angles,
        evaluation,
        max_load,
        min_safe_load,
    };

    if let Some(path) = &args.figure {
        let l = &case.evaluation.l5s1;
        let caption = format!(
            "L5/S1 compression {:.0} N, limit {:.0} N ({})",
            l.compression,
            l.limit,
            if l.within_limit { "within" } else { "over" }
        );
        write_stick_figure(
            path,
            &case.evaluation.kinematics,
            case.evaluation.load,
            &caption,
        )
        .with_context(|| format!("--figure {}", path.display()))?;
    }

    if args.output.json {
        serde_json::to_writer_pretty(&mut *out, &case.to_json())?;
        writeln!(out)?;
    } else {
        write!(out, "{}", case.to_text(units))?;
    }
    Ok(())
}
