//! `static` and `max_load` (menu options 3 and 4): the case computed and its JSON document
//! built by the harness (`sagittal_validation::cases::static_case`, `StaticCase::to_json`) —
//! the code `sagittal static --json` and `max-load --json` print — so `.to_dict()` is that
//! document, key for key and bit for bit, with no copy of its layout here.

use pyo3::prelude::*;
use sagittal_validation::cases::{static_case, StaticCommand, StaticRequest};

use crate::errors::with_posture_hint;
use crate::inputs::{load as check_load, posture_of};
use crate::pyjson::to_py;
use crate::Call;

/// The document of one static case.
pub fn run<'py>(
    py: Python<'py>,
    call: &Call,
    posture: &[f64],
    load: f64,
    command: StaticCommand,
) -> PyResult<Bound<'py, PyAny>> {
    // In the CLI's order: the posture's angles, the load, then the posture's ranges of motion.
    let posture = posture_of("posture", posture)?;
    let load = check_load(load)?;
    let request = StaticRequest {
        command,
        body: &call.body.body,
        options: &call.choices.options,
        posture,
        load,
        pelvis_fraction: call.body.pelvis_fraction,
        load_choices: call.choices.load_choices,
        task: call.task,
    };
    let case = static_case(&request).map_err(with_posture_hint)?;
    let document = serde_json::to_value(case.to_json()).map_err(crate::errors::other)?;
    to_py(py, &document)
}
