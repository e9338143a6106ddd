//! Adaptive Gauss–Legendre quadrature of the Duhamel integrals `∫_0^t G(τ) f(t−τ) dτ` and
//! `∫_0^t G'(τ) f(t−τ) dτ`, on panels graded geometrically toward `τ = 0` (where `G` has its
//! `τ^{3−α}` term) and bisected where `G f` is not yet resolved. The panels are fixed in `τ`
//! (graded panels inside `[0, H]`, then `[iH, (i+1)H]`), so `G` and `G'` at their nodes are
//! computed once for all time points; only the last, partial panel `[b, t]` is new per point.
//!
//! A force that jumps or has a kink at `s` (a `heaviside`, a comparison, `if`, `min`, `max`,
//! `abs` in a formula: [`crate::Force::switching_points`]) makes `f(t − τ)` switch at
//! `τ = t − s`; a panel set built by [`PanelSet::for_force`] splits the panels there for
//! each `t`, so every panel integrates a smooth piece and the Gauss rule keeps its order,
//! instead of bisecting toward the jump (one bit of accuracy per bisection).

use crate::error::Error;
use crate::force::Scaled;
use crate::gauss::gauss_legendre;
use crate::kernel::ExpSum;

/// Result at one time point.
#[derive(Debug, Clone, Copy)]
pub(crate) struct QuadPoint {
    pub y: f64,
    pub ydot: f64,
    pub y_error: f64,
    pub ydot_error: f64,
    pub evaluations: usize,
}

/// Gauss points per panel (and per half panel).
const NODES: usize = 20;
/// Grading ratio of the panels toward `τ = 0`.
const GRADING: f64 = 0.25;
/// At most this many panels per point.
const MAX_PANELS: usize = 20_000;

/// Most panels of width `3/|s₁|` the fixed panel set may hold (about `|s₁| t / 3`, the
/// kernel's oscillations over the horizon); beyond it the adaptive refinement has no room
/// left under [`MAX_PANELS`] and the work grows without bound, so the request is refused.
pub(crate) const MAX_BASE_PANELS: usize = 8_000;
/// Most panel evaluations over all time points (points × panels up to each point).
pub(crate) const MAX_PANEL_WORK: f64 = 4e6;

/// Largest `1/(2 − α)` the quadrature takes for `k = 0`, `1 < α < 2` (no exponential sum:
/// each node's `G` and `G'` come from fracosc-green, through its rug path wherever the f64
/// series cancels or does not apply). Measured for `m = c = 1`, `f = 1`, one point at t = 5 on
/// a loaded 2-core machine: α = 1.9 in 1.9 s, 1.95 in 39 s, 1.97 over 120 s, 1.99 over 300 s.
pub(crate) const MAX_GROWING_SLOWNESS: f64 = 20.0;

/// Refuses, before any work, requests whose panel count exceeds the limits.
pub(crate) fn check_budget(es: &ExpSum, t: &[f64]) -> Result<(), Error> {
    if let Some(g) = es.green() {
        let slowness = 1.0 / (2.0 - g.oscillator().alpha());
        if slowness > MAX_GROWING_SLOWNESS {
            return Err(Error::TooExpensive {
                what: "the duhamel quadrature for k = 0",
                needed: slowness,
                unit: "1/(2 - alpha) (the slowness of the Green's function's series rows; each G value then costs a rug evaluation, minutes per time point)",
                limit: MAX_GROWING_SLOWNESS,
                hint: "k = 0 is computed for alpha <= 1.95 (seconds per point); for alpha closer to 2 no response method is fast",
            });
        }
    }
    let h = 3.0 / es.rate;
    let horizon = t.iter().copied().fold(0.0, f64::max);
    let base = horizon / h;
    if base > MAX_BASE_PANELS as f64 {
        return Err(Error::TooExpensive {
            what: "the duhamel quadrature",
            needed: base,
            unit: "panels (|s1| t / 3 for the kernel's pole s1)",
            limit: MAX_BASE_PANELS as f64,
            hint: "use the convolution method (--method convolution), whose cost grows linearly with t",
        });
    }
    let work: f64 = t.iter().map(|&x| x / h + 40.0).sum();
    if work > MAX_PANEL_WORK {
        return Err(Error::TooExpensive {
            what: "the duhamel quadrature",
            needed: work,
            unit: "panel evaluations (time points × panels up to each)",
            limit: MAX_PANEL_WORK,
            hint: "ask for fewer time points, or use the convolution method (--method convolution), which computes all points in one sweep",
        });
    }
    Ok(())
}

/// Nodes of one panel with `G`, `G'` at them: the whole-panel rule and the two halves' rule.
#[derive(Debug, Clone)]
pub(crate) struct PanelNodes {
    a: f64,
    b: f64,
    /// (τ, weight, G, G') of the whole-panel rule
    whole: Vec<[f64; 4]>,
    /// the same for the two halves together
    halves: Vec<[f64; 4]>,
}

fn rule_nodes(
    es: &ExpSum,
    x: &[f64],
    w: &[f64],
    lo: f64,
    hi: f64,
    out: &mut Vec<[f64; 4]>,
) -> Result<(), Error> {
    let half = 0.5 * (hi - lo);
    let mid = 0.5 * (hi + lo);
    for (xi, wi) in x.iter().zip(w) {
        let tau = mid + half * xi;
        let (g, dg) = es.eval_pair_checked(tau)?;
        out.push([tau, wi * half, g, dg]);
    }
    Ok(())
}

fn panel_nodes(es: &ExpSum, x: &[f64], w: &[f64], a: f64, b: f64) -> Result<PanelNodes, Error> {
    let mut whole = Vec::with_capacity(NODES);
    let mut halves = Vec::with_capacity(2 * NODES);
    rule_nodes(es, x, w, a, b, &mut whole)?;
    let m = 0.5 * (a + b);
    rule_nodes(es, x, w, a, m, &mut halves)?;
    rule_nodes(es, x, w, m, b, &mut halves)?;
    Ok(PanelNodes {
        a,
        b,
        whole,
        halves,
    })
}

/// The fixed panels for time points up to `horizon`, with `G`, `G'` at their nodes.
#[derive(Debug, Clone)]
pub(crate) struct PanelSet {
    x: Vec<f64>,
    w: Vec<f64>,
    panels: Vec<PanelNodes>,
    /// the force's switching times `s` (normalised time), ascending
    jumps: Vec<f64>,
}

impl PanelSet {
    pub(crate) fn new(es: &ExpSum, horizon: f64) -> Result<PanelSet, Error> {
        let (x, w) = gauss_legendre(NODES);
        // base width: about 3 radians of the kernel's oscillation
        let omega = es.rate;
        let h = (3.0 / omega).min(horizon.max(f64::MIN_POSITIVE));
        let mut bounds = Vec::new();
        let mut edge = h;
        while edge > 1e-9 * h.min(1.0) {
            bounds.push(edge);
            edge *= GRADING;
        }
        bounds.push(edge);
        bounds.push(0.0);
        bounds.reverse();
        let n_base = ((horizon / h).floor() as usize).min(MAX_BASE_PANELS + 1);
        for i in 2..=n_base {
            bounds.push(h * i as f64);
        }
        let panels = bounds
            .windows(2)
            .map(|p| panel_nodes(es, &x, &w, p[0], p[1]))
            .collect::<Result<Vec<_>, Error>>()?;
        Ok(PanelSet {
            x,
            w,
            panels,
            jumps: Vec::new(),
        })
    }

    /// [`PanelSet::new`] for the force `f`: with its switching points on `[0, horizon]`,
    /// where [`duhamel`] places panel ends (at `τ = t − s` for each time `t`).
    // The quadrature dispatch builds its panel set here for formula forces.
    #[cfg_attr(not(test), allow(dead_code))]
    pub(crate) fn for_force(es: &ExpSum, horizon: f64, f: &Scaled<'_>) -> Result<PanelSet, Error> {
        let mut set = PanelSet::new(es, horizon)?;
        set.jumps = f.switching_points(horizon);
        Ok(set)
    }

    /// Number of `G`/`G'` evaluations behind the cached panels.
    pub(crate) fn evaluations(&self) -> usize {
        self.panels.len() * 3 * NODES
    }
}

struct PanelValue {
    a: f64,
    b: f64,
    y: f64,
    yd: f64,
    ey: f64,
    eyd: f64,
    abs_y: f64,
    abs_yd: f64,
    /// `∫|f|` over the panel
    abs_f: f64,
}

fn apply(
    p: &PanelNodes,
    f: &(dyn Fn(f64) -> Result<f64, Error> + Sync),
    t: f64,
) -> Result<PanelValue, Error> {
    let sum = |nodes: &[[f64; 4]]| -> Result<[f64; 5], Error> {
        let mut s = [0.0; 5];
        for &[tau, w, g, dg] in nodes {
            let fv = f(t - tau)?;
            s[0] += w * g * fv;
            s[1] += w * dg * fv;
            s[2] += w * (g * fv).abs();
            s[3] += w * (dg * fv).abs();
            s[4] += w * fv.abs();
        }
        Ok(s)
    };
    let whole = sum(&p.whole)?;
    let halves = sum(&p.halves)?;
    Ok(PanelValue {
        a: p.a,
        b: p.b,
        y: halves[0],
        yd: halves[1],
        ey: (whole[0] - halves[0]).abs(),
        eyd: (whole[1] - halves[1]).abs(),
        abs_y: halves[2],
        abs_yd: halves[3],
        abs_f: halves[4],
    })
}

/// `(Σ|w|, Σ|w μ|)` over all modes of the kernel: the magnitudes whose rounding bounds that
/// of `G` and `G'` at any `τ ≥ 0`.
fn abs_sums(es: &ExpSum) -> (f64, f64) {
    let mut g = 2.0 * es.res.norm() + es.lump.abs();
    let mut dg = 2.0 * es.res.norm() * es.s1.norm();
    for (&r, &w) in es.r.iter().zip(&es.w) {
        g += w.abs();
        dg += w.abs() * r;
    }
    (g, dg)
}

/// The integrals at time `t` with per-point tolerance `rtol` relative to `∫|G f|`.
pub(crate) fn duhamel(
    es: &ExpSum,
    set: &PanelSet,
    f: &(dyn Fn(f64) -> Result<f64, Error> + Sync),
    t: f64,
    rtol: f64,
) -> Result<QuadPoint, Error> {
    if t == 0.0 {
        return Ok(QuadPoint {
            y: 0.0,
            ydot: 0.0,
            y_error: 0.0,
            ydot_error: 0.0,
            evaluations: 0,
        });
    }
    let mut evaluations = 0usize;
    let mut todo: Vec<PanelValue> = Vec::new();
    let mut last_b = 0.0;
    // where f(t − τ) switches: τ = t − s for the switching times 0 < s < t, ascending
    let cuts: Vec<f64> = set
        .jumps
        .iter()
        .rev()
        .filter(|&&s| s > 0.0 && s < t)
        .map(|&s| t - s)
        .collect();
    // the cuts strictly inside (a, b), not within rounding of its ends
    let inside = |a: f64, b: f64| -> Vec<f64> {
        let gap = 8.0 * f64::EPSILON * t;
        let lo = cuts.partition_point(|&c| c <= a + gap);
        let hi = cuts.partition_point(|&c| c < b - gap);
        cuts[lo..hi.max(lo)].to_vec()
    };
    let mut split = |a: f64, b: f64, inner: &[f64], todo: &mut Vec<PanelValue>| {
        let mut lo = a;
        for &hi in inner.iter().chain(std::iter::once(&b)) {
            if hi > lo {
                let pn = panel_nodes(es, &set.x, &set.w, lo, hi)?;
                evaluations += 3 * NODES;
                todo.push(apply(&pn, f, t)?);
            }
            lo = hi;
        }
        Ok::<(), Error>(())
    };
    for p in &set.panels {
        if p.b <= t {
            let inner = inside(p.a, p.b);
            if inner.is_empty() {
                todo.push(apply(p, f, t)?);
            } else {
                split(p.a, p.b, &inner, &mut todo)?;
            }
            last_b = p.b;
        } else {
            break;
        }
    }
    if t > last_b {
        // the partial panel (graded if it starts at 0)
        let mut bounds = vec![last_b];
        if last_b == 0.0 {
            let mut edge = t;
            let mut g = Vec::new();
            while edge > 1e-9 * t.min(1.0) {
                g.push(edge);
                edge *= GRADING;
            }
            g.push(edge);
            g.reverse();
            bounds.extend(g);
        } else {
            bounds.push(t);
        }
        for pair in bounds.windows(2) {
            let inner = inside(pair[0], pair[1]);
            split(pair[0], pair[1], &inner, &mut todo)?;
        }
    }
    let scale_y: f64 = todo
        .iter()
        .map(|p| p.abs_y)
        .sum::<f64>()
        .max(f64::MIN_POSITIVE);
    let scale_yd: f64 = todo
        .iter()
        .map(|p| p.abs_yd)
        .sum::<f64>()
        .max(f64::MIN_POSITIVE);
    let (g_floor, dg_floor) = abs_sums(es);
    let tol_y = rtol * scale_y;
    let tol_yd = rtol * scale_yd;
    let mut done: Vec<PanelValue> = Vec::new();
    while let Some(p) = todo.pop() {
        let frac = ((p.b - p.a) / t).max(1e-3);
        // accepted when within tolerance, or when the difference is rounding noise
        let noise = 64.0 * f64::EPSILON;
        // the kernel's own rounding floor: each G (G') node carries about eps times the sum
        // of its terms' magnitudes, which dwarfs |G| ~ τ/m at tiny τ
        let floor = 4.0 * f64::EPSILON * p.abs_f;
        let ok = (p.ey <= tol_y * frac || p.ey <= noise * p.abs_y || p.ey <= floor * g_floor)
            && (p.eyd <= tol_yd * frac || p.eyd <= noise * p.abs_yd || p.eyd <= floor * dg_floor);
        let tiny = (p.b - p.a) <= 1e-13 * t;
        if ok || tiny {
            done.push(p);
            continue;
        }
        if done.len() + todo.len() > MAX_PANELS {
            let est: f64 = done.iter().chain(todo.iter()).map(|q| q.ey).sum::<f64>() + p.ey;
            return Err(Error::NotConverged {
                what: "duhamel quadrature",
                steps: MAX_PANELS,
                estimate: est,
                wanted: tol_y,
            });
        }
        let m = 0.5 * (p.a + p.b);
        for (lo, hi) in [(p.a, m), (m, p.b)] {
            let pn = panel_nodes(es, &set.x, &set.w, lo, hi)?;
            evaluations += 3 * NODES;
            todo.push(apply(&pn, f, t)?);
        }
    }
    done.sort_by(|p, q| p.a.total_cmp(&q.a));
    let y: f64 = done.iter().map(|p| p.y).sum();
    let ydot: f64 = done.iter().map(|p| p.yd).sum();
    let rounding = 4.0 * f64::EPSILON;
    let y_error = done.iter().map(|p| p.ey).sum::<f64>() + rounding * scale_y;
    let ydot_error = done.iter().map(|p| p.eyd).sum::<f64>() + rounding * scale_yd;
    Ok(QuadPoint {
        y,
        ydot,
        y_error,
        ydot_error,
        evaluations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::force::{Force, Scaled};
    use fracosc_green::{Green, Kernel, Oscillator};

    type Res = Result<(), Box<dyn std::error::Error>>;

    /// `(y, ẏ, y_error, evaluations)` of the Duhamel integral of `force` at `ts`, by a panel
    /// set with (`cut`) or without the force's switching points.
    fn run(
        osc: &Oscillator,
        force: &Force,
        ts: &[f64],
        cut: bool,
    ) -> Result<Vec<(f64, f64, f64, usize)>, Error> {
        let horizon = ts.iter().copied().fold(0.0, f64::max);
        let es = ExpSum::new(osc, horizon)?;
        let sf = Scaled {
            force,
            t: 1.0,
            k: 1.0,
        };
        let set = if cut {
            PanelSet::for_force(&es, horizon, &sf)?
        } else {
            PanelSet::new(&es, horizon)?
        };
        ts.iter()
            .map(|&t| {
                let q = duhamel(&es, &set, &|x| sf.eval(x), t, 1e-15)?;
                Ok((q.y, q.ydot, q.y_error, q.evaluations))
            })
            .collect()
    }

    /// `a (I(t − s) , G(t − s))` for `t ≥ s`, `I = ∫_0^t G`: the response to the step `a H(t − s)`.
    fn step(g: &Green, a: f64, s: f64, t: f64) -> Result<(f64, f64), fracosc_green::Error> {
        if t < s {
            return Ok((0.0, 0.0));
        }
        Ok((
            a * g.eval(t - s, Kernel::IntegralG)?,
            a * g.eval(t - s, Kernel::G)?,
        ))
    }

    /// The rectangular pulse `8 H(1 − t)` is `8 H(t) − 8 H(t − 1)` (H(x) = 1 from x = 0 on; the
    /// value at the jump itself does not enter an integral): the difference of two step
    /// responses, from the Green's function's own `∫G` and `G`.
    #[test]
    fn a_rectangular_pulse_is_the_difference_of_two_step_responses() -> Res {
        let ts = [0.3, 0.999, 1.0, 1.001, 1.25, 1.5, 2.0, 2.7, 3.0];
        for alpha in [std::f64::consts::FRAC_PI_4, 0.3, 1.5] {
            let osc = Oscillator::new(1.0, 20.0, 400.0, alpha)?;
            let g = Green::new(osc)?;
            let force = Force::formula("8*heaviside(1-t)")?;
            let want: Vec<(f64, f64)> = ts
                .iter()
                .map(|&t| {
                    let (a, da) = step(&g, 8.0, 0.0, t)?;
                    let (b, db) = step(&g, 8.0, 1.0, t)?;
                    Ok((a - b, da - db))
                })
                .collect::<Result<_, fracosc_green::Error>>()?;
            let ymax = want.iter().fold(0.0f64, |m, w| m.max(w.0.abs()));
            let vmax = want.iter().fold(0.0f64, |m, w| m.max(w.1.abs()));
            let cut = run(&osc, &force, &ts, true)?;
            let plain = run(&osc, &force, &ts, false)?;
            for (i, (&(y, yd, ye, _), &(wy, wyd))) in cut.iter().zip(&want).enumerate() {
                assert!(
                    (y - wy).abs() <= 1e-12 * ymax,
                    "alpha {alpha}, t = {}: y = {y:e}, want {wy:e}",
                    ts[i]
                );
                assert!(
                    (yd - wyd).abs() <= 1e-12 * vmax,
                    "alpha {alpha}, t = {}: ydot",
                    ts[i]
                );
                assert!(
                    (y - wy).abs() <= ye + 1e-15 * ymax,
                    "alpha {alpha}, t = {}: the error estimate {ye:e} misses {:e}",
                    ts[i],
                    (y - wy).abs()
                );
            }
            let n_cut: usize = cut.iter().map(|r| r.3).sum();
            let n_plain: usize = plain.iter().map(|r| r.3).sum();
            let worst = |r: &[(f64, f64, f64, usize)]| {
                r.iter()
                    .zip(&want)
                    .fold(0.0f64, |m, (a, w)| m.max((a.0 - w.0).abs() / ymax))
            };
            eprintln!(
                "alpha {alpha}: {n_cut} evaluations with the jump as a panel end (error {:.1e} of max|y|), {n_plain} without ({:.1e})",
                worst(&cut),
                worst(&plain)
            );
            assert!(
                2 * n_cut < n_plain,
                "alpha {alpha}: {n_cut} evaluations with the jump as a panel end, {n_plain} without"
            );
        }
        Ok(())
    }

    /// A jump at a point that is not affine in t (`t^2 > 2` switches at √2) and a kink
    /// (`abs(t − 1)`: `|t − 1| = (1 − t) + 2 (t − 1) H(t − 1)`, a ramp response from `∫∫G`
    /// through `∫_0^t I`), each against its closed form.
    #[test]
    fn a_sampled_root_and_a_kink_are_panel_ends() -> Res {
        let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?;
        let g = Green::new(osc)?;
        let ts = [1.0, 1.5, 2.5];
        let f = Force::formula("if(t^2 > 2, 3, 0)")?;
        let cut = run(&osc, &f, &ts, true)?;
        let plain = run(&osc, &f, &ts, false)?;
        for (i, &t) in ts.iter().enumerate() {
            let (w, _) = step(&g, 3.0, 2f64.sqrt(), t)?;
            assert!(
                (cut[i].0 - w).abs() <= 1e-12 * 0.03,
                "t = {t}: {} vs {w}",
                cut[i].0
            );
        }
        let n_cut: usize = cut.iter().map(|r| r.3).sum();
        let n_plain: usize = plain.iter().map(|r| r.3).sum();
        assert!(2 * n_cut < n_plain, "{n_cut} vs {n_plain}");
        // the kink: its panel end costs less than bisecting toward it, same accuracy
        let k = Force::formula("abs(t-1)")?;
        let smooth_parts = Force::formula("if(t <= 1, 1 - t, t - 1)")?;
        let a = run(&osc, &k, &ts, true)?;
        let b = run(&osc, &smooth_parts, &ts, true)?;
        for i in 0..ts.len() {
            assert!((a[i].0 - b[i].0).abs() <= 1e-14, "t = {}", ts[i]);
        }
        let n_kink_plain: usize = run(&osc, &k, &ts, false)?.iter().map(|r| r.3).sum();
        let n_kink_cut: usize = a.iter().map(|r| r.3).sum();
        assert!(n_kink_cut < n_kink_plain, "{n_kink_cut} vs {n_kink_plain}");
        Ok(())
    }

    /// A triangle `max(0, 1 − |t − 1|)` (kinks at 0, 1, 2) is `r(t) − 2 r(t − 1) + r(t − 2)`
    /// with the ramp `r(t) = t`: its response is the same combination of ramp responses (a
    /// smooth force, no switching point). Bisecting toward the kinks accepts panels whose two
    /// rules agree by chance: without the kinks as panel ends the value at `t = 2.5` is off by
    /// ~1e-10 (`y`) while its estimate says ~1e-16; with them it agrees to rounding.
    #[test]
    fn a_triangle_is_three_ramps() -> Res {
        let osc = Oscillator::new(2.0, 1.0, 4.0, 0.5)?;
        let tri = Force::formula("max(0, 1 - abs(t-1))")?;
        let ramp = Force::formula("t")?;
        let ts = [0.5, 1.5, 2.5, 3.0];
        let cut = run(&osc, &tri, &ts, true)?;
        let plain = run(&osc, &tri, &ts, false)?;
        let r = run(&osc, &ramp, &[0.5, 1.0, 1.5, 2.0, 2.5, 3.0], false)?;
        let at = |t: f64| -> (f64, f64) {
            if t <= 0.0 {
                return (0.0, 0.0);
            }
            let i = ((t / 0.5).round() as usize) - 1;
            (r[i].0, r[i].1)
        };
        let mut worst_plain = 0.0f64;
        for (j, &t) in ts.iter().enumerate() {
            let (a, da) = at(t);
            let (b, db) = at(t - 1.0);
            let (c, dc) = at(t - 2.0);
            let (w, dw) = (a - 2.0 * b + c, da - 2.0 * db + dc);
            assert!(
                (cut[j].0 - w).abs() <= 1e-14,
                "t = {t}: y {} vs {w}",
                cut[j].0
            );
            assert!(
                (cut[j].1 - dw).abs() <= 1e-14,
                "t = {t}: ydot {} vs {dw}",
                cut[j].1
            );
            assert!(
                (cut[j].0 - w).abs() <= cut[j].2 + 1e-15,
                "t = {t}: estimate"
            );
            worst_plain = worst_plain.max((plain[j].0 - w).abs());
        }
        eprintln!(
            "triangle: largest |y - 3 ramps| {worst_plain:.1e} without the kinks as panel ends"
        );
        Ok(())
    }
}
