//! The matrix Green's function and free vibration to `D` significant digits (rug/MPFR) for
//! small systems (`n ≤` [`MAX_MP_DOF`]).
//!
//! The f64 route's zeros of `det P(s)`, `P(s) = M s² + C s^α + K` (counted by the argument
//! principle, [`crate::MatrixGreen`]), are refined by Newton's method on `ln det P` with a
//! complex LU in rug at the working precision; the residues are `u uᵀ / (uᵀ P'(s) u)` with `u`
//! from inverse iteration; the branch cut
//! `(1/π) ∫_0^∞ e^{−rt} Im[(r e^{−iπ})^d P(r e^{−iπ})⁻¹] dr` is the trapezoidal rule in
//! `x = ln r`, one LU per node shared by every time, the step halved until the rules of step
//! `h` and `2h` agree to `10^{−D−2}` of the kernel's largest entry at every requested time.
//!
//! **Verification.** Every result is computed twice: at `D + 8` digits (more where the sums
//! cancel) and again at 10 more digits with the next finer rule (zeros, residues and nodes
//! recomputed). The two must agree at every time to `10^{−D} · max_entries |kernel(t)|`; the
//! second is returned. Otherwise the result is refused ([`Error::NotConverged`]); no
//! unverified digit is returned.
//!
//! # Examples
//! ```
//! use fracosc_mdof::{MatrixKernel, System, mp};
//! use rug::Float;
//! let s = System::new(0.5, &[vec![1.0, 0.0], vec![0.0, 2.0]],
//!     &[vec![0.5, 0.0], vec![0.0, 0.0]], &[vec![3.0, -1.0], vec![-1.0, 1.0]])?;
//! let sm = mp::SystemMp::from_system(&s);
//! let g = mp::kernels(&sm, &[Float::with_val(53, 1.0)], &[MatrixKernel::G], 25)?;
//! assert!(g.agreement <= 1e-25);
//! // the f64 route agrees to its own accuracy
//! let f = fracosc_mdof::MatrixGreen::new(&s, &[1.0])?.eval(1.0, MatrixKernel::G)?;
//! assert!((g.values[0][0][1].to_f64() - f[0][1]).abs() < 1e-14);
//! # Ok::<(), fracosc_mdof::Error>(())
//! ```

use crate::zeros::{self, Zeros};
use crate::{Error, MatrixKernel, Modes, System};
use rayon::prelude::*;
use rug::{Complex, Float};
use std::f64::consts::{LN_10, PI};

mod cmat;
mod cut;
mod poles;
mod response;

pub use response::{ResponseMp, response};

/// Largest number of degrees of freedom of the arbitrary-precision route (refused above it
/// with [`Error::TooManyDofMp`]).
pub const MAX_MP_DOF: usize = 10;

/// Largest number of significant digits of the arbitrary-precision route (refused above it
/// with [`Error::Digits`]).
pub const MAX_MP_DIGITS: u32 = 60;

/// Work budget of one request, in multiplications × (working-precision limbs)²: about 30 s
/// on the two-core reference machine (measured: 2e-9 s per unit for 3 degrees of freedom,
/// 1e-9 s for 10). Requests estimated beyond it are refused with [`Error::TooExpensive`]
/// before computing.
pub const MP_WORK_BUDGET: f64 = 1.5e10;

/// Largest number of cut nodes of one rule.
const MAX_NODES: usize = 100_000;

/// The system in exact rug values.
#[derive(Debug, Clone)]
pub struct SystemMp {
    sys: System,
    n: usize,
    alpha: Float,
    m: cmat::RealMat,
    c: cmat::RealMat,
    k: cmat::RealMat,
    zero: cmat::RealMat,
}

impl SystemMp {
    /// The f64 system's values, exactly.
    ///
    /// # Examples
    /// ```
    /// let s = fracosc_mdof::System::new(0.5, &[vec![1.0]], &[vec![0.1]], &[vec![4.0]])?;
    /// assert_eq!(fracosc_mdof::mp::SystemMp::from_system(&s).system().n(), 1);
    /// # Ok::<(), fracosc_mdof::Error>(())
    /// ```
    pub fn from_system(sys: &System) -> SystemMp {
        let n = sys.n();
        let flat = |a: &faer::Mat<f64>| -> cmat::RealMat {
            (0..n * n)
                .map(|q| Float::with_val(53, a[(q / n, q % n)]))
                .collect()
        };
        SystemMp {
            sys: sys.clone(),
            n,
            alpha: Float::with_val(53, sys.alpha()),
            m: flat(sys.m()),
            c: flat(sys.c()),
            k: flat(sys.k()),
            zero: vec![Float::new(53); n * n],
        }
    }

    /// A system given in rug values (each at its own precision, e.g. decimal inputs read at
    /// the working precision). The f64 rounding is validated by [`System::new`]; each pair
    /// `a_ij`, `a_ji` is replaced by its exact mean.
    ///
    /// # Errors
    /// As [`System::new`] for the rounded values.
    ///
    /// # Examples
    /// ```
    /// use rug::Float;
    /// let f = |x: f64| vec![vec![Float::with_val(64, x)]];
    /// let s = fracosc_mdof::mp::SystemMp::new(&Float::with_val(64, 0.5), &f(1.0), &f(0.1), &f(4.0))?;
    /// assert_eq!(s.system().alpha(), 0.5);
    /// # Ok::<(), fracosc_mdof::Error>(())
    /// ```
    pub fn new(
        alpha: &Float,
        m: &[Vec<Float>],
        c: &[Vec<Float>],
        k: &[Vec<Float>],
    ) -> Result<SystemMp, Error> {
        let f64s = |a: &[Vec<Float>]| -> Vec<Vec<f64>> {
            a.iter()
                .map(|r| r.iter().map(Float::to_f64).collect())
                .collect()
        };
        let sys = System::new(alpha.to_f64(), &f64s(m), &f64s(c), &f64s(k))?;
        let n = sys.n();
        let sym = |a: &[Vec<Float>]| -> cmat::RealMat {
            (0..n * n)
                .map(|q| {
                    let (i, j) = (q / n, q % n);
                    let p = a[i][j].prec().max(a[j][i].prec()) + 1;
                    Float::with_val(p, &a[i][j] + &a[j][i]) / 2u32
                })
                .collect()
        };
        Ok(SystemMp {
            n,
            alpha: alpha.clone(),
            m: sym(m),
            c: sym(c),
            k: sym(k),
            zero: vec![Float::new(53); n * n],
            sys,
        })
    }

    /// The f64 rounding of the system (its zeros are the starting points).
    pub fn system(&self) -> &System {
        &self.sys
    }
}

/// Kernels at a list of times, verified to the digits asked for.
#[derive(Debug, Clone)]
pub struct KernelsMp {
    /// `values[kernel][time]`: the `n × n` matrix, row-major, at the second (higher)
    /// working precision.
    pub values: Vec<Vec<Vec<Float>>>,
    /// The zeros `s_p` of `det P` used (upper half of the principal sheet).
    pub zeros: Vec<Complex>,
    /// The argument-principle count of the f64 route the zeros were certified against.
    pub zero_count: usize,
    /// Cut nodes of the returned (finer) rule (0 at `α = 1`).
    pub cut_nodes: usize,
    /// Working precision of the returned values, bits.
    pub working_bits: u32,
    /// The largest difference of the two evaluations relative to the kernel's largest entry
    /// at that time (`≤ 10^{−D}` when returned).
    pub agreement: f64,
    /// The work estimated before computing, in the units of [`MP_WORK_BUDGET`].
    pub work_estimate: f64,
}

/// The value as a decimal string with `digits` significant digits (`"0"` for zero).
///
/// # Examples
/// ```
/// assert_eq!(fracosc_mdof::mp::to_decimal(&rug::Float::with_val(64, 0.25), 3), "2.50e-1");
/// ```
pub fn to_decimal(x: &Float, digits: u32) -> String {
    if x.is_zero() {
        return "0".into();
    }
    x.to_string_radix(10, Some(digits.max(1) as usize))
}

/// `d` of `L⁻¹[s^d P⁻¹]`: an integer, or `α − shift`.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Exponent {
    Int(u32),
    Frac(u32),
}

fn exponent(k: MatrixKernel) -> Exponent {
    match k {
        MatrixKernel::G => Exponent::Int(0),
        MatrixKernel::DG => Exponent::Int(1),
        MatrixKernel::D2G => Exponent::Int(2),
        MatrixKernel::CaputoH => Exponent::Frac(1),
        _ => Exponent::Frac(2),
    }
}

/// Small-`r` exponent of the cut integrand in `x = ln r`.
fn beta(e: Exponent, alpha: f64) -> f64 {
    match e {
        Exponent::Int(d) => 1.0 + alpha + f64::from(d),
        // less the leading term s^d K⁻¹ (see cut::leading_term): r^{d+1+α}, d = α − s
        Exponent::Frac(s) => 1.0 + 2.0 * alpha - f64::from(s),
    }
}

/// Checks the request shared by [`kernels`] and [`free_response`].
pub(crate) fn check(sm: &SystemMp, t: &[Float], digits: u32) -> Result<(), Error> {
    if sm.n > MAX_MP_DOF {
        return Err(Error::TooManyDofMp {
            n: sm.n,
            max: MAX_MP_DOF,
        });
    }
    if !(1..=MAX_MP_DIGITS).contains(&digits) {
        return Err(Error::Digits {
            digits,
            max: MAX_MP_DIGITS,
        });
    }
    for ti in t {
        if !(ti.is_finite() && *ti >= 0u32) {
            return Err(Error::Time(ti.to_f64()));
        }
    }
    Ok(())
}

/// The cut's range and first step for `dd` working digits.
struct Plan {
    x_lo: f64,
    x_hi: f64,
    /// the finer step of the first comparison
    h: f64,
}

fn plan(
    alpha: f64,
    zeros: &[num_complex::Complex64],
    exps: &[Exponent],
    t_pos: f64,
    t_max: f64,
    dd: f64,
    forced: bool,
) -> Result<Plan, Error> {
    let (lo, hi, arg) = zeros.iter().fold(
        (f64::INFINITY, f64::NEG_INFINITY, 0.0f64),
        |(a, b, c), z| (a.min(z.re), b.max(z.re), c.max(z.im)),
    );
    let (lo, hi) = if lo.is_finite() { (lo, hi) } else { (0.0, 0.0) };
    let b = exps
        .iter()
        .map(|e| beta(*e, alpha))
        .fold(f64::INFINITY, f64::min);
    if b <= 0.0 {
        return Err(Error::MethodNotApplicable {
            method: "matrix",
            reason: "the Caputo kernel H2 = L^-1[s^(alpha-2) P^-1] exists for 1 < alpha < 2 only"
                .into(),
        });
    }
    let tol_ln = -(dd + 5.0) * LN_10;
    let x_lo = lo.min(-t_max.max(1e-300).ln()) + (tol_ln + b.ln()) / b;
    let mut x_hi = ((-tol_ln + 10.0) / t_pos).ln().max(hi + 2.0);
    if forced {
        // the convolutions' integrand decays only as r^{α−4} in x beyond the zeros
        x_hi = x_hi.max(hi + 2.0 - tol_ln / (4.0 - alpha));
    }
    let y = (0.9 * (PI - arg)).min(1.0);
    let h = PI * y / ((dd + 2.0) * LN_10 + 3.0);
    Ok(Plan { x_lo, x_hi, h })
}

fn limbs2(bits: f64) -> f64 {
    let l = bits / 64.0 + 1.0;
    l * l
}

/// Estimated work of both evaluations (multiplications × limbs²).
fn work(n: usize, nk: usize, nt: usize, nodes: f64, bits: f64, zeros: usize) -> f64 {
    let nf = n as f64;
    let per_node = 8.0 * nf.powi(3) + 4.0 * nf * nf * nk as f64;
    let per_node_time = 40.0 + 2.0 * nf * nf * nk as f64;
    let cut = nodes * (per_node + nt as f64 * per_node_time);
    let poles =
        zeros as f64 * (60.0 * 8.0 * nf.powi(4) + nt as f64 * (40.0 + 8.0 * nf * nf * nk as f64));
    let b_bits = bits + 10.0 * std::f64::consts::LOG2_10;
    (cut + poles) * limbs2(bits) + (2.0 * cut + poles) * limbs2(b_bits)
}

/// One evaluation at `dd` working digits with `h` the finer step of the first comparison.
struct Pass {
    /// `[kernel][positive time][n²]`
    values: Vec<Vec<Vec<Float>>>,
    /// per kernel and time: sum of absolute terms (f64)
    abs: Vec<Vec<f64>>,
    zeros: Vec<Complex>,
    nodes: usize,
    h: f64,
    prec: u32,
}

fn max_abs(v: &[Float]) -> f64 {
    v.iter().fold(0.0f64, |m, x| m.max(x.to_f64().abs()))
}

/// A force in closed form, in exact values, on one degree of freedom (counting from 0).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ForceMp {
    /// `A sin ωt` (`sin`) or `A cos ωt`.
    Harmonic {
        /// Degree of freedom, from 0.
        dof: usize,
        /// `sin` (true) or `cos`.
        sin: bool,
        /// `ω`.
        omega: Float,
        /// `A`.
        amplitude: Float,
    },
    /// `h^{v t + θ}`, `h > 0`.
    Exp {
        /// Degree of freedom, from 0.
        dof: usize,
        /// Base `h > 0`.
        h: Float,
        /// Rate `v`.
        v: Float,
        /// Offset `θ`.
        theta: Float,
    },
}

impl ForceMp {
    fn dof(&self) -> usize {
        match self {
            ForceMp::Harmonic { dof, .. } | ForceMp::Exp { dof, .. } => *dof,
        }
    }
    /// `(λ, b)` with `F = Re[b e^{λt}]`: `sin`: `λ = iω`, `b = −iA e_j`; `cos`: `b = A e_j`;
    /// `h^{vt+θ}`: `λ = v ln h`, `b = h^θ e_j`.
    fn term(&self, n: usize, prec: u32) -> cut::ForceTerm {
        let mut b = vec![Complex::with_val(prec, 0u32); n];
        let lam = match self {
            ForceMp::Harmonic {
                dof,
                sin,
                omega,
                amplitude,
            } => {
                let a = Float::with_val(prec, amplitude);
                b[*dof] = if *sin {
                    Complex::with_val(prec, (0u32, -a))
                } else {
                    Complex::with_val(prec, (a, 0u32))
                };
                Complex::with_val(prec, (0u32, Float::with_val(prec, omega)))
            }
            ForceMp::Exp { dof, h, v, theta } => {
                let lh = Float::with_val(prec, Float::with_val(prec, h).ln_ref());
                let bt = Float::with_val(prec, Float::with_val(prec, &lh * theta).exp_ref());
                b[*dof] = Complex::with_val(prec, (bt, 0u32));
                Complex::with_val(prec, (Float::with_val(prec, &lh * v), 0u32))
            }
        };
        (lam, b)
    }
}

/// An exponential `μ` with its vector weight `W b`.
type Weighted = (Complex, Vec<Complex>);

#[allow(clippy::too_many_arguments)]
fn pass(
    sm: &SystemMp,
    tpos: &[Float],
    exps: &[Exponent],
    forces: &[ForceMp],
    zeros64: &[num_complex::Complex64],
    dd: f64,
    h: f64,
    pl: &Plan,
    digits: u32,
    cut: bool,
) -> Result<Pass, Error> {
    let prec = fracosc_precision::digits_to_bits(dd, 16) + 16;
    let n = sm.n;
    let nk = exps.len();
    let ng = nk + forces.len();
    let ts: Vec<Float> = tpos.iter().map(|t| Float::with_val(prec, t)).collect();
    let fterms: Vec<cut::ForceTerm> = forces.iter().map(|f| f.term(n, prec)).collect();
    let poles = poles::poles(sm, zeros64, prec)?;
    // pole part: per zero and kernel A = s^d R
    let alpha = Float::with_val(prec, &sm.alpha);
    let coef: Vec<Vec<Vec<Complex>>> = poles
        .iter()
        .map(|p| {
            exps.iter()
                .map(|e| {
                    let sd = match e {
                        Exponent::Int(d) => {
                            let mut x = Complex::with_val(prec, 1u32);
                            for _ in 0..*d {
                                x *= &p.s;
                            }
                            x
                        }
                        Exponent::Frac(s) => {
                            let d = Float::with_val(prec, &alpha - *s);
                            Complex::with_val(prec, Complex::with_val(prec, &p.z * &d).exp_ref())
                        }
                    };
                    p.res
                        .iter()
                        .map(|r| Complex::with_val(prec, r * &sd))
                        .collect()
                })
                .collect()
        })
        .collect();
    // per zero, per force: (μ, W b) for s and (unless real) its conjugate
    let fcoef: Vec<Vec<Vec<Weighted>>> = poles
        .iter()
        .map(|p| {
            fterms
                .iter()
                .map(|(_, b)| {
                    let rb = cmat::mat_vec(&p.res, b, prec);
                    let mut v = vec![(p.s.clone(), rb)];
                    if !p.real {
                        let rc: Vec<Complex> = p.res.iter().map(|x| x.clone().conj()).collect();
                        v.push((p.s.clone().conj(), cmat::mat_vec(&rc, b, prec)));
                    }
                    v
                })
                .collect()
        })
        .collect();
    let mut pole_part: Vec<(Vec<Vec<Float>>, Vec<f64>)> = ts
        .par_iter()
        .map(|t| {
            let mut out = vec![vec![Float::with_val(prec, 0u32); n * n]; nk];
            let mut abs = vec![0.0f64; ng];
            for (p, cs) in poles.iter().zip(&coef) {
                let e = Complex::with_val(prec, Complex::with_val(prec, &p.s * t).exp_ref());
                for (kk, c) in cs.iter().enumerate() {
                    for (q, cq) in c.iter().enumerate() {
                        let mut v = Float::with_val(prec, Complex::with_val(prec, cq * &e).real());
                        if !p.real {
                            v *= 2u32;
                        }
                        abs[kk] = abs[kk].max(v.to_f64().abs());
                        out[kk][q] += v;
                    }
                }
            }
            for (j, (lam, _)) in fterms.iter().enumerate() {
                let elt = Complex::with_val(prec, Complex::with_val(prec, lam * t).exp_ref());
                let mut acc = vec![Complex::with_val(prec, 0u32); n];
                for fc in &fcoef {
                    for (mu, wb) in &fc[j] {
                        let emt =
                            Complex::with_val(prec, Complex::with_val(prec, mu * t).exp_ref());
                        let ee = cut::e_fn(mu, &emt, lam, &elt, t, prec);
                        for (a, w) in acc.iter_mut().zip(wb) {
                            let term = Complex::with_val(prec, w * &ee);
                            let m = term.real().to_f64().abs().max(term.imag().to_f64().abs());
                            abs[nk + j] = abs[nk + j].max(m);
                            *a += term;
                        }
                    }
                }
                out.push(cut::split(acc));
            }
            (out, abs)
        })
        .collect();
    // K⁻¹ and σ (the inverse of the smallest zero's modulus) for the fractional kernels'
    // leading term, taken out of the node matrices and added back here in closed form
    let kinv: Vec<Float> = {
        let a: Vec<Complex> = sm.k.iter().map(|x| Complex::with_val(prec, x)).collect();
        let lu = cmat::Lu::new(a, n, prec);
        let mut inv = cmat::identity(n, prec);
        lu.solve(&mut inv, n);
        (0..n * n)
            .map(|q| {
                let (i, j) = (q / n, q % n);
                Float::with_val(prec, inv[i * n + j].real() + inv[j * n + i].real()) / 2u32
            })
            .collect()
    };
    let sigma = {
        let s = zeros64
            .iter()
            .map(|z| (-z.re).exp())
            .fold(f64::NEG_INFINITY, f64::max);
        Float::with_val(prec, if s.is_finite() && s > 0.0 { s } else { 1.0 })
    };
    let kinv_max = kinv.iter().fold(0.0f64, |a, x| a.max(x.to_f64().abs()));
    for (it, t) in ts.iter().enumerate().filter(|_| cut) {
        for (kk, e) in exps.iter().enumerate() {
            if let Exponent::Frac(sh) = e {
                let d = Float::with_val(prec, &alpha - *sh);
                let lt = cut::leading_term(&d, &sigma, t, prec);
                let (vals, abs) = &mut pole_part[it];
                abs[kk] = abs[kk].max(lt.to_f64().abs() * kinv_max);
                for (v, ki) in vals[kk].iter_mut().zip(&kinv) {
                    *v += Float::with_val(prec, &lt * ki);
                }
            }
        }
    }
    let finish = |cut_vals: Option<(&cut::Sums, &Float)>| -> (Vec<Vec<Vec<Float>>>, Vec<Vec<f64>>) {
        let mut values = vec![Vec::with_capacity(ts.len()); ng];
        let mut abs = vec![Vec::with_capacity(ts.len()); ng];
        for (it, (pp, pa)) in pole_part.iter().enumerate() {
            for g in 0..ng {
                let mut v = pp[g].clone();
                let mut a = pa[g];
                if let Some((s, hh)) = cut_vals {
                    for (vi, si) in v.iter_mut().zip(&s[it].0[g]) {
                        *vi += Float::with_val(prec, si * hh);
                    }
                    a += s[it].1[g] * hh.to_f64();
                }
                values[g].push(v);
                abs[g].push(a);
            }
        }
        (values, abs)
    };
    let zeros: Vec<Complex> = poles.iter().map(|p| p.s.clone()).collect();
    if !cut || ts.is_empty() {
        let (values, abs) = finish(None);
        return Ok(Pass {
            values,
            abs,
            zeros,
            nodes: 0,
            h: 0.0,
            prec,
        });
    }
    let tr = cut::Trig::new(sm, exps, prec, kinv, sigma);
    let x0 = Float::with_val(prec, pl.x_lo);
    let range = pl.x_hi - pl.x_lo;
    let mut step = 2.0 * h;
    let count0 = (range / step).floor() as usize + 1;
    let (mut coarse, mut nodes) = cut::sums(
        sm,
        exps,
        &fterms,
        &tr,
        &ts,
        &x0,
        &Float::with_val(prec, step),
        count0,
    )?;
    let tol = 10f64.powf(-f64::from(digits) - 2.0);
    loop {
        let half = step / 2.0;
        let count = ((range - half) / step).floor() as usize + 1;
        if nodes + count > MAX_NODES {
            return Err(Error::NotConverged {
                what: "the branch-cut rule at high precision",
                detail: format!(
                    "{nodes} nodes did not settle (more than {MAX_NODES} needed; the rule's range in ln r grows like the digits over the integrand's small-r exponent, small for alpha near 0): ask for fewer digits, or --digits 15 or fewer for the f64 route"
                ),
            });
        }
        let xm = Float::with_val(prec, &x0 + half);
        let (mid, m) = cut::sums(
            sm,
            exps,
            &fterms,
            &tr,
            &ts,
            &xm,
            &Float::with_val(prec, step),
            count,
        )?;
        nodes += m;
        let mut fine = coarse.clone();
        for (f, md) in fine.iter_mut().zip(&mid) {
            for (fk, mk) in f.0.iter_mut().zip(&md.0) {
                for (a, b) in fk.iter_mut().zip(mk) {
                    *a += b;
                }
            }
            for (a, b) in f.1.iter_mut().zip(&md.1) {
                *a += b;
            }
        }
        let hs = Float::with_val(prec, step);
        let hf = Float::with_val(prec, half);
        let (v2, _) = finish(Some((&coarse, &hs)));
        let (v1, abs) = finish(Some((&fine, &hf)));
        let mut ok = true;
        // settled: below the target, or at the rounding level of the sums (then the
        // caller's rounding check raises the precision)
        let floor = 2f64.powf(-f64::from(prec) + 10.0);
        for g in 0..ng {
            for ((a, b), ab) in v1[g].iter().zip(&v2[g]).zip(&abs[g]) {
                let scale = max_abs(a);
                let diff = a.iter().zip(b).fold(0.0f64, |m, (x, y)| {
                    m.max(Float::with_val(prec, x - y).to_f64().abs())
                });
                if diff > (tol * scale).max(floor * ab) {
                    ok = false;
                }
            }
        }
        if ok {
            return Ok(Pass {
                values: v1,
                abs,
                zeros,
                nodes,
                h: half,
                prec,
            });
        }
        coarse = fine;
        step = half;
    }
}

/// `kernel(0)`: `G(0) = H(0) = H₂(0) = 0`, `G'(0) = M⁻¹`, `G''(0)` (without δ) is 0 for
/// `α < 1`, `−M⁻¹CM⁻¹` for `α = 1` and infinite for `α > 1`.
fn at_zero(sm: &SystemMp, kernel: MatrixKernel, prec: u32) -> Result<Vec<Float>, Error> {
    let n = sm.n;
    let minv = || {
        let a: Vec<Complex> = sm.m.iter().map(|x| Complex::with_val(prec, x)).collect();
        let lu = cmat::Lu::new(a, n, prec);
        let mut inv = cmat::identity(n, prec);
        lu.solve(&mut inv, n);
        inv.into_iter()
            .map(|z| Float::with_val(prec, z.real()))
            .collect::<Vec<_>>()
    };
    match kernel {
        MatrixKernel::DG => Ok(minv()),
        MatrixKernel::D2G if sm.alpha > 1u32 => Err(Error::Overflow {
            quantity: "G'' (infinite at t = 0 for 1 < alpha < 2)",
            t: 0.0,
        }),
        MatrixKernel::D2G if sm.alpha == 1u32 => {
            let mi = minv();
            let mul = |a: &[Float], b: &[Float]| -> Vec<Float> {
                (0..n * n)
                    .map(|q| {
                        let (i, j) = (q / n, q % n);
                        let mut s = Float::with_val(prec, 0u32);
                        for l in 0..n {
                            s += Float::with_val(prec, &a[i * n + l] * &b[l * n + j]);
                        }
                        s
                    })
                    .collect()
            };
            let c: Vec<Float> = sm.c.iter().map(|x| Float::with_val(prec, x)).collect();
            Ok(mul(&mul(&mi, &c), &mi).into_iter().map(|x| -x).collect())
        }
        _ => Ok(vec![Float::with_val(prec, 0u32); n * n]),
    }
}

/// Both evaluations of the kernels at the times `t` (unverified; see [`verify`]).
pub(crate) fn evaluate(
    sm: &SystemMp,
    t: &[Float],
    kernels: &[MatrixKernel],
    forces: &[ForceMp],
    digits: u32,
) -> Result<Evaluated, Error> {
    check(sm, t, digits)?;
    if let Some(f) = forces.iter().find(|f| f.dof() >= sm.n) {
        return Err(Error::Size {
            what: "force",
            expected: sm.n,
            got: f.dof() + 1,
        });
    }
    let forced = !forces.is_empty();
    let alpha = sm.sys.alpha();
    if kernels.contains(&MatrixKernel::CaputoH2) && alpha <= 1.0 {
        return Err(Error::MethodNotApplicable {
            method: "matrix",
            reason: "the Caputo kernel H2 = L^-1[s^(alpha-2) P^-1] exists for 1 < alpha < 2 only"
                .into(),
        });
    }
    let exps: Vec<Exponent> = kernels.iter().map(|k| exponent(*k)).collect();
    let modes = Modes::new(&sm.sys)?;
    let Zeros { z, count } = zeros::find(&sm.sys, &modes)?;
    let tf: Vec<f64> = t.iter().map(Float::to_f64).collect();
    let pos: Vec<usize> = (0..t.len()).filter(|&i| !t[i].is_zero()).collect();
    let tpos: Vec<Float> = pos.iter().map(|&i| t[i].clone()).collect();
    let t_pos = pos.iter().map(|&i| tf[i]).fold(f64::INFINITY, f64::min);
    let t_max = tf.iter().copied().fold(0.0, f64::max);
    let cut = alpha != 1.0 && !pos.is_empty();
    let n = sm.n;
    // the first working precision: cancellation of poles against the cut at small s t
    let smax = z.iter().map(|w| w.re.exp()).fold(0.0f64, f64::max);
    let lost = if t_pos.is_finite() && smax > 0.0 {
        (1.0 / (t_pos * smax)).log10().max(0.0)
    } else {
        0.0
    };
    let mut extra = 8.0 + lost;
    let estimate = |d: f64| -> Result<f64, Error> {
        let dd = d + extra;
        let nodes = if cut {
            let p = plan(alpha, &z, &exps, t_pos, t_max, dd + 10.0, forced)?;
            (p.x_hi - p.x_lo) / p.h
        } else {
            0.0
        };
        let bits = f64::from(fracosc_precision::digits_to_bits(dd, 32));
        Ok(work(
            n,
            exps.len() + forces.len(),
            pos.len(),
            nodes,
            bits,
            z.len(),
        ))
    };
    let est = estimate(f64::from(digits))?;
    if est > MP_WORK_BUDGET {
        let (mut lo, mut hi) = (0u32, digits);
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            if estimate(f64::from(mid))? <= MP_WORK_BUDGET {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return Err(Error::TooExpensive {
            digits,
            estimate: est,
            budget: MP_WORK_BUDGET,
            max_digits: lo,
        });
    }
    // first evaluation, its working precision raised until its rounding is below the target
    let mut a = None;
    for _ in 0..4 {
        let dd = f64::from(digits) + extra;
        let pl = plan(alpha, &z, &exps, t_pos, t_max, dd, forced)?;
        let p = pass(sm, &tpos, &exps, forces, &z, dd, pl.h, &pl, digits, cut)?;
        let mut short = 0.0f64;
        for kk in 0..p.values.len() {
            for (v, ab) in p.values[kk].iter().zip(&p.abs[kk]) {
                let scale = max_abs(v);
                let round = ab * 2f64.powf(-f64::from(p.prec) + 12.0);
                if round > 10f64.powf(-f64::from(digits) - 3.0) * scale {
                    short =
                        short.max((round / (10f64.powf(-f64::from(digits) - 3.0) * scale)).log10());
                }
            }
        }
        if short == 0.0 {
            a = Some((p, dd));
            break;
        }
        extra += if short.is_finite() { short + 2.0 } else { 20.0 };
        if extra > 200.0 {
            break;
        }
    }
    let Some((a, dd)) = a else {
        return Err(Error::NotConverged {
            what: "the arbitrary-precision matrix Green's function",
            detail: "the sums cancel beyond 200 extra digits".into(),
        });
    };
    // second, independent evaluation: 10 more digits, the next finer rule
    let dd_b = dd + 10.0;
    let pl_b = plan(alpha, &z, &exps, t_pos, t_max, dd_b, forced)?;
    let h_b = if cut { a.h / 2.0 } else { 0.0 };
    let b = pass(
        sm,
        &tpos,
        &exps,
        forces,
        &z,
        dd_b,
        h_b.min(pl_b.h),
        &pl_b,
        digits,
        cut,
    )?;
    let assemble = |p: &Pass| -> Result<Vec<Vec<Vec<Float>>>, Error> {
        let mut values = Vec::with_capacity(exps.len());
        for (kk, group) in p.values.iter().enumerate() {
            let mut col = Vec::with_capacity(t.len());
            let mut next = group.iter();
            for ti in t {
                if ti.is_zero() {
                    col.push(match kernels.get(kk) {
                        Some(&kernel) => at_zero(sm, kernel, p.prec)?,
                        // G∗F(0) = 0 (Re and Im)
                        None => vec![Float::with_val(p.prec, 0u32); 2 * sm.n],
                    });
                } else {
                    col.push(next.next().cloned().unwrap_or_default());
                }
            }
            values.push(col);
        }
        Ok(values)
    };
    let first = assemble(&a)?;
    let values = assemble(&b)?;
    Ok(Evaluated {
        first,
        kernels: KernelsMp {
            values,
            zeros: b.zeros,
            zero_count: count,
            cut_nodes: b.nodes,
            working_bits: b.prec,
            agreement: 0.0,
            work_estimate: est,
        },
        digits_first: dd,
        digits_second: dd_b,
    })
}

/// Both evaluations of [`evaluate`].
pub(crate) struct Evaluated {
    /// `[kernel][time][n²]` of the first evaluation.
    pub(crate) first: Vec<Vec<Vec<Float>>>,
    /// The second evaluation (returned when the two agree).
    pub(crate) kernels: KernelsMp,
    pub(crate) digits_first: f64,
    pub(crate) digits_second: f64,
}

/// Checks that two evaluations agree: `a[g][time]` and `b[g][time]` are vectors whose
/// largest entries must agree to `10^{−digits}` of `max |b[g][time]|`; returns the largest
/// relative difference. `label(g)` names group `g` in the message.
pub(crate) fn verify(
    a: &[Vec<Vec<Float>>],
    b: &[Vec<Vec<Float>>],
    t: &[Float],
    digits: u32,
    ev: &Evaluated,
    label: &dyn Fn(usize) -> String,
) -> Result<f64, Error> {
    let tol = 10f64.powf(-f64::from(digits));
    let mut agreement = 0.0f64;
    for (g, (ga, gb)) in a.iter().zip(b).enumerate() {
        for (it, (va, vb)) in ga.iter().zip(gb).enumerate() {
            let scale = max_abs(vb);
            let diff = va.iter().zip(vb).fold(0.0f64, |m, (x, y)| {
                m.max(
                    Float::with_val(x.prec().max(y.prec()), x - y)
                        .to_f64()
                        .abs(),
                )
            });
            let rel = if scale > 0.0 {
                diff / scale
            } else if diff == 0.0 {
                0.0
            } else {
                f64::INFINITY
            };
            if rel.is_nan() || rel > tol {
                return Err(Error::NotConverged {
                    what: "the arbitrary-precision matrix route",
                    detail: format!(
                        "two evaluations ({:.0} and {:.0} working digits) differ by {rel:.1e} of max|{}| at t = {}, more than 1e-{digits}",
                        ev.digits_first,
                        ev.digits_second,
                        label(g),
                        t[it].to_f64()
                    ),
                });
            }
            agreement = agreement.max(rel);
        }
    }
    Ok(agreement)
}

/// The kernels at the times `t`, each entry verified to `digits` significant digits of the
/// kernel's largest entry at that time.
///
/// # Errors
/// [`Error::TooManyDofMp`] for `n >` [`MAX_MP_DOF`]; [`Error::Digits`] outside
/// `1..=`[`MAX_MP_DIGITS`]; [`Error::Time`] for a negative or non-finite time;
/// [`Error::MethodNotApplicable`] for a singular K or `H₂` with `α ≤ 1`;
/// [`Error::TooExpensive`] when the estimated work exceeds [`MP_WORK_BUDGET`] (before
/// computing); [`Error::NotCertified`] from the f64 zero search or a zero that does not refine;
/// [`Error::NotConverged`] when the cut rule does not settle or the two evaluations disagree;
/// [`Error::Overflow`] for `G''(0)` with `α > 1`.
///
/// # Accuracy
/// `max_entries |value − exact| ≤ 10^{−D} · max_entries |kernel(t)|` at every time, checked by
/// the second evaluation (see the module documentation); against mpmath
/// (tests/data/matrix_green.json, ~25 digits) within 1e-20 at 20 digits.
///
/// # Examples
/// ```
/// use fracosc_mdof::{MatrixKernel, System, mp};
/// let s = System::new(0.5, &[vec![1.0]], &[vec![0.1]], &[vec![4.0]])?;
/// let sm = mp::SystemMp::from_system(&s);
/// let e = mp::kernels(&sm, &[rug::Float::with_val(53, 1.0)], &[MatrixKernel::G], 0);
/// assert!(matches!(e, Err(fracosc_mdof::Error::Digits { .. })));
/// # Ok::<(), fracosc_mdof::Error>(())
/// ```
pub fn kernels(
    sm: &SystemMp,
    t: &[Float],
    kernels: &[MatrixKernel],
    digits: u32,
) -> Result<KernelsMp, Error> {
    let ev = evaluate(sm, t, kernels, &[], digits)?;
    let agreement = verify(&ev.first, &ev.kernels.values, t, digits, &ev, &|g| {
        format!("{:?}", kernels[g])
    })?;
    let mut out = ev.kernels;
    out.agreement = agreement;
    Ok(out)
}
