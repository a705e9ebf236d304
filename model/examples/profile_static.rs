//! Runs the static evaluation in a loop, for instruction-level profiling
//! (`valgrind --tool=callgrind target/release/examples/profile_static`).
use sagittal_model::anthropometry::{Percentile, PresetSet, Sex};
use sagittal_model::evaluation::evaluate_static_into;
use sagittal_model::{evaluate_static, Body, Options, Posture, SegmentChoices};

fn main() {
    let body = Body::preset(
        Sex::Male,
        Percentile::P50,
        PresetSet::NhanesII,
        SegmentChoices::default(),
    )
    .unwrap();
    let posture = Posture::from_array([80.0, 145.0, 55.0, -100.0, -60.0, -60.0]).unwrap();
    let options = Options::default();
    let mut e = evaluate_static(&body, &posture, 300.0, &options).unwrap();
    let mut sum = 0.0;
    for i in 0..100_000 {
        evaluate_static_into(&mut e, &body, &posture, 300.0 + i as f64 * 1e-6, &options).unwrap();
        sum += e.l5s1.compression;
    }
    println!("{sum}");
}
