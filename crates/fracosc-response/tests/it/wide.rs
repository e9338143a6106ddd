//! Responses for `1 < α < 2` and `α = 1`: the Bagley–Torvik equation with its exact solution,
//! the closed forms against fracosc-green's evaluator, the Caputo `y1` term against the
//! arbitrary-precision path.

use crate::allowance::{ALLOWANCE_GREEN, BAGLEY_TORVIK, WIDE_MP};
use fracosc_green::{Green, Kernel, Oscillator};
use fracosc_response::*;
use rug::Float;

/// `y'' + D^{3/2} y + y = 1 + t`, Caputo `y(0) = y'(0) = 1`, has the exact solution
/// `y = 1 + t` (`D^{3/2}` of a linear function vanishes).
#[test]
fn bagley_torvik_reproduces_one_plus_t() {
    let osc = Oscillator::new(1.0, 1.0, 1.0, 1.5).unwrap();
    let ic = InitialConditions::new(1.0, 1.0, Derivative::Caputo).unwrap();
    let f = Force::formula("1 + t").unwrap();
    let t: Vec<f64> = (0..=200).map(|i| f64::from(i) * 0.1).collect();
    let r = solve(&osc, &ic, &f, &Method::Auto, &t, Parallelism::Sequential).unwrap();
    let mut worst = 0.0f64;
    for (i, &ti) in t.iter().enumerate() {
        let e = (r.y[i] - (1.0 + ti)).abs();
        let ed = (r.ydot[i] - 1.0).abs();
        worst = worst.max(e);
        assert!(
            e <= BAGLEY_TORVIK && ed <= BAGLEY_TORVIK,
            "t={ti}: y {} ydot {}",
            r.y[i],
            r.ydot[i]
        );
        assert!(
            e <= r.y_error[i].max(BAGLEY_TORVIK),
            "t={ti}: error {e:e} over its estimate"
        );
    }
    println!(
        "Bagley-Torvik on [0, 20]: worst |y - (1 + t)| = {worst:e} ({})",
        r.method.name()
    );
}

/// The closed-form free responses are `G`, `G'`, `G''`: against fracosc-green for `α > 1` and
/// the underdamped `α = 1`.
#[test]
fn closed_forms_agree_with_green_beyond_alpha_one() {
    for (m, c, k, a) in [
        (1.0, 1.0, 1.0, 1.5),
        (1.0, 20.0, 400.0, 1.25),
        (2.0, 0.3, 5.0, 1.9),
        (1.0, 0.5, 4.0, 1.0),
        (0.5, 3.0, 10.0, 1.05),
    ] {
        let osc = Oscillator::new(m, c, k, a).unwrap();
        let green = Green::new(osc).unwrap();
        let t: Vec<f64> = (0..=100).map(|i| f64::from(i) * 0.2).collect();
        let r = solve(
            &osc,
            &InitialConditions::new(0.0, 1.0 / m, Derivative::RiemannLiouville).unwrap(),
            &Force::none(),
            &Method::ClosedForm,
            &t,
            Parallelism::Sequential,
        )
        .unwrap();
        let g = green
            .eval_batch(&t, Kernel::G, Parallelism::Sequential)
            .unwrap();
        let dg = green
            .eval_batch(&t, Kernel::DG, Parallelism::Sequential)
            .unwrap();
        let max = g.iter().map(|x| x.abs()).fold(0.0, f64::max);
        let maxd = dg.iter().map(|x| x.abs()).fold(0.0, f64::max);
        for i in 0..t.len() {
            assert!(
                (r.y[i] - g[i]).abs() <= ALLOWANCE_GREEN * max,
                "{a} t={}",
                t[i]
            );
            assert!(
                (r.ydot[i] - dg[i]).abs() <= ALLOWANCE_GREEN * maxd,
                "{a} t={}",
                t[i]
            );
        }
    }
}

/// The Caputo response for `1 < α < 2` with both initial values and a harmonic force, f64
/// against the arbitrary-precision path at 25 digits.
#[test]
fn caputo_beyond_alpha_one_matches_arbitrary_precision() {
    let fl = |x: f64| Float::with_val(64, x);
    for (m, c, k, a, y0, y1) in [
        (1.0, 1.0, 1.0, 1.5, 1.0, 1.0),
        (1.0, 2.0, 10.0, 1.3, 0.0, 2.0),
        (2.0, 0.5, 3.0, 1.8, -1.0, 0.5),
    ] {
        let osc = Oscillator::new(m, c, k, a).unwrap();
        let ic = InitialConditions::new(y0, y1, Derivative::Caputo).unwrap();
        let t: Vec<f64> = vec![0.3, 1.0, 2.5, 6.0];
        let f = Force::harmonic(HarmonicKind::Sin, 1.3, 0.7).unwrap();
        let r = solve(
            &osc,
            &ic,
            &f,
            &Method::ClosedForm,
            &t,
            Parallelism::Sequential,
        )
        .unwrap();
        let om = OscillatorMp::new(fl(m), fl(c), fl(k), fl(a)).unwrap();
        let fm = ForceMp::harmonic(HarmonicKind::Sin, fl(1.3), fl(0.7)).unwrap();
        let ts: Vec<Float> = t.iter().map(|&x| fl(x)).collect();
        let rm = solve_mp(&om, &fl(y0), &fl(y1), Derivative::Caputo, &fm, &ts, 25).unwrap();
        let ymax = rm.y.iter().map(|v| v.to_f64().abs()).fold(0.0, f64::max);
        for i in 0..t.len() {
            let e = (r.y[i] - rm.y[i].to_f64()).abs();
            let ed = (r.ydot[i] - rm.ydot[i].to_f64()).abs();
            assert!(
                e <= WIDE_MP * ymax && e <= r.y_error[i] + 1e-300,
                "{a} t={}: {e:e} est {:e}",
                t[i],
                r.y_error[i]
            );
            assert!(
                ed <= r.ydot_error[i] + 1e-300,
                "{a} t={}: ydot {ed:e} est {:e}",
                t[i],
                r.ydot_error[i]
            );
        }
    }
}

#[test]
fn cases_without_a_zero_pair_are_answered() {
    // Caputo free responses from y(0) = 1: k = 0, α = 3/2 stays at 1; the over-damped
    // classical y = (r₂ e^{r₁t} − r₁ e^{r₂t})/(r₂ − r₁); critical y = (1 + t) e^{−t}
    let ic = InitialConditions::new(1.0, 0.0, Derivative::Caputo).unwrap();
    let t = 1.0f64;
    let (r1, r2) = (-1.5 - 1.25f64.sqrt(), -1.5 + 1.25f64.sqrt());
    for (m, c, k, a, want) in [
        (1.0, 1.0, 0.0, 1.5, 1.0),
        (
            1.0,
            3.0,
            1.0,
            1.0,
            (r2 * (r1 * t).exp() - r1 * (r2 * t).exp()) / (r2 - r1),
        ),
        (1.0, 2.0, 1.0, 1.0, (1.0 + t) * (-t).exp()),
    ] {
        let osc = Oscillator::new(m, c, k, a).unwrap();
        let r = solve(
            &osc,
            &ic,
            &Force::none(),
            &Method::Auto,
            &[t],
            Parallelism::Sequential,
        )
        .unwrap();
        assert!(
            (r.y[0] - want).abs() < 1e-15,
            "{m} {c} {k} {a}: {} vs {want}",
            r.y[0]
        );
    }
}
