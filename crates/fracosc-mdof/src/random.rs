//! Stationary covariance of `y` and `ẏ` under white-noise forces, from the exponential sum
//! of the matrix Green's function in closed form.

use crate::{Error, MatrixGreen, Modes, SYMMETRY_RTOL, System};
use faer::{Mat, Side, c64};
use num_complex::Complex64;
use rayon::prelude::*;
use std::f64::consts::PI;

/// Stationary covariances of the response to a white-noise force vector.
#[derive(Debug, Clone, PartialEq)]
pub struct Covariance {
    /// `Σ_y = E[y yᵀ]`, row by row.
    pub y: Vec<Vec<f64>>,
    /// `Σ_ẏ = E[ẏ ẏᵀ]`, row by row.
    pub ydot: Vec<Vec<f64>>,
    /// Estimated absolute error of each entry of `Σ_y`.
    pub y_error: Vec<Vec<f64>>,
    /// Estimated absolute error of each entry of `Σ_ẏ`.
    pub ydot_error: Vec<Vec<f64>>,
}

/// Stationary covariances of `y` and `ẏ` of `M ÿ + C D^α y + K y = f(t)` when `f` is white
/// noise of two-sided PSD matrix `S0` (`E[f(t₁) f(t₂)ᵀ] = 2π S0 δ(t₁ − t₂)`, so a single
/// degree of freedom has `σ_y² = S0 ∫|H|² dω`, as in fracosc-frequency).
///
/// `Σ_y = 2π ∫_0^∞ G(t) S0 G(t)ᵀ dt`, `Σ_ẏ = 2π ∫_0^∞ G'(t) S0 G'(t)ᵀ dt` with
/// `G = Σ_μ W_μ e^{μt}` the exponential sum of [`MatrixGreen`] (zeros in conjugate pairs and
/// the cut nodes `μ = −r`): `Σ_y = −2π Σ_{μ,ν} W_μ S0 W_νᵀ/(μ + ν)`, `Σ_ẏ` the same with
/// the factor `μν`, exact for the rule. The rule is built at probe times
/// `60 e^{−40/(3−α)}/ω_max, 10⁻²/ω_max … 10²/ω_min`; its trapezoidal sum in `ln r` is accurate
/// for every `t` (the integrand `e^{−rt}` is analytic in the same strip for every t); what it
/// leaves out below its first node and beyond its last one changes `Σ` by `~ r_lo^{1+2α}`
/// and `~ (r_hi/ω_max)^{α−3}` relative (the first node is placed by the rule for `y`, the
/// last one by the earliest probe, so that the second is below `e^{−40}` for every α).
///
/// # Errors
/// [`Error::Psd`] when `S0` is not `n × n`, finite, symmetric (to [`SYMMETRY_RTOL`]) and
/// positive semidefinite; [`Error::Unbounded`] when K is singular (a rigid-body mode) or a
/// zero of `det P` has `Re s ≥ 0` (a mode without damping); the errors of
/// [`MatrixGreen::new`] (more than [`crate::MAX_MATRIX_DOF`] degrees of freedom).
///
/// # Accuracy
/// n = 1 against fracosc-frequency's stationary variances (adaptive quadrature of `|H|²`,
/// α = 0.3…1.8) ≤ 7.3e-15 relative; α = 1, 3 DOF, non-proportional, against the Lyapunov
/// equation of the first-order form ≤ 9e-16 of the largest variance; a proportional 2-DOF
/// system (α = 0.5, 1.3) against the modal sum of single-oscillator variances ≤ 1.7e-15;
/// the non-proportional 3-storey building (α = 0.6, 1.4) against a Gauss–Legendre
/// quadrature of `2 Re ∫_0^∞ H S0 H^* dω` ≤ 1.1e-14 of the largest variance
/// (tests/it/random.rs, allowance 1e-12). The estimate is `(2 ε_cut + 16 eps √N)` times the sum
/// of the moduli of the `N²` terms.
///
/// # Examples
/// ```
/// use fracosc_mdof::{stationary_covariance, System};
/// // α = 1, m = 1, c = 0.4, k = 2: σ_y² = π S0/(c k), σ_ẏ² = π S0/(c m)
/// let s = System::new(1.0, &[vec![1.0]], &[vec![0.4]], &[vec![2.0]])?;
/// let r = stationary_covariance(&s, &[vec![0.5]])?;
/// let pi = std::f64::consts::PI;
/// assert!((r.y[0][0] / (pi * 0.5 / 0.8) - 1.0).abs() < 1e-13);
/// assert!((r.ydot[0][0] / (pi * 0.5 / 0.4) - 1.0).abs() < 1e-13);
/// # Ok::<(), fracosc_mdof::Error>(())
/// ```
///
/// # References
/// Crandall & Mark, "Random Vibration in Mechanical Systems" (1963), the covariance of a
/// linear system under white noise as `2π S0 ∫ h h ᵀ dt`.
pub fn stationary_covariance(sys: &System, s0: &[Vec<f64>]) -> Result<Covariance, Error> {
    let n = sys.n();
    let s = psd_matrix(s0, n)?;
    let modes = Modes::new(sys)?;
    let w2 = modes.omega2();
    let w2max = w2.iter().copied().fold(0.0, f64::max);
    if w2[0] <= 1e-14 * w2max || w2max == 0.0 {
        return Err(Error::Unbounded {
            why: "K is singular: a rigid-body mode drifts without bound under white noise".into(),
        });
    }
    let (wmin, wmax) = (w2[0].sqrt(), w2max.sqrt());
    // the cut rule reaches r ≈ 60/t for its earliest time: what it leaves out of Σ_ẏ is
    // ~ r^{α−3} relative (the integrand of G' decays as r^{α−3}), below e^{−40} from
    // r = ω_max e^{40/(3−α)}
    let alpha = sys.alpha();
    let t_tiny = 60.0 / (wmax * (40.0 / (3.0 - alpha)).exp());
    let probes = [t_tiny, 1e-2 / wmax, 1.0 / wmax, 1.0 / wmin, 1e2 / wmin];
    let g = MatrixGreen::new(sys, &probes)?;
    for z in g.zeros() {
        if z.re >= -4.0 * f64::EPSILON * z.norm() {
            return Err(Error::Unbounded {
                why: format!(
                    "det(M s^2 + C s^alpha + K) has the zero s = {} + {}i with Re s >= 0: a mode without damping",
                    z.re, z.im
                ),
            });
        }
    }
    let exps = g.exponentials();
    let count = exps.len();
    // A_μ = W_μ S0
    let a: Vec<Mat<c64>> = exps.iter().map(|(_, w)| w * &s).collect();
    let a_abs: Vec<Mat<f64>> = a.iter().map(|m| m.map(|v| v.norm())).collect();
    // per ν: B_ν = Σ_μ A_μ k_μν, B'_ν = Σ_μ μ A_μ k_μν, k = −1/(μ + ν); then B_ν W_νᵀ
    let per = |(mu_n, w_n): &(Complex64, Mat<c64>)| -> [Mat<f64>; 4] {
        let mut b = Mat::<c64>::zeros(n, n);
        let mut bd = Mat::<c64>::zeros(n, n);
        let mut ba = Mat::<f64>::zeros(n, n);
        let mut bda = Mat::<f64>::zeros(n, n);
        for (((mu, _), am), aa) in exps.iter().zip(&a).zip(&a_abs) {
            let k = -(*mu + *mu_n).inv();
            let mk = *mu * k;
            let (kn, mkn) = (k.norm(), mk.norm());
            for j in 0..n {
                for i in 0..n {
                    let v = am[(i, j)];
                    b[(i, j)] += v * k;
                    bd[(i, j)] += v * mk;
                    ba[(i, j)] += aa[(i, j)] * kn;
                    bda[(i, j)] += aa[(i, j)] * mkn;
                }
            }
        }
        let wt = w_n.transpose();
        let wt_abs = w_n.map(|v| v.norm()).transpose().to_owned();
        let y = (&b * wt).map(|v| v.re);
        let yd = (&bd * wt).map(|v| (v * *mu_n).re);
        let ya = &ba * &wt_abs;
        let yda = (&bda * &wt_abs) * mu_n.norm();
        [y, yd, ya, yda]
    };
    let parts: Vec<[Mat<f64>; 4]> = exps.par_iter().map(per).collect();
    let mut sum: [Mat<f64>; 4] = std::array::from_fn(|_| Mat::zeros(n, n));
    for p in &parts {
        for (acc, v) in sum.iter_mut().zip(p) {
            *acc += v;
        }
    }
    let rel = 2.0 * g.cut_error() + 16.0 * f64::EPSILON * (count as f64).sqrt();
    let rows = |m: &Mat<f64>, f: f64| -> Vec<Vec<f64>> {
        (0..n)
            .map(|i| (0..n).map(|j| f * 0.5 * (m[(i, j)] + m[(j, i)])).collect())
            .collect()
    };
    let out = Covariance {
        y: rows(&sum[0], 2.0 * PI),
        ydot: rows(&sum[1], 2.0 * PI),
        y_error: rows(&sum[2], 2.0 * PI * rel),
        ydot_error: rows(&sum[3], 2.0 * PI * rel),
    };
    for (q, m) in [("Sigma_y", &out.y), ("Sigma_ydot", &out.ydot)] {
        if m.iter().flatten().any(|v| !v.is_finite()) {
            return Err(Error::Overflow {
                quantity: q,
                t: f64::INFINITY,
            });
        }
    }
    Ok(out)
}

/// `S0` as a complex matrix, after the checks of [`stationary_covariance`].
fn psd_matrix(s0: &[Vec<f64>], n: usize) -> Result<Mat<c64>, Error> {
    if s0.len() != n || s0.iter().any(|r| r.len() != n) {
        return Err(Error::Psd {
            reason: format!("it must be {n} x {n} (the size of M)"),
        });
    }
    let mut big = 0.0f64;
    for (i, r) in s0.iter().enumerate() {
        for (j, v) in r.iter().enumerate() {
            if !v.is_finite() {
                return Err(Error::Psd {
                    reason: format!(
                        "entry [{}][{}] is {v}: every entry must be a finite number",
                        i + 1,
                        j + 1
                    ),
                });
            }
            big = big.max(v.abs());
        }
    }
    for i in 0..n {
        for j in 0..i {
            if (s0[i][j] - s0[j][i]).abs() > SYMMETRY_RTOL * big {
                return Err(Error::Psd {
                    reason: format!(
                        "it is not symmetric: entry [{}][{}] = {} but [{}][{}] = {}",
                        i + 1,
                        j + 1,
                        s0[i][j],
                        j + 1,
                        i + 1,
                        s0[j][i]
                    ),
                });
            }
        }
    }
    let real = Mat::from_fn(n, n, |i, j| 0.5 * (s0[i][j] + s0[j][i]));
    let ev = real
        .self_adjoint_eigen(Side::Lower)
        .map_err(|_| Error::NotConverged {
            what: "the symmetric eigensolver",
            detail: "S0".into(),
        })?;
    let lo = (0..n).fold(f64::INFINITY, |m, i| m.min(ev.S()[i]));
    let tol = 1e-12 * big * n as f64;
    if lo < -tol {
        return Err(Error::Psd {
            reason: format!(
                "it is not positive semidefinite: it has the eigenvalue {lo:e} (allowed: >= -{tol:e})"
            ),
        });
    }
    Ok(real.map(|v| c64::new(*v, 0.0)))
}
