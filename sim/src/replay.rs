//! The replay probe: forward dynamics, the forward half of the forward–inverse round trip. The
//! chain, as a rapier multibody with revolute joints, starts in the motion's initial state and
//! is driven by the given joint torques alone (applied as equal and opposite torques on each
//! joint's two links, which in reduced coordinates load that joint's angle only); rapier
//! integrates. The output is the motion it actually follows at the sample instants and its
//! deviation from the prescribed motion.
//!
//! Steps: each sampling interval is split into a whole number of steps no longer than the
//! requested dt, so the probe lands on every sample instant and reports there, never
//! interpolated. Each step is driven by the torque at its start, from the torques as a
//! function of time when the caller has them ([`Torques::Exact`], [`probe_along`]) — then the
//! error is rapier's own: semi-implicit Euler, first order in dt — or else ([`Torques::Sampled`],
//! [`probe`]) linear between the torque samples, an O(h²·τ'') torque error for a sampling step
//! h that does not shrink with dt and, with coarse sampling, sets the replay's error.

use crate::chain::Chain;
use crate::error::SimError;
use crate::motion::{check_motion, ChainSample};
use crate::report::{Health, ProbeMetadata, ProbeReport};
use crate::settings::{steps_per_interval, ProbeKind, ProbeSettings};
use crate::world::{MultibodyChain, MultibodyJointKind};
use std::time::Instant;

/// A deviation of a link angle from the prescribed one beyond this, rad (about 29°), is a
/// replay that has left the motion: its numbers describe another motion, not an error size.
pub const DIVERGENCE_ANGLE: f64 = 0.5;

/// The motion the replay followed, at the sample instants.
#[derive(Debug, Clone, PartialEq)]
pub struct Followed {
    /// Link angles (rad) and angular velocities (rad/s) rapier reached, per instant.
    pub samples: Vec<ChainSample>,
    /// max over links of |θ_followed − θ_prescribed|, rad, per instant.
    pub angle_deviation: Vec<f64>,
    /// max over links of |ω_followed − ω_prescribed|, rad/s, per instant.
    pub omega_deviation: Vec<f64>,
}

impl Followed {
    pub fn max_angle_deviation(&self) -> f64 {
        self.angle_deviation.iter().copied().fold(0.0, f64::max)
    }
}

/// The joint torques driving a replay, N·m, the joint moments of docs/model.md's convention.
#[derive(Clone, Copy)]
pub enum Torques<'a> {
    /// One row per motion sample, linear between samples: for torques known at the samples
    /// only.
    Sampled(&'a [Vec<f64>]),
    /// The torques at any time, one per joint: each step gets its own.
    Exact(&'a dyn Fn(f64) -> Vec<f64>),
}

/// Replays `motion` driven by `torques` (one row per sample, linear between samples).
pub fn probe(
    chain: &Chain,
    motion: &[ChainSample],
    torques: &[Vec<f64>],
    settings: &ProbeSettings,
) -> Result<ProbeReport<Followed>, SimError> {
    probe_along(chain, motion, Torques::Sampled(torques), settings)
}

/// Checks one row of torques at `field`: one finite value per joint.
fn check_row(field: String, row: &[f64], joints: usize) -> Result<(), SimError> {
    if row.len() != joints {
        return Err(SimError::invalid(
            field,
            format!("{} values", row.len()),
            format!("{joints} values, one per joint"),
        ));
    }
    if let Some(i) = row.iter().position(|x| !x.is_finite()) {
        return Err(SimError::invalid(
            format!("{field}[{i}]"),
            row[i],
            "a finite torque in N·m",
        ));
    }
    Ok(())
}

/// Checks sampled torques: one row per motion sample, each a valid row.
fn check_sampled(rows: &[Vec<f64>], samples: usize, joints: usize) -> Result<(), SimError> {
    if rows.len() != samples {
        return Err(SimError::invalid(
            "torques",
            format!("{} rows", rows.len()),
            format!("{samples} rows, one per motion sample"),
        ));
    }
    for (k, row) in rows.iter().enumerate() {
        check_row(format!("torques[{k}]"), row, joints)?;
    }
    Ok(())
}

// Parallel per-joint arrays (angles, torques, bodies) are indexed by the joint number.
#[allow(clippy::needless_range_loop)]
/// Replays `motion` driven by `torques`, reporting at the motion's sample instants.
pub fn probe_along(
    chain: &Chain,
    motion: &[ChainSample],
    torques: Torques<'_>,
    settings: &ProbeSettings,
) -> Result<ProbeReport<Followed>, SimError> {
    let settings = settings.validate()?;
    check_motion(motion, chain.len())?;
    match torques {
        Torques::Sampled(rows) => check_sampled(rows, motion.len(), chain.len())?,
        // The source is checked where the replay starts; a non-finite torque later on is a
        // health failure at its instant.
        Torques::Exact(f) => check_row(
            format!("torques at t = {} s", motion[0].t),
            &f(motion[0].t),
            chain.len(),
        )?,
    }
    let started = Instant::now();
    let mut mb = MultibodyChain::new(
        chain,
        MultibodyJointKind::Revolute,
        settings.dt,
        settings.iterations,
    );
    let first = &motion[0];
    mb.set_state(
        &ChainSample::relative(&first.angle),
        &ChainSample::relative(&first.omega),
    );

    let n = chain.len();
    let mut steps = 0;
    let mut largest_dt: f64 = 0.0;
    let mut samples = Vec::with_capacity(motion.len());
    let mut angle_deviation = Vec::with_capacity(motion.len());
    let mut omega_deviation = Vec::with_capacity(motion.len());
    let mut health = Health::Ok;
    // Angles read from rapier's rotations are in (−π, π]; unwrap them along the run.
    let mut unwrapped = first.angle.clone();

    'run: for k in 0..motion.len() {
        // Read the state at sample k.
        let mut angle = Vec::with_capacity(n);
        let mut omega = Vec::with_capacity(n);
        for i in 0..n {
            let rb = &mb.cw.world.bodies[mb.cw.links[i]];
            let raw = rb.rotation().angle();
            let turn = std::f64::consts::TAU;
            let step = (raw - unwrapped[i]).rem_euclid(turn);
            let step = if step > turn / 2.0 { step - turn } else { step };
            unwrapped[i] += step;
            angle.push(unwrapped[i]);
            omega.push(rb.angvel());
        }
        let s = &motion[k];
        if angle.iter().chain(&omega).any(|v| !v.is_finite()) {
            health = Health::NonFinite {
                t: s.t,
                quantity: "link state".into(),
            };
            break 'run;
        }
        let da = (0..n)
            .map(|i| (angle[i] - s.angle[i]).abs())
            .fold(0.0, f64::max);
        let dw = (0..n)
            .map(|i| (omega[i] - s.omega[i]).abs())
            .fold(0.0, f64::max);
        if da > DIVERGENCE_ANGLE {
            health = Health::Diverged {
                t: s.t,
                quantity: "link angle deviation (rad)".into(),
                value: da,
                limit: DIVERGENCE_ANGLE,
            };
            break 'run;
        }
        samples.push(ChainSample {
            t: s.t,
            angle,
            omega,
            alpha: vec![f64::NAN; n],
        });
        angle_deviation.push(da);
        omega_deviation.push(dw);
        if k + 1 == motion.len() {
            break;
        }

        // Integrate to sample k + 1.
        let interval = motion[k + 1].t - s.t;
        let m = steps_per_interval(interval, settings.dt);
        let dt = interval / m as f64;
        largest_dt = largest_dt.max(dt);
        mb.cw.world.integration_parameters.dt = dt;
        for step in 0..m {
            // The torque at the step's start: the explicit end of rapier's semi-implicit Euler.
            let row = match torques {
                Torques::Sampled(rows) => {
                    let w = step as f64 / m as f64;
                    (0..n)
                        .map(|j| (1.0 - w) * rows[k][j] + w * rows[k + 1][j])
                        .collect()
                }
                Torques::Exact(f) => {
                    let t = s.t + step as f64 * dt;
                    let row = f(t);
                    if row.len() != n || row.iter().any(|x| !x.is_finite()) {
                        health = Health::NonFinite {
                            t,
                            quantity: "joint torques from the source".into(),
                        };
                        break 'run;
                    }
                    row
                }
            };
            for j in 0..n {
                let tau = row[j];
                let child = mb.cw.links[j];
                let parent = if j == 0 {
                    None
                } else {
                    Some(mb.cw.links[j - 1])
                };
                // User forces persist in rapier: clear them before applying this step's.
                if j == 0 {
                    for &h in &mb.cw.links {
                        mb.cw.world.bodies[h].reset_torques(false);
                    }
                }
                mb.cw.world.bodies[child].add_torque(tau, false);
                if let Some(p) = parent {
                    mb.cw.world.bodies[p].add_torque(-tau, false);
                }
            }
            mb.cw.world.step();
            steps += 1;
        }
    }
    // A single-sample motion takes no step.
    if largest_dt == 0.0 {
        largest_dt = settings.dt;
    }
    let metadata = ProbeMetadata {
        probe: ProbeKind::Replay,
        rapier_version: crate::RAPIER_VERSION,
        precision: "f64",
        requested_dt: settings.dt,
        dt: largest_dt,
        iterations: settings.iterations,
        steps,
        sampling: match torques {
            Torques::Sampled(_) => "a whole number of steps per sampling interval (dt shortened to divide it); torque linear between samples (torques known at the samples only: its error does not shrink with dt)",
            Torques::Exact(_) => "a whole number of steps per sampling interval (dt shortened to divide it); each step's torque from the torque source at the step's start",
        },
        wall_time: started.elapsed(),
    };
    let ok = health.is_ok();
    Ok(ProbeReport {
        metadata,
        health,
        output: ok.then_some(Followed {
            samples,
            angle_deviation,
            omega_deviation,
        }),
    })
}
