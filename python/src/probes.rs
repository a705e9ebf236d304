//! `simulate` and `validate`: the rapier2d probes on the model's inputs, through the harness
//! (`sagittal_validation::crosscheck::probe::run_probe`, the code `sagittal simulate` runs), and
//! the cross-validation suite with its report (`run_cases` shard by shard, then `assemble`,
//! as `sagittal validate --shard` and `merge` do — so Ctrl-C is honoured between shards and
//! the report is the one run's).

use numpy::ndarray::{Array1, Array3};
use numpy::prelude::*;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sagittal_model::evaluation::resolve_posture;
use sagittal_model::motion_analysis::link_motions;
use sagittal_model::{LinkMotion, Options};
use sagittal_sim::{Feedback, ProbeKind, ProbeSettings, SimError, MAX_ITERATIONS};
use sagittal_validation::crosscheck::probe::{run_probe, run_tracking_probe, ProbeJson};
use sagittal_validation::crosscheck::suite::{
    assemble, fault_variants, run_cases, SuiteConfig, DEFAULT_CASES, DEFAULT_SEED,
};
use sagittal_validation::report::{document, html, markdown, summary};

use crate::errors::{named, with_posture_hint, Refusal};
use crate::inputs::{check_limit, finite, posture_of, shown};
use crate::motion::MotionArgs;
use crate::pyjson::to_py;
use crate::Call;

/// The CLI's limits (cli/src/limits.rs): rapier steps of a probe run, random cases.
const MAX_PROBE_STEPS: f64 = 1e6;
const MAX_CASES: f64 = 1e5;
/// Shards the suite is run in: Ctrl-C is honoured between two.
const SUITE_SHARDS: u32 = 8;

/// A probe's refusal named as the Python argument (`dt`, `iterations`, `tolerance`, `probe`).
fn from_sim(e: SimError) -> Refusal {
    match e {
        SimError::Invalid {
            field,
            value,
            expected,
        } => Refusal {
            argument: field,
            value,
            expected,
        },
        SimError::Model(e) => with_posture_hint(e),
    }
}

/// The probe and its settings, checked as `sagittal simulate` checks them.
fn settings(
    probe: &str,
    dt: Option<f64>,
    iterations: Option<usize>,
    tolerance: Option<f64>,
) -> Result<(ProbeKind, ProbeSettings), Refusal> {
    let kind: ProbeKind = probe.trim().parse().map_err(from_sim)?;
    let mut s = ProbeSettings::default_for(kind);
    if let Some(dt) = dt {
        s.dt = finite("dt", dt)?;
    }
    if let Some(n) = iterations {
        if kind != ProbeKind::Constraint {
            return Err(Refusal::new(
                "iterations",
                n,
                "no value: only the constraint probe iterates a solver (inverse and replay \
                 have no constraints to iterate on)",
            ));
        }
        check_limit(
            "iterations",
            n,
            "solver iterations",
            n as f64,
            MAX_ITERATIONS as f64,
        )?;
        s.iterations = n;
        s.convergence = None;
    }
    if let Some(tol) = tolerance {
        if kind != ProbeKind::Constraint {
            return Err(Refusal::new(
                "tolerance",
                tol,
                "no value: only the constraint probe iterates to a tolerance",
            ));
        }
        s.convergence = Some(finite("tolerance", tol)?);
    }
    let s = s.validate().map_err(from_sim)?;
    Ok((kind, s))
}

/// The probe's arguments.
pub struct ProbeArgs {
    pub probe: String,
    pub posture: Option<Vec<f64>>,
    pub dt: Option<f64>,
    pub iterations: Option<usize>,
    pub tolerance: Option<f64>,
    pub feed_forward: Option<String>,
    pub natural_frequency: Option<f64>,
    pub damping_ratio: Option<f64>,
}

/// The stabilised replay's feedback, checked as `sagittal simulate` checks it: `None` for any
/// other run; feedback options without `feed_forward="model"` are refused, not ignored.
fn feedback(kind: ProbeKind, args: &ProbeArgs) -> Result<Option<Feedback>, Refusal> {
    let tracking = match args.feed_forward.as_deref().map(str::trim) {
        None | Some("inverse") => false,
        Some("model") => true,
        Some(other) => {
            return Err(Refusal::new(
                "feed_forward",
                format!("'{other}'"),
                "inverse or model",
            ))
        }
    };
    if tracking && kind != ProbeKind::Replay {
        return Err(Refusal::new(
            "feed_forward",
            "model",
            "no value: only the replay probe takes torques",
        ));
    }
    if !tracking {
        for (argument, value) in [
            ("natural_frequency", args.natural_frequency),
            ("damping_ratio", args.damping_ratio),
        ] {
            if let Some(v) = value {
                return Err(Refusal::new(
                    argument,
                    v,
                    "no value without probe replay feed_forward model (the stabilised replay)",
                ));
            }
        }
        return Ok(None);
    }
    let mut f = Feedback::DEFAULT;
    if let Some(v) = args.natural_frequency {
        f.natural_frequency = finite("natural_frequency", v)?;
    }
    if let Some(v) = args.damping_ratio {
        f.damping_ratio = finite("damping_ratio", v)?;
    }
    let f = f.validate().map_err(|e| match e {
        SimError::Invalid {
            field,
            value,
            expected,
        } => Refusal::new(field.replace(' ', "_"), value, expected),
        SimError::Model(e) => with_posture_hint(e),
    })?;
    Ok(Some(f))
}

/// One probe run on a posture or along a motion, its loads as arrays over the instants and
/// its metadata and health as `sagittal simulate --json`'s `probe` object.
pub fn simulate<'py>(
    py: Python<'py>,
    call: &Call,
    args: &ProbeArgs,
    motion: &MotionArgs<'py>,
    load: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let body = &call.body.body;
    let options: Options = call.choices.options;
    let (kind, settings) = settings(&args.probe, args.dt, args.iterations, args.tolerance)?;
    let feedback = feedback(kind, args)?;
    let load = crate::inputs::load(load)?;
    let given_motion = motion.from.is_some()
        || motion.to.is_some()
        || motion.t.is_some()
        || motion.postures.is_some();
    let run = match (&args.posture, given_motion) {
        (Some(_), false) if feedback.is_some() => {
            return Err(Refusal::new(
                "feed_forward",
                "model",
                "a motion (from/to or t and postures): the stabilised replay follows one",
            )
            .into())
        }
        (Some(p), false) => {
            let posture = posture_of("posture", p)?;
            let angles = resolve_posture(body, &posture, &options).map_err(with_posture_hint)?;
            let states = [(0.0, LinkMotion::at_rest(angles))];
            py.detach(|| run_probe(kind, body, load, &states, None, &settings))
                .map_err(from_sim)?
        }
        (None, true) => {
            let built = crate::motion::build(motion)?;
            if kind != ProbeKind::Inverse {
                let steps: f64 = built
                    .times
                    .windows(2)
                    .map(|w| ((w[1] - w[0]) / settings.dt).ceil().max(1.0))
                    .sum();
                check_limit(
                    "dt",
                    shown(settings.dt),
                    "rapier steps over the motion",
                    steps,
                    MAX_PROBE_STEPS,
                )?;
            }
            let states = link_motions(body, &built.motion, &built.times, &options)
                .map_err(with_posture_hint)?;
            let lengths = &body.anthropometry.lengths;
            let m = &built.motion;
            let trajectory =
                |t| m.link_motion(t, options.trunk_split, lengths.pelvis, lengths.torso);
            py.detach(|| match feedback {
                Some(f) => {
                    run_tracking_probe(body, load, &states, &trajectory, &options, f, &settings)
                }
                None => run_probe(kind, body, load, &states, Some(&trajectory), &settings),
            })
            .map_err(from_sim)?
        }
        (Some(_), true) => {
            return Err(Refusal::new(
                "posture",
                "given with a motion",
                "a posture or a motion (from/to or t and postures), not both",
            )
            .into())
        }
        (None, false) => {
            return Err(Refusal::new(
                "posture",
                "none given",
                "a posture, or a motion: from=ANGLES, to=ANGLES with duration or \
                 mean_velocity, or t and postures arrays",
            )
            .into())
        }
    };
    let d = PyDict::new(py);
    let probe = serde_json::to_value(ProbeJson::new(&run)).map_err(crate::errors::other)?;
    d.set_item("probe", to_py(py, &probe)?)?;
    d.set_item("ok", run.loads.is_some())?;
    let Some(loads) = &run.loads else {
        d.set_item(
            "messages",
            vec![format!(
                "the {} probe failed ({}): no loads reported",
                run.metadata.probe,
                run.health.describe()
            )],
        )?;
        return Ok(d);
    };
    let m = loads.len();
    let mut t = Vec::with_capacity(m);
    let mut joints = Vec::with_capacity(21 * m);
    let (mut compression, mut shear) = (Vec::with_capacity(m), Vec::with_capacity(m));
    for l in loads {
        t.push(l.t);
        for j in 0..7 {
            joints.push(l.loads.force[j].x);
            joints.push(l.loads.force[j].y);
            joints.push(l.loads.moment[j]);
        }
        compression.push(l.l5s1.compression);
        shear.push(l.l5s1.shear);
    }
    d.set_item("t", Array1::from_vec(t).into_pyarray(py))?;
    d.set_item(
        "joint_loads",
        Array3::from_shape_vec((m, 7, 3), joints)
            .map_err(crate::errors::other)?
            .into_pyarray(py),
    )?;
    d.set_item(
        "compression",
        Array1::from_vec(compression).into_pyarray(py),
    )?;
    d.set_item("shear", Array1::from_vec(shear).into_pyarray(py))?;
    Ok(d)
}

/// The suite's arguments.
pub struct ValidateArgs {
    pub cases: Option<usize>,
    pub seed: Option<u64>,
    pub thorough: bool,
    pub faults: bool,
    pub inject_fault: Option<String>,
}

/// The cross-validation suite: its report (report.json's document), its two renderings and
/// its terminal summary, and whether it passed.
pub fn validate<'py>(py: Python<'py>, args: &ValidateArgs) -> PyResult<Bound<'py, PyDict>> {
    let cases = args.cases.unwrap_or(DEFAULT_CASES);
    let static_cases = cases as f64 * if args.thorough { 5.0 } else { 1.0 };
    check_limit(
        "cases",
        cases,
        "random static cases (five times cases with thorough)",
        static_cases,
        MAX_CASES,
    )?;
    let model = match &args.inject_fault {
        None => Options::default(),
        Some(name) => fault_variants()
            .into_iter()
            .find(|(n, _)| n == name.trim())
            .map(|(_, o)| o)
            .ok_or_else(|| {
                let names: Vec<String> = fault_variants().into_iter().map(|v| v.0).collect();
                Refusal::new(
                    "inject_fault",
                    format!("'{name}'"),
                    format!("one of {}", names.join(", ")),
                )
            })?,
    };
    let config = SuiteConfig {
        cases,
        seed: args.seed.unwrap_or(DEFAULT_SEED),
        thorough: args.thorough,
        faults: args.faults,
        model,
    };
    let quiet = |_| {};
    let mut all = Vec::new();
    let mut timing: Vec<(String, f64)> = Vec::new();
    for k in 0..SUITE_SHARDS {
        let shard = sagittal_model::critical::Shard::new(k, SUITE_SHARDS).map_err(named)?;
        let mut part_timing = Vec::new();
        let part = py
            .detach(|| run_cases(&config, shard, &mut part_timing, &quiet))
            .map_err(crate::errors::other)?;
        all.extend(part);
        for (name, t) in part_timing {
            match timing.iter_mut().find(|(n, _)| *n == name) {
                Some(entry) => entry.1 += t,
                None => timing.push((name, t)),
            }
        }
        py.check_signals()?;
    }
    let (report, plots) = py
        .detach(|| assemble(&config, all, &mut timing))
        .map_err(crate::errors::other)?;
    let doc = document(&report, &plots);
    let d = PyDict::new(py);
    let json = serde_json::to_value(&report).map_err(crate::errors::other)?;
    // report.json's bytes as `sagittal validate` writes them.
    let mut text = serde_json::to_string_pretty(&report).map_err(crate::errors::other)?;
    text.push('\n');
    d.set_item("report_json", text)?;
    d.set_item("report", to_py(py, &json)?)?;
    d.set_item("pass", report.pass)?;
    d.set_item("markdown", markdown(&doc))?;
    d.set_item("html", html(&doc).map_err(crate::errors::other)?)?;
    d.set_item("summary", summary(&report))?;
    let sections = PyDict::new(py);
    for (name, t) in &timing {
        sections.set_item(name, t)?;
    }
    d.set_item("sections_s", sections)?;
    Ok(d)
}
