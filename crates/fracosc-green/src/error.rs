//! The error type of `fracosc-green`.

/// Everything that can go wrong when building or evaluating a Green's function.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// An oscillator parameter is outside its allowed range (or not finite).
    #[error("{name} = {value} is not allowed: {allowed}")]
    InvalidParameter {
        /// Parameter name (`m`, `c`, `k` or `alpha`).
        name: &'static str,
        /// The value given, as text (f64 or arbitrary precision).
        value: String,
        /// What is allowed.
        allowed: &'static str,
    },
    /// A time is negative or not finite.
    #[error("time t = {0} is not allowed: t must be finite and >= 0")]
    InvalidTime(String),
    /// A time is larger than the range the fast evaluator covers.
    #[error(
        "time t = {t} is beyond the range of the f64 evaluator (t <= {max:e}); use the arbitrary-precision path"
    )]
    TimeTooLarge {
        /// The time given.
        t: f64,
        /// The largest time covered.
        max: f64,
    },
    /// The number of digits asked for is outside the supported range.
    #[error("digits = {digits} is not allowed: digits must lie in {min}..={max}")]
    InvalidDigits {
        /// Digits asked for.
        digits: u32,
        /// Smallest allowed.
        min: u32,
        /// Largest allowed.
        max: u32,
    },
    /// The zeros of `P(s) = m s² + c s^α + k` could not be located reliably.
    #[error("could not locate the zeros of m s^2 + c s^alpha + k: {0}")]
    RootFinding(String),
    /// A series, quadrature or iteration did not reach its target.
    #[error("{what} did not converge: {detail}")]
    NotConverged {
        /// Which computation.
        what: &'static str,
        /// Terms, error estimate and target.
        detail: String,
    },
    /// The request would cost more than the evaluator's work budget; refused before computing.
    #[error(
        "{what} at t = {t} with {digits} digits would need about {estimate:.1e} work units, over the budget of {budget:.1e} (at most about {max_digits} digits fit the budget here)"
    )]
    TooExpensive {
        /// Which computation.
        what: &'static str,
        /// The time asked for, as text.
        t: String,
        /// Digits asked for.
        digits: u32,
        /// Estimated work (quadrature nodes × working-precision limbs², or series terms ×
        /// limbs²).
        estimate: f64,
        /// The budget ([`crate::mp::WORK_BUDGET`]).
        budget: f64,
        /// About how many digits would fit the budget at this t.
        max_digits: u32,
    },
    /// The working precision needed exceeds the cap.
    #[error("the working precision needed ({needed} bits) exceeds the cap of {cap} bits")]
    PrecisionCap {
        /// Bits needed.
        needed: u64,
        /// Bits allowed.
        cap: u64,
    },
}

impl Error {
    /// `true` for errors caused by the input (bad parameter, time or digits, or a request
    /// refused up front because it exceeds the work budget), `false` for a computation that
    /// could not meet its target.
    ///
    /// # Examples
    /// ```
    /// use fracosc_green::Oscillator;
    /// assert!(Oscillator::new(-1.0, 1.0, 1.0, 0.5).unwrap_err().is_bad_input());
    /// ```
    pub fn is_bad_input(&self) -> bool {
        matches!(
            self,
            Error::InvalidParameter { .. }
                | Error::InvalidTime(_)
                | Error::InvalidDigits { .. }
                | Error::TooExpensive { .. }
        )
    }
}
