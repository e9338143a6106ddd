//! Speed of the Green's-function kernel as the response paths use it: `G` in f64 per time
//! point (fracosc-green) and the closed-form response (exponential force, Caputo initial
//! value) per call, best of several repetitions. Run the same program on two builds to
//! compare: `cargo run --example kernel_speed -p fracosc-response`.

#![allow(clippy::unwrap_used)]

use fracosc_green::{Green, Kernel, Oscillator as GreenOscillator};
use fracosc_response::{
    Derivative, Force, InitialConditions, Method, Oscillator, Parallelism, solve,
};
use std::time::Instant;

fn best<F: FnMut() -> f64>(reps: usize, mut f: F) -> f64 {
    let mut b = f64::INFINITY;
    let mut sink = 0.0;
    for _ in 0..reps {
        let t0 = Instant::now();
        sink += f();
        b = b.min(t0.elapsed().as_secs_f64());
    }
    assert!(sink.is_finite());
    b
}

fn main() {
    let cases = [
        (1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4),
        (1.0, 1.0, 1.0, 0.5),
        (2.0, 0.3, 5.0, 0.9),
    ];
    let ts: Vec<f64> = (1..=2000).map(|i| f64::from(i) * 0.025).collect();
    let mut total_g = 0.0;
    let mut total_r = 0.0;
    for (m, c, k, a) in cases {
        let g = Green::new(GreenOscillator::new(m, c, k, a).unwrap()).unwrap();
        let tg = best(7, || {
            ts.iter().map(|&t| g.eval(t, Kernel::G).unwrap()).sum()
        });
        let osc = Oscillator::new(m, c, k, a).unwrap();
        let ic = InitialConditions::new(1.0, 0.5, Derivative::Caputo).unwrap();
        let f = Force::exp(std::f64::consts::E, -6.0, 0.0).unwrap();
        let tr_pts: Vec<f64> = (1..=50).map(|i| f64::from(i) * 0.2).collect();
        let tr = best(7, || {
            solve(
                &osc,
                &ic,
                &f,
                &Method::ClosedForm,
                &tr_pts,
                Parallelism::Sequential,
            )
            .unwrap()
            .y
            .iter()
            .sum()
        });
        println!(
            "m={m} c={c} k={k} alpha={a:.4}: G f64 {:.1} ns per t, closed-form response {:.1} us per call (50 t)",
            tg / ts.len() as f64 * 1e9,
            tr * 1e6
        );
        total_g += tg / ts.len() as f64;
        total_r += tr;
    }
    println!(
        "total: G {:.1} ns per t, response {:.1} us",
        total_g * 1e9,
        total_r * 1e6
    );
}
