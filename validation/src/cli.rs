//! The command line of the `sagittal` binary (clap derive): the paper's menu options as
//! subcommands, with one set of body, posture and choice options shared by all of them.
//!
//! Parsing only: turning these strings into model inputs, with the errors that name the field,
//! is [`crate::inputs`]'s job.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

#[derive(Debug, Parser)]
#[command(
    name = "sagittal",
    version,
    about = "Khalil & Ramadan (1988) sagittal lifting model: joint loads, L5/S1 compression and \
             the largest safe load",
    long_about = None
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Menu option 3: the stress on L5/S1 and every joint load in a static posture.
    Static(StaticArgs),
    /// Menu option 4: the largest load that keeps L5/S1 within the limit in a static posture.
    MaxLoad(StaticArgs),
    /// Reproduce the paper's published results against the project's values.
    Reproduce(ReproduceArgs),
    /// Menu option 5: sweep every posture of a lifting range for the critical ones, the worst
    /// and the most favourable posture per band of grip height.
    Critical(crate::critical_report::CriticalArgs),
}

/// Options of `static` and `max-load`.
#[derive(Debug, Args)]
pub struct StaticArgs {
    #[command(flatten)]
    pub body: BodyArgs,

    /// The six input angles θ1,θ2,θ8,θ5,θ6,θ7 in degrees from the forward horizontal,
    /// counter-clockwise: lower leg, upper leg, trunk (hip→shoulder), upper arm, forearm,
    /// hand. Upright with arms hanging: 90,90,90,-90,-90,-90.
    #[arg(long, value_name = "ANGLES", allow_hyphen_values = true)]
    pub posture: String,

    /// Accept a posture outside the ranges of motion.
    #[arg(long)]
    pub allow_any_posture: bool,

    /// Weight held at the grip, N (lbf with --units us). Not with max-load, which solves it.
    #[arg(long, value_name = "FORCE", allow_hyphen_values = true)]
    pub load: Option<String>,

    #[command(flatten)]
    pub choices: ChoiceArgs,

    #[command(flatten)]
    pub output: OutputArgs,

    /// Write an SVG stick figure of the posture with the load (the paper's Fig. 4B).
    #[arg(long, value_name = "FILE")]
    pub figure: Option<PathBuf>,
}

/// Who is lifting.
#[derive(Debug, Args, Clone)]
pub struct BodyArgs {
    /// Sex: selects the compression limit and the de Leva radii of gyration.
    #[arg(long, value_enum, default_value_t = SexArg::Male)]
    pub sex: SexArg,

    /// Percentile preset of stature and mass: 5, 50 or 95 (default 50 unless --weight and
    /// --stature are given).
    #[arg(long, value_name = "P", conflicts_with_all = ["weight", "stature"])]
    pub percentile: Option<String>,

    /// Which preset table --percentile reads.
    #[arg(long, value_enum, default_value_t = AnthropometryArg::NhanesIi)]
    pub anthropometry: AnthropometryArg,

    /// Body weight, kg (lb with --units us); needs --stature.
    #[arg(
        long,
        value_name = "MASS",
        requires = "stature",
        allow_hyphen_values = true
    )]
    pub weight: Option<String>,

    /// Stature, m (in with --units us); needs --weight.
    #[arg(
        long,
        value_name = "HEIGHT",
        requires = "weight",
        allow_hyphen_values = true
    )]
    pub stature: Option<String>,

    /// The seven link lengths, m (in with --units us): lower leg, upper leg, pelvis (hip to
    /// L5/S1), torso (L5/S1 to shoulder), upper arm, forearm, hand (wrist to fingertip).
    /// Stature still sets the foot and the ankle height.
    #[arg(long, value_name = "LENGTHS", allow_hyphen_values = true)]
    pub lengths: Option<String>,
}

/// MODEL.md's **choices**, by name; the defaults are MODEL.md's.
#[derive(Debug, Args, Clone)]
pub struct ChoiceArgs {
    /// How θ3 (pelvis) and θ4 (torso) follow from θ8 and the knee.
    #[arg(long, value_enum, default_value_t = TrunkSplitArg::Rigid)]
    pub trunk_split: TrunkSplitArg,

    /// Keep Table 1's segment weights (about 98% of body weight) or scale them to it.
    #[arg(long, value_enum, default_value_t = MassResidualArg::Table)]
    pub mass_residual: MassResidualArg,

    /// Share of the head-neck-trunk weight on the pelvis: `dempster` (24.6%) or a fraction.
    #[arg(long, value_name = "SPLIT", default_value = "dempster")]
    pub trunk_mass_split: String,

    /// Radii of gyration: Winter's table or de Leva's (by sex).
    #[arg(long, value_enum, default_value_t = GyrationArg::Winter)]
    pub gyration: GyrationArg,

    /// Hip to L5/S1 as a fraction of stature (the torso takes the rest of 0.288).
    #[arg(long, value_name = "FRACTION", default_value = "0.05")]
    pub pelvis_length: String,

    /// Compression limit: chaffin (5670 N male, 3394 N female), niosh-action (3400 N),
    /// niosh-maximum (6400 N), or a force (N; lbf with --units us).
    #[arg(long, value_name = "LIMIT", default_value = "chaffin")]
    pub limit: String,
}

/// How results are printed.
#[derive(Debug, Args, Clone)]
pub struct OutputArgs {
    /// Units of the input values and of the human output (JSON is always SI).
    #[arg(long, value_enum, default_value_t = UnitsArg::Si)]
    pub units: UnitsArg,

    /// Print JSON (SI, degrees) instead of the human printout.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Args)]
pub struct ReproduceArgs {
    #[command(subcommand)]
    pub what: ReproduceWhat,
}

#[derive(Debug, Subcommand)]
pub enum ReproduceWhat {
    /// Case study 2, Table 3: static maximum loads of five postures, 50th-percentile male and
    /// female, under each trunk-split reading and both anthropometry sets.
    Table3 {
        /// Print JSON instead of the table.
        #[arg(long)]
        json: bool,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SexArg {
    Male,
    Female,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AnthropometryArg {
    /// NHANES II as 3DSSPP tabulates it (the older set).
    #[value(name = "nhanes-ii")]
    NhanesIi,
    /// The 2016 set (50th percentile only).
    #[value(name = "nhanes-2016")]
    Nhanes2016,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TrunkSplitArg {
    Rigid,
    PelvicRhythm,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MassResidualArg {
    Table,
    Scaled,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum GyrationArg {
    Winter,
    DeLeva,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum UnitsArg {
    /// m, kg, N, N·m.
    Si,
    /// in, lb, lbf, ft·lbf.
    Us,
}
