//! The regression suite: the model's outputs on the canonical cases against the committed
//! golden files (`tests/golden/model.json`) at a tight tolerance, and the `golden` and `diff`
//! commands end to end — a change is named by case and channel, `--update` rewrites, files
//! from another version or malformed are bad input (exit 2).

use assert_cmd::Command;
use sagittal_validation::golden;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn sagittal() -> Command {
    Command::new(env!("CARGO_BIN_EXE_sagittal"))
}

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/golden")
}

#[test]
fn the_model_reproduces_its_golden_outputs() {
    let committed = golden::read(&golden_dir().join(golden::FILE), "golden").unwrap();
    let current = golden::compute().unwrap();
    assert_eq!(committed.cases.len(), current.cases.len());
    let (changes, unmatched) = golden::diff(&committed, &current, golden::TOLERANCE);
    assert!(
        changes.is_empty() && unmatched.is_empty(),
        "the model's outputs moved: {changes:#?} {unmatched:?} \
         (if intended: sagittal golden --update --dir tests/golden)"
    );
    // The set holds the paper's cases and the seeded random ones.
    let labels: Vec<&str> = committed.cases.iter().map(|c| c.label.as_str()).collect();
    for needle in [
        "table 3 row 5 female",
        "case study 1 stoop at 40 deg/s",
        "random motion 5",
    ] {
        assert!(labels.contains(&needle), "{needle} missing from {labels:?}");
    }
}

/// A copy of the golden directory with one value of one case nudged by `relative`.
fn nudged_copy(dir: &Path, relative: f64) -> PathBuf {
    let mut doc: Value =
        serde_json::from_str(&std::fs::read_to_string(golden_dir().join(golden::FILE)).unwrap())
            .unwrap();
    // Table 3 row 1 male, the L5/S1 moment (channel 11) at its only instant.
    let v = &mut doc["cases"][0]["values"][0][11];
    *v = Value::from(v.as_f64().unwrap() * (1.0 + relative));
    std::fs::write(dir.join(golden::FILE), serde_json::to_vec(&doc).unwrap()).unwrap();
    dir.to_path_buf()
}

#[test]
fn golden_names_a_moved_channel_and_update_rewrites() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = nudged_copy(tmp.path(), 1e-6);
    let o = sagittal()
        .arg("golden")
        .arg("--dir")
        .arg(&dir)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    let stdout = String::from_utf8(o.stdout).unwrap();
    assert!(
        stdout.contains("table 3 row 1 male: l5s1.moment"),
        "{stdout}"
    );
    assert_eq!(
        stdout.lines().count(),
        1,
        "only the nudged channel: {stdout}"
    );

    let o = sagittal()
        .args(["golden", "--update", "--dir"])
        .arg(&dir)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0));
    assert!(String::from_utf8(o.stdout).unwrap().contains("l5s1.moment"));
    sagittal()
        .arg("golden")
        .arg("--dir")
        .arg(&dir)
        .assert()
        .code(0);
}

#[test]
fn diff_compares_golden_sets_and_reports() {
    let tmp = tempfile::tempdir().unwrap();
    let nudged = nudged_copy(tmp.path(), 1e-3).join(golden::FILE);
    let committed = golden_dir().join(golden::FILE);
    let o = sagittal()
        .arg("diff")
        .arg(&committed)
        .arg(&nudged)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8(o.stdout).unwrap().contains("l5s1.moment"));
    // Within a tolerance wider than the nudge, nothing moved.
    sagittal()
        .arg("diff")
        .arg(&committed)
        .arg(&nudged)
        .args(["--tolerance", "1e-2"])
        .assert()
        .code(0);
    sagittal()
        .arg("diff")
        .arg(&committed)
        .arg(&committed)
        .assert()
        .code(0);

    // Bad input: another schema, a malformed file, a missing one.
    let other = tmp.path().join("other.json");
    std::fs::write(&other, r#"{"schema": "sagittal/golden/0", "cases": []}"#).unwrap();
    let bad = tmp.path().join("bad.json");
    std::fs::write(&bad, "{ not json").unwrap();
    for (a, b, needle) in [
        (&committed, &other, "schema"),
        (&bad, &committed, "line 1"),
        (&committed, &tmp.path().join("missing.json"), "readable"),
    ] {
        let o = sagittal().arg("diff").arg(a).arg(b).output().unwrap();
        assert_eq!(o.status.code(), Some(2), "{a:?} {b:?}");
        let stderr = String::from_utf8(o.stderr).unwrap();
        assert!(
            stderr.contains(needle) && stderr.trim_end().lines().count() == 1,
            "{stderr}"
        );
    }
}
