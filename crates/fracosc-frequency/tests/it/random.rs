//! Random vibration: the α = 1 closed forms, Parseval (stationary = 2π S0 ∫_0^∞ G²), the
//! tabulated PSD against mpmath, and the approach of σ²(t) to the stationary value.

use crate::tolerance::*;
use fracosc_frequency::{Error, Oscillator, Psd, from_rest, stationary};
use proptest::prelude::*;
use std::f64::consts::PI;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(60), rng_seed: proptest::test_runner::RngSeed::Fixed(3), ..ProptestConfig::default() })]

    #[test]
    fn viscous_white_noise_closed_forms(lm in -2.0f64..2.0, lc in -2.0f64..2.0, lk in -2.0f64..2.0, s0 in 0.1f64..10.0) {
        let (m, c, k) = (10f64.powf(lm), 10f64.powf(lc), 10f64.powf(lk));
        let r = stationary(&Oscillator::new(m, c, k, 1.0).expect("valid"), &Psd::white(s0).expect("psd")).expect("integrates");
        prop_assert!(rel(r.sigma2_y, PI * s0 / (c * k)) < VARIANCE_REL, "{} vs {}", r.sigma2_y, PI * s0 / (c * k));
        prop_assert!(rel(r.sigma2_ydot, PI * s0 / (c * m)) < VARIANCE_REL);
        // Rice: the up-crossing rate of the classical oscillator is sqrt(k/m) / (2 pi)
        prop_assert!(rel(r.upcrossing_rate, (k / m).sqrt() / (2.0 * PI)) < VARIANCE_REL);
        prop_assert!(r.lambda4.is_none());
    }
}

/// `∫_T^∞ G² ≈ G(T)² T / (1 + 2α)` from the algebraic tail `G ~ t^{−1−α}`.
fn tail(g_t: f64, t: f64, alpha: f64) -> f64 {
    g_t * g_t * t / (1.0 + 2.0 * alpha)
}

#[test]
fn parseval_white_noise() {
    // T large enough that the one-term tail estimate is good to ~1e-14 of the variance
    for (m, c, k, a, t) in [
        (1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4, 200.0),
        (1.0, 1.0, 4.0, 0.5, 4000.0),
        (1.0, 0.5, 2.0, 0.9, 400.0),
    ] {
        let o = Oscillator::new(m, c, k, a).expect("valid");
        let s = stationary(&o, &Psd::white(1.0).expect("psd")).expect("integrates");
        let r = from_rest(&o, 1.0, &[t]).expect("from rest");
        let g = fracosc_green::Green::new(o)
            .expect("green")
            .eval(t, fracosc_green::Kernel::G)
            .expect("G");
        let total = r[0].sigma2_y + 2.0 * PI * tail(g, t, a);
        assert!(
            rel(total, s.sigma2_y) < PARSEVAL_REL,
            "{o:?}: {total} vs {}",
            s.sigma2_y
        );
        assert!(
            rel(r[0].sigma2_ydot, s.sigma2_ydot) < PARSEVAL_REL,
            "{o:?}: {} vs {}",
            r[0].sigma2_ydot,
            s.sigma2_ydot
        );
    }
}

#[test]
fn from_rest_grows_from_zero_and_does_not_depend_on_the_order_of_the_times() {
    let o = Oscillator::new(1.0, 1.0, 4.0, 0.5).expect("valid");
    let ts: Vec<f64> = (0..=100).map(|i| 0.5 * i as f64).collect();
    let a = from_rest(&o, 2.0, &ts).expect("from rest");
    assert_eq!(a[0].sigma2_y, 0.0);
    for w in a.windows(2) {
        assert!(w[1].sigma2_y >= w[0].sigma2_y && w[1].sigma2_ydot >= w[0].sigma2_ydot);
    }
    let rev: Vec<f64> = ts.iter().rev().copied().collect();
    let b = from_rest(&o, 2.0, &rev).expect("from rest");
    for (x, y) in a.iter().zip(b.iter().rev()) {
        assert!(
            rel(x.sigma2_y.max(1e-300), y.sigma2_y.max(1e-300)) < 1e-13,
            "{} vs {}",
            x.sigma2_y,
            y.sigma2_y
        );
    }
}

#[test]
fn tabulated_psd_matches_mpmath() {
    let v: serde_json::Value =
        serde_json::from_str(include_str!("../data/table.json")).expect("json");
    let num = |x: &serde_json::Value| x.as_f64().expect("number");
    let arr = |k: &str| {
        v[k].as_array()
            .expect("array")
            .iter()
            .map(num)
            .collect::<Vec<_>>()
    };
    let p = &v["params"];
    let o =
        Oscillator::new(num(&p["m"]), num(&p["c"]), num(&p["k"]), num(&p["alpha"])).expect("valid");
    let r =
        stationary(&o, &Psd::table(arr("omega"), arr("s")).expect("table")).expect("integrates");
    let want = |k: &str| {
        v[k].as_str()
            .expect("string")
            .parse::<f64>()
            .expect("number")
    };
    assert!(
        rel(r.sigma2_y, want("sigma2_y")) < VARIANCE_REL,
        "{} vs {}",
        r.sigma2_y,
        want("sigma2_y")
    );
    assert!(rel(r.sigma2_ydot, want("sigma2_ydot")) < VARIANCE_REL);
    assert!(r.lambda4.is_some());
}

#[test]
fn unbounded_variances_are_refused() {
    let white = Psd::white(1.0).expect("psd");
    let undamped = Oscillator::new(1.0, 0.0, 1.0, 0.5).expect("valid");
    assert!(matches!(
        stationary(&undamped, &white),
        Err(Error::Unbounded {
            quantity: "sigma2_y",
            ..
        })
    ));
    // k = 0: |H|^2 ~ omega^{-2 alpha}/c^2 is not integrable at 0 for alpha >= 1/2
    let free = Oscillator::new(1.0, 1.0, 0.0, 0.6).expect("valid");
    assert!(matches!(
        stationary(&free, &white),
        Err(Error::Unbounded { .. })
    ));
    // ... and is for alpha < 1/2
    let free = Oscillator::new(1.0, 1.0, 0.0, 0.3).expect("valid");
    assert!(stationary(&free, &white).expect("finite").sigma2_y > 0.0);
}

/// With m = k = 1, `ω → 1/ω` maps `|P_α(iω)|` to `ω^{-2} |P_{2−α}(i/ω)|` (since
/// `i^{2−α} = −conj(i^α)`), so under white noise `σ_y²(α) = σ_ẏ²(2 − α)`: the order above 1
/// checked against the order below 1, through the same quadrature but other integrands.
#[test]
fn white_noise_variances_mirror_at_two_minus_alpha() {
    for alpha in [0.05, 0.3, 0.5, std::f64::consts::FRAC_PI_4, 0.9, 0.999, 1.0] {
        for c in [0.01, 0.5, 3.0] {
            let s = |a: f64| {
                stationary(
                    &Oscillator::new(1.0, c, 1.0, a).expect("valid"),
                    &Psd::white(1.0).expect("psd"),
                )
                .expect("integrates")
            };
            let (lo, hi) = (s(alpha), s(2.0 - alpha));
            assert!(
                rel(lo.sigma2_y, hi.sigma2_ydot) < 1e-12,
                "alpha = {alpha}, c = {c}: {} vs {}",
                lo.sigma2_y,
                hi.sigma2_ydot
            );
            assert!(
                rel(lo.sigma2_ydot, hi.sigma2_y) < 1e-12,
                "alpha = {alpha}, c = {c}: {} vs {}",
                lo.sigma2_ydot,
                hi.sigma2_y
            );
        }
    }
}

/// Scales 40 decades apart (`(k/c)^{1/α} = 1e40`): σ_y² was 2991.77 (a quarter of the
/// resonance's tail lost to one panel over [1, 1e40]). Reference: mpmath 1.3 at 30 digits,
/// `2 ∫_0^∞ ω^{2j} |1/(1 − ω² + c (iω)^α)|² dω` by `mp.quad` split at
/// [0, 0.5, 0.9, 0.99, 0.999, 1, 1.001, 1.01, 1.1, 2, 10, ∞].
#[test]
fn widely_separated_scales_keep_the_whole_resonance() {
    for (alpha, c, s2y, s2v) in [
        (
            0.05,
            0.01,
            "3984.29563772683821646",
            "4024.02447028438273148",
        ),
        (
            0.3,
            0.01,
            "688.928636416861894621",
            "695.070264503530739906",
        ),
    ] {
        let (s2y, s2v): (f64, f64) = (
            s2y.parse().expect("mpmath value"),
            s2v.parse().expect("mpmath value"),
        );
        let r = stationary(
            &Oscillator::new(1.0, c, 1.0, alpha).expect("valid"),
            &Psd::white(1.0).expect("psd"),
        )
        .expect("integrates");
        assert!(
            rel(r.sigma2_y, s2y) < 1e-12,
            "{alpha}: {} vs {s2y}",
            r.sigma2_y
        );
        assert!(
            rel(r.sigma2_ydot, s2v) < 1e-12,
            "{alpha}: {} vs {s2v}",
            r.sigma2_ydot
        );
    }
}
