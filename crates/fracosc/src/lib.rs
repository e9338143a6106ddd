//! fracosc: motion of the fractional oscillator
//!
//! ```text
//! m y'' + c D^α y + k y = f(t),   y(0) = y0,  y'(0) = y1,   m > 0, c ≥ 0, k ≥ 0, 0 < α < 1,
//! ```
//!
//! after Hong, Kim & Wang (2006), with the paper's errata corrected, correct at every t.
//!
//! The response is `y = m y0 G' + m y1 G + ∫_0^t G(t−τ) f(τ) dτ` (Riemann–Liouville initial
//! conditions, the paper's Eq. 21; Caputo on request), with `G = L⁻¹[1/(m s² + c s^α + k)]`.
//! [`solve`] picks the most accurate method that applies to the force: closed forms for
//! exponential and harmonic forces, graded Gauss quadrature of the Duhamel integral for
//! formulas, product integration (exact per exponential mode) for sampled forces; the paper's Coiflet quadrature is
//! available as [`Method::Wavelet`]. Every point carries an error estimate.
//!
//! # Accuracy
//! Against values computed outside this project (mpmath, `tests/reference/`): G to ~1e-16
//! of max|G| for t ≤ 50 in f64 and to the digits asked for in arbitrary precision; responses
//! of the paper's cases to ≤ 1e-14 of max|y| (see `docs/accuracy.md`).
//!
//! # Examples
//! ```
//! use fracosc::{Forcing, InitialConditions, Method, Oscillator, Parallelism, MethodUsed};
//! // The paper's Fig. 2 case: y'' + 20 D^{π/4} y + 400 y = e^{−6t}.
//! let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?;
//! let f = Forcing::exp(std::f64::consts::E, -6.0, 0.0)?;
//! let r = fracosc::solve(&osc, &InitialConditions::rest(), &f, &Method::Auto, &[0.5, 1.0], Parallelism::Sequential)?;
//! assert_eq!(r.method, MethodUsed::ClosedForm);
//! assert!((r.y[0] - 2.0439443087960968e-4).abs() < 1e-17);   // reference: mpmath, 40 digits
//! assert!(r.y_error[0] < 1e-16);
//! # Ok::<(), fracosc::Error>(())
//! ```
//!
//! # Crates
//! The layers are re-exported for those who want them: [`special`] (Mittag-Leffler family),
//! [`coiflet`] (Coiflet filters and tables), [`mod@green`] (Green's function), [`response`]
//! (solvers).
//!
//! # References
//! D.-P. Hong, Y.-M. Kim, J.-Z. Wang, "A New Approach for the Analysis Solution of Dynamic
//! Systems Containing Fractional Derivative", KSME Int. J. 20 (2006).

pub mod errata;
mod error;
pub mod paper;

pub use error::Error;
pub use fracosc_coiflet as coiflet;
pub use fracosc_green as green;
pub use fracosc_response as response;
pub use fracosc_special as special;

pub use fracosc_green::Kernel;
pub use fracosc_response::{
    CoifletFamily, ConvolutionOptions, Derivative, Force as Forcing, Formula, HarmonicKind,
    InitialConditions, Method, MethodUsed, Oscillator, Parallelism, QuadratureOptions, Response,
    Samples, WaveletOptions,
};

/// The response `y(t)`, `ẏ(t)` at the times `t`, with per-point error estimates.
///
/// `y = m y0 G' + m y1 G + G∗f` (Riemann–Liouville, the paper's Eq. 21–22) or, for
/// [`Derivative::Caputo`], `y = y0 (1 − k ∫_0^t G) + m y1 G + G∗f`.
///
/// # Errors
/// [`Error::Response`] for a negative or non-finite time, a method that does not apply to the
/// force (e.g. a closed form for a formula force), or a quadrature that cannot meet its
/// tolerance.
///
/// # Accuracy
/// See [`response::solve`]; measured against `tests/reference/response.json` in
/// `docs/accuracy.md`.
///
/// # Examples
/// ```
/// use fracosc::{Derivative, Forcing, InitialConditions, Method, Oscillator, Parallelism};
/// let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?;
/// // Free vibration from y0 = 1 under both conventions.
/// let rl = InitialConditions::new(1.0, 0.0, Derivative::RiemannLiouville)?;
/// let cap = InitialConditions::new(1.0, 0.0, Derivative::Caputo)?;
/// let a = fracosc::solve(&osc, &rl, &Forcing::None, &Method::Auto, &[0.1], Parallelism::Sequential)?;
/// let b = fracosc::solve(&osc, &cap, &Forcing::None, &Method::Auto, &[0.1], Parallelism::Sequential)?;
/// assert!((a.y[0] + 0.4511).abs() < 1e-4 && (b.y[0] + 0.0719).abs() < 1e-4);
/// # Ok::<(), fracosc::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Eqs. 5–9, 21–30, a6.
pub fn solve(
    osc: &Oscillator,
    ic: &InitialConditions,
    forcing: &Forcing,
    method: &Method,
    t: &[f64],
    par: Parallelism,
) -> Result<Response, Error> {
    Ok(fracosc_response::solve(osc, ic, forcing, method, t, par)?)
}

/// The Green's function `G`, `G'`, `G''`, `∫_0^t G` or the Caputo kernel `H` at the times `t`,
/// in f64.
///
/// # Errors
/// [`Error::Green`] for invalid parameters, a negative or non-finite time, or a time beyond
/// the f64 evaluator's range (use [`green::mp::eval`] there).
///
/// # Accuracy
/// ≤ 1e-16·max|G| while G oscillates and ~1e-15 relative in the tail for the paper's case
/// (against `tests/reference/green.json`; `docs/accuracy.md`).
///
/// # Examples
/// ```
/// use fracosc::{Kernel, Oscillator, Parallelism};
/// let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?;
/// let g = fracosc::green(&osc, Kernel::DG, &[0.0, 1.0], Parallelism::Sequential)?;
/// assert_eq!(g[0], 1.0); // G'(0) = 1/m
/// # Ok::<(), fracosc::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Eqs. 17–20.
pub fn green(
    osc: &Oscillator,
    kernel: Kernel,
    t: &[f64],
    par: Parallelism,
) -> Result<Vec<f64>, Error> {
    let p = fracosc_green::Params::new(osc.m(), osc.c(), osc.k(), osc.alpha())?;
    let g = fracosc_green::Green::new(p)?;
    let gp = match par {
        Parallelism::Sequential => fracosc_green::Parallelism::Sequential,
        Parallelism::Rayon => fracosc_green::Parallelism::Rayon,
    };
    Ok(g.eval_batch(t, kernel, gp)?)
}
