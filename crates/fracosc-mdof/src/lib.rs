//! Multi-degree-of-freedom fractional oscillators `M ÿ + C D^α y + K y = F(t)`, `0 < α < 2`:
//! undamped modes, the modal (proportional) solution, the matrix Green's function by poles
//! and branch cut (any damping), and the matrix receptance.
//!
//! - [`System`]: M symmetric positive definite, C and K symmetric positive semidefinite
//!   (checked: square, symmetric to [`SYMMETRY_RTOL`], Cholesky of M, eigenvalues of C, K).
//! - [`Model`]: the system with `y(0)`, `ẏ(0)`, the derivative convention and one force per
//!   degree of freedom, read from the JSON model file ([`Model::from_json`]).
//! - [`Modes`]: `K φ = ω² M φ` by faer (Cholesky, symmetric eigensolver), `ΦᵀMΦ = I`,
//!   modal damping `ΦᵀCΦ` and the proportionality test ([`PROPORTIONAL_RTOL`]).
//! - [`MatrixGreen`]: `G(t) = L⁻¹[P(s)⁻¹]`, `P(s) = M s² + C s^α + K`, as
//!   `Σ_p 2 Re[R_p e^{s_p t}] + (1/π) ∫_0^∞ e^{−rt} Im[P(r e^{−iπ})⁻¹] dr`: the zeros of
//!   `det P` on the principal sheet certified by the argument principle, rank-one residues
//!   `R_p = u uᵀ / (uᵀ P'(s_p) u)`, the cut by a trapezoidal rule in `ln r` with one complex
//!   LU per node.
//! - [`stationary_covariance`]: `E[y yᵀ]`, `E[ẏ ẏᵀ]` under white noise, from `G`'s
//!   exponential sum in closed form.
//! - [`solve`]: responses by either route ([`MdofMethod`]); on the matrix route exponential
//!   and harmonic forces in closed form, formula and sampled forces by exact stepping of the
//!   Duhamel integral over `G`'s exponentials ([`fracosc_response::step_duhamel`]);
//!   [`receptance`]: `H(iω)`.
//! - [`mp`]: the matrix Green's function and free vibration to `D` digits (rug) for
//!   `n ≤ 10`, verified by a second evaluation at higher precision.
//!
//! # Accuracy
//! Matrix route against mpmath (tests/data/, Talbot at 45 and 60 digits): ≤ 1.7e-15 of
//! max|y| and ≤ 1.2e-15 of max|G| on 2- and 3-DOF non-proportional systems (α = 0.5, 0.6,
//! 1.5 and 1; allowance 1e-12); modal and matrix routes agree to ≤ 1e-12 of max|y| on
//! proportional systems; formula forces on the matrix route (stepped) within 2.0e-15 of
//! max|y| of mpmath and within 4.9e-15 of the closed forms of the same loads; n = 1 is fracosc-response's solver.
//! [`mp`] to D digits: within 4.8e-24 of max|G| and 1.7e-24 of max|y| of the same mpmath
//! references at D = 20 (their own accuracy, ~25 digits), each result confirmed by a second
//! evaluation at 10 more working digits. The error estimates of
//! [`MdofResponse`] bound the measured errors on the reference systems.
//!
//! # Examples
//! ```
//! use fracosc_mdof::{Model, MdofMethod, Modes, solve};
//! use fracosc_response::Parallelism;
//! let model = Model::from_json(r#"{"alpha": 0.5,
//!     "M": [[1, 0], [0, 1]], "C": [[0.4, 0], [0, 0]], "K": [[2, -1], [-1, 1]],
//!     "force": [null, {"harmonic": ["sin", 1.5, 1]}]}"#, &|_| unreachable!())?;
//! assert!(!Modes::new(model.system())?.proportional());
//! let r = solve(&model, MdofMethod::Auto, &[1.0, 2.0], Parallelism::Sequential)?;
//! assert_eq!(r.method, MdofMethod::Matrix);
//! assert!(r.y_error[1][1] < 1e-12);
//! # Ok::<(), fracosc_mdof::Error>(())
//! ```
//!
//! # References
//! Hong, Kim & Wang (2006) for the single oscillator; docs/theory.md ("Several degrees of
//! freedom") for the matrix form.

// index loops over matrix entries read as the formulas they implement
#![allow(clippy::needless_range_loop)]

mod error;
mod frf;
mod linalg;
mod matrix;
mod model;
mod modes;
pub mod mp;
mod random;
mod sdof;
mod solve;
mod system;
mod zeros;

pub use error::Error;
pub use frf::receptance;
pub use matrix::{CUT_RTOL, MAX_CUT_NODES, MAX_MATRIX_DOF, MatrixGreen, MatrixKernel};
pub use model::{CsvLoader, ForceSpec, Model};
pub use modes::{Modes, PROPORTIONAL_RTOL};
pub use random::{Covariance, stationary_covariance};
pub use solve::{MdofMethod, MdofResponse, solve};
pub use system::{MAX_DOF, SEMIDEFINITE_RTOL, SYMMETRY_RTOL, System};
pub use zeros::principal_zero_count;
