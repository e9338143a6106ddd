//! The errata evidence against the mpmath references.

use crate::allowance::{EQ29_VS_REFERENCE, FIG4_PARTS_SUM};
use fracosc_paper::errata::{self, Gamma2};

#[test]
fn eq29_with_the_corrected_gamma2_matches_the_reference_and_the_printed_one_does_not() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/reference/response.json"
    ))
    .expect("reference file");
    let refs: serde_json::Value = serde_json::from_str(&text).expect("JSON");
    let case = refs["cases"]
        .as_array()
        .expect("cases")
        .iter()
        .find(|c| c["id"] == "fig2")
        .expect("the fig2 case");
    let num = |v: &serde_json::Value| -> f64 { v.as_str().expect("str").parse().expect("num") };
    let ys: Vec<f64> = case["y"].as_array().expect("y").iter().map(num).collect();
    let scale = ys.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let a = std::f64::consts::FRAC_PI_4;
    for i in [4usize, 10, 20, 30] {
        let t = num(&case["t"][i]);
        let right = errata::eq29_y(1.0, 20.0, 400.0, a, -6.0, t, Gamma2::Corrected).expect("eq29");
        assert!(
            (right - ys[i]).abs() <= EQ29_VS_REFERENCE * scale,
            "t = {t}: {right:e} vs {:e}",
            ys[i]
        );
        let wrong = errata::eq29_y(1.0, 20.0, 400.0, a, -6.0, t, Gamma2::Printed).expect("eq29");
        assert!(
            (wrong - ys[i]).abs() > 0.1 * scale,
            "t = {t}: the printed γ2 agrees"
        );
    }
}

#[test]
fn the_wavelet_error_falls_like_h_to_the_4_minus_alpha() {
    let (e4, ymax) = errata::wavelet_error(4).expect("j = 4");
    let (e6, _) = errata::wavelet_error(6).expect("j = 6");
    // two scales apart: a factor 4^(4 − π/4) ≈ 86 expected; measured 70
    let order = (e4 / e6).log2() / 2.0;
    assert!((2.9..3.5).contains(&order), "observed order {order}");
    assert!(e4 < 1e-2 * ymax && e6 < 1.3e-4 * ymax);
}

#[test]
fn the_f64_series_limits_are_those_of_the_errata() {
    // docs/errata.md: t = 1.31 for Figs. 1–2
    let t = errata::f64_series_limit(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4).expect("limit");
    assert!((t - 1.31).abs() < 0.015, "{t}");
    // M1 of Table 1's printed N = 6 column is 7
    let col = fracosc::coiflet::paper_table1_printed(6).expect("column");
    let a: Vec<f64> = col.iter().map(|s| s.parse().expect("number")).collect();
    assert!((errata::m1_of(&a) - 7.0).abs() < 1e-9);
}

#[test]
fn fig4_force_parts_add_up_and_only_the_aliased_ones_are_wrong_at_j5() {
    let whole = fracosc::Forcing::formula("2^(-t)*ln(t^2+7/10)*sin(10*pi*t)^9").expect("f");
    let parts: Vec<fracosc::Forcing> = errata::FIG4_FORCE_PARTS
        .iter()
        .map(|(_, f)| fracosc::Forcing::formula(f).expect("part"))
        .collect();
    for i in 0..200 {
        let t = 0.0123 * f64::from(i);
        let sum: f64 = parts.iter().map(|p| p.eval(t).expect("eval")).sum();
        let f = whole.eval(t).expect("eval");
        assert!((sum - f).abs() <= FIG4_PARTS_SUM, "t = {t}: {sum} vs {f}");
    }
    let by_part = errata::fig4_j5_error_by_part().expect("parts");
    // resolved 5 Hz part: about 1 % of max|y|; aliased 25–45 Hz parts: over 10 times more
    assert!(by_part[0].1 < 0.02, "{by_part:?}");
    assert!(by_part[2].1 > 10.0 * by_part[0].1, "{by_part:?}");
    assert!(by_part[1].1 > by_part[0].1, "{by_part:?}");
}
