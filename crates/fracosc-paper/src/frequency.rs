//! Frequency-domain and random-vibration figures of the paper's oscillator (m = 1, c = 20,
//! k = 400) over the orders α ∈ {0.25, 0.5, 0.75, 1, 1.5}: the Bode plot of the receptance
//! `H(iω) = 1/(k − m ω² + c (iω)^α)`, and the displacement variance under white noise from
//! rest approaching its stationary value — algebraically, not exponentially, because `G`
//! decays like `t^{−1−α}` for `α ≠ 1`.

use crate::Error;
use crate::figures::{Curve, CurveKind, Figure, Panel, Scale};
use fracosc::Oscillator;
use fracosc::frequency::{Frf, Psd, Response, from_rest, resonance, stationary};

/// The orders drawn.
pub const ALPHAS: [f64; 5] = [0.25, 0.5, 0.75, 1.0, 1.5];
/// The paper's oscillator (Figs. 1–2): m, c, k.
pub const MCK: (f64, f64, f64) = (1.0, 20.0, 400.0);
/// Frequencies of the Bode plot: log-spaced on [0.1, 1000].
pub const OMEGA_POINTS: usize = 401;
/// Times of the random figure: [0, 3].
pub const T_END: f64 = 3.0;
/// Deficits below this are rounding (of two variances each within ~1e-13) and are not drawn.
pub const DEFICIT_FLOOR: f64 = 1e-12;
/// Points of the random figure's time grid.
pub const T_POINTS: usize = 601;

fn label(alpha: f64) -> String {
    format!("α = {alpha}")
}

fn curve(label: String, column: String, values: Vec<f64>, group: usize) -> Curve {
    Curve {
        label,
        column,
        values,
        kind: CurveKind::Accurate,
        group,
    }
}

/// The Bode plot: (a) |H(iω)| on log–log axes, (b) the unwrapped phase in degrees, for each
/// α; the caption gives each resonance peak (from a root of the exact derivative) or says
/// that |H| decreases monotonically.
///
/// # Errors
/// The frequency solver's typed error (not expected: the parameters are fixed).
///
/// # Examples
/// ```
/// let fig = fracosc_paper::frequency::frf_figure()?;
/// assert_eq!(fig.panels.len(), 2);
/// assert!(fig.x_log);
/// # Ok::<(), fracosc_paper::Error>(())
/// ```
pub fn frf_figure() -> Result<Figure, Error> {
    let (m, c, k) = MCK;
    let omega: Vec<f64> = (0..OMEGA_POINTS)
        .map(|i| 10f64.powf(-1.0 + 4.0 * i as f64 / (OMEGA_POINTS - 1) as f64))
        .collect();
    let mut abs = Vec::new();
    let mut phase = Vec::new();
    let mut peaks = Vec::new();
    for (g, &alpha) in ALPHAS.iter().enumerate() {
        let osc = Oscillator::new(m, c, k, alpha)?;
        let h = Frf::new(&osc).eval_batch(&omega)?;
        abs.push(curve(
            label(alpha),
            format!("abs_alpha_{alpha}"),
            h.iter().map(|r| r.abs).collect(),
            g,
        ));
        phase.push(curve(
            label(alpha),
            format!("phase_deg_alpha_{alpha}"),
            h.iter().map(|r| r.phase_deg()).collect(),
            g,
        ));
        peaks.push(match resonance(&osc, Response::Displacement)? {
            Some(r) => format!(
                "α = {alpha}: peak |H| = {:.4e} at ω = {:.4}",
                r.abs_peak, r.omega_peak
            ),
            None => format!("α = {alpha}: no peak (|H| decreases monotonically)"),
        });
    }
    Ok(Figure {
        name: "frf".into(),
        title: format!("Receptance H(iω) = 1/(k − m ω² + c (iω)^α), m = {m}, c = {c}, k = {k}"),
        caption: vec![
            format!(
                "exact closed form at {OMEGA_POINTS} log-spaced ω in [0.1, 1000]; the phase is unwrapped from 0 at ω = 0 and tends to −180° for every α < 2"
            ),
            format!("resonance (root of d|H|²/dω): {}", peaks.join("; ")),
        ],
        t: omega,
        x_label: "omega".into(),
        x_log: true,
        panels: vec![
            Panel {
                title: "(a) |H(iω)|".into(),
                ylabel: "|H|".into(),
                scale: Scale::Log10,
                curves: abs,
            },
            Panel {
                title: "(b) Phase".into(),
                ylabel: "arg H (degrees)".into(),
                scale: Scale::Linear,
                curves: phase,
            },
        ],
    })
}

/// The random figure: white-noise force (two-sided PSD S0 = 1) applied from rest:
/// (a) σ_y(t) = (2π S0 ∫_0^t G²)^{1/2} for each α, (b) on a log scale the deficit
/// `1 − σ_y²(t)/σ_y²(∞)` against the stationary variance `∫|H|² S0 dω`, which decays
/// algebraically (∝ t^{−1−2α}, from G ~ t^{−1−α}) for α ≠ 1 and exponentially for α = 1.
///
/// # Errors
/// The random-vibration solver's typed error (not expected: the parameters are fixed).
///
/// # Examples
/// ```
/// let fig = fracosc_paper::frequency::random_figure()?;
/// assert_eq!(fig.panels.len(), 2);
/// # Ok::<(), fracosc_paper::Error>(())
/// ```
pub fn random_figure() -> Result<Figure, Error> {
    let (m, c, k) = MCK;
    let s0 = 1.0;
    let t: Vec<f64> = (0..T_POINTS)
        .map(|i| T_END * i as f64 / (T_POINTS - 1) as f64)
        .collect();
    let mut sigma = Vec::new();
    let mut deficit = Vec::new();
    let mut limits = Vec::new();
    for (g, &alpha) in ALPHAS.iter().enumerate() {
        let osc = Oscillator::new(m, c, k, alpha)?;
        let st = stationary(&osc, &Psd::white(s0)?)?;
        let rest = from_rest(&osc, s0, &t)?;
        sigma.push(curve(
            label(alpha),
            format!("sigma_y_alpha_{alpha}"),
            rest.iter().map(|p| p.sigma2_y.sqrt()).collect(),
            g,
        ));
        deficit.push(curve(
            label(alpha),
            format!("deficit_alpha_{alpha}"),
            rest.iter()
                .map(|p| {
                    let d = 1.0 - p.sigma2_y / st.sigma2_y;
                    // rounding level: left out of the log plot (drawn as a gap)
                    if d < DEFICIT_FLOOR { 0.0 } else { d }
                })
                .collect(),
            g,
        ));
        limits.push(format!("α = {alpha}: σ_y(∞) = {:.6e}", st.sigma2_y.sqrt()));
    }
    Ok(Figure {
        name: "random".into(),
        title: format!(
            "White noise S0 = {s0} from rest: y'' + {c} D^α y + {k} y = w(t), m = {m}"
        ),
        caption: vec![
            "σ_y²(t) = 2π S0 ∫_0^t G(τ)² dτ (exponential-sum kernel, exact per mode); σ_y²(∞) = ∫ |H(iω)|² S0 dω (adaptive quadrature)".into(),
            format!(
                "the deficit 1 − σ_y²(t)/σ_y²(∞) decays like t^(−1−2α) for α ≠ 1 (G ~ t^(−1−α)), exponentially for α = 1; below 1e-12 it is rounding and not drawn; {}",
                limits.join("; ")
            ),
        ],
        t,
        x_label: "t".into(),
        x_log: false,
        panels: vec![
            Panel {
                title: "(a) Standard deviation of y".into(),
                ylabel: "σ_y(t)".into(),
                scale: Scale::Linear,
                curves: sigma,
            },
            Panel {
                title: "(b) Approach to the stationary variance".into(),
                ylabel: "1 − σ_y²(t)/σ_y²(∞)".into(),
                scale: Scale::Log10,
                curves: deficit,
            },
        ],
    })
}
