//! Evaluation, real and complex, in f64 and in arbitrary precision (MPFR through `rug`).
//!
//! Every evaluation is one loop over the parts in order. In f64 each operation is the
//! platform's (IEEE arithmetic, `powf`, `exp`, …); in arbitrary precision each operation is
//! correctly rounded at the working precision, a decimal literal is rounded once from its
//! text, and `pi`, `e` are the constants at that precision. `e^x` is evaluated as `exp(x)`
//! in both.

use crate::error::Error;
use crate::expr::{Expr, Func, Node};
use crate::limits::{MAX_MP_EXPONENT, MAX_PREC};
use num_complex::Complex64;
use rug::ops::Pow;
use rug::{Complex, Float};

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
    }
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
            } else {
                v[a].powf(v[b])
            }
        }
        Node::Call(f, a) => func_f64(f, v[a]),
        Node::Sign(a) => sign_f64(v[a]),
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
    let parsed = Float::parse(text).map_err(|_| Error::UnexpectedToken {
        token: text.chars().take(24).collect(),
        pos: 1,
    })?;
    Ok(Float::with_val(prec, parsed))
}

fn func_mp(f: Func, x: &Float, prec: u32) -> Float {
    let mut y = Float::with_val(prec, x);
    match f {
        Func::Exp => y.exp_mut(),
        Func::Ln => y.ln_mut(),
        Func::Log10 => y.log10_mut(),
        Func::Sqrt => y.sqrt_mut(),
        Func::Abs => y.abs_mut(),
        Func::Sin => y.sin_mut(),
        Func::Cos => y.cos_mut(),
        Func::Tan => y.tan_mut(),
        Func::Sinh => y.sinh_mut(),
        Func::Cosh => y.cosh_mut(),
        Func::Tanh => y.tanh_mut(),
    }
    y
}

fn step_mp(nodes: &[Node], v: &[Float], i: usize, t: &Float, prec: u32) -> Result<Float, Error> {
    let x = match &nodes[i] {
        Node::Lit { text, .. } => literal_mp(text, prec)?,
        Node::Int(k) => Float::with_val(prec, *k),
        Node::Pi => Float::with_val(prec, rug::float::Constant::Pi),
        Node::E => Float::with_val(prec, 1).exp(),
        Node::T => Float::with_val(prec, t),
        Node::I => Float::with_val(prec, rug::float::Special::Nan),
        Node::Neg(a) => Float::with_val(prec, -&v[*a]),
        Node::Add(a, b) => Float::with_val(prec, &v[*a] + &v[*b]),
        Node::Sub(a, b) => Float::with_val(prec, &v[*a] - &v[*b]),
        Node::Mul(a, b) => Float::with_val(prec, &v[*a] * &v[*b]),
        Node::Div(a, b) => Float::with_val(prec, &v[*a] / &v[*b]),
        Node::Pow(a, b) => {
            if matches!(nodes[*a], Node::E) {
                func_mp(Func::Exp, &v[*b], prec)
            } else {
                Float::with_val(prec, (&v[*a]).pow(&v[*b]))
            }
        }
        Node::Call(f, a) => func_mp(*f, &v[*a], prec),
        Node::Sign(a) => {
            let y = &v[*a];
            if y.is_nan() {
                Float::with_val(prec, rug::float::Special::Nan)
            } else {
                Float::with_val(prec, y.cmp0().map_or(0, |o| o as i32))
            }
        }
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
    Ok(x)
}

fn not_finite_f64(x: f64) -> Result<f64, Error> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::NotFinite { value: x })
    }
}

impl Expr {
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

    /// The value at `t` with every operation correctly rounded at `prec` bits.
    ///
    /// # Errors
    /// [`Error::PrecisionOutOfRange`], [`Error::NotReal`], [`Error::NotFinite`] for a NaN or
    /// infinite value, [`Error::MagnitudeOutOfRange`] when a part passes `2^±2^20`.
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

    fn eval_mp_checked(&self, t: &Float, prec: u32, every_part: bool) -> Result<Float, Error> {
        check_prec(prec)?;
        if self.uses_i {
            return Err(Error::NotReal);
        }
        let mut v: Vec<Float> = Vec::with_capacity(self.nodes.len());
        for i in 0..self.nodes.len() {
            let x = step_mp(&self.nodes, &v, i, t, prec)?;
            if every_part && !x.is_finite() {
                return Err(Error::NotFinite { value: x.to_f64() });
            }
            v.push(x);
        }
        let y = v.pop().unwrap_or_else(|| Float::new(prec));
        if y.is_finite() {
            Ok(y)
        } else {
            Err(Error::NotFinite { value: y.to_f64() })
        }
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
                _ => Complex::with_val(prec, (step_mp(&self.nodes, &re, i, &t, prec)?, 0)),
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
