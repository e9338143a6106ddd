//! Evidence for the paper's errata, computed by fracosc: each function recomputes one
//! printed claim next to its correction so that `docs/errata.md` states measured numbers.

use crate::Error;
use fracosc_response::{
    CoifletFamily, Derivative, Force, InitialConditions, Method, Oscillator, Parallelism,
    WaveletOptions, solve,
};
use rug::Float;
use rug::ops::Pow;

/// Which γ2 to use in Eq. 29.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Gamma2 {
    /// As printed: `γ2 = 2 + 2n + (2−α)j`.
    Printed,
    /// Corrected: `γ2 = 3 + 2n + (2−α)j`.
    Corrected,
}

/// y(t) of Eq. 29 for `f = e^{v t}` with the given γ2, summed in arbitrary precision:
///
/// `y = Σ_{n,j} (−1)^{n+j} (n+j)!/(n! j!) k^n c^j/m^{n+j+1} · t^{e+2}/Γ(e+3) · 1F1(1; γ2; v t)`,
/// `e = 2n + (2−α)j`.
///
/// # Errors
/// [`Error::Special`] if a hypergeometric term fails; [`Error::Accuracy`] if the double series
/// does not settle within 400 × 400 terms.
///
/// # Examples
/// ```
/// use fracosc::errata::{eq29_y, Gamma2};
/// let a = std::f64::consts::FRAC_PI_4;
/// let right = eq29_y(1.0, 20.0, 400.0, a, -6.0, 0.5, Gamma2::Corrected)?;
/// let wrong = eq29_y(1.0, 20.0, 400.0, a, -6.0, 0.5, Gamma2::Printed)?;
/// assert!((right - 2.0439443087960968e-4).abs() < 1e-15);
/// assert!(wrong < 0.0);
/// # Ok::<(), fracosc::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Eq. 25 and 29.
pub fn eq29_y(
    m: f64,
    c: f64,
    k: f64,
    alpha: f64,
    v: f64,
    t: f64,
    g2: Gamma2,
) -> Result<f64, Error> {
    const PREC: u32 = 256;
    let f = |x: f64| Float::with_val(PREC, x);
    let (mf, cf, kf, af, tf) = (f(m), f(c), f(k), f(alpha), f(t));
    let z = f(v * t);
    let one = [f(1.0)];
    let mut total = f(0.0);
    let mut binom_row = f(1.0); // (n+j)!/(n! j!) at n = 0
    let mut peak = 0.0f64;
    for j in 0..400u32 {
        let mut binom = binom_row.clone();
        let mut row_max = 0.0f64;
        for n in 0..400u32 {
            let e = Float::with_val(PREC, 2 * n) + Float::with_val(PREC, 2.0 - &af) * j;
            let gamma2 = match g2 {
                Gamma2::Printed => Float::with_val(PREC, &e + 2u32),
                Gamma2::Corrected => Float::with_val(PREC, &e + 3u32),
            };
            let hyp = fracosc_special::mp::hyp_pfq(&one, &[gamma2], &z, 40)?.value;
            let mut term = Float::with_val(PREC, &binom * Float::with_val(PREC, (&kf).pow(n)));
            term *= Float::with_val(PREC, (&cf).pow(j));
            term /= Float::with_val(PREC, (&mf).pow(n + j + 1));
            term *= Float::with_val(PREC, (&tf).pow(Float::with_val(PREC, &e + 2u32)));
            term /= Float::with_val(PREC, &e + 3u32).gamma();
            term *= hyp;
            if (n + j) % 2 == 1 {
                term = -term;
            }
            let mag = term.to_f64().abs();
            row_max = row_max.max(mag);
            peak = peak.max(mag);
            total += term;
            if n > 4 && mag < 1e-40 * peak {
                break;
            }
            // (n+1+j)!/((n+1)! j!) = binom · (n+1+j)/(n+1)
            binom *= n + 1 + j;
            binom /= n + 1;
        }
        if j > 4 && row_max < 1e-40 * peak {
            return Ok(total.to_f64());
        }
        binom_row *= j + 1; // (j+1)!/(0! (j+1)!) stays 1; kept for clarity
        binom_row /= j + 1;
    }
    Err(Error::Accuracy(
        "eq. 29 double series did not settle within 400 x 400 terms".into(),
    ))
}

/// Maximum error of the paper's Coiflet quadrature (Table 1, N = 6) at scale `j` on Fig. 2's
/// case (k = 400, c = 20, α = π/4, f = e^{−6t}) over 201 points of [0, 2], against the closed
/// form, and max|y|.
///
/// # Errors
/// Solver errors.
///
/// # Examples
/// ```
/// let (err, ymax) = fracosc::errata::wavelet_error(6)?;
/// assert!(err < 1e-6 && ymax > 2e-3);
/// # Ok::<(), fracosc::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Fig. 2 and Eq. a6 (corrected).
pub fn wavelet_error(j: u32) -> Result<(f64, f64), Error> {
    let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?;
    let force = Force::exp(std::f64::consts::E, -6.0, 0.0)?;
    let t: Vec<f64> = (0..201).map(|i| f64::from(i) / 100.0).collect();
    let rest = InitialConditions::rest();
    let exact = solve(
        &osc,
        &rest,
        &force,
        &Method::ClosedForm,
        &t,
        Parallelism::Sequential,
    )?;
    let opts = WaveletOptions::new(6, CoifletFamily::Paper, j)?;
    let w = solve(
        &osc,
        &rest,
        &force,
        &Method::Wavelet(opts),
        &t,
        Parallelism::Sequential,
    )?;
    let err = exact
        .y
        .iter()
        .zip(&w.y)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    let ymax = exact.y.iter().map(|v| v.abs()).fold(0.0, f64::max);
    Ok((err, ymax))
}

/// Free response from `y0 = 1`, `y1 = 0`, `f = 0` (k = 400, c = 20, α = π/4) at `t` under
/// the Riemann–Liouville and the Caputo convention: `(y_RL, y_Caputo)`.
///
/// # Errors
/// Solver errors.
///
/// # Examples
/// ```
/// let (rl, cap) = fracosc::errata::rl_vs_caputo(0.1)?;
/// assert!((rl + 0.4511).abs() < 1e-4 && (cap + 0.0719).abs() < 1e-4);
/// # Ok::<(), fracosc::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Eq. 4–6.
pub fn rl_vs_caputo(t: f64) -> Result<(f64, f64), Error> {
    let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?;
    let mut out = [0.0; 2];
    for (slot, d) in out
        .iter_mut()
        .zip([Derivative::RiemannLiouville, Derivative::Caputo])
    {
        let ic = InitialConditions::new(1.0, 0.0, d)?;
        let r = solve(
            &osc,
            &ic,
            &Force::none(),
            &Method::Auto,
            &[t],
            Parallelism::Sequential,
        )?;
        *slot = r.y[0];
    }
    Ok((out[0], out[1]))
}

/// `M1 = ½ Σ k a_k` of a filter given by its coefficients (as printed, in order).
///
/// # Examples
/// ```
/// let col = fracosc::coiflet::paper_table1_printed(4).expect("printed column");
/// let a: Vec<f64> = col.iter().map(|s| s.parse().expect("number")).collect();
/// assert!((fracosc::errata::m1_of(&a) - 7.0).abs() < 1e-9);
/// ```
pub fn m1_of(a: &[f64]) -> f64 {
    0.5 * a.iter().enumerate().map(|(k, v)| k as f64 * v).sum::<f64>()
}

/// Time at which summing the double series (Eq. 17) in f64 has lost all 16 digits relative
/// to the scale of G: the smallest t (step 0.01) with `0.4343 s₊ t − log10 max_{[0,t]}|G| ≥ 16`,
/// where `s₊` (the positive root of `m s² = c s^α + k`) is the exact growth rate of the sum of
/// the absolute values of the terms, and G is evaluated accurately.
///
/// # Errors
/// Green's-function errors.
///
/// # Examples
/// ```
/// let t = fracosc::errata::f64_series_limit(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?;
/// assert!(t > 1.0 && t < 2.0);
/// # Ok::<(), fracosc::Error>(())
/// ```
pub fn f64_series_limit(m: f64, c: f64, k: f64, alpha: f64) -> Result<f64, Error> {
    let g = fracosc_green::Green::new(fracosc_green::Oscillator::new(m, c, k, alpha)?)?;
    let s_plus = g.s_plus();
    let mut scale = 0.0f64;
    for i in 1..100_000 {
        let t = f64::from(i) * 0.01;
        scale = scale.max(g.eval(t, fracosc_green::Kernel::G)?.abs());
        if std::f64::consts::LOG10_E * s_plus * t - scale.log10() >= 16.0 {
            return Ok(t);
        }
    }
    Ok(f64::INFINITY)
}
