//! `fracosc ml`: the Mittag-Leffler function E_{α,β}(z), its derivatives in z and the
//! three-parameter (Prabhakar) function E^γ_{α,β}(z), in f64 (digits ≤ 15) or arbitrary
//! precision.

use crate::cmd::green::number;
use crate::common::{self, Format, Num, OVERFLOW_HINT, check_digits, fmt_f64, is_finite_decimal};
use crate::error::{CliError, CliResult};
use crate::stream::{Json, Out, Progress, chunks, csv_row, expect_slow, format_rows};
use clap::Args;
use fracosc::Parallelism;
use fracosc::digits::{ComplexReal, MlParams, Number, Real};
use fracosc::special;
use num_complex::Complex64;
use serde_json::json;

/// Flags of `fracosc ml`.
#[derive(Debug, Clone, Args)]
#[command(group(clap::ArgGroup::new("points").required(true).multiple(false)))]
pub struct MlArgs {
    /// α > 0.
    #[arg(long, value_name = "A", allow_hyphen_values = true)]
    alpha: String,
    /// Real β.
    #[arg(long, value_name = "B", allow_hyphen_values = true)]
    beta: String,
    /// γ > 0: the three-parameter (Prabhakar) function.
    #[arg(long, value_name = "G", allow_hyphen_values = true)]
    gamma: Option<String>,
    /// Order J of the derivative in z.
    #[arg(long, value_name = "J", default_value_t = 0)]
    deriv: u32,
    /// Correct significant digits wanted; above 15 the rug path is used.
    #[arg(long, value_name = "D", default_value_t = 15)]
    digits: u32,
    /// Points Z1,Z2,... (complex as `a+bi`, `a-bi`, `bi`).
    #[arg(
        long,
        value_name = "Z1,Z2,...",
        allow_hyphen_values = true,
        group = "points"
    )]
    z: Option<String>,
    /// Points from a file (`-`: standard input), one per line (blank lines and `#` comments
    /// skipped), or the CSV column named by `--column`.
    #[arg(long = "z-file", value_name = "FILE", group = "points")]
    z_file: Option<std::path::PathBuf>,
    /// The CSV column (by its header name) that `--z-file` reads.
    #[arg(long, value_name = "NAME")]
    column: Option<String>,
}

/// Largest derivative order accepted.
pub const MAX_DERIV: u32 = 50;

/// The points, in f64 or exactly (more than 15 digits).
enum Points {
    F64(Vec<Complex64>),
    Exact(Vec<ComplexReal>),
}

impl Points {
    fn len(&self) -> usize {
        match self {
            Points::F64(v) => v.len(),
            Points::Exact(v) => v.len(),
        }
    }

    fn chunk(&self, range: std::ops::Range<usize>) -> Vec<ComplexReal> {
        match self {
            Points::F64(v) => v[range]
                .iter()
                .map(|z| ComplexReal {
                    re: Real::from_f64(z.re),
                    im: Real::from_f64(z.im),
                })
                .collect(),
            Points::Exact(v) => v[range].to_vec(),
        }
    }

    /// The point `i` as printed.
    fn shown(&self, i: usize, digits: u32) -> (String, String) {
        match self {
            Points::F64(v) => (fmt_f64(v[i].re), fmt_f64(v[i].im)),
            Points::Exact(v) => (
                common::fmt_mp(&v[i].re.to_float(), digits),
                common::fmt_mp(&v[i].im.to_float(), digits),
            ),
        }
    }
}

/// `a+bi` or `a-bi` with plain decimal parts, both non-zero, read straight by `str::parse`
/// (the value the grammar gives, without building an expression); `None` for anything else.
fn complex_fast(s: &str) -> Option<Complex64> {
    let b = s.strip_suffix('i')?.as_bytes();
    let pos = (1..b.len())
        .rev()
        .find(|&i| (b[i] == b'+' || b[i] == b'-') && !matches!(b[i - 1], b'e' | b'E'))?;
    let re_s = std::str::from_utf8(&b[..pos]).ok()?;
    let im_s = std::str::from_utf8(&b[pos..]).ok()?;
    if !(is_finite_decimal(re_s) && is_finite_decimal(im_s)) || re_s.len() > 400 {
        return None;
    }
    let (re, im): (f64, f64) = (re_s.parse().ok()?, im_s.parse().ok()?);
    (re.is_finite() && im.is_finite() && re != 0.0 && im != 0.0).then(|| Complex64::new(re, im))
}

/// One point in f64 (the grammar of `fracosc-expr`, plain decimals read directly).
fn z_f64(src: &str) -> Result<Complex64, String> {
    let s = src.trim();
    if let Some(z) = complex_fast(s) {
        return Ok(z);
    }
    fracosc_expr::complex(s).map_err(|e| e.to_string())
}

/// One point exactly at `prec` bits.
fn z_exact(src: &str, prec: u32) -> Result<ComplexReal, String> {
    let z = fracosc_expr::complex_mp(src.trim(), prec).map_err(|e| e.to_string())?;
    let (re, im) = z.into_real_imag();
    Ok(ComplexReal {
        re: Real::new(re.to_f64(), re),
        im: Real::new(im.to_f64(), im),
    })
}

fn read_points(a: &MlArgs, digits: u32) -> CliResult<Points> {
    let prec = common::flag_precision(digits);
    let exact = digits > 15;
    let (mut f, mut x) = (Vec::new(), Vec::new());
    let mut push = |src: &str| -> Result<(), String> {
        if exact {
            x.push(z_exact(src, prec)?);
        } else {
            f.push(z_f64(src)?);
        }
        Ok(())
    };
    if a.column.is_some() && a.z_file.is_none() {
        return Err(CliError::BadInput(
            "--column needs a point file (--z-file FILE)".into(),
        ));
    }
    if let Some(path) = &a.z_file {
        crate::input::read_values("--z-file", path, a.column.as_deref(), |_, v| push(v))?;
    } else {
        for s in a.z.as_deref().unwrap_or_default().split(',') {
            push(s).map_err(|why| CliError::flag("--z", s.trim(), why))?;
        }
    }
    Ok(if exact {
        Points::Exact(x)
    } else {
        Points::F64(f)
    })
}

/// Maps a facade error to the CLI's exit-code classes.
fn map_facade(e: fracosc::Error) -> CliError {
    match e {
        fracosc::Error::Special(e) => map_err(e),
        fracosc::Error::Accuracy(m) => CliError::Compute(format!("{m} (--digits 16 or more)")),
        other => CliError::Compute(other.to_string()),
    }
}

/// Runs the command, streaming its output (returns an empty text).
pub fn run(a: &MlArgs, format: Format) -> CliResult<String> {
    let digits = check_digits(a.digits)?;
    let alpha = Num::new("--alpha", &a.alpha)?;
    let beta = Num::new("--beta", &a.beta)?;
    if alpha.f <= 0.0 {
        return Err(CliError::flag("--alpha", &a.alpha, "alpha must be > 0"));
    }
    let gamma = match &a.gamma {
        Some(g) => {
            let v = Num::new("--gamma", g)?;
            if v.f <= 0.0 {
                return Err(CliError::flag("--gamma", g, "gamma must be > 0"));
            }
            Some(v)
        }
        None => None,
    };
    if a.deriv > MAX_DERIV {
        return Err(CliError::flag(
            "--deriv",
            &a.deriv.to_string(),
            format!("the derivative order must lie in 0..={MAX_DERIV}"),
        ));
    }
    let points = read_points(a, digits)?;
    let params = MlParams {
        alpha: alpha.real(digits)?,
        beta: beta.real(digits)?,
        gamma: gamma.as_ref().map(|g| g.real(digits)).transpose()?,
        deriv: a.deriv,
    };
    let n = points.len();
    let progress = Progress::new(n, expect_slow(n, digits));
    let mut out = Out::new();
    let header = ["z_re", "z_im", "re", "im"];
    let eval = |range: std::ops::Range<usize>| -> CliResult<Vec<(Number, Number)>> {
        let zs = points.chunk(range);
        fracosc::digits::ml_to(&params, &zs, digits, Parallelism::Rayon).map_err(map_facade)
    };
    let rows =
        |range: std::ops::Range<usize>, vs: &[(Number, Number)]| -> CliResult<Vec<Vec<String>>> {
            let start = range.start;
            format_rows(&header, range, OVERFLOW_HINT, |i| {
                let (zr, zi) = points.shown(i, digits);
                let (re, im) = &vs[i - start];
                vec![zr, zi, number(re, digits), number(im, digits)]
            })
        };
    let values = |range: std::ops::Range<usize>| -> CliResult<Vec<Vec<String>>> {
        let vs = eval(range.clone())?;
        rows(range, &vs)
    };
    let r = match format {
        Format::Csv => (|| {
            csv_row(&mut out, &header)?;
            let mut line: Vec<u8> = Vec::with_capacity(128);
            chunks(n, &progress, |range| {
                // f64 points at the default digits: the f64 functions called directly (the
                // calls `ml_to` makes) and each row formatted straight into one buffer (the
                // cells `fmt_f64` gives, without a string per cell); a chunk with any error or
                // non-finite value goes the general way, which reports it
                if let (Points::F64(zs), true) = (&points, digits == fracosc::digits::F64_DIGITS) {
                    if let Some(fs) = direct_f64(&params, &zs[range.clone()]) {
                        for (z, (re, im)) in zs[range].iter().zip(fs) {
                            line.clear();
                            for (k, x) in [z.re, z.im, re, im].into_iter().enumerate() {
                                if k > 0 {
                                    line.push(b',');
                                }
                                push_f64(&mut line, x);
                            }
                            line.push(b'\n');
                            out.put(&line)?;
                            out.row_done();
                        }
                        return Ok(());
                    }
                }
                let vs = eval(range.clone())?;
                for row in rows(range, &vs)? {
                    csv_row(&mut out, &row)?;
                    out.row_done();
                }
                Ok(())
            })
        })(),
        Format::Json => (|| {
            let mut js = Json::begin(&mut out)?;
            js.field("alpha", &alpha.f)?;
            js.field("beta", &beta.f)?;
            js.field("gamma", &gamma.as_ref().map(|g| g.f))?;
            js.field("deriv", &a.deriv)?;
            js.field("digits", &digits)?;
            js.open("z")?;
            for i in 0..n {
                let (re, im) = points.shown(i, digits);
                js.item(&json!({"re": re, "im": im}))?;
            }
            js.close()?;
            js.open("values")?;
            chunks(n, &progress, |range| {
                for row in values(range)? {
                    js.item(&json!({"re": row[2], "im": row[3]}))?;
                    js.out().row_done();
                }
                Ok(())
            })?;
            js.close()?;
            js.end()
        })(),
    };
    drop(progress);
    match r {
        Ok(()) => out.finish().map(|()| String::new()),
        Err(e) => Err(out.fail(e)),
    }
}

/// The f64 values at `zs` by the calls `fracosc::digits::ml_to` makes at 15 digits
/// (`ml_deriv`, or `prabhakar_deriv` with γ), in parallel; `None` when any point fails or is
/// not finite (the general path then reports it, or reaches it by the rug route).
fn direct_f64(p: &MlParams, zs: &[Complex64]) -> Option<Vec<(f64, f64)>> {
    use rayon::prelude::*;
    let (a, b, j) = (p.alpha.to_f64(), p.beta.to_f64(), p.deriv);
    let g = p.gamma.as_ref().map(Real::to_f64);
    let one = |&z: &Complex64| {
        let v = match g {
            None => special::ml_deriv(a, b, j, z),
            Some(g) => special::prabhakar_deriv(a, b, g, j, z),
        }
        .ok()?;
        (v.re.is_finite() && v.im.is_finite()).then_some((v.re, v.im))
    };
    if zs.len() < crate::stream::PARALLEL_FROM {
        // a few thousand points take milliseconds: waking the pool's workers costs more
        // CPU than they save
        return zs.iter().map(one).collect();
    }
    zs.par_iter().with_min_len(16).map(one).collect()
}

/// Appends the cell [`fmt_f64`] gives for a finite `x` (`0e0` for ±0, else the shortest
/// round-trip form with an exponent).
fn push_f64(s: &mut Vec<u8>, x: f64) {
    if x == 0.0 {
        s.extend_from_slice(b"0e0");
    } else {
        crate::common::push_exp(s, x);
    }
}

fn map_err(e: special::Error) -> CliError {
    use special::Error as E;
    match e {
        E::AlphaOutOfRange(_)
        | E::GammaOutOfRange(_)
        | E::NotFinite { .. }
        | E::DigitsOutOfRange { .. }
        | E::PrecisionOutOfRange { .. }
        | E::OutOfDomain { .. } => CliError::BadInput(e.to_string()),
        other => CliError::Compute(other.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_direct_values_are_those_of_ml_to() {
        let zs: Vec<Complex64> = (0..400)
            .map(|k| {
                let r = 1e-4 * f64::from(k * k); // |z| ≤ 16: every value finite
                let th = 0.37 * f64::from(k);
                Complex64::from_polar(r, th)
            })
            .chain([Complex64::new(-7.5, 0.0), Complex64::new(0.0, 0.0)])
            .collect();
        let exact: Vec<ComplexReal> = zs
            .iter()
            .map(|z| ComplexReal {
                re: Real::from_f64(z.re),
                im: Real::from_f64(z.im),
            })
            .collect();
        for (alpha, beta, gamma, deriv) in [
            (0.5, 1.0, None, 0),
            (1.5, 1.0, None, 0),
            (0.9, 2.0, None, 1),
            (0.7, 1.2, Some(1.5), 0),
        ] {
            let p = MlParams {
                alpha: Real::from_f64(alpha),
                beta: Real::from_f64(beta),
                gamma: gamma.map(Real::from_f64),
                deriv,
            };
            let want = fracosc::digits::ml_to(&p, &exact, 15, Parallelism::Sequential)
                .expect("in the f64 domain");
            let got = direct_f64(&p, &zs).expect("every point finite");
            for ((g, w), z) in got.iter().zip(&want).zip(&zs) {
                let (Number::F64(re), Number::F64(im)) = w else {
                    panic!("f64 values at 15 digits");
                };
                assert_eq!(
                    (g.0.to_bits(), g.1.to_bits()),
                    (re.to_bits(), im.to_bits()),
                    "alpha {alpha} z {z}"
                );
            }
        }
        // a value beyond the f64 range: no direct values, the general path reports it
        let p = MlParams {
            alpha: Real::from_f64(0.5),
            beta: Real::from_f64(1.0),
            gamma: None,
            deriv: 0,
        };
        assert!(direct_f64(&p, &[Complex64::new(1.0, 0.0), Complex64::new(1e4, 0.0)]).is_none());
    }

    #[test]
    fn the_direct_cells_are_the_cells_of_fmt_f64() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut s: Vec<u8> = Vec::new();
        for k in 0..20_000 {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let x = match k % 4 {
                0 => f64::from_bits(seed),
                1 => (seed % 2_000_001) as f64 - 1e6,
                2 => (seed as f64 / u64::MAX as f64 - 0.5) * 1e-3,
                _ => [0.0, -0.0, 1.0, -1.0, f64::MIN_POSITIVE, f64::MAX, 5e-324][(k / 4) % 7],
            };
            if !x.is_finite() {
                continue;
            }
            s.clear();
            push_f64(&mut s, x);
            let text = std::str::from_utf8(&s).expect("ASCII");
            assert_eq!(text, fmt_f64(x), "{x:?}");
            assert_eq!(text.parse::<f64>().map(f64::abs), Ok(x.abs()), "{x:?}");
        }
    }

    #[test]
    fn the_fast_complex_reader_gives_the_grammars_value() {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        let mut fast = 0;
        for _ in 0..3000 {
            let part = |r: u64| -> String {
                let m = (r % 100_000) as f64 / 7.0;
                match r % 5 {
                    0 => format!("{m}"),
                    1 => format!("{m:e}"),
                    2 => format!("{}", (r % 10) as i64),
                    3 => format!("{m:.3}e-{}", r % 300),
                    _ => format!(".{}", r % 1000),
                }
            };
            let sign = if next() % 2 == 0 { "+" } else { "-" };
            let lead = if next() % 3 == 0 { "-" } else { "" };
            let s = format!("{lead}{}{sign}{}i", part(next()), part(next()));
            let want = fracosc_expr::complex(&s).expect("valid");
            if let Some(got) = complex_fast(&s) {
                fast += 1;
                assert_eq!(
                    (got.re.to_bits(), got.im.to_bits()),
                    (want.re.to_bits(), want.im.to_bits()),
                    "{s}"
                );
            }
        }
        assert!(fast > 2000, "{fast}");
        for s in [
            "1+i", "2i", "-3", "0+1i", "1-0i", "1e999+1i", "pi+1i", "1+2e-3i",
        ] {
            if let Some(z) = complex_fast(s) {
                let w = fracosc_expr::complex(s).expect("valid");
                assert_eq!(
                    (z.re.to_bits(), z.im.to_bits()),
                    (w.re.to_bits(), w.im.to_bits()),
                    "{s}"
                );
            }
        }
    }
}
