//! Arbitrary-precision evaluation (rug/MPFR): the double series with planned working precision
//! and a rounding-error bound, and poles + branch cut with a self-checking trapezoid rule.

use crate::cut::{self, SUBTRACT_BELOW, Shape};
use crate::roots;
use crate::{Error, Kernel, Oscillator, Parallelism};
use rayon::prelude::*;
use rug::float::Constant;
use rug::ops::Pow;
use rug::{Complex, Float};
use std::f64::consts::{LN_2, LN_10};

mod params;
mod plan;
mod poles_cut;
mod series;

pub use params::OscillatorMp;
pub use plan::WORK_BUDGET;
use plan::*;
pub(crate) use poles_cut::pole_f64;
use poles_cut::*;
use series::*;

use fracosc_precision::LOG2_10;
/// Largest number of digits accepted.
pub use fracosc_precision::MAX_DIGITS;
/// Largest working precision in bits (the series at large `t` needs `≈ 1.44 s₊ t` extra bits).
pub const MAX_BITS: u64 = 1 << 20;

/// Which representation to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Series where it cancels little (`s₊ t ≤ 4.6`, `α ≤ 3/2`), poles + cut (the closed form
    /// at `α = 1`) elsewhere.
    Auto,
    /// The double series (Eqs. 17–19).
    Series,
    /// Residues at the principal-sheet zeros plus the branch-cut integral.
    PolesCut,
}

/// What a value cost and how good it is.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnostics {
    /// Series terms or quadrature nodes used (last attempt).
    pub terms: u64,
    /// Working precision in bits (last attempt).
    pub working_bits: u32,
    /// Estimated relative error of `value` (a bound for the series' rounding, an estimate for
    /// the quadrature and for truncation).
    pub error_estimate: f64,
    /// Decimal digits lost to cancellation.
    pub digits_lost: f64,
    /// Attempts made (the precision is raised until the estimate meets the target).
    pub attempts: u32,
    /// Modelled single-core time of every attempt, in seconds on the reference machine
    /// (`1.5·10⁻⁴ s` per attempt, plus for the series `3.5·10⁻⁸ s` per term × limbs², for the
    /// cut rule `(0.52 + 0.021 S)·10⁻⁶ s` per node × limbs², `S` the subtracted small-`r`
    /// terms; calibrated at 100–400 bits, within a factor 2 there). Deterministic, so callers
    /// can bound the work of many evaluations.
    pub cost: f64,
}

/// A value with the method that produced it and its diagnostics.
#[derive(Debug, Clone, PartialEq)]
pub struct MpValue {
    /// The value, rounded to about `digits + 2` decimal digits of precision.
    pub value: Float,
    /// The method actually used.
    pub method_used: Method,
    /// Cost and error estimate.
    pub diagnostics: Diagnostics,
}

impl MpValue {
    /// The value as a decimal string with `digits` significant digits (`"0"` for zero).
    ///
    /// # Examples
    /// ```
    /// use fracosc_green::{Kernel, mp::{self, Method, OscillatorMp}};
    /// use rug::Float;
    /// let f = |x: f64| Float::with_val(53, x);
    /// let p = OscillatorMp::new(f(1.0), f(0.0), f(1.0), f(0.5))?;
    /// let v = mp::eval(&p, &f(0.0), Kernel::DG, 20, Method::Auto)?;
    /// assert_eq!(v.to_decimal(5), "1.0000");
    /// # Ok::<(), fracosc_green::Error>(())
    /// ```
    pub fn to_decimal(&self, digits: u32) -> String {
        if self.value.is_zero() {
            return "0".to_string();
        }
        self.value.to_string_radix(10, Some(digits.max(1) as usize))
    }
}

/// Bits that carry `digits` decimal digits plus 16 guard bits: `⌈digits·log2 10⌉ + 16` (the
/// one digits-to-bits rule of the arbitrary-precision paths; saturating: a huge or infinite
/// digit count gives `u32::MAX`, which every caller refuses as above [`MAX_BITS`]).
///
/// # Examples
/// ```
/// assert_eq!(fracosc_green::mp::bits_for(30.0), 116);
/// ```
pub fn bits_for(digits: f64) -> u32 {
    fracosc_precision::digits_to_bits(digits, 16)
}

fn fl<T>(prec: u32, v: T) -> Float
where
    Float: rug::Assign<T>,
{
    Float::with_val(prec, v)
}

/// Evaluates `kernel` at `t` to `digits` significant digits.
///
/// `L⁻¹[s^d/(m s² + c s^α + k)](t)`: by the double series (Eqs. 17–19, working precision
/// planned from the size of the largest terms, checked by a rounding-error bound and raised
/// until it meets the target) or by residues + branch cut (trapezoid rule in `ln r`, checked by
/// comparing with the rule of twice the step). `Auto` takes the series for `s₊ t ≤ 4.6`.
///
/// # Errors
/// [`Error::InvalidTime`], [`Error::InvalidDigits`] (allowed 1..=[`MAX_DIGITS`]),
/// [`Error::PrecisionCap`] when more than [`MAX_BITS`] would be needed,
/// [`Error::TooExpensive`] when the estimated work exceeds [`WORK_BUDGET`] (before computing),
/// [`Error::NotConverged`] if the target is not met after several precision raises.
///
/// # Accuracy
/// Relative error estimate ≤ 10^{−digits}/10 when it returns; checked against
/// `tests/reference/green.json` (40 digits) and series vs poles + cut at 60 digits.
///
/// # Examples
/// ```
/// use fracosc_green::{Kernel, mp::{self, Method, OscillatorMp}};
/// use rug::Float;
/// let p = OscillatorMp::new(Float::with_val(64, 1), Float::with_val(64, 20), Float::with_val(64, 400),
///     Float::with_val(200, rug::float::Constant::Pi) / 4u32)?;
/// let v = mp::eval(&p, &Float::with_val(64, 50), Kernel::G, 30, Method::Auto)?;
/// assert_eq!(v.to_decimal(20), "2.1454392640485921033e-8");
/// # Ok::<(), fracosc_green::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Eqs. (17)–(20); docs/green.md.
pub fn eval(
    p: &OscillatorMp,
    t: &Float,
    kernel: Kernel,
    digits: u32,
    method: Method,
) -> Result<MpValue, Error> {
    if !(t.is_finite() && *t >= 0) {
        return Err(Error::InvalidTime(t.to_string_radix(10, Some(20))));
    }
    if !(1..=MAX_DIGITS).contains(&digits) {
        return Err(Error::InvalidDigits {
            digits,
            min: 1,
            max: MAX_DIGITS,
        });
    }
    let out_bits = bits_for(f64::from(digits) + 2.0);
    let ap = p.approx()?;
    let exact = |value: Float| MpValue {
        value,
        method_used: method,
        diagnostics: Diagnostics {
            terms: 0,
            working_bits: out_bits,
            error_estimate: 0.0,
            digits_lost: 0.0,
            attempts: 1,
            cost: 0.0,
        },
    };
    if t.is_zero() {
        let v = if kernel == Kernel::DG {
            fl(out_bits, 1u32) / fl(out_bits, &p.m)
        } else {
            fl(out_bits, 0u32)
        };
        return Ok(exact(v));
    }
    if p.c.is_zero() && (kernel != Kernel::CaputoH || p.k.is_zero()) {
        return Ok(exact(classical_mp(p, t, kernel, out_bits)));
    }
    let sp = roots::s_plus(&ap);
    let tf = t.to_f64();
    let chosen = match method {
        Method::Auto => {
            // the series' rows decay like Γ((2−α)j)⁻¹: slowly for α near 2
            if sp * tf <= 4.6 && ap.alpha() <= 1.5 {
                Method::Series
            } else {
                Method::PolesCut
            }
        }
        m => m,
    };
    let mut v = match chosen {
        Method::Series => series_mp(p, &ap, t, kernel, digits)?,
        _ if p.alpha == 1 => {
            // the classical damped oscillator: closed form, verified at two precisions
            let (value, err, bits) =
                crate::damped::eval_verified(&p.m, &p.c, &p.k, t, kernel, digits, MAX_BITS)?;
            MpValue {
                value,
                method_used: Method::PolesCut,
                diagnostics: Diagnostics {
                    terms: 0,
                    working_bits: bits,
                    error_estimate: err,
                    digits_lost: 0.0,
                    attempts: 1,
                    cost: 2.0 * SERIES_TERM_COST * limbs_sq(f64::from(bits)) * 40.0,
                },
            }
        }
        _ => poles_cut_mp(p, &ap, t, kernel, digits)?,
    };
    v.method_used = chosen;
    v.value.set_prec(out_bits);
    Ok(v)
}

/// [`eval`] at every `t` of `ts`; identical results whatever the thread count.
///
/// # Errors
/// As [`eval`], for the first failing `t`.
///
/// # Accuracy
/// As [`eval`].
///
/// # Examples
/// ```
/// use fracosc_green::{Kernel, Parallelism, mp::{self, Method, OscillatorMp}};
/// use rug::Float;
/// let f = |x: f64| Float::with_val(53, x);
/// let p = OscillatorMp::new(f(1.0), f(1.0), f(1.0), f(0.5))?;
/// let ts = [f(0.5), f(2.0)];
/// let a = mp::eval_batch(&p, &ts, Kernel::G, 25, Method::Auto, Parallelism::Sequential)?;
/// let b = mp::eval_batch(&p, &ts, Kernel::G, 25, Method::Auto, Parallelism::Rayon)?;
/// assert_eq!(a, b);
/// # Ok::<(), fracosc_green::Error>(())
/// ```
///
/// # References
/// See [`eval`].
pub fn eval_batch(
    p: &OscillatorMp,
    ts: &[Float],
    kernel: Kernel,
    digits: u32,
    method: Method,
    par: Parallelism,
) -> Result<Vec<MpValue>, Error> {
    match par {
        Parallelism::Sequential => ts
            .iter()
            .map(|t| eval(p, t, kernel, digits, method))
            .collect(),
        Parallelism::Rayon => ts
            .par_iter()
            .map(|t| eval(p, t, kernel, digits, method))
            .collect(),
    }
}

fn classical_mp(p: &OscillatorMp, t: &Float, kernel: Kernel, bits: u32) -> Float {
    let prec = bits + 32 + (t.to_f64().abs().max(1.0).log2() as u32);
    let m = fl(prec, &p.m);
    let k = fl(prec, &p.k);
    let t = fl(prec, t);
    let alpha = fl(prec, &p.alpha);
    if k.is_zero() {
        return match kernel {
            Kernel::IntegralG => fl(prec, t.square_ref()) / (2u32 * m),
            Kernel::G => t / m,
            Kernel::DG => fl(prec, 1u32) / m,
            Kernel::D2G => fl(prec, 0u32),
            Kernel::CaputoH => {
                let e = fl(prec, 2u32 - &alpha);
                let g = fl(prec, fl(prec, 3u32 - &alpha).gamma_ref());
                t.pow(e) / (m * g)
            }
        };
    }
    let w = fl(prec, fl(prec, &k / &m).sqrt_ref());
    let wt = fl(prec, &w * &t);
    match kernel {
        Kernel::IntegralG => {
            let s = fl(prec, fl(prec, &wt / 2u32).sin_ref());
            2u32 * s.square() / k
        }
        Kernel::G => wt.sin() / (m * w),
        Kernel::DG => wt.cos() / m,
        _ => -(wt.sin() * w) / m,
    }
}
