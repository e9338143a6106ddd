//! Formula forces on the matrix route (exact stepping over the exponentials of `G`) against
//! the matrix route's own closed forms for the same harmonic and exponential loads, and
//! against the modal route on a proportional system.

use crate::allowance::{STEPPED_ESTIMATE, STEPPED_VS_CLOSED_FORM, STEPPED_VS_MODAL};
use crate::support::{max_abs, max_diff, model};
use fracosc_mdof::{MdofMethod, Modes, solve};
use fracosc_response::Parallelism;

fn times() -> Vec<f64> {
    (0..=50).map(|i| 0.2 * i as f64).collect()
}

/// A non-proportional system: a damper on the first degree of freedom only.
fn system(n: usize, alpha: f64) -> &'static str {
    match (n, alpha > 1.0) {
        (2, false) => {
            r#""M": [[1, 0], [0, 1.5]], "C": [[0.4, 0], [0, 0]], "K": [[3, -1], [-1, 1]]"#
        }
        (2, true) => {
            r#""M": [[1, 0.1], [0.1, 1]], "C": [[0.6, -0.2], [-0.2, 0.2]], "K": [[2, -1], [-1, 1.5]]"#
        }
        _ => {
            r#""M": [[1, 0, 0], [0, 1.2, 0], [0, 0, 0.8]], "C": [[0.5, 0, 0], [0, 0, 0], [0, 0, 0]], "K": [[4, -2, 0], [-2, 3, -1], [0, -1, 1]]"#
        }
    }
}

/// `(closed-form force list, the same loads as formulas)` for `n` degrees of freedom.
fn loads(n: usize) -> Vec<(String, String)> {
    let null = |k: usize| vec!["null"; k].join(", ");
    let e = std::f64::consts::E;
    vec![
        // sin(w t) on the last degree of freedom
        (
            format!(r#"{}, {{"harmonic": ["sin", 1.7, 2]}}"#, null(n - 1)),
            format!(r#"{}, "2*sin(1.7*t)""#, null(n - 1)),
        ),
        // exp(a t) on the first
        (
            format!(r#"{{"exp": [{e}, -0.3, 0]}}, {}"#, null(n - 1)),
            format!(r#""exp(-0.3*t)", {}"#, null(n - 1)),
        ),
        // both, on different degrees of freedom (two force components)
        (
            format!(
                r#"{{"harmonic": ["cos", 0.9, 1]}}, {}, {{"exp": [{e}, 0.1, 0]}}"#,
                vec!["null"; n - 2].join(", ")
            )
            .replace(", , ", ", "),
            format!(
                r#""cos(0.9*t)", {}, "exp(0.1*t)""#,
                vec!["null"; n - 2].join(", ")
            )
            .replace(", , ", ", "),
        ),
    ]
}

fn text(n: usize, alpha: f64, deriv: &str, ic: bool, force: &str) -> String {
    let (y0, y1) = if ic {
        (
            format!(
                "{:?}",
                (0..n).map(|i| 0.3 - 0.2 * i as f64).collect::<Vec<_>>()
            ),
            format!("{:?}", (0..n).map(|i| 0.1 * i as f64).collect::<Vec<_>>()),
        )
    } else {
        (format!("{:?}", vec![0.0; n]), format!("{:?}", vec![0.0; n]))
    };
    format!(
        r#"{{"alpha": {alpha}, {}, "y0": {y0}, "y1": {y1}, "derivative": "{deriv}", "force": [{force}]}}"#,
        system(n, alpha)
    )
}

#[test]
fn formula_forces_match_the_closed_forms_on_non_proportional_systems() {
    let t = times();
    let mut worst = 0.0f64;
    for (n, alpha, deriv, ic) in [
        (2, 0.5, "rl", false),
        (2, 1.5, "caputo", true),
        (3, 0.6, "caputo", true),
        (3, 0.5, "rl", true),
    ] {
        for (closed, formula) in loads(n) {
            let a = model(&text(n, alpha, deriv, ic, &closed));
            assert!(!Modes::new(a.system()).expect("modes").proportional());
            let b = model(&text(n, alpha, deriv, ic, &formula));
            let ra = solve(&a, MdofMethod::Auto, &t, Parallelism::Sequential).expect("closed");
            let rb = solve(&b, MdofMethod::Auto, &t, Parallelism::Sequential).expect("stepped");
            assert_eq!(rb.method, MdofMethod::Matrix);
            let scale = max_abs(&ra.y);
            let dy = max_diff(&ra.y, &rb.y) / scale;
            let dyd = max_diff(&ra.ydot, &rb.ydot) / max_abs(&ra.ydot);
            worst = worst.max(dy).max(dyd);
            assert!(
                dy <= STEPPED_VS_CLOSED_FORM && dyd <= STEPPED_VS_CLOSED_FORM,
                "n = {n}, alpha = {alpha} {deriv}, force [{formula}]: y {dy:e}, ydot {dyd:e} of the largest value"
            );
            // the estimates cover the difference and stay near the library's accuracy
            for i in 0..n {
                for k in 0..t.len() {
                    let d = (ra.y[i][k] - rb.y[i][k]).abs();
                    let est = ra.y_error[i][k] + rb.y_error[i][k];
                    assert!(
                        d <= est.max(4.0 * f64::EPSILON * scale),
                        "n = {n}, alpha = {alpha}, [{formula}], dof {i}, t = {}: |diff| {d:e} above the estimates {est:e}",
                        t[k]
                    );
                    assert!(
                        rb.y_error[i][k] <= STEPPED_ESTIMATE * scale,
                        "estimate {:e} at t = {}",
                        rb.y_error[i][k],
                        t[k]
                    );
                }
            }
        }
    }
    eprintln!("stepped vs closed form: worst {worst:e} of max|y|");
}

#[test]
fn a_formula_force_matches_the_modal_route_on_a_proportional_system() {
    let t = times();
    // C = 0.1 M + 0.05 K
    let text = r#"{"alpha": 0.7, "M": [[1, 0.1, 0], [0.1, 1.2, 0], [0, 0, 0.9]],
        "C": [[0.25, -0.04, 0], [-0.04, 0.27, -0.05], [0, -0.05, 0.14]],
        "K": [[3, -1, 0], [-1, 3, -1], [0, -1, 1]],
        "y0": [0.2, 0, -0.1], "y1": [0, 0.3, 0],
        "force": ["t*exp(-0.5*t)", null, "sin(2*t) + 0.5"]}"#;
    let m = model(text);
    assert!(Modes::new(m.system()).expect("modes").proportional());
    let a = solve(&m, MdofMethod::Modal, &t, Parallelism::Sequential).expect("modal");
    let b = solve(&m, MdofMethod::Matrix, &t, Parallelism::Sequential).expect("matrix");
    let dy = max_diff(&a.y, &b.y) / max_abs(&a.y);
    let dyd = max_diff(&a.ydot, &b.ydot) / max_abs(&a.ydot);
    eprintln!("stepped matrix vs modal: y {dy:e}, ydot {dyd:e}");
    assert!(
        dy <= STEPPED_VS_MODAL && dyd <= STEPPED_VS_MODAL,
        "y {dy:e}, ydot {dyd:e}"
    );
}

#[test]
fn a_jump_in_the_load_is_stepped_and_threads_do_not_change_the_result() {
    // a unit step at t = 1 on the first floor: the response at t < 1 is that of rest
    let t = times();
    let m = model(&text(3, 0.6, "rl", false, r#""(t >= 1)", null, null"#));
    let a = solve(&m, MdofMethod::Auto, &t, Parallelism::Sequential).expect("seq");
    let b = solve(&m, MdofMethod::Auto, &t, Parallelism::Rayon).expect("par");
    assert_eq!(a, b);
    for (k, &tk) in t.iter().enumerate() {
        if tk < 1.0 {
            for i in 0..3 {
                assert_eq!(a.y[i][k], 0.0, "t = {tk}");
            }
        }
    }
    // after the jump: the step response is the time-shifted response to the load 1
    let c = model(&text(3, 0.6, "rl", false, r#""1", null, null"#));
    let shifted: Vec<f64> = t.iter().filter(|&&x| x >= 1.0).map(|x| x - 1.0).collect();
    let r = solve(&c, MdofMethod::Auto, &shifted, Parallelism::Sequential).expect("unit");
    let k0 = t.iter().position(|&x| x >= 1.0).expect("t >= 1");
    let scale = max_abs(&r.y);
    for i in 0..3 {
        for (q, k) in (k0..t.len()).enumerate() {
            let d = (a.y[i][k] - r.y[i][q]).abs();
            assert!(
                d <= STEPPED_VS_CLOSED_FORM * scale,
                "dof {i}, t = {}: {d:e}",
                t[k]
            );
        }
    }
}

#[test]
fn a_sampled_force_matches_the_modal_route_on_a_proportional_system() {
    use fracosc_mdof::Model;
    use fracosc_response::Samples;
    // 101 samples of a smooth load on [0, 10]: both routes integrate the linear interpolant
    let load = |_: &str| -> Result<Samples, String> {
        let t: Vec<f64> = (0..=100).map(|i| 0.1 * i as f64).collect();
        let f = t
            .iter()
            .map(|x| (1.3 * x).sin() * (-0.1 * x).exp())
            .collect();
        Samples::new(t, f).map_err(|e| e.to_string())
    };
    let text = r#"{"alpha": 0.7, "M": [[1, 0.1, 0], [0.1, 1.2, 0], [0, 0, 0.9]],
        "C": [[0.25, -0.04, 0], [-0.04, 0.27, -0.05], [0, -0.05, 0.14]],
        "K": [[3, -1, 0], [-1, 3, -1], [0, -1, 1]],
        "force": [null, {"csv": "load.csv"}, null]}"#;
    let m = Model::from_json(text, &load).expect("model");
    let t = times();
    let a = solve(&m, MdofMethod::Modal, &t, Parallelism::Sequential).expect("modal");
    let b = solve(&m, MdofMethod::Matrix, &t, Parallelism::Rayon).expect("matrix");
    let dy = max_diff(&a.y, &b.y) / max_abs(&a.y);
    let dyd = max_diff(&a.ydot, &b.ydot) / max_abs(&a.ydot);
    eprintln!("sampled: stepped matrix vs modal: y {dy:e}, ydot {dyd:e}");
    assert!(
        dy <= STEPPED_VS_MODAL && dyd <= STEPPED_VS_MODAL,
        "y {dy:e}, ydot {dyd:e}"
    );
}

#[test]
fn a_twenty_storey_chain_under_a_formula_load_matches_the_closed_form() {
    // unit masses and springs, dampers at the base and mid-height (non-proportional)
    let n = 20;
    let mut m = vec![vec![0.0; n]; n];
    let mut k = vec![vec![0.0; n]; n];
    let mut c = vec![vec![0.0; n]; n];
    for i in 0..n {
        m[i][i] = 1.0;
        k[i][i] = if i + 1 < n { 2.0 } else { 1.0 };
        if i + 1 < n {
            k[i][i + 1] = -1.0;
            k[i + 1][i] = -1.0;
        }
    }
    c[0][0] = 0.5;
    c[10][10] = 0.3;
    c[10][11] = -0.3;
    c[11][10] = -0.3;
    c[11][11] = 0.3;
    let text = |top: &str| {
        let mut f = vec!["null".to_string(); n];
        f[n - 1] = top.into();
        format!(
            r#"{{"alpha": 0.6, "M": {m:?}, "C": {c:?}, "K": {k:?}, "force": [{}]}}"#,
            f.join(",")
        )
    };
    let t: Vec<f64> = (1..=200).map(|i| 0.25 * i as f64).collect();
    let a = solve(
        &model(&text(r#"{"harmonic": ["sin", 0.7, 1]}"#)),
        MdofMethod::Matrix,
        &t,
        Parallelism::Rayon,
    )
    .expect("closed form");
    let b = solve(
        &model(&text(r#""sin(0.7*t)""#)),
        MdofMethod::Matrix,
        &t,
        Parallelism::Rayon,
    )
    .expect("stepped");
    let dy = max_diff(&a.y, &b.y) / max_abs(&a.y);
    let dyd = max_diff(&a.ydot, &b.ydot) / max_abs(&a.ydot);
    eprintln!("20-DOF chain, stepped vs closed form: y {dy:e}, ydot {dyd:e}");
    assert!(
        dy <= STEPPED_VS_CLOSED_FORM && dyd <= STEPPED_VS_CLOSED_FORM,
        "y {dy:e}, ydot {dyd:e}"
    );
}

/// Near α = 2 the cut's tail beyond the last node (`∝ r_max^{α−3}`) enters `G'∗F` through
/// `G_h(0) = Σ W ≠ 0`; the stepped `ẏ` adds `G_h(0) f(t)` back. With the force on the damped
/// degree of freedom (where `M⁻¹CM⁻¹`, the tail's coefficient, is not zero) the stepped `ẏ`
/// matches the closed form (which needs `G` only at `t > 0`) to 2e-14 of max|ẏ| and within
/// the estimates; without the term it was off by 6.5e-14 (α = 1.8) to 4.6e-13 (α = 1.95).
#[test]
fn the_stepped_velocity_keeps_the_cut_tail_near_alpha_two() {
    let t: Vec<f64> = (1..=40).map(|i| 0.25 * i as f64).collect();
    for alpha in [1.8, 1.9, 1.95] {
        let mk = |f: &str| {
            model(&format!(
                r#"{{"alpha": {alpha}, "M": [[1, 0], [0, 1.5]], "C": [[0.6, 0], [0, 0]], "K": [[3, -1], [-1, 1]], "force": [{f}, null]}}"#
            ))
        };
        let a = solve(
            &mk(r#""sin(0.7*t)""#),
            MdofMethod::Matrix,
            &t,
            Parallelism::Rayon,
        )
        .expect("stepped");
        let b = solve(
            &mk(r#"{"harmonic": ["sin", 0.7, 1]}"#),
            MdofMethod::Matrix,
            &t,
            Parallelism::Rayon,
        )
        .expect("closed form");
        let scale = max_abs(&b.ydot);
        let d = max_diff(&a.ydot, &b.ydot);
        assert!(d <= 2e-14 * scale, "alpha = {alpha}: {:e}", d / scale);
        for i in 0..2 {
            for k in 0..t.len() {
                let e = (a.ydot[i][k] - b.ydot[i][k]).abs();
                assert!(
                    e <= a.ydot_error[i][k] + b.ydot_error[i][k],
                    "alpha = {alpha}, t = {}",
                    t[k]
                );
            }
        }
    }
}
