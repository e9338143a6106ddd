//! The Bagley–Torvik equation `y'' + D^{3/2} y + y = f(t)` (a rigid plate immersed in a
//! Newtonian fluid, α = 3/2), the standard test problem for fractional oscillators, under a
//! rectangular load `f = 8` for `t ≤ 1`, `0` after, on `[0, 30]`: y and its error estimate.
//!
//! The load is given as samples on a uniform grid with the jump at a sample (`t = 1`), and
//! solved by product integration against their piecewise-linear interpolant (the sampled /
//! convolution method), through the `fracosc` facade. Beside it, the response to the exact
//! rectangular load, `y = 8 (I(t) − I(t − 1)·[t > 1])` with `I = ∫_0^t G`, shows how far the
//! sampled load (a ramp from 8 to 0 over one sample step) moves the result: by 0.5 % of
//! max|y|.

use crate::Error;
use crate::figures::{Curve, CurveKind, Figure, Panel, Scale};
use fracosc::{
    ConvolutionOptions, Forcing, InitialConditions, Kernel, Method, Oscillator, Parallelism,
    Samples, solve,
};

/// The order of the Bagley–Torvik derivative.
pub const ALPHA: f64 = 1.5;
/// End of the time range.
pub const T_END: f64 = 30.0;
/// Samples of the load per unit time (the jump at t = 1 falls on a sample).
pub const SAMPLES_PER_UNIT: u32 = 100;
/// Points of the output grid on [0, 30].
pub const GRID_POINTS: usize = 601;

/// The load `8·(t ≤ 1)` sampled every `1/SAMPLES_PER_UNIT` on `[0, 30]`.
///
/// # Errors
/// From [`Samples::new`] (not expected: the grid is valid by construction).
///
/// # Examples
/// ```
/// let s = fracosc_paper::bagley_torvik::load()?;
/// assert_eq!(s.len(), 3001);
/// assert_eq!((s.values()[100], s.values()[101]), (8.0, 0.0)); // t = 1 and t = 1.01
/// # Ok::<(), fracosc_paper::Error>(())
/// ```
pub fn load() -> Result<Samples, Error> {
    let per = SAMPLES_PER_UNIT;
    let n = per * T_END as u32;
    let t: Vec<f64> = (0..=n).map(|i| f64::from(i) / f64::from(per)).collect();
    let f: Vec<f64> = (0..=n).map(|i| if i <= per { 8.0 } else { 0.0 }).collect();
    Ok(Samples::new(t, f)?)
}

/// The Bagley–Torvik figure: `y'' + D^{3/2} y + y = 8·(t ≤ 1)` (m = c = k = 1, at rest) on
/// [0, 30]: (a) the load, (b) y from the sampled load and y for the exact rectangular load
/// (from `∫G`), (c) on a log scale the solver's error estimate of y and the difference of the
/// two curves.
///
/// # Errors
/// The solver's typed error, [`Error::Fracosc`] (not expected: the parameters are fixed and
/// inside every solver's range).
///
/// # Examples
/// ```
/// let fig = fracosc_paper::bagley_torvik::figure()?;
/// assert_eq!(fig.panels.len(), 3);
/// # Ok::<(), fracosc_paper::Error>(())
/// ```
pub fn figure() -> Result<Figure, Error> {
    let osc = Oscillator::new(1.0, 1.0, 1.0, ALPHA)?;
    let samples = load()?;
    let force = Forcing::sampled(samples);
    let t: Vec<f64> = (0..GRID_POINTS)
        .map(|i| T_END * i as f64 / (GRID_POINTS - 1) as f64)
        .collect();
    // sampled forces use their own grid: the step count is not used
    let method = Method::Convolution(ConvolutionOptions::new(
        fracosc::response::MIN_CONVOLUTION_STEPS,
    )?);
    let r = solve(
        &osc,
        &InitialConditions::rest(),
        &force,
        &method,
        &t,
        Parallelism::Rayon,
    )?;
    let f = t
        .iter()
        .map(|&x| force.eval(x))
        .collect::<Result<Vec<_>, _>>()?;
    // the exact rectangular load: 8 (I(t) − I(t − 1)) with I = ∫_0^t G, I = 0 for t ≤ 0
    let shifted: Vec<f64> = t.iter().map(|&x| (x - 1.0).max(0.0)).collect();
    let i_t = fracosc::green(&osc, Kernel::IntegralG, &t, Parallelism::Rayon)?;
    let i_s = fracosc::green(&osc, Kernel::IntegralG, &shifted, Parallelism::Rayon)?;
    let exact: Vec<f64> = i_t.iter().zip(&i_s).map(|(a, b)| 8.0 * (a - b)).collect();
    let diff: Vec<f64> = r.y.iter().zip(&exact).map(|(a, b)| (a - b).abs()).collect();
    let curve = |label: &str, column: &str, values: Vec<f64>, kind, group| Curve {
        label: label.into(),
        column: column.into(),
        values,
        kind,
        group,
    };
    Ok(Figure {
        name: "bagley-torvik".into(),
        title: "Bagley–Torvik: y'' + D^{3/2} y + y = 8·(t ≤ 1), m = c = k = 1, at rest at t = 0"
            .into(),
        caption: vec![format!(
            "convolution (product integration) against the load sampled every 1/{SAMPLES_PER_UNIT} with the jump at the sample t = 1; \
             exact rectangular load: 8 (I(t) − I(t − 1)) with I = ∫G; at rest, so Riemann–Liouville and Caputo agree; \
             {GRID_POINTS} points on [0, 30]"
        )],
        t,
        x_label: "t".into(),
        x_log: false,
        panels: vec![
            Panel {
                title: "(a) Load".into(),
                ylabel: "f(t)".into(),
                scale: Scale::Linear,
                curves: vec![curve("f(t)", "f", f, CurveKind::Force, 0)],
            },
            Panel {
                title: "(b) Displacement".into(),
                ylabel: "y(t)".into(),
                scale: Scale::Linear,
                curves: vec![
                    curve(
                        "sampled load, convolution",
                        "y",
                        r.y,
                        CurveKind::Accurate,
                        0,
                    ),
                    curve(
                        "exact rectangular load, from ∫G",
                        "y_rectangular",
                        exact,
                        CurveKind::Wavelet,
                        1,
                    ),
                ],
            },
            Panel {
                title: "(c) Error estimate and difference".into(),
                ylabel: "|error| of y".into(),
                scale: Scale::Log10,
                curves: vec![
                    curve(
                        "error estimate (convolution)",
                        "y_error",
                        r.y_error,
                        CurveKind::Accurate,
                        0,
                    ),
                    curve(
                        "|sampled − rectangular|",
                        "abs_difference",
                        diff,
                        CurveKind::Wavelet,
                        1,
                    ),
                ],
            },
        ],
    })
}
