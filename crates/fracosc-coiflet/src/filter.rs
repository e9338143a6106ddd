//! Coiflet filters built from their defining equations by Newton's method in rug.

use std::fmt;

use rug::Float;
use rug::float::Round;
use rug::ops::Pow;

use crate::error::{Error, Result};
use crate::linalg::solve_mp;
use crate::paper::paper_table1_printed;
use crate::precision::Precision;

/// Which real root of the Coiflet equations a filter is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Family {
    /// Daubechies' Coiflets: equal to PyWavelets `coif{N/2}` × √2 in `rec_lo` order, shift
    /// `M1 = N`. Identified as the root Newton's method reaches from the Deslauriers–Dubuc
    /// interpolating filter of order `N` centred at `M1 = N` (see [`CoifletFilter::new`]).
    Standard,
    /// The roots printed in Table 1 of Hong, Kim & Wang (2006) (`N` = 2, 4, 6), in printed
    /// order, shifts `M1` = 4, 7, 7. Identified by the printed column, refined by Newton.
    Paper,
}

impl Family {
    /// The lowercase name used in messages and on the command line (`standard`, `paper`).
    pub fn name(self) -> &'static str {
        match self {
            Family::Standard => "standard",
            Family::Paper => "paper",
        }
    }
}

impl fmt::Display for Family {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Diagnostics of the Newton solve behind a filter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonInfo {
    /// Newton steps taken.
    pub iterations: u32,
    /// Max-norm of the last Newton step.
    pub last_step: f64,
    /// Max-norm of the (scaled) residual of the defining equations at the returned root,
    /// evaluated at the working precision.
    pub residual: f64,
    /// Working precision of the iteration, in bits.
    pub working_bits: u32,
}

/// A Coiflet filter `a_0 … a_{3N−1}` with `Σ a_k = 2`, `φ(x) = Σ a_k φ(2x − k)`.
///
/// Defining equations (a regular square system of `3N` equations):
/// - `Σ_k a_k = 2`;
/// - orthonormality `Σ_k a_k a_{k+2l} = 0` for `l = 1 … 3N/2 − 1`;
/// - vanishing wavelet moments `Σ_k (−1)^k (k − M1)^j a_k = 0` for `j = 0 … N − 1`;
/// - odd scaling moments `Σ_k (k − M1)^i a_k = 0` for `i = 1, 3, …, N − 1`.
///
/// The orthonormality row `l = 0` (`Σ a_k² = 2`) is implied and is left out: with the `j = 0`
/// wavelet moment in its place the Jacobian is regular at the root (including it makes the
/// Jacobian singular at every root, see `docs/coiflet.md`).
#[derive(Debug, Clone)]
pub struct CoifletFilter {
    n: u32,
    family: Family,
    coefficients: Vec<Float>,
    precision: Precision,
    info: NewtonInfo,
}

/// Largest order `N` of the standard family this crate builds.
pub const MAX_STANDARD_N: u32 = 32;

/// Work budget of [`CoifletFilter::new`], in units of `(3N)³ · limbs² · log2(bits)` of the
/// working precision (Gaussian elimination per Newton step, steps ∝ log2 bits). Measured for
/// N = 32 on the reference machine: 40 digits 3.7·10⁸ units in 0.7 s, 200 digits 2.1·10⁹ in
/// 1.9 s, 400 digits 6.3·10⁹ in 4.4 s; the budget admits N = 32 up to about 650 digits (the
/// model overestimates the growth, so that is well under 15 s).
pub const FILTER_WORK_BUDGET: f64 = 1.2e10;

/// Estimated work of the Newton solve for order `n` at `wbits` working bits.
fn filter_work(n: u32, wbits: u32) -> f64 {
    let l = 3.0 * f64::from(n);
    let limbs = f64::from(wbits) / 64.0 + 1.0;
    l * l * l * limbs * limbs * f64::from(wbits).log2()
}

impl CoifletFilter {
    /// Builds the Coiflet filter of order `n` (3n taps) of `family`, correct to `precision`.
    ///
    /// Newton's method on the defining equations (see the type docs), all in rug at a working
    /// precision of `precision + 64 + 6n` bits, with the linear solves by Gaussian elimination
    /// in rug. Damped steps (residual must decrease) while the step is large, full steps near
    /// the root; stops when the step is below `2^−(bits+8)`.
    ///
    /// Starting guesses (the data that identify the root):
    /// - [`Family::Standard`]: the Deslauriers–Dubuc interpolating filter of order `n`, the
    ///   `f = 0` member of Daubechies' Coiflet parametrisation
    ///   `m0(ξ) = e^{−iM1ξ} cos^n(ξ/2) Σ_{k<n/2} C(n/2−1+k, k) sin^{2k}(ξ/2)`, centred at
    ///   `M1 = n`. Newton lands on Daubechies' root (checked against PyWavelets).
    /// - [`Family::Paper`]: the column printed in Table 1 ([`crate::paper_table1_printed`]),
    ///   with `M1 = round(½ Σ k a_k)` of the printed numbers; the result must lie within 1e-8
    ///   of the printed column.
    ///
    /// # Errors
    /// [`Error::OddOrder`] for odd `n`; [`Error::OrderOutOfRange`] for `n = 0`, `n >
    /// MAX_STANDARD_N` (standard) or `n ∉ {2, 4, 6}` (paper); [`Error::NotConverged`] or
    /// [`Error::WrongRoot`] if the iteration fails (not observed for any supported `n`);
    /// [`Error::TooExpensive`] when the estimated work exceeds [`FILTER_WORK_BUDGET`] (checked
    /// before computing; e.g. N = 32 beyond about 650 digits).
    ///
    /// # Accuracy
    /// Agrees with `tests/reference/coiflet_filters.json` (40 digits, computed outside this
    /// project) to better than 1e-39 for every entry of both families at 40 digits.
    ///
    /// # Examples
    /// ```
    /// use fracosc_coiflet::{CoifletFilter, Family, Precision};
    /// let f = CoifletFilter::new(4, Family::Paper, Precision::from_digits(30)?)?;
    /// assert_eq!(f.m1(), 7);
    /// assert_eq!(f.len(), 12);
    /// let sum: f64 = f.coefficients_f64().iter().sum();
    /// assert!((sum - 2.0).abs() < 1e-15);
    /// # Ok::<(), fracosc_coiflet::Error>(())
    /// ```
    ///
    /// # References
    /// Hong, Kim & Wang (2006), Eqs. 32–33 and Table 1; Daubechies, *Ten Lectures on
    /// Wavelets* (1992), §8.2.
    pub fn new(n: u32, family: Family, precision: Precision) -> Result<Self> {
        if n % 2 == 1 {
            return Err(Error::OddOrder(n));
        }
        let bits = precision.bits();
        let wbits = bits + 64 + 6 * n;
        let estimate = filter_work(n, wbits);
        if estimate > FILTER_WORK_BUDGET {
            let max_bits = (Precision::MIN_BITS..bits)
                .rev()
                .step_by(16)
                .find(|&b| filter_work(n, b + 64 + 6 * n) <= FILTER_WORK_BUDGET)
                .unwrap_or(Precision::MIN_BITS);
            return Err(Error::TooExpensive {
                n,
                bits,
                estimate,
                budget: FILTER_WORK_BUDGET,
                max_bits,
            });
        }
        let (start, m1) = match family {
            Family::Standard => {
                if n == 0 || n > MAX_STANDARD_N {
                    return Err(Error::OrderOutOfRange {
                        n,
                        family: family.name(),
                        allowed: "even n from 2 to 32",
                    });
                }
                (deslauriers_dubuc_start(n, wbits), n)
            }
            Family::Paper => {
                let printed = paper_table1_printed(n).ok_or(Error::OrderOutOfRange {
                    n,
                    family: family.name(),
                    allowed: "n = 2, 4 or 6",
                })?;
                let start = parse_printed(printed, wbits);
                let mut s = Float::with_val(wbits, 0);
                for (k, a) in start.iter().enumerate() {
                    s += Float::with_val(wbits, a * k as u32);
                }
                let m1 = (s.to_f64() / 2.0).round() as u32;
                (start, m1)
            }
        };
        let (a, info) = newton(start.clone(), n, m1, bits, wbits)?;
        if family == Family::Paper {
            let dev = a
                .iter()
                .zip(&start)
                .map(|(x, y)| Float::with_val(wbits, x - y).abs().to_f64())
                .fold(0.0, f64::max);
            if dev > 1e-8 {
                return Err(Error::WrongRoot {
                    n,
                    reason: format!("{dev:e} away from the printed table 1 column"),
                });
            }
        }
        let coefficients = a
            .into_iter()
            .map(|x| Float::with_val_round(bits, x, Round::Nearest).0)
            .collect();
        Ok(Self {
            n,
            family,
            coefficients,
            precision,
            info,
        })
    }

    /// The order `N`: number of vanishing wavelet moments (filter length 3N).
    pub fn n(&self) -> u32 {
        self.n
    }

    /// The family this root belongs to.
    pub fn family(&self) -> Family {
        self.family
    }

    /// Number of coefficients, `3N`.
    pub fn len(&self) -> usize {
        self.coefficients.len()
    }

    /// Always `false`: a filter has `3N ≥ 6` coefficients.
    pub fn is_empty(&self) -> bool {
        self.coefficients.is_empty()
    }

    /// The support `[0, 3N − 1]` of φ.
    pub fn support(&self) -> (u32, u32) {
        (0, 3 * self.n - 1)
    }

    /// The shift `M1 = ½ Σ k a_k` (an integer for every Coiflet), derived from the
    /// coefficients: `round(½ Σ k a_k)`.
    ///
    /// # Examples
    /// ```
    /// use fracosc_coiflet::{CoifletFilter, Family, Precision};
    /// let f = CoifletFilter::new(6, Family::Standard, Precision::from_bits(128)?)?;
    /// assert_eq!(f.m1(), 6);
    /// # Ok::<(), fracosc_coiflet::Error>(())
    /// ```
    pub fn m1(&self) -> u32 {
        self.m1_exact().to_f64().round() as u32
    }

    /// `½ Σ k a_k` at the filter's precision (equal to [`Self::m1`] up to rounding).
    pub fn m1_exact(&self) -> Float {
        let p = self.precision.bits() + 16;
        let mut s = Float::with_val(p, 0);
        for (k, a) in self.coefficients.iter().enumerate() {
            s += Float::with_val(p, a * k as u32);
        }
        s / 2u32
    }

    /// The coefficients `a_k` (precision [`Self::precision`]).
    pub fn coefficients(&self) -> &[Float] {
        &self.coefficients
    }

    /// The coefficients rounded to f64.
    pub fn coefficients_f64(&self) -> Vec<f64> {
        self.coefficients.iter().map(Float::to_f64).collect()
    }

    /// The coefficients as decimal strings with `digits` significant digits (rounded to
    /// nearest), in rug's scientific form, e.g. `-1.028594569415369119e-1`.
    pub fn coefficient_strings(&self, digits: usize) -> Vec<String> {
        self.coefficients
            .iter()
            .map(|a| a.to_string_radix(10, Some(digits.max(1))))
            .collect()
    }

    /// The precision the coefficients are correct to.
    pub fn precision(&self) -> Precision {
        self.precision
    }

    /// Diagnostics of the Newton solve.
    pub fn newton_info(&self) -> NewtonInfo {
        self.info
    }
}

fn parse_printed(printed: &[&str], bits: u32) -> Vec<Float> {
    printed
        .iter()
        .map(|s| {
            Float::parse(s)
                .map(|p| Float::with_val(bits, p))
                .unwrap_or_else(|_| Float::with_val(bits, 0))
        })
        .collect()
}

/// Laurent-polynomial product of `(offset, coefficients)` pairs.
fn poly_mul(p: &(i64, Vec<Float>), q: &(i64, Vec<Float>), bits: u32) -> (i64, Vec<Float>) {
    let mut out = vec![Float::with_val(bits, 0); p.1.len() + q.1.len() - 1];
    for (i, x) in p.1.iter().enumerate() {
        for (j, y) in q.1.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    (p.0 + q.0, out)
}

/// The Deslauriers–Dubuc interpolating filter of order `n` (length 2n − 1), normalised to
/// `Σ a = 2` and centred at `M1 = n` inside a filter of length 3n.
fn deslauriers_dubuc_start(n: u32, bits: u32) -> Vec<Float> {
    let k = n / 2;
    let q = Float::with_val(bits, 0.25);
    let h = Float::with_val(bits, 0.5);
    let cos2 = (-1, vec![q.clone(), h.clone(), q.clone()]);
    let sin2 = (-1, vec![-q.clone(), h, -q]);
    let mut cpow = (0, vec![Float::with_val(bits, 1)]);
    for _ in 0..k {
        cpow = poly_mul(&cpow, &cos2, bits);
    }
    let mut bracket = (
        1 - i64::from(k),
        vec![Float::with_val(bits, 0); 2 * k as usize - 1],
    );
    let mut spow = (0, vec![Float::with_val(bits, 1)]);
    for j in 0..k {
        let c = binomial(k - 1 + j, j, bits);
        for (idx, v) in spow.1.iter().enumerate() {
            let pos = (spow.0 + idx as i64 - bracket.0) as usize;
            bracket.1[pos] += Float::with_val(bits, v * &c);
        }
        spow = poly_mul(&spow, &sin2, bits);
    }
    let m = poly_mul(&cpow, &bracket, bits);
    let mut a = vec![Float::with_val(bits, 0); 3 * n as usize];
    for (idx, v) in m.1.iter().enumerate() {
        let pos = (i64::from(n) + m.0 + idx as i64) as usize;
        a[pos] = Float::with_val(bits, v * 2u32);
    }
    a
}

fn binomial(n: u32, k: u32, bits: u32) -> Float {
    let mut r = Float::with_val(bits, 1);
    for i in 0..k {
        r *= n - i;
        r /= i + 1;
    }
    r
}

/// Powers `((k − m1)/s)^p`, `p = 0..=pmax`, for every tap `k`.
fn scaled_powers(len: usize, m1: u32, pmax: u32, bits: u32) -> Vec<Vec<Float>> {
    let s = Float::with_val(bits, len as u32) / 2u32;
    (0..len)
        .map(|k| {
            let base = Float::with_val(bits, (k as i64 - i64::from(m1)) as f64) / &s;
            (0..=pmax)
                .map(|p| Float::with_val(bits, (&base).pow(p)))
                .collect()
        })
        .collect()
}

/// Residual of the regular equation set (see [`CoifletFilter`]).
fn residual(a: &[Float], n: u32, pw: &[Vec<Float>], bits: u32) -> Vec<Float> {
    let len = a.len();
    let mut f = Vec::with_capacity(len);
    let mut s = Float::with_val(bits, -2);
    for x in a {
        s += x;
    }
    f.push(s);
    for l in 1..len / 2 {
        let mut s = Float::with_val(bits, 0);
        for k in 0..len - 2 * l {
            s += &a[k] * &a[k + 2 * l];
        }
        f.push(s);
    }
    for j in 0..n as usize {
        let mut s = Float::with_val(bits, 0);
        for k in 0..len {
            if k % 2 == 0 {
                s += &pw[k][j] * &a[k];
            } else {
                s -= &pw[k][j] * &a[k];
            }
        }
        f.push(s);
    }
    for i in (1..n as usize).step_by(2) {
        let mut s = Float::with_val(bits, 0);
        for k in 0..len {
            s += &pw[k][i] * &a[k];
        }
        f.push(s);
    }
    f
}

fn jacobian(a: &[Float], n: u32, pw: &[Vec<Float>], bits: u32) -> Vec<Vec<Float>> {
    let len = a.len();
    let zero = Float::with_val(bits, 0);
    let mut jac = Vec::with_capacity(len);
    jac.push(vec![Float::with_val(bits, 1); len]);
    for l in 1..len / 2 {
        let mut row = vec![zero.clone(); len];
        for k in 0..len - 2 * l {
            row[k] += &a[k + 2 * l];
            row[k + 2 * l] += &a[k];
        }
        jac.push(row);
    }
    for j in 0..n as usize {
        jac.push(
            (0..len)
                .map(|k| {
                    if k % 2 == 0 {
                        pw[k][j].clone()
                    } else {
                        -pw[k][j].clone()
                    }
                })
                .collect(),
        );
    }
    for i in (1..n as usize).step_by(2) {
        jac.push((0..len).map(|k| pw[k][i].clone()).collect());
    }
    jac
}

fn max_abs(v: &[Float]) -> f64 {
    v.iter().map(|x| x.to_f64().abs()).fold(0.0, f64::max)
}

fn newton(
    mut a: Vec<Float>,
    n: u32,
    m1: u32,
    bits: u32,
    wbits: u32,
) -> Result<(Vec<Float>, NewtonInfo)> {
    const MAX_ITER: u32 = 80;
    let pw = scaled_powers(a.len(), m1, n, wbits);
    let tol = (-(f64::from(bits) + 8.0) * std::f64::consts::LN_2).exp();
    let mut f = residual(&a, n, &pw, wbits);
    let mut last_step = f64::INFINITY;
    for it in 1..=MAX_ITER {
        let jac = jacobian(&a, n, &pw, wbits);
        let d = solve_mp(jac, f.clone()).ok_or(Error::Singular("the coiflet newton step"))?;
        let step = max_abs(&d);
        let fnorm = max_abs(&f);
        let mut t = Float::with_val(wbits, 1);
        let mut trial: Vec<Float>;
        let mut ftrial: Vec<Float>;
        let mut halvings = 0;
        loop {
            trial = a
                .iter()
                .zip(&d)
                .map(|(x, y)| Float::with_val(wbits, x - Float::with_val(wbits, y * &t)))
                .collect();
            ftrial = residual(&trial, n, &pw, wbits);
            if step < 1e-3 || max_abs(&ftrial) < fnorm || halvings >= 30 {
                break;
            }
            t /= 2u32;
            halvings += 1;
        }
        a = trial;
        f = ftrial;
        last_step = step * t.to_f64();
        if step <= tol {
            return Ok((
                a,
                NewtonInfo {
                    iterations: it,
                    last_step,
                    residual: max_abs(&f),
                    working_bits: wbits,
                },
            ));
        }
    }
    Err(Error::NotConverged {
        n,
        iterations: MAX_ITER,
        last_step,
        wanted_bits: bits,
    })
}
