//! What a sweep of a lifting range finds: the public results of the exhaustive sweep
//! ([`SweepResult`]) and of the pruned search ([`PrunedResult`]), and the running form of a
//! band's extremes inside one worker, from which both are built.

use crate::critical::grid::GridKey;
use crate::critical::range::ReferenceHeights;
use crate::critical::spec::{Band, SweepSpec};
use crate::posture::Posture;

/// One posture singled out by the sweep, with both of its figures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extreme {
    /// The posture's place in the grid.
    pub key: GridKey,
    /// The posture itself.
    pub posture: Posture,
    /// L5/S1 compression at the sweep's load, N.
    pub compression: f64,
    /// The largest safe load, N: `+∞` when every load is safe, `−∞` when none is.
    pub max_load: f64,
    /// m above the floor.
    pub grip_height: f64,
}

/// The results for one band.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BandResult {
    /// The band of grip height.
    pub band: Band,
    /// Kept postures with their grip in this band.
    pub kept: u64,
    /// Highest compression at the load.
    pub worst: Option<Extreme>,
    /// Largest safe load (the most favourable posture).
    pub best: Option<Extreme>,
    /// Smallest of the largest safe loads: the load safe in every kept posture of the band,
    /// with the posture that limits it.
    pub safe_in_every: Option<Extreme>,
}

/// A posture whose compression at the load reaches the limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CriticalPosture {
    /// The posture's place in the grid.
    pub key: GridKey,
    /// The posture itself.
    pub posture: Posture,
    /// L5/S1 compression at the sweep's load, N.
    pub compression: f64,
    /// Grip height, m above the floor.
    pub grip_height: f64,
}

/// What a sweep found.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepResult {
    /// What was swept.
    pub spec: SweepSpec,
    /// The standing body's reference heights, m above the floor.
    pub heights: ReferenceHeights,
    /// The range's lower grip height, m above the floor.
    pub grip_low: f64,
    /// The range's upper grip height, m above the floor.
    pub grip_high: f64,
    /// The load the sweep was run with, N (0 without one).
    pub load: f64,
    /// The compression limit, N.
    pub limit: f64,
    /// Grid postures considered: every posture of the grid.
    pub considered: u64,
    /// Of those, the ones that reached the innermost loop (the rest were decided by a rule
    /// that holds for their whole subtree).
    pub visited: u64,
    /// Postures that passed every filter and lie in the range.
    pub kept: u64,
    /// Postures in the range that passed every rule but a load rule, by rule.
    pub set_aside: SetAside,
    /// One result per band of grip height, lowest first.
    pub bands: Vec<BandResult>,
    /// The critical postures, highest compression first, at most `critical_cap` of them.
    pub critical: Vec<CriticalPosture>,
    /// How many kept postures are critical.
    pub critical_total: u64,
}

/// How many grid postures each load rule set aside: postures that passed every other rule,
/// with the grip in the range, counted under the first load rule they fail in this order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SetAside {
    /// The compression does not grow with the load (dC/dW ≤ 0 at the load).
    pub load_lowers_compression: u64,
    /// The L5/S1 moment at the load is not extensor.
    pub flexor_moment: u64,
    /// Under `--hold front`, the grip nearer than 25 cm ahead of the ankle.
    pub grip_near_ankle: u64,
}

impl SetAside {
    /// All the postures the load rules set aside.
    pub fn total(&self) -> u64 {
        self.load_lowers_compression + self.flexor_moment + self.grip_near_ankle
    }

    /// Adds another part's counts (a worker's, a shard's).
    pub fn add(&mut self, o: &SetAside) {
        self.load_lowers_compression += o.load_lowers_compression;
        self.flexor_moment += o.flexor_moment;
        self.grip_near_ankle += o.grip_near_ankle;
    }
}

/// The band extremes the pruned search finds. It does not have the counts of kept postures
/// (in the range or per band) nor the critical postures: those need every posture visited
/// (`sweep`, `--exhaustive`).
#[derive(Debug, Clone, PartialEq)]
pub struct PrunedResult {
    /// What was searched.
    pub spec: SweepSpec,
    /// The standing body's reference heights, m above the floor.
    pub heights: ReferenceHeights,
    /// The range's lower grip height, m above the floor.
    pub grip_low: f64,
    /// The range's upper grip height, m above the floor.
    pub grip_high: f64,
    /// The load the search was run with, N (0 without one).
    pub load: f64,
    /// The compression limit, N.
    pub limit: f64,
    /// Every posture of the grid (as the exhaustive sweep's `considered`).
    pub considered: u64,
    /// Postures whose figures were computed; the rest were skipped by a bound or by the
    /// sweep's own rules.
    pub evaluated: u64,
    /// One result per band of grip height, lowest first.
    pub bands: Vec<BandExtremes>,
}

/// One band's extremes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BandExtremes {
    /// The band of grip height.
    pub band: Band,
    /// Highest compression at the load.
    pub worst: Option<Extreme>,
    /// Largest safe load (the most favourable posture).
    pub best: Option<Extreme>,
    /// The load safe in every kept posture of the band, with the posture that limits it.
    pub safe_in_every: Option<Extreme>,
}

impl PrunedResult {
    /// The share of the grid whose figures were not computed.
    pub fn skipped_share(&self) -> f64 {
        if self.considered == 0 {
            0.0
        } else {
            1.0 - self.evaluated as f64 / self.considered as f64
        }
    }
}

/// A posture a worker singled out, before its angles are filled in.
#[derive(Debug, Clone, Copy)]
pub(super) struct Found {
    pub(super) key: GridKey,
    pub(super) grip_height: f64,
    pub(super) compression: f64,
    pub(super) max_load: f64,
}

impl Found {
    pub(super) const NONE: Found = Found {
        key: [0; 6],
        grip_height: 0.0,
        compression: 0.0,
        max_load: 0.0,
    };
}

/// Per-band running extremes inside a worker. NaN marks "none yet" for the safe loads, which
/// may legitimately be ±∞.
#[derive(Debug, Clone, Copy)]
pub(super) struct BandAcc {
    pub(super) kept: u64,
    pub(super) worst: f64,
    pub(super) worst_at: Found,
    pub(super) best: f64,
    pub(super) best_at: Found,
    pub(super) least: f64,
    pub(super) least_at: Found,
}

impl BandAcc {
    pub(super) const EMPTY: BandAcc = BandAcc {
        kept: 0,
        worst: f64::NEG_INFINITY,
        worst_at: Found::NONE,
        best: f64::NAN,
        best_at: Found::NONE,
        least: f64::NAN,
        least_at: Found::NONE,
    };

    /// Combines two workers' extremes; on a tie the smaller key wins, as it does within a
    /// worker (keys arrive in increasing order there), so the result is the same however rayon
    /// splits the work.
    pub(super) fn merge(mut self, o: &BandAcc) -> BandAcc {
        self.kept += o.kept;
        if o.worst > self.worst || (o.worst == self.worst && o.worst_at.key < self.worst_at.key) {
            self.worst = o.worst;
            self.worst_at = o.worst_at;
        }
        let better = |a: f64, ak: &GridKey, b: f64, bk: &GridKey, more: bool| {
            if b.is_nan() {
                false
            } else if a.is_nan() {
                true
            } else if b == a {
                bk < ak
            } else {
                (b > a) == more
            }
        };
        if better(self.best, &self.best_at.key, o.best, &o.best_at.key, true) {
            self.best = o.best;
            self.best_at = o.best_at;
        }
        if better(
            self.least,
            &self.least_at.key,
            o.least,
            &o.least_at.key,
            false,
        ) {
            self.least = o.least;
            self.least_at = o.least_at;
        }
        self
    }
}
