//! `fracosc ml` against the reference values and known identities.

use crate::support::{bad, json, ok};

fn num(v: &serde_json::Value) -> f64 {
    v.as_str()
        .expect("decimal string")
        .parse()
        .expect("a number")
}

#[test]
fn exp_and_cos_identities_in_f64() {
    let v = json(&["ml", "--alpha", "1", "--beta", "1", "--z", "-3,0.5,2i"]);
    let vals = v["values"].as_array().expect("values");
    // Within 10·κ·eps, κ = max(1, |z|) the conditioning of exp.
    let tol = |z: f64| 10.0 * f64::EPSILON * z.abs().max(1.0);
    let rel = |got: f64, want: f64| ((got - want) / want).abs();
    assert!(rel(num(&vals[0]["re"]), (-3.0f64).exp()) < tol(3.0));
    assert!(rel(num(&vals[1]["re"]), 0.5f64.exp()) < tol(0.5));
    // e^{2i}
    assert!((num(&vals[2]["re"]) - 2.0f64.cos()).abs() < tol(2.0));
    assert!((num(&vals[2]["im"]) - 2.0f64.sin()).abs() < tol(2.0));
    let v = json(&["ml", "--alpha", "2", "--beta", "1", "--z=-4"]);
    assert!((num(&v["values"][0]["re"]) - 2.0f64.cos()).abs() < 10.0 * f64::EPSILON * 4.0);
    assert_eq!(v["alpha"], 2.0);
    assert_eq!(v["deriv"], 0);
    assert!(v["gamma"].is_null());
}

#[test]
fn rug_path_prints_the_digits_asked_for() {
    let v = json(&[
        "ml", "--alpha", "1", "--beta", "1", "--digits", "40", "--z", "1",
    ]);
    let s = v["values"][0]["re"].as_str().expect("string");
    assert!(
        s.starts_with("2.718281828459045235360287471352662497757"),
        "{s}"
    );
    assert_eq!(v["digits"], 40);
}

#[test]
fn csv_has_a_header_and_one_row_per_point() {
    let out = ok(&[
        "ml", "--alpha", "pi/4", "--beta", "2-pi/4", "--z", "-1,-2,-3",
    ]);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 4);
    assert_eq!(lines[0], "z_re,z_im,re,im");
}

#[test]
fn bad_ml_input() {
    bad(
        &["ml", "--alpha", "0", "--beta", "1", "--z", "1"],
        &["--alpha"],
    );
    bad(
        &["ml", "--alpha", "-1", "--beta", "1", "--z", "1"],
        &["--alpha"],
    );
    bad(
        &["ml", "--alpha", "x", "--beta", "1", "--z", "1"],
        &["--alpha"],
    );
    bad(
        &["ml", "--alpha", "1", "--beta", "nan", "--z", "1"],
        &["--beta"],
    );
    bad(
        &["ml", "--alpha", "1", "--beta", "1", "--z", "1+"],
        &["--z"],
    );
    bad(
        &[
            "ml", "--alpha", "1", "--beta", "1", "--gamma", "0", "--z", "1",
        ],
        &["--gamma"],
    );
    bad(
        &[
            "ml", "--alpha", "1", "--beta", "1", "--digits", "0", "--z", "1",
        ],
        &["--digits"],
    );
    bad(&["ml", "--alpha", "1", "--beta", "1"], &["--z"]);
}
