//! Coiflet filters of any even order, exact scaling-function tables at dyadic points and the
//! Coiflet sampling quadrature of Hong, Kim and Wang (2006), Section 4.2.
//!
//! - [`CoifletFilter`]: the `3N` coefficients `a_k` of `φ(x) = Σ a_k φ(2x − k)`, `Σ a_k = 2`,
//!   solved by Newton's method in rug from a regular set of defining equations, for the
//!   standard (Daubechies / PyWavelets `coif{N/2}` × √2) family, `N = 2, 4, …, 32`, and the
//!   roots printed in the paper's Table 1 ([`Family::Paper`], `N = 2, 4, 6`). The shift
//!   `M1 = ½ Σ k a_k` is derived from the coefficients.
//! - [`ScalingFunction`] (f64) and [`ScalingFunctionMp`] (rug): φ and `φ^f(x) = ∫_0^x φ` at
//!   the integers (eigenvector of the two-scale matrix; the two-scale relation of φ^f), on
//!   dyadic grids `x = i/2^J` (`J ≤ 20` and at most 2²² points, checked before allocating), and
//!   (f64) at any point, all exact up to rounding.
//! - [`SamplingQuadrature`]: `∫_0^t g ≈ 2^−j Σ_i g((i+M1)/2^j) [φ^f(2^j t − i) − φ^f(−i)]`,
//!   the paper's Eq. a6 corrected.
//! - Moments and checks: [`check_filter`], [`scaling_moments_about`], [`wavelet_moments`], …
//!
//! # Accuracy
//! Against `tests/reference/` (mpmath, computed outside this project): filters at 40 digits
//! agree to 5e-40 or better; φ and φ^f tables (rug path) to 5e-25 (the reference's own 25
//! digits), f64 tables and point values to 1.1e-15 (N = 2, 4, 6, both families). The
//! standard family matches PyWavelets to 2.2e-16 for N = 2 … 32. Numbers in `docs/coiflet.md`.
//!
//! # Examples
//! ```
//! use fracosc_coiflet::{CoifletFilter, Family, Precision, SamplingQuadrature};
//! let filter = CoifletFilter::new(6, Family::Paper, Precision::from_digits(30)?)?;
//! assert_eq!(filter.m1(), 7);
//! let q = SamplingQuadrature::new(&filter, 8)?;
//! let v = q.integrate(1.0, |tau| tau.cos())?; // the sampler is also called at τ < 0
//! assert!((v - 1f64.sin()).abs() < 1e-14);
//! # Ok::<(), fracosc_coiflet::Error>(())
//! ```

// Index loops mirror the formulas (a_{2i−k}, tab[(m − k·2^(l−1))·stride]) more clearly than
// iterator chains.
#![allow(clippy::needless_range_loop)]

mod error;
mod filter;
mod linalg;
mod moments;
mod paper;
mod precision;
mod quadrature;
mod scaling;

pub use error::{Error, Result};
pub use filter::{CoifletFilter, FILTER_WORK_BUDGET, Family, MAX_STANDARD_N, NewtonInfo};
pub use moments::{
    FilterChecks, check_filter, filter_moments_about, orthonormality_defects, scaling_moments,
    scaling_moments_about, sum_defect, wavelet_moments,
};
pub use paper::{paper_table1_header_m1, paper_table1_printed};
pub use precision::Precision;
pub use quadrature::{MAX_RULE_NODES, MAX_SCALE, QuadratureRule, SamplingQuadrature};
pub use scaling::{
    DyadicTable, MAX_LEVEL, MAX_TABLE_BYTES_MP, MAX_TABLE_POINTS_F64, MAX_TABLE_POINTS_MP,
    ScalingFunction, ScalingFunctionMp,
};
