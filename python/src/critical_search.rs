//! `critical` (menu option 5): the critical postures of a lifting range by the model's
//! bound-pruned search, or its exhaustive sweep, as `sagittal critical` runs them, with the
//! CLI's limits on the grid. The grid is searched in shards (`critical::shard`), each with the
//! GIL released and Ctrl-C checked between them; their merge is the whole run's result (the
//! invariant `model/tests/critical_shards.rs` holds), so the bands equal the CLI's.

use pyo3::prelude::*;
use pyo3::types::PyDict;
use sagittal_model::critical::grid::BOUNDING_JOINT;
use sagittal_model::critical::spec::DEFAULT_CRITICAL_CAP;
use sagittal_model::critical::{
    merge_pruned, merge_sweeps, pruned_search_shard, sweep_shard, Band, ClearancePairs, Extreme,
    Increments, LiftRange, Shard, SweepSpec,
};
use sagittal_model::posture::RANGES_OF_MOTION;
use sagittal_model::{Field, Posture};

use crate::errors::{named, Refusal};
use crate::inputs::{check_limit, choose, load as check_load};
use crate::Call;

/// The CLI's limits (cli/src/limits.rs): grid postures of the exhaustive sweep and of the
/// pruned search, and the critical postures listed.
const MAX_CRITICAL_POSTURES: f64 = 1e11;
const MAX_PRUNED_POSTURES: f64 = 1e14;
const MAX_CRITICAL_LISTED: f64 = 1e5;
/// Shards the grid is searched in: Ctrl-C is honoured between two.
const SHARDS: u32 = 16;

/// The critical search's own arguments.
pub struct CriticalArgs {
    pub range: String,
    pub step: Vec<f64>,
    pub band: f64,
    pub load: Option<f64>,
    pub clearance: String,
    pub critical_cap: Option<usize>,
    pub exhaustive: bool,
}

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

fn spec(args: &CriticalArgs, call: &Call) -> Result<(SweepSpec, f64), Refusal> {
    let range = LiftRange::from_name(&args.range).map_err(named)?;
    let uniform = args.step.len() == 1;
    let values: [f64; 6] = match args.step.as_slice() {
        [one] => [*one; 6],
        six if six.len() == 6 => six.try_into().unwrap_or([0.0; 6]),
        other => {
            return Err(Refusal::new(
                "step",
                format!("{} values", other.len()),
                format!("one increment or 6: {}", Posture::NAMES.join(",")),
            ))
        }
    };
    let increments = Increments::new(values).map_err(|e| match e.field {
        Field::Increment(_) if uniform => Refusal::new("step", e.value, e.expected),
        _ => named(e),
    })?;
    let step_text = args
        .step
        .iter()
        .map(|v| v.to_string())
        .collect::<Vec<_>>()
        .join(",");
    let (limit, what) = if args.exhaustive {
        (
            MAX_CRITICAL_POSTURES,
            "grid postures of an exhaustive sweep",
        )
    } else {
        (MAX_PRUNED_POSTURES, "grid postures")
    };
    let postures = grid_postures(&increments);
    check_limit("step", &step_text, what, postures, limit)?;
    let cap = match (args.critical_cap, args.exhaustive) {
        (Some(_), false) => {
            return Err(Refusal::new(
                "critical_cap",
                "given",
                "exhaustive=True with it (the pruned search does not list critical postures)",
            ))
        }
        (Some(c), true) => c,
        (None, _) => DEFAULT_CRITICAL_CAP,
    };
    check_limit(
        "critical_cap",
        cap,
        "critical postures listed",
        cap as f64,
        MAX_CRITICAL_LISTED,
    )?;
    if !(args.band.is_finite() && args.band > 0.0) {
        return Err(Refusal::new(
            "band",
            args.band,
            "a band of grip height above 0 m",
        ));
    }
    let load = args.load.map(check_load).transpose()?;
    let clearance = choose(
        "clearance",
        &args.clearance,
        &[
            ("lateral-arms", ClearancePairs::LateralArms),
            ("all", ClearancePairs::All),
        ],
    )?;
    let spec = SweepSpec::new(range, increments, args.band, load, clearance, cap).map_err(named)?;
    Ok((
        SweepSpec {
            hold: call.choices.load_choices.hold,
            load_rule: call.choices.load_choices.load_rule,
            ..spec
        },
        postures,
    ))
}

fn extreme<'py>(py: Python<'py>, e: &Option<Extreme>) -> PyResult<Option<Bound<'py, PyDict>>> {
    let Some(e) = e else { return Ok(None) };
    let d = PyDict::new(py);
    let p = PyDict::new(py);
    for (name, v) in Posture::NAMES.iter().zip(e.posture.to_array()) {
        p.set_item(*name, v)?;
    }
    d.set_item("posture", p)?;
    d.set_item("compression", e.compression)?;
    // +inf where every load is safe (the JSON's null with max_load_status "unlimited").
    d.set_item("max_load", e.max_load)?;
    d.set_item("grip_height", e.grip_height)?;
    Ok(Some(d))
}

fn band<'py>(
    py: Python<'py>,
    b: &Band,
    worst: &Option<Extreme>,
    best: &Option<Extreme>,
    safe_in_every: &Option<Extreme>,
    kept: Option<u64>,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("grip_low", b.low)?;
    d.set_item("grip_high", b.high)?;
    if let Some(k) = kept {
        d.set_item("kept", k)?;
    }
    d.set_item("worst", extreme(py, worst)?)?;
    d.set_item("best", extreme(py, best)?)?;
    d.set_item("safe_in_every", extreme(py, safe_in_every)?)?;
    Ok(d)
}

/// The search, shard by shard, and its result as a dict.
pub fn run<'py>(py: Python<'py>, call: &Call, args: &CriticalArgs) -> PyResult<Bound<'py, PyDict>> {
    let body = &call.body.body;
    let options = call.choices.options;
    let (spec, _postures) = spec(args, call)?;
    let d = PyDict::new(py);
    let quiet = |_: u64, _: u64| {};
    if args.exhaustive {
        let mut parts = Vec::with_capacity(SHARDS as usize);
        for k in 0..SHARDS {
            let shard = Shard::new(k, SHARDS).map_err(named)?;
            let part = py
                .detach(|| sweep_shard(body, &options, &spec, shard, &quiet))
                .map_err(named)?;
            parts.push(part);
            py.check_signals()?;
        }
        let r = merge_sweeps(&parts).map_err(named)?;
        header(
            &d,
            &r.spec,
            r.heights.floor,
            r.heights.knuckle,
            r.heights.shoulder,
            r.heights.reach,
        )?;
        d.set_item("search", "exhaustive")?;
        d.set_item("grip_low", r.grip_low)?;
        d.set_item("grip_high", r.grip_high)?;
        d.set_item("load", r.load)?;
        d.set_item("limit", r.limit)?;
        d.set_item("considered", r.considered)?;
        d.set_item("visited", r.visited)?;
        d.set_item("kept", r.kept)?;
        d.set_item("critical_total", r.critical_total)?;
        let bands = r
            .bands
            .iter()
            .map(|b| {
                band(
                    py,
                    &b.band,
                    &b.worst,
                    &b.best,
                    &b.safe_in_every,
                    Some(b.kept),
                )
            })
            .collect::<PyResult<Vec<_>>>()?;
        d.set_item("bands", bands)?;
    } else {
        let mut parts = Vec::with_capacity(SHARDS as usize);
        for k in 0..SHARDS {
            let shard = Shard::new(k, SHARDS).map_err(named)?;
            let part = py
                .detach(|| pruned_search_shard(body, &options, &spec, shard, &quiet))
                .map_err(named)?;
            parts.push(part);
            py.check_signals()?;
        }
        let r = merge_pruned(&parts).map_err(named)?;
        header(
            &d,
            &r.spec,
            r.heights.floor,
            r.heights.knuckle,
            r.heights.shoulder,
            r.heights.reach,
        )?;
        d.set_item("search", "pruned")?;
        d.set_item("grip_low", r.grip_low)?;
        d.set_item("grip_high", r.grip_high)?;
        d.set_item("load", r.load)?;
        d.set_item("limit", r.limit)?;
        d.set_item("considered", r.considered)?;
        d.set_item("evaluated", r.evaluated)?;
        let bands = r
            .bands
            .iter()
            .map(|b| band(py, &b.band, &b.worst, &b.best, &b.safe_in_every, None))
            .collect::<PyResult<Vec<_>>>()?;
        d.set_item("bands", bands)?;
    }
    Ok(d)
}

fn header(
    d: &Bound<'_, PyDict>,
    spec: &SweepSpec,
    floor: f64,
    knuckle: f64,
    shoulder: f64,
    reach: f64,
) -> PyResult<()> {
    let py = d.py();
    d.set_item("range", spec.range.name())?;
    let h = PyDict::new(py);
    h.set_item("floor", floor)?;
    h.set_item("knuckle", knuckle)?;
    h.set_item("shoulder", shoulder)?;
    h.set_item("reach", reach)?;
    d.set_item("reference_heights", h)?;
    let inc = PyDict::new(py);
    for (name, v) in Posture::NAMES.iter().zip(spec.increments.0) {
        inc.set_item(*name, v)?;
    }
    d.set_item("increments", inc)?;
    d.set_item("band", spec.band)?;
    Ok(())
}
