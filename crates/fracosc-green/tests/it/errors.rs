//! Typed errors for bad input.

use fracosc_green::mp::{self, Method, OscillatorMp};
use fracosc_green::{Error, Green, Kernel, Oscillator};
use rug::Float;

#[test]
fn bad_parameters() {
    let bad = [
        (0.0, 1.0, 1.0, 0.5, "m"),
        (-1.0, 1.0, 1.0, 0.5, "m"),
        (f64::NAN, 1.0, 1.0, 0.5, "m"),
        (1.0, -1e-300, 1.0, 0.5, "c"),
        (1.0, f64::INFINITY, 1.0, 0.5, "c"),
        (1.0, 1.0, -1.0, 0.5, "k"),
        (1.0, 1.0, 1.0, 0.0, "alpha"),
        (1.0, 1.0, 1.0, 2.0, "alpha"),
        (1.0, 1.0, 1.0, -0.5, "alpha"),
        (1.0, 1.0, 1.0, f64::NAN, "alpha"),
    ];
    for (m, c, k, a, name) in bad {
        match Oscillator::new(m, c, k, a) {
            Err(Error::InvalidParameter { name: n, .. }) => assert_eq!(n, name),
            other => panic!("{m} {c} {k} {a}: {other:?}"),
        }
        let f = |x: f64| Float::with_val(53, x);
        assert!(matches!(
            OscillatorMp::new(f(m), f(c), f(k), f(a)),
            Err(Error::InvalidParameter { .. })
        ));
    }
    let msg = Oscillator::new(1.0, 1.0, 1.0, 2.0).unwrap_err().to_string();
    assert_eq!(msg, "alpha = 2 is not allowed: finite and in (0, 2)");
    let msg = Oscillator::new(0.0, 1.0, 1.0, 0.5).unwrap_err().to_string();
    assert_eq!(msg, "m = 0 is not allowed: finite and > 0");
}

#[test]
fn bad_times_and_digits() {
    let g = Green::new(Oscillator::new(1.0, 1.0, 1.0, 0.5).unwrap()).unwrap();
    for t in [-1.0, -0.0 - 1e-300, f64::NAN, f64::INFINITY] {
        assert!(
            matches!(g.eval(t, Kernel::G), Err(Error::InvalidTime(_))),
            "{t}"
        );
    }
    assert!(matches!(
        g.eval(1e300, Kernel::G),
        Err(Error::TimeTooLarge { .. })
    ));
    let p = OscillatorMp::from_f64(g.oscillator());
    let f = |x: f64| Float::with_val(53, x);
    assert!(matches!(
        mp::eval(&p, &f(-1.0), Kernel::G, 20, Method::Auto),
        Err(Error::InvalidTime(_))
    ));
    assert!(matches!(
        mp::eval(&p, &f(1.0), Kernel::G, 0, Method::Auto),
        Err(Error::InvalidDigits { .. })
    ));
    assert!(matches!(
        mp::eval(&p, &f(1.0), Kernel::G, mp::MAX_DIGITS + 1, Method::Auto),
        Err(Error::InvalidDigits { .. })
    ));
    // the series at a huge t would need more than the precision cap
    assert!(matches!(
        mp::eval(&p, &f(1e7), Kernel::G, 20, Method::Series),
        Err(Error::PrecisionCap { .. })
    ));
}
