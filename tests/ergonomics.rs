//! What an ergonomist reads beside the compression, end to end (docs/model.md, "What a result
//! must say", §8, §9, §14): the notes where the model stops describing the body (a disc in
//! tension, a negative vertical force at the ankle) at the instants they occur, in `static`,
//! `dynamic`, `max-load` and `simulate`; the shear judged against its limit; the safe load by
//! compression and shear with the limit that bounds it; the revised NIOSH lifting equation
//! against hand computations from the printed geometry; `reproduce table3`'s attribution and
//! `explain`; and the new options' bad values.
//!
//! Tolerances: the NIOSH figures are recomputed here from the JSON's own H and V with the
//! manual's formulas, the same operations in another order, so 1e-12 relative; the shear's
//! safe load is a quotient recomputed from the printed shear, 1e-9.

mod support;

use serde_json::Value;
use support::{json, rejected, text};

const ISSUE_LIFT: [&str; 6] = [
    "--from",
    "90,90,10,-90,-90,-90",
    "--to",
    "90,90,90,-90,-90,-90",
    "--duration",
    "0.2",
];

fn messages(v: &Value) -> Vec<String> {
    v["messages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m.as_str().unwrap().to_string())
        .collect()
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-300)
}

/// The issue's lift, trunk from 10° to 90° in 0.2 s: at the printed instants where the
/// compression is below zero the printout says so on the instant's line and in a note, the
/// ankle's negative vertical force likewise, and never "within the limit" alone; the JSON's
/// messages carry both, with the instants.
#[test]
fn a_disc_in_tension_and_the_feet_pulled_off_the_floor_are_said_where_they_occur() {
    let mut args = vec!["dynamic"];
    args.extend(ISSUE_LIFT);
    let out = text(&args);
    for line in out.lines().filter(|l| l.contains("L5/S1: compression -")) {
        assert!(line.contains("the disc is in tension"), "{line}");
        assert!(!line.contains(": within the limit"), "{line}");
    }
    assert!(out.contains("the disc would be in tension"), "{out}");
    assert!(out.contains("t = 0.100, 0.150 s; -2264.4 N"), "{out}");
    assert!(out.contains("the body would leave the floor"), "{out}");
    args.push("--json");
    let v = json(&args);
    let samples = v["samples"].as_array().unwrap();
    let tension: Vec<f64> = samples
        .iter()
        .filter(|s| s["l5s1"]["compression"].as_f64().unwrap() < 0.0)
        .map(|s| s["t"].as_f64().unwrap())
        .collect();
    let pulled: Vec<f64> = samples
        .iter()
        .filter(|s| s["joints"][0]["fy"].as_f64().unwrap() < 0.0)
        .map(|s| s["t"].as_f64().unwrap())
        .collect();
    // Each instant's l5s1 says it beside its arithmetic verdict.
    let flagged: Vec<f64> = samples
        .iter()
        .filter(|s| s["l5s1"]["disc_in_tension"].as_bool().unwrap())
        .map(|s| s["t"].as_f64().unwrap())
        .collect();
    assert_eq!(flagged, tension);
    for times in [&tension, &pulled] {
        assert_eq!(times.len(), 2, "{times:?}");
        assert!(
            close(times[0], 0.1, 1e-12) && close(times[1], 0.15, 1e-12),
            "{times:?}"
        );
    }
    let m = messages(&v);
    assert!(m
        .iter()
        .any(|m| m.contains("in tension") && m.contains("t = 0.100, 0.150 s")));
    assert!(m
        .iter()
        .any(|m| m.contains("leave the floor") && m.contains("0.100, 0.150")));
    // Over the whole motion the compression falls further than at any printed instant.
    assert!(m
        .iter()
        .any(|m| m.starts_with("over the whole motion the L5/S1 compression falls to")));
}

/// The same notes where no printed instant shows it: five instants of a 0.5 s lift with
/// 100 N miss the ankle's negative force the whole-motion search finds.
#[test]
fn the_whole_motion_search_finds_what_the_printed_instants_miss() {
    let v = json(&[
        "dynamic",
        "--from",
        "90,90,10,-90,-90,-90",
        "--to",
        "90,90,90,-90,-90,-90",
        "--duration",
        "0.5",
        "--load",
        "100",
        "--json",
    ]);
    let least_printed = v["samples"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["l5s1"]["compression"].as_f64().unwrap())
        .fold(f64::INFINITY, f64::min);
    let note = messages(&v)
        .into_iter()
        .find(|m| m.starts_with("over the whole motion the L5/S1 compression falls to"))
        .expect("the whole motion's least compression");
    let value: f64 = note
        .trim_start_matches("over the whole motion the L5/S1 compression falls to ")
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        value < least_printed && value < 0.0,
        "{value} vs {least_printed}"
    );
}

/// A static posture in the blind spot with a load heavy enough to put the disc in tension:
/// the verdict says so, the note gives the figure, the JSON's messages carry it.
#[test]
fn static_and_max_load_say_a_disc_in_tension() {
    let args = [
        "static",
        "--posture",
        "50,125,-20,-130,-110,-155",
        "--load",
        "9000",
    ];
    let out = text(&args);
    assert!(
        out.contains("Limit 5670.0 N: below the limit, but the disc is in tension"),
        "{out}"
    );
    assert!(out.contains("note: the L5/S1 compression is -"), "{out}");
    let mut j = args.to_vec();
    j.push("--json");
    let v = json(&j);
    assert!(v["l5s1"]["compression"].as_f64().unwrap() < 0.0);
    assert_eq!(v["l5s1"]["disc_in_tension"], true);
    assert!(messages(&v).iter().any(|m| m.contains("in tension")));
    // max-load on a motion shows the instants with the largest safe load in the hands.
    let mut ml = vec!["max-load", "--dynamic"];
    ml.extend(ISSUE_LIFT);
    let out = text(&ml);
    assert!(out.contains("in tension"), "{out}");
}

/// `simulate` says the same of the probe's own compression and ankle force (its L5/S1 figures
/// are the probe's, the limits given inputs).
#[test]
fn simulate_says_it_of_the_probe() {
    let mut args = vec!["simulate", "--probe", "inverse"];
    args.extend(ISSUE_LIFT);
    args.push("--json");
    let v = json(&args);
    let m = messages(&v);
    assert!(m.iter().any(|m| m.contains("in tension")), "{m:?}");
    assert!(m.iter().any(|m| m.contains("leave the floor")), "{m:?}");
    assert_eq!(v["samples"][0]["l5s1"]["shear_limit"], 1000.0);
}

/// The shear against its limit: occasional (1000 N) by default, frequent 700 N, a force, none;
/// the trunk horizontal with the arms hanging and 300 N, |shear| = the weight above L5/S1 and
/// the load (≈ 750 N): within 1000 N, over 700 N.
#[test]
fn the_shear_is_judged_against_its_limit() {
    let at = |limit: &str| {
        json(&[
            "static",
            "--posture",
            "90,90,0,-90,-90,-90",
            "--load",
            "300",
            "--shear-limit",
            limit,
            "--json",
        ])
    };
    let v = at("occasional");
    let shear = v["l5s1"]["shear"].as_f64().unwrap();
    assert!(shear.abs() > 700.0 && shear.abs() < 1000.0, "{shear}");
    assert_eq!(v["l5s1"]["shear_limit"], 1000.0);
    assert_eq!(v["l5s1"]["shear_within_limit"], true);
    assert_eq!(v["choices"]["shear_limit"], "occasional");
    let v = at("frequent");
    assert_eq!(v["l5s1"]["shear_limit"], 700.0);
    assert_eq!(v["l5s1"]["shear_within_limit"], false);
    assert!(messages(&v)
        .iter()
        .any(|m| m.contains("OVER THE SHEAR LIMIT")));
    let v = at("800");
    assert_eq!(v["l5s1"]["shear_limit"], 800.0);
    let v = at("none");
    assert!(v["l5s1"]["shear_limit"].is_null() && v["l5s1"]["shear_within_limit"].is_null());
    let out = text(&[
        "static",
        "--posture",
        "90,90,0,-90,-90,-90",
        "--load",
        "300",
        "--shear-limit",
        "none",
    ]);
    assert!(
        out.contains("Shear limit none (not judged): not judged"),
        "{out}"
    );
    // In US units a given limit is in lbf: 200 lbf is 889.6 N.
    let v = json(&[
        "static",
        "--posture",
        "90,90,0,-90,-90,-90",
        "--units",
        "us",
        "--shear-limit",
        "200",
        "--json",
    ]);
    assert!(close(
        v["l5s1"]["shear_limit"].as_f64().unwrap(),
        889.644_323_2,
        1e-9
    ));
}

/// The largest safe load by compression (the paper's) and by compression and shear: with the
/// trunk horizontal the shear is the weight above L5/S1 and the load, so a frequent-loading
/// shear limit (700 N) allows 700 N less the body's shear, below the compression's 452.6 N;
/// the smaller of the two limits it, and the report says which.
#[test]
fn the_safe_load_by_compression_and_shear_names_what_limits_it() {
    let posture = "90,90,0,-90,-90,-90";
    let by_c = json(&["max-load", "--posture", posture, "--json"]);
    let by_cs = json(&[
        "max-load",
        "--posture",
        posture,
        "--safe-load-by",
        "compression-and-shear",
        "--shear-limit",
        "frequent",
        "--json",
    ]);
    let body_shear = json(&["static", "--posture", posture, "--json"])["l5s1"]["shear"]
        .as_f64()
        .unwrap();
    let w_c = by_c["max_load"].as_f64().unwrap();
    let w_cs = by_cs["max_load"].as_f64().unwrap();
    assert_eq!(by_c["max_load_limited_by"], "compression");
    assert_eq!(by_cs["max_load_limited_by"], "shear");
    assert!(
        close(w_cs, 700.0 - body_shear.abs(), 1e-9),
        "{w_cs} {body_shear}"
    );
    assert!(w_cs < w_c);
    assert_eq!(by_cs["choices"]["safe_load_by"], "compression-and-shear");
    // The joint loads shown are with that load: its shear at the limit.
    assert!(close(
        by_cs["l5s1"]["shear"].as_f64().unwrap().abs(),
        700.0,
        1e-9
    ));
    let out = text(&[
        "max-load",
        "--posture",
        posture,
        "--safe-load-by",
        "compression-and-shear",
        "--shear-limit",
        "frequent",
    ]);
    assert!(
        out.contains(", limited by shear (safe load by compression-and-shear)"),
        "{out}"
    );
    // Over a motion: the stoop lift of Fig. 5 is limited by the compression (the shear at the
    // horizontal trunk would allow more), and the shear can only lower the safe load.
    let motion = [
        "--from",
        "90,90,0,-90,-90,-90",
        "--to",
        "90,90,80,-90,-90,-90",
        "--duration",
        "2",
        "--json",
    ];
    let mut args = vec!["max-load", "--dynamic"];
    args.extend(motion);
    let c = json(&args);
    args.extend(["--safe-load-by", "compression-and-shear"]);
    let cs = json(&args);
    assert_eq!(c["max_load_limited_by"], "compression");
    assert_eq!(cs["max_load_limited_by"], "compression");
    assert!(cs["max_load"].as_f64().unwrap() <= c["max_load"].as_f64().unwrap());
    // Slower, with a low shear limit: the shear limits it.
    args.extend(["--shear-limit", "500"]);
    let low = json(&args);
    assert_eq!(low["max_load_limited_by"], "shear");
    assert!(low["max_load"].as_f64().unwrap() < c["max_load"].as_f64().unwrap());
}

/// The NIOSH equation at a static posture, by hand from the report's own grip: H = |x| of the
/// grip, V its height, D unknown (DM = 1); 3 lifts/min for 1–2 hours with a fair coupling:
/// FM = 0.79 below 75 cm (Table 5), CM = 0.95 (Table 7); LI = load / (RWL·g).
#[test]
fn the_niosh_equation_at_a_static_posture_by_hand() {
    let v = json(&[
        "static",
        "--posture",
        "75,135,15,-80,-80,-80",
        "--load",
        "100",
        "--frequency",
        "3",
        "--work-duration",
        "moderate",
        "--coupling",
        "fair",
        "--json",
    ]);
    let n = &v["niosh"];
    let o = &n["origin"];
    let h = v["load"]["point"][0].as_f64().unwrap().abs();
    let height = v["grip_height"].as_f64().unwrap();
    assert_eq!(o["h"].as_f64().unwrap(), h);
    assert!(close(o["v"].as_f64().unwrap(), height, 1e-12));
    assert!(n["travel"].is_null() && n["travel_from"] == "unknown");
    let (h_cm, v_cm) = (100.0 * h, 100.0 * height);
    assert!(v_cm < 75.0 && h_cm > 25.0 && h_cm < 63.0, "{h_cm} {v_cm}");
    let hm = 25.0 / h_cm;
    let vm = 1.0 - 0.003 * (v_cm - 75.0).abs();
    let rwl = 23.0 * hm * vm * 1.0 * 1.0 * 0.79 * 0.95;
    for (key, want) in [
        ("hm", hm),
        ("vm", vm),
        ("dm", 1.0),
        ("am", 1.0),
        ("fm", 0.79),
        ("cm", 0.95),
        ("rwl_kg", rwl),
        ("rwl_n", rwl * 9.81),
        ("lifting_index", 100.0 / (rwl * 9.81)),
    ] {
        assert!(close(o[key].as_f64().unwrap(), want, 1e-12), "{key}: {o}");
    }
    assert!(n["destination"].is_null());
    let out = text(&[
        "static",
        "--posture",
        "75,135,15,-80,-80,-80",
        "--load",
        "100",
    ]);
    assert!(
        out.contains("NIOSH lifting equation") && out.contains("D unknown: DM = 1"),
        "{out}"
    );
}

/// Over a motion the start is the origin and the end the destination, D the grip's travel
/// between them: DM = 0.82 + 4.5/D at both ends.
#[test]
fn the_niosh_equation_over_a_motion_takes_its_two_ends() {
    let v = json(&[
        "dynamic",
        "--from",
        "60,150,30,-90,-90,-90",
        "--to",
        "90,90,90,-45,60,60",
        "--duration",
        "1.5",
        "--load",
        "100",
        "--json",
    ]);
    let n = &v["niosh"];
    let (o, d) = (&n["origin"], &n["destination"]);
    let v0 = o["v"].as_f64().unwrap();
    let v1 = d["v"].as_f64().unwrap();
    let travel = n["travel"].as_f64().unwrap();
    assert!(close(travel, (v1 - v0).abs(), 1e-12));
    assert_eq!(n["travel_from"], "origin to destination");
    let dm = 0.82 + 4.5 / (100.0 * travel);
    assert!(close(o["dm"].as_f64().unwrap(), dm, 1e-12));
    assert!(close(d["dm"].as_f64().unwrap(), dm, 1e-12));
    // The two ends are the motion's start and end postures' grips.
    let start = json(&["static", "--posture", "60,150,30,-90,-90,-90", "--json"]);
    let end = json(&["static", "--posture", "90,90,90,-45,60,60", "--json"]);
    assert!(close(v0, start["grip_height"].as_f64().unwrap(), 1e-12));
    assert!(close(v1, end["grip_height"].as_f64().unwrap(), 1e-12));
    let out = text(&[
        "max-load",
        "--dynamic",
        "--from",
        "60,150,30,-90,-90,-90",
        "--to",
        "90,90,90,-45,60,60",
        "--duration",
        "1.5",
    ]);
    assert!(out.contains("  destination: H"), "{out}");
}

/// `critical` reports the NIOSH equation per band (D the range), the set-aside counts of the
/// exhaustive sweep, and each band's most favourable posture only where its safe load is
/// bounded.
#[test]
fn critical_reports_niosh_per_band_and_what_the_rules_set_aside() {
    let v = json(&[
        "critical",
        "--range",
        "floor-knuckle",
        "--load",
        "200",
        "--step",
        "15",
        "--exhaustive",
        "--json",
    ]);
    let span = v["grip_high"].as_f64().unwrap() - v["grip_low"].as_f64().unwrap();
    let x = &v["set_aside"];
    assert!(
        x["load_lowers_compression"].as_u64().is_some() && x["flexor_moment"].as_u64().is_some()
    );
    assert_eq!(v["choices"]["hold"], "front");
    assert_eq!(v["choices"]["load_rule"], "adds");
    let mut named = 0;
    for band in v["bands"].as_array().unwrap() {
        let status = band["best_status"].as_str().unwrap();
        assert!(["limited", "none", "empty"].contains(&status), "{status}");
        assert_eq!(band["best"].is_null(), status != "limited");
        for role in ["worst", "best", "safe_in_every"] {
            let e = &band[role];
            if e.is_null() {
                continue;
            }
            let n = &e["niosh"];
            assert!(close(n["travel"].as_f64().unwrap(), span, 1e-12));
            assert_eq!(n["travel_from"], "the range");
            assert!(close(
                n["origin"]["v"].as_f64().unwrap(),
                e["grip_height"].as_f64().unwrap(),
                1e-12
            ));
            named += 1;
        }
    }
    assert!(named > 0);
    let pruned = json(&[
        "critical",
        "--range",
        "floor-knuckle",
        "--load",
        "200",
        "--step",
        "15",
        "--json",
    ]);
    assert!(pruned["set_aside"].is_null());
    assert!(pruned["not_computed"]
        .as_array()
        .unwrap()
        .iter()
        .any(|n| n == "set_aside"));
}

/// `reproduce table3` attributes row 5, about twice the paper in both sexes, to one angle
/// that brings both within 3 %: a reading offered, the table's own values unchanged.
#[test]
fn reproduce_table3_attributes_row_5_to_one_angle() {
    let v = json(&["reproduce", "table3", "--json"]);
    let rows: Vec<&Value> = v["attributions"].as_array().unwrap().iter().collect();
    let row5 = rows
        .iter()
        .find(|a| a["row"] == 5)
        .expect("row 5 attributed");
    for q in ["male_ratio", "female_ratio"] {
        let q = row5[q].as_f64().unwrap();
        assert!((q - 1.0).abs() < 0.03, "{row5}");
    }
    let as_read = row5["ratios_as_read"].as_array().unwrap();
    assert!(as_read.iter().all(|q| q.as_f64().unwrap() > 1.9));
    // θ8 is among the angles that reconcile it, near 70–75°.
    let theta8 = std::iter::once(*row5)
        .chain(row5["others"].as_array().unwrap().iter())
        .find(|a| a["angle"] == "theta8")
        .expect("theta8 searched");
    let t8 = theta8["value"].as_f64().unwrap();
    assert!((69.0..76.0).contains(&t8), "{t8}");
    // The rows as read are unchanged: row 5's entry still holds the paper's posture.
    assert_eq!(v["entries"][8]["posture"][2], 100.0);
    let out = text(&["reproduce", "table3"]);
    assert!(out.contains("row 5: theta"), "{out}");
}

/// `explain`: which angle alone would give row 5's posture the paper's 434.3 N (male, the
/// default reading): θ8 at about 70.2°, where `max-load` gives 434.3 N; no leg angle does
/// (they are below L5/S1).
#[test]
fn explain_finds_the_angle_that_gives_a_target() {
    let v = json(&[
        "explain",
        "--posture",
        "90,100,100,-90,-20,-20",
        "--target",
        "434.3",
        "--json",
    ]);
    let angles = v["angles"].as_array().unwrap();
    let t8 = angles.iter().find(|a| a["angle"] == "theta8").unwrap();
    let at = t8["gives_target_at"][0]["value"].as_f64().unwrap();
    assert!((70.0..71.0).contains(&at), "{at}");
    let posture = format!("90,100,{at},-90,-20,-20");
    let m = json(&["max-load", "--posture", &posture, "--json"]);
    assert!(close(m["max_load"].as_f64().unwrap(), 434.3, 1e-6), "{m}");
    for leg in ["theta1", "theta2"] {
        let a = angles.iter().find(|a| a["angle"] == leg).unwrap();
        assert!(a["gives_target_at"].as_array().unwrap().is_empty(), "{a}");
    }
    let out = text(&[
        "explain",
        "--posture",
        "90,100,100,-90,-20,-20",
        "--target",
        "434.3",
    ]);
    assert!(out.contains("theta8 (as given 100°): 70."), "{out}");
}

#[test]
fn the_new_options_refuse_bad_values_naming_the_option() {
    let upright = "90,90,90,-90,-90,-90";
    for (args, option) in [
        (
            vec!["static", "--posture", upright, "--shear-limit", "nan"],
            "--shear-limit",
        ),
        (
            vec!["static", "--posture", upright, "--shear-limit", "-5"],
            "--shear-limit",
        ),
        (
            vec!["static", "--posture", upright, "--shear-limit", "lots"],
            "--shear-limit",
        ),
        (
            vec!["static", "--posture", upright, "--shear-limit", "1e300"],
            "--shear-limit",
        ),
        (
            vec!["static", "--posture", upright, "--frequency", "-1"],
            "--frequency",
        ),
        (
            vec!["static", "--posture", upright, "--frequency", "inf"],
            "--frequency",
        ),
        (
            vec!["static", "--posture", upright, "--frequency", "x"],
            "--frequency",
        ),
        (
            vec!["static", "--posture", upright, "--hold", "behind"],
            "--hold",
        ),
        (
            vec!["static", "--posture", upright, "--load-rule", "all"],
            "--load-rule",
        ),
        (
            vec!["static", "--posture", upright, "--coupling", "great"],
            "--coupling",
        ),
        (
            vec!["static", "--posture", upright, "--work-duration", "1h"],
            "--work-duration",
        ),
        (
            vec![
                "max-load",
                "--posture",
                upright,
                "--safe-load-by",
                "compression-and-shear",
                "--shear-limit",
                "none",
            ],
            "--safe-load-by",
        ),
        (
            vec!["explain", "--posture", upright, "--target", "0"],
            "--target",
        ),
        (
            vec!["explain", "--posture", upright, "--target", "-3"],
            "--target",
        ),
        (
            vec!["explain", "--posture", upright, "--target", "nan"],
            "--target",
        ),
        (vec!["explain", "--posture", upright], "--target"),
        (
            vec![
                "explain",
                "--posture",
                upright,
                "--target",
                "400",
                "--load",
                "3",
            ],
            "--load",
        ),
    ] {
        let e = rejected(&args);
        assert!(e.contains(option), "{args:?}: {e}");
    }
}
