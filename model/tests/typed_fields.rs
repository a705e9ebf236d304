//! The model names what it refuses by a typed [`sagittal_model::Field`], never by a string a
//! caller would have to read back: no check in `model/src` passes a string as the field (a
//! string is a `Field::Caller`, the name a program gives an input the model does not check).

use std::fs;
use std::path::Path;

/// Every `.rs` file under `dir`, recursively.
fn sources(dir: &Path, out: &mut Vec<(String, String)>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|x| x == "rs") {
            out.push((
                path.display().to_string(),
                fs::read_to_string(&path).unwrap(),
            ));
        }
    }
}

#[test]
fn no_model_check_names_its_field_by_a_string() {
    let mut files = Vec::new();
    sources(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut files,
    );
    assert!(files.len() > 20, "the model's sources were not found");
    let mut offenders = Vec::new();
    for (path, text) in &files {
        // A constructor's first argument is the field: it starts with `Field::` (or is a
        // variable holding one), never a string literal or a `format!`.
        let flat: String = text.split_whitespace().collect::<Vec<_>>().join(" ");
        for call in [
            "ModelError::new(",
            "ModelError::out_of_bounds(",
            "require_positive(",
            "require_finite(",
            "require_within(",
        ] {
            for (at, _) in flat.match_indices(call) {
                let arg = flat[at + call.len()..].trim_start();
                if arg.starts_with('"') || arg.starts_with("format!") || arg.starts_with('&') {
                    offenders.push(format!("{path}: {}", &flat[at..(at + 80).min(flat.len())]));
                }
            }
        }
    }
    assert!(offenders.is_empty(), "{offenders:#?}");
}
