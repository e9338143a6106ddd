//! The branch-cut integral in f64: a trapezoid rule in `u = ln r` with precomputed weights,
//! prefix sums that replace `e^{−rt}` by its Taylor polynomial where `r t` is small, and an
//! analytic subtraction of the slowly decaying small-`r` terms.
//!
//! For `F(s) = s^d / P(s)` the cut contributes `∫_0^∞ e^{−rt} W_d(r) dr` with
//! `W_d(r) = −Im[e^{iπd} r^d / Q(r)] / π`, `Q(r) = P(r e^{iπ}) = m r² + c r^α e^{iαπ} + k`;
//! for integer d this is `(−r)^d K(r)/π`, `K = c r^α sin(απ)/|Q|²`, and for d = α − 1 it is
//! `r^{α−1}(m r² + k) sin(απ)/(π|Q|²)`. The terms `b r^a` of the small-`r` expansion of `W_d`
//! with `a + 1 < 3/2` are subtracted as `b r^a e^{−σr} Σ_{l≤2} (σr)^l/l!` (whose integrals are
//! `b σ^l/l! Γ(a+l+1) (t+σ)^{−a−l−1}`), so the remaining integrand decays at least like `r` in the measure
//! `du` and the trapezoid rule converges geometrically; the step follows from the distance of
//! the nearest zero of `Q` to the real `u` axis.

use crate::Kernel;
use std::f64::consts::PI;

/// Number of Taylor terms used for `e^{−rt}` where `r t < TAYLOR_EPS` (`0.03^{10}/10! < 2e-22`).
pub(crate) const TAYLOR_TERMS: usize = 10;
/// Below this `r t` the nodes are summed through their prefix moments.
pub(crate) const TAYLOR_EPS: f64 = 0.03;
/// Above this `r t` the nodes are dropped (`e^{−60} 60⁴ < 1e-19`).
pub(crate) const EXP_CUTOFF: f64 = 60.0;
/// Expansion terms with `a + 1` below this are subtracted analytically.
pub(crate) const SUBTRACT_BELOW: f64 = 1.5;
/// The subtracted terms are damped by `e^{−σr} Σ_{l ≤ L} (σr)^l/l!` (= 1 − O(r^{L+1})).
pub(crate) const SUB_ORDER: i32 = 2;

/// `1 − damp(x) = e^{−x} Σ_{l > L} x^l / l!`, without cancellation for small `x`.
pub(crate) fn one_minus_damp(x: f64) -> f64 {
    if x > 1.0 {
        return 1.0 - damp(x);
    }
    let mut p = 1.0;
    for l in 1..=SUB_ORDER + 1 {
        p *= x / f64::from(l);
    }
    let mut s = 0.0;
    let mut l = SUB_ORDER + 1;
    while p > 1e-20 * s {
        s += p;
        l += 1;
        p *= x / f64::from(l);
    }
    s * (-x).exp()
}

/// `e^{−x} Σ_{l ≤ L} x^l / l!`.
pub(crate) fn damp(x: f64) -> f64 {
    let mut s = 1.0;
    let mut p = 1.0;
    for l in 1..=SUB_ORDER {
        p *= x / f64::from(l);
        s += p;
    }
    s * (-x).exp()
}

/// `(sin(πx), cos(πx))` correctly rounded (through MPFR): `(πx).sin()` in f64 has a relative
/// error of `ε/(1 − x)` near x = 1, which the cut density (∝ sin απ) would inherit.
pub(crate) fn sin_cos_pi(x: f64) -> (f64, f64) {
    let v = rug::Float::with_val(128, x);
    (
        rug::Float::with_val(128, v.sin_pi_ref()).to_f64(),
        rug::Float::with_val(128, v.cos_pi_ref()).to_f64(),
    )
}

/// Parameters of `P` as plain numbers.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Shape {
    pub m: f64,
    pub c: f64,
    pub k: f64,
    pub alpha: f64,
    pub sin_ap: f64,
    pub cos_ap: f64,
}

impl Shape {
    pub(crate) fn new(m: f64, c: f64, k: f64, alpha: f64) -> Shape {
        Shape {
            m,
            c,
            k,
            alpha,
            sin_ap: sin_cos_pi(alpha).0,
            cos_ap: sin_cos_pi(alpha).1,
        }
    }

    /// [`Shape::weights_all`] at 128 bits, correctly rounded: used at the nodes where the real
    /// part of `Q(r)` cancels (a zero of `P` close to the cut), where f64 would lose digits.
    pub(crate) fn weights_all_mp(&self, r: f64) -> [f64; 5] {
        use rug::Float;
        use rug::ops::Pow;
        let prec = 128;
        let f = |x: f64| Float::with_val(prec, x);
        let (alpha, r) = (f(self.alpha), f(r));
        let ra = Float::with_val(prec, (&r).pow(&alpha));
        let mr2k = Float::with_val(prec, r.square_ref()) * self.m + self.k;
        let sin_ap = Float::with_val(prec, alpha.sin_pi_ref());
        let cos_ap = Float::with_val(prec, alpha.cos_pi_ref());
        let cra = Float::with_val(prec, &ra * self.c);
        let re = Float::with_val(prec, &cra * &cos_ap) + &mr2k;
        let im = Float::with_val(prec, &cra * &sin_ap);
        let den = Float::with_val(prec, re.square_ref()) + Float::with_val(prec, im.square_ref());
        let pi = Float::with_val(prec, rug::float::Constant::Pi);
        let kk = Float::with_val(prec, &im / &den) / &pi;
        let h = Float::with_val(prec, &ra / &r) * mr2k * sin_ap / den / pi;
        let kr = Float::with_val(prec, &kk * &r);
        [
            -Float::with_val(prec, &kk / &r).to_f64(),
            kk.to_f64(),
            -kr.to_f64(),
            Float::with_val(prec, &kr * &r).to_f64(),
            h.to_f64(),
        ]
    }

    /// `true` where the f64 [`Shape::weights_all`] loses more than 3 bits to cancellation in
    /// `Re Q(r) = m r² + k + c r^α cos(απ)`.
    pub(crate) fn cancels_at(&self, r: f64) -> bool {
        let ra = r.powf(self.alpha);
        let mr2k = self.m * r * r + self.k;
        let cr = self.c * ra * self.cos_ap;
        mr2k.abs() + cr.abs() > 8.0 * (mr2k + cr).abs()
    }

    /// `W_d(r)` for all five kernels at once (in [`Kernel::index`] order).
    pub(crate) fn weights_all(&self, r: f64) -> [f64; 5] {
        let ra = r.powf(self.alpha);
        let mr2k = self.m * r * r + self.k;
        let re = mr2k + self.c * ra * self.cos_ap;
        let im = self.c * ra * self.sin_ap;
        let q = re.hypot(im);
        let kk = (im / q) / q / PI;
        [
            -kk / r,
            kk,
            -r * kk,
            r * r * kk,
            (ra / r) * (mr2k / q) * (self.sin_ap / q) / PI,
        ]
    }

    /// `W_d(r)` for `r > 0` (one kernel; the rule uses [`Shape::weights_all`]).
    #[cfg(test)]
    pub(crate) fn weight(&self, kernel: Kernel, r: f64) -> f64 {
        let ra = r.powf(self.alpha);
        let mr2k = self.m * r * r + self.k;
        let re = mr2k + self.c * ra * self.cos_ap;
        let im = self.c * ra * self.sin_ap;
        let q = re.hypot(im);
        match kernel.int_exponent() {
            Some(d) => {
                let kk = (im / q) / q / PI;
                match d {
                    -1 => -kk / r,
                    0 => kk,
                    1 => -r * kk,
                    _ => r * r * kk,
                }
            }
            None => r.powf(self.alpha - 1.0) * (mr2k / q) * (self.sin_ap / q) / PI,
        }
    }
}

/// The terms `(b, a)` of the small-`r` expansion `W_d(r) = Σ b r^a` with `a + 1 < limit`
/// (for k = 0 and d = −1 the first has `a + 1 = −α < 0`: its cut integral diverges and the
/// subtraction supplies the analytic continuation, which is what the Hankel contour gives).
///
/// k > 0: `1/Q = Σ_{j,n} (−1)^{j+n} C(j+n, j) c^j m^n k^{−j−n−1} r^{αj+2n} e^{iαπj}`, so
/// `b = −(−1)^{j+n} C(j+n,j) c^j m^n k^{−j−n−1} sin(π(d+αj))/π`, `a = d + αj + 2n`.
/// k = 0: `b = (−m/c)^n sin(π(α(n+1) − d))/(π c)`, `a = d − α + n(2−α)`.
///
/// Each term is `(b, a, b̂)` with `b = b̂ sin(πa)`: the closed forms use
/// `b Γ(a + l + 1) = (−1)^{l+1} π b̂ / Γ(−a − l)` (entire in `a`), so a term with an integer
/// exponent, `b = 0` but `Γ` at a pole, gives its residue (a pole of `s^d/P` at `s = 0`, e.g.
/// `−m/c² · s^{−1}` for `k = 0`, `α = 3/2`).
pub(crate) fn expansion_terms(s: &Shape, d: f64, limit: f64) -> Vec<(f64, f64, f64)> {
    let mut out = Vec::new();
    if s.k > 0.0 {
        for j in 0..400u32 {
            let a0 = d + s.alpha * f64::from(j);
            if a0 + 1.0 >= limit {
                break;
            }
            let sn = sin_cos_pi(d + s.alpha * f64::from(j)).0;
            // integer d with j = 0 (a polynomial: no cut, no pole at 0) and c = 0 with j > 0
            if (d.fract() == 0.0 && j == 0) || (s.c == 0.0 && j > 0) {
                continue;
            }
            let mut n = 0u32;
            while a0 + 2.0 * f64::from(n) + 1.0 < limit {
                let binom = binomial(j + n, j);
                let sign = if (j + n) % 2 == 0 { 1.0 } else { -1.0 };
                let bhat = -sign * binom * s.c.powi(j as i32) * s.m.powi(n as i32)
                    / s.k.powi((j + n + 1) as i32)
                    / PI;
                out.push((bhat * sn, a0 + 2.0 * f64::from(n), bhat));
                n += 1;
            }
        }
    } else {
        for n in 0..400u32 {
            let a = d - s.alpha + f64::from(n) * (2.0 - s.alpha);
            if a + 1.0 >= limit {
                break;
            }
            // d = α − 1 (H), n = 0: sin(π) = 0, the pole 1/(c s) instead
            if n == 0 && d.fract() != 0.0 {
                continue;
            }
            // sin(π(α(n+1) − d)) = sin(π(2n − a)) = −sin(πa)
            let bhat = -(-s.m / s.c).powi(n as i32) / (PI * s.c);
            let b = (-s.m / s.c).powi(n as i32) * sin_cos_pi(s.alpha * f64::from(n + 1) - d).0
                / (PI * s.c);
            out.push((b, a, bhat));
        }
    }
    out
}

/// `1/Γ(x)`, 0 at the poles `x = 0, −1, −2, …`.
fn rgamma(x: f64, gamma: &dyn Fn(f64) -> f64) -> f64 {
    if x <= 0.0 && x.fract() == 0.0 {
        0.0
    } else {
        1.0 / gamma(x)
    }
}

fn binomial(n: u32, k: u32) -> f64 {
    let mut b = 1.0;
    for i in 0..k {
        b = b * f64::from(n - i) / f64::from(i + 1);
    }
    b
}

/// Scale `σ` of the damping factor `e^{−σr}` of the subtracted terms: `1/r_s`, where the
/// small-`r` expansion parameter reaches ½.
pub(crate) fn subtraction_sigma(s: &Shape) -> f64 {
    let rs = if s.k > 0.0 {
        let g = |x: f64| (s.c / s.k) * (s.alpha * x).exp() + (s.m / s.k) * (2.0 * x).exp() - 0.5;
        let (mut lo, mut hi) = (-1.0f64, 1.0f64);
        while g(lo) > 0.0 && lo > -1400.0 {
            lo *= 2.0;
        }
        while g(hi) < 0.0 && hi < 1400.0 {
            hi *= 2.0;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if g(mid) > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        (0.5 * (lo + hi)).exp()
    } else {
        (0.5 * s.c / s.m).powf(1.0 / (2.0 - s.alpha))
    };
    1.0 / rs
}

/// Half-width, in `u = ln r`, of the strip around the real axis where the cut integrand
/// `e^{−rt} W_d(e^u) e^u` is analytic: `e^{−rt}` stays bounded for `|Im u| < π/2`, and `W_d`
/// has poles at the zeros of `Q(e^u) = P(e^{u+iπ})`, i.e. at `Im u = −(π − arg s)` for the
/// principal-sheet zeros `s` and `Im u = arg s − π` for those of the next sheet.
pub(crate) fn strip(z: &crate::roots::Zeros) -> f64 {
    let mut strip = PI / 2.0;
    for zz in &z.principal {
        strip = strip.min(PI - zz.im);
    }
    for zz in &z.next_sheet {
        strip = strip.min(zz.im - PI);
    }
    strip
}

/// Step `h` of the trapezoid rule in `u = ln r` whose discretisation error is below
/// `10^{−digits}` of the integrand's scale, for an integrand analytic in `|Im u| < strip`.
///
/// The error of the rule is `≈ e^{−2πy/h} (1/cos y)⁴ M` for the contour at `Im u = ±y`
/// (`y = min(0.8 strip, 1.1)`, where `e^{−rt}` is still bounded by `e^{−rt cos y}`), with
/// `M ≲ strip^{−2}` near a zero close to the cut; `h` solves that error `= 10^{−digits}`.
/// Shared by the cut rule of [`crate::Green`] and by [`crate::ExpSum`].
pub(crate) fn lattice_step(strip: f64, digits: f64) -> f64 {
    let y = (0.8 * strip).min(1.1);
    2.0 * PI * y
        / (digits * std::f64::consts::LN_10 - 4.0 * y.cos().ln() - 2.0 * strip.min(1.0).ln())
}

/// Precomputed data of one kernel's cut integral.
#[derive(Debug, Clone)]
pub(crate) struct KernelCut {
    /// `h r_i (W(r_i) − S̃(r_i))`.
    w: Vec<f64>,
    /// `prefix[i][q] = Σ_{i' < i} w_{i'} r_{i'}^q / q!`.
    prefix: Vec<[f64; TAYLOR_TERMS]>,
    /// `(b Γ(a+1), a + 1)` of the subtracted terms.
    closed: Vec<(f64, f64)>,
    sigma: f64,
}

/// The trapezoid rule in `u = ln r` shared by all kernels.
#[derive(Debug, Clone)]
pub(crate) struct CutRule {
    u_lo: f64,
    h: f64,
    r: Vec<f64>,
    kernels: Vec<Option<KernelCut>>,
    /// Largest `t` covered.
    pub t_max: f64,
}

impl CutRule {
    /// Builds the rule for `t ≥ t_min`. `scale` is a typical `|s|` (the zero's modulus),
    /// `strip` the distance in `u` of the nearest singularity of the integrand from the real
    /// axis; `gamma` evaluates Γ accurately.
    pub(crate) fn new(
        s: &Shape,
        t_min: f64,
        scale: f64,
        strip: f64,
        kernels: &[Kernel],
        gamma: &dyn Fn(f64) -> f64,
    ) -> CutRule {
        let (h, u_lo, u_hi) = Self::grid(s, t_min, scale, strip);
        let sigma = subtraction_sigma(s);
        let r_lo = u_lo.exp();
        let n = ((u_hi - u_lo) / h).ceil() as usize + 1;
        let r: Vec<f64> = (0..n).map(|i| (u_lo + i as f64 * h).exp()).collect();
        let wall: Vec<[f64; 5]> = r
            .iter()
            .map(|&ri| {
                if s.cancels_at(ri) {
                    s.weights_all_mp(ri)
                } else {
                    s.weights_all(ri)
                }
            })
            .collect();
        let mut q_min = SUBTRACT_BELOW;
        let mut kc = vec![None, None, None, None, None];
        for &kern in kernels {
            let d = kern.exponent(s.alpha);
            let terms = expansion_terms(s, d, SUBTRACT_BELOW);
            if let Some(&(_, a0, _)) = terms.first() {
                q_min = q_min.min(a0 + f64::from(SUB_ORDER) + 2.0);
            }
            // k = 0, d = −1: W ~ r^{−1−α}, and W − S̃ would cancel catastrophically at small r;
            // there the remainder is summed from the (fast converging) expansion instead
            let series_below =
                if s.k == 0.0 && terms.first().is_some_and(|&(_, a, _)| a + 1.0 < 0.0) {
                    1e-2 / sigma
                } else {
                    0.0
                };
            let full = if series_below > 0.0 {
                let a0 = terms.first().map_or(0.0, |t| t.1);
                expansion_terms(s, d, a0 + 1.0 + 12.0 * (2.0 - s.alpha))
            } else {
                Vec::new()
            };
            let w: Vec<f64> = r
                .iter()
                .zip(&wall)
                .map(|(&ri, wa)| {
                    let rem = if ri < series_below {
                        let x = sigma * ri;
                        full.iter()
                            .enumerate()
                            .map(|(i, &(b, a, _))| {
                                let f = if i < terms.len() {
                                    one_minus_damp(x)
                                } else {
                                    1.0
                                };
                                b * ri.powf(a) * f
                            })
                            .sum::<f64>()
                    } else {
                        let sub: f64 = terms.iter().map(|&(b, a, _)| b * ri.powf(a)).sum::<f64>()
                            * damp(sigma * ri);
                        wa[kern.index()] - sub
                    };
                    h * ri * rem
                })
                .collect();
            let mut prefix = Vec::with_capacity(n + 1);
            let mut acc = [0.0; TAYLOR_TERMS];
            prefix.push(acc);
            for (wi, &ri) in w.iter().zip(&r) {
                let mut pw = *wi;
                for (q, a) in acc.iter_mut().enumerate() {
                    *a += pw;
                    pw *= ri / (q as f64 + 1.0);
                }
                prefix.push(acc);
            }
            // ∫ e^{−rt} b r^a e^{−σr} (σr)^l/l! dr = b σ^l/l! Γ(a+l+1) (t+σ)^{−a−l−1}
            let mut closed = Vec::new();
            for &(_, a, bhat) in &terms {
                // b Γ(a1) = (−1)^{l+1} π b̂ / Γ(1 − a1), a1 = a + l + 1
                let mut coef = -PI * bhat;
                for l in 0..=SUB_ORDER {
                    if l > 0 {
                        coef *= -sigma / f64::from(l);
                    }
                    let a1 = a + f64::from(l) + 1.0;
                    closed.push((coef * rgamma(1.0 - a1, gamma), a1));
                }
            }
            kc[kern.index()] = Some(KernelCut {
                w,
                prefix,
                closed,
                sigma,
            });
        }
        // truncation below r_lo: (r_lo t)^q ≤ 1e-19
        let t_max = (1e-19f64).powf(1.0 / q_min.max(0.5)) / r_lo;
        CutRule {
            u_lo,
            h,
            r,
            kernels: kc,
            t_max,
        }
    }

    /// Number of nodes [`CutRule::new`] would use.
    pub(crate) fn node_count(s: &Shape, t_min: f64, scale: f64, strip: f64) -> usize {
        let (h, u_lo, u_hi) = Self::grid(s, t_min, scale, strip);
        ((u_hi - u_lo) / h).ceil().min(1e18) as usize + 1
    }

    fn grid(s: &Shape, t_min: f64, scale: f64, strip: f64) -> (f64, f64, f64) {
        let h = lattice_step(strip, 19.0);
        let sigma = subtraction_sigma(s);
        // reach well below the scale where the subtracted terms are switched off
        let r_lo = 1e-30 * scale.min(1.0 / sigma);
        let u_hi = (EXP_CUTOFF / t_min).ln() + h;
        (h, r_lo.ln(), u_hi)
    }

    /// The cut integral of `kernel` at `t` (`t_min ≤ t ≤ t_max`, checked by the caller) and
    /// the sum of the absolute values of its terms (the scale of its rounding error).
    pub(crate) fn eval(&self, kernel: Kernel, t: f64) -> (f64, f64) {
        let Some(kc) = &self.kernels[kernel.index()] else {
            return (f64::NAN, f64::NAN);
        };
        let n = self.r.len();
        let idx = |x: f64| -> usize {
            let v = ((x - self.u_lo) / self.h).ceil();
            if v <= 0.0 {
                0
            } else if v >= n as f64 {
                n
            } else {
                v as usize
            }
        };
        let lt = t.ln();
        let ia = idx(TAYLOR_EPS.ln() - lt);
        let ib = idx(EXP_CUTOFF.ln() - lt);
        // Taylor part: Σ_q (−t)^q prefix_q
        let pre = &kc.prefix[ia];
        let mut tay = 0.0;
        let mut tq = 1.0;
        for v in pre {
            tay += tq * v;
            tq *= -t;
        }
        let mut sum = 0.0;
        let mut abs = 0.0;
        for (w, r) in kc.w[ia..ib].iter().zip(&self.r[ia..ib]) {
            let x = w * exp_neg(r * t);
            sum += x;
            abs += x.abs();
        }
        let mut closed = 0.0;
        for &(bg, a1) in &kc.closed {
            let x = bg * (t + kc.sigma).powf(-a1);
            closed += x;
            abs += x.abs();
        }
        (tay + sum + closed, abs + tay.abs())
    }
}

/// `e^{−x}` for `0 ≤ x ≤ 700`, branch-free so that loops over it vectorise: `x = n ln 2 + f`,
/// `|f| ≤ ln2/2`, degree-13 Taylor polynomial for `e^{−f}` (truncation < 4e-18), times `2^{−n}`.
/// Within 1 ulp of `f64::exp` (checked in the unit tests).
#[inline]
pub(crate) fn exp_neg(x: f64) -> f64 {
    const SHIFT: f64 = 6755399441055744.0; // 1.5·2^52: adding it rounds to an integer
    const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
    const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
    let y = -x;
    let shifted = y * std::f64::consts::LOG2_E + SHIFT;
    let kf = shifted - SHIFT;
    let f = (y - kf * LN2_HI) - kf * LN2_LO;
    let mut p: f64 = 1.0 / 6227020800.0;
    for c in [
        1.0 / 479001600.0,
        1.0 / 39916800.0,
        1.0 / 3628800.0,
        1.0 / 362880.0,
        1.0 / 40320.0,
        1.0 / 5040.0,
        1.0 / 720.0,
        1.0 / 120.0,
        1.0 / 24.0,
        1.0 / 6.0,
        0.5,
        1.0,
        1.0,
    ] {
        p = p * f + c;
    }
    // the integer n sits in the low mantissa bits of `shifted`
    let n_bits = shifted.to_bits().wrapping_sub(SHIFT.to_bits());
    let scale = f64::from_bits(n_bits.wrapping_add(1023) << 52);
    p * scale
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exp_neg_is_within_an_ulp() {
        let mut worst = 0.0f64;
        for i in 0..200_000 {
            let x = f64::from(i) * 0.00035;
            let a = exp_neg(x);
            let b = (-x).exp();
            worst = worst.max(((a - b) / b).abs());
        }
        assert!(worst <= 2.3e-16, "{worst:e}");
    }

    #[test]
    fn all_weights_match_single() {
        let s = Shape::new(1.0, 20.0, 400.0, 0.785);
        for r in [1e-20, 1e-3, 0.5, 21.0, 1e4] {
            let all = s.weights_all(r);
            for k in Kernel::ALL {
                let one = s.weight(k, r);
                assert!(
                    (all[k.index()] - one).abs() <= 1e-15 * one.abs(),
                    "{r} {k:?}"
                );
            }
        }
    }
}

/// The branch-cut density of `G`, `K(r) = c r^α sin(απ) / |m r² + c r^α e^{iαπ} + k|²`, so that
/// the cut contributes `(1/π) ∫_0^∞ e^{−rt} K(r) dr` to `G(t)` (negative for `1 < α < 2`, zero
/// at `α = 1`). `sin(απ)`, `cos(απ)` are correctly rounded once; for `k = 0` the factor
/// `r^{2α}` is divided out of `|Q|²` (no underflow at tiny `r`).
///
/// # Examples
/// ```
/// use fracosc_green::{CutDensity, Oscillator};
/// let p = Oscillator::new(1.0, 1.0, 1.0, 1.5)?;
/// let k = CutDensity::new(&p);
/// assert!(k.at(1.0) < 0.0);
/// assert_eq!(CutDensity::new(&Oscillator::new(1.0, 1.0, 1.0, 1.0)?).at(2.0), 0.0);
/// # Ok::<(), fracosc_green::Error>(())
/// ```
#[derive(Debug, Clone, Copy)]
pub struct CutDensity {
    shape: Shape,
}

impl CutDensity {
    /// Precomputes `sin(απ)` and `cos(απ)`.
    pub fn new(p: &crate::Oscillator) -> CutDensity {
        CutDensity {
            shape: Shape::new(p.m(), p.c(), p.k(), p.alpha()),
        }
    }

    /// `sin(απ)`, correctly rounded.
    pub fn sin_alpha_pi(&self) -> f64 {
        self.shape.sin_ap
    }

    /// `K(r)` for `r > 0`.
    ///
    /// # Accuracy
    /// A few ulps where `Re Q(r)` does not cancel (the rules built on it recompute the nodes
    /// where it does).
    pub fn at(&self, r: f64) -> f64 {
        let s = &self.shape;
        let ra = r.powf(s.alpha);
        if s.k > 0.0 {
            let re = s.m * r * r + s.c * ra * s.cos_ap + s.k;
            let im = s.c * ra * s.sin_ap;
            s.c * ra * s.sin_ap / (re * re + im * im)
        } else {
            let x = s.m * r.powf(2.0 - s.alpha);
            let re = x + s.c * s.cos_ap;
            let im = s.c * s.sin_ap;
            s.c * s.sin_ap / (ra * (re * re + im * im))
        }
    }
}
