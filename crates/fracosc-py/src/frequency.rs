//! The frequency domain from Python: the receptance `H(iω)` on an array of ω, the resonance
//! of `|H|`, `|iωH|` or `|ω²H|`, and the stationary variances under white noise or a
//! Kanai–Tajimi ground motion (f64; the command line's `frf` and `random`).

use crate::arrays::{first_err, input, output};
use crate::error::{ComputationError, bad};
use fracosc::frequency::{self as freq, Frf, Oscillator, Psd, Response};
use num_complex::Complex64;
use numpy::{AllowTypeChange, PyArrayLikeDyn};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

/// The Python exception for a frequency-domain error (bad input → `ValueError`).
fn to_py(e: freq::Error) -> PyErr {
    if e.is_bad_input() {
        PyValueError::new_err(e.to_string())
    } else {
        ComputationError::new_err(e.to_string())
    }
}

fn oscillator(m: f64, c: f64, k: f64, alpha: f64) -> PyResult<Oscillator> {
    Oscillator::new(m, c, k, alpha).map_err(|e| to_py(e.into()))
}

/// `H(iω) = 1/(k − mω² + c(iω)^α)` at every ω ≥ 0: a complex128 array in ω's shape.
#[pyfunction(name = "frf")]
#[pyo3(signature = (m, c, k, alpha, omega))]
pub fn py_frf<'py>(
    py: Python<'py>,
    m: f64,
    c: f64,
    k: f64,
    alpha: f64,
    omega: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
) -> PyResult<Bound<'py, PyAny>> {
    let frf = Frf::new(&oscillator(m, c, k, alpha)?);
    let w = input(&omega)?;
    let ws: &[f64] = &w.data;
    let v = py
        .detach(|| {
            first_err(
                ws.par_iter()
                    .map(|&w| frf.eval(w).map(|h| Complex64::new(h.re, h.im)))
                    .collect(),
            )
        })
        .map_err(to_py)?;
    output(py, &w.shape, v)
}

/// The interior maximum of `|H|` (`response="displacement"`), `|iωH|` ("velocity") or
/// `|ω²H|` ("acceleration"): a dict with `omega_peak`, `abs_peak`, `half_power_low`,
/// `half_power_high`, `zeta_eq` (None where undefined), or None when there is no interior
/// maximum.
#[pyfunction(name = "resonance")]
#[pyo3(signature = (m, c, k, alpha, *, response="displacement"))]
pub fn py_resonance<'py>(
    py: Python<'py>,
    m: f64,
    c: f64,
    k: f64,
    alpha: f64,
    response: &str,
) -> PyResult<Option<Bound<'py, PyDict>>> {
    let which = match response {
        "displacement" => Response::Displacement,
        "velocity" => Response::Velocity,
        "acceleration" => Response::Acceleration,
        other => {
            return Err(bad(
                "response",
                format!("'{other}'"),
                "'displacement', 'velocity' or 'acceleration'",
            ));
        }
    };
    let osc = oscillator(m, c, k, alpha)?;
    let r = py.detach(|| freq::resonance(&osc, which)).map_err(to_py)?;
    let Some(r) = r else { return Ok(None) };
    let d = PyDict::new(py);
    d.set_item("omega_peak", r.omega_peak)?;
    d.set_item("abs_peak", r.abs_peak)?;
    d.set_item("half_power_low", r.half_power_low)?;
    d.set_item("half_power_high", r.half_power_high)?;
    d.set_item("zeta_eq", r.zeta_eq)?;
    Ok(Some(d))
}

/// The stationary variances `(sigma2_y, sigma2_ydot)` under a force of two-sided PSD
/// `psd`: `("white", S0)` or `("kanai-tajimi", S0, omega_g, zeta_g)` (the force `−m ü_g`).
#[pyfunction(name = "random_stationary")]
#[pyo3(signature = (m, c, k, alpha, psd))]
pub fn py_random_stationary(
    py: Python<'_>,
    m: f64,
    c: f64,
    k: f64,
    alpha: f64,
    psd: &Bound<'_, PyAny>,
) -> PyResult<(f64, f64)> {
    let allowed = "('white', S0) or ('kanai-tajimi', S0, omega_g, zeta_g)";
    let kind: String = psd
        .get_item(0)
        .and_then(|v| v.extract())
        .map_err(|_| bad("psd", psd, allowed))?;
    let num = |i: usize| -> PyResult<f64> {
        psd.get_item(i)
            .and_then(|v| v.extract())
            .map_err(|_| bad("psd", psd, allowed))
    };
    let n = psd.len().map_err(|_| bad("psd", psd, allowed))?;
    let spec = match (kind.as_str(), n) {
        ("white", 2) => Psd::white(num(1)?),
        ("kanai-tajimi", 4) => Psd::kanai_tajimi(num(1)?, num(2)?, num(3)?),
        _ => return Err(bad("psd", psd, allowed)),
    }
    .map_err(to_py)?;
    let osc = oscillator(m, c, k, alpha)?;
    let s = py.detach(|| freq::stationary(&osc, &spec)).map_err(to_py)?;
    Ok((s.sigma2_y, s.sigma2_ydot))
}
