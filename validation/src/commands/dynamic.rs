//! `sagittal dynamic` (menu option 1) and `max-load --dynamic` (menu option 2): the model along
//! a motion at the printed instants, the peak and (where asked) the safe load searched over
//! the whole motion, the printout, the CSV and the plot.

use std::io::Write;
use std::path::Path;

use anyhow::{Context, Result};
use sagittal_model::motion_analysis::analyse;
use sagittal_model::motion_analysis::continuous::summarise_continuous;
use sagittal_model::MaxLoad;

use crate::cli::inputs::{self, with_posture_hint};
use crate::cli::motion as motion_input;
use crate::cli::{BodyArgs, ChoiceArgs, FormulationArg, MotionArgs, OutputArgs};
use crate::files::check_writable;
use crate::report::dynamic_case::DynamicCase;
use crate::report::figure::write_motion_plot;
use crate::units::Units;

/// What the dynamic commands read.
pub(crate) struct DynamicInputs<'a> {
    pub body: &'a BodyArgs,
    pub choices: &'a ChoiceArgs,
    pub formulation: FormulationArg,
    pub output: &'a OutputArgs,
    pub motion: &'a MotionArgs,
    pub allow_any_posture: bool,
    pub load: Option<&'a str>,
    pub csv: Option<&'a Path>,
    pub plot: Option<&'a Path>,
}

pub(crate) fn run(args: &DynamicInputs, command: &'static str, out: &mut dyn Write) -> Result<()> {
    let units: Units = args.output.units.into();
    for (option, path) in [("--csv", args.csv), ("--plot", args.plot)] {
        if let Some(path) = path {
            check_writable(
                if command == "max-load" {
                    "--figure"
                } else {
                    option
                },
                path,
            )?;
        }
    }
    let body = inputs::body(args.body, args.choices, units)?;
    let mut options = inputs::options(args.choices, units, args.allow_any_posture)?;
    options.formulation = inputs::formulation(args.formulation);
    let given_load = inputs::load(args.load, units)?;
    let motion = motion_input::motion(args.motion)?;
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
    let case = DynamicCase {
        command,
        body: &body,
        options: &options,
        pelvis_fraction: inputs::pelvis_fraction(args.choices)?,
        form: motion.form,
        fit: motion.motion.fitted_by().map(|f| f.name()),
        residual: motion.residual,
        start_time: motion.motion.start_time(),
        duration: motion.motion.duration(),
        motion: &motion.motion,
        analysis: &analysis,
        search: Some(search),
        safe_load_search,
        max_load,
        min_safe_load,
    };
    if let Some(path) = args.csv {
        let file =
            std::fs::File::create(path).with_context(|| format!("--csv {}", path.display()))?;
        case.write_csv(file)
            .with_context(|| format!("--csv {}", path.display()))?;
    }
    if let Some(path) = args.plot {
        write_motion_plot(path, &analysis).with_context(|| format!("{}", path.display()))?;
    }
    if args.output.json {
        serde_json::to_writer_pretty(&mut *out, &case.to_json())?;
        writeln!(out)?;
    } else {
        write!(out, "{}", case.to_text(units))?;
    }
    Ok(())
}
