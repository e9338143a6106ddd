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
    /// Standard output was closed by its reader (`| head`): the command ends quietly with
    /// exit code 0.
    #[error("standard output closed")]
    Closed,
}

impl CliError {
    /// The process exit code for this error.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::BadInput(_) => 2,
            CliError::Compute(_) => 1,
            CliError::Closed => 0,
        }
    }

    /// A bad value for a named flag (a value longer than 60 characters is quoted by its
    /// start, so that the message stays one short line).
    pub fn flag(flag: &str, value: &str, why: impl std::fmt::Display) -> Self {
        CliError::BadInput(format!(
            "invalid value '{}' for {flag}: {why}",
            shown(value)
        ))
    }
}

/// `value` as quoted in messages: at most 60 characters, then `…` and the total length.
pub fn shown(value: &str) -> String {
    let n = value.chars().count();
    if n <= 60 {
        value.to_string()
    } else {
        let head: String = value.chars().take(40).collect();
        format!("{head}… ({n} characters)")
    }
}

/// Result alias for the CLI.
pub type CliResult<T> = Result<T, CliError>;
