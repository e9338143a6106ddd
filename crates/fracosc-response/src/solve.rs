//! The solver: initial-condition terms plus the forced part by the chosen method.
//!
//! `y = m y0 G' + m y1 G + G∗f` (Riemann–Liouville) or
//! `y = m y0 G' + c y0 H + m y1 G + G∗f = y0 (1 − k ∫_0^t G) + m y1 G + G∗f` (Caputo,
//! `H = L⁻¹[s^{α−1}/P]`); `ẏ` likewise with `G''`, `G'` (Caputo: `−k y0 G`) and `G'∗f`.

use crate::convolution;
use crate::error::Error;
use crate::force::{Force, Scaled};
use crate::kernel::{Deriv, ExpSum, Oscillator, Shape, exp_conv, exprel, psi1_complex};
use crate::options::{
    ConvolutionOptions, Derivative, InitialConditions, MIN_CONVOLUTION_STEPS, Method, MethodUsed,
    Parallelism, QuadratureGrid, QuadratureOptions,
};
use crate::quadrature;
use crate::stepping;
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
    crate::kernel::supported(osc.m(), osc.c(), osc.k(), osc.alpha())?;
    let shape = crate::kernel::shape_of(osc);
    let resolved = resolve(method, force, shape)?;
    if shape == Shape::Growing {
        let refuse = |name: &'static str, what: &str| Error::MethodNotApplicable {
            method: name,
            reason: format!(
                "for k = 0 with 1 < alpha < 2 (alpha = {}) the Green's function grows like \
                 t^(alpha-1)/(c Gamma(alpha)) and has no exponential-sum form, which {what} \
                 needs; the quadrature method (--method quadrature, chosen by auto) takes this \
                 oscillator with any force given by a formula or closed form",
                osc.alpha()
            ),
        };
        match resolved {
            Method::ClosedForm => return Err(refuse("closed-form", "the closed form")),
            Method::Convolution(_) => {
                return Err(refuse(
                    "convolution",
                    "the convolution (and so a sampled force)",
                ));
            }
            Method::Wavelet(_) => return Err(refuse("wavelet", "the wavelet method's table")),
            _ => {}
        }
    }
    let units = Units::of(osc)?;
    if units.scaled() && matches!(resolved, Method::Wavelet(_)) {
        return Err(Error::MethodNotApplicable {
            method: "wavelet",
            reason: format!(
                "the oscillator's time scale {:e} (sqrt(m/k), or (m/c)^(1/(2-alpha)) for k = 0) is \
                 far from 1 while the wavelet step 2^-scale is in units of t; use the quadrature \
                 or convolution method",
                scale2(1.0, units.nt)
            ),
        });
    }
    let Normalised {
        nosc,
        tau,
        horizon,
        es,
        sf,
    } = units.normalise(osc, force, t)?;
    let t_in = t;
    let t = &tau[..];
    // forced part
    let (fy, fyd, fye, fyde, method_used, work) = match resolved {
        Method::ClosedForm => {
            let exps = sf
                .exponentials()
                .ok_or_else(|| Error::MethodNotApplicable {
                    method: "closed-form",
                    reason: format!(
                        "force '{}' is not exponential or harmonic",
                        force.describe()
                    ),
                })?;
            check_phase(&exps, t, t_in)?;
            let rows = map_points(t, par, |ti| Ok(closed_form_point(&es, &exps, ti)))?;
            let n = es.modes() * t.len();
            let (a, b, c, d) = unzip4(rows);
            (a, b, c, d, MethodUsed::ClosedForm, n)
        }
        Method::Quadrature(opts) => {
            if force.samples().is_some() {
                return Err(Error::MethodNotApplicable {
                    method: "quadrature",
                    reason: "sampled forces are integrated by the convolution method".to_string(),
                });
            }
            let stepped = match opts.grid() {
                QuadratureGrid::Stepping => true,
                QuadratureGrid::PerPoint => false,
                QuadratureGrid::Auto => stepping::worthwhile(&es, t),
            };
            if stepped {
                let out = stepping::solve(&es, &|x| sf.eval(x), t, opts.rtol(), par)?;
                (
                    out.y,
                    out.ydot,
                    out.y_error,
                    out.ydot_error,
                    MethodUsed::Quadrature,
                    out.work,
                )
            } else {
                quadrature::check_budget(&es, t)?;
                let set = quadrature::PanelSet::for_force(&es, horizon, &sf)?;
                let rows = map_points(t, par, |ti| {
                    quadrature::duhamel(&es, &set, &|x| sf.eval(x), ti, opts.rtol())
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
        }
        Method::Convolution(opts) => {
            let out = convolution::solve(&es, &sf, t, opts.steps(), par)?;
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
            let out = wavelet::solve(&es, &nosc, &sf, t, &opts, par)?;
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
    // initial conditions (in normalised time: Y'(0) = T ẏ(0))
    let mut y = fy;
    let mut ydot = fyd;
    let mut y_error = fye;
    let mut ydot_error = fyde;
    let nic = InitialConditions::new(ic.y0(), scale2(ic.y1(), units.nt), ic.derivative()).map_err(
        |_| Error::Overflow {
            quantity: "the initial velocity in the oscillator's time unit",
            t: 0.0,
        },
    )?;
    if nic.y0() != 0.0 || nic.y1() != 0.0 {
        for (i, &ti) in t.iter().enumerate() {
            let (a, b, ea, eb) = ic_terms(&es, &nosc, &nic, ti)?;
            y[i] += a;
            ydot[i] += b;
            y_error[i] += ea;
            ydot_error[i] += eb;
        }
    }
    // a nearly critical α = 1 taken as critical: its relative model change, on the response's
    // own size and the initial values' (all in normalised time)
    let snap = crate::kernel::critical_snap(&nosc);
    if snap > 0.0 {
        let gamma = nosc.c() / (2.0 * nosc.m());
        for (i, &ti) in t.iter().enumerate() {
            y_error[i] += snap * (y[i].abs() + nic.y0().abs() + (nic.y1() * ti).abs());
            ydot_error[i] += snap * (ydot[i].abs() + gamma * nic.y0().abs() + nic.y1().abs());
        }
    }
    // back to the caller's time unit: ẏ = Y'(τ) / T; the final roundings
    for i in 0..t.len() {
        ydot[i] = scale2(ydot[i], -units.nt);
        ydot_error[i] = scale2(ydot_error[i], -units.nt);
        y_error[i] += 2.0 * f64::EPSILON * y[i].abs();
        ydot_error[i] += 2.0 * f64::EPSILON * ydot[i].abs();
    }
    for (i, &ti) in t_in.iter().enumerate() {
        for (quantity, v) in [
            ("y", y[i]),
            ("ydot", ydot[i]),
            ("the error estimate of y", y_error[i]),
            ("the error estimate of ydot", ydot_error[i]),
        ] {
            if !v.is_finite() {
                return Err(Error::Overflow { quantity, t: ti });
            }
        }
    }
    Ok(Response {
        t: t_in.to_vec(),
        y,
        ydot,
        y_error,
        ydot_error,
        method: method_used,
        work,
    })
}

/// The problem in the oscillator's units ([`Units`]).
struct Normalised<'a> {
    /// the oscillator in these units
    nosc: Oscillator,
    /// normalised times `τ = t / T` (exact: `T` is a power of two)
    tau: Vec<f64>,
    /// the largest `τ`
    horizon: f64,
    /// the exponential sum of `G` on `[0, horizon]`
    es: ExpSum,
    /// the force in these units
    sf: Scaled<'a>,
}

/// Beyond `|λ t| = 2^52` the f64 phase of `e^{λt}` has no correct digit left: refused, naming
/// the caller's time.
fn check_phase(exps: &[(Complex64, Complex64)], tau: &[f64], t: &[f64]) -> Result<(), Error> {
    for &(_, lambda) in exps {
        for (&ti, &orig) in tau.iter().zip(t) {
            if lambda.im.abs() * ti > MAX_PHASE {
                return Err(Error::Time {
                    value: orig,
                    allowed: "|omega t| <= 2^52 for a harmonic force (beyond it f64 keeps no digit of the phase)",
                });
            }
        }
    }
    Ok(())
}

/// Largest phase `|Im λ| t` of a closed-form force (`2^52`: the rounding of `λ t` reaches
/// one radian there).
const MAX_PHASE: f64 = 4_503_599_627_370_496.0;

/// `x · 2^e` without intermediate overflow of `2^e`.
pub(crate) fn scale2(x: f64, e: i32) -> f64 {
    let mut x = x;
    let mut e = e;
    while e > 1000 {
        x *= 2f64.powi(1000);
        e -= 1000;
    }
    while e < -1000 {
        x *= 2f64.powi(-1000);
        e += 1000;
    }
    x * 2f64.powi(e)
}

/// Units of time `T = 2^nt` and force `K = 2^nk` in which the oscillator's coefficients are
/// of order one (`m/(T² K) ≈ k/K ≈ 1`; `k = 0`: `m/(T² K) ≈ c/(T^α K) ≈ 1`). The equation in
/// `τ = t/T`, `m/(T²K) Y'' + c/(T^α K) D^α Y + k/K Y = f(Tτ)/K`, has the same solution
/// `Y(τ) = y(Tτ)`; powers of two keep `t/T`, `f/K` and the force's rates exact.
#[derive(Debug, Clone, Copy)]
struct Units {
    nt: i32,
    nk: i32,
}

/// Moderate scales are left alone (the kernel is accurate there); beyond these exponents the
/// problem is normalised.
const UNSCALED_NT: i32 = 10;
const UNSCALED_NK: i32 = 30;

/// Damping ratios `ε = c ω₀^α / k` the kernel represents to its contract.
pub(crate) const MIN_DAMPING_RATIO: f64 = 1e-12;
/// Largest accepted damping ratio.
pub(crate) const MAX_DAMPING_RATIO: f64 = 1e12;

impl Units {
    fn of(osc: &Oscillator) -> Result<Units, Error> {
        let (m, c, k, a) = (osc.m(), osc.c(), osc.k(), osc.alpha());
        let (lt, lk) = if k > 0.0 {
            let lt = 0.5 * (m.log2() - k.log2());
            (lt, k.log2())
        } else if c == 0.0 {
            // the free mass has no time scale of its own: keep t, scale the force by m
            (0.0, m.log2())
        } else {
            let lt = (m.log2() - c.log2()) / (2.0 - a);
            (lt, m.log2() - 2.0 * lt)
        };
        if k > 0.0 && c > 0.0 {
            let ratio = (c.log2() - a * lt - k.log2()).exp2();
            if !(MIN_DAMPING_RATIO..=MAX_DAMPING_RATIO).contains(&ratio) {
                return Err(Error::DampingRatio {
                    ratio,
                    allowed: "1e-12 <= c (k/m)^(alpha/2) / k <= 1e12 (use c = 0 for an undamped oscillator)",
                });
            }
        }
        let nt = lt.round() as i32;
        let nk = lk.round() as i32;
        if nt.abs() > 1000 || nk.abs() > 1000 {
            return Err(Error::Parameter {
                name: "m",
                value: m,
                allowed: "a time scale sqrt(m/k) (k = 0: (m/c)^(1/(2-alpha))) and a force scale k (k = 0: c^(2/(2-alpha)) m^(-alpha/(2-alpha))) between 2^-1000 and 2^1000",
            });
        }
        if nt.abs() <= UNSCALED_NT && nk.abs() <= UNSCALED_NK {
            return Ok(Units { nt: 0, nk: 0 });
        }
        Ok(Units { nt, nk })
    }

    fn scaled(&self) -> bool {
        self.nt != 0 || self.nk != 0
    }

    /// The oscillator, the times, the exponential sum and the force in these units.
    fn normalise<'a>(
        &self,
        osc: &Oscillator,
        force: &'a Force,
        t: &[f64],
    ) -> Result<Normalised<'a>, Error> {
        let nosc = self.oscillator(osc)?;
        let tau: Vec<f64> = t.iter().map(|&x| scale2(x, -self.nt)).collect();
        let horizon = tau.iter().copied().fold(0.0, f64::max);
        let es = ExpSum::new(&nosc, horizon)?;
        let sf = Scaled {
            force,
            t: scale2(1.0, self.nt),
            k: scale2(1.0, self.nk),
        };
        Ok(Normalised {
            nosc,
            tau,
            horizon,
            es,
            sf,
        })
    }

    /// The oscillator in these units.
    fn oscillator(&self, osc: &Oscillator) -> Result<Oscillator, Error> {
        if !self.scaled() {
            return Ok(*osc);
        }
        let a = osc.alpha();
        let m = scale2(osc.m(), -2 * self.nt - self.nk);
        let k = scale2(osc.k(), -self.nk);
        // c / T^α / K, with 2^{−α nt} in two halves (no overflow)
        let half = (-a * f64::from(self.nt) / 2.0).exp2();
        let c = scale2(osc.c() * half * half, -self.nk);
        Ok(Oscillator::new(m, c, k, a)?)
    }
}

type Forced = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, MethodUsed, usize);

fn unreachable_auto() -> Result<Forced, Error> {
    Err(Error::MethodNotApplicable {
        method: "auto",
        reason: "internal: auto was not resolved".to_string(),
    })
}

/// Picks the method `auto` stands for: the closed form for closed-form forces (quadrature
/// when the kernel has no exponential sum, `k = 0` with `α > 1`), the convolution for samples,
/// the quadrature for formulas.
pub(crate) fn resolve(method: &Method, force: &Force, shape: Shape) -> Result<Method, Error> {
    Ok(match method {
        Method::Auto => {
            if force.is_closed_form() && shape != Shape::Growing {
                Method::ClosedForm
            } else if force.samples().is_some() {
                // Sampled forces use their own grid; the step count is not used.
                Method::Convolution(ConvolutionOptions::new(MIN_CONVOLUTION_STEPS)?)
            } else {
                Method::Quadrature(QuadratureOptions::new(1e-15)?)
            }
        }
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

/// `∫_0^t e^{μ(t−τ)} e^{λτ} dτ` with a bound of its rounding error (absolute), including the
/// loss of the exponentials' arguments `μt`, `λt` (relative error `eps·|x|` in `e^x`), and the
/// factor `e^{λt}` split off when `Re λ > 0` (the rest is then bounded: `Re μ ≤ 0`).
/// Returns `(value / e^{λt}, error / |e^{λt}|)` when `scaled`, else `(value, error)`.
fn exp_conv_bound(mu: Complex64, lambda: Complex64, t: f64, scaled: bool) -> (Complex64, f64) {
    let eps = f64::EPSILON;
    let z = (mu - lambda) * t;
    if scaled {
        // t · exprel(z), Re z < 0
        let v = exprel(z) * t;
        let err = if z.norm() <= 1.0 {
            eps * v.norm() * (6.0 + 2.0 * z.norm())
        } else {
            eps * t * ((3.0 + z.norm()) * z.re.exp() + 2.0) / z.norm() + 2.0 * eps * v.norm()
        };
        // the factor e^{λt} applied later carries eps (2 + |λt|) relative
        (v, err + eps * v.norm() * (2.0 + (lambda * t).norm()))
    } else {
        let v = exp_conv(mu, lambda, t);
        let err = if z.norm() <= 1.0 {
            eps * v.norm() * (8.0 + 2.0 * z.norm() + (lambda * t).norm())
        } else {
            let em = (mu.re * t).exp();
            let el = (lambda.re * t).exp();
            eps * ((3.0 + (mu * t).norm()) * em + (3.0 + (lambda * t).norm()) * el)
                / (mu - lambda).norm()
                + 2.0 * eps * v.norm()
        };
        (v, err)
    }
}

/// `∫_0^t u e^{μu} e^{λ(t−u)} du` (`μ ≤ 0` real) with a bound of its rounding error, divided
/// by `e^{λt}` when `scaled` (`Re λ > 0`), as [`exp_conv_bound`].
fn double_conv_bound(mu: f64, lambda: Complex64, t: f64, scaled: bool) -> (Complex64, f64) {
    let eps = f64::EPSILON;
    let z = (Complex64::new(mu, 0.0) - lambda) * t;
    let lt = (lambda * t).norm();
    let grow = 10.0 + 2.0 * z.norm() + lt + (mu * t).abs();
    if scaled || z.norm() <= 1.0 || z.re <= 0.0 {
        // e^{λt} t² ψ₁(z): |ψ₁| ≤ (1 + e^{Re z}) (|z| + 2) / max(1, |z|)²
        let p = psi1_complex(z) * t * t;
        let zn = z.norm().max(1.0);
        let bound = eps * grow * t * t * (1.0 + z.re.exp()) * (zn + 2.0) / (zn * zn);
        if scaled {
            return (p, bound + eps * p.norm() * (2.0 + lt));
        }
        let el = (lambda * t).exp();
        return (
            p * el,
            bound * el.norm() + eps * (p * el).norm() * (2.0 + lt),
        );
    }
    // Re z > 0, |z| > 1: t² [e^{μt}(z − 1) + e^{λt}] / z² (no overflow of e^z)
    let em = (mu * t).exp();
    let el = (lambda * t).exp();
    let v = (em * (z - 1.0) + el) * t * t / (z * z);
    let err = eps * grow * t * t * (em * (z.norm() + 1.0) + el.norm()) / z.norm_sqr();
    (v, err + 2.0 * eps * v.norm())
}

/// `z · e^{λt}` for `Re λ > 0` without overflow of `e^{λt}` where the product is finite.
fn times_exp(z: Complex64, lambda: Complex64, t: f64) -> Complex64 {
    let x = lambda * t;
    if x.re < 700.0 {
        z * x.exp()
    } else {
        let half = (x * 0.5).exp();
        z * half * half
    }
}

/// Closed form at one point: `Σ_force a_i Σ_modes w μ^d (e^{μt} − e^{λ_i t})/(μ − λ_i)`.
///
/// The error bound adds, per mode, the rounding of the mode's convolution integral
/// ([`exp_conv_bound`]), the representation error of the mode's weight (relative
/// `eps (8 + |ln r|)` for the cut, from the pole's position for the pole pair), and the
/// summation's rounding (`eps` per term, times the count of terms in the worst case).
fn closed_form_point(es: &ExpSum, exps: &[(Complex64, Complex64)], t: f64) -> Row {
    let eps = f64::EPSILON;
    let mut y_total = 0.0;
    let mut yd_total = 0.0;
    let mut ey_total = 0.0;
    let mut eyd_total = 0.0;
    let n_modes = (es.r.len() + 3) as f64;
    for &(a, lambda) in exps {
        let scaled = lambda.re > 0.0;
        let mut y = Complex64::new(0.0, 0.0);
        let mut yd = Complex64::new(0.0, 0.0);
        let mut abs_y = 0.0;
        let mut abs_yd = 0.0;
        let mut ey = 0.0;
        let mut eyd = 0.0;
        for (w, mu) in es.poles() {
            let (c, ec) = exp_conv_bound(mu, lambda, t, scaled);
            let v = a * w * c;
            y += v;
            yd += v * mu;
            abs_y += v.norm();
            abs_yd += (v * mu).norm();
            // the pole's position error δs moves e^{μ(t−τ)} by ≤ δs t and the residue by
            // ≤ δs |P''/P'|, relative
            let pole = es.s1_error * (t + es.res_sensitivity);
            let e = (a * w).norm() * ec + v.norm() * pole;
            ey += e;
            eyd += e * mu.norm() + v.norm() * es.s1_error;
        }
        if let Some((mu, w)) = es.double {
            // w τ e^{μτ}: ∫_0^t u e^{μu} e^{λ(t−u)} du = e^{λt} t² ψ₁((μ − λ) t); G' is
            // w (1 + μτ) e^{μτ}
            let (i1, ei1) = double_conv_bound(mu, lambda, t, scaled);
            let (i0, ei0) = exp_conv_bound(Complex64::new(mu, 0.0), lambda, t, scaled);
            let v = a * w * i1;
            let vd = a * w * (i0 + mu * i1);
            y += v;
            yd += vd;
            abs_y += v.norm();
            abs_yd += vd.norm();
            ey += (a * w).norm() * ei1;
            eyd += (a * w).norm() * (ei0 + mu.abs() * ei1);
        }
        // lump mode μ = 0
        let (c, ec) = exp_conv_bound(Complex64::new(0.0, 0.0), lambda, t, scaled);
        let v = a * es.lump * c;
        y += v;
        abs_y += v.norm();
        ey += (a * es.lump).norm() * ec + v.norm() * eps * 16.0;
        for (&r, &w) in es.r.iter().zip(&es.w) {
            let mu = Complex64::new(-r, 0.0);
            let (c, ec) = exp_conv_bound(mu, lambda, t, scaled);
            let v = a * w * c;
            y += v;
            yd += v * mu;
            abs_y += v.norm();
            abs_yd += (v * mu).norm();
            let rep = eps * (8.0 + r.ln().abs());
            let e = (a * w).norm() * ec + v.norm() * rep;
            ey += e;
            eyd += e * r;
        }
        ey += eps * n_modes * abs_y;
        eyd += eps * n_modes * abs_yd;
        if scaled {
            y = times_exp(y, lambda, t);
            yd = times_exp(yd, lambda, t);
            let re = Complex64::new(lambda.re, 0.0);
            ey = times_exp(Complex64::new(ey, 0.0), re, t).re;
            eyd = times_exp(Complex64::new(eyd, 0.0), re, t).re;
        }
        y_total += y.re;
        yd_total += yd.re;
        ey_total += ey;
        eyd_total += eyd;
    }
    let n = exps.len() as f64;
    (
        y_total,
        yd_total,
        ey_total + eps * n * y_total.abs(),
        eyd_total + eps * n * yd_total.abs(),
    )
}

/// The forced response to a harmonic load split into its steady state and its transient,
/// with absolute error bounds: `[steady, steady error, transient, transient error]`, one
/// value per time (initial conditions not included: their free response is all transient).
///
/// With `f = Re Σ a e^{λt}` (`λ = ±iω`) and `G = Σ_modes w e^{μt}` (the exponential sum),
/// each mode's `∫_0^t w e^{μ(t−τ)} a e^{λτ} dτ = a w (e^{μt} − e^{λt})/(μ − λ)` splits
/// exactly into the steady `a e^{λt} w/(λ − μ)` (summed over the modes: `a e^{λt} H(λ)`,
/// `H = 1/P`) and the transient `a w e^{μt}/(μ − λ)`, so the transient is summed from the
/// decaying modes themselves, not as the difference `y − y_ss` (whose rounding, `ε·|y_ss|`,
/// would swamp a transient that has decayed to a small fraction of the response).
pub(crate) fn harmonic_split(
    osc: &Oscillator,
    force: &Force,
    t: &[f64],
    par: Parallelism,
) -> Result<[Vec<f64>; 4], Error> {
    let Normalised { tau, es, sf, .. } = Units::of(osc)?.normalise(osc, force, t)?;
    let exps = sf
        .exponentials()
        .ok_or_else(|| Error::MethodNotApplicable {
            method: "closed-form",
            reason: format!("force '{}' is not harmonic", force.describe()),
        })?;
    check_phase(&exps, &tau, t)?;
    // the steady factors H(λ) = Σ_modes w/(λ − μ), with Σ|terms| and the representation's
    // part of the bound
    let factors: Vec<(Complex64, f64)> = exps
        .iter()
        .map(|&(_, lambda)| steady_factor(&es, lambda))
        .collect();
    let rows = map_points(&tau, par, |ti| Ok(split_point(&es, &exps, &factors, ti)))?;
    let mut out = [
        Vec::with_capacity(t.len()),
        Vec::with_capacity(t.len()),
        Vec::with_capacity(t.len()),
        Vec::with_capacity(t.len()),
    ];
    for (i, (a, b, c, d)) in rows.into_iter().enumerate() {
        for (quantity, v) in [
            ("the steady state", a),
            ("the transient", c),
            ("the error estimate of the steady state", b),
            ("the error estimate of the transient", d),
        ] {
            if !v.is_finite() {
                return Err(Error::Overflow { quantity, t: t[i] });
            }
        }
        out[0].push(a);
        out[1].push(b);
        out[2].push(c);
        out[3].push(d);
    }
    Ok(out)
}

/// `H(λ) = Σ_modes w/(λ − μ)` over the exponential sum's modes and the bound of its error
/// (rounding of each term, the zero's error through the pole terms, the cut weights'
/// representation).
fn steady_factor(es: &ExpSum, lambda: Complex64) -> (Complex64, f64) {
    let eps = f64::EPSILON;
    let mut h = Complex64::new(0.0, 0.0);
    let mut err = 0.0;
    let mut abs = 0.0;
    for (w, mu) in es.poles() {
        let v = w / (lambda - mu);
        h += v;
        abs += v.norm();
        err += v.norm() * es.s1_error * (es.res_sensitivity + 1.0 / (lambda - mu).norm());
    }
    if let Some((mu, w)) = es.double {
        let d = lambda - mu;
        let v = w / (d * d);
        h += v;
        abs += v.norm();
    }
    if es.lump != 0.0 {
        let v = es.lump / lambda;
        h += v;
        abs += v.norm();
    }
    for (&r, &w) in es.r.iter().zip(&es.w) {
        let v = w / (lambda + r);
        h += v;
        abs += v.norm();
        err += v.norm() * eps * (8.0 + r.ln().abs());
    }
    let n = (es.r.len() + 4) as f64;
    (h, err + eps * n * abs)
}

/// The steady state and the transient at one point (see [`harmonic_split`]).
fn split_point(
    es: &ExpSum,
    exps: &[(Complex64, Complex64)],
    factors: &[(Complex64, f64)],
    t: f64,
) -> Row {
    let eps = f64::EPSILON;
    let (mut ss, mut ess, mut tr, mut etr) = (0.0, 0.0, 0.0, 0.0);
    let n_modes = (es.r.len() + 4) as f64;
    for (&(a, lambda), &(h, eh)) in exps.iter().zip(factors) {
        let e = (lambda * t).exp();
        let v = a * e * h;
        ss += v.re;
        ess += a.norm() * (eh + h.norm() * eps * (4.0 + (lambda * t).norm()));
        let mut sum = Complex64::new(0.0, 0.0);
        let mut abs = 0.0;
        let mut err = 0.0;
        for (w, mu) in es.poles() {
            let x = (mu * t).exp();
            let v = a * w * x / (mu - lambda);
            sum += v;
            abs += v.norm();
            err += v.norm()
                * (eps * (4.0 + (mu * t).norm())
                    + es.s1_error * (t + es.res_sensitivity + 1.0 / (mu - lambda).norm()));
        }
        if let Some((mu, w)) = es.double {
            let nu = Complex64::new(mu, 0.0) - lambda;
            let x = (mu * t).exp();
            let v = a * w * x * (t / nu - 1.0 / (nu * nu));
            sum += v;
            abs += v.norm();
            err += (a * w).norm()
                * x
                * (t / nu.norm() + 1.0 / nu.norm_sqr())
                * eps
                * (6.0 + (mu * t).abs());
        }
        if es.lump != 0.0 {
            let v = -a * es.lump / lambda;
            sum += v;
            abs += v.norm();
            err += v.norm() * eps * 16.0;
        }
        for (&r, &w) in es.r.iter().zip(&es.w) {
            let x = (-r * t).exp();
            if x == 0.0 {
                continue;
            }
            let v = a * (w * x) / (-r - lambda);
            sum += v;
            abs += v.norm();
            err += v.norm() * eps * (12.0 + r.ln().abs() + r * t);
        }
        tr += sum.re;
        etr += err + eps * n_modes * abs;
    }
    let n = exps.len() as f64;
    (ss, ess + eps * n * ss.abs(), tr, etr + eps * n * tr.abs())
}

/// Initial-condition terms `(y, ẏ, err y, err ẏ)` at `t`, with the kernel's error bounds
/// ([`ExpSum::eval_bound`]) carried through.
fn ic_terms(es: &ExpSum, osc: &Oscillator, ic: &InitialConditions, t: f64) -> Result<Row, Error> {
    let eps = f64::EPSILON;
    if let Some(green) = es.green() {
        return ic_terms_growing(green, osc, ic, t);
    }
    let m = osc.m();
    let g = es.eval(t, Deriv::G);
    let dg = es.eval(t, Deriv::D1);
    let eg = es.eval_bound(t, Deriv::G);
    let edg = es.eval_bound(t, Deriv::D1);
    let (y0, y1) = (ic.y0(), ic.y1());
    let mut y = m * y1 * g;
    let mut yd = m * y1 * dg;
    let mut ey = (m * y1).abs() * (eg + 2.0 * eps * g.abs());
    let mut eyd = (m * y1).abs() * (edg + 2.0 * eps * dg.abs());
    if y1 != 0.0 && osc.alpha() > 1.0 && osc.c() > 0.0 && ic.derivative() == Derivative::Caputo {
        // Caputo, 1 < α < 2: c s^{α−2} y1 joins the right side: y += c y1 ∫H, ẏ += c y1 H
        let (ih, eih) = es.eval_ih(t);
        let (hv, ehv) = (es.eval_h(t), es.eval_h_bound(t));
        let cy1 = osc.c() * y1;
        y += cy1 * ih;
        yd += cy1 * hv;
        ey += cy1.abs() * (eih + 2.0 * eps * ih.abs());
        eyd += cy1.abs() * (ehv + 2.0 * eps * hv.abs());
    }
    if y0 != 0.0 {
        match ic.derivative() {
            Derivative::RiemannLiouville => {
                let d2g = es.eval(t, Deriv::D2);
                let ed2g = es.eval_bound(t, Deriv::D2);
                y += m * y0 * dg;
                yd += m * y0 * d2g;
                ey += (m * y0).abs() * (edg + 2.0 * eps * dg.abs());
                eyd += (m * y0).abs() * (ed2g + 2.0 * eps * d2g.abs());
            }
            Derivative::Caputo => {
                // y = m y0 G' + c y0 H (no cancellation, unlike y0 (1 − k ∫G)); ẏ = −k y0 G
                let (hv, ehv) = if osc.c() > 0.0 {
                    (es.eval_h(t), es.eval_h_bound(t))
                } else {
                    (0.0, 0.0)
                };
                y += m * y0 * dg + osc.c() * y0 * hv;
                yd -= y0 * osc.k() * g;
                ey += (m * y0).abs() * (edg + 2.0 * eps * dg.abs())
                    + (osc.c() * y0).abs() * (ehv + 2.0 * eps * hv.abs());
                eyd += (y0 * osc.k()).abs() * (eg + 2.0 * eps * g.abs());
            }
        }
    }
    Ok((y, yd, ey + 2.0 * eps * y.abs(), eyd + 2.0 * eps * yd.abs()))
}

/// fracosc-green's f64 accuracy contract, relative to the value (the kernels of `k = 0`,
/// `α > 1` are monotone in the growing tail, so `max|G|/100` is not smaller than `|G(t)|/100`).
const GREEN_CONTRACT: f64 = 1e-14;

/// [`ic_terms`] for `k = 0`, `1 < α < 2` ([`Shape::Growing`]): Riemann–Liouville
/// `y = m y0 G' + m y1 G`, `ẏ = m y0 G'' + m y1 G'`; Caputo (`P − k = m s² + c s^α`):
/// `Y = y0/s + y1/s²` exactly, `y = y0 + y1 t`, `ẏ = y1`.
fn ic_terms_growing(
    green: &fracosc_green::Green,
    osc: &Oscillator,
    ic: &InitialConditions,
    t: f64,
) -> Result<Row, Error> {
    use fracosc_green::Kernel;
    let eps = f64::EPSILON;
    let (y0, y1) = (ic.y0(), ic.y1());
    if ic.derivative() == Derivative::Caputo {
        let y = y0 + y1 * t;
        return Ok((y, y1, 2.0 * eps * (y0.abs() + (y1 * t).abs()), 0.0));
    }
    let m = osc.m();
    let g = green.eval(t, Kernel::G)?;
    let dg = green.eval(t, Kernel::DG)?;
    let d2g = if y0 != 0.0 {
        green.eval(t, Kernel::D2G)?
    } else {
        0.0
    };
    let y = m * y1 * g + m * y0 * dg;
    let yd = m * y1 * dg + m * y0 * d2g;
    let ey = GREEN_CONTRACT * ((m * y1 * g).abs() + (m * y0 * dg).abs()) + 2.0 * eps * y.abs();
    let eyd = GREEN_CONTRACT * ((m * y1 * dg).abs() + (m * y0 * d2g).abs()) + 2.0 * eps * yd.abs();
    Ok((y, yd, ey, eyd))
}
