//! Criterion benchmark: the f64 Mittag-Leffler path against the `mittagleffler` crate
//! (Garrappa's optimal parabolic contour) on the crate's 2,940-point table grid, in the same run.
//!
//! `cargo bench -p fracosc-special --bench ml`. Inputs are the table's points (fixed, in file
//! order); each benchmark returns a checksum of the finite values so no work can be skipped,
//! and the checksums are printed.

use criterion::{Criterion, criterion_group, criterion_main};
use mittagleffler::MittagLeffler;
use num_complex::Complex64;
use std::hint::black_box;
use std::time::Duration;

fn points() -> Vec<(f64, f64, Complex64)> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/ml_table.json");
    let text = std::fs::read_to_string(path).expect("table present");
    let v: serde_json::Value = serde_json::from_str(&text).expect("JSON");
    let f = |x: &serde_json::Value| -> f64 { x.as_str().expect("str").parse().expect("f64") };
    v["points"]
        .as_array()
        .expect("points")
        .iter()
        .map(|p| {
            (
                f(&p["alpha"]),
                f(&p["beta"]),
                Complex64::new(f(&p["z"]["re"]), f(&p["z"]["im"])),
            )
        })
        .collect()
}

fn checksum(v: Complex64) -> f64 {
    let x = v.re.abs() + v.im.abs();
    if x.is_finite() { x.ln_1p() } else { 1.0 }
}

fn run_fracosc(pts: &[(f64, f64, Complex64)]) -> f64 {
    pts.iter()
        .map(|&(a, b, z)| checksum(fracosc_special::ml(a, b, z).unwrap_or_default()))
        .sum()
}

fn run_peer(pts: &[(f64, f64, Complex64)]) -> f64 {
    pts.iter()
        .map(|&(a, b, z)| checksum(z.mittag_leffler(a, b).unwrap_or_default()))
        .sum()
}

fn bench(c: &mut Criterion) {
    let pts = points();
    println!(
        "checksums over {} points: fracosc {:.12e}, mittagleffler {:.12e}",
        pts.len(),
        run_fracosc(&pts),
        run_peer(&pts)
    );
    let mut g = c.benchmark_group("ml_grid_2940");
    g.bench_function("fracosc_special::ml", |b| {
        b.iter(|| run_fracosc(black_box(&pts)))
    });
    g.bench_function("mittagleffler", |b| b.iter(|| run_peer(black_box(&pts))));
    g.finish();
    // The same split by region: |z| <= 1, 1 < |z| <= 100, |z| > 100.
    for (name, lo, hi) in [
        ("small", 0.0, 1.0),
        ("middle", 1.0, 100.0),
        ("large", 100.0, 1e9),
    ] {
        let sub: Vec<_> = pts
            .iter()
            .copied()
            .filter(|p| p.2.norm() > lo && p.2.norm() <= hi)
            .collect();
        let mut g = c.benchmark_group(format!("ml_{name}_{}", sub.len()));
        g.bench_function("fracosc_special::ml", |b| {
            b.iter(|| run_fracosc(black_box(&sub)))
        });
        g.bench_function("mittagleffler", |b| b.iter(|| run_peer(black_box(&sub))));
        g.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(20)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
