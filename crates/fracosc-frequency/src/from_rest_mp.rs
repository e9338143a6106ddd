//! Variances from rest to any number of digits: `σ_y²(t) = 2π S0 ∫_0^t G(τ)² dτ` and
//! `σ_ẏ²(t) = 2π S0 ∫_0^t G'(τ)² dτ` with `G`, `G'` from the arbitrary-precision Green's
//! function ([`fracosc_green::mp::eval`], each value verified by it to more digits than
//! asked), integrated by Chebyshev interpolation on panels.
//!
//! Panels: uniform of length `≤ 12/|s₁|` (`s₁` the largest principal zero of `P`), and toward
//! `τ = 0`, where `G'²` has a `τ^{2−α}` term, graded by factors of 4 down to a `b` where the
//! innermost piece `[0, b]` may take the first two terms `G ≈ τ/m − c τ^{3−α}/(m²Γ(4−α))`
//! (integrated in closed form): `b^{1+min(2(2−α), 2)}(1 + (c/m)² + k/m) ≤ 10^{−D−6} t_min`. On each
//! panel the squares are sampled at `N + 1` Chebyshev points (`N = 16, 32, …, 256`, the
//! points nested), the indefinite integral of the interpolant is summed by Clenshaw's
//! recurrence at the requested times inside the panel and at its end, and `N` is doubled
//! until two successive interpolants agree there to `10^{−D−2}` of the panel's integral (a
//! panel that does not settle by `N = 256` is halved). The integrands are positive, so these
//! relative errors carry over to the cumulative sums.

use crate::mp::check_digits;
use crate::{Error, Oscillator, OscillatorMp};
use fracosc_green::Kernel;
use fracosc_green::mp::{self as gmp, Method};
use rayon::prelude::*;
use rug::Float;
use rug::float::Constant;

/// Largest number of digits [`from_rest_mp`] accepts.
pub const MAX_FROM_REST_DIGITS: u32 = 60;

/// Largest number of uniform panels (each `≤ 12/|s₁|` long) [`from_rest_mp`] integrates:
/// `t_max |s₁| ≤ 12·MAX_FROM_REST_PANELS`.
pub const MAX_FROM_REST_PANELS: usize = 400;

/// Length of the uniform panels times `|s₁|` (`G²` oscillates like `e^{2i Im s₁ τ}`: a panel
/// holds about two of its periods).
const PANEL: f64 = 12.0;

/// Work allowed for one call: the modelled single-core time of its Green's-function
/// evaluations ([`gmp::Diagnostics::cost`]), in seconds. A call whose least work (every panel
/// at its first two degrees, priced by evaluations at the smallest panel's end and at the
/// largest time) exceeds it is refused before the panels are integrated; one that exceeds it
/// while integrating stops there. Both with [`Error::NotConverged`].
pub const FROM_REST_COST_BUDGET: f64 = 30.0;

/// Samples of `G` (and of `G'`) a panel takes at least: its first two nested Chebyshev grids.
const LEAST_SAMPLES: f64 = 33.0;

/// Chebyshev degrees tried on a panel.
const DEGREES: [usize; 5] = [16, 32, 64, 128, 256];

/// Deepest halving of a panel that does not settle.
const MAX_SPLIT: u32 = 6;

/// One time of [`from_rest_mp`].
#[derive(Debug, Clone, PartialEq)]
pub struct FromRestMp {
    /// The time.
    pub t: Float,
    /// `σ_y²(t)`.
    pub sigma2_y: Float,
    /// `σ_ẏ²(t)`.
    pub sigma2_ydot: Float,
}

/// The variances from rest under white noise of two-sided intensity `s0`, switched on at
/// `t = 0`, to `digits` significant digits, verified (see the module docs).
///
/// # Errors
/// [`Error::InvalidDigits`] outside `1..=`[`MAX_FROM_REST_DIGITS`]; [`Error::InvalidPsd`] for
/// `s0` not positive and finite; [`Error::InvalidTime`] for a negative or non-finite time;
/// [`Error::NotConverged`] when `t_max |s₁|` exceeds `12·`[`MAX_FROM_REST_PANELS`] (the
/// message gives the largest time that fits) or a panel does not settle; the Green's
/// function's own errors (e.g. its work budget at large `t`).
///
/// # Accuracy
/// The digits asked for: each panel's two interpolants agree to `10^{−D−2}` of its
/// integral and `G`, `G'` are verified to `D + 6` digits. Tested against the f64
/// [`crate::from_rest`] (≤ 1e-12), against itself at 20 and 30 digits, and at `α = 1`
/// against the classical closed form.
///
/// # Examples
/// ```
/// use fracosc_frequency::{OscillatorMp, random_mp::from_rest_mp};
/// use rug::Float;
/// let f = |x: f64| Float::with_val(128, x);
/// // α = 1, c = 0: G = sin(ωt)/(mω), ∫_0^t G² = (t/2 − sin(2ωt)/(4ω))/(mω)²
/// let osc = OscillatorMp::new(f(1.0), f(0.0), f(4.0), f(1.0))?;
/// let r = from_rest_mp(&osc, &f(1.0), &[f(3.0)], 25)?;
/// let exact = 2.0 * std::f64::consts::PI * (1.5 - (12.0f64).sin() / 8.0) / 4.0;
/// assert!((r[0].sigma2_y.to_f64() / exact - 1.0).abs() < 1e-15);
/// # Ok::<(), fracosc_frequency::Error>(())
/// ```
pub fn from_rest_mp(
    osc: &OscillatorMp,
    s0: &Float,
    t: &[Float],
    digits: u32,
) -> Result<Vec<FromRestMp>, Error> {
    check_digits(digits)?;
    if digits > MAX_FROM_REST_DIGITS {
        return Err(Error::InvalidDigits {
            digits,
            max: MAX_FROM_REST_DIGITS,
        });
    }
    if !(s0.is_finite() && *s0 > 0) {
        return Err(Error::InvalidPsd(format!(
            "white noise intensity S0 = {} is not allowed: S0 must be finite and > 0",
            s0.to_f64()
        )));
    }
    for x in t {
        if !(x.is_finite() && *x >= 0) {
            return Err(Error::InvalidTime(x.to_string_radix(10, Some(17))));
        }
    }
    let ap = Oscillator::new(
        osc.m().to_f64(),
        osc.c().to_f64(),
        osc.k().to_f64(),
        osc.alpha().to_f64(),
    )?;
    let prec = crate::mp::bits_for(digits + 10);
    let t_max = t.iter().map(Float::to_f64).fold(0.0, f64::max);
    let t_min = t
        .iter()
        .map(Float::to_f64)
        .filter(|&x| x > 0.0)
        .fold(f64::INFINITY, f64::min);
    let zero = Float::with_val(prec, 0);
    if t_max == 0.0 {
        return Ok(t
            .iter()
            .map(|x| FromRestMp {
                t: x.clone(),
                sigma2_y: zero.clone(),
                sigma2_ydot: zero.clone(),
            })
            .collect());
    }
    let s1 = fracosc_green::principal_zeros(&ap)?
        .iter()
        .map(|z| z.norm())
        .fold(0.0, f64::max);
    let ell = if s1 > 0.0 { PANEL / s1 } else { t_max / 8.0 };
    let uniform = (t_max / ell).ceil();
    if uniform > MAX_FROM_REST_PANELS as f64 {
        return Err(Error::NotConverged {
            what: "the variances from rest",
            detail: format!(
                "t = {t_max} needs {uniform} panels of length 12/|s1| = {ell:.3e}; the arbitrary-precision path integrates at most {MAX_FROM_REST_PANELS} (t up to {:.6e} here; use --digits 15 or fewer for longer times)",
                ell * MAX_FROM_REST_PANELS as f64
            ),
        });
    }
    // panel ends: the graded ones toward 0, then uniform ones
    let b0 = ell.min(t_max);
    // the innermost piece [0, b] takes the first two terms of G = τ/m − c τ^{3−α}/(m²Γ(4−α))
    // + …, whose relative error there is about (c/m)² b^{2(2−α)} + (k/m) b²; it is a
    // fraction ≈ b/t_min of the integrals at the smallest time
    let (mf, cf, kf) = (ap.m(), ap.c(), ap.k());
    let gamma_exp = (2.0 * (2.0 - ap.alpha())).min(2.0);
    let coef = 1.0 + (cf / mf).powi(2) + kf / mf;
    let target = 10f64.powf(-f64::from(digits) - 6.0) * b0.min(t_min);
    let mut inner = b0.min(t_min);
    while inner * inner.powf(gamma_exp) * coef > target && inner > 0.0 {
        inner /= 4.0;
    }
    let mut ends: Vec<Float> = Vec::new();
    let mut b = Float::with_val(prec, b0);
    let mut graded = Vec::new();
    while b.to_f64() > inner {
        graded.push(b.clone());
        b /= 4u32;
    }
    graded.reverse();
    ends.extend(graded);
    let n_uniform = if t_max > b0 {
        ((t_max - b0) / ell).ceil() as usize
    } else {
        0
    };
    let tm = Float::with_val(prec, t_max);
    for j in 1..=n_uniform {
        let x = if j == n_uniform {
            tm.clone()
        } else {
            Float::with_val(prec, b0 + ell * j as f64)
        };
        ends.push(x);
    }
    let first = b; // innermost piece [0, first]
    // the requested times sorted, each assigned to its panel
    let mut order: Vec<usize> = (0..t.len()).collect();
    order.sort_by(|&i, &j| t[i].total_cmp(&t[j]));
    let mut starts = Vec::with_capacity(ends.len());
    starts.push(first.clone());
    starts.extend(ends[..ends.len() - 1].iter().cloned());
    let mut inside: Vec<Vec<usize>> = vec![Vec::new(); ends.len()];
    let mut p = 0;
    for &i in &order {
        if t[i] <= first {
            continue;
        }
        while p + 1 < ends.len() && t[i] > ends[p] {
            p += 1;
        }
        inside[p].push(i);
    }
    let gdigits = digits + 6;
    let tol = 10f64.powf(-f64::from(digits) - 2.0);
    // the least work, priced before integrating
    let small = probe_cost(osc, &ap, &ends[0], gdigits)?;
    let large = probe_cost(osc, &ap, &tm, gdigits)?;
    let least = LEAST_SAMPLES * ends.len() as f64 * small.min(large);
    if least > FROM_REST_COST_BUDGET {
        return Err(over_budget(digits, least, "at least"));
    }
    let work = Work(std::sync::atomic::AtomicU64::new(0));
    let panels: Vec<Vec<[Float; 2]>> = starts
        .par_iter()
        .zip(ends.par_iter())
        .zip(inside.par_iter())
        .map(|((a, b), ins)| {
            let pts: Vec<Float> = ins.iter().map(|&i| Float::with_val(prec, &t[i])).collect();
            panel(osc, &ap, a, b, &pts, gdigits, tol, prec, 0, &work)
        })
        .collect::<Result<_, _>>()?;
    // cumulative sums
    let (mut acc_y, mut acc_d) = innermost(osc, &first, prec);
    let scale = Float::with_val(prec, Constant::Pi) * 2u32 * Float::with_val(prec, s0);
    let mut out: Vec<Option<FromRestMp>> = vec![None; t.len()];
    for (i, x) in t.iter().enumerate() {
        if *x <= first {
            // only t = 0 (the innermost piece lies below 10^{−D−6} of the smallest time)
            out[i] = Some(FromRestMp {
                t: x.clone(),
                sigma2_y: zero.clone(),
                sigma2_ydot: zero.clone(),
            });
        }
    }
    for (vals, ins) in panels.iter().zip(&inside) {
        for (v, &i) in vals.iter().zip(ins) {
            out[i] = Some(FromRestMp {
                t: t[i].clone(),
                sigma2_y: Float::with_val(prec, &acc_y + &v[0]) * &scale,
                sigma2_ydot: Float::with_val(prec, &acc_d + &v[1]) * &scale,
            });
        }
        let total = vals.last().ok_or(Error::NotConverged {
            what: "the variances from rest",
            detail: "a panel without its total".into(),
        })?;
        acc_y += &total[0];
        acc_d += &total[1];
    }
    out.into_iter()
        .map(|o| {
            o.ok_or(Error::NotConverged {
                what: "the variances from rest",
                detail: "a time outside the panels".into(),
            })
        })
        .collect()
}

/// The modelled time spent so far ([`gmp::Diagnostics::cost`], in nanoseconds), shared by the
/// panels.
struct Work(std::sync::atomic::AtomicU64);

impl Work {
    /// Adds the cost of `values` and fails beyond [`FROM_REST_COST_BUDGET`].
    fn add<'a>(
        &self,
        values: impl Iterator<Item = &'a gmp::MpValue>,
        digits: u32,
    ) -> Result<(), Error> {
        let w: f64 = values.map(|v| v.diagnostics.cost).sum();
        let ns = (w * 1e9) as u64;
        let before = self.0.fetch_add(ns, std::sync::atomic::Ordering::Relaxed);
        let total = (before + ns) as f64 * 1e-9;
        if total > FROM_REST_COST_BUDGET {
            return Err(over_budget(digits, total, "spent"));
        }
        Ok(())
    }
}

/// The refusal beyond [`FROM_REST_COST_BUDGET`].
fn over_budget(digits: u32, seconds: f64, how: &str) -> Error {
    Error::NotConverged {
        what: "the variances from rest",
        detail: format!(
            "the Green's-function evaluations at {digits} digits exceed the work budget ({how} {seconds:.0} s of modelled single-core time > {FROM_REST_COST_BUDGET} s): ask for fewer digits or shorter times, or --digits 15 or fewer (f64)"
        ),
    }
}

/// The evaluation method on a panel ending at `b`: near `τ = 0` the double series converges
/// in a few rows whatever `α` (its rows shrink like `((c/m) τ^{2−α})^j` and `(k/m) τ²`); the
/// automatic choice takes poles + cut above `α = 3/2`, whose rule needs nodes up to
/// `r ≈ 1/τ`.
fn method_for(osc: &Oscillator, b: f64) -> Method {
    let (m, c, k, al) = (osc.m(), osc.c(), osc.k(), osc.alpha());
    if (c / m) * b.powf(2.0 - al) <= 0.25 && (k / m) * b * b <= 0.25 {
        Method::Series
    } else {
        Method::Auto
    }
}

/// The modelled time of `G` and `G'` at `tau` (one evaluation of each).
fn probe_cost(
    osc: &OscillatorMp,
    ap: &Oscillator,
    tau: &Float,
    gdigits: u32,
) -> Result<f64, Error> {
    let method = method_for(ap, tau.to_f64());
    let u = gmp::eval(osc, tau, Kernel::G, gdigits, method)?;
    let v = gmp::eval(osc, tau, Kernel::DG, gdigits, method)?;
    Ok(u.diagnostics.cost + v.diagnostics.cost)
}

/// `[∫_0^b G², ∫_0^b G'²]` from `G ≈ Aτ − Bτ^e`, `G' ≈ A − B e τ^{e−1}`, `A = 1/m`,
/// `B = c/(m² Γ(4−α))`, `e = 3 − α`.
fn innermost(osc: &OscillatorMp, b: &Float, prec: u32) -> (Float, Float) {
    let fl = |x: &Float| Float::with_val(prec, x);
    let m = fl(osc.m());
    let a = Float::with_val(prec, 1u32) / &m;
    let e = Float::with_val(prec, 3u32 - osc.alpha());
    let g4 = Float::with_val(prec, Float::with_val(prec, &e + 1u32).gamma_ref());
    let bb = fl(osc.c()) / Float::with_val(prec, m.square_ref()) / g4;
    let pw = |x: &Float| Float::with_val(prec, rug::ops::Pow::pow(b, x));
    let a2 = Float::with_val(prec, a.square_ref());
    let b2 = Float::with_val(prec, bb.square_ref());
    let ab = Float::with_val(prec, &a * &bb);
    // ∫ (Aτ − Bτ^e)² = A² b³/3 − 2AB b^{e+2}/(e+2) + B² b^{2e+1}/(2e+1)
    let e2 = Float::with_val(prec, &e + 2u32);
    let e21 = Float::with_val(prec, &e * 2u32) + 1u32;
    let b3 = Float::with_val(prec, b.square_ref()) * b;
    let y = Float::with_val(prec, &a2 * &b3) / 3u32
        - Float::with_val(prec, &ab * pw(&e2)) * 2u32 / &e2
        + Float::with_val(prec, &b2 * pw(&e21)) / &e21;
    // ∫ (A − Beτ^{e−1})² = A² b − 2AB b^e + B² e² b^{2e−1}/(2e−1)
    let e2m1 = Float::with_val(prec, &e * 2u32) - 1u32;
    let esq = Float::with_val(prec, e.square_ref());
    let d = Float::with_val(prec, &a2 * b) - Float::with_val(prec, &ab * pw(&e)) * 2u32
        + Float::with_val(prec, &b2 * &esq) * pw(&e2m1) / &e2m1;
    (y, d)
}

/// `[∫_a^x G², ∫_a^x G'²]` at every `x` of `pts` (inside `(a, b]`), then at `b` (last).
#[allow(clippy::too_many_arguments)]
fn panel(
    osc: &OscillatorMp,
    ap: &Oscillator,
    a: &Float,
    b: &Float,
    pts: &[Float],
    gdigits: u32,
    tol: f64,
    prec: u32,
    depth: u32,
    work: &Work,
) -> Result<Vec<[Float; 2]>, Error> {
    let mid = Float::with_val(prec, a + b) / 2u32;
    let half = Float::with_val(prec, b - a) / 2u32;
    // the evaluation points in [−1, 1]: the requested times, then b
    let mut xs: Vec<Float> = pts
        .iter()
        .map(|x| Float::with_val(prec, x - &mid) / &half)
        .collect();
    xs.push(Float::with_val(prec, 1));
    let pi = Float::with_val(prec, Constant::Pi);
    let method = method_for(ap, b.to_f64());
    let mut samples: Vec<[Float; 2]> = Vec::new(); // at cos(jπ/N), j = 0..=N, current N
    let mut prev: Option<Vec<[Float; 2]>> = None;
    let mut n_prev = 0usize;
    for &n in &DEGREES {
        // new points: the odd j of the doubled grid (all of them the first time)
        let new_j: Vec<usize> = if n_prev == 0 {
            (0..=n).collect()
        } else {
            (1..n).step_by(2).collect()
        };
        let taus: Vec<Float> = new_j
            .iter()
            .map(|&j| {
                let th = Float::with_val(prec, &pi * j as u32) / n as u32;
                let x = th.cos();
                Float::with_val(prec, &mid + Float::with_val(prec, &half * &x))
            })
            .collect();
        let mut g = Vec::with_capacity(taus.len());
        let mut dg = Vec::with_capacity(taus.len());
        for tau in &taus {
            let u = gmp::eval(osc, tau, Kernel::G, gdigits, method)?;
            let v = gmp::eval(osc, tau, Kernel::DG, gdigits, method)?;
            work.add([&u, &v].into_iter(), gdigits)?;
            g.push(u);
            dg.push(v);
        }
        let fresh: Vec<[Float; 2]> = g
            .iter()
            .zip(&dg)
            .map(|(u, v)| {
                [
                    Float::with_val(prec, u.value.square_ref()),
                    Float::with_val(prec, v.value.square_ref()),
                ]
            })
            .collect();
        samples = if n_prev == 0 {
            fresh
        } else {
            // interleave: even j from the old grid, odd j new
            let mut all = Vec::with_capacity(n + 1);
            let mut it = fresh.into_iter();
            for (j, old) in samples.into_iter().enumerate() {
                if j > 0 {
                    all.push(it.next().ok_or(Error::NotConverged {
                        what: "the variances from rest",
                        detail: "Chebyshev grid".into(),
                    })?);
                }
                all.push(old);
            }
            all
        };
        let cur: Vec<[Float; 2]> = (0..2)
            .map(|q| {
                let f: Vec<&Float> = samples.iter().map(|s| &s[q]).collect();
                integral_at(&f, &xs, &half, &pi, prec)
            })
            .fold(vec![Vec::new(); xs.len()], |mut acc, col| {
                for (a, v) in acc.iter_mut().zip(col) {
                    a.push(v);
                }
                acc
            })
            .into_iter()
            .map(|v| {
                let mut it = v.into_iter();
                let y = it.next().unwrap_or_else(|| Float::with_val(prec, 0));
                let d = it.next().unwrap_or_else(|| Float::with_val(prec, 0));
                [y, d]
            })
            .collect();
        if let Some(p) = &prev {
            let total = &cur[cur.len() - 1];
            let ok = (0..2).all(|q| {
                let scale = total[q].to_f64().abs();
                p.iter().zip(&cur).all(|(u, v)| {
                    let diff = Float::with_val(prec, &u[q] - &v[q]).abs().to_f64();
                    diff <= tol * scale
                })
            });
            if ok {
                return Ok(cur);
            }
        }
        prev = Some(cur);
        n_prev = n;
    }
    if depth >= MAX_SPLIT {
        return Err(Error::NotConverged {
            what: "the variances from rest",
            detail: format!(
                "the Chebyshev interpolants of G² on [{:e}, {:e}] do not settle by degree {}",
                a.to_f64(),
                b.to_f64(),
                DEGREES[DEGREES.len() - 1]
            ),
        });
    }
    // halve the panel
    let (left_pts, right_pts): (Vec<Float>, Vec<Float>) =
        pts.iter().cloned().partition(|x| *x <= mid);
    let left = panel(
        osc,
        ap,
        a,
        &mid,
        &left_pts,
        gdigits,
        tol,
        prec,
        depth + 1,
        work,
    )?;
    let right = panel(
        osc,
        ap,
        &mid,
        b,
        &right_pts,
        gdigits,
        tol,
        prec,
        depth + 1,
        work,
    )?;
    let lt = left[left.len() - 1].clone();
    let mut out: Vec<[Float; 2]> = left[..left.len() - 1].to_vec();
    for v in right {
        out.push([
            Float::with_val(prec, &lt[0] + &v[0]),
            Float::with_val(prec, &lt[1] + &v[1]),
        ]);
    }
    Ok(out)
}

/// `half · ∫_{−1}^{x} p(u) du` at every `x` of `xs`, `p` the interpolant of the values `f` at
/// `cos(jπ/N)`, `j = 0..=N`.
fn integral_at(f: &[&Float], xs: &[Float], half: &Float, pi: &Float, prec: u32) -> Vec<Float> {
    let n = f.len() - 1;
    // a_k = (2/N) Σ'' f_j cos(jkπ/N), halved at k = 0 and k = N
    let cosines: Vec<Float> = (0..2 * n)
        .map(|m| Float::with_val(prec, Float::with_val(prec, pi * m as u32) / n as u32).cos())
        .collect();
    let mut a: Vec<Float> = (0..=n)
        .map(|k| {
            let mut s = Float::with_val(prec, 0);
            for (j, fj) in f.iter().enumerate() {
                let c = &cosines[(j * k) % (2 * n)];
                let term = Float::with_val(prec, *fj * c);
                if j == 0 || j == n {
                    s += term / 2u32;
                } else {
                    s += term;
                }
            }
            s * 2u32 / n as u32
        })
        .collect();
    a[0] /= 2u32;
    a[n] /= 2u32;
    // the integral's coefficients C_k, k = 1..=N+1
    let at = |k: usize| -> Float {
        if k <= n {
            a[k].clone()
        } else {
            Float::with_val(prec, 0)
        }
    };
    let mut c: Vec<Float> = vec![Float::with_val(prec, 0); n + 2];
    c[1] = Float::with_val(prec, &a[0] - Float::with_val(prec, at(2) / 2u32));
    for (k, ck) in c.iter_mut().enumerate().skip(2) {
        *ck = Float::with_val(prec, at(k - 1) - at(k + 1)) / (2 * k) as u32;
    }
    // C_0 such that the integral vanishes at −1
    let mut c0 = Float::with_val(prec, 0);
    for (k, ck) in c.iter().enumerate().skip(1) {
        if k % 2 == 0 {
            c0 -= ck;
        } else {
            c0 += ck;
        }
    }
    c[0] = c0;
    xs.iter()
        .map(|x| {
            // Clenshaw: Σ_k C_k T_k(x)
            let two_x = Float::with_val(prec, x * 2u32);
            let mut b1 = Float::with_val(prec, 0);
            let mut b2 = Float::with_val(prec, 0);
            for ck in c.iter().skip(1).rev() {
                let b0 = Float::with_val(prec, &two_x * &b1) - &b2 + ck;
                b2 = b1;
                b1 = b0;
            }
            let v = Float::with_val(prec, x * &b1) - &b2 + &c[0];
            v * half
        })
        .collect()
}
