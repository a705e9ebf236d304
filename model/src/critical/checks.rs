//! The filters of docs/model.md's "Critical postures", one posture at a time and written for
//! plainness, not speed: the static report prints them for any posture (`posture_checks` in
//! `sagittal static --json`), and the tests compare the fast sweep against them.

use crate::body::Body;
use crate::critical::clearance::{capsules_intersect, ClearancePairs, CAPSULE_RADIUS_FRACTION};
use crate::kinematics::Kinematics;
use crate::links::{Link, JOINT_COUNT, LINK_COUNT};
use crate::posture::range_of_motion_violation;
use crate::units::GRAVITY;

/// Which of the four posture rules a posture passes (the fifth, grip height within a range,
/// belongs to the range, not the posture).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PostureChecks {
    /// Every joint angle within its range of motion.
    pub within_rom: bool,
    /// The whole body's centre of mass with the load lies over the foot, heel to toe.
    pub balanced: bool,
    /// No two tested link capsules overlap.
    pub links_clear: bool,
    /// No joint centre and not the grip below the floor.
    pub above_floor: bool,
}

impl PostureChecks {
    pub fn all(&self) -> bool {
        self.within_rom && self.balanced && self.links_clear && self.above_floor
    }
}

/// The x of the whole body's centre of mass with `load` newtons held at the grip, m.
pub fn centre_of_mass_x(body: &Body, kinematics: &Kinematics, load: f64) -> f64 {
    let load_mass = load / GRAVITY;
    let mut moment = load_mass * kinematics.grip.x;
    let mut mass = load_mass;
    for i in 0..LINK_COUNT {
        moment += body.segments[i].mass * kinematics.com[i].x;
        mass += body.segments[i].mass;
    }
    moment / mass
}

/// Balanced: the centre of mass over the foot, heel ≤ x ≤ toe (both ends included).
pub fn is_balanced(body: &Body, kinematics: &Kinematics, load: f64) -> bool {
    let x = centre_of_mass_x(body, kinematics, load);
    let foot = Link::Foot.index();
    x >= kinematics.proximal[foot].x && x <= kinematics.toe.x
}

/// Above the floor: every joint centre and the grip at or above the floor (the foot's line).
pub fn is_above_floor(kinematics: &Kinematics) -> bool {
    let floor = kinematics.proximal[Link::Foot.index()].y;
    (0..JOINT_COUNT).all(|j| kinematics.joint(j).y >= floor) && kinematics.grip.y >= floor
}

/// Links clear: parry2d's capsule test on every pair `pairs` tests, radii from stature.
pub fn links_clear(body: &Body, kinematics: &Kinematics, pairs: ClearancePairs) -> bool {
    let stature = body.anthropometry.stature;
    let radius = |i: usize| CAPSULE_RADIUS_FRACTION[i] * stature;
    pairs.pairs().into_iter().all(|(i, j)| {
        !capsules_intersect(
            kinematics.proximal[i],
            kinematics.distal()[i],
            radius(i),
            kinematics.proximal[j],
            kinematics.distal()[j],
            radius(j),
        )
    })
}

/// All four rules for a posture given by its link angles (degrees, chain order) and θ8.
pub fn posture_checks(
    body: &Body,
    kinematics: &Kinematics,
    link_angles: &[f64; LINK_COUNT],
    theta8: f64,
    load: f64,
    pairs: ClearancePairs,
) -> PostureChecks {
    PostureChecks {
        within_rom: range_of_motion_violation(link_angles, theta8).is_none(),
        balanced: is_balanced(body, kinematics, load),
        links_clear: links_clear(body, kinematics, pairs),
        above_floor: is_above_floor(kinematics),
    }
}
