//! The symbolic derivative: a table worked out by hand, sharing (linear size), and `abs`.

use fracosc_expr::{Syntax, parse};

/// (formula, t, f'(t))
const DERIVATIVES: &[(&str, f64, f64)] = &[
    ("t^2", 3.0, 6.0),
    ("t^3", 2.0, 12.0),
    ("-t^2", 3.0, -6.0),
    ("(t-5)^3", 0.0, 75.0),
    ("sin(2*t)", 0.0, 2.0),
    ("cos(t)", 0.0, 0.0),
    ("exp(-6*t)", 0.0, -6.0),
    ("ln(t)", 4.0, 0.25),
    ("sqrt(t)", 4.0, 0.25),
    ("abs(t)", -2.0, -1.0),
    ("abs(t)", 2.0, 1.0),
    ("abs(t)", 0.0, 0.0),
    ("abs(t^2-1)", 0.5, -1.0),
    ("t^t", 1.0, 1.0),
    ("2^t", 0.0, std::f64::consts::LN_2),
    ("10^(-t)", 0.0, -std::f64::consts::LN_10),
    ("log10(t)", 1.0, std::f64::consts::LOG10_E),
    ("tan(t)", 0.0, 1.0),
    ("tanh(t)", 0.0, 1.0),
    ("sinh(t)", 0.0, 1.0),
    ("cosh(t)", 0.0, 0.0),
    ("1/t", 2.0, -0.25),
    ("t/(1+t)", 1.0, 0.25),
    ("e^t", 0.0, 1.0),
    ("e^(2*t)", 0.0, 2.0),
    ("exp(-t^2)", 1.0, -0.7357588823428847),
    ("5", 1.0, 0.0),
    ("pi*t", 7.0, std::f64::consts::PI),
    ("t*t*t", 2.0, 12.0),
    ("-(-(t))", 9.0, 1.0),
];

#[test]
fn derivatives_by_hand() {
    for &(src, t, want) in DERIVATIVES {
        let d = parse(src, Syntax::FORMULA)
            .and_then(|f| f.derivative())
            .unwrap_or_else(|e| panic!("{src}: {e}"));
        let got = d.eval(t).unwrap_or_else(|e| panic!("{src}: {e}"));
        let tol = 2.0 * f64::EPSILON * want.abs().max(f64::MIN_POSITIVE);
        assert!(
            (got - want).abs() <= tol,
            "d/dt {src} at {t}: {got:e}, want {want:e}"
        );
    }
}

#[test]
fn derivative_grows_linearly_and_is_right_for_the_longest_product() {
    // 4999 factors: 9997 characters, within the length limit.
    let src = "t*".repeat(4998) + "t";
    let f = parse(&src, Syntax::FORMULA).expect("parses");
    let d = f.derivative().expect("differentiates");
    assert!(
        d.node_count() < 4 * f.node_count(),
        "{} parts for {}",
        d.node_count(),
        f.node_count()
    );
    // d/dt t^4999 at t = 1 is 4999, summed exactly in f64.
    assert_eq!(d.eval(1.0).expect("finite"), 4999.0);
    // The second derivative also exists and stays linear.
    let dd = d.derivative().expect("differentiates twice");
    assert!(dd.node_count() < 16 * f.node_count());
    assert_eq!(dd.eval(1.0).expect("finite"), 4999.0 * 4998.0);
}

#[test]
fn derivative_of_a_constant_is_zero() {
    let d = parse("2^pi*ln(3)", Syntax::FORMULA)
        .and_then(|f| f.derivative())
        .expect("differentiates");
    assert!(!d.uses_variable());
    assert_eq!(d.eval(1.0).ok(), Some(0.0));
}
