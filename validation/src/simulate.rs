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

use std::fmt::Write as _;
use std::io::Write;
use std::str::FromStr;

use anyhow::Result;
use clap::Args;
use sagittal_model::evaluation::resolve_posture;
use sagittal_model::links::JOINT_COUNT;
use sagittal_model::motion_analysis::{link_motions, DynamicAnalysis, Instant};
use sagittal_model::{
    Body, Evaluation, Kinematics, L5S1Shares, LinkMotion, ModelError, Options, SafeLoadInterval,
    Vec2, L5S1,
};
use sagittal_sim::{
    probe_body, probe_body_along, replay_body, replay_body_along, BodyLoads, BodyReplay, Health,
    ProbeKind, ProbeMetadata, ProbeReport, ProbeSettings, SimError,
};
use serde::Serialize;

use crate::cli::{BodyArgs, ChoiceArgs, DynamicChoiceArgs, MotionArgs, OutputArgs};
use crate::commands::with_posture_hint;
use crate::dynamic_report::DynamicCase;
use crate::finding::Finding;
use crate::inputs::{self, parse_number};
use crate::motion_input;
use crate::static_report::StaticCase;
use crate::units::Units;

/// Where a `simulate` document's numbers come from.
pub const SOURCES: &str =
    "joint loads: the probe (rapier2d); l5s1: the probe's L5/S1 loads along the probe's own \
    torso orientation, by the sim's erector rule; positions and link table: the model's geometry of the posture \
    (the probes report loads only); link states: the motion (the model's inputs)";

/// The JSON schema of a probe run that produced no loads.
pub const FAILURE_SCHEMA: &str = "sagittal/simulate-failure/1";

/// Options of `simulate`: those of `static` and `dynamic`, and the probe's.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// inverse (reduced coordinates, Q = M·(q̈ − a)), replay (forward dynamics driven by the
    /// inverse probe's torques) or constraint (impulse joints with position motors).
    #[arg(long, value_name = "PROBE")]
    pub probe: String,

    /// rapier's time step, s (default: 1e-9 for inverse, 1e-3 for replay and constraint). It
    /// is shortened where needed so that a whole number of steps spans each sampling interval.
    #[arg(long, value_name = "DT", allow_hyphen_values = true)]
    pub dt: Option<String>,

    /// Solver iterations per step, exactly (constraint only; inverse and replay have no
    /// constraints to iterate on and do not use it). Without it the constraint probe iterates
    /// until converged: from 4000, doubling until the joint loads change by less than
    /// --tolerance, its achieved residual in the metadata; with both, the doubling starts here.
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub iterations: Option<String>,

    /// The constraint probe's convergence tolerance, relative to the largest load (default
    /// 1e-6): it refuses (exit code 1) if the loads still change by more at 64000 iterations.
    #[arg(long, value_name = "REL", allow_hyphen_values = true)]
    pub tolerance: Option<String>,

    #[command(flatten)]
    pub body: BodyArgs,

    /// A static posture θ1,θ2,θ8,θ5,θ6,θ7 (degrees): one instant at rest. Without it, a
    /// motion (--from/--to or --motion).
    #[arg(
        long,
        value_name = "ANGLES",
        allow_hyphen_values = true,
        conflicts_with_all = ["from", "to", "motion", "duration", "mean_velocity", "samples", "step", "smoothing"]
    )]
    pub posture: Option<String>,

    #[command(flatten)]
    pub motion: MotionArgs,

    /// Accept postures outside the ranges of motion.
    #[arg(long)]
    pub allow_any_posture: bool,

    /// Weight held at the grip, N (lbf with --units us); its mass moves with the grip.
    #[arg(long, value_name = "FORCE", allow_hyphen_values = true)]
    pub load: Option<String>,

    #[command(flatten)]
    pub choices: ChoiceArgs,

    /// Accepted so that a `dynamic` command line runs unchanged; the engine has no
    /// formulation, and it is only echoed in the choices.
    #[command(flatten)]
    pub dynamics: DynamicChoiceArgs,

    #[command(flatten)]
    pub output: OutputArgs,
}

/// A sim input error as the CLI names it: `--dt`, `--iterations`, `--tolerance`, `--probe`.
fn option_error(e: SimError) -> ModelError {
    match e {
        SimError::Invalid {
            field,
            value,
            expected,
        } => {
            let field = match field.as_str() {
                "dt" | "iterations" | "tolerance" | "probe" => format!("--{field}"),
                _ => field,
            };
            ModelError::new(field, value, expected)
        }
        SimError::Model(e) => e,
    }
}

/// The probe and its settings from the command line, checked.
pub fn probe_settings(
    probe: &str,
    dt: Option<&str>,
    iterations: Option<&str>,
    tolerance: Option<&str>,
) -> Result<(ProbeKind, ProbeSettings), ModelError> {
    let kind = ProbeKind::from_str(probe.trim()).map_err(option_error)?;
    let mut settings = ProbeSettings::default_for(kind);
    if let Some(dt) = dt {
        settings.dt = parse_number("--dt", dt)?;
    }
    if let Some(n) = iterations {
        settings.iterations = n.trim().parse::<usize>().map_err(|_| {
            ModelError::new(
                "--iterations",
                format!("'{n}'"),
                "a whole number of solver iterations, 1 or more",
            )
        })?;
        // An explicit count is a fixed count unless a tolerance asks for convergence.
        settings.convergence = None;
    }
    if let Some(tol) = tolerance {
        if kind != ProbeKind::Constraint {
            return Err(ModelError::new(
                "--tolerance",
                tol,
                "no value: only the constraint probe iterates to a tolerance",
            ));
        }
        settings.convergence = Some(parse_number("--tolerance", tol)?);
    }
    let settings = settings.validate().map_err(option_error)?;
    Ok((kind, settings))
}

/// What a probe run produced: the loads per instant, with the replay's followed motion.
pub struct ProbeRun {
    pub metadata: ProbeMetadata,
    pub health: Health,
    /// `None` exactly when `health` is not ok.
    pub loads: Option<Vec<BodyLoads>>,
    /// For the replay: the inverse probe that supplied the torques.
    pub torques_from: Option<ProbeMetadata>,
    /// For the replay: the motion it followed.
    pub followed: Option<BodyReplay>,
}

/// Runs `kind` on `body` with `load` newtons along `states`, sampled from `trajectory` when
/// given (the constraint probe then takes its motor targets between samples from it). For the
/// replay, the torques are the inverse probe's joint moments, at the inverse probe's default
/// (exact) dt, on the trajectory at every replay step when given, else on the states (linear
/// between them); the replay itself runs at `settings`.
pub fn run_probe(
    kind: ProbeKind,
    body: &Body,
    load: f64,
    states: &[(f64, LinkMotion)],
    trajectory: Option<&dyn Fn(f64) -> LinkMotion>,
    settings: &ProbeSettings,
) -> Result<ProbeRun, SimError> {
    let from_report = |r: ProbeReport<Vec<BodyLoads>>| ProbeRun {
        metadata: r.metadata,
        health: r.health,
        loads: r.output,
        torques_from: None,
        followed: None,
    };
    match kind {
        ProbeKind::Inverse | ProbeKind::Constraint => Ok(from_report(probe_body_along(
            kind, body, load, states, trajectory, settings,
        )?)),
        ProbeKind::Replay => {
            let inverse = probe_body(
                ProbeKind::Inverse,
                body,
                load,
                states,
                &ProbeSettings::default_for(ProbeKind::Inverse),
            )?;
            let Some(loads) = inverse.output else {
                // The torques could not be obtained: the inverse probe's failure is the run's.
                return Ok(from_report(ProbeReport {
                    metadata: inverse.metadata,
                    health: inverse.health,
                    output: None,
                }));
            };
            let replay = match trajectory {
                // Each replay step driven by the inverse probe's moments at its own instant:
                // no torque interpolation between samples. A failure there is a NaN row, which
                // the replay reports as its health.
                Some(f) => {
                    let at = |t: f64| {
                        probe_body(
                            ProbeKind::Inverse,
                            body,
                            load,
                            &[(t, f(t))],
                            &ProbeSettings::default_for(ProbeKind::Inverse),
                        )
                        .ok()
                        .and_then(|r| r.output)
                        .map_or([f64::NAN; JOINT_COUNT], |l| l[0].loads.moment)
                    };
                    replay_body_along(body, load, states, &at, settings)?
                }
                // Torques at the samples only: linear between them.
                None => {
                    let torques: Vec<[f64; JOINT_COUNT]> =
                        loads.iter().map(|l| l.loads.moment).collect();
                    replay_body(body, load, states, &torques, settings)?
                }
            };
            let ok = replay.health.is_ok();
            Ok(ProbeRun {
                metadata: replay.metadata,
                health: replay.health,
                loads: ok.then_some(loads),
                torques_from: Some(inverse.metadata),
                followed: replay.output,
            })
        }
    }
}

#[derive(Debug, Serialize)]
pub struct HealthJson {
    /// `ok`, `non-finite`, `diverged` or `not-converged`.
    pub status: &'static str,
    pub message: String,
    /// s, where the probe failed.
    pub t: Option<f64>,
    pub quantity: Option<String>,
    pub value: Option<f64>,
    pub limit: Option<f64>,
}

impl From<&Health> for HealthJson {
    fn from(h: &Health) -> Self {
        let message = h.describe();
        match h {
            Health::Ok => HealthJson {
                status: "ok",
                message,
                t: None,
                quantity: None,
                value: None,
                limit: None,
            },
            Health::NonFinite { t, quantity } => HealthJson {
                status: "non-finite",
                message,
                t: Some(*t),
                quantity: Some(quantity.clone()),
                value: None,
                limit: None,
            },
            Health::Diverged {
                t,
                quantity,
                value,
                limit,
            } => HealthJson {
                status: "diverged",
                message,
                t: Some(*t),
                quantity: Some(quantity.clone()),
                value: Some(*value),
                limit: Some(*limit),
            },
            Health::NotConverged {
                residual,
                tolerance,
                ..
            } => HealthJson {
                status: "not-converged",
                message,
                t: None,
                quantity: Some("joint-load change between the last two iteration counts".into()),
                value: Some(*residual),
                limit: Some(*tolerance),
            },
        }
    }
}

#[derive(Debug, Serialize)]
pub struct MetadataJson {
    pub probe: &'static str,
    pub rapier_version: &'static str,
    pub precision: &'static str,
    /// s
    pub requested_dt: f64,
    /// s: the largest step actually taken.
    pub dt: f64,
    pub iterations: usize,
    /// The converging constraint probe's achieved residual: the largest change of the joint
    /// loads between its last two iteration counts, relative to the largest load; absent
    /// for a fixed count.
    pub residual: Option<f64>,
    pub steps: usize,
    pub sampling: &'static str,
    /// s
    pub wall_time: f64,
}

impl From<&ProbeMetadata> for MetadataJson {
    fn from(m: &ProbeMetadata) -> Self {
        MetadataJson {
            probe: m.probe.name(),
            rapier_version: m.rapier_version,
            precision: m.precision,
            requested_dt: m.requested_dt,
            dt: m.dt,
            iterations: m.iterations,
            residual: m.residual,
            steps: m.steps,
            sampling: m.sampling,
            wall_time: m.wall_time.as_secs_f64(),
        }
    }
}

/// The replay's followed motion at one instant.
#[derive(Debug, Serialize)]
pub struct FollowedJson {
    /// s
    pub t: f64,
    /// degrees: max over links of |θ followed − θ prescribed|.
    pub angle_deviation: f64,
    /// deg/s: max over links of |ω followed − ω prescribed|.
    pub omega_deviation: f64,
    /// degrees, the links from the lower leg to the hand.
    pub angles: Vec<f64>,
}

/// The `probe` object added to the static and dynamic documents.
#[derive(Debug, Serialize)]
pub struct ProbeJson {
    #[serde(flatten)]
    pub metadata: MetadataJson,
    pub health: HealthJson,
    /// Where the document's numbers come from.
    pub sources: &'static str,
    /// The replay's torques: the inverse probe that produced them.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub torques_from: Option<MetadataJson>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub followed: Option<Vec<FollowedJson>>,
}

impl ProbeJson {
    pub fn new(run: &ProbeRun) -> Self {
        ProbeJson {
            metadata: MetadataJson::from(&run.metadata),
            health: HealthJson::from(&run.health),
            sources: SOURCES,
            torques_from: run.torques_from.as_ref().map(MetadataJson::from),
            followed: run.followed.as_ref().map(|f| {
                f.samples
                    .iter()
                    .zip(f.angle_deviation.iter().zip(&f.omega_deviation))
                    .map(|(s, (da, dw))| FollowedJson {
                        t: s.t,
                        angle_deviation: da.to_degrees(),
                        omega_deviation: dw.to_degrees(),
                        angles: s.angle.iter().map(|a| a.to_degrees()).collect(),
                    })
                    .collect()
            }),
        }
    }

    /// The printed probe lines.
    pub fn to_text(&self) -> String {
        let m = &self.metadata;
        let mut s = String::new();
        let _ = writeln!(
            s,
            "Probe: {} (rapier2d {} {}), dt {:e} s (requested {:e} s), {} iteration(s), {} \
             steps, {:.3} s; health: {}",
            m.probe,
            m.rapier_version,
            m.precision,
            m.dt,
            m.requested_dt,
            m.iterations,
            m.steps,
            m.wall_time,
            self.health.message
        );
        if let Some(r) = m.residual {
            let _ = writeln!(
                s,
                "Probe convergence: the joint loads change by {r:.2e} of the largest load from \
                 {} to {} iterations",
                m.iterations / 2,
                m.iterations
            );
        }
        let _ = writeln!(s, "Probe sampling: {}", m.sampling);
        let _ = writeln!(s, "Sources: {}", self.sources);
        if let Some(t) = &self.torques_from {
            let _ = writeln!(
                s,
                "Replayed torques: the {} probe's joint moments on the same motion (dt {:e} s)",
                t.probe, t.dt
            );
        }
        if let Some(f) = &self.followed {
            let _ = writeln!(
                s,
                "Followed motion, deviation from the prescribed one (max over links):"
            );
            for i in f {
                let _ = writeln!(
                    s,
                    "  t = {:.4} s: |Δθ| {:.3e} deg, |Δω| {:.3e} deg/s",
                    i.t, i.angle_deviation, i.omega_deviation
                );
            }
        }
        s
    }
}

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
    report: impl FnOnce() -> R,
    text: impl FnOnce() -> String,
    probe: ProbeJson,
) -> Result<()> {
    if json {
        serde_json::to_writer_pretty(
            &mut *out,
            &Simulated {
                report: report(),
                probe,
            },
        )?;
        writeln!(out)?;
    } else {
        write!(out, "{}", text())?;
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

/// An instant's evaluation with the probe's loads: the model's geometry of the posture, the
/// probe's total joint loads, and the probe's L5/S1 stress, checked against the limit.
fn probe_evaluation(
    body: &Body,
    motion: &LinkMotion,
    probe: &BodyLoads,
    load: f64,
    options: &Options,
    moving: bool,
) -> Evaluation {
    // Positions only are read from these kinematics; with `moving` false the rates are
    // not read at all.
    let kinematics = if moving {
        Kinematics::new(body, motion, Vec2::zeros(), options.formulation, None)
    } else {
        Kinematics::at_rest(body, motion, Vec2::zeros(), options.formulation, None)
    };
    let limit = options.limit.newtons(body.anthropometry.sex);
    let stress = &probe.l5s1;
    Evaluation {
        kinematics,
        load,
        loads: probe.loads,
        l5s1: L5S1 {
            moment: stress.moment,
            muscle_force: stress.muscle_force,
            compression: stress.compression,
            shear: stress.shear,
            limit,
            within_limit: stress.compression <= limit,
            flexor_moment: stress.moment < 0.0,
        },
        l5s1_shares: L5S1Shares::NOT_SPLIT,
    }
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
        write!(out, "{}", probe.to_text())?;
        writeln!(out, "note: {message}")?;
    }
    Err(Finding(message).into())
}

/// `sagittal simulate`.
pub fn run(args: &SimulateArgs, out: &mut dyn Write) -> Result<()> {
    let units: Units = args.output.units.into();
    let (kind, settings) = probe_settings(
        &args.probe,
        args.dt.as_deref(),
        args.iterations.as_deref(),
        args.tolerance.as_deref(),
    )?;
    let body = inputs::body(&args.body, &args.choices, units)?;
    let mut options = inputs::options(&args.choices, units, args.allow_any_posture)?;
    options.formulation = match args.dynamics.formulation {
        crate::cli::FormulationArg::NewtonEuler => sagittal_model::Formulation::NewtonEuler,
        crate::cli::FormulationArg::Literal => sagittal_model::Formulation::Literal,
    };
    let load = inputs::load(args.load.as_deref(), units)?;
    let pelvis_fraction = inputs::pelvis_fraction(&args.choices)?;

    if let Some(text) = &args.posture {
        let posture = inputs::posture(text)?;
        let link_angles = resolve_posture(&body, &posture, &options).map_err(with_posture_hint)?;
        let states = [(0.0, LinkMotion::at_rest(link_angles))];
        // A posture is one instant: nothing between samples.
        let run = run_probe(kind, &body, load, &states, None, &settings).map_err(option_error)?;
        let Some(loads) = &run.loads else {
            return report_failure(&run, args.output.json, out);
        };
        let evaluation = probe_evaluation(&body, &states[0].1, &loads[0], load, &options, false);
        let case = StaticCase {
            command: "simulate",
            body: &body,
            options: &options,
            pelvis_fraction,
            posture,
            link_angles,
            evaluation,
            max_load: None,
            min_safe_load: None,
        };
        return write_simulated(
            out,
            args.output.json,
            || case.to_json(),
            || case.to_text(units),
            ProbeJson::new(&run),
        );
    }

    let m = &args.motion;
    if m.from.is_none() && m.motion.is_none() {
        return Err(ModelError::new(
            "--posture/--from/--motion",
            "none given",
            "a static --posture ANGLES, or a motion: --from ANGLES --to ANGLES with --duration \
             or --mean-velocity, or --motion FILE",
        )
        .into());
    }
    let motion = motion_input::motion(m)?;
    let states =
        link_motions(&body, &motion.motion, &motion.times, &options).map_err(with_posture_hint)?;
    // The samples' own trajectory, so the constraint probe's targets between samples are exact.
    let lengths = &body.anthropometry.lengths;
    let trajectory = |t| {
        motion
            .motion
            .link_motion(t, options.trunk_split, lengths.pelvis, lengths.torso)
    };
    let run = run_probe(kind, &body, load, &states, Some(&trajectory), &settings)
        .map_err(option_error)?;
    let Some(loads) = &run.loads else {
        return report_failure(&run, args.output.json, out);
    };
    let instants: Vec<Instant> = states
        .iter()
        .zip(loads)
        .map(|(&(t, m), l)| Instant {
            t,
            motion: m,
            evaluation: probe_evaluation(&body, &m, l, load, &options, true),
        })
        .collect();
    let peak = sagittal_model::motion_analysis::peak_index(&instants);
    let analysis = DynamicAnalysis {
        instants,
        peak,
        // The engine gives no safe-load interval (that is the model's exact solve); the
        // dynamic report reads it only for max-load, which `simulate` is not.
        safe_loads: SafeLoadInterval::ALL,
    };
    let case = DynamicCase {
        command: "simulate",
        body: &body,
        options: &options,
        pelvis_fraction,
        form: motion.form,
        fit: motion.motion.fitted_by().map(|f| f.name()),
        residual: motion.residual,
        start_time: motion.motion.start_time(),
        duration: motion.motion.duration(),
        analysis: &analysis,
        max_load: None,
        min_safe_load: None,
    };
    write_simulated(
        out,
        args.output.json,
        || case.to_json(),
        || case.to_text(units),
        ProbeJson::new(&run),
    )
}
