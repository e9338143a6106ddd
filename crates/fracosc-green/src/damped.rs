//! `α = 1` exactly: the classical damped oscillator `m y'' + c y' + k y = f`, in closed form
//! (no branch cut: `sin(απ) = 0`), over-, under- and critically damped through one formula.
//!
//! With `γ = c/(2m)`, `q = γ² − k/m` and `x = q t²`,
//! `E·C = e^{−γt} cosh(√x)` and `E·S = e^{−γt} t sinh(√x)/√x` (`cos`, `sin` for `x < 0`):
//! `G = E·S/m`, `G' = (E·C − γ E·S)/m`, `G'' = ((γ² + q) E·S − 2γ E·C)/m`,
//! `k ∫_0^t G = 1 − E·C − γ E·S`, and `H = L⁻¹[s^{α−1}/P] = G`. For `|x| ≤ 1` the two
//! functions are summed as power series in `x` (no cancellation at critical damping); for
//! `x > 1` they are written with the two decay rates `γ ∓ μ`, `μ = √q` (the slow one as
//! `(k/m)/(γ + μ)`); for `x < −1` with the phase `ω t`, `ω = √(−q)` a double-double reduced
//! modulo 2π.

use crate::pole::{Dd, Pole};
use crate::{Error, Kernel};
use rug::Float;

/// Precomputed constants of the damped oscillator (f64).
#[derive(Debug, Clone)]
pub(crate) struct Damped {
    m: f64,
    k: f64,
    gamma: f64,
    /// `q = γ² − k/m` (rounded from 128 bits).
    q: f64,
    /// `μ = √q` for `q > 0`.
    mu: f64,
    /// The slow decay rate `γ − μ = (k/m)/(γ + μ)` (`q > 0`).
    slow: f64,
    /// `−γ + iω` as double-doubles (`q < 0`; `ω = 0` otherwise).
    pole: Pole,
}

impl Damped {
    pub(crate) fn new(m: f64, c: f64, k: f64) -> Damped {
        let prec = 128;
        let f = |x: f64| Float::with_val(prec, x);
        let gamma = Float::with_val(prec, f(c) / f(2.0 * m));
        let q = Float::with_val(prec, gamma.square_ref()) - f(k) / f(m);
        let split = |x: &Float| {
            let hi = x.to_f64();
            let lo = Float::with_val(prec, x - hi).to_f64();
            Dd { hi, lo }
        };
        let omega = if q < 0 {
            Float::with_val(prec, (-q.clone()).sqrt_ref())
        } else {
            f(0.0)
        };
        let mu = if q > 0 {
            Float::with_val(prec, q.sqrt_ref())
        } else {
            f(0.0)
        };
        let slow = Float::with_val(prec, f(k) / f(m)) / Float::with_val(prec, &gamma + &mu);
        Damped {
            m,
            k,
            gamma: gamma.to_f64(),
            q: q.to_f64(),
            mu: mu.to_f64(),
            slow: if q >= 0 && !(gamma.is_zero() && mu.is_zero()) {
                slow.to_f64()
            } else {
                0.0
            },
            pole: Pole {
                re: split(&Float::with_val(prec, -&gamma)),
                im: split(&omega),
            },
        }
    }

    /// `(γ, q, μ)`: `γ = c/(2m)`, `q = γ² − k/m` rounded from 128 bits (its sign is exact for
    /// the f64 inputs up to that rounding) and `μ = √q` for `q > 0` (0 otherwise).
    pub(crate) fn gamma_q_mu(&self) -> (f64, f64, f64) {
        (self.gamma, self.q, self.mu)
    }

    /// The phase `ω t` (0 unless underdamped).
    pub(crate) fn phase(&self, t: f64) -> f64 {
        self.pole.im.hi * t
    }

    /// The zero `−γ + iω` in the upper half-plane when underdamped.
    pub(crate) fn zeros(&self) -> Vec<num_complex::Complex64> {
        if self.q < 0.0 {
            vec![self.pole.value()]
        } else {
            Vec::new()
        }
    }

    /// `kernel` at `t > 0` and the sum of the absolute values of its parts (the scale of its
    /// rounding error).
    pub(crate) fn eval(&self, t: f64, kernel: Kernel) -> (f64, f64) {
        let (m, k, g) = (self.m, self.k, self.gamma);
        let x = self.q * t * t;
        // (E·C, E·S) and ∫G with the sum of its parts' magnitudes
        let (ec, es, int) = if x >= 0.0 {
            // two real rates: slow = γ − μ, fast = γ + μ = slow + 2μ
            let e1 = (-self.slow * t).exp();
            let e2 = (-(g + self.mu) * t).exp();
            let ec = 0.5 * (e1 + e2);
            let es = if self.mu > 0.0 {
                -e1 * (-2.0 * self.mu * t).exp_m1() / (2.0 * self.mu)
            } else {
                t * e1
            };
            // ∫G = (f1 − E·S) / (m (γ + μ)), f1 = (1 − e^{−slow t})/slow
            let f1 = if self.slow > 0.0 {
                -(-self.slow * t).exp_m1() / self.slow
            } else {
                t
            };
            let den = m * (g + self.mu);
            (ec, es, ((f1 - es) / den, (f1.abs() + es.abs()) / den))
        } else {
            let (cs, sn) = if x >= -1.0 {
                let (mut cs, mut sn) = (0.0, 0.0);
                let (mut tc, mut ts) = (1.0f64, 1.0f64);
                for n in 0..40 {
                    cs += tc;
                    sn += ts;
                    let nf = f64::from(n);
                    tc *= x / ((2.0 * nf + 1.0) * (2.0 * nf + 2.0));
                    ts *= x / ((2.0 * nf + 2.0) * (2.0 * nf + 3.0));
                    if tc.abs() < 1e-18 * cs.abs() && ts.abs() < 1e-18 * sn.abs() {
                        break;
                    }
                }
                (cs, t * sn)
            } else {
                let ((sn, cs), _) = self.pole.sin_cos_phase(t);
                (cs, sn / self.pole.im.hi)
            };
            let e = exp_dd(self.pole.re, t);
            let (ec, es) = (e * cs, e * sn);
            // k > 0 here (q < 0)
            let int = (1.0 - ec - g * es) / k;
            (ec, es, (int, (1.0 + ec.abs() + (g * es).abs()) / k))
        };
        match kernel {
            Kernel::G | Kernel::CaputoH => (es / m, es.abs() / m),
            Kernel::DG => ((ec - g * es) / m, (ec.abs() + (g * es).abs()) / m),
            Kernel::D2G => {
                let a = (g * g + self.q) * es;
                let b = 2.0 * g * ec;
                ((a - b) / m, (a.abs() + b.abs()) / m)
            }
            Kernel::IntegralG => int,
        }
    }
}

/// `e^{σ t}` for a double-double `σ`.
fn exp_dd(s: Dd, t: f64) -> f64 {
    let hi = s.hi * t;
    let lo = s.hi.mul_add(t, -hi) + s.lo * t;
    hi.exp() * (1.0 + lo)
}

/// The same closed form at `prec` bits: `(value, Σ|parts|)`.
fn eval_mp(m: &Float, c: &Float, k: &Float, t: &Float, kernel: Kernel, prec: u32) -> (Float, f64) {
    let f = |x: &Float| Float::with_val(prec, x);
    let (m, c, k, t) = (f(m), f(c), f(k), f(t));
    let g = Float::with_val(prec, &c / Float::with_val(prec, &m * 2u32));
    let q = Float::with_val(prec, g.square_ref()) - Float::with_val(prec, &k / &m);
    let t2 = Float::with_val(prec, t.square_ref());
    let x = Float::with_val(prec, &q * &t2);
    let e = (-Float::with_val(prec, &g * &t)).exp();
    // C(x) = Σ x^n/(2n)!, S(x) = Σ x^n/(2n+1)! (entire; closed forms for |x| > 1)
    let (cs, sn) = if x.clone().abs() <= 1 {
        let mut cs = Float::with_val(prec, 0u32);
        let mut sn = Float::with_val(prec, 0u32);
        let mut tc = Float::with_val(prec, 1u32);
        let mut ts = Float::with_val(prec, 1u32);
        let tiny = Float::with_val(prec, Float::i_exp(1, -(prec as i32) - 8));
        for n in 0u32..100_000 {
            cs += &tc;
            sn += &ts;
            tc *= &x;
            tc /= (2 * n + 1) * (2 * n + 2);
            ts *= &x;
            ts /= (2 * n + 2) * (2 * n + 3);
            if Float::with_val(prec, tc.abs_ref()) < tiny
                && Float::with_val(prec, ts.abs_ref()) < tiny
            {
                break;
            }
        }
        (cs, sn)
    } else if x > 0 {
        let r = Float::with_val(prec, x.sqrt_ref());
        let (sh, ch) = r.clone().sinh_cosh(Float::new(prec));
        (ch, sh / r)
    } else {
        let r = Float::with_val(prec, (-x.clone()).sqrt_ref());
        let (s, co) = r.clone().sin_cos(Float::new(prec));
        (co, s / r)
    };
    let ec = Float::with_val(prec, &e * &cs);
    let es = Float::with_val(prec, &e * &sn) * &t;
    let abs = |v: &Float| v.to_f64().abs();
    match kernel {
        Kernel::G | Kernel::CaputoH => {
            let a = abs(&es) / m.to_f64();
            (es / m, a)
        }
        Kernel::DG => {
            let ges = Float::with_val(prec, &g * &es);
            let a = (abs(&ec) + abs(&ges)) / m.to_f64();
            ((ec - ges) / m, a)
        }
        Kernel::D2G => {
            let a1 = (Float::with_val(prec, g.square_ref()) + &q) * &es;
            let b1 = Float::with_val(prec, &g * &ec) * 2u32;
            let s = (abs(&a1) + abs(&b1)) / m.to_f64();
            ((a1 - b1) / m, s)
        }
        Kernel::IntegralG => {
            if k.is_zero() {
                // ∫G = (t − (1 − e^{−2γt})/(2γ))/c
                let two_g = Float::with_val(prec, &g * 2u32);
                let e2 = (-Float::with_val(prec, &two_g * &t)).exp();
                let frac = (Float::with_val(prec, 1u32) - e2) / &two_g;
                let a = (t.to_f64().abs() + frac.to_f64().abs()) / c.to_f64();
                ((t - frac) / c, a)
            } else {
                let ges = Float::with_val(prec, &g * &es);
                let a = (1.0 + abs(&ec) + abs(&ges)) / k.to_f64();
                ((Float::with_val(prec, 1u32) - ec - ges) / k, a)
            }
        }
    }
}

/// The closed form in arbitrary precision, verified: evaluated at two precisions whose
/// difference, with a rounding bound over the parts, must be within `10^{−digits−1}` relative.
///
/// # Errors
/// [`Error::PrecisionCap`] if the cancellation needs more than `max_bits`.
pub(crate) fn eval_verified(
    m: &Float,
    c: &Float,
    k: &Float,
    t: &Float,
    kernel: Kernel,
    digits: u32,
    max_bits: u64,
) -> Result<(Float, f64, u32), Error> {
    let tol = 10f64.powf(-f64::from(digits) - 1.0);
    let mut prec = u64::from(crate::mp::bits_for(f64::from(digits) + 2.0)) + 32;
    loop {
        if prec + 64 > max_bits {
            return Err(Error::PrecisionCap {
                needed: prec + 64,
                cap: max_bits,
            });
        }
        let (v1, a1) = eval_mp(m, c, k, t, kernel, prec as u32);
        let (v2, _) = eval_mp(m, c, k, t, kernel, prec as u32 + 64);
        let tot = v2.to_f64().abs();
        let diff = Float::with_val(64, &v1 - &v2).abs().to_f64();
        let round = a1 * 2f64.powf(-(prec as f64) + 8.0);
        if tot.is_finite() && diff.max(round) <= tol * tot {
            return Ok((
                v2,
                diff.max(round) / tot.max(f64::MIN_POSITIVE),
                prec as u32 + 64,
            ));
        }
        if tot == 0.0 && diff == 0.0 && a1 == 0.0 {
            return Ok((v2, 0.0, prec as u32 + 64));
        }
        // digits lost to cancellation, estimated from the parts
        let lost = if tot > 0.0 {
            (a1 / tot).log2().max(0.0)
        } else {
            64.0
        };
        prec = (prec + lost.ceil() as u64 + 32).max(2 * prec);
    }
}
