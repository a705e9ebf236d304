//! The cross-check: the model against the rapier2d probes. Cases and their proptest
//! strategies, one probe run, per-channel metrics, the suite with its tolerances, and the
//! suite's report (JSON data, Markdown, HTML). No clap and no files: the command layer parses
//! the options and writes what this layer returns.

pub mod compare;
pub mod metrics;
pub mod probe;
pub mod report;
pub mod strategies;
pub mod suite;
