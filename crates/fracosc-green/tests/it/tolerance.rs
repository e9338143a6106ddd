//! The one table of allowed errors of this crate's tests.

/// f64 vs reference while G oscillates (t ≤ 2): `|v − ref| / max|ref|`.
pub const F64_OSC_ABS_OVER_MAX: f64 = 1e-15;
/// f64 vs reference in the tail (t ≥ 3): relative.
pub const F64_TAIL_REL: f64 = 1e-14;
/// The f64 contract for t ≤ 50: `|v − r| ≤ F64_CONTRACT · max(|r|, max|r|/100)`.
pub const F64_CONTRACT: f64 = 1e-14;
/// The same measure for 50 < t ≤ 1000.
pub const F64_LONG_T: f64 = 1e-14;
/// Arbitrary precision at D digits: relative error allowed (estimate target is 10^{−D}/10).
pub fn mp_rel(digits: u32) -> f64 {
    10f64.powi(-(digits as i32))
}
/// The reference values carry 40 verified digits.
pub const REFERENCE_REL: f64 = 1e-39;
/// Identity `m G' + c H + k ∫G = 1` in f64, relative to `|m G'| + |c H| + |k ∫G|`.
pub const F64_IDENTITY: f64 = 1e-13;
/// Small-t asymptotics at `s₊ t = 1e-3`: relative deviation of G (next term ~ (s₊t)^{2(2−α)}).
pub const SMALL_T_G: f64 = 1e-5;
/// Small-t asymptotics of G'' at `s₊ t = 1e-3` (next term ~ (s₊t)^{2−α}).
pub const SMALL_T_D2G: f64 = 1e-2;
/// `α = 1` against the classical oscillator written out at 200 bits: the f64 contract,
/// `|v − r| / max(|r|, max|r|/100)`.
pub const ALPHA_ONE_CLASSICAL: f64 = 1e-14;
/// `max_t |G_α − G_1| ≤ ALPHA_ONE_SLOPE · |α − 1|` on `t ≤ 10` (the measured slope is below 1).
pub const ALPHA_ONE_SLOPE: f64 = 5.0;
