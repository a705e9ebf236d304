//! The options of `sagittal critical` (menu option 5) and the parsing of its own values: the
//! angle increments and the band width.

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use sagittal_model::critical::spec::DEFAULT_CRITICAL_CAP;
use sagittal_model::critical::{ClearancePairs, Increments};
use sagittal_model::{Field, Posture};

use crate::error::InputError;

use crate::args::fields;
use crate::args::inputs::{self, parse_number};
use crate::args::CaseArgs;
use crate::units::Units;

/// Options of `critical`.
#[derive(Debug, Args)]
#[command(mut_arg("load", |a| a.help(
    "Weight held at the grip, N (lbf with --units us). Without it the body is swept alone \
     and the safe loads are the result"
)))]
pub struct CriticalArgs {
    #[command(flatten)]
    pub case: CaseArgs,

    /// The lifting range: floor-knuckle, floor-shoulder, floor-reach, knuckle-shoulder,
    /// knuckle-reach or shoulder-reach.
    #[arg(long, value_name = "RANGE")]
    pub range: String,

    /// Angle increment, degrees: one for all six input angles, or six comma-separated
    /// (θ1,θ2,θ8,θ5,θ6,θ7).
    #[arg(
        long,
        value_name = "DEG",
        default_value = "5",
        allow_hyphen_values = true
    )]
    pub step: String,

    /// Width of a band of grip height, m (in with --units us); default 0.05 m, or 2 in with
    /// --units us.
    #[arg(long, value_name = "HEIGHT", allow_hyphen_values = true)]
    pub band: Option<String>,

    /// Which link pairs must be clear of one another.
    #[arg(long, value_enum, default_value_t = ClearanceArg::LateralArms)]
    pub clearance: ClearanceArg,

    /// How many critical postures to list (all are counted); with --exhaustive only, the
    /// pruned search does not list them.
    #[arg(
        long,
        value_name = "N",
        default_value_t = DEFAULT_CRITICAL_CAP,
        requires = "exhaustive"
    )]
    pub critical_cap: usize,

    /// Write an SVG of the compression envelope against grip height, the worst posture drawn.
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,

    /// Visit every posture (the exhaustive sweep), for the counts of kept and critical
    /// postures; by default a bound-pruned search finds the same band extremes without them.
    #[arg(long)]
    pub exhaustive: bool,

    /// Sweep only shard K of N (K from 0): a deterministic part of the grid, balanced by the
    /// number of postures. Prints a partial result (JSON) for `sagittal merge`.
    #[arg(long, value_name = "K/N", allow_hyphen_values = true)]
    pub shard: Option<String>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ClearanceArg {
    /// Trunk and legs among themselves, the hand against the upper arm (the arms hang beside
    /// the body).
    LateralArms,
    /// Every pair of links that do not share a joint.
    All,
}

impl From<ClearanceArg> for ClearancePairs {
    fn from(c: ClearanceArg) -> Self {
        match c {
            ClearanceArg::LateralArms => ClearancePairs::LateralArms,
            ClearanceArg::All => ClearancePairs::All,
        }
    }
}

/// The increments from `--step`: one number or six.
pub fn increments(text: &str) -> Result<Increments, InputError> {
    let values: [f64; 6] = if text.contains(',') {
        inputs::parse_list("--step", text, &Posture::NAMES)?
    } else {
        [parse_number("--step", text)?; 6]
    };
    let uniform = !text.contains(',');
    Increments::new(values).map_err(|e| match e.field {
        // One number stands for all six increments: the option is the whole `--step`.
        Field::Increment(_) if uniform => InputError::new("--step", e.value, e.expected),
        _ => fields::named(e, Units::Si),
    })
}

/// The default band width in each system of units: 5 cm, or 2 in (5.08 cm) — a round width
/// in the user's own units, so that the bands' edges print as round numbers.
pub const DEFAULT_BAND_M: f64 = 0.05;
pub const DEFAULT_BAND_IN: f64 = 2.0;

/// The band width from `--band` (the default of `units` where not given), m.
pub fn band(text: Option<&str>, units: Units) -> Result<f64, InputError> {
    let Some(text) = text else {
        return Ok(match units {
            Units::Si => DEFAULT_BAND_M,
            Units::Us => units.length().from_user(DEFAULT_BAND_IN),
        });
    };
    let v = parse_number("--band", text)?;
    if v <= 0.0 {
        return Err(InputError::new(
            "--band",
            v,
            format!("a band of grip height above 0 {}", units.length().symbol),
        ));
    }
    Ok(units.length().from_user(v))
}
