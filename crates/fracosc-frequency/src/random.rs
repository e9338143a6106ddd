//! Random vibration: stationary variances and spectral moments under a stationary load of
//! two-sided PSD `S(ω)`, and the variances from rest under white noise.

use crate::quad::{self, gauss_legendre};
use crate::{Error, Frf, Oscillator, Psd, PsdKind, Response, resonance};
use fracosc_green::{Green, Kernel};
use std::f64::consts::PI;

/// Relative error asked of each quadrature (the estimate is `Σ |K15 − G7|`, which overstates
/// the true error of the Kronrod value by orders of magnitude).
const REL_TOL: f64 = 1e-13;

/// Integrand evaluations allowed per moment.
const MAX_EVALS: usize = 3_000_000;

/// Stationary response statistics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stationary {
    /// `σ_y² = ∫_{−∞}^{∞} |H|² S dω` (= λ0).
    pub sigma2_y: f64,
    /// `σ_ẏ² = ∫_{−∞}^{∞} ω² |H|² S dω` (= λ2).
    pub sigma2_ydot: f64,
    /// `λ1 = 2 ∫_0^∞ ω |H|² S dω`.
    pub lambda1: f64,
    /// `λ4 = ∫ ω⁴ |H|² S dω`, `None` where it diverges (white noise).
    pub lambda4: Option<f64>,
    /// Rice's mean rate of up-crossings of zero, `ν0⁺ = √(λ2/λ0)/(2π)`.
    pub upcrossing_rate: f64,
    /// Error estimates of `σ_y²` and `σ_ẏ²` (absolute).
    pub error: [f64; 2],
}

/// One point of the variances from rest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FromRest {
    /// Time.
    pub t: f64,
    /// `σ_y²(t) = 2π S0 ∫_0^t G(τ)² dτ`.
    pub sigma2_y: f64,
    /// `σ_ẏ²(t) = 2π S0 ∫_0^t G'(τ)² dτ`.
    pub sigma2_ydot: f64,
}

/// Whether `∫_0^∞ ω^j |H|² S dω` is finite; the reason when not.
pub(crate) fn finite(osc: &Oscillator, psd: &Psd, j: i32) -> Result<(), String> {
    if osc.c() == 0.0 {
        return Err("the undamped oscillator (c = 0) is not supported: |H|^2 is not integrable at omega = sqrt(k/m)".into());
    }
    if osc.k() == 0.0 {
        if let Some(p) = psd.low_power() {
            // |H|^2 ~ omega^{-2 alpha} / c^2 near 0
            if f64::from(j + p) - 2.0 * osc.alpha() <= -1.0 {
                return Err(format!(
                    "with k = 0, |H|^2 ~ omega^(-2 alpha)/c^2 near omega = 0 and the integrand ~ omega^({}-2 alpha) is not integrable (alpha = {})",
                    j + p,
                    osc.alpha()
                ));
            }
        }
    }
    if let Some(p) = psd.tail_power() {
        // |H|^2 ~ omega^{-4}/m^2 at infinity
        if j + p - 4 >= -1 {
            return Err(format!(
                "the integrand ~ omega^({}) at infinity is not integrable",
                j + p - 4
            ));
        }
    }
    Ok(())
}

/// Breakpoints: the resonance and its half-power points, the spring–mass and damper scales,
/// the ground filter's peak, the table's nodes.
pub(crate) fn breakpoints(osc: &Oscillator, psd: &Psd) -> Result<Vec<f64>, Error> {
    let (m, c, k, a) = (osc.m(), osc.c(), osc.k(), osc.alpha());
    let mut b = Vec::new();
    if let Some(r) = resonance(osc, Response::Displacement)? {
        b.push(r.omega_peak);
        b.extend(r.half_power_low);
        b.extend(r.half_power_high);
    }
    if k > 0.0 {
        b.push((k / m).sqrt());
        if c > 0.0 {
            b.push((k / c).powf(1.0 / a));
        }
    }
    if c > 0.0 {
        b.push((c / m).powf(1.0 / (2.0 - a)));
    }
    if let PsdKind::KanaiTajimi {
        omega_g, zeta_g, ..
    } = psd.kind()
    {
        b.push(omega_g);
        b.push(omega_g * (1.0 - zeta_g).max(0.05));
        b.push(omega_g * (1.0 + zeta_g));
    }
    let nodes = psd.nodes();
    b.extend_from_slice(nodes);
    b.retain(|x| x.is_finite() && *x > 0.0);
    if let (Some(&lo), Some(&hi)) = (nodes.first(), nodes.last()) {
        b.retain(|&x| x >= lo && x <= hi);
    }
    b.sort_by(f64::total_cmp);
    b.dedup();
    Ok(geometric_fill(&b))
}

/// `b` with points inserted so that consecutive breakpoints differ by at most a factor 2.
/// The scales of an oscillator can lie many decades apart (`(k/c)^{1/α}` is 1e40 for
/// `k/c = 100`, `α = 0.05`); one Gauss–Kronrod panel over such a span sees only its far end,
/// where the integrand is negligible, and accepts a value that misses the resonance's tail.
fn geometric_fill(b: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(b.len());
    for w in b.windows(2) {
        let (lo, hi) = (w[0], w[1]);
        out.push(lo);
        let ratio = hi / lo;
        if ratio > 2.0 {
            let n = ratio.log2().ceil();
            for i in 1..n as usize {
                out.push(lo * ratio.powf(i as f64 / n));
            }
        }
    }
    out.extend(b.last());
    out
}

/// `ln max(m ω², c ω^α, k)`: where it exceeds 700, `|P(iω)| > e^{700}/3` is beyond f64.
fn log_p_max(frf: &Frf, w: f64) -> f64 {
    let o = frf.oscillator();
    let lw = w.ln();
    (o.m().ln() + 2.0 * lw)
        .max(o.c().ln() + o.alpha() * lw)
        .max(o.k().ln())
}

/// `2 ∫_0^∞ ω^j |H|² S_f dω` (the two-sided integral of an even integrand).
fn moment(frf: &Frf, psd: &Psd, force_scale: f64, j: i32, bp: &[f64]) -> Result<quad::Quad, Error> {
    let (Some(&b0), Some(&bn)) = (bp.first(), bp.last()) else {
        return Ok(quad::Quad {
            value: 0.0,
            error: 0.0,
            evals: 0,
        });
    };
    let nodes = psd.nodes();
    let bounded_above = !nodes.is_empty();
    let starts_at_zero = nodes.first().is_none_or(|&w| w == 0.0);
    let f = |w: f64| -> f64 {
        if w == 0.0 && j > 0 {
            return 0.0;
        }
        let s = psd.eval(w);
        if s == 0.0 {
            return 0.0;
        }
        match frf.eval(w) {
            Ok(h) => 2.0 * force_scale * s * h.abs * h.abs * w.powi(j),
            // |P| beyond the f64 range (every term of P is bounded by the largest of
            // m ω², c ω^α, k, up to a factor 3): |H|² < 1e-600, nothing to add
            Err(Error::OutOfRange { .. }) if log_p_max(frf, w) > 700.0 => 0.0,
            Err(_) => f64::NAN,
        }
    };
    // piece 0: [0, b0] as omega = b0 e^{-s}, s = u/(1-u)
    let g0 = |u: f64| -> f64 {
        let v = 1.0 - u;
        let w = b0 * (-u / v).exp();
        if w == 0.0 {
            // ω underflowed: the factor ω (→ 0 faster than any power of 1 − u) wins
            return 0.0;
        }
        f(w) * w / (v * v)
    };
    // last piece: [bn, inf) as omega = bn / v
    let g1 = |v: f64| -> f64 {
        let w = bn / v;
        f(w) * bn / (v * v)
    };
    let mut total = quad::Quad {
        value: 0.0,
        error: 0.0,
        evals: 0,
    };
    let mut add = |q: quad::Quad| {
        total.value += q.value;
        total.error += q.error;
        total.evals += q.evals;
    };
    if starts_at_zero {
        add(quad::adaptive(
            "the variance integral",
            &g0,
            &[(0.0, 1.0)],
            REL_TOL,
            MAX_EVALS,
        )?);
    }
    let mids: Vec<(f64, f64)> = bp.windows(2).map(|w| (w[0], w[1])).collect();
    if !mids.is_empty() {
        add(quad::adaptive(
            "the variance integral",
            &f,
            &mids,
            REL_TOL,
            MAX_EVALS,
        )?);
    }
    if !bounded_above {
        add(quad::adaptive(
            "the variance integral",
            &g1,
            &[(0.0, 1.0)],
            REL_TOL,
            MAX_EVALS,
        )?);
    }
    Ok(total)
}

/// Stationary variances and spectral moments of `y` under a stationary load of two-sided PSD
/// `S` (for [`Psd::kanai_tajimi`] the force is `−m ü_g`, of PSD `m² S`).
///
/// # Errors
/// [`Error::Unbounded`] where `σ_y²` or `σ_ẏ²` diverges (c = 0; k = 0 with small-frequency
/// divergence); [`Error::NotConverged`] if the quadrature misses its tolerance within its
/// evaluation budget; errors of [`resonance`].
///
/// # Accuracy
/// Adaptive Gauss–Kronrod (7/15) on `[0, b₀]` mapped by `ω = b₀e^{−u/(1−u)}`, between
/// breakpoints at the resonance, half-power points and characteristic scales, and on
/// `[b_n, ∞)` mapped by `ω = b_n/v`; estimated relative error ≤ 1e-13. Measured against
/// mpmath at 30 digits ≤ 6e-15 relative (tests/data/frequency.json); at α = 1 against
/// `πS0/(ck)` and `πS0/(cm)` ≤ 1e-14 typically and 1.2e-13 at ζ ≈ 1e-4 (the estimate is
/// not a strict bound for such light damping). The mirror identity `σ_y²(α) = σ_ẏ²(2 − α)`
/// (m = k = 1, white noise) over 200 random `α ∈ (0.005, 0.99)`, `c ∈ [1e-3, 1e2]` holds to
/// ≤ 9.4e-13 relative (the worst at `c sin(απ/2) ≈ 7e-5`); two of those oscillators, with
/// `α ≈ 0.01–0.03`, exhaust the evaluation budget and are refused ([`Error::NotConverged`]).
///
/// # Examples
/// ```
/// use fracosc_frequency::{stationary, Oscillator, Psd};
/// let r = stationary(&Oscillator::new(2.0, 0.3, 5.0, 1.0)?, &Psd::white(0.7)?)?;
/// let pi = std::f64::consts::PI;
/// assert!((r.sigma2_y / (pi * 0.7 / (0.3 * 5.0)) - 1.0).abs() < 1e-13);
/// assert!((r.sigma2_ydot / (pi * 0.7 / (0.3 * 2.0)) - 1.0).abs() < 1e-13);
/// assert!(r.lambda4.is_none());
/// # Ok::<(), fracosc_frequency::Error>(())
/// ```
///
/// # References
/// Crandall & Mark, "Random Vibration in Mechanical Systems" (1963); Rice (1944).
pub fn stationary(osc: &Oscillator, psd: &Psd) -> Result<Stationary, Error> {
    for (j, name) in [(0, "sigma2_y"), (2, "sigma2_ydot")] {
        finite(osc, psd, j).map_err(|why| Error::Unbounded {
            quantity: name,
            why,
        })?;
    }
    let frf = Frf::new(osc);
    let force_scale = match psd.kind() {
        PsdKind::KanaiTajimi { .. } => osc.m() * osc.m(),
        _ => 1.0,
    };
    let mut bp = breakpoints(osc, psd)?;
    if bp.is_empty() {
        bp.push(1.0);
    }
    let l0 = moment(&frf, psd, force_scale, 0, &bp)?;
    let l1 = moment(&frf, psd, force_scale, 1, &bp)?;
    let l2 = moment(&frf, psd, force_scale, 2, &bp)?;
    let l4 = if finite(osc, psd, 4).is_ok() {
        Some(moment(&frf, psd, force_scale, 4, &bp)?.value)
    } else {
        None
    };
    let upcrossing_rate = if l0.value > 0.0 {
        (l2.value / l0.value).sqrt() / (2.0 * PI)
    } else {
        0.0
    };
    Ok(Stationary {
        sigma2_y: l0.value,
        sigma2_ydot: l2.value,
        lambda1: l1.value,
        lambda4: l4,
        upcrossing_rate,
        error: [l0.error, l2.error],
    })
}

/// Gauss–Legendre order of the from-rest panels.
const GL_ORDER: usize = 20;

/// Geometric grading levels toward τ = 0 (panel `[h 2^{−j−1}, h 2^{−j}]`).
const GRADING: i32 = 40;

/// Variances from rest under white noise of two-sided intensity `S0` switched on at t = 0:
/// `σ_y²(t) = 2π S0 ∫_0^t G(τ)² dτ`, `σ_ẏ²(t) = 2π S0 ∫_0^t G'(τ)² dτ`.
///
/// `G` and `G'` come from [`fracosc_green::Green::eval`]; the integrals are Gauss–Legendre
/// panels of 20 points, of length ≤ 2/|s₁| (`s₁` the zero of `P`), graded geometrically
/// toward τ = 0 where `G'²` has a `τ^{2−α}` term.
///
/// # Errors
/// [`Error::InvalidTime`] for a negative or non-finite t; [`Error::InvalidPsd`] for a bad
/// `S0`; the Green's-function errors (e.g. t beyond its f64 range).
///
/// # Accuracy
/// ≤ 1e-12 relative on t ∈ [0, 50] (against mpmath's quadrature of mpmath's G, and at α = 1
/// against the closed form), limited by the f64 contract of G.
///
/// # Examples
/// ```
/// use fracosc_frequency::{from_rest, stationary, Oscillator, Psd};
/// let osc = Oscillator::new(1.0, 1.0, 4.0, 0.5)?;
/// let r = from_rest(&osc, 1.0, &[0.0, 40.0])?;
/// assert_eq!(r[0].sigma2_y, 0.0);
/// let s = stationary(&osc, &Psd::white(1.0)?)?;
/// assert!((r[1].sigma2_y / s.sigma2_y - 1.0).abs() < 1e-3); // approaching the stationary value
/// # Ok::<(), fracosc_frequency::Error>(())
/// ```
pub fn from_rest(osc: &Oscillator, s0: f64, t: &[f64]) -> Result<Vec<FromRest>, Error> {
    Psd::white(s0)?;
    for &x in t {
        if !(x.is_finite() && x >= 0.0) {
            return Err(Error::InvalidTime(format!("{x}")));
        }
    }
    let green = Green::new(*osc)?;
    let t_max = t.iter().copied().fold(0.0, f64::max);
    let s1 = green.zeros().iter().map(|z| z.norm()).fold(0.0, f64::max);
    let mut h = if s1 > 0.0 { 2.0 / s1 } else { t_max / 8.0 };
    if t_max > 0.0 {
        h = h.min(t_max / 8.0);
    }
    if h.is_nan() || h <= 0.0 {
        h = 1.0;
    }
    let (x, w) = gauss_legendre(GL_ORDER);
    let panel = |a: f64, b: f64| -> Result<(f64, f64), Error> {
        let (c, r) = (0.5 * (a + b), 0.5 * (b - a));
        let (mut sy, mut sd) = (0.0, 0.0);
        for (xi, wi) in x.iter().zip(&w) {
            let tau = c + r * xi;
            let g = green.eval(tau, Kernel::G)?;
            let dg = green.eval(tau, Kernel::DG)?;
            sy += wi * g * g;
            sd += wi * dg * dg;
        }
        Ok((sy * r, sd * r))
    };
    let mut order: Vec<usize> = (0..t.len()).collect();
    order.sort_by(|&i, &j| t[i].total_cmp(&t[j]));
    let mut out = vec![
        FromRest {
            t: 0.0,
            sigma2_y: 0.0,
            sigma2_ydot: 0.0,
        };
        t.len()
    ];
    let (mut at, mut iy, mut id) = (0.0f64, 0.0f64, 0.0f64);
    for &i in &order {
        let target = t[i];
        if target > at {
            if at == 0.0 {
                // graded toward 0 on [0, min(h, target)]
                let e = h.min(target);
                let mut b = e;
                for _ in 0..GRADING {
                    let a = 0.5 * b;
                    let (y, d) = panel(a, b)?;
                    iy += y;
                    id += d;
                    b = a;
                }
                let (y, d) = panel(0.0, b)?;
                iy += y;
                id += d;
                at = e;
            }
            if target > at {
                let n = ((target - at) / h).ceil().max(1.0) as usize;
                let step = (target - at) / n as f64;
                for p in 0..n {
                    let a = at + step * p as f64;
                    let b = if p + 1 == n {
                        target
                    } else {
                        at + step * (p + 1) as f64
                    };
                    let (y, d) = panel(a, b)?;
                    iy += y;
                    id += d;
                }
                at = target;
            }
        }
        out[i] = FromRest {
            t: target,
            sigma2_y: 2.0 * PI * s0 * iy,
            sigma2_ydot: 2.0 * PI * s0 * id,
        };
    }
    Ok(out)
}
