//! The paper's double series (Eqs. 17–19) in f64, used only where it does not cancel
//! (`t ≤ 1/s₊`), with row coefficients computed once in arbitrary precision.
//!
//! `L⁻¹[s^d/P](t) = Σ_{n,j} (−1)^{n+j} C(n+j, j) kⁿ c^j / m^{n+j+1} · t^{β−1}/Γ(β)`,
//! `β = 2n + (2−α)j + 2 − d`; within a row `j` the ratio of consecutive terms is
//! `−(n+j+1)/(n+1) · (k/m) t² / (β(β+1))`.

use crate::{Error, Kernel, Oscillator};
use rug::Float;
use rug::ops::Pow;

/// Row `j` of the series: the first term is `coef · t^expo` at `n = n0`.
#[derive(Debug, Clone, Copy)]
struct Row {
    coef: f64,
    expo: f64,
    n0: u32,
    j: u32,
}

/// Precomputed rows for one kernel.
#[derive(Debug, Clone)]
pub(crate) struct SeriesF64 {
    rows: Vec<Row>,
    d: f64,
    alpha: f64,
    k_over_m: f64,
    /// All nonzero rows are stored (c = 0: one row).
    complete: bool,
    /// Number of rows built ([`row_count`]).
    max_rows: u32,
}

/// Maximum number of rows kept (plenty for `s₊ t ≤ 1` unless `α` is near 2).
const MAX_ROWS: u32 = 32;
/// Maximum number of rows kept for `k = 0`, where each row is one term
/// `(−c/m)^j t^{(2−α)j+1−d}/(m Γ(…))`: at `s₊ t ≤ 1` the terms fall below `1e-19` once
/// `Γ((2−α)j + 2) > 1e19`, i.e. after about `19/(2−α)` rows (190 at α = 1.9); beyond this
/// cap (α > 1.99) the rug path takes over as before.
const MAX_ROWS_K0: u32 = 2048;

/// Largest `Σ|terms| / |sum|` accepted for `k = 0` (rounding `≈ 1e-15` of the value at most);
/// beyond it the rug path takes the value.
const K0_CANCEL: f64 = 8.0;

/// Rows needed at `s₊ t ≤ 1`: [`MAX_ROWS`], or for `k = 0` enough single-term rows for the
/// slowest decay `1/Γ((2−α)j + 2)`.
fn row_count(p: &Oscillator) -> u32 {
    if p.c() == 0.0 {
        1
    } else if p.k() == 0.0 {
        let need = (19.0 / (2.0 - p.alpha())).ceil() + 8.0;
        (need.min(f64::from(MAX_ROWS_K0)) as u32).max(MAX_ROWS)
    } else {
        MAX_ROWS
    }
}

impl SeriesF64 {
    /// Builds the rows of every kernel, sharing the Γ evaluations between them.
    pub(crate) fn all(p: &Oscillator) -> Vec<SeriesF64> {
        let prec = 64;
        let alpha = Float::with_val(prec, p.alpha());
        let rows = row_count(p);
        // Γ((2−α)j + 1) and Γ((2−α)j + 3 − α); the other kernels' Γ differ by integer shifts
        let mut cache = Vec::new();
        for j in 0..rows {
            let x = Float::with_val(prec, 2.0 - &alpha) * j + 1u32;
            let xh = Float::with_val(prec, &x + 2u32) - &alpha;
            let gx = Float::with_val(prec, x.gamma_ref());
            let gh = Float::with_val(prec, xh.gamma_ref());
            cache.push((x, gx, gh));
        }
        Kernel::ALL
            .iter()
            .map(|&k| SeriesF64::new(p, k, &cache))
            .collect()
    }

    fn new(p: &Oscillator, kernel: Kernel, cache: &[(Float, Float, Float)]) -> SeriesF64 {
        let prec = 64;
        let d = kernel.exponent(p.alpha());
        let mut rows = Vec::new();
        for (j, (x, gx, gh)) in (0u32..).zip(cache) {
            let beta0 = (2.0 - p.alpha()) * f64::from(j) + 2.0 - d;
            let n0 = u32::from(beta0 <= 0.0);
            if n0 == 1 && p.k() == 0.0 {
                continue;
            }
            // coefficient (−1)^{n0+j} C(n0+j, j) k^{n0} c^j m^{−n0−j−1} / Γ(β)
            // Γ(β), β = (2−α)j + 2 − d + 2 n0 = x + shift (integer d) or x + 2 − α (H)
            let g = match kernel.int_exponent() {
                None => gh.clone(),
                Some(di) => {
                    let shift = 1 - di + 2 * n0 as i32;
                    let mut g = gx.clone();
                    for i in 0..shift.max(0) {
                        g *= Float::with_val(prec, x + i as u32);
                    }
                    for i in 1..=(-shift).max(0) {
                        g /= Float::with_val(prec, x - i as u32);
                    }
                    g
                }
            };
            let mut coef =
                Float::with_val(prec, p.c()).pow(j) * Float::with_val(prec, p.k()).pow(n0);
            if n0 == 1 {
                coef *= j + 1;
            }
            coef /= Float::with_val(prec, p.m()).pow(n0 + j + 1);
            coef /= g;
            if (n0 + j) % 2 == 1 {
                coef = -coef;
            }
            let expo = f64::from(2 * n0) + (2.0 - p.alpha()) * f64::from(j) + 1.0 - d;
            rows.push(Row {
                coef: coef.to_f64(),
                expo,
                n0,
                j,
            });
        }
        SeriesF64 {
            rows,
            d,
            alpha: p.alpha(),
            k_over_m: p.k() / p.m(),
            complete: p.c() == 0.0,
            max_rows: row_count(p),
        }
    }

    /// Sum at `t > 0`.
    pub(crate) fn eval(&self, t: f64) -> Result<f64, Error> {
        let t2 = t * t * self.k_over_m;
        let mut total = 0.0f64;
        let mut abs_total = 0.0f64;
        let mut small_rows = 0;
        for row in &self.rows {
            let first = row.coef * t.powf(row.expo);
            let mut term = first;
            let mut row_sum = 0.0;
            let mut n = row.n0;
            let jf = f64::from(row.j);
            loop {
                row_sum += term;
                abs_total += term.abs();
                let beta = 2.0 * f64::from(n) + (2.0 - self.alpha) * jf + 2.0 - self.d;
                let ratio =
                    -(f64::from(n) + jf + 1.0) / (f64::from(n) + 1.0) * t2 / (beta * (beta + 1.0));
                term *= ratio;
                n += 1;
                if term.abs() <= 1e-19 * row_sum.abs() || term == 0.0 {
                    break;
                }
                if n > 400 {
                    return Err(Error::NotConverged {
                        what: "f64 double series",
                        detail: format!("row {} at t = {t}", row.j),
                    });
                }
            }
            total += row_sum;
            if first.abs() <= 1e-19 * total.abs() {
                small_rows += 1;
                if small_rows >= 2 {
                    if self.k_over_m == 0.0 && abs_total > K0_CANCEL * total.abs() {
                        // k = 0, α near 2: Σ|terms| ~ E_{2−α}(x) grows like 1/(1 − x) as
                        // x = (c/m) t^{2−α} → 1, so the rows cancel near 1/s₊
                        return Err(Error::NotConverged {
                            what: "f64 double series",
                            detail: format!(
                                "the rows cancel {:.1e}-fold at t = {t}",
                                abs_total / total.abs()
                            ),
                        });
                    }
                    return Ok(total);
                }
            } else {
                small_rows = 0;
            }
        }
        if self.complete {
            return Ok(total);
        }
        Err(Error::NotConverged {
            what: "f64 double series",
            detail: format!("{} rows at t = {t}", self.max_rows),
        })
    }
}

/// The exponent d of a kernel at arbitrary precision.
pub(crate) fn kernel_exponent_mp(kernel: Kernel, alpha: &Float) -> Float {
    let prec = alpha.prec();
    match kernel.int_exponent() {
        Some(d) => Float::with_val(prec, d),
        None => Float::with_val(prec, alpha - 1u32),
    }
}
