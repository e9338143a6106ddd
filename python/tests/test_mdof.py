"""Several degrees of freedom: the values are the command line's `fracosc mdof` values bit for
bit (the model written by `mdof_model_json` to a file the command reads), numpy matrices are
read exactly, the receptance is the inverse numpy computes, and errors are classed as for
the other functions."""

import json
import math
import subprocess

import numpy as np
import pytest

import fracosc
from conftest import cli_path

T = [0.0, 0.05, 0.5, 1.0, 3.7, 12.0]

# not proportional (C acts on one degree of freedom), closed-form harmonic force
COUPLED = {"alpha": 0.5, "M": [[1, 0], [0, 2]], "C": [[0.4, 0], [0, 0]],
           "K": [[2, -1], [-1, 1]], "y0": [1, 0], "y1": [0, 0.5],
           "force": [None, {"harmonic": ["sin", 1.5, 1]}]}
# proportional (C = 0.3 M + 0.1 K), Caputo, a formula force: the modal route
PROPORTIONAL = {"alpha": "pi/4", "M": np.diag([1.0, 1.5, 0.5]),
                "C": 0.3 * np.diag([1.0, 1.5, 0.5]) + 0.1 * np.array(
                    [[3.0, -1.0, 0.0], [-1.0, 2.0, -1.0], [0.0, -1.0, 1.0]]),
                "K": np.array([[3.0, -1.0, 0.0], [-1.0, 2.0, -1.0], [0.0, -1.0, 1.0]]),
                "y0": np.array([0.1, 0.0, -0.2]), "derivative": "caputo",
                "force": [{"expr": "t*exp(-t)"}, None, {"exp": [math.e, -2.0, 0.0]}]}

# alpha > 1, Caputo with y1 (the H2 kernel), a formula force (stepped) and an exponential one
STEPPED = dict(COUPLED, alpha=1.5, derivative="caputo", y1=[0.3, -0.2],
               force=[{"expr": "t*exp(-t)"}, {"exp": [2.0, -1.0, 0.0]}])


def run_cli(model, *args, tmp_path):
    path = tmp_path / "model.json"
    path.write_text(fracosc.mdof_model_json(model), encoding="utf-8")
    out = subprocess.run([cli_path(), "--format", "json", "mdof", "--model", str(path), *args],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def same(got, want):
    got = np.asarray(got, dtype=np.float64)
    want = np.asarray(want, dtype=np.float64)
    return got.shape == want.shape and got.tobytes() == want.tobytes()


@pytest.mark.parametrize("model,method", [(COUPLED, "auto"), (STEPPED, "auto"),
                                          (PROPORTIONAL, "auto"), (PROPORTIONAL, "matrix")])
def test_solve_equals_the_cli(model, method, tmp_path):
    want = run_cli(model, "--method", method, "--t", ",".join(map(repr, T)), tmp_path=tmp_path)
    r = fracosc.mdof_solve(model, T, method=method)
    assert r.method == want["method"]
    for name in ("y", "ydot", "y_error", "ydot_error"):
        assert same(getattr(r, name), want[name]), name
    assert r.y.shape == (len(model["M"]), len(T))


def test_modes_equal_the_cli(tmp_path):
    for model in (COUPLED, STEPPED, PROPORTIONAL):
        want = run_cli(model, "--modes", tmp_path=tmp_path)
        got = fracosc.mdof_modes(model)
        for name in ("omega", "shapes", "modal_c"):
            assert same(got[name], want[name]), name
        assert got["proportional"] is want["proportional"]
        assert got["coupling"] == want["coupling"]
        for z, w in zip(got["zeros"], want["zeros"]):
            assert same(z.real, [v["re"] for v in w]) and same(z.imag, [v["im"] for v in w])
    assert fracosc.mdof_modes(PROPORTIONAL)["proportional"]
    assert not fracosc.mdof_modes(COUPLED)["proportional"]


def test_green_equals_the_cli(tmp_path):
    want = run_cli(COUPLED, "--green", "--t", ",".join(map(repr, T)), tmp_path=tmp_path)
    g = fracosc.mdof_green(COUPLED, T)
    assert g.shape == (len(T), 2, 2)
    assert same(g.reshape(len(T), 4), want["g"])
    # G(0) = 0 and G'(0) = M^-1
    assert np.all(g[0] == 0.0)
    assert np.allclose(fracosc.mdof_green(COUPLED, [0.0], deriv=1)[0], np.diag([1.0, 0.5]),
                       rtol=0, atol=1e-15)


def test_one_degree_of_freedom_is_the_single_oscillator():
    # the matrices' awkward floats are read exactly (17 significant digits): with M = 1 the
    # one mode is the single oscillator itself, and its response is the same bits
    m, c, k, alpha = 1.0, 0.1 + 0.2, math.sqrt(2.0) * 400.0, math.pi / 4
    t = [0.1, 0.5, 1.0, 2.0]
    model = {"alpha": alpha, "M": np.array([[m]]), "C": np.array([[c]]),
             "K": np.array([[k]]), "y0": [1.0], "force": [{"harmonic": ["cos", 3.0, 2.0]}]}
    r = fracosc.mdof_solve(model, t)
    s = fracosc.solve((m, c, k, alpha), t, y0=1.0, force=fracosc.Force.harmonic("cos", 3.0, 2.0))
    assert r.y[0].tobytes() == s.y.tobytes()
    assert r.ydot[0].tobytes() == s.ydot.tobytes()
    assert fracosc.mdof_modes(model)["modal_c"][0] == c


def test_receptance_is_the_inverse():
    omega = np.array([0.0, 0.3, 1.0, 2.5, 40.0])
    h = fracosc.mdof_frf(COUPLED, omega)
    assert h.shape == (5, 2, 2) and h.dtype == np.complex128
    M, C, K = (np.array(COUPLED[x], dtype=float) for x in "MCK")
    for w, hw in zip(omega, h):
        p = K - w * w * M + (1j * w) ** 0.5 * C
        want = np.linalg.inv(p)
        assert np.max(np.abs(hw - want)) <= 1e-14 * np.max(np.abs(want))


def test_sampled_forces_match_a_formula():
    # samples of a smooth force on a fine grid against the same force as a formula
    ts = np.linspace(0.0, 3.0, 601)
    fs = {"samples": [ts, np.sin(2.0 * ts)]}
    a = fracosc.mdof_solve(dict(COUPLED, force=[fs, None]), [1.0, 3.0])
    b = fracosc.mdof_solve(dict(COUPLED, force=[{"expr": "sin(2*t)"}, None]), [1.0, 3.0])
    # the samples are interpolated: 601 points of sin(2t) give 2.8e-6 of max|y|
    assert np.max(np.abs(a.y - b.y)) < 1e-5 * np.max(np.abs(b.y))
    assert a.method == "matrix"


@pytest.mark.parametrize("change,words", [
    ({"K": [[2, -1], [-0.5, 1]]}, "matrix K is not symmetric: entry [1][2]"),
    ({"M": [[1, 0], [0, -1]]}, "matrix M is not positive definite"),
    ({"C": [[1, 0]]}, "C has 1 entries, expected 2"),
    ({"alpha": 2.5}, "alpha = 2.5"),
    ({"y0": [1, 2, 3]}, "y0 has 3 entries, expected 2"),
    ({"force": [{"csv": "f.csv"}, None]}, "{\"samples\": [t, f]}"),
    ({"spring": 1}, "unknown key \"spring\""),
    ({"K": np.array([[2, np.nan], [np.nan, 1]])}, "K[1][2]: invalid number \"nan\""),
])
def test_bad_models_are_value_errors(change, words):
    with pytest.raises(ValueError) as e:
        fracosc.mdof_solve(dict(COUPLED, **change), [1.0])
    assert words in str(e.value)


def test_bad_arguments_are_value_errors():
    with pytest.raises(ValueError, match="method modal does not apply: the damping is not "
                                         "proportional"):
        fracosc.mdof_solve(COUPLED, [1.0], method="modal")
    with pytest.raises(ValueError, match="method = 'fast'"):
        fracosc.mdof_solve(COUPLED, [1.0], method="fast")
    with pytest.raises(ValueError, match="deriv = 3"):
        fracosc.mdof_green(COUPLED, [1.0], deriv=3)
    with pytest.raises(ValueError):
        fracosc.mdof_solve(COUPLED, [-1.0])
    with pytest.raises(ValueError, match="model = 3"):
        fracosc.mdof_modes(3)


def test_an_undamped_resonance_is_a_computation_error():
    model = {"alpha": 0.5, "M": [[1]], "C": [[0]], "K": [[4]]}
    with pytest.raises(fracosc.ComputationError, match="singular at omega = 2"):
        fracosc.mdof_frf(model, [1.0, 2.0])


def test_covariance_equals_the_cli(tmp_path):
    for model in (COUPLED, PROPORTIONAL):
        want = run_cli(model, "--covariance", "--psd", "white,0.7", tmp_path=tmp_path)
        got = fracosc.mdof_covariance(model, 0.7)
        for name, key in (("y", "cov_y"), ("ydot", "cov_ydot"), ("y_error", "cov_y_error"),
                          ("ydot_error", "cov_ydot_error")):
            assert same(got[name], want[key]), name
    # white noise on the second degree of freedom only: a vector, a matrix, --dof 2
    want = run_cli(COUPLED, "--covariance", "--psd", "white,0.7", "--dof", "2",
                   tmp_path=tmp_path)
    for s0 in ([0.0, 0.7], np.diag([0.0, 0.7])):
        assert same(fracosc.mdof_covariance(COUPLED, s0)["y"], want["cov_y"])


def test_covariance_of_one_viscous_degree_of_freedom():
    # alpha = 1: sigma_y^2 = pi S0 / (c k), sigma_ydot^2 = pi S0 / (c m)
    r = fracosc.mdof_covariance({"alpha": 1, "M": [[2]], "C": [[0.4]], "K": [[3]]}, 0.5)
    assert abs(r["y"][0, 0] / (math.pi * 0.5 / (0.4 * 3)) - 1) < 1e-13
    assert abs(r["ydot"][0, 0] / (math.pi * 0.5 / (0.4 * 2)) - 1) < 1e-13
    with pytest.raises(ValueError):
        fracosc.mdof_covariance(COUPLED, [[1.0, 2.0], [0.0, 1.0]])  # not symmetric
