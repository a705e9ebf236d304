//! One evaluation of the model at an instant: link motion → kinematics → joint loads (body and
//! load) → L5/S1 compression and the safe-load interval. The static mode (§2.2) is the dynamic
//! mode at rest, through the same functions.

use crate::body::Body;
use crate::compression::{l5s1, CompressionLimit, L5S1};
use crate::dynamics::{
    hand_load_per_newton, segment_joint_loads, segment_joint_loads_at_rest, JointLoads,
};
use crate::error::ModelError;
use crate::fault::Fault;
use crate::kinematics::{Formulation, Kinematics, LinkMotion, Vec2};
use crate::links::{Joint, Link};
use crate::max_load::SafeLoadInterval;
use crate::posture::{check_range_of_motion, Posture, TrunkSplit};

/// The readings and switches an evaluation runs under. `Default` is MODEL.md's defaults.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Options {
    pub trunk_split: TrunkSplit,
    pub formulation: Formulation,
    pub limit: CompressionLimit,
    /// Accept postures outside the ranges of motion.
    pub allow_any_posture: bool,
    /// A seeded error, for showing that checks bite; `None` in every real use.
    pub fault: Option<Fault>,
}

/// Everything the model computes at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    pub kinematics: Kinematics,
    /// Joint loads from the body's own segments.
    pub segment_loads: JointLoads,
    /// Joint loads per newton of load in the hands.
    pub load_per_newton: JointLoads,
    /// The load in the hands, N (its weight).
    pub load: f64,
    /// Total joint loads: segments plus load.
    pub loads: JointLoads,
    pub l5s1: L5S1,
}

impl Evaluation {
    /// The loads that keep the compression within the limit at this instant (exact).
    pub fn safe_loads(&self) -> SafeLoadInterval {
        let j = Joint::L5S1.index();
        SafeLoadInterval::at_l5s1(
            self.segment_loads.force[j],
            self.segment_loads.moment[j],
            self.load_per_newton.force[j],
            self.load_per_newton.moment[j],
            self.kinematics.direction[Link::Torso.index()],
            self.l5s1.limit,
        )
    }
}

/// Evaluates `body` in `motion` with `load` newtons in the hands, the ankle at `ankle`.
/// Inputs are taken as valid: [`evaluate_static`] and the motion builders check them.
#[inline]
pub fn evaluate(
    body: &Body,
    motion: &LinkMotion,
    load: f64,
    options: &Options,
    ankle: Vec2,
) -> Evaluation {
    evaluate_in::<true>(body, motion, load, options, ankle)
}

/// [`evaluate`] at rest: the same equations, velocities and accelerations zero.
pub fn evaluate_at_rest(
    body: &Body,
    motion: &LinkMotion,
    load: f64,
    options: &Options,
    ankle: Vec2,
) -> Evaluation {
    evaluate_in::<false>(body, motion, load, options, ankle)
}

#[inline(always)]
fn evaluate_in<const MOVING: bool>(
    body: &Body,
    motion: &LinkMotion,
    load: f64,
    options: &Options,
    ankle: Vec2,
) -> Evaluation {
    let (kinematics, segment_loads) = if MOVING {
        let k = Kinematics::new(body, motion, ankle, options.formulation, options.fault);
        let loads = segment_joint_loads(body, &k, motion, options.fault);
        (k, loads)
    } else {
        let k = Kinematics::at_rest(body, motion, ankle, options.formulation, options.fault);
        let loads = segment_joint_loads_at_rest(body, &k, options.fault);
        (k, loads)
    };
    let load_per_newton = hand_load_per_newton(&kinematics, options.fault);
    let loads = segment_loads.plus_scaled(&load_per_newton, load);
    let j = Joint::L5S1.index();
    let torso = kinematics.direction[Link::Torso.index()];
    let limit = options.limit.newtons(body.anthropometry.sex);
    Evaluation {
        kinematics,
        segment_loads,
        load_per_newton,
        load,
        loads,
        l5s1: l5s1(loads.force[j], loads.moment[j], torso, limit),
    }
}

/// Checks a hand load: finite and not negative (0 N is the body alone).
pub fn check_load(load: f64) -> Result<f64, ModelError> {
    if load.is_finite() && load >= 0.0 {
        Ok(load)
    } else {
        Err(ModelError::new(
            "load",
            load,
            "a finite weight in newtons, 0 or more",
        ))
    }
}

/// The link angles (degrees, chain order) of a posture, checked against the ranges of motion
/// unless the options allow any posture.
#[inline]
pub fn resolve_posture(
    body: &Body,
    posture: &Posture,
    options: &Options,
) -> Result<[f64; 8], ModelError> {
    // The fields are public, so a caller may have built a posture with a NaN in it.
    if posture.to_array().iter().any(|v| !v.is_finite()) {
        Posture::from_array(posture.to_array())?;
    }
    let lengths = &body.anthropometry.lengths;
    let angles = posture.link_angles(options.trunk_split, lengths.pelvis, lengths.torso);
    if !options.allow_any_posture {
        check_range_of_motion(&angles, posture.theta8)?;
    }
    Ok(angles)
}

/// The static mode: `body` held still in `posture` with `load` newtons in the hands, the ankle
/// at the origin.
pub fn evaluate_static(
    body: &Body,
    posture: &Posture,
    load: f64,
    options: &Options,
) -> Result<Evaluation, ModelError> {
    let load = check_load(load)?;
    let angles = resolve_posture(body, posture, options)?;
    Ok(evaluate_at_rest(
        body,
        &LinkMotion::at_rest(angles),
        load,
        options,
        Vec2::zeros(),
    ))
}
