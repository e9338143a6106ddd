//! `fracosc frf`: the contract's columns and keys, the α = 1 closed forms, the resonance row
//! (and its empty no-peak row), the rug path, and every bad-input path.

use crate::reference::f;
use crate::support::{bad, fracosc, json, ok};

const PAPER: [&str; 8] = ["--m", "1", "--c", "20", "--k", "400", "--alpha", "pi/4"];

fn args<'a>(extra: &[&'a str]) -> Vec<&'a str> {
    let mut a = vec!["frf"];
    a.extend(PAPER);
    a.extend(extra);
    a
}

#[test]
fn csv_columns_follow_the_contract() {
    let out = ok(&args(&["--omega", "0,1,20"]));
    let mut lines = out.lines();
    assert_eq!(
        lines.next(),
        Some("omega,re,im,abs,phase,loss_factor,k_eq,c_eq")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 3);
    // ω = 0: H = 1/k, no loss, c_eq unbounded (α < 1): an empty cell
    assert_eq!(rows[0][1].parse::<f64>().expect("re"), 1.0 / 400.0);
    assert_eq!(rows[0][7], "");
    for r in &rows[1..] {
        assert!(r.iter().all(|c| c.parse::<f64>().is_ok()), "{r:?}");
        let (re, im, abs) = (
            r[1].parse::<f64>().expect("re"),
            r[2].parse::<f64>().expect("im"),
            r[3].parse::<f64>().expect("abs"),
        );
        assert!((re.hypot(im) - abs).abs() <= 2e-16 * abs);
    }
}

#[test]
fn json_keys_follow_the_contract() {
    let v = json(&args(&["--omega-range", "0.1:100:5", "--log"]));
    for key in [
        "m",
        "c",
        "k",
        "alpha",
        "omega",
        "re",
        "im",
        "abs",
        "phase",
        "loss_factor",
        "k_eq",
        "c_eq",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    let w = v["omega"].as_array().expect("omega");
    assert_eq!(w.len(), 5);
    assert_eq!(f(&w[0]), 0.1);
    assert_eq!(f(&w[4]), 100.0);
    assert!((f(&w[2]) - 10f64.sqrt()).abs() < 1e-15 * 10f64.sqrt());
}

#[test]
fn viscous_damper_closed_form() {
    // α = 1: H(iω) = 1/(k − mω² + icω), loss factor cω/k, k_eq = k, c_eq = c
    let v = json(&[
        "frf", "--m", "2", "--c", "0.5", "--k", "3", "--alpha", "1", "--omega", "0.5,1.5",
    ]);
    for (i, w) in [0.5f64, 1.5].iter().enumerate() {
        let (a, b) = (3.0 - 2.0 * w * w, 0.5 * w);
        let d = a * a + b * b;
        let re = f(&v["re"][i]);
        let im = f(&v["im"][i]);
        assert!((re - a / d).abs() < 4e-16 * d.sqrt().recip());
        assert!((im + b / d).abs() < 4e-16 * d.sqrt().recip());
        assert_eq!(f(&v["k_eq"][i]), 3.0);
        assert_eq!(f(&v["c_eq"][i]), 0.5);
        assert!((f(&v["loss_factor"][i]) - 0.5 * w / 3.0).abs() < 2e-16);
    }
}

#[test]
fn thirty_digits_agree_with_f64() {
    let a = json(&args(&["--omega", "3,21,77", "--digits", "30"]));
    let b = json(&args(&["--omega", "3,21,77"]));
    for key in ["re", "im", "abs", "phase", "loss_factor", "k_eq", "c_eq"] {
        for i in 0..3 {
            let s = a[key][i].as_str().expect("string");
            assert!(s.len() >= 30, "{key}: {s}");
            let (x, y) = (f(&a[key][i]), f(&b[key][i]));
            // re and im are held to ulps of |H| (normwise), the rest to their own size
            let scale = if key == "re" || key == "im" {
                f(&a["abs"][i])
            } else {
                x.abs()
            };
            assert!((x - y).abs() <= 4e-16 * scale, "{key}[{i}]: {x} vs {y}");
        }
    }
}

#[test]
fn resonance_row() {
    let out = ok(&args(&["--resonance"]));
    let mut lines = out.lines();
    assert_eq!(
        lines.next(),
        Some("omega_peak,abs_peak,half_power_low,half_power_high,zeta_eq")
    );
    let row: Vec<f64> = lines
        .next()
        .expect("row")
        .split(',')
        .map(|c| c.parse().expect("number"))
        .collect();
    assert!(row[2] < row[0] && row[0] < row[3]);
    // viscous: ω_peak = √(k/m − c²/(2m²)), ζ_eq = c/(2√(km))
    let v = json(&[
        "frf",
        "--m",
        "1",
        "--c",
        "0.2",
        "--k",
        "1",
        "--alpha",
        "1",
        "--resonance",
    ]);
    assert!((f(&v["omega_peak"]) - 0.98f64.sqrt()).abs() < 2e-16);
    assert!((f(&v["zeta_eq"]) - 0.1).abs() < 2e-16);
}

#[test]
fn no_peak_prints_an_empty_row_and_exits_0() {
    let out = ok(&[
        "frf",
        "--m",
        "1",
        "--c",
        "2",
        "--k",
        "1",
        "--alpha",
        "1",
        "--resonance",
    ]);
    assert_eq!(
        out,
        "omega_peak,abs_peak,half_power_low,half_power_high,zeta_eq\n,,,,\n"
    );
    let v = json(&[
        "frf",
        "--m",
        "1",
        "--c",
        "2",
        "--k",
        "1",
        "--alpha",
        "1",
        "--resonance",
    ]);
    assert!(v["omega_peak"].is_null());
}

#[test]
fn alpha_up_to_two_is_accepted() {
    let v = json(&[
        "frf", "--m", "1", "--c", "0.1", "--k", "2", "--alpha", "1.9", "--omega", "1,10",
    ]);
    // for α > 1 the damper also acts as a negative spring: k_eq < k
    assert!(f(&v["k_eq"][1]) < 2.0);
    let r = fracosc(&[
        "frf",
        "--m",
        "1",
        "--c",
        "0.1",
        "--k",
        "2",
        "--alpha",
        "1.9",
        "--resonance",
        "--digits",
        "25",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
}

#[test]
fn bad_input_names_the_flag() {
    bad(&args(&["--omega", "-1"]), &["--omega", "-1"]);
    bad(&args(&["--omega", "1,x"]), &["--omega"]);
    bad(
        &args(&["--omega-range", "0:10:5", "--log"]),
        &["--omega-range", "W0 must be > 0"],
    );
    bad(&args(&["--omega-range", "10:1:5"]), &["--omega-range"]);
    bad(&args(&["--omega-range", "0:1:1"]), &["--omega-range", "N"]);
    bad(&args(&[]), &["--omega"]);
    bad(
        &[
            "frf", "--m", "1", "--c", "1", "--k", "1", "--alpha", "2", "--omega", "1",
        ],
        &["--alpha"],
    );
    bad(
        &[
            "frf", "--m", "0", "--c", "1", "--k", "1", "--alpha", "0.5", "--omega", "1",
        ],
        &["--m"],
    );
    bad(
        &[
            "frf", "--m", "1", "--c", "-1", "--k", "1", "--alpha", "0.5", "--omega", "1",
        ],
        &["--c"],
    );
    // H(i0) with k = 0 is unbounded
    bad(
        &[
            "frf", "--m", "1", "--c", "1", "--k", "0", "--alpha", "0.5", "--omega", "0",
        ],
        &["--omega", "unbounded"],
    );
    bad(&args(&["--omega", "1", "--digits", "0"]), &["--digits"]);
    // undamped: the peak is infinite
    bad(
        &[
            "frf",
            "--m",
            "1",
            "--c",
            "0",
            "--k",
            "1",
            "--alpha",
            "0.5",
            "--resonance",
        ],
        &["unbounded", "c = 0"],
    );
}

#[test]
fn omega_file_gives_the_rows_of_the_same_list() {
    use crate::support::{fracosc_stdin, temp_file};
    let list = ok(&args(&["--omega", "0.5,1e1,20,pi"]));
    let file = temp_file("frf-omega", "# frequencies\n0.5\n\n1e1\n20\npi\n");
    let path = file.to_str().expect("utf-8");
    assert_eq!(ok(&args(&["--omega-file", path])), list);
    // a CSV column by name, from standard input
    let csv = "omega,weight\n0.5,1\n1e1,2\n20,3\npi,4\n";
    let r = fracosc_stdin(&args(&["--omega-file", "-", "--column", "omega"]), csv);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(r.stdout, list);
    // more than 15 digits: the file's text is read exactly, as from --omega
    assert_eq!(
        ok(&args(&["--omega-file", path, "--digits", "20"])),
        ok(&args(&["--omega", "0.5,1e1,20,pi", "--digits", "20"]))
    );
}

#[test]
fn omega_file_refuses_bad_lines_by_number() {
    let neg = crate::support::temp_file("frf-omega-neg", "1\n2\n-3\n");
    bad(
        &args(&["--omega-file", neg.to_str().expect("utf-8")]),
        &["--omega-file", "line 3", ">= 0"],
    );
    let word = crate::support::temp_file("frf-omega-word", "1\nfast\n");
    bad(
        &args(&["--omega-file", word.to_str().expect("utf-8")]),
        &["--omega-file", "line 2", "fast"],
    );
    bad(
        &args(&["--omega", "1", "--column", "w"]),
        &["--column", "--omega-file"],
    );
    bad(
        &args(&["--omega", "1", "--omega-file", "-"]),
        &["--omega", "--omega-file"],
    );
}

#[test]
fn streamed_rows_equal_the_rows_of_single_frequencies() {
    // 10^5 rows (~17 MB of CSV, beyond the held first 4 MB: written while computing)
    let big = ok(&args(&["--omega-range", "0.01:1000:100000", "--log"]));
    let lines: Vec<&str> = big.lines().collect();
    assert_eq!(lines.len(), 100_001);
    assert_eq!(lines[0], "omega,re,im,abs,phase,loss_factor,k_eq,c_eq");
    // rows spread over every chunk, each recomputed alone from its printed ω
    for i in (1..lines.len()).step_by(4_999).chain([lines.len() - 1]) {
        let w = lines[i].split(',').next().expect("omega");
        let one = ok(&args(&["--omega", w]));
        assert_eq!(one.lines().nth(1), Some(lines[i]), "row {i}");
    }
    // the same rows with one thread, and the JSON columns of the same values
    let one_thread = {
        let mut a = vec!["--threads", "1"];
        a.extend(args(&["--omega-range", "0.01:1000:100000", "--log"]));
        ok(&a)
    };
    assert!(one_thread == big, "--threads 1 changes the output");
    let v = json(&args(&["--omega-range", "0.01:1000:100000", "--log"]));
    for (j, key) in ["re", "im", "abs", "phase", "loss_factor", "k_eq", "c_eq"]
        .iter()
        .enumerate()
    {
        let col = v[key].as_array().expect(key);
        assert_eq!(col.len(), 100_000);
        for i in (0..100_000).step_by(9_973) {
            let cell = lines[i + 1].split(',').nth(j + 1).expect("cell");
            assert_eq!(col[i].as_str().unwrap_or(""), cell, "{key} row {i}");
        }
    }
}
