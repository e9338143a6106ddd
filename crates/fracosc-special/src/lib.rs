//! Mittag-Leffler family, gamma and generalized hypergeometric functions, in f64 and in
//! arbitrary precision (MPFR through `rug`).
//!
//! - `E_{α,β}(z) = Σ_k z^k / Γ(αk+β)` ([`ml`]), its derivatives ([`ml_deriv`]) and the
//!   Prabhakar function `E^γ_{α,β}(z) = Σ_k (γ)_k z^k / (k! Γ(αk+β))` ([`prabhakar`],
//!   [`prabhakar_deriv`]) for real α > 0, real β, γ > 0 and complex z;
//! - Γ ([`gamma`]), 1/Γ ([`rgamma`], zero at the poles), `pFq` ([`hyp_pfq`]);
//! - the same in arbitrary precision, to a requested number of correct digits, in [`mp`].
//!
//! The f64 path picks per point the power series (accepted only when its first-order
//! rounding-and-truncation bound is below 90·κ·ε·|E|), the asymptotic expansion (accepted
//! when its truncation, Stokes and rounding estimates are below the rounding level), the
//! parabolic-contour Laplace inversion in its certified region (γ = 1, j = 0, 0.2 ≤ α ≤ 2,
//! −1 ≤ β ≤ 3), and otherwise the arbitrary-precision path at 20 verified digits, rounded. Its
//! contract: |E − Et| ≤ 100·κ·ε·|Et| with κ = max(1, |zE'/E|) on every accepted input, or a
//! typed error (parameters outside the documented f64 domain, values outside the f64 range).
//! The arbitrary-precision path returns D correct digits or an error.
//!
//! ```
//! use num_complex::Complex64;
//! use fracosc_special::{ml, mp};
//! use rug::{Complex, Float};
//! let z = Complex64::new(-4.0, 0.0);
//! let f = ml(0.5, 1.0, z).expect("valid");
//! let a = Float::with_val(64, 0.5);
//! let b = Float::with_val(64, 1);
//! let hi = mp::ml(&a, &b, None, 0, &Complex::with_val(64, (-4, 0)), 30).expect("valid");
//! assert!((f - hi.to_complex64()).norm() < 1e-15);
//! ```

mod dd;
mod error;
mod gamma;
mod hyp;
mod memo;
mod ml;
pub mod mp;
mod precision;

pub use error::Error;
pub use gamma::{gamma, rgamma};
pub use hyp::hyp_pfq;
pub use ml::{
    ALPHA_MAX, ALPHA_SMALL, BETA_MAX, DERIV_MAX, GAMMA_MAX, Method, SMALL_ALPHA_Z_MAX,
    SMALL_ALPHA_Z_MIN, ml, ml_deriv, ml_with_method, prabhakar, prabhakar_deriv,
};
pub use precision::{MAX_DIGITS, MIN_DIGITS, Precision};
