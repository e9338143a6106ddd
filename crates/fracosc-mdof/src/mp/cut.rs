//! The branch-cut part `(1/π) ∫ e^{−rt} Im[(r e^{−iπ})^d P(r e^{−iπ})⁻¹] dr` by the
//! trapezoidal rule in `x = ln r` at the working precision. Each node's matrix is
//! independent of `t`: it is computed once (nodes in parallel, collected in order) and its
//! contribution summed for every time; the nodes are not kept.

use super::cmat::{Lu, combine, identity};
use super::{Exponent, SystemMp};
use crate::Error;
use rayon::prelude::*;
use rug::{Complex, Float};

/// The t-independent constants of the node matrices.
pub(super) struct Trig {
    prec: u32,
    alpha: Float,
    /// `cos απ`, `sin απ`.
    cos_ap: Float,
    sin_ap: Float,
    pi: Float,
    /// per kernel: `cos πd`, `sin πd` (fractional d) or nothing.
    phase: Vec<Option<(Float, Float, Float)>>,
    /// `K⁻¹` (row-major, symmetrised): the fractional kernels' leading small-`r` term
    /// `s^d K⁻¹ e^{−σr}(1 + σr)` is taken out of their node matrices (and added back in
    /// closed form by the caller, [`leading_term`])
    kinv: Vec<Float>,
    /// the damping scale `σ` of that term
    sigma: Float,
}

impl Trig {
    pub(super) fn new(
        sm: &SystemMp,
        exps: &[Exponent],
        prec: u32,
        kinv: Vec<Float>,
        sigma: Float,
    ) -> Trig {
        let alpha = Float::with_val(prec, &sm.alpha);
        let cos_ap = Float::with_val(prec, alpha.cos_pi_ref());
        let sin_ap = Float::with_val(prec, alpha.sin_pi_ref());
        let phase = exps
            .iter()
            .map(|e| match e {
                Exponent::Int(_) => None,
                Exponent::Frac(shift) => {
                    let d = Float::with_val(prec, &alpha - *shift);
                    Some((
                        Float::with_val(prec, d.cos_pi_ref()),
                        Float::with_val(prec, d.sin_pi_ref()),
                        d,
                    ))
                }
            })
            .collect();
        Trig {
            prec,
            alpha,
            cos_ap,
            sin_ap,
            pi: Float::with_val(prec, rug::float::Constant::Pi),
            phase,
            kinv,
            sigma,
        }
    }
}

/// One node: `r` and, per kernel, the real matrix `(r/π) Im[(r e^{−iπ})^d P(r e^{−iπ})⁻¹]`
/// (row-major, symmetrised).
struct Node {
    r: Float,
    w: Vec<Vec<Float>>,
    /// per kernel: `max |W|` (f64, for the rounding estimate)
    wmax: Vec<f64>,
    /// per force: `W_G b` (the G weight times the force vector)
    wb: Vec<Vec<Complex>>,
}

/// A force term `Re[b e^{λt}]`: `λ` and the vector `b`.
pub(super) type ForceTerm = (Complex, Vec<Complex>);

/// `E(μ, λ, t) = ∫_0^t e^{μ(t−τ)} e^{λτ} dτ = (e^{μt} − e^{λt})/(μ − λ)` (a series where
/// `|(μ − λ)t| < 1/2`), given `e^{μt}` and `e^{λt}`.
pub(super) fn e_fn(
    mu: &Complex,
    emt: &Complex,
    lam: &Complex,
    elt: &Complex,
    t: &Float,
    prec: u32,
) -> Complex {
    let dm = Complex::with_val(prec, mu - lam);
    let delta = Complex::with_val(prec, &dm * t);
    let size = fracosc_precision::log2_abs_complex(&delta);
    if size < -1.0 {
        // t e^{λt} Σ δ^k/(k+1)!
        let mut sum = Complex::with_val(prec, 1u32);
        let mut term = Complex::with_val(prec, 1u32);
        for k in 1..10_000u32 {
            term *= &delta;
            term /= k + 1;
            sum += &term;
            if fracosc_precision::log2_abs_complex(&term) < -f64::from(prec) - 4.0 {
                break;
            }
        }
        sum * elt * t
    } else {
        Complex::with_val(prec, emt - elt) / dm
    }
}

fn node(
    sm: &SystemMp,
    x: &Float,
    exps: &[Exponent],
    forces: &[ForceTerm],
    tr: &Trig,
) -> Result<Node, Error> {
    let prec = tr.prec;
    let n = sm.n;
    let r = Float::with_val(prec, x.exp_ref());
    let ra = Float::with_val(prec, Float::with_val(prec, x * &tr.alpha).exp_ref());
    let r2 = Complex::with_val(prec, (Float::with_val(prec, r.square_ref()), 0u32));
    let b = Complex::with_val(
        prec,
        (
            Float::with_val(prec, &ra * &tr.cos_ap),
            -Float::with_val(prec, &ra * &tr.sin_ap),
        ),
    );
    let lu = Lu::new(combine(prec, &sm.m, &sm.c, &sm.k, &r2, &b), n, prec);
    if lu.singular {
        return Err(Error::NotConverged {
            what: "the branch-cut rule",
            detail: "P(r e^{-i pi}) is singular to working precision at a node".into(),
        });
    }
    let mut inv = identity(n, prec);
    lu.solve(&mut inv, n);
    let rp = Float::with_val(prec, &r / &tr.pi);
    // e^{−σr}(1 + σr) = 1 + O(r²), the damping of the subtracted leading term
    let damp = {
        let sr = Float::with_val(prec, &tr.sigma * &r);
        let e = Float::with_val(prec, (-Float::with_val(prec, &sr)).exp_ref());
        e * (sr + 1u32)
    };
    // per kernel: the values less the leading term, and the largest value before (the
    // rounding is relative to it)
    let mut wmax = Vec::with_capacity(exps.len());
    let w = exps
        .iter()
        .zip(&tr.phase)
        .map(|(e, ph)| {
            let (f, cd, sd) = match (e, ph) {
                (Exponent::Int(d), _) => {
                    let mut f = rp.clone();
                    for _ in 0..*d {
                        f *= &r;
                        f = -f;
                    }
                    (f, None, None)
                }
                (Exponent::Frac(_), Some((c, s, d))) => {
                    let rd = Float::with_val(prec, Float::with_val(prec, x * d).exp_ref());
                    (Float::with_val(prec, &rp * &rd), Some(c), Some(s))
                }
                (Exponent::Frac(_), None) => unreachable!("a fractional exponent has its phase"),
            };
            let mut big = 0.0f64;
            let row = (0..n * n)
                .map(|q| {
                    let (i, j) = (q / n, q % n);
                    let im =
                        Float::with_val(prec, inv[i * n + j].imag() + inv[j * n + i].imag()) / 2u32;
                    match (cd, sd) {
                        (Some(c), Some(s)) => {
                            let re = Float::with_val(
                                prec,
                                inv[i * n + j].real() + inv[j * n + i].real(),
                            ) / 2u32;
                            let imc = Float::with_val(prec, &im * c);
                            let full = Float::with_val(prec, &imc - Float::with_val(prec, &re * s));
                            big = big.max(Float::with_val(prec, &full * &f).to_f64().abs());
                            let lead = Float::with_val(prec, &tr.kinv[q] * &damp);
                            (imc - Float::with_val(prec, Float::with_val(prec, &re - &lead) * s))
                                * &f
                        }
                        _ => {
                            let v = im * &f;
                            big = big.max(v.to_f64().abs());
                            v
                        }
                    }
                })
                .collect();
            wmax.push(big);
            row
        })
        .collect::<Vec<Vec<Float>>>();
    // the G weight (r/π) Im P⁻¹ for the forces
    let wb = forces
        .iter()
        .map(|(_, b)| {
            (0..n)
                .map(|i| {
                    let mut acc = Complex::with_val(prec, 0u32);
                    for j in 0..n {
                        let im =
                            Float::with_val(prec, inv[i * n + j].imag() + inv[j * n + i].imag())
                                / 2u32
                                * &rp;
                        acc += Complex::with_val(prec, &b[j] * &im);
                    }
                    acc
                })
                .collect()
        })
        .collect();
    Ok(Node { r, w, wmax, wb })
}

/// The closed form of the leading term taken out of a fractional kernel's node matrices:
/// `(1/π) ∫_0^∞ e^{−rt} (−sin πd) r^d e^{−σr}(1 + σr) dr = −(sin πd/π) [Γ(d+1) (t+σ)^{−d−1}
/// + σ Γ(d+2) (t+σ)^{−d−2}]` (times `K⁻¹`), `d > −1`.
pub(super) fn leading_term(d: &Float, sigma: &Float, t: &Float, prec: u32) -> Float {
    let ts = Float::with_val(prec, t + sigma);
    let d1 = Float::with_val(prec, d + 1u32);
    let d2 = Float::with_val(prec, d + 2u32);
    let g1 = Float::with_val(prec, d1.gamma_ref());
    let g2 = Float::with_val(prec, d2.gamma_ref());
    let p1 = Float::with_val(prec, rug::ops::Pow::pow(&ts, &Float::with_val(prec, -&d1)));
    let p2 = Float::with_val(prec, rug::ops::Pow::pow(&ts, &Float::with_val(prec, -&d2)));
    let sum = g1 * p1 + Float::with_val(prec, sigma * &g2) * p2;
    let pi = Float::with_val(prec, rug::float::Constant::Pi);
    -(sum * Float::with_val(prec, d.sin_pi_ref()) / pi)
}

/// `Re` then `Im` of a complex vector (one group: checked against its largest entry).
pub(super) fn split(a: Vec<Complex>) -> Vec<Float> {
    let (mut re, im): (Vec<Float>, Vec<Float>) = a.into_iter().map(Complex::into_real_imag).unzip();
    re.extend(im);
    re
}

/// Per time: per group (the kernels' `n²` entries, then each force's `Re` and `Im` of its
/// `n`-vector, `2n` entries) the sum `Σ_nodes e^{−r t} W` (resp. `Σ W_G b E(−r, λ, t)`), and per group the
/// largest sum of absolute terms (f64).
pub(super) type Sums = Vec<(Vec<Vec<Float>>, Vec<f64>)>;

/// The nodes `x = x0 + j·step`, `j = 0, 1, …, count − 1`, summed at every time.
#[allow(clippy::too_many_arguments)]
pub(super) fn sums(
    sm: &SystemMp,
    exps: &[Exponent],
    forces: &[ForceTerm],
    tr: &Trig,
    ts: &[Float],
    x0: &Float,
    step: &Float,
    count: usize,
) -> Result<(Sums, usize), Error> {
    let prec = tr.prec;
    let n = sm.n;
    let nodes: Vec<Node> = (0..count)
        .into_par_iter()
        .map(|j| {
            let x = Float::with_val(prec, step * j as u64) + x0;
            node(sm, &x, exps, forces, tr)
        })
        .collect::<Result<_, _>>()?;
    let nk = exps.len();
    // nodes with r t_max ≤ 1/4 (the small-r tail, most of the nodes) through the
    // t-independent moments M_k = Σ W r^k: Σ e^{−rt} W = Σ_k (−t)^k/k! M_k (kernels only;
    // worth it when there are more times than moments)
    let t_max = ts.iter().fold(0.0f64, |m, t| m.max(t.to_f64()));
    let r_small = 0.25 / t_max;
    let mut kmax = 1usize;
    {
        // (1/4)^K / K! below 2^{−prec−10}
        let mut l = 0.0f64;
        while l > -(f64::from(prec) + 10.0) {
            kmax += 1;
            l += (0.25f64 / kmax as f64).log2();
        }
    }
    let n_small = if forces.is_empty() && ts.len() * (20 + n * n * nk) > kmax * n * n * nk {
        nodes
            .iter()
            .take_while(|nd| nd.r.to_f64() <= r_small)
            .count()
    } else {
        0
    };
    // per kernel, per k: n² entries; chunks of 64 nodes summed in order (deterministic)
    let moments: Option<Vec<Vec<Vec<Float>>>> = (n_small > 0).then(|| {
        let zero = || -> Vec<Vec<Vec<Float>>> {
            (0..nk)
                .map(|_| vec![vec![Float::with_val(prec, 0u32); n * n]; kmax + 1])
                .collect()
        };
        let parts: Vec<Vec<Vec<Vec<Float>>>> = nodes[..n_small]
            .par_chunks(64)
            .map(|chunk| {
                let mut m = zero();
                for nd in chunk {
                    for (mk, w) in m.iter_mut().zip(&nd.w) {
                        let mut p = Float::with_val(prec, 1u32);
                        for mkk in mk.iter_mut() {
                            for (a, wi) in mkk.iter_mut().zip(w) {
                                *a += wi * &p;
                            }
                            p *= &nd.r;
                        }
                    }
                }
                m
            })
            .collect();
        let mut total = zero();
        for part in parts {
            for (tk, pk) in total.iter_mut().zip(part) {
                for (tkk, pkk) in tk.iter_mut().zip(pk) {
                    for (a, b) in tkk.iter_mut().zip(pkk) {
                        *a += b;
                    }
                }
            }
        }
        total
    });
    let moment_max: Vec<Vec<f64>> = moments
        .as_ref()
        .map(|m| {
            m.iter()
                .map(|mk| {
                    mk.iter()
                        .map(|v| v.iter().fold(0.0f64, |a, x| a.max(x.to_f64().abs())))
                        .collect()
                })
                .collect()
        })
        .unwrap_or_default();
    let out: Sums = ts
        .par_iter()
        .map(|t| {
            let mut acc: Vec<Vec<Float>> = exps
                .iter()
                .map(|_| vec![Float::with_val(prec, 0u32); n * n])
                .collect();
            let mut abs = vec![0.0f64; nk + forces.len()];
            if let Some(m) = &moments {
                let mut c = Float::with_val(prec, 1u32);
                for k in 0..=kmax {
                    if k > 0 {
                        c *= t;
                        c /= k as u32;
                        c = -c;
                    }
                    let cf = c.to_f64().abs();
                    for (kk, a) in acc.iter_mut().enumerate() {
                        for (ai, mi) in a.iter_mut().zip(&m[kk][k]) {
                            *ai += mi * &c;
                        }
                        abs[kk] += cf * moment_max[kk][k];
                    }
                }
            }
            let mut accf: Vec<Vec<Complex>> = forces
                .iter()
                .map(|_| vec![Complex::with_val(prec, 0u32); n])
                .collect();
            let elt: Vec<Complex> = forces
                .iter()
                .map(|(l, _)| Complex::with_val(prec, Complex::with_val(prec, l * t).exp_ref()))
                .collect();
            for nd in &nodes[n_small..] {
                let e = (-Float::with_val(prec, &nd.r * t)).exp();
                for (kk, (a, w)) in acc.iter_mut().zip(&nd.w).enumerate() {
                    if e.is_zero() {
                        break;
                    }
                    for (ai, wi) in a.iter_mut().zip(w) {
                        *ai += wi * &e;
                    }
                    abs[kk] += nd.wmax[kk] * e.to_f64();
                }
                if !forces.is_empty() {
                    let mu = Complex::with_val(prec, (-nd.r.clone(), 0u32));
                    let emt = Complex::with_val(prec, (&e, 0u32));
                    for (j, ((lam, _), wb)) in forces.iter().zip(&nd.wb).enumerate() {
                        let ee = e_fn(&mu, &emt, lam, &elt[j], t, prec);
                        let mut big = 0.0f64;
                        for (a, w) in accf[j].iter_mut().zip(wb) {
                            let term = Complex::with_val(prec, w * &ee);
                            big =
                                big.max(term.real().to_f64().abs().max(term.imag().to_f64().abs()));
                            *a += term;
                        }
                        abs[nk + j] += big;
                    }
                }
            }
            for a in accf {
                acc.push(split(a));
            }
            (acc, abs)
        })
        .collect();
    Ok((out, nodes.len()))
}
