//! Benchmarks of the f64 evaluator against an adaptive Gauss–Kronrod baseline and the
//! arbitrary-precision series, plus the arbitrary-precision targets (paper's case).

use criterion::{Criterion, criterion_group, criterion_main};
use fracosc_green::mp::{self, Method, OscillatorMp};
use fracosc_green::{Green, Kernel, Oscillator, Parallelism};
use num_complex::Complex64;
use rug::Float;
use std::f64::consts::{FRAC_PI_4, PI};
use std::hint::black_box;
use std::time::Duration;

/// Seeded uniform points in [a, b] (64-bit LCG).
fn points(n: usize, a: f64, b: f64, seed: u64) -> Vec<f64> {
    let mut s = seed;
    (0..n)
        .map(|_| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            a + (b - a) * ((s >> 11) as f64 / (1u64 << 53) as f64)
        })
        .collect()
}

/// The baseline a careful user writes: residues at the zero plus the cut integral
/// (1/π)∫_0^∞ e^{−rt} K(r) dr by adaptive Gauss–Kronrod (7/15) on r = x/(1−x).
struct Baseline {
    m: f64,
    c: f64,
    k: f64,
    a: f64,
    s1: Complex64,
    res: Complex64,
}

#[allow(clippy::excessive_precision)]
const XGK: [f64; 8] = [
    0.991455371120812639206854697526329,
    0.949107912342758524526189684047851,
    0.864864423359769072789712788640926,
    0.741531185599394439863864773280788,
    0.586087235467691130294144845693013,
    0.405845151377397166906606412076961,
    0.207784955007898467600689403773245,
    0.0,
];
#[allow(clippy::excessive_precision)]
const WGK: [f64; 8] = [
    0.022935322010529224963732008058970,
    0.063092092629978553290700663189204,
    0.104790010322250183839876322541518,
    0.140653259715525918745189590510238,
    0.169004726639267902826583426598550,
    0.190350578064785409913256402421014,
    0.204432940075298892414161999234649,
    0.209482141084727828012999174891714,
];
#[allow(clippy::excessive_precision)]
const WG: [f64; 4] = [
    0.129484966168869693270611432679082,
    0.279705391489276667901467771423780,
    0.381830050505118944950369775488975,
    0.417959183673469387755102040816327,
];

impl Baseline {
    fn new(p: &Oscillator) -> Baseline {
        let s1 = fracosc_green::principal_zeros(p).expect("zero")[0];
        let (m, c, k, a) = (p.m(), p.c(), p.k(), p.alpha());
        let dp = 2.0 * m * s1 + c * a * s1.powf(a - 1.0);
        Baseline {
            m,
            c,
            k,
            a,
            s1,
            res: 1.0 / dp,
        }
    }
    fn integrand(&self, x: f64, t: f64) -> f64 {
        if x >= 1.0 {
            return 0.0;
        }
        let r = x / (1.0 - x);
        let ra = r.powf(self.a);
        let re = self.m * r * r + self.k + self.c * ra * (PI * self.a).cos();
        let im = self.c * ra * (PI * self.a).sin();
        let kk = im / (re * re + im * im);
        (-r * t).exp() * kk / ((1.0 - x) * (1.0 - x)) / PI
    }
    fn gk(&self, lo: f64, hi: f64, t: f64) -> (f64, f64) {
        let c = 0.5 * (lo + hi);
        let h = 0.5 * (hi - lo);
        let fc = self.integrand(c, t);
        let mut k = WGK[7] * fc;
        let mut g = WG[3] * fc;
        for i in 0..7 {
            let f = self.integrand(c - h * XGK[i], t) + self.integrand(c + h * XGK[i], t);
            k += WGK[i] * f;
            if i % 2 == 1 {
                g += WG[i / 2] * f;
            }
        }
        (k * h, (k - g).abs() * h)
    }
    /// Local error per unit length below `tol` (on the unit interval: total error ≤ tol).
    fn adapt(&self, lo: f64, hi: f64, t: f64, tol: f64, depth: u32) -> f64 {
        let (v, e) = self.gk(lo, hi, t);
        if e <= tol * (hi - lo) || depth > 40 {
            return v;
        }
        let mid = 0.5 * (lo + hi);
        self.adapt(lo, mid, t, tol, depth + 1) + self.adapt(mid, hi, t, tol, depth + 1)
    }
    fn eval(&self, t: f64) -> f64 {
        let rough = self.gk(0.0, 1.0, t).0.abs();
        let cut = self.adapt(0.0, 1.0, t, 1e-15 * rough.max(1e-300), 0);
        2.0 * (self.res * (self.s1 * t).exp()).re + cut
    }
}

fn config() -> Criterion {
    Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
}

fn bench(c: &mut Criterion) {
    let p = Oscillator::new(1.0, 20.0, 400.0, FRAC_PI_4).expect("params");
    let g = Green::new(p).expect("green");
    let ts = points(10_000, 0.01, 50.0, 42);
    let base = Baseline::new(&p);
    let few = &ts[..200];

    // accuracy of the baseline and of the fast path against 30-digit values on the same points
    let pm = OscillatorMp::new(
        Float::with_val(64, 1),
        Float::with_val(64, 20),
        Float::with_val(64, 400),
        Float::with_val(256, rug::float::Constant::Pi) / 4u32,
    )
    .expect("mp params");
    // accuracy against 30-digit values: oscillating stretch t = 0.005..3 (600 points),
    // |v − r| / max|G| (max|G| = 0.03578 at t ≈ 0.06); tail t = 3..292 (1000 periods, 100
    // log-spaced points), relative
    let max_g = 3.5783086284747544e-2;
    let osc_ts: Vec<f64> = (1..=600).map(|i| 0.005 * f64::from(i)).collect();
    let tail_ts: Vec<f64> = (0..100)
        .map(|i| 3.0 * (292.0f64 / 3.0).powf(f64::from(i) / 99.0))
        .collect();
    let mut osc = [0.0f64; 2];
    let mut tail = [0.0f64; 2];
    for (set, worst, rel) in [(&osc_ts, &mut osc, false), (&tail_ts, &mut tail, true)] {
        for &t in set.iter() {
            let r = mp::eval(&pm, &Float::with_val(64, t), Kernel::G, 30, Method::Auto)
                .expect("mp")
                .value
                .to_f64();
            for (i, v) in [g.eval(t, Kernel::G).expect("eval"), base.eval(t)]
                .into_iter()
                .enumerate()
            {
                let e = if rel {
                    ((v - r) / r).abs()
                } else {
                    (v - r).abs() / max_g
                };
                worst[i] = worst[i].max(e);
            }
        }
    }
    println!(
        "accuracy vs 30-digit values: fast: {:.2e} (err/max|G|, t in (0,3]), {:.2e} (relative, t in [3,292]); baseline: {:.2e}, {:.2e}",
        osc[0], tail[0], osc[1], tail[1]
    );

    // the machine is shared: also report the best of many repetitions (closest to an idle core)
    let best = |reps: usize, f: &dyn Fn() -> f64| -> f64 {
        let mut best = f64::INFINITY;
        for _ in 0..reps {
            let s = std::time::Instant::now();
            black_box(f());
            best = best.min(s.elapsed().as_secs_f64());
        }
        best
    };
    let fast_best = best(100, &|| {
        ts.iter()
            .map(|&t| g.eval(black_box(t), Kernel::G).expect("eval"))
            .sum::<f64>()
    }) / ts.len() as f64;
    let base_best = best(5, &|| {
        few.iter().map(|&t| base.eval(black_box(t))).sum::<f64>()
    }) / few.len() as f64;
    println!(
        "best-of-N per t: fast {:.3} µs, baseline {:.1} µs (ratio {:.0})",
        fast_best * 1e6,
        base_best * 1e6,
        base_best / fast_best
    );

    let mut grp = c.benchmark_group("green_f64");
    grp.bench_function("fast_eval_10k_points", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &t in &ts {
                sum += g.eval(black_box(t), Kernel::G).expect("eval");
            }
            black_box(sum)
        })
    });
    grp.bench_function("fast_eval_200_points", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &t in few {
                sum += g.eval(black_box(t), Kernel::G).expect("eval");
            }
            black_box(sum)
        })
    });
    grp.bench_function("baseline_gauss_kronrod_200_points", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &t in few {
                sum += base.eval(black_box(t));
            }
            black_box(sum)
        })
    });
    grp.bench_function("fast_batch_rayon_10k_points", |b| {
        b.iter(|| {
            black_box(
                g.eval_batch(&ts, Kernel::G, Parallelism::Rayon)
                    .expect("batch")
                    .iter()
                    .sum::<f64>(),
            )
        })
    });
    grp.bench_function("green_new", |b| {
        b.iter(|| black_box(Green::new(black_box(p)).expect("green")))
    });
    grp.finish();

    let mut grp = c.benchmark_group("green_mp");
    for (t, d, method) in [
        (1.0, 16, Method::Series),
        (5.0, 16, Method::Series),
        (10.0, 16, Method::Series),
        (50.0, 30, Method::Auto),
        (10.0, 100, Method::Auto),
        (1.0, 30, Method::Auto),
    ] {
        let tt = Float::with_val(64, t);
        grp.bench_function(format!("{method:?}_t{t}_d{d}"), |b| {
            b.iter(|| {
                black_box(
                    mp::eval(&pm, &tt, Kernel::G, d, method)
                        .expect("mp")
                        .value
                        .to_f64(),
                )
            })
        });
    }
    grp.finish();
    let checksum: f64 = ts
        .iter()
        .map(|&t| g.eval(t, Kernel::G).expect("eval"))
        .sum();
    println!("checksum (sum of G over the 10^4 points) = {checksum:.17e}");
}

criterion_group! { name = benches; config = config(); targets = bench }
criterion_main!(benches);
