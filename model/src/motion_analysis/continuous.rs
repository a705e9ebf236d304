//! The peak compression and the largest safe load over the whole time interval of a motion
//! (§2.1, the paper's dynamic rule: the load must be safe "at every instant" of the lift), not
//! only at the instants a report prints.
//!
//! The method: the motion is sampled densely ([`DENSE_INTERVALS`] equal intervals, whatever
//! the caller prints), and each local extremum of the samples is refined by golden-section
//! search on the bracket of its two neighbouring samples, until the bracket is narrower than
//! [`LOCATION_TOLERANCE`] of the duration. Five functions of time are searched: the
//! compression at the load (its maximum is the peak, its minimum says whether the disc goes
//! into tension), the vertical force at the ankle (its minimum says whether the motion would
//! lift the body off the floor), and the ends of each instant's exact safe-load interval
//! ([`crate::safe_load`], under the options' `safe_load_by`): the smallest upper end and the
//! largest lower end bound the loads safe over the whole motion.
//!
//! Why this finds the extremum: the motion laws are smooth (the cycloid, the fitted spline),
//! so the compression and the safe-load ends are smooth in t except where the erector
//! spinae's moment changes sign. There the compression has a convex kink (it is the larger of
//! two smooth functions) and the safe load's upper end a concave one (the smaller of two):
//! neither kind can hold the maximum of the compression or the minimum of the upper end, so
//! every extremum sought is a smooth one or an end of the interval. (The shear's interval,
//! where it decides too, meets the compression's in another "smaller of two" for the upper
//! end and "larger of two" for the lower: the same kinds of kink. The compression's minimum
//! may sit on its convex kink; there the golden-section search still converges, to a point
//! of the bracket within its tolerance, since the compression is unimodal near it.) 4096 intervals put many
//! samples in every oscillation of a lift's compression; a local extremum that the samples
//! miss would need two extrema within 1/4096 of the duration.

use crate::body::Body;
use crate::compression::Limiter;
use crate::error::{Field, ModelError};
use crate::evaluation::{check_load, evaluate_into, Evaluation, Options};
use crate::kinematics::Vec2;
use crate::links::Joint;
use crate::motion::Motion;
use crate::safe_load::SafeLoadInterval;

/// The number of equal intervals the motion is sampled at before the refinement.
pub const DENSE_INTERVALS: usize = 4096;
/// The width, as a fraction of the duration, below which a bracket is not refined further:
/// far inside the 1e-6 of the duration the peak must be located to, and wide enough
/// (about 4·10⁶ ulps of a time near 1 s) that the bracket's ends stay distinct.
pub const LOCATION_TOLERANCE: f64 = 1e-9;

/// One function's extremum over the motion: where it is and its value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extremum {
    /// Time, s.
    pub t: f64,
    /// The function's value there.
    pub value: f64,
}

/// How a search over the motion was done, for the reports to say.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchMethod {
    /// Instants of the dense sampling (intervals + 1, the ends included).
    pub dense_instants: usize,
    /// The bracket width the refinement stops at, s.
    pub tolerance: f64,
    /// Brackets refined by golden-section search, over the three functions.
    pub brackets: usize,
    /// Model evaluations in all.
    pub evaluations: usize,
}

impl SearchMethod {
    /// A one-line description for reports.
    pub fn describe(&self) -> String {
        format!(
            "dense sampling at {} instants, then golden-section refinement of each local \
             extremum's bracket to {:.1e} s ({} brackets, {} evaluations)",
            self.dense_instants, self.tolerance, self.brackets, self.evaluations
        )
    }
}

/// The peak and the safe loads over the whole motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContinuousSummary {
    /// The greatest compression at the load, N, and when.
    pub peak: Extremum,
    /// The loads safe at every instant of the motion.
    pub safe_loads: SafeLoadInterval,
    /// The instant that limits the largest safe load (the smallest upper end of the
    /// instants' safe intervals; its `value` may be +∞ when every load is safe throughout).
    pub safe_load_limited_at: Extremum,
    /// Which limit bounds the safe loads at that instant (`Options::safe_load_by`).
    pub safe_load_limited_by: Option<Limiter>,
    /// The least compression at the load, N, and when: below zero the disc is in tension.
    pub least_compression: Extremum,
    /// The least vertical force at the ankle, N, and when: below zero the motion would lift
    /// the body off the floor.
    pub least_ankle_force: Extremum,
    /// How the search was done.
    pub method: SearchMethod,
}

/// The maximum of `f` over `[start, end]`: `samples` are `f` at `times` (equal steps, the ends
/// included); each local maximum of the samples is refined by golden-section search on its
/// bracket. Returns the best point found and the number of brackets refined and evaluations
/// made. A NaN never wins a comparison; the callers' functions return none.
fn maximise(
    times: &[f64],
    samples: &[f64],
    tolerance: f64,
    f: &mut impl FnMut(f64) -> f64,
) -> (Extremum, usize, usize) {
    let n = samples.len();
    let mut best = Extremum {
        t: times[0],
        value: samples[0],
    };
    for (&t, &v) in times.iter().zip(samples) {
        if v > best.value {
            best = Extremum { t, value: v };
        }
    }
    let (mut brackets, mut evaluations) = (0, 0);
    for i in 0..n {
        // A local maximum: a strict rise into sample i (so a plateau is refined once, at its
        // start) and no rise out of it. The ends bracket with their one neighbour.
        let rises_in = i == 0 || samples[i] > samples[i - 1];
        let falls_out = i == n - 1 || samples[i] >= samples[i + 1];
        if !(rises_in && falls_out && samples[i].is_finite()) {
            continue;
        }
        let (a, b) = (times[i.saturating_sub(1)], times[(i + 1).min(n - 1)]);
        let (found, evals) = golden_section_max(a, b, tolerance, f);
        brackets += 1;
        evaluations += evals;
        if found.value > best.value {
            best = found;
        }
    }
    (best, brackets, evaluations)
}

/// Golden-section search for a maximum of `f` on `[a, b]`, stopping when the bracket is
/// narrower than `tolerance`; the best interior point evaluated (the bracket's ends are the
/// caller's samples) and the number of evaluations.
fn golden_section_max(
    mut a: f64,
    mut b: f64,
    tolerance: f64,
    f: &mut impl FnMut(f64) -> f64,
) -> (Extremum, usize) {
    let r = (5f64.sqrt() - 1.0) / 2.0;
    let mut c = b - r * (b - a);
    let mut d = a + r * (b - a);
    let (mut fc, mut fd) = (f(c), f(d));
    let mut evaluations = 2;
    let mut best = if fc >= fd {
        Extremum { t: c, value: fc }
    } else {
        Extremum { t: d, value: fd }
    };
    // Each step keeps r of the bracket; 200 steps are far more than any tolerance above the
    // rounding of t needs, a guard should the bracket stop shrinking.
    while b - a > tolerance && evaluations < 200 {
        if fc >= fd {
            b = d;
            (d, fd) = (c, fc);
            c = b - r * (b - a);
            fc = f(c);
            if fc > best.value {
                best = Extremum { t: c, value: fc };
            }
        } else {
            a = c;
            (c, fc) = (d, fd);
            d = a + r * (b - a);
            fd = f(d);
            if fd > best.value {
                best = Extremum { t: d, value: fd };
            }
        }
        evaluations += 1;
    }
    (best, evaluations)
}

/// The peak compression at `load` and the loads safe over the whole of `motion`, by the
/// search of the module's documentation. Postures are not checked against the ranges of
/// motion here (the printed instants are, where the options ask for it).
pub fn summarise_continuous(
    body: &Body,
    motion: &Motion,
    load: f64,
    options: &Options,
) -> Result<ContinuousSummary, ModelError> {
    let load = check_load(load)?;
    motion.check_trunk_split(options.trunk_split)?;
    let (start, duration) = (motion.start_time(), motion.duration());
    if !(duration.is_finite() && duration > 0.0 && start.is_finite()) {
        return Err(ModelError::new(
            Field::Duration,
            duration,
            "a motion lasting a finite time above 0 s (the peak and the safe load are \
             searched over it)",
        ));
    }
    let l = &body.anthropometry.lengths;
    let mut e = Evaluation::ZERO;
    let ankle = Joint::Ankle.index();
    let mut at = |t: f64| {
        let m = motion.link_motion(t, options.trunk_split, l.pelvis, l.torso);
        evaluate_into(&mut e, body, &m, load, options, Vec2::zeros());
        let safe = e.safe_loads_by(options.safe_load_by);
        (
            e.l5s1.compression,
            safe.interval,
            e.loads.force[ankle].y,
            safe.limited_by,
        )
    };
    // The three functions maximised: the compression, minus the safe interval's upper end,
    // and its lower end (an empty interval is +∞ in both, so that it wins and empties the
    // intersection).
    let upper = |s: SafeLoadInterval| if s.is_empty() { f64::INFINITY } else { -s.hi };
    let lower = |s: SafeLoadInterval| if s.is_empty() { f64::INFINITY } else { s.lo };

    let times: Vec<f64> = (0..=DENSE_INTERVALS)
        .map(|k| start + duration * k as f64 / DENSE_INTERVALS as f64)
        .collect();
    let (mut c, mut u, mut lo) = (Vec::new(), Vec::new(), Vec::new());
    let (mut tension, mut lift_off) = (Vec::new(), Vec::new());
    for &t in &times {
        let (comp, safe, ankle_fy, _) = at(t);
        c.push(comp);
        u.push(upper(safe));
        lo.push(lower(safe));
        tension.push(-comp);
        lift_off.push(-ankle_fy);
    }
    let tolerance = LOCATION_TOLERANCE * duration;
    let (peak, b1, e1) = maximise(&times, &c, tolerance, &mut |t| at(t).0);
    let (least_upper, b2, e2) = maximise(&times, &u, tolerance, &mut |t| upper(at(t).1));
    let (greatest_lower, b3, e3) = maximise(&times, &lo, tolerance, &mut |t| lower(at(t).1));
    let (most_tension, b4, e4) = maximise(&times, &tension, tolerance, &mut |t| -at(t).0);
    let (most_lift, b5, e5) = maximise(&times, &lift_off, tolerance, &mut |t| -at(t).2);
    let safe_loads =
        if least_upper.value == f64::INFINITY || greatest_lower.value > -least_upper.value {
            SafeLoadInterval::NONE
        } else {
            SafeLoadInterval {
                lo: greatest_lower.value.max(0.0),
                hi: -least_upper.value,
            }
        };
    Ok(ContinuousSummary {
        peak,
        safe_loads,
        safe_load_limited_at: Extremum {
            t: least_upper.t,
            value: -least_upper.value,
        },
        safe_load_limited_by: at(least_upper.t).3,
        least_compression: Extremum {
            t: most_tension.t,
            value: -most_tension.value,
        },
        least_ankle_force: Extremum {
            t: most_lift.t,
            value: -most_lift.value,
        },
        method: SearchMethod {
            dense_instants: times.len(),
            tolerance,
            brackets: b1 + b2 + b3 + b4 + b5,
            evaluations: times.len() + e1 + e2 + e3 + e4 + e5 + 1,
        },
    })
}

/// The compression at `load` at each of `times` along `motion`, evaluated as the search
/// evaluates it (the same link states, the same options): what a plot of the motion draws, so
/// that a curve through these values and the search's peak instant reaches the peak the
/// printout states. Postures are not checked against the ranges of motion (as in the search).
pub fn compression_at(
    body: &Body,
    motion: &Motion,
    times: &[f64],
    load: f64,
    options: &Options,
) -> Result<Vec<f64>, ModelError> {
    let load = check_load(load)?;
    motion.check_trunk_split(options.trunk_split)?;
    let l = &body.anthropometry.lengths;
    let mut e = Evaluation::ZERO;
    Ok(times
        .iter()
        .map(|&t| {
            let m = motion.link_motion(t, options.trunk_split, l.pelvis, l.torso);
            evaluate_into(&mut e, body, &m, load, options, Vec2::zeros());
            e.l5s1.compression
        })
        .collect())
}

/// The instants at which the compression at `load` crosses `level` (the limit) over the
/// whole of `motion`, in time order: each sign change of compression − level between two of
/// [`DENSE_INTERVALS`] equal steps, bisected until its bracket is narrower than
/// [`LOCATION_TOLERANCE`] of the duration. A crossing inside one step and back (two within
/// 1/4096 of the duration) is not seen, as in the search for the peak.
pub fn limit_crossings(
    body: &Body,
    motion: &Motion,
    load: f64,
    options: &Options,
    level: f64,
) -> Result<Vec<f64>, ModelError> {
    let (start, duration) = (motion.start_time(), motion.duration());
    let times: Vec<f64> = (0..=DENSE_INTERVALS)
        .map(|k| start + duration * k as f64 / DENSE_INTERVALS as f64)
        .collect();
    let values = compression_at(body, motion, &times, load, options)?;
    let tolerance = LOCATION_TOLERANCE * duration;
    let mut out = Vec::new();
    for k in 1..times.len() {
        let (below_a, below_b) = (values[k - 1] <= level, values[k] <= level);
        if below_a == below_b {
            continue;
        }
        let (mut a, mut b) = (times[k - 1], times[k]);
        // 60 halvings take any step of a finite duration below the tolerance.
        for _ in 0..60 {
            if b - a <= tolerance {
                break;
            }
            let m = 0.5 * (a + b);
            let below = compression_at(body, motion, &[m], load, options)?[0] <= level;
            if below == below_a {
                a = m;
            } else {
                b = m;
            }
        }
        out.push(0.5 * (a + b));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::anthropometry::{Percentile, PresetSet, Sex};
    use crate::motion_analysis::summarise;
    use crate::posture::Posture;
    use crate::segments::SegmentChoices;

    fn male50() -> Body {
        Body::preset(
            Sex::Male,
            Percentile::P50,
            PresetSet::NhanesII,
            SegmentChoices::default(),
        )
        .unwrap()
    }

    /// A small deterministic generator (SplitMix64), so the random motions are the same every
    /// run without a dependency.
    struct SplitMix(u64);
    impl SplitMix {
        fn next(&mut self) -> f64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        }
        fn between(&mut self, lo: f64, hi: f64) -> f64 {
            lo + (hi - lo) * self.next()
        }
    }

    /// A random lift: legs, trunk and arm each from a flexed to a more upright posture,
    /// inside the ranges of motion, in 0.3 to 2.5 s.
    fn random_motion(rng: &mut SplitMix) -> Motion {
        let posture = |rng: &mut SplitMix| {
            let t1 = rng.between(60.0, 100.0);
            let t2 = t1 + rng.between(0.0, 120.0);
            let t8 = rng.between(0.0, 100.0).min(t2 + 20.0);
            let t5 = rng.between(-120.0, 0.0);
            let t6 = t5 + rng.between(0.0, 120.0);
            let t7 = t6 + rng.between(-40.0, 40.0);
            Posture::from_array([t1, t2, t8, t5, t6, t7]).unwrap()
        };
        let (from, to) = (posture(rng), posture(rng));
        Motion::slote_stone(&from, &to, rng.between(0.3, 2.5)).unwrap()
    }

    /// Against the brute force of every 0.1 ms: the continuous search's instants include no
    /// grid point, so (a) its peak must be at least the grid's and its safe load at most the
    /// grid's, up to rounding, and (b) the two agree to 1e-6 relative. (b) follows from the
    /// grid's own error: at a smooth extremum the grid misses the value by at most
    /// ½·|f″|·(50 µs)², with |f″/f| ≲ (2π/T)²·(a few) for a cycloid of T ≥ 0.3 s, about
    /// 1e-6 of f or less; at an end of the motion the grid has the exact instant. The slack
    /// in (a), 1e-12 relative, is the rounding of one evaluation (a few ulps of each term) —
    /// the search evaluates other instants than the grid, never the same value differently.
    #[test]
    fn continuous_search_agrees_with_a_0_1_ms_grid_on_random_motions() {
        let body = male50();
        let options = Options::default();
        let mut rng = SplitMix(0x5a617474616c);
        for case in 0..12 {
            let motion = random_motion(&mut rng);
            let load = rng.between(0.0, 300.0);
            let found = summarise_continuous(&body, &motion, load, &options).unwrap();
            let n = (motion.duration() / 1e-4).round() as usize;
            let grid: Vec<f64> = (0..=n)
                .map(|k| motion.duration() * k as f64 / n as f64)
                .collect();
            let brute = summarise(&body, &motion, &grid, load, &options);
            let peak = found.peak.value;
            assert!(
                peak >= brute.peak_compression * (1.0 - 1e-12),
                "case {case}: peak {peak} below the grid's {}",
                brute.peak_compression
            );
            assert!(
                (peak - brute.peak_compression).abs() <= 1e-6 * brute.peak_compression.abs(),
                "case {case}: peak {peak} against the grid's {}",
                brute.peak_compression
            );
            let (hi, grid_hi) = (found.safe_loads.hi, brute.safe_loads.hi);
            assert_eq!(found.safe_loads.is_empty(), brute.safe_loads.is_empty());
            if grid_hi.is_finite() {
                assert!(
                    hi <= grid_hi * (1.0 + 1e-12),
                    "case {case}: safe load {hi} above the grid's {grid_hi}"
                );
                assert!(
                    (hi - grid_hi).abs() <= 1e-6 * grid_hi,
                    "case {case}: safe load {hi} against the grid's {grid_hi}"
                );
            } else {
                assert_eq!(hi, grid_hi, "case {case}");
            }
            // Located to 1e-6 of the duration: the peak's time is where its value is.
            let at_peak = summarise(&body, &motion, &[found.peak.t], load, &options);
            assert_eq!(at_peak.peak_compression, peak);
        }
    }

    /// The limit crossings are where the compression is the limit: each within the
    /// bisection's bracket (1e-9 of the duration, a compression change of well under 1e-3 N
    /// at a slope of a few kN/s), the compression above the limit on one side of it and
    /// below on the other; and the plot's values are the search's at its peak instant.
    #[test]
    fn the_limit_crossings_are_where_the_compression_meets_the_limit() {
        let body = male50();
        let options = Options::default();
        let from = Posture::from_array([90.0, 90.0, 10.0, -90.0, -90.0, -90.0]).unwrap();
        let to = Posture::from_array([90.0, 90.0, 80.0, -90.0, -90.0, -90.0]).unwrap();
        let motion = Motion::slote_stone(&from, &to, 2.0).unwrap();
        let limit = 5670.0;
        let found = summarise_continuous(&body, &motion, 450.0, &options).unwrap();
        let at = |t: f64| compression_at(&body, &motion, &[t], 450.0, &options).unwrap()[0];
        assert_eq!(at(found.peak.t), found.peak.value);
        let crossings = limit_crossings(&body, &motion, 450.0, &options, limit).unwrap();
        assert_eq!(crossings.len(), 1, "{crossings:?}");
        for &t in &crossings {
            assert!((at(t) - limit).abs() < 1e-3, "{t}: {}", at(t));
            assert!(at(t - 1e-3) > limit && at(t + 1e-3) < limit, "{t}");
        }
        // Within the limit throughout: none.
        assert!(limit_crossings(&body, &motion, 100.0, &options, limit)
            .unwrap()
            .is_empty());
    }

    /// The case that showed the need: the trunk alone from 0° to 80° in 2 s. Five printed
    /// instants miss the peak between them; the search must find a peak above every one of
    /// them and a safe load below every one of theirs.
    #[test]
    fn five_instants_overstate_the_safe_load_the_search_does_not() {
        let body = male50();
        let options = Options::default();
        let from = Posture::from_array([90.0, 90.0, 0.0, -90.0, -90.0, -90.0]).unwrap();
        let to = Posture::from_array([90.0, 90.0, 80.0, -90.0, -90.0, -90.0]).unwrap();
        let motion = Motion::slote_stone(&from, &to, 2.0).unwrap();
        let five: Vec<f64> = (0..5).map(|k| 0.5 * k as f64).collect();
        let sampled = summarise(&body, &motion, &five, 300.0, &options);
        let found = summarise_continuous(&body, &motion, 300.0, &options).unwrap();
        assert!(found.peak.value > sampled.peak_compression + 1.0);
        assert!(found.safe_loads.hi < sampled.safe_loads.hi - 1.0);
    }
}
