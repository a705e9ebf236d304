//! The pruned search on one range at one increment, timed: `cargo run --release -p
//! sagittal-model --example pruned_search -- floor-reach 2` prints the wall time, the grid's
//! size and the share of it the bounds and rules skipped (BENCHMARKS.md records the runs).

use std::time::Instant;

use sagittal_model::critical::{pruned_search, ClearancePairs, Increments, LiftRange, SweepSpec};
use sagittal_model::{Body, Options, Percentile, PresetSet, SegmentChoices, Sex};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let range = LiftRange::from_name(args.get(1).map_or("floor-reach", |s| s)).expect("range");
    let step: f64 = args.get(2).map_or(Ok(2.0), |s| s.parse()).expect("step");
    let load: Option<f64> = args.get(3).map(|s| s.parse().expect("load"));
    let body = Body::preset(
        Sex::Male,
        Percentile::P50,
        PresetSet::NhanesII,
        SegmentChoices::default(),
    )
    .expect("preset");
    let spec = SweepSpec::new(
        range,
        Increments::uniform(step).expect("step"),
        0.05,
        load,
        ClearancePairs::default(),
        0,
    )
    .expect("spec");
    let start = Instant::now();
    let r = pruned_search(&body, &Options::default(), &spec, &|_, _| {}).expect("search");
    println!(
        "{} at {step}° load {load:?}: {:.1} s, grid {:.3e} postures, evaluated {}, skipped {:.6}",
        range.name(),
        start.elapsed().as_secs_f64(),
        r.considered as f64,
        r.evaluated,
        r.skipped_share()
    );
}
