//! Arbitrary precision: literals rounded once at working precision, constants at working
//! precision, correctly rounded operations, and the precision and magnitude limits.

use fracosc_expr::{Error, MAX_PREC, Syntax, number_mp, parse};
use rug::Float;
use rug::float::Constant;

#[test]
fn literals_keep_their_digits() {
    let lit = "0.1234567890123456789012345678901234567891";
    for src in [lit.to_string(), format!("({lit})"), format!("{lit}*1")] {
        let v = number_mp(&src, 200).expect("reads");
        assert_eq!(
            v.to_string_radix(10, Some(40)),
            "1.234567890123456789012345678901234567891e-1",
            "{src}"
        );
    }
    let big = number_mp("12345678901234567890123456789.5e-10", 300).expect("reads");
    let want = Float::with_val(
        300,
        Float::parse("1234567890123456789.01234567895").expect("ok"),
    );
    assert_eq!(big, want);
}

#[test]
fn constants_and_operations_at_working_precision() {
    for prec in [53, 64, 200, 1000] {
        let pi = Float::with_val(prec, Constant::Pi);
        assert_eq!(number_mp("pi", prec).expect("pi"), pi);
        assert_eq!(
            number_mp("pi/4", prec).expect("pi/4"),
            Float::with_val(prec, &pi / 4)
        );
        assert_eq!(
            number_mp("e", prec).expect("e"),
            Float::with_val(prec, 1).exp()
        );
        assert_eq!(
            number_mp("1/3", prec).expect("1/3"),
            Float::with_val(prec, 1) / 3
        );
        assert_eq!(
            number_mp("sqrt(2)", prec).expect("sqrt"),
            Float::with_val(prec, 2).sqrt()
        );
        assert_eq!(number_mp("-2^2", prec).expect("-4"), -4);
        assert_eq!(number_mp("2^-1", prec).expect("0.5"), 0.5);
        assert_eq!(
            number_mp("e^3", prec).expect("e^3"),
            Float::with_val(prec, 3).exp()
        );
    }
    // At 53 bits the arbitrary-precision reading of a literal equals the f64 reading.
    for s in ["0.1", "2.5E-4", "1e-300", "123456789.123456789", "7"] {
        let f = fracosc_expr::number(s).expect("reads");
        assert_eq!(number_mp(s, 53).expect("reads").to_f64(), f, "{s}");
    }
}

#[test]
fn formula_in_arbitrary_precision() {
    let f = parse("2^(-t)*ln(t^2+7/10)*sin(10*pi*t)^9", Syntax::FORMULA).expect("parses");
    let t = Float::with_val(300, Float::parse("0.05").expect("ok"));
    let y = f.eval_mp(&t, 300).expect("finite");
    // Rounded to f64 it matches the f64 evaluation to a few ulps (well-conditioned here).
    let y64 = f.eval(0.05).expect("finite");
    assert!((y.to_f64() - y64).abs() <= 8.0 * f64::EPSILON * y64.abs());
}

#[test]
fn precision_and_magnitude_limits() {
    assert!(matches!(
        number_mp("1", 0),
        Err(Error::PrecisionOutOfRange { prec: 0, .. })
    ));
    assert!(matches!(
        number_mp("1", MAX_PREC + 1),
        Err(Error::PrecisionOutOfRange { .. })
    ));
    // Beyond 2^±2^20 (10^(10^6) ≈ 2^3321928) the evaluation stops with a typed error; far
    // beyond, MPFR overflows and the part is not finite. Either way nothing grinds.
    for src in [
        "10^(10^6)",
        "sin(10^(10^6))",
        "10^(-10^6)",
        "exp(-exp(1000))",
    ] {
        assert!(
            matches!(number_mp(src, 64), Err(Error::MagnitudeOutOfRange { .. })),
            "{src}: {:?}",
            number_mp(src, 64)
        );
    }
    assert!(matches!(
        number_mp("10^(10^10)", 64),
        Err(Error::NotFinite { .. })
    ));
    let f = parse("10^(t^2)", Syntax::FORMULA).expect("parses");
    assert!(matches!(
        f.eval_mp(&Float::with_val(64, 2000), 64),
        Err(Error::MagnitudeOutOfRange { .. })
    ));
    assert!(matches!(number_mp("1/0", 64), Err(Error::NotFinite { .. })));
    assert!(matches!(
        number_mp("ln(-1)", 64),
        Err(Error::NotFinite { .. })
    ));
    // Large but within range: fine.
    let x = number_mp("1e100000", 64).expect("within range");
    assert!(x.is_finite());
}
