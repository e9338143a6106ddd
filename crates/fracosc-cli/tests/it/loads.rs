//! `response --impulse`, `--ground-acceleration` and `--dt`: values against the Green's
//! function at shifted times, the energy balance, superposition, other methods on the same
//! load, and every refusal naming its flags.

use crate::support::{bad, fracosc_stdin, json, ok, temp_file};
use serde_json::Value;

const OSC: [&str; 8] = ["--m", "2", "--c", "1", "--k", "4", "--alpha", "0.5"];

fn with(extra: &[&str]) -> Vec<String> {
    OSC.iter().chain(extra).map(|s| s.to_string()).collect()
}

fn run_json(cmd: &str, extra: &[&str]) -> Value {
    let mut a = vec![cmd.to_string()];
    a.extend(with(extra));
    let r: Vec<&str> = a.iter().map(String::as_str).collect();
    json(&r)
}

fn nums(v: &Value, key: &str) -> Vec<f64> {
    v[key]
        .as_array()
        .unwrap_or_else(|| panic!("no array {key} in {v}"))
        .iter()
        .map(|x| match x {
            Value::Number(n) => n.as_f64().expect("f64"),
            Value::String(s) => s.parse().expect("a decimal string"),
            other => panic!("not a number: {other}"),
        })
        .collect()
}

/// `I G^{(d)}(t − t0)` from `fracosc green` at the shifted times.
fn green_shifted(alpha: &str, d: &str, taus: &str) -> Vec<f64> {
    let g = json(&[
        "green", "--m", "2", "--c", "1", "--k", "4", "--alpha", alpha, "--deriv", d, "--t", taus,
    ]);
    nums(&g, "values")
}

#[test]
fn impulse_is_i_times_g_at_the_shifted_time() {
    for alpha in ["0.5", "1.5"] {
        let r = json(&[
            "response",
            "--m",
            "2",
            "--c",
            "1",
            "--k",
            "4",
            "--alpha",
            alpha,
            "--impulse",
            "3,0.5",
            "--output",
            "y,ydot,yddot",
            "--t",
            "0,0.25,0.75,1.5,3.5,20.5",
        ]);
        let (y, yd, ydd) = (nums(&r, "y"), nums(&r, "ydot"), nums(&r, "yddot"));
        let (ye, yde, ydde) = (
            nums(&r, "y_error"),
            nums(&r, "ydot_error"),
            nums(&r, "yddot_error"),
        );
        // nothing moves before the impulse
        for i in 0..2 {
            assert_eq!(
                (y[i], yd[i], ydd[i]),
                (0.0, 0.0, 0.0),
                "alpha {alpha}, t index {i}"
            );
        }
        let taus = "0.25,1,3,20";
        let g = green_shifted(alpha, "0", taus);
        let dg = green_shifted(alpha, "1", taus);
        let ddg = green_shifted(alpha, "2", taus);
        let scale = g.iter().fold(0.0f64, |a, x| a.max(3.0 * x.abs()));
        for j in 0..4 {
            let i = j + 2;
            let close = |v: f64, want: f64, err: f64, what: &str| {
                assert!(
                    (v - want).abs() <= 1e-14 * scale.max(want.abs()) + err,
                    "alpha {alpha} {what}({}) = {v}, 3 G = {want}, error {err}",
                    i
                );
                assert!(err < 1e-11, "alpha {alpha} {what} error {err}");
            };
            close(y[i], 3.0 * g[j], ye[i], "y");
            close(yd[i], 3.0 * dg[j], yde[i], "ydot");
            close(
                ydd[i],
                3.0 * ddg[j],
                ydde[i] + 1e-14 * 3.0 * ddg[j].abs(),
                "yddot",
            );
        }
    }
}

#[test]
fn impulse_right_after_it_has_the_velocity_i_over_m() {
    let r = run_json("response", &["--impulse", "3,0.5", "--t", "0.5"]);
    assert_eq!(nums(&r, "y"), vec![0.0]);
    assert_eq!(nums(&r, "ydot"), vec![1.5]);
    assert_eq!(r["impulse"], "3,0.5", "the input is echoed as given");
}

#[test]
fn impulse_at_30_digits_agrees_with_green_at_30_digits() {
    // m = 1, I = 1: y = G(t − t0) exactly, and τ = 0.75 − 0.5 = 0.25 is exact
    let r = ok(&[
        "response",
        "--m",
        "1",
        "--c",
        "20",
        "--k",
        "400",
        "--alpha",
        "pi/4",
        "--impulse",
        "1,0.5",
        "--t",
        "0.75",
        "--digits",
        "30",
    ]);
    let g = ok(&[
        "green", "--m", "1", "--c", "20", "--k", "400", "--alpha", "pi/4", "--t", "0.25",
        "--digits", "30",
    ]);
    let cell = |s: &str, j: usize| -> String {
        s.lines()
            .nth(1)
            .expect("a row")
            .split(',')
            .nth(j)
            .expect("a cell")
            .to_string()
    };
    let (y, v) = (cell(&r, 1), cell(&g, 1));
    // 29 significant digits agree (the last may be rounded differently by the two bounds)
    let head = |s: &str| -> (String, String) {
        let (m, e) = s.split_once('e').expect("exponent");
        (
            m.replace('.', "")
                .trim_start_matches('-')
                .chars()
                .take(29)
                .collect(),
            e.to_string(),
        )
    };
    assert_eq!(head(&y), head(&v), "{y} vs {v}");
    assert_eq!(y.starts_with('-'), v.starts_with('-'));
    // the bound of the verified value is printed too
    let bound: f64 = cell(&r, 3).parse().expect("y_error");
    assert!(
        bound < 1e-30 * v.parse::<f64>().expect("G").abs(),
        "{bound}"
    );
}

#[test]
fn impulse_superposes_with_initial_conditions_and_a_force() {
    let both = run_json(
        "response",
        &[
            "--impulse",
            "3,0.5",
            "--y0",
            "1",
            "--force-harmonic",
            "sin,3",
            "--t",
            "0.2,0.75,2",
        ],
    );
    let rest = run_json(
        "response",
        &[
            "--y0",
            "1",
            "--force-harmonic",
            "sin,3",
            "--t",
            "0.2,0.75,2",
        ],
    );
    let imp = run_json("response", &["--impulse", "3,0.5", "--t", "0.2,0.75,2"]);
    for key in ["y", "ydot"] {
        let (a, b, c) = (nums(&both, key), nums(&rest, key), nums(&imp, key));
        let e = nums(&both, &format!("{key}_error"));
        for i in 0..3 {
            assert!(
                (a[i] - b[i] - c[i]).abs() <= e[i],
                "{key}[{i}]: {} vs {} + {}",
                a[i],
                b[i],
                c[i]
            );
        }
    }
}

#[test]
fn the_energy_after_an_impulse_balances() {
    // m ẏ²/2 + k y²/2 + ∫ c D^α y ẏ = I²/(2m) after the impulse, for every α
    for alpha in ["0.5", "1", "1.5"] {
        let r = json(&[
            "response",
            "--m",
            "2",
            "--c",
            "1",
            "--k",
            "4",
            "--alpha",
            alpha,
            "--impulse",
            "3,1",
            "--output",
            "y,ydot,energy",
            "--t",
            "0.5,1.5,3,6",
        ]);
        let (y, yd, en) = (nums(&r, "y"), nums(&r, "ydot"), nums(&r, "energy"));
        let ee = nums(&r, "energy_error");
        assert_eq!(en[0], 0.0);
        for i in 1..4 {
            let total = yd[i] * yd[i] + 2.0 * y[i] * y[i] + en[i];
            assert!(
                (total - 2.25).abs() <= 1e-11 + ee[i],
                "alpha {alpha}, point {i}: {total} != 9/4"
            );
        }
    }
}

#[test]
fn impulse_refusals_name_both_flags() {
    let v = |x: &[&str]| with(x);
    let cases: Vec<(Vec<String>, Vec<&str>)> = vec![
        (
            v(&["--impulse", "3", "--method", "wavelet", "--t", "1"]),
            vec!["--method", "--impulse"],
        ),
        (
            v(&[
                "--impulse",
                "3",
                "--y0",
                "1",
                "--output",
                "y,energy",
                "--t",
                "1",
            ]),
            vec!["--output energy", "--impulse", "--y0"],
        ),
        (
            v(&[
                "--impulse",
                "3",
                "--force",
                "1",
                "--output",
                "energy",
                "--t",
                "1",
            ]),
            vec!["--output energy", "--impulse", "force"],
        ),
        (
            v(&["--impulse", "3,-1", "--t", "1"]),
            vec!["--impulse", ">= 0"],
        ),
        (
            v(&["--impulse", "3,1,2", "--t", "1"]),
            vec!["--impulse", "I,T0"],
        ),
        (v(&["--impulse", "x", "--t", "1"]), vec!["--impulse"]),
    ];
    for (args, needles) in cases {
        let mut a = vec!["response"];
        a.extend(args.iter().map(String::as_str));
        bad(&a, &needles);
    }
    bad(
        &[
            "response",
            "--m",
            "2",
            "--c",
            "1",
            "--k",
            "4",
            "--alpha",
            "1.5",
            "--impulse",
            "3,1",
            "--output",
            "yddot",
            "--t",
            "1",
        ],
        &["--impulse", "--output yddot", "t0"],
    );
}

#[test]
fn ground_acceleration_is_the_force_minus_m_a() {
    // a_g = 2t sampled every 0.5 (exact for the piecewise-linear sampled load) against the
    // formula -m a_g = -4t by the quadrature method
    let rec = temp_file("ag-dt.csv", "# ground record\na_g\n0\n1\n2\n3\n4\n");
    let r = run_json(
        "response",
        &[
            "--ground-acceleration",
            rec.to_str().expect("path"),
            "--dt",
            "0.5",
            "--t",
            "0.3,1,2",
        ],
    );
    let q = run_json(
        "response",
        &[
            "--force",
            "-4*t",
            "--method",
            "quadrature",
            "--t",
            "0.3,1,2",
        ],
    );
    let (a, b) = (nums(&r, "y"), nums(&q, "y"));
    let (ea, eb) = (nums(&r, "y_error"), nums(&q, "y_error"));
    for i in 0..3 {
        assert!(
            (a[i] - b[i]).abs() <= 1e-13 + ea[i] + eb[i],
            "{} vs {}",
            a[i],
            b[i]
        );
        assert!(
            a[i] < 0.0,
            "the base accelerates forward: the mass lags behind"
        );
    }
    // the same record with a time column, with another name chosen by --column, and on stdin
    let timed = temp_file(
        "ag-t.csv",
        "t,acc,other\n0,0,9\n0.5,1,9\n1,2,9\n1.5,3,9\n2,4,9\n",
    );
    let by_col = ok(&{
        let mut a = vec!["response"];
        a.extend(OSC);
        a.extend([
            "--ground-acceleration",
            timed.to_str().expect("path"),
            "--column",
            "acc",
            "--t",
            "0.3,1,2",
        ]);
        a
    });
    let by_dt = ok(&{
        let mut a = vec!["response"];
        a.extend(OSC);
        a.extend([
            "--ground-acceleration",
            rec.to_str().expect("path"),
            "--dt",
            "0.5",
            "--t",
            "0.3,1,2",
        ]);
        a
    });
    assert_eq!(by_col, by_dt);
    let mut a = vec!["response"];
    a.extend(OSC);
    a.extend([
        "--ground-acceleration",
        "-",
        "--dt",
        "1/2",
        "--t",
        "0.3,1,2",
    ]);
    let piped = fracosc_stdin(&a, "0\n1\n2\n3\n4\n");
    assert_eq!(piped.code, 0, "{}", piped.stderr);
    assert_eq!(piped.stdout, by_dt, "a headerless single column with --dt");
}

#[test]
fn force_csv_takes_dt_and_column() {
    let one = temp_file("f-dt.csv", "f\n1\n1\n1\n1\n");
    let named = temp_file("f-col.csv", "t,load\n0,1\n1,1\n2,1\n3,1\n");
    let run = |extra: &[&str]| {
        let mut a = vec!["response"];
        a.extend(OSC);
        a.extend(extra);
        a.extend(["--t", "0.5,2.5"]);
        ok(&a)
    };
    let a = run(&["--force-csv", one.to_str().expect("path"), "--dt", "1"]);
    let b = run(&[
        "--force-csv",
        named.to_str().expect("path"),
        "--column",
        "load",
    ]);
    assert_eq!(a, b);
    // a constant load: the step response, ∫G, against the quadrature method's
    let q = run(&["--force", "1", "--method", "quadrature"]);
    let col = |s: &str, j: usize| -> Vec<f64> {
        s.lines()
            .skip(1)
            .map(|l| l.split(',').nth(j).expect("cell").parse().expect("num"))
            .collect()
    };
    for (x, y) in col(&a, 1).iter().zip(col(&q, 1)) {
        assert!((x - y).abs() < 1e-12, "{x} vs {y}");
    }
}

#[test]
fn record_refusals_name_the_flags() {
    let ag3 = temp_file("ag3.csv", "time,acc,other\n0,0,9\n1,1,9\n");
    let tf = temp_file("tf.csv", "t,f\n0,1\n1,1\n");
    let col0 = temp_file("col0.csv", "0\n1\n2\n");
    let p = |x: &std::path::PathBuf| x.to_str().expect("path").to_string();
    let cases: Vec<(Vec<String>, Vec<&str>)> = vec![
        (
            with(&["--ground-acceleration", &p(&ag3), "--dt", "1", "--t", "1"]),
            vec!["--ground-acceleration", "--column", "a_g"],
        ),
        (
            with(&["--force-csv", &p(&tf), "--dt", "0.5", "--t", "1"]),
            vec!["--force-csv", "--dt", "t column"],
        ),
        (
            with(&["--force", "1", "--dt", "0.5", "--t", "1"]),
            vec!["--dt", "--force-csv", "--ground-acceleration"],
        ),
        (
            with(&["--force", "1", "--column", "f", "--t", "1"]),
            vec!["--column", "--t-file", "--force-csv"],
        ),
        (
            with(&["--ground-acceleration", &p(&col0), "--t", "1"]),
            vec!["--ground-acceleration", "--dt"],
        ),
        (
            with(&["--ground-acceleration", &p(&col0), "--dt", "0", "--t", "1"]),
            vec!["--dt", "> 0"],
        ),
        (
            with(&[
                "--ground-acceleration",
                &p(&ag3),
                "--column",
                "nope",
                "--t",
                "1",
            ]),
            vec!["--column nope", "time,acc,other"],
        ),
        (
            with(&[
                "--ground-acceleration",
                &p(&col0),
                "--force",
                "1",
                "--t",
                "1",
            ]),
            vec!["--ground-acceleration", "--force"],
        ),
        (
            with(&[
                "--ground-acceleration",
                &p(&col0),
                "--dt",
                "1",
                "--digits",
                "20",
                "--t",
                "1",
            ]),
            vec!["--digits", "--ground-acceleration"],
        ),
    ];
    for (args, needles) in cases {
        let mut a = vec!["response"];
        a.extend(args.iter().map(String::as_str));
        bad(&a, &needles);
    }
}

#[test]
fn a_sampled_force_has_acceleration_and_damper_force() {
    // a triangle sampled every 0.25 (its kinks at samples: the interpolant is the triangle)
    // is r(t) − 2 r(t − 1) + r(t − 2) with the ramp r(t) = t: its acceleration is that
    // combination of the ramp's accelerations (a smooth force, by quadrature)
    let mut text = String::from("t,f\n");
    for i in 0..=12 {
        let t = 0.25 * f64::from(i);
        text.push_str(&format!("{t},{}\n", (1.0 - (t - 1.0).abs()).max(0.0)));
    }
    let rec = temp_file("triangle.csv", &text);
    let ts = [0.1, 0.9, 1.6, 2.5, 3.0];
    let list = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x}"))
            .collect::<Vec<_>>()
            .join(",")
    };
    let s = run_json(
        "response",
        &[
            "--force-csv",
            rec.to_str().expect("path"),
            "--output",
            "y,yddot,damper",
            "--t",
            &list(&ts),
        ],
    );
    let ramp_at: Vec<f64> = ts
        .iter()
        .flat_map(|&t| [t, t - 1.0, t - 2.0])
        .filter(|&x| x > 0.0)
        .collect();
    let r = run_json(
        "response",
        &[
            "--force",
            "t",
            "--method",
            "quadrature",
            "--output",
            "yddot",
            "--t",
            &list(&ramp_at),
        ],
    );
    let (ra, rae) = (nums(&r, "yddot"), nums(&r, "yddot_error"));
    let ramp = |t: f64| -> (f64, f64) {
        if t <= 0.0 {
            return (0.0, 0.0);
        }
        let i = ramp_at
            .iter()
            .position(|&x| (x - t).abs() < 1e-12)
            .expect("a ramp time");
        (ra[i], rae[i])
    };
    let (acc, acc_e) = (nums(&s, "yddot"), nums(&s, "yddot_error"));
    for (i, &t) in ts.iter().enumerate() {
        let want = ramp(t).0 - 2.0 * ramp(t - 1.0).0 + ramp(t - 2.0).0;
        let tol = ramp(t).1 + 2.0 * ramp(t - 1.0).1 + ramp(t - 2.0).1 + acc_e[i] + 1e-14;
        assert!(
            (acc[i] - want).abs() <= tol,
            "t = {t}: yddot {} vs {want}",
            acc[i]
        );
        assert!(acc_e[i] < 1e-13, "t = {t}: yddot error {}", acc_e[i]);
    }
    // the equation itself: m ÿ + damper + k y = f
    let (y, d) = (nums(&s, "y"), nums(&s, "damper"));
    let f = [0.1, 0.9, 0.4, 0.0, 0.0];
    for i in 0..5 {
        assert!(
            (2.0 * acc[i] + d[i] + 4.0 * y[i] - f[i]).abs() < 1e-12,
            "point {i}"
        );
    }
    // with initial conditions (Caputo): the sampled part plus the free part
    let both = run_json(
        "response",
        &[
            "--force-csv",
            rec.to_str().expect("path"),
            "--y0",
            "0.5",
            "--y1",
            "-1",
            "--derivative",
            "caputo",
            "--output",
            "yddot",
            "--t",
            &list(&ts),
        ],
    );
    let free = run_json(
        "response",
        &[
            "--y0",
            "0.5",
            "--y1",
            "-1",
            "--derivative",
            "caputo",
            "--output",
            "yddot",
            "--t",
            &list(&ts),
        ],
    );
    let (b, fr, be) = (
        nums(&both, "yddot"),
        nums(&free, "yddot"),
        nums(&both, "yddot_error"),
    );
    for i in 0..5 {
        assert!((b[i] - fr[i] - acc[i]).abs() <= be[i], "point {i}");
    }
}

#[test]
fn a_jump_of_the_load_reaches_the_acceleration() {
    // 8 H(1 − t): ÿ = 8 G'(t) − 8 G'(t − 1) after the jump (the jump's Dirac term in f')
    let r = run_json(
        "response",
        &[
            "--force",
            "8*heaviside(1-t)",
            "--output",
            "y,yddot,damper",
            "--t",
            "0.5,1,1.5,2.25",
        ],
    );
    let (acc, acc_e) = (nums(&r, "yddot"), nums(&r, "yddot_error"));
    let g1 = green_shifted("0.5", "1", "0.5,1,1.5,2.25");
    let g0 = green_shifted("0.5", "1", "0.5,1.25");
    let want = [
        8.0 * g1[0],
        8.0 * g1[1],
        8.0 * (g1[2] - g0[0]),
        8.0 * (g1[3] - g0[1]),
    ];
    for i in 0..4 {
        assert!(
            (acc[i] - want[i]).abs() <= acc_e[i] + 1e-14,
            "point {i}: yddot {} vs {}",
            acc[i],
            want[i]
        );
    }
    // at t = 1 the formula is still 8 (heaviside(0) = 1): ÿ and the damper force are those
    // of the left side, and the equation holds with f(1) = 8
    let (y, d) = (nums(&r, "y"), nums(&r, "damper"));
    let f = [8.0, 8.0, 0.0, 0.0];
    for i in 0..4 {
        assert!(
            (2.0 * acc[i] + d[i] + 4.0 * y[i] - f[i]).abs() < 1e-12,
            "point {i}"
        );
    }
    let mut a = vec!["response"];
    a.extend(OSC);
    a.extend([
        "--force",
        "8*heaviside(1-t)",
        "--output",
        "energy",
        "--t",
        "2",
    ]);
    bad(&a, &["--output", "energy", "jumps", "t = 1"]);
}
