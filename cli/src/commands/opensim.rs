//! The OpenSim files of a motion's results (`--sto`, `--mot`) in `dynamic`, `max-load
//! --dynamic` and `simulate`: the printed instants' joint loads and coordinates put into
//! OpenSim's names, sides and signs by `sagittal_model::opensim`, rendered by
//! `render::opensim`, written through `files::OutputFile`.

use anyhow::Result;
use sagittal_model::opensim::{self, Coordinate, OpenSimModel, JOINT_COLUMNS};
use sagittal_model::Options;

use crate::args::OpenSimOutputArgs;
use crate::files::{Files, OutputFile};
use crate::render::opensim::{number as number_text, storage_text, StorageHeader};
use sagittal_validation::views::case::MotionRow;

/// The output files, checked and created before the work.
pub(crate) struct OpenSimOutputs {
    sto: Option<OutputFile>,
    mot: Option<OutputFile>,
}

impl OpenSimOutputs {
    /// Registers `--sto` and `--mot` with the command's other files (after its inputs) and
    /// makes their temporaries.
    pub(crate) fn create(files: &mut Files, args: &OpenSimOutputArgs) -> Result<Self> {
        Ok(OpenSimOutputs {
            sto: files.output_if("--sto", args.sto.as_deref())?,
            mot: files.output_if("--mot", args.mot.as_deref())?,
        })
    }

    /// Writes the files asked for from the printed instants `rows` of `command`'s report,
    /// under `model`'s conventions.
    pub(crate) fn write(
        self,
        rows: &[MotionRow],
        command: &str,
        options: &Options,
        model: OpenSimModel,
    ) -> Result<()> {
        let metadata = |what: &str| -> Vec<(String, String)> {
            vec![
                ("sagittal".into(), format!("{command}, {what}")),
                ("opensim_model".into(), model.name().into()),
                ("trunk_split".into(), options.trunk_split.name().into()),
            ]
        };
        if let Some(sto) = self.sto {
            let text = storage_text(
                &StorageHeader {
                    name: "sagittal joint loads".into(),
                    in_degrees: false,
                    metadata: {
                        let mut m = metadata("joint loads");
                        // The load in the hands is one for the whole motion (max-load's is the
                        // largest safe one), so a header line rather than a column.
                        if let Some(r) = rows.first() {
                            m.push(("load_in_hands_N".into(), number_text(r.figures.load)));
                        }
                        m.push((
                            "sides".into(),
                            "the right side's half of the legs' and arms' joints, L5/S1 whole \
                             (docs/opensim.md)"
                                .into(),
                        ));
                        m
                    },
                },
                &load_labels(),
                &load_rows(rows, model),
            );
            sto.write_bytes(text.as_bytes())?;
        }
        if let Some(mot) = self.mot {
            let labels: Vec<&str> = std::iter::once("time")
                .chain(Coordinate::ALL.iter().map(|c| c.name()))
                .collect();
            let table: Vec<Vec<f64>> = rows
                .iter()
                .map(|r| {
                    let angles = r.motion.angle.map(f64::to_degrees);
                    std::iter::once(r.t)
                        .chain(opensim::from_model(&angles, model).to_array())
                        .collect()
                })
                .collect();
            let text = storage_text(
                &StorageHeader {
                    name: "sagittal motion".into(),
                    in_degrees: true,
                    metadata: metadata("the motion as OpenSim coordinates, the foot flat"),
                },
                &labels,
                &table,
            );
            mot.write_bytes(text.as_bytes())?;
        }
        Ok(())
    }
}

/// The `--sto` columns: time, each joint's fx, fy and moment in chain order, then L5/S1's
/// compression, shear and erector-spinae force.
pub(crate) fn load_labels() -> Vec<&'static str> {
    let mut labels = vec!["time"];
    for j in &JOINT_COLUMNS {
        labels.extend([j.fx, j.fy, j.moment]);
    }
    labels.extend(["l5s1_compression", "l5s1_shear", "l5s1_muscle_force"]);
    labels
}

fn load_rows(rows: &[MotionRow], model: OpenSimModel) -> Vec<Vec<f64>> {
    rows.iter()
        .map(|r| {
            let l = &r.figures.l5s1;
            std::iter::once(r.t)
                .chain(opensim::joint_load_columns(&r.figures.loads, model).concat())
                .chain([l.compression, l.shear, l.muscle_force])
                .collect()
        })
        .collect()
}
