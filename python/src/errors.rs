//! The package's two exceptions and the one table from what the model refuses to the Python
//! argument that gave it. `InputError` (a `ValueError`) carries the CLI's one-line message with
//! each option named as Python names the argument: the option without its dashes, its hyphens
//! written as underscores (`--pelvis-length` → `pelvis_length`, `--posture theta1` →
//! `posture theta1`), the value and the expectation unchanged — the model's own
//! `expected` text, never rewritten (python/tests/test_errors.py holds the two to each other
//! against the binary's stderr). `InternalError` (a `RuntimeError`) is a bug: a panic caught at
//! the boundary, so that none crosses into Python.

use std::panic::{catch_unwind, AssertUnwindSafe};

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use sagittal_model::anthropometry::LinkLengths;
use sagittal_model::{Field, ModelError, Posture};

pyo3::create_exception!(
    _sagittal,
    InputError,
    PyValueError,
    "An input sagittal refuses: the argument, the value and what was expected, on one line \
     (the command line's message, its options named as the Python arguments are). The parts \
     are the attributes `argument`, `value` and `expected`."
);

pyo3::create_exception!(
    _sagittal,
    InternalError,
    PyRuntimeError,
    "A bug in sagittal (a panic caught before it reached Python): please report it with the \
     call that raised it."
);

/// An input refused, as the user gave it.
#[derive(Debug, Clone, PartialEq)]
pub struct Refusal {
    pub argument: String,
    pub value: String,
    pub expected: String,
}

impl Refusal {
    pub fn new(
        argument: impl Into<String>,
        value: impl std::fmt::Display,
        expected: impl Into<String>,
    ) -> Self {
        Refusal {
            argument: argument.into(),
            value: value.to_string(),
            expected: expected.into(),
        }
    }

    /// The message, as the CLI's `InputError` writes its line.
    pub fn message(&self) -> String {
        format!(
            "invalid {}: got {}, expected {}",
            self.argument, self.value, self.expected
        )
    }
}

impl From<Refusal> for PyErr {
    fn from(r: Refusal) -> PyErr {
        Python::attach(|py| {
            let err = InputError::new_err(r.message());
            let value = err.value(py);
            // Attributes for a caller that handles one argument's refusal; the message alone
            // is what the CLI prints.
            let _ = value.setattr("argument", &r.argument);
            let _ = value.setattr("value", &r.value);
            let _ = value.setattr("expected", &r.expected);
            err
        })
    }
}

/// The Python argument (with the part of its value) that sets `field`: the CLI's option table
/// (cli/src/args/fields.rs) in the package's spelling. The package depends on no CLI code, so
/// the table is restated here; the tests compare every message with the binary's.
pub fn argument(field: &Field) -> String {
    match field {
        Field::Stature => "stature".into(),
        Field::Weight => "weight".into(),
        Field::Percentile => "percentile".into(),
        Field::PelvisLength => "pelvis_length".into(),
        Field::TrunkMassSplit => "trunk_mass_split".into(),
        Field::TrunkSplit => "trunk_split".into(),
        Field::OpenSimModel => "opensim_model".into(),
        Field::LinkLength(i) => format!("lengths {}", LinkLengths::NAMES[*i]),
        Field::PostureAngle(i) => format!("posture {}", Posture::NAMES[*i]),
        // The joint and its angle, as the CLI names them: which argument held the posture the
        // caller knows.
        Field::RangeOfMotion { .. } | Field::NioshInput(_) => field.to_string(),
        Field::Load => "load".into(),
        Field::Limit => "limit".into(),
        Field::ShearLimit => "shear_limit".into(),
        Field::Frequency => "frequency".into(),
        Field::Duration => "duration".into(),
        Field::MeanVelocity => "mean_velocity".into(),
        Field::Samples => "samples".into(),
        Field::Step => "step".into(),
        Field::Smoothing => "smoothing".into(),
        Field::Motion => "motion".into(),
        Field::MotionSample { number, of } => {
            let of = match of.as_ref() {
                Field::PostureAngle(i) => Posture::NAMES[*i].to_string(),
                other => other.to_string(),
            };
            format!("motion sample {number} {of}")
        }
        Field::SampleTime => "t".into(),
        Field::LumbarAngle => "lumbar".into(),
        Field::MotionInstant { t, of } => format!("motion at t = {t} s: {}", argument(of)),
        Field::Band => "band".into(),
        Field::Increment(i) => format!("step {}", Posture::NAMES[*i]),
        Field::LiftRange => "range".into(),
        Field::Shard => "shard".into(),
        Field::Parts => "parts".into(),
    }
}

/// What the model refused, named by the Python argument.
pub fn named(e: ModelError) -> Refusal {
    // The band the sweep refused is a length: the CLI states its unit (m, SI).
    let value = match (&e.field, e.value.parse::<f64>()) {
        (Field::Band, Ok(v)) => format!("{v} m"),
        _ => e.value,
    };
    Refusal {
        argument: argument(&e.field),
        value,
        expected: e.expected,
    }
}

/// A posture outside the ranges of motion, with the way out the CLI states
/// (`--allow-any-posture` there, `allow_any_posture` here).
pub fn with_posture_hint(e: ModelError) -> Refusal {
    let outside_range = match &e.field {
        Field::RangeOfMotion { .. } => true,
        Field::MotionInstant { of, .. } => matches!(**of, Field::RangeOfMotion { .. }),
        _ => false,
    };
    let r = named(e);
    if outside_range {
        Refusal {
            expected: format!("{}; allow_any_posture accepts it", r.expected),
            ..r
        }
    } else {
        r
    }
}

impl From<ModelError> for Refusal {
    fn from(e: ModelError) -> Self {
        with_posture_hint(e)
    }
}

/// Runs `f`, turning a panic into `InternalError`: no panic crosses into Python.
pub fn guarded<T>(f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(payload) => {
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "a panic without a message".into());
            Err(InternalError::new_err(format!(
                "internal error (a bug in sagittal, please report it): {what}"
            )))
        }
    }
}

/// Any error the harness or the engine returns, which is neither the model's nor ours.
pub fn other(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}
