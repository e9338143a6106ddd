//! The error type of `fracosc-coiflet`.

/// Everything that can go wrong when building Coiflet filters, tables or quadrature rules.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The filter order `N` (number of vanishing wavelet moments) is odd.
    #[error("coiflet order n must be even, got {0}")]
    OddOrder(u32),
    /// The filter order `N` lies outside what the chosen family provides.
    #[error("coiflet order n = {n} is not available for the {family} family (allowed: {allowed})")]
    OrderOutOfRange {
        /// The order asked for.
        n: u32,
        /// The family asked for.
        family: &'static str,
        /// The orders that are available, in words.
        allowed: &'static str,
    },
    /// A precision outside the supported range of bits.
    #[error("precision of {bits} bits is outside the supported range {min}..={max} bits")]
    PrecisionOutOfRange {
        /// The number of bits asked for.
        bits: u64,
        /// Smallest allowed number of bits.
        min: u32,
        /// Largest allowed number of bits.
        max: u32,
    },
    /// Newton's method did not reach the requested precision.
    #[error(
        "newton iteration for the n = {n} coiflet did not reach {wanted_bits} bits after {iterations} steps (last step {last_step:e})"
    )]
    NotConverged {
        /// The filter order.
        n: u32,
        /// Steps taken.
        iterations: u32,
        /// Size (max norm) of the last Newton step.
        last_step: f64,
        /// Bits of precision requested.
        wanted_bits: u32,
    },
    /// Newton's method converged, but not to the root that defines the family.
    #[error("newton iteration for the n = {n} coiflet converged to another root ({reason})")]
    WrongRoot {
        /// The filter order.
        n: u32,
        /// Why the root was rejected.
        reason: String,
    },
    /// Building the filter would cost more than the work budget; refused before computing.
    #[error(
        "the n = {n} coiflet at {bits} bits would need about {estimate:.1e} work units, over the budget of {budget:.1e} (at most about {max_bits} bits fit for n = {n})"
    )]
    TooExpensive {
        /// The filter order.
        n: u32,
        /// Bits of precision requested.
        bits: u32,
        /// Estimated work (`(3n)³ · limbs² · log2(bits)`, limbs of 64 bits).
        estimate: f64,
        /// The budget ([`crate::FILTER_WORK_BUDGET`]).
        budget: f64,
        /// About how many bits would fit the budget for this order.
        max_bits: u32,
    },
    /// A linear system that must be regular was numerically singular.
    #[error("singular linear system in {0}")]
    Singular(&'static str),
    /// A dyadic level `J` outside the allowed range.
    #[error("dyadic level {level} is outside the allowed range 0..={max}")]
    LevelOutOfRange {
        /// The level asked for.
        level: u32,
        /// Largest allowed level.
        max: u32,
    },
    /// A table with more points than allowed for the chosen arithmetic.
    #[error("a table of {points} points exceeds the limit of {max} points for this arithmetic")]
    TableTooLarge {
        /// Points the table would have.
        points: u64,
        /// Largest allowed number of points.
        max: u64,
    },
    /// An argument that must be finite (and possibly non-negative) is not.
    #[error("argument {name} must be {allowed}, got {value}")]
    BadArgument {
        /// Name of the argument.
        name: &'static str,
        /// The value given.
        value: f64,
        /// What is allowed, in words.
        allowed: &'static str,
    },
}

/// Result type of this crate.
pub type Result<T> = std::result::Result<T, Error>;
