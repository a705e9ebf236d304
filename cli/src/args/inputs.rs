//! From command-line strings to the model's inputs, with the errors a user can act on: each
//! names the option, the value and what was expected. Unit conversion happens here, once.

use sagittal_model::anthropometry::{Anthropometry, LinkLengths, Percentile, PresetSet, Sex};
use sagittal_model::compression::{SafeLoadBy, ShearLimit};
use sagittal_model::critical::{Hold, LoadChoices, LoadRule};
use sagittal_model::niosh::{Coupling, Task, WorkDuration};
use sagittal_model::{
    Body, CompressionLimit, Field, Gyration, MassResidual, ModelError, Options, Posture,
    SegmentChoices, TrunkMassSplit, TrunkSplit,
};

use sagittal_validation::Fault;

use crate::args::fields::named;
use crate::args::{
    AnthropometryArg, BodyArgs, ChoiceArgs, CouplingArg, FormulationArg, GyrationArg, HoldArg,
    LoadRuleArg, MassResidualArg, NioshArgs, SafeLoadByArg, SexArg, TrunkSplitArg, UnitsArg,
    WorkDurationArg,
};
use crate::limits::{shown, MAX_ANGLE_DEG, MAX_FORCE_N};
use crate::units::Units;

pub use crate::error::InputError;

impl From<UnitsArg> for Units {
    fn from(u: UnitsArg) -> Self {
        match u {
            UnitsArg::Si => Units::Si,
            UnitsArg::Us => Units::Us,
        }
    }
}

/// Parses one finite number; `field` names it in the error.
pub fn parse_number(field: &str, text: &str) -> Result<f64, InputError> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(InputError::new(
            field,
            format!("'{text}'"),
            "a finite number",
        )),
    }
}

/// Parses exactly `names.len()` comma-separated finite numbers, naming each in errors.
pub fn parse_list<const N: usize>(
    field: &str,
    text: &str,
    names: &[&str; N],
) -> Result<[f64; N], InputError> {
    let parts: Vec<&str> = text.split(',').collect();
    if parts.len() != N {
        return Err(InputError::new(
            field,
            format!(
                "'{text}' ({} value{})",
                parts.len(),
                if parts.len() == 1 { "" } else { "s" }
            ),
            format!("{N} comma-separated values: {}", names.join(",")),
        ));
    }
    let mut values = [0.0; N];
    for (i, part) in parts.iter().enumerate() {
        values[i] = parse_number(&format!("{field} {}", names[i]), part)?;
    }
    Ok(values)
}

pub fn sex(arg: SexArg) -> Sex {
    match arg {
        SexArg::Male => Sex::Male,
        SexArg::Female => Sex::Female,
    }
}

pub fn percentile(text: &str) -> Result<Percentile, InputError> {
    match text.trim() {
        "5" => Ok(Percentile::P5),
        "50" => Ok(Percentile::P50),
        "95" => Ok(Percentile::P95),
        _ => Err(InputError::new(
            "--percentile",
            format!("'{text}'"),
            "5, 50 or 95",
        )),
    }
}

pub fn preset_set(arg: AnthropometryArg) -> PresetSet {
    match arg {
        AnthropometryArg::NhanesIi => PresetSet::NhanesII,
        AnthropometryArg::Nhanes2016 => PresetSet::Nhanes2016,
    }
}

/// The segment-parameter choices.
pub fn segment_choices(args: &ChoiceArgs) -> Result<SegmentChoices, InputError> {
    let trunk_mass_split = match args.trunk_mass_split.trim() {
        "dempster" => TrunkMassSplit::Dempster,
        other => {
            let f = parse_number("--trunk-mass-split", other).map_err(|_| {
                InputError::new(
                    "--trunk-mass-split",
                    format!("'{other}'"),
                    "dempster or a pelvis fraction between 0 and 1",
                )
            })?;
            if !(f > 0.0 && f < 1.0) {
                return Err(InputError::new(
                    "--trunk-mass-split",
                    f,
                    "dempster or a pelvis fraction between 0 and 1",
                ));
            }
            TrunkMassSplit::PelvisFraction(f)
        }
    };
    Ok(SegmentChoices {
        mass_residual: match args.mass_residual {
            MassResidualArg::Table => MassResidual::Table,
            MassResidualArg::Scaled => MassResidual::Scaled,
        },
        trunk_mass_split,
        gyration: match args.gyration {
            GyrationArg::Winter => Gyration::Winter,
            GyrationArg::DeLeva => Gyration::DeLeva,
        },
    })
}

/// The pelvis-length fraction of stature.
pub fn pelvis_fraction(args: &ChoiceArgs) -> Result<f64, InputError> {
    parse_number("--pelvis-length", &args.pelvis_length)
}

/// The model options: trunk split and limit (the formulation stays at its default in the
/// static mode, where it cannot matter).
pub fn options(
    args: &ChoiceArgs,
    units: Units,
    allow_any_posture: bool,
) -> Result<Options, InputError> {
    let limit = match args.limit.trim() {
        "chaffin" => CompressionLimit::Chaffin,
        "niosh-action" => CompressionLimit::NioshAction,
        "niosh-maximum" => CompressionLimit::NioshMaximum,
        other => {
            let v = parse_number("--limit", other).map_err(|_| {
                InputError::new(
                    "--limit",
                    format!("'{other}'"),
                    "chaffin, niosh-action, niosh-maximum or a force greater than 0",
                )
            })?;
            check_force("--limit", units.force().from_user(v), v, units)?;
            CompressionLimit::new_newtons(units.force().from_user(v))
                .map_err(|_| InputError::new("--limit", v, "a force greater than 0"))?
        }
    };
    let shear_limit = shear_limit(&args.shear_limit, units)?;
    let safe_load_by = match args.safe_load_by {
        SafeLoadByArg::Compression => SafeLoadBy::Compression,
        SafeLoadByArg::CompressionAndShear => SafeLoadBy::CompressionAndShear,
    };
    if safe_load_by == SafeLoadBy::CompressionAndShear && shear_limit.newtons().is_none() {
        return Err(InputError::new(
            "--safe-load-by",
            "compression-and-shear",
            "a shear limit to judge by (--shear-limit occasional, frequent or a force, not none)",
        ));
    }
    Ok(Options {
        trunk_split: match args.trunk_split {
            TrunkSplitArg::Rigid => TrunkSplit::Rigid,
            TrunkSplitArg::PelvicRhythm => TrunkSplit::PelvicRhythm,
            TrunkSplitArg::Measured => TrunkSplit::Measured,
        },
        limit,
        shear_limit,
        safe_load_by,
        allow_any_posture,
        fault: args.inject_fault.as_deref().map(fault).transpose()?,
        ..Options::default()
    })
}

/// The shear limit from `--shear-limit`: a name or a force in the user's units.
fn shear_limit(text: &str, units: Units) -> Result<ShearLimit, InputError> {
    let expected = "occasional, frequent, none or a force greater than 0";
    Ok(match text.trim() {
        "occasional" => ShearLimit::Occasional,
        "frequent" => ShearLimit::Frequent,
        "none" => ShearLimit::None,
        other => {
            let v = parse_number("--shear-limit", other)
                .map_err(|_| InputError::new("--shear-limit", format!("'{other}'"), expected))?;
            check_force("--shear-limit", units.force().from_user(v), v, units)?;
            ShearLimit::new_newtons(units.force().from_user(v))
                .map_err(|_| InputError::new("--shear-limit", v, expected))?
        }
    })
}

/// How the load is held (`--hold`) and what it must add (`--load-rule`).
pub fn load_choices(args: &ChoiceArgs) -> LoadChoices {
    let hold = match args.hold {
        HoldArg::Front => Hold::Front,
        HoldArg::Sides => Hold::Sides,
    };
    LoadChoices {
        hold,
        load_rule: match args.load_rule {
            Some(LoadRuleArg::Adds) => LoadRule::Adds,
            Some(LoadRuleArg::Carries) => LoadRule::Carries,
            None => LoadRule::default_for(hold),
        },
    }
}

/// The NIOSH lifting equation's task from `--frequency`, `--work-duration`, `--coupling`.
pub fn niosh_task(args: &NioshArgs) -> Result<Task, InputError> {
    let frequency = parse_number("--frequency", &args.frequency)?;
    Task::new(
        frequency,
        match args.work_duration {
            WorkDurationArg::Short => WorkDuration::Short,
            WorkDurationArg::Moderate => WorkDuration::Moderate,
            WorkDurationArg::Long => WorkDuration::Long,
        },
        match args.coupling {
            CouplingArg::Good => Coupling::Good,
            CouplingArg::Fair => Coupling::Fair,
            CouplingArg::Poor => Coupling::Poor,
        },
    )
    .map_err(|e| named(e, Units::Si))
}

/// A seeded fault by its name (`Fault::name`); the harness's, which switches them on in the
/// model (`sagittal_validation::Fault`).
fn fault(name: &str) -> Result<Fault, InputError> {
    Fault::ALL
        .iter()
        .copied()
        .find(|f| f.name() == name.trim())
        .ok_or_else(|| {
            let names: Vec<String> = Fault::ALL.iter().map(|f| f.name()).collect();
            InputError::new(
                "--inject-fault",
                format!("'{name}'"),
                format!("one of {}", names.join(", ")),
            )
        })
}

/// The body: a percentile preset (50th by default) or weight and stature, with optional
/// measured lengths.
pub fn body(args: &BodyArgs, choices: &ChoiceArgs, units: Units) -> Result<Body, InputError> {
    let sex = sex(args.sex);
    let pelvis = pelvis_fraction(choices)?;
    let lengths = match &args.lengths {
        None => None,
        Some(text) => {
            let values = parse_list("--lengths", text, &LinkLengths::NAMES)?;
            let metres = values.map(|v| units.length().from_user(v));
            Some(LinkLengths::from_array(metres).map_err(|e| named(e, units))?)
        }
    };
    let anthropometry = match (&args.weight, &args.stature) {
        (Some(w), Some(h)) => {
            let mass = units.mass().from_user(parse_number("--weight", w)?);
            let stature = units.length().from_user(parse_number("--stature", h)?);
            Anthropometry::new(sex, mass, stature, pelvis, lengths).map_err(|e| named(e, units))?
        }
        // clap enforces that --weight and --stature come together.
        _ => {
            let p = match &args.percentile {
                Some(text) => percentile(text)?,
                None => Percentile::P50,
            };
            Anthropometry::preset(
                sex,
                p,
                preset_set(args.anthropometry.unwrap_or(AnthropometryArg::NhanesIi)),
                pelvis,
                lengths,
            )
            .map_err(|e| named(e, units))?
        }
    };
    Body::new(anthropometry, segment_choices(choices)?).map_err(|e| named(e, units))
}

/// The posture from `--posture`.
pub fn posture(text: &str) -> Result<Posture, InputError> {
    posture_of("--posture", text)
}

/// A posture from the six angles `option` gives (`--posture`, `--from`, `--to`).
pub fn posture_of(option: &str, text: &str) -> Result<Posture, InputError> {
    let values = parse_list(option, text, &Posture::NAMES)?;
    for (name, &v) in Posture::NAMES.iter().zip(&values) {
        check_angle(&format!("{option} {name}"), v)?;
    }
    Posture::from_array(values).map_err(InputError::from)
}

/// Refuses an input angle beyond [`MAX_ANGLE_DEG`] either way, `--allow-any-posture` or not.
pub fn check_angle(field: &str, degrees: f64) -> Result<(), InputError> {
    if degrees.abs() <= MAX_ANGLE_DEG {
        return Ok(());
    }
    Err(InputError::new(
        field,
        shown(degrees),
        format!("an angle from -{MAX_ANGLE_DEG}° to {MAX_ANGLE_DEG}° (two turns either way hold every direction)"),
    ))
}

/// Refuses a force (N) above [`MAX_FORCE_N`]; `given` is the value in the user's units.
fn check_force(field: &str, newtons: f64, given: f64, units: Units) -> Result<(), InputError> {
    if newtons <= MAX_FORCE_N {
        return Ok(());
    }
    Err(InputError::new(
        field,
        crate::limits::shown(given),
        format!(
            "a force of at most {:.0} {}",
            units.force().to_user(MAX_FORCE_N),
            units.force().symbol
        ),
    ))
}

/// The load from `--load`, N.
pub fn load(text: Option<&str>, units: Units) -> Result<f64, InputError> {
    let Some(text) = text else { return Ok(0.0) };
    let v = parse_number("--load", text)?;
    if v < 0.0 {
        return Err(InputError::new(
            "--load",
            v,
            format!("a weight of 0 {} or more", units.force().symbol),
        ));
    }
    let newtons = units.force().from_user(v);
    check_force("--load", newtons, v, units)?;
    Ok(newtons)
}

/// Adds the way out to a range-of-motion error (of a posture, or of a motion's at an instant).
pub fn with_posture_hint(e: ModelError) -> InputError {
    let outside_range = match &e.field {
        Field::RangeOfMotion { .. } => true,
        Field::MotionInstant { of, .. } => matches!(**of, Field::RangeOfMotion { .. }),
        _ => false,
    };
    let e = InputError::from(e);
    if outside_range {
        InputError {
            expected: format!("{}; --allow-any-posture accepts it", e.expected),
            ..e
        }
    } else {
        e
    }
}

/// The dynamic-mode formulation a `--formulation` names.
pub fn formulation(arg: FormulationArg) -> sagittal_model::Formulation {
    match arg {
        FormulationArg::NewtonEuler => sagittal_model::Formulation::NewtonEuler,
        FormulationArg::Literal => sagittal_model::Formulation::Literal,
    }
}
