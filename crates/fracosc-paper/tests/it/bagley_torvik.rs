//! The Bagley–Torvik figure: the load as specified, and the solver's answer for α = 3/2
//! (its typed refusal where the solvers stop at α < 1, the figure where they accept it).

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
            let err = &fig.panels[2].curves[0].values;
            assert!(y.iter().all(|v| v.is_finite()));
            let ymax = y.iter().map(|v| v.abs()).fold(0.0, f64::max);
            assert!(ymax > 1.0 && ymax < 20.0, "max|y| = {ymax}");
            assert!(err.iter().all(|e| e.is_finite() && *e >= 0.0));
        }
        Err(e) => {
            // the solvers' validation of the order, naming α and the range allowed
            assert!(matches!(&e, Error::Fracosc(_)), "{e:?}");
            assert!(e.to_string().contains("alpha"), "{e}");
        }
    }
}
