//! Writing the program's output files: paths checked before any work, and whole files or
//! directories put in place by a rename, so that an interrupted run leaves the earlier output.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use sagittal_model::ModelError;

/// Checks that `out` can be created: its parent exists and is a directory, and `out` itself
/// is a directory if it exists.
pub fn check_out(out: &Path) -> Result<(), ModelError> {
    let parent = match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    if !parent.is_dir() {
        return Err(ModelError::new(
            "--out",
            out.display(),
            "a directory path whose parent directory exists",
        ));
    }
    if out.exists() && !out.is_dir() {
        return Err(ModelError::new(
            "--out",
            out.display(),
            "a directory (this is a file)",
        ));
    }
    Ok(())
}

/// Writes the report files into a fresh temporary directory beside `out`, then swaps it in.
pub fn write_report(out: &Path, files: &[(&str, Vec<u8>)]) -> Result<()> {
    let name = out
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "report".into());
    let parent = match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let pid = std::process::id();
    let tmp = parent.join(format!(".{name}.tmp-{pid}"));
    let old = parent.join(format!(".{name}.old-{pid}"));
    let unwritable = |e: std::io::Error| {
        ModelError::new(
            "--out",
            out.display(),
            format!("a writable directory ({e})"),
        )
    };
    std::fs::create_dir_all(&tmp).map_err(unwritable)?;
    for (file, bytes) in files {
        std::fs::write(tmp.join(file), bytes).map_err(unwritable)?;
    }
    if out.exists() {
        std::fs::rename(out, &old).map_err(unwritable)?;
    }
    std::fs::rename(&tmp, out).map_err(unwritable)?;
    if old.exists() {
        std::fs::remove_dir_all(&old).with_context(|| format!("removing {}", old.display()))?;
    }
    Ok(())
}

/// Rejects an output path whose directory does not exist, before any work is done.
pub fn check_writable(option: &str, path: &std::path::Path) -> Result<(), ModelError> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => std::path::Path::new("."),
    };
    if dir.is_dir() {
        Ok(())
    } else {
        Err(ModelError::new(
            option,
            path.display(),
            "a file path in an existing directory",
        ))
    }
}

/// Writes `bytes` to `path` through a temporary file beside it and a rename, so that a failed
/// or interrupted run leaves no partial file.
pub fn write_file_atomically(path: &Path, bytes: &[u8]) -> Result<()> {
    check_writable("--out", path)?;
    if path.is_dir() {
        return Err(
            ModelError::new("--out", path.display(), "a file path (this is a directory)").into(),
        );
    }
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let tmp = path.with_file_name(format!(".{name}.tmp-{}", std::process::id()));
    let unwritable = |e: std::io::Error| {
        ModelError::new(
            "--out",
            path.display(),
            format!("a writable file path ({e})"),
        )
    };
    std::fs::write(&tmp, bytes).map_err(unwritable)?;
    std::fs::rename(&tmp, path).map_err(unwritable)?;
    Ok(())
}
