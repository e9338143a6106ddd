//! Arbitrary-precision (rug) frequency response and damper element, verified by computing
//! at two precisions and raising the precision until the requested digits agree.

use crate::{Error, OscillatorMp};
use rug::Float;

/// Largest number of digits accepted by the arbitrary-precision functions of this crate (the
/// shared request limit).
pub use fracosc_precision::MAX_REQUEST_DIGITS as MAX_DIGITS;

/// Largest working precision the precision ladder may reach (bits).
const MAX_BITS: u32 = 1 << 17;

/// The parameters as exact rug values (any precision).
#[derive(Debug, Clone)]
pub(crate) struct Exact {
    pub m: Float,
    pub c: Float,
    pub k: Float,
    pub alpha: Float,
}

impl Exact {
    pub(crate) fn from_f64(m: f64, c: f64, k: f64, alpha: f64) -> Exact {
        let f = |x: f64| Float::with_val(53, x);
        Exact {
            m: f(m),
            c: f(c),
            k: f(k),
            alpha: f(alpha),
        }
    }

    pub(crate) fn from_mp(p: &OscillatorMp) -> Exact {
        Exact {
            m: p.m().clone(),
            c: p.c().clone(),
            k: p.k().clone(),
            alpha: p.alpha().clone(),
        }
    }

    /// `sin(απ/2)`, `cos(απ/2)` at `prec` bits (exact zero of cos at α = 1).
    pub(crate) fn sin_cos(&self, prec: u32) -> (Float, Float) {
        let h = Float::with_val(prec.max(self.alpha.prec()) + 1, &self.alpha) / 2u32;
        (
            Float::with_val(prec, h.sin_pi_ref()),
            Float::with_val(prec, h.cos_pi_ref()),
        )
    }

    /// `c ω^α` at `prec` bits.
    pub(crate) fn damper(&self, w: &Float, prec: u32) -> Float {
        if self.c.is_zero() || w.is_zero() {
            return Float::with_val(prec, 0);
        }
        let p = Float::with_val(prec, rug::ops::Pow::pow(w, &self.alpha));
        p * &self.c
    }

    /// `Re P(iω)`, `Im P(iω)` at `prec` bits.
    pub(crate) fn p_parts(&self, w: &Float, prec: u32) -> (Float, Float) {
        let (s, c) = self.sin_cos(prec);
        let d = self.damper(w, prec);
        let w2 = Float::with_val(prec, w * w);
        let mw2 = Float::with_val(prec, &self.m * &w2);
        let mut a = Float::with_val(prec, &self.k - &mw2);
        a += Float::with_val(prec, &d * &c);
        let b = Float::with_val(prec, &d * &s);
        (a, b)
    }
}

/// A receptance value in arbitrary precision, verified to the digits it was asked for.
#[derive(Debug, Clone, PartialEq)]
pub struct ReceptanceMp {
    /// Real part.
    pub re: Float,
    /// Imaginary part.
    pub im: Float,
    /// Modulus.
    pub abs: Float,
    /// Unwrapped phase (radians), in `[−π, 0]`.
    pub phase: Float,
}

/// The damper element in arbitrary precision (see [`crate::Element`]).
#[derive(Debug, Clone, PartialEq)]
pub struct ElementMp {
    /// `k + c ω^α cos(απ/2)` (= `k_eq`).
    pub storage: Float,
    /// `c ω^α sin(απ/2)`.
    pub loss: Float,
    /// `Im K*/Re K*`, `None` where `Re K* = 0`.
    pub loss_factor: Option<Float>,
    /// `c ω^{α−1} sin(απ/2)`, `None` at ω = 0 for α < 1.
    pub c_eq: Option<Float>,
}

/// `x` with `digits` significant digits (`0` for zero).
///
/// # Examples
/// ```
/// let x = rug::Float::with_val(64, 1.5);
/// assert_eq!(fracosc_frequency::mp::to_decimal(&x, 3), "1.50");
/// ```
pub fn to_decimal(x: &Float, digits: u32) -> String {
    if x.is_zero() {
        return "0".into();
    }
    x.to_string_radix(10, Some(digits.max(1) as usize))
}

pub(crate) fn check_digits(digits: u32) -> Result<(), Error> {
    if (1..=MAX_DIGITS).contains(&digits) {
        Ok(())
    } else {
        Err(Error::InvalidDigits {
            digits,
            max: MAX_DIGITS,
        })
    }
}

/// Bits needed for `digits` decimal digits.
pub(crate) fn bits_for(digits: u32) -> u32 {
    fracosc_precision::digits_to_bits(f64::from(digits), 0)
}

/// Runs `f` at two precisions and raises the precision until every value agrees to
/// `digits` digits (exact equality, e.g. exact zeros, also passes); returns the values at the
/// higher precision.
pub(crate) fn verified<F>(
    what: &'static str,
    digits: u32,
    mut f: F,
) -> Result<Vec<Option<Float>>, Error>
where
    F: FnMut(u32) -> Result<Vec<Option<Float>>, Error>,
{
    check_digits(digits)?;
    let bits = bits_for(digits);
    let mut prec = bits + 40;
    loop {
        let lo = f(prec)?;
        let hi = f(prec + prec / 2 + 32)?;
        let ok = lo.iter().zip(&hi).all(|(x, y)| match (x, y) {
            (None, None) => true,
            (Some(x), Some(y)) => {
                if x == y {
                    return true;
                }
                if !(x.is_finite() && y.is_finite()) || y.is_zero() {
                    return false;
                }
                let d = Float::with_val(64, x - y).abs();
                let tol = Float::with_val(64, y.abs_ref()) >> (bits + 8);
                d <= tol
            }
            _ => false,
        });
        if ok {
            return Ok(hi);
        }
        prec *= 2;
        if prec > MAX_BITS {
            return Err(Error::NotConverged {
                what,
                detail: format!(
                    "{digits} digits not reached below {MAX_BITS} bits of working precision"
                ),
            });
        }
    }
}

fn check_omega(w: &Float) -> Result<(), Error> {
    if w.is_finite() && (w.is_zero() || w.is_sign_positive()) {
        Ok(())
    } else {
        Err(Error::InvalidOmega(w.to_string_radix(10, Some(20))))
    }
}

/// One unverified evaluation of `H(iω)` at `prec` bits.
pub(crate) fn receptance_at(osc: &Exact, w: &Float, prec: u32) -> Result<ReceptanceMp, Error> {
    check_omega(w)?;
    let (a, b) = osc.p_parts(w, prec);
    if a.is_zero() && b.is_zero() {
        return Err(Error::Unbounded {
            quantity: "H(i omega)",
            why: format!(
                "k - m omega^2 + c (i omega)^alpha = 0 at omega = {}",
                w.to_string_radix(10, Some(17))
            ),
        });
    }
    let q = Float::with_val(prec, a.square_ref()) + Float::with_val(prec, b.square_ref());
    let re = Float::with_val(prec, &a / &q);
    let im = -Float::with_val(prec, &b / &q);
    let abs = Float::with_val(prec, q.sqrt_ref()).recip();
    let phase = -Float::with_val(prec, b.atan2_ref(&a));
    Ok(ReceptanceMp { re, im, abs, phase })
}

/// `H(iω) = 1/(k − mω² + c (iω)^α)` to `digits` significant digits (each of re, im, abs,
/// phase), verified by two precisions.
///
/// # Errors
/// [`Error::InvalidOmega`] (ω < 0 or not finite), [`Error::Unbounded`] where `P(iω) = 0`,
/// [`Error::InvalidDigits`], [`Error::NotConverged`] if the precision ladder reaches its cap
/// (a component that is zero to more than ~39,000 digits without being exactly zero).
///
/// # Accuracy
/// Each component to `digits` digits (relative), checked by two working precisions.
///
/// # Examples
/// ```
/// use fracosc_frequency::mp;
/// use fracosc_green::mp::OscillatorMp;
/// use rug::Float;
/// let f = |x: f64| Float::with_val(64, x);
/// let osc = OscillatorMp::new(f(1.0), f(0.5), f(4.0), f(1.0))?;
/// let h = mp::receptance(&osc, &f(2.0), 30)?;
/// assert!(h.re.is_zero());
/// assert_eq!(h.im, -1.0);
/// # Ok::<(), fracosc_frequency::Error>(())
/// ```
pub fn receptance(osc: &OscillatorMp, omega: &Float, digits: u32) -> Result<ReceptanceMp, Error> {
    let e = Exact::from_mp(osc);
    let v = verified("H(i omega)", digits, |prec| {
        let r = receptance_at(&e, omega, prec)?;
        Ok(vec![Some(r.re), Some(r.im), Some(r.abs), Some(r.phase)])
    })?;
    let mut it = v.into_iter().map(|x| x.unwrap_or_else(|| Float::new(53)));
    let mut next = || it.next().unwrap_or_else(|| Float::new(53));
    Ok(ReceptanceMp {
        re: next(),
        im: next(),
        abs: next(),
        phase: next(),
    })
}

/// The damper element `K*(ω) = k + c (iω)^α` to `digits` digits, verified by two precisions.
///
/// # Errors
/// As [`receptance`] (no [`Error::Unbounded`]: unbounded parts are `None`).
///
/// # Accuracy
/// Each value to `digits` digits (relative).
///
/// # Examples
/// ```
/// use fracosc_frequency::mp;
/// use fracosc_green::mp::OscillatorMp;
/// use rug::Float;
/// let f = |x: f64| Float::with_val(64, x);
/// let osc = OscillatorMp::new(f(1.0), f(3.0), f(0.0), f(1.0))?;
/// let e = mp::element(&osc, &f(2.0), 25)?;
/// assert!(e.storage.is_zero() && e.loss_factor.is_none());
/// assert_eq!(e.c_eq, Some(Float::with_val(64, 3)));
/// # Ok::<(), fracosc_frequency::Error>(())
/// ```
pub fn element(osc: &OscillatorMp, omega: &Float, digits: u32) -> Result<ElementMp, Error> {
    check_omega(omega)?;
    let e = Exact::from_mp(osc);
    let v = verified("damper element", digits, |prec| {
        let (s, c) = e.sin_cos(prec);
        let d = e.damper(omega, prec);
        let storage = Float::with_val(prec, &e.k + Float::with_val(prec, &d * &c));
        let loss = Float::with_val(prec, &d * &s);
        let lf = if storage.is_zero() {
            None
        } else {
            Some(Float::with_val(prec, &loss / &storage))
        };
        let c_eq = if e.c.is_zero() {
            Some(Float::with_val(prec, 0))
        } else if omega.is_zero() {
            match e.alpha.partial_cmp(&1u32) {
                Some(std::cmp::Ordering::Less) => None,
                Some(std::cmp::Ordering::Equal) => Some(Float::with_val(prec, &e.c * &s)),
                _ => Some(Float::with_val(prec, 0)),
            }
        } else {
            let am1 = Float::with_val(prec.max(e.alpha.prec()) + 2, &e.alpha - 1u32);
            let p = Float::with_val(prec, rug::ops::Pow::pow(omega, &am1));
            Some(Float::with_val(prec, &p * &e.c) * &s)
        };
        Ok(vec![Some(storage), Some(loss), lf, c_eq])
    })?;
    let mut it = v.into_iter();
    let mut next = || it.next().flatten();
    let storage = next().unwrap_or_else(|| Float::new(53));
    let loss = next().unwrap_or_else(|| Float::new(53));
    Ok(ElementMp {
        storage,
        loss,
        loss_factor: next(),
        c_eq: next(),
    })
}
