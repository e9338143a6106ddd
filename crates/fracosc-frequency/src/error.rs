//! The error type of `fracosc-frequency`.

/// Everything that can go wrong in the frequency-domain and random-vibration computations.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// An oscillator parameter is not allowed (from `fracosc-green`'s validation).
    #[error(transparent)]
    Green(#[from] fracosc_green::Error),
    /// A frequency is negative or not finite.
    #[error("frequency omega = {0} is not allowed: omega must be finite and >= 0")]
    InvalidOmega(String),
    /// The quantity is unbounded (infinite) for these parameters, e.g. `H(i0)` with `k = 0`.
    #[error("{quantity} is unbounded: {why}")]
    Unbounded {
        /// What was asked for.
        quantity: &'static str,
        /// Why it is infinite.
        why: String,
    },
    /// The value (or an intermediate the f64 path needs) is outside the f64 range.
    #[error(
        "{quantity} at omega = {omega} is outside the f64 range; the arbitrary-precision path computes it"
    )]
    OutOfRange {
        /// What was asked for.
        quantity: &'static str,
        /// The frequency, as text.
        omega: String,
    },
    /// A power spectral density is not allowed.
    #[error("power spectral density: {0}")]
    InvalidPsd(String),
    /// A time is negative or not finite.
    #[error("time t = {0} is not allowed: t must be finite and >= 0")]
    InvalidTime(String),
    /// The number of digits asked for is outside the supported range.
    #[error("digits = {digits} is not allowed: digits must lie in 1..={max}")]
    InvalidDigits {
        /// Digits asked for.
        digits: u32,
        /// Largest allowed.
        max: u32,
    },
    /// A quadrature, root search or precision ladder did not reach its target.
    #[error("{what} did not converge: {detail}")]
    NotConverged {
        /// Which computation.
        what: &'static str,
        /// Evaluations, error estimate and target.
        detail: String,
    },
}

impl Error {
    /// `true` for errors caused by the input (a bad parameter, frequency, time, PSD or digit
    /// count, or an unbounded quantity), `false` for a computation that could not meet its
    /// target.
    ///
    /// # Examples
    /// ```
    /// use fracosc_frequency::Error;
    /// assert!(Error::InvalidOmega("-1".into()).is_bad_input());
    /// ```
    pub fn is_bad_input(&self) -> bool {
        match self {
            Error::Green(e) => e.is_bad_input(),
            Error::InvalidOmega(_)
            | Error::Unbounded { .. }
            | Error::InvalidPsd(_)
            | Error::InvalidTime(_)
            | Error::InvalidDigits { .. } => true,
            Error::OutOfRange { .. } | Error::NotConverged { .. } => false,
        }
    }
}
