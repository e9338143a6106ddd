//! The arbitrary-precision closed forms against the 40-digit references, the regressions of
//! wrong values, budget refusals and the validation of their inputs.

use fracosc_response::*;
use rug::Float;

pub(crate) fn parse(p: u32, s: &str) -> Float {
    match s {
        "pi/4" => Float::with_val(p, rug::float::Constant::Pi) / 4u32,
        _ => Float::with_val(p, Float::parse(s).expect("decimal")),
    }
}

fn f(p: u32, x: f64) -> Float {
    Float::with_val(p, x)
}

fn osc(m: f64, c: f64, k: f64, alpha: f64) -> OscillatorMp {
    OscillatorMp::new(f(64, m), f(64, c), f(64, k), f(64, alpha)).unwrap()
}

/// `|a − b| ≤ tol`
fn close(a: &Float, b: &Float, tol: &Float) -> bool {
    Float::with_val(a.prec().max(b.prec()), a - b).abs() <= *tol
}

#[test]
fn mp_matches_every_reference_case_at_40_digits() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/reference/response.json"
    ))
    .unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let p = 256;
    let extensive = std::env::var("FRACOSC_EXTENSIVE").is_ok();
    let mut checked = 0;
    for c in v["cases"].as_array().unwrap() {
        let id = c["id"].as_str().unwrap();
        let s = |k: &str| parse(p, c[k].as_str().unwrap());
        let osc = OscillatorMp::new(s("m"), s("c"), s("k"), s("alpha")).unwrap();
        let der = if c["derivative"].as_str().unwrap().starts_with("Caputo") {
            Derivative::Caputo
        } else {
            Derivative::RiemannLiouville
        };
        let e = Float::with_val(p, 1).exp();
        let rate = match c["forcing"].as_str().unwrap() {
            "0" => None,
            "1" => Some(f(p, 0.0)),
            "exp(-t)" => Some(f(p, -1.0)),
            "exp(t)" => Some(f(p, 1.0)),
            other => {
                let inner = other
                    .strip_prefix("exp(")
                    .and_then(|x| x.strip_suffix("*t)"))
                    .unwrap_or_else(|| panic!("{id}: unknown forcing {other}"));
                Some(parse(p, inner))
            }
        };
        let force = match rate {
            None => ForceMp::none(),
            Some(v) => ForceMp::exp(e, v, f(p, 0.0)).unwrap(),
        };
        let parse_all = |k: &str| -> Vec<Float> {
            c[k].as_array()
                .unwrap()
                .iter()
                .map(|x| parse(p, x.as_str().unwrap()))
                .collect()
        };
        let (ts, ys, yps) = (parse_all("t"), parse_all("y"), parse_all("yp"));
        // every point with FRACOSC_EXTENSIVE, every 4th otherwise (and the last)
        let step = if extensive { 1 } else { 4 };
        let idx: Vec<usize> = (0..ts.len())
            .filter(|i| i % step == 0 || *i + 1 == ts.len())
            .collect();
        let tsel: Vec<Float> = idx.iter().map(|&i| ts[i].clone()).collect();
        let r = solve_mp(&osc, &s("y0"), &s("y1"), der, &force, &tsel, 40).unwrap();
        // the reference verifies 40 digits relative to max|r| on the grid; its values are
        // rounded to 40 significant digits
        let digits = c["verified_digits"].as_u64().unwrap() as i32;
        for (want, got, err) in [(&ys, &r.y, &r.y_error), (&yps, &r.ydot, &r.ydot_error)] {
            let max = want.iter().map(|x| x.to_f64().abs()).fold(0.0, f64::max);
            for (q, &i) in idx.iter().enumerate() {
                let round = Float::with_val(p, want[i].abs_ref()) * 5e-40f64;
                let tol = round + max * 10f64.powi(-digits);
                assert!(
                    close(&got[q], &want[i], &tol),
                    "{id} t={} got {} want {}",
                    ts[i],
                    got[q],
                    want[i]
                );
                // the verified bound is a bound: within it of the reference (up to the
                // reference's own uncertainty)
                let d = Float::with_val(p, &got[q] - &want[i]).abs();
                assert!(
                    d <= Float::with_val(p, err[q].clone() + &tol),
                    "{id} t={}",
                    ts[i]
                );
                checked += 1;
            }
        }
    }
    println!("{checked} reference values at 40 digits");
    assert!(checked >= 11 * 2 * 11);
}

/// The f64 closed form at the same (exact binary) parameters, within its own estimate.
fn f64_closed_form(o: (f64, f64, f64, f64), force: &Force, t: f64) -> (f64, f64, f64, f64) {
    let osc = Oscillator::new(o.0, o.1, o.2, o.3).unwrap();
    let ic = InitialConditions::new(0.0, 0.0, Derivative::RiemannLiouville).unwrap();
    let r = solve(
        &osc,
        &ic,
        force,
        &Method::ClosedForm,
        &[t],
        Parallelism::Sequential,
    )
    .unwrap();
    (r.y[0], r.y_error[0], r.ydot[0], r.ydot_error[0])
}

#[test]
fn harmonic_force_faster_than_the_oscillator_is_verified() {
    // issue 9 item 2: 30 digits printed −63558.49…, 40 digits 0.366; the true value is
    // 0.298477786943930 (the f64 closed form and the quadrature agree)
    let o = osc(1.0, 0.5, 1.0, 0.5);
    let force = ForceMp::harmonic(HarmonicKind::Sin, f(64, 2.0), f(64, 1.0)).unwrap();
    let zero = f(64, 0.0);
    let t = [f(64, 100.0)];
    let r30 = solve_mp(
        &o,
        &zero,
        &zero,
        Derivative::RiemannLiouville,
        &force,
        &t,
        30,
    )
    .unwrap();
    let r40 = solve_mp(
        &o,
        &zero,
        &zero,
        Derivative::RiemannLiouville,
        &force,
        &t,
        40,
    )
    .unwrap();
    let (y, ye, yd, yde) = f64_closed_form(
        (1.0, 0.5, 1.0, 0.5),
        &Force::harmonic(HarmonicKind::Sin, 2.0, 1.0).unwrap(),
        100.0,
    );
    assert!(
        (r30.y[0].to_f64() - y).abs() <= ye,
        "{} vs {y} ± {ye:e}",
        r30.y[0]
    );
    assert!((r30.ydot[0].to_f64() - yd).abs() <= yde);
    let tol = Float::with_val(64, r40.y[0].abs_ref()) * 1e-30f64;
    assert!(
        close(&r30.y[0], &r40.y[0], &tol),
        "{} vs {}",
        r30.y[0],
        r40.y[0]
    );
    // the bound claimed at 30 digits holds against 40 digits
    assert!(close(&r30.y[0], &r40.y[0], &r30.y_error[0]));
    assert!(close(&r30.ydot[0], &r40.ydot[0], &r30.ydot_error[0]));
}

#[test]
fn fast_decaying_exponential_force_is_verified() {
    // issue 9 item 2: −1152.57 printed for 1.1661530936e-7 (m = 1, c = 20, k = 400, α = π/4)
    let a = std::f64::consts::FRAC_PI_4;
    let o = osc(1.0, 20.0, 400.0, a);
    let e = std::f64::consts::E;
    let force = ForceMp::exp(f(64, e), f(64, -50.0), f(64, 0.0)).unwrap();
    let zero = f(64, 0.0);
    let t = [f(64, 2.0)];
    let r20 = solve_mp(&o, &zero, &zero, Derivative::Caputo, &force, &t, 20).unwrap();
    let r30 = solve_mp(&o, &zero, &zero, Derivative::Caputo, &force, &t, 30).unwrap();
    let (y, ye, ..) = f64_closed_form(
        (1.0, 20.0, 400.0, a),
        &Force::exp(e, -50.0, 0.0).unwrap(),
        2.0,
    );
    assert!(
        (r20.y[0].to_f64() - y).abs() <= ye,
        "{} vs {y} ± {ye:e}",
        r20.y[0]
    );
    assert!((r20.y[0].to_f64() / 1.1661530936e-7 - 1.0).abs() < 1e-10);
    let tol = Float::with_val(64, r30.y[0].abs_ref()) * 1e-20f64;
    assert!(close(&r20.y[0], &r30.y[0], &tol));
    assert!(close(&r20.y[0], &r30.y[0], &r20.y_error[0]));
}

#[test]
fn absurd_requests_are_refused_before_computing() {
    let o = osc(1.0, 0.5, 1.0, 0.5);
    let force = ForceMp::harmonic(HarmonicKind::Sin, f(64, 3.0), f(64, 1.0)).unwrap();
    let zero = f(64, 0.0);
    // 3 GB at t = 1e10, an abort inside GMP at 1e20; the bit count overflowed a u32 at 7e8
    for t in [7e8, 1e10, 1e20, 1e300] {
        let r = solve_mp(
            &o,
            &zero,
            &zero,
            Derivative::RiemannLiouville,
            &force,
            &[f(64, t)],
            30,
        );
        assert!(
            matches!(
                r,
                Err(Error::Budget {
                    what: "working precision (bits)",
                    ..
                })
            ),
            "t = {t}: {r:?}"
        );
    }
    // many digits at a moderate time: over the work limit
    let r = solve_mp(
        &o,
        &zero,
        &zero,
        Derivative::RiemannLiouville,
        &force,
        &[f(64, 500.0)],
        10_000,
    );
    assert!(matches!(r, Err(Error::Budget { .. })), "{r:?}");
    // the refusal names the limit
    let msg = r.unwrap_err().to_string();
    assert!(msg.contains("over the limit"), "{msg}");
    // a refusal at any point refuses the whole request before the first point is computed
    let r = solve_mp(
        &o,
        &zero,
        &zero,
        Derivative::RiemannLiouville,
        &force,
        &[f(64, 1.0), f(64, 1e12)],
        30,
    );
    assert!(matches!(r, Err(Error::Budget { .. })));
}

#[test]
fn forces_and_inputs_are_validated() {
    let p = 64;
    let one = f(p, 1.0);
    let nan = f(p, f64::NAN);
    let inf = f(p, f64::INFINITY);
    for h in [-1.0, 0.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            ForceMp::exp(f(p, h), one.clone(), one.clone()),
            Err(Error::ForceParameter { name: "h", .. })
        ));
    }
    assert!(matches!(
        ForceMp::exp(one.clone(), nan.clone(), one.clone()),
        Err(Error::ForceParameter { name: "v", .. })
    ));
    assert!(matches!(
        ForceMp::exp(one.clone(), one.clone(), inf.clone()),
        Err(Error::ForceParameter { name: "theta", .. })
    ));
    assert!(matches!(
        ForceMp::harmonic(HarmonicKind::Cos, inf.clone(), one.clone()),
        Err(Error::ForceParameter { name: "omega", .. })
    ));
    assert!(matches!(
        ForceMp::harmonic(HarmonicKind::Sin, one.clone(), nan.clone()),
        Err(Error::ForceParameter {
            name: "amplitude",
            ..
        })
    ));
    let o = osc(1.0, 20.0, 400.0, 0.5);
    let zero = f(p, 0.0);
    let none = ForceMp::none();
    let t = [f(p, 0.5)];
    let d = Derivative::Caputo;
    assert!(matches!(
        solve_mp(&o, &nan, &zero, d, &none, &t, 20),
        Err(Error::Parameter { name: "y0", .. })
    ));
    assert!(matches!(
        solve_mp(&o, &zero, &inf, d, &none, &t, 20),
        Err(Error::Parameter { name: "y1", .. })
    ));
    for bad in [f64::NAN, f64::INFINITY, -1.0] {
        assert!(matches!(
            solve_mp(&o, &one, &zero, d, &none, &[f(p, bad)], 20),
            Err(Error::Time { .. })
        ));
    }
    for digits in [0, MAX_DIGITS + 1] {
        assert!(matches!(
            solve_mp(&o, &one, &zero, d, &none, &t, digits),
            Err(Error::Digits { .. })
        ));
    }
}

#[test]
fn exact_cases_are_exact() {
    let p = 64;
    let o = osc(1.0, 20.0, 0.0, 0.5);
    let y0 = f(p, 1.5);
    let y1 = f(p, -2.0);
    let zero = f(p, 0.0);
    let none = ForceMp::none();
    // t = 0: the initial values; Caputo with k = 0 and y1 = 0: y ≡ y0
    let r = solve_mp(
        &o,
        &y0,
        &y1,
        Derivative::Caputo,
        &none,
        std::slice::from_ref(&zero),
        25,
    )
    .unwrap();
    assert_eq!((r.y[0].to_f64(), r.ydot[0].to_f64()), (1.5, -2.0));
    let r = solve_mp(&o, &y0, &zero, Derivative::Caputo, &none, &[f(p, 3.0)], 25).unwrap();
    assert_eq!((r.y[0].to_f64(), r.ydot[0].to_f64()), (1.5, 0.0));
    assert!(r.y_error[0].is_zero());
}

#[test]
fn free_response_without_stiffness_keeps_the_rows_after_a_zero_first_row() {
    // found by the differential suite: for k = 0 the first row of G'' (RL y0 in ẏ) is zero
    // and ended the sum; ẏ came out −0.354 instead of −0.616. Reference: mpmath at 100
    // digits at the same binary parameters, ẏ = y0 E_{2−α,0}(z)/t + y1 E_{2−α,1}(z),
    // z = −(c/m) t^{2−α}.
    let o = osc(
        2.558354304404582,
        1.9387396928433955,
        0.0,
        0.09991956047484066,
    );
    let r = solve_mp(
        &o,
        &f(64, 0.6704061177908076),
        &f(64, -0.8751242638455657),
        Derivative::RiemannLiouville,
        &ForceMp::none(),
        &[f(64, 8.228169456606496)],
        30,
    )
    .unwrap();
    let y = parse(128, "-0.137154237831472975715088652270518730512094");
    let yd = parse(128, "-0.616446961224282246623090043011519480275028");
    let tol = |x: &Float| Float::with_val(128, x.abs_ref()) * 1e-30f64;
    assert!(close(&r.y[0], &y, &tol(&y)), "{}", r.y[0]);
    assert!(close(&r.ydot[0], &yd, &tol(&yd)), "{}", r.ydot[0]);
}
