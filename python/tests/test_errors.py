"""Bad input raises ValueError (the Rust message), a failed target ComputationError; no panic."""

import math
import pickle

import numpy as np
import pytest

import fracosc

OSC = (1.0, 20.0, 400.0, math.pi / 4)


@pytest.mark.parametrize("call, message", [
    (lambda: fracosc.ml(-1.0, 1.0, 1.0), "order alpha must be finite and > 0, got -1"),
    (lambda: fracosc.ml(0.5, 1.0, 1.0, gamma=0.0), "prabhakar parameter gamma must be finite and > 0, got 0"),
    (lambda: fracosc.ml(0.5, 1.0, complex(math.nan, 0)), "argument z.re must be finite, got NaN"),
    (lambda: fracosc.ml(0.5, 1.0, 1.0, deriv=-1), "deriv = -1 is not allowed"),
    (lambda: fracosc.ml(0.5, 1.0, 1.0, deriv=51), "the derivative order must lie in 0..=50"),
    (lambda: fracosc.ml(0.5, 1.0, 1.0, digits=0), "digits must lie in 1..=1000"),
    (lambda: fracosc.ml(0.5, 1.0, 1.0, digits=1001), "digits must lie in 1..=1000"),
    (lambda: fracosc.green(-1.0, 20.0, 400.0, 0.5, 1.0), "m = -1 is not allowed"),
    (lambda: fracosc.green(*OSC, [0.5, -1.0]), "time t = -1"),
    (lambda: fracosc.green(*OSC, math.inf), "time t = inf"),
    (lambda: fracosc.green(*OSC, 1.0, deriv=3), "allowed values are 0 (G), 1 (G'), 2 (G'')"),
    (lambda: fracosc.green(1.0, 20.0, 400.0, math.nan, 1.0), "alpha = NaN is not allowed"),
    (lambda: fracosc.solve(OSC, [1.0], force="exp(-6*t"), "cannot parse force formula 'exp(-6*t'"),
    (lambda: fracosc.solve(OSC, [1.0], force="exp(-6*x)"), "unknown name 'x'"),
    (lambda: fracosc.solve(OSC, [1.0], method="euler"), "method = 'euler' is not allowed"),
    (lambda: fracosc.solve(OSC, [1.0], derivative="gl"), "derivative = 'gl' is not allowed"),
    (lambda: fracosc.solve(OSC, [1.0], force="exp(-6*t)", digits=30), "30 digits are not available for formula and sampled forces"),
    (lambda: fracosc.solve(OSC, [1.0], force="exp(-6*t)", method="closed-form"), "method 'closed-form' does not apply"),
    (lambda: fracosc.solve(OSC, [1.0], method="convolution", steps=-5), "steps = -5 is not allowed"),
    (lambda: fracosc.solve(OSC, [1.0], method="wavelet", coiflet_n=3), "coiflet"),
    (lambda: fracosc.Force.exp(-1.0, 1.0, 0.0), "force parameter h = -1 is not allowed: a finite base h > 0"),
    (lambda: fracosc.Force.harmonic("tan", 1.0), "kind = 'tan' is not allowed"),
    (lambda: fracosc.Force.samples([1.0], dt=0.1), "sampled force is invalid: 1 samples given, at least 2 are needed"),
    (lambda: fracosc.Force.samples([1.0, 2.0], dt=0.0), "dt = 0 is not allowed"),
    (lambda: fracosc.Force.samples([1.0, 2.0], t=[0.0, 0.0]), "times must increase strictly"),
    (lambda: fracosc.Force.samples([1.0, 2.0]), "give exactly one of dt"),
    (lambda: fracosc.Force.samples([[1.0, 2.0]], dt=1.0), "a 1-D array"),
    (lambda: fracosc.Oscillator(1.0, -2.0, 400.0, 0.5), "c = -2 is not allowed"),
    (lambda: fracosc.coiflet_filter(3), "coiflet order n must be even, got 3"),
    (lambda: fracosc.coiflet_filter(0), "n = 0 is not allowed"),
    (lambda: fracosc.coiflet_table(6, 40), "level"),
    (lambda: fracosc.sweep([1.0, -1.0], 20.0, 400.0, 0.5, [0.5]), "parameter set 1 (m = -1"),
])
def test_bad_input_is_a_value_error_with_the_rust_message(call, message):
    with pytest.raises(ValueError) as e:
        call()
    assert message in str(e.value)
    assert not isinstance(e.value, fracosc.ComputationError)


def test_the_message_is_the_rust_display():
    # the same text the command line prints after its flag name
    with pytest.raises(ValueError, match=r"^time t = -1 is not allowed: t must be finite and >= 0$"):
        fracosc.green(*OSC, -1.0)


def test_target_not_met_is_a_computation_error():
    assert issubclass(fracosc.ComputationError, RuntimeError)
    with pytest.raises(fracosc.ComputationError, match="outside the representable range"):
        fracosc.ml(0.5, 1.0, 1000.0)
    with pytest.raises(fracosc.ComputationError):
        fracosc.solve(OSC, [800.0], force=fracosc.Force.exp(math.e, 1.0, 0.0))


def test_wrong_types_are_type_errors():
    with pytest.raises(TypeError):
        fracosc.solve("oscillator", [1.0])
    with pytest.raises(TypeError):
        fracosc.solve(OSC, [1.0], force=3.0)


WEIRD = [math.nan, math.inf, -math.inf, -0.0, 0.0, 5e-324, 1e308, -1e308, 1e-320]


def test_no_input_reaches_a_panic():
    """Every combination of extreme values raises a Python exception or returns finite numbers."""
    calls = []
    for x in WEIRD:
        calls += [
            lambda x=x: fracosc.ml(x, 1.0, 1.0),
            lambda x=x: fracosc.ml(0.5, x, 1.0),
            lambda x=x: fracosc.ml(0.5, 1.0, x),
            lambda x=x: fracosc.ml(0.5, 1.0, complex(1.0, x), gamma=2.0, deriv=3),
            lambda x=x: fracosc.ml(1.5, 1.0, x, digits=20),
            lambda x=x: fracosc.green(x, 20.0, 400.0, 0.5, 1.0),
            lambda x=x: fracosc.green(1.0, x, 400.0, 0.5, [0.0, 1.0]),
            lambda x=x: fracosc.green(1.0, 20.0, x, 0.5, 1.0),
            lambda x=x: fracosc.green(1.0, 20.0, 400.0, x, 1.0),
            lambda x=x: fracosc.green(1.0, 20.0, 400.0, 0.5, x),
            lambda x=x: fracosc.green(1.0, 20.0, 400.0, 0.5, x, digits=20),
            lambda x=x: fracosc.solve(OSC, [x]),
            lambda x=x: fracosc.solve(OSC, [1.0], y0=x, y1=1.0),
            lambda x=x: fracosc.solve(OSC, [1.0], force=fracosc.Force.exp(math.e, x, 0.0)),
            lambda x=x: fracosc.solve(OSC, [1.0], force=fracosc.Force.harmonic("cos", x, 1.0)),
            lambda x=x: fracosc.solve(OSC, [1.0], force=fracosc.Force.samples([0.0, x, 1.0], dt=0.5)),
            lambda x=x: fracosc.solve(OSC, [1.0], method="quadrature", force="sin(t)", rtol=x),
            lambda x=x: fracosc.sweep([1.0, x], 20.0, 400.0, 0.5, [0.5, 1.0]),
            lambda x=x: fracosc.coiflet_table(2, 3, integral=True),
        ]
    seen = set()
    for call in calls:
        try:
            r = call()
        except (ValueError, TypeError, fracosc.ComputationError) as e:
            seen.add(type(e).__name__)
            continue
        except BaseException as e:  # a PanicException derives from BaseException
            pytest.fail(f"{type(e).__name__}: {e}")
        vals = [r] if not hasattr(r, "y") else [r.y, r.ydot]
        for v in vals:
            a = np.asarray(v)
            if a.dtype != object:
                assert np.all(np.isfinite(a)), (call, r)
    assert "ValueError" in seen


def test_forces_and_oscillators_pickle():
    forces = [fracosc.Force.none(), fracosc.Force.exp(2.0, -1.0, 0.5),
              fracosc.Force.harmonic("sin", 3.0, 2.0), fracosc.Force.formula("t^2*exp(-t)"),
              fracosc.Force.samples([1.0, 2.0, 0.5], t=[0.0, 0.3, 1.0])]
    osc = fracosc.Oscillator(*OSC)
    for f in forces:
        g = pickle.loads(pickle.dumps(f))
        assert g.kind == f.kind and repr(g) == repr(f)
        a = fracosc.solve(osc, [0.4, 0.9], force=f)
        b = fracosc.solve(pickle.loads(pickle.dumps(osc)), [0.4, 0.9], force=g)
        assert np.array_equal(a.y, b.y) and np.array_equal(a.ydot, b.ydot)


def unaligned(values, dtype=np.float64):
    """A numpy array whose data pointer is not aligned (as unpickled out-of-band buffers can be)."""
    values = np.asarray(values, dtype=dtype)
    raw = np.zeros(values.nbytes + 1, dtype=np.uint8)
    a = np.frombuffer(raw.data, dtype=dtype, count=values.size, offset=1)
    a[...] = values.ravel()
    assert not a.flags.aligned
    return a


def test_unaligned_and_strided_arrays_are_read_correctly():
    t = np.linspace(0.0, 2.0, 9)
    want = fracosc.green(*OSC, t)
    assert np.array_equal(fracosc.green(*OSC, unaligned(t)), want)
    assert np.array_equal(fracosc.green(*OSC, np.repeat(t, 2)[::2]), want)
    z = np.linspace(-5, 5, 7) + 0.5j
    assert np.array_equal(fracosc.ml(0.5, 1.0, unaligned(z, np.complex128)), fracosc.ml(0.5, 1.0, z))
    r = fracosc.sweep(unaligned([1.0, 2.0]), 20.0, 400.0, 0.5, unaligned(t))
    assert np.array_equal(r.y, fracosc.sweep([1.0, 2.0], 20.0, 400.0, 0.5, t).y)
    f = fracosc.Force.samples(unaligned([0.0, 1.0, 0.5]), dt=0.5)
    ts = t[t <= 1.0]
    assert np.array_equal(fracosc.solve(OSC, ts, force=f).y,
                          fracosc.solve(OSC, ts, force=fracosc.Force.samples([0.0, 1.0, 0.5], dt=0.5)).y)
