//! The quadrature's stepping over a time grid: against the closed form (harmonic and
//! exponential forces written as formulas), against the per-point quadrature for forces
//! without closed form, over random oscillators 0 < α < 2; thread independence; any order of
//! the output times.

use fracosc_response::{
    Force, HarmonicKind, InitialConditions, Method, Oscillator, Parallelism, QuadratureGrid,
    QuadratureOptions, Response, solve,
};
use proptest::prelude::*;

fn quad(grid: QuadratureGrid) -> Method {
    Method::Quadrature(QuadratureOptions::new(1e-15).unwrap().with_grid(grid))
}

fn grid(t_max: f64, n: usize) -> Vec<f64> {
    (0..n).map(|i| i as f64 * t_max / (n - 1) as f64).collect()
}

fn run(osc: &Oscillator, f: &Force, m: &Method, t: &[f64]) -> Response {
    solve(osc, &InitialConditions::rest(), f, m, t, Parallelism::Rayon).unwrap()
}

/// Largest `|a − b|` relative to `max|a|`, and whether every difference is within the two
/// error estimates.
fn compare(a: &[f64], ea: &[f64], b: &[f64], eb: &[f64]) -> (f64, bool) {
    let scale = a
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .max(f64::MIN_POSITIVE);
    let mut worst: f64 = 0.0;
    let mut covered = true;
    for i in 0..a.len() {
        let d = (a[i] - b[i]).abs();
        worst = worst.max(d / scale);
        covered &= d <= ea[i] + eb[i] + 4.0 * f64::EPSILON * scale;
    }
    (worst, covered)
}

fn check_against_closed_form(osc: &Oscillator, closed: &Force, formula: &str, t: &[f64]) {
    let exact = run(osc, closed, &Method::ClosedForm, t);
    let f = Force::formula(formula).unwrap();
    let st = run(osc, &f, &quad(QuadratureGrid::Stepping), t);
    let (ey, cy) = compare(&exact.y, &exact.y_error, &st.y, &st.y_error);
    let (ed, cd) = compare(&exact.ydot, &exact.ydot_error, &st.ydot, &st.ydot_error);
    assert!(
        ey <= 1e-12 && ed <= 1e-12,
        "{osc:?} {formula}: y {ey:e}, ydot {ed:e}"
    );
    assert!(
        cy && cd,
        "{osc:?} {formula}: estimate does not cover the difference"
    );
}

#[test]
fn harmonic_and_exponential_formulas_match_the_closed_form() {
    let cases = [
        // the paper's oscillator, Fig. 4's horizon
        (1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4, 3.0, 2.0, 201),
        // 1.5 Hz on a 1 Hz oscillator, light fractional damping
        (1.0, 0.5, 39.5, 0.5, 3.0 * std::f64::consts::PI, 50.0, 501),
        // Bagley–Torvik
        (1.0, 1.0, 1.0, 1.5, 2.0, 100.0, 1001),
        // the classical limit, under- and over-damped
        (1.0, 0.4, 4.0, 1.0, 1.7, 30.0, 301),
        (1.0, 5.0, 1.0, 1.0, 0.7, 30.0, 301),
        // small and large α
        (2.0, 3.0, 50.0, 0.02, 4.0, 10.0, 101),
        (0.5, 0.3, 2.0, 1.97, 1.0, 40.0, 401),
    ];
    for (m, c, k, a, om, t_max, n) in cases {
        let osc = Oscillator::new(m, c, k, a).unwrap();
        let t = grid(t_max, n);
        check_against_closed_form(
            &osc,
            &Force::harmonic(HarmonicKind::Sin, om, 1.0).unwrap(),
            &format!("sin({om:?}*t)"),
            &t,
        );
        check_against_closed_form(
            &osc,
            &Force::exp(std::f64::consts::E, -0.3, 0.0).unwrap(),
            "exp(-0.3*t)",
            &t,
        );
    }
}

#[test]
fn the_critically_damped_double_mode_matches_the_closed_form() {
    // α = 1, c² = 4 m k: G = t e^{−γt}/m
    let osc = Oscillator::new(1.0, 2.0, 1.0, 1.0).unwrap();
    let t = grid(20.0, 201);
    check_against_closed_form(
        &osc,
        &Force::harmonic(HarmonicKind::Cos, 1.3, 1.0).unwrap(),
        "cos(1.3*t)",
        &t,
    );
}

#[test]
fn forces_without_closed_form_match_the_per_point_quadrature() {
    let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4).unwrap();
    let t = grid(2.0, 41);
    for formula in [
        "t*exp(-t)*sin(3*t)",
        "sqrt(t)",
        "abs(sin(5*t))",
        "1/(1+t^2)",
    ] {
        let f = Force::formula(formula).unwrap();
        let pp = run(&osc, &f, &quad(QuadratureGrid::PerPoint), &t);
        let st = run(&osc, &f, &quad(QuadratureGrid::Stepping), &t);
        let (ey, cy) = compare(&pp.y, &pp.y_error, &st.y, &st.y_error);
        let (ed, cd) = compare(&pp.ydot, &pp.ydot_error, &st.ydot, &st.ydot_error);
        assert!(
            ey <= 1e-12 && ed <= 1e-12,
            "{formula}: y {ey:e}, ydot {ed:e}"
        );
        assert!(cy && cd, "{formula}: estimates do not cover the difference");
    }
}

#[test]
fn the_result_does_not_depend_on_threads_or_the_order_of_times() {
    let osc = Oscillator::new(1.0, 0.5, 1.0, 0.5).unwrap();
    let f = Force::formula("sin(2*t)*exp(-0.05*t)").unwrap();
    let t = grid(100.0, 1001);
    let m = quad(QuadratureGrid::Stepping);
    let ic = InitialConditions::rest();
    let a = solve(&osc, &ic, &f, &m, &t, Parallelism::Sequential).unwrap();
    let b = solve(&osc, &ic, &f, &m, &t, Parallelism::Rayon).unwrap();
    assert_eq!(a.y, b.y);
    assert_eq!(a.ydot, b.ydot);
    assert_eq!(a.y_error, b.y_error);
    // reversed, with duplicates: the same values at the same times
    let mut rev: Vec<f64> = t.iter().rev().copied().collect();
    rev.push(50.0);
    rev.push(0.0);
    let r = solve(&osc, &ic, &f, &m, &rev, Parallelism::Rayon).unwrap();
    for (i, &ti) in rev.iter().enumerate() {
        let j = t.iter().position(|&x| x == ti).unwrap();
        assert_eq!(r.y[i], a.y[j], "t = {ti}");
    }
}

#[test]
fn uneven_times_match_the_per_point_quadrature() {
    let osc = Oscillator::new(1.0, 1.0, 10.0, 0.7).unwrap();
    let f = Force::formula("cos(t)^2").unwrap();
    let t: Vec<f64> = (1..=30).map(|i| (i as f64).powf(1.5) / 10.0).collect();
    let pp = run(&osc, &f, &quad(QuadratureGrid::PerPoint), &t);
    let st = run(&osc, &f, &quad(QuadratureGrid::Stepping), &t);
    let (ey, cy) = compare(&pp.y, &pp.y_error, &st.y, &st.y_error);
    assert!(ey <= 1e-12 && cy, "{ey:e}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]
    /// Random oscillators over 0 < α < 2 and a harmonic load: stepping against the closed form.
    #[test]
    fn random_oscillators_match_the_closed_form(
        alpha in 0.01f64..1.99,
        lm in -1.0f64..1.0,
        lc in -2.0f64..2.0,
        lk in -1.0f64..2.0,
        om in 0.1f64..5.0,
    ) {
        let osc = Oscillator::new(10f64.powf(lm), 10f64.powf(lc), 10f64.powf(lk), alpha).unwrap();
        let t = grid(20.0, 81);
        let exact = run(&osc, &Force::harmonic(HarmonicKind::Cos, om, 1.0).unwrap(), &Method::ClosedForm, &t);
        let st = run(&osc, &Force::formula(&format!("cos({om:?}*t)")).unwrap(), &quad(QuadratureGrid::Stepping), &t);
        let (ey, cy) = compare(&exact.y, &exact.y_error, &st.y, &st.y_error);
        let (ed, cd) = compare(&exact.ydot, &exact.ydot_error, &st.ydot, &st.ydot_error);
        prop_assert!(ey <= 1e-12 && ed <= 1e-12, "y {:e} ydot {:e}", ey, ed);
        prop_assert!(cy && cd);
    }
}

#[test]
fn a_rectangular_pulse_matches_two_step_responses() {
    // f = 8 (t ≤ 1): y(t) = 8 (S(t) − S(t − 1)) with S the closed-form step response
    let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4).unwrap();
    let one = Force::exp(std::f64::consts::E, 0.0, 0.0).unwrap();
    for t in [grid(2.0, 41), grid(2.0, 37)] {
        let s = run(&osc, &one, &Method::ClosedForm, &t);
        let shifted: Vec<f64> = t.iter().map(|&x| (x - 1.0).max(0.0)).collect();
        let s1 = run(&osc, &one, &Method::ClosedForm, &shifted);
        let exact: Vec<f64> = (0..t.len()).map(|i| 8.0 * (s.y[i] - s1.y[i])).collect();
        let e_exact: Vec<f64> = (0..t.len())
            .map(|i| 8.0 * (s.y_error[i] + s1.y_error[i]))
            .collect();
        let st = run(
            &osc,
            &Force::formula("8*heaviside(1-t)").unwrap(),
            &quad(QuadratureGrid::Stepping),
            &t,
        );
        let (ey, cy) = compare(&exact, &e_exact, &st.y, &st.y_error);
        assert!(ey <= 1e-12 && cy, "{} points: {ey:e}", t.len());
    }
}
