//! Comparisons with `tests/reference/green.json` (mpmath, two methods, 40 digits).

use crate::tolerance::*;
use fracosc_green::mp::{self, Method, OscillatorMp};
use fracosc_green::{Green, Kernel, Oscillator};
use rug::Float;
use serde_json::Value;

fn load() -> Value {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/reference/green.json"
    );
    serde_json::from_str(&std::fs::read_to_string(path).expect("reference file")).expect("json")
}

/// `(t, [G, G', G''])` as decimal strings.
fn points() -> Vec<(String, [String; 3])> {
    let v = load();
    v["parameter_sets"][0]["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let s = |k: &str| p[k].as_str().unwrap().to_string();
            (s("t"), [s("G"), s("dG"), s("d2G")])
        })
        .collect()
}

const KERNELS: [Kernel; 3] = [Kernel::G, Kernel::DG, Kernel::D2G];

#[test]
fn parameters_are_the_papers() {
    let v = load();
    let set = &v["parameter_sets"][0];
    assert_eq!(set["m"], "1");
    assert_eq!(set["c"], "20");
    assert_eq!(set["k"], "400");
    assert_eq!(set["alpha"], "pi/4");
}

#[test]
fn f64_matches_reference() {
    let g = Green::new(Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4).unwrap())
        .unwrap();
    let pts = points();
    for (ki, kern) in KERNELS.into_iter().enumerate() {
        let refs: Vec<(f64, f64)> = pts
            .iter()
            .map(|(t, v)| (t.parse().unwrap(), v[ki].parse().unwrap()))
            .collect();
        let maxabs = refs.iter().map(|(_, v)| v.abs()).fold(0.0, f64::max);
        let (mut wo, mut wt) = (0.0f64, 0.0f64);
        for &(t, r) in &refs {
            let v = g.eval(t, kern).unwrap();
            if t <= 2.0 {
                let e = (v - r).abs() / maxabs;
                wo = wo.max(e);
                assert!(
                    e <= F64_OSC_ABS_OVER_MAX,
                    "{} t={t}: {v:e} vs {r:e}, err/max {e:e}",
                    kern.name()
                );
            } else {
                let e = (v - r).abs() / r.abs();
                wt = wt.max(e);
                assert!(
                    e <= F64_TAIL_REL,
                    "{} t={t}: {v:e} vs {r:e}, rel {e:e}",
                    kern.name()
                );
            }
        }
        eprintln!(
            "{}: oscillation {wo:.1e} of max, tail {wt:.1e} relative",
            kern.name()
        );
    }
}

#[test]
fn f64_pole_matches_reference() {
    let v = load();
    let pole = &v["parameter_sets"][0]["poles_upper_half_principal_sheet"][0];
    let re: f64 = pole["re"].as_str().unwrap().parse().unwrap();
    let im: f64 = pole["im"].as_str().unwrap().parse().unwrap();
    let g = Green::new(Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4).unwrap())
        .unwrap();
    let z = g.zeros();
    assert_eq!(z.len(), 1);
    assert!((z[0].re - re).abs() <= 4.0 * f64::EPSILON * re.abs());
    assert!((z[0].im - im).abs() <= 4.0 * f64::EPSILON * im.abs());
}

pub fn paper_mp(prec: u32) -> OscillatorMp {
    OscillatorMp::new(
        Float::with_val(prec, 1),
        Float::with_val(prec, 20),
        Float::with_val(prec, 400),
        Float::with_val(prec, rug::float::Constant::Pi) / 4u32,
    )
    .unwrap()
}

#[test]
fn mp_matches_reference_all_methods() {
    let prec = 256;
    let p = paper_mp(prec);
    for (t, vals) in points() {
        let tt = Float::with_val(prec, Float::parse(&t).unwrap());
        let tf: f64 = t.parse().unwrap();
        for (ki, kern) in KERNELS.into_iter().enumerate() {
            let r = Float::with_val(prec, Float::parse(&vals[ki]).unwrap());
            for method in [Method::Auto, Method::Series, Method::PolesCut] {
                // the series at t > 2 costs seconds (hundreds of cancelling digits): covered
                // by the agreement tests at smaller digits and behind FRACOSC_EXTENSIVE
                if method == Method::Series
                    && tf > 2.0
                    && std::env::var_os("FRACOSC_EXTENSIVE").is_none()
                {
                    continue;
                }
                let v = mp::eval(&p, &tt, kern, 38, method).unwrap();
                if r.is_zero() {
                    assert!(v.value.is_zero(), "{} t={t}", kern.name());
                    continue;
                }
                let rel = (Float::with_val(prec, &v.value - &r) / &r).to_f64().abs();
                assert!(
                    rel <= REFERENCE_REL.max(mp_rel(38)),
                    "{} t={t} {method:?}: rel {rel:e}",
                    kern.name()
                );
                assert!(v.diagnostics.error_estimate <= mp_rel(38));
            }
        }
    }
}
