//! The cubic smoothing spline of measured postures (`--motion-fit spline`), fitted in time
//! linear in the number of samples: Reinsch's (1967) algorithm, whose system for the second
//! derivatives at the interior samples is symmetric, positive definite and pentadiagonal, so a
//! banded LDLᵀ factorisation solves it in O(n). The formulation, the smoothing parameter's
//! meaning (0 a straight line, 1 the interpolating spline) and its automatic choice are those
//! of csaps (de Boor's `csaps`), which the project used before; `model/tests/spline_fit.rs`
//! holds the two together. Unit weights: every sample counts the same.

use super::PiecewisePolynomial;
use crate::error::{Field, ModelError};

/// The smoothing spline through `(times, values)`: `times` strictly increasing, at least two;
/// `smoothing` in [0, 1], or `None` for csaps' automatic choice
/// p = 1 / (1 + trace(R) / (6 trace(QᵀQ))).
pub fn fit(
    times: &[f64],
    values: &[f64],
    smoothing: Option<f64>,
) -> Result<PiecewisePolynomial, ModelError> {
    let unfit = |why: &str| {
        ModelError::new(
            Field::Motion,
            "the samples",
            format!("samples a smoothing spline can fit ({why})"),
        )
    };
    let n = times.len();
    if n < 2 || values.len() != n {
        return Err(unfit("at least two samples, one value per time"));
    }
    let dx: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    if dx.iter().any(|h| !(*h > 0.0 && h.is_finite())) {
        return Err(unfit("strictly increasing finite times"));
    }
    let slope: Vec<f64> = (0..n - 1)
        .map(|i| (values[i + 1] - values[i]) / dx[i])
        .collect();
    if n == 2 {
        // A straight line through both samples, whatever the smoothing.
        return Ok(PiecewisePolynomial {
            breaks: times.to_vec(),
            coefficients: vec![vec![slope[0]], vec![values[0]]],
        });
    }

    // Qᵀ (n−2 × n) holds the second divided differences: row j is
    // (1/h_j, −(1/h_j + 1/h_{j+1}), 1/h_{j+1}) at columns j, j+1, j+2. QᵀQ is pentadiagonal;
    // R (n−2 × n−2) is tridiagonal with 2(h_j + h_{j+1}) on its diagonal and h_{j+1} beside it.
    let m = n - 2;
    let inv: Vec<f64> = dx.iter().map(|h| 1.0 / h).collect();
    let q = |j: usize| (inv[j], -(inv[j] + inv[j + 1]), inv[j + 1]);
    let mut qq0 = vec![0.0; m];
    let mut qq1 = vec![0.0; m];
    let mut qq2 = vec![0.0; m];
    for j in 0..m {
        let (a, b, c) = q(j);
        qq0[j] = a * a + b * b + c * c;
        if j + 1 < m {
            // Row j's columns j+1, j+2 against row j+1's first two entries.
            let (a1, b1, _) = q(j + 1);
            qq1[j] = b * a1 + c * b1;
        }
        if j + 2 < m {
            qq2[j] = c * inv[j + 2];
        }
    }
    let r0: Vec<f64> = (0..m).map(|j| 2.0 * (dx[j] + dx[j + 1])).collect();
    let r1: Vec<f64> = (0..m).map(|j| dx[j + 1]).collect();

    let p = match smoothing {
        Some(p) => p,
        None => {
            let trace_r: f64 = r0.iter().sum();
            let trace_qq: f64 = qq0.iter().sum();
            1.0 / (1.0 + trace_r / (6.0 * trace_qq))
        }
    };
    let s1 = 6.0 * (1.0 - p);

    // A = 6(1 − p) QᵀQ + p R, u = A⁻¹ Qᵀy: the second derivatives (over p) at the interior
    // samples.
    let a0: Vec<f64> = (0..m).map(|j| s1 * qq0[j] + p * r0[j]).collect();
    let a1: Vec<f64> = (0..m)
        .map(|j| {
            if j + 1 < m {
                s1 * qq1[j] + p * r1[j]
            } else {
                0.0
            }
        })
        .collect();
    let a2: Vec<f64> = (0..m).map(|j| s1 * qq2[j]).collect();
    let rhs: Vec<f64> = (0..m).map(|j| slope[j + 1] - slope[j]).collect();
    let u = solve_pentadiagonal(&a0, &a1, &a2, &rhs)
        .ok_or_else(|| unfit("a system that is positive definite in floating point"))?;

    // The fitted values y − 6(1 − p) Q u, and the pp coefficients of each piece.
    let padded = |v: &[f64]| {
        let mut out = Vec::with_capacity(v.len() + 2);
        out.push(0.0);
        out.extend_from_slice(v);
        out.push(0.0);
        out
    };
    let u_pad = padded(&u);
    let d1: Vec<f64> = (0..n - 1)
        .map(|i| (u_pad[i + 1] - u_pad[i]) / dx[i])
        .collect();
    let d1_pad = padded(&d1);
    let fitted: Vec<f64> = (0..n)
        .map(|i| values[i] - s1 * (d1_pad[i + 1] - d1_pad[i]))
        .collect();
    let c3: Vec<f64> = u_pad.iter().map(|v| v * p).collect();
    let pieces = n - 1;
    let mut cubic = Vec::with_capacity(pieces);
    let mut quadratic = Vec::with_capacity(pieces);
    let mut linear = Vec::with_capacity(pieces);
    let mut constant = Vec::with_capacity(pieces);
    for i in 0..pieces {
        cubic.push((c3[i + 1] - c3[i]) / dx[i]);
        quadratic.push(3.0 * c3[i]);
        linear.push((fitted[i + 1] - fitted[i]) / dx[i] - (2.0 * c3[i] + c3[i + 1]) * dx[i]);
        constant.push(fitted[i]);
    }
    Ok(PiecewisePolynomial {
        breaks: times.to_vec(),
        coefficients: vec![cubic, quadratic, linear, constant],
    })
}

/// Solves A x = b for a symmetric pentadiagonal A (`diag`, the first super-diagonal `off1`
/// and the second `off2`, each indexed by its row) by a banded LDLᵀ factorisation, O(n).
/// `None` when a pivot is not positive and finite (A not positive definite in floating point).
fn solve_pentadiagonal(diag: &[f64], off1: &[f64], off2: &[f64], b: &[f64]) -> Option<Vec<f64>> {
    let m = diag.len();
    // L is unit lower triangular with e below the diagonal and f two below; D is d.
    let mut d = vec![0.0; m];
    let mut e = vec![0.0; m];
    let mut f = vec![0.0; m];
    for j in 0..m {
        let mut dj = diag[j];
        let mut ej = off1[j];
        if j >= 1 {
            dj -= e[j - 1] * e[j - 1] * d[j - 1];
            ej -= f[j - 1] * e[j - 1] * d[j - 1];
        }
        if j >= 2 {
            dj -= f[j - 2] * f[j - 2] * d[j - 2];
        }
        if !(dj > 0.0 && dj.is_finite()) {
            return None;
        }
        d[j] = dj;
        e[j] = ej / dj;
        f[j] = off2[j] / dj;
    }
    let mut z = vec![0.0; m];
    for j in 0..m {
        let mut zj = b[j];
        if j >= 1 {
            zj -= e[j - 1] * z[j - 1];
        }
        if j >= 2 {
            zj -= f[j - 2] * z[j - 2];
        }
        z[j] = zj;
    }
    let mut x = vec![0.0; m];
    for j in (0..m).rev() {
        let mut xj = z[j] / d[j];
        if j + 1 < m {
            xj -= e[j] * x[j + 1];
        }
        if j + 2 < m {
            xj -= f[j] * x[j + 2];
        }
        x[j] = xj;
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_banded_solve_solves_a_dense_check() {
        // A 5 × 5 pentadiagonal, positive definite; A·x recomputed densely.
        let diag = [6.0, 7.0, 8.0, 7.0, 6.0];
        let off1 = [1.0, -2.0, 1.5, 0.5, 0.0];
        let off2 = [0.5, 1.0, -0.5, 0.0, 0.0];
        let b = [1.0, 2.0, -3.0, 4.0, 0.5];
        let x = solve_pentadiagonal(&diag, &off1, &off2, &b).unwrap();
        for i in 0..5 {
            let mut ax = diag[i] * x[i];
            if i + 1 < 5 {
                ax += off1[i] * x[i + 1];
            }
            if i >= 1 {
                ax += off1[i - 1] * x[i - 1];
            }
            if i + 2 < 5 {
                ax += off2[i] * x[i + 2];
            }
            if i >= 2 {
                ax += off2[i - 2] * x[i - 2];
            }
            // Ten well-conditioned operations per row: a few ulps.
            assert!((ax - b[i]).abs() < 1e-13, "row {i}: {ax} vs {}", b[i]);
        }
    }

    #[test]
    fn the_interpolating_spline_passes_through_the_samples() {
        let t = [0.0, 0.3, 0.5, 1.1, 1.4, 2.0];
        let y = [0.1, 0.5, -0.2, 0.7, 0.3, 0.0];
        let pp = fit(&t, &y, Some(1.0)).unwrap();
        for (ti, yi) in t.iter().zip(y) {
            assert!((pp.state(*ti).0 - yi).abs() < 1e-12);
        }
    }
}
