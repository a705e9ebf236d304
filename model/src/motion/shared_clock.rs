//! The link states of a motion whose six Slote–Stone cycloids share one clock (§2.1: every
//! from–to motion, every Slote–Stone fit), computed for all eight links at once. This is the
//! first part of every dynamic instant, so it is laid out for speed:
//!
//! - the laws are held in the links' chain order (foot, θ1, θ2, θ8, θ8, θ5, θ6, θ7), as two
//!   four-lane vectors, with each law's rate coefficients D/T and 2πD/T² worked out once
//!   when the motion is built rather than divided out at every instant;
//! - per instant there is one phase, one call-free sine and cosine of it
//!   ([`crate::trig::sin_cos_one`]) and six vector multiply-adds;
//! - the result is written with whole-vector stores. The kinematics reads the angles back as
//!   two vectors ([`crate::kinematics::directions`]); when they were written a number at a
//!   time, the core could not forward those stores to the wide loads, which cost more than
//!   computing the states (BENCHMARKS.md, third session).
//!
//! The foot's lane holds a zero law (the foot rests on the floor). The pelvis and torso lanes
//! hold θ8's law, which is the rigid trunk split; the pelvic-rhythm split then replaces those
//! two lanes from the θ1, θ2 and θ8 lanes, out of line so that the default split's vectors
//! stay in registers. [`super::Motion::link_motion_by_laws`] (through `input_state`, with
//! libm) is the reference this is tested against.

use std::f64::consts::TAU;

use wide::f64x4;

use super::Cycloid;
use crate::kinematics::LinkMotion;
use crate::links::LINK_COUNT;
use crate::posture::TrunkSplit;

/// The six cycloids of a motion on one clock, in the links' chain order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct SharedClock {
    start_time: f64,
    duration: f64,
    /// θ0 of each link's law, rad.
    start: [f64x4; 2],
    /// D, rad.
    displacement: [f64x4; 2],
    /// D/T, rad/s: ω = (D/T)·(1 − cos 2πs).
    rate: [f64x4; 2],
    /// 2πD/T², rad/s²: α = (2πD/T²)·sin 2πs.
    acceleration: [f64x4; 2],
}

/// Which input law (index into [`super::Posture::NAMES`] order) drives each link; `None` for
/// the foot. θ8 drives both trunk links, the rigid split.
const LAW_OF_LINK: [Option<usize>; LINK_COUNT] = [
    None,
    Some(0),
    Some(1),
    Some(2),
    Some(2),
    Some(3),
    Some(4),
    Some(5),
];

impl SharedClock {
    /// The laid-out form of `laws`, which must share `start_time` and `duration` (the caller,
    /// [`super::Motion`], checks that).
    pub(super) fn new(laws: &[Cycloid; 6]) -> Self {
        let lanes = |coefficient: &dyn Fn(&Cycloid) -> f64| {
            let v = LAW_OF_LINK.map(|law| law.map_or(0.0, |i| coefficient(&laws[i])));
            [
                f64x4::new([v[0], v[1], v[2], v[3]]),
                f64x4::new([v[4], v[5], v[6], v[7]]),
            ]
        };
        SharedClock {
            start_time: laws[0].start_time,
            duration: laws[0].duration,
            start: lanes(&|c| c.start),
            displacement: lanes(&|c| c.displacement),
            rate: lanes(&|c| c.displacement / c.duration),
            acceleration: lanes(&|c| TAU * c.displacement / (c.duration * c.duration)),
        }
    }

    /// Every link's angle, velocity and acceleration at `t`, θ3 and θ4 by `split` (`pelvis`
    /// and `torso` the two lengths the pelvic rhythm needs). Before the start and after the
    /// end the phase is clamped, so the links rest at their end angles.
    #[inline]
    pub(super) fn link_motion(
        &self,
        t: f64,
        split: TrunkSplit,
        pelvis: f64,
        torso: f64,
    ) -> LinkMotion {
        let s = ((t - self.start_time) / self.duration).clamp(0.0, 1.0);
        let (sin, cos) = crate::trig::sin_cos_one(TAU * s);
        // s − sin(2πs)/2π, ω's factor 1 − cos 2πs and α's factor sin 2πs, for every lane.
        // Multiplying by the rounded 1/2π rather than dividing by 2π changes the angle by at
        // most an ulp and takes a division off the instant's critical path.
        let progress = f64x4::splat(s - sin * (1.0 / TAU));
        let speed = f64x4::splat(1.0 - cos);
        let turning = f64x4::splat(sin);
        let lanes = |a: f64x4, b: f64x4| -> [f64; LINK_COUNT] { wide::bytemuck::cast([a, b]) };
        let mut m = LinkMotion {
            angle: lanes(
                self.displacement[0].mul_add(progress, self.start[0]),
                self.displacement[1].mul_add(progress, self.start[1]),
            ),
            omega: lanes(self.rate[0] * speed, self.rate[1] * speed),
            alpha: lanes(
                self.acceleration[0] * turning,
                self.acceleration[1] * turning,
            ),
        };
        if split == TrunkSplit::PelvicRhythm {
            split_trunk(&mut m, pelvis / torso);
        }
        m
    }
}

/// Replaces the trunk lanes (θ8's law) by the pelvic-rhythm θ3 and θ4 with their rates.
/// Out of line: inlined, its scalar work made the compiler take the default split's vectors
/// apart too.
#[inline(never)]
fn split_trunk(m: &mut LinkMotion, ratio: f64) {
    let state = |i: usize| (m.angle[i], m.omega[i], m.alpha[i]);
    let (pelvis, torso) = crate::posture::pelvic_rhythm::trunk_link_states(state(3), ratio);
    (m.angle[3], m.omega[3], m.alpha[3]) = pelvis;
    (m.angle[4], m.omega[4], m.alpha[4]) = torso;
}
