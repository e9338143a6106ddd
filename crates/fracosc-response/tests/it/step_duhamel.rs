//! The public stepping of exponential-sum kernels ([`step_duhamel`]): against the exact
//! convolutions of exponentials with harmonic and exponential force components, its
//! parameter checks, and thread independence.

use fracosc_response::{Error, Parallelism, StepMode, step_duhamel};
use num_complex::Complex64;

fn c(re: f64, im: f64) -> Complex64 {
    Complex64::new(re, im)
}

/// `∫_0^t e^{μ(t−τ)} e^{λτ} dτ` (μ ≠ λ).
fn conv(mu: Complex64, lambda: Complex64, t: f64) -> Complex64 {
    ((mu * t).exp() - (lambda * t).exp()) / (mu - lambda)
}

#[test]
fn sums_of_exponentials_match_the_exact_convolutions() {
    // a pole pair (one mode, twice the weight), a slow and a stiff real mode; two outputs,
    // two force components sin(2t) and exp(-t/2)
    let modes = vec![
        StepMode::new(
            c(-0.2, 3.0),
            vec![c(0.4, -0.1), c(0.0, 0.3), c(-0.2, 0.05), c(0.1, 0.1)],
            0.0,
        )
        .unwrap(),
        StepMode::new(
            c(-0.05, 0.0),
            vec![c(1.0, 0.0), c(-0.5, 0.0), c(0.25, 0.0), c(2.0, 0.0)],
            0.0,
        )
        .unwrap(),
        StepMode::new(
            c(-1e6, 0.0),
            vec![c(3e5, 0.0), c(1e5, 0.0), c(-2e5, 0.0), c(4e5, 0.0)],
            0.0,
        )
        .unwrap(),
    ];
    let force = |x: f64, out: &mut [f64]| -> Result<(), Error> {
        out[0] = (2.0 * x).sin();
        out[1] = (-0.5 * x).exp();
        Ok(())
    };
    let t: Vec<f64> = (0..=60).map(|i| 0.25 * i as f64).collect();
    let r = step_duhamel(&modes, 2, 2, &force, &t, 1e-15, Parallelism::Sequential).unwrap();
    let mut exact = vec![vec![0.0; t.len()]; 2];
    let mut exact_d = vec![vec![0.0; t.len()]; 2];
    for (k, &tk) in t.iter().enumerate() {
        for m in &modes {
            let mu = m.rate();
            let z = [
                (conv(mu, c(0.0, 2.0), tk) - conv(mu, c(0.0, -2.0), tk)) / c(0.0, 2.0),
                conv(mu, c(-0.5, 0.0), tk),
            ];
            for i in 0..2 {
                let v = m.weights()[2 * i] * z[0] + m.weights()[2 * i + 1] * z[1];
                exact[i][k] += v.re;
                exact_d[i][k] += (mu * v).re;
            }
        }
    }
    for (got, err, want) in [
        (&r.value, &r.value_error, &exact),
        (&r.rate_value, &r.rate_value_error, &exact_d),
    ] {
        let scale = want.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
        for i in 0..2 {
            for k in 0..t.len() {
                let d = (got[i][k] - want[i][k]).abs();
                assert!(
                    d <= 1e-13 * scale,
                    "output {i}, t = {}: {d:e} of {scale:e}",
                    t[k]
                );
                assert!(
                    d <= err[i][k].max(4.0 * f64::EPSILON * scale),
                    "output {i}, t = {}: {d:e} above the estimate {:e}",
                    t[k],
                    err[i][k]
                );
            }
        }
    }
}

#[test]
fn bad_arguments_are_named() {
    let one = |_: f64, out: &mut [f64]| -> Result<(), Error> {
        out.fill(1.0);
        Ok(())
    };
    let m = StepMode::new(c(-1.0, 0.0), vec![c(1.0, 0.0)], 0.0).unwrap();
    let run = |modes: &[StepMode], outputs, components, t: &[f64], rtol| {
        step_duhamel(
            modes,
            outputs,
            components,
            &one,
            t,
            rtol,
            Parallelism::Sequential,
        )
    };
    assert!(matches!(
        run(std::slice::from_ref(&m), 1, 2, &[1.0], 1e-15),
        Err(Error::Parameter {
            name: "weights",
            ..
        })
    ));
    assert!(matches!(
        run(std::slice::from_ref(&m), 0, 1, &[1.0], 1e-15),
        Err(Error::Parameter {
            name: "outputs",
            ..
        })
    ));
    assert!(matches!(
        run(std::slice::from_ref(&m), 1, 0, &[1.0], 1e-15),
        Err(Error::Parameter {
            name: "components",
            ..
        })
    ));
    assert!(matches!(
        run(std::slice::from_ref(&m), 1, 1, &[1.0], 0.0),
        Err(Error::Option { name: "rtol", .. })
    ));
    assert!(matches!(
        run(std::slice::from_ref(&m), 1, 1, &[-1.0], 1e-15),
        Err(Error::Time { .. })
    ));
    assert!(matches!(
        StepMode::new(c(-1.0, 0.0), vec![c(f64::INFINITY, 0.0)], 0.0),
        Err(Error::Parameter {
            name: "weights",
            ..
        })
    ));
    assert!(matches!(
        StepMode::new(c(-1.0, 0.0), vec![c(1.0, 0.0)], -1.0),
        Err(Error::Parameter {
            name: "weight_rtol",
            ..
        })
    ));
}

#[test]
fn results_do_not_depend_on_the_thread_count_or_the_order_of_the_times() {
    let modes: Vec<StepMode> = (0..40)
        .map(|j| {
            let mu = if j % 3 == 0 {
                c(-0.1 * j as f64, 1.0 + j as f64)
            } else {
                c(-(j as f64).exp2(), 0.0)
            };
            StepMode::new(mu, vec![c(1.0 / (1.0 + j as f64), 0.1)], 0.0).unwrap()
        })
        .collect();
    let f = |x: f64, out: &mut [f64]| -> Result<(), Error> {
        out[0] = (x * x).cos() / (1.0 + x);
        Ok(())
    };
    let t: Vec<f64> = (0..=30).map(|i| 0.3 * i as f64).collect();
    let a = step_duhamel(&modes, 1, 1, &f, &t, 1e-15, Parallelism::Sequential).unwrap();
    let b = step_duhamel(&modes, 1, 1, &f, &t, 1e-15, Parallelism::Rayon).unwrap();
    assert_eq!(a, b);
    let rev: Vec<f64> = t.iter().rev().copied().collect();
    let c = step_duhamel(&modes, 1, 1, &f, &rev, 1e-15, Parallelism::Sequential).unwrap();
    let back: Vec<f64> = c.value[0].iter().rev().copied().collect();
    assert_eq!(a.value[0], back);
}
