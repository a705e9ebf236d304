//! `sagittal validate`: run the suite, write its report directory, print the summary; exit 1
//! when a section fails or a fault goes undetected.

use std::io::Write;
use std::time::Instant;

use anyhow::Result;

use crate::cli::validate::ValidateArgs;
use crate::crosscheck::report::{html, markdown, summary};
use crate::crosscheck::suite::{run_suite, SuiteConfig, SuiteOptions};
use crate::error::Finding;
use crate::files::{check_out, write_report};

/// `sagittal validate`.
pub fn run(args: &ValidateArgs, out: &mut dyn Write) -> Result<()> {
    let config = SuiteConfig::from_options(&SuiteOptions {
        cases: args.cases.clone(),
        seed: args.seed.clone(),
        thorough: args.thorough,
        faults: args.faults,
        inject_fault: args.inject_fault.clone(),
    })?;
    check_out(&args.out)?;
    let started = Instant::now();
    let mut timing = Vec::new();
    let (report, plots) = run_suite(&config, &mut timing)?;
    let wall = started.elapsed().as_secs_f64();
    let mut json = serde_json::to_vec_pretty(&report)?;
    json.push(b'\n');
    let timing_json = serde_json::to_vec_pretty(&serde_json::json!({
        "wall_time_s": wall,
        "sections_s": timing.iter().map(|(n, t)| serde_json::json!({"section": n, "wall_time_s": t})).collect::<Vec<_>>(),
    }))?;
    let md = markdown(&report);
    let html = html(&report, &plots)?;
    write_report(
        &args.out,
        &[
            ("report.json", json),
            ("report.md", md.into_bytes()),
            ("index.html", html.into_bytes()),
            ("timing.json", timing_json),
        ],
    )?;
    write!(out, "{}", summary(&report))?;
    writeln!(
        out,
        "report: {} ({:.1} s)",
        args.out.join("report.md").display(),
        wall
    )?;
    if report.pass {
        Ok(())
    } else {
        Err(Finding(format!(
            "a discrepancy exceeds its tolerance or a fault went undetected: see {}",
            args.out.join("report.md").display()
        ))
        .into())
    }
}

/// The merge of `validate --shard` parts (not yet sharded: refused).
pub fn merge(
    _args: &ValidateArgs,
    parts: &[(
        &std::path::Path,
        crate::report::part::Part<serde_json::Value>,
    )],
    _out: &std::path::Path,
) -> Result<()> {
    Err(sagittal_model::ModelError::new(
        format!("part {}", parts[0].0.display()),
        "a part of validate",
        "a part of critical (validate is not sharded yet)",
    )
    .into())
}
