//! Frequency domain and random vibration of the fractional oscillator
//! `m y'' + c D^α y + k y = f(t)`, `0 < α < 2`.
//!
//! - [`Frf`]: the receptance `H(iω) = 1/(k − mω² + c ω^α e^{iαπ/2})` (re, im, |H|, unwrapped
//!   phase), its velocity `iωH` and acceleration `−ω²H` forms, the damper element
//!   `K*(ω) = k + c(iω)^α` (storage, loss, loss factor, `k_eq`, `c_eq`) and the steady state
//!   under `F sin ωt` / `F cos ωt`; [`mp`] gives the same to any number of digits.
//! - [`resonance`] / [`resonance_mp`]: the interior maximum of `|H|` (or `|iωH|`, `|ω²H|`)
//!   from the roots of the exact derivative (Descartes' rule for real exponents brackets
//!   every root), the half-power points and `ζ_eq`; `None` when there is no peak.
//! - [`stationary`]: `σ_y² = ∫|H|²S dω`, `σ_ẏ² = ∫ω²|H|²S dω`, spectral moments and the
//!   up-crossing rate for white noise, Kanai–Tajimi and tabulated [`Psd`]s;
//!   [`from_rest`]: `σ²(t)` from rest under white noise, from fracosc-green's `G` and `G'`;
//!   [`random_mp::stationary_mp`]: `σ_y²`, `σ_ẏ²` to any number of digits (tanh-sinh in rug).
//!
//! The derivations are in `docs/theory.md`, section "Frequency domain and random vibration".
//!
//! # Accuracy
//! `H` in f64 within 3 ulp of `|H|` (normwise; measured 2.2 over 40,000 random points against
//! the rug path), resonance values within 1 ulp (computed at 20 digits), stationary variances
//! ≤ 1e-13 relative (estimated; measured ≤ 6e-15 against mpmath, ≤ 1.2e-13 against the α = 1
//! closed form over ζ down to 1e-4), σ²(t) ≤ 1e-12 relative (measured 5e-16 against mpmath). The
//! arbitrary-precision paths verify their digits by two working precisions.
//!
//! # Examples
//! ```
//! use fracosc_frequency::{Frf, Oscillator, Psd, Response, resonance, stationary};
//! let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?;
//! let h = Frf::new(&osc).eval(20.0)?;
//! assert!(h.abs > 0.0 && h.phase < 0.0);
//! let r = resonance(&osc, Response::Displacement)?;
//! assert!(r.is_some());
//! let s = stationary(&osc, &Psd::white(1.0)?)?;
//! assert!(s.sigma2_y > 0.0);
//! # Ok::<(), fracosc_frequency::Error>(())
//! ```
//!
//! # References
//! Hong, Kim & Wang (2006); Crandall & Mark (1963); Kanai (1957), Tajimi (1960).

#![deny(missing_docs)]

mod error;
mod frf;
mod from_rest_mp;
pub mod mp;
mod psd;
mod quad;
mod random;
pub mod random_mp;
mod resonance;

pub use error::Error;
pub use fracosc_green::Oscillator;
pub use fracosc_green::mp::OscillatorMp;
pub use frf::{Element, Frf, Receptance, SteadyState};
pub use psd::{Psd, PsdKind};
pub use random::{FromRest, Stationary, from_rest, stationary};
pub use resonance::{Resonance, ResonanceMp, Response, resonance, resonance_mp};
