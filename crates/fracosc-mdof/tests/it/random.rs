//! Stationary covariance under white noise: n = 1 against fracosc-frequency's quadrature
//! of `|H|²`, α = 1 against the Lyapunov equation of the first-order form (faer), a
//! proportional system against the modal sum of single-oscillator variances, and a
//! fractional non-proportional one against a quadrature of `H S0 H^*` over ω.

use faer::Mat;
use faer::prelude::*;
use fracosc_frequency::{Oscillator, Psd, stationary};
use fracosc_mdof::{Error, Modes, System, stationary_covariance};
use std::f64::consts::PI;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn one_degree_of_freedom_matches_the_frequency_domain_variances() {
    for (m, c, k, alpha, s0) in [
        (1.0, 0.4, 2.0, 0.6, 0.5),
        (2.0, 0.3, 5.0, 0.3, 1.0),
        (1.0, 0.05, 1.0, 1.5, 2.0),
        (0.5, 1.2, 3.0, 1.8, 0.7),
        (1.0, 2.0, 1.0, 0.9, 1.0),
    ] {
        let sys = System::new(alpha, &[vec![m]], &[vec![c]], &[vec![k]]).expect("system");
        let r = stationary_covariance(&sys, &[vec![s0]]).expect("covariance");
        let f = stationary(
            &Oscillator::new(m, c, k, alpha).expect("osc"),
            &Psd::white(s0).expect("psd"),
        )
        .expect("stationary");
        let (ey, ed) = (rel(r.y[0][0], f.sigma2_y), rel(r.ydot[0][0], f.sigma2_ydot));
        assert!(
            ey <= 1e-12 && ed <= 1e-12,
            "alpha = {alpha}, c = {c}: {ey:e}, {ed:e}"
        );
        // the estimates cover the difference to the quadrature (with its own estimate)
        assert!((r.y[0][0] - f.sigma2_y).abs() <= r.y_error[0][0] + f.error[0]);
        assert!((r.ydot[0][0] - f.sigma2_ydot).abs() <= r.ydot_error[0][0] + f.error[1]);
    }
}

/// A P + P Aᵀ + 2π B S0 Bᵀ = 0 for `x = (y, ẏ)`, `A = [[0, I], [−M⁻¹K, −M⁻¹C]]`,
/// `B = [0; M⁻¹]`, solved as `(I ⊗ A + A ⊗ I) vec P = −vec Q` by faer's LU.
fn lyapunov(m: &Mat<f64>, c: &Mat<f64>, k: &Mat<f64>, s0: &Mat<f64>) -> Mat<f64> {
    let n = m.nrows();
    let minv = m.partial_piv_lu().solve(Mat::<f64>::identity(n, n));
    let mk = &minv * k;
    let mc = &minv * c;
    let a = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => 0.0,
        (true, false) => f64::from(u8::from(j - n == i)),
        (false, true) => -mk[(i - n, j)],
        (false, false) => -mc[(i - n, j - n)],
    });
    let b = Mat::from_fn(2 * n, n, |i, j| if i < n { 0.0 } else { minv[(i - n, j)] });
    let q = &b * s0 * b.transpose() * (2.0 * PI);
    let d = 2 * n;
    let eye = Mat::<f64>::identity(d, d);
    // vec is column-major: vec(A P + P Aᵀ) = (I ⊗ A + A ⊗ I) vec P
    let kron = Mat::from_fn(d * d, d * d, |r, s| {
        let (i, j) = (r % d, r / d);
        let (p, qq) = (s % d, s / d);
        eye[(j, qq)] * a[(i, p)] + a[(j, qq)] * eye[(i, p)]
    });
    let rhs = Mat::from_fn(d * d, 1, |r, _| -q[(r % d, r / d)]);
    let x = kron.partial_piv_lu().solve(&rhs);
    Mat::from_fn(d, d, |i, j| x[(i + j * d, 0)])
}

#[test]
fn viscous_damping_matches_the_lyapunov_equation() {
    let mv = [
        vec![1.0, 0.1, 0.0],
        vec![0.1, 2.0, 0.0],
        vec![0.0, 0.0, 1.5],
    ];
    let cv = [
        vec![0.6, 0.0, 0.0],
        vec![0.0, 0.0, 0.0],
        vec![0.0, 0.0, 0.2],
    ];
    let kv = [
        vec![3.0, -1.0, 0.0],
        vec![-1.0, 2.0, -1.0],
        vec![0.0, -1.0, 1.0],
    ];
    let sv = [
        vec![1.0, 0.2, 0.0],
        vec![0.2, 0.5, 0.0],
        vec![0.0, 0.0, 0.3],
    ];
    let sys = System::new(1.0, &mv, &cv, &kv).expect("system");
    assert!(!Modes::new(&sys).expect("modes").proportional());
    let r = stationary_covariance(&sys, &sv).expect("covariance");
    let mat = |v: &[Vec<f64>]| Mat::from_fn(3, 3, |i, j| v[i][j]);
    let p = lyapunov(&mat(&mv), &mat(&cv), &mat(&kv), &mat(&sv));
    let scale_y = (0..3).fold(0.0f64, |s, i| s.max(p[(i, i)]));
    let scale_d = (3..6).fold(0.0f64, |s, i| s.max(p[(i, i)]));
    for i in 0..3 {
        for j in 0..3 {
            let dy = (r.y[i][j] - p[(i, j)]).abs() / scale_y;
            let dd = (r.ydot[i][j] - p[(i + 3, j + 3)]).abs() / scale_d;
            assert!(dy <= 1e-12 && dd <= 1e-12, "[{i}][{j}]: {dy:e}, {dd:e}");
        }
    }
}

#[test]
fn proportional_system_is_the_modal_sum_of_single_oscillator_variances() {
    // C = 0.1 M + 0.05 K and S0 = s M: Φᵀ S0 Φ = s I, so Σ_y = Φ diag(σ_i²) Φᵀ exactly,
    // σ_i² the single-oscillator variances of mode i under white noise s
    let mv = [vec![1.0, 0.2], vec![0.2, 2.0]];
    let kv = [vec![3.0, -1.0], vec![-1.0, 1.5]];
    let cv: Vec<Vec<f64>> = (0..2)
        .map(|i| (0..2).map(|j| 0.1 * mv[i][j] + 0.05 * kv[i][j]).collect())
        .collect();
    let s = 0.8;
    let sv: Vec<Vec<f64>> = mv
        .iter()
        .map(|r| r.iter().map(|v| s * v).collect())
        .collect();
    for alpha in [0.5, 1.3] {
        let sys = System::new(alpha, &mv, &cv, &kv).expect("system");
        let modes = Modes::new(&sys).expect("modes");
        assert!(modes.proportional());
        let r = stationary_covariance(&sys, &sv).expect("covariance");
        let phi = modes.shapes();
        let var: Vec<[f64; 2]> = (0..2)
            .map(|i| {
                let f = stationary(
                    &Oscillator::new(1.0, modes.modal_c()[i], modes.omega2()[i], alpha)
                        .expect("osc"),
                    &Psd::white(s).expect("psd"),
                )
                .expect("stationary");
                [f.sigma2_y, f.sigma2_ydot]
            })
            .collect();
        for q in 0..2 {
            let got = if q == 0 { &r.y } else { &r.ydot };
            let mut scale = 0.0f64;
            let mut diff = 0.0f64;
            for a in 0..2 {
                for b in 0..2 {
                    let want: f64 = (0..2).map(|i| phi[(a, i)] * var[i][q] * phi[(b, i)]).sum();
                    scale = scale.max(want.abs());
                    diff = diff.max((got[a][b] - want).abs());
                }
            }
            assert!(
                diff <= 1e-12 * scale,
                "alpha = {alpha}, q = {q}: {:e}",
                diff / scale
            );
        }
    }
}

#[test]
fn inadmissible_inputs_are_refused() {
    let sys = System::new(0.5, &[vec![1.0]], &[vec![0.2]], &[vec![1.0]]).expect("system");
    for bad in [vec![vec![-1.0]], vec![vec![f64::NAN]], vec![vec![1.0, 0.0]]] {
        assert!(matches!(
            stationary_covariance(&sys, &bad),
            Err(Error::Psd { .. })
        ));
    }
    let two = System::new(
        0.5,
        &[vec![1.0, 0.0], vec![0.0, 1.0]],
        &[vec![0.2, 0.0], vec![0.0, 0.2]],
        &[vec![1.0, 0.0], vec![0.0, 1.0]],
    )
    .expect("system");
    assert!(matches!(
        stationary_covariance(&two, &[vec![1.0, 2.0], vec![0.0, 1.0]]),
        Err(Error::Psd { .. })
    ));
    // an undamped mode: C acts on the first degree of freedom only, the second is free
    let undamped = System::new(
        0.5,
        &[vec![1.0, 0.0], vec![0.0, 1.0]],
        &[vec![0.2, 0.0], vec![0.0, 0.0]],
        &[vec![1.0, 0.0], vec![0.0, 1.0]],
    )
    .expect("system");
    assert!(matches!(
        stationary_covariance(&undamped, &[vec![1.0, 0.0], vec![0.0, 1.0]]),
        Err(Error::Unbounded { .. })
    ));
    let rigid = System::new(0.5, &[vec![1.0]], &[vec![0.2]], &[vec![0.0]]).expect("system");
    assert!(matches!(
        stationary_covariance(&rigid, &[vec![1.0]]),
        Err(Error::Unbounded { .. })
    ));
}

/// `Σ = 2 Re ∫_0^∞ H(iω) S0 H(iω)^* dω` (times `ω²` for `ẏ`) by 10-point Gauss–Legendre on
/// panels: graded geometrically toward `ω = 0` (where `H` has its `ω^α` term), of width
/// 0.005 up to `ω = 12` (the half-power widths are ≥ 0.04), and `ω = 12/u` beyond, graded
/// toward `u = 0`.
fn frequency_domain(sys: &System, s0: &[Vec<f64>]) -> [Vec<Vec<f64>>; 2] {
    use fracosc_mdof::receptance;
    const X: [f64; 5] = [
        0.148_874_338_981_631_2,
        0.433_395_394_129_247_2,
        0.679_409_568_299_024_4,
        0.865_063_366_688_984_5,
        0.973_906_528_517_171_7,
    ];
    const W: [f64; 5] = [
        0.295_524_224_714_752_9,
        0.269_266_719_309_996_4,
        0.219_086_362_515_982,
        0.149_451_349_150_580_6,
        0.066_671_344_308_688_1,
    ];
    let n = sys.n();
    let mut out = [vec![vec![0.0; n]; n], vec![vec![0.0; n]; n]];
    let mut add = |omega: f64, weight: f64| {
        let h = receptance(sys, omega).expect("H");
        for i in 0..n {
            for j in 0..n {
                let mut v = 0.0;
                for p in 0..n {
                    for q in 0..n {
                        v += (h[i][p] * s0[p][q] * h[j][q].conj()).re;
                    }
                }
                out[0][i][j] += 2.0 * weight * v;
                out[1][i][j] += 2.0 * weight * omega * omega * v;
            }
        }
    };
    let mut panel = |a: f64, b: f64, map: &dyn Fn(f64) -> (f64, f64)| {
        let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
        for (x, w) in X.iter().zip(W) {
            for s in [-1.0, 1.0] {
                let (omega, jac) = map(mid + s * half * x);
                add(omega, w * half * jac);
            }
        }
    };
    let id = |w: f64| (w, 1.0);
    let h = 0.005;
    let mut lo = 0.0;
    for j in (1..=60).rev() {
        let hi = h * 0.5f64.powi(j);
        panel(lo, hi, &id);
        lo = hi;
    }
    for k in 0..2400 {
        panel(
            h * k as f64 + if k == 0 { lo } else { 0.0 },
            h * (k + 1) as f64,
            &id,
        );
    }
    let tail = |u: f64| (12.0 / u, 12.0 / (u * u));
    let mut lo = 0.0;
    for j in (1..=60).rev() {
        let hi = 0.5f64.powi(j);
        panel(lo, hi, &tail);
        lo = hi;
    }
    for k in 0..50 {
        panel(0.5 + 0.01 * k as f64, 0.5 + 0.01 * (k + 1) as f64, &tail);
    }
    out
}

#[test]
fn a_fractional_non_proportional_system_matches_the_frequency_domain_integral() {
    let mv = [
        vec![2.0, 0.0, 0.0],
        vec![0.0, 1.5, 0.0],
        vec![0.0, 0.0, 1.0],
    ];
    let cv = [
        vec![1.2, 0.0, 0.0],
        vec![0.0, 0.0, 0.0],
        vec![0.0, 0.0, 0.0],
    ];
    let kv = [
        vec![30.0, -12.0, 0.0],
        vec![-12.0, 20.0, -8.0],
        vec![0.0, -8.0, 8.0],
    ];
    let sv = [
        vec![1.0, 0.0, 0.0],
        vec![0.0, 0.0, 0.0],
        vec![0.0, 0.0, 0.5],
    ];
    for alpha in [0.6, 1.4] {
        let sys = System::new(alpha, &mv, &cv, &kv).expect("system");
        let r = stationary_covariance(&sys, &sv).expect("covariance");
        let [fy, fd] = frequency_domain(&sys, &sv);
        for (got, want, what) in [(&r.y, &fy, "y"), (&r.ydot, &fd, "ydot")] {
            let scale = (0..3).fold(0.0f64, |s, i| s.max(want[i][i]));
            for i in 0..3 {
                for j in 0..3 {
                    let d = (got[i][j] - want[i][j]).abs() / scale;
                    assert!(d <= 1e-12, "alpha = {alpha}, {what}[{i}][{j}]: {d:e}");
                }
            }
        }
    }
}
