//! Joint loads by Newton–Euler equilibrium from the hand down (§2.1, Fig. 2): at every joint
//! the force Fx, Fy and the moment M that the proximal segment exerts on everything distal of
//! the joint, in world axes, M counter-clockwise positive about the joint centre (MODEL.md).
//!
//! The static mode (§2.2) is the same recursion with zero velocities and accelerations: one
//! code path. The load in the hands is a point mass W/g at the grip; its share of every joint
//! load is linear in W, so it is kept apart ([`hand_load_per_newton`]) and the largest safe
//! load can be solved exactly.

use crate::body::Body;
use crate::fault::Fault;
use crate::kinematics::{cross, Kinematics, LinkMotion, Vec2};
use crate::links::{Link, JOINT_COUNT, LINK_COUNT};
use crate::units::GRAVITY;

/// Gravity as a vector, m/s².
pub fn gravity() -> Vec2 {
    Vec2::new(0.0, -GRAVITY)
}

/// Force (N) and moment (N·m) at each joint, in joint order, MODEL.md's convention.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointLoads {
    pub force: [Vec2; JOINT_COUNT],
    pub moment: [f64; JOINT_COUNT],
}

impl JointLoads {
    pub fn zero() -> Self {
        JointLoads {
            force: [Vec2::zeros(); JOINT_COUNT],
            moment: [0.0; JOINT_COUNT],
        }
    }

    /// `self + scale·other`, joint by joint.
    #[inline]
    pub fn plus_scaled(&self, other: &JointLoads, scale: f64) -> JointLoads {
        JointLoads {
            force: std::array::from_fn(|j| self.force[j] + scale * other.force[j]),
            moment: std::array::from_fn(|j| self.moment[j] + scale * other.moment[j]),
        }
    }
}

/// The joint loads due to the body's own segments — weights, inertial forces m·a and inertial
/// moments I·α — without any load in the hands.
pub fn segment_joint_loads(
    body: &Body,
    kinematics: &Kinematics,
    motion: &LinkMotion,
    fault: Option<Fault>,
) -> JointLoads {
    segment_joint_loads_in::<true>(body, kinematics, Some(motion), fault)
}

#[inline]
/// [`segment_joint_loads`] for a body at rest: the same equations with a = 0 and α = 0.
pub fn segment_joint_loads_at_rest(
    body: &Body,
    kinematics: &Kinematics,
    fault: Option<Fault>,
) -> JointLoads {
    segment_joint_loads_in::<false>(body, kinematics, None, fault)
}

#[inline(always)]
fn segment_joint_loads_in<const MOVING: bool>(
    body: &Body,
    kinematics: &Kinematics,
    motion: Option<&LinkMotion>,
    fault: Option<Fault>,
) -> JointLoads {
    let g = gravity();
    // Faults decoded once, outside the loop.
    let inertial_sign = if fault == Some(Fault::InertialSignFlipped) {
        -1.0
    } else {
        1.0
    };
    let with_inertia = MOVING && fault != Some(Fault::InertiaOmitted);
    let weightless = match fault {
        Some(Fault::SegmentWeightDropped(link)) => link.index(),
        _ => usize::MAX,
    };
    let mut loads = JointLoads::zero();
    // Force and moment carried across the distal end of the current link (nothing beyond the
    // hand), and where that end is.
    let mut force = Vec2::zeros();
    let mut moment = 0.0;
    let mut distal_joint = kinematics.distal[Link::Hand.index()];
    for i in (1..LINK_COUNT).rev() {
        let seg = &body.segments[i];
        let joint = kinematics.proximal[i];
        let effective_gravity = if i == weightless { Vec2::zeros() } else { g };
        let acceleration = if MOVING {
            kinematics.com_acceleration[i]
        } else {
            Vec2::zeros()
        };
        // What the proximal side must supply for this segment alone: m·(a − g).
        let segment_force = seg.mass * (inertial_sign * acceleration - effective_gravity);
        let spin = match motion {
            Some(m) if with_inertia => inertial_sign * seg.inertia * m.alpha[i],
            _ => 0.0,
        };
        moment += cross(distal_joint - joint, force)
            + cross(kinematics.com[i] - joint, segment_force)
            + spin;
        force += segment_force;
        loads.force[i - 1] = force;
        loads.moment[i - 1] = moment;
        distal_joint = joint;
    }
    loads
}

/// The joint loads due to one newton of load weight held at the grip: a point mass 1/g moving
/// with the grip, needing (a_grip − g)/g from the proximal side. Multiply by the load in N.
#[inline]
pub fn hand_load_per_newton(kinematics: &Kinematics, fault: Option<Fault>) -> JointLoads {
    let inertial_sign = if fault == Some(Fault::InertialSignFlipped) {
        -1.0
    } else {
        1.0
    };
    let force = (inertial_sign * kinematics.grip_acceleration - gravity()) / GRAVITY;
    JointLoads {
        force: [force; JOINT_COUNT],
        moment: std::array::from_fn(|j| cross(kinematics.grip - kinematics.joint(j), force)),
    }
}
