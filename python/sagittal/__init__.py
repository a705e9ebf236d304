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
    "static_many",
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
