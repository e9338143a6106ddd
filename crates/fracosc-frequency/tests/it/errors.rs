//! Every error variant a caller can provoke, matched by variant.

use fracosc_frequency::{
    Error, Frf, Oscillator, OscillatorMp, Psd, Response, from_rest, mp, resonance_mp,
};
use rug::Float;

#[test]
fn frequencies() {
    let f = Frf::new(&Oscillator::new(1.0, 1.0, 4.0, 0.5).expect("valid"));
    for w in [-1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(f.eval(w), Err(Error::InvalidOmega(_))), "{w}");
        assert!(matches!(f.element(w), Err(Error::InvalidOmega(_))), "{w}");
    }
    let free = Frf::new(&Oscillator::new(1.0, 1.0, 0.0, 0.5).expect("valid"));
    assert!(matches!(free.eval(0.0), Err(Error::Unbounded { .. })));
    // undamped, exactly at sqrt(k/m)
    let undamped = Frf::new(&Oscillator::new(1.0, 0.0, 4.0, 0.5).expect("valid"));
    assert!(matches!(undamped.eval(2.0), Err(Error::Unbounded { .. })));
    // |P| beyond the f64 range
    assert!(matches!(f.eval(1e200), Err(Error::OutOfRange { .. })));
    let x = Float::with_val(53, 1e200);
    let o = OscillatorMp::new(
        Float::with_val(53, 1),
        Float::with_val(53, 1),
        Float::with_val(53, 4),
        Float::with_val(53, 0.5),
    )
    .expect("valid");
    let h = mp::receptance(&o, &x, 20).expect("rug has the range");
    assert!(h.abs.get_exp().is_some_and(|e| e < -1300) && h.abs > 0);
    assert!(matches!(
        mp::receptance(&o, &Float::with_val(53, -1), 20),
        Err(Error::InvalidOmega(_))
    ));
    assert!(matches!(
        mp::receptance(&o, &x, 0),
        Err(Error::InvalidDigits { .. })
    ));
    assert!(matches!(
        resonance_mp(&o, Response::Displacement, 1001),
        Err(Error::InvalidDigits { .. })
    ));
}

#[test]
fn undamped_resonance_is_unbounded() {
    let o = Oscillator::new(1.0, 0.0, 4.0, 0.5).expect("valid");
    for r in [
        Response::Displacement,
        Response::Velocity,
        Response::Acceleration,
    ] {
        assert!(matches!(
            fracosc_frequency::resonance(&o, r),
            Err(Error::Unbounded { .. })
        ));
    }
    // no spring and no damper: |H| = 1/(m ω²) has no interior maximum
    let o = Oscillator::new(1.0, 0.0, 0.0, 0.5).expect("valid");
    assert_eq!(
        fracosc_frequency::resonance(&o, Response::Displacement).expect("solves"),
        None
    );
}

#[test]
fn parameters() {
    assert!(matches!(
        Oscillator::new(1.0, 1.0, 1.0, 2.0),
        Err(fracosc_green::Error::InvalidParameter { name: "alpha", .. })
    ));
}

#[test]
fn psds() {
    assert!(matches!(Psd::white(-1.0), Err(Error::InvalidPsd(_))));
    assert!(matches!(
        Psd::kanai_tajimi(1.0, 0.0, 0.5),
        Err(Error::InvalidPsd(_))
    ));
    assert!(matches!(
        Psd::kanai_tajimi(1.0, 1.0, -0.5),
        Err(Error::InvalidPsd(_))
    ));
    assert!(
        matches!(Psd::table(vec![0.0, 1.0], vec![1.0, -1.0]), Err(Error::InvalidPsd(m)) if m.contains("row 2"))
    );
    assert!(
        matches!(Psd::table(vec![0.0, 2.0, 1.0], vec![1.0; 3]), Err(Error::InvalidPsd(m)) if m.contains("does not increase"))
    );
    assert!(matches!(
        Psd::table(vec![1.0], vec![1.0]),
        Err(Error::InvalidPsd(_))
    ));
}

#[test]
fn times() {
    let o = Oscillator::new(1.0, 1.0, 4.0, 0.5).expect("valid");
    assert!(matches!(
        from_rest(&o, 1.0, &[-1.0]),
        Err(Error::InvalidTime(_))
    ));
    assert!(matches!(
        from_rest(&o, -1.0, &[1.0]),
        Err(Error::InvalidPsd(_))
    ));
}
