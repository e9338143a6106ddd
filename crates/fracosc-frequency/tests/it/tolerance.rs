//! The one allowance table of this crate: what the code achieves, measured.

/// `H` in f64 against rug: `|Δre|, |Δim|` in ulps of `|H|` (normwise). Measured: 1.48 on the
/// CI sweep (400 points), 2.18 on the extensive one (40,000 points, α ∈ (0, 2), m, c, k over
/// six decades, ω over four decades around √(k/m)).
pub const FRF_NORMWISE_ULPS: f64 = 3.0;
/// `|H|` in f64 against rug, relative, in ulps. Measured: 1.57 (CI), 3.16 (extensive).
pub const FRF_ABS_ULPS: f64 = 4.0;
/// Phase in f64 against rug: absolute error over `max(|phase|, 1)`, in ulps. Measured: 0.93
/// (CI), 2.0 (extensive).
pub const FRF_PHASE_ULPS: f64 = 3.0;
/// Damper element in f64: `k_eq`, loss relative to `k + c ω^α`, `c_eq` relative to itself,
/// in ulps. Measured: 1.05 (CI sweep), 1.80 (extensive); `c_eq` 2.54 (proptest).
pub const ELEMENT_ULPS: f64 = 3.0;
/// Resonance values in f64 against mpmath / rug: relative.
pub const RESONANCE_REL: f64 = 1e-15;
/// Stationary variances in f64 against mpmath and the α = 1 closed forms: relative.
/// Measured: 5.8e-15 against mpmath, 1.0e-14 (CI) and 1.2e-13 (extensive, 6,000 cases, worst
/// at ζ ≈ 1e-4) against `πS0/(ck)`; the quadrature's own estimate is held to 1e-13.
pub const VARIANCE_REL: f64 = 2e-13;
/// Variances from rest against mpmath's quadrature of its own G², relative. Measured 5.3e-16.
pub const FROM_REST_REL: f64 = 2e-15;
/// Parseval: σ²(T) plus the one-term tail `2πS0 G(T)² T/(1+2α)` against the stationary value;
/// limited by that tail estimate (its next term is ~T^{−α} smaller), not by the code.
pub const PARSEVAL_REL: f64 = 1e-12;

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
