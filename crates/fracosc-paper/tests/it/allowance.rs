//! The tolerances of this crate's tests, in one table, set to what the code achieves.

/// Fig. 1's closed-form curves against the mpmath values, relative to max|y| of the curve
/// (measured: ≤ 2e-16).
pub const FIG1_VS_REFERENCE: f64 = 1e-14;
/// Eq. 29 with the corrected γ2 (summed at 256 bits) against the mpmath values, relative to
/// max|y| (measured: ≤ 1e-16; the f64 α differs from π/4 by 1e-17 relative).
pub const EQ29_VS_REFERENCE: f64 = 1e-14;
/// Fig. 2's error curves against `errata::wavelet_error` (the same computation on the same
/// grid, up to the rounding of the grid's times), relative.
pub const FIG2_ERROR_CONSISTENCY: f64 = 1e-9;
/// The parts of Fig. 4's force summed against the force itself, absolute (the parts, up to
/// 0.4 in size, cancel near the zeros of sin(10πt); measured: 1.2e-15 on 200 points).
pub const FIG4_PARTS_SUM: f64 = 1e-14;
/// Bagley–Torvik: the response to the sampled load (a ramp over one step h = 0.01 at t = 1)
/// against the response to the exact rectangle, relative to max|y| (expected: about
/// 0.04·max|G| / max|y| < 1 %; measured 0.51 %).
pub const BAGLEY_TORVIK_RAMP: f64 = 0.0075;
