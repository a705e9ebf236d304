//! The model's one error type: every rejected input names the field, the value it had and what
//! was expected, so that the CLI can print it on one line and exit with code 2.

use std::fmt;

/// An input the model cannot accept.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("invalid {field}: got {value}, expected {expected}")]
pub struct ModelError {
    /// The input that was wrong, as the user names it (`weight`, `posture.theta1`, …).
    pub field: String,
    /// The value it had, formatted for the message.
    pub value: String,
    /// What would have been accepted.
    pub expected: String,
    /// The accepted range where there is one, in SI, for restating it in other units.
    pub bounds: Option<Bounds>,
}

/// An accepted range of a quantity, SI, with its unit symbol.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    pub min: f64,
    pub max: f64,
    pub unit: &'static str,
}

impl ModelError {
    pub fn new(
        field: impl Into<String>,
        value: impl fmt::Display,
        expected: impl Into<String>,
    ) -> Self {
        ModelError {
            field: field.into(),
            value: value.to_string(),
            expected: expected.into(),
            bounds: None,
        }
    }

    /// An error for a value outside `bounds`, the expectation stated from them.
    pub fn out_of_bounds(
        field: impl Into<String>,
        value: impl fmt::Display,
        what: &str,
        bounds: Bounds,
    ) -> Self {
        ModelError {
            field: field.into(),
            value: value.to_string(),
            expected: format!(
                "{what} from {} {u} to {} {u}",
                bounds.min,
                bounds.max,
                u = bounds.unit
            ),
            bounds: Some(bounds),
        }
    }
}

/// Checks that `value` is a finite number strictly greater than zero.
pub fn require_positive(field: &str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ModelError::new(
            field,
            value,
            "a finite number greater than 0",
        ))
    }
}

/// Checks that `value` is a finite number (not NaN, not infinite).
pub fn require_finite(field: &str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ModelError::new(field, value, "a finite number"))
    }
}

/// Checks that `value` is finite and within `bounds`; `what` names the quantity in the message.
pub fn require_within(
    field: &str,
    value: f64,
    what: &str,
    bounds: Bounds,
) -> Result<f64, ModelError> {
    if value.is_finite() && value >= bounds.min && value <= bounds.max {
        Ok(value)
    } else {
        Err(ModelError::out_of_bounds(field, value, what, bounds))
    }
}
