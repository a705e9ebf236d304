//! Probe speed: the inverse probe per instant (target ≤ 25 µs), a 3.2 s motion at 1 ms steps
//! through it (3201 instants, target ≤ 100 ms), the constraint probe's cost per step, and that
//! cost when SIMD_BATCH chains share one rapier world (`constraint::probe_together`).

use criterion::{criterion_group, criterion_main, Criterion};
use sagittal_model::{Body, LinkMotion, Percentile, PresetSet, SegmentChoices, Sex};
use sagittal_sim::inverse::InverseProbe;
use sagittal_sim::motion::ChainSample;
use sagittal_sim::{constraint, probe_body, Chain, ProbeKind, ProbeSettings};
use std::f64::consts::TAU;
use std::hint::black_box;

fn body() -> Body {
    Body::preset(
        Sex::Male,
        Percentile::P50,
        PresetSet::default(),
        SegmentChoices::default(),
    )
    .unwrap()
}

/// A cycloidal stoop over `period` s at `step` s.
fn motion(period: f64, step: f64) -> Vec<(f64, LinkMotion)> {
    let from: [f64; 8] = [0.0, 90.0, 90.0, 20.0, 20.0, -90.0, -60.0, -60.0];
    let to: [f64; 8] = [0.0, 85.0, 100.0, 80.0, 80.0, -60.0, -10.0, 0.0];
    let n = (period / step).round() as usize;
    (0..=n)
        .map(|k| {
            let t = k as f64 * step;
            let s = t / period;
            let mut m = LinkMotion::at_rest([0.0; 8]);
            for i in 1..8 {
                let d = (to[i] - from[i]).to_radians();
                m.angle[i] = from[i].to_radians() + d * (s - (TAU * s).sin() / TAU);
                m.omega[i] = d / period * (1.0 - (TAU * s).cos());
                m.alpha[i] = TAU * d / (period * period) * (TAU * s).sin();
            }
            (t, m)
        })
        .collect()
}

fn probes(c: &mut Criterion) {
    let body = body();
    let inverse = ProbeSettings::default_for(ProbeKind::Inverse);
    let chain = Chain::from_body(&body, 100.0).unwrap();
    let lift = motion(3.2, 1e-3);
    let sample = ChainSample::from_link_motion(lift[800].0, &lift[800].1);
    let mut probe = InverseProbe::new(&chain, &inverse).unwrap();
    c.bench_function("inverse probe, one instant", |b| {
        b.iter(|| black_box(probe.loads_at(black_box(&sample))))
    });
    c.bench_function("inverse probe, 3.2 s lift at 1 ms (3201 instants)", |b| {
        b.iter(|| black_box(probe_body(ProbeKind::Inverse, &body, 100.0, &lift, &inverse).unwrap()))
    });
    // 100 ms at 1 ms steps plus the 20-step pre-roll: 121 steps of 1000 PGS iterations.
    let short: Vec<ChainSample> = lift[..=100]
        .iter()
        .map(|(t, m)| ChainSample::from_link_motion(*t, m))
        .collect();
    let settings = ProbeSettings::fixed(1e-3, 16_000);
    let mut group = c.benchmark_group("constraint probe");
    group.sample_size(10);
    group.bench_function("100 ms at 1 ms, 16000 iterations (121 steps)", |b| {
        b.iter(|| black_box(constraint::probe(&chain, &short, &settings).unwrap()))
    });
    // SIMD_BATCH chains (loads 0 to 230 N) along 20 ms of the lift, 41 steps each with the
    // pre-roll, at 4000 iterations: one world each, then all in one world.
    let chains: Vec<Chain> = (0..constraint::SIMD_BATCH)
        .map(|i| Chain::from_body(&body, 10.0 * i as f64).unwrap())
        .collect();
    let brief = &short[..=20];
    let fewer = ProbeSettings::fixed(1e-3, 4000);
    let jobs: Vec<constraint::ConstraintJob> = chains
        .iter()
        .map(|chain| constraint::ConstraintJob {
            chain,
            motion: brief,
            between: sagittal_sim::Between::Hermite,
            settings: fewer,
        })
        .collect();
    let n = constraint::SIMD_BATCH;
    group.bench_function(
        format!("{n} chains x 41 steps at 4000 iterations, each alone"),
        |b| {
            b.iter(|| {
                for j in &jobs {
                    black_box(constraint::probe(j.chain, j.motion, &j.settings).unwrap());
                }
            })
        },
    );
    group.bench_function(
        format!("{n} chains x 41 steps at 4000 iterations, one world"),
        |b| b.iter(|| black_box(constraint::probe_together(&jobs).unwrap())),
    );
    group.finish();
}

criterion_group!(benches, probes);
criterion_main!(benches);
