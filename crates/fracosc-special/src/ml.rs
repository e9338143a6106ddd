//! The Mittag-Leffler family in f64: `E_{α,β}`, its derivatives and the Prabhakar function.
//!
//! All three reduce to the Prabhakar function `E^γ_{α,β}(z) = Σ_k (γ)_k z^k / (k! Γ(αk+β))`
//! through `d^j/dz^j E^γ_{α,β}(z) = (γ)_j E^{γ+j}_{α,β+jα}(z)`. Four methods, chosen per point,
//! each accepted only where it is certified: the power series wherever its first-order
//! rounding-and-truncation bound is below 90·κ·ε·|E|; the asymptotic expansion far out (its
//! truncation, Stokes and rounding estimates below the rounding level); the inverse Laplace
//! transform of `s^{αγ−β}/(s^α−z)^γ` on a parabolic contour (trapezoidal rule, parameters
//! chosen per point from the positions of the singularities, residues added for the poles left
//! outside) only in its measured region (γ = 1, j = 0, 0.2 ≤ α ≤ 2, −1 ≤ β ≤ 3); and elsewhere
//! the arbitrary-precision path at 20 verified digits, rounded.

use crate::Error;
use crate::error::finite;
use crate::gamma::{lgamma_abs, rgamma_unchecked};
use crate::memo;
use num_complex::Complex64;
use std::cell::RefCell;
use std::f64::consts::PI;

const EPS: f64 = f64::EPSILON;
/// Largest accepted rounding amplification of a contour (estimated).
const AMP_MAX: f64 = 12.0;
/// Weight of the amplification against the node count when choosing a contour.
const AMP_WEIGHT: f64 = 0.1;
/// The contour parameter μ lies on the grid 2^{i/MU_STEPS} and the step h on 2^{j/H_STEPS}
/// (rounded down), so that the points of a batch share node tables.
const MU_STEPS: f64 = 8.0;
/// See [`MU_STEPS`].
const H_STEPS: f64 = 16.0;
/// The fixed candidate μ ∈ {1/4, 1/2, 1, 3/2, 2, 3, 4, 5} as grid indices round(8 log₂ μ).
const MU_FIXED: [i32; 8] = [-16, -8, 0, 5, 8, 13, 16, 19];
/// log₂ (1 + c)² for c ∈ {0.5, 1, 2} and log₂ (1 − c)² for c ∈ {0.2, 0.35, 0.5}: the
/// candidates μ = (q/(1 ± c))² placing a singularity at a chosen distance from the contour.
const MU_ROOT_LOG2: [f64; 6] = [
    1.1699250014423124,
    2.0,
    3.169925001442312,
    -0.6438561897747246,
    -1.2429767534925402,
    -2.0,
];
/// Node tables kept per thread (in nodes) before the table is emptied.
const NODE_CACHE_MAX: usize = 1 << 18;
/// ln(1e-300), the floor of the logarithms in the contour's step bound.
const LN_TINY: f64 = -690.775_527_898_213_7;
/// The distances δ from the branch point tried for the contour's step bound, with ln δ.
const BRANCH_D: [(f64, f64); 7] = [
    (0.0, f64::NEG_INFINITY),
    (0.01, -4.605_170_185_988_091),
    (0.03, -3.506_557_897_319_982),
    (0.1, -2.302_585_092_994_045_5),
    (0.2, -1.609_437_912_434_100_3),
    (0.3, -1.203_972_804_325_936_1),
    (0.5, -std::f64::consts::LN_2),
];

/// Largest order α the f64 functions accept.
pub const ALPHA_MAX: f64 = 100.0;
/// Below this order α the f64 functions accept only |z| ≤ [`SMALL_ALPHA_Z_MAX`] or
/// |z| ≥ [`SMALL_ALPHA_Z_MIN`].
pub const ALPHA_SMALL: f64 = 0.05;
/// For α < [`ALPHA_SMALL`]: largest |z| of the inner disc (the series is nearly geometric).
pub const SMALL_ALPHA_Z_MAX: f64 = 0.5;
/// For α < [`ALPHA_SMALL`]: smallest |z| of the outer region (the asymptotic expansion,
/// |z|^{1/α} ≥ 2^{1000}).
pub const SMALL_ALPHA_Z_MIN: f64 = 2.0;
/// Largest |β| the f64 functions accept (beyond it 1/Γ(β) leaves the f64 range).
pub const BETA_MAX: f64 = 150.0;
/// Largest Prabhakar parameter γ the f64 functions accept.
pub const GAMMA_MAX: f64 = 100.0;
/// Largest derivative order j the f64 functions accept.
pub const DERIV_MAX: u32 = 50;

/// Region where the f64 contour is certified (measured against the arbitrary-precision path
/// over the whole region): γ = 1, j = 0, α and β in these closed ranges.
const CERT_ALPHA: (f64, f64) = (0.2, 2.0);
const CERT_BETA: (f64, f64) = (-1.0, 3.0);
/// Outside the certified region the series is tried whenever R = |z|^{1/α} is at most this.
const SERIES_R_MAX: f64 = 60.0;
/// Digits of the arbitrary-precision evaluation behind the f64 functions.
const FALLBACK_DIGITS: u32 = 20;

/// Which f64 method produced a value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Method {
    /// z = 0: the value is 1/Γ(β).
    Zero,
    /// Power series with its rounding and truncation bound.
    Series,
    /// Asymptotic expansion with its truncation estimate.
    Asymptotic,
    /// Parabolic contour (inverse Laplace transform).
    Contour,
    /// The arbitrary-precision path at 20 digits, rounded.
    Mp,
}

fn check_params(alpha: f64, beta: f64, gamma: f64, j: u32, z: Complex64) -> Result<(), Error> {
    finite("alpha", alpha)?;
    if alpha <= 0.0 {
        return Err(Error::AlphaOutOfRange(alpha));
    }
    finite("beta", beta)?;
    finite("z.re", z.re)?;
    finite("z.im", z.im)?;
    finite("gamma", gamma)?;
    if gamma <= 0.0 {
        return Err(Error::GammaOutOfRange(gamma));
    }
    let out = |name, value: String, allowed| {
        Err(Error::OutOfDomain {
            name,
            value,
            allowed,
        })
    };
    if alpha > ALPHA_MAX {
        return out("alpha", format!("{alpha:?}"), "alpha <= 100");
    }
    if alpha < ALPHA_SMALL && z.norm() > SMALL_ALPHA_Z_MAX && z.norm() < SMALL_ALPHA_Z_MIN {
        return out(
            "alpha",
            format!("{alpha:?} with |z| = {:?}", z.norm()),
            "alpha >= 0.05, or |z| <= 0.5 or |z| >= 2 for smaller alpha",
        );
    }
    if beta.abs() > BETA_MAX {
        return out("beta", format!("{beta:?}"), "-150 <= beta <= 150");
    }
    if gamma > GAMMA_MAX {
        return out("gamma", format!("{gamma:?}"), "0 < gamma <= 100");
    }
    if j > DERIV_MAX {
        return out("j (derivative order)", format!("{j}"), "j <= 50");
    }
    Ok(())
}

/// The two-parameter Mittag-Leffler function `E_{α,β}(z) = Σ_{k≥0} z^k / Γ(αk + β)`.
///
/// Real α > 0, real β, complex z, within the f64 domain: α ≤ [`ALPHA_MAX`] (α < [`ALPHA_SMALL`]
/// only with |z| ≤ [`SMALL_ALPHA_Z_MAX`] or |z| ≥ [`SMALL_ALPHA_Z_MIN`]), |β| ≤ [`BETA_MAX`].
///
/// # Errors
/// [`Error::AlphaOutOfRange`] for α ≤ 0; [`Error::NotFinite`] for NaN/∞ inputs;
/// [`Error::OutOfDomain`] outside the f64 domain above; [`Error::NotRepresentable`] when the
/// value overflows or underflows f64 (|E| > f64::MAX or |E| < f64::MIN_POSITIVE); the errors
/// of [`crate::mp::ml`] (e.g. [`Error::PrecisionCap`]) where the value comes from the
/// arbitrary-precision path and that path cannot verify it within its budget.
///
/// # Accuracy
/// |E − Et| ≤ 100·κ·ε·|Et| on every accepted input, κ = max(1, |zE'/E|), checked against the
/// arbitrary-precision path by seeded differential tests over α ∈ (0, 10], β ∈ [−10, 30],
/// |z| ≤ 10⁴ (see `docs/accuracy.md` for the measured distribution). Where no f64 method is
/// certified (see [`ml_with_method`]) the value is the arbitrary-precision one at 20 verified
/// digits, rounded.
///
/// # Examples
/// ```
/// use num_complex::Complex64;
/// let e = fracosc_special::ml(1.0, 1.0, Complex64::new(1.0, 0.0)).expect("valid");
/// assert!((e.re - std::f64::consts::E).abs() < 1e-15);
/// ```
///
/// # References
/// Gorenflo, Kilbas, Mainardi, Rogosin, *Mittag-Leffler Functions* (2014), Eq. (4.1.1);
/// R. Garrappa, SIAM J. Numer. Anal. 53 (2015) 1350 (contour method);
/// R. B. Paris, *Asymptotics of the Prabhakar function* (2020) (asymptotic expansion).
pub fn ml(alpha: f64, beta: f64, z: Complex64) -> Result<Complex64, Error> {
    Ok(ml_with_method(alpha, beta, 1.0, 0, z)?.0)
}

/// The j-th derivative `E^{(j)}_{α,β}(z) = Σ_{k≥0} (k+j)!/k! z^k / Γ(αk + αj + β) = j! E^{j+1}_{α,αj+β}(z)`.
///
/// # Errors
/// As [`ml`]; also [`Error::OutOfDomain`] for j > [`DERIV_MAX`].
///
/// # Accuracy
/// As [`ml`]: ≤ 100·κ·ε·|E| with κ = max(1, |z E^{(j+1)}/E^{(j)}|).
///
/// # Examples
/// ```
/// use num_complex::Complex64;
/// // d/dz e^z = e^z
/// let d = fracosc_special::ml_deriv(1.0, 1.0, 1, Complex64::new(0.5, 0.0)).expect("valid");
/// assert!((d.re - 0.5f64.exp()).abs() < 1e-15);
/// ```
///
/// # References
/// Gorenflo et al. (2014), Eq. (4.2.3); Garrappa & Popolizio, J. Sci. Comput. 77 (2018) 129.
pub fn ml_deriv(alpha: f64, beta: f64, j: u32, z: Complex64) -> Result<Complex64, Error> {
    Ok(ml_with_method(alpha, beta, 1.0, j, z)?.0)
}

/// The Prabhakar (three-parameter Mittag-Leffler) function
/// `E^γ_{α,β}(z) = Σ_{k≥0} (γ)_k z^k / (k! Γ(αk + β))`.
///
/// # Errors
/// As [`ml`], plus [`Error::GammaOutOfRange`] for γ ≤ 0 or non-finite γ and
/// [`Error::OutOfDomain`] for γ > [`GAMMA_MAX`].
///
/// # Accuracy
/// As [`ml`].
///
/// # Examples
/// ```
/// use num_complex::Complex64;
/// // γ = 1 is the two-parameter function
/// let z = Complex64::new(-2.0, 0.5);
/// let a = fracosc_special::prabhakar(0.7, 1.2, 1.0, z).expect("valid");
/// let b = fracosc_special::ml(0.7, 1.2, z).expect("valid");
/// assert!((a - b).norm() < 1e-14);
/// ```
///
/// # References
/// T. R. Prabhakar, Yokohama Math. J. 19 (1971) 7; Garra & Garrappa, CNSNS 56 (2018) 314.
pub fn prabhakar(alpha: f64, beta: f64, gamma: f64, z: Complex64) -> Result<Complex64, Error> {
    Ok(ml_with_method(alpha, beta, gamma, 0, z)?.0)
}

/// The j-th derivative of the Prabhakar function,
/// `d^j/dz^j E^γ_{α,β}(z) = (γ)_j E^{γ+j}_{α,β+jα}(z)`.
///
/// # Errors
/// As [`prabhakar`] and [`ml_deriv`].
///
/// # Accuracy
/// As [`ml`].
///
/// # Examples
/// ```
/// use num_complex::Complex64;
/// let z = Complex64::new(-0.3, 0.0);
/// let a = fracosc_special::prabhakar_deriv(0.5, 1.0, 1.0, 2, z).expect("valid");
/// let b = fracosc_special::ml_deriv(0.5, 1.0, 2, z).expect("valid");
/// assert!((a - b).norm() < 1e-14);
/// ```
///
/// # References
/// Garra & Garrappa, CNSNS 56 (2018) 314, Eq. (2.6).
pub fn prabhakar_deriv(
    alpha: f64,
    beta: f64,
    gamma: f64,
    j: u32,
    z: Complex64,
) -> Result<Complex64, Error> {
    Ok(ml_with_method(alpha, beta, gamma, j, z)?.0)
}

/// [`prabhakar_deriv`] together with the method that produced the value.
///
/// The methods, per point: the power series wherever its rounding-and-truncation bound is
/// below 90·κ·ε·|E|; the asymptotic expansion where its truncation and Stokes estimates are
/// below ε|E|/2; the parabolic contour only in its certified region (γ = 1, j = 0,
/// 0.2 ≤ α ≤ 2, −1 ≤ β ≤ 3); everywhere else the arbitrary-precision path at 20 verified
/// digits, rounded ([`Method::Mp`]).
///
/// # Errors
/// As [`prabhakar_deriv`].
///
/// # Accuracy
/// As [`ml`].
///
/// # Examples
/// ```
/// use fracosc_special::{Method, ml_with_method};
/// use num_complex::Complex64;
/// let (v, m) = ml_with_method(0.5, 1.0, 1.0, 0, Complex64::new(0.25, 0.0)).expect("valid");
/// assert_eq!(m, Method::Series);
/// assert!(v.re > 1.0);
/// ```
///
/// # References
/// As [`ml`].
pub fn ml_with_method(
    alpha: f64,
    beta: f64,
    gamma: f64,
    j: u32,
    z: Complex64,
) -> Result<(Complex64, Method), Error> {
    check_params(alpha, beta, gamma, j, z)?;
    let real = z.im == 0.0;
    let (v, m) = match eval(alpha, beta, gamma, j, z) {
        Some((v, m)) => {
            let mut pre = 1.0;
            for i in 0..j {
                pre *= gamma + f64::from(i);
            }
            (scale(v, pre, real), m)
        }
        None => (
            crate::mp::f64_fallback(alpha, beta, gamma, j, z, FALLBACK_DIGITS)?,
            Method::Mp,
        ),
    };
    let n = v.norm();
    if !(v.re.is_finite() && v.im.is_finite() && n.is_finite())
        || (z != Complex64::new(0.0, 0.0) && n < f64::MIN_POSITIVE)
    {
        return Err(Error::NotRepresentable {
            what: "the f64 mittag-leffler function (use the arbitrary-precision path)",
            z: format!("{z}"),
        });
    }
    Ok((v, m))
}

/// Multiplies without turning `inf * 0` into NaN.
fn scale(v: Complex64, pre: f64, real: bool) -> Complex64 {
    let f = |x: f64| if x == 0.0 { 0.0 } else { x * pre };
    let r = Complex64::new(f(v.re), f(v.im));
    if real { Complex64::new(r.re, 0.0) } else { r }
}

/// The dispatcher: E^γ_{α,β}(z) for validated arguments with the certified f64 method that
/// produced it, or `None` when no f64 method is certified at this point.
///
/// The j-th derivative's parameters `β + jα`, `γ + j` are formed here so that the combinations
/// the methods need (`β + jα − α(γ + j) = β − αγ`, `α(k + j) + β`) are rounded once.
pub(crate) fn eval(
    alpha: f64,
    beta0: f64,
    gamma0: f64,
    j: u32,
    z: Complex64,
) -> Option<(Complex64, Method)> {
    let jf = f64::from(j);
    let beta = jf.mul_add(alpha, beta0);
    let gamma = gamma0 + jf;
    let x0 = (-alpha).mul_add(gamma0, beta0);
    let real = z.im == 0.0;
    let fin = |v: Complex64| if real { Complex64::new(v.re, 0.0) } else { v };
    let az = z.norm();
    if az == 0.0 {
        return Some((Complex64::new(rgamma_unchecked(beta), 0.0), Method::Zero));
    }
    let certified = gamma0 == 1.0
        && j == 0
        && (CERT_ALPHA.0..=CERT_ALPHA.1).contains(&alpha)
        && (CERT_BETA.0..=CERT_BETA.1).contains(&beta);
    let lr = az.ln() / alpha; // ln R
    let r = lr.exp();
    let th = z.arg() / alpha;
    // Near the positive axis the series does not cancel (Σ|t_k| ≈ e^R, |E| ≈ e^{R cos(θ/α)}).
    let positive = th.abs() < 0.5 * PI && r * (1.0 - th.cos()) <= 0.5 && r <= 30.0;
    let mut hint = None;
    let mut tried = false;
    if az <= 1.0 || (!certified && r <= SERIES_R_MAX) {
        tried = true;
        match series(alpha, beta0, gamma, jf, z) {
            Ok(v) => return Some((fin(v), Method::Series)),
            Err(h) => hint = h,
        }
    }
    let exact = alpha == 1.0 && beta == beta.floor() && gamma == gamma.floor();
    // the roots and exponential terms of a rejected expansion serve the contour's residues
    let mut known = None;
    if r > 12.0 || exact {
        let ex = Exps::new(alpha, beta, gamma, x0, z, exact);
        if let Some(a) = asymptotic(alpha, beta, gamma, x0, z, &ex) {
            return Some((fin(a.0), Method::Asymptotic));
        }
        if !exact {
            known = Some(ex);
        }
    }
    if !tried && positive {
        if let Ok(v) = series(alpha, beta0, gamma, jf, z) {
            return Some((fin(v), Method::Series));
        }
    }
    if certified {
        if let Some(v) = contour(alpha, beta, gamma, x0, z, hint, known) {
            return Some((fin(v), Method::Contour));
        }
    }
    None
}

/// Largest number of terms the f64 series sums before giving up.
const SERIES_TERMS: usize = 2000;
/// The f64 series is accepted when its (first-order, worst-case) rounding-and-truncation bound
/// is at most this many κ·ε·|E|, just inside the contract's 100.
const SERIES_TOL: f64 = 90.0;

/// Power series `Σ_k (γ)_k z^k / (k! Γ(α(k+j) + β₀))` with a first-order bound on its error.
///
/// The bound adds, per term: the rounding of z^k (repeated products, ≤ 1.2ε each), of
/// (γ)_k/k! (≤ 1.5ε per step) and of 1/Γ (≤ 8ε, `allowance::GAMMA`), the effect of rounding the argument
/// x = α(k+j)+β₀ once (|δx| ≤ ε|x|/2 times |d(1/Γ)/dx|), and ε|S_k| per addition; the tail is
/// bounded by a geometric series, valid once x > 0 (Γ(x)/Γ(x+α) is decreasing there and
/// (γ+k)/(k+1) ≤ max(1, its current value)). Accepted when the bound is at most
/// `SERIES_TOL`·κ·ε·|S| with κ a lower estimate of |zS'/S| (from Σ k t_k); otherwise
/// `Err(Some(hint))` with the magnitude of the sum for the other methods, or `Err(None)` when
/// the series did not converge within `SERIES_TERMS` terms or overflowed.
fn series(
    alpha: f64,
    beta0: f64,
    gamma: f64,
    jf: f64,
    z: Complex64,
) -> Result<Complex64, Option<f64>> {
    let az = z.norm();
    let x_first = alpha.mul_add(jf, beta0);
    let rg0 = rgamma_unchecked(x_first);
    let mut s = Complex64::new(rg0, 0.0);
    let mut d = Complex64::new(0.0, 0.0); // Σ k t_k = z S'(z)
    let mut err = term_err(0.0, x_first, rg0, 1.0);
    let mut err_d = 0.0;
    let mut abs = rg0.abs();
    let mut c = 1.0; // (γ)_k / k!
    let mut zp = Complex64::new(1.0, 0.0);
    let mut x_prev = x_first;
    let mut rg_prev = rg0;
    for k in 1..SERIES_TERMS {
        let kf = k as f64;
        c *= (gamma + kf - 1.0) / kf;
        zp *= z;
        let x = alpha.mul_add(kf + jf, beta0);
        let m = zp.norm() * c; // |z^k| (γ)_k/k!
        if !m.is_finite() {
            return Err(None);
        }
        let rg = rgamma_unchecked(x);
        let (t, tn) = if rg == 0.0 && x > 0.0 {
            // 1/Γ(x) below the f64 range: the term's size in the log domain
            let lt = m.ln() - crate::gamma::lgamma_pos(x);
            if lt > -700.0 {
                return Err(None);
            }
            (Complex64::new(0.0, 0.0), lt.exp())
        } else {
            (zp * (c * rg), m * rg.abs())
        };
        if !(t.re.is_finite() && t.im.is_finite()) {
            return Err(None);
        }
        s += t;
        d += t * kf;
        abs += tn;
        // a term dropped in the log domain counts fully as error
        let te = term_err(kf, x, rg, m) + if t.re == 0.0 && t.im == 0.0 { tn } else { 0.0 };
        err += te + EPS * (s.re.abs() + s.im.abs());
        err_d += kf * te + EPS * (d.re.abs() + d.im.abs());
        if x_prev > 0.0 && x > 0.0 {
            // ratio bound for every later term
            let cr = ((gamma + kf) / (kf + 1.0)).max(1.0);
            // Γ(x_prev)/Γ(x) = (1/Γ(x)) / (1/Γ(x_prev))
            let ratio = if rg > 1e-300 && rg_prev > 1e-300 {
                rg / rg_prev
            } else {
                (crate::gamma::lgamma_pos(x_prev) - crate::gamma::lgamma_pos(x)).exp()
            };
            let q = az * cr * ratio * (1.0 + 1e-12);
            if q < 1.0 {
                let tail = tn * q / (1.0 - q);
                if tail <= 0.01 * EPS * s.norm() || (tail == 0.0 && s.norm() == 0.0) {
                    let sn = s.norm();
                    let bound = err + tail * (1.0 + 2.0 * EPS);
                    let tail_d = tail * (kf + 1.0 + 1.0 / (1.0 - q));
                    let kap = ((d.norm() - 2.0 * err_d - tail_d) / sn).max(1.0);
                    let ok = (sn > 0.0 && bound <= SERIES_TOL * kap * EPS * sn)
                        || (sn == 0.0 && bound == 0.0);
                    return if ok {
                        Ok(s)
                    } else {
                        Err(Some(sn.max(abs * EPS)))
                    };
                }
            }
        }
        x_prev = x;
        rg_prev = rg;
    }
    Err(None)
}

/// Absolute error bound of one series term of magnitude factor `m` = |z^k (γ)_k/k!| with
/// 1/Γ(x) = `rg`: the roundings of z^k, (γ)_k/k! and 1/Γ, and the once-rounded argument x.
fn term_err(kf: f64, x: f64, rg: f64, m: f64) -> f64 {
    let own = (2.7f64.mul_add(kf, 9.0)) * EPS * rg.abs();
    // |d(1/Γ)/dx| · ε|x|/2
    let arg = if x >= 0.5 {
        // |ψ(x)| ≤ 2 + ln x ≤ 2 + 0.74 √x
        rg.abs() * 0.74f64.mul_add(x.sqrt(), 2.0)
    } else {
        // 1/Γ(x) = sin(πx) Γ(1−x)/π: |derivative| ≤ Γ(1−x)(1 + |ψ(1−x)|/π)
        let y = 1.0 - x;
        crate::gamma::gamma_unchecked(y) * (1.0 + 0.74f64.mul_add(y.sqrt(), 2.0) / PI)
    };
    m * (own + 0.5 * EPS * x.abs() * arg)
}

/// Principal-sheet solutions of s^α = z: s_m = |z|^{1/α} e^{i(θ+2πm)/α}, |θ+2πm| < απ.
/// With `closed`, the boundary |θ+2πm| = απ is included. Each root comes with its m.
fn roots_m(alpha: f64, z: Complex64, closed: bool) -> Vec<(Complex64, i64)> {
    let theta = z.arg();
    let r = (z.norm().ln() / alpha).exp();
    let lo = ((-alpha * PI - theta) / (2.0 * PI)).ceil() as i64;
    let hi = ((alpha * PI - theta) / (2.0 * PI)).floor() as i64;
    let mut v = Vec::new();
    for m in lo..=hi {
        let phi = theta + 2.0 * PI * m as f64;
        // closed: the half-open interval (−απ, απ], so a root on the cut is counted once
        let inside = if closed {
            -alpha * PI < phi && phi <= alpha * PI
        } else {
            phi.abs() < alpha * PI
        };
        if inside {
            // from_polar(∞, 0) would give ∞·0 = NaN in the imaginary part.
            let arg = phi / alpha;
            let (sn, cs) = arg.sin_cos();
            let im = if sn == 0.0 { 0.0 } else { r * sn };
            v.push((Complex64::new(r * cs, im), m));
        }
    }
    v
}

/// `exp(l)` returning ±∞ components (never NaN) on overflow.
pub(crate) fn exp_safe(l: Complex64) -> Complex64 {
    if l.re <= 709.0 {
        return l.exp();
    }
    let (s, c) = l.im.sin_cos();
    let inf = |x: f64| {
        if x == 0.0 {
            0.0
        } else {
            f64::INFINITY.copysign(x)
        }
    };
    if l.im == 0.0 {
        return Complex64::new(f64::INFINITY, 0.0);
    }
    Complex64::new(inf(c), inf(s))
}

/// Taylor coefficients f_n, n < len, of F(w) = α^{−γ} (1+w)^{αγ−β} [w/((1+w)^α − 1)]^γ · α^γ.
/// Returned already multiplied by α^{−γ}.
fn exp_coeffs(alpha: f64, x0: f64, gamma: f64, len: usize) -> Vec<f64> {
    // h(w) = ((1+w)^α − 1)/(α w) = Σ binom(α, n+1)/α w^n, h_0 = 1.
    let mut h = vec![0.0; len];
    let mut b = alpha; // binom(α, 1)
    for (n, hn) in h.iter_mut().enumerate() {
        *hn = b / alpha;
        let nf = (n + 1) as f64;
        b *= (alpha - nf) / (nf + 1.0);
    }
    // P = h^{−γ} (Miller's recurrence).
    let c = -gamma;
    let mut p = vec![0.0; len];
    p[0] = 1.0;
    for n in 1..len {
        let mut acc = 0.0;
        for k in 1..=n {
            acc += ((c + 1.0) * k as f64 - n as f64) * h[k] * p[n - k];
        }
        p[n] = acc / n as f64;
    }
    // B = (1+w)^{αγ−β}
    let e = -x0; // αγ − β
    let mut bb = vec![0.0; len];
    bb[0] = 1.0;
    for n in 1..len {
        bb[n] = bb[n - 1] * (e - (n - 1) as f64) / n as f64;
    }
    let ag = alpha.powf(-gamma);
    (0..len)
        .map(|n| ag * (0..=n).map(|k| bb[k] * p[n - k]).sum::<f64>())
        .collect()
}

/// The exponential contribution of root s: e^s s^{γ−β} Σ_n f_n s^{−n}/Γ(γ−n), with a
/// truncation error estimate (0 when exact: integer γ).
///
/// With `lo`, s is the double-double s + lo and e^s is formed as e^{s} e^{lo + (γ−β) ln s}.
fn exp_part(
    alpha: f64,
    beta: f64,
    gamma: f64,
    x0: f64,
    s: Complex64,
    lo: Option<Complex64>,
) -> (Complex64, f64) {
    // far left of the axis (including |s| beyond the f64 range): e^{Re s}|s|^{γ−β} < e^{−500}
    if s.re < -1000.0 && (gamma - beta).abs() * s.norm().ln().min(1e300) < -0.5 * s.re {
        return (Complex64::new(0.0, 0.0), 0.0);
    }
    let ls = s.ln();
    let lead = s + ls * (gamma - beta);
    let scale = match lo {
        Some(lo) if s.re <= 700.0 && ((gamma - beta) * ls.re).abs() <= 300.0 => {
            exp_safe(s) * (ls * (gamma - beta) + lo).exp()
        }
        _ => exp_safe(lead),
    };
    if gamma == 1.0 {
        let v = scale / alpha;
        return (v, 0.0);
    }
    let int_gamma = gamma == gamma.floor() && gamma <= 40.0;
    let len = if int_gamma {
        gamma as usize
    } else {
        (s.norm().floor() as usize).clamp(2, 40)
    };
    let f = exp_coeffs(alpha, x0, gamma, len);
    let sinv = 1.0 / s;
    let mut sum = Complex64::new(0.0, 0.0);
    let mut sp = Complex64::new(1.0, 0.0);
    let mut last = f64::INFINITY;
    let mut err = 0.0;
    for (n, fnn) in f.iter().enumerate() {
        let t = sp * (fnn * rgamma_unchecked(gamma - n as f64));
        let tn = t.norm();
        if !int_gamma && n > 1 && tn > last {
            err = last;
            break;
        }
        sum += t;
        if !int_gamma {
            last = tn;
            err = tn;
        }
        sp *= sinv;
    }
    let v = if scale.re.is_infinite() || scale.im.is_infinite() {
        exp_safe(lead + sum.ln())
    } else {
        scale * sum
    };
    let ve = scale.norm() * err;
    (v, if ve.is_finite() { ve } else { 0.0 })
}

/// The parts of an asymptotic term that depend only on its argument x = β − αγ − αk.
#[derive(Debug, Clone, Copy, Default)]
struct AsyTerm {
    /// 1/Γ(x).
    rg: f64,
    /// A smooth envelope of |1/Γ(x)| (1/Γ near its poles would fake a minimum).
    env: f64,
    /// A bound on |d(1/Γ)/dx| for the rounding of the argument.
    d_rg: f64,
}

thread_local! {
    static ASY_TERMS: RefCell<memo::Table<AsyTerm>> = RefCell::new(memo::Table::new());
}

/// [`AsyTerm`] at x, through the thread's memo (the same for every point of a batch).
fn asy_term(x: f64) -> AsyTerm {
    memo::get(&ASY_TERMS, x, |x| {
        let rg = rgamma_unchecked(x);
        let env = if x > 0.5 {
            rg.abs()
        } else {
            (lgamma_abs(1.0 - x) - PI.ln()).exp()
        };
        // rounding: the term's own (z^{−k}, (γ)_k/k!, 1/Γ) and that of its argument x, formed
        // with two roundings from β − αγ (|δx| ≤ ε(|x| + |x0|)/2)
        let d_rg = if x > 0.5 {
            env * 0.74f64.mul_add(x.sqrt(), 2.0)
        } else {
            env * (PI + 0.74f64.mul_add((1.0 - x).sqrt(), 2.0))
        };
        AsyTerm { rg, env, d_rg }
    })
}

/// The principal-sheet roots s_m of s^α = z (with their sheet index m) and their
/// exponential terms e^{s} s^{γ−β} Σ … with truncation estimates ([`exp_part`]).
struct Exps {
    rs: Vec<(Complex64, i64)>,
    xs: Vec<(Complex64, f64)>,
}

impl Exps {
    /// The roots of [`roots_m`] (`closed` as there) and their terms.
    fn new(alpha: f64, beta: f64, gamma: f64, x0: f64, z: Complex64, closed: bool) -> Exps {
        let rs = roots_m(alpha, z, closed);
        let xs = rs
            .iter()
            .map(|&(s, _)| exp_part(alpha, beta, gamma, x0, s, None))
            .collect();
        Exps { rs, xs }
    }
}

/// Asymptotic expansion for large |z|; `None` unless its error estimate is below ε|E|.
fn asymptotic(
    alpha: f64,
    beta: f64,
    gamma: f64,
    x0: f64,
    z: Complex64,
    ex: &Exps,
) -> Option<(Complex64, Method)> {
    let az = z.norm();
    let r = (az.ln() / alpha).exp();
    // α = 1 with integer β, γ: a rational transform, the expansion is exact (finite).
    let exact = alpha == 1.0 && beta == beta.floor() && gamma == gamma.floor();
    let (rs, xs) = (&ex.rs, &ex.xs);
    let mut v = Complex64::new(0.0, 0.0);
    let mut err = 0.0;
    for &(x, e) in xs {
        v += x;
        err += e;
    }
    if v.re.is_infinite() || v.im.is_infinite() {
        return Some((v, Method::Asymptotic));
    }
    // Algebraic part (−z)^{−γ} Σ_k (γ)_k/k! z^{−k}/Γ(β − αγ − αk).
    let mz = -z;
    let pre = if gamma == 1.0 {
        1.0 / mz
    } else {
        (mz.ln() * (-gamma)).exp()
    };
    // The Stokes-ambiguous exponentials are O(e^{−R} R^{γ−β}).
    let stokes = if exact || r.is_infinite() {
        0.0
    } else {
        (-r + (gamma - beta) * r.ln()).exp() * alpha.powf(-gamma) * 2.0
    };
    // Cheap rejection before summing: the result is at least about the leading terms.
    if !exact {
        let mut lead = v.norm();
        let pre_n = pre.norm();
        let mut c = 1.0;
        for k in 0..3 {
            let kf = f64::from(k);
            if k > 0 {
                c *= (gamma + kf - 1.0) / kf;
            }
            // |z|^{−k}, with pow(x, −0) = 1 exactly
            let azk = if k == 0 { 1.0 } else { az.powf(-kf) };
            let t = c * rgamma_unchecked((-alpha).mul_add(kf, x0)).abs() * azk;
            lead = lead.max(t * pre_n);
        }
        if stokes > 0.5 * EPS * lead {
            return None;
        }
    }
    let zi = 1.0 / z;
    let mut c = 1.0;
    let mut zp = Complex64::new(1.0, 0.0);
    let mut a = Complex64::new(0.0, 0.0);
    let mut last = f64::INFINITY;
    let mut trunc = 0.0;
    let mut terminated = false;
    let mut zero_run = 0;
    let mut round = 0.0;
    for k in 0..200 {
        let kf = f64::from(k);
        if k > 0 {
            c *= (gamma + kf - 1.0) / kf;
            zp *= zi;
        }
        let x = (-alpha).mul_add(kf, x0);
        let AsyTerm { rg, env, d_rg } = asy_term(x);
        let t = zp * (c * rg);
        let zpn = zp.norm();
        let tn = zpn * c.abs() * env;
        let dx = if exact {
            0.0
        } else {
            0.5 * EPS * (x.abs() + x0.abs())
        };
        round += zpn * c.abs() * (2.7f64.mul_add(kf, 12.0) * EPS * rg.abs() + d_rg * dx);
        if rg == 0.0 {
            zero_run += 1;
            if exact && zero_run > 0 && x <= 0.0 {
                terminated = true;
                break;
            }
            continue;
        }
        zero_run = 0;
        if tn > last && k > 2 {
            trunc = last;
            break;
        }
        a += t;
        last = tn;
        // |a| ≤ |Re a| + |Im a|: the norm is needed only when that bound admits the test
        if tn <= 0.01 * EPS * (a.re.abs() + a.im.abs()) && tn <= 0.01 * EPS * a.norm() {
            trunc = tn;
            terminated = true;
            break;
        }
    }
    if !terminated && trunc == 0.0 {
        return None;
    }
    let round = round * pre.norm();
    let a = pre * a;
    let total = v + a;
    if round > 0.25 * SERIES_TOL * EPS * total.norm() {
        return None;
    }
    if exact && v.norm() + a.norm() > 8.0 * total.norm() {
        // exact but cancelling (small |z|): leave it to the other methods
        return None;
    }
    let e = err + trunc * pre.norm() + stokes;
    let tn = total.norm();
    if e > 0.5 * EPS * tn {
        return None;
    }
    // s rounded to f64 moves e^s by about ε|s|: where that is above the rounding level of the
    // result (large κ ≈ |s|/α), the root again in double-double
    if xs
        .iter()
        .zip(rs)
        .any(|((x, _), (s, _))| s.norm() * x.norm() > 2.0 * tn)
    {
        let mut v2 = Complex64::new(0.0, 0.0);
        for (&(x, _), &(s, m)) in xs.iter().zip(rs) {
            v2 += if s.norm() * x.norm() > 2.0 * tn {
                match crate::dd::root(alpha, z.re, z.im, m) {
                    Some((re, im)) => {
                        let hi = Complex64::new(re.hi, im.hi);
                        let lo = Complex64::new(re.lo, im.lo);
                        exp_part(alpha, beta, gamma, x0, hi, Some(lo)).0
                    }
                    None => x,
                }
            } else {
                x
            };
        }
        let total2 = v2 + a;
        if total2.re.is_finite() && total2.im.is_finite() {
            return Some((total2, Method::Asymptotic));
        }
    }
    Some((total, Method::Asymptotic))
}

/// Trapezoidal rule on the parabola s(u) = μ(1+iu)²; `None` when no parameters reach the
/// rounding level.
fn contour(
    alpha: f64,
    beta: f64,
    gamma: f64,
    x0: f64,
    z: Complex64,
    hint: Option<f64>,
    known: Option<Exps>,
) -> Option<Complex64> {
    let int_gamma = gamma == gamma.floor() && gamma <= 40.0;
    let ex = known.unwrap_or_else(|| Exps::new(alpha, beta, gamma, x0, z, false));
    let rs: Vec<Complex64> = ex.rs.iter().map(|&(s, _)| s).collect();
    // Residues (exact for integer γ) and the scale of the result.
    let res: Vec<Complex64> = if int_gamma {
        ex.xs.iter().map(|&(x, _)| x).collect()
    } else {
        Vec::new()
    };
    if res.iter().any(|v| !(v.re.is_finite() && v.im.is_finite())) {
        let mut t = Complex64::new(0.0, 0.0);
        for v in &res {
            t += v;
        }
        return Some(t);
    }
    let az = z.norm();
    let lead_alg = {
        let g0 = rgamma_unchecked(x0).abs();
        let g1 = rgamma_unchecked(x0 - alpha).abs() * gamma / az;
        az.powf(-gamma) * g0.max(g1)
    };
    let mut scale = lead_alg.max(rgamma_unchecked(beta).abs().min(1.0) * 0.5 / (1.0 + az));
    for v in &res {
        scale = scale.max(v.norm());
    }
    if !int_gamma {
        for &s in &rs {
            scale = scale.max((s.re + (gamma - beta) * s.norm().ln()).exp() * alpha.powf(-gamma));
        }
    }
    // a summed (cancelling) series knows the size of the result better
    let scale = hint.unwrap_or(scale).max(1e-300);
    let lt = (1e-16f64).ln() + scale.ln(); // log of the absolute target
    let big_l = -lt;

    // For γ = 1, subtract the first K algebraic terms analytically:
    // s^{α−β}/(s^α−z) = −Σ_{k=1}^{K} s^{αk−β}/z^k + s^{α−β}/(s^α−z) (s^α/z)^K.
    let ksub: i32 = if gamma != 1.0 || az < 2.0 {
        0
    } else if az < 20.0 {
        1
    } else {
        2
    };
    let p0 = alpha.mul_add(f64::from(ksub), -x0); // power of s at s → 0
    // (cost, (μ and h grid indices), h, n)
    let mut best: Option<(f64, (i32, i32), f64, usize)> = None;
    let mut second: Option<(f64, (i32, i32), f64, usize)> = None;
    // Candidate μ on the grid 2^{i/MU_STEPS} (the points of a batch share node tables, see
    // `contour_sum`), each grid point once: μ ∈ {1/4, 1/2, 1, 3/2, 2, 3, 4, 5} rounded to
    // the grid, and per root s_m with Re √s_m = q > 0, μ = (q/(1 ± c))² for c in
    // C_PLUS / C_MINUS (the singularity at a chosen distance inside or outside).
    let mut grid: Vec<i32> = MU_FIXED.to_vec();
    // Re √s_m, so that Re √(s_m/μ) = Re √s_m / √μ for every candidate μ > 0
    let sq: Vec<f64> = rs
        .iter()
        .map(|s| (0.5 * (s.norm() + s.re)).max(0.0).sqrt())
        .collect();
    for &q in &sq {
        if !(q > 0.0 && q.is_finite()) {
            continue;
        }
        let l2q = 2.0 * q.log2();
        for l2c in MU_ROOT_LOG2 {
            grid.push(((l2q - l2c) * MU_STEPS).round().clamp(-2000.0, 2000.0) as i32);
        }
    }
    grid.sort_unstable();
    grid.dedup();
    // the per-root magnitude of each singularity, the same for every μ
    let mags: Vec<f64> = if int_gamma {
        // a pole of order γ: the trapezoidal error carries (2π/h)^{γ−1}/(γ−1)!
        let lg_gamma = lgamma_abs(gamma);
        res.iter()
            .map(|r| r.norm().max(1e-300).ln() + (gamma - 1.0) * 3.7 - lg_gamma)
            .collect()
    } else {
        rs.iter().map(|s| s.re).collect()
    };
    let laz = az.ln();
    let mut sing_mag: Vec<(f64, f64)> = Vec::with_capacity(rs.len());
    for &imu in &grid {
        let lmu = f64::from(imu) * (std::f64::consts::LN_2 / MU_STEPS);
        let mu = (f64::from(imu) / MU_STEPS).exp2();
        if !(mu.is_finite() && mu > 0.0) {
            continue;
        }
        // singularities in the u-plane: y_m = 1 − Re sqrt(s_m/μ)
        let mut ok = true;
        let mut y_in = 1.0f64; // nearest inside (0 < y < 1)
        let mut y_out = f64::INFINITY; // nearest outside (y < 0), as |y|
        sing_mag.clear();
        let smu = mu.sqrt();
        for (i, &q) in sq.iter().enumerate() {
            let y = 1.0 - q / smu;
            if !int_gamma && y <= 0.15 {
                ok = false;
            }
            if y.abs() < 0.05 {
                ok = false;
            }
            if y > 0.0 {
                y_in = y_in.min(y);
            } else {
                y_out = y_out.min(-y);
            }
            sing_mag.push((y.abs(), mags[i]));
        }
        if !ok {
            continue;
        }
        // step: the largest h meeting each strip's discretization bound
        // (trapezoidal error ~ max over the strip of |integrand| e^{−2π·width/h})
        let mut h = f64::INFINITY;
        // toward the branch point s = 0 (u = i), integrand ~ s^{p0}: width 1 − δ
        let mut hb = 0.0f64;
        let d_in = 1.0 - y_in;
        let ln_d_in = if p0 < 0.0 { d_in.ln() } else { 0.0 };
        for (d0, ln_d0) in BRANCH_D {
            let (d, ln_d) = if d0 >= d_in {
                (d0, ln_d0)
            } else {
                (d_in, ln_d_in)
            };
            if d >= 1.0 {
                continue;
            }
            let sing = if p0 < 0.0 {
                // p0 · ln(max(μ d², 1e-300))
                p0 * 2.0f64.mul_add(ln_d, lmu).max(LN_TINY)
            } else {
                0.0
            };
            let den = mu * d * d + sing - lt;
            if den > 0.0 {
                hb = hb.max(2.0 * PI * (1.0 - d) / den);
            }
        }
        h = h.min(hb);
        // away from the cut: width b, growth e^{μ(1+b)²}; best b = sqrt(1 + L/μ)
        let b = (1.0 + big_l / mu).sqrt().min(y_out);
        h = h.min(2.0 * PI * b / (mu * (1.0 + b).powi(2) - lt));
        for &(y, mag) in &sing_mag {
            if mag - lt > 0.0 {
                h = h.min(2.0 * PI * y / (mag - lt));
            }
        }
        if !(h.is_finite() && h > 1e-4) {
            continue;
        }
        // h rounded down to the grid 2^{j/H_STEPS} (a smaller step only lowers the
        // discretization error)
        let ih = ((h.log2() * H_STEPS).floor() as i32).max(-240); // h > 1e-4: ≥ −213
        let h = (f64::from(ih) / H_STEPS).exp2();
        // The cost is at least the node count with ln|G(μ)μ| ≥ 0 and no amplification: skip
        // the candidate when that cannot beat the one it would have to beat (the best, or for
        // non-integer γ, which needs a confirming second contour, the second best).
        let rival = if int_gamma { best } else { second };
        let n_low = ((1.0 + (big_l + 3.0) / mu).sqrt() / h).ceil() + 1.0;
        if rival.is_some_and(|b| n_low >= b.0) {
            continue;
        }
        // F(μ) size for the roundoff estimate
        let base = Complex64::new(1.0, 0.0) - z * (-alpha * lmu).exp();
        let lg = -beta * lmu - 0.5 * gamma * base.norm_sqr().ln()
            + f64::from(ksub) * (alpha * lmu - laz);
        let amp = (mu + lg).exp() * smu / scale;
        if !amp.is_finite() || amp > AMP_MAX {
            continue;
        }
        // truncation
        let u2 = 1.0 + (big_l + 3.0 + (lg + lmu).max(0.0)) / mu;
        let n = (u2.sqrt() / h).ceil() as usize + 1;
        let cost = n as f64 * (1.0 + AMP_WEIGHT * amp);
        if best.is_none_or(|b| cost < b.0) {
            second = best;
            best = Some((cost, (imu, ih), h, n));
        } else if second.is_none_or(|b| cost < b.0) {
            second = Some((cost, (imu, ih), h, n));
        }
    }
    let (_, key, _, n) = best?;
    if n > 2000 {
        return None;
    }
    let mut v = contour_sum(alpha, beta, gamma, z, &rs, &res, key, n, ksub);
    if !int_gamma {
        // The cut segments [0, s_m] make the error model less reliable: confirm with a
        // second contour (another μ), and leave disagreements to the arbitrary-precision path.
        let (_, key2, _, n2) = second?;
        let v2 = contour_sum(alpha, beta, gamma, z, &rs, &res, key2, n2, ksub);
        if (v - v2).norm() > 4.0 * EPS * v.norm() {
            return None;
        }
    }
    let mut zk = Complex64::new(1.0, 0.0);
    for k in 1..=ksub {
        zk /= z;
        v -= zk * rgamma_unchecked(beta - alpha * f64::from(k));
    }
    Some(v)
}

/// Node quantities of the parabola s(u) = μ(1+iu)² at u_k = k h, k = 0, 1, …:
/// s^{−α} and e^s s^{−β} (1+iu); at −u they are the conjugates.
type Node = (Complex64, Complex64);

/// Key of a node table: α, β (bits) and the grid indices of μ and h.
type NodeKey = (u64, u64, i32, i32);

thread_local! {
    /// The node tables of this thread, with their total length.
    static NODES: RefCell<(std::collections::HashMap<NodeKey, Vec<Node>>, usize)> =
        RefCell::new((std::collections::HashMap::new(), 0));
}

/// Appends the nodes k = `nodes.len()` ..= n of the parabola with grid indices `key`.
fn extend_nodes(nodes: &mut Vec<Node>, alpha: f64, beta: f64, key: (i32, i32), n: usize) {
    let mu = (f64::from(key.0) / MU_STEPS).exp2();
    let h = (f64::from(key.1) / H_STEPS).exp2();
    // ln s = ln μ + ln(1+u²) + 2i·atan(u) on s = μ(1+iu)²
    let lmu = f64::from(key.0) * (std::f64::consts::LN_2 / MU_STEPS);
    for k in nodes.len()..=n {
        let u = k as f64 * h;
        let w = Complex64::new(1.0, u);
        let lr = lmu + (u * u).ln_1p();
        let th = 2.0 * u.atan();
        let (sn, cs) = (-alpha * th).sin_cos();
        let ma = (-alpha * lr).exp();
        let sa = Complex64::new(ma * cs, ma * sn);
        let (sn, cs) = (2.0 * mu * u - beta * th).sin_cos();
        let mb = (mu * (1.0 - u * u) - beta * lr).exp();
        nodes.push((sa, Complex64::new(mb * cs, mb * sn) * w));
    }
}

/// The trapezoidal sum on the parabola with grid indices `key` = (i, j), μ = 2^{i/8},
/// h = 2^{j/16}, over the nodes |k| ≤ n, plus the residues of the poles outside it.
///
/// The node quantities depend on α, β, μ, h only, not on z: they come from the thread's
/// node tables, computed once per batch (the same values as computing them again).
#[allow(clippy::too_many_arguments)]
fn contour_sum(
    alpha: f64,
    beta: f64,
    gamma: f64,
    z: Complex64,
    rs: &[Complex64],
    res: &[Complex64],
    key: (i32, i32),
    n: usize,
    ksub: i32,
) -> Complex64 {
    let int_gamma = gamma == gamma.floor() && gamma <= 40.0;
    let real = z.im == 0.0;
    let one = Complex64::new(1.0, 0.0);
    let mu = (f64::from(key.0) / MU_STEPS).exp2();
    let h = (f64::from(key.1) / H_STEPS).exp2();
    let integrand = |sa: Complex64, we: Complex64| -> Complex64 {
        let w = z * sa;
        let base = one - w;
        let pw = if gamma == 1.0 {
            if ksub == 0 {
                1.0 / base
            } else {
                // (s^α/z)^K / (1 − z s^{−α}) with one division
                1.0 / (w.powi(ksub) * base)
            }
        } else if int_gamma {
            1.0 / base.powi(gamma as i32)
        } else {
            (base.ln() * (-gamma)).exp()
        };
        we * pw
    };
    let sum_nodes = |nodes: &[Node]| -> Complex64 {
        let (sa0, we0) = nodes[0];
        let mut sum = integrand(sa0, we0);
        if real {
            let mut acc = 0.0;
            for &(sa, we) in &nodes[1..=n] {
                acc += integrand(sa, we).re;
            }
            Complex64::new(sum.re + 2.0 * acc, 0.0)
        } else {
            for &(sa, we) in &nodes[1..=n] {
                sum += integrand(sa, we) + integrand(sa.conj(), we.conj());
            }
            sum
        }
    };
    let tk = (alpha.to_bits(), beta.to_bits(), key.0, key.1);
    let sum = NODES
        .with(|c| {
            let mut c = c.try_borrow_mut().ok()?;
            let (tables, total) = &mut *c;
            if *total > NODE_CACHE_MAX {
                tables.clear();
                *total = 0;
            }
            let nodes = tables.entry(tk).or_default();
            let before = nodes.len();
            if before <= n {
                extend_nodes(nodes, alpha, beta, key, n);
            }
            let added = nodes.len() - before;
            let s = sum_nodes(nodes);
            *total += added;
            Some(s)
        })
        .unwrap_or_else(|| {
            let mut nodes = Vec::with_capacity(n + 1);
            extend_nodes(&mut nodes, alpha, beta, key, n);
            sum_nodes(&nodes)
        });
    let mut v = sum * (h * mu / PI);
    // residues of the poles outside the parabola
    for (i, &s) in rs.iter().enumerate() {
        if int_gamma && (s / mu).sqrt().re > 1.0 {
            v += res[i];
        }
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64) -> Complex64 {
        Complex64::new(re, 0.0)
    }

    #[test]
    fn exp_and_cos() {
        for &x in &[-30.0, -5.0, -0.7, 0.3, 2.0, 10.0, 40.0] {
            let e = ml(1.0, 1.0, c(x)).expect("in range");
            assert!(
                (e.re - x.exp()).abs() <= 40.0 * EPS * x.exp() * x.abs().max(1.0),
                "{x} {e}"
            );
            let e2 = ml(2.0, 1.0, c(-x * x)).expect("in range");
            assert!(
                (e2.re - x.cos()).abs() <= 200.0 * EPS * x.abs().max(1.0),
                "{x} {e2}"
            );
        }
    }

    #[test]
    fn coefficients_gamma_one() {
        let f = exp_coeffs(0.7, 1.3 - 0.7, 1.0, 3);
        assert!((f[0] - 1.0 / 0.7).abs() < 1e-15);
    }
}
