//! How the printouts and the CSV read: the grip's height above the floor in every printout,
//! no negative zero, CSV values without round-off digits, `simulate` naming itself and its
//! probe, and a reader that closes the pipe early ending the program quietly with exit 0.

mod support;

use std::io::Read;
use std::process::{Command, Stdio};

use support::{json, sagittal};

const UPRIGHT: &str = "90,90,90,-90,-90,-90";

fn text(args: &[&str]) -> String {
    let out = sagittal()
        .args(args)
        .assert()
        .success()
        .get_output()
        .clone();
    String::from_utf8(out.stdout).unwrap()
}

/// The numbers of a printout that are written as a negative zero: a `-` starting a token whose
/// digits are all zeros.
fn negative_zeros(text: &str) -> Vec<String> {
    text.split(|c: char| c.is_whitespace() || "(),:;=".contains(c))
        .filter(|t| t.starts_with('-') && t.len() > 1)
        .filter(|t| {
            let mantissa = t[1..].split(['e', 'E']).next().unwrap();
            mantissa.chars().any(|c| c == '0') && mantissa.chars().all(|c| c == '0' || c == '.')
        })
        .map(str::to_string)
        .collect()
}

#[test]
fn upright_printouts_have_no_negative_zero() {
    // Upright, every horizontal force and the shear are round-off of zero, some of them
    // negative: the unfiltered printout wrote `shear -0.0 N`.
    for args in [
        vec!["static", "--posture", UPRIGHT, "--load", "100"],
        vec!["max-load", "--posture", UPRIGHT],
        vec![
            "dynamic",
            "--from",
            UPRIGHT,
            "--to",
            "90,90,5,-90,-90,-90",
            "--duration",
            "1",
            "--step",
            "0.25",
        ],
        vec!["simulate", "--probe", "inverse", "--posture", UPRIGHT],
    ] {
        let t = text(&args);
        let found = negative_zeros(&t);
        assert!(found.is_empty(), "{args:?} prints {found:?}:\n{t}");
    }
}

#[test]
fn every_printout_gives_the_grip_height_above_the_floor() {
    let posture = "80,145,55,-100,-60,-60";
    let doc = json(&["static", "--posture", posture, "--load", "300", "--json"]);
    let height = doc["grip_height"].as_f64().unwrap();
    let expected = format!("{height:.3} m above the floor");
    for command in ["static", "max-load"] {
        let mut args = vec![command, "--posture", posture];
        if command == "static" {
            args.extend(["--load", "300"]);
        }
        let t = text(&args);
        assert!(t.contains(&expected), "{command}: no {expected:?} in\n{t}");
    }
    let sim = text(&[
        "simulate",
        "--probe",
        "inverse",
        "--posture",
        posture,
        "--load",
        "300",
    ]);
    assert!(
        sim.contains(&expected),
        "simulate: no {expected:?} in\n{sim}"
    );
    // A motion: one height per instant, the first the start posture's.
    let dynamic = text(&[
        "dynamic",
        "--from",
        posture,
        "--to",
        UPRIGHT,
        "--duration",
        "1",
        "--step",
        "0.5",
        "--allow-any-posture",
    ]);
    let heights: Vec<&str> = dynamic
        .lines()
        .filter(|l| l.starts_with("t = ") && l.contains("above the floor"))
        .collect();
    assert_eq!(heights.len(), 3, "{dynamic}");
    assert!(heights[0].contains(&expected), "{}", heights[0]);
}

#[test]
fn simulate_names_itself_and_its_probe() {
    for probe in ["inverse", "constraint"] {
        let t = text(&["simulate", "--probe", probe, "--posture", UPRIGHT]);
        let first = t.lines().next().unwrap();
        assert!(
            first.starts_with(&format!("sagittal simulate — the {probe} probe")),
            "{first}"
        );
        assert!(!t.contains("menu option"), "{t}");
    }
}

#[test]
fn csv_values_carry_no_round_off_digits() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("lift.csv");
    sagittal()
        .args([
            "dynamic",
            "--from",
            UPRIGHT,
            "--to",
            "90,90,5,-90,-90,-90",
            "--duration",
            "1",
            "--step",
            "0.25",
            "--csv",
        ])
        .arg(&path)
        .assert()
        .success();
    let table = std::fs::read_to_string(&path).unwrap();
    let mut lines = table.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    for line in lines {
        for (name, field) in header.iter().zip(line.split(',')) {
            if field == "true" || field == "false" {
                continue;
            }
            // Twelve significant digits of quantities no larger than 1e4 (the 5670 N limit):
            // at most 12 + 4 digits after the point in any case, and no `-0`. Upright, the
            // knee's x is 2.6e-17 m: written as such it had 28 decimals.
            let decimals = field.split_once('.').map_or(0, |(_, d)| d.len());
            assert!(decimals <= 16, "{name} = {field}");
            assert!(field != "-0", "{name} = {field}");
            let v: f64 = field.parse().unwrap_or_else(|_| panic!("{name} = {field}"));
            assert!(
                v == 0.0 || v.abs() > 1e-12,
                "{name} = {field}: round-off kept"
            );
        }
    }
}

/// Spawns `sagittal args`, reads its first line and closes the pipe: the program must end
/// with exit 0 and nothing on stderr.
fn read_one_line_and_close(args: &[&str]) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_sagittal-under-test"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdout = child.stdout.take().unwrap();
    let mut first = [0u8; 64];
    stdout.read_exact(&mut first).unwrap();
    drop(stdout);
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{args:?}: {stderr}");
    assert!(stderr.is_empty(), "{args:?}: {stderr}");
}

#[test]
fn a_closed_pipe_ends_the_program_quietly() {
    // Both printouts run to megabytes (3201 instants), far past a pipe's 64 KiB buffer, so
    // the write after the reader has gone is certain: the text and the JSON path.
    let motion = [
        "dynamic",
        "--from",
        UPRIGHT,
        "--to",
        "90,90,5,-90,-90,-90",
        "--duration",
        "3.2",
        "--step",
        "0.001",
    ];
    read_one_line_and_close(&motion);
    read_one_line_and_close(&[&motion[..], &["--json"]].concat());
}

/// The limit is printed with the compression's precision: at the largest safe load the two
/// read as one figure ("compression 1274.7 lbf", "Limit 1274.7 lbf"), in both systems, as
/// do the dynamic peak and its limit (issue 25: "1274.7 lbf" beside "Limit 1275 lbf").
#[test]
fn the_limit_prints_at_the_compressions_precision() {
    for (units, unit) in [("si", "N"), ("us", "lbf")] {
        let out = text(&[
            "max-load",
            "--posture",
            "90,90,90,-45,60,60",
            "--units",
            units,
        ]);
        let compression = out
            .split(", compression ")
            .nth(1)
            .and_then(|r| r.split(&format!(" {unit},")).next())
            .unwrap_or_else(|| panic!("{out}"));
        assert!(
            out.contains(&format!("\nLimit {compression} {unit}: ")),
            "{units}: compression {compression} {unit}, but\n{out}"
        );
        let out = text(&[
            "max-load",
            "--dynamic",
            "--from",
            "90,90,10,-90,-90,-90",
            "--to",
            "90,90,80,-90,-90,-90",
            "--duration",
            "2",
            "--units",
            units,
        ]);
        let peak = out
            .split("Peak compression ")
            .nth(1)
            .and_then(|r| r.split(&format!(" {unit} ")).next())
            .unwrap_or_else(|| panic!("{out}"));
        assert!(
            out.contains(&format!("(limit {peak} {unit})")),
            "{units}: peak {peak} {unit}, but\n{out}"
        );
    }
}

/// Singular where there is one: a posture of one value, one printed instant over the limit
/// (its time, not "t = 0.500 s to 0.500 s") — issue 25's "(1 values)" and range of one.
#[test]
fn one_of_a_thing_reads_in_the_singular() {
    let out = sagittal()
        .args(["static", "--posture", "80"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("(1 value)"), "{stderr}");
    let out = text(&[
        "dynamic",
        "--from",
        "90,90,10,-90,-90,-90",
        "--to",
        "90,90,80,-90,-90,-90",
        "--duration",
        "2",
        "--load",
        "435",
    ]);
    assert!(
        out.contains("over at 1 of 5 printed instants (t = 0.500 s)"),
        "{out}"
    );
    assert!(!out.contains("0.500 s to 0.500 s"), "{out}");
}
