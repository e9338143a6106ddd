//! scratch timing
use fracosc_mdof::*;
use fracosc_response::Parallelism;
use std::time::Instant;
fn chain(n: usize, c_np: bool) -> String {
    let mut m = vec![vec![0.0; n]; n];
    let mut k = vec![vec![0.0; n]; n];
    let mut c = vec![vec![0.0; n]; n];
    for i in 0..n {
        m[i][i] = 1.0;
        k[i][i] = if i + 1 < n { 2.0 } else { 1.0 };
        if i + 1 < n { k[i][i+1] = -1.0; k[i+1][i] = -1.0; }
    }
    for i in 0..n { for j in 0..n { c[i][j] = if c_np { 0.0 } else { 0.02 * m[i][j] + 0.05 * k[i][j] }; } }
    if c_np { c[0][0] = 0.5; c[n/2][n/2] = 0.3; c[n/2][n/2+1] = -0.3; c[n/2+1][n/2] = -0.3; c[n/2+1][n/2+1] = 0.3; }
    let mut f = vec!["null".to_string(); n];
    f[n-1] = r#"{"harmonic": ["sin", 0.7, 1]}"#.into();
    format!(r#"{{"alpha": 0.6, "M": {:?}, "C": {:?}, "K": {:?}, "force": [{}]}}"#, m, c, k, f.join(","))
}
fn main() {
    let t: Vec<f64> = (0..1000).map(|i| 0.05 * (i + 1) as f64).collect();
    let m = Model::from_json(&chain(200, false), &|_| unreachable!()).unwrap();
    let t0 = Instant::now();
    let r = solve(&m, MdofMethod::Modal, &t, Parallelism::Rayon).unwrap();
    println!("200-DOF modal: {:?} y_top(50)={}", t0.elapsed(), r.y[199][999]);
    let m = Model::from_json(&chain(20, true), &|_| unreachable!()).unwrap();
    let t0 = Instant::now();
    let g = MatrixGreen::new(m.system(), &t).unwrap();
    let t1 = t0.elapsed();
    let mut s = 0.0;
    for &x in &t { s += g.eval(x, MatrixKernel::G).unwrap()[3][7]; }
    println!("20-DOF G: setup {:?} total {:?} nodes {} zeros {} sum {s}", t1, t0.elapsed(), g.cut_nodes(), g.zeros().len());
}
