//! A table of expressions and their values worked out by hand (or, for the two paper forces,
//! with Python's `math` module outside this crate): precedence, associativity, literals,
//! constants and every function.

use crate::allowance::{EPS, TABLE_ULPS};
use fracosc_expr::{Syntax, number, parse};

/// (expression, t, value)
const FORMULAS: &[(&str, f64, f64)] = &[
    // unary minus binds looser than ^
    ("-t^2", 3.0, -9.0),
    ("(-t)^2", 3.0, 9.0),
    ("2+-t^2", 3.0, -7.0),
    ("2-t^2", 3.0, -7.0),
    ("-sin(t)^2", std::f64::consts::FRAC_PI_2, -1.0),
    ("exp(-t^2)", 0.0, 1.0),
    ("-t^-1", 4.0, -0.25),
    ("t^-t", 2.0, 0.25),
    // exponent literals next to t
    ("1e3*t", 2.0, 2000.0),
    ("2.5E-4*t", 4.0, 1e-3),
    ("t*1e+2", 0.5, 50.0),
    // the paper's forces
    ("exp(-6*t)", 0.5, 0.049787068367863944),
    ("10^(-t)*ln(t^2+3)*sin(4*pi*t)^6", 0.125, 0.8277385566683747),
    (
        "2^(-t)*ln(t^2+7/10)*sin(10*pi*t)^9",
        0.05,
        -0.3410816590443468,
    ),
    ("e^t", 2.0, 7.38905609893065),
    ("t", -1.5, -1.5),
];

/// Constant values (numeric flags).
const CONSTANTS: &[(&str, f64)] = &[
    ("-2^2", -4.0),
    ("2^-1", 0.5),
    ("2^3^2", 512.0),
    ("(2^3)^2", 64.0),
    ("2^-2^2", 0.0625),
    ("-2^-2", -0.25),
    ("2*-3", -6.0),
    ("--3", 3.0),
    ("-+-3", 3.0),
    ("+3", 3.0),
    ("8/2/2", 2.0),
    ("2-3-4", -5.0),
    ("2*3+4*5", 26.0),
    ("2*(3+4)*5", 70.0),
    (" 2 * ( 3 + 4 ) ", 14.0),
    ("1e3", 1000.0),
    ("1E3", 1000.0),
    ("1e+3", 1000.0),
    ("1e-3", 0.001),
    ("2.5E-4", 0.00025),
    ("-1e-300", -1e-300),
    (".5", 0.5),
    ("5.", 5.0),
    ("007", 7.0),
    ("7/10", 0.7),
    ("0.1+0.2", 0.30000000000000004),
    ("pi", std::f64::consts::PI),
    ("2*pi", std::f64::consts::TAU),
    ("pi/4", std::f64::consts::FRAC_PI_4),
    ("0.25*pi", std::f64::consts::FRAC_PI_4),
    ("2-pi/4", 1.2146018366025517),
    ("e", std::f64::consts::E),
    ("e^2", 7.38905609893065),
    ("pi^2/6", 1.6449340668482264),
    ("exp(0)", 1.0),
    ("ln(1)", 0.0),
    ("ln(e)", 1.0),
    ("log10(1000)", 3.0),
    ("sqrt(16)", 4.0),
    ("sqrt(2)/2", std::f64::consts::FRAC_1_SQRT_2),
    ("abs(-3)", 3.0),
    ("abs(3)", 3.0),
    ("sin(0)", 0.0),
    ("cos(0)", 1.0),
    ("tan(0)", 0.0),
    ("sinh(0)", 0.0),
    ("cosh(0)", 1.0),
    ("tanh(0)", 0.0),
    ("ln(2)", std::f64::consts::LN_2),
    ("exp(-3)", 0.049787068367863944),
];

fn close(got: f64, want: f64) -> bool {
    got == want || (got - want).abs() <= TABLE_ULPS * EPS * want.abs()
}

#[test]
fn formulas_by_hand() {
    for &(src, t, want) in FORMULAS {
        let f = parse(src, Syntax::FORMULA).unwrap_or_else(|e| panic!("{src}: {e}"));
        let got = f.eval(t).unwrap_or_else(|e| panic!("{src}: {e}"));
        assert!(close(got, want), "{src} at t = {t}: {got:e}, want {want:e}");
    }
}

#[test]
fn constants_by_hand() {
    for &(src, want) in CONSTANTS {
        let got = number(src).unwrap_or_else(|e| panic!("{src}: {e}"));
        assert!(close(got, want), "{src}: {got:e}, want {want:e}");
        // The same value through the formula syntax.
        let f = parse(src, Syntax::FORMULA).unwrap_or_else(|e| panic!("{src}: {e}"));
        assert_eq!(f.eval(0.0).ok(), Some(got), "{src}");
    }
}

#[test]
fn precedence_tree_shapes() {
    // Each pair: two spellings that must give the same value at several t.
    let same = [
        ("-t^2", "-(t^2)"),
        ("-2^t", "-(2^t)"),
        ("2^-t", "2^(-t)"),
        ("2+-t^2", "2-(t^2)"),
        ("-sin(t)^2", "-((sin(t))^2)"),
        ("t^2^3", "t^(2^3)"),
        ("t/2/3", "(t/2)/3"),
        ("t-2-3", "(t-2)-3"),
        ("-t*3", "(-t)*3"),
        ("2*-t^2", "2*(-(t^2))"),
        ("t^-2^-1", "t^(-(2^(-1)))"),
        ("e^-t^2", "exp(-(t^2))"),
    ];
    for (a, b) in same {
        let fa = parse(a, Syntax::FORMULA).expect(a);
        let fb = parse(b, Syntax::FORMULA).expect(b);
        for t in [0.5, 1.5, 2.0, 3.25] {
            assert_eq!(fa.eval_f64(t), fb.eval_f64(t), "{a} vs {b} at {t}");
        }
    }
    // And these differ (the grammar is not the one that reads -t^2 as (-t)^2).
    let f = parse("-t^2", Syntax::FORMULA).expect("parses");
    let g = parse("(-t)^2", Syntax::FORMULA).expect("parses");
    assert_ne!(f.eval_f64(2.0), g.eval_f64(2.0));
}
