//! `fracosc mdof` with a formula force on a non-proportional model: the matrix route steps
//! the Duhamel integral, and agrees with mpmath and with the closed form of the same load.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Writes `text` to a fresh file under the target's temporary folder.
fn model_file(name: &str, text: &str) -> PathBuf {
    let p = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!(
        "fracosc-mdof-formula-{}-{name}.json",
        std::process::id()
    ));
    std::fs::write(&p, text).expect("write model");
    p
}

/// The CSV rows of `fracosc mdof --model FILE --t-range RANGE` (header checked).
fn rows(model: &Path, range: &str) -> Vec<Vec<f64>> {
    let out = Command::new(env!("CARGO_BIN_EXE_fracosc"))
        .args([
            "mdof",
            "--model",
            model.to_str().expect("path"),
            "--t-range",
            range,
        ])
        .output()
        .expect("run fracosc");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    let text = String::from_utf8(out.stdout).expect("utf-8");
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("t,y1,y2,y3,ydot1,ydot2,ydot3"));
    lines
        .map(|l| l.split(',').map(|c| c.parse().expect("number")).collect())
        .collect()
}

/// A 3-storey shear building with one damper at the ground (non-proportional), its load
/// `force` on the first floor.
fn building(force: &str) -> String {
    format!(
        r#"{{"alpha": 0.6,
 "M": [[2, 0, 0], [0, 1.5, 0], [0, 0, 1]],
 "C": [[1.2, 0, 0], [0, 0, 0], [0, 0, 0]],
 "K": [[30, -12, 0], [-12, 20, -8], [0, -8, 8]],
 "y0": [0, 0, 0.1], "y1": [0, 0.2, 0], "derivative": "rl",
 "force": [{force}, null, null]}}"#
    )
}

#[test]
fn a_formula_force_on_a_non_proportional_model_matches_mpmath_and_the_closed_form() {
    let formula = model_file("formula", &building(r#""cos(2.5*t)""#));
    let closed = model_file("closed", &building(r#"{"harmonic": ["cos", 2.5, 1]}"#));
    let a = rows(&formula, "0:10:51");
    let b = rows(&closed, "0:10:51");
    // mpmath (crates/fracosc-mdof/tests/data/matrix_green.json): y at t = 1 (row 5)
    assert_eq!(a[5][0], 1.0);
    for (got, want) in [
        (a[5][1], 0.070_134_577_461_261_65),
        (a[5][2], 0.088_952_805_138_418_29),
        (a[5][3], 0.071_559_533_765_864_69),
    ] {
        assert!((got - want).abs() < 1e-14, "{got} vs {want}");
    }
    let scale = b
        .iter()
        .flat_map(|r| r[1..4].iter())
        .fold(0.0f64, |m, v| m.max(v.abs()));
    let diff = a
        .iter()
        .zip(&b)
        .flat_map(|(x, y)| x[1..].iter().zip(&y[1..]).map(|(p, q)| (p - q).abs()))
        .fold(0.0f64, f64::max);
    assert!(diff <= 1e-12 * scale, "{diff:e} of max|y| {scale:e}");
}
