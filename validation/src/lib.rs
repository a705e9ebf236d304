//! sagittal's outer crate: the `sagittal` command line, its inputs and reports, the
//! reproduction of the paper's results, and (to come) the cross-validation harness that checks
//! the analytic model against the rapier2d simulation. The only crate that does IO.

pub mod cli;
pub mod commands;
pub mod compare;
pub mod critical_report;
pub mod dynamic_report;
pub mod figure;
pub mod finding;
pub mod golden;
pub mod inputs;
pub mod metrics;
pub mod motion_input;
pub mod reproduce;
pub mod simulate;
pub mod static_report;
pub mod strategies;
pub mod units;
pub mod validate;
pub mod validate_report;
