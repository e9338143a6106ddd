//! The error type of the paper's figures and errata evidence.

/// Everything that can go wrong while recomputing a figure or an erratum.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// From the solvers (through the `fracosc` facade).
    #[error(transparent)]
    Fracosc(#[from] fracosc::Error),
    /// From the frequency-domain and random-vibration solvers.
    #[error(transparent)]
    Frequency(#[from] fracosc::frequency::Error),
    /// From the multi-degree-of-freedom solver.
    #[error(transparent)]
    Mdof(#[from] fracosc::mdof::Error),
    /// The paper has Figures 1 to 4 only.
    #[error("figure {0} does not exist: the paper has figures 1, 2, 3 and 4")]
    NoSuchFigure(u32),
    /// A series of the paper's did not settle within its term budget.
    #[error("{0}")]
    NotConverged(String),
}

impl From<fracosc::response::Error> for Error {
    fn from(e: fracosc::response::Error) -> Self {
        Error::Fracosc(e.into())
    }
}

impl From<fracosc::green::Error> for Error {
    fn from(e: fracosc::green::Error) -> Self {
        Error::Fracosc(e.into())
    }
}

impl From<fracosc::special::Error> for Error {
    fn from(e: fracosc::special::Error) -> Self {
        Error::Fracosc(e.into())
    }
}
