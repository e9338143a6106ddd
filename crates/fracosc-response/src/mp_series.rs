//! One double series of the arbitrary-precision closed forms, summed with its absolute
//! majorant, a rounding bound and a truncation estimate.
//!
//! `S_σ(t; λ) = Σ_{j,q≥0} b_{q,j} g_{q,j}` with `e_j = (2−α) j + σ`,
//! `g_{q,j} = t^{q+e_j} / Γ(q+e_j+1)`, `a_{n,j} = (−k/m)^n (−c/m)^j C(n+j, n) / m` and
//! `b_q = λ b_{q−1} + [q even] a_{q/2}` (the paper's double series with `e^{λt}` convolved
//! in, reordered by the power of `t`). For `λ = iω` the recurrence runs on real numbers:
//! `b_q = i^q β_q`, `β_q = ω β_{q−1} + [q even] (−1)^{q/2} a_{q/2}`.
//!
//! Next to every term its absolute majorant `B_q g_q` (`B_q = |λ| B_{q−1} + [q even] |a_{q/2}|`)
//! is summed at 64 bits: their sum `A` is the series of `m s² − c s^α − k` convolved with
//! `e^{|λ| t}`, which grows like `e^{max(s₊, |λ|) t}`, and bounds the rounding error of the
//! summation at precision `p` by `A · 2^{1−p} · K` ([`SeriesSum::rounding_bound`]).

use crate::error::Error;
use crate::mp::OscillatorMp;
use rug::Float;
use rug::ops::Pow;

/// Precision of the absolute majorants (their exponent range is MPFR's, so no overflow).
const LO: u32 = 64;

/// The exponential `e^{λt}` the series is convolved with.
#[derive(Debug, Clone)]
pub(crate) enum Rate {
    /// `λ = 0`
    Zero,
    /// real `λ`
    Real(Float),
    /// `λ = iω`
    Imag(Float),
}

impl Rate {
    /// `|λ|` in f64 (may be `inf` for an absurd rate; the budget refuses those).
    pub(crate) fn abs_f64(&self) -> f64 {
        match self {
            Rate::Zero => 0.0,
            Rate::Real(x) | Rate::Imag(x) => x.to_f64().abs(),
        }
    }
}

/// Stopping limits of one summation.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Limits {
    /// growth rate `max(s₊, |λ|)` (the rows and the powers are summed at least this far)
    pub rate: f64,
    /// terms are dropped once below `2^{−cutoff_bits}` of the majorant sum so far
    pub cutoff_bits: f64,
    /// refuse to sum more than this many terms
    pub max_terms: u64,
}

/// The value of one series with its diagnostics.
#[derive(Debug, Clone)]
pub(crate) struct SeriesSum {
    /// real part of `S_σ`
    pub re: Float,
    /// imaginary part of `S_σ` (zero unless `λ` is imaginary)
    pub im: Float,
    /// sum of the absolute majorants of the terms summed (64 bits, rounded up in effect by
    /// the safety factor of the bound)
    pub abs: Float,
    /// estimate of the dropped tail (the last pair of terms and rows, geometric beyond)
    pub tail: Float,
    /// terms summed
    pub terms: u64,
    /// length of the longest recurrence chain (rounding steps per term)
    pub chain: f64,
    /// precision used
    pub bits: u32,
}

impl SeriesSum {
    /// `2 · 2^{1−p} · (terms + chain + 64) · A`: the summation (`terms · u · A`), the
    /// recurrences (`chain · u` per term) and the rounding of `α`, `λ`, `t^{e}`, `Γ`, doubled.
    pub(crate) fn rounding_bound(&self) -> Float {
        let k = self.terms as f64 + self.chain + 64.0;
        let mut b = Float::with_val(LO, &self.abs) * k;
        b <<= 2i32;
        b >>= self.bits as i32;
        b
    }
}

fn lo(x: &Float) -> Float {
    Float::with_val(LO, x).abs()
}

/// `S_σ(t; λ)` at precision `p`.
pub(crate) fn series(
    osc: &OscillatorMp,
    sigma: i32,
    t: &Float,
    rate: &Rate,
    p: u32,
    limits: Limits,
) -> Result<SeriesSum, Error> {
    let m = Float::with_val(p, osc.m());
    let c = Float::with_val(p, osc.c());
    let k = Float::with_val(p, osc.k());
    let two_minus_a = Float::with_val(p, 2) - osc.alpha();
    let t = Float::with_val(p, t);
    let t_lo = lo(&t);
    let minus_k_over_m = -Float::with_val(p, &k / &m);
    let minus_c_over_m = -Float::with_val(p, &c / &m);
    let kmo_lo = lo(&minus_k_over_m);
    let cmo_lo = lo(&minus_c_over_m);
    let (lam, imag, zero) = match rate {
        Rate::Zero => (Float::with_val(p, 0), false, true),
        Rate::Real(x) => (Float::with_val(p, x), false, x.is_zero()),
        Rate::Imag(x) => (Float::with_val(p, x), true, x.is_zero()),
    };
    let lam_lo = lo(&lam);
    let rate_t = limits.rate * t.to_f64();
    let ln_t = t.to_f64().ln().abs();

    let mut re = Float::with_val(p, 0);
    let mut im = Float::with_val(p, 0);
    let mut abs = Float::with_val(LO, 0);
    let mut tail = Float::with_val(LO, 0);
    let mut terms: u64 = 0;
    let mut chain: f64 = 0.0;
    let mut row_coef = Float::with_val(p, 1) / &m;
    let mut row_coef_lo = lo(&row_coef);
    let mut prev_row = Float::with_val(LO, f64::INFINITY);
    let mut j: u64 = 0;
    let mut term = Float::new(p);
    let mut tmp = Float::new(p);
    let mut tlo = Float::new(LO);
    loop {
        // e_j = (2−α) j + σ; e_j = −1 only for j = 0, σ = −1, where g_0 = 1/Γ(0) = 0
        let e0 = Float::with_val(p, &two_minus_a * j) + sigma;
        let e0f = e0.to_f64();
        let q0: u64 = if e0 == -1 {
            if zero { 2 } else { 1 }
        } else {
            0
        };
        let step: u64 = if zero { 2 } else { 1 };
        let mut a = Float::with_val(p, &row_coef);
        let mut a_lo = row_coef_lo.clone();
        let mut b = Float::with_val(p, 0);
        let mut b_lo = Float::with_val(LO, 0);
        let mut g = Float::new(p);
        let mut g_lo = Float::new(LO);
        let mut row_abs = Float::with_val(LO, 0);
        // majorant of the previous pair of terms (λ ≠ 0) or the previous term (λ = 0)
        let mut prev_pair = Float::with_val(LO, 0);
        let mut last = Float::with_val(LO, 0);
        let mut q: u64 = 0;
        loop {
            if zero {
                // b_q = a_{q/2} at even q
                if q > 0 {
                    let n = q / 2 - 1;
                    a *= &minus_k_over_m;
                    a *= n + j + 1;
                    a /= n + 1;
                    a_lo *= &kmo_lo;
                    a_lo *= n + j + 1;
                    a_lo /= n + 1;
                }
                b.assign_from(&a);
                b_lo.assign_from(&a_lo);
            } else {
                b *= &lam;
                b_lo *= &lam_lo;
                if q % 2 == 0 {
                    let n = q / 2;
                    if imag && n % 2 == 1 {
                        b -= &a;
                    } else {
                        b += &a;
                    }
                    b_lo += &a_lo;
                    a *= &minus_k_over_m;
                    a *= n + j + 1;
                    a /= n + 1;
                    a_lo *= &kmo_lo;
                    a_lo *= n + j + 1;
                    a_lo /= n + 1;
                }
            }
            if q >= q0 {
                if q == q0 {
                    let e = Float::with_val(p, &e0 + q);
                    let gam = Float::with_val(p, &e + 1u32).gamma();
                    g = Float::with_val(p, (&t).pow(&e)) / gam;
                    g_lo = lo(&g);
                }
                term.assign_from(&b);
                term *= &g;
                let to_im = imag && q % 2 == 1;
                let negative = imag && (q % 4 >= 2);
                match (to_im, negative) {
                    (false, false) => re += &term,
                    (false, true) => re -= &term,
                    (true, false) => im += &term,
                    (true, true) => im -= &term,
                }
                tlo.assign_from(&b_lo);
                tlo *= &g_lo;
                abs += &tlo;
                row_abs += &tlo;
                terms += 1;
                let pair = if zero {
                    tlo.clone()
                } else {
                    Float::with_val(LO, &tlo + &last)
                };
                last.assign_from(&tlo);
                let past_peak = (q as f64 + e0f) >= rate_t;
                if (past_peak
                    && negligible_and_halving(&pair, &prev_pair, &abs, limits.cutoff_bits))
                    || (pair.is_zero() && q >= q0 + 2)
                {
                    tail += &pair;
                    let links = (q + 2 * j) as f64 * 3.0
                        + (e0f + q as f64).abs() * (ln_t + (e0f.abs() + q as f64 + 2.0).ln());
                    chain = chain.max(links);
                    break;
                }
                prev_pair = pair;
                if terms > limits.max_terms {
                    return Err(Error::Budget {
                        what: "series terms",
                        planned: terms as f64,
                        limit: limits.max_terms as f64,
                    });
                }
                // g_{q+step}
                tmp.assign_from(&e0);
                tmp += q + 1;
                g *= &t;
                g /= &tmp;
                g_lo *= &t_lo;
                g_lo /= lo(&tmp);
                if zero {
                    tmp += 1u32;
                    g *= &t;
                    g /= &tmp;
                    g_lo *= &t_lo;
                    g_lo /= lo(&tmp);
                }
            }
            q += step;
        }
        // rows: past the growth region, negligible and halving
        let past_peak = (two_minus_a.to_f64() * j as f64) >= rate_t;
        let small_and_halving =
            negligible_and_halving(&row_abs, &prev_row, &abs, limits.cutoff_bits);
        // a zero row ends the sum when c = 0 (rows j ≥ 1 vanish); row 0 of G'' vanishes for k = 0
        if (past_peak && small_and_halving) || (row_abs.is_zero() && j >= 1) {
            tail += &row_abs;
            break;
        }
        prev_row = row_abs;
        j += 1;
        row_coef *= &minus_c_over_m;
        row_coef_lo *= &cmo_lo;
    }
    Ok(SeriesSum {
        re,
        im,
        abs,
        tail,
        terms,
        chain,
        bits: p,
    })
}

trait AssignFrom {
    fn assign_from(&mut self, other: &Float);
}

impl AssignFrom for Float {
    fn assign_from(&mut self, other: &Float) {
        use rug::Assign;
        self.assign(other);
    }
}

/// The stopping test shared by terms and rows: `x` is below `2^(−cutoff_bits)` of the running
/// absolute sum and at most half of the previous one.
fn negligible_and_halving(x: &Float, prev: &Float, abs: &Float, cutoff_bits: f64) -> bool {
    let mut th = Float::with_val(LO, abs);
    th >>= cutoff_bits.min(1e9) as i32;
    let mut half = prev.clone();
    half >>= 1i32;
    *x <= th && *x <= half
}
