//! The residue term `2 Re[a e^{s t}]` of a principal-sheet zero `s` in f64, with `s` kept as a
//! double-double and `Im(s)·t` reduced modulo 2π in double-double, so the phase does not lose
//! `Im(s)·t·ε` at long `t` (nor `Re(s)·t·ε` in the amplitude).

use num_complex::Complex64;

/// 2π as a sum of three doubles (`TWO_PI_1 + TWO_PI_2 + TWO_PI_3`, 159 bits).
const TWO_PI_1: f64 = std::f64::consts::TAU;
const TWO_PI_2: f64 = 2.4492935982947064e-16;
const TWO_PI_3: f64 = -5.989_539_619_436_679e-33;

/// A double-double `hi + lo`, `|lo| ≤ ulp(hi)/2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Dd {
    pub hi: f64,
    pub lo: f64,
}

fn two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    Dd { hi: s, lo: e }
}

fn two_prod(a: f64, b: f64) -> Dd {
    let p = a * b;
    Dd {
        hi: p,
        lo: a.mul_add(b, -p),
    }
}

fn dd_add(x: Dd, y: Dd) -> Dd {
    let s = two_sum(x.hi, y.hi);
    let lo = s.lo + x.lo + y.lo;
    two_sum(s.hi, lo)
}

/// `x · t` for a double-double `x` and a double `t`.
fn dd_mul_f64(x: Dd, t: f64) -> Dd {
    let p = two_prod(x.hi, t);
    two_sum(p.hi, p.lo + x.lo * t)
}

/// `θ mod 2π` in `[−π, π]` (about), as a double-double, for `|θ| ≤ 2^60`.
fn reduce_two_pi(theta: Dd) -> Dd {
    let n = (theta.hi / TWO_PI_1).round();
    if n == 0.0 {
        return theta;
    }
    let mut x = dd_add(theta, neg(two_prod(n, TWO_PI_1)));
    x = dd_add(x, neg(two_prod(n, TWO_PI_2)));
    dd_add(
        x,
        Dd {
            hi: -n * TWO_PI_3,
            lo: 0.0,
        },
    )
}

fn neg(x: Dd) -> Dd {
    Dd {
        hi: -x.hi,
        lo: -x.lo,
    }
}

/// A zero `s = σ + iω` (double-double parts) with its residue factor `a = s^d/P'(s)` (f64).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Pole {
    pub re: Dd,
    pub im: Dd,
}

impl Pole {
    /// The zero as a plain complex number.
    pub(crate) fn value(&self) -> Complex64 {
        Complex64::new(self.re.hi, self.im.hi)
    }

    /// `(sin, cos)` of `Im(s)·t` and of half of it, from the phase reduced modulo 2π in
    /// double-double (for the classical oscillator, whose zero is `i√(k/m)`).
    pub(crate) fn sin_cos_phase(&self, t: f64) -> ((f64, f64), (f64, f64)) {
        let th = reduce_two_pi(dd_mul_f64(self.im, t));
        let (s, c) = th.hi.sin_cos();
        let (sh, ch) = (0.5 * th.hi).sin_cos();
        (
            (s + th.lo * c, c - th.lo * s),
            (sh + 0.5 * th.lo * ch, ch - 0.5 * th.lo * sh),
        )
    }

    /// `2 Re[a e^{s t}]`.
    pub(crate) fn term(&self, a: Complex64, t: f64) -> f64 {
        let e = dd_mul_f64(self.re, t);
        if e.hi < -745.0 {
            return 0.0;
        }
        let amp = e.hi.exp() * (1.0 + e.lo);
        let th = reduce_two_pi(dd_mul_f64(self.im, t));
        let (s, c) = th.hi.sin_cos();
        // sin/cos of hi + lo to first order in lo (|lo| ≤ 1e-16)
        let (s, c) = (s + th.lo * c, c - th.lo * s);
        2.0 * amp * (a.re * c - a.im * s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rug::Float;

    #[test]
    fn reduction_matches_mpfr() {
        for (hi, t) in [
            (21.476941232177146, 300.0),
            (1.0, 1e9),
            (0.999_999, 123_456.789),
            (3.3, 2.0),
        ] {
            let im = Dd { hi, lo: 0.0 };
            let th = reduce_two_pi(dd_mul_f64(im, t));
            let prec = 300;
            let exact = Float::with_val(prec, hi) * Float::with_val(prec, t);
            let two_pi = Float::with_val(prec, rug::float::Constant::Pi) * 2u32;
            let r = Float::with_val(prec, &exact / &two_pi).round();
            let red = exact - r * two_pi;
            let got = Float::with_val(prec, th.hi) + th.lo;
            let err = Float::with_val(prec, got - &red).abs().to_f64();
            assert!(err <= 1e-30 * (hi * t).max(1.0), "{hi} {t}: {err:e}");
        }
    }
}
