//! What a run of the suite will take, said before it starts: each section's cases weighted by
//! what a case costs there (a motion by its duration, a static posture alike), times a rate
//! measured on the project's two-core machine. The application announces runs expected past
//! 10 s; the rates are good to the factor of two a user plans by, not to a benchmark's
//! precision (the machine's load moves them more than that).

use super::strategies::Shape;
use super::suite::{plans, SuiteConfig};

/// Seconds per unit of weight in each section (a static case weighs 1, a motion its
/// duration in seconds) on the idle two-core machine: each section's time in `timing.json` of
/// `sagittal validate` (defaults) divided by its weight there, measured 2026-12-22 on the
/// loaded machine and scaled by the default run's idle wall time over its loaded one (26.8 s,
/// BENCHMARKS.md "How long a newcomer waits", over 77.0 s). `--cases 2`, measured beside it,
/// gave the same constraint-motion rate within 2% (14.4 and 14.2 loaded seconds per second).
const RATES: [(&str, f64); 5] = [
    ("inverse-static", 5e-5),
    ("inverse-motion", 1.5e-3),
    ("constraint-static", 0.054),
    ("constraint-motion", 4.96),
    ("replay-motion", 0.034),
];

/// The constraint probe's runs share a rapier world per dt; from this many chains in one,
/// rapier solves their joints four at a time in SIMD lanes (sim/src/constraint.rs), and a
/// chain-step costs about half: `validate --thorough`'s 30 motions took 46.2 s idle
/// (BENCHMARKS.md, 2026-12-21) for a weight of 20.1 s, 2.30 s per second, and its 305
/// postures 6.6 s, 0.0216 s each.
const SHARED_WORLD_FROM: usize = 24;
const BATCHED_RATES: [(&str, f64); 2] =
    [("constraint-static", 0.0216), ("constraint-motion", 2.30)];

/// Seconds per case of the inverse and replay sections that `--faults` runs again: its
/// `faults` entry was 20.4 s beside constraint-motion's 147.0 s loaded (2026-12-22), so about
/// 3.6 s of the idle default run's 238 such cases.
const FAULTS_PER_CASE: f64 = 0.015;

/// One section of the suite as planned.
#[derive(Debug, Clone, PartialEq)]
pub struct SectionEstimate {
    /// The section's name (`inverse-static`, …).
    pub name: &'static str,
    /// Its cases.
    pub cases: usize,
    /// A static case 1, a motion its duration in seconds, summed.
    pub weight: f64,
    /// Seconds expected on the two-core machine.
    pub seconds: f64,
}

/// A whole run as planned.
#[derive(Debug, Clone, PartialEq)]
pub struct Estimate {
    /// The five sections, in the order they run.
    pub sections: Vec<SectionEstimate>,
    /// Seconds of the seeded faults' re-runs (`--faults`), where asked.
    pub faults_seconds: Option<f64>,
}

impl Estimate {
    /// Cases in every section together.
    pub fn cases(&self) -> usize {
        self.sections.iter().map(|s| s.cases).sum()
    }

    /// Seconds expected for the whole run (one shard of `shards` takes about its share).
    pub fn seconds(&self) -> f64 {
        self.sections.iter().map(|s| s.seconds).sum::<f64>() + self.faults_seconds.unwrap_or(0.0)
    }
}

/// The run `config` asks for, as planned, with its expected seconds.
pub fn estimate(config: &SuiteConfig) -> Estimate {
    let plans = plans(config);
    let sections: Vec<SectionEstimate> = plans
        .iter()
        .map(|plan| {
            let weight: f64 = plan
                .cases
                .iter()
                .map(|c| match c.spec.shape {
                    Shape::Static(_) => 1.0,
                    Shape::Motion { duration, .. } => duration,
                })
                .sum();
            let rates: &[(&str, f64)] = if plan.cases.len() >= SHARED_WORLD_FROM {
                &BATCHED_RATES
            } else {
                &[]
            };
            let rate = rates
                .iter()
                .chain(&RATES)
                .find(|(name, _)| *name == plan.name)
                .map_or(0.0, |r| r.1);
            SectionEstimate {
                name: plan.name,
                cases: plan.cases.len(),
                weight,
                seconds: weight * rate,
            }
        })
        .collect();
    let rerun: usize = sections
        .iter()
        .filter(|s| s.name.starts_with("inverse") || s.name == "replay-motion")
        .map(|s| s.cases)
        .sum();
    Estimate {
        faults_seconds: config.faults.then_some(rerun as f64 * FAULTS_PER_CASE),
        sections,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config(cases: usize, thorough: bool, faults: bool) -> SuiteConfig {
        SuiteConfig {
            cases,
            seed: crate::crosscheck::suite::DEFAULT_SEED,
            thorough,
            faults,
            model: Default::default(),
        }
    }

    fn within_two(estimate: f64, measured: f64) -> bool {
        (0.5..=2.0).contains(&(estimate / measured))
    }

    /// The estimate against wall times measured on the idle two-core machine (BENCHMARKS.md):
    /// the default run, 26.8 s; `--thorough`, 54.8 s (its 30 motions and 305 postures in
    /// shared worlds); and the ratio of `--cases 2` to the default measured side by side on
    /// the loaded machine, 13.8 s / 77.0 s. Data, not timings: the test runs nothing.
    #[test]
    fn the_estimate_is_within_a_factor_of_two_of_the_measured_runs() {
        let default = estimate(&config(200, false, false)).seconds();
        let thorough = estimate(&config(200, true, false)).seconds();
        let two = estimate(&config(2, false, false)).seconds();
        assert!(within_two(default, 26.8), "default {default} s");
        assert!(within_two(thorough, 54.8), "thorough {thorough} s");
        assert!(within_two(two / default, 13.8 / 77.0), "{two} / {default}");
        // A run that may pass 10 s is one the application announces.
        assert!(default > 10.0 && two < default);
    }

    /// What the estimate stands on: a section's weight is its motions' durations (case study
    /// 1 at 40 deg/s is a 2 s lift) and its postures' count; `--faults` adds its re-runs;
    /// shared worlds halve a chain-step.
    #[test]
    fn the_estimate_counts_what_the_sections_run() {
        let e = estimate(&config(200, false, false));
        let names: Vec<&str> = e.sections.iter().map(|s| s.name).collect();
        assert_eq!(
            names,
            [
                "inverse-static",
                "inverse-motion",
                "constraint-static",
                "constraint-motion",
                "replay-motion"
            ]
        );
        let static_section = &e.sections[0];
        assert_eq!(static_section.weight, static_section.cases as f64);
        let motions = &e.sections[3];
        assert_eq!(motions.cases, 8);
        assert!(motions.weight > 8.0 * 0.5 && motions.weight < 8.0 * 0.75);
        assert_eq!(e.faults_seconds, None);
        let f = estimate(&config(200, false, true));
        assert!(f.seconds() > e.seconds());
        let thorough = estimate(&config(200, true, false));
        let m = &thorough.sections[3];
        assert!((m.seconds / m.weight - 2.30).abs() < 1e-12);
        assert!((motions.seconds / motions.weight - 4.96).abs() < 1e-12);
    }
}
