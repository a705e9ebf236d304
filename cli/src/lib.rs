//! The `sagittal` application: the command line (clap) and what it does with it — the
//! paper's five menu options, the engine probes, `validate`, the regression suite and the
//! merge of sharded runs — with its printouts, figures, exit codes and output-file safety.
//! The mechanics are `sagittal_model`'s and `sagittal_sim`'s, the cross-check and its report
//! `sagittal_validation`'s; this crate parses, calls, renders and writes.
//!
//! Layers, each a folder, each using only those listed before it (ARCHITECTURE.md;
//! `tests/layers.rs` enforces it):
//! - support: [`units`], [`error`], [`files`], [`finite`], [`limits`], [`progress`] — leaves every layer may use;
//! - [`args`] — clap structs and strings → the model's and the harness's typed inputs;
//! - [`render`] — computed values → JSON, text, CSV, SVG; no mechanics, no files;
//! - [`commands`] — one file per subcommand: compute, render, write; nothing depends on it.

pub mod args;
pub mod commands;
pub mod error;
pub mod files;
pub mod finite;
pub mod limits;
pub mod progress;
pub mod render;
/// The unit system at the edges is the harness's: the JSON documents it builds and the
/// printouts use the same conversions.
pub use sagittal_validation::units;
