//! The arbitrary-precision variances from rest ([`from_rest_mp`]): against mpmath's
//! quadrature of its own G (tests/data/frequency.json, computed outside the library), the
//! classical α = 1 closed form to 30 digits, the f64 path over the accepted range, the path
//! against itself at more digits, and its refusals.

#![allow(clippy::unwrap_used)]

use fracosc_frequency::random_mp::{FromRestMp, MAX_FROM_REST_DIGITS, from_rest_mp};
use fracosc_frequency::{Error, Oscillator, OscillatorMp, from_rest};
use proptest::prelude::*;
use rug::{Complex, Float};
use serde_json::Value;

const P: u32 = 256;

fn f(x: f64) -> Float {
    Float::with_val(P, x)
}

/// `|a − b| / |b|` as f64.
fn rel(a: &Float, b: &Float) -> f64 {
    (Float::with_val(P, a - b) / b).abs().to_f64()
}

#[test]
fn against_mpmath_quadrature() {
    let d: Value = serde_json::from_str(include_str!("../data/frequency.json")).expect("json");
    let mut n = 0;
    for set in d["from_rest"].as_array().expect("from_rest") {
        let p = &set["params"];
        let g = |k: &str| f(p[k].as_f64().expect("number"));
        let osc = OscillatorMp::new(g("m"), g("c"), g("k"), g("alpha")).expect("valid");
        let s0 = f(set["s0"].as_f64().expect("s0"));
        let pts = set["points"].as_array().expect("points");
        let t: Vec<Float> = pts.iter().map(|q| f(q["t"].as_f64().unwrap())).collect();
        // the reference's quadrature ran at 20 digits
        let r = from_rest_mp(&osc, &s0, &t, 20).expect("from rest");
        for (q, v) in pts.iter().zip(&r) {
            let want = |k: &str| Float::with_val(P, Float::parse(q[k].as_str().unwrap()).unwrap());
            let (ey, ed) = (
                rel(&v.sigma2_y, &want("sigma2_y")),
                rel(&v.sigma2_ydot, &want("sigma2_ydot")),
            );
            assert!(ey < 1e-19 && ed < 1e-19, "t = {}: {ey:e} {ed:e}", v.t);
            n += 1;
        }
    }
    assert!(n >= 2);
}

/// `2π S0 ∫_0^t G²` and `∫ G'²` for `m ÿ + c ẏ + k y` (underdamped), in rug: with
/// `λ = −a + ib`, `E = e^{λt}`, `G = Im E/(m b)`, `G' = Im(λE)/(m b)` and
/// `Im(z)² = (|z|² − Re z²)/2`.
fn classical(m: f64, c: f64, k: f64, t: f64) -> (Float, Float) {
    let (m, c, k, t) = (f(m), f(c), f(k), f(t));
    let a = Float::with_val(P, &c / (Float::with_val(P, &m * 2u32)));
    let b = (Float::with_val(P, &k / &m) - Float::with_val(P, a.square_ref())).sqrt();
    let lam = Complex::with_val(P, (-a.clone(), b.clone()));
    let e2 = Complex::with_val(P, Complex::with_val(P, &lam * &t) * 2u32).exp();
    let a2t = Float::with_val(P, &a * &t) * 2u32;
    // ∫|E|² = (1 − e^{−2at})/(2a), ∫E² = (e^{2λt} − 1)/(2λ)
    let int_abs = (1u32 - Float::with_val(P, (-a2t).exp())) / Float::with_val(P, &a * 2u32);
    let int_sq = Complex::with_val(P, &e2 - 1u32) / Complex::with_val(P, &lam * 2u32);
    let den = Float::with_val(P, Float::with_val(P, &m * &b).square_ref()) * 2u32;
    let lam2 = Complex::with_val(P, lam.square_ref());
    let lam_abs2 = Float::with_val(P, lam.abs_ref()).square();
    let y = (Float::with_val(P, &int_abs - int_sq.real())) / &den;
    let d = (Float::with_val(P, &int_abs * &lam_abs2)
        - Float::with_val(P, Complex::with_val(P, &lam2 * &int_sq).real()))
        / &den;
    let s = Float::with_val(P, rug::float::Constant::Pi) * 2u32;
    (y * &s, d * s)
}

#[test]
fn viscous_damping_against_the_closed_form() {
    for (m, c, k, ts) in [
        (1.0, 0.3, 4.0, vec![0.1, 1.0, 4.5]),
        (2.0, 1.5, 3.0, vec![2.0]),
    ] {
        let osc = OscillatorMp::new(f(m), f(c), f(k), f(1.0)).expect("valid");
        let t: Vec<Float> = ts.iter().map(|&x| f(x)).collect();
        let r = from_rest_mp(&osc, &f(1.0), &t, 25).expect("from rest");
        for (v, &x) in r.iter().zip(&ts) {
            let (y, d) = classical(m, c, k, x);
            let (ey, ed) = (rel(&v.sigma2_y, &y), rel(&v.sigma2_ydot, &d));
            assert!(ey < 1e-25 && ed < 1e-25, "m = {m}, t = {x}: {ey:e} {ed:e}");
        }
    }
}

#[test]
fn refusals_name_what_is_allowed() {
    let osc = OscillatorMp::new(f(1.0), f(1.0), f(4.0), f(0.5)).expect("valid");
    let t = [f(1.0)];
    assert!(matches!(
        from_rest_mp(&osc, &f(1.0), &t, 0),
        Err(Error::InvalidDigits { .. })
    ));
    assert!(matches!(
        from_rest_mp(&osc, &f(1.0), &t, MAX_FROM_REST_DIGITS + 1),
        Err(Error::InvalidDigits {
            max: MAX_FROM_REST_DIGITS,
            ..
        })
    ));
    for s0 in [0.0, -1.0, f64::INFINITY] {
        assert!(matches!(
            from_rest_mp(&osc, &f(s0), &t, 20),
            Err(Error::InvalidPsd(_))
        ));
    }
    assert!(matches!(
        from_rest_mp(&osc, &f(1.0), &[f(-1.0)], 20),
        Err(Error::InvalidTime(_))
    ));
    // beyond the panel budget: refused before computing, with the largest time that fits
    match from_rest_mp(&osc, &f(1.0), &[f(1e6)], 20) {
        Err(e @ Error::NotConverged { .. }) => {
            assert!(!e.is_bad_input());
            assert!(e.to_string().contains("t up to"), "{e}");
        }
        other => panic!("{other:?}"),
    }
    // α near 2 with k = 0: the graded panels toward 0 need more work than the budget; priced
    // and refused before integrating
    let hard = OscillatorMp::new(f(0.5), f(1.0), f(0.0), f(1.98)).expect("valid");
    match from_rest_mp(&hard, &f(1.0), &[f(0.5), f(3.0)], 16) {
        Err(e @ Error::NotConverged { .. }) => {
            assert!(!e.is_bad_input());
            assert!(e.to_string().contains("work budget"), "{e}");
        }
        other => panic!("{other:?}"),
    }
    // t = 0 only: zero
    let r = from_rest_mp(&osc, &f(1.0), &[f(0.0)], 20).expect("zero");
    assert!(r[0].sigma2_y.is_zero() && r[0].sigma2_ydot.is_zero());
}

fn cases() -> u32 {
    if std::env::var_os("FRACOSC_EXTENSIVE").is_some() {
        48
    } else {
        4
    }
}

/// `from_rest_mp` at `digits`, `None` when it stops at its work budget (not bad input).
fn within_budget(osc: &OscillatorMp, t: &[Float], digits: u32) -> Option<Vec<FromRestMp>> {
    match from_rest_mp(osc, &f(1.0), t, digits) {
        Ok(r) => Some(r),
        Err(e @ Error::NotConverged { .. }) if e.to_string().contains("work budget") => None,
        Err(e) => panic!("{digits} digits: {e}"),
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]
    /// Over the accepted range (0 < α < 2, k = 0 included): 16 digits against 20 digits
    /// (agree to 1e-16), and against the f64 path (≤ 1e-12); a request may stop at the work
    /// budget (α near 2 with large c/m), never with another error, and then the one with
    /// more digits stops too.
    #[test]
    fn agrees_with_itself_and_with_f64(
        m in 0.5f64..2.0, c in 0.05f64..3.0, k in prop_oneof![Just(0.0), 0.5f64..10.0],
        alpha in 0.02f64..1.98, t1 in 0.05f64..1.0, t2 in 1.0f64..3.0,
    ) {
        let osc = OscillatorMp::new(f(m), f(c), f(k), f(alpha)).expect("valid");
        let ts = [t1, t2];
        let t: Vec<Float> = ts.iter().map(|&x| f(x)).collect();
        let Some(a) = within_budget(&osc, &t, 16) else {
            prop_assert!(within_budget(&osc, &t, 20).is_none());
            return Ok(());
        };
        let Some(b) = within_budget(&osc, &t, 20) else {
            return Ok(());
        };
        let lo = from_rest(&Oscillator::new(m, c, k, alpha).expect("valid"), 1.0, &ts).expect("f64");
        for ((x, y), z) in a.iter().zip(&b).zip(&lo) {
            prop_assert!(rel(&x.sigma2_y, &y.sigma2_y) < 1e-16, "{} vs {}", x.sigma2_y, y.sigma2_y);
            prop_assert!(rel(&x.sigma2_ydot, &y.sigma2_ydot) < 1e-16);
            prop_assert!(rel(&f(z.sigma2_y), &y.sigma2_y) < 1e-12, "f64 {} vs {}", z.sigma2_y, y.sigma2_y);
            prop_assert!(rel(&f(z.sigma2_ydot), &y.sigma2_ydot) < 1e-12);
        }
    }
}
