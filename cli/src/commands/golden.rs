//! `sagittal golden`: the regression suite against the golden files, or their rewrite. The
//! files are read as regular files within a size limit into their numeric channels (the
//! harness's streaming reader, memory a stated multiple of the bytes); `--update` replaces a
//! file only when it is missing or a golden file already, never through a link leading out of
//! `--dir`, and puts the set in place only when every file of it is written.

use std::io::Write;
use std::path::Path;

use anyhow::{Context, Result};

use crate::args::{GoldenArgs, DEFAULT_GOLDEN_DIR};
use crate::error::{Finding, InputError};
use crate::files::{read_regular, write_all, Files};
use crate::limits::MAX_DIFF_BYTES;
use sagittal_validation::regression::golden::{
    self, compare, compute, Comparison, Document, TOLERANCE,
};

/// Prints what moved: each listed change, and how many more there are.
pub(crate) fn print_changes(out: &mut dyn Write, what: &str, changes: &Comparison) -> Result<()> {
    if changes.is_empty() {
        writeln!(out, "{what}: no channel moved")?;
    }
    for c in &changes.listed {
        if let Some(why) = &c.unmatched {
            writeln!(out, "{what}: {} {why}", c.path)?;
            continue;
        }
        writeln!(
            out,
            "{what}: {} moved by {:.3e} ({:.3e} of its scale)",
            c.path, c.max_abs, c.max_rel
        )?;
    }
    let more = changes.total - changes.listed.len();
    if more > 0 {
        writeln!(out, "{what}: and {more} more channels")?;
    }
    Ok(())
}

pub fn run(args: &GoldenArgs, out: &mut dyn Write) -> Result<()> {
    // The default, tests/golden, is the repository's: run anywhere else, say what is needed
    // rather than that its first file is unreadable. A directory named for --update is made
    // (how a new golden set starts).
    let named_for_update = args.update && args.dir != Path::new(DEFAULT_GOLDEN_DIR);
    if !args.dir.is_dir() && !named_for_update {
        return Err(InputError::new(
            "--dir",
            args.dir.display(),
            "the directory of golden files: run from the repository's root (its tests/golden) \
             or name the directory with --dir",
        )
        .into());
    }
    if args.update {
        for (name, changes) in update(&args.dir)? {
            match changes {
                Some(changes) => print_changes(out, &name, &changes)?,
                None => writeln!(out, "{name}: written (it was not there)")?,
            }
        }
        return Ok(());
    }
    let mut moved = 0;
    let mut budget = MAX_DIFF_BYTES;
    for (name, file) in golden::compute()? {
        let path = args.dir.join(&name);
        let old = read_document("--dir", &path, &mut budget)?;
        golden::check_schema(&old, path.display())?;
        let changes = compare(&old, &Document::of(&file)?, TOLERANCE);
        print_changes(out, &name, &changes)?;
        moved += changes.total;
    }
    if moved > 0 {
        return Err(Finding(format!(
            "{moved} channel(s) moved beyond {:e}; `sagittal golden --update` accepts them",
            golden::TOLERANCE
        ))
        .into());
    }
    Ok(())
}

/// Reads a JSON file, or every `*.json` of a directory as one set keyed by file name, as the
/// value of `option`, within what is left of `budget` bytes (which it lowers).
pub(crate) fn read_document(option: &str, path: &Path, budget: &mut u64) -> Result<Document> {
    if !path.is_dir() {
        let text = read_text(option, path, budget)?;
        return parse(&text).map_err(|e| malformed(option, path, e).into());
    }
    let mut entries: Vec<_> = std::fs::read_dir(path)
        .with_context(|| format!("reading {}", path.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        // A validate report's wall times differ on every run: not a channel of the model.
        .filter(|p| p.file_name().is_none_or(|n| n != "timing.json"))
        .collect();
    if entries.is_empty() {
        return Err(InputError::new(
            option,
            path.display(),
            "a JSON file, or a directory holding JSON files (this one holds none)",
        )
        .into());
    }
    entries.sort();
    let mut set = Document::set();
    for p in entries {
        let name = p
            .file_name()
            .map(|n| n.to_string_lossy().to_string())
            .unwrap_or_default();
        let text = read_text(option, &p, budget)?;
        let mut de = serde_json::Deserializer::from_str(&text);
        set.add_file(&name, &mut de)
            .and_then(|()| de.end())
            .map_err(|e| malformed(option, &p, e))?;
    }
    Ok(set)
}

/// The channels of one JSON document, nothing after it.
fn parse(text: &str) -> Result<Document, serde_json::Error> {
    let mut de = serde_json::Deserializer::from_str(text);
    let document = Document::read(&mut de)?;
    de.end()?;
    Ok(document)
}

fn read_text(option: &str, path: &Path, budget: &mut u64) -> Result<String, InputError> {
    let bytes = read_regular(option, path, *budget)?;
    *budget -= bytes.len() as u64;
    String::from_utf8(bytes)
        .map_err(|e| InputError::new(option, path.display(), format!("a UTF-8 JSON file ({e})")))
}

fn malformed(option: &str, path: &Path, e: serde_json::Error) -> InputError {
    InputError::new(
        format!(
            "{option} {} line {} column {}",
            path.display(),
            e.line(),
            e.column()
        ),
        e,
        "well-formed JSON",
    )
}

/// Whether `bytes` are a golden file (of any version of the model): JSON of the golden schema.
fn is_golden(bytes: &[u8]) -> Result<(), String> {
    let text = std::str::from_utf8(bytes).map_err(|_| "it is not UTF-8 text".to_string())?;
    let document = parse(text).map_err(|e| format!("it is not JSON: {e}"))?;
    match document.schema() {
        Some(golden::SCHEMA) => Ok(()),
        other => Err(format!(
            "its schema is {}, not {}",
            other.unwrap_or("none"),
            golden::SCHEMA
        )),
    }
}

/// Writes the golden files into `dir` as one set (every file written under a temporary name
/// before the first is renamed into place, so a failure leaves the earlier set whole) and
/// returns, per file, what changed beyond [`TOLERANCE`] against what was there (`None`: it
/// was not there).
pub fn update(dir: &Path) -> Result<Vec<(String, Option<Comparison>)>> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let mut files = Files::new();
    let mut report = Vec::new();
    let mut outputs = Vec::new();
    for (name, file) in compute()? {
        let path = dir.join(&name);
        let text = serde_json::to_string_pretty(&file)? + "\n";
        let (output, earlier) =
            files.replaceable("--dir", dir, &path, MAX_DIFF_BYTES, is_golden)?;
        let changes = match earlier {
            Some(bytes) => {
                // Recognised as a golden file above, so it reads.
                let old = parse(&String::from_utf8_lossy(&bytes))
                    .map_err(|e| malformed("--dir", &path, e))?;
                Some(compare(&old, &parse(&text)?, TOLERANCE))
            }
            None => None,
        };
        outputs.push((output, text.into_bytes()));
        report.push((name, changes));
    }
    write_all(outputs)?;
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn of_a_repeated_key_the_last_counts_and_nothing_may_follow() {
        let a = parse(r#"{"x": 1, "x": 2}"#).unwrap();
        let b = parse(r#"{"x": 2}"#).unwrap();
        assert!(compare(&a, &b, 0.0).is_empty());
        assert!(compare(&b, &parse(r#"{"x": 1}"#).unwrap(), 0.0).total == 1);
        assert!(parse("{} {}").is_err());
    }
}
