//! Bounded memory and time: every size a user sets is refused above its limit (docs/limits.md)
//! before anything is allocated or run — exit code 2, one line with the estimate —
//! never a "capacity overflow" panic, an allocation abort or a run of hours. Each command has
//! a time limit, so a regression fails here instead of hanging the suite. The worst inputs
//! that are allowed run within a stated memory and time bound, and a long run says its
//! estimate before it starts.

#[path = "support/bounded.rs"]
mod bounded;
mod support;

use std::io::{BufRead, Write};
use std::process::Stdio;
use std::time::Duration;

use bounded::run_bounded;
use support::sagittal;

const UPRIGHT: &str = "90,90,90,-90,-90,-90";
const STOOPED: &str = "90,90,20,-90,-90,-90";

/// Runs `args`, which must be refused within a few seconds: exit code 2, one line on stderr,
/// nothing on stdout; returns the line.
fn refused(args: &[&str]) -> String {
    let out = sagittal()
        .args(args)
        .timeout(Duration::from_secs(20))
        .output()
        .unwrap();
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(out.stdout.is_empty(), "{args:?}: output despite the error");
    assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr}");
    stderr
}

fn motion(extra: &[&str]) -> Vec<String> {
    let mut v: Vec<String> = ["--from", UPRIGHT, "--to", STOOPED, "--duration", "2"]
        .map(String::from)
        .to_vec();
    v.extend(extra.iter().map(|s| s.to_string()));
    v
}

fn with(command: &[&str], extra: &[&str]) -> Vec<String> {
    let mut v: Vec<String> = command.iter().map(|s| s.to_string()).collect();
    v.extend(motion(extra));
    v
}

fn strs(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

#[test]
fn instants_are_bounded_in_every_command_that_samples_a_motion() {
    for command in [
        &["dynamic"][..],
        &["max-load", "--dynamic"],
        &["simulate", "--probe", "inverse"],
    ] {
        for n in ["4294967296", "9223372036854775808", "18446744073709551615"] {
            let args = with(command, &["--samples", n]);
            let e = refused(&strs(&args));
            assert!(e.contains("--samples") && e.contains("at most 1e5"), "{e}");
        }
        // 2 s at 1 ns: 2e9 instants, said as such.
        let args = with(command, &["--step", "1e-9"]);
        let e = refused(&strs(&args));
        assert!(e.contains("--step") && e.contains("2.00e9"), "{e}");
    }
}

#[test]
fn validate_cases_are_bounded_before_the_run() {
    for n in ["1000000000", "9223372036854775808", "18446744073709551615"] {
        let e = refused(&["validate", "--cases", n, "--out", "/nonexistent/r"]);
        assert!(e.contains("--cases") && e.contains("at most 1e5"), "{e}");
    }
    // --thorough draws five times as many.
    let e = refused(&["validate", "--cases", "50000", "--thorough"]);
    assert!(e.contains("(this would be 250000)"), "{e}");
}

#[test]
fn a_critical_grid_is_bounded() {
    // 0.5° is about 10^15 postures (hours); finer steps overflow the grid's indices.
    for step in ["0.5", "1e-5", "1e-8", "5e-324"] {
        let e = refused(&["critical", "--range", "floor-reach", "--step", step]);
        assert!(e.contains("--step") && e.contains("grid postures"), "{e}");
    }
}

#[test]
fn the_critical_list_is_bounded() {
    // Uncapped, an exhaustive 5° sweep with a load listed 2.3 GB of critical postures.
    for cap in ["100001", "18446744073709551615"] {
        let e = refused(&[
            "critical",
            "--range",
            "floor-reach",
            "--load",
            "200",
            "--exhaustive",
            "--critical-cap",
            cap,
        ]);
        assert!(
            e.contains("--critical-cap") && e.contains("at most 1e5"),
            "{e}"
        );
    }
}

#[test]
fn probe_steps_and_iterations_are_bounded() {
    let args = with(&["simulate", "--probe", "constraint"], &["--dt", "1e-9"]);
    let e = refused(&strs(&args));
    assert!(e.contains("--dt") && e.contains("rapier steps"), "{e}");
    for probe in ["inverse", "constraint"] {
        let args = with(
            &["simulate", "--probe", probe],
            &["--iterations", "1000000000"],
        );
        let e = refused(&strs(&args));
        assert!(e.contains("--iterations"), "{e}");
    }
}

#[test]
fn motion_files_are_read_within_a_limit_and_only_when_regular() {
    let dir = tempfile::tempdir().unwrap();
    // A device that never ends, and a FIFO no one writes to (reading it blocks for ever).
    let fifo = dir.path().join("fifo.csv");
    let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
    // SAFETY: a NUL-terminated path; mkfifo reads nothing else.
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
    for path in ["/dev/zero", fifo.to_str().unwrap()] {
        let e = refused(&["dynamic", "--motion", path]);
        assert!(e.contains("regular file"), "{e}");
    }
    // Bytes: a sparse 17 MiB file is refused by its size, without being read.
    let big = dir.path().join("big.csv");
    std::fs::File::create(&big)
        .unwrap()
        .set_len(17 << 20)
        .unwrap();
    let e = refused(&["dynamic", "--motion", big.to_str().unwrap()]);
    assert!(e.contains("bytes"), "{e}");
    // Rows: one more than the limit, in a file well under the byte limit.
    let rows = dir.path().join("rows.csv");
    let mut f = std::io::BufWriter::new(std::fs::File::create(&rows).unwrap());
    writeln!(f, "t,theta1,theta2,theta8,theta5,theta6,theta7").unwrap();
    for i in 0..100_001 {
        writeln!(f, "{},90,90,90,-90,-90,-90", i as f64 * 1e-3).unwrap();
    }
    drop(f);
    let e = refused(&["dynamic", "--motion", rows.to_str().unwrap()]);
    assert!(e.contains("at most 100000 samples"), "{e}");
}

#[test]
fn diff_inputs_are_read_within_a_limit() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a.json"), dir.path().join("b.json"));
    for p in [&a, &b] {
        std::fs::File::create(p).unwrap().set_len(65 << 20).unwrap();
    }
    let e = refused(&["diff", a.to_str().unwrap(), b.to_str().unwrap()]);
    assert!(e.contains("bytes"), "{e}");
    let e = refused(&["diff", "/dev/zero", b.to_str().unwrap()]);
    assert!(e.contains("regular file"), "{e}");
}

/// A part of a quick critical run (shard 0 of 3), as JSON.
fn critical_part() -> serde_json::Value {
    let out = sagittal()
        .args([
            "critical",
            "--range",
            "knuckle-shoulder",
            "--step",
            "20",
            "--shard=0/3",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn shard_counts_are_bounded_at_the_option_and_in_a_part() {
    // 4294967295 shards were accepted, and a merge of such a part aborted on a 34 GB list.
    for shard in ["0/4294967295", "0/1000001", "0/1", "0/0"] {
        let e = refused(&["critical", "--range", "knuckle-shoulder", "--shard", shard]);
        assert!(
            e.contains("--shard") && e.contains("from 2 to 1000000"),
            "{e}"
        );
    }
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("p.json");
    let p = path.to_str().unwrap();
    // A part edited to claim 3,000,000 shards (it gave a 49.9 MB line), 1 (it merged as a
    // whole run) or 0 (the message spoke of K up to 2^64 − 1).
    for count in [3_000_000u64, 4_294_967_295, 1, 0] {
        let mut part = critical_part();
        part["shard"]["count"] = count.into();
        std::fs::write(&path, part.to_string()).unwrap();
        let e = refused(&["merge", p, "--out", dir.path().join("o").to_str().unwrap()]);
        assert!(
            e.contains("from 2 to 1000000") && e.len() < 400,
            "{count}: {e}"
        );
    }
    // A million shards is allowed; the missing ones are counted, not listed.
    let mut part = critical_part();
    part["shard"]["count"] = 1_000_000.into();
    std::fs::write(&path, part.to_string()).unwrap();
    let e = refused(&["merge", p, "--out", dir.path().join("o").to_str().unwrap()]);
    assert!(e.contains("and 999989 more") && e.len() < 400, "{e}");
}

#[test]
fn merge_parts_are_regular_files_read_within_a_limit() {
    let dir = tempfile::tempdir().unwrap();
    let part = dir.path().join("c0.json");
    std::fs::write(&part, critical_part().to_string()).unwrap();
    let fifo = dir.path().join("fifo.json");
    let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
    // SAFETY: a NUL-terminated path; mkfifo reads nothing else.
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
    let out = dir.path().join("o.json");
    let o = out.to_str().unwrap();
    // A FIFO blocked the merge for ever; /dev/zero was read until the allocation failed.
    for other in [fifo.to_str().unwrap(), "/dev/zero"] {
        let e = refused(&["merge", part.to_str().unwrap(), other, "--out", o]);
        assert!(e.contains("PART") && e.contains("regular file"), "{e}");
    }
    // A sparse 1.5 GB part (1.54 GB resident when read whole) is refused by its size.
    let big = dir.path().join("big.json");
    std::fs::File::create(&big)
        .unwrap()
        .set_len(1500 << 20)
        .unwrap();
    let e = refused(&[
        "merge",
        part.to_str().unwrap(),
        big.to_str().unwrap(),
        "--out",
        o,
    ]);
    assert!(e.contains("bytes"), "{e}");
}

/// The address space every allowed input runs in (docs/limits.md). The largest measured
/// is 337 MB resident (`dynamic` over a 10^5-row CSV motion fitted by the spline, 2026-12-22); the rest of the gigabyte
/// is the headroom of virtual over resident memory (thread stacks, the allocator's arenas).
const MEMORY_BOUND: u64 = 1 << 30;

/// docs/limits.md's largest resident memory of these runs, bytes, with a tenth for the
/// allocator's variation between runs: a run past it makes the page's figure untrue.
const STATED_LARGEST_RESIDENT: u64 = 337_000_000 + 34_000_000;

/// The wall time each worst allowed input is given: they took 3–14 s on the shared two-core
/// machine under a load average of 5–7, so 60 s holds under four times that load, and a run
/// that is quadratic where it should be linear (10^5 spline rows took 169 s before its fit
/// and evaluation became linear) does not fit.
const TIME_BOUND: Duration = Duration::from_secs(60);

/// Runs `args` under the bounds: exit 0, 1 or 2, in time, no panic, and within the memory.
fn within_bounds(args: &[&str]) -> bounded::Bounded {
    let run = run_bounded(args, MEMORY_BOUND, TIME_BOUND, false);
    assert!(
        !run.timed_out,
        "{args:?}: still running after {TIME_BOUND:?}"
    );
    assert!(
        matches!(run.code, Some(0..=2)),
        "{args:?}: exit {:?} (a signal: an allocation past {MEMORY_BOUND} bytes aborts) \
         after {:?}: {}",
        run.code,
        run.elapsed,
        run.stderr
    );
    assert!(!run.stderr.contains("panicked"), "{args:?}: {}", run.stderr);
    eprintln!(
        "{:.0} MB resident, {:.1} s: {}",
        run.peak_resident as f64 / 1e6,
        run.elapsed.as_secs_f64(),
        args.join(" ").chars().take(120).collect::<String>()
    );
    assert!(
        run.peak_resident <= STATED_LARGEST_RESIDENT,
        "{args:?}: {} bytes resident, more than docs/limits.md's largest",
        run.peak_resident
    );
    run
}

#[test]
fn the_most_instants_allowed_run_within_the_bounds() {
    for command in [
        &["dynamic"][..],
        &["max-load", "--dynamic"],
        &["simulate", "--probe", "inverse"],
    ] {
        let args = with(command, &["--samples", "100000", "--json"]);
        within_bounds(&strs(&args));
    }
}

/// A motion file at both limits at once: 10^5 rows (the row limit) of seven 20-digit numbers,
/// 15 MB (the byte limit is 16 MiB), as CSV fitted by the spline (its worst fit); and as JSON,
/// whose keys make the same rows too long for the byte limit, its first rows up to 15 MB by
/// the Slote–Stone law. Each run must be read and run (exit 0): a file refused by its size
/// measures nothing, as the JSON of all 10^5 rows once did here.
#[test]
fn the_largest_motion_file_allowed_runs_within_the_bounds() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("m.csv");
    let json = dir.path().join("m.json");
    let mut c = std::io::BufWriter::new(std::fs::File::create(&csv).unwrap());
    let mut j = std::io::BufWriter::new(std::fs::File::create(&json).unwrap());
    writeln!(c, "t,theta1,theta2,theta8,theta5,theta6,theta7").unwrap();
    write!(j, "[").unwrap();
    let mut json_bytes = 0;
    for i in 0..100_000 {
        let t = i as f64 * 1e-3;
        let a = |k: f64| format!("{:.17}", 90.0 + 10.0 * (t * k).sin());
        let row = [
            a(0.1),
            a(0.2),
            a(0.3),
            format!("-{}", a(0.4)),
            format!("-{}", a(0.5)),
            format!("-{}", a(0.6)),
        ];
        writeln!(c, "{t:.17},{}", row.join(",")).unwrap();
        let sep = if i == 0 { "" } else { "," };
        let object = format!(
            "{sep}{{\"t\":{t:.17},\"theta1\":{},\"theta2\":{},\"theta8\":{},\"theta5\":{},\
             \"theta6\":{},\"theta7\":{}}}",
            row[0], row[1], row[2], row[3], row[4], row[5]
        );
        if json_bytes + object.len() < 15_500_000 {
            json_bytes += object.len();
            j.write_all(object.as_bytes()).unwrap();
        }
    }
    write!(j, "]").unwrap();
    drop((c, j));
    for path in [&csv, &json] {
        let bytes = std::fs::metadata(path).unwrap().len();
        assert!(
            bytes > 14_000_000 && bytes <= 16 << 20,
            "{path:?}: {bytes} bytes"
        );
    }
    let csv = csv.to_str().unwrap();
    let json = json.to_str().unwrap();
    // Synthetic angles: the elbow at exactly 0° at t = 0 is outside its range by round-off.
    for args in [
        &[
            "dynamic",
            "--motion",
            csv,
            "--motion-fit",
            "spline",
            "--allow-any-posture",
            "--json",
        ][..],
        &[
            "max-load",
            "--dynamic",
            "--motion",
            csv,
            "--motion-fit",
            "spline",
            "--allow-any-posture",
            "--json",
        ],
        &["dynamic", "--motion", json, "--allow-any-posture", "--json"],
    ] {
        let run = within_bounds(args);
        assert_eq!(run.code, Some(0), "{args:?}: {}", run.stderr);
    }
}

/// An OpenSim motion at the same limits: 10^5 rows of the eight coordinates, padded as
/// OpenSim pads them, 14 MB; the measured trunk adds a seventh law to the spline's fit. Two
/// instants are printed: printing 10^5 (the heavy part, 12 s of CPU) is the CSV case's above,
/// and this one holds the reader, the mapping and the fit to the bounds.
#[test]
fn the_largest_opensim_motion_allowed_runs_within_the_bounds() {
    let dir = tempfile::tempdir().unwrap();
    let mot = dir.path().join("m.mot");
    let mut f = std::io::BufWriter::new(std::fs::File::create(&mot).unwrap());
    let labels = [
        "time",
        "pelvis_tilt",
        "hip_flexion_r",
        "knee_angle_r",
        "ankle_angle_r",
        "lumbar_extension",
        "arm_flex_r",
        "elbow_flex_r",
        "wrist_flex_r",
    ];
    write!(
        f,
        "Coordinates\nversion=1\nnRows=100000\nnColumns=9\ninDegrees=yes\nendheader\n{}\n",
        labels.join("\t")
    )
    .unwrap();
    for i in 0..100_000 {
        let t = i as f64 * 1e-3;
        let a = |k: f64, amplitude: f64| format!("{:>15.9}", amplitude * (t * k).sin());
        let row = [
            format!("{t:>15.9}"),
            a(0.1, -30.0),
            a(0.2, 40.0),
            format!("{:>15.9}", 20.0 + 20.0 * (t * 0.3).sin()),
            a(0.4, 5.0),
            a(0.5, -20.0),
            a(0.6, 30.0),
            format!("{:>15.9}", 30.0 + 10.0 * (t * 0.7).sin()),
            a(0.8, 10.0),
        ];
        writeln!(f, "{}", row.join("\t")).unwrap();
    }
    drop(f);
    let bytes = std::fs::metadata(&mot).unwrap().len();
    assert!(bytes > 13_000_000 && bytes <= 16 << 20, "{bytes} bytes");
    let mot = mot.to_str().unwrap();
    within_bounds(&[
        "max-load",
        "--dynamic",
        "--motion",
        mot,
        "--motion-fit",
        "spline",
        "--trunk-split",
        "measured",
        "--allow-any-posture",
        "--samples",
        "2",
        "--json",
    ]);
}

/// `critical`'s memory grows with one angle's values, not with the grid (BENCHMARKS.md: 12 MB
/// at 2°, 23 MB at 1°), and its time is said before it starts (below); the 2° grid with a load
/// is run here, the finest allowed (about 0.5°) takes minutes.
#[test]
fn a_fine_critical_search_runs_within_the_bounds() {
    within_bounds(&[
        "critical",
        "--range",
        "floor-reach",
        "--step",
        "2",
        "--load",
        "200",
        "--json",
    ]);
}

/// `diff` at just under its byte limit, both sides together (32 MiB): two 16 MB documents of
/// 8.8 × 10^5 numbers each, compared (the same numbers: exit 0). Two 60 MB documents, as this
/// test once wrote, are refused by their size and measured nothing.
#[test]
fn the_largest_diff_allowed_runs_within_the_bounds() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a.json"), dir.path().join("b.json"));
    let mut f = std::io::BufWriter::new(std::fs::File::create(&a).unwrap());
    write!(f, "{{\"x\": [").unwrap();
    for i in 0..880_000u32 {
        let sep = if i == 0 { "" } else { "," };
        write!(f, "{sep}{:.15}", f64::from(i) * 1e-7).unwrap();
    }
    write!(f, "]}}").unwrap();
    drop(f);
    std::fs::copy(&a, &b).unwrap();
    let bytes = std::fs::metadata(&a).unwrap().len();
    assert!(bytes > 15_000_000 && 2 * bytes <= 32 << 20, "{bytes} bytes");
    let run = within_bounds(&["diff", a.to_str().unwrap(), b.to_str().unwrap()]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
}

/// The memory bound is a real one: the same largest motion file's dynamic run in an eighth of
/// it (128 MiB, less than it needs) fails its allocation, which `within_bounds` would refuse.
#[test]
fn the_memory_bound_bites() {
    let args = with(&["dynamic"], &["--samples", "100000", "--json"]);
    let run = run_bounded(&strs(&args), MEMORY_BOUND / 8, TIME_BOUND, false);
    assert_eq!(run.code, None, "ran in 128 MiB: the bound would not bite");
}

/// The first line of stderr of `args`, read while the command runs (it is then killed): a
/// long run's estimate comes before its work.
fn first_stderr_line(args: &[&str]) -> String {
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_sagittal-under-test"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let stderr = child.stderr.take().unwrap();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let mut line = String::new();
        let _ = std::io::BufReader::new(stderr).read_line(&mut line);
        let _ = tx.send(line);
    });
    // Parsing and the estimate take milliseconds; the runs below take tens of seconds.
    let line = rx.recv_timeout(Duration::from_secs(5)).unwrap_or_default();
    let _ = child.kill();
    let _ = child.wait();
    line
}

#[test]
fn a_long_run_says_its_estimate_before_it_starts() {
    // The 1° grid: 21–38 s measured (BENCHMARKS.md).
    let line = first_stderr_line(&["critical", "--range", "floor-reach", "--step", "1"]);
    assert!(
        line.starts_with(
            "critical: 5.74e12 grid postures (the bound-pruned search); expected \
                          to take tens of seconds"
        ),
        "{line:?}"
    );
    let line = first_stderr_line(&[
        "critical",
        "--range",
        "floor-reach",
        "--step",
        "2",
        "--exhaustive",
    ]);
    assert!(
        line.contains("the exhaustive sweep") && line.contains("tens of minutes"),
        "{line:?}"
    );
    // 2 s at dt = 10 µs: 2 × 10^5 replay steps.
    let args = with(&["simulate", "--probe", "replay"], &["--dt", "1e-5"]);
    let line = first_stderr_line(&strs(&args));
    assert!(
        line.starts_with("simulate: 2.00e5 rapier steps; expected to take tens of seconds"),
        "{line:?}"
    );
}
