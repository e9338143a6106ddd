//! The error type of `fracosc-expr`: every way an expression can be refused, in words.

/// Why an expression was refused or could not be evaluated.
///
/// Positions are 1-based character positions in the text as given.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// Nothing but whitespace was given.
    #[error("empty expression")]
    Empty,
    /// The text is longer than the length limit.
    #[error("the expression is {len} characters long; at most {max} are allowed")]
    TooLong {
        /// length of the text in characters
        len: usize,
        /// the limit
        max: usize,
    },
    /// Parentheses, function calls, signs and powers nest deeper than the depth limit.
    #[error(
        "the expression nests deeper than {max} levels at position {pos} (each parenthesis, function call, sign and power counts as a level)"
    )]
    TooDeep {
        /// where the limit was passed
        pos: usize,
        /// the limit
        max: usize,
    },
    /// The expression (or its derivative) has more parts than the node limit.
    #[error("the expression has more than {max} parts (numbers, names and operations)")]
    TooManyNodes {
        /// the limit
        max: usize,
    },
    /// A character that is not part of the grammar.
    #[error("unexpected character '{ch}' at position {pos}{hint}")]
    UnexpectedChar {
        /// the character
        ch: char,
        /// where
        pos: usize,
        /// a suggestion (may be empty), starting with `"; "`
        hint: &'static str,
    },
    /// A name that is not allowed here.
    #[error("unknown name '{name}' at position {pos}; allowed: {allowed}")]
    UnknownName {
        /// the name
        name: String,
        /// where
        pos: usize,
        /// what is allowed in this kind of value
        allowed: &'static str,
    },
    /// `inf`, `infinity` or `nan` was written.
    #[error("'{name}' is not a finite number")]
    NonFiniteName {
        /// the name as written
        name: String,
    },
    /// Two values side by side without an operator, as in `2t`.
    #[error("missing `*` between `{left}` and `{right}` at position {pos}")]
    MissingOperator {
        /// the text before the gap
        left: String,
        /// the text after the gap
        right: String,
        /// position of `right`
        pos: usize,
    },
    /// An operator with nothing (or another operator) after it, as in `1+` or `2*/3`.
    #[error("expected a number, name or '(' after '{op}' at position {pos}, found {found}")]
    MissingOperand {
        /// the operator
        op: String,
        /// its position
        pos: usize,
        /// what came instead (`the end`, or the token quoted)
        found: String,
    },
    /// A token where a value must begin, as in `*2` or `(/3)`.
    #[error("unexpected '{token}' at position {pos}: a number, name or '(' is expected here")]
    UnexpectedToken {
        /// the token
        token: String,
        /// where
        pos: usize,
    },
    /// `**` written for a power.
    #[error("'**' at position {pos} is not an operator: write ^ for powers (t^2)")]
    DoubleStar {
        /// position of the second `*`
        pos: usize,
    },
    /// A `(` that is never closed or a `)` without its `(`.
    #[error("unbalanced parenthesis at position {pos}: {what}")]
    Unbalanced {
        /// where
        pos: usize,
        /// which kind
        what: &'static str,
    },
    /// `()` with nothing inside.
    #[error("empty parentheses at position {pos}")]
    EmptyParens {
        /// position of `(`
        pos: usize,
    },
    /// A function name without `(...)`, as in `sin t`.
    #[error(
        "function '{name}' at position {pos} needs its argument in parentheses, as in {}",
        call_example(name)
    )]
    FunctionWithoutParens {
        /// the function
        name: String,
        /// where
        pos: usize,
    },
    /// An imaginary literal right after `/` (`pi/4i`), which reads as `(pi/4)·i` to some and
    /// as `pi/(4i)` to others.
    #[error(
        "'{literal}' after '/' at position {pos} is ambiguous: write a/{number}*i for (a/{number})·i or a/({literal}) for a/({number}·i)"
    )]
    AmbiguousImaginary {
        /// the literal, with its `i`
        literal: String,
        /// the literal without `i`
        number: String,
        /// where
        pos: usize,
    },
    /// A numeric literal whose exponent is beyond the allowed magnitude.
    #[error("the exponent of '{literal}' is beyond ±{max}")]
    ExponentTooLarge {
        /// the literal
        literal: String,
        /// the limit
        max: u32,
    },
    /// An imaginary literal or `i` where a real value is required.
    #[error(
        "imaginary number '{literal}' at position {pos} is not allowed here: the value must be real"
    )]
    ImaginaryNotAllowed {
        /// the literal
        literal: String,
        /// where
        pos: usize,
    },
    /// The value (or a part of a constant expression) is NaN or infinite.
    #[error("the value is not a finite number (a part evaluates to {value})")]
    NotFinite {
        /// the non-finite value found (converted to f64 for arbitrary precision)
        value: f64,
    },
    /// In arbitrary precision, a part of the expression is beyond the magnitude limit.
    #[error("a part of the expression is beyond 2^±{max} in magnitude")]
    MagnitudeOutOfRange {
        /// the limit of the binary exponent
        max: u32,
    },
    /// An operation that complex values do not support here.
    #[error("{what} is not supported for complex values")]
    ComplexUnsupported {
        /// the operation
        what: String,
    },
    /// A constant was asked for but the expression uses `t`.
    #[error("the expression uses the variable t; a constant is expected here")]
    UsesVariable,
    /// A real value was asked for but the expression is complex.
    #[error("the expression is complex; a real number is expected here")]
    NotReal,
    /// A function called with the wrong number of arguments, as in `min(t)`.
    #[error("{name} takes {}, got {got} at position {pos}", arguments(*.expected))]
    WrongArgumentCount {
        /// the function as written
        name: String,
        /// how many it takes
        expected: usize,
        /// how many were given
        got: usize,
        /// position of the function's name
        pos: usize,
    },
    /// A comparison chained to another, as in `1 < t < 2`.
    #[error(
        "comparisons do not chain: '{op}' at position {pos} follows a comparison; write (1 < t) && (t < 2) for 1 < t < 2"
    )]
    ChainedComparison {
        /// the second comparison operator
        op: String,
        /// its position
        pos: usize,
    },
    /// In arbitrary precision, a comparison (or `heaviside`, `if`, `&&`, `||`, the sign in the
    /// derivative of `abs`) whose operands are not exact and lie closer together than the
    /// bound on their rounding errors: either branch could be the true one.
    #[error(
        "a comparison in the expression is too close to call at {prec} bits: its two sides differ by less than their rounding error bound (about 2^{gap_exp}); evaluate away from the switching point or with exact operands"
    )]
    TooCloseToCall {
        /// the working precision
        prec: u32,
        /// binary exponent of the error bound that the difference did not exceed
        gap_exp: i64,
    },
    /// [`crate::Expr::breakpoints`] was given an interval that is not `t0 ≤ t1`, both finite.
    #[error("the interval [{t0}, {t1}] is not allowed: it must have finite ends with t0 <= t1")]
    BadInterval {
        /// the start
        t0: f64,
        /// the end
        t1: f64,
    },
    /// [`crate::Expr::breakpoints`] found more switching points than its cap.
    #[error(
        "the expression switches more than {max} times on [{t0}, {t1}]; split the interval (at most {max} breakpoints are listed)"
    )]
    TooManyBreakpoints {
        /// the cap ([`crate::MAX_BREAKPOINTS`])
        max: usize,
        /// the start of the interval
        t0: f64,
        /// the end of the interval
        t1: f64,
    },
    /// [`crate::Expr::breakpoints`] sampled an argument whose roots are closer together than
    /// its grids resolve (two grids count different sign changes).
    #[error(
        "the switching points on [{t0}, {t1}] are closer together than a grid of 2 x {cells} cells resolves; split the interval"
    )]
    UnresolvedBreakpoints {
        /// [`crate::BREAKPOINT_GRID`]
        cells: usize,
        /// the start of the interval
        t0: f64,
        /// the end of the interval
        t1: f64,
    },
    /// A working precision outside the supported range.
    #[error("precision {prec} bits is not allowed: it must lie in {min}..={max}")]
    PrecisionOutOfRange {
        /// the precision asked for
        prec: u32,
        /// the smallest allowed
        min: u32,
        /// the largest allowed
        max: u32,
    },
}

/// "1 argument", "2 arguments".
fn arguments(n: usize) -> String {
    if n == 1 {
        "1 argument".to_string()
    } else {
        format!("{n} arguments")
    }
}

/// How a call of `name` is written, for messages.
fn call_example(name: &str) -> String {
    match name {
        "min" | "max" => format!("{name}(t, 1)"),
        "if" => "if(t < 1, 2, 0)".to_string(),
        _ => format!("{name}(t)"),
    }
}
