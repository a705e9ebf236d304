//! Shards of the sweep and of the pruned search: merged, the N parts give exactly what one
//! unsharded run gives (every count, band, extreme and critical posture; for the pruned search
//! everything but the number of postures evaluated, which depends on the workers' timing), and
//! the parts are a partition of the grid (their sizes add up to the grid's).

use sagittal_model::critical::{
    merge_pruned, merge_sweeps, pruned_search, pruned_search_shard, sweep, sweep_shard,
    ClearancePairs, Increments, LiftRange, Shard, SweepSpec,
};
use sagittal_model::{Body, Options, Percentile, PresetSet, SegmentChoices, Sex, TrunkSplit};

fn body() -> Body {
    Body::preset(
        Sex::Female,
        Percentile::P50,
        PresetSet::NhanesII,
        SegmentChoices::default(),
    )
    .unwrap()
}

fn spec(range: LiftRange, step: f64, load: Option<f64>) -> SweepSpec {
    SweepSpec::new(
        range,
        Increments::uniform(step).unwrap(),
        0.05,
        load,
        ClearancePairs::LateralArms,
        25,
    )
    .unwrap()
}

#[test]
fn merged_shards_of_the_sweep_are_the_single_run() {
    let b = body();
    for (range, load, split) in [
        (LiftRange::FloorReach, Some(150.0), TrunkSplit::Rigid),
        (LiftRange::KnuckleShoulder, None, TrunkSplit::PelvicRhythm),
    ] {
        let options = Options {
            trunk_split: split,
            ..Options::default()
        };
        let spec = spec(range, 10.0, load);
        let whole = sweep(&b, &options, &spec, &|_, _| {}).unwrap();
        for n in [1, 2, 4, 7] {
            let parts: Vec<_> = (0..n)
                .map(|k| {
                    sweep_shard(&b, &options, &spec, Shard::new(k, n).unwrap(), &|_, _| {}).unwrap()
                })
                .collect();
            assert!(
                parts.iter().all(|p| p.considered > 0),
                "{n} shards: an empty one"
            );
            assert_eq!(
                merge_sweeps(&parts).unwrap(),
                whole,
                "{} in {n} shards",
                range.name()
            );
        }
    }
}

#[test]
fn merged_shards_of_the_pruned_search_are_the_single_run() {
    let b = body();
    let options = Options::default();
    for (range, step, load) in [
        (LiftRange::FloorReach, 5.0, Some(150.0)),
        (LiftRange::FloorKnuckle, 10.0, None),
    ] {
        let spec = spec(range, step, load);
        let whole = pruned_search(&b, &options, &spec, &|_, _| {}).unwrap();
        for n in [3, 4] {
            let parts: Vec<_> = (0..n)
                .map(|k| {
                    pruned_search_shard(&b, &options, &spec, Shard::new(k, n).unwrap(), &|_, _| {})
                        .unwrap()
                })
                .collect();
            let merged = merge_pruned(&parts).unwrap();
            assert_eq!(merged.considered, whole.considered);
            assert_eq!(
                merged.bands,
                whole.bands,
                "{} at {step}° in {n} shards",
                range.name()
            );
            // Balanced by postures: no shard more than twice its share.
            for p in &parts {
                assert!(p.considered as f64 <= 2.0 * whole.considered as f64 / n as f64);
            }
        }
    }
}

#[test]
fn parts_of_different_runs_do_not_merge() {
    let b = body();
    let o = Options::default();
    let a = sweep_shard(
        &b,
        &o,
        &spec(LiftRange::FloorReach, 10.0, None),
        Shard::new(0, 2).unwrap(),
        &|_, _| {},
    )
    .unwrap();
    let c = sweep_shard(
        &b,
        &o,
        &spec(LiftRange::FloorReach, 10.0, Some(1.0)),
        Shard::new(1, 2).unwrap(),
        &|_, _| {},
    )
    .unwrap();
    assert!(merge_sweeps(&[a, c]).is_err());
}
