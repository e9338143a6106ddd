//! The CLI's error type and its mapping to exit codes.

/// What went wrong, and therefore which exit code the process returns.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CliError {
    /// Bad input: a flag, value or file that is not allowed (exit code 2).
    #[error("{0}")]
    BadInput(String),
    /// A computation that could not meet its target (exit code 1).
    #[error("{0}")]
    Compute(String),
}

impl CliError {
    /// The process exit code for this error.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::BadInput(_) => 2,
            CliError::Compute(_) => 1,
        }
    }

    /// A bad value for a named flag.
    pub fn flag(flag: &str, value: &str, why: impl std::fmt::Display) -> Self {
        CliError::BadInput(format!("invalid value '{value}' for {flag}: {why}"))
    }
}

/// Result alias for the CLI.
pub type CliResult<T> = Result<T, CliError>;
