//! `sagittal critical`: parse, search with a progress bar (the bound-pruned search, or every
//! posture with `--exhaustive`), print or write the report; with `--shard K/N` only that part
//! of the grid, printed as a part for `sagittal merge`, which rebuilds the report one run
//! prints. The search is `sagittal_model::critical`; the report is `crate::render::critical`.

use std::io::Write;
use std::path::Path;
use std::time::Instant;

use anyhow::Result;
use sagittal_model::critical::grid::{posture_of, BOUNDING_JOINT};
use sagittal_model::critical::{
    merge_pruned, merge_sweeps, pruned_search_shard, sweep_shard, Band, BandExtremes, BandResult,
    CriticalPosture, Extreme, Hold, Increments, LiftRange, PrunedResult, ReferenceHeights, Shard,
    SweepResult, SweepSpec,
};
use sagittal_model::posture::RANGES_OF_MOTION;
use sagittal_model::{evaluate_static, Body, Options};

use crate::error::InputError;
use sagittal_validation::cases;

use crate::args::critical::{band, increments, CriticalArgs};
use crate::args::fields;
use crate::args::inputs;
use crate::args::shard::{arguments_without_shard, shard};
use crate::files::{Files, OutputFile};
use crate::finite::check_output;
use crate::limits::{
    self, MAX_CRITICAL_LISTED, MAX_CRITICAL_POSTURES, MAX_PART_BYTES, MAX_PRUNED_POSTURES,
};
use crate::progress::{announce, progress_bar};
use crate::render::critical::{
    plot_svg, to_json, to_part, to_text, worst_overall, BandDetails, CriticalPart, ExtremeDetails,
    Outcome, PartBand, PartExtreme, ReportChoices, SCHEMA as CRITICAL_SCHEMA, TITLE,
};
use crate::render::part::{Part, ShardJson, SCHEMA, VERSION};
use crate::units::Units;

/// The model's inputs from the command's arguments.
struct Inputs {
    units: Units,
    body: Body,
    options: Options,
    spec: SweepSpec,
    choices: ReportChoices,
    /// The grid's postures, for the estimate said before a long search.
    postures: f64,
}

fn inputs(args: &CriticalArgs) -> Result<Inputs> {
    let units: Units = args.case.output.units.into();
    let range = LiftRange::from_name(&args.range)?;
    let increments = increments(&args.step)?;
    // The exhaustive sweep's time grows with the grid; the pruned search's far more slowly
    // (its memory with one angle's values), so it is allowed a grid a thousand times larger.
    let (limit, what) = if args.exhaustive {
        (
            MAX_CRITICAL_POSTURES,
            "grid postures of an exhaustive sweep",
        )
    } else {
        (MAX_PRUNED_POSTURES, "grid postures")
    };
    let postures = grid_postures(&increments);
    limits::check("--step", &args.step, what, postures, limit)?;
    limits::check(
        "--critical-cap",
        args.critical_cap,
        "critical postures listed",
        args.critical_cap as f64,
        MAX_CRITICAL_LISTED,
    )?;
    let band = band(args.band.as_deref(), units)?;
    let load = match &args.case.load {
        Some(text) => Some(inputs::load(Some(text), units)?),
        None => None,
    };
    let body = inputs::body(&args.case.body, &args.case.choices, units)?;
    let options = inputs::options(&args.case.choices, units, false)?;
    let spec = SweepSpec::new(
        range,
        increments,
        band,
        load,
        args.clearance.into(),
        args.critical_cap,
    )
    .map_err(|e| fields::named(e, units))?;
    let choices = inputs::load_choices(&args.case.choices);
    let spec = SweepSpec {
        hold: choices.hold,
        load_rule: choices.load_rule,
        ..spec
    };
    Ok(Inputs {
        units,
        body,
        options,
        spec,
        choices: ReportChoices {
            load_choices: choices,
            task: inputs::niosh_task(&args.case.niosh)?,
            shear_limit: options.shear_limit.newtons(),
        },
        postures,
    })
}

/// Runs `critical`.
pub fn run(args: &CriticalArgs, out: &mut dyn Write) -> Result<()> {
    let shard = match &args.shard {
        Some(text) => Some(shard(text)?),
        None => None,
    };
    if let (Some(_), Some(plot)) = (shard, &args.plot) {
        return Err(InputError::new(
            "--plot",
            plot.display(),
            "no --plot with --shard (every shard would draw its own part; plot an unsharded run)",
        )
        .into());
    }
    // The plot's path is checked, and its temporary made, before any work.
    let plot = Files::new().output_if("--plot", args.plot.as_deref())?;
    let inp = inputs(args)?;
    let count = shard.map_or(1, |s| s.count);
    let (work, seconds) = expected_work(
        inp.postures / count as f64,
        args.exhaustive,
        inp.choices.load_choices.hold,
    );
    announce("critical", &work, seconds);
    let bar = progress_bar(0);
    bar.set_message(match shard {
        Some(s) => format!("shard {}/{}", s.index, s.count),
        None => "postures".into(),
    });
    let progress = |done, total| {
        bar.set_length(total);
        bar.set_position(done);
    };
    let started = Instant::now();
    let part = shard.unwrap_or(Shard::WHOLE);
    let named = |e| fields::named(e, inp.units);
    let outcome = if args.exhaustive {
        Outcome::Exhaustive(
            sweep_shard(&inp.body, &inp.options, &inp.spec, part, &progress).map_err(named)?,
        )
    } else {
        Outcome::Pruned(
            pruned_search_shard(&inp.body, &inp.options, &inp.spec, part, &progress)
                .map_err(named)?,
        )
    };
    let elapsed = started.elapsed().as_secs_f64();
    bar.finish_and_clear();

    if let Some(s) = shard {
        let doc = Part {
            schema: SCHEMA.into(),
            version: VERSION.into(),
            command: "critical".into(),
            shard: ShardJson {
                index: s.index,
                count: s.count,
            },
            arguments: arguments_without_shard(std::env::args()),
            elapsed_seconds: elapsed,
            result: to_part(&outcome),
        };
        serde_json::to_writer(&mut *out, &doc)?;
        writeln!(out)?;
        return Ok(());
    }
    out.write_all(&render(args, &inp, &outcome, elapsed, plot)?)?;
    Ok(())
}

/// The output of an unsharded run (and the plot, if asked for).
fn render(
    args: &CriticalArgs,
    inp: &Inputs,
    outcome: &Outcome,
    elapsed: f64,
    plot: Option<OutputFile>,
) -> Result<Vec<u8>> {
    let details = band_details(inp, outcome)?;
    let document = to_json(
        &inp.body,
        &inp.options,
        outcome,
        &details,
        &inp.choices,
        elapsed,
    );
    check_output(&document)?;
    if let Some(plot) = plot {
        // The drawn posture's figure is computed here: rendering draws, it does not evaluate.
        let worst = worst_overall(outcome)
            .map(|w| evaluate_static(&inp.body, &w.posture, outcome.load(), &inp.options))
            .transpose()?;
        let svg = plot_svg(outcome, worst.as_ref().map(|e| &e.kinematics), inp.units)?;
        plot.write_bytes(svg.as_bytes())?;
    }
    let mut bytes = Vec::new();
    if args.case.output.json {
        serde_json::to_writer_pretty(&mut bytes, &document)?;
        writeln!(bytes)?;
    } else {
        let skipped_share = match outcome {
            Outcome::Pruned(r) => r.skipped_share(),
            Outcome::Exhaustive(_) => 0.0,
        };
        write!(
            bytes,
            "{}",
            to_text(
                &inp.body,
                &inp.options,
                outcome,
                &details,
                &inp.choices,
                elapsed,
                skipped_share,
                inp.units
            )
        )?;
    }
    Ok(bytes)
}

/// What the report says of each band's postures beyond the search's figures, computed on the
/// model's evaluation of each at the search's load: the limit that bounds its safe loads
/// (`--safe-load-by`) and the NIOSH equation with the range's travel as D.
fn band_details(inp: &Inputs, outcome: &Outcome) -> Result<Vec<BandDetails>> {
    let (low, high) = outcome.grip();
    let load = outcome.load();
    let detail = |e: Option<Extreme>| -> Result<Option<ExtremeDetails>> {
        let Some(e) = e else { return Ok(None) };
        let evaluation = evaluate_static(&inp.body, &e.posture, load, &inp.options)?;
        Ok(Some(ExtremeDetails {
            limited_by: evaluation
                .safe_loads_by(inp.options.safe_load_by)
                .limited_by,
            niosh: cases::niosh(
                &inp.body,
                &inp.choices.task,
                &evaluation.kinematics,
                None,
                Some((high - low, "the range")),
                load,
            )?,
        }))
    };
    outcome
        .bands()
        .iter()
        .map(|b| {
            Ok(BandDetails {
                worst: detail(b.worst)?,
                best: detail(b.best)?,
                safe_in_every: detail(b.safe_in_every)?,
            })
        })
        .collect()
}

/// The report of one unsharded run from the parts of `critical` (already checked to be the N
/// shards of one run with `args`), written to `out`. The wall time is the parts' sum.
pub fn merge(
    args: &CriticalArgs,
    parts: &[(&Path, Part<CriticalPart>)],
    files: &mut Files,
    out: &Path,
) -> Result<()> {
    // Like golden files: replaced only where nothing is or an earlier critical output is, and
    // never through a link leading out of its directory, a FIFO or a device.
    let dir = match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let (out, _) = files.replaceable("--out", dir, out, MAX_PART_BYTES, is_critical_output)?;
    let inp = inputs(args)?;
    let frame = RunFrame {
        spec: inp.spec,
        heights: ReferenceHeights::of(&inp.body),
        load: inp.spec.load.unwrap_or(0.0),
        limit: inp.options.limit.newtons(inp.body.anthropometry.sex),
    };
    let mut outcomes = Vec::new();
    for (path, p) in parts {
        let o =
            from_part(&p.result, &frame).map_err(|e| InputError::new("PART", path.display(), e))?;
        let bands = o.bands().len();
        let expected = frame.heights.bounds(frame.spec.range);
        let expected = ((expected.1 - expected.0) / frame.spec.band)
            .ceil()
            .max(1.0) as usize;
        if bands != expected {
            return Err(InputError::new(
                "PART",
                path.display(),
                format!("{expected} bands for this run's range and band (it has {bands})"),
            )
            .into());
        }
        outcomes.push(o);
    }
    let merged = match (args.exhaustive, &outcomes[..]) {
        (true, _) => {
            let all: Vec<_> = outcomes
                .iter()
                .filter_map(|o| match o {
                    Outcome::Exhaustive(r) => Some(r.clone()),
                    Outcome::Pruned(_) => None,
                })
                .collect();
            check_kind(parts, all.len())?;
            Outcome::Exhaustive(merge_sweeps(&all)?)
        }
        (false, _) => {
            let all: Vec<_> = outcomes
                .iter()
                .filter_map(|o| match o {
                    Outcome::Pruned(r) => Some(r.clone()),
                    Outcome::Exhaustive(_) => None,
                })
                .collect();
            check_kind(parts, all.len())?;
            Outcome::Pruned(merge_pruned(&all)?)
        }
    };
    let elapsed = parts.iter().map(|(_, p)| p.elapsed_seconds).sum();
    let plot = files.output_if("--plot", args.plot.as_deref())?;
    let bytes = render(args, &inp, &merged, elapsed, plot)?;
    out.write_bytes(&bytes)
}

/// What a search of `postures` grid postures does and how long it is expected to take, s.
/// The exhaustive sweep considers about 10^8 postures a second on two cores (1.9 × 10^8
/// unloaded, 3 × 10^7 loaded by other sessions, BENCHMARKS.md). The pruned search's time grows
/// as about the 0.63rd power of the grid (2° to 1° of floor–reach: a grid 61 times larger took
/// 12.6 to 14.5 times as long), from 41 s at the 1° grid of 4.66 × 10^12 postures under the
/// load rules (floor–reach at 1°, 5.74 × 10^12 postures, took 48.5 s without a load and 46.4 s
/// with 200 N on the idle machine, 2026-12-22). Held beside the legs no 25 cm rule prunes:
/// floor–reach at 2° with 200 N took 11.8 s against 2.56 s held in front, 4.6 times.
fn expected_work(postures: f64, exhaustive: bool, hold: Hold) -> (String, f64) {
    if exhaustive {
        let work = format!("{postures:.2e} grid postures (the exhaustive sweep)");
        (work, postures / 1e8)
    } else {
        let held = match hold {
            Hold::Front => 1.0,
            Hold::Sides => 4.6,
        };
        let work = format!("{postures:.2e} grid postures (the bound-pruned search)");
        (work, held * 41.0 * (postures / 4.66e12).powf(0.63))
    }
}

/// An upper estimate of the grid's size: each input angle's values over the span of the range
/// of motion that bounds it, multiplied (the grid steps each angle relative to the one before
/// it, so the product counts it to within the rounding at the ends).
fn grid_postures(increments: &Increments) -> f64 {
    BOUNDING_JOINT
        .iter()
        .zip(increments.0)
        .map(|(&joint, step)| {
            let r = &RANGES_OF_MOTION[joint];
            ((r.max - r.min) / step).floor() + 1.0
        })
        .product()
}

fn check_kind(parts: &[(&Path, Part<CriticalPart>)], matching: usize) -> Result<(), InputError> {
    if matching == parts.len() {
        return Ok(());
    }
    let odd = parts
        .iter()
        .find(|(_, p)| {
            let exhaustive = p.arguments.iter().any(|a| a == "--exhaustive");
            (p.result.search == "exhaustive") != exhaustive
        })
        .map_or(parts[0].0, |(path, _)| *path);
    Err(InputError::new(
        "PART",
        odd.display(),
        "a part whose search (pruned or exhaustive) matches its arguments",
    ))
}

/// The run's fixed figures, which the merge takes from the model on the run's arguments.
struct RunFrame {
    spec: SweepSpec,
    heights: ReferenceHeights,
    load: f64,
    limit: f64,
}

/// A part back as the model's result (each posture from its grid key); `Err` names what is
/// missing or inconsistent.
fn from_part(p: &CriticalPart, frame: &RunFrame) -> Result<Outcome, String> {
    let inc = &frame.spec.increments;
    let extreme = |e: &PartExtreme| Extreme {
        key: e.key,
        posture: posture_of(&e.key, inc),
        compression: e.compression,
        max_load: e.max_load,
        grip_height: e.grip_height,
    };
    let (grip_low, grip_high) = frame.heights.bounds(frame.spec.range);
    let band = |b: &PartBand| Band {
        low: b.low,
        high: b.high,
    };
    let missing = |what: &str| format!("an {} part without '{what}'", p.search);
    match p.search.as_str() {
        "exhaustive" => Ok(Outcome::Exhaustive(SweepResult {
            spec: frame.spec,
            heights: frame.heights,
            grip_low,
            grip_high,
            load: frame.load,
            limit: frame.limit,
            considered: p.considered,
            visited: p.visited.ok_or_else(|| missing("visited"))?,
            kept: p.kept.ok_or_else(|| missing("kept"))?,
            set_aside: p.set_aside.ok_or_else(|| missing("set_aside"))?,
            bands: p
                .bands
                .iter()
                .map(|b| {
                    Ok(BandResult {
                        band: band(b),
                        kept: b.kept.ok_or_else(|| missing("bands[].kept"))?,
                        worst: b.worst.as_ref().map(extreme),
                        best: b.best.as_ref().map(extreme),
                        safe_in_every: b.safe_in_every.as_ref().map(extreme),
                    })
                })
                .collect::<Result<_, String>>()?,
            critical: p
                .critical
                .iter()
                .map(|c| CriticalPosture {
                    key: c.key,
                    posture: posture_of(&c.key, inc),
                    compression: c.compression,
                    grip_height: c.grip_height,
                })
                .collect(),
            critical_total: p.critical_total.ok_or_else(|| missing("critical_total"))?,
        })),
        "pruned" => Ok(Outcome::Pruned(PrunedResult {
            spec: frame.spec,
            heights: frame.heights,
            grip_low,
            grip_high,
            load: frame.load,
            limit: frame.limit,
            considered: p.considered,
            evaluated: p.evaluated.ok_or_else(|| missing("evaluated"))?,
            bands: p
                .bands
                .iter()
                .map(|b| BandExtremes {
                    band: band(b),
                    worst: b.worst.as_ref().map(extreme),
                    best: b.best.as_ref().map(extreme),
                    safe_in_every: b.safe_in_every.as_ref().map(extreme),
                })
                .collect(),
        })),
        other => Err(format!("search '{other}', not exhaustive or pruned")),
    }
}

/// An earlier output of `critical` (its printout's title, or its JSON's schema in the first
/// lines): the one kind of existing file `merge --out` replaces.
fn is_critical_output(bytes: &[u8]) -> Result<(), String> {
    let head = String::from_utf8_lossy(&bytes[..bytes.len().min(512)]);
    let schema = CRITICAL_SCHEMA.trim_end_matches(|c: char| c.is_ascii_digit());
    let json = head.trim_start().starts_with('{')
        && (head.contains(&format!("\"schema\": \"{schema}"))
            || head.contains(&format!("\"schema\":\"{schema}")));
    if head.starts_with(TITLE) || json {
        Ok(())
    } else {
        Err("it is not an earlier output of critical".into())
    }
}
