//! Frequency domain: the matrix receptance `H(iω) = (K − ω² M + (iω)^α C)⁻¹`.

use crate::linalg::Lu;
use crate::{Error, System};
use faer::{Mat, c64};
use num_complex::Complex64;

/// `H(iω) = (K − ω² M + (iω)^α C)⁻¹` (one complex LU per `ω`), rows of complex entries.
/// `(iω)^α = ω^α e^{iαπ/2}` on the principal branch.
///
/// # Errors
/// [`Error::Time`] is not used; [`Error::NotConverged`] when the matrix is singular at
/// `ω` (an undamped resonance), naming `ω`. `ω` must be finite and `≥ 0`
/// ([`Error::MethodNotApplicable`] otherwise).
///
/// # Accuracy
/// Backward stable (partial-pivoting LU): about `κ(K − ω²M + (iω)^α C)·eps` relative.
///
/// # Examples
/// ```
/// use fracosc_mdof::{System, receptance};
/// let s = System::new(1.0, &[vec![1.0]], &[vec![0.5]], &[vec![4.0]])?;
/// let h = receptance(&s, 2.0)?;
/// // 1/(4 − 4 + 0.5·2i) = −i
/// assert!((h[0][0].im + 1.0).abs() < 1e-15 && h[0][0].re.abs() < 1e-15);
/// # Ok::<(), fracosc_mdof::Error>(())
/// ```
pub fn receptance(system: &System, omega: f64) -> Result<Vec<Vec<Complex64>>, Error> {
    if !(omega.is_finite() && omega >= 0.0) {
        return Err(Error::MethodNotApplicable {
            method: "receptance",
            reason: format!("omega = {omega} must be finite and >= 0"),
        });
    }
    let n = system.n();
    let a = system.alpha();
    // ω^α e^{iαπ/2}, with cos/sin of απ/2 reduced so that α = 1 gives exactly i
    let (s, c) = if a == 1.0 {
        (1.0, 0.0)
    } else {
        (a * std::f64::consts::FRAC_PI_2).sin_cos()
    };
    let wa = if omega == 0.0 { 0.0 } else { omega.powf(a) };
    let ia = Complex64::new(wa * c, wa * s);
    let p = Mat::from_fn(n, n, |i, j| {
        c64::new(system.k()[(i, j)] - omega * omega * system.m()[(i, j)], 0.0)
            + ia * system.c()[(i, j)]
    });
    let lu = Lu::new(&p);
    let inv = lu.solve(&Mat::from_fn(n, n, |i, j| {
        c64::new(if i == j { 1.0 } else { 0.0 }, 0.0)
    }));
    let rows: Vec<Vec<Complex64>> = (0..n)
        .map(|i| (0..n).map(|j| inv[(i, j)]).collect())
        .collect();
    if lu.pivot_ratio == 0.0
        || rows
            .iter()
            .flatten()
            .any(|z| !(z.re.is_finite() && z.im.is_finite()))
    {
        return Err(Error::NotConverged {
            what: "the receptance",
            detail: format!("K - omega^2 M + (i omega)^alpha C is singular at omega = {omega}"),
        });
    }
    Ok(rows)
}
