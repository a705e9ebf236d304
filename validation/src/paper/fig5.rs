//! Case study 1 (the paper's Fig. 5) as docs/model.md reads it: a 50th-percentile male stoop lift,
//! legs upright (θ1 = θ2 = 90°), arms hanging (−90°), 300 N in the hands, only the trunk angle
//! moving from 0° (horizontal) to 80° along the Slote–Stone law; the compression at L5/S1
//! statically and dynamically at trunk mean velocities of 25 and 40 deg/s, against the trunk
//! angle. The five discrete angles of the paper are 0, 20, 40, 60 and 80°.

use sagittal_model::anthropometry::{Percentile, PresetSet, Sex};
use sagittal_model::motion::cycloid_phase;
use sagittal_model::motion_analysis::analyse;
use sagittal_model::{evaluate_static, Body, ModelError, Motion, Options, Posture, SegmentChoices};
use serde::Serialize;

pub const LOAD: f64 = 300.0;
pub const START: f64 = 0.0;
pub const END: f64 = 80.0;
pub const SPEEDS: [f64; 2] = [25.0, 40.0];
pub const PAPER_ANGLES: [f64; 5] = [0.0, 20.0, 40.0, 60.0, 80.0];

pub fn stoop(theta8: f64) -> Posture {
    Posture {
        theta8,
        ..Posture::UPRIGHT
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct Fig5Point {
    /// Trunk angle θ8, degrees.
    pub trunk_angle: f64,
    /// Static compression, N.
    pub static_compression: f64,
    /// Dynamic compression at each speed of [`SPEEDS`], N, with the instant, s.
    pub dynamic: Vec<DynamicPoint>,
}

#[derive(Debug, Clone, Serialize)]
pub struct DynamicPoint {
    /// deg/s
    pub mean_velocity: f64,
    /// s
    pub t: f64,
    /// Phase of the lift, 0 at the start, 1 at the end.
    pub phase: f64,
    pub compression: f64,
    /// Trunk angular velocity and acceleration there, deg/s and deg/s².
    pub omega: f64,
    pub alpha: f64,
}

#[derive(Debug, Serialize)]
pub struct Fig5Report {
    pub schema: &'static str,
    pub load: f64,
    pub limit: f64,
    /// At the paper's five angles.
    pub paper_angles: Vec<Fig5Point>,
    /// Every degree, for the curves.
    pub curve: Vec<Fig5Point>,
    /// Per speed: the peak dynamic compression and the trunk angle where it occurs.
    pub peaks: Vec<Fig5Peak>,
    pub static_peak: Fig5Peak,
}

#[derive(Debug, Clone, Serialize)]
pub struct Fig5Peak {
    pub mean_velocity: Option<f64>,
    pub trunk_angle: f64,
    pub phase: f64,
    pub compression: f64,
}

pub fn body() -> Result<Body, ModelError> {
    Body::preset(
        Sex::Male,
        Percentile::P50,
        PresetSet::NhanesII,
        SegmentChoices::default(),
    )
}

/// The points at the given trunk angles.
pub fn points(body: &Body, angles: &[f64]) -> Result<Vec<Fig5Point>, ModelError> {
    let options = Options::default();
    let motions: Vec<Motion> = SPEEDS
        .iter()
        .map(|&v| Motion::with_mean_trunk_velocity(&stoop(START), &stoop(END), v))
        .collect::<Result<_, _>>()?;
    angles
        .iter()
        .map(|&angle| {
            let st = evaluate_static(body, &stoop(angle), LOAD, &options)?;
            let phase = cycloid_phase((angle - START) / (END - START));
            let dynamic = SPEEDS
                .iter()
                .zip(&motions)
                .map(|(&v, m)| {
                    let t = m.start_time() + phase * m.duration();
                    let a = analyse(body, m, &[t], LOAD, &options)?;
                    let i = &a.instants[0];
                    Ok(DynamicPoint {
                        mean_velocity: v,
                        t,
                        phase,
                        compression: i.evaluation.l5s1.compression,
                        omega: i.motion.omega[4].to_degrees(),
                        alpha: i.motion.alpha[4].to_degrees(),
                    })
                })
                .collect::<Result<_, ModelError>>()?;
            Ok(Fig5Point {
                trunk_angle: angle,
                static_compression: st.l5s1.compression,
                dynamic,
            })
        })
        .collect()
}

pub fn report() -> Result<Fig5Report, ModelError> {
    let body = body()?;
    let paper_angles = points(&body, &PAPER_ANGLES)?;
    let degrees: Vec<f64> = (0..=80).map(f64::from).collect();
    let curve = points(&body, &degrees)?;
    let peak_of = |k: Option<usize>| {
        let best = curve
            .iter()
            .max_by(|a, b| {
                let ca = k.map_or(a.static_compression, |k| a.dynamic[k].compression);
                let cb = k.map_or(b.static_compression, |k| b.dynamic[k].compression);
                ca.total_cmp(&cb)
            })
            .expect("points");
        Fig5Peak {
            mean_velocity: k.map(|k| SPEEDS[k]),
            trunk_angle: best.trunk_angle,
            phase: cycloid_phase((best.trunk_angle - START) / (END - START)),
            compression: k.map_or(best.static_compression, |k| best.dynamic[k].compression),
        }
    };
    let limit = evaluate_static(&body, &stoop(0.0), 0.0, &Options::default())?
        .l5s1
        .limit;
    Ok(Fig5Report {
        schema: "sagittal/reproduce-fig5/1",
        load: LOAD,
        limit,
        paper_angles,
        peaks: (0..SPEEDS.len()).map(|k| peak_of(Some(k))).collect(),
        static_peak: peak_of(None),
        curve,
    })
}

/// The human table.
pub fn text(r: &Fig5Report) -> String {
    use std::fmt::Write as _;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Khalil & Ramadan (1988), case study 1 (Fig. 5): stoop lift, 50th-percentile male, {} N",
        r.load
    );
    let _ = writeln!(s, "legs upright, arms hanging, trunk 0° → 80° along the Slote–Stone law; L5/S1 compression, N (limit {:.0} N)\n", r.limit);
    let _ = writeln!(
        s,
        "{:>12} {:>10} {:>17} {:>17}",
        "trunk (deg)", "static", "dynamic 25 deg/s", "dynamic 40 deg/s"
    );
    for p in &r.paper_angles {
        let _ = write!(s, "{:>12.0} {:>10.1}", p.trunk_angle, p.static_compression);
        for d in &p.dynamic {
            let _ = write!(
                s,
                " {:>9.1} ({:+5.1}%)",
                d.compression,
                100.0 * (d.compression / p.static_compression - 1.0)
            );
        }
        let _ = writeln!(s);
    }
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "peak static:  {:.1} N at {}°",
        r.static_peak.compression, r.static_peak.trunk_angle
    );
    for p in &r.peaks {
        let _ = writeln!(
            s,
            "peak {} deg/s: {:.1} N at {}° (phase {:.2} of the lift)",
            p.mean_velocity.unwrap_or_default(),
            p.compression,
            p.trunk_angle,
            p.phase
        );
    }
    s
}
