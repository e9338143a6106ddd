//! Error versus cost of every method on the paper's Fig. 2 case (k = 400, c = 20, α = π/4,
//! m = 1, f = e^{−6t}, 41 points on [0, 2]), the wavelet error at j = 4, 6, 8, 10, and the
//! convolution's cost from 10³ to 10⁶ samples, with a naive O(N²) product-integration
//! trapezoid as the baseline measured in the same run; formula forces on time grids, the
//! quadrature's stepping against its per-point form and the closed form.
#![allow(clippy::unwrap_used, missing_docs)]

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use fracosc_response::*;
use std::hint::black_box;
use std::time::Duration;

fn reference() -> (Vec<f64>, Vec<f64>) {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/reference/response.json"
    ))
    .unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let case = v["cases"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["id"] == "fig2")
        .unwrap();
    let get = |k: &str| -> Vec<f64> {
        case[k]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_str().unwrap().parse().unwrap())
            .collect()
    };
    (get("t"), get("y"))
}

fn osc() -> Oscillator {
    Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4).unwrap()
}

fn rel_err(y: &[f64], r: &[f64]) -> f64 {
    let s = r.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    y.iter()
        .zip(r)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
        / s
}

fn methods() -> Vec<(String, Force, Method)> {
    let fexp = Force::exp(std::f64::consts::E, -6.0, 0.0).unwrap();
    let fform = Force::formula("exp(-6*t)").unwrap();
    let mut v = vec![
        ("closed-form".to_string(), fexp, Method::ClosedForm),
        (
            "quadrature rtol=1e-15".to_string(),
            fform.clone(),
            Method::Quadrature(QuadratureOptions::new(1e-15).unwrap()),
        ),
        (
            "quadrature rtol=1e-10".to_string(),
            fform.clone(),
            Method::Quadrature(QuadratureOptions::new(1e-10).unwrap()),
        ),
    ];
    for steps in [1_000usize, 10_000, 100_000] {
        v.push((
            format!("convolution steps={steps}"),
            fform.clone(),
            Method::Convolution(ConvolutionOptions::new(steps).unwrap()),
        ));
    }
    for j in [4u32, 6, 8, 10] {
        v.push((
            format!("wavelet N=6 paper j={j}"),
            fform.clone(),
            Method::Wavelet(WaveletOptions::new(6, CoifletFamily::Paper, j).unwrap()),
        ));
    }
    v
}

/// Baseline: uniform trapezoid of ∫ G(t−τ) f(τ) dτ with G tabulated once, O(N²) over the grid.
fn naive_trapezoid(g: &[f64], f: &[f64], h: f64, stride: usize) -> Vec<f64> {
    let n = f.len();
    let mut out = Vec::new();
    let mut i = 0;
    while i < n {
        let mut s = 0.0;
        for k in 0..=i {
            let w = if k == 0 || k == i { 0.5 } else { 1.0 };
            s += w * g[i - k] * f[k];
        }
        out.push(s * h);
        i += stride;
    }
    out
}

fn bench(c: &mut Criterion) {
    let (t, yref) = reference();
    let osc = osc();
    let ic = InitialConditions::rest();
    println!("\n## Fig. 2 case, 41 points on [0, 2]: error (max|y - ref| / max|ref|) and work");
    for (name, force, method) in methods() {
        let r = solve(&osc, &ic, &force, &method, &t, Parallelism::Sequential).unwrap();
        let est = r.y_error.iter().fold(0.0f64, |a, x| a.max(*x))
            / yref.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        let abs_err = rel_err(&r.y, &yref) * 2.1738e-3;
        println!(
            "{name:>28}: rel err {:.2e} (abs {:.2e}), max estimate {:.2e}, work {}",
            rel_err(&r.y, &yref),
            abs_err,
            est,
            r.work
        );
    }
    // baseline error: naive trapezoid with N = 4000 steps, G from the closed form (f = δ-free)
    let nb = 4000usize;
    let hb = 2.0 / nb as f64;
    let grid: Vec<f64> = (0..=nb).map(|i| i as f64 * hb).collect();
    let gtab = green_table(&osc, &grid);
    let ftab: Vec<f64> = grid.iter().map(|x| (-6.0 * x).exp()).collect();
    let yb = naive_trapezoid(&gtab, &ftab, hb, nb / 40);
    println!(
        "{:>28}: rel err {:.2e}",
        format!("baseline trapezoid N={nb}"),
        rel_err(&yb, &yref)
    );

    let mut group = c.benchmark_group("fig2_methods");
    group
        .measurement_time(Duration::from_secs(2))
        .warm_up_time(Duration::from_millis(500))
        .sample_size(10);
    for (name, force, method) in methods() {
        group.bench_function(BenchmarkId::from_parameter(&name), |b| {
            b.iter(|| {
                let r = solve(
                    &osc,
                    &ic,
                    &force,
                    &method,
                    black_box(&t),
                    Parallelism::Sequential,
                )
                .unwrap();
                black_box(r.y.iter().sum::<f64>())
            })
        });
    }
    group.bench_function(
        BenchmarkId::from_parameter(format!("baseline trapezoid N={nb}")),
        |b| {
            b.iter(|| {
                black_box(
                    naive_trapezoid(&gtab, black_box(&ftab), hb, nb / 40)
                        .iter()
                        .sum::<f64>(),
                )
            })
        },
    );
    group.finish();

    let mut group = c.benchmark_group("convolution_samples");
    group
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_millis(500))
        .sample_size(10);
    for n in [1_000usize, 10_000, 100_000, 1_000_000] {
        let h = 2.0 / n as f64;
        let ts: Vec<f64> = (0..=n).map(|i| i as f64 * h).collect();
        // seeded pseudo-random perturbation of the smooth force (LCG), so no structure is exploited
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let fs: Vec<f64> = ts
            .iter()
            .map(|x| {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (-6.0 * x).exp() + 1e-3 * ((state >> 11) as f64 / (1u64 << 53) as f64 - 0.5)
            })
            .collect();
        let force = Force::sampled(Samples::new(ts, fs).unwrap());
        let m = Method::Convolution(
            ConvolutionOptions::new(fracosc_response::MIN_CONVOLUTION_STEPS).unwrap(),
        );
        let r = solve(&osc, &ic, &force, &m, &t, Parallelism::Sequential).unwrap();
        println!(
            "convolution {n} samples: checksum {:.12e}",
            r.y.iter().sum::<f64>()
        );
        group.bench_function(BenchmarkId::from_parameter(n), |b| {
            b.iter(|| {
                let r = solve(
                    &osc,
                    &ic,
                    &force,
                    &m,
                    black_box(&t),
                    Parallelism::Sequential,
                )
                .unwrap();
                black_box(r.y.iter().sum::<f64>())
            })
        });
    }
    group.finish();
}

/// A grid benchmark: name, oscillator, formula force, times, and the peers (name, force,
/// method).
type Case = (
    &'static str,
    Oscillator,
    Force,
    Vec<f64>,
    Vec<(&'static str, Force, Method)>,
);

/// Formula forces on time grids: the quadrature's stepping against its per-point form and
/// against the closed form of the same force (harmonic cases), in one run.
fn grids(c: &mut Criterion) {
    let mut group = c.benchmark_group("grids");
    group
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_millis(300))
        .sample_size(10);
    let ic = InitialConditions::rest();
    let q = |g| Method::Quadrature(QuadratureOptions::new(1e-15).unwrap().with_grid(g));
    let grid = |t_max: f64, n: usize| -> Vec<f64> {
        (0..n).map(|i| i as f64 * t_max / (n - 1) as f64).collect()
    };
    let fig4 = Oscillator::new(1.0, 40.0, 100.0, std::f64::consts::FRAC_PI_4).unwrap();
    let light = Oscillator::new(1.0, 0.5, 39.5, 0.5).unwrap();
    let unit = Oscillator::new(1.0, 0.5, 1.0, 0.5).unwrap();
    let w15 = 3.0 * std::f64::consts::PI;
    let cases: Vec<Case> = vec![
        (
            "fig4 201 points",
            fig4,
            Force::formula("2^(-t)*ln(t^2+7/10)*sin(10*pi*t)^9").unwrap(),
            grid(2.0, 201),
            vec![(
                "per point",
                Force::formula("2^(-t)*ln(t^2+7/10)*sin(10*pi*t)^9").unwrap(),
                q(QuadratureGrid::PerPoint),
            )],
        ),
        (
            "1.5 Hz 501 points",
            light,
            Force::formula(&format!("sin({w15:?}*t)")).unwrap(),
            grid(50.0, 501),
            vec![(
                "closed form",
                Force::harmonic(HarmonicKind::Sin, w15, 1.0).unwrap(),
                Method::ClosedForm,
            )],
        ),
        (
            "sin(2t) 10^4 points",
            unit,
            Force::formula("sin(2*t)").unwrap(),
            grid(1000.0, 10_001),
            vec![(
                "closed form",
                Force::harmonic(HarmonicKind::Sin, 2.0, 1.0).unwrap(),
                Method::ClosedForm,
            )],
        ),
    ];
    for (name, osc, force, t, peers) in &cases {
        let st = solve(
            osc,
            &ic,
            force,
            &q(QuadratureGrid::Stepping),
            t,
            Parallelism::Sequential,
        )
        .unwrap();
        for (peer, pf, pm) in peers {
            let r = solve(osc, &ic, pf, pm, t, Parallelism::Sequential).unwrap();
            let scale = r.y.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let d =
                r.y.iter()
                    .zip(&st.y)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f64::max);
            println!(
                "{name}: stepping vs {peer}: max|dy|/max|y| = {:.2e}",
                d / scale
            );
            group.bench_function(BenchmarkId::new(*name, *peer), |b| {
                b.iter(|| {
                    let r = solve(osc, &ic, pf, pm, black_box(t), Parallelism::Sequential).unwrap();
                    black_box(r.y.iter().sum::<f64>())
                })
            });
        }
        group.bench_function(BenchmarkId::new(*name, "stepping"), |b| {
            b.iter(|| {
                let r = solve(
                    osc,
                    &ic,
                    force,
                    &q(QuadratureGrid::Stepping),
                    black_box(t),
                    Parallelism::Sequential,
                )
                .unwrap();
                black_box(r.y.iter().sum::<f64>())
            })
        });
    }
    group.finish();
}

fn green_table(osc: &Oscillator, grid: &[f64]) -> Vec<f64> {
    // G(t) = m·y for y0 = 0, y1 = 1/m, no force
    let ic = InitialConditions::new(0.0, 1.0 / osc.m(), Derivative::RiemannLiouville).unwrap();
    solve(
        osc,
        &ic,
        &Force::none(),
        &Method::ClosedForm,
        grid,
        Parallelism::Sequential,
    )
    .unwrap()
    .y
}

criterion_group!(benches, bench, grids);
criterion_main!(benches);
