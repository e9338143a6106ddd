//! What the outputs promise: `--digits D` below 15 rounds the printed values (and grows the
//! error columns by the rounding), `--force-csv` reads its columns by name, messages name
//! the flag.

use crate::support::{bad, fracosc_stdin, ok, temp_file};

const OSC: [&str; 8] = ["--m", "1", "--c", "20", "--k", "400", "--alpha", "pi/4"];

fn args<'a>(cmd: &'a str, rest: &[&'a str]) -> Vec<&'a str> {
    let mut v = vec![cmd];
    v.extend(OSC);
    v.extend(rest);
    v
}

/// The cells of the data rows of a CSV output, by column.
fn column(out: &str, j: usize) -> Vec<String> {
    out.lines()
        .skip(1)
        .map(|l| l.split(',').nth(j).expect("column").to_string())
        .collect()
}

#[test]
fn fewer_digits_round_the_printed_values() {
    let full = ok(&args("green", &["--t", "0.5,1,7.25"]));
    for d in ["1", "3", "9"] {
        let short = ok(&args("green", &["--t", "0.5,1,7.25", "--digits", d]));
        let n: usize = d.parse().expect("digits");
        for (a, b) in column(&full, 1).iter().zip(column(&short, 1)) {
            let x: f64 = a.parse().expect("number");
            assert_eq!(b, format!("{:.*e}", n - 1, x), "--digits {d}");
        }
        // the times are echoed as given
        assert_eq!(column(&full, 0), column(&short, 0));
    }
    // ml: both parts
    let full = ok(&["ml", "--alpha", "0.5", "--beta", "1", "--z=-3+4i,2"]);
    let short = ok(&[
        "ml",
        "--alpha",
        "0.5",
        "--beta",
        "1",
        "--z=-3+4i,2",
        "--digits",
        "4",
    ]);
    for j in [2, 3] {
        for (a, b) in column(&full, j).iter().zip(column(&short, j)) {
            let x = a.parse::<f64>().expect("number");
            // zero stays `0e0` (one style per column)
            let want = if x == 0.0 {
                "0e0".to_string()
            } else {
                format!("{x:.3e}")
            };
            assert_eq!(b, want);
        }
    }
    // response: the error column grows by the rounding, so it still bounds the error
    let r = ["--force-exp", "e,-6,0", "--t", "0.3,1.1"];
    let full = ok(&args("response", &r));
    let mut rd = r.to_vec();
    rd.extend(["--digits", "4"]);
    let short = ok(&args("response", &rd));
    for (j, je) in [(1, 3), (2, 4)] {
        let (y, e) = (column(&full, j), column(&full, je));
        let (ys, es) = (column(&short, j), column(&short, je));
        for i in 0..y.len() {
            let (y, e): (f64, f64) = (y[i].parse().expect("y"), e[i].parse().expect("e"));
            let (ys, es): (f64, f64) = (ys[i].parse().expect("y"), es[i].parse().expect("e"));
            assert_eq!(column(&short, j)[i], format!("{y:.3e}"));
            assert!(
                es >= e + (y - ys).abs(),
                "{es:e} < {e:e} + |{y:e} - {ys:e}|"
            );
            assert!(es <= 2.0 * (e + (y - ys).abs()));
        }
    }
}

#[test]
fn force_csv_columns_by_name_comments_and_stdin() {
    let t = ["0", "0.5", "1", "1.5", "2"];
    let f = ["1", "0.8", "0.5", "0.2", "0"];
    let plain: String = std::iter::once("t,f\n".to_string())
        .chain(t.iter().zip(f).map(|(t, f)| format!("{t},{f}\n")))
        .collect();
    let swapped: String = std::iter::once("# measured\nf,unused,t\n\n".to_string())
        .chain(t.iter().zip(f).map(|(t, f)| format!("{f},9,{t}\n")))
        .collect();
    let p = temp_file("force-plain", &plain);
    let q = temp_file("force-swapped", &swapped);
    let run = |path: &str| ok(&args("response", &["--force-csv", path, "--t", "0.5,1.7"]));
    let want = run(p.to_str().expect("utf-8"));
    assert_eq!(run(q.to_str().expect("utf-8")), want);
    let r = fracosc_stdin(
        &args("response", &["--force-csv", "-", "--t", "0.5,1.7"]),
        &swapped,
    );
    assert_eq!(
        (r.code, r.stdout.as_str()),
        (0, want.as_str()),
        "{}",
        r.stderr
    );
    bad(
        &args("response", &["--force-csv", "-", "--t-file", "-"]),
        &["--force-csv", "--t-file", "standard input"],
    );
    let broken = temp_file("force-bad", "# c\nt,f\n0,1\n1,x\n");
    bad(
        &args(
            "response",
            &["--force-csv", broken.to_str().expect("utf-8"), "--t", "1"],
        ),
        &["--force-csv", "line 4", "'x'"],
    );
}

#[test]
fn messages_name_the_flag() {
    bad(
        &[
            "response",
            "--m",
            "1",
            "--c",
            "1",
            "--k",
            "0",
            "--alpha",
            "1.5",
            "--method",
            "closed-form",
            "--force-harmonic",
            "sin,1",
            "--t",
            "1",
        ],
        &["closed-form", "k = 0", "quadrature"],
    );
    bad(
        &args(
            "response",
            &["--force-harmonic", "sin,1e15", "--t-range", "0:100:3"],
        ),
        &["--t-range", "2^52"],
    );
    bad(
        &args(
            "response",
            &["--force-harmonic", "sin,1e15", "--t", "0,100"],
        ),
        &["--t:", "2^52"],
    );
}

/// The oscillators without a complex zero pair answer: the overdamped classical one against
/// its textbook solution, the free mass exactly, `k = 0` with `α > 1` in f64 and rug alike.
#[test]
fn every_accepted_oscillator_responds() {
    // m = 1, c = 3, k = 1, α = 1, f = sin t, Caputo y(0) = 1, ẏ(0) = 1/2
    let out = ok(&[
        "response",
        "--m",
        "1",
        "--c",
        "3",
        "--k",
        "1",
        "--alpha",
        "1",
        "--force",
        "sin(t)",
        "--t",
        "1,5",
        "--y0",
        "1",
        "--y1",
        "0.5",
        "--derivative",
        "caputo",
    ]);
    // y_p = a sin t + b cos t: (k − m)a − 3b = 1, 3a + (k − m)b = 0
    let (a, b) = (0.0, -1.0 / 3.0);
    let mu = 1.25f64.sqrt();
    let (r1, r2) = (-1.5 - mu, -1.5 + mu);
    let (c0, c1) = (1.0 - b, 0.5 - a);
    let big = (c1 - r2 * c0) / (r1 - r2);
    for (cell, t) in column(&out, 1).iter().zip([1.0f64, 5.0]) {
        let want = a * t.sin() + b * t.cos() + big * (r1 * t).exp() + (c0 - big) * (r2 * t).exp();
        let got: f64 = cell.parse().expect("number");
        assert!((got - want).abs() < 1e-14, "t={t}: {got} vs {want}");
    }
    // free mass: y = y0 + y1 t + t²/2 for f = 1
    let out = ok(&[
        "response", "--m", "1", "--c", "0", "--k", "0", "--alpha", "0.5", "--force", "1", "--t",
        "2", "--y0", "1", "--y1", "0.5",
    ]);
    let got: f64 = column(&out, 1)[0].parse().expect("number");
    assert!((got - 4.0).abs() < 1e-14, "{got}");
    // k = 0, α = 3/2: quadrature in f64 against the rug series at 25 digits
    let base = [
        "response",
        "--m",
        "1",
        "--c",
        "1",
        "--k",
        "0",
        "--alpha",
        "1.5",
        "--force-harmonic",
        "sin,1",
        "--t",
        "1",
        "--y0",
        "1",
    ];
    let f = ok(&base);
    let mut long = base.to_vec();
    long.extend(["--digits", "25"]);
    let r = ok(&long);
    let (x, y): (f64, f64) = (
        column(&f, 1)[0].parse().expect("number"),
        column(&r, 1)[0].parse().expect("number"),
    );
    assert!((x - y).abs() < 1e-14 * y.abs(), "{x} vs {y}");
}
