//! The human printout of a static evaluation (menu options 3 and 4) as the paper lists it in
//! §2.3: the configuration, joint positions, forces in X and Y, torques and the L5/S1
//! compression, with the special messages. The JSON document is the harness's
//! (`sagittal_validation::views::static_case`), so that every binding says the same.

use std::fmt::Write as _;

use sagittal_model::{Joint, Link, MaxLoad};
use sagittal_validation::views::static_case::StaticCase;

use crate::render::case::{
    compression_verdict, header_lines, limited_by_text, shear_limit_text, shear_verdict,
};
use crate::render::niosh;
use crate::units::Units;

/// The human printout of a static case, in `units`.
pub fn text(case: &StaticCase, units: Units) -> String {
    let body = case.header.body;
    let e = &case.figures;
    let k = &e.kinematics;
    let (len, mass, force, moment, inertia) = (
        units.length(),
        units.mass(),
        units.force(),
        units.moment(),
        units.inertia(),
    );
    let mut s = String::new();
    let title = match case.header.command {
        "max-load" => "largest safe load for a static posture (menu option 4)",
        _ => "stress on L5/S1 in a static posture (menu option 3)",
    };
    let _ = writeln!(s, "sagittal — Khalil & Ramadan (1988), {title}");
    s.push_str(&header_lines(&case.header, units, e.l5s1.limit));
    let p = &case.posture;
    let _ = writeln!(
        s,
        "Posture (deg): θ1 {} θ2 {} θ8 {} θ5 {} θ6 {} θ7 {}  →  θ3 {:.2} θ4 {:.2}",
        p.theta1,
        p.theta2,
        p.theta8,
        p.theta5,
        p.theta6,
        p.theta7,
        case.link_angles[Link::Pelvis.index()],
        case.link_angles[Link::Torso.index()]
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
            case.link_angles[i],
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
        // At the compression's precision: "compression 1274.7 lbf" and "Limit 1274.7 lbf"
        // read as one figure, not as 1274.7 beside 1275.
        "Limit {:.1} {}: {}",
        force.to_user(l.limit),
        force.symbol,
        compression_verdict(e)
    );
    let _ = writeln!(
        s,
        "Shear limit {}: {}",
        shear_limit_text(
            case.header.options.shear_limit,
            case.header.shear_limit,
            units
        ),
        shear_verdict(l)
    );
    if let Some(m) = case.max_load {
        let text = match m {
            MaxLoad::Largest(w) => format!("{:.1} {}", force.to_user(w), force.symbol),
            MaxLoad::Unlimited => "unlimited".into(),
            MaxLoad::NoneSafe => "none (no load is safe)".into(),
        };
        let _ = writeln!(
            s,
            "Largest safe load: {text}{} (safe load by {})",
            limited_by_text(case.max_load_limited_by),
            case.header.options.safe_load_by.name()
        );
    }
    s.push_str(&niosh::lines(&case.niosh, units));
    for msg in case.messages(units) {
        let _ = writeln!(s, "note: {msg}");
    }
    sagittal_validation::number::without_negative_zeros(&s)
}
