//! `sagittal reproduce`: the paper's Table 3 and Fig. 5 beside the project's values.

use std::io::Write;

use anyhow::Result;

use crate::cli::ReproduceWhat;
use crate::files::check_writable;
use crate::paper;
use crate::report::figure::write_fig5_plot;

pub(crate) fn run(what: ReproduceWhat, out: &mut dyn Write) -> Result<()> {
    match what {
        ReproduceWhat::Table3 { json } => {
            let report = paper::table3()?;
            if json {
                serde_json::to_writer_pretty(&mut *out, &report)?;
                writeln!(out)?;
            } else {
                write!(out, "{}", paper::table3_text(&report))?;
            }
            Ok(())
        }
        ReproduceWhat::Fig5 { json, plot } => {
            if let Some(path) = &plot {
                check_writable("--plot", path)?;
            }
            let report = paper::fig5::report()?;
            if let Some(path) = &plot {
                write_fig5_plot(path, &report)?;
            }
            if json {
                serde_json::to_writer_pretty(&mut *out, &report)?;
                writeln!(out)?;
            } else {
                write!(out, "{}", paper::fig5::text(&report))?;
            }
            Ok(())
        }
    }
}
