//! How an OpenSim motion was read, as the dynamic report shows it (`render::dynamic_case`):
//! the application's part of a case; the rest of a case's views are computed by the harness
//! (`sagittal_validation::cases`).

use sagittal_model::opensim::FOOT_TILT_NOTE_DEG;
use sagittal_model::{Options, TrunkSplit};

use crate::args::motion::MotionInput;
use crate::render::dynamic_case::OpenSimSource;

/// How an OpenSim motion was read, for the report of its analysis at `times` (the printed
/// instants): `None` for any other motion.
pub(crate) fn opensim_source(
    motion: &MotionInput,
    options: &Options,
    path: Option<&std::path::Path>,
    times: &[f64],
) -> Option<OpenSimSource> {
    let (model, o) = motion.opensim.as_ref()?;
    Some(OpenSimSource {
        file: path.map(|p| p.display().to_string()).unwrap_or_default(),
        model: model.name(),
        header: o.form.name(),
        in_degrees: o.in_degrees,
        lumbar_columns: o.lumbar_columns.clone(),
        trunk_measured: options.trunk_split == TrunkSplit::Measured,
        ignored_columns: o.ignored.clone(),
        fixed: o.fixed.iter().map(|(c, v)| (c.name(), *v)).collect(),
        foot_tilt: times.iter().map(|&t| o.foot_tilt_at(t)).collect(),
        foot_tilt_limit: FOOT_TILT_NOTE_DEG,
        rows: o.samples.len(),
        rows_tilted: o.rows_tilted_beyond(FOOT_TILT_NOTE_DEG),
        largest_tilt: o.largest_tilt(),
    })
}
