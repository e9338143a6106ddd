//! Inputs at scale and streamed outputs: `--t-file`, `--z-file`, `--column`, `-` for
//! standard input, `--threads`, the progress bar, and a 10⁵-point streamed output against
//! the library's values.

use crate::support::{bad, fracosc, fracosc_stdin, ok, temp_file};

const OSC: [&str; 9] = [
    "green", "--m", "1", "--c", "20", "--k", "400", "--alpha", "pi/4",
];

fn green(rest: &[&str]) -> Vec<String> {
    OSC.iter().chain(rest).map(|s| (*s).to_string()).collect()
}

fn refs(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

const TS: [&str; 6] = ["0", "0.25", "1", "2.5", "1e1", "50"];

#[test]
fn a_time_file_gives_what_the_list_gives() {
    let list = ok(&refs(&green(&["--t", &TS.join(",")])));
    let file = temp_file(
        "t-lines",
        &format!("# times\n\n{}\n  \n# end\n", TS.join("\n")),
    );
    let from_file = ok(&refs(&green(&["--t-file", file.to_str().expect("utf-8")])));
    assert_eq!(from_file, list);
    // CRLF line ends and blanks around values are accepted
    let crlf = temp_file("t-crlf", &TS.map(|t| format!(" {t} \r\n")).concat());
    assert_eq!(
        ok(&refs(&green(&["--t-file", crlf.to_str().expect("utf-8")]))),
        list
    );
    // and so in JSON, and at 30 digits (read exactly from the file's text)
    for extra in [&["--format", "json"][..], &["--digits", "30"][..]] {
        let mut a = green(&["--t", &TS.join(",")]);
        a.extend(extra.iter().map(|s| (*s).to_string()));
        let mut b = green(&["--t-file", file.to_str().expect("utf-8")]);
        b.extend(extra.iter().map(|s| (*s).to_string()));
        assert_eq!(ok(&refs(&b)), ok(&refs(&a)), "{extra:?}");
    }
}

#[test]
fn standard_input_and_a_csv_column() {
    let list = ok(&refs(&green(&["--t", &TS.join(",")])));
    let r = fracosc_stdin(&refs(&green(&["--t-file", "-"])), &TS.join("\n"));
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(r.stdout, list);
    let csv: String = std::iter::once("# a comment\nindex,t,weight\n".to_string())
        .chain(
            TS.iter()
                .enumerate()
                .map(|(i, t)| format!("{i},{t},{}\n", i * 2)),
        )
        .collect();
    let file = temp_file("t-csv", &csv);
    let col = ok(&refs(&green(&[
        "--t-file",
        file.to_str().expect("utf-8"),
        "--column",
        "t",
    ])));
    assert_eq!(col, list);
    let r = fracosc_stdin(&refs(&green(&["--t-file", "-", "--column", "t"])), &csv);
    assert_eq!(
        (r.code, r.stdout.as_str()),
        (0, list.as_str()),
        "{}",
        r.stderr
    );
}

#[test]
fn a_bad_line_is_refused_with_its_number() {
    let file = temp_file("t-bad", "0\n# fine\n1\n\n2x\n3\n");
    bad(
        &refs(&green(&["--t-file", file.to_str().expect("utf-8")])),
        &["--t-file", "line 5", "'2x'"],
    );
    let neg = temp_file("t-neg", "1\n-1\n");
    bad(
        &refs(&green(&["--t-file", neg.to_str().expect("utf-8")])),
        &["--t-file", "line 2", ">= 0"],
    );
    let r = fracosc_stdin(&refs(&green(&["--t-file", "-"])), "1\n2\nnan\n");
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stdout.is_empty());
    assert!(
        r.stderr.contains("standard input") && r.stderr.contains("line 3"),
        "{}",
        r.stderr
    );
    let csv = temp_file("t-csv-bad", "t,f\n0,1\n1,2,3\n");
    bad(
        &refs(&green(&[
            "--t-file",
            csv.to_str().expect("utf-8"),
            "--column",
            "t",
        ])),
        &["--t-file", "line 3"],
    );
    bad(
        &refs(&green(&[
            "--t-file",
            csv.to_str().expect("utf-8"),
            "--column",
            "time",
        ])),
        &["--column time", "columns: t, f"],
    );
    bad(
        &refs(&green(&["--t", "1", "--column", "t"])),
        &["--column", "--t-file"],
    );
    let empty = temp_file("t-empty", "# nothing\n\n");
    bad(
        &refs(&green(&["--t-file", empty.to_str().expect("utf-8")])),
        &["--t-file", "no values"],
    );
    bad(
        &refs(&green(&["--t-file", "/nonexistent/times.txt"])),
        &["--t-file", "cannot read"],
    );
    bad(
        &refs(&green(&["--t-file", "/dev/zero"])),
        &["--t-file", "line 1 is longer"],
    );
    bad(
        &refs(&green(&["--t-file", "-", "--t", "1"])),
        &["--t-file", "cannot be used"],
    );
}

#[test]
fn points_for_ml_from_a_file_and_stdin() {
    let zs = ["-3", "-3+4i", "2i", "1.5", "1e-3-1e-3i", "pi/4+pi/4*i"];
    let base = ["ml", "--alpha", "0.5", "--beta", "1"];
    for digits in ["15", "30"] {
        let mut a: Vec<&str> = base.to_vec();
        let list = format!("--z={}", zs.join(","));
        a.extend([list.as_str(), "--digits", digits]);
        let want = ok(&a);
        let file = temp_file(&format!("z-{digits}"), &format!("# z\n{}\n", zs.join("\n")));
        let mut b: Vec<&str> = base.to_vec();
        b.extend([
            "--z-file",
            file.to_str().expect("utf-8"),
            "--digits",
            digits,
        ]);
        assert_eq!(ok(&b), want, "digits {digits}");
        let mut c: Vec<&str> = base.to_vec();
        c.extend(["--z-file", "-", "--digits", digits]);
        let r = fracosc_stdin(&c, &zs.join("\n"));
        assert_eq!(
            (r.code, r.stdout.as_str()),
            (0, want.as_str()),
            "{}",
            r.stderr
        );
    }
    let csv = temp_file("z-csv", "name,z\na,-3\nb,-3+4i\n");
    let mut a: Vec<&str> = base.to_vec();
    a.extend(["--z-file", csv.to_str().expect("utf-8"), "--column", "z"]);
    let mut b: Vec<&str> = base.to_vec();
    b.push("--z=-3,-3+4i");
    assert_eq!(ok(&a), ok(&b));
    let badf = temp_file("z-bad", "1\n2+\n");
    let mut c: Vec<&str> = base.to_vec();
    c.extend(["--z-file", badf.to_str().expect("utf-8")]);
    bad(&c, &["--z-file", "line 2", "'2+'"]);
    let mut d: Vec<&str> = base.to_vec();
    d.extend(["--z", "1", "--column", "z"]);
    bad(&d, &["--column", "--z-file"]);
}

#[test]
fn the_thread_count_does_not_change_a_byte() {
    let cases: Vec<Vec<String>> = vec![
        green(&["--t-range", "0:50:20000"]),
        green(&["--t-range", "0:50:9000", "--deriv", "2", "--format", "json"]),
        green(&["--t-range", "0:5:40", "--digits", "25"]),
        ["ml", "--alpha", "0.9", "--beta", "1", "--z-file", "-"]
            .map(String::from)
            .to_vec(),
        [
            "response",
            "--m",
            "1",
            "--c",
            "20",
            "--k",
            "400",
            "--alpha",
            "pi/4",
            "--force",
            "exp(-6*t)",
            "--t-range",
            "0:2:30",
        ]
        .map(String::from)
        .to_vec(),
    ];
    // 5,000 points: negative real axis and complex |z| ≤ 1000 in the left half-plane
    let zs: String = (0..5000)
        .map(|i| {
            let x = f64::from(i);
            let (r, th) = (x / 5.0, std::f64::consts::PI * (0.55 + 0.9 * x / 5000.0));
            if i % 2 == 0 {
                format!("{}\n", -r)
            } else {
                format!("{}{:+}i\n", r * th.cos(), r * th.sin())
            }
        })
        .collect();
    for case in &cases {
        let outs: Vec<String> = ["1", "2"]
            .iter()
            .map(|n| {
                let mut a = case.clone();
                a.extend(["--threads".to_string(), (*n).to_string()]);
                let r = fracosc_stdin(&refs(&a), &zs);
                assert_eq!(r.code, 0, "{a:?}: {}", r.stderr);
                r.stdout
            })
            .collect();
        assert!(outs[0].len() > 200, "{case:?}: {}", outs[0]);
        assert!(outs[0] == outs[1], "{case:?}: --threads 1 and 2 differ");
    }
}

#[test]
fn bad_thread_counts() {
    for n in ["0", "x", "-1", "1.5", "100000"] {
        let mut a = green(&["--t", "1"]);
        a.push(format!("--threads={n}"));
        bad(&refs(&a), &["--threads"]);
    }
}

#[test]
fn no_progress_bar_when_stderr_is_not_a_terminal() {
    // 10⁵ points is work for a progress bar on a terminal; stderr here is a pipe
    let r = fracosc(&refs(&green(&["--t-range", "0:50:100000"])));
    assert_eq!(r.code, 0);
    assert!(r.stderr.is_empty(), "stderr: {}", r.stderr);
    assert!(!r.stdout.contains('\u{1b}'), "escape codes in the output");
    assert_eq!(r.stdout.lines().count(), 100_001);
}

#[test]
fn a_progress_bar_on_a_terminal_only_on_stderr() {
    // `script` gives the command a terminal; stdout goes to a file, so what the terminal
    // shows is stderr only
    let out = temp_file("progress-out", "");
    let cmd = format!(
        "{} {} --t-range 0:50:400000 > {}",
        env!("CARGO_BIN_EXE_fracosc"),
        OSC.join(" ").replace("pi/4", "0.785"),
        out.display()
    );
    let r = std::process::Command::new("script")
        .args(["-qec", &cmd, "/dev/null"])
        .stdin(std::process::Stdio::null())
        .output()
        .expect("script (util-linux) runs");
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let tty = String::from_utf8_lossy(&r.stdout);
    assert!(
        tty.contains("points"),
        "no progress bar on the terminal: {tty:?}"
    );
    let data = std::fs::read_to_string(&out).expect("output file");
    assert_eq!(data.lines().count(), 400_001);
    assert!(!data.contains("points") && !data.contains('\u{1b}'));
}

#[test]
fn a_streamed_output_of_120000_points_equals_the_library() {
    use fracosc::{Kernel, Oscillator, Parallelism};
    let n = 120_000;
    let osc = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4).expect("osc");
    let ts: Vec<f64> = (0..n)
        .map(|i| {
            if i + 1 == n {
                50.0
            } else {
                50.0 * (i as f64) / ((n - 1) as f64)
            }
        })
        .collect();
    let want = fracosc::green(&osc, Kernel::G, &ts, Parallelism::Sequential).expect("values");
    let text = |x: f64| {
        if x == 0.0 {
            "0e0".to_string()
        } else {
            format!("{x:e}")
        }
    };
    // more than the output held before streaming starts (4 MiB)
    let out = ok(&refs(&green(&["--t-range", &format!("0:50:{n}")])));
    assert!(out.len() > 4 << 20, "{} bytes", out.len());
    let mut lines = out.lines();
    assert_eq!(lines.next(), Some("t,value"));
    let mut count = 0;
    for ((line, &t), &g) in lines.zip(&ts).zip(&want) {
        assert_eq!(line, format!("{},{}", text(t), text(g)));
        count += 1;
    }
    assert_eq!(count, n);
    // the JSON has the same values, as the contract's keys
    let js: serde_json::Value = serde_json::from_str(&ok(&refs(&green(&[
        "--t-range",
        &format!("0:50:{n}"),
        "--format",
        "json",
    ]))))
    .expect("json");
    let vals = js["values"].as_array().expect("values");
    assert_eq!(vals.len(), n);
    for (v, &g) in vals.iter().zip(&want) {
        assert_eq!(v.as_str(), Some(text(g).as_str()));
    }
    assert_eq!(js["t"].as_array().map(Vec::len), Some(n));
}

#[test]
fn the_t_range_step_habit() {
    // 0:0.1:100 is 100 points on [0, 0.1]: computed as written, with a note on stderr
    let r = fracosc(&refs(&green(&["--t-range", "0:0.1:100"])));
    assert_eq!(r.code, 0);
    assert_eq!(r.stdout.lines().count(), 101);
    assert!(r.stderr.contains("0:100:1001"), "{}", r.stderr);
    for grid in ["0:10:101", "0:50:100000", "0:2:30", "0:0.5:3"] {
        let r = fracosc(&refs(&green(&["--t-range", grid])));
        assert!(r.stderr.is_empty(), "{grid}: {}", r.stderr);
    }
    bad(
        &refs(&green(&["--t-range", "0:10:100.5"])),
        &["--t-range", "N", "integer"],
    );
}

#[test]
fn a_failure_after_streaming_started_says_the_output_is_incomplete() {
    // 150,000 fine times, then one the arbitrary-precision fallback cannot reach
    let mut text: String = (1..=150_000)
        .map(|i| format!("{}\n", f64::from(i) / 3000.0))
        .collect();
    text.push_str("1e300\n");
    let file = temp_file("t-late-failure", &text);
    let r = fracosc(&refs(&green(&["--t-file", file.to_str().expect("utf-8")])));
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(
        r.stderr.contains("incomplete") && r.stderr.contains("after 147456 rows"),
        "{}",
        r.stderr
    );
    // whole chunks of 4,096 rows before the failing one, and the header
    assert_eq!(r.stdout.lines().count(), 36 * 4096 + 1);
    // a short output is held back: nothing is printed on failure
    let r = fracosc(&refs(&green(&["--t", "1,2,1e300"])));
    assert_eq!(r.code, 1);
    assert!(r.stdout.is_empty() && !r.stderr.contains("incomplete"));
}
