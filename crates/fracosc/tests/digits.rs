//! The f64-or-arbitrary-precision decision (`fracosc::digits`): the f64 answers against the
//! arbitrary-precision ones, and those at D digits against D + 10, over the accepted range
//! (seeded proptest; `FRACOSC_EXTENSIVE=1` runs ten times the cases).
#![allow(clippy::unwrap_used)]

use fracosc::digits::{
    ComplexReal, ForcingExact, GreenTo, MlParams, Number, OscillatorExact, Real, green_to, ml_to,
    solve_exact,
};
use fracosc::{Derivative, Kernel, Method, Parallelism};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};

/// Allowances, set to what the code achieves (see each test).
mod allow {
    /// f64 Green's function against 30 digits, of max(|G(t)|, max|G|/100) on the grid:
    /// the f64 contract (measured worst over 720 points: 4.0e-15).
    pub const GREEN_F64: f64 = 1e-14;
    /// 20 digits against 30, relative (measured worst: 4.2e-24).
    pub const GREEN_MP: f64 = 1e-19;
    /// f64 Mittag-Leffler against 30 digits on the completely monotone range, relative
    /// (measured worst over 60 points: 7.1e-16).
    pub const ML_F64: f64 = 1e-14;
    /// 20 digits against 30, relative.
    pub const ML_MP: f64 = 1e-19;
}

fn config(cases: u32, seed: u64) -> Config {
    let extensive = std::env::var("FRACOSC_EXTENSIVE").as_deref() == Ok("1");
    Config {
        cases: if extensive { cases * 10 } else { cases },
        rng_seed: RngSeed::Fixed(seed),
        max_shrink_iters: 100,
        ..Config::default()
    }
}

fn r(x: f64) -> Real {
    Real::from_f64(x)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

proptest! {
    #![proptest_config(config(24, 0x6469_6769_7473))]
    #[test]
    fn green_f64_agrees_with_30_digits_and_20_with_30(
        lm in -2.0f64..2.0, lc in -2.0f64..2.0, lk in -2.0f64..2.0,
        alpha in 0.05f64..0.95, tmax in 0.1f64..20.0, deriv in 0u32..3,
    ) {
        let (m, c, k) = (10f64.powf(lm), 10f64.powf(lc), 10f64.powf(lk));
        let kernel = Kernel::from_deriv(deriv).unwrap();
        let ts: Vec<Real> = (0..12).map(|i| r(tmax * f64::from(i) / 11.0)).collect();
        let eval = |d: u32| green_to(&r(m), &r(c), &r(k), &r(alpha), kernel, &ts, d,
            Parallelism::Rayon).unwrap();
        let (f, a, b) = (eval(15), eval(20), eval(30));
        let scale = b.iter().map(|v| v.to_f64().abs()).fold(0.0, f64::max) / 100.0;
        for i in 0..ts.len() {
            prop_assert!(matches!(f[i], Number::F64(_)) && matches!(b[i], Number::Mp(_)));
            let (x, y) = (f[i].to_f64(), b[i].to_f64());
            prop_assert!((x - y).abs() <= allow::GREEN_F64 * y.abs().max(scale),
                "t = {:?}: f64 {x:e}, 30 digits {y:e}", ts[i]);
            if let (Number::Mp(p), Number::Mp(q)) = (&a[i], &b[i]) && !q.is_zero() {
                let e = rug::Float::with_val(128, p - q) / q;
                prop_assert!(e.abs().to_f64() <= allow::GREEN_MP, "t = {:?}", ts[i]);
            }
        }
    }

    #[test]
    fn ml_f64_agrees_with_30_digits_and_20_with_30(
        alpha in 0.2f64..1.0, dbeta in 0.0f64..1.0, x in 0.0f64..50.0,
    ) {
        // 0 < α ≤ 1, β ≥ α: E_{α,β}(−x) is completely monotone (positive, well conditioned)
        let p = MlParams { alpha: r(alpha), beta: r(alpha + dbeta), gamma: None, deriv: 0 };
        let z = [ComplexReal { re: r(-x), im: r(0.0) }];
        let v = |d: u32| ml_to(&p, &z, d, Parallelism::Sequential).unwrap();
        let (f, a, b) = (v(15), v(20), v(30));
        prop_assert!(rel(f[0].0.to_f64(), b[0].0.to_f64()) <= allow::ML_F64);
        let (Number::Mp(p20), Number::Mp(p30)) = (&a[0].0, &b[0].0) else {
            return Err(TestCaseError::fail("rug values expected"));
        };
        let e = rug::Float::with_val(128, p20 - p30) / p30;
        prop_assert!(e.abs().to_f64() <= allow::ML_MP);
    }

    #[test]
    fn a_response_in_f64_is_within_its_bound_of_30_digits(
        lc in -1.0f64..1.5, lk in -1.0f64..2.5, alpha in 0.1f64..0.9,
        v in -6.0f64..1.0, t in 0.0f64..5.0,
    ) {
        let osc = OscillatorExact { m: r(1.0), c: r(10f64.powf(lc)), k: r(10f64.powf(lk)),
            alpha: r(alpha) };
        let f = ForcingExact::Exp { h: r(std::f64::consts::E), v: r(v), theta: r(0.0) };
        let s = |d: u32| solve_exact(&osc, &r(0.0), &r(0.0), Derivative::RiemannLiouville, &f,
            &Method::Auto, d, &[r(t)], Parallelism::Sequential).unwrap();
        let (a, b) = (s(15), s(30));
        let (y, w) = (a.y[0].to_f64(), b.y[0].to_f64());
        prop_assert!((y - w).abs() <= a.y_error[0] + b.y_error[0] + f64::EPSILON * w.abs(),
            "y {y:e} vs {w:e}, bound {:e}", a.y_error[0]);
        prop_assert!(b.y_error[0] <= 1e-25 * w.abs().max(1e-300));
    }
}

#[test]
fn beyond_the_f64_evaluator_the_rug_path_answers_in_f64() {
    let g = GreenTo::new(&r(1.0), &r(0.1), &r(1.0), &r(0.5), Kernel::G, 15).unwrap();
    // t = 1e16 is beyond the f64 evaluator's range (about 1e12 / |s₁|)
    let v = g.eval(&[r(1.0), r(1e16)], Parallelism::Sequential).unwrap();
    let w = green_to(
        &r(1.0),
        &r(0.1),
        &r(1.0),
        &r(0.5),
        Kernel::G,
        &[r(1e16)],
        20,
        Parallelism::Sequential,
    )
    .unwrap();
    assert!(matches!(v[1], Number::F64(_)));
    assert!(rel(v[1].to_f64(), w[0].to_f64()) <= f64::EPSILON);
}

#[test]
fn exact_inputs_are_read_exactly_above_15_digits() {
    // α = 0.3 as a decimal and as the double nearest it: the same f64 value, different
    // 30-digit values
    let dec = Real::new(
        0.3,
        rug::Float::with_val(200, rug::Float::parse("0.3").unwrap()),
    );
    let run = |a: &Real, d: u32| {
        green_to(
            &r(1.0),
            &r(1.0),
            &r(1.0),
            a,
            Kernel::G,
            &[r(2.0)],
            d,
            Parallelism::Sequential,
        )
        .unwrap()[0]
            .clone()
    };
    assert_eq!(run(&dec, 15), run(&r(0.3), 15));
    let (Number::Mp(x), Number::Mp(y)) = (run(&dec, 30), run(&r(0.3), 30)) else {
        panic!("rug values expected");
    };
    let d = rug::Float::with_val(128, &x - &y).abs() / x.clone().abs();
    assert!(d.to_f64() > 1e-19 && d.to_f64() < 1e-15, "{d}");
}

#[test]
fn ml_beyond_the_f64_domain_and_refusals() {
    // β = 160 is beyond the f64 algorithms (|β| ≤ 150): the verified rug path, rounded once
    let p = MlParams {
        alpha: r(1.5),
        beta: r(160.0),
        gamma: None,
        deriv: 0,
    };
    let z = [ComplexReal {
        re: r(-1.25),
        im: r(0.0),
    }];
    let v = ml_to(&p, &z, 15, Parallelism::Sequential).unwrap();
    let w = ml_to(&p, &z, 25, Parallelism::Sequential).unwrap();
    assert!(rel(v[0].0.to_f64(), w[0].0.to_f64()) <= f64::EPSILON);
    // overflow in f64 is a typed error, not inf
    let big = MlParams {
        alpha: r(0.5),
        beta: r(1.0),
        gamma: None,
        deriv: 0,
    };
    let z = [ComplexReal {
        re: r(800.0),
        im: r(0.0),
    }];
    assert!(matches!(
        ml_to(&big, &z, 15, Parallelism::Sequential),
        Err(fracosc::Error::Special(_) | fracosc::Error::Accuracy(_))
    ));
    // more than 15 digits for a formula force is refused by type
    let osc = OscillatorExact {
        m: r(1.0),
        c: r(1.0),
        k: r(1.0),
        alpha: r(0.5),
    };
    let f = ForcingExact::F64(fracosc::Forcing::formula("exp(-t)").unwrap());
    assert!(matches!(
        solve_exact(
            &osc,
            &r(0.0),
            &r(0.0),
            Derivative::RiemannLiouville,
            &f,
            &Method::Auto,
            20,
            &[r(1.0)],
            Parallelism::Sequential
        ),
        Err(fracosc::Error::DigitsUnsupported { digits: 20, .. })
    ));
}
