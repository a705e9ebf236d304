//! `sagittal critical`: parse, sweep with a progress bar, print or write the report. The sweep
//! is `sagittal_model::critical`; the report is `crate::report::critical`.

use std::io::Write;
use std::time::Instant;

use anyhow::Result;
use sagittal_model::critical::grid::BOUNDING_JOINT;
use sagittal_model::critical::{sweep, Increments, LiftRange, SweepSpec};
use sagittal_model::posture::RANGES_OF_MOTION;
use sagittal_model::ModelError;

use crate::cli::critical::{band, increments, CriticalArgs};
use crate::cli::inputs;
use crate::files::OutputFile;
use crate::finite::check_output;
use crate::limits::{self, MAX_CRITICAL_POSTURES};
use crate::progress::progress_bar;
use crate::report::critical::{to_json, to_text, write_plot};
use crate::units::Units;

/// Runs `critical`.
pub fn run(args: &CriticalArgs, out: &mut dyn Write) -> Result<()> {
    let units: Units = args.output.units.into();
    let plot = args
        .plot
        .as_deref()
        .map(|path| OutputFile::create("--plot", path))
        .transpose()?;
    let range = LiftRange::from_name(&args.range)?;
    let increments = increments(&args.step)?;
    let postures = grid_postures(&increments);
    limits::check(
        "--step",
        &args.step,
        "grid postures",
        postures,
        MAX_CRITICAL_POSTURES,
    )?;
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
    if result.considered == 0 {
        return Err(ModelError::new(
            "--step",
            &args.step,
            "increments that put at least one posture of the grid in the ranges of motion",
        )
        .into());
    }
    let elapsed = started.elapsed().as_secs_f64();
    bar.finish_and_clear();

    let document = to_json(&body, &options, &result, elapsed);
    check_output(&document)?;
    if let Some(plot) = plot {
        plot.write_with(|temp| write_plot(temp, &body, &options, &result))?;
    }
    if args.output.json {
        serde_json::to_writer_pretty(&mut *out, &document)?;
        writeln!(out)?;
    } else {
        write!(out, "{}", to_text(&body, &options, &result, elapsed, units))?;
    }
    Ok(())
}

/// An upper estimate of the grid's size: each input angle's values over the span of the range
/// of motion that bounds it, multiplied (the grid steps each angle relative to the one before
/// it, so the product counts it to within the rounding at the ends).
fn grid_postures(increments: &Increments) -> f64 {
    BOUNDING_JOINT
        .iter()
        .zip(increments.0)
        .map(|(&joint, step)| {
            let r = &RANGES_OF_MOTION[joint];
            ((r.max - r.min) / step).floor() + 1.0
        })
        .product()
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
