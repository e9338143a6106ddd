//! Every case of `tests/reference/response.json` (mpmath, two independent routes) through the
//! facade, by every method that applies, with the error measured relative to max|y| on the
//! reference grid.

use fracosc::{
    CoifletFamily, Derivative, Forcing, InitialConditions, Method, Oscillator, Parallelism,
    QuadratureOptions, WaveletOptions,
};

fn num(v: &serde_json::Value) -> f64 {
    v.as_str().expect("decimal string").parse().expect("number")
}

fn allowance(method: &str, key: &str) -> f64 {
    crate::tolerance::RESPONSE
        .iter()
        .find(|(m, k, _)| *m == method && *k == key)
        .map(|(_, _, a)| *a)
        .expect("listed")
}

fn forcing(expr: &str) -> (Forcing, Option<Forcing>) {
    // The exponential cases have a closed form; give both representations.
    let formula = Forcing::formula(expr).expect("reference formula parses");
    let exp = match expr {
        "1" => Some(Forcing::exp(std::f64::consts::E, 0.0, 0.0)),
        "exp(t)" => Some(Forcing::exp(std::f64::consts::E, 1.0, 0.0)),
        "exp(-t)" => Some(Forcing::exp(std::f64::consts::E, -1.0, 0.0)),
        "0" => Some(Ok(Forcing::none())),
        s => s
            .strip_prefix("exp(")
            .and_then(|r| r.strip_suffix("*t)"))
            .map(|v| Forcing::exp(std::f64::consts::E, v.parse().expect("rate"), 0.0)),
    }
    .map(|r| r.expect("valid exponential"));
    (formula, exp)
}

fn check(case: &serde_json::Value, method_name: &str, forcing: &Forcing, method: &Method) {
    let osc = Oscillator::new(
        1.0,
        num(&case["c"]),
        num(&case["k"]),
        std::f64::consts::FRAC_PI_4,
    )
    .expect("valid");
    let d = if case["derivative"]
        .as_str()
        .unwrap_or("")
        .starts_with("Caputo")
    {
        Derivative::Caputo
    } else {
        Derivative::RiemannLiouville
    };
    let ic = InitialConditions::new(num(&case["y0"]), num(&case["y1"]), d).expect("valid");
    let t: Vec<f64> = case["t"].as_array().expect("t").iter().map(num).collect();
    let r = fracosc::solve(&osc, &ic, forcing, method, &t, Parallelism::Sequential)
        .unwrap_or_else(|e| panic!("{} by {method_name}: {e}", case["id"]));
    for (key, got) in [("y", &r.y), ("yp", &r.ydot)] {
        let want: Vec<f64> = case[key]
            .as_array()
            .expect("values")
            .iter()
            .map(num)
            .collect();
        let scale = want.iter().map(|v| v.abs()).fold(0.0, f64::max);
        let err = got
            .iter()
            .zip(&want)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
            / scale;
        assert!(
            err <= allowance(method_name, key),
            "{} {key} by {method_name}: error {err:.2e} of max|{key}| exceeds {:.0e}",
            case["id"],
            allowance(method_name, key)
        );
    }
}

#[test]
fn every_reference_case_by_every_applicable_method() {
    let r = fracosc_tests::load("response.json").expect("reference");
    let cases = r["cases"].as_array().expect("cases");
    assert_eq!(cases.len(), 11);
    let quad = Method::Quadrature(QuadratureOptions::new(1e-14).expect("valid"));
    let wav = Method::Wavelet(WaveletOptions::new(6, CoifletFamily::Paper, 10).expect("valid"));
    for case in cases {
        let (formula, exp) = forcing(case["forcing"].as_str().expect("forcing"));
        if let Some(e) = &exp {
            check(case, "closed-form", e, &Method::ClosedForm);
        }
        if !exp
            .as_ref()
            .is_some_and(|f| matches!(f.kind(), fracosc::response::ForceKind::None))
        {
            check(case, "quadrature", &formula, &quad);
        }
        if case["id"] == "fig2" {
            check(case, "wavelet-j10", &formula, &wav);
        }
    }
}
