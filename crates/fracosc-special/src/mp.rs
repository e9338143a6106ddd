//! The arbitrary-precision path (MPFR through `rug`): Γ, 1/Γ, `pFq` and the Mittag-Leffler
//! family to a requested number of correct significant digits.
//!
//! Every function takes the wanted number of digits D, chooses its working precision from the
//! size of the largest term (series cancel badly for large negative z), evaluates twice at
//! different precisions and returns the result only if both agree to D digits; the series'
//! truncation uses a rigorous geometric tail bound. A precision or time cap (estimated before
//! the work is done) turns into [`Error::PrecisionCap`], never a wrong number or minutes of
//! silent work.

use crate::Error;
use crate::Precision;
use crate::gamma::lgamma_abs;
use crate::precision::check_digits;
use num_complex::Complex64;
use rug::float::Constant;
use rug::{Assign, Complex, Float};
use std::f64::consts::{LN_2, PI};

/// Largest working precision (bits) any function here uses before giving up.
pub const MAX_WORKING_BITS: u32 = 1 << 17;
/// Largest estimated time of one Mittag-Leffler evaluation through the public functions, in
/// seconds of a 2020s core (a request that would take longer is refused up front).
pub const MAX_SECONDS: f64 = 10.0;
/// Largest number of hypergeometric series terms (times working bits / 64) before giving up.
const MAX_WORK: f64 = 4.0e8;

/// Estimated seconds of one 1/Γ evaluation (and a term) at `bits` bits, measured with MPFR
/// (8 µs at 64 bits, 0.4 ms at 1024, 11 ms at 4096: about p^2.4).
fn term_cost(bits: f64) -> f64 {
    8e-6 * (1.0 + (bits / 200.0).powf(2.4))
}

/// How an arbitrary-precision Mittag-Leffler value was obtained.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum MpMethod {
    /// z = 0: the value is 1/Γ(β) (times the derivative prefactor).
    Zero,
    /// Power series at raised precision.
    Series,
    /// Asymptotic expansion (algebraic + exponential parts, optimally truncated).
    Asymptotic,
}

/// A complex arbitrary-precision value with its diagnostics.
#[derive(Debug, Clone, PartialEq)]
pub struct MpValue {
    /// The value, rounded to the precision of the requested digits.
    pub value: Complex,
    /// Requested significant decimal digits.
    pub digits: u32,
    /// Working precision of the accepted (higher) evaluation, bits.
    pub working_bits: u32,
    /// Terms summed.
    pub terms: usize,
    /// Estimated relative error of `value` before the final rounding.
    pub error_estimate: f64,
    /// Method used.
    pub method: MpMethod,
}

impl MpValue {
    /// The value as an f64 complex number (rounded to nearest).
    pub fn to_complex64(&self) -> Complex64 {
        Complex64::new(self.value.real().to_f64(), self.value.imag().to_f64())
    }

    /// Real and imaginary parts as decimal strings with `digits` significant digits.
    pub fn to_strings(&self) -> (String, String) {
        let d = Some(self.digits as usize);
        (
            self.value.real().to_string_radix(10, d),
            self.value.imag().to_string_radix(10, d),
        )
    }
}

/// A real arbitrary-precision value with its diagnostics.
#[derive(Debug, Clone, PartialEq)]
pub struct MpReal {
    /// The value, rounded to the precision of the requested digits.
    pub value: Float,
    /// Requested significant decimal digits.
    pub digits: u32,
    /// Working precision of the accepted evaluation, bits.
    pub working_bits: u32,
    /// Terms summed.
    pub terms: usize,
    /// Estimated relative error before the final rounding.
    pub error_estimate: f64,
}

fn target_bits(digits: u32) -> Result<u32, Error> {
    check_digits(digits)?;
    Ok(Precision::from_digits(digits)?.bits())
}

fn cap_err(what: &'static str, digits: u32, needed: f64) -> Error {
    Error::PrecisionCap {
        what,
        digits,
        needed: needed.clamp(0.0, 1e18) as u64,
        cap: u64::from(MAX_WORKING_BITS),
    }
}

fn check_float(name: &'static str, x: &Float) -> Result<(), Error> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(Error::NotFinite {
            name,
            value: x.to_string(),
        })
    }
}

use fracosc_precision::{log2_abs, log2_abs_complex as log2_abs_c};

/// Relative difference |a − b| / |b| as f64 (∞ if b = 0 ≠ a).
fn rel_diff(a: &Complex, b: &Complex) -> f64 {
    let p = a.prec().0.max(b.prec().0);
    let d = Complex::with_val(p, a - b);
    let nd = log2_abs_c(&d);
    let nb = log2_abs_c(b);
    if nd == f64::NEG_INFINITY {
        return 0.0;
    }
    if nb == f64::NEG_INFINITY {
        return f64::INFINITY;
    }
    (nd - nb).exp2()
}

/// 1/Γ(x) at the precision of the result, exactly 0 at the poles.
fn rgamma_at(x: &Float, prec: u32) -> Float {
    if x.is_integer() && *x <= 0 {
        return Float::with_val(prec, 0);
    }
    Float::with_val(prec, x.gamma_ref()).recip()
}

/// Γ(x) to `digits` correct significant digits (MPFR's correctly rounded `mpfr_gamma`).
///
/// # Errors
/// [`Error::NotFinite`] for NaN/∞ x or a pole (x = 0, −1, …); [`Error::DigitsOutOfRange`].
///
/// # Accuracy
/// Correctly rounded by MPFR at the precision of `digits` (+8 guard bits, then rounded).
///
/// # Examples
/// ```
/// use rug::Float;
/// let g = fracosc_special::mp::gamma(&Float::with_val(64, 0.5), 30).expect("finite");
/// let pi = Float::with_val(200, rug::float::Constant::Pi);
/// assert!((g - pi.sqrt()).abs() < 1e-29);
/// ```
///
/// # References
/// NIST DLMF 5.2.1; MPFR manual, `mpfr_gamma`.
pub fn gamma(x: &Float, digits: u32) -> Result<Float, Error> {
    check_float("x", x)?;
    let tb = target_bits(digits)?;
    if x.is_integer() && *x <= 0 {
        return Err(Error::NotFinite {
            name: "gamma(x) (pole)",
            value: x.to_string(),
        });
    }
    Ok(Float::with_val(tb, x.gamma_ref()))
}

/// 1/Γ(x) to `digits` correct significant digits; exactly 0 at x = 0, −1, −2, ….
///
/// # Errors
/// [`Error::NotFinite`] for NaN/∞; [`Error::DigitsOutOfRange`].
///
/// # Accuracy
/// Γ correctly rounded at 16 guard bits, reciprocal, rounded to the requested precision:
/// error below one unit in the last requested digit.
///
/// # Examples
/// ```
/// use rug::Float;
/// let r = fracosc_special::mp::rgamma(&Float::with_val(64, -2), 30).expect("finite");
/// assert!(r.is_zero());
/// ```
///
/// # References
/// NIST DLMF 5.2.1.
pub fn rgamma(x: &Float, digits: u32) -> Result<Float, Error> {
    check_float("x", x)?;
    let tb = target_bits(digits)?;
    let r = rgamma_at(x, tb + 16);
    Ok(Float::with_val(tb, &r))
}

/// Log-magnitudes of the pFq terms: returns (log2 max term, number of terms needed) for a
/// target of `bits` below the largest term, or an error if the series diverges.
fn hyp_plan(a: &[f64], b: &[f64], z: f64, bits: f64) -> Result<(f64, usize, bool), Error> {
    let mut l = 0.0f64; // ln |t_k|
    let mut lmax = 0.0f64;
    let az = z.abs();
    if az == 0.0 {
        return Ok((0.0, 1, true));
    }
    let lz = az.ln();
    let need = bits * LN_2 + 10.0;
    for k in 0..2_000_000usize {
        let kf = k as f64;
        let mut r = lz - (kf + 1.0).ln();
        let mut terminate = false;
        for &ai in a {
            let v = ai + kf;
            if v == 0.0 {
                terminate = true;
            } else {
                r += v.abs().ln();
            }
        }
        for &bi in b {
            r -= (bi + kf).abs().ln();
        }
        if terminate {
            return Ok((lmax / LN_2, k + 1, true));
        }
        l += r;
        lmax = lmax.max(l);
        // past the peak: the ratio (bounded by |z| when p = q + 1) is below 1 and the
        // geometric tail bound is small enough
        let rb = if a.len() == b.len() + 1 { r.max(lz) } else { r };
        if rb < 0.0 && kf > 2.0 && (a.len() <= b.len() || (a.len() == b.len() + 1 && az < 1.0)) {
            let tail = l + rb - (-rb.exp()).ln_1p();
            if tail < lmax - need {
                return Ok((lmax / LN_2, k + 2, false));
            }
        }
        if (a.len() > b.len() + 1 || (a.len() == b.len() + 1 && az >= 1.0)) && k > 5000 {
            break;
        }
    }
    Err(Error::HypergeometricDiverges {
        p: a.len(),
        q: b.len(),
        z,
    })
}

fn hyp_sum(a: &[Float], b: &[Float], z: &Float, terms: usize, prec: u32) -> Float {
    let mut s = Float::with_val(prec, 1);
    let mut t = Float::with_val(prec, 1);
    for k in 0..terms.saturating_sub(1) {
        let kf = k as u32;
        for ai in a {
            t *= Float::with_val(prec, ai + kf);
        }
        for bi in b {
            t /= Float::with_val(prec, bi + kf);
        }
        t *= z;
        t /= kf + 1;
        if t.is_zero() {
            break;
        }
        s += &t;
    }
    s
}

/// The generalized hypergeometric function
/// `pFq(a; b; z) = Σ_k (a_1)_k⋯(a_p)_k / ((b_1)_k⋯(b_q)_k) z^k / k!` to `digits` digits.
///
/// # Errors
/// [`Error::HypergeometricPole`] if some b_i is 0, −1, …; [`Error::HypergeometricDiverges`]
/// for p > q + 1 (non-terminating) or p = q + 1 with |z| ≥ 1; [`Error::PrecisionCap`];
/// [`Error::NotFinite`]; [`Error::DigitsOutOfRange`].
///
/// # Accuracy
/// Two evaluations at working precisions raised by the size of the largest term must agree
/// to the requested digits; checked against closed forms (1F1(1;2;z) = (e^z−1)/z, 0F1 and
/// 1F2 against Bessel/sine forms) in the tests.
///
/// # Examples
/// ```
/// use rug::Float;
/// let one = Float::with_val(64, 1);
/// let two = Float::with_val(64, 2);
/// let z = Float::with_val(64, -30);
/// let v = fracosc_special::mp::hyp_pfq(&[one], &[two], &z, 30).expect("converges");
/// let exact = (1.0 - (-30.0f64).exp()) / 30.0;
/// assert!((v.value.to_f64() - exact).abs() < 1e-16);
/// ```
///
/// # References
/// NIST DLMF 16.2.1.
pub fn hyp_pfq(a: &[Float], b: &[Float], z: &Float, digits: u32) -> Result<MpReal, Error> {
    for x in a {
        check_float("a", x)?;
    }
    for x in b {
        check_float("b", x)?;
        if x.is_integer() && *x <= 0 {
            return Err(Error::HypergeometricPole(x.to_f64()));
        }
    }
    check_float("z", z)?;
    let tb = target_bits(digits)?;
    let af: Vec<f64> = a.iter().map(|x| x.to_f64()).collect();
    let bf: Vec<f64> = b.iter().map(|x| x.to_f64()).collect();
    let zf = z.to_f64();
    let mut lost = 0.0;
    for _ in 0..6 {
        let bits = f64::from(tb) + lost + 24.0;
        let (lmax, terms, _) = hyp_plan(&af, &bf, zf, bits)?;
        let p = bits + lmax.max(0.0);
        if p > f64::from(MAX_WORKING_BITS) || terms as f64 * p / 64.0 > MAX_WORK {
            return Err(cap_err("hypergeometric series", digits, p));
        }
        let p1 = p.ceil() as u32;
        let p2 = p1 + 32 + p1 / 8;
        let (_, terms2, _) = hyp_plan(&af, &bf, zf, f64::from(p2) - lmax.max(0.0))?;
        let v1 = hyp_sum(a, b, z, terms, p1);
        let v2 = hyp_sum(a, b, z, terms2, p2);
        let l2 = log2_abs(&v2);
        let need_lost = (lmax - l2).max(0.0);
        if need_lost > lost + 4.0 {
            lost = need_lost;
            continue;
        }
        let c1 = Complex::with_val(p1, (&v1, 0));
        let c2 = Complex::with_val(p2, (&v2, 0));
        let d = rel_diff(&c1, &c2);
        if d <= (-f64::from(tb) - 2.0).exp2() {
            return Ok(MpReal {
                value: Float::with_val(tb, &v2),
                digits,
                working_bits: p2,
                terms: terms2,
                error_estimate: d,
            });
        }
        lost += (d.log2() + f64::from(tb) + 8.0).max(16.0);
    }
    Err(Error::NotVerified {
        what: "hypergeometric series",
        bits_lo: 0,
        bits_hi: u64::from(MAX_WORKING_BITS),
        diff: f64::NAN,
    })
}

/// Validated parameters of E^g_{α,b}(z) · prefactor.
struct MlParams {
    alpha: Float,
    b: Float,
    g: Float,
    pre: Float,
    z: Complex,
}

/// The Mittag-Leffler family in arbitrary precision:
/// `d^j/dz^j E^γ_{α,β}(z) = (γ)_j E^{γ+j}_{α,β+jα}(z)`,
/// `E^γ_{α,β}(z) = Σ_k (γ)_k z^k / (k! Γ(αk+β))` (γ = 1 when `gamma` is `None`).
///
/// The power series at a working precision raised by log2 of its largest term, or the
/// asymptotic expansion (algebraic part from the branch point at s = 0 of the Laplace transform
/// `s^{αγ−β}/(s^α−z)^γ`, exponential part from the principal-sheet roots of `s^α = z`) when its
/// error estimate is below the requested accuracy. Each result is computed at two precisions
/// that must agree.
///
/// # Errors
/// [`Error::AlphaOutOfRange`] for α ≤ 0, [`Error::GammaOutOfRange`] for γ ≤ 0,
/// [`Error::NotFinite`], [`Error::DigitsOutOfRange`], [`Error::PrecisionCap`] when the series
/// would need more than [`MAX_WORKING_BITS`] bits or an estimated time above [`MAX_SECONDS`]
/// (from the number of terms and the measured cost of 1/Γ at the working precision; checked
/// before summing) and the asymptotic expansion is not accurate enough,
/// [`Error::NotConverged`] when the series' geometric tail bound does not set in within that
/// budget, [`Error::NotVerified`] when two precisions disagree, [`Error::NotRepresentable`]
/// when the value is beyond MPFR's exponent range.
///
/// # Accuracy
/// `digits` correct significant digits of the larger of the real and imaginary parts (relative
/// to |E|). Checked against mpmath (`tests/reference/mittag_leffler*.json`): 29+ digits at
/// D = 30 on every reference point.
///
/// # Examples
/// ```
/// use rug::{Assign, Complex, Float};
/// let a = Float::with_val(64, 1);
/// let z = Complex::with_val(64, (1, 0));
/// let v = fracosc_special::mp::ml(&a, &a, None, 0, &z, 30).expect("valid");
/// let e = Float::with_val(200, 1).exp();
/// assert!((Float::with_val(200, v.value.real()) - e).abs() < 1e-29);
/// ```
///
/// # References
/// Gorenflo, Kilbas, Mainardi, Rogosin (2014) Eq. (4.1.1), (5.1.1); R. B. Paris,
/// *Asymptotics of the Prabhakar function* (2020); Garra & Garrappa, CNSNS 56 (2018) 314.
pub fn ml(
    alpha: &Float,
    beta: &Float,
    gamma: Option<&Float>,
    deriv: u32,
    z: &Complex,
    digits: u32,
) -> Result<MpValue, Error> {
    ml_with_method(alpha, beta, gamma, deriv, z, digits, None)
}

/// [`ml`] with the method forced (`Some`) or chosen automatically (`None`); used to check
/// that the series and the asymptotic expansion agree where both apply.
///
/// # Errors
/// As [`ml`]; with a forced method, also that method's own failure
/// ([`Error::NotConverged`] when the asymptotic expansion is not accurate enough,
/// [`Error::PrecisionCap`] when the series is too costly).
///
/// # Accuracy
/// As [`ml`], for the method that succeeds.
///
/// # Examples
/// ```
/// use fracosc_special::mp::{MpMethod, ml_with_method};
/// use rug::{Complex, Float};
/// let a = Float::with_val(53, 0.5);
/// let b = Float::with_val(53, 1);
/// let z = Complex::with_val(53, (-9, 0));
/// let s = ml_with_method(&a, &b, None, 0, &z, 25, Some(MpMethod::Series)).expect("series");
/// let t = ml_with_method(&a, &b, None, 0, &z, 25, Some(MpMethod::Asymptotic)).expect("asymptotic");
/// assert!((s.to_complex64() - t.to_complex64()).norm() < 1e-17);
/// ```
///
/// # References
/// As [`ml`].
pub fn ml_with_method(
    alpha: &Float,
    beta: &Float,
    gamma: Option<&Float>,
    deriv: u32,
    z: &Complex,
    digits: u32,
    method: Option<MpMethod>,
) -> Result<MpValue, Error> {
    ml_budget(
        alpha,
        beta,
        gamma,
        deriv,
        z,
        digits,
        method,
        &Budget::PUBLIC,
    )
}

#[allow(clippy::too_many_arguments)]
fn ml_budget(
    alpha: &Float,
    beta: &Float,
    gamma: Option<&Float>,
    deriv: u32,
    z: &Complex,
    digits: u32,
    method: Option<MpMethod>,
    budget: &Budget,
) -> Result<MpValue, Error> {
    check_float("alpha", alpha)?;
    if *alpha <= 0 {
        return Err(Error::AlphaOutOfRange(alpha.to_f64()));
    }
    check_float("beta", beta)?;
    check_float("z.re", z.real())?;
    check_float("z.im", z.imag())?;
    let one = Float::with_val(8, 1);
    let g0 = gamma.unwrap_or(&one);
    check_float("gamma", g0)?;
    if *g0 <= 0 {
        return Err(Error::GammaOutOfRange(g0.to_f64()));
    }
    let tb = target_bits(digits)?;
    let wp = tb.max(alpha.prec()).max(beta.prec()).max(g0.prec()) + 64;
    let mut pre = Float::with_val(wp, 1);
    for i in 0..deriv {
        pre *= Float::with_val(wp, g0 + i);
    }
    let prm = MlParams {
        alpha: Float::with_val(wp, alpha),
        b: Float::with_val(wp, beta + Float::with_val(wp, alpha * deriv)),
        g: Float::with_val(wp, g0 + deriv),
        pre,
        z: Complex::with_val(wp.max(z.prec().0).max(z.prec().1), z),
    };
    let mut v = ml_core(&prm, digits, tb, method, budget)?;
    v.value = Complex::with_val(tb, &v.value * &prm.pre);
    if !(v.value.real().is_finite() && v.value.imag().is_finite()) {
        return Err(Error::NotRepresentable {
            what: "the arbitrary-precision mittag-leffler function (beyond the MPFR exponent range)",
            z: z.to_string(),
        });
    }
    if z.imag().is_zero() {
        v.value.mut_imag().assign(0);
    }
    Ok(v)
}

/// The f64 path's last resort: the arbitrary-precision value at `digits` verified digits,
/// rounded to f64, within a small budget (a few thousand bits, a bounded number of terms).
pub(crate) fn f64_fallback(
    alpha: f64,
    beta: f64,
    gamma: f64,
    j: u32,
    z: Complex64,
    digits: u32,
) -> Result<Complex64, Error> {
    let (a, b, g) = (
        Float::with_val(53, alpha),
        Float::with_val(53, beta),
        Float::with_val(53, gamma),
    );
    let zc = Complex::with_val(53, (z.re, z.im));
    let v = ml_budget(&a, &b, Some(&g), j, &zc, digits, None, &Budget::FALLBACK)?;
    Ok(v.to_complex64())
}

/// Work limits of one arbitrary-precision evaluation.
pub(crate) struct Budget {
    /// Largest working precision, bits.
    max_bits: u32,
    /// Largest estimated time, seconds (from [`term_cost`]).
    max_seconds: f64,
}

impl Budget {
    /// The public functions' limits.
    const PUBLIC: Budget = Budget {
        max_bits: MAX_WORKING_BITS,
        max_seconds: MAX_SECONDS,
    };
    /// The f64 path's fallback.
    const FALLBACK: Budget = Budget {
        max_bits: 4096,
        max_seconds: 0.25,
    };
    /// Largest number of terms at `bits` bits (both evaluations together).
    fn terms(&self, bits: f64) -> usize {
        (self.max_seconds / (2.3 * term_cost(bits))).min(5e6) as usize
    }
}

fn ml_core(
    prm: &MlParams,
    digits: u32,
    tb: u32,
    forced: Option<MpMethod>,
    budget: &Budget,
) -> Result<MpValue, Error> {
    if prm.z.real().is_zero() && prm.z.imag().is_zero() {
        return Ok(MpValue {
            value: Complex::with_val(tb, (rgamma_at(&prm.b, tb + 16), 0)),
            digits,
            working_bits: tb + 16,
            terms: 1,
            error_estimate: 0.0,
            method: MpMethod::Zero,
        });
    }
    let af = prm.alpha.to_f64();
    let zabs = Float::with_val(64, prm.z.abs_ref()).to_f64();
    let r = (zabs.ln() / af).exp();
    let mut last_err = None;
    if forced != Some(MpMethod::Series) && (forced == Some(MpMethod::Asymptotic) || r > 4.0) {
        match ml_asymptotic(prm, digits, tb, budget) {
            Ok(v) => return Ok(v),
            Err(e) => {
                if forced == Some(MpMethod::Asymptotic) {
                    return Err(e);
                }
                last_err = Some(e);
            }
        }
    }
    match ml_series(prm, digits, tb, budget) {
        Ok(v) => Ok(v),
        Err(e) => Err(match (e, last_err) {
            (Error::PrecisionCap { .. }, Some(a @ Error::NotConverged { .. })) => {
                let _ = a;
                cap_err("mittag-leffler", digits, f64::from(MAX_WORKING_BITS) + 1.0)
            }
            (e, _) => e,
        }),
    }
}

/// f64 log-magnitude plan of the series: (log2 max term, terms needed for `bits` below it).
///
/// The tail after term k is bounded rigorously (up to the f64 evaluation of ln Γ) by a
/// geometric series: with cr = max(1, (γ+k)/(k+1)) every later coefficient ratio is ≤ cr, and
/// either x_{k−1} > 0 (Γ(x)/Γ(x+α) decreases for x > 0, so every later ratio of 1/Γ is ≤ the
/// current one) or |z|·cr < 1 (then |1/Γ| ≤ max(1.13, Γ(1−x_k)/π) on all later arguments).
fn ml_plan(prm: &MlParams, bits: f64, max_terms: usize) -> Result<(f64, usize), Error> {
    let a = prm.alpha.to_f64();
    let b = prm.b.to_f64();
    let g = prm.g.to_f64();
    let lz = Float::with_val(64, prm.z.abs_ref()).to_f64().ln();
    let need = bits * LN_2 + 10.0;
    let mut lc = 0.0; // ln (γ)_k / k!
    let mut lmax = f64::NEG_INFINITY;
    let mut prev: Option<(f64, f64)> = None; // (x_{k−1}, ln Γ(x_{k−1}))
    let lim = max_terms.min(5_000_000);
    for k in 0..lim {
        let kf = k as f64;
        if k > 0 {
            lc += ((g + kf - 1.0) / kf).ln();
        }
        let x = a.mul_add(kf, b);
        let lgx = lgamma_abs(x);
        let lt = lc + kf * lz - lgx;
        if lt.is_finite() {
            lmax = lmax.max(lt);
        }
        let lcr = ((g + kf) / (kf + 1.0)).max(1.0).ln();
        let mut ltail = f64::INFINITY;
        if let Some((xp, lgp)) = prev {
            if xp > 0.0 && x > 0.0 {
                let lq = lz + lcr + lgp - lgx;
                if lq < -1e-9 {
                    ltail = lt + lq - (-lq.exp()).ln_1p();
                }
            }
        }
        let lq2 = lz + lcr;
        if lq2 < -1e-9 && k > 0 {
            let lgmax = if x >= 0.0 {
                1.13f64.ln()
            } else {
                (lgamma_abs(1.0 - x) - PI.ln()).max(1.13f64.ln())
            };
            let l2 = lc + kf * lz + lgmax + lq2 - (-lq2.exp()).ln_1p();
            ltail = ltail.min(l2);
        }
        if lmax.is_finite() && ltail < lmax - need {
            return Ok((lmax / LN_2, k + 1));
        }
        prev = Some((x, lgx));
    }
    Err(Error::NotConverged {
        what: "mittag-leffler series",
        terms: lim,
        last: f64::NAN,
        wanted: (-bits).exp2(),
    })
}

fn ml_sum(prm: &MlParams, terms: usize, prec: u32) -> Complex {
    let z = Complex::with_val(prec, &prm.z);
    let alpha = Float::with_val(prec, &prm.alpha);
    let g = Float::with_val(prec, &prm.g);
    let mut s = Complex::with_val(prec, (rgamma_at(&prm.b, prec), 0));
    let mut c = Float::with_val(prec, 1);
    let mut zp = Complex::with_val(prec, (1, 0));
    let mut x = Float::with_val(prec, &prm.b);
    for k in 1..terms {
        let kk = k as u32;
        c *= Float::with_val(prec, &g + (kk - 1));
        c /= kk;
        zp *= &z;
        x += &alpha;
        let mut t = rgamma_at(&x, prec);
        t *= &c;
        let term = Complex::with_val(prec, &zp * &t);
        s += &term;
    }
    s
}

fn ml_series(prm: &MlParams, digits: u32, tb: u32, budget: &Budget) -> Result<MpValue, Error> {
    let mut lost = 0.0;
    let mut spent = 0.0; // estimated seconds so far
    for _ in 0..8 {
        let bits = f64::from(tb) + lost + 24.0;
        let (lmax, terms) = ml_plan(prm, bits, budget.terms(bits))?;
        let p = bits + lmax.max(0.0);
        // this pass: two sums, the second at ~1.125 p with a few more terms
        let cost = terms as f64 * (term_cost(p) + 1.1 * term_cost(1.125 * p + 32.0));
        spent += cost;
        if p > f64::from(budget.max_bits) || spent > budget.max_seconds {
            return Err(Error::PrecisionCap {
                what: "mittag-leffler series",
                digits,
                needed: p.clamp(0.0, 1e18) as u64,
                cap: u64::from(budget.max_bits),
            });
        }
        let p1 = p.ceil() as u32;
        let v1 = ml_sum(prm, terms, p1);
        let l1 = log2_abs_c(&v1);
        let need_lost = (lmax - l1).max(0.0);
        if need_lost > lost + 4.0 {
            lost = need_lost;
            continue;
        }
        let p2 = p1 + 32 + p1 / 8;
        let (_, terms2) = ml_plan(prm, f64::from(p2) - lmax.max(0.0), usize::MAX)?;
        let v2 = ml_sum(prm, terms2, p2);
        let d = rel_diff(&v1, &v2);
        if d <= (-f64::from(tb) - 4.0).exp2() {
            return Ok(MpValue {
                value: Complex::with_val(tb + 64, &v2),
                digits,
                working_bits: p2,
                terms: terms2,
                error_estimate: d,
                method: MpMethod::Series,
            });
        }
        lost += (d.log2() + f64::from(tb) + 8.0).max(16.0);
    }
    Err(Error::NotVerified {
        what: "mittag-leffler series",
        bits_lo: u64::from(tb),
        bits_hi: u64::from(MAX_WORKING_BITS),
        diff: f64::NAN,
    })
}

/// Principal-sheet roots of s^α = z (|θ + 2πm| < απ; ≤ with `closed`).
fn mp_roots(prm: &MlParams, prec: u32, closed: bool) -> Vec<Complex> {
    let z = Complex::with_val(prec, &prm.z);
    let alpha = Float::with_val(prec, &prm.alpha);
    let theta = Float::with_val(prec, z.arg_ref());
    let pi = Float::with_val(prec, Constant::Pi);
    let lr = Float::with_val(prec, z.abs_ref()).ln() / &alpha;
    let r = lr.exp();
    let tf = theta.to_f64();
    let af = alpha.to_f64();
    let lo = ((-af * PI - tf) / (2.0 * PI)).ceil() as i64 - 1;
    let hi = ((af * PI - tf) / (2.0 * PI)).floor() as i64 + 1;
    let api = Float::with_val(prec, &alpha * &pi);
    let mut v = Vec::new();
    for m in lo..=hi {
        let phi = Float::with_val(prec, &theta + Float::with_val(prec, &pi * (2 * m)));
        let aphi = Float::with_val(prec, phi.abs_ref());
        // closed: the half-open interval (−απ, απ], so a root on the cut is counted once
        let inside = if closed {
            aphi < api || (aphi == api && phi > 0)
        } else {
            aphi < api
        };
        if inside {
            let ang = phi / &alpha;
            let (s, c) = ang.sin_cos(Float::new(prec));
            v.push(Complex::with_val(
                prec,
                (
                    Float::with_val(prec, &r * &c),
                    Float::with_val(prec, &r * &s),
                ),
            ));
        }
    }
    v
}

/// e^s s^{γ−β} Σ_n f_n s^{−n}/Γ(γ−n); returns (value, log2 of the absolute error estimate,
/// terms).
fn mp_exp_part(
    prm: &MlParams,
    s: &Complex,
    prec: u32,
    tb: u32,
    max_terms: usize,
) -> (Complex, f64, usize) {
    let alpha = Float::with_val(prec, &prm.alpha);
    let g = Float::with_val(prec, &prm.g);
    let b = Float::with_val(prec, &prm.b);
    let int_g = g.is_integer();
    let sabs = Float::with_val(64, s.abs_ref()).to_f64();
    let len = if int_g {
        g.to_f64() as usize
    } else {
        // the Miller recurrence costs n²/2 products for n terms
        let cap = ((max_terms as f64 * 20.0).sqrt() as usize).clamp(2, 4000);
        (sabs.floor() as usize).clamp(2, cap)
    };
    // Coefficients generated incrementally, only as far as the sum needs them:
    // h_n = binom(α, n+1)/α, P = h^{−γ} (Miller), B = (1+w)^{αγ−β}, f = α^{−γ} B·P.
    let mut h: Vec<Float> = Vec::new();
    let mut bn = Float::with_val(prec, &alpha);
    let c1 = Float::with_val(prec, 1 - &g); // c + 1 with c = −γ
    let mut p: Vec<Float> = Vec::new();
    let e = Float::with_val(prec, &alpha * &g) - &b;
    let mut bb: Vec<Float> = Vec::new();
    let ag = Float::with_val(
        prec,
        Float::with_val(prec, alpha.ln_ref()) * Float::with_val(prec, -&g),
    )
    .exp();
    let sinv = Complex::with_val(prec, s.recip_ref());
    let mut sum = Complex::with_val(prec, (0, 0));
    let mut sp = Complex::with_val(prec, (1, 0));
    let mut last = f64::INFINITY;
    let mut err_rel = 0.0;
    let mut terms = 0;
    let stop = -f64::from(tb) - 16.0;
    for n in 0..len {
        h.push(Float::with_val(prec, &bn / &alpha));
        let nf = (n + 1) as u32;
        bn *= Float::with_val(prec, &alpha - nf);
        bn /= nf + 1;
        if n == 0 {
            p.push(Float::with_val(prec, 1));
            bb.push(Float::with_val(prec, 1));
        } else {
            let mut acc = Float::with_val(prec, 0);
            for k in 1..=n {
                let coef = Float::with_val(prec, &c1 * (k as u32)) - (n as u32);
                acc += coef * &h[k] * &p[n - k];
            }
            p.push(acc / (n as u32));
            let v = Float::with_val(
                prec,
                &bb[n - 1] * Float::with_val(prec, &e - (n as u32 - 1)),
            ) / (n as u32);
            bb.push(v);
        }
        let mut f = Float::with_val(prec, 0);
        for k in 0..=n {
            f += Float::with_val(prec, &bb[k] * &p[n - k]);
        }
        f *= &ag;
        let gn = Float::with_val(prec, &g - (n as u32));
        let t = Complex::with_val(prec, &sp * (f * rgamma_at(&gn, prec)));
        let tl = log2_abs_c(&t);
        terms = n + 1;
        if !int_g && n > 1 && tl > last {
            err_rel = last.exp2();
            break;
        }
        sum += &t;
        if !int_g {
            last = tl;
            err_rel = tl.exp2();
            if tl < stop + log2_abs_c(&sum) {
                break;
            }
        }
        sp *= &sinv;
    }
    let lead = Complex::with_val(
        prec,
        s + Complex::with_val(prec, s.ln_ref()) * Float::with_val(prec, &g - &b),
    );
    let scale = Complex::with_val(prec, lead.exp_ref());
    let v = Complex::with_val(prec, &scale * &sum);
    // log2 of the absolute error (values may be far outside the f64 range)
    let err = log2_abs_c(&scale) + err_rel.log2();
    (v, err, terms)
}

fn asym_eval(
    prm: &MlParams,
    prec: u32,
    tb: u32,
    budget: &Budget,
) -> Result<(Complex, f64, usize), Error> {
    let max_terms = budget.terms(f64::from(prec));
    let af = prm.alpha.to_f64();
    let exact = prm.alpha == 1 && prm.b.is_integer() && prm.g.is_integer();
    let rs = mp_roots(prm, prec, exact);
    let mut v = Complex::with_val(prec, (0, 0));
    let mut err_l2 = f64::NEG_INFINITY; // log2 of the absolute error
    let mut terms = 0;
    for s in &rs {
        let (x, e, n) = mp_exp_part(prm, s, prec, tb, max_terms);
        v += &x;
        err_l2 = err_l2.max(e) + if e.is_finite() { 1.0 } else { 0.0 };
        terms += n;
    }
    let z = Complex::with_val(prec, &prm.z);
    let g = Float::with_val(prec, &prm.g);
    let alpha = Float::with_val(prec, &prm.alpha);
    let mz = Complex::with_val(prec, -&z);
    let pre = Complex::with_val(
        prec,
        Complex::with_val(prec, mz.ln_ref()) * Float::with_val(prec, -&g),
    )
    .exp();
    let zi = Complex::with_val(prec, z.recip_ref());
    let mut c = Float::with_val(prec, 1);
    let mut zp = Complex::with_val(prec, (1, 0));
    let mut a = Complex::with_val(prec, (0, 0));
    let mut last = f64::INFINITY;
    let mut trunc = f64::NAN; // log2 of the truncation error
    let mut x = Float::with_val(prec, &prm.b - Float::with_val(prec, &alpha * &g));
    let stop = -f64::from(tb) - 16.0;
    let lzi = -log2_abs(&Float::with_val(64, prm.z.abs_ref()));
    let kmax = u32::try_from(max_terms.min(1_000_000)).unwrap_or(1_000_000);
    for k in 0..kmax {
        if k > 0 {
            c *= Float::with_val(prec, &g + (k - 1));
            c /= k;
            zp *= &zi;
            x -= &alpha;
        }
        if x.is_integer() && x <= 0 {
            if exact {
                trunc = f64::NEG_INFINITY;
                break;
            }
            continue;
        }
        let t = Complex::with_val(prec, &zp * Float::with_val(prec, &c * rgamma_at(&x, prec)));
        // smooth envelope of |t| (1/Γ near its poles would fake a minimum)
        let xf = x.to_f64();
        let lrg = if xf > 0.5 {
            -lgamma_abs(xf)
        } else {
            lgamma_abs(1.0 - xf) - PI.ln()
        };
        let tl = (log2_abs(&c) + f64::from(k) * lzi) + lrg / LN_2;
        if tl > last && k > 2 {
            trunc = last;
            break;
        }
        a += &t;
        terms += 1;
        last = tl;
        if tl < stop + log2_abs_c(&a) {
            trunc = tl;
            break;
        }
    }
    if trunc.is_nan() {
        return Err(Error::NotConverged {
            what: "mittag-leffler asymptotic expansion",
            terms,
            last: last.exp2(),
            wanted: (-f64::from(tb)).exp2(),
        });
    }
    let a = Complex::with_val(prec, &pre * &a);
    let pre_l2 = log2_abs_c(&pre);
    v += &a;
    let r = (Float::with_val(64, prm.z.abs_ref()).to_f64().ln() / af).exp();
    let gf = prm.g.to_f64();
    let bf = prm.b.to_f64();
    // Stokes-ambiguous exponentials: O(e^{−R} R^{γ−β}) (log2 domain to avoid underflow)
    let stokes_l2 = if exact {
        f64::NEG_INFINITY
    } else {
        (-r + (gf - bf) * r.ln() - gf * af.ln()) / LN_2 + 1.0
    };
    let lv = log2_abs_c(&v);
    let rel_l2 = (err_l2.max(trunc + pre_l2).max(stokes_l2) + 1.0) - lv;
    let tot = if rel_l2.is_finite() {
        rel_l2.exp2()
    } else {
        0.0
    };
    if rel_l2 > -f64::from(tb) - 4.0 {
        return Err(Error::NotConverged {
            what: "mittag-leffler asymptotic expansion",
            terms,
            last: tot,
            wanted: (-f64::from(tb)).exp2(),
        });
    }
    Ok((v, tot, terms))
}

fn ml_asymptotic(prm: &MlParams, digits: u32, tb: u32, budget: &Budget) -> Result<MpValue, Error> {
    let p1 = tb + 40;
    let (v1, e1, _) = asym_eval(prm, p1, tb, budget)?;
    let p2 = p1 + 32 + p1 / 8;
    let (v2, e2, n2) = asym_eval(prm, p2, tb, budget)?;
    let d = rel_diff(&v1, &v2);
    if d > (-f64::from(tb) - 4.0).exp2() {
        return Err(Error::NotVerified {
            what: "mittag-leffler asymptotic expansion",
            bits_lo: u64::from(p1),
            bits_hi: u64::from(p2),
            diff: d,
        });
    }
    Ok(MpValue {
        value: Complex::with_val(tb + 64, &v2),
        digits,
        working_bits: p2,
        terms: n2,
        error_estimate: e1.max(e2).max(d),
        method: MpMethod::Asymptotic,
    })
}
