//! Extensive sweep (only with `FRACOSC_EXTENSIVE=1`): the f64 Prabhakar function and
//! derivatives against the arbitrary-precision path at seeded random points.

use crate::allowance;
use crate::common::*;
use fracosc_special::{mp, prabhakar_deriv};
use num_complex::Complex64;
use rug::{Complex, Float};

/// A small seeded generator (64-bit LCG, top 53 bits).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

#[test]
fn random_sweep_against_mp() {
    if std::env::var("FRACOSC_EXTENSIVE").is_err() {
        return;
    }
    let mut rng = Lcg(0x5eed_0f01);
    let mut ratios = Vec::new();
    let mut family = Vec::new();
    for i in 0..3000 {
        let a = rng.range(0.25, 1.75);
        let b = rng.range(0.0, 3.0);
        let g = if i % 3 == 0 { rng.range(0.2, 3.0) } else { 1.0 };
        let j = (i % 4) as u32;
        let r = 10f64.powf(rng.range(-3.0, 3.0));
        let t = rng.range(-std::f64::consts::PI, std::f64::consts::PI);
        let z = if i % 5 == 0 {
            Complex64::new(-r, 0.0)
        } else {
            Complex64::from_polar(r, t)
        };
        let f = prabhakar_deriv(a, b, g, j, z).expect("valid");
        let (fa, fb, fg) = (
            Float::with_val(53, a),
            Float::with_val(53, b),
            Float::with_val(53, g),
        );
        let zc = Complex::with_val(53, (z.re, z.im));
        let Ok(e) = mp::ml(&fa, &fb, Some(&fg), j, &zc, 20) else {
            continue;
        };
        let de = mp::ml(&fa, &fb, Some(&fg), j + 1, &zc, 17).expect("mp derivative");
        let e = Complex::with_val(P, &e.value);
        let k = kappa(
            &Complex::with_val(P, &zc),
            &e,
            &Complex::with_val(P, &de.value),
        );
        let en = Float::with_val(P, e.abs_ref()).to_f64();
        if !(en.is_finite() && en > 1e-300) {
            continue;
        }
        let ratio = abs_err64(f, &e) / (k * f64::EPSILON * en);
        let two_param = j == 0 && g == 1.0;
        let max = if two_param {
            allowance::ML_MAX
        } else {
            allowance::ML_FAMILY_MAX
        };
        assert!(
            ratio <= max,
            "a={a} b={b} g={g} j={j} z={z}: {f} vs {e} ratio {ratio}"
        );
        if two_param {
            ratios.push(ratio);
        } else {
            family.push(ratio);
        }
    }
    for (name, v) in [
        ("E_{a,b}", &mut ratios),
        ("derivatives and Prabhakar", &mut family),
    ] {
        let max = v.iter().copied().fold(0.0, f64::max);
        let n = v.len();
        let q = p99(v);
        println!("extensive sweep, {name}: {n} points, err/(k eps |E|) p99 {q:.2} max {max:.2}");
        assert!(q <= allowance::ML_P99);
    }
}
