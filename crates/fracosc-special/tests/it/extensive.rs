//! Extensive sweep (only with `FRACOSC_EXTENSIVE=1`; `FRACOSC_EXTENSIVE_N` points, default
//! 100,000): the f64 Mittag-Leffler family against the arbitrary-precision path at seeded
//! random points of the differential domain, with the error distribution per region, the
//! rate of the arbitrary-precision fallback and its cost. The numbers go to `docs/accuracy.md`.
//! `FRACOSC_EXTENSIVE_SEED` picks the seed (to split a sweep over processes) and
//! `FRACOSC_EXTENSIVE_DUMP` names a file for every point's region flags and ratio.

use crate::allowance;
use crate::differential::{Outcome, compare};
use fracosc_special::{Method, ml_with_method};
use num_complex::Complex64;
use std::time::Instant;

/// A small seeded generator (64-bit LCG, top 53 bits).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

fn quantile(v: &mut [f64], q: f64) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(|a, b| a.total_cmp(b));
    let i = ((v.len() as f64) * q).ceil() as usize;
    v[i.saturating_sub(1).min(v.len() - 1)]
}

#[test]
fn random_sweep_against_mp() {
    if std::env::var("FRACOSC_EXTENSIVE").is_err() {
        return;
    }
    let n: usize = std::env::var("FRACOSC_EXTENSIVE_N")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000);
    // FRACOSC_EXTENSIVE_SEED splits a sweep over several processes
    let seed: u64 = std::env::var("FRACOSC_EXTENSIVE_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0x5eed_0f02);
    let mut rng = Lcg(seed);
    let mut dump = String::new();
    let names = [
        "|z| <= 1",
        "1 < |z| <= 100",
        "|z| > 100",
        "alpha > 2",
        "beta > 5",
        "all, E_{a,b}",
        "all, derivatives/Prabhakar",
    ];
    let mut ratios: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    let (mut skipped, mut refused, mut fallback) = (0usize, 0usize, 0usize);
    let (mut t_fb, mut t_other, mut n_other) = (0.0f64, 0.0f64, 0usize);
    let mut worst = (0.0f64, String::new());
    let mut failures = Vec::new();
    for i in 0..n {
        let a = if rng.next() < 0.5 {
            rng.range(1e-9, 10.0)
        } else {
            10f64.powf(rng.range(-3.0, 1.0))
        };
        let b = rng.range(-10.0, 30.0);
        let family = i % 2 == 1;
        let g = if family && rng.next() < 0.5 {
            rng.range(1e-3, 5.0)
        } else {
            1.0
        };
        let j = if family { (rng.next() * 4.0) as u32 } else { 0 };
        let r = 10f64.powf(rng.range(-3.0, 4.0));
        let z = match i % 4 {
            0 | 1 => Complex64::new(if i % 8 < 4 { -r } else { r }, 0.0),
            _ => Complex64::from_polar(r, rng.range(-std::f64::consts::PI, std::f64::consts::PI)),
        };
        let t0 = Instant::now();
        let m = ml_with_method(a, b, g, j, z);
        let dt = t0.elapsed().as_secs_f64();
        if let Ok((_, Method::Mp)) = m {
            fallback += 1;
            t_fb += dt;
        } else {
            t_other += dt;
            n_other += 1;
        }
        match compare(a, b, g, j, z) {
            Ok(Outcome::Ratio(q)) => {
                let az = z.norm();
                let mut put = |k: usize| ratios[k].push(q);
                put(if az <= 1.0 {
                    0
                } else if az <= 100.0 {
                    1
                } else {
                    2
                });
                if a > 2.0 {
                    put(3);
                }
                if b > 5.0 {
                    put(4);
                }
                put(if family { 6 } else { 5 });
                dump.push_str(&format!(
                    "{} {} {} {} {q:e}\n",
                    u8::from(az <= 1.0) + 2 * u8::from(az > 100.0),
                    u8::from(a > 2.0),
                    u8::from(b > 5.0),
                    u8::from(family)
                ));
                if q > worst.0 {
                    worst = (q, format!("a={a:e} b={b:e} g={g:e} j={j} z={z:e}"));
                }
            }
            Ok(Outcome::Skipped) => skipped += 1,
            Ok(Outcome::Refused) => refused += 1,
            Err(msg) => failures.push(format!("a={a:e} b={b:e} g={g:e} j={j} z={z:e}: {msg}")),
        }
    }
    if let Ok(path) = std::env::var("FRACOSC_EXTENSIVE_DUMP") {
        std::fs::write(path, &dump).expect("dump file writable");
    }
    println!("extensive sweep: {n} points, seed {seed:#x}");
    for (name, v) in names.iter().zip(ratios.iter_mut()) {
        let c = v.len();
        let mx = v.iter().copied().fold(0.0, f64::max);
        let p50 = quantile(v, 0.5);
        let p99 = quantile(v, 0.99);
        println!("  {name:28} {c:7} points: err/(k eps |E|) p50 {p50:.3} p99 {p99:.2} max {mx:.2}");
        assert!(mx <= allowance::ML_MAX);
    }
    println!(
        "  skipped (not representable / outside the domain / no reference) {skipped}, refused by the fallback budget {refused}"
    );
    println!(
        "  fallback to the arbitrary-precision path: {fallback} of {n} ({:.2} %), mean {:.2} ms; other methods mean {:.2} us",
        100.0 * fallback as f64 / n as f64,
        1e3 * t_fb / fallback.max(1) as f64,
        1e6 * t_other / n_other.max(1) as f64
    );
    println!("  worst: {:.2} at {}", worst.0, worst.1);
    for f in failures.iter().take(30) {
        println!("  FAILED {f}");
    }
    assert!(
        failures.is_empty(),
        "{} points break the contract",
        failures.len()
    );
}
