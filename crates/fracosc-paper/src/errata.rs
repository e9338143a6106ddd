//! Evidence for the paper's errata, computed by fracosc: each function recomputes one
//! printed claim next to its correction so that `docs/errata.md` states measured numbers.

use crate::Error;
use fracosc::{
    CoifletFamily, Derivative, Forcing as Force, InitialConditions, Method, Oscillator,
    Parallelism, WaveletOptions, solve,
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
/// [`Error::Fracosc`] if a hypergeometric term fails; [`Error::NotConverged`] if the double series
/// does not settle within 400 × 400 terms.
///
/// # Examples
/// ```
/// use fracosc_paper::errata::{eq29_y, Gamma2};
/// let a = std::f64::consts::FRAC_PI_4;
/// let right = eq29_y(1.0, 20.0, 400.0, a, -6.0, 0.5, Gamma2::Corrected)?;
/// let wrong = eq29_y(1.0, 20.0, 400.0, a, -6.0, 0.5, Gamma2::Printed)?;
/// assert!((right - 2.0439443087960968e-4).abs() < 1e-15);
/// assert!(wrong < 0.0);
/// # Ok::<(), fracosc_paper::Error>(())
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
            let hyp = fracosc::special::mp::hyp_pfq(&one, &[gamma2], &z, 40)?.value;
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
    Err(Error::NotConverged(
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
/// let (err, ymax) = fracosc_paper::errata::wavelet_error(6)?;
/// assert!(err < 1e-6 && ymax > 2e-3);
/// # Ok::<(), fracosc_paper::Error>(())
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
/// let (rl, cap) = fracosc_paper::errata::rl_vs_caputo(0.1)?;
/// assert!((rl + 0.4511).abs() < 1e-4 && (cap + 0.0719).abs() < 1e-4);
/// # Ok::<(), fracosc_paper::Error>(())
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
/// assert!((fracosc_paper::errata::m1_of(&a) - 7.0).abs() < 1e-9);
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
/// let t = fracosc_paper::errata::f64_series_limit(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?;
/// assert!(t > 1.0 && t < 2.0);
/// # Ok::<(), fracosc_paper::Error>(())
/// ```
pub fn f64_series_limit(m: f64, c: f64, k: f64, alpha: f64) -> Result<f64, Error> {
    let g = fracosc::green::Green::new(fracosc::green::Oscillator::new(m, c, k, alpha)?)?;
    let s_plus = g.s_plus();
    let mut scale = 0.0f64;
    for i in 1..100_000 {
        let t = f64::from(i) * 0.01;
        scale = scale.max(g.eval(t, fracosc::green::Kernel::G)?.abs());
        if std::f64::consts::LOG10_E * s_plus * t - scale.log10() >= 16.0 {
            return Ok(t);
        }
    }
    Ok(f64::INFINITY)
}

/// The largest error of the paper's Coiflet quadrature on Fig. 4's curves (401 points of
/// [0, 2]), relative to max|y| of the accurate solution, for each scale of
/// [`FIG4_SCALES`](crate::figures::FIG4_SCALES): `(j, error)`.
///
/// # Errors
/// Solver errors.
///
/// # Examples
/// ```
/// let e = fracosc_paper::errata::fig4_wavelet_errors()?;
/// assert_eq!(e[0].0, 5);
/// assert!(e[0].1 > 0.2 && e[0].1 < 0.3); // j = 5: 25 % of max|y|
/// assert!(e[2].1 < 1e-4); // j = 8
/// # Ok::<(), fracosc_paper::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Fig. 4.
pub fn fig4_wavelet_errors() -> Result<Vec<(u32, f64)>, Error> {
    let fig = crate::figures::figure4()?;
    let curves = &fig.panels[1].curves;
    let accurate = &curves[0].values;
    Ok(crate::figures::FIG4_SCALES
        .into_iter()
        .zip(&curves[1..])
        .map(|(j, c)| (j, crate::figures::max_rel_error(&c.values, accurate)))
        .collect())
}

/// The parts of Fig. 4's force by frequency: `sin^9 x = (126 sin x − 84 sin 3x + 36 sin 5x
/// − 9 sin 7x + sin 9x)/256` with `x = 10πt`, times the envelope `2^−t ln(t² + 7/10)`:
/// `(name, formula)` for the 5 Hz part, the 15 Hz part and the 25–45 Hz parts together.
pub const FIG4_FORCE_PARTS: [(&str, &str); 3] = [
    ("5 Hz", "2^(-t)*ln(t^2+7/10)*(126/256)*sin(10*pi*t)"),
    ("15 Hz", "2^(-t)*ln(t^2+7/10)*(-84/256)*sin(30*pi*t)"),
    (
        "25-45 Hz",
        "2^(-t)*ln(t^2+7/10)*(36*sin(50*pi*t)-9*sin(70*pi*t)+sin(90*pi*t))/256",
    ),
];

/// Why Fig. 4's j = 5 curve is wrong: the error of the Coiflet quadrature at j = 5 for each
/// part of the force in [`FIG4_FORCE_PARTS`] solved alone, relative to max|y| of the whole
/// response (401 points of [0, 2]): `(name, error)`. The parts above the sampling's Nyquist
/// frequency (2^5/2 = 16 Hz) are aliased.
///
/// # Errors
/// Solver errors.
///
/// # Examples
/// ```
/// let parts = fracosc_paper::errata::fig4_j5_error_by_part()?;
/// assert_eq!(parts[0].0, "5 Hz");
/// assert!(parts[0].1 < 0.02); // resolved: about 1 %
/// assert!(parts[2].1 > 0.2); // aliased: about 33 %
/// # Ok::<(), fracosc_paper::Error>(())
/// ```
pub fn fig4_j5_error_by_part() -> Result<Vec<(&'static str, f64)>, Error> {
    let t: Vec<f64> = (0..401).map(|i| f64::from(i) / 200.0).collect();
    let osc = Oscillator::new(1.0, 40.0, 100.0, std::f64::consts::FRAC_PI_4)?;
    let rest = InitialConditions::rest();
    let quadrature = Method::Quadrature(fracosc::QuadratureOptions::new(1e-13)?);
    let accurate = |force: &Force| -> Result<Vec<f64>, Error> {
        Ok(solve(&osc, &rest, force, &quadrature, &t, Parallelism::Rayon)?.y)
    };
    let whole = accurate(&Force::formula("2^(-t)*ln(t^2+7/10)*sin(10*pi*t)^9")?)?;
    let scale = whole.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let mut out = Vec::new();
    for (name, text) in FIG4_FORCE_PARTS {
        let force = Force::formula(text)?;
        let accurate = accurate(&force)?;
        let w = solve(
            &osc,
            &rest,
            &force,
            &Method::Wavelet(WaveletOptions::new(6, CoifletFamily::Paper, 5)?),
            &t,
            Parallelism::Rayon,
        )?;
        let err = accurate
            .iter()
            .zip(&w.y)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        out.push((name, err / scale));
    }
    Ok(out)
}
