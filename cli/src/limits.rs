//! The largest sizes a user may ask for, each checked before anything is allocated or run,
//! with the estimate of what was asked in the message: memory and time stay bounded on every
//! input (docs/limits.md). Each limit is argued from what one unit costs.

use crate::error::InputError;

/// Instants of a motion (`--samples`, or the instants a `--step` implies). One instant's
/// analysis is about 1.2 kB (12 GB were measured for 10^7), so 10^5 is about 120 MB — a 2 s
/// lift at 50 kHz, far finer than any motion capture.
pub const MAX_INSTANTS: f64 = 1e5;

/// Random static cases of `validate --cases` (a tenth as many motions; five times both with
/// `--thorough`). 20,000 took 0.6 s for the static probe section; 10^5 bounds the run to
/// minutes and its case list to tens of MB.
pub const MAX_CASES: f64 = 1e5;

/// Grid postures of a `critical` sweep: about 2.7 × 10^8 are considered per second
/// (BENCHMARKS.md), so 10^11 is about six minutes on two cores; the 5° default grid of the
/// largest range is 1.2 × 10^9.
pub const MAX_CRITICAL_POSTURES: f64 = 1e11;

/// Grid postures of the bound-pruned search (`critical` without `--exhaustive`): it skips all
/// but about 1e-4 of a fine grid and its memory grows with one angle's values, so the 1° grid
/// of the largest range (about 4.7 × 10^12, 21–38 s here, BENCHMARKS.md) is well inside; a
/// grid past 10^14 (a step under about 0.5°) is refused.
pub const MAX_PRUNED_POSTURES: f64 = 1e14;

/// Critical postures `critical --critical-cap` lists: each is about 230 bytes of JSON and is
/// held up to twice over per worker while the search trims its list, so 10^5 is about 25 MB of
/// output and less in memory; an uncapped list of an exhaustive 5° sweep with a load was
/// 2.3 GB of JSON and 3.5 GB resident. The default is 100.
pub const MAX_CRITICAL_LISTED: f64 = 1e5;

/// Solver iterations per probe step (`simulate --iterations`): the probe's own ceiling, the
/// count past which its convergence doubling gives up (`sagittal_sim::MAX_ITERATIONS`,
/// 64,000), so that the CLI and the probe refuse the same counts; the work grows linearly
/// with it.
pub const MAX_ITERATIONS: f64 = sagittal_sim::MAX_ITERATIONS as f64;

/// rapier steps a probe run takes (`simulate --dt` on a motion, replay and constraint
/// probes): 10^6 steps of the constraint probe at its default 1,000 iterations are about an
/// hour; the inverse probe takes no steps of `--dt`.
pub const MAX_PROBE_STEPS: f64 = 1e6;

/// Bytes of a motion file: 16 MiB holds 10^5 rows of seven numbers at 20 digits each.
pub const MAX_MOTION_BYTES: u64 = 16 << 20;

/// Rows of a motion file: the spline fit is linear in the rows, the Slote–Stone fit reads two;
/// 10^5 rows is 100 s of capture at 1 kHz.
pub const MAX_MOTION_ROWS: usize = 100_000;

/// Bytes of the JSON `diff` reads, both sides together (each a file, or a directory's files),
/// and of the golden files `golden` reads: the golden set is 250 kB and a validate report a
/// few MB. Read into channels, a document takes at most
/// `sagittal_validation::regression::channels::BYTES_PER_INPUT_BYTE` (14) bytes of memory per
/// byte of its text and one more for the text, so 32 MiB is at most 480 MiB (docs/limits.md).
pub const MAX_DIFF_BYTES: u64 = 32 << 20;

/// Shards of one run (`--shard K/N`, and the N a part records): a million parts of a run is
/// far past any cluster, and a merge checks each shard's place in a list of N.
pub const MAX_SHARDS: u32 = 1_000_000;

/// Bytes of one part `merge` reads, and of all its parts together: a part of `critical`
/// holds at most 10^5 listed postures (23 MB) and a part of `validate` its cases (about
/// 0.4 kB each, so 10^5 cases at --thorough are some 200 MB in all); parsed into the typed
/// part, a part takes a few times its bytes (docs/limits.md).
pub const MAX_PART_BYTES: u64 = 256 << 20;

/// The largest magnitude of an input angle, degrees, even with `--allow-any-posture`: two
/// turns either way hold every direction, and the vectorised sine loses its accuracy (and
/// then its finiteness) far beyond.
pub const MAX_ANGLE_DEG: f64 = 720.0;

/// The largest load and compression limit, N: 10^6 N (a hundred tonnes-force) is far above
/// any lift, and keeps every moment and compression of the model many orders of magnitude
/// inside f64's range.
pub const MAX_FORCE_N: f64 = 1e6;

/// The range of a movement time, s (`--duration`, the time `--mean-velocity` implies, or a
/// motion file's first to last sample): accelerations grow as 1/T², so below a millisecond
/// the joint loads of a lift are meaningless, and beyond 10^4 s a lift is static.
pub const DURATION_RANGE_S: (f64, f64) = (1e-3, 1e4);

/// The shortest spacing of a motion file's samples, s: a 1 MHz capture; closer samples make
/// the finite differences of the fit overflow.
pub const MIN_SAMPLE_SPACING_S: f64 = 1e-6;

/// A number as a message shows it: as Rust prints it when that is short, else in scientific
/// notation (1e308 is not echoed as 309 digits).
pub fn shown(v: f64) -> String {
    let plain = v.to_string();
    if plain.len() <= 12 {
        plain
    } else {
        format!("{v:e}")
    }
}

/// Refuses `estimate` units of `what` above `limit`, naming `option` and its `value`. A
/// non-finite estimate (an overflowing product) is above every limit.
pub fn check(
    option: &str,
    value: impl std::fmt::Display,
    what: &str,
    estimate: f64,
    limit: f64,
) -> Result<(), InputError> {
    if estimate <= limit {
        return Ok(());
    }
    Err(InputError::new(
        option,
        value,
        sagittal_validation::number::at_most(what, estimate, limit),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_message_gives_the_estimate_and_the_limit() {
        let e = check("--samples", "4294967296", "instants", 4294967296.0, 1e5).unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid --samples: got 4294967296, expected at most 1e5 instants (this would be \
             4.29e9)"
        );
        assert!(check("--samples", 5, "instants", 1e5, 1e5).is_ok());
        let e = check(
            "--critical-cap",
            100001,
            "critical postures listed",
            100001.0,
            1e5,
        );
        assert!(e
            .unwrap_err()
            .to_string()
            .ends_with("(this would be 100001)"));
        assert!(check("--step", 0, "instants", f64::INFINITY, 1e5).is_err());
        assert!(check("--step", 0, "instants", f64::NAN, 1e5).is_err());
    }
}
