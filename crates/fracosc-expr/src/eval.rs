//! Evaluation, real and complex, in f64 and in arbitrary precision (MPFR through `rug`).
//!
//! Every evaluation is one loop over the parts in order. In f64 each operation is the
//! platform's (IEEE arithmetic, `powf`, `exp`, …); in arbitrary precision each operation is
//! correctly rounded at the working precision, a decimal literal is rounded once from its
//! text, and `pi`, `e` are the constants at that precision. `e^x` is evaluated as `exp(x)`
//! in both, and `x^2` as `x·x` in f64 (correctly rounded, where `powf` may be an ulp off).

use crate::error::Error;
use crate::expr::{CmpOp, Expr, Func, Node};
use crate::limits::{MAX_MP_EXPONENT, MAX_PREC};
use num_complex::Complex64;
use rug::float::Round;
use rug::ops::Pow;
use rug::{Complex, Float};
use std::cmp::Ordering;

fn func_f64(f: Func, x: f64) -> f64 {
    match f {
        Func::Exp => x.exp(),
        Func::Ln => x.ln(),
        Func::Log10 => x.log10(),
        Func::Sqrt => x.sqrt(),
        Func::Abs => x.abs(),
        Func::Sin => x.sin(),
        Func::Cos => x.cos(),
        Func::Tan => x.tan(),
        Func::Sinh => x.sinh(),
        Func::Cosh => x.cosh(),
        Func::Tanh => x.tanh(),
        Func::Heaviside => {
            if x >= 0.0 {
                1.0
            } else if x < 0.0 {
                0.0
            } else {
                f64::NAN
            }
        }
    }
}

/// 1 or 0 for a comparison, NaN when an operand is NaN.
fn cmp_f64(op: CmpOp, a: f64, b: f64) -> f64 {
    match a.partial_cmp(&b) {
        Some(ord) => f64::from(u8::from(op.holds(ord))),
        None => f64::NAN,
    }
}

/// The truth of a value: `Some(x ≠ 0)`, `None` for NaN.
fn truth_f64(x: f64) -> Option<bool> {
    (!x.is_nan()).then_some(x != 0.0)
}

fn sign_f64(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else if x == 0.0 {
        0.0
    } else {
        f64::NAN
    }
}

/// The f64 value of part `i` given the values of the earlier parts.
fn step_f64(nodes: &[Node], v: &[f64], i: usize, t: f64) -> f64 {
    match nodes[i] {
        Node::Lit { value, .. } => value,
        Node::Int(k) => f64::from(k),
        Node::Pi => std::f64::consts::PI,
        Node::E => std::f64::consts::E,
        Node::T => t,
        Node::I => f64::NAN,
        Node::Neg(a) => -v[a],
        Node::Add(a, b) => v[a] + v[b],
        Node::Sub(a, b) => v[a] - v[b],
        Node::Mul(a, b) => v[a] * v[b],
        Node::Div(a, b) => v[a] / v[b],
        Node::Pow(a, b) => {
            if matches!(nodes[a], Node::E) {
                v[b].exp()
            } else if v[b] == 2.0 {
                // correctly rounded, where `powf` may be an ulp off
                v[a] * v[a]
            } else {
                v[a].powf(v[b])
            }
        }
        Node::Call(f, a) => func_f64(f, v[a]),
        Node::Sign(a) => sign_f64(v[a]),
        Node::Cmp(op, a, b) => cmp_f64(op, v[a], v[b]),
        Node::And(a, b) => match (truth_f64(v[a]), truth_f64(v[b])) {
            (Some(x), Some(y)) => f64::from(u8::from(x && y)),
            _ => f64::NAN,
        },
        Node::Or(a, b) => match (truth_f64(v[a]), truth_f64(v[b])) {
            (Some(x), Some(y)) => f64::from(u8::from(x || y)),
            _ => f64::NAN,
        },
        Node::Min(a, b) => {
            if v[a].is_nan() || v[b].is_nan() {
                f64::NAN
            } else {
                v[a].min(v[b])
            }
        }
        Node::Max(a, b) => {
            if v[a].is_nan() || v[b].is_nan() {
                f64::NAN
            } else {
                v[a].max(v[b])
            }
        }
        Node::If(c, a, b) => match truth_f64(v[c]) {
            Some(true) => v[a],
            Some(false) => v[b],
            None => f64::NAN,
        },
    }
}

/// The f64 values of the parts that do not depend on `t` (NaN for those that do).
pub(crate) fn constant_parts(e: &Expr) -> Vec<f64> {
    let mut v = Vec::with_capacity(e.nodes.len());
    for i in 0..e.nodes.len() {
        let x = if e.varies[i] {
            f64::NAN
        } else {
            step_f64(&e.nodes, &v, i, f64::NAN)
        };
        v.push(x);
    }
    v
}

/// Checks a precision against rug's and this crate's range.
pub(crate) fn check_prec(prec: u32) -> Result<(), Error> {
    let min = rug::float::prec_min().max(2);
    if (min..=MAX_PREC).contains(&prec) {
        Ok(())
    } else {
        Err(Error::PrecisionOutOfRange {
            prec,
            min,
            max: MAX_PREC,
        })
    }
}

fn check_magnitude(x: &Float) -> Result<(), Error> {
    if let Some(e) = x.get_exp()
        && e.unsigned_abs() > MAX_MP_EXPONENT
    {
        return Err(Error::MagnitudeOutOfRange {
            max: MAX_MP_EXPONENT,
        });
    }
    Ok(())
}

/// A decimal literal rounded once at `prec` bits.
pub(crate) fn literal_mp(text: &str, prec: u32) -> Result<Float, Error> {
    literal_mp_round(text, prec).map(|(x, _)| x)
}

/// A decimal literal rounded once at `prec` bits, with the ternary value of the rounding.
fn literal_mp_round(text: &str, prec: u32) -> Result<(Float, Ordering), Error> {
    let parsed = Float::parse(text).map_err(|_| Error::UnexpectedToken {
        token: text.chars().take(24).collect(),
        pos: 1,
    })?;
    Ok(Float::with_val_round(prec, parsed, Round::Nearest))
}

/// `f(x)` correctly rounded at `prec` bits, with MPFR's ternary value (`Equal` when exact).
fn func_mp(f: Func, x: &Float, prec: u32) -> (Float, Ordering) {
    let (mut y, o) = Float::with_val_round(prec, x, Round::Nearest);
    let n = Round::Nearest;
    let o2 = match f {
        Func::Exp => y.exp_round(n),
        Func::Ln => y.ln_round(n),
        Func::Log10 => y.log10_round(n),
        Func::Sqrt => y.sqrt_round(n),
        Func::Abs => {
            y.abs_mut();
            Ordering::Equal
        }
        Func::Sin => y.sin_round(n),
        Func::Cos => y.cos_round(n),
        Func::Tan => y.tan_round(n),
        Func::Sinh => y.sinh_round(n),
        Func::Cosh => y.cosh_round(n),
        Func::Tanh => y.tanh_round(n),
        Func::Heaviside => {
            let h = if y.is_nan() {
                Float::with_val(prec, rug::float::Special::Nan)
            } else {
                Float::with_val(prec, u8::from(y.cmp0() != Some(Ordering::Less)))
            };
            return (h, Ordering::Equal);
        }
    };
    // An argument rounded on the way in (higher precision than `prec`) makes the result
    // inexact as well.
    (y, if o == Ordering::Equal { o2 } else { o })
}

fn nan(prec: u32) -> Float {
    Float::with_val(prec, rug::float::Special::Nan)
}

fn int01(prec: u32, b: bool) -> Float {
    Float::with_val(prec, u8::from(b))
}

/// The truth of a value as rounded: `Some(x ≠ 0)`, `None` for NaN.
fn truth_mp(x: &Float) -> Option<bool> {
    (!x.is_nan()).then(|| !x.is_zero())
}

/// The value of part `i` at `prec` bits with its ternary value (`Equal`: the operation was
/// exact on its operands).
fn step_mp(
    nodes: &[Node],
    v: &[Float],
    i: usize,
    t: &Float,
    prec: u32,
) -> Result<(Float, Ordering), Error> {
    let n = Round::Nearest;
    let eq = |x: Float| (x, Ordering::Equal);
    let (x, o) = match &nodes[i] {
        Node::Lit { text, .. } => literal_mp_round(text, prec)?,
        Node::Int(k) => Float::with_val_round(prec, *k, n),
        Node::Pi => Float::with_val_round(prec, rug::float::Constant::Pi, n),
        Node::E => func_mp(Func::Exp, &Float::with_val(prec, 1), prec),
        Node::T => Float::with_val_round(prec, t, n),
        Node::I => eq(nan(prec)),
        Node::Neg(a) => Float::with_val_round(prec, -&v[*a], n),
        Node::Add(a, b) => Float::with_val_round(prec, &v[*a] + &v[*b], n),
        Node::Sub(a, b) => Float::with_val_round(prec, &v[*a] - &v[*b], n),
        Node::Mul(a, b) => Float::with_val_round(prec, &v[*a] * &v[*b], n),
        Node::Div(a, b) => Float::with_val_round(prec, &v[*a] / &v[*b], n),
        Node::Pow(a, b) => {
            if matches!(nodes[*a], Node::E) {
                func_mp(Func::Exp, &v[*b], prec)
            } else {
                Float::with_val_round(prec, (&v[*a]).pow(&v[*b]), n)
            }
        }
        Node::Call(f, a) => func_mp(*f, &v[*a], prec),
        Node::Sign(a) => {
            let y = &v[*a];
            eq(if y.is_nan() {
                nan(prec)
            } else {
                Float::with_val(prec, y.cmp0().map_or(0, |o| o as i32))
            })
        }
        Node::Cmp(op, a, b) => eq(match v[*a].partial_cmp(&v[*b]) {
            Some(ord) => int01(prec, op.holds(ord)),
            None => nan(prec),
        }),
        Node::And(a, b) => eq(match (truth_mp(&v[*a]), truth_mp(&v[*b])) {
            (Some(x), Some(y)) => int01(prec, x && y),
            _ => nan(prec),
        }),
        Node::Or(a, b) => eq(match (truth_mp(&v[*a]), truth_mp(&v[*b])) {
            (Some(x), Some(y)) => int01(prec, x || y),
            _ => nan(prec),
        }),
        Node::Min(a, b) | Node::Max(a, b) => {
            let (x, y) = (&v[*a], &v[*b]);
            if x.is_nan() || y.is_nan() {
                eq(nan(prec))
            } else {
                let take_x = if matches!(nodes[i], Node::Min(..)) {
                    x <= y
                } else {
                    x >= y
                };
                Float::with_val_round(prec, if take_x { x } else { y }, n)
            }
        }
        Node::If(c, a, b) => match truth_mp(&v[*c]) {
            Some(true) => Float::with_val_round(prec, &v[*a], n),
            Some(false) => Float::with_val_round(prec, &v[*b], n),
            None => eq(nan(prec)),
        },
    };
    check_magnitude(&x)?;
    // A zero from non-zero operands is an MPFR underflow (below 2^-2^30, far beyond the
    // magnitude limit): refuse it rather than return 0.
    if x.is_zero() {
        let nonzero = |k: usize| !v[k].is_zero();
        let underflow = match &nodes[i] {
            Node::Mul(a, b) => nonzero(*a) && nonzero(*b),
            Node::Div(a, b) => nonzero(*a) && v[*b].is_finite(),
            Node::Pow(a, b) => nonzero(*a) && v[*b].is_finite(),
            Node::Call(Func::Exp, a) => v[*a].is_finite(),
            _ => false,
        };
        if underflow {
            return Err(Error::MagnitudeOutOfRange {
                max: MAX_MP_EXPONENT,
            });
        }
    }
    Ok((x, o))
}

fn not_finite_f64(x: f64) -> Result<f64, Error> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::NotFinite { value: x })
    }
}

impl Expr {
    /// The f64 values of every part at `t`.
    pub(crate) fn parts_f64(&self, t: f64) -> Vec<f64> {
        let mut v = self.consts.clone();
        for i in 0..self.nodes.len() {
            if self.varies[i] {
                v[i] = step_f64(&self.nodes, &v, i, t);
            }
        }
        v
    }

    /// The f64 value at `t`, NaN or infinite values included (the caller decides).
    ///
    /// # Examples
    /// ```
    /// let f = fracosc_expr::parse("-t^2", fracosc_expr::Syntax::FORMULA)?;
    /// assert_eq!(f.eval_f64(3.0), -9.0);
    /// assert!(fracosc_expr::parse("ln(t)", fracosc_expr::Syntax::FORMULA)?.eval_f64(-1.0).is_nan());
    /// # Ok::<(), fracosc_expr::Error>(())
    /// ```
    pub fn eval_f64(&self, t: f64) -> f64 {
        if !self.uses_t {
            return self.consts[self.root()];
        }
        let mut v = self.consts.clone();
        for i in 0..self.nodes.len() {
            if self.varies[i] {
                v[i] = step_f64(&self.nodes, &v, i, t);
            }
        }
        v[self.root()]
    }

    /// The f64 value at `t`.
    ///
    /// # Errors
    /// [`Error::NotFinite`] when the value is NaN or infinite; [`Error::NotReal`] for a
    /// complex expression.
    ///
    /// # Examples
    /// ```
    /// use fracosc_expr::{Error, Syntax, parse};
    /// let f = parse("10^(-t)*ln(t^2+3)*sin(4*pi*t)^6", Syntax::FORMULA)?;
    /// assert!(f.eval(0.125)?.abs() > 0.0);
    /// assert!(matches!(parse("1/t", Syntax::FORMULA)?.eval(0.0), Err(Error::NotFinite { .. })));
    /// # Ok::<(), fracosc_expr::Error>(())
    /// ```
    pub fn eval(&self, t: f64) -> Result<f64, Error> {
        if self.uses_i {
            return Err(Error::NotReal);
        }
        not_finite_f64(self.eval_f64(t))
    }

    /// The value of a real constant expression in f64. Every part must be finite, so
    /// `1/(1/0)` is refused rather than read as 0.
    ///
    /// # Errors
    /// [`Error::UsesVariable`], [`Error::NotReal`], [`Error::NotFinite`].
    ///
    /// # Examples
    /// ```
    /// let x = fracosc_expr::parse("2-pi/4", fracosc_expr::Syntax::CONSTANT)?.value()?;
    /// assert_eq!(x, 2.0 - std::f64::consts::PI / 4.0);
    /// # Ok::<(), fracosc_expr::Error>(())
    /// ```
    pub fn value(&self) -> Result<f64, Error> {
        if self.uses_t {
            return Err(Error::UsesVariable);
        }
        if self.uses_i {
            return Err(Error::NotReal);
        }
        for &x in &self.consts {
            not_finite_f64(x)?;
        }
        Ok(self.consts[self.root()])
    }

    /// The value at `t` with every operation correctly rounded at `prec` bits (`t` is taken
    /// as exact). A comparison, `heaviside`, `if` condition, `&&`/`||` or sign is decided
    /// exactly when its operands are exact and otherwise from a bound on their rounding
    /// errors (see [`Expr::eval_mp_branches`]); `min` and `max` need no decision.
    ///
    /// # Errors
    /// [`Error::PrecisionOutOfRange`], [`Error::NotReal`], [`Error::NotFinite`] for a NaN or
    /// infinite value, [`Error::MagnitudeOutOfRange`] when a part passes `2^±2^20`,
    /// [`Error::TooCloseToCall`] when a decision that reaches the value cannot be made at
    /// this precision (never a guessed branch).
    ///
    /// # Examples
    /// ```
    /// use rug::Float;
    /// let f = fracosc_expr::parse("exp(-6*t)", fracosc_expr::Syntax::FORMULA)?;
    /// let y = f.eval_mp(&Float::with_val(200, 0.5), 200)?;
    /// assert_eq!(y, Float::with_val(200, -3).exp());
    /// # Ok::<(), fracosc_expr::Error>(())
    /// ```
    pub fn eval_mp(&self, t: &Float, prec: u32) -> Result<Float, Error> {
        self.eval_mp_checked(t, prec, false)
    }

    /// The value at `t` at `prec` bits with the branches it took: each comparison,
    /// `heaviside`, `if`, `&&`, `||` and the sign in the derivative of `abs` is decided from a
    /// bound on the rounding errors of its operands (propagated part by part, first order
    /// with a safety factor 2), exactly when the operands are exact. A decision the bound
    /// cannot make is taken from the rounded values and reported in
    /// [`Branched::too_close`] instead of refused, so that a caller can inspect it; the
    /// decisions themselves are in [`Branched::decisions`], comparable between two
    /// precisions.
    ///
    /// # Errors
    /// As [`Expr::eval_mp`] except [`Error::TooCloseToCall`].
    ///
    /// # Examples
    /// ```
    /// use fracosc_expr::{Syntax, parse};
    /// use rug::Float;
    /// let f = parse("8*(t <= 1)", Syntax::FORMULA)?;
    /// // t = 1 and the literal 1 are exact: decided exactly, t - 1 = 0 and 1 <= 1.
    /// let b = f.eval_mp_branches(&Float::with_val(128, 1), 128)?;
    /// assert_eq!((b.value.to_f64(), b.too_close), (8.0, false));
    /// assert_eq!(b.decisions, [std::cmp::Ordering::Equal]);
    /// // Far from the switching point, a rounded t is decided from the error bound.
    /// let b = f.eval_mp_branches(&Float::with_val(128, 1.5), 128)?;
    /// assert_eq!((b.value.to_f64(), b.too_close), (0.0, false));
    /// // 0.1 is rounded, and so is the t given: too close to call.
    /// let g = parse("heaviside(t - 0.1)", Syntax::FORMULA)?;
    /// let b = g.eval_mp_branches(&Float::with_val(128, Float::parse("0.1").unwrap()), 128)?;
    /// assert!(b.too_close);
    /// # Ok::<(), fracosc_expr::Error>(())
    /// ```
    pub fn eval_mp_branches(&self, t: &Float, prec: u32) -> Result<Branched, Error> {
        self.eval_mp_inner(t, prec, false)
    }

    fn eval_mp_checked(&self, t: &Float, prec: u32, every_part: bool) -> Result<Float, Error> {
        let b = self.eval_mp_inner(t, prec, every_part)?;
        if b.too_close {
            return Err(Error::TooCloseToCall {
                prec,
                gap_exp: b.gap_exp,
            });
        }
        Ok(b.value)
    }

    fn eval_mp_inner(&self, t: &Float, prec: u32, every_part: bool) -> Result<Branched, Error> {
        check_prec(prec)?;
        if self.uses_i {
            return Err(Error::NotReal);
        }
        let n = self.nodes.len();
        let mut v: Vec<Float> = Vec::with_capacity(n);
        let mut track = self.switches.then(|| Tracker::new(n));
        for i in 0..n {
            let (x, o) = step_mp(&self.nodes, &v, i, t, prec)?;
            if every_part && !x.is_finite() {
                return Err(Error::NotFinite { value: x.to_f64() });
            }
            if let Some(tr) = track.as_mut() {
                tr.step(&self.nodes, &v, &x, o != Ordering::Equal, i, prec);
            }
            v.push(x);
        }
        let y = v.pop().unwrap_or_else(|| Float::new(prec));
        if !y.is_finite() {
            return Err(Error::NotFinite { value: y.to_f64() });
        }
        Ok(match track {
            Some(tr) => Branched {
                value: y,
                too_close: tr.tainted.last().copied().unwrap_or(false),
                decisions: tr.decisions,
                gap_exp: tr.gap_exp,
            },
            None => Branched {
                value: y,
                too_close: false,
                decisions: Vec::new(),
                gap_exp: 0,
            },
        })
    }

    /// The value of a real constant expression at `prec` bits (a decimal literal rounded
    /// once, so a 40-digit literal keeps its 40 digits; `pi` at the working precision).
    /// As in [`Expr::value`], every part must be finite.
    ///
    /// # Errors
    /// As [`Expr::eval_mp`], and [`Error::UsesVariable`].
    ///
    /// # Examples
    /// ```
    /// use rug::Float;
    /// let x = fracosc_expr::parse("pi/4", fracosc_expr::Syntax::CONSTANT)?.value_mp(300)?;
    /// assert_eq!(x, Float::with_val(300, rug::float::Constant::Pi) / 4);
    /// # Ok::<(), fracosc_expr::Error>(())
    /// ```
    pub fn value_mp(&self, prec: u32) -> Result<Float, Error> {
        if self.uses_t {
            return Err(Error::UsesVariable);
        }
        check_prec(prec)?;
        self.eval_mp_checked(&Float::new(prec), prec, true)
    }
}

// ---- branch decisions in arbitrary precision ------------------------------------------

/// The value of [`Expr::eval_mp_branches`]: the value and the branches taken.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Branched {
    /// The value at the working precision (finite).
    pub value: Float,
    /// Whether a decision that reaches the value could not be made from the error bound
    /// (the branch was taken from the rounded operands and may be the wrong one). An `if`
    /// branch not taken does not count.
    pub too_close: bool,
    /// The sign of each switching quantity in evaluation order, as decided: `a − b` of each
    /// comparison, the argument of each `heaviside` and of each sign in the derivative of
    /// `abs`, the condition of each `if`, both operands of each `&&` and `||` (`Equal`
    /// meaning false). The list has the same length at every precision, so two evaluations
    /// that took different branches are told apart by comparing it.
    pub decisions: Vec<Ordering>,
    /// Binary exponent of the error bound at the first undecided decision (0 if none).
    pub(crate) gap_exp: i64,
}

/// Precision of the error bounds (rounded upward).
const EB: u32 = 32;

fn inf_eb() -> Float {
    Float::with_val(EB, rug::float::Special::Infinity)
}

/// `src` rounded upward to [`EB`] bits; NaN (as from `∞ · 0`) becomes `+∞`.
fn up<T>(src: T) -> Float
where
    Float: rug::ops::AssignRound<T, Round = Round, Ordering = Ordering>,
{
    let (x, _) = Float::with_val_round(EB, src, Round::Up);
    if x.is_nan() { inf_eb() } else { x }
}

/// `|x|` rounded upward.
fn mag(x: &Float) -> Float {
    let a = x.as_abs();
    up(&*a)
}

/// `|x|` rounded downward.
fn mag_down(x: &Float) -> Float {
    let a = x.as_abs();
    let (m, _) = Float::with_val_round(EB, &*a, Round::Down);
    if m.is_nan() { Float::new(EB) } else { m }
}

/// One ulp of `y` at `prec` bits (a bound on the rounding error of a correctly rounded
/// result `y`); 0 for zero.
fn ulp(y: &Float, prec: u32) -> Float {
    match y.get_exp() {
        Some(e) => Float::with_val(EB, Float::i_exp(1, e.saturating_sub(prec as i32))),
        None => Float::new(EB),
    }
}

/// Per part: an upper bound on the absolute error of the computed value against the exact
/// value of the expression, whether an undecided decision reaches the part, and the
/// decisions taken.
struct Tracker {
    err: Vec<Float>,
    tainted: Vec<bool>,
    decisions: Vec<Ordering>,
    gap_exp: i64,
}

/// How the sign of a quantity with value `x` and error bound `e` is known.
enum Sign {
    /// Known (exactly when `e = 0`, else `|x| > 2 e`); NaN counts as known (it propagates).
    Known(Ordering),
    /// `|x| ≤ 2 e`: either sign is possible; the rounded sign is given.
    Unknown(Ordering),
}

fn sign_of(x: &Float, e: &Float) -> Sign {
    let s = x.cmp0().unwrap_or(Ordering::Equal);
    if x.is_nan() || e.is_zero() {
        return Sign::Known(s);
    }
    let two_e = up(e * 2u32);
    if mag_down(x) > two_e {
        Sign::Known(s)
    } else {
        Sign::Unknown(s)
    }
}

impl Tracker {
    fn new(n: usize) -> Tracker {
        Tracker {
            err: Vec::with_capacity(n),
            tainted: Vec::with_capacity(n),
            decisions: Vec::new(),
            gap_exp: 0,
        }
    }

    /// Records a decision; returns whether it was undecided.
    fn decide(&mut self, sign: Sign, e: &Float) -> (Ordering, bool) {
        match sign {
            Sign::Known(s) => {
                self.decisions.push(s);
                (s, false)
            }
            Sign::Unknown(s) => {
                if self.gap_exp == 0 {
                    self.gap_exp = e.get_exp().map_or(0, i64::from) + 1;
                }
                self.decisions.push(s);
                (s, true)
            }
        }
    }

    /// Error bound and taint of part `i` with value `y` (`inexact`: the operation rounded).
    fn step(&mut self, nodes: &[Node], v: &[Float], y: &Float, inexact: bool, i: usize, prec: u32) {
        let r = if inexact {
            ulp(y, prec)
        } else {
            Float::new(EB)
        };
        let child_taint = |c: usize, tr: &Tracker| tr.tainted[c];
        let (e, taint) = match nodes[i] {
            Node::Lit { .. } | Node::Int(_) | Node::Pi | Node::E | Node::T | Node::I => (r, false),
            Node::Neg(a) => (self.err[a].clone(), child_taint(a, self)),
            Node::Add(a, b) | Node::Sub(a, b) => (
                up(&up(&self.err[a] + &self.err[b]) + &r),
                child_taint(a, self) || child_taint(b, self),
            ),
            Node::Mul(a, b) => {
                let (ea, eb) = (&self.err[a], &self.err[b]);
                let t1 = up(&mag(&v[b]) * ea);
                let t2 = up(&mag(&v[a]) * eb);
                let t3 = up(ea * eb);
                let s = up(&up(&t1 + &t2) + &up(&t3 + &r));
                (s, child_taint(a, self) || child_taint(b, self))
            }
            Node::Div(a, b) => {
                let (ea, eb) = (&self.err[a], &self.err[b]);
                let lo = if eb.is_zero() {
                    mag_down(&v[b])
                } else {
                    let (d, _) = Float::with_val_round(EB, &mag_down(&v[b]) - eb, Round::Down);
                    d
                };
                let e = if lo.is_sign_positive() && !lo.is_zero() {
                    let num = up(ea + &up(&mag(y) * eb));
                    up(&up(&num / &lo) + &r)
                } else {
                    inf_eb()
                };
                (e, child_taint(a, self) || child_taint(b, self))
            }
            Node::Pow(a, b) => {
                let (ea, eb) = (&self.err[a], &self.err[b]);
                let e = if ea.is_zero() && eb.is_zero() {
                    r
                } else if eb.is_zero() && v[b] >= 1u32 {
                    // x^b with an exact b ≥ 1 is Lipschitz on [|a| − E_a, |a| + E_a] with
                    // constant b (|a| + E_a)^(b−1) (for negative a, b is an integer).
                    let base = up(&mag(&v[a]) + ea);
                    let bm1 = up(&mag(&v[b]) - 1u32);
                    let lip = up(&mag(&v[b]) * &up((&base).pow(&bm1)));
                    up(&up(&lip * ea) + &r)
                } else if matches!(nodes[a], Node::E) {
                    // e^b: |y| expm1(E_b).
                    up(&up(&mag(y) * &up(eb.exp_m1_ref())) + &r)
                } else {
                    // |y| expm1(δ), δ = 2 |b| E_a/|a| + |ln|a|| E_b, when E_a ≤ |a|/2.
                    let ma = mag_down(&v[a]);
                    if ma.is_zero() || up(ea * 2u32) > ma {
                        inf_eb()
                    } else {
                        let rel = up(&up(ea * 2u32) / &ma);
                        let d1 = up(&mag(&v[b]) * &rel);
                        let lnabs = up(Float::with_val(EB + 32, &*v[a].as_abs()).ln().abs());
                        let d2 = up(&lnabs * eb);
                        let delta = up(&d1 + &d2);
                        up(&up(&mag(y) * &up(delta.exp_m1_ref())) + &r)
                    }
                };
                (e, child_taint(a, self) || child_taint(b, self))
            }
            Node::Call(f, a) => {
                let ea_owned = self.err[a].clone();
                let ea = &ea_owned;
                let ta = child_taint(a, self);
                if ea.is_zero() && f != Func::Heaviside {
                    (r, ta)
                } else {
                    match f {
                        Func::Exp => (up(&up(&mag(y) * &up(ea.exp_m1_ref())) + &r), ta),
                        Func::Ln | Func::Log10 => {
                            let ma = mag_down(&v[a]);
                            let e = if ma.is_zero() || up(ea * 2u32) > ma {
                                inf_eb()
                            } else {
                                up(&up(&up(ea * 2u32) / &ma) + &r)
                            };
                            (e, ta)
                        }
                        Func::Sqrt => {
                            let my = mag_down(y);
                            let e = if my.is_zero() {
                                up(ea.sqrt_ref())
                            } else {
                                up(ea / &my)
                            };
                            (up(&e + &r), ta)
                        }
                        Func::Abs | Func::Sin | Func::Cos | Func::Tanh => (up(ea + &r), ta),
                        Func::Sinh | Func::Cosh => {
                            let e = if *ea > 1u32 {
                                inf_eb()
                            } else {
                                up(&up(&up(&mag(y) + 1u32) * 3u32) * ea)
                            };
                            (up(&e + &r), ta)
                        }
                        Func::Tan => {
                            let d = up(&up(&mag(y) * &mag(y)) + 1u32);
                            let de = up(&d * ea);
                            let e = if de > 0.25f64 {
                                inf_eb()
                            } else {
                                up(&de * 2u32)
                            };
                            (up(&e + &r), ta)
                        }
                        Func::Heaviside => {
                            let (_, undecided) = self.decide(sign_of(&v[a], ea), ea);
                            (Float::new(EB), ta || undecided)
                        }
                    }
                }
            }
            Node::Sign(a) => {
                let ea = self.err[a].clone();
                let (_, undecided) = self.decide(sign_of(&v[a], &ea), &ea);
                (Float::new(EB), child_taint(a, self) || undecided)
            }
            Node::Cmp(_, a, b) => {
                let e = up(&self.err[a] + &self.err[b]);
                let sign = if e.is_zero() {
                    Sign::Known(v[a].partial_cmp(&v[b]).unwrap_or(Ordering::Equal))
                } else {
                    let d = Float::with_val(prec + 16, &v[a] - &v[b]);
                    sign_of(&d, &e)
                };
                let (_, undecided) = self.decide(sign, &e);
                (
                    Float::new(EB),
                    child_taint(a, self) || child_taint(b, self) || undecided,
                )
            }
            Node::And(a, b) | Node::Or(a, b) => {
                let (ea, eb) = (self.err[a].clone(), self.err[b].clone());
                let (_, ua) = self.decide(sign_of(&v[a], &ea), &ea);
                let (_, ub) = self.decide(sign_of(&v[b], &eb), &eb);
                (
                    Float::new(EB),
                    child_taint(a, self) || child_taint(b, self) || ua || ub,
                )
            }
            Node::Min(a, b) | Node::Max(a, b) => {
                // Both are 1-Lipschitz in the max norm: no decision is needed.
                let e = if self.err[a] >= self.err[b] {
                    self.err[a].clone()
                } else {
                    self.err[b].clone()
                };
                (up(&e + &r), child_taint(a, self) || child_taint(b, self))
            }
            Node::If(c, a, b) => {
                let ec = self.err[c].clone();
                let (s, undecided) = self.decide(sign_of(&v[c], &ec), &ec);
                let chosen = if s == Ordering::Equal { b } else { a };
                (
                    up(&self.err[chosen] + &r),
                    child_taint(c, self) || child_taint(chosen, self) || undecided,
                )
            }
        };
        self.err.push(e);
        self.tainted.push(taint);
    }
}

// ---- complex ------------------------------------------------------------------------

/// Operations on complex values that keep real arithmetic exact when both imaginary
/// parts are zero, so that a real value read as complex equals its real reading.
trait Cx: Sized + Clone {
    fn is_real(&self) -> bool;
    fn add(&self, o: &Self) -> Self;
    fn sub(&self, o: &Self) -> Self;
    fn mul(&self, o: &Self) -> Self;
    fn div(&self, o: &Self) -> Self;
    fn neg(&self) -> Self;
    fn one_like(&self) -> Self;
    /// The real part, when an integer of magnitude at most `max`.
    fn small_int(&self, max: i64) -> Option<i64>;
}

impl Cx for Complex64 {
    fn is_real(&self) -> bool {
        self.im == 0.0
    }
    fn add(&self, o: &Self) -> Self {
        Complex64::new(self.re + o.re, self.im + o.im)
    }
    fn sub(&self, o: &Self) -> Self {
        Complex64::new(self.re - o.re, self.im - o.im)
    }
    fn mul(&self, o: &Self) -> Self {
        match (self.im == 0.0, o.im == 0.0) {
            (true, true) => Complex64::new(self.re * o.re, 0.0),
            (true, false) => Complex64::new(self.re * o.re, self.re * o.im),
            (false, true) => Complex64::new(self.re * o.re, self.im * o.re),
            (false, false) => Complex64::new(
                self.re * o.re - self.im * o.im,
                self.re * o.im + self.im * o.re,
            ),
        }
    }
    fn div(&self, o: &Self) -> Self {
        if o.im == 0.0 {
            return Complex64::new(self.re / o.re, self.im / o.re);
        }
        // Smith's algorithm.
        if o.re.abs() >= o.im.abs() {
            let r = o.im / o.re;
            let d = o.re + o.im * r;
            Complex64::new((self.re + self.im * r) / d, (self.im - self.re * r) / d)
        } else {
            let r = o.re / o.im;
            let d = o.re * r + o.im;
            Complex64::new((self.re * r + self.im) / d, (self.im * r - self.re) / d)
        }
    }
    fn neg(&self) -> Self {
        Complex64::new(-self.re, -self.im)
    }
    fn one_like(&self) -> Self {
        Complex64::new(1.0, 0.0)
    }
    fn small_int(&self, max: i64) -> Option<i64> {
        let r = self.re;
        (self.im == 0.0 && r.fract() == 0.0 && r.abs() <= max as f64).then_some(r as i64)
    }
}

impl Cx for Complex {
    fn is_real(&self) -> bool {
        self.imag().is_zero()
    }
    fn add(&self, o: &Self) -> Self {
        Complex::with_val(self.prec(), self + o)
    }
    fn sub(&self, o: &Self) -> Self {
        Complex::with_val(self.prec(), self - o)
    }
    fn mul(&self, o: &Self) -> Self {
        Complex::with_val(self.prec(), self * o)
    }
    fn div(&self, o: &Self) -> Self {
        Complex::with_val(self.prec(), self / o)
    }
    fn neg(&self) -> Self {
        Complex::with_val(self.prec(), -self)
    }
    fn one_like(&self) -> Self {
        Complex::with_val(self.prec(), (1, 0))
    }
    fn small_int(&self, max: i64) -> Option<i64> {
        let r = self.real();
        if !self.imag().is_zero() || !r.is_integer() {
            return None;
        }
        r.to_i32_saturating()
            .map(i64::from)
            .filter(|v| v.abs() <= max)
    }
}

/// Largest integer exponent of a complex power.
const MAX_COMPLEX_POWER: i64 = 1024;

fn int_pow<C: Cx>(z: &C, n: i64) -> C {
    let mut base = z.clone();
    let mut acc = z.one_like();
    let mut k = n.unsigned_abs();
    while k > 0 {
        if k & 1 == 1 {
            acc = acc.mul(&base);
        }
        base = base.mul(&base);
        k >>= 1;
    }
    if n < 0 { z.one_like().div(&acc) } else { acc }
}

fn complex_pow<C: Cx>(a: &C, b: &C) -> Result<C, Error> {
    match b.small_int(MAX_COMPLEX_POWER) {
        Some(n) => Ok(int_pow(a, n)),
        None => Err(Error::ComplexUnsupported {
            what: format!(
                "a power with a complex base or exponent other than an integer exponent within ±{MAX_COMPLEX_POWER}"
            ),
        }),
    }
}

/// The error for an ordering of complex values (comparison, `&&`, `||`, `min`, `max`, an
/// `if` with a complex condition).
fn order_complex(node: &Node) -> Error {
    let what = match node {
        Node::Cmp(op, ..) => format!("the comparison {}", op.symbol()),
        Node::And(..) => "&&".to_string(),
        Node::Or(..) => "||".to_string(),
        Node::Min(..) => "min".to_string(),
        Node::Max(..) => "max".to_string(),
        _ => "the condition of if".to_string(),
    };
    Error::ComplexUnsupported { what }
}

fn complex_func(f: Func) -> Error {
    Error::ComplexUnsupported {
        what: format!("{} of a complex argument", f.name()),
    }
}

impl Expr {
    /// The value of a complex constant expression in f64 (real expressions give a zero
    /// imaginary part and the same real part as [`Expr::value`]).
    ///
    /// Complex arithmetic supports `+ - * /` and integer powers; functions and non-integer
    /// powers need real arguments.
    ///
    /// # Errors
    /// [`Error::UsesVariable`], [`Error::ComplexUnsupported`], [`Error::NotFinite`] when a part
    /// is not finite.
    ///
    /// # Examples
    /// ```
    /// use fracosc_expr::{Syntax, parse};
    /// let z = parse("-3+4i", Syntax::COMPLEX)?.value_complex()?;
    /// assert_eq!((z.re, z.im), (-3.0, 4.0));
    /// let w = parse("(1+i)^2", Syntax::COMPLEX)?.value_complex()?;
    /// assert_eq!((w.re, w.im), (0.0, 2.0));
    /// # Ok::<(), fracosc_expr::Error>(())
    /// ```
    pub fn value_complex(&self) -> Result<Complex64, Error> {
        if self.uses_t {
            return Err(Error::UsesVariable);
        }
        let mut v: Vec<Complex64> = Vec::with_capacity(self.nodes.len());
        let mut re: Vec<f64> = Vec::with_capacity(self.nodes.len());
        for i in 0..self.nodes.len() {
            let z = match self.nodes[i] {
                Node::I => Complex64::new(0.0, 1.0),
                Node::Neg(a) => v[a].neg(),
                Node::Add(a, b) => v[a].add(&v[b]),
                Node::Sub(a, b) => v[a].sub(&v[b]),
                Node::Mul(a, b) => v[a].mul(&v[b]),
                Node::Div(a, b) => v[a].div(&v[b]),
                Node::Pow(a, b) if !(v[a].is_real() && v[b].is_real()) => {
                    complex_pow(&v[a], &v[b])?
                }
                Node::Call(f, a) if !v[a].is_real() => return Err(complex_func(f)),
                Node::Cmp(_, a, b)
                | Node::And(a, b)
                | Node::Or(a, b)
                | Node::Min(a, b)
                | Node::Max(a, b)
                    if !(v[a].is_real() && v[b].is_real()) =>
                {
                    return Err(order_complex(&self.nodes[i]));
                }
                Node::If(c, _, _) if !v[c].is_real() => return Err(order_complex(&self.nodes[i])),
                Node::If(c, a, b) => match truth_f64(v[c].re) {
                    Some(true) => v[a],
                    Some(false) => v[b],
                    None => Complex64::new(f64::NAN, 0.0),
                },
                _ => Complex64::new(step_f64(&self.nodes, &re, i, 0.0), 0.0),
            };
            if !(z.re.is_finite() && z.im.is_finite()) {
                let bad = if z.re.is_finite() { z.im } else { z.re };
                return Err(Error::NotFinite { value: bad });
            }
            re.push(z.re);
            v.push(z);
        }
        Ok(v[self.root()])
    }

    /// The value of a complex constant expression at `prec` bits.
    ///
    /// # Errors
    /// As [`Expr::value_complex`], and [`Error::PrecisionOutOfRange`],
    /// [`Error::MagnitudeOutOfRange`].
    ///
    /// # Examples
    /// ```
    /// use fracosc_expr::{Syntax, parse};
    /// let z = parse("pi/4-2i", Syntax::COMPLEX)?.value_complex_mp(200)?;
    /// let want = rug::Float::with_val(200, rug::float::Constant::Pi) / 4;
    /// assert_eq!(*z.real(), want);
    /// assert_eq!(*z.imag(), -2);
    /// # Ok::<(), fracosc_expr::Error>(())
    /// ```
    pub fn value_complex_mp(&self, prec: u32) -> Result<Complex, Error> {
        if self.uses_t {
            return Err(Error::UsesVariable);
        }
        check_prec(prec)?;
        let t = Float::new(prec);
        let mut v: Vec<Complex> = Vec::with_capacity(self.nodes.len());
        let mut re: Vec<Float> = Vec::with_capacity(self.nodes.len());
        for i in 0..self.nodes.len() {
            let z = match self.nodes[i] {
                Node::I => Complex::with_val(prec, (0, 1)),
                Node::Neg(a) => v[a].neg(),
                Node::Add(a, b) => v[a].add(&v[b]),
                Node::Sub(a, b) => v[a].sub(&v[b]),
                Node::Mul(a, b) => v[a].mul(&v[b]),
                Node::Div(a, b) => v[a].div(&v[b]),
                Node::Pow(a, b) if !(v[a].is_real() && v[b].is_real()) => {
                    complex_pow(&v[a], &v[b])?
                }
                Node::Call(f, a) if !v[a].is_real() => return Err(complex_func(f)),
                Node::Cmp(_, a, b)
                | Node::And(a, b)
                | Node::Or(a, b)
                | Node::Min(a, b)
                | Node::Max(a, b)
                    if !(v[a].is_real() && v[b].is_real()) =>
                {
                    return Err(order_complex(&self.nodes[i]));
                }
                Node::If(c, _, _) if !v[c].is_real() => return Err(order_complex(&self.nodes[i])),
                Node::If(c, a, b) => match truth_mp(v[c].real()) {
                    Some(true) => v[a].clone(),
                    Some(false) => v[b].clone(),
                    None => Complex::with_val(prec, (nan(prec), 0)),
                },
                _ => Complex::with_val(prec, (step_mp(&self.nodes, &re, i, &t, prec)?.0, 0)),
            };
            check_magnitude(z.real())?;
            check_magnitude(z.imag())?;
            if !(z.real().is_finite() && z.imag().is_finite()) {
                let bad = if z.real().is_finite() {
                    z.imag().to_f64()
                } else {
                    z.real().to_f64()
                };
                return Err(Error::NotFinite { value: bad });
            }
            re.push(z.real().clone());
            v.push(z);
        }
        Ok(v.pop().unwrap_or_else(|| Complex::new(prec)))
    }
}
