//! The exponential-sum Green's function used here against `fracosc-green`'s evaluator.

use crate::allowance::ALLOWANCE_GREEN;
use fracosc_green::{Green, Kernel, Oscillator};
use fracosc_response::*;
use proptest::prelude::*;

fn mine(osc: &Oscillator, t: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let a = solve(
        osc,
        &InitialConditions::new(0.0, 1.0 / osc.m(), Derivative::RiemannLiouville).unwrap(),
        &Force::none(),
        &Method::ClosedForm,
        t,
        Parallelism::Sequential,
    )
    .unwrap();
    let b = solve(
        osc,
        &InitialConditions::new(1.0 / osc.m(), 0.0, Derivative::RiemannLiouville).unwrap(),
        &Force::none(),
        &Method::ClosedForm,
        t,
        Parallelism::Sequential,
    )
    .unwrap();
    (a.y, a.ydot, b.ydot)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]
    #[test]
    fn agrees_with_fracosc_green(alpha in 0.05f64..0.97, c in 0.01f64..200.0, kk in 0.0f64..500.0, m in 0.5f64..2.0, kzero in proptest::bool::ANY) {
        let k = if kzero { 0.0 } else { kk };
        let osc = Oscillator::new(m, c, k, alpha).unwrap();
        let green = Green::new(Oscillator::new(m, c, k, alpha).unwrap()).unwrap();
        let t: Vec<f64> = (0..=200).map(|i| i as f64 * 0.1).collect();
        let (g, dg, d2g) = mine(&osc, &t);
        // Caputo free response from y0 = 1: m G' + c H, H = L⁻¹[s^{α−1}/P]
        let yc = solve(&osc, &InitialConditions::new(1.0, 0.0, Derivative::Caputo).unwrap(), &Force::none(), &Method::ClosedForm, &t, Parallelism::Sequential).unwrap().y;
        let wc: Vec<f64> = t.iter().map(|&x| m * green.eval(x, Kernel::DG).unwrap() + c * green.eval(x, Kernel::CaputoH).unwrap()).collect();
        let scale = wc.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        for i in 0..t.len() {
            prop_assert!((yc[i] - wc[i]).abs() <= ALLOWANCE_GREEN * scale, "Caputo t={} mine {} green {}", t[i], yc[i], wc[i]);
        }
        for (kernel, v) in [(Kernel::G, &g), (Kernel::DG, &dg), (Kernel::D2G, &d2g)] {
            let w: Vec<f64> = t.iter().map(|&x| green.eval(x, kernel).unwrap()).collect();
            let scale = w.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            for i in 0..t.len() {
                let err = (v[i] - w[i]).abs();
                prop_assert!(err <= ALLOWANCE_GREEN * scale, "{kernel:?} t={} mine {} green {} (scale {scale:e})", t[i], v[i], w[i]);
            }
        }
    }
}
