//! The figures README.md quotes from a run, checked against what the current tree prints:
//! Table 3's summary and the ranges its findings quote, Fig. 5's table and peaks, and the model-against-engine table with the
//! seeded faults' range, and the constraint probe's convergence in dt (observed orders and
//! Richardson extrapolations). A change to the model that moves one fails here until README is
//! updated with the command's new output (the speed table is the machine's, not the tree's,
//! and lives in BENCHMARKS.md).

mod support;

use serde_json::Value;
use support::{json, sagittal};

fn readme() -> String {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../README.md");
    // README writes minus signs as U+2212; the program prints ASCII.
    std::fs::read_to_string(path).unwrap().replace('−', "-")
}

/// The body rows of README's Markdown table whose header starts with `header`, as cells.
fn table(readme: &str, header: &str) -> Vec<Vec<String>> {
    let mut lines = readme.lines().skip_while(|l| !l.starts_with(header));
    assert!(lines.next().is_some(), "README has no table {header:?}");
    lines
        .skip(1)
        .take_while(|l| l.starts_with('|'))
        .map(|l| {
            l.trim_matches('|')
                .split(" | ")
                .map(|c| c.trim().to_string())
                .collect()
        })
        .collect()
}

#[test]
fn readme_table3_summary_is_what_reproduce_table3_prints() {
    let report = json(&["reproduce", "table3", "--json"]);
    let rows = table(&readme(), "| reading | mean");
    let summary = report["summary"].as_array().unwrap();
    assert_eq!(rows.len(), summary.len());
    for (row, s) in rows.iter().zip(summary) {
        let f = |k: &str| format!("{:.3}", s[k].as_f64().unwrap());
        let expected = vec![
            format!(
                "{} / {}",
                s["trunk_split"].as_str().unwrap(),
                s["anthropometry"].as_str().unwrap()
            ),
            f("mean_abs_log_ratio"),
            f("mean_ratio"),
            f("worst_ratio"),
        ];
        assert_eq!(
            row, &expected,
            "README's Table 3 summary: run `reproduce table3`"
        );
    }
}

/// The smallest and largest `key` over the readings of the Table 3 `rows` (of `sex`, or both).
fn table3_range(report: &Value, rows: &[u64], sex: Option<&str>, key: &str) -> (f64, f64) {
    report["entries"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|e| rows.contains(&e["row"].as_u64().unwrap()))
        .filter(|e| sex.is_none_or(|s| e["sex"] == s))
        .flat_map(|e| e["readings"].as_array().unwrap())
        .map(|r| r[key].as_f64().unwrap())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |a, v| {
            (a.0.min(v), a.1.max(v))
        })
}

#[test]
fn readme_table3_ranges_are_what_reproduce_table3_prints() {
    let report = json(&["reproduce", "table3", "--json"]);
    // The findings are a bulleted list: its lines joined as a renderer joins them.
    let readme = readme().split_whitespace().collect::<Vec<_>>().join(" ");
    let ratios = |rows: &[u64]| {
        let (lo, hi) = table3_range(&report, rows, None, "ratio");
        format!("{lo:.2}–{hi:.2}")
    };
    let paper = |sex: &str| {
        report["entries"]
            .as_array()
            .unwrap()
            .iter()
            .find(|e| e["row"] == 5 && e["sex"] == sex)
            .map(|e| e["paper"].as_f64().unwrap())
            .unwrap()
    };
    let loads = |sex: &str| {
        let (lo, hi) = table3_range(&report, &[5], Some(sex), "max_load");
        format!("{sex} {lo:.0}–{hi:.0} N against {:.1} N", paper(sex))
    };
    for quoted in [
        format!(
            "Rows 1 to 4 come within {} of the paper under every reading",
            ratios(&[1, 2, 3, 4])
        ),
        format!(
            "(row 2, the least certain of docs/model.md's reading, within {}; row 4 within {})",
            ratios(&[2]),
            ratios(&[4])
        ),
        format!("({}; {})", loads("male"), loads("female")),
    ] {
        assert!(
            readme.contains(&quoted),
            "README's Table 3 findings: expected {quoted:?} (run `reproduce table3`)"
        );
    }
}

#[test]
fn readme_fig5_table_and_peaks_are_what_reproduce_fig5_prints() {
    let report = json(&["reproduce", "fig5", "--json"]);
    let readme = readme();
    let rows = table(&readme, "| trunk (deg) | static (N)");
    let points = report["paper_angles"].as_array().unwrap();
    assert_eq!(rows.len(), points.len());
    let c = |v: &Value| v.as_f64().unwrap();
    for (row, p) in rows.iter().zip(points) {
        let st = c(&p["static_compression"]);
        let mut expected = vec![format!("{:.0}", c(&p["trunk_angle"])), format!("{st:.1}")];
        for d in p["dynamic"].as_array().unwrap() {
            let dynamic = c(&d["compression"]);
            expected.push(format!(
                "{dynamic:.1} ({:+.1}%)",
                100.0 * (dynamic / st - 1.0)
            ));
        }
        assert_eq!(
            row, &expected,
            "README's Fig. 5 table: run `reproduce fig5`"
        );
    }
    let (st, peaks) = (&report["static_peak"], report["peaks"].as_array().unwrap());
    let quoted = format!(
        "Peaks: static {:.0} N at {:.0}°; 25 deg/s {:.0} N and 40 deg/s {:.0} N, both at {:.0}° \
         (phase {:.2}",
        c(&st["compression"]),
        c(&st["trunk_angle"]),
        c(&peaks[0]["compression"]),
        c(&peaks[1]["compression"]),
        c(&peaks[0]["trunk_angle"]),
        c(&peaks[0]["phase"])
    );
    assert_eq!(peaks[0]["trunk_angle"], peaks[1]["trunk_angle"]);
    assert!(
        readme.replace('\n', " ").contains(&quoted),
        "README's Fig. 5 peaks: expected {quoted:?}"
    );
}

#[test]
fn readme_validation_table_and_fault_range_are_what_validate_prints() {
    // README's run: `validate --faults` at its defaults (seed 1988). The faults are extra
    // cases; they leave the sections as the plain run has them.
    let dir = tempfile::tempdir().unwrap();
    let run = sagittal()
        .args(["validate", "--faults", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert_eq!(
        run.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let report: Value =
        serde_json::from_slice(&std::fs::read(dir.path().join("report.json")).unwrap()).unwrap();
    let readme = readme();
    let rows = table(
        &readme,
        "| section | probe | cases | largest relative error",
    );
    let sections = report["sections"].as_array().unwrap();
    assert_eq!(rows.len(), sections.len());
    for (row, s) in rows.iter().zip(sections) {
        assert_eq!(row[0], s["name"].as_str().unwrap());
        assert_eq!(row[2], s["cases"].to_string(), "{}: cases", row[0]);
        let error = format!("{:.1e}", s["max_relative_error"].as_f64().unwrap());
        assert_eq!(row[3], error, "{}: README's largest relative error", row[0]);
        assert_eq!(row[5], if s["pass"] == true { "pass" } else { "fail" });
    }
    let errors: Vec<f64> = report["faults"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["error"].as_f64().unwrap())
        .collect();
    let (lo, hi) = errors
        .iter()
        .fold((f64::INFINITY, 0.0f64), |a, &e| (a.0.min(e), a.1.max(e)));
    let quoted = format!("(errors from {lo:.2e} to {hi:.2e} against 1e-6)");
    assert!(
        readme.replace('\n', " ").contains(&quoted),
        "README's fault range: expected {quoted:?}"
    );
    assert_eq!(
        readme_convergence(&readme),
        convergence_sentence(&report),
        "README's convergence of the constraint probe: run `validate --faults`"
    );
}

/// README's sentence on the constraint probe's convergence in dt, as one line.
fn readme_convergence(readme: &str) -> String {
    let flat = readme.replace('\n', " ");
    let start = flat
        .find("The constraint probe's observed order on")
        .expect("README quotes the constraint probe's observed order");
    let end = start + flat[start..].find(" relative.").expect("sentence ends") + " relative.".len();
    flat[start..end].to_string()
}

/// The same sentence made from the run's convergence records, in README's rounding: the
/// range of the observed orders of the worst relative error to two decimals and the range of
/// its Richardson extrapolations to dt → 0 to two significant digits, over the convergence
/// cases.
fn convergence_sentence(report: &Value) -> String {
    let cases = report["convergence"].as_array().unwrap();
    let range = |key: &str| {
        cases
            .iter()
            .map(|c| c["relative_error"][key].as_f64().expect(key))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |a, v| {
                (a.0.min(v), a.1.max(v))
            })
    };
    let (order_lo, order_hi) = range("observed_order");
    let (extra_lo, extra_hi) = range("extrapolated");
    format!(
        "The constraint probe's observed order on the {} motions is {order_lo:.2}–{order_hi:.2}, \
         the discrepancy extrapolated to dt → 0 from {extra_lo:.1e} to {extra_hi:.1e} relative.",
        cases.len(),
    )
}
