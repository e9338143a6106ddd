//! What the facade does not offer as one call, built here from the re-exported layers: the
//! Mittag-Leffler family per point (f64, with the command line's fallback through the
//! verified arbitrary-precision path for parameters beyond the f64 domain), and the Green's
//! function in arbitrary precision. f64 inputs are taken as the exact binary numbers they are.

use fracosc::green::{self, Kernel};
use fracosc::special;
use fracosc::{Error, Oscillator, Parallelism};
use num_complex::Complex64;
use rug::{Complex, Float};

/// Largest derivative order of the Mittag-Leffler function (the command line's limit).
pub const MAX_DERIV: u32 = 50;
/// Largest number of digits (the shared request limit, as on the command line).
pub use fracosc_precision::MAX_REQUEST_DIGITS as MAX_DIGITS;
/// Digits of the arbitrary-precision fallback that is rounded to f64.
const FALLBACK_DIGITS: u32 = 17;

/// Working bits for parameters read at `digits`: exact for every f64.
fn prec(digits: u32) -> u32 {
    fracosc_precision::digits_to_bits(f64::from(digits), 128)
}

/// A decimal string with `digits` significant digits (`0` for zero).
pub fn decimal(x: &Float, digits: u32) -> String {
    if x.is_zero() {
        "0".into()
    } else {
        x.to_string_radix(10, Some(digits.max(1) as usize))
    }
}

/// Mittag-Leffler parameters: `E^γ_{α,β}` (γ = `None` for the two-parameter function), the
/// `j`-th derivative in z.
#[derive(Debug, Clone, Copy)]
pub struct Ml {
    /// α > 0.
    pub alpha: f64,
    /// Real β.
    pub beta: f64,
    /// γ > 0, or `None`.
    pub gamma: Option<f64>,
    /// Derivative order in z.
    pub deriv: u32,
}

impl Ml {
    /// The value in f64. Parameters beyond the f64 algorithms' domain go through the verified
    /// arbitrary-precision path at 17 digits, rounded once to f64; if that fails too, the
    /// domain error stands.
    ///
    /// # Errors
    /// The special-function layer's error, or [`Error::Accuracy`] for a value outside the f64
    /// range.
    pub fn f64(&self, z: Complex64) -> Result<Complex64, Error> {
        let v = match self.gamma {
            None => special::ml_deriv(self.alpha, self.beta, self.deriv, z),
            Some(g) => special::prabhakar_deriv(self.alpha, self.beta, g, self.deriv, z),
        };
        match v {
            Err(e @ special::Error::OutOfDomain { .. }) => {
                let Ok(m) = self.mp(z, FALLBACK_DIGITS) else {
                    return Err(e.into());
                };
                let out = Complex64::new(m.real().to_f64(), m.imag().to_f64());
                if out.re.is_finite() && out.im.is_finite() {
                    Ok(out)
                } else {
                    Err(Error::Accuracy(format!(
                        "the value at z = {}{:+}i is outside the f64 range; digits = 16 or more returns it",
                        z.re, z.im
                    )))
                }
            }
            other => Ok(other?),
        }
    }

    /// The value to `digits` verified digits.
    ///
    /// # Errors
    /// The special-function layer's error.
    pub fn mp(&self, z: Complex64, digits: u32) -> Result<Complex, Error> {
        let p = prec(digits);
        let f = |x: f64| Float::with_val(p, x);
        let zc = Complex::with_val(p, (z.re, z.im));
        let g = self.gamma.map(f);
        let v = special::mp::ml(
            &f(self.alpha),
            &f(self.beta),
            g.as_ref(),
            self.deriv,
            &zc,
            digits,
        )?;
        Ok(v.value)
    }
}

/// The Green's function kernel at the times `t`, verified to `digits` digits.
///
/// # Errors
/// The Green's-function layer's error.
pub fn green_mp(
    osc: &Oscillator,
    kernel: Kernel,
    t: &[f64],
    digits: u32,
) -> Result<Vec<Float>, Error> {
    let p = prec(digits);
    let f = |x: f64| Float::with_val(p, x);
    let params = green::mp::OscillatorMp::new(f(osc.m()), f(osc.c()), f(osc.k()), f(osc.alpha()))?;
    let ts: Vec<Float> = t.iter().map(|&x| f(x)).collect();
    let v = green::mp::eval_batch(
        &params,
        &ts,
        kernel,
        digits,
        green::mp::Method::Auto,
        green::Parallelism::Rayon,
    )?;
    Ok(v.into_iter().map(|v| v.value).collect())
}

/// The Green's function kernel in f64. Times beyond the f64 evaluator's range go through
/// [`green_mp`] at 17 digits, rounded once to f64 (as the command line does).
///
/// # Errors
/// The facade's error for invalid times; [`Error::Accuracy`] for a value outside the f64
/// range.
pub fn green_f64(osc: &Oscillator, kernel: Kernel, t: &[f64]) -> Result<Vec<f64>, Error> {
    match fracosc::green(osc, kernel, t, Parallelism::Rayon) {
        Err(Error::Green(green::Error::TimeTooLarge { max, .. })) => {
            let (near, far): (Vec<usize>, Vec<usize>) = (0..t.len()).partition(|&i| t[i] <= max);
            let tn: Vec<f64> = near.iter().map(|&i| t[i]).collect();
            let tf: Vec<f64> = far.iter().map(|&i| t[i]).collect();
            let vn = fracosc::green(osc, kernel, &tn, Parallelism::Rayon)?;
            let vf = green_mp(osc, kernel, &tf, FALLBACK_DIGITS)?;
            let mut out = vec![0.0; t.len()];
            for (&i, v) in near.iter().zip(vn) {
                out[i] = v;
            }
            for (&i, v) in far.iter().zip(&vf) {
                let x = v.to_f64();
                if !x.is_finite() {
                    return Err(Error::Accuracy(format!(
                        "the value at t = {} is outside the f64 range; digits = 16 or more returns it",
                        t[i]
                    )));
                }
                out[i] = x;
            }
            Ok(out)
        }
        other => other,
    }
}
