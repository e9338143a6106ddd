//! The paper's Coiflet quadrature of the Duhamel integral (Eq. a6 corrected):
//! `∫_0^t g(t, τ) dτ ≈ 2^{−j} Σ_{i=1−3N}^{⌈2^j t⌉−1} g(t, (i+M1)/2^j) [φ^f(2^j t − i) − φ^f(−i)]`
//! with `g(t, τ) = G(τ) f(t−τ)` for `τ ≥ 0` and the extension (a5)
//! `g(t, τ) = f(t) τ/m − f'(t) τ²/m` for `τ < 0`; for `ẏ` the kernel `G'(τ) f(t−τ)`, extended
//! by `f(t)/m − f'(t) τ/m`. Nodes past `τ = t` sample `f` at small negative arguments (its
//! analytic continuation). The error estimate is twice the largest difference from scale `j − 1`
//! over the requested points (plus the point's own difference): the method's order `4 − α` is
//! not reached uniformly, and a pointwise difference vanishes where the two scales cross.

use crate::convolution::ConvOut;
use crate::error::Error;
use crate::force::Scaled;
use crate::kernel::{ExpSum, Oscillator};
use crate::options::{CoifletFamily, Parallelism, WaveletOptions};
use fracosc_coiflet::{CoifletFilter, Family, Precision, SamplingQuadrature};
use rayon::prelude::*;

/// Most node evaluations over all time points.
const MAX_NODE_EVALUATIONS: f64 = 2e8;
/// Most nodes in the table of `G`, `G'` (memory).
const MAX_TABLE: f64 = 2e7;

/// `G`, `G'` at the rule's nodes `τ_i = (i + M1)/2^j ≥ 0`, computed once for all `t`.
struct NodeTable {
    /// index `i` of the first tabulated node
    first: i64,
    values: Vec<(f64, f64)>,
}

impl NodeTable {
    fn new(q: &SamplingQuadrature, es: &ExpSum, horizon: f64) -> Result<NodeTable, Error> {
        let rule = q.rule(horizon)?;
        let mut first = None;
        let mut values = Vec::new();
        for (k, &tau) in rule.nodes.iter().enumerate() {
            if tau >= 0.0 {
                if first.is_none() {
                    first = Some(rule.first_index + k as i64);
                }
                values.push(es.eval_pair(tau));
            }
        }
        Ok(NodeTable {
            first: first.unwrap_or(0),
            values,
        })
    }
}

/// `(y, ẏ)` forced parts at `t` by the rule `q`.
fn point(
    q: &SamplingQuadrature,
    table: &NodeTable,
    es: &ExpSum,
    m: f64,
    force: &Scaled<'_>,
    t: f64,
) -> Result<(f64, f64, usize), Error> {
    if t == 0.0 {
        return Ok((0.0, 0.0, 0));
    }
    let rule = q.rule(t)?;
    let ft = force.eval(t)?;
    let dft = force.derivative(t)?;
    let mut y = 0.0;
    let mut yd = 0.0;
    let mut evals = 0;
    for (k, (&tau, &w)) in rule.nodes.iter().zip(&rule.weights).enumerate() {
        if w == 0.0 {
            continue;
        }
        if tau < 0.0 {
            y += w * (ft * tau / m - dft * tau * tau / m);
            yd += w * (ft / m - dft * tau / m);
        } else {
            let idx = rule.first_index + k as i64 - table.first;
            let (g, dg) = match usize::try_from(idx).ok().and_then(|i| table.values.get(i)) {
                Some(&v) => v,
                None => {
                    evals += 1;
                    es.eval_pair(tau)
                }
            };
            let fv = force.eval(t - tau)?;
            y += w * g * fv;
            yd += w * dg * fv;
        }
    }
    Ok((y, yd, evals))
}

/// The wavelet method at every time point.
pub(crate) fn solve(
    es: &ExpSum,
    osc: &Oscillator,
    force: &Scaled<'_>,
    t: &[f64],
    opts: &WaveletOptions,
    par: Parallelism,
) -> Result<ConvOut, Error> {
    if force.force.samples().is_some() {
        return Err(Error::MethodNotApplicable {
            method: "wavelet",
            reason: "the wavelet method needs f and f' at any argument; sampled forces use the convolution method".to_string(),
        });
    }
    let family = match opts.family() {
        CoifletFamily::Paper => Family::Paper,
        CoifletFamily::Standard => Family::Standard,
    };
    let filter = CoifletFilter::new(opts.n() as u32, family, Precision::from_bits(64)?)?;
    let fine = SamplingQuadrature::new(&filter, opts.scale())?;
    let coarse = if opts.scale() > 0 {
        Some(SamplingQuadrature::new(&filter, opts.scale() - 1)?)
    } else {
        None
    };
    let horizon = t.iter().copied().fold(0.0, f64::max);
    let per_unit = 2f64.powi(opts.scale() as i32);
    let nodes: f64 = t
        .iter()
        .map(|&x| 1.5 * (x * per_unit + 3.0 * opts.n() as f64))
        .sum();
    if nodes > MAX_NODE_EVALUATIONS || horizon * per_unit > MAX_TABLE {
        return Err(Error::TooExpensive {
            what: "the wavelet quadrature",
            needed: nodes.max(horizon * per_unit),
            unit: "node evaluations (2^scale t per time point, at two scales)",
            limit: MAX_NODE_EVALUATIONS.min(MAX_TABLE),
            hint: "use a smaller --scale, fewer or shorter times, or the convolution method",
        });
    }
    let table_fine = NodeTable::new(&fine, es, horizon)?;
    let table_coarse = match &coarse {
        Some(c) => Some(NodeTable::new(c, es, horizon)?),
        None => None,
    };
    let m = osc.m();
    let one = |ti: f64| -> Result<(f64, f64, f64, f64, usize), Error> {
        let (y, yd, n) = point(&fine, &table_fine, es, m, force, ti)?;
        let (ey, eyd, n2) = match (&coarse, &table_coarse) {
            (Some(c), Some(tc)) => {
                let (y2, yd2, n2) = point(c, tc, es, m, force, ti)?;
                ((y - y2).abs(), (yd - yd2).abs(), n2)
            }
            _ => (y.abs(), yd.abs(), 0),
        };
        Ok((y, yd, ey, eyd, n + n2))
    };
    let rows: Result<Vec<_>, Error> = match par {
        Parallelism::Sequential => t.iter().map(|&x| one(x)).collect(),
        Parallelism::Rayon => t.par_iter().map(|&x| one(x)).collect(),
    };
    let rows = rows?;
    let mut out = ConvOut {
        y: Vec::with_capacity(t.len()),
        ydot: Vec::with_capacity(t.len()),
        y_error: Vec::with_capacity(t.len()),
        ydot_error: Vec::with_capacity(t.len()),
        work: table_fine.values.len() + table_coarse.as_ref().map_or(0, |c| c.values.len()),
    };
    // The pointwise difference between the scales vanishes where the two curves cross, and the
    // asymptotic order (4 − α for y, lower for ẏ near τ = 0) is not reached uniformly, so
    // each point is given the largest difference over all points, undivided, twice.
    let max_ey = rows.iter().map(|r| r.2).fold(0.0, f64::max);
    let max_eyd = rows.iter().map(|r| r.3).fold(0.0, f64::max);
    for (y, yd, ey, eyd, n) in rows {
        out.y.push(y);
        out.ydot.push(yd);
        out.y_error.push(ey + 2.0 * max_ey);
        out.ydot_error.push(eyd + 2.0 * max_eyd);
        out.work += n;
    }
    Ok(out)
}
