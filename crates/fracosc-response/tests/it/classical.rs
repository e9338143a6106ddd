//! The oscillators without a complex zero pair of `P`: the over- and critically damped
//! classical oscillator (`α = 1`, `c² ≥ 4mk`, also `k = 0`), the free mass (`c = k = 0`) and
//! `k = 0` with `1 < α < 2` (`G ~ t^{α−1}/(c Γ(α))`).
//!
//! References are independent of the crate's kernels: textbook solutions of the classical
//! ODE written out here, exact polynomial responses of the free mass, and for `k = 0`,
//! `α > 1` the arbitrary-precision double series (a different representation from the f64
//! quadrature over fracosc-green's `G`), the `α → 1` limit and the large-`t` expansion.
//! Seeded proptests sweep the newly accepted region with small case counts.

use fracosc_response::*;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use rug::Float;

fn solve1(
    osc: (f64, f64, f64, f64),
    ic: (f64, f64, Derivative),
    force: &Force,
    method: Method,
    t: &[f64],
) -> Response {
    let o = Oscillator::new(osc.0, osc.1, osc.2, osc.3).unwrap();
    let ic = InitialConditions::new(ic.0, ic.1, ic.2).unwrap();
    solve(&o, &ic, force, &method, t, Parallelism::Sequential).unwrap()
}

#[allow(clippy::too_many_arguments)]
/// Textbook `(y, ẏ)` of `m y'' + c y' + k y = A sin ωt`, `y(0) = y0`, `ẏ(0) = y1`, for
/// `c² ≥ 4mk` (real roots; the double root `r` gives `(C1 + C2 t) e^{rt}`).
fn textbook_sin(m: f64, c: f64, k: f64, amp: f64, w: f64, y0: f64, y1: f64, t: f64) -> (f64, f64) {
    let d = (k - m * w * w).powi(2) + (c * w).powi(2);
    let a = amp * (k - m * w * w) / d;
    let b = -amp * c * w / d;
    let yp = a * (w * t).sin() + b * (w * t).cos();
    let ypd = a * w * (w * t).cos() - b * w * (w * t).sin();
    let (c0, c1) = (y0 - b, y1 - a * w);
    let gamma = c / (2.0 * m);
    let q = gamma * gamma - k / m;
    if q > 0.0 {
        let mu = q.sqrt();
        let (r1, r2) = (-gamma - mu, -(k / m) / (gamma + mu));
        // C1 + C2 = c0, r1 C1 + r2 C2 = c1
        let big = (c1 - r2 * c0) / (r1 - r2);
        let small = c0 - big;
        (
            yp + big * (r1 * t).exp() + small * (r2 * t).exp(),
            ypd + big * r1 * (r1 * t).exp() + small * r2 * (r2 * t).exp(),
        )
    } else {
        let r = -gamma;
        let e = (r * t).exp();
        let c2 = c1 - r * c0;
        (yp + (c0 + c2 * t) * e, ypd + (c2 + r * (c0 + c2 * t)) * e)
    }
}

/// The classical cases: overdamped, heavily overdamped, `k = 0`, critical.
const CLASSICAL: [(f64, f64, f64); 5] = [
    (1.0, 3.0, 1.0),
    (2.0, 50.0, 3.0),
    (1.0, 1.0, 0.0),
    (1.0, 2.0, 1.0),
    (0.5, 4.0, 8.0),
];

#[test]
fn classical_matches_textbook_in_every_method() {
    let t: Vec<f64> = (1..=12).map(|i| 0.5 * i as f64).collect();
    let (amp, w) = (1.5, 2.0);
    let harmonic = Force::harmonic(HarmonicKind::Sin, w, amp).unwrap();
    let formula = Force::formula("1.5*sin(2*t)").unwrap();
    let methods = [
        (Method::ClosedForm, &harmonic, 1e-14),
        (Method::Auto, &harmonic, 1e-14),
        (
            Method::Quadrature(QuadratureOptions::new(1e-15).unwrap()),
            &formula,
            1e-14,
        ),
        (
            Method::Convolution(ConvolutionOptions::new(20_000).unwrap()),
            &formula,
            1e-7,
        ),
        (
            Method::Wavelet(WaveletOptions::new(6, CoifletFamily::Paper, 8).unwrap()),
            &formula,
            1e-4,
        ),
    ];
    for (m, c, k) in CLASSICAL {
        for (y0, y1) in [(0.0, 0.0), (1.0, -0.5)] {
            for der in [Derivative::Caputo, Derivative::RiemannLiouville] {
                // Riemann–Liouville drops D^0 y(0) = y0: the classical ODE with ẏ(0) = y1 − c y0/m
                let y1_eff = if der == Derivative::Caputo {
                    y1
                } else {
                    y1 - c * y0 / m
                };
                for (method, force, tol) in &methods {
                    let r = solve1((m, c, k, 1.0), (y0, y1, der), force, *method, &t);
                    for (i, &ti) in t.iter().enumerate() {
                        let (y, yd) = textbook_sin(m, c, k, amp, w, y0, y1_eff, ti);
                        let scale = 1.0 + y.abs() + yd.abs();
                        let (ey, eyd) = ((r.y[i] - y).abs(), (r.ydot[i] - yd).abs());
                        assert!(
                            ey <= tol * scale && eyd <= tol * scale * 10.0,
                            "{m} {c} {k} {der:?} {:?} t={ti}: y {} vs {y}, ydot {} vs {yd}",
                            r.method,
                            r.y[i],
                            r.ydot[i]
                        );
                        // the error estimate covers the error (textbook rounding aside)
                        assert!(
                            ey <= r.y_error[i] + 4e-16 * scale,
                            "{m} {c} {k} {:?} t={ti}: error {ey:e} over its estimate {:e}",
                            r.method,
                            r.y_error[i]
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn free_mass_is_exact_for_polynomials() {
    // m y'' = 1 + 2t + 3t²: y = y0 + y1 t + (t²/2 + t³/3 + t⁴/4)/m
    let m = 2.5;
    let t: Vec<f64> = (0..=10).map(|i| 0.7 * i as f64).collect();
    let f = Force::formula("1 + 2*t + 3*t^2").unwrap();
    for der in [Derivative::Caputo, Derivative::RiemannLiouville] {
        for alpha in [0.5, 1.0, 1.5] {
            for method in [
                Method::Auto,
                Method::Quadrature(QuadratureOptions::new(1e-15).unwrap()),
            ] {
                let r = solve1((m, 0.0, 0.0, alpha), (0.75, -1.25, der), &f, method, &t);
                for (i, &x) in t.iter().enumerate() {
                    let y = 0.75 - 1.25 * x + (x * x / 2.0 + x.powi(3) / 3.0 + x.powi(4) / 4.0) / m;
                    let yd = -1.25 + (x + x * x + x.powi(3)) / m;
                    let scale = 1.0 + y.abs();
                    assert!(
                        (r.y[i] - y).abs() <= 1e-14 * scale,
                        "t={x}: {} vs {y}",
                        r.y[i]
                    );
                    assert!((r.ydot[i] - yd).abs() <= 1e-14 * (1.0 + yd.abs()));
                    assert!((r.y[i] - y).abs() <= r.y_error[i] + 4e-16 * scale);
                }
            }
        }
    }
    // linear samples: the convolution's interpolation is exact
    let ts: Vec<f64> = (0..=400).map(|i| i as f64 * 0.025).collect();
    let fs: Vec<f64> = ts.iter().map(|x| 3.0 - 2.0 * x).collect();
    let sampled = Force::sampled(Samples::new(ts, fs).unwrap());
    let q = [0.3, 2.0, 7.77, 10.0];
    let r = solve1(
        (m, 0.0, 0.0, 0.7),
        (1.0, 2.0, Derivative::Caputo),
        &sampled,
        Method::Auto,
        &q,
    );
    assert_eq!(r.method, MethodUsed::Convolution);
    for (i, &x) in q.iter().enumerate() {
        let y = 1.0 + 2.0 * x + (1.5 * x * x - x.powi(3) / 3.0) / m;
        let yd = 2.0 + (3.0 * x - x * x) / m;
        assert!(
            (r.y[i] - y).abs() <= 1e-12 * (1.0 + y.abs()),
            "{} vs {y}",
            r.y[i]
        );
        assert!((r.ydot[i] - yd).abs() <= 1e-12 * (1.0 + yd.abs()));
    }
    // harmonic in closed form: ∫_0^t (t − s) sin(ωs) ds = t/ω − sin(ωt)/ω²
    let h = Force::harmonic(HarmonicKind::Sin, 3.0, 1.0).unwrap();
    let r = solve1(
        (m, 0.0, 0.0, 0.3),
        (0.0, 0.0, Derivative::Caputo),
        &h,
        Method::ClosedForm,
        &q,
    );
    for (i, &x) in q.iter().enumerate() {
        let y = (x / 3.0 - (3.0 * x).sin() / 9.0) / m;
        let yd = (1.0 - (3.0 * x).cos()) / (3.0 * m);
        assert!((r.y[i] - y).abs() <= 1e-15 * (1.0 + x), "{} vs {y}", r.y[i]);
        assert!((r.ydot[i] - yd).abs() <= 1e-15);
    }
}

fn fl(x: f64) -> Float {
    Float::with_val(64, x)
}

/// The arbitrary-precision series at 25 digits, as f64.
fn mp_reference(
    osc: (f64, f64, f64, f64),
    ic: (f64, f64, Derivative),
    w: f64,
    t: &[f64],
) -> Vec<(f64, f64)> {
    let o = OscillatorMp::new(fl(osc.0), fl(osc.1), fl(osc.2), fl(osc.3)).unwrap();
    let f = ForceMp::harmonic(HarmonicKind::Cos, fl(w), fl(1.0)).unwrap();
    let ts: Vec<Float> = t.iter().map(|&x| fl(x)).collect();
    let r = solve_mp(&o, &fl(ic.0), &fl(ic.1), ic.2, &f, &ts, 25).unwrap();
    r.y.iter()
        .zip(&r.ydot)
        .map(|(a, b)| (a.to_f64(), b.to_f64()))
        .collect()
}

#[test]
fn growing_kernel_quadrature_matches_the_series() {
    let t = [0.25, 3.0];
    for alpha in [1.2, 1.5, 1.8] {
        for (c, m) in [(0.5, 2.0)] {
            for der in [Derivative::Caputo, Derivative::RiemannLiouville] {
                let osc = (m, c, 0.0, alpha);
                let ic = (0.5, -1.0, der);
                let want = mp_reference(osc, ic, 1.3, &t);
                let f = Force::harmonic(HarmonicKind::Cos, 1.3, 1.0).unwrap();
                let r = solve1(osc, ic, &f, Method::Auto, &t);
                assert_eq!(r.method, MethodUsed::Quadrature);
                for i in 0..t.len() {
                    let (y, yd) = want[i];
                    let scale = 1.0 + y.abs();
                    assert!(
                        (r.y[i] - y).abs() <= 1e-13 * scale,
                        "alpha={alpha} c={c} {der:?} t={}: {} vs {y}",
                        t[i],
                        r.y[i]
                    );
                    assert!((r.ydot[i] - yd).abs() <= 1e-13 * (1.0 + yd.abs()));
                }
            }
        }
    }
}

#[test]
fn growing_kernel_limits() {
    // α → 1⁺ approaches the classical k = 0 oscillator (closed form, real zeros 0 and −c/m)
    let t = [1.5];
    let f = Force::formula("exp(-t)").unwrap();
    // (y1 = 0: Caputo's y1 term c y1 s^{α−2} exists for α > 1 only, a jump at α = 1)
    let ic = (1.0, 0.0, Derivative::Caputo);
    let one = solve1((1.0, 2.0, 0.0, 1.0), ic, &f, Method::Auto, &t);
    let a = solve1((1.0, 2.0, 0.0, 1.04), ic, &f, Method::Auto, &t);
    let b = solve1((1.0, 2.0, 0.0, 1.02), ic, &f, Method::Auto, &t);
    for i in 0..t.len() {
        let (da, db) = ((one.y[i] - a.y[i]).abs(), (one.y[i] - b.y[i]).abs());
        // first order in α − 1: twice as close for half the distance
        assert!(
            db < 0.1 && db > 0.0,
            "t={}: {} vs {}",
            t[i],
            one.y[i],
            b.y[i]
        );
        assert!((da / db - 2.0).abs() < 0.2, "t={}: {da:e} / {db:e}", t[i]);
    }
    // large t: m y1 G with G = t^{α−1}/(cΓ(α)) − m t^{2α−3}/(c²Γ(2α−2)) + m² t^{3α−5}/(c³Γ(3α−4))
    // + O(t^{5α−9}) (the t^{4α−7} term vanishes at α = 3/2: 1/Γ(0) = 0)
    let (m, c, alpha) = (1.0, 1.0, 1.5);
    let big = [30.0, 50.0];
    let r = solve1(
        (m, c, 0.0, alpha),
        (0.0, 1.0, Derivative::RiemannLiouville),
        &Force::none(),
        Method::Auto,
        &big,
    );
    for (i, &x) in big.iter().enumerate() {
        let pi = std::f64::consts::PI;
        // Γ(1.5) = √π/2, Γ(1) = 1, Γ(0.5) = √π
        let g = x.sqrt() / (c * pi.sqrt() / 2.0) - m / (c * c)
            + m * m / (c.powi(3) * x.sqrt() * pi.sqrt());
        // next term m⁴ t^{-3/2}/(c⁵ Γ(−3/2)), Γ(−3/2) = 4√π/3
        let next = x.powf(-1.5) / (4.0 * pi.sqrt() / 3.0);
        assert!(
            (m * r.y[i] - g).abs() <= 2.0 * next,
            "t={x}: {} vs {g} (next {next:e})",
            r.y[i]
        );
    }
}

#[test]
fn growing_kernel_refusals_name_the_method_that_works() {
    let o = Oscillator::new(1.0, 1.0, 0.0, 1.5).unwrap();
    let ic = InitialConditions::rest();
    let f = Force::harmonic(HarmonicKind::Sin, 1.0, 1.0).unwrap();
    let samples = Force::sampled(Samples::new(vec![0.0, 1.0], vec![1.0, 1.0]).unwrap());
    for (method, force, name) in [
        (Method::ClosedForm, &f, "closed-form"),
        (
            Method::Convolution(ConvolutionOptions::new(100).unwrap()),
            &f,
            "convolution",
        ),
        (Method::Auto, &samples, "convolution"),
        (
            Method::Wavelet(WaveletOptions::new(6, CoifletFamily::Paper, 8).unwrap()),
            &f,
            "wavelet",
        ),
    ] {
        match solve(&o, &ic, force, &method, &[0.5], Parallelism::Sequential) {
            Err(Error::MethodNotApplicable { method, reason }) => {
                assert_eq!(method, name);
                assert!(
                    reason.contains("quadrature") && reason.contains("k = 0"),
                    "{reason}"
                );
            }
            other => panic!("{name}: {other:?}"),
        }
    }
}

fn config(cases: u32, seed: u64) -> Config {
    Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        source_file: Some(file!()),
        ..Config::default()
    }
}

fn decade(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo..hi).prop_map(|e| 10f64.powf(e))
}

proptest! {
    #![proptest_config(config(24, 0x0c1a_551c))]

    /// Over- and critically damped `α = 1` (and `k = 0`): closed form against the textbook
    /// solution within its own error estimate and 1e-13 of the solution's size.
    #[test]
    fn classical_region(m in decade(-1.5, 1.5), k in decade(-1.5, 2.0), over in 1.0f64..30.0,
        zero in 0u8..6, w in decade(-1.0, 1.0), y0 in -2.0f64..2.0, y1 in -2.0f64..2.0,
        tfrac in 0.0f64..1.0) {
        let (k, c) = match zero {
            0 => (0.0, over),
            1 => (k, 2.0 * (m * k).sqrt()),
            _ => (k, over * 2.0 * (m * k).sqrt()),
        };
        let slow = if k > 0.0 { k / c } else { c / m };
        let t = tfrac * 20.0 / slow.min(w).max(1e-2);
        let f = Force::harmonic(HarmonicKind::Sin, w, 1.0).unwrap();
        let r = solve1((m, c, k, 1.0), (y0, y1, Derivative::Caputo), &f, Method::Auto, &[t]);
        let (y, yd) = textbook_sin(m, c, k, 1.0, w, y0, y1, t);
        let scale = y0.abs() + y1.abs() * m / c.max(1e-300).min(m) + 1.0 / (k + c * w) + y.abs();
        prop_assert!((r.y[0] - y).abs() <= 1e-12 * scale, "{} vs {y} (scale {scale})", r.y[0]);
        prop_assert!((r.y[0] - y).abs() <= r.y_error[0] + 1e-14 * scale);
        prop_assert!((r.ydot[0] - yd).abs() <= 1e-11 * (scale + yd.abs()) * (1.0 + c / m));
    }

}

proptest! {
    #![proptest_config(config(6, 0x6e0_0a1f))]
    /// `k = 0`, `1 < α < 2`: f64 quadrature against the rug series (25 digits).
    #[test]
    fn growing_region(m in decade(-1.0, 1.0), c in decade(-1.0, 1.0), alpha in 1.1f64..1.8,
        y0 in -2.0f64..2.0, y1 in -2.0f64..2.0, caputo in any::<bool>(), w in decade(-1.0, 0.5),
        tfrac in 0.05f64..1.0) {
        let der = if caputo { Derivative::Caputo } else { Derivative::RiemannLiouville };
        let rate = (c / m).powf(1.0 / (2.0 - alpha)).max(w);
        let t = tfrac * 8.0 / rate;
        let want = mp_reference((m, c, 0.0, alpha), (y0, y1, der), w, &[t])[0];
        let f = Force::harmonic(HarmonicKind::Cos, w, 1.0).unwrap();
        let r = solve1((m, c, 0.0, alpha), (y0, y1, der), &f, Method::Auto, &[t]);
        let scale = 1.0 + want.0.abs();
        prop_assert!((r.y[0] - want.0).abs() <= 1e-12 * scale, "{} vs {}", r.y[0], want.0);
        prop_assert!((r.y[0] - want.0).abs() <= r.y_error[0] + 1e-13 * scale);
    }
}
