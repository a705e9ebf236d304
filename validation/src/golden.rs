//! The regression suite for changes to the model: golden files of the model's outputs (every
//! channel at every instant) for canonical cases — Table 3's postures, case study 1, a seeded
//! set of random postures and motions — and the comparison of two sets or two validation
//! reports (`sagittal golden`, `sagittal golden --update`, `sagittal diff A B`).
//!
//! The golden set is the model's numbers, not the engine's: a change to the model's equations
//! shows here at once, channel by channel, whatever the engine says.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::Result;
use clap::Args;
use sagittal_model::ModelError;
use serde::{Deserialize, Serialize};

use crate::compare::model_values;
use crate::metrics::{Channel, CHANNELS};
use crate::strategies::{motion_cases, sample, static_cases};
use crate::validate::{canonical_cases, Labelled};

/// The golden set's schema; a file with another is refused.
pub const SCHEMA: &str = "sagittal/golden/1";
/// The golden file, under the golden directory.
pub const FILE: &str = "model.json";
/// The seed of the golden set's random cases.
pub const SEED: u64 = 1988;
/// The default tolerance, relative to each case's channel-class scale: the model is
/// deterministic, so the same code reproduces its numbers exactly on one machine; 1e-12
/// allows for a libm whose sin/cos differ by an ulp on another.
pub const TOLERANCE: f64 = 1e-12;

/// `sagittal golden`.
#[derive(Debug, Args)]
pub struct GoldenArgs {
    /// Rewrite the golden files from the current model and print what changed.
    #[arg(long)]
    pub update: bool,

    /// The golden directory.
    #[arg(long, value_name = "DIR", default_value = "tests/golden")]
    pub dir: std::path::PathBuf,

    /// Relative tolerance of a change.
    #[arg(long, value_name = "REL", allow_hyphen_values = true)]
    pub tolerance: Option<String>,
}

/// `sagittal diff`.
#[derive(Debug, Args)]
pub struct DiffArgs {
    /// A golden set (model.json) or a validation report (report.json).
    pub a: std::path::PathBuf,
    /// The same kind of file to compare with.
    pub b: std::path::PathBuf,
    /// Relative tolerance of a change.
    #[arg(long, value_name = "REL", allow_hyphen_values = true)]
    pub tolerance: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GoldenCase {
    pub label: String,
    /// The `sagittal` arguments that reproduce the case.
    pub args: String,
    /// s
    pub t: Vec<f64>,
    /// Per instant, the channels in `GoldenSet::channels`' order.
    pub values: Vec<Vec<f64>>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GoldenSet {
    pub schema: String,
    pub channels: Vec<String>,
    pub cases: Vec<GoldenCase>,
}

/// The canonical cases: the paper's (Table 3, case study 1 at five instants) and a seeded
/// random sample of 20 postures and 5 motions (11 instants each).
pub fn golden_cases() -> Vec<Labelled> {
    let mut cases = canonical_cases(5);
    for (i, spec) in sample(static_cases(), 20, SEED).into_iter().enumerate() {
        cases.push(Labelled {
            label: format!("random static {}", i + 1),
            spec,
        });
    }
    for (i, spec) in sample(motion_cases(11), 5, SEED + 1)
        .into_iter()
        .enumerate()
    {
        cases.push(Labelled {
            label: format!("random motion {}", i + 1),
            spec,
        });
    }
    cases
}

/// The current model's golden set.
pub fn compute() -> Result<GoldenSet> {
    let cases = golden_cases()
        .into_iter()
        .map(|c| {
            let body = c.spec.body()?;
            let states = c.spec.states(&body)?;
            let values = model_values(&body, &states, c.spec.load, &c.spec.options())?;
            Ok(GoldenCase {
                label: c.label,
                args: c.spec.to_json().args,
                t: states.iter().map(|s| s.0).collect(),
                values: values.iter().map(|v| v.to_vec()).collect(),
            })
        })
        .collect::<Result<_>>()?;
    Ok(GoldenSet {
        schema: SCHEMA.into(),
        channels: Channel::all().iter().map(|c| c.name()).collect(),
        cases,
    })
}

fn read_json(path: &Path, option: &str) -> Result<serde_json::Value, ModelError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| ModelError::new(option, path.display(), format!("a readable file ({e})")))?;
    serde_json::from_str(&text).map_err(|e| {
        ModelError::new(
            format!(
                "{option} {} line {} column {}",
                path.display(),
                e.line(),
                e.column()
            ),
            e,
            "a JSON document",
        )
    })
}

/// Reads a golden set, refusing another schema.
pub fn read(path: &Path, option: &str) -> Result<GoldenSet, ModelError> {
    let value = read_json(path, option)?;
    check_schema(&value, path, option, SCHEMA)?;
    serde_json::from_value(value).map_err(|e| {
        ModelError::new(
            format!("{option} {}", path.display()),
            e,
            format!("a {SCHEMA} document"),
        )
    })
}

fn check_schema(
    value: &serde_json::Value,
    path: &Path,
    option: &str,
    schema: &str,
) -> Result<(), ModelError> {
    match value.get("schema").and_then(|s| s.as_str()) {
        Some(s) if s == schema => Ok(()),
        other => Err(ModelError::new(
            format!("{option} {} schema", path.display()),
            other.unwrap_or("none"),
            format!("{schema} (a file from this version)"),
        )),
    }
}

/// One channel of one case that moved.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Change {
    pub case: String,
    pub channel: String,
    /// s, where it moved most (none for a report's figure).
    pub t: Option<f64>,
    pub before: f64,
    pub after: f64,
    /// |after − before| over the case's largest |before| of the channel's class.
    pub relative: f64,
}

/// Every channel of every case that moved by more than `tolerance` (relative), and the cases
/// present in one set only.
pub fn diff(before: &GoldenSet, after: &GoldenSet, tolerance: f64) -> (Vec<Change>, Vec<String>) {
    let channels = Channel::all();
    let mut changes = Vec::new();
    let mut unmatched = Vec::new();
    for b in &before.cases {
        let Some(a) = after.cases.iter().find(|a| a.label == b.label) else {
            unmatched.push(format!("{} (only in the first)", b.label));
            continue;
        };
        // Times compared to 1e-12 s: serde_json's default float parsing may miss the
        // shortest-round-trip value by an ulp.
        let same_times =
            a.t.len() == b.t.len() && a.t.iter().zip(&b.t).all(|(x, y)| (x - y).abs() <= 1e-12);
        if a.args != b.args || !same_times || a.values.len() != b.values.len() {
            unmatched.push(format!("{} (another case under the same label)", b.label));
            continue;
        }
        // Per class, the case's largest |before|.
        let mut scale = [0.0f64; 3];
        let class = |i: usize| channels[i].quantity.class() as usize;
        for row in &b.values {
            for (i, v) in row.iter().enumerate().take(CHANNELS) {
                scale[class(i)] = scale[class(i)].max(v.abs());
            }
        }
        for (i, channel) in channels.iter().enumerate() {
            let mut worst: Option<Change> = None;
            for ((t, rb), ra) in b.t.iter().zip(&b.values).zip(&a.values) {
                let d = (ra[i] - rb[i]).abs();
                let s = scale[class(i)];
                let rel = if s > 0.0 {
                    d / s
                } else if d > 0.0 {
                    f64::INFINITY
                } else {
                    0.0
                };
                if rel > tolerance && worst.as_ref().is_none_or(|w| rel > w.relative) {
                    worst = Some(Change {
                        case: b.label.clone(),
                        channel: channel.name(),
                        t: Some(*t),
                        before: rb[i],
                        after: ra[i],
                        relative: rel,
                    });
                }
            }
            changes.extend(worst);
        }
    }
    for a in &after.cases {
        if !before.cases.iter().any(|b| b.label == a.label) {
            unmatched.push(format!("{} (only in the second)", a.label));
        }
    }
    (changes, unmatched)
}

fn changes_text(changes: &[Change], unmatched: &[String], tolerance: f64) -> String {
    let mut s = String::new();
    if changes.is_empty() && unmatched.is_empty() {
        let _ = writeln!(s, "no channel moved beyond {tolerance:e} (relative)");
    }
    for c in changes {
        let at = c.t.map(|t| format!(" at t = {t} s")).unwrap_or_default();
        let _ = writeln!(
            s,
            "{}: {}{at}: {:.9e} -> {:.9e} ({:.3e} relative)",
            c.case, c.channel, c.before, c.after, c.relative
        );
    }
    for u in unmatched {
        let _ = writeln!(s, "unmatched: {u}");
    }
    s
}

fn tolerance(text: Option<&str>) -> Result<f64, ModelError> {
    match text {
        None => Ok(TOLERANCE),
        Some(t) => match t.trim().parse::<f64>() {
            Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
            _ => Err(ModelError::new(
                "--tolerance",
                format!("'{t}'"),
                "a relative tolerance, 0 or more",
            )),
        },
    }
}

/// `sagittal golden [--update]`.
pub fn run_golden(args: &GoldenArgs, out: &mut dyn std::io::Write) -> Result<()> {
    let tol = tolerance(args.tolerance.as_deref())?;
    let path = args.dir.join(FILE);
    let current = compute()?;
    if args.update {
        if !args.dir.is_dir() {
            return Err(
                ModelError::new("--dir", args.dir.display(), "an existing directory").into(),
            );
        }
        if path.exists() {
            let before = read(&path, "--dir")?;
            let (changes, unmatched) = diff(&before, &current, tol);
            write!(out, "{}", changes_text(&changes, &unmatched, tol))?;
        }
        let mut json = serde_json::to_vec_pretty(&current)?;
        json.push(b'\n');
        let tmp = args.dir.join(format!(".{FILE}.tmp-{}", std::process::id()));
        std::fs::write(&tmp, json)?;
        std::fs::rename(&tmp, &path)?;
        writeln!(out, "wrote {}", path.display())?;
        return Ok(());
    }
    let before = read(&path, "--dir")?;
    let (changes, unmatched) = diff(&before, &current, tol);
    write!(out, "{}", changes_text(&changes, &unmatched, tol))?;
    if changes.is_empty() && unmatched.is_empty() {
        Ok(())
    } else {
        Err(crate::finding::Finding(format!(
            "the model's outputs moved from {} (rerun with --update if intended)",
            path.display()
        ))
        .into())
    }
}

/// `sagittal diff A B`: two golden sets, or two validation reports (their channel figures).
pub fn run_diff(args: &DiffArgs, out: &mut dyn std::io::Write) -> Result<()> {
    let tol = tolerance(args.tolerance.as_deref())?;
    let a = read_json(&args.a, "A")?;
    let kind = a
        .get("schema")
        .and_then(|s| s.as_str())
        .unwrap_or("none")
        .to_string();
    let (changes, unmatched) = if kind == SCHEMA {
        diff(&read(&args.a, "A")?, &read(&args.b, "B")?, tol)
    } else if kind == crate::validate::SCHEMA {
        let b = read_json(&args.b, "B")?;
        check_schema(&b, &args.b, "B", crate::validate::SCHEMA)?;
        report_diff(&a, &b, tol)
    } else {
        return Err(ModelError::new(
            format!("A {} schema", args.a.display()),
            kind,
            format!(
                "{SCHEMA} or {} (a file from this version)",
                crate::validate::SCHEMA
            ),
        )
        .into());
    };
    write!(out, "{}", changes_text(&changes, &unmatched, tol))?;
    if changes.is_empty() && unmatched.is_empty() {
        Ok(())
    } else {
        Err(crate::finding::Finding(format!(
            "{} channel(s) moved beyond {tol:e}",
            changes.len() + unmatched.len()
        ))
        .into())
    }
}

/// Two validation reports' channel figures (max |error|, RMS, max relative error) per section.
fn report_diff(
    a: &serde_json::Value,
    b: &serde_json::Value,
    tolerance: f64,
) -> (Vec<Change>, Vec<String>) {
    let sections = |v: &serde_json::Value| v["sections"].as_array().cloned().unwrap_or_default();
    let (sa, sb) = (sections(a), sections(b));
    let mut changes = Vec::new();
    let mut unmatched = Vec::new();
    for x in &sa {
        let name = x["name"].as_str().unwrap_or("?");
        let Some(y) = sb.iter().find(|y| y["name"] == x["name"]) else {
            unmatched.push(format!("section {name} (only in the first)"));
            continue;
        };
        let (ca, cb) = (
            x["channels"].as_array().cloned().unwrap_or_default(),
            y["channels"].as_array().cloned().unwrap_or_default(),
        );
        for (p, q) in ca.iter().zip(&cb) {
            for figure in ["max_abs_error", "rms", "max_relative_error"] {
                let (u, v) = (p[figure].as_f64(), q[figure].as_f64());
                let (Some(u), Some(v)) = (u, v) else { continue };
                let scale = u.abs().max(v.abs());
                let rel = if scale > 0.0 {
                    (u - v).abs() / scale
                } else {
                    0.0
                };
                if rel > tolerance {
                    changes.push(Change {
                        case: format!("section {name}"),
                        channel: format!("{} {figure}", p["channel"].as_str().unwrap_or("?")),
                        t: None,
                        before: u,
                        after: v,
                        relative: rel,
                    });
                }
            }
        }
    }
    (changes, unmatched)
}
