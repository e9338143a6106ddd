//! Resonance: the α = 1 closed forms, the defining properties (a local maximum, half-power
//! levels) checked through the rug receptance over the whole range, and rug self-agreement.

use crate::tolerance::*;
use fracosc_frequency::{Oscillator, OscillatorMp, Response, mp, resonance, resonance_mp};
use proptest::prelude::*;
use rug::Float;

fn exact(o: &Oscillator) -> OscillatorMp {
    let f = |x: f64| Float::with_val(53, x);
    OscillatorMp::new(f(o.m()), f(o.c()), f(o.k()), f(o.alpha())).expect("valid")
}

/// `|F(iω)|² = ω^{2p} |H|²` through the rug receptance at 30 digits.
fn abs2(o: &Oscillator, w: &Float, p: i32) -> Float {
    let h = mp::receptance(&exact(o), w, 30).expect("rug receptance");
    let wp = rug::ops::Pow::pow(Float::with_val(200, w), 2 * p);
    Float::with_val(200, h.abs.square_ref()) * wp
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(60), rng_seed: proptest::test_runner::RngSeed::Fixed(7), ..ProptestConfig::default() })]

    #[test]
    fn viscous_closed_forms(m in 0.01f64..100.0, k in 0.01f64..100.0, z in 0.001f64..1.5) {
        let c = 2.0 * z * (k * m).sqrt();
        let o = Oscillator::new(m, c, k, 1.0).expect("valid");
        let r = resonance(&o, Response::Displacement).expect("solves");
        if c * c >= 2.0 * m * k * (1.0 + 1e-12) {
            prop_assert!(r.is_none(), "no peak expected for zeta = {z}");
        } else if c * c < 2.0 * m * k * (1.0 - 1e-9) {
            let r = r.expect("a peak");
            let wp = (k / m - c * c / (2.0 * m * m)).sqrt();
            prop_assert!(rel(r.omega_peak, wp) < 1e-14 / (1.0 - 2.0 * z * z), "{} vs {wp}", r.omega_peak);
            let zeta = c / (2.0 * (k * m).sqrt());
            let peak = 1.0 / (2.0 * k * zeta * (1.0 - zeta * zeta).sqrt());
            prop_assert!(rel(r.abs_peak, peak) < 1e-14);
            prop_assert!(rel(r.zeta_eq.expect("k_eq > 0"), zeta) < 1e-14);
        }
        // the mobility always peaks at sqrt(k/m), with peak 1/c
        let v = resonance(&o, Response::Velocity).expect("solves").expect("a peak");
        prop_assert!(rel(v.omega_peak, (k / m).sqrt()) < RESONANCE_REL);
        prop_assert!(rel(v.abs_peak, 1.0 / c) < RESONANCE_REL);
    }

    #[test]
    fn peak_is_a_maximum_with_half_power_levels(
        lm in -2.0f64..2.0, lc in -3.0f64..1.0, lk in -2.0f64..2.0, a in 0.01f64..1.99, p in 0i32..3,
    ) {
        let o = Oscillator::new(10f64.powf(lm), 10f64.powf(lc), 10f64.powf(lk), a).expect("valid");
        let response = [Response::Displacement, Response::Velocity, Response::Acceleration][p as usize];
        let Some(r) = resonance(&o, response).expect("solves") else { return Ok(()); };
        let w = Float::with_val(200, r.omega_peak);
        let peak = abs2(&o, &w, p);
        // f64 peak value against the rug receptance at the f64 peak frequency
        prop_assert!(rel(r.abs_peak, peak.clone().sqrt().to_f64()) < RESONANCE_REL);
        for d in [1e-5, -1e-5] {
            let side = abs2(&o, &Float::with_val(200, r.omega_peak * (1.0 + d)), p);
            prop_assert!(side < peak, "not a maximum at {} ({:?})", r.omega_peak, o);
        }
        let half = Float::with_val(200, &peak / 2u32);
        for hp in [r.half_power_low, r.half_power_high].into_iter().flatten() {
            let v = abs2(&o, &Float::with_val(200, hp), p);
            let e = Float::with_val(64, (v.clone() - &half) / &half).abs().to_f64();
            // the f64 root carries half an ulp: |F|^2 moves by that times d ln|F|^2 / d ln w
            let v2 = abs2(&o, &Float::with_val(200, hp * (1.0 + 1e-9)), p);
            let slope = Float::with_val(64, (v2 - &v) / &v).abs().to_f64() / 1e-9;
            prop_assert!(e < 1e-13 + slope * EPS, "half-power level off by {e:e} (slope {slope:e}) at {hp} ({:?}, p = {p})", o);
        }
    }

    #[test]
    fn rug_agrees_with_itself(lc in -2.0f64..1.0, a in 0.05f64..1.95) {
        let f = |x: f64| Float::with_val(53, x);
        let o = OscillatorMp::new(f(1.0), f(10f64.powf(lc)), f(2.0), f(a)).expect("valid");
        let x = resonance_mp(&o, Response::Displacement, 30).expect("solves");
        let y = resonance_mp(&o, Response::Displacement, 40).expect("solves");
        prop_assert_eq!(x.is_some(), y.is_some());
        if let (Some(x), Some(y)) = (x, y) {
            for (u, v) in [(&x.omega_peak, &y.omega_peak), (&x.abs_peak, &y.abs_peak)] {
                let e = Float::with_val(64, Float::with_val(300, u - v) / v).abs().to_f64();
                prop_assert!(e < 1e-30, "{e:e}");
            }
        }
    }
}

#[test]
fn no_peak_cases() {
    // heavy viscous damping, and k = 0 with alpha > 1 (|H| decreases monotonically)
    for (m, c, k, a) in [
        (1.0, 2.0, 1.0, 1.0),
        (1.0, 1.0, 0.0, 1.5),
        (1.0, 5.0, 1.0, 0.5),
    ] {
        let o = Oscillator::new(m, c, k, a).expect("valid");
        assert_eq!(
            resonance(&o, Response::Displacement).expect("solves"),
            None,
            "{o:?}"
        );
    }
    // the accelerance always has a peak for 0 < alpha < 1 (it tends to 1/m from above)
    let o = Oscillator::new(1.0, 5.0, 1.0, 0.5).expect("valid");
    assert!(
        resonance(&o, Response::Acceleration)
            .expect("solves")
            .is_some()
    );
}
