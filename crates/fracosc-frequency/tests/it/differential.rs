//! f64 against the arbitrary-precision path over the whole accepted range, and the
//! arbitrary-precision path against itself at more digits.

use crate::tolerance::*;
use fracosc_frequency::{Frf, Oscillator, OscillatorMp, mp};
use proptest::prelude::*;
use rug::Float;

fn exact(o: &Oscillator) -> OscillatorMp {
    let f = |x: f64| Float::with_val(53, x);
    OscillatorMp::new(f(o.m()), f(o.c()), f(o.k()), f(o.alpha())).expect("valid")
}

/// Log-uniform positive value in [10^lo, 10^hi], or zero with probability 1/8 when allowed.
fn scaled(lo: f64, hi: f64, zero: bool) -> impl Strategy<Value = f64> {
    (0u32..8, lo..hi).prop_map(move |(z, e)| if zero && z == 0 { 0.0 } else { 10f64.powf(e) })
}

fn params() -> impl Strategy<Value = Oscillator> {
    (
        scaled(-3.0, 3.0, false),
        scaled(-3.0, 3.0, true),
        scaled(-3.0, 3.0, true),
        prop_oneof![1e-3..2.0 - 1e-3, Just(1.0), 1.99..1.9999, 1e-6..0.01],
    )
        .prop_map(|(m, c, k, a)| Oscillator::new(m, c, k, a).expect("valid"))
}

/// A frequency around the oscillator's scales.
fn omega_for(o: &Oscillator, r: f64) -> f64 {
    let base = if o.k() > 0.0 {
        (o.k() / o.m()).sqrt()
    } else {
        1.0
    };
    base * 10f64.powf(r)
}

#[derive(Default, Debug)]
struct Worst {
    normwise: f64,
    abs: f64,
    phase: f64,
    element: f64,
}

fn check_point(o: &Oscillator, w: f64, worst: &mut Worst) -> Result<(), TestCaseError> {
    let f = Frf::new(o);
    let h = match f.eval(w) {
        Ok(h) => h,
        Err(fracosc_frequency::Error::Unbounded { .. }) => return Ok(()),
        Err(e) => return Err(TestCaseError::fail(format!("{e}"))),
    };
    let r = mp::receptance(&exact(o), &Float::with_val(53, w), 25).expect("rug");
    let (re, im, ab, ph) = (
        r.re.to_f64(),
        r.im.to_f64(),
        r.abs.to_f64(),
        r.phase.to_f64(),
    );
    let nw = ((h.re - re).abs().max((h.im - im).abs())) / (ab * EPS);
    let ea = (h.abs - ab).abs() / (ab * EPS);
    let ep = (h.phase - ph).abs() / (ph.abs().max(1.0) * EPS);
    worst.normwise = worst.normwise.max(nw);
    worst.abs = worst.abs.max(ea);
    worst.phase = worst.phase.max(ep);
    prop_assert!(
        nw <= FRF_NORMWISE_ULPS,
        "re/im {nw} ulps at {o:?}, omega {w}"
    );
    prop_assert!(ea <= FRF_ABS_ULPS, "abs {ea} ulps at {o:?}, omega {w}");
    prop_assert!(ep <= FRF_PHASE_ULPS, "phase {ep} ulps at {o:?}, omega {w}");
    let e = f.element(w).expect("element");
    let em = mp::element(&exact(o), &Float::with_val(53, w), 25).expect("rug element");
    let scale = o.k() + o.c() * w.powf(o.alpha());
    let diff = (e.k_eq - em.storage.to_f64())
        .abs()
        .max((e.loss - em.loss.to_f64()).abs());
    let ee = if scale == 0.0 {
        if diff == 0.0 { 0.0 } else { f64::INFINITY }
    } else {
        diff / (scale * EPS)
    };
    worst.element = worst.element.max(ee);
    prop_assert!(ee <= ELEMENT_ULPS, "element {ee} ulps at {o:?}, omega {w}");
    prop_assert_eq!(e.c_eq.is_some(), em.c_eq.is_some());
    if let (Some(a), Some(b)) = (e.c_eq, em.c_eq) {
        let rel = (a - b.to_f64()).abs() / (b.to_f64().abs() * EPS).max(f64::MIN_POSITIVE);
        prop_assert!(rel <= ELEMENT_ULPS, "c_eq {rel} ulps");
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(300), rng_seed: proptest::test_runner::RngSeed::Fixed(12), ..ProptestConfig::default() })]

    #[test]
    fn f64_matches_rug_over_the_whole_range(o in params(), r in -3.0f64..3.0) {
        let mut w = Worst::default();
        check_point(&o, omega_for(&o, r), &mut w)?;
    }

    #[test]
    fn f64_matches_rug_near_resonance(o in params(), r in -0.02f64..0.02) {
        let mut w = Worst::default();
        check_point(&o, omega_for(&o, r), &mut w)?;
    }

    #[test]
    fn rug_agrees_with_itself_at_more_digits(o in params(), r in -3.0f64..3.0, d in 16u32..60) {
        let w = Float::with_val(53, omega_for(&o, r));
        let p = exact(&o);
        let (Ok(a), Ok(b)) = (mp::receptance(&p, &w, d), mp::receptance(&p, &w, d + 10)) else {
            return Ok(());
        };
        for (x, y) in [(&a.re, &b.re), (&a.im, &b.im), (&a.abs, &b.abs), (&a.phase, &b.phase)] {
            if y.is_zero() {
                prop_assert!(x.is_zero());
                continue;
            }
            let rel = Float::with_val(64, Float::with_val(256, x - y) / y).abs().to_f64();
            prop_assert!(rel < 10f64.powi(-(d as i32)), "rel {rel:e} at {d} digits");
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(2000), rng_seed: proptest::test_runner::RngSeed::Fixed(13), ..ProptestConfig::default() })]

    /// The shared `c ω^α` changes nothing: the same values bit for bit and the same errors
    /// (ω = 0, ω < 0, beyond the f64 range and non-finite ω included).
    #[test]
    fn eval_and_element_is_the_two_calls(
        o in params(),
        r in -3.0f64..3.0,
        special in prop_oneof![
            6 => Just(None),
            1 => prop_oneof![
                Just(0.0), Just(-1.0), Just(f64::NAN), Just(f64::INFINITY), Just(1e300),
                Just(1e-300), Just(5e-324),
            ].prop_map(Some),
        ],
    ) {
        let w = special.unwrap_or_else(|| omega_for(&o, r));
        let f = Frf::new(&o);
        let (h, e) = f.eval_and_element(w);
        prop_assert_eq!(h, f.eval(w));
        prop_assert_eq!(e, f.element(w));
    }
}

/// The worst errors over a fixed seeded sweep (printed with `--nocapture`; asserted above).
#[test]
fn worst_case_sweep() {
    let mut worst = Worst::default();
    let mut s = 0x9e37_79b9_7f4a_7c15u64;
    let mut u = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..cases(400) {
        let a = 1e-4 + (2.0 - 2e-4) * u();
        let o = Oscillator::new(
            10f64.powf(6.0 * u() - 3.0),
            10f64.powf(6.0 * u() - 3.0),
            10f64.powf(6.0 * u() - 3.0),
            a,
        )
        .expect("valid");
        let w = omega_for(&o, 4.0 * u() - 2.0);
        check_point(&o, w, &mut worst).expect("within the allowance");
    }
    eprintln!("worst over the sweep: {worst:?}");
}

#[test]
fn alpha_one_is_the_viscous_damper_exactly() {
    let f = Frf::new(&Oscillator::new(1.0, 0.5, 4.0, 1.0).expect("valid"));
    assert_eq!(f.sin_cos(), (1.0, 0.0));
    let h = f.eval(2.0).expect("eval");
    assert_eq!((h.re, h.im), (0.0, -1.0));
    let e = f.element(3.0).expect("element");
    assert_eq!((e.k_eq, e.c_eq), (4.0, Some(0.5)));
}
