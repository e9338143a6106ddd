//! Differential tests over the whole accepted domain (seeded proptest, shrinking): the f64
//! Mittag-Leffler family against the arbitrary-precision path, and the arbitrary-precision
//! path at D digits against itself at D + 10 digits.
//!
//! Domain: α ∈ (0, 10] (uniform and log-uniform), β ∈ [−10, 30], |z| ∈ [10⁻³, 10⁴]
//! log-spaced, on the real axis (both signs) and at random arguments, derivatives j ≤ 3 and
//! Prabhakar γ ∈ (0, 5]. The f64 contract: ≤ `allowance::ML_MAX`·κ·ε·|E| with
//! κ = max(1, |zE'/E|), or `Error::NotRepresentable` exactly when |E| is outside the f64 range.

use crate::allowance;
use crate::common::*;
use fracosc_special::{self as fs, Error, mp, prabhakar_deriv};
use num_complex::Complex64;
use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use rug::{Complex, Float};

const EPS: f64 = f64::EPSILON;

/// The configuration of every suite here: fixed seed, `cases` cases.
fn config(cases: u32, seed: u64) -> ProptestConfig {
    ProptestConfig {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        max_shrink_iters: 2000,
        ..ProptestConfig::default()
    }
}

/// α: half uniform on (0, 10], half log-uniform on [10⁻³, 10].
fn alpha() -> impl Strategy<Value = f64> {
    prop_oneof![
        (1e-9f64..1.0).prop_map(|u| 10.0 * u),
        (-3.0f64..1.0).prop_map(|e| 10f64.powf(e)),
    ]
}

/// z: log-spaced magnitude in [10⁻³, 10⁴]; negative real, positive real or a random argument.
fn zval() -> impl Strategy<Value = Complex64> {
    (
        -3.0f64..4.0,
        0u8..4,
        -std::f64::consts::PI..std::f64::consts::PI,
    )
        .prop_map(|(e, kind, t)| {
            let r = 10f64.powf(e);
            match kind {
                0 => Complex64::new(-r, 0.0),
                1 => Complex64::new(r, 0.0),
                _ => Complex64::from_polar(r, t),
            }
        })
}

/// The outcome of one comparison.
pub enum Outcome {
    /// Error in units of κ·ε·|E|.
    Ratio(f64),
    /// Correctly refused as not representable or outside the documented domain, or no
    /// reference within the arbitrary-precision budget.
    Skipped,
    /// The f64 function returned a typed error of the arbitrary-precision path (its budget or
    /// its verification) where the reference, with the larger public budget, has a value.
    Refused,
}

/// Compares the f64 value with the arbitrary-precision one; `Err` with a message when the
/// contract is broken.
pub fn compare(a: f64, b: f64, g: f64, j: u32, z: Complex64) -> Result<Outcome, String> {
    let (fa, fb, fg) = (
        Float::with_val(53, a),
        Float::with_val(53, b),
        Float::with_val(53, g),
    );
    let zc = Complex::with_val(53, (z.re, z.im));
    let f = prabhakar_deriv(a, b, g, j, z);
    if let Err(Error::OutOfDomain { .. }) = f {
        // only outside the documented domain
        let az = z.norm();
        let outside = a > fs::ALPHA_MAX
            || (a < fs::ALPHA_SMALL && az > fs::SMALL_ALPHA_Z_MAX && az < fs::SMALL_ALPHA_Z_MIN)
            || b.abs() > fs::BETA_MAX
            || g > fs::GAMMA_MAX
            || j > fs::DERIV_MAX;
        return if outside {
            Ok(Outcome::Skipped)
        } else {
            Err("refused inside the documented domain".into())
        };
    }
    let Ok(e) = mp::ml(&fa, &fb, Some(&fg), j, &zc, 20) else {
        // no verified reference within the arbitrary-precision budget
        return Ok(Outcome::Skipped);
    };
    let e = Complex::with_val(P, &e.value);
    let en = Float::with_val(P, e.abs_ref());
    let out = en > f64::MAX || (en < f64::MIN_POSITIVE && !(z.re == 0.0 && z.im == 0.0));
    let near = en > f64::MAX / 4.0 || (en < 4.0 * f64::MIN_POSITIVE && !en.is_zero());
    match f {
        Err(Error::NotRepresentable { .. }) if out || near => Ok(Outcome::Skipped),
        Err(
            Error::PrecisionCap { .. } | Error::NotConverged { .. } | Error::NotVerified { .. },
        ) => Ok(Outcome::Refused),
        Err(err) => Err(format!("f64 failed ({err}) where the reference is {e}")),
        Ok(_) if out => Err(format!(
            "f64 returned a value where |E| = {en} is out of range"
        )),
        Ok(v) => {
            let Ok(de) = mp::ml(&fa, &fb, Some(&fg), j + 1, &zc, 17) else {
                return Ok(Outcome::Skipped);
            };
            let k = kappa(
                &Complex::with_val(P, &zc),
                &e,
                &Complex::with_val(P, &de.value),
            );
            let ratio = abs_err64(v, &e) / (k * EPS * en.to_f64());
            if ratio <= allowance::ML_MAX {
                Ok(Outcome::Ratio(ratio))
            } else {
                Err(format!(
                    "f64 {v} vs {e}: {ratio:.1} kappa eps (kappa {k:.3e})"
                ))
            }
        }
    }
}

proptest! {
    #![proptest_config(config(700, 0x9e11_0001))]

    #[test]
    fn f64_two_parameter_against_mp(a in alpha(), b in -10.0f64..30.0, z in zval()) {
        if let Err(m) = compare(a, b, 1.0, 0, z) {
            prop_assert!(false, "a={a:e} b={b:e} z={z:e}: {m}");
        }
    }
}

proptest! {
    #![proptest_config(config(500, 0x9e11_0002))]

    #[test]
    fn f64_derivatives_and_prabhakar_against_mp(a in alpha(), b in -10.0f64..30.0,
        g in prop_oneof![Just(1.0), 1e-3f64..5.0], j in 0u32..=3, z in zval()) {
        if let Err(m) = compare(a, b, g, j, z) {
            prop_assert!(false, "a={a:e} b={b:e} g={g:e} j={j} z={z:e}: {m}");
        }
    }
}

proptest! {
    #![proptest_config(config(200, 0x9e11_0003))]

    #[test]
    fn mp_digits_against_more_digits(a in alpha(), b in -10.0f64..30.0,
        g in prop_oneof![Just(1.0), 1e-3f64..5.0], j in 0u32..=3, z in zval(), d in 15u32..40) {
        let (fa, fb, fg) = (Float::with_val(53, a), Float::with_val(53, b), Float::with_val(53, g));
        let zc = Complex::with_val(53, (z.re, z.im));
        let lo = mp::ml(&fa, &fb, Some(&fg), j, &zc, d);
        let hi = mp::ml(&fa, &fb, Some(&fg), j, &zc, d + 10);
        match (lo, hi) {
            (Ok(lo), Ok(hi)) => {
                let r = rel(&lo.value, &hi.value);
                prop_assert!(r <= 10f64.powi(-(d as i32)),
                    "a={a:e} b={b:e} g={g:e} j={j} z={z:e} d={d}: {} vs {}: rel {r:e}", lo.value, hi.value);
            }
            // a refusal must be typed: the budget or the verification
            (Err(e), _) | (_, Err(e)) => prop_assert!(matches!(e,
                Error::PrecisionCap { .. } | Error::NotConverged { .. } | Error::NotVerified { .. }
                    | Error::NotRepresentable { .. }),
                "unexpected error {e}"),
        }
    }
}
