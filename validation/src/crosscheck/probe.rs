//! One rapier2d probe run on the model's inputs — body, load, the motion's link states — and
//! its metadata, health and loads as JSON and text, for `sagittal simulate` and the suite.
//!
//! What comes from where. The joint loads are the probe's (rapier's machinery, crate `sim`).
//! The replay probe needs joint torques: it replays the inverse probe's joint moments on the
//! same motion (the forward–inverse round trip), so the loads printed are the inverse probe's
//! and the finding is the followed motion's deviation from the prescribed one, per instant.

use std::fmt::Write as _;

use sagittal_model::links::JOINT_COUNT;
use sagittal_model::motion_analysis::analyse_states;
use sagittal_model::Options;
use sagittal_model::{Body, LinkMotion};
use sagittal_sim::{
    probe_body, probe_body_along, replay_body, replay_body_along, track_body_along, BodyLoads,
    BodyReplay, Feedback, Health, JointLoad, L5S1Stress, ProbeKind, ProbeMetadata, ProbeReport,
    ProbeSettings, SimError,
};
use serde::Serialize;

use crate::number::carried;

/// Where a `simulate` document's numbers come from.
pub const SOURCES: &str =
    "joint loads: the probe (rapier2d); l5s1: the probe's L5/S1 loads along the probe's own \
    torso orientation, by the sim's erector rule; positions and link table: the model's geometry of the posture \
    (the probes report loads only); link states: the motion (the model's inputs)";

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
            let (loads, inverse_metadata) = match inverse_on(body, load, states)? {
                Ok(found) => found,
                Err(failed) => return Ok(failed),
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
                torques_from: Some(inverse_metadata),
                followed: replay.output,
            })
        }
    }
}

/// The inverse probe at its exact default on `states`: its loads and metadata, or, when it
/// fails, its failure as the run's — a replay without the inverse probe's torques or forces
/// has nothing to report.
fn inverse_on(
    body: &Body,
    load: f64,
    states: &[(f64, LinkMotion)],
) -> Result<Result<(Vec<BodyLoads>, ProbeMetadata), ProbeRun>, SimError> {
    let inverse = probe_body(
        ProbeKind::Inverse,
        body,
        load,
        states,
        &ProbeSettings::default_for(ProbeKind::Inverse),
    )?;
    Ok(match inverse.output {
        Some(loads) => Ok((loads, inverse.metadata)),
        None => Err(ProbeRun {
            metadata: inverse.metadata,
            health: inverse.health,
            loads: None,
            torques_from: None,
            followed: None,
        }),
    })
}

/// Where a stabilised replay's document's numbers come from.
pub const TRACKING_SOURCES: &str =
    "joint moments: the stabilised replay (rapier2d) driven by the model's joint moments, each \
    the model's moment plus the feedback torque rapier needed at the instant to follow the \
    motion; joint forces: the inverse probe (rapier2d) on the same motion; l5s1: the moment and \
    force above along the motion's torso orientation, by the sim's erector rule; positions and \
    link table: the model's geometry";

/// The stabilised replay along `trajectory`, driven by the model's joint moments (under
/// `options`) at every step plus `feedback` on the prescribed motion, reported at `states`:
/// each joint's moment is the model's plus the feedback torque the replay's state called for
/// there — what the engine needed — and the forces the inverse probe's (the replay measures
/// no forces). The model's moments are those `validate`'s replay-motion section uses.
pub fn run_tracking_probe(
    body: &Body,
    load: f64,
    states: &[(f64, LinkMotion)],
    trajectory: &dyn Fn(f64) -> LinkMotion,
    options: &Options,
    feedback: Feedback,
    settings: &ProbeSettings,
) -> Result<ProbeRun, SimError> {
    let (loads, inverse_metadata) = match inverse_on(body, load, states)? {
        Ok(found) => found,
        Err(failed) => return Ok(failed),
    };
    let model_moments = |t: f64, m: &LinkMotion| {
        analyse_states(body, &[(t, *m)], load, options).map_or([f64::NAN; JOINT_COUNT], |a| {
            a.instants[0].evaluation.loads.moment
        })
    };
    let at = |t: f64| model_moments(t, &trajectory(t));
    let replay = track_body_along(body, load, states, &at, trajectory, feedback, settings)?;
    let loads = replay.output.as_ref().map(|f| {
        loads
            .iter()
            .zip(states)
            .zip(&f.feedback_torque)
            .map(|((l, (t, m)), fb)| {
                let ff = model_moments(*t, m);
                let mut l = *l;
                for j in 0..JOINT_COUNT {
                    l.loads.moment[j] = ff[j] + fb[j];
                }
                let l5s1 = sagittal_model::Joint::L5S1.index();
                l.l5s1 = L5S1Stress::from_joint_load(
                    &JointLoad {
                        force: l.loads.force[l5s1],
                        moment: l.loads.moment[l5s1],
                    },
                    l.l5s1.torso.y.atan2(l.l5s1.torso.x),
                );
                l
            })
            .collect()
    });
    Ok(ProbeRun {
        metadata: replay.metadata,
        health: replay.health,
        loads,
        torques_from: Some(inverse_metadata),
        followed: replay.output,
    })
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
    /// The replay's torques: the inverse probe that produced them (for the stabilised replay,
    /// the joint forces).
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
            sources: if run
                .followed
                .as_ref()
                .is_some_and(|f| !f.feedback_torque.is_empty())
            {
                TRACKING_SOURCES
            } else {
                SOURCES
            },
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
    /// The first line of `simulate`'s printout: the command and its probe, for `what` (a
    /// static posture, a motion).
    pub fn title(&self, what: &str) -> String {
        format!(
            "sagittal simulate — the {} probe (rapier2d {} {}) on {what}: the engine's joint \
             loads in the model's report",
            self.metadata.probe, self.metadata.rapier_version, self.metadata.precision
        )
    }

    pub fn to_text(&self) -> String {
        let m = &self.metadata;
        let mut s = String::new();
        let _ = writeln!(
            s,
            "Probe: {} (rapier2d {} {}), dt {} s (requested {} s), {} iteration(s), {} \
             steps, {:.3} s; health: {}",
            m.probe,
            m.rapier_version,
            m.precision,
            carried(m.dt),
            carried(m.requested_dt),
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
        if let (Some(t), true) = (&self.torques_from, self.sources == TRACKING_SOURCES) {
            let _ = writeln!(
                s,
                "Replayed torques: the model's joint moments plus PD feedback on the motion; \
                 joint forces from the {} probe (dt {} s)",
                t.probe,
                carried(t.dt)
            );
        } else if let Some(t) = &self.torques_from {
            let _ = writeln!(
                s,
                "Replayed torques: the {} probe's joint moments on the same motion (dt {} s)",
                t.probe,
                carried(t.dt)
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
        crate::number::without_negative_zeros(&s)
    }
}
