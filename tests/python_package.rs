//! The Python package (`python/`) built and tested from `cargo test`: the package is built by
//! maturin (through `pip install ./python`, as a user installs it) into a virtualenv under
//! the target directory, and its pytest suite (`python/tests`) run against this build's
//! binary — every function against the CLI's JSON and error messages for the same arguments.
//! A machine without Python 3 (or a virtualenv or the pinned tools, which need PyPI) says
//! `skipped`; under `SAGITTAL_REQUIRE_TOOLS` (as in CI) that is a failure.
//!
//! The virtualenv is kept between runs (`target/tmp/python-venv`, with the pinned tools of
//! `python/requirements-test.txt`), or is `SAGITTAL_PACKAGE_VENV`'s (`.ci/run` makes one); the
//! package itself is rebuilt and reinstalled every run.
//! maturin builds in the workspace's own target directory, so it reuses the compiled crates.

mod support;

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

/// The Python that makes the virtualenv: `SAGITTAL_PYTHON`, else `python3`.
fn python() -> String {
    std::env::var("SAGITTAL_PYTHON").unwrap_or_else(|_| "python3".into())
}

/// Runs `cmd`, returning whether it succeeded; its output goes to the test's.
fn run(cmd: &mut Command) -> bool {
    eprintln!("running {cmd:?}");
    match cmd.output() {
        Ok(o) => {
            eprint!("{}", String::from_utf8_lossy(&o.stdout));
            eprint!("{}", String::from_utf8_lossy(&o.stderr));
            o.status.success()
        }
        Err(e) => {
            eprintln!("{e}");
            false
        }
    }
}

/// The virtualenv's Python with the pinned tools: `SAGITTAL_PACKAGE_VENV`'s where it names one
/// (`.ci/run` makes it), else ours, made where missing; `None` where Python, its venv module
/// or PyPI is not to be had.
fn venv() -> Option<PathBuf> {
    if let Some(dir) = std::env::var_os("SAGITTAL_PACKAGE_VENV") {
        let py = Path::new(&dir).join("bin").join("python");
        return py.exists().then_some(py);
    }
    let venv = Path::new(env!("CARGO_TARGET_TMPDIR")).join("python-venv");
    let py = venv.join("bin").join("python");
    let requirements = root().join("python").join("requirements-test.txt");
    let stamp = venv.join("requirements-test.txt");
    let wanted = std::fs::read_to_string(&requirements).ok()?;
    if py.exists() && std::fs::read_to_string(&stamp).ok().as_deref() == Some(wanted.as_str()) {
        return Some(py);
    }
    let _ = std::fs::remove_dir_all(&venv);
    if !run(Command::new(python()).args(["-m", "venv"]).arg(&venv)) {
        return None;
    }
    let installed = run(Command::new(&py)
        .args(["-m", "pip", "install", "--quiet", "-r"])
        .arg(&requirements));
    if !installed {
        return None;
    }
    std::fs::write(&stamp, wanted).ok()?;
    Some(py)
}

#[test]
fn the_python_package_builds_and_passes_its_tests() {
    let present = support::runs(&python(), &["--version"]);
    if !support::tool_present("Python 3", present, "apt-get install python3 python3-venv") {
        return;
    }
    let venv = venv();
    if !support::tool_present(
        "a virtualenv with python/requirements-test.txt",
        venv.is_some(),
        "python3 -m venv, and PyPI for pip install -r python/requirements-test.txt",
    ) {
        return;
    }
    let py = venv.unwrap();
    // The virtualenv's tools (maturin) first on the PATH, as an activated virtualenv has them.
    let bin = py.parent().unwrap().to_path_buf();
    let path = std::env::join_paths(std::iter::once(bin.clone()).chain(std::env::split_paths(
        &std::env::var_os("PATH").unwrap_or_default(),
    )))
    .unwrap();
    let started = std::time::Instant::now();
    // As a user installs it; the pinned maturin of the virtualenv builds it (no isolated
    // build environment, so nothing is fetched for the build).
    let built = run(Command::new(&py)
        .args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--no-build-isolation",
            "--force-reinstall",
            "--no-deps",
        ])
        .arg(root().join("python"))
        .env("PATH", &path)
        .env("VIRTUAL_ENV", bin.parent().unwrap()));
    assert!(built, "pip install ./python failed (output above)");
    eprintln!(
        "the package built and installed in {:.1} s",
        started.elapsed().as_secs_f64()
    );
    let tested = run(Command::new(&py)
        .args(["-m", "pytest", "-q", "-p", "no:cacheprovider"])
        .arg(root().join("python").join("tests"))
        .current_dir(root())
        .env("PATH", &path)
        .env("SAGITTAL_BIN", env!("CARGO_BIN_EXE_sagittal-under-test")));
    assert!(tested, "the package's pytest suite failed (output above)");
}
