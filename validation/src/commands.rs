//! The subcommands: glue from parsed arguments to the model and back to a printout, a JSON
//! document or a file. No mechanics here: every number comes from `sagittal_model`.

use std::io::Write;
use std::path::Path;

use anyhow::{Context, Result};
use sagittal_model::evaluation::resolve_posture;
use sagittal_model::motion_analysis::analyse;
use sagittal_model::{evaluate_static, Formulation, MaxLoad, ModelError};

use crate::cli::{
    BodyArgs, ChoiceArgs, Cli, Command, DiffArgs, FormulationArg, GoldenArgs, MotionArgs,
    OutputArgs, ReproduceWhat,
};
use crate::dynamic_report::DynamicCase;
use crate::figure::{write_fig5_plot, write_motion_plot, write_stick_figure};
use crate::finding::Finding;
use crate::golden;
use crate::inputs;
use crate::motion_input;
use crate::reproduce;
use crate::static_report::StaticCase;
use crate::units::Units;

/// Runs one parsed command line, writing its output to `out`. Every error is the user's to
/// fix (bad input or an unwritable file): the binary exits with code 2.
pub fn run(cli: Cli, out: &mut dyn Write) -> Result<()> {
    match cli.command {
        Command::Static(args) => run_static(
            &StaticInputs {
                body: &args.body,
                choices: &args.choices,
                formulation: None,
                output: &args.output,
                posture: &args.posture,
                allow_any_posture: args.allow_any_posture,
                load: args.load.as_deref(),
                figure: args.figure.as_deref(),
            },
            "static",
            out,
        ),
        Command::MaxLoad(args) => {
            if let Some(load) = &args.load {
                return Err(ModelError::new(
                    "--load",
                    load,
                    "no --load with max-load, which solves for the load",
                )
                .into());
            }
            if args.dynamic {
                run_dynamic(
                    &DynamicInputs {
                        body: &args.body,
                        choices: &args.choices,
                        formulation: args.dynamics.formulation,
                        output: &args.output,
                        motion: &args.motion,
                        allow_any_posture: args.allow_any_posture,
                        load: None,
                        csv: None,
                        plot: args.figure.as_deref(),
                    },
                    "max-load",
                    out,
                )
            } else {
                let posture = args.posture.as_deref().unwrap_or_default();
                run_static(
                    &StaticInputs {
                        body: &args.body,
                        choices: &args.choices,
                        formulation: Some(args.dynamics.formulation),
                        output: &args.output,
                        posture,
                        allow_any_posture: args.allow_any_posture,
                        load: None,
                        figure: args.figure.as_deref(),
                    },
                    "max-load",
                    out,
                )
            }
        }
        Command::Dynamic(args) => run_dynamic(
            &DynamicInputs {
                body: &args.body,
                choices: &args.choices,
                formulation: args.dynamics.formulation,
                output: &args.output,
                motion: &args.motion,
                allow_any_posture: args.allow_any_posture,
                load: args.load.as_deref(),
                csv: args.csv.as_deref(),
                plot: args.plot.as_deref(),
            },
            "dynamic",
            out,
        ),
        Command::Critical(args) => crate::critical_report::run(&args, out),
        Command::Golden(args) => run_golden(&args, out),
        Command::Diff(args) => run_diff(&args, out),
        Command::Simulate(args) => crate::simulate::run(&args, out),
        Command::Validate(args) => crate::validate::run(&args, out),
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
            ReproduceWhat::Fig5 { json, plot } => {
                if let Some(path) = &plot {
                    check_writable("--plot", path)?;
                }
                let report = reproduce::fig5::report()?;
                if let Some(path) = &plot {
                    write_fig5_plot(path, &report)?;
                }
                if json {
                    serde_json::to_writer_pretty(&mut *out, &report)?;
                    writeln!(out)?;
                } else {
                    write!(out, "{}", reproduce::fig5::text(&report))?;
                }
                Ok(())
            }
        },
    }
}

fn print_changes(out: &mut dyn Write, what: &str, changes: &[golden::Change]) -> Result<()> {
    if changes.is_empty() {
        writeln!(out, "{what}: no channel moved")?;
    }
    for c in changes {
        if c.path == "(new file)" {
            writeln!(out, "{what}: written (it was not there)")?;
            continue;
        }
        writeln!(
            out,
            "{what}: {} moved by {:.3e} ({:.3e} of its scale)",
            c.path, c.max_abs, c.max_rel
        )?;
    }
    Ok(())
}

fn run_golden(args: &GoldenArgs, out: &mut dyn Write) -> Result<()> {
    if args.update {
        for (name, changes) in golden::update(&args.dir)? {
            print_changes(out, &name, &changes)?;
        }
        return Ok(());
    }
    let mut moved = 0;
    for (name, file) in golden::compute()? {
        let path = args.dir.join(&name);
        let old = golden::read_json(&path)?;
        golden::check_schema(&old, &path)?;
        let changes = golden::compare(&old, &serde_json::to_value(&file)?, golden::TOLERANCE);
        print_changes(out, &name, &changes)?;
        moved += changes.len();
    }
    if moved > 0 {
        return Err(Finding(format!(
            "{moved} channel(s) moved beyond {:e}; `sagittal golden --update` accepts them",
            golden::TOLERANCE
        ))
        .into());
    }
    Ok(())
}

fn run_diff(args: &DiffArgs, out: &mut dyn Write) -> Result<()> {
    let tolerance = inputs::parse_number("--tolerance", &args.tolerance)?;
    if tolerance < 0.0 {
        return Err(ModelError::new(
            "--tolerance",
            tolerance,
            "a relative tolerance of 0 or more",
        )
        .into());
    }
    let (a, b) = (golden::read_json(&args.a)?, golden::read_json(&args.b)?);
    golden::check_same_schema(&a, &b, "")?;
    let changes = golden::compare(&a, &b, tolerance);
    print_changes(out, "diff", &changes)?;
    if !changes.is_empty() {
        return Err(Finding(format!(
            "{} channel(s) moved beyond {tolerance:e}",
            changes.len()
        ))
        .into());
    }
    Ok(())
}

/// Rejects an output path whose directory does not exist, before any work is done.
pub fn check_writable(option: &str, path: &std::path::Path) -> Result<(), ModelError> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => std::path::Path::new("."),
    };
    if dir.is_dir() {
        Ok(())
    } else {
        Err(ModelError::new(
            option,
            path.display(),
            "a file path in an existing directory",
        ))
    }
}

/// Adds the way out to a range-of-motion error.
pub(crate) fn with_posture_hint(e: ModelError) -> ModelError {
    if e.field.contains("posture (") {
        ModelError {
            expected: format!("{}; --allow-any-posture accepts it", e.expected),
            ..e
        }
    } else {
        e
    }
}

/// What the static commands read, from whichever subcommand's arguments.
struct StaticInputs<'a> {
    body: &'a BodyArgs,
    choices: &'a ChoiceArgs,
    formulation: Option<FormulationArg>,
    output: &'a OutputArgs,
    posture: &'a str,
    allow_any_posture: bool,
    load: Option<&'a str>,
    figure: Option<&'a Path>,
}

/// What the dynamic commands read.
struct DynamicInputs<'a> {
    body: &'a BodyArgs,
    choices: &'a ChoiceArgs,
    formulation: FormulationArg,
    output: &'a OutputArgs,
    motion: &'a MotionArgs,
    allow_any_posture: bool,
    load: Option<&'a str>,
    csv: Option<&'a Path>,
    plot: Option<&'a Path>,
}

fn formulation(arg: FormulationArg) -> Formulation {
    match arg {
        FormulationArg::NewtonEuler => Formulation::NewtonEuler,
        FormulationArg::Literal => Formulation::Literal,
    }
}

fn run_dynamic(args: &DynamicInputs, command: &'static str, out: &mut dyn Write) -> Result<()> {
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
    options.formulation = formulation(args.formulation);
    let given_load = inputs::load(args.load, units)?;
    let motion = motion_input::motion(args.motion)?;
    let mut analysis = analyse(&body, &motion.motion, &motion.times, given_load, &options)
        .map_err(with_posture_hint)?;
    let (max_load, min_safe_load) = if command == "max-load" {
        let safe = analysis.safe_loads;
        let max = safe.max_load();
        let at = match max {
            MaxLoad::Largest(w) => w,
            _ => safe.smallest_above_zero().unwrap_or(0.0),
        };
        // The joint loads shown are those with the largest safe load in the hands.
        analysis = analyse(&body, &motion.motion, &motion.times, at, &options)?;
        (Some(max), safe.smallest_above_zero())
    } else {
        (None, None)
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
        analysis: &analysis,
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

fn run_static(args: &StaticInputs, command: &'static str, out: &mut dyn Write) -> Result<()> {
    let units: Units = args.output.units.into();
    if let Some(path) = args.figure {
        check_writable("--figure", path)?;
    }
    let body = inputs::body(args.body, args.choices, units)?;
    let mut options = inputs::options(args.choices, units, args.allow_any_posture)?;
    if let Some(f) = args.formulation {
        options.formulation = formulation(f);
    }
    let posture = inputs::posture(args.posture)?;
    let link_angles = resolve_posture(&body, &posture, &options).map_err(with_posture_hint)?;
    let given_load = inputs::load(args.load, units)?;

    // max-load reports the joint loads with the largest safe load in the hands.
    let unloaded = evaluate_static(&body, &posture, given_load, &options)?;
    let (evaluation, max_load, min_safe_load) = if command == "max-load" {
        let safe = unloaded.safe_loads();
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
        pelvis_fraction: inputs::pelvis_fraction(args.choices)?,
        posture,
        link_angles,
        evaluation,
        max_load,
        min_safe_load,
    };

    if let Some(path) = args.figure {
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
