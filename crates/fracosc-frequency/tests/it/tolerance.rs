//! The one allowance table of this crate: what the code achieves, measured.

/// `H` in f64 against rug: `|Δre|, |Δim|` in ulps of `|H|` (normwise).
pub const FRF_NORMWISE_ULPS: f64 = 4.0;
/// `|H|` in f64 against rug, relative, in ulps.
pub const FRF_ABS_ULPS: f64 = 4.0;
/// Phase in f64 against rug: absolute error over `max(|phase|, 1)`, in ulps.
pub const FRF_PHASE_ULPS: f64 = 4.0;
/// Damper element in f64: relative to `k + c ω^α`, in ulps.
pub const ELEMENT_ULPS: f64 = 4.0;
/// Resonance values in f64 against mpmath / rug: relative.
pub const RESONANCE_REL: f64 = 1e-15;
/// Stationary variances in f64 against mpmath and the α = 1 closed forms: relative.
pub const VARIANCE_REL: f64 = 1e-13;
/// Variances from rest against mpmath and the stationary limit (Parseval): relative.
pub const FROM_REST_REL: f64 = 1e-12;

/// f64 unit roundoff (half an ulp of 1).
pub const EPS: f64 = f64::EPSILON;

/// Proptest cases: a few hundred in CI, 100× with `FRACOSC_EXTENSIVE=1`.
pub fn cases(ci: u32) -> u32 {
    if std::env::var("FRACOSC_EXTENSIVE").is_ok_and(|v| v == "1") {
        ci * 100
    } else {
        ci
    }
}
