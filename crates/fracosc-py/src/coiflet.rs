//! Coiflet filters and tables of φ or ∫_0^x φ at dyadic points, as the command line's
//! `fracosc coiflet` prints them.

use crate::error::{bad, to_py};
use crate::layers::decimal;
use fracosc::coiflet::{CoifletFilter, Family, Precision, ScalingFunction, ScalingFunctionMp};
use pyo3::prelude::*;

fn filter(n: i64, family: &str, digits: Option<u32>) -> PyResult<CoifletFilter> {
    let n = u32::try_from(n)
        .ok()
        .filter(|&n| n >= 2)
        .ok_or_else(|| bad("n", n, "an even number >= 2"))?;
    let family = match family {
        "standard" => Family::Standard,
        "paper" => Family::Paper,
        other => return Err(bad("family", format!("'{other}'"), "'standard' or 'paper'")),
    };
    // computed with margin beyond the digits returned, as the command line does
    let prec =
        Precision::from_digits(digits.unwrap_or(15).max(20) + 10).map_err(|e| to_py(e.into()))?;
    CoifletFilter::new(n, family, prec).map_err(|e| to_py(e.into()))
}

/// The 3N coefficients `a_k` (Σ a_k = 2): a float64 array, or (digits > 15) decimal strings.
#[pyfunction(name = "coiflet_filter")]
#[pyo3(signature = (n, *, family="standard", digits=None))]
pub fn py_coiflet_filter<'py>(
    py: Python<'py>,
    n: i64,
    family: &str,
    digits: Option<i64>,
) -> PyResult<Bound<'py, PyAny>> {
    let digits = crate::digits(digits)?;
    let f = py.detach(|| filter(n, family, digits))?;
    match digits {
        None => {
            let v = f.coefficients_f64();
            crate::arrays::output(py, &[v.len()], v)
        }
        Some(d) => Ok(f
            .coefficient_strings(d as usize)
            .into_pyobject(py)?
            .into_any()),
    }
}

/// Table values: f64, or decimal strings (digits > 15).
type Values = Result<Vec<f64>, Vec<String>>;

/// φ (or ∫_0^x φ with `integral`) at `x = i/2^level` over the support: `(x, values)`, values
/// a float64 array or (digits > 15) decimal strings.
#[pyfunction(name = "coiflet_table")]
#[pyo3(signature = (n, level, *, family="standard", integral=false, digits=None))]
pub fn py_coiflet_table<'py>(
    py: Python<'py>,
    n: i64,
    level: i64,
    family: &str,
    integral: bool,
    digits: Option<i64>,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
    let digits = crate::digits(digits)?;
    let level = u32::try_from(level).map_err(|_| bad("level", level, "a dyadic level >= 0"))?;
    let out = py.detach(|| -> PyResult<(Vec<f64>, Values)> {
        let f = filter(n, family, digits)?;
        match digits {
            None => {
                let phi = ScalingFunction::new(&f).map_err(|e| to_py(e.into()))?;
                let tab = if integral {
                    phi.phi_integral_table(level)
                } else {
                    phi.phi_table(level)
                }
                .map_err(|e| to_py(e.into()))?;
                Ok((tab.xs(), Ok(tab.values().to_vec())))
            }
            Some(d) => {
                let phi = ScalingFunctionMp::new(&f).map_err(|e| to_py(e.into()))?;
                let tab = if integral {
                    phi.phi_integral_table(level)
                } else {
                    phi.phi_table(level)
                }
                .map_err(|e| to_py(e.into()))?;
                let v = tab.values().iter().map(|x| decimal(x, d)).collect();
                Ok((tab.xs(), Err(v)))
            }
        }
    })?;
    let (x, values) = out;
    let xa = crate::arrays::output(py, &[x.len()], x)?;
    let va = match values {
        Ok(v) => crate::arrays::output(py, &[v.len()], v)?,
        Err(s) => s.into_pyobject(py)?.into_any(),
    };
    Ok((xa, va))
}
