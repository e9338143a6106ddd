//! The data of the paper's Figures 1–4 (Hong, Kim & Wang 2006), recomputed: the paper's own
//! method where it has one (closed form, Coiflet quadrature at the paper's scales) beside
//! fracosc's accurate solution.
//!
//! m = 1 throughout and t ∈ [0, 2] (the paper states neither; see `docs/errata.md`). Each
//! figure carries its parameters in its title and what its curves are, with their measured
//! errors, in its caption.

use crate::Error;
use fracosc::{
    CoifletFamily, ForceKind, Forcing as Force, InitialConditions, Method, Oscillator, Parallelism,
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

/// How a panel's y axis is scaled.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scale {
    /// Linear.
    Linear,
    /// Logarithmic (base 10): only positive values are drawn; an exact zero (an error that
    /// vanishes at t = 0, say) leaves a gap instead of a spike.
    Log10,
}

/// One set of axes of a figure.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// Caption, e.g. `(a) Displacement`.
    pub title: String,
    /// y-axis label.
    pub ylabel: String,
    /// The y axis scale.
    pub scale: Scale,
    /// The curves.
    pub curves: Vec<Curve>,
}

/// A recomputed figure.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// The file stem: `fig1` to `fig4` for the paper's figures.
    pub name: String,
    /// What the figure shows, with its parameters.
    pub title: String,
    /// Lines printed under the title: the methods, the measured errors, notes.
    pub caption: Vec<String>,
    /// The common abscissae: the time grid (or the frequencies, see [`Figure::x_label`]).
    pub t: Vec<f64>,
    /// The abscissa's name: `t`, or `omega` for frequency plots (also the CSV column).
    pub x_label: String,
    /// Whether the abscissa is drawn on a log scale.
    pub x_log: bool,
    /// Panels, left to right.
    pub panels: Vec<Panel>,
}

/// The scales j of the Coiflet curves of Fig. 4.
pub const FIG4_SCALES: [u32; 3] = [5, 6, 8];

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

/// The largest |a − b| over the grid, relative to max|b|.
pub(crate) fn max_rel_error(a: &[f64], b: &[f64]) -> f64 {
    let err = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    let scale = b.iter().map(|v| v.abs()).fold(0.0, f64::max);
    if scale > 0.0 { err / scale } else { err }
}

/// A relative error for a caption: a percentage with two significant digits down to 0.1 %
/// (`25 %`, `1.2 %`, `0.12 %`), below that the fraction itself (`1.5e-5`).
fn percent(rel: f64) -> String {
    let p = 100.0 * rel;
    if p >= 10.0 {
        format!("{p:.0} %")
    } else if p >= 0.1 {
        let digits = (1 - p.log10().floor() as i32).clamp(0, 3) as usize;
        format!("{p:.digits$} %")
    } else {
        format!("{rel:.1e}")
    }
}

/// The paper's Coiflet quadrature as used in Figs. 2–4.
const WAVELET_NOTE: &str = "wavelet: the paper's Coiflet quadrature (Table 1, N = 6, with the errata of docs/errata.md corrected)";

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
        name: "fig1".into(),
        title: "Fig. 1: y'' + 20 D^α y + 400 y = exp(v t), α = π/4, m = 1, at rest at t = 0".into(),
        caption: vec![
            "closed form (Eq. 29–30 with the corrected γ2), Riemann–Liouville derivative, \
             201 points on [0, 2]"
                .into(),
        ],
        t,
        x_label: "t".into(),
        x_log: false,
        panels: vec![
            Panel {
                title: "(a) Displacement".into(),
                ylabel: "y(t)".into(),
                scale: Scale::Linear,
                curves: y,
            },
            Panel {
                title: "(b) Velocity".into(),
                ylabel: "y'(t)".into(),
                scale: Scale::Linear,
                curves: yd,
            },
        ],
    })
}

/// Fig. 2: closed form vs the Coiflet quadrature (Table 1, N = 6) at j = 4, 6 for
/// f = e^{−6t}; k = 400, c = 20, α = π/4. The second panel holds the absolute errors of the
/// wavelet solutions on a log scale (exactly 0 at t = 0, where both solutions vanish).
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
    let mut measured = Vec::new();
    for (group, j) in [(1, 4), (2, 6)] {
        let w = wavelet(&osc, &force, &t, j)?;
        let err: Vec<f64> = w
            .iter()
            .zip(&curves[0].values)
            .map(|(a, b)| (a - b).abs())
            .collect();
        measured.push(format!(
            "j = {j}: {}",
            percent(max_rel_error(&w, &curves[0].values))
        ));
        errors.push(Curve {
            label: format!("wavelet, j = {j}"),
            column: format!("abs_error_wavelet_j{j}"),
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
        name: "fig2".into(),
        title: "Fig. 2: y'' + 20 D^α y + 400 y = exp(−6 t), α = π/4, m = 1, at rest at t = 0"
            .into(),
        caption: vec![
            format!("analytical: closed form (Eq. 29, corrected γ2); {WAVELET_NOTE}"),
            format!(
                "max error relative to max|y| on 201 points of [0, 2]: {}",
                measured.join(", ")
            ),
        ],
        t,
        x_label: "t".into(),
        x_log: false,
        panels: vec![
            Panel {
                title: "(a) Displacement".into(),
                ylabel: "y(t)".into(),
                scale: Scale::Linear,
                curves,
            },
            Panel {
                title: "(b) Error of the wavelet solutions".into(),
                ylabel: "|y_wavelet − y|".into(),
                scale: Scale::Log10,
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
        scale: Scale::Linear,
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
    let mut measured = Vec::new();
    for (group, (name, d)) in [("π/4", 4.0), ("π/6", 6.0), ("π/15", 15.0)]
        .into_iter()
        .enumerate()
    {
        let osc = Oscillator::new(1.0, 40.0, 100.0, std::f64::consts::PI / d)?;
        let (y, _) = accurate(&osc, &force, &t)?;
        let w = wavelet(&osc, &force, &t, 10)?;
        measured.push(format!("α = {name}: {}", percent(max_rel_error(&w, &y))));
        curves.push(Curve {
            label: format!("α = {name}, accurate"),
            column: format!("y_alpha_pi_{d}_accurate"),
            values: y,
            kind: CurveKind::Accurate,
            group,
        });
        curves.push(Curve {
            label: format!("α = {name}, wavelet j = 10"),
            column: format!("y_alpha_pi_{d}_wavelet_j10"),
            values: w,
            kind: CurveKind::Wavelet,
            group,
        });
    }
    Ok(Figure {
        name: "fig3".into(),
        title: "Fig. 3: y'' + 40 D^α y + 100 y = f(t), α = π/4, π/6, π/15, m = 1, at rest at t = 0"
            .into(),
        caption: vec![
            format!(
                "accurate: the Duhamel quadrature stepped over the grid (each kernel mode advanced exactly, the force interpolated on bisected pieces to 1e-13); {WAVELET_NOTE}, j = 10"
            ),
            format!(
                "max error of the wavelet curves relative to max|y| on 201 points of [0, 2]: {}",
                measured.join(", ")
            ),
        ],
        panels: vec![
            force_panel(&t, &force, "10^-t ln(t²+3) sin(4πt)^6")?,
            Panel {
                title: "(b) Displacement".into(),
                ylabel: "y(t)".into(),
                scale: Scale::Linear,
                curves,
            },
        ],
        t,
        x_label: "t".into(),
        x_log: false,
    })
}

/// Fig. 4: f = 2^{−t} ln(t²+7/10) sin(10πt)^9; k = 100, c = 40, α = π/4; Coiflet quadrature
/// at j = 5, 6, 8 beside the accurate solution. The caption states how wrong the j = 5
/// curve is (about 25 % of max|y|) and why: at that scale the force is sampled every
/// 2^−5 = 0.031 (Nyquist frequency 16 Hz), while sin(10πt)^9 is a sum of sines at 5, 15, 25,
/// 35 and 45 Hz: the 25–45 Hz parts are aliased and the 15 Hz part is barely resolved
/// ([`errata::fig4_j5_error_by_part`](crate::errata::fig4_j5_error_by_part) solves each part
/// alone).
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
    let mut measured = Vec::new();
    for (group, j) in (1..).zip(FIG4_SCALES) {
        let w = wavelet(&osc, &force, &t, j)?;
        measured.push(format!(
            "j = {j}: {}",
            percent(max_rel_error(&w, &curves[0].values))
        ));
        curves.push(Curve {
            label: format!("wavelet, j = {j}"),
            column: format!("y_wavelet_j{j}"),
            values: w,
            kind: CurveKind::Wavelet,
            group,
        });
    }
    Ok(Figure {
        name: "fig4".into(),
        title: "Fig. 4: y'' + 40 D^α y + 100 y = f(t), α = π/4, m = 1, at rest at t = 0".into(),
        caption: vec![
            format!(
                "accurate: the Duhamel quadrature stepped over the grid (each kernel mode advanced exactly, the force interpolated on bisected pieces to 1e-13); {WAVELET_NOTE}"
            ),
            format!(
                "max error of the wavelet curves relative to max|y| on 401 points of [0, 2]: {}",
                measured.join(", ")
            ),
            format!(
                "the j = 5 curve is {} wrong: sin(10πt)^9 is a sum of sines at 5, 15, 25, 35 and 45 Hz; j = 5 samples f \
                 every 2^-5 = 0.031 (Nyquist frequency 16 Hz), so its 25–45 Hz parts are aliased and the 15 Hz part \
                 has barely two samples per period",
                percent(max_rel_error(&curves[1].values, &curves[0].values))
            ),
        ],
        panels: vec![
            force_panel(&t, &force, "2^-t ln(t²+7/10) sin(10πt)^9")?,
            Panel {
                title: "(b) Displacement".into(),
                ylabel: "y(t)".into(),
                scale: Scale::Linear,
                curves,
            },
        ],
        t,
        x_label: "t".into(),
        x_log: false,
    })
}

/// Figure `n` (1 to 4).
///
/// # Errors
/// [`Error::NoSuchFigure`] for any other `n`; solver errors.
///
/// # Examples
/// ```
/// let fig = fracosc_paper::figure(2)?;
/// assert_eq!(fig.panels.len(), 2);
/// let exact = &fig.panels[0].curves[0].values;
/// let peak = exact.iter().cloned().fold(0.0, f64::max);
/// assert!((peak - 2.28e-3).abs() < 1e-5); // max y of Fig. 2 on the 201-point grid
/// assert!(matches!(fracosc_paper::figure(5), Err(fracosc_paper::Error::NoSuchFigure(5))));
/// # Ok::<(), fracosc_paper::Error>(())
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
