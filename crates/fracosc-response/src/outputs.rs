//! Derived outputs of a response: the acceleration `ÿ`, the damper force `c D^α y`, the
//! spring force `k y`, the energy dissipated by the damper `∫_0^t c D^α y ẏ dτ`, and for a
//! harmonic load the steady state and the transient, each with an error estimate.
//!
//! `ÿ` comes from the same representation as `y`, not from differencing. In the Laplace
//! domain `L[ÿ] = s² Y − s y0 − y1`; with `s F = L[f'] + f(0)` and `m s² + c s^α = P − k` this is
//!
//! - Caputo, `0 < α ≤ 1` (and every convention when `c = 0`, or `y0 = 0` with
//!   Riemann–Liouville): `ÿ = G'∗f' + (f(0) − k y0) G' + m y1 G''`;
//! - Caputo, `1 < α < 2`: `ÿ = G'∗(f' − k y1) + (f(0) − k y0) G'`.
//!
//! Both are the velocity of an auxiliary problem: the velocity of the forced part with force
//! `f'` (by the chosen method, which integrates `G'` against the force exactly as it does for
//! `ẏ`) plus the velocity of a free (Riemann–Liouville) response with `y0' = y1`,
//! `y1' = (f(0) − k y0)/m` (closed form), plus `−k y1` times the velocity of the response to
//! a unit step (closed form). Riemann–Liouville with `y0 ≠ 0` and `c > 0` would need
//! `m y0 G'''(t)` (`~ t^{−α}`), which is not provided.
//!
//! Then `c D^α y = f − m ÿ − k y` (the convention of the chosen derivative is the one of the
//! equation), `k y`, and the dissipated energy by a composite Gauss–Legendre rule over `[0, t]`
//! on panels graded toward `t = 0`, bisected until the 20-point rule and the two 20-point
//! halves agree.

use crate::error::Error;
use crate::force::{Force, ForceKind, HarmonicKind};
use crate::gauss::gauss_legendre;
use crate::kernel::Oscillator;
use crate::options::{Derivative, InitialConditions, Method, Parallelism};
use crate::solve::{Response, solve};

/// One column of a response.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Output {
    /// displacement `y(t)`
    Y,
    /// velocity `ẏ(t)`
    Ydot,
    /// acceleration `ÿ(t)`
    Yddot,
    /// damper force `c D^α y(t)` (the chosen convention of `D^α`)
    Damper,
    /// spring force `k y(t)`
    Spring,
    /// energy dissipated by the damper, `∫_0^t c D^α y · ẏ dτ`
    Energy,
    /// steady state of a harmonic load, `Re[A e^{iωt} H(iω)]` (`H = 1/P`)
    Steady,
    /// transient of a harmonic load, `y − y_ss` (summed from the decaying modes, initial
    /// conditions included)
    Transient,
}

impl Output {
    /// Every output, in the order of the columns.
    pub const ALL: [Output; 8] = [
        Output::Y,
        Output::Ydot,
        Output::Yddot,
        Output::Damper,
        Output::Spring,
        Output::Energy,
        Output::Steady,
        Output::Transient,
    ];

    /// The column name: `y`, `ydot`, `yddot`, `damper`, `spring`, `energy`, `steady`,
    /// `transient`.
    ///
    /// # Examples
    /// ```
    /// assert_eq!(fracosc_response::Output::Damper.name(), "damper");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Output::Y => "y",
            Output::Ydot => "ydot",
            Output::Yddot => "yddot",
            Output::Damper => "damper",
            Output::Spring => "spring",
            Output::Energy => "energy",
            Output::Steady => "steady",
            Output::Transient => "transient",
        }
    }

    /// The output of a column name ([`Output::name`]).
    ///
    /// # Examples
    /// ```
    /// use fracosc_response::Output;
    /// assert_eq!(Output::from_name("energy"), Some(Output::Energy));
    /// assert_eq!(Output::from_name("force"), None);
    /// ```
    pub fn from_name(name: &str) -> Option<Output> {
        Output::ALL.into_iter().find(|o| o.name() == name)
    }
}

/// Values and their estimated absolute errors.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Series {
    /// the values, one per time point
    pub values: Vec<f64>,
    /// estimated absolute error of each value
    pub error: Vec<f64>,
}

/// A response with the derived outputs that were asked for.
#[derive(Debug, Clone, PartialEq)]
pub struct Outputs {
    /// `y`, `ẏ` and the method, as [`solve`] returns them
    pub response: Response,
    /// `ÿ`, when asked for
    pub yddot: Option<Series>,
    /// `c D^α y = f − m ÿ − k y`, when asked for
    pub damper: Option<Series>,
    /// `k y`, when asked for
    pub spring: Option<Series>,
    /// `∫_0^t c D^α y ẏ dτ`, when asked for
    pub energy: Option<Series>,
    /// the steady state of a harmonic load, when asked for
    pub steady: Option<Series>,
    /// the transient `y − y_ss` of a harmonic load, when asked for
    pub transient: Option<Series>,
}

impl Outputs {
    /// The values and errors of one output.
    pub fn get(&self, output: Output) -> Option<(&[f64], &[f64])> {
        match output {
            Output::Y => Some((&self.response.y, &self.response.y_error)),
            Output::Ydot => Some((&self.response.ydot, &self.response.ydot_error)),
            Output::Yddot => view(&self.yddot),
            Output::Damper => view(&self.damper),
            Output::Spring => view(&self.spring),
            Output::Energy => view(&self.energy),
            Output::Steady => view(&self.steady),
            Output::Transient => view(&self.transient),
        }
    }
}

fn view(x: &Option<Series>) -> Option<(&[f64], &[f64])> {
    x.as_ref().map(|s| (&s.values[..], &s.error[..]))
}

/// The response and the derived outputs `ÿ`, `c D^α y`, `k y`, `∫_0^t c D^α y ẏ dτ`.
///
/// `y` and `ẏ` are exactly those of [`solve`]. `ÿ = G'∗f' + (f(0) − k y0) G' + m y1 G''`
/// (Caputo `1 < α < 2`: `G'∗(f' − k y1) + (f(0) − k y0) G'`), the forced part by the chosen
/// method with the force `f'`, the rest in closed form; a jump `J` of a formula force at `s`
/// adds its Dirac term's share `J G'(t − s)`. The damper force is
/// `f − m ÿ − k y`; its error bound adds `m` times that of `ÿ`, `k` times that of `y`, and
/// the rounding of the sum `4 eps (|f| + m|ÿ| + k|y|)` — where the three terms cancel (light
/// damping) its *relative* error grows accordingly, and the error column says so. The energy
/// is a composite 20-point Gauss–Legendre rule over panels graded toward `t = 0` (the first
/// one mapped by `t = a u^q`, `q = 1/(2 − α)` for `α > 1`, which makes the `t^{1−α}` of
/// Riemann–Liouville initial velocities smooth), bisected until the whole-panel rule and the
/// two half-panel rules agree to `1e-14` of `∫|c D^α y ẏ|`; its error estimate adds that
/// difference to the integrand's own error bounds integrated.
///
/// # Errors
/// As [`solve`]; [`Error::OutputNotSupported`] for `yddot`, `damper` or `energy` with a
/// sampled force (no derivative), with Riemann–Liouville `y0 ≠ 0` and `c > 0` (needs
/// `G'''`), or at `t = 0` with Riemann–Liouville `y1 ≠ 0`, `c > 0`, `α > 1` (`ÿ` is unbounded
/// there), for `energy` with a formula force that jumps; force-derivative errors
/// ([`Error::FormulaDerivative`], [`Error::NonFiniteForce`]).
///
/// # Accuracy
/// Against exact `ÿ` (classical `c = 0` and `α = 1` oscillators) within the error column,
/// about `1e-15` relative to `max|ÿ|` for closed forms and the quadrature; the energy agrees
/// with the work balance `∫ f ẏ − [m ẏ²/2 + k y²/2]_0^t` to its estimate (`docs/theory.md`).
///
/// # Examples
/// ```
/// use fracosc_response::*;
/// let osc = Oscillator::new(1.0, 0.0, 4.0, 0.5)?;
/// let ic = InitialConditions::new(1.0, 0.0, Derivative::Caputo)?;
/// let r = solve_outputs(&osc, &ic, &Force::none(), &Method::Auto, &[0.3],
///     Parallelism::Sequential, &[Output::Yddot])?;
/// // y = cos 2t, ÿ = −4 cos 2t
/// assert!((r.yddot.unwrap().values[0] + 4.0 * 0.6f64.cos()).abs() < 1e-13);
/// # Ok::<(), fracosc_response::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Eq. 5–9, 21–22; `docs/theory.md` (derived outputs).
pub fn solve_outputs(
    osc: &Oscillator,
    ic: &InitialConditions,
    force: &Force,
    method: &Method,
    t: &[f64],
    par: Parallelism,
    outputs: &[Output],
) -> Result<Outputs, Error> {
    let want = |o: Output| outputs.contains(&o);
    let jumps = if want(Output::Yddot) || want(Output::Damper) || want(Output::Energy) {
        formula_jumps(force, t)?
    } else {
        Vec::new()
    };
    if let Some(&(s, _, _)) = jumps.first()
        && want(Output::Energy)
    {
        return Err(Error::OutputNotSupported {
            output: "energy",
            reason: format!(
                "the force jumps (at t = {s}{}) and the dissipated energy is not computed across a jump of the load; yddot and damper are (with the jumps' share J G'(t - s))",
                if jumps.len() > 1 { ", …" } else { "" }
            ),
        });
    }
    let response = solve(osc, ic, force, method, t, par)?;
    let eps = f64::EPSILON;
    let needs_accel = want(Output::Yddot) || want(Output::Damper);
    let (yddot, damper) = if needs_accel {
        let name = if want(Output::Yddot) {
            Output::Yddot
        } else {
            Output::Damper
        };
        let mut acc = accel(osc, ic, force, method, t, par, name)?;
        add_jumps(osc, &jumps, t, &mut acc)?;
        let damper = if want(Output::Damper) {
            let mut d = Series::default();
            for (i, &ti) in t.iter().enumerate() {
                let (v, e) = damper_at(osc, force, ti, &response, i, &acc)?;
                d.values.push(v);
                d.error.push(e);
            }
            Some(d)
        } else {
            None
        };
        (want(Output::Yddot).then_some(acc), damper)
    } else {
        (None, None)
    };
    let spring = want(Output::Spring).then(|| {
        let k = osc.k();
        Series {
            values: response.y.iter().map(|y| k * y).collect(),
            error: response
                .y
                .iter()
                .zip(&response.y_error)
                .map(|(y, e)| k * e + eps * (k * y).abs())
                .collect(),
        }
    });
    let energy = if want(Output::Energy) {
        Some(energy(osc, ic, force, method, t, par)?)
    } else {
        None
    };
    let (steady, transient) = if want(Output::Steady) || want(Output::Transient) {
        let (s, tr) = split(osc, ic, force, t, par, want(Output::Steady))?;
        (
            want(Output::Steady).then_some(s),
            want(Output::Transient).then_some(tr),
        )
    } else {
        (None, None)
    };
    Ok(Outputs {
        response,
        yddot,
        damper,
        spring,
        energy,
        steady,
        transient,
    })
}

/// The steady state and the transient of a harmonic load (see [`Output::Steady`]): the
/// forced part split mode by mode, the free response of the initial conditions added to the
/// transient.
fn split(
    osc: &Oscillator,
    ic: &InitialConditions,
    force: &Force,
    t: &[f64],
    par: Parallelism,
    steady_asked: bool,
) -> Result<(Series, Series), Error> {
    let name = if steady_asked { "steady" } else { "transient" };
    let refuse = |reason: &str| Error::OutputNotSupported {
        output: name,
        reason: reason.to_string(),
    };
    if !matches!(force.kind(), ForceKind::Harmonic { .. }) {
        return Err(refuse(
            "the steady state and the transient are defined for a harmonic force (A sin(omega t) or A cos(omega t)); for other loads use y",
        ));
    }
    if osc.c() == 0.0 {
        return Err(refuse(
            "the undamped oscillator (c = 0) does not settle to a steady state: its free vibration never decays",
        ));
    }
    if osc.k() == 0.0 && osc.alpha() > 1.0 {
        return Err(refuse(
            "with k = 0 and alpha > 1 the response drifts (G grows like t^(alpha-1)): there is no steady state to split off",
        ));
    }
    let [ss, ess, tr, etr] = crate::solve::harmonic_split(osc, force, t, par)?;
    let mut transient = Series {
        values: tr,
        error: etr,
    };
    if ic.y0() != 0.0 || ic.y1() != 0.0 {
        let free = solve(osc, ic, &Force::none(), &Method::Auto, t, par)?;
        for i in 0..t.len() {
            transient.values[i] += free.y[i];
            transient.error[i] += free.y_error[i] + f64::EPSILON * transient.values[i].abs();
        }
    }
    Ok((
        Series {
            values: ss,
            error: ess,
        },
        transient,
    ))
}

/// The jumps `(s, J, right_at_s)` of a formula force on `[0, max t]`: its switching points
/// (`Expr::breakpoints`) where the values 4 ulps to either side differ by more than rounding
/// (`right_at_s`: the formula takes its right value at `s`). Kinks (`abs`, `min`, `max`) are
/// not jumps.
fn formula_jumps(force: &Force, t: &[f64]) -> Result<Vec<(f64, f64, bool)>, Error> {
    if !matches!(force.kind(), ForceKind::Formula(_)) {
        return Ok(Vec::new());
    }
    let horizon = t.iter().copied().fold(0.0, f64::max);
    let side = |s: f64, k: i64| f64::from_bits((s.to_bits() as i64 + k) as u64);
    let mut jumps = Vec::new();
    for s in force.switching_points(0.0, horizon) {
        if s <= 0.0 {
            continue;
        }
        let (left, right, at) = (
            force.eval(side(s, -4))?,
            force.eval(side(s, 4))?,
            force.eval(s)?,
        );
        let j = right - left;
        if j.abs() > 64.0 * f64::EPSILON * (left.abs() + right.abs()) {
            jumps.push((s, j, (at - right).abs() < (at - left).abs()));
        }
    }
    Ok(jumps)
}

/// Adds the jumps' share to the acceleration. A jump `J` of `f` at `s` is a Dirac term
/// `J δ(t − s)` in `f'`, which the route `ÿ = G' ∗ f' + …` does not see (the derivative of a
/// step is 0 away from its switching point): its share `J G'(t − s)` is added for `t > s`
/// (at `t = s` when the formula takes its right value there). The damper force
/// `f − m ÿ − k y` follows from the corrected `ÿ`.
fn add_jumps(
    osc: &Oscillator,
    jumps: &[(f64, f64, bool)],
    t: &[f64],
    acc: &mut Series,
) -> Result<(), Error> {
    if jumps.is_empty() {
        return Ok(());
    }
    let g = fracosc_green::Green::new(*osc)?;
    let m = osc.m();
    for (i, &x) in t.iter().enumerate() {
        for &(s, j, right_at_s) in jumps {
            if x > s || (x == s && right_at_s) {
                let dg = g.eval(x - s, fracosc_green::Kernel::DG)?;
                acc.values[i] += j * dg;
                // G' to ~1e-16 of max|G'| (~1/m), and the jump's own rounding
                acc.error[i] += j.abs() * (2e-16 / m + 4.0 * f64::EPSILON * dg.abs());
            }
        }
    }
    Ok(())
}

/// `f(t) − m ÿ − k y` at point `i` with its error bound.
fn damper_at(
    osc: &Oscillator,
    force: &Force,
    t: f64,
    r: &Response,
    i: usize,
    acc: &Series,
) -> Result<(f64, f64), Error> {
    let eps = f64::EPSILON;
    let (m, k) = (osc.m(), osc.k());
    if osc.c() == 0.0 {
        // no damper: exactly zero, not the rounding of f − m ÿ − k y
        return Ok((0.0, 0.0));
    }
    let f = force.eval(t)?;
    let a = acc.values[i];
    let y = r.y[i];
    let v = f - m * a - k * y;
    let e =
        m * acc.error[i] + k * r.y_error[i] + 4.0 * eps * (f.abs() + (m * a).abs() + (k * y).abs());
    Ok((v, e))
}

/// The acceleration `ÿ` at the points `t` (see the module documentation).
#[allow(clippy::needless_range_loop)]
fn accel(
    osc: &Oscillator,
    ic: &InitialConditions,
    force: &Force,
    method: &Method,
    t: &[f64],
    par: Parallelism,
    output: Output,
) -> Result<Series, Error> {
    let (m, c, k, alpha) = (osc.m(), osc.c(), osc.k(), osc.alpha());
    let name = output.name();
    if ic.derivative() == Derivative::RiemannLiouville && ic.y0() != 0.0 && c > 0.0 {
        return Err(Error::OutputNotSupported {
            output: name,
            reason: "with the Riemann-Liouville derivative and y0 != 0 the acceleration carries m y0 G'''(t) (~ t^-alpha), which is not computed; use y0 = 0 or the Caputo derivative (outputs y, ydot and spring are available)".to_string(),
        });
    }
    // the part driven by f': (force, factor)
    let part: Option<(Force, f64)> = match force.kind() {
        ForceKind::None => None,
        ForceKind::Exp { h, v, .. } => Some((force.clone(), v * h.ln())),
        ForceKind::Harmonic {
            kind,
            omega,
            amplitude,
        } => Some(match kind {
            HarmonicKind::Sin => (
                Force::harmonic(HarmonicKind::Cos, omega, amplitude * omega)?,
                1.0,
            ),
            HarmonicKind::Cos => (
                Force::harmonic(HarmonicKind::Sin, omega, -amplitude * omega)?,
                1.0,
            ),
        }),
        ForceKind::Formula(f) => Some((Force::from_formula(f.derivative_formula()?), 1.0)),
        ForceKind::Sampled(_) => {
            return Err(Error::OutputNotSupported {
                output: name,
                reason: "a sampled force has no derivative to integrate (the acceleration is G' f(0) + G' * f'); outputs y, ydot and spring are available for --force-csv".to_string(),
            });
        }
        #[allow(unreachable_patterns)]
        _ => {
            return Err(Error::OutputNotSupported {
                output: name,
                reason: "this kind of force is not supported".to_string(),
            });
        }
    };
    let f0 = force.eval(0.0)?;
    let caputo_high = ic.derivative() == Derivative::Caputo && alpha > 1.0 && c > 0.0;
    let (a_ic, b_ic, step) = if caputo_high {
        (0.0, (f0 - k * ic.y0()) / m, -k * ic.y1())
    } else {
        (ic.y1(), (f0 - k * ic.y0()) / m, 0.0)
    };
    if a_ic != 0.0 && alpha > 1.0 && c > 0.0 && t.contains(&0.0) {
        return Err(Error::OutputNotSupported {
            output: name,
            reason: "at t = 0 with the Riemann-Liouville derivative, y1 != 0 and alpha > 1 the acceleration is unbounded (m y1 G''(t) ~ t^(1-alpha)); ask for t > 0".to_string(),
        });
    }
    let n = t.len();
    let mut out = Series {
        values: vec![0.0; n],
        error: vec![0.0; n],
    };
    let mut abs = vec![0.0; n];
    let mut add = |r: &Response, factor: f64| {
        for i in 0..n {
            let v = factor * r.ydot[i];
            out.values[i] += v;
            out.error[i] += factor.abs() * r.ydot_error[i];
            abs[i] += v.abs();
        }
    };
    let rest = InitialConditions::rest();
    if let Some((fd, factor)) = &part
        && *factor != 0.0
    {
        let r = solve(osc, &rest, fd, method, t, par)?;
        add(&r, *factor);
    }
    if a_ic != 0.0 || b_ic != 0.0 {
        let free = InitialConditions::new(a_ic, b_ic, Derivative::RiemannLiouville)?;
        let r = solve(osc, &free, &Force::none(), &Method::ClosedForm, t, par)?;
        add(&r, 1.0);
    }
    if step != 0.0 {
        // the unit step as 2^(0 t + 0)
        let unit = Force::exp(2.0, 0.0, 0.0)?;
        let r = solve(osc, &rest, &unit, &Method::ClosedForm, t, par)?;
        add(&r, step);
    }
    // at t = 0 exactly: m ÿ(0) = f(0) − k y0 − c D^α y(0), with D^α y(0) = c y1 for α = 1
    // and 0 otherwise (Caputo; Riemann–Liouville with y0 = 0, and y1 = 0 when α > 1)
    let at_zero = (f0 - k * ic.y0() - if alpha == 1.0 { c * ic.y1() } else { 0.0 }) / m;
    for i in 0..n {
        if t[i] == 0.0 {
            out.values[i] = at_zero;
            out.error[i] = 0.0;
            abs[i] = at_zero.abs();
        }
        out.error[i] += 4.0 * f64::EPSILON * abs[i];
        if !(out.values[i].is_finite() && out.error[i].is_finite()) {
            return Err(Error::Overflow {
                quantity: "yddot",
                t: t[i],
            });
        }
    }
    Ok(out)
}

/// Gauss points of each energy panel (and of each half).
const ENERGY_NODES: usize = 20;
/// Graded panels toward `t = 0` (ratio 1/4).
const ENERGY_GRADED: usize = 12;
/// Most panels of the energy quadrature.
pub const MAX_ENERGY_PANELS: usize = 20_000;
/// Relative tolerance of the energy quadrature (to `∫|c D^α y ẏ|`).
const ENERGY_RTOL: f64 = 1e-14;
/// Points per call of the response solver.
const BATCH: usize = 4096;

/// A panel `t = a + (b − a) u^q`, `u ∈ [u0, u1] ⊂ [0, 1]`.
#[derive(Debug, Clone, Copy)]
struct Panel {
    a: f64,
    b: f64,
    q: f64,
    u0: f64,
    u1: f64,
}

impl Panel {
    fn nodes(&self, x: &[f64], w: &[f64], out: &mut Vec<(f64, f64)>) {
        let half = 0.5 * (self.u1 - self.u0);
        let mid = 0.5 * (self.u1 + self.u0);
        let len = self.b - self.a;
        for (xi, wi) in x.iter().zip(w) {
            let u = mid + half * xi;
            if self.q == 1.0 {
                out.push((self.a + len * u, wi * half * len));
            } else {
                let uq = u.powf(self.q);
                out.push((
                    self.a + len * uq,
                    wi * half * len * self.q * uq / u.max(f64::MIN_POSITIVE),
                ));
            }
        }
    }

    fn halves(&self) -> [Panel; 2] {
        let m = 0.5 * (self.u0 + self.u1);
        [Panel { u1: m, ..*self }, Panel { u0: m, ..*self }]
    }

    /// `t` at `u`.
    fn at(&self, u: f64) -> f64 {
        if u == 1.0 {
            self.b
        } else {
            self.a + (self.b - self.a) * u.powf(self.q)
        }
    }
}

/// The integrand `(f − m ÿ − k y) ẏ` and its error bound at the points `t`.
fn integrand(
    osc: &Oscillator,
    ic: &InitialConditions,
    force: &Force,
    method: &Method,
    t: &[f64],
    par: Parallelism,
) -> Result<(Vec<f64>, Vec<f64>), Error> {
    let mut v = Vec::with_capacity(t.len());
    let mut e = Vec::with_capacity(t.len());
    for chunk in t.chunks(BATCH) {
        let r = solve(osc, ic, force, method, chunk, par)?;
        let acc = accel(osc, ic, force, method, chunk, par, Output::Energy)?;
        for (i, &ti) in chunk.iter().enumerate() {
            let (d, ed) = damper_at(osc, force, ti, &r, i, &acc)?;
            let yd = r.ydot[i];
            let eyd = r.ydot_error[i];
            v.push(d * yd);
            e.push(yd.abs() * ed + d.abs() * eyd + ed * eyd + 2.0 * f64::EPSILON * (d * yd).abs());
        }
    }
    Ok((v, e))
}

/// The energy `∫_0^t (f − m ÿ − k y) ẏ dτ` at each point of `t`.
fn energy(
    osc: &Oscillator,
    ic: &InitialConditions,
    force: &Force,
    method: &Method,
    t: &[f64],
    par: Parallelism,
) -> Result<Series, Error> {
    let (m, c, k, alpha) = (osc.m(), osc.c(), osc.k(), osc.alpha());
    let mut out = Series {
        values: vec![0.0; t.len()],
        error: vec![0.0; t.len()],
    };
    if c == 0.0 {
        // no damper, no dissipation
        return Ok(out);
    }
    let mut ends: Vec<f64> = t.iter().copied().filter(|&x| x > 0.0).collect();
    ends.sort_by(f64::total_cmp);
    ends.dedup();
    if ends.is_empty() {
        return Ok(out);
    }
    // panel width: the oscillator's time unit, and the force's rate for closed forms
    let mut unit = if k > 0.0 {
        (m / k).sqrt()
    } else {
        (m / c).powf(1.0 / (2.0 - alpha))
    };
    match force.kind() {
        ForceKind::Harmonic { omega, .. } if omega != 0.0 => unit = unit.min(1.0 / omega.abs()),
        ForceKind::Exp { h, v, .. } if v != 0.0 => unit = unit.min(1.0 / (v * h.ln()).abs()),
        _ => {}
    }
    let width = 2.0 * unit;
    let q = if alpha > 1.0 {
        (1.0 / (2.0 - alpha)).min(40.0)
    } else {
        1.0
    };
    let mut panels: Vec<(Panel, usize)> = Vec::new();
    let mut prev = 0.0;
    for (j, &b) in ends.iter().enumerate() {
        let len = b - prev;
        let count = ((len / width).ceil() as usize).max(1);
        if panels.len() + count > MAX_ENERGY_PANELS {
            return Err(Error::TooExpensive {
                what: "the energy quadrature",
                needed: (panels.len() + count) as f64,
                unit: "panels (about t / sqrt(m/k))",
                limit: MAX_ENERGY_PANELS as f64,
                hint: "ask for a shorter time",
            });
        }
        for i in 0..count {
            let a = prev + len * i as f64 / count as f64;
            let bb = if i + 1 == count {
                b
            } else {
                prev + len * (i + 1) as f64 / count as f64
            };
            if j == 0 && i == 0 {
                // graded toward 0, the first one mapped by u^q
                let mut edge = bb;
                let mut bounds = vec![bb];
                for _ in 0..ENERGY_GRADED {
                    edge *= 0.25;
                    bounds.push(edge);
                }
                bounds.reverse();
                panels.push((
                    Panel {
                        a: 0.0,
                        b: bounds[0],
                        q,
                        u0: 0.0,
                        u1: 1.0,
                    },
                    j,
                ));
                for w in bounds.windows(2) {
                    panels.push((
                        Panel {
                            a: w[0],
                            b: w[1],
                            q: 1.0,
                            u0: 0.0,
                            u1: 1.0,
                        },
                        j,
                    ));
                }
            } else {
                panels.push((
                    Panel {
                        a,
                        b: bb,
                        q: 1.0,
                        u0: 0.0,
                        u1: 1.0,
                    },
                    j,
                ));
            }
        }
        prev = b;
    }
    let (x, w) = gauss_legendre(ENERGY_NODES);
    // accepted: (interval, value, error)
    let mut done: Vec<(usize, f64, f64)> = Vec::new();
    let mut scale = 0.0;
    let mut first = true;
    let mut todo = panels;
    let mut total = todo.len();
    while !todo.is_empty() {
        let mut nodes = Vec::with_capacity(todo.len() * 3 * ENERGY_NODES);
        for (p, _) in &todo {
            p.nodes(&x, &w, &mut nodes);
            for h in p.halves() {
                h.nodes(&x, &w, &mut nodes);
            }
        }
        let ts: Vec<f64> = nodes.iter().map(|n| n.0).collect();
        let (v, e) = integrand(osc, ic, force, method, &ts, par)?;
        let per = 3 * ENERGY_NODES;
        let mut results = Vec::with_capacity(todo.len());
        for (pi, _) in todo.iter().enumerate() {
            let s = pi * per;
            let (mut whole, mut halves, mut abs, mut err) = (0.0, 0.0, 0.0, 0.0);
            for j in 0..ENERGY_NODES {
                whole += nodes[s + j].1 * v[s + j];
            }
            for j in ENERGY_NODES..per {
                let wt = nodes[s + j].1;
                halves += wt * v[s + j];
                abs += wt * v[s + j].abs();
                err += wt * e[s + j];
            }
            results.push((whole, halves, abs, err));
        }
        if first {
            scale = results.iter().map(|r| r.2).sum::<f64>();
            first = false;
        }
        let tmax = ends[ends.len() - 1];
        let mut next = Vec::new();
        for ((p, j), (whole, halves, abs, err)) in todo.into_iter().zip(results) {
            let diff = (whole - halves).abs();
            let frac = ((p.at(p.u1) - p.at(p.u0)) / tmax).max(1e-3);
            let ok = diff <= ENERGY_RTOL * scale * frac || diff <= 64.0 * f64::EPSILON * abs;
            if ok || total >= MAX_ENERGY_PANELS {
                done.push((j, halves, diff + err + 4.0 * f64::EPSILON * abs));
            } else {
                for h in p.halves() {
                    next.push((h, j));
                }
                total += 1;
            }
        }
        todo = next;
    }
    // cumulative sums at the interval ends
    let mut per_interval = vec![(0.0, 0.0); ends.len()];
    for (j, v, e) in done {
        per_interval[j].0 += v;
        per_interval[j].1 += e;
    }
    let mut cum = Vec::with_capacity(ends.len());
    let (mut sv, mut se) = (0.0, 0.0);
    for (v, e) in per_interval {
        sv += v;
        se += e;
        cum.push((sv, se + 2.0 * f64::EPSILON * sv.abs()));
    }
    for (i, &ti) in t.iter().enumerate() {
        if ti > 0.0 {
            let j = ends.partition_point(|&x| x < ti);
            out.values[i] = cum[j].0;
            out.error[i] = cum[j].1;
        }
        if !(out.values[i].is_finite() && out.error[i].is_finite()) {
            return Err(Error::Overflow {
                quantity: "energy",
                t: ti,
            });
        }
    }
    Ok(out)
}
