"""The interpreter lock is released while Rust computes."""

import math
import threading
import time

import numpy as np
import pytest

import fracosc

OSC = (1.0, 20.0, 400.0, math.pi / 4)


MODEL = {"alpha": 0.5, "M": [[1, 0], [0, 2]], "C": [[0.4, 0], [0, 0]],
         "K": [[2, -1], [-1, 1]]}
CALLS = {
    "green": lambda: fracosc.green(*OSC, np.linspace(0.0, 10.0, 1_000_000)),
    "mdof_green": lambda: fracosc.mdof_green(MODEL, np.linspace(0.0, 20.0, 40_000)),
}


@pytest.mark.parametrize("name", sorted(CALLS))
def test_python_runs_while_rust_computes(name):
    call = CALLS[name]
    done = threading.Event()
    started = threading.Event()
    out = {}

    def work():
        started.set()
        t0 = time.perf_counter()
        out["g"] = call()
        out["seconds"] = time.perf_counter() - t0
        done.set()

    th = threading.Thread(target=work)
    th.start()
    started.wait()
    # while the call runs, this thread must keep running Python: with the lock held for the
    # whole call it would stall for the call's duration
    gaps = []
    last = time.perf_counter()
    while not done.is_set():
        now = time.perf_counter()
        gaps.append(now - last)
        last = now
        time.sleep(0.0005)
    th.join()
    assert out["seconds"] > 0.05, "the call is too short to show anything"
    assert len(gaps) > 20
    assert max(gaps) < 0.5 * out["seconds"], (max(gaps), out["seconds"])
    assert np.array_equal(out["g"], call())


def test_two_threads_compute_concurrently_and_agree():
    t = np.linspace(0.0, 5.0, 50_000)
    z = -np.linspace(0.0, 50.0, 50_000) + 1j
    res = {}

    def run(name, f):
        res[name] = f()

    jobs = [threading.Thread(target=run, args=("g", lambda: fracosc.green(*OSC, t, deriv=1))),
            threading.Thread(target=run, args=("e", lambda: fracosc.ml(0.9, 1.0, z)))]
    for j in jobs:
        j.start()
    for j in jobs:
        j.join()
    assert np.array_equal(res["g"], fracosc.green(*OSC, t, deriv=1))
    assert np.array_equal(res["e"], fracosc.ml(0.9, 1.0, z))
