//! sagittal's cross-validation harness, as a library: the analytic model (`sagittal_model`)
//! against the rapier2d probes (`sagittal_sim`) on the paper's cases and seeded random
//! samples, and what it reports. Typed settings in, typed results and rendered documents
//! out: no command line, no terminal, no files (the application, `sagittal_cli`, parses,
//! shows progress and writes).
//!
//! - [`crosscheck`] — cases, proptest strategies, probe runs, per-channel metrics,
//!   convergence in dt, the suite's sections, tolerances and seeded faults;
//! - [`paper`] — the paper's results: Table 3 (case study 2) and Fig. 5 (case study 1);
//! - [`regression`] — the golden documents and the channel-by-channel comparison;
//! - [`report`] — the discrepancy report (`report.md`, `index.html`, the summary);
//! - [`cases`], [`views`] — a menu option's case computed into the values its report shows,
//!   and the JSON document of a static case, shared by the application and the Python
//!   package; [`units`] — SI or US customary at the edges;
//! - [`svg`], [`number`] — how every picture and number of sagittal is drawn and written;
//! - [`error`] — what the harness refuses itself ([`InvalidInput`]); the model's refusals
//!   stay [`sagittal_model::ModelError`]s.

pub mod cases;
pub mod crosscheck;
pub mod error;
pub mod number;
pub mod paper;
pub mod regression;
pub mod report;
pub mod svg;
pub mod units;
pub mod views;

pub use error::InvalidInput;
/// The model's seeded faults (its `faults` feature, which this crate alone enables): the
/// harness's switch for showing that checks bite, and the one way the application and the
/// tests reach it (`Options::fault`, `--inject-fault`).
pub use sagittal_model::fault::Fault;
