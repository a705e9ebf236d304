//! `sagittal validate`: run the suite, write its report directory, print the summary; exit 1
//! when a section fails or a fault goes undetected.

use std::io::Write;
use std::path::Path;
use std::time::Instant;

use anyhow::Result;
use serde::{Deserialize, Serialize};

use crate::args::shard::{arguments_without_shard, shard};
use crate::args::validate::{suite_config, ValidateArgs};
use crate::error::Finding;
use crate::files::{Files, ReportDir};
use crate::limits::{self, MAX_CASES};
use crate::progress::{announce, progress_bar};
use crate::render::part::{Part, ShardJson, SCHEMA, VERSION};
use sagittal_validation::crosscheck::estimate::estimate;
use sagittal_validation::crosscheck::suite::{
    assemble, run_cases, run_suite, Progress, ShardCase, SuiteConfig,
};
use sagittal_validation::report::{document, html, markdown, summary};

/// What one shard of `validate` carries: its cases' results and its section times.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ValidatePart {
    pub cases: Vec<ShardCase>,
    pub sections_s: Vec<(String, f64)>,
}

fn config(args: &ValidateArgs) -> Result<SuiteConfig> {
    let config = suite_config(args)?;
    let static_cases = config.cases as f64 * if config.thorough { 5.0 } else { 1.0 };
    limits::check(
        "--cases",
        config.cases,
        "random static cases (five times --cases with --thorough)",
        static_cases,
        MAX_CASES,
    )?;
    Ok(config)
}

/// `sagittal validate`.
pub fn run(args: &ValidateArgs, out: &mut dyn Write) -> Result<()> {
    let config = config(args)?;
    let planned = estimate(&config);
    if let Some(text) = &args.shard {
        let s = shard(text)?;
        // Round robin: each shard runs about its share of every section.
        let share = planned.seconds() / s.count as f64;
        let work = format!(
            "shard {}/{} of {} cases in {} sections",
            s.index,
            s.count,
            planned.cases(),
            planned.sections.len()
        );
        announce("validate", &work, share);
        let started = Instant::now();
        let mut timing = Vec::new();
        let cases = with_bar(|progress| run_cases(&config, s, &mut timing, progress))?;
        let doc = Part {
            schema: SCHEMA.into(),
            version: VERSION.into(),
            command: "validate".into(),
            shard: ShardJson {
                index: s.index,
                count: s.count,
            },
            arguments: arguments_without_shard(std::env::args()),
            elapsed_seconds: started.elapsed().as_secs_f64(),
            result: ValidatePart {
                cases,
                sections_s: timing,
            },
        };
        serde_json::to_writer(&mut *out, &doc)?;
        writeln!(out)?;
        return Ok(());
    }
    // Refused before the run: an --out that holds anything but an earlier report.
    let report_dir = Files::new().report_dir("--out", &args.out)?;
    let work = format!(
        "{} cases in {} sections{}",
        planned.cases(),
        planned.sections.len(),
        if config.faults {
            " and the seeded faults"
        } else {
            ""
        }
    );
    announce("validate", &work, planned.seconds());
    let started = Instant::now();
    let mut timing = Vec::new();
    let (report, plots) = with_bar(|progress| run_suite(&config, &mut timing, progress))?;
    let wall = started.elapsed().as_secs_f64();
    finish(&report, &plots, wall, &timing, report_dir, &args.out, out)
}

/// Runs `run` with the suite's progress drawn as the terminal's bar (hidden off a terminal).
pub(crate) fn with_bar<T>(run: impl FnOnce(&(dyn Fn(Progress) + Sync)) -> T) -> T {
    let bar = progress_bar(0);
    let show = |p: Progress| match p {
        Progress::Cases(n) => bar.set_length(n),
        Progress::Running(what) => bar.set_message(what),
        Progress::CaseDone => bar.inc(1),
    };
    let result = run(&show);
    bar.finish_and_clear();
    result
}

/// The report of one unsharded run from the parts of `validate` (checked to be the N shards
/// of one run with `args`), written to `dir` with its summary on `out`. Wall times are the
/// parts' sums.
pub fn merge(
    args: &ValidateArgs,
    parts: &[(&Path, Part<ValidatePart>)],
    files: &mut Files,
    dir: &Path,
    out: &mut dyn Write,
) -> Result<()> {
    let config = config(args)?;
    let report_dir = files.report_dir("--out", dir)?;
    let mut cases = Vec::new();
    let mut timing: Vec<(String, f64)> = Vec::new();
    for (_, p) in parts {
        cases.extend(p.result.cases.iter().cloned());
        for (name, t) in &p.result.sections_s {
            match timing.iter_mut().find(|(n, _)| n == name) {
                Some(entry) => entry.1 += t,
                None => timing.push((name.clone(), *t)),
            }
        }
    }
    let (report, plots) = assemble(&config, cases, &mut timing).map_err(|e| {
        crate::error::InputError::new(
            "PARTS",
            format!("{e:#}"),
            "the cases of one validate run, each once",
        )
    })?;
    let wall = parts.iter().map(|(_, p)| p.elapsed_seconds).sum();
    finish(&report, &plots, wall, &timing, report_dir, dir, out)
}

fn finish(
    report: &sagittal_validation::crosscheck::suite::ValidationReport,
    plots: &sagittal_validation::crosscheck::suite::PlotData,
    wall: f64,
    timing: &[(String, f64)],
    report_dir: ReportDir,
    dir: &Path,
    out: &mut dyn Write,
) -> Result<()> {
    let args_out = dir;
    let mut json = serde_json::to_vec_pretty(report)?;
    json.push(b'\n');
    let timing_json = serde_json::to_vec_pretty(&serde_json::json!({
        "wall_time_s": wall,
        "sections_s": timing.iter().map(|(n, t)| serde_json::json!({"section": n, "wall_time_s": t})).collect::<Vec<_>>(),
    }))?;
    let doc = document(report, plots);
    let md = markdown(&doc);
    let html = html(&doc)?;
    report_dir.commit(&[
        ("report.json", json),
        ("report.md", md.into_bytes()),
        ("index.html", html.into_bytes()),
        ("timing.json", timing_json),
    ])?;
    write!(out, "{}", summary(report))?;
    writeln!(
        out,
        "report: {} ({:.1} s)",
        args_out.join("report.md").display(),
        wall
    )?;
    if report.pass {
        Ok(())
    } else {
        Err(Finding(format!(
            "a discrepancy exceeds its tolerance or a fault went undetected: see {}",
            args_out.join("report.md").display()
        ))
        .into())
    }
}
