//! `sagittal simulate` end to end, through the binary only: the probes' output in the shapes of
//! `static` and `dynamic`, the model and the inverse probe side by side through the CLI, the
//! replay's round trip and its divergence (exit code 1), and bad probe settings (exit code 2).

mod support;

use serde_json::Value;
use support::{rejected, sagittal};

/// The JSON output of a command (`--json` appended).
fn json(args: &[&str]) -> Value {
    let mut all = args.to_vec();
    all.push("--json");
    support::json(&all)
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// The largest difference of the joints' forces and of their moments between two `joints`
/// arrays, each relative to the larger array's largest |force component| or |moment|: a
/// norm-wise relative error, since a single component can be zero.
fn joints_error(a: &Value, b: &Value) -> (f64, f64) {
    let (a, b) = (a.as_array().unwrap(), b.as_array().unwrap());
    assert_eq!(a.len(), 7);
    assert_eq!(b.len(), 7);
    let (mut ef, mut em, mut sf, mut sm) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for (x, y) in a.iter().zip(b) {
        assert_eq!(x["name"], y["name"]);
        for c in ["fx", "fy"] {
            ef = ef.max((num(&x[c]) - num(&y[c])).abs());
            sf = sf.max(num(&y[c]).abs());
        }
        em = em.max((num(&x["moment"]) - num(&y["moment"])).abs());
        sm = sm.max(num(&y["moment"]).abs());
    }
    (ef / sf, em / sm)
}

const TABLE3: [&str; 5] = [
    "80,145,55,-100,-60,-60",
    "75,135,15,-80,-80,-80",
    "60,200,50,-110,-20,-20",
    "90,90,90,-45,60,60",
    "90,100,100,-90,-20,-20",
];
const STOOP: [&str; 6] = [
    "--from",
    "90,90,20,-90,-90,-90",
    "--to",
    "90,90,80,-90,-90,-90",
    "--duration",
    "1",
];

#[test]
fn model_and_inverse_probe_agree_on_static_postures_through_the_cli() {
    // At rest the inverse probe's only error term, rapier's dt·C Coriolis term, vanishes
    // with ω; what is left is f64 round-off in a 21×21 LU solve: 1e-9 relative is
    // ~1e6 ulps of margin, and a wrong lever arm or a dropped weight is ≥ 1e-3.
    for posture in TABLE3 {
        for sex in ["male", "female"] {
            let common = [
                "--posture",
                posture,
                "--load",
                "250",
                "--sex",
                sex,
                "--allow-any-posture",
            ];
            let model = json(&[&["static"][..], &common].concat());
            let probe = json(&[&["simulate", "--probe", "inverse"][..], &common].concat());
            let (ef, em) = joints_error(&probe["joints"], &model["joints"]);
            assert!(
                ef < 1e-9 && em < 1e-9,
                "{posture} {sex}: forces {ef:e}, moments {em:e}"
            );
            for c in ["compression", "muscle_force", "shear", "moment"] {
                let (p, m) = (num(&probe["l5s1"][c]), num(&model["l5s1"][c]));
                let scale = num(&model["l5s1"]["compression"]).abs();
                assert!(
                    (p - m).abs() <= 1e-9 * scale,
                    "{posture} {sex} l5s1.{c}: {p} vs {m}"
                );
            }
            // The same shape: every key of the model's document, plus the probe.
            for key in model.as_object().unwrap().keys() {
                assert!(probe.get(key).is_some(), "simulate JSON lacks {key}");
            }
            assert_eq!(probe["command"], "simulate");
            assert_eq!(probe["probe"]["probe"], "inverse");
            assert_eq!(probe["probe"]["health"]["status"], "ok");
            assert_eq!(probe["probe"]["precision"], "f64");
            assert_eq!(num(&probe["probe"]["dt"]), 1e-9);
        }
    }
}

#[test]
fn model_and_inverse_probe_agree_along_a_motion_through_the_cli() {
    // Moving, the dt·C term is O(dt·|ω|) relative: 1e-9 s × ~2 rad/s peak ≈ 2e-9, measured
    // 1.5e-9 on this lift; 1e-8 bounds it with the sampled instants' spread.
    let args = [&STOOP[..], &["--load", "100", "--samples", "11"]].concat();
    let model = json(&[&["dynamic"][..], &args].concat());
    let probe = json(&[&["simulate", "--probe", "inverse"][..], &args].concat());
    let (ms, ps) = (
        model["samples"].as_array().unwrap(),
        probe["samples"].as_array().unwrap(),
    );
    assert_eq!(ms.len(), 11);
    assert_eq!(ps.len(), 11);
    for (m, p) in ms.iter().zip(ps) {
        assert_eq!(m["t"], p["t"]);
        let (ef, em) = joints_error(&p["joints"], &m["joints"]);
        assert!(ef < 1e-8 && em < 1e-8, "t = {}: {ef:e} {em:e}", m["t"]);
    }
    assert!(probe.get("peak").is_some() && probe.get("links").is_some());
    assert_eq!(num(&probe["probe"]["steps"]), 11.0);
}

#[test]
fn the_constraint_probe_runs_with_its_settings_and_follows_the_model_at_first_order() {
    // Sampled at 10 ms so that the motor targets between samples are close to the motion; the
    // constraint probe's velocity terms lag by ~dt/2, a relative error of order |ω|·dt: here
    // 2.1 rad/s × 1e-3 s ≈ 2e-3 in the forces; the moments, smaller at the distal joints,
    // measured 3.5e-3 relative to the largest moment. 1e-2 keeps a factor ~3 over that.
    let args = [&STOOP[..], &["--load", "100", "--step", "0.01"]].concat();
    let model = json(&[&["dynamic"][..], &args].concat());
    let probe = json(
        &[
            &[
                "simulate",
                "--probe",
                "constraint",
                "--iterations",
                "1000",
                "--dt",
                "0.001",
            ][..],
            &args,
        ]
        .concat(),
    );
    assert_eq!(num(&probe["probe"]["iterations"]), 1000.0);
    assert_eq!(probe["probe"]["health"]["status"], "ok");
    let mut worst = (0.0f64, 0.0f64);
    for (m, p) in model["samples"]
        .as_array()
        .unwrap()
        .iter()
        .zip(probe["samples"].as_array().unwrap())
    {
        let (ef, em) = joints_error(&p["joints"], &m["joints"]);
        worst = (worst.0.max(ef), worst.1.max(em));
    }
    assert!(worst.0 < 1e-2 && worst.1 < 1e-2, "{worst:?}");
    // And it is not the model: a first-order engine error is visible.
    assert!(worst.0 > 1e-6, "{worst:?}");
}

#[test]
fn replay_follows_a_short_motion_and_prints_its_deviation_per_instant() {
    // 0.5 s, 10° of trunk, torques at every millisecond: the open-loop replay stays within a
    // degree (measured 0.37°); a replay of the wrong torques leaves the motion by tens.
    let args = [
        "--from",
        "90,90,20,-90,-90,-90",
        "--to",
        "90,90,30,-90,-90,-90",
        "--duration",
        "0.5",
        "--step",
        "0.001",
        "--load",
        "100",
    ];
    let probe = json(&[&["simulate", "--probe", "replay"][..], &args[..]].concat());
    assert_eq!(probe["probe"]["health"]["status"], "ok");
    assert_eq!(probe["probe"]["torques_from"]["probe"], "inverse");
    let followed = probe["probe"]["followed"].as_array().unwrap();
    assert_eq!(followed.len(), 501);
    let worst = followed
        .iter()
        .map(|f| num(&f["angle_deviation"]))
        .fold(0.0, f64::max);
    assert!(worst > 0.0 && worst < 1.0, "{worst}°");
    // It starts in the motion's initial state: only the angle's round trip through rapier's
    // rotation (a few ulps of a degree) separates them.
    assert!(num(&followed[0]["angle_deviation"]) < 1e-12);

    let text = sagittal()
        .args([&["simulate", "--probe", "replay"][..], &args[..]].concat())
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let text = String::from_utf8(text).unwrap();
    assert!(text.contains("Probe: replay"), "{text}");
    assert!(text.contains("Followed motion"), "{text}");
    assert!(text.contains("t = 0.5000 s: |Δθ|"), "{text}");
}

#[test]
fn a_diverging_probe_says_so_gives_no_loads_and_exits_with_1() {
    // Torques sampled every 0.25 s over a whole lift: the open-loop replay of the unstable
    // chain leaves the motion (the sim's own tests show the divergence over a whole lift).
    let args = [
        &["simulate", "--probe", "replay"][..],
        &STOOP[..],
        &["--step", "0.25", "--json"],
    ]
    .concat();
    let out = sagittal().args(&args).assert().code(1).get_output().clone();
    let doc: Value = serde_json::from_slice(&out.stdout).expect("JSON despite the failure");
    assert_eq!(doc["schema"], "sagittal/simulate-failure/1");
    assert_eq!(doc["probe"]["health"]["status"], "diverged");
    assert!(num(&doc["probe"]["health"]["value"]) > num(&doc["probe"]["health"]["limit"]));
    for key in ["samples", "joints", "l5s1"] {
        assert!(doc.get(key).is_none(), "loads despite the failure: {key}");
    }
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(stderr.contains("diverged") && !stderr.contains("panicked"));

    let text = sagittal()
        .args(&args[..args.len() - 1])
        .assert()
        .code(1)
        .get_output()
        .stdout
        .clone();
    let text = String::from_utf8(text).unwrap();
    assert!(text.contains("health: diverged"), "{text}");
    assert!(!text.contains("Fx (N)"), "{text}");
}

#[test]
fn bad_probe_settings_are_one_line_naming_the_option_with_exit_code_2() {
    let posture = ["--posture", "90,90,90,-90,-90,-90"];
    for (extra, option, value) in [
        (vec!["--probe", "inverse", "--dt", "0"], "--dt", "0"),
        (
            vec!["--probe", "constraint", "--dt", "-0.001"],
            "--dt",
            "-0.001",
        ),
        (vec!["--probe", "inverse", "--dt", "nan"], "--dt", "nan"),
        (vec!["--probe", "replay", "--dt", "fast"], "--dt", "fast"),
        (
            vec!["--probe", "constraint", "--iterations", "0"],
            "--iterations",
            "0",
        ),
        (
            vec!["--probe", "constraint", "--iterations", "-3"],
            "--iterations",
            "-3",
        ),
        (
            vec!["--probe", "constraint", "--iterations", "1000000"],
            "--iterations",
            "1000000",
        ),
        (
            vec!["--probe", "constraint", "--dt", "1e9"],
            "--dt",
            "1000000000",
        ),
        (
            vec!["--probe", "constraint", "--tolerance", "0"],
            "--tolerance",
            "0",
        ),
        (
            vec!["--probe", "constraint", "--tolerance", "-1e-6"],
            "--tolerance",
            "-0.000001",
        ),
        (
            vec!["--probe", "constraint", "--tolerance", "inf"],
            "--tolerance",
            "inf",
        ),
        (
            vec!["--probe", "constraint", "--tolerance", "0.5"],
            "--tolerance",
            "0.5",
        ),
        (
            vec!["--probe", "inverse", "--tolerance", "1e-6"],
            "--tolerance",
            "1e-6",
        ),
        (vec!["--probe", "forward"], "--probe", "forward"),
    ] {
        let args = [&["simulate"][..], &extra, &posture].concat();
        let stderr = rejected(&args);
        assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr}");
        assert!(
            stderr.contains(option) && stderr.contains(value),
            "{args:?}: {stderr}"
        );
    }
    // Neither a posture nor a motion; a posture and a motion; the model's own input errors.
    let stderr = rejected(&["simulate", "--probe", "inverse"]);
    assert!(stderr.contains("--posture"), "{stderr}");
    rejected(&[
        "simulate",
        "--probe",
        "inverse",
        "--posture",
        "90,90,90,-90,-90,-90",
        "--from",
        "90,90,90,-90,-90,-90",
        "--to",
        "90,90,80,-90,-90,-90",
    ]);
    let stderr = rejected(&[
        "simulate",
        "--probe",
        "inverse",
        "--posture",
        "90,90,90,-90,-90,-90",
        "--load",
        "-5",
    ]);
    assert!(stderr.contains("--load"), "{stderr}");
    let stderr = rejected(&[
        "simulate",
        "--probe",
        "inverse",
        "--posture",
        "10,90,90,-90,-90,-90",
    ]);
    assert!(stderr.contains("ankle"), "{stderr}");
}

/// The stabilised replay's feedback options: a gain that is zero, negative, non-finite or
/// absurd, a feedback option without the stabilised replay, or the stabilised replay of a
/// static posture, is one line naming the option, exit code 2; a feedback too weak to hold
/// the chain is a finding (exit 1) with the replay's health figures, never a NaN.
#[test]
fn the_stabilised_replay_refuses_bad_gains_and_reports_a_divergence_as_a_finding() {
    let tracking = ["--probe", "replay", "--feed-forward", "model"];
    for (extra, option) in [
        (vec!["--natural-frequency", "0"], "--natural-frequency"),
        (vec!["--natural-frequency", "-20"], "--natural-frequency"),
        (vec!["--natural-frequency", "nan"], "--natural-frequency"),
        (vec!["--natural-frequency", "1e6"], "--natural-frequency"),
        (vec!["--damping-ratio", "-1"], "--damping-ratio"),
        (vec!["--damping-ratio", "inf"], "--damping-ratio"),
        (vec!["--damping-ratio", "1e9"], "--damping-ratio"),
    ] {
        let args = [&["simulate"][..], &tracking, &extra, &STOOP[..]].concat();
        let stderr = rejected(&args);
        assert!(stderr.contains(option), "{args:?}: {stderr}");
    }
    for args in [
        [
            &["simulate", "--probe", "replay", "--natural-frequency", "60"][..],
            &STOOP[..],
        ]
        .concat(),
        [
            &["simulate", "--probe", "inverse", "--feed-forward", "model"][..],
            &STOOP[..],
        ]
        .concat(),
        [
            &["simulate", "--probe", "replay", "--feed-forward", "torques"][..],
            &STOOP[..],
        ]
        .concat(),
        [
            &["simulate"][..],
            &tracking,
            &["--posture", "90,90,90,-90,-90,-90"],
        ]
        .concat(),
    ] {
        rejected(&args);
    }
    // ωn = 5 rad/s is below the chain's open-loop drift on this lift: it leaves the motion.
    let args = [
        &["simulate"][..],
        &tracking,
        &["--natural-frequency", "5"],
        &STOOP[..],
        &["--json"],
    ]
    .concat();
    let out = sagittal().args(&args).assert().code(1).get_output().clone();
    let doc: Value = serde_json::from_slice(&out.stdout).expect("JSON despite the failure");
    assert_eq!(doc["probe"]["health"]["status"], "diverged");
    assert!(num(&doc["probe"]["health"]["value"]) > num(&doc["probe"]["health"]["limit"]));
    assert!(!String::from_utf8_lossy(&out.stdout).contains("NaN"));
}
