//! The report of `sagittal critical` (menu option 5, §2.2's last paragraph): its JSON document
//! and table of bands, and the `--plot` SVG of the compression envelope against grip height
//! with the worst posture drawn. The sweep itself is `sagittal_model::critical`.

use std::fmt::Write as _;

use anyhow::Result;
use plotters::prelude::*;
use sagittal_model::critical::{
    Band, Extreme, LoadChoices, PrunedResult, ReferenceHeights, SetAside, SweepResult, SweepSpec,
};
use sagittal_model::niosh::Task;
use sagittal_model::{Body, Kinematics, Limiter, Options, Posture};
use serde::{Deserialize, Serialize};

use crate::render::case::shear_limit_text;
use crate::render::stick;
use crate::units::Units;
use sagittal_validation::number::{extended, trimmed};
use sagittal_validation::svg;
use sagittal_validation::views::niosh::{NioshFigures, NioshJson};

/// The printout's first line.
pub const TITLE: &str =
    "sagittal — Khalil & Ramadan (1988), critical postures of a lift (menu option 5)";

/// The JSON schema identifier of `critical --json`.
pub const SCHEMA: &str = "sagittal/critical/2";

/// What `critical` found: every posture visited (`--exhaustive`), or the band extremes of the
/// bound-pruned search, which has no counts of kept or critical postures.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    Exhaustive(SweepResult),
    Pruned(PrunedResult),
}

/// One band as both searches report it; `kept` only from the exhaustive sweep.
#[derive(Debug, Clone, Copy)]
pub struct BandView {
    pub band: Band,
    pub kept: Option<u64>,
    pub worst: Option<Extreme>,
    pub best: Option<Extreme>,
    pub safe_in_every: Option<Extreme>,
}

impl Outcome {
    pub fn spec(&self) -> &SweepSpec {
        match self {
            Outcome::Exhaustive(r) => &r.spec,
            Outcome::Pruned(r) => &r.spec,
        }
    }
    pub fn heights(&self) -> ReferenceHeights {
        match self {
            Outcome::Exhaustive(r) => r.heights,
            Outcome::Pruned(r) => r.heights,
        }
    }
    pub fn grip(&self) -> (f64, f64) {
        match self {
            Outcome::Exhaustive(r) => (r.grip_low, r.grip_high),
            Outcome::Pruned(r) => (r.grip_low, r.grip_high),
        }
    }
    pub fn load(&self) -> f64 {
        match self {
            Outcome::Exhaustive(r) => r.load,
            Outcome::Pruned(r) => r.load,
        }
    }
    pub fn limit(&self) -> f64 {
        match self {
            Outcome::Exhaustive(r) => r.limit,
            Outcome::Pruned(r) => r.limit,
        }
    }
    pub fn considered(&self) -> u64 {
        match self {
            Outcome::Exhaustive(r) => r.considered,
            Outcome::Pruned(r) => r.considered,
        }
    }
    pub fn search(&self) -> &'static str {
        match self {
            Outcome::Exhaustive(_) => "exhaustive",
            Outcome::Pruned(_) => "pruned",
        }
    }
    pub fn bands(&self) -> Vec<BandView> {
        match self {
            Outcome::Exhaustive(r) => r
                .bands
                .iter()
                .map(|b| BandView {
                    band: b.band,
                    kept: Some(b.kept),
                    worst: b.worst,
                    best: b.best,
                    safe_in_every: b.safe_in_every,
                })
                .collect(),
            Outcome::Pruned(r) => r
                .bands
                .iter()
                .map(|b| BandView {
                    band: b.band,
                    kept: None,
                    worst: b.worst,
                    best: b.best,
                    safe_in_every: b.safe_in_every,
                })
                .collect(),
        }
    }
}

/// The figures the pruned search does not have, as `not_computed` names them.
pub const NOT_COMPUTED_BY_PRUNED: [&str; 5] =
    ["kept", "visited", "bands[].kept", "critical", "set_aside"];

/// What a command computed for one posture a band singles out, beside the search's figures:
/// the limit that bounds its safe loads and the NIOSH equation with the hands where it has
/// them (the range's travel as D).
#[derive(Debug, Clone, Copy)]
pub struct ExtremeDetails {
    pub limited_by: Option<Limiter>,
    pub niosh: NioshFigures,
}

/// The details of a band's three postures, as the band has them.
#[derive(Debug, Clone, Copy, Default)]
pub struct BandDetails {
    pub worst: Option<ExtremeDetails>,
    pub best: Option<ExtremeDetails>,
    pub safe_in_every: Option<ExtremeDetails>,
}

/// What the report says of the choices beyond the body and the search.
#[derive(Debug, Clone, Copy)]
pub struct ReportChoices {
    pub load_choices: LoadChoices,
    pub task: Task,
    /// The shear limit's force (N), none where the shear is not judged.
    pub shear_limit: Option<f64>,
}

/// How a band's most favourable posture stands: `limited` (a posture with the largest bounded
/// safe load is named), `none` (no load is safe in any kept posture of the band), `unbounded`
/// (a kept posture has no bounded safe load: only without the load rules), `empty` (no kept
/// posture).
pub fn best_status(best: Option<&Extreme>) -> &'static str {
    match best.map(|b| b.max_load) {
        None => "empty",
        Some(w) if w == f64::INFINITY => "unbounded",
        Some(w) if w == f64::NEG_INFINITY => "none",
        Some(_) => "limited",
    }
}

#[derive(Debug, Serialize)]
pub struct CriticalReport {
    pub schema: &'static str,
    pub range: &'static str,
    /// m above the floor.
    pub grip_low: f64,
    pub grip_high: f64,
    pub reference_heights: ReferenceHeights,
    pub body: BodySummary,
    pub choices: CriticalChoices,
    /// Degrees, input order.
    pub increments: Posture,
    /// m
    pub band: f64,
    /// N; null when swept without a load.
    pub load: Option<f64>,
    /// N
    pub limit: f64,
    /// `exhaustive` (every posture visited) or `pruned` (the band extremes by a bound-pruned
    /// search; the same postures and figures, without the counts).
    pub search: &'static str,
    /// The figures this search does not have (absent below): empty for the exhaustive sweep.
    pub not_computed: Vec<&'static str>,
    /// Grid postures considered (all of them).
    pub considered: u64,
    /// Of those, the ones that reached the innermost loop (exhaustive sweep).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub visited: Option<u64>,
    /// Postures whose figures the pruned search computed: like the wall time, it depends on
    /// the run (how soon good extremes were found), not only on the inputs.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub evaluated: Option<u64>,
    /// Postures that passed every filter with the grip in the range.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kept: Option<u64>,
    /// Postures in the range set aside by each load rule (exhaustive sweep).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub set_aside: Option<SetAside>,
    pub elapsed_seconds: f64,
    pub bands: Vec<BandJson>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub critical: Option<CriticalJson>,
}

#[derive(Debug, Serialize)]
pub struct BodySummary {
    pub sex: &'static str,
    pub mass: f64,
    pub stature: f64,
}

#[derive(Debug, Serialize)]
pub struct CriticalChoices {
    pub trunk_split: &'static str,
    pub limit: String,
    pub clearance: &'static str,
    /// `front` or `sides`.
    pub hold: &'static str,
    /// `adds` or `carries`.
    pub load_rule: &'static str,
    /// `compression` or `compression-and-shear`.
    pub safe_load_by: &'static str,
    pub shear_limit: String,
}

#[derive(Debug, Serialize)]
pub struct BandJson {
    pub grip_low: f64,
    pub grip_high: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kept: Option<u64>,
    /// The highest compression at the load.
    pub worst: Option<ExtremeJson>,
    /// The most favourable posture: the largest bounded safe load (null unless
    /// `best_status` is `limited`).
    pub best: Option<ExtremeJson>,
    /// `limited`, `none` (no load safe in any kept posture), `unbounded` (only without the
    /// load rules) or `empty` (no kept posture).
    pub best_status: &'static str,
    /// The largest load safe in every kept posture of the band (its `max_load`), and the
    /// posture that limits it.
    pub safe_in_every: Option<ExtremeJson>,
}

/// A posture singled out, with both of its figures.
#[derive(Debug, Serialize)]
pub struct ExtremeJson {
    pub posture: Posture,
    /// N, at the load.
    pub compression: f64,
    /// N, the largest safe load in this posture; null when every load is safe or none is
    /// (see `max_load_status`).
    pub max_load: Option<f64>,
    /// `limited`, `unlimited` or `none`.
    pub max_load_status: &'static str,
    /// m above the floor.
    pub grip_height: f64,
    /// `compression` or `shear`: the limit that bounds the safe loads (null when every load
    /// is safe).
    pub max_load_limited_by: Option<&'static str>,
    /// The revised NIOSH lifting equation with the hands where this posture has them, the
    /// range's travel as D.
    pub niosh: NioshJson,
}

/// A critical posture.
#[derive(Debug, Serialize)]
pub struct CriticalPostureJson {
    pub posture: Posture,
    /// N, at the load.
    pub compression: f64,
    pub grip_height: f64,
}

#[derive(Debug, Serialize)]
pub struct CriticalJson {
    /// Kept postures whose compression at the load reaches the limit.
    pub total: u64,
    pub cap: usize,
    /// The highest compression first, at most `cap`.
    pub postures: Vec<CriticalPostureJson>,
}

fn extreme_json(e: &Extreme, d: &ExtremeDetails) -> ExtremeJson {
    let (max_load, status) = load_status(e.max_load);
    ExtremeJson {
        posture: e.posture,
        compression: e.compression,
        max_load,
        max_load_status: status,
        grip_height: e.grip_height,
        max_load_limited_by: d.limited_by.map(Limiter::name),
        niosh: d.niosh.to_json(),
    }
}

/// An extreme with its details, as JSON (the details are there for every extreme reported).
fn extreme_with(e: Option<&Extreme>, d: Option<&ExtremeDetails>) -> Option<ExtremeJson> {
    e.zip(d).map(|(e, d)| extreme_json(e, d))
}

/// The sweep's encoding of a largest safe load (±∞) as the static report's.
fn load_status(v: f64) -> (Option<f64>, &'static str) {
    if v == f64::INFINITY {
        (None, "unlimited")
    } else if v == f64::NEG_INFINITY {
        (None, "none")
    } else {
        (Some(v), "limited")
    }
}

pub fn to_json(
    body: &Body,
    options: &Options,
    r: &Outcome,
    details: &[BandDetails],
    choices: &ReportChoices,
    elapsed: f64,
) -> CriticalReport {
    let a = &body.anthropometry;
    let spec = r.spec();
    let inc = spec.increments.0;
    let heights = r.heights();
    let (grip_low, grip_high) = r.grip();
    let (visited, evaluated, kept, critical) = match r {
        Outcome::Exhaustive(r) => (
            Some(r.visited),
            None,
            Some(r.kept),
            Some(CriticalJson {
                total: r.critical_total,
                cap: r.spec.critical_cap,
                postures: r
                    .critical
                    .iter()
                    .map(|c| CriticalPostureJson {
                        posture: c.posture,
                        compression: c.compression,
                        grip_height: c.grip_height,
                    })
                    .collect(),
            }),
        ),
        Outcome::Pruned(r) => (None, Some(r.evaluated), None, None),
    };
    CriticalReport {
        schema: SCHEMA,
        range: spec.range.name(),
        grip_low,
        grip_high,
        reference_heights: heights,
        body: BodySummary {
            sex: a.sex.name(),
            mass: a.mass,
            stature: a.stature,
        },
        choices: CriticalChoices {
            trunk_split: options.trunk_split.name(),
            limit: options.limit.name(),
            clearance: spec.clearance.name(),
            hold: choices.load_choices.hold.name(),
            load_rule: choices.load_choices.load_rule.name(),
            safe_load_by: options.safe_load_by.name(),
            shear_limit: options.shear_limit.name(),
        },
        // Step sizes, not a posture: the same six angles, so the same names.
        increments: Posture {
            theta1: inc[0],
            theta2: inc[1],
            theta8: inc[2],
            theta5: inc[3],
            theta6: inc[4],
            theta7: inc[5],
        },
        band: spec.band,
        load: spec.load,
        limit: r.limit(),
        search: r.search(),
        not_computed: match r {
            Outcome::Exhaustive(_) => vec![],
            Outcome::Pruned(_) => NOT_COMPUTED_BY_PRUNED.to_vec(),
        },
        considered: r.considered(),
        visited,
        evaluated,
        kept,
        set_aside: match r {
            Outcome::Exhaustive(r) => Some(r.set_aside),
            Outcome::Pruned(_) => None,
        },
        elapsed_seconds: elapsed,
        bands: r
            .bands()
            .iter()
            .zip(details)
            .map(|(b, d)| {
                let status = best_status(b.best.as_ref());
                BandJson {
                    grip_low: b.band.low,
                    grip_high: b.band.high,
                    kept: b.kept,
                    worst: extreme_with(b.worst.as_ref(), d.worst.as_ref()),
                    best: if status == "limited" {
                        extreme_with(b.best.as_ref(), d.best.as_ref())
                    } else {
                        None
                    },
                    best_status: status,
                    safe_in_every: extreme_with(b.safe_in_every.as_ref(), d.safe_in_every.as_ref()),
                }
            })
            .collect(),
        critical,
    }
}

fn angles(p: &Posture) -> String {
    p.to_array().map(|v| format!("{v}")).join(",")
}

fn load_text(v: f64, units: Units) -> String {
    match load_status(v) {
        (Some(w), _) => format!("{:.0}", units.force().to_user(w)),
        (None, s) => s.into(),
    }
}

/// The printout; `skipped_share` is the share of the grid the pruned search did not evaluate
/// (read for a pruned outcome only).
#[allow(clippy::too_many_arguments)]
pub fn to_text(
    body: &Body,
    options: &Options,
    outcome: &Outcome,
    details: &[BandDetails],
    choices: &ReportChoices,
    elapsed: f64,
    skipped_share: f64,
    units: Units,
) -> String {
    let spec = outcome.spec();
    let heights = outcome.heights();
    let (grip_low, grip_high) = outcome.grip();
    let limit = outcome.limit();
    let (len, force) = (units.length(), units.force());
    let mut s = String::new();
    let _ = writeln!(s, "{TITLE}");
    let a = &body.anthropometry;
    let _ = writeln!(
        s,
        "Range {}: grip {:.3}–{:.3} {} above the floor (knuckle {:.3}, shoulder {:.3}, reach {:.3})",
        spec.range.name(),
        len.to_user(grip_low),
        len.to_user(grip_high),
        len.symbol,
        len.to_user(heights.knuckle),
        len.to_user(heights.shoulder),
        len.to_user(heights.reach),
    );
    let _ = writeln!(
        s,
        "Body {}, stature {:.3} {}; trunk split {}, clearance {}, limit {:.0} {}; load {}",
        a.sex.name(),
        len.to_user(a.stature),
        len.symbol,
        options.trunk_split.name(),
        spec.clearance.name(),
        force.to_user(limit),
        force.symbol,
        match spec.load {
            Some(w) => format!("{:.1} {}", force.to_user(w), force.symbol),
            None => "none (body alone)".into(),
        }
    );
    let _ = writeln!(
        s,
        "Lifts only: hold {}, load rule {}; safe loads by {}; shear limit {}",
        choices.load_choices.hold.name(),
        choices.load_choices.load_rule.name(),
        options.safe_load_by.name(),
        shear_limit_text(options.shear_limit, choices.shear_limit, units),
    );
    let steps = spec.increments.0.map(|v| format!("{v}")).join(",");
    match outcome {
        Outcome::Exhaustive(r) => {
            let _ = writeln!(
                s,
                "Increments (deg) {steps}; {} grid postures considered, {} kept, in {:.2} s \
                 ({:.3e} per second)",
                r.considered,
                r.kept,
                elapsed,
                r.considered as f64 / elapsed.max(1e-9)
            );
            let x = &r.set_aside;
            let _ = writeln!(
                s,
                "Set aside by the load rules (in the range, every other rule passed): {} the \
                 load adds too little compression,\n  {} a flexor moment at the load, {} the grip \
                 nearer than 25 cm ahead of the ankle",
                x.load_lowers_compression, x.flexor_moment, x.grip_near_ankle
            );
        }
        Outcome::Pruned(r) => {
            let _ = writeln!(
                s,
                "Increments (deg) {steps}; {} grid postures, band extremes by the pruned search \
                 in {:.2} s ({} evaluated, {:.6} of the grid skipped by bounds and rules)",
                r.considered, elapsed, r.evaluated, skipped_share
            );
        }
    }
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "{:>15} {:>10} {:>9}  {:<28} {:>10}  {:<28} {:>10}",
        format!("grip ({})", len.symbol),
        "kept",
        format!("worst {}", force.symbol),
        "worst posture",
        format!("best {}", force.symbol),
        "most favourable posture",
        format!("all {}", force.symbol),
    );
    let mut shear_marked = false;
    let mut marked = |v: f64, d: Option<&ExtremeDetails>| {
        let shear = d.and_then(|d| d.limited_by) == Some(Limiter::Shear);
        shear_marked |= shear;
        format!("{}{}", load_text(v, units), if shear { "*" } else { " " })
    };
    for (b, d) in outcome.bands().iter().zip(details) {
        let band = format!(
            "{:.3}–{:.3}",
            len.to_user(b.band.low),
            len.to_user(b.band.high)
        );
        let (wc, wp) = b.worst.map_or(("—".into(), "—".into()), |w| {
            (
                format!("{:.0}", force.to_user(w.compression)),
                angles(&w.posture),
            )
        });
        let (bl, bp) = match (best_status(b.best.as_ref()), b.best) {
            ("limited", Some(w)) => (marked(w.max_load, d.best.as_ref()), angles(&w.posture)),
            ("none", _) => ("none ".into(), "(no load safe in any)".into()),
            ("unbounded", _) => ("unbounded ".into(), "(no bounded safe load)".into()),
            _ => ("— ".into(), "—".into()),
        };
        let every = b.safe_in_every.map_or("— ".into(), |w| {
            marked(w.max_load, d.safe_in_every.as_ref())
        });
        let kept = b.kept.map_or("—".into(), |k| k.to_string());
        let _ = writeln!(
            s,
            "{band:>15} {kept:>10} {wc:>9}  {wp:<28} {bl:>10}  {bp:<28} {every:>10}"
        );
    }
    let _ = writeln!(s);
    match outcome {
        Outcome::Exhaustive(r) => {
            let _ = writeln!(
                s,
                "Critical postures (compression at or over the limit): {} ({} listed)",
                r.critical_total,
                r.critical.len()
            );
            for c in r.critical.iter().take(10) {
                let _ = writeln!(
                    s,
                    "  {:>7.0} {}  grip {:.3} {}  posture {}",
                    force.to_user(c.compression),
                    force.symbol,
                    len.to_user(c.grip_height),
                    len.symbol,
                    angles(&c.posture)
                );
            }
        }
        Outcome::Pruned(_) => {
            let _ = writeln!(
                s,
                "Kept, critical and set-aside postures: not counted by the pruned search \
                 (--exhaustive visits every posture and counts them)."
            );
        }
    }
    let _ = writeln!(
        s,
        "Columns: worst = highest compression at the load; best = largest safe load (the most \
         favourable posture); all = the largest load safe in every kept posture of the band."
    );
    if shear_marked {
        let _ = writeln!(s, "* limited by the shear, not the compression.");
    }
    s.push_str(&niosh_table(outcome, details, choices, units));
    sagittal_validation::number::without_negative_zeros(&s)
}

/// The NIOSH equation per band: for the worst and the most favourable posture, the hands' H
/// and V, the RWL and the lifting index at the search's load.
fn niosh_table(
    outcome: &Outcome,
    details: &[BandDetails],
    choices: &ReportChoices,
    units: Units,
) -> String {
    let (len, mass) = (units.length(), units.mass());
    let (low, high) = outcome.grip();
    let task = &choices.task;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "\nNIOSH lifting equation per band (Waters et al. 1993): D {:.3} {} (the range), {} \
         lifts/min, {} duration, {} coupling; LI at the load (— where the RWL is 0: H beyond \
         63 cm or V beyond 175 cm)",
        len.to_user(high - low),
        len.symbol,
        task.frequency,
        task.duration.name(),
        task.coupling.name()
    );
    let _ = writeln!(
        s,
        "{:>15}  {:>8} {:>8} {:>9} {:>6}    {:>8} {:>8} {:>9} {:>6}",
        format!("grip ({})", len.symbol),
        "worst H",
        "V",
        format!("RWL {}", mass.symbol),
        "LI",
        "best H",
        "V",
        format!("RWL {}", mass.symbol),
        "LI"
    );
    let cells = |d: Option<&ExtremeDetails>| match d {
        Some(d) => {
            let o = &d.niosh.assessment.origin;
            let li = d
                .niosh
                .assessment
                .li_origin
                .map_or("—".into(), |v| format!("{v:.2}"));
            format!(
                "{:>8.3} {:>8.3} {:>9.1} {:>6}",
                len.to_user(o.at.h / 100.0),
                len.to_user(o.at.v / 100.0),
                mass.to_user(o.rwl),
                li
            )
        }
        None => format!("{:>8} {:>8} {:>9} {:>6}", "—", "—", "—", "—"),
    };
    for (b, d) in outcome.bands().iter().zip(details) {
        let best = (best_status(b.best.as_ref()) == "limited")
            .then_some(d.best.as_ref())
            .flatten();
        let _ = writeln!(
            s,
            "{:>15}  {}    {}",
            format!(
                "{:.3}–{:.3}",
                len.to_user(b.band.low),
                len.to_user(b.band.high)
            ),
            cells(d.worst.as_ref()),
            cells(best)
        );
    }
    s
}

/// The posture the plot draws: the highest compression of every band's worst.
pub fn worst_overall(r: &Outcome) -> Option<Extreme> {
    r.bands()
        .iter()
        .filter_map(|b| b.worst)
        .max_by(|a, b| a.compression.total_cmp(&b.compression))
}

/// The SVG: per band, the worst posture's compression (the upper envelope) against grip
/// height with the limit, and beside it the overall worst posture ([`worst_overall`]) as a
/// stick figure from its `worst_kinematics`.
pub fn plot_svg(
    r: &Outcome,
    worst_kinematics: Option<&Kinematics>,
    units: Units,
) -> Result<String> {
    let bands = r.bands();
    let (length, force) = (units.length(), units.force());
    let (grip_low, grip_high) = r.grip();
    let (grip_low, grip_high) = (length.to_user(grip_low), length.to_user(grip_high));
    let (limit, load, spec) = (force.to_user(r.limit()), r.load(), r.spec());
    let points: Vec<(f64, f64)> = bands
        .iter()
        .filter_map(|b| {
            b.worst.map(|w| {
                (
                    length.to_user(0.5 * (b.band.low + b.band.high)),
                    force.to_user(w.compression),
                )
            })
        })
        .collect();
    let worst = worst_overall(r).zip(worst_kinematics);
    let y_max = points.iter().map(|p| p.1).fold(limit, f64::max).max(1.0) * 1.1;
    let y_min = points.iter().map(|p| p.1).fold(0.0, f64::min);
    let band = match units {
        Units::Si => format!("{} cm", trimmed(spec.band * 100.0, 6)),
        Units::Us => format!("{} in", trimmed(length.to_user(spec.band), 6)),
    };

    // 1000 px: inside a 1024 px page; the chart on the left, the worst posture on the right.
    svg::render((1000, 560), |root| {
        root.fill(&WHITE)?;
        let (left, right) = root.split_horizontally(580);
        let title = format!(
            "{}: worst L5/S1 compression per {band} band",
            spec.range.name(),
        );
        let mut chart = svg::builder(&left, Some(&title), svg::Y_LABEL_AREA)
            .build_cartesian_2d(grip_low..grip_high.max(grip_low + 1e-3), y_min..y_max)?;
        svg::axes(&mut chart.configure_mesh())
            .x_desc(format!("grip height above the floor ({})", length.symbol))
            .y_desc(format!("compression ({})", force.symbol))
            .y_label_formatter(&|v| format!("{v:.0}"))
            .draw()?;
        chart
            .draw_series(LineSeries::new(
                points.iter().copied(),
                BLUE.stroke_width(2),
            ))?
            .label("worst posture in the band")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
        chart.draw_series(points.iter().map(|&p| Circle::new(p, 3, BLUE.filled())))?;
        chart
            .draw_series(LineSeries::new(
                [(grip_low, limit), (grip_high, limit)],
                RED.stroke_width(2),
            ))?
            .label(format!("limit {:.0} {}", limit, force.symbol))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
        // Inside the plot area, low on the right: under the envelope and the limit, which
        // sit high (the limit at 1/1.1 of the axis).
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .label_font(("sans-serif", svg::TEXT_FONT))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;

        if let Some((w, kinematics)) = worst {
            let font = ("sans-serif", svg::TEXT_FONT).into_font();
            right.draw(&Text::new(
                format!(
                    "worst: {:.0} {} at grip {:.*} {}",
                    force.to_user(w.compression),
                    force.symbol,
                    if units == Units::Si { 2 } else { 1 },
                    length.to_user(w.grip_height),
                    length.symbol
                ),
                (8, 8),
                font.clone(),
            ))?;
            right.draw(&Text::new(
                format!("posture {}", angles(&w.posture)),
                (8, 28),
                font,
            ))?;
            let (_, figure) = right.split_vertically(50);
            stick::draw_in(
                &figure,
                &[stick::Pose {
                    kinematics,
                    load,
                    time: None,
                }],
                true,
                units,
            )?;
        }
        Ok(())
    })
}

/// What one shard of `critical` found, as its part carries it: grid keys and the figures bit
/// for bit, so that the merge rebuilds the model's results exactly.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CriticalPart {
    /// `exhaustive` or `pruned`.
    pub search: String,
    pub considered: u64,
    pub visited: Option<u64>,
    pub evaluated: Option<u64>,
    pub kept: Option<u64>,
    pub set_aside: Option<SetAside>,
    pub critical_total: Option<u64>,
    pub bands: Vec<PartBand>,
    pub critical: Vec<PartCritical>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PartBand {
    pub low: f64,
    pub high: f64,
    pub kept: Option<u64>,
    pub worst: Option<PartExtreme>,
    pub best: Option<PartExtreme>,
    pub safe_in_every: Option<PartExtreme>,
}

#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct PartExtreme {
    pub key: [i32; 6],
    pub compression: f64,
    #[serde(with = "extended")]
    pub max_load: f64,
    pub grip_height: f64,
}

#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct PartCritical {
    pub key: [i32; 6],
    pub compression: f64,
    pub grip_height: f64,
}

fn part_extreme(e: &Extreme) -> PartExtreme {
    PartExtreme {
        key: e.key,
        compression: e.compression,
        max_load: e.max_load,
        grip_height: e.grip_height,
    }
}

/// A shard's outcome as its part.
pub fn to_part(r: &Outcome) -> CriticalPart {
    let bands = r
        .bands()
        .iter()
        .map(|b| PartBand {
            low: b.band.low,
            high: b.band.high,
            kept: b.kept,
            worst: b.worst.as_ref().map(part_extreme),
            best: b.best.as_ref().map(part_extreme),
            safe_in_every: b.safe_in_every.as_ref().map(part_extreme),
        })
        .collect();
    match r {
        Outcome::Exhaustive(s) => CriticalPart {
            search: r.search().into(),
            considered: s.considered,
            visited: Some(s.visited),
            evaluated: None,
            kept: Some(s.kept),
            set_aside: Some(s.set_aside),
            critical_total: Some(s.critical_total),
            bands,
            critical: s
                .critical
                .iter()
                .map(|c| PartCritical {
                    key: c.key,
                    compression: c.compression,
                    grip_height: c.grip_height,
                })
                .collect(),
        },
        Outcome::Pruned(p) => CriticalPart {
            search: r.search().into(),
            considered: p.considered,
            visited: None,
            evaluated: Some(p.evaluated),
            kept: None,
            set_aside: None,
            critical_total: None,
            bands,
            critical: vec![],
        },
    }
}
