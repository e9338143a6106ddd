//! Product integration of `∫_0^t G(t−τ) f(τ) dτ` against the piecewise-linear interpolant of
//! `f`, with weights exact for the exponential-sum form of `G`: each mode `w e^{μ τ}` carries
//! a state `z(t) = ∫_0^t e^{μ(t−τ)} f(τ) dτ` advanced exactly over a step `Δ` by
//! `z ← e^{μΔ} z + Δ [f_i (φ₁ − φ₂) + f_{i+1} φ₂](μΔ)`, `φ₁(x) = (e^x−1)/x`,
//! `φ₂(x) = (e^x−1−x)/x²`. Cost `O(N · modes)`, any grid; second order in the step.

use crate::error::Error;
use crate::force::Scaled;
use crate::kernel::{ExpSum, exprel};
use crate::options::Parallelism;
use num_complex::Complex64;
use rayon::prelude::*;

/// Output of the convolution.
pub(crate) struct ConvOut {
    pub y: Vec<f64>,
    pub ydot: Vec<f64>,
    pub y_error: Vec<f64>,
    pub ydot_error: Vec<f64>,
    pub work: usize,
}

/// Steps within this relative difference share the step factors (a grid `t_i = i h` rounded
/// to f64 is uniform to about 1e-16 · t/h, which would otherwise defeat the reuse; the time
/// shift this causes does not accumulate because every step starts at the sample's own time).
const SAME_STEP: f64 = 1e-10;

/// Modes per work unit (fixed, so that the result does not depend on the thread count).
const CHUNK: usize = 32;

fn phi12_real(x: f64) -> (f64, f64) {
    if x.abs() < 0.1 {
        // φ₁ = Σ x^n/(n+1)!, φ₂ = Σ x^n/(n+2)!
        let mut p1 = 0.0;
        let mut p2 = 0.0;
        let mut term = 1.0; // x^n/n!
        for n in 0..12 {
            let nf = n as f64;
            p1 += term / (nf + 1.0);
            p2 += term / ((nf + 1.0) * (nf + 2.0));
            term *= x / (nf + 1.0);
        }
        (p1, p2)
    } else {
        let em1 = x.exp_m1();
        (em1 / x, (em1 - x) / (x * x))
    }
}

fn phi12_complex(z: Complex64) -> (Complex64, Complex64) {
    if z.norm() < 0.5 {
        let mut p1 = Complex64::new(0.0, 0.0);
        let mut p2 = Complex64::new(0.0, 0.0);
        let mut term = Complex64::new(1.0, 0.0);
        for n in 0..25 {
            let nf = n as f64;
            p1 += term / (nf + 1.0);
            p2 += term / ((nf + 1.0) * (nf + 2.0));
            term *= z / (nf + 1.0);
        }
        (p1, p2)
    } else {
        let p1 = exprel(z);
        (p1, (p1 - 1.0) / z)
    }
}

/// Most mode updates (steps × modes) one convolution may take.
pub(crate) const MAX_WORK: f64 = 3e9;

/// The forced response at the query times `t` from samples `(ts, fs)`, `ts[0] = 0`.
pub(crate) fn convolve_samples(
    es: &ExpSum,
    ts: &[f64],
    fs: &[f64],
    t: &[f64],
    par: Parallelism,
) -> Result<ConvOut, Error> {
    let n = ts.len();
    if ts[0] != 0.0 {
        return Err(Error::MethodNotApplicable {
            method: "convolution",
            reason: format!("sampled force must start at t = 0, starts at t = {}", ts[0]),
        });
    }
    let work = n as f64 * (es.r.len() + 3) as f64;
    if work > MAX_WORK {
        return Err(Error::TooExpensive {
            what: "the convolution",
            needed: work,
            unit: "mode updates (steps × kernel modes)",
            limit: MAX_WORK,
            hint: "use fewer steps or samples",
        });
    }
    let t_last = ts[n - 1];
    for &q in t {
        if q > t_last {
            return Err(Error::Time {
                value: q,
                allowed: "a time within the sampled force's range",
            });
        }
    }
    // queries in ascending order
    let mut order: Vec<usize> = (0..t.len()).collect();
    order.sort_by(|&a, &b| t[a].total_cmp(&t[b]));
    // modes: real cut modes, then the lump (μ = 0) as a real mode
    let mut real_mu: Vec<f64> = es.r.iter().map(|r| -r).collect();
    let mut real_w: Vec<f64> = es.w.clone();
    real_mu.push(0.0);
    real_w.push(es.lump);
    let chunks: Vec<(usize, usize)> = (0..real_mu.len())
        .step_by(CHUNK)
        .map(|s| (s, (s + CHUNK).min(real_mu.len())))
        .collect();
    let run_real = |&(lo, hi): &(usize, usize)| -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let mu = &real_mu[lo..hi];
        let wq = &real_w[lo..hi];
        sweep_real(mu, wq, ts, fs, t, &order)
    };
    let parts: Vec<(Vec<f64>, Vec<f64>, Vec<f64>)> = match par {
        Parallelism::Sequential => chunks.iter().map(run_real).collect(),
        Parallelism::Rayon => chunks.par_iter().map(run_real).collect(),
    };
    let pole = sweep_pole(es.s1, es.res, ts, fs, t, &order);
    let double = match es.double {
        Some((mu, w)) => sweep_double(mu, w, ts, fs, t, &order),
        None => (vec![0.0; t.len()], vec![0.0; t.len()], vec![0.0; t.len()]),
    };
    let mut y = vec![0.0; t.len()];
    let mut ydot = vec![0.0; t.len()];
    let mut abs = vec![0.0; t.len()];
    for (py, pyd, pabs) in parts
        .iter()
        .chain(std::iter::once(&pole))
        .chain(std::iter::once(&double))
    {
        for i in 0..t.len() {
            y[i] += py[i];
            ydot[i] += pyd[i];
            abs[i] += pabs[i];
        }
    }
    // interpolation error |f − L f| on each step, from the second divided differences at
    // its ends: e_j = h_j² max|δ²f|/8. Two bounds of ∫ (f − L f)(s) G(t − s) ds, the smaller
    // is kept: the largest e_j times ∫_0^t |G|, and Σ_{steps before t} e_j h_j · sup|G| (local:
    // one jump or kink in otherwise linear data costs one step, not the whole history).
    let mut dd = vec![0.0f64; n];
    for i in 1..n.saturating_sub(1) {
        let (h0, h1) = (ts[i] - ts[i - 1], ts[i + 1] - ts[i]);
        dd[i] = (2.0 * ((fs[i + 1] - fs[i]) / h1 - (fs[i] - fs[i - 1]) / h0) / (h0 + h1)).abs();
    }
    let step_err: Vec<f64> = (0..n.saturating_sub(1))
        .map(|j| {
            let h = ts[j + 1] - ts[j];
            dd[j].max(dd[j + 1]) * h * h / 8.0
        })
        .collect();
    let interp = step_err.iter().copied().fold(0.0, f64::max);
    // prefix[j] = Σ_{i < j} e_i h_i (whole steps before node j)
    let mut prefix = Vec::with_capacity(n);
    prefix.push(0.0f64);
    for (j, e) in step_err.iter().enumerate() {
        let last = prefix[j];
        prefix.push(last + e * (ts[j + 1] - ts[j]));
    }
    let (g_sup, dg_sup) = abs_kernel_sup(es, t_last);
    let eps = 16.0 * f64::EPSILON * (n as f64).sqrt();
    let mut y_error = Vec::with_capacity(t.len());
    let mut ydot_error = Vec::with_capacity(t.len());
    for (i, &tq) in t.iter().enumerate() {
        let (ig, idg) = abs_kernel_integrals(es, tq);
        // steps that start before tq: whole ones, then the part of the one holding tq
        let j = ts.partition_point(|&s| s < tq);
        let local = if j == 0 {
            0.0
        } else {
            prefix[j - 1] + step_err.get(j - 1).copied().unwrap_or(0.0) * (tq - ts[j - 1])
        };
        y_error.push(eps * abs[i] + (interp * ig).min(local * g_sup));
        ydot_error.push(eps * (abs[i] + ydot[i].abs()) + (interp * idg).min(local * dg_sup));
    }
    Ok(ConvOut {
        y,
        ydot,
        y_error,
        ydot_error,
        work: n * (real_mu.len() + 2),
    })
}

/// `(Σ|w|, Σ|w μ|)` over the terms `w e^{μτ}` (all decaying or constant): bounds of
/// `sup_{τ ≥ 0} |G(τ)|` and `sup |G'(τ)|`.
fn abs_kernel_sup(es: &ExpSum, horizon: f64) -> (f64, f64) {
    let mut g = 2.0 * es.res.norm() + es.lump.abs();
    let mut dg = 2.0 * es.res.norm() * es.s1.norm();
    if let Some((mu, w)) = es.double {
        // sup τ e^{μτ} = 1/(|μ| e) (μ < 0), the horizon for μ = 0; |(1 + μτ) e^{μτ}| ≤ 1
        g += w.abs()
            * if mu < 0.0 {
                1.0 / (-mu * std::f64::consts::E)
            } else {
                horizon
            };
        dg += w.abs();
    }
    for (&r, &w) in es.r.iter().zip(&es.w) {
        g += w.abs();
        dg += w.abs() * r;
    }
    (g, dg)
}

/// `(∫_0^t Σ|w e^{μτ}| dτ, ∫_0^t Σ|w μ e^{μτ}| dτ)`: bounds of `∫|G|`, `∫|G'|`.
fn abs_kernel_integrals(es: &ExpSum, t: f64) -> (f64, f64) {
    let a = 2.0 * es.res.norm() * t * crate::kernel::exprel_real(es.s1.re * t);
    let mut ig = a + es.lump.abs() * t;
    let mut idg = a * es.s1.norm();
    if let Some((mu, w)) = es.double {
        // ∫|w τ e^{μτ}| and ∫|w (1 + μτ) e^{μτ}| ≤ |w| (∫e^{μτ} + |μ| ∫τ e^{μτ})
        let (p0, p1, _) = crate::kernel::psi012(mu * t);
        ig += w.abs() * t * t * p1;
        idg += w.abs() * (t * p0 + mu.abs() * t * t * p1);
    }
    for (&r, &w) in es.r.iter().zip(&es.w) {
        let v = w.abs() * t * crate::kernel::exprel_real(-r * t);
        ig += v;
        idg += v * r;
    }
    (ig, idg)
}

/// Sweeps real modes; returns per-query `(Σ w z, Σ w μ z, Σ |w z|)`.
fn sweep_real(
    mu: &[f64],
    wq: &[f64],
    ts: &[f64],
    fs: &[f64],
    t: &[f64],
    order: &[usize],
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let nm = mu.len();
    let mut z = vec![0.0; nm];
    let mut e = vec![0.0; nm];
    let mut c0 = vec![0.0; nm];
    let mut c1 = vec![0.0; nm];
    let mut dt_ref = f64::NAN;
    let mut out_y = vec![0.0; t.len()];
    let mut out_yd = vec![0.0; t.len()];
    let mut out_abs = vec![0.0; t.len()];
    let mut qi = 0;
    let record = |z: &[f64], idx: usize, oy: &mut [f64], oyd: &mut [f64], oa: &mut [f64]| {
        let (mut s, mut sd, mut sa) = (0.0, 0.0, 0.0);
        for q in 0..nm {
            let v = wq[q] * z[q];
            s += v;
            sd += v * mu[q];
            sa += v.abs();
        }
        oy[idx] = s;
        oyd[idx] = sd;
        oa[idx] = sa;
    };
    for i in 0..ts.len() {
        // answer queries at t_i or inside (t_i, t_{i+1})
        while qi < order.len() {
            let idx = order[qi];
            let tq = t[idx];
            let at_node = tq == ts[i];
            let inside = i + 1 < ts.len() && tq > ts[i] && tq < ts[i + 1];
            if at_node {
                record(&z, idx, &mut out_y, &mut out_yd, &mut out_abs);
            } else if inside {
                let d = tq - ts[i];
                let fq = fs[i] + (fs[i + 1] - fs[i]) * d / (ts[i + 1] - ts[i]);
                let mut zq = vec![0.0; nm];
                for q in 0..nm {
                    let x = mu[q] * d;
                    let (p1, p2) = phi12_real(x);
                    zq[q] = x.exp() * z[q] + d * (fs[i] * (p1 - p2) + fq * p2);
                }
                record(&zq, idx, &mut out_y, &mut out_yd, &mut out_abs);
            } else {
                break;
            }
            qi += 1;
        }
        if i + 1 == ts.len() {
            break;
        }
        let dt = ts[i + 1] - ts[i];
        if !(dt_ref.is_finite() && (dt - dt_ref).abs() <= SAME_STEP * dt_ref) {
            dt_ref = dt;
            for q in 0..nm {
                let x = mu[q] * dt;
                let (p1, p2) = phi12_real(x);
                e[q] = x.exp();
                c0[q] = dt * (p1 - p2);
                c1[q] = dt * p2;
            }
        }
        let (f0, f1) = (fs[i], fs[i + 1]);
        for q in 0..nm {
            z[q] = e[q] * z[q] + c0[q] * f0 + c1[q] * f1;
        }
    }
    (out_y, out_yd, out_abs)
}

/// Sweeps the double mode `w τ e^{μτ}` (`μ ≤ 0`): states `z₀ = ∫ e^{μ(t−τ)} f`,
/// `z₁ = ∫ (t−τ) e^{μ(t−τ)} f`, advanced exactly for piecewise-linear `f` by
/// `z₁ ← e^{x}(z₁ + Δ z₀) + Δ² [f_{i+1} ψ₁ + (f_i − f_{i+1}) ψ₂]`,
/// `z₀ ← e^{x} z₀ + Δ [f_{i+1} ψ₀ + (f_i − f_{i+1}) ψ₁]`, `x = μΔ`,
/// `ψ_j(x) = ∫_0^1 v^j e^{xv} dv`. Returns per query `(w z₁, w (z₀ + μ z₁), |w z₁| + |w z₀|)`.
fn sweep_double(
    mu: f64,
    w: f64,
    ts: &[f64],
    fs: &[f64],
    t: &[f64],
    order: &[usize],
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let step = |z0: f64, z1: f64, d: f64, fa: f64, fb: f64| -> (f64, f64) {
        let x = mu * d;
        let (p0, p1, p2) = crate::kernel::psi012(x);
        let e = x.exp();
        let n1 = e * (z1 + d * z0) + d * d * (fb * p1 + (fa - fb) * p2);
        let n0 = e * z0 + d * (fb * p0 + (fa - fb) * p1);
        (n0, n1)
    };
    let (mut z0, mut z1) = (0.0, 0.0);
    let mut out_y = vec![0.0; t.len()];
    let mut out_yd = vec![0.0; t.len()];
    let mut out_abs = vec![0.0; t.len()];
    let mut qi = 0;
    for i in 0..ts.len() {
        while qi < order.len() {
            let idx = order[qi];
            let tq = t[idx];
            let (q0, q1) = if tq == ts[i] {
                (z0, z1)
            } else if i + 1 < ts.len() && tq > ts[i] && tq < ts[i + 1] {
                let d = tq - ts[i];
                let fq = fs[i] + (fs[i + 1] - fs[i]) * d / (ts[i + 1] - ts[i]);
                step(z0, z1, d, fs[i], fq)
            } else {
                break;
            };
            out_y[idx] = w * q1;
            out_yd[idx] = w * (q0 + mu * q1);
            out_abs[idx] = (w * q1).abs() + (w * q0).abs();
            qi += 1;
        }
        if i + 1 == ts.len() {
            break;
        }
        (z0, z1) = step(z0, z1, ts[i + 1] - ts[i], fs[i], fs[i + 1]);
    }
    (out_y, out_yd, out_abs)
}

/// Sweeps the complex pole pair (`2 Re`).
fn sweep_pole(
    s1: Complex64,
    res: Complex64,
    ts: &[f64],
    fs: &[f64],
    t: &[f64],
    order: &[usize],
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut z = Complex64::new(0.0, 0.0);
    let mut out_y = vec![0.0; t.len()];
    let mut out_yd = vec![0.0; t.len()];
    let mut out_abs = vec![0.0; t.len()];
    let mut qi = 0;
    let mut dt_ref = f64::NAN;
    let (mut e, mut c0, mut c1) = (
        Complex64::new(0.0, 0.0),
        Complex64::new(0.0, 0.0),
        Complex64::new(0.0, 0.0),
    );
    for i in 0..ts.len() {
        while qi < order.len() {
            let idx = order[qi];
            let tq = t[idx];
            let zq = if tq == ts[i] {
                z
            } else if i + 1 < ts.len() && tq > ts[i] && tq < ts[i + 1] {
                let d = tq - ts[i];
                let fq = fs[i] + (fs[i + 1] - fs[i]) * d / (ts[i + 1] - ts[i]);
                let (p1, p2) = phi12_complex(s1 * d);
                (s1 * d).exp() * z + d * (fs[i] * (p1 - p2) + fq * p2)
            } else {
                break;
            };
            let v = res * zq;
            out_y[idx] = 2.0 * v.re;
            out_yd[idx] = 2.0 * (v * s1).re;
            out_abs[idx] = 2.0 * v.norm();
            qi += 1;
        }
        if i + 1 == ts.len() {
            break;
        }
        let dt = ts[i + 1] - ts[i];
        if !(dt_ref.is_finite() && (dt - dt_ref).abs() <= SAME_STEP * dt_ref) {
            dt_ref = dt;
            let (p1, p2) = phi12_complex(s1 * dt);
            e = (s1 * dt).exp();
            c0 = dt * (p1 - p2);
            c1 = dt * p2;
        }
        z = e * z + c0 * fs[i] + c1 * fs[i + 1];
    }
    (out_y, out_yd, out_abs)
}

/// The convolution method for any force: sampled data on their own grid, other forces
/// sampled on `steps` uniform steps over `[0, max t]`.
pub(crate) fn solve(
    es: &ExpSum,
    force: &Scaled<'_>,
    t: &[f64],
    steps: usize,
    par: Parallelism,
) -> Result<ConvOut, Error> {
    if t.is_empty() {
        return Ok(ConvOut {
            y: vec![],
            ydot: vec![],
            y_error: vec![],
            ydot_error: vec![],
            work: 0,
        });
    }
    match force.samples() {
        Some((ts, fs)) => convolve_samples(es, &ts, &fs, t, par),
        None => {
            let horizon = t.iter().copied().fold(0.0, f64::max);
            if horizon == 0.0 {
                return Ok(ConvOut {
                    y: vec![0.0; t.len()],
                    ydot: vec![0.0; t.len()],
                    y_error: vec![0.0; t.len()],
                    ydot_error: vec![0.0; t.len()],
                    work: 0,
                });
            }
            let h = horizon / steps as f64;
            let ts: Vec<f64> = (0..=steps)
                .map(|i| if i == steps { horizon } else { i as f64 * h })
                .collect();
            let fs: Result<Vec<f64>, Error> = ts.iter().map(|&x| force.eval(x)).collect();
            convolve_samples(es, &ts, &fs?, t, par)
        }
    }
}
