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

/// Values stored per component of a piece: `N` force values, then `ef`, `noise`, `fmax`.
const STRIDE: usize = N + 3;

/// One piece of an output interval: `[start + off w, start + (off + 1) w]`, `w = H 2^-level`.
#[derive(Debug, Clone)]
struct RawPiece {
    level: u32,
    /// per force component: the `N` node values; the interpolation error where it is
    /// resolved (propagated linearly); the force's evaluation noise where that is all that
    /// is left (summed in quadrature); the largest `|f|` seen
    data: Vec<f64>,
}

impl RawPiece {
    fn f(&self, c: usize) -> &[f64] {
        &self.data[c * STRIDE..c * STRIDE + N]
    }
    fn ef(&self, c: usize) -> f64 {
        self.data[c * STRIDE + N]
    }
    fn noise(&self, c: usize) -> f64 {
        self.data[c * STRIDE + N + 1]
    }
    fn fmax(&self, c: usize) -> f64 {
        self.data[c * STRIDE + N + 2]
    }
}

/// An output interval's pieces and its first-order remainder.
#[derive(Debug, Clone)]
struct Interval {
    class: usize,
    pieces: Vec<RawPiece>,
    /// remainder `ρ` beyond the class width, `f` at the interval's end, and its error (per
    /// component)
    rho: f64,
    f_end: Vec<f64>,
    rho_error: Vec<f64>,
    evaluations: usize,
}

/// A force with several components: `force(t, out)` writes `f_j(t)` into `out[j]` (the
/// slice has one entry per component), for [`step_duhamel`].
pub type ComponentForce<'a> = dyn Fn(f64, &mut [f64]) -> Result<(), Error> + Sync + 'a;

/// A force with `components` values at each time, written into the slice.
type VecForce<'a> = &'a ComponentForce<'a>;

/// The largest `|f|` seen so far per component, and the force evaluations.
struct Tally {
    running: Vec<f64>,
    evaluations: usize,
}

/// What stays fixed while one output interval is bisected.
struct Refiner<'a> {
    rule: &'a Rule,
    f: VecForce<'a>,
    components: usize,
    min_level: u32,
    rtol: f64,
}

impl Refiner<'_> {
    /// Splits `[start, start + w]` until the interpolant matches every component of `f`
    /// (left pieces first).
    fn refine(
        &self,
        start: f64,
        w: f64,
        level: u32,
        parent_ef: &[f64],
        tally: &mut Tally,
        out: &mut Vec<RawPiece>,
    ) -> Result<(), Error> {
        if level < self.min_level {
            self.refine(start, 0.5 * w, level + 1, parent_ef, tally, out)?;
            return self.refine(start + 0.5 * w, 0.5 * w, level + 1, parent_ef, tally, out);
        }
        let rule = self.rule;
        let nc = self.components;
        let mut fv = vec![0.0; nc * N];
        let mut buf = vec![0.0; nc];
        let mut fmax = vec![0.0f64; nc];
        for (i, &th) in rule.theta.iter().enumerate() {
            (self.f)(start + w * th, &mut buf)?;
            for (j, &v) in buf.iter().enumerate() {
                fv[j * N + i] = v;
                fmax[j] = fmax[j].max(v.abs());
            }
        }
        let mut ef = vec![0.0f64; nc];
        for (&c, row) in rule.check.iter().zip(&rule.check_rows) {
            (self.f)(start + w * c, &mut buf)?;
            for (j, &fc) in buf.iter().enumerate() {
                fmax[j] = fmax[j].max(fc.abs());
                let p: f64 = row
                    .iter()
                    .zip(&fv[j * N..(j + 1) * N])
                    .map(|(l, v)| l * v)
                    .sum();
                ef[j] = ef[j].max((fc - p).abs());
            }
        }
        tally.evaluations += N + rule.check.len();
        let mut done = true;
        let mut data = Vec::with_capacity(nc * STRIDE);
        for j in 0..nc {
            let running = &mut tally.running[j];
            *running = running.max(fmax[j]);
            let running = *running;
            let vals = &fv[j * N..(j + 1) * N];
            // the force's own evaluation noise: its value's rounding and that of its argument
            // (`t f'` with the slope seen across the nodes)
            let (lo, hi) = vals
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                    (a.min(v), b.max(v))
                });
            let noise = 4.0 * f64::EPSILON * (fmax[j] + (start + w).abs() * (hi - lo) / w);
            let resolved = ef[j] <= self.rtol * running;
            // no gain from the last bisection (a resolved piece gains ~2^16), at a level the
            // force's evaluation noise reaches: what is left is that noise
            let stalled =
                ef[j] > parent_ef[j] / 8.0 && ef[j] <= NOISE_CEILING * f64::EPSILON * running;
            let is_noise = !resolved && (ef[j] <= noise || stalled);
            done &= resolved || is_noise;
            data.extend_from_slice(vals);
            if is_noise {
                data.extend_from_slice(&[0.0, ef[j], fmax[j]]);
            } else {
                data.extend_from_slice(&[ef[j], 0.0, fmax[j]]);
            }
        }
        if done || level >= MAX_LEVEL || out.len() > MAX_PIECES {
            out.push(RawPiece { level, data });
            return Ok(());
        }
        self.refine(start, 0.5 * w, level + 1, &ef, tally, out)?;
        self.refine(start + 0.5 * w, 0.5 * w, level + 1, &ef, tally, out)
    }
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
    let (ends, widths) = grid(t);
    ends.len() >= MIN_TIMES && width_classes(&widths).len() <= AUTO_CLASSES
}

/// The distinct positive output times, ascending, and the widths of the intervals between
/// them (the first from 0).
fn grid(t: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let mut ends: Vec<f64> = t.iter().copied().filter(|&x| x > 0.0).collect();
    ends.sort_by(f64::total_cmp);
    ends.dedup();
    let widths = std::iter::once(0.0)
        .chain(ends.iter().copied())
        .zip(&ends)
        .map(|(a, b)| b - a)
        .collect();
    (ends, widths)
}

/// Width classes: the smallest width of each group of widths within [`CLUSTER`] of it,
/// ascending.
fn width_classes(widths: &[f64]) -> Vec<f64> {
    let mut sorted = widths.to_vec();
    sorted.sort_by(f64::total_cmp);
    sorted.dedup();
    let mut classes: Vec<f64> = Vec::new();
    for w in sorted {
        match classes.last() {
            Some(&c) if w <= c * (1.0 + CLUSTER) => {}
            _ => classes.push(w),
        }
    }
    classes
}

/// The pieces of every output interval and the piece widths in use.
struct Plan {
    /// the distinct positive output times, ascending
    ends: Vec<f64>,
    intervals: Vec<Interval>,
    /// width of each set of pieces
    set_width: Vec<f64>,
    /// per interval and piece: its set
    sets: Vec<Vec<usize>>,
    pieces: usize,
    evaluations: usize,
}

/// Splits `(0, max t]` at the output times and bisects each interval until the force's
/// interpolant is within `rtol` (pieces on which a pole of modulus `rate` turns by at most
/// [`MAX_PHASE`]).
fn plan(
    rule: &Rule,
    f: VecForce<'_>,
    components: usize,
    t: &[f64],
    rtol: f64,
    rate: f64,
    par: Parallelism,
) -> Result<Plan, Error> {
    // the distinct output times and the intervals between them (from 0)
    let (ends, widths) = grid(t);
    let starts: Vec<f64> = std::iter::once(0.0)
        .chain(ends.iter().copied())
        .take(ends.len())
        .collect();
    let classes = width_classes(&widths);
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
        let mut tally = Tally {
            running: vec![0.0; components],
            evaluations: 0,
        };
        let refiner = Refiner {
            rule,
            f,
            components,
            min_level,
            rtol,
        };
        refiner.refine(
            a,
            h,
            0,
            &vec![f64::INFINITY; components],
            &mut tally,
            &mut pieces,
        )?;
        let mut evaluations = tally.evaluations;
        let rho = w - h;
        let (f_end, rho_error) = if rho > 0.0 {
            let mut fe = vec![0.0; components];
            let mut fh = vec![0.0; components];
            f(a + w, &mut fe)?;
            f(a + h, &mut fh)?;
            evaluations += 2;
            let err = fe
                .iter()
                .zip(&fh)
                .map(|(x, y)| rho * (x - y).abs())
                .collect();
            (fe, err)
        } else {
            (vec![0.0; components], vec![0.0; components])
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
    let sets: Vec<Vec<usize>> = intervals
        .iter()
        .map(|iv| {
            iv.pieces
                .iter()
                .map(|p| set_of[&(iv.class, p.level)])
                .collect()
        })
        .collect();
    let evaluations = intervals.iter().map(|iv| iv.evaluations).sum();
    Ok(Plan {
        ends,
        intervals,
        set_width,
        sets,
        pieces,
        evaluations,
    })
}

/// The weights of every mode `(μ, second kernel)` for every piece width of the plan.
fn build_weights(
    rule: &Rule,
    set_width: &[f64],
    all_modes: &[(Complex64, bool)],
    par: Parallelism,
) -> Vec<Vec<ModeWeights>> {
    let (gx, gw) = gauss_legendre(M);
    let build = |s: usize| -> Vec<ModeWeights> {
        all_modes
            .iter()
            .map(|&(mu, second)| omega(rule, &gx, &gw, mu * set_width[s], second))
            .collect()
    };
    match par {
        Parallelism::Sequential => (0..set_width.len()).map(build).collect(),
        Parallelism::Rayon => (0..set_width.len()).into_par_iter().map(build).collect(),
    }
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
    let scalar = |x: f64, out: &mut [f64]| -> Result<(), Error> {
        out[0] = f(x)?;
        Ok(())
    };
    let rate = es.s1.norm().max(es.rate);
    let Plan {
        ends,
        intervals,
        set_width,
        sets,
        pieces,
        evaluations,
    } = plan(&rule, &scalar, 1, t, rtol, rate, par)?;
    let all_modes: Vec<(Complex64, bool)> = modes
        .iter()
        .map(|m| (m.mu, false))
        .chain(double.map(|(mu, _)| (Complex64::new(mu, 0.0), true)))
        .collect();
    let weights = build_weights(&rule, &set_width, &all_modes, par);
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
                    for (o, &fv) in wgt.omega_re.iter().zip(p.f(0)) {
                        inc += o * fv;
                    }
                    let absinc = w * wgt.abs * p.fmax(0);
                    z = e * z + w * inc;
                    err = e * err + p.ef(0) * w * wgt.decay;
                    let r = 4.0 * eps * (z.abs() + absinc) + p.noise(0) * w * wgt.decay;
                    rr = (e * e * rr * rr + r * r).sqrt();
                    za = e * za + absinc;
                }
                if iv.rho > 0.0 {
                    let x = mu.re * iv.rho;
                    let e = x.exp();
                    let step = crate::kernel::exprel_real(x) * (iv.rho * iv.f_end[0]);
                    z = e * z + step;
                    err = e * err + iv.rho_error[0];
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
                for (o, &fv) in wgt.omega.iter().zip(p.f(0)) {
                    inc += o * fv;
                }
                inc *= w;
                let absinc = w * wgt.abs * p.fmax(0);
                if let Some(om1) = wgt.omega1.as_ref() {
                    let mut inc2 = Complex64::new(0.0, 0.0);
                    for (o, &fv) in om1.iter().zip(p.f(0)) {
                        inc2 += o * fv;
                    }
                    inc2 *= w * w;
                    let abs1 = w * w * wgt.abs1 * p.fmax(0);
                    z2 = wgt.e * (z2 + w * z) + inc2;
                    err2 = ee * (err2 + w * err) + p.ef(0) * w * w * 0.5;
                    let r = 4.0 * eps * (z2.norm() + abs1) + p.noise(0) * w * w * 0.5;
                    rr2 = ((ee * (rr2 + w * rr)).powi(2) + r * r).sqrt();
                    za2 = ee * (za2 + w * za) + abs1;
                }
                z = wgt.e * z + inc;
                err = ee * err + p.ef(0) * w * wgt.decay;
                let r = 4.0 * eps * (z.norm() + absinc) + p.noise(0) * w * wgt.decay;
                rr = ((ee * rr).powi(2) + r * r).sqrt();
                za = ee * za + absinc;
            }
            if iv.rho > 0.0 {
                let x = mu * iv.rho;
                let e = x.exp();
                let ee = e.norm();
                let step = crate::kernel::exprel(x) * (iv.rho * iv.f_end[0]);
                if second {
                    // ∫_0^ρ (ρ − s) e^{μ(ρ−s)} f ds ≈ f_end ρ² ψ₁(μρ)
                    let (_, p1, _) = crate::kernel::psi012(x.re);
                    z2 = e * (z2 + iv.rho * z) + iv.rho * iv.rho * p1 * iv.f_end[0];
                    err2 = ee * (err2 + iv.rho * err) + iv.rho * iv.rho_error[0];
                    za2 = ee * (za2 + iv.rho * za) + iv.rho * iv.rho * iv.f_end[0].abs();
                }
                z = e * z + step;
                err = ee * err + iv.rho_error[0];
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
    let sum = chunked_sum(all_modes.len(), n_out, par, &sweep);
    let [sy, syd, sey, seyd] = sum;
    // back to the caller's order (t = 0: no forced part)
    let mut out = Stepped {
        y: Vec::with_capacity(t.len()),
        ydot: Vec::with_capacity(t.len()),
        y_error: Vec::with_capacity(t.len()),
        ydot_error: Vec::with_capacity(t.len()),
        work: evaluations + pieces * all_modes.len(),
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

/// One exponential `e^{μτ}` of a kernel `K(τ) = Re Σ_m W_m e^{μ_m τ}` with its weight matrix,
/// for [`step_duhamel`].
#[derive(Debug, Clone, PartialEq)]
pub struct StepMode {
    rate: Complex64,
    weights: Vec<Complex64>,
    weight_rtol: f64,
}

impl StepMode {
    /// The mode `W e^{μτ}`: `rate` is `μ`, `weights` the matrix `W` row-major (one row per
    /// output, one column per force component), `weight_rtol` the relative error of `W`
    /// (it multiplies the mode's share of `∫|f|` in the error estimate). A complex
    /// conjugate pair of a real kernel is one mode with twice the weight of its upper
    /// member (the real part is taken).
    ///
    /// # Errors
    /// [`Error::Parameter`] naming `rate`, `weights` or `weight_rtol` when one is not
    /// finite, `weights` is empty, or `weight_rtol` is negative.
    ///
    /// # Examples
    /// ```
    /// use fracosc_response::StepMode;
    /// use num_complex::Complex64;
    /// assert!(StepMode::new(Complex64::new(-1.0, 2.0), vec![Complex64::new(1.0, 0.0)], 0.0).is_ok());
    /// assert!(StepMode::new(Complex64::new(f64::NAN, 0.0), vec![Complex64::new(1.0, 0.0)], 0.0).is_err());
    /// ```
    pub fn new(
        rate: Complex64,
        weights: Vec<Complex64>,
        weight_rtol: f64,
    ) -> Result<StepMode, Error> {
        if !(rate.re.is_finite() && rate.im.is_finite()) {
            return Err(Error::Parameter {
                name: "rate",
                value: if rate.re.is_finite() {
                    rate.im
                } else {
                    rate.re
                },
                allowed: "a finite complex rate",
            });
        }
        if let Some(w) = weights
            .iter()
            .find(|w| !(w.re.is_finite() && w.im.is_finite()))
        {
            return Err(Error::Parameter {
                name: "weights",
                value: if w.re.is_finite() { w.im } else { w.re },
                allowed: "finite complex entries",
            });
        }
        if weights.is_empty() {
            return Err(Error::Parameter {
                name: "weights",
                value: 0.0,
                allowed: "at least one entry (outputs x components)",
            });
        }
        if !(weight_rtol.is_finite() && weight_rtol >= 0.0) {
            return Err(Error::Parameter {
                name: "weight_rtol",
                value: weight_rtol,
                allowed: "a finite number >= 0",
            });
        }
        Ok(StepMode {
            rate,
            weights,
            weight_rtol,
        })
    }
    /// `μ`.
    pub fn rate(&self) -> Complex64 {
        self.rate
    }
    /// `W`, row-major (outputs × components).
    pub fn weights(&self) -> &[Complex64] {
        &self.weights
    }
}

/// The result of [`step_duhamel`]: per output `i` (outer index) and time (inner index).
#[derive(Debug, Clone, PartialEq)]
pub struct DuhamelSums {
    /// `Re Σ_m Σ_j W_m[i, j] ∫_0^t e^{μ_m (t−τ)} f_j(τ) dτ` (the response `K∗f`).
    pub value: Vec<Vec<f64>>,
    /// The same with `μ_m W_m` (the derivative `K'∗f`, `= d/dt (K∗f)` when `K(0) = 0`).
    pub rate_value: Vec<Vec<f64>>,
    /// Estimated absolute error of `value`.
    pub value_error: Vec<Vec<f64>>,
    /// Estimated absolute error of `rate_value`.
    pub rate_value_error: Vec<Vec<f64>>,
    /// Force evaluations plus mode updates (component states advanced over one piece).
    pub work: usize,
}

/// Force components the stepping takes at most.
pub const MAX_STEP_COMPONENTS: usize = 4096;

/// The Duhamel integrals of a kernel given as a sum of exponentials against a
/// vector-valued force, at every output time, by exact stepping.
///
/// With `K(τ) = Re Σ_m W_m e^{μ_m τ}` (`W_m` an `outputs × components` matrix) and
/// `f(τ) = (f_1, …, f_components)` written by `force(τ, out)`, returns
/// `(K∗f)_i(t) = Re Σ_m Σ_j W_m[i,j] z_{m,j}(t)` and `(K'∗f)_i(t) = Re Σ_m μ_m Σ_j
/// W_m[i,j] z_{m,j}(t)` with `z_{m,j}(t) = ∫_0^t e^{μ_m(t−τ)} f_j(τ) dτ`. Each state advances
/// exactly over a piece `[t, t + w]`: `z ← e^{μw} z + w Σ_i Ω_i(μw) f_j(t + w θ_i)`, the force
/// interpolated at 16 Gauss–Legendre points `θ_i`, the weights `Ω_i(z) = ∫_0^1 e^{zu}
/// ℓ_i(1−u) du` exact for stiff modes too. The pieces come from bisecting the intervals
/// between output times until every component's interpolant matches the force to `rtol`
/// of its largest value (between the nodes and at the piece's ends); a complex mode
/// also turns by at most 64 radians per piece. Work: `O(pieces · modes · components)` for
/// all output times together.
///
/// # Errors
/// [`Error::Parameter`] for `outputs` or `components` of 0 (or above
/// [`MAX_STEP_COMPONENTS`]) and a mode whose weight count is not `outputs × components`;
/// [`Error::Option`] unless `1e-16 ≤ rtol ≤ 1e-2`; [`Error::Time`] for a negative or
/// non-finite time; [`Error::TooExpensive`] beyond 4·10⁶ pieces or 400 distinct piece
/// widths (many unevenly spaced times); the force's own errors.
///
/// # Accuracy
/// Per mode and component, the interpolation error of each piece is propagated like the
/// state (`e_f w ∫_0^1 e^{Re(μw)u} du`), each step's rounding `4 eps` of the new state, the
/// weight's `weight_rtol` (plus, for a complex `μ`, the phase `eps (8 + |μ| t)`) times the
/// state of `|f|`; the estimates sum `|W|` times these bounds. fracosc-response's own
/// quadrature stepping (the same rule) is within ~1e-15 of max|y| of the closed forms.
///
/// # Examples
/// ```
/// use fracosc_response::{Parallelism, StepMode, step_duhamel};
/// use num_complex::Complex64;
/// // K(τ) = e^{-τ}, f = 1: (K∗f)(t) = 1 − e^{-t}
/// let m = StepMode::new(Complex64::new(-1.0, 0.0), vec![Complex64::new(1.0, 0.0)], 0.0)?;
/// let r = step_duhamel(&[m], 1, 1, &|_, out| { out[0] = 1.0; Ok(()) },
///     &[0.5, 1.0, 2.0], 1e-15, Parallelism::Sequential)?;
/// assert!((r.value[0][2] - (1.0 - (-2.0f64).exp())).abs() < 1e-15);
/// assert!(r.value_error[0][2] < 1e-14);
/// # Ok::<(), fracosc_response::Error>(())
/// ```
///
/// # References
/// The exponential-sum kernel of Hong, Kim & Wang (2006), Eq. (10) (poles plus branch cut);
/// the stepping is described in `docs/response.md`.
pub fn step_duhamel(
    modes: &[StepMode],
    outputs: usize,
    components: usize,
    force: &ComponentForce<'_>,
    t: &[f64],
    rtol: f64,
    par: Parallelism,
) -> Result<DuhamelSums, Error> {
    if outputs == 0 {
        return Err(Error::Parameter {
            name: "outputs",
            value: 0.0,
            allowed: "at least 1",
        });
    }
    if components == 0 || components > MAX_STEP_COMPONENTS {
        return Err(Error::Parameter {
            name: "components",
            value: components as f64,
            allowed: "1 to MAX_STEP_COMPONENTS (4096)",
        });
    }
    if let Some(m) = modes
        .iter()
        .find(|m| m.weights.len() != outputs * components)
    {
        return Err(Error::Parameter {
            name: "weights",
            value: m.weights.len() as f64,
            allowed: "outputs x components entries per mode",
        });
    }
    if !(1e-16..=1e-2).contains(&rtol) {
        return Err(Error::Option {
            name: "rtol",
            value: rtol,
            allowed: "1e-16 <= rtol <= 1e-2",
        });
    }
    if let Some(&x) = t.iter().find(|x| !(x.is_finite() && **x >= 0.0)) {
        return Err(Error::Time {
            value: x,
            allowed: "t must be finite and >= 0",
        });
    }
    let rule = Rule::new();
    let rate = modes
        .iter()
        .filter(|m| m.rate.im != 0.0)
        .fold(0.0f64, |r, m| r.max(m.rate.norm()));
    let plan = plan(&rule, force, components, t, rtol, rate, par)?;
    let all_modes: Vec<(Complex64, bool)> = modes.iter().map(|m| (m.rate, false)).collect();
    let weights = build_weights(&rule, &plan.set_width, &all_modes, par);
    let n_out = plan.ends.len();
    let (nc, no) = (components, outputs);
    // one mode over all pieces, its outputs added into acc ([i * n_out + k])
    let sweep = |m: usize, acc: &mut [Vec<f64>; 4]| {
        let eps = f64::EPSILON;
        let mode = &modes[m];
        let mu = mode.rate;
        let [y, yd, ey, eyd] = acc;
        let mut z = vec![Complex64::new(0.0, 0.0); nc];
        let mut err = vec![0.0f64; nc];
        let mut rr = vec![0.0f64; nc];
        let mut za = vec![0.0f64; nc];
        let mut bound = vec![0.0f64; nc];
        let real = mu.im == 0.0;
        let wabs: Vec<f64> = mode
            .weights
            .iter()
            .map(|w| if real { w.re.abs() } else { w.norm() })
            .collect();
        let mu_abs = mu.norm();
        for (k, iv) in plan.intervals.iter().enumerate() {
            for (p, &s) in iv.pieces.iter().zip(&plan.sets[k]) {
                let wgt = &weights[s][m];
                let w = plan.set_width[s];
                let ee = wgt.e.norm();
                for j in 0..nc {
                    let fv = p.f(j);
                    let absinc = w * wgt.abs * p.fmax(j);
                    if real {
                        let mut inc = 0.0;
                        for (o, &v) in wgt.omega_re.iter().zip(fv) {
                            inc += o * v;
                        }
                        z[j] = Complex64::new(wgt.e.re * z[j].re + w * inc, 0.0);
                    } else {
                        let mut inc = Complex64::new(0.0, 0.0);
                        for (o, &v) in wgt.omega.iter().zip(fv) {
                            inc += o * v;
                        }
                        z[j] = wgt.e * z[j] + inc * w;
                    }
                    err[j] = ee * err[j] + p.ef(j) * w * wgt.decay;
                    let r = 4.0 * eps * (z[j].norm() + absinc) + p.noise(j) * w * wgt.decay;
                    rr[j] = ((ee * rr[j]).powi(2) + r * r).sqrt();
                    za[j] = ee * za[j] + absinc;
                }
            }
            if iv.rho > 0.0 {
                let x = mu * iv.rho;
                let (e, ex) = if real {
                    (
                        Complex64::new(x.re.exp(), 0.0),
                        Complex64::new(crate::kernel::exprel_real(x.re), 0.0),
                    )
                } else {
                    (x.exp(), crate::kernel::exprel(x))
                };
                let ee = e.norm();
                for j in 0..nc {
                    let step = ex * (iv.rho * iv.f_end[j]);
                    z[j] = e * z[j] + step;
                    err[j] = ee * err[j] + iv.rho_error[j];
                    za[j] = ee * za[j] + step.norm();
                }
            }
            let kappa = if real {
                mode.weight_rtol
            } else {
                mode.weight_rtol + eps * (8.0 + mu_abs * plan.ends[k])
            };
            for j in 0..nc {
                bound[j] = err[j] + rr[j] + kappa * za[j] + 4.0 * eps * z[j].norm();
            }
            for i in 0..no {
                let row = &mode.weights[i * nc..(i + 1) * nc];
                let arow = &wabs[i * nc..(i + 1) * nc];
                let mut v = Complex64::new(0.0, 0.0);
                let mut b = 0.0;
                for j in 0..nc {
                    v += row[j] * z[j];
                    b += arow[j] * bound[j];
                }
                let q = i * n_out + k;
                y[q] += v.re;
                yd[q] += (mu * v).re;
                ey[q] += b;
                eyd[q] += mu_abs * b;
            }
        }
    };
    let sum = chunked_sum(modes.len(), no * n_out, par, &sweep);
    // back to the caller's order (t = 0: no forced part)
    let pick = |a: &[f64]| -> Vec<Vec<f64>> {
        (0..no)
            .map(|i| {
                t.iter()
                    .map(|&ti| {
                        if ti == 0.0 {
                            0.0
                        } else {
                            a[i * n_out + plan.ends.partition_point(|&x| x < ti)]
                        }
                    })
                    .collect()
            })
            .collect()
    };
    Ok(DuhamelSums {
        value: pick(&sum[0]),
        rate_value: pick(&sum[1]),
        value_error: pick(&sum[2]),
        rate_value_error: pick(&sum[3]),
        work: plan.evaluations + plan.pieces * modes.len() * nc,
    })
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

/// Runs `sweep(mode, acc)` over fixed chunks of 16 modes, each chunk into its own four
/// accumulators of `size` values, and sums the chunks in order: the result does not depend on
/// the threads.
fn chunked_sum(
    modes: usize,
    size: usize,
    par: Parallelism,
    sweep: &(dyn Fn(usize, &mut [Vec<f64>; 4]) + Sync),
) -> [Vec<f64>; 4] {
    const CHUNK: usize = 16;
    let zeros = || {
        [
            vec![0.0; size],
            vec![0.0; size],
            vec![0.0; size],
            vec![0.0; size],
        ]
    };
    let chunk = |c: usize| -> [Vec<f64>; 4] {
        let mut acc = zeros();
        for m in c * CHUNK..((c + 1) * CHUNK).min(modes) {
            sweep(m, &mut acc);
        }
        acc
    };
    let n_chunks = modes.div_ceil(CHUNK);
    let parts: Vec<[Vec<f64>; 4]> = match par {
        Parallelism::Sequential => (0..n_chunks).map(chunk).collect(),
        Parallelism::Rayon => (0..n_chunks).into_par_iter().map(chunk).collect(),
    };
    let mut sum = zeros();
    for p in &parts {
        for (a, v) in sum.iter_mut().zip(p) {
            for (x, y) in a.iter_mut().zip(v) {
                *x += y;
            }
        }
    }
    sum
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
