//! The banded smoothing-spline fit (`motion::smoothing_spline`, Reinsch's algorithm in O(n))
//! against csaps, the sparse-LDLᵀ fit of the same formulation that the project used before:
//! on random samples, uneven spacing and every smoothing, the same pp coefficients.

use csaps::CubicSmoothingSpline;
use proptest::prelude::*;
use sagittal_model::motion::smoothing_spline;

/// csaps' pp coefficients as rows (highest power first) and its smoothing parameter.
fn csaps_fit(t: &[f64], y: &[f64], smoothing: Option<f64>) -> Vec<Vec<f64>> {
    let spline = CubicSmoothingSpline::new(t, y)
        .with_optional_smooth(smoothing)
        .make()
        .expect("csaps fits");
    let pp = spline.spline().expect("made");
    let coeffs = pp.coeffs();
    let pieces = pp.pieces();
    (0..pp.order())
        .map(|k| (0..pieces).map(|p| coeffs[[0, k * pieces + p]]).collect())
        .collect()
}

/// The largest difference of the two fits' coefficients, each row (power) relative to its
/// largest magnitude in either fit.
fn relative_difference(t: &[f64], y: &[f64], smoothing: Option<f64>) -> f64 {
    let ours = smoothing_spline::fit(t, y, smoothing).expect("fits");
    let theirs = csaps_fit(t, y, smoothing);
    assert_eq!(ours.breaks(), t);
    assert_eq!(ours.coefficients().len(), theirs.len(), "order");
    let mut worst = 0.0f64;
    for (a, b) in ours.coefficients().iter().zip(&theirs) {
        assert_eq!(a.len(), b.len(), "pieces");
        let scale = a
            .iter()
            .chain(b)
            .fold(f64::MIN_POSITIVE, |m, v| m.max(v.abs()));
        for (x, z) in a.iter().zip(b) {
            worst = worst.max((x - z).abs() / scale);
        }
    }
    worst
}

fn samples() -> impl Strategy<Value = (Vec<f64>, Vec<f64>)> {
    // A capture's spacing: a base step from 1 µs to 0.1 s, each step within a factor two of it
    // (jitter, dropped frames), and angles anywhere in ±3 rad.
    (3usize..300, -6.0f64..-1.0).prop_flat_map(|(n, log_step)| {
        (
            prop::collection::vec(0.5f64..1.0, n - 1),
            prop::collection::vec(-3.0f64..3.0, n),
        )
            .prop_map(move |(steps, y)| {
                let mut t = vec![0.0];
                for h in steps {
                    t.push(t[t.len() - 1] + h * 10f64.powf(log_step));
                }
                (t, y)
            })
    })
}

/// The smoothing parameter that weighs the fit's two terms as `ratio` to one: csaps' automatic
/// p is the one that balances the traces, 6(1 − p)·tr(QᵀQ) = p·tr(R) (ratio 1). A given p's
/// effect depends on the spacing (its scale is h³), so the test draws the ratio instead.
fn smoothing_for_ratio(t: &[f64], ratio: f64) -> f64 {
    let h: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    let trace_r: f64 = h.windows(2).map(|w| 2.0 * (w[0] + w[1])).sum();
    let trace_qq: f64 = h
        .windows(2)
        .map(|w| 1.0 / (w[0] * w[0]) + (1.0 / w[0] + 1.0 / w[1]).powi(2) + 1.0 / (w[1] * w[1]))
        .sum();
    let q = ratio * 6.0 * trace_qq / trace_r;
    q / (1.0 + q)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// Both fits solve one symmetric positive definite system A u = Qᵀy,
    /// A = 6(1 − p)QᵀQ + pR, in different orders of operations (a banded LDLᵀ here, a sparse
    /// one in csaps), so they differ by about cond(A)·ε in u and in every coefficient made from
    /// it. With R's share of A from a hundredth to all of it (the automatic p gives a half) R
    /// keeps A well conditioned: over 500 cases (`PROPTEST_CASES=500`) the differences were
    /// at most 1.1e-15 (automatic) and 6.4e-15 (drawn ratio), so 1e-12 leaves a hundredfold
    /// headroom and still catches any wrong term (a difference of order 1).
    #[test]
    fn the_banded_fit_equals_csaps((t, y) in samples(), log_ratio in -2.0f64..8.0) {
        let d = relative_difference(&t, &y, None);
        prop_assert!(d < 1e-12, "automatic smoothing: relative difference {d:e}");
        let p = smoothing_for_ratio(&t, 10f64.powf(log_ratio));
        let d = relative_difference(&t, &y, Some(p));
        prop_assert!(d < 1e-12, "smoothing {p}: relative difference {d:e}");
    }
}

/// As p → 0, A → 6QᵀQ, whose condition grows as n⁴ (10^12 at 1,000 rows) and the two fits
/// part (csaps by 2e-6 there). Which is right is decided by the limit itself: at p = 0 the
/// smoothing spline is the least-squares straight line, known in closed form.
#[test]
fn at_zero_smoothing_the_fit_is_the_least_squares_line() {
    for n in [10usize, 100, 1000] {
        let t: Vec<f64> = (0..n)
            .map(|i| i as f64 * 0.05 + 0.004 * ((i * 37 % 11) as f64))
            .collect();
        let y: Vec<f64> = (0..n)
            .map(|i| ((i * 7919 % 101) as f64 - 50.0) / 20.0)
            .collect();
        let mean_t = t.iter().sum::<f64>() / n as f64;
        let mean_y = y.iter().sum::<f64>() / n as f64;
        let sxy: f64 = t
            .iter()
            .zip(&y)
            .map(|(a, b)| (a - mean_t) * (b - mean_y))
            .sum();
        let sxx: f64 = t.iter().map(|a| (a - mean_t).powi(2)).sum();
        let slope = sxy / sxx;
        let fit = smoothing_spline::fit(&t, &y, Some(0.0)).expect("fits");
        let spread = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for &ti in &t {
            let (v, d1, d2) = fit.state(ti);
            let line = mean_y + slope * (ti - mean_t);
            // The error grows with cond(A) ~ n⁴: observed at most 3.8e-9 (value) and 4.5e-10
            // (slope) of the data's spread at 1,000 rows, where csaps is 2e-6 off; 1e-7 and
            // 1e-8 leave twentyfold headroom. At p = 0 the cubic and quadratic terms are p·u,
            // exactly zero.
            assert!((v - line).abs() <= 1e-7 * spread, "n {n}: {v} vs {line}");
            assert!(
                (d1 - slope).abs() <= 1e-8 * spread,
                "n {n}: slope {d1} vs {slope}"
            );
            assert_eq!(d2, 0.0, "n {n}: curvature");
        }
    }
}

/// Two samples: both fits are the straight line through them.
#[test]
fn two_samples_are_a_line() {
    let d = relative_difference(&[0.0, 0.5], &[1.0, 2.0], None);
    assert_eq!(d, 0.0);
}
