//! The two exact representations against each other (arbitrary precision), and the f64
//! evaluator against arbitrary precision on a parameter grid.

use crate::tolerance::*;
use fracosc_green::mp::{self, Method, OscillatorMp};
use fracosc_green::{Green, Kernel, Oscillator};
use rug::Float;

const SETS: [(f64, f64, f64, f64); 9] = [
    (1.0, 20.0, 400.0, 0.785),
    (1.0, 10.0, 1.0, 0.3),
    (1.0, 1.0, 0.0, 0.5),
    (2.0, 0.0, 3.0, 0.5),
    (1.0, 0.01, 1.0, 0.95),
    (1.0, 100.0, 1.0, 0.05),
    (3.0, 2.0, 0.5, 0.9),
    (1.0, 5.0, 4.0, 0.99),
    // k ≪ damping scale: 1/k cancels against the cut in ∫G
    (1.0, 1.0, 1e-12, 0.5),
];

#[test]
fn series_and_poles_cut_agree() {
    let digits = 50;
    for &(m, c, k, a) in &SETS {
        let p = OscillatorMp::from_f64(&Oscillator::new(m, c, k, a).unwrap());
        for t in [0.01, 0.3, 1.0] {
            let tt = Float::with_val(53, t);
            for kern in Kernel::ALL {
                let s = mp::eval(&p, &tt, kern, digits, Method::Series).unwrap();
                let q = mp::eval(&p, &tt, kern, digits, Method::PolesCut).unwrap();
                assert_eq!(s.method_used, Method::Series);
                assert_eq!(q.method_used, Method::PolesCut);
                let rel = (Float::with_val(300, &s.value - &q.value) / &q.value)
                    .to_f64()
                    .abs();
                assert!(
                    rel <= mp_rel(digits),
                    "{m} {c} {k} {a} {} t={t}: rel {rel:e}",
                    kern.name()
                );
            }
        }
    }
}

#[test]
fn f64_agrees_with_arbitrary_precision() {
    let ts = [0.001, 0.01, 0.1, 0.3, 1.0, 3.0, 10.0, 50.0, 300.0];
    let mut worst = 0.0f64;
    for &(m, c, k, a) in &SETS {
        let p = Oscillator::new(m, c, k, a).unwrap();
        let g = Green::new(p).unwrap();
        let pm = OscillatorMp::from_f64(&p);
        for kern in Kernel::ALL {
            let vals: Vec<(f64, f64, f64)> = ts
                .iter()
                .map(|&t| {
                    (
                        t,
                        g.eval(t, kern).unwrap(),
                        mp::eval(&pm, &Float::with_val(53, t), kern, 20, Method::Auto)
                            .unwrap()
                            .value
                            .to_f64(),
                    )
                })
                .collect();
            let max = vals.iter().map(|v| v.2.abs()).fold(0.0, f64::max);
            for (t, v, r) in vals {
                // the f64 contract: relative to max(|G(t)|, max|G|/100)
                let e = (v - r).abs() / r.abs().max(max / 100.0);
                let allowed = if t <= 50.0 { F64_CONTRACT } else { F64_LONG_T };
                worst = worst.max(e);
                assert!(
                    e <= allowed,
                    "{m} {c} {k} {a} {} t={t}: {v:e} vs {r:e}: {e:e} > {allowed:e}",
                    kern.name()
                );
            }
        }
    }
    eprintln!("f64 vs rug on the grid: worst {worst:.1e} of max(|G|, max|G|/100)");
}

#[test]
fn paper_targets_digits() {
    // 30 digits at t = 50 and 100 digits at t = 10 (the paper's case), checked by the two
    // representations at higher precision
    let p = crate::reference::paper_mp(512);
    for (t, d) in [(50.0, 30), (10.0, 100)] {
        let tt = Float::with_val(64, t);
        let v = mp::eval(&p, &tt, Kernel::G, d, Method::Auto).unwrap();
        let w = mp::eval(&p, &tt, Kernel::G, d + 20, Method::PolesCut).unwrap();
        let rel = (Float::with_val(600, &v.value - &w.value) / &w.value)
            .to_f64()
            .abs();
        assert!(rel <= mp_rel(d), "t={t}: rel {rel:e}");
    }
}
