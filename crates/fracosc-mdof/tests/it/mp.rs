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
