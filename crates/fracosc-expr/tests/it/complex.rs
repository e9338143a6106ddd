//! Complex values: `a+bi` literals, the unit `i`, arithmetic, and agreement of the f64 and
//! arbitrary-precision readings.

use fracosc_expr::{Error, complex, complex_mp, number};
use std::f64::consts::FRAC_PI_4;

#[test]
fn complex_by_hand() {
    let cases: &[(&str, (f64, f64))] = &[
        ("-3+4i", (-3.0, 4.0)),
        ("2i", (0.0, 2.0)),
        ("-2i", (0.0, -2.0)),
        ("i", (0.0, 1.0)),
        ("-i", (0.0, -1.0)),
        ("+i", (0.0, 1.0)),
        ("1e-3-1e-3i", (1e-3, -1e-3)),
        ("2.5E-4i", (0.0, 2.5e-4)),
        ("-5", (-5.0, 0.0)),
        ("3+4*i", (3.0, 4.0)),
        ("pi/4+pi/4*i", (FRAC_PI_4, FRAC_PI_4)),
        ("pi/(4i)", (0.0, -FRAC_PI_4)),
        ("pi/4*i", (0.0, FRAC_PI_4)),
        ("(1+i)*(1-i)", (2.0, 0.0)),
        ("1/i", (0.0, -1.0)),
        ("i^2", (-1.0, 0.0)),
        ("i^-1", (0.0, -1.0)),
        ("(1+i)^2", (0.0, 2.0)),
        ("(2+3i)/(1-i)", (-0.5, 2.5)),
        ("-2^2+i", (-4.0, 1.0)),
        ("sqrt(4)-ln(1)*i", (2.0, 0.0)),
    ];
    for &(src, (re, im)) in cases {
        let z = complex(src).unwrap_or_else(|e| panic!("{src}: {e}"));
        assert_eq!((z.re, z.im), (re, im), "{src}");
        let w = complex_mp(src, 128).unwrap_or_else(|e| panic!("{src}: {e}"));
        assert_eq!(
            (w.real().to_f64(), w.imag().to_f64()),
            (re, im),
            "{src} at 128 bits"
        );
    }
}

#[test]
fn a_real_value_read_as_complex_equals_its_real_reading() {
    for src in [
        "pi/4",
        "2-pi/4",
        "7/10",
        "-2^2",
        "exp(-3)/3",
        "1/3*7",
        "0.1+0.2",
    ] {
        let z = complex(src).expect(src);
        assert_eq!(z.re, number(src).expect(src), "{src}");
        assert_eq!(z.im, 0.0, "{src}");
    }
}

#[test]
fn complex_refusals() {
    assert!(matches!(complex("3+4j"), Err(Error::UnknownName { ref name, .. }) if name == "j"));
    assert!(matches!(complex("1+"), Err(Error::MissingOperand { .. })));
    // `pi/4i` once meant (pi/4)·i; it is refused rather than read either way.
    let e = complex("pi/4+pi/4i").expect_err("ambiguous");
    assert!(matches!(e, Error::AmbiguousImaginary { pos: 9, .. }), "{e}");
    assert_eq!(
        e.to_string(),
        "'4i' after '/' at position 9 is ambiguous: write a/4*i for (a/4)·i or a/(4i) for a/(4·i)"
    );
    assert!(matches!(
        complex("exp(i)"),
        Err(Error::ComplexUnsupported { .. })
    ));
    assert!(matches!(
        complex("(1+i)^0.5"),
        Err(Error::ComplexUnsupported { .. })
    ));
    assert!(matches!(
        complex("i^2000"),
        Err(Error::ComplexUnsupported { .. })
    ));
    assert!(matches!(complex("1/(0*i)"), Err(Error::NotFinite { .. })));
    assert!(matches!(
        complex_mp("1/(0*i)", 64),
        Err(Error::NotFinite { .. })
    ));
    assert!(matches!(
        complex_mp("i", 0),
        Err(Error::PrecisionOutOfRange { .. })
    ));
}
