//! Typed errors, never panics, for bad input.

use fracosc_coiflet::{
    CoifletFilter, Error, Family, MAX_LEVEL, Precision, SamplingQuadrature, ScalingFunction,
    ScalingFunctionMp,
};

use crate::common::filter;

#[test]
fn odd_and_out_of_range_orders() {
    let p = Precision::from_bits(64).expect("64 bits");
    assert_eq!(
        CoifletFilter::new(3, Family::Standard, p).err(),
        Some(Error::OddOrder(3))
    );
    assert_eq!(
        CoifletFilter::new(5, Family::Paper, p).err(),
        Some(Error::OddOrder(5))
    );
    for (n, fam) in [
        (0, Family::Standard),
        (34, Family::Standard),
        (8, Family::Paper),
        (0, Family::Paper),
    ] {
        let e = CoifletFilter::new(n, fam, p).expect_err("out of range");
        assert!(matches!(e, Error::OrderOutOfRange { .. }), "{e}");
        assert!(e.to_string().contains(&format!("n = {n}")), "{e}");
    }
}

#[test]
fn unreachable_precision() {
    for bits in [0, 10, Precision::MAX_BITS + 1, u32::MAX] {
        let e = Precision::from_bits(bits).expect_err("out of range");
        assert!(matches!(e, Error::PrecisionOutOfRange { .. }));
        assert!(e.to_string().contains(&bits.to_string()));
    }
    assert!(Precision::from_digits(100_000).is_err());
    assert!(Precision::from_digits(0).is_ok());
}

#[test]
fn bad_levels_and_arguments() {
    let f = filter(16, Family::Standard);
    let phi = ScalingFunction::new(f).expect("f64");
    let e = phi.phi_table(MAX_LEVEL + 1).expect_err("level");
    assert_eq!(
        e,
        Error::LevelOutOfRange {
            level: MAX_LEVEL + 1,
            max: MAX_LEVEL
        }
    );
    assert!(phi.phi_integral_table(99).is_err());
    let mp = ScalingFunctionMp::new(f).expect("mp");
    assert!(matches!(mp.phi_table(20), Err(Error::TableTooLarge { .. })));
    assert!(matches!(phi.phi(f64::NAN), Err(Error::BadArgument { .. })));
    assert!(matches!(
        phi.phi_integral(f64::INFINITY),
        Err(Error::BadArgument { .. })
    ));
    assert!(matches!(
        SamplingQuadrature::new(f, 41),
        Err(Error::LevelOutOfRange { .. })
    ));
    let q = SamplingQuadrature::new(f, 4).expect("rule");
    assert!(matches!(q.rule(1e7), Err(Error::TableTooLarge { .. })));
    for t in [-1.0, f64::NAN, f64::INFINITY, 1e300] {
        let e = q.integrate(t, |x| x).expect_err("bad t");
        assert!(matches!(e, Error::BadArgument { name: "t", .. }), "{e}");
    }
}
