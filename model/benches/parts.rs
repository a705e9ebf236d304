//! Parts of the static evaluation and the dynamic instant timed alone, for finding where their
//! time goes: the posture resolution (angles, finiteness, ranges of motion), the link
//! directions (eight sines and cosines), the link states of a motion at an instant and the
//! evaluation at given link states. Figures in BENCHMARKS.md.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use sagittal_model::anthropometry::{Percentile, PresetSet, Sex};
use sagittal_model::evaluation::resolve_posture;
use sagittal_model::kinematics::directions;
use sagittal_model::{Body, LinkMotion, Options, Posture, SegmentChoices};

fn parts(c: &mut Criterion) {
    let body = Body::preset(
        Sex::Male,
        Percentile::P50,
        PresetSet::NhanesII,
        SegmentChoices::default(),
    )
    .expect("body");
    let options = Options::default();
    let posture = Posture::from_array([80.0, 145.0, 55.0, -100.0, -60.0, -60.0]).expect("posture");
    let angles = resolve_posture(&body, &posture, &options).expect("valid");
    let motion = LinkMotion::at_rest(angles);
    c.bench_function("resolve posture", |b| {
        b.iter(|| {
            let angles = resolve_posture(black_box(&body), black_box(&posture), &options);
            black_box(&angles);
        })
    });
    let stoop = |theta8| Posture {
        theta8,
        ..Posture::UPRIGHT
    };
    let lift = sagittal_model::Motion::with_mean_trunk_velocity(&stoop(0.0), &stoop(80.0), 25.0)
        .expect("motion");
    let l = body.anthropometry.lengths;
    c.bench_function(
        "link states of a lift at t (the dynamic instant's first part)",
        |b| {
            b.iter(|| {
                let m = lift.link_motion(black_box(0.8), options.trunk_split, l.pelvis, l.torso);
                black_box(&m);
            })
        },
    );
    // The dynamic instant's second part: the evaluation on link states computed beforehand
    // (in the instant's benchmark it has to wait for them).
    let states = lift.link_motion(0.8, options.trunk_split, l.pelvis, l.torso);
    let mut e = sagittal_model::Evaluation::ZERO;
    c.bench_function(
        "evaluation at the lift's link states (the dynamic instant's second part)",
        |b| {
            b.iter(|| {
                sagittal_model::evaluation::evaluate_into(
                    &mut e,
                    black_box(&body),
                    black_box(&states),
                    black_box(300.0),
                    &options,
                    sagittal_model::Vec2::zeros(),
                );
                black_box(&e);
            })
        },
    );
    c.bench_function("directions (8 sines and cosines)", |b| {
        b.iter(|| {
            let d = directions(black_box(&motion.angle));
            black_box(&d);
        })
    });
}

criterion_group!(benches, parts);
criterion_main!(benches);
