"""fracosc: the fractional oscillator ``m y'' + c D^alpha y + k y = f(t)`` from numpy.

Every function takes numpy arrays (any shape) and returns arrays of the same shape,
computed in Rust with the interpreter lock released and threads inside. With
``digits > 15`` values are verified to that many digits and come back as ``mpmath.mpf`` /
``mpmath.mpc`` when mpmath is installed, else as decimal strings (a pair of strings
``(re, im)`` for a complex value).

Bad input raises ``ValueError`` with the message of the Rust error; a valid request that
cannot reach its accuracy target raises :class:`ComputationError` (a ``RuntimeError``).
"""

from __future__ import annotations

import numpy as np

from . import _fracosc
from ._fracosc import MAX_DERIV, MAX_DIGITS, ComputationError, Force, Oscillator, __version__

__all__ = [
    "ComputationError",
    "Force",
    "MAX_DERIV",
    "MAX_DIGITS",
    "Oscillator",
    "MdofSolution",
    "Solution",
    "SweepResult",
    "coiflet_filter",
    "coiflet_table",
    "frf",
    "green",
    "mdof_covariance",
    "mdof_frf",
    "mdof_green",
    "mdof_model_json",
    "mdof_modes",
    "mdof_solve",
    "ml",
    "random_from_rest",
    "random_stationary",
    "resonance",
    "solve",
    "sweep",
    "__version__",
]


def _mpmath():
    try:
        import mpmath
    except ImportError:
        return None
    return mpmath


def _decimals(values, shape, digits, is_complex=False):
    """An object array of mpmath numbers (or decimal strings) in ``shape``."""
    out = np.empty(len(values), dtype=object)
    mpmath = _mpmath()
    if mpmath is None:
        for i, v in enumerate(values):
            out[i] = tuple(v) if is_complex else v
    else:
        with mpmath.workdps(digits):
            for i, v in enumerate(values):
                out[i] = mpmath.mpc(*v) if is_complex else mpmath.mpf(v)
    out = out.reshape(shape)
    return out[()] if out.ndim == 0 else out


def _shaped(a):
    return a[()] if a.ndim == 0 else a


def ml(alpha, beta, z, *, gamma=None, deriv=0, digits=None):
    r = _fracosc.ml(alpha, beta, z, gamma=gamma, deriv=deriv, digits=digits)
    if isinstance(r, list):
        return _decimals(r, np.shape(z), digits, is_complex=True)
    return _shaped(r)


def green(m, c, k, alpha, t, *, deriv=0, digits=None):
    r = _fracosc.green(m, c, k, alpha, t, deriv=deriv, digits=digits)
    if isinstance(r, list):
        return _decimals(r, np.shape(t), digits)
    return _shaped(r)


class Solution:
    """The response of :func:`solve`: arrays in the shape of ``t``."""

    __slots__ = ("t", "y", "ydot", "y_error", "ydot_error", "method", "work", "digits")

    def __init__(self, t, y, ydot, y_error, ydot_error, method, work, digits):
        self.t = t
        self.y = y
        self.ydot = ydot
        self.y_error = y_error
        self.ydot_error = ydot_error
        self.method = method
        self.work = work
        self.digits = digits

    def __repr__(self):
        return (
            f"Solution(method={self.method!r}, digits={self.digits}, points={np.size(self.t)}, "
            f"max|y|={np.max(np.abs(np.asarray(self.y, dtype=float)), initial=0.0):.6g})"
        )

    def __reduce__(self):
        return (Solution, tuple(getattr(self, s) for s in self.__slots__))


def solve(oscillator, t, *, force=None, y0=0.0, y1=0.0, derivative="rl", method="auto",
          digits=None, rtol=1e-15, steps=100_000, coiflet_n=6, coiflet_family="paper", scale=8):
    d = _fracosc.solve(oscillator, t, force=force, y0=y0, y1=y1, derivative=derivative,
                       method=method, digits=digits, rtol=rtol, steps=steps,
                       coiflet_n=coiflet_n, coiflet_family=coiflet_family, scale=scale)
    shape = np.shape(t)
    if "y_decimal" in d:
        y = _decimals(d["y_decimal"], shape, d["digits"])
        ydot = _decimals(d["ydot_decimal"], shape, d["digits"])
    else:
        y, ydot = _shaped(d["y"]), _shaped(d["ydot"])
    return Solution(_shaped(d["t"]), y, ydot, _shaped(d["y_error"]), _shaped(d["ydot_error"]),
                    d["method"], d["work"], d["digits"])


class SweepResult:
    """The responses of :func:`sweep`: arrays of shape ``params_shape + t.shape``."""

    __slots__ = ("y", "ydot", "y_error", "ydot_error", "method")

    def __init__(self, y, ydot, y_error, ydot_error, method):
        self.y = y
        self.ydot = ydot
        self.y_error = y_error
        self.ydot_error = ydot_error
        self.method = method

    def __repr__(self):
        return f"SweepResult(shape={self.y.shape})"

    def __reduce__(self):
        return (SweepResult, tuple(getattr(self, s) for s in self.__slots__))


def sweep(m, c, k, alpha, t, *, force=None, y0=0.0, y1=0.0, derivative="rl", method="auto",
          rtol=1e-15, steps=100_000, coiflet_n=6, coiflet_family="paper", scale=8):
    m, c, k, alpha = np.broadcast_arrays(*(np.asarray(x, dtype=np.float64) for x in (m, c, k, alpha)))
    pshape = m.shape
    t = np.asarray(t, dtype=np.float64)
    d = _fracosc.sweep(np.ravel(m), np.ravel(c), np.ravel(k), np.ravel(alpha), np.ravel(t),
                       force=force, y0=y0, y1=y1, derivative=derivative, method=method,
                       rtol=rtol, steps=steps, coiflet_n=coiflet_n,
                       coiflet_family=coiflet_family, scale=scale)
    shape = pshape + t.shape
    return SweepResult(*(d[n].reshape(shape) for n in ("y", "ydot", "y_error", "ydot_error")),
                       np.array(d["method"], dtype=object).reshape(pshape))


def frf(m, c, k, alpha, omega, *, digits=None):
    r = _fracosc.frf(m, c, k, alpha, omega, digits=digits)
    if isinstance(r, list):
        return _decimals(r, np.shape(omega), digits, is_complex=True)
    return _shaped(r)


def _decimal(v, digits):
    """One decimal string as ``mpmath.mpf`` (or the string without mpmath); None stays."""
    if v is None:
        return None
    mpmath = _mpmath()
    if mpmath is None:
        return v
    with mpmath.workdps(digits):
        return mpmath.mpf(v)


def resonance(m, c, k, alpha, *, response="displacement", digits=None):
    r = _fracosc.resonance(m, c, k, alpha, response=response, digits=digits)
    if r is not None and isinstance(r["omega_peak"], str):
        r = {name: _decimal(v, digits) for name, v in r.items()}
    return r


def random_stationary(m, c, k, alpha, psd, *, digits=None):
    r = _fracosc.random_stationary(m, c, k, alpha, tuple(psd), digits=digits)
    if isinstance(r[0], str):
        r = tuple(_decimal(v, digits) for v in r)
    return r


def random_from_rest(m, c, k, alpha, s0, t):
    return _fracosc.random_from_rest(m, c, k, alpha, s0, t)


def _json_value(v):
    """A model value as JSON data: floats as shortest round-trip strings (read exactly)."""
    if isinstance(v, np.ndarray):
        v = v.tolist()
    if isinstance(v, (bool, np.bool_)):
        return bool(v)
    if isinstance(v, (int, np.integer)):
        return int(v)
    if isinstance(v, (float, np.floating)):
        return repr(float(v))
    if isinstance(v, dict):
        return {str(k): _json_value(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_json_value(x) for x in v]
    return v


def _mdof_model(model):
    """The model's JSON text and the sample arrays of its ``{"samples": [t, f]}`` forces."""
    import json

    if isinstance(model, (str, bytes)):
        return (model.decode() if isinstance(model, bytes) else model), []
    if not isinstance(model, dict):
        raise ValueError(f"model = {model!r} is not allowed: a dict in the model-file schema "
                         "or its JSON text")
    model = dict(model)
    samples = []
    force = model.get("force")
    if isinstance(force, (list, tuple)):
        entries = []
        for f in force:
            if isinstance(f, dict) and set(f) == {"samples"}:
                try:
                    t, v = f["samples"]
                    pair = (np.asarray(t, dtype=np.float64).ravel().tolist(),
                            np.asarray(v, dtype=np.float64).ravel().tolist())
                except (TypeError, ValueError):
                    raise ValueError(f"force {{'samples': ...}} = {f['samples']!r} is not "
                                     "allowed: a pair [t, f] of equal-length arrays") from None
                f = {"csv": f"#{len(samples)}"}
                samples.append(pair)
            entries.append(f)
        model["force"] = entries
    return json.dumps(_json_value(model)), samples


def mdof_model_json(model):
    return _mdof_model(model)[0]


class MdofSolution:
    """The response of :func:`mdof_solve`: arrays of shape ``(n,) + t.shape``."""

    __slots__ = ("t", "y", "ydot", "y_error", "ydot_error", "method")

    def __init__(self, t, y, ydot, y_error, ydot_error, method):
        self.t = t
        self.y = y
        self.ydot = ydot
        self.y_error = y_error
        self.ydot_error = ydot_error
        self.method = method

    def __repr__(self):
        return f"MdofSolution(method={self.method!r}, shape={self.y.shape})"

    def __reduce__(self):
        return (MdofSolution, tuple(getattr(self, s) for s in self.__slots__))


def mdof_solve(model, t, *, method="auto"):
    text, samples = _mdof_model(model)
    d = _fracosc.mdof_solve(text, samples, t, method=method)
    return MdofSolution(np.asarray(t, dtype=np.float64), d["y"], d["ydot"], d["y_error"],
                        d["ydot_error"], d["method"])


def mdof_modes(model):
    text, samples = _mdof_model(model)
    return _fracosc.mdof_modes(text, samples)


def mdof_green(model, t, *, deriv=0):
    text, samples = _mdof_model(model)
    return _fracosc.mdof_green(text, samples, t, deriv=deriv)["g"]


def mdof_frf(model, omega):
    text, samples = _mdof_model(model)
    return _fracosc.mdof_frf(text, samples, omega)


def mdof_covariance(model, s0):
    import json

    text, samples = _mdof_model(model)
    try:
        n = max(len(json.loads(text).get("M", [])), 1)
    except (ValueError, TypeError, AttributeError):
        n = 1  # the model reader reports what is wrong
    a = np.asarray(s0, dtype=float)
    if a.ndim == 0:
        a = np.diag(np.full(n, float(a)))
    elif a.ndim == 1:
        a = np.diag(a)
    r = _fracosc.mdof_covariance(text, samples, a.tolist())
    return {k: np.asarray(v) for k, v in r.items()}


def coiflet_filter(n, *, family="standard", digits=None):
    r = _fracosc.coiflet_filter(n, family=family, digits=digits)
    if isinstance(r, list):
        return _decimals(r, (len(r),), digits)
    return r


def coiflet_table(n, level, *, family="standard", integral=False, digits=None):
    x, v = _fracosc.coiflet_table(n, level, family=family, integral=integral, digits=digits)
    if isinstance(v, list):
        v = _decimals(v, (len(v),), digits)
    return x, v


def _docs_from_stub():
    """The numpy-doc docstrings live once, in ``__init__.pyi``; give them to the functions."""
    import ast
    import os

    path = os.path.join(os.path.dirname(__file__), "__init__.pyi")
    try:
        with open(path, encoding="utf-8") as f:
            tree = ast.parse(f.read())
    except OSError:
        return
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            obj = globals().get(node.name)
            doc = ast.get_docstring(node)
            if doc and obj is not None and getattr(obj, "__module__", None) == __name__:
                obj.__doc__ = doc


_docs_from_stub()
