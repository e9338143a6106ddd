//! The arbitrary-precision stationary variances ([`stationary_mp`]): against mpmath's
//! quadrature (tests/data/frequency.json, 30 digits, computed outside the library), the α = 1
//! closed forms to 40 digits, the f64 path, and the path against itself at more digits.

#![allow(clippy::unwrap_used)]

use fracosc_frequency::random_mp::{MAX_RANDOM_DIGITS, PsdMp, stationary_mp};
use fracosc_frequency::{Error, Oscillator, OscillatorMp, Psd, stationary};
use rug::Float;
use serde_json::Value;

const P: u32 = 256;

fn f(x: f64) -> Float {
    Float::with_val(P, x)
}

fn num(v: &Value) -> Float {
    match v {
        Value::String(s) => Float::with_val(P, Float::parse(s).expect("decimal")),
        other => f(other.as_f64().expect("number")),
    }
}

/// `|a − b| / |b|` as f64.
fn rel(a: &Float, b: &Float) -> f64 {
    (Float::with_val(P, a - b) / b).abs().to_f64()
}

fn osc_of(v: &Value) -> OscillatorMp {
    // the parameters are f64 values, read exactly by the generator
    let g = |k: &str| f(v[k].as_f64().expect("number"));
    OscillatorMp::new(g("m"), g("c"), g("k"), g("alpha")).expect("valid")
}

#[test]
fn against_mpmath_quadrature() {
    let d: Value = serde_json::from_str(include_str!("../data/frequency.json")).expect("json");
    let mut n = 0;
    for set in d["sets"].as_array().expect("sets") {
        let o = osc_of(set);
        let st = &set["stationary"];
        if let Some(w) = st.get("white") {
            let r = stationary_mp(&o, &PsdMp::White { s0: num(&w["s0"]) }, 25)
                .unwrap_or_else(|e| panic!("{set}: {e}"));
            assert!(rel(&r.sigma2_y, &num(&w["sigma2_y"])) < 1e-24, "{set}");
            if !w["sigma2_ydot"].is_null() {
                assert!(
                    rel(&r.sigma2_ydot, &num(&w["sigma2_ydot"])) < 1e-24,
                    "{set}"
                );
            }
            n += 1;
        }
        let kt = &st["kanai_tajimi"];
        let psd = PsdMp::KanaiTajimi {
            s0: num(&kt["s0"]),
            omega_g: num(&kt["omega_g"]),
            zeta_g: num(&kt["zeta_g"]),
        };
        match stationary_mp(&o, &psd, 25) {
            Ok(r) => {
                assert!(rel(&r.sigma2_y, &num(&kt["sigma2_y"])) < 1e-24, "{set}");
                assert!(
                    rel(&r.sigma2_ydot, &num(&kt["sigma2_ydot"])) < 1e-24,
                    "{set}"
                );
                n += 1;
            }
            Err(e) => {
                assert!(kt["sigma2_y"].is_null(), "{set}: {e}");
                assert!(matches!(e, Error::Unbounded { .. }), "{e}");
            }
        }
    }
    assert!(n >= 8, "{n} reference variances");
}

#[test]
fn viscous_closed_forms_to_40_digits() {
    // σ_y² = π S0/(c k), σ_ẏ² = π S0/(c m), light to heavy damping
    for (m, c, k, s0) in [
        (1.0, 0.02, 1.0, 1.0),
        (2.0, 0.25, 5.0, 0.7),
        (0.5, 30.0, 2.0, 3.0),
    ] {
        let o = OscillatorMp::new(f(m), f(c), f(k), f(1.0)).expect("valid");
        let r = stationary_mp(&o, &PsdMp::White { s0: f(s0) }, 40).expect("integrates");
        let pi = Float::with_val(P, rug::float::Constant::Pi);
        let ey = Float::with_val(P, &pi * s0) / (c * k);
        let ed = Float::with_val(P, &pi * s0) / (c * m);
        assert!(
            rel(&r.sigma2_y, &ey) < 1e-39,
            "{m} {c} {k}: {}",
            rel(&r.sigma2_y, &ey)
        );
        assert!(rel(&r.sigma2_ydot, &ed) < 1e-39, "{m} {c} {k}");
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig {
        cases: 10,
        rng_seed: proptest::test_runner::RngSeed::Fixed(7),
        ..Default::default()
    })]

    /// Over the accepted range (0 < α < 2, c > 0, k ≥ 0, every PSD kind): 20 digits agree
    /// with 32, and with the f64 path; where the f64 path refuses an infinite variance the
    /// rug path refuses it too.
    #[test]
    fn agrees_with_f64_and_with_itself_at_more_digits(
        lm in -1.0f64..1.0, lc in -2.0f64..2.0, lk in -2.0f64..2.0, free in 0u8..4,
        alpha in 0.02f64..1.98, kind in 0u8..3,
    ) {
        let (m, c) = (10f64.powf(lm), 10f64.powf(lc));
        let k = if free == 0 { 0.0 } else { 10f64.powf(lk) };
        let (psd, psd_mp) = match kind {
            0 => (Psd::white(1.5).unwrap(), PsdMp::White { s0: f(1.5) }),
            1 => (
                Psd::kanai_tajimi(0.3, 12.0, 0.4).unwrap(),
                PsdMp::KanaiTajimi { s0: f(0.3), omega_g: f(12.0), zeta_g: f(0.4) },
            ),
            _ => {
                let w = vec![0.0, 0.5, 1.0, 3.0, 8.0];
                let s = vec![1.0, 2.0, 0.5, 0.25, 0.0];
                (
                    Psd::table(w.clone(), s.clone()).unwrap(),
                    PsdMp::Table {
                        omega: w.into_iter().map(f).collect(),
                        s: s.into_iter().map(f).collect(),
                    },
                )
            }
        };
        let o64 = Oscillator::new(m, c, k, alpha).unwrap();
        let o = OscillatorMp::new(f(m), f(c), f(k), f(alpha)).unwrap();
        match stationary(&o64, &psd) {
            Err(Error::Unbounded { .. }) => {
                let e = stationary_mp(&o, &psd_mp, 20).unwrap_err();
                proptest::prop_assert!(matches!(e, Error::Unbounded { .. }), "{e}");
            }
            r => {
                let lo = stationary_mp(&o, &psd_mp, 20).expect("20 digits");
                let hi = stationary_mp(&o, &psd_mp, 32).expect("32 digits");
                proptest::prop_assert!(rel(&lo.sigma2_y, &hi.sigma2_y) < 1e-19, "{o64:?}");
                proptest::prop_assert!(rel(&lo.sigma2_ydot, &hi.sigma2_ydot) < 1e-19, "{o64:?}");
                // the f64 path may exhaust its budget at the smallest α (documented refusal)
                if let Ok(r) = r {
                    proptest::prop_assert!(rel(&hi.sigma2_y, &f(r.sigma2_y)) < 1e-12,
                        "{o64:?}: f64 {} vs {}", r.sigma2_y, hi.sigma2_y);
                    proptest::prop_assert!(rel(&hi.sigma2_ydot, &f(r.sigma2_ydot)) < 1e-12,
                        "{o64:?}");
                }
            }
        }
    }
}

#[test]
fn refusals() {
    let o = OscillatorMp::new(f(1.0), f(1.0), f(1.0), f(0.5)).unwrap();
    let white = PsdMp::White { s0: f(1.0) };
    assert!(matches!(
        stationary_mp(&o, &white, MAX_RANDOM_DIGITS + 1),
        Err(Error::InvalidDigits { .. })
    ));
    let undamped = OscillatorMp::new(f(1.0), f(0.0), f(1.0), f(0.5)).unwrap();
    assert!(matches!(
        stationary_mp(&undamped, &white, 20),
        Err(Error::Unbounded { .. })
    ));
    let bad = PsdMp::Table {
        omega: vec![f(1.0), f(0.5)],
        s: vec![f(1.0), f(1.0)],
    };
    assert!(matches!(
        stationary_mp(&o, &bad, 20),
        Err(Error::InvalidPsd(_))
    ));
}
