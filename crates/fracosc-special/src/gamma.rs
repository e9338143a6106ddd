//! Γ, 1/Γ and ln Γ in f64.
//!
//! 1/Γ(1+t) by its Taylor series on |t| ≤ 1/2 (coefficients rounded from 50-digit values and
//! checked against MPFR in the tests), the recurrence Γ(x+1) = xΓ(x) up to x = 10, Stirling's
//! series beyond, and the reflection formula Γ(x)Γ(1−x) = π / sin(πx) for x < 1/2.

use crate::Error;
use crate::error::finite;
use crate::memo;
use std::cell::RefCell;
use std::f64::consts::PI;

/// Taylor coefficients of 1/Γ(1+t) about t = 0.
#[allow(clippy::excessive_precision)] // 17 significant digits, rounded from 50
const RGAMMA1P: [f64; 24] = [
    1.0,
    5.772_156_649_015_328_6e-1,
    -6.558_780_715_202_538_8e-1,
    -4.200_263_503_409_523_6e-2,
    1.665_386_113_822_914_9e-1,
    -4.219_773_455_554_433_7e-2,
    -9.621_971_527_876_973_6e-3,
    7.218_943_246_663_099_5e-3,
    -1.165_167_591_859_065_1e-3,
    -2.152_416_741_149_509_7e-4,
    1.280_502_823_881_161_9e-4,
    -2.013_485_478_078_823_9e-5,
    -1.250_493_482_142_670_7e-6,
    1.133_027_231_981_695_9e-6,
    -2.056_338_416_977_607_1e-7,
    6.116_095_104_481_415_8e-9,
    5.002_007_644_469_222_9e-9,
    -1.181_274_570_487_020_1e-9,
    1.043_426_711_691_100_5e-10,
    7.782_263_439_905_071_3e-12,
    -3.696_805_618_642_205_7e-12,
    5.100_370_287_454_476e-13,
    -2.058_326_053_566_506_8e-14,
    -5.348_122_539_423_018e-15,
];

/// 1/Γ(1+t) for |t| ≤ 1/2.
fn rgamma1p(t: f64) -> f64 {
    let mut s = 0.0;
    for c in RGAMMA1P.iter().rev() {
        s = s * t + c;
    }
    s
}

/// sin(πx) with exact argument reduction.
pub(crate) fn sinpi(x: f64) -> f64 {
    if !x.is_finite() {
        return f64::NAN;
    }
    if x < 0.0 {
        return -sinpi(-x);
    }
    // x mod 2 is exact in binary floating point.
    let r = x % 2.0;
    // r in [0, 2)
    let (r, sign) = if r >= 1.0 { (r - 1.0, -1.0) } else { (r, 1.0) };
    // r in [0, 1): sin(pi r) = sin(pi (1 - r))
    let r = if r > 0.5 { 1.0 - r } else { r };
    if r == 0.0 {
        return 0.0 * sign;
    }
    sign * (PI * r).sin()
}

/// Stirling's correction ln Γ(x) − [(x−½)ln x − x + ½ ln 2π], x ≥ 10.
fn stirling_corr(x: f64) -> f64 {
    let r = 1.0 / x;
    let r2 = r * r;
    r * (1.0 / 12.0
        + r2 * (-1.0 / 360.0
            + r2 * (1.0 / 1260.0
                + r2 * (-1.0 / 1680.0
                    + r2 * (1.0 / 1188.0
                        + r2 * (-691.0 / 360_360.0
                            + r2 * (1.0 / 156.0 + r2 * (-3617.0 / 122_400.0))))))))
}

/// Γ(x) for x ≥ 1/2.
fn gamma_pos(x: f64) -> f64 {
    if x < 1.5 {
        return 1.0 / rgamma1p(x - 1.0);
    }
    if x < 10.0 {
        // shift down into [0.5, 1.5)
        let n = (x - 0.5).floor();
        let mut t = x - n; // exact
        let mut p = 1.0;
        let mut k = 0.0;
        while k < n {
            p *= t;
            t += 1.0;
            k += 1.0;
        }
        return p / rgamma1p(x - n - 1.0);
    }
    if x > 171.7 {
        return f64::INFINITY;
    }
    // sqrt(2π) x^{x−½} e^{−x} e^{corr}, the power split so that nothing overflows early.
    let h = x.powf(0.5 * (x - 0.5));
    let e = (-x).exp();
    2.506_628_274_631_000_5 * h * (h * e) * stirling_corr(x).exp()
}

/// The gamma function Γ(x) = ∫₀^∞ t^{x−1} e^{−t} dt, extended by Γ(x) = Γ(x+1)/x.
///
/// Returns ±∞ on overflow (x > 171.62…) and at the poles x = 0, −1, −2, … (+∞ with the sign
/// of the approach from the right, as IEEE `tgamma`).
///
/// # Errors
/// [`Error::NotFinite`] for NaN or ±∞.
///
/// # Accuracy
/// Measured against MPFR (`tests/it/gamma.rs`): relative error below 8·10⁻¹⁶ on x ∈ [−30, 170].
///
/// # Examples
/// ```
/// let g = fracosc_special::gamma(5.0).expect("finite");
/// assert!((g - 24.0).abs() < 1e-13);
/// ```
///
/// # References
/// NIST DLMF 5.2.1, 5.5.3 (reflection), 5.11.1 (Stirling), 5.7.1 (1/Γ Taylor series).
pub fn gamma(x: f64) -> Result<f64, Error> {
    finite("x", x)?;
    Ok(gamma_unchecked(x))
}

pub(crate) fn gamma_unchecked(x: f64) -> f64 {
    if x >= 0.5 {
        return gamma_pos(x);
    }
    if x == x.floor() {
        return f64::INFINITY;
    }
    // Γ(x) = π / (sin(πx) Γ(1−x))
    let g1 = gamma_pos(1.0 - x);
    let s = sinpi(x);
    if g1.is_infinite() {
        return 0.0 * s.signum();
    }
    PI / (s * g1)
}

/// The reciprocal gamma function 1/Γ(x), an entire function: exactly 0 at x = 0, −1, −2, ….
///
/// # Errors
/// [`Error::NotFinite`] for NaN or ±∞.
///
/// # Accuracy
/// Measured against MPFR (`tests/it/gamma.rs`): relative error below 8·10⁻¹⁶ on x ∈ [−30, 170].
///
/// # Examples
/// ```
/// assert_eq!(fracosc_special::rgamma(-3.0).expect("finite"), 0.0);
/// let r = fracosc_special::rgamma(0.5).expect("finite");
/// assert!((r - 1.0 / std::f64::consts::PI.sqrt()).abs() < 1e-15);
/// ```
///
/// # References
/// NIST DLMF 5.2.1, 5.5.3, 5.7.1.
pub fn rgamma(x: f64) -> Result<f64, Error> {
    finite("x", x)?;
    Ok(rgamma_unchecked(x))
}

thread_local! {
    static RGAMMA: RefCell<memo::Table<f64>> = RefCell::new(memo::Table::new());
}

/// 1/Γ(x) through the thread's memo (bit-identical to [`rgamma_raw`]).
pub(crate) fn rgamma_unchecked(x: f64) -> f64 {
    memo::get(&RGAMMA, x, rgamma_raw)
}

/// 1/Γ(x), computed.
fn rgamma_raw(x: f64) -> f64 {
    if (0.5..1.5).contains(&x) {
        return rgamma1p(x - 1.0);
    }
    if x >= 0.5 {
        let g = gamma_pos(x);
        return 1.0 / g;
    }
    if x == x.floor() {
        return 0.0;
    }
    // 1/Γ(x) = sin(πx) Γ(1−x) / π
    let y = 1.0 - x;
    let s = sinpi(x);
    if y > 171.0 {
        // ln|Γ(y)| large: combine in the log domain.
        let l = lgamma_pos(y) - PI.ln();
        return s * l.exp();
    }
    s * gamma_pos(y) / PI
}

/// ln Γ(x) for x > 0.
pub(crate) fn lgamma_pos(x: f64) -> f64 {
    if x < 10.0 {
        return gamma_pos(x).ln();
    }
    (x - 0.5) * x.ln() - x + 0.918_938_533_204_672_8 + stirling_corr(x)
}

/// ln|Γ(x)| for any real x that is not a pole (−∞ … +∞ returned at poles as +∞).
pub(crate) fn lgamma_abs(x: f64) -> f64 {
    if x > 0.0 {
        return lgamma_pos(x);
    }
    if x == x.floor() {
        return f64::INFINITY;
    }
    // |Γ(x)| = π / (|sin πx| Γ(1−x))
    PI.ln() - sinpi(x).abs().ln() - lgamma_pos(1.0 - x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sinpi_exact_at_integers() {
        for k in -5..5 {
            assert_eq!(sinpi(f64::from(k)), 0.0);
        }
        assert!((sinpi(0.5) - 1.0).abs() < 1e-16);
        assert!((sinpi(-0.5) + 1.0).abs() < 1e-16);
    }

    #[test]
    fn factorials() {
        let mut f = 1.0;
        for n in 1..30 {
            let g = gamma_unchecked(f64::from(n));
            assert!((g - f).abs() <= 4.0 * f64::EPSILON * f, "n={n} {g} {f}");
            f *= f64::from(n);
        }
    }

    #[test]
    fn the_memo_returns_the_computed_value() {
        // repeated and colliding arguments, in an order that revisits each several times
        let xs: Vec<f64> = (0..3000)
            .map(|k| -30.0 + 0.0731 * f64::from(k % 2000) + 1e-3 * f64::from(k % 7))
            .collect();
        for _ in 0..3 {
            for &x in &xs {
                assert_eq!(
                    rgamma_unchecked(x).to_bits(),
                    rgamma_raw(x).to_bits(),
                    "{x}"
                );
            }
        }
        assert_eq!(rgamma_unchecked(-3.0), 0.0);
        assert!(rgamma_unchecked(f64::NAN).is_nan());
    }

    #[test]
    fn lgamma_matches_gamma() {
        for &x in &[0.3, 1.7, 9.9, 10.1, 50.5, 150.0] {
            let a = lgamma_pos(x);
            let b = gamma_unchecked(x).ln();
            assert!((a - b).abs() < 1e-13 * a.abs().max(1.0), "{x}");
        }
    }
}
