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
