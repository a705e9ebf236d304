//! What a static evaluation (menu options 3 and 4) says: the case as computed
//! ([`crate::cases::static_case`]), its JSON document (`static --json`, `max-load --json`:
//! always SI, degrees, snake_case; schema in docs/json.md) and its special messages of §2.3,
//! the same for the application and the Python package. The printout is the application's.

use sagittal_model::{Body, Joint, Kinematics, Limiter, Link, MaxLoad, Posture, Vec2};
use serde::Serialize;

use crate::units::Units;
use crate::views::case::{limit_notes, BodyJson, CaseHeader, ChoicesJson, InstantFigures};
use crate::views::niosh::{NioshFigures, NioshJson};

/// The JSON schema identifier; bumped when a field changes meaning.
pub const SCHEMA: &str = "sagittal/static/1";

/// Everything one static run produced, ready to be printed either way.
pub struct StaticCase<'a> {
    pub header: CaseHeader<'a>,
    pub posture: Posture,
    /// Link angles, degrees, chain order.
    pub link_angles: [f64; 8],
    /// The model's evaluation of the posture, or a probe's loads in it.
    pub figures: InstantFigures,
    /// Present for `max-load`.
    pub max_load: Option<MaxLoad>,
    pub min_safe_load: Option<f64>,
    /// What limits the largest safe load (`max-load`).
    pub max_load_limited_by: Option<Limiter>,
    /// The revised NIOSH lifting equation at the posture (the origin; D unknown).
    pub niosh: NioshFigures,
}

#[derive(Debug, Serialize)]
pub struct StaticReport {
    pub schema: &'static str,
    pub command: &'static str,
    pub body: BodyJson,
    pub choices: ChoicesJson,
    pub posture: PostureJson,
    pub links: Vec<LinkJson>,
    pub joints: Vec<JointJson>,
    pub load: LoadJson,
    pub l5s1: L5S1Json,
    /// m above the floor.
    pub grip_height: f64,
    /// docs/model.md's critical-posture rules for this posture (default clearance pairs).
    pub posture_checks: sagittal_model::critical::checks::PostureChecks,
    #[serde(flatten)]
    pub max_load: Option<MaxLoadJson>,
    /// The revised NIOSH lifting equation with the hands where this posture has them, as the
    /// origin of a lift of unknown travel (DM = 1).
    pub niosh: NioshJson,
    pub messages: Vec<String>,
}

#[derive(Debug, Serialize)]
pub struct PostureJson {
    /// The six input angles, degrees.
    #[serde(flatten)]
    pub input: Posture,
    /// Derived: pelvis and torso angles.
    pub theta3: f64,
    pub theta4: f64,
}

#[derive(Debug, Serialize)]
pub struct LinkJson {
    pub name: &'static str,
    /// degrees
    pub angle: f64,
    /// m
    pub length: f64,
    /// kg
    pub mass: f64,
    /// kg·m² about the link's own centre of mass.
    pub inertia: f64,
    pub proximal: [f64; 2],
    pub distal: [f64; 2],
    pub com: [f64; 2],
}

#[derive(Debug, Serialize)]
pub struct JointJson {
    pub name: &'static str,
    pub position: [f64; 2],
    /// N: force of the proximal segment on everything distal, world x.
    pub fx: f64,
    /// N, world y.
    pub fy: f64,
    /// N·m, counter-clockwise positive, about the joint centre.
    pub moment: f64,
}

#[derive(Debug, Serialize)]
pub struct LoadJson {
    /// N: the weight held.
    pub force: f64,
    /// The grip point, m.
    pub point: [f64; 2],
}

#[derive(Debug, Serialize)]
pub struct L5S1Json {
    /// N
    pub compression: f64,
    /// N
    pub muscle_force: f64,
    /// N
    pub shear: f64,
    /// N
    pub limit: f64,
    /// The compression at most the limit. Read with `disc_in_tension`: a compression below
    /// zero is "within" only in arithmetic (docs/model.md, "What a result must say").
    pub within_limit: bool,
    /// The compression below zero: the disc would be in tension, which the compression rule
    /// does not describe (a `messages` entry says so too).
    pub disc_in_tension: bool,
    /// N·m, positive extensor.
    pub moment: f64,
    pub flexor_moment: bool,
    /// N; null where the shear is not judged (`--shear-limit none`).
    pub shear_limit: Option<f64>,
    /// |shear| at most the shear limit; null where it is not judged.
    pub shear_within_limit: Option<bool>,
}

#[derive(Debug, Serialize)]
pub struct MaxLoadJson {
    /// N; null where no load is safe or every load is (see `max_load_status`).
    pub max_load: Option<f64>,
    /// `limited`, `unlimited` or `none`.
    pub max_load_status: &'static str,
    /// N; the lightest safe load where it is above zero (the body alone is over the limit).
    pub min_safe_load: Option<f64>,
    /// `compression` or `shear`: the limit that bounds the safe loads (null when every load
    /// is safe).
    pub max_load_limited_by: Option<&'static str>,
}

pub fn xy(v: Vec2) -> [f64; 2] {
    [v.x, v.y]
}

/// The seven joints' positions and loads of an instant.
pub fn joints_json(e: &InstantFigures) -> Vec<JointJson> {
    Joint::ALL
        .iter()
        .map(|&joint| {
            let j = joint.index();
            JointJson {
                name: joint.name(),
                position: xy(e.kinematics.joint(j)),
                fx: e.loads.force[j].x,
                fy: e.loads.force[j].y,
                moment: e.loads.moment[j],
            }
        })
        .collect()
}

/// The eight links: their angles (degrees, chain order), segment parameters and geometry.
pub fn links_json(body: &Body, link_angles: &[f64; 8], k: &Kinematics) -> Vec<LinkJson> {
    Link::ALL
        .iter()
        .map(|&link| {
            let i = link.index();
            let s = &body.segments[i];
            LinkJson {
                name: link.name(),
                angle: link_angles[i],
                length: s.length,
                mass: s.mass,
                inertia: s.inertia,
                proximal: xy(k.proximal[i]),
                distal: xy(k.distal()[i]),
                com: xy(k.com[i]),
            }
        })
        .collect()
}

/// The load held and its grip point.
pub fn load_json(e: &InstantFigures) -> LoadJson {
    LoadJson {
        force: e.load,
        point: xy(e.kinematics.grip),
    }
}

impl L5S1Json {
    /// An instant's L5/S1 figures, with what the command found of them (the disc in tension).
    pub fn of(e: &InstantFigures) -> Self {
        let l = &e.l5s1;
        L5S1Json {
            compression: l.compression,
            muscle_force: l.muscle_force,
            shear: l.shear,
            limit: l.limit,
            within_limit: l.within_limit,
            disc_in_tension: e.outside.disc_in_tension,
            moment: l.moment,
            flexor_moment: l.flexor_moment,
            shear_limit: l.shear_limit,
            shear_within_limit: l.shear_within_limit,
        }
    }
}

impl MaxLoadJson {
    pub fn new(m: MaxLoad, min_safe_load: Option<f64>, limited_by: Option<Limiter>) -> Self {
        MaxLoadJson {
            max_load: match m {
                MaxLoad::Largest(w) => Some(w),
                _ => None,
            },
            max_load_status: match m {
                MaxLoad::Largest(_) => "limited",
                MaxLoad::Unlimited => "unlimited",
                MaxLoad::NoneSafe => "none",
            },
            min_safe_load,
            max_load_limited_by: limited_by.map(Limiter::name),
        }
    }
}

impl StaticCase<'_> {
    /// The special messages of §2.3.
    pub fn messages(&self, units: Units) -> Vec<String> {
        let l = &self.figures.l5s1;
        let f = units.force();
        let m = units.moment();
        let mut out = Vec::new();
        if !l.within_limit {
            out.push(format!(
                "OVER THE LIMIT: L5/S1 compression {:.0} {} exceeds the limit {:.0} {}",
                f.to_user(l.compression),
                f.symbol,
                f.to_user(l.limit),
                f.symbol
            ));
        }
        out.extend(limit_notes(&self.figures, units));
        if l.flexor_moment {
            out.push(format!(
                "the L5/S1 moment is flexor ({:.1} {}): the erector spinae are taken as slack",
                m.to_user(l.moment),
                m.symbol
            ));
        }
        match self.max_load {
            Some(MaxLoad::NoneSafe) => {
                out.push("no load is safe: the body alone is over the limit in this posture".into())
            }
            Some(MaxLoad::Unlimited) => out.push(
                "every load is safe: the load does not raise the compression in this posture"
                    .into(),
            ),
            _ => {}
        }
        if let Some(lo) = self.min_safe_load {
            out.push(format!(
                "loads below {:.1} {} are over the limit: the body alone exceeds it",
                f.to_user(lo),
                f.symbol
            ));
        }
        for failure in crate::views::case::check_failures(&self.figures.verdict) {
            out.push(format!("posture check failed: {failure}"));
        }
        out
    }

    pub fn to_json(&self) -> StaticReport {
        let body = self.header.body;
        let e = &self.figures;
        StaticReport {
            schema: SCHEMA,
            command: self.header.command,
            body: self.header.body_json(),
            choices: self.header.choices_json(),
            posture: PostureJson {
                input: self.posture,
                theta3: self.link_angles[Link::Pelvis.index()],
                theta4: self.link_angles[Link::Torso.index()],
            },
            links: links_json(body, &self.link_angles, &e.kinematics),
            joints: joints_json(e),
            load: load_json(e),
            l5s1: L5S1Json::of(e),
            grip_height: e.grip_height,
            posture_checks: e.verdict.checks,
            max_load: self
                .max_load
                .map(|m| MaxLoadJson::new(m, self.min_safe_load, self.max_load_limited_by)),
            niosh: self.niosh.to_json(),
            messages: self.messages(Units::Si),
        }
    }
}
