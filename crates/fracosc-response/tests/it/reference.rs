//! Comparisons with `tests/reference/response.json` (mpmath, 40 digits).

use crate::allowance::{ALLOWANCE, GREEN_JSON_MAX_RELATIVE, GREEN_JSON_TAIL_RELATIVE};
use fracosc_response::*;
use serde_json::Value;

pub(crate) struct Case {
    pub id: String,
    pub osc: Oscillator,
    pub ic: InitialConditions,
    pub forcing: String,
    pub t: Vec<f64>,
    pub y: Vec<f64>,
    pub yp: Vec<f64>,
}

fn num(v: &Value) -> f64 {
    match v {
        Value::String(s) => match s.as_str() {
            "pi/4" => std::f64::consts::FRAC_PI_4,
            _ => s.parse().expect("decimal"),
        },
        Value::Number(n) => n.as_f64().expect("number"),
        _ => panic!("not a number: {v}"),
    }
}

pub(crate) fn cases() -> Vec<Case> {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/reference/response.json"
    ))
    .expect("reference file");
    let v: Value = serde_json::from_str(&text).expect("json");
    let mut out = Vec::new();
    for c in v["cases"].as_array().expect("cases") {
        let osc =
            Oscillator::new(num(&c["m"]), num(&c["c"]), num(&c["k"]), num(&c["alpha"])).unwrap();
        let der = if c["derivative"].as_str().unwrap().starts_with("Caputo") {
            Derivative::Caputo
        } else {
            Derivative::RiemannLiouville
        };
        let ic = InitialConditions::new(num(&c["y0"]), num(&c["y1"]), der).unwrap();
        let vec = |k: &str| {
            c[k].as_array()
                .unwrap()
                .iter()
                .map(num)
                .collect::<Vec<f64>>()
        };
        out.push(Case {
            id: c["id"].as_str().unwrap().to_string(),
            osc,
            ic,
            forcing: c["forcing"].as_str().unwrap().to_string(),
            t: vec("t"),
            y: vec("y"),
            yp: vec("yp"),
        });
    }
    out
}

/// The forcing as a closed-form force: "0", "1", "exp(V*t)".
pub(crate) fn closed_force(s: &str) -> Force {
    match s {
        "0" => Force::none(),
        "1" => Force::exp(std::f64::consts::E, 0.0, 0.0).unwrap(),
        "exp(t)" => Force::exp(std::f64::consts::E, 1.0, 0.0).unwrap(),
        "exp(-t)" => Force::exp(std::f64::consts::E, -1.0, 0.0).unwrap(),
        _ => {
            let v: f64 = s
                .strip_prefix("exp(")
                .and_then(|r| r.strip_suffix("*t)"))
                .expect("exp(v*t)")
                .parse()
                .unwrap();
            Force::exp(std::f64::consts::E, v, 0.0).unwrap()
        }
    }
}

/// max |v − r| / max |r| for y and ẏ.
pub(crate) fn errors(case: &Case, r: &Response) -> (f64, f64) {
    let scale = |v: &[f64]| v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let ey =
        r.y.iter()
            .zip(&case.y)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
            / scale(&case.y);
    let eyp = r
        .ydot
        .iter()
        .zip(&case.yp)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
        / scale(&case.yp);
    (ey, eyp)
}

fn allowance(m: MethodUsed) -> f64 {
    ALLOWANCE
        .iter()
        .find(|(k, _)| *k == m)
        .map(|(_, v)| *v)
        .unwrap()
}

fn check(method: Method, force_of: impl Fn(&Case) -> Force) {
    for case in cases() {
        let force = force_of(&case);
        let r = solve(
            &case.osc,
            &case.ic,
            &force,
            &method,
            &case.t,
            Parallelism::Sequential,
        )
        .unwrap();
        let (ey, eyp) = errors(&case, &r);
        let tol = allowance(r.method);
        println!(
            "{:>32} {:>12} y {:.2e} y' {:.2e}",
            case.id,
            r.method.name(),
            ey,
            eyp
        );
        assert!(
            ey <= tol && eyp <= tol,
            "{}: {} y {ey:e} y' {eyp:e}",
            case.id,
            r.method.name()
        );
        // the error estimates cover the error (the reference's own 40 digits aside)
        for i in 0..case.t.len() {
            assert!(
                (r.y[i] - case.y[i]).abs() <= r.y_error[i] + 1e-30 * case.y[i].abs(),
                "{} t={} err {} est {}",
                case.id,
                case.t[i],
                (r.y[i] - case.y[i]).abs(),
                r.y_error[i]
            );
        }
    }
}

#[test]
fn closed_form_matches_reference() {
    check(Method::ClosedForm, |c| closed_force(&c.forcing));
}

#[test]
fn quadrature_matches_reference() {
    check(
        Method::Quadrature(QuadratureOptions::new(1e-15).unwrap()),
        |c| Force::formula(&c.forcing).unwrap(),
    );
}

#[test]
fn convolution_matches_reference() {
    check(
        Method::Convolution(ConvolutionOptions::new(20_000).unwrap()),
        |c| Force::formula(&c.forcing).unwrap(),
    );
}

#[test]
fn auto_reports_method() {
    let case = &cases()[0];
    let f = closed_force(&case.forcing);
    let r = solve(
        &case.osc,
        &case.ic,
        &f,
        &Method::Auto,
        &case.t,
        Parallelism::Rayon,
    )
    .unwrap();
    assert_eq!(r.method, MethodUsed::ClosedForm);
    let g = Force::formula(&case.forcing).unwrap();
    let r2 = solve(
        &case.osc,
        &case.ic,
        &g,
        &Method::Auto,
        &case.t,
        Parallelism::Sequential,
    )
    .unwrap();
    assert_eq!(r2.method, MethodUsed::Quadrature);
    let r3 = solve(
        &case.osc,
        &case.ic,
        &g,
        &Method::Auto,
        &case.t,
        Parallelism::Rayon,
    )
    .unwrap();
    assert_eq!(r2, r3, "thread count must not change results");
}

#[test]
fn convolution_is_second_order() {
    let case = cases().into_iter().find(|c| c.id == "fig2").unwrap();
    let f = Force::formula(&case.forcing).unwrap();
    let mut errs = Vec::new();
    for steps in [500usize, 1000, 2000, 4000] {
        let m = Method::Convolution(ConvolutionOptions::new(steps).unwrap());
        let r = solve(
            &case.osc,
            &case.ic,
            &f,
            &m,
            &case.t,
            Parallelism::Sequential,
        )
        .unwrap();
        errs.push(errors(&case, &r).0);
    }
    for w in errs.windows(2) {
        let order = (w[0] / w[1]).log2();
        println!("errors {errs:?} order {order:.3}");
        assert!((1.9..2.1).contains(&order), "order {order} from {errs:?}");
    }
}

#[test]
fn wavelet_converges_like_the_errata_say() {
    // ERRATA.md: Table-1 N = 6 on Fig. 2's case, max absolute error of y:
    // 1.8e-5 (j=4), 1.7e-7 (j=6), 2.6e-9 (j=8)
    let case = cases().into_iter().find(|c| c.id == "fig2").unwrap();
    let f = Force::formula(&case.forcing).unwrap();
    let mut last = f64::INFINITY;
    for (j, claim) in [(4u32, 1.8e-5), (6, 1.7e-7), (8, 2.6e-9)] {
        let m = Method::Wavelet(WaveletOptions::new(6, CoifletFamily::Paper, j).unwrap());
        let r = solve(
            &case.osc,
            &case.ic,
            &f,
            &m,
            &case.t,
            Parallelism::Sequential,
        )
        .unwrap();
        let scale = case.y.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        let (ey, eyp) = errors(&case, &r);
        let ey = ey * scale;
        println!("wavelet j={j}: y {ey:.2e} (errata {claim:.1e}) y' {eyp:.2e}");
        assert!(
            ey < 3.0 * claim && ey > claim / 3.0,
            "j={j}: {ey:e} vs {claim:e}"
        );
        assert!(ey < last);
        last = ey;
    }
}

#[test]
fn green_function_matches_green_json() {
    // G = y for y1 = 1/m (m = 1); G' its velocity; G'' the velocity for RL y0 = 1/m
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/reference/green.json"
    ))
    .unwrap();
    let v: Value = serde_json::from_str(&text).unwrap();
    let set = &v["parameter_sets"][0];
    let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4).unwrap();
    let pts = set["points"].as_array().unwrap();
    let t: Vec<f64> = pts.iter().map(|p| num(&p["t"])).collect();
    let g1 = solve(
        &osc,
        &InitialConditions::new(0.0, 1.0, Derivative::RiemannLiouville).unwrap(),
        &Force::none(),
        &Method::Auto,
        &t,
        Parallelism::Sequential,
    )
    .unwrap();
    let g2 = solve(
        &osc,
        &InitialConditions::new(1.0, 0.0, Derivative::RiemannLiouville).unwrap(),
        &Force::none(),
        &Method::Auto,
        &t,
        Parallelism::Sequential,
    )
    .unwrap();
    let col = |k: &str| pts.iter().map(|p| num(&p[k])).collect::<Vec<f64>>();
    let (g, dg, d2g) = (col("G"), col("dG"), col("d2G"));
    let max = |v: &[f64]| v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    for i in 0..t.len() {
        // oscillatory stretch: relative to max|.|; tail (t ≥ 5): relative to the value
        let tail = t[i] >= 5.0;
        for (name, got, want, scale) in [
            ("G", g1.y[i], g[i], max(&g)),
            ("G'", g1.ydot[i], dg[i], max(&dg)),
            ("G''", g2.ydot[i], d2g[i], max(&d2g)),
        ] {
            let err = (got - want).abs();
            let (bound, what) = if tail {
                (GREEN_JSON_TAIL_RELATIVE * want.abs(), "relative")
            } else {
                (GREEN_JSON_MAX_RELATIVE * scale, "max-relative")
            };
            println!(
                "t={:>8} {name:>4} err {:.2e} ({what} {:.2e})",
                t[i],
                err,
                if tail { err / want.abs() } else { err / scale }
            );
            assert!(err <= bound, "t={} {name}: {got} vs {want}", t[i]);
        }
    }
}
