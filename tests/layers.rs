//! The workspace's layering, enforced (ARCHITECTURE.md's invariants). The test reads every
//! source file of the four crates as Rust (`syn`) and resolves every path it names — `use`
//! trees (nested groups, `self`, renames, globs), `crate::`, `self::`, `super::`, names brought
//! in by a `use`, paths written out inline, and the paths inside macro calls — to the module
//! or item it reaches, following re-exports, then checks:
//! - the crates: `model` uses no other crate of ours; `sim` only the model's inputs and plain
//!   containers ([`SIM_MAY_TAKE`]); `validation` the model and `sim`; `cli` all three; the
//!   manifests agree (no clap, terminal or file crate in `validation`, no rapier in `model`);
//! - `cli`'s layers: support files, `args/`, `render/`, `commands/` ([`LAYERS`]), and no command
//!   borrowing another command's options module (`args/critical.rs` is `critical`'s);
//! - rendering renders: `render/` may name the model's and the engine's modules, types and
//!   constants but call none of their functions, associated or free, beyond the accessors
//!   [`ACCESSORS`]; it calls no method the model or `sim` defines but those;
//! - no file, process or terminal IO in `render/` or in `validation` ([`NO_IO`]);
//! - no command-line parsing in `validation` ([`parses_text`]);
//! - no two modules of a crate importing each other round a circle.
//!
//! Each rule is shown to bite on small source fixtures laid over the real sources
//! (`each_leak_is_caught`). Items under `#[cfg(test)]` are not read; a binary's `main.rs`
//! (two lines over the library) is not a module of its crate. What this cannot see: a
//! method reached through a trait (`Default::default`, `From`, `Display`) — such impls in the
//! model build or print data; and a method named like none of the model's.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

#[path = "support/rust_paths.rs"]
mod rust_paths;

use rust_paths::{named, read, strongly_connected, Abs, At, Facts, Named, Resolver, Workspace};

/// The workspace's library crates: folder and name.
const CRATES: [(&str, &str); 5] = [
    ("model", "sagittal_model"),
    ("sim", "sagittal_sim"),
    ("validation", "sagittal_validation"),
    ("cli", "sagittal_cli"),
    // The Python package's native module: it binds the library crates, never the CLI.
    ("python", "_sagittal"),
];

/// Which of our crates each crate's code may name.
const MAY_USE: [(&str, &[&str]); 5] = [
    ("sagittal_model", &[]),
    ("sagittal_sim", &["sagittal_model"]),
    ("sagittal_validation", &["sagittal_model", "sagittal_sim"]),
    (
        "sagittal_cli",
        &["sagittal_model", "sagittal_sim", "sagittal_validation"],
    ),
    (
        "_sagittal",
        &["sagittal_model", "sagittal_sim", "sagittal_validation"],
    ),
];

/// Packages a crate's manifest may not depend on: the model is pure (no engine, none of our
/// other crates); the harness has no command line, terminal or files; the Python package
/// does not bind the CLI.
const MAY_NOT_DEPEND_ON: [(&str, &[&str]); 4] = [
    (
        "sagittal-model",
        &[
            "sagittal-sim",
            "sagittal-validation",
            "sagittal-cli",
            "rapier2d-f64",
        ],
    ),
    ("sagittal-sim", &["sagittal-validation", "sagittal-cli"]),
    (
        "sagittal-validation",
        &[
            "sagittal-cli",
            "clap",
            "indicatif",
            "ctrlc",
            "tempfile",
            "libc",
        ],
    ),
    // The Python package binds the libraries; the CLI's text and parsing are not its.
    ("sagittal-python", &["sagittal-cli", "clap"]),
];

/// What `sim` may name at the model crate's root, as the first segment after
/// `sagittal_model::`: the inputs (a body, a link motion), plain containers (joint loads, a
/// 2-vector), the chain's names (`links`, `Link`, `Joint`), physical constants (`units`) and
/// the shared error type — nothing of `kinematics`, `joint_loads`, `compression`, `evaluation`
/// or `motion_analysis`: a simulation that reused the model's equations would prove nothing.
const SIM_MAY_TAKE: [&str; 9] = [
    "Body",
    "LinkMotion",
    "JointLoads",
    "Vec2",
    "Link",
    "Joint",
    "ModelError",
    "links",
    "units",
];

/// What each layer of `cli/src` may use, besides itself and the support files.
const LAYERS: [(&str, &[&str]); 3] = [
    ("args", &[]),
    ("render", &[]),
    ("commands", &["args", "render"]),
];

/// The support files at the top of `cli/src`: every layer may use them; they use no layer.
const SUPPORT: [&str; 6] = ["units", "error", "files", "finite", "limits", "progress"];

/// The crates whose functions compute: rendering may name their types but call only these
/// methods of theirs, each of which returns what a value holds or its name: a name, label or
/// description (`name`, `label`, `describe`, the failed checks' names `failures`), a stored
/// number or flag (`index`, `value`, `to_array`, the posture checks' `each`), a point the
/// kinematics store once (`joint`, `distal`). `Vec2` is nalgebra's vector, whose constructors are not the model's.
const COMPUTING: [&str; 2] = ["sagittal_model", "sagittal_sim"];
const ACCESSORS: [&str; 10] = [
    "name", "label", "describe", "failures", "index", "value", "to_array", "each", "joint",
    "distal",
];
const PLAIN_TYPES: [&str; 1] = ["Vec2"];
/// Methods of ours named like the standard library's containers' and iterators' (`sim`'s
/// `ProbeReport::map`, `Chain::len`, `Chain::is_empty`; the model's
/// `SafeLoadInterval::is_empty`): a call of one cannot be told from `Option::map` or
/// `Vec::len` by reading, and neither computes. A new one of ours that collides with a call
/// in `render/` fails the test until it is listed here.
const GENERIC_NAMES: [&str; 3] = ["len", "map", "is_empty"];

/// What rendering may take from the harness: how numbers are written, the SVG set-up, the
/// unit system, and the views a case report renders from (computed by the harness's `cases`,
/// which rendering may not call).
const RENDER_MAY_TAKE_FROM_VALIDATION: [&str; 4] = ["number", "svg", "units", "views"];

/// Paths that do IO other than into a writer the caller passes: files, processes, the
/// environment, the terminal, the crates for temporary files, signals and progress bars.
const NO_IO: [&[&str]; 12] = [
    &["std", "fs"],
    &["std", "path"],
    &["std", "os"],
    &["std", "net"],
    &["std", "process"],
    &["std", "env"],
    &["std", "io", "stdin"],
    &["std", "io", "stdout"],
    &["std", "io", "stderr"],
    &["tempfile"],
    &["libc"],
    &["indicatif"],
];
/// The macros that print to the terminal.
const PRINTING: [&str; 5] = ["print", "println", "eprint", "eprintln", "dbg"];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn real() -> Workspace {
    Workspace::read(&root(), &CRATES)
}

fn resolver<'f, 'a>(facts: &'f Facts<'a>) -> Resolver<'f, 'a> {
    static EXTERNS: std::sync::OnceLock<Vec<String>> = std::sync::OnceLock::new();
    let crates: Vec<&'static str> = CRATES.iter().map(|c| c.1).collect();
    Resolver::new(facts, &crates, EXTERNS.get_or_init(dependency_names))
}

/// The library names of every package the workspace depends on (`cargo metadata`).
fn dependency_names() -> Vec<String> {
    metadata()["packages"]
        .as_array()
        .expect("packages")
        .iter()
        .flat_map(|p| p["dependencies"].as_array().cloned().unwrap_or_default())
        .map(|d| {
            d["rename"]
                .as_str()
                .unwrap_or(d["name"].as_str().unwrap())
                .replace('-', "_")
        })
        .collect()
}

fn metadata() -> serde_json::Value {
    let out = std::process::Command::new(env!("CARGO"))
        .args([
            "metadata",
            "--format-version",
            "1",
            "--no-deps",
            "--offline",
        ])
        .current_dir(root())
        .output()
        .expect("cargo metadata runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("cargo metadata's JSON")
}

// ---------------------------------------------------------------------------------------------
// The rules.

fn show(m: &[String]) -> String {
    if m.is_empty() {
        "crate".into()
    } else {
        m.join("::")
    }
}

fn message(at: At, text: String) -> String {
    format!("{}:{}: {text}", at.file.path, at.line)
}

fn starts_with(path: &Abs, prefix: &[&str]) -> bool {
    let mut all = vec![path.0.as_str()];
    all.extend(path.1.iter().map(String::as_str));
    all.len() >= prefix.len() && all[..prefix.len()] == *prefix
}

fn is_lower(s: &str) -> bool {
    s.chars()
        .next()
        .is_some_and(|c| c.is_lowercase() || c == '_')
}

fn is_upper(s: &str) -> bool {
    s.chars().next().is_some_and(char::is_uppercase)
}

/// Whether a string is an option's name alone (`--seed`, `--shard=`): how a parser names what
/// it looks for or complains about. A command line written out holds an option with its value.
fn is_option_name(s: &str) -> bool {
    s.strip_prefix("--").is_some_and(|rest| {
        let rest = rest.strip_suffix('=').unwrap_or(rest);
        rest.starts_with(|c: char| c.is_ascii_lowercase())
            && rest
                .chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')
    })
}

/// Whether a name converts text to a value or cleans typed text for it — a parser's work.
fn parses_text(name: &str) -> bool {
    [
        "parse",
        "from_str",
        "from_str_radix",
        "FromStr",
        "from_name",
        "trim",
        "trim_start",
        "trim_end",
    ]
    .contains(&name)
}

fn in_render(krate: &str, module: &[String]) -> bool {
    krate == "sagittal_cli" && module.first().is_some_and(|m| m == "render")
}

/// Every rule broken, as `file:line: what`.
fn violations(ws: &Workspace) -> Vec<String> {
    let facts = read(ws);
    let r = resolver(&facts);
    let names = named(&facts, &r);
    let mut out = Vec::new();
    crate_rules(&names, &mut out);
    cli_layers(&names, &r, &mut out);
    render_rules(&names, &facts, &r, &mut out);
    io_and_parsing(&names, &facts, &mut out);
    for c in circles(&names, &r) {
        out.push(format!("{}: import circle among {}", c.0, c.1.join(", ")));
    }
    out.sort();
    out.dedup();
    out
}

fn crate_rules(names: &[Named], out: &mut Vec<String>) {
    for n in names {
        let (Some((target, rest)), from) = (&n.resolved, n.at.file.krate) else {
            continue;
        };
        let Some((_, allowed)) = CRATES
            .iter()
            .any(|c| c.1 == target && *target != from)
            .then(|| MAY_USE.iter().find(|(c, _)| *c == from).unwrap())
        else {
            continue;
        };
        if !allowed.contains(&target.as_str()) {
            out.push(message(
                n.at,
                format!("{from} may not use {target}: {}", rest.join("::")),
            ));
        } else if from == "sagittal_sim" && target == "sagittal_model" {
            match rest.first() {
                _ if n.glob => out.push(message(
                    n.at,
                    "sim takes the model by a glob, which hides what it takes".into(),
                )),
                Some(first) if !SIM_MAY_TAKE.contains(&first.as_str()) => out.push(message(
                    n.at,
                    format!(
                        "sim takes from the model what is not an input type or a plain \
                         container: {first}"
                    ),
                )),
                _ => {}
            }
        }
    }
}

/// (layer, module) of a module of `cli/src`: the folder, or `support` for a file at the top.
fn layer(module: &[String]) -> Option<&str> {
    let top = module.first()?;
    if module.len() == 1 && SUPPORT.contains(&top.as_str()) {
        return Some("support");
    }
    Some(top)
}

fn cli_layers(names: &[Named], r: &Resolver, out: &mut Vec<String>) {
    let commands: BTreeSet<String> = r
        .facts
        .modules
        .get("sagittal_cli")
        .into_iter()
        .flatten()
        .filter(|m| m.len() == 2 && m[0] == "commands")
        .map(|m| m[1].clone())
        .collect();
    for n in names {
        if n.at.file.krate != "sagittal_cli" {
            continue;
        }
        let Some(from) = layer(&n.module) else {
            continue;
        };
        if from != "support" && !LAYERS.iter().any(|(l, _)| *l == from) {
            out.push(message(
                n.at,
                format!(
                    "{} is in no known layer (add it to LAYERS and ARCHITECTURE.md)",
                    show(&n.module)
                ),
            ));
            continue;
        }
        let Some((krate, rest)) = &n.canonical else {
            continue;
        };
        if krate != "sagittal_cli" {
            continue;
        }
        let used = r.module_in(krate, rest);
        let Some(to) = layer(&used) else { continue };
        if from == to || to == "support" {
            continue;
        }
        let allowed = LAYERS
            .iter()
            .find(|(l, _)| *l == from)
            .is_some_and(|(_, a)| a.contains(&to));
        if from == "support" {
            out.push(message(
                n.at,
                format!(
                    "{} is a support module, which uses no layer: {}",
                    show(&n.module),
                    show(&used)
                ),
            ));
        } else if !allowed {
            out.push(message(
                n.at,
                format!(
                    "{} uses a layer it may not: {}",
                    show(&n.module),
                    show(&used)
                ),
            ));
        } else if from == "commands" && to == "args" {
            // A command's own options module is its own: `args::critical` is `critical`'s.
            let (mine, theirs) = (n.module.get(1), used.get(1));
            if let (Some(mine), Some(theirs)) = (mine, theirs) {
                if commands.contains(theirs) && mine != theirs {
                    out.push(message(
                        n.at,
                        format!(
                            "{} borrows args::{theirs}, another command's options (move what \
                             both use to a shared args module): {}",
                            show(&n.module),
                            rest.join("::")
                        ),
                    ));
                }
            }
        }
    }
}

fn render_rules(names: &[Named], facts: &Facts, r: &Resolver, out: &mut Vec<String>) {
    for n in names {
        if !in_render(n.at.file.krate, &n.module) {
            continue;
        }
        let (Some((krate, rest)), Some((ck, crest))) = (&n.resolved, &n.canonical) else {
            continue;
        };
        if krate == "sagittal_validation"
            && !rest
                .first()
                .is_some_and(|m| RENDER_MAY_TAKE_FROM_VALIDATION.contains(&m.as_str()))
        {
            out.push(message(
                n.at,
                format!(
                    "rendering takes from the harness what is not its formatting: {}",
                    rest.join("::")
                ),
            ));
        }
        if !COMPUTING.contains(&krate.as_str()) || rest.is_empty() {
            continue;
        }
        if n.glob {
            out.push(message(
                n.at,
                format!("rendering takes {krate} by a glob, which hides what it calls"),
            ));
            continue;
        }
        if r.is_module(ck, crest) {
            continue;
        }
        let last = rest.last().unwrap();
        if !is_lower(last) {
            continue;
        }
        let owner = rest.len().checked_sub(2).map(|k| rest[k].as_str());
        let accessor = owner.is_some_and(|o| {
            is_upper(o) && (ACCESSORS.contains(&last.as_str()) || PLAIN_TYPES.contains(&o))
        });
        if !accessor {
            out.push(message(
                n.at,
                format!(
                    "rendering calls {krate}'s {} (the command computes, rendering formats)",
                    rest.join("::")
                ),
            ));
        }
    }
    let computing: BTreeSet<&String> = COMPUTING
        .iter()
        .filter_map(|c| facts.methods_defined.get(c))
        .flatten()
        .collect();
    for (at, module, method) in &facts.methods {
        if in_render(at.file.krate, module)
            && computing.contains(method)
            && !ACCESSORS.contains(&method.as_str())
            && !GENERIC_NAMES.contains(&method.as_str())
        {
            out.push(message(
                *at,
                format!(
                    "rendering calls .{method}(), a method of the model's or the engine's \
                     (the command computes, rendering formats)"
                ),
            ));
        }
    }
}

fn io_and_parsing(names: &[Named], facts: &Facts, out: &mut Vec<String>) {
    let no_io =
        |krate: &str, module: &[String]| in_render(krate, module) || krate == "sagittal_validation";
    let where_ = |krate: &str| {
        if krate == "sagittal_validation" {
            "the harness"
        } else {
            "rendering"
        }
    };
    for n in names {
        let krate = n.at.file.krate;
        if !no_io(krate, &n.module) {
            continue;
        }
        if let Some(c) = &n.canonical {
            if let Some(p) = NO_IO.iter().find(|p| starts_with(c, p)) {
                out.push(message(
                    n.at,
                    format!(
                        "{} does IO: {} ({})",
                        where_(krate),
                        n.written.join("::"),
                        p.join("::")
                    ),
                ));
            }
        }
        if krate == "sagittal_validation" {
            if n.canonical.as_ref().is_some_and(|c| c.0 == "clap") {
                out.push(message(
                    n.at,
                    format!(
                        "the harness parses a command line: {}",
                        n.written.join("::")
                    ),
                ));
            }
            if n.written.last().is_some_and(|s| parses_text(s)) {
                out.push(message(
                    n.at,
                    format!(
                        "the harness parses text (it takes typed settings): {}",
                        n.written.join("::")
                    ),
                ));
            }
        }
    }
    for (at, module, name) in &facts.macros {
        if no_io(at.file.krate, module) && PRINTING.contains(&name.as_str()) {
            out.push(message(
                *at,
                format!("{} prints to the terminal: {name}!", where_(at.file.krate)),
            ));
        }
    }
    for (at, _, method) in &facts.methods {
        if at.file.krate == "sagittal_validation" && parses_text(method) {
            out.push(message(
                *at,
                format!("the harness parses text (it takes typed settings): .{method}()"),
            ));
        }
    }
    for (at, _, text) in &facts.literals {
        if at.file.krate == "sagittal_validation" && is_option_name(text) {
            out.push(message(
                *at,
                format!("the harness names a command-line option by itself (a parser's work): \"{text}\""),
            ));
        }
    }
}

/// The module graph of each crate (a module → the modules it names, a module and its own
/// ancestors or descendants apart: declaring or re-exporting is not importing), as its
/// strongly connected parts of two or more modules, each a crate and its sorted modules.
fn circles(names: &[Named], r: &Resolver) -> Vec<(String, Vec<String>)> {
    let mut graphs: BTreeMap<&str, BTreeMap<Vec<String>, BTreeSet<Vec<String>>>> = BTreeMap::new();
    for n in names {
        let krate = n.at.file.krate;
        let Some((target, rest)) = &n.canonical else {
            continue;
        };
        if target != krate {
            continue;
        }
        let used = r.module_in(krate, rest);
        if !(used.starts_with(&n.module) || n.module.starts_with(&used)) {
            graphs
                .entry(krate)
                .or_default()
                .entry(n.module.clone())
                .or_default()
                .insert(used);
        }
    }
    let mut out = Vec::new();
    for (krate, graph) in graphs {
        for part in strongly_connected(&graph) {
            let mut modules: Vec<String> = part.iter().map(|m| show(m)).collect();
            modules.sort();
            out.push((krate.to_string(), modules));
        }
    }
    out
}

// ---------------------------------------------------------------------------------------------
// The tests.

#[test]
fn the_workspace_keeps_its_layers() {
    let ws = real();
    let facts = read(&ws);
    // The reading is not vacuous: it sees the crates' modules and the real uses between them.
    for (krate, module) in [
        ("sagittal_cli", "render::critical"),
        ("sagittal_cli", "commands::case"),
        ("sagittal_model", "critical::sweep"),
        ("sagittal_validation", "report"),
        ("sagittal_sim", "replay"),
    ] {
        let m: Vec<String> = module.split("::").map(String::from).collect();
        assert!(facts.modules[krate].contains(&m), "{krate} {module}");
    }
    let r = resolver(&facts);
    let names = named(&facts, &r);
    let into = |from: &str, to: &str| {
        names
            .iter()
            .filter(|n| n.at.file.krate == from && n.resolved.as_ref().is_some_and(|a| a.0 == to))
            .count()
    };
    assert!(into("sagittal_sim", "sagittal_model") > 5);
    let rendering_names_the_model = names
        .iter()
        .filter(|n| {
            n.module.first().is_some_and(|m| m == "render")
                && n.resolved.as_ref().is_some_and(|a| a.0 == "sagittal_model")
        })
        .count();
    assert!(
        rendering_names_the_model > 20,
        "{rendering_names_the_model}"
    );
    assert!(into("sagittal_cli", "sagittal_model") > 50);
    assert!(into("sagittal_validation", "sagittal_sim") > 5);
    let bad = violations(&ws);
    assert!(bad.is_empty(), "layering broken:\n{}", bad.join("\n"));
}

#[test]
fn the_manifests_agree() {
    let meta = metadata();
    for package in meta["packages"].as_array().unwrap() {
        let name = package["name"].as_str().unwrap();
        let Some((_, banned)) = MAY_NOT_DEPEND_ON.iter().find(|(p, _)| *p == name) else {
            continue;
        };
        for d in package["dependencies"].as_array().unwrap() {
            let dep = d["name"].as_str().unwrap();
            let normal = d["kind"].is_null();
            assert!(
                !(normal && banned.contains(&dep)),
                "{name} depends on {dep}, which it may not"
            );
        }
    }
}

/// The lines of `text` (laid over the real sources at `path`) that the checks flag, against
/// the lines it marks `// ←`: each leak is caught, on its own line, and nothing else is.
fn assert_flags(path: &str, text: &str) {
    let marked: BTreeSet<usize> = text
        .lines()
        .enumerate()
        .filter(|(_, l)| l.contains("// ←"))
        .map(|(n, _)| n + 1)
        .collect();
    let found: Vec<String> = violations(&real().with(path, text))
        .into_iter()
        .filter(|v| v.starts_with(&format!("{path}:")))
        .collect();
    let flagged: BTreeSet<usize> = found
        .iter()
        .map(|v| {
            v[path.len() + 1..]
                .split(':')
                .next()
                .unwrap()
                .parse()
                .unwrap()
        })
        .collect();
    assert_eq!(
        flagged,
        marked,
        "{path}: flagged lines against marked lines; found:\n{}",
        found.join("\n")
    );
}

#[test]
fn each_leak_is_caught() {
    // Rendering that runs the posture checks, in every spelling of the path.
    assert_flags(
        "cli/src/render/leak.rs",
        r#"
use sagittal_model::critical::checks::{self, posture_checks, PostureChecks}; // ←
use sagittal_model::critical::{checks as c, ClearancePairs};
use sagittal_model::critical::{checks::{posture_checks as judge}}; // ←
pub fn notes(v: &PostureChecks, p: ClearancePairs) -> String {
    let a = posture_checks(b, k, l, t, w, p); // ←
    let b = checks::posture_checks(b, k, l, t, w, p); // ←
    let d = c::posture_checks(b, k, l, t, w, p); // ←
    let e = sagittal_model::critical::checks::posture_checks(b, k, l, t, w, p); // ←
    let f = judge(b, k, l, t, w, p); // ←
    let g = format!("{:?}", sagittal_model::critical::checks::posture_checks(b, k)); // ←
    v.failures().join(", ")
}
"#,
    );
    // Rendering that evaluates the model, or calls its computing methods.
    assert_flags(
        "cli/src/render/leak.rs",
        r#"
use sagittal_model::{evaluate_static, Body, Link, Posture}; // ←
use sagittal_model::evaluation::{self as ev};
pub fn f(body: &Body, p: &Posture, k: &sagittal_model::Kinematics) {
    let e = sagittal_model::evaluation::evaluate_static(body, p, 0.0, &o); // ←
    let e = ev::evaluate_static(body, p, 0.0, &o); // ←
    let e = evaluate_static(body, p, 0.0, &o); // ←
    let s = e.safe_loads(); // ←
    let q = Posture::from_array(a); // ←
    let h = sagittal_model::critical::range::height_above_floor(k.grip.y, 0.1); // ←
    let n = (p.to_array(), k.joint(2), Link::Hand.name(), Link::ALL.map(Link::label));
}
"#,
    );
    // Rendering that writes files or prints.
    assert_flags(
        "cli/src/render/leak.rs",
        r#"
use std::fs::File; // ←
use std::{fs, io::Write}; // ←
use std::io::Write as _;
pub fn f(svg: &str, w: &mut dyn Write) -> std::io::Result<()> {
    std::fs::write("plot.svg", svg)?; // ←
    fs::write("plot.svg", svg)?; // ←
    File::create("x")?; // ←
    let o = std::fs::OpenOptions::new(); // ←
    ::std::fs::remove_file("x")?; // ←
    w.write_all(svg.as_bytes())?;
    println!("{svg}"); // ←
    Ok(())
}
"#,
    );
    // Rendering that reaches into the command line or the harness's computations.
    assert_flags(
        "cli/src/render/leak.rs",
        r#"
use crate::args::inputs::posture; // ←
use sagittal_validation::number::without_negative_zeros;
use sagittal_validation::views::static_case::StaticCase;
use sagittal_validation::cases::static_case; // ←
pub fn f() {
    let r = sagittal_validation::crosscheck::suite::run_suite(c, t, p); // ←
    let c = sagittal_validation::cases::niosh(b, t, o, None, None, 0.0); // ←
    let x = super::super::commands::main(); // ←
}
"#,
    );
    // The harness parsing command-line strings, as its suite once did.
    assert_flags(
        "validation/src/crosscheck/leak.rs",
        r#"
use clap::Parser; // ←
use sagittal_model::{ModelError, Options};
pub struct SuiteOptions { pub cases: Option<String>, pub seed: Option<String> }
pub fn from_options(args: &SuiteOptions) -> Result<usize, ModelError> {
    let cases = match &args.cases {
        None => 200,
        Some(text) => text.trim().parse::<usize>().map_err(|_| { // ←
            ModelError::new("--cases", format!("'{text}'"), "a whole number of cases") // ←
        })?,
    };
    let seed = <u64 as std::str::FromStr>::from_str(args.seed.as_deref().unwrap()); // ←
    let first = std::env::args().nth(1); // ←
    let line = format!("sagittal static --posture {} --load {}", 1, 2);
    Ok(cases)
}
"#,
    );
    // The harness writing its own files.
    assert_flags(
        "validation/src/report/leak.rs",
        r#"
pub fn write(dir: &std::path::Path, md: &str) -> std::io::Result<()> { // ←
    std::fs::write(dir.join("report.md"), md) // ←
}
"#,
    );
    // A command borrowing another command's parser.
    assert_flags(
        "cli/src/commands/validate.rs",
        r#"
use crate::args::critical::increments; // ←
use crate::args::shard::shard;
use crate::args::validate::ValidateArgs;
use crate::args::{self, inputs};
pub fn run(a: &ValidateArgs) {
    let s = crate::args::critical::band("1", u); // ←
    let x = args::critical::increments("5"); // ←
    let k = shard("0/2");
}
"#,
    );
    // A support file that uses a layer.
    assert_flags(
        "cli/src/limits.rs",
        "use crate::render::case::header_lines; // ←\nuse crate::units::Units;\n",
    );
    // The model using another crate of ours; sim borrowing the model's mechanics.
    assert_flags(
        "model/src/leak.rs",
        "use sagittal_sim::ProbeKind; // ←\nuse crate::links::Link;\n",
    );
    assert_flags(
        "sim/src/leak.rs",
        r#"
use sagittal_model::kinematics::Kinematics; // ←
use sagittal_model::compression::{l5s1, L5S1}; // ←
use sagittal_model::{Body, compression::l5s1 as rule}; // ←
use sagittal_model::{links::{Joint, Link}, joint_loads::joint_loads_into}; // ←
use sagittal_model::*; // ←
use sagittal_model as m;
use sagittal_model::links::{Joint as J, Link as L, JOINT_COUNT};
use sagittal_model::{Body as B, JointLoads, LinkMotion};
pub fn f() {
    let e = sagittal_model::evaluate(&body, &m, load, &o, v); // ←
    // sagittal_model::evaluate in a comment is fine
    let c = m::compression::l5s1(f, m, u, 1.0); // ←
    let l = sagittal_model::evaluation::check_load(load); // ←
    let k = sagittal_model::Kinematics::new(); // ←
    let g = sagittal_model::units::GRAVITY;
    let s = format!("{:?}", sagittal_model::motion_analysis::analyse_states(x)); // ←
}
"#,
    );
}

#[test]
fn a_new_circle_is_caught() {
    let ws = real()
        .with(
            "validation/src/leak_a.rs",
            "use crate::leak_b::B;\npub struct A;\n",
        )
        .with(
            "validation/src/leak_b.rs",
            "use super::leak_a::A;\npub struct B;\n",
        );
    let found = violations(&ws);
    assert_eq!(
        found,
        ["sagittal_validation: import circle among leak_a, leak_b"],
        "{found:?}"
    );
    let mut g: BTreeMap<&str, BTreeSet<&str>> = BTreeMap::new();
    g.entry("a").or_default().insert("b");
    g.entry("b").or_default().insert("c");
    assert!(strongly_connected(&g).is_empty());
    g.entry("c").or_default().insert("a");
    assert_eq!(strongly_connected(&g).len(), 1);
}
