"""Long calls honour Ctrl-C between chunks of work: SIGINT during static_many or a critical
sweep raises KeyboardInterrupt long before the call would have finished (the GIL is released
while the chunks run, and signals are checked between them)."""

import os
import signal
import threading
import time

import numpy as np
import pytest

import sagittal


def interrupted_after(seconds, call):
    timer = threading.Timer(seconds, lambda: os.kill(os.getpid(), signal.SIGINT))
    started = time.perf_counter()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            call()
    finally:
        timer.cancel()
    return time.perf_counter() - started


def test_static_many_stops_between_chunks():
    n = 2_000_000
    postures = np.tile(np.array([[80.0, 145, 55, -100, -60, -60]]), (n, 1))
    sagittal.static_many(postures, 100.0)  # the first call also starts the thread pool
    whole = float("inf")
    for _ in range(2):
        started = time.perf_counter()
        sagittal.static_many(postures, 100.0)
        whole = min(whole, time.perf_counter() - started)
    stopped = interrupted_after(0.02, lambda: sagittal.static_many(postures, 100.0))
    assert stopped < 0.5 * whole, (stopped, whole)


def test_critical_stops_between_shards():
    # The exhaustive 5° sweep of the largest range: about 1.2e9 grid postures, seconds of work.
    started = time.perf_counter()
    stopped = interrupted_after(
        0.2, lambda: sagittal.critical("floor-reach", step=5, exhaustive=True)
    )
    assert stopped < 2.0, stopped


def test_other_threads_run_while_it_works():
    # The GIL is released: a Python thread keeps counting while static_many runs.
    n = 1_000_000
    postures = np.tile(np.array([[80.0, 145, 55, -100, -60, -60]]), (n, 1))
    count = [0]
    done = threading.Event()

    def spin():
        while not done.is_set():
            count[0] += 1

    t = threading.Thread(target=spin)
    t.start()
    try:
        before = count[0]
        sagittal.static_many(postures, 100.0)
        during = count[0] - before
    finally:
        done.set()
        t.join()
    assert during > 1000, during
