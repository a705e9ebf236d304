//! Speed of the analytic model (issue 2): one static evaluation of a posture — posture to
//! link angles, the range-of-motion check, kinematics, joint loads and L5/S1 — which must be
//! allocation-free and well under 50 ns.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use sagittal_model::anthropometry::{fractions, Anthropometry, Percentile, PresetSet, Sex};
use sagittal_model::{evaluate_static, Body, Options, Posture, SegmentChoices};

fn male50() -> Body {
    let a = Anthropometry::preset(
        Sex::Male,
        Percentile::P50,
        PresetSet::NhanesII,
        fractions::PELVIS,
        None,
    )
    .expect("preset");
    Body::new(a, SegmentChoices::default()).expect("body")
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
            black_box(e.l5s1.compression)
        })
    });
}

criterion_group!(benches, static_evaluation);
criterion_main!(benches);
