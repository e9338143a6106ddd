//! Benchmarks: a proportional 200-DOF chain under a harmonic top force at 10³ times (modal
//! route) and the matrix Green's function of a non-proportional 20-DOF chain at 10³ times,
//! each against a per-time baseline (everything rebuilt for each time point) in the same
//! run; the non-proportional 20-DOF chain under the formula `sin(0.7 t)` at the top (matrix
//! route, stepped) against the closed form of the same harmonic load. Throughput is per time point, so the ratio is the gain of sharing the exponential
//! sums over the times. The 3-storey building's G at 100 times to 30 digits (`mp`, both
//! evaluations of its check) against the f64 matrix route in the same run.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use fracosc_mdof::{MatrixGreen, MatrixKernel, MdofMethod, Model, solve};
use fracosc_response::Parallelism;
use std::hint::black_box;

/// A chain of `n` unit masses and unit springs, fixed at the ground; Rayleigh damping
/// `0.02 M + 0.05 K` (proportional) or dampers at the base and mid-height (not); `top` is
/// the force on the last mass.
fn chain(n: usize, proportional: bool, top: &str) -> Model {
    let mut m = vec![vec![0.0; n]; n];
    let mut k = vec![vec![0.0; n]; n];
    let mut c = vec![vec![0.0; n]; n];
    for i in 0..n {
        m[i][i] = 1.0;
        k[i][i] = if i + 1 < n { 2.0 } else { 1.0 };
        if i + 1 < n {
            k[i][i + 1] = -1.0;
            k[i + 1][i] = -1.0;
        }
    }
    if proportional {
        for i in 0..n {
            for j in 0..n {
                c[i][j] = 0.02 * m[i][j] + 0.05 * k[i][j];
            }
        }
    } else {
        let h = n / 2;
        c[0][0] = 0.5;
        c[h][h] = 0.3;
        c[h][h + 1] = -0.3;
        c[h + 1][h] = -0.3;
        c[h + 1][h + 1] = 0.3;
    }
    let mut f = vec!["null".to_string(); n];
    f[n - 1] = top.into();
    let text = format!(
        r#"{{"alpha": 0.6, "M": {m:?}, "C": {c:?}, "K": {k:?}, "force": [{}]}}"#,
        f.join(",")
    );
    Model::from_json(&text, &|_| Err("no csv".into())).expect("valid chain")
}

const HARMONIC: &str = r#"{"harmonic": ["sin", 0.7, 1]}"#;

fn times() -> Vec<f64> {
    (1..=1000).map(|i| 0.05 * i as f64).collect()
}

fn bench(c: &mut Criterion) {
    let t = times();
    let mut g = c.benchmark_group("chain200_harmonic");
    g.sample_size(10);
    let model = chain(200, true, HARMONIC);
    g.throughput(Throughput::Elements(t.len() as u64));
    g.bench_function("modal_1000t", |b| {
        b.iter(|| {
            let r =
                solve(&model, MdofMethod::Modal, black_box(&t), Parallelism::Rayon).expect("modal");
            black_box(r.y[199].iter().sum::<f64>())
        })
    });
    let few = [t[499], t[999]];
    g.throughput(Throughput::Elements(few.len() as u64));
    g.bench_function("baseline_per_t", |b| {
        b.iter(|| {
            let mut s = 0.0;
            for &x in &few {
                let r = solve(
                    &model,
                    MdofMethod::Modal,
                    &[black_box(x)],
                    Parallelism::Rayon,
                )
                .expect("modal");
                s += r.y[199][0];
            }
            black_box(s)
        })
    });
    g.finish();

    let mut g = c.benchmark_group("chain20_green");
    g.sample_size(10);
    let model = chain(20, false, HARMONIC);
    g.throughput(Throughput::Elements(t.len() as u64));
    g.bench_function("matrix_1000t", |b| {
        b.iter(|| {
            let gr = MatrixGreen::new(model.system(), black_box(&t)).expect("green");
            let mut s = 0.0;
            for &x in &t {
                s += gr.eval(x, MatrixKernel::G).expect("eval")[3][7];
            }
            black_box(s)
        })
    });
    let few = [t[9], t[499], t[999]];
    g.throughput(Throughput::Elements(few.len() as u64));
    g.bench_function("baseline_per_t", |b| {
        b.iter(|| {
            let mut s = 0.0;
            for &x in &few {
                let gr = MatrixGreen::new(model.system(), &[black_box(x)]).expect("green");
                s += gr.eval(x, MatrixKernel::G).expect("eval")[3][7];
            }
            black_box(s)
        })
    });
    g.finish();

    let mut g = c.benchmark_group("chain20_formula");
    g.sample_size(10);
    g.throughput(Throughput::Elements(t.len() as u64));
    for (name, top) in [
        ("stepped_1000t", r#""sin(0.7*t)""#),
        ("closed_form_1000t", HARMONIC),
    ] {
        let model = chain(20, false, top);
        g.bench_function(name, |b| {
            b.iter(|| {
                let r = solve(
                    &model,
                    MdofMethod::Matrix,
                    black_box(&t),
                    Parallelism::Rayon,
                )
                .expect("matrix");
                black_box(r.y[19].iter().sum::<f64>())
            })
        });
    }
    g.finish();

    let mut g = c.benchmark_group("building3_green_100t");
    g.sample_size(10);
    let building = fracosc_mdof::System::new(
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
    .expect("building");
    let t100: Vec<f64> = (1..=100).map(|i| 0.1 * f64::from(i)).collect();
    let tmp: Vec<rug::Float> = t100.iter().map(|&x| rug::Float::with_val(53, x)).collect();
    let sm = fracosc_mdof::mp::SystemMp::from_system(&building);
    g.throughput(Throughput::Elements(t100.len() as u64));
    g.bench_function("f64", |b| {
        b.iter(|| {
            let gr = MatrixGreen::new(&building, black_box(&t100)).expect("green");
            let mut s = 0.0;
            for &x in &t100 {
                s += gr.eval(x, MatrixKernel::G).expect("eval")[0][2];
            }
            black_box(s)
        })
    });
    g.bench_function("mp_30_digits", |b| {
        b.iter(|| {
            let r = fracosc_mdof::mp::kernels(&sm, black_box(&tmp), &[MatrixKernel::G], 30)
                .expect("mp");
            black_box(r.values[0][99][2].to_f64())
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
