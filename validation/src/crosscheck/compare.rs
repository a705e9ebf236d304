//! The comparison layer: one case evaluated by the model and by an engine probe on the same
//! inputs, as [`CaseSeries`] channel values per instant. The model's numbers come from
//! `sagittal_model`, the engine's from `sagittal_sim`; each side's L5/S1 compression is its
//! own (the engine's from its own L5/S1 load and torso orientation). Nothing here computes
//! mechanics.

use rayon::prelude::*;
use sagittal_model::motion_analysis::analyse_states;
use sagittal_model::{Body, LinkMotion, Options};
use sagittal_sim::{
    probe_body_along, probe_constraint_together, replay_body, replay_body_along, track_body_along,
    BodyLoads, ConstraintBodyJob, Feedback, Health, ProbeKind, ProbeMetadata, ProbeReport,
    ProbeSettings,
};

use crate::crosscheck::metrics::{channel_values, CaseSeries, ChannelValues, Quantity};
use crate::crosscheck::strategies::CaseSpec;

/// The model's channel values at each state.
pub fn model_values(
    body: &Body,
    states: &[(f64, LinkMotion)],
    load: f64,
    options: &Options,
) -> anyhow::Result<Vec<ChannelValues>> {
    let analysis = analyse_states(body, states, load, options)?;
    Ok(analysis
        .instants
        .iter()
        .map(|i| {
            channel_values(
                &i.evaluation.loads,
                i.evaluation.l5s1.compression,
                i.evaluation.l5s1.shear,
            )
        })
        .collect())
}

/// An engine probe's outcome on one case.
#[derive(Debug, Clone)]
pub struct ProbeOutcome {
    pub metadata: ProbeMetadata,
    pub health: Health,
    /// `None` exactly when the probe failed.
    pub values: Option<Vec<ChannelValues>>,
}

/// The inverse or constraint probe's channel values at each state, the states sampled from
/// `trajectory` when given (the constraint probe's motor targets between samples then come
/// from it, not from interpolation).
pub fn probe_values(
    kind: ProbeKind,
    body: &Body,
    states: &[(f64, LinkMotion)],
    trajectory: Option<&dyn Fn(f64) -> LinkMotion>,
    load: f64,
    settings: &ProbeSettings,
) -> anyhow::Result<ProbeOutcome> {
    let report = probe_body_along(kind, body, load, states, trajectory, settings)?;
    Ok(outcome(report))
}

/// A probe's report as channel values.
fn outcome(report: ProbeReport<Vec<BodyLoads>>) -> ProbeOutcome {
    let values = report.output.map(|loads| {
        loads
            .iter()
            .map(|l| channel_values(&l.loads, l.l5s1.compression, l.l5s1.shear))
            .collect()
    });
    ProbeOutcome {
        metadata: report.metadata,
        health: report.health,
        values,
    }
}

/// One engine run a section needs: the case as the probe runs it, at the probe's settings.
#[derive(Debug, Clone)]
pub struct EngineRun {
    pub spec: CaseSpec,
    pub settings: ProbeSettings,
}

/// The constraint probe's outcome on each of `runs`, as [`probe_values`] gives it for one:
/// the runs that step alike share a rapier world (`sagittal_sim::constraint::plan_batches`,
/// as many worlds per group as rayon has threads), where rapier solves them in SIMD lanes,
/// and the worlds run in parallel. Each outcome is that of its run alone, bit for bit
/// (`sim/tests/batch.rs`), so batching changes no figure, only the time. `progress` hears
/// (worlds done, worlds) as each world ends.
pub fn constraint_outcomes(
    runs: &[EngineRun],
    progress: &(dyn Fn(usize, usize) + Sync),
) -> anyhow::Result<Vec<ProbeOutcome>> {
    let inputs = runs
        .iter()
        .map(|r| {
            let body = r.spec.body()?;
            let states = r.spec.states(&body)?;
            Ok((body, states))
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    let times: Vec<Vec<f64>> = inputs
        .iter()
        .map(|(_, states)| states.iter().map(|s| s.0).collect())
        .collect();
    let plan: Vec<(&[f64], ProbeSettings)> = times
        .iter()
        .zip(runs)
        .map(|(t, r)| (t.as_slice(), r.settings))
        .collect();
    let mut worlds = sagittal_sim::constraint::plan_batches(&plan, rayon::current_num_threads());
    // The costliest worlds first, one task each, so that the threads end together.
    let cost = |w: &Vec<usize>| -> usize { w.iter().map(|&i| times[i].len()).sum() };
    worlds.sort_by_key(|w| std::cmp::Reverse(cost(w)));
    let ended = std::sync::atomic::AtomicUsize::new(0);
    let done = worlds
        .par_iter()
        .with_max_len(1)
        .map(|world| -> anyhow::Result<Vec<(usize, ProbeOutcome)>> {
            let trajectories = world
                .iter()
                .map(|&i| runs[i].spec.trajectory(&inputs[i].0))
                .collect::<Result<Vec<_>, _>>()?;
            let jobs: Vec<ConstraintBodyJob> = world
                .iter()
                .zip(&trajectories)
                .map(|(&i, trajectory)| ConstraintBodyJob {
                    body: &inputs[i].0,
                    load: runs[i].spec.load,
                    motion: &inputs[i].1,
                    trajectory: trajectory.as_deref(),
                    settings: runs[i].settings,
                })
                .collect();
            let reports = probe_constraint_together(&jobs)?;
            let n = ended.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            progress(n, worlds.len());
            Ok(world
                .iter()
                .zip(reports)
                .map(|(&i, report)| (i, outcome(report)))
                .collect())
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    let mut out: Vec<Option<ProbeOutcome>> = vec![None; runs.len()];
    for (i, o) in done.into_iter().flatten() {
        out[i] = Some(o);
    }
    Ok(out
        .into_iter()
        .map(|o| o.expect("every run in a world"))
        .collect())
}

/// One case, the model (with `options`) against a probe.
#[derive(Debug, Clone)]
pub struct CaseComparison {
    pub probe: ProbeOutcome,
    /// Present when the probe succeeded.
    pub series: Option<CaseSeries>,
    /// rad/s: the largest |ω| of any link over the case, the scale of a first-order error.
    pub peak_omega: f64,
}

/// Runs `spec` through the model (under `options`, which may carry a fault) and the probe.
pub fn compare_case(
    spec: &CaseSpec,
    options: &Options,
    kind: ProbeKind,
    settings: &ProbeSettings,
) -> anyhow::Result<CaseComparison> {
    let body = spec.body()?;
    let states = spec.states(&body)?;
    let model = model_values(&body, &states, spec.load, options)?;
    let trajectory = spec.trajectory(&body)?;
    let probe = probe_values(
        kind,
        &body,
        &states,
        trajectory.as_deref(),
        spec.load,
        settings,
    )?;
    let series = probe.values.clone().map(|engine| CaseSeries {
        t: states.iter().map(|s| s.0).collect(),
        model,
        engine,
        only: None,
    });
    let peak_omega = states
        .iter()
        .flat_map(|(_, m)| m.omega)
        .map(f64::abs)
        .fold(0.0, f64::max);
    Ok(CaseComparison {
        probe,
        series,
        peak_omega,
    })
}

/// The replay round trip with the *model's* joint moments as torques: how far, rad, the
/// engine driven by them strays from the prescribed motion (max over links and instants), or
/// the replay's failure.
pub fn replay_deviation(
    spec: &CaseSpec,
    options: &Options,
    settings: &ProbeSettings,
) -> anyhow::Result<Result<f64, Health>> {
    let body = spec.body()?;
    let states = spec.states(&body)?;
    let r = match spec.trajectory(&body)? {
        // The model's moments at every replay step, so no torque is interpolated between
        // samples; a model error there is a NaN row, which the replay reports as its health.
        Some(f) => {
            let at = |t: f64| {
                analyse_states(&body, &[(t, f(t))], spec.load, options)
                    .map_or([f64::NAN; 7], |a| a.instants[0].evaluation.loads.moment)
            };
            replay_body_along(&body, spec.load, &states, &at, settings)?
        }
        None => {
            let analysis = analyse_states(&body, &states, spec.load, options)?;
            let torques: Vec<[f64; 7]> = analysis
                .instants
                .iter()
                .map(|i| i.evaluation.loads.moment)
                .collect();
            replay_body(&body, spec.load, &states, &torques, settings)?
        }
    };
    Ok(match r.output {
        Some(f) => Ok(f.max_angle_deviation()),
        None => Err(r.health),
    })
}

/// The stabilised replay of a motion case driven by the *model's* joint moments (under
/// `options`, which may carry a fault) at every step, with `feedback` on the prescribed
/// motion: what the engine needed beyond the model's torques to follow the motion.
#[derive(Debug, Clone)]
pub struct ReplayTracking {
    /// The joint moments only: the model's, and the engine's — the model's plus the feedback
    /// torque each instant's state calls for, the torque rapier needed to follow the motion.
    pub series: CaseSeries,
    /// rad: max over links and instants of |θ followed − θ prescribed|.
    pub angle_deviation: f64,
}

/// Runs [`ReplayTracking`] on a motion case at `settings`; `Err(health)` when the replay
/// failed (diverged, non-finite), `Err` outright for a static case or bad input.
pub fn replay_tracking(
    spec: &CaseSpec,
    options: &Options,
    feedback: Feedback,
    settings: &ProbeSettings,
) -> anyhow::Result<Result<ReplayTracking, Health>> {
    let body = spec.body()?;
    let states = spec.states(&body)?;
    let Some(trajectory) = spec.trajectory(&body)? else {
        anyhow::bail!("the replay follows a motion: a static case has none");
    };
    let model = model_values(&body, &states, spec.load, options)?;
    // A model error at some step is a NaN row, which the replay reports as its health.
    let at = |t: f64| {
        analyse_states(&body, &[(t, trajectory(t))], spec.load, options)
            .map_or([f64::NAN; 7], |a| a.instants[0].evaluation.loads.moment)
    };
    let r = track_body_along(
        &body,
        spec.load,
        &states,
        &at,
        &*trajectory,
        feedback,
        settings,
    )?;
    let Some(followed) = r.output else {
        return Ok(Err(r.health));
    };
    let engine = model
        .iter()
        .zip(&followed.feedback_torque)
        .map(|(m, fb)| {
            let mut e = *m;
            for (j, f) in fb.iter().enumerate() {
                e[3 * j + 2] += f;
            }
            e
        })
        .collect();
    Ok(Ok(ReplayTracking {
        series: CaseSeries {
            t: states.iter().map(|s| s.0).collect(),
            model,
            engine,
            only: Some(Quantity::Moment),
        },
        angle_deviation: followed.max_angle_deviation(),
    }))
}

/// The case a sweep runs at refinement `r` of `base_step`, and the probe's dt there: a motion
/// sampled r times as finely (its dt the sampling step), a static case as it is at
/// `base_step / r`.
pub fn refine(spec: &CaseSpec, base_step: f64, r: usize) -> (CaseSpec, f64) {
    match &spec.shape {
        crate::crosscheck::strategies::Shape::Motion {
            from, to, duration, ..
        } => {
            let intervals = ((duration / base_step).round() as usize).max(1);
            let refined = CaseSpec {
                shape: crate::crosscheck::strategies::Shape::Motion {
                    from: *from,
                    to: *to,
                    duration: *duration,
                    samples: r * intervals + 1,
                },
                ..spec.clone()
            };
            // A duration that is a whole number of base steps (to round-off) gets the base
            // step's own fraction as its dt, the same number for every such motion, so that
            // their runs step alike and can share a rapier world (the probe takes each
            // interval's step as this dt: `sagittal_sim::constraint::SNAP`).
            let on_grid = (duration - intervals as f64 * base_step).abs()
                <= sagittal_sim::constraint::SNAP * duration;
            let dt = if on_grid {
                base_step / r as f64
            } else {
                duration / (r * intervals) as f64
            };
            (refined, dt)
        }
        crate::crosscheck::strategies::Shape::Static(_) => (spec.clone(), base_step / r as f64),
    }
}

/// The engine runs a [`dt_sweep`] of `spec` makes, in the order of `refinements`.
pub fn sweep_runs(
    spec: &CaseSpec,
    base_step: f64,
    refinements: &[usize],
    iterations: usize,
) -> Vec<EngineRun> {
    refinements
        .iter()
        .map(|&r| {
            let (refined, dt) = refine(spec, base_step, r);
            EngineRun {
                spec: refined,
                settings: ProbeSettings::fixed(dt, iterations),
            }
        })
        .collect()
}

/// A dt sweep of an integrating probe on a motion: for each refinement r the motion is
/// sampled r times as finely as `base_step` and the probe run at dt equal to that sampling
/// step, so that every step lands on a sample (the motor targets between samples come from the
/// case's trajectory anyway, never interpolated); each run is then compared at the coarsest run's
/// instants only, which all runs share. A static case is run once per refinement at
/// `base_step / r`. The model runs under `model_options` (the case's, or with a fault).
/// Returns (dt, series) per refinement, in the order given. `engine`: the probe's outcomes
/// already run ([`constraint_outcomes`] on [`sweep_runs`], one per refinement in order), or
/// `None` to run the probe here.
pub fn dt_sweep(
    spec: &CaseSpec,
    model_options: &Options,
    kind: ProbeKind,
    base_step: f64,
    refinements: &[usize],
    iterations: usize,
    engine: Option<&[ProbeOutcome]>,
) -> anyhow::Result<Vec<(f64, Result<CaseSeries, Health>)>> {
    let body = spec.body()?;
    // The refinements run in parallel: the finest costs as much as the others together, so a
    // section of few cases keeps both cores busy; collected in the order given, the figures do
    // not depend on scheduling.
    let runs = sweep_runs(spec, base_step, refinements, iterations);
    runs.par_iter()
        .zip(refinements)
        .enumerate()
        .map(|(n, (run, &r))| {
            let states = run.spec.states(&body)?;
            let model = model_values(&body, &states, spec.load, model_options)?;
            let probe = match engine {
                Some(outcomes) => outcomes[n].clone(),
                None => {
                    let trajectory = run.spec.trajectory(&body)?;
                    probe_values(
                        kind,
                        &body,
                        &states,
                        trajectory.as_deref(),
                        spec.load,
                        &run.settings,
                    )?
                }
            };
            let series = match probe.values {
                None => Err(probe.health),
                Some(engine) => {
                    let every = if spec.is_static() { 1 } else { r };
                    let pick = |i: &usize| i.is_multiple_of(every);
                    Ok(CaseSeries {
                        t: states
                            .iter()
                            .map(|s| s.0)
                            .enumerate()
                            .filter(|(i, _)| pick(i))
                            .map(|x| x.1)
                            .collect(),
                        model: model
                            .iter()
                            .enumerate()
                            .filter(|(i, _)| pick(i))
                            .map(|x| *x.1)
                            .collect(),
                        engine: engine
                            .iter()
                            .enumerate()
                            .filter(|(i, _)| pick(i))
                            .map(|x| *x.1)
                            .collect(),
                        only: None,
                    })
                }
            };
            Ok((run.settings.dt, series))
        })
        .collect()
}
