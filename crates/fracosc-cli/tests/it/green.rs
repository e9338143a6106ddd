//! `fracosc green` against `tests/reference/green.json` (mpmath, two independent methods).

use crate::reference::{f, load};
use crate::support::{bad, json};

#[test]
fn f64_and_rug_paths_match_the_reference() {
    let r = load("green.json");
    let set = &r["parameter_sets"][0];
    let pts = set["points"].as_array().expect("points");
    let ts: Vec<&str> = pts.iter().map(|p| p["t"].as_str().expect("t")).collect();
    let tlist = ts.join(",");
    for (deriv, key) in [("0", "G"), ("1", "dG"), ("2", "d2G")] {
        let base = [
            "green", "--m", "1", "--c", "20", "--k", "400", "--alpha", "pi/4", "--deriv", deriv,
            "--t", &tlist,
        ];
        let out = json(&base);
        let vals = out["values"].as_array().expect("values");
        let scale = pts.iter().map(|p| f(&p[key]).abs()).fold(0.0, f64::max);
        for (p, v) in pts.iter().zip(vals) {
            let (want, got) = (f(&p[key]), f(v));
            let err = (got - want).abs() / scale.max(want.abs() * 1e3);
            assert!(err < 1e-14, "{key}({}) = {got}, want {want}", p["t"]);
        }
        // 30 digits from the rug path on a subset of points (t up to 50).
        let mut args = base.to_vec();
        args.extend(["--digits", "30"]);
        let out = json(&args);
        for (p, v) in pts.iter().zip(out["values"].as_array().expect("values")) {
            let want = p[key].as_str().expect("string");
            let got = v.as_str().expect("string");
            if want == "0" || got == "0" {
                assert_eq!(f(&p[key]), f(v), "{key}({})", p["t"]);
                continue;
            }
            let w = rug::Float::with_val(200, rug::Float::parse(want).expect("ref"));
            let g = rug::Float::with_val(200, rug::Float::parse(got).expect("value"));
            let rel = ((g - &w) / &w).abs().to_f64();
            assert!(
                rel < 1e-29,
                "{key}({}) = {got}, want {want} (rel {rel:e})",
                p["t"]
            );
        }
    }
}

#[test]
fn json_keys_follow_the_contract() {
    let out = json(&[
        "green",
        "--m",
        "1",
        "--c",
        "20",
        "--k",
        "400",
        "--alpha",
        "pi/4",
        "--t-range",
        "0:1:5",
    ]);
    for key in ["m", "c", "k", "alpha", "deriv", "digits", "t", "values"] {
        assert!(out.get(key).is_some(), "missing {key}");
    }
    assert_eq!(out["t"].as_array().map(Vec::len), Some(5));
    assert_eq!(out["deriv"], 0);
}

#[test]
fn bad_green_input() {
    let osc = ["green", "--m", "1", "--c", "20", "--k", "400", "--alpha"];
    let with = |alpha: &str, rest: &[&'static str]| {
        let mut v: Vec<String> = osc.iter().map(|s| s.to_string()).collect();
        v.push(alpha.to_string());
        v.extend(rest.iter().map(|s| s.to_string()));
        v
    };
    let run = |v: Vec<String>, needles: &[&str]| {
        let r: Vec<&str> = v.iter().map(String::as_str).collect();
        bad(&r, needles);
    };
    run(with("2", &["--t", "1"]), &["--alpha"]);
    run(with("2.5", &["--t", "1"]), &["--alpha"]);
    run(with("nan", &["--t", "1"]), &["--alpha"]);
    run(with("pi/4", &["--t=-1"]), &["--t"]);
    run(with("pi/4", &["--t", "1,x"]), &["--t"]);
    run(with("pi/4", &["--t-range", "0:1:1"]), &["--t-range"]);
    run(with("pi/4", &["--t-range", "0:1"]), &["--t-range"]);
    run(with("pi/4", &["--t", "1", "--deriv", "3"]), &["--deriv"]);
    run(with("pi/4", &["--t", "1", "--t-range", "0:1:3"]), &["--t"]);
    run(with("pi/4", &[]), &["--t"]);
    bad(
        &[
            "green", "--m", "0", "--c", "1", "--k", "1", "--alpha", "0.5", "--t", "1",
        ],
        &["--m"],
    );
    bad(
        &[
            "green", "--m", "1", "--c", "-1", "--k", "1", "--alpha", "0.5", "--t", "1",
        ],
        &["--c"],
    );
    bad(
        &[
            "green", "--m", "1", "--c", "1", "--k", "-1", "--alpha", "0.5", "--t", "1",
        ],
        &["--k"],
    );
    bad(
        &[
            "green", "--m", "inf", "--c", "1", "--k", "1", "--alpha", "0.5", "--t", "1",
        ],
        &["--m"],
    );
    bad(
        &[
            "green", "--c", "1", "--k", "1", "--alpha", "0.5", "--t", "1",
        ],
        &["--m"],
    );
}
