//! `sagittal dynamic` (menu option 1) and `max-load --dynamic` (menu option 2): the model along
//! a motion at the printed instants, the peak and (where asked) the safe load searched over
//! the whole motion, the printout, the CSV and the plot.

use std::io::Write;
use std::path::Path;

use anyhow::Result;
use sagittal_model::motion_analysis::analyse;
use sagittal_model::motion_analysis::continuous::{
    compression_at, limit_crossings, summarise_continuous,
};
use sagittal_model::MaxLoad;

use crate::args::inputs::{self, with_posture_hint};
use crate::args::motion as motion_input;
use crate::args::{CaseArgs, FormulationArg, MotionArgs, OpenSimOutputArgs};
use crate::commands::case;
use crate::commands::opensim::OpenSimOutputs;
use crate::files::Files;
use crate::finite::check_output;
use crate::render::dynamic_case::DynamicCase;
use crate::render::figure::{motion_plot_svg, MotionPlot};
use crate::units::Units;
use sagittal_validation::cases;

/// The equal steps of a plot's curve over the motion: 1001 points, more than the chart's
/// ~900 px of time axis, so that the line drawn between them is the motion's at the
/// picture's resolution (the issue asked for at least 500).
const CURVE_INTERVALS: usize = 1000;

/// What the dynamic commands read.
pub(crate) struct DynamicInputs<'a> {
    /// The body, load, choices and output (`max-load` has refused a load before).
    pub case: &'a CaseArgs,
    pub formulation: FormulationArg,
    pub motion: &'a MotionArgs,
    pub allow_any_posture: bool,
    pub csv: Option<&'a Path>,
    pub plot: Option<&'a Path>,
    /// `--sto` and `--mot`.
    pub opensim_out: &'a OpenSimOutputArgs,
}

pub(crate) fn run(args: &DynamicInputs, command: &'static str, out: &mut dyn Write) -> Result<()> {
    let units: Units = args.case.output.units.into();
    let mut files = Files::new();
    if let Some(motion) = args.motion.motion.as_deref() {
        files.input("--motion", motion)?;
    }
    let csv = files.output_if("--csv", args.csv)?;
    let plot = files.output_if("--plot", args.plot)?;
    let opensim_files = OpenSimOutputs::create(&mut files, args.opensim_out)?;
    let body = inputs::body(&args.case.body, &args.case.choices, units)?;
    let mut options = inputs::options(&args.case.choices, units, args.allow_any_posture)?;
    options.formulation = inputs::formulation(args.formulation);
    let given_load = inputs::load(args.case.load.as_deref(), units)?;
    let motion = motion_input::motion(args.motion, &body, &options, args.opensim_out.any())?;
    let mut analysis = analyse(&body, &motion.motion, &motion.times, given_load, &options)
        .map_err(with_posture_hint)?;
    // The peak and the safe loads come from the whole motion, not from the printed instants.
    let mut search = summarise_continuous(&body, &motion.motion, given_load, &options)?;
    let (max_load, min_safe_load, safe_load_search) = if command == "max-load" {
        let safe = search.safe_loads;
        let max = safe.max_load();
        let at = match max {
            MaxLoad::Largest(w) => w,
            _ => safe.smallest_above_zero().unwrap_or(0.0),
        };
        let limited_by = search;
        // The joint loads and the peak shown are those with the largest safe load in the hands.
        analysis = analyse(&body, &motion.motion, &motion.times, at, &options)?;
        search = summarise_continuous(&body, &motion.motion, at, &options)?;
        (Some(max), safe.smallest_above_zero(), Some(limited_by))
    } else {
        (None, None, None)
    };
    let load_choices = inputs::load_choices(&args.case.choices);
    let rows = cases::motion_rows(&body, &motion.motion, &analysis, load_choices);
    let task = inputs::niosh_task(&args.case.niosh)?;
    let niosh = cases::niosh_of_motion(
        &body,
        &task,
        &motion.motion,
        &options,
        analysis.instants[0].evaluation.load,
    )?;
    let case = DynamicCase {
        header: cases::header(
            command,
            &body,
            &options,
            inputs::pelvis_fraction(&args.case.choices)?,
            load_choices,
        ),
        form: motion.form,
        fit: motion.motion.fitted_by().map(|f| f.name()),
        residual: motion.residual,
        start_time: motion.motion.start_time(),
        duration: motion.motion.duration(),
        rows: &rows,
        printed_peak: analysis.peak,
        search: Some(search),
        safe_load_search,
        max_load,
        min_safe_load,
        opensim: case::opensim_source(
            &motion,
            &options,
            args.motion.motion.as_deref(),
            &motion.times,
        ),
        niosh,
    };
    let document = case.to_json();
    check_output(&document)?;
    if let Some(csv) = csv {
        csv.write_with(|temp| Ok(case.write_csv(std::fs::File::create(temp)?)?))?;
    }
    if let Some(plot) = plot {
        // The curve of the whole motion, computed here (rendering draws, it does not
        // evaluate): a grid finer than the plot's pixels, with the printed instants, the
        // searched peak and the limit's crossings among its points, so that the curve's
        // highest point is the peak the printout states.
        let (start, duration) = (motion.motion.start_time(), motion.motion.duration());
        let limit = analysis.instants[0].evaluation.l5s1.limit;
        let load = analysis.instants[0].evaluation.load;
        // A peak at the limit (max-load's largest safe load) touches it: no crossing to
        // show, only the peak there; above it by more than round-off, where it crosses.
        let crossings = if search.peak.value > limit * (1.0 + 1e-9) {
            limit_crossings(&body, &motion.motion, load, &options, limit)?
        } else {
            Vec::new()
        };
        let mut times: Vec<f64> = (0..=CURVE_INTERVALS)
            .map(|k| start + duration * k as f64 / CURVE_INTERVALS as f64)
            .chain(analysis.instants.iter().map(|i| i.t))
            .chain([search.peak.t])
            .chain(crossings.iter().copied())
            .filter(|t| (start..=start + duration).contains(t))
            .collect();
        times.sort_by(f64::total_cmp);
        times.dedup();
        let values = compression_at(&body, &motion.motion, &times, load, &options)?;
        let curve: Vec<(f64, f64)> = times.into_iter().zip(values).collect();
        let svg = motion_plot_svg(&MotionPlot {
            curve: &curve,
            peak: search.peak,
            limit,
            crossings: &crossings,
            analysis: &analysis,
            units,
        })?;
        plot.write_bytes(svg.as_bytes())?;
    }
    opensim_files.write(&rows, command, &options, motion.opensim_model)?;
    if args.case.output.json {
        serde_json::to_writer_pretty(&mut *out, &document)?;
        writeln!(out)?;
    } else {
        write!(out, "{}", case.to_text(units))?;
    }
    Ok(())
}
