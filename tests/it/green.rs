//! G, G', G'' through the facade against `tests/reference/green.json`.

use crate::tolerance::{GREEN_OSC_ABS_OVER_MAX, GREEN_TAIL_REL};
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
        let (mut osc_worst, mut tail_worst) = (0.0f64, 0.0f64);
        for ((g, w), ti) in got.iter().zip(&want).zip(&t) {
            // absolute against max|G| while G oscillates (t ≤ 2), relative in the tail
            let (e, allowed) = if *ti <= 2.0 {
                osc_worst = osc_worst.max((g - w).abs() / scale);
                ((g - w).abs() / scale, GREEN_OSC_ABS_OVER_MAX)
            } else {
                tail_worst = tail_worst.max(((g - w) / w).abs());
                (((g - w) / w).abs(), GREEN_TAIL_REL)
            };
            assert!(
                e <= allowed,
                "{key}({ti}) = {g:e}, want {w:e}: {e:e} > {allowed:e}"
            );
        }
        eprintln!("{key}: oscillation {osc_worst:.1e} of max, tail {tail_worst:.1e} relative");
    }
}
