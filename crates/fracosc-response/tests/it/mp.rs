//! The arbitrary-precision closed forms against the 40-digit references.

use crate::reference::cases;
use fracosc_response::*;
use rug::Float;

fn parse(p: u32, s: &str) -> Float {
    match s {
        "pi/4" => Float::with_val(p, rug::float::Constant::Pi) / 4u32,
        _ => Float::with_val(p, Float::parse(s).expect("decimal")),
    }
}

#[test]
fn mp_matches_reference_to_38_digits() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/reference/response.json"
    ))
    .unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let p = 200;
    let ids = [
        "fig2",
        "fig1_v0.5",
        "ic_y0_1_RL_k400_c20_a_pi4",
        "ic_y0_1_Caputo_k400_c20_a_pi4",
        "ic_y1_1_k400_c20_a_pi4",
    ];
    let _ = cases();
    for c in v["cases"].as_array().unwrap() {
        let id = c["id"].as_str().unwrap();
        if !ids.contains(&id) {
            continue;
        }
        let s = |k: &str| {
            parse(
                p,
                c[k].as_str()
                    .map(String::from)
                    .unwrap_or_else(|| c[k].to_string())
                    .as_str(),
            )
        };
        let osc = OscillatorMp::new(s("m"), s("c"), s("k"), s("alpha")).unwrap();
        let der = if c["derivative"].as_str().unwrap().starts_with("Caputo") {
            Derivative::Caputo
        } else {
            Derivative::RiemannLiouville
        };
        let forcing = c["forcing"].as_str().unwrap();
        let e = Float::with_val(p, 1).exp();
        let force = match forcing {
            "0" => ForceMp::None,
            "exp(-6*t)" => ForceMp::Exp {
                h: e,
                v: Float::with_val(p, -6),
                theta: Float::with_val(p, 0),
            },
            "exp(0.5*t)" => ForceMp::Exp {
                h: e,
                v: Float::with_val(p, 0.5),
                theta: Float::with_val(p, 0),
            },
            _ => continue,
        };
        let ts: Vec<Float> = c["t"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| parse(p, x.as_str().unwrap()))
            .collect();
        // every 8th point keeps the test fast
        let idx: Vec<usize> = (0..ts.len()).step_by(8).collect();
        let tsel: Vec<Float> = idx.iter().map(|&i| ts[i].clone()).collect();
        let r = solve_mp(&osc, &s("y0"), &s("y1"), der, &force, &tsel, 40).unwrap();
        let ys: Vec<Float> = c["y"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| parse(p, x.as_str().unwrap()))
            .collect();
        let yps: Vec<Float> = c["yp"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| parse(p, x.as_str().unwrap()))
            .collect();
        for (q, &i) in idx.iter().enumerate() {
            for (got, want) in [(&r.y[q], &ys[i]), (&r.ydot[q], &yps[i])] {
                let err = Float::with_val(p, got - want).abs();
                let tol = Float::with_val(p, want.clone().abs()) * 1e-38f64 + 1e-60f64;
                assert!(err <= tol, "{id} t={} got {got} want {want}", ts[i]);
            }
        }
        println!(
            "{id}: 40 digits ok, bits {:?}, terms {:?}",
            r.working_bits, r.terms
        );
    }
}

#[test]
fn mp_at_larger_time_agrees_with_f64() {
    // t = 6: about 67 digits cancel in the series; the f64 closed form has no such loss
    let p = 128;
    let osc = OscillatorMp::new(
        Float::with_val(p, 1),
        Float::with_val(p, 20),
        Float::with_val(p, 400),
        Float::with_val(p, rug::float::Constant::Pi) / 4u32,
    )
    .unwrap();
    let e = Float::with_val(p, 1).exp();
    let f = ForceMp::Exp {
        h: e,
        v: Float::with_val(p, -1),
        theta: Float::with_val(p, 0),
    };
    let one = Float::with_val(p, 1);
    let zero = Float::with_val(p, 0);
    let start = std::time::Instant::now();
    let r = solve_mp(
        &osc,
        &one,
        &zero,
        Derivative::Caputo,
        &f,
        &[Float::with_val(p, 6)],
        20,
    )
    .unwrap();
    println!(
        "t=6, 20 digits: {:?} s, bits {:?}, terms {:?}",
        start.elapsed().as_secs_f64(),
        r.working_bits,
        r.terms
    );
    let o = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4).unwrap();
    let ic = InitialConditions::new(1.0, 0.0, Derivative::Caputo).unwrap();
    let x = solve(
        &o,
        &ic,
        &Force::exp(std::f64::consts::E, -1.0, 0.0).unwrap(),
        &Method::ClosedForm,
        &[6.0],
        Parallelism::Sequential,
    )
    .unwrap();
    // within the f64 error estimate, and to 1e-14 (no cancellation in m y0 G' + c y0 H)
    let got = r.y[0].to_f64();
    assert!(
        (got - x.y[0]).abs() <= 1e-14 * got.abs(),
        "{got} vs {}",
        x.y[0]
    );
    assert!(
        (got - x.y[0]).abs() <= x.y_error[0],
        "{got} vs {} ± {:e}",
        x.y[0],
        x.y_error[0]
    );
    // and 20 digits agree with 30 digits
    let r30 = solve_mp(
        &osc,
        &one,
        &zero,
        Derivative::Caputo,
        &f,
        &[Float::with_val(p, 6)],
        30,
    )
    .unwrap();
    let d = Float::with_val(p, &r30.y[0] - &r.y[0]).abs().to_f64();
    assert!(d <= 1e-19 * got.abs(), "20 vs 30 digits differ by {d:e}");
}
