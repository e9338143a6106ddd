//! Cases the differential suite and the hostile-input review found, each kept as a named test:
//! f64 values against the arbitrary-precision path within the f64 contract, and requests the
//! rug path must refuse up front.

use crate::differential::{check_f64, check_mp};
use crate::tolerance::*;
use fracosc_green::mp::{self, Method, OscillatorMp, WORK_BUDGET};
use fracosc_green::{Error, Green, Kernel, Oscillator};
use rug::Float;

fn params(m: f64, c: f64, k: f64, a: f64) -> Oscillator {
    Oscillator::new(m, c, k, a).expect("accepted parameters")
}

fn run(r: Result<(), proptest::test_runner::TestCaseError>) {
    if let Err(e) = r {
        panic!("{e}");
    }
}

#[test]
fn k_zero_zero_near_the_cut() {
    // f64 G was 1.27e-14 off (of max(|G|, max|G|/100)) at t just above 1/s₊
    run(check_f64(
        params(
            0.0029889197565387046,
            0.29533820023100166,
            0.0,
            0.9912897627920363,
        ),
        Kernel::G,
        0.013172331362800667,
    ));
}

#[test]
fn huge_s_plus_near_alpha_two_does_not_overflow_the_zero_count() {
    // α = 1.989, c = 29.3: s₊ = c^(1/(2−α)) ≈ e^307, and f(z) = m e^{2z} + … along the
    // argument-principle contour overflowed at Re z ≈ 350 ("a zero lies on or too near the
    // contour"); the contour now evaluates f scaled by a positive factor
    for kernel in [Kernel::G, Kernel::DG] {
        run(check_f64(
            params(1.0, 29.27356007185178, 1.0, 1.98900171871053),
            kernel,
            5.0,
        ));
    }
    let p = params(1.0, 29.27356007185178, 1.0, 1.98900171871053);
    let g = Green::new(p).expect("constructs");
    let pm = OscillatorMp::from_f64(&p);
    for t in [1.0, 5.0] {
        let v = g.eval(t, Kernel::G).expect("f64");
        let r = mp::eval(&pm, &Float::with_val(53, t), Kernel::G, 20, Method::Auto)
            .expect("rug")
            .value
            .to_f64();
        assert!(((v - r) / r).abs() <= F64_CONTRACT, "t={t}: {v:e} vs {r:e}");
    }
}

#[test]
fn heavy_damping_alpha_near_one() {
    // f64 G' was 6.6e-14 off at t = 0.22 (zero 3e-3 from the cut)
    // (relative to |G(t)| itself, stricter than the contract: no grid search for max|G|)
    let p = params(1.0, 20.0, 1.0, 0.999);
    let g = Green::new(p).expect("constructs");
    assert!(g.cut_strip() < 0.01);
    let pm = OscillatorMp::from_f64(&p);
    for (kernel, t) in [(Kernel::DG, 0.2187761623949553), (Kernel::G, 0.06)] {
        let v = g.eval(t, kernel).expect("f64");
        let r = mp::eval(&pm, &Float::with_val(53, t), kernel, 20, Method::Auto)
            .expect("rug")
            .value
            .to_f64();
        assert!(
            ((v - r) / r).abs() <= F64_CONTRACT,
            "{} t={t}: {v:e} vs {r:e}",
            kernel.name()
        );
    }
}

#[test]
fn alpha_pi_over_15_near_the_maximum() {
    let p = params(1.0, 40.0, 100.0, std::f64::consts::PI / 15.0);
    for t in [0.25, 0.5, 0.7, 1.0] {
        for kernel in [Kernel::G, Kernel::DG, Kernel::D2G] {
            run(check_f64(p, kernel, t));
        }
    }
}

#[test]
fn classical_oscillator_phase_at_long_times() {
    // c = 0: cos(√(k/m) t)/m lost √(k/m)·t·ε of phase (1.3e-14 at t = 47)
    let p = params(
        0.015095879815559628,
        0.0,
        0.29094257936413026,
        5.5201058554046425e-6,
    );
    run(check_f64(p, Kernel::DG, 47.41120165251748));
    run(check_f64(p, Kernel::G, 999.0));
    let g = Green::new(p).expect("classical");
    assert!(matches!(
        g.eval(1e300, Kernel::G),
        Err(Error::TimeTooLarge { .. })
    ));
}

#[test]
fn lightly_damped_pole_phase_at_long_times() {
    // the residue term keeps its phase Im(s₁)·t (double-double reduction modulo 2π)
    let p = params(1.0, 0.01, 1.0, 0.95);
    for t in [300.0, 700.0, 1000.0] {
        run(check_f64(p, Kernel::G, t));
        run(check_f64(p, Kernel::DG, t));
    }
}

#[test]
fn rug_self_agreement_found_cases() {
    run(check_mp(
        params(
            3.3623109817799834,
            3.58913668905651,
            0.0013659554396108372,
            0.2528221447045653,
        ),
        Kernel::G,
        680.418317794086,
        26,
    ));
}

fn paper() -> OscillatorMp {
    crate::reference::paper_mp(512)
}

#[test]
fn thousand_digits_is_refused_up_front_naming_the_budget() {
    // `fracosc green … --t 0.5,2 --digits 1000` ground for minutes
    for t in [0.5, 2.0] {
        match mp::eval(
            &paper(),
            &Float::with_val(64, t),
            Kernel::G,
            1000,
            Method::Auto,
        ) {
            Err(Error::TooExpensive {
                digits: 1000,
                estimate,
                budget,
                max_digits,
                ..
            }) => {
                assert!(estimate > budget && budget == WORK_BUDGET);
                assert!((300..1000).contains(&max_digits), "{max_digits}");
            }
            other => panic!("t = {t}: {other:?}"),
        }
    }
    let e = mp::eval(
        &paper(),
        &Float::with_val(64, 0.5),
        Kernel::G,
        1000,
        Method::Auto,
    )
    .expect_err("refused");
    assert!(e.is_bad_input());
    assert!(e.to_string().contains("budget"), "{e}");
}

#[test]
fn the_series_at_a_large_time_is_refused_up_front() {
    // Method::Series at s₊t ≈ 5e4 once ran without end
    let p = OscillatorMp::from_f64(&params(0.2075, 1.22, 887.2, 0.998));
    let e = mp::eval(
        &p,
        &Float::with_val(64, 783.8),
        Kernel::G,
        33,
        Method::Series,
    )
    .expect_err("refused");
    assert!(
        matches!(e, Error::TooExpensive { .. } | Error::PrecisionCap { .. }),
        "{e:?}"
    );
}

#[test]
fn the_poles_cut_cost_does_not_grow_with_t() {
    let p = paper();
    let mut terms = Vec::new();
    for t in [0.5, 2.0, 50.0, 1e4] {
        let v = mp::eval(&p, &Float::with_val(64, t), Kernel::G, 60, Method::PolesCut)
            .expect("60 digits");
        terms.push(v.diagnostics.terms);
    }
    assert!(terms.windows(2).all(|w| w[1] <= w[0]), "{terms:?}");
}

#[test]
fn the_modelled_cost_counts_the_work_done() {
    // α near 2 with k = 0: the cut rule subtracts many small-r terms at raised precision; its
    // per-node cost once went uncounted (a budget built on node counts ran 7x long)
    let hard = OscillatorMp::new(
        Float::with_val(64, 0.5),
        Float::with_val(64, 1.0),
        Float::with_val(64, 0.0),
        Float::with_val(64, 1.98),
    )
    .expect("valid");
    let t = Float::with_val(64, 1.0);
    let cost = |p: &OscillatorMp, d: u32, m: Method| {
        let v = mp::eval(p, &t, Kernel::G, d, m).expect("value");
        assert!(v.diagnostics.cost > 0.0, "{v:?}");
        (v.diagnostics.cost, v.diagnostics.terms)
    };
    let (hard_cost, hard_nodes) = cost(&hard, 28, Method::PolesCut);
    let (easy_cost, easy_nodes) = cost(&paper(), 28, Method::PolesCut);
    // comparable node counts, the subtracted terms make the hard one several times dearer
    assert!(hard_nodes < 2 * easy_nodes, "{hard_nodes} {easy_nodes}");
    assert!(hard_cost > 3.0 * easy_cost, "{hard_cost} {easy_cost}");
    // more digits cost more, on either method
    for m in [Method::Series, Method::PolesCut] {
        assert!(cost(&paper(), 40, m).0 > cost(&paper(), 20, m).0, "{m:?}");
    }
}

#[test]
fn extreme_scales_give_a_typed_error_or_a_verified_value() {
    // m = 1e-140 once overflowed an integer in the precision plan (a panic)
    for (m, c, k, a) in [
        (1e-300, 1e300, 1.0, 0.5),
        (1e-300, 1.0, 1.0, 0.5),
        (1.0, 1e300, 1.0, 0.5),
        (1e300, 1.0, 1e-300, 0.5),
        (1e-140, 1.0, 1.0, 0.5),
    ] {
        let p = params(m, c, k, a);
        if let Ok(g) = Green::new(p) {
            for t in [1e-3, 2.0] {
                if let Ok(v) = g.eval(t, Kernel::G) {
                    assert!(v.is_finite());
                    run(check_f64(p, Kernel::G, t));
                }
            }
        }
        let pm = OscillatorMp::from_f64(&p);
        for method in [Method::Auto, Method::Series, Method::PolesCut] {
            match mp::eval(&pm, &Float::with_val(64, 2.0), Kernel::G, 20, method) {
                Ok(v) => {
                    assert!(v.value.is_finite());
                    let w = mp::eval(&pm, &Float::with_val(64, 2.0), Kernel::G, 30, method)
                        .expect("the same route at 30 digits");
                    let rel = (Float::with_val(256, &v.value - &w.value) / &w.value)
                        .to_f64()
                        .abs();
                    assert!(rel <= mp_rel(20), "{m} {c} {k} {method:?}: {rel:e}");
                }
                Err(e) => assert!(
                    matches!(
                        e,
                        Error::TooExpensive { .. }
                            | Error::PrecisionCap { .. }
                            | Error::RootFinding(_)
                            | Error::NotConverged { .. }
                            | Error::InvalidParameter {
                                name: "m, c, k",
                                ..
                            }
                    ),
                    "{m} {c} {k} {method:?}: {e:?}"
                ),
            }
        }
    }
}

#[test]
fn caputo_kernel_at_small_alpha_is_finite() {
    // the Caputo kernel H at α = 0.01, c = 27.6 was reported NaN in f64 by the response
    // solver's Caputo suite before green's f64 rework; every value must be finite or a typed
    // error (a non-finite f64 value now goes to the verified rug path)
    for k in [0.1, 1.0, 10.0, 100.0] {
        let g = Green::new(params(1.0, 27.6, k, 0.01)).expect("accepted parameters");
        for i in 0..=40 {
            let t = 1e-3 * 10f64.powf(f64::from(i) / 8.0);
            match g.eval(t, Kernel::CaputoH) {
                Ok(v) => assert!(v.is_finite(), "k = {k}, t = {t}: {v}"),
                Err(e) => assert!(
                    matches!(e, Error::TimeTooLarge { .. } | Error::TooExpensive { .. }),
                    "k = {k}, t = {t}: {e}"
                ),
            }
        }
    }
}

#[test]
fn k_zero_beyond_alpha_one_integral() {
    // k = 0, α > 1: the cut density's leading power r^{−1−α} is not integrable and its f64
    // subtraction cancelled (∫G off by 1.1e-13 of the contract scale at t = 44); the f64
    // evaluator now answers G and ∫G there through the arbitrary-precision path
    run(check_f64(
        params(
            0.14946014442538322,
            0.01882979154005143,
            0.0,
            1.4102199039318246,
        ),
        Kernel::IntegralG,
        43.92245632087111,
    ));
}

#[test]
fn k_zero_at_alpha_three_halves_has_a_pole_at_zero() {
    // 1/P = s^{−3/2}/c − (m/c²) s^{−1} + …: the s^{−1} term has no cut (sin π·integer = 0) but
    // a residue −m/c²; it was dropped (G off by exactly m/c² = 0.25)
    for t in [0.5, 2.5, 10.0] {
        run(check_f64(params(1.0, 2.0, 0.0, 1.5), Kernel::G, t));
        run(check_mp(params(1.0, 2.0, 0.0, 1.5), Kernel::G, t, 20));
    }
}

/// k = 0 with α near 2: each row of the double series is one term `∝ x^j/Γ((2−α)j + 2)`,
/// `x = (c/m) t^{2−α} ≤ 1` below `1/s₊`, which needs about `19/(2−α)` rows (32 were kept, so
/// every value fell through to the rug path, ~5 ms each); the f64 series against rug at 25
/// digits (poles + cut).
#[test]
fn k0_alpha_near_two_series_rows_match_rug() {
    for (c, alpha) in [(1.0, 1.9), (3.0, 1.97), (0.2, 1.6)] {
        let p = Oscillator::new(1.0, c, 0.0, alpha).unwrap();
        let g = Green::new(p).unwrap();
        let pm = fracosc_green::mp::OscillatorMp::from_f64(&p);
        for frac in [1e-6, 1e-3, 0.1, 0.5, 0.99] {
            let t = frac * g.series_threshold();
            for kernel in [Kernel::G, Kernel::DG, Kernel::CaputoH] {
                let v = g.eval(t, kernel).unwrap();
                let r = fracosc_green::mp::eval(
                    &pm,
                    &rug::Float::with_val(53, t),
                    kernel,
                    25,
                    fracosc_green::mp::Method::PolesCut,
                )
                .unwrap()
                .value
                .to_f64();
                assert!(
                    (v - r).abs() <= 1e-14 * r.abs(),
                    "c = {c}, alpha = {alpha}, t = {t}, {kernel:?}: {v:e} vs {r:e}"
                );
            }
        }
    }
}
