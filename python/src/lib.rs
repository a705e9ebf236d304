//! `sagittal._sagittal`, the native half of the `sagittal` Python package (python/sagittal/
//! wraps it): the model, the rapier probes and the harness bound with PyO3. It binds the
//! library crates only — never the CLI — and takes every figure from them: the JSON
//! documents from the harness's document builders (the code `sagittal … --json` prints), the
//! arrays from the model's own evaluations. Every call checks its inputs as the CLI does and
//! raises `InputError` with the CLI's message (`errors`); no panic crosses into Python
//! (`errors::guarded`); long calls release the GIL and check for Ctrl-C between chunks.

mod batch;
mod critical_search;
mod errors;
mod inputs;
mod motion;
mod probes;
mod pyjson;
mod static_case;

use numpy::{PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sagittal_model::niosh::Task;
use sagittal_validation::cases::StaticCommand;

use crate::errors::{guarded, Refusal};
use crate::inputs::{Choices, NameOrNumber, PyBody};

/// The keyword arguments every case call takes, parsed once: the body (given, or built from
/// the body's own keywords), the evaluation options and the NIOSH task.
pub(crate) struct Call {
    pub body: PyBody,
    pub choices: Choices,
    /// The NIOSH task (the case documents' `niosh` block).
    pub task: Task,
}

/// The body's keywords, which a call passes to `Body(...)` when it is given no `body`.
const BODY_KEYS: [&str; 10] = [
    "sex",
    "percentile",
    "anthropometry",
    "weight",
    "stature",
    "lengths",
    "mass_residual",
    "trunk_mass_split",
    "gyration",
    "pelvis_length",
];

/// The options' keywords beyond the body's, with the CLI's defaults.
const OPTION_KEYS: [&str; 11] = [
    "trunk_split",
    "formulation",
    "limit",
    "shear_limit",
    "safe_load_by",
    "hold",
    "load_rule",
    "allow_any_posture",
    "frequency",
    "work_duration",
    "coupling",
];

/// The value of `key` in `kw` (removed), or `default`.
fn take<'py, T: for<'a> FromPyObject<'a, 'py>>(
    kw: &Bound<'py, PyDict>,
    key: &str,
    default: T,
) -> PyResult<T> {
    match kw.get_item(key)? {
        None => Ok(default),
        Some(v) => {
            kw.del_item(key)?;
            v.extract::<T>().map_err(|e| {
                let e: PyErr = e.into();
                let value = v.repr().map(|r| r.to_string()).unwrap_or_default();
                Refusal::new(key, value, format!("{}", e.value(kw.py()))).into()
            })
        }
    }
}

impl Call {
    /// Parses `kwargs`; `extra` names the keywords the caller itself takes (left in place).
    pub fn parse<'py>(
        py: Python<'py>,
        body: Option<PyBody>,
        kwargs: Option<&Bound<'py, PyDict>>,
        extra: &[&str],
    ) -> PyResult<Call> {
        let kw = match kwargs {
            Some(k) => k.copy()?,
            None => PyDict::new(py),
        };
        for (k, _) in kw.iter() {
            let k: String = k.extract()?;
            if !BODY_KEYS.contains(&k.as_str())
                && !OPTION_KEYS.contains(&k.as_str())
                && !extra.contains(&k.as_str())
            {
                return Err(pyo3::exceptions::PyTypeError::new_err(format!(
                    "unexpected keyword argument '{k}'"
                )));
            }
        }
        let body_kw = PyDict::new(py);
        for key in BODY_KEYS {
            if let Some(v) = kw.get_item(key)? {
                body_kw.set_item(key, v)?;
                kw.del_item(key)?;
            }
        }
        let body = match body {
            Some(b) => {
                if let Some((k, _)) = body_kw.iter().next() {
                    let k: String = k.extract()?;
                    return Err(Refusal::new(
                        k,
                        "a value beside body=",
                        "the body's keywords in Body(...) or in the call, not both",
                    )
                    .into());
                }
                b
            }
            None => py
                .get_type::<PyBody>()
                .call((), Some(&body_kw))?
                .extract::<PyBody>()?,
        };
        let choices = inputs::choices(
            &take::<String>(&kw, "trunk_split", "rigid".into())?,
            &take::<String>(&kw, "formulation", "newton-euler".into())?,
            take(&kw, "limit", NameOrNumber::Name("chaffin".into()))?,
            take(&kw, "shear_limit", NameOrNumber::Name("occasional".into()))?,
            &take::<String>(&kw, "safe_load_by", "compression".into())?,
            &take::<String>(&kw, "hold", "front".into())?,
            take::<Option<String>>(&kw, "load_rule", None)?.as_deref(),
            take(&kw, "allow_any_posture", false)?,
        )?;
        let task = inputs::niosh_task(
            take(&kw, "frequency", 0.2)?,
            &take::<String>(&kw, "work_duration", "short".into())?,
            &take::<String>(&kw, "coupling", "good".into())?,
        )?;
        Ok(Call {
            body,
            choices,
            task,
        })
    }
}

/// Menu option 3: the stress on L5/S1 and every joint load in a static posture, as
/// `sagittal static --json`'s document. Wrapped by `sagittal.static`.
#[pyfunction]
#[pyo3(name = "static", signature = (posture, load=0.0, body=None, **options))]
fn static_<'py>(
    py: Python<'py>,
    posture: Vec<f64>,
    load: f64,
    body: Option<PyBody>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    guarded(|| {
        let call = Call::parse(py, body, options, &[])?;
        static_case::run(py, &call, &posture, load, StaticCommand::Static)
    })
}

/// Menu option 4: the largest safe load in a static posture and the joint loads with it in
/// the hands, as `sagittal max-load --json`'s document. Wrapped by `sagittal.max_load`.
#[pyfunction]
#[pyo3(signature = (posture, body=None, **options))]
fn max_load<'py>(
    py: Python<'py>,
    posture: Vec<f64>,
    body: Option<PyBody>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    guarded(|| {
        let call = Call::parse(py, body, options, &[])?;
        static_case::run(py, &call, &posture, 0.0, StaticCommand::MaxLoad)
    })
}

/// The static model at every row of `postures` (N × 6 float64, degrees) with `loads` (N
/// float64, N): a dict of arrays — `joint_loads` (N × 7 × 3: each joint's Fx, Fy, M, ankle to
/// wrist), `compression`, `shear` (N), `max_load` (N; +inf where every load is safe, -inf
/// where none is) and `min_safe_load` (N). Wrapped by `sagittal.static_many`.
#[pyfunction]
#[pyo3(signature = (postures, loads, body=None, **options))]
fn static_many<'py>(
    py: Python<'py>,
    postures: PyReadonlyArray2<'py, f64>,
    loads: PyReadonlyArray1<'py, f64>,
    body: Option<PyBody>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    guarded(|| {
        let call = Call::parse(py, body, options, &[])?;
        batch::static_many(py, &call.body.body, &call.choices.options, postures, loads)
    })
}

/// The motion's keywords, which `dynamic` and `max_load_dynamic` take beside the options.
const MOTION_KEYS: [&str; 0] = [];

#[allow(clippy::too_many_arguments)]
fn dynamic_call<'py>(
    py: Python<'py>,
    max_load: bool,
    from: Option<Vec<f64>>,
    to: Option<Vec<f64>>,
    duration: Option<f64>,
    mean_velocity: Option<f64>,
    t: Option<PyReadonlyArray1<'py, f64>>,
    postures: Option<PyReadonlyArray2<'py, f64>>,
    motion_fit: String,
    smoothing: Option<f64>,
    samples: Option<usize>,
    step: Option<f64>,
    load: f64,
    body: Option<PyBody>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    guarded(|| {
        let call = Call::parse(py, body, options, &MOTION_KEYS)?;
        let args = motion::MotionArgs {
            from,
            to,
            duration,
            mean_velocity,
            t,
            postures,
            motion_fit,
            smoothing,
            samples,
            step,
        };
        motion::run(py, &call, &args, load, max_load)
    })
}

/// Menu option 1: the model along a motion. Wrapped by `sagittal.dynamic`.
#[pyfunction]
#[pyo3(signature = (*, from_=None, to=None, duration=None, mean_velocity=None, t=None,
    postures=None, motion_fit="slote-stone".to_string(), smoothing=None, samples=None,
    step=None, load=0.0, body=None, **options))]
#[allow(clippy::too_many_arguments)]
fn dynamic<'py>(
    py: Python<'py>,
    from_: Option<Vec<f64>>,
    to: Option<Vec<f64>>,
    duration: Option<f64>,
    mean_velocity: Option<f64>,
    t: Option<PyReadonlyArray1<'py, f64>>,
    postures: Option<PyReadonlyArray2<'py, f64>>,
    motion_fit: String,
    smoothing: Option<f64>,
    samples: Option<usize>,
    step: Option<f64>,
    load: f64,
    body: Option<PyBody>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    dynamic_call(
        py,
        false,
        from_,
        to,
        duration,
        mean_velocity,
        t,
        postures,
        motion_fit,
        smoothing,
        samples,
        step,
        load,
        body,
        options,
    )
}

/// Menu option 2: the largest load safe over the whole motion, and the model along the
/// motion with it in the hands. Wrapped by `sagittal.max_load_dynamic`.
#[pyfunction]
#[pyo3(signature = (*, from_=None, to=None, duration=None, mean_velocity=None, t=None,
    postures=None, motion_fit="slote-stone".to_string(), smoothing=None, samples=None,
    step=None, body=None, **options))]
#[allow(clippy::too_many_arguments)]
fn max_load_dynamic<'py>(
    py: Python<'py>,
    from_: Option<Vec<f64>>,
    to: Option<Vec<f64>>,
    duration: Option<f64>,
    mean_velocity: Option<f64>,
    t: Option<PyReadonlyArray1<'py, f64>>,
    postures: Option<PyReadonlyArray2<'py, f64>>,
    motion_fit: String,
    smoothing: Option<f64>,
    samples: Option<usize>,
    step: Option<f64>,
    body: Option<PyBody>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    dynamic_call(
        py,
        true,
        from_,
        to,
        duration,
        mean_velocity,
        t,
        postures,
        motion_fit,
        smoothing,
        samples,
        step,
        0.0,
        body,
        options,
    )
}

/// Menu option 5: the critical postures of a lifting range. Wrapped by `sagittal.critical`.
#[pyfunction]
#[pyo3(signature = (range, *, step=vec![5.0], band=0.05, load=None, clearance="lateral-arms".to_string(),
    critical_cap=None, exhaustive=false, body=None, **options))]
#[allow(clippy::too_many_arguments)]
fn critical<'py>(
    py: Python<'py>,
    range: String,
    step: Vec<f64>,
    band: f64,
    load: Option<f64>,
    clearance: String,
    critical_cap: Option<usize>,
    exhaustive: bool,
    body: Option<PyBody>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    guarded(|| {
        let call = Call::parse(py, body, options, &[])?;
        let args = critical_search::CriticalArgs {
            range,
            step,
            band,
            load,
            clearance,
            critical_cap,
            exhaustive,
        };
        critical_search::run(py, &call, &args)
    })
}

/// The rapier2d probes on a posture or a motion. Wrapped by `sagittal.simulate`.
#[pyfunction]
#[pyo3(signature = (*, probe="inverse".to_string(), posture=None, from_=None, to=None,
    duration=None, mean_velocity=None, t=None, postures=None,
    motion_fit="slote-stone".to_string(), smoothing=None, samples=None, step=None, load=0.0,
    dt=None, iterations=None, tolerance=None, feed_forward=None, natural_frequency=None,
    damping_ratio=None, body=None, **options))]
#[allow(clippy::too_many_arguments)]
fn simulate<'py>(
    py: Python<'py>,
    probe: String,
    posture: Option<Vec<f64>>,
    from_: Option<Vec<f64>>,
    to: Option<Vec<f64>>,
    duration: Option<f64>,
    mean_velocity: Option<f64>,
    t: Option<PyReadonlyArray1<'py, f64>>,
    postures: Option<PyReadonlyArray2<'py, f64>>,
    motion_fit: String,
    smoothing: Option<f64>,
    samples: Option<usize>,
    step: Option<f64>,
    load: f64,
    dt: Option<f64>,
    iterations: Option<usize>,
    tolerance: Option<f64>,
    feed_forward: Option<String>,
    natural_frequency: Option<f64>,
    damping_ratio: Option<f64>,
    body: Option<PyBody>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    guarded(|| {
        let call = Call::parse(py, body, options, &[])?;
        let motion = motion::MotionArgs {
            from: from_,
            to,
            duration,
            mean_velocity,
            t,
            postures,
            motion_fit,
            smoothing,
            samples,
            step,
        };
        let args = probes::ProbeArgs {
            probe,
            posture,
            dt,
            iterations,
            tolerance,
            feed_forward,
            natural_frequency,
            damping_ratio,
        };
        probes::simulate(py, &call, &args, &motion, load)
    })
}

/// The cross-validation suite and its discrepancy report. Wrapped by `sagittal.validate`.
#[pyfunction]
#[pyo3(signature = (*, cases=None, seed=None, thorough=false, faults=false, inject_fault=None))]
fn validate<'py>(
    py: Python<'py>,
    cases: Option<usize>,
    seed: Option<u64>,
    thorough: bool,
    faults: bool,
    inject_fault: Option<String>,
) -> PyResult<Bound<'py, PyDict>> {
    guarded(|| {
        let args = probes::ValidateArgs {
            cases,
            seed,
            thorough,
            faults,
            inject_fault,
        };
        probes::validate(py, &args)
    })
}

/// Raises a panic, for the test that no panic crosses into Python as one.
#[pyfunction]
fn _panic_for_test() -> PyResult<()> {
    guarded(|| panic!("a panic raised on purpose by _panic_for_test"))
}

#[pymodule]
fn _sagittal(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyBody>()?;
    m.add("InputError", m.py().get_type::<errors::InputError>())?;
    m.add("InternalError", m.py().get_type::<errors::InternalError>())?;
    m.add_function(wrap_pyfunction!(static_, m)?)?;
    m.add_function(wrap_pyfunction!(max_load, m)?)?;
    m.add_function(wrap_pyfunction!(static_many, m)?)?;
    m.add_function(wrap_pyfunction!(dynamic, m)?)?;
    m.add_function(wrap_pyfunction!(max_load_dynamic, m)?)?;
    m.add_function(wrap_pyfunction!(critical, m)?)?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(validate, m)?)?;
    m.add_function(wrap_pyfunction!(_panic_for_test, m)?)?;
    Ok(())
}
