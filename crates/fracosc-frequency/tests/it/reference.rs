//! Against tests/data/frequency.json (mpmath at 30–40 digits, computed outside the library by
//! tests/data/reference.py): H, the resonance of |H|, |iωH|, |ω²H|, stationary variances
//! (white noise, Kanai–Tajimi) and the variances from rest.

use crate::tolerance::*;
use fracosc_frequency::{
    Frf, Oscillator, OscillatorMp, Psd, Response, from_rest, mp, resonance, stationary,
};
use rug::Float;
use serde_json::Value;

fn data() -> Value {
    serde_json::from_str(include_str!("../data/frequency.json")).expect("json")
}

fn num(v: &Value) -> f64 {
    match v {
        Value::String(s) => s.parse().expect("decimal"),
        other => other.as_f64().expect("number"),
    }
}

fn osc(v: &Value) -> Oscillator {
    Oscillator::new(num(&v["m"]), num(&v["c"]), num(&v["k"]), num(&v["alpha"])).expect("valid")
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn receptance_f64_and_rug() {
    let d = data();
    let mut worst: f64 = 0.0;
    for set in d["sets"].as_array().expect("sets") {
        let o = osc(set);
        let f = Frf::new(&o);
        let f53 = |x: f64| Float::with_val(53, x);
        let om =
            OscillatorMp::new(f53(o.m()), f53(o.c()), f53(o.k()), f53(o.alpha())).expect("valid");
        for p in set["frf"].as_array().expect("frf") {
            let w = num(&p["omega"]);
            let h = f.eval(w).expect("eval");
            let ab = num(&p["abs"]);
            let nw = (h.re - num(&p["re"]))
                .abs()
                .max((h.im - num(&p["im"])).abs())
                / (ab * EPS);
            worst = worst.max(nw);
            assert!(nw <= FRF_NORMWISE_ULPS, "{o:?} omega {w}: {nw} ulps");
            assert!(rel(h.abs, ab) <= FRF_ABS_ULPS * EPS, "{o:?} omega {w}");
            let ph = num(&p["phase"]);
            assert!((h.phase - ph).abs() <= FRF_PHASE_ULPS * EPS * ph.abs().max(1.0));
            // 30 digits against the 35 printed
            let r = mp::receptance(&om, &f53(w), 30).expect("rug");
            for (got, key) in [
                (&r.re, "re"),
                (&r.im, "im"),
                (&r.abs, "abs"),
                (&r.phase, "phase"),
            ] {
                let want = Float::with_val(
                    200,
                    Float::parse(p[key].as_str().expect("string")).expect("decimal"),
                );
                // re and im relative to |H| (mpmath's cos(π/2) is 1e-41, not 0, at α = 1);
                // the phase relative to max(|phase|, 1)
                let scale = match key {
                    "re" | "im" => Float::with_val(200, &r.abs),
                    "phase" => Float::with_val(200, want.abs_ref()).max(&Float::with_val(200, 1)),
                    _ => Float::with_val(200, want.abs_ref()),
                };
                let e = Float::with_val(64, Float::with_val(200, got - &want) / &scale)
                    .abs()
                    .to_f64();
                assert!(e < 1e-29, "{o:?} omega {w} {key}: {e:e}");
            }
        }
    }
    eprintln!("worst normwise error against mpmath: {worst:.2} ulps");
}

#[test]
fn resonance_against_findroot() {
    let d = data();
    for set in d["sets"].as_array().expect("sets") {
        let o = osc(set);
        for (name, resp) in [
            ("displacement", Response::Displacement),
            ("velocity", Response::Velocity),
            ("acceleration", Response::Acceleration),
        ] {
            let want = &set["resonance"][name];
            let got = resonance(&o, resp).expect("solves");
            assert_eq!(
                got.is_some(),
                !want.is_null(),
                "{o:?} {name}: {got:?} vs {want}"
            );
            let Some(r) = got else { continue };
            assert!(
                rel(r.omega_peak, num(&want["omega_peak"])) < RESONANCE_REL,
                "{o:?} {name}"
            );
            assert!(
                rel(r.abs_peak, num(&want["abs_peak"])) < RESONANCE_REL,
                "{o:?} {name}"
            );
            for (g, key) in [
                (r.half_power_low, "half_power_low"),
                (r.half_power_high, "half_power_high"),
            ] {
                assert_eq!(g.is_some(), !want[key].is_null(), "{o:?} {name} {key}");
                if let Some(g) = g {
                    assert!(
                        rel(g, num(&want[key])) < RESONANCE_REL,
                        "{o:?} {name} {key}: {g}"
                    );
                }
            }
            if resp == Response::Displacement {
                assert_eq!(r.zeta_eq.is_some(), !want["zeta_eq"].is_null());
                if let Some(z) = r.zeta_eq {
                    assert!(rel(z, num(&want["zeta_eq"])) < RESONANCE_REL);
                }
            }
        }
    }
}

#[test]
fn stationary_against_quad() {
    let d = data();
    let mut worst: f64 = 0.0;
    for set in d["sets"].as_array().expect("sets") {
        let o = osc(set);
        let st = &set["stationary"];
        if let Some(w) = st.get("white") {
            let r = stationary(&o, &Psd::white(num(&w["s0"])).expect("psd")).expect("integrates");
            let e = rel(r.sigma2_y, num(&w["sigma2_y"]));
            worst = worst.max(e);
            assert!(e < VARIANCE_REL, "{o:?} white sigma2_y: {e:e}");
            if !w["sigma2_ydot"].is_null() {
                let e = rel(r.sigma2_ydot, num(&w["sigma2_ydot"]));
                worst = worst.max(e);
                assert!(e < VARIANCE_REL, "{o:?} white sigma2_ydot: {e:e}");
            }
        }
        let kt = &st["kanai_tajimi"];
        let psd = Psd::kanai_tajimi(num(&kt["s0"]), num(&kt["omega_g"]), num(&kt["zeta_g"]))
            .expect("psd");
        match stationary(&o, &psd) {
            Ok(r) => {
                let e = rel(r.sigma2_y, num(&kt["sigma2_y"]));
                worst = worst.max(e);
                assert!(e < VARIANCE_REL, "{o:?} KT sigma2_y: {e:e}");
                let e = rel(r.sigma2_ydot, num(&kt["sigma2_ydot"]));
                worst = worst.max(e);
                assert!(e < VARIANCE_REL, "{o:?} KT sigma2_ydot: {e:e}");
            }
            Err(e) => assert!(kt["sigma2_y"].is_null(), "{o:?}: {e}"),
        }
    }
    eprintln!("worst stationary error against mpmath: {worst:.2e}");
}

#[test]
fn from_rest_against_quad_of_g_squared() {
    let d = data();
    for case in d["from_rest"].as_array().expect("from_rest") {
        let o = osc(&case["params"]);
        let pts = case["points"].as_array().expect("points");
        let ts: Vec<f64> = pts.iter().map(|p| num(&p["t"])).collect();
        let r = from_rest(&o, num(&case["s0"]), &ts).expect("from rest");
        for (g, p) in r.iter().zip(pts) {
            assert!(
                rel(g.sigma2_y, num(&p["sigma2_y"])) < FROM_REST_REL,
                "{o:?} t = {}",
                g.t
            );
            assert!(
                rel(g.sigma2_ydot, num(&p["sigma2_ydot"])) < FROM_REST_REL,
                "{o:?} t = {}",
                g.t
            );
        }
    }
}
