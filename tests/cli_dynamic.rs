//! `sagittal dynamic`, `sagittal max-load --dynamic` and `sagittal reproduce fig5` end to end:
//! the JSON schema, CSV and SVG outputs, motion files in both formats and both fits, and every
//! class of bad motion input — one line naming the option or the file's line and column, exit
//! code 2, no panic.

use std::io::Write as _;

mod support;

use support::{json, rejected, sagittal};

const STOOP: [&str; 6] = [
    "--from",
    "90,90,0,-90,-90,-90",
    "--to",
    "90,90,80,-90,-90,-90",
    "--mean-velocity",
    "25",
];

fn file(dir: &tempfile::TempDir, name: &str, text: &str) -> String {
    let path = dir.path().join(name);
    std::fs::File::create(&path)
        .unwrap()
        .write_all(text.as_bytes())
        .unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn dynamic_json_has_samples_with_link_rates_joints_and_l5s1() {
    let mut args = vec!["dynamic", "--load", "300", "--samples", "9", "--json"];
    args.extend_from_slice(&STOOP);
    let v = json(&args);
    assert_eq!(v["schema"], "sagittal/dynamic/2");
    let samples = v["samples"].as_array().unwrap();
    assert_eq!(samples.len(), 9);
    assert_eq!(samples[0]["t"].as_f64(), Some(0.0));
    assert!(
        (samples[8]["t"].as_f64().unwrap() - 3.2).abs() < 1e-12,
        "T = 80°/25 deg/s"
    );
    let mid = &samples[4];
    let torso = &mid["links"][4];
    assert_eq!(torso["name"], "torso");
    // At the middle of the cycloid: ω = 2·ω̄ = 50 deg/s, α = 0, θ = 40°.
    assert!((torso["omega"].as_f64().unwrap() - 50.0).abs() < 1e-9);
    assert!(torso["alpha"].as_f64().unwrap().abs() < 1e-9);
    assert!((torso["angle"].as_f64().unwrap() - 40.0).abs() < 1e-9);
    assert_eq!(mid["joints"].as_array().unwrap().len(), 7);
    for key in [
        "compression",
        "muscle_force",
        "shear",
        "limit",
        "within_limit",
    ] {
        assert!(!mid["l5s1"][key].is_null(), "{key}");
    }
    assert_eq!(v["links"].as_array().unwrap().len(), 8);
    assert_eq!(v["load"]["force"].as_f64(), Some(300.0));
    let peak_t = v["peak"]["t"].as_f64().unwrap();
    assert!(peak_t > 0.0 && peak_t < 1.6, "peak early: {peak_t}");
    assert_eq!(v["motion"]["form"], "from-to");
}

#[test]
fn dynamic_writes_csv_and_plot_and_prints_a_table() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("lift.csv");
    let svg = dir.path().join("lift.svg");
    let mut args = vec![
        "dynamic",
        "--load",
        "300",
        "--step",
        "0.1",
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ];
    args.extend_from_slice(&STOOP);
    let out = sagittal()
        .args(&args)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let text = String::from_utf8(out).unwrap();
    assert!(
        text.contains("ω (deg/s)") && text.contains("Peak compression"),
        "{text}"
    );
    let table = std::fs::read_to_string(&csv).unwrap();
    let mut lines = table.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[0], "t");
    assert!(
        header.contains(&"torso_omega")
            && header.contains(&"l5s1_moment")
            && header.contains(&"l5s1_compression")
    );
    assert_eq!(lines.count(), 33, "0 to 3.2 s every 0.1 s");
    let svg = std::fs::read_to_string(&svg).unwrap();
    assert!(svg.contains("<svg") && svg.contains("compression"));
}

#[test]
fn max_load_dynamic_is_below_the_static_one_at_the_worst_posture() {
    let mut args = vec!["max-load", "--dynamic", "--step", "0.02", "--json"];
    args.extend_from_slice(&STOOP);
    let dynamic = json(&args);
    let w = dynamic["max_load"].as_f64().unwrap();
    let peak = dynamic["peak"]["compression"].as_f64().unwrap();
    assert!(
        (peak - 5670.0).abs() < 1e-9 * 5670.0,
        "peak {peak} with the largest load"
    );
    // Every static posture of the lift allows at least as much as the whole lift does.
    let st = json(&["max-load", "--posture", "90,90,5,-90,-90,-90", "--json"]);
    assert!(st["max_load"].as_f64().unwrap() > w);
}

#[test]
fn motion_files_in_csv_and_json_are_fitted_with_a_residual() {
    let dir = tempfile::tempdir().unwrap();
    // Samples of the stoop lift's own cycloid: the Slote–Stone fit reproduces them exactly.
    let mut csv = String::from("t,theta1,theta2,theta8,theta5,theta6,theta7\n");
    let mut json_rows = vec![];
    for k in 0..=8 {
        let s = k as f64 / 8.0;
        let angle = 80.0 * (s - (std::f64::consts::TAU * s).sin() / std::f64::consts::TAU);
        let t = 3.2 * s;
        csv.push_str(&format!("{t},90,90,{angle},-90,-90,-90\n"));
        json_rows.push(format!(r#"{{"t":{t},"theta1":90,"theta2":90,"theta8":{angle},"theta5":-90,"theta6":-90,"theta7":-90}}"#));
    }
    let csv_path = file(&dir, "lift.csv", &csv);
    let json_path = file(&dir, "lift.json", &format!("[{}]", json_rows.join(",")));
    for path in [&csv_path, &json_path] {
        let v = json(&["dynamic", "--motion", path, "--load", "300", "--json"]);
        assert_eq!(v["motion"]["form"], "samples");
        assert_eq!(v["motion"]["fit"], "slote-stone");
        let trunk = &v["motion"]["residual"][2];
        assert_eq!(trunk["angle"], "theta8");
        assert!(trunk["max"].as_f64().unwrap() < 1e-9, "{trunk}");
    }
    let v = json(&[
        "dynamic",
        "--motion",
        &csv_path,
        "--motion-fit",
        "spline",
        "--json",
    ]);
    assert_eq!(v["motion"]["fit"], "spline");
    let r = v["motion"]["residual"][2]["rms"].as_f64().unwrap();
    assert!(r.is_finite() && r < 5.0, "spline residual {r}°");
}

/// One rule for CSV and JSON motions (docs/usage.md): a leading byte-order mark is skipped (the
/// same document as without it), and a column or key beyond the seven, or one repeated, is
/// refused by name. Before, a BOM made CSV's first column `\u{feff}t` ("a column named t"),
/// JSON's first byte a syntax error, and an extra CSV column was silently ignored.
#[test]
fn motion_files_follow_one_rule_for_a_bom_and_extra_columns() {
    let dir = tempfile::tempdir().unwrap();
    let header = "t,theta1,theta2,theta8,theta5,theta6,theta7";
    let rows = "0,90,90,0,-90,-90,-90\n1,90,90,40,-90,-90,-90\n2,90,90,80,-90,-90,-90\n";
    let json_rows = (0..3)
        .map(|k| {
            format!(
                r#"{{"t":{k},"theta1":90,"theta2":90,"theta8":{},"theta5":-90,"theta6":-90,"theta7":-90}}"#,
                40 * k
            )
        })
        .collect::<Vec<_>>()
        .join(",");
    let run = |path: &str| json(&["dynamic", "--motion", path, "--json"]);
    let csv = file(&dir, "m.csv", &format!("{header}\n{rows}"));
    let csv_bom = file(&dir, "bom.csv", &format!("\u{feff}{header}\n{rows}"));
    let js = file(&dir, "m.json", &format!("[{json_rows}]"));
    let js_bom = file(&dir, "bom.json", &format!("\u{feff}[{json_rows}]"));
    assert_eq!(run(&csv)["samples"], run(&csv_bom)["samples"]);
    assert_eq!(run(&js)["samples"], run(&js_bom)["samples"]);
    assert_eq!(run(&csv)["samples"], run(&js)["samples"]);
    for (name, text, needle) in [
        (
            "extra.csv",
            format!("{header},frame\n0,90,90,0,-90,-90,-90,1\n1,90,90,40,-90,-90,-90,2\n"),
            "column 'frame'",
        ),
        (
            "twice.csv",
            format!("{header},theta8\n0,90,90,0,-90,-90,-90,0\n1,90,90,40,-90,-90,-90,40\n"),
            "repeats",
        ),
        (
            "extra.json",
            json_rows.replacen(r#""t":0,"#, r#""t":0,"frame":1,"#, 1),
            "frame",
        ),
    ] {
        let text = if name.ends_with(".json") {
            format!("[{text}]")
        } else {
            text
        };
        let path = file(&dir, name, &text);
        let err = rejected(&["dynamic", "--motion", &path, "--json"]);
        assert!(err.contains("--motion"), "{name}: {err}");
        assert!(err.contains(needle), "{name}: {err}");
    }
}

#[test]
fn reproduce_fig5_gives_a_table_json_and_a_plot() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("fig5.svg");
    let out = sagittal()
        .args(["reproduce", "fig5", "--plot", svg.to_str().unwrap()])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let text = String::from_utf8(out).unwrap();
    assert!(
        text.contains("dynamic 40 deg/s") && text.contains("peak"),
        "{text}"
    );
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    let v = json(&["reproduce", "fig5", "--json"]);
    assert_eq!(v["paper_angles"].as_array().unwrap().len(), 5);
    assert_eq!(v["curve"].as_array().unwrap().len(), 81);
}

#[test]
fn bad_motion_input_names_the_option_or_the_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    let header = "t,theta1,theta2,theta8,theta5,theta6,theta7\n";
    let missing = file(
        &dir,
        "missing.csv",
        "t,theta1,theta2,theta8,theta5,theta6\n0,90,90,0,-90,-90\n1,90,90,80,-90,-90\n",
    );
    let word = file(
        &dir,
        "word.csv",
        &format!("{header}0,90,90,0,-90,-90,-90\n1,90,ninety,80,-90,-90,-90\n"),
    );
    let nan = file(
        &dir,
        "nan.csv",
        &format!("{header}0,90,90,0,-90,-90,-90\n1,90,90,NaN,-90,-90,-90\n"),
    );
    let backwards = file(
        &dir,
        "back.csv",
        &format!(
            "{header}0,90,90,0,-90,-90,-90\n1,90,90,40,-90,-90,-90\n0.5,90,90,80,-90,-90,-90\n"
        ),
    );
    let single = file(&dir, "one.csv", &format!("{header}0,90,90,0,-90,-90,-90\n"));
    let short_row = file(
        &dir,
        "short.csv",
        &format!("{header}0,90,90,0,-90,-90,-90\n1,90,90\n"),
    );
    let bad_json = file(&dir, "bad.json", "[{\"t\": 0, \"theta1\": 90}]");
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (vec!["--motion", &missing], vec!["line 1", "theta7"]),
        (
            vec!["--motion", &word],
            vec!["line 3", "column theta2", "'ninety'"],
        ),
        (
            vec!["--motion", &nan],
            vec!["line 3", "column theta8", "finite"],
        ),
        (
            vec!["--motion", &backwards],
            vec!["line 4", "t", "after the previous"],
        ),
        (vec!["--motion", &single], vec!["at least two"]),
        (vec!["--motion", &short_row], vec!["line 3"]),
        (vec!["--motion", &bad_json], vec!["line 1", "theta2"]),
        (
            vec!["--motion", "/nonexistent/lift.csv"],
            vec!["--motion", "readable"],
        ),
        (
            vec![
                "--from",
                "90,90,0,-90,-90,-90",
                "--to",
                "90,90,80,-90,-90,-90",
                "--duration",
                "0",
            ],
            // Held to the range where the accelerations stay finite (docs/limits.md).
            vec!["--duration", "a movement time from 0.001 s"],
        ),
        (
            vec![
                "--from",
                "90,90,0,-90,-90,-90",
                "--to",
                "90,90,80,-90,-90,-90",
                "--duration",
                "-1",
            ],
            vec!["--duration", "-1"],
        ),
        (
            vec![
                "--from",
                "90,90,0,-90,-90,-90",
                "--to",
                "90,90,80,-90,-90,-90",
                "--duration",
                "nan",
            ],
            vec!["--duration", "'nan'"],
        ),
        (
            vec![
                "--from",
                "90,90,0,-90,-90,-90",
                "--to",
                "90,90,80,-90,-90,-90",
                "--mean-velocity",
                "0",
            ],
            vec!["--mean-velocity", "greater than 0"],
        ),
        (
            vec![
                "--from",
                "90,90,40,-90,-90,-90",
                "--to",
                "90,90,40,-90,-90,-90",
                "--mean-velocity",
                "25",
            ],
            vec!["--mean-velocity", "θ8 changes"],
        ),
        (
            vec![
                "--from",
                "90,90,0,-90,-90,-90",
                "--to",
                "90,90,80,-90,-90,-90",
                "--duration",
                "1",
                "--step",
                "0",
            ],
            vec!["--step", "greater than 0"],
        ),
        (
            vec![
                "--from",
                "90,90,0,-90,-90,-90",
                "--to",
                "90,90,80,-90,-90,-90",
                "--duration",
                "1",
                "--samples",
                "1",
            ],
            vec!["--samples", "at least 2"],
        ),
        (
            vec![
                "--from",
                "90,90,0,-90,-90,-90",
                "--to",
                "90,90,80,-90,-90,-90",
                "--duration",
                "1",
                "--samples",
                "many",
            ],
            vec!["--samples", "'many'"],
        ),
        (
            vec![
                "--from",
                "90,90,0,-90,-90,-90",
                "--to",
                "90,90,80,-90,-90,-90",
            ],
            vec!["--duration", "--mean-velocity"],
        ),
        (
            vec![
                "--from",
                "90,90,0,-90,-90,-90",
                "--to",
                "90,90,80,-90,-90",
                "--duration",
                "1",
            ],
            vec!["--to", "5 values"],
        ),
        (
            vec![
                "--from",
                "90,90,0,-90,-90,-90",
                "--to",
                "90,90,80,-90,-90,150",
                "--duration",
                "1",
            ],
            vec!["t = 0.5 s", "wrist", "--allow-any-posture"],
        ),
        (vec![], vec!["motion", "--from"]),
    ];
    for (extra, needles) in cases {
        let mut args = vec!["dynamic"];
        args.extend_from_slice(&extra);
        let err = rejected(&args);
        for n in needles {
            assert!(err.contains(n), "{extra:?}: {n:?} not in {err:?}");
        }
    }
    // The same checks guard max-load --dynamic.
    let err = rejected(&["max-load", "--dynamic", "--motion", &word]);
    assert!(err.contains("column theta2"));
    rejected(&["max-load", "--dynamic", "--posture", "90,90,90,-90,-90,-90"]);
    rejected(&["max-load"]);
}

/// The peak and the largest safe load come from the whole motion: the printed instants
/// (`--samples`, `--step`) change neither. Two instants (the start and the end, where the
/// stoop's accelerations vanish) and 500 give the same figures to the last bit, and the
/// JSON says how they were found. A report that took them from the printed instants would
/// give a higher safe load at 2 (5 instants gave 404.3 N against 394.9 N at 1 ms).
#[test]
fn the_safe_load_and_peak_do_not_depend_on_the_printed_instants() {
    let stoop = [
        "--from",
        "90,90,0,-90,-90,-90",
        "--to",
        "90,90,80,-90,-90,-90",
        "--duration",
        "2",
    ];
    let run = |command: &str, samples: &str| {
        let mut args = vec![command, "--samples", samples, "--json"];
        if command == "max-load" {
            args.push("--dynamic");
        } else {
            args.extend(["--load", "300"]);
        }
        args.extend_from_slice(&stoop);
        json(&args)
    };
    let (few, many) = (run("max-load", "2"), run("max-load", "500"));
    assert_eq!(few["samples"].as_array().unwrap().len(), 2);
    assert_eq!(few["max_load"], many["max_load"]);
    let w = few["max_load"].as_f64().unwrap();
    assert!((394.0..396.0).contains(&w), "largest safe load {w}");
    assert_eq!(
        few["max_load_search"]["limited_at_t"],
        many["max_load_search"]["limited_at_t"]
    );
    let (few, many) = (run("dynamic", "2"), run("dynamic", "500"));
    assert_eq!(few["peak"]["compression"], many["peak"]["compression"]);
    assert_eq!(few["peak"]["t"], many["peak"]["t"]);
    let found_by = &few["peak"]["found_by"];
    assert_eq!(
        found_by["method"],
        "dense sampling + golden-section refinement"
    );
    assert!(found_by["dense_instants"].as_u64().unwrap() >= 4097);
    // The peak lies between the two printed instants, above both.
    let peak = few["peak"]["compression"].as_f64().unwrap();
    for s in few["samples"].as_array().unwrap() {
        assert!(s["l5s1"]["compression"].as_f64().unwrap() < peak);
    }
}

/// With a motion file and neither `--samples` nor `--step`, the printed instants are the
/// file's own timestamps (unevenly spaced here); `--samples` still chooses others.
#[test]
fn a_motion_file_prints_its_own_timestamps_by_default() {
    let dir = tempfile::tempdir().unwrap();
    let times = [0.0, 0.3, 0.45, 1.1, 1.6, 2.0, 2.7];
    let mut csv = String::from("t,theta1,theta2,theta8,theta5,theta6,theta7\n");
    for &t in &times {
        let s: f64 = t / 2.7;
        let angle = 80.0 * (s - (std::f64::consts::TAU * s).sin() / std::f64::consts::TAU);
        csv.push_str(&format!("{t},90,90,{angle},-90,-90,-90\n"));
    }
    let path = file(&dir, "uneven.csv", &csv);
    let v = json(&["dynamic", "--load", "200", "--motion", &path, "--json"]);
    let printed: Vec<f64> = v["samples"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["t"].as_f64().unwrap())
        .collect();
    assert_eq!(printed, times);
    let v = json(&[
        "dynamic",
        "--load",
        "200",
        "--motion",
        &path,
        "--samples",
        "3",
        "--json",
    ]);
    assert_eq!(v["samples"].as_array().unwrap().len(), 3);
}

/// Every failed posture check is said in a `note:` line: `static` (a posture that is not
/// balanced: the case that used to print only "within the limit"), `max-load` on a posture,
/// and `dynamic` with the instants it fails at.
#[test]
fn failed_posture_checks_are_said_in_notes() {
    let text = |args: &[&str]| {
        let out = sagittal()
            .args(args)
            .assert()
            .success()
            .get_output()
            .stdout
            .clone();
        String::from_utf8(out).unwrap()
    };
    let st = text(&["static", "--posture", "90,90,0,0,0,0", "--load", "140"]);
    assert!(
        st.contains("note: posture check failed: not balanced"),
        "{st}"
    );
    let ml = text(&["max-load", "--posture", "90,90,0,0,0,0"]);
    assert!(
        ml.contains("note: posture check failed: not balanced"),
        "{ml}"
    );
    // The load behind L5/S1: the arms swung back.
    let behind = text(&[
        "static",
        "--posture",
        "90,90,45,-150,-145,-140",
        "--load",
        "200",
    ]);
    assert!(
        behind.contains("note: posture check failed: load not in front of L5/S1"),
        "{behind}"
    );
    // Upright, the arms reaching forward: a lift held in front, every check passed.
    let balanced = text(&["static", "--posture", "90,90,90,-45,60,60", "--load", "100"]);
    assert!(!balanced.contains("posture check failed"), "{balanced}");
    // Upright with the arms hanging: balanced, but the grip over L5/S1 and the ankle, the
    // moment zero: no lift held in front.
    let hanging = text(&[
        "static",
        "--posture",
        "90,90,90,-90,-90,-90",
        "--load",
        "100",
    ]);
    assert!(!hanging.contains("not balanced"), "{hanging}");
    for failed in ["load not in front", "not extensor", "nearer than 25 cm"] {
        assert!(hanging.contains(failed), "{failed}: {hanging}");
    }
    let dy = text(&[
        "dynamic",
        "--load",
        "300",
        "--from",
        "90,90,0,-90,-90,-90",
        "--to",
        "90,90,80,-90,-90,-90",
        "--duration",
        "2",
    ]);
    assert!(
        dy.contains("note: posture check failed: not balanced") && dy.contains("printed instants"),
        "{dy}"
    );
}
