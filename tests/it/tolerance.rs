//! The one table of allowed errors of the cross-crate tests, each set just above what the
//! code achieves (measured values in the comments).

/// f64 G, G', G'' through the facade against `green.json` while G oscillates (t ≤ 2):
/// `|v − ref| / max|ref|` (measured worst 3.9e-16, G″; G 2.0e-16). Was
/// `min(1e-15·max, …)` then widened back to 1e-15·max, i.e. 1.6e-9 relative in the tail.
pub const GREEN_OSC_ABS_OVER_MAX: f64 = 1e-15;
/// The same in the tail (t > 2): relative (measured worst 4.0e-15, G″; G 6.2e-16, G′ 1.3e-15).
pub const GREEN_TAIL_REL: f64 = 1e-14;
/// k = 0 against Eq. 12 with fracosc-special's Mittag-Leffler function: G relative to max|G|
/// (bounded by the f64 Mittag-Leffler function's accuracy, not by fracosc-green's).
pub const EQ12_G_ABS_OVER_MAX: f64 = 1e-13;
/// k = 0 against Eq. 12: G' relative to 1/m.
pub const EQ12_DG_ABS_OVER_INV_M: f64 = 1e-13;

/// Allowed error relative to max|y| (or max|y'|) per method and quantity for
/// `response.json`. The wavelet rule converges like h^(4−α) for y and h^(3−α) for y' (G' has
/// a τ^(2−α) term at 0).
pub const RESPONSE: [(&str, &str, f64); 6] = [
    ("closed-form", "y", 1e-14),
    ("closed-form", "yp", 1e-14),
    ("quadrature", "y", 1e-13),
    ("quadrature", "yp", 1e-13),
    ("wavelet-j10", "y", 5e-8),
    ("wavelet-j10", "yp", 2e-6),
];
