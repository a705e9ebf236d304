//! What a constraint-probe chain-step costs as more chains share a rapier world
//! (`constraint::probe_together`): the figures behind `constraint::SIMD_BATCH`. Each world
//! holds n chains of the 50th-percentile male (loads 0 to 10·(n − 1) N) along 20 ms of a stoop at
//! 1 ms (41 steps with the pre-roll) at 16000 iterations; printed: milliseconds per chain-step.
//!
//! `cargo run --release -p sagittal-sim --example world_size`

use sagittal_model::{Body, LinkMotion, Percentile, PresetSet, SegmentChoices, Sex};
use sagittal_sim::constraint::{probe_together, ConstraintJob};
use sagittal_sim::{Between, Chain, ChainSample, ProbeSettings};
use std::f64::consts::TAU;
use std::time::Instant;

/// The stoop of sim's tests, 1 s long, sampled every 1 ms for its first 20 ms.
fn stoop() -> Vec<ChainSample> {
    let from: [f64; 8] = [0.0, 90.0, 90.0, 20.0, 20.0, -90.0, -60.0, -60.0];
    let to: [f64; 8] = [0.0, 85.0, 100.0, 80.0, 80.0, -60.0, -10.0, 0.0];
    (0..=20)
        .map(|k| {
            let t = k as f64 * 1e-3;
            let mut m = LinkMotion::at_rest([0.0; 8]);
            for i in 1..8 {
                let d = (to[i] - from[i]).to_radians();
                m.angle[i] = from[i].to_radians() + d * (t - (TAU * t).sin() / TAU);
                m.omega[i] = d * (1.0 - (TAU * t).cos());
                m.alpha[i] = TAU * d * (TAU * t).sin();
            }
            ChainSample::from_link_motion(t, &m)
        })
        .collect()
}

fn main() {
    let body = Body::preset(
        Sex::Male,
        Percentile::P50,
        PresetSet::default(),
        SegmentChoices::default(),
    )
    .expect("a preset body");
    let motion = stoop();
    let settings = ProbeSettings::fixed(1e-3, 16_000);
    println!("chains in the world | ms per chain-step");
    for n in [1, 8, 16, 20, 24, 32, 64] {
        let chains: Vec<Chain> = (0..n)
            .map(|i| Chain::from_body(&body, 10.0 * i as f64).expect("a valid load"))
            .collect();
        let jobs: Vec<ConstraintJob> = chains
            .iter()
            .map(|chain| ConstraintJob {
                chain,
                motion: &motion,
                between: Between::Hermite,
                settings,
            })
            .collect();
        let started = Instant::now();
        let reports = probe_together(&jobs).expect("valid runs");
        let elapsed = started.elapsed().as_secs_f64();
        let steps: usize = reports.iter().map(|r| r.metadata.steps).sum();
        println!("{n:>19} | {:.2}", 1e3 * elapsed / steps as f64);
    }
}
