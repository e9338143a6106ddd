"""Values against the references computed outside fracosc (tests/reference/*.json)."""

import math

import mpmath
import numpy as np
import pytest

import fracosc
from allowance import (COIFLET_FILTER_ABS, COIFLET_FILTER_MP_ABS, COIFLET_TABLE_ABS, EPS,
                       GREEN_OSC_ABS_OVER_MAX, GREEN_TAIL_REL, ML_FAMILY_KAPPA_EPS, ML_KAPPA_EPS,
                       ML_MP_REL, RESPONSE)
from conftest import load

mpmath.mp.dps = 50


def mpc(d):
    return mpmath.mpc(mpmath.mpf(d["re"]), mpmath.mpf(d["im"]))


def expr(s):
    """A reference parameter written as an expression (pi/4, 2-pi/4) at 50 digits."""
    return mpmath.mpmathify(eval(s, {"pi": mpmath.pi, "__builtins__": {}}))


def test_ml_f64_meets_its_contract_on_the_grid():
    pts = load("mittag_leffler.json")["points"]
    groups = {}
    for p in pts:
        groups.setdefault((p["alpha"], p["beta"]), []).append(p)
    worst = 0.0
    checked = 0
    for (a, b), ps in groups.items():
        z = np.array([complex(float(p["z"]["re"]), float(p["z"]["im"])) for p in ps])
        want = [mpc(p["value"]) for p in ps]
        fine = [abs(w) < 1e300 and (abs(w) > 1e-300 or w == 0) for w in want]
        zf = z[np.array(fine)]
        got = fracosc.ml(a, b, zf)
        dgot = fracosc.ml(a, b, zf, deriv=1)
        for zi, g, dg, w in zip(zf, got, dgot, [w for w, f in zip(want, fine) if f]):
            kappa = max(1.0, abs(zi * dg / g)) if g != 0 else 1.0
            err = float(abs(mpmath.mpc(g) - w))
            ratio = err / (kappa * EPS * float(abs(w)))
            worst = max(worst, ratio)
            assert ratio <= ML_KAPPA_EPS, f"alpha={a} beta={b} z={zi}: {g} vs {w}, {ratio:.1f} kappa eps"
            checked += 1
    assert checked > 100
    print(f"ml f64: worst {worst:.2f} kappa eps over {checked} points")


def test_ml_beyond_f64_is_refused_or_returned_in_arbitrary_precision():
    # E_{1/2,1}(1000) = e^(10^6) erfc(-1000): beyond f64, representable in MPFR
    with pytest.raises(fracosc.ComputationError):
        fracosc.ml(0.5, 1.0, 1000.0)
    v = fracosc.ml(0.5, 1.0, 1000.0, digits=20)
    with mpmath.workdps(30):
        want = mpmath.exp(mpmath.mpf(10) ** 6) * mpmath.erfc(-1000)
        assert abs(v / want - 1) < 1e-19


def test_ml_digits_30_against_the_25_digit_references():
    pts = load("mittag_leffler.json")["points"][::7]
    for p in pts:
        z = complex(float(p["z"]["re"]), float(p["z"]["im"]))
        v = fracosc.ml(p["alpha"], p["beta"], z, digits=30)
        assert isinstance(v, mpmath.mpc)
        w = mpc(p["value"])
        assert abs(v - w) <= ML_MP_REL * abs(w), (p, v)


def cval(v):
    return mpc(v) if isinstance(v, dict) else mpmath.mpmathify(v)


def test_ml_family_derivatives_and_prabhakar():
    checked = 0
    worst = 0.0
    for e in load("mittag_leffler_family.json")["entries"]:
        a, b, g, j = float(expr(e["a"])), float(expr(e["b"])), float(expr(e["gamma"])), e["j"]
        z = complex(cval(e["z"]))
        w = cval(e["value"])
        gamma = None if g == 1.0 else g
        try:
            got = fracosc.ml(a, b, z, gamma=gamma, deriv=j)
        except fracosc.ComputationError:
            assert not (1e-300 < abs(w) < 1e300), e
            continue
        nxt = complex(fracosc.ml(a, b, z, gamma=gamma, deriv=j + 1, digits=20))
        kappa = max(1.0, abs(z * nxt / complex(w))) if w != 0 else 1.0
        ratio = float(abs(mpmath.mpc(got) - w)) / (kappa * EPS * float(abs(w)))
        worst = max(worst, ratio)
        assert ratio <= ML_FAMILY_KAPPA_EPS, (e, got, ratio)
        checked += 1
    assert checked > 50
    print(f"ml family f64: worst {worst:.2f} kappa eps over {checked} points")


def test_green_against_the_reference():
    s = load("green.json")["parameter_sets"][0]
    t = np.array([float(p["t"]) for p in s["points"]])
    osc = (float(s["m"]), float(s["c"]), float(s["k"]), float(expr(s["alpha"])))
    for deriv, key in enumerate(["G", "dG", "d2G"]):
        got = fracosc.green(*osc, t, deriv=deriv)
        want = np.array([float(p[key]) for p in s["points"]])
        scale = np.max(np.abs(want))
        osc_part = t <= 2
        e_osc = np.abs(got - want)[osc_part] / scale
        tail = ~osc_part & (want != 0)
        e_tail = np.abs((got - want)[tail] / want[tail])
        assert e_osc.max() <= GREEN_OSC_ABS_OVER_MAX, key
        assert e_tail.max() <= GREEN_TAIL_REL, key


def test_green_any_shape_and_scalar():
    t = np.linspace(0, 2, 24).reshape(2, 3, 4)
    g = fracosc.green(1.0, 20.0, 400.0, math.pi / 4, t)
    assert g.shape == (2, 3, 4) and g.dtype == np.float64
    assert np.array_equal(g.ravel(), fracosc.green(1.0, 20.0, 400.0, math.pi / 4, t.ravel()))
    # a non-contiguous view is read in logical order
    tt = np.asfortranarray(t)
    assert np.array_equal(fracosc.green(1.0, 20.0, 400.0, math.pi / 4, tt), g)
    assert fracosc.green(1.0, 20.0, 400.0, math.pi / 4, 0.0, deriv=1) == 1.0
    assert fracosc.green(1.0, 20.0, 400.0, math.pi / 4, []).shape == (0,)


def force_of(case):
    f = case["forcing"]
    if f == "0":
        return None, "closed-form"
    if f == "1":
        return fracosc.Force.exp(math.e, 0.0, 0.0), "closed-form"
    v = {"exp(-6*t)": -6.0, "exp(-3*t)": -3.0, "exp(-2*t)": -2.0, "exp(-t)": -1.0,
         "exp(0.5*t)": 0.5, "exp(t)": 1.0}[f]
    return fracosc.Force.exp(math.e, v, 0.0), "closed-form"


def test_responses_against_the_reference():
    for case in load("response.json")["cases"]:
        t = np.array([float(x) for x in case["t"]])
        osc = fracosc.Oscillator(float(case["m"]), float(case["c"]), float(case["k"]),
                                 float(expr(case["alpha"])))
        derivative = "caputo" if case["derivative"].startswith("Caputo") else "rl"
        force, method = force_of(case)
        runs = [(force, method)]
        if case["forcing"] not in ("0",):
            runs.append((case["forcing"], "quadrature"))  # the formula, through quadrature
        for f, want_method in runs:
            r = fracosc.solve(osc, t, force=f, y0=float(case["y0"]), y1=float(case["y1"]),
                              derivative=derivative)
            assert r.method == want_method
            for key, got in (("y", r.y), ("yp", r.ydot)):
                want = np.array([float(x) for x in case[key]])
                err = np.max(np.abs(got - want)) / np.max(np.abs(want))
                assert err <= RESPONSE[want_method], (case["id"], want_method, key, err)


def test_response_digits_40_matches_the_reference_where_inputs_are_exact():
    # alpha = pi/4 is not a double; the rational c, k, m and the forces are: compare the
    # arbitrary-precision value at the double alpha with mpmath's series at that alpha
    case = next(c for c in load("response.json")["cases"] if c["id"] == "fig2")
    osc = (1.0, 20.0, 400.0, math.pi / 4)
    r = fracosc.solve(osc, [0.5, 1.0], force=fracosc.Force.exp(math.e, -6.0, 0.0), digits=30)
    assert r.digits == 30 and all(isinstance(v, mpmath.mpf) for v in r.y)
    want = [mpmath.mpf(case["y"][case["t"].index(s)]) for s in ("0.5", "1")]
    for v, w in zip(r.y, want):
        # the double alpha moves y by about |dy/dalpha| * 3e-17: agreement to ~16 digits
        assert abs(v - w) <= 1e-15 * abs(w)
        assert abs(float(v) - float(w)) <= 1e-14 * abs(w)
    assert np.all(r.y_error < 1e-19)


def test_coiflet_filters():
    ref = load("coiflet_filters.json")
    for key, family in (("standard", "standard"), ("paper_table1", "paper")):
        for n, entry in ref[key].items():
            want = np.array([float(a) for a in entry["a"]])
            got = fracosc.coiflet_filter(int(n), family=family)
            assert got.shape == want.shape
            assert np.max(np.abs(got - want)) <= COIFLET_FILTER_ABS, (key, n)
            mp = fracosc.coiflet_filter(int(n), family=family, digits=30)
            err = max(abs(mpmath.mpf(g) - mpmath.mpf(w)) for g, w in zip(mp, entry["a"]))
            assert err <= COIFLET_FILTER_MP_ABS, (key, n, err)


def test_coiflet_tables():
    ref = load("coiflet_tables.json")
    for key, family in (("standard", "standard"), ("paper_table1", "paper")):
        for n, entry in ref[key].items():
            for integral, field in ((False, "phi"), (True, "phiF")):
                x, v = fracosc.coiflet_table(int(n), ref["J"], family=family, integral=integral)
                want = np.array([float(s) for s in entry[field]])
                assert np.max(np.abs(v - want)) <= COIFLET_TABLE_ABS, (key, n, field)
                assert x[1] == 1 / 64


def test_digits_without_mpmath_are_decimal_strings(monkeypatch):
    monkeypatch.setattr(fracosc, "_mpmath", lambda: None)
    g = fracosc.green(1.0, 20.0, 400.0, math.pi / 4, [0.5, 1.0], digits=25)
    assert g.dtype == object and all(isinstance(v, str) for v in g)
    e = fracosc.ml(0.5, 1.0, -4.0, digits=20)
    assert isinstance(e, tuple) and all(isinstance(s, str) for s in e)
    monkeypatch.undo()
    m = fracosc.green(1.0, 20.0, 400.0, math.pi / 4, [0.5, 1.0], digits=25)
    with mpmath.workdps(25):
        assert [mpmath.mpf(s) for s in g] == list(m)
    with mpmath.workdps(20):
        assert mpmath.mpc(*e) == fracosc.ml(0.5, 1.0, -4.0, digits=20)
