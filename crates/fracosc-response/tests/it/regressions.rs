//! Regression tests of the wrong numbers, hangs and false error estimates of issue 9 on the
//! f64 response path, each against an independent reference.

use crate::allowance::{ESTIMATE_USEFUL, EXP_STEADY, PHASE_LOSS_MIN};
use fracosc_response::*;
use rug::Float;

fn rest() -> InitialConditions {
    InitialConditions::rest()
}

fn run(osc: &Oscillator, f: &Force, m: &Method, t: &[f64]) -> Result<Response, Error> {
    solve(osc, &rest(), f, m, t, Parallelism::Sequential)
}

#[test]
fn forces_are_validated_when_built() {
    // `Force::Exp { h: -1.0, .. }` can no longer be written; the constructor refuses it
    let e = Force::exp(-1.0, 1.0, 0.0).unwrap_err();
    assert!(matches!(e, Error::ForceParameter { name: "h", .. }), "{e}");
    let e = Force::exp(2.0, f64::NAN, 0.0).unwrap_err();
    assert!(matches!(e, Error::ForceParameter { name: "v", .. }), "{e}");
    let e = Force::harmonic(HarmonicKind::Sin, f64::INFINITY, 1.0).unwrap_err();
    assert!(
        matches!(e, Error::ForceParameter { name: "omega", .. }),
        "{e}"
    );
    let f = Force::exp(2.0, -1.0, 0.5).unwrap();
    assert!(
        matches!(f.kind(), ForceKind::Exp { h, v, theta } if h == 2.0 && v == -1.0 && theta == 0.5)
    );
    assert!(matches!(Force::none().kind(), ForceKind::None));
}

#[test]
fn growing_exponential_near_the_f64_limit_is_computed() {
    // was `inf, NaN` at t = 700, 710 although y(700) ≈ 4e303. For large t the response is the
    // particular solution e^t / P(1), P(1) = m + c + k, plus a transient below 1e-300 of it.
    let osc = Oscillator::new(1.0, 0.5, 1.0, 0.5).unwrap();
    let f = Force::exp(std::f64::consts::E, 1.0, 0.0).unwrap();
    let r = run(&osc, &f, &Method::Auto, &[700.0, 709.0]).unwrap();
    for i in 0..2 {
        let want = r.t[i].exp() / 2.5;
        assert!(r.y[i].is_finite() && r.ydot[i].is_finite());
        let err = (r.y[i] - want).abs();
        assert!(
            err <= r.y_error[i],
            "t={} {} vs {want} ± {}",
            r.t[i],
            r.y[i],
            r.y_error[i]
        );
        assert!(err <= EXP_STEADY * want, "{err:e}");
        assert!((r.ydot[i] - want).abs() <= r.ydot_error[i]);
    }
    // y(710) = e^710/2.5 ≈ 8.9e307 is still finite; y(711) is not: a typed error, not inf
    let e = run(&osc, &f, &Method::Auto, &[712.0]).unwrap_err();
    assert!(matches!(e, Error::Overflow { quantity: "y", .. }), "{e}");
}

/// `Im(A e^{iωt} / P(iω))` with the phase `ω t` taken exactly (rug) — the steady state of
/// `A sin ωt`, which `y` reaches to far below 1e-10 by `t = 1e15`.
fn steady_sin(osc: &Oscillator, omega: f64, t: f64) -> f64 {
    let p = 256;
    let ph = Float::with_val(p, omega) * Float::with_val(p, t);
    let (s, c) = (ph.clone().sin().to_f64(), ph.cos().to_f64());
    let iw = num_complex::Complex64::new(0.0, omega);
    let pw = osc.m() * iw * iw + osc.c() * iw.powf(osc.alpha()) + osc.k();
    (num_complex::Complex64::new(c, s) / pw).im
}

#[test]
fn large_phases_are_in_the_error_estimate() {
    // `--force-harmonic sin,0.1 --t 1e15` was off by 5e-3 with y_error 1.6e-15: the rounding
    // of ω t alone moves the phase by 5.6e-3
    let osc = Oscillator::new(1.0, 0.5, 1.0, 0.5).unwrap();
    let f = Force::harmonic(HarmonicKind::Sin, 0.1, 1.0).unwrap();
    let r = run(&osc, &f, &Method::Auto, &[1e15]).unwrap();
    let want = steady_sin(&osc, 0.1, 1e15);
    let err = (r.y[0] - want).abs();
    assert!(
        err <= r.y_error[0],
        "{} vs {want}: err {err:e} > {:e}",
        r.y[0],
        r.y_error[0]
    );
    assert!(err > PHASE_LOSS_MIN, "the phase loss is real: {err:e}");
    // beyond |ω t| = 2^52 no digit of the phase is left: refused, not NaN
    let e = run(
        &osc,
        &Force::harmonic(HarmonicKind::Sin, 3.0, 1.0).unwrap(),
        &Method::Auto,
        &[1e308],
    )
    .unwrap_err();
    assert!(matches!(e, Error::Time { .. }), "{e}");
}

#[test]
fn damping_ratios_beyond_the_kernel_are_refused() {
    // m = 1e-140, c = k = 1: ε = c ω0^α / k = 1e35; was y = -5.9e-27 ± 3.8e-41 (true -0.2589)
    for m in [1e-140, 1e-300] {
        let osc = Oscillator::new(m, 1.0, 1.0, 0.5).unwrap();
        let f = Force::harmonic(HarmonicKind::Sin, 3.0, 1.0).unwrap();
        let e = run(&osc, &f, &Method::Auto, &[2.0]).unwrap_err();
        assert!(
            matches!(e, Error::DampingRatio { ratio, .. } if ratio > 1e12),
            "{e}"
        );
    }
    // a damping ratio of one at extreme scales is fine: m = c = k = 1e-200 is m = c = k = 1
    let a = Oscillator::new(1e-200, 1e-200, 1e-200, 0.5).unwrap();
    let b = Oscillator::new(1.0, 1.0, 1.0, 0.5).unwrap();
    let f = Force::harmonic(HarmonicKind::Sin, 3.0, 1e-200).unwrap();
    let g = Force::harmonic(HarmonicKind::Sin, 3.0, 1.0).unwrap();
    let ra = run(&a, &f, &Method::Auto, &[2.0]).unwrap();
    let rb = run(&b, &g, &Method::Auto, &[2.0]).unwrap();
    assert!((ra.y[0] - rb.y[0]).abs() <= ra.y_error[0] + rb.y_error[0]);
    assert!(ra.y_error[0] <= ESTIMATE_USEFUL, "{:e}", ra.y_error[0]);
}

#[test]
fn expensive_requests_are_refused_up_front() {
    let osc = Oscillator::new(1.0, 0.5, 1.0, 0.5).unwrap();
    let f = Force::formula("sin(t)").unwrap();
    // `--t 1e6` with a formula force ground for more than a minute
    let e = run(&osc, &f, &Method::Auto, &[1e6]).unwrap_err();
    assert!(
        matches!(
            e,
            Error::TooExpensive {
                what: "the duhamel quadrature",
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("convolution"), "{e}");
    // `--m 1e-10` and `--c 1e10` with a formula force likewise
    for osc in [
        Oscillator::new(1e-10, 1.0, 1.0, 0.5).unwrap(),
        Oscillator::new(1.0, 1e10, 1.0, 0.5).unwrap(),
    ] {
        let e = run(&osc, &f, &Method::Auto, &[2.0]).unwrap_err();
        assert!(matches!(e, Error::TooExpensive { .. }), "{e}");
    }
    // `--steps 100000000`
    let e = ConvolutionOptions::new(100_000_000).unwrap_err();
    assert!(matches!(e, Error::Option { name: "steps", .. }), "{e}");
    assert!(ConvolutionOptions::new(MAX_CONVOLUTION_STEPS).is_ok());
    // the same request by convolution runs
    let cm = Method::Convolution(ConvolutionOptions::new(200_000).unwrap());
    let r = run(&osc, &f, &cm, &[1e4]).unwrap();
    assert!(r.y[0].is_finite() && r.y_error[0].is_finite());
}

#[test]
fn caputo_kernel_small_alpha_mass() {
    // found by the differential suite: m = c = k = 1, α = 0.01, Caputo y0 = 0.676 was off by
    // 5.6e-7 (the Caputo kernel's mass below r = e^-700 was its leading power only)
    let (y0, t) = (0.6759131002154597, 1.4053757224820802);
    let osc = Oscillator::new(1.0, 1.0, 1.0, 0.01).unwrap();
    let ic = InitialConditions::new(y0, 0.0, Derivative::Caputo).unwrap();
    let r = solve(
        &osc,
        &ic,
        &Force::none(),
        &Method::ClosedForm,
        &[t],
        Parallelism::Sequential,
    )
    .unwrap();
    let p = 200;
    let f = |x: f64| Float::with_val(p, x);
    let om = OscillatorMp::new(f(1.0), f(1.0), f(1.0), f(0.01)).unwrap();
    let want = solve_mp(
        &om,
        &f(y0),
        &f(0.0),
        Derivative::Caputo,
        &ForceMp::none(),
        &[f(t)],
        30,
    )
    .unwrap()
    .y[0]
        .to_f64();
    let err = (r.y[0] - want).abs();
    assert!(
        err <= r.y_error[0],
        "{} vs {want}: {err:e} > {:e}",
        r.y[0],
        r.y_error[0]
    );
}
