//! The frequency and random figures against closed forms that do not go through the plotted
//! code: |H| from the textbook formula, the classical viscous variance π S0/(c k) at α = 1,
//! and the from-rest variance approaching the stationary one.

use fracosc_paper::frequency::{ALPHAS, MCK, frf_figure, random_figure};
use std::f64::consts::PI;

#[test]
fn the_bode_plot_is_the_receptance() {
    let fig = frf_figure().expect("fixed parameters");
    let (m, c, k) = MCK;
    assert!(fig.x_log);
    assert_eq!(fig.x_label, "omega");
    for (g, &alpha) in ALPHAS.iter().enumerate() {
        let abs = &fig.panels[0].curves[g].values;
        let phase = &fig.panels[1].curves[g].values;
        for (i, &w) in fig.t.iter().enumerate() {
            // 1/(k − m ω² + c ω^α (cos(απ/2) + i sin(απ/2))), evaluated directly
            let (s, co) = (alpha * PI / 2.0).sin_cos();
            let re = k - m * w * w + c * w.powf(alpha) * co;
            let im = c * w.powf(alpha) * s;
            let want = 1.0 / re.hypot(im);
            assert!(
                (abs[i] - want).abs() <= 1e-13 * want,
                "alpha {alpha} omega {w}"
            );
            let want_phase = (-im).atan2(re).to_degrees();
            // unwrapped: continuous from 0, in (−180°, 0]
            let d = (phase[i] - want_phase).abs();
            assert!(
                d < 1e-9 || (d - 360.0).abs() < 1e-9,
                "alpha {alpha} omega {w}"
            );
            assert!(phase[i] <= 0.0 && phase[i] > -180.0);
        }
    }
}

#[test]
fn the_random_figure_approaches_the_stationary_variance() {
    let fig = random_figure().expect("fixed parameters");
    let (_, c, k) = MCK;
    for (g, &alpha) in ALPHAS.iter().enumerate() {
        let sigma = &fig.panels[0].curves[g].values;
        let deficit = &fig.panels[1].curves[g].values;
        assert_eq!(sigma[0], 0.0);
        // σ_y(t) grows, the deficit falls (up to rounding), toward the stationary value
        for i in 1..sigma.len() {
            assert!(
                sigma[i] >= sigma[i - 1] * (1.0 - 1e-12),
                "alpha {alpha} at {i}"
            );
        }
        assert!(deficit[deficit.len() - 1] < deficit[1], "alpha {alpha}");
        if alpha == 1.0 {
            // viscous damping: σ_y² = π S0/(c k) (two-sided S0 = 1)
            let st = sigma[sigma.len() - 1].powi(2);
            assert!((st - PI / (c * k)).abs() <= 1e-11 * st, "{st}");
        }
    }
}

#[test]
fn the_transient_decays_like_t_to_the_minus_one_minus_alpha() {
    use fracosc_paper::frequency::{transient_figure, transient_slope};
    let fig = transient_figure().expect("fixed parameters");
    assert!(fig.x_log);
    for (g, &alpha) in ALPHAS.iter().enumerate() {
        let tr = &fig.panels[1].curves[g].values;
        match transient_slope(&fig.t, tr) {
            // algebraic tail: slope −1−α over [50, 100]
            Some(s) if alpha != 1.0 => {
                assert!((s + 1.0 + alpha).abs() < 0.05, "alpha {alpha}: slope {s}");
            }
            // α = 1: exponential, gone below rounding long before t = 50
            None if alpha == 1.0 => {}
            other => panic!("alpha {alpha}: {other:?}"),
        }
    }
}

#[test]
fn the_transient_follows_its_leading_term_g_over_omega() {
    use fracosc_paper::frequency::transient_figure;
    let fig = transient_figure().expect("fixed parameters");
    let tr = &fig.panels[0].curves[0].values;
    let g = &fig.panels[0].curves[1].values;
    // y − y_ss = −G(t)/ω + O(G'/ω²), G'/G ≈ −(1 + α)/t: within 1 % beyond t = 50
    for (i, &t) in fig.t.iter().enumerate().filter(|(_, t)| **t >= 50.0) {
        assert!(
            (tr[i] - g[i]).abs() <= 0.01 * g[i],
            "t = {t}: {} vs {}",
            tr[i],
            g[i]
        );
    }
}
