//! Runs the static evaluation in a loop, for instruction-level profiling
//! (`valgrind --tool=callgrind target/release/examples/profile_static`), in the build of the
//! vector kernels the processor gets, or with the argument `baseline` in the x86-64 baseline
//! build whatever the processor has.
use sagittal_model::anthropometry::{Percentile, PresetSet, Sex};
use sagittal_model::evaluation::evaluate_static_into_with;
use sagittal_model::kernels::Kernels;
use sagittal_model::{evaluate_static, Body, Options, Posture, SegmentChoices};

fn main() {
    let kernels = match std::env::args().nth(1).as_deref() {
        Some("baseline") => Kernels::BASELINE,
        _ => Kernels::detected(),
    };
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
        let load = 300.0 + i as f64 * 1e-6;
        evaluate_static_into_with(kernels, &mut e, &body, &posture, load, &options).unwrap();
        sum += e.l5s1.compression;
    }
    println!("{sum}");
}
