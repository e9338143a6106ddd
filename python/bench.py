"""Speed and accuracy of the Python module against its baselines, in one run.

    python python/bench.py [green ml scipy]   (after `pip install ./python`; default: all;
                                               pymittagleffler and scipy optional)

Not run in CI: scipy and pymittagleffler are no dependencies of the package or its tests.

1. `fracosc.green` on 10^6 times against the Rust batch call `fracosc::green` on the same
   times, timed inside Rust in the same process (target: at most 1.2x).
2. `fracosc.ml` on 10^5 complex z (|z| <= 1000, uniform in the disk, without the points where
   E overflows f64) for alpha in {0.5, 0.9, 1.5}, beta = 1,
   against `pymittagleffler` (Garrappa's method, in Rust) on the same numpy array
   (target: at least 2x faster), and both against the 25-digit mpmath references of
   tests/reference/mittag_leffler.json (beta = 1): relative error |E - Et| / |Et|.
3. `fracosc.green` on 10^4 seeded t in [0.01, 50] (the paper's oscillator m = 1, c = 20,
   k = 400, alpha = pi/4) against scipy: the poles + branch-cut implementation of
   crates/fracosc-cli/bench/green_scipy.py (scipy.optimize.root for the zero,
   scipy.integrate.quad for the cut), imported from that file; wall and CPU time (fracosc
   uses every core, scipy one), and the largest difference relative to max|G|
   (target: at least 20x faster).
Times are the best of several repetitions (scipy: one run, it takes seconds).
"""

import json
import math
import os
import pathlib
import time

import numpy as np

import fracosc
from fracosc import _fracosc

ROOT = pathlib.Path(__file__).resolve().parents[1]
REPEAT = int(os.environ.get("BENCH_REPEAT", "5"))


def best(f):
    times = []
    for _ in range(REPEAT):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


def green():
    t = np.linspace(0.0, 10.0, 1_000_000)
    osc = (1.0, 20.0, 400.0, math.pi / 4)
    fracosc.green(*osc, t[:1000])  # warm-up: pool threads, pages
    py = []
    rust = []
    for _ in range(REPEAT):  # interleaved, so that load on the machine hits both alike
        t0 = time.perf_counter()
        fracosc.green(*osc, t)
        py.append(time.perf_counter() - t0)
        rust.append(_fracosc._rust_green_seconds(*osc, t))
    p, r = min(py), min(rust)
    print(f"green, 1e6 t in [0, 10]: python {p:.3f} s, rust batch {r:.3f} s, ratio {p / r:.3f}")


def ml():
    try:
        import pymittagleffler
    except ImportError:
        pymittagleffler = None
        print("pymittagleffler is not installed: fracosc.ml alone")
    rng = np.random.default_rng(1)
    r = 1000.0 * np.sqrt(rng.uniform(0.0, 1.0, 100_000))
    z = r * np.exp(1j * rng.uniform(-math.pi, math.pi, 100_000))
    ref = json.load(open(ROOT / "tests" / "reference" / "mittag_leffler.json"))["points"]
    for alpha in (0.5, 0.9, 1.5):
        # E_alpha(z) ~ exp(z^(1/alpha)) / alpha overflows f64 where Re z^(1/alpha) > 709:
        # fracosc refuses such points (ComputationError), so both get the disk without them
        zz = z[np.real(z.astype(np.complex128) ** (1.0 / alpha)) < 650.0]
        zz = np.resize(zz, 100_000)
        tf = best(lambda: fracosc.ml(alpha, 1.0, zz))
        line = f"ml alpha={alpha}, 1e5 z, |z|<=1000: fracosc {tf:.3f} s"
        pts = [p for p in ref if p["alpha"] == alpha and p["beta"] == 1.0]
        zr = np.array([complex(float(p["z"]["re"]), float(p["z"]["im"])) for p in pts])
        want = np.array([complex(float(p["value"]["re"]), float(p["value"]["im"])) for p in pts])
        keep = np.isfinite(want) & (np.abs(want) > 1e-300) & (np.abs(want) < 1e300)
        zr, want = zr[keep], want[keep]

        def errs(v):
            d = np.abs(v - want)
            e = d / np.abs(want)
            return np.max(e), np.median(e), np.max(d / (1 + np.abs(want))), np.sum(~np.isfinite(v))

        ef = errs(fracosc.ml(alpha, 1.0, zr))
        if pymittagleffler is not None:
            tp = best(lambda: pymittagleffler.mittag_leffler(zz, alpha, 1.0))
            ep = errs(np.asarray(pymittagleffler.mittag_leffler(zr, alpha, 1.0)))
            line += f", pymittagleffler {tp:.3f} s, speed-up {tp / tf:.2f}x"
            line += (f"\n   relative errors on {len(zr)} reference points: fracosc max {ef[0]:.1e}"
                     f" median {ef[1]:.1e}; pymittagleffler max {ep[0]:.1e} median {ep[1]:.1e}"
                     f"\n   max |E - Et|/(1 + |Et|): fracosc {ef[2]:.1e}, pymittagleffler {ep[2]:.1e}"
                     f" (non-finite values: fracosc {ef[3]}, pymittagleffler {ep[3]})")
        else:
            line += f"\n   relative errors on {len(zr)} reference points: max {ef[0]:.1e} median {ef[1]:.1e}"
        print(line)


def scipy_green():
    try:
        import scipy
    except ImportError:
        print("scipy is not installed: the scipy comparison is skipped")
        return
    import importlib.util

    path = ROOT / "crates" / "fracosc-cli" / "bench" / "green_scipy.py"
    spec = importlib.util.spec_from_file_location("green_scipy", path)
    baseline = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(baseline)
    osc = (1.0, 20.0, 400.0, math.pi / 4)
    t = np.sort(np.random.default_rng(1).uniform(0.01, 50.0, 10_000))
    fracosc.green(*osc, t[:100])  # warm-up: pool threads

    def timed(f):
        w, c = time.perf_counter(), time.process_time()
        v = f()
        return v, time.perf_counter() - w, time.process_time() - c

    runs = [timed(lambda: fracosc.green(*osc, t)) for _ in range(REPEAT)]
    g, fw, fc = runs[0][0], min(r[1] for r in runs), min(r[2] for r in runs)
    gs, sw, sc = timed(lambda: baseline.green(*osc, t))
    scale = np.max(np.abs(gs))
    diff = np.max(np.abs(g - gs))
    print(f"green vs scipy {scipy.__version__} (poles + quad), 1e4 t in [0.01, 50]: "
          f"fracosc {fw:.4f} s wall / {fc:.4f} s CPU, scipy {sw:.3f} s wall / {sc:.3f} s CPU; "
          f"speed-up {sw / fw:.0f}x wall, {sc / fc:.0f}x CPU"
          f"\n   max |G - G_scipy| = {diff:.2e} = {diff / scale:.2e} of max|G| ({scale:.4e})")


if __name__ == "__main__":
    import sys

    parts = sys.argv[1:] or ["green", "ml", "scipy"]
    print(f"fracosc {fracosc.__version__}, {os.cpu_count()} cores, best of {REPEAT}")
    for name in parts:
        {"green": green, "ml": ml, "scipy": scipy_green}[name]()
