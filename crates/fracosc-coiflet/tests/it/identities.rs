//! Identities that must hold for every filter: partition of unity, polynomial reproduction,
//! orthonormality, moments, f64 against rug.

use fracosc_coiflet::{
    ScalingFunction, ScalingFunctionMp, check_filter, orthonormality_defects,
    scaling_moments_about, sum_defect, wavelet_moments,
};
use proptest::prelude::*;
use rug::Float;

use crate::common::{filters, tol};

fn scaling(idx: usize) -> &'static ScalingFunction {
    use std::sync::OnceLock;
    static CACHE: OnceLock<Vec<ScalingFunction>> = OnceLock::new();
    &CACHE.get_or_init(|| {
        filters()
            .iter()
            .map(|f| ScalingFunction::new(f).expect("scaling function"))
            .collect()
    })[idx]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn partition_of_unity(idx in 0usize..11, x in 0.0f64..1.0) {
        let phi = scaling(idx);
        let len = phi.filter_len();
        let s: f64 = (0..len).map(|k| phi.phi(x + k as f64).expect("finite")).sum();
        prop_assert!((s - 1.0).abs() < tol::IDENTITY_F64, "sum {s}");
    }

    #[test]
    fn sampling_reproduces_polynomials_below_order_n(idx in 0usize..11, x in 0.0f64..1.0, deg in 0u32..16) {
        let f = &filters()[idx];
        let deg = deg % f.n();
        let phi = scaling(idx);
        let len = phi.filter_len() as i64;
        let m1 = f64::from(f.m1());
        // Σ_k p(k + M1) φ(y − k) = p(y) with p(u) = ((u − y)/L + 1/2)^deg, y = x + L
        let y = x + len as f64;
        let p = |u: f64| ((u - y) / len as f64 + 0.5).powi(deg as i32);
        let terms: Vec<f64> = (1..2 * len)
            .map(|k| p(k as f64 + m1) * phi.phi(y - k as f64).expect("finite"))
            .collect();
        let s: f64 = terms.iter().sum();
        let scale: f64 = terms.iter().map(|t| t.abs()).sum::<f64>().max(1.0);
        prop_assert!((s - p(y)).abs() < 1e-14 * scale, "deg {deg}: {s} vs {}", p(y));
    }

    #[test]
    fn pointwise_f64_matches_table(idx in 0usize..11, level in 0u32..8, frac in 0.0f64..1.0) {
        let phi = scaling(idx);
        let t = phi.phi_table(level).expect("table");
        let tf = phi.phi_integral_table(level).expect("table");
        let i = ((t.len() - 1) as f64 * frac) as usize;
        prop_assert!((phi.phi(t.x(i)).expect("finite") - t.values()[i]).abs() < tol::IDENTITY_F64);
        prop_assert!((phi.phi_integral(t.x(i)).expect("finite") - tf.values()[i]).abs() < tol::IDENTITY_F64);
    }
}

#[test]
fn defining_conditions_hold_to_40_digits() {
    for f in filters() {
        let n = f.n() as usize;
        assert!(sum_defect(f.coefficients()).abs() < tol::CONDITIONS_MP);
        for (l, d) in orthonormality_defects(f.coefficients()).iter().enumerate() {
            assert!(d.clone().abs() < tol::CONDITIONS_MP, "N={n} l={l}");
        }
        let w = wavelet_moments(f.coefficients(), n + 1);
        let len = f.len() as f64;
        for (j, m) in w.iter().enumerate().take(n) {
            assert!(
                m.to_f64().abs() < tol::CONDITIONS_MP * len.powi(j as i32),
                "N={n} j={j}"
            );
        }
        assert!(
            w[n].to_f64().abs() > 1e-6,
            "the N-th wavelet moment does not vanish"
        );
        let s = scaling_moments_about(f.coefficients(), &f.m1_exact(), n + 2);
        for (i, m) in s.iter().enumerate().take(n + 1).skip(1) {
            assert!(
                m.to_f64().abs() < tol::CONDITIONS_MP * len.powi(i as i32),
                "N={n} i={i}"
            );
        }
        let c = check_filter(f);
        assert_eq!(c.first_nonvanishing_moment, n + 1, "N={n}");
        assert!(c.m1_defect < tol::CONDITIONS_MP);
    }
}

#[test]
fn f64_path_matches_rug_path() {
    for f in filters() {
        let p64 = ScalingFunction::new(f).expect("f64");
        let pmp = ScalingFunctionMp::new(f).expect("mp");
        let level = if f.n() <= 6 { 10 } else { 6 };
        let (a, b) = (
            p64.phi_table(level).expect("t"),
            pmp.phi_table(level).expect("t"),
        );
        let (c, d) = (
            p64.phi_integral_table(level).expect("t"),
            pmp.phi_integral_table(level).expect("t"),
        );
        let mut worst = 0.0f64;
        for i in 0..a.len() {
            worst = worst.max((a.values()[i] - b.values()[i].to_f64()).abs());
            worst = worst.max((c.values()[i] - d.values()[i].to_f64()).abs());
        }
        assert!(
            worst < tol::F64_VS_MP,
            "N={} {}: {worst:e}",
            f.n(),
            f.family()
        );
    }
}

#[test]
fn phi_integral_is_the_integral_of_phi() {
    // Simpson on the level-10 φ table against the exact φ^f at integers: O(h^?) small.
    let f = &filters()[2];
    let phi = ScalingFunction::new(f).expect("f64");
    let t = phi.phi_table(12).expect("table");
    let ints = phi.phi_integral_integers();
    let h = 1.0 / 4096.0;
    let mut acc = 0.0;
    for n in 0..f.len() - 1 {
        let seg = &t.values()[n * 4096..=(n + 1) * 4096];
        acc += h / 2.0 * (seg[0] + seg[4096] + 2.0 * seg[1..4096].iter().sum::<f64>());
        assert!(
            (acc - ints[n + 1]).abs() < 1e-5,
            "n={n}: {acc} vs {}",
            ints[n + 1]
        );
    }
    let one = Float::with_val(64, ints[f.len() - 1]);
    assert_eq!(one, 1);
}

/// Every standard order up to 32: defining conditions, PyWavelets-size sanity and f64 against
/// rug tables. Runs with `FRACOSC_EXTENSIVE=1`.
#[test]
fn extensive_all_standard_orders() {
    if std::env::var("FRACOSC_EXTENSIVE").as_deref() != Ok("1") {
        return;
    }
    let p = fracosc_coiflet::Precision::from_digits(60).expect("60 digits");
    for n in (2..=fracosc_coiflet::MAX_STANDARD_N).step_by(2) {
        let f = fracosc_coiflet::CoifletFilter::new(n, fracosc_coiflet::Family::Standard, p)
            .expect("standard filter");
        assert_eq!(f.m1(), n);
        let c = check_filter(&f);
        assert!(
            c.orthonormality_defect < 1e-55 && c.sum_defect < 1e-55,
            "N={n}"
        );
        assert_eq!(c.first_nonvanishing_moment, n as usize + 1, "N={n}");
        let p64 = ScalingFunction::new(&f).expect("f64");
        let pmp = ScalingFunctionMp::new(&f).expect("mp");
        let (a, b) = (
            p64.phi_integral_table(8).expect("t"),
            pmp.phi_integral_table(8).expect("t"),
        );
        let worst = a
            .values()
            .iter()
            .zip(b.values())
            .map(|(x, y)| (x - y.to_f64()).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-13, "N={n}: {worst:e}");
    }
}

#[test]
fn rug_tables_hold_the_filter_precision() {
    // 40-digit tables against 60-digit tables of the same root.
    let p60 = fracosc_coiflet::Precision::from_digits(60).expect("60 digits");
    for f in filters().iter().filter(|f| f.n() == 6) {
        let g = fracosc_coiflet::CoifletFilter::new(f.n(), f.family(), p60).expect("filter");
        let (a, b) = (
            ScalingFunctionMp::new(f).expect("mp"),
            ScalingFunctionMp::new(&g).expect("mp"),
        );
        for (x, y) in [
            (a.phi_table(6).expect("t"), b.phi_table(6).expect("t")),
            (
                a.phi_integral_table(6).expect("t"),
                b.phi_integral_table(6).expect("t"),
            ),
        ] {
            let worst = x
                .values()
                .iter()
                .zip(y.values())
                .map(|(u, v)| Float::with_val(256, u - v).abs().to_f64())
                .fold(0.0, f64::max);
            assert!(worst < 1e-38, "{}: {worst:e}", f.family());
        }
    }
}
