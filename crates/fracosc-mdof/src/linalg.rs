//! Dense helpers on faer: complex LU with log-determinant, `P(s) = M s² + C s^α + K`.

use faer::linalg::solvers::PartialPivLu;
use faer::prelude::*;
use faer::{Mat, c64};
use num_complex::Complex64;

/// `s^α` on the principal branch, for `s = e^z` given by `z = ln s`.
pub(crate) fn pow_log(z: Complex64, alpha: f64) -> Complex64 {
    (z * alpha).exp()
}

/// `P(s) = M s² + C s^α + K` with `s = e^z`.
pub(crate) fn p_of(m: &Mat<f64>, c: &Mat<f64>, k: &Mat<f64>, alpha: f64, z: Complex64) -> Mat<c64> {
    let s = z.exp();
    let s2 = s * s;
    let sa = pow_log(z, alpha);
    let n = m.nrows();
    Mat::from_fn(n, n, |i, j| s2 * m[(i, j)] + sa * c[(i, j)] + k[(i, j)])
}

/// `P'(s) = 2 M s + α C s^{α−1}` with `s = e^z`.
pub(crate) fn dp_of(m: &Mat<f64>, c: &Mat<f64>, alpha: f64, z: Complex64) -> Mat<c64> {
    let s = z.exp();
    let sa1 = pow_log(z, alpha - 1.0) * alpha;
    let n = m.nrows();
    Mat::from_fn(n, n, |i, j| s * (2.0 * m[(i, j)]) + sa1 * c[(i, j)])
}

/// A complex LU factorisation with its log-determinant (`ln|det|` and `arg det` mod 2π).
pub(crate) struct Lu {
    lu: Factor,
    /// `Σ ln u_ii + iπ·parity`.
    pub logdet: Complex64,
    /// smallest `|u_ii|` over largest (a cheap singularity indicator).
    pub pivot_ratio: f64,
}

/// The factorisation: a 1 × 1 matrix is its own (no allocation; the modal route factors
/// many of them), larger ones by faer.
enum Factor {
    Scalar(c64),
    Dense(PartialPivLu<c64>),
}

impl Lu {
    pub(crate) fn new(a: &Mat<c64>) -> Lu {
        if a.nrows() == 1 && a.ncols() == 1 {
            let d = a[(0, 0)];
            return Lu {
                lu: Factor::Scalar(d),
                logdet: d.ln(),
                pivot_ratio: if d.norm() > 0.0 { 1.0 } else { 0.0 },
            };
        }
        let lu = a.partial_piv_lu();
        let u = lu.U();
        let n = u.nrows();
        let mut logdet = Complex64::new(0.0, 0.0);
        let mut pmin = f64::INFINITY;
        let mut pmax = 0.0f64;
        for i in 0..n {
            let d = u[(i, i)];
            logdet += d.ln();
            pmin = pmin.min(d.norm());
            pmax = pmax.max(d.norm());
        }
        let (fwd, _) = lu.P().arrays();
        if parity(fwd) {
            logdet += Complex64::new(0.0, std::f64::consts::PI);
        }
        Lu {
            lu: Factor::Dense(lu),
            logdet,
            pivot_ratio: if pmax > 0.0 { pmin / pmax } else { 0.0 },
        }
    }

    pub(crate) fn solve(&self, b: &Mat<c64>) -> Mat<c64> {
        match &self.lu {
            Factor::Scalar(d) => Mat::from_fn(b.nrows(), b.ncols(), |i, j| b[(i, j)] / d),
            Factor::Dense(lu) => lu.solve(b),
        }
    }
}

/// `true` for an odd permutation.
fn parity(p: &[usize]) -> bool {
    let n = p.len();
    let mut seen = vec![false; n];
    let mut odd = false;
    for i in 0..n {
        if seen[i] {
            continue;
        }
        let mut j = i;
        let mut len = 0;
        while !seen[j] {
            seen[j] = true;
            j = p[j];
            len += 1;
        }
        if len % 2 == 0 {
            odd = !odd;
        }
    }
    odd
}

/// Real matrix as complex.
pub(crate) fn to_c(a: &Mat<f64>) -> Mat<c64> {
    Mat::from_fn(a.nrows(), a.ncols(), |i, j| c64::new(a[(i, j)], 0.0))
}

/// Inverse of a real matrix by LU.
pub(crate) fn inverse_real(a: &Mat<f64>) -> Mat<f64> {
    let n = a.nrows();
    a.partial_piv_lu().solve(Mat::<f64>::identity(n, n))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_determinant_matches_a_2x2_with_a_row_swap() {
        let a = Mat::from_fn(2, 2, |i, j| {
            let v = [[0.5, 3.0], [2.0, 1.0]][i][j];
            c64::new(v, 0.25 * (i as f64))
        });
        let det = a[(0, 0)] * a[(1, 1)] - a[(0, 1)] * a[(1, 0)];
        let lu = Lu::new(&a);
        let d = lu.logdet.exp();
        assert!((d - det).norm() < 1e-14 * det.norm(), "{d} vs {det}");
    }
}
