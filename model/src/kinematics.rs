//! Kinematics: the Cartesian position of every joint, centre of mass and the grip, and their
//! accelerations, outward from the ankle (the paper's fixed reference, §2) — the output items
//! (2) and (3) of §2.3 and the first half of the dynamic mode of §2.1.
//!
//! The acceleration of a point at r from its link's proximal joint is the joint's acceleration
//! plus the tangential term α·r (along the link's normal) and the normal term ω²·r (towards the
//! joint). The scan's §2.1 swaps the two names; MODEL.md reads them this way. The `literal`
//! formulation reads the paper's equations as written: each centre of mass accelerated only
//! about its own proximal articulation, as if that joint were fixed.

use crate::body::Body;
use crate::fault::Fault;
use crate::links::{Link, JOINT_COUNT, LINK_COUNT};

#[cfg(test)]
mod tests {
    use super::*;

    /// The vectorised sine and cosine agree with libm to a few ulps over ±2 turns, far finer
    /// than any tolerance the model is checked at (1e-9).
    #[test]
    fn directions_match_libm() {
        let mut worst: f64 = 0.0;
        for k in 0..20_000 {
            let base = -4.0 * std::f64::consts::PI + k as f64 * 6.28e-4;
            let angles: [f64; LINK_COUNT] = std::array::from_fn(|i| base + i as f64 * 0.37);
            let d = directions(&angles);
            for i in 0..LINK_COUNT {
                let (s, c) = angles[i].sin_cos();
                worst = worst.max((d[i].x - c).abs()).max((d[i].y - s).abs());
            }
        }
        assert!(worst < 4.0 * f64::EPSILON, "worst {worst:e}");
    }
}

/// A plane vector or point, m, m/s², N, in world axes (x forward, y up).
pub type Vec2 = nalgebra::Vector2<f64>;

/// The unit vector at `angle` radians from +x.
#[inline]
pub fn direction(angle: f64) -> Vec2 {
    let (s, c) = angle.sin_cos();
    Vec2::new(c, s)
}

/// The unit vectors of all eight link angles (radians), computed four at a time: the sine and
/// cosine are most of the cost of a static evaluation, and a vectorised Cephes/VCL polynomial
/// (the `wide` crate) gives them within a few ulps of libm (tested against it) at a fraction
/// of the time.
#[inline]
pub fn directions(angles: &[f64; LINK_COUNT]) -> [Vec2; LINK_COUNT] {
    let lo = wide::f64x4::new([angles[0], angles[1], angles[2], angles[3]]);
    let hi = wide::f64x4::new([angles[4], angles[5], angles[6], angles[7]]);
    let (s_lo, c_lo) = lo.sin_cos();
    let (s_hi, c_hi) = hi.sin_cos();
    let (s_lo, c_lo, s_hi, c_hi) = (
        s_lo.to_array(),
        c_lo.to_array(),
        s_hi.to_array(),
        c_hi.to_array(),
    );
    std::array::from_fn(|i| {
        if i < 4 {
            Vec2::new(c_lo[i], s_lo[i])
        } else {
            Vec2::new(c_hi[i - 4], s_hi[i - 4])
        }
    })
}

/// `v` turned a quarter counter-clockwise: ω × v for a unit ω out of the plane.
#[inline]
pub fn perp(v: Vec2) -> Vec2 {
    Vec2::new(-v.y, v.x)
}

/// The z-component of a × b: the moment of force b applied at lever a.
#[inline]
pub fn cross(a: Vec2, b: Vec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// **Choice** (`formulation`): how centre-of-mass accelerations are formed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Formulation {
    /// The full chain: each point's acceleration includes its proximal joint's (default).
    #[default]
    NewtonEuler,
    /// The paper's equations read literally: each centre of mass (and the grip) accelerated
    /// only about its own link's proximal articulation, as if that joint were fixed.
    Literal,
}

impl Formulation {
    pub const fn name(self) -> &'static str {
        match self {
            Formulation::NewtonEuler => "newton-euler",
            Formulation::Literal => "literal",
        }
    }
}

/// The state of every link: angle (rad), angular velocity (rad/s), angular acceleration
/// (rad/s²), chain order. The foot's entries are zero: it is fixed to the ground.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkMotion {
    pub angle: [f64; LINK_COUNT],
    pub omega: [f64; LINK_COUNT],
    pub alpha: [f64; LINK_COUNT],
}

impl LinkMotion {
    /// At rest in the given link angles, degrees: the static mode.
    pub fn at_rest(angles_deg: [f64; LINK_COUNT]) -> Self {
        LinkMotion {
            angle: angles_deg.map(f64::to_radians),
            omega: [0.0; LINK_COUNT],
            alpha: [0.0; LINK_COUNT],
        }
    }
}

/// Positions and accelerations of a configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kinematics {
    /// Unit vector along each link, proximal to distal.
    pub direction: [Vec2; LINK_COUNT],
    /// Each link's proximal end; for the foot, the heel.
    pub proximal: [Vec2; LINK_COUNT],
    /// Each link's distal end; for the foot, the toe; for the hand, the fingertip.
    pub distal: [Vec2; LINK_COUNT],
    /// Each link's centre of mass.
    pub com: [Vec2; LINK_COUNT],
    /// The grip point (the hand's centre of mass), where the load is held.
    pub grip: Vec2,
    /// Acceleration of each joint centre.
    pub joint_acceleration: [Vec2; JOINT_COUNT],
    /// Acceleration of each centre of mass, as the formulation forms it.
    pub com_acceleration: [Vec2; LINK_COUNT],
    /// Acceleration of the grip point, as the formulation forms it.
    pub grip_acceleration: Vec2,
}

impl Kinematics {
    /// The centre of joint `j` (the proximal end of link `j + 1`).
    #[inline]
    pub fn joint(&self, j: usize) -> Vec2 {
        self.proximal[j + 1]
    }

    /// Positions and accelerations of `body` in `motion`, the ankle at `ankle`.
    pub fn new(
        body: &Body,
        motion: &LinkMotion,
        ankle: Vec2,
        formulation: Formulation,
        fault: Option<Fault>,
    ) -> Self {
        Self::compute::<true>(body, motion, ankle, formulation, fault)
    }

    #[inline]
    /// Positions of `body` held still in `motion`'s angles (its rates are not read): the same
    /// equations as [`Kinematics::new`] with ω = α = 0, the zero terms compiled out.
    pub fn at_rest(
        body: &Body,
        motion: &LinkMotion,
        ankle: Vec2,
        formulation: Formulation,
        fault: Option<Fault>,
    ) -> Self {
        Self::compute::<false>(body, motion, ankle, formulation, fault)
    }

    /// One source for both modes: `MOVING = false` is the static mode, where every velocity
    /// and acceleration is zero and the compiler drops their terms.
    #[inline(always)]
    fn compute<const MOVING: bool>(
        body: &Body,
        motion: &LinkMotion,
        ankle: Vec2,
        formulation: Formulation,
        fault: Option<Fault>,
    ) -> Self {
        let zero = Vec2::zeros();
        let a = &body.anthropometry;
        let mut direction = directions(&motion.angle);
        // The foot lies on the floor whatever its entry says.
        direction[Link::Foot.index()] = Vec2::new(1.0, 0.0);
        let mut proximal = [zero; LINK_COUNT];
        let mut distal = [zero; LINK_COUNT];
        let mut com = [zero; LINK_COUNT];
        let mut com_acceleration = [zero; LINK_COUNT];
        let mut joint_acceleration = [zero; JOINT_COUNT];

        let com_fraction = |i: usize| {
            let c = body.segments[i].com_fraction;
            if fault == Some(Fault::ComFromWrongEnd) {
                1.0 - c
            } else {
                c
            }
        };

        // The foot lies on the floor, heel a quarter of its length behind the ankle.
        let foot = Link::Foot.index();
        proximal[foot] = ankle + Vec2::new(-a.heel_behind_ankle(), -a.ankle_height);
        distal[foot] = proximal[foot] + Vec2::new(a.foot_length, 0.0);
        com[foot] = proximal[foot] + Vec2::new(com_fraction(foot) * a.foot_length, 0.0);

        // The acceleration of a point at `r` from the proximal joint of link `i`, relative to
        // that joint: tangential α·r plus normal −ω²·r.
        let relative_acceleration = |i: usize, r: Vec2| {
            if !MOVING {
                return Vec2::zeros();
            }
            let (w, al) = (motion.omega[i], motion.alpha[i]);
            if fault == Some(Fault::TangentialNormalSwapped) {
                w * w * perp(r) - al * r
            } else {
                al * perp(r) - w * w * r
            }
        };

        let mut joint = ankle;
        let mut joint_acc = zero;
        for i in 1..LINK_COUNT {
            let seg = &body.segments[i];
            let along = seg.length * direction[i];
            let to_com = com_fraction(i) * along;
            proximal[i] = joint;
            distal[i] = joint + along;
            com[i] = joint + to_com;
            joint_acceleration[i - 1] = joint_acc;
            com_acceleration[i] = match (formulation, fault) {
                (Formulation::Literal, _) | (_, Some(Fault::ProximalAccelerationOmitted)) => {
                    relative_acceleration(i, to_com)
                }
                _ => joint_acc + relative_acceleration(i, to_com),
            };
            joint_acc += relative_acceleration(i, along);
            joint = distal[i];
        }

        let hand = Link::Hand.index();
        let to_grip =
            body.segments[hand].com_fraction * body.segments[hand].length * direction[hand];
        let grip = proximal[hand] + to_grip;
        let grip_acceleration = match formulation {
            Formulation::Literal => relative_acceleration(hand, to_grip),
            Formulation::NewtonEuler => {
                joint_acceleration[JOINT_COUNT - 1] + relative_acceleration(hand, to_grip)
            }
        };

        Kinematics {
            direction,
            proximal,
            distal,
            com,
            grip,
            joint_acceleration,
            com_acceleration,
            grip_acceleration,
        }
    }
}
