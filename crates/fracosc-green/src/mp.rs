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

/// log2(10).
const LOG2_10: f64 = std::f64::consts::LOG2_10;
/// Largest number of digits accepted.
pub const MAX_DIGITS: u32 = 10_000;
/// Largest working precision in bits (the series at large `t` needs `≈ 1.44 s₊ t` extra bits).
pub const MAX_BITS: u64 = 1 << 20;

/// Oscillator parameters as `rug::Float`s, kept exactly as given, validated once.
///
/// # Examples
/// ```
/// use fracosc_green::mp::OscillatorMp;
/// use rug::Float;
/// let p = OscillatorMp::new(Float::with_val(64, 1), Float::with_val(64, 20), Float::with_val(64, 400),
///     Float::with_val(200, rug::float::Constant::Pi) / 4u32)?;
/// assert_eq!(p.alpha().prec(), 200);
/// # Ok::<(), fracosc_green::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct OscillatorMp {
    m: Float,
    c: Float,
    k: Float,
    alpha: Float,
}

fn check_mp(name: &'static str, v: &Float, ok: bool, allowed: &'static str) -> Result<(), Error> {
    if v.is_finite() && ok {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            value: v.to_string_radix(10, Some(20)),
            allowed,
        })
    }
}

impl OscillatorMp {
    /// Checks `m > 0`, `c ≥ 0`, `k ≥ 0`, `0 < α < 2` (finite) and stores the values unchanged.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the first bad parameter.
    ///
    /// # Accuracy
    /// Exact: the values keep their own precision; computations read them at working precision.
    ///
    /// # Examples
    /// ```
    /// use fracosc_green::mp::OscillatorMp;
    /// use rug::Float;
    /// let f = |x: f64| Float::with_val(53, x);
    /// assert!(matches!(
    ///     OscillatorMp::new(f(1.0), f(1.0), f(1.0), f(2.0)),
    ///     Err(fracosc_green::Error::InvalidParameter { name: "alpha", .. })
    /// ));
    /// ```
    ///
    /// # References
    /// Hong, Kim & Wang (2006), Eq. (1).
    pub fn new(m: Float, c: Float, k: Float, alpha: Float) -> Result<OscillatorMp, Error> {
        check_mp(
            "m",
            &m,
            m.is_sign_positive() && !m.is_zero(),
            "finite and > 0",
        )?;
        check_mp("c", &c, c >= 0, "finite and >= 0")?;
        check_mp("k", &k, k >= 0, "finite and >= 0")?;
        check_mp(
            "alpha",
            &alpha,
            alpha > 0 && alpha < 2,
            crate::params::ALPHA_ALLOWED,
        )?;
        let approx = OscillatorMp { m, c, k, alpha };
        approx.approx()?;
        Ok(approx)
    }

    /// The f64 parameters, exactly.
    pub fn from_f64(p: &Oscillator) -> OscillatorMp {
        let f = |x: f64| Float::with_val(53, x);
        OscillatorMp {
            m: f(p.m()),
            c: f(p.c()),
            k: f(p.k()),
            alpha: f(p.alpha()),
        }
    }

    /// `m`.
    pub fn m(&self) -> &Float {
        &self.m
    }
    /// `c`.
    pub fn c(&self) -> &Float {
        &self.c
    }
    /// `k`.
    pub fn k(&self) -> &Float {
        &self.k
    }
    /// `α`.
    pub fn alpha(&self) -> &Float {
        &self.alpha
    }

    /// Nearby f64 parameters, used only to plan (root guesses, step sizes, precisions).
    fn approx(&self) -> Result<Oscillator, Error> {
        let a = self
            .alpha
            .to_f64()
            .clamp(f64::MIN_POSITIVE, 2.0 - f64::EPSILON);
        let p = Oscillator::new(self.m.to_f64(), self.c.to_f64(), self.k.to_f64(), a)?;
        let ok = |x: f64, orig: &Float| {
            (x == 0.0) == orig.is_zero() && x.is_finite() && (x == 0.0 || x.abs() > 1e-300)
        };
        if !(ok(p.m(), &self.m) && ok(p.c(), &self.c) && ok(p.k(), &self.k)) {
            return Err(Error::InvalidParameter {
                name: "m, c, k",
                value: format!(
                    "{}, {}, {}",
                    self.m.to_string_radix(10, Some(6)),
                    self.c.to_string_radix(10, Some(6)),
                    self.k.to_string_radix(10, Some(6))
                ),
                allowed: "within the f64 exponent range (1e-300 to 1e300) or exactly zero",
            });
        }
        Ok(p)
    }
}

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
    let b = (digits * LOG2_10).ceil() + 16.0;
    if b.is_nan() || b >= f64::from(u32::MAX) {
        u32::MAX
    } else {
        b.max(16.0) as u32
    }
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

/// The double series at raised precision.
fn series_mp(
    p: &OscillatorMp,
    ap: &Oscillator,
    t: &Float,
    kernel: Kernel,
    digits: u32,
) -> Result<MpValue, Error> {
    let tf = t.to_f64();
    let sp = roots::s_plus(ap);
    let tol = 10f64.powf(-f64::from(digits) - 1.0);
    // initial guess of the bits lost: Σ|terms| ≈ e^{s₊t} × (value at small t)
    let mut lost_bits = (sp * tf / LN_2).max(0.0) + 8.0;
    // truncate relative to the result: its size from the f64 evaluator, else from a first sum
    let mut result_log2 = crate::Green::new(*ap)
        .and_then(|g| g.eval(tf, kernel))
        .ok()
        .filter(|v| v.is_finite() && *v != 0.0)
        .map(|v| v.abs().log2() - 12.0);
    let mut spent = 0.0;
    for attempt in 1..=6 {
        let prec_f = f64::from(bits_for(f64::from(digits) + 1.0)) + lost_bits.ceil() + 24.0;
        if prec_f.is_nan() || prec_f > MAX_BITS as f64 {
            return Err(Error::PrecisionCap {
                needed: if prec_f.is_finite() {
                    prec_f as u64
                } else {
                    u64::MAX
                },
                cap: MAX_BITS,
            });
        }
        let prec64 = prec_f as u64;
        // terms ≈ 1.5 (s₊t)² (+ a few hundred at small s₊t), each a few operations
        let work = series_work(sp * tf, prec64 as f64);
        if spent + work > WORK_BUDGET {
            let extra = prec64 as f64 - bits_for(f64::from(digits) + 1.0) as f64;
            let fits = |d: u32| {
                series_work(sp * tf, bits_for(f64::from(d) + 1.0) as f64 + extra) <= WORK_BUDGET
            };
            let max_digits = (0..digits).rev().find(|&d| fits(d)).unwrap_or(0);
            return Err(Error::TooExpensive {
                what: "the double series",
                t: t.to_f64().to_string(),
                digits,
                estimate: spent + work,
                budget: WORK_BUDGET,
                max_digits,
            });
        }
        spent += work;
        let prec = prec64 as u32;
        let s = sum_series(p, t, kernel, prec, tol, result_log2)?;
        let ratio_log2 = s.abs_sum_log2 - log2_abs(&s.sum);
        let u = 2f64.powf(-f64::from(prec));
        // rounding bound relative to the result, in log2
        let round_log2 = ratio_log2
            + (f64::from(s.ops_per_term) + (s.terms as f64).log2().max(1.0)).log2()
            + u.log2();
        let rel = 2f64.powf(round_log2) + s.trunc_rel;
        if rel <= tol {
            return Ok(MpValue {
                value: s.sum,
                method_used: Method::Series,
                diagnostics: Diagnostics {
                    terms: s.terms,
                    working_bits: prec,
                    error_estimate: rel,
                    digits_lost: (ratio_log2 / LOG2_10).max(0.0),
                    attempts: attempt,
                },
            });
        }
        if s.trunc_rel > tol {
            let known = log2_abs(&s.sum) - 12.0;
            if result_log2.is_some_and(|r| r <= known) || !known.is_finite() {
                return Err(Error::NotConverged {
                    what: "double series",
                    detail: format!(
                        "truncation estimate {:e} > {tol:e} after {} terms",
                        s.trunc_rel, s.terms
                    ),
                });
            }
            result_log2 = Some(known);
        }
        // raise the precision by the shortfall
        let short = round_log2 - tol.log2();
        lost_bits += if short.is_finite() {
            short + 16.0
        } else {
            lost_bits + 64.0
        };
    }
    Err(Error::NotConverged {
        what: "double series",
        detail: "precision raised 6 times without meeting the target".into(),
    })
}

struct SeriesSum {
    sum: Float,
    abs_sum_log2: f64,
    terms: u64,
    ops_per_term: u32,
    trunc_rel: f64,
}

fn log2_abs(x: &Float) -> f64 {
    if x.is_zero() {
        return f64::NEG_INFINITY;
    }
    let (mant, exp) = x.to_f64_exp();
    mant.abs().log2() + f64::from(exp)
}

fn log2_add(a: f64, b: f64) -> f64 {
    if a == f64::NEG_INFINITY {
        return b;
    }
    if b == f64::NEG_INFINITY {
        return a;
    }
    let (hi, lo) = if a > b { (a, b) } else { (b, a) };
    hi + (1.0 + 2f64.powf(lo - hi)).log2()
}

/// Sums the rows `j` of the double series at precision `prec`, truncating relative to the sum.
fn sum_series(
    p: &OscillatorMp,
    t: &Float,
    kernel: Kernel,
    prec: u32,
    tol: f64,
    result_log2: Option<f64>,
) -> Result<SeriesSum, Error> {
    let m = fl(prec, &p.m);
    let c = fl(prec, &p.c);
    let k = fl(prec, &p.k);
    let alpha = fl(prec, &p.alpha);
    let tt = fl(prec, t);
    let d = crate::series::kernel_exponent_mp(kernel, &alpha);
    let two_minus_a = fl(prec, 2u32 - &alpha);
    let t2k = fl(prec, tt.square_ref()) * &k / &m; // k t²/m
    let x = fl(prec, (&tt).pow(&two_minus_a)) * &c / &m; // (c/m) t^{2−α}
    // row-start power t^{1−d} (c/m)^j t^{(2−α)j} / m, updated by x each row
    let mut row_pow = fl(prec, (&tt).pow(&fl(prec, 1u32 - &d))) / &m;
    let mut sum = fl(prec, 0u32);
    let mut abs_log2 = f64::NEG_INFINITY;
    let mut terms = 0u64;
    let mut prev_row_log2 = f64::INFINITY;
    let mut small_rows = 0;
    let mut trunc_log2 = f64::NEG_INFINITY;
    let mut row_sum = fl(prec, 0u32);
    let mut term = fl(prec, 0u32);
    let mut beta = fl(prec, 0u32);
    let mut bb = fl(prec, 0u32);
    let mut max_n = 0u64;
    for j in 0u32..2_000_000 {
        // β at n = 0: (2−α) j + 2 − d
        let beta0 = fl(prec, &two_minus_a * j) + 2u32 - &d;
        let b0f = beta0.to_f64();
        let n0 = u32::from(b0f <= 0.0 && j == 0);
        if c.is_zero() && j > 0 {
            break;
        }
        if !(n0 == 1 && k.is_zero()) {
            // term(n0, j) = (−1)^{n0+j} C(n0+j, j) k^{n0} [(c/m)^j t^{(2−α)j}] t^{1−d+2n0} / (m^{n0} Γ(β0+2n0)) / m
            beta.assign_from(&beta0, 2 * n0);
            let g = fl(prec, beta.gamma_ref());
            term.assign_from_ratio(&row_pow, &g);
            if n0 == 1 {
                term *= &t2k;
                term *= j + 1;
            }
            if (n0 + j) % 2 == 1 {
                term = -term;
            }
            row_sum.assign_from(&term, 0);
            let mut row_abs = log2_abs(&term);
            let mut n = n0;
            let jf = u64::from(j);
            // terms until the ratio is below 1/2 and the term below the tolerance
            loop {
                // ratio −(n+j+1)/(n+1) · k t²/m / (β(β+1))
                bb.assign_from(&beta, 1);
                bb *= &beta;
                term *= &t2k;
                term /= &bb;
                term *= (u64::from(n) + jf + 1) as u32;
                term /= n + 1;
                term = -term;
                beta += 2u32;
                n += 1;
                terms += 1;
                let tl = log2_abs(&term);
                row_sum += &term;
                row_abs = log2_add(row_abs, tl);
                let ratio_small = {
                    let nn = f64::from(n);
                    let bf = beta.to_f64();
                    let r = (nn + jf as f64 + 1.0) / (nn + 1.0) * t2k.to_f64() / (bf * (bf + 1.0));
                    r < 0.5
                };
                let cur = result_log2.unwrap_or_else(|| log2_abs(&row_sum).max(log2_abs(&sum)));
                if ratio_small && (tl < cur + tol.log2() - 8.0 || term.is_zero()) {
                    trunc_log2 = log2_add(trunc_log2, tl + 1.0);
                    break;
                }
                if n > 50_000_000 {
                    return Err(Error::NotConverged {
                        what: "double series",
                        detail: format!("row {j} did not converge"),
                    });
                }
            }
            max_n = max_n.max(u64::from(n));
            sum += &row_sum;
            abs_log2 = log2_add(abs_log2, row_abs);
            terms += 1;
            let cur = result_log2.unwrap_or_else(|| log2_abs(&sum));
            // rows: stop after two consecutive negligible, shrinking rows
            if row_abs < cur + tol.log2() - 8.0 && row_abs < prev_row_log2 - 1.0 {
                small_rows += 1;
                if small_rows >= 2 {
                    trunc_log2 = log2_add(trunc_log2, row_abs + 1.0);
                    let trunc_rel = 2f64.powf(trunc_log2 - log2_abs(&sum));
                    return Ok(SeriesSum {
                        sum,
                        abs_sum_log2: abs_log2,
                        terms,
                        ops_per_term: 8 + 3 * j + 5 * max_n as u32,
                        trunc_rel,
                    });
                }
            } else {
                small_rows = 0;
            }
            prev_row_log2 = row_abs;
        }
        row_pow *= &x;
    }
    // c = 0 (one row) or k = 0 handled: all rows summed
    let cur = log2_abs(&sum);
    Ok(SeriesSum {
        sum,
        abs_sum_log2: abs_log2,
        terms,
        ops_per_term: 8 + 5 * max_n as u32,
        trunc_rel: 2f64.powf(trunc_log2 - cur),
    })
}

trait AssignExt {
    fn assign_from(&mut self, x: &Float, add: u32);
    fn assign_from_ratio(&mut self, a: &Float, b: &Float);
}

impl AssignExt for Float {
    fn assign_from(&mut self, x: &Float, add: u32) {
        use rug::Assign;
        self.assign(x + add);
    }
    fn assign_from_ratio(&mut self, a: &Float, b: &Float) {
        use rug::Assign;
        self.assign(a / b);
    }
}

/// Residues + branch cut at arbitrary precision.
fn poles_cut_mp(
    p: &OscillatorMp,
    ap: &Oscillator,
    t: &Float,
    kernel: Kernel,
    digits: u32,
) -> Result<MpValue, Error> {
    let zeros = roots::cut_zeros(ap)?;
    let strip = cut::strip(&zeros);
    let shape = Shape::new(ap.m(), ap.c(), ap.k(), ap.alpha());
    let tf = t.to_f64();
    let tol = 10f64.powf(-f64::from(digits) - 1.0);
    let largest = zeros
        .principal
        .iter()
        .map(|z| z.re.exp())
        .fold(0.0, f64::max);
    let mut extra_digits = if largest > 0.0 {
        2.0 + (1.0 / (tf * largest)).log10().max(0.0)
    } else {
        2.0
    };
    let mut h_div = 1.0;
    let mut previous: Option<Float> = None;
    let mut spent = 0.0;
    let work = |dd: f64, h_div: f64| {
        let bits = bits_for(dd) as f64 + 32.0;
        cut_plan(&shape, kernel, tf, dd, strip, h_div).nf * cut_work_per_node(bits)
    };
    for attempt in 1..=8 {
        let dd = f64::from(digits) + extra_digits;
        let prec64 = u64::from(bits_for(dd)) + 32;
        if prec64 > MAX_BITS {
            return Err(Error::PrecisionCap {
                needed: prec64,
                cap: MAX_BITS,
            });
        }
        let this = work(dd, h_div);
        if spent + this > WORK_BUDGET {
            // the largest digit count whose first attempt fits half the budget
            let extra = dd - f64::from(digits);
            let (mut lo, mut hi) = (0u32, digits);
            while hi - lo > 1 {
                let mid = (lo + hi) / 2;
                if work(f64::from(mid) + extra, 1.0) <= 0.5 * WORK_BUDGET {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            return Err(Error::TooExpensive {
                what: "the poles + branch-cut quadrature",
                t: t.to_f64().to_string(),
                digits,
                estimate: spent + this,
                budget: WORK_BUDGET,
                max_digits: lo,
            });
        }
        spent += this;
        let prec = prec64 as u32;
        // residues
        let mut res = fl(prec, 0u32);
        let mut res_abs = 0.0f64;
        for z0 in &zeros.principal {
            let z = refine_zero(p, *z0, prec)?;
            let (a, s) = residue_coef(p, &z, kernel, prec);
            let st = Complex::with_val(prec, &s * t);
            let e = Complex::with_val(prec, st.exp_ref());
            let term = Complex::with_val(prec, &a * &e);
            let re = fl(prec, term.real()) * 2u32;
            res_abs += re.to_f64().abs().max(2.0 * fl(64, term.abs_ref()).to_f64());
            res += re;
        }
        // pole at zero
        let zp = if !p.k.is_zero() && kernel == Kernel::IntegralG {
            fl(prec, 1u32) / fl(prec, &p.k)
        } else if p.k.is_zero() && kernel == Kernel::CaputoH {
            fl(prec, 1u32) / fl(prec, &p.c)
        } else {
            fl(prec, 0u32)
        };
        let cutv = cut_mp(p, &shape, t, kernel, prec, dd, strip, h_div)?;
        let total = fl(prec, &res + &zp) + &cutv.value;
        let scale = res_abs + zp.to_f64().abs() + cutv.abs_scale;
        let tot = total.to_f64().abs();
        let lost = if tot > 0.0 {
            (scale / tot).log10().max(0.0)
        } else {
            f64::INFINITY
        };
        let round_rel = scale / tot * 2f64.powf(-f64::from(prec) + 12.0);
        let rel = cutv.err / tot + round_rel;
        if rel <= tol && lost.is_finite() && lost > 6.0 {
            // heavy cancellation: confirm with a second evaluation at more digits
            if let Some(prev) = &previous {
                let diff = fl(64, fl(prec, prev - &total).abs_ref()).to_f64() / tot;
                if diff <= tol {
                    return Ok(MpValue {
                        value: total,
                        method_used: Method::PolesCut,
                        diagnostics: Diagnostics {
                            terms: cutv.nodes,
                            working_bits: prec,
                            error_estimate: rel.max(diff),
                            digits_lost: lost,
                            attempts: attempt,
                        },
                    });
                }
            }
            previous = Some(total);
            extra_digits += lost + 10.0;
            continue;
        }
        if rel <= tol && lost.is_finite() {
            return Ok(MpValue {
                value: total,
                method_used: Method::PolesCut,
                diagnostics: Diagnostics {
                    terms: cutv.nodes,
                    working_bits: prec,
                    error_estimate: rel,
                    digits_lost: lost,
                    attempts: attempt,
                },
            });
        }
        if !cutv.converged {
            h_div *= 2.0;
        }
        if lost.is_finite() {
            extra_digits = extra_digits.max(lost + 3.0);
        } else {
            extra_digits += 20.0;
        }
        if cutv.converged && cutv.err / tot > tol {
            extra_digits += ((cutv.err / tot) / tol).log10() + 2.0;
        }
    }
    Err(Error::NotConverged {
        what: "poles + branch cut",
        detail: format!("target 1e{} not met", -(i64::from(digits)) - 1),
    })
}

/// A principal-sheet zero for the f64 evaluator: `s = e^z` refined at 128 bits and split into
/// double-doubles, and the residue factors `s^d / P'(s)` of the five kernels, correctly rounded.
pub(crate) fn pole_f64(
    p: &OscillatorMp,
    z0: num_complex::Complex64,
) -> Result<(crate::pole::Pole, [num_complex::Complex64; 5]), Error> {
    let prec = 128;
    let z = refine_zero(p, z0, prec)?;
    let split = |x: &Float| {
        let hi = x.to_f64();
        let lo = Float::with_val(prec, x - hi).to_f64();
        crate::pole::Dd { hi, lo }
    };
    let s = Complex::with_val(prec, z.exp_ref());
    let pole = crate::pole::Pole {
        re: split(s.real()),
        im: split(s.imag()),
    };
    let mut res = [num_complex::Complex64::new(0.0, 0.0); 5];
    for (r, kern) in res.iter_mut().zip(Kernel::ALL) {
        let (a, _) = residue_coef(p, &z, kern, prec);
        *r = num_complex::Complex64::new(a.real().to_f64(), a.imag().to_f64());
    }
    if !(pole.re.hi.is_finite()
        && pole.im.hi.is_finite()
        && res.iter().all(|a| a.norm().is_finite()))
    {
        return Err(Error::RootFinding(format!(
            "the zero {z0} or its residue is outside the f64 range"
        )));
    }
    Ok((pole, res))
}

/// Newton's method for `f(z) = m e^{2z} + c e^{αz} + k` at precision `prec` from an f64 zero.
fn refine_zero(p: &OscillatorMp, z0: num_complex::Complex64, prec: u32) -> Result<Complex, Error> {
    let m = fl(prec, &p.m);
    let c = fl(prec, &p.c);
    let k = fl(prec, &p.k);
    let a = fl(prec, &p.alpha);
    let mut z = Complex::with_val(prec, (z0.re, z0.im));
    if p.k.is_zero() {
        // closed form (ln(c/m) + iπ)/(2−α)
        let re = fl(prec, fl(prec, &c / &m).ln_ref());
        let im = fl(prec, Constant::Pi);
        return Ok(Complex::with_val(prec, (re, im)) / fl(prec, 2u32 - &a));
    }
    if p.c.is_zero() {
        let re = fl(prec, fl(prec, &k / &m).ln_ref()) / 2u32;
        let im = fl(prec, Constant::Pi) / 2u32;
        return Ok(Complex::with_val(prec, (re, im)));
    }
    for _ in 0..200 {
        let e2 = Complex::with_val(prec, Complex::with_val(prec, &z * 2u32).exp_ref());
        let ea = Complex::with_val(prec, Complex::with_val(prec, &z * &a).exp_ref());
        let f = Complex::with_val(prec, &e2 * &m) + Complex::with_val(prec, &ea * &c) + &k;
        let df = Complex::with_val(prec, &e2 * &m) * 2u32 + Complex::with_val(prec, &ea * &c) * &a;
        let dz = Complex::with_val(prec, &f / &df);
        z -= &dz;
        let dzn = fl(64, dz.abs_ref()).to_f64();
        let zn = fl(64, z.abs_ref()).to_f64();
        if dzn <= 2f64.powf(-f64::from(prec) / 2.0 - 4.0) * (1.0 + zn) {
            // quadratic convergence: the next step is below 2^{-prec}
            let e2 = Complex::with_val(prec, Complex::with_val(prec, &z * 2u32).exp_ref());
            let ea = Complex::with_val(prec, Complex::with_val(prec, &z * &a).exp_ref());
            let f = Complex::with_val(prec, &e2 * &m) + Complex::with_val(prec, &ea * &c) + &k;
            let df =
                Complex::with_val(prec, &e2 * &m) * 2u32 + Complex::with_val(prec, &ea * &c) * &a;
            z -= Complex::with_val(prec, &f / &df);
            return Ok(z);
        }
    }
    Err(Error::RootFinding(
        "Newton's method did not converge at high precision".into(),
    ))
}

/// `(s^d / P'(s), s)` for `z = ln s`.
fn residue_coef(p: &OscillatorMp, z: &Complex, kernel: Kernel, prec: u32) -> (Complex, Complex) {
    let a = fl(prec, &p.alpha);
    let d = crate::series::kernel_exponent_mp(kernel, &a);
    let s = Complex::with_val(prec, z.exp_ref());
    let sam1 = Complex::with_val(
        prec,
        Complex::with_val(prec, z * fl(prec, &a - 1u32)).exp_ref(),
    );
    let dp =
        Complex::with_val(prec, &s * fl(prec, &p.m)) * 2u32 + sam1 * fl(prec, fl(prec, &p.c) * &a);
    let sd = Complex::with_val(prec, Complex::with_val(prec, z * &d).exp_ref());
    (sd / dp, s)
}

struct CutValue {
    value: Float,
    abs_scale: f64,
    err: f64,
    nodes: u64,
    converged: bool,
}

/// The cut integral `∫_0^∞ e^{−rt} W_d(r) dr` at precision `prec`, aiming at `dd` digits:
/// trapezoid in `u = ln r` with subtraction of the slow small-`r` terms; the error is estimated
/// from the rule with twice the step (the error of a geometrically convergent trapezoid rule
/// squares when the step halves).
#[allow(clippy::too_many_arguments)]
fn cut_mp(
    p: &OscillatorMp,
    shape: &Shape,
    t: &Float,
    kernel: Kernel,
    prec: u32,
    dd: f64,
    strip: f64,
    h_div: f64,
) -> Result<CutValue, Error> {
    let tf = t.to_f64();
    let af = shape.alpha;
    let d_f = kernel.exponent(af);
    let plan = cut_plan(shape, kernel, tf, dd, strip, h_div);
    let CutPlan {
        all_terms,
        sub_count,
        h,
        u_lo,
        nf,
    } = plan;
    let sigma = cut::subtraction_sigma(shape);
    let _ = d_f;
    if nf.is_nan() || nf > MAX_CUT_NODES {
        return Err(Error::NotConverged {
            what: "branch-cut quadrature",
            detail: format!(
                "a zero lies within {strip:.1e} of the cut: more than {MAX_CUT_NODES:e} nodes needed"
            ),
        });
    }
    let n = nf as u64;
    // a leading term r^a with a + 1 < 0 (k = 0, d = −1) is subtracted from a larger W at
    // small r: carry the bits that this cancellation costs
    let cancel_bits = match all_terms.first() {
        Some(&(_, a0, _)) if a0 + 1.0 < 0.0 => {
            // log2 of 1/(r_lo · min(max(t, 1/σ), 1/r_lo)), at least 0
            let x = u_lo + tf.max(1.0 / sigma).ln().min(-u_lo);
            (-(a0 + 1.0) * (-x).max(0.0) / LN_2)
                .ceil()
                .min(MAX_BITS as f64) as u32
                + 8
        }
        _ => 0,
    };
    let gp64 = u64::from(prec) + 16 + u64::from(64 - n.leading_zeros()) + u64::from(cancel_bits);
    if gp64 > MAX_BITS {
        return Err(Error::PrecisionCap {
            needed: gp64,
            cap: MAX_BITS,
        });
    }
    let gp = gp64 as u32;
    let m = fl(gp, &p.m);
    let c = fl(gp, &p.c);
    let k = fl(gp, &p.k);
    let alpha = fl(gp, &p.alpha);
    let pi = fl(gp, Constant::Pi);
    let ap = fl(gp, &alpha * &pi);
    let (sin_ap, cos_ap) = ap.sin_cos(fl(gp, 0u32));
    let tt = fl(gp, t);
    let hh = fl(gp, h);
    let ul = fl(gp, u_lo);
    let mut r = fl(gp, ul.exp_ref());
    let qr = fl(gp, hh.exp_ref());
    let mut ra = fl(gp, fl(gp, &ul * &alpha).exp_ref());
    let qa = fl(gp, fl(gp, &hh * &alpha).exp_ref());
    // subtracted terms at high precision: b and r^a recurrences
    let dmp = crate::series::kernel_exponent_mp(kernel, &alpha);
    let terms_mp = expansion_terms_mp(p, &dmp, gp, sub_count, shape);
    let mut pw: Vec<Float> = terms_mp
        .iter()
        .map(|(_, a, _)| fl(gp, fl(gp, &ul * a).exp_ref()))
        .collect();
    let qw: Vec<Float> = terms_mp
        .iter()
        .map(|(_, a, _)| fl(gp, fl(gp, &hh * a).exp_ref()))
        .collect();
    let sig = fl(gp, sigma);
    let mut even = fl(gp, 0u32);
    let mut odd = fl(gp, 0u32);
    let mut abs_sum = 0.0f64;
    let mut tmp = fl(gp, 0u32);
    let mut w = fl(gp, 0u32);
    use rug::Assign;
    for i in 0..n {
        // W_d(r)
        let mr2k = fl(gp, r.square_ref()) * &m + &k;
        let cra = fl(gp, &c * &ra);
        let re = fl(gp, &cra * &cos_ap) + &mr2k;
        let im = fl(gp, &cra * &sin_ap);
        let den = fl(gp, re.square_ref()) + fl(gp, im.square_ref());
        match kernel.int_exponent() {
            Some(dint) => {
                w.assign(&im / &den);
                match dint {
                    -1 => {
                        w /= &r;
                        w = -w;
                    }
                    0 => {}
                    1 => {
                        w *= &r;
                        w = -w;
                    }
                    _ => {
                        w *= &r;
                        w *= &r;
                    }
                }
                w *= &sin_ap;
                w /= &sin_ap;
            }
            None => {
                w.assign(&mr2k * &sin_ap);
                w /= &den;
                w *= &ra;
                w /= &r;
            }
        }
        w /= &pi;
        if !terms_mp.is_empty() {
            let mut s = fl(gp, 0u32);
            for ((b, _, _), pwi) in terms_mp.iter().zip(&pw) {
                tmp.assign(b * pwi);
                s += &tmp;
            }
            // damping e^{−σr} Σ_{l ≤ L} (σr)^l/l!
            let x = fl(gp, &sig * &r);
            let mut poly = fl(gp, 1u32);
            let mut pl = fl(gp, 1u32);
            for l in 1..=cut::SUB_ORDER as u32 {
                pl *= &x;
                pl /= l;
                poly += &pl;
            }
            tmp.assign(-&x);
            tmp.exp_mut();
            s *= &tmp;
            s *= &poly;
            w -= &s;
        }
        tmp.assign(&r * &tt);
        tmp = -tmp;
        tmp.exp_mut();
        w *= &tmp;
        w *= &r;
        abs_sum += w.to_f64().abs();
        if i % 2 == 0 {
            even += &w;
        } else {
            odd += &w;
        }
        r *= &qr;
        ra *= &qa;
        for (pwi, qwi) in pw.iter_mut().zip(&qw) {
            *pwi *= qwi;
        }
    }
    let t_h = fl(gp, &even + &odd) * &hh;
    let t_2h = fl(gp, &even * 2u32) * &hh;
    // add back the subtracted terms: Σ b Γ(a+1) (t+σ)^{−a−1}
    let mut closed = fl(gp, 0u32);
    let ts = fl(gp, &tt + &sig);
    for (_, a, bhat) in &terms_mp {
        // b Γ(a1) = (−1)^{l+1} π b̂ / Γ(1 − a1), a1 = a + l + 1 (entire in a: a term with an
        // integer exponent gives the residue of a pole at s = 0)
        let mut coef = -fl(gp, bhat * &pi);
        for l in 0..=cut::SUB_ORDER as u32 {
            if l > 0 {
                coef *= &sig;
                coef /= l;
                coef = -coef;
            }
            let a1 = fl(gp, a + (l + 1));
            let one_minus = fl(gp, 1u32 - &a1);
            let rg = if one_minus <= 0 && one_minus.is_integer() {
                fl(gp, 0u32)
            } else {
                fl(gp, 1u32) / fl(gp, one_minus.gamma_ref())
            };
            let pwr = fl(gp, (&ts).pow(&fl(gp, -&a1)));
            closed += fl(gp, &coef * &rg) * pwr;
        }
    }
    let diff = fl(gp, &t_h - &t_2h).to_f64().abs();
    let scale = abs_sum * h + closed.to_f64().abs();
    let converged = diff <= 1e-3 * scale;
    let err = if converged {
        10.0 * diff * diff / scale.max(f64::MIN_POSITIVE)
    } else {
        f64::INFINITY
    };
    let mut value = t_h + closed;
    value.set_prec(prec);
    Ok(CutValue {
        value,
        abs_scale: scale,
        err,
        nodes: n,
        converged,
    })
}

/// Work budget of one arbitrary-precision evaluation, in units of `series terms × limbs²` (a
/// limb is 64 bits; a cut-rule node counts 26 terms): about 15 s on one core of the reference
/// machine (the series at t = 50, 30 digits, for the paper's case is 2.5·10⁹). Requests estimated beyond it are
/// refused with [`Error::TooExpensive`] before the quadrature runs.
pub const WORK_BUDGET: f64 = 3e9;

/// Estimated work of the double series at `s₊t = x` and `bits` working bits: about
/// `1.5 x² + 300` terms (measured: 3.7·10³ terms at x = 25.6, 2·10⁶ at x = 1280), each a few
/// multiplications.
fn series_work(x: f64, bits: f64) -> f64 {
    let limbs = bits / 64.0 + 1.0;
    (1.5 * x * x + 300.0) * limbs * limbs
}

/// Work of one cut-rule node at `bits` working bits, in the units of [`series_work`] (measured:
/// a node costs about 26 series terms; both grow like the square of the limb count here).
fn cut_work_per_node(bits: f64) -> f64 {
    let limbs = bits / 64.0 + 1.0;
    26.0 * limbs * limbs
}

/// Largest number of nodes of one arbitrary-precision cut rule.
const MAX_CUT_NODES: f64 = 2e7;

/// The grid of one arbitrary-precision cut rule, planned in f64.
struct CutPlan {
    all_terms: Vec<(f64, f64, f64)>,
    sub_count: usize,
    h: f64,
    /// `ln r_lo`, the lowest node.
    u_lo: f64,
    /// Number of nodes.
    nf: f64,
}

fn cut_plan(shape: &Shape, kernel: Kernel, tf: f64, dd: f64, strip: f64, h_div: f64) -> CutPlan {
    let d_f = kernel.exponent(shape.alpha);
    // expansion terms (f64 planning) and the subtracted set
    let all_terms = cut::expansion_terms(shape, d_f, SUBTRACT_BELOW + 2.5);
    let sub_count = all_terms
        .iter()
        .filter(|(_, a, _)| a + 1.0 < SUBTRACT_BELOW)
        .count();
    let q = {
        let first_unsub = all_terms
            .iter()
            .filter(|(_, a, _)| a + 1.0 >= SUBTRACT_BELOW)
            .map(|(_, a, _)| a + 1.0)
            .fold(SUBTRACT_BELOW + 2.5, f64::min);
        let first_sub = all_terms
            .first()
            .filter(|(_, a, _)| a + 1.0 < SUBTRACT_BELOW)
            .map_or(f64::INFINITY, |(_, a, _)| {
                a + f64::from(cut::SUB_ORDER) + 2.0
            });
        first_unsub.min(first_sub).max(0.5)
    };
    let sigma = cut::subtraction_sigma(shape);
    let y = (0.9 * strip).min(1.3);
    let h =
        2.0 * std::f64::consts::PI * y / ((dd + 1.0) * LN_10 - 4.0 * y.cos().ln() + 3.0) / h_div;
    // ln r_lo (in logarithms: r_lo underflows f64 beyond a few hundred digits)
    let u_lo =
        (-(dd + 1.0) / q * LN_10 + (1.0 / tf).min(1.0 / sigma).ln()).min((1e-6 / sigma).ln());
    let r_hi = ((dd + 1.0) * LN_10 + 40.0) / tf;
    let nf = ((r_hi.ln() - u_lo) / h).ceil() + 2.0;
    CutPlan {
        all_terms,
        sub_count,
        h,
        u_lo,
        nf,
    }
}

/// The first `count` terms `(b, a)` of the small-`r` expansion of `W_d`, in the order of
/// [`cut::expansion_terms`], at precision `prec`: `(b, a, b̂)` with `b = b̂ sin(πa)`.
fn expansion_terms_mp(
    p: &OscillatorMp,
    d: &Float,
    prec: u32,
    count: usize,
    shape: &Shape,
) -> Vec<(Float, Float, Float)> {
    let mut out = Vec::new();
    if count == 0 {
        return out;
    }
    let m = fl(prec, &p.m);
    let c = fl(prec, &p.c);
    let k = fl(prec, &p.k);
    let alpha = fl(prec, &p.alpha);
    let pi = fl(prec, Constant::Pi);
    let df = d.to_f64();
    if !p.k.is_zero() {
        'outer: for j in 0..400u32 {
            let a0f = df + shape.alpha * f64::from(j);
            if a0f + 1.0 >= SUBTRACT_BELOW {
                break;
            }
            if (df.fract() == 0.0 && j == 0) || (p.c.is_zero() && j > 0) {
                continue;
            }
            let arg = fl(prec, &alpha * j) + d;
            let sn = fl(prec, arg.sin_pi_ref());
            let mut n = 0u32;
            while a0f + 2.0 * f64::from(n) + 1.0 < SUBTRACT_BELOW {
                let mut binom = Float::with_val(prec, 1u32);
                for i in 0..j {
                    binom *= j + n - i;
                    binom /= i + 1;
                }
                let mut bhat = binom * fl(prec, (&c).pow(j)) * fl(prec, (&m).pow(n))
                    / fl(prec, (&k).pow(j + n + 1))
                    / &pi;
                if (j + n) % 2 == 0 {
                    bhat = -bhat;
                }
                let b = fl(prec, &bhat * &sn);
                let a = fl(prec, &arg + 2 * n);
                out.push((b, a, bhat));
                if out.len() == count {
                    break 'outer;
                }
                n += 1;
            }
        }
    } else {
        for n in 0..400u32 {
            let a = fl(prec, d - &alpha) + fl(prec, fl(prec, 2u32 - &alpha) * n);
            if a.to_f64() + 1.0 >= SUBTRACT_BELOW {
                break;
            }
            let arg = fl(prec, &alpha * (n + 1)) - d;
            let sn = fl(prec, arg.sin_pi_ref());
            if n == 0 && df.fract() != 0.0 {
                continue;
            }
            let ratio = fl(prec, &m / &c);
            let mut bhat = fl(prec, (&ratio).pow(n)) / (fl(prec, &pi * &c));
            if n % 2 == 1 {
                bhat = -bhat;
            }
            let b = fl(prec, &bhat * &sn);
            // sin(π(α(n+1) − d)) = −sin(πa)
            out.push((b, a, -bhat));
            if out.len() == count {
                break;
            }
        }
    }
    out
}
