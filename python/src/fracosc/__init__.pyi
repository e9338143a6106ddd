"""fracosc: the fractional oscillator ``m y'' + c D^alpha y + k y = f(t)`` from numpy.

Every function takes numpy arrays (any shape) and returns arrays of the same shape,
computed in Rust with the interpreter lock released and threads inside; the values are the
Rust values bit for bit. With ``digits > 15`` values are verified to that many significant
digits and come back as ``mpmath.mpf`` / ``mpmath.mpc`` (created at ``mpmath.workdps(digits)``;
raise ``mpmath.mp.dps`` before computing with them) when mpmath is installed, else as decimal
strings (a pair ``(re, im)`` of strings for a complex value). The f64 arguments are taken as
the exact binary numbers they are (``alpha=math.pi/4`` is the double nearest pi/4).

Bad input raises ``ValueError`` with the message of the Rust error; a valid request that
cannot reach its accuracy target raises :class:`ComputationError`.
"""

from typing import Any, Dict, Literal, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str
MAX_DIGITS: int
"""Largest ``digits`` accepted (1000)."""
MAX_DERIV: int
"""Largest derivative order of :func:`ml` (50)."""

_Real = Union[float, npt.ArrayLike]
_Complex = Union[complex, npt.ArrayLike]
_Derivative = Literal["rl", "caputo"]
_Method = Literal["auto", "closed-form", "quadrature", "convolution", "wavelet"]

class ComputationError(RuntimeError):
    """A valid request whose value could not be computed to its accuracy target.

    Raised when a series or quadrature does not converge, digits cannot be verified, or a
    value is outside the f64 range (ask for ``digits > 15`` then). Bad input raises
    ``ValueError`` instead.
    """

class Oscillator:
    """The oscillator ``m y'' + c D^alpha y + k y``, its parameters validated once.

    Parameters
    ----------
    m : float
        Mass, ``m > 0``.
    c : float
        Damping coefficient, ``c >= 0``.
    k : float
        Stiffness, ``k >= 0``.
    alpha : float
        Order of the fractional derivative, ``0 < alpha < 2`` (``alpha = 1``: the classical
        viscous damper; ``alpha = 1.5``: Bagley-Torvik).

    Raises
    ------
    ValueError
        A parameter outside its range; the message names it and says what is allowed.

    Examples
    --------
    >>> import math, fracosc
    >>> fracosc.Oscillator(1.0, 20.0, 400.0, math.pi / 4)
    Oscillator(m=1.0, c=20.0, k=400.0, alpha=0.7853981633974483)
    """

    def __init__(self, m: float, c: float, k: float, alpha: float) -> None: ...
    @property
    def m(self) -> float: ...
    @property
    def c(self) -> float: ...
    @property
    def k(self) -> float: ...
    @property
    def alpha(self) -> float: ...

class Force:
    """A force ``f(t)``; build one with the static methods. Picklable.

    Examples
    --------
    >>> import math, fracosc
    >>> fracosc.Force.exp(math.e, -6.0, 0.0).kind
    'exp'
    """

    @staticmethod
    def none() -> "Force":
        """No force (free vibration)."""
    @staticmethod
    def exp(h: float, v: float, theta: float) -> "Force":
        """``f = h^(v t + theta)`` (``h = e``: ``e^(v t + theta)``), solved in closed form.

        Raises
        ------
        ValueError
            Unless ``h > 0`` and ``h^theta`` is finite and non-zero.
        """
    @staticmethod
    def harmonic(kind: Literal["sin", "cos"], omega: float, amplitude: float = 1.0) -> "Force":
        """``f = amplitude * sin(omega t)`` or ``cos``, solved in closed form."""
    @staticmethod
    def formula(text: str) -> "Force":
        """A formula in ``t``: ``+ - * / ^``, ``pi``, ``e``, exp ln log10 sqrt abs sin cos tan
        sinh cosh tanh; solved by adaptive Gauss quadrature of the Duhamel integral.

        Raises
        ------
        ValueError
            The formula does not parse; the message says where.
        """
    @staticmethod
    def samples(values: npt.ArrayLike, dt: Optional[float] = None,
                t: Optional[npt.ArrayLike] = None, t0: float = 0.0) -> "Force":
        """Sampled force values at ``t0 + i*dt`` or at the times ``t`` (exactly one of the two),
        solved by product integration, exact per exponential mode of G.

        Raises
        ------
        ValueError
            Fewer than 2 samples, a non-finite value, times that do not increase strictly.
        """
    @property
    def kind(self) -> Literal["none", "exp", "harmonic", "formula", "samples"]: ...

class Solution:
    """The result of :func:`solve`, arrays in the shape of ``t``.

    Attributes
    ----------
    t : numpy.ndarray
        The times.
    y, ydot : numpy.ndarray
        ``y(t)`` and ``y'(t)``: float64, or (``digits > 15``) object arrays of ``mpmath.mpf``
        (or decimal strings).
    y_error, ydot_error : numpy.ndarray
        Error bounds (estimates for quadrature) of the float64 values ``float(y)``.
    method : str
        The method used: ``closed-form``, ``quadrature``, ``convolution`` or ``wavelet``.
    work : int
        Terms, nodes or steps spent.
    digits : int
        The digits asked for (15 for f64).
    """

    t: np.ndarray
    y: np.ndarray
    ydot: np.ndarray
    y_error: np.ndarray
    ydot_error: np.ndarray
    method: str
    work: int
    digits: int

class SweepResult:
    """The result of :func:`sweep`: float64 arrays of shape ``params_shape + t.shape``.

    Attributes
    ----------
    y, ydot, y_error, ydot_error : numpy.ndarray
        As in :class:`Solution`, one row per parameter set.
    method : numpy.ndarray
        The method used per parameter set (object array of str, ``params_shape``).
    """

    y: np.ndarray
    ydot: np.ndarray
    y_error: np.ndarray
    ydot_error: np.ndarray
    method: np.ndarray

def ml(alpha: float, beta: float, z: _Complex, *, gamma: Optional[float] = None,
       deriv: int = 0, digits: Optional[int] = None) -> Any:
    """Mittag-Leffler function ``E_{alpha,beta}(z) = sum_k z^k / Gamma(alpha k + beta)``.

    With ``gamma`` the Prabhakar function ``E^gamma_{alpha,beta}(z) = sum_k (gamma)_k z^k /
    (k! Gamma(alpha k + beta))``; with ``deriv = j`` the j-th derivative in z.

    Parameters
    ----------
    alpha : float
        ``alpha > 0``.
    beta : float
        Real ``beta``.
    z : complex or array_like
        Points, any shape; real input is cast to complex128.
    gamma : float, optional
        ``gamma > 0`` for the three-parameter function.
    deriv : int, optional
        Derivative order, ``0 <= deriv <= 50``.
    digits : int, optional
        Verified significant digits, ``1 <= digits <= 1000``; ``None`` or ``<= 15`` computes
        in f64 (``|E - Et| <= 100 kappa eps |Et|`` with ``kappa = max(1, |z E'/E|)``).

    Returns
    -------
    numpy.ndarray or complex
        complex128 in the shape of ``z`` (a scalar for scalar ``z``); for ``digits > 15`` an
        object array of ``mpmath.mpc`` or of ``(re, im)`` decimal-string pairs.

    Raises
    ------
    ValueError
        Parameters outside the domain (alpha <= 0, gamma <= 0, non-finite z, bad digits or
        deriv).
    ComputationError
        A value outside the f64 range (ask for ``digits > 15``) or digits that cannot be
        verified within the precision cap.

    Examples
    --------
    >>> import fracosc
    >>> abs(complex(fracosc.ml(1.0, 1.0, 1.0)) - 2.718281828459045) < 1e-15   # E_{1,1} = exp
    True
    """

def green(m: float, c: float, k: float, alpha: float, t: _Real, *, deriv: int = 0,
          digits: Optional[int] = None) -> Any:
    """Green's function ``G = L^-1[1/(m s^2 + c s^alpha + k)]`` or its derivatives.

    Parameters
    ----------
    m, c, k, alpha : float
        The oscillator (as :class:`Oscillator`).
    t : float or array_like
        Times ``t >= 0``, any shape.
    deriv : {0, 1, 2}
        ``G``, ``G'`` or ``G''``.
    digits : int, optional
        Verified significant digits (``> 15``: arbitrary precision, the paper's double series
        or poles + branch cut at planned precision).

    Returns
    -------
    numpy.ndarray or float
        float64 in the shape of ``t``; for ``digits > 15`` an object array of ``mpmath.mpf``
        or decimal strings.

    Raises
    ------
    ValueError
        Invalid parameters, a negative or non-finite time, bad ``deriv`` or ``digits``, a
        request over the work budget.
    ComputationError
        A value that could not be verified.

    Examples
    --------
    >>> import math, fracosc
    >>> float(fracosc.green(1.0, 20.0, 400.0, math.pi / 4, 0.0, deriv=1))   # G'(0) = 1/m
    1.0
    """

def solve(oscillator: Union[Oscillator, Tuple[float, float, float, float]], t: _Real, *,
          force: Union[None, Force, str] = None, y0: float = 0.0, y1: float = 0.0,
          derivative: _Derivative = "rl", method: _Method = "auto",
          digits: Optional[int] = None, rtol: float = 1e-15, steps: int = 100_000,
          coiflet_n: int = 6, coiflet_family: Literal["paper", "standard"] = "paper",
          scale: int = 8) -> Solution:
    """The response ``y(t)``, ``y'(t)`` with error estimates.

    ``y = m y0 G' + m y1 G + (G * f)(t)`` (Riemann-Liouville initial conditions, the paper's
    Eq. 21) or, with ``derivative="caputo"``, ``y = y0 (1 - k int_0^t G) + m y1 G + G * f``.

    Parameters
    ----------
    oscillator : Oscillator or tuple
        The oscillator, or ``(m, c, k, alpha)``.
    t : float or array_like
        Times ``t >= 0``, any shape.
    force : Force or str, optional
        The force; a string is a formula in ``t``. ``None``: free vibration.
    y0, y1 : float
        ``y(0)`` and ``y'(0)``.
    derivative : {"rl", "caputo"}
        Meaning of ``D^alpha`` for the initial conditions.
    method : {"auto", "closed-form", "quadrature", "convolution", "wavelet"}
        ``auto`` picks the most accurate method that applies: closed forms for none/exp/
        harmonic forces, quadrature for formulas, convolution for samples.
    digits : int, optional
        ``> 15``: verified digits in arbitrary precision (closed-form forces only).
    rtol : float
        Relative tolerance of ``method="quadrature"``.
    steps : int
        Uniform steps of ``method="convolution"`` for a non-sampled force.
    coiflet_n, coiflet_family, scale : int, str, int
        The paper's Coiflet quadrature (``method="wavelet"``): order N, family, step
        ``2^-scale``.

    Returns
    -------
    Solution

    Raises
    ------
    ValueError
        Invalid parameters, times, force or options; a method that does not apply to the
        force; ``digits > 15`` for a formula or sampled force.
    ComputationError
        A quadrature that cannot meet its tolerance, an overflow, unverifiable digits.

    Examples
    --------
    >>> import math, fracosc
    >>> osc = fracosc.Oscillator(1.0, 20.0, 400.0, math.pi / 4)
    >>> r = fracosc.solve(osc, [0.5], force=fracosc.Force.exp(math.e, -6.0, 0.0))
    >>> r.method, bool(abs(r.y[0] - 2.0439443087960968e-4) < 1e-17)
    ('closed-form', True)
    """

def sweep(m: _Real, c: _Real, k: _Real, alpha: _Real, t: _Real, *,
          force: Union[None, Force, str] = None, y0: float = 0.0, y1: float = 0.0,
          derivative: _Derivative = "rl", method: _Method = "auto", rtol: float = 1e-15,
          steps: int = 100_000, coiflet_n: int = 6,
          coiflet_family: Literal["paper", "standard"] = "paper",
          scale: int = 8) -> SweepResult:
    """:func:`solve` for many parameter sets in one call, in parallel in Rust.

    ``m, c, k, alpha`` are broadcast together (numpy rules) to ``params_shape``; each set is
    solved at all of ``t``. Every set is computed on its own and sequentially, so the same
    sets in chunks (e.g. through Dask) give identical bits.

    Parameters
    ----------
    m, c, k, alpha : float or array_like
        Parameter sets.
    t : float or array_like
        Times ``t >= 0``.
    force, y0, y1, derivative, method, rtol, steps, coiflet_n, coiflet_family, scale
        As in :func:`solve` (f64 only).

    Returns
    -------
    SweepResult
        Arrays of shape ``params_shape + t.shape``.

    Raises
    ------
    ValueError
        As :func:`solve`, the message naming the first bad parameter set (flat index).
    ComputationError
        As :func:`solve`.

    Examples
    --------
    >>> import numpy as np, fracosc
    >>> s = fracosc.sweep(1.0, [10.0, 20.0], 400.0, np.pi / 4, np.linspace(0, 1, 11),
    ...                   force=fracosc.Force.exp(np.e, -6.0, 0.0))
    >>> s.y.shape
    (2, 11)
    """

def frf(m: float, c: float, k: float, alpha: float, omega: _Real, *,
        digits: Optional[int] = None) -> Any:
    """Receptance ``H(i omega) = 1/(k - m omega^2 + c (i omega)^alpha)``.

    Parameters
    ----------
    m, c, k, alpha : float
        The oscillator (as :class:`Oscillator`), ``0 < alpha < 2``.
    omega : float or array_like
        Frequencies ``omega >= 0`` (rad per unit time), any shape.
    digits : int, optional
        ``None`` or ``<= 15``: f64. ``16..=1000``: each of the real and imaginary parts
        verified to that many significant digits (``fracosc frf --digits``), by two working
        precisions.

    Returns
    -------
    numpy.ndarray or complex
        complex128 in the shape of ``omega`` (within a few ulps, as ``fracosc frf``); with
        ``digits > 15`` an object array of ``mpmath.mpc`` (or ``(re, im)`` string pairs).

    Raises
    ------
    ValueError
        Invalid parameters, a negative or non-finite frequency, ``omega = 0`` with ``k = 0``.
    ComputationError
        A value outside the f64 range.

    Examples
    --------
    >>> import fracosc
    >>> complex(fracosc.frf(1.0, 2.0, 1.0, 1.0, 1.0))   # classical: 1/(2i) at omega = 1
    -0.5j
    """

def resonance(m: float, c: float, k: float, alpha: float, *,
              response: str = "displacement", digits: Optional[int] = None) -> Optional[dict]:
    """The interior maximum of ``|H|``, ``|i omega H|`` or ``|omega^2 H|``.

    Parameters
    ----------
    m, c, k, alpha : float
        The oscillator, ``0 < alpha < 2``, ``c > 0`` where ``k > 0``.
    response : {"displacement", "velocity", "acceleration"}
        Which modulus.
    digits : int, optional
        ``None`` or ``<= 15``: f64. ``16..=1000``: every value verified to that many
        significant digits (``fracosc frf --resonance --digits``), roots bracketed with
        certain signs.

    Returns
    -------
    dict or None
        ``omega_peak``, ``abs_peak``, ``half_power_low``, ``half_power_high``, ``zeta_eq``
        (``None`` where undefined), or ``None`` when there is no interior maximum. With
        ``digits > 15`` the values are ``mpmath.mpf`` (or decimal strings).

    Raises
    ------
    ValueError
        Invalid parameters, ``response`` or ``digits``; ``c = 0`` with ``k > 0`` (an
        unbounded peak).
    ComputationError
        With ``digits``: a sign that cannot be decided (a peak that nearly vanishes).

    Examples
    --------
    >>> import fracosc
    >>> r = fracosc.resonance(1.0, 0.1, 1.0, 1.0)   # classical: sqrt(1 - 2 zeta^2)
    >>> round(r["omega_peak"], 12)
    0.997496867163
    """

def random_from_rest(m: float, c: float, k: float, alpha: float, s0: float,
                     t: _Real) -> Tuple[np.ndarray, np.ndarray]:
    """Variances from rest under white noise switched on at ``t = 0``.

    ``sigma_y^2(t) = 2 pi S0 int_0^t G(tau)^2 dtau`` and ``sigma_ydot^2(t) = 2 pi S0
    int_0^t G'(tau)^2 dtau`` (as ``fracosc random --psd white,S0 --t ...``): graded
    Gauss-Legendre panels of the Green's function, <= 1e-12 relative.

    Parameters
    ----------
    m, c, k, alpha : float
        The oscillator, ``0 < alpha < 2``.
    s0 : float
        Two-sided PSD of the force, ``>= 0``.
    t : float or array_like
        Times ``t >= 0``, any shape.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        ``sigma_y^2`` and ``sigma_ydot^2``, each of t's shape.

    Raises
    ------
    ValueError
        A bad parameter, PSD or time.
    ComputationError
        The Green's function could not meet its accuracy target.

    Examples
    --------
    >>> import fracosc
    >>> y, yd = fracosc.random_from_rest(1.0, 1.0, 4.0, 0.5, 1.0, [0.0, 40.0])
    >>> float(y[0]), bool(abs(y[1] / fracosc.random_stationary(1, 1, 4, 0.5, ("white", 1.0))[0] - 1) < 1e-3)
    (0.0, True)
    """

def random_stationary(m: float, c: float, k: float, alpha: float,
                      psd: Any, *, digits: Optional[int] = None) -> Tuple[Any, Any]:
    """Stationary variances ``(sigma2_y, sigma2_ydot)`` under a random force.

    Parameters
    ----------
    m, c, k, alpha : float
        The oscillator, ``0 < alpha < 2``, ``c > 0``.
    psd : tuple
        ``("white", S0)`` or ``("kanai-tajimi", S0, omega_g, zeta_g)``: the two-sided PSD
        of the force (``-m`` times the Kanai-Tajimi ground acceleration).
    digits : int, optional
        ``None`` or ``<= 15``: f64. ``16..=200``: both variances verified to that many
        significant digits by a tanh-sinh quadrature in arbitrary precision
        (``fracosc random --digits``).

    Returns
    -------
    tuple of float
        ``sigma2_y = int |H|^2 S d omega`` and ``sigma2_ydot = int omega^2 |H|^2 S d omega``
        over the whole real line; with ``digits > 15`` two ``mpmath.mpf`` (or decimal
        strings).

    Raises
    ------
    ValueError
        Invalid parameters or PSD, ``digits > 200``, or a variance that diverges (``c = 0``;
        ``k = 0`` with ``alpha >= 1/2`` for white noise).
    ComputationError
        A quadrature that did not reach its tolerance.

    Examples
    --------
    >>> import math, fracosc
    >>> s2y, s2v = fracosc.random_stationary(1.0, 0.2, 1.0, 1.0, ("white", 1.0))
    >>> round(s2y / (math.pi / (0.2 * 1.0)), 12)   # classical: pi S0 / (c k)
    1.0
    """

_Model = Union[dict, str]
_MdofMethod = Literal["auto", "modal", "matrix"]

class MdofSolution:
    """The response of :func:`mdof_solve`.

    Attributes
    ----------
    t : numpy.ndarray
        The times (float64).
    y, ydot : numpy.ndarray
        Displacements and velocities, shape ``(n,) + t.shape``: ``y[i]`` is degree of
        freedom ``i + 1``.
    y_error, ydot_error : numpy.ndarray
        Estimated absolute errors, same shape.
    method : str
        The route taken: ``"modal"`` or ``"matrix"``.
    """

    t: np.ndarray
    y: np.ndarray
    ydot: np.ndarray
    y_error: np.ndarray
    ydot_error: np.ndarray
    method: str

def mdof_model_json(model: _Model) -> str:
    """The JSON text of a model, as ``fracosc mdof --model FILE`` reads it.

    Every float (numpy arrays included) is written as its shortest round-trip decimal
    string, which the model reader takes exactly; integers and strings are written as
    given. ``{"samples": [t, f]}`` forces become ``{"csv": "#i"}`` placeholders (the command
    line needs a CSV file there).

    Parameters
    ----------
    model : dict or str
        A model (see :func:`mdof_solve`) or its JSON text (returned unchanged).

    Returns
    -------
    str

    Examples
    --------
    >>> import fracosc
    >>> fracosc.mdof_model_json({"alpha": 0.5, "M": [[1]], "C": [[0.1]], "K": [[4]]})
    '{"alpha": "0.5", "M": [[1]], "C": [["0.1"]], "K": [[4]]}'
    """

def mdof_solve(model: _Model, t: _Real, *, method: _MdofMethod = "auto") -> MdofSolution:
    """Responses of ``M y'' + C D^alpha y + K y = F(t)``, ``y(0) = y0``, ``y'(0) = y1``.

    As ``fracosc mdof --model FILE``, bit for bit.

    Parameters
    ----------
    model : dict or str
        The model, in the schema of the command line's model file (or its JSON text)::

            {"alpha": 0.5,                          # 0 < alpha < 2 (number or "pi/4")
             "M": [[1, 0], [0, 1]],                 # symmetric positive definite
             "C": [[0.2, 0], [0, 0]],               # symmetric positive semidefinite
             "K": [[2, -1], [-1, 1]],               # symmetric positive semidefinite
             "y0": [1, 0], "y1": [0, 0],            # optional, default zeros
             "derivative": "rl",                    # or "caputo"; optional
             "force": [None,                        # one entry per degree of freedom
                       {"harmonic": ["sin", 2, 1]}]}

        ``M``, ``C``, ``K`` may be 2-D numpy arrays and the vectors 1-D arrays; numbers may
        be floats, ints or strings in the number grammar (``"pi/4"``, ``"7/10"``). A force
        entry is ``None``, ``{"expr": "t*exp(-t)"}`` (or the bare string),
        ``{"exp": [H, V, THETA]}`` (``H^(V t + THETA)``),
        ``{"harmonic": ["sin"|"cos", OMEGA, A]}`` or ``{"samples": [t, f]}`` (two arrays;
        the command line's ``{"csv": FILE}`` is not read here). Unknown keys are refused.
    t : float or array_like
        Times ``t >= 0``, any shape.
    method : {"auto", "modal", "matrix"}
        ``"modal"``: uncoupled modes (proportional damping only); ``"matrix"``: the matrix
        Green's function (any damping); ``"auto"``: modal when the damping is proportional.

    Returns
    -------
    MdofSolution
        ``y``, ``ydot``, their error estimates (shape ``(n,) + t.shape``) and the route.

    Raises
    ------
    ValueError
        A bad model (the message names the matrix, entry or force: ``matrix K is not
        symmetric: entry [1][2] = ...``), a negative time, ``method="modal"`` on
        non-proportional damping.
    ComputationError
        The zeros of ``det P`` could not be certified, a quadrature did not converge.

    Examples
    --------
    >>> import fracosc
    >>> model = {"alpha": 0.5, "M": [[1, 0], [0, 1]], "C": [[0.4, 0], [0, 0]],
    ...          "K": [[2, -1], [-1, 1]], "y0": [1, 0]}
    >>> r = fracosc.mdof_solve(model, [0.0, 1.0, 2.0])
    >>> r.method, r.y.shape, float(r.y[0, 0])
    ('matrix', (2, 3), 1.0)
    """

def mdof_modes(model: _Model) -> dict:
    """The undamped modes ``K phi = omega^2 M phi`` and the modal damping.

    As ``fracosc mdof --modes``, bit for bit.

    Parameters
    ----------
    model : dict or str
        As for :func:`mdof_solve` (forces and initial values are not used).

    Returns
    -------
    dict
        ``omega`` (float64, ascending), ``shapes`` (``shapes[i]`` is mode ``i + 1``,
        ``Phi^T M Phi = I``), ``modal_c`` (diagonal of ``Phi^T C Phi``), ``proportional``
        (bool: ``Phi^T C Phi`` diagonal to 1e-12), ``coupling`` (its largest off-diagonal
        entry relative to the diagonal), ``zeros`` (per mode, the complex128 zeros of
        ``s^2 + c_i s^alpha + omega_i^2`` on the principal sheet).

    Raises
    ------
    ValueError
        A bad model.

    Examples
    --------
    >>> import fracosc
    >>> d = fracosc.mdof_modes({"alpha": 0.5, "M": [[1, 0], [0, 1]], "C": [[0, 0], [0, 0]],
    ...                         "K": [[2, -1], [-1, 2]]})
    >>> [round(float(w) ** 2, 12) for w in d["omega"]], d["proportional"]
    ([1.0, 3.0], True)
    """

def mdof_green(model: _Model, t: _Real, *, deriv: int = 0) -> np.ndarray:
    """The matrix Green's function ``G(t) = L^-1[(M s^2 + C s^alpha + K)^-1]``.

    By poles and branch cut (any damping); ``deriv=0`` as ``fracosc mdof --green``, bit for
    bit.

    Parameters
    ----------
    model : dict or str
        As for :func:`mdof_solve` (forces and initial values are not used).
    t : float or array_like
        Times ``t >= 0``, any shape.
    deriv : {0, 1, 2}
        ``G``, ``G'`` or ``G''`` (without the ``M^-1 delta(t)`` term).

    Returns
    -------
    numpy.ndarray
        float64 of shape ``t.shape + (n, n)``.

    Raises
    ------
    ValueError
        A bad model, a negative time, ``deriv`` not in 0..=2.
    ComputationError
        The zeros of ``det P`` could not be certified; ``G''(0)`` for ``1 < alpha < 2``.

    Examples
    --------
    >>> import fracosc
    >>> model = {"alpha": 0.5, "M": [[2]], "C": [[0.1]], "K": [[4]]}
    >>> fracosc.mdof_green(model, [0.0], deriv=1).tolist()   # G'(0) = M^-1
    [[[0.5]]]
    """

def mdof_frf(model: _Model, omega: _Real) -> np.ndarray:
    """The matrix receptance ``H(i omega) = (K - omega^2 M + (i omega)^alpha C)^-1``.

    Parameters
    ----------
    model : dict or str
        As for :func:`mdof_solve` (forces and initial values are not used).
    omega : float or array_like
        Frequencies ``omega >= 0``, any shape.

    Returns
    -------
    numpy.ndarray
        complex128 of shape ``omega.shape + (n, n)`` (one partial-pivoting LU per
        frequency: about ``cond * eps`` relative).

    Raises
    ------
    ValueError
        A bad model, a negative or non-finite frequency.
    ComputationError
        The matrix is singular at a frequency (an undamped resonance).

    Examples
    --------
    >>> import fracosc
    >>> complex(fracosc.mdof_frf({"alpha": 1, "M": [[1]], "C": [[0.5]], "K": [[4]]}, 2.0)[0, 0])
    -1j
    """

def mdof_covariance(model: _Model, s0: Union[float, _Real]) -> Dict[str, np.ndarray]:
    """Stationary covariances of ``y`` and ``ydot`` under white noise.

    ``Sigma_y = 2 pi int_0^inf G(t) S0 G(t)^T dt`` and the same with ``G'`` for ``ydot``,
    summed in closed form over the exponentials of the matrix Green's function (as
    ``fracosc mdof --covariance --psd white,S0``).

    Parameters
    ----------
    model : dict or str
        As for :func:`mdof_solve` (forces and initial values are not used).
    s0 : float or array_like
        Two-sided PSD of the force: a number (independent white noises of that PSD on every
        degree of freedom), a vector (the diagonal) or an ``n x n`` symmetric positive
        semidefinite matrix.

    Returns
    -------
    dict
        ``"y"``, ``"ydot"``, ``"y_error"``, ``"ydot_error"``: arrays of shape ``(n, n)``.

    Raises
    ------
    ValueError
        A bad model or PSD matrix; a singular K or an undamped mode (infinite variance).
    ComputationError
        The matrix Green's function could not be certified.

    Examples
    --------
    >>> import fracosc, math
    >>> r = fracosc.mdof_covariance({"alpha": 1, "M": [[1]], "C": [[0.4]], "K": [[2]]}, 0.5)
    >>> bool(abs(r["y"][0, 0] / (math.pi * 0.5 / (0.4 * 2)) - 1) < 1e-13)
    True
    """

def coiflet_filter(n: int, *, family: Literal["standard", "paper"] = "standard",
                   digits: Optional[int] = None) -> np.ndarray:
    """Coiflet filter ``a_k``, ``k = 0..3N-1``, ``phi(x) = sum a_k phi(2x - k)``, ``sum a_k = 2``.

    Parameters
    ----------
    n : int
        Even order N (vanishing wavelet moments); standard family N = 2..32, paper N = 2, 4, 6.
    family : {"standard", "paper"}
        Daubechies' Coiflets (PyWavelets ``coif{N/2}`` times sqrt 2) or the roots of the
        paper's Table 1, corrected.
    digits : int, optional
        ``> 15``: mpmath values (or decimal strings) with that many digits.

    Returns
    -------
    numpy.ndarray
        float64, or an object array for ``digits > 15``.

    Raises
    ------
    ValueError
        An odd or unavailable order, bad digits.

    Examples
    --------
    >>> import fracosc
    >>> bool(abs(fracosc.coiflet_filter(2).sum() - 2.0) < 1e-15)
    True
    """

def coiflet_table(n: int, level: int, *, family: Literal["standard", "paper"] = "standard",
                  integral: bool = False,
                  digits: Optional[int] = None) -> Tuple[np.ndarray, np.ndarray]:
    """``phi(x)`` (or ``int_0^x phi`` with ``integral=True``) at ``x = i / 2^level`` on the support.

    Parameters
    ----------
    n : int
        Even order N, as in :func:`coiflet_filter`.
    level : int
        Dyadic level J: step ``2^-J``.
    family : {"standard", "paper"}
    integral : bool
        Tabulate ``int_0^x phi`` instead of ``phi``.
    digits : int, optional
        ``> 15``: the table in arbitrary precision.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        ``x`` (float64) and the values (float64, or object for ``digits > 15``).

    Raises
    ------
    ValueError
        A level beyond the table limits, a bad order or family.

    Examples
    --------
    >>> import fracosc
    >>> x, phi = fracosc.coiflet_table(2, 2)
    >>> len(x) == 5 * 4 + 1
    True
    """
