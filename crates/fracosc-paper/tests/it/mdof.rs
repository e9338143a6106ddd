//! The several-degrees-of-freedom figure: its response to the sampled ground acceleration
//! against an independent quadrature of `−∫_0^t G(t − τ) M 1 ü_g(τ) dτ` (5-point
//! Gauss–Legendre per sample interval, the last one graded toward `τ = t` where G has its
//! `(t − τ)^{3−α}` term; measured ≤ 4.1e-15 of max|y|), and the free vibration's start and
//! decay.

use fracosc::mdof::{MatrixGreen, MatrixKernel, System};
use fracosc_paper::mdof::{
    ALPHA, DAMPER, DT_RECORD, MASSES, STOREYS, T_END, T_POINTS, Y0, figure, ground_acceleration,
};

const GL5: [(f64, f64); 5] = [
    (0.0, 0.568_888_888_888_888_9),
    (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
    (0.906_179_845_938_664, 0.236_926_885_056_189_1),
];

/// The record as the solver sees it: linear between the samples.
fn record(t: f64) -> f64 {
    let i = (t / DT_RECORD).floor();
    let (t0, t1) = (i * DT_RECORD, (i + 1.0) * DT_RECORD);
    let w = (t - t0) / (t1 - t0);
    ground_acceleration(t0) * (1.0 - w) + ground_acceleration(t1) * w
}

fn quadrature(g: &MatrixGreen, t: f64) -> [f64; 3] {
    let mut y = [0.0; 3];
    let mut add = |a: f64, b: f64| {
        let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
        for (x, w) in GL5 {
            let tau = mid + half * x;
            let gm = g.eval(t - tau, MatrixKernel::G).expect("G");
            let f = record(tau);
            for i in 0..3 {
                let s: f64 = (0..3).map(|j| gm[i][j] * MASSES[j]).sum();
                y[i] -= w * half * s * f;
            }
        }
    };
    let steps = (t / DT_RECORD).round() as usize;
    for k in 0..steps - 1 {
        add(DT_RECORD * k as f64, DT_RECORD * (k + 1) as f64);
    }
    // the last interval, graded toward τ = t
    let a = DT_RECORD * (steps - 1) as f64;
    let mut lo = a;
    for j in 1..=40 {
        let hi = t - DT_RECORD * 0.5f64.powi(j);
        add(lo, hi);
        lo = hi;
    }
    y
}

#[test]
fn the_figure_matches_a_quadrature_of_the_green_function_and_decays() {
    let fig = figure().expect("figure");
    assert_eq!(fig.name, "mdof");
    assert_eq!(fig.t.len(), T_POINTS);
    let quake = &fig.panels[2].curves;
    let m = vec![
        vec![MASSES[0], 0.0, 0.0],
        vec![0.0, MASSES[1], 0.0],
        vec![0.0, 0.0, MASSES[2]],
    ];
    let [k1, k2, k3] = STOREYS;
    let k = vec![
        vec![k1 + k2, -k2, 0.0],
        vec![-k2, k2 + k3, -k3],
        vec![0.0, -k3, k3],
    ];
    let mut c = vec![vec![0.0; 3]; 3];
    c[0][0] = DAMPER;
    let sys = System::new(ALPHA, &m, &c, &k).expect("system");
    let g = MatrixGreen::new(&sys, &[1e-6, T_END]).expect("green");
    let scale = quake
        .iter()
        .flat_map(|c| &c.values)
        .fold(0.0f64, |s, v| s.max(v.abs()));
    for t in [5.0, 12.5, 25.0] {
        let idx = fig
            .t
            .iter()
            .position(|x| (x - t).abs() < 1e-12)
            .expect("grid time");
        let want = quadrature(&g, t);
        for i in 0..3 {
            let d = (quake[i].values[idx] - want[i]).abs();
            assert!(
                d <= 1e-13 * scale,
                "t = {t}, floor {}: {:e} of max|y|",
                i + 1,
                d / scale
            );
        }
    }
    // the free vibration starts at y0 and decays
    let free = &fig.panels[0].curves;
    let n = fig.t.len();
    for i in 0..3 {
        assert_eq!(free[i].values[0], Y0[i]);
        let early = free[i].values[..n / 3]
            .iter()
            .fold(0.0f64, |s, v| s.max(v.abs()));
        let late = free[i].values[2 * n / 3..]
            .iter()
            .fold(0.0f64, |s, v| s.max(v.abs()));
        assert!(late < early, "floor {}: {late} vs {early}", i + 1);
    }
    // the record is zero from t = 20 on and starts from rest
    assert_eq!(ground_acceleration(0.0), 0.0);
    assert_eq!(ground_acceleration(20.0), 0.0);
    assert!(fig.caption.iter().any(|c| c.contains("non-proportional")));
}
