//! The frequency domain from Python: the receptance `H(iω)` on an array of ω, the resonance
//! of `|H|`, `|iωH|` or `|ω²H|`, and the stationary variances under white noise or a
//! Kanai–Tajimi ground motion: f64, or (`digits > 15`) verified decimal strings through the
//! crate's rug paths (the command line's `frf`, `frf --resonance` and `random` with
//! `--digits`).

use crate::arrays::{first_err, input, output};
use crate::error::{ComputationError, bad};
use fracosc::frequency::random_mp::{PsdMp, stationary_mp};
use fracosc::frequency::{self as freq, Frf, Oscillator, OscillatorMp, Psd, Response, mp};
use num_complex::Complex64;
use numpy::{AllowTypeChange, PyArrayLikeDyn};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;
use rug::Float;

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

/// Working precision of the inputs for `digits` (as the command line's flags; an f64 is
/// exact at any precision from 53 bits on).
fn bits(digits: u32) -> u32 {
    fracosc_precision::digits_to_bits(f64::from(digits), 128)
}

/// The oscillator as exact rug values (checked as the f64 one is first).
fn oscillator_mp(osc: &Oscillator, prec: u32) -> PyResult<OscillatorMp> {
    let f = |x: f64| Float::with_val(prec, x);
    OscillatorMp::new(f(osc.m()), f(osc.c()), f(osc.k()), f(osc.alpha()))
        .map_err(|e| to_py(e.into()))
}

/// `x` to `digits` significant digits (`"0"` for zero).
fn decimal(x: &Float, digits: u32) -> String {
    if x.is_zero() {
        "0".into()
    } else {
        mp::to_decimal(x, digits)
    }
}

/// `H(iω) = 1/(k − mω² + c(iω)^α)` at every ω ≥ 0: a complex128 array in ω's shape, or
/// (digits > 15) the list of (re, im) decimal strings in C order.
#[pyfunction(name = "frf")]
#[pyo3(signature = (m, c, k, alpha, omega, *, digits=None))]
#[allow(clippy::too_many_arguments)]
pub fn py_frf<'py>(
    py: Python<'py>,
    m: f64,
    c: f64,
    k: f64,
    alpha: f64,
    omega: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
    digits: Option<i64>,
) -> PyResult<Bound<'py, PyAny>> {
    let digits = crate::digits(digits)?;
    let osc = oscillator(m, c, k, alpha)?;
    let w = input(&omega)?;
    let ws: &[f64] = &w.data;
    if let Some(d) = digits {
        let prec = bits(d);
        let osc = oscillator_mp(&osc, prec)?;
        let v = py
            .detach(|| {
                first_err(
                    ws.par_iter()
                        .map(|&w| {
                            mp::receptance(&osc, &Float::with_val(prec, w), d)
                                .map(|h| (decimal(&h.re, d), decimal(&h.im, d)))
                        })
                        .collect(),
                )
            })
            .map_err(to_py)?;
        return Ok(v.into_pyobject(py)?.into_any());
    }
    let frf = Frf::new(&osc);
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
/// maximum. With digits > 15 the values are decimal strings.
#[pyfunction(name = "resonance")]
#[pyo3(signature = (m, c, k, alpha, *, response="displacement", digits=None))]
#[allow(clippy::too_many_arguments)]
pub fn py_resonance<'py>(
    py: Python<'py>,
    m: f64,
    c: f64,
    k: f64,
    alpha: f64,
    response: &str,
    digits: Option<i64>,
) -> PyResult<Option<Bound<'py, PyDict>>> {
    let digits = crate::digits(digits)?;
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
    if let Some(d) = digits {
        let osc = oscillator_mp(&osc, bits(d))?;
        let r = py
            .detach(|| freq::resonance_mp(&osc, which, d))
            .map_err(to_py)?;
        let Some(r) = r else { return Ok(None) };
        let s = |x: Option<&Float>| x.map(|x| decimal(x, d));
        let dict = PyDict::new(py);
        dict.set_item("omega_peak", decimal(&r.omega_peak, d))?;
        dict.set_item("abs_peak", decimal(&r.abs_peak, d))?;
        dict.set_item("half_power_low", s(r.half_power_low.as_ref()))?;
        dict.set_item("half_power_high", s(r.half_power_high.as_ref()))?;
        dict.set_item("zeta_eq", s(r.zeta_eq.as_ref()))?;
        return Ok(Some(dict));
    }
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
/// `psd`: `("white", S0)` or `("kanai-tajimi", S0, omega_g, zeta_g)` (the force `−m ü_g`);
/// floats, or (digits > 15, at most 200) decimal strings.
#[pyfunction(name = "random_stationary")]
#[pyo3(signature = (m, c, k, alpha, psd, *, digits=None))]
#[allow(clippy::too_many_arguments)]
pub fn py_random_stationary<'py>(
    py: Python<'py>,
    m: f64,
    c: f64,
    k: f64,
    alpha: f64,
    psd: &Bound<'py, PyAny>,
    digits: Option<i64>,
) -> PyResult<Bound<'py, PyAny>> {
    let digits = crate::digits(digits)?;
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
    if let Some(d) = digits {
        let prec = bits(d);
        let f = |x: f64| Float::with_val(prec, x);
        let spec = match kind.as_str() {
            "white" => PsdMp::White { s0: f(num(1)?) },
            _ => PsdMp::KanaiTajimi {
                s0: f(num(1)?),
                omega_g: f(num(2)?),
                zeta_g: f(num(3)?),
            },
        };
        let osc = oscillator_mp(&osc, prec)?;
        let s = py.detach(|| stationary_mp(&osc, &spec, d)).map_err(to_py)?;
        return Ok((decimal(&s.sigma2_y, d), decimal(&s.sigma2_ydot, d))
            .into_pyobject(py)?
            .into_any());
    }
    let s = py.detach(|| freq::stationary(&osc, &spec)).map_err(to_py)?;
    Ok((s.sigma2_y, s.sigma2_ydot).into_pyobject(py)?.into_any())
}

/// The variances from rest under white noise of two-sided PSD `s0` switched on at `t = 0`:
/// `(σ_y²(t), σ_ẏ²(t))` as two arrays of t's shape.
#[pyfunction(name = "random_from_rest")]
#[pyo3(signature = (m, c, k, alpha, s0, t))]
#[allow(clippy::too_many_arguments)]
pub fn py_random_from_rest<'py>(
    py: Python<'py>,
    m: f64,
    c: f64,
    k: f64,
    alpha: f64,
    s0: f64,
    t: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
    let osc = oscillator(m, c, k, alpha)?;
    let t = input(&t)?;
    let ts: &[f64] = &t.data;
    let r = py.detach(|| freq::from_rest(&osc, s0, ts)).map_err(to_py)?;
    let y = r.iter().map(|p| p.sigma2_y).collect();
    let yd = r.iter().map(|p| p.sigma2_ydot).collect();
    Ok((output(py, &t.shape, y)?, output(py, &t.shape, yd)?))
}
