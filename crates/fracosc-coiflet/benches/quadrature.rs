//! Cost of the Coiflet sampling quadrature against composite Simpson with the same number of
//! integrand evaluations (baseline), and of the scaling-function tables.

use criterion::{Criterion, criterion_group, criterion_main};
use fracosc_coiflet::{CoifletFilter, Family, Precision, SamplingQuadrature, ScalingFunction};
use std::hint::black_box;

fn g(x: f64) -> f64 {
    x.exp() * (3.0 * x).cos()
}

fn simpson(t: f64, intervals: usize) -> f64 {
    let h = t / intervals as f64;
    let mut s = g(0.0) + g(t);
    for i in 1..intervals {
        s += if i % 2 == 1 { 4.0 } else { 2.0 } * g(i as f64 * h);
    }
    s * h / 3.0
}

fn bench(c: &mut Criterion) {
    let p = Precision::from_digits(20).expect("20 digits");
    let f = CoifletFilter::new(6, Family::Paper, p).expect("filter");
    let q = SamplingQuadrature::new(&f, 8).expect("rule");
    // seeded upper limits in [0.5, 2)
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let ts: Vec<f64> = (0..64)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            0.5 + 1.5 * (state >> 11) as f64 / (1u64 << 53) as f64
        })
        .collect();
    let nodes = q.rule(1.25).expect("rule").nodes.len();
    c.bench_function("coiflet_integrate_n6_j8_64t", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &t in &ts {
                sum += q.integrate(black_box(t), g).expect("t ok");
            }
            black_box(sum)
        })
    });
    c.bench_function("simpson_same_evaluations_64t", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &t in &ts {
                sum += simpson(black_box(t), (nodes as f64 * t / 1.25) as usize / 2 * 2);
            }
            black_box(sum)
        })
    });
    let phi = ScalingFunction::new(&f).expect("scaling");
    c.bench_function("phi_integral_table_n6_level10", |b| {
        b.iter(|| {
            black_box(
                phi.phi_integral_table(black_box(10))
                    .expect("table")
                    .values()[100],
            )
        })
    });
    c.bench_function("filter_newton_n16_40_digits", |b| {
        let p40 = Precision::from_digits(40).expect("40 digits");
        b.iter(|| {
            black_box(
                CoifletFilter::new(black_box(16), Family::Standard, p40)
                    .expect("filter")
                    .m1(),
            )
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .measurement_time(std::time::Duration::from_secs(2))
        .warm_up_time(std::time::Duration::from_millis(500))
        .sample_size(20);
    targets = bench
}
criterion_main!(benches);
