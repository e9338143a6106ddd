//! The paper's double series at planned working precision, with a rounding-error bound and a
//! truncation estimate relative to the sum.

use super::*;

/// The double series at raised precision.
pub(super) fn series_mp(
    p: &OscillatorMp,
    ap: &Oscillator,
    t: &Float,
    kernel: Kernel,
    digits: u32,
) -> Result<MpValue, Error> {
    let tf = t.to_f64();
    let sp = roots::s_plus(ap);
    let tol = 10f64.powf(-f64::from(digits) - 1.0);
    // initial guess of the bits lost: Σ|terms| ≈ e^{s₊t} × (value at small t)
    let mut lost_bits = (sp * tf / LN_2).max(0.0) + 8.0;
    // truncate relative to the result: its size from the f64 evaluator, else from a first sum
    let mut result_log2 = f64_estimate(ap, tf, kernel)
        .ok()
        .filter(|v| v.is_finite() && *v != 0.0)
        .map(|v| v.abs().log2() - 12.0);
    let mut spent = 0.0;
    let mut cost = 0.0;
    for attempt in 1..=6 {
        let prec_f = f64::from(bits_for(f64::from(digits) + 1.0)) + lost_bits.ceil() + 24.0;
        if prec_f.is_nan() || prec_f > MAX_BITS as f64 {
            return Err(Error::PrecisionCap {
                needed: if prec_f.is_finite() {
                    prec_f as u64
                } else {
                    u64::MAX
                },
                cap: MAX_BITS,
            });
        }
        let prec64 = prec_f as u64;
        // terms ≈ 1.5 (s₊t)² (+ a few hundred at small s₊t), each a few operations
        let work = series_work(sp * tf, prec64 as f64);
        if spent + work > WORK_BUDGET {
            let extra = prec64 as f64 - bits_for(f64::from(digits) + 1.0) as f64;
            let fits = |d: u32| {
                series_work(sp * tf, bits_for(f64::from(d) + 1.0) as f64 + extra) <= WORK_BUDGET
            };
            let max_digits = (0..digits).rev().find(|&d| fits(d)).unwrap_or(0);
            return Err(Error::TooExpensive {
                what: "the double series",
                t: t.to_f64().to_string(),
                digits,
                estimate: spent + work,
                budget: WORK_BUDGET,
                max_digits,
            });
        }
        spent += work;
        let prec = prec64 as u32;
        let s = sum_series(p, t, kernel, prec, tol, result_log2)?;
        cost += ATTEMPT_COST + s.terms as f64 * SERIES_TERM_COST * limbs_sq(f64::from(prec));
        let ratio_log2 = s.abs_sum_log2 - log2_abs(&s.sum);
        let u = 2f64.powf(-f64::from(prec));
        // rounding bound relative to the result, in log2
        let round_log2 = ratio_log2
            + (f64::from(s.ops_per_term) + (s.terms as f64).log2().max(1.0)).log2()
            + u.log2();
        let rel = 2f64.powf(round_log2) + s.trunc_rel;
        if rel <= tol {
            return Ok(MpValue {
                value: s.sum,
                method_used: Method::Series,
                diagnostics: Diagnostics {
                    terms: s.terms,
                    working_bits: prec,
                    error_estimate: rel,
                    digits_lost: (ratio_log2 / LOG2_10).max(0.0),
                    attempts: attempt,
                    cost,
                },
            });
        }
        if s.trunc_rel > tol {
            let known = log2_abs(&s.sum) - 12.0;
            if result_log2.is_some_and(|r| r <= known) || !known.is_finite() {
                return Err(Error::NotConverged {
                    what: "double series",
                    detail: format!(
                        "truncation estimate {:e} > {tol:e} after {} terms",
                        s.trunc_rel, s.terms
                    ),
                });
            }
            result_log2 = Some(known);
        }
        // raise the precision by the shortfall
        let short = round_log2 - tol.log2();
        lost_bits += if short.is_finite() {
            short + 16.0
        } else {
            lost_bits + 64.0
        };
    }
    Err(Error::NotConverged {
        what: "double series",
        detail: "precision raised 6 times without meeting the target".into(),
    })
}

/// The f64 evaluator's value at `t`, its [`crate::Green`] kept per thread for the last
/// oscillator (building it costs far more than the series at small `t`, and batches and
/// quadratures evaluate one oscillator many times).
fn f64_estimate(ap: &Oscillator, t: f64, kernel: Kernel) -> Result<f64, Error> {
    use std::cell::RefCell;
    type Key = [u64; 4];
    thread_local! {
        static LAST: RefCell<Option<(Key, crate::Green)>> = const { RefCell::new(None) };
    }
    let key = [ap.m(), ap.c(), ap.k(), ap.alpha()].map(f64::to_bits);
    LAST.with(|cell| {
        let mut slot = cell.borrow_mut();
        if slot.as_ref().is_none_or(|(k, _)| *k != key) {
            *slot = Some((key, crate::Green::new(*ap)?));
        }
        match slot.as_ref() {
            Some((_, g)) => g.eval(t, kernel),
            None => Err(Error::NotConverged {
                what: "the f64 estimate",
                detail: "no evaluator".into(),
            }),
        }
    })
}

pub(super) struct SeriesSum {
    pub(super) sum: Float,
    pub(super) abs_sum_log2: f64,
    pub(super) terms: u64,
    pub(super) ops_per_term: u32,
    pub(super) trunc_rel: f64,
}

pub(super) use fracosc_precision::log2_abs;

pub(super) fn log2_add(a: f64, b: f64) -> f64 {
    if a == f64::NEG_INFINITY {
        return b;
    }
    if b == f64::NEG_INFINITY {
        return a;
    }
    let (hi, lo) = if a > b { (a, b) } else { (b, a) };
    hi + (1.0 + 2f64.powf(lo - hi)).log2()
}

/// Sums the rows `j` of the double series at precision `prec`, truncating relative to the sum.
pub(super) fn sum_series(
    p: &OscillatorMp,
    t: &Float,
    kernel: Kernel,
    prec: u32,
    tol: f64,
    result_log2: Option<f64>,
) -> Result<SeriesSum, Error> {
    let m = fl(prec, &p.m);
    let c = fl(prec, &p.c);
    let k = fl(prec, &p.k);
    let alpha = fl(prec, &p.alpha);
    let tt = fl(prec, t);
    let d = crate::series::kernel_exponent_mp(kernel, &alpha);
    let two_minus_a = fl(prec, 2u32 - &alpha);
    let t2k = fl(prec, tt.square_ref()) * &k / &m; // k t²/m
    let x = fl(prec, (&tt).pow(&two_minus_a)) * &c / &m; // (c/m) t^{2−α}
    // row-start power t^{1−d} (c/m)^j t^{(2−α)j} / m, updated by x each row
    let mut row_pow = fl(prec, (&tt).pow(&fl(prec, 1u32 - &d))) / &m;
    let mut sum = fl(prec, 0u32);
    let mut abs_log2 = f64::NEG_INFINITY;
    let mut terms = 0u64;
    let mut prev_row_log2 = f64::INFINITY;
    let mut small_rows = 0;
    let mut trunc_log2 = f64::NEG_INFINITY;
    let mut row_sum = fl(prec, 0u32);
    let mut term = fl(prec, 0u32);
    let mut beta = fl(prec, 0u32);
    let mut bb = fl(prec, 0u32);
    let mut max_n = 0u64;
    for j in 0u32..2_000_000 {
        // β at n = 0: (2−α) j + 2 − d
        let beta0 = fl(prec, &two_minus_a * j) + 2u32 - &d;
        let b0f = beta0.to_f64();
        let n0 = u32::from(b0f <= 0.0 && j == 0);
        if c.is_zero() && j > 0 {
            break;
        }
        if !(n0 == 1 && k.is_zero()) {
            // term(n0, j) = (−1)^{n0+j} C(n0+j, j) k^{n0} [(c/m)^j t^{(2−α)j}] t^{1−d+2n0} / (m^{n0} Γ(β0+2n0)) / m
            beta.assign_from(&beta0, 2 * n0);
            let g = fl(prec, beta.gamma_ref());
            term.assign_from_ratio(&row_pow, &g);
            if n0 == 1 {
                term *= &t2k;
                term *= j + 1;
            }
            if (n0 + j) % 2 == 1 {
                term = -term;
            }
            row_sum.assign_from(&term, 0);
            let mut row_abs = log2_abs(&term);
            let mut n = n0;
            let jf = u64::from(j);
            // terms until the ratio is below 1/2 and the term below the tolerance
            loop {
                // ratio −(n+j+1)/(n+1) · k t²/m / (β(β+1))
                bb.assign_from(&beta, 1);
                bb *= &beta;
                term *= &t2k;
                term /= &bb;
                term *= (u64::from(n) + jf + 1) as u32;
                term /= n + 1;
                term = -term;
                beta += 2u32;
                n += 1;
                terms += 1;
                let tl = log2_abs(&term);
                row_sum += &term;
                row_abs = log2_add(row_abs, tl);
                let ratio_small = {
                    let nn = f64::from(n);
                    let bf = beta.to_f64();
                    let r = (nn + jf as f64 + 1.0) / (nn + 1.0) * t2k.to_f64() / (bf * (bf + 1.0));
                    r < 0.5
                };
                let cur = result_log2.unwrap_or_else(|| log2_abs(&row_sum).max(log2_abs(&sum)));
                if ratio_small && (tl < cur + tol.log2() - 8.0 || term.is_zero()) {
                    trunc_log2 = log2_add(trunc_log2, tl + 1.0);
                    break;
                }
                if n > 50_000_000 {
                    return Err(Error::NotConverged {
                        what: "double series",
                        detail: format!("row {j} did not converge"),
                    });
                }
            }
            max_n = max_n.max(u64::from(n));
            sum += &row_sum;
            abs_log2 = log2_add(abs_log2, row_abs);
            terms += 1;
            let cur = result_log2.unwrap_or_else(|| log2_abs(&sum));
            // rows: stop after two consecutive negligible, shrinking rows
            if row_abs < cur + tol.log2() - 8.0 && row_abs < prev_row_log2 - 1.0 {
                small_rows += 1;
                if small_rows >= 2 {
                    trunc_log2 = log2_add(trunc_log2, row_abs + 1.0);
                    let trunc_rel = 2f64.powf(trunc_log2 - log2_abs(&sum));
                    return Ok(SeriesSum {
                        sum,
                        abs_sum_log2: abs_log2,
                        terms,
                        ops_per_term: 8 + 3 * j + 5 * max_n as u32,
                        trunc_rel,
                    });
                }
            } else {
                small_rows = 0;
            }
            prev_row_log2 = row_abs;
        }
        row_pow *= &x;
    }
    // c = 0 (one row) or k = 0 handled: all rows summed
    let cur = log2_abs(&sum);
    Ok(SeriesSum {
        sum,
        abs_sum_log2: abs_log2,
        terms,
        ops_per_term: 8 + 5 * max_n as u32,
        trunc_rel: 2f64.powf(trunc_log2 - cur),
    })
}

pub(super) trait AssignExt {
    fn assign_from(&mut self, x: &Float, add: u32);
    fn assign_from_ratio(&mut self, a: &Float, b: &Float);
}

impl AssignExt for Float {
    fn assign_from(&mut self, x: &Float, add: u32) {
        use rug::Assign;
        self.assign(x + add);
    }
    fn assign_from_ratio(&mut self, a: &Float, b: &Float) {
        use rug::Assign;
        self.assign(a / b);
    }
}
