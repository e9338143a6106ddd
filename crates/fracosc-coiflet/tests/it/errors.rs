//! Typed errors, never panics, for bad input.

use fracosc_coiflet::{
    CoifletFilter, Error, Family, MAX_LEVEL, MAX_TABLE_BYTES_MP, MAX_TABLE_POINTS_F64,
    MAX_TABLE_POINTS_MP, Precision, SamplingQuadrature, ScalingFunction, ScalingFunctionMp,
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
    assert!(matches!(
        Precision::from_digits(100_000),
        Err(Error::PrecisionOutOfRange {
            min: Precision::MIN_BITS,
            max: Precision::MAX_BITS,
            ..
        })
    ));
    assert_eq!(
        Precision::from_digits(0).map(Precision::bits),
        Ok(Precision::MIN_BITS)
    );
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
    assert_eq!(
        phi.phi_integral_table(99).err(),
        Some(Error::LevelOutOfRange {
            level: 99,
            max: MAX_LEVEL
        })
    );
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

/// `fracosc coiflet --n 6 --tabulate phi --level 20` once ran out of memory: a table beyond
/// the point cap is refused before anything is allocated, at every level and order.
#[test]
fn tables_beyond_the_caps_are_refused_before_allocating() {
    let phi = ScalingFunction::new(filter(6, Family::Standard)).expect("f64");
    for level in 18..=MAX_LEVEL {
        let points = 17 * (1u64 << level) + 1;
        for e in [
            phi.phi_table(level).expect_err("too large"),
            phi.phi_integral_table(level).expect_err("too large"),
        ] {
            assert_eq!(
                e,
                Error::TableTooLarge {
                    points,
                    max: MAX_TABLE_POINTS_F64
                }
            );
        }
    }
    // the largest accepted level for N = 6 is 17
    assert_eq!(phi.phi_table(17).map(|t| t.len()), Ok(17 * (1 << 17) + 1));
    // rug: the cap follows the precision (256 MiB of values)
    let f = CoifletFilter::new(
        2,
        Family::Standard,
        Precision::from_bits(Precision::MAX_BITS).expect("bits"),
    )
    .expect("filter");
    let mp = ScalingFunctionMp::new(&f).expect("mp");
    let max = mp.max_points();
    assert!(
        max < MAX_TABLE_POINTS_MP && max * (32 + 8 * 257) <= MAX_TABLE_BYTES_MP,
        "{max}"
    );
    assert_eq!(
        mp.phi_table(15).err(),
        Some(Error::TableTooLarge {
            points: 5 * (1 << 15) + 1,
            max
        })
    );
    assert_eq!(
        mp.phi_integral_table(14).map(|t| t.len()),
        Ok(5 * (1 << 14) + 1)
    );
}

/// A filter whose Newton solve would take minutes is refused before computing, naming the
/// budget and the precision that fits.
#[test]
fn filters_beyond_the_work_budget_are_refused_up_front() {
    let p = Precision::from_bits(Precision::MAX_BITS).expect("bits");
    match CoifletFilter::new(32, Family::Standard, p) {
        Err(Error::TooExpensive {
            n: 32,
            bits,
            estimate,
            budget,
            max_bits,
        }) => {
            assert_eq!(bits, Precision::MAX_BITS);
            assert!(estimate > budget && budget == fracosc_coiflet::FILTER_WORK_BUDGET);
            assert!(
                (1000..Precision::MAX_BITS).contains(&max_bits),
                "{max_bits}"
            );
            // a small order at the same precision is cheap and built
            assert!(CoifletFilter::new(2, Family::Standard, p).is_ok_and(|f| f.n() == 2));
        }
        other => panic!("{other:?}"),
    }
}
