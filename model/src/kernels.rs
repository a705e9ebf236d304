//! Which build of the model's vector kernels runs: chosen at run time, so that one binary runs
//! on any x86-64 and still uses AVX2 and FMA where the processor has them.
//!
//! The kernels are the sines and cosines of the link directions ([`crate::trig`]) and the
//! link states of a motion on one clock (`motion::shared_clock`), the two places where the
//! arithmetic of an evaluation is done four lanes at a time. The evaluation entry points
//! ([`crate::evaluation::evaluate_static_into`], [`crate::evaluation::evaluate_into`]) and
//! [`crate::Motion::link_motion`] are each compiled twice from one source: once for the
//! x86-64 baseline (SSE2, what every x86-64 has) and once inside a function with AVX2 and FMA
//! enabled, whose sine and cosine are written with 256-bit intrinsics. [`Kernels::detected`]
//! picks one; the `_with` forms of those entry points take the choice as an argument, so that
//! a test can run both on the same input.
//!
//! The two builds compute the same equations; they differ only where a fused multiply-add
//! rounds once instead of twice, a few ulps in the sines and cosines (both are held to libm in
//! `trig`'s tests, and to each other in `model/tests/kernels.rs`; `tests/baseline_cpu.rs` runs
//! the binary on an emulated processor without AVX).

use std::sync::atomic::{AtomicU8, Ordering};

/// [`Kernels::detected`]'s cache: not yet asked, or the answer.
static DETECTED: AtomicU8 = AtomicU8::new(UNKNOWN);
const UNKNOWN: u8 = 0;
const BASELINE: u8 = 1;
const FAST: u8 = 2;

/// Asks the processor (CPUID, through the standard library) and caches the answer. Racing
/// first calls all store the same answer.
#[cold]
fn detect() -> Kernels {
    #[cfg(target_arch = "x86_64")]
    let fast =
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma");
    #[cfg(not(target_arch = "x86_64"))]
    let fast = false;
    DETECTED.store(if fast { FAST } else { BASELINE }, Ordering::Relaxed);
    Kernels { avx2_fma: fast }
}

/// A build of the vector kernels that this processor can run. The fast one can only be
/// obtained from [`Kernels::detected`], so holding one is the proof that its instructions
/// exist here: that is what makes the `unsafe` calls into it sound.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Kernels {
    avx2_fma: bool,
}

impl Kernels {
    /// The x86-64 baseline (SSE2) build: runs everywhere.
    pub const BASELINE: Kernels = Kernels { avx2_fma: false };

    /// The fastest build this processor runs: AVX2 and FMA where both are present, the
    /// baseline otherwise (and on every other architecture). The answer is cached in one
    /// byte, so after the first call this is a load and a compare: it runs at every
    /// evaluation.
    #[inline]
    pub fn detected() -> Kernels {
        match DETECTED.load(Ordering::Relaxed) {
            FAST => Kernels { avx2_fma: true },
            BASELINE => Kernels::BASELINE,
            _ => detect(),
        }
    }

    /// Whether this is the AVX2 and FMA build.
    #[inline]
    pub fn is_avx2_fma(self) -> bool {
        self.avx2_fma
    }

    /// The name the reports use: `avx2-fma` or `baseline`.
    pub fn name(self) -> &'static str {
        if self.avx2_fma {
            "avx2-fma"
        } else {
            "baseline"
        }
    }
}
