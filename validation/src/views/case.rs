//! The view types the case reports (static, dynamic, simulate) render from, built by
//! [`crate::cases`] from either the model's results or a probe's: the header every report opens with
//! (the command, the body and the choices), and one instant's figures (the posture's geometry,
//! the joint loads, the L5/S1 stress, the grip's height and the posture checks). A probe has
//! no split of the L5/S1 load by source and no safe-load interval — it need not pretend to:
//! these types hold only what a report shows, every figure computed before rendering. Also
//! the notes of an instant where the model stops describing the body ([`LimitNote`]) and the
//! failed checks in words ([`check_failures`]), which the JSON documents carry as messages.

use sagittal_model::anthropometry::Source;
use sagittal_model::critical::checks::PostureChecks;
use sagittal_model::critical::LoadChoices;
use sagittal_model::posture::JointRange;
use sagittal_model::{Body, JointLoads, Kinematics, LinkMotion, Options, L5S1};
use serde::Serialize;

use crate::units::Units;

/// The command, the body and the choices: the opening of every case report.
#[derive(Debug, Clone, Copy)]
pub struct CaseHeader<'a> {
    pub command: &'static str,
    pub body: &'a Body,
    pub options: &'a Options,
    /// The pelvis length, a fraction of stature.
    pub pelvis_fraction: f64,
    /// kg: the eight links together.
    pub segment_mass: f64,
    /// How the load is held and what it must add (the posture checks' load rules).
    pub load_choices: LoadChoices,
    /// The shear limit in force, N (`None`: not judged).
    pub shear_limit: Option<f64>,
}

#[derive(Debug, Serialize)]
pub struct BodyJson {
    pub sex: &'static str,
    /// kg
    pub mass: f64,
    /// m
    pub stature: f64,
    /// `preset` or `weight-and-stature`.
    pub source: &'static str,
    pub percentile: Option<u8>,
    pub lengths_measured: bool,
    /// m
    pub foot_length: f64,
    /// m
    pub ankle_height: f64,
    /// kg: the eight links together.
    pub segment_mass: f64,
}

#[derive(Debug, Serialize)]
pub struct ChoicesJson {
    pub anthropometry: &'static str,
    pub trunk_split: &'static str,
    pub mass_residual: &'static str,
    pub trunk_mass_split: String,
    pub gyration: &'static str,
    /// Fraction of stature, hip to L5/S1 (used where lengths come from stature).
    pub pelvis_length: f64,
    pub formulation: &'static str,
    pub limit: String,
    /// `occasional`, `frequent`, `none` or newtons.
    pub shear_limit: String,
    /// `compression` or `compression-and-shear`.
    pub safe_load_by: &'static str,
    /// `front` or `sides`.
    pub hold: &'static str,
    /// `adds` or `carries`.
    pub load_rule: &'static str,
}

impl CaseHeader<'_> {
    pub fn body_json(&self) -> BodyJson {
        let body = self.body;
        let a = &body.anthropometry;
        let (source, percentile) = match a.source {
            Source::Preset { percentile, .. } => ("preset", Some(percentile.value())),
            Source::WeightAndStature => ("weight-and-stature", None),
        };
        BodyJson {
            sex: a.sex.name(),
            mass: a.mass,
            stature: a.stature,
            source,
            percentile,
            lengths_measured: a.measured_lengths,
            foot_length: a.foot_length,
            ankle_height: a.ankle_height,
            segment_mass: self.segment_mass,
        }
    }

    pub fn choices_json(&self) -> ChoicesJson {
        let body = self.body;
        let set = match body.anthropometry.source {
            Source::Preset { set, .. } => set,
            Source::WeightAndStature => Default::default(),
        };
        ChoicesJson {
            anthropometry: set.name(),
            trunk_split: self.options.trunk_split.name(),
            mass_residual: body.choices.mass_residual.name(),
            trunk_mass_split: body.choices.trunk_mass_split.name(),
            gyration: body.choices.gyration.name(),
            pelvis_length: self.pelvis_fraction,
            formulation: self.options.formulation.name(),
            limit: self.options.limit.name(),
            shear_limit: self.options.shear_limit.name(),
            safe_load_by: self.options.safe_load_by.name(),
            hold: self.load_choices.hold.name(),
            load_rule: self.load_choices.load_rule.name(),
        }
    }
}

/// docs/model.md's critical-posture rules for one posture (or one instant of a motion, taken
/// as a posture) under the default clearance pairs, as the command judged them.
#[derive(Debug, Clone, Copy)]
pub struct PostureVerdict {
    pub checks: PostureChecks,
    /// The first joint outside its range of motion and its angle (degrees), where one is.
    pub outside_range: Option<(JointRange, f64)>,
}

/// One instant as a report shows it: the model's geometry of the posture, the load in the
/// hands, the joint loads and the L5/S1 figures — all the model's, or (in `simulate`) the
/// loads and L5/S1 figures a probe measured — with the grip's height and the posture's checks.
#[derive(Debug, Clone, Copy)]
pub struct InstantFigures {
    pub kinematics: Kinematics,
    /// The load in the hands, N.
    pub load: f64,
    pub loads: JointLoads,
    pub l5s1: L5S1,
    /// m above the floor.
    pub grip_height: f64,
    pub verdict: PostureVerdict,
    /// Where the model stops describing the body at this instant.
    pub outside: OutsideTheModel,
}

/// Where the model's rules stop describing the body at an instant (docs/model.md, "What a
/// result must say"), as the command found it from the instant's figures (the model's, or a
/// probe's in `simulate`).
#[derive(Debug, Clone, Copy)]
pub struct OutsideTheModel {
    /// The compression is below zero: the disc would be in tension.
    pub disc_in_tension: bool,
    /// The vertical force at the ankle is below zero: the body would leave the floor.
    pub feet_pulled_down: bool,
    /// That force, N.
    pub ankle_vertical_force: f64,
}

/// One printed instant of a motion: its time, the link states, and its figures.
#[derive(Debug, Clone, Copy)]
pub struct MotionRow {
    /// s
    pub t: f64,
    pub motion: LinkMotion,
    pub figures: InstantFigures,
}

/// What a report notes of an instant where the model stops describing the body or the shear
/// is over its limit (docs/model.md, "What a result must say").
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LimitNote {
    /// The compression is below zero.
    DiscInTension,
    /// The vertical force at the ankle is below zero.
    FeetPulledDown,
    /// The shear's magnitude is over its limit.
    ShearOverLimit,
}

impl LimitNote {
    pub const ALL: [LimitNote; 3] = [
        LimitNote::DiscInTension,
        LimitNote::FeetPulledDown,
        LimitNote::ShearOverLimit,
    ];

    /// Whether the note applies to an instant.
    pub fn applies(self, e: &InstantFigures) -> bool {
        match self {
            LimitNote::DiscInTension => e.outside.disc_in_tension,
            LimitNote::FeetPulledDown => e.outside.feet_pulled_down,
            LimitNote::ShearOverLimit => e.l5s1.shear_within_limit == Some(false),
        }
    }

    /// The figure the note is about at an instant, N.
    pub fn figure(self, e: &InstantFigures) -> f64 {
        match self {
            LimitNote::DiscInTension => e.l5s1.compression,
            LimitNote::FeetPulledDown => e.outside.ankle_vertical_force,
            LimitNote::ShearOverLimit => e.l5s1.shear,
        }
    }

    /// What the figure is, for a note.
    pub fn quantity(self) -> &'static str {
        match self {
            LimitNote::DiscInTension => "L5/S1 compression",
            LimitNote::FeetPulledDown => "vertical force at the ankle",
            LimitNote::ShearOverLimit => "L5/S1 shear",
        }
    }

    /// What it means.
    pub fn meaning(self) -> &'static str {
        match self {
            LimitNote::DiscInTension => {
                "below zero: the disc would be in tension, which the compression rule does not \
                 describe (it is not within the limit in any sense the limit means)"
            }
            LimitNote::FeetPulledDown => {
                "below zero: the floor would have to pull the body down; as given, the body \
                 would leave the floor"
            }
            LimitNote::ShearOverLimit => "OVER THE SHEAR LIMIT in magnitude",
        }
    }
}

/// The notes of one instant (a static posture's), each with its figure.
pub fn limit_notes(e: &InstantFigures, units: Units) -> Vec<String> {
    let f = units.force();
    LimitNote::ALL
        .into_iter()
        .filter(|n| n.applies(e))
        .map(|n| {
            let limit = match n {
                LimitNote::ShearOverLimit => format!(
                    " (the shear limit {:.0} {})",
                    f.to_user(e.l5s1.shear_limit.unwrap_or_default()),
                    f.symbol
                ),
                _ => String::new(),
            };
            format!(
                "the {} is {:.1} {}, {}{limit}",
                n.quantity(),
                f.to_user(n.figure(e)),
                f.symbol,
                n.meaning()
            )
        })
        .collect()
}

/// What a failed check says in a printout's `note:` line; a range of motion names the first
/// joint outside its range (only a posture allowed outside them reaches a report).
pub fn check_failures(v: &PostureVerdict) -> Vec<String> {
    let mut out: Vec<String> = v.checks.failures().into_iter().map(String::from).collect();
    if let (false, Some((r, a))) = (v.checks.within_rom, v.outside_range) {
        out[0] = format!(
            "outside a range of motion: {} angle {} = {a:.2}° (range {}° to {}°)",
            r.joint, r.definition, r.min, r.max
        );
    }
    out
}
