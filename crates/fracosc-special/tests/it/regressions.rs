//! Regression tests: inputs where the f64 Mittag-Leffler family once returned a wrong number
//! or NaN/∞, each checked against the arbitrary-precision path (the contract of
//! `differential::compare`) or for its typed refusal.

use crate::differential::{Outcome, compare};
use fracosc_special::{Error, Method, ml, ml_with_method};
use num_complex::Complex64;

fn c(re: f64) -> Complex64 {
    Complex64::new(re, 0.0)
}

/// (α, β, γ, j, z) that were wrong beyond 100·κ·ε.
const WRONG: [(f64, f64, f64, u32, f64); 12] = [
    (4.3, 0.7, 1.0, 0, -20.03),
    (5.3, 0.7, 1.0, 0, -50.0),
    (1.5, 20.0, 1.0, 0, -1.25),
    (1.5, 10.0, 1.0, 0, -1.0),
    (1.5, 10.0, 1.0, 0, -2.5),
    (1.5, 10.0, 1.0, 0, -5.0),
    (1.5, 15.0, 1.0, 0, -1.5),
    (1.5, 15.0, 1.0, 0, -5.0),
    (0.99, 0.99, 1.0, 1, -43.0),
    (0.99, 0.99, 1.0, 1, -42.7),
    (1e-4, 1.0, 1.0, 0, 0.5),
    (0.5, 1.0, 1.0, 0, -1000.0),
];

#[test]
fn once_wrong_values_meet_the_contract() {
    for (a, b, g, j, z) in WRONG {
        match compare(a, b, g, j, c(z)) {
            Ok(Outcome::Ratio(r)) => eprintln!("a={a} b={b} g={g} j={j} z={z}: {r:.2} kappa eps"),
            Ok(Outcome::Skipped | Outcome::Refused) => panic!("a={a} b={b} z={z}: no value"),
            Err(m) => panic!("a={a} b={b} g={g} j={j} z={z}: {m}"),
        }
    }
}

#[test]
fn small_alpha_is_the_geometric_limit() {
    // E_{α,1}(z) → 1/(1 − z) as α → 0, for |z| < 1
    let v = ml(1e-4, 1.0, c(0.5)).expect("in the domain");
    assert!((v.re - 2.0).abs() < 1e-3, "{v}");
    let (v, m) = ml_with_method(1e-300, 1.0, 1.0, 0, c(0.25)).expect("in the domain");
    assert_eq!(m, Method::Series);
    assert!((v.re - 4.0 / 3.0).abs() <= 4.0 * f64::EPSILON, "{v}");
}

#[test]
fn extreme_parameters_are_refused_by_name() {
    for (a, b, z) in [(1.0, -1e300, 1.0), (1.0, 1e300, 1.0), (1.0, 151.0, 0.5)] {
        let e = ml(a, b, c(z)).expect_err("beta outside the domain");
        assert!(matches!(e, Error::OutOfDomain { name: "beta", .. }), "{e}");
        assert!(e.to_string().contains("-150 <= beta <= 150"), "{e}");
    }
    let e = ml(1e-300, 1.0, c(1.0)).expect_err("tiny alpha, |z| = 1");
    assert!(matches!(e, Error::OutOfDomain { name: "alpha", .. }), "{e}");
    let e = ml(101.0, 1.0, c(1.0)).expect_err("alpha above the domain");
    assert!(matches!(e, Error::OutOfDomain { name: "alpha", .. }), "{e}");
    let e = fracosc_special::prabhakar(0.5, 1.0, 101.0, c(1.0)).expect_err("gamma too large");
    assert!(matches!(e, Error::OutOfDomain { name: "gamma", .. }), "{e}");
    let e = fracosc_special::ml_deriv(0.5, 1.0, 51, c(1.0)).expect_err("derivative order");
    assert!(matches!(e, Error::OutOfDomain { .. }), "{e}");
}

#[test]
fn out_of_range_values_are_errors_not_infinities() {
    // overflow (including where z^(1/α) itself overflows) and underflow
    for (a, z) in [
        (0.25, c(50.0)),
        (0.5, c(40.0)),
        (1.0, c(800.0)),
        (0.5, c(1e200)),
        (1.5, c(1e308)),
        (0.5, Complex64::new(40.0, 3.0)),
        (1.0, c(-800.0)),
    ] {
        let e = ml(a, 1.0, z).expect_err("beyond f64");
        assert!(
            matches!(e, Error::NotRepresentable { .. }),
            "a={a} z={z}: {e}"
        );
    }
    // just inside the range
    let v = ml(1.0, 1.0, c(700.0)).expect("e^700 is representable");
    assert!((v.re / 700f64.exp() - 1.0).abs() < 1e-12);
}

#[test]
fn found_by_the_sweeps() {
    // α < 0.05 at |z| ≥ 2 with a principal-sheet root s of modulus beyond f64, Re s → −∞
    let cases = [(
        6.410473257022065e-3,
        8.704118311369804e-1,
        1.0,
        0,
        Complex64::new(7.072801600957537e3, -1.3657385757131445e2),
    )];
    for (a, b, g, j, z) in cases {
        match compare(a, b, g, j, z) {
            Ok(Outcome::Ratio(r)) => assert!(r.is_finite()),
            Ok(Outcome::Skipped | Outcome::Refused) => panic!("a={a} b={b} z={z}: no value"),
            Err(m) => panic!("a={a} b={b} g={g} j={j} z={z}: {m}"),
        }
    }
}

/// The contour's per-thread node tables: a value does not depend on which points the thread
/// evaluated before (a fresh thread against one that filled and extended the tables first).
#[test]
fn contour_values_do_not_depend_on_the_thread_history() {
    let pts: Vec<Complex64> = (1..=60)
        .map(|k| Complex64::from_polar(3.7 * f64::from(k), 1.9 + 0.02 * f64::from(k)))
        .collect();
    let eval = |z: Complex64| ml_with_method(1.5, 1.0, 1.0, 0, z).expect("valid");
    let contour = pts
        .iter()
        .filter(|&&z| eval(z).1 == Method::Contour)
        .count();
    assert!(contour > 10, "only {contour} contour points");
    // each point alone in a fresh thread, then all in one thread in reverse order
    let alone: Vec<Complex64> = pts
        .iter()
        .map(|&z| {
            std::thread::spawn(move || eval(z).0)
                .join()
                .expect("thread")
        })
        .collect();
    let together: Vec<Complex64> = std::thread::spawn(move || {
        let mut v: Vec<Complex64> = pts.iter().rev().map(|&z| eval(z).0).collect();
        v.reverse();
        v
    })
    .join()
    .expect("thread");
    for (a, b) in alone.iter().zip(&together) {
        assert_eq!(
            (a.re.to_bits(), a.im.to_bits()),
            (b.re.to_bits(), b.im.to_bits())
        );
    }
}
