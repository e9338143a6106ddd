//! The single-oscillator layers this crate builds on: fracosc-green's zero finder and
//! fracosc-response's solver, behind one adapter.

use crate::Error;
use num_complex::Complex64;

/// Zeros `s` (`0 < arg s < π`) of `m s² + c s^α + k`.
pub(crate) fn zeros(m: f64, c: f64, k: f64, alpha: f64) -> Result<Vec<Complex64>, Error> {
    let p = fracosc_green::Oscillator::new(m, c, k, alpha)?;
    Ok(fracosc_green::principal_zeros(&p)?)
}

/// The response solver's oscillator `m y'' + c D^α y + k y`.
pub(crate) fn oscillator(
    m: f64,
    c: f64,
    k: f64,
    alpha: f64,
) -> Result<fracosc_response::Oscillator, Error> {
    Ok(fracosc_response::Oscillator::new(m, c, k, alpha)?)
}

/// Root in `s = e^x` of an increasing-at-root `g(x)` by bisection.
pub(crate) fn bisect_log(g: impl Fn(f64) -> f64) -> f64 {
    let (mut lo, mut hi) = (-1.0f64, 1.0f64);
    while g(lo) > 0.0 && lo > -700.0 {
        lo *= 2.0;
    }
    while g(hi) < 0.0 && hi < 700.0 {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
        if hi - lo <= 1e-15 * (1.0 + hi.abs()) {
            break;
        }
    }
    (0.5 * (lo + hi)).exp()
}
