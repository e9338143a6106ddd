//! The Green's function as a sum of exponentials, uniform on `0 ≤ t ≤ T`: the complex pole
//! pair of `1/P(s)`, `P(s) = m s² + c s^α + k`, plus the branch-cut integral discretised by the
//! trapezoidal rule in `u = ln r` (exponentially convergent, with the step of the cut rule
//! [`crate::Green`] uses for the same strip of analyticity), so that
//! `G^{(d)}(t) ≈ 2 Re[s₁^d e^{s₁t}/P'(s₁)] + Σ_q w_q (−r_q)^d e^{−r_q t}` for `d = 0, 1`, and the
//! Caputo kernel `H = L⁻¹[s^{α−1}/P]` on the same nodes. Every integral of `G` or `H` against
//! an exponential is then exact mode by mode (what the response paths use).
//!
//! The zero `s₁` and the strip are those of [`crate::Green`] (one zero finder: argument
//! principle and Newton); [`crate::Green::exp_sum`] also takes its 128-bit residues,
//! [`ExpSum::new`] computes them in f64 (a tenth of the cost of the 128-bit ones). `α = 1` gives its two real modes or the double
//! mode `t e^{−γt}/m`, `c = k = 0` the double mode `t/m`, and `k = 0` with `1 < α < 2` (no
//! zero on the sheet, `G ~ t^{α−1}/(c Γ(α))` grows: no exponential sum) keeps a [`crate::Green`].
//!
//! # Accuracy
//! Modes below `1e-21` of the largest are dropped and the lattice step makes the trapezoid
//! error `≤ 1e-21` of the integrand's scale, so the representation error is at rounding level;
//! [`ExpSum::eval_bound`] bounds the rounding and the zero's error at each `t`. Checked against
//! [`crate::Green::eval`] for `G` and `G'` to `≤ 1e-13 · max|G|` on `[0, T]` over a seeded sample
//! of oscillators with `0 < α < 2` (tests/it/expsum.rs).

use crate::damped::Damped;
use crate::{CutDensity, Error, Green, Kernel, Oscillator};
use num_complex::Complex64;
use std::f64::consts::PI;

/// How [`ExpSum`] represents the Green's function.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// a complex zero pair of `P` plus the discretised cut (the fractional and the
    /// underdamped classical oscillator)
    PolesCut,
    /// `α = 1`, `c² > 4mk`: two real simple zeros (one of them `0` when `k = 0`)
    RealPoles,
    /// a double zero: `α = 1`, `c² = 4mk` (`G = t e^{−γt}/m`), or `c = k = 0` (`G = t/m`)
    DoublePole,
    /// `k = 0`, `1 < α < 2`: no zero on the principal sheet and a cut density
    /// `~ r^{−α}` that is not integrable at `r = 0` (`G ~ t^{α−1}/(c Γ(α))` grows); `G`, `G'`,
    /// `G''` come from [`crate::Green`]
    Growing,
}

/// The shape of `1/P` for these parameters.
///
/// # Examples
/// ```
/// use fracosc_green::{Oscillator, expsum::{Shape, shape_of}};
/// assert_eq!(shape_of(&Oscillator::new(1.0, 1.0, 0.0, 1.5)?), Shape::Growing);
/// assert_eq!(shape_of(&Oscillator::new(1.0, 3.0, 1.0, 1.0)?), Shape::RealPoles);
/// assert_eq!(shape_of(&Oscillator::new(1.0, 1.0, 1.0, 0.5)?), Shape::PolesCut);
/// # Ok::<(), fracosc_green::Error>(())
/// ```
pub fn shape_of(osc: &Oscillator) -> Shape {
    let (m, c, k, a) = (osc.m(), osc.c(), osc.k(), osc.alpha());
    if c == 0.0 && k == 0.0 {
        return Shape::DoublePole;
    }
    if k == 0.0 && a > 1.0 {
        return Shape::Growing;
    }
    if a == 1.0 && c > 0.0 {
        let (gamma, q, _) = Damped::new(m, c, k).gamma_q_mu();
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
pub const CRITICAL: f64 = 16.0 * f64::EPSILON;

/// The relative model change `0.61 |q|/γ²` (times `max|G|`) of taking a nearly critical
/// `α = 1` oscillator as critical; 0 otherwise.
pub fn critical_snap(osc: &Oscillator) -> f64 {
    if osc.alpha() != 1.0 || osc.c() == 0.0 {
        return 0.0;
    }
    let (gamma, q, _) = Damped::new(osc.m(), osc.c(), osc.k()).gamma_q_mu();
    if q.abs() <= CRITICAL * gamma * gamma {
        0.61 * q.abs() / (gamma * gamma)
    } else {
        0.0
    }
}

/// Which derivative of the Green's function [`ExpSum::eval`] evaluates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Deriv {
    /// `G`
    G,
    /// `G'`
    D1,
    /// `G''`
    D2,
}

/// The Green's function as poles + discretised branch cut (see the module docs).
///
/// # Examples
/// ```
/// use fracosc_green::{ExpSum, Green, Kernel, Oscillator};
/// let p = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?;
/// let g = Green::new(p)?;
/// let es = g.exp_sum(2.0)?;
/// let (v, dv) = es.eval_pair(0.5);
/// assert!((v - g.eval(0.5, Kernel::G)?).abs() < 1e-15);
/// assert!((dv - g.eval(0.5, Kernel::DG)?).abs() < 1e-13);
/// assert_eq!(ExpSum::new(&p, 2.0)?.r.len(), es.r.len());
/// # Ok::<(), fracosc_green::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct ExpSum {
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
    /// the cut density `K(r)`
    density: CutDensity,
    /// the double-zero mode `w τ e^{μτ}` as `(μ, w)` ([`Shape::DoublePole`])
    pub double: Option<(f64, f64)>,
    /// the evaluator ([`Shape::Growing`]: no exponential sum)
    green: Option<Box<Green>>,
    /// the kernel's fastest rate (`|s₁|`, the fast real zero, or the oscillator's own
    /// scale): the width of quadrature panels
    pub rate: f64,
}

/// Terms below this fraction of the largest are dropped.
const NEGLIGIBLE: f64 = 1e-21;

impl ExpSum {
    /// Builds the representation, uniform for `0 ≤ t ≤ horizon` and derivatives `d ≤ 1`,
    /// from the zeros found as [`Green::new`] finds them.
    ///
    /// # Errors
    /// [`Error::InvalidTime`] for a horizon that is negative or not finite;
    /// [`Error::RootFinding`] if the zero cannot be located; [`Error::NotConverged`] if the
    /// cut lattice does not close within 100,000 nodes.
    ///
    /// # Accuracy
    /// See the module docs.
    pub fn new(osc: &Oscillator, horizon: f64) -> Result<ExpSum, Error> {
        let shape = shape_of(osc);
        if shape != Shape::PolesCut {
            check_horizon(horizon)?;
            return ExpSum::other(osc, shape);
        }
        let (z1, strip) = if osc.alpha() == 1.0 {
            // underdamped classical oscillator: no cut, the zero in closed form
            let s = Damped::new(osc.m(), osc.c(), osc.k()).zeros();
            let s = *s.first().ok_or_else(|| {
                Error::RootFinding("no complex zero of the underdamped oscillator".to_string())
            })?;
            (s.ln(), PI / 2.0)
        } else {
            let z = crate::roots::cut_zeros(osc)?;
            let z1 = *z.principal.first().ok_or_else(|| {
                Error::RootFinding("no zero in the upper half of the principal sheet".to_string())
            })?;
            (z1, crate::cut::strip(&z))
        };
        // the Newton-polished zero of the argument-principle search; the residues in f64 (the
        // 128-bit ones of `Green` cost ten times the whole construction here)
        let s1 = z1.exp();
        let res = 1.0 / dp(osc, s1);
        ExpSum::poles_cut(
            osc,
            horizon,
            s1,
            res,
            s1.powf(osc.alpha() - 1.0) * res,
            strip,
        )
    }

    /// The pole pair plus the cut lattice, from the zero `s1`, the residues `res` of `1/P` and
    /// `res_h` of `s^{α−1}/P` at it, and the strip of analyticity of the cut integrand.
    pub(crate) fn poles_cut(
        osc: &Oscillator,
        horizon: f64,
        s1: Complex64,
        res: Complex64,
        res_h: Complex64,
        strip: f64,
    ) -> Result<ExpSum, Error> {
        check_horizon(horizon)?;
        let horizon = horizon.max(1e-300);
        let density = CutDensity::new(osc);
        let mut r = Vec::new();
        let mut w = Vec::new();
        let mut lump = 0.0;
        let mut wh = Vec::new();
        let mut lump_h = 0.0;
        let mut lump_h_error = 0.0;
        let mut h = 1.0;
        let mut u_last = 0.0;
        if osc.c() > 0.0 && density.sin_alpha_pi() != 0.0 {
            // the lattice step of the cut rule for the same strip, at NEGLIGIBLE
            h = crate::cut::lattice_step(strip, -NEGLIGIBLE.log10());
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
                        what: "exponential-sum cut lattice (upper end)",
                        detail: format!(
                            "{hi} nodes, last term {t:e}, wanted below {:e}",
                            NEGLIGIBLE * tmax
                        ),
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
        let dp = dp(osc, s1);
        let d2p = 2.0 * osc.m()
            + osc.c() * osc.alpha() * (osc.alpha() - 1.0) * s1.powf(osc.alpha() - 2.0);
        let s1_error = p(osc, s1).norm() / dp.norm() + 4.0 * f64::EPSILON * s1.norm();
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
                let (gamma, _, mu) = Damped::new(m, c, k).gamma_q_mu();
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
                green = Some(Box::new(Green::new(*osc)?));
                rate = (c / m).powf(1.0 / (2.0 - osc.alpha()));
            }
            Shape::PolesCut => {
                return Err(Error::RootFinding(
                    "internal: the pole pair has its own constructor".to_string(),
                ));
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
            density: CutDensity::new(osc),
            double,
            green,
            rate,
        })
    }

    /// The evaluator kept when there is no exponential sum ([`Shape::Growing`]).
    pub fn green(&self) -> Option<&Green> {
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
    pub fn poles(&self) -> [(Complex64, Complex64); 2] {
        [(self.res, self.s1), (self.res.conj(), self.s1.conj())]
    }

    /// Evaluates `G^{(d)}(t)`.
    ///
    /// # Accuracy
    /// Within [`ExpSum::eval_bound`] of the representation, which is within `1e-13·max|G|` of
    /// `G` (module docs); `G''` extends the lattice upward until its terms fall below `1e-19`.
    ///
    /// # Examples
    /// ```
    /// use fracosc_green::{ExpSum, Oscillator, expsum::Deriv};
    /// // over-damped α = 1: G = e^{−t} − e^{−2t}
    /// let es = ExpSum::new(&Oscillator::new(1.0, 3.0, 2.0, 1.0)?, 10.0)?;
    /// let exact = (-1f64).exp() - (-2f64).exp();
    /// assert!((es.eval(1.0, Deriv::G) - exact).abs() < 1e-16);
    /// assert!(es.eval_bound(1.0, Deriv::G) < 1e-13);
    /// assert_eq!(es.eval(0.0, Deriv::D1), 1.0);
    /// # Ok::<(), fracosc_green::Error>(())
    /// ```
    pub fn eval(&self, t: f64, d: Deriv) -> f64 {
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

/// `(e^z − 1)/z`, accurate near `z = 0` (Taylor series for `|z| < 0.5`).
///
/// # Examples
/// ```
/// use fracosc_green::expsum::exprel;
/// use num_complex::Complex64;
/// assert_eq!(exprel(Complex64::new(0.0, 0.0)), Complex64::new(1.0, 0.0));
/// let z = Complex64::new(1e-9, 2e-9);
/// assert!((exprel(z) - (1.0 + z / 2.0)).norm() < 1e-17);
/// ```
pub fn exprel(z: Complex64) -> Complex64 {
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

/// Real `(e^x − 1)/x` (1 at `x = 0`, through `exp_m1`).
///
/// # Examples
/// ```
/// assert_eq!(fracosc_green::expsum::exprel_real(0.0), 1.0);
/// assert!((fracosc_green::expsum::exprel_real(1.0) - (std::f64::consts::E - 1.0)).abs() < 1e-15);
/// ```
pub fn exprel_real(x: f64) -> f64 {
    if x == 0.0 { 1.0 } else { x.exp_m1() / x }
}

impl ExpSum {
    /// `(G(τ), G'(τ))` for every shape: [`Green::eval`] for [`Shape::Growing`],
    /// [`ExpSum::eval_pair`] otherwise.
    ///
    /// # Errors
    /// [`Green::eval`]'s errors ([`Shape::Growing`] only).
    pub fn eval_pair_checked(&self, tau: f64) -> Result<(f64, f64), Error> {
        match self.green() {
            Some(g) => Ok((g.eval(tau, Kernel::G)?, g.eval(tau, Kernel::DG)?)),
            None => Ok(self.eval_pair(tau)),
        }
    }

    /// `(G(τ), G'(τ))` together, sharing the exponentials; exact at `τ = 0` (`G(0) = 0`,
    /// `G'(0) = 1/m`), as [`ExpSum::eval`], where the truncated cut modes miss the tail of
    /// `G' ~ 1/m − c τ^{2−α}/(m² Γ(3−α))` for `α > 1`.
    pub fn eval_pair(&self, tau: f64) -> (f64, f64) {
        if tau == 0.0 {
            return (0.0, 1.0 / self.osc.m());
        }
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
    ///
    /// # Examples
    /// ```
    /// use fracosc_green::{Green, Kernel, Oscillator};
    /// let g = Green::new(Oscillator::new(1.0, 1.0, 1.0, 0.5)?)?;
    /// let es = g.exp_sum(5.0)?;
    /// assert!((es.eval_h(2.0) - g.eval(2.0, Kernel::CaputoH)?).abs() < 1e-14);
    /// # Ok::<(), fracosc_green::Error>(())
    /// ```
    pub fn eval_h(&self, t: f64) -> f64 {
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
    ///
    /// # Examples
    /// ```
    /// use fracosc_green::{ExpSum, Oscillator};
    /// // α = 1: H = G = e^{−t} − e^{−2t}, ∫_0^t H = (1 − e^{−t}) − (1 − e^{−2t})/2
    /// let es = ExpSum::new(&Oscillator::new(1.0, 3.0, 2.0, 1.0)?, 10.0)?;
    /// let (v, err) = es.eval_ih(1.0);
    /// let exact = (1.0 - (-1f64).exp()) - (1.0 - (-2f64).exp()) / 2.0;
    /// assert!((v - exact).abs() < 1e-15 && err < 1e-13);
    /// # Ok::<(), fracosc_green::Error>(())
    /// ```
    pub fn eval_ih(&self, t: f64) -> (f64, f64) {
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
    pub fn eval_bound(&self, t: f64, d: Deriv) -> f64 {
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
    pub fn eval_h_bound(&self, t: f64) -> f64 {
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
    pub fn modes(&self) -> usize {
        self.r.len() + 3
    }
}

fn check_horizon(horizon: f64) -> Result<(), Error> {
    if horizon.is_finite() && horizon >= 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidTime(format!(
            "{horizon} (the horizon of the exponential sum)"
        )))
    }
}

/// `P(s) = m s² + c s^α + k` on the principal sheet (f64: for the zero's error bound).
fn p(osc: &Oscillator, s: Complex64) -> Complex64 {
    osc.m() * s * s + osc.c() * s.powf(osc.alpha()) + osc.k()
}

/// `P'(s) = 2 m s + c α s^{α−1}`.
fn dp(osc: &Oscillator, s: Complex64) -> Complex64 {
    2.0 * osc.m() * s + osc.c() * osc.alpha() * s.powf(osc.alpha() - 1.0)
}

impl Green {
    /// The exponential-sum form of this Green's function for `0 ≤ t ≤ horizon`, from this
    /// evaluator's zero, residues and strip (no second zero search).
    ///
    /// # Errors
    /// As [`ExpSum::new`].
    ///
    /// # Examples
    /// ```
    /// use fracosc_green::{Green, Kernel, Oscillator};
    /// let g = Green::new(Oscillator::new(1.0, 1.0, 1.0, 1.5)?)?;
    /// let es = g.exp_sum(10.0)?;
    /// assert!((es.eval_pair(3.0).0 - g.eval(3.0, Kernel::G)?).abs() < 1e-15);
    /// # Ok::<(), fracosc_green::Error>(())
    /// ```
    pub fn exp_sum(&self, horizon: f64) -> Result<ExpSum, Error> {
        let osc = self.oscillator();
        match (self.principal_pole(), shape_of(osc)) {
            (Some((s1, res, res_h)), Shape::PolesCut) => {
                ExpSum::poles_cut(osc, horizon, s1, res, res_h, self.cut_strip())
            }
            (_, Shape::Growing) => {
                check_horizon(horizon)?;
                let mut es = ExpSum::other(osc, Shape::Growing)?;
                es.green = Some(Box::new(self.clone()));
                Ok(es)
            }
            _ => ExpSum::new(osc, horizon),
        }
    }
}
