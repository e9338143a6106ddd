//! The zeros of `det P` refined at the working precision from the certified f64 zeros, by
//! Newton's method on `ln det P` with the rug LU, and their rank-one residues
//! `u uᵀ / (uᵀ P'(s) u)` (`u` by inverse iteration).

use super::SystemMp;
use super::cmat::{Lu, combine, mat_vec};
use crate::Error;
use num_complex::Complex64;
use rug::{Complex, Float};

/// A zero `s` of `det P` with its residue of `P⁻¹`.
pub(super) struct Pole {
    /// The zero.
    pub(super) s: Complex,
    /// `ln s` (principal branch).
    pub(super) z: Complex,
    /// A real zero (`α = 1` only): its term is counted once, not as `2 Re`.
    pub(super) real: bool,
    /// `R = u uᵀ / (uᵀ P'(s) u)`, row-major.
    pub(super) res: Vec<Complex>,
}

fn abs64(x: &Complex) -> f64 {
    Float::with_val(64, x.abs_ref()).to_f64()
}

/// `P(s)` and `s P'(s) = 2 M s² + α C s^α` at `z = ln s` (α ≠ 1), or at `s` (α = 1).
fn p_and_dp(
    sm: &SystemMp,
    s: &Complex,
    z: Option<&Complex>,
    prec: u32,
) -> (Vec<Complex>, Vec<Complex>) {
    let zero = sm.zero.clone();
    let s2 = Complex::with_val(prec, s.square_ref());
    let alpha = Float::with_val(prec, &sm.alpha);
    let sa = match z {
        Some(z) => Complex::with_val(prec, Complex::with_val(prec, z * &alpha).exp_ref()),
        None => s.clone(),
    };
    let p = combine(prec, &sm.m, &sm.c, &sm.k, &s2, &sa);
    let two_s2 = Complex::with_val(prec, &s2 * 2u32);
    let asa = Complex::with_val(prec, &sa * &alpha);
    let dp = combine(prec, &sm.m, &sm.c, &zero, &two_s2, &asa);
    (p, dp)
}

/// Refines the zeros (`ln s` from the f64 search) and computes their residues.
pub(super) fn poles(sm: &SystemMp, zeros: &[Complex64], prec: u32) -> Result<Vec<Pole>, Error> {
    let viscous = sm.alpha == 1u32;
    let n = sm.n;
    let mut out: Vec<Pole> = Vec::with_capacity(zeros.len());
    for z0 in zeros {
        let real = viscous && (z0.im == 0.0 || z0.im == std::f64::consts::PI);
        let mut z = Complex::with_val(prec, (z0.re, z0.im));
        let mut s = if real {
            let r = Float::with_val(prec, z0.re).exp();
            Complex::with_val(prec, (if z0.im == 0.0 { r } else { -r }, 0u32))
        } else {
            Complex::with_val(prec, z.exp_ref())
        };
        let mut done = false;
        let mut last = false;
        for _ in 0..100 {
            let (p, dp) = p_and_dp(sm, &s, (!viscous).then_some(&z), prec);
            let lu = Lu::new(p, n, prec);
            if lu.singular {
                done = true;
                break;
            }
            let mut x = dp;
            lu.solve(&mut x, n);
            let mut tr = Complex::with_val(prec, 0u32);
            for i in 0..n {
                tr += &x[i * n + i];
            }
            // Newton on ln det P: in z, dz = 1/(s tr(P⁻¹P')); in s (α = 1), ds = s dz
            let dz = Complex::with_val(prec, tr.recip_ref());
            let (step, size) = if viscous {
                let mut ds = Complex::with_val(prec, &dz * &s);
                if real {
                    *ds.mut_imag() = Float::with_val(prec, 0u32);
                }
                let size = abs64(&ds) / abs64(&s).max(f64::MIN_POSITIVE);
                s -= &ds;
                (ds, size)
            } else {
                let size = abs64(&dz) / (1.0 + abs64(&z));
                z -= &dz;
                s = Complex::with_val(prec, z.exp_ref());
                (dz, size)
            };
            let _ = step;
            if last {
                done = true;
                break;
            }
            if !size.is_finite() {
                break;
            }
            if size <= 2f64.powf(-f64::from(prec) / 2.0 - 4.0) {
                // quadratic convergence: one more step reaches the working precision
                last = true;
            }
        }
        if viscous {
            z = if real {
                let lr = Float::with_val(prec, s.real().abs_ref()).ln();
                let im = if *s.real() < 0u32 {
                    Float::with_val(prec, rug::float::Constant::Pi)
                } else {
                    Float::with_val(prec, 0u32)
                };
                Complex::with_val(prec, (lr, im))
            } else {
                Complex::with_val(prec, s.ln_ref())
            };
        }
        let moved = abs64(&Complex::with_val(
            prec,
            &z - &Complex::with_val(prec, (z0.re, z0.im)),
        ));
        if !done || moved.is_nan() || moved > 1e-7 * (1.0 + z0.norm()) {
            return Err(Error::NotConverged {
                what: "the zero refinement at high precision",
                detail: format!(
                    "Newton's method from the certified zero s = {} did not settle near it (a multiple or clustered zero?)",
                    z0.exp()
                ),
            });
        }
        if let Some(w) = out.iter().find(|w| {
            let d = abs64(&Complex::with_val(prec, &w.z - &z));
            d <= 2f64.powf(-f64::from(prec) / 2.0) * (1.0 + z0.norm())
        }) {
            return Err(Error::NotCertified {
                detail: format!(
                    "two zeros converge to one at s = {} (a multiple zero)",
                    Complex64::new(w.s.real().to_f64(), w.s.imag().to_f64())
                ),
            });
        }
        let res = residue(sm, &s, &z, viscous, prec)?;
        out.push(Pole { s, z, real, res });
    }
    Ok(out)
}

/// `u uᵀ / (uᵀ P'(s) u)`, `u` from three steps of inverse iteration.
fn residue(
    sm: &SystemMp,
    s: &Complex,
    z: &Complex,
    viscous: bool,
    prec: u32,
) -> Result<Vec<Complex>, Error> {
    let n = sm.n;
    let (p, sdp) = p_and_dp(sm, s, (!viscous).then_some(z), prec);
    let lu = Lu::new(p, n, prec);
    let mut u: Vec<Complex> = (0..n)
        .map(|i| Complex::with_val(prec, (1.0 + 0.1 * i as f64, 0.05 * i as f64)))
        .collect();
    for _ in 0..3 {
        lu.solve(&mut u, 1);
        let big = u
            .iter()
            .max_by(|a, b| {
                fracosc_precision::log2_abs_complex(a)
                    .total_cmp(&fracosc_precision::log2_abs_complex(b))
            })
            .cloned()
            .unwrap_or_else(|| Complex::with_val(prec, 1u32));
        if big.real().is_zero() && big.imag().is_zero() {
            break;
        }
        for x in &mut u {
            *x /= &big;
        }
    }
    // uᵀ P'(s) u = uᵀ (s P') u / s
    let pu = mat_vec(&sdp, &u, prec);
    let mut den = Complex::with_val(prec, 0u32);
    for (a, b) in u.iter().zip(&pu) {
        den += Complex::with_val(prec, a * b);
    }
    den /= s;
    let d = abs64(&den);
    if !(d.is_finite() && d > 0.0) {
        return Err(Error::NotCertified {
            detail: "a residue is undefined (u^T P'(s) u = 0 at a zero): a multiple zero".into(),
        });
    }
    let mut r = Vec::with_capacity(n * n);
    for i in 0..n {
        for j in 0..n {
            r.push(Complex::with_val(prec, &u[i] * &u[j]) / &den);
        }
    }
    Ok(r)
}
