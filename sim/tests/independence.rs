//! The cross-check's invariant, enforced: the simulation may read the model's input types but
//! never calls the model's mechanics, or the comparison would prove nothing. This test reads
//! the crate's sources and fails on any use of the model's kinematics, joint-load recursion,
//! evaluation or dynamic mode.

use std::path::Path;

const FORBIDDEN: [&str; 8] = [
    "Kinematics",
    "joint_loads",
    "L5S1Shares",
    "evaluate",
    "motion_analysis",
    "evaluation::resolve_posture",
    "sagittal_model::joint_loads",
    "sagittal_model::kinematics",
];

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

/// The forbidden names used in `text` (comments aside), as `path:line: name`.
fn violations(path: &str, text: &str) -> Vec<String> {
    let mut uses = vec![];
    for (n, line) in text.lines().enumerate() {
        let code = line.split("//").next().unwrap_or("");
        for name in FORBIDDEN {
            if code.contains(name) {
                uses.push(format!("{path}:{}: {name}", n + 1));
            }
        }
    }
    uses
}

#[test]
fn sim_never_calls_the_models_mechanics() {
    let mut files = vec![];
    sources(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut files,
    );
    assert!(!files.is_empty());
    let uses: Vec<String> = files.iter().flat_map(|(p, t)| violations(p, t)).collect();
    assert!(
        uses.is_empty(),
        "sim uses the model's mechanics:\n{}",
        uses.join("\n")
    );
}

/// The check bites: a probe that borrowed the model's loads would be reported.
#[test]
fn the_check_catches_a_borrowed_equation() {
    let cheat = "let e = sagittal_model::evaluate(&body, &m, load, &o, v);\n// evaluate in a comment is fine\n";
    assert_eq!(
        violations("cheat.rs", cheat),
        vec!["cheat.rs:1: evaluate".to_string()]
    );
    let cheat = "use sagittal_model::kinematics::Kinematics;";
    assert_eq!(violations("cheat.rs", cheat).len(), 2);
}
