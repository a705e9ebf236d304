//! The six lifting ranges of docs/model.md ("Critical postures") and the reference heights that
//! bound them — knuckle, shoulder and reach, from the standing posture (docs/model.md,
//! "Anthropometry"), and the floor at y = −ankle height. Heights here are metres above the
//! floor.

use crate::body::Body;
use crate::error::{Field, ModelError};
use crate::kinematics::{Formulation, Kinematics, LinkMotion, Vec2};
use crate::links::Joint;
use crate::posture::{Posture, TrunkSplit};

/// A range the hands move through, from its lower to its upper reference height.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LiftRange {
    /// From the floor to knuckle height.
    FloorKnuckle,
    /// From the floor to shoulder height.
    FloorShoulder,
    /// From the floor to overhead reach.
    FloorReach,
    /// From knuckle to shoulder height.
    KnuckleShoulder,
    /// From knuckle height to overhead reach.
    KnuckleReach,
    /// From shoulder height to overhead reach.
    ShoulderReach,
}

/// A reference height of the standing body.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Level {
    /// The floor: grip height 0.
    Floor,
    /// The grip of the standing body with its arms hanging.
    Knuckle,
    /// The shoulder joint of the standing body.
    Shoulder,
    /// The grip of the standing body with its arms raised overhead.
    Reach,
}

impl LiftRange {
    /// The six ranges, lowest first.
    pub const ALL: [LiftRange; 6] = [
        LiftRange::FloorKnuckle,
        LiftRange::FloorShoulder,
        LiftRange::FloorReach,
        LiftRange::KnuckleShoulder,
        LiftRange::KnuckleReach,
        LiftRange::ShoulderReach,
    ];

    /// The name the CLI and JSON use (`floor-knuckle`).
    pub const fn name(self) -> &'static str {
        match self {
            LiftRange::FloorKnuckle => "floor-knuckle",
            LiftRange::FloorShoulder => "floor-shoulder",
            LiftRange::FloorReach => "floor-reach",
            LiftRange::KnuckleShoulder => "knuckle-shoulder",
            LiftRange::KnuckleReach => "knuckle-reach",
            LiftRange::ShoulderReach => "shoulder-reach",
        }
    }

    /// The range by its name; the error lists the six.
    pub fn from_name(name: &str) -> Result<LiftRange, ModelError> {
        Self::ALL
            .into_iter()
            .find(|r| r.name() == name.trim())
            .ok_or_else(|| {
                ModelError::new(
                    Field::LiftRange,
                    format!("'{name}'"),
                    format!("one of {}", Self::ALL.map(|r| r.name()).join(", ")),
                )
            })
    }

    /// Its lower and upper reference levels.
    pub const fn levels(self) -> (Level, Level) {
        use Level::*;
        match self {
            LiftRange::FloorKnuckle => (Floor, Knuckle),
            LiftRange::FloorShoulder => (Floor, Shoulder),
            LiftRange::FloorReach => (Floor, Reach),
            LiftRange::KnuckleShoulder => (Knuckle, Shoulder),
            LiftRange::KnuckleReach => (Knuckle, Reach),
            LiftRange::ShoulderReach => (Shoulder, Reach),
        }
    }
}

/// The standing body's reference heights, m above the floor.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ReferenceHeights {
    /// The floor is the origin of heights: 0.
    pub floor: f64,
    /// The grip standing upright with the arms hanging.
    pub knuckle: f64,
    /// The shoulder joint standing upright.
    pub shoulder: f64,
    /// The grip standing upright with the arm raised vertically (shoulder flexion 180°).
    pub reach: f64,
}

/// Heights above the floor, m, of a point in the model's frame (ankle at the origin).
#[inline]
pub fn height_above_floor(y: f64, ankle_height: f64) -> f64 {
    y + ankle_height
}

impl ReferenceHeights {
    /// From the body's own kinematics in the two standing postures, so that the heights are
    /// exactly where the model puts the grip and the shoulder.
    pub fn of(body: &Body) -> ReferenceHeights {
        let ankle_height = body.anthropometry.ankle_height;
        let standing = |posture: &Posture| {
            // Upright, the trunk split is irrelevant (θ3 = θ4 = 90° under both readings).
            let l = &body.anthropometry.lengths;
            let angles = posture.link_angles(TrunkSplit::Rigid, l.pelvis, l.torso);
            Kinematics::new(
                body,
                &LinkMotion::at_rest(angles),
                Vec2::zeros(),
                Formulation::NewtonEuler,
            )
        };
        let hanging = standing(&Posture::UPRIGHT);
        let raised = standing(&Posture {
            theta5: 90.0,
            theta6: 90.0,
            theta7: 90.0,
            ..Posture::UPRIGHT
        });
        ReferenceHeights {
            floor: 0.0,
            knuckle: height_above_floor(hanging.grip.y, ankle_height),
            shoulder: height_above_floor(hanging.joint(Joint::Shoulder.index()).y, ankle_height),
            reach: height_above_floor(raised.grip.y, ankle_height),
        }
    }

    /// The height of one reference level, m above the floor.
    pub fn level(&self, level: Level) -> f64 {
        match level {
            Level::Floor => self.floor,
            Level::Knuckle => self.knuckle,
            Level::Shoulder => self.shoulder,
            Level::Reach => self.reach,
        }
    }

    /// The grip heights of `range`, (low, high), m above the floor.
    pub fn bounds(&self, range: LiftRange) -> (f64, f64) {
        let (lo, hi) = range.levels();
        (self.level(lo), self.level(hi))
    }
}
