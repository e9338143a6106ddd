//! Cross-crate check: for k = 0 the Green's function (poles + branch cut, fracosc-green) is
//! the paper's Eq. 12, `G = (1/m) t E_{2−α,2}(−(c/m) t^{2−α})`, with the Mittag-Leffler
//! function from fracosc-special; likewise `G' = (1/m) E_{2−α,1}(−(c/m) t^{2−α})`.

use crate::tolerance::{EQ12_DG_ABS_OVER_INV_M, EQ12_G_ABS_OVER_MAX};
use fracosc::{Kernel, Oscillator, Parallelism};
use num_complex::Complex64;

#[test]
fn k_zero_green_is_eq_12() {
    for (m, c, alpha) in [
        (1.0, 20.0, std::f64::consts::FRAC_PI_4),
        (2.0, 3.0, 0.3),
        (0.5, 1.0, 0.9),
    ] {
        let osc = Oscillator::new(m, c, 0.0, alpha).expect("valid");
        let t: Vec<f64> = (1..=40).map(|i| f64::from(i) * 0.25).collect();
        let g = fracosc::green(&osc, Kernel::G, &t, Parallelism::Sequential).expect("G");
        let dg = fracosc::green(&osc, Kernel::DG, &t, Parallelism::Sequential).expect("G'");
        let gmax = g.iter().map(|v| v.abs()).fold(0.0, f64::max);
        for (i, &ti) in t.iter().enumerate() {
            let z = Complex64::new(-(c / m) * ti.powf(2.0 - alpha), 0.0);
            let e2 = fracosc::special::ml(2.0 - alpha, 2.0, z)
                .expect("E_{2-a,2}")
                .re;
            let e1 = fracosc::special::ml(2.0 - alpha, 1.0, z)
                .expect("E_{2-a,1}")
                .re;
            let (g12, dg12) = (ti * e2 / m, e1 / m);
            assert!(
                (g[i] - g12).abs() <= EQ12_G_ABS_OVER_MAX * gmax,
                "G({ti}) = {} vs Eq. 12 {g12}",
                g[i]
            );
            assert!(
                (dg[i] - dg12).abs() <= EQ12_DG_ABS_OVER_INV_M / m,
                "G'({ti}) = {} vs Eq. 12 {dg12}",
                dg[i]
            );
        }
    }
}
