//! sagittal's analytic model: Khalil & Ramadan (1988), "Biomechanical evaluation of lifting
//! tasks: a microcomputer-based model", as `../shared/MODEL.md` reads it.
//!
//! An eight-link sagittal-plane body (foot, lower leg, upper leg, pelvis, torso, upper arm,
//! forearm, hand) with seven joints (ankle, knee, hip, L5/S1, shoulder, elbow, wrist) gives the
//! force and moment at every joint and the compression on the L5/S1 disc, and from them the
//! largest safe load. Pure functions over plain data: no IO, no simulation engine.
//!
//! The flow: [`anthropometry`] and [`segments`] make a [`body::Body`]; a [`posture::Posture`]
//! gives link angles; [`kinematics`] places and accelerates every point; [`joint_loads`] takes
//! equilibrium from the hand down; [`compression`] and [`safe_load`] judge L5/S1.
//! [`evaluation`] strings them together.

pub mod anthropometry;
pub mod body;
pub mod compression;
pub mod critical;
pub mod error;
pub mod evaluation;
pub mod fault;
pub mod joint_loads;
pub mod kernels;
pub mod kinematics;
pub mod links;
pub mod motion;
pub mod motion_analysis;
pub mod posture;
pub mod safe_load;
pub mod segments;
pub mod trig;
pub mod units;

pub use anthropometry::{Anthropometry, LinkLengths, Percentile, PresetSet, Sex};
pub use body::Body;
pub use compression::{CompressionLimit, L5S1};
pub use error::ModelError;
pub use evaluation::{
    evaluate, evaluate_into, evaluate_static, evaluate_static_into, Evaluation, Options,
};
pub use fault::Fault;
pub use joint_loads::{JointLoads, L5S1Shares};
pub use kinematics::{Formulation, Kinematics, LinkMotion, Vec2};
pub use links::{Joint, Link};
pub use motion::{Motion, MotionFit, PostureSample, Sampling};
pub use posture::{Posture, TrunkSplit};
pub use safe_load::{MaxLoad, SafeLoadInterval};
pub use segments::{Gyration, MassResidual, SegmentChoices, TrunkMassSplit};
