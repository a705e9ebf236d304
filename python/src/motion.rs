//! `dynamic` and `max_load_dynamic` (menu options 1 and 2): a motion from the CLI's forms —
//! `from`/`to` with `duration` or `mean_velocity`, or sampled postures (`t` and `postures`
//! arrays, as a motion file's rows) fitted by `motion_fit` — evaluated by the model at the
//! printed instants (`motion_analysis::analyse`), with the peak and the safe loads searched
//! over the whole motion (`summarise_continuous`), as `sagittal dynamic` and `max-load
//! --dynamic` do. Numpy arrays over the instants; the whole-motion figures under the JSON
//! document's keys.

use numpy::ndarray::{Array1, Array3};
use numpy::prelude::*;
use numpy::{PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sagittal_model::motion::{Motion, MotionFit, PostureSample, Sampling};
use sagittal_model::motion_analysis::analyse;
use sagittal_model::motion_analysis::continuous::{summarise_continuous, ContinuousSummary};
use sagittal_model::{Field, Limiter, MaxLoad, Posture};

use crate::errors::{named, with_posture_hint, Refusal};
use crate::inputs::{check_angle, check_limit, finite, posture_of, shown};
use crate::Call;

/// The CLI's limits on a motion (cli/src/limits.rs): instants printed, samples given, the
/// movement time, the spacing of sampled postures.
const MAX_INSTANTS: f64 = 1e5;
const MAX_MOTION_ROWS: usize = 100_000;
const DURATION_RANGE_S: (f64, f64) = (1e-3, 1e4);
const MIN_SAMPLE_SPACING_S: f64 = 1e-6;
/// The instants printed for a from–to motion when neither `samples` nor `step` is given.
const DEFAULT_SAMPLES: usize = 5;

/// The motion's arguments, as the Python call gave them.
pub struct MotionArgs<'py> {
    pub from: Option<Vec<f64>>,
    pub to: Option<Vec<f64>>,
    pub duration: Option<f64>,
    pub mean_velocity: Option<f64>,
    pub t: Option<PyReadonlyArray1<'py, f64>>,
    pub postures: Option<PyReadonlyArray2<'py, f64>>,
    pub motion_fit: String,
    pub smoothing: Option<f64>,
    pub samples: Option<usize>,
    pub step: Option<f64>,
}

fn check_duration(
    argument: &str,
    value: impl std::fmt::Display,
    duration: f64,
) -> Result<(), Refusal> {
    let (low, high) = DURATION_RANGE_S;
    if (low..=high).contains(&duration) {
        return Ok(());
    }
    Err(Refusal::new(
        argument,
        value,
        format!("a movement time from {low} s to {high:.0} s (this gives {duration:.3e} s)"),
    ))
}

/// The motion, its form, its fit's residual and the instants to print.
pub(crate) struct Built {
    pub motion: Motion,
    pub form: &'static str,
    pub residual: Option<sagittal_model::motion::FitResidual>,
    pub times: Vec<f64>,
}

pub(crate) fn build(args: &MotionArgs) -> Result<Built, Refusal> {
    let fit_name = args.motion_fit.as_str();
    let spline = match fit_name.trim() {
        "slote-stone" => false,
        "spline" => true,
        other => {
            return Err(Refusal::new(
                "motion_fit",
                format!("'{other}'"),
                "one of slote-stone, spline",
            ))
        }
    };
    if let Some(p) = args.smoothing {
        if !spline {
            return Err(Refusal::new(
                "smoothing",
                format!("'{p}'"),
                "no smoothing without motion_fit spline (the Slote–Stone fit has none)",
            ));
        }
    }
    let sampled = args.t.is_some() || args.postures.is_some();
    if spline && !sampled {
        return Err(Refusal::new(
            "motion_fit",
            "spline",
            "a fit of sampled postures only: t and postures with it",
        ));
    }
    let mut own_times = None;
    let (motion, form, residual) = match (&args.from, &args.to, sampled) {
        (Some(from), Some(to), false) => {
            let from = posture_of("from", from)?;
            let to = posture_of("to", to)?;
            let motion = match (args.duration, args.mean_velocity) {
                (Some(d), None) => {
                    let d = finite("duration", d)?;
                    check_duration("duration", shown(d), d)?;
                    Motion::slote_stone(&from, &to, d).map_err(named)?
                }
                (None, Some(v)) => {
                    let v = finite("mean_velocity", v)?;
                    let motion = Motion::with_mean_trunk_velocity(&from, &to, v).map_err(|e| {
                        match e.field {
                            Field::Duration => check_duration(
                                "mean_velocity",
                                shown(v),
                                e.value.parse().unwrap_or(f64::INFINITY),
                            )
                            .err()
                            .unwrap_or_else(|| named(e)),
                            _ => named(e),
                        }
                    })?;
                    check_duration("mean_velocity", shown(v), motion.duration())?;
                    motion
                }
                _ => {
                    return Err(Refusal::new(
                        "from/to",
                        "no movement time",
                        "duration=SECONDS or mean_velocity=DEG_PER_S",
                    ))
                }
            };
            (motion, "from-to", None)
        }
        (None, None, true) => {
            if args.duration.is_some() || args.mean_velocity.is_some() {
                return Err(Refusal::new(
                    "t",
                    "sampled postures",
                    "no duration or mean_velocity with sampled postures (their times set the duration)",
                ));
            }
            let (Some(t), Some(p)) = (&args.t, &args.postures) else {
                return Err(Refusal::new(
                    if args.t.is_none() { "t" } else { "postures" },
                    "nothing",
                    "both t (M times, s) and postures (M × 6 angles, degrees)",
                ));
            };
            let samples = samples_of(t, p)?;
            own_times = Some(samples.iter().map(|s| s.t).collect::<Vec<f64>>());
            let span = samples[samples.len() - 1].t - samples[0].t;
            check_duration("t", format!("samples over {} s", shown(span)), span)?;
            let fit = if spline {
                MotionFit::Spline {
                    smoothing: args.smoothing.map(|s| finite("smoothing", s)).transpose()?,
                }
            } else {
                MotionFit::SloteStone
            };
            let (motion, residual) = Motion::fit(&samples, fit).map_err(named)?;
            (motion, "samples", Some(residual))
        }
        _ => {
            return Err(Refusal::new(
                "motion",
                "none given",
                "from=ANGLES, to=ANGLES with duration or mean_velocity, or t and postures arrays",
            ))
        }
    };
    let sampling = match (args.samples, args.step) {
        (Some(n), None) => {
            check_limit("samples", n, "instants", n as f64, MAX_INSTANTS)?;
            Sampling::Samples(n)
        }
        (None, Some(dt)) => {
            let dt = finite("step", dt)?;
            if dt > 0.0 {
                let instants = (motion.duration() / dt).ceil() + 1.0;
                check_limit("step", shown(dt), "instants", instants, MAX_INSTANTS)?;
            }
            Sampling::Step(dt)
        }
        (Some(_), Some(_)) => {
            return Err(Refusal::new(
                "samples",
                "given with step",
                "samples or step, not both",
            ))
        }
        (None, None) => Sampling::Samples(DEFAULT_SAMPLES),
    };
    let times = match own_times {
        Some(times) if args.samples.is_none() && args.step.is_none() => times,
        _ => motion.sample_times(sampling).map_err(named)?,
    };
    Ok(Built {
        motion,
        form,
        residual,
        times,
    })
}

/// Sampled postures from the `t` (M) and `postures` (M × 6) arrays, checked as the CLI checks
/// a motion file's rows: finite, within two turns, at least two, each at least 1 µs after the
/// one before, at most 100,000.
fn samples_of(
    t: &PyReadonlyArray1<'_, f64>,
    p: &PyReadonlyArray2<'_, f64>,
) -> Result<Vec<PostureSample>, Refusal> {
    let t = t.as_array();
    let p = p.as_array();
    if p.ncols() != 6 || p.nrows() != t.len() {
        return Err(Refusal::new(
            "postures",
            format!("an array of shape ({}, {})", p.nrows(), p.ncols()),
            format!(
                "an array of shape ({}, 6), one row of theta1, theta2, theta8, theta5, theta6, theta7 per time",
                t.len()
            ),
        ));
    }
    if t.len() > MAX_MOTION_ROWS {
        return Err(Refusal::new(
            "t",
            format!("{} samples", t.len()),
            format!("at most {MAX_MOTION_ROWS} samples"),
        ));
    }
    let mut samples = Vec::with_capacity(t.len());
    for (i, (ti, row)) in t.iter().zip(p.rows()).enumerate() {
        if !ti.is_finite() {
            return Err(Refusal::new(format!("t[{i}]"), ti, "a finite number"));
        }
        let mut values = [0.0; 6];
        for (k, v) in row.iter().enumerate() {
            let at = format!("postures[{i}] {}", Posture::NAMES[k]);
            if !v.is_finite() {
                return Err(Refusal::new(at, v, "a finite number"));
            }
            check_angle(&at, *v)?;
            values[k] = *v;
        }
        let posture = Posture::from_array(values).map_err(named)?;
        samples.push(PostureSample { t: *ti, posture });
    }
    if samples.len() < 2 {
        return Err(Refusal::new(
            "t",
            format!("{} sample(s)", samples.len()),
            "at least two postures",
        ));
    }
    for (i, pair) in samples.windows(2).enumerate() {
        if pair[1].t - pair[0].t < MIN_SAMPLE_SPACING_S {
            return Err(Refusal::new(
                format!("t[{}]", i + 1),
                shown(pair[1].t),
                format!(
                    "a time at least {MIN_SAMPLE_SPACING_S} s after the previous sample's {} s",
                    shown(pair[0].t)
                ),
            ));
        }
    }
    Ok(samples)
}

fn limiter(l: Option<Limiter>) -> Option<&'static str> {
    l.map(|l| match l {
        Limiter::Compression => "compression",
        Limiter::Shear => "shear",
    })
}

fn found_by<'py>(py: Python<'py>, s: &ContinuousSummary) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("dense_instants", s.method.dense_instants)?;
    d.set_item("tolerance", s.method.tolerance)?;
    d.set_item("brackets", s.method.brackets)?;
    d.set_item("evaluations", s.method.evaluations)?;
    d.set_item("description", s.method.describe())?;
    Ok(d)
}

/// The model along the motion `args` gives; with `max_load`, at the largest load safe over
/// the whole motion, which the result states.
pub fn run<'py>(
    py: Python<'py>,
    call: &Call,
    args: &MotionArgs<'py>,
    load: f64,
    max_load: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let options = call.choices.options;
    let body = &call.body.body;
    let given_load = crate::inputs::load(load)?;
    let built = build(args)?;
    let (analysis, search, safe) = py.detach(|| -> Result<_, Refusal> {
        let mut analysis = analyse(body, &built.motion, &built.times, given_load, &options)
            .map_err(with_posture_hint)?;
        let mut search =
            summarise_continuous(body, &built.motion, given_load, &options).map_err(named)?;
        let mut safe = None;
        if max_load {
            let first = search;
            let interval = first.safe_loads;
            let at = match interval.max_load() {
                MaxLoad::Largest(w) => w,
                _ => interval.smallest_above_zero().unwrap_or(0.0),
            };
            analysis = analyse(body, &built.motion, &built.times, at, &options).map_err(named)?;
            search = summarise_continuous(body, &built.motion, at, &options).map_err(named)?;
            safe = Some(first);
        }
        Ok((analysis, search, safe))
    })?;
    let m = analysis.instants.len();
    let mut t = Vec::with_capacity(m);
    let mut joints = Vec::with_capacity(21 * m);
    let (mut compression, mut shear) = (Vec::with_capacity(m), Vec::with_capacity(m));
    for i in &analysis.instants {
        t.push(i.t);
        for j in 0..7 {
            joints.push(i.evaluation.loads.force[j].x);
            joints.push(i.evaluation.loads.force[j].y);
            joints.push(i.evaluation.loads.moment[j]);
        }
        compression.push(i.evaluation.l5s1.compression);
        shear.push(i.evaluation.l5s1.shear);
    }
    let d = PyDict::new(py);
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
    d.set_item("load", analysis.instants[0].evaluation.load)?;
    let motion = PyDict::new(py);
    motion.set_item("form", built.form)?;
    motion.set_item("fit", built.motion.fitted_by().map(|f| f.name()))?;
    motion.set_item("start_time", built.motion.start_time())?;
    motion.set_item("duration", built.motion.duration())?;
    motion.set_item("residual_rms", built.residual.map(|r| r.rms.to_vec()))?;
    motion.set_item("residual_max", built.residual.map(|r| r.max.to_vec()))?;
    d.set_item("motion", motion)?;
    let peak = PyDict::new(py);
    peak.set_item("t", search.peak.t)?;
    peak.set_item("compression", search.peak.value)?;
    let limit = analysis.instants[0].evaluation.l5s1.limit;
    d.set_item("limit", limit)?;
    peak.set_item("within_limit", search.peak.value <= limit)?;
    peak.set_item("found_by", found_by(py, &search)?)?;
    d.set_item("peak", peak)?;
    if let Some(first) = safe {
        let interval = first.safe_loads;
        let (value, status) = match interval.max_load() {
            MaxLoad::Largest(w) => (Some(w), "limited"),
            MaxLoad::Unlimited => (None, "unlimited"),
            MaxLoad::NoneSafe => (None, "none"),
        };
        d.set_item("max_load", value)?;
        d.set_item("max_load_status", status)?;
        d.set_item("min_safe_load", interval.smallest_above_zero())?;
        d.set_item("max_load_limited_by", limiter(first.safe_load_limited_by))?;
        let s = PyDict::new(py);
        s.set_item("limited_at_t", first.safe_load_limited_at.t)?;
        s.set_item("found_by", found_by(py, &first)?)?;
        d.set_item("max_load_search", s)?;
    }
    Ok(d)
}
