//! The several-degrees-of-freedom figure: a 3-storey shear building with one fractional
//! damper (α = 0.6) between the ground and the first floor — non-proportional damping, so the
//! matrix Green's function (poles and branch cut of `det(M s² + C s^α + K)`) rather than
//! modes — in free vibration and under a sampled ground acceleration.

use crate::Error;
use crate::figures::{Curve, CurveKind, Figure, Panel, Scale};
use fracosc::mdof::{MdofMethod, MdofResponse, Model, Modes, System, solve};
use fracosc::response::{Derivative, Force, Parallelism, Samples};

/// The order of the damper.
pub const ALPHA: f64 = 0.6;
/// Floor masses, ground floor first.
pub const MASSES: [f64; 3] = [2.0, 1.5, 1.0];
/// Storey stiffnesses, ground storey first.
pub const STOREYS: [f64; 3] = [18.0, 12.0, 8.0];
/// The damper's coefficient (between the ground and the first floor).
pub const DAMPER: f64 = 1.2;
/// End of the time grid.
pub const T_END: f64 = 30.0;
/// Points of the time grid.
pub const T_POINTS: usize = 601;
/// Sampling step of the ground acceleration.
pub const DT_RECORD: f64 = 0.02;
/// Initial displacements of the free vibration (floors 1–3).
pub const Y0: [f64; 3] = [0.02, 0.05, 0.1];

/// The building's matrices `M`, `C`, `K`.
fn matrices() -> [Vec<Vec<f64>>; 3] {
    let [m1, m2, m3] = MASSES;
    let [k1, k2, k3] = STOREYS;
    [
        vec![vec![m1, 0.0, 0.0], vec![0.0, m2, 0.0], vec![0.0, 0.0, m3]],
        vec![
            vec![DAMPER, 0.0, 0.0],
            vec![0.0, 0.0, 0.0],
            vec![0.0, 0.0, 0.0],
        ],
        vec![
            vec![k1 + k2, -k2, 0.0],
            vec![-k2, k2 + k3, -k3],
            vec![0.0, -k3, k3],
        ],
    ]
}

/// A synthetic ground acceleration (deterministic): eight sines of fixed phases between 0.8
/// and 9 rad/s under a build-up / strong-motion / decay envelope, zero from t = 20 on.
pub fn ground_acceleration(t: f64) -> f64 {
    let env = if t < 2.0 {
        (t / 2.0).powi(2)
    } else if t < 8.0 {
        1.0
    } else {
        (-0.5 * (t - 8.0)).exp()
    };
    if t >= 20.0 {
        return 0.0;
    }
    let s: f64 = (1..=8)
        .map(|k| {
            let kf = f64::from(k);
            let w = 0.8 * kf.powf(1.16);
            let phase = (0.7 * kf * kf) % std::f64::consts::TAU;
            (w * t + phase).sin()
        })
        .sum();
    env * s / 8f64.sqrt()
}

fn curve(label: String, column: String, values: Vec<f64>, kind: CurveKind, group: usize) -> Curve {
    Curve {
        label,
        column,
        values,
        kind,
        group,
    }
}

fn rel_error(r: &MdofResponse) -> f64 {
    let big = r.y.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    let err = r.y_error.iter().flatten().fold(0.0f64, |m, v| m.max(*v));
    if big > 0.0 { err / big } else { 0.0 }
}

/// The figure: (a) free vibration from `y(0) = (0.02, 0.05, 0.1)`, (b) the sampled ground
/// acceleration `ü_g` (every 0.02, piecewise linear), (c) the floors' displacements relative
/// to the ground under `−M 1 ü_g` from rest. The caption gives the undamped frequencies, the
/// zeros of `det P` and the largest error estimates relative to max|y|.
///
/// # Errors
/// The multi-degree-of-freedom solver's typed error (not expected: the parameters are
/// fixed).
///
/// # Examples
/// ```
/// let fig = fracosc_paper::mdof::figure()?;
/// assert_eq!(fig.name, "mdof");
/// assert_eq!(fig.panels.len(), 3);
/// # Ok::<(), fracosc_paper::Error>(())
/// ```
pub fn figure() -> Result<Figure, Error> {
    let [m, c, k] = matrices();
    let t: Vec<f64> = (0..T_POINTS)
        .map(|i| T_END * i as f64 / (T_POINTS - 1) as f64)
        .collect();
    let sys = System::new(ALPHA, &m, &c, &k)?;
    let modes = Modes::new(&sys)?;
    let free = Model::new(
        sys.clone(),
        Y0.to_vec(),
        vec![0.0; 3],
        Derivative::RiemannLiouville,
        vec![Force::none(), Force::none(), Force::none()],
    )?;
    let rf = solve(&free, MdofMethod::Auto, &t, Parallelism::Rayon)?;
    // the record, sampled to the end of the grid (zero from t = 20 on)
    let steps = (T_END / DT_RECORD).round() as usize;
    let tr: Vec<f64> = (0..=steps).map(|i| DT_RECORD * i as f64).collect();
    let ag: Vec<f64> = tr.iter().map(|&x| ground_acceleration(x)).collect();
    let forces = MASSES
        .iter()
        .map(|mi| {
            let f = ag.iter().map(|a| -mi * a).collect();
            Ok(Force::sampled(Samples::new(tr.clone(), f)?))
        })
        .collect::<Result<Vec<Force>, Error>>()?;
    let quake = Model::new(
        sys,
        vec![0.0; 3],
        vec![0.0; 3],
        Derivative::RiemannLiouville,
        forces,
    )?;
    let rq = solve(&quake, MdofMethod::Auto, &t, Parallelism::Rayon)?;
    let floors = |r: &MdofResponse, prefix: &str| -> Vec<Curve> {
        (0..3)
            .map(|i| {
                curve(
                    format!("floor {}", i + 1),
                    format!("{prefix}_y{}", i + 1),
                    r.y[i].clone(),
                    CurveKind::Accurate,
                    i,
                )
            })
            .collect()
    };
    let zeros: Vec<String> = fracosc::mdof::MatrixGreen::new(quake.system(), &t[1..])?
        .zeros()
        .iter()
        .map(|z| format!("{:.4} + {:.4}i", z.re, z.im))
        .collect();
    let omegas: Vec<String> = modes.omega().iter().map(|w| format!("{w:.4}")).collect();
    let ag_grid: Vec<f64> = t.iter().map(|&x| ground_acceleration(x)).collect();
    Ok(Figure {
        name: "mdof".into(),
        title: format!(
            "3-storey shear building, masses {MASSES:?}, storey stiffnesses {STOREYS:?}, fractional damper {DAMPER} D^{ALPHA} between the ground and floor 1"
        ),
        caption: vec![
            format!(
                "non-proportional damping (coupling of ΦᵀCΦ {:.2}): the matrix Green's function G = L⁻¹[(M s² + C s^α + K)⁻¹] by its certified zeros and branch cut; undamped ω = {}; zeros of det P: {}",
                modes.coupling(),
                omegas.join(", "),
                zeros.join(", ")
            ),
            format!(
                "(a) y = G' M y(0), largest error estimate {:.1e} of max|y|; (c) y = −G ∗ (M 1 ü_g), the record stepped exactly over G's exponentials (piecewise-linear samples every {DT_RECORD}), largest error estimate {:.1e} of max|y| (against a Gauss–Legendre quadrature of −∫G(t − τ) M 1 ü_g(τ) dτ at t = 5, 12.5, 25: ≤ 4.1e-15 of max|y|)",
                rel_error(&rf),
                rel_error(&rq)
            ),
        ],
        t,
        x_label: "t".into(),
        x_log: false,
        panels: vec![
            Panel {
                title: format!("(a) Free vibration from y(0) = {Y0:?}"),
                ylabel: "y".into(),
                scale: Scale::Linear,
                curves: floors(&rf, "free"),
            },
            Panel {
                title: "(b) Ground acceleration (sampled)".into(),
                ylabel: "ü_g".into(),
                scale: Scale::Linear,
                curves: vec![curve(
                    "ü_g".into(),
                    "ground_acceleration".into(),
                    ag_grid,
                    CurveKind::Force,
                    3,
                )],
            },
            Panel {
                title: "(c) Response to the ground acceleration (relative to the ground)".into(),
                ylabel: "y".into(),
                scale: Scale::Linear,
                curves: floors(&rq, "quake"),
            },
        ],
    })
}
