//! The L5/S1 stress from the engine's own numbers: the probe's L5/S1 joint load and the
//! probe's own torso orientation (the rapier torso body's rotation at the instant), through
//! the erector-spinae rule of the model's specification (docs/model.md, §2.2 of the paper):
//! the erector spinae act parallel to the torso link, 5 cm behind the disc centre, and balance
//! the extensor moment; FM = max(M, 0) / 0.05 m, compression C = FM + F·u with u the unit
//! vector from L5/S1 to the shoulder, shear F·n with n = (u_y, −u_x).
//!
//! The rule is written here, once, rather than borrowed from the model: it is the definition
//! of an output, and only an independent statement of it makes the model's compression and
//! shear checkable — a wrong lever arm or a compression resolved along the wrong link in the
//! model then shows up as a discrepancy instead of being reproduced on both sides.

use crate::JointLoad;
use sagittal_model::Vec2;

/// The erector spinae's lever arm behind the disc centre, m (Chaffin 1970, as the paper has
/// it).
pub const ERECTOR_LEVER_ARM: f64 = 0.05;

/// The stress at L5/S1 as the engine sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct L5S1Stress {
    /// The L5/S1 joint moment, N·m, positive extensor (counter-clockwise on the torso).
    pub moment: f64,
    /// Erector spinae force, N: max(M, 0) / 0.05 m.
    pub muscle_force: f64,
    /// Disc compression, N: the muscle force plus the joint force along the torso.
    pub compression: f64,
    /// Disc shear, N: the joint force along the torso's normal (u_y, −u_x).
    pub shear: f64,
    /// The torso's unit direction (L5/S1 → shoulder) the stress was resolved along.
    pub torso: Vec2,
}

impl L5S1Stress {
    /// The stress from the L5/S1 joint load `load` on the torso and the torso link's angle
    /// `torso_angle` (rad, from +x, counter-clockwise) as the engine's body has it.
    pub fn from_joint_load(load: &JointLoad, torso_angle: f64) -> Self {
        let torso = Vec2::new(torso_angle.cos(), torso_angle.sin());
        let normal = Vec2::new(torso.y, -torso.x);
        let muscle_force = load.moment.max(0.0) / ERECTOR_LEVER_ARM;
        L5S1Stress {
            moment: load.moment,
            muscle_force,
            compression: muscle_force + load.force.dot(&torso),
            shear: load.force.dot(&normal),
            torso,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rule on a case worked by hand: torso upright (u = +y, n = +x), 100 N·m extensor,
    /// the pelvis pushing the torso up by 400 N and forward by 30 N: FM = 2000 N,
    /// C = 2000 + 400 N, shear 30 N. A flexor moment leaves the muscle slack.
    #[test]
    fn the_erector_rule_by_hand() {
        let load = JointLoad {
            force: Vec2::new(30.0, 400.0),
            moment: 100.0,
        };
        let s = L5S1Stress::from_joint_load(&load, std::f64::consts::FRAC_PI_2);
        assert!((s.muscle_force - 2000.0).abs() < 1e-9);
        assert!((s.compression - 2400.0).abs() < 1e-9);
        assert!((s.shear - 30.0).abs() < 1e-9);
        let flexor = JointLoad {
            moment: -100.0,
            ..load
        };
        let s = L5S1Stress::from_joint_load(&flexor, std::f64::consts::FRAC_PI_2);
        assert_eq!(s.muscle_force, 0.0);
        assert!((s.compression - 400.0).abs() < 1e-9);
    }
}
