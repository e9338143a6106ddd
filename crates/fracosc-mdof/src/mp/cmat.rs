//! Dense complex matrices in rug at one working precision: `P(s) = M s² + C s^α + K`, its
//! derivative, and an LU factorisation with partial pivoting (`n ≤ MAX_MP_DOF`, so the
//! cubic cost is small).

use fracosc_precision::log2_abs_complex;
use rug::{Complex, Float};

/// A row-major `n × n` real matrix at the system's own precision.
pub(crate) type RealMat = Vec<Float>;

/// `M a + C b + K` (entrywise, row-major) for complex scalars `a`, `b`.
pub(super) fn combine(
    prec: u32,
    m: &RealMat,
    c: &RealMat,
    k: &RealMat,
    a: &Complex,
    b: &Complex,
) -> Vec<Complex> {
    m.iter()
        .zip(c)
        .zip(k)
        .map(|((mi, ci), ki)| {
            let mut v = Complex::with_val(prec, a * mi);
            v += Complex::with_val(prec, b * ci);
            v += ki;
            v
        })
        .collect()
}

/// An LU factorisation `Π A = L U` with partial pivoting (by `log2 |·|`), in place.
pub(super) struct Lu {
    n: usize,
    prec: u32,
    a: Vec<Complex>,
    perm: Vec<usize>,
    /// A pivot was exactly zero and replaced by `2^{−prec}` of the largest entry (the matrix
    /// is singular to working precision; inverse iteration relies on this).
    pub(super) singular: bool,
}

impl Lu {
    pub(super) fn new(mut a: Vec<Complex>, n: usize, prec: u32) -> Lu {
        let mut perm: Vec<usize> = (0..n).collect();
        let big = a
            .iter()
            .map(log2_abs_complex)
            .fold(f64::NEG_INFINITY, f64::max);
        let mut singular = false;
        for k in 0..n {
            let mut best = k;
            let mut bv = f64::NEG_INFINITY;
            for i in k..n {
                let v = log2_abs_complex(&a[i * n + k]);
                if v > bv {
                    bv = v;
                    best = i;
                }
            }
            if best != k {
                for j in 0..n {
                    a.swap(k * n + j, best * n + j);
                }
                perm.swap(k, best);
            }
            if a[k * n + k].real().is_zero() && a[k * n + k].imag().is_zero() {
                singular = true;
                let e = if big.is_finite() { big as i32 } else { 0 } - prec as i32;
                a[k * n + k] = Complex::with_val(prec, (Float::with_val(prec, 1u32) << e, 0u32));
            }
            let piv = a[k * n + k].clone();
            for i in k + 1..n {
                let f = Complex::with_val(prec, &a[i * n + k] / &piv);
                for j in k + 1..n {
                    let t = Complex::with_val(prec, &f * &a[k * n + j]);
                    a[i * n + j] -= t;
                }
                a[i * n + k] = f;
            }
        }
        Lu {
            n,
            prec,
            a,
            perm,
            singular,
        }
    }

    /// Solves `A X = B` for `B` with `m` columns (row-major `n × m`), in place.
    pub(super) fn solve(&self, b: &mut Vec<Complex>, m: usize) {
        let n = self.n;
        let prec = self.prec;
        let mut x: Vec<Complex> = Vec::with_capacity(n * m);
        for i in 0..n {
            for j in 0..m {
                x.push(b[self.perm[i] * m + j].clone());
            }
        }
        for i in 0..n {
            for k in 0..i {
                for j in 0..m {
                    let t = Complex::with_val(prec, &self.a[i * n + k] * &x[k * m + j]);
                    x[i * m + j] -= t;
                }
            }
        }
        for i in (0..n).rev() {
            for k in i + 1..n {
                for j in 0..m {
                    let t = Complex::with_val(prec, &self.a[i * n + k] * &x[k * m + j]);
                    x[i * m + j] -= t;
                }
            }
            for j in 0..m {
                x[i * m + j] /= &self.a[i * n + i];
            }
        }
        *b = x;
    }
}

/// The `n × n` identity, complex, row-major.
pub(super) fn identity(n: usize, prec: u32) -> Vec<Complex> {
    (0..n * n)
        .map(|q| Complex::with_val(prec, u32::from(q / n == q % n)))
        .collect()
}

/// `A v` for a row-major complex `A` and a complex vector `v`.
pub(super) fn mat_vec(a: &[Complex], v: &[Complex], prec: u32) -> Vec<Complex> {
    let n = v.len();
    (0..n)
        .map(|i| {
            let mut s = Complex::with_val(prec, 0u32);
            for j in 0..n {
                s += Complex::with_val(prec, &a[i * n + j] * &v[j]);
            }
            s
        })
        .collect()
}
