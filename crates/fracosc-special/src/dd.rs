//! Double-double arithmetic (an unevaluated sum hi + lo of two f64, about 106 bits) for the
//! one place the f64 Mittag-Leffler path needs more than f64: the exponent s = z^{1/α} of the
//! exponential terms e^s s^{γ−β}/α.
//!
//! Rounding s to f64 moves e^s by the relative amount ε·|s|, and |s| reaches 10⁶ for |z| ≤ 1000
//! and α = 1/2 (the "ill-conditioned" points where κ = |zE'/E| ≈ |s|/α is large). With s to
//! about 10⁻²⁵·|s| and e^s = e^{s_hi} e^{s_lo}, the f64 error of those terms is a few ε for
//! |s| up to about 10⁹. The functions here are the textbook ones (Dekker's and Knuth's
//! error-free transforms, Taylor series after range reduction, the terms below 10⁻¹¹ of the
//! result summed in f64), accurate to about 10⁻²⁶ rather than the full 10⁻³² of the format,
//! checked against MPFR in the tests.

/// hi + lo with |lo| ≤ ulp(hi)/2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Dd {
    pub(crate) hi: f64,
    pub(crate) lo: f64,
}

/// ln 2 as a double-double.
const LN2: Dd = Dd {
    hi: std::f64::consts::LN_2,
    lo: 2.319_046_813_846_299_6e-17,
};
/// π/2 as a double-double.
const PI_2: Dd = Dd {
    hi: std::f64::consts::FRAC_PI_2,
    lo: 6.123_233_995_736_766e-17,
};
/// 2π as a double-double.
const TWO_PI: Dd = Dd {
    hi: std::f64::consts::TAU,
    lo: 2.449_293_598_294_706_4e-16,
};

/// a + b = s + e exactly (Knuth).
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// a + b = s + e exactly when |a| ≥ |b| (Dekker).
fn fast_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

/// a·b = p + e exactly (with a fused multiply-add).
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

impl Dd {
    /// The double-double of one f64.
    pub(crate) fn from_f64(x: f64) -> Dd {
        Dd { hi: x, lo: 0.0 }
    }

    fn norm(hi: f64, lo: f64) -> Dd {
        let (hi, lo) = fast_two_sum(hi, lo);
        Dd { hi, lo }
    }

    /// self + b.
    pub(crate) fn add(self, b: Dd) -> Dd {
        let (s, e) = two_sum(self.hi, b.hi);
        let (t, f) = two_sum(self.lo, b.lo);
        let (s, e) = fast_two_sum(s, e + t);
        Dd::norm(s, e + f)
    }

    /// −self.
    pub(crate) fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }

    /// self − b.
    pub(crate) fn sub(self, b: Dd) -> Dd {
        self.add(b.neg())
    }

    /// self · b.
    pub(crate) fn mul(self, b: Dd) -> Dd {
        let (p, e) = two_prod(self.hi, b.hi);
        Dd::norm(p, e + (self.hi * b.lo + self.lo * b.hi))
    }

    /// self · b for an f64 b.
    pub(crate) fn mul_f64(self, b: f64) -> Dd {
        let (p, e) = two_prod(self.hi, b);
        Dd::norm(p, self.lo.mul_add(b, e))
    }

    /// self / b for an f64 b ≠ 0.
    pub(crate) fn div_f64(self, b: f64) -> Dd {
        let q = self.hi / b;
        let (p, e) = two_prod(q, b);
        Dd::norm(q, ((self.hi - p) - e + self.lo) / b)
    }
}

/// c₀ + c₁x + c₂x² + … in f64 (Horner).
fn horner(x: f64, c: &[f64]) -> f64 {
    c.iter().rev().fold(0.0, |acc, &ci| acc.mul_add(x, ci))
}

/// e^a − 1 and the power of two k with e^a = 2^k (1 + (e^a 2^{−k} − 1)) for |a| ≤ 700,
/// to about 1e-27 relative.
fn exp_parts(a: Dd) -> (Dd, i32) {
    let k = (a.hi / LN2.hi).round();
    // r = (a − k ln 2)/64, |r| ≤ 5.5e-3; then six squarings of 1 + m
    let r = a.sub(LN2.mul_f64(k)).mul_f64(1.0 / 64.0);
    let r2 = r.mul(r);
    let r3 = r2.mul(r);
    let r4 = r2.mul(r2);
    // m = e^r − 1 = r + r²/2 + r³/6 + r⁴/24 + (r⁵/5! + … + r⁹/9!, below 4e-14: in f64)
    let x = r.hi;
    let tail = x.powi(5)
        * horner(
            x,
            &[
                1.0 / 120.0,
                1.0 / 720.0,
                1.0 / 5_040.0,
                1.0 / 40_320.0,
                1.0 / 362_880.0,
            ],
        );
    let mut m = r
        .add(r2.mul_f64(0.5))
        .add(r3.div_f64(6.0))
        .add(r4.div_f64(24.0))
        .add(Dd::from_f64(tail));
    for _ in 0..6 {
        // (1 + m)² − 1 = m (2 + m)
        m = m.mul(m.add(Dd::from_f64(2.0)));
    }
    (m, k as i32)
}

/// e^a for |a| ≤ 700.
pub(crate) fn exp(a: Dd) -> Dd {
    let (m, k) = exp_parts(a);
    let e = m.add(Dd::from_f64(1.0));
    let s = 2f64.powi(k);
    Dd {
        hi: e.hi * s,
        lo: e.lo * s,
    }
}

/// (sin a, cos a − 1) for |a| ≤ 4, to about 1e-26 relative.
fn sin_cosm1(a: Dd) -> (Dd, Dd) {
    let n = (a.hi / PI_2.hi).round();
    // r = (a − nπ/2)/8, |r| ≤ 0.1
    let r = a.sub(PI_2.mul_f64(n)).mul_f64(0.125);
    let r2 = r.mul(r);
    let r3 = r2.mul(r);
    let r4 = r2.mul(r2);
    let r5 = r3.mul(r2);
    let r6 = r4.mul(r2);
    // the terms below 2e-11 in f64: sin from r⁷/7!, cos − 1 from r⁸/8! (to r¹⁷, r¹⁸)
    let x = r.hi;
    let x2 = x * x;
    let ts = x.powi(7)
        * horner(
            x2,
            &[
                -1.0 / 5_040.0,
                1.0 / 362_880.0,
                -1.0 / 39_916_800.0,
                1.0 / 6_227_020_800.0,
                -1.0 / 1_307_674_368_000.0,
                1.0 / 355_687_428_096_000.0,
            ],
        );
    let tc = x2.powi(4)
        * horner(
            x2,
            &[
                1.0 / 40_320.0,
                -1.0 / 3_628_800.0,
                1.0 / 479_001_600.0,
                -1.0 / 87_178_291_200.0,
                1.0 / 20_922_789_888_000.0,
                -1.0 / 6_402_373_705_728_000.0,
            ],
        );
    let mut s = r
        .sub(r3.div_f64(6.0))
        .add(r5.div_f64(120.0))
        .add(Dd::from_f64(ts));
    let mut c = r4
        .div_f64(24.0)
        .sub(r2.mul_f64(0.5))
        .sub(r6.div_f64(720.0))
        .add(Dd::from_f64(tc));
    for _ in 0..3 {
        // sin 2x = 2 sin x (1 + (cos x − 1)), cos 2x − 1 = −2 sin² x
        let s2 = s.mul(c.add(Dd::from_f64(1.0))).mul_f64(2.0);
        c = s.mul(s).mul_f64(-2.0);
        s = s2;
    }
    let one = Dd::from_f64(1.0);
    // rotate by n quarter turns
    match (n as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c.add(one), s.neg().sub(one)),
        2 => (s.neg(), c.neg().sub(Dd::from_f64(2.0))),
        _ => (c.add(one).neg(), s.sub(one)),
    }
}

/// (sin a, cos a) for |a| ≤ 4.
pub(crate) fn sin_cos(a: Dd) -> (Dd, Dd) {
    let (s, c) = sin_cosm1(a);
    (s, c.add(Dd::from_f64(1.0)))
}

/// ln x for a positive normal x (one Newton step from the f64 logarithm).
pub(crate) fn ln(x: Dd) -> Dd {
    let l0 = x.hi.ln();
    // ln x = l0 + ln(x e^{−l0}), x e^{−l0} = 1 + y with |y| ~ ε
    let y = x.mul(exp(Dd::from_f64(-l0))).sub(Dd::from_f64(1.0));
    Dd::from_f64(l0).add(y.sub(y.mul(y).mul_f64(0.5)))
}

/// atan2(y, x) for finite (y, x) ≠ (0, 0) (one Newton step from the f64 value).
pub(crate) fn atan2(y: f64, x: f64) -> Dd {
    let t0 = y.atan2(x);
    let (s, c) = sin_cos(Dd::from_f64(t0));
    // tan(θ − t0) = (y cos t0 − x sin t0)/(x cos t0 + y sin t0), |θ − t0| ~ ε
    let num = c.mul_f64(y).sub(s.mul_f64(x));
    let den = x.mul_add(c.hi, y * s.hi);
    Dd::from_f64(t0).add(Dd::from_f64(num.hi / den))
}

/// The root s = |z|^{1/α} e^{i(θ + 2πm)/α} of s^α = z as (Re s, Im s) in double-double,
/// for 1e-100 ≤ |z| ≤ 1e100 and |θ + 2πm|/α ≤ 4; `None` outside that range.
pub(crate) fn root(alpha: f64, re: f64, im: f64, m: i64) -> Option<(Dd, Dd)> {
    let a2 = re.mul_add(re, im * im);
    if !(1e-200..=1e200).contains(&a2) {
        return None;
    }
    let (p, e) = two_prod(re, re);
    let (q, f) = two_prod(im, im);
    let n2 = Dd { hi: p, lo: e }.add(Dd { hi: q, lo: f });
    let lr = ln(n2).mul_f64(0.5).div_f64(alpha);
    if lr.hi > 700.0 {
        return None;
    }
    let phi = atan2(im, re).add(TWO_PI.mul_f64(m as f64)).div_f64(alpha);
    if phi.hi.abs() > 4.0 {
        return None;
    }
    let r = exp(lr);
    let (s, c) = sin_cos(phi);
    Some((r.mul(c), r.mul(s)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rug::Float;

    const P: u32 = 200;

    fn big(x: Dd) -> Float {
        Float::with_val(P, x.hi) + Float::with_val(P, x.lo)
    }

    /// |got − want| / |want| (or the absolute error when want = 0).
    fn rel(got: Dd, want: &Float) -> f64 {
        let d = Float::with_val(P, &big(got) - want).abs();
        if *want == 0 {
            d.to_f64()
        } else {
            (d / Float::with_val(P, want.abs_ref())).to_f64()
        }
    }

    #[test]
    fn functions_match_mpfr_to_1e_25() {
        let mut worst = 0.0f64;
        for k in -40..=40 {
            let a = Dd::from_f64(0.173 * f64::from(k) + 1e-3);
            let x = big(a);
            worst = worst.max(rel(exp(a), &Float::with_val(P, x.exp_ref())));

            if a.hi.abs() <= 4.0 {
                let (s, c) = sin_cos(a);
                worst = worst.max(rel(s, &Float::with_val(P, x.sin_ref())));
                worst = worst.max(rel(c, &Float::with_val(P, x.cos_ref())));
            }
            let pos = Dd::from_f64(1.37f64.powi(k));
            worst = worst.max(rel(ln(pos), &Float::with_val(P, big(pos).ln_ref())));
            let (y, xx) = (
                (f64::from(k) * 0.61).sin() * 3.0,
                (f64::from(k) * 0.23).cos(),
            );
            let want = Float::with_val(P, Float::with_val(P, y).atan2_ref(&Float::with_val(P, xx)));
            worst = worst.max(rel(atan2(y, xx), &want));
        }
        assert!(worst < 1e-25, "worst relative error {worst:e}");
    }

    #[test]
    fn roots_match_mpfr() {
        let mut worst = 0.0f64;
        for (alpha, re, im, m) in [
            (0.5, 707.106_781_186_547_6, 707.106_781_186_547_4, 0),
            (0.9, 300.750_477_503_772_8, 97.719_753_792_427_38, 0),
            (1.5, 6.123_233_995_736_766e-14, 1000.0, 0),
            (1.5, -900.0, 3.0, -1),
            (0.7, 1e-3, -2.5e-4, 0),
        ] {
            let (sr, si) = root(alpha, re, im, m).expect("in range");
            let z = rug::Complex::with_val(P, (re, im));
            let l = Float::with_val(P, z.abs_ref()).ln() / alpha;
            let th = (Float::with_val(P, z.arg_ref())
                + Float::with_val(P, rug::float::Constant::Pi) * (2 * m))
                / alpha;
            let r = l.exp();
            let want_re = Float::with_val(P, &r * Float::with_val(P, th.cos_ref()));
            let want_im = Float::with_val(P, &r * Float::with_val(P, th.sin_ref()));
            // absolute error relative to |s|
            let n = Float::with_val(P, &r);
            for (g, w) in [(sr, want_re), (si, want_im)] {
                let d = Float::with_val(P, &big(g) - &w).abs() / &n;
                worst = worst.max(d.to_f64());
            }
        }
        assert!(worst < 1e-25, "worst {worst:e}");
    }
}
