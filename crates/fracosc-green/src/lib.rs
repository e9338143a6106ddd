//! Green's function `G = L⁻¹[1/(m s² + c s^α + k)]` of the fractional oscillator and its first
//! two derivatives: the paper's double series in arbitrary precision and the poles + branch-cut
//! representation in f64 and arbitrary precision.
//!
//! Five kernels `L⁻¹[s^d / P(s)]`, `P(s) = m s² + c s^α + k` ([`Kernel`]): `∫_0^t G` (d = −1),
//! `G` (0), `G'` (1), `G''` (2, without the δ term) and the Caputo kernel `H` (d = α − 1).
//! Two exact representations are used:
//!
//! - the double series (Eqs. 17–19)
//!   `Σ_{n,j} (−1)^{n+j} C(n+j,j) kⁿ c^j / m^{n+j+1} · t^{β−1}/Γ(β)`, `β = 2n + (2−α)j + 2 − d`,
//!   which cancels about `0.4343 s₊ t` digits (`m s₊² = c s₊^α + k`);
//! - residues at the one pair of principal-sheet zeros `s₁, s̄₁` of `P` plus the cut integral
//!   `2 Re[s₁^d e^{s₁t}/P'(s₁)] + ∫_0^∞ e^{−rt} W_d(r) dr` (+ `1/k` for `∫G`, `1/c` for `H` when
//!   `k = 0`), with `W_0 = c r^α sin(απ) / (π |m r² + c r^α e^{iαπ} + k|²)`.
//!
//! The family is `0 < α < 2` ([`Oscillator`]): for `1 < α < 2` the pair of zeros lies in the
//! left half-plane and the cut density is negative (for `k = 0` the zero leaves the sheet and
//! only the cut remains); `α = 1` is the classical damped oscillator in closed form (no cut);
//! `c = 0` the undamped oscillator and `c = k = 0` the free mass `G = t/m`.
//!
//! [`Green`] is the f64 evaluator (series for `t < 1/s₊`, poles + cut beyond, closed forms for
//! `c = 0`, the arbitrary-precision path where f64 cannot meet its contract); [`mp::eval`] gives any number of digits with either representation and an error
//! estimate. docs/green.md has the derivations and the measured accuracy and speed.
//!
//! # Accuracy
//! f64 contract: for every accepted parameter set and t ≤ 50 (checked to t = 1000),
//! `|error| ≤ 1e-14 · max(|G(t)|, max|G|/100)` or a typed error (seeded differential tests
//! against the arbitrary-precision path over the whole domain; docs/green.md). Paper's case:
//! ≤ 6e-16·max|G| while G oscillates, ≤ 2e-15 relative in the tail (against
//! `tests/reference/green.json`). Arbitrary precision: the requested digits (the series by a
//! rounding bound, poles + cut by two step sizes and, after cancellation, two precisions), or
//! an error; requests beyond [`mp::WORK_BUDGET`] are refused before computing.
//!
//! ```
//! use fracosc_green::{Green, Kernel, Oscillator};
//! let g = Green::new(Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?)?;
//! assert!((g.eval(0.5, Kernel::G)? + 3.356663747061116638681166661803651833404e-3).abs() < 1e-17);
//! # Ok::<(), fracosc_green::Error>(())
//! ```
//!
//! # References
//! Hong, Kim & Wang (2006), Eqs. (10), (16)–(20); the errata in the project's docs.

mod cut;
mod damped;
mod error;
pub mod expsum;
mod green;
pub mod mp;
mod params;
mod pole;
mod roots;
mod series;

pub use cut::CutDensity;
pub use error::Error;
pub use expsum::ExpSum;
pub use green::Green;
pub use params::{Kernel, Oscillator, Parallelism};
pub use roots::{principal_zero_count, principal_zeros, s_plus};
