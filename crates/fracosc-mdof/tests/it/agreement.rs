//! The two routes against each other on proportional systems, and n = 1 against the
//! single-oscillator solver.

use crate::allowance::{MATRIX_VS_SDOF, MODAL_VS_MATRIX, SDOF};
use crate::support::{max_abs, max_diff, model};
use fracosc_mdof::{MdofMethod, solve};
use fracosc_response::{
    Derivative, Force, HarmonicKind, InitialConditions, Method, Oscillator, Parallelism,
};
use proptest::prelude::*;

fn times() -> Vec<f64> {
    (0..=40).map(|i| 0.2 * i as f64).collect()
}

#[test]
fn one_degree_of_freedom_reproduces_the_oscillator_solver() {
    let t = times();
    for (m, deriv, force, f) in [
        (
            1.0,
            "rl",
            r#"{"harmonic": ["sin", 1.7, 0.9]}"#,
            Force::harmonic(HarmonicKind::Sin, 1.7, 0.9),
        ),
        (
            1.0,
            "caputo",
            r#"{"harmonic": ["cos", 0.4, -2]}"#,
            Force::harmonic(HarmonicKind::Cos, 0.4, -2.0),
        ),
        (1.0, "rl", "null", Ok(Force::none())),
        (4.0, "caputo", "null", Ok(Force::none())),
        (
            1.0,
            "rl",
            r#"{"expr": "exp(-t)*sin(3*t)"}"#,
            Force::formula("exp(-t)*sin(3*t)"),
        ),
    ] {
        let text = format!(
            r#"{{"alpha": 0.7, "M": [[{m}]], "C": [[{c}]], "K": [[{k}]], "y0": [0.8], "y1": [-0.4],
                "derivative": "{deriv}", "force": [{force}]}}"#,
            c = 0.9 * m,
            k = 5.0 * m
        );
        let r = solve(
            &model(&text),
            MdofMethod::Modal,
            &t,
            Parallelism::Sequential,
        )
        .expect("modal");
        // the mode of a unit mass is the oscillator itself (m = 4: φ = 1/2, exact scalings)
        let osc = Oscillator::new(1.0, 0.9, 5.0, 0.7).expect("osc");
        let d = if deriv == "rl" {
            Derivative::RiemannLiouville
        } else {
            Derivative::Caputo
        };
        let ic = InitialConditions::new(0.8, -0.4, d).expect("ic");
        let s = fracosc_response::solve(
            &osc,
            &ic,
            &f.expect("force"),
            &Method::Auto,
            &t,
            Parallelism::Sequential,
        )
        .expect("sdof");
        let err = max_diff(&r.y, std::slice::from_ref(&s.y));
        let scale = max_abs(std::slice::from_ref(&s.y));
        assert!(
            err <= SDOF * scale,
            "m = {m} {deriv} {force}: {:e} of max|y|",
            err / scale
        );
        let err = max_diff(&r.ydot, std::slice::from_ref(&s.ydot));
        let scale = max_abs(std::slice::from_ref(&s.ydot));
        assert!(
            err <= SDOF * scale,
            "m = {m} {deriv} {force}: {:e} of max|ydot|",
            err / scale
        );
        // the matrix route (its own zeros, residue and cut rule) on the same oscillator
        if !force.contains("expr") {
            let r = solve(
                &model(&text),
                MdofMethod::Matrix,
                &t,
                Parallelism::Sequential,
            )
            .expect("matrix");
            let err = max_diff(&r.y, std::slice::from_ref(&s.y))
                .max(max_diff(&r.ydot, std::slice::from_ref(&s.ydot)));
            let scale =
                max_abs(std::slice::from_ref(&s.y)).max(max_abs(std::slice::from_ref(&s.ydot)));
            assert!(
                err <= MATRIX_VS_SDOF * scale,
                "matrix, m = {m} {deriv} {force}: {:e}",
                err / scale
            );
        }
    }
}

/// A proportional system `C = a M + b K` of size n from a seed.
fn proportional(
    n: usize,
    seed: u64,
    alpha: f64,
    a: f64,
    b: f64,
    deriv: &str,
    forced: bool,
) -> String {
    let mut x = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    let mut rnd = || {
        x = x
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((x >> 11) as f64) / ((1u64 << 53) as f64)
    };
    let mut m = vec![vec![0.0; n]; n];
    let mut k = vec![vec![0.0; n]; n];
    for i in 0..n {
        m[i][i] = 0.5 + rnd();
        k[i][i] = 2.0 + 3.0 * rnd();
    }
    for i in 0..n - 1 {
        let s = 0.3 + rnd();
        k[i][i + 1] -= s;
        k[i + 1][i] -= s;
        k[i][i] += s;
        k[i + 1][i + 1] += s;
        let mm = 0.1 * rnd();
        m[i][i + 1] = mm;
        m[i + 1][i] = mm;
    }
    let c: Vec<Vec<f64>> = (0..n)
        .map(|i| (0..n).map(|j| a * m[i][j] + b * k[i][j]).collect())
        .collect();
    let y0: Vec<f64> = (0..n).map(|_| rnd() - 0.5).collect();
    let y1: Vec<f64> = (0..n).map(|_| rnd() - 0.5).collect();
    let force: Vec<String> = (0..n)
        .map(|i| {
            if !forced {
                "null".to_string()
            } else if i == 0 {
                format!(r#"{{"harmonic": ["sin", {}, 1]}}"#, 0.5 + 2.0 * rnd())
            } else if i == n - 1 {
                format!(r#"{{"exp": [2, {}, 0.5]}}"#, -rnd())
            } else {
                "null".into()
            }
        })
        .collect();
    let js = |v: &Vec<Vec<f64>>| serde_json::to_string(v).expect("json");
    format!(
        r#"{{"alpha": {alpha}, "M": {}, "C": {}, "K": {}, "y0": {:?}, "y1": {:?}, "derivative": "{deriv}", "force": [{}]}}"#,
        js(&m),
        js(&c),
        js(&k),
        y0,
        y1,
        force.join(",")
    )
}

fn compare(text: &str) -> f64 {
    let t = times();
    let m = model(text);
    let a = solve(&m, MdofMethod::Modal, &t, Parallelism::Sequential).expect("modal");
    let b = solve(&m, MdofMethod::Matrix, &t, Parallelism::Sequential).expect("matrix");
    let err = max_diff(&a.y, &b.y).max(max_diff(&a.ydot, &b.ydot));
    err / max_abs(&a.y)
}

#[test]
fn both_routes_agree_on_proportional_systems() {
    for (n, seed, alpha, deriv) in [
        (2, 1, 0.5, "rl"),
        (3, 2, 0.3, "caputo"),
        (4, 3, 0.85, "rl"),
        (3, 4, 0.6, "caputo"),
    ] {
        let text = proportional(n, seed, alpha, 0.1, 0.05, deriv, true);
        let rel = compare(&text);
        assert!(
            rel <= MODAL_VS_MATRIX,
            "n = {n}, seed {seed}: {rel:e} of max|y|"
        );
    }
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let text = proportional(3, 9, 0.4, 0.2, 0.01, "rl", true);
    let m = model(&text);
    for method in [MdofMethod::Modal, MdofMethod::Matrix] {
        let a = solve(&m, method, &times(), Parallelism::Sequential).expect("seq");
        let b = solve(&m, method, &times(), Parallelism::Rayon).expect("par");
        assert_eq!(a, b);
    }
}

fn cases() -> u32 {
    if std::env::var_os("FRACOSC_EXTENSIVE").is_some() {
        400
    } else {
        24
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]
    #[test]
    fn routes_agree_on_random_proportional_systems(
        n in 1usize..=4, seed in 0u64..1_000_000, alpha in 0.02f64..1.98,
        a in 0.0f64..0.5, b in 0.0f64..0.2, caputo in proptest::bool::ANY, forced in proptest::bool::ANY,
    ) {
        prop_assume!(a + b > 1e-3);
        let text = proportional(n.max(1), seed, alpha, a, b, if caputo { "caputo" } else { "rl" }, forced && n > 1);
        let rel = compare(&text);
        prop_assert!(rel <= MODAL_VS_MATRIX, "{text}: {rel:e}");
    }
}

/// On a uniform grid the exponentials are advanced by a recurrence within chunks of times;
/// the same times one at a time take each exponential directly. Both agree to 1e-13 of
/// max|y| (and within the error estimates), on both routes, for a long grid (1000 times).
#[test]
fn uniform_grid_recurrence_matches_direct_exponentials() {
    let t: Vec<f64> = (1..=1000).map(|i| 0.03 * i as f64).collect();
    for (n, seed, alpha, method) in [
        (3, 21, 0.6, MdofMethod::Modal),
        (3, 21, 0.6, MdofMethod::Matrix),
        (2, 22, 1.4, MdofMethod::Matrix),
    ] {
        let text = proportional(n, seed, alpha, 0.1, 0.05, "rl", true);
        let m = model(&text);
        let a = solve(&m, method, &t, Parallelism::Rayon).expect("grid");
        let scale = max_abs(&a.y);
        let mut worst = 0.0f64;
        for k in (0..t.len()).step_by(37) {
            let b = solve(&m, method, &t[k..=k], Parallelism::Sequential).expect("one");
            for i in 0..n {
                let d = (a.y[i][k] - b.y[i][0]).abs();
                let dd = (a.ydot[i][k] - b.ydot[i][0]).abs();
                assert!(
                    d <= a.y_error[i][k] + b.y_error[i][0],
                    "{method:?}, t = {}: {d:e} beyond the estimates",
                    t[k]
                );
                assert!(
                    dd <= a.ydot_error[i][k] + b.ydot_error[i][0],
                    "{method:?}, t = {}: ydot {dd:e} beyond the estimates",
                    t[k]
                );
                worst = worst.max(d).max(dd);
            }
        }
        assert!(
            worst <= 1e-13 * scale,
            "{method:?}, n = {n}: {:e} of max|y|",
            worst / scale
        );
    }
}

/// Caputo initial conditions where the cut integrand of `H` (or `H₂`) decays slowly at
/// `r = 0` (`r^α`, `r^{α−1}`; `r^{2α}`, `r^{2α−1}` after the leading term is taken out): the
/// rule reaches `r = e^{−2000}` and below; the matrix route against the modal one (each mode
/// by the single-oscillator solver).
#[test]
fn caputo_routes_agree_at_small_orders() {
    for (n, seed, alpha) in [
        (2, 30, 0.01),
        (2, 31, 0.02),
        (3, 32, 0.05),
        (2, 37, 1.001),
        (2, 33, 0.08),
        (2, 34, 1.02),
        (3, 35, 1.05),
        (2, 36, 1.98),
    ] {
        let text = proportional(n, seed, alpha, 0.1, 0.05, "caputo", false);
        let rel = compare(&text);
        assert!(
            rel <= MODAL_VS_MATRIX,
            "n = {n}, alpha = {alpha}: {rel:e} of max|y|"
        );
    }
}

/// Below the cut rule's reach (`α` under about 0.0075 with Caputo initial values) the matrix
/// route refuses by name; the modal route still answers.
#[test]
fn caputo_below_the_rules_reach_is_refused() {
    let text = proportional(2, 38, 0.004, 0.1, 0.05, "caputo", false);
    let m = model(&text);
    let t = times();
    match solve(&m, MdofMethod::Matrix, &t, Parallelism::Sequential) {
        Err(fracosc_mdof::Error::MethodNotApplicable { method, reason }) => {
            assert_eq!(method, "matrix");
            assert!(reason.contains("alpha = 0.004"), "{reason}");
        }
        other => panic!("expected a refusal, got {other:?}"),
    }
    assert!(solve(&m, MdofMethod::Modal, &t, Parallelism::Sequential).is_ok());
}
