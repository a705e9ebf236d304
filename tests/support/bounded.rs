//! The binary run under a memory and a time limit: its address space capped by
//! `setrlimit(RLIMIT_AS)` in the child before it starts, its run killed at the deadline. A
//! command that needs more memory fails its allocation (an abort, signal 6) and one that runs
//! away is killed (signal 9): either leaves no exit code, which the callers' checks of 0, 1 or
//! 2 refuse.
// Each test file is its own crate and uses a different subset of these.
#![allow(dead_code)]

use std::io::Read;
use std::os::unix::process::CommandExt;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// What a bounded run did.
pub struct Bounded {
    /// The exit code; `None` after a signal (an abort, or the kill at the deadline).
    pub code: Option<i32>,
    pub stdout: Vec<u8>,
    pub stderr: String,
    pub elapsed: Duration,
    pub timed_out: bool,
    /// The child's peak resident memory, bytes (`ru_maxrss` of its `wait4`).
    pub peak_resident: u64,
}

/// Runs the binary with `args` and at most `memory` bytes of address space for `limit` of wall
/// time. Its stdout is kept when `keep_stdout`, else discarded (a 10^5-instant JSON is
/// hundreds of MB).
pub fn run_bounded(args: &[&str], memory: u64, limit: Duration, keep_stdout: bool) -> Bounded {
    run_bounded_in(None, args, memory, limit, keep_stdout)
}

/// [`run_bounded`] in the working directory `dir` (the caller's where `None`), so that a
/// path may be spelt relative to it.
pub fn run_bounded_in(
    dir: Option<&std::path::Path>,
    args: &[&str],
    memory: u64,
    limit: Duration,
    keep_stdout: bool,
) -> Bounded {
    let mut command = Command::new(env!("CARGO_BIN_EXE_sagittal-under-test"));
    if let Some(dir) = dir {
        command.current_dir(dir);
    }
    command
        .args(args)
        .stdin(Stdio::null())
        .stdout(if keep_stdout {
            Stdio::piped()
        } else {
            Stdio::null()
        })
        .stderr(Stdio::piped());
    let cap = libc::rlimit {
        rlim_cur: memory as libc::rlim_t,
        rlim_max: memory as libc::rlim_t,
    };
    // SAFETY: setrlimit is async-signal-safe and touches only the child's own limits; `cap`
    // is a plain value copied into the closure.
    unsafe {
        command.pre_exec(move || {
            if libc::setrlimit(libc::RLIMIT_AS, &cap) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
    let started = Instant::now();
    // Reaped by wait4 below (for its resource usage), not by `Child::wait`.
    #[allow(clippy::zombie_processes)]
    let mut child = command.spawn().expect("the binary starts");
    // Both pipes drained on threads, so a large output cannot stall the child.
    let mut out = child.stdout.take();
    let mut err = child.stderr.take().expect("piped");
    let out_reader = std::thread::spawn(move || {
        let mut bytes = Vec::new();
        if let Some(o) = out.as_mut() {
            let _ = o.read_to_end(&mut bytes);
        }
        bytes
    });
    let err_reader = std::thread::spawn(move || {
        let mut text = String::new();
        let _ = err.read_to_string(&mut text);
        text
    });
    let mut timed_out = false;
    let pid = child.id() as libc::pid_t;
    // Reaped with wait4, not `Child::wait`, for the child's own resource usage (its peak
    // resident memory); `child` is then only dropped, which waits for nothing.
    let mut status: libc::c_int = 0;
    // SAFETY: `rusage` is plain data that wait4 fills.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    loop {
        // SAFETY: a pid of our own child and pointers to locals that outlive the call.
        let r = unsafe { libc::wait4(pid, &mut status, libc::WNOHANG, &mut usage) };
        if r == pid {
            break;
        }
        assert!(r == 0, "wait4: {}", std::io::Error::last_os_error());
        if started.elapsed() > limit && !timed_out {
            timed_out = true;
            let _ = child.kill();
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let elapsed = started.elapsed();
    let code = libc::WIFEXITED(status).then(|| libc::WEXITSTATUS(status));
    Bounded {
        code,
        peak_resident: usage.ru_maxrss as u64 * 1024,
        stdout: out_reader.join().expect("stdout reader"),
        stderr: err_reader.join().expect("stderr reader"),
        elapsed,
        timed_out,
    }
}
