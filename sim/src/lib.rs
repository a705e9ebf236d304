//! The physics-engine side of sagittal's cross-check: a rapier2d (f64) articulated multibody
//! driven along the same postures and Slote–Stone motions as the analytic model, whose joint
//! loads are measured with rapier's own machinery.
//!
//! Nothing is built here yet (issue 4). The invariant this crate will keep: it may take the
//! model's *input* types (body, posture, trajectory) but never calls the model's mechanics —
//! kinematics, joint loads or compression — or the cross-check would prove nothing.
