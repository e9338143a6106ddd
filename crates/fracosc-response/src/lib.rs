//! Responses `y(t)`, `ẏ(t)` of the fractional oscillator to initial conditions and forcing:
//! closed forms, Duhamel quadrature, the paper's Coiflet method and fast convolution.
//!
//! For `m y'' + c D^α y + k y = f(t)`, `y(0) = y0`, `ẏ(0) = y1`, `0 < α < 2`, `c, k ≥ 0` (every
//! oscillator fracosc-green accepts; `k = 0` with `α > 1` by the quadrature only):
//!
//! - Riemann–Liouville (the paper's Eq. 5, default): `y = m y0 G' + m y1 G + G∗f`,
//!   `ẏ = m y0 G'' + m y1 G' + G'∗f`;
//! - Caputo (adds `c y0 s^{α−1}` to the transformed right side):
//!   `y = y0 (1 − k ∫_0^t G) + m y1 G + G∗f`, `ẏ = −k y0 G + m y1 G' + G'∗f`; for `1 < α < 2`
//!   also `c y1 s^{α−2}`: `m y1 G` becomes `y1 (t − k ∫∫G) = m y1 G + c y1 ∫H`;
//!
//! with `G = L⁻¹[1/(m s² + c s^α + k)]`. `G` is represented as its complex pole pair plus the
//! branch-cut integral discretised by the trapezoidal rule in `ln r`: a sum of about 150–300
//! exponentials accurate to ~1e-16 of `max|G|` uniformly on `[0, max t]`; the over-damped
//! `α = 1` by its two real modes, the critical `α = 1` and the free mass by the exact double
//! mode `t e^{−γt}/m`, and `k = 0` with `α > 1` (no exponential sum) by fracosc-green's `G`. The methods
//! ([`Method`]):
//!
//! | method | forces | accuracy (Fig. 2 case, relative to max abs y) |
//! |---|---|---|
//! | closed form (f64, [`solve`]) | none, `h^{vt+θ}`, `A sin ωt`, `A cos ωt` | ~1e-15 |
//! | closed form (rug, [`solve_mp`]) | the same | any number of digits |
//! | quadrature | formulas | ~1e-15 (graded adaptive Gauss–Legendre) |
//! | convolution | samples, formulas | O(h²), exact weights, O(N) per mode |
//! | wavelet | formulas | O(h^{4−α}) (the paper's method, corrected) |
//!
//! [`solve_outputs`] adds the acceleration `ÿ` (from the same representation:
//! `G'∗f' + (f(0) − k y0) G' + m y1 G''`), the damper force `c D^α y = f − m ÿ − k y`, the
//! spring force `k y` and the dissipated energy `∫_0^t c D^α y ẏ dτ`, each with an error
//! estimate.
//!
//! # Examples
//! ```
//! use fracosc_response::*;
//! let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?;
//! let ic = InitialConditions::new(1.0, 0.0, Derivative::Caputo)?;
//! let f = Force::formula("exp(-6*t)")?;
//! let r = solve(&osc, &ic, &f, &Method::Auto, &[0.1, 2.0], Parallelism::Sequential)?;
//! assert_eq!(r.method.name(), "quadrature");
//! assert!(r.y_error.iter().all(|e| *e < 1e-12));
//! # Ok::<(), fracosc_response::Error>(())
//! ```
//!
//! # References
//! D.-P. Hong, Y.-M. Kim, J.-Z. Wang (2006), KSME Int. J. 20(8); corrections in
//! `docs/response.md`.

mod convolution;
mod error;
mod force;
mod gauss;
mod kernel;
mod mp;
mod mp_series;
mod options;
mod outputs;
mod quadrature;
mod solve;
mod stepping;
mod wavelet;

pub use error::Error;
pub use force::{Force, ForceKind, Formula, HarmonicKind, Samples};
pub use fracosc_green::{Kernel, Oscillator};
pub use mp::{
    ForceMp, MAX_DIGITS, MAX_TERMS, MAX_WORK, MAX_WORKING_BITS, OscillatorMp, ResponseMp, solve_mp,
};
pub use options::{
    CoifletFamily, ConvolutionOptions, Derivative, InitialConditions, MAX_CONVOLUTION_STEPS,
    MIN_CONVOLUTION_STEPS, Method, MethodUsed, Parallelism, QuadratureGrid, QuadratureOptions,
    WaveletOptions,
};
pub use outputs::{MAX_ENERGY_PANELS, Output, Outputs, Series, solve_outputs};
pub use solve::{Response, solve};
pub use stepping::{ComponentForce, DuhamelSums, MAX_STEP_COMPONENTS, StepMode, step_duhamel};
