//! proptest strategies for the cross-validation: bodies (sex, weight 40–140 kg, stature
//! 1.45–2.00 m, or the seven lengths given directly; every choice of docs/model.md), postures within
//! the ranges of motion, loads 0–500 N, and Slote–Stone motions between two such postures in
//! 0.5–5 s. They generate plain *specifications* ([`CaseSpec`]) that print as the inputs a
//! user would type, so a failing or worst case can be shown and replayed; [`CaseSpec::body`],
//! [`CaseSpec::options`] and [`CaseSpec::states`] turn them into the model's inputs.
//!
//! Used by the property tests and, through [`sample`], by `sagittal validate`'s seeded random
//! sample (the same seed draws the same cases).

use proptest::prelude::*;
use proptest::strategy::ValueTree;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use sagittal_model::anthropometry::fractions;
use sagittal_model::evaluation::resolve_posture;
use sagittal_model::motion_analysis::link_motions;
use sagittal_model::posture::{posture_from_joint_angles, RANGES_OF_MOTION};
use sagittal_model::{
    Anthropometry, Body, CompressionLimit, Gyration, LinkLengths, LinkMotion, MassResidual,
    ModelError, Motion, Options, Posture, Sampling, SegmentChoices, Sex, TrunkMassSplit,
    TrunkSplit,
};
use serde::Serialize;

use crate::number::carried;

/// Body weight range of the generated bodies, kg.
pub const WEIGHT_KG: (f64, f64) = (40.0, 140.0);
/// Stature range of the generated bodies, m.
pub const STATURE_M: (f64, f64) = (1.45, 2.00);
/// Load range, N.
pub const LOAD_N: (f64, f64) = (0.0, 500.0);
/// Motion duration range, s.
pub const DURATION_S: (f64, f64) = (0.5, 5.0);

/// Who lifts: everything [`Anthropometry::new`] and [`Body::new`] take.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodySpec {
    pub sex: Sex,
    /// kg
    pub mass: f64,
    /// m
    pub stature: f64,
    /// Hip to L5/S1 as a fraction of stature (the `pelvis length` choice).
    pub pelvis_fraction: f64,
    /// The seven link lengths given directly, m; `None` for Drillis & Contini from stature.
    pub lengths: Option<[f64; 7]>,
    pub choices: SegmentChoices,
}

impl BodySpec {
    pub fn body(&self) -> Result<Body, ModelError> {
        let lengths = self.lengths.map(LinkLengths::from_array).transpose()?;
        let a = Anthropometry::new(
            self.sex,
            self.mass,
            self.stature,
            self.pelvis_fraction,
            lengths,
        )?;
        Body::new(a, self.choices)
    }

    /// The `sagittal` options that make this body.
    pub fn cli_args(&self) -> String {
        let mut s = format!(
            "--sex {} --weight {} --stature {} --pelvis-length {} --mass-residual {} \
             --trunk-mass-split {} --gyration {}",
            self.sex.name(),
            carried(self.mass),
            carried(self.stature),
            carried(self.pelvis_fraction),
            self.choices.mass_residual.name(),
            self.choices.trunk_mass_split.name(),
            self.choices.gyration.name()
        );
        if let Some(l) = self.lengths {
            let l: Vec<String> = l.iter().map(|&v| carried(v)).collect();
            s.push_str(&format!(" --lengths {}", l.join(",")));
        }
        s
    }
}

/// A static posture or a motion.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    Static(Posture),
    Motion {
        from: Posture,
        to: Posture,
        /// s
        duration: f64,
        /// Instants, evenly from start to end inclusive.
        samples: usize,
    },
}

/// One generated case: body, the evaluation options, the load and the posture or motion.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseSpec {
    pub body: BodySpec,
    pub trunk_split: TrunkSplit,
    pub limit: CompressionLimit,
    /// N
    pub load: f64,
    pub shape: Shape,
}

fn angles(p: &Posture) -> String {
    let a: Vec<String> = p.to_array().iter().map(|v| v.to_string()).collect();
    a.join(",")
}

/// A case as the command line that reproduces it with the model or a probe.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseJson {
    /// `static` or `motion`.
    pub kind: &'static str,
    /// The `sagittal static` or `sagittal dynamic` arguments (add `simulate --probe P` for
    /// the engine).
    pub args: String,
}

/// The body's state at any time along a case's motion.
pub type Trajectory = Box<dyn Fn(f64) -> LinkMotion>;

impl CaseSpec {
    pub fn body(&self) -> Result<Body, ModelError> {
        self.body.body()
    }

    /// The model's options. Any posture is allowed: the generated relative angles are inside
    /// their ranges of motion by construction, but the L5/S1 and shoulder angles are measured
    /// from the torso, which the pelvic rhythm turns off the trunk line (see [`postures`]).
    pub fn options(&self) -> Options {
        Options {
            trunk_split: self.trunk_split,
            limit: self.limit,
            allow_any_posture: true,
            ..Options::default()
        }
    }

    /// The link states the model and the probes evaluate: one instant at rest for a static
    /// posture, the motion's sampled instants otherwise.
    pub fn states(&self, body: &Body) -> Result<Vec<(f64, LinkMotion)>, ModelError> {
        let options = self.options();
        match &self.shape {
            Shape::Static(p) => Ok(vec![(
                0.0,
                LinkMotion::at_rest(resolve_posture(body, p, &options)?),
            )]),
            Shape::Motion {
                from,
                to,
                duration,
                samples,
            } => {
                let motion = Motion::slote_stone(from, to, *duration)?;
                let times = motion.sample_times(Sampling::Samples(*samples))?;
                link_motions(body, &motion, &times, &options)
            }
        }
    }

    /// The trajectory [`CaseSpec::states`] samples, as the body's state at any time: `None`
    /// for a static case, which has one instant and nothing between.
    pub fn trajectory(&self, body: &Body) -> Result<Option<Trajectory>, ModelError> {
        let Shape::Motion {
            from, to, duration, ..
        } = &self.shape
        else {
            return Ok(None);
        };
        let motion = Motion::slote_stone(from, to, *duration)?;
        let split = self.options().trunk_split;
        let (pelvis, torso) = (
            body.anthropometry.lengths.pelvis,
            body.anthropometry.lengths.torso,
        );
        Ok(Some(Box::new(move |t| {
            motion.link_motion(t, split, pelvis, torso)
        })))
    }

    pub fn is_static(&self) -> bool {
        matches!(self.shape, Shape::Static(_))
    }

    pub fn to_json(&self) -> CaseJson {
        let common = format!(
            "{} --trunk-split {} --limit {} --load {} --allow-any-posture",
            self.body.cli_args(),
            self.trunk_split.name(),
            self.limit.name(),
            self.load
        );
        match &self.shape {
            Shape::Static(p) => CaseJson {
                kind: "static",
                args: format!("static --posture {} {common}", angles(p)),
            },
            Shape::Motion {
                from,
                to,
                duration,
                samples,
            } => CaseJson {
                kind: "motion",
                args: format!(
                    "dynamic --from {} --to {} --duration {duration} --samples {samples} {common}",
                    angles(from),
                    angles(to)
                ),
            },
        }
    }
}

pub fn sexes() -> impl Strategy<Value = Sex> {
    prop_oneof![Just(Sex::Male), Just(Sex::Female)]
}

/// Every segment-parameter choice: both mass residuals, Dempster's or a pelvis share of
/// 0.15–0.35 of the head–neck–trunk weight, both gyration tables.
pub fn segment_choices() -> impl Strategy<Value = SegmentChoices> {
    (
        prop_oneof![Just(MassResidual::Table), Just(MassResidual::Scaled)],
        prop_oneof![
            Just(TrunkMassSplit::Dempster),
            (0.15..0.35f64).prop_map(TrunkMassSplit::PelvisFraction)
        ],
        prop_oneof![Just(Gyration::Winter), Just(Gyration::DeLeva)],
    )
        .prop_map(
            |(mass_residual, trunk_mass_split, gyration)| SegmentChoices {
                mass_residual,
                trunk_mass_split,
                gyration,
            },
        )
}

/// Bodies: weight and stature in range, the pelvis length 0.04–0.06 of stature around
/// docs/model.md's 0.05, and in one case of three the lengths given directly (Drillis & Contini's
/// from the stature, each scaled by 0.85–1.15: another person's proportions).
pub fn bodies() -> impl Strategy<Value = BodySpec> {
    (
        sexes(),
        WEIGHT_KG.0..=WEIGHT_KG.1,
        STATURE_M.0..=STATURE_M.1,
        0.04..0.06f64,
        prop_oneof![
            2 => Just(None),
            1 => proptest::array::uniform7(0.85..1.15f64).prop_map(Some),
        ],
        segment_choices(),
    )
        .prop_map(|(sex, mass, stature, pelvis, scale, choices)| {
            let lengths = scale.map(|k| {
                let torso = fractions::HIP_TO_SHOULDER - pelvis;
                let base = [
                    fractions::LOWER_LEG,
                    fractions::UPPER_LEG,
                    pelvis,
                    torso,
                    fractions::UPPER_ARM,
                    fractions::FOREARM,
                    fractions::HAND,
                ];
                std::array::from_fn(|i| base[i] * stature * k[i])
            });
            BodySpec {
                sex,
                mass,
                stature,
                pelvis_fraction: pelvis,
                lengths,
                choices,
            }
        })
}

/// Postures whose relative joint angles lie inside [`RANGES_OF_MOTION`] (all but L5/S1, which
/// the trunk split sets), the absolute angles built from them as the chain adds them up. The
/// shoulder angle is built on the trunk line θ8, which is the torso with the rigid split; the
/// pelvic rhythm turns the torso off that line, so its shoulder angle may differ by a few
/// degrees (hence [`CaseSpec::options`] allows any posture).
pub fn postures() -> impl Strategy<Value = Posture> {
    let r = |i: usize| RANGES_OF_MOTION[i].min..=RANGES_OF_MOTION[i].max;
    (r(0), r(1), r(2), r(4), r(5), r(6)).prop_map(|(ankle, knee, hip, shoulder, elbow, wrist)| {
        posture_from_joint_angles(ankle, knee, hip, shoulder, elbow, wrist)
    })
}

pub fn loads() -> impl Strategy<Value = f64> {
    LOAD_N.0..=LOAD_N.1
}

pub fn trunk_splits() -> impl Strategy<Value = TrunkSplit> {
    prop_oneof![Just(TrunkSplit::Rigid), Just(TrunkSplit::PelvicRhythm)]
}

pub fn limits() -> impl Strategy<Value = CompressionLimit> {
    prop_oneof![
        Just(CompressionLimit::Chaffin),
        Just(CompressionLimit::NioshAction),
        Just(CompressionLimit::NioshMaximum),
    ]
}

/// Slote–Stone motions between two postures within the ranges of motion, 0.5–5 s, sampled at
/// `samples` instants. Every intermediate posture is inside the ranges too: all angles share
/// one cycloidal progress, so each relative angle moves between its two in-range ends.
pub fn motion_shapes(samples: usize) -> impl Strategy<Value = Shape> {
    (postures(), postures(), DURATION_S.0..=DURATION_S.1).prop_map(move |(from, to, duration)| {
        Shape::Motion {
            from,
            to,
            duration,
            samples,
        }
    })
}

fn cases(shape: BoxedStrategy<Shape>) -> impl Strategy<Value = CaseSpec> {
    (bodies(), trunk_splits(), limits(), loads(), shape).prop_map(
        |(body, trunk_split, limit, load, shape)| CaseSpec {
            body,
            trunk_split,
            limit,
            load,
            shape,
        },
    )
}

/// Static cases: a body, its choices, a load and a posture.
pub fn static_cases() -> impl Strategy<Value = CaseSpec> {
    cases(postures().prop_map(Shape::Static).boxed())
}

/// Motion cases sampled at `samples` instants.
pub fn motion_cases(samples: usize) -> impl Strategy<Value = CaseSpec> {
    cases(motion_shapes(samples).boxed())
}

/// Motion cases sampled every `step` seconds or a little less (a whole number of intervals
/// spans the motion). The integrating probes take the states between samples from the case's
/// trajectory ([`CaseSpec::trajectory`]), so the step sets which instants are compared, not
/// the probes' error.
pub fn motion_cases_every(step: f64) -> impl Strategy<Value = CaseSpec> {
    let shapes = (postures(), postures(), DURATION_S.0..=DURATION_S.1).prop_map(
        move |(from, to, duration)| Shape::Motion {
            from,
            to,
            duration,
            samples: (duration / step).ceil() as usize + 1,
        },
    );
    cases(shapes.boxed())
}

/// Motions of 0.5–4 s sampled every `step` seconds or a little less, for the stabilised
/// replay: under the rigid trunk split, whose link rates are continuous (see
/// [`smooth_short_motions`]) — a rate that jumps is a velocity no finite torque follows, and
/// the feedback that corrects it would not shrink with dt.
pub fn replay_motions(step: f64) -> impl Strategy<Value = CaseSpec> {
    let shapes = (postures(), postures(), 0.5..=4.0f64).prop_map(move |(from, to, duration)| {
        Shape::Motion {
            from,
            to,
            duration,
            samples: (duration / step).ceil() as usize + 1,
        }
    });
    cases(shapes.boxed()).prop_map(|case| CaseSpec {
        trunk_split: TrunkSplit::Rigid,
        ..case
    })
}

/// Short motions (0.5–0.75 s) sampled every 4 ms: fast enough that the constraint probe's dt
/// term dominates its solver floor, short enough to afford that probe at three dt (its cost
/// is about 10 s of CPU per second of motion at 16000 iterations, so eight of them fit
/// `validate`'s 30 s on two cores). Not shorter: at 0.25–0.5 s, 3 of 30 random motions with
/// heavy loads (up to 477 N) came apart in the constraint probe (joint separation past its
/// limit), a failure of the probe, not of the model. The duration is a whole number of 4 ms
/// steps, so that every such motion's sweep runs at dt = 1, 2 and 4 ms exactly and their
/// constraint runs can share a rapier world (`compare::constraint_outcomes`).
pub fn short_motions() -> impl Strategy<Value = CaseSpec> {
    (
        bodies(),
        trunk_splits(),
        limits(),
        loads(),
        postures(),
        postures(),
        0.5..=0.75f64,
    )
        .prop_map(
            |(body, trunk_split, limit, load, from, to, duration)| CaseSpec {
                body,
                trunk_split,
                limit,
                load,
                shape: {
                    let intervals = (duration / 0.004).round() as usize;
                    Shape::Motion {
                        from,
                        to,
                        duration: intervals as f64 * 0.004,
                        samples: intervals + 1,
                    }
                },
            },
        )
}

/// [`short_motions`] whose link rates are continuous: under the rigid trunk split. The
/// pelvic rhythm's lumbar flexion λ(φ) is piecewise linear (Esola et al. 1996), so where the
/// trunk crosses 30°, 60° or 90° of flexion the rates of θ3 and θ4 jump and the model's
/// accelerations omit the impulse: a test of a probe's convergence order in dt needs a motion
/// without such jumps.
pub fn smooth_short_motions() -> impl Strategy<Value = CaseSpec> {
    short_motions().prop_map(|case| CaseSpec {
        trunk_split: TrunkSplit::Rigid,
        ..case
    })
}

/// `n` values drawn from `strategy` by a generator seeded with `seed`: the same seed, the same
/// values, on every machine (ChaCha).
pub fn sample<S: Strategy>(strategy: S, n: usize, seed: u64) -> Vec<S::Value> {
    let mut bytes = [0u8; 32];
    bytes[..8].copy_from_slice(&seed.to_le_bytes());
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &bytes);
    let mut runner = TestRunner::new_with_rng(Config::default(), rng);
    (0..n)
        .map(|_| {
            strategy
                .new_tree(&mut runner)
                .expect("these strategies never reject")
                .current()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use sagittal_model::posture::joint_angles;

    #[test]
    fn the_same_seed_draws_the_same_cases_and_another_seed_others() {
        let a = sample(motion_cases(5), 20, 7);
        let b = sample(motion_cases(5), 20, 7);
        let c = sample(motion_cases(5), 20, 8);
        assert_eq!(a, b);
        assert_ne!(a, c);
    }

    #[test]
    fn generated_inputs_are_in_range_and_accepted_by_the_model() {
        for case in
            sample(static_cases(), 300, 1)
                .into_iter()
                .chain(sample(motion_cases(4), 100, 2))
        {
            let b = &case.body;
            assert!((WEIGHT_KG.0..=WEIGHT_KG.1).contains(&b.mass));
            assert!((STATURE_M.0..=STATURE_M.1).contains(&b.stature));
            assert!((LOAD_N.0..=LOAD_N.1).contains(&case.load));
            let body = case.body().expect("a valid body");
            let states = case.states(&body).expect("valid states");
            // Every instant's relative angles are within their ranges of motion. The L5/S1 and
            // shoulder ones (3 and 4) are measured from the torso, which the trunk split
            // derives: exact with the rigid split (θ4 = θ8), shifted by the pelvic rhythm.
            for (t, m) in &states {
                let theta8 = match &case.shape {
                    Shape::Static(p) => p.theta8,
                    Shape::Motion {
                        from, to, duration, ..
                    } => {
                        Motion::slote_stone(from, to, *duration)
                            .unwrap()
                            .posture_at(*t)
                            .theta8
                    }
                };
                let rel = joint_angles(&m.angle.map(f64::to_degrees), theta8);
                for (i, r) in RANGES_OF_MOTION.iter().enumerate() {
                    if (i == 3 || i == 4) && case.trunk_split != TrunkSplit::Rigid {
                        continue;
                    }
                    assert!(
                        rel[i] >= r.min - 1e-9 && rel[i] <= r.max + 1e-9,
                        "{} at {}: {case:?}",
                        r.joint,
                        rel[i]
                    );
                }
            }
        }
    }

    #[test]
    fn every_choice_is_drawn() {
        let cases = sample(static_cases(), 400, 3);
        let has = |f: &dyn Fn(&CaseSpec) -> bool| cases.iter().any(f);
        assert!(has(&|c| c.body.sex == Sex::Female) && has(&|c| c.body.sex == Sex::Male));
        assert!(has(&|c| c.body.lengths.is_some()) && has(&|c| c.body.lengths.is_none()));
        assert!(has(
            &|c| c.body.choices.mass_residual == MassResidual::Scaled
        ));
        assert!(has(&|c| c.body.choices.gyration == Gyration::DeLeva));
        assert!(has(&|c| matches!(
            c.body.choices.trunk_mass_split,
            TrunkMassSplit::PelvisFraction(_)
        )));
        assert!(has(&|c| c.trunk_split == TrunkSplit::PelvicRhythm));
        assert!(has(&|c| c.limit == CompressionLimit::NioshMaximum));
    }
}
