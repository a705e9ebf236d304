//! From Python arguments to the model's inputs, with the CLI's names, defaults and checks
//! (cli/src/args/inputs.rs and its clap defaults): the body, the evaluation options, the
//! NIOSH task, postures, loads. SI only, as the CLI's JSON: metres, kilograms, newtons,
//! degrees. Each refusal names the argument, the value and the expectation as the CLI's
//! message does.

use pyo3::prelude::*;
use pyo3::types::PyString;
use sagittal_model::anthropometry::{Anthropometry, LinkLengths, Percentile, PresetSet, Sex};
use sagittal_model::compression::{SafeLoadBy, ShearLimit};
use sagittal_model::critical::{Hold, LoadChoices, LoadRule};
use sagittal_model::niosh::{Coupling, Task, WorkDuration};
use sagittal_model::{
    Body, CompressionLimit, Formulation, Gyration, MassResidual, Options, Posture, SegmentChoices,
    TrunkMassSplit, TrunkSplit,
};

use crate::errors::{named, Refusal};

/// The largest input angle either way, degrees: the CLI's `limits::MAX_ANGLE_DEG`.
pub const MAX_ANGLE_DEG: f64 = 720.0;
/// The largest force a user may give, N: the CLI's `limits::MAX_FORCE_N`.
pub const MAX_FORCE_N: f64 = 1e6;

/// A value as the CLI's `limits::shown` prints it in a message.
pub fn shown(v: f64) -> String {
    let plain = v.to_string();
    if plain.len() <= 12 {
        plain
    } else {
        format!("{v:e}")
    }
}

/// The variant of `table` that `value` names, or the refusal listing the names.
pub fn choose<T: Copy>(argument: &str, value: &str, table: &[(&str, T)]) -> Result<T, Refusal> {
    table
        .iter()
        .find(|(name, _)| *name == value.trim())
        .map(|(_, v)| *v)
        .ok_or_else(|| {
            let names: Vec<&str> = table.iter().map(|(n, _)| *n).collect();
            Refusal::new(
                argument,
                format!("'{value}'"),
                format!("one of {}", names.join(", ")),
            )
        })
}

/// A name or a number: the CLI's options that take either (`--limit`, `--shear-limit`,
/// `--trunk-mass-split`) as Python gives them, a `str` or a `float`.
pub enum NameOrNumber {
    Name(String),
    Number(f64),
}

impl<'a, 'py> FromPyObject<'a, 'py> for NameOrNumber {
    type Error = PyErr;
    fn extract(ob: pyo3::Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        if ob.cast::<PyString>().is_ok() {
            return Ok(NameOrNumber::Name(ob.extract::<String>()?));
        }
        Ok(NameOrNumber::Number(ob.extract::<f64>()?))
    }
}

impl NameOrNumber {
    /// The number this is, or the number its text is (the CLI reads the option's text).
    fn number(&self) -> Option<f64> {
        match self {
            NameOrNumber::Number(v) => Some(*v),
            NameOrNumber::Name(s) => s.trim().parse::<f64>().ok(),
        }
    }
    fn text(&self) -> String {
        match self {
            NameOrNumber::Number(v) => format!("{v}"),
            NameOrNumber::Name(s) => s.clone(),
        }
    }
}

/// A finite number for `argument`.
pub fn finite(argument: &str, v: f64) -> Result<f64, Refusal> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Refusal::new(argument, format!("'{v}'"), "a finite number"))
    }
}

/// Refuses a force above [`MAX_FORCE_N`].
fn check_force(argument: &str, newtons: f64) -> Result<(), Refusal> {
    if newtons <= MAX_FORCE_N {
        return Ok(());
    }
    Err(Refusal::new(
        argument,
        shown(newtons),
        format!("a force of at most {MAX_FORCE_N:.0} N"),
    ))
}

/// The hand load, N: not negative, at most [`MAX_FORCE_N`].
pub fn load(v: f64) -> Result<f64, Refusal> {
    let v = finite("load", v)?;
    if v < 0.0 {
        return Err(Refusal::new("load", v, "a weight of 0 N or more"));
    }
    check_force("load", v)?;
    Ok(v)
}

/// Refuses an input angle beyond [`MAX_ANGLE_DEG`] either way, whatever the ranges of motion.
pub fn check_angle(argument: &str, degrees: f64) -> Result<(), Refusal> {
    if degrees.abs() <= MAX_ANGLE_DEG {
        return Ok(());
    }
    Err(Refusal::new(
        argument,
        shown(degrees),
        format!(
            "an angle from -{MAX_ANGLE_DEG}° to {MAX_ANGLE_DEG}° (two turns either way hold every direction)"
        ),
    ))
}

/// A posture from its six angles, `argument` naming them (`posture`, `from`, `to`).
pub fn posture_of(argument: &str, values: &[f64]) -> Result<Posture, Refusal> {
    let values: [f64; 6] = values.try_into().map_err(|_| {
        Refusal::new(
            argument,
            format!("{} values", values.len()),
            format!("6 values: {}", Posture::NAMES.join(",")),
        )
    })?;
    for (name, &v) in Posture::NAMES.iter().zip(&values) {
        if !v.is_finite() {
            return Err(Refusal::new(
                format!("{argument} {name}"),
                format!("'{v}'"),
                "a finite number",
            ));
        }
    }
    for (name, &v) in Posture::NAMES.iter().zip(&values) {
        check_angle(&format!("{argument} {name}"), v)?;
    }
    Posture::from_array(values).map_err(Refusal::from)
}

/// The body of a call: a percentile preset (50th by default) or weight and stature, measured
/// link lengths optionally, and the segment-parameter choices.
#[pyclass(frozen, from_py_object, name = "Body", module = "sagittal")]
#[derive(Clone)]
pub struct PyBody {
    pub body: Body,
    /// The pelvis length as a fraction of stature, as given (the report's header states it).
    pub pelvis_fraction: f64,
    /// The preset table, when the body is a preset (the header names it).
    pub preset_set: PresetSet,
}

#[pymethods]
impl PyBody {
    /// A person, as `sagittal static`'s body options describe one (SI: kg, m).
    #[new]
    #[pyo3(signature = (*, sex="male", percentile=None, anthropometry=None, weight=None,
        stature=None, lengths=None, mass_residual="table", trunk_mass_split=None,
        gyration="winter", pelvis_length=0.05))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        sex: &str,
        percentile: Option<Bound<'_, PyAny>>,
        anthropometry: Option<&str>,
        weight: Option<f64>,
        stature: Option<f64>,
        lengths: Option<Vec<f64>>,
        mass_residual: &str,
        trunk_mass_split: Option<NameOrNumber>,
        gyration: &str,
        pelvis_length: f64,
    ) -> PyResult<Self> {
        let sex = choose("sex", sex, &[("male", Sex::Male), ("female", Sex::Female)])?;
        let pelvis_fraction = finite("pelvis_length", pelvis_length)?;
        let lengths = match lengths {
            None => None,
            Some(values) => {
                let values: [f64; 7] = values.as_slice().try_into().map_err(|_| {
                    Refusal::new(
                        "lengths",
                        format!("{} values", values.len()),
                        format!("7 values: {}", LinkLengths::NAMES.join(",")),
                    )
                })?;
                for (name, v) in LinkLengths::NAMES.iter().zip(values) {
                    finite(&format!("lengths {name}"), v)?;
                }
                Some(LinkLengths::from_array(values).map_err(named)?)
            }
        };
        let preset_set = match anthropometry {
            None => PresetSet::NhanesII,
            Some(name) => choose(
                "anthropometry",
                name,
                &[
                    ("nhanes-ii", PresetSet::NhanesII),
                    ("nhanes-2016", PresetSet::Nhanes2016),
                ],
            )?,
        };
        let anthropometry_given = anthropometry.is_some();
        let anthropometry = match (weight, stature) {
            (Some(w), Some(h)) => {
                if percentile.is_some() || anthropometry_given {
                    let which = if percentile.is_some() {
                        "percentile"
                    } else {
                        "anthropometry"
                    };
                    return Err(Refusal::new(
                        which,
                        "a preset",
                        "no preset with weight and stature, which name no preset",
                    )
                    .into());
                }
                let w = finite("weight", w)?;
                let h = finite("stature", h)?;
                Anthropometry::new(sex, w, h, pelvis_fraction, lengths).map_err(named)?
            }
            (Some(_), None) => {
                return Err(Refusal::new("stature", "nothing", "a stature with weight").into())
            }
            (None, Some(_)) => {
                return Err(Refusal::new("weight", "nothing", "a weight with stature").into())
            }
            (None, None) => {
                let p = match percentile {
                    None => Percentile::P50,
                    Some(p) => {
                        let text = match p.extract::<i64>() {
                            Ok(i) => i.to_string(),
                            Err(_) => p.str()?.extract::<String>()?,
                        };
                        choose(
                            "percentile",
                            &text,
                            &[
                                ("5", Percentile::P5),
                                ("50", Percentile::P50),
                                ("95", Percentile::P95),
                            ],
                        )
                        .map_err(|_| {
                            Refusal::new("percentile", format!("'{text}'"), "5, 50 or 95")
                        })?
                    }
                };
                Anthropometry::preset(sex, p, preset_set, pelvis_fraction, lengths)
                    .map_err(named)?
            }
        };
        let choices = SegmentChoices {
            mass_residual: choose(
                "mass_residual",
                mass_residual,
                &[
                    ("table", MassResidual::Table),
                    ("scaled", MassResidual::Scaled),
                ],
            )?,
            trunk_mass_split: trunk_mass_split_of(trunk_mass_split)?,
            gyration: choose(
                "gyration",
                gyration,
                &[("winter", Gyration::Winter), ("de-leva", Gyration::DeLeva)],
            )?,
        };
        let body = Body::new(anthropometry, choices).map_err(named)?;
        Ok(PyBody {
            body,
            pelvis_fraction,
            preset_set,
        })
    }

    /// Body mass, kg.
    #[getter]
    fn mass(&self) -> f64 {
        self.body.anthropometry.mass
    }

    /// Stature, m.
    #[getter]
    fn stature(&self) -> f64 {
        self.body.anthropometry.stature
    }

    /// `male` or `female`.
    #[getter]
    fn sex(&self) -> &'static str {
        self.body.anthropometry.sex.name()
    }

    /// The seven link lengths, m: lower leg, upper leg, pelvis, torso, upper arm, forearm, hand.
    #[getter]
    fn lengths(&self) -> [f64; 7] {
        self.body.anthropometry.lengths.to_array()
    }

    /// The eight links' masses, kg, chain order (foot, lower leg, upper leg, pelvis, torso,
    /// upper arm, forearm, hand).
    #[getter]
    fn segment_masses(&self) -> Vec<f64> {
        self.body.segments.iter().map(|s| s.mass).collect()
    }

    fn __repr__(&self) -> String {
        let a = &self.body.anthropometry;
        format!(
            "Body(sex={:?}, weight={}, stature={})",
            a.sex.name(),
            a.mass,
            a.stature
        )
    }
}

fn trunk_mass_split_of(v: Option<NameOrNumber>) -> Result<TrunkMassSplit, Refusal> {
    let expected = "dempster or a pelvis fraction between 0 and 1";
    let Some(v) = v else {
        return Ok(TrunkMassSplit::Dempster);
    };
    if let NameOrNumber::Name(s) = &v {
        if s.trim() == "dempster" {
            return Ok(TrunkMassSplit::Dempster);
        }
    }
    match v.number() {
        Some(f) if f.is_finite() && f > 0.0 && f < 1.0 => Ok(TrunkMassSplit::PelvisFraction(f)),
        Some(f) if f.is_finite() => Err(Refusal::new("trunk_mass_split", f, expected)),
        _ => Err(Refusal::new(
            "trunk_mass_split",
            format!("'{}'", v.text()),
            expected,
        )),
    }
}

/// The evaluation options and the posture-check choices of a call, with the CLI's defaults.
#[derive(Clone, Copy)]
pub struct Choices {
    pub options: Options,
    /// How the load is held and what it must add (the posture checks).
    pub load_choices: LoadChoices,
}

/// The options of a case command: `--trunk-split`, `--formulation`, `--limit`,
/// `--shear-limit`, `--safe-load-by`, `--hold`, `--load-rule`, `--allow-any-posture`.
#[allow(clippy::too_many_arguments)]
pub fn choices(
    trunk_split: &str,
    formulation: &str,
    limit: NameOrNumber,
    shear_limit: NameOrNumber,
    safe_load_by: &str,
    hold: &str,
    load_rule: Option<&str>,
    allow_any_posture: bool,
) -> Result<Choices, Refusal> {
    let limit = match &limit {
        NameOrNumber::Name(s) if s.trim() == "chaffin" => CompressionLimit::Chaffin,
        NameOrNumber::Name(s) if s.trim() == "niosh-action" => CompressionLimit::NioshAction,
        NameOrNumber::Name(s) if s.trim() == "niosh-maximum" => CompressionLimit::NioshMaximum,
        other => {
            let expected = "chaffin, niosh-action, niosh-maximum or a force greater than 0";
            let v = other
                .number()
                .filter(|v| v.is_finite())
                .ok_or_else(|| Refusal::new("limit", format!("'{}'", other.text()), expected))?;
            check_force("limit", v)?;
            CompressionLimit::new_newtons(v)
                .map_err(|_| Refusal::new("limit", v, "a force greater than 0"))?
        }
    };
    let expected = "occasional, frequent, none or a force greater than 0";
    let shear_limit = match &shear_limit {
        NameOrNumber::Name(s) if s.trim() == "occasional" => ShearLimit::Occasional,
        NameOrNumber::Name(s) if s.trim() == "frequent" => ShearLimit::Frequent,
        NameOrNumber::Name(s) if s.trim() == "none" => ShearLimit::None,
        other => {
            let v = other.number().filter(|v| v.is_finite()).ok_or_else(|| {
                Refusal::new("shear_limit", format!("'{}'", other.text()), expected)
            })?;
            check_force("shear_limit", v)?;
            ShearLimit::new_newtons(v).map_err(|_| Refusal::new("shear_limit", v, expected))?
        }
    };
    let safe_load_by = choose(
        "safe_load_by",
        safe_load_by,
        &[
            ("compression", SafeLoadBy::Compression),
            ("compression-and-shear", SafeLoadBy::CompressionAndShear),
        ],
    )?;
    if safe_load_by == SafeLoadBy::CompressionAndShear && shear_limit.newtons().is_none() {
        return Err(Refusal::new(
            "safe_load_by",
            "compression-and-shear",
            "a shear limit to judge by (shear_limit occasional, frequent or a force, not none)",
        ));
    }
    let options = Options {
        trunk_split: choose(
            "trunk_split",
            trunk_split,
            &[
                ("rigid", TrunkSplit::Rigid),
                ("pelvic-rhythm", TrunkSplit::PelvicRhythm),
                ("measured", TrunkSplit::Measured),
            ],
        )?,
        formulation: choose(
            "formulation",
            formulation,
            &[
                ("newton-euler", Formulation::NewtonEuler),
                ("literal", Formulation::Literal),
            ],
        )?,
        limit,
        shear_limit,
        safe_load_by,
        allow_any_posture,
        ..Options::default()
    };
    let hold = choose(
        "hold",
        hold,
        &[("front", Hold::Front), ("sides", Hold::Sides)],
    )?;
    let load_choices = LoadChoices {
        hold,
        // The CLI's default: `adds` held in front, `carries` beside the legs.
        load_rule: match load_rule {
            None => LoadRule::default_for(hold),
            Some(rule) => choose(
                "load_rule",
                rule,
                &[("adds", LoadRule::Adds), ("carries", LoadRule::Carries)],
            )?,
        },
    };
    Ok(Choices {
        options,
        load_choices,
    })
}

/// The NIOSH task: `--frequency`, `--work-duration`, `--coupling`.
pub fn niosh_task(frequency: f64, work_duration: &str, coupling: &str) -> Result<Task, Refusal> {
    let frequency = finite("frequency", frequency)?;
    Task::new(
        frequency,
        choose(
            "work_duration",
            work_duration,
            &[
                ("short", WorkDuration::Short),
                ("moderate", WorkDuration::Moderate),
                ("long", WorkDuration::Long),
            ],
        )?,
        choose(
            "coupling",
            coupling,
            &[
                ("good", Coupling::Good),
                ("fair", Coupling::Fair),
                ("poor", Coupling::Poor),
            ],
        )?,
    )
    .map_err(named)
}

/// The CLI's `limits::check`: at most `limit` of `what`.
pub fn check_limit(
    argument: &str,
    value: impl std::fmt::Display,
    what: &str,
    estimate: f64,
    limit: f64,
) -> Result<(), Refusal> {
    if estimate <= limit {
        return Ok(());
    }
    Err(Refusal::new(
        argument,
        value,
        sagittal_validation::number::at_most(what, estimate, limit),
    ))
}
