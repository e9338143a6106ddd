//! The Bagley–Torvik figure: the load as specified, and the solver's answer for α = 3/2
//! (its typed refusal where the solvers stop at α < 1, the figure where they accept it).

use crate::allowance::BAGLEY_TORVIK_RAMP;
use fracosc_paper::{Error, Scale, bagley_torvik};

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
fn the_figure_is_computed_or_the_order_is_refused_by_a_typed_error() {
    match bagley_torvik::figure() {
        Ok(fig) => {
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
            // the sampled load differs from the rectangle by a ramp of area 8·h/2 = 0.04
            // (against the pulse's 8): the responses differ by well under 2 % of max|y|
            let dev = y
                .iter()
                .zip(exact)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(dev < BAGLEY_TORVIK_RAMP * ymax, "{dev} vs max|y| = {ymax}");
        }
        Err(e) => {
            // the solvers' validation of the order, naming α and the range allowed
            assert!(matches!(&e, Error::Fracosc(_)), "{e:?}");
            assert!(e.to_string().contains("alpha"), "{e}");
        }
    }
}
