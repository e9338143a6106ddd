//! The one allowance table of this crate's tests: every tolerance and case count, set to what
//! the code achieves (measured values in the comments).

/// Case counts `(CI, FRACOSC_EXTENSIVE=1)` of the randomised suites.
pub(crate) mod cases {
    /// closed form vs the rug path
    pub(crate) const DIFF_MP: (u32, u32) = (300, 5000);
    /// closed form vs quadrature
    pub(crate) const DIFF_QUAD: (u32, u32) = (8, 4000);
    /// closed form vs convolution
    pub(crate) const DIFF_CONV: (u32, u32) = (100, 3000);
}

/// Relative error of `e^t / P(1)` at `t ≈ 700` (the phase-loss bound `eps·t` is 1.6e-13).
pub(crate) const EXP_STEADY: f64 = 4e-13;
/// The error of `sin 0.1t` at `t = 1e15` that f64 cannot avoid (the rounding of `ω t`: 5.6e-3).
pub(crate) const PHASE_LOSS_MIN: f64 = 1e-3;
/// Largest error estimate of a unit-sized closed-form response (measured 8.1e-14: the bound
/// counts every mode's rounding in the worst case).
pub(crate) const ESTIMATE_USEFUL: f64 = 2e-13;
