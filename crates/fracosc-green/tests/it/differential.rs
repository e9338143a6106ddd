//! Differential suite over the whole accepted domain: the f64 evaluator against the
//! arbitrary-precision path, and the arbitrary-precision path at D digits against itself at
//! D + 10 digits (series against poles + cut where both apply). Seeded, shrinking; the cases
//! proptest finds are kept in `tests/proptest-regressions/` and as named regression tests.
//!
//! m, c, k range over 10⁻³…10³ (c = 0 and k = 0 included), α over (0, 1) with extra weight
//! near 0 and near 1, t over 10⁻⁴…10³. `FRACOSC_EXTENSIVE=1` raises the case counts and widens
//! the parameter decades to 10⁻⁶…10⁶.

use crate::tolerance::*;
use fracosc_green::mp::{self, Method, OscillatorMp};
use fracosc_green::{Error, Green, Kernel, Oscillator};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use rug::Float;

fn extensive() -> bool {
    std::env::var("FRACOSC_EXTENSIVE").as_deref() == Ok("1")
}

fn config(ci_cases: u32, extensive_cases: u32, seed: u64) -> Config {
    Config {
        cases: if extensive() {
            extensive_cases
        } else {
            ci_cases
        },
        rng_seed: RngSeed::Fixed(seed),
        max_shrink_iters: 200,
        ..Config::default()
    }
}

/// Decades spanned by m, c, k.
fn decades() -> f64 {
    if extensive() { 6.0 } else { 3.0 }
}

/// A positive value log-uniform over ±`decades()` decades, or 0 with probability 1/8.
fn coef(zero_allowed: bool) -> impl Strategy<Value = f64> {
    let d = decades();
    (0u32..8, -d..d).prop_map(move |(z, e)| {
        if zero_allowed && z == 0 {
            0.0
        } else {
            10f64.powf(e)
        }
    })
}

/// α in (0, 1): uniform, near 0 (10⁻⁶…10⁻²) and near 1 (1 − 10⁻²·⁵…1 − 10⁻² in CI,
/// 1 − 10⁻⁶…1 − 10⁻² extensive: a zero close to the cut makes the rug quadrature slow, and
/// the f64 evaluator uses it there).
fn alpha() -> impl Strategy<Value = f64> {
    let near_one = if extensive() { -6.0 } else { -2.5 };
    prop_oneof![
        2 => 0.001f64..0.999,
        1 => (-6.0f64..-2.0).prop_map(|e| 10f64.powf(e)),
        1 => (near_one..-2.0).prop_map(|e| 1.0 - 10f64.powf(e)),
    ]
}

fn params() -> impl Strategy<Value = Oscillator> {
    (coef(false), coef(true), coef(true), alpha())
        .prop_map(|(m, c, k, a)| Oscillator::new(m, c, k, a).expect("accepted parameters"))
}

fn kernel() -> impl Strategy<Value = Kernel> {
    prop_oneof![Just(Kernel::G), Just(Kernel::DG), Just(Kernel::D2G)]
}

/// t in 10⁻⁴…10³, log-uniform.
fn time() -> impl Strategy<Value = f64> {
    (-4.0f64..3.0).prop_map(|e| 10f64.powf(e))
}

/// Errors the f64 evaluator may return for a valid request: a refusal, never bad input.
fn is_refusal(e: &Error) -> bool {
    matches!(
        e,
        Error::NotConverged { .. }
            | Error::TimeTooLarge { .. }
            | Error::PrecisionCap { .. }
            | Error::TooExpensive { .. }
            // the rug path plans in f64 and refuses |m|, |c|, |k| at the f64 exponent limits
            | Error::InvalidParameter { name: "m, c, k", .. }
    )
}

fn fl(x: f64) -> Float {
    Float::with_val(53, x)
}

/// The arbitrary-precision value at 20 digits (`None` if it refuses with a typed error).
fn reference(p: &Oscillator, t: f64, kernel: Kernel) -> Result<Option<f64>, TestCaseError> {
    let pm = OscillatorMp::from_f64(p);
    match mp::eval(&pm, &fl(t), kernel, 20, Method::Auto) {
        Ok(v) => Ok(Some(v.value.to_f64())),
        Err(e) if is_refusal(&e) => Ok(None),
        Err(e) => Err(TestCaseError::fail(format!("rug path: unexpected {e:?}"))),
    }
}

/// Checks the f64 value at `t` against the rug path within the f64 contract.
pub fn check_f64(p: Oscillator, kernel: Kernel, t: f64) -> Result<(), TestCaseError> {
    let g = match Green::new(p) {
        Ok(g) => g,
        Err(e) if is_refusal(&e) => return Ok(()),
        Err(e) => return Err(TestCaseError::fail(format!("Green::new: {e:?}"))),
    };
    let v = match g.eval(t, kernel) {
        Ok(v) => v,
        Err(e) if is_refusal(&e) => return Ok(()),
        Err(e) => return Err(TestCaseError::fail(format!("eval: {e:?}"))),
    };
    prop_assert!(v.is_finite(), "f64 returned {v} as Ok");
    // max|G^{(d)}| from a log grid over the oscillation and tail (f64; the grid's largest point
    // is itself checked against the rug path, so a wrong f64 cannot inflate the scale)
    let tmax = t.max(50.0);
    let grid: Vec<f64> = (0..=24)
        .map(|i| 1e-4 * (tmax / 1e-4).powf(f64::from(i) / 24.0))
        .collect();
    let mut peak = (0.0f64, 0.0f64);
    for &s in &grid {
        if let Ok(x) = g.eval(s, kernel)
            && x.abs() > peak.1
        {
            peak = (s, x.abs());
        }
    }
    let limit = |s: f64| if s <= 50.0 { F64_CONTRACT } else { F64_LONG_T };
    let Some(r) = reference(&p, t, kernel)? else {
        return Ok(());
    };
    let scale = r.abs().max(peak.1 / 100.0);
    if scale == 0.0 {
        prop_assert_eq!(v, r);
        return Ok(());
    }
    let err = (v - r).abs() / scale;
    prop_assert!(
        err <= limit(t),
        "{p:?} {} t={t}: f64 {v:e}, rug {r:e}, err/scale {err:e} (peak {:e} at {})",
        kernel.name(),
        peak.1,
        peak.0
    );
    if peak.1 > 0.0
        && let Some(rp) = reference(&p, peak.0, kernel)?
    {
        let vp = g
            .eval(peak.0, kernel)
            .map_err(|e| TestCaseError::fail(format!("{e}")))?;
        let ep = (vp - rp).abs() / rp.abs().max(f64::MIN_POSITIVE);
        prop_assert!(
            ep <= limit(peak.0).max(F64_CONTRACT) * 100.0,
            "{p:?} {} peak t={}: f64 {vp:e}, rug {rp:e}",
            kernel.name(),
            peak.0
        );
    }
    Ok(())
}

/// Checks the rug path at `digits` against `digits + 10` (the other representation where the
/// series is affordable).
pub fn check_mp(p: Oscillator, kernel: Kernel, t: f64, digits: u32) -> Result<(), TestCaseError> {
    let pm = OscillatorMp::from_f64(&p);
    let tt = fl(t);
    let a = match mp::eval(&pm, &tt, kernel, digits, Method::Auto) {
        Ok(v) => v,
        Err(e) if is_refusal(&e) => return Ok(()),
        Err(e) => return Err(TestCaseError::fail(format!("rug D: {e:?}"))),
    };
    // the series where it is affordable (s₊t ≤ 30), else poles + cut again
    let sp_t = Green::new(p).map_or(f64::INFINITY, |g| g.s_plus() * t);
    let other = match a.method_used {
        Method::Series => Method::PolesCut,
        _ if sp_t <= 30.0 => Method::Series,
        _ => Method::PolesCut,
    };
    let b = match mp::eval(&pm, &tt, kernel, digits + 10, other) {
        Ok(v) => v,
        Err(_) => match mp::eval(&pm, &tt, kernel, digits + 10, Method::Auto) {
            Ok(v) => v,
            Err(e) if is_refusal(&e) => return Ok(()),
            Err(e) => return Err(TestCaseError::fail(format!("rug D+10: {e:?}"))),
        },
    };
    prop_assert!(a.value.is_finite() && b.value.is_finite());
    if b.value.is_zero() {
        prop_assert!(a.value.is_zero());
        return Ok(());
    }
    let rel = (Float::with_val(512, &a.value - &b.value) / &b.value)
        .to_f64()
        .abs();
    prop_assert!(
        rel <= mp_rel(digits),
        "{p:?} {} t={t} D={digits} ({:?} vs {:?}): rel {rel:e}, estimate {:e}",
        kernel.name(),
        a.method_used,
        b.method_used,
        a.diagnostics.error_estimate
    );
    Ok(())
}

proptest! {
    #![proptest_config(config(160, 1000, 0x6733_0001))]

    #[test]
    fn f64_within_contract_or_typed_error(p in params(), kernel in kernel(), t in time()) {
        check_f64(p, kernel, t)?;
    }
}

proptest! {
    #![proptest_config(config(60, 300, 0x6733_0002))]

    #[test]
    fn rug_agrees_with_itself_at_ten_more_digits(
        p in params(),
        kernel in kernel(),
        t in time(),
        digits in 15u32..32,
    ) {
        check_mp(p, kernel, t, digits)?;
    }
}

/// The whole accepted family: m in 10⁻²…10², c and k in 10⁻³…10³ or exactly 0, α over
/// (0, 2) with α = 1 exactly, both sides of 1 and the approach to 2.
fn params_whole_family() -> impl Strategy<Value = Oscillator> {
    let m = (-2.0f64..2.0).prop_map(|e| 10f64.powf(e));
    let ck = || (0u32..6, -3.0f64..3.0).prop_map(|(z, e)| if z == 0 { 0.0 } else { 10f64.powf(e) });
    let a = prop_oneof![
        3 => 0.001f64..1.999,
        1 => Just(1.0),
        1 => (-3.0f64..-1.0).prop_map(|e| 1.0 + 10f64.powf(e)),
        1 => (-2.5f64..-1.0).prop_map(|e| 2.0 - 10f64.powf(e)),
    ];
    (m, ck(), ck(), a).prop_map(|(m, c, k, a)| Oscillator::new(m, c, k, a).expect("accepted"))
}

fn any_kernel() -> impl Strategy<Value = Kernel> {
    proptest::sample::select(Kernel::ALL.to_vec())
}

proptest! {
    #![proptest_config(config(200, 1500, 0x6733_0003))]

    #[test]
    fn f64_within_contract_over_the_whole_family(
        p in params_whole_family(),
        kernel in any_kernel(),
        t in (-3.0f64..1.7).prop_map(|e| 10f64.powf(e)),
    ) {
        check_f64(p, kernel, t)?;
    }
}
