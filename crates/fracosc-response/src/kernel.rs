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

/// The oscillators the response paths cover: `0 < α < 2` with one zero pair of `P` on the
/// principal sheet (not `k = 0` with `α > 1`, not an over- or critically damped `α = 1`), `c`
/// and `k` not both zero.
///
/// # Errors
/// [`Error::Parameter`] naming `k` or `c`.
pub(crate) fn supported(m: f64, c: f64, k: f64, alpha: f64) -> Result<(), Error> {
    if k == 0.0 && alpha > 1.0 && c > 0.0 {
        return Err(Error::Parameter {
            name: "k",
            value: k,
            allowed: "k > 0 when alpha > 1 (for k = 0 the response paths, built on the zero pair of m s^2 + c s^alpha + k, do not apply; fracosc-green evaluates G)",
        });
    }
    if alpha == 1.0 && c > 0.0 && c * c >= 4.0 * m * k {
        return Err(Error::Parameter {
            name: "c",
            value: c,
            allowed: "c^2 < 4 m k when alpha = 1 (the over- and critically damped classical oscillator has no complex zero pair; fracosc-green evaluates G)",
        });
    }
    if c == 0.0 && k == 0.0 {
        return Err(Error::Parameter {
            name: "k",
            value: k,
            allowed: "c and k not both zero (the free mass m y'' = f is not handled)",
        });
    }
    Ok(())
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
        })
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
        (g, dg)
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
        let n = (self.r.len() + 3) as f64;
        err + eps * n * abs
    }

    /// Number of exponential modes (for cost reports).
    pub(crate) fn modes(&self) -> usize {
        self.r.len() + 3
    }
}
