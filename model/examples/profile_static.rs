//! Runs the static evaluation in a loop, for instruction-level profiling
//! (`valgrind --tool=callgrind target/release/examples/profile_static`).
use sagittal_model::anthropometry::{Percentile, PresetSet, Sex};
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
    let mut sum = 0.0;
    for i in 0..100_000 {
        let e = evaluate_static(
            &body,
            &posture,
            300.0 + i as f64 * 1e-6,
            &Options::default(),
        )
        .unwrap();
        sum += e.l5s1.compression;
    }
    println!("{sum}");
}
