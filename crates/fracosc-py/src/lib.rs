//! fracosc for Python: the native module `fracosc._fracosc`, wrapped by the Python package
//! `fracosc` (`python/src/fracosc/`).
//!
//! Every function takes numpy arrays (any shape, any dtype numpy can cast) and returns arrays
//! of the same shape, computed by the facade crate [`fracosc`] with the interpreter lock
//! released and rayon threads inside. Values are the Rust values bit for bit (the same code
//! path as the `fracosc` command). Bad input raises `ValueError` with the Rust error's
//! message; a valid request that cannot reach its target raises `fracosc.ComputationError`
//! (a `RuntimeError`).
//!
//! | Python | Rust |
//! |---|---|
//! | `ml(alpha, beta, z, gamma=, deriv=, digits=)` | [`fracosc::special::ml_deriv`], `prabhakar_deriv`, `special::mp::ml` |
//! | `green(m, c, k, alpha, t, deriv=, digits=)` | [`fracosc::green()`](fracosc::green()), `green::mp::eval_batch` |
//! | `solve(osc, t, force=, ...)` | [`fracosc::solve`], [`fracosc::solve_to`] |
//! | `sweep(m, c, k, alpha, t, ...)` | [`fracosc::solve`] per parameter set, in parallel |
//! | `frf`, `resonance`, `random_stationary` (`digits=`) | [`fracosc::frequency`], `frequency::mp`, `resonance_mp`, `random_mp::stationary_mp` |
//! | `mdof_solve(model, t, method=)` | [`fracosc::mdof::solve`] |
//! | `mdof_modes(model)` | [`fracosc::mdof::Modes`] |
//! | `mdof_green(model, t, deriv=)` | [`fracosc::mdof::MatrixGreen`] |
//! | `mdof_frf(model, omega)` | [`fracosc::mdof::receptance`] |
//! | `random_from_rest(m, c, k, alpha, s0, t)` | [`fracosc::frequency::from_rest`] |
//! | `mdof_covariance(model, s0)` | [`fracosc::mdof::stationary_covariance`] |
//! | `coiflet_filter`, `coiflet_table` | [`fracosc::coiflet`] |
//!
//! The module is built with maturin from `python/pyproject.toml`, which turns on the
//! `extension-module` feature; without it the crate still compiles for
//! `cargo clippy/doc --workspace`, and it has no Rust test targets (its tests are
//! `python/tests`, run by `python/ci.sh`).
//!
//! # Examples
//! ```python
//! import numpy as np, fracosc
//! osc = fracosc.Oscillator(1.0, 20.0, 400.0, np.pi / 4)
//! r = fracosc.solve(osc, np.linspace(0, 2, 201), force=fracosc.Force.exp(np.e, -6.0, 0.0))
//! r.y.max()        # the paper's Fig. 2
//! ```

mod arrays;
mod coiflet;
mod error;
mod frequency;
mod layers;
mod mdof;
mod solve;

use arrays::{first_err, input, output};
use error::{ComputationError, bad, to_py};
use fracosc::{Kernel, Oscillator};
use layers::{MAX_DERIV, MAX_DIGITS, Ml};
use num_complex::Complex64;
use numpy::{AllowTypeChange, PyArrayLikeDyn};
use pyo3::prelude::*;
use rayon::prelude::*;

/// The digits asked for: `None` for the f64 path (`digits` absent or ≤ 15).
pub(crate) fn digits(d: Option<i64>) -> PyResult<Option<u32>> {
    match d {
        None => Ok(None),
        Some(d) => match u32::try_from(d) {
            Ok(v) if (1..=MAX_DIGITS).contains(&v) => Ok((v > 15).then_some(v)),
            _ => Err(bad(
                "digits",
                d,
                &format!("digits must lie in 1..={MAX_DIGITS}"),
            )),
        },
    }
}

/// `E^γ_{α,β}` or its derivatives at every z: a complex128 array in z's shape, or (digits >
/// 15) the list of (re, im) decimal strings in C order.
#[pyfunction(name = "ml")]
#[pyo3(signature = (alpha, beta, z, *, gamma=None, deriv=0, digits=None))]
fn py_ml<'py>(
    py: Python<'py>,
    alpha: f64,
    beta: f64,
    z: PyArrayLikeDyn<'py, Complex64, AllowTypeChange>,
    gamma: Option<f64>,
    deriv: i64,
    digits: Option<i64>,
) -> PyResult<Bound<'py, PyAny>> {
    let digits = self::digits(digits)?;
    let deriv = u32::try_from(deriv)
        .ok()
        .filter(|d| *d <= MAX_DERIV)
        .ok_or_else(|| {
            bad(
                "deriv",
                deriv,
                &format!("the derivative order must lie in 0..={MAX_DERIV}"),
            )
        })?;
    let ml = Ml {
        alpha,
        beta,
        gamma,
        deriv,
    };
    let z = input(&z)?;
    let zs: &[Complex64] = &z.data;
    match digits {
        None => {
            let v = py
                .detach(|| first_err(zs.par_iter().map(|&z| ml.f64(z)).collect()))
                .map_err(to_py)?;
            output(py, &z.shape, v)
        }
        Some(d) => {
            let v = py
                .detach(|| {
                    first_err(
                        zs.par_iter()
                            .map(|&z| {
                                ml.mp(z, d).map(|v| {
                                    (layers::decimal(v.real(), d), layers::decimal(v.imag(), d))
                                })
                            })
                            .collect(),
                    )
                })
                .map_err(to_py)?;
            Ok(v.into_pyobject(py)?.into_any())
        }
    }
}

/// G, G' or G'' at every t: a float64 array in t's shape, or (digits > 15) the list of
/// decimal strings in C order.
#[pyfunction(name = "green")]
#[pyo3(signature = (m, c, k, alpha, t, *, deriv=0, digits=None))]
#[allow(clippy::too_many_arguments)]
fn py_green<'py>(
    py: Python<'py>,
    m: f64,
    c: f64,
    k: f64,
    alpha: f64,
    t: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
    deriv: i64,
    digits: Option<i64>,
) -> PyResult<Bound<'py, PyAny>> {
    let digits = self::digits(digits)?;
    let kernel = u32::try_from(deriv)
        .ok()
        .and_then(Kernel::from_deriv)
        .ok_or_else(|| bad("deriv", deriv, "allowed values are 0 (G), 1 (G'), 2 (G'')"))?;
    let osc = Oscillator::new(m, c, k, alpha).map_err(|e| to_py(e.into()))?;
    let t = input(&t)?;
    let ts: &[f64] = &t.data;
    match digits {
        None => {
            let v = py
                .detach(|| layers::green_f64(&osc, kernel, ts))
                .map_err(to_py)?;
            output(py, &t.shape, v)
        }
        Some(d) => {
            let v = py
                .detach(|| {
                    layers::green_mp(&osc, kernel, ts, d)
                        .map(|v| v.iter().map(|x| layers::decimal(x, d)).collect::<Vec<_>>())
                })
                .map_err(to_py)?;
            Ok(v.into_pyobject(py)?.into_any())
        }
    }
}

/// Seconds of one facade batch call `fracosc::green` on the times `t` (copied to a Rust
/// vector before the clock starts): the baseline of `python/bench.py`, measured in the same
/// process as the Python call it is compared with.
#[pyfunction(name = "_rust_green_seconds")]
#[pyo3(signature = (m, c, k, alpha, t, *, deriv=0))]
#[allow(clippy::too_many_arguments)]
fn rust_green_seconds(
    py: Python<'_>,
    m: f64,
    c: f64,
    k: f64,
    alpha: f64,
    t: PyArrayLikeDyn<'_, f64, AllowTypeChange>,
    deriv: i64,
) -> PyResult<f64> {
    let kernel = u32::try_from(deriv)
        .ok()
        .and_then(Kernel::from_deriv)
        .ok_or_else(|| bad("deriv", deriv, "allowed values are 0 (G), 1 (G'), 2 (G'')"))?;
    let osc = Oscillator::new(m, c, k, alpha).map_err(|e| to_py(e.into()))?;
    let ts: Vec<f64> = input(&t)?.data.into_owned();
    py.detach(|| {
        let start = std::time::Instant::now();
        let v = fracosc::green(&osc, kernel, &ts, fracosc::Parallelism::Rayon);
        let s = start.elapsed().as_secs_f64();
        v.map(|v| {
            std::hint::black_box(v);
            s
        })
    })
    .map_err(to_py)
}

/// The native module.
#[pymodule]
fn _fracosc(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(py_ml, m)?)?;
    m.add_function(wrap_pyfunction!(py_green, m)?)?;
    m.add_function(wrap_pyfunction!(rust_green_seconds, m)?)?;
    m.add_function(wrap_pyfunction!(solve::py_solve, m)?)?;
    m.add_function(wrap_pyfunction!(solve::py_sweep, m)?)?;
    m.add_function(wrap_pyfunction!(frequency::py_frf, m)?)?;
    m.add_function(wrap_pyfunction!(frequency::py_resonance, m)?)?;
    m.add_function(wrap_pyfunction!(frequency::py_random_stationary, m)?)?;
    m.add_function(wrap_pyfunction!(frequency::py_random_from_rest, m)?)?;
    m.add_function(wrap_pyfunction!(mdof::py_mdof_solve, m)?)?;
    m.add_function(wrap_pyfunction!(mdof::py_mdof_modes, m)?)?;
    m.add_function(wrap_pyfunction!(mdof::py_mdof_green, m)?)?;
    m.add_function(wrap_pyfunction!(mdof::py_mdof_frf, m)?)?;
    m.add_function(wrap_pyfunction!(mdof::py_mdof_covariance, m)?)?;
    m.add_function(wrap_pyfunction!(coiflet::py_coiflet_filter, m)?)?;
    m.add_function(wrap_pyfunction!(coiflet::py_coiflet_table, m)?)?;
    m.add_class::<solve::PyOscillator>()?;
    m.add_class::<solve::PyForce>()?;
    m.add("ComputationError", m.py().get_type::<ComputationError>())?;
    m.add("MAX_DIGITS", MAX_DIGITS)?;
    m.add("MAX_DERIV", MAX_DERIV)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
