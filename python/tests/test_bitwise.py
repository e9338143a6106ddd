"""Python values are the Rust values bit for bit: compared with the command line's shortest
round-trip output (`{:e}` of the f64) built from the same checkout."""

import math

import numpy as np

import fracosc
from conftest import cli

ALPHA = repr(math.pi / 4)
# the exact decimal value of that double: the command line reads --digits > 15 flags exactly
ALPHA_EXACT = format(__import__("decimal").Decimal(math.pi / 4), "f")
T = [0.0, 1e-3, 0.05, 0.5, 1.0, 3.7, 25.0]
TS = ",".join(repr(x) for x in T)


def test_green_equals_the_cli():
    for deriv in (0, 1, 2):
        _, rows = cli("green", "--m", "1", "--c", "20", "--k", "400", "--alpha", ALPHA,
                      "--deriv", str(deriv), "--t", TS)
        want = np.array([float(r[1]) for r in rows])
        got = fracosc.green(1.0, 20.0, 400.0, math.pi / 4, T, deriv=deriv)
        assert got.tobytes() == want.tobytes(), deriv


def test_ml_equals_the_cli():
    z = [complex(-4, 0), complex(1, 1), complex(-30, 2), complex(0.2, -7)]
    zs = ",".join(f"{w.real!r}{w.imag:+}i" for w in z)
    for alpha, beta in ((0.5, 1.0), (0.9, 1.0), (1.5, 2.0)):
        _, rows = cli("ml", "--alpha", repr(alpha), "--beta", repr(beta), "--z", zs)
        want = np.array([complex(float(r[2]), float(r[3])) for r in rows])
        got = fracosc.ml(alpha, beta, z)
        assert got.tobytes() == want.tobytes(), (alpha, beta)


def test_response_equals_the_cli():
    t = [0.1, 0.5, 1.0, 2.0]
    args = ["response", "--m", "1", "--c", "20", "--k", "400", "--alpha", ALPHA,
            "--t", ",".join(repr(x) for x in t)]
    for extra, force in (
        (["--force-exp", f"{math.e!r},-6,0"], fracosc.Force.exp(math.e, -6.0, 0.0)),
        (["--force-harmonic", "cos,3,2"], fracosc.Force.harmonic("cos", 3.0, 2.0)),
        (["--force", "t*exp(-t)"], "t*exp(-t)"),
        (["--y0", "1", "--derivative", "caputo"], None),
    ):
        head, rows = cli(*args, *extra)
        kw = {"y0": 1.0, "derivative": "caputo"} if force is None else {}
        r = fracosc.solve((1.0, 20.0, 400.0, math.pi / 4), t, force=force, **kw)
        for name, got in (("y", r.y), ("ydot", r.ydot), ("y_error", r.y_error)):
            col = head.index(name)
            want = np.array([float(row[col]) for row in rows])
            assert got.tobytes() == want.tobytes(), (extra, name)


def test_digits_equal_the_cli():
    _, rows = cli("green", "--m", "1", "--c", "20", "--k", "400", "--alpha", ALPHA_EXACT,
                  "--digits", "30", "--t", "0.5,2")
    got = fracosc.green(1.0, 20.0, 400.0, math.pi / 4, [0.5, 2.0], digits=30)
    import mpmath
    with mpmath.workdps(30):
        assert [mpmath.nstr(v, 30, min_fixed=1, max_fixed=0) for v in got] == \
            [mpmath.nstr(mpmath.mpf(r[1]), 30, min_fixed=1, max_fixed=0) for r in rows]
