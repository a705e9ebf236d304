//! The smoothing-spline fit of a motion file's rows (`--motion-fit spline`) at 10^3, 10^4 and
//! 10^5 rows (the limit of a motion file): the banded fit the model uses, and csaps, the
//! sparse fit it replaced, for the record of how each grows. Figures in BENCHMARKS.md.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use sagittal_model::motion::smoothing_spline;

/// A 1 kHz capture of a noisy angle.
fn rows(n: usize) -> (Vec<f64>, Vec<f64>) {
    let t: Vec<f64> = (0..n).map(|i| i as f64 * 1e-3).collect();
    let y = t
        .iter()
        .enumerate()
        .map(|(i, x)| (3.0 * x).sin() + 1e-3 * ((i * 7919 % 101) as f64 - 50.0))
        .collect();
    (t, y)
}

fn spline(c: &mut Criterion) {
    let mut group = c.benchmark_group("spline fit");
    group.sample_size(10);
    for n in [1_000, 10_000, 100_000] {
        let (t, y) = rows(n);
        group.bench_with_input(BenchmarkId::new("banded", n), &n, |b, _| {
            b.iter(|| black_box(smoothing_spline::fit(black_box(&t), black_box(&y), None)))
        });
        group.bench_with_input(BenchmarkId::new("csaps", n), &n, |b, _| {
            b.iter(|| {
                let s = csaps::CubicSmoothingSpline::new(black_box(&t), black_box(&y))
                    .make()
                    .expect("fits");
                black_box(s.spline().map(|pp| pp.pieces()));
            })
        });
    }
    group.finish();
}

criterion_group!(benches, spline);
criterion_main!(benches);
