//! Moments and defining-condition checks of Coiflet filters, so tests and users can ask what
//! holds.

use rug::Float;
use rug::ops::Pow;

use crate::filter::CoifletFilter;

fn prec_of(a: &[Float]) -> u32 {
    a.iter().map(Float::prec).max().unwrap_or(64) + 16
}

/// `Σ_k a_k − 2` (zero for a filter normalised as in the paper).
///
/// # Examples
/// ```
/// use fracosc_coiflet::{CoifletFilter, Family, Precision, sum_defect};
/// let f = CoifletFilter::new(2, Family::Standard, Precision::from_digits(40)?)?;
/// assert!(sum_defect(f.coefficients()).abs() < 1e-39);
/// # Ok::<(), fracosc_coiflet::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Eq. 32 (`∫φ = 1`).
pub fn sum_defect(a: &[Float]) -> Float {
    let p = prec_of(a);
    let mut s = Float::with_val(p, -2);
    for x in a {
        s += x;
    }
    s
}

/// Orthonormality defects `Σ_k a_k a_{k+2l} − 2δ_{l0}` for `l = 0 … ⌈L/2⌉ − 1`.
///
/// # Examples
/// ```
/// use fracosc_coiflet::{CoifletFilter, Family, Precision, orthonormality_defects};
/// let f = CoifletFilter::new(4, Family::Paper, Precision::from_digits(40)?)?;
/// assert!(orthonormality_defects(f.coefficients()).iter().all(|d| d.clone().abs() < 1e-38));
/// # Ok::<(), fracosc_coiflet::Error>(())
/// ```
///
/// # References
/// Daubechies, *Ten Lectures on Wavelets* (1992), Eq. 5.1.39 (with `Σ a = 2` scaling).
pub fn orthonormality_defects(a: &[Float]) -> Vec<Float> {
    let p = prec_of(a);
    let len = a.len();
    (0..len.div_ceil(2))
        .map(|l| {
            let mut s = Float::with_val(p, if l == 0 { -2 } else { 0 });
            for k in 0..len - 2 * l {
                s += &a[k] * &a[k + 2 * l];
            }
            s
        })
        .collect()
}

/// Discrete wavelet moments `Σ_k (−1)^k k^j a_k`, `j = 0 … count − 1` (zero for
/// `j < N` for a Coiflet of order N: ψ has N vanishing moments).
///
/// # Examples
/// ```
/// use fracosc_coiflet::{CoifletFilter, Family, Precision, wavelet_moments};
/// let f = CoifletFilter::new(4, Family::Standard, Precision::from_digits(40)?)?;
/// let m = wavelet_moments(f.coefficients(), 5);
/// assert!(m[..4].iter().all(|x| x.clone().abs() < 1e-30));
/// assert!(m[4].clone().abs() > 1e-3);
/// # Ok::<(), fracosc_coiflet::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Eq. 33 (`∫ t^j ψ = 0`).
pub fn wavelet_moments(a: &[Float], count: usize) -> Vec<Float> {
    let p = prec_of(a);
    (0..count)
        .map(|j| {
            let mut s = Float::with_val(p, 0);
            for (k, x) in a.iter().enumerate() {
                let t = Float::with_val(p, Float::with_val(p, k).pow(j as u32) * x);
                if k % 2 == 0 {
                    s += t;
                } else {
                    s -= t;
                }
            }
            s
        })
        .collect()
}

/// Discrete filter moments `Σ_k (k − shift)^i a_k`, `i = 0 … count − 1`.
///
/// # Examples
/// ```
/// use fracosc_coiflet::{CoifletFilter, Family, Precision, filter_moments_about};
/// let f = CoifletFilter::new(6, Family::Standard, Precision::from_digits(40)?)?;
/// let m = filter_moments_about(f.coefficients(), &f.m1_exact(), 6);
/// assert!(m[1..].iter().all(|x| x.clone().abs() < 1e-30));
/// # Ok::<(), fracosc_coiflet::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Eq. 33.
pub fn filter_moments_about(a: &[Float], shift: &Float, count: usize) -> Vec<Float> {
    let p = prec_of(a);
    (0..count)
        .map(|i| {
            let mut s = Float::with_val(p, 0);
            for (k, x) in a.iter().enumerate() {
                let base = Float::with_val(p, Float::with_val(p, k) - shift);
                s += Float::with_val(p, base.pow(i as u32) * x);
            }
            s
        })
        .collect()
}

/// Continuous moments `μ_i = ∫ x^i φ(x) dx`, `i = 0 … count − 1`, exactly from the filter:
/// `μ_0 = 1`, `μ_i = Σ_{r<i} C(i, r) A_{i−r} μ_r / (2^{i+1} − 2)`, `A_p = Σ_k k^p a_k`
/// (from `φ(x) = Σ a_k φ(2x − k)`).
///
/// # Examples
/// ```
/// use fracosc_coiflet::{CoifletFilter, Family, Precision, scaling_moments};
/// let f = CoifletFilter::new(2, Family::Standard, Precision::from_digits(40)?)?;
/// let mu = scaling_moments(f.coefficients(), 2);
/// assert!((mu[1].clone() - 2u32).abs() < 1e-38); // ∫ x φ = M1
/// # Ok::<(), fracosc_coiflet::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Eq. 33.
pub fn scaling_moments(a: &[Float], count: usize) -> Vec<Float> {
    scaling_moments_about(a, &Float::with_val(prec_of(a), 0), count)
}

/// Moments of φ about `shift`: `∫ (x − shift)^i φ(x) dx`, `i = 0 … count − 1`.
///
/// Computed without cancellation from the two-scale relation of `φ(x + shift)`:
/// `μ̃_i = Σ_{r<i} C(i, r) Ã_{i−r} μ̃_r / (2^{i+1} − 2)`, `Ã_p = Σ_k (k − shift)^p a_k`.
/// For a Coiflet of order N about `M1` they vanish for `i = 1 … N`.
///
/// # Examples
/// ```
/// use fracosc_coiflet::{CoifletFilter, Family, Precision, scaling_moments_about};
/// let f = CoifletFilter::new(4, Family::Paper, Precision::from_digits(40)?)?;
/// let m = scaling_moments_about(f.coefficients(), &f.m1_exact(), 6);
/// assert!(m[1..5].iter().all(|x| x.clone().abs() < 1e-30));
/// assert!(m[5].clone().abs() > 1e-3);
/// # Ok::<(), fracosc_coiflet::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Eq. 33 (errata: `i = 1 … N`).
pub fn scaling_moments_about(a: &[Float], shift: &Float, count: usize) -> Vec<Float> {
    let p = prec_of(a);
    let apow = filter_moments_about(a, shift, count);
    let mut mu: Vec<Float> = Vec::with_capacity(count);
    for i in 0..count {
        if i == 0 {
            mu.push(Float::with_val(p, 1));
            continue;
        }
        let mut s = Float::with_val(p, 0);
        let mut binom = Float::with_val(p, 1);
        for (r, m) in mu.iter().enumerate() {
            s += Float::with_val(p, &binom * &apow[i - r]) * m;
            binom *= (i - r) as u32;
            binom /= (r + 1) as u32;
        }
        let denom = Float::with_val(p, Float::with_val(p, 2).pow(i as u32 + 1) - 2u32);
        mu.push(s / denom);
    }
    mu
}

/// Summary of the defining conditions of a filter (max-norm defects, as f64).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilterChecks {
    /// `|Σ a_k − 2|`.
    pub sum_defect: f64,
    /// `max_l |Σ a_k a_{k+2l} − 2δ_l|`.
    pub orthonormality_defect: f64,
    /// `max_{j<N} |Σ (−1)^k (k−M1)^j a_k| / (3N)^j` (scaled like the Newton equations).
    pub wavelet_moment_defect: f64,
    /// `max_{1≤i≤N} |∫ (x − M1)^i φ| / i!`.
    pub scaling_moment_defect: f64,
    /// `|½ Σ k a_k − round(½ Σ k a_k)|`.
    pub m1_defect: f64,
    /// The first `i ≥ 1` with `∫ (x−M1)^i φ ≠ 0` (`N + 1` for a Coiflet of order N), judged
    /// against `2^(−bits/2) · i!` for a filter of `bits` bits, searched up to `2N + 2`.
    pub first_nonvanishing_moment: usize,
}

/// Checks every defining condition of `filter` (and the moment `i = N` that follows from them).
///
/// # Examples
/// ```
/// use fracosc_coiflet::{CoifletFilter, Family, Precision, check_filter};
/// let f = CoifletFilter::new(6, Family::Paper, Precision::from_digits(40)?)?;
/// let c = check_filter(&f);
/// assert!(c.orthonormality_defect < 1e-38);
/// assert_eq!(c.first_nonvanishing_moment, 7);
/// # Ok::<(), fracosc_coiflet::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Eqs. 32–33.
pub fn check_filter(filter: &CoifletFilter) -> FilterChecks {
    let a = filter.coefficients();
    let n = filter.n() as usize;
    let len = a.len() as f64;
    let m1 = filter.m1_exact();
    let shift = Float::with_val(m1.prec(), m1.to_f64().round());
    let wav = filter_moments_alternating(a, &shift, n);
    let scal = scaling_moments_about(a, &shift, 2 * n + 3);
    let maxf = |v: &[Float], from: usize, to: usize| {
        (from..to)
            .map(|i| v[i].to_f64().abs() / len.powi(i as i32))
            .fold(0.0, f64::max)
    };
    let thresh = (-f64::from(filter.precision().bits()) / 2.0 * std::f64::consts::LN_2).exp();
    let fact = |i: usize| (1..=i).map(|k| k as f64).product::<f64>();
    let first = (1..scal.len())
        .find(|&i| scal[i].to_f64().abs() > thresh * fact(i))
        .unwrap_or(scal.len());
    FilterChecks {
        sum_defect: sum_defect(a).to_f64().abs(),
        orthonormality_defect: orthonormality_defects(a)
            .iter()
            .map(|x| x.to_f64().abs())
            .fold(0.0, f64::max),
        wavelet_moment_defect: maxf(&wav, 0, n),
        scaling_moment_defect: (1..=n)
            .map(|i| scal[i].to_f64().abs() / fact(i))
            .fold(0.0, f64::max),
        m1_defect: Float::with_val(m1.prec(), &m1 - &shift).abs().to_f64(),
        first_nonvanishing_moment: first,
    }
}

fn filter_moments_alternating(a: &[Float], shift: &Float, count: usize) -> Vec<Float> {
    let p = prec_of(a);
    (0..count)
        .map(|j| {
            let mut s = Float::with_val(p, 0);
            for (k, x) in a.iter().enumerate() {
                let base = Float::with_val(p, Float::with_val(p, k) - shift);
                let t = Float::with_val(p, base.pow(j as u32) * x);
                if k % 2 == 0 {
                    s += t;
                } else {
                    s -= t;
                }
            }
            s
        })
        .collect()
}
