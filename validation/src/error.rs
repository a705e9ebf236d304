//! A run that worked but found something wrong — a probe that diverged, a discrepancy beyond
//! its tolerance — as opposed to bad input. The binary exits with code 1 for a [`Finding`]
//! and 2 for every other error, so a script can tell "the numbers disagree" from "the command
//! line was wrong".

use std::fmt;

/// The error value of a command whose output has been written but reports a failure.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Finding(pub String);

impl fmt::Display for Finding {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Finding {}

/// The process exit code for the error a command returned: 1 for a finding, 2 otherwise.
pub fn exit_code(error: &anyhow::Error) -> u8 {
    if error.downcast_ref::<Finding>().is_some() {
        1
    } else {
        2
    }
}
