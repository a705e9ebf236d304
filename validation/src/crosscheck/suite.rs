//! `sagittal validate`: the cross-validation suite — the model against the rapier2d probes on
//! the paper's cases and a seeded random sample — and its report: `report.json` (every
//! figure and the run's metadata; byte-identical for the same arguments), `report.md`,
//! `index.html`, and `timing.json` (wall times, the one thing that differs between runs).
//!
//! Sections, each with its probe, settings and tolerance (argued in [`tolerances`]):
//! - `inverse-static`: Table 3's postures and random static cases, inverse probe;
//! - `inverse-motion`: case study 1's stoop and random motions, inverse probe;
//! - `constraint-static`: Table 3's male postures and a few random ones, constraint probe;
//! - `constraint-motion`: 8 short random motions (with `--thorough` 29 and the stoop),
//!   constraint probe at dt = 4, 2 and 1 ms: the 1 ms figures against a tolerance derived
//!   from the measured first-order term, and the convergence figures of the sweep;
//! - `replay-motion`: case study 1 at 25 and 40 deg/s and random motions of 0.5–4 s, the
//!   stabilised replay driven by the *model's* joint moments at dt = 1, 0.5 and 0.25 ms: the
//!   feedback torque the engine needed to follow the motion against a first-order bound
//!   derived from the sweep (a model error in the moments is feedback that does not shrink
//!   with dt), and the tracking error's order.
//!
//! With `--faults`, every seeded fault of the model and the `literal` formulation are run
//! against the inverse sections' engine numbers: each must exceed the inverse tolerance; and
//! through the replay-motion section, where each fault that changes a joint moment must fail
//! it (one that changes none, in the compression rule, cannot show in a replay).
//!
//! Cases run in parallel (rayon) and are reduced in case order, so the figures do not depend
//! on scheduling. A constraint section's probe runs go first, all together: those that step
//! alike share rapier worlds (`compare::constraint_outcomes`), which gives each run's loads
//! bit for bit as alone, in about half the time once a world holds 24 chains. The report is written to a temporary directory beside `--out` and renamed
//! into place, so an interrupted run leaves the earlier report intact.

use std::time::Instant;

use anyhow::Result;

use rayon::prelude::*;

use crate::InvalidInput;
use sagittal_model::anthropometry::{fractions, preset, Percentile, PresetSet};
use sagittal_model::critical::Shard;
use sagittal_model::{
    CompressionLimit, Fault, Formulation, Options, Posture, SegmentChoices, Sex, TrunkSplit,
};
use sagittal_sim::{Health, ProbeKind, ProbeSettings};
use serde::{Deserialize, Serialize};

use crate::crosscheck::compare::{
    constraint_outcomes, dt_sweep, model_values, probe_values, sweep_runs, EngineRun, ProbeOutcome,
};
use crate::crosscheck::metrics::{
    channel_stats, convergence, CaseSeries, Channel, ChannelStats, Convergence,
};
use crate::crosscheck::strategies::{
    motion_cases_every, sample, smooth_short_motions, static_cases, BodySpec, CaseJson, CaseSpec,
    Shape,
};
use crate::paper::{self, Table3Report, TABLE3};

/// The report's schema; bumped when a field changes meaning.
pub const SCHEMA: &str = "sagittal/validate/2";

/// The tolerances and why.
pub mod tolerances {
    /// Inverse probe, relative: its only error is rapier's dt·C Coriolis term, O(dt·|ω|) at
    /// dt = 1e-9 s, about 1e-9 per rad/s of |ω| (measured ≤ 1.5e-7 over 2002 random motions and
    /// ≤ 1.9e-12 over 20010 static postures, `validate --cases 20000`).
    pub const INVERSE: f64 = 1e-6;
    pub const INVERSE_RULE: &str = "relative error <= 1e-6: rapier's dt*C term at dt = 1e-9 s \
        is O(dt*|omega|), ~1e-9 per rad/s; measured <= 1.5e-7 over 2002 random motions, <= 1.9e-12 at rest";
    /// Constraint-probe solver iterations: the Gauss–Seidel floor is heavy-tailed over
    /// postures (at 4000 iterations max 1.2e-2 over 300 static postures; at 16000 max 1.3e-6).
    pub const CONSTRAINT_ITERATIONS: usize = 16000;
    /// The solver floor at 16000 iterations, relative (measured max 4.3e-6 over the 305 postures
    /// of `validate --thorough`, 1.3e-6 over another 300).
    pub const CONSTRAINT_FLOOR: f64 = 1e-5;
    pub const CONSTRAINT_STATIC_RULE: &str = "relative error <= 1e-5: no dt term at rest; the \
        solver floor at 16000 iterations measured <= 4.3e-6 over 305 postures (validate --thorough)";
    /// E(dt) ≤ this × (E(2dt) − E(dt)) + floor: an observed order of at least 0.74.
    pub const FIRST_ORDER_FACTOR: f64 = 1.5;
    pub const CONSTRAINT_MOTION_RULE: &str = "E(dt) <= 1.5*(E(2dt) - E(dt)) + 1e-5 at dt = 1 ms: \
        the first-order term measured per case (1/(2^p - 1) <= 1.5 for p >= 0.74) plus the \
        solver floor; a model error adds to E(dt) but cancels in the difference";
    /// The constraint-motion sweep, s, finest first.
    pub const SWEEP: [f64; 3] = [1e-3, 2e-3, 4e-3];
    /// The replay-motion sweep, s, finest first: a quarter of the constraint probe's. The
    /// feedback that tracks every motion (ωn = 120 rad/s) diverges at ωn·dt = 0.48 and holds
    /// at 0.24 (`sagittal_sim::Feedback::DEFAULT`); at 0.24 (dt = 2 ms) the feedback share is
    /// still off its asymptotic order (0.5, 1, 2 ms read a three-point order of 0.37 on case
    /// study 1, the finer pair 0.90), so the sweep stops at 1 ms, ωn·dt = 0.12. The replay is
    /// cheap (no solver iterations): the whole section takes under a second.
    pub const REPLAY_SWEEP: [f64; 3] = [0.25e-3, 0.5e-3, 1e-3];
    /// The stabilised replay's feedback (`sagittal_sim::Feedback::DEFAULT`: ωn = 120 rad/s,
    /// ζ = 1, gains through rapier's mass matrix; chosen and argued in `sim::replay`).
    pub const REPLAY_FEEDBACK: sagittal_sim::Feedback = sagittal_sim::Feedback::DEFAULT;
    /// The replay's floor, relative to the case's largest joint moment. The replay has no
    /// solver iterations (a multibody in reduced coordinates, one LU solve a step), so its
    /// floor is round-off in the feedback's M·(kp·e + kd·ė): measured 1.1e-13 where the
    /// first-order term vanishes (a posture held still for 1 s with 300 N, `simulate --probe
    /// replay --feed-forward model --from P --to P`). 1e-7 sits far above that and far below
    /// what any seeded fault leaves (at least 4.8e4 times the bound in `validate --faults`).
    pub const REPLAY_FLOOR: f64 = 1e-7;
    pub const REPLAY_MOTION_RULE: &str = "stabilised replay, feedback omega_n = 120 rad/s, \
        zeta = 1: F(dt) <= 1.5*(F(2dt) - F(dt)) + 1e-7 at dt = 0.25 ms, F \
        the feedback's largest torque over the case's largest model joint moment: the replay \
        is driven by the model's moments, so the feedback carries rapier's first-order \
        integration error, which halves with dt, plus any error of the model's moments, which \
        does not and so cancels in the difference";
}

/// What to run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SuiteConfig {
    pub cases: usize,
    pub seed: u64,
    pub thorough: bool,
    pub faults: bool,
    /// The model's fault and formulation for every section (`Options::default()` for none).
    pub model: Options,
}

/// Random static cases when the caller names none.
pub const DEFAULT_CASES: usize = 200;
/// The sample's seed when the caller names none: the paper's year.
pub const DEFAULT_SEED: u64 = 1988;

impl SuiteConfig {
    fn static_cases(&self) -> usize {
        if self.thorough {
            5 * self.cases
        } else {
            self.cases
        }
    }

    fn motion_cases(&self) -> usize {
        (self.static_cases() / 10).max(2)
    }

    /// Random static postures for the constraint probe: a few by default; with --thorough
    /// the 300 that measure its solver floor (the tolerance's argument).
    fn constraint_statics(&self) -> usize {
        if self.thorough {
            300
        } else {
            4
        }
    }

    /// Random motions for the stabilised replay (besides case study 1 at both velocities).
    fn replay_motions(&self) -> usize {
        if self.thorough {
            20
        } else {
            4
        }
    }

    /// Random short motions for the constraint probe: one per 25 random static cases, from 1
    /// to 8 (8 at the default 200); with --thorough 29, and case study 1 besides. Each costs
    /// about 5 s of CPU (0.5–0.75 s at dt = 1, 2 and 4 ms at 16000 PGS iterations, 71% of it
    /// in rapier's joint solve, by callgrind); case study 1 at 40 deg/s is a 2 s lift, so the
    /// default leaves it to inverse-motion and replay-motion and stays within 30 s
    /// (BENCHMARKS.md). Scaling with --cases keeps the small runs of the tests small.
    fn constraint_motions(&self) -> usize {
        if self.thorough {
            29
        } else {
            (self.cases / 25).clamp(1, 8)
        }
    }

    /// Whether constraint-motion runs case study 1 (at 40 deg/s) as well.
    fn constraint_case_study(&self) -> bool {
        self.thorough
    }
}

/// A case with its label in the report.
#[derive(Debug, Clone)]
pub struct Labelled {
    pub label: String,
    pub spec: CaseSpec,
}

fn male50_body() -> BodySpec {
    body50(Sex::Male)
}

fn body50(sex: Sex) -> BodySpec {
    let p = preset(sex, Percentile::P50, PresetSet::NhanesII).expect("a preset");
    BodySpec {
        sex,
        mass: p.mass,
        stature: p.stature,
        pelvis_fraction: fractions::PELVIS,
        lengths: None,
        choices: SegmentChoices::default(),
    }
}

fn posture(a: [f64; 6]) -> Posture {
    Posture::from_array(a).expect("finite angles")
}

/// Table 3's postures for the 50th-percentile `sexes`, 300 N in the hands.
fn table3_cases(sexes: &[Sex]) -> Vec<Labelled> {
    let mut out = Vec::new();
    for (r, row) in TABLE3.iter().enumerate() {
        for &sex in sexes {
            out.push(Labelled {
                label: format!("table 3 row {} {}", r + 1, sex.name()),
                spec: CaseSpec {
                    body: body50(sex),
                    trunk_split: TrunkSplit::Rigid,
                    limit: CompressionLimit::Chaffin,
                    load: 300.0,
                    shape: Shape::Static(posture(row.posture)),
                },
            });
        }
    }
    out
}

/// Case study 1: 50th-percentile male, stoop from θ8 = 0° to 80° with legs upright and arms
/// hanging, 300 N, at a mean trunk velocity (deg/s), sampled every `step` s.
fn case_study_1(mean_velocity: f64, step: f64) -> Labelled {
    let duration = 80.0 / mean_velocity;
    case_study_1_at(mean_velocity, (duration / step).round() as usize + 1)
}

/// Case study 1 at `samples` instants.
fn case_study_1_at(mean_velocity: f64, samples: usize) -> Labelled {
    let duration = 80.0 / mean_velocity;
    Labelled {
        label: format!("case study 1 stoop at {mean_velocity} deg/s"),
        spec: CaseSpec {
            body: male50_body(),
            trunk_split: TrunkSplit::Rigid,
            limit: CompressionLimit::Chaffin,
            load: 300.0,
            shape: Shape::Motion {
                from: posture([90.0, 90.0, 0.0, -90.0, -90.0, -90.0]),
                to: posture([90.0, 90.0, 80.0, -90.0, -90.0, -90.0]),
                duration,
                samples,
            },
        },
    }
}

/// The paper's cases: Table 3's postures for both sexes and case study 1 at 25 and 40 deg/s,
/// at `samples` instants.
pub fn canonical_cases(samples: usize) -> Vec<Labelled> {
    let mut cases = table3_cases(&[Sex::Male, Sex::Female]);
    cases.push(case_study_1_at(25.0, samples));
    cases.push(case_study_1_at(40.0, samples));
    cases
}

fn random(prefix: &str, specs: Vec<CaseSpec>) -> Vec<Labelled> {
    specs
        .into_iter()
        .enumerate()
        .map(|(i, spec)| Labelled {
            label: format!("{prefix} {}", i + 1),
            spec,
        })
        .collect()
}

/// A section's plan: which probe on which cases.
pub(crate) struct Plan {
    pub(crate) name: &'static str,
    kind: ProbeKind,
    settings: ProbeSettings,
    rule: &'static str,
    pub(crate) cases: Vec<Labelled>,
    /// Run the dt sweep of [`tolerances::SWEEP`] and derive the tolerance from it.
    sweep: bool,
}

pub(crate) fn plans(config: &SuiteConfig) -> Vec<Plan> {
    let inverse = ProbeSettings::default_for(ProbeKind::Inverse);
    let constraint = ProbeSettings::fixed(tolerances::SWEEP[0], tolerances::CONSTRAINT_ITERATIONS);
    let seed = config.seed;
    let mut inverse_static = table3_cases(&[Sex::Male, Sex::Female]);
    inverse_static.extend(random(
        "random static",
        sample(static_cases(), config.static_cases(), seed),
    ));
    let mut inverse_motion = vec![case_study_1(25.0, 0.01), case_study_1(40.0, 0.01)];
    inverse_motion.extend(random(
        "random motion",
        sample(
            motion_cases_every(0.01),
            config.motion_cases(),
            seed.wrapping_add(1),
        ),
    ));
    // Case study 1 at both velocities and random motions of 0.5–4 s, sampled every 20 ms:
    // the replay steps at its own dt between samples with the model's moments and the
    // reference state at every step, so the sampling only sets where it is compared.
    let mut replay_motion = vec![case_study_1(25.0, 0.02), case_study_1(40.0, 0.02)];
    replay_motion.extend(random(
        "random motion",
        sample(
            crate::crosscheck::strategies::replay_motions(0.02),
            config.replay_motions(),
            seed.wrapping_add(4),
        ),
    ));
    let mut constraint_static = table3_cases(&[Sex::Male]);
    constraint_static.extend(random(
        "random static",
        sample(
            static_cases(),
            config.constraint_statics(),
            seed.wrapping_add(2),
        ),
    ));
    let mut constraint_motion = Vec::new();
    if config.constraint_case_study() {
        constraint_motion.push(case_study_1(40.0, 0.004));
    }
    constraint_motion.extend(random(
        "random short motion",
        // Continuous link rates (see `smooth_short_motions`): the section's bound is first
        // order in dt.
        sample(
            smooth_short_motions(),
            config.constraint_motions(),
            seed.wrapping_add(3),
        ),
    ));
    vec![
        Plan {
            name: "inverse-static",
            kind: ProbeKind::Inverse,
            settings: inverse,
            rule: tolerances::INVERSE_RULE,
            cases: inverse_static,
            sweep: false,
        },
        Plan {
            name: "inverse-motion",
            kind: ProbeKind::Inverse,
            settings: inverse,
            rule: tolerances::INVERSE_RULE,
            cases: inverse_motion,
            sweep: false,
        },
        Plan {
            name: "constraint-static",
            kind: ProbeKind::Constraint,
            settings: constraint,
            rule: tolerances::CONSTRAINT_STATIC_RULE,
            cases: constraint_static,
            sweep: false,
        },
        Plan {
            name: "constraint-motion",
            kind: ProbeKind::Constraint,
            settings: constraint,
            rule: tolerances::CONSTRAINT_MOTION_RULE,
            cases: constraint_motion,
            sweep: true,
        },
        Plan {
            name: "replay-motion",
            kind: ProbeKind::Replay,
            settings: ProbeSettings::fixed(tolerances::REPLAY_SWEEP[0], 1),
            rule: tolerances::REPLAY_MOTION_RULE,
            cases: replay_motion,
            sweep: true,
        },
    ]
}

/// A probe that gave no loads for a case: which probe, why, and at what instant.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ProbeFailure {
    /// `inverse`, `constraint` or `replay`.
    pub probe: String,
    /// The probe's health, as it words it (`diverged: …`, `non-finite …`, `not converged: …`).
    pub reason: String,
    /// s: where it went wrong; `None` for a solver that did not converge (no one instant).
    pub t: Option<f64>,
}

/// `health`, not ok, of the probe `kind`, as the report states it.
pub fn probe_failure(kind: ProbeKind, health: &Health) -> ProbeFailure {
    ProbeFailure {
        probe: kind.name().into(),
        reason: health.describe(),
        t: match health {
            Health::NonFinite { t, .. } | Health::Diverged { t, .. } => Some(*t),
            Health::Ok | Health::NotConverged { .. } => None,
        },
    }
}

/// One case's result in a section: what a shard's part carries for each of its cases.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CaseResult {
    series: Option<CaseSeries>,
    health: String,
    /// The probe's failure; then no series, error or tolerance.
    failure: Option<ProbeFailure>,
    relative_error: Option<f64>,
    tolerance: Option<f64>,
    /// The sweep's worst relative errors, finest dt first.
    sweep_errors: Option<Vec<f64>>,
    sweep_peak: Option<(Vec<f64>, f64)>,
    /// The model's and the engine's command lines that reproduce `series` (or the probe's
    /// failure) exactly, built from the case and probe settings it was computed with (a
    /// shard's part carries them as text, so the merged report prints what the one run prints).
    reproduce: (String, String),
    /// The replay's largest tracking error (rad) at each dt of the sweep, finest first.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    tracking: Option<Vec<f64>>,
}

fn peak_compression(values: &[[f64; crate::crosscheck::metrics::CHANNELS]]) -> f64 {
    values
        .iter()
        .map(|v| v[crate::crosscheck::metrics::COMPRESSION])
        .fold(f64::NEG_INFINITY, f64::max)
}

impl CaseResult {
    /// The case's relative error over its tolerance; `None` when its probe failed.
    fn error_over_tolerance(&self) -> Option<f64> {
        Some(self.relative_error? / self.tolerance?)
    }
}

/// A case whose probe failed, with the command lines of the run that failed.
fn failed(failure: ProbeFailure, reproduce: (String, String)) -> CaseResult {
    CaseResult {
        series: None,
        health: failure.reason.clone(),
        failure: Some(failure),
        relative_error: None,
        tolerance: None,
        sweep_errors: None,
        sweep_peak: None,
        reproduce,
        tracking: None,
    }
}

/// The stabilised replay of one motion at dt = 0.25, 0.5 and 1 ms, driven by the model's joint
/// moments under `faulty`: the 0.25 ms feedback share against the first-order bound the sweep
/// measures (an error of the model's moments is a feedback the halving dt does not shrink).
fn run_replay_case(case: &CaseSpec, faulty: &Options) -> Result<CaseResult> {
    let mut series = Vec::new();
    let mut tracking = Vec::new();
    // The three dt in parallel, collected in order.
    let runs = tolerances::REPLAY_SWEEP
        .par_iter()
        .map(|&dt| {
            crate::crosscheck::compare::replay_tracking(
                case,
                faulty,
                tolerances::REPLAY_FEEDBACK,
                &ProbeSettings::fixed(dt, 1),
            )
        })
        .collect::<Result<Vec<_>>>()?;
    for (run, &dt) in runs.into_iter().zip(&tolerances::REPLAY_SWEEP) {
        match run {
            Ok(r) => {
                tracking.push(r.angle_deviation);
                series.push(r.series);
            }
            Err(h) => {
                return Ok(failed(
                    probe_failure(ProbeKind::Replay, &h),
                    reproduce_commands(
                        ProbeKind::Replay,
                        case,
                        &ProbeSettings::fixed(dt, 1),
                        faulty,
                    ),
                ))
            }
        }
    }
    let errors: Vec<f64> = series
        .iter()
        .map(|s| s.worst_relative_error(None))
        .collect();
    let tolerance = tolerances::FIRST_ORDER_FACTOR * (errors[1] - errors[0]).max(0.0)
        + tolerances::REPLAY_FLOOR;
    Ok(CaseResult {
        relative_error: Some(errors[0]),
        tolerance: Some(tolerance),
        series: series.into_iter().next(),
        health: "ok".into(),
        failure: None,
        sweep_errors: Some(errors),
        sweep_peak: None,
        reproduce: reproduce_commands(
            ProbeKind::Replay,
            case,
            &ProbeSettings::fixed(tolerances::REPLAY_SWEEP[0], 1),
            faulty,
        ),
        tracking: Some(tracking),
    })
}

/// The constraint probe's runs for a case of `plan`: the sweep's three refinements (4, 2, 1
/// times the 4 ms sampling), or the case once at the section's settings.
fn engine_runs(plan: &Plan, case: &CaseSpec) -> Vec<EngineRun> {
    if plan.sweep {
        sweep_runs(
            case,
            tolerances::SWEEP[2],
            &SWEEP_REFINEMENTS,
            plan.settings.iterations,
        )
    } else {
        vec![EngineRun {
            spec: case.clone(),
            settings: plan.settings,
        }]
    }
}

/// The sweep's refinements of the 4 ms sampling: dt = 1, 2, 4 ms.
const SWEEP_REFINEMENTS: [usize; 3] = [4, 2, 1];

/// Runs a case of `plan`; `engine`: the constraint probe's outcomes for it, already run
/// ([`engine_runs`], in order), or `None` to run the probe here.
fn run_case(
    plan: &Plan,
    case: &CaseSpec,
    model_options: &Options,
    engine: Option<&[ProbeOutcome]>,
) -> Result<CaseResult> {
    let body = case.body()?;
    let options = case.options();
    // The model's options: the case's, with the injected fault if any.
    let faulty = Options {
        fault: model_options.fault,
        formulation: model_options.formulation,
        ..options
    };
    if plan.kind == ProbeKind::Replay {
        return run_replay_case(case, &faulty);
    }
    if plan.sweep {
        // dt = 1, 2, 4 ms, each run sampled at its own dt, compared at the 4 ms instants.
        let runs = dt_sweep(
            case,
            &faulty,
            plan.kind,
            tolerances::SWEEP[2],
            &SWEEP_REFINEMENTS,
            plan.settings.iterations,
            engine,
        )?;
        let mut series = Vec::new();
        for ((_, r), &refinement) in runs.into_iter().zip(&SWEEP_REFINEMENTS) {
            match r {
                Ok(s) => series.push(s),
                Err(h) => {
                    let (spec, dt) =
                        crate::crosscheck::compare::refine(case, tolerances::SWEEP[2], refinement);
                    let settings = ProbeSettings::fixed(dt, plan.settings.iterations);
                    return Ok(failed(
                        probe_failure(plan.kind, &h),
                        reproduce_commands(plan.kind, &spec, &settings, &faulty),
                    ));
                }
            }
        }
        let errors: Vec<f64> = series
            .iter()
            .map(|s| s.worst_relative_error(None))
            .collect();
        let peaks: Vec<f64> = series.iter().map(|s| peak_compression(&s.engine)).collect();
        let model_peak = peak_compression(&series[0].model);
        let tolerance = tolerances::FIRST_ORDER_FACTOR * (errors[1] - errors[0]).max(0.0)
            + tolerances::CONSTRAINT_FLOOR;
        // The reported series is the finest run's (refinement 4).
        let (finest, dt) = crate::crosscheck::compare::refine(case, tolerances::SWEEP[2], 4);
        return Ok(CaseResult {
            relative_error: Some(errors[0]),
            tolerance: Some(tolerance),
            series: series.into_iter().next(),
            health: "ok".into(),
            failure: None,
            sweep_errors: Some(errors),
            sweep_peak: Some((peaks, model_peak)),
            reproduce: reproduce_commands(
                plan.kind,
                &finest,
                &ProbeSettings::fixed(dt, plan.settings.iterations),
                &faulty,
            ),
            tracking: None,
        });
    }
    let states = case.states(&body)?;
    let trajectory = case.trajectory(&body)?;
    let model = model_values(&body, &states, case.load, &faulty)?;
    let probe = match engine {
        Some(outcomes) => outcomes[0].clone(),
        None => probe_values(
            plan.kind,
            &body,
            &states,
            trajectory.as_deref(),
            case.load,
            &plan.settings,
        )?,
    };
    let Some(engine) = probe.values else {
        return Ok(failed(
            probe_failure(plan.kind, &probe.health),
            reproduce_commands(plan.kind, case, &plan.settings, &faulty),
        ));
    };
    let series = CaseSeries {
        t: states.iter().map(|s| s.0).collect(),
        model,
        engine,
        only: None,
    };
    let tolerance = match plan.kind {
        ProbeKind::Inverse => tolerances::INVERSE,
        _ => tolerances::CONSTRAINT_FLOOR,
    };
    Ok(CaseResult {
        relative_error: Some(series.worst_relative_error(None)),
        tolerance: Some(tolerance),
        series: Some(series),
        health: "ok".into(),
        failure: None,
        sweep_errors: None,
        sweep_peak: None,
        reproduce: reproduce_commands(plan.kind, case, &plan.settings, &faulty),
        tracking: None,
    })
}

#[derive(Debug, Serialize)]
pub struct CaseErrorJson {
    pub index: usize,
    pub label: String,
    /// `ok`, or the probe's failure in words.
    pub health: String,
    /// The probe's failure (probe, reason, instant); null when it gave loads.
    pub failure: Option<ProbeFailure>,
    /// The largest relative error; null when the probe failed.
    pub relative_error: Option<f64>,
    /// The tolerance the case is held to; null when the probe failed.
    pub tolerance: Option<f64>,
    /// Compared and within the tolerance (false for a failed probe).
    pub pass: bool,
}

#[derive(Debug, Serialize)]
pub struct WorstCaseJson {
    pub index: usize,
    pub label: String,
    /// The probe's failure, when the worst case is one whose probe failed.
    pub failure: Option<ProbeFailure>,
    /// Null when the probe failed.
    pub relative_error: Option<f64>,
    pub tolerance: Option<f64>,
    /// The case as the section was given it (a swept motion: before refinement).
    pub case: CaseJson,
    /// The model's side, every setting the reported figures were computed with.
    pub model_command: String,
    /// The engine's side: the probe with its dt and iteration count, and the case exactly
    /// as the reported series ran it (a swept motion at its finest sampling).
    pub engine_command: String,
    /// Where the worst relative error is, and the two values there.
    pub worst: Option<WorstPointJson>,
}

/// The worst channel and instant of a case, as both sides give them.
#[derive(Debug, Serialize)]
pub struct WorstPointJson {
    /// `knee.moment`, `l5s1.compression`, …
    pub channel: String,
    /// s
    pub t: f64,
    pub model: f64,
    pub engine: f64,
    /// |engine − model| over the channel's class scale in the case.
    pub relative_error: f64,
}

/// The two command lines that reproduce a series: the model's (`static` or `dynamic` with the
/// case's arguments) and the probe's (`simulate` with the same arguments and the probe's
/// settings, so that nothing defaults differently from the run reported).
fn reproduce_commands(
    kind: ProbeKind,
    spec: &CaseSpec,
    settings: &ProbeSettings,
    model: &Options,
) -> (String, String) {
    // The run's fault in the model, as the model's commands take it: a seeded fault by name,
    // the literal formulation as `dynamic`'s option (at rest it changes nothing).
    let mut fault = String::new();
    if let Some(f) = model.fault {
        fault.push_str(&format!(" --inject-fault {}", f.name()));
    }
    if model.formulation == Formulation::Literal && !spec.is_static() {
        fault.push_str(" --formulation literal");
    }
    let args = format!("{}{fault}", spec.to_json().args);
    let case_args = args.split_once(' ').map(|x| x.1).unwrap_or("");
    if kind == ProbeKind::Replay {
        // The stabilised replay driven by the model's moments: `simulate` prints the joint
        // moments the engine needed (feed-forward plus feedback) at each instant.
        let f = tolerances::REPLAY_FEEDBACK;
        return (
            format!("sagittal {args}"),
            format!(
                "sagittal simulate --probe replay --feed-forward model --natural-frequency {} \
                 --damping-ratio {} --dt {} {case_args}",
                f.natural_frequency, f.damping_ratio, settings.dt
            ),
        );
    }
    // The other probes take nothing from the model: their line is the case's alone.
    let plain = spec.to_json().args;
    let plain_args = plain.split_once(' ').map(|x| x.1).unwrap_or("");
    // Only the constraint probe iterates a solver; `simulate` refuses --iterations for the
    // others, whose count is always 1.
    let iterations = if kind == ProbeKind::Constraint {
        format!(" --iterations {}", settings.iterations)
    } else {
        String::new()
    };
    (
        format!("sagittal {args}"),
        format!(
            "sagittal simulate --probe {} --dt {}{iterations} {plain_args}",
            kind.name(),
            settings.dt,
        ),
    )
}

#[derive(Debug, Serialize)]
pub struct SectionJson {
    pub name: &'static str,
    pub probe: &'static str,
    /// s (for the sweep, the finest)
    pub dt: f64,
    pub iterations: usize,
    pub tolerance_rule: &'static str,
    pub cases: usize,
    pub pass: bool,
    /// Cases that did not pass: over the tolerance, or their probe failed.
    pub failures: usize,
    /// Of those, the cases whose probe failed.
    pub probe_failures: usize,
    /// The largest relative error over the cases compared; null when none was.
    pub max_relative_error: Option<f64>,
    /// The case closest to (or furthest over) its tolerance.
    pub worst_case: Option<WorstCaseJson>,
    pub channels: Vec<ChannelStats>,
    pub case_errors: Vec<CaseErrorJson>,
}

#[derive(Debug, Serialize)]
pub struct ConvergenceJson {
    pub case: String,
    /// The worst relative error over channels and instants at each dt.
    pub relative_error: Convergence,
    /// The engine's peak L5/S1 compression at each dt, against the model's.
    pub peak_compression: Convergence,
}

/// The stabilised replay's two discrepancies on one case at dt = 0.25, 0.5 and 1 ms.
#[derive(Debug, Serialize)]
pub struct ReplayConvergenceJson {
    pub case: String,
    /// The feedback's largest torque over the case's largest model joint moment.
    pub feedback_share: Convergence,
    /// rad: the largest |θ followed − θ prescribed| of any link.
    pub tracking_error: Convergence,
}

#[derive(Debug, Serialize)]
pub struct FaultJson {
    pub name: String,
    pub detected: bool,
    /// The largest relative error of the faulty model against the inverse probe.
    pub error: f64,
    pub tolerance: f64,
    /// The case where it shows most.
    pub worst_case: String,
    /// The same fault through the replay-motion section (the replay driven by the faulty
    /// model's moments).
    pub replay: ReplayFaultJson,
}

/// A fault as the stabilised replay sees it. The replay measures joint moments only (the
/// torques the engine needs to follow the motion): a fault that leaves every joint moment of
/// the model unchanged — one in the joint forces' use, the compression rule — cannot show in
/// it, and is caught by the inverse sections alone.
#[derive(Debug, Serialize)]
pub struct ReplayFaultJson {
    /// Whether the fault changes any joint moment of the model on the section's cases.
    pub visible: bool,
    /// Whether some case failed its replay-motion rule under the fault (false when not
    /// visible: nothing was run).
    pub detected: bool,
    /// The largest 1 ms feedback share over its case's tolerance, over the cases whose
    /// replay ran through (0 when not visible or none did).
    pub error_over_tolerance: f64,
    /// Cases whose replay left the motion (diverged) under the faulty moments: each is a
    /// finding of the section, with no share to report.
    pub diverged_cases: usize,
    pub worst_case: String,
}

#[derive(Debug, Serialize)]
pub struct ProbeSettingJson {
    pub section: &'static str,
    pub probe: &'static str,
    pub dt: f64,
    pub iterations: usize,
    pub tolerance_rule: &'static str,
}

#[derive(Debug, Serialize)]
pub struct MetadataJson {
    /// The fault switched on in the model for the whole run (`--inject-fault`), if any.
    pub injected_fault: Option<String>,
    pub seed: u64,
    pub cases: usize,
    pub thorough: bool,
    pub sagittal_version: &'static str,
    pub rapier_version: &'static str,
    pub precision: &'static str,
    pub probes: Vec<ProbeSettingJson>,
    /// Wall time is kept out of this file so that it is byte-identical for the same
    /// arguments: see `timing.json`.
    pub wall_time: &'static str,
}

#[derive(Debug, Serialize)]
pub struct PaperJson {
    pub table3: Table3Report,
    /// Case study 1 (Fig. 5), as `sagittal reproduce fig5 --json` gives it.
    pub case_study_1: paper::fig5::Fig5Report,
}

#[derive(Debug, Serialize)]
pub struct ValidationReport {
    pub schema: &'static str,
    pub pass: bool,
    pub metadata: MetadataJson,
    pub sections: Vec<SectionJson>,
    pub convergence: Vec<ConvergenceJson>,
    /// The replay-motion section's sweep per case.
    pub replay_convergence: Vec<ReplayConvergenceJson>,
    pub paper: PaperJson,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub faults: Option<Vec<FaultJson>>,
}

/// What the HTML plots need beyond the JSON: the worst case's series of each section.
pub struct PlotData {
    pub worst_series: Vec<(String, String, CaseSeries)>,
}

/// How far a running suite is, told to the caller's `progress` callback (the application
/// draws it as a bar; a library user may ignore it).
#[derive(Debug, Clone, PartialEq)]
pub enum Progress {
    /// The run's whole work: this many cases.
    Cases(u64),
    /// What is running now: a section's name, with the rapier worlds done while its
    /// constraint probe runs.
    Running(String),
    /// One more case done.
    CaseDone,
}

/// A `progress` callback that shows nothing.
pub fn no_progress(_: Progress) {}

/// Runs the suite and builds the report. Wall times go to `timing`; progress to `progress`.
pub fn run_suite(
    config: &SuiteConfig,
    timing: &mut Vec<(String, f64)>,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<(ValidationReport, PlotData)> {
    let cases = run_cases(config, Shard::WHOLE, timing, progress)?;
    assemble(config, cases, timing)
}

/// A case of the suite by its section (`plan`) and its index there, with its result.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ShardCase {
    pub plan: usize,
    pub case: usize,
    pub result: CaseResult,
}

/// Runs the cases of `shard`: the suite's cases numbered across its sections in order, case
/// `g` in shard `g mod N` (round robin, so every shard gets its share of each section's
/// cost). Section times go to `timing`.
pub fn run_cases(
    config: &SuiteConfig,
    shard: Shard,
    timing: &mut Vec<(String, f64)>,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<Vec<ShardCase>> {
    let plans = plans(config);
    let mut mine = Vec::new();
    let mut g = 0u64;
    for (p, plan) in plans.iter().enumerate() {
        for c in 0..plan.cases.len() {
            if g % shard.count as u64 == shard.index as u64 {
                mine.push((p, c));
            }
            g += 1;
        }
    }
    progress(Progress::Cases(mine.len() as u64));
    let mut out = Vec::new();
    for (p, plan) in plans.iter().enumerate() {
        progress(Progress::Running(plan.name.to_string()));
        let started = Instant::now();
        let here: Vec<usize> = mine.iter().filter(|m| m.0 == p).map(|m| m.1).collect();
        // The constraint probe's runs of the section first, all together, so that those
        // that step alike share a rapier world (see `constraint_outcomes`).
        let engine: Option<Vec<Vec<ProbeOutcome>>> = if plan.kind == ProbeKind::Constraint {
            let per_case: Vec<Vec<EngineRun>> = here
                .iter()
                .map(|&c| engine_runs(plan, &plan.cases[c].spec))
                .collect();
            let flat: Vec<EngineRun> = per_case.iter().flatten().cloned().collect();
            let worlds_done = |done: usize, worlds: usize| {
                progress(Progress::Running(format!(
                    "{} (rapier worlds {done}/{worlds})",
                    plan.name
                )));
            };
            let mut outcomes = constraint_outcomes(&flat, &worlds_done)?.into_iter();
            progress(Progress::Running(plan.name.to_string()));
            Some(
                per_case
                    .iter()
                    .map(|runs| outcomes.by_ref().take(runs.len()).collect())
                    .collect(),
            )
        } else {
            None
        };
        let results: Vec<CaseResult> = here
            .par_iter()
            .enumerate()
            .map(|(n, &c)| {
                let pre = engine.as_ref().map(|e| e[n].as_slice());
                let r = run_case(plan, &plan.cases[c].spec, &config.model, pre);
                progress(Progress::CaseDone);
                r
            })
            .collect::<Result<_>>()?;
        timing.push((plan.name.to_string(), started.elapsed().as_secs_f64()));
        out.extend(
            here.into_iter()
                .zip(results)
                .map(|(case, result)| ShardCase {
                    plan: p,
                    case,
                    result,
                }),
        );
    }
    Ok(out)
}

/// The report from every case's result (one run's, or the merged shards'): sections,
/// convergence, faults and the paper's results. `Err` when a case is missing or repeated.
pub fn assemble(
    config: &SuiteConfig,
    mut cases: Vec<ShardCase>,
    timing: &mut Vec<(String, f64)>,
) -> Result<(ValidationReport, PlotData)> {
    let plans = plans(config);
    cases.sort_by_key(|c| (c.plan, c.case));
    let mut by_plan: Vec<Vec<CaseResult>> = vec![Vec::new(); plans.len()];
    for c in cases {
        let expected = by_plan.get(c.plan).map(|v| v.len());
        if expected != Some(c.case) || c.case >= plans[c.plan].cases.len() {
            return Err(InvalidInput::new(
                "cases",
                format!("case {} of section {}", c.case, c.plan),
                "each case of the run's sections once",
            )
            .into());
        }
        by_plan[c.plan].push(c.result);
    }
    if let Some((p, _)) = plans
        .iter()
        .enumerate()
        .find(|(p, plan)| by_plan[*p].len() != plan.cases.len())
    {
        return Err(InvalidInput::new(
            "cases",
            format!(
                "{} of {} in section {}",
                by_plan[p].len(),
                plans[p].cases.len(),
                plans[p].name
            ),
            "every case of the run",
        )
        .into());
    }
    let mut sections = Vec::new();
    let mut convergence_json = Vec::new();
    let mut replay_convergence = Vec::new();
    let mut worst_series = Vec::new();
    // Engine numbers of the inverse sections, for the faults.
    let mut inverse_cases: Vec<(Labelled, CaseSeries)> = Vec::new();
    for (plan, results) in plans.iter().zip(by_plan) {
        // Each series with its case's index in the section: the one numbering of the cases.
        let series: Vec<(usize, &CaseSeries)> = results
            .iter()
            .enumerate()
            .filter_map(|(k, r)| r.series.as_ref().map(|s| (k, s)))
            .collect();
        let case_errors: Vec<CaseErrorJson> = results
            .iter()
            .enumerate()
            .map(|(i, r)| CaseErrorJson {
                index: i,
                label: plan.cases[i].label.clone(),
                health: r.health.clone(),
                failure: r.failure.clone(),
                relative_error: r.relative_error,
                tolerance: r.tolerance,
                pass: r.error_over_tolerance().is_some_and(|q| q <= 1.0),
            })
            .collect();
        let failures = case_errors.iter().filter(|c| !c.pass).count();
        let probe_failures = case_errors.iter().filter(|c| c.failure.is_some()).count();
        // The worst case: the first whose probe failed, else the largest error over tolerance.
        let ratio = |c: &&CaseErrorJson| results[c.index].error_over_tolerance();
        let worst = case_errors
            .iter()
            .find(|c| ratio(c).is_none())
            .or_else(|| {
                let key = |c: &&CaseErrorJson| ratio(c).unwrap_or(f64::INFINITY);
                case_errors.iter().max_by(|a, b| key(a).total_cmp(&key(b)))
            })
            .map(|c| {
                let r = &results[c.index];
                let (model_command, engine_command) = r.reproduce.clone();
                let worst = r.series.as_ref().and_then(|s| {
                    s.worst_point().map(|(ch, k, rel)| WorstPointJson {
                        channel: Channel::all()[ch].name(),
                        t: s.t[k],
                        model: s.model[k][ch],
                        engine: s.engine[k][ch],
                        relative_error: rel,
                    })
                });
                WorstCaseJson {
                    index: c.index,
                    label: c.label.clone(),
                    failure: c.failure.clone(),
                    relative_error: c.relative_error,
                    tolerance: c.tolerance,
                    case: plan.cases[c.index].spec.to_json(),
                    model_command,
                    engine_command,
                    worst,
                }
            });
        if let Some(w) = &worst {
            // A motion's plot draws its worst channel, which a moments-only series (the
            // replay's) measures; a posture's draws every channel, so it needs them all.
            if let Some(s) = results[w.index]
                .series
                .as_ref()
                .filter(|s| s.only.is_none() || s.t.len() > 1)
            {
                worst_series.push((plan.name.to_string(), w.label.clone(), s.clone()));
            }
        }
        if plan.kind == ProbeKind::Inverse {
            for (c, r) in plan.cases.iter().zip(&results) {
                if let Some(s) = &r.series {
                    inverse_cases.push((c.clone(), s.clone()));
                }
            }
        }
        for (c, r) in plan.cases.iter().zip(&results) {
            if let (Some(errors), Some(tracking)) = (&r.sweep_errors, &r.tracking) {
                replay_convergence.push(ReplayConvergenceJson {
                    case: c.label.clone(),
                    feedback_share: convergence(&tolerances::REPLAY_SWEEP, errors, 0.0),
                    tracking_error: convergence(&tolerances::REPLAY_SWEEP, tracking, 0.0),
                });
            }
            if let (Some(errors), Some((peaks, model_peak))) = (&r.sweep_errors, &r.sweep_peak) {
                convergence_json.push(ConvergenceJson {
                    case: c.label.clone(),
                    relative_error: convergence(&tolerances::SWEEP, errors, 0.0),
                    peak_compression: convergence(&tolerances::SWEEP, peaks, *model_peak),
                });
            }
        }
        sections.push(SectionJson {
            name: plan.name,
            probe: plan.kind.name(),
            dt: plan.settings.dt,
            iterations: plan.settings.iterations,
            tolerance_rule: plan.rule,
            cases: plan.cases.len(),
            pass: failures == 0,
            failures,
            probe_failures,
            max_relative_error: case_errors
                .iter()
                .filter_map(|c| c.relative_error)
                .reduce(f64::max),
            worst_case: worst,
            channels: channel_stats(&series),
            case_errors,
        });
    }

    let faults = if config.faults {
        let started = Instant::now();
        let replay_cases = plans
            .iter()
            .find(|p| p.kind == ProbeKind::Replay)
            .map(|p| p.cases.clone())
            .unwrap_or_default();
        let f = fault_checks(&inverse_cases, &replay_cases)?;
        timing.push(("faults".into(), started.elapsed().as_secs_f64()));
        Some(f)
    } else {
        None
    };
    let pass = sections.iter().all(|s| s.pass)
        && faults.as_ref().is_none_or(|f| {
            f.iter()
                .all(|f| f.detected && (f.replay.detected || !f.replay.visible))
        });
    let report = ValidationReport {
        schema: SCHEMA,
        pass,
        metadata: MetadataJson {
            injected_fault: fault_variants()
                .into_iter()
                .find(|(_, o)| *o == config.model && config.model != Options::default())
                .map(|v| v.0),
            seed: config.seed,
            cases: config.cases,
            thorough: config.thorough,
            sagittal_version: env!("CARGO_PKG_VERSION"),
            rapier_version: sagittal_sim::RAPIER_VERSION,
            precision: "f64",
            probes: plans
                .iter()
                .map(|p| ProbeSettingJson {
                    section: p.name,
                    probe: p.kind.name(),
                    dt: p.settings.dt,
                    iterations: p.settings.iterations,
                    tolerance_rule: p.rule,
                })
                .collect(),
            wall_time: "timing.json",
        },
        sections,
        convergence: convergence_json,
        replay_convergence,
        paper: PaperJson {
            table3: paper::table3()?,
            case_study_1: paper::fig5::report()?,
        },
        faults,
    };
    Ok((report, PlotData { worst_series }))
}

/// Every seeded fault and the literal formulation, the model's numbers under each against the
/// inverse probe's on the same cases (static and moving: a fault in an acceleration term is
/// invisible at rest).
pub fn fault_variants() -> Vec<(String, Options)> {
    let mut v: Vec<(String, Options)> = Fault::ALL
        .iter()
        .map(|&f| {
            (
                f.name(),
                Options {
                    fault: Some(f),
                    ..Options::default()
                },
            )
        })
        .collect();
    v.push((
        "literal-formulation".into(),
        Options {
            formulation: Formulation::Literal,
            ..Options::default()
        },
    ));
    v
}

/// A fault through the replay-motion section: visible when it changes some joint moment of
/// the model on the cases (bit for bit), and then every case replayed under it.
fn replay_fault_check(replay_cases: &[Labelled], variant: &Options) -> Result<ReplayFaultJson> {
    let with = |c: &CaseSpec| Options {
        fault: variant.fault,
        formulation: variant.formulation,
        ..c.options()
    };
    let moments_differ = replay_cases
        .par_iter()
        .map(|c| -> Result<bool> {
            let body = c.spec.body()?;
            let states = c.spec.states(&body)?;
            let right = model_values(&body, &states, c.spec.load, &c.spec.options())?;
            let faulty = model_values(&body, &states, c.spec.load, &with(&c.spec))?;
            Ok(right
                .iter()
                .zip(&faulty)
                .any(|(a, b)| (0..7).any(|j| a[3 * j + 2].to_bits() != b[3 * j + 2].to_bits())))
        })
        .collect::<Result<Vec<bool>>>()?;
    if !moments_differ.iter().any(|&d| d) {
        return Ok(ReplayFaultJson {
            visible: false,
            detected: false,
            error_over_tolerance: 0.0,
            diverged_cases: 0,
            worst_case: String::new(),
        });
    }
    // `None`: the replay failed (its result has no series).
    let ratios: Vec<Option<f64>> = replay_cases
        .par_iter()
        .map(|c| -> Result<Option<f64>> {
            let r = run_replay_case(&c.spec, &with(&c.spec))?;
            Ok(r.error_over_tolerance())
        })
        .collect::<Result<_>>()?;
    let diverged_cases = ratios.iter().filter(|r| r.is_none()).count();
    let (worst, ratio) = ratios
        .iter()
        .enumerate()
        .filter_map(|(i, r)| r.map(|r| (i, r)))
        .fold(
            (0, 0.0f64),
            |acc, (i, e)| if e > acc.1 { (i, e) } else { acc },
        );
    let worst = ratios.iter().position(|r| r.is_none()).unwrap_or(worst);
    Ok(ReplayFaultJson {
        visible: true,
        detected: ratio > 1.0 || diverged_cases > 0,
        error_over_tolerance: ratio,
        diverged_cases,
        worst_case: replay_cases
            .get(worst)
            .map(|c| c.label.clone())
            .unwrap_or_default(),
    })
}

/// Each fault against the engine numbers of `cases` (the inverse probe's), and through the
/// stabilised replay of `replay_cases`.
pub fn fault_checks(
    cases: &[(Labelled, CaseSeries)],
    replay_cases: &[Labelled],
) -> Result<Vec<FaultJson>> {
    fault_variants()
        .into_iter()
        .map(|(name, variant)| {
            let replay = replay_fault_check(replay_cases, &variant)?;
            let errors: Vec<f64> = cases
                .par_iter()
                .map(|(c, engine)| {
                    let body = c.spec.body()?;
                    let states = c.spec.states(&body)?;
                    let options = Options {
                        fault: variant.fault,
                        formulation: variant.formulation,
                        ..c.spec.options()
                    };
                    let model = model_values(&body, &states, c.spec.load, &options)?;
                    Ok(CaseSeries {
                        t: engine.t.clone(),
                        model,
                        engine: engine.engine.clone(),
                        only: None,
                    }
                    .worst_relative_error(None))
                })
                .collect::<Result<_>>()?;
            let (worst, error) =
                errors
                    .iter()
                    .copied()
                    .enumerate()
                    .fold(
                        (0, 0.0f64),
                        |acc, (i, e)| if e > acc.1 { (i, e) } else { acc },
                    );
            Ok(FaultJson {
                name,
                detected: error > tolerances::INVERSE,
                error,
                tolerance: tolerances::INVERSE,
                worst_case: cases
                    .get(worst)
                    .map(|c| c.0.label.clone())
                    .unwrap_or_default(),
                replay,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::tolerances::*;
    use super::{probe_failure, Health, ProbeKind};

    /// A failed probe is reported with its probe, its health in words and the instant, where
    /// the health has one.
    #[test]
    fn a_probe_failure_names_its_probe_reason_and_instant() {
        let diverged = Health::Diverged {
            t: 0.75,
            quantity: "torso angle deviation".into(),
            value: 0.3,
            limit: 0.2,
        };
        let f = probe_failure(ProbeKind::Replay, &diverged);
        assert_eq!((f.probe.as_str(), f.t), ("replay", Some(0.75)));
        assert_eq!(f.reason, diverged.describe());
        let nan = Health::NonFinite {
            t: 0.1,
            quantity: "knee.fx".into(),
        };
        assert_eq!(probe_failure(ProbeKind::Inverse, &nan).t, Some(0.1));
        let stuck = Health::NotConverged {
            iterations: 16000,
            residual: 1e-3,
            tolerance: 1e-6,
        };
        let f = probe_failure(ProbeKind::Constraint, &stuck);
        assert_eq!((f.probe.as_str(), f.t), ("constraint", None));
        assert!(f.reason.starts_with("not converged"), "{}", f.reason);
    }

    /// The replay section's rule, printed in every report, names the feedback it ran with.
    #[test]
    fn the_replay_rule_names_the_feedback_it_runs_with() {
        let f = REPLAY_FEEDBACK;
        assert!(REPLAY_MOTION_RULE.contains(&format!("omega_n = {} rad/s", f.natural_frequency)));
        assert!(REPLAY_MOTION_RULE.contains(&format!("zeta = {}:", f.damping_ratio)));
        assert!(REPLAY_MOTION_RULE.contains(&format!("+ {REPLAY_FLOOR:e}")));
    }
}
