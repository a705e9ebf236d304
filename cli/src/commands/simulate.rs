//! `sagittal simulate`: one of the rapier2d probes run on the same inputs as `static` and
//! `dynamic` — body, posture or motion, load, sampling — printed in their output shapes, so any
//! output of the model can be put beside the engine's with nothing but the CLI.
//!
//! What comes from where. The joint loads are the probe's (rapier's machinery, crate `sim`).
//! The L5/S1 figures are the probe's own: its L5/S1 force and moment resolved along its own
//! torso body's orientation by the sim's statement of the erector rule
//! ([`sagittal_sim::L5S1Stress`]), never the model's rule, so that they check it. The
//! joint positions and the link table are the model's geometry of the posture (the probes
//! report loads only); the link states (θ, ω, α) are the motion's, the model's *inputs*.
//!
//! The replay probe needs joint torques: it replays the inverse probe's joint moments on the
//! same motion (the forward–inverse round trip), so the loads printed are the inverse probe's
//! and the finding is the followed motion's deviation from the prescribed one, per instant.
//!
//! A probe that diverges or produces a non-finite number prints its metadata and health, no
//! loads, and returns a [`Finding`] (exit code 1). Impossible settings are input errors (exit
//! code 2) naming the option.

use std::io::Write;

use anyhow::Result;
use sagittal_model::critical::PostureChecks;
use sagittal_model::evaluation::resolve_posture;
use sagittal_model::motion_analysis::{link_motions, peak_of};
use sagittal_model::{evaluate_static, Body, Kinematics, LinkMotion, Options, Vec2, L5S1};

use crate::error::InputError;
use sagittal_sim::BodyLoads;
use sagittal_validation::cases;
use serde::Serialize;

use crate::args::fields;
use crate::args::inputs::{self, with_posture_hint};
use crate::args::motion as motion_input;
use crate::args::simulate::{
    check_probe_steps, expected_probe_work, probe_settings, replay_feedback, SimulateArgs,
};
use crate::commands::case;
use crate::commands::opensim::OpenSimOutputs;
use crate::error::Finding;
use crate::files::Files;
use crate::finite::check_output;
use crate::progress::{announce, Working};
use crate::render::dynamic_case::DynamicCase;
use crate::render::static_case;
use crate::units::Units;
use sagittal_validation::crosscheck::probe::{run_probe, run_tracking_probe, ProbeJson, ProbeRun};
use sagittal_validation::views::case::{InstantFigures, MotionRow};
use sagittal_validation::views::static_case::StaticCase;

/// The JSON schema of a probe run that produced no loads.
pub const FAILURE_SCHEMA: &str = "sagittal/simulate-failure/1";

/// `static`'s or `dynamic`'s document (`R`) with the probe.
#[derive(Debug, Serialize)]
pub struct Simulated<R> {
    #[serde(flatten)]
    pub report: R,
    pub probe: ProbeJson,
}

/// Writes a simulated case: the model's document with the probe as JSON, or its text with the
/// probe's.
fn write_simulated<R: Serialize>(
    out: &mut dyn Write,
    json: bool,
    what: &str,
    report: impl FnOnce() -> R,
    text: impl FnOnce() -> String,
    probe: ProbeJson,
) -> Result<()> {
    let document = Simulated {
        report: report(),
        probe,
    };
    check_output(&document)?;
    let probe = document.probe;
    if json {
        serde_json::to_writer_pretty(
            &mut *out,
            &Simulated {
                report: document.report,
                probe,
            },
        )?;
        writeln!(out)?;
    } else {
        // The model's printout opens with the line naming its menu option; `simulate` is not
        // that option, so its own line (the command and the probe) takes its place.
        let text = text();
        let rest = text.split_once('\n').map_or("", |(_, rest)| rest);
        writeln!(out, "{}", probe.title(what))?;
        write!(out, "{rest}")?;
        write!(out, "{}", probe.to_text())?;
    }
    Ok(())
}

/// A probe run without loads.
#[derive(Debug, Serialize)]
pub struct SimulateFailure {
    pub schema: &'static str,
    pub command: &'static str,
    pub probe: ProbeJson,
    pub messages: Vec<String>,
}

/// An instant's figures from the probe: the model's geometry of the posture, the probe's total
/// joint loads, and the probe's L5/S1 stress, checked against the limits (given inputs: the
/// stress and the comparison are the probe's); the posture judged at `link_angles` (degrees)
/// and trunk angle `theta8` by the model's `checks` of it.
fn probe_figures(
    body: &Body,
    motion: &LinkMotion,
    (link_angles, theta8, checks): (&[f64; 8], f64, PostureChecks),
    probe: &BodyLoads,
    load: f64,
    options: &Options,
    moving: bool,
) -> InstantFigures {
    // Positions only are read from these kinematics; with `moving` false the rates are
    // not read at all.
    let kinematics = if moving {
        Kinematics::new(body, motion, Vec2::zeros(), options.formulation)
    } else {
        Kinematics::at_rest(body, motion, Vec2::zeros(), options.formulation)
    };
    let limit = options.limit.newtons(body.anthropometry.sex);
    let stress = &probe.l5s1;
    let l5s1 = L5S1 {
        moment: stress.moment,
        muscle_force: stress.muscle_force,
        compression: stress.compression,
        shear: stress.shear,
        limit,
        within_limit: stress.compression <= limit,
        flexor_moment: stress.moment < 0.0,
        shear_limit: None,
        shear_within_limit: None,
    }
    .with_shear_limit(options.shear_limit.newtons());
    cases::figures(
        body,
        kinematics,
        load,
        probe.loads,
        l5s1,
        checks,
        link_angles,
        theta8,
    )
}

/// Writes the failure and returns the finding.
fn report_failure(run: &ProbeRun, json: bool, out: &mut dyn Write) -> Result<()> {
    let probe = ProbeJson::new(run);
    let message = format!(
        "the {} probe failed ({}): no loads reported",
        run.metadata.probe,
        run.health.describe()
    );
    if json {
        serde_json::to_writer_pretty(
            &mut *out,
            &SimulateFailure {
                schema: FAILURE_SCHEMA,
                command: "simulate",
                probe,
                messages: vec![message.clone()],
            },
        )?;
        writeln!(out)?;
    } else {
        writeln!(out, "{}", probe.title("the given case"))?;
        write!(out, "{}", probe.to_text())?;
        writeln!(out, "note: {message}")?;
    }
    Err(Finding(message).into())
}

/// `sagittal simulate`.
pub fn run(args: &SimulateArgs, out: &mut dyn Write) -> Result<()> {
    let units: Units = args.case.output.units.into();
    let (kind, settings) = probe_settings(
        &args.probe,
        args.dt.as_deref(),
        args.iterations.as_deref(),
        args.tolerance.as_deref(),
    )?;
    let feedback = replay_feedback(
        kind,
        args.feed_forward.as_deref(),
        args.natural_frequency.as_deref(),
        args.damping_ratio.as_deref(),
    )?;
    // The files it reads, so that an output of its own can never be one of them.
    let mut files = Files::new();
    if let Some(motion) = args.motion.motion.as_deref() {
        files.input("--motion", motion)?;
    }
    let body = inputs::body(&args.case.body, &args.case.choices, units)?;
    let mut options = inputs::options(&args.case.choices, units, args.allow_any_posture)?;
    options.formulation = inputs::formulation(args.dynamics.formulation);
    let load = inputs::load(args.case.load.as_deref(), units)?;
    let pelvis_fraction = inputs::pelvis_fraction(&args.case.choices)?;
    let load_choices = inputs::load_choices(&args.case.choices);
    let task = inputs::niosh_task(&args.case.niosh)?;

    if let Some(text) = &args.posture {
        if feedback.is_some() {
            return Err(InputError::new(
                "--feed-forward",
                "model",
                "a motion (--from/--to or --motion): the stabilised replay follows one",
            )
            .into());
        }
        let posture = inputs::posture(text)?;
        let link_angles = resolve_posture(&body, &posture, &options).map_err(with_posture_hint)?;
        let states = [(0.0, LinkMotion::at_rest(link_angles))];
        // A posture is one instant: nothing between samples.
        let run =
            run_probe(kind, &body, load, &states, None, &settings).map_err(fields::from_sim)?;
        let Some(loads) = &run.loads else {
            return report_failure(&run, args.case.output.json, out);
        };
        let model = evaluate_static(&body, &posture, load, &options)?;
        let posture_checks =
            cases::checks(&body, &model, &link_angles, posture.theta8, load_choices);
        let case = StaticCase {
            header: cases::header("simulate", &body, &options, pelvis_fraction, load_choices),
            posture,
            link_angles,
            figures: probe_figures(
                &body,
                &states[0].1,
                (&link_angles, posture.theta8, posture_checks),
                &loads[0],
                load,
                &options,
                false,
            ),
            max_load: None,
            min_safe_load: None,
            max_load_limited_by: None,
            niosh: cases::niosh(&body, &task, &model.kinematics, None, None, load)?,
        };
        return write_simulated(
            out,
            args.case.output.json,
            "a static posture",
            || case.to_json(),
            || static_case::text(&case, units),
            ProbeJson::new(&run),
        );
    }

    let m = &args.motion;
    if m.from.is_none() && m.motion.is_none() {
        return Err(InputError::new(
            "--posture/--from/--motion",
            "none given",
            "a static --posture ANGLES, or a motion: --from ANGLES --to ANGLES with --duration \
             or --mean-velocity, or --motion FILE",
        )
        .into());
    }
    let opensim_files = OpenSimOutputs::create(&mut files, &args.opensim_out)?;
    let motion = motion_input::motion(m, &body, &options, args.opensim_out.any())?;
    check_probe_steps(kind, &settings, &motion.times)?;
    let (work, seconds) = expected_probe_work(kind, &settings, &motion.times);
    announce("simulate", &work, seconds);
    let working = Working::start("simulate", seconds);
    let states =
        link_motions(&body, &motion.motion, &motion.times, &options).map_err(with_posture_hint)?;
    // The samples' own trajectory, so the constraint probe's targets between samples are exact.
    let lengths = &body.anthropometry.lengths;
    let trajectory = |t| {
        motion
            .motion
            .link_motion(t, options.trunk_split, lengths.pelvis, lengths.torso)
    };
    let run = match feedback {
        Some(feedback) => run_tracking_probe(
            &body,
            load,
            &states,
            &trajectory,
            &options,
            feedback,
            &settings,
        ),
        None => run_probe(kind, &body, load, &states, Some(&trajectory), &settings),
    }
    .map_err(fields::from_sim)?;
    drop(working);
    let Some(loads) = &run.loads else {
        return report_failure(&run, args.case.output.json, out);
    };
    let instant_checks =
        cases::checks_of_states(&body, &motion.motion, &states, load, &options, load_choices);
    let rows: Vec<MotionRow> = states
        .iter()
        .zip(loads)
        .zip(instant_checks)
        .map(|((&(t, m), l), c)| MotionRow {
            t,
            motion: m,
            figures: probe_figures(
                &body,
                &m,
                (
                    &m.angle.map(f64::to_degrees),
                    motion.motion.posture_at(t).theta8,
                    c,
                ),
                l,
                load,
                &options,
                true,
            ),
        })
        .collect();
    // The engine gives no safe-load interval (that is the model's exact solve), and a report
    // of its loads needs none: `simulate` is no max-load.
    let case = DynamicCase {
        header: cases::header("simulate", &body, &options, pelvis_fraction, load_choices),
        form: motion.form,
        fit: motion.motion.fitted_by().map(|f| f.name()),
        residual: motion.residual,
        start_time: motion.motion.start_time(),
        duration: motion.motion.duration(),
        rows: &rows,
        printed_peak: peak_of(rows.iter().map(|r| r.figures.l5s1.compression)),
        // The probe's peak is that of its instants: the model's search would not be the probe's.
        search: None,
        safe_load_search: None,
        max_load: None,
        min_safe_load: None,
        opensim: case::opensim_source(&motion, &options, m.motion.as_deref(), &motion.times),
        niosh: cases::niosh_of_motion(&body, &task, &motion.motion, &options, load)?,
    };
    write_simulated(
        out,
        args.case.output.json,
        "a motion",
        || case.to_json(),
        || case.to_text(units),
        ProbeJson::new(&run),
    )?;
    // After the document's finite check: the files hold the probe's figures it printed.
    opensim_files.write(&rows, "simulate", &options, motion.opensim_model)
}
