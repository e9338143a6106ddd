//! The limits every expression is checked against before it is parsed deeply or evaluated:
//! length, nesting depth, node count, literal exponents, precision and magnitude in
//! arbitrary precision.

/// Longest accepted text, in characters.
pub const MAX_LEN: usize = 10_000;

/// Deepest accepted nesting. Each `(`, function call, unary sign and `^` opens a level, so
/// `-(-(t))` has depth 4 and a run of 201 minus signs is refused.
pub const MAX_DEPTH: usize = 200;

/// Most parts (literals, names, operations) of a parsed expression; its derivative may have
/// up to [`MAX_DERIVATIVE_NODES`].
pub const MAX_NODES: usize = 10_000;

/// Most parts of a derivative (the derivative shares the parts of the expression, so it grows
/// by at most a few parts per part).
pub const MAX_DERIVATIVE_NODES: usize = 10 * MAX_NODES;

/// Largest magnitude of the exponent of a decimal literal (`1e100000` is the largest power of
/// ten that can be written as a literal).
pub const MAX_LITERAL_EXPONENT: u32 = 100_000;

/// Largest working precision in bits (about 315,000 decimal digits).
pub const MAX_PREC: u32 = 1 << 20;

/// Largest binary exponent of any intermediate value in arbitrary precision: beyond
/// `2^±1048576` an evaluation is refused rather than left to grind (a sine of such a number
/// would need a million bits of π).
pub const MAX_MP_EXPONENT: u32 = 1 << 20;

/// Length, depth and node limits for [`crate::parse_with`].
///
/// The defaults ([`Limits::DEFAULT`]) are also the ceilings: [`Limits::at_most`] can only
/// tighten them, so no choice of limits lets parsing recurse deeper than [`MAX_DEPTH`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    pub(crate) max_len: usize,
    pub(crate) max_depth: usize,
    pub(crate) max_nodes: usize,
}

impl Limits {
    /// [`MAX_LEN`], [`MAX_DEPTH`], [`MAX_NODES`].
    pub const DEFAULT: Limits = Limits {
        max_len: MAX_LEN,
        max_depth: MAX_DEPTH,
        max_nodes: MAX_NODES,
    };

    /// Tighter limits; each value is capped at its default.
    ///
    /// # Examples
    /// ```
    /// use fracosc_expr::{Error, Limits, Syntax, parse_with};
    /// let tight = Limits::at_most(100, 3, 50);
    /// assert!(parse_with("(((1)))", Syntax::CONSTANT, &tight).is_ok());
    /// let e = parse_with("((((1))))", Syntax::CONSTANT, &tight).unwrap_err();
    /// assert!(matches!(e, Error::TooDeep { max: 3, .. }));
    /// ```
    pub fn at_most(max_len: usize, max_depth: usize, max_nodes: usize) -> Limits {
        Limits {
            max_len: max_len.min(MAX_LEN),
            max_depth: max_depth.min(MAX_DEPTH),
            max_nodes: max_nodes.min(MAX_NODES),
        }
    }

    /// The length limit in characters.
    pub fn max_len(&self) -> usize {
        self.max_len
    }

    /// The depth limit.
    pub fn max_depth(&self) -> usize {
        self.max_depth
    }

    /// The node limit.
    pub fn max_nodes(&self) -> usize {
        self.max_nodes
    }
}

/// Most switching points [`crate::Expr::breakpoints`] lists on one interval; more is
/// [`crate::Error::TooManyBreakpoints`].
pub const MAX_BREAKPOINTS: usize = 1_000;

/// [`crate::Expr::breakpoints`] samples a switching argument that is not affine in `t` on
/// twice this many equal cells, and checks the number of sign changes on a second grid of
/// 5003 cells (when the two disagree the interval is refused as unresolved). Two roots of
/// one argument in the same cell of both grids cancel and are not seen; a root of odd
/// multiplicity alone in its cell is always found.
pub const BREAKPOINT_GRID: usize = 4_096;
