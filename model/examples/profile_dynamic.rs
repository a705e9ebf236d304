//! Runs one dynamic instant (the lift's link states at t, then the evaluation) in a loop, for
//! instruction-level profiling (`valgrind --tool=callgrind target/release/examples/profile_dynamic`):
//! the same instant as the `dynamic instant into a result` benchmark, 100,000 times, in the
//! build of the vector kernels the processor gets, or with the argument `baseline` in the
//! x86-64 baseline build whatever the processor has.
use sagittal_model::anthropometry::{Percentile, PresetSet, Sex};
use sagittal_model::evaluation::evaluate_into_with;
use sagittal_model::kernels::Kernels;
use sagittal_model::{Body, Evaluation, Motion, Options, Posture, SegmentChoices, Vec2};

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
    let stoop = |theta8| Posture {
        theta8,
        ..Posture::UPRIGHT
    };
    let motion = Motion::with_mean_trunk_velocity(&stoop(0.0), &stoop(80.0), 25.0).unwrap();
    let options = Options::default();
    let l = body.anthropometry.lengths;
    let mut e = Evaluation::ZERO;
    let mut sum = 0.0;
    for i in 0..100_000 {
        let t = 0.8 + i as f64 * 1e-9;
        let m = motion.link_motion_with(kernels, t, options.trunk_split, l.pelvis, l.torso);
        evaluate_into_with(kernels, &mut e, &body, &m, 300.0, &options, Vec2::zeros());
        sum += e.l5s1.compression;
    }
    println!("{sum}");
}
