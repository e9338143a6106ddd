//! The family beyond the paper's `0 < α < 1`: `1 < α < 2` against independent mpmath values
//! (`tests/data/alpha_1_2.json`, Talbot and de Hoog inversion, generator beside it), the two
//! representations against each other there, `α = 1` against the classical damped oscillator,
//! the limit α → 1 from both sides, and the undamped and free-mass cases.

use crate::tolerance::*;
use fracosc_green::mp::{self, Method, OscillatorMp};
use fracosc_green::{Green, Kernel, Oscillator, principal_zero_count, principal_zeros};
use rug::Float;
use serde_json::Value;
use std::collections::BTreeMap;

fn kernel(name: &str) -> Kernel {
    Kernel::ALL.into_iter().find(|k| k.name() == name).unwrap()
}

/// `(m, c, k, α, kernel)` as decimal strings.
type Case = (String, String, String, String, String);

/// `(m, c, k, α, kernel) → [(t, value)]` as decimal strings.
fn reference() -> BTreeMap<Case, Vec<(String, String)>> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/alpha_1_2.json");
    let v: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let mut out: BTreeMap<_, Vec<_>> = BTreeMap::new();
    for e in v["values"].as_array().unwrap() {
        let s = |k: &str| e[k].as_str().unwrap().to_string();
        out.entry((s("m"), s("c"), s("k"), s("alpha"), s("kernel")))
            .or_default()
            .push((s("t"), s("value")));
    }
    out
}

fn parse(x: &str) -> Float {
    Float::with_val(256, Float::parse(x).unwrap())
}

#[test]
fn f64_matches_mpmath_for_alpha_between_one_and_two() {
    let mut worst = 0.0f64;
    let mut count = 0;
    for ((m, c, k, a, kern), pts) in reference() {
        let p = |x: &str| x.parse::<f64>().unwrap();
        let g = Green::new(Oscillator::new(p(&m), p(&c), p(&k), p(&a)).unwrap()).unwrap();
        let kern = kernel(&kern);
        let maxabs = pts.iter().map(|(_, v)| p(v).abs()).fold(0.0, f64::max);
        for (t, r) in &pts {
            let (t, r) = (p(t), p(r));
            let v = g.eval(t, kern).unwrap();
            let e = (v - r).abs() / r.abs().max(maxabs / 100.0);
            worst = worst.max(e);
            count += 1;
            assert!(
                e <= F64_CONTRACT,
                "m={m} c={c} k={k} alpha={a} {kern:?} t={t}: {v:e} vs {r:e} ({e:e})"
            );
        }
    }
    assert!(count >= 250, "{count} reference values");
    println!(
        "alpha in (1, 2), f64 vs mpmath: {count} values, worst {worst:e} of the contract scale"
    );
}

#[test]
fn thirty_digits_match_mpmath_for_alpha_between_one_and_two() {
    let mut count = 0;
    for ((m, c, k, a, kern), pts) in reference() {
        let om = OscillatorMp::new(parse(&m), parse(&c), parse(&k), parse(&a)).unwrap();
        let kern = kernel(&kern);
        // three times per parameter set and kernel keep CI short
        for (t, r) in pts.iter().step_by(3) {
            let v = mp::eval(&om, &parse(t), kern, 30, Method::Auto).unwrap();
            let r = parse(r);
            let e = Float::with_val(128, &v.value - &r).abs() / Float::with_val(128, r.abs_ref());
            // the reference carries 32 digits
            assert!(
                e.to_f64() <= mp_rel(30),
                "m={m} c={c} k={k} alpha={a} {kern:?} t={t}: {} ({:e})",
                v.to_decimal(30),
                e.to_f64()
            );
            count += 1;
        }
    }
    assert!(count >= 80, "{count}");
}

#[test]
fn series_and_poles_plus_cut_agree_for_alpha_between_one_and_two() {
    let f = |x: f64| Float::with_val(53, x);
    for (m, c, k, a) in [
        (1.0, 1.0, 1.0, 1.5),
        (1.0, 20.0, 400.0, 1.25),
        (1.0, 2.0, 0.0, 1.5),
        (1.0, 2.0, 0.0, 1.3),
        (2.0, 0.3, 5.0, 1.1),
        (1.0, 3.0, 1.0, 1.001),
    ] {
        let om = OscillatorMp::new(f(m), f(c), f(k), f(a)).unwrap();
        for kern in Kernel::ALL {
            for t in [0.3, 1.7, 6.0] {
                let s = mp::eval(&om, &f(t), kern, 25, Method::Series).unwrap();
                let p = mp::eval(&om, &f(t), kern, 25, Method::PolesCut).unwrap();
                let e = Float::with_val(128, &s.value - &p.value).abs().to_f64()
                    / s.value.to_f64().abs();
                assert!(e <= mp_rel(25), "{m} {c} {k} {a} {kern:?} t={t}: {e:e}");
            }
        }
    }
}

#[test]
fn one_zero_pair_in_the_left_half_plane_for_alpha_between_one_and_two() {
    for (m, c, k, a) in [
        (1.0, 1.0, 1.0, 1.5),
        (1e-2, 1e3, 1e-3, 1.01),
        (1e2, 1e-3, 1e3, 1.99),
        (1.0, 1e3, 1.0, 1.7),
    ] {
        let p = Oscillator::new(m, c, k, a).unwrap();
        assert_eq!(principal_zero_count(&p).unwrap(), 1, "{m} {c} {k} {a}");
        let z = principal_zeros(&p).unwrap();
        assert!(z.len() == 1 && z[0].re < 0.0 && z[0].im > 0.0, "{z:?}");
    }
    // k = 0: the zero has left the sheet
    let p = Oscillator::new(1.0, 2.0, 0.0, 1.5).unwrap();
    assert_eq!(principal_zero_count(&p).unwrap(), 0);
}

/// The classical damped oscillator, written out independently at 200 bits (MPFR):
/// `G = e^{−γt} sin(ωt)/(mω)` (`sinh`, `t` when over- or critically damped), its derivatives
/// and its integral.
fn classical(m: f64, c: f64, k: f64, t: f64, kern: Kernel) -> f64 {
    let f = |x: f64| Float::with_val(200, x);
    let (m, c, k, t) = (f(m), f(c), f(k), f(t));
    let g = Float::with_val(200, &c / Float::with_val(200, &m * 2u32));
    let q = Float::with_val(200, g.square_ref()) - Float::with_val(200, &k / &m);
    let e = Float::with_val(200, -Float::with_val(200, &g * &t)).exp();
    let (cs, sn) = if q > 0 {
        let mu = Float::with_val(200, q.sqrt_ref());
        let x = Float::with_val(200, &mu * &t);
        (
            Float::with_val(200, x.cosh_ref()),
            Float::with_val(200, x.sinh_ref()) / mu,
        )
    } else if q < 0 {
        let w = Float::with_val(200, -q.clone()).sqrt();
        let x = Float::with_val(200, &w * &t);
        (
            Float::with_val(200, x.cos_ref()),
            Float::with_val(200, x.sin_ref()) / w,
        )
    } else {
        (f(1.0), t.clone())
    };
    let gp = Float::with_val(
        200,
        &e * (Float::with_val(200, &cs - Float::with_val(200, &g * &sn))),
    ) / &m;
    let gg = Float::with_val(200, &e * &sn) / &m;
    let v = match kern {
        Kernel::G | Kernel::CaputoH => gg,
        Kernel::DG => gp,
        Kernel::D2G => -(Float::with_val(200, &c * &gp) + Float::with_val(200, &k * &gg)) / &m,
        Kernel::IntegralG => (f(1.0) - e * (cs + Float::with_val(200, &g * &sn))) / &k,
    };
    v.to_f64()
}

#[test]
fn alpha_one_is_the_classical_damped_oscillator() {
    for (m, c, k) in [
        (1.0, 1.0, 4.0),
        (1.0, 5.0, 1.0),
        (1.0, 2.0, 1.0),
        (2.0, 0.1, 30.0),
    ] {
        let g = Green::new(Oscillator::new(m, c, k, 1.0).unwrap()).unwrap();
        for kern in Kernel::ALL {
            let vals: Vec<(f64, f64)> = (1..=100)
                .map(|i| {
                    let t = f64::from(i) * 0.2;
                    (t, classical(m, c, k, t, kern))
                })
                .collect();
            let maxabs = vals.iter().map(|v| v.1.abs()).fold(0.0, f64::max);
            for (t, r) in vals {
                let v = g.eval(t, kern).unwrap();
                // the written-out form itself rounds to a few 1e-16 of its parts
                let e = (v - r).abs() / r.abs().max(maxabs / 100.0);
                assert!(
                    e <= ALPHA_ONE_CLASSICAL,
                    "{m} {c} {k} {kern:?} t={t}: {v:e} {r:e} {e:e}"
                );
            }
        }
    }
    // no cut, so the zero count is that of the quadratic
    let under = Oscillator::new(1.0, 1.0, 4.0, 1.0).unwrap();
    let over = Oscillator::new(1.0, 5.0, 1.0, 1.0).unwrap();
    assert_eq!(principal_zero_count(&under).unwrap(), 1);
    assert_eq!(principal_zero_count(&over).unwrap(), 0);
}

#[test]
fn alpha_tends_to_one_from_both_sides() {
    for (m, c, k) in [(1.0, 1.0, 4.0), (1.0, 0.5, 1.0)] {
        for kern in [Kernel::G, Kernel::DG, Kernel::IntegralG] {
            let mut last = [f64::INFINITY; 2];
            for delta in [1e-2, 1e-3, 1e-4] {
                for (side, a) in [1.0 - delta, 1.0 + delta].into_iter().enumerate() {
                    let g = Green::new(Oscillator::new(m, c, k, a).unwrap()).unwrap();
                    let mut dev = 0.0f64;
                    for i in 1..=20 {
                        let t = f64::from(i) * 0.5;
                        dev =
                            dev.max((g.eval(t, kern).unwrap() - classical(m, c, k, t, kern)).abs());
                    }
                    // first order in δ, and shrinking with it
                    assert!(
                        dev <= ALPHA_ONE_SLOPE * delta,
                        "{kern:?} alpha={a}: {dev:e}"
                    );
                    assert!(dev < last[side], "{kern:?} alpha={a}");
                    last[side] = dev;
                }
            }
        }
    }
}

#[test]
fn undamped_and_free_mass_for_every_alpha() {
    for a in [0.3, 1.0, 1.5, 1.9] {
        // c = 0: G = sin(ωt)/(mω)
        let g = Green::new(Oscillator::new(2.0, 0.0, 8.0, a).unwrap()).unwrap();
        for t in [0.5, 3.0, 40.0] {
            let v = g.eval(t, Kernel::G).unwrap();
            assert!((v - (2.0 * t).sin() / 4.0).abs() <= 1e-15, "{a} {t}");
        }
        // c = k = 0: G = t/m
        let g = Green::new(Oscillator::new(2.0, 0.0, 0.0, a).unwrap()).unwrap();
        for t in [0.5, 3.0, 40.0] {
            assert_eq!(g.eval(t, Kernel::G).unwrap(), t / 2.0);
            assert_eq!(g.eval(t, Kernel::IntegralG).unwrap(), t * t / 4.0);
        }
    }
}
