//! `sagittal critical`: parse, sweep with a progress bar, print or write the report. The sweep
//! is `sagittal_model::critical`; the report is `crate::report::critical`.

use std::io::Write;
use std::time::Instant;

use anyhow::{Context, Result};
use sagittal_model::critical::{sweep, LiftRange, SweepSpec};
use sagittal_model::ModelError;

use crate::cli::critical::{band, increments, CriticalArgs};
use crate::cli::inputs;
use crate::progress::progress_bar;
use crate::report::critical::{to_json, to_text, write_plot};
use crate::units::Units;

/// Runs `critical`.
pub fn run(args: &CriticalArgs, out: &mut dyn Write) -> Result<()> {
    let units: Units = args.output.units.into();
    let range = LiftRange::from_name(&args.range)?;
    let increments = increments(&args.step)?;
    let band = band(&args.band, units)?;
    let load = match &args.load {
        Some(text) => Some(inputs::load(Some(text), units)?),
        None => None,
    };
    let body = inputs::body(&args.body, &args.choices, units)?;
    let options = inputs::options(&args.choices, units, false)?;
    let spec = SweepSpec::new(
        range,
        increments,
        band,
        load,
        args.clearance.into(),
        args.critical_cap,
    )
    .map_err(|e| rename_field(e, units))?;

    let bar = progress_bar(0);
    bar.set_message("postures");
    let started = Instant::now();
    let result = sweep(&body, &options, &spec, &|done, total| {
        bar.set_length(total);
        bar.set_position(done);
    })
    .map_err(|e| rename_field(e, units))?;
    let elapsed = started.elapsed().as_secs_f64();
    bar.finish_and_clear();

    if let Some(path) = &args.plot {
        write_plot(path, &body, &options, &result)
            .with_context(|| format!("--plot {}", path.display()))?;
    }
    if args.output.json {
        serde_json::to_writer_pretty(&mut *out, &to_json(&body, &options, &result, elapsed))?;
        writeln!(out)?;
    } else {
        write!(out, "{}", to_text(&body, &options, &result, elapsed, units))?;
    }
    Ok(())
}

fn rename_field(e: ModelError, units: Units) -> ModelError {
    match e.field.as_str() {
        "band" => ModelError {
            field: "--band".into(),
            value: format!(
                "{} {}",
                units.length().to_user(e.value.parse().unwrap_or(f64::NAN)),
                units.length().symbol
            ),
            expected: e.expected,
            bounds: e.bounds,
        },
        "load" => ModelError {
            field: "--load".into(),
            ..e
        },
        _ => e,
    }
}
