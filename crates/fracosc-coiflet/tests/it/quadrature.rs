//! The sampling quadrature (corrected Eq. a6): exactness, structure and measured order.

use fracosc_coiflet::{Family, SamplingQuadrature};

use crate::common::{filter, filters};

fn smooth(t: f64) -> f64 {
    t.exp() * (3.0 * t).cos()
}

fn smooth_integral(t: f64) -> f64 {
    (t.exp() * (3.0 * (3.0 * t).sin() + (3.0 * t).cos()) - 1.0) / 10.0
}

#[test]
fn polynomials_below_order_n_are_integrated_exactly() {
    for f in filters() {
        let n = f.n() as i32;
        for j in [3u32, 5] {
            let q = SamplingQuadrature::new(f, j).expect("rule");
            for t in [0.0, 0.25, 0.3, 1.0, 1.9] {
                let r = q.rule(t).expect("t ok");
                for deg in 0..n {
                    let p = |x: f64| (x - 0.5).powi(deg);
                    let v: f64 = r
                        .nodes
                        .iter()
                        .zip(&r.weights)
                        .map(|(&x, &w)| w * p(x))
                        .sum();
                    let scale: f64 = q.step() * r.nodes.iter().map(|&x| p(x).abs()).sum::<f64>();
                    let exact =
                        ((t - 0.5f64).powi(deg + 1) - (-0.5f64).powi(deg + 1)) / f64::from(deg + 1);
                    assert!(
                        (v - exact).abs() <= 1e-14 * scale,
                        "N={n} {} j={j} t={t} deg={deg}: {v} vs {exact}",
                        f.family()
                    );
                }
            }
        }
    }
}

#[test]
fn rule_structure() {
    let f = filter(6, Family::Paper);
    let q = SamplingQuadrature::new(f, 4).expect("rule");
    assert_eq!(q.m1(), 7);
    assert_eq!(q.step(), 1.0 / 16.0);
    let r = q.rule(3.0).expect("rule");
    assert_eq!(r.first_index, 2 - 18);
    assert_eq!(r.nodes[0], q.node(r.first_index));
    assert_eq!(r.nodes[0], (2.0 - 18.0 + 7.0) / 16.0);
    let total: f64 = r.weights.iter().sum();
    assert!((total - 3.0).abs() < 1e-14);
    // interior weights are exactly the step
    let i0 = (1 - r.first_index) as usize;
    assert!(
        r.weights[i0..i0 + 10]
            .iter()
            .all(|&w| (w - 1.0 / 16.0).abs() < 1e-16)
    );
    // the last node is i = 2^j t − 1 for t on the grid
    assert_eq!(r.first_index + r.nodes.len() as i64 - 1, 47);
    assert_eq!(q.integrate(0.0, |_| 1.0).expect("t = 0"), 0.0);
}

fn max_error(q: &SamplingQuadrature) -> f64 {
    [0.3, 0.7, 1.0, 1.37, 2.0]
        .iter()
        .map(|&t| (q.integrate(t, smooth).expect("t ok") - smooth_integral(t)).abs())
        .fold(0.0, f64::max)
}

#[test]
fn order_on_a_smooth_integrand_is_at_least_n() {
    for (n, fam) in [
        (2, Family::Standard),
        (4, Family::Standard),
        (4, Family::Paper),
        (6, Family::Paper),
    ] {
        let f = filter(n, fam);
        let e3 = max_error(&SamplingQuadrature::new(f, 3).expect("rule"));
        let e6 = max_error(&SamplingQuadrature::new(f, 6).expect("rule"));
        let order = (e3 / e6).log2() / 3.0;
        assert!(
            order > f64::from(n) - 0.5,
            "N={n} {fam}: order {order} ({e3:e} -> {e6:e})"
        );
    }
}

#[test]
fn dropping_the_negative_nodes_loses_accuracy() {
    // Without the extension for τ < 0 (the sampler returning 0 there) the rule degrades:
    // the boundary extension of Eq. a5 is needed.
    let f = filter(6, Family::Paper);
    let q = SamplingQuadrature::new(f, 6).expect("rule");
    let t = 1.0;
    let good = (q.integrate(t, smooth).expect("ok") - smooth_integral(t)).abs();
    let bad = (q
        .integrate(t, |x| if x < 0.0 { 0.0 } else { smooth(x) })
        .expect("ok")
        - smooth_integral(t))
    .abs();
    assert!(bad > 1e4 * good, "{bad:e} vs {good:e}");
}

#[test]
fn order_on_a_kernel_with_a_fractional_power_is_four_minus_alpha() {
    // g(τ) = τ − τ^{3−α}/Γ(4−α) (the Green's function's start, m = c = 1), continued by τ for
    // τ < 0 as in Eq. a5; exact integral t²/2 − t^{4−α}/Γ(5−α).
    let alpha = std::f64::consts::FRAC_PI_4;
    let g34 = rug::Float::with_val(128, 4.0 - alpha).gamma().to_f64();
    let g45 = rug::Float::with_val(128, 5.0 - alpha).gamma().to_f64();
    let g = |x: f64| {
        if x < 0.0 {
            x
        } else {
            x - x.powf(3.0 - alpha) / g34
        }
    };
    let exact = 0.5 - 1.0 / g45;
    let f = filter(6, Family::Paper);
    let e6 = (SamplingQuadrature::new(f, 6)
        .expect("rule")
        .integrate(1.0, g)
        .expect("ok")
        - exact)
        .abs();
    let e10 = (SamplingQuadrature::new(f, 10)
        .expect("rule")
        .integrate(1.0, g)
        .expect("ok")
        - exact)
        .abs();
    let order = (e6 / e10).log2() / 4.0;
    assert!((order - (4.0 - alpha)).abs() < 0.05, "order {order}");
}
