//! Parts of the static evaluation timed alone, for finding where its time goes: the posture
//! resolution (angles, finiteness, ranges of motion) and the link directions (eight sines and
//! cosines). Figures in BENCHMARKS.md.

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
    c.bench_function("directions (8 sines and cosines)", |b| {
        b.iter(|| {
            let d = directions(black_box(&motion.angle));
            black_box(&d);
        })
    });
}

criterion_group!(benches, parts);
criterion_main!(benches);
