//! G, G', G'' through the facade against `tests/reference/green.json`.

use fracosc::{Kernel, Oscillator, Parallelism};

fn num(v: &serde_json::Value) -> f64 {
    v.as_str().expect("decimal string").parse().expect("number")
}

#[test]
fn facade_green_matches_the_reference() {
    let r = fracosc_tests::load("green.json").expect("reference");
    let set = &r["parameter_sets"][0];
    let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4).expect("valid");
    let pts = set["points"].as_array().expect("points");
    let t: Vec<f64> = pts.iter().map(|p| num(&p["t"])).collect();
    for (kernel, key) in [(Kernel::G, "G"), (Kernel::DG, "dG"), (Kernel::D2G, "d2G")] {
        let got = fracosc::green(&osc, kernel, &t, Parallelism::Rayon).expect("evaluates");
        let want: Vec<f64> = pts.iter().map(|p| num(&p[key])).collect();
        let scale = want.iter().map(|v| v.abs()).fold(0.0, f64::max);
        for ((g, w), ti) in got.iter().zip(&want).zip(&t) {
            // 1e-15 of the scale while G oscillates, 1e-13 relative in the tail.
            let tol = (1e-15 * scale)
                .max(1e-13 * w.abs())
                .min(1e-15 * scale + 1e-13 * w.abs());
            assert!(
                (g - w).abs() <= tol.max(1e-15 * scale),
                "{key}({ti}) = {g:e}, want {w:e}"
            );
        }
    }
}
