//! Several degrees of freedom from Python: `M ÿ + C D^α y + K y = F(t)` read from the
//! command line's JSON model text (the Python package writes it from a dict, every float as
//! its shortest round-trip decimal string so that it is read exactly), with `{"csv": NAME}`
//! forces resolved to samples passed alongside. Responses, undamped modes, the matrix Green's
//! function and the matrix receptance (the command line's `mdof`, `mdof --modes`,
//! `mdof --green`).

use crate::arrays::{first_err, input, output};
use crate::error::{ComputationError, bad};
use fracosc::mdof::{self, MatrixGreen, MatrixKernel, MdofMethod, Model, Modes};
use fracosc::response::{Parallelism, Samples};
use num_complex::Complex64;
use numpy::{AllowTypeChange, PyArrayLikeDyn};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

/// The Python exception for an MDOF error (bad input → `ValueError`).
fn to_py(e: mdof::Error) -> PyErr {
    if e.is_bad_input() {
        PyValueError::new_err(e.to_string())
    } else {
        ComputationError::new_err(e.to_string())
    }
}

/// The model from its JSON text; `{"csv": "#i"}` forces take `samples[i]` (`(t, f)`).
fn model(json: &str, samples: Vec<(Vec<f64>, Vec<f64>)>) -> PyResult<Model> {
    let load = |name: &str| -> Result<Samples, String> {
        let i = name
            .strip_prefix('#')
            .and_then(|i| i.parse::<usize>().ok())
            .filter(|i| *i < samples.len())
            .ok_or_else(|| {
                format!(
                    "the file \"{name}\" is not read here: pass the samples as \
                     {{\"samples\": [t, f]}}"
                )
            })?;
        let (t, f) = &samples[i];
        Samples::new(t.clone(), f.clone()).map_err(|e| e.to_string())
    };
    Model::from_json(json, &load).map_err(to_py)
}

/// The responses `y`, `ẏ` (shape `(n,) + t.shape`), their error estimates and the route
/// (`"modal"` or `"matrix"`), as a dict.
#[pyfunction(name = "mdof_solve")]
#[pyo3(signature = (model_json, samples, t, *, method="auto"))]
pub fn py_mdof_solve<'py>(
    py: Python<'py>,
    model_json: &str,
    samples: Vec<(Vec<f64>, Vec<f64>)>,
    t: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
    method: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let method = match method {
        "auto" => MdofMethod::Auto,
        "modal" => MdofMethod::Modal,
        "matrix" => MdofMethod::Matrix,
        other => {
            return Err(bad(
                "method",
                format!("'{other}'"),
                "'auto', 'modal' or 'matrix'",
            ));
        }
    };
    let model = model(model_json, samples)?;
    let t = input(&t)?;
    let ts: &[f64] = &t.data;
    let r = py
        .detach(|| mdof::solve(&model, method, ts, Parallelism::Rayon))
        .map_err(to_py)?;
    let mut shape = vec![model.system().n()];
    shape.extend(&t.shape);
    let d = PyDict::new(py);
    for (name, v) in [
        ("y", r.y),
        ("ydot", r.ydot),
        ("y_error", r.y_error),
        ("ydot_error", r.ydot_error),
    ] {
        d.set_item(name, output(py, &shape, v.concat())?)?;
    }
    d.set_item("method", r.method.name())?;
    Ok(d)
}

/// The undamped modes: `omega`, `shapes` (row i: mode i + 1, `ΦᵀMΦ = I`), `modal_c`
/// (diagonal of `ΦᵀCΦ`), `proportional`, `coupling` and the zeros of each modal equation.
#[pyfunction(name = "mdof_modes")]
#[pyo3(signature = (model_json, samples))]
pub fn py_mdof_modes<'py>(
    py: Python<'py>,
    model_json: &str,
    samples: Vec<(Vec<f64>, Vec<f64>)>,
) -> PyResult<Bound<'py, PyDict>> {
    let model = model(model_json, samples)?;
    let sys = model.system();
    let (m, zeros) = py
        .detach(|| {
            let m = Modes::new(sys)?;
            let z = m.zeros(sys.alpha())?;
            Ok((m, z))
        })
        .map_err(to_py)?;
    let n = sys.n();
    let shapes: Vec<f64> = (0..n).flat_map(|i| m.shape(i)).collect();
    let d = PyDict::new(py);
    d.set_item("omega", output(py, &[n], m.omega().to_vec())?)?;
    d.set_item("shapes", output(py, &[n, n], shapes)?)?;
    d.set_item("modal_c", output(py, &[n], m.modal_c())?)?;
    d.set_item("proportional", m.proportional())?;
    d.set_item("coupling", m.coupling())?;
    let zs = zeros
        .into_iter()
        .map(|z| {
            let v: Vec<Complex64> = z.iter().map(|z| Complex64::new(z.re, z.im)).collect();
            output(py, &[v.len()], v)
        })
        .collect::<PyResult<Vec<_>>>()?;
    d.set_item("zeros", zs)?;
    Ok(d)
}

/// The matrix Green's function `G`, `G'` or `G''` (without the `M⁻¹δ` term) at every t:
/// shape `t.shape + (n, n)`; with the zeros of `det P` and their count.
#[pyfunction(name = "mdof_green")]
#[pyo3(signature = (model_json, samples, t, *, deriv=0))]
pub fn py_mdof_green<'py>(
    py: Python<'py>,
    model_json: &str,
    samples: Vec<(Vec<f64>, Vec<f64>)>,
    t: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
    deriv: i64,
) -> PyResult<Bound<'py, PyDict>> {
    let kernel = match deriv {
        0 => MatrixKernel::G,
        1 => MatrixKernel::DG,
        2 => MatrixKernel::D2G,
        _ => {
            return Err(bad(
                "deriv",
                deriv,
                "allowed values are 0 (G), 1 (G'), 2 (G'')",
            ));
        }
    };
    let model = model(model_json, samples)?;
    let sys = model.system();
    let n = sys.n();
    let t = input(&t)?;
    let ts: &[f64] = &t.data;
    let (g, zeros, count) = py
        .detach(|| {
            let g = MatrixGreen::new(sys, ts)?;
            let v = first_err(
                ts.par_iter()
                    .map(|&ti| g.eval(ti, kernel).map(|m| m.concat()))
                    .collect(),
            )?;
            Ok((v.concat(), g.zeros(), g.zero_count()))
        })
        .map_err(to_py)?;
    let mut shape = t.shape.clone();
    shape.extend([n, n]);
    let d = PyDict::new(py);
    d.set_item("g", output(py, &shape, g)?)?;
    let zeros: Vec<Complex64> = zeros.iter().map(|z| Complex64::new(z.re, z.im)).collect();
    d.set_item("zeros", output(py, &[zeros.len()], zeros)?)?;
    d.set_item("zero_count", count)?;
    Ok(d)
}

/// The matrix receptance `H(iω) = (K − ω²M + (iω)^α C)⁻¹` at every ω: complex128 of shape
/// `omega.shape + (n, n)`.
#[pyfunction(name = "mdof_frf")]
#[pyo3(signature = (model_json, samples, omega))]
pub fn py_mdof_frf<'py>(
    py: Python<'py>,
    model_json: &str,
    samples: Vec<(Vec<f64>, Vec<f64>)>,
    omega: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
) -> PyResult<Bound<'py, PyAny>> {
    let model = model(model_json, samples)?;
    let sys = model.system();
    let n = sys.n();
    let w = input(&omega)?;
    let ws: &[f64] = &w.data;
    let v = py
        .detach(|| {
            first_err(
                ws.par_iter()
                    .map(|&w| {
                        mdof::receptance(sys, w).map(|h| {
                            h.into_iter()
                                .flatten()
                                .map(|z| Complex64::new(z.re, z.im))
                                .collect::<Vec<_>>()
                        })
                    })
                    .collect(),
            )
        })
        .map_err(to_py)?;
    let mut shape = w.shape.clone();
    shape.extend([n, n]);
    output(py, &shape, v.concat())
}

/// The stationary covariances of `y` and `ẏ` under white noise of two-sided PSD matrix
/// `s0` (`n × n`, symmetric positive semidefinite): a dict of `y`, `ydot`, `y_error`,
/// `ydot_error`, each `n × n`.
#[pyfunction(name = "mdof_covariance")]
#[pyo3(signature = (model_json, samples, s0))]
pub fn py_mdof_covariance<'py>(
    py: Python<'py>,
    model_json: &str,
    samples: Vec<(Vec<f64>, Vec<f64>)>,
    s0: Vec<Vec<f64>>,
) -> PyResult<Bound<'py, PyDict>> {
    let model = model(model_json, samples)?;
    let sys = model.system();
    let c = py
        .detach(|| mdof::stationary_covariance(sys, &s0))
        .map_err(to_py)?;
    let n = sys.n();
    let d = PyDict::new(py);
    for (key, m) in [
        ("y", &c.y),
        ("ydot", &c.ydot),
        ("y_error", &c.y_error),
        ("ydot_error", &c.ydot_error),
    ] {
        d.set_item(key, output(py, &[n, n], m.concat())?)?;
    }
    Ok(d)
}
