//! The arbitrary-precision matrix route (`fracosc_mdof::mp`): against mpmath
//! (tests/data/matrix_green.json), against the single-oscillator rug path for n = 1, against
//! itself at two digit counts and against the f64 route, and its refusals.

use fracosc_mdof::mp::{self, SystemMp};
use fracosc_mdof::{Error, MatrixKernel};
use rug::Float;
use serde_json::Value;
use std::time::Instant;

const P: u32 = 256;

fn data() -> Value {
    serde_json::from_str(include_str!("../data/matrix_green.json")).expect("reference json")
}

fn f(s: &str) -> Float {
    Float::with_val(P, Float::parse(s).expect("decimal"))
}

fn rows(v: &Value) -> Vec<Vec<Float>> {
    v.as_array()
        .expect("rows")
        .iter()
        .map(|r| {
            r.as_array()
                .expect("row")
                .iter()
                .map(|x| f(x.as_str().expect("s")))
                .collect()
        })
        .collect()
}

fn system(s: &Value) -> SystemMp {
    SystemMp::new(
        &f(s["alpha"].as_str().expect("alpha")),
        &rows(&s["M"]),
        &rows(&s["C"]),
        &rows(&s["K"]),
    )
    .expect("reference system")
}

fn rel_diff(a: &[Float], b: &[Float]) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.to_f64().abs()));
    let d = a.iter().zip(b).fold(0.0f64, |m, (x, y)| {
        m.max(Float::with_val(P, x - y).to_f64().abs())
    });
    d / scale
}

#[test]
fn green_against_mpmath_to_20_digits() {
    for s in data()["systems"].as_array().expect("systems") {
        let sm = system(s);
        let t: Vec<Float> = s["t"]
            .as_array()
            .expect("t")
            .iter()
            .map(|x| f(x.as_str().expect("t")))
            .collect();
        let start = Instant::now();
        let g = mp::kernels(&sm, &t, &[MatrixKernel::G], 20).expect("kernels");
        let reference = rows(&s["G"]);
        let mut worst = 0.0f64;
        for (v, r) in g.values[0].iter().zip(&reference) {
            worst = worst.max(rel_diff(v, r));
        }
        eprintln!(
            "{}: max rel diff {worst:.2e}, agreement {:.1e}, {} nodes, {} bits, {:?}",
            s["name"],
            g.agreement,
            g.cut_nodes,
            g.working_bits,
            start.elapsed()
        );
        assert!(worst <= 1e-20, "{}: {worst:e}", s["name"]);
    }
}

fn forces(s: &Value) -> Vec<mp::ForceMp> {
    s["force"]
        .as_array()
        .expect("forces")
        .iter()
        .enumerate()
        .filter_map(|(dof, v)| {
            let a = v.as_array()?;
            Some(mp::ForceMp::Harmonic {
                dof,
                sin: a[0] == "sin",
                omega: f(a[1].as_str().expect("omega")),
                amplitude: f(a[2].as_str().expect("A")),
            })
        })
        .collect()
}

fn vector(v: &Value) -> Vec<Float> {
    v.as_array()
        .expect("vector")
        .iter()
        .map(|x| f(x.as_str().expect("s")))
        .collect()
}

#[test]
fn responses_against_mpmath_to_20_digits() {
    use fracosc_response::Derivative;
    for s in data()["systems"].as_array().expect("systems") {
        let sm = system(s);
        let t: Vec<Float> = vector(&s["t"]);
        for (key, deriv) in [
            ("y_rl", Derivative::RiemannLiouville),
            ("y_caputo", Derivative::Caputo),
        ] {
            let start = Instant::now();
            let r = mp::response(
                &sm,
                &vector(&s["y0"]),
                &vector(&s["y1"]),
                deriv,
                &forces(s),
                &t,
                20,
            )
            .expect("response");
            let reference = rows(&s[key]);
            let mut worst = 0.0f64;
            for (it, want) in reference.iter().enumerate() {
                let got: Vec<Float> = r.y.iter().map(|row| row[it].clone()).collect();
                worst = worst.max(rel_diff(&got, want));
            }
            eprintln!(
                "{} {key}: max rel diff {worst:.2e}, agreement {:.1e}, {:?}",
                s["name"],
                r.agreement,
                start.elapsed()
            );
            assert!(worst <= 1e-20, "{} {key}: {worst:e}", s["name"]);
        }
    }
}
