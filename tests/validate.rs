//! `sagittal validate` end to end: the report's files, its reproducibility (the same seed
//! gives a byte-identical report.json), every seeded fault caught, and bad input (exit 2,
//! the earlier report left intact).

mod support;

use serde_json::Value;
use std::path::Path;
use support::sagittal;

fn validate(out: &Path, extra: &[&str]) -> std::process::Output {
    sagittal()
        .args(["validate", "--cases", "8", "--out"])
        .arg(out)
        .args(extra)
        .output()
        .expect("runs")
}

#[test]
fn the_report_is_complete_reproducible_and_catches_every_fault() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b, c) = (
        dir.path().join("a"),
        dir.path().join("b"),
        dir.path().join("c"),
    );
    let run_a = validate(&a, &["--seed", "7", "--faults"]);
    assert_eq!(
        run_a.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&run_a.stderr)
    );
    let run_b = validate(&b, &["--seed", "7", "--faults"]);
    assert_eq!(run_b.status.code(), Some(0));
    let ja = std::fs::read(a.join("report.json")).unwrap();
    let jb = std::fs::read(b.join("report.json")).unwrap();
    assert!(
        ja == jb,
        "report.json differs between two runs with one seed"
    );
    for f in ["report.md", "index.html", "timing.json"] {
        assert!(a.join(f).is_file(), "{f} missing");
    }

    let report: Value = serde_json::from_slice(&ja).unwrap();
    assert_eq!(report["schema"], "sagittal/validate/2");
    assert_eq!(report["pass"], true);
    assert_eq!(report["metadata"]["seed"], 7);
    assert_eq!(report["metadata"]["precision"], "f64");
    let sections = report["sections"].as_array().unwrap();
    assert_eq!(sections.len(), 5);
    for s in sections {
        // The replay measures the joint moments it needed, no forces: seven channels.
        let channels = if s["name"] == "replay-motion" { 7 } else { 23 };
        assert_eq!(
            s["channels"].as_array().unwrap().len(),
            channels,
            "{}",
            s["name"]
        );
        assert!(
            s["worst_case"]["case"]["args"]
                .as_str()
                .unwrap()
                .contains("--posture")
                || s["worst_case"]["case"]["args"]
                    .as_str()
                    .unwrap()
                    .contains("--from")
        );
    }
    // Every fault: caught, its error above the tolerance it is judged by.
    let faults = report["faults"].as_array().unwrap();
    assert_eq!(faults.len(), 10);
    for f in faults {
        assert_eq!(f["detected"], true, "{f}");
        assert!(f["error"].as_f64().unwrap() > f["tolerance"].as_f64().unwrap());
    }
    // Through the replay too: every fault that changes a joint moment fails the
    // replay-motion section; those that change none (the compression rule's) cannot show in
    // a replay, which measures moments only.
    for f in faults {
        let replay = &f["replay"];
        let compression_rule = f["name"].as_str().unwrap().starts_with("compression")
            || f["name"] == "erector-lever-arm-5.5cm";
        assert_eq!(replay["visible"], !compression_rule, "{f}");
        if !compression_rule {
            assert_eq!(replay["detected"], true, "{f}");
            assert!(
                replay["error_over_tolerance"].as_f64().unwrap() > 1.0
                    || replay["diverged_cases"].as_u64().unwrap() > 0,
                "{f}"
            );
        }
    }
    // The replay's sweep: both discrepancies shrink as dt halves on every case, at an
    // observed order that is not a stall (an order near 0: a floor, or an error of the
    // model's moments). Not a band around 1: where the 4 ms replay strays tenths of a radian
    // on a fast motion (seed 7's random motion 3: 0.27 rad, the divergence limit is 0.5) the
    // coarse pair is outside the asymptotic range, and the orders read 3.0 and 0.63 there.
    let replay = report["replay_convergence"].as_array().unwrap();
    assert!(replay.len() >= 6);
    for c in replay {
        for key in ["feedback_share", "tracking_error"] {
            let e: Vec<f64> = c[key]["engine"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            assert!(e[0] < e[1] && e[1] < e[2], "{}: {key} {e:?}", c["case"]);
            let p = c[key]["observed_order"].as_f64().unwrap();
            assert!(p >= 0.5, "{}: {key} order {p}", c["case"]);
        }
    }
    // The three faults in the compression rule are among them: the engine's own L5/S1
    // stress catches each.
    for name in [
        "erector-lever-arm-5.5cm",
        "compression-along-pelvis",
        "compression-shear-swapped",
    ] {
        assert!(faults.iter().any(|f| f["name"] == name), "{name} not run");
    }
    every_reproduce_pair_reproduces(sections);
    assert!(!report["convergence"].as_array().unwrap().is_empty());
    assert!(
        report["paper"]["table3"]["entries"]
            .as_array()
            .unwrap()
            .len()
            == 10
    );

    // Self-contained HTML: inline SVG, nothing fetched.
    let html = std::fs::read_to_string(a.join("index.html")).unwrap();
    assert!(html.matches("<svg").count() >= 3);
    for fetch in ["<script", "<link", "src=\"http", "href=\"http", "@import"] {
        assert!(!html.contains(fetch), "index.html fetches: {fetch}");
    }
    let md = std::fs::read_to_string(a.join("report.md")).unwrap();
    assert!(md.contains("Overall: PASS") && md.contains("Table 3"));
    // The header counts both kinds of case; the report says what a relative error is
    // relative to, and every worst-case engine line names its probe settings: the step, and
    // for the constraint probe (the only one that iterates a solver) its iterations.
    assert!(md.contains("static cases and") && md.contains("motions over all sections"));
    assert!(md.contains("A relative error is |engine − model| over the scale"));
    for line in md
        .lines()
        .filter(|l| l.contains("sagittal simulate --probe"))
    {
        assert!(line.contains(" --dt "), "{line}");
        assert_eq!(
            line.contains(" --iterations "),
            line.contains("--probe constraint"),
            "{line}"
        );
    }
    // Case study 1 beside the project's values, in the summary and on the page.
    assert!(md.contains("Case study 1, Fig. 5") && md.contains("dynamic 40 deg/s"));
    assert!(html.contains("Case study 1, Fig. 5") && html.matches("<svg").count() >= 5);

    // Another seed draws other cases. Written through a symbolic link to `a`, an earlier
    // report: the report there is replaced whole, the link stays a link.
    std::os::unix::fs::symlink(&a, &c).unwrap();
    let run_c = validate(&c, &["--seed", "8"]);
    assert_eq!(
        run_c.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&run_c.stderr)
    );
    assert!(std::fs::symlink_metadata(&c)
        .unwrap()
        .file_type()
        .is_symlink());
    assert!(std::fs::read(a.join("report.json")).unwrap() != ja);
    let mut left: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    left.sort();
    assert_eq!(left, ["a", "b", "c"], "a temporary was left behind");
    let marker = std::fs::read_to_string(a.join(".sagittal-report")).unwrap();
    assert!(marker.starts_with("sagittal validate report\n") && marker.contains("report.json"));
}

/// The value of `channel` (`knee.moment`, `l5s1.compression`, …) at `t` in a `static`,
/// `dynamic` or `simulate` JSON document.
fn channel_at(doc: &Value, channel: &str, t: f64) -> f64 {
    let instant = match doc["samples"].as_array() {
        Some(samples) => samples
            .iter()
            .find(|s| (s["t"].as_f64().unwrap() - t).abs() <= 1e-9 * t.abs().max(1.0))
            .unwrap_or_else(|| panic!("no sample at t = {t}")),
        None => doc,
    };
    let (joint, quantity) = channel.split_once('.').unwrap();
    if quantity == "compression" || quantity == "shear" {
        return instant["l5s1"][quantity].as_f64().unwrap();
    }
    let j = instant["joints"]
        .as_array()
        .unwrap()
        .iter()
        .find(|j| j["name"] == joint)
        .unwrap();
    j[quantity].as_f64().unwrap()
}

/// Every section's worst-case pair of command lines, run as printed, gives the reported
/// model value, engine value and error at the worst channel and instant. 1e-9 relative: both
/// sides recompute the same numbers by the same code from the same printed inputs (shortest
/// round-trip decimals of every f64), so they agree to the last few ulps of a JSON number.
fn every_reproduce_pair_reproduces(sections: &[Value]) {
    let close = |a: f64, b: f64, scale: f64| (a - b).abs() <= 1e-9 * scale.max(1e-300);
    for s in sections {
        let w = &s["worst_case"];
        let p = &w["worst"];
        let (channel, t) = (p["channel"].as_str().unwrap(), p["t"].as_f64().unwrap());
        let run = |command: &str| -> f64 {
            let args: Vec<&str> = command.split(' ').skip(1).collect();
            let mut args = args;
            args.push("--json");
            channel_at(&support::json(&args), channel, t)
        };
        let model = run(w["model_command"].as_str().unwrap());
        let engine = run(w["engine_command"].as_str().unwrap());
        let (rm, re) = (p["model"].as_f64().unwrap(), p["engine"].as_f64().unwrap());
        let name = s["name"].as_str().unwrap();
        assert!(
            close(model, rm, rm.abs()),
            "{name}: model {model} against {rm}"
        );
        assert!(
            close(engine, re, re.abs()),
            "{name}: engine {engine} against {re}"
        );
        let (err, reported) = ((engine - model).abs(), (re - rm).abs());
        assert!(
            (err - reported).abs() <= 1e-9 * rm.abs().max(re.abs()),
            "{name}: error {err} against {reported}"
        );
    }
}

#[test]
fn bad_input_exits_2_and_leaves_the_earlier_report_intact() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("report");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("report.json"), "earlier").unwrap();
    let file = dir.path().join("a-file");
    std::fs::write(&file, "x").unwrap();
    for (args, option) in [
        (vec!["--seed", "abc"], "--seed"),
        (vec!["--seed", "-1"], "--seed"),
        (vec!["--cases", "many"], "--cases"),
    ] {
        let o = sagittal()
            .args(["validate", "--out"])
            .arg(&out)
            .args(&args)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let stderr = String::from_utf8(o.stderr).unwrap();
        assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
        assert!(
            stderr.contains(option) && !stderr.contains("panicked"),
            "{stderr}"
        );
    }
    for bad_out in [dir.path().join("missing/deeper/report"), file] {
        let o = validate(&bad_out, &[]);
        assert_eq!(o.status.code(), Some(2));
        assert!(String::from_utf8(o.stderr).unwrap().contains("--out"));
    }
    assert_eq!(
        std::fs::read_to_string(out.join("report.json")).unwrap(),
        "earlier"
    );
}

#[test]
fn a_fault_in_the_model_fails_the_report_with_exit_code_1() {
    // Inertia left out: invisible at rest, so the static sections pass and the motion
    // sections fail.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let o = validate(&out, &["--inject-fault", "inertia-omitted"]);
    assert_eq!(
        o.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let stderr = String::from_utf8(o.stderr).unwrap();
    assert!(stderr.starts_with("finding:"), "{stderr}");
    let report: Value =
        serde_json::from_slice(&std::fs::read(out.join("report.json")).unwrap()).unwrap();
    assert_eq!(report["pass"], false);
    assert_eq!(report["metadata"]["injected_fault"], "inertia-omitted");
    let pass = |name: &str| {
        report["sections"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["name"] == name)
            .unwrap()["pass"]
            .clone()
    };
    assert_eq!(pass("inverse-static"), true);
    assert_eq!(pass("inverse-motion"), false);
    assert_eq!(pass("constraint-motion"), false);
    // The replay driven by the faulty moments needs a feedback that does not shrink with dt.
    assert_eq!(pass("replay-motion"), false);
    // The faulted run's reproduce lines carry the fault, so they reproduce its figures.
    let sections = report["sections"].as_array().unwrap();
    for s in sections {
        assert!(
            s["worst_case"]["model_command"]
                .as_str()
                .unwrap()
                .contains("--inject-fault inertia-omitted"),
            "{}",
            s["name"]
        );
    }
    every_reproduce_pair_reproduces(sections);
    // A fault name the model does not have is bad input there too.
    let stderr = support::rejected(&[
        "static",
        "--posture",
        "90,90,90,-90,-90,-90",
        "--inject-fault",
        "gremlins",
    ]);
    assert!(stderr.contains("--inject-fault"), "{stderr}");
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains("Overall: FAIL"));
    // An unknown fault is bad input.
    let o = validate(&out, &["--inject-fault", "gremlins"]);
    assert_eq!(o.status.code(), Some(2));
}

/// The words of a text: letters and digits between anything else.
fn words(text: &str) -> Vec<&str> {
    text.split(|c: char| !c.is_alphanumeric())
        .filter(|w| !w.is_empty())
        .collect()
}

/// A case whose probe failed reads as a failure in all three files: its probe, reason and
/// instant in report.json (no error, no tolerance), the same words in report.md and
/// index.html, and nowhere an infinity or a NaN. The failure is the one a diverging replay
/// records (`probe_failure`, unit-tested in the harness), given to one case of a real run's
/// part, which `merge` turns into the report: the suite's cases do not diverge.
#[test]
fn a_failed_probe_is_reported_as_failed_in_every_file() {
    let dir = tempfile::tempdir().unwrap();
    // A run in two parts (a part's shard count is at least 2), the failure edited into
    // whichever part holds the first replay-motion case.
    let mut parts: Vec<Value> = ["0/2", "1/2"]
        .iter()
        .map(|shard| {
            let part = sagittal()
                .args(["validate", "--cases", "2", "--shard", shard])
                .output()
                .unwrap();
            assert_eq!(part.status.code(), Some(0));
            serde_json::from_slice(&part.stdout).unwrap()
        })
        .collect();
    // The replay-motion section is the suite's fifth; its first case fails.
    let case = parts
        .iter_mut()
        .flat_map(|part| part["result"]["cases"].as_array_mut().unwrap().iter_mut())
        .filter(|c| c["plan"] == 4)
        .min_by_key(|c| c["case"].as_u64())
        .expect("a replay-motion case");
    let reason = "diverged: torso angle deviation = 2.500e-1 at t = 0.5 s, limit 2.000e-1";
    let failure = serde_json::json!({"probe": "replay", "reason": reason, "t": 0.5});
    let result = case["result"].as_object_mut().unwrap();
    for key in [
        "series",
        "relative_error",
        "tolerance",
        "sweep_errors",
        "sweep_peak",
        "tracking",
    ] {
        result.insert(key.into(), Value::Null);
    }
    result.insert("health".into(), reason.into());
    result.insert("failure".into(), failure.clone());
    let label_index = case["case"].as_u64().unwrap() as usize;
    let paths: Vec<_> = parts
        .iter()
        .enumerate()
        .map(|(i, part)| {
            let path = dir.path().join(format!("part{i}.json"));
            std::fs::write(&path, serde_json::to_vec(part).unwrap()).unwrap();
            path
        })
        .collect();
    let out = dir.path().join("report");
    let merged = sagittal()
        .args(["merge"])
        .args(&paths)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(
        merged.status.code(),
        Some(1),
        "a failed probe is a finding: {}",
        String::from_utf8_lossy(&merged.stderr)
    );

    let report: Value =
        serde_json::from_slice(&std::fs::read(out.join("report.json")).unwrap()).unwrap();
    assert_eq!(report["pass"], false);
    let section = &report["sections"][4];
    assert_eq!(section["name"], "replay-motion");
    assert_eq!(section["pass"], false);
    assert_eq!(section["probe_failures"], 1);
    assert_eq!(section["failures"], 1);
    let c = &section["case_errors"][label_index];
    assert_eq!(c["failure"], failure);
    assert_eq!(c["health"], reason);
    assert!(c["relative_error"].is_null() && c["tolerance"].is_null());
    assert_eq!(c["pass"], false);
    // Every other case compared: an error and a tolerance, no failure.
    for s in report["sections"].as_array().unwrap() {
        for e in s["case_errors"].as_array().unwrap() {
            assert_eq!(
                e["failure"].is_null(),
                e["relative_error"].is_number(),
                "{e}"
            );
            assert_eq!(e["failure"].is_null(), e["tolerance"].is_number(), "{e}");
        }
    }
    assert!(section["max_relative_error"].is_number());
    let w = &section["worst_case"];
    assert_eq!(w["failure"], failure);
    assert!(w["worst"].is_null() && w["relative_error"].is_null());
    let label = w["label"].as_str().unwrap();
    assert_eq!(label, c["label"].as_str().unwrap());
    let (model_line, engine_line) = (
        w["model_command"].as_str().unwrap(),
        w["engine_command"].as_str().unwrap(),
    );

    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    let item = format!(
        "**replay-motion**: {label} — the replay probe failed: {reason}. Reproduce with \
         `{model_line}` and `{engine_line}`. Picked as the first case whose probe failed."
    );
    assert!(md.contains(&format!("- {item}\n")), "report.md:\n{md}");
    let html_item = item
        .replacen("**", "<b>", 1)
        .replacen("**", "</b>", 1)
        .replacen('`', "<code>", 1)
        .replacen('`', "</code>", 1)
        .replacen('`', "<code>", 1)
        .replacen('`', "</code>", 1);
    assert!(html.contains(&format!("<li>{html_item}")), "index.html");
    let row = "FAIL (0 over, 1 probe failed)";
    assert!(
        md.contains(&format!("| {row} |")),
        "report.md's sections table"
    );
    assert!(html.contains(&format!("<span class=\"fail\">{row}</span>")));
    let summary = String::from_utf8_lossy(&merged.stdout);
    assert!(summary.contains(row), "{summary}");
    for (file, text) in [
        ("report.md", &md),
        ("index.html", &html),
        ("summary", &summary.to_string()),
    ] {
        let w = words(text);
        assert!(
            !w.iter()
                .any(|w| ["inf", "nan", "infinity"].contains(&w.to_lowercase().as_str())),
            "{file} writes an infinity or a NaN"
        );
    }
}
