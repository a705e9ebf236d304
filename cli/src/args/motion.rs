//! Motion input for the dynamic mode: `--from/--to` with `--duration` or `--mean-velocity`, or
//! a file of sampled postures (CSV `t,theta1,theta2,theta8,theta5,theta6,theta7`, JSON, an
//! array of objects with those keys, or an OpenSim motion, [`crate::args::opensim`]), fitted
//! by the chosen motion fit; and the sampling. Errors name the option, or the file's line and
//! column.

use std::path::Path;

use sagittal_model::motion::{FitResidual, Motion, MotionFit, PostureSample, Sampling};
use sagittal_model::opensim::{Coordinate, OpenSimModel};
use sagittal_model::{Body, Field, Options, Posture, TrunkSplit};
use serde::Deserialize;

use crate::args::fields::named;
use crate::args::inputs::{check_angle, parse_number, posture_of, InputError};
use crate::args::opensim::{self, OpenSimMotion, Reading};
use crate::args::{MotionArgs, MotionFitArg, OpenSimModelArg};
use crate::limits::{
    self, shown, DURATION_RANGE_S, MAX_INSTANTS, MAX_MOTION_BYTES, MAX_MOTION_ROWS,
    MIN_SAMPLE_SPACING_S,
};
use crate::units::Units;

/// The column names of a motion file, in order.
pub const COLUMNS: [&str; 7] = [
    "t", "theta1", "theta2", "theta8", "theta5", "theta6", "theta7",
];

/// The instants printed for a from–to motion when neither `--samples` nor `--step` is given.
pub const DEFAULT_SAMPLES: usize = 5;

/// A motion with where it came from.
pub struct MotionInput {
    pub motion: Motion,
    /// `from-to` or `samples`.
    pub form: &'static str,
    /// Present for a fitted motion.
    pub residual: Option<FitResidual>,
    /// The instants to print: `--samples` or `--step`, else the file's own timestamps for a
    /// motion file and [`DEFAULT_SAMPLES`] for a from–to motion. (The peak and the safe load
    /// are searched over the whole motion whatever these are.)
    pub times: Vec<f64>,
    /// For an OpenSim motion: whose conventions it was read under and what the reading found.
    pub opensim: Option<(OpenSimModel, OpenSimMotion)>,
    /// Whose conventions the motion is read or written in as OpenSim coordinates
    /// (`--opensim-model`).
    pub opensim_model: OpenSimModel,
}

/// The OpenSim model whose conventions `--opensim-model` names (rajagopal2016 by default).
pub fn opensim_model(arg: Option<OpenSimModelArg>) -> OpenSimModel {
    match arg {
        None | Some(OpenSimModelArg::Rajagopal2016) => OpenSimModel::Rajagopal2016,
        Some(OpenSimModelArg::Gait2392) => OpenSimModel::Gait2392,
    }
}

/// `--opensim-fixed NAME=DEGREES[,NAME=DEGREES…]`: constants for coordinates a file lacks.
pub fn opensim_fixed(text: &str) -> Result<Vec<(Coordinate, f64)>, InputError> {
    let names: Vec<&str> = Coordinate::ALL.iter().map(|c| c.name()).collect();
    let mut fixed: Vec<(Coordinate, f64)> = vec![];
    for part in text.split(',') {
        let Some((name, value)) = part.split_once('=') else {
            return Err(InputError::new(
                "--opensim-fixed",
                format!("'{part}'"),
                "NAME=DEGREES pairs separated by commas, e.g. arm_flex_r=0,elbow_flex_r=0",
            ));
        };
        let Some(c) = Coordinate::named(name.trim()) else {
            return Err(InputError::new(
                "--opensim-fixed",
                format!("'{}'", name.trim()),
                format!("one of the coordinates {}", names.join(", ")),
            ));
        };
        if fixed.iter().any(|(f, _)| *f == c) {
            return Err(InputError::new(
                "--opensim-fixed",
                c.name(),
                "each coordinate once",
            ));
        }
        let field = format!("--opensim-fixed {}", c.name());
        let v = parse_number(&field, value)?;
        check_angle(&field, v)?;
        fixed.push((c, v));
    }
    Ok(fixed)
}

/// The motion and its sampling from the command line, for `body` under `options` (an OpenSim
/// motion's trunk angle depends on the body's trunk lengths, and its trunk links on the
/// split); `writes_opensim` says whether OpenSim files are written (`--sto`, `--mot`), whose
/// knee sign is `--opensim-model`'s.
pub fn motion(
    args: &MotionArgs,
    body: &Body,
    options: &Options,
    writes_opensim: bool,
) -> Result<MotionInput, InputError> {
    // Options that the chosen form would ignore are refused, not dropped.
    if let Some(p) = &args.smoothing {
        if args.motion_fit != MotionFitArg::Spline {
            return Err(InputError::new(
                "--smoothing",
                format!("'{p}'"),
                "no --smoothing without --motion-fit spline (the Slote–Stone fit has none)",
            ));
        }
    }
    if args.motion_fit == MotionFitArg::Spline && args.motion.is_none() {
        return Err(InputError::new(
            "--motion-fit",
            "spline",
            "a fit of sampled postures only: --motion FILE with it",
        ));
    }
    // With a motion file, the instants printed default to the file's own timestamps.
    let mut file_times = None;
    let mut opensim_motion = None;
    let model = opensim_model(args.opensim_model);
    let fixed = args
        .opensim_fixed
        .as_deref()
        .map(opensim_fixed)
        .transpose()?;
    let (motion, form, residual) = match (&args.from, &args.to, &args.motion) {
        (Some(from), Some(to), None) => {
            let from = posture_of("--from", from)?;
            let to = posture_of("--to", to)?;
            let motion = match (&args.duration, &args.mean_velocity) {
                (Some(d), None) => {
                    let duration = parse_number("--duration", d)?;
                    check_duration("--duration", shown(duration), duration)?;
                    Motion::slote_stone(&from, &to, duration).map_err(|e| named(e, Units::Si))?
                }
                (None, Some(v)) => {
                    let velocity = parse_number("--mean-velocity", v)?;
                    let motion = Motion::with_mean_trunk_velocity(&from, &to, velocity).map_err(
                        |e| match e.field {
                            // The time it implies is out of f64's range (a velocity of 5e-324).
                            Field::Duration => check_duration(
                                "--mean-velocity",
                                shown(velocity),
                                e.value.parse().unwrap_or(f64::INFINITY),
                            )
                            .err()
                            .unwrap_or_else(|| named(e, Units::Si)),
                            _ => named(e, Units::Si),
                        },
                    )?;
                    // The time it implies: |Δθ8| / the velocity.
                    check_duration("--mean-velocity", shown(velocity), motion.duration())?;
                    motion
                }
                _ => {
                    return Err(InputError::new(
                        "--from/--to",
                        "no movement time",
                        "--duration SECONDS or --mean-velocity DEG_PER_S",
                    ))
                }
            };
            (motion, "from-to", None)
        }
        (None, None, Some(path)) => {
            if args.duration.is_some() || args.mean_velocity.is_some() {
                return Err(InputError::new(
                    "--motion",
                    path.display(),
                    "no --duration or --mean-velocity with a motion file (its times set the duration)",
                ));
            }
            let l = &body.anthropometry.lengths;
            let reading = Reading {
                model,
                fixed: fixed.clone().unwrap_or_default(),
            };
            let (samples, opensim) = read_motion(path, &reading, l.pelvis / l.torso)?;
            file_times = Some(samples.iter().map(|s| s.t).collect::<Vec<f64>>());
            let fit = match args.motion_fit {
                MotionFitArg::SloteStone => MotionFit::SloteStone,
                MotionFitArg::Spline => MotionFit::Spline {
                    smoothing: args
                        .smoothing
                        .as_deref()
                        .map(|s| parse_number("--smoothing", s))
                        .transpose()?,
                },
            };
            let span = samples[samples.len() - 1].t - samples[0].t;
            check_duration(
                &format!("--motion {}", path.display()),
                format!("samples over {} s", shown(span)),
                span,
            )?;
            let fitted = match (&opensim, options.trunk_split) {
                (Some(o), TrunkSplit::Measured) => {
                    if !o.measures_lumbar {
                        return Err(InputError::new(
                            "--trunk-split",
                            "measured",
                            format!(
                                "an OpenSim motion with lumbar_extension or per-level lumbar \
                                 coordinates ({} has neither)",
                                path.display()
                            ),
                        ));
                    }
                    Motion::fit_measured_trunk(&samples, &o.lumbar, fit)
                }
                _ => Motion::fit(&samples, fit),
            };
            let (motion, residual) = fitted.map_err(|e| named(e, Units::Si))?;
            opensim_motion = opensim.map(|o| (model, o));
            (motion, "samples", Some(residual))
        }
        _ => {
            return Err(InputError::new(
                "motion",
                "none given",
                "--from ANGLES --to ANGLES with --duration or --mean-velocity, or --motion FILE",
            ))
        }
    };
    let sampling = match (&args.samples, &args.step) {
        (Some(n), None) => {
            let n = n.trim().parse::<usize>().map_err(|_| {
                InputError::new(
                    "--samples",
                    format!("'{n}'"),
                    "a whole number of instants, at least 2",
                )
            })?;
            limits::check("--samples", n, "instants", n as f64, MAX_INSTANTS)?;
            Sampling::Samples(n)
        }
        (None, Some(text)) => {
            let dt = parse_number("--step", text)?;
            // The instants a step implies, the end included; a step that is not a positive
            // number is the model's to refuse.
            if dt > 0.0 {
                let instants = (motion.duration() / dt).ceil() + 1.0;
                limits::check("--step", shown(dt), "instants", instants, MAX_INSTANTS)?;
            }
            Sampling::Step(dt)
        }
        _ => Sampling::Samples(DEFAULT_SAMPLES),
    };
    let times = match file_times {
        Some(times) if args.samples.is_none() && args.step.is_none() => times,
        _ => motion
            .sample_times(sampling)
            .map_err(|e| named(e, Units::Si))?,
    };
    // Options for an OpenSim motion are refused without one, not dropped.
    if opensim_motion.is_none() {
        for (given, option) in [
            (
                args.opensim_model.is_some() && !writes_opensim,
                "--opensim-model",
            ),
            (args.opensim_fixed.is_some(), "--opensim-fixed"),
        ] {
            if given {
                return Err(InputError::new(
                    option,
                    "given",
                    "an OpenSim motion (--motion FILE.mot or .sto) to read under it, or for \
                     --opensim-model, --sto or --mot FILE to write under it",
                ));
            }
        }
    }
    Ok(MotionInput {
        motion,
        form,
        residual,
        times,
        opensim: opensim_motion,
        opensim_model: model,
    })
}

/// Refuses a movement time outside [`DURATION_RANGE_S`]; `value` is what the user gave.
fn check_duration(
    field: &str,
    value: impl std::fmt::Display,
    duration: f64,
) -> Result<(), InputError> {
    let (low, high) = DURATION_RANGE_S;
    if (low..=high).contains(&duration) {
        return Ok(());
    }
    Err(InputError::new(
        field,
        value,
        format!("a movement time from {low} s to {high:.0} s (this gives {duration:.3e} s)"),
    ))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct JsonSample {
    t: f64,
    theta1: f64,
    theta2: f64,
    theta8: f64,
    theta5: f64,
    theta6: f64,
    theta7: f64,
}

/// Reads sampled postures from a motion file: JSON by its `.json` extension, OpenSim's format
/// by a `.mot` or `.sto` extension or an OpenSim header (a line `endheader`), else CSV. An
/// OpenSim motion is read under `reading` with `ratio` the body's pelvis over torso length,
/// and comes with what the reading found.
pub fn read_motion(
    path: &Path,
    reading: &Reading,
    ratio: f64,
) -> Result<(Vec<PostureSample>, Option<OpenSimMotion>), InputError> {
    let name = path.display().to_string();
    let bytes = crate::files::read_regular("--motion", path, MAX_MOTION_BYTES)?;
    let text = String::from_utf8(bytes)
        .map_err(|e| InputError::new("--motion", &name, format!("a UTF-8 text file ({e})")))?;
    // One rule for every motion file: a leading byte-order mark is not part of the text.
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    let extension = |x: &str| path.extension().is_some_and(|e| e.eq_ignore_ascii_case(x));
    let is_json = extension("json");
    if !is_json && (extension("mot") || extension("sto") || opensim::has_header(text)) {
        let source = format!("--motion {name}");
        let storage = opensim::parse(text, &source, opensim::used_column)?;
        let motion = opensim::motion(&storage, &source, reading, ratio)?;
        check_order(&motion.samples, &motion.places, &name, "time")?;
        return Ok((motion.samples.clone(), Some(motion)));
    }
    Ok((read_samples(text, &name, is_json)?, None))
}

/// Sampled postures from the text of a CSV or JSON file named `name`.
fn read_samples(text: &str, name: &str, is_json: bool) -> Result<Vec<PostureSample>, InputError> {
    let samples = if is_json {
        let rows: Vec<JsonSample> = serde_json::from_str(text).map_err(|e| {
            InputError::new(
                format!("--motion {name} line {} column {}", e.line(), e.column()),
                format!("{e}"),
                "a JSON array of {t, theta1, theta2, theta8, theta5, theta6, theta7} objects",
            )
        })?;
        check_rows(rows.len(), name)?;
        let labels: Vec<String> = (1..=rows.len())
            .map(|i| format!("--motion {name} sample {i}"))
            .collect();
        let samples = rows
            .iter()
            .zip(&labels)
            .map(|(r, at)| {
                sample(
                    &[
                        r.t, r.theta1, r.theta2, r.theta8, r.theta5, r.theta6, r.theta7,
                    ],
                    at,
                )
            })
            .collect::<Result<Vec<_>, _>>()?;
        (samples, labels)
    } else {
        read_csv(text, name)?
    };
    check_order(&samples.0, &samples.1, name, "t")?;
    Ok(samples.0)
}

/// The samples with, for each, where it is in the file (for messages).
type Located = (Vec<PostureSample>, Vec<String>);

fn read_csv(text: &str, name: &str) -> Result<Located, InputError> {
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let headers = reader
        .headers()
        .map_err(|e| InputError::new(format!("--motion {name} line 1"), e, "a CSV header"))?
        .clone();
    // sagittal's own formats name exactly their seven columns (JSON: keys), in any order; any
    // other is refused rather than ignored, as a misspelt one would be (docs/usage.md).
    for (i, h) in headers.iter().enumerate() {
        let what = if !COLUMNS.contains(&h) {
            "is not one of"
        } else if headers.iter().take(i).any(|g| g == h) {
            "repeats one of"
        } else {
            continue;
        };
        return Err(InputError::new(
            format!("--motion {name} line 1"),
            format!("column '{}'", h.chars().take(40).collect::<String>()),
            format!("a header of exactly t,theta1,theta2,theta8,theta5,theta6,theta7 in any order (it {what} them)"),
        ));
    }
    let columns: Vec<usize> = COLUMNS
        .iter()
        .map(|c| {
            headers.iter().position(|h| h == *c).ok_or_else(|| {
                InputError::new(
                    format!("--motion {name} line 1"),
                    format!("header '{}'", headers.iter().collect::<Vec<_>>().join(",")),
                    format!(
                        "a column named {c} (header t,theta1,theta2,theta8,theta5,theta6,theta7)"
                    ),
                )
            })
        })
        .collect::<Result<_, _>>()?;
    let mut samples = Vec::new();
    let mut labels = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| {
            let line = e.position().map(|p| p.line()).unwrap_or(0);
            InputError::new(
                format!("--motion {name} line {line}"),
                e,
                "a CSV row with one cell per column",
            )
        })?;
        let line = record.position().map(|p| p.line()).unwrap_or(0);
        let mut values = [0.0; 7];
        for (k, &col) in columns.iter().enumerate() {
            let cell = record.get(col).unwrap_or("");
            values[k] = match cell.parse::<f64>() {
                Ok(v) if v.is_finite() => v,
                _ => {
                    return Err(InputError::new(
                        format!("--motion {name} line {line} column {}", COLUMNS[k]),
                        format!("'{cell}'"),
                        "a finite number",
                    ))
                }
            };
        }
        let at = format!("--motion {name} line {line}");
        check_rows(samples.len() + 1, name)?;
        samples.push(sample(&values, &at)?);
        labels.push(at);
    }
    Ok((samples, labels))
}

/// Refuses a motion file of more than [`MAX_MOTION_ROWS`] samples.
fn check_rows(rows: usize, name: &str) -> Result<(), InputError> {
    if rows <= MAX_MOTION_ROWS {
        return Ok(());
    }
    Err(InputError::new(
        format!("--motion {name}"),
        format!("{rows} or more samples"),
        format!("at most {MAX_MOTION_ROWS} samples"),
    ))
}

fn sample(values: &[f64; 7], at: &str) -> Result<PostureSample, InputError> {
    if let Some(k) = values.iter().position(|v| !v.is_finite()) {
        return Err(InputError::new(
            format!("{at} {}", COLUMNS[k]),
            values[k],
            "a finite number",
        ));
    }
    for (k, &v) in values.iter().enumerate().skip(1) {
        check_angle(&format!("{at} {}", COLUMNS[k]), v)?;
    }
    let posture = Posture::from_array([
        values[1], values[2], values[3], values[4], values[5], values[6],
    ])?;
    Ok(PostureSample {
        t: values[0],
        posture,
    })
}

/// At least two samples, each `MIN_SAMPLE_SPACING_S` after the one before; `labels` say where
/// each is in the file, `time` is the time column's name.
fn check_order(
    samples: &[PostureSample],
    labels: &[String],
    name: &str,
    time: &str,
) -> Result<(), InputError> {
    if samples.len() < 2 {
        return Err(InputError::new(
            format!("--motion {name}"),
            format!("{} sample(s)", samples.len()),
            "at least two postures",
        ));
    }
    for (i, pair) in samples.windows(2).enumerate() {
        if pair[1].t - pair[0].t < MIN_SAMPLE_SPACING_S {
            return Err(InputError::new(
                format!("{} {time}", labels[i + 1]),
                shown(pair[1].t),
                format!(
                    "a time at least {MIN_SAMPLE_SPACING_S} s after the previous sample's {} s",
                    shown(pair[0].t)
                ),
            ));
        }
    }
    Ok(())
}
