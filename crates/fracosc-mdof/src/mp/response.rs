//! Responses to `D` digits from the verified kernels. Free vibration: Riemann–Liouville
//! `y = G' M y0 + G M y1`, `ẏ = G'' M y0 + G' M y1`; Caputo
//! `y = G' M y0 + H C y0 + G M y1 (+ H₂ C y1 for α > 1)`,
//! `ẏ = −G K y0 + G' M y1 (+ H C y1 for α > 1)`; forces `F = Re[b e^{λt}]` (harmonic,
//! exponential) in closed form, `G∗F = Re Σ_μ W_μ b E(μ, λ, t)` over the poles and cut nodes,
//! `G'∗F = Re[λ Σ W b E + G(t) b]` (docs/theory.md, "Responses").

use super::{ForceMp, SystemMp, check, evaluate, verify};
use crate::{Error, MatrixKernel};
use fracosc_response::Derivative;
use rug::Float;

/// `y(t)` and `ẏ(t)` to `D` digits.
#[derive(Debug, Clone)]
pub struct ResponseMp {
    /// `y[dof][time]`.
    pub y: Vec<Vec<Float>>,
    /// `ẏ[dof][time]`.
    pub ydot: Vec<Vec<Float>>,
    /// The largest difference of the two evaluations, relative to `max_i |y_i(t)|` (and
    /// `max_i |ẏ_i(t)|`) at each time (`≤ 10^{−D}`).
    pub agreement: f64,
    /// Working precision of the returned values, bits.
    pub working_bits: u32,
}

/// `A v` for a row-major real `A` (exact products at `prec` bits).
fn mat_vec(a: &[Float], v: &[Float], prec: u32) -> Vec<Float> {
    let n = v.len();
    (0..n)
        .map(|i| {
            let mut s = Float::with_val(prec, 0u32);
            for j in 0..n {
                s += Float::with_val(prec, &a[i * n + j] * &v[j]);
            }
            s
        })
        .collect()
}

/// The response from `y(0) = y0`, `ẏ(0) = y1` under the closed-form `forces` (at most one
/// per degree of freedom is the model's convention; any number is accepted) at the times
/// `t`, each time's `y` (and `ẏ`) verified to `digits` significant digits of its largest
/// entry.
///
/// # Errors
/// [`Error::Size`] when `y0` or `y1` does not have `n` entries; as [`super::kernels`]
/// otherwise ([`Error::NotConverged`] also when the two evaluations of `y` disagree, e.g.
/// where `y(t)` cancels far below its terms).
///
/// # Accuracy
/// `max_i |y_i − exact| ≤ 10^{−D} max_i |y_i(t)|` at every time (the same for `ẏ`), checked by
/// two evaluations; against mpmath (tests/data/matrix_green.json) within 1e-20 at 20 digits.
///
/// # Examples
/// ```
/// use fracosc_mdof::{System, mp};
/// use fracosc_response::Derivative;
/// use rug::Float;
/// let s = System::new(0.5, &[vec![1.0]], &[vec![0.1]], &[vec![4.0]])?;
/// let sm = mp::SystemMp::from_system(&s);
/// let one = [Float::with_val(53, 1.0)];
/// let r = mp::response(&sm, &one, &[Float::new(53)], Derivative::RiemannLiouville, &[],
///     &[Float::new(53)], 20)?;
/// assert_eq!(r.y[0][0], 1.0); // y(0) = y0
/// # Ok::<(), fracosc_mdof::Error>(())
/// ```
pub fn response(
    sm: &SystemMp,
    y0: &[Float],
    y1: &[Float],
    derivative: Derivative,
    forces: &[ForceMp],
    t: &[Float],
    digits: u32,
) -> Result<ResponseMp, Error> {
    let n = sm.n;
    for (what, v) in [("y0", y0), ("y1", y1)] {
        if v.len() != n {
            return Err(Error::Size {
                what,
                expected: n,
                got: v.len(),
            });
        }
    }
    check(sm, t, digits)?;
    let alpha_gt1 = sm.alpha > 1u32;
    let has_y0 = y0.iter().any(|v| !v.is_zero());
    let has_y1 = y1.iter().any(|v| !v.is_zero());
    let prec = 1024;
    let my0 = mat_vec(&sm.m, y0, prec);
    let my1 = mat_vec(&sm.m, y1, prec);
    let cy0 = mat_vec(&sm.c, y0, prec);
    let cy1 = mat_vec(&sm.c, y1, prec);
    let ky0 = mat_vec(&sm.k, y0, prec);
    // (kernel, vector, negate, 0 for y / 1 for ẏ)
    let mut terms: Vec<(MatrixKernel, Vec<Float>, bool, usize)> = Vec::new();
    match derivative {
        Derivative::Caputo => {
            if has_y0 {
                terms.push((MatrixKernel::DG, my0, false, 0));
                terms.push((MatrixKernel::CaputoH, cy0, false, 0));
                terms.push((MatrixKernel::G, ky0, true, 1));
            }
            if has_y1 {
                terms.push((MatrixKernel::G, my1.clone(), false, 0));
                terms.push((MatrixKernel::DG, my1, false, 1));
                if alpha_gt1 {
                    terms.push((MatrixKernel::CaputoH2, cy1.clone(), false, 0));
                    terms.push((MatrixKernel::CaputoH, cy1, false, 1));
                }
            }
        }
        _ => {
            if has_y0 {
                terms.push((MatrixKernel::DG, my0.clone(), false, 0));
                terms.push((MatrixKernel::D2G, my0, false, 1));
            }
            if has_y1 {
                terms.push((MatrixKernel::G, my1.clone(), false, 0));
                terms.push((MatrixKernel::DG, my1, false, 1));
            }
        }
    }
    terms.retain(|(_, v, _, _)| v.iter().any(|x| !x.is_zero()));
    let zeros = vec![vec![Float::new(53); t.len()]; n];
    if terms.is_empty() && forces.is_empty() {
        return Ok(ResponseMp {
            y: zeros.clone(),
            ydot: zeros,
            agreement: 0.0,
            working_bits: 53,
        });
    }
    let mut kernels: Vec<MatrixKernel> = Vec::new();
    for (k, _, _, _) in &terms {
        if !kernels.contains(k) {
            kernels.push(*k);
        }
    }
    if !forces.is_empty() && !kernels.contains(&MatrixKernel::G) {
        kernels.push(MatrixKernel::G);
    }
    let nk = kernels.len();
    let gi = kernels
        .iter()
        .position(|k| *k == MatrixKernel::G)
        .unwrap_or(0);
    let ev = evaluate(sm, t, &kernels, forces, digits)?;
    let bits = ev.kernels.working_bits;
    let fterms: Vec<_> = forces.iter().map(|f| f.term(n, bits + 64)).collect();
    // [y or ẏ][time][dof]
    let combine = |vals: &[Vec<Vec<Float>>]| -> Vec<Vec<Vec<Float>>> {
        let p = bits + 64;
        let mut out = vec![vec![vec![Float::with_val(p, 0u32); n]; t.len()]; 2];
        for (kernel, v, neg, which) in &terms {
            let kk = kernels.iter().position(|k| k == kernel).unwrap_or(0);
            for (it, m) in vals[kk].iter().enumerate() {
                let mv = mat_vec(m, v, p);
                for (o, x) in out[*which][it].iter_mut().zip(mv) {
                    if *neg {
                        *o -= x;
                    } else {
                        *o += x;
                    }
                }
            }
        }
        // forces: y += Re S, ẏ += Re[λ S + G(t) b]
        for (j, (lam, b)) in fterms.iter().enumerate() {
            let sj = &vals[nk + j];
            for it in 0..t.len() {
                let (re, im) = sj[it].split_at(n);
                let gb: Vec<Float> = (0..n)
                    .map(|i| {
                        let mut s = Float::with_val(p, 0u32);
                        for l in 0..n {
                            s += Float::with_val(p, &vals[gi][it][i * n + l] * b[l].real());
                        }
                        s
                    })
                    .collect();
                for i in 0..n {
                    out[0][it][i] += &re[i];
                    let d = Float::with_val(p, lam.real() * &re[i])
                        - Float::with_val(p, lam.imag() * &im[i])
                        + &gb[i];
                    out[1][it][i] += d;
                }
            }
        }
        out
    };
    let a = combine(&ev.first);
    let b = combine(&ev.kernels.values);
    let agreement = verify(&a, &b, t, digits, &ev, &|g| {
        if g == 0 { "y".into() } else { "ydot".into() }
    })?;
    let to_dof = |x: &[Vec<Float>]| -> Vec<Vec<Float>> {
        (0..n)
            .map(|i| x.iter().map(|row| row[i].clone()).collect())
            .collect()
    };
    Ok(ResponseMp {
        y: to_dof(&b[0]),
        ydot: to_dof(&b[1]),
        agreement,
        working_bits: bits,
    })
}
