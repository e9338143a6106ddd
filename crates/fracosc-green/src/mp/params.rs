//! The oscillator's parameters at arbitrary precision ([`OscillatorMp`]), validated once.

use super::*;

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
    pub(super) m: Float,
    pub(super) c: Float,
    pub(super) k: Float,
    pub(super) alpha: Float,
}

pub(super) fn check_mp(
    name: &'static str,
    v: &Float,
    ok: bool,
    allowed: &'static str,
) -> Result<(), Error> {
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
    pub(super) fn approx(&self) -> Result<Oscillator, Error> {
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
