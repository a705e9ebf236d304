//! The posture: the paper's six input angles (θ1, θ2, θ8, θ5, θ6, θ7, §2.2), the two trunk
//! link angles θ3 and θ4 derived from them, and the ranges of motion that make a posture
//! anatomically possible.
//!
//! Every angle is the link's inclination from the +x axis (forward), counter-clockwise
//! positive, in degrees. θ8 is the trunk angle: the line from the hip to the shoulder.
//! The paper computes θ3 (pelvis) and θ4 (torso) from θ8 and θ2 after Fisher (1967) and
//! Freivalds et al. (1984), a rule that could not be recovered; [`TrunkSplit`] holds the two
//! readings docs/model.md allows.

use crate::error::{require_finite, ModelError};
use crate::links::LINK_COUNT;

/// The six input angles, degrees from the +x axis, counter-clockwise positive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Posture {
    /// Lower leg (ankle → knee).
    pub theta1: f64,
    /// Upper leg (knee → hip).
    pub theta2: f64,
    /// Trunk: the hip → shoulder line.
    pub theta8: f64,
    /// Upper arm (shoulder → elbow).
    pub theta5: f64,
    /// Forearm (elbow → wrist).
    pub theta6: f64,
    /// Hand (wrist → grip).
    pub theta7: f64,
}

impl Posture {
    /// Field names in input order, as the CLI's `--posture θ1,θ2,θ8,θ5,θ6,θ7` takes them.
    pub const NAMES: [&'static str; 6] =
        ["theta1", "theta2", "theta8", "theta5", "theta6", "theta7"];

    /// Standing upright, arms hanging.
    pub const UPRIGHT: Posture = Posture {
        theta1: 90.0,
        theta2: 90.0,
        theta8: 90.0,
        theta5: -90.0,
        theta6: -90.0,
        theta7: -90.0,
    };

    /// A posture from the six angles in input order; each must be finite.
    pub fn from_array(values: [f64; 6]) -> Result<Self, ModelError> {
        // Checked without formatting on the happy path: this runs once per evaluation.
        if let Some(i) = values.iter().position(|v| !v.is_finite()) {
            require_finite(&format!("posture.{}", Self::NAMES[i]), values[i])?;
        }
        let [theta1, theta2, theta8, theta5, theta6, theta7] = values;
        Ok(Posture {
            theta1,
            theta2,
            theta8,
            theta5,
            theta6,
            theta7,
        })
    }

    pub fn to_array(&self) -> [f64; 6] {
        [
            self.theta1,
            self.theta2,
            self.theta8,
            self.theta5,
            self.theta6,
            self.theta7,
        ]
    }

    /// All eight link angles, degrees, in chain order (the foot at 0), θ3 and θ4 by `split`.
    /// `pelvis` and `torso` are the two trunk link lengths (the pelvic-rhythm split needs them).
    pub fn link_angles(&self, split: TrunkSplit, pelvis: f64, torso: f64) -> [f64; LINK_COUNT] {
        let (theta3, theta4) = split.trunk_link_angles(self, pelvis, torso);
        [
            0.0,
            self.theta1,
            self.theta2,
            theta3,
            theta4,
            self.theta5,
            self.theta6,
            self.theta7,
        ]
    }
}

/// **Choice** (`trunk split`): how θ3 (pelvis) and θ4 (torso) follow from θ8 and the legs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum TrunkSplit {
    /// θ3 = θ4 = θ8: both trunk links on the hip–shoulder line (default).
    #[default]
    Rigid,
    /// The pelvis takes a share of the trunk's flexion that grows with knee flexion; θ4 is then
    /// solved so that the hip–shoulder line still has angle θ8 exactly. See [`pelvic_rhythm`].
    PelvicRhythm,
}

impl TrunkSplit {
    pub const fn name(self) -> &'static str {
        match self {
            TrunkSplit::Rigid => "rigid",
            TrunkSplit::PelvicRhythm => "pelvic-rhythm",
        }
    }

    /// (θ3, θ4), degrees.
    pub fn trunk_link_angles(self, posture: &Posture, pelvis: f64, torso: f64) -> (f64, f64) {
        match self {
            TrunkSplit::Rigid => (posture.theta8, posture.theta8),
            TrunkSplit::PelvicRhythm => pelvic_rhythm::trunk_link_angles(
                posture.theta1,
                posture.theta2,
                posture.theta8,
                pelvis / torso,
            ),
        }
    }
}

/// The `pelvic-rhythm` trunk split.
///
/// **Assumption** (no source recovered): the pelvis's share `p` of the trunk's flexion from
/// upright (90° − θ8) grows linearly with knee flexion (θ2 − θ1) from [`P_STRAIGHT`](pelvic_rhythm::P_STRAIGHT) with
/// straight knees to [`P_BENT`](pelvic_rhythm::P_BENT) at 160° of flexion, clamped outside that range. The lumbar
/// spine takes the rest. The coefficients are chosen so that the L5/S1 angle θ4 − θ3 stays
/// inside docs/model.md's −30° limit at a horizontal trunk: (1 − 0.75)·90°·(1 + Lp/Lt) ≈ 27°
/// for the default lengths. Slackened hamstrings with bent knees let the pelvis rotate more,
/// which is the direction of the rule, not its size.
pub mod pelvic_rhythm {
    /// Pelvic share of trunk flexion with straight knees.
    pub const P_STRAIGHT: f64 = 0.75;
    /// Pelvic share of trunk flexion at 160° of knee flexion.
    pub const P_BENT: f64 = 0.90;
    /// Knee flexion, degrees, at which the share reaches [`P_BENT`].
    pub const FULL_KNEE_FLEXION: f64 = 160.0;

    /// The pelvic share for a knee flexion in degrees.
    pub fn pelvic_share(knee_flexion: f64) -> f64 {
        let t = (knee_flexion / FULL_KNEE_FLEXION).clamp(0.0, 1.0);
        P_STRAIGHT + (P_BENT - P_STRAIGHT) * t
    }

    /// (θ3, ω3, α3) and (θ4, ω4, α4) in radians from the states (angle, rate, acceleration,
    /// radians) of θ1, θ2 and θ8: [`trunk_link_angles`] differentiated twice by the chain rule.
    /// The pelvic share is linear in knee flexion inside its clamp, constant outside it.
    pub fn trunk_link_states(
        (t1, w1, a1): (f64, f64, f64),
        (t2, w2, a2): (f64, f64, f64),
        (t8, w8, a8): (f64, f64, f64),
        ratio: f64,
    ) -> ((f64, f64, f64), (f64, f64, f64)) {
        use std::f64::consts::FRAC_PI_2;
        let knee = (t2 - t1).to_degrees();
        let p = pelvic_share(knee);
        // dp/d(knee flexion in radians), zero where the share is clamped.
        let slope = if (0.0..=FULL_KNEE_FLEXION).contains(&knee) {
            (P_BENT - P_STRAIGHT) / FULL_KNEE_FLEXION * 180.0 / std::f64::consts::PI
        } else {
            0.0
        };
        let (dp, ddp) = (slope * (w2 - w1), slope * (a2 - a1));
        let flexion = FRAC_PI_2 - t8;
        let t3 = FRAC_PI_2 - p * flexion;
        let w3 = -dp * flexion + p * w8;
        let a3 = -ddp * flexion + 2.0 * dp * w8 + p * a8;
        // θ4 = θ8 − ψ, ψ = asin(s), s = r·sin φ, φ = θ3 − θ8.
        let (phi, dphi, ddphi) = (t3 - t8, w3 - w8, a3 - a8);
        let (sin, cos) = crate::trig::sin_cos_one(phi);
        let s = ratio * sin;
        let ds = ratio * cos * dphi;
        let dds = ratio * (cos * ddphi - sin * dphi * dphi);
        let c = (1.0 - s * s).sqrt();
        let psi = crate::trig::asin_one(s);
        let dpsi = ds / c;
        let ddpsi = dds / c + s * ds * ds / (c * c * c);
        ((t3, w3, a3), (t8 - psi, w8 - dpsi, a8 - ddpsi))
    }

    /// (θ3, θ4) in degrees. `ratio` is pelvis length over torso length (< 1). θ4 makes the
    /// component of hip→shoulder normal to the θ8 line vanish:
    /// Lp·sin(θ3 − θ8) + Lt·sin(θ4 − θ8) = 0.
    pub fn trunk_link_angles(theta1: f64, theta2: f64, theta8: f64, ratio: f64) -> (f64, f64) {
        let p = pelvic_share(theta2 - theta1);
        let theta3 = 90.0 - p * (90.0 - theta8);
        // Call-free sine and arcsine (see `trig::sin_cos_one`): this runs inside every
        // evaluation's posture resolution.
        let sin = crate::trig::sin_cos_one((theta3 - theta8).to_radians()).0;
        let s = (ratio * sin).clamp(-1.0, 1.0);
        let theta4 = theta8 - crate::trig::asin_one(s).to_degrees();
        (theta3, theta4)
    }
}

/// One joint's range of motion: a relative angle between adjacent links and its limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointRange {
    pub joint: &'static str,
    /// How the relative angle is formed from the link angles, for messages.
    pub definition: &'static str,
    pub min: f64,
    pub max: f64,
}

/// docs/model.md's ranges of motion, in joint order. **Assumption**: docs/model.md gives them as
/// program defaults without a source; they are broad adult ranges (ankle, knee, hip, L5/S1,
/// shoulder, elbow, wrist), to be replaced by measured ones where a study has them.
pub const RANGES_OF_MOTION: [JointRange; 7] = [
    JointRange {
        joint: "ankle",
        definition: "theta1",
        min: 45.0,
        max: 130.0,
    },
    JointRange {
        joint: "knee",
        definition: "theta2 - theta1",
        min: 0.0,
        max: 160.0,
    },
    JointRange {
        joint: "hip",
        definition: "theta2 - theta8",
        min: -30.0,
        max: 160.0,
    },
    JointRange {
        joint: "l5s1",
        definition: "theta4 - theta3",
        min: -30.0,
        max: 45.0,
    },
    JointRange {
        joint: "shoulder",
        definition: "theta5 - theta4 + 180",
        min: -60.0,
        max: 180.0,
    },
    JointRange {
        joint: "elbow",
        definition: "theta6 - theta5",
        min: 0.0,
        max: 150.0,
    },
    JointRange {
        joint: "wrist",
        definition: "theta7 - theta6",
        min: -80.0,
        max: 80.0,
    },
];

/// The seven relative joint angles of [`RANGES_OF_MOTION`], degrees, from the link angles
/// (chain order, degrees) and θ8. Plain differences: no wrapping, so inputs are expected on
/// the conventional branch (legs and trunk near 90°, arms hanging at −90°).
pub fn joint_angles(link_angles: &[f64; LINK_COUNT], theta8: f64) -> [f64; 7] {
    let [_, t1, t2, t3, t4, t5, t6, t7] = *link_angles;
    [
        t1,
        t2 - t1,
        t2 - theta8,
        t4 - t3,
        t5 - t4 + 180.0,
        t6 - t5,
        t7 - t6,
    ]
}

/// Whether every joint is within its range of motion (a NaN angle is not): the same test as
/// [`range_of_motion_violation`], eight lanes at once and without a branch per joint, for the
/// evaluation's happy path; the scalar search then names the joint when one is out.
#[inline]
pub fn within_ranges_of_motion(link_angles: &[f64; LINK_COUNT], theta8: f64) -> bool {
    use wide::f64x4;
    const R: [JointRange; 7] = RANGES_OF_MOTION;
    // The eighth lane is padding: 0 within (−∞, ∞).
    const MIN: [f64; 8] = [
        R[0].min,
        R[1].min,
        R[2].min,
        R[3].min,
        R[4].min,
        R[5].min,
        R[6].min,
        f64::NEG_INFINITY,
    ];
    const MAX: [f64; 8] = [
        R[0].max,
        R[1].max,
        R[2].max,
        R[3].max,
        R[4].max,
        R[5].max,
        R[6].max,
        f64::INFINITY,
    ];
    let a = joint_angles(link_angles, theta8);
    let lo = f64x4::new([a[0], a[1], a[2], a[3]]);
    let hi = f64x4::new([a[4], a[5], a[6], 0.0]);
    let lanes = |v: [f64; 8], k: usize| f64x4::new([v[k], v[k + 1], v[k + 2], v[k + 3]]);
    let inside = lo.simd_ge(lanes(MIN, 0))
        & lo.simd_le(lanes(MAX, 0))
        & hi.simd_ge(lanes(MIN, 4))
        & hi.simd_le(lanes(MAX, 4));
    inside.all()
}

/// The first joint outside its range of motion, with its relative angle; `None` if all are in.
#[inline]
pub fn range_of_motion_violation(
    link_angles: &[f64; LINK_COUNT],
    theta8: f64,
) -> Option<(JointRange, f64)> {
    let angles = joint_angles(link_angles, theta8);
    RANGES_OF_MOTION
        .iter()
        .zip(angles)
        .find(|(r, a)| !(*a >= r.min && *a <= r.max))
        .map(|(r, a)| (*r, a))
}

/// Rejects a posture outside the ranges of motion with an error naming the joint, its angle
/// and the range.
#[inline]
pub fn check_range_of_motion(
    link_angles: &[f64; LINK_COUNT],
    theta8: f64,
) -> Result<(), ModelError> {
    match range_of_motion_violation(link_angles, theta8) {
        None => Ok(()),
        Some((r, a)) => Err(ModelError::new(
            format!("posture ({} angle {})", r.joint, r.definition),
            format!("{a:.2}°"),
            format!("{}° to {}° (its range of motion)", r.min, r.max),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The vectorised screen and the scalar search are two forms of one test: they must
    /// agree on every posture, at each limit exactly, just either side of it, and with a NaN.
    /// A wrong bound or lane in the screen shows as a disagreement at that joint's limit.
    #[test]
    fn range_screen_agrees_with_the_scalar_search() {
        // Link angles from joint angles: θ1, θ2, θ8 (= θ3 under the rigid split), then the
        // arm chain, each relative angle put at `value` for the joint being probed.
        let inside = [90.0, 20.0, 0.0, 0.0, 0.0, 30.0, 0.0];
        let link_angles = |joint: [f64; 7]| {
            let t1 = joint[0];
            let t2 = t1 + joint[1];
            let t8 = t2 - joint[2];
            let t3 = t8;
            let t4 = t3 + joint[3];
            let t5 = joint[4] + t4 - 180.0;
            let t6 = t5 + joint[5];
            let t7 = t6 + joint[6];
            ([0.0, t1, t2, t3, t4, t5, t6, t7], t8)
        };
        let mut probes = 0;
        for (k, range) in RANGES_OF_MOTION.iter().enumerate() {
            for edge in [range.min, range.max] {
                for offset in [-1e-9, 0.0, 1e-9, f64::NAN] {
                    let mut joint = inside;
                    joint[k] = edge + offset;
                    let (angles, theta8) = link_angles(joint);
                    let screen = within_ranges_of_motion(&angles, theta8);
                    let search = range_of_motion_violation(&angles, theta8).is_none();
                    assert_eq!(screen, search, "{} at {}", range.joint, joint[k]);
                    probes += 1;
                }
            }
        }
        let (angles, theta8) = link_angles(inside);
        assert!(within_ranges_of_motion(&angles, theta8));
        assert_eq!(probes, 7 * 2 * 4);
    }
}
