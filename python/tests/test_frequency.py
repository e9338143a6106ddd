"""The frequency domain: frf against the defining formula in numpy, bit for bit against the
command line, the resonance against a dense scan of |H|, the variances against the classical
closed form and a numpy quadrature; errors as ValueError."""

import math

import numpy as np
import pytest

import fracosc

from conftest import cli

CASES = [
    (1.0, 20.0, 400.0, math.pi / 4),
    (2.0, 0.3, 5.0, 0.5),
    (1.0, 0.5, 1.0, 1.5),
    (1.0, 1.0, 0.0, 0.3),
    (0.5, 2.0, 3.0, 1.0),
]


@pytest.mark.parametrize("m, c, k, alpha", CASES)
def test_frf_is_the_formula(m, c, k, alpha):
    w = np.geomspace(1e-3, 1e3, 301)
    h = fracosc.frf(m, c, k, alpha, w)
    assert h.dtype == np.complex128 and h.shape == w.shape
    ref = 1.0 / (k - m * w**2 + c * (1j * w) ** alpha)
    assert np.max(np.abs(h - ref) / np.abs(ref)) < 1e-13


def test_frf_keeps_the_shape_and_matches_the_command_line():
    m, c, k, alpha = CASES[0]
    w = np.array([[0.0, 1.0, 20.0], [3.5, 100.0, 1e4]])
    h = fracosc.frf(m, c, k, alpha, w)
    assert h.shape == (2, 3)
    _, rows = cli("frf", "--m", "1", "--c", "20", "--k", "400", "--alpha", repr(alpha),
               "--omega", ",".join(repr(float(x)) for x in w.ravel()))
    for hv, row in zip(h.ravel(), rows):
        assert (hv.real, hv.imag) == (float(row[1]), float(row[2]))
    assert isinstance(fracosc.frf(m, c, k, alpha, 1.0), complex)


@pytest.mark.parametrize("m, c, k, alpha", [(1.0, 0.1, 1.0, 1.0), (1.0, 20.0, 400.0, math.pi / 4),
                                            (2.0, 0.3, 5.0, 0.5), (1.0, 0.5, 1.0, 1.5)])
def test_resonance_is_the_maximum_of_a_dense_scan(m, c, k, alpha):
    r = fracosc.resonance(m, c, k, alpha)
    w = np.linspace(0.0, 3.0 * math.sqrt(k / m), 200_001)
    a = np.abs(1.0 / (k - m * w**2 + c * (1j * w) ** alpha))
    i = int(np.argmax(a))
    assert 0 < i < len(w) - 1
    assert abs(r["omega_peak"] - w[i]) <= 2 * (w[1] - w[0])
    assert r["abs_peak"] >= a[i] * (1 - 1e-14)
    # the scan's maximum is below the true one by about |H''| h^2 / 8 (h: the grid step)
    assert abs(r["abs_peak"] - a[i]) <= 1e-6 * a[i]
    if r["half_power_low"] is not None:
        lo = r["half_power_low"]
        hl = abs(1.0 / (k - m * lo**2 + c * (1j * lo) ** alpha))
        assert abs(hl**2 / r["abs_peak"] ** 2 - 0.5) < 1e-12


def test_no_interior_maximum_is_none():
    # heavily damped classical oscillator: |H| falls from omega = 0
    assert fracosc.resonance(1.0, 3.0, 1.0, 1.0) is None


def test_classical_white_noise_variances():
    m, c, k, s0 = 2.0, 0.3, 5.0, 0.7
    s2y, s2v = fracosc.random_stationary(m, c, k, 1.0, ("white", s0))
    # int |H|^2 = pi/(c k), int w^2 |H|^2 = pi/(c m)
    assert abs(s2y - math.pi * s0 / (c * k)) < 1e-13 * s2y
    assert abs(s2v - math.pi * s0 / (c * m)) < 1e-13 * s2v


def test_fractional_variance_against_a_numpy_quadrature():
    m, c, k, alpha, s0 = 1.0, 0.5, 1.0, 0.5, 1.0
    s2y, _ = fracosc.random_stationary(m, c, k, alpha, ("white", s0))
    # w = tan(u) maps [0, pi/2) onto [0, inf); composite Simpson on a fine grid
    u = np.linspace(0.0, math.pi / 2, 400_001)[:-1]
    w = np.tan(u)
    f = np.abs(1.0 / (k - m * w**2 + c * (1j * w) ** alpha)) ** 2 / np.cos(u) ** 2
    hu = u[1] - u[0]
    simpson = hu / 3 * (f[0] + 4 * f[1:-1:2].sum() + 2 * f[2:-1:2].sum() + f[-1])
    assert abs(s2y - 2 * s0 * simpson) < 1e-6 * s2y


@pytest.mark.parametrize("call, message", [
    (lambda: fracosc.frf(1.0, 1.0, 1.0, 0.5, [1.0, -1.0]), "omega"),
    (lambda: fracosc.frf(1.0, 1.0, 1.0, 2.5, 1.0), "alpha"),
    (lambda: fracosc.frf(1.0, 1.0, 0.0, 0.5, 0.0), "unbounded"),
    (lambda: fracosc.resonance(1.0, 0.1, 1.0, 0.5, response="force"), "response = 'force'"),
    (lambda: fracosc.resonance(1.0, 0.0, 1.0, 0.5), "c = 0"),
    (lambda: fracosc.random_stationary(1.0, 1.0, 1.0, 0.5, ("pink", 1.0)), "psd"),
    (lambda: fracosc.random_stationary(1.0, 1.0, 1.0, 0.5, ("white", -1.0)), "S0"),
    (lambda: fracosc.random_stationary(1.0, 0.0, 1.0, 0.5, ("white", 1.0)), "c = 0"),
])
def test_bad_input_is_a_value_error(call, message):
    with pytest.raises(ValueError, match=None) as e:
        call()
    assert message in str(e.value), str(e.value)


# --digits > 15 reads the flags exactly: the exact decimal value of the double pi/4
ALPHA_EXACT = format(__import__("decimal").Decimal(math.pi / 4), "f")


def nstr30(values):
    import mpmath
    with mpmath.workdps(30):
        return [None if v is None else mpmath.nstr(mpmath.mpf(v), 30, min_fixed=1, max_fixed=0)
                for v in values]


def test_digits_30_equal_the_command_line():
    osc = ["--m", "1", "--c", "20", "--k", "400", "--alpha", ALPHA_EXACT, "--digits", "30"]
    args = (1.0, 20.0, 400.0, math.pi / 4)
    head, rows = cli("frf", *osc, "--omega", "0.5,20,300")
    h = fracosc.frf(*args, [0.5, 20.0, 300.0], digits=30)
    assert h.shape == (3,)
    assert nstr30([v.real for v in h]) == nstr30([r[head.index("re")] for r in rows])
    assert nstr30([v.imag for v in h]) == nstr30([r[head.index("im")] for r in rows])

    # a light damper: a sharp interior peak
    head, rows = cli("frf", *osc[:2], "--c", "2", *osc[4:], "--resonance")
    r = fracosc.resonance(1.0, 2.0, 400.0, math.pi / 4, digits=30)
    assert nstr30([r[n] for n in head]) == nstr30(rows[0])

    # binary-exact PSD parameters: the command line reads "0.6" as the decimal, not the double
    for psd in (("white", 1.0), ("kanai-tajimi", 1.0, 15.0, 0.625)):
        head, rows = cli("random", *osc, "--psd", ",".join(map(str, psd)))
        s = fracosc.random_stationary(*args, psd, digits=30)
        assert nstr30(s) == nstr30(rows[0]), psd


def test_digits_agree_with_the_f64_values():
    import mpmath
    args = (2.0, 0.3, 5.0, 0.5)
    w = np.array([0.1, 1.5, 7.0])
    hd = fracosc.frf(*args, w, digits=20)
    assert all(isinstance(v, mpmath.mpc) for v in hd)
    assert np.max(np.abs(np.array(hd, dtype=complex) - fracosc.frf(*args, w))) < \
        1e-14 * np.max(np.abs(hd.astype(complex)))
    r, rd = fracosc.resonance(*args), fracosc.resonance(*args, digits=20)
    for name in ("omega_peak", "abs_peak", "half_power_low", "half_power_high", "zeta_eq"):
        assert abs(float(rd[name]) - r[name]) <= 1e-13 * abs(r[name]), name
    s, sd = fracosc.random_stationary(*args, ("white", 2.0)), \
        fracosc.random_stationary(*args, ("white", 2.0), digits=20)
    assert all(abs(float(b) - a) <= 1e-12 * a for a, b in zip(s, sd))
    assert fracosc.resonance(1.0, 3.0, 1.0, 1.0, digits=20) is None
    # at most 200 digits for the variances
    with pytest.raises(ValueError, match="200"):
        fracosc.random_stationary(*args, ("white", 2.0), digits=201)


def test_random_from_rest_equals_the_cli():
    t = np.array([[0.0, 0.3], [2.0, 25.0]])
    y, yd = fracosc.random_from_rest(1.0, 20.0, 400.0, math.pi / 4, 0.7, t)
    assert y.shape == t.shape and yd.shape == t.shape
    head, rows = cli("random", "--m", "1", "--c", "20", "--k", "400", "--alpha", repr(math.pi / 4),
                     "--psd", "white,0.7", "--t", ",".join(repr(float(x)) for x in t.ravel()))
    assert head == ["t", "sigma2_y", "sigma2_ydot"]
    assert [float(r[1]) for r in rows] == y.ravel().tolist()
    assert [float(r[2]) for r in rows] == yd.ravel().tolist()
    # the variance grows from 0 toward the stationary value
    assert y.ravel()[0] == 0.0 and np.all(np.diff(y.ravel()) > 0)
    with pytest.raises(ValueError, match="t"):
        fracosc.random_from_rest(1.0, 20.0, 400.0, 0.5, 0.7, [-1.0])
