//! Numeric flag values: constant arithmetic with `pi` and `e`, evaluated in f64 or in
//! arbitrary precision, plus complex literals (`-3+4i`) and lists.
//!
//! Grammar (usual precedence, `^` binds tightest and is right associative, unary minus
//! binds looser than `^` so `-2^2 = -4`):
//! ```text
//! expr  := term (('+' | '-') term)*
//! term  := unary (('*' | '/') unary)*
//! unary := ('-' | '+') unary | power
//! power := atom ('^' unary)?
//! atom  := number | 'pi' | 'e' | '(' expr ')'
//! ```
//! In arbitrary precision a decimal literal is rounded once, at the working precision, so a
//! 40-digit literal keeps its 40 digits; `pi` is π at the working precision.

use rug::Float;
use rug::ops::Pow;

/// Parsed constant expression.
#[derive(Debug, Clone, PartialEq)]
pub enum Expr {
    /// A decimal literal, kept as written.
    Num(String),
    /// π.
    Pi,
    /// Euler's number.
    E,
    /// Negation.
    Neg(Box<Expr>),
    /// Binary operation.
    Bin(Op, Box<Expr>, Box<Expr>),
}

/// Binary operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Op {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
    /// `^`
    Pow,
}

struct Parser<'a> {
    s: &'a [u8],
    pos: usize,
}

impl Parser<'_> {
    fn skip_ws(&mut self) {
        while self.pos < self.s.len() && self.s[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
    }
    fn peek(&mut self) -> Option<u8> {
        self.skip_ws();
        self.s.get(self.pos).copied()
    }
    fn expr(&mut self) -> Result<Expr, String> {
        let mut lhs = self.term()?;
        while let Some(c @ (b'+' | b'-')) = self.peek() {
            self.pos += 1;
            let rhs = self.term()?;
            let op = if c == b'+' { Op::Add } else { Op::Sub };
            lhs = Expr::Bin(op, Box::new(lhs), Box::new(rhs));
        }
        Ok(lhs)
    }
    fn term(&mut self) -> Result<Expr, String> {
        let mut lhs = self.unary()?;
        while let Some(c @ (b'*' | b'/')) = self.peek() {
            self.pos += 1;
            let rhs = self.unary()?;
            let op = if c == b'*' { Op::Mul } else { Op::Div };
            lhs = Expr::Bin(op, Box::new(lhs), Box::new(rhs));
        }
        Ok(lhs)
    }
    fn unary(&mut self) -> Result<Expr, String> {
        match self.peek() {
            Some(b'-') => {
                self.pos += 1;
                Ok(Expr::Neg(Box::new(self.unary()?)))
            }
            Some(b'+') => {
                self.pos += 1;
                self.unary()
            }
            _ => self.power(),
        }
    }
    fn power(&mut self) -> Result<Expr, String> {
        let base = self.atom()?;
        if self.peek() == Some(b'^') {
            self.pos += 1;
            let exp = self.unary()?;
            return Ok(Expr::Bin(Op::Pow, Box::new(base), Box::new(exp)));
        }
        Ok(base)
    }
    fn atom(&mut self) -> Result<Expr, String> {
        match self.peek() {
            None => Err("unexpected end of expression".into()),
            Some(b'(') => {
                self.pos += 1;
                let e = self.expr()?;
                if self.peek() != Some(b')') {
                    return Err("missing ')'".into());
                }
                self.pos += 1;
                Ok(e)
            }
            Some(c) if c.is_ascii_digit() || c == b'.' => self.number(),
            Some(c) if c.is_ascii_alphabetic() => {
                let start = self.pos;
                while self.pos < self.s.len() && self.s[self.pos].is_ascii_alphanumeric() {
                    self.pos += 1;
                }
                let word = String::from_utf8_lossy(&self.s[start..self.pos]).to_lowercase();
                match word.as_str() {
                    "pi" => Ok(Expr::Pi),
                    "e" => Ok(Expr::E),
                    "inf" | "infinity" | "nan" => Err(format!("'{word}' is not a finite number")),
                    _ => Err(format!("unknown name '{word}' (allowed: pi, e)")),
                }
            }
            Some(c) => Err(format!("unexpected character '{}'", c as char)),
        }
    }
    fn number(&mut self) -> Result<Expr, String> {
        let start = self.pos;
        let s = self.s;
        let digits = |p: &mut usize| {
            let b = *p;
            while *p < s.len() && s[*p].is_ascii_digit() {
                *p += 1;
            }
            *p - b
        };
        let mut p = self.pos;
        let mut n = digits(&mut p);
        if p < s.len() && s[p] == b'.' {
            p += 1;
            n += digits(&mut p);
        }
        if n == 0 {
            return Err("a lone '.' is not a number".into());
        }
        // Exponent only when followed by digits (so `2e` is not swallowed).
        if p < s.len() && (s[p] == b'e' || s[p] == b'E') {
            let mut q = p + 1;
            if q < s.len() && (s[q] == b'+' || s[q] == b'-') {
                q += 1;
            }
            if digits(&mut q) > 0 {
                p = q;
            }
        }
        self.pos = p;
        Ok(Expr::Num(
            String::from_utf8_lossy(&s[start..p]).into_owned(),
        ))
    }
}

/// Parses a constant expression such as `pi/4`, `2-pi/4`, `1e-3`, `7/10`.
pub fn parse(src: &str) -> Result<Expr, String> {
    let mut p = Parser {
        s: src.as_bytes(),
        pos: 0,
    };
    if p.peek().is_none() {
        return Err("empty value".into());
    }
    let e = p.expr()?;
    if p.peek().is_some() {
        return Err(format!(
            "unexpected '{}'",
            String::from_utf8_lossy(&p.s[p.pos..])
        ));
    }
    Ok(e)
}

impl Expr {
    /// Evaluates in f64; a non-finite result is an error.
    pub fn eval_f64(&self) -> Result<f64, String> {
        let v = self.f64_inner()?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err("the value is not a finite number".into())
        }
    }
    fn f64_inner(&self) -> Result<f64, String> {
        Ok(match self {
            Expr::Num(s) => s
                .parse::<f64>()
                .map_err(|_| format!("'{s}' is not a number"))?,
            Expr::Pi => std::f64::consts::PI,
            Expr::E => std::f64::consts::E,
            Expr::Neg(a) => -a.f64_inner()?,
            Expr::Bin(op, a, b) => {
                let (a, b) = (a.f64_inner()?, b.f64_inner()?);
                match op {
                    Op::Add => a + b,
                    Op::Sub => a - b,
                    Op::Mul => a * b,
                    Op::Div => a / b,
                    Op::Pow => a.powf(b),
                }
            }
        })
    }
    /// Evaluates at `prec` bits; a non-finite result is an error.
    pub fn eval_mp(&self, prec: u32) -> Result<Float, String> {
        let v = self.mp_inner(prec)?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err("the value is not a finite number".into())
        }
    }
    fn mp_inner(&self, prec: u32) -> Result<Float, String> {
        Ok(match self {
            Expr::Num(s) => {
                let parsed = Float::parse(s).map_err(|_| format!("'{s}' is not a number"))?;
                Float::with_val(prec, parsed)
            }
            Expr::Pi => Float::with_val(prec, rug::float::Constant::Pi),
            Expr::E => Float::with_val(prec, 1).exp(),
            Expr::Neg(a) => -a.mp_inner(prec)?,
            Expr::Bin(op, a, b) => {
                let (a, b) = (a.mp_inner(prec)?, b.mp_inner(prec)?);
                match op {
                    Op::Add => a + b,
                    Op::Sub => a - b,
                    Op::Mul => a * b,
                    Op::Div => a / b,
                    Op::Pow => a.pow(&b),
                }
            }
        })
    }
}

/// A complex literal split into real and imaginary expressions.
#[derive(Debug, Clone, PartialEq)]
pub struct ComplexExpr {
    /// Real part.
    pub re: Expr,
    /// Imaginary part.
    pub im: Expr,
}

/// Parses `a`, `a+bi`, `a-bi`, `bi`, `i`, `-i`, with `a`, `b` constant expressions.
pub fn parse_complex(src: &str) -> Result<ComplexExpr, String> {
    let s = src.trim();
    let zero = || Expr::Num("0".into());
    let Some(body) = s.strip_suffix('i') else {
        return Ok(ComplexExpr {
            re: parse(s)?,
            im: zero(),
        });
    };
    // Find the last top-level '+' or '-' that is not a leading sign or an exponent sign.
    let b = body.as_bytes();
    let mut depth = 0i32;
    let mut split = None;
    for (idx, &ch) in b.iter().enumerate() {
        match ch {
            b'(' => depth += 1,
            b')' => depth -= 1,
            b'+' | b'-' if depth == 0 && idx > 0 => {
                let prev = b[idx - 1];
                let is_exp = (prev == b'e' || prev == b'E')
                    && idx >= 2
                    && (b[idx - 2].is_ascii_digit() || b[idx - 2] == b'.');
                let after_op = matches!(prev, b'*' | b'/' | b'^' | b'(' | b'+' | b'-');
                if !is_exp && !after_op {
                    split = Some(idx);
                }
            }
            _ => {}
        }
    }
    let (re_src, im_src) = match split {
        Some(idx) => (&body[..idx], &body[idx..]),
        None => ("", body),
    };
    let im = match im_src.trim() {
        "" | "+" => Expr::Num("1".into()),
        "-" => Expr::Neg(Box::new(Expr::Num("1".into()))),
        other => {
            let other = other.strip_suffix('*').unwrap_or(other);
            parse(other)?
        }
    };
    let re = if re_src.trim().is_empty() {
        zero()
    } else {
        parse(re_src)?
    };
    Ok(ComplexExpr { re, im })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f(s: &str) -> f64 {
        parse(s).and_then(|e| e.eval_f64()).expect("parses")
    }

    #[test]
    fn arithmetic_with_pi() {
        assert_eq!(f("pi/4"), std::f64::consts::PI / 4.0);
        assert_eq!(f("0.25*pi"), 0.25 * std::f64::consts::PI);
        assert_eq!(f("2-pi/4"), 2.0 - std::f64::consts::PI / 4.0);
        assert_eq!(f("7/10"), 0.7);
        assert_eq!(f("-2^2"), -4.0);
        assert_eq!(f("2^3^2"), 512.0);
        assert_eq!(f("1e-3"), 1e-3);
        assert_eq!(f("2.5E+2"), 250.0);
        assert_eq!(f("-(3)"), -3.0);
    }

    #[test]
    fn rejects_garbage() {
        for bad in [
            "", "abc", "1+", "(1", "1)", "nan", "inf", "1/0", "..", "2 3",
        ] {
            assert!(parse(bad).and_then(|e| e.eval_f64()).is_err(), "{bad}");
        }
    }

    #[test]
    fn mp_keeps_digits() {
        let lit = "0.1234567890123456789012345678901234567891";
        let v = parse(lit).and_then(|e| e.eval_mp(200)).expect("parses");
        assert_eq!(
            v.to_string_radix(10, Some(40)),
            "1.234567890123456789012345678901234567891e-1"
        );
        let pi4 = parse("pi/4").and_then(|e| e.eval_mp(200)).expect("parses");
        let want = Float::with_val(200, rug::float::Constant::Pi) / 4;
        assert_eq!(pi4, want);
    }

    #[test]
    fn complex_literals() {
        let c = |s: &str| {
            let z = parse_complex(s).expect("parses");
            (z.re.eval_f64().expect("re"), z.im.eval_f64().expect("im"))
        };
        assert_eq!(c("-3+4i"), (-3.0, 4.0));
        assert_eq!(c("2i"), (0.0, 2.0));
        assert_eq!(c("-2i"), (0.0, -2.0));
        assert_eq!(c("1e-3-1e-3i"), (1e-3, -1e-3));
        assert_eq!(c("i"), (0.0, 1.0));
        assert_eq!(c("-i"), (0.0, -1.0));
        assert_eq!(c("-5"), (-5.0, 0.0));
        assert_eq!(
            c("pi/4+pi/4i"),
            (std::f64::consts::PI / 4.0, std::f64::consts::PI / 4.0)
        );
        assert!(parse_complex("3+4j").is_err());
    }
}
