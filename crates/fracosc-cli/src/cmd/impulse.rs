//! `fracosc response --impulse I[,T0]`: the response `I G(t − t0)` to the force `I δ(t − t0)`
//! (0 before `t0`), added to the rest of the response.
//!
//! `I G(τ)` is the free response (Riemann–Liouville) from `y(0) = 0`, `ẏ(0) = I/m` at
//! `τ = t − t0`, so the solver's free-vibration path gives it with its error estimate, its
//! velocity `I G'(τ)`, its acceleration `I G''(τ)` and the derived outputs; above 15 digits
//! the same path is verified in arbitrary precision. At `t = t0` the values are the limits
//! from the right (`ẏ(t0) = I/m`).

use crate::common::Num;
use crate::error::{CliError, CliResult};
use fracosc::digits::{ForcingExact, Number, OscillatorExact, Real};
use fracosc::response::{
    self, Derivative, Force, InitialConditions, Method, Output, Outputs, Parallelism,
};
use rug::Float;

/// A parsed `--impulse I[,T0]`.
#[derive(Debug, Clone)]
pub struct Impulse {
    /// The impulse `I` (force × time).
    pub size: Num,
    /// When it acts, `t0 ≥ 0` (default 0).
    pub t0: Num,
}

/// Reads `--impulse I[,T0]`: `I` finite, `T0` finite and `≥ 0`.
pub fn read(src: &str) -> CliResult<Impulse> {
    let parts: Vec<&str> = src.split(',').map(str::trim).collect();
    if !(1..=2).contains(&parts.len()) {
        return Err(CliError::flag(
            "--impulse",
            src,
            "expected I or I,T0 (the impulse and the time it acts, T0 >= 0, default 0)",
        ));
    }
    let size = Num::new("--impulse", parts[0])?;
    let t0 = Num::new("--impulse", parts.get(1).copied().unwrap_or("0"))?;
    if t0.f < 0.0 {
        return Err(CliError::flag(
            "--impulse",
            src,
            "the time T0 of the impulse must be >= 0",
        ));
    }
    Ok(Impulse { size, t0 })
}

/// The impulse's part of every output, over all the time points (0 before `t0`).
#[derive(Debug, Clone)]
pub struct Part {
    /// `I G(t − t0)`.
    pub y: Vec<Number>,
    /// `I G'(t − t0)`.
    pub ydot: Vec<Number>,
    /// Error estimate (f64) or verified bound (above 15 digits) of `y`.
    pub y_error: Vec<f64>,
    /// The same for `ydot`.
    pub ydot_error: Vec<f64>,
    /// The derived outputs asked for (f64 only), with their errors.
    pub extra: Vec<(Output, Vec<f64>, Vec<f64>)>,
}

/// `x − y` at `prec` bits and whether it is exact.
fn sub_exact(x: &Float, y: &Float, prec: u32) -> (Float, bool) {
    let (d, ord) = Float::with_val_round(prec, x - y, rug::float::Round::Nearest);
    (d, ord == std::cmp::Ordering::Equal)
}

/// Computes the impulse's part at the times `ts` (f64 values `tf`).
///
/// # Errors
/// Bad input (exit 2) for an output that the impulse response does not have at a point
/// (`yddot`, `damper` at `t = t0` for `α > 1`, where `G''` is unbounded); the solver's
/// errors otherwise, through `map`.
#[allow(clippy::too_many_arguments)]
pub fn part(
    imp: &Impulse,
    osc: &OscillatorExact,
    digits: u32,
    ts: &[Real],
    tf: &[f64],
    extra: &[Output],
    map: &dyn Fn(fracosc::Error) -> CliError,
    map_r: &dyn Fn(response::Error) -> CliError,
) -> CliResult<Part> {
    let n = tf.len();
    let t0f = imp.t0.f;
    let idx: Vec<usize> = (0..n).filter(|&i| tf[i] >= t0f).collect();
    let zero = || {
        if digits > 15 {
            Number::Mp(Float::new(64))
        } else {
            Number::F64(0.0)
        }
    };
    let mut out = Part {
        y: (0..n).map(|_| zero()).collect(),
        ydot: (0..n).map(|_| zero()).collect(),
        y_error: vec![0.0; n],
        ydot_error: vec![0.0; n],
        extra: extra
            .iter()
            .map(|&o| (o, vec![0.0; n], vec![0.0; n]))
            .collect(),
    };
    if idx.is_empty() {
        return Ok(out);
    }
    if osc.alpha.to_f64() > 1.0 && osc.c.to_f64() > 0.0 && imp.size.f != 0.0 {
        if let Some(o) = extra
            .iter()
            .find(|o| matches!(o, Output::Yddot | Output::Damper))
        {
            if idx.iter().any(|&i| tf[i] == t0f) {
                return Err(CliError::BadInput(format!(
                    "--impulse with --output {}: at t = t0 = {} the acceleration after an impulse is unbounded for alpha > 1 (I G''(t - t0) ~ (t - t0)^(1-alpha)); ask for times other than t0",
                    o.name(),
                    imp.t0.src
                )));
            }
        }
    }
    let bits = crate::common::flag_precision(digits.max(17));
    let size = imp.size.real(digits)?;
    let t0 = imp.t0.real(digits)?;
    // y1 = I/m and τ = t − t0 at a precision where their rounding is far below the digits
    // asked for; what rounding is left is added to the error columns
    let prec = bits + 64;
    let (y1x, y1_ord) = Float::with_val_round(
        prec,
        size.to_float() / osc.m.to_float(),
        rug::float::Round::Nearest,
    );
    let y1 = Real::new(size.to_f64() / osc.m.to_f64(), y1x);
    let y1_exact = y1_ord == std::cmp::Ordering::Equal;
    let mut taus = Vec::with_capacity(idx.len());
    let mut tau_f = Vec::with_capacity(idx.len());
    let mut shift = Vec::with_capacity(idx.len());
    for &i in &idx {
        let f = tf[i] - t0f;
        // the rounding of the f64 subtraction, exactly (two-sum of t and −t0)
        let bb = f - tf[i];
        let r = ((tf[i] - (f - bb)) + (-t0f - bb)).abs();
        let (x, exact) = sub_exact(&ts[i].to_float(), &t0.to_float(), prec);
        taus.push(Real::new(f.max(0.0), x));
        tau_f.push(f.max(0.0));
        shift.push(if digits > 15 {
            if exact {
                0.0
            } else {
                tf[i].abs() * (-(f64::from(prec) - 1.0)).exp2()
            }
        } else {
            r
        });
    }
    let zero_r = Real::from_f64(0.0);
    let s = fracosc::digits::solve_exact(
        osc,
        &zero_r,
        &y1,
        Derivative::RiemannLiouville,
        &ForcingExact::F64(Force::none()),
        &Method::Auto,
        digits,
        &taus,
        Parallelism::Rayon,
    )
    .map_err(map)?;
    // relative rounding of y1 = I/m
    let rel = if digits > 15 {
        if y1_exact {
            0.0
        } else {
            (-(f64::from(prec) - 1.0)).exp2()
        }
    } else {
        2.0 * f64::EPSILON
    };
    for (j, &i) in idx.iter().enumerate() {
        let y = s.y[j].to_f64().abs();
        let yd = s.ydot[j].to_f64().abs();
        out.y_error[i] = s.y_error[j] + rel * y + 2.0 * shift[j] * yd;
        out.ydot_error[i] = s.ydot_error[j] + rel * yd;
        out.y[i] = s.y[j].clone();
        out.ydot[i] = s.ydot[j].clone();
    }
    // the velocity's share of the time rounding needs ÿ = I G''/m·m
    let need_acc = extra.iter().any(|o| !matches!(o, Output::Spring))
        || shift.iter().any(|&d| d > 0.0) && digits <= 15;
    if need_acc || !extra.is_empty() {
        let o = response::Oscillator::new(
            osc.m.to_f64(),
            osc.c.to_f64(),
            osc.k.to_f64(),
            osc.alpha.to_f64(),
        )
        .map_err(|e| map_r(response::Error::from(e)))?;
        let ic = InitialConditions::new(0.0, y1.to_f64(), Derivative::RiemannLiouville)
            .map_err(map_r)?;
        let mut want: Vec<Output> = extra.to_vec();
        if need_acc && !want.contains(&Output::Yddot) {
            want.push(Output::Yddot);
        }
        // G'' is unbounded at τ = 0 for α > 1: leave τ = 0 out of the acceleration
        let keep: Vec<usize> = (0..tau_f.len())
            .filter(|&j| !(tau_f[j] == 0.0 && osc.alpha.to_f64() > 1.0))
            .collect();
        let tk: Vec<f64> = keep.iter().map(|&j| tau_f[j]).collect();
        if !tk.is_empty() {
            let d: Outputs = response::solve_outputs(
                &o,
                &ic,
                &Force::none(),
                &Method::Auto,
                &tk,
                Parallelism::Rayon,
                &want,
            )
            .map_err(map_r)?;
            if let Some((acc, _)) = d.get(Output::Yddot) {
                for (q, &j) in keep.iter().enumerate() {
                    out.ydot_error[idx[j]] += 2.0 * shift[j] * acc[q].abs();
                }
            }
            for (o, v, e) in &mut out.extra {
                if let Some((dv, de)) = d.get(*o) {
                    for (q, &j) in keep.iter().enumerate() {
                        let i = idx[j];
                        v[i] = dv[q];
                        e[i] = de[q] + rel * dv[q].abs();
                    }
                }
            }
        }
    }
    Ok(out)
}

/// `a + b` (both f64 or both arbitrary precision, at the larger precision plus a guard).
pub fn add(a: &Number, b: &Number) -> Number {
    match (a, b) {
        (Number::F64(x), Number::F64(y)) => Number::F64(x + y),
        _ => {
            let xa = to_float(a);
            let xb = to_float(b);
            let prec = xa.prec().max(xb.prec()) + 64;
            Number::Mp(Float::with_val(prec, &xa + &xb))
        }
    }
}

fn to_float(x: &Number) -> Float {
    match x {
        Number::F64(v) => Float::with_val(53, *v),
        Number::Mp(v) => v.clone(),
    }
}
