//! What the response paths add to fracosc-green's exponential-sum kernel
//! ([`fracosc_green::ExpSum`]: the pole pair plus the trapezoid-in-`ln r` cut modes, built by
//! fracosc-green from its own zero and cut rule): the integrals of one exponential against
//! another (`ψ_j`, [`exp_conv`]) that make every convolution of `G` with an exponential input
//! exact mode by mode, and the single place a restriction of the supported oscillators goes.

use crate::error::Error;
pub use fracosc_green::Oscillator;
pub(crate) use fracosc_green::expsum::{
    Deriv, ExpSum, Shape, critical_snap, exprel, exprel_real, shape_of,
};
use num_complex::Complex64;

/// The oscillators the response paths cover: every oscillator fracosc-green accepts
/// (`m > 0`, `c, k ≥ 0`, `0 < α < 2`). Kept as the single place a future restriction goes.
///
/// # Errors
/// None today; the signature keeps [`Error::Parameter`] for the callers.
pub(crate) fn supported(_m: f64, _c: f64, _k: f64, _alpha: f64) -> Result<(), Error> {
    Ok(())
}

/// `ψ_j(x) = ∫_0^1 v^j e^{xv} dv` for `j = 0, 1, 2` (real), accurate near `x = 0`.
pub(crate) fn psi012(x: f64) -> (f64, f64, f64) {
    if x.abs() < 0.5 {
        // Σ x^n/(n! (n + j + 1))
        let (mut p0, mut p1, mut p2) = (0.0, 0.0, 0.0);
        let mut term = 1.0;
        for n in 0..24 {
            let nf = n as f64;
            p0 += term / (nf + 1.0);
            p1 += term / (nf + 2.0);
            p2 += term / (nf + 3.0);
            term *= x / (nf + 1.0);
        }
        (p0, p1, p2)
    } else {
        let e = x.exp();
        let p0 = x.exp_m1() / x;
        let p1 = (e - p0) / x;
        let p2 = (e - 2.0 * p1) / x;
        (p0, p1, p2)
    }
}

/// `ψ₁(z) = ∫_0^1 v e^{zv} dv` (complex), accurate near `z = 0`.
pub(crate) fn psi1_complex(z: Complex64) -> Complex64 {
    if z.norm() < 1.0 {
        let mut term = Complex64::new(1.0, 0.0);
        let mut sum = Complex64::new(0.0, 0.0);
        for n in 0..40 {
            let nf = n as f64;
            let v = term / (nf + 2.0);
            sum += v;
            if v.norm() < 1e-18 * sum.norm() {
                break;
            }
            term *= z / (nf + 1.0);
        }
        sum
    } else {
        (z.exp() * (z - 1.0) + 1.0) / (z * z)
    }
}

/// `∫_0^t e^{μ τ} e^{λ (t − τ)} dτ = (e^{μ t} − e^{λ t})/(μ − λ)`, stable for `μ ≈ λ`.
pub(crate) fn exp_conv(mu: Complex64, lambda: Complex64, t: f64) -> Complex64 {
    let z = (mu - lambda) * t;
    if z.norm() <= 1.0 {
        (lambda * t).exp() * exprel(z) * t
    } else {
        ((mu * t).exp() - (lambda * t).exp()) / (mu - lambda)
    }
}
