//! Differential tests of the arbitrary-precision closed forms over their whole accepted
//! domain: against themselves at ten more digits (and against the verified bound), and
//! against the f64 closed form within its own error estimate.
//!
//! Seeded (`PROPTEST_RNG_SEED` overrides), shrinking; found cases are kept in
//! `proptest-regressions/`. `FRACOSC_EXTENSIVE=1` runs more cases at larger `rate · t`.

use fracosc_response::*;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use rug::Float;
use rug::ops::Pow;

/// One request: the oscillator, initial conditions, force and time, as f64 (used exactly).
#[derive(Debug, Clone)]
pub(crate) struct Case {
    m: f64,
    c: f64,
    k: f64,
    alpha: f64,
    y0: f64,
    y1: f64,
    caputo: bool,
    /// 0 none, 1 `h^{vt+θ}`, 2 harmonic
    force: u8,
    h: f64,
    v: f64,
    theta: f64,
    sin: bool,
    omega: f64,
    amplitude: f64,
    t: f64,
}

/// Allowances of these suites: the f64 closed form's printed error estimate must hold (factor
/// 1: the estimate is a bound).
const F64_ESTIMATE_EXCEEDED_BY: f64 = 1.0;

fn extensive() -> bool {
    std::env::var("FRACOSC_EXTENSIVE").is_ok()
}

/// Largest `max(s₊, |λ|)·t` drawn: the cost of a case grows with its square.
fn max_rate_t() -> f64 {
    if extensive() { 100.0 } else { 30.0 }
}

fn s_plus(m: f64, c: f64, k: f64, a: f64) -> f64 {
    let mut s = (k / m).sqrt() + (c / m).powf(1.0 / (2.0 - a)) + 1.0;
    for _ in 0..100 {
        let ds = (m * s * s - c * s.powf(a) - k) / (2.0 * m * s - c * a * s.powf(a - 1.0));
        s -= ds;
        if ds.abs() < 1e-12 * s {
            break;
        }
    }
    s
}

fn decade(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo..hi).prop_map(|e| 10f64.powf(e))
}

fn signed(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (decade(lo, hi), any::<bool>()).prop_map(|(x, neg)| if neg { -x } else { x })
}

prop_compose! {
    fn oscillator()(m in decade(-2.0, 2.0), c in decade(-2.0, 2.0), k in decade(-2.0, 3.0),
        zero in 0u8..8, alpha in 0.02f64..0.98) -> (f64, f64, f64, f64) {
        // c = 0 or k = 0 sometimes (not both)
        match zero { 0 => (m, 0.0, k, alpha), 1 => (m, c, 0.0, alpha), _ => (m, c, k, alpha) }
    }
}

prop_compose! {
    /// Beyond the paper: `1 < α ≤ 1.8` (k > 0, c = 0 sometimes) and the underdamped `α = 1`.
    /// (Closer to 2 the rug series' rows decay like `1/Γ((2−α)j)` and a case takes minutes.)
    fn oscillator_beyond_one()(m in decade(-2.0, 2.0), c in decade(-2.0, 2.0),
        k in decade(-2.0, 3.0), zero in 0u8..8, alpha in 1.001f64..1.8)
        -> (f64, f64, f64, f64) {
        match zero {
            0 => (m, 0.0, k, alpha),
            // α = 1 with c² < 4 m k
            1 => (m, c.min(1.9 * (m * k).sqrt()), k, 1.0),
            _ => (m, c, k, alpha),
        }
    }
}

fn any_oscillator(beyond_one: bool) -> BoxedStrategy<(f64, f64, f64, f64)> {
    if beyond_one {
        oscillator_beyond_one().boxed()
    } else {
        oscillator().boxed()
    }
}

pub(crate) fn case() -> impl Strategy<Value = Case> {
    case_of(false)
}

prop_compose! {
    fn case_of(beyond_one: bool)((m, c, k, alpha) in any_oscillator(beyond_one),
        y0 in prop_oneof![Just(0.0), -2.0f64..2.0], y1 in prop_oneof![Just(0.0), -2.0f64..2.0],
        caputo in any::<bool>(), force in 0u8..3,
        h in decade(-1.0, 1.0), v in signed(-2.0, 1.5), theta in -1.0f64..1.0,
        sin in any::<bool>(), omega in decade(-3.0, 2.0), amplitude in signed(-1.0, 1.0),
        tfrac in 0.001f64..1.0) -> Case {
        let lam = match force { 1 => (v * h.ln()).abs(), 2 => omega, _ => 0.0 };
        let rate = s_plus(m, c, k, alpha).max(lam);
        // t up to 100, within the drawn cost
        let t = (100.0f64).min(max_rate_t() / rate) * tfrac;
        let (y0, y1) = if force == 0 && y0 == 0.0 && y1 == 0.0 { (1.0, y1) } else { (y0, y1) };
        Case { m, c, k, alpha, y0, y1, caputo, force, h, v, theta, sin, omega, amplitude, t }
    }
}

fn fl(x: f64) -> Float {
    Float::with_val(64, x)
}

impl Case {
    fn derivative(&self) -> Derivative {
        if self.caputo {
            Derivative::Caputo
        } else {
            Derivative::RiemannLiouville
        }
    }
    fn kind(&self) -> HarmonicKind {
        if self.sin {
            HarmonicKind::Sin
        } else {
            HarmonicKind::Cos
        }
    }
    pub(crate) fn mp(&self, digits: u32) -> Result<ResponseMp, Error> {
        let o = OscillatorMp::new(fl(self.m), fl(self.c), fl(self.k), fl(self.alpha))?;
        let f = match self.force {
            1 => ForceMp::exp(fl(self.h), fl(self.v), fl(self.theta))?,
            2 => ForceMp::harmonic(self.kind(), fl(self.omega), fl(self.amplitude))?,
            _ => ForceMp::none(),
        };
        solve_mp(
            &o,
            &fl(self.y0),
            &fl(self.y1),
            self.derivative(),
            &f,
            &[fl(self.t)],
            digits,
        )
    }
    pub(crate) fn f64(&self) -> Result<Response, Error> {
        let o = Oscillator::new(self.m, self.c, self.k, self.alpha)?;
        let ic = InitialConditions::new(self.y0, self.y1, self.derivative())?;
        let f = match self.force {
            1 => Force::exp(self.h, self.v, self.theta)?,
            2 => Force::harmonic(self.kind(), self.omega, self.amplitude)?,
            _ => Force::none(),
        };
        solve(
            &o,
            &ic,
            &f,
            &Method::ClosedForm,
            &[self.t],
            Parallelism::Sequential,
        )
    }
}

fn config(cases: u32, seed: u64) -> Config {
    Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        source_file: Some(file!()),
        ..Config::default()
    }
}

/// `D` vs `D + 10` digits: the `D`-digit value is within its verified bound and within
/// `10^{−D}` relative of the more precise one.
fn self_consistent(case: &Case, digits: u32) -> Result<(), TestCaseError> {
    let lo = case
        .mp(digits)
        .map_err(|e| TestCaseError::fail(format!("{digits} digits: {e}")))?;
    let hi = case
        .mp(digits + 10)
        .map_err(|e| TestCaseError::fail(format!("{} digits: {e}", digits + 10)))?;
    for (what, a, ea, b) in [
        ("y", &lo.y[0], &lo.y_error[0], &hi.y[0]),
        ("ydot", &lo.ydot[0], &lo.ydot_error[0], &hi.ydot[0]),
    ] {
        let d = Float::with_val(256, a - b).abs();
        let rel = Float::with_val(64, b.abs_ref()) / Float::with_val(64, 10u32).pow(digits);
        prop_assert!(
            d <= rel,
            "{what}: {a} vs {b} at {digits}/{} digits",
            digits + 10
        );
        prop_assert!(
            d <= *ea,
            "{what}: difference {d} over the verified bound {ea}"
        );
    }
    Ok(())
}

/// `|f64 − rug| ≤` the f64 path's own estimate, for `y` and `ẏ`.
fn f64_within_estimate(case: &Case) -> Result<(), TestCaseError> {
    let Ok(r) = case.f64() else {
        // the f64 path may refuse (its own limits); it must not be wrong
        return Ok(());
    };
    let x = case
        .mp(20)
        .map_err(|e| TestCaseError::fail(format!("20 digits: {e}")))?;
    for (what, v, e, w) in [
        ("y", r.y[0], r.y_error[0], &x.y[0]),
        ("ydot", r.ydot[0], r.ydot_error[0], &x.ydot[0]),
    ] {
        let d = Float::with_val(128, w - v).abs().to_f64();
        prop_assert!(
            d <= e * F64_ESTIMATE_EXCEEDED_BY,
            "{what}: f64 {v:e} ± {e:e}, rug {} (|error| {d:e}, {:.1}x the estimate)",
            w.to_f64(),
            d / e
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(if extensive() { 400 } else { 160 }, 0x6d70_0001))]
    #[test]
    fn mp_agrees_with_itself_at_ten_more_digits(c in case()) {
        self_consistent(&c, if extensive() { 30 } else { 20 })?;
    }
}

proptest! {
    #![proptest_config(config(if extensive() { 1000 } else { 320 }, 0x6d70_0002))]
    #[test]
    fn f64_closed_form_within_its_estimate(c in case()) {
        f64_within_estimate(&c)?;
    }
}

proptest! {
    #![proptest_config(config(if extensive() { 600 } else { 80 }, 0x6d70_0003))]
    #[test]
    fn f64_closed_form_within_its_estimate_beyond_alpha_one(c in case_of(true)) {
        f64_within_estimate(&c)?;
    }
}

proptest! {
    #![proptest_config(config(if extensive() { 200 } else { 30 }, 0x6d70_0004))]
    #[test]
    fn mp_agrees_with_itself_beyond_alpha_one(c in case_of(true)) {
        self_consistent(&c, 20)?;
    }
}
