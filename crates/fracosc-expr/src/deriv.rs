//! The symbolic first derivative in `t`, built in one loop over the parts. The derivative
//! shares the parts of the expression (so `d(u·v) = u'·v + u·v'` adds three parts, not copies
//! of `u` and `v`), which keeps its size linear in the size of the expression.
//!
//! Rules: `(u^c)' = c u^(c−1) u'` for a constant exponent, `(c^v)' = c^v ln(c) v'`,
//! `(e^v)' = e^v v'`, `(u^v)' = u^v (v' ln u + v u'/u)` otherwise; `(u/v)' = (u' − (u/v) v')/v`;
//! `|u|' = sign(u) u'` (0 at u = 0); `sqrt(u)' = u'/(2 sqrt u)`; `tan(u)' = u'/cos²u`;
//! `tanh(u)' = u'/cosh²u`; `log10(u)' = u'/(u ln 10)`.
//!
//! Piecewise parts are differentiated away from their switching points: `heaviside(u)`, a
//! comparison, `&&` and `||` have derivative 0 (the Dirac delta at a jump is not
//! represented; [`Expr::breakpoints`] lists where the jumps are);
//! `min(u, v)' = if(u <= v, u', v')`, `max(u, v)' = if(u >= v, u', v')`,
//! `if(c, u, v)' = if(c, u', v')`.

use crate::error::Error;
use crate::expr::{CmpOp, Expr, Func, Node};
use crate::limits::MAX_DERIVATIVE_NODES;

struct Builder {
    nodes: Vec<Node>,
}

impl Builder {
    fn push(&mut self, n: Node) -> Result<usize, Error> {
        if self.nodes.len() >= MAX_DERIVATIVE_NODES {
            return Err(Error::TooManyNodes {
                max: MAX_DERIVATIVE_NODES,
            });
        }
        self.nodes.push(n);
        Ok(self.nodes.len() - 1)
    }

    fn is_one(&self, a: usize) -> bool {
        matches!(self.nodes[a], Node::Int(1))
    }

    fn mul(&mut self, a: usize, b: usize) -> Result<usize, Error> {
        if self.is_one(a) {
            Ok(b)
        } else if self.is_one(b) {
            Ok(a)
        } else {
            self.push(Node::Mul(a, b))
        }
    }

    fn div(&mut self, a: usize, b: usize) -> Result<usize, Error> {
        if self.is_one(b) {
            Ok(a)
        } else {
            self.push(Node::Div(a, b))
        }
    }

    /// `a + b` of two optional derivatives (`None` is zero).
    fn add(&mut self, a: Option<usize>, b: Option<usize>) -> Result<Option<usize>, Error> {
        Ok(match (a, b) {
            (None, None) => None,
            (Some(x), None) | (None, Some(x)) => Some(x),
            (Some(x), Some(y)) => Some(self.push(Node::Add(x, y))?),
        })
    }

    /// `if(c, a, b)` of two optional derivatives (`None` is zero).
    fn select(&mut self, c: usize, a: Option<usize>, b: Option<usize>) -> Result<usize, Error> {
        let a = match a {
            Some(x) => x,
            None => self.push(Node::Int(0))?,
        };
        let b = match b {
            Some(x) => x,
            None => self.push(Node::Int(0))?,
        };
        self.push(Node::If(c, a, b))
    }

    fn sub(&mut self, a: Option<usize>, b: Option<usize>) -> Result<Option<usize>, Error> {
        Ok(match (a, b) {
            (None, None) => None,
            (Some(x), None) => Some(x),
            (None, Some(y)) => Some(self.push(Node::Neg(y))?),
            (Some(x), Some(y)) => Some(self.push(Node::Sub(x, y))?),
        })
    }
}

impl Expr {
    /// The symbolic derivative `d/dt` of the expression.
    ///
    /// # Errors
    /// [`Error::TooManyNodes`] if the derivative would have more than
    /// [`crate::MAX_DERIVATIVE_NODES`] parts (it cannot for an expression within the default
    /// limits).
    ///
    /// # Examples
    /// ```
    /// use fracosc_expr::{Syntax, parse};
    /// let f = parse("sin(2*t) + abs(t)", Syntax::FORMULA)?;
    /// let d = f.derivative()?;
    /// assert!((d.eval(0.3)? - (2.0 * 0.6f64.cos() + 1.0)).abs() < 1e-15);
    /// # Ok::<(), fracosc_expr::Error>(())
    /// ```
    pub fn derivative(&self) -> Result<Expr, Error> {
        let n = self.nodes.len();
        let mut b = Builder {
            nodes: self.nodes.clone(),
        };
        let mut d: Vec<Option<usize>> = Vec::with_capacity(n);
        for i in 0..n {
            let di = if !self.varies[i] {
                None
            } else {
                match self.nodes[i].clone() {
                    Node::T => Some(b.push(Node::Int(1))?),
                    Node::Lit { .. } | Node::Int(_) | Node::Pi | Node::E | Node::I => None,
                    // Piecewise constant: zero away from the switching points (the Dirac
                    // deltas at the jumps are not represented).
                    Node::Sign(_)
                    | Node::Cmp(..)
                    | Node::And(..)
                    | Node::Or(..)
                    | Node::Call(Func::Heaviside, _) => None,
                    Node::Min(x, y) | Node::Max(x, y) => {
                        let op = if matches!(self.nodes[i], Node::Min(..)) {
                            CmpOp::Le
                        } else {
                            CmpOp::Ge
                        };
                        match (d[x], d[y]) {
                            (None, None) => None,
                            (dx, dy) => {
                                let c = b.push(Node::Cmp(op, x, y))?;
                                Some(b.select(c, dx, dy)?)
                            }
                        }
                    }
                    Node::If(c, x, y) => match (d[x], d[y]) {
                        (None, None) => None,
                        (dx, dy) => Some(b.select(c, dx, dy)?),
                    },
                    Node::Neg(a) => match d[a] {
                        Some(x) => Some(b.push(Node::Neg(x))?),
                        None => None,
                    },
                    Node::Add(x, y) => b.add(d[x], d[y])?,
                    Node::Sub(x, y) => b.sub(d[x], d[y])?,
                    Node::Mul(x, y) => {
                        let l = match d[x] {
                            Some(dx) => Some(b.mul(dx, y)?),
                            None => None,
                        };
                        let r = match d[y] {
                            Some(dy) => Some(b.mul(x, dy)?),
                            None => None,
                        };
                        b.add(l, r)?
                    }
                    Node::Div(x, y) => {
                        // (u' − f v') / v with f = u/v the part itself.
                        let fdv = match d[y] {
                            Some(dy) => Some(b.mul(i, dy)?),
                            None => None,
                        };
                        match b.sub(d[x], fdv)? {
                            Some(num) => Some(b.div(num, y)?),
                            None => None,
                        }
                    }
                    Node::Pow(x, y) => match (d[x], d[y]) {
                        (None, None) => None,
                        (Some(dx), None) => {
                            let one = b.push(Node::Int(1))?;
                            let ym1 = b.push(Node::Sub(y, one))?;
                            let p = b.push(Node::Pow(x, ym1))?;
                            let c = b.mul(y, p)?;
                            Some(b.mul(c, dx)?)
                        }
                        (None, Some(dy)) => {
                            if matches!(self.nodes[x], Node::E) {
                                Some(b.mul(i, dy)?)
                            } else {
                                let l = b.push(Node::Call(Func::Ln, x))?;
                                let c = b.mul(i, l)?;
                                Some(b.mul(c, dy)?)
                            }
                        }
                        (Some(dx), Some(dy)) => {
                            let l = b.push(Node::Call(Func::Ln, x))?;
                            let a1 = b.mul(dy, l)?;
                            let q = b.div(dx, x)?;
                            let a2 = b.mul(y, q)?;
                            let s = b.push(Node::Add(a1, a2))?;
                            Some(b.mul(i, s)?)
                        }
                    },
                    Node::Call(f, a) => match d[a] {
                        None => None,
                        Some(da) => Some(chain(&mut b, f, a, i, da)?),
                    },
                }
            };
            d.push(di);
        }
        let root = match d[n - 1] {
            Some(r) => r,
            None => b.push(Node::Int(0))?,
        };
        // Move the root last; `from_nodes` drops the parts it does not use.
        let mut nodes = b.nodes;
        if root != nodes.len() - 1 {
            let copy = nodes[root].clone();
            nodes.push(copy);
        }
        Expr::from_nodes(nodes)
    }
}

/// `d f(u) = f'(u) u'` for the part `i = f(a)` with `da = u'`.
fn chain(b: &mut Builder, f: Func, a: usize, i: usize, da: usize) -> Result<usize, Error> {
    match f {
        Func::Exp => b.mul(i, da),
        Func::Ln => b.div(da, a),
        Func::Log10 => {
            let ten = b.push(Node::Int(10))?;
            let ln10 = b.push(Node::Call(Func::Ln, ten))?;
            let den = b.mul(a, ln10)?;
            b.div(da, den)
        }
        Func::Sqrt => {
            let two = b.push(Node::Int(2))?;
            let den = b.mul(two, i)?;
            b.div(da, den)
        }
        Func::Abs => {
            let s = b.push(Node::Sign(a))?;
            b.mul(s, da)
        }
        Func::Sin => {
            let c = b.push(Node::Call(Func::Cos, a))?;
            b.mul(c, da)
        }
        Func::Cos => {
            let s = b.push(Node::Call(Func::Sin, a))?;
            let p = b.mul(s, da)?;
            b.push(Node::Neg(p))
        }
        Func::Tan => {
            let c = b.push(Node::Call(Func::Cos, a))?;
            let c2 = b.push(Node::Mul(c, c))?;
            b.div(da, c2)
        }
        Func::Sinh => {
            let c = b.push(Node::Call(Func::Cosh, a))?;
            b.mul(c, da)
        }
        Func::Cosh => {
            let s = b.push(Node::Call(Func::Sinh, a))?;
            b.mul(s, da)
        }
        Func::Tanh => {
            let c = b.push(Node::Call(Func::Cosh, a))?;
            let c2 = b.push(Node::Mul(c, c))?;
            b.div(da, c2)
        }
        // Reached only through `chain`'s caller, which treats heaviside as piecewise
        // constant; zero for completeness.
        Func::Heaviside => b.push(Node::Int(0)),
    }
}
