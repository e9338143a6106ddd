//! The precision vocabulary every fracosc crate shares, in one place: the digit limits, the
//! conversion of decimal digits to working bits, `log2 |x|` of MPFR numbers (for precision
//! planning without overflow), and the parallelism switch of batch evaluations.
//!
//! Each arbitrary-precision path adds its own guard bits to [`digits_to_bits`] (the
//! Mittag-Leffler function 1, Coiflet filters 4, the Green's function 16, the command line's
//! verification margin 128); the formula itself is this crate's only.
//!
//! # Examples
//! ```
//! use fracosc_precision::{digits_to_bits, MAX_DIGITS};
//! assert_eq!(digits_to_bits(30.0, 16), 116);
//! assert!(MAX_DIGITS >= 1000);
//! ```

use rug::{Complex, Float};

/// `log2 10`.
pub const LOG2_10: f64 = std::f64::consts::LOG2_10;
/// Fewest significant decimal digits an arbitrary-precision path accepts.
pub const MIN_DIGITS: u32 = 1;
/// Most significant decimal digits the library's arbitrary-precision paths accept.
pub const MAX_DIGITS: u32 = 10_000;
/// Most digits a request may ask for through the command line, the Python package and the
/// frequency-domain paths (each value there is verified at two precisions, so the cost grows
/// with the square of the digits).
pub const MAX_REQUEST_DIGITS: u32 = 1_000;

/// The working precision in bits that holds `digits` significant decimal digits, plus `guard`
/// bits: `ceil(digits · log2 10) + guard`, saturating at `u32::MAX` (also for NaN), at least
/// `guard`.
///
/// # Examples
/// ```
/// assert_eq!(fracosc_precision::digits_to_bits(15.0, 0), 50);
/// assert_eq!(fracosc_precision::digits_to_bits(f64::NAN, 4), u32::MAX);
/// ```
pub fn digits_to_bits(digits: f64, guard: u32) -> u32 {
    let b = (digits * LOG2_10).ceil() + f64::from(guard);
    if b.is_nan() || b >= f64::from(u32::MAX) {
        u32::MAX
    } else {
        b.max(f64::from(guard)) as u32
    }
}

/// `log2 |x|` of an MPFR number without overflow (`−∞` for zero).
///
/// # Examples
/// ```
/// let x = rug::Float::with_val(64, 1024);
/// assert_eq!(fracosc_precision::log2_abs(&x), 10.0);
/// ```
pub fn log2_abs(x: &Float) -> f64 {
    if x.is_zero() {
        return f64::NEG_INFINITY;
    }
    let (mant, exp) = x.to_f64_exp();
    mant.abs().log2() + f64::from(exp)
}

/// `max(log2 |Re z|, log2 |Im z|)` of an MPFR complex number (`−∞` for zero).
///
/// # Examples
/// ```
/// let z = rug::Complex::with_val(64, (8, -2));
/// assert_eq!(fracosc_precision::log2_abs_complex(&z), 3.0);
/// ```
pub fn log2_abs_complex(x: &Complex) -> f64 {
    log2_abs(x.real()).max(log2_abs(x.imag()))
}

/// How a batch is evaluated. Results are bit-identical either way.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parallelism {
    /// One thread.
    Sequential,
    /// rayon's global pool (each point is computed independently, so the thread count does
    /// not change any result).
    Rayon,
}
