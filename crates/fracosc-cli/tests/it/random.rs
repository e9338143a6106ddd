//! `fracosc random`: the contract's columns and keys, the α = 1 white-noise closed forms, the
//! Kanai–Tajimi and tabulated PSDs, the variances from rest, and every bad-input path.

use crate::reference::f;
use crate::support::{bad, json, ok};
use std::f64::consts::PI;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn white_noise_viscous_closed_forms() {
    let out = ok(&[
        "random",
        "--m",
        "2",
        "--c",
        "0.3",
        "--k",
        "5",
        "--alpha",
        "1",
        "--psd",
        "white,0.7",
    ]);
    let mut lines = out.lines();
    assert_eq!(lines.next(), Some("sigma2_y,sigma2_ydot"));
    let row: Vec<f64> = lines
        .next()
        .expect("row")
        .split(',')
        .map(|c| c.parse().expect("number"))
        .collect();
    assert!(rel(row[0], PI * 0.7 / (0.3 * 5.0)) < 1e-13);
    assert!(rel(row[1], PI * 0.7 / (0.3 * 2.0)) < 1e-13);
}

#[test]
fn json_keys_and_kanai_tajimi() {
    let v = json(&[
        "random",
        "--m",
        "1",
        "--c",
        "20",
        "--k",
        "400",
        "--alpha",
        "pi/4",
        "--psd",
        "kanai-tajimi,1,15.6,0.6",
    ]);
    assert!(f(&v["sigma2_y"]) > 0.0 && f(&v["sigma2_ydot"]) > 0.0);
}

#[test]
fn tabulated_psd_from_csv() {
    let dir = std::env::temp_dir().join(format!("fracosc-random-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let table = dir.join("psd.csv");
    std::fs::write(
        &table,
        "omega,S\n# the table of tests/data/table.json\n0,1\n0.5,2\n1.5,0.5\n2,3\n2.5,1\n6,0\n",
    )
    .expect("write");
    let spec = format!("csv,{}", table.display());
    let v = json(&[
        "random", "--m", "1", "--c", "0.5", "--k", "4", "--alpha", "0.7", "--psd", &spec,
    ]);
    // mpmath, 30 digits (crates/fracosc-frequency/tests/data/reference_table.py)
    assert!(
        rel(
            f(&v["sigma2_y"]),
            "4.142966563524067809750038"
                .parse::<f64>()
                .expect("decimal")
        ) < 1e-13
    );
    assert!(
        rel(
            f(&v["sigma2_ydot"]),
            "16.95136415701542487152999"
                .parse::<f64>()
                .expect("decimal")
        ) < 1e-13
    );
    // the same to 24 digits by the rug path, the table read exactly; the reference took
    // α = 0.7 as the f64 nearest 0.7, which the rug path reads exactly when written out (with
    // `--alpha 0.7` it computes for 0.7 itself: 4.142966563524067506…, 7e-17 away)
    let v = json(&[
        "random",
        "--m",
        "1",
        "--c",
        "0.5",
        "--k",
        "4",
        "--alpha",
        "0.6999999999999999555910790149937383830547332763671875",
        "--psd",
        &spec,
        "--digits",
        "24",
    ]);
    assert_eq!(v["sigma2_y"].as_str(), Some("4.14296656352406780975004e0"));
    assert_eq!(
        v["sigma2_ydot"].as_str(),
        Some("1.69513641570154248715300e1")
    );
    std::fs::write(&table, "0,1\n2,-1\n").expect("write");
    bad(
        &[
            "random", "--m", "1", "--c", "0.5", "--k", "4", "--alpha", "0.7", "--psd", &spec,
        ],
        &["--psd", "row 2"],
    );
    std::fs::write(&table, "0,1\n2,1\n1,1\n").expect("write");
    bad(
        &[
            "random", "--m", "1", "--c", "0.5", "--k", "4", "--alpha", "0.7", "--psd", &spec,
        ],
        &["--psd", "does not increase"],
    );
    std::fs::write(&table, "0,1\n2,x\n").expect("write");
    bad(
        &[
            "random", "--m", "1", "--c", "0.5", "--k", "4", "--alpha", "0.7", "--psd", &spec,
        ],
        &["--psd", "line 2"],
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn variances_from_rest_approach_the_stationary_value() {
    let base = [
        "random", "--m", "1", "--c", "1", "--k", "4", "--alpha", "0.5", "--psd", "white,1",
    ];
    let out = ok(&[&base[..], &["--t-range", "0:50:6"]].concat());
    let mut lines = out.lines();
    assert_eq!(lines.next(), Some("t,sigma2_y,sigma2_ydot"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse().expect("number")).collect())
        .collect();
    assert_eq!(rows.len(), 6);
    assert_eq!(rows[0][1], 0.0);
    let s = json(&base);
    let stat = f(&s["sigma2_y"]);
    assert!(rows[5][1] < stat && rel(rows[5][1], stat) < 1e-3);
    let v = json(&[&base[..], &["--t", "1,2"]].concat());
    for key in ["t", "sigma2_y", "sigma2_ydot"] {
        assert_eq!(v[key].as_array().expect(key).len(), 2);
    }
}

#[test]
fn bad_input_names_the_flag() {
    let osc = [
        "random", "--m", "1", "--c", "1", "--k", "4", "--alpha", "0.5",
    ];
    let with = |extra: &[&'static str]| -> Vec<&'static str> { [&osc[..], extra].concat() };
    bad(&with(&["--psd", "white,-1"]), &["--psd", "S0"]);
    bad(&with(&["--psd", "pink,1"]), &["--psd"]);
    bad(
        &with(&["--psd", "kanai-tajimi,1,0,0.5"]),
        &["--psd", "omega_g"],
    );
    bad(&with(&["--psd", "kanai-tajimi,1,2"]), &["--psd"]);
    bad(
        &with(&["--psd", "csv,/nonexistent/psd.csv"]),
        &["--psd", "cannot read"],
    );
    bad(
        &with(&["--psd", "kanai-tajimi,1,15,0.6", "--t", "1"]),
        &["--psd", "white noise only"],
    );
    bad(&with(&["--psd", "white,1", "--t", "-1"]), &["--t"]);
    bad(
        &with(&["--psd", "white,1", "--digits", "61", "--t", "1"]),
        &["--digits", "at most 60"],
    );
    bad(
        &with(&["--psd", "white,1", "--digits", "201"]),
        &["--digits", "200"],
    );
    // undamped: infinite variance
    bad(
        &[
            "random", "--m", "1", "--c", "0", "--k", "4", "--alpha", "0.5", "--psd", "white,1",
        ],
        &["sigma2_y", "unbounded"],
    );
}

#[test]
fn thirty_digits_meet_the_viscous_closed_forms() {
    // α = 1: σ_y² = π S0/(c k), σ_ẏ² = π S0/(c m) with m = 2, c = 1/4, k = 5, S0 = 3/10
    let out = crate::support::ok(&[
        "random",
        "--m",
        "2",
        "--c",
        "1/4",
        "--k",
        "5",
        "--alpha",
        "1",
        "--psd",
        "white,3/10",
        "--digits",
        "30",
    ]);
    let row: Vec<&str> = out.lines().nth(1).expect("row").split(',').collect();
    // 0.3π/1.25 and 0.3π/0.5 to 30 digits (π = 3.14159265358979323846264338327950288…)
    assert_eq!(row[0], "7.53982236861550377231034411987e-1");
    assert_eq!(row[1], "1.88495559215387594307758602997e0");
}

#[test]
fn twenty_digits_from_rest_meet_mpmath() {
    // mpmath's quadrature of its own G at 20 digits (crates/fracosc-frequency/tests/data/
    // reference.py): 1.8613984214753940761437569942175763e-1, 1.9029134869003854898...
    let out = ok(&[
        "random", "--m", "1", "--c", "1", "--k", "4", "--alpha", "1/2", "--psd", "white,1", "--t",
        "0,0.5", "--digits", "20",
    ]);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "t,sigma2_y,sigma2_ydot");
    assert_eq!(lines[1], "0e0,0e0,0e0");
    assert_eq!(
        lines[2],
        "5e-1,1.8613984214753940761e-1,1.9029134869003854898e0"
    );
}

#[test]
fn from_rest_digits_beyond_the_work_budget_exit_1() {
    // α near 2, k = 0, c/m = 2: the graded panels toward 0 are priced beyond the budget
    // before anything is integrated; a valid request that cannot reach its target: exit 1
    let r = crate::support::fracosc(&[
        "random", "--m", "0.5", "--c", "1", "--k", "0", "--alpha", "1.98", "--psd", "white,1",
        "--t", "0.5,3", "--digits", "16",
    ]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(r.stdout.is_empty(), "{}", r.stdout);
    assert!(r.stderr.contains("work budget"), "{}", r.stderr);
    assert!(r.stderr.contains("--digits 15"), "{}", r.stderr);
    assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
}
