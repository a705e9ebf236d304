//! Speed of the analytic model: one static evaluation of a posture — posture to link angles,
//! the range-of-motion check, kinematics, joint loads and L5/S1 (issue 2) — and the dynamic
//! mode, one instant and a whole lift (issue 3). All allocation-free.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use sagittal_model::anthropometry::{Percentile, PresetSet, Sex};
use sagittal_model::evaluation::evaluate;
use sagittal_model::evaluation::{evaluate_into, evaluate_static_into};
use sagittal_model::motion_analysis::summarise;
use sagittal_model::{
    evaluate_static, Body, Motion, Options, Posture, Sampling, SegmentChoices, Vec2,
};

fn male50() -> Body {
    Body::preset(
        Sex::Male,
        Percentile::P50,
        PresetSet::NhanesII,
        SegmentChoices::default(),
    )
    .expect("body")
}

fn static_evaluation(c: &mut Criterion) {
    let body = male50();
    let options = Options::default();
    let posture = Posture::from_array([80.0, 145.0, 55.0, -100.0, -60.0, -60.0]).expect("posture");
    c.bench_function("static evaluation (Table 3 row 1, 300 N)", |b| {
        b.iter(|| {
            let e = evaluate_static(
                black_box(&body),
                black_box(&posture),
                black_box(300.0),
                &options,
            )
            .expect("valid");
            // The whole result is kept: nothing the evaluation computes can be dropped.
            black_box(&e);
        })
    });
    // The same evaluation written into a caller's result, as a loop over postures uses it.
    let mut e = evaluate_static(&body, &posture, 300.0, &options).expect("valid");
    c.bench_function(
        "static evaluation into a result (Table 3 row 1, 300 N)",
        |b| {
            b.iter(|| {
                let checked = evaluate_static_into(
                    &mut e,
                    black_box(&body),
                    black_box(&posture),
                    black_box(300.0),
                    &options,
                );
                black_box(&checked);
                black_box(&e);
            })
        },
    );
}

criterion_group!(benches, static_evaluation);

/// Issue 3: one dynamic instant (the motion's link states at t, then the evaluation), and a
/// 3.2 s lift (case study 1 at 25 deg/s) at 1 ms steps, 3,201 instants, reduced to its peak
/// and safe loads.
fn dynamic_evaluation(c: &mut Criterion) {
    let body = male50();
    let options = Options::default();
    let stoop = |theta8| Posture {
        theta8,
        ..Posture::UPRIGHT
    };
    let motion = Motion::with_mean_trunk_velocity(&stoop(0.0), &stoop(80.0), 25.0).expect("motion");
    let l = body.anthropometry.lengths;
    c.bench_function("dynamic instant (stoop lift, t = 0.8 s, 300 N)", |b| {
        b.iter(|| {
            let m = motion.link_motion(black_box(0.8), options.trunk_split, l.pelvis, l.torso);
            let e = evaluate(
                black_box(&body),
                &m,
                black_box(300.0),
                &options,
                Vec2::zeros(),
            );
            black_box(&e);
        })
    });
    let m0 = motion.link_motion(0.8, options.trunk_split, l.pelvis, l.torso);
    let mut e = evaluate(&body, &m0, 300.0, &options, Vec2::zeros());
    c.bench_function(
        "dynamic instant into a result (stoop lift, t = 0.8 s, 300 N)",
        |b| {
            b.iter(|| {
                let m = motion.link_motion(black_box(0.8), options.trunk_split, l.pelvis, l.torso);
                evaluate_into(
                    &mut e,
                    black_box(&body),
                    &m,
                    black_box(300.0),
                    &options,
                    Vec2::zeros(),
                );
                black_box(&e);
            })
        },
    );
    let times = motion.sample_times(Sampling::Step(0.001)).expect("times");
    assert_eq!(times.len(), 3201);
    c.bench_function(
        "3.2 s lift at 1 ms, 3201 instants (peak and safe loads)",
        |b| {
            b.iter(|| {
                black_box(summarise(
                    black_box(&body),
                    &motion,
                    &times,
                    300.0,
                    &options,
                ))
            })
        },
    );
}

criterion_group!(dynamic, dynamic_evaluation);
criterion_main!(benches, dynamic);
