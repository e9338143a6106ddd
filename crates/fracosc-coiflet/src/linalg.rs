//! Small dense linear solves: Gaussian elimination in rug, and faer (f64) LU with iterative
//! refinement of the residual in rug.

use faer::prelude::*;
use rug::Float;

/// Solves `A x = b` in place by Gaussian elimination with partial pivoting, at the precision
/// of the entries. Returns `None` when a pivot is exactly zero.
pub(crate) fn solve_mp(mut a: Vec<Vec<Float>>, mut b: Vec<Float>) -> Option<Vec<Float>> {
    let n = b.len();
    for col in 0..n {
        let mut piv = col;
        for row in col + 1..n {
            if a[row][col].clone().abs() > a[piv][col].clone().abs() {
                piv = row;
            }
        }
        if a[piv][col].is_zero() {
            return None;
        }
        a.swap(col, piv);
        b.swap(col, piv);
        let (top, bottom) = a.split_at_mut(col + 1);
        let pivot_row = &top[col];
        for (off, row) in bottom.iter_mut().enumerate() {
            let r = col + 1 + off;
            if row[col].is_zero() {
                continue;
            }
            let factor = Float::with_val(row[col].prec(), &row[col] / &pivot_row[col]);
            for c in col..n {
                row[c] -= &factor * &pivot_row[c];
            }
            let t = Float::with_val(b[r].prec(), &factor * &b[col]);
            b[r] -= &t;
        }
    }
    for col in (0..n).rev() {
        let mut s = b[col].clone();
        for c in col + 1..n {
            s -= &a[col][c] * &b[c];
        }
        b[col] = s / &a[col][col];
    }
    Some(b)
}

/// Solves `A x = b` in f64 with faer's partially pivoted LU. Returns `None` if the result is
/// not finite.
pub(crate) fn solve_f64(a: &[Vec<f64>], b: &[f64]) -> Option<Vec<f64>> {
    let n = b.len();
    let m = Mat::<f64>::from_fn(n, n, |i, j| a[i][j]);
    let lu = m.partial_piv_lu();
    let mut x = Mat::<f64>::from_fn(n, 1, |i, _| b[i]);
    lu.solve_in_place(x.as_mut());
    let out: Vec<f64> = (0..n).map(|i| x[(i, 0)]).collect();
    out.iter().all(|v| v.is_finite()).then_some(out)
}

/// Solves `A x = b` at `prec` bits: faer's f64 LU gives the start and the correction steps,
/// the residual `b − A x` is formed in rug (mixed-precision iterative refinement). Falls back
/// to [`solve_mp`] when refinement stalls.
pub(crate) fn solve_refined(a: &[Vec<Float>], b: &[Float], prec: u32) -> Option<Vec<Float>> {
    let n = b.len();
    let a64: Vec<Vec<f64>> = a
        .iter()
        .map(|r| r.iter().map(Float::to_f64).collect())
        .collect();
    let m = Mat::<f64>::from_fn(n, n, |i, j| a64[i][j]);
    let lu = m.partial_piv_lu();
    let solve = |r: &[f64]| -> Option<Vec<f64>> {
        let mut x = Mat::<f64>::from_fn(n, 1, |i, _| r[i]);
        lu.solve_in_place(x.as_mut());
        let out: Vec<f64> = (0..n).map(|i| x[(i, 0)]).collect();
        out.iter().all(|v| v.is_finite()).then_some(out)
    };
    let b64: Vec<f64> = b.iter().map(Float::to_f64).collect();
    let fallback = || {
        let aa: Vec<Vec<Float>> = a
            .iter()
            .map(|r| r.iter().map(|v| Float::with_val(prec, v)).collect())
            .collect();
        let bb: Vec<Float> = b.iter().map(|v| Float::with_val(prec, v)).collect();
        solve_mp(aa, bb)
    };
    let Some(x0) = solve(&b64) else {
        return fallback();
    };
    let mut x: Vec<Float> = x0.iter().map(|&v| Float::with_val(prec, v)).collect();
    let xmax = x0.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let tol = xmax * (-f64::from(prec) * std::f64::consts::LN_2).exp();
    let mut last = f64::INFINITY;
    let max_iter = prec / 20 + 12;
    for _ in 0..max_iter {
        let r: Vec<f64> = (0..n)
            .map(|i| {
                let mut s = Float::with_val(prec, &b[i]);
                for j in 0..n {
                    s -= &a[i][j] * &x[j];
                }
                s.to_f64()
            })
            .collect();
        let Some(d) = solve(&r) else {
            return fallback();
        };
        let dmax = d.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        for (xi, di) in x.iter_mut().zip(&d) {
            *xi += *di;
        }
        if dmax <= tol {
            return Some(x);
        }
        if dmax > 0.5 * last {
            return fallback();
        }
        last = dmax;
    }
    fallback()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refined_solve_matches_elimination() {
        let prec = 300;
        let n = 7;
        let a: Vec<Vec<Float>> = (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| Float::with_val(prec, 1) / Float::with_val(prec, i + j + 1))
                    .collect()
            })
            .collect();
        let b: Vec<Float> = (0..n).map(|i| Float::with_val(prec, i + 1)).collect();
        let x1 = solve_refined(&a, &b, prec).expect("regular");
        let x2 = solve_mp(a.clone(), b.clone()).expect("regular");
        for (u, v) in x1.iter().zip(&x2) {
            let d = Float::with_val(prec, u - v).abs();
            assert!(d < Float::with_val(prec, v.clone().abs()) * Float::with_val(prec, 1e-80));
        }
    }
}
