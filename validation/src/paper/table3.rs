//! Reproduction of the paper's published results. Case study 2, Table 3: the largest static
//! load of five postures for the 50th-percentile male and female, as docs/model.md reads the
//! scanned table, against the project's value under each trunk-split reading and both
//! anthropometry sets. The paper's anthropometry is not given, so the ratios are findings, not
//! targets: nothing here is tuned to them.

use std::fmt::Write as _;

use sagittal_model::anthropometry::{Percentile, PresetSet, Sex};
use sagittal_model::evaluation::resolve_posture;
use sagittal_model::posture::range_of_motion_violation;
use sagittal_model::{
    evaluate_static, Body, MaxLoad, ModelError, Options, Posture, SegmentChoices, TrunkSplit,
};
use serde::Serialize;

/// One row of Table 3 (docs/model.md's reading): the six angles and the paper's loads, N.
pub struct Table3Row {
    pub posture: [f64; 6],
    pub male: f64,
    pub female: f64,
}

pub const TABLE3: [Table3Row; 5] = [
    Table3Row {
        posture: [80.0, 145.0, 55.0, -100.0, -60.0, -60.0],
        male: 453.1,
        female: 261.9,
    },
    Table3Row {
        posture: [75.0, 135.0, 15.0, -80.0, -80.0, -80.0],
        male: 330.9,
        female: 177.3,
    },
    Table3Row {
        posture: [60.0, 200.0, 50.0, -110.0, -20.0, -20.0],
        male: 331.0,
        female: 190.8,
    },
    Table3Row {
        posture: [90.0, 90.0, 90.0, -45.0, 60.0, 60.0],
        male: 498.1,
        female: 310.4,
    },
    Table3Row {
        posture: [90.0, 100.0, 100.0, -90.0, -20.0, -20.0],
        male: 434.3,
        female: 267.8,
    },
];

/// A reading of the paper: one trunk split with one anthropometry set.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Reading {
    pub trunk_split: &'static str,
    pub anthropometry: &'static str,
}

#[derive(Debug, Serialize)]
pub struct ReadingValue {
    #[serde(flatten)]
    pub reading: Reading,
    /// N; null where no load is safe or every load is.
    pub max_load: Option<f64>,
    /// Project over paper.
    pub ratio: Option<f64>,
    /// The joint outside its range of motion under this reading, if any (evaluated anyway).
    pub outside_range_of_motion: Option<String>,
}

#[derive(Debug, Serialize)]
pub struct Table3Entry {
    pub row: usize,
    pub sex: &'static str,
    pub posture: [f64; 6],
    pub paper: f64,
    pub readings: Vec<ReadingValue>,
}

#[derive(Debug, Serialize)]
pub struct Table3Report {
    pub schema: &'static str,
    pub entries: Vec<Table3Entry>,
    /// Per reading, over all ten entries: the mean of |ln(ratio)| (0 is exact agreement) and
    /// the mean ratio.
    pub summary: Vec<ReadingSummary>,
}

#[derive(Debug, Serialize)]
pub struct ReadingSummary {
    #[serde(flatten)]
    pub reading: Reading,
    pub mean_abs_log_ratio: f64,
    pub mean_ratio: f64,
    pub worst_ratio: f64,
}

const SPLITS: [TrunkSplit; 2] = [TrunkSplit::Rigid, TrunkSplit::PelvicRhythm];
const SETS: [PresetSet; 2] = [PresetSet::NhanesII, PresetSet::Nhanes2016];

fn body(sex: Sex, set: PresetSet) -> Result<Body, ModelError> {
    Body::preset(sex, Percentile::P50, set, SegmentChoices::default())
}

/// Table 3 under every reading.
pub fn table3() -> Result<Table3Report, ModelError> {
    let mut entries = Vec::new();
    for (r, row) in TABLE3.iter().enumerate() {
        for (sex, paper) in [(Sex::Male, row.male), (Sex::Female, row.female)] {
            let posture = Posture::from_array(row.posture)?;
            let mut readings = Vec::new();
            for set in SETS {
                let body = body(sex, set)?;
                for split in SPLITS {
                    let options = Options {
                        trunk_split: split,
                        allow_any_posture: true,
                        ..Options::default()
                    };
                    let angles = resolve_posture(&body, &posture, &options)?;
                    let outside = range_of_motion_violation(&angles, posture.theta8)
                        .map(|(range, a)| format!("{} {a:.1}°", range.joint));
                    let e = evaluate_static(&body, &posture, 0.0, &options)?;
                    let max_load = match e.safe_loads().max_load() {
                        MaxLoad::Largest(w) => Some(w),
                        _ => None,
                    };
                    readings.push(ReadingValue {
                        reading: Reading {
                            trunk_split: split.name(),
                            anthropometry: set.name(),
                        },
                        max_load,
                        ratio: max_load.map(|w| w / paper),
                        outside_range_of_motion: outside,
                    });
                }
            }
            entries.push(Table3Entry {
                row: r + 1,
                sex: sex.name(),
                posture: row.posture,
                paper,
                readings,
            });
        }
    }
    let summary = (0..entries[0].readings.len())
        .map(|i| {
            let ratios: Vec<f64> = entries.iter().filter_map(|e| e.readings[i].ratio).collect();
            let n = ratios.len().max(1) as f64;
            ReadingSummary {
                reading: entries[0].readings[i].reading,
                mean_abs_log_ratio: ratios.iter().map(|r| r.ln().abs()).sum::<f64>() / n,
                mean_ratio: ratios.iter().sum::<f64>() / n,
                worst_ratio: ratios
                    .iter()
                    .copied()
                    .max_by(|a, b| a.ln().abs().total_cmp(&b.ln().abs()))
                    .unwrap_or(f64::NAN),
            }
        })
        .collect();
    Ok(Table3Report {
        schema: "sagittal/reproduce-table3/1",
        entries,
        summary,
    })
}

/// The human table.
pub fn table3_text(report: &Table3Report) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Khalil & Ramadan (1988), case study 2, Table 3: largest static load, N (ratio to the paper)"
    );
    let _ = writeln!(
        s,
        "50th-percentile bodies; every other choice at docs/model.md's default; limit Chaffin (5670 N male, 3394 N female)"
    );
    let _ = writeln!(s);
    let _ = write!(
        s,
        "{:<4} {:<7} {:<30} {:>7}",
        "row", "sex", "posture θ1,θ2,θ8,θ5,θ6,θ7", "paper"
    );
    for r in &report.entries[0].readings {
        let _ = write!(
            s,
            " {:>21}",
            format!("{}/{}", r.reading.trunk_split, r.reading.anthropometry)
        );
    }
    let _ = writeln!(s);
    for e in &report.entries {
        let posture = e.posture.map(|v| format!("{v}")).join(",");
        let _ = write!(
            s,
            "{:<4} {:<7} {:<30} {:>7.1}",
            e.row, e.sex, posture, e.paper
        );
        for r in &e.readings {
            let cell = match (r.max_load, r.ratio) {
                (Some(w), Some(q)) => format!(
                    "{w:.1} ({q:.2}){}",
                    if r.outside_range_of_motion.is_some() {
                        "*"
                    } else {
                        ""
                    }
                ),
                _ => "none".into(),
            };
            let _ = write!(s, " {cell:>21}");
        }
        let _ = writeln!(s);
    }
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "{:<34} {:>12} {:>10} {:>10}",
        "reading", "mean|ln q|", "mean q", "worst q"
    );
    for r in &report.summary {
        let _ = writeln!(
            s,
            "{:<34} {:>12.3} {:>10.3} {:>10.3}",
            format!("{}/{}", r.reading.trunk_split, r.reading.anthropometry),
            r.mean_abs_log_ratio,
            r.mean_ratio,
            r.worst_ratio
        );
    }
    let outside: Vec<String> = report
        .entries
        .iter()
        .flat_map(|e| {
            e.readings.iter().filter_map(move |r| {
                r.outside_range_of_motion.as_ref().map(|o| {
                    format!(
                        "row {} {} {}/{}: {o}",
                        e.row, e.sex, r.reading.trunk_split, r.reading.anthropometry
                    )
                })
            })
        })
        .collect();
    if !outside.is_empty() {
        let _ = writeln!(
            s,
            "\n* outside the ranges of motion under that reading (evaluated anyway):"
        );
        for o in outside {
            let _ = writeln!(s, "  {o}");
        }
    }
    s
}
