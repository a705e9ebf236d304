//! The report of a static evaluation (menu options 3 and 4): the JSON document (`--json`,
//! always SI, degrees, snake_case; schema in docs/json.md) and the human printout the paper
//! lists in §2.3 — the configuration, joint positions, forces in X and Y, torques and the
//! L5/S1 compression, with the special messages.

use std::fmt::Write as _;

use sagittal_model::{Body, Joint, Kinematics, Limiter, Link, MaxLoad, Posture, Vec2, L5S1};
use serde::Serialize;

use crate::render::case::{
    limited_by_text, shear_limit_text, BodyJson, CaseHeader, ChoicesJson, InstantFigures,
};
use crate::render::niosh::{NioshFigures, NioshJson};
use crate::units::Units;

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

/// The verdict on the compression of an instant for a printout: within or over the limit, and
/// said with the note where the disc is in tension.
pub fn compression_verdict(e: &InstantFigures) -> &'static str {
    match (e.l5s1.within_limit, e.outside.disc_in_tension) {
        (_, true) => "below the limit, but the disc is in tension (see the note)",
        (true, false) => "within the limit",
        (false, false) => "OVER THE LIMIT",
    }
}

/// The verdict on the shear for a printout.
pub fn shear_verdict(l: &L5S1) -> &'static str {
    match l.shear_within_limit {
        Some(true) => "within the shear limit",
        Some(false) => "OVER THE SHEAR LIMIT",
        None => "not judged",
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
        for failure in crate::render::critical::check_failures(&self.figures.verdict) {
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

    /// The human printout, in `units`.
    pub fn to_text(&self, units: Units) -> String {
        let body = self.header.body;
        let e = &self.figures;
        let k = &e.kinematics;
        let (len, mass, force, moment, inertia) = (
            units.length(),
            units.mass(),
            units.force(),
            units.moment(),
            units.inertia(),
        );
        let mut s = String::new();
        let title = match self.header.command {
            "max-load" => "largest safe load for a static posture (menu option 4)",
            _ => "stress on L5/S1 in a static posture (menu option 3)",
        };
        let _ = writeln!(s, "sagittal — Khalil & Ramadan (1988), {title}");
        s.push_str(&self.header.lines(units, e.l5s1.limit));
        let p = &self.posture;
        let _ = writeln!(
            s,
            "Posture (deg): θ1 {} θ2 {} θ8 {} θ5 {} θ6 {} θ7 {}  →  θ3 {:.2} θ4 {:.2}",
            p.theta1,
            p.theta2,
            p.theta8,
            p.theta5,
            p.theta6,
            p.theta7,
            self.link_angles[Link::Pelvis.index()],
            self.link_angles[Link::Torso.index()]
        );
        let _ = writeln!(
            s,
            "Load: {:.1} {} at the grip, {:.3} {} above the floor ({:.3}, {:.3}) {} from the ankle",
            force.to_user(e.load),
            force.symbol,
            len.to_user(e.grip_height),
            len.symbol,
            len.to_user(k.grip.x),
            len.to_user(k.grip.y),
            len.symbol
        );
        let _ = writeln!(s);
        let _ = writeln!(
            s,
            "{:<10} {:>8} {:>9} {:>9} {:>11} {:>9} {:>9}",
            "link",
            "angle",
            format!("L ({})", len.symbol),
            format!("m ({})", mass.symbol),
            format!("I ({})", inertia.symbol),
            format!("CoM x"),
            format!("CoM y")
        );
        for link in Link::ALL {
            let i = link.index();
            let seg = &body.segments[i];
            let _ = writeln!(
                s,
                "{:<10} {:>8.2} {:>9.4} {:>9.3} {:>11.5} {:>9.4} {:>9.4}",
                link.label(),
                self.link_angles[i],
                len.to_user(seg.length),
                mass.to_user(seg.mass),
                inertia.to_user(seg.inertia),
                len.to_user(k.com[i].x),
                len.to_user(k.com[i].y)
            );
        }
        let _ = writeln!(s);
        let _ = writeln!(
            s,
            "{:<10} {:>9} {:>9} {:>10} {:>10} {:>11}",
            "joint",
            format!("x ({})", len.symbol),
            format!("y ({})", len.symbol),
            format!("Fx ({})", force.symbol),
            format!("Fy ({})", force.symbol),
            format!("M ({})", moment.symbol)
        );
        for joint in Joint::ALL {
            let j = joint.index();
            let pos = k.joint(j);
            let _ = writeln!(
                s,
                "{:<10} {:>9.4} {:>9.4} {:>10.1} {:>10.1} {:>11.2}",
                joint.label(),
                len.to_user(pos.x),
                len.to_user(pos.y),
                force.to_user(e.loads.force[j].x),
                force.to_user(e.loads.force[j].y),
                moment.to_user(e.loads.moment[j])
            );
        }
        let l = &e.l5s1;
        let _ = writeln!(s);
        let _ = writeln!(
            s,
            "L5/S1: moment {:.2} {}, erector spinae {:.1} {}, compression {:.1} {}, shear {:.1} {}",
            moment.to_user(l.moment),
            moment.symbol,
            force.to_user(l.muscle_force),
            force.symbol,
            force.to_user(l.compression),
            force.symbol,
            force.to_user(l.shear),
            force.symbol
        );
        let _ = writeln!(
            s,
            "Limit {:.0} {}: {}",
            force.to_user(l.limit),
            force.symbol,
            compression_verdict(e)
        );
        let _ = writeln!(
            s,
            "Shear limit {}: {}",
            shear_limit_text(
                self.header.options.shear_limit,
                self.header.shear_limit,
                units
            ),
            shear_verdict(l)
        );
        if let Some(m) = self.max_load {
            let text = match m {
                MaxLoad::Largest(w) => format!("{:.1} {}", force.to_user(w), force.symbol),
                MaxLoad::Unlimited => "unlimited".into(),
                MaxLoad::NoneSafe => "none (no load is safe)".into(),
            };
            let _ = writeln!(
                s,
                "Largest safe load: {text}{} (safe load by {})",
                limited_by_text(self.max_load_limited_by),
                self.header.options.safe_load_by.name()
            );
        }
        s.push_str(&self.niosh.lines(units));
        for msg in self.messages(units) {
            let _ = writeln!(s, "note: {msg}");
        }
        sagittal_validation::number::without_negative_zeros(&s)
    }
}
