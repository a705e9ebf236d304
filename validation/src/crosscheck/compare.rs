//! The comparison layer: one case evaluated by the model and by an engine probe on the same
//! inputs, as [`CaseSeries`] channel values per instant. The model's numbers come from
//! `sagittal_model`, the engine's from `sagittal_sim`; the L5/S1 compression of both goes
//! through the model's one muscle rule. Nothing here computes mechanics.

use sagittal_model::motion_analysis::analyse_states;
use sagittal_model::{Body, LinkMotion, Options};
use sagittal_sim::{
    l5s1_from_loads, probe_body_along, replay_body, replay_body_along, Health, ProbeKind,
    ProbeMetadata, ProbeSettings,
};

use crate::crosscheck::metrics::{channel_values, CaseSeries, ChannelValues};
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
        .map(|i| channel_values(&i.evaluation.loads, i.evaluation.l5s1.compression))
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
    options: &Options,
    settings: &ProbeSettings,
) -> anyhow::Result<ProbeOutcome> {
    let limit = options.limit.newtons(body.anthropometry.sex);
    let report = probe_body_along(kind, body, load, states, trajectory, settings)?;
    let values = report.output.map(|loads| {
        loads
            .iter()
            .zip(states)
            .map(|(l, (_, m))| {
                channel_values(&l.loads, l5s1_from_loads(&l.loads, m, limit).compression)
            })
            .collect()
    });
    Ok(ProbeOutcome {
        metadata: report.metadata,
        health: report.health,
        values,
    })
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
        &spec.options(),
        settings,
    )?;
    let series = probe.values.clone().map(|engine| CaseSeries {
        t: states.iter().map(|s| s.0).collect(),
        model,
        engine,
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

/// A dt sweep of an integrating probe on a motion: for each refinement r the motion is
/// sampled r times as finely as `base_step` and the probe run at dt equal to that sampling
/// step, so that every step lands on a sample (the motor targets between samples come from the
/// case's trajectory anyway, never interpolated); each run is then compared at the coarsest run's
/// instants only, which all runs share. A static case is run once per refinement at
/// `base_step / r`. The model runs under `model_options` (the case's, or with a fault).
/// Returns (dt, series) per refinement, in the order given.
pub fn dt_sweep(
    spec: &CaseSpec,
    model_options: &Options,
    kind: ProbeKind,
    base_step: f64,
    refinements: &[usize],
    iterations: usize,
) -> anyhow::Result<Vec<(f64, Result<CaseSeries, Health>)>> {
    let body = spec.body()?;
    let options = spec.options();
    refinements
        .iter()
        .map(|&r| {
            let (refined, dt) = match &spec.shape {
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
                    (refined, duration / (r * intervals) as f64)
                }
                crate::crosscheck::strategies::Shape::Static(_) => {
                    (spec.clone(), base_step / r as f64)
                }
            };
            let states = refined.states(&body)?;
            let settings = ProbeSettings { dt, iterations };
            let model = model_values(&body, &states, spec.load, model_options)?;
            let trajectory = refined.trajectory(&body)?;
            let probe = probe_values(
                kind,
                &body,
                &states,
                trajectory.as_deref(),
                spec.load,
                &options,
                &settings,
            )?;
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
                    })
                }
            };
            Ok((dt, series))
        })
        .collect()
}
