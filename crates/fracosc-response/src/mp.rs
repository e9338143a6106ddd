//! Closed forms in arbitrary precision (MPFR through `rug`): the paper's double series with
//! the exponential or harmonic force integrated term by term (Eq. 25, 29–30 corrected), each
//! value verified to the digits asked for.
//!
//! Every quantity is one series
//! `S_σ(t; λ) = Σ_{n,j≥0} (−1)^{n+j} C(n+j, n) k^n c^j / m^{n+j+1} · t^e e_{e+1}(λt)`,
//! `e = 2n + (2−α)j + σ`, `e_b(z) = Σ_l z^l / Γ(b+l)`:
//! `G = S_1(t; 0)`, `G' = S_0`, `G'' = S_{−1}`, `∫G = S_2`, and for `f = e^{λt}`
//! `y = S_2(t; λ)`, `ẏ = S_1(t; λ)` (summation in `mp_series`).
//!
//! The sum of the absolute terms grows like `e^{max(s₊, |λ|) t}` (`s₊` the positive root of
//! `m s² = c s^α + k`), so about `0.4343 max(s₊, |λ|) t` digits cancel. The plan starts from
//! that, is checked against [`MAX_WORKING_BITS`], [`MAX_TERMS`] and [`MAX_WORK`] before any
//! summation, and every value is verified by a rounding bound and a second summation at a
//! higher precision ([`solve_mp`]).

use crate::error::Error;
use crate::force::HarmonicKind;
use crate::mp_series::{Limits, Rate, series};
use crate::options::Derivative;
use rug::Float;
use rug::ops::Pow;

/// Largest number of digits the arbitrary-precision path accepts.
pub use fracosc_precision::MAX_DIGITS;

pub use fracosc_green::mp::OscillatorMp;

/// Forces with closed forms in arbitrary precision: none, `h^{vt+θ}` and `A sin ωt`,
/// `A cos ωt`, built only through the validating constructors.
///
/// # Examples
/// ```
/// use fracosc_response::{Error, ForceMp, HarmonicKind};
/// use rug::Float;
/// let e = Float::with_val(128, 1).exp();
/// let f = ForceMp::exp(e, Float::with_val(128, -6), Float::with_val(128, 0))?;
/// assert!(matches!(
///     ForceMp::exp(Float::with_val(128, -1), Float::with_val(128, 1), Float::with_val(128, 0)),
///     Err(Error::ForceParameter { name: "h", .. })
/// ));
/// let g = ForceMp::harmonic(HarmonicKind::Sin, Float::with_val(128, 2), Float::with_val(128, 1))?;
/// assert_ne!(f, g);
/// # Ok::<(), Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ForceMp(ForceRepr);

#[derive(Debug, Clone, PartialEq)]
enum ForceRepr {
    None,
    Exp {
        h: Float,
        v: Float,
        theta: Float,
    },
    Harmonic {
        kind: HarmonicKind,
        omega: Float,
        amplitude: Float,
    },
}

fn finite(name: &'static str, x: &Float) -> Result<(), Error> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(Error::ForceParameter {
            name,
            value: x.to_f64(),
            allowed: "a finite number",
        })
    }
}

impl ForceMp {
    /// No force (free vibration).
    ///
    /// # Examples
    /// ```
    /// assert_eq!(fracosc_response::ForceMp::none(), fracosc_response::ForceMp::default());
    /// ```
    pub fn none() -> ForceMp {
        ForceMp(ForceRepr::None)
    }

    /// `f(t) = h^{v t + θ}` with base `h > 0` (finite), finite rate `v` and offset `θ`.
    ///
    /// # Errors
    /// [`Error::ForceParameter`] naming `h`, `v` or `theta` when it is not finite or `h ≤ 0`.
    ///
    /// # Examples
    /// ```
    /// use rug::Float;
    /// let f = fracosc_response::ForceMp::exp(
    ///     Float::with_val(64, 2), Float::with_val(64, -1), Float::with_val(64, 0))?;
    /// # let _ = f;
    /// # Ok::<(), fracosc_response::Error>(())
    /// ```
    pub fn exp(h: Float, v: Float, theta: Float) -> Result<ForceMp, Error> {
        finite("h", &h)?;
        if h <= 0 {
            return Err(Error::ForceParameter {
                name: "h",
                value: h.to_f64(),
                allowed: "a base h > 0 in h^(v t + theta)",
            });
        }
        finite("v", &v)?;
        finite("theta", &theta)?;
        Ok(ForceMp(ForceRepr::Exp { h, v, theta }))
    }

    /// `f(t) = A sin ωt` or `A cos ωt` with finite `ω` and `A`.
    ///
    /// # Errors
    /// [`Error::ForceParameter`] naming `omega` or `amplitude` when it is not finite.
    ///
    /// # Examples
    /// ```
    /// use fracosc_response::{ForceMp, HarmonicKind};
    /// use rug::Float;
    /// let f = ForceMp::harmonic(HarmonicKind::Cos, Float::with_val(64, 3), Float::with_val(64, 1))?;
    /// # let _ = f;
    /// # Ok::<(), fracosc_response::Error>(())
    /// ```
    pub fn harmonic(kind: HarmonicKind, omega: Float, amplitude: Float) -> Result<ForceMp, Error> {
        finite("omega", &omega)?;
        finite("amplitude", &amplitude)?;
        Ok(ForceMp(ForceRepr::Harmonic {
            kind,
            omega,
            amplitude,
        }))
    }
}

impl Default for ForceMp {
    fn default() -> ForceMp {
        ForceMp::none()
    }
}

/// Largest working precision the arbitrary-precision path plans, bits (≈ 39,000 digits).
///
/// The working precision is about `D·log2(10) + max(s₊, |λ|)·t·log2(e)` bits: the digits asked
/// for plus those that cancel in the series (`s₊` the positive root of `m s² = c s^α + k`,
/// `λ` the force's rate `v ln h` or `ω`).
pub const MAX_WORKING_BITS: u32 = 1 << 17;

/// Largest number of series terms the arbitrary-precision path plans per time point.
pub const MAX_TERMS: u64 = 50_000_000;

/// Largest planned work per time point: terms × working bits (about a minute of computing).
pub const MAX_WORK: f64 = 2e10;

/// Result of [`solve_mp`].
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct ResponseMp {
    /// `y(t)`, correct to the digits asked for (relative)
    pub y: Vec<Float>,
    /// `ẏ(t)`
    pub ydot: Vec<Float>,
    /// verified bound on the absolute error of `y` (see [`solve_mp`], Accuracy)
    pub y_error: Vec<Float>,
    /// verified bound on the absolute error of `ẏ`
    pub ydot_error: Vec<Float>,
    /// series terms summed per point (last, most precise evaluation)
    pub terms: Vec<u64>,
    /// working precision of the final evaluation per point, bits
    pub working_bits: Vec<u32>,
}

/// `s₊` of the f64 parameters (fracosc-green's, the one precision-planning rate).
fn s_plus(m: f64, c: f64, k: f64, alpha: f64) -> f64 {
    fracosc_green::Oscillator::new(m, c, k, alpha.min(2.0 - f64::EPSILON))
        .map_or(f64::INFINITY, |p| fracosc_green::s_plus(&p))
}

/// Smallest `q` with `q ln(q / (e x)) ≥ b ln 2`: where `x^q / q!` has fallen `2^{−b}` below its
/// peak `e^x` (the number of powers a series of growth `x` needs at `b` bits).
fn powers_needed(x: f64, bits: f64) -> f64 {
    let target = bits * std::f64::consts::LN_2 + x;
    if x.is_nan() || x <= 0.0 {
        return 2.0;
    }
    let mut q = (std::f64::consts::E * x).max(1.0) * 2.0 + 2.0;
    for _ in 0..60 {
        let l = (q / (std::f64::consts::E * x)).ln().max(0.5);
        let next = (target / l).max(std::f64::consts::E * x + 2.0);
        if (next - q).abs() < 1.0 {
            q = next;
            break;
        }
        q = next;
    }
    q + 2.0
}

/// The precision plan of one point, checked against the limits before any summation.
#[derive(Debug, Clone, Copy)]
struct Plan {
    /// first working precision, bits
    bits: f64,
    /// growth rate `max(s₊, |λ|)`
    rate: f64,
}

fn budget(what: &'static str, planned: f64, limit: f64) -> Error {
    Error::Budget {
        what,
        planned,
        limit,
    }
}

/// Estimated terms of one point at `bits`: rows × powers per row × series.
fn terms_estimate(osc: &OscillatorMp, rate: f64, t: f64, bits: f64, series: f64) -> f64 {
    let two_minus_a = 2.0 - osc.alpha().to_f64();
    let powers = powers_needed(rate * t, bits);
    let rows = if osc.c().is_zero() {
        1.0
    } else {
        powers_needed(rate * t, bits) / two_minus_a + 1.0
    };
    rows * powers * series
}

fn check_budget(
    osc: &OscillatorMp,
    rate: f64,
    t: f64,
    bits: f64,
    series: f64,
) -> Result<(), Error> {
    if bits.is_nan() || bits > f64::from(MAX_WORKING_BITS) {
        return Err(budget(
            "working precision (bits)",
            bits,
            f64::from(MAX_WORKING_BITS),
        ));
    }
    let n = terms_estimate(osc, rate, t, bits, series);
    if n.is_nan() || n > MAX_TERMS as f64 {
        return Err(budget("series terms", n, MAX_TERMS as f64));
    }
    if n * bits > MAX_WORK {
        return Err(budget("work (terms x bits)", n * bits, MAX_WORK));
    }
    Ok(())
}

/// `y`, `ẏ` in arbitrary precision for closed-form forces, `digits` significant digits,
/// each verified.
///
/// `y = m y0 G' + m y1 G + Σ a_i S_2(t; λ_i)` (RL; Caputo: `y0 (1 − k ∫G)` for the `y0` term)
/// with the force written as `Σ a_i e^{λ_i t}` (`h^{vt+θ} = h^θ e^{v ln h · t}`,
/// `cos ωt = Re e^{iωt}`, `sin ωt = Im e^{iωt}`); each series is summed with its absolute
/// majorant (module `mp_series`).
///
/// # Errors
/// - [`Error::Digits`] unless `1 ≤ digits ≤ MAX_DIGITS`;
/// - [`Error::Time`] for a negative or non-finite time, [`Error::Parameter`] for a non-finite
///   `y0` or `y1`;
/// - [`Error::Budget`] before any summation when the planned working precision exceeds
///   [`MAX_WORKING_BITS`], the planned terms per point [`MAX_TERMS`], or terms × bits
///   [`MAX_WORK`] (the plan grows with `digits + 0.4343 max(s₊, |λ|) t`);
/// - [`Error::NotConverged`] when the digits cannot be verified within the limits.
///
/// # Accuracy
/// Every value is verified: the series are summed at a precision `p` where the rounding bound
/// `2^{2−p} (terms + chain + 64) A` (`A` the sum of the absolute terms) and the truncation
/// estimate are below `10^{−digits} |value| / 16`, then summed again at `p + max(32,
/// p/4)` bits with a deeper cutoff; the two must agree within `10^{−digits} |value|` together
/// with the bounds, else the precision is raised (up to 6 times within the limits) or the call
/// fails. [`ResponseMp::y_error`] is that verified bound (difference + rounding bound +
/// truncation estimate + rounding of the output). Agrees with
/// `tests/reference/response.json` to all 40 reference digits (tests).
///
/// # Examples
/// ```
/// use fracosc_response::{solve_mp, Derivative, ForceMp, OscillatorMp};
/// use rug::Float;
/// let p = 256;
/// let osc = OscillatorMp::new(Float::with_val(p, 1), Float::with_val(p, 20), Float::with_val(p, 400),
///     Float::with_val(p, rug::float::Constant::Pi) / 4u32)?;
/// let e = Float::with_val(p, 1).exp();
/// let f = ForceMp::exp(e, Float::with_val(p, -6), Float::with_val(p, 0))?;
/// let zero = Float::with_val(p, 0);
/// let r = solve_mp(&osc, &zero, &zero, Derivative::RiemannLiouville, &f, &[Float::with_val(p, 0.5)], 30)?;
/// let want = Float::with_val(p, Float::parse("2.0439443087960967722759523321e-4").unwrap());
/// assert!((Float::with_val(p, &r.y[0] - &want) / &want).abs() < 1e-28);
/// assert!(r.y_error[0] <= Float::with_val(p, &want * 1e-30f64));
/// # Ok::<(), fracosc_response::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Eq. 17–19, 25, 29–30 (Eq. 29's γ₂ corrected to `3 + 2n + (2−α)j`).
pub fn solve_mp(
    osc: &OscillatorMp,
    y0: &Float,
    y1: &Float,
    derivative: Derivative,
    force: &ForceMp,
    t: &[Float],
    digits: u32,
) -> Result<ResponseMp, Error> {
    if !(1..=MAX_DIGITS).contains(&digits) {
        return Err(Error::Digits {
            digits,
            allowed: "1 <= digits <= 10000",
        });
    }
    for (name, v) in [("y0", y0), ("y1", y1)] {
        if !v.is_finite() {
            return Err(Error::Parameter {
                name,
                value: v.to_f64(),
                allowed: "a finite initial value",
            });
        }
    }
    for ti in t {
        if !(ti.is_finite() && *ti >= 0) {
            return Err(Error::Time {
                value: ti.to_f64(),
                allowed: "a finite time t >= 0",
            });
        }
    }
    crate::kernel::supported(
        osc.m().to_f64(),
        osc.c().to_f64(),
        osc.k().to_f64(),
        osc.alpha().to_f64(),
    )?;
    let sp = s_plus(
        osc.m().to_f64(),
        osc.c().to_f64(),
        osc.k().to_f64(),
        osc.alpha().to_f64(),
    );
    let terms = build_terms(osc, y0, y1, derivative, force);
    // the polynomial part c0 + c1 t of y: Caputo y0 (1 − k ∫G), and for α > 1 also
    // y1 (t − k ∫∫G)
    let caputo_y1 = derivative == Derivative::Caputo && *osc.alpha() > 1;
    let constant = [
        match derivative {
            Derivative::Caputo => y0.clone(),
            Derivative::RiemannLiouville => Float::with_val(y0.prec(), 0),
        },
        if caputo_y1 {
            y1.clone()
        } else {
            Float::with_val(y1.prec(), 0)
        },
    ];
    let lam = terms.iter().map(|x| x.rate().abs_f64()).fold(0.0, f64::max);
    let rate = sp.max(lam);
    let series_count = terms.len().max(1) as f64 * 2.0;
    // plans first: a request over the limits at any point is refused before computing
    let mut plans = Vec::with_capacity(t.len());
    for ti in t {
        let tf = ti.to_f64();
        let cancel = if tf == 0.0 {
            0.0
        } else {
            rate * tf * std::f64::consts::LOG2_E
        };
        let bits = f64::from(fracosc_green::mp::bits_for(f64::from(digits))) + cancel + 32.0;
        check_budget(osc, rate, tf, bits, series_count)?;
        plans.push(Plan { bits, rate });
    }
    let mut out = ResponseMp {
        y: Vec::with_capacity(t.len()),
        ydot: Vec::with_capacity(t.len()),
        y_error: Vec::with_capacity(t.len()),
        ydot_error: Vec::with_capacity(t.len()),
        terms: Vec::with_capacity(t.len()),
        working_bits: Vec::with_capacity(t.len()),
    };
    for (ti, plan) in t.iter().zip(plans) {
        let v = point(
            osc,
            y0,
            y1,
            &constant,
            &terms,
            ti,
            digits,
            plan,
            series_count,
        )?;
        out.y.push(v.y);
        out.ydot.push(v.yd);
        out.y_error.push(v.y_err);
        out.ydot_error.push(v.yd_err);
        out.terms.push(v.terms);
        out.working_bits.push(v.bits);
    }
    Ok(out)
}

/// Which part of the complex series a term takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Part {
    Re,
    Im,
}

/// One contribution `coef · S_σ(t; λ)` to `y` (σ) and `ẏ` (σ − 1).
#[derive(Debug, Clone)]
struct Term {
    sigma_y: i32,
    rate: Rate,
    coef: Float,
    part: Part,
}

/// The contributions to `y`: the initial conditions and the force as `Σ a e^{λt}`. The
/// coefficient `h^θ` and the rate `v ln h` are computed per precision in [`Term::at`].
fn build_terms(
    osc: &OscillatorMp,
    y0: &Float,
    y1: &Float,
    derivative: Derivative,
    force: &ForceMp,
) -> Vec<TermSpec> {
    let mut v = Vec::new();
    if !y1.is_zero() {
        if derivative == Derivative::Caputo && *osc.alpha() > 1 {
            // Caputo, 1 < α < 2: m y1 G + c y1 ∫H = y1 (t − k ∫∫G)
            if !osc.k().is_zero() {
                v.push(TermSpec::Ic {
                    sigma_y: 3,
                    coef: Coef::MinusKTimes(y1.clone()),
                });
            }
        } else {
            v.push(TermSpec::Ic {
                sigma_y: 1,
                coef: Coef::MTimes(y1.clone()),
            });
        }
    }
    if !y0.is_zero() {
        match derivative {
            Derivative::RiemannLiouville => v.push(TermSpec::Ic {
                sigma_y: 0,
                coef: Coef::MTimes(y0.clone()),
            }),
            Derivative::Caputo => {
                if !osc.k().is_zero() {
                    v.push(TermSpec::Ic {
                        sigma_y: 2,
                        coef: Coef::MinusKTimes(y0.clone()),
                    });
                }
            }
        }
    }
    match &force.0 {
        ForceRepr::None => {}
        ForceRepr::Exp { h, v: rate, theta } => {
            // |λ| for the plan only; the exact λ is formed per precision
            let lam = rate.to_f64() * h.to_f64().ln();
            let lam = if lam.is_finite() { lam } else { f64::INFINITY };
            v.push(TermSpec::Exp {
                h: h.clone(),
                v: rate.clone(),
                theta: theta.clone(),
                rate: Rate::Real(Float::with_val(53, lam)),
            })
        }
        ForceRepr::Harmonic {
            kind,
            omega,
            amplitude,
        } => {
            if !amplitude.is_zero() {
                v.push(TermSpec::Harmonic {
                    part: match kind {
                        HarmonicKind::Cos => Part::Re,
                        HarmonicKind::Sin => Part::Im,
                    },
                    omega: omega.clone(),
                    amplitude: amplitude.clone(),
                    rate: Rate::Imag(omega.clone()),
                })
            }
        }
    }
    v
}

#[derive(Debug, Clone)]
enum Coef {
    MTimes(Float),
    MinusKTimes(Float),
}

#[derive(Debug, Clone)]
enum TermSpec {
    Ic {
        sigma_y: i32,
        coef: Coef,
    },
    Exp {
        h: Float,
        v: Float,
        theta: Float,
        rate: Rate,
    },
    Harmonic {
        part: Part,
        omega: Float,
        amplitude: Float,
        rate: Rate,
    },
}

impl TermSpec {
    fn rate(&self) -> &Rate {
        match self {
            TermSpec::Ic { .. } => &Rate::Zero,
            TermSpec::Exp { rate, .. } | TermSpec::Harmonic { rate, .. } => rate,
        }
    }
    /// The term at precision `p`.
    fn at(&self, osc: &OscillatorMp, p: u32) -> Term {
        match self {
            TermSpec::Ic { sigma_y, coef } => Term {
                sigma_y: *sigma_y,
                rate: Rate::Zero,
                coef: match coef {
                    Coef::MTimes(x) => Float::with_val(p, osc.m() * x),
                    Coef::MinusKTimes(x) => -Float::with_val(p, osc.k() * x),
                },
                part: Part::Re,
            },
            TermSpec::Exp { h, v, theta, .. } => {
                let hp = Float::with_val(p, h);
                let lnh = Float::with_val(p, hp.ln_ref());
                let lam = Float::with_val(p, v * &lnh);
                let coef = Float::with_val(p, &lnh * theta).exp();
                Term {
                    sigma_y: 2,
                    rate: Rate::Real(lam),
                    coef,
                    part: Part::Re,
                }
            }
            TermSpec::Harmonic {
                part,
                omega,
                amplitude,
                ..
            } => Term {
                sigma_y: 2,
                rate: Rate::Imag(Float::with_val(p, omega)),
                coef: Float::with_val(p, amplitude),
                part: *part,
            },
        }
    }
}

/// One evaluation of `y`, `ẏ` at precision `p`.
struct Eval {
    y: Float,
    yd: Float,
    /// rounding bound + truncation estimate of `y`, `ẏ`
    y_bound: Float,
    yd_bound: Float,
    terms: u64,
}

fn eval_at(
    osc: &OscillatorMp,
    constant: &[Float; 2],
    specs: &[TermSpec],
    t: &Float,
    p: u32,
    rate: f64,
    cutoff_bits: f64,
) -> Result<Eval, Error> {
    let limits = Limits {
        rate,
        cutoff_bits,
        max_terms: MAX_TERMS,
    };
    let mut y = Float::with_val(p, 0);
    let mut yd = Float::with_val(p, 0);
    let mut y_bound = Float::with_val(64, 0);
    let mut yd_bound = Float::with_val(64, 0);
    let mut terms = 0;
    // Caputo: y = y0 (1 − k ∫G) + y1 (t − k ∫∫G) (α > 1) + …; the polynomial is exact
    y += &constant[0];
    y += Float::with_val(constant[1].prec() + t.prec(), &constant[1] * t);
    yd += &constant[1];
    for spec in specs {
        let term = spec.at(osc, p);
        for (sigma, into_y) in [(term.sigma_y, true), (term.sigma_y - 1, false)] {
            let s = series(osc, sigma, t, &term.rate, p, limits)?;
            terms += s.terms;
            let val = match term.part {
                Part::Re => &s.re,
                Part::Im => &s.im,
            };
            let contrib = Float::with_val(p, val * &term.coef);
            let c_abs = Float::with_val(64, term.coef.abs_ref());
            let mut bound = Float::with_val(64, s.rounding_bound() + &s.tail);
            bound *= &c_abs;
            // rounding of the coefficient (2 u relative), the product and the sum
            let mut extra = Float::with_val(64, &s.abs * &c_abs);
            extra <<= 3i32;
            extra >>= p as i32;
            bound += extra;
            if into_y {
                y += contrib;
                y_bound += bound;
            } else {
                yd += contrib;
                yd_bound += bound;
            }
        }
    }
    Ok(Eval {
        y,
        yd,
        y_bound,
        yd_bound,
        terms,
    })
}

/// A verified point.
struct PointValue {
    y: Float,
    yd: Float,
    y_err: Float,
    yd_err: Float,
    terms: u64,
    bits: u32,
}

/// Bits needed so that `bound(p) ≤ tol / 16`, from an evaluation at `p` (the bound scales as
/// `2^{−p}`).
fn bits_needed(bound: &Float, value: &Float, digits: u32, p: u32) -> f64 {
    if bound.is_zero() {
        return 0.0;
    }
    let lb = log2(bound);
    let lv = log2(value);
    if lv == f64::NEG_INFINITY {
        // a zero value: ask for as many bits again as the bound suggests, the limits stop it
        return f64::from(p) * 2.0;
    }
    let ltol = lv - f64::from(digits) * std::f64::consts::LOG2_10 - 4.0;
    f64::from(p) + (lb - ltol).max(0.0)
}

fn log2(x: &Float) -> f64 {
    if x.is_zero() {
        return f64::NEG_INFINITY;
    }
    let e = x.get_exp().map_or(0.0, f64::from);
    // x = mant · 2^e with 0.5 ≤ |mant| < 1
    let mant = Float::with_val(53, x >> e as i32).abs().to_f64();
    e + mant.log2()
}

#[allow(clippy::too_many_arguments)]
fn point(
    osc: &OscillatorMp,
    y0: &Float,
    y1: &Float,
    constant: &[Float; 2],
    specs: &[TermSpec],
    t: &Float,
    digits: u32,
    plan: Plan,
    series_count: f64,
) -> Result<PointValue, Error> {
    let out_bits = fracosc_green::mp::bits_for(f64::from(digits));
    let tf = t.to_f64();
    if t.is_zero() || specs.is_empty() {
        // y(0) = y0, ẏ(0) = y1 under both conventions; no terms: y ≡ y0 + y1 t (Caputo
        // with k = 0; y1 only for α > 1) or 0 — exact
        let (y, yd) = if t.is_zero() {
            (
                Float::with_val(out_bits.max(y0.prec()), y0),
                Float::with_val(out_bits.max(y1.prec()), y1),
            )
        } else {
            let lin = Float::with_val(constant[1].prec() + t.prec(), &constant[1] * t);
            let y = Float::with_val(
                out_bits.max(constant[0].prec()).max(lin.prec()) + 1,
                &constant[0] + &lin,
            );
            (
                y,
                Float::with_val(out_bits.max(constant[1].prec()), &constant[1]),
            )
        };
        return Ok(PointValue {
            y,
            yd,
            y_err: Float::with_val(64, 0),
            yd_err: Float::with_val(64, 0),
            terms: 0,
            bits: out_bits,
        });
    }
    // inputs are used exactly: never below their own precision
    let input_prec = [osc.m(), osc.c(), osc.k(), osc.alpha(), t, y0]
        .iter()
        .map(|x| x.prec())
        .max()
        .unwrap_or(64);
    let mut p = plan.bits.max(f64::from(input_prec));
    for _attempt in 0..6 {
        check_budget(osc, plan.rate, tf, p, series_count)?;
        let pb = p.ceil() as u32;
        let r1 = eval_at(osc, constant, specs, t, pb, plan.rate, f64::from(pb) + 8.0)?;
        let need = bits_needed(&r1.y_bound, &r1.y, digits, pb).max(bits_needed(
            &r1.yd_bound,
            &r1.yd,
            digits,
            pb,
        ));
        if need > f64::from(pb) {
            p = need + 16.0;
            continue;
        }
        // verification at a higher precision with a deeper cutoff
        let p2 = pb + (pb / 4).max(32);
        check_budget(osc, plan.rate, tf, f64::from(p2), series_count)?;
        let r2 = eval_at(osc, constant, specs, t, p2, plan.rate, f64::from(p2) + 8.0)?;
        let verify = |v1: &Float, v2: &Float, b2: &Float| -> (bool, Float) {
            let diff = Float::with_val(64, v1 - v2).abs();
            let out_round = Float::with_val(64, v2.abs_ref()) >> (out_bits as i32 - 1);
            let err = diff + b2 + out_round;
            let mut tol = Float::with_val(64, v2.abs_ref());
            tol /= Float::with_val(64, 10u32).pow(digits);
            (err <= tol && !v2.is_zero(), err)
        };
        let (ok_y, ey) = verify(&r1.y, &r2.y, &r2.y_bound);
        let (ok_yd, eyd) = verify(&r1.yd, &r2.yd, &r2.yd_bound);
        if ok_y && ok_yd {
            let y = Float::with_val(out_bits, &r2.y);
            let yd = Float::with_val(out_bits, &r2.yd);
            if !(y.is_finite() && yd.is_finite() && ey.is_finite() && eyd.is_finite()) {
                break;
            }
            return Ok(PointValue {
                y,
                yd,
                y_err: ey,
                yd_err: eyd,
                terms: r2.terms,
                bits: p2,
            });
        }
        // disagreement: raise the precision by at least the bits missing
        p = f64::from(p2) * 1.5;
    }
    Err(Error::NotConverged {
        what: "arbitrary-precision series (digits not verified)",
        steps: 6,
        estimate: f64::from(digits),
        wanted: f64::from(digits),
    })
}
