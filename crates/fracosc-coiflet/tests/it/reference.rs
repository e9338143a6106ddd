//! Comparisons with `tests/reference/coiflet_filters.json` and `coiflet_tables.json`
//! (computed outside this project with mpmath).

use fracosc_coiflet::{Family, ScalingFunction, ScalingFunctionMp, scaling_moments_about};

use crate::common::{absdiff, filter, mp, reference, tol};

fn families() -> [(&'static str, Family); 2] {
    [
        ("standard", Family::Standard),
        ("paper_table1", Family::Paper),
    ]
}

#[test]
fn filters_match_reference_to_38_digits() {
    let r = reference("coiflet_filters.json");
    for (key, family) in families() {
        let map = r[key].as_object().expect("family map");
        assert!(!map.is_empty());
        for (n, entry) in map {
            let n: u32 = n.parse().expect("order");
            let f = filter(n, family);
            assert_eq!(
                u64::from(f.m1()),
                entry["M1"].as_u64().expect("M1"),
                "M1 {key} {n}"
            );
            let a = entry["a"].as_array().expect("coefficients");
            assert_eq!(a.len(), f.len());
            for (k, (x, y)) in f.coefficients().iter().zip(a).enumerate() {
                let d = absdiff(x, &mp(y.as_str().expect("string")));
                assert!(d < tol::FILTER_MP, "{key} N={n} a_{k}: {d:e}");
            }
        }
    }
}

fn values(v: &serde_json::Value) -> Vec<rug::Float> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|s| mp(s.as_str().expect("string")))
        .collect()
}

#[test]
fn tables_match_reference_mp_and_f64() {
    let r = reference("coiflet_tables.json");
    let level = r["J"].as_u64().expect("J") as u32;
    for (key, family) in families() {
        for (n, entry) in r[key].as_object().expect("family map") {
            let n: u32 = n.parse().expect("order");
            let f = filter(n, family);
            assert_eq!(u64::from(f.m1()), entry["M1"].as_u64().expect("M1"));
            let phi_ref = values(&entry["phi"]);
            let phif_ref = values(&entry["phiF"]);
            let mp_phi = ScalingFunctionMp::new(f).expect("mp scaling function");
            let f64_phi = ScalingFunction::new(f).expect("f64 scaling function");
            let t_mp = mp_phi.phi_table(level).expect("table");
            let tf_mp = mp_phi.phi_integral_table(level).expect("table");
            let t64 = f64_phi.phi_table(level).expect("table");
            let tf64 = f64_phi.phi_integral_table(level).expect("table");
            assert_eq!(t_mp.len(), phi_ref.len());
            for i in 0..phi_ref.len() {
                let d = absdiff(&t_mp.values()[i], &phi_ref[i]);
                assert!(d < tol::TABLE_MP, "{key} N={n} phi[{i}] mp {d:e}");
                let d = absdiff(&tf_mp.values()[i], &phif_ref[i]);
                assert!(d < tol::TABLE_MP, "{key} N={n} phiF[{i}] mp {d:e}");
                let d = (t64.values()[i] - phi_ref[i].to_f64()).abs();
                assert!(d < tol::TABLE_F64, "{key} N={n} phi[{i}] f64 {d:e}");
                let d = (tf64.values()[i] - phif_ref[i].to_f64()).abs();
                assert!(d < tol::TABLE_F64, "{key} N={n} phiF[{i}] f64 {d:e}");
                // pointwise evaluation at the same dyadic point
                let x = t64.x(i);
                let d = (f64_phi.phi(x).expect("finite") - phi_ref[i].to_f64()).abs();
                assert!(d < tol::TABLE_F64, "{key} N={n} phi({x}) {d:e}");
                let d = (f64_phi.phi_integral(x).expect("finite") - phif_ref[i].to_f64()).abs();
                assert!(d < tol::TABLE_F64, "{key} N={n} phiF({x}) {d:e}");
            }
            for (i, v) in values(&entry["phi_integers"]).iter().enumerate() {
                assert!(absdiff(&mp_phi.phi_integers()[i], v) < tol::TABLE_MP);
            }
            for (i, v) in values(&entry["phiF_integers"]).iter().enumerate() {
                assert!(absdiff(&mp_phi.phi_integral_integers()[i], v) < tol::TABLE_MP);
            }
            let moments = values(&entry["moments_about_M1"]);
            let ours = scaling_moments_about(f.coefficients(), &f.m1_exact(), moments.len());
            for (i, (x, y)) in ours.iter().zip(&moments).enumerate() {
                assert!(
                    absdiff(x, y) < 1e-18 * y.to_f64().abs().max(1.0),
                    "{key} N={n} moment {i}"
                );
            }
            let first = entry["first_nonvanishing_moment_order"]
                .as_u64()
                .expect("order");
            assert_eq!(
                fracosc_coiflet::check_filter(f).first_nonvanishing_moment as u64,
                first
            );
        }
    }
}

#[test]
fn paper_table1_printed_is_close_to_corrected_root() {
    let r = reference("coiflet_filters.json");
    for n in [2u32, 4, 6] {
        let printed = fracosc_coiflet::paper_table1_printed(n).expect("printed");
        let refp = r["paper_table1"][n.to_string()]["printed"]
            .as_array()
            .expect("printed");
        for (ours, theirs) in printed.iter().zip(refp) {
            assert_eq!(mp(ours), mp(theirs.as_str().expect("string")));
        }
    }
}
