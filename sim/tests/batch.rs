//! Constraint runs sharing one rapier world (`constraint::probe_together`): each chain's loads
//! must be those of its run alone, bit for bit, or batching would change the figures it is
//! only meant to speed up; and the planner must put together only runs that can step alike.

mod common;

use common::{cycloidal_state, male50, STOOP_FROM, STOOP_TO};
use sagittal_sim::constraint::{
    plan_batches, probe_along, probe_together, step_schedule, ConstraintJob, SIMD_BATCH,
};
use sagittal_sim::{Between, Chain, ChainSample, Health, ProbeKind, ProbeSettings, SimError};

/// Iterations for the identity test: few enough that the loads are far from converged, so
/// that one iteration more or less, or the joints solved in another order, moves their last
/// bits (checked below); bit-equal loads then mean the same operations in the same order.
const ITERATIONS: usize = 2000;
const DT: f64 = 1e-3;

/// A stoop of `period` s scaled by `reach` (1 = STOOP_FROM to STOOP_TO), sampled at
/// `samples` instants as `period·k/(samples − 1)`: instants that are multiples of 4 ms only to
/// round-off, like the validation suite's.
fn stoop(
    period: f64,
    reach: f64,
    samples: usize,
) -> (Vec<ChainSample>, impl Fn(f64) -> ChainSample) {
    let to: [f64; 8] =
        std::array::from_fn(|i| STOOP_FROM[i] + reach * (STOOP_TO[i] - STOOP_FROM[i]));
    let state =
        move |t: f64| ChainSample::from_link_motion(t, &cycloidal_state(STOOP_FROM, to, period, t));
    let motion = (0..samples)
        .map(|k| state(period * k as f64 / (samples - 1) as f64))
        .collect();
    (motion, state)
}

/// A chain, its samples and the trajectory they were taken from.
type Case = (Chain, Vec<ChainSample>, Box<dyn Fn(f64) -> ChainSample>);

/// Chains with loads from 0 to 200 N and stoops of 0.2–0.3 s of different reach: enough of
/// them for rapier to solve the shared world in SIMD lanes, of different lengths so that
/// chains leave the world while others run on.
fn cases() -> Vec<Case> {
    let body = male50();
    (0..SIMD_BATCH + 2)
        .map(|i| {
            let load = 8.0 * i as f64;
            let intervals = 50 + 2 * (i % 13);
            let period = 0.004 * intervals as f64;
            let (motion, state) = stoop(period, 0.5 + 0.02 * i as f64, intervals + 1);
            let chain = Chain::from_body(&body, load).unwrap();
            (
                chain,
                motion,
                Box::new(state) as Box<dyn Fn(f64) -> ChainSample>,
            )
        })
        .collect()
}

/// Each case as a job at `settings`.
fn jobs(cases: &[Case], settings: ProbeSettings) -> Vec<ConstraintJob<'_>> {
    cases
        .iter()
        .map(|(chain, motion, state)| ConstraintJob {
            chain,
            motion,
            between: Between::Exact(state.as_ref()),
            settings,
        })
        .collect()
}

#[test]
fn a_chain_in_a_shared_world_gives_its_loads_alone_bit_for_bit() {
    let cases = cases();
    let settings = ProbeSettings::fixed(DT, ITERATIONS);
    let jobs = jobs(&cases, settings);
    let times: Vec<Vec<f64>> = cases
        .iter()
        .map(|c| c.1.iter().map(|s| s.t).collect())
        .collect();
    let plan: Vec<(&[f64], ProbeSettings)> =
        times.iter().map(|t| (t.as_slice(), settings)).collect();
    assert_eq!(
        plan_batches(&plan, 1),
        vec![(0..jobs.len()).collect::<Vec<_>>()],
        "one world for runs of one dt and count"
    );
    let together = probe_together(&jobs).unwrap();
    for (i, (job, shared)) in jobs.iter().zip(&together).enumerate() {
        let alone = probe_along(job.chain, job.motion, job.between, &settings).unwrap();
        let (a, s) = (alone.output.unwrap(), shared.output.clone().unwrap());
        assert_eq!(a.loads.len(), job.motion.len());
        assert!(
            a == s,
            "run {i}: its loads in the shared world are not its loads alone"
        );
        assert_eq!(alone.metadata.steps, shared.metadata.steps);
    }
    // The comparison can fail: one iteration more moves the loads' bits, so the solver is
    // not at a fixed point where any order of solving would agree.
    let job = &jobs[3];
    let more = probe_along(
        job.chain,
        job.motion,
        job.between,
        &ProbeSettings::fixed(DT, ITERATIONS + 1),
    )
    .unwrap();
    assert!(more.output.unwrap().loads != together[3].output.as_ref().unwrap().loads);
}

#[test]
fn the_planner_shares_a_world_only_among_runs_that_step_alike() {
    let cases = cases();
    let times: Vec<Vec<f64>> = cases
        .iter()
        .map(|c| c.1.iter().map(|s| s.t).collect())
        .collect();
    // Instants at round-off from multiples of 4 ms: every step is dt = 1 ms exactly.
    let fixed = ProbeSettings::fixed(DT, ITERATIONS);
    for t in &times {
        assert!(step_schedule(t, &fixed).iter().all(|&dt| dt == DT));
    }
    let at = |settings: &dyn Fn(usize) -> ProbeSettings| -> Vec<Vec<usize>> {
        let plan: Vec<(&[f64], ProbeSettings)> = times
            .iter()
            .enumerate()
            .map(|(i, t)| (t.as_slice(), settings(i)))
            .collect();
        plan_batches(&plan, 1)
    };
    let n = times.len();
    // Two iteration counts: neither group reaches SIMD_BATCH, so every run is alone.
    let split = at(&|i| ProbeSettings::fixed(DT, if i % 2 == 0 { 2000 } else { 4000 }));
    assert_eq!(split, (0..n).map(|i| vec![i]).collect::<Vec<_>>());
    // One run at another dt or with a convergence test leaves the world to the others.
    let odd = at(&|i| match i {
        0 => ProbeSettings::fixed(2e-3, ITERATIONS),
        1 => ProbeSettings::default_for(ProbeKind::Constraint),
        _ => fixed,
    });
    assert_eq!(odd, vec![vec![0], vec![1], (2..n).collect()]);
    // A run whose samples are not on the others' 4 ms grid steps at its own dt.
    let mut shifted = times.clone();
    shifted[5] = times[5].iter().map(|t| t * 1.001).collect();
    let plan: Vec<(&[f64], ProbeSettings)> =
        shifted.iter().map(|t| (t.as_slice(), fixed)).collect();
    let worlds = plan_batches(&plan, 1);
    assert!(worlds.contains(&vec![5]), "{worlds:?}");
    assert_eq!(worlds.iter().map(Vec::len).sum::<usize>(), n);
    // Twice SIMD_BATCH runs for two threads: two worlds, each still solved in SIMD lanes.
    let twice: Vec<Vec<f64>> = (0..2 * SIMD_BATCH).map(|i| times[i % n].clone()).collect();
    let plan: Vec<(&[f64], ProbeSettings)> = twice.iter().map(|t| (t.as_slice(), fixed)).collect();
    let worlds = plan_batches(&plan, 2);
    assert_eq!(worlds.len(), 2);
    assert!(worlds.iter().all(|w| w.len() == SIMD_BATCH), "{worlds:?}");
    assert_eq!(plan_batches(&plan, 8).len(), 2, "no world below SIMD_BATCH");
}

#[test]
fn runs_that_cannot_step_alike_are_refused_by_name() {
    let body = male50();
    let chain = Chain::from_body(&body, 50.0).unwrap();
    let (motion, state) = stoop(0.2, 1.0, 51);
    let (coarse, coarse_state) = stoop(0.2, 1.0, 26);
    let fine = |settings| ConstraintJob {
        chain: &chain,
        motion: &motion,
        between: Between::Exact(&state),
        settings,
    };
    let fixed = ProbeSettings::fixed(DT, 100);
    let field = |e: SimError| match e {
        SimError::Invalid { field, .. } => field,
        other => panic!("{other}"),
    };
    let e = probe_together(&[fine(fixed), fine(ProbeSettings::fixed(DT, 200))]);
    assert_eq!(field(e.unwrap_err()), "iterations");
    let two_ms = ConstraintJob {
        chain: &chain,
        motion: &coarse,
        between: Between::Exact(&coarse_state),
        settings: ProbeSettings::fixed(2e-3, 100),
    };
    let e = probe_together(&[fine(fixed), two_ms]);
    assert_eq!(field(e.unwrap_err()), "dt");
    let e = probe_together(&[fine(ProbeSettings::default_for(ProbeKind::Constraint))]);
    assert_eq!(field(e.unwrap_err()), "convergence");
    // An empty batch is no runs, not an error.
    assert!(probe_together(&[]).unwrap().is_empty());
}

/// A run that comes apart leaves the world mid-run (a 300 N lift of three times the stoop's
/// reach in 60 ms, which pulls a joint past the probe's 1 mm limit at t = 25 ms): its report
/// is its failure alone, and the runs left in the world go on as they would alone.
#[test]
fn a_run_that_comes_apart_leaves_the_others_as_they_were() {
    let mut cases = cases();
    let (motion, state) = stoop(0.06, 3.0, 16);
    cases[4] = (
        Chain::from_body(&male50(), 300.0).unwrap(),
        motion,
        Box::new(state),
    );
    let settings = ProbeSettings::fixed(DT, ITERATIONS);
    let jobs = jobs(&cases, settings);
    let together = probe_together(&jobs).unwrap();
    for (i, (job, shared)) in jobs.iter().zip(&together).enumerate() {
        let alone = probe_along(job.chain, job.motion, job.between, &settings).unwrap();
        if i == 4 {
            assert!(
                matches!(alone.health, Health::Diverged { .. }),
                "{:?}",
                alone.health
            );
        }
        assert_eq!(alone.health, shared.health, "run {i}");
        assert!(alone.output == shared.output, "run {i}");
    }
}
