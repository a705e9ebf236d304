//! The cases of the menu options computed into the views their reports render
//! ([`crate::views`]): the header with the body's segment mass, each instant's figures with
//! the grip's height above the floor and the posture checks of docs/model.md ("Critical
//! postures"), the revised NIOSH lifting equation of the lift (`sagittal_model::niosh`), and
//! a whole static case ([`static_case`]) — so that rendering only formats, and the
//! application and the Python package compute a case alike. The checks are the model's rules
//! on the model's evaluation of the posture (whoever measured the loads: `simulate` prints a
//! probe's), under the default clearance pairs and the user's hold and load rule.

use sagittal_model::critical::checks::posture_checks;
use sagittal_model::critical::range::height_above_floor;
use sagittal_model::critical::{ClearancePairs, LoadChoices, PostureChecks};
use sagittal_model::evaluation::evaluate;
use sagittal_model::evaluation::resolve_posture;
use sagittal_model::motion_analysis::DynamicAnalysis;
use sagittal_model::niosh::{assess, SagittalLift, Task};
use sagittal_model::posture::range_of_motion_violation;
use sagittal_model::{
    evaluate_static, Body, Evaluation, JointLoads, Kinematics, LinkMotion, MaxLoad, ModelError,
    Motion, Options, Posture, Vec2, L5S1,
};

use crate::views::case::{CaseHeader, InstantFigures, MotionRow, OutsideTheModel, PostureVerdict};
use crate::views::niosh::NioshFigures;
use crate::views::static_case::StaticCase;

/// The opening of a case report.
pub fn header<'a>(
    command: &'static str,
    body: &'a Body,
    options: &'a Options,
    pelvis_fraction: f64,
    load_choices: LoadChoices,
) -> CaseHeader<'a> {
    CaseHeader {
        command,
        body,
        options,
        pelvis_fraction,
        segment_mass: body.segment_mass(),
        load_choices,
        shear_limit: options.shear_limit.newtons(),
    }
}

/// The posture checks of the model's evaluation `e` of a posture with these link angles
/// (degrees) and trunk angle θ8.
pub fn checks(
    body: &Body,
    e: &Evaluation,
    link_angles: &[f64; 8],
    theta8: f64,
    choices: LoadChoices,
) -> PostureChecks {
    posture_checks(
        body,
        e,
        link_angles,
        theta8,
        ClearancePairs::default(),
        choices,
    )
}

/// One instant's figures: `kinematics` of `body` with `load` newtons at the grip, the joint
/// loads and L5/S1 figures (the model's or a probe's), and the posture's `checks` with the
/// first joint outside its range at these link angles (degrees) and trunk angle θ8.
#[allow(clippy::too_many_arguments)]
pub fn figures(
    body: &Body,
    kinematics: Kinematics,
    load: f64,
    loads: JointLoads,
    l5s1: L5S1,
    checks: PostureChecks,
    link_angles: &[f64; 8],
    theta8: f64,
) -> InstantFigures {
    InstantFigures {
        grip_height: height_above_floor(kinematics.grip.y, body.anthropometry.ankle_height),
        verdict: PostureVerdict {
            checks,
            outside_range: range_of_motion_violation(link_angles, theta8),
        },
        outside: OutsideTheModel {
            disc_in_tension: l5s1.disc_in_tension(),
            feet_pulled_down: loads.pulls_feet_down(),
            ankle_vertical_force: loads.ankle_vertical_force(),
        },
        kinematics,
        load,
        loads,
        l5s1,
    }
}

/// The model's evaluation of an instant as its figures.
pub fn evaluated(
    body: &Body,
    e: &Evaluation,
    link_angles: &[f64; 8],
    theta8: f64,
    choices: LoadChoices,
) -> InstantFigures {
    figures(
        body,
        e.kinematics,
        e.load,
        e.loads,
        e.l5s1,
        checks(body, e, link_angles, theta8, choices),
        link_angles,
        theta8,
    )
}

/// The rows of the model's analysis of `motion`, one per printed instant, each judged at its
/// link angles and the motion's trunk angle then.
pub fn motion_rows(
    body: &Body,
    motion: &Motion,
    analysis: &DynamicAnalysis,
    choices: LoadChoices,
) -> Vec<MotionRow> {
    analysis
        .instants
        .iter()
        .map(|i| MotionRow {
            t: i.t,
            motion: i.motion,
            figures: evaluated(
                body,
                &i.evaluation,
                &i.motion.angle.map(f64::to_degrees),
                motion.posture_at(i.t).theta8,
                choices,
            ),
        })
        .collect()
}

/// The posture checks of a motion's link states (a probe's instants) on the model's
/// evaluation of them with `load` in the hands.
pub fn checks_of_states(
    body: &Body,
    motion: &Motion,
    states: &[(f64, LinkMotion)],
    load: f64,
    options: &Options,
    choices: LoadChoices,
) -> Vec<PostureChecks> {
    states
        .iter()
        .map(|(t, m)| {
            let e = evaluate(body, m, load, options, Vec2::zeros());
            let angles = m.angle.map(f64::to_degrees);
            checks(body, &e, &angles, motion.posture_at(*t).theta8, choices)
        })
        .collect()
}

/// The grip of `k` as the NIOSH equation takes it: x ahead of the ankle, height above the
/// floor, m.
fn grip(body: &Body, k: &Kinematics) -> (f64, f64) {
    (
        k.grip.x,
        height_above_floor(k.grip.y, body.anthropometry.ankle_height),
    )
}

/// The NIOSH equation of a lift with the hands at `origin` (and at `destination`, where the
/// lift has one), `load` N in them; `travel` m where D is known otherwise than from the two
/// ends (a critical search's range, the `&str` saying so).
pub fn niosh(
    body: &Body,
    task: &Task,
    origin: &Kinematics,
    destination: Option<&Kinematics>,
    travel: Option<(f64, &'static str)>,
    load: f64,
) -> Result<NioshFigures, ModelError> {
    let assessment = assess(
        &SagittalLift {
            origin: grip(body, origin),
            destination: destination.map(|k| grip(body, k)),
            travel: travel.map(|(t, _)| t),
        },
        task,
        load,
    )?;
    Ok(NioshFigures {
        task: *task,
        assessment,
        travel_from: travel.map_or("origin to destination", |(_, from)| from),
    })
}

/// The NIOSH equation of a motion: its start the origin, its end the destination (the model's
/// geometry of the two postures), `load` N in the hands.
pub fn niosh_of_motion(
    body: &Body,
    task: &Task,
    motion: &Motion,
    options: &Options,
    load: f64,
) -> Result<NioshFigures, ModelError> {
    let l = &body.anthropometry.lengths;
    let at = |t: f64| {
        let m = motion.link_motion(t, options.trunk_split, l.pelvis, l.torso);
        Kinematics::at_rest(body, &m, Vec2::zeros(), options.formulation)
    };
    let start = motion.start_time();
    let (origin, destination) = (at(start), at(start + motion.duration()));
    niosh(body, task, &origin, Some(&destination), None, load)
}

/// What a static case is asked: menu option 3 (`static`: the posture with `load` in the
/// hands) or 4 (`max-load`: with the largest safe load in them), with the body, the model's
/// choices and the NIOSH task.
#[derive(Debug, Clone, Copy)]
pub struct StaticRequest<'a> {
    /// `static` or `max-load`: the case's command, and whether to solve the safe load.
    pub command: StaticCommand,
    pub body: &'a Body,
    pub options: &'a Options,
    pub posture: Posture,
    /// N in the hands (`static`; `max-load` evaluates its own).
    pub load: f64,
    /// The pelvis length, a fraction of stature (for the header).
    pub pelvis_fraction: f64,
    pub load_choices: LoadChoices,
    pub task: Task,
}

/// Which static menu option a case is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StaticCommand {
    /// Menu option 3: the stress on L5/S1 in a posture with a given load.
    Static,
    /// Menu option 4: the largest safe load in a posture, the joint loads with it in the
    /// hands (or with the smallest safe load above zero where no upper bound is).
    MaxLoad,
}

impl StaticCommand {
    /// The command's name, as the CLI spells it and the JSON document's `command` says.
    pub fn name(self) -> &'static str {
        match self {
            StaticCommand::Static => "static",
            StaticCommand::MaxLoad => "max-load",
        }
    }
}

/// A static case computed: the posture resolved into link angles, evaluated (with the largest
/// safe load in the hands for `max-load`), its checks and its NIOSH equation.
pub fn static_case<'a>(r: &StaticRequest<'a>) -> Result<StaticCase<'a>, ModelError> {
    let (body, options) = (r.body, r.options);
    let link_angles = resolve_posture(body, &r.posture, options)?;
    let given = evaluate_static(body, &r.posture, r.load, options)?;
    let (evaluation, max_load, min_safe_load, limited_by) = match r.command {
        StaticCommand::Static => (given, None, None, None),
        StaticCommand::MaxLoad => {
            let by = given.safe_loads_by(options.safe_load_by);
            let safe = by.interval;
            let max = safe.max_load();
            let at = match max {
                MaxLoad::Largest(w) => w,
                _ => safe.smallest_above_zero().unwrap_or(0.0),
            };
            (
                evaluate_static(body, &r.posture, at, options)?,
                Some(max),
                safe.smallest_above_zero(),
                by.limited_by,
            )
        }
    };
    let niosh = niosh(
        body,
        &r.task,
        &evaluation.kinematics,
        None,
        None,
        evaluation.load,
    )?;
    Ok(StaticCase {
        header: header(
            r.command.name(),
            body,
            options,
            r.pelvis_fraction,
            r.load_choices,
        ),
        posture: r.posture,
        link_angles,
        figures: evaluated(
            body,
            &evaluation,
            &link_angles,
            r.posture.theta8,
            r.load_choices,
        ),
        max_load,
        min_safe_load,
        max_load_limited_by: limited_by,
        niosh,
    })
}
