//! The one number grammar of fracosc: every numeric flag, complex point and force formula is
//! read by this crate, evaluated in f64 or in arbitrary precision (MPFR through `rug`), and a
//! formula can be differentiated symbolically in `t`.
//!
//! # Grammar
//! Numbers `2`, `0.5`, `.5`, `5.`, `1e3`, `2.5E-4` (an exponent only when digits follow);
//! the constants `pi` and `e`; the variable `t` in formulas ([`Syntax::FORMULA`]); the
//! imaginary unit `i` and imaginary literals `4i` in complex values ([`Syntax::COMPLEX`]);
//! `+ - * / ^`, parentheses and the functions `exp ln log10 sqrt abs sin cos tan sinh cosh
//! tanh heaviside` (argument in parentheses; `step` is another name of `heaviside`), the
//! two-argument `min(a, b)`, `max(a, b)` and the three-argument `if(c, a, b)`; the
//! comparisons `< <= > >= == !=` (value 1 or 0) and `&&`, `||`. Precedence, loosest first:
//!
//! | operators | associativity |
//! |---|---|
//! | `\|\|` | left |
//! | `&&` | left |
//! | `< <= > >= == !=` | none (`1 < t < 2` is refused) |
//! | `+ -` (binary) | left |
//! | `* /` | left |
//! | `-` `+` (unary) | — |
//! | `^` | right; its exponent may carry a sign |
//!
//! as in mathematics, Python and Fortran: `-t^2 = -(t^2)`, `-2^2 = -4`, `2^-1 = 0.5`,
//! `2^3^2 = 2^9`, `2+-t^2 = 2 - t^2`, `-sin(t)^2 = -(sin t)^2`, `2*-3 = -6`,
//! `t-1 < 2*t` compares `t-1` with `2*t`, and `8*(t<=1)` needs its parentheses. Products are
//! written out: `2t` is refused with "missing `*` between `2` and `t`". A literal with an
//! `i` suffix is one value (`(1+2i)^2`); right after `/` it is refused as ambiguous
//! (`pi/4i`): write `pi/4*i` for `(π/4) i` or `pi/(4i)`.
//!
//! # Piecewise formulas
//! `heaviside(x)` is 1 for `x ≥ 0` (1 at `x = 0`) and 0 for `x < 0`; `if(c, a, b)` is `a`
//! where `c ≠ 0` and `b` where `c = 0`; `&&` and `||` read a non-zero operand as true. Both
//! branches of an `if` are evaluated (a NaN in the branch not taken is harmless; a NaN
//! condition is not). In f64 comparisons use the rounded values. In arbitrary precision a
//! decision is exact when its operands are exact and is otherwise made from a bound on
//! their rounding errors; one too close to call is refused with
//! [`Error::TooCloseToCall`] ([`Expr::eval_mp_branches`] reports it and the branches taken
//! instead). The derivative is the derivative away from the switching points (no Dirac
//! deltas); [`Expr::breakpoints`] lists the switching points on an interval.
//!
//! # Limits
//! Checked before anything deep happens: at most [`MAX_LEN`] characters, nesting depth at most
//! [`MAX_DEPTH`] (each parenthesis, function call, unary sign and `^` is a level), at most
//! [`MAX_NODES`] parts, literal exponents within ±[`MAX_LITERAL_EXPONENT`]; in arbitrary
//! precision at most [`MAX_PREC`] bits and intermediate values within `2^±`[`MAX_MP_EXPONENT`].
//! Each limit has its own [`Error`] variant that names it.
//!
//! # Accuracy
//! In f64 each operation is the platform's (IEEE `+ - * /`, `powf`, libm functions); a plain
//! decimal literal is read by `str::parse::<f64>` (correctly rounded). In arbitrary
//! precision each operation is correctly rounded at the working precision: a decimal
//! literal is rounded once from its text (a 40-digit literal keeps its digits), `pi` and `e`
//! are correctly rounded constants. `e^x` is evaluated as `exp(x)` in both.
//!
//! ```
//! use fracosc_expr::{Syntax, parse, number};
//! assert_eq!(number("-2^2")?, -4.0);
//! assert_eq!(number("1e3")?, 1000.0);
//! let f = parse("exp(-t^2)", Syntax::FORMULA)?;
//! assert_eq!(f.eval(2.0)?, (-4f64).exp());
//! let d = f.derivative()?;
//! assert!((d.eval(1.0)? + 2.0 * (-1f64).exp()).abs() < 1e-16);
//! let pulse = parse("8*(t<=1) + min(t, 2)", Syntax::FORMULA)?;
//! assert_eq!((pulse.eval(1.0)?, pulse.eval(3.0)?), (9.0, 2.0));
//! assert_eq!(pulse.breakpoints(0.0, 5.0)?, vec![1.0, 2.0]);
//! # Ok::<(), fracosc_expr::Error>(())
//! ```

mod breakpoints;
mod deriv;
mod error;
mod eval;
mod expr;
mod lex;
mod limits;
mod parse;

pub use error::Error;
pub use eval::Branched;
pub use expr::{Expr, Func, Syntax};
pub use limits::{
    BREAKPOINT_GRID, Limits, MAX_BREAKPOINTS, MAX_DEPTH, MAX_DERIVATIVE_NODES, MAX_LEN,
    MAX_LITERAL_EXPONENT, MAX_MP_EXPONENT, MAX_NODES, MAX_PREC,
};

use num_complex::Complex64;
use rug::{Complex, Float};

/// Parses `src` under `syntax` with the default [`Limits`].
///
/// # Errors
/// Every [`Error`] variant of the grammar and the limits, with the position of the problem.
///
/// # Examples
/// ```
/// use fracosc_expr::{Error, Syntax, parse};
/// let f = parse("2^(-t)*ln(t^2+7/10)*sin(10*pi*t)^9", Syntax::FORMULA)?;
/// assert!(f.uses_variable());
/// let e = parse("sin(2t)", Syntax::FORMULA).unwrap_err();
/// assert_eq!(e.to_string(), "missing `*` between `2` and `t` at position 6");
/// assert!(matches!(parse("t", Syntax::CONSTANT), Err(Error::UnknownName { .. })));
/// # Ok::<(), fracosc_expr::Error>(())
/// ```
pub fn parse(src: &str, syntax: Syntax) -> Result<Expr, Error> {
    parse::parse(src, syntax, &Limits::DEFAULT)
}

/// Parses `src` under `syntax` with tighter `limits`.
///
/// # Errors
/// As [`parse`].
///
/// # Examples
/// ```
/// use fracosc_expr::{Error, Limits, Syntax, parse_with};
/// let e = parse_with("t+t+t", Syntax::FORMULA, &Limits::at_most(100, 10, 4)).unwrap_err();
/// assert!(matches!(e, Error::TooManyNodes { max: 4 }));
/// ```
pub fn parse_with(src: &str, syntax: Syntax, limits: &Limits) -> Result<Expr, Error> {
    parse::parse(src, syntax, limits)
}

fn check_len(src: &str) -> Result<(), Error> {
    // Byte length bounds the character count from above: cheap test first.
    if src.len() > MAX_LEN {
        let len = src.chars().count();
        if len > MAX_LEN {
            return Err(Error::TooLong { len, max: MAX_LEN });
        }
    }
    Ok(())
}

/// A real constant (a numeric flag) in f64. A plain decimal literal (`-1.5e-3`) is read
/// directly by `str::parse::<f64>`; anything else is parsed and evaluated.
///
/// # Errors
/// As [`parse`] with [`Syntax::CONSTANT`], and [`Error::NotFinite`] when a part of the value
/// is NaN or infinite (`1/0`, `1e400`).
///
/// # Examples
/// ```
/// use fracosc_expr::number;
/// assert_eq!(number("pi/4")?, std::f64::consts::FRAC_PI_4);
/// assert_eq!(number("0.1")?, 0.1);
/// assert_eq!(number("2^-1")?, 0.5);
/// assert!(number("1/0").is_err());
/// # Ok::<(), fracosc_expr::Error>(())
/// ```
pub fn number(src: &str) -> Result<f64, Error> {
    check_len(src)?;
    let s = src.trim();
    if lex::is_plain_decimal(s)
        && let Ok(v) = s.parse::<f64>()
    {
        return if v.is_finite() {
            Ok(v)
        } else {
            Err(Error::NotFinite { value: v })
        };
    }
    parse(s, Syntax::CONSTANT)?.value()
}

/// A real constant at `prec` bits: a decimal literal rounded once at that precision, `pi`
/// at that precision, every operation correctly rounded.
///
/// # Errors
/// As [`number`], and [`Error::PrecisionOutOfRange`], [`Error::MagnitudeOutOfRange`].
///
/// # Examples
/// ```
/// let x = fracosc_expr::number_mp("0.1234567890123456789012345678901234567891", 200)?;
/// assert_eq!(
///     x.to_string_radix(10, Some(40)),
///     "1.234567890123456789012345678901234567891e-1"
/// );
/// # Ok::<(), fracosc_expr::Error>(())
/// ```
pub fn number_mp(src: &str, prec: u32) -> Result<Float, Error> {
    check_len(src)?;
    eval::check_prec(prec)?;
    let s = src.trim();
    if lex::is_plain_decimal(s) {
        let x = eval::literal_mp(s, prec)?;
        return if x.is_finite() {
            Ok(x)
        } else {
            Err(Error::NotFinite { value: x.to_f64() })
        };
    }
    parse(s, Syntax::CONSTANT)?.value_mp(prec)
}

/// A complex constant (`-3+4i`, `2i`, `i`, `pi/4-1e-3i`) in f64.
///
/// # Errors
/// As [`parse`] with [`Syntax::COMPLEX`], and the errors of [`Expr::value_complex`].
///
/// # Examples
/// ```
/// let z = fracosc_expr::complex("1e-3-1e-3i")?;
/// assert_eq!((z.re, z.im), (1e-3, -1e-3));
/// # Ok::<(), fracosc_expr::Error>(())
/// ```
pub fn complex(src: &str) -> Result<Complex64, Error> {
    check_len(src)?;
    let s = src.trim();
    if lex::is_plain_decimal(s) {
        return number(s).map(|re| Complex64::new(re, 0.0));
    }
    parse(s, Syntax::COMPLEX)?.value_complex()
}

/// A complex constant at `prec` bits.
///
/// # Errors
/// As [`complex`], and [`Error::PrecisionOutOfRange`], [`Error::MagnitudeOutOfRange`].
///
/// # Examples
/// ```
/// let z = fracosc_expr::complex_mp("-3+4i", 128)?;
/// assert_eq!((z.real().to_f64(), z.imag().to_f64()), (-3.0, 4.0));
/// # Ok::<(), fracosc_expr::Error>(())
/// ```
pub fn complex_mp(src: &str, prec: u32) -> Result<Complex, Error> {
    check_len(src)?;
    eval::check_prec(prec)?;
    parse(src.trim(), Syntax::COMPLEX)?.value_complex_mp(prec)
}
