//! Closed forms in arbitrary precision (MPFR through `rug`): the paper's double series with
//! the exponential or harmonic force integrated term by term (Eq. 25, 29–30 corrected), summed
//! at a working precision planned from the largest term and checked after summation.
//!
//! Every quantity is one series
//! `S_σ(t; λ) = Σ_{n,j≥0} (−1)^{n+j} C(n+j, n) k^n c^j / m^{n+j+1} · t^e e_{e+1}(λt)`,
//! `e = 2n + (2−α)j + σ`, `e_b(z) = Σ_l z^l / Γ(b+l) = ₁F₁(1; b; z)/Γ(b)`:
//! `G = S_1(t; 0)`, `G' = S_0`, `G'' = S_{−1}`, `∫G = S_2`, and for `f = e^{λt}`
//! `y = S_2(t; λ)`, `ẏ = S_1(t; λ)`. Within a row `j`, `E_n = t^{e_n} e_{e_n+1}(λt)` obeys
//! `E_n = t^{e_n}/Γ(e_n+1) · (1 + λt/(e_n+1)) + λ² E_{n+1}`, summed backward.

use crate::error::Error;
use crate::force::HarmonicKind;
use crate::options::Derivative;
use rug::ops::Pow;
use rug::{Complex, Float};

/// Largest number of digits the arbitrary-precision path accepts.
pub const MAX_DIGITS: u32 = 10_000;

/// The oscillator with arbitrary-precision parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct OscillatorMp {
    m: Float,
    c: Float,
    k: Float,
    alpha: Float,
}

impl OscillatorMp {
    /// Validates `m > 0`, `c ≥ 0`, `k ≥ 0` (not both zero), `0 < α < 1`.
    ///
    /// # Errors
    /// [`Error::Parameter`] naming the first bad parameter.
    ///
    /// # Examples
    /// ```
    /// use rug::Float;
    /// let o = fracosc_response::OscillatorMp::new(
    ///     Float::with_val(200, 1), Float::with_val(200, 20), Float::with_val(200, 400),
    ///     Float::with_val(200, rug::float::Constant::Pi) / 4u32)?;
    /// assert_eq!(o.k().to_f64(), 400.0);
    /// # Ok::<(), fracosc_response::Error>(())
    /// ```
    pub fn new(m: Float, c: Float, k: Float, alpha: Float) -> Result<OscillatorMp, Error> {
        // validation is shared with the f64 oscillator on the rounded values, plus exact checks
        let check =
            crate::kernel::Oscillator::new(m.to_f64(), c.to_f64(), k.to_f64(), alpha.to_f64());
        check?;
        if !(alpha > 0 && alpha < 1) || m <= 0 || c < 0 || k < 0 {
            return Err(Error::Parameter {
                name: "alpha",
                value: alpha.to_f64(),
                allowed: "0 < alpha < 1 exactly, m > 0, c >= 0, k >= 0",
            });
        }
        Ok(OscillatorMp { m, c, k, alpha })
    }
    /// `m`.
    pub fn m(&self) -> &Float {
        &self.m
    }
    /// `c`.
    pub fn c(&self) -> &Float {
        &self.c
    }
    /// `k`.
    pub fn k(&self) -> &Float {
        &self.k
    }
    /// `α`.
    pub fn alpha(&self) -> &Float {
        &self.alpha
    }
}

/// Forces with closed forms, arbitrary-precision parameters.
#[derive(Debug, Clone, PartialEq)]
pub enum ForceMp {
    /// no force
    None,
    /// `h^(v t + θ)`, `h > 0`
    Exp {
        /// base
        h: Float,
        /// rate
        v: Float,
        /// offset
        theta: Float,
    },
    /// `A sin ωt` or `A cos ωt`
    Harmonic {
        /// sin or cos
        kind: HarmonicKind,
        /// `ω`
        omega: Float,
        /// `A`
        amplitude: Float,
    },
}

/// Result of [`solve_mp`].
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseMp {
    /// `y(t)`, correct to the digits asked for (relative)
    pub y: Vec<Float>,
    /// `ẏ(t)`
    pub ydot: Vec<Float>,
    /// series terms summed per point
    pub terms: Vec<usize>,
    /// working precision used per point, bits
    pub working_bits: Vec<u32>,
}

/// Sum of one series with diagnostics.
struct SeriesSum {
    value: Complex,
    /// log2 of the largest term (bound)
    max_term: f64,
    terms: usize,
}

/// `log2 |x|` up to one unit (−∞ for 0).
fn log2mag(x: &Float) -> f64 {
    x.get_exp().map_or(f64::NEG_INFINITY, f64::from)
}

/// `S_σ(t; λ)` at precision `bits`; terms below `2^{−cutoff}` times the largest term so far are
/// dropped once the terms decrease.
fn series(
    osc: &OscillatorMp,
    sigma: i32,
    t: &Float,
    lambda: &Complex,
    bits: u32,
    cutoff: f64,
) -> Result<SeriesSum, Error> {
    let p = bits;
    let m = Float::with_val(p, &osc.m);
    let c = Float::with_val(p, &osc.c);
    let k = Float::with_val(p, &osc.k);
    let two_minus_a = Float::with_val(p, 2) - &osc.alpha;
    let t = Float::with_val(p, t);
    let t2 = Float::with_val(p, &t * &t);
    let lam = Complex::with_val(p, lambda);
    let lam2 = Complex::with_val(p, &lam * &lam);
    let lam_t = Complex::with_val(p, &lam * &t);
    let zero_lambda = lam.real().is_zero() && lam.imag().is_zero();
    // log2 of the ₁F₁ factor's bound (1 + |λt|) e^{max(Re λt, 0)}
    let growth = (lam.real().to_f64().max(0.0) * t.to_f64()) * std::f64::consts::LOG2_E
        + (1.0 + Complex::with_val(53, &lam_t).abs().real().to_f64()).log2();
    let mut total = Complex::with_val(p, 0);
    let mut max_term = f64::NEG_INFINITY;
    let mut terms = 0usize;
    let mut row_max_prev = f64::INFINITY;
    let mut j: u64 = 0;
    let max_rows = 10_000_000u64;
    // (−c/m)^j / m, updated per row
    let mut row_coef = Float::with_val(p, 1) / &m;
    let minus_c_over_m = -Float::with_val(p, &c / &m);
    let minus_k_over_m = -Float::with_val(p, &k / &m);
    loop {
        // e_0 = (2−α) j + σ
        let e0 = Float::with_val(p, &two_minus_a * j) + sigma;
        let skip_first = e0 == -1;
        // g_n = t^{e_n} / Γ(e_n + 1), a_n coefficient
        let mut n: u64 = if skip_first { 1 } else { 0 };
        let mut a = Float::with_val(p, &row_coef);
        if skip_first {
            // a_{1,j} = a_{0,j} · (−k/m) · (j+1)
            a *= &minus_k_over_m;
            a *= j + 1;
        }
        let mut e = Float::with_val(p, &e0) + 2 * n;
        let mut g = {
            let ep1 = Float::with_val(p, &e + 1u32);
            let gm = ep1.gamma();
            let tp = Float::with_val(p, t.clone().pow(&e));
            tp / gm
        };
        // forward: collect (a_n, g_n, e_n) until negligible
        let mut row: Vec<(Float, Float, Float)> = Vec::new();
        let mut last_mag = f64::INFINITY;
        let mut row_max = f64::NEG_INFINITY;
        loop {
            let mag = log2mag(&Float::with_val(53, &a * &g)) + growth;
            row_max = row_max.max(mag);
            max_term = max_term.max(mag);
            let threshold = max_term - cutoff;
            row.push((a.clone(), g.clone(), e.clone()));
            terms += 1;
            if (mag < threshold && mag <= last_mag) || mag == f64::NEG_INFINITY {
                break;
            }
            if terms > 50_000_000 {
                return Err(Error::NotConverged {
                    what: "double series (terms)",
                    steps: terms,
                    estimate: mag,
                    wanted: threshold,
                });
            }
            last_mag = mag;
            // advance n → n+1
            a *= &minus_k_over_m;
            a *= n + j + 1;
            a /= n + 1;
            let den = Float::with_val(p, &e + 1u32) * Float::with_val(p, &e + 2u32);
            g *= &t2;
            g /= &den;
            e += 2u32;
            n += 1;
        }
        // backward: E_n = g_n (1 + λt/(e_n+1)) + λ² E_{n+1}
        let mut en = Complex::with_val(p, 0);
        let mut row_sum = Complex::with_val(p, 0);
        if zero_lambda {
            for (a, g, _) in row.iter() {
                row_sum += Complex::with_val(p, a * g);
            }
        } else {
            let mut es: Vec<Complex> = Vec::with_capacity(row.len());
            for (_, g, e) in row.iter().rev() {
                let ep1 = Float::with_val(p, e + 1u32);
                let fac = Complex::with_val(p, &lam_t / &ep1) + 1u32;
                let next = Complex::with_val(p, &lam2 * &en);
                en = Complex::with_val(p, &fac * g) + next;
                es.push(en.clone());
            }
            es.reverse();
            for ((a, _, _), en) in row.iter().zip(&es) {
                row_sum += Complex::with_val(p, en * a);
            }
        }
        total += &row_sum;
        // rows: stop when past the peak and the whole row is negligible
        if row_max < max_term - cutoff && row_max <= row_max_prev {
            break;
        }
        row_max_prev = row_max;
        j += 1;
        if j > max_rows {
            return Err(Error::NotConverged {
                what: "double series (rows)",
                steps: j as usize,
                estimate: row_max,
                wanted: max_term - cutoff,
            });
        }
        // C(n+j, n) = 1 at n = 0; the binomial grows through the n-recurrence
        row_coef *= &minus_c_over_m;
    }
    Ok(SeriesSum {
        value: total,
        max_term,
        terms,
    })
}

/// Positive root of `m s² = c s^α + k` (growth rate of the sum of absolute terms).
fn s_plus(m: f64, c: f64, k: f64, alpha: f64) -> f64 {
    let mut s = (k / m).sqrt() + (c / m).powf(1.0 / (2.0 - alpha)) + 1.0;
    for _ in 0..200 {
        let f = m * s * s - c * s.powf(alpha) - k;
        let d = 2.0 * m * s - c * alpha * s.powf(alpha - 1.0);
        let ds = f / d;
        s -= ds;
        if ds.abs() < 1e-14 * s {
            break;
        }
    }
    s
}

/// `y`, `ẏ` in arbitrary precision for closed-form forces, `digits` significant digits.
///
/// `y = m y0 G' + m y1 G + Σ a_i S_2(t; λ_i)` (RL; Caputo: `y0 (1 − k ∫G)` for the `y0` term)
/// with the force written as `Σ a_i e^{λ_i t}` (`h^{vt+θ} = h^θ e^{v ln h · t}`,
/// `cos ωt = Re e^{iωt}`, `sin ωt = Im e^{iωt}`).
///
/// # Errors
/// [`Error::Digits`] unless `1 ≤ digits ≤ MAX_DIGITS`; [`Error::Time`] for a negative time;
/// [`Error::NotConverged`] when the series or the precision plan fails.
///
/// # Accuracy
/// Working precision `digits + log10(max term / |result|) + 10` digits, re-planned (up to 4
/// times) until the rounding bound `terms · max term · 2^{−p}` is below `10^{−digits−2} |result|`;
/// agrees with `tests/reference/response.json` to all 40 reference digits (tests).
///
/// # Examples
/// ```
/// use fracosc_response::{solve_mp, Derivative, ForceMp, OscillatorMp};
/// use rug::Float;
/// let p = 256;
/// let osc = OscillatorMp::new(Float::with_val(p, 1), Float::with_val(p, 20), Float::with_val(p, 400),
///     Float::with_val(p, rug::float::Constant::Pi) / 4u32)?;
/// let e = Float::with_val(p, 1).exp();
/// let f = ForceMp::Exp { h: e, v: Float::with_val(p, -6), theta: Float::with_val(p, 0) };
/// let zero = Float::with_val(p, 0);
/// let r = solve_mp(&osc, &zero, &zero, Derivative::RiemannLiouville, &f, &[Float::with_val(p, 0.5)], 30)?;
/// let want = Float::with_val(p, Float::parse("2.0439443087960967722759523321e-4").unwrap());
/// assert!((Float::with_val(p, &r.y[0] - &want) / &want).abs() < 1e-28);
/// # Ok::<(), fracosc_response::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Eq. 17–19, 25, 29–30 (Eq. 29's γ₂ corrected to `3 + 2n + (2−α)j`).
pub fn solve_mp(
    osc: &OscillatorMp,
    y0: &Float,
    y1: &Float,
    derivative: Derivative,
    force: &ForceMp,
    t: &[Float],
    digits: u32,
) -> Result<ResponseMp, Error> {
    if !(1..=MAX_DIGITS).contains(&digits) {
        return Err(Error::Digits {
            digits,
            allowed: "1 <= digits <= 10000",
        });
    }
    for ti in t {
        if !(ti.is_finite() && *ti >= 0) {
            return Err(Error::Time {
                value: ti.to_f64(),
                allowed: "a finite time t >= 0",
            });
        }
    }
    let sp = s_plus(
        osc.m.to_f64(),
        osc.c.to_f64(),
        osc.k.to_f64(),
        osc.alpha.to_f64(),
    );
    let mut out = ResponseMp {
        y: Vec::with_capacity(t.len()),
        ydot: Vec::with_capacity(t.len()),
        terms: Vec::with_capacity(t.len()),
        working_bits: Vec::with_capacity(t.len()),
    };
    for ti in t {
        let (y, yd, terms, bits) = point(osc, y0, y1, derivative, force, ti, digits, sp)?;
        out.y.push(y);
        out.ydot.push(yd);
        out.terms.push(terms);
        out.working_bits.push(bits);
    }
    Ok(out)
}

#[allow(clippy::too_many_arguments)]
fn point(
    osc: &OscillatorMp,
    y0: &Float,
    y1: &Float,
    derivative: Derivative,
    force: &ForceMp,
    t: &Float,
    digits: u32,
    sp: f64,
) -> Result<(Float, Float, usize, u32), Error> {
    let out_bits = ((f64::from(digits) * std::f64::consts::LOG2_10).ceil() as u32 + 8).max(64);
    let tf = t.to_f64();
    // λ magnitude for the plan
    let (exps_f64_mag, _) = match force {
        ForceMp::None => (0.0, 0),
        ForceMp::Exp { h, v, .. } => ((v.to_f64() * h.to_f64().ln()).abs(), 1),
        ForceMp::Harmonic { omega, .. } => (omega.to_f64().abs(), 2),
    };
    let mut cancel_digits = std::f64::consts::LOG10_E * (sp + exps_f64_mag) * tf + 2.0;
    for _attempt in 0..5 {
        let work_digits = f64::from(digits) + cancel_digits + 10.0;
        let bits = (work_digits * std::f64::consts::LOG2_10).ceil() as u32 + 16;
        if bits > 1 << 24 {
            return Err(Error::NotConverged {
                what: "precision plan (over 16 million bits)",
                steps: 0,
                estimate: cancel_digits,
                wanted: f64::from(digits),
            });
        }
        let r = eval_at(osc, y0, y1, derivative, force, t, bits)?;
        // a posteriori: rounding bound relative to the results
        // digits lost: log10(max term / |result|), for the smaller of |y|, |ẏ| (both are wanted)
        let small = log2mag(&r.y).min(log2mag(&r.yd));
        let small = if small == f64::NEG_INFINITY {
            log2mag(&r.y).max(log2mag(&r.yd))
        } else {
            small
        };
        let ratio = (r.max_term - small) * std::f64::consts::LOG10_2;
        if ratio + 2.0 <= cancel_digits
            || r.max_term == f64::NEG_INFINITY
            || small == f64::NEG_INFINITY
        {
            let y = Float::with_val(out_bits, &r.y);
            let yd = Float::with_val(out_bits, &r.yd);
            return Ok((y, yd, r.terms, bits));
        }
        cancel_digits = ratio + 4.0;
    }
    Err(Error::NotConverged {
        what: "precision plan",
        steps: 5,
        estimate: cancel_digits,
        wanted: f64::from(digits),
    })
}

struct PointValue {
    y: Float,
    yd: Float,
    max_term: f64,
    terms: usize,
}

fn eval_at(
    osc: &OscillatorMp,
    y0: &Float,
    y1: &Float,
    derivative: Derivative,
    force: &ForceMp,
    t: &Float,
    bits: u32,
) -> Result<PointValue, Error> {
    let p = bits;
    let m = Float::with_val(p, &osc.m);
    let mut y = Float::with_val(p, 0);
    let mut yd = Float::with_val(p, 0);
    if t.is_zero() {
        // y(0) = y0, ẏ(0) = y1 under both conventions
        return Ok(PointValue {
            y: Float::with_val(p, y0),
            yd: Float::with_val(p, y1),
            max_term: 0.0,
            terms: 0,
        });
    }
    // terms below 2^{−p−16} of the largest are dropped; the plan makes p cover the
    // cancellation and the result's size
    let cutoff = f64::from(p) + 16.0;
    let mut max_term = f64::NEG_INFINITY;
    let mut terms = 0;
    let zero = Complex::with_val(p, 0);
    let mut add =
        |sigma: i32, lambda: &Complex, coef: &Complex, into_y: bool| -> Result<Complex, Error> {
            let s = series(osc, sigma, t, lambda, p, cutoff)?;
            let _ = into_y;
            max_term = max_term.max(s.max_term + log2mag(coef.clone().abs().real()));
            terms += s.terms;
            Ok(Complex::with_val(p, &s.value * coef))
        };
    // initial conditions
    if !y1.is_zero() {
        let coef = Complex::with_val(p, Float::with_val(p, &m * y1));
        y += add(1, &zero, &coef, true)?.real();
        yd += add(0, &zero, &coef, false)?.real();
    }
    if !y0.is_zero() {
        match derivative {
            Derivative::RiemannLiouville => {
                let coef = Complex::with_val(p, Float::with_val(p, &m * y0));
                y += add(0, &zero, &coef, true)?.real();
                yd += add(-1, &zero, &coef, false)?.real();
            }
            Derivative::Caputo => {
                let k = Float::with_val(p, &osc.k);
                let coef = Complex::with_val(p, Float::with_val(p, -(Float::with_val(p, &k * y0))));
                y += y0;
                if !k.is_zero() {
                    y += add(2, &zero, &coef, true)?.real();
                    yd += add(1, &zero, &coef, false)?.real();
                }
            }
        }
    }
    // forcing Σ a e^{λ t}
    match force {
        ForceMp::None => {}
        ForceMp::Exp { h, v, theta } => {
            let hp = Float::with_val(p, h);
            let lnh = Float::with_val(p, hp.clone().ln());
            let lam = Complex::with_val(p, Float::with_val(p, v * &lnh));
            let a = Complex::with_val(p, Float::with_val(p, hp.pow(Float::with_val(p, theta))));
            y += add(2, &lam, &a, true)?.real();
            yd += add(1, &lam, &a, false)?.real();
        }
        ForceMp::Harmonic {
            kind,
            omega,
            amplitude,
        } => {
            let lam = Complex::with_val(p, (Float::with_val(p, 0), Float::with_val(p, omega)));
            let a = Complex::with_val(p, Float::with_val(p, amplitude));
            let sy = add(2, &lam, &a, true)?;
            let syd = add(1, &lam, &a, false)?;
            match kind {
                HarmonicKind::Cos => {
                    y += sy.real();
                    yd += syd.real();
                }
                HarmonicKind::Sin => {
                    y += sy.imag();
                    yd += syd.imag();
                }
            }
        }
    }
    Ok(PointValue {
        y,
        yd,
        max_term,
        terms,
    })
}
