//! `Frf::eval` on 10⁶ log-spaced frequencies against the naive complex formula
//! `1/(k − mω² + c ω^α e^{iαπ/2})` (one complex division, `sin`/`cos` of απ/2 in plain f64)
//! measured in the same run, plus the resonance and a stationary variance.

use criterion::{Criterion, criterion_group, criterion_main};
use fracosc_frequency::{Frf, Oscillator, Psd, Response, resonance, stationary};
use std::hint::black_box;

fn omegas(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| 10f64.powf(-2.0 + 5.0 * i as f64 / (n - 1) as f64))
        .collect()
}

/// The baseline: the formula as a careful user writes it with `num_complex`.
fn naive(m: f64, c: f64, k: f64, a: f64, w: f64) -> (f64, f64) {
    let th = a * std::f64::consts::FRAC_PI_2;
    let p = num_complex::Complex64::new(
        k - m * w * w + c * w.powf(a) * th.cos(),
        c * w.powf(a) * th.sin(),
    );
    let h = p.inv();
    (h.re, h.im)
}

fn bench(cr: &mut Criterion) {
    let (m, c, k, a) = (1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4);
    let osc = Oscillator::new(m, c, k, a).expect("valid");
    let frf = Frf::new(&osc);
    let ws = omegas(1_000_000);
    let mut g = cr.benchmark_group("frf_1e6");
    g.sample_size(10);
    g.bench_function("fracosc Frf::eval", |b| {
        b.iter(|| {
            let mut s = 0.0;
            for &w in &ws {
                let h = frf.eval(black_box(w)).expect("eval");
                s += h.re + h.abs + h.phase;
            }
            black_box(s)
        })
    });
    g.bench_function("fracosc Frf::eval + element", |b| {
        b.iter(|| {
            let mut s = 0.0;
            for &w in &ws {
                let h = frf.eval(black_box(w)).expect("eval");
                let e = frf.element(w).expect("element");
                s += h.re + h.abs + h.phase + e.k_eq + e.loss_factor.unwrap_or(0.0);
            }
            black_box(s)
        })
    });
    g.bench_function("baseline naive complex formula", |b| {
        b.iter(|| {
            let mut s = 0.0;
            for &w in &ws {
                let (re, im) = naive(m, c, k, a, black_box(w));
                s += re + re.hypot(im) + (-im).atan2(re);
            }
            black_box(s)
        })
    });
    g.finish();
    let mut g = cr.benchmark_group("one_shot");
    g.sample_size(10);
    g.bench_function("resonance (20 digits, rounded)", |b| {
        b.iter(|| black_box(resonance(&osc, Response::Displacement).expect("solves")))
    });
    let white = Psd::white(1.0).expect("psd");
    g.bench_function("stationary white noise", |b| {
        b.iter(|| black_box(stationary(&osc, &white).expect("integrates")))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
