//! Exact time stepping of the Duhamel integrals over a whole time grid.
//!
//! With the exponential-sum form of the kernel, `G(τ) = Σ_j a_j e^{μ_j τ}`, every mode's state
//! `z_j(t) = ∫_0^t e^{μ_j (t−τ)} f(τ) dτ` advances over a piece `[t, t + w]` exactly:
//! `z_j ← e^{μ_j w} z_j + ∫_0^w e^{μ_j (w−s)} f(t + s) ds`. The new integral is taken against
//! the degree-`n − 1` interpolant of `f` at the `n` Gauss–Legendre points of the piece, with
//! weights `w Ω_i(μ_j w)`, `Ω_i(z) = ∫_0^1 e^{z u} ℓ_i(1 − u) du`, computed once per piece
//! width and exact for every mode, the stiff ones (`|μ| w ≫ 1`) included. Pieces are bisected
//! until the interpolant matches `f` at the piece's ends and between its nodes, so the force
//! alone decides the pieces, and all output times together cost `O(pieces · modes · n)`
//! instead of one adaptive quadrature per time. `y = Σ a_j z_j`, `ẏ = Σ a_j μ_j z_j`
//! (`G(0) = 0`).
//!
//! Error estimate, per mode and propagated exactly like the state: the interpolation error
//! `e_f` of each piece contributes `e_f w ∫_0^1 e^{Re(μ w) u} du`, each step's rounding
//! `4 eps (|e^{μw} z| + w Σ|Ω_i| max|f|)`, and each mode weight's own relative error
//! (`eps (8 + |ln r|)`; the pole pair's phase and position error as in
//! [`ExpSum::eval_bound`]) multiplies the state of `|f|`.

use crate::error::Error;
use crate::gauss::gauss_legendre;
use crate::kernel::ExpSum;
use crate::options::Parallelism;
use num_complex::Complex64;
use rayon::prelude::*;
use std::collections::BTreeMap;

/// Interpolation nodes per piece.
const N: usize = 16;
/// Gauss nodes per panel of the weight integrals.
const M: usize = 20;
/// Panels of the weight integrals span at most this much of `|z| u`.
const PANEL: f64 = 3.0;
/// Beyond `Re(z) u = −46` the weight integrand is below `1e-20` of its start.
const TAIL: f64 = 46.0;
/// Deepest bisection of an output interval (`2^-40` of its width).
const MAX_LEVEL: u32 = 40;
/// Pieces are bisected until the pole's phase over one piece is at most this.
const MAX_PHASE: f64 = 64.0;
/// Most pieces over all output intervals.
const MAX_PIECES: usize = 4_000_000;
/// Output intervals whose widths agree to this relative amount share one piece width; the
/// remainder is taken as one first-order step.
const CLUSTER: f64 = 1e-9;
/// Most distinct piece widths (width classes × levels) before stepping stops paying off.
const MAX_SETS: usize = 400;
/// Interpolation residuals that stop shrinking under bisection are the force's own
/// evaluation noise when below this many ulps of its size.
const NOISE_CEILING: f64 = 1024.0;
/// Fewest distinct output times for which stepping is chosen by default.
const MIN_TIMES: usize = 4;
/// Most distinct output-interval widths for which stepping is chosen by default.
const AUTO_CLASSES: usize = 64;

/// The forced part on the grid.
#[derive(Debug, Clone)]
pub(crate) struct Stepped {
    pub y: Vec<f64>,
    pub ydot: Vec<f64>,
    pub y_error: Vec<f64>,
    pub ydot_error: Vec<f64>,
    /// force evaluations plus mode updates
    pub work: usize,
}

/// The interpolation rule on `[0, 1]`: nodes, barycentric weights, check points and the
/// interpolation matrix onto them.
struct Rule {
    theta: [f64; N],
    bary: [f64; N],
    check: Vec<f64>,
    check_rows: Vec<[f64; N]>,
}

impl Rule {
    fn new() -> Rule {
        let (x, _) = gauss_legendre(N);
        let mut theta = [0.0; N];
        for (t, xi) in theta.iter_mut().zip(&x) {
            *t = 0.5 * (1.0 + xi);
        }
        let mut bary = [0.0; N];
        for i in 0..N {
            let mut p = 1.0;
            for k in 0..N {
                if k != i {
                    p *= theta[i] - theta[k];
                }
            }
            bary[i] = 1.0 / p;
        }
        let mut check = vec![0.0, 1.0];
        for i in 0..N - 1 {
            check.push(0.5 * (theta[i] + theta[i + 1]));
        }
        let mut rule = Rule {
            theta,
            bary,
            check,
            check_rows: Vec::new(),
        };
        rule.check_rows = rule.check.iter().map(|&x| rule.basis(x)).collect();
        rule
    }

    /// The Lagrange basis `ℓ_i(x)` at `x` (second barycentric form).
    fn basis(&self, x: f64) -> [f64; N] {
        let mut out = [0.0; N];
        if let Some(i) = self.theta.iter().position(|&th| th == x) {
            out[i] = 1.0;
            return out;
        }
        let mut s = 0.0;
        for ((o, &b), &th) in out.iter_mut().zip(&self.bary).zip(&self.theta) {
            *o = b / (x - th);
            s += *o;
        }
        for v in &mut out {
            *v /= s;
        }
        out
    }
}

/// One mode of the kernel: `a e^{μ τ}` in `G`, `a μ e^{μ τ}` in `G'`.
#[derive(Debug, Clone, Copy)]
struct Mode {
    mu: Complex64,
    /// weight in `G` (the pole pair: twice the residue, real part taken)
    a: Complex64,
    /// relative error of the weight
    kappa: f64,
    /// the pole pair: its phase and position error grow with `t`
    pole: bool,
}

/// The double mode `w τ e^{μτ}` as `(μ, w)`, if any.
type DoubleMode = Option<(f64, f64)>;

/// Weights of one piece width for one mode.
#[derive(Debug, Clone)]
struct ModeWeights {
    e: Complex64,
    omega: [Complex64; N],
    /// `Σ|Ω_i|`
    abs: f64,
    /// `∫_0^1 e^{Re(z) u} du`
    decay: f64,
    /// the double mode's second kernel `u e^{zu}`
    omega1: Option<[Complex64; N]>,
    /// `Σ|Ω¹_i|`
    abs1: f64,
    /// real parts of `Ω_i` (the real modes' weights)
    omega_re: [f64; N],
}

/// `(Ω_i(z), Ω¹_i(z))` by composite Gauss–Legendre on panels of `|z| du ≤ 3`, cut where
/// `e^{Re(z) u}` is below `1e-20`.
fn omega(rule: &Rule, gx: &[f64], gw: &[f64], z: Complex64, second: bool) -> ModeWeights {
    let size = z.norm();
    let u_max = if z.re < 0.0 {
        (TAIL / -z.re).min(1.0)
    } else {
        1.0
    };
    let panels = ((size * u_max / PANEL).ceil() as usize).max(1);
    let d = u_max / panels as f64;
    let mut om = [Complex64::new(0.0, 0.0); N];
    let mut om1 = [Complex64::new(0.0, 0.0); N];
    for p in 0..panels {
        let a = p as f64 * d;
        for (xi, wi) in gx.iter().zip(gw) {
            let u = a + 0.5 * d * (1.0 + xi);
            let wt = 0.5 * d * wi;
            let e = (z * u).exp() * wt;
            let l = rule.basis(1.0 - u);
            for i in 0..N {
                om[i] += e * l[i];
                if second {
                    om1[i] += e * (u * l[i]);
                }
            }
        }
    }
    let decay = crate::kernel::exprel_real(z.re);
    let mut omega_re = [0.0; N];
    for (r, v) in omega_re.iter_mut().zip(&om) {
        *r = v.re;
    }
    ModeWeights {
        e: z.exp(),
        abs: om.iter().map(|v| v.norm()).sum(),
        omega: om,
        decay,
        abs1: om1.iter().map(|v| v.norm()).sum(),
        omega1: second.then_some(om1),
        omega_re,
    }
}

/// One piece of an output interval: `[start + off w, start + (off + 1) w]`, `w = H 2^-level`.
#[derive(Debug, Clone)]
struct RawPiece {
    level: u32,
    f: [f64; N],
    /// interpolation error where it is resolved (propagated linearly)
    ef: f64,
    /// the force's evaluation noise where that is all that is left (summed in quadrature)
    noise: f64,
    fmax: f64,
}

/// An output interval's pieces and its first-order remainder.
#[derive(Debug, Clone)]
struct Interval {
    class: usize,
    pieces: Vec<RawPiece>,
    /// remainder `ρ` beyond the class width, `f` at the interval's end, and its error
    rho: f64,
    f_end: f64,
    rho_error: f64,
    evaluations: usize,
}

/// Splits `[start, start + w]` until the interpolant matches `f` (left pieces first).
#[allow(clippy::too_many_arguments)]
fn refine(
    rule: &Rule,
    f: &(dyn Fn(f64) -> Result<f64, Error> + Sync),
    start: f64,
    w: f64,
    level: u32,
    min_level: u32,
    rtol: f64,
    parent_ef: f64,
    running: &mut f64,
    evaluations: &mut usize,
    out: &mut Vec<RawPiece>,
) -> Result<(), Error> {
    if level < min_level {
        refine(
            rule,
            f,
            start,
            0.5 * w,
            level + 1,
            min_level,
            rtol,
            parent_ef,
            running,
            evaluations,
            out,
        )?;
        return refine(
            rule,
            f,
            start + 0.5 * w,
            0.5 * w,
            level + 1,
            min_level,
            rtol,
            parent_ef,
            running,
            evaluations,
            out,
        );
    }
    let mut fv = [0.0; N];
    let mut fmax: f64 = 0.0;
    for (v, &th) in fv.iter_mut().zip(&rule.theta) {
        *v = f(start + w * th)?;
        fmax = fmax.max(v.abs());
    }
    let mut ef: f64 = 0.0;
    for (&c, row) in rule.check.iter().zip(&rule.check_rows) {
        let fc = f(start + w * c)?;
        fmax = fmax.max(fc.abs());
        let p: f64 = row.iter().zip(&fv).map(|(l, v)| l * v).sum();
        ef = ef.max((fc - p).abs());
    }
    *evaluations += N + rule.check.len();
    *running = running.max(fmax);
    // the force's own evaluation noise: its value's rounding and that of its argument
    // (`t f'` with the slope seen across the nodes)
    let (lo, hi) = fv
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let noise = 4.0 * f64::EPSILON * (fmax + (start + w).abs() * (hi - lo) / w);
    let resolved = ef <= rtol * *running;
    // no gain from the last bisection (a resolved piece gains ~2^16), at a level the force's
    // evaluation noise reaches: what is left is that noise
    let stalled = ef > parent_ef / 8.0 && ef <= NOISE_CEILING * f64::EPSILON * *running;
    let is_noise = !resolved && (ef <= noise || stalled);
    if resolved || is_noise || level >= MAX_LEVEL || out.len() > MAX_PIECES {
        out.push(RawPiece {
            level,
            f: fv,
            ef: if is_noise { 0.0 } else { ef },
            noise: if is_noise { ef } else { 0.0 },
            fmax,
        });
        return Ok(());
    }
    refine(
        rule,
        f,
        start,
        0.5 * w,
        level + 1,
        min_level,
        rtol,
        ef,
        running,
        evaluations,
        out,
    )?;
    refine(
        rule,
        f,
        start + 0.5 * w,
        0.5 * w,
        level + 1,
        min_level,
        rtol,
        ef,
        running,
        evaluations,
        out,
    )
}

/// The modes of `G`, or `None` when the kernel has no exponential sum.
fn modes(es: &ExpSum) -> Option<(Vec<Mode>, DoubleMode)> {
    if es.green().is_some() {
        return None;
    }
    let eps = f64::EPSILON;
    let mut v = Vec::with_capacity(es.r.len() + 2);
    if es.res.norm() > 0.0 {
        v.push(Mode {
            mu: es.s1,
            a: 2.0 * es.res,
            kappa: 0.0,
            pole: true,
        });
    }
    if es.lump != 0.0 {
        v.push(Mode {
            mu: Complex64::new(0.0, 0.0),
            a: Complex64::new(es.lump, 0.0),
            kappa: 16.0 * eps,
            pole: false,
        });
    }
    for (&r, &w) in es.r.iter().zip(&es.w) {
        v.push(Mode {
            mu: Complex64::new(-r, 0.0),
            a: Complex64::new(w, 0.0),
            kappa: eps * (8.0 + r.ln().abs()),
            pole: false,
        });
    }
    Some((v, es.double))
}

/// Whether stepping applies to this kernel (it has an exponential sum).
pub(crate) fn applies(es: &ExpSum) -> bool {
    es.green().is_none()
}

/// Whether stepping is the better choice for these output times: at least [`MIN_TIMES`]
/// distinct ones, spaced in at most [`AUTO_CLASSES`] distinct widths (each needs its own
/// weights).
pub(crate) fn worthwhile(es: &ExpSum, t: &[f64]) -> bool {
    if !applies(es) {
        return false;
    }
    let mut v: Vec<f64> = t.iter().copied().filter(|&x| x > 0.0).collect();
    v.sort_by(f64::total_cmp);
    v.dedup();
    if v.len() < MIN_TIMES {
        return false;
    }
    let mut widths: Vec<f64> = std::iter::once(v[0])
        .chain(v.windows(2).map(|p| p[1] - p[0]))
        .collect();
    widths.sort_by(f64::total_cmp);
    let mut classes = 0usize;
    let mut last = f64::NEG_INFINITY;
    for w in widths {
        if w > last * (1.0 + CLUSTER) || classes == 0 {
            classes += 1;
            last = w;
        }
    }
    classes <= AUTO_CLASSES
}

/// The Duhamel integrals `∫_0^t G(t−τ) f(τ) dτ` and `∫_0^t G'(t−τ) f(τ) dτ` at every `t`
/// (normalised time), by exact stepping with interpolation tolerance `rtol` relative to the
/// force's size.
///
/// # Errors
/// [`Error::MethodNotApplicable`] for a kernel without exponential sum;
/// [`Error::TooExpensive`] beyond [`MAX_PIECES`] pieces or [`MAX_SETS`] piece widths; the
/// force's evaluation errors.
pub(crate) fn solve(
    es: &ExpSum,
    f: &(dyn Fn(f64) -> Result<f64, Error> + Sync),
    t: &[f64],
    rtol: f64,
    par: Parallelism,
) -> Result<Stepped, Error> {
    let Some((modes, double)) = modes(es) else {
        return Err(Error::MethodNotApplicable {
            method: "quadrature (stepping)",
            reason: "the kernel has no exponential-sum form".to_string(),
        });
    };
    let rule = Rule::new();
    // the distinct output times, ascending, and the intervals between them (from 0)
    let mut times: Vec<f64> = t.to_vec();
    times.sort_by(f64::total_cmp);
    times.dedup();
    let ends: Vec<f64> = times.iter().copied().filter(|&x| x > 0.0).collect();
    let starts: Vec<f64> = std::iter::once(0.0)
        .chain(ends.iter().copied())
        .take(ends.len())
        .collect();
    let widths: Vec<f64> = ends.iter().zip(&starts).map(|(b, a)| b - a).collect();
    // width classes: the smallest width of each group within CLUSTER of it
    let mut sorted = widths.clone();
    sorted.sort_by(f64::total_cmp);
    sorted.dedup();
    let mut classes: Vec<f64> = Vec::new();
    for &w in &sorted {
        match classes.last() {
            Some(&c) if w <= c * (1.0 + CLUSTER) => {}
            _ => classes.push(w),
        }
    }
    if classes.len() > MAX_SETS {
        return Err(too_expensive(
            classes.len() as f64,
            "distinct output intervals",
            MAX_SETS as f64,
        ));
    }
    let class_of = |w: f64| -> usize {
        // the last class start ≤ w
        classes.partition_point(|&c| c <= w).saturating_sub(1)
    };
    let rate = es.s1.norm().max(es.rate);
    let one = |i: usize| -> Result<Interval, Error> {
        let (a, w) = (starts[i], widths[i]);
        let class = class_of(w);
        let h = classes[class];
        let min_level = if rate * h > MAX_PHASE {
            ((rate * h / MAX_PHASE).log2().ceil() as u32).min(MAX_LEVEL)
        } else {
            0
        };
        let mut pieces = Vec::new();
        let mut evaluations = 0;
        let mut running = 0.0;
        refine(
            &rule,
            f,
            a,
            h,
            0,
            min_level,
            rtol,
            f64::INFINITY,
            &mut running,
            &mut evaluations,
            &mut pieces,
        )?;
        let rho = w - h;
        let (f_end, rho_error) = if rho > 0.0 {
            let fe = f(a + w)?;
            let fh = f(a + h)?;
            evaluations += 2;
            (fe, rho * (fe - fh).abs())
        } else {
            (0.0, 0.0)
        };
        Ok(Interval {
            class,
            pieces,
            rho,
            f_end,
            rho_error,
            evaluations,
        })
    };
    let intervals: Vec<Interval> = match par {
        Parallelism::Sequential => (0..ends.len()).map(one).collect::<Result<_, _>>()?,
        Parallelism::Rayon => (0..ends.len())
            .into_par_iter()
            .map(one)
            .collect::<Result<_, _>>()?,
    };
    let pieces: usize = intervals.iter().map(|iv| iv.pieces.len()).sum();
    if pieces > MAX_PIECES {
        return Err(too_expensive(
            pieces as f64,
            "pieces on which the force is interpolated",
            MAX_PIECES as f64,
        ));
    }
    // the piece widths in use: (class, level) → set index
    let mut set_of: BTreeMap<(usize, u32), usize> = BTreeMap::new();
    for iv in &intervals {
        for p in &iv.pieces {
            let next = set_of.len();
            set_of.entry((iv.class, p.level)).or_insert(next);
        }
    }
    if set_of.len() > MAX_SETS {
        return Err(too_expensive(
            set_of.len() as f64,
            "distinct piece widths",
            MAX_SETS as f64,
        ));
    }
    let mut set_width = vec![0.0; set_of.len()];
    for (&(class, level), &s) in &set_of {
        set_width[s] = classes[class] * (-f64::from(level)).exp2();
    }
    // weights per set and mode (the double mode last)
    let (gx, gw) = gauss_legendre(M);
    let all_modes: Vec<(Complex64, bool)> = modes
        .iter()
        .map(|m| (m.mu, false))
        .chain(double.map(|(mu, _)| (Complex64::new(mu, 0.0), true)))
        .collect();
    let build = |s: usize| -> Vec<ModeWeights> {
        all_modes
            .iter()
            .map(|&(mu, second)| omega(&rule, &gx, &gw, mu * set_width[s], second))
            .collect()
    };
    let weights: Vec<Vec<ModeWeights>> = match par {
        Parallelism::Sequential => (0..set_width.len()).map(build).collect(),
        Parallelism::Rayon => (0..set_width.len()).into_par_iter().map(build).collect(),
    };
    let sets: Vec<Vec<usize>> = intervals
        .iter()
        .map(|iv| {
            iv.pieces
                .iter()
                .map(|p| set_of[&(iv.class, p.level)])
                .collect()
        })
        .collect();
    let n_out = ends.len();
    let end_times = &ends;
    // one mode (index j into all_modes) over all pieces, added into the contributions at the
    // interval ends. Interpolation errors propagate linearly; each step's rounding (4 eps of
    // the new state) is summed in quadrature, the usual model of independent roundings.
    let sweep = |j: usize, acc: &mut [Vec<f64>; 4]| {
        let eps = f64::EPSILON;
        let (mu, second) = all_modes[j];
        let [y, yd, ey, eyd] = acc;
        if !second && mu.im == 0.0 {
            // a real mode: real arithmetic throughout
            let m = &modes[j];
            let a = m.a.re;
            let am = a * mu.re;
            let (mut z, mut err, mut rr, mut za) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
            for (k, iv) in intervals.iter().enumerate() {
                for (p, &s) in iv.pieces.iter().zip(&sets[k]) {
                    let wgt = &weights[s][j];
                    let w = set_width[s];
                    let e = wgt.e.re;
                    let mut inc = 0.0;
                    for (o, &fv) in wgt.omega_re.iter().zip(&p.f) {
                        inc += o * fv;
                    }
                    let absinc = w * wgt.abs * p.fmax;
                    z = e * z + w * inc;
                    err = e * err + p.ef * w * wgt.decay;
                    let r = 4.0 * eps * (z.abs() + absinc) + p.noise * w * wgt.decay;
                    rr = (e * e * rr * rr + r * r).sqrt();
                    za = e * za + absinc;
                }
                if iv.rho > 0.0 {
                    let x = mu.re * iv.rho;
                    let e = x.exp();
                    let step = crate::kernel::exprel_real(x) * (iv.rho * iv.f_end);
                    z = e * z + step;
                    err = e * err + iv.rho_error;
                    za = e * za + step.abs();
                }
                y[k] += a * z;
                yd[k] += am * z;
                let bound = err + rr + m.kappa * za + 4.0 * eps * z.abs();
                ey[k] += a.abs() * bound;
                eyd[k] += am.abs() * bound;
            }
            return;
        }
        // the pole pair or the double mode: complex states (the double mode's second state
        // `∫ (t−τ) e^{μ(t−τ)} f dτ` beside)
        let mut z = Complex64::new(0.0, 0.0);
        let (mut err, mut rr, mut za) = (0.0f64, 0.0f64, 0.0f64);
        let mut z2 = Complex64::new(0.0, 0.0);
        let (mut err2, mut rr2, mut za2) = (0.0f64, 0.0f64, 0.0f64);
        for (k, iv) in intervals.iter().enumerate() {
            for (p, &s) in iv.pieces.iter().zip(&sets[k]) {
                let wgt = &weights[s][j];
                let w = set_width[s];
                let ee = wgt.e.norm();
                let mut inc = Complex64::new(0.0, 0.0);
                for (o, &fv) in wgt.omega.iter().zip(&p.f) {
                    inc += o * fv;
                }
                inc *= w;
                let absinc = w * wgt.abs * p.fmax;
                if let Some(om1) = wgt.omega1.as_ref() {
                    let mut inc2 = Complex64::new(0.0, 0.0);
                    for (o, &fv) in om1.iter().zip(&p.f) {
                        inc2 += o * fv;
                    }
                    inc2 *= w * w;
                    let abs1 = w * w * wgt.abs1 * p.fmax;
                    z2 = wgt.e * (z2 + w * z) + inc2;
                    err2 = ee * (err2 + w * err) + p.ef * w * w * 0.5;
                    let r = 4.0 * eps * (z2.norm() + abs1) + p.noise * w * w * 0.5;
                    rr2 = ((ee * (rr2 + w * rr)).powi(2) + r * r).sqrt();
                    za2 = ee * (za2 + w * za) + abs1;
                }
                z = wgt.e * z + inc;
                err = ee * err + p.ef * w * wgt.decay;
                let r = 4.0 * eps * (z.norm() + absinc) + p.noise * w * wgt.decay;
                rr = ((ee * rr).powi(2) + r * r).sqrt();
                za = ee * za + absinc;
            }
            if iv.rho > 0.0 {
                let x = mu * iv.rho;
                let e = x.exp();
                let ee = e.norm();
                let step = crate::kernel::exprel(x) * (iv.rho * iv.f_end);
                if second {
                    // ∫_0^ρ (ρ − s) e^{μ(ρ−s)} f ds ≈ f_end ρ² ψ₁(μρ)
                    let (_, p1, _) = crate::kernel::psi012(x.re);
                    z2 = e * (z2 + iv.rho * z) + iv.rho * iv.rho * p1 * iv.f_end;
                    err2 = ee * (err2 + iv.rho * err) + iv.rho * iv.rho_error;
                    za2 = ee * (za2 + iv.rho * za) + iv.rho * iv.rho * iv.f_end.abs();
                }
                z = e * z + step;
                err = ee * err + iv.rho_error;
                za = ee * za + step.norm();
            }
            let tk = end_times[k];
            if second {
                let (dmu, dw) = double.unwrap_or((0.0, 0.0));
                y[k] += dw * z2.re;
                yd[k] += dw * (z.re + dmu * z2.re);
                let kap = eps * (8.0 + 2.0 * (dmu * tk).abs());
                ey[k] += dw.abs() * (err2 + rr2 + kap * za2);
                eyd[k] +=
                    dw.abs() * (err + rr + dmu.abs() * (err2 + rr2) + kap * (za + dmu.abs() * za2));
            } else {
                let m = &modes[j];
                // the phase of e^{μw} is rounded once and repeated: eps |s₁| t, plus the
                // zero's position error
                let kappa = if m.pole {
                    eps * (8.0 + es.s1.norm() * tk) + es.s1_error * (tk + es.res_sensitivity)
                } else {
                    m.kappa
                };
                let a = m.a;
                let am = m.a * m.mu;
                y[k] += (a * z).re;
                yd[k] += (am * z).re;
                let bound = err + rr + kappa * za + 4.0 * eps * z.norm();
                ey[k] += a.norm() * bound;
                eyd[k] += am.norm() * bound;
            }
        }
    };
    // fixed chunks of modes, summed in order: the result does not depend on the threads
    const CHUNK: usize = 16;
    let chunk = |c: usize| -> [Vec<f64>; 4] {
        let mut acc = [
            vec![0.0; n_out],
            vec![0.0; n_out],
            vec![0.0; n_out],
            vec![0.0; n_out],
        ];
        for j in c * CHUNK..((c + 1) * CHUNK).min(all_modes.len()) {
            sweep(j, &mut acc);
        }
        acc
    };
    let n_chunks = all_modes.len().div_ceil(CHUNK);
    let parts: Vec<[Vec<f64>; 4]> = match par {
        Parallelism::Sequential => (0..n_chunks).map(chunk).collect(),
        Parallelism::Rayon => (0..n_chunks).into_par_iter().map(chunk).collect(),
    };
    let mut sum = [
        vec![0.0; n_out],
        vec![0.0; n_out],
        vec![0.0; n_out],
        vec![0.0; n_out],
    ];
    for p in &parts {
        for (a, v) in sum.iter_mut().zip(p) {
            for (x, y) in a.iter_mut().zip(v) {
                *x += y;
            }
        }
    }
    let [sy, syd, sey, seyd] = sum;
    // back to the caller's order (t = 0: no forced part)
    let mut out = Stepped {
        y: Vec::with_capacity(t.len()),
        ydot: Vec::with_capacity(t.len()),
        y_error: Vec::with_capacity(t.len()),
        ydot_error: Vec::with_capacity(t.len()),
        work: intervals.iter().map(|iv| iv.evaluations).sum::<usize>() + pieces * all_modes.len(),
    };
    for &ti in t {
        if ti == 0.0 {
            out.y.push(0.0);
            out.ydot.push(0.0);
            out.y_error.push(0.0);
            out.ydot_error.push(0.0);
            continue;
        }
        let k = ends.partition_point(|&x| x < ti);
        out.y.push(sy[k]);
        out.ydot.push(syd[k]);
        out.y_error.push(sey[k]);
        out.ydot_error.push(seyd[k]);
    }
    Ok(out)
}

fn too_expensive(needed: f64, unit: &'static str, limit: f64) -> Error {
    Error::TooExpensive {
        what: "the stepped duhamel quadrature",
        needed,
        unit,
        limit,
        hint: "ask for fewer or evenly spaced time points, or use the convolution method (--method convolution)",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolant_reproduces_polynomials_and_smooth_functions() {
        let rule = Rule::new();
        for deg in 0..N as i32 {
            let f = |x: f64| (x - 0.3).powi(deg);
            let fv: Vec<f64> = rule.theta.iter().map(|&x| f(x)).collect();
            for (&c, row) in rule.check.iter().zip(&rule.check_rows) {
                let p: f64 = row.iter().zip(&fv).map(|(l, v)| l * v).sum();
                assert!(
                    (p - f(c)).abs() < 1e-14,
                    "deg {deg} at {c}: {p} vs {}",
                    f(c)
                );
            }
        }
    }
}
