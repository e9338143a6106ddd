//! Quadrature rules used by the random-vibration integrals: adaptive Gauss–Kronrod (7/15)
//! with a global error budget, and fixed Gauss–Legendre panels.

use crate::Error;
use std::collections::BinaryHeap;

#[allow(clippy::excessive_precision)]
const XGK: [f64; 8] = [
    0.991455371120812639206854697526329,
    0.949107912342758524526189684047851,
    0.864864423359769072789712788640926,
    0.741531185599394439863864773280788,
    0.586087235467691130294144845693013,
    0.405845151377397166906606412076961,
    0.207784955007898467600689403773245,
    0.000000000000000000000000000000000,
];
#[allow(clippy::excessive_precision)]
const WGK: [f64; 8] = [
    0.022935322010529224963732008058970,
    0.063092092629978553290700663189204,
    0.104790010322250183839876322541518,
    0.140653259715525918745189590510238,
    0.169004726639267902826583426598550,
    0.190350578064785409913256402421014,
    0.204432940075298892414161999234649,
    0.209482141084727828012999174891714,
];
#[allow(clippy::excessive_precision)]
const WG: [f64; 4] = [
    0.129484966168869693270611432679082,
    0.279705391489276667901467771423780,
    0.381830050505118944950369775488975,
    0.417959183673469387755102040816327,
];

/// Result of an adaptive integration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Quad {
    /// The integral.
    pub value: f64,
    /// Error estimate (the sum of `|K15 − G7|` over the final intervals, floored at the
    /// rounding level).
    pub error: f64,
    /// Integrand evaluations.
    pub evals: usize,
}

struct Piece {
    a: f64,
    b: f64,
    value: f64,
    error: f64,
}

impl PartialEq for Piece {
    fn eq(&self, o: &Self) -> bool {
        self.error == o.error
    }
}
impl Eq for Piece {}
impl PartialOrd for Piece {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Piece {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.error.total_cmp(&o.error)
    }
}

fn gk15<F: Fn(f64) -> f64>(f: &F, a: f64, b: f64) -> (f64, f64) {
    let c = 0.5 * (a + b);
    let h = 0.5 * (b - a);
    let fc = f(c);
    let mut k = fc * WGK[7];
    let mut g = fc * WG[3];
    let mut abs = (fc * WGK[7]).abs();
    for i in 0..7 {
        let x = h * XGK[i];
        let (f1, f2) = (f(c - x), f(c + x));
        k += WGK[i] * (f1 + f2);
        abs += WGK[i] * (f1.abs() + f2.abs());
        if i % 2 == 1 {
            g += WG[i / 2] * (f1 + f2);
        }
    }
    let err = ((k - g) * h).abs().max(50.0 * f64::EPSILON * abs * h.abs());
    (k * h, err)
}

/// `∫ f` over the union of `intervals` to relative error `rel_tol` (estimated), bisecting the
/// piece with the largest error estimate first.
pub(crate) fn adaptive<F: Fn(f64) -> f64>(
    what: &'static str,
    f: &F,
    intervals: &[(f64, f64)],
    rel_tol: f64,
    max_evals: usize,
) -> Result<Quad, Error> {
    let mut heap = BinaryHeap::new();
    let mut evals = 0;
    for &(a, b) in intervals {
        if b > a {
            let (value, error) = gk15(f, a, b);
            evals += 15;
            heap.push(Piece { a, b, value, error });
        }
    }
    loop {
        let (value, error) = heap
            .iter()
            .fold((0.0, 0.0), |(v, e), p| (v + p.value, e + p.error));
        if !value.is_finite() || !error.is_finite() {
            return Err(Error::NotConverged {
                what,
                detail: format!("the integrand is not finite ({value:e})"),
            });
        }
        if error <= rel_tol * value.abs() {
            return Ok(Quad {
                value,
                error,
                evals,
            });
        }
        if evals >= max_evals {
            return Err(Error::NotConverged {
                what,
                detail: format!(
                    "{evals} evaluations, error estimate {:.1e} relative, wanted {rel_tol:.1e}",
                    error / value.abs()
                ),
            });
        }
        let Some(p) = heap.pop() else {
            return Ok(Quad {
                value,
                error,
                evals,
            });
        };
        let m = 0.5 * (p.a + p.b);
        if !(m > p.a && m < p.b) {
            // the piece cannot be split further: accept its estimate
            return Err(Error::NotConverged {
                what,
                detail: format!("interval [{:e}, {:e}] cannot be refined", p.a, p.b),
            });
        }
        for (a, b) in [(p.a, m), (m, p.b)] {
            let (value, error) = gk15(f, a, b);
            evals += 15;
            heap.push(Piece { a, b, value, error });
        }
    }
}

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on the Legendre recurrence).
pub(crate) fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    let nf = n as f64;
    for i in 0..n.div_ceil(2) {
        let mut z = (std::f64::consts::PI * (i as f64 + 0.75) / (nf + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, z);
            for j in 2..=n {
                let jf = j as f64;
                let p2 = ((2.0 * jf - 1.0) * z * p1 - (jf - 1.0) * p0) / jf;
                p0 = p1;
                p1 = p2;
            }
            dp = nf * (z * p1 - p0) / (z * z - 1.0);
            let dz = p1 / dp;
            z -= dz;
            if dz.abs() < 1e-17 {
                break;
            }
        }
        x[i] = -z;
        x[n - 1 - i] = z;
        let wi = 2.0 / ((1.0 - z * z) * dp * dp);
        w[i] = wi;
        w[n - 1 - i] = wi;
    }
    (x, w)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_integrates_degree_39_exactly() {
        let (x, w) = gauss_legendre(20);
        let s: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(38)).sum();
        assert!((s - 2.0 / 39.0).abs() < 1e-15, "{s}");
    }

    #[test]
    fn adaptive_reaches_the_tolerance() {
        let q = adaptive(
            "test",
            &|x: f64| 1.0 / (1.0 + x * x),
            &[(0.0, 1e3)],
            1e-13,
            100_000,
        )
        .expect("converges");
        assert!((q.value - 1e3f64.atan()).abs() < 1e-14, "{}", q.value);
    }
}
