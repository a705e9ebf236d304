"""sagittal from Python: the Khalil & Ramadan (1988) lifting model, its rapier2d probes and
its discrepancy report, bound from the Rust crates with PyO3.

Every function takes the body and the model's choices as keyword arguments with the command
line's names (hyphens written as underscores) and defaults, in SI units (m, kg, N, degrees):

    >>> import sagittal
    >>> r = sagittal.static([80, 145, 55, -100, -60, -60], load=100)
    >>> round(r.l5s1.compression, 1)
    2211.2

A result's fields are the keys of the command line's JSON document (``sagittal static
--json``), reachable as attributes; ``.to_dict()`` returns that document as plain Python
values. Bad input raises :class:`InputError` (a ``ValueError``) with the command line's
one-line message. See docs/python.md.
"""

from __future__ import annotations

import functools
from typing import Any, Mapping

import numpy as np

from . import _sagittal
from ._sagittal import Body, InputError, InternalError

__all__ = [
    "Body",
    "InputError",
    "InternalError",
    "Result",
    "critical",
    "dynamic",
    "max_load",
    "max_load_dynamic",
    "read_motion",
    "simulate",
    "static",
    "static_many",
    "validate",
]


class Result(Mapping):
    """A read-only view of a JSON document: its keys as attributes (``r.l5s1.compression``)
    and as items (``r["l5s1"]["compression"]``); nested objects are views too.
    ``to_dict()`` returns the document itself, as ``json.loads`` of the CLI's output gives it.
    """

    __slots__ = ("_d",)

    def __init__(self, document: Mapping[str, Any]):
        object.__setattr__(self, "_d", document)

    @staticmethod
    def _view(v: Any) -> Any:
        if isinstance(v, dict):
            return Result(v)
        if isinstance(v, list):
            return [Result._view(x) for x in v]
        return v

    def __getattr__(self, name: str) -> Any:
        try:
            return Result._view(self._d[name])
        except KeyError:
            raise AttributeError(name) from None

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("a sagittal result is read-only")

    def __getitem__(self, key: str) -> Any:
        return Result._view(self._d[key])

    def __iter__(self):
        return iter(self._d)

    def __len__(self) -> int:
        return len(self._d)

    def __dir__(self):
        return list(self._d)

    def __repr__(self) -> str:
        return f"Result({', '.join(self._d)})"

    def to_dict(self) -> dict:
        """The document as plain dicts, lists, numbers, strings, booleans and None."""
        import copy

        return copy.deepcopy(self._d)


def static(posture, load: float = 0.0, body: Body | None = None, **options) -> Result:
    """Menu option 3, ``sagittal static``: the stress on L5/S1 and every joint load with
    ``load`` newtons in the hands, in ``posture`` (the six input angles theta1, theta2,
    theta8, theta5, theta6, theta7, degrees from the forward horizontal).

    Options as the command line's, hyphens written as underscores, SI: the body (``sex``,
    ``percentile``, ``anthropometry``, ``weight``, ``stature``, ``lengths``,
    ``mass_residual``, ``trunk_mass_split``, ``gyration``, ``pelvis_length``, or ``body=``),
    ``trunk_split``, ``formulation``, ``limit``, ``shear_limit``, ``safe_load_by``, ``hold``,
    ``load_rule``, ``allow_any_posture``, ``frequency``, ``work_duration``, ``coupling``.
    Returns a :class:`Result` of ``sagittal static --json``'s document (docs/json.md);
    ``.to_dict()`` is that document.
    """
    return Result(_sagittal.static(_angles(posture), load, body, **options))


def max_load(posture, body: Body | None = None, **options) -> Result:
    """Menu option 4, ``sagittal max-load``: the largest load whose L5/S1 compression stays
    within the limit in ``posture`` (solved exactly), and every joint load with it in the
    hands. Options as :func:`static`. Returns a :class:`Result` of ``sagittal max-load
    --json``'s document: ``max_load`` (N, or None), ``max_load_status`` (``limited``,
    ``unlimited``, ``none``), ``min_safe_load``, ``max_load_limited_by`` beside the static
    document's fields."""
    return Result(_sagittal.max_load(_angles(posture), body, **options))


def static_many(postures, loads=0.0, body: Body | None = None, **options) -> Result:
    """The static model at N postures at once, in Rust on every core with the GIL released.

    ``postures`` is an (N, 6) array of the six input angles (theta1, theta2, theta8, theta5,
    theta6, theta7, degrees); ``loads`` an (N,) array or one number (N). Options and body
    keywords as :func:`static`. Returns a :class:`Result` of numpy arrays: ``joint_loads``
    (N, 7, 3: Fx, Fy, M of the ankle, knee, hip, L5/S1, shoulder, elbow and wrist),
    ``compression`` and ``shear`` (N, the L5/S1 disc's, N), ``max_load`` (N: the largest safe
    load, +inf where every load is safe, -inf where none is) and ``min_safe_load`` (N: 0
    unless the body alone is over the limit). Row i is ``static(postures[i], load=loads[i])``
    to the last bit. A refused row raises :class:`InputError` naming it (``postures[17]``).
    Ctrl-C interrupts it between chunks of 65,536 postures.
    """
    p = np.ascontiguousarray(postures, dtype=np.float64)
    if p.ndim != 2:
        raise InputError(
            f"invalid postures: got an array of {p.ndim} dimensions, expected an array of "
            "shape (N, 6): theta1, theta2, theta8, theta5, theta6, theta7 in each row"
        )
    w = np.asarray(loads, dtype=np.float64)
    if w.ndim == 0:
        w = np.full(p.shape[0], float(w))
    w = np.ascontiguousarray(w)
    if w.ndim != 1:
        raise InputError(
            f"invalid loads: got an array of {w.ndim} dimensions, expected one load per "
            f"posture ({p.shape[0]}) or a single number"
        )
    return Result(_sagittal.static_many(p, w, body, **options))


def _arrays(t, postures):
    """``t`` and ``postures`` as the float64 arrays the native module takes (or None)."""
    if t is not None:
        t = np.ascontiguousarray(t, dtype=np.float64)
        if t.ndim != 1:
            raise InputError(
                f"invalid t: got an array of {t.ndim} dimensions, expected one time per posture"
            )
    if postures is not None:
        postures = np.ascontiguousarray(postures, dtype=np.float64)
        if postures.ndim != 2:
            raise InputError(
                f"invalid postures: got an array of {postures.ndim} dimensions, expected an "
                "array of shape (M, 6): theta1, theta2, theta8, theta5, theta6, theta7 in each row"
            )
    return t, postures


def _angles(a):
    return None if a is None else [float(x) for x in np.asarray(a, dtype=np.float64).ravel()]


def dynamic(
    *,
    from_=None,
    to=None,
    duration: float | None = None,
    mean_velocity: float | None = None,
    t=None,
    postures=None,
    motion_fit: str = "slote-stone",
    smoothing: float | None = None,
    samples: int | None = None,
    step: float | None = None,
    load: float = 0.0,
    body: Body | None = None,
    **options,
) -> Result:
    """Menu option 1, ``sagittal dynamic``: the model along a lifting motion.

    The motion is ``from_`` and ``to`` (six angles each, degrees) with ``duration`` (s) or
    ``mean_velocity`` (deg/s of the trunk), on the Slote–Stone law; or sampled postures, ``t``
    (M times, s) and ``postures`` (M × 6 angles), fitted by ``motion_fit`` (``slote-stone`` or
    ``spline`` with optional ``smoothing``). The instants evaluated are ``samples`` evenly
    spaced ones (5 by default) or every ``step`` seconds; sampled postures are evaluated at
    their own times unless either is given. Returns a :class:`Result` with numpy arrays over
    the instants — ``t``, ``joint_loads`` (M, 7, 3: Fx, Fy, M of each joint, ankle to wrist),
    ``compression``, ``shear`` — and ``peak`` (t, compression, within_limit: the whole
    motion's, searched densely and refined, as the CLI reports it) and ``motion``.
    """
    t, postures = _arrays(t, postures)
    return Result(
        _sagittal.dynamic(
            from_=_angles(from_), to=_angles(to), duration=duration,
            mean_velocity=mean_velocity, t=t, postures=postures, motion_fit=motion_fit,
            smoothing=smoothing, samples=samples, step=step, load=load, body=body, **options,
        )
    )


def max_load_dynamic(
    *,
    from_=None,
    to=None,
    duration: float | None = None,
    mean_velocity: float | None = None,
    t=None,
    postures=None,
    motion_fit: str = "slote-stone",
    smoothing: float | None = None,
    samples: int | None = None,
    step: float | None = None,
    body: Body | None = None,
    **options,
) -> Result:
    """Menu option 2, ``sagittal max-load --dynamic``: the largest load whose compression
    stays within the limit over the whole motion (the paper's conservative rule), and the
    model along the motion with it in the hands. The motion as :func:`dynamic`; the result as
    :func:`dynamic`'s with ``max_load`` (N, or None), ``max_load_status`` (``limited``,
    ``unlimited``, ``none``), ``min_safe_load``, ``max_load_limited_by`` and
    ``max_load_search`` (``limited_at_t``)."""
    t, postures = _arrays(t, postures)
    return Result(
        _sagittal.max_load_dynamic(
            from_=_angles(from_), to=_angles(to), duration=duration,
            mean_velocity=mean_velocity, t=t, postures=postures, motion_fit=motion_fit,
            smoothing=smoothing, samples=samples, step=step, body=body, **options,
        )
    )


def critical(
    range: str,
    *,
    step=5.0,
    band: float = 0.05,
    load: float | None = None,
    clearance: str = "lateral-arms",
    critical_cap: int | None = None,
    exhaustive: bool = False,
    body: Body | None = None,
    **options,
) -> Result:
    """Menu option 5, ``sagittal critical``: per band of grip height over a lifting
    ``range`` (``floor-knuckle``, ``floor-shoulder``, ``floor-reach``, ``knuckle-shoulder``,
    ``knuckle-reach``, ``shoulder-reach``), the worst and the most favourable posture of the
    grid whose six angles step by ``step`` degrees (one number or six), with ``load`` N in the
    hands (the body alone without it). The bound-pruned search by default, every posture
    with ``exhaustive=True``; both give the same bands. Returns a :class:`Result` with
    ``bands`` (each with ``grip_low``, ``grip_high``, ``worst``, ``best``, ``safe_in_every``:
    ``posture``, ``compression``, ``max_load`` (+inf where unlimited), ``grip_height``),
    ``considered`` and the search's counts. Ctrl-C interrupts it between shards of the grid.
    """
    steps = [float(x) for x in np.atleast_1d(np.asarray(step, dtype=np.float64))]
    return Result(
        _sagittal.critical(
            range, step=steps, band=band, load=load, clearance=clearance,
            critical_cap=critical_cap, exhaustive=exhaustive, body=body, **options,
        )
    )


def simulate(
    *,
    probe: str = "inverse",
    posture=None,
    from_=None,
    to=None,
    duration: float | None = None,
    mean_velocity: float | None = None,
    t=None,
    postures=None,
    motion_fit: str = "slote-stone",
    smoothing: float | None = None,
    samples: int | None = None,
    step: float | None = None,
    load: float = 0.0,
    dt: float | None = None,
    iterations: int | None = None,
    tolerance: float | None = None,
    feed_forward: str | None = None,
    natural_frequency: float | None = None,
    damping_ratio: float | None = None,
    body: Body | None = None,
    **options,
) -> Result:
    """``sagittal simulate``: one of the rapier2d probes (``inverse``, ``replay``,
    ``constraint``) on a ``posture`` or along a motion (given as for :func:`dynamic`), with
    its settings ``dt``, ``iterations`` and ``tolerance``; ``probe="replay",
    feed_forward="model"`` is the stabilised replay (``natural_frequency``, ``damping_ratio``
    its feedback). Returns a :class:`Result` with
    ``probe`` (its metadata and health, as ``simulate --json``'s ``probe``), ``ok``, and where
    the probe produced loads, the engine's own figures over the instants: ``t``,
    ``joint_loads`` (M, 7, 3), ``compression``, ``shear`` (the probe's L5/S1 load resolved
    along its own torso)."""
    t, postures = _arrays(t, postures)
    return Result(
        _sagittal.simulate(
            probe=probe, posture=_angles(posture), from_=_angles(from_), to=_angles(to),
            duration=duration, mean_velocity=mean_velocity, t=t, postures=postures,
            motion_fit=motion_fit, smoothing=smoothing, samples=samples, step=step,
            load=load, dt=dt, iterations=iterations, tolerance=tolerance,
            feed_forward=feed_forward, natural_frequency=natural_frequency,
            damping_ratio=damping_ratio, body=body, **options,
        )
    )


def validate(
    *,
    cases: int | None = None,
    seed: int | None = None,
    thorough: bool = False,
    faults: bool = False,
    inject_fault: str | None = None,
    out=None,
) -> dict:
    """``sagittal validate``: the cross-validation suite (the model against the rapier2d
    probes, the paper's cases, the seeded faults) and its discrepancy report, returned as
    report.json's document (a dict; ``report["pass"]`` says whether it passed). With ``out``
    (a directory), report.json, report.md and index.html are written there as the CLI writes
    them (the directory is created; files in it of those names are replaced). Ctrl-C
    interrupts it between shards of the suite."""
    r = _sagittal.validate(
        cases=cases, seed=seed, thorough=thorough, faults=faults, inject_fault=inject_fault
    )
    if out is not None:
        import os

        os.makedirs(out, exist_ok=True)
        for name, text in (
            ("report.json", r["report_json"]),
            ("report.md", r["markdown"]),
            ("index.html", r["html"]),
        ):
            tmp = os.path.join(out, f".{name}.tmp")
            with open(tmp, "w", encoding="utf-8") as f:
                f.write(text)
            os.replace(tmp, os.path.join(out, name))
    return r["report"]


def read_motion(path) -> tuple[np.ndarray, np.ndarray]:
    """Sampled postures from a CSV (header ``t,theta1,theta2,theta8,theta5,theta6,theta7``)
    or JSON (an array of objects with those keys) motion file, as ``(t, postures)`` arrays for
    :func:`dynamic`'s ``t`` and ``postures``. (OpenSim ``.mot``/``.sto`` files are read by the
    command line only: its reader lives in the CLI crate.)"""
    import csv
    import json
    import os

    columns = ["t", "theta1", "theta2", "theta8", "theta5", "theta6", "theta7"]
    name = os.fspath(path)
    # A leading byte-order mark is skipped, as the command line skips it.
    with open(name, encoding="utf-8-sig") as f:
        if name.lower().endswith(".json"):
            records = json.load(f)
            for i, r in enumerate(records, start=1):
                extra = [k for k in r if k not in columns]
                if extra or len(r) != 7:
                    raise InputError(
                        f"invalid motion {name} sample {i}: got keys {sorted(r)}, expected "
                        "exactly t, theta1, theta2, theta8, theta5, theta6, theta7"
                    )
            rows = [[float(r[c]) for c in columns] for r in records]
        else:
            reader = csv.DictReader(f, skipinitialspace=True)
            header = [h.strip() for h in (reader.fieldnames or [])]
            if sorted(header) != sorted(columns):
                raise InputError(
                    f"invalid motion {name} line 1: got header '{','.join(header)}', expected "
                    "the columns t,theta1,theta2,theta8,theta5,theta6,theta7, each once"
                )
            reader.fieldnames = header
            rows = [[float(r[c]) for c in columns] for r in reader]
    a = np.array(rows, dtype=np.float64).reshape(-1, 7)
    return a[:, 0].copy(), a[:, 1:].copy()
