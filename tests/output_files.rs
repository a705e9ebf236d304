//! Output that never destroys what it does not own: `validate --out` replaces only an earlier
//! report of the program (its marker file), refuses anything else before the run, and leaves
//! the earlier report and no temporary behind when interrupted; every other output file is
//! put in place by a rename, refused when it names an input or another output, and a failed
//! write is an error. (Replacing an earlier report through a symbolic link is in
//! `validate.rs`, which runs the suite to the end.)

mod support;

use std::path::Path;
use std::process::Stdio;
use std::time::{Duration, Instant};

use support::{failed_io, io_failure, rejected, sagittal, IO_FAILURE};

/// The file names in `dir`, sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// The SHA-256 of `bytes` in hex, as a report's marker records it.
fn sha256(bytes: &[u8]) -> String {
    use sha2::{Digest, Sha256};
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// An earlier report as the program writes it: the marker listing its one file with its
/// SHA-256 and size.
fn earlier_report(dir: &Path) {
    std::fs::create_dir_all(dir).unwrap();
    std::fs::write(dir.join("report.json"), "earlier").unwrap();
    std::fs::write(
        dir.join(".sagittal-report"),
        format!(
            "sagittal validate report\n{} 7 report.json\n",
            sha256(b"earlier")
        ),
    )
    .unwrap();
}

#[test]
fn validate_refuses_a_directory_holding_anything_but_its_report() {
    let root = tempfile::tempdir().unwrap();
    // The issue's reproduction: a file of the user's beside a subdirectory of the user's.
    let out = root.path().join("a");
    std::fs::create_dir_all(out.join("b")).unwrap();
    std::fs::write(out.join("other.txt"), "p").unwrap();
    std::fs::write(out.join("b/precious.txt"), "q").unwrap();
    let stderr = rejected(&["validate", "--cases", "2", "--out", out.to_str().unwrap()]);
    assert!(
        stderr.contains("--out") && stderr.contains(out.to_str().unwrap()),
        "{stderr}"
    );
    assert_eq!(std::fs::read_to_string(out.join("other.txt")).unwrap(), "p");
    assert_eq!(
        std::fs::read_to_string(out.join("b/precious.txt")).unwrap(),
        "q"
    );
    // An earlier report with a file of the user's added is the user's too.
    let report = root.path().join("r");
    earlier_report(&report);
    std::fs::write(report.join("notes.md"), "mine").unwrap();
    let stderr = rejected(&["validate", "--out", report.to_str().unwrap()]);
    assert!(stderr.contains("notes.md"), "{stderr}");
    // A forged marker that lists the user's file, by name alone or with a made-up hash, does
    // not make it the program's: both are refused, the file kept.
    let forged = root.path().join("forged");
    std::fs::create_dir(&forged).unwrap();
    std::fs::write(forged.join("notes.txt"), "mine").unwrap();
    for marker in [
        "sagittal validate report\nnotes.txt\n".to_string(),
        format!("sagittal validate report\n{} 4 notes.txt\n", "0".repeat(64)),
    ] {
        std::fs::write(forged.join(".sagittal-report"), marker).unwrap();
        let stderr = rejected(&["validate", "--out", forged.to_str().unwrap()]);
        assert!(stderr.contains("notes.txt"), "{stderr}");
        assert_eq!(
            std::fs::read_to_string(forged.join("notes.txt")).unwrap(),
            "mine"
        );
    }
    std::fs::remove_dir_all(&forged).unwrap();
    // So is a report directory without the marker (an older program's, or a look-alike).
    let plain = root.path().join("plain");
    std::fs::create_dir(&plain).unwrap();
    std::fs::write(plain.join("report.json"), "{}").unwrap();
    rejected(&["validate", "--out", plain.to_str().unwrap()]);
    // Nothing was created beside them: no temporary left by a refusal.
    assert_eq!(names(root.path()), ["a", "plain", "r"]);
}

#[test]
fn validate_refuses_an_unwritable_out_before_the_run() {
    // A directory under /proc cannot be created: refused when the command starts (a
    // temporary directory is made beside --out first), not after the suite has run. The
    // suite takes over 20 s of CPU even at two cases; the refusal takes milliseconds, so a
    // 10 s limit tells the two apart on any machine.
    let out = sagittal()
        .args(["validate", "--cases", "2", "--out", "/proc/sagittal-report"])
        .timeout(Duration::from_secs(10))
        .output()
        .unwrap();
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("--out") && stderr.contains("/proc/sagittal-report"),
        "{stderr}"
    );
}

#[test]
fn validate_refuses_the_current_directory_even_when_it_is_a_report() {
    // Replacing the directory the command runs in would leave the user's shell in a deleted
    // directory: refused at once, the report and its directory as they were.
    let root = tempfile::tempdir().unwrap();
    let out = root.path().join("r");
    earlier_report(&out);
    let o = sagittal()
        .current_dir(&out)
        .args(["validate", "--cases", "2", "--out", "."])
        .timeout(Duration::from_secs(10))
        .output()
        .unwrap();
    let stderr = String::from_utf8(o.stderr).unwrap();
    assert_eq!(o.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("current one"), "{stderr}");
    assert_eq!(names(&out), [".sagittal-report", "report.json"]);
    assert_eq!(names(root.path()), ["r"]);
}

/// Starts `validate` on an earlier report, waits for its temporary directory to appear (the
/// run is under way), delivers `signal`, and checks that the earlier report is whole and no
/// temporary is left.
fn interrupted(signal: libc::c_int) {
    let root = tempfile::tempdir().unwrap();
    let out = root.path().join("r");
    earlier_report(&out);
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_sagittal-under-test"))
        .args(["validate", "--cases", "2", "--out"])
        .arg(&out)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let started = Instant::now();
    while names(root.path()).len() < 2 {
        assert!(
            started.elapsed() < Duration::from_secs(60),
            "no temporary report directory appeared beside --out"
        );
        assert!(child.try_wait().unwrap().is_none(), "validate ended early");
        std::thread::sleep(Duration::from_millis(20));
    }
    // SAFETY: sending a signal to the child this test started and has not yet reaped.
    assert_eq!(unsafe { libc::kill(child.id() as libc::pid_t, signal) }, 0);
    let output = child.wait_with_output().unwrap();
    assert_eq!(output.status.code(), Some(130), "signal {signal}");
    let stderr = String::from_utf8(output.stderr).unwrap();
    assert!(stderr.contains("interrupted"), "{stderr}");
    assert_eq!(names(root.path()), ["r"], "a temporary was left behind");
    assert_eq!(names(&out), [".sagittal-report", "report.json"]);
    assert_eq!(
        std::fs::read_to_string(out.join("report.json")).unwrap(),
        "earlier"
    );
}

#[test]
fn an_interrupted_validate_leaves_the_earlier_report_and_no_temporary() {
    interrupted(libc::SIGINT);
    interrupted(libc::SIGTERM);
}

#[test]
fn an_output_over_an_input_or_another_output_is_refused() {
    let root = tempfile::tempdir().unwrap();
    let motion = root.path().join("m.csv");
    std::fs::write(&motion, "the user's motion").unwrap();
    let m = motion.to_str().unwrap();
    let stderr = rejected(&["dynamic", "--motion", m, "--csv", m]);
    assert!(
        stderr.contains("--csv") && stderr.contains("--motion"),
        "{stderr}"
    );
    // The same file by another spelling.
    let dotted = root.path().join(".").join("m.csv");
    rejected(&["dynamic", "--motion", m, "--plot", dotted.to_str().unwrap()]);
    assert_eq!(
        std::fs::read_to_string(&motion).unwrap(),
        "the user's motion"
    );
    let x = root.path().join("x");
    let x = x.to_str().unwrap();
    let stderr = rejected(&[
        "dynamic",
        "--from",
        "90,90,90,-90,-90,-90",
        "--to",
        "90,90,20,-90,-90,-90",
        "--csv",
        x,
        "--plot",
        x,
    ]);
    assert!(
        stderr.contains("--plot") && stderr.contains("--csv"),
        "{stderr}"
    );
    assert_eq!(names(root.path()), ["m.csv"]);
}

#[test]
fn outputs_are_replaced_whole_through_links_and_leave_no_temporary() {
    let root = tempfile::tempdir().unwrap();
    let real = root.path().join("real.csv");
    std::fs::write(&real, "old").unwrap();
    let link = root.path().join("link.csv");
    std::os::unix::fs::symlink(&real, &link).unwrap();
    sagittal()
        .args([
            "dynamic",
            "--from",
            "90,90,90,-90,-90,-90",
            "--to",
            "90,90,20,-90,-90,-90",
            "--duration",
            "1",
            "--csv",
        ])
        .arg(&link)
        .assert()
        .success();
    assert!(std::fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    assert!(std::fs::read_to_string(&real).unwrap().starts_with("t,"));
    assert_eq!(names(root.path()), ["link.csv", "real.csv"]);
}

/// The commands that write a picture, each with the option naming it: `static` and
/// `max-load` (`--figure`), `dynamic`, `max-load --dynamic` and `critical` (`--plot`).
fn picture_commands(path: &str) -> Vec<(Vec<&str>, &'static str)> {
    let posture = ["--posture", "90,90,90,-90,-90,-90"];
    let lift = [
        "--from",
        "60,120,20,-90,-80,-80",
        "--to",
        "90,90,90,-90,-90,-90",
        "--mean-velocity",
        "25",
    ];
    vec![
        (
            [&["static"], &posture[..], &["--figure", path]].concat(),
            "--figure",
        ),
        (
            [&["max-load"], &posture[..], &["--figure", path]].concat(),
            "--figure",
        ),
        (
            [&["dynamic"], &lift[..], &["--plot", path]].concat(),
            "--plot",
        ),
        (
            [&["max-load", "--dynamic"], &lift[..], &["--plot", path]].concat(),
            "--plot",
        ),
        (
            vec!["critical", "--range", "floor-knuckle", "--plot", path],
            "--plot",
        ),
    ]
}

#[test]
fn a_failed_write_is_an_io_failure_naming_the_path() {
    // /dev/full takes no bytes: every write to it fails with "no space left on device". That
    // is no fault of the command line: exit code 3, not 2, with the option and its path (the
    // pictures and the standard output: a_full_device_is_one_line_naming_the_output_…).
    if !Path::new("/dev/full").exists() {
        return;
    }
    let upright = "90,90,90,-90,-90,-90";
    let lift = [
        "--from",
        upright,
        "--to",
        "90,90,20,-90,-90,-90",
        "--duration",
        "1",
    ];
    let args = [&["dynamic"][..], &lift, &["--csv", "/dev/full"]].concat();
    let stderr = failed_io(&args);
    assert!(stderr.contains("--csv /dev/full"), "{args:?}: {stderr}");
    // The same refusal of a value is still bad input.
    rejected(&[
        "static",
        "--posture",
        "90,90,90,-90,-90,x",
        "--figure",
        "/dev/full",
    ]);
}

#[test]
fn an_unwritable_or_non_directory_picture_or_report_path_is_one_line_naming_it() {
    let root = tempfile::tempdir().unwrap();
    let file = root.path().join("file.txt");
    std::fs::write(&file, "the user's").unwrap();
    let under_file = file.join("x.svg");
    let under_file = under_file.to_str().unwrap();
    // Unwritable: nothing can be created in /proc, whoever runs the test (root included).
    for (path, cause) in [
        ("/proc/sagittal-figure.svg", "writable directory"),
        (under_file, "existing directory"),
    ] {
        for (args, option) in picture_commands(path) {
            let stderr = rejected(&args);
            assert!(
                stderr.contains(option) && stderr.contains(path) && stderr.contains(cause),
                "{args:?}: {stderr}"
            );
        }
    }
    // --out: a file, a path under a file, and a device are not directories; /proc's is
    // unwritable (validate_refuses_an_unwritable_out_before_the_run).
    let file_path = file.to_str().unwrap();
    for (out, cause) in [
        (file_path, "expected a directory"),
        (under_file, "parent directory exists"),
        ("/dev/full", "expected a directory"),
    ] {
        let stderr = rejected(&["validate", "--cases", "2", "--out", out]);
        assert!(
            stderr.contains("--out") && stderr.contains(out) && stderr.contains(cause),
            "--out {out}: {stderr}"
        );
    }
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "the user's");
    assert_eq!(names(root.path()), ["file.txt"]);
}

#[test]
fn a_full_device_is_one_line_naming_the_output_and_its_cause() {
    // /dev/full takes no bytes: every write to it fails with "no space left on device".
    if !Path::new("/dev/full").exists() {
        return;
    }
    for (args, option) in picture_commands("/dev/full") {
        let stderr = io_failure(sagittal().args(&args));
        assert!(
            stderr.contains(option)
                && stderr.contains("/dev/full")
                && stderr.contains("No space left on device"),
            "{args:?}: {stderr}"
        );
    }
    // The standard output on a full disk (`> file`): named as such.
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    // (std's `output` keeps a standard output set explicitly; assert_cmd's would pipe it.)
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_sagittal-under-test"))
        .args(["static", "--posture", "90,90,90,-90,-90,-90"])
        .stdout(full)
        .output()
        .unwrap();
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(IO_FAILURE), "{stderr}");
    assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    assert!(
        stderr.contains("standard output") && stderr.contains("No space left on device"),
        "{stderr}"
    );
}

/// The binary on `args` with files limited to `bytes` (RLIMIT_FSIZE) and SIGXFSZ ignored,
/// so that a write past the limit fails with "File too large" as one on a full disk fails: a
/// full disk for any path, the earlier file at it included, without a disk to fill.
fn on_a_nearly_full_disk<S: AsRef<std::ffi::OsStr>>(args: &[S], bytes: u64) -> assert_cmd::Command {
    use std::os::unix::process::CommandExt as _;
    let mut cmd = std::process::Command::new(env!("CARGO_BIN_EXE_sagittal-under-test"));
    cmd.args(args);
    // SAFETY: between fork and exec only async-signal-safe calls (setrlimit, signal).
    unsafe {
        cmd.pre_exec(move || {
            let limit = libc::rlimit {
                rlim_cur: bytes,
                rlim_max: bytes,
            };
            if libc::setrlimit(libc::RLIMIT_FSIZE, &limit) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
            Ok(())
        });
    }
    assert_cmd::Command::from_std(cmd)
}

#[test]
fn a_write_that_fails_midway_leaves_the_earlier_file_or_report_as_it_was() {
    let root = tempfile::tempdir().unwrap();
    let earlier = root.path().join("earlier.svg");
    let path = earlier.to_str().unwrap();
    // 2 kB: less than any picture (the smallest, static's, is over 6 kB), more than the
    // earlier file.
    for (args, option) in picture_commands(path) {
        std::fs::write(&earlier, "the earlier picture").unwrap();
        let stderr = io_failure(&mut on_a_nearly_full_disk(&args, 2048));
        assert!(
            stderr.contains(option) && stderr.contains(path) && stderr.contains("File too large"),
            "{args:?}: {stderr}"
        );
        assert_eq!(
            std::fs::read_to_string(&earlier).unwrap(),
            "the earlier picture",
            "{args:?}"
        );
        assert_eq!(
            names(root.path()),
            ["earlier.svg"],
            "{args:?}: a temporary left"
        );
    }
    // An earlier report: index.html alone is larger than the limit.
    let report = root.path().join("report");
    earlier_report(&report);
    let report_path = report.to_str().unwrap();
    let stderr = io_failure(&mut on_a_nearly_full_disk(
        &["validate", "--cases", "2", "--out", report_path],
        4096,
    ));
    assert!(stderr.contains("File too large"), "{stderr}");
    assert_eq!(names(&report), [".sagittal-report", "report.json"]);
    assert_eq!(
        std::fs::read_to_string(report.join("report.json")).unwrap(),
        "earlier"
    );
    assert_eq!(
        names(root.path()),
        ["earlier.svg", "report"],
        "a temporary left"
    );
}

#[test]
fn golden_update_writes_the_set_whole_or_not_at_all() {
    // The last file of the set (in name order) cannot be written: a directory stands in its
    // place. Nothing of the set may be written before the failure.
    let root = tempfile::tempdir().unwrap();
    std::fs::create_dir(root.path().join("table3.json")).unwrap();
    let stderr = rejected(&["golden", "--update", "--dir", root.path().to_str().unwrap()]);
    assert!(stderr.contains("table3.json"), "{stderr}");
    assert_eq!(names(root.path()), ["table3.json"]);
}

/// Three shards of a quick critical run in `dir`: c0.json, c1.json, c2.json.
fn critical_parts(dir: &Path) -> Vec<std::path::PathBuf> {
    (0..3)
        .map(|k| {
            let out = sagittal()
                .args(["critical", "--range", "knuckle-shoulder", "--step", "20"])
                .arg(format!("--shard={k}/3"))
                .output()
                .unwrap();
            assert!(out.status.success());
            let path = dir.join(format!("c{k}.json"));
            std::fs::write(&path, out.stdout).unwrap();
            path
        })
        .collect()
}

#[test]
fn merge_out_names_no_part_by_any_spelling_or_link() {
    let root = tempfile::tempdir().unwrap();
    let dir = root.path().join("parts");
    std::fs::create_dir(&dir).unwrap();
    let parts = critical_parts(&dir);
    let before: Vec<Vec<u8>> = parts.iter().map(|p| std::fs::read(p).unwrap()).collect();
    std::os::unix::fs::symlink(&parts[1], dir.join("link.json")).unwrap();
    std::fs::hard_link(&parts[1], dir.join("hard.json")).unwrap();
    std::fs::create_dir(dir.join("sub")).unwrap();
    for out in [
        "./c1.json".to_string(),
        dir.join("c2.json").to_str().unwrap().to_string(),
        "sub/../c0.json".into(),
        "../parts/c0.json".into(),
        "link.json".into(),
        "hard.json".into(),
    ] {
        let out_args = sagittal()
            .current_dir(&dir)
            .args(["merge", "c0.json", "c1.json", "c2.json", "--out", &out])
            .output()
            .unwrap();
        let stderr = String::from_utf8(out_args.stderr).unwrap();
        assert_eq!(out_args.status.code(), Some(2), "--out {out}: {stderr}");
        assert!(stderr.contains("PART") && stderr.contains(&out), "{stderr}");
        for (p, b) in parts.iter().zip(&before) {
            assert_eq!(&std::fs::read(p).unwrap(), b, "--out {out} changed {p:?}");
        }
    }
    // Another path is written.
    sagittal()
        .current_dir(&dir)
        .args(["merge", "c0.json", "c1.json", "c2.json", "--out", "m.json"])
        .assert()
        .success();
}

#[test]
fn merge_into_a_report_directory_deletes_nothing_of_the_users() {
    // Two hand-made parts of a validate run with no cases: the merge refuses --out before it
    // assembles anything.
    let root = tempfile::tempdir().unwrap();
    let version = env!("CARGO_PKG_VERSION");
    let mut parts = vec![];
    for k in 0..2 {
        let path = root.path().join(format!("v{k}.json"));
        std::fs::write(
            &path,
            format!(
                r#"{{"schema":"sagittal/part/1","version":"{version}","command":"validate","shard":{{"index":{k},"count":2}},"arguments":["validate","--cases","2"],"elapsed_seconds":1,"result":{{"cases":[],"sections_s":[]}}}}"#
            ),
        )
        .unwrap();
        parts.push(path.to_str().unwrap().to_string());
    }
    let out = root.path().join("r");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    std::fs::write(
        out.join(".sagittal-report"),
        "sagittal validate report\nnotes.txt\n",
    )
    .unwrap();
    let o = out.to_str().unwrap();
    let stderr = rejected(&["merge", &parts[0], &parts[1], "--out", o]);
    assert!(stderr.contains("notes.txt"), "{stderr}");
    assert_eq!(
        std::fs::read_to_string(out.join("notes.txt")).unwrap(),
        "mine"
    );
    // A part inside the directory that would be replaced is refused as such.
    std::fs::copy(&parts[1], out.join("v1.json")).unwrap();
    let inner = out.join("v1.json");
    let stderr = rejected(&["merge", &parts[0], inner.to_str().unwrap(), "--out", o]);
    assert!(stderr.contains("outside the report directory"), "{stderr}");
}

#[test]
fn golden_update_replaces_only_golden_files_and_never_through_a_link_out() {
    let root = tempfile::tempdir().unwrap();
    let important = root.path().join("important.txt");
    std::fs::write(&important, "the user's").unwrap();
    let g = root.path().join("g");
    std::fs::create_dir(&g).unwrap();
    let fig5 = g.join("fig5.json");
    let dir = g.to_str().unwrap();
    // A link leading out of --dir, to a file and to a device that never ends.
    for target in [important.as_path(), Path::new("/dev/zero")] {
        std::os::unix::fs::symlink(target, &fig5).unwrap();
        let stderr = rejected(&["golden", "--update", "--dir", dir]);
        assert!(
            stderr.contains("--dir") && stderr.contains("leading out"),
            "{stderr}"
        );
        std::fs::remove_file(&fig5).unwrap();
    }
    // A foreign file of the same name, and a FIFO.
    std::fs::write(&fig5, "my notes").unwrap();
    let stderr = rejected(&["golden", "--update", "--dir", dir]);
    assert!(stderr.contains("not replaced"), "{stderr}");
    assert_eq!(std::fs::read_to_string(&fig5).unwrap(), "my notes");
    std::fs::remove_file(&fig5).unwrap();
    mkfifo(&fig5);
    let out = sagittal()
        .args(["golden", "--update", "--dir", dir])
        .timeout(Duration::from_secs(20))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2), "a FIFO golden file");
    assert!(String::from_utf8_lossy(&out.stderr).contains("regular file"));
    std::fs::remove_file(&fig5).unwrap();
    assert_eq!(std::fs::read_to_string(&important).unwrap(), "the user's");
    assert_eq!(names(&g), Vec::<String>::new(), "nothing written");
    // Golden files are replaced (and a link inside --dir is written through).
    sagittal()
        .args(["golden", "--update", "--dir", dir])
        .assert()
        .success();
    sagittal()
        .args(["golden", "--update", "--dir", dir])
        .assert()
        .success();
}

/// Makes a FIFO at `path`.
fn mkfifo(path: &Path) {
    let c = std::ffi::CString::new(path.to_str().unwrap()).unwrap();
    // SAFETY: a NUL-terminated path; mkfifo reads nothing else.
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
}

#[test]
fn an_output_hard_linked_to_an_input_is_refused() {
    let root = tempfile::tempdir().unwrap();
    let motion = root.path().join("m.csv");
    std::fs::write(
        &motion,
        "t,theta1,theta2,theta8,theta5,theta6,theta7\n0,90,90,90,-90,-90,-90\n1,90,90,20,-90,-90,-90\n",
    )
    .unwrap();
    let before = std::fs::read(&motion).unwrap();
    let hard = root.path().join("h");
    std::fs::hard_link(&motion, &hard).unwrap();
    let (m, h) = (motion.to_str().unwrap(), hard.to_str().unwrap());
    for (args, option) in [
        (vec!["dynamic", "--motion", m, "--csv", h], "--csv"),
        (vec!["dynamic", "--motion", m, "--plot", h], "--plot"),
        (
            vec!["max-load", "--dynamic", "--motion", m, "--plot", h],
            "--plot",
        ),
    ] {
        let stderr = rejected(&args);
        assert!(
            stderr.contains(option) && stderr.contains("--motion"),
            "{stderr}"
        );
        assert_eq!(std::fs::read(&motion).unwrap(), before);
        assert_eq!(
            std::fs::read(&hard).unwrap(),
            before,
            "the link was replaced"
        );
    }
}

/// `merge --out` treats an existing file as `golden --update` treats a golden file (found by
/// tests/file_surfaces.rs): it replaces an earlier output of `critical`, and refuses a foreign
/// file and a symbolic link leading out of its directory, which it used to overwrite.
#[test]
fn merge_replaces_only_an_earlier_critical_output() {
    let dir = tempfile::tempdir().unwrap();
    let w = dir.path().join("w");
    std::fs::create_dir(&w).unwrap();
    let mut parts = Vec::new();
    for k in 0..2 {
        let out = sagittal()
            .args(["critical", "--range", "floor-knuckle", "--step", "30"])
            .args(["--shard", &format!("{k}/2")])
            .output()
            .unwrap();
        assert!(out.status.success());
        let path = w.join(format!("c{k}.json"));
        std::fs::write(&path, &out.stdout).unwrap();
        parts.push(path);
    }
    let merge = |out: &Path| {
        let mut c = sagittal();
        c.arg("merge").args(&parts).arg("--out").arg(out);
        c
    };
    let foreign = "notes\n";
    std::fs::write(dir.path().join("beside.txt"), foreign).unwrap();
    std::fs::write(w.join("notes.txt"), foreign).unwrap();
    std::os::unix::fs::symlink(dir.path().join("beside.txt"), w.join("link.txt")).unwrap();
    for (name, needle) in [
        ("notes.txt", "not an earlier output"),
        ("link.txt", "leading out"),
    ] {
        let out = merge(&w.join(name)).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{name}: {err}");
        assert!(
            err.contains("--out") && err.contains(needle),
            "{name}: {err}"
        );
    }
    assert_eq!(
        std::fs::read_to_string(w.join("notes.txt")).unwrap(),
        foreign
    );
    assert_eq!(
        std::fs::read_to_string(dir.path().join("beside.txt")).unwrap(),
        foreign
    );
    let merged = w.join("merged.txt");
    for _ in 0..2 {
        assert!(merge(&merged).output().unwrap().status.success());
    }
    assert!(std::fs::read_to_string(&merged)
        .unwrap()
        .starts_with("sagittal — Khalil & Ramadan (1988), critical postures"));
}
