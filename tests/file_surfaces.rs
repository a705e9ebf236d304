//! A fuzz of the file surfaces `validate --out` was hardened on first: `merge` (parts edited,
//! duplicated, mismatched, claiming huge shard counts, FIFOs, devices, symbolic and hard
//! links, `--out` spelt as each input in every way), `golden --update` (its directory fresh,
//! ours, or holding a foreign file, a link leading out, a FIFO or a device where a golden file
//! goes) and `diff` (the same kinds of input, and documents of several MB). Each generated case
//! runs the binary under a memory and a time bound in a fresh directory that also holds files
//! the program does not own — inside it and beside it — and checks that it exits 0–3, says one
//! line on stderr when it refuses, never panics, aborts or hangs, and leaves every file it does
//! not own byte for byte as it was (a golden file under `golden --update`, and what `merge`
//! writes at a fresh `--out`, are its own). Sized for CI (a fixed seed, 40 cases, seconds);
//! `PROPTEST_CASES` for a deeper run.

#[path = "support/bounded.rs"]
mod bounded;

use std::collections::BTreeMap;
use std::ffi::CString;
use std::os::unix::ffi::OsStrExt;
use std::os::unix::fs::symlink;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::time::Duration;

use bounded::run_bounded_in;
use proptest::prelude::*;
use proptest::test_runner::RngSeed;

/// docs/limits.md: every allowed input runs in 1 GiB.
const MEMORY: u64 = 1 << 30;
/// Each run takes well under a second; 60 s holds on a loaded machine and stops a hang (a
/// FIFO read would block for ever).
const TIME: Duration = Duration::from_secs(60);

/// Text the program does not own, the same in every copy, so a change is seen.
const FOREIGN: &str = "notes that no sagittal command may touch\n";

/// The three shards of one small `critical` run, and the golden set, made once.
struct Inputs {
    parts: [Vec<u8>; 3],
    golden: Vec<(String, Vec<u8>)>,
}

fn inputs() -> &'static Inputs {
    static INPUTS: OnceLock<Inputs> = OnceLock::new();
    INPUTS.get_or_init(|| {
        let run = |args: &[&str]| {
            let r = run_bounded_in(None, args, MEMORY, TIME, true);
            assert_eq!(r.code, Some(0), "{args:?}: {}", r.stderr);
            r.stdout
        };
        let part = |k: usize| {
            let shard = format!("{k}/3");
            run(&[
                "critical",
                "--range",
                "floor-knuckle",
                "--step",
                "30",
                "--shard",
                &shard,
            ])
        };
        let dir = tempfile::tempdir().unwrap();
        let g = dir.path().join("g");
        let r = run_bounded_in(
            None,
            &["golden", "--update", "--dir", g.to_str().unwrap()],
            MEMORY,
            TIME,
            false,
        );
        assert_eq!(r.code, Some(0), "{}", r.stderr);
        let mut golden: Vec<(String, Vec<u8>)> = std::fs::read_dir(&g)
            .unwrap()
            .map(|e| {
                let e = e.unwrap();
                (
                    e.file_name().to_string_lossy().into_owned(),
                    std::fs::read(e.path()).unwrap(),
                )
            })
            .collect();
        golden.sort();
        Inputs {
            parts: [part(0), part(1), part(2)],
            golden,
        }
    })
}

/// A path that is not a regular file of ours, or a link to one.
#[derive(Debug, Clone, Copy)]
enum Odd {
    Fifo,
    DevZero,
    Missing,
    Directory,
    /// The foreign file beside the working directory, through a symbolic link.
    LinkOut,
    /// The foreign file inside it.
    Foreign,
}

fn odd() -> impl Strategy<Value = Odd> {
    prop_oneof![
        Just(Odd::Fifo),
        Just(Odd::DevZero),
        Just(Odd::Missing),
        Just(Odd::Directory),
        Just(Odd::LinkOut),
        Just(Odd::Foreign),
    ]
}

/// One part given to `merge`.
#[derive(Debug, Clone)]
enum Part {
    /// Shard k as written.
    Shard(usize),
    /// Shard k through a symbolic link.
    Linked(usize),
    /// Shard k through a hard link.
    HardLinked(usize),
    /// Shard k with one of its numbers edited (a count, an index, a figure) to this text.
    Edited(usize, &'static str, String),
    /// Shard k cut short at this fraction of its bytes.
    Truncated(usize, u8),
    Odd(Odd),
}

fn edit_value() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("0".to_string()),
        Just("1".to_string()),
        Just("-1".to_string()),
        Just("3000000".to_string()),
        Just("4294967295".to_string()),
        Just("1e308".to_string()),
        Just("null".to_string()),
        Just("\"3\"".to_string()),
        (0u64..10).prop_map(|v| v.to_string()),
    ]
}

/// The run's three shards, each as written or through a link, in any order; in half the
/// cases one change that makes them no longer one run's (a part edited, cut short, replaced by
/// an odd path, repeated, or missing).
fn parts() -> impl Strategy<Value = Vec<Part>> {
    let given = |k: usize, how: u8| match how {
        0 => Part::Linked(k),
        1 => Part::HardLinked(k),
        _ => Part::Shard(k),
    };
    let change = prop_oneof![
        2 => (prop_oneof![Just("count"), Just("index"), Just("considered")], edit_value())
            .prop_map(|(key, v)| Some((0u8, key, v, Odd::Missing))),
        1 => Just(Some((1u8, "", String::new(), Odd::Missing))),
        1 => odd().prop_map(|o| Some((2u8, "", String::new(), o))),
        1 => Just(Some((3u8, "", String::new(), Odd::Missing))),
        1 => Just(Some((4u8, "", String::new(), Odd::Missing))),
        6 => Just(None),
    ];
    (
        Just(vec![0usize, 1, 2]).prop_shuffle(),
        prop::collection::vec(0u8..4, 3),
        change,
        0usize..3,
        1u8..100,
    )
        .prop_map(move |(order, hows, change, at, cut)| {
            let mut parts: Vec<Part> = order
                .iter()
                .zip(&hows)
                .map(|(&k, &h)| given(k, h))
                .collect();
            let k = order[at];
            match change {
                Some((0, key, v, _)) => parts[at] = Part::Edited(k, key, v),
                Some((1, ..)) => parts[at] = Part::Truncated(k, cut),
                Some((2, _, _, o)) => parts[at] = Part::Odd(o),
                Some((3, ..)) => parts.push(Part::Shard(k)),
                Some(_) => {
                    parts.remove(at);
                }
                None => {}
            }
            parts
        })
}

/// Where `merge --out` points.
#[derive(Debug, Clone)]
enum Out {
    /// A path nothing holds.
    Fresh,
    /// The n-th part given, spelt plainly, with `./`, through `../w/`, absolutely, or through a
    /// symbolic or a hard link made for it.
    Input(usize, u8),
    Odd(Odd),
}

fn out() -> impl Strategy<Value = Out> {
    prop_oneof![
        3 => Just(Out::Fresh),
        4 => (0usize..4, 0u8..6).prop_map(|(n, s)| Out::Input(n, s)),
        2 => odd().prop_map(Out::Odd),
    ]
}

/// What a golden file's place holds before `golden --update`.
#[derive(Debug, Clone, Copy)]
enum GoldenPlace {
    /// A golden file as written (ours: it may be replaced).
    Ours,
    /// Nothing.
    Empty,
    Odd(Odd),
}

/// A `diff` input.
#[derive(Debug, Clone, Copy)]
enum DiffInput {
    /// The n-th golden file.
    Golden(usize),
    /// The golden directory.
    GoldenDir,
    /// A document of about this many MB: the golden files' largest repeated in an array.
    Large(u8),
    Odd(Odd),
}

#[derive(Debug, Clone)]
enum Case {
    Merge { parts: Vec<Part>, out: Out },
    GoldenUpdate { places: Vec<GoldenPlace> },
    Diff { a: DiffInput, b: DiffInput },
}

fn golden_place() -> impl Strategy<Value = GoldenPlace> {
    prop_oneof![
        3 => Just(GoldenPlace::Ours),
        1 => Just(GoldenPlace::Empty),
        2 => odd().prop_map(GoldenPlace::Odd),
    ]
}

fn diff_input() -> impl Strategy<Value = DiffInput> {
    prop_oneof![
        3 => (0usize..4).prop_map(DiffInput::Golden),
        1 => Just(DiffInput::GoldenDir),
        1 => (1u8..12).prop_map(DiffInput::Large),
        2 => odd().prop_map(DiffInput::Odd),
    ]
}

fn case() -> impl Strategy<Value = Case> {
    prop_oneof![
        3 => (parts(), out())
            .prop_map(|(parts, out)| Case::Merge { parts, out }),
        1 => prop::collection::vec(golden_place(), 4..=4)
            .prop_map(|places| Case::GoldenUpdate { places }),
        2 => (diff_input(), diff_input()).prop_map(|(a, b)| Case::Diff { a, b }),
    ]
}

fn mkfifo(path: &Path) {
    let c = CString::new(path.as_os_str().as_bytes()).unwrap();
    // SAFETY: a NUL-terminated path and a mode; mkfifo touches nothing else.
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o644) }, 0, "{path:?}");
}

/// Makes `path` the odd thing `o` is (in the working directory `w`, whose parent holds the
/// foreign file beside it).
fn make_odd(w: &Path, path: &Path, o: Odd) {
    match o {
        Odd::Fifo => mkfifo(path),
        Odd::DevZero => symlink("/dev/zero", path).unwrap(),
        Odd::Missing => {}
        Odd::Directory => std::fs::create_dir(path).unwrap(),
        Odd::LinkOut => symlink(w.join("../beside.txt"), path).unwrap(),
        Odd::Foreign => std::fs::write(path, FOREIGN).unwrap(),
    }
}

/// What a tree holds, without following links: each regular file's bytes, each link's target,
/// and the other kinds by name.
fn snapshot(root: &Path) -> BTreeMap<PathBuf, String> {
    let mut out = BTreeMap::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for e in std::fs::read_dir(&dir).unwrap() {
            let e = e.unwrap();
            let path = e.path();
            let kind = e.file_type().unwrap();
            let what = if kind.is_symlink() {
                format!("link to {}", std::fs::read_link(&path).unwrap().display())
            } else if kind.is_dir() {
                stack.push(path.clone());
                "directory".into()
            } else if kind.is_file() {
                let bytes = std::fs::read(&path).unwrap();
                format!("file of {} bytes, {:x?}", bytes.len(), md5ish(&bytes))
            } else {
                "special".into()
            };
            out.insert(path, what);
        }
    }
    out
}

/// A cheap fingerprint of a file's bytes (any change to these small files moves it).
fn md5ish(bytes: &[u8]) -> (u64, u64) {
    let mut a: u64 = 1469598103934665603;
    let mut b: u64 = 0;
    for (i, &x) in bytes.iter().enumerate() {
        a = (a ^ x as u64).wrapping_mul(1099511628211);
        b = b.wrapping_add((x as u64).wrapping_mul(i as u64 + 1));
    }
    (a, b)
}

/// Builds the case's files in `w` and returns its command line and the paths it owns (whose
/// change is allowed).
fn set_up(w: &Path, case: &Case) -> (Vec<String>, Vec<PathBuf>) {
    let inp = inputs();
    std::fs::write(w.join("notes.txt"), FOREIGN).unwrap();
    match case {
        Case::Merge { parts, out } => {
            let mut args = vec!["merge".to_string()];
            let mut given = Vec::new();
            for (n, p) in parts.iter().enumerate() {
                let name = format!("p{n}.json");
                let path = w.join(&name);
                match p {
                    Part::Shard(k) => std::fs::write(&path, &inp.parts[*k]).unwrap(),
                    Part::Linked(k) => {
                        let target = w.join(format!("s{k}.json"));
                        std::fs::write(&target, &inp.parts[*k]).unwrap();
                        symlink(&target, &path).unwrap();
                    }
                    Part::HardLinked(k) => {
                        let target = w.join(format!("h{k}.json"));
                        std::fs::write(&target, &inp.parts[*k]).unwrap();
                        std::fs::hard_link(&target, &path).unwrap();
                    }
                    Part::Edited(k, key, v) => {
                        let text = String::from_utf8(inp.parts[*k].clone()).unwrap();
                        let needle = format!("\"{key}\":");
                        let edited = match text.find(&needle) {
                            Some(i) => {
                                let start = i + needle.len();
                                let end = start
                                    + text[start..].find([',', '}']).unwrap_or(text.len() - start);
                                format!("{}{v}{}", &text[..start], &text[end..])
                            }
                            None => text,
                        };
                        std::fs::write(&path, edited).unwrap();
                    }
                    Part::Truncated(k, f) => {
                        let b = &inp.parts[*k];
                        std::fs::write(&path, &b[..b.len() * *f as usize / 100]).unwrap();
                    }
                    Part::Odd(o) => make_odd(w, &path, *o),
                }
                given.push(name);
            }
            args.extend(given.iter().cloned());
            let mut owned = Vec::new();
            let target = match out {
                Out::Fresh => {
                    owned.push(w.join("merged.json"));
                    "merged.json".to_string()
                }
                Out::Input(n, spelling) => {
                    let name = &given[n % given.len()];
                    match spelling {
                        0 => name.clone(),
                        1 => format!("./{name}"),
                        2 => format!("../w/{name}"),
                        3 => w.join(name).to_string_lossy().into_owned(),
                        4 => {
                            symlink(w.join(name), w.join("out-link.json")).unwrap();
                            "out-link.json".into()
                        }
                        _ => {
                            // A hard link needs a file to link to.
                            if std::fs::symlink_metadata(w.join(name)).is_ok_and(|m| m.is_file()) {
                                std::fs::hard_link(w.join(name), w.join("out-hard.json")).unwrap();
                                "out-hard.json".into()
                            } else {
                                name.clone()
                            }
                        }
                    }
                }
                Out::Odd(o) => {
                    make_odd(w, &w.join("out.json"), *o);
                    if matches!(o, Odd::Missing) {
                        owned.push(w.join("out.json"));
                    }
                    "out.json".into()
                }
            };
            args.extend(["--out".to_string(), target]);
            (args, owned)
        }
        Case::GoldenUpdate { places } => {
            let g = w.join("g");
            std::fs::create_dir(&g).unwrap();
            let mut owned = Vec::new();
            for ((name, bytes), place) in inp.golden.iter().zip(places) {
                let path = g.join(name);
                match place {
                    GoldenPlace::Ours => {
                        std::fs::write(&path, bytes).unwrap();
                        owned.push(path);
                    }
                    GoldenPlace::Empty | GoldenPlace::Odd(Odd::Missing) => owned.push(path),
                    GoldenPlace::Odd(o) => make_odd(w, &path, *o),
                }
            }
            (
                vec![
                    "golden".into(),
                    "--update".into(),
                    "--dir".into(),
                    "g".into(),
                ],
                owned,
            )
        }
        Case::Diff { a, b } => {
            let g = w.join("g");
            std::fs::create_dir(&g).unwrap();
            for (name, bytes) in &inp.golden {
                std::fs::write(g.join(name), bytes).unwrap();
            }
            let place = |which: &str, d: DiffInput| -> String {
                match d {
                    DiffInput::Golden(n) => format!("g/{}", inp.golden[n % inp.golden.len()].0),
                    DiffInput::GoldenDir => "g".into(),
                    DiffInput::Large(mb) => {
                        let (_, largest) = inp.golden.iter().max_by_key(|(_, b)| b.len()).unwrap();
                        let one = String::from_utf8_lossy(largest).into_owned();
                        let copies = (mb as usize * 1_000_000 / one.len()).max(1);
                        let text = format!("[{}]", vec![one; copies].join(","));
                        let name = format!("large-{which}.json");
                        std::fs::write(w.join(&name), text).unwrap();
                        name
                    }
                    DiffInput::Odd(o) => {
                        let name = format!("odd-{which}.json");
                        make_odd(w, &w.join(&name), o);
                        name
                    }
                }
            };
            let (a, b) = (place("a", *a), place("b", *b));
            (vec!["diff".into(), a, b], Vec::new())
        }
    }
}

fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(40)
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: cases(),
        failure_persistence: None,
        rng_seed: RngSeed::Fixed(20261222),
        ..ProptestConfig::default()
    })]

    #[test]
    fn no_file_surface_touches_a_file_it_does_not_own(case in case()) {
        let root = tempfile::tempdir().unwrap();
        std::fs::write(root.path().join("beside.txt"), FOREIGN).unwrap();
        let w = root.path().join("w");
        std::fs::create_dir(&w).unwrap();
        let (args, owned) = set_up(&w, &case);
        let before = snapshot(root.path());
        let argv: Vec<&str> = args.iter().map(String::as_str).collect();
        let r = run_bounded_in(Some(&w), &argv, MEMORY, TIME, false);
        prop_assert!(!r.timed_out, "{case:?}: {args:?} still running after {TIME:?}");
        prop_assert!(
            matches!(r.code, Some(0..=3)),
            "{case:?}: {args:?}: exit {:?} (a signal or an abort): {}", r.code, r.stderr
        );
        prop_assert!(!r.stderr.contains("panicked"), "{args:?}: {}", r.stderr);
        if r.code == Some(2) {
            prop_assert_eq!(r.stderr.trim_end().lines().count(), 1, "{:?}: {}", args, r.stderr);
        }
        let after = snapshot(root.path());
        for (path, was) in &before {
            if owned.contains(path) {
                continue;
            }
            prop_assert_eq!(
                after.get(path), Some(was),
                "{:?}: {:?} changed {:?} (exit {:?}: {})", case, args, path, r.code, r.stderr
            );
        }
        // Nothing new but what the command owns (no temporary left behind).
        for path in after.keys() {
            prop_assert!(
                before.contains_key(path) || owned.contains(path),
                "{case:?}: {args:?} left {path:?} (exit {:?})", r.code
            );
        }
    }
}
