//! The switching points of a piecewise expression on an interval: where the argument of a
//! `heaviside`/`step` or `abs` (or of a sign in a derivative), the difference of the two
//! sides of a comparison or of the two arguments of `min`/`max`, or the condition of an `if`
//! (or an operand of `&&`, `||`) that is not itself a comparison changes sign.
//!
//! An argument affine in `t` (built from `t` and constants with `+ - *`, `/` by a constant,
//! unary minus) has its one root computed at [`AFFINE_BITS`] bits from the formula's text and
//! rounded to the nearest f64. Any other argument is sampled in f64 on 2 × [`BREAKPOINT_GRID`]
//! equal cells of `[t0, t1]`; each change of sign between neighbouring samples is bisected
//! in f64 down to two adjacent floats, and the one where the argument is nearer zero is
//! listed; a second grid of [`CHECK_GRID`] cells must see as many sign changes, or the
//! interval is refused as unresolved.

use crate::error::Error;
use crate::expr::{Expr, Func, Node};
use crate::limits::{BREAKPOINT_GRID, MAX_BREAKPOINTS};
use rug::Float;
use std::cmp::Ordering;

/// Working precision of the root of an affine switching argument.
const AFFINE_BITS: u32 = 256;

/// Cells of the grid that checks the sign-change counts of the root grid (a prime near
/// 1.22 × [`BREAKPOINT_GRID`]).
const CHECK_GRID: usize = 5_003;

/// Most bisection steps (halving an f64 interval reaches adjacent floats in at most about
/// 2100 steps, from the largest float across zero to the smallest subnormal).
const MAX_BISECTIONS: usize = 2_200;

/// A switching quantity: part `a` minus part `b` (or part `a` alone).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
struct Quantity {
    a: usize,
    b: Option<usize>,
}

/// Whether part `i` only takes the values 0 and 1 (its own switching points are listed).
fn is_indicator(node: &Node) -> bool {
    matches!(
        node,
        Node::Cmp(..) | Node::And(..) | Node::Or(..) | Node::Call(Func::Heaviside, _)
    )
}

impl Expr {
    /// The switching points of the expression in `t` on `[t0, t1]`: the points where it
    /// may jump (`heaviside`/`step`, a comparison, `if`, `&&`, `||`) or have a kink (`min`,
    /// `max`, `abs`), sorted, each listed once, ends included. These are where a quadrature
    /// should place panel ends; between two neighbouring points every part of the expression
    /// takes one branch.
    ///
    /// Accuracy: a switching argument affine in `t` (`t - 1`, `1 - t`, `2*t - pi`,
    /// `min(t, 2)`) gives the f64 nearest to its exact root (computed at 256 bits from the
    /// decimal text). Any other argument (`sin(t) - 0.5`, `t^2 - 2`) is sampled in f64 on
    /// 2 × [`BREAKPOINT_GRID`] equal cells of `[t0, t1]` and each change of sign between two
    /// neighbouring samples is bisected in f64 to two adjacent floats. A second grid of 5003
    /// cells (a prime) must see as many sign changes of each argument; when it does not, the
    /// roots are closer together (or oscillate faster) than the grids resolve and the request
    /// is refused ([`Error::UnresolvedBreakpoints`]: split the interval). This check is a
    /// guard, not a proof: two roots of one argument within one cell of both grids cancel and
    /// are not seen; a double root, where the sign does not change, is not a switching
    /// point; samples where the argument is NaN are skipped. Only the parts listed above switch:
    /// the singular points of `sqrt`, `ln`, `tan`, `1/u` are not listed.
    ///
    /// # Errors
    /// [`Error::BadInterval`] unless `t0 ≤ t1`, both finite; [`Error::NotReal`] for a
    /// complex expression; [`Error::UnresolvedBreakpoints`] as above; [`Error::TooManyBreakpoints`] beyond [`MAX_BREAKPOINTS`] distinct
    /// points (or beyond 4 × [`MAX_BREAKPOINTS`] roots of all arguments counted separately).
    ///
    /// # Examples
    /// ```
    /// use fracosc_expr::{Syntax, parse};
    /// // A rectangular pulse on [1, 3) and a ramp that saturates at t = 2.
    /// let f = parse("8*heaviside(t-1)*(t<3) + min(t, 2)", Syntax::FORMULA)?;
    /// assert_eq!(f.breakpoints(0.0, 10.0)?, vec![1.0, 2.0, 3.0]);
    /// // 0.1 is the f64 nearest to the decimal 0.1.
    /// assert_eq!(parse("step(t - 0.1)", Syntax::FORMULA)?.breakpoints(0.0, 1.0)?, vec![0.1]);
    /// // Not affine: sampled and bisected.
    /// let g = parse("if(t^2 > 2, 1, 0)", Syntax::FORMULA)?;
    /// let r = g.breakpoints(0.0, 4.0)?;
    /// assert_eq!(r.len(), 1);
    /// assert!((r[0] - 2f64.sqrt()).abs() <= 2.0 * f64::EPSILON);
    /// // Smooth: no switching points.
    /// assert!(parse("sin(t)", Syntax::FORMULA)?.breakpoints(0.0, 10.0)?.is_empty());
    /// # Ok::<(), fracosc_expr::Error>(())
    /// ```
    pub fn breakpoints(&self, t0: f64, t1: f64) -> Result<Vec<f64>, Error> {
        if !(t0.is_finite() && t1.is_finite() && t0 <= t1) {
            return Err(Error::BadInterval { t0, t1 });
        }
        if self.uses_i {
            return Err(Error::NotReal);
        }
        if !(self.uses_t && self.switches) {
            return Ok(Vec::new());
        }
        let quantities = self.switching_quantities();
        let too_many = || Error::TooManyBreakpoints {
            max: MAX_BREAKPOINTS,
            t0,
            t1,
        };
        let mut roots: Vec<f64> = Vec::new();
        let mut sampled: Vec<(Quantity, Expr)> = Vec::new();
        for q in quantities {
            let g = self.quantity_expr(q)?;
            match affine_root(&g) {
                Some(Some(r)) => {
                    if (t0..=t1).contains(&r) {
                        roots.push(r);
                    }
                }
                Some(None) => {}
                None => sampled.push((q, g)),
            }
        }
        if !sampled.is_empty() && t0 < t1 {
            // The roots come from a grid of 2 × BREAKPOINT_GRID cells; a second grid of
            // CHECK_GRID cells (a prime, so that no aliased oscillation looks the same on
            // both) must count as many sign changes of each argument, or the grids do not
            // resolve it.
            let fine = self.sample(&sampled, t0, t1, 2 * BREAKPOINT_GRID, Some(&mut roots))?;
            let check = self.sample(&sampled, t0, t1, CHECK_GRID, None)?;
            if fine != check {
                return Err(Error::UnresolvedBreakpoints {
                    cells: BREAKPOINT_GRID,
                    t0,
                    t1,
                });
            }
            if roots.len() > 4 * MAX_BREAKPOINTS {
                return Err(too_many());
            }
        }
        roots.sort_by(f64::total_cmp);
        roots.dedup();
        if roots.len() > MAX_BREAKPOINTS {
            return Err(too_many());
        }
        Ok(roots)
    }

    /// Samples each quantity on `n` equal cells of `[t0, t1]`, counting its changes between
    /// non-zero signs; with `roots`, bisects each change of sign between neighbouring
    /// samples and appends the root.
    fn sample(
        &self,
        sampled: &[(Quantity, Expr)],
        t0: f64,
        t1: f64,
        n: usize,
        mut roots: Option<&mut Vec<f64>>,
    ) -> Result<Vec<usize>, Error> {
        let at = |k: usize| {
            if k == n {
                t1
            } else {
                t0 + (t1 - t0) * (k as f64 / n as f64)
            }
        };
        let m = sampled.len();
        let mut prev: Vec<Option<(f64, Ordering)>> = vec![None; m];
        let mut last: Vec<Option<Ordering>> = vec![None; m];
        let mut changes = vec![0usize; m];
        for k in 0..=n {
            let t = at(k);
            // One evaluation of every part per grid point serves every argument.
            let v = self.parts_f64(t);
            for (j, (q, g)) in sampled.iter().enumerate() {
                let x = match q.b {
                    Some(b) => v[q.a] - v[b],
                    None => v[q.a],
                };
                let Some(s) = x.partial_cmp(&0.0) else {
                    continue;
                };
                if s != Ordering::Equal {
                    if last[j].is_some_and(|p| p != s) {
                        changes[j] += 1;
                    }
                    last[j] = Some(s);
                }
                if let Some(out) = roots.as_deref_mut()
                    && let Some((tp, sp)) = prev[j]
                    && sp != s
                {
                    out.push(bisect(g, tp, sp, t));
                    if out.len() > 4 * MAX_BREAKPOINTS {
                        return Err(Error::TooManyBreakpoints {
                            max: MAX_BREAKPOINTS,
                            t0,
                            t1,
                        });
                    }
                }
                prev[j] = Some((t, s));
            }
        }
        Ok(changes)
    }

    /// Every switching quantity that depends on `t`, each once.
    fn switching_quantities(&self) -> Vec<Quantity> {
        let mut out = Vec::new();
        let varies = |i: usize| self.varies[i];
        let condition = |c: usize, out: &mut Vec<Quantity>| {
            if varies(c) && !is_indicator(&self.nodes[c]) {
                out.push(Quantity { a: c, b: None });
            }
        };
        for (i, node) in self.nodes.iter().enumerate() {
            if !self.varies[i] {
                continue;
            }
            match *node {
                Node::Call(Func::Heaviside | Func::Abs, a) | Node::Sign(a) => {
                    out.push(Quantity { a, b: None });
                }
                Node::Cmp(_, a, b) | Node::Min(a, b) | Node::Max(a, b) => {
                    out.push(Quantity { a, b: Some(b) });
                }
                Node::If(c, _, _) => condition(c, &mut out),
                Node::And(a, b) | Node::Or(a, b) => {
                    condition(a, &mut out);
                    condition(b, &mut out);
                }
                _ => {}
            }
        }
        out.sort();
        out.dedup();
        out
    }

    /// The quantity as an expression of its own.
    fn quantity_expr(&self, q: Quantity) -> Result<Expr, Error> {
        let last = q.b.map_or(q.a, |b| q.a.max(b));
        let mut nodes = self.nodes[..=last].to_vec();
        match q.b {
            Some(b) => nodes.push(Node::Sub(q.a, b)),
            None => nodes.push(nodes[q.a].clone()),
        }
        Expr::from_nodes(nodes)
    }
}

/// Whether every part is affine in `t` (constants, `t`, `+ -`, unary minus, a product with
/// a constant factor, a quotient by a constant).
fn is_affine(g: &Expr) -> bool {
    let mut affine = Vec::with_capacity(g.nodes.len());
    for (i, node) in g.nodes.iter().enumerate() {
        let ok = if !g.varies[i] {
            true
        } else {
            match *node {
                Node::T => true,
                Node::Neg(a) => affine[a],
                Node::Add(a, b) | Node::Sub(a, b) => affine[a] && affine[b],
                Node::Mul(a, b) => (affine[a] && !g.varies[b]) || (!g.varies[a] && affine[b]),
                Node::Div(a, b) => affine[a] && !g.varies[b],
                _ => false,
            }
        };
        affine.push(ok);
    }
    affine.last().copied().unwrap_or(false)
}

/// The root of an affine `g`: `None` when `g` is not affine (or its coefficients cannot be
/// evaluated at [`AFFINE_BITS`] bits), `Some(None)` when it has no root (slope 0, or a root
/// beyond the f64 range).
fn affine_root(g: &Expr) -> Option<Option<f64>> {
    if !is_affine(g) {
        return None;
    }
    let slope = g.derivative().ok()?.value_mp(AFFINE_BITS).ok()?;
    let at0 = g.eval_mp(&Float::new(AFFINE_BITS), AFFINE_BITS).ok()?;
    if slope.is_zero() {
        return Some(None);
    }
    let r = Float::with_val(AFFINE_BITS, -at0 / slope).to_f64();
    Some(r.is_finite().then_some(r))
}

/// Bisects between `lo` (where `g` has sign `s_lo`) and `hi` (where it does not) down to
/// adjacent floats; returns the one where `|g|` is smaller (`hi` on a tie).
fn bisect(g: &Expr, lo: f64, s_lo: Ordering, hi: f64) -> f64 {
    let (mut lo, mut hi) = (lo, hi);
    for _ in 0..MAX_BISECTIONS {
        let mid = lo + (hi - lo) * 0.5;
        if !(mid > lo && mid < hi) {
            break;
        }
        let x = g.eval_f64(mid);
        if x.partial_cmp(&0.0) == Some(s_lo) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let (gl, gh) = (g.eval_f64(lo).abs(), g.eval_f64(hi).abs());
    if gl < gh { lo } else { hi }
}
