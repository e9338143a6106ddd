//! The steady state and the transient of a harmonic load (`Output::Steady`,
//! `Output::Transient`) against mpmath values computed outside the library
//! (`tests/data/harmonic_split.py`: `Im[A e^{iωt} H(iω)]` and `−∫_t^∞ G(τ) A sin ω(t − τ) dτ`
//! from the zero of `P` and the cut integral at 40 digits), their sum against `y`, and the
//! refusals.

use fracosc_response::*;
use serde_json::Value;

fn num(v: &Value) -> f64 {
    match v.as_str().expect("string") {
        "pi/4" => std::f64::consts::FRAC_PI_4,
        s => s.parse().expect("decimal"),
    }
}

#[test]
fn split_matches_mpmath_and_the_transient_keeps_its_own_digits() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/harmonic_split.json"
    ))
    .expect("reference file");
    let v: Value = serde_json::from_str(&text).expect("json");
    let mut worst_tr = 0.0f64;
    for c in v.as_array().expect("cases") {
        let osc =
            Oscillator::new(num(&c["m"]), num(&c["c"]), num(&c["k"]), num(&c["alpha"])).unwrap();
        let f = Force::harmonic(HarmonicKind::Sin, num(&c["omega"]), num(&c["amplitude"])).unwrap();
        let rows = c["rows"].as_array().unwrap();
        let t: Vec<f64> = rows.iter().map(|r| num(&r["t"])).collect();
        let ic = InitialConditions::rest();
        let out = solve_outputs(
            &osc,
            &ic,
            &f,
            &Method::Auto,
            &t,
            Parallelism::Sequential,
            &[Output::Y, Output::Steady, Output::Transient],
        )
        .unwrap();
        let (ss, ess) = out.get(Output::Steady).unwrap();
        let (tr, etr) = out.get(Output::Transient).unwrap();
        let (y, ey) = out.get(Output::Y).unwrap();
        let ymax = y.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        for (i, r) in rows.iter().enumerate() {
            let (s_ref, t_ref) = (num(&r["steady"]), num(&r["transient"]));
            let ds = (ss[i] - s_ref).abs();
            let dt = (tr[i] - t_ref).abs();
            // within the error columns, and those columns tight
            assert!(
                ds <= ess[i] + 1e-300,
                "{c} t={}: steady {} vs {s_ref}, est {}",
                t[i],
                ss[i],
                ess[i]
            );
            assert!(
                dt <= etr[i] + 1e-300,
                "{c} t={}: transient {} vs {t_ref}, est {}",
                t[i],
                tr[i],
                etr[i]
            );
            assert!(
                ess[i] <= 1e-12 * ymax,
                "steady estimate {} of {ymax}",
                ess[i]
            );
            // the transient to ~1e-12 of itself, even where it has decayed far below y
            // (y − y_ss could give only ~1e-16·|y| absolute)
            assert!(
                dt <= 1e-12 * t_ref.abs(),
                "{c} t={}: transient rel. {}",
                t[i],
                dt / t_ref.abs()
            );
            worst_tr = worst_tr.max(dt / t_ref.abs());
            // the parts add up to y
            assert!(
                (ss[i] + tr[i] - y[i]).abs() <= ess[i] + etr[i] + ey[i],
                "{c} t={}: {} + {} vs {}",
                t[i],
                ss[i],
                tr[i],
                y[i]
            );
        }
    }
    assert!(worst_tr > 0.0);
}

#[test]
fn initial_conditions_join_the_transient() {
    let osc = Oscillator::new(1.0, 0.5, 1.0, 0.5).unwrap();
    let f = Force::harmonic(HarmonicKind::Cos, 2.0, 1.0).unwrap();
    let t = [0.3, 3.0, 30.0];
    let ic = InitialConditions::new(0.7, -0.2, Derivative::Caputo).unwrap();
    let all = [Output::Y, Output::Steady, Output::Transient];
    let with = solve_outputs(
        &osc,
        &ic,
        &f,
        &Method::Auto,
        &t,
        Parallelism::Sequential,
        &all,
    )
    .unwrap();
    let rest = solve_outputs(
        &osc,
        &InitialConditions::rest(),
        &f,
        &Method::Auto,
        &t,
        Parallelism::Sequential,
        &all,
    )
    .unwrap();
    let free = solve(
        &osc,
        &ic,
        &Force::none(),
        &Method::Auto,
        &t,
        Parallelism::Sequential,
    )
    .unwrap();
    for i in 0..t.len() {
        // the steady state does not see the initial conditions; the transient carries them
        assert_eq!(
            with.steady.as_ref().unwrap().values[i],
            rest.steady.as_ref().unwrap().values[i]
        );
        let d =
            with.transient.as_ref().unwrap().values[i] - rest.transient.as_ref().unwrap().values[i];
        assert!(
            (d - free.y[i]).abs() <= 1e-15 * free.y[i].abs().max(1e-3),
            "{d} vs {}",
            free.y[i]
        );
        let (y, s, tr) = (
            with.response.y[i],
            with.steady.as_ref().unwrap().values[i],
            with.transient.as_ref().unwrap().values[i],
        );
        assert!((s + tr - y).abs() < 1e-15, "{s} + {tr} vs {y}");
    }
}

#[test]
fn refused_where_there_is_no_steady_state() {
    let t = [1.0];
    let rest = InitialConditions::rest();
    let sin = Force::harmonic(HarmonicKind::Sin, 1.0, 1.0).unwrap();
    let cases = [
        (
            Oscillator::new(1.0, 0.0, 1.0, 0.5).unwrap(),
            sin.clone(),
            "c = 0",
        ),
        (
            Oscillator::new(1.0, 1.0, 0.0, 1.5).unwrap(),
            sin.clone(),
            "k = 0 and alpha > 1",
        ),
        (
            Oscillator::new(1.0, 1.0, 1.0, 0.5).unwrap(),
            Force::exp(2.0, -1.0, 0.0).unwrap(),
            "harmonic force",
        ),
    ];
    for (osc, f, needle) in cases {
        for o in [Output::Steady, Output::Transient] {
            let e = solve_outputs(
                &osc,
                &rest,
                &f,
                &Method::Auto,
                &t,
                Parallelism::Sequential,
                &[o],
            )
            .unwrap_err();
            assert!(matches!(e, Error::OutputNotSupported { .. }), "{e}");
            assert!(e.to_string().contains(needle), "{e}");
        }
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 48, ..Default::default() })]

    /// Over the accepted range (0 < α < 2, c > 0; k = 0 only with α ≤ 1): the steady state is
    /// `Re/Im[A e^{iωt}/P(iω)]` computed here from its definition, the two parts add up to y,
    /// each within its error column.
    #[test]
    fn split_over_the_accepted_range(
        lm in -1.0f64..1.0, lc in -2.0f64..2.0, lk in -2.0f64..2.0, free in 0u8..5,
        alpha in 0.02f64..1.98, lw in -1.0f64..1.0, cos in proptest::bool::ANY,
        t in proptest::collection::vec(0.0f64..60.0, 1..6),
    ) {
        let (m, c) = (10f64.powf(lm), 10f64.powf(lc));
        // k = 0 sometimes (then α ≤ 1: beyond it the response drifts and is refused)
        let (k, alpha) = if free == 0 { (0.0, alpha.min(1.0)) } else { (10f64.powf(lk), alpha) };
        let w = 10f64.powf(lw);
        let osc = Oscillator::new(m, c, k, alpha).unwrap();
        let kind = if cos { HarmonicKind::Cos } else { HarmonicKind::Sin };
        let f = Force::harmonic(kind, w, 1.5).unwrap();
        let out = match solve_outputs(&osc, &InitialConditions::rest(), &f, &Method::Auto, &t,
            Parallelism::Sequential, &[Output::Y, Output::Steady, Output::Transient]) {
            Ok(o) => o,
            // a parameter set the kernel refuses (damping ratio outside its contract) is
            // refused for y too: nothing is printed
            Err(e) => {
                proptest::prop_assert!(!matches!(e, Error::OutputNotSupported { .. }), "{e}");
                return Ok(());
            }
        };
        let (ss, ess) = out.get(Output::Steady).unwrap();
        let (tr, etr) = out.get(Output::Transient).unwrap();
        let (y, ey) = out.get(Output::Y).unwrap();
        // H(iω) = 1/(k − mω² + c ω^α e^{iαπ/2})
        let (s, co) = (alpha * std::f64::consts::FRAC_PI_2).sin_cos();
        let d = c * w.powf(alpha);
        let (pr, pi) = (k - m * w * w + d * co, d * s);
        let q = pr * pr + pi * pi;
        let (hr, hi) = (pr / q, -pi / q);
        let hmax = 1.5 / q.sqrt();
        for i in 0..t.len() {
            let (sn, cs) = (w * t[i]).sin_cos();
            // A e^{iωt} H: real part for cos, imaginary part for sin
            let exact = if cos { 1.5 * (cs * hr - sn * hi) } else { 1.5 * (sn * hr + cs * hi) };
            proptest::prop_assert!(ss[i].is_finite() && tr[i].is_finite());
            proptest::prop_assert!((ss[i] - exact).abs() <= ess[i] + 1e-14 * hmax,
                "t = {}: steady {} vs {exact} (estimate {})", t[i], ss[i], ess[i]);
            proptest::prop_assert!((ss[i] + tr[i] - y[i]).abs() <= ess[i] + etr[i] + ey[i],
                "t = {}: {} + {} vs {}", t[i], ss[i], tr[i], y[i]);
        }
    }
}
