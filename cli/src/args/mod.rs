//! The command line of the `sagittal` binary (clap derive): the paper's menu options as
//! subcommands, with one set of body, posture and choice options shared by all of them.
//!
//! Parsing only: turning these strings into model inputs, with the errors that name the field,
//! is [`inputs`]'s job.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

pub mod critical;
pub mod fields;
pub mod inputs;
pub mod motion;
pub mod opensim;
pub mod shard;
pub mod simulate;
pub mod validate;

#[derive(Debug, Parser)]
#[command(
    name = "sagittal",
    version,
    about = "Khalil & Ramadan (1988) sagittal lifting model: joint loads, L5/S1 compression and \
             the largest safe load",
    long_about = None,
    after_help = crate::error::EXIT_CODES_HELP
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Menu option 3: the stress on L5/S1 and every joint load in a static posture.
    Static(StaticArgs),
    /// Menu option 4 (and 2 with --dynamic): the largest load that keeps L5/S1 within the
    /// limit in a static posture, or at every instant of a motion.
    MaxLoad(MaxLoadArgs),
    /// Menu option 1: the stress on L5/S1 and every joint load along a lifting motion.
    Dynamic(DynamicArgs),
    /// Reproduce the paper's published results against the project's values.
    Reproduce(ReproduceArgs),
    /// The regression suite: compare the model with the golden files (exit 1 if a channel
    /// moved), or rewrite them with --update and print what changed.
    Golden(GoldenArgs),
    /// Compare two golden sets, golden files or JSON reports channel by channel; exit 1 if any
    /// channel moved beyond the tolerance.
    Diff(DiffArgs),
    /// Menu option 5: sweep every posture of a lifting range for the critical ones, the worst
    /// and the most favourable posture per band of grip height.
    Critical(critical::CriticalArgs),
    /// The joint loads measured by a rapier2d probe (inverse, replay or constraint) on the
    /// same body, posture or motion and load as `static` and `dynamic`, in their output shapes.
    Simulate(simulate::SimulateArgs),
    /// The cross-validation suite: the model against the rapier2d probes on the paper's
    /// cases and a seeded random sample, written as a report (json, md, html).
    Validate(validate::ValidateArgs),
    /// Merge the partial results of `critical --shard K/N` or `validate --shard K/N` (all N
    /// shards of one run) into what one unsharded run writes.
    Merge(MergeArgs),
    /// Which single input angle would make a static posture's largest safe load a target:
    /// for each of the six angles alone, the values (within the ranges of motion) that give
    /// it, or the nearest it comes. A reading offered, never applied.
    Explain(ExplainArgs),
}

/// Options of `explain`.
#[derive(Debug, Args)]
pub struct ExplainArgs {
    #[command(flatten)]
    pub body: BodyArgs,

    #[command(flatten)]
    pub choices: ChoiceArgs,

    #[command(flatten)]
    pub output: OutputArgs,

    /// The static posture θ1,θ2,θ8,θ5,θ6,θ7 (degrees).
    #[arg(long, value_name = "ANGLES", allow_hyphen_values = true)]
    pub posture: String,

    /// The largest safe load sought, N (lbf with --units us).
    #[arg(long, value_name = "FORCE", allow_hyphen_values = true)]
    pub target: String,
}

/// Options of `merge`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// The parts, one per shard, in any order.
    #[arg(required = true, value_name = "PART")]
    pub parts: Vec<PathBuf>,
    /// Where to write the merged result: a file for `critical`, a report directory for
    /// `validate` (as its --out).
    #[arg(long, value_name = "PATH")]
    pub out: PathBuf,
}

/// Options of `static` and `max-load`.
#[derive(Debug, Args)]
#[command(mut_arg("load", |a| a.help(
    "Weight held at the grip, N (lbf with --units us). Not with max-load, which solves it"
)))]
pub struct StaticArgs {
    #[command(flatten)]
    pub case: CaseArgs,

    /// The six input angles θ1,θ2,θ8,θ5,θ6,θ7 in degrees from the forward horizontal,
    /// counter-clockwise: lower leg, upper leg, trunk (hip→shoulder), upper arm, forearm,
    /// hand. Upright with arms hanging: 90,90,90,-90,-90,-90.
    #[arg(long, value_name = "ANGLES", allow_hyphen_values = true)]
    pub posture: String,

    /// Accept a posture outside the ranges of motion.
    #[arg(long)]
    pub allow_any_posture: bool,

    /// Write an SVG stick figure of the posture with the load (the paper's Fig. 4B).
    #[arg(long, value_name = "FILE")]
    pub figure: Option<PathBuf>,
}

/// Options of `max-load`.
#[derive(Debug, Args)]
#[command(mut_arg("load", |a| a.help("Rejected: max-load solves for the load").hide(true)))]
pub struct MaxLoadArgs {
    #[command(flatten)]
    pub case: CaseArgs,

    /// The static posture θ1,θ2,θ8,θ5,θ6,θ7 (degrees); not with --dynamic.
    #[arg(
        long,
        value_name = "ANGLES",
        allow_hyphen_values = true,
        required_unless_present = "dynamic",
        // A static posture has no motion: every motion option is refused with it.
        conflicts_with_all = ["dynamic", "from", "to", "motion", "duration", "mean_velocity", "samples", "step", "smoothing", "opensim_model", "opensim_fixed", "sto", "mot"]
    )]
    pub posture: Option<String>,

    /// Menu option 2: the largest load that keeps L5/S1 within the limit at every instant
    /// of the motion (the paper's rule: the motion's no-load kinematics, the load added).
    #[arg(long)]
    pub dynamic: bool,

    #[command(flatten)]
    pub motion: MotionArgs,

    #[command(flatten)]
    pub opensim_out: OpenSimOutputArgs,

    /// Accept postures outside the ranges of motion.
    #[arg(long)]
    pub allow_any_posture: bool,

    #[command(flatten)]
    pub dynamics: DynamicChoiceArgs,

    /// Write an SVG stick figure of the posture with the load (the paper's Fig. 4B); not with
    /// --dynamic, whose picture is --plot.
    #[arg(long, value_name = "FILE", conflicts_with = "dynamic")]
    pub figure: Option<PathBuf>,

    /// With --dynamic: write an SVG of the compression over the motion at the largest safe
    /// load, with the limit, and the stick figure at the printed instants (as `dynamic
    /// --plot`).
    #[arg(long, value_name = "FILE", requires = "dynamic")]
    pub plot: Option<PathBuf>,
}

/// Options of `dynamic`.
#[derive(Debug, Args)]
#[command(mut_arg("load", |a| a.help(
    "Weight held at the grip, N (lbf with --units us); its mass moves with the grip"
)))]
pub struct DynamicArgs {
    #[command(flatten)]
    pub case: CaseArgs,

    #[command(flatten)]
    pub motion: MotionArgs,

    #[command(flatten)]
    pub opensim_out: OpenSimOutputArgs,

    /// Accept postures outside the ranges of motion.
    #[arg(long)]
    pub allow_any_posture: bool,

    #[command(flatten)]
    pub dynamics: DynamicChoiceArgs,

    /// Write every instant as a CSV row (SI, degrees, deg/s, deg/s²).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,

    /// Write an SVG of the compression over time with the limit, and the stick figure at
    /// the sampled instants (a strobe of the motion, the paper's Fig. 4A).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
}

/// A lifting motion: a start and end posture with a duration or the trunk's mean velocity, or
/// sampled postures from a file; and the instants at which it is evaluated.
#[derive(Debug, Args, Clone, Default)]
pub struct MotionArgs {
    /// Start posture θ1,θ2,θ8,θ5,θ6,θ7 (degrees).
    #[arg(
        long,
        value_name = "ANGLES",
        allow_hyphen_values = true,
        requires = "to",
        conflicts_with = "motion"
    )]
    pub from: Option<String>,

    /// End posture θ1,θ2,θ8,θ5,θ6,θ7 (degrees).
    #[arg(
        long,
        value_name = "ANGLES",
        allow_hyphen_values = true,
        requires = "from"
    )]
    pub to: Option<String>,

    /// Movement time, s.
    #[arg(
        long,
        value_name = "SECONDS",
        allow_hyphen_values = true,
        conflicts_with = "mean_velocity"
    )]
    pub duration: Option<String>,

    /// The trunk's mean angular velocity, deg/s: the movement time is |Δθ8| / this.
    #[arg(long, value_name = "DEG_PER_S", allow_hyphen_values = true)]
    pub mean_velocity: Option<String>,

    /// Sampled postures: CSV with the header t,theta1,theta2,theta8,theta5,theta6,theta7
    /// (seconds, degrees), at constant increments or elapsed times; JSON, an array of
    /// objects with those keys; or an OpenSim motion (.mot/.sto, told by its header: the
    /// right side's sagittal coordinates, docs/opensim.md).
    #[arg(long, value_name = "FILE")]
    pub motion: Option<PathBuf>,

    /// Whose sign conventions an OpenSim motion follows: rajagopal2016 (knee flexion
    /// positive; the default) or gait2392 (knee flexion negative, as gait2354).
    #[arg(long, value_enum, value_name = "MODEL")]
    pub opensim_model: Option<OpenSimModelArg>,

    /// Constant values, degrees, for coordinates an OpenSim motion lacks (gait2392 has no
    /// arms): NAME=DEGREES[,NAME=DEGREES…], e.g. arm_flex_r=0,elbow_flex_r=0.
    #[arg(long, value_name = "COORDINATES", allow_hyphen_values = true)]
    pub opensim_fixed: Option<String>,

    /// How sampled postures become a motion: the Slote–Stone law from each angle's first to
    /// its last sample, or a cubic smoothing spline (measured data).
    #[arg(long, value_enum, default_value_t = MotionFitArg::SloteStone)]
    pub motion_fit: MotionFitArg,

    /// Smoothing parameter of the spline fit, 0 (a line) to 1 (interpolating); chosen by the
    /// fit when absent.
    #[arg(long, value_name = "P", allow_hyphen_values = true)]
    pub smoothing: Option<String>,

    /// Number of instants printed, evenly from start to end inclusive (default 5; with
    /// --motion, the file's own timestamps). The peak and the largest safe load are searched
    /// over the whole motion whatever this is.
    #[arg(
        long,
        value_name = "N",
        conflicts_with = "step",
        allow_hyphen_values = true
    )]
    pub samples: Option<String>,

    /// Time between printed instants, s (the end is always included).
    #[arg(long, value_name = "DT", allow_hyphen_values = true)]
    pub step: Option<String>,
}

/// OpenSim files of a motion's results, at the printed instants (docs/opensim.md).
#[derive(Debug, Args, Clone, Default)]
pub struct OpenSimOutputArgs {
    /// Write the joint forces and moments and the L5/S1 compression, shear and muscle force
    /// as an OpenSim storage file (inDegrees=no, SI): moments named and signed as OpenSim's
    /// inverse dynamics has them (hip_flexion_r_moment, …), the right side's half of the
    /// legs' and arms' joints.
    #[arg(long, value_name = "FILE")]
    pub sto: Option<PathBuf>,

    /// Write the motion as OpenSim coordinates (pelvis_tilt, hip_flexion_r, knee_angle_r, …,
    /// degrees; the foot flat) under --opensim-model's conventions.
    #[arg(long, value_name = "FILE")]
    pub mot: Option<PathBuf>,
}

impl OpenSimOutputArgs {
    /// Whether any OpenSim file is written (each follows `--opensim-model`'s knee sign).
    pub fn any(&self) -> bool {
        self.sto.is_some() || self.mot.is_some()
    }
}

/// The dynamic-mode choice.
#[derive(Debug, Args, Clone)]
pub struct DynamicChoiceArgs {
    /// newton-euler (the full chain) or literal (each centre of mass accelerated only about
    /// its own proximal joint, as the paper's equations read).
    #[arg(long, value_enum, default_value_t = FormulationArg::NewtonEuler)]
    pub formulation: FormulationArg,
}

/// The options every command of a case shares (`static`, `max-load`, `dynamic`, `critical`,
/// `simulate`): who lifts, what is held, the model's choices and how results are printed.
/// Each command says what the load means for it (`mut_arg` on its own struct).
#[derive(Debug, Args, Clone)]
pub struct CaseArgs {
    #[command(flatten)]
    pub body: BodyArgs,

    /// Weight held at the grip, N (lbf with --units us).
    #[arg(long, value_name = "FORCE", allow_hyphen_values = true)]
    pub load: Option<String>,

    #[command(flatten)]
    pub choices: ChoiceArgs,

    #[command(flatten)]
    pub niosh: NioshArgs,

    #[command(flatten)]
    pub output: OutputArgs,
}

/// The revised NIOSH lifting equation's task variables beyond the hands' positions, which the
/// posture or motion gives (Waters et al. 1993; NIOSH publication 94-110). The defaults, an
/// occasional lift with a good coupling, make FM = CM = 1: the recommended weight limit then
/// depends on the geometry alone.
#[derive(Debug, Args, Clone)]
pub struct NioshArgs {
    /// Lifts per minute, for the NIOSH equation's frequency multiplier (Table 5 of NIOSH
    /// 94-110): 0.2 or less is an occasional lift (FM 1.00 for a short duration).
    #[arg(
        long,
        value_name = "LIFTS_PER_MIN",
        default_value = "0.2",
        allow_hyphen_values = true
    )]
    pub frequency: String,

    /// How long lifting goes on, for the frequency multiplier: short (1 h or less, with as
    /// long a recovery), moderate (1 to 2 h, with 0.3 of it), long (2 to 8 h).
    #[arg(long, value_enum, default_value_t = WorkDurationArg::Short)]
    pub work_duration: WorkDurationArg,

    /// The hand-to-load coupling, for the coupling multiplier (Tables 6 and 7 of NIOSH
    /// 94-110): good (optimal handles or cut-outs), fair, poor.
    #[arg(long, value_enum, default_value_t = CouplingArg::Good)]
    pub coupling: CouplingArg,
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

    /// Which preset table --percentile reads (default nhanes-ii); not with --weight and
    /// --stature, which name no preset.
    #[arg(long, value_enum, conflicts_with_all = ["weight", "stature"])]
    pub anthropometry: Option<AnthropometryArg>,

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

/// docs/model.md's **choices**, by name; the defaults are docs/model.md's.
#[derive(Debug, Args, Clone)]
pub struct ChoiceArgs {
    /// How θ3 (pelvis) and θ4 (torso) follow from θ8, or (measured) come from an OpenSim
    /// motion's pelvis and lumbar coordinates.
    #[arg(long, value_enum, default_value_t = TrunkSplitArg::Rigid)]
    pub trunk_split: TrunkSplitArg,

    /// Keep Table 1's segment weights (about 98% of body weight) or scale them to it.
    #[arg(long, value_enum, default_value_t = MassResidualArg::Table)]
    pub mass_residual: MassResidualArg,

    /// Share of the head-neck-trunk weight on the pelvis: `dempster` (24.6%) or a fraction.
    #[arg(
        long,
        value_name = "SPLIT",
        default_value = "dempster",
        allow_hyphen_values = true
    )]
    pub trunk_mass_split: String,

    /// Radii of gyration: Winter's table or de Leva's (by sex).
    #[arg(long, value_enum, default_value_t = GyrationArg::Winter)]
    pub gyration: GyrationArg,

    /// Hip to L5/S1 as a fraction of stature (the torso takes the rest of 0.288).
    #[arg(
        long,
        value_name = "FRACTION",
        default_value = "0.05",
        allow_hyphen_values = true
    )]
    pub pelvis_length: String,

    /// Compression limit: chaffin (5670 N male, 3394 N female), niosh-action (3400 N),
    /// niosh-maximum (6400 N), or a force (N; lbf with --units us).
    #[arg(
        long,
        value_name = "LIMIT",
        default_value = "chaffin",
        allow_hyphen_values = true
    )]
    pub limit: String,

    /// L5/S1 shear limit (Gallagher & Marras 2012): occasional (1000 N), frequent (700 N,
    /// loading 100 or more times a day), none (the shear reported, not judged), or a force (N;
    /// lbf with --units us). Judged by the shear's magnitude.
    #[arg(
        long,
        value_name = "LIMIT",
        default_value = "occasional",
        allow_hyphen_values = true
    )]
    pub shear_limit: String,

    /// What decides the largest safe load: the compression against its limit (the paper's
    /// rule), or the compression and the shear, each against its limit. What limited it is
    /// printed.
    #[arg(long, value_enum, default_value_t = SafeLoadByArg::Compression)]
    pub safe_load_by: SafeLoadByArg,

    /// How the load is held: front (both hands, the grip at least 25 cm ahead of the ankle,
    /// the revised NIOSH equation's smallest horizontal distance) or sides (beside the legs:
    /// handles, a trap bar). A posture check, and a rule of the critical search.
    #[arg(long, value_enum, default_value_t = HoldArg::Front)]
    pub hold: HoldArg,

    /// How much compression the load must add for a posture to be a lift (a posture check,
    /// and a rule of the critical search): adds (dC/dW > 0, docs/model.md's rule) or carries
    /// (dC/dW ≥ 1: no part of the load's weight escapes the compression as shear or as
    /// tension along the torso). Default: adds under --hold front, carries under --hold sides.
    #[arg(long, value_enum)]
    pub load_rule: Option<LoadRuleArg>,

    /// A seeded fault switched on in the model (a name from `validate --faults`' list), so
    /// that the reproduce lines of a `validate --inject-fault` run reproduce it.
    #[arg(long, value_name = "FAULT", hide = true)]
    pub inject_fault: Option<String>,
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

/// The golden directory when none is named: the repository's.
pub const DEFAULT_GOLDEN_DIR: &str = "tests/golden";

#[derive(Debug, Args)]
pub struct GoldenArgs {
    /// Rewrite the golden files from the model as it is now (into a new directory too, when
    /// --dir names one).
    #[arg(long)]
    pub update: bool,
    /// The golden directory.
    #[arg(long, value_name = "DIR", default_value = DEFAULT_GOLDEN_DIR)]
    pub dir: PathBuf,
}

#[derive(Debug, Args)]
pub struct DiffArgs {
    /// The earlier file or directory.
    pub a: PathBuf,
    /// The later file or directory.
    pub b: PathBuf,
    /// Largest change accepted, relative to each channel's largest magnitude (at least 1).
    #[arg(
        long,
        value_name = "REL",
        default_value = "1e-9",
        allow_hyphen_values = true
    )]
    pub tolerance: String,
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
    /// Case study 1, Fig. 5: L5/S1 compression against trunk angle in a stoop lift with
    /// 300 N, static and dynamic at 25 and 40 deg/s, 50th-percentile male.
    Fig5 {
        /// Print JSON instead of the table.
        #[arg(long)]
        json: bool,
        /// Write the SVG plot of the three curves.
        #[arg(long, value_name = "FILE")]
        plot: Option<PathBuf>,
    },
    /// docs/results.md as Markdown: Table 3, Fig. 5 and `validate --faults` at its defaults
    /// (seed 1988), the page the repository keeps (regenerate it with
    /// `cargo run --release -- reproduce results > docs/results.md`).
    Results,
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
    /// θ3 and θ4 as an OpenSim motion measures them (its pelvis and lumbar coordinates).
    Measured,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum OpenSimModelArg {
    /// Rajagopal et al. 2016 and the models built on it: knee flexion positive.
    #[value(name = "rajagopal2016")]
    Rajagopal2016,
    /// gait2392 (and gait2354): knee flexion negative.
    #[value(name = "gait2392")]
    Gait2392,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SafeLoadByArg {
    /// The compression alone (the paper's rule).
    Compression,
    /// The compression and the shear's magnitude, each within its limit.
    CompressionAndShear,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum HoldArg {
    /// In front with both hands: the grip at least 25 cm ahead of the ankle.
    Front,
    /// Beside the legs (handles, a trap bar): no rule on the grip's distance.
    Sides,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum WorkDurationArg {
    /// One hour or less, followed by a recovery time at least as long.
    Short,
    /// More than one hour and at most two, with a recovery of at least 0.3 times it.
    Moderate,
    /// Two to eight hours, with the standard rest breaks.
    Long,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CouplingArg {
    /// Optimal handles or hand-hold cut-outs (or a loose object easily gripped).
    Good,
    /// Less than optimal handles or cut-outs, the fingers clamped at about 90°.
    Fair,
    /// A less than optimal container without handles, or a bulky load.
    Poor,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum LoadRuleArg {
    /// dC/dW > 0 at the load (docs/model.md's rule).
    Adds,
    /// dC/dW ≥ 1 at the load: the disc carries at least the load's weight.
    Carries,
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

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum MotionFitArg {
    #[default]
    SloteStone,
    Spline,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FormulationArg {
    NewtonEuler,
    Literal,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum UnitsArg {
    /// m, kg, N, N·m.
    Si,
    /// in, lb, lbf, ft·lbf.
    Us,
}
