//! The facade's error type: the lower crates' errors, wrapped.

/// Everything that can go wrong in `fracosc`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// From the Mittag-Leffler / special-function layer.
    #[error(transparent)]
    Special(#[from] fracosc_special::Error),
    /// From the Coiflet layer.
    #[error(transparent)]
    Coiflet(#[from] fracosc_coiflet::Error),
    /// From the Green's-function layer.
    #[error(transparent)]
    Green(#[from] fracosc_green::Error),
    /// From the response solvers.
    #[error(transparent)]
    Response(#[from] fracosc_response::Error),
    /// More than 15 digits were asked for a force or method that has no arbitrary-precision
    /// path (a bad request, not a failed computation).
    #[error("{digits} digits are not available for {what}: {supported}")]
    DigitsUnsupported {
        /// the digits asked for
        digits: u32,
        /// what was asked for
        what: &'static str,
        /// what has an arbitrary-precision path
        supported: &'static str,
    },
    /// The accuracy asked for is not available for this computation.
    #[error("{0}")]
    Accuracy(String),
}
