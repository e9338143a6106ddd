//! Responses `y(t)`, `ẏ(t)` of a [`Model`]: the modal path (proportional damping, one
//! fracosc-response solve per mode and force) and the matrix path (the matrix Green's
//! function as a sum of exponentials: closed-form convolutions for exponential and harmonic
//! forces, exact stepping by [`fracosc_response::step_duhamel`] for formula and sampled
//! forces).

use crate::matrix::{MatrixGreen, MatrixKernel};
use crate::{Error, Model, Modes, sdof};
use faer::Mat;
use fracosc_response::{
    Derivative, Force, ForceKind, HarmonicKind, InitialConditions, Method, Parallelism, StepMode,
    step_duhamel,
};
use num_complex::Complex64;
use rayon::prelude::*;

/// Which route [`solve`] takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MdofMethod {
    /// Modal when the damping is proportional ([`Modes::proportional`]), matrix otherwise.
    Auto,
    /// Uncoupled modes solved by fracosc-response (proportional damping only).
    Modal,
    /// The matrix Green's function (any damping, any force).
    Matrix,
}

impl MdofMethod {
    /// `auto`, `modal` or `matrix`.
    pub fn name(self) -> &'static str {
        match self {
            MdofMethod::Auto => "auto",
            MdofMethod::Modal => "modal",
            MdofMethod::Matrix => "matrix",
        }
    }
}

/// A computed response: per degree of freedom, the time series and error estimates.
#[derive(Debug, Clone, PartialEq)]
pub struct MdofResponse {
    /// The times, as given.
    pub t: Vec<f64>,
    /// `y[i][k]`: displacement of degree of freedom `i + 1` at `t[k]`.
    pub y: Vec<Vec<f64>>,
    /// `ẏ`, likewise.
    pub ydot: Vec<Vec<f64>>,
    /// Estimated absolute error of each `y`.
    pub y_error: Vec<Vec<f64>>,
    /// Estimated absolute error of each `ẏ`.
    pub ydot_error: Vec<Vec<f64>>,
    /// The route used (`modal` or `matrix`).
    pub method: MdofMethod,
}

/// Responses of `M ÿ + C D^α y + K y = F(t)`, `y(0) = y0`, `ẏ(0) = y1`.
///
/// Modal (`ΦᵀCΦ` diagonal): `y = Σ φ_i q_i`, `q_i'' + c_i D^α q_i + ω_i² q_i = φ_iᵀF`,
/// `q_i(0) = φ_iᵀ M y0`, `q_i'(0) = φ_iᵀ M y1`, in parallel over modes (results independent
/// of the thread count). Each mode is solved by its own poles + cut exponential sum in
/// closed form for exponential, harmonic or no forces (when `n > 1` and K is positive
/// definite), otherwise by fracosc-response (formula and sampled forces, rigid-body modes,
/// and `n = 1`, which is the single oscillator).
///
/// Matrix: Riemann–Liouville `y = G' M y0 + G M y1 + G∗F`, `ẏ = G'' M y0 + G' M y1 + G'∗F`;
/// Caputo `y = G' M y0 + H C y0 + G M y1 (+ H₂ C y1 for α > 1) + G∗F`,
/// `ẏ = −G K y0 + G' M y1 (+ H C y1 for α > 1) + G'∗F`, with `G∗F` in closed form per
/// exponential of `G` for exponential and harmonic forces. With any formula or sampled
/// force, every force goes through [`fracosc_response::step_duhamel`]: `G = Re Σ W_μ e^{μt}`
/// (a conjugate pair of zeros as one mode of weight `2 R_p`, each cut node as a real mode),
/// one force component per forced degree of freedom, the states
/// `∫_0^t e^{μ(t−τ)} f_j(τ) dτ` advanced exactly between output times with the force
/// interpolated at 16 Gauss points on bisected pieces (to `1e-15` of each force's largest
/// value), `G∗F = Re Σ W_μ z_μ`, `G'∗F = Re Σ μ W_μ z_μ`.
///
/// # Errors
/// [`Error::Time`]; [`Error::MethodNotApplicable`] for `modal` on non-proportional damping;
/// the errors of [`MatrixGreen::new`] and of fracosc-response (a stepped force beyond its
/// piece budget is [`fracosc_response::Error::TooExpensive`]).
///
/// # Accuracy
/// Modal: the single-oscillator solver's error per mode (its estimates are carried). Matrix:
/// ≤ 1e-12 of max|y| against mpmath on the 2- and 3-DOF reference systems; both routes agree
/// to ≤ 1e-12 of max|y| on proportional systems; formula forces by stepping within 2.0e-15
/// of max|y| of mpmath on the same reference systems and within 4.9e-15 of the closed forms of the same harmonic and exponential loads on 2- and 3-DOF
/// non-proportional systems, formula and sampled forces within 2.2e-15 of the modal route on
/// a proportional one (tests/it).
///
/// # Examples
/// ```
/// use fracosc_mdof::{Model, MdofMethod, solve};
/// use fracosc_response::Parallelism;
/// let m = Model::from_json(r#"{"alpha": 0.5, "M": [[1,0],[0,1]], "C": [[0.3,0],[0,0]],
///     "K": [[2,-1],[-1,1]], "y0": [1, 0]}"#, &|_| unreachable!())?;
/// let r = solve(&m, MdofMethod::Auto, &[0.0, 1.0], Parallelism::Sequential)?;
/// assert_eq!(r.method, MdofMethod::Matrix);
/// assert!((r.y[0][0] - 1.0).abs() < 1e-14);
/// # Ok::<(), fracosc_mdof::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Eqs. (5), (21)–(22), in matrix form.
pub fn solve(
    model: &Model,
    method: MdofMethod,
    t: &[f64],
    par: Parallelism,
) -> Result<MdofResponse, Error> {
    for &ti in t {
        if !(ti.is_finite() && ti >= 0.0) {
            return Err(Error::Time(ti));
        }
    }
    let modes = Modes::new(model.system())?;
    if method == MdofMethod::Auto {
        if modes.proportional() {
            match modal(model, &modes, t, par) {
                // the single-oscillator solver does not cover this α: the matrix route does
                Err(Error::Response(fracosc_response::Error::Parameter {
                    name: "alpha", ..
                })) => {}
                other => return other,
            }
        }
        return matrix(model, t, par);
    }
    let chosen = method;
    match chosen {
        MdofMethod::Modal => {
            if !modes.proportional() {
                return Err(Error::MethodNotApplicable {
                    method: "modal",
                    reason: format!(
                        "the damping is not proportional: the off-diagonal entries of Phi^T C Phi reach {:e} of its diagonal (allowed {:e}); use the matrix method",
                        modes.coupling(),
                        crate::PROPORTIONAL_RTOL
                    ),
                });
            }
            modal(model, &modes, t, par)
        }
        _ => matrix(model, t, par),
    }
}

fn mat_vec(a: &Mat<f64>, v: &[f64]) -> Vec<f64> {
    (0..a.nrows())
        .map(|i| (0..a.ncols()).map(|j| a[(i, j)] * v[j]).sum())
        .collect()
}

fn mat_t_vec(a: &Mat<f64>, v: &[f64]) -> Vec<f64> {
    (0..a.ncols())
        .map(|j| (0..a.nrows()).map(|i| a[(i, j)] * v[i]).sum())
        .collect()
}

type Series = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>);

fn modal(model: &Model, modes: &Modes, t: &[f64], par: Parallelism) -> Result<MdofResponse, Error> {
    let sys = model.system();
    let n = sys.n();
    let phi = modes.shapes();
    let q0 = mat_t_vec(phi, &mat_vec(sys.m(), model.y0()));
    let q1 = mat_t_vec(phi, &mat_vec(sys.m(), model.y1()));
    let cs = modes.modal_c();
    let cmax = cs.iter().copied().fold(0.0, f64::max);
    let modal_c = |i: usize| if cs[i] <= 1e-13 * cmax { 0.0 } else { cs[i] };
    // closed-form forces and no rigid-body mode: each mode by its own exponential sum (one
    // degree of freedom is the single oscillator itself: its solver below)
    if n > 1
        && let Ok(ef) = exponential_forces(model)
        && modes.omega2().iter().all(|w| *w > 0.0)
    {
        let one = |i: usize| -> Result<Series, Error> {
            let s = crate::System::new(
                sys.alpha(),
                &[vec![1.0]],
                &[vec![modal_c(i)]],
                &[vec![modes.omega2()[i]]],
            )?;
            let fi: Vec<(Complex64, Vec<Complex64>)> = ef
                .iter()
                .map(|(l, b)| {
                    let v: Complex64 = (0..n).map(|j| b[j] * phi[(j, i)]).sum();
                    (*l, vec![v])
                })
                .filter(|(_, v)| v[0] != Complex64::new(0.0, 0.0))
                .collect();
            let [y, yd, ye, yde] = matrix_core(
                &s,
                &[q0[i]],
                &[q1[i]],
                model.derivative(),
                Loads {
                    closed: &fi,
                    stepped: &[],
                },
                t,
                Parallelism::Sequential,
            )?;
            Ok((y[0].clone(), yd[0].clone(), ye[0].clone(), yde[0].clone()))
        };
        let per_mode: Result<Vec<Series>, Error> = match par {
            Parallelism::Sequential => (0..n).map(one).collect(),
            Parallelism::Rayon => (0..n).into_par_iter().map(one).collect(),
        };
        match per_mode {
            Ok(p) => return combine(phi, &p, t),
            // a mode the exponential sum does not cover (e.g. Caputo at very small α)
            Err(Error::MethodNotApplicable { .. }) => {}
            Err(e) => return Err(e),
        }
    }
    let forces = model.forces();
    // one harmonic (kind, ω) for every forced degree of freedom: one modal force per mode
    let mut harmonic: Option<(HarmonicKind, f64)> = None;
    let mut all_harmonic = true;
    for f in forces {
        match f.kind() {
            ForceKind::None => {}
            ForceKind::Harmonic { kind, omega, .. } => match harmonic {
                None => harmonic = Some((kind, omega)),
                Some((k0, w0)) if k0 == kind && w0 == omega => {}
                Some(_) => all_harmonic = false,
            },
            _ => all_harmonic = false,
        }
    }
    let solve_mode = |i: usize| -> Result<Series, Error> {
        // modal damping below rounding of the largest is zero
        let osc = sdof::oscillator(1.0, modal_c(i), modes.omega2()[i], sys.alpha())?;
        let ic = InitialConditions::new(q0[i], q1[i], model.derivative())?;
        let one = |ic: &InitialConditions, f: &Force| -> Result<Series, Error> {
            let r =
                fracosc_response::solve(&osc, ic, f, &Method::Auto, t, Parallelism::Sequential)?;
            Ok((r.y, r.ydot, r.y_error, r.ydot_error))
        };
        if all_harmonic && let Some((kind, omega)) = harmonic {
            let mut a = 0.0;
            for (j, f) in forces.iter().enumerate() {
                if let ForceKind::Harmonic { amplitude, .. } = f.kind() {
                    a += phi[(j, i)] * amplitude;
                }
            }
            let f = if a == 0.0 {
                Force::none()
            } else {
                Force::harmonic(kind, omega, a)?
            };
            return one(&ic, &f);
        }
        let m = t.len();
        let mut acc: Series = (vec![0.0; m], vec![0.0; m], vec![0.0; m], vec![0.0; m]);
        let mut add = |s: Series, w: f64| {
            for k in 0..m {
                acc.0[k] += w * s.0[k];
                acc.1[k] += w * s.1[k];
                acc.2[k] += w.abs() * s.2[k];
                acc.3[k] += w.abs() * s.3[k];
            }
        };
        if q0[i] != 0.0 || q1[i] != 0.0 {
            add(one(&ic, &Force::none())?, 1.0);
        }
        for (j, f) in forces.iter().enumerate() {
            if matches!(f.kind(), ForceKind::None) || phi[(j, i)] == 0.0 {
                continue;
            }
            add(one(&InitialConditions::rest(), f)?, phi[(j, i)]);
        }
        Ok(acc)
    };
    let per_mode: Vec<Series> = match par {
        Parallelism::Sequential => (0..n).map(solve_mode).collect::<Result<_, _>>()?,
        Parallelism::Rayon => (0..n)
            .into_par_iter()
            .map(solve_mode)
            .collect::<Result<_, _>>()?,
    };
    combine(phi, &per_mode, t)
}

/// `y = Σ φ_i q_i` (and the error estimates), in mode order.
fn combine(phi: &Mat<f64>, per_mode: &[Series], t: &[f64]) -> Result<MdofResponse, Error> {
    let n = phi.nrows();
    let modes = per_mode.len();
    let m = t.len();
    let eps = f64::EPSILON;
    // y = Φ q, ẏ = Φ q̇; errors |Φ| (e + 2 n eps |q|): four products by faer
    let q = Mat::from_fn(modes, m, |i, k| per_mode[i].0[k]);
    let qd = Mat::from_fn(modes, m, |i, k| per_mode[i].1[k]);
    let qe = Mat::from_fn(modes, m, |i, k| {
        per_mode[i].2[k] + 2.0 * eps * (n as f64) * per_mode[i].0[k].abs()
    });
    let qde = Mat::from_fn(modes, m, |i, k| {
        per_mode[i].3[k] + 2.0 * eps * (n as f64) * per_mode[i].1[k].abs()
    });
    let phi_abs = Mat::from_fn(n, modes, |d, i| phi[(d, i)].abs());
    let rows = |a: Mat<f64>| -> Vec<Vec<f64>> {
        (0..n)
            .map(|d| (0..m).map(|k| a[(d, k)]).collect())
            .collect()
    };
    let y = rows(phi * &q);
    let yd = rows(phi * &qd);
    let ye = rows(&phi_abs * &qe);
    let yde = rows(&phi_abs * &qde);
    finish(t, y, yd, ye, yde, MdofMethod::Modal)
}

fn finish(
    t: &[f64],
    y: Vec<Vec<f64>>,
    ydot: Vec<Vec<f64>>,
    y_error: Vec<Vec<f64>>,
    ydot_error: Vec<Vec<f64>>,
    method: MdofMethod,
) -> Result<MdofResponse, Error> {
    for (q, a) in [
        ("y", &y),
        ("ydot", &ydot),
        ("the error estimate of y", &y_error),
        ("the error estimate of ydot", &ydot_error),
    ] {
        for row in a.iter() {
            for (k, v) in row.iter().enumerate() {
                if !v.is_finite() {
                    return Err(Error::Overflow {
                        quantity: q,
                        t: t[k],
                    });
                }
            }
        }
    }
    Ok(MdofResponse {
        t: t.to_vec(),
        y,
        ydot,
        y_error,
        ydot_error,
        method,
    })
}

/// `∫_0^t e^{μ(t−τ)} e^{λτ} dτ`, stable for `μ ≈ λ` (green's `exprel` near `μ = λ`).
pub(crate) fn exp_conv(mu: Complex64, lambda: Complex64, t: f64) -> Complex64 {
    let z = (mu - lambda) * t;
    if z.norm() < 0.5 {
        (lambda * t).exp() * fracosc_green::expsum::exprel(z) * t
    } else {
        ((mu * t).exp() - (lambda * t).exp()) / (mu - lambda)
    }
}

/// The forces as `Re Σ b e^{λt}` (vector amplitudes grouped by equal `λ`).
fn exponential_forces(model: &Model) -> Result<Vec<(Complex64, Vec<Complex64>)>, Error> {
    let n = model.system().n();
    let mut out: Vec<(Complex64, Vec<Complex64>)> = Vec::new();
    for (j, f) in model.forces().iter().enumerate() {
        let (lambda, b) = match f.kind() {
            ForceKind::None => continue,
            ForceKind::Exp { h, v, theta } => (
                Complex64::new(v * h.ln(), 0.0),
                Complex64::new(h.powf(theta), 0.0),
            ),
            ForceKind::Harmonic {
                kind,
                omega,
                amplitude,
            } => (
                Complex64::new(0.0, omega),
                match kind {
                    HarmonicKind::Sin => Complex64::new(0.0, -amplitude),
                    HarmonicKind::Cos => Complex64::new(amplitude, 0.0),
                },
            ),
            _ => {
                return Err(Error::MethodNotApplicable {
                    method: "matrix",
                    reason: format!(
                        "the force of degree of freedom {} is a formula or sampled data: no closed form (the matrix route steps it)",
                        j + 1
                    ),
                });
            }
        };
        if !(b.re.is_finite() && b.im.is_finite()) {
            return Err(Error::Overflow {
                quantity: "the force amplitude h^theta",
                t: 0.0,
            });
        }
        if let Some(e) = out.iter_mut().find(|e| e.0 == lambda) {
            e.1[j] += b;
        } else {
            let mut v = vec![Complex64::new(0.0, 0.0); n];
            v[j] = b;
            out.push((lambda, v));
        }
    }
    Ok(out)
}

fn matrix(model: &Model, t: &[f64], par: Parallelism) -> Result<MdofResponse, Error> {
    // exponential and harmonic forces in closed form; any formula or sampled force: every
    // force by exact stepping of the Duhamel integral over G's exponentials
    let (forces, stepped) = match exponential_forces(model) {
        Ok(f) => (f, &[][..]),
        Err(Error::MethodNotApplicable { .. }) => (Vec::new(), model.forces()),
        Err(e) => return Err(e),
    };
    let [y, yd, ye, yde] = matrix_core(
        model.system(),
        model.y0(),
        model.y1(),
        model.derivative(),
        Loads {
            closed: &forces,
            stepped,
        },
        t,
        par,
    )?;
    finish(t, y, yd, ye, yde, MdofMethod::Matrix)
}

/// Interpolation tolerance of the stepped Duhamel integrals (relative to each force's
/// largest value), the accurate choice of fracosc-response's quadrature.
pub(crate) const STEP_RTOL: f64 = 1e-15;

/// `G∗F` and `G'∗F` for any forces by [`fracosc_response::step_duhamel`] over the
/// exponentials of `G` (a conjugate pair as one mode of twice the weight): `[y, ẏ, err y,
/// err ẏ]`, each `[dof][time]`.
fn stepped_part(
    g: &MatrixGreen,
    forces: &[Force],
    t: &[f64],
    par: Parallelism,
) -> Result<[Vec<Vec<f64>>; 4], Error> {
    let n = g.n();
    let forced: Vec<usize> = (0..n)
        .filter(|&j| !matches!(forces[j].kind(), ForceKind::None))
        .collect();
    if forced.is_empty() {
        return Ok(std::array::from_fn(|_| vec![vec![0.0; t.len()]; n]));
    }
    // each weight's error: rounding of the residue or node weight, and the cut rule's
    // estimate relative to max|G|
    let weight_rtol = 8.0 * f64::EPSILON + g.cut_error();
    let modes: Vec<StepMode> = g
        .exponentials()
        .into_iter()
        .filter(|(mu, _)| mu.im >= 0.0)
        .map(|(mu, w)| {
            let scale = if mu.im > 0.0 { 2.0 } else { 1.0 };
            let weights = (0..n)
                .flat_map(|i| forced.iter().map(move |&j| (i, j)))
                .map(|(i, j)| w[(i, j)] * scale)
                .collect();
            StepMode::new(mu, weights, weight_rtol)
        })
        .collect::<Result<_, _>>()?;
    let force = |x: f64, out: &mut [f64]| -> Result<(), fracosc_response::Error> {
        for (o, &j) in out.iter_mut().zip(&forced) {
            *o = forces[j].eval(x)?;
        }
        Ok(())
    };
    let r = step_duhamel(&modes, n, forced.len(), &force, t, STEP_RTOL, par)?;
    let (value, mut rate, value_error, mut rate_error) =
        (r.value, r.rate_value, r.value_error, r.rate_value_error);
    // Σ μ W z is G_h'∗F for the rule's G_h = Σ W e^{μt}, whose G_h(0) = Σ W is not 0 but
    // minus the cut's tail beyond the last node (∝ r_max^{α−3}: up to ~1e-12 of max|ẏ|
    // near α = 2); the true ẏ_F = (G∗F)' = d/dt (G_h∗F) + O(tail/r_max) = Σ μ W z + G_h(0) f(t)
    let mut g0 = vec![vec![0.0; forced.len()]; n];
    for (_, w) in g.exponentials() {
        for i in 0..n {
            for (q, &j) in forced.iter().enumerate() {
                g0[i][q] += w[(i, j)].re;
            }
        }
    }
    let mut fk = vec![0.0; forced.len()];
    for (k, &tk) in t.iter().enumerate() {
        if tk <= 0.0 {
            continue;
        }
        force(tk, &mut fk)?;
        for i in 0..n {
            let mut s = 0.0;
            let mut a = 0.0;
            for q in 0..forced.len() {
                s += g0[i][q] * fk[q];
                a += (g0[i][q] * fk[q]).abs();
            }
            rate[i][k] += s;
            // the correction's own remainder (second order in the tail) and rounding
            rate_error[i][k] += 1e-2 * a;
        }
    }
    Ok([value, rate, value_error, rate_error])
}

/// Forces as `Re Σ b e^{λt}`.
type ExpForces = [(Complex64, Vec<Complex64>)];

/// The forces of the matrix route: in closed form, or (one force per degree of freedom)
/// stepped.
#[derive(Clone, Copy)]
struct Loads<'a> {
    closed: &'a ExpForces,
    stepped: &'a [Force],
}

/// A term `c e^{μt}` of a [`ForcePlan`] is left out once `e^{Re μ t} < DROP` (`e^{−40}`);
/// what is left out is bounded by `DROP` times the sum of the `|c|` (and `|μ c|`), added to
/// the error estimates.
const DROP_LN: f64 = -40.0;

/// The real-`μ` terms of a [`ForcePlan`], by increasing decay, laid out for one pass over
/// the terms per time and degree of freedom: `μ_j`, the time beyond which `e^{μ_j t} <
/// DROP`, and per degree of freedom `i` the rows `Re c_ij`, `μ_j Re c_ij`,
/// `|Re c_ij| + |Im c_ij|` and `|μ_j|` times that, each `[i · len + j]`.
#[derive(Default)]
struct RealTerms {
    mu: Vec<f64>,
    t_drop: Vec<f64>,
    c: Vec<f64>,
    mc: Vec<f64>,
    c_abs: Vec<f64>,
    mc_abs: Vec<f64>,
}

impl RealTerms {
    /// From `(μ, t_drop, c)` terms.
    fn new(mut terms: Vec<(f64, f64, Vec<Complex64>)>, n: usize) -> RealTerms {
        terms.sort_by(|a, b| b.1.total_cmp(&a.1));
        let len = terms.len();
        let mut r = RealTerms {
            mu: terms.iter().map(|t| t.0).collect(),
            t_drop: terms.iter().map(|t| t.1).collect(),
            c: vec![0.0; n * len],
            mc: vec![0.0; n * len],
            c_abs: vec![0.0; n * len],
            mc_abs: vec![0.0; n * len],
        };
        for (j, (mu, _, c)) in terms.iter().enumerate() {
            for i in 0..n {
                let q = i * len + j;
                let a = c[i].re.abs() + c[i].im.abs();
                r.c[q] = c[i].re;
                r.mc[q] = mu * c[i].re;
                r.c_abs[q] = a;
                r.mc_abs[q] = mu.abs() * a;
            }
        }
        r
    }
}

/// One exponential force `Re b e^{λt}` (vector `b`) convolved with `G = Re Σ W_μ e^{μt}`:
/// `G∗F = Re Σ_μ W_μ b E(μ, λ, t)`, `E = (e^{μt} − e^{λt})/(μ − λ)`. For the exponentials
/// with `|μ − λ| t_max ≥ 1/2` (`E` never needs its `exprel` form on the grid) the sum splits
/// into `Σ c_μ e^{μt} − S e^{λt}`, `c_μ = W_μ b/(μ − λ)`, `S = Σ c_μ`, and
/// `(G∗F)' = Re[Σ μ c_μ e^{μt} − λ S e^{λt}]` (from `λ c_μ + W_μ b = μ c_μ`): one
/// exponential per term and time, a real one for the cut nodes, whose terms are real
/// multiples of `e^{μt}`. The other exponentials (`μ` near `λ`) keep `E` itself.
struct ForcePlan {
    lambda: Complex64,
    /// Real `μ` (cut nodes, real zeros), by increasing decay.
    real: RealTerms,
    /// Complex `μ`, split: `(μ, t beyond which |e^{μt}| < DROP, c)`.
    complex: Vec<(Complex64, f64, Vec<Complex64>)>,
    /// `μ` near `λ`: `(μ, W b)`.
    near: Vec<(Complex64, Vec<Complex64>)>,
    /// `S = Σ c_μ` over the split terms.
    s: Vec<Complex64>,
    /// `Σ (|Re c| + |Im c|)` and `Σ |μ| (|Re c| + |Im c|)` over the split terms.
    c_abs: Vec<f64>,
    mc_abs: Vec<f64>,
}

impl ForcePlan {
    fn new(
        exps: &[(Complex64, Mat<faer::c64>)],
        lambda: Complex64,
        b: &[Complex64],
        t_max: f64,
    ) -> ForcePlan {
        let n = b.len();
        let mut real = Vec::new();
        let mut plan = ForcePlan {
            lambda,
            real: RealTerms::default(),
            complex: Vec::new(),
            near: Vec::new(),
            s: vec![Complex64::new(0.0, 0.0); n],
            c_abs: vec![0.0; n],
            mc_abs: vec![0.0; n],
        };
        let t_drop = |re: f64| {
            if re < 0.0 {
                DROP_LN / re
            } else {
                f64::INFINITY
            }
        };
        for (mu, w) in exps {
            let wb: Vec<Complex64> = (0..n)
                .map(|i| (0..n).map(|j| w[(i, j)] * b[j]).sum())
                .collect();
            if (*mu - lambda).norm() * t_max < 0.5 {
                plan.near.push((*mu, wb));
                continue;
            }
            let inv = (*mu - lambda).inv();
            let c: Vec<Complex64> = wb.iter().map(|v| v * inv).collect();
            for i in 0..n {
                plan.s[i] += c[i];
                let a = c[i].re.abs() + c[i].im.abs();
                plan.c_abs[i] += a;
                plan.mc_abs[i] += mu.norm() * a;
            }
            if mu.im == 0.0 {
                real.push((mu.re, t_drop(mu.re), c));
            } else {
                plan.complex.push((*mu, t_drop(mu.re), c));
            }
        }
        plan.real = RealTerms::new(real, n);
        plan
    }

    /// Adds `G∗F` and `(G∗F)'` at the times of one chunk to `out` (zero at `t = 0`). On a
    /// uniform chunk (`t_k = t_0 + kΔ` to `4 eps t_k`) each `e^{μ t_k}` after the first is
    /// `e^{μ t_{k−1}} e^{μΔ}`: rounding `≤ 2 k eps` relative (`k < CHUNK`), and the grid's
    /// deviation `|μ| 4 eps t_k` relative, bounded by `1.5 eps` of `|c|` (`max x e^{−x}`
    /// times 4) for the real `μ` and within `eps |μ| t` of the estimate for the others.
    fn add_chunk(&self, t: &[f64], out: &mut Forced) {
        let n = out.n;
        let m = t.len();
        let lambda = self.lambda;
        let ln = lambda.norm();
        let eps = f64::EPSILON;
        let last = m - 1;
        let delta = if m > 1 {
            (t[last] - t[0]) / last as f64
        } else {
            0.0
        };
        let uniform = m > 1
            && delta > 0.0
            && t.iter()
                .enumerate()
                .all(|(k, &x)| (x - (t[0] + k as f64 * delta)).abs() <= 4.0 * eps * x);
        for (k, &x) in t.iter().enumerate() {
            let el = (lambda * x).exp();
            let eln = el.norm();
            for i in 0..n {
                let q = k * n + i;
                let se = self.s[i] * el;
                out.y[q] -= se.re;
                out.yd[q] -= (lambda * se).re;
                // the rounding of S
                out.ya[q] += eln * self.c_abs[i];
                out.yda[q] += ln * eln * self.c_abs[i];
                // the terms left out, and the grid's deviation on a uniform chunk
                let grid = if uniform { 1.5 * eps } else { 0.0 };
                out.dy[q] += (DROP_LN.exp() + grid) * self.c_abs[i];
                out.dyd[q] += (DROP_LN.exp() + grid) * self.mc_abs[i];
            }
        }
        let t0 = t[0];
        // a term is left out when below DROP at the chunk's earliest time; by decreasing
        // t_drop, the first one ends the loop
        let t_min = t.iter().copied().fold(f64::INFINITY, f64::min);
        let rt = &self.real;
        let total = rt.mu.len();
        let live = rt.t_drop.partition_point(|&td| td >= t_min);
        if live > 0 {
            let mu = &rt.mu[..live];
            let step: Vec<f64> = mu.iter().map(|m| (m * delta).exp()).collect();
            let mut em: Vec<f64> = mu.iter().map(|m| (m * t0).exp()).collect();
            for (k, &x) in t.iter().enumerate() {
                if !uniform {
                    for (e, m) in em.iter_mut().zip(mu) {
                        *e = (m * x).exp();
                    }
                }
                for i in 0..n {
                    let r = i * total..i * total + live;
                    let [a, b, c, d] = dot4(
                        [
                            &rt.c[r.clone()],
                            &rt.mc[r.clone()],
                            &rt.c_abs[r.clone()],
                            &rt.mc_abs[r],
                        ],
                        &em,
                    );
                    let q = k * n + i;
                    out.y[q] += a;
                    out.yd[q] += b;
                    out.ya[q] += c;
                    out.yda[q] += d;
                }
                if uniform {
                    for (e, s) in em.iter_mut().zip(&step) {
                        *e *= s;
                    }
                }
            }
        }
        for (mu, td, c) in &self.complex {
            if t_min > *td {
                continue;
            }
            let step = (mu * delta).exp();
            let mut em = (mu * t0).exp();
            let am = mu.norm();
            for (k, &x) in t.iter().enumerate() {
                if !uniform {
                    em = (mu * x).exp();
                }
                for i in 0..n {
                    let q = k * n + i;
                    let v = c[i] * em;
                    out.y[q] += v.re;
                    out.yd[q] += (mu * v).re;
                    let a = v.re.abs() + v.im.abs();
                    out.ya[q] += a;
                    out.yda[q] += am * a;
                }
                em *= step;
            }
        }
        for (mu, wb) in &self.near {
            for (k, &x) in t.iter().enumerate() {
                let em = (mu * x).exp();
                let e = exp_conv(*mu, lambda, x);
                for i in 0..n {
                    let q = k * n + i;
                    let a = wb[i] * e;
                    let g = wb[i] * em;
                    out.y[q] += a.re;
                    out.yd[q] += (lambda * a + g).re;
                    out.ya[q] += a.re.abs() + a.im.abs();
                    out.yda[q] += ln * (a.re.abs() + a.im.abs()) + g.re.abs() + g.im.abs();
                }
            }
        }
        for (k, &x) in t.iter().enumerate() {
            if x == 0.0 {
                for q in k * n..(k + 1) * n {
                    out.y[q] = 0.0;
                    out.yd[q] = 0.0;
                }
            }
        }
    }
}

/// The four sums `Σ_j a_q[j] e[j]`, in four lanes each (independent accumulators the
/// compiler can keep in vector registers).
fn dot4(a: [&[f64]; 4], e: &[f64]) -> [f64; 4] {
    const L: usize = 4;
    let len = e.len();
    let mut acc = [[0.0f64; L]; 4];
    let blocks = len / L;
    for bl in 0..blocks {
        let o = bl * L;
        for (q, aq) in a.iter().enumerate() {
            let (aq, eb) = (&aq[o..o + L], &e[o..o + L]);
            for l in 0..L {
                acc[q][l] += aq[l] * eb[l];
            }
        }
    }
    let mut out = [0.0; 4];
    for (q, aq) in a.iter().enumerate() {
        let mut s: f64 = acc[q].iter().sum();
        for j in blocks * L..len {
            s += aq[j] * e[j];
        }
        out[q] = s;
    }
    out
}

/// Times per chunk of [`ForcePlan::add_chunk`] (the exponentials' recurrence restarts at
/// each chunk).
const CHUNK: usize = 32;

/// The forced part at the times of a chunk, `[time][dof]` flattened: values, moduli of the
/// terms (scaled by the relative rounding later), and absolute bounds.
struct Forced {
    n: usize,
    y: Vec<f64>,
    yd: Vec<f64>,
    ya: Vec<f64>,
    yda: Vec<f64>,
    dy: Vec<f64>,
    dyd: Vec<f64>,
}

impl Forced {
    fn zeros(n: usize, m: usize) -> Forced {
        let z = vec![0.0; n * m];
        Forced {
            n,
            y: z.clone(),
            yd: z.clone(),
            ya: z.clone(),
            yda: z.clone(),
            dy: z.clone(),
            dyd: z,
        }
    }
}

/// The forced part at all times, by chunks of [`CHUNK`] (in parallel with rayon).
fn forced_part(plans: &[ForcePlan], t: &[f64], n: usize, par: Parallelism) -> Forced {
    let one = |c: &[f64]| {
        let mut f = Forced::zeros(n, c.len());
        for p in plans {
            p.add_chunk(c, &mut f);
        }
        f
    };
    let chunks: Vec<Forced> = if plans.is_empty() {
        Vec::new()
    } else {
        match par {
            Parallelism::Sequential => t.chunks(CHUNK).map(one).collect(),
            Parallelism::Rayon => t.par_chunks(CHUNK).map(one).collect(),
        }
    };
    let mut all = Forced::zeros(n, t.len());
    for (j, c) in chunks.iter().enumerate() {
        let o = j * CHUNK * n;
        let len = c.y.len();
        all.y[o..o + len].copy_from_slice(&c.y);
        all.yd[o..o + len].copy_from_slice(&c.yd);
        all.ya[o..o + len].copy_from_slice(&c.ya);
        all.yda[o..o + len].copy_from_slice(&c.yda);
        all.dy[o..o + len].copy_from_slice(&c.dy);
        all.dyd[o..o + len].copy_from_slice(&c.dyd);
    }
    all
}

/// The matrix route: `[y, ẏ, err y, err ẏ]`, each `[dof][time]`.
fn matrix_core(
    sys: &crate::System,
    y0: &[f64],
    y1: &[f64],
    derivative: Derivative,
    loads: Loads<'_>,
    t: &[f64],
    par: Parallelism,
) -> Result<[Vec<Vec<f64>>; 4], Error> {
    let Loads {
        closed: forces,
        stepped,
    } = loads;
    let n = sys.n();
    let alpha = sys.alpha();
    let caputo = derivative == Derivative::Caputo;
    let has_y0 = y0.iter().any(|v| *v != 0.0);
    let has_y1 = y1.iter().any(|v| *v != 0.0);
    let need_h = caputo && (has_y0 || (alpha > 1.0 && has_y1));
    let g = MatrixGreen::with_kernels(sys, t, need_h)?;
    let my0 = mat_vec(sys.m(), y0);
    let my1 = mat_vec(sys.m(), y1);
    let cy0 = mat_vec(sys.c(), y0);
    let cy1 = mat_vec(sys.c(), y1);
    let ky0 = mat_vec(sys.k(), y0);
    // forced part: per force exponential, the convolution with G's exponentials prepared
    // once for all times
    let exps = g.exponentials();
    let t_max = t.iter().copied().fold(0.0, f64::max);
    let plans: Vec<ForcePlan> = forces
        .iter()
        .map(|(lambda, b)| ForcePlan::new(&exps, *lambda, b, t_max))
        .collect();
    let cut_rel = g.cut_error();
    let smax = g.zeros().iter().fold(0.0f64, |m, z| m.max(z.norm()));
    let eps = f64::EPSILON;
    let forced = forced_part(&plans, t, n, par);
    // relative error of the sums at t: their rounding, the cut rule's estimate, and the
    // phase |s| t eps of e^{st}
    let rel_at = |tk: f64| 8.0 * eps * ((exps.len() + 4) as f64).sqrt() + cut_rel + eps * smax * tk;
    let point = |k: usize, tk: f64| -> Result<[Vec<f64>; 4], Error> {
        let r = k * n..(k + 1) * n;
        let mut y = forced.y[r.clone()].to_vec();
        let mut yd = forced.yd[r.clone()].to_vec();
        let mut ya = forced.ya[r.clone()].to_vec();
        let mut yda = forced.yda[r.clone()].to_vec();
        let apply = |kernel: MatrixKernel,
                     v: &[f64],
                     sign: f64,
                     out: &mut Vec<f64>,
                     abs: &mut Vec<f64>|
         -> Result<(), Error> {
            if v.iter().all(|x| *x == 0.0) {
                return Ok(());
            }
            let k = g.eval_flat(tk, kernel)?;
            for i in 0..n {
                let mut s = 0.0;
                let mut a = 0.0;
                for j in 0..n {
                    s += k[i * n + j] * v[j];
                    a += (k[i * n + j] * v[j]).abs();
                }
                out[i] += sign * s;
                abs[i] += a;
            }
            Ok(())
        };
        match (derivative, has_y0 || has_y1) {
            (_, false) => {}
            // at t = 0 the initial values themselves, as the single-oscillator solver and the
            // modal route give them (for Riemann–Liouville and α ≥ 1 the limit of ẏ at 0+
            // differs: −M⁻¹C y0 more at α = 1, infinite for 1 < α < 2)
            _ if tk == 0.0 => {
                for i in 0..n {
                    y[i] += y0[i];
                    yd[i] += y1[i];
                }
            }
            (Derivative::RiemannLiouville, true) => {
                apply(MatrixKernel::DG, &my0, 1.0, &mut y, &mut ya)?;
                apply(MatrixKernel::G, &my1, 1.0, &mut y, &mut ya)?;
                apply(MatrixKernel::D2G, &my0, 1.0, &mut yd, &mut yda)?;
                apply(MatrixKernel::DG, &my1, 1.0, &mut yd, &mut yda)?;
            }
            (Derivative::Caputo, true) => {
                apply(MatrixKernel::DG, &my0, 1.0, &mut y, &mut ya)?;
                apply(MatrixKernel::CaputoH, &cy0, 1.0, &mut y, &mut ya)?;
                apply(MatrixKernel::G, &my1, 1.0, &mut y, &mut ya)?;
                apply(MatrixKernel::G, &ky0, -1.0, &mut yd, &mut yda)?;
                apply(MatrixKernel::DG, &my1, 1.0, &mut yd, &mut yda)?;
                if alpha > 1.0 {
                    apply(MatrixKernel::CaputoH2, &cy1, 1.0, &mut y, &mut ya)?;
                    apply(MatrixKernel::CaputoH, &cy1, 1.0, &mut yd, &mut yda)?;
                }
            }
        }
        let rel = rel_at(tk);
        let ye = ya
            .iter()
            .zip(&forced.dy[r.clone()])
            .map(|(a, d)| rel * a + d)
            .collect();
        let yde = yda
            .iter()
            .zip(&forced.dyd[r])
            .map(|(a, d)| rel * a + d)
            .collect();
        Ok([y, yd, ye, yde])
    };
    let m = t.len();
    let mut out = [
        vec![vec![0.0; m]; n],
        vec![vec![0.0; m]; n],
        vec![vec![0.0; m]; n],
        vec![vec![0.0; m]; n],
    ];
    if has_y0 || has_y1 {
        let rows: Vec<[Vec<f64>; 4]> = match par {
            Parallelism::Sequential => t
                .iter()
                .enumerate()
                .map(|(k, &x)| point(k, x))
                .collect::<Result<_, _>>()?,
            Parallelism::Rayon => t
                .par_iter()
                .enumerate()
                .map(|(k, &x)| point(k, x))
                .collect::<Result<_, _>>()?,
        };
        for (k, r) in rows.iter().enumerate() {
            for q in 0..4 {
                for i in 0..n {
                    out[q][i][k] = r[q][i];
                }
            }
        }
    } else {
        // forced part only: straight from the chunks (no per-time vectors)
        for (k, &tk) in t.iter().enumerate() {
            let rel = rel_at(tk);
            for i in 0..n {
                let q = k * n + i;
                out[0][i][k] = forced.y[q];
                out[1][i][k] = forced.yd[q];
                out[2][i][k] = rel * forced.ya[q] + forced.dy[q];
                out[3][i][k] = rel * forced.yda[q] + forced.dyd[q];
            }
        }
    }
    if !stepped.is_empty() {
        let part = stepped_part(&g, stepped, t, par)?;
        for (o, p) in out.iter_mut().zip(&part) {
            for (a, b) in o.iter_mut().zip(p) {
                for (x, v) in a.iter_mut().zip(b) {
                    *x += v;
                }
            }
        }
    }
    Ok(out)
}
