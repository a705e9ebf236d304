//! The sim's one error type. Bad settings and bad motions name the field, the value and what
//! was expected, so the CLI can print one line and exit with code 2; nothing here panics.

use sagittal_model::ModelError;
use std::fmt;

/// An input the probes cannot run with.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// A probe setting or motion field out of range.
    #[error("invalid {field}: got {value}, expected {expected}")]
    Invalid {
        field: String,
        value: String,
        expected: String,
    },
    /// One of the model's shared input types rejected its value.
    #[error(transparent)]
    Model(#[from] ModelError),
}

impl SimError {
    pub fn invalid(
        field: impl Into<String>,
        value: impl fmt::Display,
        expected: impl Into<String>,
    ) -> Self {
        SimError::Invalid {
            field: field.into(),
            value: value.to_string(),
            expected: expected.into(),
        }
    }
}
