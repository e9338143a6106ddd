//! The peer of `fracosc ml` in whole-process benchmarks: E_{α,β}(z) by the `mittagleffler`
//! crate (Garrappa's optimal parabolic contour) at points read from standard input, one per
//! line (`a`, `a+bi`, `a-bi`), printed as CSV `z_re,z_im,re,im` like `fracosc ml`.
//!
//! `cargo run --example ml_peer -- ALPHA BETA < points.txt`; used by
//! `crates/fracosc-cli/bench/whole_process.sh`.

use mittagleffler::MittagLeffler;
use num_complex::Complex64;
use std::io::{BufRead, BufWriter, Write};

/// `a`, `bi`, `a+bi` or `a-bi` with plain decimal parts.
fn parse(s: &str) -> Option<Complex64> {
    let Some(b) = s.strip_suffix('i') else {
        return s.parse().ok().map(|re| Complex64::new(re, 0.0));
    };
    let bytes = b.as_bytes();
    let Some(pos) = (1..bytes.len())
        .rev()
        .find(|&i| matches!(bytes[i], b'+' | b'-') && !matches!(bytes[i - 1], b'e' | b'E'))
    else {
        return b.parse().ok().map(|im| Complex64::new(0.0, im));
    };
    Some(Complex64::new(
        b[..pos].parse().ok()?,
        b[pos..].parse().ok()?,
    ))
}

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let [alpha, beta] = args[..] else {
        eprintln!("usage: ml_peer ALPHA BETA < points");
        std::process::exit(2);
    };
    let stdin = std::io::stdin().lock();
    let mut out = BufWriter::new(std::io::stdout().lock());
    let _ = writeln!(out, "z_re,z_im,re,im");
    for line in stdin.lines().map_while(Result::ok) {
        let s = line.trim();
        if s.is_empty() || s.starts_with('#') {
            continue;
        }
        let Some(z) = parse(s) else {
            eprintln!("ml_peer: cannot read '{s}'");
            std::process::exit(2);
        };
        let v = z
            .mittag_leffler(alpha, beta)
            .unwrap_or(Complex64::new(f64::NAN, f64::NAN));
        let _ = writeln!(out, "{:e},{:e},{:e},{:e}", z.re, z.im, v.re, v.im);
    }
}
