//! fracosc: motion of the fractional oscillator
//!
//! ```text
//! m y'' + c D^α y + k y = f(t),   y(0) = y0,  y'(0) = y1,   m > 0, c ≥ 0, k ≥ 0, 0 < α < 2,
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
//! (solvers), [`frequency`] (frequency response, resonance, random vibration).
//!
//! # References
//! D.-P. Hong, Y.-M. Kim, J.-Z. Wang, "A New Approach for the Analysis Solution of Dynamic
//! Systems Containing Fractional Derivative", KSME Int. J. 20 (2006).

pub mod digits;
mod error;

pub use error::Error;
pub use fracosc_coiflet as coiflet;
pub use fracosc_frequency as frequency;
pub use fracosc_green as green;
pub use fracosc_mdof as mdof;
pub use fracosc_response as response;
pub use fracosc_special as special;

pub use fracosc_green::Kernel;
pub use fracosc_response::{
    CoifletFamily, ConvolutionOptions, Derivative, Force as Forcing, ForceKind, Formula,
    HarmonicKind, InitialConditions, Method, MethodUsed, Oscillator, Parallelism, QuadratureGrid,
    QuadratureOptions, Response, Samples, WaveletOptions,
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
/// let a = fracosc::solve(&osc, &rl, &Forcing::none(), &Method::Auto, &[0.1], Parallelism::Sequential)?;
/// let b = fracosc::solve(&osc, &cap, &Forcing::none(), &Method::Auto, &[0.1], Parallelism::Sequential)?;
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

/// How many digits a solution must carry.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Accuracy {
    /// Double precision (about 15 digits where the method allows; see each method).
    F64,
    /// `D` correct significant digits, computed in arbitrary precision when `D > 15`
    /// (available for the closed forms: free vibration, exponential and harmonic forces).
    Digits(u32),
}

/// A response with its values also as decimal strings carrying the digits asked for.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// The response in f64, with per-point error estimates (for `Digits(D > 15)` the f64
    /// values are the rounded arbitrary-precision ones and the estimates the verified bound
    /// of the arbitrary-precision value plus the rounding to f64).
    pub response: Response,
    /// The digits asked for (15 for [`Accuracy::F64`]).
    pub digits: u32,
    /// `y` as decimal strings with `digits` significant digits.
    pub y_decimal: Vec<String>,
    /// `ẏ` as decimal strings with `digits` significant digits.
    pub ydot_decimal: Vec<String>,
}

fn decimal(x: &rug::Float, digits: u32) -> String {
    if x.is_zero() {
        "0".into()
    } else {
        x.to_string_radix(10, Some(digits as usize))
    }
}

/// [`solve`] at a chosen [`Accuracy`]: in f64, or to `D` digits in arbitrary precision (the
/// paper's double series, Eq. 17–19 and 29–30 corrected, summed at a working precision
/// planned from the largest term and verified). The f64 parameters and times are used as the
/// exact binary numbers they are.
///
/// # Errors
/// As [`solve`]; [`Error::DigitsUnsupported`] when more than 15 digits are asked for a force or
/// method that is computed in f64 only (formula and sampled forces, the wavelet, quadrature and
/// convolution methods); [`Error::Response`] wrapping [`response::Error::Budget`] when the
/// request's plan exceeds the arbitrary-precision limits ([`response::MAX_WORKING_BITS`],
/// [`response::MAX_TERMS`], [`response::MAX_WORK`]), and wrapping
/// [`response::Error::NotConverged`] when the digits cannot be verified; [`Error::Accuracy`]
/// when a verified value is outside the f64 range of [`Solution::response`].
///
/// # Accuracy
/// `Digits(D)`: agrees with `tests/reference/response.json` to all 40 reference digits.
///
/// # Examples
/// ```
/// use fracosc::{Accuracy, Forcing, InitialConditions, Method, Oscillator, Parallelism};
/// let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?;
/// let f = Forcing::exp(std::f64::consts::E, -6.0, 0.0)?;
/// let s = fracosc::solve_to(&osc, &InitialConditions::rest(), &f, &Method::Auto,
///     Accuracy::Digits(30), &[0.5], Parallelism::Sequential)?;
/// // The f64 inputs are taken as the exact binary numbers they are: α here is the double
/// // nearest π/4, so digits past the 16th differ from y(0.5) at α = π/4 exactly
/// // (2.04394430879609677227…e-4); use `fracosc::response::solve_mp` for exact parameters.
/// assert_eq!(s.y_decimal[0], "2.04394430879609693983650262975e-4");
/// assert!(s.response.y_error[0] < 3e-20); // the f64 rounding of the verified value
/// let formula = Forcing::formula("exp(-6*t)")?;
/// assert!(matches!(fracosc::solve_to(&osc, &InitialConditions::rest(), &formula, &Method::Auto,
///     Accuracy::Digits(30), &[0.5], Parallelism::Sequential),
///     Err(fracosc::Error::DigitsUnsupported { digits: 30, .. })));
/// # Ok::<(), fracosc::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Eqs. 17–19, 25, 29–30.
pub fn solve_to(
    osc: &Oscillator,
    ic: &InitialConditions,
    forcing: &Forcing,
    method: &Method,
    accuracy: Accuracy,
    t: &[f64],
    par: Parallelism,
) -> Result<Solution, Error> {
    let digits = match accuracy {
        Accuracy::F64 => 15,
        Accuracy::Digits(d) => d,
    };
    if digits <= 15 {
        let response = solve(osc, ic, forcing, method, t, par)?;
        let show = |v: &[f64]| -> Vec<String> {
            v.iter()
                .map(|x| decimal(&rug::Float::with_val(53, *x), digits.max(1)))
                .collect()
        };
        return Ok(Solution {
            y_decimal: show(&response.y),
            ydot_decimal: show(&response.ydot),
            digits,
            response,
        });
    }
    if !matches!(method, Method::Auto | Method::ClosedForm) {
        return Err(Error::DigitsUnsupported {
            digits,
            what: "this method",
            supported: DIGITS_SUPPORTED,
        });
    }
    // f64 inputs are exact binary numbers: carry them over without rounding.
    let prec = 64;
    let fl = |x: f64| rug::Float::with_val(prec, x);
    let fm = match forcing.kind() {
        ForceKind::None => fracosc_response::ForceMp::none(),
        ForceKind::Exp { h, v, theta } => fracosc_response::ForceMp::exp(fl(h), fl(v), fl(theta))?,
        ForceKind::Harmonic {
            kind,
            omega,
            amplitude,
        } => fracosc_response::ForceMp::harmonic(kind, fl(omega), fl(amplitude))?,
        _ => {
            return Err(Error::DigitsUnsupported {
                digits,
                what: "formula and sampled forces",
                supported: DIGITS_SUPPORTED,
            });
        }
    };
    let om = fracosc_response::OscillatorMp::new(
        fl(osc.m()),
        fl(osc.c()),
        fl(osc.k()),
        fl(osc.alpha()),
    )?;
    let ts: Vec<rug::Float> = t.iter().map(|&x| fl(x)).collect();
    let r = fracosc_response::solve_mp(
        &om,
        &fl(ic.y0()),
        &fl(ic.y1()),
        ic.derivative(),
        &fm,
        &ts,
        digits,
    )?;
    let y: Vec<f64> = r.y.iter().map(rug::Float::to_f64).collect();
    let ydot: Vec<f64> = r.ydot.iter().map(rug::Float::to_f64).collect();
    // the f64 columns must hold the verified values: refuse rather than print inf
    if let Some(i) = (0..t.len()).find(|&i| !(y[i].is_finite() && ydot[i].is_finite())) {
        return Err(Error::Accuracy(format!(
            "y = {}, ydot = {} at t = {} are outside the f64 range; fracosc::response::solve_mp returns them in arbitrary precision",
            decimal(&r.y[i], 6),
            decimal(&r.ydot[i], 6),
            t[i]
        )));
    }
    Ok(Solution {
        y_decimal: r.y.iter().map(|v| decimal(v, digits)).collect(),
        ydot_decimal: r.ydot.iter().map(|v| decimal(v, digits)).collect(),
        digits,
        response: Response {
            t: t.to_vec(),
            y_error: f64_bound(&r.y, &y, &r.y_error),
            ydot_error: f64_bound(&r.ydot, &ydot, &r.ydot_error),
            y,
            ydot,
            method: MethodUsed::ClosedForm,
            work: r.terms.iter().fold(0usize, |acc, &n| {
                acc.saturating_add(usize::try_from(n).unwrap_or(usize::MAX))
            }),
        },
    })
}

/// What `solve_to` computes beyond 15 digits.
pub(crate) const DIGITS_SUPPORTED: &str = "more than 15 digits are computed for the closed-form forces (none, exponential h^(v t + theta), harmonic A sin/cos(omega t)) with method auto or closed-form";

/// The error bound of the f64 value `v` of the verified `x` (error bound `e`): `e` plus the
/// rounding `|x − v|`, rounded up to an f64.
fn f64_bound(x: &[rug::Float], v: &[f64], e: &[rug::Float]) -> Vec<f64> {
    x.iter()
        .zip(v)
        .zip(e)
        .map(|((x, &v), e)| {
            let b = rug::Float::with_val(64, x - v).abs() + e;
            b.to_f64_round(rug::float::Round::Up)
        })
        .collect()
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
    let g = fracosc_green::Green::new(*osc)?;
    Ok(g.eval_batch(t, kernel, par)?)
}
