//! Validated oscillator parameters, the kernels that can be evaluated, and the parallelism switch.

use crate::Error;

/// Parameters of the fractional oscillator `m y'' + c D^α y + k y = f`, validated once.
///
/// `m > 0`, `c ≥ 0`, `k ≥ 0`, `0 < α < 2`, all finite (`α = 1` is the classical damped
/// oscillator, `c = 0` the undamped one, `c = k = 0` the free mass).
///
/// # Examples
/// ```
/// use fracosc_green::Oscillator;
/// let p = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?;
/// assert_eq!(p.k(), 400.0);
/// assert!(matches!(
///     Oscillator::new(0.0, 1.0, 1.0, 0.5),
///     Err(fracosc_green::Error::InvalidParameter { name: "m", .. })
/// ));
/// # Ok::<(), fracosc_green::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Oscillator {
    m: f64,
    c: f64,
    k: f64,
    alpha: f64,
}

impl Oscillator {
    /// Checks and stores `m, c, k, α`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] when `m ≤ 0`, `c < 0`, `k < 0`, `α ∉ (0, 2)` or any value is
    /// not finite; the message names the parameter, quotes the value and says what is allowed
    /// (`alpha = 2 is not allowed: finite and in (0, 2)`).
    ///
    /// # Accuracy
    /// Exact (the values are stored as given).
    ///
    /// # Examples
    /// ```
    /// use fracosc_green::{Error, Oscillator};
    /// assert!(matches!(Oscillator::new(1.0, -1.0, 1.0, 0.5), Err(Error::InvalidParameter { name: "c", .. })));
    /// let e = Oscillator::new(1.0, 1.0, 1.0, 2.0).unwrap_err();
    /// assert_eq!(e.to_string(), "alpha = 2 is not allowed: finite and in (0, 2)");
    /// ```
    ///
    /// # References
    /// Hong, Kim & Wang (2006), Eq. (1).
    pub fn new(m: f64, c: f64, k: f64, alpha: f64) -> Result<Oscillator, Error> {
        check("m", m, m > 0.0, "finite and > 0")?;
        check("c", c, c >= 0.0, "finite and >= 0")?;
        check("k", k, k >= 0.0, "finite and >= 0")?;
        check("alpha", alpha, alpha > 0.0 && alpha < 2.0, ALPHA_ALLOWED)?;
        Ok(Oscillator { m, c, k, alpha })
    }
    /// The mass `m`.
    pub fn m(&self) -> f64 {
        self.m
    }
    /// The damping coefficient `c`.
    pub fn c(&self) -> f64 {
        self.c
    }
    /// The stiffness `k`.
    pub fn k(&self) -> f64 {
        self.k
    }
    /// The order `α` of the fractional derivative.
    pub fn alpha(&self) -> f64 {
        self.alpha
    }
}

/// What `α` may be, in every message.
pub(crate) const ALPHA_ALLOWED: &str = "finite and in (0, 2)";

fn check(name: &'static str, v: f64, ok: bool, allowed: &'static str) -> Result<(), Error> {
    if v.is_finite() && ok {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            value: format!("{v}"),
            allowed,
        })
    }
}

/// Which inverse Laplace transform `L⁻¹[s^d / P(s)]`, `P = m s² + c s^α + k`, to evaluate.
///
/// # Examples
/// ```
/// use fracosc_green::Kernel;
/// assert_eq!(Kernel::G.name(), "G");
/// assert_eq!(Kernel::ALL.len(), 5);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Kernel {
    /// `∫_0^t G = L⁻¹[1/(s P)]` (d = −1).
    IntegralG,
    /// `G = L⁻¹[1/P]` (d = 0).
    G,
    /// `G' = L⁻¹[s/P]` (d = 1).
    DG,
    /// `G'' = L⁻¹[s²/P]` without the δ term, i.e. the series without its n = j = 0 term (d = 2).
    D2G,
    /// `H = L⁻¹[s^{α−1}/P]`, the Caputo initial-condition kernel (d = α − 1).
    CaputoH,
}

impl Kernel {
    /// All kernels.
    pub const ALL: [Kernel; 5] = [
        Kernel::IntegralG,
        Kernel::G,
        Kernel::DG,
        Kernel::D2G,
        Kernel::CaputoH,
    ];

    /// Short name (`IntegralG`, `G`, `DG`, `D2G`, `CaputoH`).
    pub fn name(self) -> &'static str {
        match self {
            Kernel::IntegralG => "IntegralG",
            Kernel::G => "G",
            Kernel::DG => "DG",
            Kernel::D2G => "D2G",
            Kernel::CaputoH => "CaputoH",
        }
    }

    /// The kernel `G^{(deriv)}` for `deriv` = 0, 1, 2 (the CLI's `--deriv`), `None` otherwise.
    ///
    /// # Examples
    /// ```
    /// use fracosc_green::Kernel;
    /// assert_eq!(Kernel::from_deriv(2), Some(Kernel::D2G));
    /// assert_eq!(Kernel::from_deriv(3), None);
    /// assert_eq!(Kernel::CaputoH.exponent(0.25), -0.75);
    /// ```
    pub fn from_deriv(deriv: u32) -> Option<Kernel> {
        match deriv {
            0 => Some(Kernel::G),
            1 => Some(Kernel::DG),
            2 => Some(Kernel::D2G),
            _ => None,
        }
    }

    /// The power `d` of `s` in `s^d / P(s)` (α − 1 for [`Kernel::CaputoH`]).
    pub fn exponent(self, alpha: f64) -> f64 {
        match self {
            Kernel::IntegralG => -1.0,
            Kernel::G => 0.0,
            Kernel::DG => 1.0,
            Kernel::D2G => 2.0,
            Kernel::CaputoH => alpha - 1.0,
        }
    }

    pub(crate) fn index(self) -> usize {
        match self {
            Kernel::IntegralG => 0,
            Kernel::G => 1,
            Kernel::DG => 2,
            Kernel::D2G => 3,
            Kernel::CaputoH => 4,
        }
    }

    /// The integer exponent, `None` for [`Kernel::CaputoH`].
    pub(crate) fn int_exponent(self) -> Option<i32> {
        match self {
            Kernel::IntegralG => Some(-1),
            Kernel::G => Some(0),
            Kernel::DG => Some(1),
            Kernel::D2G => Some(2),
            Kernel::CaputoH => None,
        }
    }
}

/// How a batch is evaluated (the shared switch of `fracosc-precision`).
pub use fracosc_precision::Parallelism;
