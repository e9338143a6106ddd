//! The f64 frequency response `H(iω) = 1/(k − mω² + c ω^α e^{iαπ/2})`, its velocity and
//! acceleration forms, and the damper element `K*(ω) = k + c (iω)^α`.

use crate::{Error, Oscillator, mp};
use rug::Float;
use std::f64::consts::FRAC_PI_2;

/// Largest `c ω^α / |P(iω)|` accepted by the f64 formula; beyond it the rounding of `ω^α`
/// (≤ 1 ulp) is amplified past the few-ulp contract and the point is recomputed at
/// [`FALLBACK_BITS`] (only for `α < 1/3` or `α > 5/3`, where `|P| ≥ c ω^α sin(απ/2)` is loose).
const CANCEL_RATIO: f64 = 2.0;

/// Working precision of the fallback for cancelling points.
const FALLBACK_BITS: u32 = 160;

/// `sin(απ/2)` and `cos(απ/2)`, correctly rounded (MPFR's `sinpi`/`cospi` on the exact `α/2`):
/// `cos(π/2)` is exactly 0 at `α = 1`.
pub(crate) fn sin_cos_half_turn(alpha: f64) -> (f64, f64) {
    let h = Float::with_val(53, alpha) / 2u32; // exact
    let s = Float::with_val(53, h.sin_pi_ref()).to_f64();
    let c = Float::with_val(53, h.cos_pi_ref()).to_f64();
    (s, c)
}

/// Error-free product: `a·b = p + e` exactly.
#[inline]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

/// Error-free sum: `a + b = s + e` exactly.
#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// `2^e` for `−1022 ≤ e ≤ 1023`.
#[inline]
fn pow2(e: i32) -> f64 {
    f64::from_bits(((1023 + e) as u64) << 52)
}

/// The unbiased binary exponent of a normal positive `x` (`2^e ≤ x < 2^{e+1}`).
#[inline]
fn exponent(x: f64) -> i32 {
    ((x.to_bits() >> 52) & 0x7ff) as i32 - 1023
}

/// The receptance (or its velocity / acceleration form) at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Receptance {
    /// The frequency ω (rad per unit time).
    pub omega: f64,
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
    /// Modulus.
    pub abs: f64,
    /// Phase in radians, unwrapped (continuous in ω from the value at ω = 0).
    pub phase: f64,
}

impl Receptance {
    /// The phase in degrees.
    ///
    /// # Examples
    /// ```
    /// use fracosc_frequency::{Frf, Oscillator};
    /// let h = Frf::new(&Oscillator::new(1.0, 2.0, 1.0, 1.0)?).eval(1.0)?;
    /// assert!((h.phase_deg() + 90.0).abs() < 1e-13);
    /// # Ok::<(), fracosc_frequency::Error>(())
    /// ```
    pub fn phase_deg(&self) -> f64 {
        self.phase.to_degrees()
    }

    /// The velocity form `iω H(iω)` (phase + π/2).
    ///
    /// # Examples
    /// ```
    /// use fracosc_frequency::{Frf, Oscillator};
    /// let h = Frf::new(&Oscillator::new(1.0, 2.0, 1.0, 1.0)?).eval(1.0)?;
    /// assert!((h.velocity().re - 0.5).abs() < 1e-16);
    /// # Ok::<(), fracosc_frequency::Error>(())
    /// ```
    pub fn velocity(&self) -> Receptance {
        let w = self.omega;
        Receptance {
            omega: w,
            re: -w * self.im,
            im: w * self.re,
            abs: w * self.abs,
            phase: self.phase + FRAC_PI_2,
        }
    }

    /// The acceleration form `−ω² H(iω)` (phase + π).
    ///
    /// # Examples
    /// ```
    /// use fracosc_frequency::{Frf, Oscillator};
    /// let h = Frf::new(&Oscillator::new(1.0, 2.0, 1.0, 1.0)?).eval(1.0)?;
    /// assert!((h.acceleration().im - 0.5).abs() < 1e-16);
    /// # Ok::<(), fracosc_frequency::Error>(())
    /// ```
    pub fn acceleration(&self) -> Receptance {
        let w = self.omega;
        Receptance {
            omega: w,
            re: -(w * (w * self.re)),
            im: -(w * (w * self.im)),
            abs: w * (w * self.abs),
            phase: self.phase + std::f64::consts::PI,
        }
    }
}

/// The fractional damper element `K*(ω) = k + c (iω)^α` at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Element {
    /// Storage part `Re K* = k + c ω^α cos(απ/2)`; also the equivalent spring `k_eq`.
    pub storage: f64,
    /// Loss part `Im K* = c ω^α sin(απ/2)`.
    pub loss: f64,
    /// Loss factor `η = Im K* / Re K*`; `None` where `Re K* = 0` (η unbounded).
    pub loss_factor: Option<f64>,
    /// Equivalent spring `k_eq = k + c ω^α cos(απ/2)` (same energy stored per cycle).
    pub k_eq: f64,
    /// Equivalent viscous damper `c_eq = c ω^{α−1} sin(απ/2)` (same energy dissipated per
    /// cycle); `None` at ω = 0 for α < 1 (unbounded).
    pub c_eq: Option<f64>,
}

/// Fast f64 evaluator of the frequency response of `m y'' + c D^α y + k y = f`.
///
/// `P(iω) = (k − mω² + c ω^α cos(απ/2)) + i c ω^α sin(απ/2)`, `H = 1/P`. `k − mω²` is
/// formed without rounding (error-free products and sums), `sin`/`cos` of `απ/2` are
/// correctly rounded, and `H = conj(P)/|P|²` is scaled by a power of two so no
/// intermediate overflows.
///
/// # Accuracy
/// Against the arbitrary-precision path: `re`, `im` within 3 ulp of `|H|` (normwise),
/// `abs` within 4 ulp, `phase` within 3 ulp of `max(|phase|, 1)` (tests/it/tolerance.rs).
/// Points where `c ω^α > 2 |P|` (cancellation between the spring, mass and damper terms,
/// possible only for α < 1/3 or α > 5/3) are recomputed at 160 bits and rounded.
///
/// # Examples
/// ```
/// use fracosc_frequency::{Frf, Oscillator};
/// // α = 1 is the viscous damper: H(iω) = 1/(k − mω² + i c ω).
/// let f = Frf::new(&Oscillator::new(1.0, 0.5, 4.0, 1.0)?);
/// let h = f.eval(2.0)?;
/// assert_eq!(h.re, 0.0);
/// assert_eq!(h.im, -1.0);
/// # Ok::<(), fracosc_frequency::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Eq. (1) Fourier-transformed; docs/theory.md, "Frequency domain".
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frf {
    m: f64,
    c: f64,
    k: f64,
    alpha: f64,
    sin: f64,
    cos: f64,
}

/// The four parts of `P(iω)` that every quantity needs.
struct Parts {
    /// `Re P`.
    a: f64,
    /// `Im P`.
    b: f64,
    /// `c ω^α`.
    damper: f64,
}

impl Frf {
    /// Precomputes `sin(απ/2)`, `cos(απ/2)`.
    ///
    /// # Examples
    /// ```
    /// use fracosc_frequency::{Frf, Oscillator};
    /// let f = Frf::new(&Oscillator::new(1.0, 1.0, 1.0, 0.5)?);
    /// assert_eq!(f.oscillator().alpha(), 0.5);
    /// # Ok::<(), fracosc_frequency::Error>(())
    /// ```
    pub fn new(osc: &Oscillator) -> Frf {
        let (sin, cos) = sin_cos_half_turn(osc.alpha());
        Frf {
            m: osc.m(),
            c: osc.c(),
            k: osc.k(),
            alpha: osc.alpha(),
            sin,
            cos,
        }
    }

    /// The oscillator.
    pub fn oscillator(&self) -> Oscillator {
        // the parameters were validated when `self` was built
        Oscillator::new(self.m, self.c, self.k, self.alpha).unwrap_or_else(|_| unreachable!())
    }

    /// `sin(απ/2)` and `cos(απ/2)` as used (correctly rounded).
    pub fn sin_cos(&self) -> (f64, f64) {
        (self.sin, self.cos)
    }

    fn check_omega(omega: f64) -> Result<(), Error> {
        if omega.is_finite() && omega >= 0.0 {
            Ok(())
        } else {
            Err(Error::InvalidOmega(format!("{omega}")))
        }
    }

    /// `c ω^α` (0 at ω = 0).
    #[inline]
    fn damper(&self, omega: f64) -> f64 {
        if self.c == 0.0 || omega == 0.0 {
            0.0
        } else {
            self.c * omega.powf(self.alpha)
        }
    }

    /// The parts of `P(iω)` with `damper = c ω^α`.
    #[inline]
    fn parts(&self, omega: f64, damper: f64) -> Parts {
        // k − m ω², exactly as a double-double (hi, lo)
        let (w, dw) = two_prod(omega, omega);
        let (p, dp) = two_prod(self.m, w);
        let (s, ds) = two_sum(self.k, -p);
        let lo = ds - dp - self.m * dw;
        let bc = damper * self.cos;
        let (t, dt) = two_sum(s, bc);
        Parts {
            a: t + (dt + lo),
            b: damper * self.sin,
            damper,
        }
    }

    /// The receptance `H(iω) = 1/(k − mω² + c (iω)^α)`.
    ///
    /// # Errors
    /// [`Error::InvalidOmega`] for ω < 0 or not finite; [`Error::Unbounded`] where `P(iω) = 0`
    /// (ω = 0 with k = 0, or c = 0 at ω = √(k/m)); [`Error::OutOfRange`] when `P` or `H`
    /// leaves the normal f64 range (the arbitrary-precision path [`mp::receptance`] has no
    /// such limit).
    ///
    /// # Accuracy
    /// See [`Frf`].
    ///
    /// # Examples
    /// ```
    /// use fracosc_frequency::{Error, Frf, Oscillator};
    /// let f = Frf::new(&Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?);
    /// assert_eq!(f.eval(0.0)?.re, 1.0 / 400.0);
    /// assert!(matches!(f.eval(-1.0), Err(Error::InvalidOmega(_))));
    /// # Ok::<(), fracosc_frequency::Error>(())
    /// ```
    pub fn eval(&self, omega: f64) -> Result<Receptance, Error> {
        Self::check_omega(omega)?;
        self.eval_with(omega, self.damper(omega))
    }

    /// [`Frf::eval`] and [`Frf::element`] at one frequency, sharing `c ω^α` (one `powf`
    /// for both): the same values and errors as the two calls.
    ///
    /// # Errors
    /// Each as its own method.
    ///
    /// # Examples
    /// ```
    /// use fracosc_frequency::{Frf, Oscillator};
    /// let f = Frf::new(&Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?);
    /// let (h, e) = f.eval_and_element(3.0);
    /// assert_eq!(h?, f.eval(3.0)?);
    /// assert_eq!(e?, f.element(3.0)?);
    /// # Ok::<(), fracosc_frequency::Error>(())
    /// ```
    #[inline]
    pub fn eval_and_element(
        &self,
        omega: f64,
    ) -> (Result<Receptance, Error>, Result<Element, Error>) {
        if let Err(e) = Self::check_omega(omega) {
            return (Err(e.clone()), Err(e));
        }
        let damper = self.damper(omega);
        (
            self.eval_with(omega, damper),
            self.element_with(omega, damper),
        )
    }

    /// [`Frf::eval`] at a valid `omega` with `damper = c ω^α`.
    #[inline]
    fn eval_with(&self, omega: f64, damper: f64) -> Result<Receptance, Error> {
        let Parts { a, b, damper } = self.parts(omega, damper);
        if !(a.is_finite() && b.is_finite() && damper.is_finite()) {
            return Err(self.out_of_range(omega));
        }
        if a == 0.0 && b == 0.0 {
            return Err(Error::Unbounded {
                quantity: "H(i omega)",
                why: format!(
                    "k - m omega^2 + c (i omega)^alpha = 0 at omega = {omega} (a zero of P on the imaginary axis)"
                ),
            });
        }
        let big = a.abs().max(b);
        if !(f64::MIN_POSITIVE..=f64::MAX / 4.0).contains(&big) {
            return Err(self.out_of_range(omega));
        }
        let e = exponent(big);
        let (sa, sb) = (a * pow2(-e), b * pow2(-e)); // exact; max(|sa|, sb) in [1, 2)
        let hyp = sa.hypot(sb);
        if damper > CANCEL_RATIO * hyp * pow2(e) {
            return self.eval_fallback(omega);
        }
        let d = sa * sa + sb * sb;
        let scale = pow2(-e); // |H| ~ 2^{-e}: representable as e in [-1022, 1021]
        let re = (sa / d) * scale;
        let im = (-sb / d) * scale;
        let abs = (1.0 / hyp) * scale;
        if abs < f64::MIN_POSITIVE || !abs.is_finite() {
            return Err(self.out_of_range(omega));
        }
        Ok(Receptance {
            omega,
            re,
            im,
            abs,
            phase: -b.atan2(a),
        })
    }

    #[cold]
    fn out_of_range(&self, omega: f64) -> Error {
        Error::OutOfRange {
            quantity: "H(i omega)",
            omega: format!("{omega:e}"),
        }
    }

    #[cold]
    #[inline(never)]
    fn eval_fallback(&self, omega: f64) -> Result<Receptance, Error> {
        let osc = mp::Exact::from_f64(self.m, self.c, self.k, self.alpha);
        let w = Float::with_val(53, omega);
        let r = mp::receptance_at(&osc, &w, FALLBACK_BITS)?;
        let re = r.re.to_f64();
        let im = r.im.to_f64();
        let abs = r.abs.to_f64();
        if abs < f64::MIN_POSITIVE || !abs.is_finite() {
            return Err(self.out_of_range(omega));
        }
        Ok(Receptance {
            omega,
            re,
            im,
            abs,
            phase: r.phase.to_f64(),
        })
    }

    /// A batch of frequencies (one result per frequency, the first error stops the batch).
    ///
    /// # Errors
    /// As [`Frf::eval`].
    ///
    /// # Examples
    /// ```
    /// use fracosc_frequency::{Frf, Oscillator};
    /// let f = Frf::new(&Oscillator::new(1.0, 1.0, 1.0, 0.5)?);
    /// assert_eq!(f.eval_batch(&[0.5, 1.0, 2.0])?.len(), 3);
    /// # Ok::<(), fracosc_frequency::Error>(())
    /// ```
    pub fn eval_batch(&self, omegas: &[f64]) -> Result<Vec<Receptance>, Error> {
        omegas.iter().map(|&w| self.eval(w)).collect()
    }

    /// The damper element `K*(ω) = k + c (iω)^α`: storage, loss, loss factor and the
    /// equivalent spring and viscous damper.
    ///
    /// `k_eq = k + c ω^α cos(απ/2)`, `c_eq = c ω^{α−1} sin(απ/2)`, `η = Im K*/Re K*`.
    ///
    /// # Errors
    /// [`Error::InvalidOmega`] for ω < 0 or not finite; [`Error::OutOfRange`] if `c ω^α`
    /// overflows.
    ///
    /// # Accuracy
    /// `loss`, `c_eq`: ≤ 3 ulp; `storage` = `k_eq` within 3 ulp of `k + c ω^α |cos(απ/2)|`;
    /// `η` accordingly (tests/it/tolerance.rs).
    ///
    /// # Examples
    /// ```
    /// use fracosc_frequency::{Frf, Oscillator};
    /// let e = Frf::new(&Oscillator::new(1.0, 3.0, 0.0, 1.0)?).element(2.0)?;
    /// assert_eq!((e.k_eq, e.c_eq), (0.0, Some(3.0)));
    /// assert_eq!(e.loss_factor, None); // Re K* = 0: a pure viscous damper
    /// # Ok::<(), fracosc_frequency::Error>(())
    /// ```
    pub fn element(&self, omega: f64) -> Result<Element, Error> {
        Self::check_omega(omega)?;
        self.element_with(omega, self.damper(omega))
    }

    /// [`Frf::element`] at a valid `omega` with `damper = c ω^α`.
    #[inline]
    fn element_with(&self, omega: f64, damper: f64) -> Result<Element, Error> {
        if !damper.is_finite() {
            return Err(Error::OutOfRange {
                quantity: "c omega^alpha",
                omega: format!("{omega:e}"),
            });
        }
        let storage = self.k + damper * self.cos;
        let loss = damper * self.sin;
        let loss_factor = if storage == 0.0 {
            None
        } else {
            Some(loss / storage)
        };
        let c_eq = if self.c == 0.0 {
            Some(0.0)
        } else if omega == 0.0 {
            match self.alpha.partial_cmp(&1.0) {
                Some(std::cmp::Ordering::Less) => None,
                Some(std::cmp::Ordering::Equal) => Some(self.c * self.sin),
                _ => Some(0.0),
            }
        } else {
            // loss/ω rather than c ω^{α−1} sin: α − 1 is not exact in f64 for α < 1/2
            let v = loss / omega;
            if v.is_finite() { Some(v) } else { None }
        };
        Ok(Element {
            storage,
            loss,
            loss_factor,
            k_eq: storage,
            c_eq,
        })
    }
}

/// The steady state `y_ss(t) = A_y·g(ωt + φ_y)`, `ẏ_ss(t) = A_ẏ·g(ωt + φ_ẏ)` under the load
/// `F·g(ωt)`, `g` = sin or cos (the same function as the load).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteadyState {
    /// `A_y = |F| |H(iω)|`.
    pub amplitude_y: f64,
    /// `φ_y = arg H(iω)` (+ π when F < 0), radians.
    pub phase_y: f64,
    /// `A_ẏ = ω |F| |H(iω)|`.
    pub amplitude_ydot: f64,
    /// `φ_ẏ = φ_y + π/2`.
    pub phase_ydot: f64,
}

impl Frf {
    /// Steady-state amplitude and phase of `y` and `ẏ` under `F sin(ωt)` or `F cos(ωt)` (the
    /// phases are the same for both: the response to `F e^{iωt}` is `F H(iω) e^{iωt}`).
    ///
    /// # Errors
    /// As [`Frf::eval`]; [`Error::InvalidOmega`] also for a non-finite `F`.
    ///
    /// # Accuracy
    /// As [`Frf::eval`], one more rounding for the products.
    ///
    /// # Examples
    /// ```
    /// use fracosc_frequency::{Frf, Oscillator};
    /// let s = Frf::new(&Oscillator::new(1.0, 2.0, 1.0, 1.0)?).steady_state(1.0, 3.0)?;
    /// assert!((s.amplitude_y - 1.5).abs() < 1e-15);
    /// assert!((s.phase_y + std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// # Ok::<(), fracosc_frequency::Error>(())
    /// ```
    pub fn steady_state(&self, omega: f64, force: f64) -> Result<SteadyState, Error> {
        if !force.is_finite() {
            return Err(Error::InvalidOmega(format!("(force amplitude {force})")));
        }
        let h = self.eval(omega)?;
        let flip = if force < 0.0 {
            std::f64::consts::PI
        } else {
            0.0
        };
        let a = force.abs() * h.abs;
        Ok(SteadyState {
            amplitude_y: a,
            phase_y: h.phase + flip,
            amplitude_ydot: omega * a,
            phase_ydot: h.phase + flip + FRAC_PI_2,
        })
    }
}
