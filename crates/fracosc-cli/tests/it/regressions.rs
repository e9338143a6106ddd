//! Regression tests of the command line for the wrong results, crashes and wrong exit codes
//! found on main: one number grammar everywhere, no NaN/inf with exit 0, quiet closed
//! pipes, exit 2 for knowably unsupported requests and for every limit.

use crate::support::{bad, fracosc, ok};
use std::process::{Command, Stdio};

const OSC: [&str; 9] = [
    "response", "--m", "1", "--c", "20", "--k", "400", "--alpha", "pi/4",
];

fn response(rest: &[&str]) -> Vec<String> {
    OSC.iter().chain(rest).map(|s| s.to_string()).collect()
}

fn run(args: &[String]) -> crate::support::Run {
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    fracosc(&a)
}

fn out(args: &[String]) -> String {
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    ok(&a)
}

fn refused(args: &[String], needles: &[&str]) {
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    bad(&a, needles);
}

/// The CSV body of a response (the `y` and `ydot` columns) for a force formula.
fn y_of(force: &str, t: &str) -> String {
    out(&response(&["--force", force, "--t", t]))
}

// ---- one grammar ---------------------------------------------------------------------

#[test]
fn unary_minus_binds_looser_than_power_in_formulas() {
    // exp(-t^2) is the Gaussian pulse exp(-(t^2)), not exp((-t)^2) = exp(t^2).
    let gauss = y_of("exp(-t^2)", "0.5,1,2");
    assert_eq!(gauss, y_of("exp(-(t^2))", "0.5,1,2"));
    assert_eq!(gauss, y_of("exp(-(t*t))", "0.5,1,2"));
    assert_ne!(gauss, y_of("exp((-t)^2)", "0.5,1,2"));
    assert_eq!(y_of("-sin(t)^2", "1"), y_of("-(sin(t)*sin(t))", "1"));
    assert_eq!(y_of("2+-t^2", "1"), y_of("2-t*t", "1"));
    assert_eq!(y_of("2^-t", "1"), y_of("2^(-t)", "1"));
}

#[test]
fn numeric_flags_use_the_same_grammar() {
    let base = out(&response(&["--y0", "-4", "--t", "1"]));
    assert_eq!(base, out(&response(&["--y0", "-2^2", "--t", "1"])));
    assert_eq!(base, out(&response(&["--y0=-(2^2)", "--t", "1"])));
    let h = out(&response(&["--force-harmonic", "sin,0.5", "--t", "1"]));
    assert_eq!(
        h,
        out(&response(&["--force-harmonic", "sin,2^-1", "--t", "1"]))
    );
    let e = out(&response(&["--force-exp", "e,-6,0", "--t", "1"]));
    assert_eq!(e, out(&response(&["--force-exp", "e,-2*3,0", "--t", "1"])));
    assert_eq!(e, out(&response(&["--force-exp", "e,-6e0,0", "--t", "1"])));
}

#[test]
fn exponent_literals_in_formulas() {
    assert_eq!(y_of("1e3*t", "1"), y_of("1000*t", "1"));
    assert_eq!(y_of("2.5E-4*t", "1"), y_of("0.00025*t", "1"));
}

#[test]
fn paper_forces_parse_as_written() {
    for f in [
        "exp(-6*t)",
        "10^(-t)*ln(t^2+3)*sin(4*pi*t)^6",
        "2^(-t)*ln(t^2+7/10)*sin(10*pi*t)^9",
    ] {
        let text = y_of(f, "0.5,1");
        assert_eq!(text.lines().count(), 3, "{f}: {text}");
    }
}

#[test]
fn formula_mistakes_are_said_in_words() {
    refused(
        &response(&["--force", "sin(2t)", "--t", "1"]),
        &["--force", "missing `*` between `2` and `t`"],
    );
    refused(
        &response(&["--force", "exp(-6*t", "--t", "1"]),
        &["--force", "unbalanced parenthesis at position 4"],
    );
    refused(
        &response(&["--force", "exp(-6*x)", "--t", "1"]),
        &["--force", "unknown name 'x'"],
    );
    // Internal parser text never leaks.
    let r = run(&response(&["--force", "sin(2t)", "--t", "1"]));
    assert!(
        !r.stderr.contains("ops") && !r.stderr.contains("node"),
        "{}",
        r.stderr
    );
}

// ---- hostile input -------------------------------------------------------------------

#[test]
fn hostile_flag_values_are_refused_with_exit_2() {
    let dashes = format!("{}1", "-".repeat(100_000));
    refused(
        &response(&[&format!("--force-exp=2,{dashes},0"), "--t", "1"]),
        &["--force-exp", "at most 10000"],
    );
    refused(
        &response(&[&format!("--force-harmonic=sin,{dashes}"), "--t", "1"]),
        &["--force-harmonic", "at most 10000"],
    );
    let deep_dashes = format!("{}1", "-".repeat(5_000));
    refused(
        &response(&[&format!("--force-exp=2,{deep_dashes},0"), "--t", "1"]),
        &["--force-exp", "deeper than 200"],
    );
    // (one argument may hold at most 128 KiB)
    let parens = format!("{}1{}", "(".repeat(60_000), ")".repeat(60_000));
    refused(
        &response(&["--y0", &parens, "--t", "1"]),
        &["--y0", "at most 10000"],
    );
    let deep_parens = format!("{}1{}", "(".repeat(3_000), ")".repeat(3_000));
    refused(
        &response(&["--y1", &deep_parens, "--t", "1"]),
        &["--y1", "deeper than 200"],
    );
    let sins = format!("{}t{}", "sin(".repeat(25_000), ")".repeat(25_000));
    refused(
        &response(&["--force", &sins, "--t", "1"]),
        &["--force", "at most 10000"],
    );
    let sum = format!("{}t", "t+".repeat(60_000));
    refused(
        &response(&["--force", &sum, "--t", "1"]),
        &["--force", "at most 10000"],
    );
    let z = format!("--z={dashes}");
    bad(
        &["ml", "--alpha", "1", "--beta", "1", &z],
        &["--z", "at most 10000"],
    );
    let t = format!("--t=1,{deep_parens}");
    bad(
        &[
            "green", "--m", "1", "--c", "1", "--k", "1", "--alpha", "0.5", &t,
        ],
        &["--t", "deeper than 200"],
    );
    // The message quotes a long value by its start only.
    let r = run(&response(&[
        &format!("--force-exp=2,{dashes},0"),
        "--t",
        "1",
    ]));
    assert!(r.stderr.len() < 400, "{} bytes", r.stderr.len());
}

#[test]
fn the_deepest_accepted_values_work() {
    let y1 = format!("{}1{}", "(".repeat(200), ")".repeat(200));
    let a = out(&response(&["--y1", &y1, "--t", "1"]));
    assert_eq!(a, out(&response(&["--y1", "1", "--t", "1"])));
    let y0 = format!("{}1", "-".repeat(200));
    assert_eq!(
        out(&response(&["--y0", &y0, "--t", "1"])),
        out(&response(&["--y0", "1", "--t", "1"]))
    );
}

// ---- the output contract -------------------------------------------------------------

/// Every cell of a CSV output is a finite decimal (the CLI's one output check).
fn all_cells_finite(csv: &str) -> bool {
    csv.lines().skip(1).flat_map(|l| l.split(',')).all(|c| {
        let x: Result<f64, _> = c.parse();
        !c.is_empty() && x.is_ok_and(f64::is_finite) && !c.to_ascii_lowercase().contains("inf")
    })
}

#[test]
fn overflow_in_f64_is_exit_1_with_a_message_naming_digits() {
    let args = [
        "response",
        "--m",
        "1",
        "--c",
        "0.5",
        "--k",
        "1",
        "--alpha",
        "0.5",
        "--force-exp",
        "e,1,0",
        "--t",
        "700,720",
    ];
    for format in ["csv", "json"] {
        let mut a = args.to_vec();
        a.extend(["--format", format]);
        let r = fracosc(&a);
        assert_eq!(r.code, 1, "{format}: {}", r.stderr);
        assert!(r.stdout.is_empty(), "{format}: {}", r.stdout);
        assert_eq!(r.stderr.lines().count(), 1);
        for needle in ["f64 range", "--digits", "t = 720"] {
            assert!(r.stderr.contains(needle), "{}", r.stderr);
        }
    }
}

#[test]
fn representable_large_values_are_printed() {
    // y(710) ≈ e^710 / P(1) ≈ 8.9e307 is representable although e^710 is not.
    let r = fracosc(&[
        "response",
        "--m",
        "1",
        "--c",
        "0.5",
        "--k",
        "1",
        "--alpha",
        "0.5",
        "--force-exp",
        "e,1,0",
        "--t",
        "700,710",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let last = r.stdout.lines().last().unwrap_or_default().to_string();
    let y: f64 = last
        .split(',')
        .nth(1)
        .unwrap_or_default()
        .parse()
        .unwrap_or(f64::NAN);
    assert!(y.is_finite() && y > 8.9e307 && y < 9.0e307, "{last}");
}

#[test]
fn no_command_prints_nan_or_inf_with_exit_0() {
    let cases: &[&[&str]] = &[
        &["ml", "--alpha", "1e-300", "--beta", "1", "--z", "0.5"],
        &["ml", "--alpha", "1", "--beta", "-1e300", "--z", "0.5"],
        &["ml", "--alpha", "1e-4", "--beta", "1", "--z", "0.5"],
        &[
            "response",
            "--m",
            "1",
            "--c",
            "20",
            "--k",
            "400",
            "--alpha",
            "pi/4",
            "--force-harmonic",
            "sin,3",
            "--t",
            "1e308",
        ],
        &[
            "response",
            "--m",
            "1",
            "--c",
            "0.5",
            "--k",
            "1",
            "--alpha",
            "0.5",
            "--force-exp",
            "e,1,0",
            "--t",
            "700,710",
        ],
        &[
            "response", "--m", "1", "--c", "0.5", "--k", "1", "--alpha", "0.5", "--force",
            "exp(t)", "--t", "700,710",
        ],
        &[
            "green", "--m", "1", "--c", "1", "--k", "1", "--alpha", "0.5", "--t", "1e308",
        ],
    ];
    for args in cases {
        let r = fracosc(args);
        if r.code == 0 {
            assert!(all_cells_finite(&r.stdout), "{args:?} printed {}", r.stdout);
        } else {
            assert!(r.code == 1 || r.code == 2, "{args:?}: exit {}", r.code);
            assert!(r.stdout.is_empty(), "{args:?}: {}", r.stdout);
            assert_eq!(r.stderr.lines().count(), 1, "{args:?}: {}", r.stderr);
        }
    }
    // And ordinary outputs pass the same check.
    for args in [
        &["ml", "--alpha", "0.5", "--beta", "1", "--z", "-3,2i,1-1i"][..],
        &[
            "green", "--m", "1", "--c", "20", "--k", "400", "--alpha", "pi/4", "--t", "0,1,2",
        ],
        &["coiflet", "--n", "6"],
        &["coiflet", "--n", "2", "--tabulate", "phi", "--level", "4"],
    ] {
        assert!(all_cells_finite(&ok(args)), "{args:?}");
    }
}

// ---- closed pipes ----------------------------------------------------------------------

/// Runs with stdout a pipe whose reader is closed at once; returns (exit code, stderr).
fn into_closed_pipe(args: &[&str]) -> (i32, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_fracosc"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("runs");
    drop(child.stdout.take());
    let out = child.wait_with_output().expect("ends");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn help_version_and_data_into_a_closed_pipe_end_quietly() {
    for args in [
        &["help", "response"][..],
        &["response", "--help"],
        &["--help"],
        &["--version"],
        &["coiflet", "--n", "6", "--tabulate", "phi", "--level", "14"],
    ] {
        let (code, stderr) = into_closed_pipe(args);
        assert_eq!(code, 0, "{args:?}: {stderr}");
        assert!(stderr.is_empty(), "{args:?}: {stderr}");
    }
}

#[test]
fn help_through_head_exits_0() {
    // `set -o pipefail`: the pipeline fails if fracosc does.
    let r = Command::new("bash")
        .arg("-c")
        .arg(format!(
            "set -o pipefail; '{}' help response | head -1 >/dev/null",
            env!("CARGO_BIN_EXE_fracosc")
        ))
        .output()
        .expect("bash runs");
    assert!(r.status.success(), "{:?}", r.status);
    assert!(String::from_utf8_lossy(&r.stderr).is_empty());
}

// ---- exit 2 for unsupported requests and limits ------------------------------------------

#[test]
fn digits_above_15_for_formula_and_sampled_forces_is_bad_input() {
    refused(
        &response(&["--force", "exp(-6*t)", "--digits", "16", "--t", "1"]),
        &["--digits 16", "closed-form forces only"],
    );
    let dir = std::env::temp_dir().join(format!("fracosc-digits-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("f.csv");
    std::fs::write(&path, "t,f\n0,1\n1,2\n2,3\n").expect("write");
    let p = path.to_str().expect("utf8");
    refused(
        &response(&["--force-csv", p, "--digits", "20", "--t", "1"]),
        &["--digits 20", "closed-form forces only"],
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn force_csv_is_read_within_limits() {
    refused(
        &response(&["--force-csv", "/dev/zero", "--t", "1"]),
        &["--force-csv", "longer than 1024 bytes"],
    );
    let dir = std::env::temp_dir().join(format!("fracosc-limits-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    // A sparse file of 65 MiB: refused by its size before it is read.
    let big = dir.join("big.csv");
    std::fs::File::create(&big)
        .and_then(|f| f.set_len(65 << 20))
        .expect("sparse file");
    refused(
        &response(&["--force-csv", big.to_str().expect("utf8"), "--t", "1"]),
        &["--force-csv", "at most 67108864"],
    );
    let long = dir.join("long.csv");
    std::fs::write(&long, format!("t,f\n0,{}\n", "1".repeat(2000))).expect("write");
    refused(
        &response(&["--force-csv", long.to_str().expect("utf8"), "--t", "1"]),
        &["--force-csv", "line 2 is longer than 1024 bytes"],
    );
    let rows = dir.join("rows.csv");
    let mut text = String::from("t,f\n");
    for i in 0..1_000_001 {
        text.push_str(&format!("{i},0\n"));
    }
    std::fs::write(&rows, text).expect("write");
    refused(
        &response(&["--force-csv", rows.to_str().expect("utf8"), "--t", "1"]),
        &["--force-csv", "more than 1000000 rows"],
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn coiflet_levels_beyond_the_table_limit_are_refused() {
    bad(
        &["coiflet", "--n", "6", "--tabulate", "phi", "--level", "20"],
        &["--level", "--level 14 or less"],
    );
    bad(
        &["coiflet", "--n", "6", "--tabulate", "phi", "--level", "15"],
        &["--level", "300000"],
    );
    bad(
        &[
            "coiflet",
            "--n",
            "6",
            "--tabulate",
            "phi",
            "--level",
            "13",
            "--digits",
            "20",
        ],
        &["--level", "--level 12 or less"],
    );
    // The largest level for N = 2 (5 · 2^15 + 1 points) is printed.
    let table = ok(&[
        "coiflet",
        "--n",
        "2",
        "--tabulate",
        "phi-integral",
        "--level",
        "15",
    ]);
    assert_eq!(table.lines().count(), 5 * (1 << 15) + 2);
}

#[test]
fn steps_and_digits_caps_are_bad_input() {
    for steps in ["100000000", "1000001"] {
        refused(
            &response(&[
                "--force",
                "exp(-6*t)",
                "--method",
                "convolution",
                "--steps",
                steps,
                "--t",
                "1",
            ]),
            &["--steps", "at most 1000000"],
        );
    }
    bad(
        &[
            "ml", "--alpha", "1", "--beta", "1", "--digits", "1001", "--z", "1",
        ],
        &["--digits"],
    );
    bad(
        &[
            "green", "--m", "1", "--c", "1", "--k", "1", "--alpha", "0.5", "--digits", "5000",
            "--t", "1",
        ],
        &["--digits"],
    );
    refused(
        &response(&["--force-exp", "e,-6,0", "--digits", "20000", "--t", "1"]),
        &["--digits"],
    );
    bad(
        &["coiflet", "--n", "2", "--digits", "100000"],
        &["--digits"],
    );
}

#[test]
fn no_negative_zero_is_printed() {
    // E_{4.3,0.7} on the negative real axis: the imaginary part is a signed zero
    let r = fracosc(&["ml", "--alpha", "4.3", "--beta", "0.7", "--z=-20.03"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(!r.stdout.contains("-0e0"), "{}", r.stdout);
    assert!(r.stdout.contains(",0e0"), "{}", r.stdout);
}

#[test]
fn ml_beyond_the_f64_domain_uses_the_verified_rug_path() {
    // β = 160 is outside the f64 algorithms' domain (|β| ≤ 150): the value comes from the
    // arbitrary-precision path and must equal its 20-digit value rounded to f64
    let f64_run = fracosc(&["ml", "--alpha", "0.5", "--beta", "160", "--z", "1"]);
    assert_eq!(f64_run.code, 0, "{}", f64_run.stderr);
    let mp_run = fracosc(&[
        "ml", "--alpha", "0.5", "--beta", "160", "--z", "1", "--digits", "20",
    ]);
    assert_eq!(mp_run.code, 0, "{}", mp_run.stderr);
    let re = |out: &str, col: usize| -> f64 {
        let row = out.lines().nth(1).unwrap_or_default().to_string();
        row.split(',')
            .nth(col)
            .unwrap_or_default()
            .parse()
            .unwrap_or(f64::NAN)
    };
    let (a, b) = (re(&f64_run.stdout, 2), re(&mp_run.stdout, 2));
    assert!(a > 0.0 && a == b, "{a:e} vs {b:e}");
    // a parameter the rug path cannot reach either stays a bad-input refusal naming it
    let r = fracosc(&["ml", "--alpha", "0.5", "--beta=-1e300", "--z", "1"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("beta = -1e300"), "{}", r.stderr);
    // a verified value beyond the f64 range is a computation failure that names --digits
    let r = fracosc(&["ml", "--alpha", "0.5", "--beta=-200", "--z", "1"]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(r.stderr.contains("--digits"), "{}", r.stderr);
}

#[test]
fn no_arguments_prints_the_help_and_exits_2() {
    let r = fracosc(&[]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stdout.is_empty(), "{}", r.stdout);
    assert!(r.stderr.lines().count() > 5, "{}", r.stderr);
    for cmd in ["ml", "green", "response", "coiflet", "figure"] {
        assert!(r.stderr.contains(cmd), "{}", r.stderr);
    }
}

#[test]
fn a_mistyped_command_keeps_the_suggestion_on_one_line() {
    let r = fracosc(&["respons", "--m", "1"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert_eq!(r.stderr.lines().count(), 1, "{}", r.stderr);
    assert!(r.stderr.contains("'response'"), "{}", r.stderr);
}
