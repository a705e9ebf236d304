//! `sagittal static` (menu option 3) and `max-load` on a posture (menu option 4): evaluate the
//! posture, solve the safe load where asked, print the report and draw the figure.

use std::io::Write;
use std::path::Path;

use anyhow::Result;

use crate::args::inputs::{self, with_posture_hint};
use crate::args::{CaseArgs, FormulationArg};
use crate::files::Files;
use crate::finite::check_output;
use crate::render::figure::stick_figure_svg;
use crate::render::static_case;
use crate::units::Units;
use sagittal_validation::cases::{self, StaticCommand, StaticRequest};

/// What the static commands read, from whichever subcommand's arguments.
pub(crate) struct StaticInputs<'a> {
    /// The body, load, choices and output (`max-load` has refused a load before).
    pub case: &'a CaseArgs,
    pub formulation: Option<FormulationArg>,
    pub posture: &'a str,
    pub allow_any_posture: bool,
    pub figure: Option<&'a Path>,
}

pub(crate) fn run(args: &StaticInputs, command: &'static str, out: &mut dyn Write) -> Result<()> {
    let units: Units = args.case.output.units.into();
    let figure = Files::new().output_if("--figure", args.figure)?;
    let body = inputs::body(&args.case.body, &args.case.choices, units)?;
    let mut options = inputs::options(&args.case.choices, units, args.allow_any_posture)?;
    if let Some(f) = args.formulation {
        options.formulation = inputs::formulation(f);
    }
    let posture = inputs::posture(args.posture)?;
    let request = StaticRequest {
        command: if command == "max-load" {
            StaticCommand::MaxLoad
        } else {
            StaticCommand::Static
        },
        body: &body,
        options: &options,
        posture,
        load: inputs::load(args.case.load.as_deref(), units)?,
        pelvis_fraction: inputs::pelvis_fraction(&args.case.choices)?,
        load_choices: inputs::load_choices(&args.case.choices),
        task: inputs::niosh_task(&args.case.niosh)?,
    };
    let case = cases::static_case(&request).map_err(with_posture_hint)?;

    let document = case.to_json();
    check_output(&document)?;
    if let Some(figure) = figure {
        let l = &case.figures.l5s1;
        let f = units.force();
        let caption = format!(
            "L5/S1 compression {:.0} {s}, limit {:.0} {s} ({})",
            f.to_user(l.compression),
            f.to_user(l.limit),
            if l.within_limit { "within" } else { "over" },
            s = f.symbol
        );
        let svg = stick_figure_svg(&case.figures.kinematics, case.figures.load, &caption, units)?;
        figure.write_bytes(svg.as_bytes())?;
    }

    if args.case.output.json {
        serde_json::to_writer_pretty(&mut *out, &document)?;
        writeln!(out)?;
    } else {
        write!(out, "{}", static_case::text(&case, units))?;
    }
    Ok(())
}
