//! `fracosc response --output`: columns, JSON keys, the default layout, and refusals.
#![allow(clippy::unwrap_used)]

use crate::support::{bad, fracosc, json, ok, temp_file};

const OSC: [&str; 11] = [
    "response",
    "--m",
    "1",
    "--c",
    "0.4",
    "--k",
    "4",
    "--alpha",
    "1",
    "--t",
    "0.5,2,7.5",
];

fn args<'a>(rest: &[&'a str]) -> Vec<&'a str> {
    let mut v = OSC.to_vec();
    v.extend_from_slice(rest);
    v
}

#[test]
fn default_output_is_y_and_ydot() {
    let plain = ok(&args(&["--force-harmonic", "cos,2.5,1.5"]));
    let listed = ok(&args(&[
        "--force-harmonic",
        "cos,2.5,1.5",
        "--output",
        "y,ydot",
    ]));
    assert_eq!(plain, listed);
    assert_eq!(plain.lines().next().unwrap(), "t,y,ydot,y_error,ydot_error");
}

#[test]
fn every_output_has_its_column_and_error_column() {
    let out = ok(&args(&[
        "--force-harmonic",
        "cos,2.5,1.5",
        "--output",
        "damper,y,energy,yddot,spring",
    ]));
    let mut lines = out.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t,damper,y,energy,yddot,spring,damper_error,y_error,energy_error,yddot_error,spring_error"
    );
    for line in lines {
        let cells: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
        assert_eq!(cells.len(), 11);
        // spring = k y; the energy of a viscous damper is positive
        assert!((cells[5] - 4.0 * cells[2]).abs() <= cells[10]);
        assert!(cells[3] > 0.0);
        for e in &cells[6..] {
            assert!(*e >= 0.0 && *e < 1e-11, "{line}");
        }
    }
}

#[test]
fn json_has_the_same_keys() {
    let v = json(&args(&[
        "--force-harmonic",
        "sin,3",
        "--y0",
        "0.5",
        "--derivative",
        "caputo",
        "--output",
        "yddot,damper",
    ]));
    for key in ["t", "yddot", "damper", "yddot_error", "damper_error"] {
        assert_eq!(v[key].as_array().unwrap().len(), 3, "{key}");
    }
    assert!(v.get("y").is_none());
    assert_eq!(v["derivative"], "caputo");
    // the damper of alpha = 1 is c ydot: check it against the y,ydot run
    let w = json(&args(&[
        "--force-harmonic",
        "sin,3",
        "--y0",
        "0.5",
        "--derivative",
        "caputo",
    ]));
    for i in 0..3 {
        let d = v["damper"][i].as_f64().unwrap();
        let cv = 0.4 * w["ydot"][i].as_f64().unwrap();
        let e = v["damper_error"][i].as_f64().unwrap() + 0.4 * w["ydot_error"][i].as_f64().unwrap();
        assert!((d - cv).abs() <= e, "{d} {cv} {e}");
    }
}

#[test]
fn unsupported_outputs_are_refused_with_exit_2() {
    bad(
        &args(&["--output", "y,force"]),
        &["--output", "force", "yddot, damper"],
    );
    bad(&args(&["--output", "y,y"]), &["--output", "twice"]);
    bad(&args(&["--output", ""]), &["--output"]);
    bad(
        &args(&["--y0", "1", "--output", "damper"]),
        &["--output", "Caputo", "y, ydot and spring"],
    );
    bad(
        &args(&[
            "--force-exp",
            "2,-1,0",
            "--digits",
            "20",
            "--output",
            "energy",
        ]),
        &["--output", "energy", "--digits 15"],
    );
    let csv = temp_file("outputs-force.csv", "t,f\n0,0\n1,1\n2,0\n");
    let path = csv.to_str().unwrap();
    bad(
        &[
            "response",
            "--m",
            "1",
            "--c",
            "0.4",
            "--k",
            "4",
            "--alpha",
            "0.5",
            "--t",
            "1",
            "--force-csv",
            path,
            "--output",
            "energy",
        ],
        &[
            "--output energy",
            "sampled force",
            "--force-csv",
            "yddot, damper and spring",
        ],
    );
    // spring is available for samples
    let r = fracosc(&[
        "response",
        "--m",
        "1",
        "--c",
        "0.4",
        "--k",
        "4",
        "--alpha",
        "0.5",
        "--t",
        "1",
        "--force-csv",
        path,
        "--output",
        "spring",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stdout.starts_with("t,spring,spring_error\n"));
}

#[test]
fn steady_and_transient_of_a_harmonic_load() {
    // α = 1: y_ss = A Re[e^{iωt} / (k − mω² + icω)] (m = 1, c = 0.4, k = 4, A = 1.5, ω = 2.5)
    let out = ok(&args(&[
        "--force-harmonic",
        "cos,2.5,1.5",
        "--output",
        "y,steady,transient",
    ]));
    let mut lines = out.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t,y,steady,transient,y_error,steady_error,transient_error"
    );
    let (w, a) = (2.5f64, 1.5f64);
    let (pr, pi) = (4.0 - w * w, 0.4 * w);
    let den = pr * pr + pi * pi;
    for line in lines {
        let c: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let t = c[0];
        // Re[(cos ωt + i sin ωt)(pr − i pi)] / den
        let exact = a * ((w * t).cos() * pr + (w * t).sin() * pi) / den;
        assert!((c[2] - exact).abs() <= c[5] + 4e-16 * exact.abs(), "{line}");
        assert!((c[2] + c[3] - c[1]).abs() <= c[4] + c[5] + c[6], "{line}");
        for e in &c[4..] {
            assert!(*e >= 0.0 && *e < 1e-13, "{line}");
        }
    }
    // JSON: the same keys; the transient of the viscous damper decays like e^{−ct/2m}
    let v = json(&args(&[
        "--force-harmonic",
        "cos,2.5,1.5",
        "--output",
        "transient",
    ]));
    assert!(v["transient_error"].is_array());
    let tr: Vec<f64> = v["transient"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    // (the free motion that cancels y_ss(0), ẏ_ss(0): at most (|y_ss| + |ẏ_ss|/ω_d) e^{−0.2t})
    assert!(tr[0].abs() > 0.05, "{tr:?}");
    for (t, x) in [0.5f64, 2.0, 7.5].iter().zip(&tr) {
        assert!(x.abs() < 1.4 * (-0.2 * t).exp(), "{tr:?}");
    }
}

#[test]
fn steady_and_transient_are_refused_without_a_harmonic_load() {
    for (extra, needle) in [
        (vec!["--force", "sin(t)"], "harmonic force"),
        (
            vec!["--force-harmonic", "sin,2", "--impulse", "1,0.5"],
            "--impulse",
        ),
    ] {
        for o in ["steady", "transient"] {
            let mut a = args(&extra);
            a.extend(["--output", o]);
            bad(&a, &["--output", needle]);
        }
    }
    let mut undamped = vec![
        "response", "--m", "1", "--c", "0", "--k", "4", "--alpha", "0.5",
    ];
    undamped.extend([
        "--t",
        "1",
        "--force-harmonic",
        "sin,1",
        "--output",
        "steady",
    ]);
    bad(&undamped, &["--output", "c = 0"]);
}
