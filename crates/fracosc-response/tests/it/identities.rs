//! Cross-checks between methods and identities (proptest).

use crate::allowance::MP30;
use fracosc_response::*;
use proptest::prelude::*;
use rug::Float;

#[test]
fn harmonic_closed_form_agrees_with_quadrature_and_mp() {
    let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4).unwrap();
    let ic = InitialConditions::rest();
    let ts: Vec<f64> = (0..=20).map(|i| i as f64 * 0.1).collect();
    for (kind, text) in [
        (HarmonicKind::Sin, "3*sin(15*t)"),
        (HarmonicKind::Cos, "3*cos(15*t)"),
    ] {
        let cf = solve(
            &osc,
            &ic,
            &Force::harmonic(kind, 15.0, 3.0).unwrap(),
            &Method::ClosedForm,
            &ts,
            Parallelism::Sequential,
        )
        .unwrap();
        let q = solve(
            &osc,
            &ic,
            &Force::formula(text).unwrap(),
            &Method::Quadrature(QuadratureOptions::new(1e-15).unwrap()),
            &ts,
            Parallelism::Sequential,
        )
        .unwrap();
        let scale = cf.y.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        let dscale = cf.ydot.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        for i in 0..ts.len() {
            assert!(
                (cf.y[i] - q.y[i]).abs() <= cf.y_error[i] + q.y_error[i],
                "{text} t={} {} {}",
                ts[i],
                cf.y[i],
                q.y[i]
            );
            assert!(
                (cf.ydot[i] - q.ydot[i]).abs() <= cf.ydot_error[i] + q.ydot_error[i],
                "{text} t={}",
                ts[i]
            );
        }
        // the arbitrary-precision series at 30 digits, rounded, agrees with the f64 closed form
        let p = 128;
        let osc_mp = OscillatorMp::new(
            Float::with_val(p, 1),
            Float::with_val(p, 20),
            Float::with_val(p, 400),
            Float::with_val(p, rug::float::Constant::Pi) / 4u32,
        )
        .unwrap();
        let f = ForceMp::harmonic(kind, Float::with_val(p, 15), Float::with_val(p, 3)).unwrap();
        let tm: Vec<Float> = [3usize, 11, 20]
            .iter()
            .map(|&i| Float::with_val(p, ts[i]))
            .collect();
        let zero = Float::with_val(p, 0);
        let r = solve_mp(
            &osc_mp,
            &zero,
            &zero,
            Derivative::RiemannLiouville,
            &f,
            &tm,
            30,
        )
        .unwrap();
        for (q, &i) in [3usize, 11, 20].iter().enumerate() {
            assert!(
                (r.y[q].to_f64() - cf.y[i]).abs() <= cf.y_error[i] + MP30 * scale,
                "mp {text} t={}",
                ts[i]
            );
            assert!(
                (r.ydot[q].to_f64() - cf.ydot[i]).abs() <= cf.ydot_error[i] + MP30 * dscale,
                "mp {text} t={}",
                ts[i]
            );
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// RL and Caputo agree when y0 = 0; they differ by y0 (1 − k∫G) − m y0 G' otherwise,
    /// which is c y0 L⁻¹[s^{α−1}/P]: checked through linearity in y0.
    #[test]
    fn conventions_and_linearity(alpha in 0.1f64..0.9, c in 0.5f64..30.0, k in 1.0f64..500.0, y0 in -2.0f64..2.0, y1 in -2.0f64..2.0, t in 0.01f64..3.0) {
        let osc = Oscillator::new(1.0, c, k, alpha).unwrap();
        let f = Force::exp(std::f64::consts::E, -1.0, 0.0).unwrap();
        let run = |y0: f64, y1: f64, d: Derivative, f: &Force| {
            let ic = InitialConditions::new(y0, y1, d).unwrap();
            solve(&osc, &ic, f, &Method::ClosedForm, &[t], Parallelism::Sequential).unwrap()
        };
        let a = run(0.0, y1, Derivative::RiemannLiouville, &f);
        let b = run(0.0, y1, Derivative::Caputo, &f);
        prop_assert_eq!(a.y[0], b.y[0]);
        // superposition: (y0, y1, f) = (y0, 0, 0) + (0, y1, 0) + (0, 0, f)
        for d in [Derivative::RiemannLiouville, Derivative::Caputo] {
            let all = run(y0, y1, d, &f);
            let p1 = run(y0, 0.0, d, &Force::none());
            let p2 = run(0.0, y1, d, &Force::none());
            let p3 = run(0.0, 0.0, d, &f);
            let sum = p1.y[0] + p2.y[0] + p3.y[0];
            let bound = all.y_error[0] + p1.y_error[0] + p2.y_error[0] + p3.y_error[0];
            prop_assert!((all.y[0] - sum).abs() <= bound);
        }
        // quadrature of the same force agrees with the closed form
        let g = Force::formula("exp(-t)").unwrap();
        let ic = InitialConditions::new(y0, y1, Derivative::Caputo).unwrap();
        let cf = solve(&osc, &ic, &f, &Method::ClosedForm, &[t], Parallelism::Sequential).unwrap();
        let q = solve(&osc, &ic, &g, &Method::Quadrature(QuadratureOptions::new(1e-15).unwrap()), &[t], Parallelism::Sequential).unwrap();
        prop_assert!((cf.y[0] - q.y[0]).abs() <= cf.y_error[0] + q.y_error[0], "{} {}", cf.y[0], q.y[0]);
    }

    /// The classical limit c = 0: G = sin(ω t)/(m ω), y for f = 1 is (1 − cos ω t)/k.
    #[test]
    fn undamped_limit(k in 1.0f64..500.0, t in 0.0f64..5.0) {
        let osc = Oscillator::new(1.0, 0.0, k, 0.5).unwrap();
        let f = Force::exp(2.0, 0.0, 0.0).unwrap();
        let r = solve(&osc, &InitialConditions::new(0.0, 1.0, Derivative::RiemannLiouville).unwrap(), &f, &Method::ClosedForm, &[t], Parallelism::Sequential).unwrap();
        let w = k.sqrt();
        let want = (w * t).sin() / w + (1.0 - (w * t).cos()) / k;
        // the exact value in f64 carries the rounding of w t and of its terms
        let exact_err = 4.0 * f64::EPSILON * (1.0 + w * t) * (1.0 / w + 2.0 / k);
        prop_assert!((r.y[0] - want).abs() <= r.y_error[0] + exact_err);
    }
}

#[test]
fn oscillatory_force_quadrature_agrees_with_convolution_bound() {
    // Fig. 4: k = 100, c = 40, α = π/4, f = 2^(−t) ln(t² + 7/10) sin(10πt)^9
    let osc = Oscillator::new(1.0, 40.0, 100.0, std::f64::consts::FRAC_PI_4).unwrap();
    let f = Force::formula("2^(-t)*ln(t^2+7/10)*sin(10*pi*t)^9").unwrap();
    let ts: Vec<f64> = (0..=16).map(|i| i as f64 * 0.125).collect();
    let ic = InitialConditions::rest();
    let q = solve(
        &osc,
        &ic,
        &f,
        &Method::Quadrature(QuadratureOptions::new(1e-15).unwrap()),
        &ts,
        Parallelism::Rayon,
    )
    .unwrap();
    let cv = solve(
        &osc,
        &ic,
        &f,
        &Method::Convolution(ConvolutionOptions::new(1 << 16).unwrap()),
        &ts,
        Parallelism::Rayon,
    )
    .unwrap();
    let scale = q.y.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    for i in 0..ts.len() {
        let d = (q.y[i] - cv.y[i]).abs();
        assert!(
            d <= cv.y_error[i] + q.y_error[i],
            "t={} diff {d:e} bounds {:e} {:e}",
            ts[i],
            cv.y_error[i],
            q.y_error[i]
        );
        // the stepped quadrature's estimate includes the pole pair's position and phase
        // error (as the closed form's does), ~1e-13 of the pole part here
        assert!(
            q.y_error[i] <= 1e-12 * scale,
            "t={} estimate {:e}",
            ts[i],
            q.y_error[i]
        );
    }
}

#[test]
fn sampled_force_between_samples_and_edge_cases() {
    let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4).unwrap();
    let ic = InitialConditions::new(0.5, -1.0, Derivative::Caputo).unwrap();
    let n = 4000;
    let ts: Vec<f64> = (0..=n).map(|i| 2.0 * i as f64 / n as f64).collect();
    let fs: Vec<f64> = ts.iter().map(|t| (-6.0 * t).exp()).collect();
    let force = Force::sampled(Samples::new(ts, fs).unwrap());
    let q = [0.0123, 1.777, 0.5, 2.0, 0.0];
    let r = solve(&osc, &ic, &force, &Method::Auto, &q, Parallelism::Rayon).unwrap();
    assert_eq!(r.method, MethodUsed::Convolution);
    let exact = solve(
        &osc,
        &ic,
        &Force::exp(std::f64::consts::E, -6.0, 0.0).unwrap(),
        &Method::ClosedForm,
        &q,
        Parallelism::Sequential,
    )
    .unwrap();
    for i in 0..q.len() {
        let err = (r.y[i] - exact.y[i]).abs();
        assert!(
            err <= r.y_error[i] + exact.y_error[i],
            "t={} err {err:e} est {:e}",
            q[i],
            r.y_error[i]
        );
        assert!(err < 1e-9, "t={} err {err:e}", q[i]);
    }
    assert!((r.y[4] - 0.5).abs() < 1e-15 && (r.ydot[4] + 1.0).abs() < 1e-15);
    // beyond the samples: an error, not an extrapolation
    let e = solve(
        &osc,
        &ic,
        &force,
        &Method::Auto,
        &[2.5],
        Parallelism::Sequential,
    )
    .unwrap_err();
    assert!(matches!(e, Error::Time { .. }), "{e}");
    // no time points, and t = 0 only
    for m in [
        Method::Auto,
        Method::Quadrature(QuadratureOptions::new(1e-15).unwrap()),
    ] {
        let f = Force::formula("sin(t)").unwrap();
        let r = solve(&osc, &ic, &f, &m, &[], Parallelism::Sequential).unwrap();
        assert!(r.y.is_empty());
        let r = solve(&osc, &ic, &f, &m, &[0.0], Parallelism::Sequential).unwrap();
        assert_eq!((r.y[0], r.ydot[0]), (0.5, -1.0));
    }
    // long times: closed form and quadrature agree at t = 30 (algebraic tail)
    let f = Force::exp(std::f64::consts::E, -1.0, 0.0).unwrap();
    let g = Force::formula("exp(-t)").unwrap();
    let a = solve(
        &osc,
        &ic,
        &f,
        &Method::ClosedForm,
        &[30.0],
        Parallelism::Sequential,
    )
    .unwrap();
    let b = solve(
        &osc,
        &ic,
        &g,
        &Method::Auto,
        &[30.0],
        Parallelism::Sequential,
    )
    .unwrap();
    assert!(
        (a.y[0] - b.y[0]).abs() <= a.y_error[0] + b.y_error[0],
        "{} {}",
        a.y[0],
        b.y[0]
    );
}
