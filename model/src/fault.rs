//! Deliberate errors in the model's equations, switchable at run time, so that the test suite
//! and the cross-validation harness can show that their checks bite: each fault must make
//! some check fail. No fault is ever on unless a caller asks for it.

use crate::links::Link;

/// One seeded error in the mechanics.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Fault {
    /// Every centre of mass measured from the distal end instead of the proximal one.
    ComFromWrongEnd,
    /// The inertial force and moment enter with the wrong sign: m·(−a − g), −I·α.
    InertialSignFlipped,
    /// The I·α term left out of the moment equations.
    InertiaOmitted,
    /// Tangential and normal acceleration terms swapped, as the scan's wording has them:
    /// ω²·r along the tangent and α·r along the normal.
    TangentialNormalSwapped,
    /// Each centre of mass accelerated only about its own proximal joint (the joint's own
    /// acceleration left out); joint and grip accelerations stay right.
    ProximalAccelerationOmitted,
    /// One segment's weight left out of the equilibrium.
    SegmentWeightDropped(Link),
    /// The erector spinae's lever arm behind the disc taken as 5.5 cm instead of 5 cm: the
    /// muscle force 10% short of the moment's.
    ErectorLeverArmLong,
    /// The compression and shear resolved along the pelvis link instead of the torso.
    CompressionAlongPelvis,
    /// The compression and shear axes swapped: the joint force's component normal to the
    /// torso added to the muscle force, the one along it reported as the shear.
    CompressionShearSwapped,
}

impl Fault {
    /// Every fault, with the forearm as the segment whose weight is dropped.
    pub const ALL: [Fault; 9] = [
        Fault::ComFromWrongEnd,
        Fault::InertialSignFlipped,
        Fault::InertiaOmitted,
        Fault::TangentialNormalSwapped,
        Fault::ProximalAccelerationOmitted,
        Fault::SegmentWeightDropped(Link::Forearm),
        Fault::ErectorLeverArmLong,
        Fault::CompressionAlongPelvis,
        Fault::CompressionShearSwapped,
    ];

    pub fn name(self) -> String {
        match self {
            Fault::ComFromWrongEnd => "com-from-wrong-end".into(),
            Fault::InertialSignFlipped => "inertial-sign-flipped".into(),
            Fault::InertiaOmitted => "inertia-omitted".into(),
            Fault::TangentialNormalSwapped => "tangential-normal-swapped".into(),
            Fault::ProximalAccelerationOmitted => "proximal-acceleration-omitted".into(),
            Fault::SegmentWeightDropped(link) => format!("{}-weight-dropped", link.name()),
            Fault::ErectorLeverArmLong => "erector-lever-arm-5.5cm".into(),
            Fault::CompressionAlongPelvis => "compression-along-pelvis".into(),
            Fault::CompressionShearSwapped => "compression-shear-swapped".into(),
        }
    }
}
