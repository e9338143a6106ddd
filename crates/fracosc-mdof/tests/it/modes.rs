//! Modes: the generalized eigenproblem's residual, M-orthonormality, the sign convention and
//! the proportionality test.

use crate::allowance::MODES;
use fracosc_mdof::{Modes, System};

fn chain(n: usize, c_top: f64) -> System {
    let mut m = vec![vec![0.0; n]; n];
    let mut c = vec![vec![0.0; n]; n];
    let mut k = vec![vec![0.0; n]; n];
    for i in 0..n {
        m[i][i] = 1.0 + 0.1 * i as f64;
        k[i][i] = if i + 1 < n { 2.0 } else { 1.0 };
        if i + 1 < n {
            k[i][i + 1] = -1.0;
            k[i + 1][i] = -1.0;
        }
    }
    c[n - 1][n - 1] = c_top;
    System::new(0.5, &m, &c, &k).expect("valid")
}

#[test]
fn shapes_solve_the_eigenproblem_and_are_m_orthonormal() {
    let s = chain(12, 0.3);
    let md = Modes::new(&s).expect("modes");
    let n = s.n();
    for j in 0..n {
        let phi = md.shape(j);
        let w2 = md.omega2()[j];
        let mut res = 0.0f64;
        for i in 0..n {
            let mut r = 0.0;
            for l in 0..n {
                r += (s.k()[(i, l)] - w2 * s.m()[(i, l)]) * phi[l];
            }
            res = res.max(r.abs());
        }
        assert!(res < MODES * 4.0, "mode {j}: residual {res:e}");
        // the largest entry is positive
        let big = phi
            .iter()
            .copied()
            .fold(0.0f64, |m, v| if v.abs() > m.abs() { v } else { m });
        assert!(big > 0.0);
        for l in 0..n {
            let psi = md.shape(l);
            let mut g = 0.0;
            for a in 0..n {
                for b in 0..n {
                    g += phi[a] * s.m()[(a, b)] * psi[b];
                }
            }
            let want = if j == l { 1.0 } else { 0.0 };
            assert!((g - want).abs() < MODES, "Phi^T M Phi [{j}][{l}] = {g}");
        }
    }
    assert!(md.omega().windows(2).all(|w| w[0] <= w[1]));
    assert!(
        !md.proportional(),
        "a damper at the top only couples the modes"
    );
}

#[test]
fn rayleigh_damping_is_proportional() {
    // C = 0.05 M + 0.02 K
    let n = 5;
    let mut m = vec![vec![0.0; n]; n];
    let mut k = vec![vec![0.0; n]; n];
    for i in 0..n {
        m[i][i] = 1.0 + i as f64;
        k[i][i] = 3.0;
        if i + 1 < n {
            k[i][i + 1] = -1.0;
            k[i + 1][i] = -1.0;
        }
    }
    let c: Vec<Vec<f64>> = (0..n)
        .map(|i| (0..n).map(|j| 0.05 * m[i][j] + 0.02 * k[i][j]).collect())
        .collect();
    let md = Modes::new(&System::new(0.7, &m, &c, &k).expect("valid")).expect("modes");
    assert!(md.proportional(), "coupling {:e}", md.coupling());
    for (i, ci) in md.modal_c().iter().enumerate() {
        let want = 0.05 + 0.02 * md.omega2()[i];
        assert!((ci - want).abs() < 1e-14, "mode {i}: c = {ci}, want {want}");
    }
}
