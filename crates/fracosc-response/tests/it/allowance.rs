//! The one allowance table of this crate's tests: every tolerance and case count, set to what
//! the code achieves (measured values in the comments).

/// Case counts `(CI, FRACOSC_EXTENSIVE=1)` of the randomised suites.
pub(crate) mod cases {
    /// closed form vs the rug path
    pub(crate) const DIFF_MP: (u32, u32) = (300, 5000);
    /// closed form vs quadrature
    pub(crate) const DIFF_QUAD: (u32, u32) = (60, 4000);
    /// closed form vs convolution
    pub(crate) const DIFF_CONV: (u32, u32) = (100, 3000);
    /// closed form vs the rug path at extreme scales
    pub(crate) const DIFF_EXTREME: (u32, u32) = (200, 5000);
}

/// Relative error of `e^t / P(1)` at `t ≈ 700` (the phase-loss bound `eps·t` is 1.6e-13).
pub(crate) const EXP_STEADY: f64 = 4e-13;
/// The error of `sin 0.1t` at `t = 1e15` that f64 cannot avoid (the rounding of `ω t`: 5.6e-3).
pub(crate) const PHASE_LOSS_MIN: f64 = 1e-3;
/// Largest error estimate of a unit-sized closed-form response (measured 8.1e-14: the bound
/// counts every mode's rounding in the worst case).
pub(crate) const ESTIMATE_USEFUL: f64 = 2e-13;

/// Allowed `max|error| / max|reference|` against `tests/reference/response.json` per method
/// (measured: closed form 1.6e-15, quadrature 6.4e-15, convolution at 20 000 steps 3.0e-8).
pub(crate) const ALLOWANCE: [(fracosc_response::MethodUsed, f64); 3] = [
    (fracosc_response::MethodUsed::ClosedForm, 3e-15),
    (fracosc_response::MethodUsed::Quadrature, 1e-14),
    (fracosc_response::MethodUsed::Convolution, 5e-8),
];

/// `G`, `G'`, `G''` against `green.json`: relative to `max|.|` on the oscillatory stretch
/// (measured 2.4e-16) and relative to the value in the tail `t ≥ 5` (measured 7.4e-16).
pub(crate) const GREEN_JSON_MAX_RELATIVE: f64 = 5e-16;
/// See [`GREEN_JSON_MAX_RELATIVE`].
pub(crate) const GREEN_JSON_TAIL_RELATIVE: f64 = 2e-15;

/// `max|G_here − G_green| / max|G_green|` against `fracosc-green` (both f64).
pub(crate) const ALLOWANCE_GREEN: f64 = 1e-13;

/// The rug path at 30 digits, rounded to f64: its own error relative to the curve's maximum.
pub(crate) const MP30: f64 = 1e-29;
/// Bagley–Torvik `y = 1 + t` on [0, 20] (quadrature of the formula force `1 + t`): the
/// target of the family's acceptance test.
pub(crate) const BAGLEY_TORVIK: f64 = 1e-13;
/// `1 < α < 2`, Caputo, f64 closed form vs the rug path: `|Δy| / max|y|`.
pub(crate) const WIDE_MP: f64 = 1e-12;
