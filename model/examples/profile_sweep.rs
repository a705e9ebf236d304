//! Runs the critical-posture sweep of the floor–reach range with 100 N, at 10° or the increment
//! given as the first argument, for instruction-level profiling (`valgrind --tool=callgrind
//! target/release/examples/profile_sweep`) and for timing it alone: at 10° the
//! `critical_sweep/floor-reach_10deg` benchmark's work, once, without criterion. Prints the
//! postures considered, so that instructions per posture can be worked out.
use sagittal_model::critical::{sweep, ClearancePairs, Increments, LiftRange, SweepSpec};
use sagittal_model::{Body, Options, Percentile, PresetSet, SegmentChoices, Sex};

fn main() {
    let step: f64 = std::env::args()
        .nth(1)
        .map_or(10.0, |a| a.parse().expect("an increment in degrees"));
    let body = Body::preset(
        Sex::Male,
        Percentile::P50,
        PresetSet::NhanesII,
        SegmentChoices::default(),
    )
    .unwrap();
    let spec = SweepSpec::new(
        LiftRange::FloorReach,
        Increments::uniform(step).unwrap(),
        0.05,
        Some(100.0),
        ClearancePairs::default(),
        100,
    )
    .unwrap();
    let result = sweep(&body, &Options::default(), &spec, &|_, _| {}).unwrap();
    println!("{} postures considered", result.considered);
}
