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
/// The parts of Fig. 4's force summed against the force itself, absolute (|f| ≤ 0.4;
/// measured: a few 1e-17).
pub const FIG4_PARTS_SUM: f64 = 1e-15;
