//! Stationary variances to any number of digits: `σ_y² = 2∫_0^∞ |H|² S dω` and
//! `σ_ẏ² = 2∫_0^∞ ω² |H|² S dω` by tanh-sinh quadrature in rug arithmetic, on the pieces
//! between the f64 path's breakpoints (resonance, half-power points, the oscillator's scales,
//! the PSD's own; consecutive breakpoints at most a factor 2 apart) and on `[b_n, ∞)` mapped
//! by `ω = b_n/u`, verified by two working precisions.
//!
//! Tanh-sinh (`x = a + (b − a)(1 + tanh(π/2 sinh t))/2`, step `h` halved until two levels
//! agree to the working precision) converges like `e^{−c/h}` for integrands analytic inside
//! the interval, including the algebraic endpoint behaviour `ω^α` at `ω = 0` and `u^{2−α}`
//! at `u = 0`; the distance of each node from its endpoint is computed directly, so nodes
//! next to `ω = 0` keep their digits.

pub use crate::from_rest_mp::{
    FROM_REST_COST_BUDGET, FromRestMp, MAX_FROM_REST_DIGITS, MAX_FROM_REST_PANELS, from_rest_mp,
};
use crate::mp::{check_digits, verified};
use crate::random::{breakpoints, finite};
use crate::{Error, Oscillator, OscillatorMp, Psd};
use rug::Float;
use rug::float::Constant;

/// Largest number of digits [`stationary_mp`] accepts (the quadrature's cost grows about
/// like `D² log D` per node and the node count like `D`).
pub const MAX_RANDOM_DIGITS: u32 = 200;

/// Largest number of table rows [`stationary_mp`] integrates (one quadrature per row).
pub const MAX_TABLE_ROWS: usize = 10_000;

/// Deepest tanh-sinh level (step `2^{−level}`).
const MAX_LEVEL: u32 = 14;

/// A two-sided PSD with its parameters as exact rug values.
#[derive(Debug, Clone)]
pub enum PsdMp {
    /// `S(ω) = S0`.
    White {
        /// intensity
        s0: Float,
    },
    /// Kanai–Tajimi ground acceleration (the force is `−m ü_g`, PSD `m² S`):
    /// `S(ω) = S0 (ω_g⁴ + 4ζ_g²ω_g²ω²)/((ω_g² − ω²)² + 4ζ_g²ω_g²ω²)`.
    KanaiTajimi {
        /// intensity
        s0: Float,
        /// ground frequency
        omega_g: Float,
        /// ground damping ratio
        zeta_g: Float,
    },
    /// Linear interpolation between `(ω_i, S_i)`, zero outside (as [`Psd::table`]).
    Table {
        /// increasing frequencies
        omega: Vec<Float>,
        /// values `≥ 0`
        s: Vec<Float>,
    },
}

impl PsdMp {
    /// The f64 PSD of the same kind (checks the values as [`Psd`] does).
    fn to_f64(&self) -> Result<Psd, Error> {
        match self {
            PsdMp::White { s0 } => Psd::white(s0.to_f64()),
            PsdMp::KanaiTajimi {
                s0,
                omega_g,
                zeta_g,
            } => Psd::kanai_tajimi(s0.to_f64(), omega_g.to_f64(), zeta_g.to_f64()),
            PsdMp::Table { omega, s } => Psd::table(
                omega.iter().map(Float::to_f64).collect(),
                s.iter().map(Float::to_f64).collect(),
            ),
        }
    }

    /// `S(ω)` at `prec` bits (`cell`: the table row starting the interval that holds `ω`).
    fn eval(&self, w: &Float, cell: usize, prec: u32) -> Float {
        match self {
            PsdMp::White { s0 } => Float::with_val(prec, s0),
            PsdMp::KanaiTajimi {
                s0,
                omega_g,
                zeta_g,
            } => {
                let g2 = Float::with_val(prec, omega_g.square_ref());
                let w2 = Float::with_val(prec, w.square_ref());
                let z = Float::with_val(prec, zeta_g.square_ref()) * 4u32;
                let x = Float::with_val(prec, &z * &g2) * &w2;
                let d = Float::with_val(prec, &g2 - &w2);
                let num = Float::with_val(prec, g2.square_ref()) + &x;
                let den = Float::with_val(prec, d.square_ref()) + &x;
                Float::with_val(prec, s0 * num) / den
            }
            PsdMp::Table { omega, s } => {
                let (w0, w1) = (&omega[cell], &omega[cell + 1]);
                let t = Float::with_val(prec, w - w0) / Float::with_val(prec, w1 - w0);
                let ds = Float::with_val(prec, &s[cell + 1] - &s[cell]);
                Float::with_val(prec, &s[cell] + Float::with_val(prec, &t * &ds))
            }
        }
    }
}

/// The stationary variances to the digits asked for.
#[derive(Debug, Clone, PartialEq)]
pub struct StationaryMp {
    /// `σ_y² = ∫_{−∞}^{∞} |H|² S dω`.
    pub sigma2_y: Float,
    /// `σ_ẏ² = ∫_{−∞}^{∞} ω² |H|² S dω`.
    pub sigma2_ydot: Float,
}

/// `σ_y²` and `σ_ẏ²` to `digits` significant digits, verified (see the module docs).
///
/// # Errors
/// [`Error::InvalidDigits`] beyond [`MAX_RANDOM_DIGITS`]; [`Error::InvalidPsd`] for a bad
/// PSD or a table longer than [`MAX_TABLE_ROWS`]; [`Error::Unbounded`] where a variance
/// diverges (as [`crate::stationary`]); [`Error::NotConverged`] if the quadrature does not
/// settle within its deepest level or the two precisions do not agree.
///
/// # Accuracy
/// The digits asked for, verified by two working precisions (each run's quadrature is
/// converged to its own precision); against mpmath at 40 digits and the α = 1 closed forms
/// `πS0/(ck)`, `πS0/(cm)` to 30 digits (tests).
///
/// # Examples
/// ```
/// use fracosc_frequency::{OscillatorMp, random_mp::{PsdMp, stationary_mp}};
/// use rug::Float;
/// let f = |x: f64| Float::with_val(128, x);
/// // α = 1: σ_y² = π S0 / (c k)
/// let osc = OscillatorMp::new(f(2.0), f(0.25), f(5.0), f(1.0))?;
/// let r = stationary_mp(&osc, &PsdMp::White { s0: f(1.0) }, 30)?;
/// let exact = Float::with_val(128, rug::float::Constant::Pi) / f(1.25);
/// assert!(Float::with_val(128, &r.sigma2_y - &exact).abs() < 1e-29);
/// # Ok::<(), fracosc_frequency::Error>(())
/// ```
pub fn stationary_mp(osc: &OscillatorMp, psd: &PsdMp, digits: u32) -> Result<StationaryMp, Error> {
    check_digits(digits)?;
    if digits > MAX_RANDOM_DIGITS {
        return Err(Error::InvalidDigits {
            digits,
            max: MAX_RANDOM_DIGITS,
        });
    }
    if let PsdMp::Table { omega, .. } = psd {
        if omega.len() > MAX_TABLE_ROWS {
            return Err(Error::InvalidPsd(format!(
                "{} table rows: the arbitrary-precision path integrates at most {MAX_TABLE_ROWS} (use --digits 15 or fewer)",
                omega.len()
            )));
        }
    }
    let f64_psd = psd.to_f64()?;
    let f64_osc = Oscillator::new(
        osc.m().to_f64(),
        osc.c().to_f64(),
        osc.k().to_f64(),
        osc.alpha().to_f64(),
    )?;
    for (j, name) in [(0, "sigma2_y"), (2, "sigma2_ydot")] {
        finite(&f64_osc, &f64_psd, j).map_err(|why| Error::Unbounded {
            quantity: name,
            why,
        })?;
    }
    let mut bp = breakpoints(&f64_osc, &f64_psd)?;
    if bp.is_empty() {
        bp.push(1.0);
    }
    let e = crate::mp::Exact::from_mp(osc);
    let v = verified("the variance integrals", digits, |prec| {
        let [a, b] = moments(&e, psd, &bp, prec)?;
        Ok(vec![Some(a), Some(b)])
    })?;
    let mut it = v.into_iter().flatten();
    match (it.next(), it.next()) {
        (Some(sigma2_y), Some(sigma2_ydot)) => Ok(StationaryMp {
            sigma2_y,
            sigma2_ydot,
        }),
        _ => Err(Error::NotConverged {
            what: "the variance integrals",
            detail: "no value".into(),
        }),
    }
}

/// `[λ0, λ2]` at `prec` bits.
fn moments(e: &crate::mp::Exact, psd: &PsdMp, bp: &[f64], prec: u32) -> Result<[Float; 2], Error> {
    let wp = prec + 16;
    let scale = match psd {
        PsdMp::KanaiTajimi { .. } => Float::with_val(wp, e.m.square_ref()),
        _ => Float::with_val(wp, 1),
    };
    let table = match psd {
        PsdMp::Table { omega, .. } => Some(omega.iter().map(Float::to_f64).collect::<Vec<_>>()),
        _ => None,
    };
    let (sin, cos) = e.sin_cos(wp);
    // 2 S |H|² (ω^0, ω^2) at ω (`cell`: the table row below ω)
    let integrand = |w: &Float, cell: usize| -> [Float; 2] {
        if w.is_zero() {
            return [Float::with_val(wp, 0), Float::with_val(wp, 0)];
        }
        let s = psd.eval(w, cell, wp);
        if s.is_zero() {
            return [Float::with_val(wp, 0), Float::with_val(wp, 0)];
        }
        // P(iω) = k − mω² + cω^α (cos(απ/2) + i sin(απ/2))
        let d = e.damper(w, wp);
        let mw2 = Float::with_val(wp, &e.m * Float::with_val(wp, w.square_ref()));
        let a = Float::with_val(wp, &e.k - &mw2) + Float::with_val(wp, &d * &cos);
        let b = Float::with_val(wp, &d * &sin);
        let q = Float::with_val(wp, a.square_ref()) + Float::with_val(wp, b.square_ref());
        let g = Float::with_val(wp, &s * &scale) * 2u32 / q;
        let g2 = Float::with_val(wp, &g * Float::with_val(wp, w.square_ref()));
        [g, g2]
    };
    let cell_of = |mid: f64| -> usize {
        table.as_ref().map_or(0, |nodes| {
            nodes
                .partition_point(|&x| x <= mid)
                .clamp(1, nodes.len() - 1)
                - 1
        })
    };
    let mut rule = Rule::new(wp);
    let mut total = [Float::with_val(wp, 0), Float::with_val(wp, 0)];
    let mut add = |v: [Float; 2]| {
        total[0] += &v[0];
        total[1] += &v[1];
    };
    let bounded = table.is_some();
    let from_zero = table.as_ref().is_none_or(|n| n[0] == 0.0);
    let b0 = Float::with_val(wp, bp[0]);
    if from_zero && bp[0] > 0.0 {
        let cell = cell_of(0.5 * bp[0]);
        add(tanh_sinh(&mut rule, &Float::with_val(wp, 0), &b0, |x| {
            integrand(x, cell)
        })?);
    }
    for w in bp.windows(2) {
        let cell = cell_of(0.5 * (w[0] + w[1]));
        add(tanh_sinh(
            &mut rule,
            &Float::with_val(wp, w[0]),
            &Float::with_val(wp, w[1]),
            |x| integrand(x, cell),
        )?);
    }
    if !bounded {
        // [b_n, ∞) as ω = b_n/u: ∫_0^1 f(b_n/u) b_n/u² du
        let bn = Float::with_val(wp, bp[bp.len() - 1]);
        add(tanh_sinh(
            &mut rule,
            &Float::with_val(wp, 0),
            &Float::with_val(wp, 1),
            |u| {
                if u.is_zero() {
                    return [Float::with_val(wp, 0), Float::with_val(wp, 0)];
                }
                let w = Float::with_val(wp, &bn / u);
                let jac = Float::with_val(wp, &bn / Float::with_val(wp, u.square_ref()));
                let [a, b] = integrand(&w, 0);
                [a * &jac, b * &jac]
            },
        )?);
    }
    let [a, b] = total;
    Ok([Float::with_val(prec, a), Float::with_val(prec, b)])
}

/// Tanh-sinh abscissas and weights on `[0, 1]` at one precision, computed once and shared
/// by every piece: for `t = k h`, `ξ(t) = 1/(1 + e^{−2u})` (the distance from the left end)
/// and `ω(t) = (π/2) cosh t / (2 cosh² u)`, `u = (π/2) sinh t`.
pub(crate) struct Rule {
    prec: u32,
    half_pi: Float,
    /// `(ξ, 1 − ξ, ω)` by `t ≥ 0`, keyed by `t·2^{MAX_LEVEL+1}` (an integer)
    nodes: std::collections::HashMap<i64, (Float, Float, Float)>,
}

impl Rule {
    pub(crate) fn new(prec: u32) -> Rule {
        Rule {
            prec,
            half_pi: Float::with_val(prec, Constant::Pi) / 2u32,
            nodes: std::collections::HashMap::new(),
        }
    }

    /// `(ξ, 1 − ξ, ω)` at `t = key · 2^{−MAX_LEVEL−1} ≥ 0` (`1 − ξ = e^{−2u} ξ`, without
    /// cancellation).
    fn node(&mut self, key: i64) -> &(Float, Float, Float) {
        let (prec, half_pi) = (self.prec, &self.half_pi);
        self.nodes.entry(key).or_insert_with(|| {
            let tt = Float::with_val(prec, key) >> (MAX_LEVEL as i32 + 1);
            let u = Float::with_val(prec, tt.sinh_ref()) * half_pi;
            let e2 = Float::with_val(prec, -Float::with_val(prec, &u * 2u32)).exp();
            let xi = Float::with_val(prec, &e2 + 1u32).recip();
            let eta = Float::with_val(prec, &e2 * &xi);
            let ch = Float::with_val(prec, u.cosh_ref());
            let w = Float::with_val(prec, half_pi * Float::with_val(prec, tt.cosh_ref()))
                / Float::with_val(prec, ch.square_ref())
                / 2u32;
            (xi, eta, w)
        })
    }
}

/// `∫_a^b f` (two integrands at once) by tanh-sinh at the rule's precision. The node is
/// formed as `a + δ` with its distance `δ` from the left end computed without cancellation,
/// so at `a = 0` (the only end where an integrand here is singular) it is exact. The levels halve the step from 1/2 until Bailey's estimate
/// `max(d₁²/d₂, 2d₁)` (`dᵢ` the log-differences to the previous two levels) is below
/// `2^{12−prec}` of the value, the extent of the nodes set by the terms' decay at level 0.
fn tanh_sinh<F>(rule: &mut Rule, a: &Float, b: &Float, f: F) -> Result<[Float; 2], Error>
where
    F: Fn(&Float) -> [Float; 2],
{
    let prec = rule.prec;
    let len = Float::with_val(prec, b - a);
    let one = 1i64 << (MAX_LEVEL + 1);
    let term = |rule: &mut Rule, key: i64| -> [Float; 2] {
        let (xi, eta, w) = rule.node(key.abs());
        // the node at −t lies at ξ(−t) = 1 − ξ(t) from the left end
        let left = Float::with_val(prec, &len * if key >= 0 { xi } else { eta });
        let x = Float::with_val(prec, a + &left);
        let wl = Float::with_val(prec, w * &len);
        let [p, q] = f(&x);
        [p * &wl, q * &wl]
    };
    let negligible = |t: &[Float; 2], sum: &[Float; 2]| {
        t.iter().zip(sum).all(|(t, s)| {
            t.is_zero()
                || (!s.is_zero()
                    && Float::with_val(64, t.abs_ref())
                        <= Float::with_val(64, s.abs_ref()) >> (prec as i32 + 8))
        })
    };
    // level 0 (h = 1/2), walking outward until the terms on both sides stay negligible: the
    // extent adapts to the endpoint behaviour (ω^{−0.8} at ω = 0 needs nodes down to about
    // 2^{−5·prec} from the end)
    let mut sum = term(rule, 0);
    let step0 = one / 2;
    let mut k_max = 0i64;
    let mut quiet = 0;
    for k in 1..=64i64 {
        let (p, q) = (term(rule, k * step0), term(rule, -k * step0));
        let small = negligible(&p, &sum) && negligible(&q, &sum);
        for (s, (x, y)) in sum.iter_mut().zip(p.iter().zip(&q)) {
            *s += x;
            *s += y;
        }
        k_max = k * step0;
        quiet = if small { quiet + 1 } else { 0 };
        if quiet >= 2 {
            break;
        }
    }
    if quiet < 2 {
        return Err(Error::NotConverged {
            what: "the variance integrals",
            detail: "the integrand does not decay toward the ends of a quadrature piece".into(),
        });
    }
    let mut h = 0.5;
    let mut history: Vec<[Float; 2]> = vec![[
        Float::with_val(prec, &sum[0] * h),
        Float::with_val(prec, &sum[1] * h),
    ]];
    let mut stride = step0;
    for _ in 1..=MAX_LEVEL {
        h *= 0.5;
        stride /= 2;
        let mut key = stride;
        while key <= k_max {
            let (p, q) = (term(rule, key), term(rule, -key));
            for (s, (x, y)) in sum.iter_mut().zip(p.iter().zip(&q)) {
                *s += x;
                *s += y;
            }
            key += 2 * stride;
        }
        let cur = [
            Float::with_val(prec, &sum[0] * h),
            Float::with_val(prec, &sum[1] * h),
        ];
        let settled = (0..2).all(|i| {
            let c = &cur[i];
            let scale = Float::with_val(64, c.abs_ref());
            let lg = |x: &Float| -> f64 {
                let d = Float::with_val(64, c - x).abs();
                if d.is_zero() {
                    f64::NEG_INFINITY
                } else {
                    (d / &scale).log2().to_f64()
                }
            };
            if scale.is_zero() {
                return history.last().is_some_and(|p| p[i].is_zero());
            }
            let d1 = history.last().map_or(0.0, |p| lg(&p[i]));
            if d1 == f64::NEG_INFINITY {
                return true;
            }
            let d2 = if history.len() >= 2 {
                lg(&history[history.len() - 2][i])
            } else {
                0.0
            };
            // Bailey: the error of the new level is about max(d1²/d2, 2 d1) (log2, relative)
            let est = if d2 < 0.0 && d2.is_finite() {
                (d1 * d1 / d2).max(2.0 * d1)
            } else {
                d1
            };
            est <= -(f64::from(prec) - 12.0)
        });
        if settled {
            return Ok(cur);
        }
        history.push(cur);
    }
    Err(Error::NotConverged {
        what: "the variance integrals",
        detail: format!("tanh-sinh did not settle by step 2^-{}", MAX_LEVEL + 1),
    })
}
