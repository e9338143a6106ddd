//! The exponential-sum kernel [`ExpSum`] against the f64 evaluator [`Green::eval`] (an
//! independent representation for `t < 1/s₊`, where `Green` sums the double series, and the
//! same zero but a different cut rule beyond): `G` and `G'` on `[0, T]` to `1e-13` of their
//! largest value, over a seeded sample of oscillators with `0 < α < 2`, `k = 0`, small `c`
//! and `α` near 1 included; the Caputo kernel `H` against `Green`'s as well.

use fracosc_green::expsum::{Deriv, Shape, shape_of};
use fracosc_green::{Error, ExpSum, Green, Kernel, Oscillator};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};

fn params() -> impl Strategy<Value = Oscillator> {
    let m = (-1.0f64..1.0).prop_map(|e| 10f64.powf(e));
    let c = prop_oneof![
        3 => (-2.0f64..2.0).prop_map(|e| 10f64.powf(e)),
        1 => (-4.0f64..-2.0).prop_map(|e| 10f64.powf(e)),
    ];
    let k = prop_oneof![
        3 => (-2.0f64..3.0).prop_map(|e| 10f64.powf(e)),
        1 => Just(0.0),
    ];
    let a = prop_oneof![
        4 => 0.02f64..1.98,
        1 => (-6.0f64..-2.0).prop_map(|e| 1.0 - 10f64.powf(e)),
        1 => (-6.0f64..-2.0).prop_map(|e| 1.0 + 10f64.powf(e)),
        1 => Just(1.0),
    ];
    (m, c, k, a).prop_map(|(m, c, k, a)| Oscillator::new(m, c, k, a).expect("accepted"))
}

/// The largest `|G|`, `|G'|` and the worst differences over `n + 1` points of `[0, T]`.
fn compare(p: Oscillator, horizon: f64, n: usize) -> Result<[f64; 4], Error> {
    let g = Green::new(p)?;
    let es = g.exp_sum(horizon)?;
    let (mut gmax, mut dgmax, mut eg, mut edg) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for i in 0..=n {
        let t = horizon * i as f64 / n as f64;
        let (a, da) = (g.eval(t, Kernel::G)?, g.eval(t, Kernel::DG)?);
        let (b, db) = es.eval_pair_checked(t)?;
        gmax = gmax.max(a.abs());
        dgmax = dgmax.max(da.abs());
        eg = eg.max((a - b).abs());
        edg = edg.max((da - db).abs());
    }
    Ok([gmax, dgmax, eg, edg])
}

/// Errors `Green` may give for a valid oscillator (the comparison is then void).
fn refused(e: &Error) -> bool {
    matches!(
        e,
        Error::NotConverged { .. } | Error::TooExpensive { .. } | Error::TimeTooLarge { .. }
    )
}

proptest! {
    #![proptest_config(Config {
        cases: 96,
        rng_seed: RngSeed::Fixed(0x6733_0e57),
        max_shrink_iters: 100,
        ..Config::default()
    })]

    #[test]
    fn exp_sum_reproduces_green_for_g_and_dg(p in params(), periods in 0.5f64..20.0) {
        // T spans a number of the oscillator's own time scales
        let scale = if p.k() > 0.0 {
            (p.m() / p.k()).sqrt()
        } else {
            (p.m() / p.c()).powf(1.0 / (2.0 - p.alpha()))
        };
        let horizon = (periods * scale).min(50.0);
        match compare(p, horizon, 80) {
            Ok([gmax, dgmax, eg, edg]) => {
                prop_assert!(eg <= 1e-13 * gmax, "{p:?} T = {horizon}: |dG| = {eg:e}, max|G| = {gmax:e}");
                prop_assert!(edg <= 1e-13 * dgmax, "{p:?} T = {horizon}: |dG'| = {edg:e}, max|G'| = {dgmax:e}");
            }
            Err(e) => prop_assert!(refused(&e), "{p:?}: {e}"),
        }
    }
}

#[test]
fn both_constructors_give_the_same_sum() {
    for (m, c, k, a) in [
        (1.0, 20.0, 400.0, 0.785),
        (1.0, 1.0, 1.0, 1.5),
        (2.0, 0.5, 0.0, 0.3),
    ] {
        let p = Oscillator::new(m, c, k, a).unwrap();
        let a = ExpSum::new(&p, 5.0).unwrap();
        let b = Green::new(p).unwrap().exp_sum(5.0).unwrap();
        // the same zero (f64 Newton against its 128-bit refinement) and lattice
        assert!((a.s1 - b.s1).norm() <= 4.0 * f64::EPSILON * b.s1.norm());
        assert_eq!(a.r.len(), b.r.len());
        for t in [0.0, 0.01, 0.3, 2.0, 5.0] {
            let (x, y) = (a.eval_pair(t), b.eval_pair(t));
            assert!(
                (x.0 - y.0).abs() <= 1e-15 && (x.1 - y.1).abs() <= 1e-14,
                "{p:?} {t}"
            );
        }
    }
}

#[test]
fn caputo_kernel_matches_green() {
    for (m, c, k, a) in [
        (1.0, 20.0, 400.0, 0.785),
        (1.0, 1.0, 1.0, 1.5),
        (1.0, 0.3, 2.0, 0.05),
    ] {
        let p = Oscillator::new(m, c, k, a).unwrap();
        let g = Green::new(p).unwrap();
        let es = g.exp_sum(10.0).unwrap();
        let mut hmax = 0.0f64;
        let mut err = 0.0f64;
        for i in 1..=100 {
            let t = 0.1 * f64::from(i);
            let h = g.eval(t, Kernel::CaputoH).unwrap();
            hmax = hmax.max(h.abs());
            err = err.max((h - es.eval_h(t)).abs());
            assert!(es.eval_h_bound(t) > 0.0);
        }
        assert!(err <= 1e-13 * hmax, "{p:?}: {err:e} of {hmax:e}");
    }
}

#[test]
fn shapes_and_closed_modes() {
    // free mass: G = t/m exactly, one double mode
    let free = Oscillator::new(2.0, 0.0, 0.0, 0.5).unwrap();
    assert_eq!(shape_of(&free), Shape::DoublePole);
    let es = ExpSum::new(&free, 10.0).unwrap();
    assert!((es.eval(3.0, Deriv::G) - 1.5).abs() < 1e-15);
    assert!((es.eval(3.0, Deriv::D1) - 0.5).abs() < 1e-15);
    // k = 0, 1 < α < 2: no exponential sum, Green's values
    let grow = Oscillator::new(1.0, 1.0, 0.0, 1.5).unwrap();
    assert_eq!(shape_of(&grow), Shape::Growing);
    let es = ExpSum::new(&grow, 10.0).unwrap();
    let g = es.green().expect("kept evaluator");
    assert_eq!(
        es.eval_pair_checked(2.0).unwrap().0,
        g.eval(2.0, Kernel::G).unwrap()
    );
    // overdamped α = 1: e^{-t} − e^{-2t} for m = 1, c = 3, k = 2
    let over = Oscillator::new(1.0, 3.0, 2.0, 1.0).unwrap();
    let es = ExpSum::new(&over, 10.0).unwrap();
    for t in [0.1f64, 1.0, 5.0] {
        let exact = (-t).exp() - (-2.0 * t).exp();
        assert!((es.eval(t, Deriv::G) - exact).abs() < 1e-16, "{t}");
    }
    assert!(ExpSum::new(&over, f64::NAN).unwrap_err().is_bad_input());
}
