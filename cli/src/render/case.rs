//! The lines every case printout opens with (the body and the choices) and the verdicts a
//! printout writes in words: the shear limit, what bounds the safe load, the compression's
//! and the shear's.

use std::fmt::Write as _;

use sagittal_model::anthropometry::Source;
use sagittal_model::{Limiter, ShearLimit, L5S1};
use sagittal_validation::views::case::{CaseHeader, InstantFigures};

use crate::units::Units;

/// The body and choices lines shared by every printout; `limit` is the compression limit in
/// force (N).
pub fn header_lines(h: &CaseHeader, units: Units, limit: f64) -> String {
    let body = h.body;
    let a = &body.anthropometry;
    let (len, mass, force) = (units.length(), units.mass(), units.force());
    let mut s = String::new();
    let source = match a.source {
        Source::Preset { percentile, set } => {
            format!("{} {}th-percentile preset", set.name(), percentile.value())
        }
        Source::WeightAndStature => "given weight and stature".into(),
    };
    let _ = writeln!(
        s,
        "Body: {}, {:.1} {}, stature {:.3} {} ({source}); lengths {}",
        a.sex.name(),
        mass.to_user(a.mass),
        mass.symbol,
        len.to_user(a.stature),
        len.symbol,
        if a.measured_lengths {
            "as given"
        } else {
            "from stature (Drillis & Contini)"
        }
    );
    let _ = writeln!(
        s,
        "Choices: trunk split {}, mass residual {}, trunk mass split {}, gyration {}, \
         pelvis length {} H, formulation {}, limit {} ({:.0} {}), shear limit {}, safe load \
         by {}, hold {}, load rule {}",
        h.options.trunk_split.name(),
        body.choices.mass_residual.name(),
        body.choices.trunk_mass_split.name(),
        body.choices.gyration.name(),
        h.pelvis_fraction,
        h.options.formulation.name(),
        h.options.limit.name(),
        force.to_user(limit),
        force.symbol,
        shear_limit_text(h.options.shear_limit, h.shear_limit, units),
        h.options.safe_load_by.name(),
        h.load_choices.hold.name(),
        h.load_choices.load_rule.name(),
    );
    s
}

/// The shear limit as a printout names it: its name and force (`newtons`, the command's), or
/// "none (not judged)".
pub fn shear_limit_text(limit: ShearLimit, newtons: Option<f64>, units: Units) -> String {
    let force = units.force();
    match newtons {
        Some(n) => match limit {
            ShearLimit::Newtons(_) => format!("{:.0} {}", force.to_user(n), force.symbol),
            _ => format!(
                "{} ({:.0} {})",
                limit.name(),
                force.to_user(n),
                force.symbol
            ),
        },
        None => "none (not judged)".into(),
    }
}

/// What a largest safe load was limited by, for a printout: " (limited by compression)".
pub fn limited_by_text(limited_by: Option<Limiter>) -> String {
    match limited_by {
        Some(l) => format!(", limited by {}", l.name()),
        None => String::new(),
    }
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
