//! The figures' data: against the mpmath references, their captions against their own
//! curves, and the shape of the error panel.

use crate::allowance::{FIG1_VS_REFERENCE, FIG2_ERROR_CONSISTENCY};
use fracosc_paper::{CurveKind, Error, Scale, errata, figure};

fn reference() -> serde_json::Value {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/reference/response.json"
    );
    let text = std::fs::read_to_string(path).expect("tests/reference/response.json");
    serde_json::from_str(&text).expect("valid JSON")
}

fn num(v: &serde_json::Value) -> f64 {
    v.as_str()
        .expect("a decimal string")
        .parse()
        .expect("a number")
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().map(|x| x.abs()).fold(0.0, f64::max)
}

#[test]
fn fig1_curves_match_the_mpmath_reference() {
    let fig = figure(1).expect("figure 1");
    let refs = reference();
    let mut checked = 0;
    for case in refs["cases"].as_array().expect("cases") {
        let id = case["id"].as_str().expect("id");
        let Some(v) = id.strip_prefix("fig1_v") else {
            continue;
        };
        let column = format!("y_v{}", v.parse::<f64>().expect("v"));
        let curve = fig.panels[0]
            .curves
            .iter()
            .find(|c| c.column == column)
            .unwrap_or_else(|| panic!("no curve {column}"));
        let scale = max_abs(&curve.values);
        for (t, y) in case["t"]
            .as_array()
            .expect("t")
            .iter()
            .zip(case["y"].as_array().expect("y"))
        {
            let t = num(t);
            let i = fig
                .t
                .iter()
                .position(|&x| x == t)
                .unwrap_or_else(|| panic!("t = {t} is not on the figure's grid"));
            let err = (curve.values[i] - num(y)).abs() / scale;
            assert!(err <= FIG1_VS_REFERENCE, "{column} at t = {t}: {err:e}");
            checked += 1;
        }
    }
    assert_eq!(checked, 7 * 41, "every Fig. 1 case is checked");
}

#[test]
fn fig2_error_panel_is_logarithmic_without_a_fake_floor() {
    let fig = figure(2).expect("figure 2");
    let panel = &fig.panels[1];
    assert_eq!(panel.scale, Scale::Log10);
    for (curve, j) in panel.curves.iter().zip([4u32, 6]) {
        // both solutions vanish at t = 0: the error is an exact zero, not a clamped 1e-20
        assert_eq!(curve.values[0], 0.0);
        assert!(curve.values[1..].iter().all(|&e| e > 0.0 && e.is_finite()));
        let (err, _) = errata::wavelet_error(j).expect("wavelet error");
        let here = curve.values.iter().cloned().fold(0.0, f64::max);
        assert!(
            (here - err).abs() <= FIG2_ERROR_CONSISTENCY * err,
            "j = {j}: {here:e} vs {err:e}"
        );
        assert_eq!(curve.kind, CurveKind::Wavelet);
        assert_eq!(curve.column, format!("abs_error_wavelet_j{j}"));
    }
    // the caption states the measured errors: 0.85 % at j = 4 (docs/errata.md)
    assert!(
        fig.caption.iter().any(|l| l.contains("j = 4: 0.85 %")),
        "{:?}",
        fig.caption
    );
}

#[test]
fn every_title_names_the_parameters() {
    for (n, c, k) in [
        (1, "20", "400"),
        (2, "20", "400"),
        (3, "40", "100"),
        (4, "40", "100"),
    ] {
        let fig = figure(n).expect("figure");
        assert_eq!(fig.name, format!("fig{n}"));
        for needle in [
            format!("{c} D^α y"),
            format!("{k} y"),
            "α = π/".into(),
            "m = 1".into(),
        ] {
            assert!(
                fig.title.contains(&needle),
                "fig {n}: {} lacks {needle}",
                fig.title
            );
        }
        assert!(!fig.caption.is_empty());
        for p in &fig.panels {
            for c in &p.curves {
                assert_eq!(c.values.len(), fig.t.len(), "fig {n} {}", c.column);
                assert!(
                    c.values.iter().all(|v| v.is_finite()),
                    "fig {n} {}",
                    c.column
                );
            }
        }
    }
}

#[test]
fn fig4_says_how_wrong_the_j5_curve_is_and_why() {
    let fig = figure(4).expect("figure 4");
    let curves = &fig.panels[1].curves;
    let accurate = &curves[0].values;
    let j5 = &curves[1].values;
    assert_eq!(curves[1].column, "y_wavelet_j5");
    let rel = j5
        .iter()
        .zip(accurate)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
        / max_abs(accurate);
    // measured: 25 % of max|y|
    assert!((0.2..0.3).contains(&rel), "{rel}");
    let note = fig
        .caption
        .iter()
        .find(|l| l.contains("the j = 5 curve is"))
        .expect("a note on the j = 5 curve");
    assert!(
        note.contains(&format!("{:.0} %", 100.0 * rel)) && note.contains("aliased"),
        "{note}"
    );
}

#[test]
fn only_figures_1_to_4_exist() {
    for n in [0, 5, u32::MAX] {
        let e = figure(n).expect_err("no such figure");
        assert!(matches!(e, Error::NoSuchFigure(m) if m == n), "{e}");
    }
    assert_eq!(
        figure(5).expect_err("no figure 5").to_string(),
        "figure 5 does not exist: the paper has figures 1, 2, 3 and 4"
    );
}
