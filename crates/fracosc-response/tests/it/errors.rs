//! Errors on bad input.

use fracosc_response::*;

#[test]
fn paper_formulas_parse() {
    for s in [
        "exp(-6*t)",
        "10^(-t)*ln(t^2+3)*sin(4*pi*t)^6",
        "2^(-t)*ln(t^2+7/10)*sin(10*pi*t)^9",
    ] {
        let f = Formula::parse(s).unwrap();
        assert!(f.eval(0.3).unwrap().is_finite());
        assert!(f.derivative(0.3).unwrap().is_finite());
    }
    // precedence: sin(x)^6 is (sin x)^6
    let f = Formula::parse("10^(-t)*ln(t^2+3)*sin(4*pi*t)^6").unwrap();
    let t: f64 = 0.3;
    let want = 10f64.powf(-t) * (t * t + 3.0).ln() * (4.0 * std::f64::consts::PI * t).sin().powi(6);
    assert!((f.eval(t).unwrap() - want).abs() < 1e-15);
    let g = Formula::parse("2^(-t)*ln(t^2+7/10)*sin(10*pi*t)^9").unwrap();
    let want = 2f64.powf(-t) * (t * t + 0.7).ln() * (10.0 * std::f64::consts::PI * t).sin().powi(9);
    assert!((g.eval(t).unwrap() - want).abs() < 1e-15);
}

#[test]
fn formula_errors_are_clear() {
    let e = Formula::parse("exp(-6*x)").unwrap_err();
    assert!(
        matches!(e, Error::FormulaUnknownName { ref name, .. } if name == "x"),
        "{e}"
    );
    let e = Formula::parse("foo(t)").unwrap_err();
    assert!(
        matches!(e, Error::FormulaUnknownName { ref name, .. } if name == "foo"),
        "{e}"
    );
    let e = Formula::parse("exp(-6*t").unwrap_err();
    assert!(matches!(e, Error::FormulaSyntax { .. }), "{e}");
    let f = Formula::parse("ln(t)").unwrap();
    let e = f.eval(0.0).unwrap_err();
    assert!(matches!(e, Error::NonFiniteForce { .. }), "{e}");
    assert!(e.to_string().contains("not finite"));
}

#[test]
fn bad_parameters_are_rejected() {
    for (osc, name) in [
        (Oscillator::new(0.0, 1.0, 1.0, 0.5), "m"),
        (Oscillator::new(1.0, -1.0, 1.0, 0.5), "c"),
        (Oscillator::new(1.0, 1.0, f64::NAN, 0.5), "k"),
        (Oscillator::new(1.0, 1.0, 1.0, 2.0), "alpha"),
    ] {
        let e = osc.unwrap_err();
        assert!(
            matches!(e, fracosc_green::Error::InvalidParameter { name: n, .. } if n == name),
            "{e}"
        );
    }
    let e = Force::exp(-2.0, 1.0, 0.0).unwrap_err();
    assert!(matches!(e, Error::ForceParameter { name: "h", .. }), "{e}");
    let e = Samples::new(vec![0.0, 1.0, 0.5], vec![1.0, 2.0, 3.0]).unwrap_err();
    assert!(
        matches!(e, Error::Samples { ref reason } if reason.contains("increase")),
        "{e}"
    );
    let e = Samples::new(vec![0.0, 1.0], vec![1.0, f64::INFINITY]).unwrap_err();
    assert!(
        matches!(e, Error::Samples { ref reason } if reason.contains("not finite")),
        "{e}"
    );
    let osc = Oscillator::new(1.0, 20.0, 400.0, 0.5).unwrap();
    let ic = InitialConditions::rest();
    let e = solve(
        &osc,
        &ic,
        &Force::none(),
        &Method::Auto,
        &[-1.0],
        Parallelism::Sequential,
    )
    .unwrap_err();
    assert!(matches!(e, Error::Time { .. }));
    let f = Force::formula("sin(t)").unwrap();
    let e = solve(
        &osc,
        &ic,
        &f,
        &Method::ClosedForm,
        &[1.0],
        Parallelism::Sequential,
    )
    .unwrap_err();
    assert!(matches!(e, Error::MethodNotApplicable { .. }));
}

/// k = 0 with α close to 2 would take minutes per point (each G value through rug): refused
/// before any work, naming the range that runs; α = 1.9 runs.
#[test]
fn k0_alpha_near_two_is_refused_up_front() {
    let t = [0.0, 2.0];
    let f = Force::formula("1").unwrap();
    let q = Method::Quadrature(QuadratureOptions::new(1e-10).unwrap());
    let start = std::time::Instant::now();
    let osc = Oscillator::new(1.0, 1.0, 0.0, 1.99).unwrap();
    let e = solve(
        &osc,
        &InitialConditions::rest(),
        &f,
        &q,
        &t,
        Parallelism::Sequential,
    )
    .unwrap_err();
    assert!(matches!(e, Error::TooExpensive { .. }), "{e}");
    assert!(e.to_string().contains("alpha <= 1.95"), "{e}");
    assert!(start.elapsed().as_secs() < 10);
    let ok = Oscillator::new(1.0, 1.0, 0.0, 1.9).unwrap();
    let r = solve(
        &ok,
        &InitialConditions::rest(),
        &f,
        &q,
        &t,
        Parallelism::Sequential,
    )
    .unwrap();
    // y = ∫_0^t G, ẏ = G(t) for f = 1; G(2) from fracosc-green
    let g = fracosc_green::Green::new(ok).unwrap();
    let g2 = g.eval(2.0, Kernel::G).unwrap();
    assert!(
        (r.ydot[1] - g2).abs() <= 1e-12 * g2.abs(),
        "{} vs {g2}",
        r.ydot[1]
    );
    assert!((r.y[1] - g.eval(2.0, Kernel::IntegralG).unwrap()).abs() <= 1e-12 * r.y[1].abs());
}
