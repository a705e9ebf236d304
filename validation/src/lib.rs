//! sagittal's outer crate: the `sagittal` command line, its inputs and reports, the
//! reproduction of the paper's results, the regression suite, and the cross-validation harness
//! that checks the analytic model against the rapier2d simulation. The only crate that does IO.
//!
//! Layers, each a folder, each depending only on those listed before it (ARCHITECTURE.md;
//! `tests/layers.rs` enforces it):
//! - support: [`units`], [`error`], [`files`], [`progress`] — leaves every layer may use;
//! - [`cli`] — clap structs and strings → the model's inputs; [`paper`] — Table 3 and Fig. 5;
//! - [`report`] — data → JSON, text, CSV, SVG;
//! - [`regression`] — the golden files and the channel diff; [`crosscheck`] — the harness
//!   (cases, strategies, probe runs, metrics, the suite and its report), no clap, no files;
//! - [`commands`] — one file per subcommand, glue only; nothing depends on it.

pub mod cli;
pub mod commands;
pub mod crosscheck;
pub mod error;
pub mod files;
pub mod paper;
pub mod progress;
pub mod regression;
pub mod report;
pub mod units;
