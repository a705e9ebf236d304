//! The revised NIOSH lifting equation's lines in a printout: the task, then each end of the
//! lift with its six multipliers, the recommended weight limit and the lifting index.

use std::fmt::Write as _;

use sagittal_model::niosh::Limit;
use sagittal_model::units::GRAVITY;
use sagittal_validation::views::niosh::NioshFigures;

use crate::units::Units;

/// The printout's lines: the task, then one line per end of the lift.
pub fn lines(f: &NioshFigures, units: Units) -> String {
    let (len, mass, force) = (units.length(), units.mass(), units.force());
    let a = &f.assessment;
    let mut s = String::new();
    let travel = match a.origin.d {
        Some(d) => format!(
            "D {:.3} {} ({})",
            len.to_user(d / 100.0),
            len.symbol,
            f.travel_from
        ),
        None => "D unknown: DM = 1".into(),
    };
    let _ = writeln!(
        s,
        "NIOSH lifting equation (Waters et al. 1993): {} lifts/min, {} duration, {} coupling; {travel}",
        f.task.frequency,
        f.task.duration.name(),
        f.task.coupling.name(),
    );
    let mut end = |name: &str, l: &Limit, li: Option<f64>| {
        let m = &l.multipliers;
        let li = match li {
            Some(v) => format!("LI {v:.2}"),
            None => "LI unbounded (RWL 0)".into(),
        };
        let _ = writeln!(
            s,
            "  {name}: H {:.3} {}, V {:.3} {}: HM {:.3} VM {:.3} DM {:.3} AM {:.3} FM {:.3} CM {:.3} \
             → RWL {:.1} {} ({:.0} {}); {li} at {:.1} {}",
            len.to_user(l.at.h / 100.0),
            len.symbol,
            len.to_user(l.at.v / 100.0),
            len.symbol,
            m.hm,
            m.vm,
            m.dm,
            m.am,
            m.fm,
            m.cm,
            mass.to_user(l.rwl),
            mass.symbol,
            force.to_user(l.rwl * GRAVITY),
            force.symbol,
            force.to_user(a.load),
            force.symbol,
        );
    };
    end("origin", &a.origin, a.li_origin);
    if let (Some(d), Some(li)) = (&a.destination, a.li_destination) {
        end("destination", d, li);
    }
    s
}
