//! The f64-or-arbitrary-precision decision in one place.
//!
//! A caller states its inputs exactly ([`Real`]: an f64 used in double precision together
//! with, where it has one, the exact value as a rug `Float`) and the number of correct
//! significant digits it wants. Up to [`F64_DIGITS`] digits the f64 algorithms answer (and,
//! where they cannot, the verified arbitrary-precision path at 17 digits, rounded once to
//! f64); above, the arbitrary-precision path answers from the exact inputs. Values come back
//! as a [`Number`]: an f64 or a verified rug `Float`.
//!
//! # Examples
//! ```
//! use fracosc::{Kernel, Parallelism, digits::{GreenTo, Number, Real}};
//! use rug::Float;
//! let alpha = Real::new(std::f64::consts::FRAC_PI_4, Float::with_val(200, rug::float::Constant::Pi) / 4u32);
//! let g = GreenTo::new(&Real::from_f64(1.0), &Real::from_f64(20.0), &Real::from_f64(400.0), &alpha,
//!     Kernel::G, 30)?;
//! let v = g.eval(&[Real::from_f64(50.0)], Parallelism::Sequential)?;
//! let Number::Mp(x) = &v[0] else { unreachable!() };
//! assert_eq!(x.to_string_radix(10, Some(20)), "2.1454392640485921033e-8");
//! # Ok::<(), fracosc::Error>(())
//! ```

use crate::{
    Error, Forcing, InitialConditions, Kernel, Method, MethodUsed, Oscillator, Parallelism,
};
use crate::{ForceKind, HarmonicKind};
use num_complex::Complex64;
use rayon::prelude::*;
use rug::{Complex, Float};

/// Most digits answered by the f64 algorithms; more are computed in arbitrary precision.
pub const F64_DIGITS: u32 = 15;

/// Digits of the arbitrary-precision answer that stands in for an f64 value the f64
/// algorithms cannot give (rounded once to f64).
const FALLBACK_DIGITS: u32 = 17;

/// A real input: its f64 value (used by the f64 algorithms) and, where known, its exact
/// value (used above [`F64_DIGITS`] digits). Without an exact value the f64 is taken as the
/// exact binary number it is.
#[derive(Debug, Clone, PartialEq)]
pub struct Real {
    f: f64,
    exact: Option<Float>,
}

impl Real {
    /// The f64 `x`, exact as the binary number it is.
    ///
    /// # Examples
    /// ```
    /// let x = fracosc::digits::Real::from_f64(0.5);
    /// assert_eq!(x.to_float(), 0.5);
    /// ```
    pub fn from_f64(x: f64) -> Real {
        Real { f: x, exact: None }
    }

    /// A value known exactly (`exact`, at its own precision) whose f64 form is `approx`
    /// (e.g. `pi/4` evaluated in f64 next to π/4 at 200 bits).
    ///
    /// # Examples
    /// ```
    /// use rug::Float;
    /// let x = fracosc::digits::Real::new(0.1, Float::with_val(200, Float::parse("0.1").unwrap()));
    /// assert_eq!(x.to_f64(), 0.1);
    /// assert_ne!(x.to_float(), 0.1); // the decimal 0.1, not the double nearest it
    /// ```
    pub fn new(approx: f64, exact: Float) -> Real {
        Real {
            f: approx,
            exact: Some(exact),
        }
    }

    /// The value used by the f64 algorithms.
    ///
    /// # Examples
    /// ```
    /// assert_eq!(fracosc::digits::Real::from_f64(2.5).to_f64(), 2.5);
    /// ```
    pub fn to_f64(&self) -> f64 {
        self.f
    }

    /// The exact value (the f64 itself, at 53 bits, when no exact value was given).
    ///
    /// # Examples
    /// ```
    /// assert_eq!(fracosc::digits::Real::from_f64(2.5).to_float(), 2.5);
    /// ```
    pub fn to_float(&self) -> Float {
        match &self.exact {
            Some(x) => x.clone(),
            None => Float::with_val(53, self.f),
        }
    }

    fn prec(&self) -> u32 {
        self.exact.as_ref().map_or(53, Float::prec)
    }
}

/// A computed value: in f64 (at most [`F64_DIGITS`] digits asked for) or a verified
/// arbitrary-precision value carrying the digits asked for.
#[derive(Debug, Clone, PartialEq)]
pub enum Number {
    /// A double-precision value.
    F64(f64),
    /// A verified arbitrary-precision value.
    Mp(Float),
}

impl Number {
    /// The value rounded to f64.
    ///
    /// # Examples
    /// ```
    /// use fracosc::digits::Number;
    /// assert_eq!(Number::Mp(rug::Float::with_val(64, 1.5)).to_f64(), 1.5);
    /// ```
    pub fn to_f64(&self) -> f64 {
        match self {
            Number::F64(x) => *x,
            Number::Mp(x) => x.to_f64(),
        }
    }
}

fn green_par(par: Parallelism) -> fracosc_green::Parallelism {
    match par {
        Parallelism::Sequential => fracosc_green::Parallelism::Sequential,
        Parallelism::Rayon => fracosc_green::Parallelism::Rayon,
    }
}

fn check_digits(digits: u32) -> Result<(), Error> {
    if (1..=fracosc_green::mp::MAX_DIGITS).contains(&digits) {
        Ok(())
    } else {
        Err(Error::Green(fracosc_green::Error::InvalidDigits {
            digits,
            min: 1,
            max: fracosc_green::mp::MAX_DIGITS,
        }))
    }
}

enum GreenHow {
    F64(Box<fracosc_green::Green>, fracosc_green::mp::OscillatorMp),
    Mp(fracosc_green::mp::OscillatorMp),
}

/// A Green's-function kernel prepared for a digits target: build once, evaluate in batches.
pub struct GreenTo {
    kernel: Kernel,
    digits: u32,
    how: GreenHow,
}

impl std::fmt::Debug for GreenTo {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GreenTo")
            .field("kernel", &self.kernel)
            .field("digits", &self.digits)
            .finish_non_exhaustive()
    }
}

impl GreenTo {
    /// Prepares `kernel` of `1/(m s² + c s^α + k)` for `digits` correct significant digits.
    ///
    /// # Errors
    /// [`Error::Green`] for invalid parameters or digits outside
    /// 1..=[`fracosc_green::mp::MAX_DIGITS`].
    ///
    /// # Examples
    /// ```
    /// use fracosc::{Kernel, Parallelism, digits::{GreenTo, Number, Real}};
    /// let r = Real::from_f64;
    /// let g = GreenTo::new(&r(1.0), &r(20.0), &r(400.0), &r(0.5), Kernel::DG, 15)?;
    /// assert_eq!(g.eval(&[r(0.0)], Parallelism::Sequential)?, vec![Number::F64(1.0)]);
    /// # Ok::<(), fracosc::Error>(())
    /// ```
    pub fn new(
        m: &Real,
        c: &Real,
        k: &Real,
        alpha: &Real,
        kernel: Kernel,
        digits: u32,
    ) -> Result<GreenTo, Error> {
        check_digits(digits)?;
        let exact = || {
            fracosc_green::mp::OscillatorMp::new(
                m.to_float(),
                c.to_float(),
                k.to_float(),
                alpha.to_float(),
            )
        };
        let how = if digits <= F64_DIGITS {
            let p = fracosc_green::Oscillator::new(m.f, c.f, k.f, alpha.f)?;
            GreenHow::F64(Box::new(fracosc_green::Green::new(p)?), exact()?)
        } else {
            GreenHow::Mp(exact()?)
        };
        Ok(GreenTo {
            kernel,
            digits,
            how,
        })
    }

    /// The kernel at every `t`: f64 values up to [`F64_DIGITS`] digits (times beyond the f64
    /// evaluator's range through the verified arbitrary-precision path at 17 digits, rounded
    /// once), verified arbitrary-precision values above. Results do not depend on `par`.
    ///
    /// # Errors
    /// [`Error::Green`] for a negative or non-finite time, or an arbitrary-precision value
    /// beyond its budget or not verified; [`Error::Accuracy`] when a value the f64 path asked
    /// the arbitrary-precision path for is outside the f64 range.
    ///
    /// # Examples
    /// ```
    /// use fracosc::{Kernel, Parallelism, digits::{GreenTo, Real}};
    /// let r = Real::from_f64;
    /// let g = GreenTo::new(&r(1.0), &r(20.0), &r(400.0), &r(0.5), Kernel::G, 15)?;
    /// let ts = [r(0.5), r(1.0)];
    /// assert_eq!(g.eval(&ts, Parallelism::Sequential)?, g.eval(&ts, Parallelism::Rayon)?);
    /// # Ok::<(), fracosc::Error>(())
    /// ```
    pub fn eval(&self, t: &[Real], par: Parallelism) -> Result<Vec<Number>, Error> {
        let gp = green_par(par);
        match &self.how {
            GreenHow::F64(g, pm) => {
                let tmax = g.t_max();
                let ts: Vec<f64> = t.iter().map(|x| x.f).collect();
                if ts.iter().all(|&x| x <= tmax) {
                    return Ok(g
                        .eval_batch(&ts, self.kernel, gp)?
                        .into_iter()
                        .map(Number::F64)
                        .collect());
                }
                let one = |x: &Real| -> Result<Number, Error> {
                    if x.f <= tmax {
                        return Ok(Number::F64(g.eval(x.f, self.kernel)?));
                    }
                    let v = fracosc_green::mp::eval(
                        pm,
                        &x.to_float(),
                        self.kernel,
                        FALLBACK_DIGITS,
                        fracosc_green::mp::Method::Auto,
                    )?;
                    let f = v.value.to_f64();
                    if f.is_finite() {
                        Ok(Number::F64(f))
                    } else {
                        Err(Error::Accuracy(format!(
                            "the value at t = {} is outside the f64 range; more than 15 digits compute it in arbitrary precision",
                            x.f
                        )))
                    }
                };
                match par {
                    Parallelism::Sequential => t.iter().map(one).collect(),
                    Parallelism::Rayon => t.par_iter().map(one).collect(),
                }
            }
            GreenHow::Mp(p) => {
                let ts: Vec<Float> = t.iter().map(Real::to_float).collect();
                Ok(fracosc_green::mp::eval_batch(
                    p,
                    &ts,
                    self.kernel,
                    self.digits,
                    fracosc_green::mp::Method::Auto,
                    gp,
                )?
                .into_iter()
                .map(|v| Number::Mp(v.value))
                .collect())
            }
        }
    }
}

/// The Green's-function `kernel` at the times `t` to `digits` digits: [`GreenTo::new`] then
/// [`GreenTo::eval`].
///
/// # Errors
/// As [`GreenTo::new`] and [`GreenTo::eval`].
///
/// # Accuracy
/// f64: as [`crate::green()`]; above 15 digits: the digits asked for, verified.
///
/// # Examples
/// ```
/// use fracosc::{Kernel, Parallelism, digits::{Number, Real}};
/// let r = Real::from_f64;
/// let v = fracosc::digits::green_to(&r(1.0), &r(0.0), &r(1.0), &r(0.5), Kernel::DG, &[r(0.0)], 20,
///     Parallelism::Sequential)?;
/// assert_eq!(v[0].to_f64(), 1.0);
/// assert!(matches!(v[0], Number::Mp(_)));
/// # Ok::<(), fracosc::Error>(())
/// ```
#[allow(clippy::too_many_arguments)]
pub fn green_to(
    m: &Real,
    c: &Real,
    k: &Real,
    alpha: &Real,
    kernel: Kernel,
    t: &[Real],
    digits: u32,
    par: Parallelism,
) -> Result<Vec<Number>, Error> {
    GreenTo::new(m, c, k, alpha, kernel, digits)?.eval(t, par)
}

/// The parameters of a Mittag-Leffler evaluation: `E^{(j)}_{α,β}` or, with `gamma`, the
/// derivative of the Prabhakar function `E^γ_{α,β}`.
#[derive(Debug, Clone, PartialEq)]
pub struct MlParams {
    /// α > 0.
    pub alpha: Real,
    /// Real β.
    pub beta: Real,
    /// γ > 0 (the three-parameter function) or `None` (γ = 1).
    pub gamma: Option<Real>,
    /// Order of the derivative in z.
    pub deriv: u32,
}

/// A complex point with exact parts.
#[derive(Debug, Clone, PartialEq)]
pub struct ComplexReal {
    /// Real part.
    pub re: Real,
    /// Imaginary part.
    pub im: Real,
}

/// `E^{(j)}_{α,β}(z)` (or the Prabhakar function) at every `z` to `digits` digits, as
/// `(re, im)` pairs: f64 up to [`F64_DIGITS`] digits (parameters beyond the f64 algorithms'
/// domain through the verified arbitrary-precision path at 17 digits, rounded once),
/// verified arbitrary precision above, from the exact inputs. Results do not depend on `par`.
///
/// # Errors
/// [`Error::Special`] for invalid parameters, a domain neither path reaches, or a value that
/// cannot be verified; [`Error::Accuracy`] when a value is outside the f64 range of an f64
/// answer.
///
/// # Accuracy
/// f64: within 100 κ·eps (see `fracosc_special`); above 15 digits: the digits asked for.
///
/// # Examples
/// ```
/// use fracosc::{Parallelism, digits::{ComplexReal, MlParams, Real}};
/// let r = Real::from_f64;
/// let p = MlParams { alpha: r(1.0), beta: r(1.0), gamma: None, deriv: 0 };
/// let z = [ComplexReal { re: r(1.0), im: r(0.0) }];
/// let v = fracosc::digits::ml_to(&p, &z, 15, Parallelism::Sequential)?;
/// assert!((v[0].0.to_f64() - std::f64::consts::E).abs() < 1e-15);
/// # Ok::<(), fracosc::Error>(())
/// ```
pub fn ml_to(
    p: &MlParams,
    z: &[ComplexReal],
    digits: u32,
    par: Parallelism,
) -> Result<Vec<(Number, Number)>, Error> {
    use fracosc_special as sp;
    if digits <= F64_DIGITS {
        let (a, b, g) = (p.alpha.f, p.beta.f, p.gamma.as_ref().map(|g| g.f));
        let one = |zc: &ComplexReal| -> Result<(Number, Number), Error> {
            let z = Complex64::new(zc.re.f, zc.im.f);
            let v = match g {
                None => sp::ml_deriv(a, b, p.deriv, z),
                Some(g) => sp::prabhakar_deriv(a, b, g, p.deriv, z),
            };
            let v = match v {
                // beyond the f64 algorithms' domain: the verified rug path at 17 digits,
                // rounded once; where that cannot reach it either, the domain error stands
                Err(e @ sp::Error::OutOfDomain { .. }) => {
                    ml_as_f64(a, b, g, p.deriv, z).map_err(|_| Error::Special(e))??
                }
                other => other?,
            };
            Ok((Number::F64(v.re), Number::F64(v.im)))
        };
        return match par {
            Parallelism::Sequential => z.iter().map(one).collect(),
            Parallelism::Rayon => z.par_iter().with_min_len(16).map(one).collect(),
        };
    }
    let (al, be) = (p.alpha.to_float(), p.beta.to_float());
    let ga = p.gamma.as_ref().map(Real::to_float);
    let one = |zc: &ComplexReal| -> Result<(Number, Number), Error> {
        let prec = zc.re.prec().max(zc.im.prec());
        let z = Complex::with_val(prec, (zc.re.to_float(), zc.im.to_float()));
        let v = sp::mp::ml(&al, &be, ga.as_ref(), p.deriv, &z, digits)?;
        let (re, im) = v.value.into_real_imag();
        Ok((Number::Mp(re), Number::Mp(im)))
    };
    match par {
        Parallelism::Sequential => z.iter().map(one).collect(),
        Parallelism::Rayon => z.par_iter().map(one).collect(),
    }
}

/// The rug path at 17 digits from f64 inputs taken as exact binary numbers, rounded once.
/// The outer error is the rug path's; the inner one says the value is outside the f64 range.
fn ml_as_f64(
    alpha: f64,
    beta: f64,
    gamma: Option<f64>,
    j: u32,
    z: Complex64,
) -> Result<Result<Complex64, Error>, fracosc_special::Error> {
    let prec = 64;
    let f = |x: f64| Float::with_val(prec, x);
    let zc = Complex::with_val(prec, (z.re, z.im));
    let v = fracosc_special::mp::ml(
        &f(alpha),
        &f(beta),
        gamma.map(f).as_ref(),
        j,
        &zc,
        FALLBACK_DIGITS,
    )?;
    let out = Complex64::new(v.value.real().to_f64(), v.value.imag().to_f64());
    if out.re.is_finite() && out.im.is_finite() {
        Ok(Ok(out))
    } else {
        Ok(Err(Error::Accuracy(format!(
            "the value at z = {:e}{:+e}i is outside the f64 range; more than 15 digits compute it in arbitrary precision",
            z.re, z.im
        ))))
    }
}

/// The oscillator's parameters, exact.
#[derive(Debug, Clone, PartialEq)]
pub struct OscillatorExact {
    /// Mass m > 0.
    pub m: Real,
    /// Damping c ≥ 0.
    pub c: Real,
    /// Stiffness k ≥ 0.
    pub k: Real,
    /// Order 0 < α < 2.
    pub alpha: Real,
}

/// A force with exact parameters where an arbitrary-precision path exists.
#[derive(Debug, Clone)]
pub enum ForcingExact {
    /// A force computed in f64 only above its closed forms (formula, samples), or a closed
    /// form whose f64 parameters are taken as exact binary numbers.
    F64(Forcing),
    /// `f = h^(v t + θ)`.
    Exp {
        /// base h > 0
        h: Real,
        /// rate v
        v: Real,
        /// offset θ
        theta: Real,
    },
    /// `f = A sin(ωt)` or `A cos(ωt)`.
    Harmonic {
        /// sin or cos
        kind: HarmonicKind,
        /// ω
        omega: Real,
        /// A
        amplitude: Real,
    },
}

impl ForcingExact {
    /// The f64 force (validated by its constructor).
    fn f64(&self) -> Result<Forcing, Error> {
        Ok(match self {
            ForcingExact::F64(f) => f.clone(),
            ForcingExact::Exp { h, v, theta } => Forcing::exp(h.f, v.f, theta.f)?,
            ForcingExact::Harmonic {
                kind,
                omega,
                amplitude,
            } => Forcing::harmonic(*kind, omega.f, amplitude.f)?,
        })
    }

    fn mp(&self, digits: u32) -> Result<fracosc_response::ForceMp, Error> {
        let fl = |x: f64| Float::with_val(53, x);
        Ok(match self {
            ForcingExact::Exp { h, v, theta } => {
                fracosc_response::ForceMp::exp(h.to_float(), v.to_float(), theta.to_float())?
            }
            ForcingExact::Harmonic {
                kind,
                omega,
                amplitude,
            } => {
                fracosc_response::ForceMp::harmonic(*kind, omega.to_float(), amplitude.to_float())?
            }
            ForcingExact::F64(f) => match f.kind() {
                ForceKind::None => fracosc_response::ForceMp::none(),
                ForceKind::Exp { h, v, theta } => {
                    fracosc_response::ForceMp::exp(fl(h), fl(v), fl(theta))?
                }
                ForceKind::Harmonic {
                    kind,
                    omega,
                    amplitude,
                } => fracosc_response::ForceMp::harmonic(kind, fl(omega), fl(amplitude))?,
                _ => {
                    return Err(Error::DigitsUnsupported {
                        digits,
                        what: "formula and sampled forces",
                        supported: crate::DIGITS_SUPPORTED,
                    });
                }
            },
        })
    }
}

/// A response at a digits target: values as [`Number`]s with per-point error bounds.
#[derive(Debug, Clone, PartialEq)]
pub struct SolutionExact {
    /// `y(t)`.
    pub y: Vec<Number>,
    /// `ẏ(t)`.
    pub ydot: Vec<Number>,
    /// Bound (arbitrary precision: verified) or estimate (f64, see [`crate::solve`]) of the
    /// absolute error of `y`, rounded up to f64 (infinite only where the bound itself is
    /// beyond the f64 range).
    pub y_error: Vec<f64>,
    /// The same for `ẏ`.
    pub ydot_error: Vec<f64>,
    /// The method used.
    pub method: MethodUsed,
}

/// [`crate::solve_to`] from exact inputs: in f64 up to [`F64_DIGITS`] digits (from the f64
/// values), to `digits` verified digits above (from the exact values: a 40-digit decimal
/// parameter keeps its 40 digits), values beyond the f64 range included.
///
/// # Errors
/// As [`crate::solve_to`], except that a verified value beyond the f64 range is returned.
///
/// # Accuracy
/// As [`crate::solve_to`].
///
/// # Examples
/// ```
/// use fracosc::{Derivative, Method, Parallelism, digits::{ForcingExact, Number, OscillatorExact, Real}};
/// use rug::Float;
/// let r = Real::from_f64;
/// let pi4 = Real::new(std::f64::consts::FRAC_PI_4, Float::with_val(200, rug::float::Constant::Pi) / 4u32);
/// let osc = OscillatorExact { m: r(1.0), c: r(20.0), k: r(400.0), alpha: pi4 };
/// let e = Real::new(std::f64::consts::E, Float::with_val(200, 1u32).exp());
/// let f = ForcingExact::Exp { h: e, v: r(-6.0), theta: r(0.0) };
/// let s = fracosc::digits::solve_exact(&osc, &r(0.0), &r(0.0), Derivative::RiemannLiouville, &f,
///     &Method::Auto, 30, &[r(0.5)], Parallelism::Sequential)?;
/// let Number::Mp(y) = &s.y[0] else { unreachable!() };
/// // reference (mpmath, 40 digits): 2.043944308796096772275952332196338723257e-4
/// assert_eq!(y.to_string_radix(10, Some(30)), "2.04394430879609677227595233220e-4");
/// # Ok::<(), fracosc::Error>(())
/// ```
#[allow(clippy::too_many_arguments)]
pub fn solve_exact(
    osc: &OscillatorExact,
    y0: &Real,
    y1: &Real,
    derivative: crate::Derivative,
    forcing: &ForcingExact,
    method: &Method,
    digits: u32,
    t: &[Real],
    par: Parallelism,
) -> Result<SolutionExact, Error> {
    let o = Oscillator::new(osc.m.f, osc.c.f, osc.k.f, osc.alpha.f)?;
    let ic = InitialConditions::new(y0.f, y1.f, derivative)?;
    let f = forcing.f64()?;
    if digits <= F64_DIGITS {
        let tf: Vec<f64> = t.iter().map(|x| x.f).collect();
        let r = crate::solve(&o, &ic, &f, method, &tf, par)?;
        return Ok(SolutionExact {
            y: r.y.into_iter().map(Number::F64).collect(),
            ydot: r.ydot.into_iter().map(Number::F64).collect(),
            y_error: r.y_error,
            ydot_error: r.ydot_error,
            method: r.method,
        });
    }
    if !matches!(method, Method::Auto | Method::ClosedForm) {
        return Err(Error::DigitsUnsupported {
            digits,
            what: "this method",
            supported: crate::DIGITS_SUPPORTED,
        });
    }
    let fm = forcing.mp(digits)?;
    let om = fracosc_response::OscillatorMp::new(
        osc.m.to_float(),
        osc.c.to_float(),
        osc.k.to_float(),
        osc.alpha.to_float(),
    )?;
    let ts: Vec<Float> = t.iter().map(Real::to_float).collect();
    let r = fracosc_response::solve_mp(
        &om,
        &y0.to_float(),
        &y1.to_float(),
        derivative,
        &fm,
        &ts,
        digits,
    )?;
    let up = |v: &[Float]| -> Vec<f64> {
        v.iter()
            .map(|e| e.to_f64_round(rug::float::Round::Up))
            .collect()
    };
    Ok(SolutionExact {
        y_error: up(&r.y_error),
        ydot_error: up(&r.ydot_error),
        y: r.y.into_iter().map(Number::Mp).collect(),
        ydot: r.ydot.into_iter().map(Number::Mp).collect(),
        method: MethodUsed::ClosedForm,
    })
}
