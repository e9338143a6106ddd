//! Resonance: the interior maximum of `|H|`, `|iωH|` or `|ω²H|`, its value, the half-power
//! points and the equivalent damping ratio, from the roots of the exact derivative.
//!
//! The derivative of `|P(iω)|² ω^{−2p}` has the sign of the generalized polynomial
//! `g_p(ω) = ω D(ω) − p Q(ω)` (`Q = |P|²`, `D = Q'/2`), whose terms are `a ω^{n + jα}`. By
//! Descartes' rule of signs for real exponents its positive roots are at most its sign
//! changes (0, 1 or 2 here); with 2, multiplying by `ω^{−e}` for the first exponent `e` of the
//! middle sign block leaves a function whose `ω d/dω` has one sign change, so it has one
//! extremum `ω*` and every root is bracketed in a monotone interval. Roots are found by
//! bisection in `ln ω` on rug values with a rounding bound on each sign, so the bracket is
//! certain; the whole computation runs at two precisions and must agree.

use crate::mp::{Exact, bits_for, check_digits};
use crate::{Error, Oscillator, OscillatorMp};
use rug::Float;
use std::cmp::Ordering;

/// Which frequency response the peak is sought of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Response {
    /// `|H(iω)|` (receptance).
    Displacement,
    /// `|iω H(iω)|` (mobility).
    Velocity,
    /// `|ω² H(iω)|` (accelerance).
    Acceleration,
}

impl Response {
    fn power(self) -> i32 {
        match self {
            Response::Displacement => 0,
            Response::Velocity => 1,
            Response::Acceleration => 2,
        }
    }
}

/// A resonance in f64 (see [`resonance`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resonance {
    /// Frequency of the interior maximum.
    pub omega_peak: f64,
    /// The maximum value (of `|H|`, `|iωH|` or `|ω²H|`).
    pub abs_peak: f64,
    /// The largest ω below the peak where the squared modulus is half the peak's, `None` if
    /// the response stays above that level down to ω = 0.
    pub half_power_low: Option<f64>,
    /// The smallest ω above the peak where the squared modulus is half the peak's, `None`
    /// if the response stays above that level to ω = ∞.
    pub half_power_high: Option<f64>,
    /// `c_eq/(2√(m k_eq))` at the peak (displacement only; `None` where `k_eq ≤ 0`).
    pub zeta_eq: Option<f64>,
}

/// A resonance in arbitrary precision (see [`resonance_mp`]).
#[derive(Debug, Clone, PartialEq)]
pub struct ResonanceMp {
    /// Frequency of the interior maximum.
    pub omega_peak: Float,
    /// The maximum value.
    pub abs_peak: Float,
    /// Lower half-power point.
    pub half_power_low: Option<Float>,
    /// Upper half-power point.
    pub half_power_high: Option<Float>,
    /// Equivalent damping ratio at the peak (displacement only).
    pub zeta_eq: Option<Float>,
}

/// The peak of `|H|` (or of the velocity / acceleration response) in f64.
///
/// Computed by [`resonance_mp`] at 20 digits from the exact f64 parameters and rounded.
///
/// # Errors
/// [`Error::Unbounded`] for `c = 0`, `k > 0` (the peak is infinite);
/// [`Error::NotConverged`] if the peak is so close to vanishing (a near-double root) that
/// the precision cap is reached.
///
/// # Accuracy
/// Every value ≤ 1e-19 relative before rounding, so within 1 ulp (tested against mpmath's
/// `findroot`, tests/data/frequency.json).
///
/// # Examples
/// ```
/// use fracosc_frequency::{resonance, Oscillator, Response};
/// // viscous: ω_peak = √(k/m − c²/(2m²))
/// let r = resonance(&Oscillator::new(1.0, 0.2, 1.0, 1.0)?, Response::Displacement)?.expect("a peak");
/// assert!((r.omega_peak - 0.98f64.sqrt()).abs() < 2e-16);
/// assert!((r.zeta_eq.expect("k_eq > 0") - 0.1).abs() < 1e-16);
/// // heavily damped: |H| decreases monotonically
/// assert!(resonance(&Oscillator::new(1.0, 2.0, 1.0, 1.0)?, Response::Displacement)?.is_none());
/// # Ok::<(), fracosc_frequency::Error>(())
/// ```
///
/// # References
/// docs/theory.md, "Resonance".
pub fn resonance(osc: &Oscillator, response: Response) -> Result<Option<Resonance>, Error> {
    let e = Exact::from_f64(osc.m(), osc.c(), osc.k(), osc.alpha());
    let r = solve_verified(&e, response, 20)?;
    Ok(r.map(|r| Resonance {
        omega_peak: r.omega_peak.to_f64(),
        abs_peak: r.abs_peak.to_f64(),
        half_power_low: r.half_power_low.map(|x| x.to_f64()),
        half_power_high: r.half_power_high.map(|x| x.to_f64()),
        zeta_eq: r.zeta_eq.map(|x| x.to_f64()),
    }))
}

/// The peak to `digits` digits in arbitrary precision; `None` when the response has no
/// interior maximum.
///
/// # Errors
/// [`Error::InvalidDigits`]; [`Error::Unbounded`] for `c = 0`, `k > 0`;
/// [`Error::NotConverged`] at the precision cap (near-double root).
///
/// # Accuracy
/// Roots bracketed with certain signs to `2^{−(bits+12)}` relative, values at two precisions
/// agreeing to `digits` digits.
///
/// # Examples
/// ```
/// use fracosc_frequency::{resonance_mp, Response};
/// use fracosc_green::mp::OscillatorMp;
/// use rug::Float;
/// let f = |x: f64| Float::with_val(64, x);
/// let osc = OscillatorMp::new(f(1.0), f(0.2), f(1.0), f(1.0))?;
/// let r = resonance_mp(&osc, Response::Velocity, 30)?.expect("a peak");
/// assert!((r.omega_peak - 1u32).abs() < 1e-30); // the mobility peaks at √(k/m)
/// # Ok::<(), fracosc_frequency::Error>(())
/// ```
pub fn resonance_mp(
    osc: &OscillatorMp,
    response: Response,
    digits: u32,
) -> Result<Option<ResonanceMp>, Error> {
    solve_verified(&Exact::from_mp(osc), response, digits)
}

fn solve_verified(
    e: &Exact,
    response: Response,
    digits: u32,
) -> Result<Option<ResonanceMp>, Error> {
    check_digits(digits)?;
    if e.c.is_zero() && !e.k.is_zero() {
        return Err(Error::Unbounded {
            quantity: "the resonance peak",
            why: "with c = 0, |H| is infinite at omega = sqrt(k/m)".into(),
        });
    }
    let bits = bits_for(digits) + 12;
    let v = crate::mp::verified("resonance", digits, |prec| {
        let mut prec = prec;
        loop {
            match solve(e, response, bits, prec) {
                Ok(None) => return Ok(vec![None; 5]),
                Ok(Some(r)) => {
                    return Ok(vec![
                        Some(r.omega_peak),
                        Some(r.abs_peak),
                        r.half_power_low,
                        r.half_power_high,
                        r.zeta_eq,
                    ]);
                }
                Err(Uncertain) if prec < MAX_BITS => prec *= 2,
                Err(Uncertain) => {
                    return Err(Error::NotConverged {
                        what: "resonance",
                        detail: format!(
                            "a sign stays below the rounding bound at {MAX_BITS} bits (the peak nearly vanishes)"
                        ),
                    });
                }
            }
        }
    })?;
    let mut it = v.into_iter();
    let omega_peak = it.next().flatten();
    let abs_peak = it.next().flatten();
    match (omega_peak, abs_peak) {
        (Some(omega_peak), Some(abs_peak)) => Ok(Some(ResonanceMp {
            omega_peak,
            abs_peak,
            half_power_low: it.next().flatten(),
            half_power_high: it.next().flatten(),
            zeta_eq: it.next().flatten(),
        })),
        _ => Ok(None),
    }
}

/// Precision cap of the sign ladder.
const MAX_BITS: u32 = 1 << 14;

/// A sign could not be decided at this precision.
#[derive(Debug)]
struct Uncertain;

/// `a ω^{n + jα}`.
#[derive(Debug, Clone)]
struct Term {
    a: Float,
    n: i32,
    j: i32,
}

/// A generalized polynomial `Σ a ω^{n + jα}` with merged exponents, sorted by exponent.
#[derive(Debug, Clone)]
struct Poly {
    terms: Vec<Term>,
    alpha: Float,
}

impl Poly {
    fn new(raw: Vec<Term>, alpha: &Float) -> Poly {
        let mut p = Poly {
            terms: Vec::new(),
            alpha: alpha.clone(),
        };
        for t in raw {
            if t.a.is_zero() {
                continue;
            }
            if let Some(s) = p
                .terms
                .iter_mut()
                .find(|s| p_cmp(&p.alpha, s, &t) == Ordering::Equal)
            {
                let prec = s.a.prec().max(t.a.prec());
                s.a = Float::with_val(prec, &s.a + &t.a);
            } else {
                p.terms.push(t);
            }
        }
        p.terms.retain(|t| !t.a.is_zero());
        let alpha = p.alpha.clone();
        p.terms.sort_by(|x, y| p_cmp(&alpha, x, y));
        p
    }

    /// The exponent `n + jα` at `prec` bits.
    fn exponent(&self, t: &Term, prec: u32) -> Float {
        Float::with_val(prec, &self.alpha * t.j) + t.n
    }

    /// Number of sign changes of the coefficients (in exponent order).
    fn sign_changes(&self) -> usize {
        self.terms
            .windows(2)
            .filter(|w| w[0].a.is_sign_positive() != w[1].a.is_sign_positive())
            .count()
    }

    /// `ω d/dω` of the polynomial.
    fn omega_deriv(&self, prec: u32) -> Poly {
        let raw = self
            .terms
            .iter()
            .map(|t| Term {
                a: Float::with_val(prec, &t.a * self.exponent(t, prec + 64)),
                n: t.n,
                j: t.j,
            })
            .collect();
        Poly::new(raw, &self.alpha)
    }

    /// The polynomial times `ω^{−(n + jα)}`.
    fn shifted(&self, n: i32, j: i32) -> Poly {
        let raw = self
            .terms
            .iter()
            .map(|t| Term {
                a: t.a.clone(),
                n: t.n - n,
                j: t.j - j,
            })
            .collect();
        Poly::new(raw, &self.alpha)
    }

    /// Value at `w` and the sign if it is certain (rounding bound below |value|).
    fn eval(&self, w: &Float, prec: u32) -> (Float, Option<bool>) {
        let mut sum = Float::with_val(prec, 0);
        let mut abs = Float::with_val(64, 0);
        for t in &self.terms {
            let e = self.exponent(t, prec + 64);
            let p = Float::with_val(prec, rug::ops::Pow::pow(w, &e));
            let term = Float::with_val(prec, &p * &t.a);
            abs += Float::with_val(64, term.abs_ref());
            sum += &term;
        }
        let n = self.terms.len() as u32 + 4;
        let bound = (abs * (8 * n)) >> prec;
        let sign = if Float::with_val(64, sum.abs_ref()) > bound {
            Some(sum.is_sign_positive())
        } else {
            None
        };
        (sum, sign)
    }

    fn sign_at_zero(&self) -> Option<bool> {
        self.terms.first().map(|t| t.a.is_sign_positive())
    }
    fn sign_at_inf(&self) -> Option<bool> {
        self.terms.last().map(|t| t.a.is_sign_positive())
    }
}

/// Exact order of the exponents of two terms.
fn p_cmp(alpha: &Float, x: &Term, y: &Term) -> Ordering {
    // (n_x − n_y) + (j_x − j_y) α, exact at this precision (small integers)
    let d = Float::with_val(alpha.prec() + 16, alpha * (x.j - y.j)) + (x.n - y.n);
    d.partial_cmp(&0).unwrap_or(Ordering::Equal)
}

/// Where to look first: a power of two near the spring–mass or damper–mass scale.
fn scale(e: &Exact, prec: u32) -> Float {
    let mut w = if !e.k.is_zero() {
        Float::with_val(prec, &e.k / &e.m).sqrt()
    } else if !e.c.is_zero() {
        let inv = Float::with_val(prec, 2u32 - Float::with_val(prec, &e.alpha)).recip();
        rug::ops::Pow::pow(Float::with_val(prec, &e.c / &e.m), inv)
    } else {
        Float::with_val(prec, 1)
    };
    if !w.is_normal() {
        w = Float::with_val(prec, 1);
    }
    w
}

/// A root of `p` in a bracket where it is monotone, as `[lo, hi]` in `ω` with certain,
/// opposite signs at the ends, `hi/lo − 1 ≤ 2^{−bits}`. `lo = None` means ω → 0, `hi = None`
/// means ω → ∞; the limit signs must differ (the caller checks).
fn root(
    p: &Poly,
    lo: Option<&Float>,
    hi: Option<&Float>,
    start: &Float,
    bits: u32,
    prec: u32,
) -> Result<Float, Uncertain> {
    let want_lo = match lo {
        Some(w) => p.eval(w, prec).1.ok_or(Uncertain)?,
        None => p.sign_at_zero().ok_or(Uncertain)?,
    };
    // work in t = ln ω
    let ln = |w: &Float| Float::with_val(prec, w.ln_ref());
    let mut t_lo = lo.map(ln);
    let mut t_hi = hi.map(ln);
    let mut t0 = match (&t_lo, &t_hi) {
        (Some(a), Some(b)) => Float::with_val(prec, a + b) / 2u32,
        (Some(a), None) => Float::with_val(prec, a + 1u32),
        (None, Some(b)) => Float::with_val(prec, b - 1u32),
        (None, None) => ln(start),
    };
    let sign_at = |t: &Float| -> Result<bool, Uncertain> {
        let w = Float::with_val(prec, t.exp_ref());
        p.eval(&w, prec).1.ok_or(Uncertain)
    };
    // expand an open end until the sign is reached
    if t_lo.is_none() || t_hi.is_none() {
        // the start may sit on the root itself (e.g. ω = √(k/m) exactly): step off it
        let mut s0 = sign_at(&t0);
        for off in [0.125f64, -0.25, 0.5] {
            if s0.is_ok() {
                break;
            }
            let t = Float::with_val(prec, &t0 + off);
            let inside =
                t_lo.as_ref().is_none_or(|a| &t > a) && t_hi.as_ref().is_none_or(|b| &t < b);
            if inside {
                t0 = t;
                s0 = sign_at(&t0);
            }
        }
        let s0 = s0?;
        let mut step = Float::with_val(prec, 1);
        if s0 == want_lo {
            // the root is above t0
            t_lo = Some(t0.clone());
            if t_hi.is_none() {
                loop {
                    let t = Float::with_val(prec, &t0 + &step);
                    if sign_at(&t)? != want_lo {
                        t_hi = Some(t);
                        break;
                    }
                    t_lo = Some(t);
                    step *= 2u32;
                    if step > 1e7 {
                        return Err(Uncertain);
                    }
                }
            }
        } else {
            t_hi = Some(t0.clone());
            if t_lo.is_none() {
                loop {
                    let t = Float::with_val(prec, &t0 - &step);
                    if sign_at(&t)? == want_lo {
                        t_lo = Some(t);
                        break;
                    }
                    t_hi = Some(t);
                    step *= 2u32;
                    if step > 1e7 {
                        return Err(Uncertain);
                    }
                }
            }
        }
    }
    let (mut a, mut b) = match (t_lo, t_hi) {
        (Some(a), Some(b)) => (a, b),
        _ => return Err(Uncertain),
    };
    let tol = Float::with_val(prec, 1) >> bits;
    for _ in 0..(4 * bits + 400) {
        if Float::with_val(prec, &b - &a) <= tol {
            let w = Float::with_val(prec, &a + &b) / 2u32;
            return Ok(w.exp());
        }
        // the midpoint, or a quarter point when the midpoint's sign is within rounding
        let width = Float::with_val(prec, &b - &a);
        let mut decided = None;
        for frac in [0.5f64, 0.25, 0.75] {
            let t = Float::with_val(prec, &a + Float::with_val(prec, &width * frac));
            if let Ok(s) = sign_at(&t) {
                decided = Some((t, s));
                break;
            }
        }
        let (mid, s) = decided.ok_or(Uncertain)?;
        if s == want_lo {
            a = mid;
        } else {
            b = mid;
        }
    }
    Err(Uncertain)
}

/// The terms of `ω D − p Q` (sign of the derivative of `Q ω^{−2p}`, up to a positive factor).
fn derivative_poly(e: &Exact, p: i32, prec: u32) -> Poly {
    let (_, cos) = e.sin_cos(prec);
    let (m, c, k) = (&e.m, &e.c, &e.k);
    let al = Float::with_val(e.alpha.prec() + 8, &e.alpha);
    let f = |x: Float| x;
    let pf = p;
    let ck = Float::with_val(prec, c * k) * &cos;
    let cm = Float::with_val(prec, c * m) * &cos;
    let raw = vec![
        Term {
            a: f(Float::with_val(prec, k * k) * (-pf)),
            n: 0,
            j: 0,
        },
        Term {
            a: Float::with_val(prec, m * k) * (2 * (pf - 1)),
            n: 2,
            j: 0,
        },
        Term {
            a: Float::with_val(prec, m * m) * (2 - pf),
            n: 4,
            j: 0,
        },
        Term {
            a: ck * Float::with_val(prec, &al - 2 * pf),
            n: 0,
            j: 1,
        },
        Term {
            a: cm * Float::with_val(prec, Float::with_val(prec, (2 * pf - 2) as f64) - &al),
            n: 2,
            j: 1,
        },
        Term {
            a: Float::with_val(prec, c * c) * Float::with_val(prec, &al - pf),
            n: 0,
            j: 2,
        },
    ];
    Poly::new(raw, &e.alpha)
}

/// The terms of `Q = |P(iω)|²`.
fn q_terms(e: &Exact, prec: u32) -> Vec<Term> {
    let (_, cos) = e.sin_cos(prec);
    let (m, c, k) = (&e.m, &e.c, &e.k);
    let ck = Float::with_val(prec, c * k) * &cos;
    let cm = Float::with_val(prec, c * m) * &cos;
    vec![
        Term {
            a: Float::with_val(prec, k * k),
            n: 0,
            j: 0,
        },
        Term {
            a: Float::with_val(prec, m * k) * (-2i32),
            n: 2,
            j: 0,
        },
        Term {
            a: Float::with_val(prec, m * m),
            n: 4,
            j: 0,
        },
        Term {
            a: ck * 2u32,
            n: 0,
            j: 1,
        },
        Term {
            a: cm * (-2i32),
            n: 2,
            j: 1,
        },
        Term {
            a: Float::with_val(prec, c * c),
            n: 0,
            j: 2,
        },
    ]
}

/// Roots of `g` (at most two), each with the direction of the sign change (`true`: − → +).
fn roots_of(
    g: &Poly,
    start: &Float,
    bits: u32,
    prec: u32,
) -> Result<Vec<(Float, bool)>, Uncertain> {
    let (Some(s0), Some(s_inf)) = (g.sign_at_zero(), g.sign_at_inf()) else {
        return Ok(Vec::new());
    };
    match g.sign_changes() {
        0 => Ok(Vec::new()),
        1 => Ok(vec![(root(g, None, None, start, bits, prec)?, !s0)]),
        2 => {
            // first exponent of the middle sign block
            let idx = g
                .terms
                .windows(2)
                .position(|w| w[0].a.is_sign_positive() != w[1].a.is_sign_positive())
                .map_or(0, |i| i + 1);
            let t = &g.terms[idx];
            let gt = g.shifted(t.n, t.j);
            let dg = gt.omega_deriv(prec);
            if dg.sign_changes() != 1 {
                return Err(Uncertain);
            }
            let w_star = root(&dg, None, None, start, bits, prec)?;
            let mid_sign = !s0;
            let (_, s) = gt.eval(&w_star, prec);
            match s {
                None => Err(Uncertain),
                Some(s) if s != mid_sign => Ok(Vec::new()),
                Some(_) => {
                    let r1 = root(&gt, None, Some(&w_star), start, bits, prec)?;
                    let r2 = root(&gt, Some(&w_star), None, start, bits, prec)?;
                    debug_assert_eq!(s0, s_inf);
                    Ok(vec![(r1, !s0), (r2, s0)])
                }
            }
        }
        _ => Err(Uncertain),
    }
}

/// One attempt at working precision `prec`, roots to `2^{−bits}`.
fn solve(
    e: &Exact,
    response: Response,
    bits: u32,
    prec: u32,
) -> Result<Option<ResonanceMp>, Uncertain> {
    let p = response.power();
    let g = derivative_poly(e, p, prec);
    let start = scale(e, prec);
    let roots = roots_of(&g, &start, bits, prec)?;
    let Some(ip) = roots.iter().position(|(_, up)| *up) else {
        return Ok(None);
    };
    let wp = roots[ip].0.clone();
    // the neighbouring critical points bound the monotone intervals
    let below = roots[..ip].last().map(|r| r.0.clone());
    let above = roots.get(ip + 1).map(|r| r.0.clone());
    // Q ω^{−2p} and the half-power function h = Q ω^{−2p} − 2 (Q ω^{−2p})(ω_p)
    let qp = Poly::new(q_terms(e, prec), &e.alpha).shifted(2 * p, 0);
    let (qv, _) = qp.eval(&wp, prec);
    if !qv.is_sign_positive() || qv.is_zero() {
        return Err(Uncertain);
    }
    let abs_peak = Float::with_val(prec, qv.sqrt_ref()).recip();
    let mut raw = qp.terms.clone();
    raw.push(Term {
        a: Float::with_val(prec, &qv * -2i32),
        n: 0,
        j: 0,
    });
    let h = Poly::new(raw, &e.alpha);
    // below the peak: h decreases on (below, ω_p) to −Q_p < 0
    let low_exists = match &below {
        Some(w) => h.eval(w, prec).1.ok_or(Uncertain)?,
        None => h.sign_at_zero().ok_or(Uncertain)?,
    };
    let half_power_low = if low_exists {
        Some(root(&h, below.as_ref(), Some(&wp), &wp, bits, prec)?)
    } else {
        None
    };
    let high_exists = match &above {
        Some(w) => h.eval(w, prec).1.ok_or(Uncertain)?,
        None => h.sign_at_inf().ok_or(Uncertain)?,
    };
    let half_power_high = if high_exists {
        Some(root(&h, Some(&wp), above.as_ref(), &wp, bits, prec)?)
    } else {
        None
    };
    let zeta_eq = if p == 0 { zeta(e, &wp, prec) } else { None };
    Ok(Some(ResonanceMp {
        omega_peak: wp,
        abs_peak,
        half_power_low,
        half_power_high,
        zeta_eq,
    }))
}

/// `c_eq/(2√(m k_eq))` at ω, `None` where `k_eq ≤ 0`.
fn zeta(e: &Exact, w: &Float, prec: u32) -> Option<Float> {
    let (s, c) = e.sin_cos(prec);
    let d = e.damper(w, prec);
    let k_eq = Float::with_val(prec, &e.k + Float::with_val(prec, &d * &c));
    if !k_eq.is_sign_positive() || k_eq.is_zero() {
        return None;
    }
    let c_eq = Float::with_val(prec, &d * &s) / w;
    let den = Float::with_val(prec, &e.m * &k_eq).sqrt() * 2u32;
    Some(c_eq / den)
}
