//! `fracosc coiflet` against `tests/reference/coiflet_filters.json` and
//! `coiflet_tables.json` (computed outside this project).

use crate::reference::{f, load};
use crate::support::{bad, json};

#[test]
fn filters_match_the_reference_to_30_digits() {
    let r = load("coiflet_filters.json");
    for (family, key) in [("standard", "standard"), ("paper", "paper_table1")] {
        let fams = r[key].as_object().expect("families");
        for (n, entry) in fams {
            let out = json(&["coiflet", "--n", n, "--family", family, "--digits", "35"]);
            assert_eq!(out["m1"], entry["M1"], "{family} N={n}");
            let want = entry["a"].as_array().expect("a");
            let got = out["coefficients"].as_array().expect("coefficients");
            assert_eq!(want.len(), got.len());
            for (w, g) in want.iter().zip(got) {
                let w = rug::Float::with_val(
                    200,
                    rug::Float::parse(w.as_str().expect("s")).expect("w"),
                );
                let g = rug::Float::with_val(
                    200,
                    rug::Float::parse(g.as_str().expect("s")).expect("g"),
                );
                let diff = (g - w).abs().to_f64();
                assert!(diff < 1e-30, "{family} N={n}: diff {diff:e}");
            }
        }
    }
}

#[test]
fn tables_match_the_reference() {
    let r = load("coiflet_tables.json");
    for (family, key) in [("standard", "standard"), ("paper", "paper_table1")] {
        for n in ["2", "6"] {
            let entry = &r[key][n];
            for (what, field) in [("phi", "phi"), ("phi-integral", "phiF")] {
                let args = [
                    "coiflet",
                    "--n",
                    n,
                    "--family",
                    family,
                    "--tabulate",
                    what,
                    "--level",
                    "6",
                ];
                let out = json(&args);
                let want = entry[field].as_array().expect("values");
                let got = out["values"].as_array().expect("values");
                assert_eq!(want.len(), got.len(), "{family} N={n} {what}");
                for (i, (w, g)) in want.iter().zip(got).enumerate() {
                    let (w, g) = (f(w), f(g));
                    assert!(
                        (w - g).abs() <= 1e-14,
                        "{family} N={n} {what} at {i}/64: {g} vs {w}"
                    );
                }
                assert_eq!(f(&out["x"][64]), 1.0);
            }
        }
    }
}

#[test]
fn bad_coiflet_input() {
    bad(&["coiflet", "--n", "3"], &["--n"]);
    bad(&["coiflet", "--n", "0"], &["--n"]);
    bad(&["coiflet", "--n", "8", "--family", "paper"], &["--n"]);
    bad(&["coiflet", "--n", "4", "--family", "other"], &["other"]);
    bad(&["coiflet", "--n", "4", "--tabulate", "phi"], &["--level"]);
    bad(
        &["coiflet", "--n", "4", "--tabulate", "phi", "--level", "99"],
        &["--level"],
    );
    bad(&["coiflet", "--n", "x"], &["--n"]);
}
