//! `fracosc plot` and `fracosc figure` end to end: the files written (SVG with sub-pixel
//! coordinates, anti-aliased PNG, PDF, CSV), the CSV reader (header, `#` comments, `-` for
//! standard input, gaps) and every bad input naming its flag.

use crate::support::{bad, fracosc, json, ok};
use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Stdio};

/// A fresh directory for one test.
fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fracosc-plot-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

fn s(p: &std::path::Path) -> &str {
    p.to_str().expect("utf-8 path")
}

/// Width and height from a PNG's IHDR chunk.
fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert!(bytes.starts_with(b"\x89PNG\r\n\x1a\n"), "not a PNG");
    let be = |i: usize| u32::from_be_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]);
    (be(16), be(20))
}

/// The distinct colours of a PNG's pixels.
fn colours(bytes: &[u8]) -> std::collections::HashSet<Vec<u8>> {
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut reader = decoder.read_info().expect("png header");
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).expect("png frame");
    let px = info.color_type.samples();
    buf[..info.buffer_size()]
        .chunks(px)
        .map(<[u8]>::to_vec)
        .collect()
}

/// The integer drawing units of every polyline of an SVG.
fn svg_coordinates(svg: &str) -> Vec<i64> {
    let mut out = Vec::new();
    for chunk in svg.split("points=\"").skip(1) {
        let pts = chunk.split('"').next().unwrap_or("");
        for pair in pts.split_whitespace() {
            for v in pair.split(',') {
                out.push(v.parse::<i64>().expect("integer drawing units"));
            }
        }
    }
    out
}

fn run_stdin(args: &[&str], input: &str) -> (i32, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_fracosc"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    child
        .stdin
        .take()
        .expect("stdin")
        .write_all(input.as_bytes())
        .expect("write stdin");
    let out = child.wait_with_output().expect("wait");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn figure_2_writes_svg_png_pdf_and_csv() {
    let d = dir("fig2");
    let out = json(&["figure", "2", "--out", s(&d)]);
    let files: Vec<&str> = out["files"]
        .as_array()
        .expect("files")
        .iter()
        .map(|f| f.as_str().expect("path"))
        .collect();
    assert_eq!(files.len(), 4);
    for ext in ["svg", "png", "pdf", "csv"] {
        assert!(
            files.iter().any(|f| f.ends_with(&format!("fig2.{ext}"))),
            "{files:?}"
        );
    }
    let csv = std::fs::read_to_string(d.join("fig2.csv")).expect("csv");
    let header = csv.lines().next().expect("header");
    assert_eq!(
        header,
        "t,y_closed_form,y_wavelet_j4,y_wavelet_j6,abs_error_wavelet_j4,abs_error_wavelet_j6"
    );
    assert_eq!(csv.lines().count(), 202);
    // the error at t = 0 is an exact zero, not a floor of 1e-20
    let first: Vec<&str> = csv.lines().nth(1).expect("row").split(',').collect();
    assert_eq!(first[4..], ["0e0", "0e0"]);
    let svg = std::fs::read_to_string(d.join("fig2.svg")).expect("svg");
    // drawn at 10 times its size: width/height in pixels, the viewBox in tenths of a pixel
    assert!(
        svg.starts_with("<svg width=\"1520\" height=\""),
        "{:.80}",
        svg
    );
    assert!(svg.contains("viewBox=\"0 0 15200 "), "{:.120}", svg);
    // the title carries the parameters
    assert!(svg.contains("400 y = exp(−6 t), α = π/4"));
    let coords = svg_coordinates(&svg);
    assert!(coords.len() > 2000);
    // sub-pixel positions are used: many coordinates are not multiples of 10 units (1 px)
    let fractional = coords.iter().filter(|v| *v % 10 != 0).count();
    assert!(
        fractional * 2 > coords.len(),
        "{fractional} of {}",
        coords.len()
    );
    let png = std::fs::read(d.join("fig2.png")).expect("png");
    let (w, h) = png_size(&png);
    assert_eq!(w, 3040);
    assert!(h > 1200 && h < 1400, "{h}");
    // anti-aliased: edges blend into the background, so there are far more colours than the
    // palette's 8 and the grid's greys (an aliased rendering has a few dozen)
    let n = colours(&png).len();
    assert!(n > 500, "{n} colours");
    let pdf = std::fs::read(d.join("fig2.pdf")).expect("pdf");
    assert!(pdf.starts_with(b"%PDF-"));
    // the same command twice gives the same files
    let d2 = dir("fig2-again");
    ok(&["figure", "2", "--out", s(&d2)]);
    for f in ["fig2.svg", "fig2.png", "fig2.pdf", "fig2.csv"] {
        assert_eq!(
            std::fs::read(d.join(f)).expect("first"),
            std::fs::read(d2.join(f)).expect("second"),
            "{f} differs between two runs"
        );
    }
    let _ = std::fs::remove_dir_all(&d);
    let _ = std::fs::remove_dir_all(&d2);
}

#[test]
fn figure_bad_names_and_the_bagley_torvik_figure() {
    bad(
        &["figure", "5", "--out", "/tmp/fracosc-never"],
        &["'5'", "bagley-torvik"],
    );
    bad(&["figure", "all"], &["--out"]);
    // computed where the solvers accept α = 3/2; until then a clear failure (exit 1)
    let d = dir("bt");
    let r = fracosc(&["figure", "bagley-torvik", "--out", s(&d)]);
    match r.code {
        0 => assert!(d.join("bagley-torvik.png").is_file()),
        1 => {
            assert!(r.stdout.is_empty());
            assert!(
                r.stderr.contains("bagley-torvik") && r.stderr.contains("alpha"),
                "{}",
                r.stderr
            );
        }
        c => panic!("exit {c}: {}", r.stderr),
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn plot_writes_each_format_chosen_by_the_extension() {
    let d = dir("formats");
    let data = d.join("r.csv");
    let csv = ok(&[
        "response",
        "--m",
        "1",
        "--c",
        "20",
        "--k",
        "400",
        "--alpha",
        "pi/4",
        "--force-exp",
        "e,-6,0",
        "--t-range",
        "0:2:101",
    ]);
    std::fs::write(&data, &csv).expect("write csv");
    for (name, magic) in [
        ("p.svg", &b"<svg"[..]),
        ("p.png", &b"\x89PNG"[..]),
        ("p.PDF", &b"%PDF-"[..]),
    ] {
        let out = d.join(name);
        let printed = json(&["plot", s(&data), "--y", "y,ydot", "--out", s(&out)]);
        assert_eq!(printed["files"][0], s(&out));
        let bytes = std::fs::read(&out).expect("written");
        assert!(bytes.starts_with(magic), "{name}");
    }
    let svg = std::fs::read_to_string(d.join("p.svg")).expect("svg");
    // legend entries: the two columns asked for, not the others
    assert!(svg.contains(">\ny\n<") && svg.contains("ydot"));
    assert!(!svg.contains("y_error"));
    // the default title is the file name
    assert!(svg.contains("r.csv"));
    let (w, _) = png_size(&std::fs::read(d.join("p.png")).expect("png"));
    assert_eq!(w, 1520);
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn plot_reads_stdin_comments_and_gaps_with_defaults() {
    let d = dir("stdin");
    let out = d.join("s.svg");
    let input = "# a comment\nt,a,b\n0,1,\n# inside\n1,2,5\n2,3,6\n3,4,7\n";
    let (code, stdout, stderr) = run_stdin(&["plot", "-", "--log-y", "--out", s(&out)], input);
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.contains("s.svg"));
    let svg = std::fs::read_to_string(&out).expect("svg");
    // default --y: every column but t; log axis labels at whole decades
    assert!(
        svg.contains(">\na\n<") && svg.contains(">\nb\n<"),
        "{svg:.400}"
    );
    assert!(svg.contains("1e1") || svg.contains(">\n1\n<"));
    assert!(svg.contains("standard input"));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn plot_log_x_draws_decades_and_skips_nonpositive_abscissae() {
    let d = dir("logx");
    let out = d.join("x.svg");
    // ω from 0 (not drawable on a log axis: a gap) over four decades
    let input = "omega,abs\n0,1\n0.1,1\n1,0.9\n10,0.1\n100,0.01\n1000,0.001\n";
    let (code, _, stderr) = run_stdin(
        &[
            "plot",
            "-",
            "--x",
            "omega",
            "--log-x",
            "--log-y",
            "--out",
            s(&out),
        ],
        input,
    );
    assert_eq!(code, 0, "{stderr}");
    let svg = std::fs::read_to_string(&out).expect("svg");
    // x ticks at whole decades 1e-1 … 1e3, as on the log y axis
    for tick in ["1e-1", "1e2", "1e3"] {
        assert!(
            svg.contains(&format!(">\n{tick}\n<")),
            "{tick} missing: {svg:.400}"
        );
    }
    // without --log-x the same data has plain ticks and no decade labels on x
    let lin = d.join("lin.svg");
    let (code, _, stderr) = run_stdin(&["plot", "-", "--x", "omega", "--out", s(&lin)], input);
    assert_eq!(code, 0, "{stderr}");
    let svg = std::fs::read_to_string(&lin).expect("svg");
    assert!(!svg.contains(">\n1e3\n<"));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn plot_bad_inputs_name_their_flag() {
    let d = dir("bad");
    let data = d.join("d.csv");
    std::fs::write(&data, "t,y\n0,1\n0.5,2\n1,oops\n").expect("write");
    let out = d.join("o.png");
    // a non-numeric cell, with its line number and column
    bad(
        &["plot", s(&data), "--out", s(&out)],
        &["FILE", "line 4", "'y'", "'oops'"],
    );
    std::fs::write(&data, "t,y\n0,1\n1,2\n").expect("write");
    bad(
        &["plot", s(&data), "--y", "y,z", "--out", s(&out)],
        &["--y", "'z'", "t, y"],
    );
    bad(
        &["plot", s(&data), "--x", "time", "--out", s(&out)],
        &["--x", "'time'"],
    );
    bad(
        &["plot", s(&data), "--out", s(&d.join("o.gif"))],
        &["--out", ".svg, .png or .pdf"],
    );
    bad(
        &["plot", s(&data), "--out", s(&d.join("o"))],
        &["--out", "extension"],
    );
    bad(
        &["plot", s(&d.join("missing.csv")), "--out", s(&out)],
        &["FILE", "missing.csv", "cannot read"],
    );
    std::fs::write(&data, "1,2\n3,4\n").expect("write");
    bad(&["plot", s(&data), "--out", s(&out)], &["FILE", "header"]);
    std::fs::write(&data, "t,y\n").expect("write");
    bad(
        &["plot", s(&data), "--out", s(&out)],
        &["FILE", "no data rows"],
    );
    std::fs::write(&data, "t\n0\n1\n").expect("write");
    bad(
        &["plot", s(&data), "--out", s(&out)],
        &["--y", "nothing to plot"],
    );
    std::fs::write(&data, "t,y\n0,1\n1,2,3\n").expect("write");
    bad(&["plot", s(&data), "--out", s(&out)], &["FILE", "line 3"]);
    let header: Vec<String> = std::iter::once("t".to_string())
        .chain((1..=33).map(|i| format!("c{i}")))
        .collect();
    let row = vec!["1"; 34].join(",");
    std::fs::write(&data, format!("{}\n{row}\n", header.join(","))).expect("write");
    bad(
        &["plot", s(&data), "--out", s(&out)],
        &["--y", "33 columns", "32"],
    );
    bad(&["plot", "--out", s(&out)], &["FILE"]);
    bad(&["plot", s(&data)], &["--out"]);
    assert!(!out.exists(), "nothing is written on bad input");
    let _ = std::fs::remove_dir_all(&d);
}
