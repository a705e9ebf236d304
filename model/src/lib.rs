//! sagittal's analytic model: Khalil & Ramadan (1988), "Biomechanical evaluation of lifting
//! tasks: a microcomputer-based model", as `../shared/MODEL.md` reads it.
//!
//! An eight-link sagittal-plane body (foot, lower leg, upper leg, pelvis, torso, upper arm,
//! forearm, hand) with seven joints (ankle, knee, hip, L5/S1, shoulder, elbow, wrist) gives the
//! force and moment at every joint and the compression on the L5/S1 disc, and from them the
//! largest safe load. Pure functions over plain data: no IO, no simulation engine.
//!
//! The flow: [`anthropometry`] and [`segments`] make a [`body::Body`]; a [`posture::Posture`]
//! gives link angles; [`kinematics`] places and accelerates every point; [`dynamics`] takes
//! equilibrium from the hand down; [`compression`] and [`max_load`] judge L5/S1.
//! [`evaluation`] strings them together.

pub mod anthropometry;
pub mod body;
pub mod compression;
pub mod critical;
pub mod dynamic_mode;
pub mod dynamics;
pub mod error;
pub mod evaluation;
pub mod fault;
pub mod kinematics;
pub mod links;
pub mod max_load;
pub mod posture;
pub mod segments;
pub mod trajectory;
pub mod trig;
pub mod units;

pub use anthropometry::{Anthropometry, LinkLengths, Percentile, PresetSet, Sex};
pub use body::Body;
pub use compression::{CompressionLimit, L5S1};
pub use dynamics::{JointLoads, L5S1Shares};
pub use error::ModelError;
pub use evaluation::{
    evaluate, evaluate_into, evaluate_static, evaluate_static_into, Evaluation, Options,
};
pub use fault::Fault;
pub use kinematics::{Formulation, Kinematics, LinkMotion, Vec2};
pub use links::{Joint, Link};
pub use max_load::{MaxLoad, SafeLoadInterval};
pub use posture::{Posture, TrunkSplit};
pub use segments::{Gyration, MassResidual, SegmentChoices, TrunkMassSplit};
pub use trajectory::{Motion, MotionFit, PostureSample, Sampling};
