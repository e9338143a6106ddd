//! The solver: initial-condition terms plus the forced part by the chosen method.
//!
//! `y = m y0 G' + m y1 G + G∗f` (Riemann–Liouville) or
//! `y = m y0 G' + c y0 H + m y1 G + G∗f = y0 (1 − k ∫_0^t G) + m y1 G + G∗f` (Caputo,
//! `H = L⁻¹[s^{α−1}/P]`); `ẏ` likewise with `G''`, `G'` (Caputo: `−k y0 G`) and `G'∗f`.

use crate::convolution;
use crate::error::Error;
use crate::force::Force;
use crate::kernel::{Deriv, ExpSum, Oscillator, exp_conv};
use crate::options::{
    ConvolutionOptions, Derivative, InitialConditions, MIN_CONVOLUTION_STEPS, Method, MethodUsed,
    Parallelism, QuadratureOptions,
};
use crate::quadrature;
use crate::wavelet;
use num_complex::Complex64;
use rayon::prelude::*;

/// A computed response with per-point error estimates.
#[derive(Debug, Clone, PartialEq)]
pub struct Response {
    /// the time points, as given
    pub t: Vec<f64>,
    /// displacement `y(t)`
    pub y: Vec<f64>,
    /// velocity `ẏ(t)`
    pub ydot: Vec<f64>,
    /// estimated absolute error of each `y`
    pub y_error: Vec<f64>,
    /// estimated absolute error of each `ẏ`
    pub ydot_error: Vec<f64>,
    /// the method used for the forced part
    pub method: MethodUsed,
    /// evaluations of `G`/`G'` pairs (quadrature, wavelet) or steps × modes (convolution)
    pub work: usize,
}

/// Responses `y(t)`, `ẏ(t)` of `m y'' + c D^α y + k y = f`, `y(0) = y0`, `ẏ(0) = y1`.
///
/// Riemann–Liouville (the paper's Eq. 21–22): `y = m y0 G'(t) + m y1 G(t) + ∫_0^t G(t−τ) f(τ) dτ`,
/// `ẏ = m y0 G''(t) + m y1 G'(t) + ∫_0^t G'(t−τ) f(τ) dτ`. Caputo replaces the `y0` terms by
/// `y0 (1 − k ∫_0^t G)` and `−k y0 G(t)`. The Green's function is represented by its complex
/// pole pair plus the branch-cut integral discretised by the trapezoidal rule in `ln r`
/// (a sum of about 150–300 exponentials, uniformly accurate on `[0, max t]`).
///
/// # Errors
/// [`Error::Time`] for a negative or non-finite time; [`Error::MethodNotApplicable`] when the
/// method does not apply to the force (closed form needs no/exponential/harmonic force;
/// quadrature and wavelet need a force defined by a formula or closed form; convolution of
/// samples needs `t_0 = 0` and `t ≤ t_last`); [`Error::NotConverged`] when the quadrature
/// cannot meet its tolerance; force evaluation errors.
///
/// # Accuracy
/// Against `tests/reference/response.json` (mpmath, 40 digits), `|y − y_ref| / max|y_ref|`:
/// closed form and quadrature ≤ 1e-14 on the paper's Fig. 1–2 cases and the free responses;
/// see `docs/response.md` for every method's measured error and cost.
///
/// # Examples
/// ```
/// use fracosc_response::*;
/// let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?;
/// let f = Force::exp(std::f64::consts::E, -6.0, 0.0)?;
/// let r = solve(&osc, &InitialConditions::rest(), &f, &Method::Auto, &[0.5], Parallelism::Sequential)?;
/// assert_eq!(r.method, MethodUsed::ClosedForm);
/// assert!((r.y[0] - 2.0439443087960967722759523321e-4).abs() < 1e-17);
/// # Ok::<(), fracosc_response::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Eq. 5–9, 21–22 (RL), 23–30 (closed forms), a6 (wavelet).
pub fn solve(
    osc: &Oscillator,
    ic: &InitialConditions,
    force: &Force,
    method: &Method,
    t: &[f64],
    par: Parallelism,
) -> Result<Response, Error> {
    for &ti in t {
        if !(ti.is_finite() && ti >= 0.0) {
            return Err(Error::Time {
                value: ti,
                allowed: "a finite time t >= 0",
            });
        }
    }
    let horizon = t.iter().copied().fold(0.0, f64::max);
    let es = ExpSum::new(osc, horizon)?;
    let resolved = resolve(method, force)?;
    // forced part
    let (fy, fyd, fye, fyde, method_used, work) = match resolved {
        Method::ClosedForm => {
            let exps = force
                .exponentials()
                .ok_or_else(|| Error::MethodNotApplicable {
                    method: "closed-form",
                    reason: format!(
                        "force '{}' is not exponential or harmonic",
                        force.describe()
                    ),
                })?;
            let rows = map_points(t, par, |ti| Ok(closed_form_point(&es, &exps, ti)))?;
            let n = es.modes() * t.len();
            let (a, b, c, d) = unzip4(rows);
            (a, b, c, d, MethodUsed::ClosedForm, n)
        }
        Method::Quadrature(opts) => {
            if let Force::Sampled(_) = force {
                return Err(Error::MethodNotApplicable {
                    method: "quadrature",
                    reason: "sampled forces are integrated by the convolution method".to_string(),
                });
            }
            let set = quadrature::PanelSet::new(&es, horizon);
            let rows = map_points(t, par, |ti| {
                quadrature::duhamel(&es, &set, &|x| force.eval(x), ti, opts.rtol())
            })?;
            let mut work = set.evaluations();
            let mut a = Vec::with_capacity(t.len());
            let mut b = Vec::with_capacity(t.len());
            let mut c = Vec::with_capacity(t.len());
            let mut d = Vec::with_capacity(t.len());
            for r in rows {
                a.push(r.y);
                b.push(r.ydot);
                c.push(r.y_error);
                d.push(r.ydot_error);
                work += r.evaluations;
            }
            (a, b, c, d, MethodUsed::Quadrature, work)
        }
        Method::Convolution(opts) => {
            let out = convolution::solve(&es, force, t, opts.steps(), par)?;
            (
                out.y,
                out.ydot,
                out.y_error,
                out.ydot_error,
                MethodUsed::Convolution,
                out.work,
            )
        }
        Method::Wavelet(opts) => {
            let out = wavelet::solve(&es, osc, force, t, &opts, par)?;
            (
                out.y,
                out.ydot,
                out.y_error,
                out.ydot_error,
                MethodUsed::Wavelet,
                out.work,
            )
        }
        Method::Auto => unreachable_auto()?,
    };
    // initial conditions
    let mut y = fy;
    let mut ydot = fyd;
    let mut y_error = fye;
    let mut ydot_error = fyde;
    if ic.y0() != 0.0 || ic.y1() != 0.0 {
        for (i, &ti) in t.iter().enumerate() {
            let (a, b, ea, eb) = ic_terms(&es, osc, ic, ti);
            y[i] += a;
            ydot[i] += b;
            y_error[i] += ea;
            ydot_error[i] += eb;
        }
    }
    Ok(Response {
        t: t.to_vec(),
        y,
        ydot,
        y_error,
        ydot_error,
        method: method_used,
        work,
    })
}

type Forced = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, MethodUsed, usize);

fn unreachable_auto() -> Result<Forced, Error> {
    Err(Error::MethodNotApplicable {
        method: "auto",
        reason: "internal: auto was not resolved".to_string(),
    })
}

/// Picks the method `auto` stands for.
pub(crate) fn resolve(method: &Method, force: &Force) -> Result<Method, Error> {
    Ok(match method {
        Method::Auto => match force {
            Force::None | Force::Exp { .. } | Force::Harmonic { .. } => Method::ClosedForm,
            Force::Formula(_) => Method::Quadrature(QuadratureOptions::new(1e-15)?),
            // Sampled forces use their own grid; the step count is not used.
            Force::Sampled(_) => {
                Method::Convolution(ConvolutionOptions::new(MIN_CONVOLUTION_STEPS)?)
            }
        },
        m => *m,
    })
}

fn map_points<T: Send>(
    t: &[f64],
    par: Parallelism,
    f: impl Fn(f64) -> Result<T, Error> + Sync + Send,
) -> Result<Vec<T>, Error> {
    match par {
        Parallelism::Sequential => t.iter().map(|&x| f(x)).collect(),
        Parallelism::Rayon => t.par_iter().map(|&x| f(x)).collect(),
    }
}

type Row = (f64, f64, f64, f64);

fn unzip4(rows: Vec<Row>) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut a = Vec::with_capacity(rows.len());
    let mut b = Vec::with_capacity(rows.len());
    let mut c = Vec::with_capacity(rows.len());
    let mut d = Vec::with_capacity(rows.len());
    for (w, x, y, z) in rows {
        a.push(w);
        b.push(x);
        c.push(y);
        d.push(z);
    }
    (a, b, c, d)
}

/// Closed form at one point: `Σ_force a_i Σ_modes w μ^d (e^{μt} − e^{λ_i t})/(μ − λ_i)`.
fn closed_form_point(es: &ExpSum, exps: &[(Complex64, Complex64)], t: f64) -> Row {
    let mut y = Complex64::new(0.0, 0.0);
    let mut yd = Complex64::new(0.0, 0.0);
    let mut abs_y = 0.0;
    let mut abs_yd = 0.0;
    for &(a, lambda) in exps {
        for (w, mu) in es.poles() {
            let v = a * w * exp_conv(mu, lambda, t);
            y += v;
            yd += v * mu;
            abs_y += v.norm();
            abs_yd += (v * mu).norm();
        }
        // lump mode μ = 0
        let v = a * es.lump * exp_conv(Complex64::new(0.0, 0.0), lambda, t);
        y += v;
        abs_y += v.norm();
        for (&r, &w) in es.r.iter().zip(&es.w) {
            let mu = Complex64::new(-r, 0.0);
            let v = a * w * exp_conv(mu, lambda, t);
            y += v;
            yd += v * mu;
            abs_y += v.norm();
            abs_yd += (v * mu).norm();
        }
    }
    let eps = 8.0 * f64::EPSILON;
    (y.re, yd.re, eps * abs_y, eps * abs_yd)
}

/// Initial-condition terms `(y, ẏ, err y, err ẏ)` at `t`.
fn ic_terms(es: &ExpSum, osc: &Oscillator, ic: &InitialConditions, t: f64) -> Row {
    let m = osc.m();
    let g = es.eval(t, Deriv::G);
    let dg = es.eval(t, Deriv::D1);
    let mut y = m * ic.y1() * g;
    let mut yd = m * ic.y1() * dg;
    let mut scale_y = (m * ic.y1()).abs() * (g.abs() + 1.0 / m);
    let mut scale_yd = (m * ic.y1()).abs() * (dg.abs() + 1.0 / m);
    if ic.y0() != 0.0 {
        match ic.derivative() {
            Derivative::RiemannLiouville => {
                let d2g = es.eval(t, Deriv::D2);
                y += m * ic.y0() * dg;
                yd += m * ic.y0() * d2g;
                scale_y += (m * ic.y0()).abs() * (1.0 / m);
                let s1 = es.s1.norm();
                scale_yd += (m * ic.y0()).abs() * (2.0 * (es.res * es.s1 * es.s1).norm() + s1 / m);
            }
            Derivative::Caputo => {
                // y = m y0 G' + c y0 H (no cancellation, unlike y0 (1 − k ∫G)); ẏ = −k y0 G
                let hv = if osc.c() > 0.0 { es.eval_h(t) } else { 0.0 };
                y += m * ic.y0() * dg + osc.c() * ic.y0() * hv;
                yd -= ic.y0() * osc.k() * g;
                scale_y += ic.y0().abs() * (dg.abs() + osc.c() * hv.abs() + 1.0 / m);
                scale_yd += (ic.y0() * osc.k()).abs() * (1.0 / m);
            }
        }
    }
    let eps = 16.0 * f64::EPSILON;
    (y, yd, eps * scale_y, eps * scale_yd)
}
