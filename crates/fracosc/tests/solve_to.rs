//! `solve_to` beyond 15 digits: verified values and error columns, typed refusals.
#![allow(clippy::unwrap_used)]

use fracosc::{
    Accuracy, Error, Forcing, HarmonicKind, InitialConditions, Method, Oscillator, Parallelism,
    QuadratureOptions,
};

fn harmonic_case(digits: u32) -> Result<fracosc::Solution, Error> {
    // issue 9: 30 digits printed y = −63558.49…; true 0.298477786943930
    let osc = Oscillator::new(1.0, 0.5, 1.0, 0.5)?;
    let f = Forcing::harmonic(HarmonicKind::Sin, 2.0, 1.0)?;
    fracosc::solve_to(
        &osc,
        &InitialConditions::rest(),
        &f,
        &Method::Auto,
        Accuracy::Digits(digits),
        &[100.0],
        Parallelism::Sequential,
    )
}

#[test]
fn fast_harmonic_force_is_verified_and_its_error_column_is_a_bound() {
    let s30 = harmonic_case(30).unwrap();
    let s40 = harmonic_case(40).unwrap();
    assert_eq!(&s30.y_decimal[0][..16], &s40.y_decimal[0][..16]);
    // against the f64 closed form and the quadrature, 0.298477786943930
    assert!((s30.response.y[0] - 0.298477786943930).abs() < 1e-15);
    // the 40-digit value, read back as the nearest f64: the f64 column's bound holds
    let y40: f64 = s40.y_decimal[0].parse().unwrap();
    let yd40: f64 = s40.ydot_decimal[0].parse().unwrap();
    let r = &s30.response;
    assert!(r.y_error[0] > 0.0 && r.y_error[0] <= 1e-16 * r.y[0].abs());
    assert!((r.y[0] - y40).abs() <= r.y_error[0] + f64::EPSILON * y40.abs() / 2.0);
    assert!((r.ydot[0] - yd40).abs() <= r.ydot_error[0] + f64::EPSILON * yd40.abs() / 2.0);
}

#[test]
fn unsupported_digits_are_a_typed_bad_request() {
    let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4).unwrap();
    let ic = InitialConditions::rest();
    let formula = Forcing::formula("exp(-6*t)").unwrap();
    let r = fracosc::solve_to(
        &osc,
        &ic,
        &formula,
        &Method::Auto,
        Accuracy::Digits(16),
        &[0.5],
        Parallelism::Sequential,
    );
    assert!(
        matches!(r, Err(Error::DigitsUnsupported { digits: 16, what, .. }) if what.contains("formula")),
        "{r:?}"
    );
    let msg = r.unwrap_err().to_string();
    assert!(msg.contains("closed-form forces"), "{msg}");
    let exp = Forcing::exp(std::f64::consts::E, -6.0, 0.0).unwrap();
    let r = fracosc::solve_to(
        &osc,
        &ic,
        &exp,
        &Method::Quadrature(QuadratureOptions::new(1e-12).unwrap()),
        Accuracy::Digits(20),
        &[0.5],
        Parallelism::Sequential,
    );
    assert!(
        matches!(r, Err(Error::DigitsUnsupported { digits: 20, .. })),
        "{r:?}"
    );
}

#[test]
fn absurd_digit_requests_are_refused_with_the_limit() {
    let osc = Oscillator::new(1.0, 0.5, 1.0, 0.5).unwrap();
    let f = Forcing::harmonic(HarmonicKind::Sin, 3.0, 1.0).unwrap();
    for t in [1e10, 1e20] {
        let r = fracosc::solve_to(
            &osc,
            &InitialConditions::rest(),
            &f,
            &Method::Auto,
            Accuracy::Digits(30),
            &[t],
            Parallelism::Sequential,
        );
        assert!(
            matches!(
                r,
                Err(Error::Response(fracosc::response::Error::Budget { .. }))
            ),
            "{r:?}"
        );
    }
}

#[test]
fn verified_values_beyond_the_f64_range_are_refused_not_printed_as_inf() {
    // y ≈ e^{720}/(λ² + 1) ≈ 1e310 at t = 72 for f = e^{10 t}: verified in arbitrary
    // precision, not representable in the f64 columns
    let osc = Oscillator::new(1.0, 0.0, 1.0, 0.5).unwrap();
    let f = Forcing::exp(10f64.exp(), 1.0, 0.0).unwrap();
    let r = fracosc::solve_to(
        &osc,
        &InitialConditions::rest(),
        &f,
        &Method::Auto,
        Accuracy::Digits(20),
        &[72.0],
        Parallelism::Sequential,
    );
    assert!(
        matches!(&r, Err(Error::Accuracy(msg)) if msg.contains("outside the f64 range")),
        "{r:?}"
    );
}
