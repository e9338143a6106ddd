//! The Bagley–Torvik figure: the load as specified, and the solvers' answer for α = 3/2.

use crate::allowance::BAGLEY_TORVIK_RAMP;
use fracosc_paper::{Scale, bagley_torvik};

#[test]
fn the_load_jumps_at_a_sample() {
    let s = bagley_torvik::load().expect("load");
    let (t, f) = (s.times(), s.values());
    assert_eq!(t.len(), 3001);
    assert_eq!((t[0], t[100], t[3000]), (0.0, 1.0, 30.0));
    assert!(f[..=100].iter().all(|&v| v == 8.0));
    assert!(f[101..].iter().all(|&v| v == 0.0));
}

#[test]
fn the_figure_is_computed_and_the_two_loads_agree() {
    let fig = bagley_torvik::figure().expect("the solvers accept alpha = 3/2");
    assert_eq!(fig.name, "bagley-torvik");
    assert_eq!(fig.t.len(), bagley_torvik::GRID_POINTS);
    assert_eq!(fig.panels[2].scale, Scale::Log10);
    let y = &fig.panels[1].curves[0].values;
    let exact = &fig.panels[1].curves[1].values;
    let err = &fig.panels[2].curves[0].values;
    assert!(y.iter().all(|v| v.is_finite()));
    let ymax = exact.iter().map(|v| v.abs()).fold(0.0, f64::max);
    assert!(ymax > 1.0 && ymax < 20.0, "max|y| = {ymax}");
    assert!(err.iter().all(|e| e.is_finite() && *e >= 0.0));
    // the sampled load differs from the rectangle by a ramp over one step h = 0.01 at t = 1
    let dev = y
        .iter()
        .zip(exact)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(dev < BAGLEY_TORVIK_RAMP * ymax, "{dev} vs max|y| = {ymax}");
    // the error estimate charges the two steps at the jump, not the whole history: it stays
    // a small fraction of max|y| (it grew to max|y| when it was the largest step's bound
    // times ∫|G|), and above the ramp's effect it bounds
    let emax = err.iter().copied().fold(0.0, f64::max);
    assert!(
        emax < 0.02 * ymax && emax >= dev,
        "{emax} vs {dev}, max|y| = {ymax}"
    );
}
