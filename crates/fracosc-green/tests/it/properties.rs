//! Properties: values at t = 0, small-t asymptotics, the α → 1 limit, the kernel identity
//! `m G' + c H + k ∫G = 1`, the zero count, and batch determinism.

use crate::tolerance::*;
use fracosc_green::{Green, Kernel, Oscillator, Parallelism, principal_zero_count};
use proptest::prelude::*;

fn gamma(x: f64) -> f64 {
    rug::Float::with_val(64, x).gamma().to_f64()
}

fn params() -> impl Strategy<Value = Oscillator> {
    (0.2f64..5.0, 0.0f64..50.0, 0.0f64..500.0, 0.02f64..0.98)
        .prop_map(|(m, c, k, a)| Oscillator::new(m, c, k, a).unwrap())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn values_at_zero(p in params()) {
        let g = Green::new(p).unwrap();
        prop_assert_eq!(g.eval(0.0, Kernel::G).unwrap(), 0.0);
        prop_assert_eq!(g.eval(0.0, Kernel::DG).unwrap(), 1.0 / p.m());
        prop_assert_eq!(g.eval(0.0, Kernel::D2G).unwrap(), 0.0);
        prop_assert_eq!(g.eval(0.0, Kernel::IntegralG).unwrap(), 0.0);
        prop_assert_eq!(g.eval(0.0, Kernel::CaputoH).unwrap(), 0.0);
    }

    #[test]
    fn small_t_asymptotics(p in params()) {
        let g = Green::new(p).unwrap();
        let (m, c, k, a) = (p.m(), p.c(), p.k(), p.alpha());
        let t = 1e-3 / g.s_plus().max(1e-300);
        let asym = t / m - c * t.powf(3.0 - a) / (m * m * gamma(4.0 - a)) - k * t.powi(3) / (6.0 * m * m);
        let v = g.eval(t, Kernel::G).unwrap();
        prop_assert!(((v - asym) / v).abs() <= SMALL_T_G, "G {v:e} vs {asym:e}");
        let asym2 = -c * t.powf(1.0 - a) / (m * m * gamma(2.0 - a)) - k * t / (m * m);
        let v2 = g.eval(t, Kernel::D2G).unwrap();
        if asym2 != 0.0 {
            prop_assert!(((v2 - asym2) / asym2).abs() <= SMALL_T_D2G, "G'' {v2:e} vs {asym2:e}");
        }
        let asym1 = 1.0 / m - c * t.powf(2.0 - a) / (m * m * gamma(3.0 - a));
        let v1 = g.eval(t, Kernel::DG).unwrap();
        prop_assert!(((v1 - asym1) / v1).abs() <= SMALL_T_G, "G' {v1:e} vs {asym1:e}");
    }

    #[test]
    fn kernel_identity(p in params(), t in 0.001f64..60.0) {
        // s·(1/(sP))·P = 1  ⇒  m G' + c H + k ∫G = 1
        let g = Green::new(p).unwrap();
        let dg = p.m() * g.eval(t, Kernel::DG).unwrap();
        let h = p.c() * g.eval(t, Kernel::CaputoH).unwrap();
        let ig = p.k() * g.eval(t, Kernel::IntegralG).unwrap();
        let scale = dg.abs() + h.abs() + ig.abs();
        prop_assert!((dg + h + ig - 1.0).abs() <= F64_IDENTITY * scale.max(1.0), "{dg} + {h} + {ig}");
    }

    #[test]
    fn one_zero_on_the_principal_sheet(p in params()) {
        prop_assert_eq!(principal_zero_count(&p).unwrap(), usize::from(p.c() > 0.0 || p.k() > 0.0));
    }
}

#[test]
fn zero_count_in_hard_corners() {
    for &(m, c, k, a) in &[
        (1.0, 20.0, 400.0, 0.785),
        (1.0, 10.0, 1.0, 0.05),
        (1.0, 10.0, 1.0, 0.95),
        (1.0, 1e3, 1.0, 0.99),
        (1.0, 1.0, 0.0, 0.5),
        (1.0, 1e-6, 1.0, 0.5),
    ] {
        assert_eq!(
            principal_zero_count(&Oscillator::new(m, c, k, a).unwrap()).unwrap(),
            1,
            "{m} {c} {k} {a}"
        );
    }
}

/// Classical damped oscillator `m y'' + c y' + k y`: G, G', G''.
fn classical(m: f64, c: f64, k: f64, t: f64) -> [f64; 3] {
    let z = c / (2.0 * m);
    let w = (k / m - z * z).sqrt();
    let e = (-z * t).exp();
    let (s, co) = (w * t).sin_cos();
    let g = e * s / (m * w);
    let dg = e * (w * co - z * s) / (m * w);
    let d2g = e * ((z * z - w * w) * s - 2.0 * z * w * co) / (m * w);
    [g, dg, d2g]
}

#[test]
fn alpha_to_one_limit() {
    let (m, c, k) = (1.0, 1.0, 4.0);
    let ts: Vec<f64> = (1..=200).map(|i| 0.05 * f64::from(i)).collect();
    let mut errs = Vec::new();
    for eps in [1e-3, 1e-4, 1e-5] {
        let g = Green::new(Oscillator::new(m, c, k, 1.0 - eps).unwrap()).unwrap();
        let mut worst = 0.0f64;
        for (ki, kern) in [Kernel::G, Kernel::DG, Kernel::D2G].into_iter().enumerate() {
            let max = ts
                .iter()
                .map(|&t| classical(m, c, k, t)[ki].abs())
                .fold(0.0, f64::max);
            for &t in &ts {
                let e = (g.eval(t, kern).unwrap() - classical(m, c, k, t)[ki]).abs() / max;
                worst = worst.max(e);
            }
        }
        errs.push(worst);
    }
    // the difference is O(1 − α): it shrinks tenfold with 1 − α
    assert!(
        errs[1] < 0.2 * errs[0] && errs[2] < 0.2 * errs[1],
        "{errs:?}"
    );
    assert!(errs[2] < 1e-4, "{errs:?}");
}

#[test]
fn batch_is_identical_for_any_thread_count() {
    let g = Green::new(Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4).unwrap())
        .unwrap();
    let ts: Vec<f64> = (0..5000).map(|i| 0.01 * f64::from(i)).collect();
    for kern in Kernel::ALL {
        let seq = g.eval_batch(&ts, kern, Parallelism::Sequential).unwrap();
        for threads in [1, 2, 3] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let par = pool
                .install(|| g.eval_batch(&ts, kern, Parallelism::Rayon))
                .unwrap();
            assert!(
                seq.iter()
                    .zip(&par)
                    .all(|(a, b)| a.to_bits() == b.to_bits())
            );
        }
        for (t, v) in ts.iter().zip(&seq) {
            assert_eq!(v.to_bits(), g.eval(*t, kern).unwrap().to_bits());
        }
    }
}

#[test]
fn long_times_stay_accurate_relative_to_the_tail() {
    // 1000 periods (2π/21.48 each) and beyond; the tail is G ~ −c t^{−1−α}/(k² Γ(−α))
    let g = Green::new(Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4).unwrap())
        .unwrap();
    let a = std::f64::consts::FRAC_PI_4;
    for t in [300.0, 1e3, 1e5, 1e8] {
        let v = g.eval(t, Kernel::G).unwrap();
        let lead = -20.0 * t.powf(-1.0 - a) / (400.0f64.powi(2) * gamma(-a));
        // next asymptotic term is O(t^{−α}) relative
        assert!(
            ((v - lead) / lead).abs() < 5.0 * t.powf(-a),
            "t={t}: {v:e} vs {lead:e}"
        );
    }
    assert!(g.t_max() > 1e10);
}

#[test]
fn evaluators_are_send_sync_clone() {
    fn check<T: Send + Sync + Clone>() {}
    check::<Green>();
    check::<fracosc_green::mp::OscillatorMp>();
    check::<fracosc_green::mp::MpValue>();
}
