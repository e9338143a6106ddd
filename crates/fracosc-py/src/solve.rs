//! `Oscillator`, `Force`, `solve` and `sweep`: the response y, ẏ with error estimates for one
//! oscillator, or for arrays of parameter sets in parallel.

use crate::arrays::{first_err, input, output};
use crate::error::{ComputationError, bad, is_bad_input, to_py};
use fracosc::{
    Accuracy, CoifletFamily, ConvolutionOptions, Derivative, ForceKind, Forcing, HarmonicKind,
    InitialConditions, Method, Oscillator, Parallelism, QuadratureOptions, Samples, WaveletOptions,
};
use numpy::{AllowTypeChange, PyArrayLikeDyn};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use rayon::prelude::*;

/// `m y'' + c D^α y + k y`: validated parameters.
#[pyclass(frozen, name = "Oscillator", module = "fracosc")]
pub struct PyOscillator {
    inner: Oscillator,
}

#[pymethods]
impl PyOscillator {
    #[new]
    fn new(m: f64, c: f64, k: f64, alpha: f64) -> PyResult<Self> {
        Ok(PyOscillator {
            inner: Oscillator::new(m, c, k, alpha).map_err(|e| to_py(e.into()))?,
        })
    }
    #[getter]
    fn m(&self) -> f64 {
        self.inner.m()
    }
    #[getter]
    fn c(&self) -> f64 {
        self.inner.c()
    }
    #[getter]
    fn k(&self) -> f64 {
        self.inner.k()
    }
    #[getter]
    fn alpha(&self) -> f64 {
        self.inner.alpha()
    }
    fn __repr__(&self) -> String {
        let o = &self.inner;
        format!(
            "Oscillator(m={:?}, c={:?}, k={:?}, alpha={:?})",
            o.m(),
            o.c(),
            o.k(),
            o.alpha()
        )
    }
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let o = slf.get().inner;
        let args = (o.m(), o.c(), o.k(), o.alpha());
        (slf.get_type(), args).into_pyobject(slf.py())
    }
}

/// A force f(t): none, exponential, harmonic, a formula or samples.
#[pyclass(frozen, name = "Force", module = "fracosc")]
pub struct PyForce {
    inner: Forcing,
}

#[pymethods]
impl PyForce {
    /// No force.
    #[staticmethod]
    fn none() -> Self {
        PyForce {
            inner: Forcing::none(),
        }
    }
    /// `f = h^(v t + theta)`.
    #[staticmethod]
    fn exp(h: f64, v: f64, theta: f64) -> PyResult<Self> {
        Ok(PyForce {
            inner: Forcing::exp(h, v, theta).map_err(|e| to_py(e.into()))?,
        })
    }
    /// `f = amplitude · sin(omega t)` or `cos`.
    #[staticmethod]
    #[pyo3(signature = (kind, omega, amplitude=1.0))]
    fn harmonic(kind: &str, omega: f64, amplitude: f64) -> PyResult<Self> {
        let k = match kind {
            "sin" => HarmonicKind::Sin,
            "cos" => HarmonicKind::Cos,
            other => return Err(bad("kind", format!("'{other}'"), "'sin' or 'cos'")),
        };
        Ok(PyForce {
            inner: Forcing::harmonic(k, omega, amplitude).map_err(|e| to_py(e.into()))?,
        })
    }
    /// A formula in t (the one number grammar of fracosc).
    #[staticmethod]
    fn formula(text: &str) -> PyResult<Self> {
        Ok(PyForce {
            inner: Forcing::formula(text).map_err(|e| to_py(e.into()))?,
        })
    }
    /// Sampled values at `t0 + i·dt`, or at the times `t`.
    #[staticmethod]
    #[pyo3(signature = (values, dt=None, t=None, t0=0.0))]
    fn samples(
        values: PyArrayLikeDyn<'_, f64, AllowTypeChange>,
        dt: Option<f64>,
        t: Option<PyArrayLikeDyn<'_, f64, AllowTypeChange>>,
        t0: f64,
    ) -> PyResult<Self> {
        let v = input(&values)?;
        if v.shape.len() != 1 {
            return Err(bad(
                "values",
                format!("an array of shape {:?}", v.shape),
                "a 1-D array",
            ));
        }
        let f = v.data.into_owned();
        let times: Vec<f64> = match (dt, t) {
            (Some(dt), None) => {
                if !(dt.is_finite() && dt > 0.0) {
                    return Err(bad("dt", dt, "a finite step dt > 0"));
                }
                if !(t0.is_finite() && t0 >= 0.0) {
                    return Err(bad("t0", t0, "a finite start time t0 >= 0"));
                }
                (0..f.len()).map(|i| t0 + dt * i as f64).collect()
            }
            (None, Some(t)) => {
                let t = input(&t)?;
                if t.shape.len() != 1 {
                    return Err(bad(
                        "t",
                        format!("an array of shape {:?}", t.shape),
                        "a 1-D array of times",
                    ));
                }
                t.data.into_owned()
            }
            _ => {
                return Err(PyValueError::new_err(
                    "give exactly one of dt (uniform times t0 + i dt) and t (the sample times)",
                ));
            }
        };
        let s = Samples::new(times, f).map_err(|e| to_py(e.into()))?;
        Ok(PyForce {
            inner: Forcing::sampled(s),
        })
    }
    /// The kind: `none`, `exp`, `harmonic`, `formula` or `samples`.
    #[getter]
    fn kind(&self) -> &'static str {
        match self.inner.kind() {
            ForceKind::None => "none",
            ForceKind::Exp { .. } => "exp",
            ForceKind::Harmonic { .. } => "harmonic",
            ForceKind::Formula(_) => "formula",
            _ => "samples",
        }
    }
    fn __repr__(&self) -> String {
        format!("Force({})", self.inner.describe())
    }
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let ty = slf.get_type();
        match slf.get().inner.kind() {
            ForceKind::None => (ty.getattr("none")?, ()).into_pyobject(py),
            ForceKind::Exp { h, v, theta } => (ty.getattr("exp")?, (h, v, theta)).into_pyobject(py),
            ForceKind::Harmonic {
                kind,
                omega,
                amplitude,
            } => {
                let k = if matches!(kind, HarmonicKind::Sin) {
                    "sin"
                } else {
                    "cos"
                };
                (ty.getattr("harmonic")?, (k, omega, amplitude)).into_pyobject(py)
            }
            ForceKind::Formula(f) => {
                (ty.getattr("formula")?, (f.text().to_string(),)).into_pyobject(py)
            }
            ForceKind::Sampled(s) => {
                let none: Option<f64> = None;
                (
                    ty.getattr("samples")?,
                    (s.values().to_vec(), none, s.times().to_vec()),
                )
                    .into_pyobject(py)
            }
            _ => Err(PyTypeError::new_err("this force cannot be pickled")),
        }
    }
}

/// What `solve` and `sweep` need besides the oscillator and the times.
pub struct Setup {
    ic: InitialConditions,
    force: Forcing,
    method: Method,
}

/// The solver settings shared by `solve` and `sweep`.
#[allow(clippy::too_many_arguments)]
fn setup(
    force: Option<&Bound<'_, PyAny>>,
    y0: f64,
    y1: f64,
    derivative: &str,
    method: &str,
    rtol: f64,
    steps: i64,
    coiflet_n: i64,
    coiflet_family: &str,
    scale: i64,
) -> PyResult<Setup> {
    let force = match force {
        None => Forcing::none(),
        Some(f) => {
            if let Ok(f) = f.cast::<PyForce>() {
                f.get().inner.clone()
            } else if let Ok(text) = f.extract::<String>() {
                Forcing::formula(&text).map_err(|e| to_py(e.into()))?
            } else {
                return Err(PyTypeError::new_err(
                    "force must be a fracosc.Force, a formula string or None",
                ));
            }
        }
    };
    let derivative = match derivative {
        "rl" => Derivative::RiemannLiouville,
        "caputo" => Derivative::Caputo,
        other => return Err(bad("derivative", format!("'{other}'"), "'rl' or 'caputo'")),
    };
    let ic = InitialConditions::new(y0, y1, derivative).map_err(|e| to_py(e.into()))?;
    let method = match method {
        "auto" => Method::Auto,
        "closed-form" => Method::ClosedForm,
        "quadrature" => {
            Method::Quadrature(QuadratureOptions::new(rtol).map_err(|e| to_py(e.into()))?)
        }
        "convolution" => {
            let n = usize::try_from(steps)
                .map_err(|_| bad("steps", steps, "a number of steps >= 1"))?;
            Method::Convolution(ConvolutionOptions::new(n).map_err(|e| to_py(e.into()))?)
        }
        "wavelet" => {
            let n = usize::try_from(coiflet_n)
                .map_err(|_| bad("coiflet_n", coiflet_n, "an even order >= 2"))?;
            let j = u32::try_from(scale)
                .map_err(|_| bad("scale", scale, "a scale j >= 0 (step 2^-j)"))?;
            let family = match coiflet_family {
                "paper" => CoifletFamily::Paper,
                "standard" => CoifletFamily::Standard,
                other => {
                    return Err(bad(
                        "coiflet_family",
                        format!("'{other}'"),
                        "'paper' or 'standard'",
                    ));
                }
            };
            Method::Wavelet(WaveletOptions::new(n, family, j).map_err(|e| to_py(e.into()))?)
        }
        other => {
            return Err(bad(
                "method",
                format!("'{other}'"),
                "'auto', 'closed-form', 'quadrature', 'convolution' or 'wavelet'",
            ));
        }
    };
    Ok(Setup { ic, force, method })
}

/// The oscillator argument: an `Oscillator` or a tuple `(m, c, k, alpha)`.
fn oscillator(o: &Bound<'_, PyAny>) -> PyResult<Oscillator> {
    if let Ok(o) = o.cast::<PyOscillator>() {
        return Ok(o.get().inner);
    }
    match o.extract::<(f64, f64, f64, f64)>() {
        Ok((m, c, k, a)) => Oscillator::new(m, c, k, a).map_err(|e| to_py(e.into())),
        Err(_) => Err(PyTypeError::new_err(
            "oscillator must be a fracosc.Oscillator or a tuple (m, c, k, alpha) of numbers",
        )),
    }
}

/// The response at the times t (any shape): a dict of arrays in t's shape, the method used,
/// the work done, and (digits > 15) the decimal strings of y and ẏ in C order.
#[pyfunction(name = "solve")]
#[pyo3(signature = (oscillator, t, *, force=None, y0=0.0, y1=0.0, derivative="rl",
    method="auto", digits=None, rtol=1e-15, steps=100_000, coiflet_n=6,
    coiflet_family="paper", scale=8))]
#[allow(clippy::too_many_arguments)]
pub fn py_solve<'py>(
    py: Python<'py>,
    oscillator: &Bound<'py, PyAny>,
    t: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
    force: Option<&Bound<'py, PyAny>>,
    y0: f64,
    y1: f64,
    derivative: &str,
    method: &str,
    digits: Option<i64>,
    rtol: f64,
    steps: i64,
    coiflet_n: i64,
    coiflet_family: &str,
    scale: i64,
) -> PyResult<Bound<'py, PyDict>> {
    let digits = crate::digits(digits)?;
    let osc = self::oscillator(oscillator)?;
    let s = setup(
        force,
        y0,
        y1,
        derivative,
        method,
        rtol,
        steps,
        coiflet_n,
        coiflet_family,
        scale,
    )?;
    let t = input(&t)?;
    let ts: &[f64] = &t.data;
    let acc = digits.map_or(Accuracy::F64, Accuracy::Digits);
    let sol = py
        .detach(|| {
            fracosc::solve_to(
                &osc,
                &s.ic,
                &s.force,
                &s.method,
                acc,
                ts,
                Parallelism::Rayon,
            )
        })
        .map_err(to_py)?;
    let r = sol.response;
    let d = PyDict::new(py);
    d.set_item("t", output(py, &t.shape, r.t)?)?;
    d.set_item("y", output(py, &t.shape, r.y)?)?;
    d.set_item("ydot", output(py, &t.shape, r.ydot)?)?;
    d.set_item("y_error", output(py, &t.shape, r.y_error)?)?;
    d.set_item("ydot_error", output(py, &t.shape, r.ydot_error)?)?;
    d.set_item("method", r.method.name())?;
    d.set_item("work", r.work)?;
    d.set_item("digits", sol.digits)?;
    if digits.is_some() {
        d.set_item("y_decimal", sol.y_decimal)?;
        d.set_item("ydot_decimal", sol.ydot_decimal)?;
    }
    Ok(d)
}

/// The response of every parameter set (1-D arrays m, c, k, alpha of one length P) at the
/// times t (1-D, N points): a dict of (P, N) arrays and the list of methods used. Parameter
/// sets run in parallel, each sequentially, so a chunk of sets gives the same bits alone.
#[pyfunction(name = "sweep")]
#[pyo3(signature = (m, c, k, alpha, t, *, force=None, y0=0.0, y1=0.0, derivative="rl",
    method="auto", rtol=1e-15, steps=100_000, coiflet_n=6, coiflet_family="paper", scale=8))]
#[allow(clippy::too_many_arguments)]
pub fn py_sweep<'py>(
    py: Python<'py>,
    m: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
    c: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
    k: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
    alpha: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
    t: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
    force: Option<&Bound<'py, PyAny>>,
    y0: f64,
    y1: f64,
    derivative: &str,
    method: &str,
    rtol: f64,
    steps: i64,
    coiflet_n: i64,
    coiflet_family: &str,
    scale: i64,
) -> PyResult<Bound<'py, PyDict>> {
    let s = setup(
        force,
        y0,
        y1,
        derivative,
        method,
        rtol,
        steps,
        coiflet_n,
        coiflet_family,
        scale,
    )?;
    let (m, c, k, a, t) = (
        input(&m)?,
        input(&c)?,
        input(&k)?,
        input(&alpha)?,
        input(&t)?,
    );
    let p = m.data.len();
    if [&c, &k, &a].iter().any(|x| x.data.len() != p) {
        return Err(PyValueError::new_err(format!(
            "m, c, k and alpha must have one length, got {}, {}, {} and {}",
            p,
            c.data.len(),
            k.data.len(),
            a.data.len()
        )));
    }
    let (ms, cs, ks, als): (&[f64], &[f64], &[f64], &[f64]) = (&m.data, &c.data, &k.data, &a.data);
    let ts: &[f64] = &t.data;
    let n = ts.len();
    let rows = py.detach(|| {
        first_err(
            (0..p)
                .into_par_iter()
                .map(|i| {
                    let set = |e: fracosc::Error| (i, e);
                    let osc =
                        Oscillator::new(ms[i], cs[i], ks[i], als[i]).map_err(|e| set(e.into()))?;
                    fracosc::solve(
                        &osc,
                        &s.ic,
                        &s.force,
                        &s.method,
                        ts,
                        Parallelism::Sequential,
                    )
                    .map_err(set)
                })
                .collect(),
        )
    });
    let rows = rows.map_err(|(i, e)| {
        let msg = format!(
            "parameter set {i} (m = {}, c = {}, k = {}, alpha = {}): {e}",
            ms[i], cs[i], ks[i], als[i]
        );
        if is_bad_input(&e) {
            PyValueError::new_err(msg)
        } else {
            ComputationError::new_err(msg)
        }
    })?;
    let shape = [p, n];
    let gather = |f: &dyn Fn(&fracosc::Response) -> &Vec<f64>| -> Vec<f64> {
        let mut v = Vec::with_capacity(p * n);
        for r in &rows {
            v.extend_from_slice(f(r));
        }
        v
    };
    let d = PyDict::new(py);
    d.set_item("y", output(py, &shape, gather(&|r| &r.y))?)?;
    d.set_item("ydot", output(py, &shape, gather(&|r| &r.ydot))?)?;
    d.set_item("y_error", output(py, &shape, gather(&|r| &r.y_error))?)?;
    d.set_item(
        "ydot_error",
        output(py, &shape, gather(&|r| &r.ydot_error))?,
    )?;
    let methods: Vec<&str> = rows.iter().map(|r| r.method.name()).collect();
    d.set_item("method", methods)?;
    Ok(d)
}
