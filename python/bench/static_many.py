"""The speed of sagittal from Python (BENCHMARKS.md, "Python package"): static_many on 10^6
random postures — postures per second, best of 7 calls, all cores — and the per-call cost of
a one-posture call from Python (static, and static_many with one row), best of 7 rounds of
10,000 calls. Prints the machine's load average beside each figure, since the figure is only
as good as the machine was idle.

    python python/bench/static_many.py            # after pip install ./python
    RAYON_NUM_THREADS=1 perf record python python/bench/static_many.py --many-only
"""

import os
import platform
import sys
import time

import numpy as np

import sagittal

N = 1_000_000
ROUNDS = 7


def random_postures(n, rng):
    # Inside the ranges of motion for most rows; allow_any_posture keeps every row.
    return np.column_stack(
        [
            rng.uniform(60, 100, n),
            rng.uniform(90, 160, n),
            rng.uniform(0, 90, n),
            rng.uniform(-120, 0, n),
            rng.uniform(-90, 0, n),
            rng.uniform(-90, 0, n),
        ]
    )


def load_average():
    return "load average " + ", ".join(f"{x:.2f}" for x in os.getloadavg())


def main():
    rng = np.random.default_rng(1988)
    postures = np.ascontiguousarray(random_postures(N, rng))
    loads = rng.uniform(0, 300, N)
    print(f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"Python {platform.python_version()}, numpy {np.__version__}")
    print(load_average())
    best, cpu = float("inf"), float("inf")
    for _ in range(ROUNDS):
        t, c = time.perf_counter(), time.process_time()
        sagittal.static_many(postures, loads, allow_any_posture=True)
        best = min(best, time.perf_counter() - t)
        cpu = min(cpu, time.process_time() - c)
    print(f"static_many, {N} random postures: {best * 1e3:.1f} ms, "
          f"{N / best / 1e6:.1f} million postures/s (best of {ROUNDS}); CPU time "
          f"{cpu / N * 1e9:.0f} ns per posture, all threads; {load_average()}")
    if "--many-only" in sys.argv:
        return
    one = postures[:1]
    calls = 10_000
    for name, call in [
        ("static", getattr(sagittal, "static", None) and (lambda: sagittal.static(one[0], load=100.0, allow_any_posture=True))),
        ("static_many, one row", lambda: sagittal.static_many(one, 100.0, allow_any_posture=True)),
    ]:
        if call is None:
            continue
        best = float("inf")
        for _ in range(ROUNDS):
            t = time.perf_counter()
            for _ in range(calls):
                call()
            best = min(best, (time.perf_counter() - t) / calls)
        print(f"{name}: {best * 1e6:.2f} µs per call (best of {ROUNDS} rounds of {calls}); "
              f"{load_average()}")


if __name__ == "__main__":
    main()
