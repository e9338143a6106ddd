//! Derived outputs: acceleration, damper and spring forces, dissipated energy — against exact
//! classical solutions, fracosc-green's independent `G''`, the Bagley–Torvik solution and the
//! work balance.

use fracosc_response::*;

const ALL: [Output; 4] = [
    Output::Yddot,
    Output::Damper,
    Output::Spring,
    Output::Energy,
];

fn quad() -> Method {
    Method::Quadrature(QuadratureOptions::new(1e-15).unwrap())
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |a, x| a.max(x.abs()))
}

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on the Legendre recurrence).
fn gauss(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    for i in 0..n {
        let mut z = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, z);
            for k in 2..=n {
                let kf = k as f64;
                let p2 = ((2.0 * kf - 1.0) * z * p1 - (kf - 1.0) * p0) / kf;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (z * p1 - p0) / (z * z - 1.0);
            let dz = p1 / dp;
            z -= dz;
            if dz.abs() < 1e-16 {
                break;
            }
        }
        x[i] = z;
        w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
    (x, w)
}

/// The classical oscillator `m ÿ + c ẏ + k y = A cos(ω t)` (underdamped or `c = 0`):
/// `(y, ẏ, ÿ)` exactly.
#[allow(clippy::too_many_arguments)]
fn classical(m: f64, c: f64, k: f64, a: f64, w: f64, y0: f64, y1: f64, t: f64) -> [f64; 3] {
    // particular: Re[A e^{iωt} / (k − mω² + i c ω)]
    let (dr, di) = (k - m * w * w, c * w);
    let d2 = dr * dr + di * di;
    let (pr, pi) = (a * dr / d2, -a * di / d2);
    let yp = |t: f64| {
        let (s, co) = (w * t).sin_cos();
        [
            pr * co - pi * s,
            w * (-pr * s - pi * co),
            -w * w * (pr * co - pi * s),
        ]
    };
    let p0 = yp(0.0);
    let z = c / (2.0 * m);
    let wd = (k / m - z * z).sqrt();
    let c1 = y0 - p0[0];
    let c2 = (y1 - p0[1] + z * c1) / wd;
    let e = (-z * t).exp();
    let (s, co) = (wd * t).sin_cos();
    let h = e * (c1 * co + c2 * s);
    let hd = e * ((-z * c1 + wd * c2) * co + (-z * c2 - wd * c1) * s);
    let hdd = -(c / m) * hd - (k / m) * h;
    let p = yp(t);
    [h + p[0], hd + p[1], hdd + p[2]]
}

fn check_classical(m: f64, c: f64, k: f64, alpha: f64, der: Derivative, rel: f64) {
    let (a, w, y0, y1) = (1.5, 2.5, 0.3, -0.2);
    let osc = Oscillator::new(m, c, k, alpha).unwrap();
    let ic = InitialConditions::new(y0, y1, der).unwrap();
    let ts: Vec<f64> = (0..=40).map(|i| 0.25 * i as f64).collect();
    let exact: Vec<[f64; 3]> = ts
        .iter()
        .map(|&t| classical(m, c, k, a, w, y0, y1, t))
        .collect();
    let acc_scale = exact.iter().fold(0.0f64, |s, e| s.max(e[2].abs()));
    for (force, method) in [
        (
            Force::harmonic(HarmonicKind::Cos, w, a).unwrap(),
            Method::ClosedForm,
        ),
        (Force::formula("1.5*cos(2.5*t)").unwrap(), quad()),
    ] {
        let r = solve_outputs(
            &osc,
            &ic,
            &force,
            &method,
            &ts,
            Parallelism::Sequential,
            &ALL,
        )
        .unwrap();
        let ydd = r.yddot.as_ref().unwrap();
        let damper = r.damper.as_ref().unwrap();
        for i in 0..ts.len() {
            let err = (ydd.values[i] - exact[i][2]).abs();
            assert!(
                err <= ydd.error[i] && ydd.error[i] <= rel * acc_scale,
                "yddot t={} got {} exact {} err {err:e} est {:e}",
                ts[i],
                ydd.values[i],
                exact[i][2],
                ydd.error[i]
            );
            // the damper force is c ẏ
            let d = c * exact[i][1];
            assert!(
                (damper.values[i] - d).abs() <= damper.error[i],
                "damper t={} got {} exact {d} est {:e}",
                ts[i],
                damper.values[i],
                damper.error[i]
            );
            let s = r.spring.as_ref().unwrap();
            assert!((s.values[i] - k * exact[i][0]).abs() <= s.error[i]);
        }
    }
}

#[test]
fn acceleration_of_the_undamped_oscillator_is_exact() {
    check_classical(2.0, 0.0, 8.0, 0.5, Derivative::Caputo, 1e-13);
    check_classical(2.0, 0.0, 8.0, 0.5, Derivative::RiemannLiouville, 1e-13);
}

#[test]
fn acceleration_of_the_classical_damped_oscillator_is_exact() {
    check_classical(1.0, 0.4, 4.0, 1.0, Derivative::Caputo, 1e-13);
}

#[test]
fn classical_energy_is_the_integral_of_c_ydot_squared() {
    // ∫ c ẏ² of the exact solution by a fine composite Gauss rule
    let (m, c, k) = (1.0, 0.4, 4.0);
    let osc = Oscillator::new(m, c, k, 1.0).unwrap();
    let ic = InitialConditions::new(0.3, -0.2, Derivative::Caputo).unwrap();
    let force = Force::harmonic(HarmonicKind::Cos, 2.5, 1.5).unwrap();
    let ts = [0.5, 2.0, 7.5];
    let r = solve_outputs(
        &osc,
        &ic,
        &force,
        &Method::ClosedForm,
        &ts,
        Parallelism::Sequential,
        &[Output::Energy],
    )
    .unwrap();
    let e = r.energy.unwrap();
    let (x, w) = gauss(30);
    for (i, &t) in ts.iter().enumerate() {
        let panels = 200;
        let h = t / panels as f64;
        let mut exact = 0.0;
        for p in 0..panels {
            for (xi, wi) in x.iter().zip(&w) {
                let s = h * (p as f64 + 0.5 + 0.5 * xi);
                let yd = classical(m, c, k, 1.5, 2.5, 0.3, -0.2, s)[1];
                exact += 0.5 * h * wi * c * yd * yd;
            }
        }
        let err = (e.values[i] - exact).abs();
        assert!(
            err <= e.error[i] && e.error[i] <= 1e-12 * exact.abs(),
            "t={t} energy {} exact {exact} err {err:e} est {:e}",
            e.values[i],
            e.error[i]
        );
    }
}

#[test]
fn fractional_free_acceleration_matches_fracosc_green() {
    // y = m y1 G (RL, y0 = 0, no force): ÿ = m y1 G'', G'' from fracosc-green's own algorithms
    for (alpha, c, k) in [(std::f64::consts::FRAC_PI_4, 20.0, 400.0), (0.3, 1.0, 1.0)] {
        let osc = Oscillator::new(1.0, c, k, alpha).unwrap();
        let green = fracosc_green::Green::new(osc).unwrap();
        let ic = InitialConditions::new(0.0, 2.0, Derivative::RiemannLiouville).unwrap();
        let ts: Vec<f64> = (1..=30).map(|i| 0.1 * i as f64).collect();
        let r = solve_outputs(
            &osc,
            &ic,
            &Force::none(),
            &Method::Auto,
            &ts,
            Parallelism::Sequential,
            &[Output::Yddot],
        )
        .unwrap();
        let ydd = r.yddot.unwrap();
        let g2: Vec<f64> = ts
            .iter()
            .map(|&t| 2.0 * green.eval(t, Kernel::D2G).unwrap())
            .collect();
        let scale = max_abs(&g2);
        for i in 0..ts.len() {
            let err = (ydd.values[i] - g2[i]).abs();
            assert!(
                err <= 1e-13 * scale && err <= ydd.error[i] && ydd.error[i] <= 1e-12 * scale,
                "alpha={alpha} t={} {} {} err {err:e} est {:e}",
                ts[i],
                ydd.values[i],
                g2[i],
                ydd.error[i]
            );
        }
    }
}

#[test]
fn methods_agree_on_the_fractional_acceleration() {
    let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4).unwrap();
    let ic = InitialConditions::new(1.0, 0.5, Derivative::Caputo).unwrap();
    let ts: Vec<f64> = (0..=20).map(|i| 0.1 * i as f64).collect();
    let cf = solve_outputs(
        &osc,
        &ic,
        &Force::exp(std::f64::consts::E, -6.0, 0.0).unwrap(),
        &Method::ClosedForm,
        &ts,
        Parallelism::Sequential,
        &ALL,
    )
    .unwrap();
    let f = Force::formula("exp(-6*t)").unwrap();
    let q = solve_outputs(
        &osc,
        &ic,
        &f,
        &quad(),
        &ts,
        Parallelism::Rayon,
        &[Output::Yddot, Output::Damper],
    )
    .unwrap();
    let conv = solve_outputs(
        &osc,
        &ic,
        &f,
        &Method::Convolution(ConvolutionOptions::new(20_000).unwrap()),
        &ts,
        Parallelism::Rayon,
        &[Output::Yddot, Output::Damper],
    )
    .unwrap();
    for out in [Output::Yddot, Output::Damper] {
        let (a, ea) = cf.get(out).unwrap();
        let (b, eb) = q.get(out).unwrap();
        let scale = max_abs(a);
        for i in 0..ts.len() {
            assert!(
                (a[i] - b[i]).abs() <= ea[i] + eb[i] && ea[i] <= 1e-12 * scale,
                "{} t={} closed form {} quadrature {} ({:e}, {:e})",
                out.name(),
                ts[i],
                a[i],
                b[i],
                ea[i],
                eb[i]
            );
        }
    }
    for out in [Output::Yddot, Output::Damper] {
        let (a, ea) = cf.get(out).unwrap();
        let (b, eb) = conv.get(out).unwrap();
        let scale = max_abs(a);
        for i in 0..ts.len() {
            assert!(
                (a[i] - b[i]).abs() <= ea[i] + eb[i] && eb[i] <= 1e-5 * scale,
                "{} t={} closed form {} convolution {} ({:e}, {:e})",
                out.name(),
                ts[i],
                a[i],
                b[i],
                ea[i],
                eb[i]
            );
        }
    }
}

/// `∫_0^t f ẏ − [m ẏ²/2 + k y²/2]_0^t`, with `∫ f ẏ` by a composite Gauss rule graded
/// toward 0, from the computed `ẏ`.
fn work_balance(
    osc: &Oscillator,
    ic: &InitialConditions,
    force: &Force,
    method: &Method,
    t: f64,
) -> f64 {
    let (x, w) = gauss(24);
    let mut nodes = Vec::new();
    let mut bounds = vec![0.0];
    let mut edge = t * 0.25f64.powi(20);
    while edge < 0.05 * t {
        bounds.push(edge);
        edge *= 2.0;
    }
    let n = 200;
    for i in 1..=n {
        bounds.push(t * i as f64 / n as f64);
    }
    for p in bounds.windows(2) {
        let (a, b) = (p[0], p[1]);
        for (xi, wi) in x.iter().zip(&w) {
            nodes.push((0.5 * (a + b) + 0.5 * (b - a) * xi, 0.5 * (b - a) * wi));
        }
    }
    let ts: Vec<f64> = nodes.iter().map(|n| n.0).collect();
    let r = solve(osc, ic, force, method, &ts, Parallelism::Rayon).unwrap();
    let mut work = 0.0;
    for (j, (s, wt)) in nodes.iter().enumerate() {
        work += wt * force.eval(*s).unwrap() * r.ydot[j];
    }
    let end = solve(osc, ic, force, method, &[t], Parallelism::Sequential).unwrap();
    let (m, k) = (osc.m(), osc.k());
    let energy = |y: f64, v: f64| 0.5 * m * v * v + 0.5 * k * y * y;
    work - (energy(end.y[0], end.ydot[0]) - energy(ic.y0(), ic.y1()))
}

#[test]
fn energy_balances_the_work_of_the_force() {
    let pi4 = std::f64::consts::FRAC_PI_4;
    let e = std::f64::consts::E;
    let cases = [
        // (m, c, k, alpha, y0, y1, derivative, force, t)
        (
            1.0,
            20.0,
            400.0,
            pi4,
            1.0,
            0.0,
            Derivative::Caputo,
            Force::exp(e, -6.0, 0.0),
            1.5,
        ),
        (
            1.0,
            2.0,
            4.0,
            0.5,
            0.0,
            1.0,
            Derivative::RiemannLiouville,
            Force::harmonic(HarmonicKind::Sin, 3.0, 1.0),
            4.0,
        ),
        (
            1.0,
            1.0,
            1.0,
            1.5,
            0.0,
            1.0,
            Derivative::RiemannLiouville,
            Ok(Force::none()),
            3.0,
        ),
        (
            2.0,
            0.5,
            3.0,
            1.7,
            0.5,
            -1.0,
            Derivative::Caputo,
            Force::harmonic(HarmonicKind::Cos, 1.0, 1.0),
            5.0,
        ),
    ];
    for (m, c, k, alpha, y0, y1, der, force, t) in cases {
        let osc = Oscillator::new(m, c, k, alpha).unwrap();
        let ic = InitialConditions::new(y0, y1, der).unwrap();
        let force = force.unwrap();
        let r = solve_outputs(
            &osc,
            &ic,
            &force,
            &Method::Auto,
            &[t],
            Parallelism::Rayon,
            &[Output::Energy],
        )
        .unwrap();
        let e = r.energy.unwrap();
        let balance = work_balance(&osc, &ic, &force, &Method::Auto, t);
        let scale = 0.5 * m * y1 * y1 + 0.5 * k * y0 * y0 + e.values[0].abs();
        assert!(
            (e.values[0] - balance).abs() <= 1e-11 * scale && e.error[0] <= 1e-10 * scale,
            "alpha={alpha}: energy {} balance {balance} est {:e}",
            e.values[0],
            e.error[0]
        );
    }
}

#[test]
fn bagley_torvik_has_no_acceleration_nor_damper_force() {
    // y'' + D^{3/2} y + y = 1 + t, y(0) = y'(0) = 1 (Caputo): y = 1 + t
    let osc = Oscillator::new(1.0, 1.0, 1.0, 1.5).unwrap();
    let ic = InitialConditions::new(1.0, 1.0, Derivative::Caputo).unwrap();
    let ts = [0.0, 0.5, 1.0, 1.5, 2.0];
    let r = solve_outputs(
        &osc,
        &ic,
        &Force::formula("1+t").unwrap(),
        &Method::Auto,
        &ts,
        Parallelism::Rayon,
        &[Output::Yddot, Output::Damper, Output::Spring],
    )
    .unwrap();
    for out in [Output::Yddot, Output::Damper] {
        let (v, e) = r.get(out).unwrap();
        for i in 0..ts.len() {
            assert!(
                v[i].abs() <= e[i] && e[i] < 1e-11,
                "{} t={} {} est {:e}",
                out.name(),
                ts[i],
                v[i],
                e[i]
            );
        }
    }
    let (s, _) = r.get(Output::Spring).unwrap();
    assert!((s[4] - 3.0).abs() < 1e-13);
}

#[test]
fn unsupported_outputs_are_refused() {
    let osc = Oscillator::new(1.0, 2.0, 4.0, 0.5).unwrap();
    let samples = Force::sampled(Samples::new(vec![0.0, 1.0, 2.0], vec![0.0, 1.0, 0.0]).unwrap());
    let e = solve_outputs(
        &osc,
        &InitialConditions::rest(),
        &samples,
        &Method::Auto,
        &[0.5],
        Parallelism::Sequential,
        &[Output::Damper],
    )
    .unwrap_err();
    assert!(
        matches!(
            e,
            Error::OutputNotSupported {
                output: "damper",
                ..
            }
        ),
        "{e}"
    );
    // spring is available for samples
    let r = solve_outputs(
        &osc,
        &InitialConditions::rest(),
        &samples,
        &Method::Auto,
        &[0.5],
        Parallelism::Sequential,
        &[Output::Spring],
    )
    .unwrap();
    assert_eq!(r.spring.unwrap().values[0], 4.0 * r.response.y[0]);
    let rl = InitialConditions::new(1.0, 0.0, Derivative::RiemannLiouville).unwrap();
    let e = solve_outputs(
        &osc,
        &rl,
        &Force::none(),
        &Method::Auto,
        &[0.5],
        Parallelism::Sequential,
        &[Output::Yddot],
    )
    .unwrap_err();
    assert!(e.to_string().contains("Caputo"), "{e}");
}

#[test]
fn without_a_damper_the_damper_force_and_energy_are_exactly_zero() {
    // free mass and undamped spring: f − m ÿ − k y would leave its rounding
    for (k, alpha) in [(0.0, 0.5), (1.0, 1.5), (2.0, 1.0)] {
        let osc = Oscillator::new(1.0, 0.0, k, alpha).unwrap();
        let ic = InitialConditions::new(0.0, 0.5, Derivative::Caputo).unwrap();
        let ts = [0.0, 1.0, 5.0, 13.0];
        let r = solve_outputs(
            &osc,
            &ic,
            &Force::formula("sin(t)").unwrap(),
            &Method::Auto,
            &ts,
            Parallelism::Sequential,
            &[Output::Yddot, Output::Damper, Output::Energy],
        )
        .unwrap();
        let d = r.damper.unwrap();
        let e = r.energy.unwrap();
        assert!(d.values.iter().chain(&d.error).all(|&v| v == 0.0), "{d:?}");
        assert!(e.values.iter().chain(&e.error).all(|&v| v == 0.0), "{e:?}");
        // and the acceleration is the force balance itself: ÿ = f − k y
        let a = r.yddot.unwrap();
        let (yv, ye) = (&r.response.y, &r.response.y_error);
        for i in 0..ts.len() {
            let want = ts[i].sin() - k * yv[i];
            assert!(
                (a.values[i] - want).abs() <= a.error[i] + k * ye[i] + 1e-15,
                "k = {k}, t = {}: {} vs {want}",
                ts[i],
                a.values[i]
            );
        }
    }
}

#[test]
fn a_jump_of_a_formula_load_reaches_the_acceleration() {
    // f = 8 on [0, 1), 0 after: ÿ = 8 (G'(t) − G'(t − 1)) beyond the jump, the Dirac term of
    // f' at t = 1 included; the damper force c D^α y = f − m ÿ − k y follows it
    let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4).unwrap();
    let f = Force::formula("8*heaviside(1-t)").unwrap();
    let t = [0.5, 1.5, 2.5];
    let r = solve_outputs(
        &osc,
        &InitialConditions::rest(),
        &f,
        &Method::Auto,
        &t,
        Parallelism::Sequential,
        &[Output::Yddot, Output::Damper],
    )
    .unwrap();
    let g = fracosc_green::Green::new(osc).unwrap();
    let dg = |x: f64| g.eval(x, fracosc_green::Kernel::DG).unwrap();
    let acc = r.yddot.as_ref().unwrap();
    let damper = r.damper.as_ref().unwrap();
    for (i, &x) in t.iter().enumerate() {
        let exact = if x > 1.0 {
            8.0 * (dg(x) - dg(x - 1.0))
        } else {
            8.0 * dg(x)
        };
        assert!(
            (acc.values[i] - exact).abs() <= acc.error[i].max(1e-15),
            "t = {x}: {} vs {exact} (estimate {})",
            acc.values[i],
            acc.error[i]
        );
        let fx = if x < 1.0 { 8.0 } else { 0.0 };
        let d = fx - acc.values[i] - 400.0 * r.response.y[i];
        assert!((damper.values[i] - d).abs() <= 1e-12);
    }
    // the dissipated energy is not computed across a jump
    let e = solve_outputs(
        &osc,
        &InitialConditions::rest(),
        &f,
        &Method::Auto,
        &t,
        Parallelism::Sequential,
        &[Output::Energy],
    )
    .unwrap_err();
    assert!(
        matches!(
            e,
            Error::OutputNotSupported {
                output: "energy",
                ..
            }
        ),
        "{e}"
    );
}
