//! Frequency-domain and random-vibration figures of the paper's oscillator (m = 1, c = 20,
//! k = 400) over the orders α ∈ {0.25, 0.5, 0.75, 1, 1.5}: the Bode plot of the receptance
//! `H(iω) = 1/(k − m ω² + c (iω)^α)`, the transient of the harmonic response (what is left
//! after the steady state), and the displacement variance under white noise from rest
//! approaching its stationary value — the last two algebraically, not exponentially, because
//! `G` decays like `t^{−1−α}` for `α ≠ 1`.

use crate::Error;
use crate::figures::{Curve, CurveKind, Figure, Panel, Scale};
use fracosc::frequency::{Frf, Psd, Response, from_rest, resonance, stationary};
use fracosc::{Forcing, HarmonicKind, InitialConditions, Method, Oscillator, Parallelism, solve};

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

/// Frequency of the harmonic load of the transient figure (below the resonance near 20).
pub const TRANSIENT_OMEGA: f64 = 10.0;
/// Times of the transient figure: log-spaced on [0.05, 100].
pub const TRANSIENT_POINTS: usize = 401;

/// The transient figure: the load `sin(ω t)`, ω = 10, applied from rest; (a) for α = 0.5 the
/// transient |y − y_ss| (the harmonic closed form minus the steady state
/// `|H| sin(ωt + arg H)`) beside its leading term |G(t)|/ω, (b) on log–log axes the transient
/// for each α: for α ≠ 1 it decays like `t^{−1−α}` (a straight line;
/// its measured slope over [50, 100] is in the caption), for α = 1 exponentially.
///
/// Since `y − y_ss = −∫_t^∞ G(τ) sin(ω(t − τ)) dτ = −G(t)/ω + O(G'/ω²)`, the transient follows
/// `G`'s algebraic tail.
///
/// # Errors
/// The solvers' typed errors (not expected: the parameters are fixed).
///
/// # Examples
/// ```
/// let fig = fracosc_paper::frequency::transient_figure()?;
/// assert_eq!(fig.panels.len(), 2);
/// assert!(fig.x_log);
/// # Ok::<(), fracosc_paper::Error>(())
/// ```
pub fn transient_figure() -> Result<Figure, Error> {
    let (m, c, k) = MCK;
    let w = TRANSIENT_OMEGA;
    let t: Vec<f64> = (0..TRANSIENT_POINTS)
        .map(|i| 0.05 * 2000f64.powf(i as f64 / (TRANSIENT_POINTS - 1) as f64))
        .collect();
    let force = Forcing::harmonic(HarmonicKind::Sin, w, 1.0)?;
    let mut panel_a = Vec::new();
    let mut panel_b = Vec::new();
    let mut slopes = Vec::new();
    for (g, &alpha) in ALPHAS.iter().enumerate() {
        let osc = Oscillator::new(m, c, k, alpha)?;
        let r = solve(
            &osc,
            &InitialConditions::rest(),
            &force,
            &Method::ClosedForm,
            &t,
            Parallelism::Rayon,
        )?;
        let ss = Frf::new(&osc).steady_state(w, 1.0)?;
        let y_ss: Vec<f64> = t
            .iter()
            .map(|&x| ss.amplitude_y * (w * x + ss.phase_y).sin())
            .collect();
        let tr: Vec<f64> =
            r.y.iter()
                .zip(&y_ss)
                .zip(&r.y_error)
                .map(|((y, s), e)| {
                    let d = (y - s).abs();
                    // below the two values' rounding: not drawn (a gap on the log axis)
                    if d <= 4.0 * e + 8.0 * f64::EPSILON * ss.amplitude_y {
                        0.0
                    } else {
                        d
                    }
                })
                .collect();
        if alpha == 0.5 {
            // the leading term of the transient: −G(t)/ω
            let g0 = fracosc::green(&osc, fracosc::Kernel::G, &t, Parallelism::Rayon)?;
            panel_a.push(curve(
                "|y − y_ss|, α = 0.5".into(),
                "a_transient_alpha_0.5".into(),
                tr.clone(),
                0,
            ));
            panel_a.push(Curve {
                label: "|G(t)|/ω, α = 0.5".into(),
                column: "abs_g_over_omega_alpha_0.5".into(),
                values: g0.iter().map(|v| v.abs() / w).collect(),
                kind: CurveKind::Wavelet,
                group: 1,
            });
        }
        slopes.push(match transient_slope(&t, &tr) {
            Some(s) => format!("α = {alpha}: {s:.3} (−1−α = {:.3})", -1.0 - alpha),
            None => format!("α = {alpha}: below rounding"),
        });
        panel_b.push(curve(
            label(alpha),
            format!("transient_alpha_{alpha}"),
            tr,
            g,
        ));
    }
    Ok(Figure {
        name: "transient".into(),
        title: format!(
            "Harmonic load sin({w} t) from rest: y'' + {c} D^α y + {k} y = sin({w} t), m = {m}"
        ),
        caption: vec![
            "y: the harmonic closed form; steady state y_ss = |H(iω)| sin(ωt + arg H(iω)); the transient y − y_ss = −∫_t^∞ G(τ) sin(ω(t − τ)) dτ ≈ −G(t)/ω decays like t^(−1−α) for α ≠ 1, exponentially for α = 1 (drawn until it reaches the rounding of y)".into(),
            format!("slope of log|y − y_ss| over t ∈ [50, 100]: {}", slopes.join("; ")),
        ],
        t,
        x_label: "t".into(),
        x_log: true,
        panels: vec![
            Panel {
                title: "(a) Transient and its leading term, α = 0.5".into(),
                ylabel: "|y − y_ss|, |G|/ω".into(),
                scale: Scale::Log10,
                curves: panel_a,
            },
            Panel {
                title: "(b) Transient |y − y_ss|".into(),
                ylabel: "|y − y_ss|".into(),
                scale: Scale::Log10,
                curves: panel_b,
            },
        ],
    })
}

/// The slope of `log |tr|` against `log t` between the points nearest t = 50 and t = 100
/// (`None` if either is below rounding).
pub fn transient_slope(t: &[f64], tr: &[f64]) -> Option<f64> {
    let near = |x: f64| {
        t.iter()
            .enumerate()
            .min_by(|a, b| (a.1 - x).abs().total_cmp(&(b.1 - x).abs()))
            .map(|(i, _)| i)
    };
    let (i, j) = (near(50.0)?, near(100.0)?);
    if tr[i] > 0.0 && tr[j] > 0.0 && i != j {
        Some((tr[j] / tr[i]).ln() / (t[j] / t[i]).ln())
    } else {
        None
    }
}
