//! scratch timing
use fracosc_mdof::*;
use std::time::Instant;
fn main() {
    let t: Vec<f64> = (0..1000).map(|i| 0.05 * (i + 1) as f64).collect();
    for (c, k) in [(0.02, 1e-4), (0.1, 1.0), (0.22, 4.0)] {
        let s = System::new(0.6, &[vec![1.0]], &[vec![c]], &[vec![k]]).unwrap();
        let t0 = Instant::now();
        let g = MatrixGreen::new(&s, &t).unwrap();
        println!("c {c} k {k}: setup {:?} nodes {} err {:e}", t0.elapsed(), g.cut_nodes(), g.cut_error());
    }
}
