//! Measures what `docs/coiflet.md` reports: Newton cost per order, accuracy of the filters and
//! tables against `tests/reference/`, and the order of the sampling quadrature.
//!
//! `cargo run --release -p fracosc-coiflet --example measure`

use std::time::Instant;

use fracosc_coiflet::{
    CoifletFilter, Error, Family, Precision, SamplingQuadrature, ScalingFunction,
    ScalingFunctionMp, check_filter,
};
use rug::Float;

type Res = std::result::Result<(), Box<dyn std::error::Error>>;

fn reference(name: &str) -> std::result::Result<serde_json::Value, Box<dyn std::error::Error>> {
    let path = format!(
        "{}/../../tests/reference/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    Ok(serde_json::from_str(&std::fs::read_to_string(path)?)?)
}

fn mp(v: &serde_json::Value) -> Float {
    let s = v.as_str().unwrap_or("nan");
    Float::with_val(
        256,
        Float::parse(s).unwrap_or_else(|_| Float::parse("nan").expect("nan")),
    )
}

fn diff(x: &Float, y: &Float) -> f64 {
    Float::with_val(256, x - y).abs().to_f64()
}

fn newton_cost() -> std::result::Result<(), Error> {
    println!("## Newton solve (40 digits)\n");
    println!(
        "| N | iterations | working bits | last step | time (ms) | orthonormality | first nonvanishing moment |"
    );
    println!("|---|---|---|---|---|---|---|");
    let p = Precision::from_digits(40)?;
    for n in (2..=32).step_by(2) {
        let t = Instant::now();
        let f = CoifletFilter::new(n, Family::Standard, p)?;
        let ms = t.elapsed().as_secs_f64() * 1e3;
        let info = f.newton_info();
        let c = check_filter(&f);
        println!(
            "| {n} | {} | {} | {:.1e} | {ms:.1} | {:.1e} | {} |",
            info.iterations,
            info.working_bits,
            info.last_step,
            c.orthonormality_defect,
            c.first_nonvanishing_moment
        );
    }
    Ok(())
}

fn accuracy() -> Res {
    println!("\n## Against tests/reference (max abs error)\n");
    let rf = reference("coiflet_filters.json")?;
    let rt = reference("coiflet_tables.json")?;
    let p = Precision::from_digits(40)?;
    println!(
        "| family | N | filter (40 digits) | φ rug | φ^f rug | φ f64 | φ^f f64 | φ(x) pointwise f64 |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for (key, fam) in [
        ("standard", Family::Standard),
        ("paper_table1", Family::Paper),
    ] {
        for n in [2u32, 4, 6, 8, 10] {
            let Some(e) = rf[key].get(n.to_string()) else {
                continue;
            };
            let f = CoifletFilter::new(n, fam, p)?;
            let a = e["a"].as_array().ok_or("a")?;
            let ef = f
                .coefficients()
                .iter()
                .zip(a)
                .map(|(x, y)| diff(x, &mp(y)))
                .fold(0.0, f64::max);
            let Some(t) = rt[key].get(n.to_string()) else {
                println!("| {fam} | {n} | {ef:.1e} | | | | | |");
                continue;
            };
            let level = rt["J"].as_u64().ok_or("J")? as u32;
            let smp = ScalingFunctionMp::new(&f)?;
            let s64 = ScalingFunction::new(&f)?;
            let (pm, fm) = (smp.phi_table(level)?, smp.phi_integral_table(level)?);
            let (p6, f6) = (s64.phi_table(level)?, s64.phi_integral_table(level)?);
            let phi = t["phi"].as_array().ok_or("phi")?;
            let phif = t["phiF"].as_array().ok_or("phiF")?;
            let mut w = [0.0f64; 5];
            for i in 0..phi.len() {
                let (r, rf) = (mp(&phi[i]), mp(&phif[i]));
                w[0] = w[0].max(diff(&pm.values()[i], &r));
                w[1] = w[1].max(diff(&fm.values()[i], &rf));
                w[2] = w[2].max((p6.values()[i] - r.to_f64()).abs());
                w[3] = w[3].max((f6.values()[i] - rf.to_f64()).abs());
                w[4] = w[4].max((s64.phi(p6.x(i))? - r.to_f64()).abs());
            }
            println!(
                "| {fam} | {n} | {ef:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} |",
                w[0], w[1], w[2], w[3], w[4]
            );
        }
    }
    Ok(())
}

fn quadrature() -> Res {
    println!(
        "\n## Quadrature order: ∫_0^t e^τ cos 3τ dτ, max error over t ∈ {{0.3, 0.7, 1, 1.37, 2}}\n"
    );
    let exact = |t: f64| (t.exp() * (3.0 * (3.0 * t).sin() + (3.0 * t).cos()) - 1.0) / 10.0;
    let p = Precision::from_digits(20)?;
    let js = [2u32, 3, 4, 5, 6, 7, 8];
    print!("| family | N | M1 |");
    for j in js {
        print!(" j={j} |");
    }
    println!(" fitted order (j=3..6) |");
    println!("|---|---|---|{}---|", "---|".repeat(js.len()));
    for (fam, ns) in [
        (Family::Standard, vec![2u32, 4, 6, 8, 10]),
        (Family::Paper, vec![2, 4, 6]),
    ] {
        for n in ns {
            let f = CoifletFilter::new(n, fam, p)?;
            print!("| {fam} | {n} | {} |", f.m1());
            let mut errs = Vec::new();
            for j in js {
                let q = SamplingQuadrature::new(&f, j)?;
                let mut e = 0.0f64;
                for t in [0.3, 0.7, 1.0, 1.37, 2.0] {
                    e = e.max((q.integrate(t, |x| x.exp() * (3.0 * x).cos())? - exact(t)).abs());
                }
                errs.push(e);
                print!(" {e:.1e} |");
            }
            println!(" {:.1} |", (errs[1] / errs[4]).log2() / 3.0);
        }
    }
    Ok(())
}

fn kernel_like() -> Res {
    // g(τ) = τ − τ^{3−α}/Γ(4−α) for τ ≥ 0 (the start of the Green's function, m = c = 1),
    // continued by τ for τ < 0 (Eq. a5 with f = 1); ∫_0^t g = t²/2 − t^{4−α}/Γ(5−α).
    println!("\n## Quadrature order on a kernel with a τ^(3−α) term, α = π/4, t = 1\n");
    let alpha = std::f64::consts::FRAC_PI_4;
    let g45 = Float::with_val(128, 5.0 - alpha).gamma().to_f64();
    let g34 = Float::with_val(128, 4.0 - alpha).gamma().to_f64();
    let exact = |t: f64| t * t / 2.0 - t.powf(4.0 - alpha) / g45;
    let g = |x: f64| {
        if x < 0.0 {
            x
        } else {
            x - x.powf(3.0 - alpha) / g34
        }
    };
    let p = Precision::from_digits(20)?;
    println!("| family | N | j=4 | j=6 | j=8 | j=10 | fitted order (j=6..10) |");
    println!("|---|---|---|---|---|---|---|");
    for (fam, n) in [
        (Family::Standard, 6u32),
        (Family::Paper, 6),
        (Family::Standard, 10),
    ] {
        let f = CoifletFilter::new(n, fam, p)?;
        let mut errs = Vec::new();
        for j in [4u32, 6, 8, 10] {
            let q = SamplingQuadrature::new(&f, j)?;
            errs.push((q.integrate(1.0, g)? - exact(1.0)).abs());
        }
        println!(
            "| {fam} | {n} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.2} |",
            errs[0],
            errs[1],
            errs[2],
            errs[3],
            (errs[1] / errs[3]).log2() / 4.0
        );
    }
    Ok(())
}

fn errata_checks() -> Res {
    println!("\n## Errata checks: wrong shift, missing extension (∫_0^1 e^τ cos 3τ dτ)\n");
    let exact = (1f64.exp() * (3.0 * 3f64.sin() + 3f64.cos()) - 1.0) / 10.0;
    let g = |x: f64| x.exp() * (3.0 * x).cos();
    let f = CoifletFilter::new(4, Family::Paper, Precision::from_digits(20)?)?;
    println!("| variant | j=4 | j=6 | j=8 | fitted order (j=4..8) |");
    println!("|---|---|---|---|---|");
    for (name, m1, ext) in [
        ("paper N=4, M1 = 7 (printed order), extension", 7i64, true),
        ("paper N=4, M1 = 4 (table header), extension", 4, true),
        ("paper N=4, M1 = 7, g = 0 for τ < 0", 7, false),
    ] {
        let mut errs = Vec::new();
        for j in [4u32, 6, 8] {
            let q = SamplingQuadrature::from_scaling(ScalingFunction::new(&f)?, m1, j)?;
            let v = q.integrate(1.0, |x| if ext || x >= 0.0 { g(x) } else { 0.0 })?;
            errs.push((v - exact).abs());
        }
        println!(
            "| {name} | {:.1e} | {:.1e} | {:.1e} | {:.1} |",
            errs[0],
            errs[1],
            errs[2],
            (errs[0] / errs[2]).log2() / 4.0
        );
    }
    Ok(())
}

fn timing() -> Res {
    println!("\n## Table timing (N = 6 standard)\n");
    let f = CoifletFilter::new(6, Family::Standard, Precision::from_digits(40)?)?;
    let s64 = ScalingFunction::new(&f)?;
    let t = Instant::now();
    let tab = s64.phi_integral_table(17)?;
    println!(
        "f64 φ^f table, level 17, {} points: {:.2} s",
        tab.len(),
        t.elapsed().as_secs_f64()
    );
    let smp = ScalingFunctionMp::new(&f)?;
    let t = Instant::now();
    let tab = smp.phi_table(14)?;
    println!(
        "rug (165 bits) φ table, level 14, {} points: {:.2} s",
        tab.len(),
        t.elapsed().as_secs_f64()
    );
    Ok(())
}

fn main() -> Res {
    newton_cost()?;
    accuracy()?;
    quadrature()?;
    kernel_like()?;
    errata_checks()?;
    timing()?;
    Ok(())
}
