//! The regression suite: the model against the committed golden files in `tests/golden/`
//! (Table 3, case study 1, seeded quasi-random postures and motions), shown to bite with the
//! seeded faults, and `sagittal golden` / `sagittal diff` end to end.
//!
//! Tolerance `golden::TOLERANCE` = 1e-9 of each channel's scale: the model is deterministic f64
//! arithmetic, so only compiler or libm differences (a few ulps, ~1e-15) may move it; any
//! change to an equation moves figures by far more.

use std::path::{Path, PathBuf};

mod support;

use sagittal_model::Link;
use sagittal_validation::regression::golden;
use sagittal_validation::Fault;
use support::sagittal;

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/golden")
}

#[test]
fn the_model_matches_the_golden_files() {
    let mut moved = vec![];
    for (name, file) in golden::compute().unwrap() {
        let path = golden_dir().join(&name);
        let text = std::fs::read_to_string(&path).unwrap();
        let old = golden::Document::read(&mut serde_json::Deserializer::from_str(&text)).unwrap();
        golden::check_schema(&old, path.display()).unwrap();
        let changes = golden::compare(
            &old,
            &golden::Document::of(&file).unwrap(),
            golden::TOLERANCE,
        );
        moved.extend(
            changes
                .listed
                .into_iter()
                .map(|c| format!("{name}: {} by {:e}", c.path, c.max_rel)),
        );
    }
    assert!(
        moved.is_empty(),
        "golden channels moved (run `sagittal golden --update` if intended):\n{}",
        moved.join("\n")
    );
}

/// Every seeded fault moves some golden channel beyond the tolerance.
#[test]
fn every_seeded_fault_moves_the_golden_channels() {
    let reference = golden::compute().unwrap();
    let mut faults = Fault::ALL.to_vec();
    faults.push(Fault::SegmentWeightDropped(Link::Torso));
    for fault in faults {
        let broken = golden::compute_with(Some(fault)).unwrap();
        let moved: usize = reference
            .iter()
            .map(|(name, file)| {
                golden::compare(
                    &golden::Document::of(file).unwrap(),
                    &golden::Document::of(&broken[name]).unwrap(),
                    golden::TOLERANCE,
                )
                .total
            })
            .sum();
        assert!(moved > 0, "{} moved no channel", fault.name());
    }
}

#[test]
fn golden_check_passes_and_diff_reports_a_moved_channel() {
    sagittal()
        .args(["golden", "--dir"])
        .arg(golden_dir())
        .assert()
        .success();
    let dir = tempfile::tempdir().unwrap();
    let a = dir.path().join("a.json");
    let b = dir.path().join("b.json");
    std::fs::write(&a, r#"{"schema":"sagittal/golden/1","cases":{"c":{"ankle.fy":[700.0, 710.0],"l5s1.compression":[3000.0]}}}"#).unwrap();
    std::fs::write(&b, r#"{"schema":"sagittal/golden/1","cases":{"c":{"ankle.fy":[700.0, 710.5],"l5s1.compression":[3000.0]}}}"#).unwrap();
    sagittal().arg("diff").arg(&a).arg(&a).assert().success();
    let out = sagittal()
        .arg("diff")
        .arg(&a)
        .arg(&b)
        .assert()
        .code(1)
        .get_output()
        .stdout
        .clone();
    let text = String::from_utf8(out).unwrap();
    assert!(
        text.contains("cases.c.ankle.fy") && !text.contains("compression"),
        "{text}"
    );
    // A looser tolerance accepts it: 0.5 N of 710 N is 7e-4.
    sagittal()
        .arg("diff")
        .arg(&a)
        .arg(&b)
        .args(["--tolerance", "1e-3"])
        .assert()
        .success();
    // Directories compare file by file.
    sagittal()
        .arg("diff")
        .arg(golden_dir())
        .arg(golden_dir())
        .assert()
        .success();
}

#[test]
fn golden_and_diff_reject_bad_files_with_exit_code_2() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.json");
    std::fs::write(&bad, "{ not json").unwrap();
    let out = sagittal()
        .arg("diff")
        .arg(&bad)
        .arg(&bad)
        .assert()
        .code(2)
        .get_output()
        .stderr
        .clone();
    let err = String::from_utf8(out).unwrap();
    assert!(
        err.contains("bad.json line 1") && err.lines().count() == 1,
        "{err}"
    );
    sagittal()
        .args(["diff", "/nonexistent.json", "/nonexistent.json"])
        .assert()
        .code(2);
    sagittal()
        .arg("diff")
        .arg(&bad)
        .arg(&bad)
        .args(["--tolerance", "x"])
        .assert()
        .code(2);
    // Documents of different schema versions are refused, not compared.
    let old = dir.path().join("old.json");
    std::fs::write(&old, r#"{"schema":"sagittal/golden/0","cases":{}}"#).unwrap();
    let good = golden_dir().join("fig5.json");
    let out = sagittal()
        .arg("diff")
        .arg(&old)
        .arg(&good)
        .assert()
        .code(2)
        .get_output()
        .stderr
        .clone();
    let err = String::from_utf8(out).unwrap();
    assert!(
        err.contains("schema") && err.contains("sagittal/golden/0"),
        "{err}"
    );
    // A golden set of another schema version is refused, not compared.
    let other = dir.path().join("golden");
    std::fs::create_dir(&other).unwrap();
    for (name, _) in golden::compute().unwrap() {
        std::fs::write(
            other.join(name),
            r#"{"schema":"sagittal/golden/0","cases":{}}"#,
        )
        .unwrap();
    }
    let out = sagittal()
        .args(["golden", "--dir"])
        .arg(&other)
        .assert()
        .code(2)
        .get_output()
        .stderr
        .clone();
    assert!(String::from_utf8(out)
        .unwrap()
        .contains("sagittal/golden/1"));
}

/// Outside the repository `golden` says what it needs — the golden directory, from the
/// repository's root or by `--dir` — not that `tests/golden/fig5.json` is an invalid file.
#[test]
fn golden_outside_the_repository_names_what_it_needs() {
    let elsewhere = tempfile::tempdir().unwrap();
    for args in [&["golden"][..], &["golden", "--update"][..]] {
        let out = sagittal()
            .args(args)
            .current_dir(elsewhere.path())
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(
            stderr.contains("--dir")
                && stderr.contains("tests/golden")
                && stderr.contains("repository's root")
                && !stderr.contains("fig5.json"),
            "{args:?}: {stderr}"
        );
        assert_eq!(std::fs::read_dir(elsewhere.path()).unwrap().count(), 0);
    }
}
