"""Type stubs of the native module sagittal._sagittal (python/src/, PyO3). The public API is
the `sagittal` package, which wraps these; see its docstrings and docs/python.md."""

from typing import Any, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

class InputError(ValueError):
    """An input sagittal refuses: the CLI's one-line message, its options named as the
    Python arguments are."""

    argument: str
    value: str
    expected: str

class InternalError(RuntimeError):
    """A bug in sagittal: a panic caught before it reached Python."""

class Body:
    """A person: a percentile preset (50th by default) or weight (kg) and stature (m), with
    optional measured link lengths (m) and the segment-parameter choices."""

    def __init__(
        self,
        *,
        sex: str = "male",
        percentile: Optional[Union[int, str]] = None,
        anthropometry: Optional[str] = None,
        weight: Optional[float] = None,
        stature: Optional[float] = None,
        lengths: Optional[Sequence[float]] = None,
        mass_residual: str = "table",
        trunk_mass_split: Optional[Union[str, float]] = None,
        gyration: str = "winter",
        pelvis_length: float = 0.05,
    ) -> None: ...
    @property
    def mass(self) -> float: ...
    @property
    def stature(self) -> float: ...
    @property
    def sex(self) -> str: ...
    @property
    def lengths(self) -> list[float]: ...
    @property
    def segment_masses(self) -> list[float]: ...

def static(
    posture: Sequence[float],
    load: float = 0.0,
    body: Optional[Body] = None,
    **options: Any,
) -> dict[str, Any]: ...
def max_load(
    posture: Sequence[float],
    body: Optional[Body] = None,
    **options: Any,
) -> dict[str, Any]: ...
def static_many(
    postures: npt.NDArray[np.float64],
    loads: npt.NDArray[np.float64],
    body: Optional[Body] = None,
    **options: Any,
) -> dict[str, npt.NDArray[np.float64]]: ...
def dynamic(
    *,
    from_: Optional[Sequence[float]] = None,
    to: Optional[Sequence[float]] = None,
    duration: Optional[float] = None,
    mean_velocity: Optional[float] = None,
    t: Optional[npt.NDArray[np.float64]] = None,
    postures: Optional[npt.NDArray[np.float64]] = None,
    motion_fit: str = "slote-stone",
    smoothing: Optional[float] = None,
    samples: Optional[int] = None,
    step: Optional[float] = None,
    load: float = 0.0,
    body: Optional[Body] = None,
    **options: Any,
) -> dict[str, Any]: ...
def max_load_dynamic(
    *,
    from_: Optional[Sequence[float]] = None,
    to: Optional[Sequence[float]] = None,
    duration: Optional[float] = None,
    mean_velocity: Optional[float] = None,
    t: Optional[npt.NDArray[np.float64]] = None,
    postures: Optional[npt.NDArray[np.float64]] = None,
    motion_fit: str = "slote-stone",
    smoothing: Optional[float] = None,
    samples: Optional[int] = None,
    step: Optional[float] = None,
    body: Optional[Body] = None,
    **options: Any,
) -> dict[str, Any]: ...
def critical(
    range: str,
    *,
    step: Sequence[float] = ...,
    band: float = 0.05,
    load: Optional[float] = None,
    clearance: str = "lateral-arms",
    critical_cap: Optional[int] = None,
    exhaustive: bool = False,
    body: Optional[Body] = None,
    **options: Any,
) -> dict[str, Any]: ...
def simulate(
    *,
    probe: str = "inverse",
    posture: Optional[Sequence[float]] = None,
    from_: Optional[Sequence[float]] = None,
    to: Optional[Sequence[float]] = None,
    duration: Optional[float] = None,
    mean_velocity: Optional[float] = None,
    t: Optional[npt.NDArray[np.float64]] = None,
    postures: Optional[npt.NDArray[np.float64]] = None,
    motion_fit: str = "slote-stone",
    smoothing: Optional[float] = None,
    samples: Optional[int] = None,
    step: Optional[float] = None,
    load: float = 0.0,
    dt: Optional[float] = None,
    iterations: Optional[int] = None,
    tolerance: Optional[float] = None,
    feed_forward: Optional[str] = None,
    natural_frequency: Optional[float] = None,
    damping_ratio: Optional[float] = None,
    body: Optional[Body] = None,
    **options: Any,
) -> dict[str, Any]: ...
def validate(
    *,
    cases: Optional[int] = None,
    seed: Optional[int] = None,
    thorough: bool = False,
    faults: bool = False,
    inject_fault: Optional[str] = None,
) -> dict[str, Any]: ...
def _panic_for_test() -> None: ...
