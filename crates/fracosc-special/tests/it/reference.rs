//! Both paths against the mpmath references in `tests/reference/`.

use crate::allowance;
use crate::common::*;
use fracosc_special::{ml, mp, prabhakar, prabhakar_deriv};
use rug::{Complex, Float};

const EPS: f64 = f64::EPSILON;

fn mp_deriv1(a: &Float, b: &Float, g: &Float, z: &Complex) -> Complex {
    mp::ml(a, b, Some(g), 1, z, 20).expect("derivative").value
}

#[test]
fn mittag_leffler_json() {
    let r = reference("mittag_leffler.json");
    let pts = r["points"].as_array().expect("points");
    let mut worst_mp = 0.0f64;
    let mut ratios = Vec::new();
    let one = Float::with_val(P, 1);
    for p in pts {
        let a = Float::with_val(P, p["alpha"].as_f64().expect("alpha"));
        let b = Float::with_val(P, p["beta"].as_f64().expect("beta"));
        let z = cval_f64(&p["z"]);
        let e = cval(&p["value"]);
        let v = mp::ml(&a, &b, None, 0, &z, 30).expect("mp value");
        let d = rel(&v.value, &e);
        worst_mp = worst_mp.max(d);
        assert!(
            d <= 10f64.powf(-allowance::MP_DIGITS_25),
            "mp: a={a} b={b} z={z} got {} want {e} rel {d:e}",
            v.value
        );
        let Some(f) = repr(ml(a.to_f64(), b.to_f64(), c64(&z))) else {
            assert!(out_of_range(&e), "refused a representable value at z={z}");
            continue;
        };
        let de = mp_deriv1(&a, &b, &one, &z);
        let k = kappa(&z, &e, &de);
        let en = Float::with_val(P, e.abs_ref()).to_f64();
        let ratio = abs_err64(f, &e) / (k * EPS * en);
        if ratio > 10.0 {
            eprintln!(
                "f64 a={} b={} z={} ratio {ratio:.1} k={k:.1}",
                a.to_f64(),
                b.to_f64(),
                c64(&z)
            );
        }
        ratios.push(ratio);
    }
    let max = ratios.iter().copied().fold(0.0, f64::max);
    let q = p99(&mut ratios);
    eprintln!("mittag_leffler.json: mp worst rel {worst_mp:e}; f64 p99 {q:.2} max {max:.2}");
    assert!(max <= allowance::ML_MAX, "f64 max ratio {max}");
    assert!(q <= allowance::ML_P99, "f64 p99 ratio {q}");
}

#[test]
fn family_json() {
    let r = reference("mittag_leffler_family.json");
    let mut ratios = Vec::new();
    for e in r["entries"].as_array().expect("entries") {
        let a = param(e["a"].as_str().expect("a"));
        let b = param(e["b"].as_str().expect("b"));
        let g = param(e["gamma"].as_str().expect("gamma"));
        let j = u32::try_from(e["j"].as_u64().expect("j")).expect("small j");
        let z = cval(&e["z"]);
        let want = cval(&e["value"]);
        let v = mp::ml(&a, &b, Some(&g), j, &z, 30).expect("mp value");
        let d = rel(&v.value, &want);
        assert!(
            d <= 10f64.powf(-allowance::MP_DIGITS_30),
            "mp: a={a} b={b} g={g} j={j} z={z} got {} want {want} rel {d:e}",
            v.value
        );
        let f = if j == 0 {
            prabhakar(a.to_f64(), b.to_f64(), g.to_f64(), c64(&z))
        } else {
            prabhakar_deriv(a.to_f64(), b.to_f64(), g.to_f64(), j, c64(&z))
        };
        let Some(f) = repr(f) else {
            assert!(
                out_of_range(&want),
                "refused a representable value at z={z}"
            );
            continue;
        };
        let de = mp::ml(&a, &b, Some(&g), j + 1, &z, 20)
            .expect("next derivative")
            .value;
        let k = kappa(&z, &want, &de);
        let en = Float::with_val(P, want.abs_ref()).to_f64();
        let ratio = abs_err64(f, &want) / (k * EPS * en);
        if ratio > 10.0 {
            eprintln!(
                "f64 family a={} b={} g={} j={j} z={} ratio {ratio:.1} k={k:.1}",
                a.to_f64(),
                b.to_f64(),
                g.to_f64(),
                c64(&z)
            );
        }
        ratios.push(ratio);
    }
    let max = ratios.iter().copied().fold(0.0, f64::max);
    let q = p99(&mut ratios);
    eprintln!("family: f64 p99 {q:.2} max {max:.2}");
    assert!(max <= allowance::ML_MAX, "f64 max ratio {max}");
}

/// The relative error itself (not in units of κ·ε) at every reference point, ill-conditioned
/// ones included: the exponential terms e^s with large |s| carry s in double-double.
#[test]
fn mittag_leffler_json_max_relative_error() {
    let r = reference("mittag_leffler.json");
    let mut worst = std::collections::BTreeMap::new();
    for p in r["points"].as_array().expect("points") {
        let (a, b) = (
            p["alpha"].as_f64().expect("alpha"),
            p["beta"].as_f64().expect("beta"),
        );
        let z = cval_f64(&p["z"]);
        let e = cval(&p["value"]);
        let Some(f) = repr(ml(a, b, c64(&z))) else {
            continue;
        };
        let en = Float::with_val(P, e.abs_ref()).to_f64();
        let d = abs_err64(f, &e) / en;
        let w = worst
            .entry(format!("alpha={a} beta={b}"))
            .or_insert((0.0f64, c64(&z)));
        if d > w.0 {
            *w = (d, c64(&z));
        }
    }
    assert_eq!(worst.len(), 6, "all six (alpha, beta) groups present");
    for (k, (d, z)) in &worst {
        eprintln!("mittag_leffler.json {k}: max rel {d:.2e} at z = {z}");
        assert!(
            *d <= allowance::ML_REFERENCE_REL_MAX,
            "{k}: max relative error {d:e} at z = {z}"
        );
    }
}
