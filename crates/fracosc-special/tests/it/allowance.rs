//! The one table of allowed errors for the f64 path of `fracosc-special`.

/// Allowed error of the f64 Mittag-Leffler family (E_{α,β}, derivatives, Prabhakar), in units
/// of the conditioning limit κ·ε·|E| (κ = max(1, |zE'/E|)), at every single point: the
/// functions' documented contract, and the acceptance bound of the f64 series (90). Measured
/// max 27 over 10⁵ random points (`docs/accuracy.md`).
pub const ML_MAX: f64 = 100.0;
/// Same as `ML_MAX`, at the 99th percentile of a table.
pub const ML_P99: f64 = 10.0;
/// Allowed relative error of f64 Γ and 1/Γ, in units of ε.
pub const GAMMA: f64 = 8.0;
/// Allowed relative error of f64 pFq, in units of ε (series summed in f64 may cancel up to
/// 2^10 before the arbitrary-precision fallback takes over).
pub const HYP: f64 = 2048.0;
/// Digits the arbitrary-precision path must match at D = 30 (against 40-digit references).
pub const MP_DIGITS_30: f64 = 29.0;
/// Digits the arbitrary-precision path must match against the 25-digit reference file
/// (the reference rounds to 25 digits: up to 5e-25 relative).
pub const MP_DIGITS_25: f64 = 24.0;
/// Largest relative error |E − Et|/|Et| of f64 `ml` over all points of
/// `tests/reference/mittag_leffler.json` (α ∈ {0.5, 0.9, 1.5}, β ∈ {1, 2}, |z| ≤ 1000),
/// ill-conditioned points included. Rounding the exponent s = z^{1/α} to f64 gave up to
/// 3.9e-10 (α = 0.5, z = 1000 e^{iπ/4}, κ = 2·10⁶), 4.6e-13 (α = 0.9) and 5.1e-14 (α = 1.5);
/// with s in double-double the measured maximum is 7.2e-15.
pub const ML_REFERENCE_REL_MAX: f64 = 2e-14;
