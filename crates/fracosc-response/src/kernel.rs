//! The oscillator's parameters and its Green's function as a sum of exponentials: the complex
//! pole pair of `1/P(s)`, `P(s) = m s² + c s^α + k`, plus the branch-cut integral discretised by
//! the trapezoidal rule in `u = ln r` (exponentially convergent), so that
//! `G^{(d)}(τ) ≈ 2 Re[s₁^d e^{s₁τ}/P'(s₁)] + Σ_q w_q (−r_q)^d e^{−r_q τ}`
//! holds uniformly on `0 ≤ τ ≤ T` for `d = 0, 1`. Every integral of `G` against an exponential
//! is then exact mode by mode.

use crate::error::Error;
pub use fracosc_green::Oscillator;
use num_complex::Complex64;
use std::f64::consts::PI;

/// What response needs from the oscillator beyond its parameters.
pub(crate) trait OscillatorExt {
    /// `P(s) = m s² + c s^α + k` on the principal sheet.
    fn p(&self, s: Complex64) -> Complex64;
    /// `P'(s) = 2 m s + c α s^{α−1}`.
    fn dp(&self, s: Complex64) -> Complex64;
    /// The zero `s₁` of `P` in the upper half plane.
    fn pole(&self) -> Result<Complex64, Error>;
}

/// The oscillators the response paths cover: every oscillator fracosc-green accepts
/// (`m > 0`, `c, k ≥ 0`, `0 < α < 2`). Kept as the single place a future restriction goes.
///
/// # Errors
/// None today; the signature keeps [`Error::Parameter`] for the callers.
pub(crate) fn supported(_m: f64, _c: f64, _k: f64, _alpha: f64) -> Result<(), Error> {
    Ok(())
}

/// How the Green's function is represented for the response paths.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Shape {
    /// a complex zero pair of `P` plus the discretised cut (the fractional and the
    /// underdamped classical oscillator)
    PolesCut,
    /// `α = 1`, `c² > 4mk`: two real simple zeros (one of them `0` when `k = 0`)
    RealPoles,
    /// a double zero: `α = 1`, `c² = 4mk` (`G = t e^{−γt}/m`), or `c = k = 0` (`G = t/m`)
    DoublePole,
    /// `k = 0`, `1 < α < 2`: no zero on the principal sheet and a cut density
    /// `~ r^{−α}` that is not integrable at `r = 0` (`G ~ t^{α−1}/(c Γ(α))` grows); `G`, `G'`,
    /// `G''` come from fracosc-green's evaluator
    Growing,
}

/// The shape of `1/P` for these parameters.
pub(crate) fn shape_of(osc: &Oscillator) -> Shape {
    let (m, c, k, a) = (osc.m(), osc.c(), osc.k(), osc.alpha());
    if c == 0.0 && k == 0.0 {
        return Shape::DoublePole;
    }
    if k == 0.0 && a > 1.0 {
        return Shape::Growing;
    }
    if a == 1.0 && c > 0.0 {
        let (gamma, q, _) = damped_q(m, c, k);
        if q.abs() <= CRITICAL * gamma * gamma {
            return Shape::DoublePole;
        }
        if q > 0.0 {
            return Shape::RealPoles;
        }
    }
    Shape::PolesCut
}

/// `α = 1` with `|γ² − k/m| ≤ CRITICAL · γ²` is taken as critically damped: that is the
/// rounding of `c = 2√(mk)` typed in f64 (a few ulps), where the two-mode forms
/// `e^{−γt} sinh(μt)/μ`, `sin(ωt)/ω` would lose `γ/μ` in accuracy. The change of `G` is
/// `e^{−γt} q t³/(6m) (1 + O(q t²))`, at most `0.61 |q|/γ² ≤ 1e-14` of `max G`
/// ([`critical_snap`] gives the relative size for the error estimates).
pub(crate) const CRITICAL: f64 = 16.0 * f64::EPSILON;

/// The relative model change `0.61 |q|/γ²` (times `max|G|`) of taking a nearly critical
/// `α = 1` oscillator as critical; 0 otherwise.
pub(crate) fn critical_snap(osc: &Oscillator) -> f64 {
    if osc.alpha() != 1.0 || osc.c() == 0.0 {
        return 0.0;
    }
    let (gamma, q, _) = damped_q(osc.m(), osc.c(), osc.k());
    if q.abs() <= CRITICAL * gamma * gamma {
        0.61 * q.abs() / (gamma * gamma)
    } else {
        0.0
    }
}

/// `(γ, q)` with `γ = c/(2m)`, `q = γ² − k/m` from 128-bit arithmetic (the sign of `q` is
/// exact for the f64 inputs up to the 128-bit rounding), and `μ = √q` for `q > 0`.
fn damped_q(m: f64, c: f64, k: f64) -> (f64, f64, f64) {
    use rug::Float;
    let prec = 160;
    let f = |x: f64| Float::with_val(prec, x);
    let gamma = Float::with_val(prec, f(c) / f(2.0 * m));
    let q = Float::with_val(prec, gamma.square_ref()) - f(k) / f(m);
    let mu = if q > 0 {
        Float::with_val(prec, q.sqrt_ref()).to_f64()
    } else {
        0.0
    };
    (gamma.to_f64(), q.to_f64(), mu)
}

/// `ψ_j(x) = ∫_0^1 v^j e^{xv} dv` for `j = 0, 1, 2` (real), accurate near `x = 0`.
pub(crate) fn psi012(x: f64) -> (f64, f64, f64) {
    if x.abs() < 0.5 {
        // Σ x^n/(n! (n + j + 1))
        let (mut p0, mut p1, mut p2) = (0.0, 0.0, 0.0);
        let mut term = 1.0;
        for n in 0..24 {
            let nf = n as f64;
            p0 += term / (nf + 1.0);
            p1 += term / (nf + 2.0);
            p2 += term / (nf + 3.0);
            term *= x / (nf + 1.0);
        }
        (p0, p1, p2)
    } else {
        let e = x.exp();
        let p0 = x.exp_m1() / x;
        let p1 = (e - p0) / x;
        let p2 = (e - 2.0 * p1) / x;
        (p0, p1, p2)
    }
}

/// `ψ₁(z) = ∫_0^1 v e^{zv} dv` (complex), accurate near `z = 0`.
pub(crate) fn psi1_complex(z: Complex64) -> Complex64 {
    if z.norm() < 1.0 {
        let mut term = Complex64::new(1.0, 0.0);
        let mut sum = Complex64::new(0.0, 0.0);
        for n in 0..40 {
            let nf = n as f64;
            let v = term / (nf + 2.0);
            sum += v;
            if v.norm() < 1e-18 * sum.norm() {
                break;
            }
            term *= z / (nf + 1.0);
        }
        sum
    } else {
        (z.exp() * (z - 1.0) + 1.0) / (z * z)
    }
}

impl OscillatorExt for Oscillator {
    /// `P(s) = m s² + c s^α + k` on the principal sheet.
    fn p(&self, s: Complex64) -> Complex64 {
        self.m() * s * s + self.c() * s.powf(self.alpha()) + self.k()
    }

    /// `P'(s) = 2 m s + c α s^{α−1}`.
    fn dp(&self, s: Complex64) -> Complex64 {
        2.0 * self.m() * s + self.c() * self.alpha() * s.powf(self.alpha() - 1.0)
    }

    /// The zero `s₁` of `P` in the upper half plane (principal sheet): fracosc-green's zero
    /// (argument principle and Newton), polished here on `P` itself.
    fn pole(&self) -> Result<Complex64, Error> {
        let alpha = self.alpha();
        let zeros = fracosc_green::principal_zeros(self)?;
        let s1 = *zeros.first().ok_or_else(|| Error::Root {
            reason: format!(
                "no zero of m s^2 + c s^alpha + k in the upper half of the principal sheet (alpha = {alpha})"
            ),
        })?;
        // polish on P itself
        let mut s = s1;
        for _ in 0..4 {
            let d = self.p(s) / self.dp(s);
            let next = s - d;
            if !next.is_finite() || self.p(next).norm() >= self.p(s).norm() || next.im <= 0.0 {
                break;
            }
            s = next;
        }
        let size = (self.m() * s.norm_sqr()) + self.c() * s.norm().powf(alpha) + self.k();
        let residual = self.p(s).norm();
        if residual.is_nan() || residual > 1e-10 * size {
            return Err(Error::Root {
                reason: format!("Newton ended at {s} with |P| = {:e}", self.p(s).norm()),
            });
        }
        let arg = s.arg();
        if !(s.is_finite() && (PI / 2.0 - 1e-12..PI).contains(&arg)) {
            return Err(Error::Root {
                reason: format!("zero {s} is not in the second quadrant of the principal sheet"),
            });
        }
        Ok(s)
    }
}

/// Which function of the Green's function to evaluate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Deriv {
    /// `G`
    G,
    /// `G'`
    D1,
    /// `G''`
    D2,
}

/// The Green's function as poles + discretised branch cut.
#[derive(Debug, Clone)]
pub(crate) struct ExpSum {
    /// the zero `s₁` (upper half plane); its conjugate is implied
    pub s1: Complex64,
    /// residue `1/P'(s₁)`
    pub res: Complex64,
    /// cut nodes `r_q > 0`
    pub r: Vec<f64>,
    /// cut weights `w_q = h r_q K(r_q)/π`
    pub w: Vec<f64>,
    /// weight of the mode `r = 0` (all of the cut with `r T` below rounding)
    pub lump: f64,
    /// residue of the Caputo kernel `s^{α−1}/P` at `s₁`: `s₁^{α−1}/P'(s₁)`
    pub res_h: Complex64,
    /// cut weights of the Caputo kernel `H = L⁻¹[s^{α−1}/P]` on the same nodes
    pub wh: Vec<f64>,
    /// lump of `H`
    pub lump_h: f64,
    /// bound of the error of `lump_h` (its closed-form end correction)
    lump_h_error: f64,
    /// bound of the error of `s₁` (Newton residual plus rounding)
    pub s1_error: f64,
    /// `|P''(s₁)/P'(s₁)|`: relative change of the residue per unit change of `s₁`
    pub res_sensitivity: f64,
    /// lattice step in `ln r`
    h: f64,
    /// `ln r` of the last node
    u_last: f64,
    osc: Oscillator,
    /// fracosc-green's cut density `K(r)`
    density: fracosc_green::CutDensity,
    /// the double-zero mode `w τ e^{μτ}` as `(μ, w)` ([`Shape::DoublePole`])
    pub double: Option<(f64, f64)>,
    /// fracosc-green's evaluator ([`Shape::Growing`]: no exponential sum)
    green: Option<Box<fracosc_green::Green>>,
    /// the kernel's fastest rate (`|s₁|`, the fast real zero, or the oscillator's own
    /// scale): the width of quadrature panels
    pub rate: f64,
}

/// Terms below this fraction of the largest are dropped.
const NEGLIGIBLE: f64 = 1e-21;

impl ExpSum {
    /// Builds the representation, uniform for `0 ≤ τ ≤ horizon` and derivatives `d ≤ 1`.
    pub(crate) fn new(osc: &Oscillator, horizon: f64) -> Result<ExpSum, Error> {
        if !(horizon.is_finite() && horizon >= 0.0) {
            return Err(Error::Time {
                value: horizon,
                allowed: "a finite horizon >= 0",
            });
        }
        let horizon = horizon.max(1e-300);
        let shape = shape_of(osc);
        if shape != Shape::PolesCut {
            return ExpSum::other(osc, shape);
        }
        let s1 = osc.pole()?;
        let density = fracosc_green::CutDensity::new(osc);
        let res = 1.0 / osc.dp(s1);
        let mut r = Vec::new();
        let mut w = Vec::new();
        let mut lump = 0.0;
        let mut wh = Vec::new();
        let mut lump_h = 0.0;
        let mut lump_h_error = 0.0;
        let res_h = s1.powf(osc.alpha() - 1.0) * res;
        let mut h = 1.0;
        let mut u_last = 0.0;
        if osc.c() > 0.0 && density.sin_alpha_pi() != 0.0 {
            // half-width of the strip of analyticity in u: e^{-r τ} bounded for |Im u| ≤ π/2,
            // K has poles at Im u = ±(π − arg s₁)
            let strip = (PI / 2.0).min(PI - s1.arg());
            h = 2.0 * PI * 0.8 * strip
                / (NEGLIGIBLE.ln().abs() + 4.0 + (1.0 / strip).ln().max(0.0));
            let u0 = s1.norm().ln();
            let term = |u: f64| {
                let rr = u.exp();
                h * rr * density.at(rr) / PI
            };
            // scale: the largest term near |s1|, sampled on a coarse neighbourhood
            // the Caputo kernel's density J(r) = K(r) (m r² + k)/(c r)
            let term_h = |u: f64| {
                let rr: f64 = u.exp();
                term(u) * (osc.m() * rr * rr + osc.k()) / (osc.c() * rr)
            };
            let mut tmax: f64 = 0.0;
            let mut tmax_h: f64 = 0.0;
            let mut q = -200i64;
            while q <= 200 {
                tmax = tmax.max(term(u0 + q as f64 * 0.05).abs());
                tmax_h = tmax_h.max(term_h(u0 + q as f64 * 0.05).abs());
                q += 1;
            }
            // upward: until terms times r (for G') are negligible
            let mut hi = 0i64;
            loop {
                let u = u0 + hi as f64 * h;
                let rr = u.exp();
                let t = term(u);
                if u > u0 + 2.0 && t.abs() * rr.max(1.0) < NEGLIGIBLE * tmax * s1.norm().max(1.0) {
                    break;
                }
                hi += 1;
                if hi > 100_000 {
                    return Err(Error::NotConverged {
                        what: "branch-cut lattice (upper end)",
                        steps: hi as usize,
                        estimate: t,
                        wanted: NEGLIGIBLE * tmax,
                    });
                }
            }
            // downward: until terms are negligible or the node is far below 1/T (lump)
            let mut lo = 0i64;
            // lumped modes must be constant on [0, T] (r T ≪ 1) and carry no G' (r ≪ 1)
            let lump_below = (NEGLIGIBLE / horizon.max(1.0)).ln();
            loop {
                let u = u0 + (lo - 1) as f64 * h;
                let t = term(u);
                if u < u0 - 2.0
                    && t.abs() < NEGLIGIBLE * tmax
                    && term_h(u).abs() < NEGLIGIBLE * tmax_h
                {
                    break;
                }
                if u < -700.0 {
                    // below f64 range: the leading powers K ≈ A r^p, J ≈ B r^q carry the rest
                    let sn = density.sin_alpha_pi();
                    let (a, p, b, qq) = if osc.k() > 0.0 {
                        (
                            osc.c() * sn / (osc.k() * osc.k()),
                            osc.alpha(),
                            sn / osc.k(),
                            osc.alpha() - 1.0,
                        )
                    } else {
                        (
                            sn / osc.c(),
                            -osc.alpha(),
                            osc.m() * sn / (osc.c() * osc.c()),
                            1.0 - osc.alpha(),
                        )
                    };
                    let r0 = (u + 0.5 * h).exp();
                    lump += a * r0.powf(p + 1.0) / (p + 1.0) / PI;
                    if osc.k() > 0.0 {
                        // J's mass below r0 in closed form (m r² underflows there): with
                        // x = c r^α / k, ∫ J dr = (1/(α c)) ∫ sin θ dx / (1 + 2x cos θ + x²),
                        // θ = απ; its leading power B r^α/α alone is off by O(r0^α), which is
                        // not small for small α
                        // (Euler–Maclaurin at the lowest node u_lo = u + h, where the
                        // lattice's terms behave like e^{αu}: Σ_{q≥lo} = ∫_{u_lo} + T/2 − αhT/12)
                        let theta = osc.alpha() * PI;
                        let u_lo = u + h;
                        let x0 = osc.c() * u_lo.exp().powf(osc.alpha()) / osc.k();
                        let (st, ct) = theta.sin_cos();
                        // atan(cot θ) = π/2 − θ for θ < π, 3π/2 − θ for π < θ < 2π
                        let mass = ((x0 + ct) / st).atan() - (ct / st).atan();
                        let t_lo = term_h(u_lo);
                        lump_h += mass / (osc.alpha() * osc.c()) / PI - t_lo / 2.0
                            + osc.alpha() * h * t_lo / 12.0;
                        // the neglected higher Euler–Maclaurin terms, generously
                        lump_h_error = t_lo.abs() * (osc.alpha() * h).powi(2);
                    } else {
                        lump_h += b * r0.powf(qq + 1.0) / (qq + 1.0) / PI;
                    }
                    break;
                }
                lo -= 1;
            }
            for q in lo..hi {
                let u = u0 + q as f64 * h;
                let rr = u.exp();
                let t = term(u);
                let th = term_h(u);
                if u < lump_below {
                    lump += t;
                    lump_h += th;
                } else {
                    r.push(rr);
                    w.push(t);
                    wh.push(th);
                }
            }
            u_last = u0 + (hi - 1) as f64 * h;
            if osc.k() == 0.0 {
                // s^{α−1}/P ~ 1/(c s) at s = 0: the pole's residue is a constant mode of H
                lump_h += 1.0 / osc.c();
            }
        }
        let dp = osc.dp(s1);
        let d2p = 2.0 * osc.m()
            + osc.c() * osc.alpha() * (osc.alpha() - 1.0) * s1.powf(osc.alpha() - 2.0);
        let s1_error = osc.p(s1).norm() / dp.norm() + 4.0 * f64::EPSILON * s1.norm();
        let res_sensitivity = (d2p / dp).norm();
        Ok(ExpSum {
            s1,
            res,
            s1_error,
            res_sensitivity,
            r,
            w,
            lump,
            res_h,
            wh,
            lump_h,
            lump_h_error,
            h,
            u_last,
            osc: *osc,
            density,
            double: None,
            green: None,
            rate: s1.norm(),
        })
    }

    /// The shapes without a complex zero pair: real modes, a double mode, or fracosc-green.
    fn other(osc: &Oscillator, shape: Shape) -> Result<ExpSum, Error> {
        let (m, c, k) = (osc.m(), osc.c(), osc.k());
        let mut r = Vec::new();
        let mut w = Vec::new();
        let mut lump = 0.0;
        let mut double = None;
        let mut green = None;
        let rate;
        match shape {
            Shape::RealPoles => {
                let (gamma, _, mu) = damped_q(m, c, k);
                // zeros −(γ + μ) and −(k/m)/(γ + μ) (no cancellation), residues ∓1/(2 m μ)
                let fast = gamma + mu;
                let slow = (k / m) / fast;
                let wt = 1.0 / (2.0 * m * mu);
                r.push(fast);
                w.push(-wt);
                if slow > 0.0 {
                    r.push(slow);
                    w.push(wt);
                } else {
                    lump = wt;
                }
                rate = fast;
            }
            Shape::DoublePole => {
                let gamma = c / (2.0 * m);
                double = Some((-gamma, 1.0 / m));
                rate = if gamma > 0.0 { gamma } else { 1.0 };
            }
            Shape::Growing => {
                green = Some(Box::new(fracosc_green::Green::new(*osc)?));
                rate = (c / m).powf(1.0 / (2.0 - osc.alpha()));
            }
            Shape::PolesCut => {
                return Err(Error::Root {
                    reason: "internal: the pole pair has its own constructor".to_string(),
                });
            }
        }
        // α = 1: H = L⁻¹[s⁰/P] = G
        let (wh, lump_h) = if osc.alpha() == 1.0 {
            (w.clone(), lump)
        } else {
            (vec![0.0; r.len()], 0.0)
        };
        Ok(ExpSum {
            s1: Complex64::new(0.0, rate),
            res: Complex64::new(0.0, 0.0),
            r,
            w,
            lump,
            res_h: Complex64::new(0.0, 0.0),
            wh,
            lump_h,
            lump_h_error: 0.0,
            s1_error: 0.0,
            res_sensitivity: 0.0,
            h: 1.0,
            u_last: 0.0,
            osc: *osc,
            density: fracosc_green::CutDensity::new(osc),
            double,
            green,
            rate,
        })
    }

    /// fracosc-green's evaluator when there is no exponential sum ([`Shape::Growing`]).
    pub(crate) fn green(&self) -> Option<&fracosc_green::Green> {
        self.green.as_deref()
    }

    /// `(G, G', G'')` of the double mode at `t` and `Σ|terms|` of each (for bounds).
    fn double_terms(&self, t: f64) -> ([f64; 3], [f64; 3]) {
        match self.double {
            None => ([0.0; 3], [0.0; 3]),
            Some((mu, w)) => {
                let e = w * (mu * t).exp();
                let v = [e * t, e * (1.0 + mu * t), e * mu * (2.0 + mu * t)];
                let a = [
                    v[0].abs(),
                    e.abs() * (1.0 + (mu * t).abs()),
                    (e * mu).abs() * (2.0 + (mu * t).abs()),
                ];
                (v, a)
            }
        }
    }

    /// The pole part's weights and exponents: `[(R, s₁), (R̄, s̄₁)]`.
    pub(crate) fn poles(&self) -> [(Complex64, Complex64); 2] {
        [(self.res, self.s1), (self.res.conj(), self.s1.conj())]
    }

    /// Evaluates `G^{(d)}(t)`.
    pub(crate) fn eval(&self, t: f64, d: Deriv) -> f64 {
        if t == 0.0 {
            // exact: G(0) = 0, G'(0) = 1/m, G''(0) = 0 (paper Eq. 20)
            return if d == Deriv::D1 {
                1.0 / self.osc.m()
            } else {
                0.0
            };
        }
        let pole = self.res * Complex64::new(self.s1.re * t, self.s1.im * t).exp();
        let mut v = match d {
            Deriv::G => 2.0 * pole.re,
            Deriv::D1 => 2.0 * (pole * self.s1).re,
            Deriv::D2 => 2.0 * (pole * self.s1 * self.s1).re,
        };
        let mut cut = 0.0;
        match d {
            Deriv::G => {
                cut += self.lump;
                for (&r, &w) in self.r.iter().zip(&self.w) {
                    cut += w * (-r * t).exp();
                }
            }
            Deriv::D1 => {
                for (&r, &w) in self.r.iter().zip(&self.w) {
                    cut -= w * r * (-r * t).exp();
                }
            }
            Deriv::D2 => {
                if t == 0.0 {
                    return 0.0;
                }
                for (&r, &w) in self.r.iter().zip(&self.w) {
                    cut += w * r * r * (-r * t).exp();
                }
                // extend the lattice upward while e^{-r t} r² K(r) r is not negligible
                let mut u = self.u_last + self.h;
                let mut last = f64::INFINITY;
                let mut n = 0;
                while n < 200_000 {
                    let rr = u.exp();
                    let term = self.h * rr * self.density.at(rr) / PI * rr * rr * (-rr * t).exp();
                    cut += term;
                    if term.abs() < 1e-19 * cut.abs().max(1e-300) && term.abs() < last {
                        break;
                    }
                    last = term.abs();
                    u += self.h;
                    n += 1;
                }
            }
        }
        v += cut;
        let (dv, _) = self.double_terms(t);
        v += match d {
            Deriv::G => dv[0],
            Deriv::D1 => dv[1],
            Deriv::D2 => dv[2],
        };
        v
    }
}

/// `(e^z − 1)/z`, accurate near `z = 0`.
pub(crate) fn exprel(z: Complex64) -> Complex64 {
    if z.norm() < 0.5 {
        // Taylor: Σ z^n/(n+1)!
        let mut term = Complex64::new(1.0, 0.0);
        let mut sum = term;
        for n in 1..30 {
            term *= z / (n as f64 + 1.0);
            sum += term;
            if term.norm() < 1e-17 * sum.norm() {
                break;
            }
        }
        sum
    } else {
        (z.exp() - 1.0) / z
    }
}

/// Real `(e^x − 1)/x`.
pub(crate) fn exprel_real(x: f64) -> f64 {
    if x == 0.0 { 1.0 } else { x.exp_m1() / x }
}

/// `∫_0^t e^{μ τ} e^{λ (t − τ)} dτ = (e^{μ t} − e^{λ t})/(μ − λ)`, stable for `μ ≈ λ`.
pub(crate) fn exp_conv(mu: Complex64, lambda: Complex64, t: f64) -> Complex64 {
    let z = (mu - lambda) * t;
    if z.norm() <= 1.0 {
        (lambda * t).exp() * exprel(z) * t
    } else {
        ((mu * t).exp() - (lambda * t).exp()) / (mu - lambda)
    }
}

impl ExpSum {
    /// `(G(τ), G'(τ))` for every shape: fracosc-green's evaluator for [`Shape::Growing`],
    /// [`ExpSum::eval_pair`] otherwise.
    ///
    /// # Errors
    /// fracosc-green's evaluation errors ([`Shape::Growing`] only).
    pub(crate) fn eval_pair_checked(&self, tau: f64) -> Result<(f64, f64), Error> {
        match self.green() {
            Some(g) => Ok((
                g.eval(tau, fracosc_green::Kernel::G)?,
                g.eval(tau, fracosc_green::Kernel::DG)?,
            )),
            None => Ok(self.eval_pair(tau)),
        }
    }

    /// `(G(τ), G'(τ))` together, sharing the exponentials.
    pub(crate) fn eval_pair(&self, tau: f64) -> (f64, f64) {
        let pole = self.res * Complex64::new(self.s1.re * tau, self.s1.im * tau).exp();
        let mut g = 2.0 * pole.re + self.lump;
        let mut dg = 2.0 * (pole * self.s1).re;
        for (&r, &w) in self.r.iter().zip(&self.w) {
            let e = w * (-r * tau).exp();
            g += e;
            dg -= r * e;
        }
        let (dv, _) = self.double_terms(tau);
        (g + dv[0], dg + dv[1])
    }

    /// The Caputo kernel `H(t) = L⁻¹[s^{α−1}/P](t)` (`c > 0`; `H(0) = 0`).
    pub(crate) fn eval_h(&self, t: f64) -> f64 {
        if t == 0.0 {
            return 0.0;
        }
        let pole = self.res_h * Complex64::new(self.s1.re * t, self.s1.im * t).exp();
        let mut v = 2.0 * pole.re + self.lump_h;
        for (&r, &w) in self.r.iter().zip(&self.wh) {
            v += w * (-r * t).exp();
        }
        if self.osc.alpha() == 1.0 {
            // H = G
            v += self.double_terms(t).0[0];
        }
        v
    }

    /// `∫_0^t H = L⁻¹[s^{α−2}/P](t)` and a bound of its error: each mode integrated exactly,
    /// `2 Re[R_H (e^{s₁t} − 1)/s₁] + lump_H t + Σ w_H (1 − e^{−rt})/r` (the Caputo `y1` term
    /// for `α > 1`).
    pub(crate) fn eval_ih(&self, t: f64) -> (f64, f64) {
        let eps = f64::EPSILON;
        if t == 0.0 {
            return (0.0, 0.0);
        }
        let z = Complex64::new(self.s1.re * t, self.s1.im * t);
        let pole = self.res_h * exprel(z) * t;
        let mut v = 2.0 * pole.re + self.lump_h * t;
        let s = self.s1.norm();
        let pole_abs = 2.0 * self.res_h.norm() * (self.s1.re * t).exp().max(1.0) * t;
        let sens = self.res_sensitivity + 1.0 / s;
        let mut err = pole_abs * (eps * (8.0 + s * t) + self.s1_error * (t + sens))
            + 16.0 * eps * (self.lump_h * t).abs()
            + self.lump_h_error * t;
        let mut abs = pole_abs + (self.lump_h * t).abs();
        for (&r, &w) in self.r.iter().zip(&self.wh) {
            let x = w * exprel_real(-r * t) * t;
            v += x;
            abs += x.abs();
            err += x.abs() * eps * (8.0 + r.ln().abs() + r * t);
        }
        let n = (self.r.len() + 3) as f64;
        (v, err + eps * n * abs)
    }

    /// A bound of the rounding and representation error of [`ExpSum::eval`] at `t`: the
    /// pole pair's phase `|s₁| t eps` and position error, each cut weight's relative error
    /// `eps (8 + |ln r|)`, and the summation (`eps` per term, worst case).
    pub(crate) fn eval_bound(&self, t: f64, d: Deriv) -> f64 {
        let eps = f64::EPSILON;
        if t == 0.0 {
            return 0.0;
        }
        let p = match d {
            Deriv::G => 0,
            Deriv::D1 => 1,
            Deriv::D2 => 2,
        };
        let s = self.s1.norm();
        let pole = 2.0 * self.res.norm() * (self.s1.re * t).exp() * s.powi(p);
        let mut err = pole
            * (eps * (8.0 + s * t) + self.s1_error * (t + self.res_sensitivity + f64::from(p) / s));
        let mut abs = pole;
        if d == Deriv::G {
            abs += self.lump.abs();
            err += 16.0 * eps * self.lump.abs();
        }
        for (&r, &w) in self.r.iter().zip(&self.w) {
            let v = w.abs() * r.powi(p) * (-r * t).exp();
            abs += v;
            err += v * eps * (8.0 + r.ln().abs() + r * t);
        }
        let (_, da) = self.double_terms(t);
        if let Some((mu, _)) = self.double {
            let a = da[p as usize];
            abs += a;
            err += a * eps * (8.0 + 2.0 * (mu * t).abs());
        }
        let n = (self.r.len() + 3) as f64;
        let mut bound = err + eps * n * abs;
        if d == Deriv::D2 {
            // the lattice's upward extension stops at 1e-19 of the sum
            bound += 1e-18 * abs;
        }
        bound
    }

    /// The same for the Caputo kernel [`ExpSum::eval_h`].
    pub(crate) fn eval_h_bound(&self, t: f64) -> f64 {
        let eps = f64::EPSILON;
        if t == 0.0 {
            return 0.0;
        }
        let s = self.s1.norm();
        let pole = 2.0 * self.res_h.norm() * (self.s1.re * t).exp();
        let sens = self.res_sensitivity + (1.0 - self.osc.alpha()) / s;
        let mut err = pole * (eps * (8.0 + s * t) + self.s1_error * (t + sens));
        let mut abs = pole + self.lump_h.abs();
        err += 16.0 * eps * self.lump_h.abs() + self.lump_h_error;
        for (&r, &w) in self.r.iter().zip(&self.wh) {
            let v = w.abs() * (-r * t).exp();
            abs += v;
            err += v * eps * (8.0 + r.ln().abs() + r * t);
        }
        if let (Some((mu, _)), true) = (self.double, self.osc.alpha() == 1.0) {
            let a = self.double_terms(t).1[0];
            abs += a;
            err += a * eps * (8.0 + 2.0 * (mu * t).abs());
        }
        let n = (self.r.len() + 3) as f64;
        err + eps * n * abs
    }

    /// Number of exponential modes (for cost reports).
    pub(crate) fn modes(&self) -> usize {
        self.r.len() + 3
    }
}
