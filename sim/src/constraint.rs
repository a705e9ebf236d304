//! The constraint probe: the chain in maximal coordinates — every link a free rigid body —
//! held together by rapier impulse joints (revolute) whose angular position motors drive each
//! joint's relative angle along the motion. The joint loads are read from the impulses rapier's
//! solver applied in the step that starts at each sample instant, divided by that step's dt:
//! the reaction force from the two locked translation rows, the moment from the motor row.
//!
//! Un-mixing. rapier orthogonalises a joint's locked rows (modified Gram–Schmidt, in the
//! metric of the two bodies' inverse masses and inertias) before solving, so the impulse it
//! writes back for the second row is along the *orthogonalised* row c₁' = c₁ − κ·c₀. The
//! physical impulse along the parent-frame axes e₀, e₁ is therefore (λ₀ − κ·λ₁, λ₁), with κ
//! recomputed here from the same bodies' mass properties and lever arms at the start of the
//! step. rapier applies +P to the parent and −P to the child, so the parent's force on the
//! child is −P/dt, and likewise the motor moment −Λ/dt.
//!
//! Settings: stiffness 1e13 with the acceleration-based motor model makes the motor a rigid
//! position constraint to 1e-7 relative softening at dt = 1 ms (cfm = 1/(dt²·k)); one substep
//! so the impulses belong to one step; the PGS iteration count is the probe's `iterations`,
//! or — by default — found by a convergence test: the whole run repeated at twice the count
//! until the loads change by less than the tolerance ([`ProbeSettings::convergence`]; the
//! achieved residual in the metadata, a health failure past [`MAX_ITERATIONS`]). Gauss–Seidel's
//! floor on this stiff chain is heavy-tailed over postures, so no one fixed count is right.
//! A pre-roll of [`PRE_ROLL_STEPS`] steps before the first sample lets the chain's velocities
//! settle before the first reading. Every step of a run takes the same count: the solver's
//! shortfall is carried from step to step in the bodies' velocities, so a change of count is
//! itself a transient (a pre-roll at 64000 before readings at 16000 failed 144 of 305
//! postures, BENCHMARKS.md), and rapier's joint warm start changes nothing here
//! (`sim/tests/engine_facts.rs`).
//! Steps end on every sample instant (dt shortened to divide the sampling interval), so the
//! loads are read at the samples themselves, never interpolated. Motor targets at the steps
//! between samples come from the motion's own trajectory when the caller has one
//! ([`Between::Exact`], [`probe_along`]) — then the probe's error is its own, first order in dt
//! (the velocity terms are those of the previous step's end) — or, for measured samples only,
//! from the cubic Hermite curve through them ([`Between::Hermite`], [`probe`]), whose error
//! does not shrink with dt.
//!
//! The end samples. A rigid motor makes the step that starts at a sample realise the second
//! difference of the targets about it, (θ(t+dt) − 2θ(t) + θ(t−dt))/dt², which is α(t) to
//! O(dt²) on a smooth trajectory. Before the first and after the last sample (the pre-roll,
//! and the one step that reads the last sample's loads) the targets are the motion's own
//! continuation, reflected through the end sample ([`reflect`]). Holding the body still there
//! instead (the second-order Taylor expansion, the motion at rest outside its span) put a jerk
//! discontinuity at the end sample, and the second difference there read jerk·dt/6 of
//! acceleration that the motion does not have: on a cycloidal lift, whose jerk is largest at
//! its ends, that made every channel worst at t = 0 and t = T (3.1e-4 of the moments at any
//! iteration count, against 1.3e-5 in the middle at dt = 1 ms).

use crate::chain::Chain;
use crate::error::SimError;
use crate::motion::{check_motion, extrapolate, reflect, state_within, Between, ChainSample};
use crate::report::{Health, ProbeMetadata, ProbeReport};
use crate::settings::{steps_per_interval, ProbeKind, ProbeSettings, MAX_ITERATIONS};
use crate::world::ChainWorld;
use crate::{InstantLoads, JointLoad};
use rapier2d_f64::prelude::*;
use std::time::Instant;

/// Position-motor stiffness (acceleration-based model): large enough to make the motor rigid.
pub const MOTOR_STIFFNESS: f64 = 1e13;
/// Steps run before the first sample instant.
pub const PRE_ROLL_STEPS: usize = 20;
/// A joint whose two anchors drift apart by more than this, m, has come apart: the solver did
/// not converge and the impulses are not the joint's loads.
pub const SEPARATION_LIMIT: f64 = 1e-3;

/// The constraint probe's loads and how well the chain held together.
#[derive(Debug, Clone, PartialEq)]
pub struct ConstraintRun {
    pub loads: Vec<InstantLoads>,
    /// Largest distance between a joint's two anchors over the run, m.
    pub max_joint_separation: f64,
    /// Largest |relative angle − motor target| over the run, rad.
    pub max_angle_error: f64,
}

/// One joint's geometry and mass properties at the start of a step: what rapier's
/// orthogonalisation used.
struct RowMetric {
    axes: [Vector; 2],
    lever1: Vector,
    lever2: Vector,
    inv_mass: f64,
    inv_inertia1: f64,
    inv_inertia2: f64,
}

fn cross(a: Vector, b: Vector) -> f64 {
    a.x * b.y - a.y * b.x
}

impl RowMetric {
    /// κ: the share of row 0 that rapier removed from row 1.
    fn mixing(&self) -> f64 {
        let [e0, e1] = self.axes;
        let dot = |a: Vector, b: Vector| {
            self.inv_mass * a.dot(b)
                + self.inv_inertia1 * cross(self.lever1, a) * cross(self.lever1, b)
                + self.inv_inertia2 * cross(self.lever2, a) * cross(self.lever2, b)
        };
        dot(e1, e0) / dot(e0, e0)
    }
}

/// A reading step's joint loads and the links' angles at its start.
type StepReading = (Vec<JointLoad>, Vec<f64>);

struct ImpulseChain {
    cw: ChainWorld,
    joints: Vec<ImpulseJointHandle>,
    anchors: Vec<Vector>,
}

impl ImpulseChain {
    fn new(chain: &Chain, state: (&[f64], &[f64]), dt: f64, iterations: usize) -> Self {
        let mut cw = ChainWorld::free_bodies(chain, dt, iterations);
        let (angle, omega) = state;
        let rel = ChainSample::relative(angle);
        let mut joints = Vec::new();
        let mut anchors = Vec::new();
        for i in 0..chain.len() {
            let (parent, anchor) = cw.parent(chain, i);
            // Place link i: its proximal joint where the parent's anchor is, its velocity at
            // that point the parent's (rapier's velocity_at_point), spinning at ω_i.
            let (joint_point, joint_velocity) = {
                let p = &cw.world.bodies[parent];
                let point = p.position().transform_point(anchor);
                (point, p.velocity_at_point(point))
            };
            let child = &mut cw.world.bodies[cw.links[i]];
            child.set_position(Pose::new(joint_point, angle[i]), true);
            let com = child.center_of_mass();
            let r = joint_point - com;
            // v_com = v_joint − ω × (joint − com).
            let linvel = joint_velocity - Vector::new(-omega[i] * r.y, omega[i] * r.x);
            child.set_linvel(linvel, true);
            child.set_angvel(omega[i], true);
            let joint = RevoluteJointBuilder::new()
                .local_anchor1(anchor)
                .local_anchor2(Vector::ZERO)
                .motor_position(rel[i], MOTOR_STIFFNESS, 0.0)
                .build();
            joints.push(
                cw.world
                    .impulse_joints
                    .insert(parent, cw.links[i], joint, true),
            );
            anchors.push(anchor);
        }
        ImpulseChain {
            cw,
            joints,
            anchors,
        }
    }

    fn parent_of(&self, i: usize) -> RigidBodyHandle {
        if i == 0 {
            self.cw.base
        } else {
            self.cw.links[i - 1]
        }
    }

    fn metrics(&self) -> Vec<RowMetric> {
        (0..self.joints.len())
            .map(|i| {
                let p = &self.cw.world.bodies[self.parent_of(i)];
                let c = &self.cw.world.bodies[self.cw.links[i]];
                let anchor1 = p.position().transform_point(self.anchors[i]);
                let anchor2 = c.position().translation;
                let (pm, cm) = (p.mass_properties(), c.mass_properties());
                RowMetric {
                    axes: [
                        *p.rotation() * Vector::new(1.0, 0.0),
                        *p.rotation() * Vector::new(0.0, 1.0),
                    ],
                    lever1: anchor1 - p.center_of_mass(),
                    lever2: anchor2 - c.center_of_mass(),
                    inv_mass: pm.effective_inv_mass.x + cm.effective_inv_mass.x,
                    inv_inertia1: pm.effective_world_inv_inertia,
                    inv_inertia2: cm.effective_world_inv_inertia,
                }
            })
            .collect()
    }

    fn set_targets(&mut self, angle: &[f64]) {
        let rel = ChainSample::relative(angle);
        for (i, &h) in self.joints.iter().enumerate() {
            let j = self
                .cw
                .world
                .impulse_joints
                .get_mut(h, false)
                .expect("joint");
            j.data
                .set_motor_position(JointAxis::AngX, rel[i], MOTOR_STIFFNESS, 0.0);
        }
    }

    /// Each link's angle as its rapier body has it now, rad.
    fn link_angles(&self) -> Vec<f64> {
        self.cw
            .links
            .iter()
            .map(|&h| self.cw.world.bodies[h].rotation().angle())
            .collect()
    }

    /// One step towards `target`; if `read`, the loads of the step and the links' angles at
    /// its start (the pose the loads belong to).
    // Parallel per-joint arrays (targets, anchors, bodies) are indexed by the joint number.
    #[allow(clippy::needless_range_loop)]
    fn step(&mut self, target: &[f64], read: bool) -> (Option<StepReading>, f64, f64) {
        self.set_targets(target);
        let metrics = read.then(|| (self.metrics(), self.link_angles()));
        self.cw.world.step();
        let dt = self.cw.world.integration_parameters.dt;
        let loads = metrics.map(|(metrics, angles)| {
            let joints = metrics
                .iter()
                .zip(&self.joints)
                .map(|(m, &h)| {
                    let j = self.cw.world.impulse_joints.get(h).expect("joint");
                    let (l0, l1) = (j.impulses[0], j.impulses[1]);
                    let kappa = m.mixing();
                    let p = (l0 - kappa * l1) * m.axes[0] + l1 * m.axes[1];
                    let motor = j.data.motors[JointAxis::AngX as usize].impulse;
                    JointLoad {
                        force: sagittal_model::Vec2::new(-p.x / dt, -p.y / dt),
                        moment: -motor / dt,
                    }
                })
                .collect();
            (joints, angles)
        });
        // How well the chain holds together after the step.
        let rel = ChainSample::relative(target);
        let mut separation: f64 = 0.0;
        let mut angle_error: f64 = 0.0;
        for i in 0..self.joints.len() {
            let p = &self.cw.world.bodies[self.parent_of(i)];
            let c = &self.cw.world.bodies[self.cw.links[i]];
            let a1 = p.position().transform_point(self.anchors[i]);
            separation = separation.max((a1 - c.position().translation).length());
            let relative = (p.rotation().inverse() * *c.rotation()).angle();
            let e = (relative - rel[i]).rem_euclid(std::f64::consts::TAU);
            let e = e.min(std::f64::consts::TAU - e);
            angle_error = angle_error.max(if relative.is_finite() { e } else { f64::NAN });
        }
        (loads, separation, angle_error)
    }
}

/// Runs the constraint probe along the samples `motion` alone, the motor targets between them
/// from the Hermite curve through them: the fallback for measured samples. A caller with the
/// trajectory itself uses [`probe_along`].
pub fn probe(
    chain: &Chain,
    motion: &[ChainSample],
    settings: &ProbeSettings,
) -> Result<ProbeReport<ConstraintRun>, SimError> {
    probe_along(chain, motion, Between::Hermite, settings)
}

/// Runs the constraint probe reporting at the instants of `motion`, with the motor targets at
/// every internal step from `between`. With `settings.convergence` set, the whole run is
/// repeated at twice the iterations until the loads change by less than the tolerance
/// (see [`ProbeSettings::convergence`]); the report is the last run's, its residual in the
/// metadata, and a run that reaches [`MAX_ITERATIONS`] unconverged is a health failure.
pub fn probe_along(
    chain: &Chain,
    motion: &[ChainSample],
    between: Between<'_>,
    settings: &ProbeSettings,
) -> Result<ProbeReport<ConstraintRun>, SimError> {
    let settings = settings.validate()?;
    check_motion(motion, chain.len())?;
    between.check(motion, chain.len())?;
    let Some(tolerance) = settings.convergence else {
        return Ok(run(chain, motion, between, &settings));
    };
    let started = Instant::now();
    let mut steps = 0;
    let mut report = run(chain, motion, between, &settings);
    loop {
        steps += report.metadata.steps;
        let Some(previous) = report.output.as_ref() else {
            break;
        };
        let iterations = report.metadata.iterations * 2;
        if iterations > MAX_ITERATIONS {
            // The last run's residual (if any) was over the tolerance: refuse.
            let residual = report.metadata.residual.unwrap_or(f64::INFINITY);
            report.health = Health::NotConverged {
                iterations: report.metadata.iterations,
                residual,
                tolerance,
            };
            report.output = None;
            break;
        }
        let next = run(
            chain,
            motion,
            between,
            &ProbeSettings {
                iterations,
                ..settings
            },
        );
        let residual = next.output.as_ref().map(|o| load_change(previous, o));
        report = next;
        report.metadata.residual = residual;
        if residual.is_some_and(|r| r < tolerance) {
            steps += report.metadata.steps;
            break;
        }
    }
    report.metadata.steps = steps;
    report.metadata.wall_time = started.elapsed();
    Ok(report)
}

/// The largest change of the joint loads from run `a` to run `b`, forces relative to the
/// largest force of `b` and moments to its largest moment (so a joint with small loads is not
/// judged against its own near-zero scale).
fn load_change(a: &ConstraintRun, b: &ConstraintRun) -> f64 {
    let (mut df, mut dm, mut sf, mut sm) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for (x, y) in a.loads.iter().zip(&b.loads) {
        for (p, q) in x.joints.iter().zip(&y.joints) {
            df = df.max((p.force - q.force).norm());
            dm = dm.max((p.moment - q.moment).abs());
            sf = sf.max(q.force.norm());
            sm = sm.max(q.moment.abs());
        }
    }
    let rel = |d: f64, s: f64| if s > 0.0 { d / s } else { d };
    rel(df, sf).max(rel(dm, sm))
}

/// One run of the probe at exactly `settings.iterations` (already checked).
fn run(
    chain: &Chain,
    motion: &[ChainSample],
    between: Between<'_>,
    settings: &ProbeSettings,
) -> ProbeReport<ConstraintRun> {
    let settings = *settings;
    let started = Instant::now();
    let first = &motion[0];
    // The pre-roll steps at the first interval's step.
    let first_dt = if motion.len() > 1 {
        let interval = motion[1].t - first.t;
        interval / steps_per_interval(interval, settings.dt) as f64
    } else {
        settings.dt
    };
    let pre_roll = PRE_ROLL_STEPS as f64 * first_dt;
    let last = &motion[motion.len() - 1];
    // The state `tau` seconds past an end sample `s` (before the first, after the last): the
    // motion's continuation by reflection through `s` while the mirrored instant lies within
    // the motion, else (a single sample, a motion shorter than the pre-roll) the Taylor
    // expansion. See [`reflect`] for why the end samples need the jerk carried through.
    let beyond = |s: &ChainSample, tau: f64| {
        let mirrored = s.t - tau;
        if motion.len() > 1 && (first.t..=last.t).contains(&mirrored) {
            reflect(s, -tau, &state_within(motion, between, mirrored))
        } else {
            extrapolate(s, tau)
        }
    };
    let (a0, w0) = beyond(first, -pre_roll);
    let mut ic = ImpulseChain::new(chain, (&a0, &w0), first_dt, settings.iterations);

    let mut steps = 0;
    let mut largest_dt = first_dt;
    let mut health = Health::Ok;
    let mut max_sep: f64 = 0.0;
    let mut max_err: f64 = 0.0;
    let mut loads = Vec::with_capacity(motion.len());
    let mut check = |t: f64, sep: f64, err: f64, health: &mut Health| -> bool {
        if !(sep.is_finite() && err.is_finite()) {
            *health = Health::NonFinite {
                t,
                quantity: "body poses".into(),
            };
            return false;
        }
        max_sep = max_sep.max(sep);
        max_err = max_err.max(err);
        if sep > SEPARATION_LIMIT {
            *health = Health::Diverged {
                t,
                quantity: "joint separation (m)".into(),
                value: sep,
                limit: SEPARATION_LIMIT,
            };
            return false;
        }
        true
    };

    'run: {
        for p in 0..PRE_ROLL_STEPS {
            let tau = -pre_roll + (p + 1) as f64 * first_dt;
            let (target, _) = beyond(first, tau);
            let (_, sep, err) = ic.step(&target, false);
            steps += 1;
            if !check(first.t + tau, sep, err, &mut health) {
                break 'run;
            }
        }
        for k in 0..motion.len() {
            let s = &motion[k];
            let (m, dt) = if k + 1 < motion.len() {
                let interval = motion[k + 1].t - s.t;
                let m = steps_per_interval(interval, settings.dt);
                (m, interval / m as f64)
            } else {
                // One step past the last sample, to read its loads.
                (1, ic.cw.world.integration_parameters.dt)
            };
            largest_dt = largest_dt.max(dt);
            ic.cw.world.integration_parameters.dt = dt;
            for step in 0..m {
                let t_end = s.t + (step + 1) as f64 * dt;
                let target = if k + 1 < motion.len() {
                    between.state(s, &motion[k + 1], t_end).0
                } else {
                    beyond(s, dt).0
                };
                let (read, sep, err) = ic.step(&target, step == 0);
                steps += 1;
                if let Some((joints, link_angles)) = read {
                    if joints
                        .iter()
                        .any(|l| !(l.force.iter().all(|v| v.is_finite()) && l.moment.is_finite()))
                        || link_angles.iter().any(|a| !a.is_finite())
                    {
                        health = Health::NonFinite {
                            t: s.t,
                            quantity: "joint impulses".into(),
                        };
                        break 'run;
                    }
                    loads.push(InstantLoads {
                        t: s.t,
                        joints,
                        link_angles,
                    });
                }
                if !check(t_end, sep, err, &mut health) {
                    break 'run;
                }
            }
        }
    }
    let metadata = ProbeMetadata {
        probe: ProbeKind::Constraint,
        rapier_version: crate::RAPIER_VERSION,
        precision: "f64",
        requested_dt: settings.dt,
        dt: largest_dt,
        iterations: settings.iterations,
        residual: None,
        steps,
        sampling: match between {
            Between::Exact(_) => "a whole number of steps per sampling interval (dt shortened to divide it); loads from the step starting at each sample; motor targets from the trajectory itself at every step",
            Between::Hermite => "a whole number of steps per sampling interval (dt shortened to divide it); loads from the step starting at each sample; motor targets between samples from the cubic Hermite curve through them (measured samples only: its error does not shrink with dt)",
        },
        wall_time: started.elapsed(),
    };
    let ok = health.is_ok();
    ProbeReport {
        metadata,
        health,
        output: ok.then_some(ConstraintRun {
            loads,
            max_joint_separation: max_sep,
            max_angle_error: max_err,
        }),
    }
}
