//! `fracosc mdof`: outputs, the `--modes` snapshot, and every bad model file (exit 2 naming
//! the matrix and entry) or uncertifiable system (exit 1).

use crate::support::{bad, fracosc, json, ok};
use std::path::PathBuf;

/// Writes `text` to a fresh file in the temporary directory and returns its path.
fn model_file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("fracosc-mdof-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join(format!("{name}.json"));
    std::fs::write(&p, text).expect("write model");
    p
}

const BUILDING: &str = r#"{"alpha": 0.6,
 "M": [[2, 0, 0], [0, 1.5, 0], [0, 0, 1]],
 "C": [[1.2, 0, 0], [0, 0, 0], [0, 0, 0]],
 "K": [[30, -12, 0], [-12, 20, -8], [0, -8, 8]],
 "y0": [0, 0, 0.1], "y1": [0, 0.2, 0], "derivative": "rl",
 "force": [{"harmonic": ["cos", 2.5, 1]}, null, null]}"#;

#[test]
fn the_response_has_the_contract_columns_and_the_reference_values() {
    let p = model_file("building", BUILDING);
    let out = ok(&[
        "mdof",
        "--model",
        p.to_str().expect("path"),
        "--t",
        "0,1,10",
    ]);
    let mut lines = out.lines();
    assert_eq!(lines.next(), Some("t,y1,y2,y3,ydot1,ydot2,ydot3"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse().expect("number")).collect())
        .collect();
    assert_eq!(rows.len(), 3);
    // t = 0: the initial conditions
    assert_eq!(&rows[0][1..], &[0.0, 0.0, 0.1, 0.0, 0.2, 0.0]);
    // mpmath (crates/fracosc-mdof/tests/data/matrix_green.json), y at t = 1 and t = 10
    for (got, want) in [
        (rows[1][1], "0.07013457746126165065"),
        (rows[1][2], "0.08895280513841828613"),
        (rows[1][3], "0.07155953376586469028"),
    ] {
        let want: f64 = want.parse().expect("number");
        assert!((got - want).abs() < 1e-14, "{got} vs {want}");
    }
    let js = json(&[
        "mdof",
        "--model",
        p.to_str().expect("path"),
        "--t-range",
        "0:2:3",
    ]);
    assert_eq!(js["method"], "matrix");
    assert_eq!(js["y"].as_array().expect("y").len(), 3);
    assert_eq!(js["y"][2].as_array().expect("series").len(), 3);
    assert!(js["ydot"].is_array());
}

#[test]
fn a_bare_formula_string_is_the_expr_force() {
    let model = |force: &str| {
        format!(
            r#"{{"alpha": 1.5, "M": [[1, 0], [0, 1]], "C": [[0.2, -0.1], [-0.1, 0.1]],
             "K": [[2, -1], [-1, 1]], "force": [null, {force}]}}"#
        )
    };
    let run = |name: &str, force: &str| {
        let p = model_file(name, &model(force));
        ok(&[
            "mdof",
            "--model",
            p.to_str().expect("path"),
            "--t",
            "0.5,3,12",
        ])
    };
    let bare = run("bare-formula", r#""sin(t)*exp(-t/10)""#);
    assert_eq!(
        bare,
        run("expr-formula", r#"{"expr": "sin(t)*exp(-t/10)"}"#)
    );
    assert_eq!(bare.lines().count(), 4);
}

#[test]
fn modes_of_the_three_storey_building() {
    let p = model_file("building-modes", BUILDING);
    let out = ok(&[
        "mdof",
        "--model",
        p.to_str().expect("path"),
        "--modes",
        "--format",
        "json",
    ]);
    let js: serde_json::Value = serde_json::from_str(&out).expect("json");
    assert_eq!(js["proportional"], false);
    for key in ["omega", "shapes", "modal_c", "zeros"] {
        assert_eq!(js[key].as_array().map(Vec::len), Some(3), "{key}");
    }
    // fixed-width rendering for the snapshot
    let f = |v: &serde_json::Value| format!("{:+.12e}", v.as_f64().expect("number"));
    let mut text = String::new();
    for i in 0..3 {
        text += &format!(
            "mode {}: omega {} modal_c {} zero {} {}i shape {} {} {}\n",
            i + 1,
            f(&js["omega"][i]),
            f(&js["modal_c"][i]),
            f(&js["zeros"][i][0]["re"]),
            f(&js["zeros"][i][0]["im"]),
            f(&js["shapes"][i][0]),
            f(&js["shapes"][i][1]),
            f(&js["shapes"][i][2]),
        );
    }
    text += &format!("proportional {}\n", js["proportional"]);
    insta::assert_snapshot!(text);
}

#[test]
fn the_green_matrix_is_printed_row_major() {
    let p = model_file("building-green", BUILDING);
    let out = ok(&[
        "mdof",
        "--model",
        p.to_str().expect("path"),
        "--green",
        "--t",
        "10",
    ]);
    let mut lines = out.lines();
    assert_eq!(lines.next(), Some("t,g11,g12,g13,g21,g22,g23,g31,g32,g33"));
    let row: Vec<f64> = lines
        .next()
        .expect("row")
        .split(',')
        .map(|c| c.parse().expect("number"))
        .collect();
    // mpmath: G11(10)
    assert!(
        (row[1] - "0.004080816921292767120549".parse::<f64>().expect("number")).abs() < 1e-15,
        "{}",
        row[1]
    );
    assert_eq!(row[2], row[4], "G is symmetric");
}

#[test]
fn bad_model_files_name_the_matrix_and_entry() {
    let cases: &[(&str, &str, &[&str])] = &[
        (
            "not-square",
            r#"{"alpha": 0.5, "M": [[1, 0], [0]], "C": [[0,0],[0,0]], "K": [[1,0],[0,1]]}"#,
            &["matrix M is not square", "row 2"],
        ),
        (
            "not-symmetric",
            r#"{"alpha": 0.5, "M": [[1, 0], [0, 1]], "C": [[0,0.1],[0,0]], "K": [[1,0],[0,1]]}"#,
            &["matrix C is not symmetric", "[1][2]"],
        ),
        (
            "not-pd",
            r#"{"alpha": 0.5, "M": [[1, 0], [0, 0]], "C": [[0,0],[0,0]], "K": [[1,0],[0,1]]}"#,
            &["matrix M is not positive definite"],
        ),
        (
            "k-indefinite",
            r#"{"alpha": 0.5, "M": [[1, 0], [0, 1]], "C": [[0,0],[0,0]], "K": [[1,3],[3,1]]}"#,
            &["matrix K is not positive semidefinite"],
        ),
        (
            "force-count",
            r#"{"alpha": 0.5, "M": [[1, 0], [0, 1]], "C": [[0,0],[0,0]], "K": [[1,0],[0,1]], "force": [null]}"#,
            &["force has 1 entries, expected 2"],
        ),
        (
            "nan",
            r#"{"alpha": 0.5, "M": [[1, 0], [0, 1]], "C": [[0,0],[0,"nan"]], "K": [[1,0],[0,1]]}"#,
            &["C[2][2]"],
        ),
        (
            "nan-literal",
            r#"{"alpha": 0.5, "M": [[1, 0], [0, 1]], "C": [[0,0],[0,NaN]], "K": [[1,0],[0,1]]}"#,
            &["line 1 column"],
        ),
        (
            "alpha",
            r#"{"alpha": 2, "M": [[1]], "C": [[0]], "K": [[1]]}"#,
            &["alpha = 2", "(0, 2)"],
        ),
        (
            "csv-missing",
            r#"{"alpha": 0.5, "M": [[1]], "C": [[0.1]], "K": [[1]], "force": [{"csv": "missing.csv"}]}"#,
            &["degree of freedom 1", "missing.csv"],
        ),
    ];
    for (name, text, needles) in cases {
        let p = model_file(name, text);
        bad(
            &["mdof", "--model", p.to_str().expect("path"), "--t", "1"],
            needles,
        );
    }
    bad(
        &["mdof", "--model", "/nonexistent/model.json", "--t", "1"],
        &["--model", "cannot read"],
    );
    let p = model_file("digits", BUILDING);
    bad(
        &[
            "mdof",
            "--model",
            p.to_str().expect("path"),
            "--t",
            "1",
            "--digits",
            "61",
        ],
        &["--digits", "60"],
    );
    bad(&["mdof", "--model", p.to_str().expect("path")], &["--t"]);
    // formula forces on non-proportional damping: the matrix method steps them (checked
    // against mpmath and the closed form in mdof_formula.rs); a bad formula names its entry
    let q = model_file(
        "formula-np-bad",
        r#"{"alpha": 0.5, "M": [[1, 0], [0, 1]], "C": [[0.3,0],[0,0]], "K": [[2,-1],[-1,1]], "force": [{"expr": "sin(t"}, null]}"#,
    );
    bad(
        &["mdof", "--model", q.to_str().expect("path"), "--t", "1"],
        &["force"],
    );
}

#[test]
fn an_uncertifiable_system_exits_1() {
    // two identical uncoupled oscillators: det P has double zeros, which the matrix method
    // cannot separate into rank-one residues
    let p = model_file(
        "double",
        r#"{"alpha": 0.5, "M": [[1, 0], [0, 1]], "C": [[0.3,0],[0,0.3]], "K": [[2,0],[0,2]], "y0": [1, 0]}"#,
    );
    let r = fracosc(&[
        "mdof",
        "--model",
        p.to_str().expect("path"),
        "--t",
        "1",
        "--method",
        "matrix",
    ]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(r.stdout.is_empty());
    assert!(r.stderr.contains("could not be certified"), "{}", r.stderr);
    // the modal method solves it
    ok(&["mdof", "--model", p.to_str().expect("path"), "--t", "1"]);
}

#[test]
fn covariance_of_one_degree_of_freedom_is_the_random_command_variance() {
    // two routes: the exponential sum of G (mdof) and the quadrature of |H|^2 (random)
    let p = model_file(
        "one_dof_cov",
        r#"{"alpha": 0.6, "M": [[1]], "C": [[0.4]], "K": [[2]]}"#,
    );
    let c = json(&[
        "mdof",
        "--model",
        p.to_str().expect("path"),
        "--covariance",
        "--psd",
        "white,0.5",
    ]);
    let r = json(&[
        "random",
        "--m",
        "1",
        "--c",
        "0.4",
        "--k",
        "2",
        "--alpha",
        "0.6",
        "--psd",
        "white,0.5",
    ]);
    for (a, b) in [("cov_y", "sigma2_y"), ("cov_ydot", "sigma2_ydot")] {
        let got = c[a][0][0].as_f64().expect("number");
        // random prints its numbers as decimal strings
        let want: f64 = r[b]
            .as_str()
            .map_or_else(|| r[b].as_f64(), |v| v.parse().ok())
            .expect("number");
        assert!((got / want - 1.0).abs() < 1e-13, "{a}: {got} vs {want}");
    }
}

#[test]
fn covariance_of_the_building_has_the_contract_columns() {
    let p = model_file("building_cov", BUILDING);
    let out = ok(&[
        "mdof",
        "--model",
        p.to_str().expect("path"),
        "--covariance",
        "--psd",
        "white,1",
        "--dof",
        "1,3",
    ]);
    let mut lines = out.lines();
    assert_eq!(
        lines.next(),
        Some("i,j,cov_y,cov_ydot,cov_y_error,cov_ydot_error")
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse().expect("number")).collect())
        .collect();
    assert_eq!(rows.len(), 9);
    // symmetric, positive variances on the diagonal, |cov| <= sqrt(var var)
    for r in &rows {
        let (i, j) = (r[0] as usize - 1, r[1] as usize - 1);
        let t = &rows[j * 3 + i];
        assert_eq!(r[2], t[2]);
        assert_eq!(r[3], t[3]);
        let (vi, vj) = (rows[i * 4][2], rows[j * 4][2]);
        assert!(vi > 0.0 && r[2].abs() <= (vi * vj).sqrt() * (1.0 + 1e-12));
    }
}

#[test]
fn covariance_refuses_bad_flags() {
    let p = model_file("building_cov_bad", BUILDING);
    let f = p.to_str().expect("path");
    bad(
        &[
            "mdof",
            "--model",
            f,
            "--covariance",
            "--psd",
            "kanai-tajimi,1,2,0.1",
        ],
        &["--psd", "white,S0"],
    );
    bad(
        &["mdof", "--model", f, "--covariance", "--psd", "white,-1"],
        &["--psd", "> 0"],
    );
    bad(
        &[
            "mdof",
            "--model",
            f,
            "--covariance",
            "--psd",
            "white,1",
            "--dof",
            "4",
        ],
        &["--dof", "1..3"],
    );
    bad(
        &[
            "mdof",
            "--model",
            f,
            "--covariance",
            "--psd",
            "white,1",
            "--t",
            "1",
        ],
        &["--covariance", "no --t"],
    );
    bad(&["mdof", "--model", f, "--covariance"], &["--psd"]);
    // no spring: a rigid-body mode has no stationary state
    let free = model_file(
        "free_cov",
        r#"{"alpha": 0.5, "M": [[1]], "C": [[0.3]], "K": [[0]]}"#,
    );
    bad(
        &[
            "mdof",
            "--model",
            free.to_str().expect("path"),
            "--covariance",
            "--psd",
            "white,1",
        ],
        &["unbounded"],
    );
}

#[test]
fn the_mdof_figure_writes_its_four_files() {
    let dir = std::env::temp_dir().join(format!("fracosc-mdof-figure-{}", std::process::id()));
    let out = ok(&["figure", "mdof", "--out", dir.to_str().expect("path")]);
    for ext in ["svg", "png", "pdf", "csv"] {
        assert!(out.contains(&format!("mdof.{ext}")), "{out}");
    }
    let csv = std::fs::read_to_string(dir.join("mdof.csv")).expect("csv");
    assert_eq!(
        csv.lines().next(),
        Some("t,free_y1,free_y2,free_y3,ground_acceleration,quake_y1,quake_y2,quake_y3")
    );
    assert_eq!(csv.lines().count(), 602);
}
