//! The one allowance table of this crate: what each comparison may differ by, set to what
//! the code achieves (measured values in the comments).

/// Matrix route vs mpmath, `G(t)`: relative to `max|G|` over the reference times
/// (measured: ≤ 1.2e-15 on the four reference systems).
pub const G_VS_MPMATH: f64 = 1e-14;
/// Matrix route vs mpmath, responses: relative to `max|y|` (measured: ≤ 1.7e-15).
pub const Y_VS_MPMATH: f64 = 1e-12;
/// Modal vs matrix route on proportional systems, relative to `max|y|` (measured: ≤ 3e-15).
pub const MODAL_VS_MATRIX: f64 = 1e-12;
/// n = 1 modal route vs fracosc-response, relative to `max|y|` (measured: 0 with unit mass).
pub const SDOF: f64 = 1e-15;
/// Modes: `‖Kφ − ω²Mφ‖ / (‖K‖ ‖φ‖)` and `‖ΦᵀMΦ − I‖` (measured: ≤ 2e-15).
pub const MODES: f64 = 1e-13;
/// n = 1 matrix route vs fracosc-response, relative to `max(|y|, |ẏ|)` (measured: ≤ 3e-15).
pub const MATRIX_VS_SDOF: f64 = 1e-14;
/// Matrix route, formula force by stepping vs the closed form of the same harmonic or
/// exponential load, relative to `max|y|` (and `max|ẏ|`) (measured: ≤ 4.9e-15 on the 2- and
/// 3-DOF systems, 7.2e-15 on the 20-DOF chain).
pub const STEPPED_VS_CLOSED_FORM: f64 = 1e-12;
/// Stepped matrix route vs the modal route, formula forces on a proportional system,
/// relative to `max|y|` (measured: ≤ 1.7e-15 formula, ≤ 2.2e-15 sampled).
pub const STEPPED_VS_MODAL: f64 = 1e-12;
/// Largest error estimate of the stepped route, relative to `max|y|`.
pub const STEPPED_ESTIMATE: f64 = 1e-12;
