//! The matrix Green's function `G(t) = L⁻¹[(M s² + C s^α + K)⁻¹]` by poles and branch cut,
//! as a sum of exponentials with matrix weights.
//!
//! `G^{(d)}(t) = Σ_p 2 Re[s_p^d R_p e^{s_p t}] + (1/π) ∫_0^∞ e^{−rt} Im[(r e^{−iπ})^d P(r e^{−iπ})⁻¹] dr`
//! with `R_p = u uᵀ / (uᵀ P'(s_p) u)`, `P(s_p) u = 0` (P is complex symmetric), and the cut
//! integral by the trapezoidal rule in `x = ln r`, the step halved until two successive
//! rules agree at the requested times.

use crate::linalg::{Lu, dp_of, inverse_real, p_of, to_c};
use crate::zeros::{self, Zeros};
use crate::{Error, Modes, System};
use faer::{Mat, c64};
use num_complex::Complex64;
use rayon::prelude::*;
use std::f64::consts::PI;

/// The kernels `L⁻¹[s^d P(s)⁻¹]` the matrix method evaluates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum MatrixKernel {
    /// `G` (d = 0).
    G,
    /// `G'` (d = 1).
    DG,
    /// `G''` without the `M⁻¹ δ(t)` term (d = 2).
    D2G,
    /// `H = L⁻¹[s^{α−1} P⁻¹]`, the Caputo kernel of `y0` (d = α − 1).
    CaputoH,
    /// `H₂ = L⁻¹[s^{α−2} P⁻¹]`, the Caputo kernel of `y1` for `1 < α < 2` (d = α − 2).
    CaputoH2,
}

impl MatrixKernel {
    fn exponent(self, alpha: f64) -> f64 {
        match self {
            MatrixKernel::G => 0.0,
            MatrixKernel::DG => 1.0,
            MatrixKernel::D2G => 2.0,
            MatrixKernel::CaputoH => alpha - 1.0,
            MatrixKernel::CaputoH2 => alpha - 2.0,
        }
    }
    fn integer(self) -> Option<i32> {
        match self {
            MatrixKernel::G => Some(0),
            MatrixKernel::DG => Some(1),
            MatrixKernel::D2G => Some(2),
            _ => None,
        }
    }
}

/// Largest number of degrees of freedom the matrix route takes (its zero search factorises
/// `n × n` complex matrices thousands of times); refused before computing above it.
pub const MAX_MATRIX_DOF: usize = 100;

/// Largest number of cut nodes (trapezoid points in `ln r`) the matrix method uses.
pub const MAX_CUT_NODES: usize = 200_000;

/// Relative target of the cut quadrature (two successive step sizes agree to this, relative
/// to the largest entry of `G` at the probe times).
pub const CUT_RTOL: f64 = 1e-15;

/// One node of the cut rule: `x = ln r`, `r`, the weight `h r / π` and its logarithm, `Im P⁻¹`
/// and `Re P⁻¹` at `r e^{−iπ}`. The logarithms carry the nodes where `r` underflows (the
/// Caputo kernels' `r^{α−1}` integrand at small `α` reaches `r = e^{−900}` and below).
#[derive(Debug, Clone)]
struct Node {
    x: f64,
    r: f64,
    w: f64,
    /// `ln w = ln(h/π) + x`
    ln_w: f64,
    /// row-major `n²`
    im: Vec<f64>,
    /// row-major `n²`
    re: Vec<f64>,
}

/// The matrix Green's function of a [`System`] on a time horizon, ready to evaluate.
///
/// # Examples
/// ```
/// use fracosc_mdof::{MatrixGreen, MatrixKernel, System};
/// let s = System::new(0.5, &[vec![1.0, 0.0], vec![0.0, 1.0]],
///     &[vec![0.3, 0.0], vec![0.0, 0.0]], &[vec![2.0, -1.0], vec![-1.0, 1.0]])?;
/// let g = MatrixGreen::new(&s, &[0.5, 2.0])?;
/// assert_eq!(g.zeros().len(), 2);
/// let m = g.eval(0.5, MatrixKernel::G)?;
/// assert!((m[0][1] - m[1][0]).abs() < 1e-15); // G is symmetric
/// # Ok::<(), fracosc_mdof::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct MatrixGreen {
    n: usize,
    alpha: f64,
    zeros: Vec<Complex64>,
    count: usize,
    /// residues `R_p` at `s_p`; for a real zero (`α = 1`) the weight is 1/2 (counted once)
    residues: Vec<Mat<c64>>,
    real_zero: Vec<bool>,
    nodes: Vec<Node>,
    minv: Mat<f64>,
    minv_c_minv: Mat<f64>,
    /// `K⁻¹`, row-major: the Caputo kernels' leading small-`s` term `s^d K⁻¹` is taken out of
    /// the cut integrand and added back in closed form
    kinv: Vec<f64>,
    /// damping scale `σ` of that subtraction (the inverse of the smallest zero's modulus)
    sigma: f64,
    cut_error: f64,
    t_max: f64,
    caputo: bool,
}

impl MatrixGreen {
    /// Locates and certifies the zeros, computes the residues, and builds the cut rule for
    /// the times `t` (the rule is accurate on `[min positive t, max t]`).
    ///
    /// # Errors
    /// [`Error::Time`] for a negative or non-finite time; [`Error::MethodNotApplicable`]
    /// for a singular K; [`Error::NotCertified`] when the argument-principle count differs
    /// from the zeros found; [`Error::NotConverged`] when the cut rule does not settle
    /// within [`MAX_CUT_NODES`].
    ///
    /// # Accuracy
    /// Against mpmath (tests/data/matrix_green.json, Talbot at 45 and 60 digits): ≤ 1.2e-15
    /// of max|G| on the 2- and 3-degree-of-freedom reference systems (α = 0.5, 0.6, 1.5, 1).
    ///
    /// # Examples
    /// ```
    /// use fracosc_mdof::{MatrixGreen, System, Error};
    /// let s = System::new(0.5, &[vec![1.0]], &[vec![0.1]], &[vec![4.0]])?;
    /// assert!(matches!(MatrixGreen::new(&s, &[-1.0]), Err(Error::Time(_))));
    /// # Ok::<(), fracosc_mdof::Error>(())
    /// ```
    ///
    /// # References
    /// Hong, Kim & Wang (2006), Eq. (10) and the poles + branch-cut representation, applied
    /// entrywise to `P(s)⁻¹`.
    pub fn new(sys: &System, t: &[f64]) -> Result<MatrixGreen, Error> {
        Self::with_kernels(sys, t, false)
    }

    /// As [`MatrixGreen::new`]; `caputo` also prepares the Caputo kernels
    /// [`MatrixKernel::CaputoH`] and [`MatrixKernel::CaputoH2`] (their cut integrands, less
    /// their leading term `s^d K⁻¹` which is added back in closed form, decay as `r^{2α}` and
    /// `r^{2α−1}` at `r = 0`, so the rule reaches further toward `r = 0`).
    ///
    /// # Errors
    /// As [`MatrixGreen::new`]; with `caputo`, [`Error::MethodNotApplicable`] when `α` is so
    /// close to 0 (below about 0.0075) that the rule cannot reach the small-`r` decay.
    ///
    /// # Accuracy
    /// As [`MatrixGreen::new`].
    ///
    /// # Examples
    /// ```
    /// use fracosc_mdof::{MatrixGreen, MatrixKernel, System};
    /// let s = System::new(0.5, &[vec![1.0]], &[vec![0.1]], &[vec![4.0]])?;
    /// let g = MatrixGreen::with_kernels(&s, &[1.0], true)?;
    /// assert!(g.eval(1.0, MatrixKernel::CaputoH)?[0][0].is_finite());
    /// # Ok::<(), fracosc_mdof::Error>(())
    /// ```
    pub fn with_kernels(sys: &System, t: &[f64], caputo: bool) -> Result<MatrixGreen, Error> {
        for &ti in t {
            if !(ti.is_finite() && ti >= 0.0) {
                return Err(Error::Time(ti));
            }
        }
        let n = sys.n();
        if n > MAX_MATRIX_DOF {
            return Err(Error::MethodNotApplicable {
                method: "matrix",
                reason: format!(
                    "{n} degrees of freedom; the matrix route takes at most {MAX_MATRIX_DOF} (the modal route has no such limit)"
                ),
            });
        }
        let alpha = sys.alpha();
        let modes = Modes::new(sys)?;
        let Zeros { z, count } = zeros::find(sys, &modes)?;
        let mut residues = Vec::with_capacity(z.len());
        let mut real_zero = Vec::with_capacity(z.len());
        for &zp in &z {
            residues.push(residue(sys, zp)?);
            real_zero.push(alpha == 1.0 && (zp.im == 0.0 || zp.im == PI));
        }
        let minv = inverse_real(sys.m());
        let minv_c_minv = &minv * sys.c() * &minv;
        let kinv_m = inverse_real(sys.k());
        let kinv: Vec<f64> = (0..n * n)
            .map(|q| 0.5 * (kinv_m[(q / n, q % n)] + kinv_m[(q % n, q / n)]))
            .collect();
        let sigma = z
            .iter()
            .map(|zp| (-zp.re).exp())
            .fold(f64::NEG_INFINITY, f64::max);
        let sigma = if sigma.is_finite() && sigma > 0.0 {
            sigma
        } else {
            1.0
        };
        let t_pos = t
            .iter()
            .copied()
            .filter(|&x| x > 0.0)
            .fold(f64::INFINITY, f64::min);
        let t_max = t.iter().copied().fold(0.0, f64::max);
        let mut g = MatrixGreen {
            n,
            alpha,
            zeros: z,
            count,
            residues,
            real_zero,
            nodes: Vec::new(),
            minv,
            minv_c_minv,
            kinv,
            sigma,
            cut_error: 0.0,
            t_max,
            caputo,
        };
        if alpha != 1.0 && t_pos.is_finite() {
            g.build_cut(sys, t, t_pos, caputo)?;
        }
        Ok(g)
    }

    /// Number of degrees of freedom.
    pub fn n(&self) -> usize {
        self.n
    }
    /// The zeros `s_p` of `det P` used (upper half of the principal sheet).
    pub fn zeros(&self) -> Vec<Complex64> {
        self.zeros.iter().map(|z| z.exp()).collect()
    }
    /// The argument-principle count the zeros were certified against.
    pub fn zero_count(&self) -> usize {
        self.count
    }
    /// Number of cut nodes.
    pub fn cut_nodes(&self) -> usize {
        self.nodes.len()
    }
    /// Estimated error of the cut part relative to the largest entry of `G` at the probe
    /// times (the difference of the last two trapezoid rules).
    pub fn cut_error(&self) -> f64 {
        self.cut_error
    }

    fn build_cut(
        &mut self,
        sys: &System,
        t: &[f64],
        t_pos: f64,
        caputo: bool,
    ) -> Result<(), Error> {
        let alpha = self.alpha;
        // scales: the zeros' moduli
        let (lo, hi) = self
            .zeros
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), z| {
                (a.min(z.re), b.max(z.re))
            });
        let (lo, hi) = if lo.is_finite() { (lo, hi) } else { (0.0, 0.0) };
        // small-r decay exponent β of the integrand in x = ln r (G: 1+α; H: α and H₂: α−1,
        // 2α and 2α−1 once their leading term s^d K⁻¹ is taken out, see eval_flat)
        let beta = if caputo {
            if alpha < 1.0 {
                2.0 * alpha
            } else {
                2.0 * alpha - 1.0
            }
        } else {
            1.0 + alpha
        };
        let x_lo = lo + (1e-18f64 * beta).ln() / beta;
        // large r: e^{−r t_pos} for the kernels at t ≥ t_pos, and the algebraic decay
        // r^{α−4} of Im P⁻¹ (relative to the zeros' scale) for the convolutions' mass near 0
        let x_hi = (60.0 / t_pos).ln().max(hi + 23.0);
        // the first rule has step 1/4 and the rule settles after a few halvings: refuse a
        // range that would exhaust the node budget before the first halvings
        if (x_hi - x_lo) * 4.0 * 16.0 > MAX_CUT_NODES as f64 {
            return Err(Error::MethodNotApplicable {
                method: "matrix",
                reason: format!(
                    "with the Caputo derivative and alpha = {alpha} the branch-cut integrand decays as r^{beta:.4} at r = 0, \
                     too slowly for the cut rule (its range in ln r would be {:.0} wide; the rule takes up to {}); \
                     use derivative rl, or the modal method for proportional damping",
                    x_hi - x_lo,
                    MAX_CUT_NODES / 64
                ),
            });
        }
        // probe times: up to 6 of the requested positive times, spread over the range
        let mut pos: Vec<f64> = t.iter().copied().filter(|&x| x > 0.0).collect();
        pos.sort_by(f64::total_cmp);
        pos.dedup();
        let probes: Vec<f64> = if pos.len() <= 6 {
            pos
        } else {
            (0..6).map(|i| pos[i * (pos.len() - 1) / 5]).collect()
        };
        let mut h = 0.25;
        let mut nodes = self.nodes_at(sys, x_lo, x_hi, h)?;
        let (mut prev, _) = cut_sums(&nodes, &probes, self.n);
        loop {
            // halve: the new nodes sit between the old ones
            let fine = self.nodes_at(sys, x_lo + 0.5 * h, x_hi, h)?;
            let mut all: Vec<Node> = nodes.into_iter().chain(fine).collect();
            h *= 0.5;
            for nd in &mut all {
                nd.w *= 0.5;
                nd.ln_w -= std::f64::consts::LN_2;
            }
            all.sort_by(|a, b| a.x.total_cmp(&b.x));
            let (cur, abs_sum) = cut_sums(&all, &probes, self.n);
            // scale: the pole part at the probes plus the cut part
            let mut scale = 0.0f64;
            let mut diff = 0.0f64;
            for (p, (a, b)) in probes.iter().zip(prev.iter().zip(&cur)) {
                let g = self.pole_part(*p, MatrixKernel::G);
                for i in 0..self.n * self.n {
                    scale = scale.max((g[i] + b[i]).abs());
                    diff = diff.max((a[i] - b[i]).abs());
                }
            }
            nodes = all;
            prev = cur;
            // settled: below the target, or at the rounding level of the sums
            let floor = 8.0 * f64::EPSILON * abs_sum;
            if diff <= (CUT_RTOL * scale).max(floor) || scale == 0.0 {
                self.cut_error = if scale > 0.0 {
                    (diff.max(floor) / scale).max(f64::EPSILON)
                } else {
                    f64::EPSILON
                };
                break;
            }
            if 2 * nodes.len() > MAX_CUT_NODES {
                return Err(Error::NotConverged {
                    what: "the branch-cut rule",
                    detail: format!(
                        "two rules with {} and {} nodes differ by {diff:e} (scale {scale:e}); a zero close to the cut?",
                        nodes.len() / 2,
                        nodes.len()
                    ),
                });
            }
        }
        self.nodes = nodes;
        Ok(())
    }

    /// Nodes `x = x0 + j·step` up to `x1` (in parallel, deterministic order).
    fn nodes_at(&self, sys: &System, x0: f64, x1: f64, step: f64) -> Result<Vec<Node>, Error> {
        let count = ((x1 - x0) / step).floor() as usize + 1;
        if count > MAX_CUT_NODES {
            return Err(Error::NotConverged {
                what: "the branch-cut rule",
                detail: format!("{count} nodes needed, more than {MAX_CUT_NODES}"),
            });
        }
        let n = self.n;
        let alpha = self.alpha;
        let out: Vec<Node> = (0..count)
            .into_par_iter()
            .map(|j| {
                let x = x0 + step * j as f64;
                let r = x.exp();
                let z = Complex64::new(x, -PI);
                let p = p_of(sys.m(), sys.c(), sys.k(), alpha, z);
                let lu = Lu::new(&p);
                let inv = lu.solve(&to_c(&Mat::<f64>::identity(n, n)));
                let im: Vec<f64> = (0..n * n)
                    .map(|q| {
                        let (i, k) = (q / n, q % n);
                        0.5 * (inv[(i, k)].im + inv[(k, i)].im)
                    })
                    .collect();
                let re: Vec<f64> = (0..n * n)
                    .map(|q| {
                        let (i, k) = (q / n, q % n);
                        0.5 * (inv[(i, k)].re + inv[(k, i)].re)
                    })
                    .collect();
                Node {
                    x,
                    r,
                    w: step * r / PI,
                    ln_w: (step / PI).ln() + x,
                    im,
                    re,
                }
            })
            .collect();
        if out
            .iter()
            .any(|nd| !(max_abs(&nd.im).is_finite() && max_abs(&nd.re).is_finite()))
        {
            return Err(Error::NotConverged {
                what: "the branch-cut rule",
                detail: "P(r e^{-i pi}) is singular to working precision at a node".into(),
            });
        }
        Ok(out)
    }

    /// Pole part of a kernel at `t`, row-major `n²`.
    fn pole_part(&self, t: f64, kernel: MatrixKernel) -> Vec<f64> {
        let n = self.n;
        let d = kernel.exponent(self.alpha);
        let mut out = vec![0.0; n * n];
        for ((zp, rp), &real) in self.zeros.iter().zip(&self.residues).zip(&self.real_zero) {
            let sd = (zp * d).exp();
            let e = (zp.exp() * t).exp() * sd;
            let f = if real { 1.0 } else { 2.0 };
            for i in 0..n {
                for j in 0..n {
                    out[i * n + j] += f * (rp[(i, j)] * e).re;
                }
            }
        }
        out
    }

    /// The kernel at one time as an `n × n` matrix (rows).
    ///
    /// # Errors
    /// [`Error::Time`] for a negative or non-finite `t`; [`Error::Overflow`] for `G''` at
    /// `t = 0` when `1 < α < 2` (it is infinite there).
    ///
    /// # Accuracy
    /// See [`MatrixGreen::new`]; the cut part's estimate is [`MatrixGreen::cut_error`].
    ///
    /// # Examples
    /// ```
    /// use fracosc_mdof::{MatrixGreen, MatrixKernel, System};
    /// let s = System::new(0.5, &[vec![2.0]], &[vec![0.1]], &[vec![4.0]])?;
    /// let g = MatrixGreen::new(&s, &[1.0])?;
    /// assert_eq!(g.eval(0.0, MatrixKernel::DG)?[0][0], 0.5); // G'(0) = M⁻¹
    /// # Ok::<(), fracosc_mdof::Error>(())
    /// ```
    pub fn eval(&self, t: f64, kernel: MatrixKernel) -> Result<Vec<Vec<f64>>, Error> {
        let flat = self.eval_flat(t, kernel)?;
        Ok(flat.chunks(self.n).map(<[f64]>::to_vec).collect())
    }

    /// The kernel at `t`, row-major.
    pub(crate) fn eval_flat(&self, t: f64, kernel: MatrixKernel) -> Result<Vec<f64>, Error> {
        if !(t.is_finite() && t >= 0.0) {
            return Err(Error::Time(t));
        }
        if kernel.integer().is_none() && !self.caputo {
            return Err(Error::MethodNotApplicable {
                method: "matrix",
                reason: "the Caputo kernels were not prepared (MatrixGreen::with_kernels)".into(),
            });
        }
        if t == 0.0 {
            return self.at_zero(kernel);
        }
        let mut out = self.pole_part(t, kernel);
        let alpha = self.alpha;
        match kernel.integer() {
            Some(d) => {
                for nd in &self.nodes {
                    let f = nd.w * (-nd.r * t).exp() * (-nd.r).powi(d);
                    if f == 0.0 {
                        continue;
                    }
                    for (o, v) in out.iter_mut().zip(&nd.im) {
                        *o += f * v;
                    }
                }
            }
            None => {
                // (1/π) ∫ e^{−rt} Im[(r e^{−iπ})^d (P⁻¹ − K⁻¹ D(r))] dr on the nodes, with
                // D(r) = e^{−σr}(1 + σr) = 1 + O(r²): the integrand then decays as
                // r^{d+1+min(α, 2)} at r = 0 instead of r^{d+1}; the part taken out,
                // (1/π) ∫ e^{−rt} (−sin πd) r^d D(r) dr K⁻¹, is Σ_l σ^l/l! Γ(d+l+1) (t+σ)^{−d−l−1}
                // times −sin(πd)/π K⁻¹
                let d = kernel.exponent(alpha);
                let theta = -PI * d;
                let (st, ct) = theta.sin_cos();
                let sig = self.sigma;
                for nd in &self.nodes {
                    // w r^d e^{−rt} in logarithms: r^d overflows where r underflows
                    let f = (nd.ln_w + d * nd.x - nd.r * t).exp();
                    if f == 0.0 {
                        continue;
                    }
                    let sr = sig * nd.r;
                    let damp = (-sr).exp() * (1.0 + sr);
                    for (((o, re), im), ki) in
                        out.iter_mut().zip(&nd.re).zip(&nd.im).zip(&self.kinv)
                    {
                        *o += f * (st * (re - ki * damp) + ct * im);
                    }
                }
                let ts = t + sig;
                let gamma = |x: f64| {
                    fracosc_special::gamma(x).map_err(|e| Error::NotConverged {
                        what: "the Caputo kernels' closed-form part",
                        detail: e.to_string(),
                    })
                };
                let g1 = gamma(d + 1.0)?;
                let g2 = gamma(d + 2.0)?;
                let closed = st / PI * (g1 * ts.powf(-d - 1.0) + sig * g2 * ts.powf(-d - 2.0));
                for (o, ki) in out.iter_mut().zip(&self.kinv) {
                    *o += closed * ki;
                }
            }
        }
        Ok(out)
    }

    fn at_zero(&self, kernel: MatrixKernel) -> Result<Vec<f64>, Error> {
        let n = self.n;
        let zero = vec![0.0; n * n];
        match kernel {
            MatrixKernel::G | MatrixKernel::CaputoH2 => Ok(zero),
            MatrixKernel::CaputoH => Ok(zero),
            // G'(0) = M⁻¹ (the limit of s² P⁻¹)
            MatrixKernel::DG => Ok((0..n * n).map(|q| self.minv[(q / n, q % n)]).collect()),
            MatrixKernel::D2G => {
                if self.alpha < 1.0 {
                    Ok(zero)
                } else if self.alpha == 1.0 {
                    Ok((0..n * n)
                        .map(|i| -self.minv_c_minv[(i / n, i % n)])
                        .collect())
                } else {
                    Err(Error::Overflow {
                        quantity: "G'' (infinite at t = 0 for 1 < alpha < 2)",
                        t: 0.0,
                    })
                }
            }
        }
    }

    /// The horizon (largest requested time).
    pub fn t_max(&self) -> f64 {
        self.t_max
    }

    /// Pole and cut terms as exponentials `(μ, W)` with `G^{(d)}(t) = Re Σ μ^d W e^{μ t}`
    /// (integer d), for the closed-form convolutions.
    pub(crate) fn exponentials(&self) -> Vec<(Complex64, Mat<c64>)> {
        let n = self.n;
        let mut out = Vec::with_capacity(2 * self.zeros.len() + self.nodes.len());
        for ((zp, rp), &real) in self.zeros.iter().zip(&self.residues).zip(&self.real_zero) {
            let s = zp.exp();
            if real {
                out.push((Complex64::new(s.re, 0.0), rp.clone()));
            } else {
                out.push((s, rp.clone()));
                let conj = Mat::from_fn(n, n, |i, j| rp[(i, j)].conj());
                out.push((s.conj(), conj));
            }
        }
        for nd in &self.nodes {
            out.push((
                Complex64::new(-nd.r, 0.0),
                Mat::from_fn(n, n, |i, j| c64::new(nd.w * nd.im[i * n + j], 0.0)),
            ));
        }
        out
    }
}

fn max_abs(a: &[f64]) -> f64 {
    a.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

/// Cut part of `G` at each probe time (row-major), and the largest sum of absolute terms.
fn cut_sums(nodes: &[Node], probes: &[f64], n: usize) -> (Vec<Vec<f64>>, f64) {
    let mut abs_max = 0.0f64;
    let sums = probes
        .iter()
        .map(|&t| {
            let mut out = vec![0.0; n * n];
            let mut abs = vec![0.0; n * n];
            for nd in nodes {
                let f = nd.w * (-nd.r * t).exp();
                if f == 0.0 {
                    continue;
                }
                for ((o, a), v) in out.iter_mut().zip(abs.iter_mut()).zip(&nd.im) {
                    *o += f * v;
                    *a += (f * v).abs();
                }
            }
            abs_max = abs.iter().copied().fold(abs_max, f64::max);
            out
        })
        .collect();
    (sums, abs_max)
}

/// Residue `R = u uᵀ / (uᵀ P'(s) u)` of `P⁻¹` at a simple zero (`u` by inverse iteration).
fn residue(sys: &System, z: Complex64) -> Result<Mat<c64>, Error> {
    let n = sys.n();
    let p = p_of(sys.m(), sys.c(), sys.k(), sys.alpha(), z);
    let lu = Lu::new(&p);
    let mut u = Mat::from_fn(n, 1, |i, _| c64::new(1.0 + 0.1 * i as f64, 0.05 * i as f64));
    for _ in 0..3 {
        let x = lu.solve(&u);
        let norm = (0..n).map(|i| x[(i, 0)].norm_sqr()).sum::<f64>().sqrt();
        if !(norm.is_finite() && norm > 0.0) {
            break;
        }
        u = Mat::from_fn(n, 1, |i, _| x[(i, 0)] / norm);
    }
    let dp = dp_of(sys.m(), sys.c(), sys.alpha(), z);
    let dpu = &dp * &u;
    let mut den = c64::new(0.0, 0.0);
    for i in 0..n {
        den += u[(i, 0)] * dpu[(i, 0)];
    }
    if !(den.norm().is_finite() && den.norm() > 0.0) {
        return Err(Error::NotCertified {
            detail: format!("the residue at s = {} is undefined (u^T P' u = 0)", z.exp()),
        });
    }
    Ok(Mat::from_fn(n, n, |i, j| u[(i, 0)] * u[(j, 0)] / den))
}
