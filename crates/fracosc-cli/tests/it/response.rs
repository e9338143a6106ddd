//! `fracosc response` and `fracosc figure` end to end: the paper's Fig. 2 case against the
//! reference, CSV forcing, and every bad-input path.

use crate::reference::{f, load};
use crate::support::{bad, fracosc, json};

const OSC: [&str; 9] = [
    "response", "--m", "1", "--c", "20", "--k", "400", "--alpha", "pi/4",
];

fn args<'a>(rest: &[&'a str]) -> Vec<&'a str> {
    let mut v = OSC.to_vec();
    v.extend_from_slice(rest);
    v
}

#[test]
fn fig2_case_by_each_method_matches_the_reference() {
    let r = load("response.json");
    let case = r["cases"]
        .as_array()
        .expect("cases")
        .iter()
        .find(|c| c["id"] == "fig2")
        .expect("fig2");
    let ts: Vec<&str> = case["t"]
        .as_array()
        .expect("t")
        .iter()
        .map(|v| v.as_str().expect("t"))
        .collect();
    let tlist = ts.join(",");
    let want: Vec<f64> = case["y"].as_array().expect("y").iter().map(f).collect();
    let scale = want.iter().map(|v| v.abs()).fold(0.0, f64::max);
    for (method, tol, force) in [
        ("auto", 1e-14, ["--force-exp", "e,-6,0"]),
        ("closed-form", 1e-14, ["--force-exp", "e,-6,0"]),
        ("auto", 1e-13, ["--force", "exp(-6*t)"]),
        ("quadrature", 1e-13, ["--force", "exp(-6*t)"]),
        ("wavelet", 2e-6, ["--force", "exp(-6*t)"]),
    ] {
        let out = json(&args(&[
            force[0], force[1], "--method", method, "--t", &tlist,
        ]));
        let got: Vec<f64> = out["y"].as_array().expect("y").iter().map(f).collect();
        let err = got
            .iter()
            .zip(&want)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
            / scale;
        assert!(err < tol, "{method} {force:?}: error {err:e}");
        let used = out["method"].as_str().expect("method");
        if method != "auto" {
            assert_eq!(used, method);
        } else {
            assert!(used == "closed-form" || used == "quadrature", "{used}");
        }
        for key in [
            "m",
            "c",
            "k",
            "alpha",
            "y0",
            "y1",
            "derivative",
            "method",
            "t",
            "y",
            "ydot",
        ] {
            assert!(out.get(key).is_some(), "missing {key}");
        }
    }
}

#[test]
fn csv_forcing_runs_by_convolution() {
    let dir = std::env::temp_dir().join(format!("fracosc-csv-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("force.csv");
    let mut text = String::from("t,f\n");
    for i in 0..=2000 {
        let t = f64::from(i) / 1000.0;
        text.push_str(&format!("{t},{}\n", (-6.0 * t).exp()));
    }
    std::fs::write(&path, text).expect("write csv");
    let p = path.to_str().expect("utf8 path");
    let out = json(&args(&["--force-csv", p, "--t", "0.5,1,2"]));
    assert_eq!(out["method"], "convolution");
    // y(0.5) of Fig. 2's case (reference 2.0439443e-4); second-order in the sample step.
    let y = f(&out["y"][0]);
    assert!((y - 2.0439443087960968e-4).abs() < 1e-8, "{y}");

    std::fs::write(&path, "t,f\n0,1\n0.5,abc\n").expect("write csv");
    bad(
        &args(&["--force-csv", p, "--t", "0.1"]),
        &["--force-csv", "abc"],
    );
    std::fs::write(&path, "t,f\n0,1\n0.5,NaN\n").expect("write csv");
    bad(
        &args(&["--force-csv", p, "--t", "0.1"]),
        &["--force-csv", "NaN"],
    );
    std::fs::write(&path, "0,1\n0.5,2\n").expect("write csv");
    bad(
        &args(&["--force-csv", p, "--t", "0.1"]),
        &["--force-csv", "header"],
    );
    std::fs::write(&path, "t,f\n0,1\n0,2\n").expect("write csv");
    bad(&args(&["--force-csv", p, "--t", "0.1"]), &["--force-csv"]);
    bad(
        &args(&["--force-csv", "/nonexistent/force.csv", "--t", "0.1"]),
        &["--force-csv"],
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_response_input() {
    bad(&args(&["--force", "exp(-6*t", "--t", "1"]), &["--force"]);
    bad(
        &args(&["--force", "foo(t)", "--t", "1"]),
        &["--force", "foo"],
    );
    bad(
        &args(&["--force", "exp(-6*t)", "--method", "magic", "--t", "1"]),
        &["magic"],
    );
    bad(
        &args(&[
            "--force",
            "exp(-6*t)",
            "--method",
            "closed-form",
            "--t",
            "1",
        ]),
        &["closed-form"],
    );
    bad(
        &args(&["--force-exp", "e,-6", "--t", "1"]),
        &["--force-exp"],
    );
    bad(
        &args(&["--force-exp", "-2,1,0", "--t", "1"]),
        &["--force-exp"],
    );
    bad(
        &args(&["--force-harmonic", "tan,3", "--t", "1"]),
        &["--force-harmonic", "tan"],
    );
    bad(
        &args(&["--force-harmonic", "sin,nan", "--t", "1"]),
        &["--force-harmonic"],
    );
    bad(
        &args(&["--force", "1", "--force-exp", "e,1,0", "--t", "1"]),
        &["--force"],
    );
    bad(&args(&["--y0", "x", "--t", "1"]), &["--y0"]);
    bad(
        &args(&["--derivative", "grunwald", "--t", "1"]),
        &["grunwald"],
    );
    bad(
        &args(&[
            "--force",
            "exp(-6*t)",
            "--method",
            "wavelet",
            "--coiflet-n",
            "5",
            "--t",
            "1",
        ]),
        &["coiflet-n"],
    );
    bad(
        &args(&[
            "--force",
            "exp(-6*t)",
            "--method",
            "wavelet",
            "--scale",
            "99",
            "--t",
            "1",
        ]),
        &["scale"],
    );
    bad(
        &args(&["--force", "exp(-6*t)", "--t-range", "0:2:1"]),
        &["--t-range"],
    );
    bad(&args(&["--force", "exp(-6*t)"]), &["--t"]);
    bad(
        &[
            "response", "--m", "1", "--c", "20", "--k", "400", "--alpha", "2", "--t", "1",
        ],
        &["--alpha"],
    );
    bad(
        &[
            "response", "--m", "0", "--c", "20", "--k", "400", "--alpha", "0.5", "--t", "1",
        ],
        &["--m"],
    );
}

#[test]
fn figure_bad_input_and_help() {
    bad(&["figure", "5", "--out", "/tmp/x"], &["5"]);
    bad(&["figure", "all"], &["--out"]);
    let r = fracosc(&["--help"]);
    assert_eq!(r.code, 0);
    for cmd in ["ml", "green", "response", "coiflet", "figure"] {
        assert!(r.stdout.contains(cmd), "--help does not list {cmd}");
    }
}
