//! The generalized hypergeometric function `pFq` in f64.

use crate::Error;
use crate::error::finite;

/// The generalized hypergeometric function
/// `pFq(a; b; z) = Σ_k (a_1)_k⋯(a_p)_k / ((b_1)_k⋯(b_q)_k) z^k / k!` in f64.
///
/// The series is summed in f64 while it does not cancel (Σ|t_k| ≤ 2^10 |Σ t_k|); otherwise the
/// value comes from the arbitrary-precision path ([`crate::mp::hyp_pfq`] at 17 digits), so the
/// result is always accurate, only slower where the series cancels. 1F1 at −700 < z < −1 uses
/// Kummer's transformation `1F1(a; b; z) = e^z 1F1(b−a; b; −z)` (DLMF 13.2.39) instead.
///
/// # Errors
/// [`Error::NotFinite`], [`Error::HypergeometricPole`] (some b_i ∈ {0, −1, …}),
/// [`Error::HypergeometricDiverges`], [`Error::PrecisionCap`] (from the fallback).
///
/// # Accuracy
/// Relative error below ~2^10·ε where summed in f64 (measured against the arbitrary-precision
/// path in `tests/it/hyp.rs`), correctly rounded 17-digit values otherwise.
///
/// # Examples
/// ```
/// // 1F1(1; 2; z) = (e^z − 1)/z
/// let v = fracosc_special::hyp_pfq(&[1.0], &[2.0], 0.5).expect("converges");
/// assert!((v - (0.5f64.exp() - 1.0) / 0.5).abs() < 1e-15);
/// ```
///
/// # References
/// NIST DLMF 16.2.1.
pub fn hyp_pfq(a: &[f64], b: &[f64], z: f64) -> Result<f64, Error> {
    for &x in a {
        finite("a", x)?;
    }
    for &x in b {
        finite("b", x)?;
        if x <= 0.0 && x == x.floor() {
            return Err(Error::HypergeometricPole(x));
        }
    }
    finite("z", z)?;
    let p = a.len();
    let q = b.len();
    let terminating = a.iter().any(|&x| x <= 0.0 && x == x.floor());
    if !terminating && (p > q + 1 || (p == q + 1 && z.abs() >= 1.0)) {
        return Err(Error::HypergeometricDiverges { p, q, z });
    }
    // 1F1 at negative z: Kummer's transformation 1F1(a; b; z) = e^z 1F1(b − a; b; −z) turns the
    // cancelling alternating series into a positive one.
    if p == 1 && q == 1 && !terminating && (-700.0..-1.0).contains(&z) {
        let w = hyp_pfq(&[b[0] - a[0]], b, -z)?;
        return Ok(z.exp() * w);
    }
    let mut s = 1.0;
    let mut t = 1.0f64;
    let mut abs = 1.0;
    let mut small = 0;
    for k in 0..100_000u32 {
        let kf = f64::from(k);
        let mut r = z / (kf + 1.0);
        for &ai in a {
            r *= ai + kf;
        }
        for &bi in b {
            r /= bi + kf;
        }
        t *= r;
        s += t;
        abs += t.abs();
        if t == 0.0 {
            break;
        }
        if !abs.is_finite() {
            break;
        }
        // tail bound |t| r/(1 − r) once the term ratio r is below 1 (it then decreases)
        let ra = r.abs();
        let tail = if ra < 0.9 {
            t.abs() * ra / (1.0 - ra)
        } else {
            f64::INFINITY
        };
        if tail <= 1e-17 * s.abs() || (tail <= 1e-30 * abs) {
            small += 1;
            if small >= 2 {
                break;
            }
        } else {
            small = 0;
        }
        if k == 99_999 {
            return Err(Error::NotConverged {
                what: "hypergeometric series",
                terms: 100_000,
                last: (t / s).abs(),
                wanted: 1e-17,
            });
        }
    }
    if abs.is_finite() && abs <= 1024.0 * s.abs() {
        return Ok(s);
    }
    let fl =
        |v: &[f64]| -> Vec<rug::Float> { v.iter().map(|&x| rug::Float::with_val(53, x)).collect() };
    let v = crate::mp::hyp_pfq(&fl(a), &fl(b), &rug::Float::with_val(53, z), 17)?;
    Ok(v.value.to_f64())
}
