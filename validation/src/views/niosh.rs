//! The revised NIOSH lifting equation's figures in a report (Waters et al. 1993; NIOSH
//! publication 94-110): the task, each end of the lift with its six multipliers, the
//! recommended weight limit and the lifting index, as JSON (SI: metres, kilograms, newtons).
//! The equation is `sagittal_model::niosh`; [`crate::cases::niosh`] computed it. The
//! printout's lines are the application's.

use sagittal_model::niosh::{LiftAssessment, Limit, Task};
use sagittal_model::units::GRAVITY;
use serde::Serialize;

/// The equation as a command computed it for a report.
#[derive(Debug, Clone, Copy)]
pub struct NioshFigures {
    pub task: Task,
    pub assessment: LiftAssessment,
    /// What D is, in words ("origin to destination", "the range").
    pub travel_from: &'static str,
}

#[derive(Debug, Serialize)]
pub struct NioshJson {
    pub equation: &'static str,
    /// lifts/min
    pub frequency: f64,
    pub work_duration: &'static str,
    pub coupling: &'static str,
    /// m; null where unknown (DM = 1).
    pub travel: Option<f64>,
    /// What `travel` is: `unknown`, `origin to destination`, or `the range`.
    pub travel_from: &'static str,
    pub origin: NioshEndJson,
    pub destination: Option<NioshEndJson>,
}

#[derive(Debug, Serialize)]
pub struct NioshEndJson {
    /// m ahead of the ankle (the grip's horizontal distance).
    pub h: f64,
    /// m above the floor.
    pub v: f64,
    pub hm: f64,
    pub vm: f64,
    pub dm: f64,
    pub am: f64,
    pub fm: f64,
    pub cm: f64,
    /// The recommended weight limit, kg and N.
    pub rwl_kg: f64,
    pub rwl_n: f64,
    /// The load / RWL; null where the RWL is zero and a load is held.
    pub lifting_index: Option<f64>,
}

fn end_json(l: &Limit, li: Option<f64>) -> NioshEndJson {
    let m = &l.multipliers;
    NioshEndJson {
        h: l.at.h / 100.0,
        v: l.at.v / 100.0,
        hm: m.hm,
        vm: m.vm,
        dm: m.dm,
        am: m.am,
        fm: m.fm,
        cm: m.cm,
        rwl_kg: l.rwl,
        rwl_n: l.rwl * GRAVITY,
        lifting_index: li,
    }
}

impl NioshFigures {
    pub fn to_json(&self) -> NioshJson {
        let a = &self.assessment;
        NioshJson {
            equation: "revised NIOSH lifting equation (Waters et al. 1993; NIOSH 94-110)",
            frequency: self.task.frequency,
            work_duration: self.task.duration.name(),
            coupling: self.task.coupling.name(),
            travel: a.origin.d.map(|d| d / 100.0),
            travel_from: if a.travel_known {
                self.travel_from
            } else {
                "unknown"
            },
            origin: end_json(&a.origin, a.li_origin),
            destination: a
                .destination
                .as_ref()
                .zip(a.li_destination)
                .map(|(d, li)| end_json(d, li)),
        }
    }
}
