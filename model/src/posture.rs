//! The posture: the paper's six input angles (θ1, θ2, θ8, θ5, θ6, θ7, §2.2), the two trunk
//! link angles θ3 and θ4 derived from them, and the ranges of motion that make a posture
//! anatomically possible.
//!
//! Every angle is the link's inclination from the +x axis (forward), counter-clockwise
//! positive, in degrees. θ8 is the trunk angle: the line from the hip to the shoulder.
//! The paper computes θ3 (pelvis) and θ4 (torso) from θ8 and θ2 after Fisher (1967) and
//! Freivalds et al. (1984), a rule that could not be recovered; [`TrunkSplit`] holds the two
//! readings docs/model.md allows, the second after Esola et al. (1996). The ranges of motion
//! ([`RANGES_OF_MOTION`]) are the seven joints' and the trunk angle's, each with its source.

use crate::error::{require_finite, Field, ModelError};
use crate::links::LINK_COUNT;
use crate::names;

/// The six input angles, degrees from the +x axis, counter-clockwise positive.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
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
    pub const NAMES: [&'static str; 6] = names::INPUT_ANGLES;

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
            require_finite(Field::PostureAngle(i), values[i])?;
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

    /// The six angles in the order of [`Posture::NAMES`], degrees.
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
    #[inline]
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

/// **Choice** (`trunk split`): how θ3 (pelvis) and θ4 (torso) follow from θ8.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum TrunkSplit {
    /// θ3 = θ4 = θ8: both trunk links on the hip–shoulder line (default).
    #[default]
    Rigid,
    /// The trunk's flexion shared between the lumbar spine (at L5/S1) and the pelvis after
    /// Esola et al. (1996); θ3 and θ4 are solved so that the hip–shoulder line keeps the angle
    /// θ8 exactly. See [`pelvic_rhythm`].
    PelvicRhythm,
    /// θ3 and θ4 measured at every instant: the lumbar angle λ = θ3 − θ4 comes from the
    /// motion (a [`Motion`](crate::Motion) fitted with a measured lumbar angle, such as an
    /// OpenSim motion's pelvis and lumbar coordinates, [`crate::opensim`]) instead of a rule,
    /// and θ3 and θ4 follow from θ8 and λ as under the pelvic rhythm ([`trunk`]). A posture
    /// alone measures no lumbar angle: the static evaluation and the critical sweep refuse
    /// this split ([`TrunkSplit::require_rule`]), and where a motion without a measured lumbar
    /// angle is evaluated under it anyway (the unchecked [`Motion::link_motion`](crate::Motion::link_motion)),
    /// λ is 0, the rigid trunk.
    Measured,
}

impl TrunkSplit {
    /// The name the CLI and the reports use.
    pub const fn name(self) -> &'static str {
        match self {
            TrunkSplit::Rigid => "rigid",
            TrunkSplit::PelvicRhythm => "pelvic-rhythm",
            TrunkSplit::Measured => "measured",
        }
    }

    /// (θ3, θ4), degrees. A posture has no measured lumbar angle: under
    /// [`TrunkSplit::Measured`] this is the trunk line itself (λ = 0).
    pub fn trunk_link_angles(self, posture: &Posture, pelvis: f64, torso: f64) -> (f64, f64) {
        match self {
            TrunkSplit::Rigid | TrunkSplit::Measured => (posture.theta8, posture.theta8),
            TrunkSplit::PelvicRhythm => {
                pelvic_rhythm::trunk_link_angles(posture.theta8, pelvis / torso)
            }
        }
    }

    /// Refuses [`TrunkSplit::Measured`] where only postures are given (a static posture, the
    /// critical sweep's grid): θ3 and θ4 then need a rule that derives them from θ8.
    pub fn require_rule(self) -> Result<Self, ModelError> {
        match self {
            TrunkSplit::Measured => Err(ModelError::new(
                Field::TrunkSplit,
                self.name(),
                "rigid or pelvic-rhythm for a posture (measured needs a motion whose lumbar \
                 angle is measured, such as an OpenSim motion's lumbar coordinates)",
            )),
            rule => Ok(rule),
        }
    }
}

/// The two trunk links from the trunk line θ8 and the lumbar angle λ = θ3 − θ4 (flexion
/// positive), and back: the geometry both the pelvic-rhythm split (λ from Esola's rhythm) and
/// the measured split (λ measured) use. θ3 and θ4 satisfy θ3 − θ4 = λ with the hip→shoulder
/// line at θ8 exactly: its component normal to the θ8 line vanishes,
/// Lp·sin(θ3 − θ8) + Lt·sin(θ4 − θ8) = 0, whence θ3 − θ8 = a with
/// tan a = sin λ / (Lp/Lt + cos λ). `ratio` is Lp/Lt, the pelvis length over the torso's.
pub mod trunk {
    /// a = θ3 − θ8 and its first two derivatives by λ, for lumbar flexion λ (radians) and
    /// `ratio` = pelvis length / torso length: a = asin(sin λ / √(sin²λ + (ratio + cos λ)²)),
    /// the angle whose tangent is sin λ / (ratio + cos λ) (|a| < 90° while ratio + cos λ > 0,
    /// true for every λ in the L5/S1 range).
    #[inline]
    pub(crate) fn pelvis_offset(lambda: f64, ratio: f64) -> (f64, f64, f64) {
        let (sin, cos) = crate::trig::sin_cos_one(lambda);
        let d = ratio + cos;
        let n2 = sin * sin + d * d; // = 1 + ratio² + 2·ratio·cos λ
        let a = crate::trig::asin_one(sin / n2.sqrt());
        // d(atan(N/D))/dλ = (N′D − ND′)/(N² + D²) with N = sin λ, D = ratio + cos λ.
        let da = (1.0 + ratio * cos) / n2;
        let dda = ratio * sin * (1.0 - ratio * ratio) / (n2 * n2);
        (a, da, dda)
    }

    /// (θ3, θ4) in degrees from the trunk line θ8 and the lumbar angle λ (degrees).
    #[inline]
    pub fn links_from_line(theta8: f64, lambda: f64, ratio: f64) -> (f64, f64) {
        // Call-free sine and arcsine (see `trig::sin_cos_one`): this runs inside every
        // evaluation's posture resolution under the pelvic rhythm.
        let a = pelvis_offset(lambda.to_radians(), ratio).0.to_degrees();
        let theta3 = theta8 + a;
        (theta3, theta3 - lambda)
    }

    /// The trunk line θ8 (degrees) through the two trunk links at θ3 and θ4 (degrees): the
    /// inverse of [`links_from_line`], θ8 = θ3 − a(θ3 − θ4).
    pub fn line_from_links(theta3: f64, theta4: f64, ratio: f64) -> f64 {
        theta3
            - pelvis_offset((theta3 - theta4).to_radians(), ratio)
                .0
                .to_degrees()
    }

    /// (θ3, ω3, α3) and (θ4, ω4, α4) in radians from θ8's state and λ's (angle, rate,
    /// acceleration; radians): [`links_from_line`] differentiated twice by the chain rule.
    #[inline]
    pub fn link_states(
        (t8, w8, a8): (f64, f64, f64),
        (lambda, dl, ddl): (f64, f64, f64),
        ratio: f64,
    ) -> ((f64, f64, f64), (f64, f64, f64)) {
        let (a, da, dda) = pelvis_offset(lambda, ratio);
        let t3 = t8 + a;
        let w3 = w8 + da * dl;
        let a3 = a8 + dda * dl * dl + da * ddl;
        ((t3, w3, a3), (t3 - lambda, w3 - dl, a3 - ddl))
    }
}

/// The `pelvic-rhythm` trunk split, after the lumbopelvic rhythm Esola et al. (1996, Spine
/// 21:71–78) measured in standing forward bending.
///
/// The trunk's flexion from upright, φ = 90° − θ8, is shared between the lumbar spine, lumped
/// at L5/S1 (λ = θ3 − θ4, flexion positive), and the pelvis rotating about the hips. Esola's
/// lumbar-to-hip ratios are 1.9 over the first 30° of trunk flexion, 0.9 from 30° to 60° and
/// 0.4 from 60° to 90° ([`LUMBAR_TO_HIP`](pelvic_rhythm::LUMBAR_TO_HIP)); the lumbar share of
/// each 30° is ratio / (1 + ratio), 0.655, 0.474 and 0.286. Read literally that is a
/// piecewise-linear λ(φ) whose slope jumps at 0°, 30°, 60° and 90° (and at the L5/S1
/// extension limit), so along a motion the rates of θ3 and θ4 would jump there and their
/// accelerations be undefined. λ(φ) is instead that rule with each corner rounded
/// ([`lumbar_flexion`](pelvic_rhythm::lumbar_flexion)): over a window about the corner the
/// slope passes from one piece's to the next along the quintic smooth step
/// S(u) = 6u⁵ − 15u⁴ + 10u³, whose first two derivatives vanish at both ends, so λ is three
/// times continuously differentiable everywhere. Outside the windows λ is the piecewise rule
/// itself: in extension (φ < 0) the lumbar spine takes all of it, slope 1 down to its range of
/// motion (−25°), beyond which (reached only by a posture allowed outside the trunk's range)
/// the pelvis takes the rest; beyond 100° λ is constant at 42.44° (Esola's total bend of 111°
/// holds 41.6° of lumbar flexion).
///
/// θ3 and θ4 then satisfy θ3 − θ4 = λ with the hip→shoulder line at θ8 exactly
/// ([`trunk`]).
///
/// The paper follows Fisher (1967), whose rule also depends on the knee; Esola's data are
/// of straight-knee bending and have no knee dependence, so none is modelled.
pub mod pelvic_rhythm {
    /// Esola et al. (1996): lumbar-to-hip ratio of trunk flexion over each 30° of φ, from
    /// upright (0–30°, 30–60°, 60–90°).
    pub const LUMBAR_TO_HIP: [f64; 3] = [1.9, 0.9, 0.4];
    /// The width of each of Esola's phases of trunk flexion, degrees.
    pub const PHASE: f64 = 30.0;

    /// The lumbar share of trunk flexion (dλ/dφ) within each phase: ratio / (1 + ratio).
    pub const fn lumbar_share(phase: usize) -> f64 {
        let r = LUMBAR_TO_HIP[phase];
        r / (1.0 + r)
    }

    /// One corner of the piecewise rule, rounded: the slope dλ/dφ rises by `jump` over
    /// [centre − half, centre + half] (degrees) along the smooth step.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct Corner {
        /// The corner's φ, degrees.
        pub centre: f64,
        /// Half the width of its rounding, degrees.
        pub half: f64,
        /// The rise of the slope dλ/dφ across it.
        pub jump: f64,
    }

    /// Half the width of the rounding at 30°, 60° and 90°, degrees: wide enough that λ″
    /// stays small there (at most 0.027 per degree, at 90°: jump · 1.875 / 20°), narrow
    /// enough that λ at Esola's points stays within half a degree of the piecewise values
    /// (jump · 10° · 5/32: 0.28°, 0.29°, 0.45°; docs/model.md).
    pub const PHASE_ROUNDING: f64 = 10.0;
    /// The width of the upright corner's rounding, degrees, all of it in extension
    /// ([−5°, 0°]): upright stays λ = 0 and the flexion side is Esola's rule untouched; the
    /// price is that leaning back, the lumbar angle is the lean less 0.862° (the share
    /// missed over the window, (1 − 0.655)·5°/2), under the degree the static figures may
    /// move by.
    pub const UPRIGHT_ROUNDING: f64 = 5.0;
    /// Half the width of the rounding at the L5/S1 extension limit, degrees: its window,
    /// [−28.9°, −22.9°], lies outside the trunk's range (leaning back at most 20°).
    pub const EXTENSION_ROUNDING: f64 = 3.0;

    /// The corners of the rounded rule, from extension to flexion: below the first the
    /// slope is 0 (λ held at the L5/S1 extension limit), and their jumps add up to 0 (λ
    /// constant past the last).
    pub const CORNERS: [Corner; 5] = {
        let upright = 1.0 - lumbar_share(0);
        let extension_limit = super::RANGES_OF_MOTION[super::range_index::L5S1].min;
        let half_upright = UPRIGHT_ROUNDING / 2.0;
        [
            // Where the slope-1 line λ = φ + upright·half_upright (the extension side once
            // the upright rounding has taken its share) meets the extension limit.
            Corner {
                centre: extension_limit - upright * half_upright,
                half: EXTENSION_ROUNDING,
                jump: 1.0,
            },
            Corner {
                centre: -half_upright,
                half: half_upright,
                jump: -upright,
            },
            Corner {
                centre: PHASE,
                half: PHASE_ROUNDING,
                jump: lumbar_share(1) - lumbar_share(0),
            },
            Corner {
                centre: 2.0 * PHASE,
                half: PHASE_ROUNDING,
                jump: lumbar_share(2) - lumbar_share(1),
            },
            // −lumbar_share(2), written as minus the sum of the jumps before it in the order
            // `lumbar_flexion` adds them, so that the slope past 100° is 0 to the last bit.
            Corner {
                centre: 3.0 * PHASE,
                half: PHASE_ROUNDING,
                jump: -(1.0 - upright
                    + (lumbar_share(1) - lumbar_share(0))
                    + (lumbar_share(2) - lumbar_share(1))),
            },
        ]
    };

    impl Corner {
        /// The slope's rise so far over the rounding, as (∫ of the step from the window's
        /// start, the step, its derivative), each scaled to degrees of φ: the corner's
        /// contribution to (λ, dλ/dφ, d²λ/dφ²) per unit of `jump`.
        #[inline]
        fn ramp(&self, phi: f64) -> (f64, f64, f64) {
            let width = 2.0 * self.half;
            let u = (phi - self.centre + self.half) / width;
            if u <= 0.0 {
                (0.0, 0.0, 0.0)
            } else if u >= 1.0 {
                // Past the window: ∫₀¹ S = 1/2, then the full step.
                (phi - self.centre, 1.0, 0.0)
            } else {
                let u2 = u * u;
                let u3 = u2 * u;
                // ∫S = u⁶ − 3u⁵ + 5u⁴/2, S = 6u⁵ − 15u⁴ + 10u³, S′ = 30u²(1 − u)².
                let integral = u3 * u * (u2 - 3.0 * u + 2.5);
                let step = u3 * (u * (6.0 * u - 15.0) + 10.0);
                let rise = 30.0 * u2 * (1.0 - u) * (1.0 - u);
                (width * integral, step, rise / width)
            }
        }
    }

    /// λ(φ), dλ/dφ and d²λ/dφ² (degrees, per degree, per degree²) for trunk flexion φ in
    /// degrees (upright 0, forward positive): the piecewise rule with its corners rounded
    /// ([`CORNERS`]), λ(0) = 0 exactly.
    pub fn lumbar_flexion(phi: f64) -> (f64, f64, f64) {
        let (mut lambda, mut slope, mut curvature) = (0.0, 0.0, 0.0);
        for corner in &CORNERS {
            let (ramp, step, rise) = corner.ramp(phi);
            // Measured from upright, so that λ(0) is 0 to the last bit.
            lambda += corner.jump * (ramp - corner.ramp(0.0).0);
            slope += corner.jump * step;
            curvature += corner.jump * rise;
        }
        (lambda, slope, curvature)
    }

    /// (θ3, ω3, α3) and (θ4, ω4, α4) in radians from θ8's state (angle, rate, acceleration,
    /// radians): [`trunk_link_angles`] differentiated twice by the chain rule.
    pub fn trunk_link_states(
        (t8, w8, a8): (f64, f64, f64),
        ratio: f64,
    ) -> ((f64, f64, f64), (f64, f64, f64)) {
        let phi = std::f64::consts::FRAC_PI_2 - t8;
        let (lambda_deg, slope, curvature_per_degree) = lumbar_flexion(phi.to_degrees());
        let lambda = lambda_deg.to_radians();
        // d²λ/dφ² per radian: λ and φ both scale by 180/π, so the per-degree value × 180/π.
        let curvature = curvature_per_degree.to_degrees();
        // φ̇ = −ω8, φ̈ = −α8: λ̇ = λ′·φ̇, λ̈ = λ″·φ̇² + λ′·φ̈.
        let (dl, ddl) = (-slope * w8, curvature * w8 * w8 - slope * a8);
        super::trunk::link_states((t8, w8, a8), (lambda, dl, ddl), ratio)
    }

    /// (θ3, θ4) in degrees for trunk angle θ8 (degrees); `ratio` is pelvis length over torso
    /// length.
    pub fn trunk_link_angles(theta8: f64, ratio: f64) -> (f64, f64) {
        let (lambda, _, _) = lumbar_flexion(90.0 - theta8);
        super::trunk::links_from_line(theta8, lambda, ratio)
    }
}

/// One joint's range of motion: a relative angle between adjacent links and its limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointRange {
    /// The joint's name (`ankle`, …, or `trunk`).
    pub joint: &'static str,
    /// How the relative angle is formed from the link angles, for messages.
    pub definition: &'static str,
    /// Lowest accepted relative angle, degrees.
    pub min: f64,
    /// Highest accepted relative angle, degrees.
    pub max: f64,
    /// Where the limits come from.
    pub source: &'static str,
}

/// How many ranges of motion a posture is checked against: seven joints and the trunk.
pub const RANGE_COUNT: usize = 8;

/// The ranges of motion of docs/model.md ("Ranges of motion"), indexed as
/// [`joint_angles`] returns the angles: the seven joints in chain order, then the trunk.
///
/// Sources of the normal ranges they are built from: hip flexion 0–125°, hyperextension
/// 0–15/30°; knee flexion 0–130/140°; ankle dorsiflexion 0–20° (passive), plantarflexion
/// 0–45/50°; shoulder flexion 0–180°, extension 0–50°; elbow flexion 0–145/160°; wrist flexion
/// 0–80/90°, extension 0–70° (the Merck Manual's "Normal values for range of motion of
/// joints"; the US Veterans Affairs normal ranges); lumbar flexion 40–72° and extension 6–29°
/// over the adult age range (Troke et al. 2005, Clin Rehabil 19:371–379); total forward
/// bending from upright 111° on average (Esola et al. 1996, Spine 21:71–78). Each entry's
/// `source` says how its limits follow from these.
pub const RANGES_OF_MOTION: [JointRange; RANGE_COUNT] = [
    JointRange {
        joint: "ankle",
        definition: "theta1",
        min: 50.0,
        max: 110.0,
        source: "dorsiflexion at most 40° under body weight (deep squat; 20° passive, Merck), \
                 the shank leaning back at most 20°",
    },
    JointRange {
        joint: "knee",
        definition: "theta2 - theta1",
        min: 0.0,
        max: 140.0,
        source: "knee flexion 0–140° (Merck; VA)",
    },
    JointRange {
        joint: "hip",
        definition: "theta2 - theta8",
        min: -30.0,
        max: 160.0,
        source: "hip flexion 125° plus lumbar flexion, hyperextension 15° plus lumbar \
                 extension (Merck; Troke 2005): the hip–shoulder line carries the lumbar spine \
                 under the rigid split",
    },
    JointRange {
        joint: "l5s1",
        definition: "theta3 - theta4",
        min: -25.0,
        max: 60.0,
        source: "lumbar flexion at most 60°, extension at most 25° (Troke 2005); flexion \
                 positive, zero under the rigid split",
    },
    JointRange {
        joint: "shoulder",
        definition: "theta5 - theta4 + 180",
        min: -50.0,
        max: 180.0,
        source: "shoulder flexion 180°, extension 50° (Merck; VA)",
    },
    JointRange {
        joint: "elbow",
        definition: "theta6 - theta5",
        min: 0.0,
        max: 145.0,
        source: "elbow flexion 0–145° (Merck; VA)",
    },
    JointRange {
        joint: "wrist",
        definition: "theta7 - theta6",
        min: -70.0,
        max: 80.0,
        source: "wrist extension 70°, flexion 80° (Merck; VA)",
    },
    JointRange {
        joint: "trunk",
        definition: "theta8",
        min: -20.0,
        max: 110.0,
        source: "forward bending at most 111° from upright (Esola 1996), leaning back at \
                 most 20°",
    },
];

/// Index of each range in [`RANGES_OF_MOTION`] and [`joint_angles`].
pub mod range_index {
    /// Ankle: lower leg against the foot.
    pub const ANKLE: usize = 0;
    /// Knee: upper leg against lower leg.
    pub const KNEE: usize = 1;
    /// Hip: pelvis against upper leg.
    pub const HIP: usize = 2;
    /// L5/S1: torso against pelvis.
    pub const L5S1: usize = 3;
    /// Shoulder: upper arm against torso.
    pub const SHOULDER: usize = 4;
    /// Elbow: forearm against upper arm.
    pub const ELBOW: usize = 5;
    /// Wrist: hand against forearm.
    pub const WRIST: usize = 6;
    /// The trunk's hip-to-shoulder line θ8 against the horizontal.
    pub const TRUNK: usize = 7;
}

/// The trunk angles θ8, degrees, inside both the trunk's range and the hip's (θ2 − θ8) for
/// this θ2: never empty for a θ2 the ankle and knee allow (θ2 − 160 ≤ 90 and θ2 + 30 ≥ 80).
pub fn trunk_angle_limits(theta2: f64) -> (f64, f64) {
    let (hip, trunk) = (
        &RANGES_OF_MOTION[range_index::HIP],
        &RANGES_OF_MOTION[range_index::TRUNK],
    );
    (
        (theta2 - hip.max).max(trunk.min),
        (theta2 - hip.min).min(trunk.max),
    )
}

/// The posture whose joint angles (the relative angles of [`RANGES_OF_MOTION`], degrees) are
/// these, the absolute angles added up along the chain: θ1 the ankle's, θ2 = θ1 + knee,
/// θ8 = θ2 − hip held to the trunk angles [`trunk_angle_limits`] allows, θ5 = shoulder + θ8 −
/// 180 (the shoulder measured on the trunk line, which is the torso under the rigid split),
/// θ6 = θ5 + elbow, θ7 = θ6 + wrist. The inverse of [`joint_angles`] under the rigid split,
/// for postures built from joint ranges (the golden cases, the harness's strategies).
pub fn posture_from_joint_angles(
    ankle: f64,
    knee: f64,
    hip: f64,
    shoulder: f64,
    elbow: f64,
    wrist: f64,
) -> Posture {
    let theta1 = ankle;
    let theta2 = theta1 + knee;
    let (lo, hi) = trunk_angle_limits(theta2);
    let theta8 = (theta2 - hip).clamp(lo, hi);
    let theta5 = shoulder + theta8 - 180.0;
    let theta6 = theta5 + elbow;
    Posture {
        theta1,
        theta2,
        theta8,
        theta5,
        theta6,
        theta7: theta6 + wrist,
    }
}

/// The relative angles of [`RANGES_OF_MOTION`], degrees, from the link angles (chain order,
/// degrees) and θ8. Plain differences: no wrapping, so inputs are expected on the
/// conventional branch (legs and trunk near 90°, arms hanging at −90°).
pub fn joint_angles(link_angles: &[f64; LINK_COUNT], theta8: f64) -> [f64; RANGE_COUNT] {
    let [_, t1, t2, t3, t4, t5, t6, t7] = *link_angles;
    [
        t1,
        t2 - t1,
        t2 - theta8,
        t3 - t4,
        t5 - t4 + 180.0,
        t6 - t5,
        t7 - t6,
        theta8,
    ]
}

/// Whether every joint and the trunk are within their ranges of motion (a NaN angle is not):
/// the same test as [`range_of_motion_violation`], eight lanes at once and without a branch
/// per joint, for the evaluation's happy path; the scalar search then names the joint when
/// one is out.
#[inline]
pub fn within_ranges_of_motion(link_angles: &[f64; LINK_COUNT], theta8: f64) -> bool {
    use wide::f64x4;
    const R: [JointRange; RANGE_COUNT] = RANGES_OF_MOTION;
    const MIN: [f64; RANGE_COUNT] = [
        R[0].min, R[1].min, R[2].min, R[3].min, R[4].min, R[5].min, R[6].min, R[7].min,
    ];
    const MAX: [f64; RANGE_COUNT] = [
        R[0].max, R[1].max, R[2].max, R[3].max, R[4].max, R[5].max, R[6].max, R[7].max,
    ];
    let a = joint_angles(link_angles, theta8);
    let lanes = |v: [f64; RANGE_COUNT], k: usize| f64x4::new([v[k], v[k + 1], v[k + 2], v[k + 3]]);
    let (lo, hi) = (lanes(a, 0), lanes(a, 4));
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
            Field::RangeOfMotion {
                joint: r.joint,
                definition: r.definition,
            },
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
        // arm chain. θ8 follows from the hip angle, except when the trunk range itself is
        // probed; the inside point keeps the hip inside its range either way.
        let inside = [90.0, 20.0, 30.0, 0.0, 0.0, 30.0, 0.0, 80.0];
        let link_angles = |joint: [f64; RANGE_COUNT], trunk_probed: bool| {
            let t1 = joint[0];
            let t2 = t1 + joint[1];
            let t8 = if trunk_probed {
                joint[7]
            } else {
                t2 - joint[2]
            };
            let t3 = t8;
            let t4 = t3 - joint[3];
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
                    let (angles, theta8) = link_angles(joint, k == range_index::TRUNK);
                    let screen = within_ranges_of_motion(&angles, theta8);
                    let search = range_of_motion_violation(&angles, theta8).is_none();
                    assert_eq!(screen, search, "{} at {}", range.joint, joint[k]);
                    probes += 1;
                }
            }
        }
        let (angles, theta8) = link_angles(inside, false);
        assert!(within_ranges_of_motion(&angles, theta8));
        assert_eq!(probes, RANGE_COUNT * 2 * 4);
    }

    /// Esola's ratios give the slopes docs/model.md states to three places; the rounded λ
    /// meets Esola's cumulative angles within 1° (and the fitted values docs/model.md states
    /// to 0.01°), is the piecewise rule itself outside the rounding windows, is upright at
    /// φ = 0 exactly, monotone with a slope in [0, 1], held at the L5/S1 extension limit and
    /// constant past 100°; and the split keeps the hip–shoulder line at θ8 with θ3 − θ4 = λ.
    /// A wrong share, a missing corner, a wrong window or a wrong sign in the offset fails
    /// one of these.
    #[test]
    fn pelvic_rhythm_is_esolas_and_keeps_the_trunk_line() {
        let shares: Vec<f64> = (0..3).map(pelvic_rhythm::lumbar_share).collect();
        for (share, stated) in shares.iter().zip([0.655, 0.474, 0.286]) {
            assert!((share - stated).abs() < 5e-4, "{share} against {stated}");
        }
        let lambda = |phi: f64| pelvic_rhythm::lumbar_flexion(phi).0;
        // Esola's cumulative lumbar angles (docs/model.md), and the curve's own values there.
        for (phi, esola, fitted) in [
            (30.0, 19.65, 19.37),
            (60.0, 33.87, 33.57),
            (90.0, 42.45, 41.99),
            (111.0, 41.6, 42.44),
        ] {
            assert!(
                (lambda(phi) - esola).abs() < 1.0,
                "λ({phi}) = {}",
                lambda(phi)
            );
            assert!(
                (lambda(phi) - fitted).abs() < 0.01,
                "λ({phi}) = {}",
                lambda(phi)
            );
        }
        // Outside the windows, the piecewise rule: slope 1 in extension (less the upright
        // window's share, (1 − 0.655)·5/2), then Esola's slopes from upright.
        let upright_share = (1.0 - shares[0]) * pelvic_rhythm::UPRIGHT_ROUNDING / 2.0;
        assert_eq!(lambda(0.0), 0.0);
        for phi in [-22.0, -15.0, -5.0] {
            assert!(
                (lambda(phi) - (phi + upright_share)).abs() < 1e-12,
                "λ({phi})"
            );
        }
        let piecewise = [
            (10.0, 10.0 * shares[0]),
            (20.0, 20.0 * shares[0]),
            (45.0, 30.0 * shares[0] + 15.0 * shares[1]),
            (75.0, 30.0 * (shares[0] + shares[1]) + 15.0 * shares[2]),
            (100.0, 30.0 * (shares[0] + shares[1] + shares[2])),
        ];
        for (phi, value) in piecewise {
            assert!(
                (lambda(phi) - value).abs() < 1e-12,
                "λ({phi}) = {}",
                lambda(phi)
            );
        }
        let extension_limit = RANGES_OF_MOTION[range_index::L5S1].min;
        assert!((lambda(-40.0) - extension_limit).abs() < 1e-12);
        // Constant past 100° to rounding (the jumps add up to 0 only to the last bit).
        assert!((lambda(100.0) - lambda(130.0)).abs() < 1e-12);
        // Monotone, slope within [0, 1], never past the L5/S1 extension limit.
        let mut previous = lambda(-40.0);
        for k in 1..=1700 {
            let phi = -40.0 + 0.1 * k as f64;
            let (value, slope, _) = pelvic_rhythm::lumbar_flexion(phi);
            // 1e-12: the flat stretches are flat only to rounding.
            assert!(
                value >= previous - 1e-12 && value >= extension_limit - 1e-12,
                "λ({phi}) = {value}"
            );
            assert!((0.0..=1.0).contains(&slope), "λ′({phi}) = {slope}");
            previous = value;
        }
        let ratio = 0.05 / 0.238;
        for theta8 in [-20.0, 0.0, 15.0, 45.0, 75.0, 90.0, 92.0, 110.0] {
            let (t3, t4) = pelvic_rhythm::trunk_link_angles(theta8, ratio);
            assert!(((t3 - t4) - lambda(90.0 - theta8)).abs() < 1e-12);
            // The hip→shoulder vector's direction, lengths in the ratio.
            let (x, y) = (
                ratio * t3.to_radians().cos() + t4.to_radians().cos(),
                ratio * t3.to_radians().sin() + t4.to_radians().sin(),
            );
            assert!(
                (y.atan2(x).to_degrees() - theta8).abs() < 1e-9,
                "θ8 = {theta8}"
            );
        }
    }

    /// λ′ and λ″ are λ's derivatives (central differences, step h = 1e-4°, at every 0.05°
    /// from −40° to 130°), and both are continuous at every window's two ends: λ is C², so
    /// the chain rule holds along any motion. The differences' errors: λ′ from λ,
    /// h²/6·|λ‴| ≈ 1e-8/6·0.08 plus rounding ε·|λ|/h ≈ 1e-10; λ″ from λ′, h²/6·|λ⁗| ≈
    /// 1e-8/6·0.17 plus ε/h ≈ 2e-12; λ″ from λ, rounding 4ε·|λ|/h² ≈ 4e-6: asserted 1e-8,
    /// 1e-8 and 1e-4 per degree. The piecewise rule's slope jumps by up to 0.35 at a corner
    /// and its curvature is 0 where its slope changes; a wrong factor in the smooth step or
    /// its integral fails here.
    #[test]
    fn pelvic_rhythm_derivatives_are_lambdas_and_continuous() {
        let f = pelvic_rhythm::lumbar_flexion;
        let h = 1e-4;
        for k in 0..=3400 {
            let phi = -40.0 + 0.05 * k as f64;
            let ((m, dm, _), (c, dc, ddc), (p, dp, _)) = (f(phi - h), f(phi), f(phi + h));
            let slope = (p - m) / (2.0 * h);
            assert!((slope - dc).abs() < 1e-8, "λ′({phi}): {slope} vs {dc}");
            let curvature = (dp - dm) / (2.0 * h);
            assert!(
                (curvature - ddc).abs() < 1e-8,
                "λ″({phi}): {curvature} vs {ddc}"
            );
            let second = (p - 2.0 * c + m) / (h * h);
            assert!(
                (second - ddc).abs() < 1e-4,
                "λ″({phi}) from λ: {second} vs {ddc}"
            );
        }
        for corner in pelvic_rhythm::CORNERS {
            for edge in [corner.centre - corner.half, corner.centre + corner.half] {
                let ((_, d0, dd0), (_, d1, dd1)) = (f(edge - 1e-9), f(edge + 1e-9));
                assert!((d0 - d1).abs() < 1e-9, "λ′ jumps at {edge}");
                assert!((dd0 - dd1).abs() < 1e-6, "λ″ jumps at {edge}");
            }
        }
    }

    /// The rates and accelerations of θ3 and θ4 are the derivatives of their angles: central
    /// differences along a trunk moving as θ8(t) = θ8₀ + ω·t + ½·α·t², from starts inside
    /// the pieces and inside the rounding windows (φ = −2°, 30°, 60°, 90°), where λ″ enters.
    /// Step 1e-4 s: the central difference's error is O(h²) ≈ 1e-8 of the third derivative,
    /// far below the 1e-6 asserted; a dropped chain-rule term is of the order of the rates
    /// themselves.
    #[test]
    fn pelvic_rhythm_rates_are_the_angles_derivatives() {
        let ratio = 0.05 / 0.238;
        let (w, al) = (0.8, -1.5);
        for start in [20f64, 50.0, 70.0, 100.0, 92.0, 60.0, 30.0, 0.0] {
            let t8 = |t: f64| start.to_radians() + w * t + 0.5 * al * t * t;
            let states = |t: f64| pelvic_rhythm::trunk_link_states((t8(t), w + al * t, al), ratio);
            let h = 1e-4;
            let (p, q) = states(0.0);
            let (pp, qp) = (states(h), states(-h));
            let (p2, q2) = (states(2.0 * h), states(-2.0 * h));
            for (now, plus, minus, plus2, minus2) in
                [(p, pp.0, qp.0, p2.0, q2.0), (q, pp.1, qp.1, p2.1, q2.1)]
            {
                let rate = (plus.0 - minus.0) / (2.0 * h);
                let acc = (plus2.0 - 2.0 * now.0 + minus2.0) / (4.0 * h * h);
                assert!(
                    (rate - now.1).abs() < 1e-6,
                    "rate at θ8 {start}: {rate} {}",
                    now.1
                );
                assert!(
                    (acc - now.2).abs() < 1e-4,
                    "acc at θ8 {start}: {acc} {}",
                    now.2
                );
            }
        }
    }
}
