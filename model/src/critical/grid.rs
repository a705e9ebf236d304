//! The grid of postures (docs/model.md, "Critical postures"): every posture whose six input angles
//! are integer multiples of their increments and whose joint angles lie in the ranges of
//! motion, so that two programs sweeping the same range at the same increments consider the
//! same postures. An angle is `k · increment` degrees for an integer `k`, computed as exactly
//! that product, and each range-of-motion test is the very expression of
//! [`crate::posture::joint_angles`], so the grid is the set `evaluate_static` accepts.

use crate::error::{Field, ModelError};
use crate::posture::{range_index, JointRange, Posture, RANGES_OF_MOTION};

/// The increment of each input angle, degrees, in input order θ1, θ2, θ8, θ5, θ6, θ7.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Increments(pub [f64; 6]);

/// The range of motion whose span bounds each input angle's increment, in input order: θ1
/// the ankle, θ2 the knee (from θ1), θ8 the trunk, θ5 the shoulder (from θ4), θ6 the elbow,
/// θ7 the wrist.
pub const BOUNDING_JOINT: [usize; 6] = [
    range_index::ANKLE,
    range_index::KNEE,
    range_index::TRUNK,
    range_index::SHOULDER,
    range_index::ELBOW,
    range_index::WRIST,
];

/// The default increment, degrees (docs/model.md).
pub const DEFAULT_INCREMENT: f64 = 5.0;

impl Default for Increments {
    fn default() -> Self {
        Increments([DEFAULT_INCREMENT; 6])
    }
}

impl Increments {
    /// Checks each increment: finite, above zero and no larger than the span of the range of
    /// motion it steps through (a larger step could miss the range entirely).
    pub fn new(values: [f64; 6]) -> Result<Self, ModelError> {
        for (i, &v) in values.iter().enumerate() {
            let r: &JointRange = &RANGES_OF_MOTION[BOUNDING_JOINT[i]];
            let span = r.max - r.min;
            if !(v.is_finite() && v > 0.0 && v <= span) {
                return Err(ModelError::new(
                    Field::Increment(i),
                    v,
                    format!(
                        "an increment in degrees above 0 and at most {span} (the span of the {} \
                         range of motion, {} from {}° to {}°)",
                        r.joint, r.definition, r.min, r.max
                    ),
                ));
            }
        }
        Ok(Increments(values))
    }

    /// The same increment for all six angles.
    pub fn uniform(value: f64) -> Result<Self, ModelError> {
        Self::new([value; 6])
    }

    /// The angle of grid index `k` for input angle `i`, degrees.
    #[inline]
    pub fn angle(&self, i: usize, k: i32) -> f64 {
        k as f64 * self.0[i]
    }
}

/// The grid indices of a posture: input angle `i` is `key[i] · increment[i]`. Ordered
/// lexicographically, which breaks ties between equally bad postures the same way every run.
pub type GridKey = [i32; 6];

/// The posture of a grid key.
pub fn posture_of(key: &GridKey, increments: &Increments) -> Posture {
    let a = |i| increments.angle(i, key[i]);
    Posture {
        theta1: a(0),
        theta2: a(1),
        theta8: a(2),
        theta5: a(3),
        theta6: a(4),
        theta7: a(5),
    }
}

/// The inclusive range of grid indices `k` of input angle `i` whose angle passes `inside`,
/// given that `inside` holds on one interval of angles within roughly [`lo`, `hi`] degrees:
/// it starts one step wider on both sides and shrinks each end until the exact test passes.
/// Empty when `first > last`.
#[inline]
pub fn index_range(
    increments: &Increments,
    i: usize,
    lo: f64,
    hi: f64,
    inside: impl Fn(f64) -> bool,
) -> (i32, i32) {
    let step = increments.0[i];
    let mut first = (lo / step).floor() as i32 - 1;
    let mut last = (hi / step).ceil() as i32 + 1;
    while first <= last && !inside(increments.angle(i, first)) {
        first += 1;
    }
    while last >= first && !inside(increments.angle(i, last)) {
        last -= 1;
    }
    (first, last)
}

/// The limits of range `j` of [`RANGES_OF_MOTION`], degrees.
#[inline]
pub fn range_limits(j: usize) -> (f64, f64) {
    (RANGES_OF_MOTION[j].min, RANGES_OF_MOTION[j].max)
}

/// Whether `angle` lies in joint `j`'s range of motion, as
/// [`crate::posture::range_of_motion_violation`] tests it.
#[inline]
pub fn in_range(j: usize, angle: f64) -> bool {
    let r = &RANGES_OF_MOTION[j];
    angle >= r.min && angle <= r.max
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn index_range_is_exactly_the_multiples_inside() {
        let inc = Increments::uniform(5.0).unwrap();
        // θ1 from 50° to 110°: indices 10 to 22.
        assert_eq!(
            index_range(&inc, 0, 50.0, 110.0, |t| in_range(0, t)),
            (10, 22)
        );
        let inc = Increments::new([7.0, 5.0, 5.0, 5.0, 5.0, 5.0]).unwrap();
        // Multiples of 7 from 56 to 105.
        assert_eq!(
            index_range(&inc, 0, 50.0, 110.0, |t| in_range(0, t)),
            (8, 15)
        );
        // Nothing inside: empty.
        let (f, l) = index_range(&inc, 0, 50.0, 110.0, |_| false);
        assert!(f > l);
    }

    #[test]
    fn increments_refuse_zero_negative_and_wider_than_the_range() {
        assert!(Increments::uniform(0.0).is_err());
        assert!(Increments::uniform(-5.0).is_err());
        assert!(Increments::uniform(f64::NAN).is_err());
        // The narrowest span bounding a step is the ankle's, 60°.
        assert!(Increments::uniform(60.0).is_ok());
        let e = Increments::uniform(61.0).unwrap_err();
        assert_eq!(e.field, Field::Increment(0));
        let e = Increments::new([5.0, 5.0, 5.0, 5.0, 146.0, 5.0]).unwrap_err();
        assert_eq!(e.field, Field::Increment(4));
        assert_eq!(e.field.to_string(), "step.theta6");
    }
}
