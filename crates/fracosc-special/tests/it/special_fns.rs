//! Γ, 1/Γ and pFq in f64 against MPFR and closed forms; the arbitrary-precision paths'
//! agreement on their overlap; errors.

use crate::allowance;
use fracosc_special::{Error, Precision, gamma, hyp_pfq, ml, mp, prabhakar, rgamma};
use num_complex::Complex64;
use rug::{Complex, Float};

const EPS: f64 = f64::EPSILON;

#[test]
fn gamma_against_mpfr() {
    let mut worst = 0.0f64;
    let mut x = -29.9f64;
    while x < 170.0 {
        if x != x.floor() {
            let m = mp::gamma(&Float::with_val(53, x), 25).expect("not a pole");
            let g = gamma(x).expect("finite");
            let r = rgamma(x).expect("finite");
            let eg = ((Float::with_val(128, g) - &m) / &m).to_f64().abs() / EPS;
            let er = ((Float::with_val(128, r) * &m) - 1u32).to_f64().abs() / EPS;
            worst = worst.max(eg).max(er);
            assert!(
                eg <= allowance::GAMMA && er <= allowance::GAMMA,
                "x={x}: {eg} {er}"
            );
        }
        x += 0.0731;
    }
    eprintln!("gamma/rgamma worst relative error {worst:.2} eps");
    assert_eq!(rgamma(-4.0), Ok(0.0));
    assert!(gamma(171.7).expect("finite input").is_infinite());
}

#[test]
fn hypergeometric_closed_forms() {
    for &x in &[0.1f64, 1.0, 5.0, 20.0, 60.0] {
        for &s in &[1.0f64, -1.0] {
            let z = s * x;
            let v = hyp_pfq(&[1.0], &[2.0], z).expect("1F1");
            let want = z.exp_m1() / z;
            assert!(
                (v - want).abs() <= allowance::HYP * EPS * want.abs(),
                "1F1 z={z}: {v} {want}"
            );
        }
        // 0F1(; 3/2; −x²/4) = sin x / x
        let v = hyp_pfq(&[], &[1.5], -x * x / 4.0).expect("0F1");
        let want = x.sin() / x;
        assert!(
            (v - want).abs() <= allowance::HYP * EPS * (1.0 + 1.0 / x),
            "0F1 x={x}: {v} {want}"
        );
        // 1F2(1; 3/2, 2; −x²/4) = 2(1 − cos x)/x²
        let v = hyp_pfq(&[1.0], &[1.5, 2.0], -x * x / 4.0).expect("1F2");
        let want = 2.0 * (x / 2.0).sin().powi(2) * 2.0 / (x * x);
        assert!(
            (v - want).abs() <= allowance::HYP * EPS * want.abs().max(1.0 / (x * x)),
            "1F2 x={x}: {v} {want}"
        );
    }
}

#[test]
fn hypergeometric_f64_against_mp() {
    let cases: [(&[f64], &[f64], f64); 5] = [
        (&[0.5], &[1.5], -40.0),
        (&[1.0], &[1.25, 1.75], -300.0),
        (&[0.3, 1.0], &[1.2, 2.5, 3.0], -500.0),
        (&[0.3, 1.0], &[1.2, 2.5, 3.0], 50.0),
        (&[1.0, 2.0], &[3.0], 0.9),
    ];
    for (a, b, z) in cases {
        let f = hyp_pfq(a, b, z).expect("f64");
        let fl = |v: &[f64]| -> Vec<Float> { v.iter().map(|&x| Float::with_val(53, x)).collect() };
        let m = mp::hyp_pfq(&fl(a), &fl(b), &Float::with_val(53, z), 30).expect("mp");
        let rel = ((Float::with_val(128, f) - &m.value) / &m.value)
            .to_f64()
            .abs();
        eprintln!(
            "pFq {a:?} {b:?} {z}: f64 relative error {:.2} eps",
            rel / EPS
        );
        assert!(
            rel <= allowance::HYP * EPS,
            "{a:?} {b:?} {z}: {f} vs {} rel {rel:e}",
            m.value
        );
    }
    assert!(matches!(
        hyp_pfq(&[1.0, 1.0], &[1.0], 2.0),
        Err(Error::HypergeometricDiverges { .. })
    ));
    assert!(matches!(
        hyp_pfq(&[1.0], &[-2.0], 0.5),
        Err(Error::HypergeometricPole(_))
    ));
    // a terminating series is fine anywhere
    let p = hyp_pfq(&[-2.0, 1.0], &[], 3.0).expect("polynomial");
    assert!((p - (1.0 - 6.0 + 18.0)).abs() < 1e-12);
}

#[test]
fn precision_cap_is_an_error() {
    let one = Float::with_val(53, 1);
    let two = Float::with_val(53, 2);
    let z = Float::with_val(53, -1e6);
    let r = mp::hyp_pfq(&[one], &[two], &z, 30);
    assert!(matches!(r, Err(Error::PrecisionCap { .. })), "{r:?}");
}

#[test]
fn mp_series_and_asymptotic_agree_on_overlap() {
    // |z|^{1/α} ≈ 81: both the series and the asymptotic expansion reach 25 digits.
    let cases = [
        (0.5, 1.0, 1.0, Complex64::new(-9.0, 0.0)),
        (0.5, 2.0, 1.0, Complex64::from_polar(9.0, 0.4)),
        (0.5, 1.3, 2.5, Complex64::from_polar(9.0, 0.4)),
        (0.5, 0.7, 0.6, Complex64::new(-9.0, 0.0)),
        (1.5, 1.0, 3.0, Complex64::from_polar(729.0, 2.0)),
    ];
    for (a, b, g, z) in cases {
        let s = mp_forced(a, b, g, z, mp::MpMethod::Series);
        let t = mp_forced(a, b, g, z, mp::MpMethod::Asymptotic);
        let d = Complex::with_val(256, &s - &t);
        let rel = (Float::with_val(256, d.abs_ref()) / Float::with_val(256, s.abs_ref())).to_f64();
        assert!(rel < 1e-25, "a={a} b={b} g={g} z={z}: rel {rel:e}");
    }
}

fn mp_forced(a: f64, b: f64, g: f64, z: Complex64, m: mp::MpMethod) -> Complex {
    mp::ml_with_method(
        &Float::with_val(53, a),
        &Float::with_val(53, b),
        Some(&Float::with_val(53, g)),
        0,
        &Complex::with_val(53, (z.re, z.im)),
        25,
        Some(m),
    )
    .expect("method applies")
    .value
}

#[test]
fn typed_errors() {
    let z = Complex64::new(1.0, 0.0);
    assert_eq!(ml(0.0, 1.0, z), Err(Error::AlphaOutOfRange(0.0)));
    assert!(matches!(ml(f64::NAN, 1.0, z), Err(Error::NotFinite { .. })));
    assert!(matches!(
        ml(0.5, 1.0, Complex64::new(f64::INFINITY, 0.0)),
        Err(Error::NotFinite { .. })
    ));
    assert_eq!(
        prabhakar(0.5, 1.0, -1.0, z),
        Err(Error::GammaOutOfRange(-1.0))
    );
    assert!(matches!(
        Precision::from_digits(0),
        Err(Error::DigitsOutOfRange { .. })
    ));
    assert!(matches!(
        Precision::new(0),
        Err(Error::PrecisionOutOfRange { .. })
    ));
    let a = Float::with_val(53, 0.5);
    let zc = Complex::with_val(53, (1, 0));
    assert!(matches!(
        mp::ml(&a, &a, None, 0, &zc, 0),
        Err(Error::DigitsOutOfRange { .. })
    ));
    assert!(matches!(
        mp::ml(&a, &a, None, 0, &zc, 1_000_000),
        Err(Error::DigitsOutOfRange { .. })
    ));
    let neg = Float::with_val(53, -0.5);
    assert!(matches!(
        mp::ml(&neg, &a, None, 0, &zc, 20),
        Err(Error::AlphaOutOfRange(_))
    ));
    assert!(matches!(
        mp::ml(&a, &a, Some(&neg), 0, &zc, 20),
        Err(Error::GammaOutOfRange(_))
    ));
    let msg = ml(-1.0, 1.0, z).expect_err("negative alpha").to_string();
    assert_eq!(msg, "order alpha must be finite and > 0, got -1");
}
