//! Bounded memory and time: every size a user sets is refused above its limit (README,
//! "Limits") before anything is allocated or run — exit code 2, one line with the estimate —
//! never a "capacity overflow" panic, an allocation abort or a run of hours. Each command has
//! a time limit, so a regression fails here instead of hanging the suite.

mod support;

use std::io::Write;
use std::time::Duration;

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
    assert!(e.contains("2.50e5"), "{e}");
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
