//! proptest identities of the Mittag-Leffler family, both paths.

use crate::allowance;
use crate::common::*;
use fracosc_special::{ml, ml_deriv, mp, prabhakar, rgamma};
use num_complex::Complex64;
use proptest::prelude::*;
use rug::{Complex, Float};

const EPS: f64 = f64::EPSILON;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn e11_is_exp(re in -40.0f64..40.0, im in -40.0f64..40.0) {
        let z = Complex64::new(re, im);
        let Some(e) = repr(ml(1.0, 1.0, z)) else { return Ok(()); };
        let want = z.exp();
        // conditioning of exp: κ = |z|
        let tol = 10.0 * EPS * z.norm().max(1.0) * want.norm();
        prop_assert!((e - want).norm() <= tol, "z={z} got {e} want {want}");
    }

    #[test]
    fn e21_of_minus_square_is_cos(x in -25.0f64..25.0) {
        let Some(e) = repr(ml(2.0, 1.0, Complex64::new(-x * x, 0.0))) else { return Ok(()); };
        // E_{2,1}(−x²) = cos x; the argument −x² carries the error x·|sin x|·ε
        let tol = 20.0 * EPS * (1.0 + x * x);
        prop_assert!((e.re - x.cos()).abs() <= tol, "x={x} got {} want {}", e.re, x.cos());
    }

    #[test]
    fn e_half_is_exp_square_erfc(x in -6.0f64..4.0) {
        // E_{1/2,1}(x) = exp(x²) erfc(−x), computed with MPFR.
        let xf = Float::with_val(P, x);
        let want = Float::with_val(P, xf.square_ref()).exp() * Float::with_val(P, -&xf).erfc();
        let Some(e) = repr(ml(0.5, 1.0, Complex64::new(x, 0.0))) else { return Ok(()); };
        let w = want.to_f64();
        let kappa = (2.0 * x * x).max(1.0) + 1.0;
        prop_assert!((e.re - w).abs() <= allowance::ML_P99 * kappa * EPS * w.abs(), "x={x} got {} want {w}", e.re);
        let m = mp::ml(&Float::with_val(8, 0.5), &Float::with_val(8, 1), None, 0,
            &Complex::with_val(64, (x, 0)), 30).expect("mp");
        let d = Float::with_val(P, m.value.real() - &want).abs() / want.abs();
        prop_assert!(d.to_f64() <= 1e-29, "mp x={x} rel {d}");
    }

    #[test]
    fn recurrence_in_beta(a in 0.25f64..1.75, b in 0.3f64..2.5, r in 0.0f64..30.0, t in -3.1f64..3.1) {
        // E_{α,β}(z) = 1/Γ(β) + z E_{α,α+β}(z)
        let z = Complex64::from_polar(r, t);
        let Some(lhs) = repr(ml(a, b, z)) else { return Ok(()); };
        let Some(e2) = repr(ml(a, a + b, z)) else { return Ok(()); };
        let g = rgamma(b).expect("finite");
        let rhs = g + z * e2;
        let scale = lhs.norm() + g.abs() + (z * e2).norm();
        if scale.is_finite() {
            prop_assert!((lhs - rhs).norm() <= 200.0 * EPS * scale * (1.0 + r),
                "a={a} b={b} z={z} {lhs} vs {rhs}");
        }
    }

    #[test]
    fn first_derivative_relation(a in 0.25f64..1.75, b in 1.2f64..2.5, r in 0.5f64..30.0, t in -3.1f64..3.1) {
        // E'_{α,β}(z) = (E_{α,β−1}(z) − (β−1) E_{α,β}(z)) / (α z)
        let z = Complex64::from_polar(r, t);
        let Some(d) = repr(ml_deriv(a, b, 1, z)) else { return Ok(()); };
        let Some(e1) = repr(ml(a, b - 1.0, z)) else { return Ok(()); };
        let Some(e0) = repr(ml(a, b, z)) else { return Ok(()); };
        let rhs = (e1 - e0 * (b - 1.0)) / (z * a);
        let scale = (e1.norm() + (b - 1.0) * e0.norm()) / (a * r) + d.norm();
        if scale.is_finite() {
            prop_assert!((d - rhs).norm() <= 400.0 * EPS * scale * (1.0 + r),
                "a={a} b={b} z={z} {d} vs {rhs}");
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn prabhakar_f64_against_mp(a in 0.25f64..1.75, b in 0.3f64..2.5, g in 0.3f64..3.0,
                                r in 0.0f64..60.0, t in -3.1f64..3.1) {
        let z = Complex64::from_polar(r, t);
        let Some(f) = repr(prabhakar(a, b, g, z)) else { return Ok(()); };
        let (fa, fb, fg) = (Float::with_val(53, a), Float::with_val(53, b), Float::with_val(53, g));
        let zc = Complex::with_val(53, (z.re, z.im));
        let e = mp::ml(&fa, &fb, Some(&fg), 0, &zc, 20).expect("mp").value;
        let de = mp::ml(&fa, &fb, Some(&fg), 1, &zc, 17).expect("mp").value;
        let k = kappa(&Complex::with_val(P, &zc), &Complex::with_val(P, &e), &Complex::with_val(P, &de));
        let en = Float::with_val(P, e.abs_ref()).to_f64();
        if en.is_finite() && en > 1e-300 {
            let err = abs_err64(f, &Complex::with_val(P, &e));
            prop_assert!(err <= allowance::ML_MAX * k * EPS * en,
                "a={a} b={b} g={g} z={z}: {f} vs {e}: ratio {}", err / (k * EPS * en));
        }
    }
}
