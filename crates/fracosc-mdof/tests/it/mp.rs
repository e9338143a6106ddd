//! The arbitrary-precision matrix route (`fracosc_mdof::mp`): against mpmath
//! (tests/data/matrix_green.json), against the single-oscillator rug path for n = 1, against
//! itself at two digit counts and against the f64 route, and its refusals.

use fracosc_mdof::mp::{self, SystemMp};
use fracosc_mdof::{Error, MatrixGreen, MatrixKernel, System};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use rug::Float;
use serde_json::Value;
use std::time::Instant;

const P: u32 = 256;

fn data() -> Value {
    serde_json::from_str(include_str!("../data/matrix_green.json")).expect("reference json")
}

fn f(s: &str) -> Float {
    Float::with_val(P, Float::parse(s).expect("decimal"))
}

fn rows(v: &Value) -> Vec<Vec<Float>> {
    v.as_array()
        .expect("rows")
        .iter()
        .map(|r| {
            r.as_array()
                .expect("row")
                .iter()
                .map(|x| f(x.as_str().expect("s")))
                .collect()
        })
        .collect()
}

fn system(s: &Value) -> SystemMp {
    SystemMp::new(
        &f(s["alpha"].as_str().expect("alpha")),
        &rows(&s["M"]),
        &rows(&s["C"]),
        &rows(&s["K"]),
    )
    .expect("reference system")
}

fn rel_diff(a: &[Float], b: &[Float]) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.to_f64().abs()));
    let d = a.iter().zip(b).fold(0.0f64, |m, (x, y)| {
        m.max(Float::with_val(P, x - y).to_f64().abs())
    });
    d / scale
}

#[test]
fn green_against_mpmath_to_20_digits() {
    for s in data()["systems"].as_array().expect("systems") {
        let sm = system(s);
        let t: Vec<Float> = s["t"]
            .as_array()
            .expect("t")
            .iter()
            .map(|x| f(x.as_str().expect("t")))
            .collect();
        let start = Instant::now();
        let g = mp::kernels(&sm, &t, &[MatrixKernel::G], 20).expect("kernels");
        let reference = rows(&s["G"]);
        let mut worst = 0.0f64;
        for (v, r) in g.values[0].iter().zip(&reference) {
            worst = worst.max(rel_diff(v, r));
        }
        eprintln!(
            "{}: max rel diff {worst:.2e}, agreement {:.1e}, {} nodes, {} bits, {:?}",
            s["name"],
            g.agreement,
            g.cut_nodes,
            g.working_bits,
            start.elapsed()
        );
        assert!(worst <= 1e-20, "{}: {worst:e}", s["name"]);
    }
}

fn forces(s: &Value) -> Vec<mp::ForceMp> {
    s["force"]
        .as_array()
        .expect("forces")
        .iter()
        .enumerate()
        .filter_map(|(dof, v)| {
            let a = v.as_array()?;
            Some(mp::ForceMp::Harmonic {
                dof,
                sin: a[0] == "sin",
                omega: f(a[1].as_str().expect("omega")),
                amplitude: f(a[2].as_str().expect("A")),
            })
        })
        .collect()
}

fn vector(v: &Value) -> Vec<Float> {
    v.as_array()
        .expect("vector")
        .iter()
        .map(|x| f(x.as_str().expect("s")))
        .collect()
}

#[test]
fn responses_against_mpmath_to_20_digits() {
    use fracosc_response::Derivative;
    for s in data()["systems"].as_array().expect("systems") {
        let sm = system(s);
        let t: Vec<Float> = vector(&s["t"]);
        for (key, deriv) in [
            ("y_rl", Derivative::RiemannLiouville),
            ("y_caputo", Derivative::Caputo),
        ] {
            let start = Instant::now();
            let r = mp::response(
                &sm,
                &vector(&s["y0"]),
                &vector(&s["y1"]),
                deriv,
                &forces(s),
                &t,
                20,
            )
            .expect("response");
            let reference = rows(&s[key]);
            let mut worst = 0.0f64;
            for (it, want) in reference.iter().enumerate() {
                let got: Vec<Float> = r.y.iter().map(|row| row[it].clone()).collect();
                worst = worst.max(rel_diff(&got, want));
            }
            eprintln!(
                "{} {key}: max rel diff {worst:.2e}, agreement {:.1e}, {:?}",
                s["name"],
                r.agreement,
                start.elapsed()
            );
            assert!(worst <= 1e-20, "{} {key}: {worst:e}", s["name"]);
        }
    }
}

/// n = 1 against the single-oscillator rug path (`fracosc_green::mp::eval`), G, G' and G''
/// to 25 digits, 0 < α < 1, α = 1 and 1 < α < 2.
#[test]
fn one_dof_matches_the_single_oscillator_rug_path() {
    use fracosc_green::Kernel;
    use fracosc_green::mp::{Method, OscillatorMp, eval};
    let digits = 25;
    for (m, c, k, alpha) in [
        (1.0, 0.5, 4.0, 0.5),
        (2.0, 1.0, 3.0, 1.5),
        (1.0, 0.3, 2.0, 1.0),
        (0.5, 0.2, 1.0, 0.3),
        (1.0, 2.0, 1.0, 1.8),
    ] {
        let s = System::new(alpha, &[vec![m]], &[vec![c]], &[vec![k]]).expect("system");
        let sm = SystemMp::from_system(&s);
        let x = |v: f64| Float::with_val(P, v);
        let p = OscillatorMp::new(x(m), x(c), x(k), x(alpha)).expect("oscillator");
        let ts: Vec<Float> = [0.3, 2.0, 7.0]
            .iter()
            .map(|&x| Float::with_val(P, x))
            .collect();
        let kernels = [MatrixKernel::G, MatrixKernel::DG, MatrixKernel::D2G];
        let g = mp::kernels(&sm, &ts, &kernels, digits).expect("mp kernels");
        for (kk, kernel) in [Kernel::G, Kernel::DG, Kernel::D2G].into_iter().enumerate() {
            for (it, t) in ts.iter().enumerate() {
                let want = eval(&p, t, kernel, digits, Method::Auto)
                    .expect("sdof")
                    .value;
                let got = &g.values[kk][it][0];
                let rel = Float::with_val(P, got - &want).to_f64().abs() / want.to_f64().abs();
                assert!(
                    rel <= 2e-25,
                    "(m, c, k, alpha) = ({m}, {c}, {k}, {alpha}), {kernel:?} at t = {t}: {rel:e}"
                );
            }
        }
    }
}

/// A random symmetric matrix `A Aᵀ + shift I` (entries of A in (−1, 1)).
fn spd(n: usize, entries: &[f64], scale: f64, shift: f64) -> Vec<Vec<f64>> {
    (0..n)
        .map(|i| {
            (0..n)
                .map(|j| {
                    let dot: f64 = (0..n)
                        .map(|l| entries[i * n + l] * entries[j * n + l])
                        .sum();
                    scale * dot + if i == j { shift } else { 0.0 }
                })
                .collect()
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: if std::env::var_os("FRACOSC_EXTENSIVE").is_some() { 200 } else { 10 },
        rng_seed: RngSeed::Fixed(0x6d_6466),
        ..ProptestConfig::default()
    })]
    /// Random small systems (n = 1..3, SPD M, PSD C of any rank, PD K, 0.05 < α < 1.95): the
    /// route at 20 digits against itself at 30 digits (within 1e-20 of max) and against the
    /// f64 matrix route (within 1e-13 of max).
    #[test]
    fn random_systems_agree_with_30_digits_and_with_f64(
        n in 1usize..=3,
        a in proptest::collection::vec(-1.0f64..1.0, 9),
        b in proptest::collection::vec(-1.0f64..1.0, 9),
        d in proptest::collection::vec(-1.0f64..1.0, 9),
        rank in 0usize..=3,
        alpha in 0.05f64..1.95,
        c_scale in 0.05f64..2.0,
    ) {
        let m = spd(n, &a, 1.0, 0.5);
        let mut bb = b.clone();
        for i in 0..n {
            for l in rank.min(n).max(1)..n {
                bb[i * n + l] = 0.0;
            }
        }
        let c = spd(n, &bb, c_scale, 0.0);
        let k = spd(n, &d, 2.0, 0.5);
        let s = System::new(alpha, &m, &c, &k).expect("valid system");
        let times = [0.4, 3.0];
        let g64 = MatrixGreen::new(&s, &times);
        prop_assume!(g64.is_ok());
        let g64 = g64.expect("f64");
        let sm = SystemMp::from_system(&s);
        let ts: Vec<Float> = times.iter().map(|&x| Float::with_val(53, x)).collect();
        let kernels = [MatrixKernel::G, MatrixKernel::DG];
        let lo = mp::kernels(&sm, &ts, &kernels, 20).expect("20 digits");
        let hi = mp::kernels(&sm, &ts, &kernels, 30).expect("30 digits");
        for (kk, kernel) in kernels.iter().enumerate() {
            for (it, &t) in times.iter().enumerate() {
                let rel = rel_diff(&lo.values[kk][it], &hi.values[kk][it]);
                prop_assert!(rel <= 1.1e-20, "{kernel:?} at t = {t}: 20 vs 30 digits {rel:e}");
                let f: Vec<Float> = g64.eval(t, *kernel).expect("f64 eval").into_iter().flatten()
                    .map(|x| Float::with_val(53, x)).collect();
                let rel = rel_diff(&f, &hi.values[kk][it]);
                prop_assert!(rel <= 1e-13, "{kernel:?} at t = {t}: f64 vs 30 digits {rel:e}");
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: if std::env::var_os("FRACOSC_EXTENSIVE").is_some() { 100 } else { 6 },
        rng_seed: RngSeed::Fixed(0x6d_6467),
        ..ProptestConfig::default()
    })]
    /// The Caputo kernels H (0.1 < α < 1.95) and H₂ (1 < α < 1.95, down to 1.002, where its
    /// integrand decays as r^{α−1} until the leading term s^{α−2} K⁻¹ is taken out): 20 digits
    /// against 28 (within 1e-20 of max) and against the f64 matrix route (within 1e-12 of
    /// max); random systems n = 1..3.
    #[test]
    fn caputo_kernels_agree_with_more_digits_and_with_f64(
        n in 1usize..=3,
        a in proptest::collection::vec(-1.0f64..1.0, 9),
        b in proptest::collection::vec(-1.0f64..1.0, 9),
        d in proptest::collection::vec(-1.0f64..1.0, 9),
        alpha in prop_oneof![0.1f64..1.95, 1.002f64..1.1],
        c_scale in 0.05f64..2.0,
    ) {
        let m = spd(n, &a, 1.0, 0.5);
        let c = spd(n, &b, c_scale, 0.0);
        let k = spd(n, &d, 2.0, 0.5);
        let s = System::new(alpha, &m, &c, &k).expect("valid system");
        let times = [0.3, 2.5];
        let g64 = MatrixGreen::with_kernels(&s, &times, true);
        prop_assume!(g64.is_ok());
        let g64 = g64.expect("f64");
        let sm = SystemMp::from_system(&s);
        let ts: Vec<Float> = times.iter().map(|&x| Float::with_val(53, x)).collect();
        let kernels: Vec<MatrixKernel> = if alpha > 1.0 {
            vec![MatrixKernel::CaputoH, MatrixKernel::CaputoH2]
        } else {
            vec![MatrixKernel::CaputoH]
        };
        let lo = match mp::kernels(&sm, &ts, &kernels, 20) {
            Ok(v) => v,
            Err(e @ Error::NotConverged { .. }) => {
                // a zero next to the cut (an overdamped mode near α = 1) makes the rule's
                // step small, and H₂'s range in ln r is twice G's: the rule's node limit may
                // refuse it (exit 1), never another error
                prop_assert!(e.to_string().contains("nodes did not settle"), "{e}");
                return Ok(());
            }
            Err(e) => panic!("{e}"),
        };
        let hi = mp::kernels(&sm, &ts, &kernels, 28).expect("28 digits");
        for (kk, kernel) in kernels.iter().enumerate() {
            for (it, &t) in times.iter().enumerate() {
                let rel = rel_diff(&lo.values[kk][it], &hi.values[kk][it]);
                prop_assert!(rel <= 1.1e-20, "{kernel:?} at t = {t}: 20 vs 28 digits {rel:e}");
                let f: Vec<Float> = g64.eval(t, *kernel).expect("f64 eval").into_iter().flatten()
                    .map(|x| Float::with_val(53, x)).collect();
                let rel = rel_diff(&f, &hi.values[kk][it]);
                prop_assert!(rel <= 1e-12, "{kernel:?} at t = {t}: f64 vs 28 digits {rel:e}");
            }
        }
    }
}

#[test]
fn refusals_are_typed() {
    let eye = |n: usize, x: f64| -> Vec<Vec<f64>> {
        (0..n)
            .map(|i| (0..n).map(|j| if i == j { x } else { 0.0 }).collect())
            .collect()
    };
    let t = [Float::with_val(53, 1.0)];
    let big = System::new(0.5, &eye(11, 1.0), &eye(11, 0.1), &eye(11, 2.0)).expect("system");
    let e =
        mp::kernels(&SystemMp::from_system(&big), &t, &[MatrixKernel::G], 20).expect_err("refused");
    assert_eq!(
        e,
        Error::TooManyDofMp {
            n: 11,
            max: mp::MAX_MP_DOF
        }
    );
    assert!(
        e.to_string().contains("at most 10 degrees of freedom"),
        "{e}"
    );
    let s = SystemMp::from_system(
        &System::new(0.5, &eye(2, 1.0), &eye(2, 0.1), &eye(2, 2.0)).expect("system"),
    );
    for digits in [0, mp::MAX_MP_DIGITS + 1] {
        let e = mp::kernels(&s, &t, &[MatrixKernel::G], digits).expect_err("refused");
        assert_eq!(
            e,
            Error::Digits {
                digits,
                max: mp::MAX_MP_DIGITS
            }
        );
        assert!(e.is_bad_input());
    }
    let e =
        mp::kernels(&s, &[Float::with_val(53, -1.0)], &[MatrixKernel::G], 20).expect_err("refused");
    assert!(matches!(e, Error::Time(_)), "{e}");
    // H₂ needs 1 < α < 2
    let e = mp::kernels(&s, &t, &[MatrixKernel::CaputoH2], 20).expect_err("refused");
    assert!(matches!(e, Error::MethodNotApplicable { .. }), "{e}");
    // 10 degrees of freedom, 60 digits at 2000 times: far beyond the budget
    let n: usize = 10;
    let k: Vec<Vec<f64>> = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| {
                    if i == j {
                        2.0 + i as f64
                    } else if i.abs_diff(j) == 1 {
                        -1.0
                    } else {
                        0.0
                    }
                })
                .collect()
        })
        .collect();
    let ten =
        SystemMp::from_system(&System::new(0.6, &eye(n, 1.0), &eye(n, 0.1), &k).expect("system"));
    let many: Vec<Float> = (1..=2000)
        .map(|i| Float::with_val(53, 0.01 * f64::from(i)))
        .collect();
    let e = mp::kernels(&ten, &many, &[MatrixKernel::G], 60).expect_err("refused");
    match e {
        Error::TooExpensive {
            digits,
            estimate,
            budget,
            max_digits,
        } => {
            assert_eq!(digits, 60);
            assert!(estimate > budget && budget == mp::MP_WORK_BUDGET);
            assert!(max_digits < 60);
            assert!(e.is_bad_input());
        }
        other => panic!("expected TooExpensive, got {other}"),
    }
    // a wrong initial vector
    let e = mp::response(
        &s,
        &t,
        &t,
        fracosc_response::Derivative::RiemannLiouville,
        &[],
        &t,
        20,
    )
    .expect_err("refused");
    assert!(matches!(e, Error::Size { what: "y0", .. }), "{e}");
}

/// Exponential and harmonic forces, both conventions, 0 < α < 1 and 1 < α < 2: the 20-digit
/// response against the f64 matrix route (closed forms) within 1e-13 of max|y|, max|ẏ|.
#[test]
fn exponential_forces_match_the_f64_route() {
    use fracosc_mdof::{MdofMethod, Model, solve};
    use fracosc_response::{Derivative, Parallelism};
    for (alpha, deriv) in [(0.6, "rl"), (1.4, "caputo"), (1.0, "rl")] {
        let text = format!(
            r#"{{"alpha": {alpha}, "M": [[2, 0, 0], [0, 1.5, 0], [0, 0, 1]],
            "C": [[1.25, 0, 0], [0, 0, 0], [0, 0, 0.5]], "K": [[30, -12, 0], [-12, 20, -8], [0, -8, 8]],
            "y0": [0, 0.5, 0.125], "y1": [0.25, 0, 0], "derivative": "{deriv}",
            "force": [{{"exp": [2, -0.25, 0.5]}}, null, {{"harmonic": ["sin", 1.5, 0.75]}}]}}"#
        );
        let model = Model::from_json(&text, &|_| Err("no csv".into())).expect("model");
        let times = [0.25, 1.0, 4.0];
        let r64 = solve(&model, MdofMethod::Matrix, &times, Parallelism::Sequential).expect("f64");
        let sm = SystemMp::from_system(model.system());
        let x = |v: f64| Float::with_val(53, v);
        let forces = [
            mp::ForceMp::Exp {
                dof: 0,
                h: x(2.0),
                v: x(-0.25),
                theta: x(0.5),
            },
            mp::ForceMp::Harmonic {
                dof: 2,
                sin: true,
                omega: x(1.5),
                amplitude: x(0.75),
            },
        ];
        let y0: Vec<Float> = model.y0().iter().map(|&v| x(v)).collect();
        let y1: Vec<Float> = model.y1().iter().map(|&v| x(v)).collect();
        let d = if deriv == "rl" {
            Derivative::RiemannLiouville
        } else {
            Derivative::Caputo
        };
        let ts: Vec<Float> = times.iter().map(|&v| x(v)).collect();
        let r = mp::response(&sm, &y0, &y1, d, &forces, &ts, 20).expect("mp response");
        for (it, &t) in times.iter().enumerate() {
            for (got, want, what) in [(&r.y, &r64.y, "y"), (&r.ydot, &r64.ydot, "ydot")] {
                let g: Vec<Float> = got.iter().map(|row| row[it].clone()).collect();
                let w: Vec<Float> = want.iter().map(|row| x(row[it])).collect();
                let rel = rel_diff(&w, &g);
                assert!(
                    rel <= 1e-13,
                    "alpha = {alpha} {deriv}, {what} at t = {t}: {rel:e}"
                );
            }
        }
    }
}

/// The nodes are computed in parallel and collected in order: one thread and the default
/// pool give identical digits.
#[test]
fn results_do_not_depend_on_the_thread_count() {
    let s = data()["systems"][0].clone();
    let sm = system(&s);
    let t = vec![f("0.5"), f("3.5")];
    let run = || mp::kernels(&sm, &t, &[MatrixKernel::G, MatrixKernel::DG], 22).expect("kernels");
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("pool")
        .install(run);
    let many = run();
    assert_eq!(one.values, many.values);
    assert_eq!(one.cut_nodes, many.cut_nodes);
}
