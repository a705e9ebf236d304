//! Sine and cosine of four angles at once, for the link directions of the kinematics (§2): the
//! trigonometry is the largest single cost of an evaluation, and every evaluation needs eight.
//!
//! The method is `wide`'s own `f64x4::sin_cos` (Agner Fog's vector class library, Cephes
//! coefficients): the argument reduced by multiples of π/2 in three parts, a degree-13
//! polynomial for each function, the quadrant chosen by the low bits of the multiple. It is
//! written out here for one reason, measured: on AVX2 without AVX-512, `wide` turns the
//! multiple into an integer with a saturating scalar conversion per lane (`f64 as i64`,
//! compare-and-select each), which made `directions` take 23 ns where this takes 13 ns
//! (`cargo bench -p sagittal-model --bench parts -- directions`, 2026-12-12). Here the
//! multiple — a small whole number — is read from the low mantissa bits of `y + 1.5·2^52`,
//! exact for |y| < 2^51. The reduction is accurate far beyond any link angle (|x| < 2^20 rad
//! is used); a lane outside that, or a non-finite one, sends all four to the standard library.

use wide::{f64x4, i64x4};

/// Beyond this |x| the three-part reduction is not trusted; such lanes go to the standard
/// library. Link angles are within a few turns.
const REDUCTION_LIMIT: f64 = 1048576.0; // 2^20

// Cephes' sin and cos coefficients, as in `wide` and the vector class library. They are quoted
// digit for digit as Cephes and `wide` publish them, so that they can be checked against the
// source; they round to the same doubles.
#[allow(clippy::excessive_precision)]
const SIN: [f64; 6] = [
    -1.66666666666666307295E-1,
    8.33333333332211858878E-3,
    -1.98412698295895385996E-4,
    2.75573136213857245213E-6,
    -2.50507477628578072866E-8,
    1.58962301576546568060E-10,
];
#[allow(clippy::excessive_precision)]
const COS: [f64; 6] = [
    4.16666666666665929218E-2,
    -1.38888888888730564116E-3,
    2.48015872888517045348E-5,
    -2.75573141792967388112E-7,
    2.08757008419747316778E-9,
    -1.13585365213876817300E-11,
];
// π/2 in three parts, so that y·(π/2) is subtracted without rounding error.
#[allow(clippy::excessive_precision)]
const DP1: f64 = 7.853981554508209228515625E-1 * 2.0;
#[allow(clippy::excessive_precision)]
const DP2: f64 = 7.94662735614792836714E-9 * 2.0;
#[allow(clippy::excessive_precision)]
const DP3: f64 = 3.06161699786838294307E-17 * 2.0;
// Adding 1.5·2^52 puts a whole number below 2^51 in the low mantissa bits.
const TO_INTEGER: f64 = 6755399441055744.0;

/// Evaluates c0 + c1·x + … + c5·x⁵ (Estrin's scheme: shorter dependency chains than Horner).
#[inline(always)]
fn polynomial_5(x: f64x4, c: [f64; 6]) -> f64x4 {
    let x2 = x * x;
    let x4 = x2 * x2;
    let a = f64x4::splat(c[1]).mul_add(x, f64x4::splat(c[0]));
    let b = f64x4::splat(c[3]).mul_add(x, f64x4::splat(c[2]));
    let d = f64x4::splat(c[5]).mul_add(x, f64x4::splat(c[4]));
    d.mul_add(x4, b.mul_add(x2, a))
}

/// (sin x, cos x) lane by lane, within a few ulps of the standard library (tested): the
/// baseline build. On processors with AVX2 and FMA the hot paths use [`avx2::sin_cos`].
#[inline(always)]
pub fn sin_cos(x: f64x4) -> (f64x4, f64x4) {
    let xa = x.abs();
    if !xa.simd_lt(f64x4::splat(REDUCTION_LIMIT)).all() {
        return standard_library(x);
    }
    let y = (xa * f64x4::splat(std::f64::consts::FRAC_2_PI)).round_ties_even();
    let q: i64x4 = wide::bytemuck::cast(y + f64x4::splat(TO_INTEGER));
    let r = y.mul_neg_add(
        f64x4::splat(DP3),
        y.mul_neg_add(f64x4::splat(DP2), y.mul_neg_add(f64x4::splat(DP1), xa)),
    );
    let r2 = r * r;
    let s = (r * r2).mul_add(polynomial_5(r2, SIN), r);
    let c = (r2 * r2).mul_add(
        polynomial_5(r2, COS),
        r2.mul_neg_add(f64x4::splat(0.5), f64x4::splat(1.0)),
    );

    let one = i64x4::splat(1);
    // An odd quadrant swaps the two functions.
    let swap: f64x4 = wide::bytemuck::cast((q & one).simd_eq(one));
    let sin = swap.select(c, s);
    let cos = swap.select(s, c);
    // sin changes sign with x and in quadrants 2 and 3; cos in quadrants 1 and 2.
    let sin_sign: f64x4 = wide::bytemuck::cast((q << 62) ^ wide::bytemuck::cast::<_, i64x4>(x));
    let cos_sign: f64x4 = wide::bytemuck::cast(((q + one) & i64x4::splat(2)) << 62);
    let sign_bit = f64x4::splat(-0.0);
    (sin ^ (sin_sign & sign_bit), cos ^ cos_sign)
}

/// (sin x, cos x) of one angle by [`sin_cos`]. Call-free, which is why it exists: the
/// pelvic-rhythm trunk split needs a sine and an arcsine inside the evaluation, and a library
/// call there, even on a branch the default split never takes, makes the compiler spill the
/// evaluation's registers around it.
#[inline(always)]
pub fn sin_cos_one(x: f64) -> (f64, f64) {
    let (s, c) = sin_cos(f64x4::splat(x));
    (s.to_array()[0], c.to_array()[0])
}

/// asin x by `wide`'s vectorised Cephes arcsine (call-free, for the reason given at
/// [`sin_cos_one`]); NaN outside [−1, 1] as the standard library's.
#[inline(always)]
pub fn asin_one(x: f64) -> f64 {
    if !(-1.0..=1.0).contains(&x) {
        return f64::NAN;
    }
    f64x4::splat(x).asin().to_array()[0]
}

/// The same kernels on 256-bit registers with fused multiply-adds, for processors with AVX2
/// and FMA ([`crate::kernels`]). Operation for operation what [`sin_cos`] is when `wide` is
/// compiled for those features (its `mul_add` is then one fused `vfmadd`, its `round` one
/// `vroundpd`), so on such a processor the results are those of the build that targeted it
/// (x86-64-v3) bit for bit.
///
/// `wide` picks its implementation when it is compiled, not where it is called, so calling
/// [`sin_cos`] from a function with AVX2 enabled would still run two SSE2 halves without
/// fused arithmetic: hence the intrinsics. Every function here is `unsafe` only because the
/// processor must have AVX2 and FMA; callers hold a [`crate::kernels::Kernels`] that says so.
#[cfg(target_arch = "x86_64")]
pub mod avx2 {
    use std::arch::x86_64::*;

    use super::REDUCTION_LIMIT;

    /// c0 + c1·x + … + c5·x⁵ by Estrin's scheme, as [`super::polynomial_5`].
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn polynomial_5(x: __m256d, c: [f64; 6]) -> __m256d {
        let k = |i: usize| _mm256_set1_pd(c[i]);
        let x2 = _mm256_mul_pd(x, x);
        let x4 = _mm256_mul_pd(x2, x2);
        let a = _mm256_fmadd_pd(k(1), x, k(0));
        let b = _mm256_fmadd_pd(k(3), x, k(2));
        let d = _mm256_fmadd_pd(k(5), x, k(4));
        _mm256_fmadd_pd(d, x4, _mm256_fmadd_pd(b, x2, a))
    }

    /// (sin x, cos x) lane by lane: [`super::sin_cos`] on one 256-bit register.
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub unsafe fn sin_cos(x: __m256d) -> (__m256d, __m256d) {
        use super::{COS, DP1, DP2, DP3, SIN, TO_INTEGER};
        let sign_bit = _mm256_set1_pd(-0.0);
        let xa = _mm256_andnot_pd(sign_bit, x);
        let inside = _mm256_cmp_pd::<_CMP_LT_OQ>(xa, _mm256_set1_pd(REDUCTION_LIMIT));
        if _mm256_movemask_pd(inside) != 0b1111 {
            let mut lanes = [0.0; 4];
            // SAFETY: `lanes` is four f64, the unaligned store's extent.
            unsafe { _mm256_storeu_pd(lanes.as_mut_ptr(), x) };
            let (s, c) = super::standard_library(wide::f64x4::new(lanes));
            let (s, c) = (s.to_array(), c.to_array());
            // SAFETY: as above, for the loads.
            return unsafe { (_mm256_loadu_pd(s.as_ptr()), _mm256_loadu_pd(c.as_ptr())) };
        }
        let y = _mm256_round_pd::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>(
            _mm256_mul_pd(xa, _mm256_set1_pd(std::f64::consts::FRAC_2_PI)),
        );
        let q = _mm256_castpd_si256(_mm256_add_pd(y, _mm256_set1_pd(TO_INTEGER)));
        let r = _mm256_fnmadd_pd(
            y,
            _mm256_set1_pd(DP3),
            _mm256_fnmadd_pd(
                y,
                _mm256_set1_pd(DP2),
                _mm256_fnmadd_pd(y, _mm256_set1_pd(DP1), xa),
            ),
        );
        let r2 = _mm256_mul_pd(r, r);
        let s = _mm256_fmadd_pd(_mm256_mul_pd(r, r2), polynomial_5(r2, SIN), r);
        let c = _mm256_fmadd_pd(
            _mm256_mul_pd(r2, r2),
            polynomial_5(r2, COS),
            _mm256_fnmadd_pd(r2, _mm256_set1_pd(0.5), _mm256_set1_pd(1.0)),
        );

        let one = _mm256_set1_epi64x(1);
        let swap = _mm256_castsi256_pd(_mm256_cmpeq_epi64(_mm256_and_si256(q, one), one));
        let sin = _mm256_blendv_pd(s, c, swap);
        let cos = _mm256_blendv_pd(c, s, swap);
        let sin_sign = _mm256_xor_si256(_mm256_slli_epi64::<62>(q), _mm256_castpd_si256(x));
        let cos_sign = _mm256_slli_epi64::<62>(_mm256_and_si256(
            _mm256_add_epi64(q, one),
            _mm256_set1_epi64x(2),
        ));
        (
            _mm256_xor_pd(sin, _mm256_and_pd(_mm256_castsi256_pd(sin_sign), sign_bit)),
            _mm256_xor_pd(cos, _mm256_castsi256_pd(cos_sign)),
        )
    }

    /// (sin x, cos x) of one angle by [`sin_cos`], call-free as [`super::sin_cos_one`].
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub unsafe fn sin_cos_one(x: f64) -> (f64, f64) {
        // SAFETY: the caller's processor has AVX2 and FMA.
        let (s, c) = unsafe { sin_cos(_mm256_set1_pd(x)) };
        (_mm256_cvtsd_f64(s), _mm256_cvtsd_f64(c))
    }

    /// The eight link directions' (sin, cos) as two pairs of registers from the angles in
    /// chain order, for [`crate::kinematics`].
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub unsafe fn sin_cos_8(angles: &[f64; 8]) -> ([f64; 8], [f64; 8]) {
        // SAFETY: `angles` holds eight f64, two unaligned loads' extent; the processor has
        // AVX2 and FMA (the caller's contract).
        unsafe {
            let (s_lo, c_lo) = sin_cos(_mm256_loadu_pd(angles.as_ptr()));
            let (s_hi, c_hi) = sin_cos(_mm256_loadu_pd(angles.as_ptr().add(4)));
            let (mut sin, mut cos) = ([0.0; 8], [0.0; 8]);
            _mm256_storeu_pd(sin.as_mut_ptr(), s_lo);
            _mm256_storeu_pd(sin.as_mut_ptr().add(4), s_hi);
            _mm256_storeu_pd(cos.as_mut_ptr(), c_lo);
            _mm256_storeu_pd(cos.as_mut_ptr().add(4), c_hi);
            (sin, cos)
        }
    }
}

/// The standard library's sine and cosine, lane by lane: the fallback for lanes the vector
/// reduction does not cover (and NaN or infinity, which give NaN either way).
#[cold]
fn standard_library(x: f64x4) -> (f64x4, f64x4) {
    let pairs = x.to_array().map(f64::sin_cos);
    (
        f64x4::new(pairs.map(|p| p.0)),
        f64x4::new(pairs.map(|p| p.1)),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn worst_error(angles: impl Iterator<Item = f64>) -> f64 {
        let mut worst: f64 = 0.0;
        let angles: Vec<f64> = angles.collect();
        for chunk in angles.chunks_exact(4) {
            let (s, c) = sin_cos(f64x4::new([chunk[0], chunk[1], chunk[2], chunk[3]]));
            for (k, &a) in chunk.iter().enumerate() {
                let (ls, lc) = a.sin_cos();
                worst = worst
                    .max((s.to_array()[k] - ls).abs())
                    .max((c.to_array()[k] - lc).abs());
            }
        }
        worst
    }

    /// Every quadrant and both signs, over ±4 turns: a few ulps of libm, far finer than any
    /// tolerance the model is checked at (1e-9). A wrong quadrant or sign rule is off by
    /// order 1, and a wrong coefficient by far more than 4 ulps.
    #[test]
    fn matches_the_standard_library_over_four_turns() {
        let step = 8.0 * std::f64::consts::TAU / 40_000.0;
        let angles = (0..40_000).map(|k| -4.0 * std::f64::consts::TAU + k as f64 * step);
        let worst = worst_error(angles);
        assert!(worst < 4.0 * f64::EPSILON, "worst {worst:e}");
    }

    /// Exact quadrant boundaries, where the multiple of π/2 changes.
    #[test]
    fn matches_at_multiples_of_a_quarter_turn() {
        let angles = (-16..16).map(|k| k as f64 * std::f64::consts::FRAC_PI_2);
        assert!(worst_error(angles) < 4.0 * f64::EPSILON);
    }

    /// The one-angle forms agree with the standard library too: the sine and cosine over four
    /// turns, the arcsine over its whole domain (both ends included), NaN outside it.
    #[test]
    fn one_angle_forms_match_the_standard_library() {
        let mut worst: f64 = 0.0;
        for k in 0..=20_000 {
            let turn = std::f64::consts::TAU;
            let x = -4.0 * turn + k as f64 * 8.0 * turn / 20_000.0;
            let (s, c) = sin_cos_one(x);
            worst = worst.max((s - x.sin()).abs()).max((c - x.cos()).abs());
            let u = -1.0 + k as f64 * 2.0 / 20_000.0;
            worst = worst.max((asin_one(u) - u.asin()).abs());
        }
        assert!(worst < 4.0 * f64::EPSILON, "worst {worst:e}");
        assert!(asin_one(1.0 + 1e-12).is_nan() && asin_one(f64::NAN).is_nan());
    }

    /// Lanes beyond the reduction's range and non-finite lanes take the standard library's
    /// values, NaN for NaN and infinity: never a silent wrong number.
    #[test]
    fn large_and_non_finite_lanes_fall_back() {
        let (s, c) = sin_cos(f64x4::new([1.0e7, 0.5, f64::NAN, f64::INFINITY]));
        let (s, c) = (s.to_array(), c.to_array());
        assert_eq!(s[0], 1.0e7f64.sin());
        assert_eq!(c[0], 1.0e7f64.cos());
        assert_eq!(s[1], 0.5f64.sin());
        assert!(s[2].is_nan() && c[2].is_nan() && s[3].is_nan() && c[3].is_nan());
    }

    /// The AVX2 build of the kernels against the standard library, as the baseline build is
    /// above: every quadrant, both signs, the quadrant boundaries, the one-angle form and the
    /// fallback lanes. Skipped (said on stderr) where the processor lacks AVX2 or FMA.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn the_avx2_build_matches_the_standard_library() {
        use std::arch::x86_64::*;
        if !crate::kernels::Kernels::detected().is_avx2_fma() {
            eprintln!("skipped: this processor has no AVX2 and FMA");
            return;
        }
        let turn = std::f64::consts::TAU;
        let mut angles: Vec<f64> = (0..40_000)
            .map(|k| -4.0 * turn + k as f64 * 8.0 * turn / 40_000.0)
            .collect();
        angles.extend((-16..16).map(|k| k as f64 * std::f64::consts::FRAC_PI_2));
        let mut worst: f64 = 0.0;
        for chunk in angles.chunks_exact(4) {
            let (mut s, mut c) = ([0.0; 4], [0.0; 4]);
            // SAFETY: AVX2 and FMA were detected; the arrays are four f64 each.
            unsafe {
                let (vs, vc) = avx2::sin_cos(_mm256_loadu_pd(chunk.as_ptr()));
                _mm256_storeu_pd(s.as_mut_ptr(), vs);
                _mm256_storeu_pd(c.as_mut_ptr(), vc);
            }
            for (k, &a) in chunk.iter().enumerate() {
                worst = worst
                    .max((s[k] - a.sin()).abs())
                    .max((c[k] - a.cos()).abs());
            }
            // SAFETY: as above.
            let (s1, c1) = unsafe { avx2::sin_cos_one(chunk[0]) };
            assert_eq!((s1, c1), (s[0], c[0]), "one angle as four");
        }
        assert!(worst < 4.0 * f64::EPSILON, "worst {worst:e}");
        let lanes = [1.0e7, 0.5, f64::NAN, f64::INFINITY];
        let (mut s, mut c) = ([0.0; 4], [0.0; 4]);
        // SAFETY: as above.
        unsafe {
            let (vs, vc) = avx2::sin_cos(_mm256_loadu_pd(lanes.as_ptr()));
            _mm256_storeu_pd(s.as_mut_ptr(), vs);
            _mm256_storeu_pd(c.as_mut_ptr(), vc);
        }
        assert_eq!((s[0], c[0]), (1.0e7f64.sin(), 1.0e7f64.cos()));
        assert_eq!(s[1], 0.5f64.sin());
        assert!(s[2].is_nan() && c[2].is_nan() && s[3].is_nan() && c[3].is_nan());
    }
}
