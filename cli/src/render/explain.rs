//! The report of `sagittal explain`: per input angle, the values that would give the posture
//! the target safe load, as JSON and as a printout.

use std::fmt::Write as _;

use sagittal_model::critical::{LoadChoices, PostureChecks};
use sagittal_model::{Options, Posture};
use serde::Serialize;

use crate::units::Units;

/// The JSON schema identifier of `explain --json`.
pub const SCHEMA: &str = "sagittal/explain/1";

/// One value of an angle that gives the target, with the posture checks there.
#[derive(Debug, Clone, Copy)]
pub struct Crossing {
    pub value: f64,
    pub checks: PostureChecks,
}

/// What the search found for one angle.
#[derive(Debug, Clone)]
pub struct AngleExplanation {
    /// Its index in [`Posture::NAMES`].
    pub angle: usize,
    /// As given, degrees.
    pub value: f64,
    /// Values that give the target, nearest the given one first.
    pub crossings: Vec<Crossing>,
    /// Where none does: the value that comes nearest and the safe load there, N.
    pub nearest: Option<(f64, f64)>,
}

/// Everything `explain` found.
pub struct Explanation {
    pub posture: Posture,
    /// N.
    pub target: f64,
    /// N: the posture's own largest safe load, none where it is unbounded or no load is safe.
    pub safe_load: Option<f64>,
    pub angles: Vec<AngleExplanation>,
    pub choices: LoadChoices,
    pub options: Options,
}

#[derive(Debug, Serialize)]
pub struct ExplainReport {
    pub schema: &'static str,
    /// Degrees, θ1,θ2,θ8,θ5,θ6,θ7.
    pub posture: [f64; 6],
    /// N.
    pub target: f64,
    /// N: the posture's own largest safe load; null where it is unbounded or none.
    pub safe_load: Option<f64>,
    pub safe_load_by: &'static str,
    pub angles: Vec<AngleJson>,
    pub note: &'static str,
}

#[derive(Debug, Serialize)]
pub struct AngleJson {
    /// `theta1` … `theta7`.
    pub angle: &'static str,
    /// Degrees, as given.
    pub value: f64,
    /// Degrees: the values that give the target, nearest the given one first.
    pub gives_target_at: Vec<CrossingJson>,
    /// Where none does: the value that comes nearest (degrees) and its safe load (N).
    pub nearest: Option<NearestJson>,
}

#[derive(Debug, Serialize)]
pub struct CrossingJson {
    pub value: f64,
    pub posture_checks: PostureChecks,
}

#[derive(Debug, Serialize)]
pub struct NearestJson {
    pub value: f64,
    pub safe_load: f64,
}

const NOTE: &str = "one angle changed alone, the others as given, over the values within the \
                    ranges of motion: a reading offered, never applied";

impl Explanation {
    pub fn to_json(&self) -> ExplainReport {
        ExplainReport {
            schema: SCHEMA,
            posture: self.posture.to_array(),
            target: self.target,
            safe_load: self.safe_load,
            safe_load_by: self.options.safe_load_by.name(),
            angles: self
                .angles
                .iter()
                .map(|a| AngleJson {
                    angle: Posture::NAMES[a.angle],
                    value: a.value,
                    gives_target_at: a
                        .crossings
                        .iter()
                        .map(|c| CrossingJson {
                            value: c.value,
                            posture_checks: c.checks,
                        })
                        .collect(),
                    nearest: a
                        .nearest
                        .map(|(value, safe_load)| NearestJson { value, safe_load }),
                })
                .collect(),
            note: NOTE,
        }
    }

    pub fn to_text(&self, units: Units) -> String {
        let force = units.force();
        let mut s = String::new();
        let _ = writeln!(
            s,
            "sagittal — which single input angle would make this posture's largest safe load {:.1} {}",
            force.to_user(self.target),
            force.symbol
        );
        let own = match self.safe_load {
            Some(w) => format!("{:.1} {}", force.to_user(w), force.symbol),
            None => "unbounded or none".into(),
        };
        let _ = writeln!(
            s,
            "Posture {}: largest safe load {own} (safe load by {}; hold {}, load rule {})",
            self.posture.to_array().map(|v| format!("{v}")).join(","),
            self.options.safe_load_by.name(),
            self.choices.hold.name(),
            self.choices.load_rule.name()
        );
        let _ = writeln!(s, "({NOTE})");
        let _ = writeln!(s);
        for a in &self.angles {
            let name = Posture::NAMES[a.angle];
            if a.crossings.is_empty() {
                let nearest = match a.nearest {
                    Some((v, w)) if v == a.value => format!(
                        "no value gives it, none comes nearer than the given one ({:.1} {})",
                        force.to_user(w),
                        force.symbol
                    ),
                    Some((v, w)) => format!(
                        "no value gives it; nearest at {v:.2}° ({:.1} {})",
                        force.to_user(w),
                        force.symbol
                    ),
                    None => "no value within the ranges of motion has a bounded safe load".into(),
                };
                let _ = writeln!(s, "  {name} (as given {}°): {nearest}", a.value);
                continue;
            }
            let values: Vec<String> = a
                .crossings
                .iter()
                .map(|c| {
                    let failed = c.checks.failures().len();
                    if failed == 0 {
                        format!("{:.2}°", c.value)
                    } else {
                        format!("{:.2}° ({failed} posture check(s) fail)", c.value)
                    }
                })
                .collect();
            let _ = writeln!(s, "  {name} (as given {}°): {}", a.value, values.join(", "));
        }
        sagittal_validation::number::without_negative_zeros(&s)
    }
}
