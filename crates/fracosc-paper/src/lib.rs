//! fracosc-paper: the figures of Hong, Kim & Wang (2006) recomputed by fracosc, and the
//! evidence for the paper's errata.
//!
//! This is report code, kept out of the library facade: it builds on `fracosc` only and
//! returns data (curves on a time grid, numbers for `docs/errata.md`); the `fracosc figure`
//! command draws the figures and `cargo xtask tables` renders the errata page.
//!
//! - [`figures`]: the data of Figures 1–4 ([`figure`]), each with its parameters in the title
//!   and its methods and measured errors in the caption;
//! - [`errata`]: each printed claim recomputed beside its correction;
//! - [`mdof`]: a 3-storey shear building with a fractional damper at its base (free
//!   vibration and a sampled ground acceleration);
//! - [`bagley_torvik`]: the Bagley–Torvik figure (α = 3/2), computed where the solvers accept
//!   the order.
//!
//! # Examples
//! ```
//! // Fig. 2: the closed form beside the paper's Coiflet quadrature at j = 4 and 6.
//! let fig = fracosc_paper::figure(2)?;
//! assert_eq!(fig.name, "fig2");
//! assert_eq!(fig.t.len(), fracosc_paper::figures::GRID_POINTS);
//! let errors = &fig.panels[1];
//! assert_eq!(errors.scale, fracosc_paper::Scale::Log10);
//! // the j = 6 error stays below 1.3e-4 of max|y| (docs/errata.md)
//! let ymax = fig.panels[0].curves[0].values.iter().cloned().fold(0.0, f64::max);
//! let e6 = errors.curves[1].values.iter().cloned().fold(0.0, f64::max);
//! assert!(e6 < 1.3e-4 * ymax);
//! # Ok::<(), fracosc_paper::Error>(())
//! ```
//!
//! # References
//! D.-P. Hong, Y.-M. Kim, J.-Z. Wang, "A New Approach for the Analysis Solution of Dynamic
//! Systems Containing Fractional Derivative", KSME Int. J. 20 (2006).

pub mod bagley_torvik;
pub mod errata;
mod error;
pub mod figures;
pub mod frequency;
pub mod mdof;

pub use error::Error;
pub use figures::{Curve, CurveKind, Figure, Panel, Scale, figure};
