//! `fracosc mdof --digits D` above 15: the arbitrary-precision matrix route, against mpmath
//! (crates/fracosc-mdof/tests/data/matrix_green.json) and the f64 output, and its refusals
//! (exit 2 naming the flag).

use crate::support::{bad, fracosc, json, ok, temp_file};
use rug::Float;
use serde_json::Value;

const BUILDING: &str = r#"{"alpha": 0.6,
 "M": [[2, 0, 0], [0, 1.5, 0], [0, 0, 1]],
 "C": [[1.2, 0, 0], [0, 0, 0], [0, 0, 0]],
 "K": [[30, -12, 0], [-12, 20, -8], [0, -8, 8]],
 "y0": [0, 0, 0.1], "y1": [0, 0.2, 0], "derivative": "rl",
 "force": [{"harmonic": ["cos", 2.5, 1]}, null, null]}"#;

fn reference() -> Value {
    let text = include_str!("../../../fracosc-mdof/tests/data/matrix_green.json");
    let v: Value = serde_json::from_str(text).expect("reference json");
    v["systems"]
        .as_array()
        .expect("systems")
        .iter()
        .find(|s| s["name"] == "shear_building")
        .expect("shear building")
        .clone()
}

fn mp(s: &str) -> Float {
    Float::with_val(256, Float::parse(s).expect("decimal"))
}

/// `max |a − b| / max |b|`.
fn rel(a: &[Float], b: &[Float]) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.to_f64().abs()));
    let d = a.iter().zip(b).fold(0.0f64, |m, (x, y)| {
        m.max(Float::with_val(256, x - y).to_f64().abs())
    });
    d / scale
}

#[test]
fn thirty_digit_response_matches_mpmath_and_the_f64_output() {
    let p = temp_file("mdof-mp-building.json", BUILDING);
    let path = p.to_str().expect("path");
    let r = reference();
    let times: Vec<&str> = r["t"]
        .as_array()
        .expect("t")
        .iter()
        .map(|x| x.as_str().expect("t"))
        .collect();
    let tlist = times.join(",");
    let out = ok(&["mdof", "--model", path, "--t", &tlist, "--digits", "30"]);
    let f64_out = ok(&["mdof", "--model", path, "--t", &tlist]);
    let mut lines = out.lines();
    assert_eq!(lines.next(), Some("t,y1,y2,y3,ydot1,ydot2,ydot3"));
    let f64_rows: Vec<Vec<f64>> = f64_out
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|c| c.parse().expect("number")).collect())
        .collect();
    for (k, line) in lines.enumerate() {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), 7);
        // 30 significant digits printed
        let mantissa = cells[1]
            .split('e')
            .next()
            .expect("mantissa")
            .replace(['-', '.'], "");
        assert_eq!(mantissa.len(), 30, "{}", cells[1]);
        let y: Vec<Float> = cells[1..4].iter().map(|c| mp(c)).collect();
        let want: Vec<Float> = r["y_rl"][k]
            .as_array()
            .expect("row")
            .iter()
            .map(|x| mp(x.as_str().expect("s")))
            .collect();
        let d = rel(&y, &want);
        assert!(d <= 1e-20, "t = {}: {d:e} from mpmath", times[k]);
        let f: Vec<Float> = f64_rows[k][1..]
            .iter()
            .map(|&x| Float::with_val(53, x))
            .collect();
        let all: Vec<Float> = cells[1..].iter().map(|c| mp(c)).collect();
        assert!(
            rel(&f[..3], &all[..3]) <= 1e-13 && rel(&f[3..], &all[3..]) <= 1e-13,
            "t = {}: f64 route",
            times[k]
        );
    }
}

#[test]
fn green_to_25_digits_matches_mpmath_in_json() {
    let p = temp_file("mdof-mp-building-green.json", BUILDING);
    let r = reference();
    let js = json(&[
        "mdof",
        "--model",
        p.to_str().expect("path"),
        "--green",
        "--t",
        "0.5,6",
        "--digits",
        "25",
    ]);
    assert_eq!(js["zero_count"], 3);
    for (k, idx) in [(0usize, 1usize), (1, 5)] {
        let got: Vec<Float> = js["g"][k]
            .as_array()
            .expect("g row")
            .iter()
            .map(|x| mp(x.as_str().expect("string")))
            .collect();
        let want: Vec<Float> = r["G"][idx]
            .as_array()
            .expect("G")
            .iter()
            .map(|x| mp(x.as_str().expect("s")))
            .collect();
        let d = rel(&got, &want);
        assert!(d <= 1e-20, "G at t = {}: {d:e}", r["t"][idx]);
    }
}

#[test]
fn refusals_name_the_flag() {
    let p = temp_file("mdof-mp-refusals.json", BUILDING);
    let path = p.to_str().expect("path");
    bad(
        &["mdof", "--model", path, "--modes", "--digits", "20"],
        &["--modes", "--digits 15"],
    );
    bad(
        &[
            "mdof",
            "--model",
            path,
            "--covariance",
            "--psd",
            "white,1",
            "--digits",
            "20",
        ],
        &["--covariance", "--digits 15"],
    );
    bad(
        &[
            "mdof", "--model", path, "--method", "modal", "--t", "1", "--digits", "20",
        ],
        &["--method", "modal"],
    );
    bad(
        &["mdof", "--model", path, "--t", "1", "--digits", "61"],
        &["--digits", "60"],
    );
    // a formula force
    let q = temp_file(
        "mdof-mp-formula.json",
        r#"{"alpha": 0.5, "M": [[1, 0], [0, 1]], "C": [[0.3,0],[0,0]], "K": [[2,-1],[-1,1]], "force": [{"expr": "sin(t)"}, null]}"#,
    );
    bad(
        &[
            "mdof",
            "--model",
            q.to_str().expect("path"),
            "--t",
            "1",
            "--digits",
            "20",
        ],
        &["--digits", "harmonic and exp"],
    );
    // 11 degrees of freedom
    let n = 11;
    let diag = |x: f64| -> String {
        let rows: Vec<String> = (0..n)
            .map(|i| {
                let r: Vec<String> = (0..n)
                    .map(|j| {
                        if i == j {
                            format!("{}", x + i as f64)
                        } else {
                            "0".into()
                        }
                    })
                    .collect();
                format!("[{}]", r.join(","))
            })
            .collect();
        format!("[{}]", rows.join(","))
    };
    let big = temp_file(
        "mdof-mp-eleven.json",
        &format!(
            r#"{{"alpha": 0.5, "M": {}, "C": {}, "K": {}, "y0": [{}]}}"#,
            diag(1.0),
            diag(0.1),
            diag(2.0),
            vec!["1"; n].join(",")
        ),
    );
    bad(
        &[
            "mdof",
            "--model",
            big.to_str().expect("path"),
            "--t",
            "1",
            "--digits",
            "20",
        ],
        &["--digits", "at most 10 degrees of freedom"],
    );
    // the same model in f64 is fine
    let r = fracosc(&["mdof", "--model", big.to_str().expect("path"), "--t", "1"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
}
