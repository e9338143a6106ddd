//! The matrix receptance: `H(iω) P(iω) = I`, and one degree of freedom against
//! `1/(k − mω² + c (iω)^α)`.

use fracosc_mdof::{Error, System, receptance};
use num_complex::Complex64;

#[test]
fn the_receptance_inverts_the_dynamic_stiffness() {
    let s = System::new(
        0.7,
        &[vec![2.0, 0.1], vec![0.1, 1.0]],
        &[vec![0.4, 0.0], vec![0.0, 0.0]],
        &[vec![3.0, -1.0], vec![-1.0, 1.0]],
    )
    .expect("valid");
    for w in [0.0, 0.3, 1.1, 7.0] {
        let h = receptance(&s, w).expect("regular");
        let ia = Complex64::new(0.0, w).powf(0.7);
        for i in 0..2 {
            for j in 0..2 {
                let mut v = Complex64::new(0.0, 0.0);
                for l in 0..2 {
                    let p = s.k()[(l, j)] - w * w * s.m()[(l, j)] + ia * s.c()[(l, j)];
                    v += h[i][l] * p;
                }
                let want = if i == j { 1.0 } else { 0.0 };
                assert!(
                    (v - want).norm() < 1e-14,
                    "omega {w}: (H P)[{i}][{j}] = {v}"
                );
            }
        }
    }
    let one = System::new(0.5, &[vec![1.5]], &[vec![0.2]], &[vec![4.0]]).expect("valid");
    let h = receptance(&one, 2.0).expect("regular")[0][0];
    let want = 1.0 / (Complex64::new(4.0 - 6.0, 0.0) + 0.2 * Complex64::new(0.0, 2.0).powf(0.5));
    assert!((h - want).norm() < 1e-15 * want.norm(), "{h} vs {want}");
}

#[test]
fn an_undamped_resonance_and_bad_frequencies_are_refused() {
    let s = System::new(0.5, &[vec![1.0]], &[vec![0.0]], &[vec![4.0]]).expect("valid");
    assert!(matches!(
        receptance(&s, 2.0),
        Err(Error::NotConverged { .. })
    ));
    assert!(matches!(
        receptance(&s, -1.0),
        Err(Error::MethodNotApplicable { .. })
    ));
    assert!(matches!(
        receptance(&s, f64::NAN),
        Err(Error::MethodNotApplicable { .. })
    ));
}
