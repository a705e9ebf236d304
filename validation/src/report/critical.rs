//! The report of `sagittal critical` (menu option 5, §2.2's last paragraph): its JSON document
//! and table of bands, and the `--plot` SVG of the compression envelope against grip height
//! with the worst posture drawn. The sweep itself is `sagittal_model::critical`.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::Result;
use plotters::prelude::*;
use sagittal_model::critical::checks::posture_checks;
use sagittal_model::critical::range::height_above_floor;
use sagittal_model::critical::{ClearancePairs, Extreme, SweepResult};
use sagittal_model::{evaluate_static, Body, Evaluation, Kinematics, Link, Options, Posture};
use serde::Serialize;

use crate::units::Units;

/// The JSON schema identifier of `critical --json`.
pub const SCHEMA: &str = "sagittal/critical/1";

#[derive(Debug, Serialize)]
pub struct PostureAngles {
    pub theta1: f64,
    pub theta2: f64,
    pub theta8: f64,
    pub theta5: f64,
    pub theta6: f64,
    pub theta7: f64,
}

impl From<Posture> for PostureAngles {
    fn from(p: Posture) -> Self {
        PostureAngles {
            theta1: p.theta1,
            theta2: p.theta2,
            theta8: p.theta8,
            theta5: p.theta5,
            theta6: p.theta6,
            theta7: p.theta7,
        }
    }
}

/// The rules of MODEL.md's "Critical postures" for one posture, as `static --json` reports
/// them.
#[derive(Debug, Serialize)]
pub struct PostureChecksJson {
    pub within_rom: bool,
    pub balanced: bool,
    pub links_clear: bool,
    pub above_floor: bool,
}

/// `grip_height` (m above the floor) and `posture_checks` of a static evaluation, under the
/// default clearance pairs.
pub fn static_checks(
    body: &Body,
    evaluation: &Evaluation,
    link_angles: &[f64; 8],
    theta8: f64,
) -> (f64, PostureChecksJson) {
    let k = &evaluation.kinematics;
    let c = posture_checks(
        body,
        k,
        link_angles,
        theta8,
        evaluation.load,
        ClearancePairs::default(),
    );
    (
        height_above_floor(k.grip.y, body.anthropometry.ankle_height),
        PostureChecksJson {
            within_rom: c.within_rom,
            balanced: c.balanced,
            links_clear: c.links_clear,
            above_floor: c.above_floor,
        },
    )
}

#[derive(Debug, Serialize)]
pub struct CriticalReport {
    pub schema: &'static str,
    pub range: &'static str,
    /// m above the floor.
    pub grip_low: f64,
    pub grip_high: f64,
    pub reference_heights: HeightsJson,
    pub body: BodySummary,
    pub choices: CriticalChoices,
    /// Degrees, input order.
    pub increments: PostureAngles,
    /// m
    pub band: f64,
    /// N; null when swept without a load.
    pub load: Option<f64>,
    /// N
    pub limit: f64,
    /// Grid postures considered (all of them).
    pub considered: u64,
    /// Of those, the ones that reached the innermost loop.
    pub visited: u64,
    /// Postures that passed every filter with the grip in the range.
    pub kept: u64,
    pub elapsed_seconds: f64,
    pub bands: Vec<BandJson>,
    pub critical: CriticalJson,
}

#[derive(Debug, Serialize)]
pub struct HeightsJson {
    pub floor: f64,
    pub knuckle: f64,
    pub shoulder: f64,
    pub reach: f64,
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
}

#[derive(Debug, Serialize)]
pub struct BandJson {
    pub grip_low: f64,
    pub grip_high: f64,
    pub kept: u64,
    /// The highest compression at the load.
    pub worst: Option<ExtremeJson>,
    /// The most favourable posture: the largest safe load.
    pub best: Option<ExtremeJson>,
    /// The largest load safe in every kept posture of the band (its `max_load`), and the
    /// posture that limits it.
    pub safe_in_every: Option<ExtremeJson>,
}

/// A posture singled out, with both of its figures.
#[derive(Debug, Serialize)]
pub struct ExtremeJson {
    pub posture: PostureAngles,
    /// N, at the load.
    pub compression: f64,
    /// N, the largest safe load in this posture; null when every load is safe or none is
    /// (see `max_load_status`).
    pub max_load: Option<f64>,
    /// `limited`, `unlimited` or `none`.
    pub max_load_status: &'static str,
    /// m above the floor.
    pub grip_height: f64,
}

/// A critical posture.
#[derive(Debug, Serialize)]
pub struct CriticalPostureJson {
    pub posture: PostureAngles,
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

fn extreme_json(e: &Extreme) -> ExtremeJson {
    let (max_load, status) = load_status(e.max_load);
    ExtremeJson {
        posture: e.posture.into(),
        compression: e.compression,
        max_load,
        max_load_status: status,
        grip_height: e.grip_height,
    }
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

pub fn to_json(body: &Body, options: &Options, r: &SweepResult, elapsed: f64) -> CriticalReport {
    let a = &body.anthropometry;
    let inc = r.spec.increments.0;
    CriticalReport {
        schema: SCHEMA,
        range: r.spec.range.name(),
        grip_low: r.grip_low,
        grip_high: r.grip_high,
        reference_heights: HeightsJson {
            floor: r.heights.floor,
            knuckle: r.heights.knuckle,
            shoulder: r.heights.shoulder,
            reach: r.heights.reach,
        },
        body: BodySummary {
            sex: a.sex.name(),
            mass: a.mass,
            stature: a.stature,
        },
        choices: CriticalChoices {
            trunk_split: options.trunk_split.name(),
            limit: options.limit.name(),
            clearance: r.spec.clearance.name(),
        },
        increments: PostureAngles {
            theta1: inc[0],
            theta2: inc[1],
            theta8: inc[2],
            theta5: inc[3],
            theta6: inc[4],
            theta7: inc[5],
        },
        band: r.spec.band,
        load: r.spec.load,
        limit: r.limit,
        considered: r.considered,
        visited: r.visited,
        kept: r.kept,
        elapsed_seconds: elapsed,
        bands: r
            .bands
            .iter()
            .map(|b| BandJson {
                grip_low: b.band.low,
                grip_high: b.band.high,
                kept: b.kept,
                worst: b.worst.as_ref().map(extreme_json),
                best: b.best.as_ref().map(extreme_json),
                safe_in_every: b.safe_in_every.as_ref().map(extreme_json),
            })
            .collect(),
        critical: CriticalJson {
            total: r.critical_total,
            cap: r.spec.critical_cap,
            postures: r
                .critical
                .iter()
                .map(|c| CriticalPostureJson {
                    posture: c.posture.into(),
                    compression: c.compression,
                    grip_height: c.grip_height,
                })
                .collect(),
        },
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

pub fn to_text(
    body: &Body,
    options: &Options,
    r: &SweepResult,
    elapsed: f64,
    units: Units,
) -> String {
    let (len, force) = (units.length(), units.force());
    let mut s = String::new();
    let _ = writeln!(
        s,
        "sagittal — Khalil & Ramadan (1988), critical postures of a lift (menu option 5)"
    );
    let a = &body.anthropometry;
    let _ = writeln!(
        s,
        "Range {}: grip {:.3}–{:.3} {} above the floor (knuckle {:.3}, shoulder {:.3}, reach {:.3})",
        r.spec.range.name(),
        len.to_user(r.grip_low),
        len.to_user(r.grip_high),
        len.symbol,
        len.to_user(r.heights.knuckle),
        len.to_user(r.heights.shoulder),
        len.to_user(r.heights.reach),
    );
    let _ = writeln!(
        s,
        "Body {}, stature {:.3} {}; trunk split {}, clearance {}, limit {:.0} {}; load {}",
        a.sex.name(),
        len.to_user(a.stature),
        len.symbol,
        options.trunk_split.name(),
        r.spec.clearance.name(),
        force.to_user(r.limit),
        force.symbol,
        match r.spec.load {
            Some(w) => format!("{:.1} {}", force.to_user(w), force.symbol),
            None => "none (body alone)".into(),
        }
    );
    let _ = writeln!(
        s,
        "Increments (deg) {}; {} grid postures considered, {} kept, in {:.2} s ({:.3e} per second)",
        r.spec.increments.0.map(|v| format!("{v}")).join(","),
        r.considered,
        r.kept,
        elapsed,
        r.considered as f64 / elapsed.max(1e-9)
    );
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "{:>15} {:>10} {:>9}  {:<28} {:>9}  {:<28} {:>9}",
        format!("grip ({})", len.symbol),
        "kept",
        format!("worst {}", force.symbol),
        "worst posture",
        format!("best {}", force.symbol),
        "most favourable posture",
        format!("all {}", force.symbol),
    );
    for b in &r.bands {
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
        let (bl, bp) = b.best.map_or(("—".into(), "—".into()), |w| {
            (load_text(w.max_load, units), angles(&w.posture))
        });
        let every = b
            .safe_in_every
            .map_or("—".into(), |w| load_text(w.max_load, units));
        let _ = writeln!(
            s,
            "{band:>15} {:>10} {wc:>9}  {wp:<28} {bl:>9}  {bp:<28} {every:>9}",
            b.kept
        );
    }
    let _ = writeln!(s);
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
    let _ = writeln!(
        s,
        "Columns: worst = highest compression at the load; best = largest safe load (the most \
         favourable posture); all = the largest load safe in every kept posture of the band."
    );
    s
}

/// The SVG: per band, the worst posture's compression (the upper envelope) against grip
/// height with the limit, and beside it the overall worst posture as a stick figure.
pub fn write_plot(path: &Path, body: &Body, options: &Options, r: &SweepResult) -> Result<()> {
    let points: Vec<(f64, f64)> = r
        .bands
        .iter()
        .filter_map(|b| {
            b.worst
                .map(|w| (0.5 * (b.band.low + b.band.high), w.compression))
        })
        .collect();
    let worst = r
        .bands
        .iter()
        .filter_map(|b| b.worst)
        .max_by(|a, b| a.compression.total_cmp(&b.compression));
    let y_max = points.iter().map(|p| p.1).fold(r.limit, f64::max).max(1.0) * 1.1;
    let y_min = points.iter().map(|p| p.1).fold(0.0, f64::min);

    let root = SVGBackend::new(path, (1000, 560)).into_drawing_area();
    root.fill(&WHITE)?;
    let (left, right) = root.split_horizontally(640);
    let mut chart = ChartBuilder::on(&left)
        .caption(
            format!(
                "{}: worst L5/S1 compression per {:.0} cm band",
                r.spec.range.name(),
                r.spec.band * 100.0
            ),
            ("sans-serif", 18),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(r.grip_low..r.grip_high.max(r.grip_low + 1e-3), y_min..y_max)?;
    chart
        .configure_mesh()
        .x_desc("grip height above the floor (m)")
        .y_desc("compression (N)")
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
            [(r.grip_low, r.limit), (r.grip_high, r.limit)],
            RED.stroke_width(2),
        ))?
        .label(format!("limit {:.0} N", r.limit))
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;

    if let Some(w) = worst {
        let e = evaluate_static(body, &w.posture, r.load, options)?;
        draw_stick(
            &right,
            &e.kinematics,
            &format!(
                "worst: {:.0} N at grip {:.2} m; posture {}",
                w.compression,
                w.grip_height,
                angles(&w.posture)
            ),
        )?;
    }
    root.present()?;
    Ok(())
}

fn draw_stick<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    k: &Kinematics,
    caption: &str,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let (w, h) = area.dim_in_pixel();
    let distal = k.distal();
    let pts: Vec<_> = k.proximal.iter().chain(distal.iter()).collect();
    let (mut lo, mut hi) = ((f64::MAX, f64::MAX), (f64::MIN, f64::MIN));
    for p in &pts {
        lo = (lo.0.min(p.x), lo.1.min(p.y));
        hi = (hi.0.max(p.x), hi.1.max(p.y));
    }
    let scale = ((w as f64 - 40.0) / (hi.0 - lo.0).max(0.1))
        .min((h as f64 - 80.0) / (hi.1 - lo.1).max(0.1));
    let px = |x: f64, y: f64| {
        (
            (20.0 + (x - lo.0) * scale) as i32,
            (60.0 + (hi.1 - y) * scale) as i32,
        )
    };
    area.draw(&Text::new(
        caption.to_string(),
        (8, 12),
        ("sans-serif", 12).into_font(),
    ))
    .map_err(|e| anyhow::anyhow!("{e}"))?;
    for link in Link::ALL {
        let i = link.index();
        area.draw(&PathElement::new(
            vec![
                px(k.proximal[i].x, k.proximal[i].y),
                px(k.distal()[i].x, k.distal()[i].y),
            ],
            BLACK.stroke_width(4),
        ))
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    }
    area.draw(&Circle::new(px(k.grip.x, k.grip.y), 5, RED.filled()))
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    Ok(())
}
