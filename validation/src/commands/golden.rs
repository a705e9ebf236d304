//! `sagittal golden`: the regression suite against the golden files, or their rewrite.

use std::io::Write;

use anyhow::Result;

use crate::cli::GoldenArgs;
use crate::error::Finding;
use crate::regression::golden;

pub(crate) fn print_changes(
    out: &mut dyn Write,
    what: &str,
    changes: &[golden::Change],
) -> Result<()> {
    if changes.is_empty() {
        writeln!(out, "{what}: no channel moved")?;
    }
    for c in changes {
        if c.path == "(new file)" {
            writeln!(out, "{what}: written (it was not there)")?;
            continue;
        }
        writeln!(
            out,
            "{what}: {} moved by {:.3e} ({:.3e} of its scale)",
            c.path, c.max_abs, c.max_rel
        )?;
    }
    Ok(())
}

pub fn run(args: &GoldenArgs, out: &mut dyn Write) -> Result<()> {
    if args.update {
        for (name, changes) in golden::update(&args.dir)? {
            print_changes(out, &name, &changes)?;
        }
        return Ok(());
    }
    let mut moved = 0;
    for (name, file) in golden::compute()? {
        let path = args.dir.join(&name);
        let old = golden::read_json(&path)?;
        golden::check_schema(&old, &path)?;
        let changes = golden::compare(&old, &serde_json::to_value(&file)?, golden::TOLERANCE);
        print_changes(out, &name, &changes)?;
        moved += changes.len();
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
