//! The error type shared by the f64 and the arbitrary-precision paths.

/// Everything that can go wrong in `fracosc-special`.
///
/// Messages are lowercase, quote the offending value and say what is allowed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The order α of a Mittag-Leffler function must be a finite number > 0.
    #[error("order alpha must be finite and > 0, got {0}")]
    AlphaOutOfRange(f64),
    /// The Prabhakar parameter γ must be finite and > 0.
    #[error("prabhakar parameter gamma must be finite and > 0, got {0}")]
    GammaOutOfRange(f64),
    /// An argument is NaN or infinite.
    #[error("argument {name} must be finite, got {value}")]
    NotFinite {
        /// Which argument.
        name: &'static str,
        /// Its value, formatted.
        value: String,
    },
    /// Requested number of significant digits outside the supported range.
    #[error("digits must lie in {min}..={max}, got {got}")]
    DigitsOutOfRange {
        /// Requested digits.
        got: u32,
        /// Smallest allowed.
        min: u32,
        /// Largest allowed.
        max: u32,
    },
    /// Requested precision in bits outside the range MPFR supports.
    #[error("precision must lie in {min}..={max} bits, got {got}")]
    PrecisionOutOfRange {
        /// Requested bits.
        got: u64,
        /// Smallest allowed.
        min: u64,
        /// Largest allowed.
        max: u64,
    },
    /// Reaching the requested accuracy would need more than the precision cap.
    #[error(
        "{what}: {digits} digits would need {needed} bits of working precision, more than the cap of {cap} bits"
    )]
    PrecisionCap {
        /// Which computation.
        what: &'static str,
        /// Requested digits.
        digits: u32,
        /// Estimated bits needed.
        needed: u64,
        /// The cap.
        cap: u64,
    },
    /// A series or iteration did not converge.
    #[error("{what}: no convergence after {terms} terms (last term {last:e}, wanted {wanted:e})")]
    NotConverged {
        /// Which computation.
        what: &'static str,
        /// Terms summed.
        terms: usize,
        /// Magnitude of the last term relative to the sum.
        last: f64,
        /// Wanted relative size.
        wanted: f64,
    },
    /// Two evaluations at different precisions disagree beyond the requested digits.
    #[error(
        "{what}: evaluations at {bits_lo} and {bits_hi} bits disagree (relative difference {diff:e})"
    )]
    NotVerified {
        /// Which computation.
        what: &'static str,
        /// Lower working precision.
        bits_lo: u64,
        /// Higher working precision.
        bits_hi: u64,
        /// Relative difference found.
        diff: f64,
    },
    /// A denominator parameter of a hypergeometric series is a pole (0, −1, −2, …).
    #[error("hypergeometric denominator parameter b = {0} is a non-positive integer (a pole)")]
    HypergeometricPole(f64),
    /// The hypergeometric series does not converge at this argument.
    #[error(
        "{p}F{q} series diverges at z = {z} (needs p <= q, or p = q + 1 with |z| < 1, or a terminating series)"
    )]
    HypergeometricDiverges {
        /// Number of numerator parameters.
        p: usize,
        /// Number of denominator parameters.
        q: usize,
        /// The argument.
        z: f64,
    },
    /// A parameter is outside the domain the f64 functions support.
    #[error("{name} = {value} is outside the domain of the f64 path: {allowed}")]
    OutOfDomain {
        /// Which parameter.
        name: &'static str,
        /// Its value, formatted.
        value: String,
        /// What is allowed.
        allowed: &'static str,
    },
    /// The result overflows or underflows its number type: f64 (the arbitrary-precision path
    /// covers it) or, in the arbitrary-precision path, MPFR's exponent range.
    #[error("result of {what} at z = {z} is outside the representable range")]
    NotRepresentable {
        /// Which computation.
        what: &'static str,
        /// The argument, formatted.
        z: String,
    },
}

/// Checks that an f64 argument is finite.
pub(crate) fn finite(name: &'static str, v: f64) -> Result<f64, Error> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::NotFinite {
            name,
            value: format!("{v}"),
        })
    }
}
