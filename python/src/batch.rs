//! `static_many`: the static model over N postures at once, on every core (rayon) with the GIL
//! released, in chunks between which Ctrl-C is honoured. Each posture goes through the
//! model's own `evaluate_static_into` — the code `static` runs — so row i equals
//! `static(postures[i], load=loads[i])` to the last bit (python/tests/test_batch.py).

use numpy::prelude::*;
use numpy::{PyArray1, PyArray3, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;
use sagittal_model::evaluation::resolve_posture;
use sagittal_model::{evaluate_static_into, Body, Evaluation, MaxLoad, Options, Posture};

use crate::errors::{with_posture_hint, Refusal};
use crate::inputs::{check_angle, load as check_load};

/// Rows per chunk: the GIL is taken back and signals checked after each (a few ms of work).
const CHUNK: usize = 1 << 16;
/// Rows one rayon task evaluates: large enough that scheduling costs nothing beside them.
const BLOCK: usize = 1024;

/// What one row yields: the seven joints' (Fx, Fy, M), the L5/S1 compression and shear, the
/// largest safe load (+inf where unlimited, -inf where no load is safe: the supremum of an
/// empty set) and the lightest (0 unless the body alone is over the limit).
struct Outputs<'a> {
    joints: &'a mut [f64],
    compression: &'a mut [f64],
    shear: &'a mut [f64],
    max_load: &'a mut [f64],
    min_safe_load: &'a mut [f64],
}

/// A row's refusal, its argument named by the row (`postures[17] theta1`, `loads[17]`).
fn in_row(r: Refusal, row: usize) -> Refusal {
    let argument = if let Some(rest) = r.argument.strip_prefix("posture") {
        format!("postures[{row}]{rest}")
    } else if r.argument == "load" {
        format!("loads[{row}]")
    } else {
        format!("{} (postures[{row}])", r.argument)
    };
    Refusal { argument, ..r }
}

/// The CLI's checks of a posture's six angles: all finite, then each within two turns.
fn check_angles(angles: &[f64]) -> Result<(), Refusal> {
    for (name, &v) in Posture::NAMES.iter().zip(angles) {
        if !v.is_finite() {
            return Err(Refusal::new(
                format!("posture {name}"),
                format!("'{v}'"),
                "a finite number",
            ));
        }
    }
    for (name, &v) in Posture::NAMES.iter().zip(angles) {
        check_angle(&format!("posture {name}"), v)?;
    }
    Ok(())
}

/// One row into its slots of the outputs.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn row(
    e: &mut Evaluation,
    body: &Body,
    options: &Options,
    angles: &[f64],
    load: f64,
    joints: &mut [f64],
    out: (&mut f64, &mut f64, &mut f64, &mut f64),
) -> Result<(), Refusal> {
    let posture = Posture {
        theta1: angles[0],
        theta2: angles[1],
        theta8: angles[2],
        theta5: angles[3],
        theta6: angles[4],
        theta7: angles[5],
    };
    if let Err(e) = evaluate_static_into(e, body, &posture, load, options) {
        // Said in the CLI's order: the angles (finite, then within two turns), the posture's
        // ranges of motion, then the load.
        check_angles(angles)?;
        resolve_posture(body, &posture, options).map_err(with_posture_hint)?;
        check_load(load)?;
        return Err(with_posture_hint(e));
    }
    // The CLI's limits the model does not know: an angle beyond two turns (which the ranges
    // of motion only refuse when any posture is not allowed) and a load above 1e6 N.
    if options.allow_any_posture
        && angles
            .iter()
            .any(|v| v.abs() > crate::inputs::MAX_ANGLE_DEG)
        || load > crate::inputs::MAX_FORCE_N
    {
        check_angles(angles)?;
        check_load(load)?;
    }
    for j in 0..7 {
        joints[3 * j] = e.loads.force[j].x;
        joints[3 * j + 1] = e.loads.force[j].y;
        joints[3 * j + 2] = e.loads.moment[j];
    }
    *out.0 = e.l5s1.compression;
    *out.1 = e.l5s1.shear;
    let safe = e.safe_loads_by(options.safe_load_by).interval;
    *out.2 = match safe.max_load() {
        MaxLoad::Largest(w) => w,
        MaxLoad::Unlimited => f64::INFINITY,
        MaxLoad::NoneSafe => f64::NEG_INFINITY,
    };
    *out.3 = safe.smallest_above_zero().unwrap_or(0.0);
    Ok(())
}

/// Rows `start..start + len` of the outputs, in parallel; the first refused row, if any.
fn chunk(
    body: &Body,
    options: &Options,
    postures: &[f64],
    loads: &[f64],
    out: &mut Outputs,
    start: usize,
    len: usize,
) -> Result<(), (usize, Refusal)> {
    let end = start + len;
    let joints = &mut out.joints[21 * start..21 * end];
    let compression = &mut out.compression[start..end];
    let shear = &mut out.shear[start..end];
    let max_load = &mut out.max_load[start..end];
    let min_safe = &mut out.min_safe_load[start..end];
    let first_error = joints
        .par_chunks_mut(21 * BLOCK)
        .zip(compression.par_chunks_mut(BLOCK))
        .zip(shear.par_chunks_mut(BLOCK))
        .zip(max_load.par_chunks_mut(BLOCK))
        .zip(min_safe.par_chunks_mut(BLOCK))
        .enumerate()
        .filter_map(|(b, ((((j, c), s), m), lo))| {
            let first = start + b * BLOCK;
            let mut e = Evaluation::ZERO;
            for k in 0..c.len() {
                let i = first + k;
                if let Err(r) = row(
                    &mut e,
                    body,
                    options,
                    &postures[6 * i..6 * i + 6],
                    loads[i],
                    &mut j[21 * k..21 * k + 21],
                    (&mut c[k], &mut s[k], &mut m[k], &mut lo[k]),
                ) {
                    return Some((i, r));
                }
            }
            None
        })
        .min_by_key(|(i, _)| *i);
    match first_error {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

/// The static model at every row of `postures` (N × 6, degrees) with `loads` (N, newtons).
pub fn static_many<'py>(
    py: Python<'py>,
    body: &Body,
    options: &Options,
    postures: PyReadonlyArray2<'py, f64>,
    loads: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let shape = postures.shape();
    let n = shape[0];
    if shape[1] != 6 {
        return Err(Refusal::new(
            "postures",
            format!("an array of shape ({n}, {})", shape[1]),
            "an array of shape (N, 6): theta1, theta2, theta8, theta5, theta6, theta7 in each row",
        )
        .into());
    }
    let n_loads = loads.as_array().len();
    if n_loads != n {
        return Err(Refusal::new(
            "loads",
            format!("{n_loads} loads"),
            format!("one load per posture ({n}) or a single number"),
        )
        .into());
    }
    let postures = postures.as_slice().map_err(crate::errors::other)?;
    let loads = loads.as_slice().map_err(crate::errors::other)?;
    // The outputs are numpy's own arrays, written in place: numpy allocates them zeroed
    // (calloc: fresh pages, no pass over them) and on huge pages where the kernel offers
    // them, so the first touch of each page happens in the workers, in parallel.
    let joints = PyArray3::<f64>::zeros(py, [n, 7, 3], false);
    let compression = PyArray1::<f64>::zeros(py, n, false);
    let shear = PyArray1::<f64>::zeros(py, n, false);
    let max_load = PyArray1::<f64>::zeros(py, n, false);
    let min_safe_load = PyArray1::<f64>::zeros(py, n, false);
    {
        // SAFETY: the five arrays were made above and no Python code has seen them yet, so
        // nothing else reads or writes them while these slices live.
        let mut out = unsafe {
            Outputs {
                joints: joints.as_slice_mut().map_err(crate::errors::other)?,
                compression: compression.as_slice_mut().map_err(crate::errors::other)?,
                shear: shear.as_slice_mut().map_err(crate::errors::other)?,
                max_load: max_load.as_slice_mut().map_err(crate::errors::other)?,
                min_safe_load: min_safe_load.as_slice_mut().map_err(crate::errors::other)?,
            }
        };
        let mut start = 0;
        while start < n {
            let len = CHUNK.min(n - start);
            let result = py.detach(|| chunk(body, options, postures, loads, &mut out, start, len));
            if let Err((i, r)) = result {
                return Err(in_row(r, i).into());
            }
            py.check_signals()?;
            start += len;
        }
    }
    let d = PyDict::new(py);
    d.set_item("joint_loads", joints)?;
    d.set_item("compression", compression)?;
    d.set_item("shear", shear)?;
    d.set_item("max_load", max_load)?;
    d.set_item("min_safe_load", min_safe_load)?;
    Ok(d)
}
