//! The error type of `fracosc-mdof`.

/// Everything that can go wrong when building or solving a multi-degree-of-freedom system.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The model file is not valid JSON or does not have the documented shape.
    #[error("model file: {0}")]
    Syntax(String),
    /// A matrix is empty or not square.
    #[error(
        "matrix {matrix} is not square: row {row} has {len} entries, the matrix has {rows} rows"
    )]
    NotSquare {
        /// `M`, `C` or `K`.
        matrix: &'static str,
        /// Number of rows.
        rows: usize,
        /// The offending row (counting from 1).
        row: usize,
        /// Its length.
        len: usize,
    },
    /// A matrix or vector has the wrong size.
    #[error("{what} has {got} entries, expected {expected} (the size of M)")]
    Size {
        /// Which input (`C`, `K`, `y0`, `y1`, `force`).
        what: &'static str,
        /// Size of M.
        expected: usize,
        /// Size given.
        got: usize,
    },
    /// An entry is NaN or infinite.
    #[error("{what} entry {index} is {value}: every entry must be a finite number")]
    NonFinite {
        /// Which input.
        what: &'static str,
        /// The entry, `[row][column]` counting from 1, or `[i]`.
        index: String,
        /// The value, as text.
        value: String,
    },
    /// A matrix is not symmetric within the stated tolerance.
    #[error(
        "matrix {matrix} is not symmetric: entry [{row}][{col}] = {a} but [{col}][{row}] = {b} (allowed difference {tol:e}, counting from 1)"
    )]
    NotSymmetric {
        /// `M`, `C` or `K`.
        matrix: &'static str,
        /// Row, counting from 1.
        row: usize,
        /// Column, counting from 1.
        col: usize,
        /// `A[row][col]`.
        a: f64,
        /// `A[col][row]`.
        b: f64,
        /// [`crate::SYMMETRY_RTOL`] times the largest entry.
        tol: f64,
    },
    /// `M` is not positive definite (its Cholesky factorisation fails).
    #[error(
        "matrix M is not positive definite (its Cholesky factorisation fails): M must be symmetric positive definite"
    )]
    NotPositiveDefinite,
    /// `C` or `K` has a negative eigenvalue beyond rounding.
    #[error(
        "matrix {matrix} is not positive semidefinite: it has the eigenvalue {eigenvalue:e} (allowed: >= -{tol:e})"
    )]
    NotSemidefinite {
        /// `C` or `K`.
        matrix: &'static str,
        /// The most negative eigenvalue.
        eigenvalue: f64,
        /// The rounding allowance.
        tol: f64,
    },
    /// The order α is outside `(0, 2)`.
    #[error("alpha = {0} is not allowed: alpha must be finite and in (0, 2)")]
    Alpha(f64),
    /// A force entry is invalid.
    #[error("force of degree of freedom {dof}: {message}")]
    Force {
        /// Degree of freedom, counting from 1.
        dof: usize,
        /// What is wrong.
        message: String,
    },
    /// A time is negative or not finite.
    #[error("time t = {0} is not allowed: t must be finite and >= 0")]
    Time(f64),
    /// The chosen method does not apply to this system or force.
    #[error("method {method} does not apply: {reason}")]
    MethodNotApplicable {
        /// `modal` or `matrix`.
        method: &'static str,
        /// Why.
        reason: String,
    },
    /// The zeros of `det(M s² + C s^α + K)` could not be certified.
    #[error("the zeros of det(M s^2 + C s^alpha + K) could not be certified: {detail}")]
    NotCertified {
        /// What failed (the argument-principle count and the zeros found).
        detail: String,
    },
    /// A quadrature or iteration did not reach its target.
    #[error("{what} did not converge: {detail}")]
    NotConverged {
        /// Which computation.
        what: &'static str,
        /// Details.
        detail: String,
    },
    /// A value overflowed the f64 range.
    #[error("{quantity} overflows the f64 range at t = {t}")]
    Overflow {
        /// Which value.
        quantity: &'static str,
        /// Where.
        t: f64,
    },
    /// An error of the single-oscillator Green's function.
    #[error(transparent)]
    Green(#[from] fracosc_green::Error),
    /// The force PSD matrix of [`crate::stationary_covariance`] is not admissible.
    #[error("the force PSD matrix S0: {reason}")]
    Psd {
        /// What is wrong and what is allowed.
        reason: String,
    },
    /// The stationary covariance does not exist (a mode without damping, or no spring).
    #[error("the stationary covariance is unbounded: {why}")]
    Unbounded {
        /// Why.
        why: String,
    },
    /// The arbitrary-precision route takes at most [`crate::mp::MAX_MP_DOF`] degrees of
    /// freedom.
    #[error(
        "the arbitrary-precision matrix route takes at most {max} degrees of freedom, the system has {n} (use at most 15 digits for larger systems)"
    )]
    TooManyDofMp {
        /// Degrees of freedom of the system.
        n: usize,
        /// [`crate::mp::MAX_MP_DOF`].
        max: usize,
    },
    /// A digit count outside `1..=max`.
    #[error(
        "digits = {digits} is not allowed: the arbitrary-precision matrix route takes 1 to {max} digits"
    )]
    Digits {
        /// Digits asked for.
        digits: u32,
        /// [`crate::mp::MAX_MP_DIGITS`].
        max: u32,
    },
    /// The estimated work of an arbitrary-precision evaluation exceeds the budget.
    #[error(
        "{digits} digits would need about {estimate:.1e} work units, over the budget of {budget:.1e} (about {max_digits} digits fit here; fewer times, a larger smallest t or fewer degrees of freedom also help)"
    )]
    TooExpensive {
        /// Digits asked for.
        digits: u32,
        /// Estimated work (multiplications × working-precision limbs²).
        estimate: f64,
        /// [`crate::mp::MP_WORK_BUDGET`].
        budget: f64,
        /// About how many digits fit the budget (0: none).
        max_digits: u32,
    },
    /// A request the arbitrary-precision route does not take (what is supported is named).
    #[error("to more than 15 digits: {reason}")]
    NotSupportedMp {
        /// What is not supported and what is.
        reason: String,
    },
    /// An error of the single-oscillator response solver.
    #[error(transparent)]
    Response(#[from] fracosc_response::Error),
}

impl Error {
    /// `true` for errors caused by the input (bad model, force, time or method), `false`
    /// for a computation that could not meet its target.
    ///
    /// # Examples
    /// ```
    /// assert!(fracosc_mdof::Error::Alpha(3.0).is_bad_input());
    /// ```
    pub fn is_bad_input(&self) -> bool {
        match self {
            Error::NotCertified { .. } | Error::NotConverged { .. } | Error::Overflow { .. } => {
                false
            }
            Error::Green(e) => e.is_bad_input(),
            Error::Response(e) => response_bad_input(e),
            _ => true,
        }
    }
}

fn response_bad_input(e: &fracosc_response::Error) -> bool {
    use fracosc_response::Error as R;
    !matches!(
        e,
        R::NotConverged { .. } | R::Overflow { .. } | R::Root { .. } | R::Coiflet(_)
    )
}
