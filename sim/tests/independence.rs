//! The cross-check's invariant, enforced as an allowlist: the simulation may take from the
//! model its input types and plain data containers, and nothing else — none of its mechanics
//! (kinematics, joint-load recursion, compression rule, evaluation, the model along a motion),
//! or the comparison would prove nothing. This test reads the crate's sources, finds every
//! path that starts at `sagittal_model` (in `use` trees and inline paths alike) and fails on
//! any item not on the list.

use std::path::Path;

/// What `sim` may name at the model crate's root: the inputs (a body, a link motion), plain
/// containers (joint loads, a 2-vector), the chain's names, the shared error type.
const ALLOWED_ITEMS: [&str; 7] = [
    "Body",
    "LinkMotion",
    "JointLoads",
    "Vec2",
    "Link",
    "Joint",
    "ModelError",
];

/// Whole modules `sim` may use: the links' names and chain order, and physical constants.
const ALLOWED_MODULES: [&str; 2] = ["links", "units"];

fn sources(dir: &Path, out: &mut Vec<(String, String)>) {
    for entry in std::fs::read_dir(dir).expect("readable sources") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|x| x == "rs") {
            let text = std::fs::read_to_string(&path).expect("source");
            out.push((path.display().to_string(), text));
        }
    }
}

/// The code of `text` with `//` comments (doc comments included) removed, lines kept.
fn code_only(text: &str) -> String {
    text.lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The first path segment of every item named after `sagittal_model::` in `code`: for
/// `sagittal_model::{links::{Joint, Link}, Body}` that is `links` and `Body`; for
/// `sagittal_model::units::GRAVITY`, `units`. An alias (`use sagittal_model as m`) or a glob
/// (`sagittal_model::*`) is reported as itself, since it would hide what is used.
fn first_segments(code: &str) -> Vec<(usize, String)> {
    let mut out = vec![];
    let bytes = code.as_bytes();
    let mut from = 0;
    while let Some(at) = code[from..].find("sagittal_model") {
        let start = from + at;
        let line = code[..start].matches('\n').count() + 1;
        let mut i = start + "sagittal_model".len();
        from = i;
        let rest = code[i..].trim_start();
        if rest.starts_with("as ") {
            out.push((line, "alias".into()));
            continue;
        }
        if !code[i..].starts_with("::") {
            continue;
        }
        i += 2;
        if bytes.get(i) == Some(&b'{') {
            // A use tree: the first segment of each top-level item of the group.
            let mut depth = 0;
            let mut item = String::new();
            for &b in &bytes[i..] {
                match b {
                    b'{' => {
                        depth += 1;
                        if depth == 1 {
                            continue;
                        }
                    }
                    b'}' => {
                        depth -= 1;
                        if depth == 0 {
                            break;
                        }
                    }
                    b',' if depth == 1 => {
                        push_segment(&mut out, line, &item);
                        item.clear();
                        continue;
                    }
                    _ => {}
                }
                item.push(b as char);
            }
            push_segment(&mut out, line, &item);
        } else {
            let item: String = code[i..]
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == '*')
                .collect();
            push_segment(&mut out, line, &item);
        }
    }
    out
}

fn push_segment(out: &mut Vec<(usize, String)>, line: usize, item: &str) {
    let first: String = item
        .trim()
        .chars()
        .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == '*')
        .collect();
    if !first.is_empty() {
        out.push((line, first));
    }
}

/// The names `text` takes from the model that are not on the allowlist, as `path:line: name`.
fn violations(path: &str, text: &str) -> Vec<String> {
    first_segments(&code_only(text))
        .into_iter()
        .filter(|(_, name)| {
            !(ALLOWED_ITEMS.contains(&name.as_str()) || ALLOWED_MODULES.contains(&name.as_str()))
        })
        .map(|(line, name)| format!("{path}:{line}: {name}"))
        .collect()
}

#[test]
fn sim_takes_only_inputs_and_containers_from_the_model() {
    let mut files = vec![];
    sources(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut files,
    );
    assert!(!files.is_empty());
    let taken: usize = files
        .iter()
        .map(|(_, t)| first_segments(&code_only(t)).len())
        .sum();
    // The scan finds the crate's real uses (Body, Vec2, …): it is not vacuously empty.
    assert!(taken > 5, "only {taken} uses of the model found");
    let uses: Vec<String> = files.iter().flat_map(|(p, t)| violations(p, t)).collect();
    assert!(
        uses.is_empty(),
        "sim takes from the model what is not an input type or a plain container:\n{}",
        uses.join("\n")
    );
}

/// The check bites: a probe that borrowed the model's equations, in any spelling, is
/// reported; the allowed inputs are not.
#[test]
fn the_check_catches_a_borrowed_equation() {
    let cheat = "let e = sagittal_model::evaluate(&body, &m, load, &o, v);\n// sagittal_model::evaluate in a comment is fine\n";
    assert_eq!(
        violations("cheat.rs", cheat),
        vec!["cheat.rs:1: evaluate".to_string()]
    );
    for cheat in [
        "use sagittal_model::kinematics::Kinematics;",
        "use sagittal_model::compression::{l5s1, L5S1};",
        "use sagittal_model::{Body, compression::l5s1};",
        "use sagittal_model::{links::{Joint, Link}, joint_loads::joint_loads_into};",
        "let c = sagittal_model::compression::l5s1(f, m, u, 1.0);",
        "let l = sagittal_model::evaluation::check_load(load)?;",
        "use sagittal_model::motion_analysis::analyse_states;",
        "use sagittal_model::Kinematics;",
        "use sagittal_model::*;",
        "use sagittal_model as m;",
    ] {
        assert_eq!(violations("cheat.rs", cheat).len(), 1, "{cheat}");
    }
    let fine = "use sagittal_model::links::{Joint, Link, JOINT_COUNT};\nuse sagittal_model::{Body, JointLoads, LinkMotion};\nlet g = sagittal_model::units::GRAVITY;";
    assert!(violations("fine.rs", fine).is_empty());
}
