//! The error type of `fracosc-response`.

/// Everything that can go wrong when computing a response.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// An oscillator parameter is out of its allowed range.
    #[error("parameter {name} = {value} is not allowed: {allowed}")]
    Parameter {
        /// the parameter's name (`m`, `c`, `k`, `alpha`, ...)
        name: &'static str,
        /// the value given
        value: f64,
        /// what is allowed
        allowed: &'static str,
    },
    /// A time point is negative, not finite, or beyond the range a method was prepared for.
    #[error("time t = {value:?} is not allowed: {allowed}")]
    Time {
        /// the time given
        value: f64,
        /// what is allowed
        allowed: &'static str,
    },
    /// A force formula could not be parsed.
    #[error("cannot parse force formula '{formula}': {reason}")]
    FormulaSyntax {
        /// the formula as given
        formula: String,
        /// what the parser reported
        reason: String,
    },
    /// A force formula uses a name that is neither `t`, a constant nor a known function.
    #[error(
        "unknown name '{name}' in force formula '{formula}'; allowed: the variable t, the constants pi and e, and exp ln log10 sqrt abs sin cos tan sinh cosh tanh heaviside step min max if"
    )]
    FormulaUnknownName {
        /// the formula as given
        formula: String,
        /// the unknown name
        name: String,
    },
    /// A force evaluates to NaN or infinity.
    #[error("force '{force}' is not finite at t = {t}: got {value}")]
    NonFiniteForce {
        /// the force's description
        force: String,
        /// where it was evaluated
        t: f64,
        /// the value obtained
        value: f64,
    },
    /// The derivative of a formula is not available (e.g. `abs`).
    #[error("cannot differentiate force formula '{formula}': {reason}")]
    FormulaDerivative {
        /// the formula as given
        formula: String,
        /// why
        reason: String,
    },
    /// Sampled force data are invalid.
    #[error("sampled force is invalid: {reason}")]
    Samples {
        /// what is wrong, quoting the offending value
        reason: String,
    },
    /// A force specification is invalid (e.g. a non-positive base of `h^(v t + θ)`).
    #[error("force parameter {name} = {value} is not allowed: {allowed}")]
    ForceParameter {
        /// the parameter's name
        name: &'static str,
        /// the value given
        value: f64,
        /// what is allowed
        allowed: &'static str,
    },
    /// The chosen method does not apply to this force or setting.
    #[error("method '{method}' does not apply: {reason}")]
    MethodNotApplicable {
        /// the method asked for
        method: &'static str,
        /// why it does not apply
        reason: String,
    },
    /// A method option is out of range.
    #[error("option {name} = {value} is not allowed: {allowed}")]
    Option {
        /// the option's name
        name: &'static str,
        /// the value given
        value: f64,
        /// what is allowed
        allowed: &'static str,
    },
    /// A computation could not reach its target accuracy.
    #[error(
        "no convergence in {what} after {steps} steps (error estimate {estimate:e}, wanted {wanted:e})"
    )]
    NotConverged {
        /// which computation
        what: &'static str,
        /// work done
        steps: usize,
        /// the last error estimate
        estimate: f64,
        /// the target
        wanted: f64,
    },
    /// The requested precision is outside what the arbitrary-precision path supports.
    #[error("digits = {digits} is not allowed: {allowed}")]
    Digits {
        /// digits asked for
        digits: u32,
        /// what is allowed
        allowed: &'static str,
    },
    /// An arbitrary-precision request whose plan exceeds a documented limit
    /// ([`crate::MAX_WORKING_BITS`], [`crate::MAX_TERMS`], [`crate::MAX_WORK`]); refused before
    /// computing.
    #[error(
        "the arbitrary-precision request needs {what} = {planned:.3e}, over the limit {limit:.3e}; ask for fewer digits or a smaller t (the series cancels about 0.4343 max(s+, |rate|) t digits)"
    )]
    Budget {
        /// which quantity of the plan
        what: &'static str,
        /// the planned amount
        planned: f64,
        /// the limit
        limit: f64,
    },
    /// The characteristic function has no zero where one was expected.
    #[error("cannot locate the complex zero of m s^2 + c s^alpha + k: {reason}")]
    Root {
        /// what went wrong
        reason: String,
    },
    /// A result exceeds the f64 range although the inputs are valid.
    #[error(
        "{quantity} at t = {t} exceeds the f64 range (about 1.8e308); the arbitrary-precision path (--digits, solve_mp) computes it"
    )]
    Overflow {
        /// which quantity (`y`, `ydot`, or an error estimate)
        quantity: &'static str,
        /// where
        t: f64,
    },
    /// A request would exceed the work limit of a method; refused before computing.
    #[error("{what} needs about {needed:e} {unit}, more than the limit {limit:e}; {hint}")]
    TooExpensive {
        /// which computation
        what: &'static str,
        /// the estimated work
        needed: f64,
        /// the unit of work (panels, steps × modes, ...)
        unit: &'static str,
        /// the limit
        limit: f64,
        /// what to do instead
        hint: &'static str,
    },
    /// The oscillator's damping ratio `ε = c ω₀^α / k` (`ω₀ = √(k/m)`) is outside the range
    /// where the Green's function is represented to its accuracy contract.
    #[error("damping ratio c (k/m)^(alpha/2) / k = {ratio:e} is not supported: {allowed}")]
    DampingRatio {
        /// the ratio of the given parameters
        ratio: f64,
        /// what is allowed
        allowed: &'static str,
    },
    /// A derived output (acceleration, damper force, energy) that this force, method or
    /// setting cannot produce with a verified error estimate.
    #[error("output {output} is not available: {reason}")]
    OutputNotSupported {
        /// the output's name (`yddot`, `damper`, `spring`, `energy`)
        output: &'static str,
        /// why, and what is supported
        reason: String,
    },
    /// An error from the Green's-function crate (oscillator parameters, kernel evaluation).
    #[error(transparent)]
    Green(#[from] fracosc_green::Error),
    /// An error from the Coiflet crate.
    #[error("coiflet: {0}")]
    Coiflet(#[from] fracosc_coiflet::Error),
}
