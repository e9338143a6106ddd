//! The data of the paper's Figures 1–4 (Hong, Kim & Wang 2006), recomputed: the paper's own
//! method where it has one (closed form, Coiflet quadrature at the paper's scales) beside
//! fracosc's accurate solution.
//!
//! m = 1 throughout and t ∈ [0, 2] (the paper states neither; see `docs/errata.md`).

use crate::Error;
use fracosc_response::{
    CoifletFamily, Force, ForceKind, InitialConditions, Method, Oscillator, Parallelism,
    QuadratureOptions, WaveletOptions, solve,
};

/// What a curve is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CurveKind {
    /// fracosc's accurate solution (closed form or high-accuracy quadrature).
    Accurate,
    /// The paper's Coiflet quadrature at some scale.
    Wavelet,
    /// The force itself.
    Force,
}

/// One curve sampled on the figure's time grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// Legend label.
    pub label: String,
    /// Column name for the CSV of the plotted data.
    pub column: String,
    /// Values on [`Figure::t`].
    pub values: Vec<f64>,
    /// What the curve is.
    pub kind: CurveKind,
    /// Curves of the same group within a figure belong together (e.g. the accurate and the
    /// wavelet solution for one α) and are drawn in the same colour.
    pub group: usize,
}

/// One set of axes of a figure.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// Caption, e.g. `(a) Displacement`.
    pub title: String,
    /// y-axis label.
    pub ylabel: String,
    /// The curves.
    pub curves: Vec<Curve>,
}

/// A recomputed figure.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// 1 to 4.
    pub number: u32,
    /// What the figure shows.
    pub title: String,
    /// The common time grid.
    pub t: Vec<f64>,
    /// Panels, left to right.
    pub panels: Vec<Panel>,
}

/// Points of the time grid on [0, 2] for each figure.
pub const GRID_POINTS: usize = 201;

fn grid(n: usize) -> Vec<f64> {
    (0..n).map(|i| 2.0 * i as f64 / (n - 1) as f64).collect()
}

fn accurate(osc: &Oscillator, force: &Force, t: &[f64]) -> Result<(Vec<f64>, Vec<f64>), Error> {
    let method = match force.kind() {
        ForceKind::Formula(_) => Method::Quadrature(QuadratureOptions::new(1e-13)?),
        _ => Method::ClosedForm,
    };
    let r = solve(
        osc,
        &InitialConditions::rest(),
        force,
        &method,
        t,
        Parallelism::Rayon,
    )?;
    Ok((r.y, r.ydot))
}

fn wavelet(osc: &Oscillator, force: &Force, t: &[f64], scale: u32) -> Result<Vec<f64>, Error> {
    let opts = WaveletOptions::new(6, CoifletFamily::Paper, scale)?;
    let r = solve(
        osc,
        &InitialConditions::rest(),
        force,
        &Method::Wavelet(opts),
        t,
        Parallelism::Rayon,
    )?;
    Ok(r.y)
}

fn fmt_num(v: f64) -> String {
    let s = format!("{v}");
    if s.len() > 8 { format!("{v:.4}") } else { s }
}

/// Fig. 1: y and ẏ for f = e^{vt}, v ∈ {−6, −3, −2, −1, 0, 0.5, 1}; k = 400, c = 20,
/// α = π/4 (closed form, Eq. 29–30 corrected).
///
/// # Errors
/// Propagates solver errors (none are expected for these fixed parameters).
pub fn figure1() -> Result<Figure, Error> {
    let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?;
    let t = grid(GRID_POINTS);
    let mut y = Vec::new();
    let mut yd = Vec::new();
    for (group, v) in [-6.0, -3.0, -2.0, -1.0, 0.0, 0.5, 1.0]
        .into_iter()
        .enumerate()
    {
        let force = Force::exp(std::f64::consts::E, v, 0.0)?;
        let (a, b) = accurate(&osc, &force, &t)?;
        let label = format!("v = {}", fmt_num(v));
        y.push(Curve {
            label: label.clone(),
            column: format!("y_v{v}"),
            values: a,
            kind: CurveKind::Accurate,
            group,
        });
        yd.push(Curve {
            label,
            column: format!("ydot_v{v}"),
            values: b,
            kind: CurveKind::Accurate,
            group,
        });
    }
    Ok(Figure {
        number: 1,
        title: "Fig. 1: response to f = exp(v t); k = 400, c = 20, alpha = pi/4".into(),
        t,
        panels: vec![
            Panel {
                title: "(a) Displacement".into(),
                ylabel: "y(t)".into(),
                curves: y,
            },
            Panel {
                title: "(b) Velocity".into(),
                ylabel: "y'(t)".into(),
                curves: yd,
            },
        ],
    })
}

/// Fig. 2: closed form vs the Coiflet quadrature (Table 1, N = 6) at j = 4, 6 for
/// f = e^{−6t}; k = 400, c = 20, α = π/4.
///
/// # Errors
/// Propagates solver errors.
pub fn figure2() -> Result<Figure, Error> {
    let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?;
    let t = grid(GRID_POINTS);
    let force = Force::exp(std::f64::consts::E, -6.0, 0.0)?;
    let (exact, _) = accurate(&osc, &force, &t)?;
    let mut curves = vec![Curve {
        label: "analytical (closed form)".into(),
        column: "y_closed_form".into(),
        values: exact,
        kind: CurveKind::Accurate,
        group: 0,
    }];
    let mut errors = Vec::new();
    for (group, j) in [(1, 4), (2, 6)] {
        let w = wavelet(&osc, &force, &t, j)?;
        let err = w
            .iter()
            .zip(&curves[0].values)
            .map(|(a, b)| (a - b).abs().max(1e-20).log10())
            .collect();
        errors.push(Curve {
            label: format!("wavelet, j = {j}"),
            column: format!("log10_abs_error_wavelet_j{j}"),
            values: err,
            kind: CurveKind::Wavelet,
            group,
        });
        curves.push(Curve {
            label: format!("wavelet, j = {j}"),
            column: format!("y_wavelet_j{j}"),
            values: w,
            kind: CurveKind::Wavelet,
            group,
        });
    }
    Ok(Figure {
        number: 2,
        title: "Fig. 2: analytical vs wavelet solution, f = exp(-6t)".into(),
        t,
        panels: vec![
            Panel {
                title: "(a) Displacement".into(),
                ylabel: "y(t)".into(),
                curves,
            },
            Panel {
                title: "(b) Error of the wavelet solutions".into(),
                ylabel: "log10 |y_wavelet - y|".into(),
                curves: errors,
            },
        ],
    })
}

fn force_panel(t: &[f64], force: &Force, text: &str) -> Result<Panel, Error> {
    let values = t
        .iter()
        .map(|&x| force.eval(x))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Panel {
        title: format!("(a) Force f(t) = {text}"),
        ylabel: "f(t)".into(),
        curves: vec![Curve {
            label: "f(t)".into(),
            column: "f".into(),
            values,
            kind: CurveKind::Force,
            group: 0,
        }],
    })
}

/// Fig. 3: f = 10^{−t} ln(t²+3) sin(4πt)^6; k = 100, c = 40, α ∈ {π/4, π/6, π/15}; Coiflet
/// quadrature at j = 10 beside the accurate solution.
///
/// # Errors
/// Propagates solver errors.
pub fn figure3() -> Result<Figure, Error> {
    let text = "10^(-t)*ln(t^2+3)*sin(4*pi*t)^6";
    let force = Force::formula(text)?;
    let t = grid(GRID_POINTS);
    let mut curves = Vec::new();
    for (group, (name, d)) in [("pi/4", 4.0), ("pi/6", 6.0), ("pi/15", 15.0)]
        .into_iter()
        .enumerate()
    {
        let osc = Oscillator::new(1.0, 40.0, 100.0, std::f64::consts::PI / d)?;
        let (y, _) = accurate(&osc, &force, &t)?;
        curves.push(Curve {
            label: format!("alpha = {name}, accurate"),
            column: format!("y_alpha_pi_{d}_accurate"),
            values: y,
            kind: CurveKind::Accurate,
            group,
        });
        curves.push(Curve {
            label: format!("alpha = {name}, wavelet j = 10"),
            column: format!("y_alpha_pi_{d}_wavelet_j10"),
            values: wavelet(&osc, &force, &t, 10)?,
            kind: CurveKind::Wavelet,
            group,
        });
    }
    Ok(Figure {
        number: 3,
        title: "Fig. 3: k = 100, c = 40, three orders alpha".into(),
        panels: vec![
            force_panel(&t, &force, "10^-t ln(t^2+3) sin(4 pi t)^6")?,
            Panel {
                title: "(b) Displacement".into(),
                ylabel: "y(t)".into(),
                curves,
            },
        ],
        t,
    })
}

/// Fig. 4: f = 2^{−t} ln(t²+7/10) sin(10πt)^9; k = 100, c = 40, α = π/4; Coiflet quadrature
/// at j = 5, 6, 8 beside the accurate solution.
///
/// # Errors
/// Propagates solver errors.
pub fn figure4() -> Result<Figure, Error> {
    let text = "2^(-t)*ln(t^2+7/10)*sin(10*pi*t)^9";
    let force = Force::formula(text)?;
    let t = grid(2 * GRID_POINTS - 1);
    let osc = Oscillator::new(1.0, 40.0, 100.0, std::f64::consts::FRAC_PI_4)?;
    let (y, _) = accurate(&osc, &force, &t)?;
    let mut curves = vec![Curve {
        label: "accurate".into(),
        column: "y_accurate".into(),
        values: y,
        kind: CurveKind::Accurate,
        group: 0,
    }];
    for (group, j) in [(1, 5), (2, 6), (3, 8)] {
        curves.push(Curve {
            label: format!("wavelet, j = {j}"),
            column: format!("y_wavelet_j{j}"),
            values: wavelet(&osc, &force, &t, j)?,
            kind: CurveKind::Wavelet,
            group,
        });
    }
    Ok(Figure {
        number: 4,
        title: "Fig. 4: k = 100, c = 40, alpha = pi/4".into(),
        panels: vec![
            force_panel(&t, &force, "2^-t ln(t^2+7/10) sin(10 pi t)^9")?,
            Panel {
                title: "(b) Displacement".into(),
                ylabel: "y(t)".into(),
                curves,
            },
        ],
        t,
    })
}

/// Figure `n` (1 to 4).
///
/// # Errors
/// [`Error::NoSuchFigure`] for any other `n`; solver errors.
///
/// # Examples
/// ```
/// let fig = fracosc::paper::figure(2)?;
/// assert_eq!(fig.panels.len(), 2);
/// let exact = &fig.panels[0].curves[0].values;
/// let peak = exact.iter().cloned().fold(0.0, f64::max);
/// assert!((peak - 2.28e-3).abs() < 1e-5); // max y of Fig. 2 on the 201-point grid
/// assert!(fracosc::paper::figure(5).is_err());
/// # Ok::<(), fracosc::Error>(())
/// ```
pub fn figure(n: u32) -> Result<Figure, Error> {
    match n {
        1 => figure1(),
        2 => figure2(),
        3 => figure3(),
        4 => figure4(),
        _ => Err(Error::NoSuchFigure(n)),
    }
}
