//! The cross-check: the model against the rapier2d probes. Cases and their proptest
//! strategies, one probe run, per-channel metrics, the suite with its tolerances. Its report
//! is [`crate::report`]. No clap and no files: the application parses
//! the options and writes what this layer returns.

pub mod compare;
pub mod estimate;
pub mod metrics;
pub mod probe;
pub mod strategies;
pub mod suite;
