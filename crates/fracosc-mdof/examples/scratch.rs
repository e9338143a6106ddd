//! scratch
use fracosc_mdof::*;
use fracosc_response::Parallelism;
fn main() {
    // n = 1 vs green
    let s = System::new(0.75, &[vec![1.0]], &[vec![20.0]], &[vec![400.0]]).unwrap();
    let ts: Vec<f64> = (0..=20).map(|i| i as f64 * 0.25).collect();
    let g = MatrixGreen::new(&s, &ts).unwrap();
    println!("nodes {} zeros {:?} cut_err {:e}", g.cut_nodes(), g.zeros(), g.cut_error());
    let gr = fracosc_green::Green::new(fracosc_green::Oscillator::new(1.0, 20.0, 400.0, 0.75).unwrap()).unwrap();
    let mut worst: f64 = 0.0;
    for &t in &ts {
        let a = g.eval(t, MatrixKernel::G).unwrap()[0][0];
        let b = gr.eval(t, fracosc_green::Kernel::G).unwrap();
        worst = worst.max((a - b).abs());
    }
    println!("n=1 worst |G - green| = {worst:e}");
    // proportional 2-DOF: modal vs matrix
    let text = r#"{"alpha": 0.6, "M": [[1,0],[0,2]], "C": [[0.6,-0.2],[-0.2,0.4]], "K": [[3,-1],[-1,2]],
      "y0": [1, -0.5], "y1": [0.3, 0.2], "force": [{"harmonic": ["sin", 1.3, 0.7]}, {"exp": [2.718281828459045, -0.5, 0]}]}"#;
    let m = Model::from_json(text, &|_| unreachable!()).unwrap();
    let md = Modes::new(m.system()).unwrap();
    println!("proportional {} coupling {:e}", md.proportional(), md.coupling());
    let a = solve(&m, MdofMethod::Modal, &ts, Parallelism::Sequential).unwrap();
    let b = solve(&m, MdofMethod::Matrix, &ts, Parallelism::Sequential).unwrap();
    let mut worst: f64 = 0.0; let mut ymax: f64 = 0.0;
    let mut wd: f64 = 0.0;
    for i in 0..2 { for k in 0..ts.len() { worst = worst.max((a.y[i][k]-b.y[i][k]).abs()); wd = wd.max((a.ydot[i][k]-b.ydot[i][k]).abs()); ymax = ymax.max(a.y[i][k].abs()); } }
    println!("modal vs matrix: {:e} rel, ydot {:e}", worst / ymax, wd/ymax);
    for k in 0..ts.len() { println!("t={} dy={:e} dyd={:e} err_a={:e} err_b={:e}", ts[k], a.y[0][k]-b.y[0][k], a.ydot[0][k]-b.ydot[0][k], a.y_error[0][k], b.y_error[0][k]); }
    // free only / force only
    for t2 in [text.replace("\"force\"", "\"xforce\"").replace(", \"xforce\": [{\"harmonic\": [\"sin\", 1.3, 0.7]}, {\"exp\": [2.718281828459045, -0.5, 0]}]", ""),
               text.replace("\"y0\": [1, -0.5], \"y1\": [0.3, 0.2], ", "")] {
        let m = Model::from_json(&t2, &|_| unreachable!()).unwrap();
        let a = solve(&m, MdofMethod::Modal, &ts, Parallelism::Sequential).unwrap();
        let b = solve(&m, MdofMethod::Matrix, &ts, Parallelism::Sequential).unwrap();
        let mut worst: f64 = 0.0; let mut wd: f64 = 0.0;
        for i in 0..2 { for k in 0..ts.len() { worst = worst.max((a.y[i][k]-b.y[i][k]).abs()); wd = wd.max((a.ydot[i][k]-b.ydot[i][k]).abs()); } }
        println!("part: {worst:e} {wd:e}");
    }
    for c in ["rl", "caputo"] {
        let t2 = text.replace("\"y1\"", &format!("\"derivative\": \"{c}\", \"y1\""));
        let m = Model::from_json(&t2, &|_| unreachable!()).unwrap();
        let a = solve(&m, MdofMethod::Modal, &ts, Parallelism::Sequential).unwrap();
        let b = solve(&m, MdofMethod::Matrix, &ts, Parallelism::Sequential).unwrap();
        let mut worst: f64 = 0.0; let mut ymax: f64 = 0.0;
        for i in 0..2 { for k in 0..ts.len() { worst = worst.max((a.y[i][k]-b.y[i][k]).abs()).max((a.ydot[i][k]-b.ydot[i][k]).abs()); ymax = ymax.max(a.y[i][k].abs()); } }
        println!("{c}: modal vs matrix: {:e} rel; y[0][4] {} {}", worst / ymax, a.y[0][4], b.y[0][4]);
    }
}
#[allow(dead_code)]
fn detail() {}
