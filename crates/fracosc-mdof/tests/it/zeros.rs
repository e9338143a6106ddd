//! The argument-principle count against the zeros found, on random small systems.

use fracosc_mdof::{MatrixGreen, System, principal_zero_count};
use proptest::prelude::*;

fn cases() -> u32 {
    if std::env::var_os("FRACOSC_EXTENSIVE").is_some() {
        3000
    } else {
        300
    }
}

fn system(n: usize, v: &[f64], alpha: f64) -> System {
    // M = diag + small coupling, K a chain, C a random PSD of rank ≤ 2 (non-proportional)
    let mut m = vec![vec![0.0; n]; n];
    let mut k = vec![vec![0.0; n]; n];
    let mut c = vec![vec![0.0; n]; n];
    for i in 0..n {
        m[i][i] = 0.2 + 2.0 * v[i];
        k[i][i] = 0.5 + 10.0 * v[n + i];
    }
    for i in 0..n - 1 {
        let s = 5.0 * v[2 * n + i];
        k[i][i] += s;
        k[i + 1][i + 1] += s;
        k[i][i + 1] -= s;
        k[i + 1][i] -= s;
    }
    let u: Vec<f64> = (0..n).map(|i| v[3 * n + i] - 0.3).collect();
    let w: Vec<f64> = (0..n).map(|i| v[4 * n + i] - 0.6).collect();
    let scale = 3.0 * v[5 * n];
    for i in 0..n {
        for j in 0..n {
            c[i][j] = scale * (u[i] * u[j] + 0.5 * w[i] * w[j]);
        }
    }
    System::new(alpha, &m, &c, &k).expect("valid by construction")
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]
    #[test]
    fn the_count_equals_the_zeros_found(
        n in 2usize..=3, v in proptest::collection::vec(0.0f64..1.0, 16),
        alpha in prop_oneof![0.05f64..0.95, 1.05f64..1.95],
    ) {
        let s = system(n, &v, alpha);
        let count = principal_zero_count(&s).expect("count");
        let g = MatrixGreen::new(&s, &[1.0]).expect("certified");
        prop_assert_eq!(g.zero_count(), count);
        prop_assert_eq!(g.zeros().len(), count);
        for z in g.zeros() {
            prop_assert!(z.im > 0.0 && z.re < 0.0, "zero {} not in the left half-plane", z);
        }
    }
}

#[test]
fn a_shear_building_with_one_damper_has_one_zero_per_mode() {
    let s = System::new(
        0.6,
        &[
            vec![2.0, 0.0, 0.0],
            vec![0.0, 1.5, 0.0],
            vec![0.0, 0.0, 1.0],
        ],
        &[vec![1.2, 0.0, 0.0], vec![0.0; 3], vec![0.0; 3]],
        &[
            vec![30.0, -12.0, 0.0],
            vec![-12.0, 20.0, -8.0],
            vec![0.0, -8.0, 8.0],
        ],
    )
    .expect("valid");
    assert_eq!(principal_zero_count(&s).expect("count"), 3);
    assert_eq!(MatrixGreen::new(&s, &[1.0]).expect("g").zeros().len(), 3);
}

#[test]
fn a_singular_stiffness_is_refused_by_the_matrix_method() {
    let s = System::new(
        0.5,
        &[vec![1.0, 0.0], vec![0.0, 1.0]],
        &[vec![0.3, 0.0], vec![0.0, 0.0]],
        &[vec![1.0, -1.0], vec![-1.0, 1.0]],
    )
    .expect("valid");
    assert!(matches!(
        MatrixGreen::new(&s, &[1.0]),
        Err(fracosc_mdof::Error::MethodNotApplicable {
            method: "matrix",
            ..
        })
    ));
}
